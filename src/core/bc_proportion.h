/* proportion.c: performance triangles (4.4) */
#ifndef BC_PROPORTION_H
#define BC_PROPORTION_H

#include "bc_vehicle.h"

/* Which load plays GVWR and which lightly loaded (SPEC 4.4): the file's
 * role: keys, else loads named gvwr / lightly_loaded, else with exactly two
 * loads by weight (the heavier is GVWR). how[i] says which rule gave it.
 * BC_ENOROOT when a role stays empty or both fall on one load. */
enum bc_role_how { BC_ROLE_BY_KEY = 0, BC_ROLE_BY_NAME, BC_ROLE_BY_WEIGHT };
struct bc_roles {
	size_t gvwr, light;
	enum bc_role_how how_gvwr, how_light;
};
enum bc_status bc_vehicle_roles(const struct bc_vehicle *v, struct bc_roles *out);
const char *bc_role_how_str(enum bc_role_how h);
/* Gillespie's summary of FMVSS 105 for passenger cars (SPEC 4.4): mu 0.81 dry,
 * GVWR 19 ft/s^2 and lightly loaded 20 ft/s^2; mu 0.30 wet, both 8 ft/s^2. */
#define BC_FMVSS105_NREQS 4
void bc_fmvss105_requirements(const struct bc_roles *ro, struct bc_requirement r[BC_FMVSS105_NREQS]);

struct bc_req_result {
	double achieved_z, margin;          /* margin = achieved / required - 1 */
	double efficiency_front, efficiency_rear;
	int locks_first;
	bool pass;
	bool falling_load;                  /* the lock lies past the peak of mu N (SPEC 4.17): achieved 0 */
};
enum bc_status bc_requirement_eval(const struct bc_vehicle *v, const struct bc_requirement *r,
				   struct bc_req_result *out);
/* Smallest margin over the requirements and which one binds (NaN on bad input). */
double bc_requirements_min_margin(const struct bc_vehicle *v, const struct bc_requirement *reqs, size_t n,
				  size_t *binding);
/* How far from "the front locks first" on every requirement with mu >= 0.5. */
double bc_front_first_violation(const struct bc_vehicle *v, const struct bc_requirement *reqs, size_t n);

#endif
