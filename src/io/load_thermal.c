/* The brake thermal keys (SPEC 4.16): `thermal:` inside each axle's brake
 * spec, and the top-level `ambient_temperature`, `category` and `max_speed`. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

static const char *const category_names[] = { [BC_CAT_M1] = "M1", [BC_CAT_M2] = "M2", [BC_CAT_M3] = "M3",
					      [BC_CAT_N1] = "N1", [BC_CAT_N2] = "N2", [BC_CAT_N3] = "N3" };

const char *bc_category_name(int cat)
{
	return cat > BC_CAT_NONE && cat <= BC_CAT_N3 ? category_names[cat] : NULL;
}

int bc_category_parse(const char *s)
{
	int i;

	for (i = BC_CAT_M1; i <= BC_CAT_N3; i++)
		if (strcmp(s, category_names[i]) == 0)
			return i;
	return BC_CAT_NONE;
}

/* [[T, value], ...]: temperatures strictly increasing, values > 0. */
static int load_fade(const struct bc_ynode *n, const char *ctx, struct bc_thermal *th, struct bc_err *e)
{
	const struct bc_ynode *row;
	int k = 0;

	if (bc_ld_want_type(n, BC_Y_SEQ, ctx, e))
		return -1;
	if (!n->child) {
		bc_err_at(e, &n->pos, "%s: give at least one row [temperature, value]", ctx);
		return -1;
	}
	for (row = n->child; row; row = row->next, k++) {
		const struct bc_ynode *a, *b;

		if (k >= BC_MAX_FADE_ROWS) {
			bc_err_at(e, &row->pos, "%s: at most %d rows", ctx, BC_MAX_FADE_ROWS);
			return -1;
		}
		if (bc_ld_want_type(row, BC_Y_SEQ, ctx, e))
			return -1;
		a = row->child;
		b = a ? a->next : NULL;
		if (!a || !b || b->next) {
			bc_err_at(e, &row->pos, "%s: each row is [temperature, value]", ctx);
			return -1;
		}
		if (bc_ld_item_qty(a, ctx, BC_DIM_TEMPERATURE, 0, &th->fade_t_k[k], e) ||
		    bc_ld_item_qty(b, ctx, BC_DIM_NONE, 0, &th->fade_v[k], e))
			return -1;
		if (!(th->fade_v[k] > 0)) {
			bc_err_at(e, &b->pos, "%s: a value must be > 0 (got '%s')", ctx, b->value);
			return -1;
		}
		if (k > 0 && !(th->fade_t_k[k] > th->fade_t_k[k - 1])) {
			bc_err_at(e, &a->pos, "%s: the temperatures must increase strictly (row %d)", ctx, k + 1);
			return -1;
		}
	}
	th->nfade = k;
	return 0;
}

static int load_convection(const struct bc_ynode *cn, const char *ctx, struct bc_thermal *th, struct bc_err *e)
{
	static const char *const keys[] = { "hA", "h", "area", "h_still" };
	bool has_ha = bc_ytree_get(cn, "hA") != NULL, has_h = bc_ytree_get(cn, "h") != NULL;
	bool has_area = bc_ytree_get(cn, "area") != NULL;

	if (bc_ld_want_type(cn, BC_Y_MAP, ctx, e) || bc_ld_check_keys(cn, ctx, keys, NKEYS(keys), e))
		return -1;
	if (has_ha && (has_h || has_area)) {
		bc_err_at(e, &cn->pos, "%s: give one of {hA}, {h, area} or {area} (the correlation), not two", ctx);
		return -1;
	}
	if (bc_ld_get_qty(cn, ctx, "h_still", BC_DIM_HTC, 0, R_NONNEG, false, 0, &th->h_still_w_per_m2k, e))
		return -1;
	if (has_ha) {
		th->conv = BC_CONV_HA;
		return bc_ld_get_qty(cn, ctx, "hA", BC_DIM_CONDUCTANCE, 0, R_POS, true, 0, &th->hA_w_per_k, e);
	}
	if (!has_area) {
		bc_err_at(e, &cn->pos, "%s: give {hA}, {h, area} or {area} (the correlation)", ctx);
		return -1;
	}
	if (bc_ld_get_qty(cn, ctx, "area", BC_DIM_AREA, 0, R_POS, true, 0, &th->conv_area_m2, e))
		return -1;
	if (has_h) {
		th->conv = BC_CONV_H;
		return bc_ld_get_qty(cn, ctx, "h", BC_DIM_HTC, 0, R_POS, true, 0, &th->h_w_per_m2k, e);
	}
	th->conv = BC_CONV_CORRELATION;
	if (!(th->diameter_m > 0)) {
		bc_err_at(e, &cn->pos, "%s: the convection correlation needs rotor.diameter", ctx);
		return -1;
	}
	return 0;
}

/* A brake spec's `thermal:` (axle j's). */
static int load_one(const struct bc_ynode *tn, const char *bctx, struct bc_vehicle *v, int j, struct bc_err *e)
{
	static const char *const keys[] = { "rotor", "pad", "heat_partition", "convection", "radiation", "fade",
					    "fade_friction" };
	static const char *const rotor_keys[] = { "mass", "specific_heat", "density", "conductivity", "diameter",
						  "thickness", "swept_area", "faces" };
	static const char *const pad_keys[] = { "density", "specific_heat", "conductivity" };
	static const char *const rad_keys[] = { "emissivity", "area" };
	struct bc_thermal *th = &v->thermal[j];
	const struct bc_axle *ax = &v->axle[j];
	const struct bc_ynode *rn, *pn, *cn, *radn, *fn, *ffn, *hp;
	char ctx[96], sub[112];
	int dflt_faces = ax->type == BC_BRAKE_DRUM || ax->type == BC_BRAKE_SCAM ? 1 : 2;

	snprintf(ctx, sizeof ctx, "%s.thermal", bctx);
	memset(th, 0, sizeof *th);
	if (bc_ld_want_type(tn, BC_Y_MAP, ctx, e) || bc_ld_check_keys(tn, ctx, keys, NKEYS(keys), e))
		return -1;
	th->present = true;
	rn = bc_ytree_get(tn, "rotor");
	if (rn) {
		snprintf(sub, sizeof sub, "%s.rotor", ctx);
		if (bc_ld_want_type(rn, BC_Y_MAP, sub, e) || bc_ld_check_keys(rn, sub, rotor_keys, NKEYS(rotor_keys), e) ||
		    bc_ld_get_qty(rn, sub, "mass", BC_DIM_MASS, BC_QF_WEIGHT_AS_MASS, R_POS, false, 0, &th->mass_kg, e) ||
		    bc_ld_get_qty(rn, sub, "specific_heat", BC_DIM_SPECIFIC_HEAT, 0, R_POS, false, 0, &th->specific_heat, e) ||
		    bc_ld_get_qty(rn, sub, "density", BC_DIM_DENSITY, 0, R_POS, false, 0, &th->density, e) ||
		    bc_ld_get_qty(rn, sub, "conductivity", BC_DIM_CONDUCTIVITY, 0, R_POS, false, 0, &th->conductivity, e) ||
		    bc_ld_get_qty(rn, sub, "diameter", BC_DIM_LENGTH, 0, R_POS, false, 0, &th->diameter_m, e) ||
		    bc_ld_get_qty(rn, sub, "thickness", BC_DIM_LENGTH, 0, R_POS, false, 0, &th->thickness_m, e) ||
		    bc_ld_get_qty(rn, sub, "swept_area", BC_DIM_AREA, 0, R_POS, false, 0, &th->swept_area_m2, e) ||
		    bc_ld_get_int(rn, "faces", 1, 2, dflt_faces, &th->faces, e))
			return -1;
	} else {
		th->faces = dflt_faces;
	}
	pn = bc_ytree_get(tn, "pad");
	if (pn) {
		snprintf(sub, sizeof sub, "%s.pad", ctx);
		th->has_pad = true;
		if (bc_ld_want_type(pn, BC_Y_MAP, sub, e) || bc_ld_check_keys(pn, sub, pad_keys, NKEYS(pad_keys), e) ||
		    bc_ld_get_qty(pn, sub, "density", BC_DIM_DENSITY, 0, R_POS, true, 0, &th->pad_density, e) ||
		    bc_ld_get_qty(pn, sub, "specific_heat", BC_DIM_SPECIFIC_HEAT, 0, R_POS, true, 0, &th->pad_specific_heat, e) ||
		    bc_ld_get_qty(pn, sub, "conductivity", BC_DIM_CONDUCTIVITY, 0, R_POS, true, 0, &th->pad_conductivity, e))
			return -1;
	}
	hp = bc_ytree_get(tn, "heat_partition");
	if (hp) {
		if (bc_ld_node_qty(hp, BC_DIM_NONE, 0, &th->heat_partition, e))
			return -1;
		if (!(th->heat_partition > 0 && th->heat_partition <= 1)) {
			bc_err_at(e, &hp->pos, "heat_partition must lie in (0, 1] (got '%s')", hp->value);
			return -1;
		}
		th->gamma_source = BC_GAMMA_GIVEN;
	} else if (isfinite(bc_thermal_gamma_pad(th))) {
		th->heat_partition = bc_thermal_gamma_pad(th);
		th->gamma_source = BC_GAMMA_PAD;
	} else {
		th->heat_partition = 1.0; /* all heat to the rotor: the conservative bound */
		th->gamma_source = BC_GAMMA_DEFAULT;
	}
	cn = bc_ytree_get(tn, "convection");
	if (cn) {
		snprintf(sub, sizeof sub, "%s.convection", ctx);
		if (load_convection(cn, sub, th, e))
			return -1;
	}
	radn = bc_ytree_get(tn, "radiation");
	if (radn) {
		snprintf(sub, sizeof sub, "%s.radiation", ctx);
		if (bc_ld_want_type(radn, BC_Y_MAP, sub, e) || bc_ld_check_keys(radn, sub, rad_keys, NKEYS(rad_keys), e) ||
		    bc_ld_get_qty(radn, sub, "emissivity", BC_DIM_NONE, 0, R_UNIT_CLOSED, true, 0, &th->emissivity, e))
			return -1;
		if (bc_ytree_get(radn, "area")) {
			if (bc_ld_get_qty(radn, sub, "area", BC_DIM_AREA, 0, R_POS, true, 0, &th->rad_area_m2, e))
				return -1;
		} else if (th->conv_area_m2 > 0) {
			th->rad_area_m2 = th->conv_area_m2;
		} else {
			bc_err_at(e, &radn->pos, "%s: give 'area' (convection has none to default to)", sub);
			return -1;
		}
	}
	fn = bc_ytree_get(tn, "fade");
	ffn = bc_ytree_get(tn, "fade_friction");
	if (fn && ffn) {
		bc_err_at(e, &ffn->key_pos, "%s: give 'fade' or 'fade_friction', not both", ctx);
		return -1;
	}
	if (fn) {
		snprintf(sub, sizeof sub, "%s.fade", ctx);
		return load_fade(fn, sub, th, e);
	}
	if (ffn) {
		int k;

		snprintf(sub, sizeof sub, "%s.fade_friction", ctx);
		if (load_fade(ffn, sub, th, e))
			return -1;
		th->fade_friction = true;
		if (!(ax->type == BC_BRAKE_DISC && ax->pad_friction > 0) && !(ax->type == BC_BRAKE_DRUM && ax->has_shoes) &&
		    !(ax->type == BC_BRAKE_SCAM && ax->has_scam)) {
			bc_err_at(e, &ffn->key_pos, "%s: a lining-friction table needs a brake built from components "
				  "(a disc with pad_friction, a drum with shoes, an S-cam with its geometry), not a gain", sub);
			return -1;
		}
		for (k = 0; k < th->nfade; k++) {
			double f;

			if (bc_fade_factor(ax, th, th->fade_t_k[k], &f) != BC_OK) {
				bc_err_at(e, &ffn->pos, "%s: a shoe self-locks at the friction %.6g of row %d", sub, th->fade_v[k],
					  k + 1);
				return -1;
			}
		}
	}
	return 0;
}

/* The brake spec node of axle j, and its name for messages. */
static const struct bc_ynode *brake_spec(const struct bc_ynode *root, const struct bc_vehicle_doc *d, int j, char *ctx,
					  size_t len)
{
	const struct bc_ynode *am = bc_ld_axle_map(root, d, j), *b;

	if (am) {
		snprintf(ctx, len, "axles.%s.brakes", d->v.axle[j].name);
		return bc_ytree_get(am, "brakes");
	}
	if (d->axles_form)
		return NULL;
	b = bc_ytree_get(root, "brakes");
	snprintf(ctx, len, "brakes.%s", j == 0 ? "front" : "rear");
	return b ? bc_ytree_get(b, j == 0 ? "front" : "rear") : NULL;
}

int bc_ld_load_thermal(const struct bc_ynode *root, struct bc_vehicle_doc *d, struct bc_err *e)
{
	struct bc_vehicle *v = &d->v;
	const struct bc_ynode *cat = bc_ytree_get(root, "category");
	int j;

	if (bc_ld_get_qty(root, "the vehicle file", "ambient_temperature", BC_DIM_TEMPERATURE, 0, R_POS, false,
			  293.15, &v->ambient_k, e) ||
	    bc_ld_get_qty(root, "the vehicle file", "max_speed", BC_DIM_SPEED, 0, R_POS, false, 0, &v->max_speed_mps, e))
		return -1;
	v->category = BC_CAT_NONE;
	if (cat) {
		if (bc_ld_scalar_of(cat, e))
			return -1;
		v->category = bc_category_parse(cat->value);
		if (v->category == BC_CAT_NONE) {
			bc_err_at(e, &cat->pos, "category: expected M1, M2, M3, N1, N2 or N3, got '%.40s'", cat->value);
			return -1;
		}
	}
	for (j = 0; j < v->naxles; j++) {
		char ctx[64];
		const struct bc_ynode *b = brake_spec(root, d, j, ctx, sizeof ctx), *tn;

		memset(&v->thermal[j], 0, sizeof v->thermal[j]);
		tn = b && b->type == BC_Y_MAP ? bc_ytree_get(b, "thermal") : NULL;
		if (tn && load_one(tn, ctx, v, j, e))
			return -1;
	}
	return 0;
}
