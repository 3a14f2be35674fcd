/* The vehicle loader's parts (one file per part of the schema) and the key
 * helpers they share. Private to src/io. */
#ifndef BC_VEHICLE_LOAD_INT_H
#define BC_VEHICLE_LOAD_INT_H

#include "vehicle_load.h"

#define NKEYS(a) (sizeof(a) / sizeof((a)[0]))

/* Ranges a quantity key must lie in. */
enum range { R_ANY, R_POS, R_NONNEG, R_UNIT_OPEN, R_UNIT_OPEN_SIGNED, R_UNIT_CLOSED, R_GE1, R_GT1 };

int bc_ld_want_type(const struct bc_ynode *n, enum bc_ytype t, const char *what, struct bc_err *e);
int bc_ld_check_keys(const struct bc_ynode *map, const char *ctx, const char *const *keys, size_t nk,
		     struct bc_err *e);
int bc_ld_scalar_of(const struct bc_ynode *n, struct bc_err *e);
int bc_ld_node_qty(const struct bc_ynode *n, struct bc_dim dim, unsigned flags, double *out,
		   struct bc_err *e);
/* The same for a list's item (no key of its own): ctx names it in messages. */
int bc_ld_item_qty(const struct bc_ynode *n, const char *ctx, struct bc_dim dim, unsigned flags, double *out,
		   struct bc_err *e);
int bc_ld_check_range(const struct bc_ynode *n, double x, enum range r, struct bc_err *e);
int bc_ld_get_qty(const struct bc_ynode *map, const char *ctx, const char *key, struct bc_dim dim,
		  unsigned flags, enum range r, bool required, double dflt, double *out,
		  struct bc_err *e);
int bc_ld_get_int(const struct bc_ynode *map, const char *key, long lo, long hi, long dflt, int *out,
		  struct bc_err *e);
int bc_ld_get_map(const struct bc_ynode *map, const char *key, const struct bc_ynode **out,
		  struct bc_err *e);
int bc_ld_get_pair(const struct bc_ynode *root, const char *key, struct bc_dim dim, enum range r,
		   double out[BC_MAX_AXLES], bool *present, struct bc_err *e);
/* An entry's `name` of a list (`list` for messages): a scalar of 1 to 40
 * characters without '.' (what: "an axle", "a unit"). */
int bc_ld_get_name(const struct bc_ynode *c, const char *list, const char *what, const struct bc_ynode **out,
		   struct bc_err *e);
int bc_ld_load_response(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_brakes(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_loads(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_tire(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_requirements(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_review(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_lockup_risk(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_sim(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_air(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_check_chambers(const struct bc_ynode *root, const struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_hydraulics(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_rolling(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_driveline(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_check_peak_load(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_friction(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_aero(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_retarder(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_valve(const struct bc_ynode *p, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_axle_list(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_axle_nodes(const struct bc_ynode *l, const struct bc_ynode *gs, struct bc_vehicle_doc *d, int first, int unit,
		     int nsup_want, const char *pfx, int *count, struct bc_err *e);
int bc_ld_load_units(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
/* The map of axle i in the axles or units form (NULL in the two-axle form). */
const struct bc_ynode *bc_ld_axle_map(const struct bc_ynode *root, const struct bc_vehicle_doc *d, int i);
int bc_ld_load_unit_loads(const struct bc_ynode *n, const char *ctx, const struct bc_vehicle_doc *d, struct bc_load *ld,
			  struct bc_err *e);
int bc_ld_load_axle_extras(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_source(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_thermal(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e);
int bc_ld_load_one_tyre(const struct bc_ynode *n, const char *ctx, struct bc_tyre *t, struct bc_err *e);

#endif
