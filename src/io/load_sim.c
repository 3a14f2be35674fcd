/* simulate's keys: wheel inertia, tyres, EBD, ABS (SPEC 4.9). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

static const struct bc_dim DIM_INERTIA = { 2, 1, 0, 0, 0 };      /* kg m^2 */
static const struct bc_dim DIM_PRESSURE_RATE = { -1, 1, -3, 0, 0 }; /* Pa/s */

int bc_ld_load_one_tyre(const struct bc_ynode *n, const char *ctx, struct bc_tyre *t, struct bc_err *e)
{
	static const char *const keys[] = { "model", "a", "mu_ref", "slip_stiffness", "mu_static", "mu_sliding" };
	const struct bc_ynode *m, *a, *c;
	int i;

	if (bc_ld_want_type(n, BC_Y_MAP, ctx, e) || bc_ld_check_keys(n, ctx, keys, NKEYS(keys), e))
		return -1;
	m = bc_ytree_get(n, "model");
	if (!m) {
		bc_err_at(e, &n->pos, "%s: missing key 'model' (pacejka89 or fiala)", ctx);
		return -1;
	}
	if (bc_ld_scalar_of(m, e))
		return -1;
	bc_tyre_default(t);
	if (bc_ld_get_qty(n, ctx, "mu_ref", BC_DIM_NONE, 0, R_POS, false, 1.0, &t->mu_ref, e))
		return -1;
	if (strcmp(m->value, "fiala") == 0) {
		t->model = BC_TYRE_FIALA;
		if (bc_ytree_get(n, "a")) {
			bc_err_at(e, &bc_ytree_get(n, "a")->key_pos, "%s: 'a' belongs to model pacejka89", ctx);
			return -1;
		}
		if (bc_ld_get_qty(n, ctx, "slip_stiffness", BC_DIM_FORCE, 0, R_POS, true, 0, &t->slip_stiffness_n, e) ||
		    bc_ld_get_qty(n, ctx, "mu_static", BC_DIM_NONE, 0, R_POS, true, 0, &t->mu_static, e) ||
		    bc_ld_get_qty(n, ctx, "mu_sliding", BC_DIM_NONE, 0, R_POS, true, 0, &t->mu_sliding, e))
			return -1;
		if (!(t->mu_sliding <= t->mu_static)) {
			bc_err_at(e, &bc_ytree_get(n, "mu_sliding")->pos, "%s: mu_sliding must not exceed mu_static", ctx);
			return -1;
		}
		return 0;
	}
	if (strcmp(m->value, "pacejka89") != 0) {
		bc_err_at(e, &m->pos, "%s: model: expected pacejka89 or fiala, got '%.40s'", ctx, m->value);
		return -1;
	}
	for (i = 0; i < (int)NKEYS(keys); i++)
		if (i >= 3 && bc_ytree_get(n, keys[i])) {
			bc_err_at(e, &bc_ytree_get(n, keys[i])->key_pos, "%s: '%s' belongs to model fiala", ctx, keys[i]);
			return -1;
		}
	a = bc_ytree_get(n, "a");
	if (!a)
		return 0; /* the default coefficients */
	if (bc_ld_want_type(a, BC_Y_SEQ, "a", e))
		return -1;
	for (c = a->child, i = 0; c; c = c->next, i++) {
		if (i >= 10) {
			bc_err_at(e, &c->pos, "%s: a: ten coefficients a1..a10", ctx);
			return -1;
		}
		if (bc_ld_node_qty(c, BC_DIM_NONE, 0, &t->a[i], e))
			return -1;
	}
	if (i != 10) {
		bc_err_at(e, &a->pos, "%s: a: ten coefficients a1..a10 (got %d)", ctx, i);
		return -1;
	}
	return 0;
}

int bc_ld_load_sim(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const ebd_keys[] = { "activate", "rise", "reduce", "reduce_rate", "rise_rate" };
	static const char *const abs_keys[] = { "slip_release", "decel_release", "slip_reapply", "release_rate",
						"reapply_rate", "release_max", "hold", "min_speed", "reapply_step" };
	const struct bc_ynode *ty = bc_ytree_get(root, "tyre"), *n, *tn = bc_ytree_get(root, "tyres");
	struct bc_sim_in *s = &d->sim;
	double tyres[BC_MAX_AXLES] = { 2, 2 };
	bool present;
	int i;

	bc_sim_defaults(s);
	if (bc_ld_get_pair(root, "wheel_inertia", DIM_INERTIA, R_POS, s->inertia, &d->has_wheel_inertia, e))
		return -1;
	if (bc_ld_get_pair(root, "tyres", BC_DIM_NONE, R_POS, tyres, &present, e))
		return -1;
	for (i = 0; i < 2; i++) {
		if (!(tyres[i] >= 1 && tyres[i] <= 16 && tyres[i] <= floor(tyres[i]) && tyres[i] >= floor(tyres[i]))) {
			bc_err_at(e, &tn->pos, "tyres: a whole number of tyres per axle, 1 to 16");
			return -1;
		}
		s->tyres[i] = (int)tyres[i];
	}
	if (ty) {
		const struct bc_ynode *f = ty->type == BC_Y_MAP ? bc_ytree_get(ty, "front") : NULL;

		if (f || (ty->type == BC_Y_MAP && bc_ytree_get(ty, "rear"))) {
			static const char *const keys[] = { "front", "rear" };

			if (bc_ld_check_keys(ty, "tyre", keys, 2, e))
				return -1;
			for (i = 0; i < 2; i++) {
				const struct bc_ynode *c = bc_ytree_get(ty, keys[i]);

				if (!c) {
					bc_err_at(e, &ty->pos, "tyre: give both 'front' and 'rear' (or one tyre for both)");
					return -1;
				}
				if (bc_ld_load_one_tyre(c, i ? "tyre.rear" : "tyre.front", &s->tyre[i], e))
					return -1;
			}
		} else {
			if (bc_ld_load_one_tyre(ty, "tyre", &s->tyre[BC_FRONT], e))
				return -1;
			s->tyre[BC_REAR] = s->tyre[BC_FRONT];
		}
		d->has_tyre = true;
	}
	if (bc_ld_get_map(root, "ebd", &n, e))
		return -1;
	if (n && (bc_ld_check_keys(n, "ebd", ebd_keys, NKEYS(ebd_keys), e) ||
		  bc_ld_get_qty(n, "ebd", "activate", BC_DIM_NONE, 0, R_ANY, false, s->ebd_params.activate,
			  &s->ebd_params.activate, e) ||
		  bc_ld_get_qty(n, "ebd", "rise", BC_DIM_NONE, 0, R_ANY, false, s->ebd_params.rise, &s->ebd_params.rise, e) ||
		  bc_ld_get_qty(n, "ebd", "reduce", BC_DIM_NONE, 0, R_ANY, false, s->ebd_params.reduce,
			  &s->ebd_params.reduce, e) ||
		  bc_ld_get_qty(n, "ebd", "reduce_rate", DIM_PRESSURE_RATE, 0, R_POS, false, s->ebd_params.reduce_rate,
			  &s->ebd_params.reduce_rate, e) ||
		  bc_ld_get_qty(n, "ebd", "rise_rate", DIM_PRESSURE_RATE, 0, R_POS, false, s->ebd_params.rise_rate,
			  &s->ebd_params.rise_rate, e)))
		return -1;
	if (n && !(s->ebd_params.reduce < s->ebd_params.activate && s->ebd_params.activate < 0 &&
		   s->ebd_params.rise > 0)) {
		bc_err_at(e, &n->pos, "ebd: want reduce < activate < 0 < rise (the report's -35, -7, 17)");
		return -1;
	}
	if (bc_ld_get_map(root, "abs", &n, e))
		return -1;
	if (n) {
		struct bc_abs *a = &s->abs_params;

		if (bc_ld_check_keys(n, "abs", abs_keys, NKEYS(abs_keys), e) ||
		    bc_ld_get_qty(n, "abs", "slip_release", BC_DIM_NONE, 0, R_ANY, false, a->slip_release, &a->slip_release, e) ||
		    bc_ld_get_qty(n, "abs", "decel_release", BC_DIM_ACCEL, 0, R_POS, false, a->decel_release, &a->decel_release, e) ||
		    bc_ld_get_qty(n, "abs", "slip_reapply", BC_DIM_NONE, 0, R_ANY, false, a->slip_reapply, &a->slip_reapply, e) ||
		    bc_ld_get_qty(n, "abs", "release_rate", DIM_PRESSURE_RATE, 0, R_POS, false, a->release_rate,
			    &a->release_rate, e) ||
		    bc_ld_get_qty(n, "abs", "reapply_rate", DIM_PRESSURE_RATE, 0, R_POS, false, a->reapply_rate,
			    &a->reapply_rate, e) ||
		    bc_ld_get_qty(n, "abs", "release_max", BC_DIM_TIME, 0, R_POS, false, a->release_max_s, &a->release_max_s, e) ||
		    bc_ld_get_qty(n, "abs", "hold", BC_DIM_TIME, 0, R_NONNEG, false, a->hold_s, &a->hold_s, e) ||
		    bc_ld_get_qty(n, "abs", "min_speed", BC_DIM_SPEED, 0, R_NONNEG, false, a->min_speed, &a->min_speed, e) ||
		    bc_ld_get_qty(n, "abs", "reapply_step", BC_DIM_NONE, 0, R_UNIT_CLOSED, false, a->reapply_step,
			    &a->reapply_step, e))
			return -1;
		if (!(a->slip_release < a->slip_reapply && a->slip_reapply < 0)) {
			bc_err_at(e, &n->pos, "abs: want slip_release < slip_reapply < 0 (slip is negative in braking)");
			return -1;
		}
	}
	return 0;
}
