/* Performance triangles (SPEC 4.4, Gillespie Fig 3.9): a requirement is
 * (load, mu, required z); the installed curve meets it when the largest
 * wheels-unlocked z on that mu at that load (efficiency x mu, 4.3) is at
 * least the required z. */
#include <string.h>

#include "bc_core.h"

enum bc_status bc_requirement_eval(const struct bc_vehicle *v, const struct bc_requirement *r,
				   struct bc_req_result *out)
{
	struct bc_mu_point p;
	struct bc_vehicle tmp;
	const struct bc_load *ld;

	if (r->load >= v->nloads || !(r->z > 0) || !(r->mu >= 0))
		return BC_EINVAL;
	ld = &v->loads[r->load];
	v = bc_vehicle_at_load(v, ld, &tmp); /* a sensing valve's knee at this load */
	out->efficiency_front = out->efficiency_rear = BC_NAN;
	p.falling_load = false;
	out->falling_load = false;
	p.first_falling = false;
	/* the surface's mu times the tyres' friction factor at rest (SPEC 4.17) */
	if (r->mu > 0 && bc_efficiency_at_mu(v, ld, r->mu * bc_friction_speed_factor(v, 0), &p) == BC_OK &&
	    !p.first_falling) {
		out->achieved_z = p.z_max;
		out->locks_first = p.limiting;
		out->efficiency_front = bc_support_efficiency(v, &p, BC_FRONT);
		out->efficiency_rear = bc_support_efficiency(v, &p, BC_REAR);
	} else {
		out->achieved_z = 0; /* nothing brakes on this surface (or past the peak load) */
		out->locks_first = BC_FRONT;
		out->falling_load = p.first_falling;
	}
	out->margin = out->achieved_z / r->z - 1;
	out->pass = out->achieved_z >= r->z;
	return BC_OK;
}

double bc_requirements_min_margin(const struct bc_vehicle *v, const struct bc_requirement *reqs, size_t n,
				  size_t *binding)
{
	double worst = BC_INF;
	size_t i;

	if (binding)
		*binding = 0;
	for (i = 0; i < n; i++) {
		struct bc_req_result rr;

		if (bc_requirement_eval(v, &reqs[i], &rr) != BC_OK)
			return BC_NAN;
		if (rr.margin < worst) {
			worst = rr.margin;
			if (binding)
				*binding = i;
		}
	}
	return worst;
}

/* Front-first violation: how far the rear is from locking later than the
 * front, over the requirements with mu >= 0.5 (0 when satisfied). */
double bc_front_first_violation(const struct bc_vehicle *v, const struct bc_requirement *reqs, size_t n)
{
	double worst = 0;
	size_t i;

	for (i = 0; i < n; i++) {
		struct bc_req_result rr;
		double ef, er;

		if (!(reqs[i].mu >= 0.5) || bc_requirement_eval(v, &reqs[i], &rr) != BC_OK)
			continue;
		ef = rr.efficiency_front;
		er = rr.efficiency_rear;
		if (isnan(ef))
			ef = BC_INF;
		if (isnan(er))
			continue; /* the rear cannot lock: front first holds */
		if (ef > er && ef - er > worst)
			worst = isfinite(ef) ? ef - er : 1.0;
	}
	return worst;
}

/* One role: by key, else by name. */
static bool find_role(const struct bc_vehicle *v, enum bc_load_role role, const char *name, size_t *idx,
		      enum bc_role_how *how)
{
	size_t i;

	for (i = 0; i < v->nloads; i++)
		if (v->loads[i].role == role) {
			*idx = i;
			*how = BC_ROLE_BY_KEY;
			return true;
		}
	for (i = 0; i < v->nloads; i++)
		if (v->loads[i].role == BC_ROLE_NONE && strcmp(v->loads[i].name, name) == 0) {
			*idx = i;
			*how = BC_ROLE_BY_NAME;
			return true;
		}
	return false;
}

enum bc_status bc_vehicle_roles(const struct bc_vehicle *v, struct bc_roles *out)
{
	bool g = find_role(v, BC_ROLE_GVWR, "gvwr", &out->gvwr, &out->how_gvwr);
	bool l = find_role(v, BC_ROLE_LIGHT, "lightly_loaded", &out->light, &out->how_light);

	if (!g && !l && v->nloads == 2) {
		double w0 = v->loads[0].mass_kg, w1 = v->loads[1].mass_kg;

		if (!(w0 > w1) && !(w1 > w0))
			return BC_ENOROOT; /* equal weights say nothing */
		out->gvwr = w0 > w1 ? 0 : 1;
		out->light = 1 - out->gvwr;
		out->how_gvwr = out->how_light = BC_ROLE_BY_WEIGHT;
		return BC_OK;
	}
	if (!g || !l || out->gvwr == out->light)
		return BC_ENOROOT;
	return BC_OK;
}

const char *bc_role_how_str(enum bc_role_how h)
{
	switch (h) {
	case BC_ROLE_BY_KEY: return "role key";
	case BC_ROLE_BY_NAME: return "name";
	case BC_ROLE_BY_WEIGHT: return "weight";
	}
	return "?";
}

void bc_fmvss105_requirements(const struct bc_roles *ro, struct bc_requirement r[BC_FMVSS105_NREQS])
{
	const double ft = 0.3048; /* m */

	r[0] = (struct bc_requirement){ "dry-gvwr", ro->gvwr, 0.81, 19 * ft / BC_G0 };
	r[1] = (struct bc_requirement){ "dry-lightly-loaded", ro->light, 0.81, 20 * ft / BC_G0 };
	r[2] = (struct bc_requirement){ "wet-gvwr", ro->gvwr, 0.30, 8 * ft / BC_G0 };
	r[3] = (struct bc_requirement){ "wet-lightly-loaded", ro->light, 0.30, 8 * ft / BC_G0 };
}
