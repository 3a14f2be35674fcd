/* brakecalc booster: boost ratio, saturation, pedal force / pressure / travel
 * against deceleration (SPEC 4.6, Surrey Q1). */
#include <string.h>

#include "cli.h"

enum { O_TARGET = 1, O_PEDAL, O_PEDAL_MAX, O_PEDAL_STEP };

static const struct bc_optdef booster_opts[] = {
	{ "target-decel", 1, O_TARGET }, { "pedal-force", 1, O_PEDAL },
	{ "pedal-force-max", 1, O_PEDAL_MAX }, { "pedal-force-step", 1, O_PEDAL_STEP },
};

const struct bc_optset bc_booster_optset = BC_OPTSET(booster_opts);

struct booster_args {
	unsigned seen;
	double target, pedal, pedal_max, pedal_step;
	struct bc_qdec step_dec; /* the step as written (SPEC 4.18) */
};

static int booster_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct booster_args *a = state;

	switch (id) {
	case O_TARGET: return bc_cli_qty(c, opt, arg, BC_DIM_ACCEL, 0, &a->target);
	case O_PEDAL: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal);
	case O_PEDAL_MAX: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal_max);
	case O_PEDAL_STEP: return bc_cli_qty_dec(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal_step, &a->step_dec);
	default: return 0;
	}
}

/* Deceleration (m/s^2, distribution convention z(p) g0) at a pedal force. */
static double decel_at(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_hydraulics *h,
		       double pedal, double *p_out)
{
	double p, ff, fr;

	if (bc_line_pressure(h, pedal, &p) != BC_OK)
		return BC_NAN;
	bc_support_forces_at(v, p, &ff, &fr);
	if (p_out)
		*p_out = p;
	return (ff + fr) / ld->mass_kg;
}

static void add_row(struct bc_cli *c, struct bc_onode *arr, const struct bc_hydraulics *h, double pedal, bool grid)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *row = bc_out_row(d, arr);
	double p = 0, dec = decel_at(v, c->load, h, pedal, &p);

	bc_out_num(d, row, "pedal_force", "pedal", BC_Q_FORCE, 1, pedal);
	if (grid)
		bc_out_grid(row);
	bc_out_num(d, row, "pressure", "P front", BC_Q_PRESSURE, 1, p);
	bc_out_num(d, row, "pressure_rear", "P rear", BC_Q_PRESSURE, 1, bc_valve_pressure(&v->valve, p));
	bc_out_num(d, row, "deceleration", "D", BC_Q_ACCEL, 3, dec);
	bc_out_num(d, row, "z", "z", BC_Q_Z, 4, dec / BC_G0);
	bc_out_num(d, row, "pedal_travel", "travel", BC_Q_SHORT, 2, bc_pedal_travel(h, p));
}

int cmd_booster(struct bc_cli *c, int argc, char **argv)
{
	struct booster_args a;
	struct bc_hydraulics h;
	const struct bc_vehicle *v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root, *arr;
	double ratio, sat_in, sat_pedal, sat_z = BC_NAN, per_pa, k = 0, p_sat;
	bool computed = false;
	long n, i;

	memset(&a, 0, sizeof a);
	a.pedal_max = 500;
	if (bc_cli_parse(c, argc, argv, bc_booster_optset.defs, bc_booster_optset.n, booster_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	if (!v->hyd.present)
		return bc_cli_needs(c, "booster", "hydraulics");
	h = v->hyd;
	if (BC_SEEN(&a, O_TARGET) != BC_SEEN(&a, O_PEDAL) && !BC_SEEN(&a, O_PEDAL)) {
		bc_err_set(&c->e, "--target-decel needs --pedal-force (the force at which to reach it)");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_PEDAL) && !(a.pedal > 0)) {
		bc_err_set(&c->e, "--pedal-force must be > 0");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_TARGET)) {
		if (!(a.target > 0) || !(a.pedal > 0)) {
			bc_err_set(&c->e, "--target-decel and --pedal-force must be > 0");
			return BC_EXIT_USAGE;
		}
		if (bc_boost_ratio_for(v, c->load, a.target / BC_G0, a.pedal, &ratio) != BC_OK) {
			bc_err_set(&c->e, "booster: the brakes cannot reach %.3f g at any pressure", a.target / BC_G0);
			return BC_EXIT_USAGE;
		}
		if (!h.booster.present) {
			h.booster.present = true;
			h.booster.diameter_m = 0;
		}
		h.booster.ratio = ratio;
		computed = true;
	} else if (!h.booster.present) {
		ratio = 1; /* no booster: the master cylinder sees the pedal push rod */
	} else if (isnan(h.booster.ratio)) {
		bc_err_set(&c->e, "%s: booster needs 'hydraulics.booster.ratio' in the file, or --target-decel "
			   "with --pedal-force to compute it", c->vehicle_path);
		return BC_EXIT_USAGE;
	} else {
		ratio = h.booster.ratio;
	}
	if (computed && !(ratio > 1)) {
		bc_err_set(&c->e, "booster: %.3f g at that pedal force needs no boost (ratio %.4f <= 1)",
			   a.target / BC_G0, ratio);
		return BC_EXIT_USAGE;
	}
	if (!(a.pedal_max > 0)) {
		bc_err_set(&c->e, "--pedal-force-max must be > 0");
		return BC_EXIT_USAGE;
	}
	/* SPEC 4.18: a round default grid to 500 N (or a given end) in the -u system */
	n = bc_cli_grid(c, BC_Q_FORCE, a.pedal_max, BC_INF, BC_SEEN(&a, O_PEDAL_STEP), BC_SEEN(&a, O_PEDAL_MAX), a.pedal_max,
			&a.step_dec, "--pedal-force-step/--pedal-force-max");
	if (n < 0)
		return BC_EXIT_USAGE;

	sat_in = bc_booster_saturation_input(&h.booster);
	sat_pedal = sat_in / h.pedal_ratio;
	if (isfinite(sat_in))
		sat_z = decel_at(v, c->load, &h, sat_pedal, &p_sat) / BC_G0;
	per_pa = h.pedal_ratio * ratio / bc_mc_area(&h);
	for (int j = 0; j < v->naxles; j++)
		k += bc_axle_force_per_pa(&v->axle[j]); /* every axle's n G / r */

	bc_out_str(d, r, "load", "Load", c->load->name);
	bc_out_num(d, r, "boost_ratio", computed ? "Required boost ratio" : "Boost ratio", BC_Q_NONE, 4, ratio);
	bc_out_str(d, r, "boost_ratio_source", "Boost ratio from", computed ? "computed" : h.booster.present ? "file" : "no booster");
	if (computed) {
		bc_out_num(d, r, "target_decel", "Target deceleration", BC_Q_ACCEL, 3, a.target);
		bc_out_num(d, r, "target_pedal_force", "at pedal force", BC_Q_FORCE, 1, a.pedal);
	}
	bc_out_num(d, r, "pressure_per_pedal_force", "Line pressure per pedal force", BC_Q_PRESS_PER_FORCE, 3, per_pa);
	if (c->vdoc.v.hyd.bar.present) {
		/* SPEC 4.17: the front line's per_pa above; the rear line's before
		 * its valve, and the bar */
		const double sb = c->vdoc.v.hyd.bar.front_share;
		struct bc_onode *bb;

		bc_out_num(d, r, "pressure_rear_per_pedal_force", "Rear line pressure per pedal force (before its valve)",
			   BC_Q_PRESS_PER_FORCE, 3, per_pa * c->vdoc.v.hyd.bar.k);
		bb = bc_out_obj(d, r, "balance_bar", "Balance bar");
		bc_out_num(d, bb, "front_share", "Front share s", BC_Q_NONE, 4, sb);
		bc_out_num(d, bb, "ratio", "Ratio s/(1 - s)", BC_Q_NONE, 4, sb / (1 - sb));
	}
	bc_out_num(d, r, "decel_per_pedal_force", "Deceleration per pedal force (below knee and saturation)",
		   BC_Q_ACCEL_PER_FORCE, 5, per_pa * k / c->load->mass_kg);
	bc_out_num(d, r, "saturation_input_force", "Saturation: booster input force", BC_Q_FORCE, 1, sat_in);
	bc_out_num(d, r, "saturation_pedal_force", "Saturation: pedal force", BC_Q_FORCE, 1, sat_pedal);
	bc_out_num(d, r, "saturation_z", "Saturation: deceleration", BC_Q_Z, 4, sat_z);
	if (BC_SEEN(&a, O_PEDAL)) {
		double z_at = decel_at(v, c->load, &h, a.pedal, NULL) / BC_G0;
		bool beyond = isfinite(sat_pedal) && a.pedal > sat_pedal;

		bc_out_num(d, r, "z_at_pedal_force", "Deceleration at that pedal force", BC_Q_Z, 4, z_at);
		bc_out_bool(d, r, "beyond_saturation", "Pedal force beyond saturation", beyond);
		if (BC_SEEN(&a, O_TARGET)) {
			double p_need, f_need = BC_NAN;

			if (bc_pressure_for_force(v, a.target / BC_G0 * bc_load_weight(c->load), &p_need) == BC_OK)
				bc_pedal_for_pressure(&h, p_need, &f_need);
			bc_out_num(d, r, "pedal_force_for_target", "Pedal force the target needs", BC_Q_FORCE, 1, f_need);
		}
		if (beyond)
			fprintf(c->err, "brakecalc: warning: %.1f N at the pedal is beyond the booster's saturation "
				"at %.1f N (%.3f g); it reaches %.3f g\n", a.pedal, sat_pedal, sat_z, z_at);
	}
	arr = bc_out_arr(d, r, "rows", "Pedal force, line pressure, deceleration, pedal travel");
	for (i = 0; i <= n; i++) {
		double f = bc_qdec_value(&a.step_dec, i, true);

		/* the saturation knee is a row of its own */
		if (isfinite(sat_pedal) && i > 0 && sat_pedal > bc_qdec_value(&a.step_dec, i - 1, true) && sat_pedal < f)
			add_row(c, arr, &h, sat_pedal, false);
		add_row(c, arr, &h, f, true);
	}
	return BC_EXIT_OK;
}
