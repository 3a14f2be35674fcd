/* The loads at a speed for ideal, efficiency and bias (SPEC 4.17). */
#include <math.h>
#include <string.h>

#include "cli.h"

int bc_cli_load_at_speed(struct bc_cli *c, const struct bc_load *ld, double speed_mps, struct bc_load *out,
			 struct bc_speed_terms *t)
{
	const struct bc_vehicle *v = &c->vdoc.v;

	if (bc_load_at_speed(v, ld, speed_mps, out, t) == BC_OK)
		return 0;
	if (bc_is_combination(v))
		bc_err_set(&c->e, "--speed: a combination's loads under downforce or a drag height of its own are "
			   "not modelled (SPEC 4.17 defines them on two supports)");
	else
		bc_err_set(&c->e, "--speed: at %.6g m/s the downforce and drag leave the %s support with no load "
			   "(%.6g N, %.6g N)", speed_mps, out->static_n[0] > 0 ? "second" : "first", out->static_n[0],
			   out->static_n[1]);
	return -1;
}

void bc_cli_speed_aero(struct bc_cli *c, struct bc_onode *o, const struct bc_speed_terms *t, bool table)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *a = bc_out_obj(d, o, "aero", "Aero at that speed");
	static const char *const keys[] = { "downforce" };
	static const enum bc_qty q[] = { BC_Q_FORCE };
	const double *const vals[] = { t->lift_axle_n };

	if (!table)
		bc_out_json_only(o); /* inside a row of a table: JSON only */

	bc_out_num(d, a, "downforce", "Downforce F_L", BC_Q_FORCE, 1, t->lift_total_n);
	bc_out_num(d, a, "drag", "Drag F_D", BC_Q_FORCE, 1, t->drag_n);
	bc_out_num(d, a, "drag_height", "Drag height h_D", BC_Q_LENGTH, 3, t->drag_height_m);
	bc_out_num(d, a, "friction_factor", "Friction factor f_v", BC_Q_NONE, 4, t->friction_factor);
	bc_cli_axle_table(c, a, keys, q, 1, vals);
}

int bc_cli_gear_opt(struct bc_cli *c, const char *opt, const char *arg, int *gear)
{
	double g;

	if (bc_cli_num(c, opt, arg, 1, BC_MAX_GEARS, &g))
		return -1;
	if (!(floor(g) >= g)) {
		bc_err_set(&c->e, "%s: a gear number (1 = first), got '%.20s'", opt, arg);
		return -1;
	}
	*gear = (int)g;
	return 0;
}

int bc_cli_gear_check(struct bc_cli *c, int gear)
{
	const struct bc_driveline *d = &c->vdoc.v.driveline;

	if (!d->present)
		return bc_cli_needs(c, "--gear", "driveline"), -1;
	if (gear < 1 || gear > d->ngears) {
		bc_err_set(&c->e, "--gear %d: the driveline has gears 1 to %d", gear, d->ngears);
		return -1;
	}
	return 0;
}

int bc_cli_gear_locks(struct bc_cli *c, const struct bc_vehicle *v, int gear, double mu, double v_hi, double v_lo)
{
	double speeds[2] = { v_hi, v_lo };
	int k;

	for (k = 0; k < 2; k++) {
		/* just above the declutch speed the engine still drives */
		double sp = k == 1 ? fmin(v_hi, v_lo * (1 + 1e-9) + 1e-9) : speeds[0];
		struct bc_vehicle w = *v;
		struct bc_load ldv;
		struct bc_speed_terms t;
		int j;

		if (!(bc_driveline_forces(&w, gear, sp, w.drive_n) > 0))
			continue;
		if (bc_load_at_speed(&w, c->load, sp, &ldv, &t) != BC_OK)
			return bc_cli_load_at_speed(c, c->load, sp, &ldv, &t);
		j = bc_driveline_locks(&w, &ldv, mu * t.friction_factor);
		if (j >= 0) {
			bc_err_set(&c->e, "--gear %d: at %.1f km/h the driveline's %.1f N on axle '%s' is above its lock "
				   "limit on mu %g (the wheels would lock on the engine: leave --gear out)", gear, sp * 3.6,
				   w.drive_n[j], v->axle[j].name, mu);
			return -1;
		}
	}
	return 0;
}
