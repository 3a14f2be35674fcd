/* The axles: each one's brakes (disc, drum, S-cam, spring brakes) and response (SPEC 2, 4.5, 4.8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

static int load_response_pair(const struct bc_ynode *n, const char *ctx, struct bc_response *r,
			      struct bc_err *e)
{
	static const char *const keys[] = { "clearance_time", "rise_time" };

	if (bc_ld_want_type(n, BC_Y_MAP, ctx, e) || bc_ld_check_keys(n, ctx, keys, NKEYS(keys), e))
		return -1;
	return bc_ld_get_qty(n, ctx, "clearance_time", BC_DIM_TIME, 0, R_NONNEG, false, 0, &r->clearance_s, e) ||
	       bc_ld_get_qty(n, ctx, "rise_time", BC_DIM_TIME, 0, R_NONNEG, false, 0, &r->rise_s, e);
}

int bc_ld_load_response(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	const struct bc_ynode *n, *f, *r;
	struct bc_response rs[BC_NSUPPORTS] = { { 0, 0 }, { 0, 0 } };
	int j;

	if (bc_ld_get_map(root, "response", &n, e))
		return -1;
	if (!n)
		return 0;
	f = bc_ytree_get(n, "front");
	r = bc_ytree_get(n, "rear");
	if (f || r) {
		static const char *const keys[] = { "front", "rear" };

		if (bc_ld_check_keys(n, "response", keys, 2, e))
			return -1;
		if (!f || !r) {
			bc_err_at(e, &n->pos, "response: per-axle response needs both 'front' and 'rear'");
			return -1;
		}
		d->v.per_axle_response = true;
		if (load_response_pair(f, "response.front", &rs[BC_FRONT], e) ||
		    load_response_pair(r, "response.rear", &rs[BC_REAR], e))
			return -1;
	} else {
		if (load_response_pair(n, "response", &rs[BC_FRONT], e))
			return -1;
		rs[BC_REAR] = rs[BC_FRONT];
	}
	/* front: the first support's axles; rear: the second's */
	for (j = 0; j < d->v.naxles; j++)
		d->v.axle[j].response = rs[d->v.axle[j].support];
	return 0;
}

/* S-cam geometry: every key but the optional ones, lengths >= 0 (the
 * denominators of eq 6-8 are checked by the model), angles in order. */
static int load_scam(const struct bc_ynode *s, const char *sctx, const char *const *keys, const bool *optional,
		     const struct bc_dim *const *dims, double *const *dst, size_t nk, struct bc_axle *a,
		     struct bc_err *e)
{
	struct bc_scam *g = &a->scam;
	const struct bc_ynode *n;
	size_t i;

	if (bc_ld_check_keys(s, sctx, keys, nk, e))
		return -1;
	g->efficiency = 1.0;
	g->variant = BC_SCAM_SEED;
	for (i = 0; i < nk; i++) {
		n = bc_ytree_get(s, keys[i]);
		if (!n) {
			if (!optional[i]) {
				bc_err_at(e, &s->pos, "%s: missing key '%s'", sctx, keys[i]);
				return -1;
			}
			continue;
		}
		if (!dims[i]) { /* scam_variant */
			if (bc_ld_scalar_of(n, e))
				return -1;
			if (strcmp(n->value, "seed") == 0)
				g->variant = BC_SCAM_SEED;
			else if (strcmp(n->value, "lining-friction") == 0)
				g->variant = BC_SCAM_LINING_FRICTION;
			else {
				bc_err_at(e, &n->pos, "scam_variant: expected seed or lining-friction, got '%.40s'",
					  n->value);
				return -1;
			}
			continue;
		}
		if (bc_ld_node_qty(n, *dims[i], 0, dst[i], e) ||
		    bc_ld_check_range(n, *dst[i], bc_dim_eq(*dims[i], BC_DIM_ANGLE) ? R_ANY : R_NONNEG, e))
			return -1;
		if (strcmp(keys[i], "efficiency") == 0 && bc_ld_check_range(n, *dst[i], R_UNIT_CLOSED, e))
			return -1;
	}
	if (!(g->theta1 < g->theta2) || !(g->psi[0] <= g->psi[1]) || !(g->psi[1] <= g->psi[2]) ||
	    !(g->psi[2] <= g->psi[3])) {
		bc_err_at(e, &s->pos, "%s: angles must increase: theta1 < theta2, psi1 <= psi2 <= psi3 <= psi4", sctx);
		return -1;
	}
	if (!(g->drum_radius_m > 0) || !(g->lining_width_m > 0) || !(g->chamber_d_m > 0) || !(g->lever_arm_m > 0) ||
	    !(g->lining_mu > 0) || !(g->cam_base_d_m / 2 + g->cam_roller_mu * g->cam_roller_arm_m > 0)) {
		bc_err_at(e, &s->pos, "%s: drum_radius, lining_width, chamber_diameter, lever_arm, lining_friction "
			  "and the cam's base diameter must be > 0", sctx);
		return -1;
	}
	a->has_scam = true;
	return 0;
}

static int load_shoes(const struct bc_ynode *ax, const char *ctx, struct bc_axle *a, struct bc_err *e)
{
	static const char *const drum_keys[] = { "layout", "actuation_arm", "normal_arm", "friction_arm",
						 "lining_friction" };
	/* [Mining truck] eq 1-10 geometry (SPEC 4.8), with where each key goes. */
	static const char *const scam_keys[] = {
		"lining_width", "groove_width", "drum_radius", "theta1", "theta2", "psi1", "psi2",
		"psi3", "psi4", "leading_normal_arm", "trailing_normal_arm", "leading_friction_arm",
		"trailing_friction_arm", "pivot_distance", "chamber_diameter", "lever_arm",
		"cam_base_diameter", "cam_roller_friction", "cam_roller_arm", "lining_friction",
		"efficiency", "scam_variant" };
	/* optional: the groove (absent = none) and eta (default 1) */
	static const bool scam_optional[] = {
		false, true, false, false, false, true, true, true, true, false, false, false, false,
		false, false, false, false, false, false, false, true, true };
	static const struct bc_dim *const scam_dims[] = {
		&BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_ANGLE, &BC_DIM_ANGLE,
		&BC_DIM_ANGLE, &BC_DIM_ANGLE, &BC_DIM_ANGLE, &BC_DIM_ANGLE, &BC_DIM_LENGTH,
		&BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_LENGTH,
		&BC_DIM_LENGTH, &BC_DIM_LENGTH, &BC_DIM_NONE, &BC_DIM_LENGTH, &BC_DIM_NONE,
		&BC_DIM_NONE, NULL };
	struct bc_scam *g = &a->scam;
	double *const scam_dst[] = {
		&g->lining_width_m, &g->groove_width_m, &g->drum_radius_m, &g->theta1, &g->theta2,
		&g->psi[0], &g->psi[1], &g->psi[2], &g->psi[3], &g->m_e_m, &g->m_t_m, &g->n_e_m,
		&g->n_t_m, &g->pivot_m, &g->chamber_d_m, &g->lever_arm_m, &g->cam_base_d_m,
		&g->cam_roller_mu, &g->cam_roller_arm_m, &g->lining_mu, &g->efficiency, NULL };
	const struct bc_ynode *s, *lay;
	char sctx[64];

	if (bc_ld_get_map(ax, "shoes", &s, e))
		return -1;
	if (!s)
		return 0;
	snprintf(sctx, sizeof sctx, "%s.shoes", ctx);
	if (a->type == BC_BRAKE_SCAM)
		return load_scam(s, sctx, scam_keys, scam_optional, scam_dims, scam_dst, NKEYS(scam_keys), a, e);
	if (a->type != BC_BRAKE_DRUM) {
		bc_err_at(e, &s->pos, "%s: shoes belong to 'type: drum' or 's-cam-drum'", sctx);
		return -1;
	}
	if (bc_ld_check_keys(s, sctx, drum_keys, NKEYS(drum_keys), e))
		return -1;
	a->has_shoes = true;
	a->shoes.layout = BC_SHOES_LEADING_TRAILING;
	lay = bc_ytree_get(s, "layout");
	if (lay) {
		if (bc_ld_scalar_of(lay, e))
			return -1;
		if (strcmp(lay->value, "leading-trailing") == 0)
			a->shoes.layout = BC_SHOES_LEADING_TRAILING;
		else if (strcmp(lay->value, "two-leading") == 0)
			a->shoes.layout = BC_SHOES_TWO_LEADING;
		else if (strcmp(lay->value, "two-trailing") == 0)
			a->shoes.layout = BC_SHOES_TWO_TRAILING;
		else {
			bc_err_at(e, &lay->pos,
				  "layout: expected leading-trailing, two-leading or two-trailing, got '%.40s'",
				  lay->value);
			return -1;
		}
	}
	return bc_ld_get_qty(s, sctx, "actuation_arm", BC_DIM_LENGTH, 0, R_POS, true, 0, &a->shoes.e_m, e) ||
	       bc_ld_get_qty(s, sctx, "normal_arm", BC_DIM_LENGTH, 0, R_POS, true, 0, &a->shoes.m_m, e) ||
	       bc_ld_get_qty(s, sctx, "friction_arm", BC_DIM_LENGTH, 0, R_NONNEG, true, 0, &a->shoes.n_m, e) ||
	       bc_ld_get_qty(s, sctx, "lining_friction", BC_DIM_NONE, 0, R_POS, true, 0, &a->shoes.lining_mu, e);
}

/* brakes.AXLE.emergency: the spring brake's torque per brake and response. */
static int load_spring(const struct bc_ynode *ax, const char *ctx, struct bc_axle *a, struct bc_err *e)
{
	static const char *const keys[] = { "torque", "clearance_time", "rise_time" };
	const struct bc_ynode *n;
	char ectx[48];

	if (bc_ld_get_map(ax, "emergency", &n, e))
		return -1;
	if (!n)
		return 0;
	snprintf(ectx, sizeof ectx, "%s.emergency", ctx);
	a->spring.present = true;
	return bc_ld_check_keys(n, ectx, keys, NKEYS(keys), e) ||
	       bc_ld_get_qty(n, ectx, "torque", BC_DIM_ENERGY, 0, R_POS, true, 0, &a->spring.torque_nm, e) ||
	       bc_ld_get_qty(n, ectx, "clearance_time", BC_DIM_TIME, 0, R_NONNEG, false, 0,
		       &a->spring.response.clearance_s, e) ||
	       bc_ld_get_qty(n, ectx, "rise_time", BC_DIM_TIME, 0, R_NONNEG, false, 0, &a->spring.response.rise_s, e);
}

/* One axle's brake spec (SPEC 2, 4.5), at brakes.AXLE or axles[i].brakes. */
static int load_brake_spec(const struct bc_ynode *ax, const char *ctx, struct bc_axle *a, struct bc_err *e)
{
	static const char *const keys[] = { "count", "gain", "type", "piston_diameter", "pistons",
					    "effective_radius", "pad_friction", "brake_factor", "shoes",
					    "pushout_pressure", "emergency", "chamber_volume", "thermal" };
	const struct bc_ynode *tn, *gn;
	enum bc_status st;

	if (bc_ld_want_type(ax, BC_Y_MAP, ctx, e) || bc_ld_check_keys(ax, ctx, keys, NKEYS(keys), e) ||
	    bc_ld_get_int(ax, "count", 0, 16, 2, &a->count, e) ||
	    bc_ld_get_qty(ax, ctx, "pushout_pressure", BC_DIM_PRESSURE, 0, R_NONNEG, false, 0, &a->pushout_pa, e) ||
	    bc_ld_get_qty(ax, ctx, "chamber_volume", BC_DIM_VOLUME, 0, R_NONNEG, false, 0, &a->chamber_volume_m3, e))
		return -1;
	if (load_spring(ax, ctx, a, e))
		return -1;
	tn = bc_ytree_get(ax, "type");
	gn = bc_ytree_get(ax, "gain");
	a->type = BC_BRAKE_GAIN;
	a->brake_factor = BC_NAN;
	a->gain_geometry_m3 = BC_NAN;
	if (tn) {
		if (bc_ld_scalar_of(tn, e))
			return -1;
		if (strcmp(tn->value, "disc") == 0)
			a->type = BC_BRAKE_DISC;
		else if (strcmp(tn->value, "drum") == 0)
			a->type = BC_BRAKE_DRUM;
		else if (strcmp(tn->value, "s-cam-drum") == 0)
			a->type = BC_BRAKE_SCAM;
		else {
			bc_err_at(e, &tn->pos, "type: expected disc, drum or s-cam-drum, got '%.40s'", tn->value);
			return -1;
		}
	}
	if (load_shoes(ax, ctx, a, e))
		return -1;
	if (gn) {
		if (a->type == BC_BRAKE_DISC || a->type == BC_BRAKE_DRUM) {
			if (bc_ytree_get(ax, "piston_diameter") || bc_ytree_get(ax, "effective_radius")) {
				bc_err_at(e, &gn->pos, "%s: give 'gain' or the components, not both", ctx);
				return -1;
			}
		}
		if (a->type != BC_BRAKE_SCAM)
			a->type = BC_BRAKE_GAIN;
		if (bc_ld_node_qty(gn, BC_DIM_GAIN, 0, &a->gain_m3, e) || bc_ld_check_range(gn, a->gain_m3, R_NONNEG, e))
			return -1;
		if (a->has_scam && bc_axle_resolve(a) != BC_OK) {
			bc_err_at(e, &ax->pos, "%s.shoes: the S-cam geometry gives no positive torque "
				  "(a shoe would self-lock: a normal arm <= friction x friction arm)", ctx);
			return -1;
		}
		return bc_ld_get_qty(ax, ctx, "brake_factor", BC_DIM_NONE, 0, R_POS, false, BC_NAN,
			       &a->brake_factor, e);
	}
	if (a->type == BC_BRAKE_GAIN) {
		bc_err_at(e, &ax->pos, "%s: give 'gain', or 'type: disc' or 'type: drum' with components", ctx);
		return -1;
	}
	if (a->type == BC_BRAKE_SCAM) {
		if (!a->has_scam) {
			bc_err_at(e, &ax->pos, "%s: an s-cam-drum needs 'gain' or its geometry under 'shoes'", ctx);
			return -1;
		}
		a->gain_m3 = BC_NAN;
		if (bc_axle_resolve(a) != BC_OK) {
			bc_err_at(e, &ax->pos, "%s.shoes: the S-cam geometry gives no positive torque "
				  "(a shoe would self-lock: a normal arm <= friction x friction arm)", ctx);
			return -1;
		}
		return 0;
	}
	if (bc_ld_get_qty(ax, ctx, "piston_diameter", BC_DIM_LENGTH, 0, R_POS, true, 0, &a->piston_diameter_m, e) ||
	    bc_ld_get_int(ax, "pistons", 1, 16, 1, &a->pistons, e) ||
	    bc_ld_get_qty(ax, ctx, "effective_radius", BC_DIM_LENGTH, 0, R_POS, true, 0, &a->effective_radius_m, e) ||
	    bc_ld_get_qty(ax, ctx, "brake_factor", BC_DIM_NONE, 0, R_POS, false, BC_NAN, &a->brake_factor, e))
		return -1;
	if (a->type == BC_BRAKE_DISC && isnan(a->brake_factor) &&
	    bc_ld_get_qty(ax, ctx, "pad_friction", BC_DIM_NONE, 0, R_POS, true, 0, &a->pad_friction, e))
		return -1;
	if (a->type == BC_BRAKE_DRUM && isnan(a->brake_factor) && !a->has_shoes) {
		bc_err_at(e, &ax->pos, "%s: a drum needs 'shoes' or 'brake_factor'", ctx);
		return -1;
	}
	st = bc_axle_resolve(a);
	if (st != BC_OK) {
		if (a->type == BC_BRAKE_DRUM)
			bc_err_at(e, &ax->pos, "%s: the leading shoe is self-locking (normal_arm <= lining_friction * friction_arm)", ctx);
		else
			bc_err_at(e, &ax->pos, "%s: brake gain out of range", ctx);
		return -1;
	}
	return 0;
}

static int load_axle(const struct bc_ynode *brakes, const char *which, struct bc_axle *a,
		     struct bc_err *e)
{
	const struct bc_ynode *ax = bc_ytree_get(brakes, which);
	char ctx[32];

	snprintf(ctx, sizeof ctx, "brakes.%s", which);
	if (!ax) {
		bc_err_at(e, &brakes->pos, "brakes: missing key '%s'", which);
		return -1;
	}
	return load_brake_spec(ax, ctx, a, e);
}

int bc_ld_load_brakes(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "front", "rear" };
	const struct bc_ynode *b = bc_ytree_get(root, "brakes"), *p;

	if (!b) {
		bc_err_at(e, &root->pos, "missing key 'brakes'");
		return -1;
	}
	if (bc_ld_want_type(b, BC_Y_MAP, "brakes", e) || bc_ld_check_keys(b, "brakes", keys, 2, e) ||
	    load_axle(b, "front", &d->v.axle[BC_FRONT], e) || load_axle(b, "rear", &d->v.axle[BC_REAR], e))
		return -1;
	if (bc_ld_get_map(root, "proportioning", &p, e))
		return -1;
	return p ? bc_ld_load_valve(p, d, e) : 0;
}

/* ---- the axles form (SPEC 4.14) ---- */

/* axles: [{name, position, tire_radius, brakes, ...}] front to rear, in place
 * of wheelbase, tire_radius and brakes. Two lone axles so far: groups and a
 * third axle are refused with a located error. */
/* One group's keys (SPEC 4.14): share, load_transfer or a walking beam. The
 * group's axles are d->v.axle[first .. first + n). */
static int load_group(const struct bc_ynode *g, struct bc_vehicle_doc *d, int first, int n, struct bc_err *e)
{
	static const char *const keys[] = { "share", "load_transfer", "suspension", "pivot_height" };
	const struct bc_ynode *sh = bc_ytree_get(g, "share"), *lt = bc_ytree_get(g, "load_transfer");
	const struct bc_ynode *su = bc_ytree_get(g, "suspension"), *hp = bc_ytree_get(g, "pivot_height"), *k;
	struct bc_axle *ax = &d->v.axle[first];
	char ctx[96];
	double sum = 0;
	int j;

	snprintf(ctx, sizeof ctx, "groups.%s", g->key);
	if (bc_ld_want_type(g, BC_Y_MAP, ctx, e) || bc_ld_check_keys(g, ctx, keys, NKEYS(keys), e))
		return -1;
	for (j = 0; j < n; j++) {
		ax[j].share = 1.0 / n;
		ax[j].transfer_c = 0;
	}
	if (sh) {
		if (bc_ld_want_type(sh, BC_Y_SEQ, "share", e))
			return -1;
		for (j = 0, k = sh->child; k; k = k->next, j++) {
			if (j == n) {
				bc_err_at(e, &k->pos, "share: one value per axle of group '%s' (%d)", g->key, n);
				return -1;
			}
			if (bc_ld_node_qty(k, BC_DIM_NONE, 0, &ax[j].share, e) || bc_ld_check_range(k, ax[j].share, R_UNIT_OPEN, e))
				return -1;
			sum += ax[j].share;
		}
		if (j != n || fabs(sum - 1) > 1e-6) {
			bc_err_at(e, &sh->pos, "share: %d values, one per axle of group '%s', that sum to 1 (got %d summing "
				  "to %.6g)", n, g->key, j, sum);
			return -1;
		}
	}
	if (su) {
		if (bc_ld_scalar_of(su, e))
			return -1;
		if (strcmp(su->value, "walking-beam") == 0) {
			double h;

			if (lt) {
				bc_err_at(e, &lt->key_pos, "load_transfer: a walking beam's comes from its pivot height "
					  "(C = h_p / s): not both");
				return -1;
			}
			if (n != 2) {
				bc_err_at(e, &su->pos, "suspension: a walking beam joins two axles (group '%s' has %d)",
					  g->key, n);
				return -1;
			}
			if (!hp) {
				bc_err_at(e, &g->pos, "%s: a walking beam needs 'pivot_height'", ctx);
				return -1;
			}
			if (bc_ld_node_qty(hp, BC_DIM_LENGTH, 0, &h, e) || bc_ld_check_range(hp, h, R_NONNEG, e))
				return -1;
			ax[0].transfer_c = bc_walking_beam_c(h, ax[1].position_m - ax[0].position_m);
			ax[1].transfer_c = -ax[0].transfer_c;
			return 0;
		}
		if (strcmp(su->value, "air") != 0 && strcmp(su->value, "none") != 0) {
			bc_err_at(e, &su->pos, "suspension: expected walking-beam, air or none (got '%.20s')", su->value);
			return -1;
		}
	}
	if (hp) {
		bc_err_at(e, &hp->key_pos, "pivot_height: only with 'suspension: walking-beam'");
		return -1;
	}
	if (!lt)
		return 0;
	if (lt->type != BC_Y_SEQ) {
		double C;

		if (n != 2) {
			bc_err_at(e, &lt->pos, "load_transfer: group '%s' has %d axles: give a list of c_j that sums to 0",
				  g->key, n);
			return -1;
		}
		if (bc_ld_node_qty(lt, BC_DIM_NONE, 0, &C, e) || bc_ld_check_range(lt, C, R_UNIT_OPEN_SIGNED, e))
			return -1;
		ax[0].transfer_c = C;
		ax[1].transfer_c = 0.0 - C; /* +0 for C = 0 */
		return 0;
	}
	sum = 0;
	for (j = 0, k = lt->child; k; k = k->next, j++) {
		if (j == n) {
			bc_err_at(e, &k->pos, "load_transfer: one c_j per axle of group '%s' (%d)", g->key, n);
			return -1;
		}
		if (bc_ld_node_qty(k, BC_DIM_NONE, 0, &ax[j].transfer_c, e) ||
		    bc_ld_check_range(k, ax[j].transfer_c, R_UNIT_OPEN_SIGNED, e))
			return -1;
		sum += ax[j].transfer_c;
	}
	if (j != n || fabs(sum) > 1e-9) {
		bc_err_at(e, &lt->pos, "load_transfer: %d values c_j, one per axle of group '%s', that sum to 0 (got %d "
			  "summing to %.6g)", n, g->key, j, sum);
		return -1;
	}
	return 0;
}

/* An axle list and its groups (SPEC 4.14), as axles first.. of unit `unit`
 * resting on nsup supports of its own (2; 1 for a unit on a fifth wheel or
 * hitch, whose axles are then its second support). pfx prefixes the paths
 * in messages ("" or "units.NAME."). Sets *count. */
int bc_ld_axle_nodes(const struct bc_ynode *l, const struct bc_ynode *gs, struct bc_vehicle_doc *d, int first, int unit,
		     int nsup_want, const char *pfx, int *count, struct bc_err *e)
{
	static const char *const keys[] = { "name", "position", "tire_radius", "brakes", "group", "tyres",
					    "wheel_inertia", "tyre", "response", "circuit" };
	const struct bc_ynode *gnode[BC_MAX_AXLES] = { NULL }, *cnode[BC_MAX_AXLES] = { NULL }, *c, *k;
	struct bc_vehicle *v = &d->v;
	int i = first, j, nsup = 0, s0 = 2 - nsup_want;

	if (bc_ld_want_type(l, BC_Y_SEQ, "axles", e) || (gs && bc_ld_want_type(gs, BC_Y_MAP, "groups", e)))
		return -1;
	for (c = l->child; c; c = c->next, i++) {
		struct bc_axle *a = &v->axle[i < BC_MAX_AXLES ? i : 0];
		const struct bc_ynode *nm, *b;
		char ctx[160];

		if (i == BC_MAX_AXLES) {
			bc_err_at(e, &c->pos, "axles: at most %d axles%s", BC_MAX_AXLES, first ? " in the combination" : "");
			return -1;
		}
		if (bc_ld_want_type(c, BC_Y_MAP, "axle", e) || bc_ld_check_keys(c, "axles", keys, NKEYS(keys), e))
			return -1;
		if (bc_ld_get_name(c, "axles", "an axle", &nm, e))
			return -1;
		for (j = 0; j < i; j++)
			if (strcmp(nm->value, v->axle[j].name) == 0) {
				bc_err_at(e, &nm->pos, "name: axle '%s' given twice%s", nm->value,
					  j < first ? " (axle names are unique across the combination)" : "");
				return -1;
			}
		if (gs && bc_ytree_get(gs, nm->value)) {
			bc_err_at(e, &nm->pos, "name: '%s' names a group as well (axle and group names are unique)",
				  nm->value);
			return -1;
		}
		a->name = nm->value;
		a->group = NULL;
		a->unit = unit;
		snprintf(ctx, sizeof ctx, "%saxles.%s", pfx, nm->value);
		if ((k = bc_ytree_get(c, "group"))) {
			if (bc_ld_scalar_of(k, e))
				return -1;
			if (!gs || !bc_ytree_get(gs, k->value)) {
				bc_err_at(e, &k->pos, "group: no group '%.40s' under 'groups'", k->value);
				return -1;
			}
			a->group = k->value;
			gnode[i - first] = k;
		}
		if (bc_ld_get_qty(c, ctx, "position", BC_DIM_LENGTH, 0, R_ANY, true, 0, &a->position_m, e) ||
		    bc_ld_get_qty(c, ctx, "tire_radius", BC_DIM_LENGTH, 0, R_POS, true, 0, &a->tire_radius_m, e))
			return -1;
		if (i > first && !(a->position_m > v->axle[i - 1].position_m)) {
			k = bc_ytree_get(c, "position");
			bc_err_at(e, &k->pos, "position: axles go front to rear, each behind the one before (got '%s')",
				  k->value);
			return -1;
		}
		b = bc_ytree_get(c, "brakes");
		if (!b) {
			bc_err_at(e, &c->pos, "%s: missing key 'brakes'", ctx);
			return -1;
		}
		snprintf(ctx, sizeof ctx, "%saxles.%s.brakes", pfx, nm->value);
		if (bc_ld_want_type(b, BC_Y_MAP, ctx, e) || load_brake_spec(b, ctx, a, e))
			return -1;
		cnode[i - first] = bc_ytree_get(c, "circuit");
		/* supports: a lone axle is one, a group's axles (one after another) another */
		if (i == first || !a->group || !v->axle[i - 1].group || strcmp(a->group, v->axle[i - 1].group) != 0) {
			for (j = first; a->group && j < i; j++)
				if (v->axle[j].group && strcmp(v->axle[j].group, a->group) == 0) {
					bc_err_at(e, &gnode[i - first]->pos, "group: the axles of group '%s' follow one another",
						  a->group);
					return -1;
				}
			if (++nsup > nsup_want) {
				if (nsup_want == 2)
					bc_err_at(e, &c->pos, "axles: '%s' would be a third support: a vehicle rests on two "
						  "(group the axles of a bogie under 'groups')", nm->value);
				else
					bc_err_at(e, &c->pos, "axles: '%s' would be a third support: a unit on a fifth wheel or "
						  "hitch rests on it and on one support of its own (group its axles under "
						  "'groups')", nm->value);
				return -1;
			}
		}
		a->support = s0 + nsup - 1;
	}
	*count = i - first;
	if (nsup != nsup_want) {
		bc_err_at(e, &l->pos, "axles: %s rests on %d support%s of its own: give %s (got %d)",
			  nsup_want == 2 ? "a vehicle" : "a unit on a fifth wheel or hitch", nsup_want,
			  nsup_want == 1 ? "" : "s", nsup_want == 2 ? "two lone axles or groups" : "one lone axle or group",
			  nsup);
		return -1;
	}
	/* every group has two or more axles, and every group is used */
	if (gs)
		for (k = gs->child; k; k = k->next) {
			int g1 = -1, n = 0;

			for (j = first; j < i; j++)
				if (v->axle[j].group && strcmp(v->axle[j].group, k->key) == 0) {
					if (g1 < 0)
						g1 = j;
					n++;
				}
			if (n < 2) {
				bc_err_at(e, &k->key_pos, "groups: '%s' has %d axle%s: a group joins two or more (a lone axle "
					  "needs none)", k->key, n, n == 1 ? "" : "s");
				return -1;
			}
			if (load_group(k, d, g1, n, e))
				return -1;
		}
	for (j = first; j < i; j++) {
		struct bc_axle *a = &v->axle[j];

		if (!a->group) {
			a->share = 1;
			a->transfer_c = 0;
		}
		/* the first support's axles front, the rest rear (a combination:
		 * the lead unit's first support front) */
		a->circuit = unit == 0 ? a->support : BC_REAR;
		a->valved = a->circuit == BC_REAR;
		if (cnode[j - first]) {
			if (bc_ld_scalar_of(cnode[j - first], e))
				return -1;
			if (strcmp(cnode[j - first]->value, "front") == 0)
				a->circuit = BC_FRONT;
			else if (strcmp(cnode[j - first]->value, "rear") == 0)
				a->circuit = BC_REAR;
			else {
				bc_err_at(e, &cnode[j - first]->pos, "circuit: expected front or rear (got '%.20s')",
					  cnode[j - first]->value);
				return -1;
			}
		}
	}
	return 0;
}

/* The axles form (SPEC 4.14): the axle list front to rear, the groups, and
 * the two supports they make. */
int bc_ld_load_axle_list(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const form2[] = { "wheelbase", "tire_radius", "brakes" };
	static const char *const sim_keys[] = { "wheel_inertia", "tyres", "tyre" };
	const struct bc_ynode *l = bc_ytree_get(root, "axles"), *k;
	struct bc_vehicle *v = &d->v;
	size_t q;

	for (q = 0; q < NKEYS(form2); q++)
		if ((k = bc_ytree_get(root, form2[q]))) {
			bc_err_at(e, &k->key_pos, "'%s' belongs to the two-axle form: with 'axles', the axles' positions, "
				  "tyre radii and brakes take its place (both forms at once)", form2[q]);
			return -1;
		}
	for (q = 0; q < NKEYS(sim_keys); q++)
		if ((k = bc_ytree_get(root, sim_keys[q]))) {
			bc_err_at(e, &k->pos, "with 'axles', '%s' goes on each axle", sim_keys[q]);
			return -1;
		}
	if (bc_ld_axle_nodes(l, bc_ytree_get(root, "groups"), d, 0, 0, 2, "", &v->naxles, e))
		return -1;
	if (bc_supports_resolve(v) != BC_OK) {
		bc_err_at(e, &l->pos, "axles: the supports do not resolve (positions, shares or load transfer)");
		return -1;
	}
	d->axles_form = true;
	return 0;
}

/* Per-axle response and simulate keys of one axle list, axles first.. */
static int axle_extras_of(const struct bc_ynode *l, struct bc_vehicle_doc *d, int first, int *inertia, int *any_resp,
			  struct bc_err *e)
{
	const struct bc_ynode *c = l->child, *k;
	int i;

	for (i = first; c && i < d->v.naxles; c = c->next, i++) {
		struct bc_axle *a = &d->v.axle[i];
		char ctx[96];

		snprintf(ctx, sizeof ctx, "axles.%s.response", a->name);
		if ((k = bc_ytree_get(c, "response"))) {
			if (bc_ld_want_type(k, BC_Y_MAP, ctx, e) || load_response_pair(k, ctx, &a->response, e))
				return -1;
			(*any_resp)++;
		}
		snprintf(ctx, sizeof ctx, "axles.%s", a->name);
		if ((k = bc_ytree_get(c, "wheel_inertia"))) {
			static const struct bc_dim DIM_INERTIA = { 2, 1, 0, 0, 0 }; /* kg m^2 */

			if (bc_ld_node_qty(k, DIM_INERTIA, 0, &d->sim.inertia[i], e) ||
			    bc_ld_check_range(k, d->sim.inertia[i], R_POS, e))
				return -1;
			(*inertia)++;
		}
		if (bc_ld_get_int(c, "tyres", 1, 16, 2, &d->sim.tyres[i], e))
			return -1;
		if ((k = bc_ytree_get(c, "tyre"))) {
			snprintf(ctx, sizeof ctx, "axles.%s.tyre", a->name);
			if (bc_ld_load_one_tyre(k, ctx, &d->sim.tyre[i], e))
				return -1;
			d->has_tyre = true;
		}
	}
	return 0;
}

/* Per-axle response and simulate keys of the axles form (every unit's
 * axles in a combination), after the top-level response and simulate's
 * defaults. */
int bc_ld_load_axle_extras(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	int inertia = 0, any_resp = 0, u;

	if (d->units_form) {
		const struct bc_ynode *c = bc_ytree_get(root, "units")->child;

		for (u = 0; c && u < d->v.nunits; c = c->next, u++)
			if (axle_extras_of(bc_ytree_get(c, "axles"), d, d->v.unit[u].first, &inertia, &any_resp, e))
				return -1;
	} else if (axle_extras_of(bc_ytree_get(root, "axles"), d, 0, &inertia, &any_resp, e)) {
		return -1;
	}
	if (any_resp)
		d->v.per_axle_response = true;
	if (inertia > 0 && inertia < d->v.naxles) {
		bc_err_at(e, &root->pos, "axles: give wheel_inertia on every axle or on none");
		return -1;
	}
	d->has_wheel_inertia = inertia == d->v.naxles;
	return 0;
}
