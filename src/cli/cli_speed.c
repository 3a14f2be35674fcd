/* The loads at a speed for ideal, efficiency and bias (SPEC 4.17). */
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
