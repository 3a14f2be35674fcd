/* Requirements, the review: key and lockup_risk (SPEC 4.4, 4.10, 4.11). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

int bc_ld_load_requirements(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "name", "load", "mu", "decel" };
	const struct bc_ynode *n = root->type == BC_Y_SEQ ? root : bc_ytree_get(root, "requirements");
	const struct bc_ynode *c, *nm, *ld;
	size_t cnt, i = 0;
	double decel;
	long idx;

	if (!n)
		return 0;
	if (bc_ld_want_type(n, BC_Y_SEQ, "requirements", e))
		return -1;
	cnt = bc_ytree_count(n);
	if (cnt > BC_MAX_REQS) {
		bc_err_at(e, &n->pos, "requirements: too many (at most %d)", BC_MAX_REQS);
		return -1;
	}
	d->has_requirements = true;
	d->reqs = calloc(cnt ? cnt : 1, sizeof *d->reqs);
	if (!d->reqs) {
		bc_err_at(e, &n->pos, "out of memory");
		return -1;
	}
	for (c = n->child; c; c = c->next, i++) {
		struct bc_requirement *r = &d->reqs[i];

		if (bc_ld_want_type(c, BC_Y_MAP, "requirement", e) ||
		    bc_ld_check_keys(c, "requirements", keys, NKEYS(keys), e))
			return -1;
		nm = bc_ytree_get(c, "name");
		ld = bc_ytree_get(c, "load");
		if (!nm || !ld) {
			bc_err_at(e, &c->pos, "requirement: missing key '%s'", nm ? "load" : "name");
			return -1;
		}
		if (bc_ld_scalar_of(nm, e) || bc_ld_scalar_of(ld, e))
			return -1;
		r->name = nm->value;
		idx = bc_vehicle_find_load(&d->v, ld->value);
		if (idx < 0) {
			bc_err_at(e, &ld->pos, "load: no load condition named '%.60s'", ld->value);
			return -1;
		}
		r->load = (size_t)idx;
		if (bc_ld_get_qty(c, "requirement", "mu", BC_DIM_NONE, 0, R_NONNEG, true, 0, &r->mu, e) ||
		    bc_ld_get_qty(c, "requirement", "decel", BC_DIM_ACCEL, 0, R_POS, true, 0, &decel, e))
			return -1;
		r->z = decel / BC_G0;
	}
	d->v.reqs = d->reqs;
	d->v.nreqs = cnt;
	return 0;
}

/* review: {standards: [name, ...]} (names are checked by `check`). */
int bc_ld_load_review(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "standards", "speed", "grade", "stop_speeds", "booster" };
	static const char *const bkeys[] = { "target_decel", "pedal_force" };
	const struct bc_ynode *n, *l, *c, *b;

	if (bc_ld_get_map(root, "review", &n, e))
		return -1;
	if (!n)
		return 0;
	if (bc_ld_check_keys(n, "review", keys, NKEYS(keys), e))
		return -1;
	d->review_has_speed = bc_ytree_get(n, "speed") != NULL;
	d->review_has_grade = bc_ytree_get(n, "grade") != NULL;
	if (bc_ld_get_qty(n, "review", "speed", BC_DIM_SPEED, 0, R_POS, false, 0, &d->review_speed_mps, e) ||
	    bc_ld_get_qty(n, "review", "grade", BC_DIM_NONE, BC_QF_GRADE, R_ANY, false, 0, &d->review_grade, e))
		return -1;
	/* SPEC 4.18: the report's stop speeds and booster target */
	l = bc_ytree_get(n, "stop_speeds");
	if (l) {
		if (bc_ld_want_type(l, BC_Y_SEQ, "review.stop_speeds", e))
			return -1;
		if (!l->child || bc_ytree_count(l) > BC_MAX_REVIEW) {
			bc_err_at(e, &l->pos, "review.stop_speeds: give 1 to %d speeds", BC_MAX_REVIEW);
			return -1;
		}
		for (c = l->child; c; c = c->next) {
			double *x = &d->review_stop_speeds_mps[d->nstop_speeds++];

			if (bc_ld_item_qty(c, "review.stop_speeds", BC_DIM_SPEED, 0, x, e))
				return -1;
			d->review_stop_speed_text[d->nstop_speeds - 1] = c->value;
			if (!(*x > 0)) {
				bc_err_at(e, &c->pos, "review.stop_speeds: a speed must be > 0 (got '%s')", c->value);
				return -1;
			}
		}
	}
	if (bc_ld_get_map(n, "booster", &b, e))
		return -1;
	if (b) {
		d->review_has_booster = true;
		if (bc_ld_check_keys(b, "review.booster", bkeys, NKEYS(bkeys), e) ||
		    bc_ld_get_qty(b, "review.booster", "target_decel", BC_DIM_ACCEL, 0, R_POS, true, 0,
				  &d->review_booster_decel_mps2, e) ||
		    bc_ld_get_qty(b, "review.booster", "pedal_force", BC_DIM_FORCE, 0, R_POS, true, 0,
				  &d->review_booster_pedal_n, e))
			return -1;
		d->review_booster_decel_text = bc_ytree_get(b, "target_decel")->value;
		d->review_booster_pedal_text = bc_ytree_get(b, "pedal_force")->value;
	}
	l = bc_ytree_get(n, "standards");
	if (!l)
		return 0; /* a review without standards: check asks for --standard */
	if (bc_ld_want_type(l, BC_Y_SEQ, "standards", e))
		return -1;
	if (bc_ytree_count(l) > BC_MAX_REVIEW) {
		bc_err_at(e, &l->pos, "standards: at most %d", BC_MAX_REVIEW);
		return -1;
	}
	for (c = l->child; c; c = c->next) {
		if (bc_ld_want_type(c, BC_Y_SCALAR, "standard", e))
			return -1;
		d->review[d->nreview].name = c->value;
		d->review[d->nreview].pos = c->pos;
		d->nreview++;
	}
	return 0;
}


/* source: a string or a list of strings, the file's bibliographic sources
 * (SPEC 4.18). */
int bc_ld_load_source(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	const struct bc_ynode *n = bc_ytree_get(root, "source"), *c;

	if (!n)
		return 0;
	if (n->type == BC_Y_SCALAR) {
		d->source[d->nsource++] = n->value;
		return 0;
	}
	if (n->type != BC_Y_SEQ) {
		bc_err_at(e, &n->pos, "source: expected a string or a list of strings, got %s", bc_ytree_type_name(n->type));
		return -1;
	}
	if (bc_ytree_count(n) > BC_MAX_SOURCES) {
		bc_err_at(e, &n->pos, "source: at most %d entries", BC_MAX_SOURCES);
		return -1;
	}
	for (c = n->child; c; c = c->next) {
		if (c->type != BC_Y_SCALAR) {
			bc_err_at(e, &c->pos, "source: each entry is a string, got %s", bc_ytree_type_name(c->type));
			return -1;
		}
		d->source[d->nsource++] = c->value;
	}
	return 0;
}

/* lockup_risk: {demand: SPEC, road_mu: SPEC}, read by efficiency --lockup-risk. */
int bc_ld_load_lockup_risk(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "demand", "road_mu" };
	const struct bc_ynode *n, *c;

	if (bc_ld_get_map(root, "lockup_risk", &n, e) || (n && bc_ld_check_keys(n, "lockup_risk", keys, 2, e)))
		return -1;
	for (c = n ? n->child : NULL; c; c = c->next) {
		if (bc_ld_scalar_of(c, e))
			return -1;
		if (strcmp(c->key, "demand") == 0) {
			d->risk_demand = c->value;
			d->risk_demand_pos = c->pos;
		} else {
			d->risk_road_mu = c->value;
			d->risk_road_mu_pos = c->pos;
		}
	}
	return 0;
}
