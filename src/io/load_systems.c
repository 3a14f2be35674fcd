/* The systems that apply the brakes and the forces beside them: air supply, hydraulics, aero, retarder (SPEC 4.6-4.8, 4.13). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

/* air_system: the supply and its warning and spring-apply pressures, and
 * the reservoir (SPEC 4.13; gauge pressures). */
int bc_ld_load_air(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "supply_pressure", "warning_pressure", "spring_apply_pressure",
					    "reservoir_volume" };
	struct bc_air_system *a = &d->v.air;
	const struct bc_ynode *n, *k;

	if (bc_ld_get_map(root, "air_system", &n, e))
		return -1;
	if (!n)
		return 0;
	a->present = true;
	if (bc_ld_check_keys(n, "air_system", keys, NKEYS(keys), e) ||
	    bc_ld_get_qty(n, "air_system", "supply_pressure", BC_DIM_PRESSURE, 0, R_POS, true, 0, &a->supply_pa, e) ||
	    bc_ld_get_qty(n, "air_system", "warning_pressure", BC_DIM_PRESSURE, 0, R_POS, false, 0, &a->warning_pa, e) ||
	    bc_ld_get_qty(n, "air_system", "spring_apply_pressure", BC_DIM_PRESSURE, 0, R_POS, false, 0,
		    &a->spring_apply_pa, e) ||
	    bc_ld_get_qty(n, "air_system", "reservoir_volume", BC_DIM_VOLUME, 0, R_POS, false, 0, &a->reservoir_m3, e))
		return -1;
	if ((k = bc_ytree_get(n, "warning_pressure")) && !(a->warning_pa < a->supply_pa)) {
		bc_err_at(e, &k->pos, "air_system.warning_pressure must be below the supply pressure (got '%s')", k->value);
		return -1;
	}
	if ((k = bc_ytree_get(n, "spring_apply_pressure")) && !(a->spring_apply_pa < a->supply_pa)) {
		bc_err_at(e, &k->pos, "air_system.supply_pressure must be above the spring-apply pressure (got '%s' for "
			  "spring_apply_pressure)", k->value);
		return -1;
	}
	if (bc_ytree_get(n, "warning_pressure") && (k = bc_ytree_get(n, "spring_apply_pressure")) &&
	    !(a->spring_apply_pa < a->warning_pa)) {
		bc_err_at(e, &k->pos, "air_system.spring_apply_pressure must be below the warning pressure (got '%s')",
			  k->value);
		return -1;
	}
	return 0;
}

/* A chamber volume needs a reservoir to draw from (brakecalc air). */
/* A brake spec node of axle i in either form. */
static const struct bc_ynode *brake_node(const struct bc_ynode *root, const struct bc_vehicle_doc *d, int i)
{
	static const char *const axles[] = { "front", "rear" };
	const struct bc_ynode *c;

	if (!d->axles_form)
		return bc_ytree_get(bc_ytree_get(root, "brakes"), axles[i]);
	c = bc_ld_axle_map(root, d, i);
	return c ? bc_ytree_get(c, "brakes") : NULL;
}

int bc_ld_check_chambers(const struct bc_ynode *root, const struct bc_vehicle_doc *d, struct bc_err *e)
{
	const struct bc_ynode *given = NULL;
	int i, gi = 0;

	for (i = 0; i < d->v.naxles; i++) {
		const struct bc_ynode *c = bc_ytree_get(brake_node(root, d, i), "chamber_volume");

		if (c && !(d->v.air.present && d->v.air.reservoir_m3 > 0)) {
			bc_err_at(e, &c->pos, "%s%s%s.chamber_volume needs air_system.reservoir_volume (the reservoir the "
				  "chambers draw from)", d->axles_form ? "axles." : "brakes.", d->v.axle[i].name,
				  d->axles_form ? ".brakes" : "");
			return -1;
		}
		if (c && !given) {
			given = c;
			gi = i;
		}
	}
	/* the reserve and FMVSS 121's ratio count every chamber: one braked
	 * axle without its volume would overstate V_r / V_c */
	for (i = 0; given && i < d->v.naxles; i++) {
		const struct bc_ynode *ax = brake_node(root, d, i);

		if (d->v.axle[i].count > 0 && !bc_ytree_get(ax, "chamber_volume")) {
			bc_err_at(e, &ax->pos, "%s%s: missing key 'chamber_volume' (%s gives one; the air reserve needs "
				  "every braked axle's)", d->axles_form ? "axles." : "brakes.", d->v.axle[i].name,
				  d->v.axle[gi].name);
			return -1;
		}
	}
	return 0;
}

/* hydraulics.balance_bar (SPEC 4.17): front_share or position, the two
 * master cylinders; it replaces master_cylinder_diameter, whose place the
 * equivalent bore (A_mc = A_f / s) takes. */
static int load_balance_bar(const struct bc_ynode *n, struct bc_hydraulics *h, struct bc_err *e)
{
	static const char *const keys[] = { "front_share", "position", "front_master_cylinder_diameter",
					    "rear_master_cylinder_diameter" };
	static const char *const pkeys[] = { "clevis_spacing", "pivot_to_front" };
	const struct bc_ynode *b = bc_ytree_get(n, "balance_bar"), *fs, *pos, *mc;
	double af, ar, s;

	if (!b)
		return 0;
	if ((mc = bc_ytree_get(n, "master_cylinder_diameter"))) {
		bc_err_at(e, &mc->key_pos, "master_cylinder_diameter: a balance bar has two master cylinders "
			  "(balance_bar.front_master_cylinder_diameter and rear_...): not both");
		return -1;
	}
	if (bc_ld_want_type(b, BC_Y_MAP, "hydraulics.balance_bar", e) ||
	    bc_ld_check_keys(b, "hydraulics.balance_bar", keys, NKEYS(keys), e))
		return -1;
	fs = bc_ytree_get(b, "front_share");
	pos = bc_ytree_get(b, "position");
	if ((fs != NULL) == (pos != NULL)) {
		bc_err_at(e, &b->pos, "hydraulics.balance_bar: give exactly one of 'front_share' and 'position'");
		return -1;
	}
	if (fs) {
		if (bc_ld_get_qty(b, "hydraulics.balance_bar", "front_share", BC_DIM_NONE, 0, R_UNIT_OPEN, true, 0, &s, e))
			return -1;
	} else {
		double c, x;

		if (bc_ld_want_type(pos, BC_Y_MAP, "hydraulics.balance_bar.position", e) ||
		    bc_ld_check_keys(pos, "hydraulics.balance_bar.position", pkeys, 2, e) ||
		    bc_ld_get_qty(pos, "hydraulics.balance_bar.position", "clevis_spacing", BC_DIM_LENGTH, 0, R_POS, true, 0,
				  &c, e) ||
		    bc_ld_get_qty(pos, "hydraulics.balance_bar.position", "pivot_to_front", BC_DIM_LENGTH, 0, R_POS, true,
				  0, &x, e))
			return -1;
		if (!(x < c)) {
			bc_err_at(e, &pos->pos, "hydraulics.balance_bar.position: the pivot lies between the clevises "
				  "(pivot_to_front < clevis_spacing)");
			return -1;
		}
		s = 1 - x / c; /* the lever: the nearer master cylinder takes more */
		h->bar.clevis_m = c;
	}
	if (bc_ld_get_qty(b, "hydraulics.balance_bar", "front_master_cylinder_diameter", BC_DIM_LENGTH, 0, R_POS, true, 0,
			  &h->bar.front_mc_m, e) ||
	    bc_ld_get_qty(b, "hydraulics.balance_bar", "rear_master_cylinder_diameter", BC_DIM_LENGTH, 0, R_POS, true, 0,
			  &h->bar.rear_mc_m, e))
		return -1;
	af = bc_piston_area(1, h->bar.front_mc_m);
	ar = bc_piston_area(1, h->bar.rear_mc_m);
	h->bar.present = true;
	h->bar.front_share = s;
	h->bar.k = (1 - s) * af / (s * ar);
	h->mc_diameter_m = h->bar.front_mc_m / sqrt(s); /* A_mc = A_f / s */
	return 0;
}

int bc_ld_load_hydraulics(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "pedal_ratio", "master_cylinder_diameter", "booster", "compliance",
					    "max_pressure", "balance_bar" };
	static const char *const bkeys[] = { "ratio", "diameter", "vacuum" };
	static const char *const ckeys[] = { "volume", "pressure" };
	struct bc_hydraulics *h = &d->v.hyd;
	const struct bc_ynode *n, *b, *c;

	if (bc_ld_get_map(root, "hydraulics", &n, e))
		return -1;
	if (!n)
		return 0;
	h->present = true;
	if (bc_ld_check_keys(n, "hydraulics", keys, NKEYS(keys), e) ||
	    bc_ld_get_qty(n, "hydraulics", "pedal_ratio", BC_DIM_NONE, 0, R_POS, true, 0, &h->pedal_ratio, e) ||
	    load_balance_bar(n, h, e) ||
	    (!h->bar.present && bc_ld_get_qty(n, "hydraulics", "master_cylinder_diameter", BC_DIM_LENGTH, 0, R_POS,
					     true, 0, &h->mc_diameter_m, e)) ||
	    bc_ld_get_qty(n, "hydraulics", "max_pressure", BC_DIM_PRESSURE, 0, R_POS, false, 0, &h->max_pressure_pa,
		    e) ||
	    bc_ld_get_map(n, "booster", &b, e) || bc_ld_get_map(n, "compliance", &c, e))
		return -1;
	if (b) {
		h->booster.present = true;
		if (bc_ld_check_keys(b, "hydraulics.booster", bkeys, NKEYS(bkeys), e) ||
		    bc_ld_get_qty(b, "hydraulics.booster", "ratio", BC_DIM_NONE, 0, R_GT1, false, BC_NAN,
			    &h->booster.ratio, e) ||
		    bc_ld_get_qty(b, "hydraulics.booster", "diameter", BC_DIM_LENGTH, 0, R_POS, false, 0,
			    &h->booster.diameter_m, e) ||
		    bc_ld_get_qty(b, "hydraulics.booster", "vacuum", BC_DIM_PRESSURE, 0, R_POS,
			    bc_ytree_get(b, "diameter") != NULL, 0, &h->booster.vacuum_pa, e))
			return -1;
	}
	if (c && h->bar.present) {
		/* two master cylinders: a compliance per circuit */
		static const char *const circ[] = { "front", "rear" };
		int i;

		if (bc_ytree_get(c, "volume") || bc_ytree_get(c, "pressure")) {
			bc_err_at(e, &c->pos, "hydraulics.compliance: with a balance bar give each circuit's, {front: "
				  "{volume, pressure}, rear: {volume, pressure}}");
			return -1;
		}
		if (bc_ld_check_keys(c, "hydraulics.compliance", circ, 2, e))
			return -1;
		for (i = 0; i < 2; i++) {
			const struct bc_ynode *q;
			char ctx[48];

			snprintf(ctx, sizeof ctx, "hydraulics.compliance.%s", circ[i]);
			if (bc_ld_get_map(c, circ[i], &q, e))
				return -1;
			if (!q) {
				bc_err_at(e, &c->pos, "hydraulics.compliance: missing key '%s'", circ[i]);
				return -1;
			}
			if (bc_ld_check_keys(q, ctx, ckeys, 2, e) ||
			    bc_ld_get_qty(q, ctx, "volume", BC_DIM_VOLUME, 0, R_NONNEG, true, 0, &h->bar.compliance_m3[i], e) ||
			    bc_ld_get_qty(q, ctx, "pressure", BC_DIM_PRESSURE, 0, R_POS, true, 0, &h->bar.compliance_pa[i], e))
				return -1;
		}
	} else if (c) {
		if (bc_ld_check_keys(c, "hydraulics.compliance", ckeys, 2, e) ||
		    bc_ld_get_qty(c, "hydraulics.compliance", "volume", BC_DIM_VOLUME, 0, R_NONNEG, true, 0,
			    &h->compliance_m3, e) ||
		    bc_ld_get_qty(c, "hydraulics.compliance", "pressure", BC_DIM_PRESSURE, 0, R_POS, true, 0,
			    &h->compliance_pa, e))
			return -1;
	}
	return 0;
}

/* aero.centre_of_pressure: {from: an axle, distance} towards the other
 * support (SPEC 4.17): its position behind the first support point, in
 * [0, l_s]. */
static int load_cop(const struct bc_ynode *n, struct bc_vehicle *v, struct bc_err *e)
{
	static const char *const keys[] = { "from", "distance" };
	const struct bc_ynode *from = bc_ytree_get(n, "from"), *dn;
	double dist, x;
	int j;

	if (bc_ld_want_type(n, BC_Y_MAP, "aero.centre_of_pressure", e) ||
	    bc_ld_check_keys(n, "aero.centre_of_pressure", keys, NKEYS(keys), e))
		return -1;
	if (!from) {
		bc_err_at(e, &n->pos, "aero.centre_of_pressure: missing key 'from' (the axle it is measured from)");
		return -1;
	}
	if (bc_ld_scalar_of(from, e) ||
	    bc_ld_get_qty(n, "aero.centre_of_pressure", "distance", BC_DIM_LENGTH, 0, R_NONNEG, true, 0, &dist, e))
		return -1;
	for (j = 0; j < v->naxles; j++)
		if (strcmp(v->axle[j].name, from->value) == 0)
			break;
	if (j == v->naxles) {
		bc_err_at(e, &from->pos, "aero.centre_of_pressure.from: no axle named '%.40s'", from->value);
		return -1;
	}
	x = v->axle[j].position_m - v->support_x_m[0] + (v->axle[j].support == 0 ? dist : -dist);
	dn = bc_ytree_get(n, "distance");
	if (!(x >= -1e-12 * v->wheelbase_m && x <= v->wheelbase_m * (1 + 1e-12))) {
		bc_err_at(e, &dn->pos,
			  "aero.centre_of_pressure: %g m from '%s' lies off the supports (it must lie between them, "
			  "0 to %g m behind the first)",
			  dist, from->value, v->wheelbase_m);
		return -1;
	}
	v->aero.has_cop = true;
	v->aero.cop_m = fmin(fmax(x, 0.0), v->wheelbase_m);
	v->aero.balance = 1 - v->aero.cop_m / v->wheelbase_m;
	return 0;
}

/* The downforce keys (SPEC 4.17): downforce_coefficient (C_z, with
 * frontal_area), downforce_factor (K) or downforce {force, speed}; one
 * number split by balance or centre_of_pressure, a {front, rear} pair by
 * itself. F_L = K v^2, K = rho C_z A / 2. */
static int load_downforce(const struct bc_ynode *n, struct bc_vehicle *v, struct bc_err *e)
{
	static const char *const forms[] = { "downforce_coefficient", "downforce_factor", "downforce" };
	static const char *const fkeys[] = { "force", "speed" };
	const struct bc_ynode *f = NULL, *bal = bc_ytree_get(n, "balance"), *cop = bc_ytree_get(n, "centre_of_pressure");
	double k[BC_MAX_AXLES], area = 0, value = 0, to_k = 1;
	bool pair, present;
	int i, which = -1;

	for (i = 0; i < 3; i++)
		if (bc_ytree_get(n, forms[i])) {
			if (f) {
				bc_err_at(e, &bc_ytree_get(n, forms[i])->key_pos,
					  "aero: give one of 'downforce_coefficient', 'downforce_factor' and 'downforce'");
				return -1;
			}
			f = bc_ytree_get(n, forms[i]);
			which = i;
		}
	if (!f) {
		if (bal || cop) {
			bc_err_at(e, &(bal ? bal : cop)->key_pos,
				  "aero: '%s' splits a downforce: give 'downforce_coefficient', 'downforce_factor' or "
				  "'downforce'", bal ? "balance" : "centre_of_pressure");
			return -1;
		}
		return 0;
	}
	if (which == 0) {
		if (!bc_ytree_get(n, "frontal_area")) {
			bc_err_at(e, &f->key_pos, "aero: 'downforce_coefficient' needs 'frontal_area' (its reference area)");
			return -1;
		}
		double rho;

		if (bc_ld_get_qty(n, "aero", "frontal_area", BC_DIM_AREA, 0, R_NONNEG, true, 0, &area, e) ||
		    bc_ld_get_pair(n, forms[0], BC_DIM_NONE, R_ANY, k, &present, e) ||
		    bc_ld_get_qty(n, "aero", "air_density", BC_DIM_DENSITY, 0, R_POS, false, 1.225, &rho, e))
			return -1;
		value = k[0];
		to_k = 0.5 * rho * area;
		k[0] *= to_k;
		k[1] *= to_k;
	} else if (which == 1) {
		if (bc_ld_get_pair(n, forms[1], BC_DIM_DRAG, R_ANY, k, &present, e))
			return -1;
		value = k[0];
	} else {
		double force, speed;

		if (bc_ld_want_type(f, BC_Y_MAP, "aero.downforce", e) || bc_ld_check_keys(f, "aero.downforce", fkeys, 2, e) ||
		    bc_ld_get_qty(f, "aero.downforce", "force", BC_DIM_FORCE, 0, R_ANY, true, 0, &force, e) ||
		    bc_ld_get_qty(f, "aero.downforce", "speed", BC_DIM_SPEED, 0, R_POS, true, 0, &speed, e))
			return -1;
		k[0] = k[1] = force / (speed * speed);
		value = force;
		to_k = 1 / (speed * speed);
	}
	pair = which != 2 && f->type == BC_Y_MAP;
	if (pair) {
		if (bal || cop) {
			bc_err_at(e, &(bal ? bal : cop)->key_pos,
				  "aero: the {front, rear} downforce gives its own split: leave out '%s'",
				  bal ? "balance" : "centre_of_pressure");
			return -1;
		}
		v->aero.lift_k[0] = k[0];
		v->aero.lift_k[1] = k[1];
		v->aero.pair = true;
		v->aero.balance = fabs(k[0] + k[1]) > 0 ? k[0] / (k[0] + k[1]) : BC_NAN;
	} else {
		if (!bal == !cop) {
			bc_err_at(e, bal ? &cop->key_pos : &f->key_pos,
				  bal ? "aero: give 'balance' or 'centre_of_pressure', not both"
				      : "aero: a downforce needs its split: 'balance' (its front share) or "
					"'centre_of_pressure' (no default is assumed)");
			return -1;
		}
		if (bal) {
			if (bc_ld_get_qty(n, "aero", "balance", BC_DIM_NONE, 0, R_UNIT_CLOSED, true, 0, &v->aero.balance, e))
				return -1;
		} else if (load_cop(cop, v, e)) {
			return -1;
		}
		v->aero.lift_k[0] = v->aero.balance * k[0];
		v->aero.lift_k[1] = k[0] - v->aero.lift_k[0];
		v->aero.df_value = value;
		v->aero.df_to_k = to_k;
	}
	v->aero.downforce = true;
	return 0;
}

int bc_ld_load_aero(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "drag_coefficient", "frontal_area", "air_density", "drag_factor",
					    "downforce_coefficient", "downforce_factor", "downforce", "balance",
					    "centre_of_pressure", "drag_height" };
	const struct bc_ynode *n;
	double cd, area, rho;
	bool downforce;

	if (bc_ld_get_map(root, "aero", &n, e))
		return -1;
	if (!n)
		return 0;
	d->has_aero = true;
	if (bc_ld_check_keys(n, "aero", keys, NKEYS(keys), e) || load_downforce(n, &d->v, e))
		return -1;
	downforce = d->v.aero.downforce;
	if (bc_ytree_get(n, "drag_height")) {
		if (bc_ld_get_qty(n, "aero", "drag_height", BC_DIM_LENGTH, 0, R_NONNEG, true, 0, &d->v.aero.drag_height_m, e))
			return -1;
		d->v.aero.has_drag_height = true;
	}
	if (bc_ytree_get(n, "drag_factor")) {
		if (bc_ytree_get(n, "drag_coefficient")) {
			bc_err_at(e, &n->pos, "aero: give 'drag_factor' or 'drag_coefficient' with 'frontal_area', not both");
			return -1;
		}
		if (bc_ytree_get(n, "frontal_area") && !bc_ytree_get(n, "downforce_coefficient")) {
			bc_err_at(e, &n->pos, "aero: give 'drag_factor' or 'drag_coefficient' with 'frontal_area', not both");
			return -1;
		}
		return bc_ld_get_qty(n, "aero", "drag_factor", BC_DIM_DRAG, 0, R_NONNEG, true, 0,
			       &d->v.drag_c_kg_per_m, e);
	}
	if (downforce && !bc_ytree_get(n, "drag_coefficient"))
		return 0; /* a downforce alone: no drag */
	/* the air density only where a coefficient needs it (as before 4.17) */
	if (bc_ld_get_qty(n, "aero", "drag_coefficient", BC_DIM_NONE, 0, R_NONNEG, true, 0, &cd, e) ||
	    bc_ld_get_qty(n, "aero", "frontal_area", BC_DIM_AREA, 0, R_NONNEG, true, 0, &area, e) ||
	    bc_ld_get_qty(n, "aero", "air_density", BC_DIM_DENSITY, 0, R_POS, false, 1.225, &rho, e))
		return -1;
	d->v.drag_c_kg_per_m = 0.5 * rho * cd * area; /* C = rho Cd A / 2 */
	return 0;
}

/* friction: {speed: {table: [[v, factor], ...]} | {slope: s/m}} (SPEC 4.17). */
int bc_ld_load_friction(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "speed", "load" };
	static const char *const skeys[] = { "table", "slope" };
	struct bc_friction *f = &d->v.friction;
	const struct bc_ynode *n, *sp, *t, *row;

	if (bc_ld_get_map(root, "friction", &n, e))
		return -1;
	if (!n)
		return 0;
	if (bc_ld_check_keys(n, "friction", keys, NKEYS(keys), e))
		return -1;
	if (bc_ytree_get(n, "load")) {
		static const char *const lkeys[] = { "reference_load", "sensitivity" };
		const struct bc_ynode *l, *sn;

		if (bc_ld_get_map(n, "load", &l, e) || bc_ld_check_keys(l, "friction.load", lkeys, NKEYS(lkeys), e) ||
		    bc_ld_get_qty(l, "friction.load", "reference_load", BC_DIM_FORCE, BC_QF_MASS_AS_WEIGHT, R_POS, true, 0,
				  &f->ref_load_n, e) ||
		    bc_ld_get_qty(l, "friction.load", "sensitivity", BC_DIM_NONE, 0, R_ANY, true, 0, &f->sensitivity, e))
			return -1;
		sn = bc_ytree_get(l, "sensitivity");
		if (!(f->sensitivity <= 0) || !(f->sensitivity > -1)) {
			bc_err_at(e, &sn->pos, "friction.load.sensitivity: a fall with load, in (-1, 0] (got '%s')", sn->value);
			return -1;
		}
		if (d->units_form && d->v.nunits > 1) {
			bc_err_at(e, &l->pos, "friction.load: a combination's load sensitivity is not modelled");
			return -1;
		}
		if (fabs(d->v.support_k_m[0]) > 0 || fabs(d->v.support_k_m[1]) > 0) {
			bc_err_at(e, &l->pos, "friction.load: a load sensitivity with in-group load transfer is not "
				  "built (its ideal point is no longer one quadratic)");
			return -1;
		}
		f->has_load = true;
	}
	if (bc_ld_get_map(n, "speed", &sp, e))
		return -1;
	if (!sp)
		return 0;
	if (bc_ld_check_keys(sp, "friction.speed", skeys, NKEYS(skeys), e))
		return -1;
	if (!bc_ytree_get(sp, "table") == !bc_ytree_get(sp, "slope")) {
		bc_err_at(e, &sp->pos, "friction.speed: give 'table' or 'slope'%s",
			  bc_ytree_get(sp, "table") ? ", not both" : "");
		return -1;
	}
	if (bc_ytree_get(sp, "slope")) {
		const struct bc_ynode *sl = bc_ytree_get(sp, "slope");
		const struct bc_dim per_speed = { .L = -1, .M = 0, .T = 1, .A = 0 };
		double x;

		if (bc_ld_node_qty(sl, per_speed, 0, &x, e))
			return -1;
		if (!(x <= 0) || !(x > -1)) {
			bc_err_at(e, &sl->pos, "friction.speed.slope: a fall with speed, in (-1, 0] s/m (got '%s')", sl->value);
			return -1;
		}
		f->has_slope = true;
		f->slope_spm = x;
		return 0;
	}
	t = bc_ytree_get(sp, "table");
	if (bc_ld_want_type(t, BC_Y_SEQ, "friction.speed.table", e))
		return -1;
	f->nspeed = 0;
	for (row = t->child; row; row = row->next) {
		const struct bc_ynode *a, *b;

		if (bc_ld_want_type(row, BC_Y_SEQ, "friction.speed.table row", e))
			return -1;
		a = row->child;
		b = a ? a->next : NULL;
		if (!a || !b || b->next) {
			bc_err_at(e, &row->pos, "friction.speed.table: each row is [speed, factor]");
			return -1;
		}
		if (f->nspeed >= BC_MAX_FRICTION_ROWS) {
			bc_err_at(e, &row->pos, "friction.speed.table: at most %d rows", BC_MAX_FRICTION_ROWS);
			return -1;
		}
		if (bc_ld_node_qty(a, BC_DIM_SPEED, 0, &f->speed_mps[f->nspeed], e) ||
		    bc_ld_check_range(a, f->speed_mps[f->nspeed], R_NONNEG, e) ||
		    bc_ld_node_qty(b, BC_DIM_NONE, 0, &f->factor[f->nspeed], e))
			return -1;
		if (!(f->factor[f->nspeed] > 0) || !isfinite(f->factor[f->nspeed])) {
			bc_err_at(e, &b->pos, "friction.speed.table: a factor on mu must be > 0 (got '%s')", b->value);
			return -1;
		}
		if (f->nspeed > 0 && !(f->speed_mps[f->nspeed] > f->speed_mps[f->nspeed - 1])) {
			bc_err_at(e, &a->pos, "friction.speed.table: the speeds must increase row by row");
			return -1;
		}
		f->nspeed++;
	}
	if (!f->nspeed) {
		bc_err_at(e, &t->pos, "friction.speed.table: give at least one row");
		return -1;
	}
	return 0;
}

/* rolling_resistance: f0, or {f0, f2} for f0 + f2 v^2 (SPEC 4.17; the
 * Surrey ENG3170 report's 0.010 and 6.5e-6 s^2/m^2). */
int bc_ld_load_rolling(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "f0", "f2" };
	const struct bc_ynode *n = bc_ytree_get(root, "rolling_resistance");

	d->v.rolling_f2_s2pm2 = 0;
	d->v.rolling_split = false;
	if (!n || n->type != BC_Y_MAP)
		return bc_ld_get_qty(root, "the vehicle file", "rolling_resistance", BC_DIM_NONE, 0, R_UNIT_CLOSED, false,
				     0, &d->v.rolling_resistance, e);
	d->v.rolling_split = true;
	return bc_ld_check_keys(n, "rolling_resistance", keys, NKEYS(keys), e) ||
			       bc_ld_get_qty(n, "rolling_resistance", "f0", BC_DIM_NONE, 0, R_UNIT_CLOSED, true, 0,
					     &d->v.rolling_resistance, e) ||
			       bc_ld_get_qty(n, "rolling_resistance", "f2", BC_DIM_INV_SPEED2, 0, R_NONNEG, false, 0,
					     &d->v.rolling_f2_s2pm2, e)
		       ? -1
		       : 0;
}

/* retarder: {force | deceleration | power, speed} ([Mining truck] eq 15). */
int bc_ld_load_retarder(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "force", "deceleration", "power", "speed" };
	struct bc_retarder_spec *r = &d->retarder;
	const struct bc_ynode *n, *k;
	int given = 0, i;

	if (bc_ld_get_map(root, "retarder", &n, e))
		return -1;
	if (!n)
		return 0;
	if (bc_ld_check_keys(n, "retarder", keys, NKEYS(keys), e))
		return -1;
	for (i = 0; i < 3; i++)
		if (bc_ytree_get(n, keys[i])) {
			given++;
			r->kind = (enum bc_retarder_kind)i;
		}
	if (given != 1) {
		bc_err_at(e, &n->pos, "retarder: give exactly one of 'force', 'deceleration' and 'power'");
		return -1;
	}
	k = bc_ytree_get(n, keys[r->kind]);
	r->pos = k->pos;
	if (r->kind == BC_RET_FORCE) {
		if (bc_ld_node_qty(k, BC_DIM_FORCE, 0, &r->value, e) || bc_ld_check_range(k, r->value, R_POS, e))
			return -1;
	} else if (r->kind == BC_RET_DECEL) {
		if (bc_ld_node_qty(k, BC_DIM_ACCEL, 0, &r->value, e) || bc_ld_check_range(k, r->value, R_POS, e))
			return -1;
	} else if (bc_ld_node_qty(k, BC_DIM_POWER, 0, &r->value, e) || bc_ld_check_range(k, r->value, R_POS, e)) {
		return -1;
	}
	r->has_speed = bc_ytree_get(n, "speed") != NULL;
	if (bc_ld_get_qty(n, "retarder", "speed", BC_DIM_SPEED, 0, R_POS, r->kind == BC_RET_POWER, 0, &r->speed_mps, e))
		return -1;
	r->present = true;
	return 0;
}

/* driveline: {driven, torque_split, engine_braking, gear_ratios, final_drive,
 * efficiency, declutch_speed} (SPEC 4.17). */
int bc_ld_load_driveline(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "driven", "torque_split", "engine_braking", "gear_ratios", "final_drive",
					    "efficiency", "declutch_speed" };
	struct bc_vehicle *v = &d->v;
	struct bc_driveline *dl = &v->driveline;
	const struct bc_ynode *n, *dr, *ts, *gr, *c;
	const struct bc_ynode *names[BC_MAX_AXLES];
	double split[BC_MAX_AXLES], sum = 0;
	bool named[BC_MAX_AXLES] = { false };
	int nd = 0, i, j;

	if (bc_ld_get_map(root, "driveline", &n, e))
		return -1;
	if (!n)
		return 0;
	if (bc_ld_check_keys(n, "driveline", keys, NKEYS(keys), e))
		return -1;
	dr = bc_ytree_get(n, "driven");
	gr = bc_ytree_get(n, "gear_ratios");
	ts = bc_ytree_get(n, "torque_split");
	if (!dr) {
		bc_err_at(e, &n->pos, "driveline: missing key 'driven' (the axle or axles the engine drives)");
		return -1;
	}
	if (!gr) {
		bc_err_at(e, &n->pos, "driveline: missing key 'gear_ratios' (--gear N takes the Nth)");
		return -1;
	}
	if (dr->type == BC_Y_SCALAR) {
		names[nd++] = dr;
	} else if (dr->type == BC_Y_SEQ) {
		for (c = dr->child; c; c = c->next) {
			if (nd >= BC_MAX_AXLES) {
				bc_err_at(e, &c->pos, "driveline.driven: at most %d axles", BC_MAX_AXLES);
				return -1;
			}
			if (bc_ld_scalar_of(c, e))
				return -1;
			names[nd++] = c;
		}
		if (!nd) {
			bc_err_at(e, &dr->pos, "driveline.driven: name at least one axle");
			return -1;
		}
	} else {
		bc_err_at(e, &dr->pos, "driveline.driven: an axle name or a list of names");
		return -1;
	}
	if (nd == 1 && !ts) {
		split[0] = 1;
	} else {
		if (!ts || ts->type != BC_Y_SEQ) {
			bc_err_at(e, ts ? &ts->pos : &dr->pos,
				  "driveline: %d driven axles need 'torque_split', a list of their shares", nd);
			return -1;
		}
		for (c = ts->child, i = 0; c; c = c->next, i++) {
			if (i >= nd) {
				bc_err_at(e, &c->pos, "driveline.torque_split: %d shares for %d driven axles", i + 1, nd);
				return -1;
			}
			if (bc_ld_node_qty(c, BC_DIM_NONE, 0, &split[i], e) || bc_ld_check_range(c, split[i], R_UNIT_CLOSED, e))
				return -1;
			sum += split[i];
		}
		if (i != nd || !(fabs(sum - 1) <= 1e-9)) {
			bc_err_at(e, &ts->pos, "driveline.torque_split: %d shares summing to 1 (got %d, sum %g)", nd, i, sum);
			return -1;
		}
	}
	for (i = 0; i < nd; i++) {
		for (j = 0; j < v->naxles && strcmp(v->axle[j].name, names[i]->value) != 0; j++)
			;
		if (j == v->naxles) {
			bc_err_at(e, &names[i]->pos, "driveline.driven: no axle named '%.40s'", names[i]->value);
			return -1;
		}
		if (named[j]) {
			bc_err_at(e, &names[i]->pos, "driveline.driven: '%.40s' named twice", names[i]->value);
			return -1;
		}
		named[j] = true;
		dl->split[j] = split[i]; /* a 0 share drives nothing */
	}
	if (gr->type != BC_Y_SEQ || !gr->child) {
		bc_err_at(e, &gr->pos, "driveline.gear_ratios: a list of ratios, first gear first");
		return -1;
	}
	for (c = gr->child, dl->ngears = 0; c; c = c->next) {
		if (dl->ngears >= BC_MAX_GEARS) {
			bc_err_at(e, &c->pos, "driveline.gear_ratios: at most %d gears", BC_MAX_GEARS);
			return -1;
		}
		if (bc_ld_node_qty(c, BC_DIM_NONE, 0, &dl->gear_ratio[dl->ngears], e) ||
		    bc_ld_check_range(c, dl->gear_ratio[dl->ngears], R_POS, e))
			return -1;
		dl->ngears++;
	}
	/* no engine_braking: a torque converter passes almost none back */
	if (bc_ld_get_qty(n, "driveline", "engine_braking", BC_DIM_ENERGY, 0, R_NONNEG, false, 0, &dl->engine_braking_nm, e) ||
	    bc_ld_get_qty(n, "driveline", "final_drive", BC_DIM_NONE, 0, R_POS, false, 1, &dl->final_drive, e) ||
	    bc_ld_get_qty(n, "driveline", "efficiency", BC_DIM_NONE, 0, R_ANY, false, 1, &dl->efficiency, e) ||
	    bc_ld_get_qty(n, "driveline", "declutch_speed", BC_DIM_SPEED, 0, R_NONNEG, false, 0, &dl->declutch_mps, e))
		return -1;
	if (!(dl->efficiency > 0) || !(dl->efficiency <= 1)) {
		const struct bc_ynode *ef = bc_ytree_get(n, "efficiency");

		bc_err_at(e, &ef->pos, "driveline.efficiency must lie in (0, 1] (got '%s')", ef->value);
		return -1;
	}
	dl->present = true;
	return 0;
}

/* friction.load: every axle's tyres and no static tyre load beyond the peak
 * of mu N (SPEC 4.17), after the loads and the tyres are read. */
int bc_ld_check_peak_load(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	struct bc_vehicle *v = &d->v;
	const struct bc_ynode *l = bc_ytree_get(bc_ytree_get(root, "friction"), "load");
	double peak = bc_friction_peak_load(&v->friction), n[BC_MAX_AXLES];
	size_t k;
	int j;

	for (j = 0; j < v->naxles; j++)
		v->friction.tyres[j] = d->sim.tyres[j] > 0 ? d->sim.tyres[j] : 2;
	for (k = 0; k < v->nloads; k++) {
		bc_static_axle_loads(v, &v->loads[k], n);
		for (j = 0; j < v->naxles; j++)
			if (n[j] / v->friction.tyres[j] > peak) {
				bc_err_at(e, &l->pos,
					  "friction.load: load '%s' puts %.1f N on each tyre of axle '%s', beyond the "
					  "peak of mu N at %.1f N (N_ref (1 - s) / (-2 s)): mu N would fall with load",
					  v->loads[k].name, n[j] / v->friction.tyres[j], v->axle[j].name, peak);
				return -1;
			}
	}
	return 0;
}
