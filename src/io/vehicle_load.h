/* The YAML vehicle file (SPEC 2) resolved into a struct bc_vehicle. */
#ifndef BC_VEHICLE_LOAD_H
#define BC_VEHICLE_LOAD_H

#include "bc_core.h"
#include "diag.h"
#include "ytree.h"

#define BC_MAX_LOADS 64
#define BC_MAX_REQS 256
#define BC_MAX_REQ_FILE (1u << 20)

/* The file's `retarder:` as given (the retarder subcommand resolves it). */
enum bc_retarder_kind { BC_RET_FORCE = 0, BC_RET_DECEL, BC_RET_POWER };
struct bc_retarder_spec {
	bool present, has_speed;
	enum bc_retarder_kind kind;
	double value;       /* N, m/s^2 or W */
	double speed_mps;
	struct bc_pos pos;  /* of the value, for errors */
};

#define BC_MAX_SOURCES 16
/* review: {standards: [...]}: the standards that apply to this vehicle. */
#define BC_MAX_REVIEW 16
struct bc_review_std {
	const char *name;
	struct bc_pos pos;
};

/* tolerances: (file order, then --tolerance overrides) and what the
 * sampler needs to resolve a vehicle as the loader does (SPEC 4.11). */
#define BC_MAX_TOL 64
struct bc_tol_set {
	struct bc_tolerance t[BC_MAX_TOL];
	char path[BC_MAX_TOL][96];
	double rel[BC_MAX_TOL];              /* spread as a fraction of the nominal; NaN: absolute */
	size_t n;
	double front_fraction[BC_MAX_LOADS]; /* NaN where the file gave the axle load */
	bool brake_factor_given[BC_MAX_AXLES];
};

/* Owns the vehicle's arrays and the tree its names point into. */
struct bc_vehicle_doc {
	struct bc_vehicle v;
	struct bc_load *loads;
	struct bc_requirement *reqs;
	struct bc_ynode *tree;
	struct bc_ynode *extra_tree; /* a requirement file's, when one was read */
	char *origin;           /* file name used in messages */
	bool has_aero, has_requirements;
	bool axles_form;             /* the file lists its axles (SPEC 4.14) */
	bool units_form;             /* ... in units (SPEC 4.15; one unit: a single vehicle) */
	struct bc_retarder_spec retarder;
	struct bc_review_std review[BC_MAX_REVIEW];
	size_t nreview;
	bool review_has_speed, review_has_grade;
	double review_speed_mps, review_grade; /* test conditions for check */
	struct bc_tol_set tols;
	struct bc_sim_in sim;        /* simulate's file keys over its defaults */
	bool has_wheel_inertia, has_tyre;
	const char *risk_demand, *risk_road_mu; /* lockup_risk: the file's distributions */
	struct bc_pos risk_demand_pos, risk_road_mu_pos;
	/* SPEC 4.18: the file's bibliographic sources, its leading comment block
	 * (the lines without '# '; NULL without one), and the design review's
	 * stop speeds and booster target */
	const char *source[BC_MAX_SOURCES];
	size_t nsource;
	char *header_comment;
	double review_stop_speeds_mps[BC_MAX_REVIEW];
	const char *review_stop_speed_text[BC_MAX_REVIEW]; /* as written (the tree's text) */
	size_t nstop_speeds;
	bool review_has_booster;
	double review_booster_decel_mps2, review_booster_pedal_n;
	const char *review_booster_decel_text, *review_booster_pedal_text;
};

/* Load a file (or buffer) and apply `--set KEY=VALUE` overrides before
 * validating. Returns 0, or -1 with e filled. Release with bc_vehicle_doc_release. */
int bc_vehicle_load_file(const char *path, const char *const *sets, size_t nsets,
			 struct bc_vehicle_doc *d, struct bc_err *e);
int bc_vehicle_load_buffer(const char *buf, size_t len, const char *origin,
			   const char *const *sets, size_t nsets, struct bc_vehicle_doc *d,
			   struct bc_err *e);
/* Replace the vehicle's requirements with those of a YAML file: a list, or a
 * map with the key `requirements` (same schema as in a vehicle file). */
int bc_requirements_load_file(const char *path, struct bc_vehicle_doc *d, struct bc_err *e);
void bc_vehicle_doc_release(struct bc_vehicle_doc *d);

/* tolerance.c: the file's `tolerances:` map (called by the loader), and one
 * `--tolerance PATH=SPEC` (SPEC: sigma:X or range:X, X with the key's unit or
 * in %; also {sigma: X}). With allow_absent, a proportioning path may name a
 * key the file lacks (the valve --optimize designs). 0, or -1 with e set. */
int bc_tolerances_load(struct bc_vehicle_doc *d, struct bc_err *e);
int bc_tolerance_option(struct bc_vehicle_doc *d, const char *arg, bool allow_absent, struct bc_err *e);
/* Nominals (and % spreads) again from the doc's vehicle, after a command has
 * changed it (the valve --optimize found); -1 when one leaves its range. */
int bc_tolerances_refresh(struct bc_vehicle_doc *d, struct bc_err *e);
/* The sampler's model of the loaded vehicle (nominal = the doc's vehicle). */
void bc_tolerance_model(const struct bc_vehicle_doc *d, uint64_t seed, struct bc_mc_model *m);
/* The paths tolerances accept, for messages and the man page. */
extern const char bc_tolerance_paths[];
/* Index of a load condition by name; -1 when absent. */
long bc_vehicle_find_load(const struct bc_vehicle *v, const char *name);
/* ECE categories (SPEC 4.16): the name of one (NULL for none), and the
 * category a name gives (BC_CAT_NONE when it is none). */
const char *bc_category_name(int cat);
int bc_category_parse(const char *s);

#endif
