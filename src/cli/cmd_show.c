/* brakecalc show: the resolved vehicle, every derived value. */
#include "cli.h"

static int no_opts(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	(void)c;
	(void)state;
	(void)id;
	(void)opt;
	(void)arg;
	return 0;
}

const struct bc_optset bc_show_optset = { NULL, 0 };

static const char *type_name(enum bc_brake_type t)
{
	switch (t) {
	case BC_BRAKE_GAIN: return "gain";
	case BC_BRAKE_DISC: return "disc";
	case BC_BRAKE_DRUM: return "drum";
	case BC_BRAKE_SCAM: return "s-cam-drum";
	}
	return "?";
}

/* SPEC 4.15: a combination's units on the selected load, with the couplings
 * between them and each unit's static support loads. */
static void show_units(struct bc_cli *c, struct bc_onode *r)
{
	static const char *const types[] = { "", "fifth-wheel", "drawbar", "hitch" };
	const struct bc_vehicle *v = &c->vdoc.v;
	const struct bc_load *ld = c->load;
	struct bc_doc *d = &c->doc;
	double axle_n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS];
	struct bc_couplings cpl;
	struct bc_onode *arr = bc_out_arr(d, r, "units", "Units"), *row;
	int i;

	bc_combination_static(v, ld, axle_n, us, &cpl);
	for (i = 0; i < v->nunits; i++) {
		const struct bc_unit *u = &v->unit[i];
		bool on_cpl = u->towed_by == BC_COUPLING_FIFTH_WHEEL || u->towed_by == BC_COUPLING_HITCH;

		row = bc_out_row(d, arr);
		bc_out_str(d, row, "name", "unit", u->name);
		bc_out_num(d, row, "mass", "m", BC_Q_MASS, 1, ld->unit_mass_kg[i]);
		bc_out_num(d, row, "cg_position", "x_cg", BC_Q_LENGTH, 3, ld->unit_cg_x_m[i]);
		bc_out_num(d, row, "cg_height", "h", BC_Q_LENGTH, 3, ld->unit_cg_h_m[i]);
		bc_out_str(d, row, "towed_by", "towed by", types[u->towed_by]);
		/* the load it puts on the coupling it hangs on (kingpin or nose load) */
		bc_out_num(d, row, "static_coupling_load", "coupling load", BC_Q_FORCE, 1, i > 0 ? cpl.v_n[i - 1] : BC_NAN);
		bc_out_num(d, row, "front_support_position", "x_1", BC_Q_LENGTH, 3, u->support_x_m[0]);
		bc_out_num(d, row, "rear_support_position", "x_2", BC_Q_LENGTH, 3, u->support_x_m[1]);
		bc_out_num(d, row, "front_support_static", "N_1", BC_Q_FORCE, 1, on_cpl ? BC_NAN : us[2 * i]);
		bc_out_num(d, row, "rear_support_static", "N_2", BC_Q_FORCE, 1, us[2 * i + 1]);
		bc_out_str(d, row, "coupling", "coupling", types[u->coupling]);
		bc_out_num(d, row, "coupling_position", "x_c", BC_Q_LENGTH, 3,
			   u->coupling != BC_COUPLING_NONE ? u->coupling_x_m : BC_NAN);
		bc_out_num(d, row, "coupling_height", "h_c", BC_Q_LENGTH, 3,
			   u->coupling != BC_COUPLING_NONE ? u->coupling_h_m : BC_NAN);
	}
}

int cmd_show(struct bc_cli *c, int argc, char **argv)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root, *arr, *row, *o, *b;
	const struct bc_vehicle *v;
	const struct bc_hydraulics *h;
	size_t i;
	bool has_groups = false, any_thermal = false;
	unsigned seen = 0;
	double static_n[BC_MAX_AXLES];

	c->doc.main_table = "loads";
	c->doc.axles_table = true;
	if (bc_cli_parse(c, argc, argv, bc_show_optset.defs, bc_show_optset.n, no_opts, NULL, &seen))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	h = &v->hyd;
	bc_out_str(d, r, "name", "Vehicle", v->name);
	bc_out_str(d, r, "file", "File", c->vehicle_path);
	bc_out_num(d, r, "wheelbase", "Wheelbase L", BC_Q_LENGTH, 3, v->wheelbase_m);
	bc_out_str(d, r, "default_load", "Selected load", c->load->name);
	bc_out_num(d, r, "installed_front_share", "Installed front share (low pressure)", BC_Q_NONE, 4,
		   bc_installed_share_low(v));
	bc_out_num(d, r, "rolling_resistance", "Rolling resistance f_r", BC_Q_NONE, 4, v->rolling_resistance);
	if (v->rolling_split) {
		/* SPEC 4.17: f0 + f2 v^2, only where the file gives it */
		struct bc_onode *ro = bc_out_obj(d, r, "rolling", "Rolling resistance f0 + f2 v^2");

		bc_out_num(d, ro, "f0", "f0", BC_Q_NONE, 4, v->rolling_resistance);
		bc_out_num(d, ro, "f2", "f2 [s^2/m^2]", BC_Q_NONE, 9, v->rolling_f2_s2pm2);
	}
	bc_out_num(d, r, "rotating_mass_factor", "Rotating mass factor", BC_Q_NONE, 3, v->rotating_mass_factor);
	bc_out_num(d, r, "drag_factor", "Aero drag factor C", BC_Q_DRAG, 5,
		   c->vdoc.has_aero ? v->drag_c_kg_per_m : BC_NAN);
	if (bc_aero_moves_loads(v)) {
		/* SPEC 4.17: only where the file gives a downforce or a drag height */
		struct bc_onode *ao = bc_out_obj(d, r, "aero", "Aero: downforce F_L = K v^2 and drag");

		bc_out_num(d, ao, "drag_factor", "drag factor C", BC_Q_DRAG, 5, v->drag_c_kg_per_m);
		bc_out_num(d, ao, "downforce_factor", "downforce factor K", BC_Q_DRAG, 5,
			   v->aero.lift_k[0] + v->aero.lift_k[1]);
		bc_out_num(d, ao, "balance", "balance (front share of F_L)", BC_Q_NONE, 4,
			   v->aero.downforce ? v->aero.balance : BC_NAN);
		bc_out_num(d, ao, "centre_of_pressure", "centre of pressure (behind the front axle)", BC_Q_LENGTH, 4,
			   v->aero.downforce ? (1 - v->aero.balance) * v->wheelbase_m : BC_NAN);
		bc_out_num(d, ao, "drag_height", "drag height h_D (- : the CG height)", BC_Q_LENGTH, 3,
			   v->aero.has_drag_height ? v->aero.drag_height_m : BC_NAN);
	}
	if (v->driveline.present) {
		/* SPEC 4.17's driveline and the wheel torque in each gear */
		const struct bc_driveline *dl = &v->driveline;
		struct bc_onode *dv = bc_out_obj(d, r, "driveline", "Driveline (engine braking with --gear N)");
		struct bc_onode *tab;
		int j, k;

		if (c->fmt == BC_FMT_JSON) {
			/* SPEC 4.17's keys: lists of the driven axles, their splits,
			 * the gear ratios and the wheel torque in each gear */
			struct bc_onode *dn = bc_out_arr(d, dv, "driven", "driven"), *ts;

			ts = bc_out_arr(d, dv, "torque_split", "torque split");
			for (j = 0; j < v->naxles; j++)
				if (dl->split[j] > 0) {
					bc_out_str(d, dn, "name", "name", v->axle[j].name);
					bc_out_num(d, ts, "split", "split", BC_Q_NONE, 4, dl->split[j]);
				}
			bc_out_num(d, dv, "engine_braking", "engine braking torque", BC_Q_TORQUE, 2, dl->engine_braking_nm);
			tab = bc_out_arr(d, dv, "gear_ratios", "gear ratios");
			for (k = 0; k < dl->ngears; k++)
				bc_out_num(d, tab, "ratio", "ratio", BC_Q_NONE, 4, dl->gear_ratio[k]);
			bc_out_num(d, dv, "final_drive", "final drive", BC_Q_NONE, 4, dl->final_drive);
			bc_out_num(d, dv, "efficiency", "efficiency", BC_Q_NONE, 4, dl->efficiency);
			bc_out_num(d, dv, "declutch_speed", "declutch speed", BC_Q_SPEED, 1, dl->declutch_mps);
			tab = bc_out_arr(d, dv, "wheel_torque", "wheel torque");
			for (k = 0; k < dl->ngears; k++)
				bc_out_num(d, tab, "torque", "torque", BC_Q_TORQUE, 1, bc_driveline_wheel_torque(v, k + 1));
		} else {
			tab = bc_out_arr(d, dv, "driven", "driven axles");
			for (j = 0; j < v->naxles; j++)
				if (dl->split[j] > 0) {
					struct bc_onode *dr = bc_out_row(d, tab);

					bc_out_str(d, dr, "name", "axle", v->axle[j].name);
					bc_out_num(d, dr, "torque_split", "torque split", BC_Q_NONE, 4, dl->split[j]);
				}
			bc_out_num(d, dv, "engine_braking", "engine braking torque", BC_Q_TORQUE, 2, dl->engine_braking_nm);
			bc_out_num(d, dv, "final_drive", "final drive", BC_Q_NONE, 4, dl->final_drive);
			bc_out_num(d, dv, "efficiency", "efficiency", BC_Q_NONE, 4, dl->efficiency);
			bc_out_num(d, dv, "declutch_speed", "declutch speed", BC_Q_SPEED, 1, dl->declutch_mps);
			tab = bc_out_arr(d, dv, "gears", "gears");
			for (k = 0; k < dl->ngears; k++) {
				struct bc_onode *dr = bc_out_row(d, tab);

				bc_out_num(d, dr, "gear", "gear", BC_Q_COUNT, 0, k + 1);
				bc_out_num(d, dr, "ratio", "ratio", BC_Q_NONE, 4, dl->gear_ratio[k]);
				bc_out_num(d, dr, "wheel_torque", "wheel torque", BC_Q_TORQUE, 1, bc_driveline_wheel_torque(v, k + 1));
			}
		}
	}
	if (v->friction.nspeed > 0 || v->friction.has_slope || v->friction.has_load) {
		struct bc_onode *fo = bc_out_obj(d, r, "friction", "Tyre friction factors against speed and load");

		if (!v->friction.nspeed && !v->friction.has_slope) {
			bc_out_str(d, fo, "speed_table", "factor by speed", NULL);
		} else if (v->friction.has_slope) {
			bc_out_num(d, fo, "speed_slope", "slope [s/m]", BC_Q_NONE, 6, v->friction.slope_spm);
		} else if (c->fmt == BC_FMT_JSON) {
			/* SPEC 4.17: [[speed, factor], ...] */
			struct bc_onode *tab = bc_out_arr(d, fo, "speed_table", "factor by speed");
			int k;

			for (k = 0; k < v->friction.nspeed; k++) {
				struct bc_onode *pair = bc_out_arr(d, tab, "row", "row");

				bc_out_num(d, pair, "speed", "speed", BC_Q_SPEED, 1, v->friction.speed_mps[k]);
				bc_out_num(d, pair, "factor", "factor", BC_Q_NONE, 4, v->friction.factor[k]);
			}
		} else {
			struct bc_onode *tab = bc_out_arr(d, fo, "speed_table", "factor by speed");
			int k;

			for (k = 0; k < v->friction.nspeed; k++) {
				struct bc_onode *fr = bc_out_row(d, tab);

				bc_out_num(d, fr, "speed", "speed", BC_Q_SPEED, 1, v->friction.speed_mps[k]);
				bc_out_num(d, fr, "factor", "factor", BC_Q_NONE, 4, v->friction.factor[k]);
			}
		}
		if (v->friction.has_load) {
			bc_out_num(d, fo, "reference_load", "reference load per tyre", BC_Q_FORCE, 1, v->friction.ref_load_n);
			bc_out_num(d, fo, "sensitivity", "load sensitivity", BC_Q_NONE, 6, v->friction.sensitivity);
			bc_out_num(d, fo, "peak_load", "peak load per tyre", BC_Q_FORCE, 1,
				   v->friction.sensitivity < 0 ? bc_friction_peak_load(&v->friction) : BC_NAN);
		} else {
			bc_out_str(d, fo, "reference_load", "reference load", NULL);
			bc_out_str(d, fo, "sensitivity", "load sensitivity", NULL);
			bc_out_str(d, fo, "peak_load", "peak load per tyre", NULL);
		}
	}

	arr = bc_out_arr(d, r, "loads", "Load conditions");
	for (i = 0; i < v->nloads; i++) {
		const struct bc_load *ld = &v->loads[i];
		double w = bc_load_weight(ld);

		row = bc_out_row(d, arr);
		bc_out_str(d, row, "name", "load", ld->name);
		bc_out_num(d, row, "mass", "m", BC_Q_MASS, 1, ld->mass_kg);
		bc_out_num(d, row, "weight", "W", BC_Q_FORCE, 1, w);
		bc_out_num(d, row, "front_static", "Wfs", BC_Q_FORCE, 1, ld->static_n[0]);
		bc_out_num(d, row, "rear_static", "Wrs", BC_Q_FORCE, 1, ld->static_n[1]);
		bc_out_num(d, row, "front_fraction", "Wfs/W", BC_Q_NONE, 4, ld->static_n[0] / w);
		bc_out_num(d, row, "a", "a", BC_Q_LENGTH, 4, ld->a_m);
		bc_out_num(d, row, "b", "b", BC_Q_LENGTH, 4, ld->b_m);
		bc_out_num(d, row, "cg_height", "h", BC_Q_LENGTH, 4, ld->h_m);
		bc_out_num(d, row, "h_over_l", "h/L", BC_Q_NONE, 4, ld->h_m / v->wheelbase_m);
	}

	for (i = 0; i < (size_t)v->naxles; i++)
		has_groups |= v->axle[i].group != NULL;
	if (bc_is_combination(v))
		show_units(c, r);
	bc_static_axle_loads(v, c->load, static_n);
	arr = bc_out_arr(d, r, "axles", "Brakes");
	for (i = 0; i < (size_t)v->naxles; i++)
		any_thermal = any_thermal || v->thermal[i].present;
	for (i = 0; i < (size_t)v->naxles; i++) {
		const struct bc_axle *ax = &v->axle[i];

		row = bc_out_row(d, arr);
		if (bc_is_combination(v)) {
			/* SPEC 4.15: every unit's axles front to back, by name */
			bc_out_str(d, row, "axle", "axle", ax->name);
			bc_out_str(d, row, "unit", "unit", v->unit[ax->unit].name);
		} else {
			bc_out_str(d, row, "axle", "axle", ax->support == BC_FRONT ? "front" : "rear");
		}
		bc_out_str(d, row, "name", "name", v->axle[i].name);
		bc_out_json_only(row); /* SPEC 4.14: the axle's name beside the axle key */
		/* SPEC 4.14's axle entries, JSON only: two lone axles, each its own support */
		bc_out_num(d, row, "position", "x", BC_Q_LENGTH, 3, ax->position_m);
		if (!bc_is_combination(v))
			bc_out_json_only(row);
		bc_out_num(d, row, "support", "support", BC_Q_COUNT, 0, (double)ax->support);
		bc_out_json_only(row);
		bc_out_num(d, row, "static_load", "static load", BC_Q_FORCE, 1, static_n[i]);
		if (!bc_is_combination(v))
			bc_out_json_only(row);
		if (has_groups) {
			bc_out_str(d, row, "group", "group", ax->group ? ax->group : "");
			bc_out_num(d, row, "share", "share", BC_Q_NONE, 4, ax->share);
			bc_out_num(d, row, "load_transfer", "c", BC_Q_NONE, 4, ax->transfer_c);
			bc_out_str(d, row, "circuit", "circuit", ax->circuit == BC_FRONT ? "front" : "rear");
		}
		bc_out_str(d, row, "type", "type", type_name(ax->type));
		bc_out_str(d, row, "gain_source", "gain from",
			   ax->gain_is_geometry ? "geometry"
			   : ax->type == BC_BRAKE_GAIN || ax->type == BC_BRAKE_SCAM ? "file" : "components");
		bc_out_num(d, row, "count", "n", BC_Q_COUNT, 0, ax->count);
		bc_out_num(d, row, "gain", "gain G", BC_Q_GAIN, 3, ax->gain_m3);
		/* S-cam geometry (eq 1-10): shown beside a given gain, never used over it */
		bc_out_num(d, row, "gain_from_geometry", "G geometry", BC_Q_GAIN, 1,
			   ax->has_scam ? ax->gain_geometry_m3 : BC_NAN);
		bc_out_num(d, row, "gain_ratio", "G geom/G", BC_Q_NONE, 4,
			   ax->has_scam && ax->gain_m3 > 0 ? ax->gain_geometry_m3 / ax->gain_m3 : BC_NAN);
		bc_out_num(d, row, "brake_factor", "C*", BC_Q_NONE, 4, ax->brake_factor);
		bc_out_num(d, row, "pushout_pressure", "push-out", BC_Q_PRESSURE, 1, ax->pushout_pa);
		bc_out_num(d, row, "tire_radius", "r", BC_Q_SHORT, 1, ax->tire_radius_m);
		bc_out_num(d, row, "clearance_time", "clearance", BC_Q_TIME, 3, ax->response.clearance_s);
		bc_out_num(d, row, "rise_time", "rise", BC_Q_TIME, 3, ax->response.rise_s);
		bc_out_num(d, row, "emergency_torque", "spring T", BC_Q_TORQUE, 0,
			   ax->spring.present ? ax->spring.torque_nm : BC_NAN);
		bc_out_num(d, row, "emergency_clearance_time", "spr. clear.", BC_Q_TIME, 3,
			   ax->spring.present ? ax->spring.response.clearance_s : BC_NAN);
		bc_out_num(d, row, "emergency_rise_time", "spr. rise", BC_Q_TIME, 3,
			   ax->spring.present ? ax->spring.response.rise_s : BC_NAN);
		if (v->thermal[i].present) {
			/* SPEC 4.16: the brake's thermal model (absent without the keys) */
			static const char *const src[] = { "default", "given", "pad" };
			const struct bc_thermal *th = &v->thermal[i];
			struct bc_onode *to = bc_out_obj(d, row, "thermal", "thermal");

			bc_out_json_only(row);
			bc_out_num(d, to, "heat_partition", "gamma", BC_Q_NONE, 4, th->heat_partition);
			bc_out_str(d, to, "heat_partition_source", "gamma from", src[th->gamma_source]);
			bc_out_num(d, to, "faces", "faces", BC_Q_COUNT, 0, th->faces);
			bc_out_num(d, to, "mass", "rotor m", BC_Q_MASS, 2, th->mass_kg > 0 ? th->mass_kg : BC_NAN);
			bc_out_num(d, to, "specific_heat", "c", BC_Q_NONE, 1,
				   th->specific_heat > 0 ? th->specific_heat : BC_NAN);
			bc_out_num(d, to, "fade_rows", "fade rows", BC_Q_COUNT, 0, th->nfade);
		}
		if (any_thermal) {
			/* tables and CSV: every row the same columns (null without keys) */
			const struct bc_thermal *th = &v->thermal[i];

			bc_out_num(d, row, "heat_partition", "gamma", BC_Q_NONE, 4, th->present ? th->heat_partition : BC_NAN);
			bc_out_table_only(row);
			bc_out_num(d, row, "rotor_mass", "rotor m", BC_Q_MASS, 2, th->mass_kg > 0 ? th->mass_kg : BC_NAN);
			bc_out_table_only(row);
		}
	}
	{
		/* SPEC 4.18: the file's sources and its leading comment, JSON only
		 * until 4.18's output changes move the tables */
		struct bc_onode *src = bc_out_arr(d, r, "source", "Sources");

		bc_out_json_only(r);
		for (i = 0; i < c->vdoc.nsource; i++)
			bc_out_str(d, src, NULL, NULL, c->vdoc.source[i]);
		bc_out_str(d, r, "header_comment", "File comment", c->vdoc.header_comment);
		bc_out_json_only(r);
	}
	if (bc_ytree_get(c->vdoc.tree, "ambient_temperature"))
		bc_out_num(d, r, "ambient_temperature", "Ambient temperature", BC_Q_TEMP, 1, v->ambient_k);
	if (v->category != BC_CAT_NONE)
		bc_out_str(d, r, "category", "Vehicle category (ECE)", bc_category_name(v->category));
	if (v->max_speed_mps > 0)
		bc_out_num(d, r, "max_speed", "Maximum speed", BC_Q_SPEED, 1, v->max_speed_mps);
	{
		char list[BC_MAX_REVIEW * 40] = "";
		size_t k, used = 0;

		for (k = 0; k < c->vdoc.nreview; k++) {
			int w = snprintf(list + used, sizeof list - used, "%s%.38s", k ? "," : "", c->vdoc.review[k].name);

			if (w < 0 || (size_t)w >= sizeof list - used)
				break;
			used += (size_t)w;
		}
		bc_out_str(d, r, "review_standards", "Standards to review against", list);
	}
	bc_out_num(d, r, "wet_road_valve", "Wet-road valve front pressure factor", BC_Q_NONE, 3,
		   v->has_wet_road_valve ? v->wet_road_valve : BC_NAN);
	if (c->vdoc.retarder.present) {
		const struct bc_retarder_spec *rs = &c->vdoc.retarder;
		static const char *const kinds[] = { "force", "deceleration", "power" };
		static const enum bc_qty qs[] = { BC_Q_FORCE, BC_Q_ACCEL, BC_Q_POWER };

		o = bc_out_obj(d, r, "retarder", "Retarder");
		bc_out_str(d, o, "given", "Given as", kinds[rs->kind]);
		bc_out_num(d, o, kinds[rs->kind], "Value", qs[rs->kind], 3, rs->value);
		bc_out_num(d, o, "speed", "At speed", BC_Q_SPEED, 2, rs->has_speed ? rs->speed_mps : BC_NAN);
	}

	o = bc_out_obj(d, r, "valve", "Proportioning valve");
	bc_out_bool(d, o, "present", "Present", v->valve.present);
	bc_out_num(d, o, "knee", "Knee", BC_Q_PRESSURE, 1, v->valve.present ? v->valve.knee_pa : BC_NAN);
	bc_out_num(d, o, "slope", "Slope", BC_Q_NONE, 3, v->valve.present ? v->valve.slope : BC_NAN);
	bc_cli_valve_kind(c, o, o, v, NULL, 0);
	if (v->valve.present) {
		/* SPEC 4.14: the axles it acts on, JSON only */
		struct bc_onode *names = bc_out_arr(d, o, "axles", "Acts on");

		bc_out_json_only(o);
		for (i = 0; i < (size_t)v->naxles; i++)
			if (v->axle[i].valved)
				bc_out_str(d, names, NULL, NULL, v->axle[i].name);
	}

	o = bc_out_obj(d, r, "hydraulics", "Hydraulics");
	bc_out_bool(d, o, "present", "Present", h->present);
	bc_out_num(d, o, "pedal_ratio", "Pedal ratio", BC_Q_NONE, 3, h->present ? h->pedal_ratio : BC_NAN);
	bc_out_num(d, o, "master_cylinder_diameter", "Master cylinder diameter", BC_Q_SHORT, 2,
		   h->present ? h->mc_diameter_m : BC_NAN);
	b = bc_out_obj(d, o, "booster", "Booster");
	bc_out_bool(d, b, "present", "Present", h->booster.present);
	bc_out_num(d, b, "ratio", "Boost ratio", BC_Q_NONE, 3, h->booster.present ? h->booster.ratio : BC_NAN);
	bc_out_num(d, b, "diameter", "Diaphragm diameter", BC_Q_SHORT, 1,
		   h->booster.present && h->booster.diameter_m > 0 ? h->booster.diameter_m : BC_NAN);
	bc_out_num(d, b, "vacuum", "Vacuum (pressure difference)", BC_Q_PRESSURE, 2,
		   h->booster.present && h->booster.vacuum_pa > 0 ? h->booster.vacuum_pa : BC_NAN);
	bc_out_num(d, o, "compliance_volume", "Compliance volume", BC_Q_VOLUME, 3,
		   h->compliance_pa > 0 ? h->compliance_m3 : BC_NAN);
	bc_out_num(d, o, "compliance_pressure", "Compliance at pressure", BC_Q_PRESSURE, 1,
		   h->compliance_pa > 0 ? h->compliance_pa : BC_NAN);
	bc_out_num(d, o, "max_pressure", "Pressure rating", BC_Q_PRESSURE, 1,
		   h->present && h->max_pressure_pa > 0 ? h->max_pressure_pa : BC_NAN);
	if (!(h->present && h->max_pressure_pa > 0))
		bc_out_json_only(o);
	if (h->bar.present) {
		/* SPEC 4.17: the bar, its ratio s/(1 - s) and the rear line's k */
		double s = h->bar.front_share, ratio = s / (1 - s);
		struct bc_onode *bb = bc_out_obj(d, o, "balance_bar", "Balance bar");

		bc_out_num(d, bb, "front_share", "Front share of the pushrod force s", BC_Q_NONE, 4, s);
		bc_out_num(d, bb, "ratio", "Ratio s/(1 - s)", BC_Q_NONE, 4, ratio);
		bc_out_bool(d, bb, "beyond_range", "Beyond 2:1", !(ratio >= 0.5 && ratio <= 2));
		bc_out_num(d, bb, "front_master_cylinder_diameter", "Front master cylinder", BC_Q_SHORT, 2,
			   h->bar.front_mc_m);
		bc_out_num(d, bb, "rear_master_cylinder_diameter", "Rear master cylinder", BC_Q_SHORT, 2, h->bar.rear_mc_m);
		bc_out_num(d, bb, "rear_pressure_ratio", "Rear line / application pressure k", BC_Q_NONE, 5, h->bar.k);
		if (!(ratio >= 0.5 && ratio <= 2))
			fprintf(c->err, "brakecalc: warning: the balance bar's setting s/(1 - s) = %.3g is beyond 2:1 "
				"(bar makers advise changing a master cylinder instead)\n", ratio);
	}
	if (v->air.present) {
		o = bc_out_obj(d, r, "air_system", "Air system");
		bc_out_num(d, o, "supply_pressure", "Supply pressure", BC_Q_PRESSURE, 1, v->air.supply_pa);
		bc_out_num(d, o, "warning_pressure", "Low-pressure warning", BC_Q_PRESSURE, 1,
			   v->air.warning_pa > 0 ? v->air.warning_pa : BC_NAN);
		bc_out_num(d, o, "spring_apply_pressure", "Spring brakes apply at", BC_Q_PRESSURE, 1,
			   v->air.spring_apply_pa > 0 ? v->air.spring_apply_pa : BC_NAN);
		bc_out_num(d, o, "reservoir_volume", "Reservoir volume", BC_Q_VOLUME, 3,
			   v->air.reservoir_m3 > 0 ? v->air.reservoir_m3 : BC_NAN);
		bc_out_num(d, o, "chamber_volume", "Chamber volume (all brakes)", BC_Q_VOLUME, 3, bc_air_chamber_volume(v));
	}
	{
		double pmax;
		enum bc_limited_by by;

		/* the achievable application pressure without a pedal limit */
		if (bc_pressure_limit(v, 0, false, &pmax, &by) == BC_OK) {
			/* SPEC 4.13: only where a limit exists */
			if (isfinite(pmax)) {
				bc_out_num(d, r, "pressure_limit", "Pressure the system can make", BC_Q_PRESSURE, 1, pmax);
				bc_out_str(d, r, "pressure_limit_source", "Pressure limited by", bc_cli_limit_source(by));
			}
		}
	}

	/* SPEC 4.14: the two supports (lone axles here) and their spacing, JSON only */
	arr = bc_out_arr(d, r, "supports", "Supports");
	bc_out_json_only(r);
	for (i = 0; i < BC_NSUPPORTS; i++) {
		struct bc_onode *names;
		double C = BC_NAN;
		size_t j;

		row = bc_out_row(d, arr);
		names = bc_out_arr(d, row, "axles", "axles");
		for (j = 0; j < (size_t)v->naxles; j++)
			if (v->axle[j].support == (int)i) {
				bc_out_str(d, names, NULL, NULL, v->axle[j].name);
				if (isnan(C))
					C = v->axle[j].transfer_c; /* the leading axle's c */
			}
		bc_out_num(d, row, "position", "x", BC_Q_LENGTH, 3, v->support_x_m[i]);
		bc_out_num(d, row, "static_load", "static load", BC_Q_FORCE, 1, c->load->static_n[i]);
		bc_out_num(d, row, "load_transfer", "C", BC_Q_NONE, 4, C);
	}
	bc_out_num(d, r, "support_spacing", "Support spacing l_s", BC_Q_LENGTH, 3, v->wheelbase_m);
	bc_out_json_only(r);

	o = bc_out_obj(d, r, "response", "Response");
	bc_out_bool(d, o, "per_axle", "Per axle", v->per_axle_response);

	if (v->nreqs) {
		arr = bc_out_arr(d, r, "requirements", "Requirements");
		for (i = 0; i < v->nreqs; i++) {
			row = bc_out_row(d, arr);
			bc_out_str(d, row, "name", "name", v->reqs[i].name);
			bc_out_str(d, row, "load", "load", v->loads[v->reqs[i].load].name);
			bc_out_num(d, row, "mu", "mu", BC_Q_NONE, 3, v->reqs[i].mu);
			bc_out_num(d, row, "required_z", "z", BC_Q_Z, 4, v->reqs[i].z);
		}
	}
	return BC_EXIT_OK;
}
