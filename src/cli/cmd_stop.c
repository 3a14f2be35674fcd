/* brakecalc stop: stopping distance, time, energy and power (SPEC 4.7). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

enum {
	O_SPEED = 1, O_FINAL, O_DECEL, O_FORCE, O_PRESSURE, O_PEDAL, O_MU, O_GRADE, O_NO_AERO,
	O_NO_ROLLING, O_CLEARANCE, O_RISE, O_EMERGENCY, O_CIRCUIT, O_WET, O_PEDAL_LIMIT, O_OVER_LIMIT, O_GEAR
};

static const struct bc_optdef stop_opts[] = {
	{ "speed", 1, O_SPEED },       { "final-speed", 1, O_FINAL }, { "decel", 1, O_DECEL },
	{ "force", 1, O_FORCE },       { "pressure", 1, O_PRESSURE }, { "pedal-force", 1, O_PEDAL },
	{ "mu", 1, O_MU },             { "grade", 1, O_GRADE },       { "no-aero", 0, O_NO_AERO },
	{ "no-rolling", 0, O_NO_ROLLING }, { "clearance-time", 1, O_CLEARANCE },
	{ "rise-time", 1, O_RISE },    { "emergency", 0, O_EMERGENCY }, { "circuit-failure", 1, O_CIRCUIT },
	{ "wet-road", 0, O_WET },      { "pedal-force-limit", 1, O_PEDAL_LIMIT },
	{ "allow-over-limit", 0, O_OVER_LIMIT }, { "gear", 1, O_GEAR },
};

const struct bc_optset bc_stop_optset = BC_OPTSET(stop_opts);

struct stop_args {
	unsigned seen;
	int mode; /* O_DECEL .. O_MU */
	enum bc_brake_state state;
	double speed, final_speed, value, grade, clearance, rise, pedal_limit;
	double p_max;               /* achievable application pressure (inf: none) */
	enum bc_limited_by p_max_by;
	const char *failed;         /* --circuit-failure's circuit or axle */
	char state_name[64];
	bool surface_at_speed;      /* --mu follows the lock limit at each speed (SPEC 4.17) */
	int gear;                   /* --gear N (0: the clutch open) */
	const struct bc_vehicle *vs; /* the vehicle the speed model uses (--no-aero: without aero) */
};

/* SPEC 4.17 in use: the stop gains its force and energy terms. */
static bool speed_terms_used(const struct bc_vehicle *v)
{
	return bc_aero_moves_loads(v) || v->rolling_split || v->friction.nspeed > 0 || v->friction.has_slope;
}

/* What reached each brake (SPEC 4.13): the stop's `axles` and
 * `application_pressure`. */
struct applied {
	double pa;                  /* NaN: no service application (spring brakes only) */
	double pressure[BC_MAX_AXLES]; /* line pressure after the valves */
	enum bc_limited_by by[BC_MAX_AXLES];
	double force[BC_MAX_AXLES];    /* ground brake force */
	bool locked[BC_MAX_AXLES];     /* at its lock limit */
	bool has_temp;                 /* SPEC 4.16: one brake's bulk temperature at the start and end */
	double temp0[BC_MAX_AXLES], temp1[BC_MAX_AXLES];
};

static const char *const mode_names[] = {
	[O_DECEL] = "decel", [O_FORCE] = "force", [O_PRESSURE] = "pressure",
	[O_PEDAL] = "pedal-force", [O_MU] = "mu",
};

static int stop_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct stop_args *a = state;

	if (id >= O_DECEL && id <= O_MU) {
		if (a->mode) {
			bc_err_set(&c->e, "--%s and --%s: give exactly one way to say how hard it brakes",
				   mode_names[a->mode], mode_names[id]);
			return -1;
		}
		a->mode = id;
	}
	switch (id) {
	case O_SPEED: {
		struct bc_qdec dec;

		/* a typed speed prints back as typed (SPEC 4.18) */
		if (bc_cli_qty_dec(c, opt, arg, BC_DIM_SPEED, 0, &a->speed, &dec))
			return -1;
		c->doc.grid_unit_si = dec.factor;
		return 0;
	}
	case O_FINAL: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->final_speed);
	case O_DECEL: return bc_cli_qty(c, opt, arg, BC_DIM_ACCEL, 0, &a->value);
	case O_FORCE: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->value);
	case O_PRESSURE: return bc_cli_qty(c, opt, arg, BC_DIM_PRESSURE, 0, &a->value);
	case O_PEDAL: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->value);
	case O_MU: return bc_cli_num(c, opt, arg, 0, 10, &a->value);
	case O_GRADE: return bc_cli_qty(c, opt, arg, BC_DIM_NONE, BC_QF_GRADE, &a->grade);
	case O_CLEARANCE: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->clearance);
	case O_RISE: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->rise);
	case O_PEDAL_LIMIT: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal_limit);
	case O_GEAR: return bc_cli_gear_opt(c, opt, arg, &a->gear);
	case O_EMERGENCY:
	case O_CIRCUIT:
		if (a->state != BC_STATE_SERVICE) {
			bc_err_set(&c->e, "--emergency and --circuit-failure: give one brake state");
			return -1;
		}
		if (id == O_EMERGENCY) {
			a->state = BC_STATE_EMERGENCY;
			return 0;
		}
		a->state = BC_STATE_FAIL_FRONT; /* resolved against the vehicle after parsing */
		a->failed = arg;
		return 0;
	default: return 0;
	}
}

/* Line pressure for --pedal-force through the pedal, booster and master
 * cylinder (SPEC 4.6). */
static int pedal_pressure(struct bc_cli *c, const struct stop_args *a, double pedal_n, double *pa)
{
	if (bc_cli_pedal_pressure(c, "stop --pedal-force", "--pedal-force", pedal_n, pa))
		return -1;
	if (BC_SEEN(a, O_PEDAL_LIMIT) && pedal_n > a->pedal_limit && !BC_SEEN(a, O_OVER_LIMIT)) {
		bc_err_set(&c->e, "--pedal-force: %g N is above --pedal-force-limit %g N; --allow-over-limit computes "
			   "it anyway", pedal_n, a->pedal_limit);
		return -1;
	}
	return bc_cli_check_over_limit(c, "--pedal-force", *pa, a->p_max, a->p_max_by, BC_SEEN(a, O_OVER_LIMIT));
}

/* The service application at pa: each axle's pressure after its valves. */
static void applied_at(const struct bc_vehicle *v, double pa, enum bc_limited_by by, struct applied *ap)
{
	int j;

	ap->pa = pa;
	for (j = 0; j < v->naxles; j++) {
		ap->pressure[j] = bc_axle_pressure(v, j, pa);
		ap->by[j] = by;
		ap->locked[j] = false;
	}
}

/* Each axle's force at application pressure pa (0 where pa is not a number). */
static void forces_at(const struct bc_vehicle *v, double pa, double *f)
{
	int j;

	if (isnan(pa))
		for (j = 0; j < v->naxles; j++)
			f[j] = 0;
	else
		bc_axle_forces(v, pa, f);
}

/* Brake force and each axle's share of it for the chosen mode. */
static int brake_force(struct bc_cli *c, const struct stop_args *a, double *fb, struct bc_stop_in *in,
		       const char **limiting, struct applied *ap)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	const struct bc_load *ld = c->load;
	double f[BC_MAX_AXLES] = { 0 }, sum = 0, pa = BC_NAN;
	int j;
	struct bc_mu_point mp;
	struct bc_application app;
	struct bc_vehicle vg; /* with the driveline engaged at the initial speed (--mu --gear) */

	*limiting = NULL;
	switch (a->mode) {
	case O_DECEL:
	case O_FORCE:
		*fb = a->mode == O_DECEL ? a->value * v->rotating_mass_factor * ld->mass_kg : a->value;
		if (!(*fb >= 0)) {
			bc_err_set(&c->e, "--%s must be >= 0", mode_names[a->mode]);
			return -1;
		}
		/* The share the installed brakes would have at that force. */
		if (bc_pressure_for_force(v, *fb, &pa) != BC_OK)
			pa = BC_NAN;
		forces_at(v, pa, f);
		if (pa > a->p_max * (1 + 1e-12))
			fprintf(c->err, "brakecalc: warning: --%s needs %.6g kPa, above the %.6g kPa the system can make (%s)\n",
				mode_names[a->mode], pa / 1e3, a->p_max / 1e3, bc_cli_limit_source(a->p_max_by));
		applied_at(v, pa, BC_LIM_NONE, ap);
		break;
	case O_PEDAL:
		if (pedal_pressure(c, a, a->value, &pa))
			return -1;
		forces_at(v, pa, f);
		*fb = bc_total_force(v, pa);
		applied_at(v, pa, BC_LIM_NONE, ap);
		break;
	case O_PRESSURE:
		if (!(a->value >= 0)) {
			bc_err_set(&c->e, "--pressure must be >= 0");
			return -1;
		}
		if (bc_cli_check_over_limit(c, "--pressure", a->value, a->p_max, a->p_max_by, BC_SEEN(a, O_OVER_LIMIT)))
			return -1;
		forces_at(v, a->value, f);
		*fb = bc_total_force(v, a->value);
		applied_at(v, a->value, BC_LIM_NONE, ap);
		break;
	case O_MU: {
		/* at the initial speed's loads and friction when the lock limit
		 * follows the speed (SPEC 4.17) */
		struct bc_load ldv;
		struct bc_speed_terms t;
		double mu = a->value;

		if (a->surface_at_speed) {
			v = a->vs; /* --no-aero: its copy without aero, as bc_stop takes it */
			if (bc_load_at_speed(v, ld, a->speed, &ldv, &t) != BC_OK &&
			    bc_cli_load_at_speed(c, ld, a->speed, &ldv, &t))
				return -1;
			ld = &ldv;
			mu *= t.friction_factor;
			if (a->gear > 0) {
				/* the driven axles' brakes get the limit less the driveline's force */
				vg = *v;
				bc_driveline_forces(&vg, a->gear, a->speed, vg.drive_n);
				v = &vg;
			}
		}
		if (!(a->value > 0) || bc_efficiency_at_mu(v, ld, mu, &mp) != BC_OK ||
		    bc_unlocked_application(v, ld, mu, a->p_max, a->p_max_by, &app) != BC_OK) {
			if (a->value > 0 && mp.first_falling)
				bc_err_set(&c->e, "--mu: on mu %g at %.2f km/h an axle would lock beyond the peak of mu N "
					   "(friction.load): mu N falls with load there", a->value, a->speed * 3.6);
			else
				bc_err_set(&c->e, "--mu: no wheels-unlocked brake force on mu %g", a->value);
			return -1;
		}
		if (app.capped) {
			/* the system cannot push the brakes to the lock: no wheel locks */
			pa = app.pa;
			*fb = 0;
			for (j = 0; j < v->naxles; j++) {
				f[j] = app.force_n[j];
				*fb += f[j];
			}
		} else if (a->surface_at_speed) {
			/* the brakes' own forces at the lock (the driveline's apart) */
			pa = app.pa;
			*fb = 0;
			for (j = 0; j < v->naxles; j++) {
				f[j] = app.force_n[j];
				*fb += f[j];
			}
			*limiting = mp.rear_liftoff ? "rear (lift-off)" : v->axle[mp.limiting].name;
		} else {
			*fb = mp.z_max * bc_load_weight(ld);
			if (bc_pressure_for_force(v, *fb, &pa) == BC_OK)
				bc_axle_forces(v, pa, f);
			*limiting = mp.rear_liftoff ? "rear (lift-off)" : v->axle[mp.limiting].name;
		}
		ap->pa = app.pa;
		for (j = 0; j < v->naxles; j++) {
			ap->pressure[j] = app.pressure_pa[j];
			ap->by[j] = app.by[j];
		}
		break;
	}
	default:
		bc_err_set(&c->e, "say how hard it brakes: --decel, --force, --pressure, --pedal-force or --mu");
		return -1;
	}
	for (j = 0; j < v->naxles; j++) {
		ap->force[j] = f[j];
		ap->locked[j] = ap->by[j] == BC_LIM_LOCK;
		sum += f[j];
	}
	if (!(sum > 0)) {
		/* no force: the installed split at low pressure */
		for (j = 0; j < v->naxles; j++)
			f[j] = bc_circuit_pressure(v, v->axle[j].circuit, bc_axle_force_per_pa(&v->axle[j]));
	}
	bc_stop_shares(in, f, v->naxles);
	return 0;
}

/* The first support's share of the brake force. */
static double front_share(const struct bc_vehicle *v, const struct bc_stop_in *in)
{
	double s = 0;
	int j;

	for (j = 0; j < v->naxles; j++)
		if (bc_axle_side(v, j) == BC_FRONT)
			s += in->share[j];
	return s;
}

static const char *const state_names[] = {
	[BC_STATE_SERVICE] = "service", [BC_STATE_EMERGENCY] = "emergency",
	[BC_STATE_FAIL_FRONT] = "circuit-failure front", [BC_STATE_FAIL_REAR] = "circuit-failure rear",
};

/* The brake state's name; --circuit-failure resolved against the vehicle. */
static int resolve_failure(struct bc_cli *c, struct stop_args *a)
{
	char buf[56];

	if (a->failed && bc_cli_failure(c, "--circuit-failure", a->failed, &a->state))
		return -1;
	if (bc_state_is_failure(a->state))
		snprintf(a->state_name, sizeof a->state_name, "circuit-failure %s",
			 bc_cli_failure_name(c, a->state, buf, sizeof buf));
	else
		snprintf(a->state_name, sizeof a->state_name, "%s", state_names[a->state]);
	return 0;
}

/* Forces and responses of a failed or emergency state (SPEC 4.8). */
static int state_force(struct bc_cli *c, const struct stop_args *a, struct bc_stop_in *in,
		       struct bc_state_forces *sf, struct applied *ap)
{
	const struct bc_vehicle *v = &c->vdoc.v, *vs;
	struct bc_vehicle vtmp;
	double pa = 0, mu = 0, sum, load[BC_MAX_AXLES];
	enum bc_status st;
	int i;

	switch (a->mode) {
	case 0:
		if (a->state != BC_STATE_EMERGENCY) {
			bc_err_set(&c->e, "--circuit-failure: say how hard the intact circuit brakes: "
				   "--pressure, --pedal-force or --mu");
			return -1;
		}
		break;
	case O_PRESSURE:
	case O_PEDAL:
		if (a->state == BC_STATE_EMERGENCY) {
			bc_err_set(&c->e, "--emergency takes no brake input (the spring torques are fixed); "
				   "--mu limits them on a surface");
			return -1;
		}
		if (a->mode == O_PRESSURE) {
			if (!(a->value >= 0)) {
				bc_err_set(&c->e, "--pressure must be >= 0");
				return -1;
			}
			if (bc_cli_check_over_limit(c, "--pressure", a->value, a->p_max, a->p_max_by,
						    BC_SEEN(a, O_OVER_LIMIT)))
				return -1;
			pa = a->value;
		} else if (pedal_pressure(c, a, a->value, &pa)) {
			return -1;
		}
		break;
	case O_MU:
		mu = a->value;
		if (!(mu > 0)) {
			bc_err_set(&c->e, "--mu must be > 0");
			return -1;
		}
		break;
	default:
		bc_err_set(&c->e, "--%s with --%s: a failed or emergency state takes --pressure, --pedal-force "
			   "or --mu", mode_names[a->mode], a->state == BC_STATE_EMERGENCY ? "emergency" : "circuit-failure");
		return -1;
	}
	if (a->state == BC_STATE_EMERGENCY) {
		bool any = false;

		for (i = 0; i < v->naxles; i++)
			any |= v->axle[i].spring.present;
		if (!any)
			return bc_cli_needs(c, "stop --emergency", "brakes.front.emergency"), -1;
	}
	st = bc_state_forces(v, c->load, a->state, pa, mu, a->p_max, sf);
	if (st != BC_OK) {
		bc_err_set(&c->e, "stop: %s on mu %g: %s", a->state_name, mu, bc_status_str(st));
		return -1;
	}
	vs = bc_vehicle_at_state(v, c->load, a->state, &vtmp);
	ap->pa = a->state == BC_STATE_EMERGENCY ? BC_NAN : pa;
	bc_axle_loads(v, c->load, sf->force_n, load, NULL);
	for (i = 0; i < v->naxles; i++) {
		ap->by[i] = BC_LIM_NONE;
		ap->pressure[i] = BC_NAN;
		ap->force[i] = sf->force_n[i];
		ap->locked[i] = sf->locked[i];
		if (bc_state_axle_failed(v, a->state, (int)i))
			continue; /* on its spring brake or nothing: no service pressure */
		if (mu > 0) {
			/* the intact axle's pressure rose to its lock limit or to p_max
			 * (an inertia valve's knee as the failed state senses it) */
			double pl = bc_axle_pressure_for_force(&v->axle[i], sf->force_n[i]);
			double pai = bc_application_for_axle_pressure(vs, (int)i, pl);

			ap->pressure[i] = pl;
			ap->pa = pai;
			/* at its lock limit, or below it: another axle of the common
			 * line locked first (groups) */
			ap->by[i] = !(sf->force_n[i] > 0) ? BC_LIM_NONE
				    : isfinite(a->p_max) && !(pai < a->p_max * (1 - 1e-9)) ? a->p_max_by
				    : sf->force_n[i] >= mu * load[i] * (1 - 1e-9) ? BC_LIM_LOCK : BC_LIM_AXLE;
		} else {
			ap->pressure[i] = bc_axle_pressure(vs, (int)i, pa);
		}
	}
	for (i = 0; i < v->naxles; i++) {
		if (sf->locked[i])
			fprintf(c->err, "brakecalc: warning: the %s spring brake would exceed the lock limit on mu %g: "
				"held at that limit and reported locked (the quasi-static model does not "
				"describe the slide)\n", c->vdoc.v.axle[i].name, mu);
		in->resp[i] = sf->resp[i];
		/* --clearance-time / --rise-time override the service brakes only */
		if (!sf->on_spring[i] && BC_SEEN(a, O_CLEARANCE))
			in->resp[i].clearance_s = a->clearance;
		if (!sf->on_spring[i] && BC_SEEN(a, O_RISE))
			in->resp[i].rise_s = a->rise;
	}
	sum = 0;
	for (i = 0; i < v->naxles; i++)
		sum += sf->force_n[i];
	in->brake_force_n = sum;
	bc_stop_shares(in, sf->force_n, v->naxles);
	return 0;
}

/* SPEC 4.16: one brake's bulk temperature at the start (ambient) and the end
 * of the stop, the thermal model on stop's own forces (its full force split
 * by its shares, each axle's response), no fade or slip; only where every
 * braked axle has the keys and the force is not the surface's at each
 * speed. */
static void stop_temperatures(struct bc_cli *c, const struct stop_args *a, const struct bc_stop_in *in, struct applied *ap)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_th_opts o;
	struct bc_th_run *run;
	struct bc_th_app_out out;
	int j;

	ap->has_temp = false;
	if (!bc_vehicle_has_thermal(v) || a->surface_at_speed || !(in->brake_force_n > 0) || !(a->speed > a->final_speed))
		return;
	bc_th_opts_default(&o, v, c->load);
	o.fade = false; /* stop's forces: no fade or slip */
	for (j = 0; j < v->naxles; j++) {
		o.resp[j] = in->resp[j];
		o.share[j] = in->share[j];
	}
	o.fixed_shares = true;
	o.aero = in->aero;
	o.rolling = in->rolling;
	o.grade = in->grade;
	o.gear = in->gear;
	run = malloc(sizeof *run);
	if (!run)
		return;
	if (bc_th_init(run, v, &o) == BC_OK &&
	    bc_th_apply(run, a->speed, a->final_speed, BC_TH_FORCE, in->brake_force_n, &out) == BC_OK) {
		for (j = 0; j < v->naxles; j++) {
			ap->temp0[j] = out.temp_start_k[j];
			ap->temp1[j] = out.temp_end_k[j];
		}
		ap->has_temp = true;
	}
	free(run);
}

/* application_pressure, pressure_limit and the axles array (SPEC 4.13): in
 * JSON always; in tables and CSV only when the vehicle has a pressure limit,
 * so that the outputs of files without one keep their bytes. */
static void put_applied(struct bc_cli *c, const struct stop_args *a, const struct applied *ap)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root;
	bool limited = isfinite(a->p_max);

	bc_out_num(d, r, "application_pressure", "Application pressure", BC_Q_PRESSURE, 1, ap->pa);
	if (!limited)
		bc_out_json_only(r);
	if (limited) {
		bc_out_num(d, r, "pressure_limit", "Pressure the system can make", BC_Q_PRESSURE, 1, a->p_max);
		bc_out_str(d, r, "pressure_limit_source", "Pressure limited by", bc_cli_limit_source(a->p_max_by));
	}
	{
		struct bc_onode *arr = bc_cli_axle_rows(c, r, "Axles", ap->pressure, ap->by, ap->force, ap->locked), *row;
		int i;

		for (row = arr->child, i = 0; ap->has_temp && row; row = row->next, i++) {
			if (!c->vdoc.v.thermal[i].present)
				continue;
			bc_out_num(d, row, "temperature_start", "T start", BC_Q_TEMP, 1, ap->temp0[i]);
			bc_out_num(d, row, "temperature_end", "T end", BC_Q_TEMP, 1, ap->temp1[i]);
		}
	}
	if (!limited || c->fmt == BC_FMT_CSV)
		bc_out_json_only(r);
}

int cmd_stop(struct bc_cli *c, int argc, char **argv)
{
	struct stop_args a;
	struct bc_stop_in in;
	struct bc_stop_out o, oi;
	struct bc_stop_in ini;
	struct bc_state_forces sf;
	struct bc_vehicle *v;
	bool intact_ok = false;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root;
	const char *limiting;
	struct applied ap, api;
	struct bc_vehicle vna;
	const struct bc_vehicle *vstop;
	enum bc_status st;
	int i;

	memset(&a, 0, sizeof a);
	memset(&in, 0, sizeof in);
	if (bc_cli_parse(c, argc, argv, bc_stop_optset.defs, bc_stop_optset.n, stop_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	vstop = v;
	if (resolve_failure(c, &a))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "stop --wet-road"))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_PEDAL_LIMIT) && !(a.pedal_limit > 0)) {
		bc_err_set(&c->e, "--pedal-force-limit must be > 0");
		return BC_EXIT_USAGE;
	}
	if (bc_cli_pressure_limit(c, "stop --pedal-force-limit", BC_SEEN(&a, O_PEDAL_LIMIT) ? a.pedal_limit : 0,
				  &a.p_max, &a.p_max_by))
		return BC_EXIT_USAGE;
	if (!BC_SEEN(&a, O_SPEED)) {
		bc_err_set(&c->e, "stop needs --speed");
		return BC_EXIT_USAGE;
	}
	if (!(a.speed >= 0) || !(a.final_speed >= 0) || !(a.clearance >= 0) || !(a.rise >= 0)) {
		bc_err_set(&c->e, "--speed, --final-speed, --clearance-time and --rise-time must be >= 0");
		return BC_EXIT_USAGE;
	}
	if (a.final_speed > a.speed) {
		bc_err_set(&c->e, "--final-speed must not exceed --speed");
		return BC_EXIT_USAGE;
	}
	in.v0_mps = a.speed;
	in.v1_mps = a.final_speed;
	in.grade = a.grade;
	in.aero = !BC_SEEN(&a, O_NO_AERO);
	in.rolling = !BC_SEEN(&a, O_NO_ROLLING);
	for (i = 0; i < v->naxles; i++) {
		in.resp[i] = v->axle[i].response;
		if (BC_SEEN(&a, O_CLEARANCE))
			in.resp[i].clearance_s = a.clearance;
		if (BC_SEEN(&a, O_RISE))
			in.resp[i].rise_s = a.rise;
	}
	/* SPEC 4.17: on a surface the brake force follows the lock limit at
	 * each speed where downforce, a drag height or the friction moves it */
	if (BC_SEEN(&a, O_GEAR)) {
		if (bc_cli_gear_check(c, a.gear))
			return BC_EXIT_USAGE;
		if (a.state != BC_STATE_SERVICE) {
			bc_err_set(&c->e, "--gear goes with the service brakes (not --emergency or --circuit-failure)");
			return BC_EXIT_USAGE;
		}
		in.gear = a.gear;
	}
	a.surface_at_speed = a.mode == O_MU && a.state == BC_STATE_SERVICE &&
			     ((in.aero && bc_aero_moves_loads(v)) || v->friction.nspeed > 0 || v->friction.has_slope ||
			      a.gear > 0);
	if (a.surface_at_speed && !in.aero) {
		/* --no-aero: the friction alone moves the limit */
		vna = *v;
		memset(&vna.aero, 0, sizeof vna.aero);
		vna.drag_c_kg_per_m = 0;
		vstop = &vna;
	}
	a.vs = vstop;
	if (a.surface_at_speed && a.gear > 0 &&
	    bc_cli_gear_locks(c, vstop, a.gear, a.value, a.speed, fmax(a.final_speed, v->driveline.declutch_mps)))
		return BC_EXIT_USAGE;
	if (a.surface_at_speed) {
		in.surface_mu = a.value;
		in.surface_p_max_pa = a.p_max;
	}
	in.energy_terms = speed_terms_used(v) || a.gear > 0;
	ini = in;
	limiting = NULL;
	if (a.state != BC_STATE_SERVICE) {
		if (state_force(c, &a, &in, &sf, &ap))
			return BC_EXIT_USAGE;
		/* the intact system with the same input, for comparison */
		if (a.mode && brake_force(c, &a, &ini.brake_force_n, &ini, &limiting, &api) == 0 &&
		    bc_stop(v, c->load, &ini, &oi) == BC_OK)
			intact_ok = true;
		limiting = NULL;
	} else if (brake_force(c, &a, &in.brake_force_n, &in, &limiting, &ap)) {
		return BC_EXIT_USAGE;
	}
	st = bc_stop(vstop, c->load, &in, &o);
	if (st == BC_ENOSTOP) {
		if (!isnan(o.stop_speed_mps))
			bc_err_set(&c->e, "the vehicle cannot stop: at %.2f km/h the retarding force is <= 0 "
				   "(brakes, rolling and drag against the grade)", o.stop_speed_mps * 3.6);
		else if (!isnan(o.terminal_speed_mps))
			bc_err_set(&c->e, "the vehicle cannot stop: on this grade it only slows to %.2f km/h "
				   "(brakes and drag balance the downhill force)", o.terminal_speed_mps * 3.6);
		else
			bc_err_set(&c->e, "the vehicle cannot stop: the brakes do not hold it on this grade "
				   "(retarding force %.1f N <= 0)", o.f0_n);
		return BC_EXIT_USAGE;
	}
	if (st == BC_ENOROOT && a.surface_at_speed) {
		/* which: the driveline alone locking its wheels, or a first lock past
		 * the peak of mu N, at the speed the stop met it */
		double sp = isfinite(o.surface_fail_mps) ? o.surface_fail_mps : a.speed;

		int k;

		/* the speed was a step's start: the lock lies at or just below it */
		for (k = 0; a.gear > 0 && k <= 100 && sp * (1 - 0.01 * k) > v->driveline.declutch_mps; k++)
			if (bc_cli_gear_locks(c, vstop, a.gear, a.value, sp * (1 - 0.01 * k), sp * (1 - 0.01 * k)))
				return BC_EXIT_USAGE;
		bc_err_set(&c->e, "--mu: no wheels-unlocked brake force on mu %g at %.2f km/h%s", a.value, sp * 3.6,
			   v->friction.has_load ? " (its first axle would lock beyond the peak of mu N: friction.load)" : "");
		return BC_EXIT_USAGE;
	}
	if (st != BC_OK) {
		bc_err_set(&c->e, "stop: %s", bc_status_str(st));
		return BC_EXIT_USAGE;
	}
	bc_out_str(d, r, "load", "Load", c->load->name);
	bc_out_str(d, r, "mode", "Brake input", a.mode ? mode_names[a.mode] : "spring brakes");
	/* SPEC 4.18: the surface of --mu (null in the other modes, which tables
	 * and CSV leave out) */
	bc_out_num(d, r, "mu", "Surface friction", BC_Q_NONE, 3, a.mode == O_MU ? a.value : BC_NAN);
	if (a.mode != O_MU)
		bc_out_json_only(r);
	bc_out_str(d, r, "brake_state", "Brake state", a.state_name);
	if (v->wet_road_engaged)
		bc_out_num(d, r, "wet_road_valve", "Wet-road valve (front pressure factor)", BC_Q_NONE, 3,
			   v->wet_road_valve);
	bc_out_num(d, r, "initial_speed", "Initial speed", BC_Q_SPEED, 2, a.speed);
	bc_out_grid(r);
	bc_out_num(d, r, "final_speed", "Final speed", BC_Q_SPEED, 2, a.final_speed);
	bc_out_num(d, r, "grade", "Grade (rise/run)", BC_Q_PERCENT, 2, a.grade);
	bc_out_num(d, r, "brake_force", "Brake force", BC_Q_FORCE, 1, o.brake_force_n);
	bc_out_num(d, r, "front_share", "Front share of brake force", BC_Q_NONE, 4, front_share(v, &in));
	if (a.state != BC_STATE_SERVICE) {
		double sup[BC_NSUPPORTS] = { 0, 0 };
		bool lk[BC_NSUPPORTS] = { false, false };
		int first[BC_NSUPPORTS] = { -1, -1 };

		for (i = 0; i < v->naxles; i++) {
			int g = bc_axle_side(v, (int)i);

			sup[g] += sf.force_n[i];
			lk[g] |= sf.locked[i];
			if (first[g] < 0)
				first[g] = (int)i;
		}
		bc_out_num(d, r, "front_force", "Front axle brake force", BC_Q_FORCE, 1, sup[BC_FRONT]);
		bc_out_num(d, r, "rear_force", "Rear axle brake force", BC_Q_FORCE, 1, sup[BC_REAR]);
		bc_out_str(d, r, "front_brake", "Front axle brakes with",
			   bc_state_axle_failed(v, a.state, first[BC_FRONT])
				   ? (sf.on_spring[first[BC_FRONT]] ? "spring brake" : "nothing") : "service brake");
		bc_out_str(d, r, "rear_brake", "Rear axle brakes with",
			   bc_state_axle_failed(v, a.state, first[BC_REAR])
				   ? (sf.on_spring[first[BC_REAR]] ? "spring brake" : "nothing") : "service brake");
		bc_out_bool(d, r, "front_locked", "Front held at its lock limit", lk[BC_FRONT]);
		bc_out_bool(d, r, "rear_locked", "Rear held at its lock limit", lk[BC_REAR]);
	}
	if (limiting)
		bc_out_str(d, r, "limiting_axle", "Axle that limits (locks first)", limiting);
	else if (a.mode == O_MU && a.state == BC_STATE_SERVICE) {
		/* capped at p_max: no axle locks (JSON null; tables keep their lines) */
		bc_out_str(d, r, "limiting_axle", "Axle that limits (locks first)", NULL);
		bc_out_json_only(r);
	}
	bc_out_num(d, r, "deceleration", "Brake-only deceleration", BC_Q_ACCEL, 3, o.deceleration_mps2);
	bc_out_num(d, r, "z", "z = D/g0", BC_Q_Z, 4, o.z);
	bc_out_num(d, r, "distance", "Distance (total)", BC_Q_LENGTH, 2, o.distance_m);
	bc_out_num(d, r, "time", "Time (total)", BC_Q_TIME, 3, o.time_s);
	bc_out_num(d, r, "response_distance", "Distance while the brakes apply", BC_Q_LENGTH, 2,
		   o.response_distance_m);
	bc_out_num(d, r, "response_time", "Time while the brakes apply", BC_Q_TIME, 3, o.response_time_s);
	bc_out_num(d, r, "braking_distance", "Distance at full brake force", BC_Q_LENGTH, 2,
		   o.braking_distance_m);
	bc_out_num(d, r, "braking_time", "Time at full brake force", BC_Q_TIME, 3, o.braking_time_s);
	bc_out_num(d, r, "approx_distance", "Standard approximation v0(t1+t2/2)+v0^2/2D", BC_Q_LENGTH, 2,
		   o.approx_distance_m);
	bc_out_num(d, r, "kinetic_energy", "Kinetic energy", BC_Q_ENERGY, 1, o.kinetic_energy_j);
	bc_out_num(d, r, "brake_energy", "Energy absorbed by the brakes", BC_Q_ENERGY, 1, o.brake_energy_j);
	bc_out_num(d, r, "power_initial", "Brake power at application", BC_Q_POWER, 1, o.power_initial_w);
	bc_out_num(d, r, "power_mean", "Mean brake power", BC_Q_POWER, 1, o.power_mean_w);
	bc_out_num(d, r, "mfdd", "MFDD (ECE R13 / ISO 611)", BC_Q_ACCEL, 3, o.mfdd_mps2);
	if (speed_terms_used(v)) {
		/* SPEC 4.17's force balance and energy terms */
		bc_out_num(d, r, "downforce_initial", "Downforce at the initial speed", BC_Q_FORCE, 1,
			   o.downforce_initial_n);
		bc_out_num(d, r, "rolling_force_initial", "Rolling resistance at the initial speed", BC_Q_FORCE, 1,
			   o.rolling_force_initial_n);
		bc_out_num(d, r, "brake_force_final", "Brake force at the final speed", BC_Q_FORCE, 1,
			   o.brake_force_final_n);
		bc_out_num(d, r, "deceleration_final", "Brake-only deceleration at the final speed", BC_Q_ACCEL, 3,
			   o.brake_force_final_n / o.mass_eff_kg);
		if (a.mode == O_MU && a.state == BC_STATE_SERVICE)
			bc_out_str(d, r, "limiting_axle_final", "Axle that limits at the final speed",
				   !a.surface_at_speed ? limiting
				   : o.limiting_final >= 0 ? v->axle[o.limiting_final].name : NULL);
		bc_out_num(d, r, "rolling_energy", "Energy taken by rolling resistance", BC_Q_ENERGY, 1,
			   o.rolling_energy_j);
		bc_out_num(d, r, "drag_energy", "Energy taken by drag", BC_Q_ENERGY, 1, o.drag_energy_j);
		bc_out_num(d, r, "potential_energy", "Potential energy released (downhill)", BC_Q_ENERGY, 1,
			   o.potential_energy_j);
		bc_out_str(d, r, "integration", "Full-force phase", o.quadrature ? "quadrature in speed" : "closed form");
	}
	if (a.gear > 0) {
		bc_out_num(d, r, "gear", "Gear", BC_Q_COUNT, 0, a.gear);
		bc_out_num(d, r, "driveline_force", "Driveline force at the tyres (engaged)", BC_Q_FORCE, 1,
			   o.driveline_force_n);
		bc_out_num(d, r, "driveline_energy", "Energy taken by the driveline", BC_Q_ENERGY, 1, o.driveline_energy_j);
	}
	stop_temperatures(c, &a, &in, &ap);
	put_applied(c, &a, &ap);
	if (a.gear > 0) {
		/* each axle's driveline force beside its brake force (JSON) */
		struct bc_onode *ar = bc_cli_rows(c, "axles");
		double fe[BC_MAX_AXLES];

		bc_driveline_forces(v, a.gear, BC_INF, fe);
		for (i = 0; ar && i < v->naxles; i++, ar = ar->next)
			bc_out_num(d, ar, "driveline_force", "driveline force", BC_Q_FORCE, 1, fe[i]);
	}
	if (bc_is_combination(v)) {
		/* SPEC 4.15: the couplings at the brake-only deceleration; on a
		 * surface the order in which the axles would lock */
		bc_cli_couplings(c, r, ap.force, o.brake_force_n / bc_load_weight(c->load), false);
		if (a.mode == O_MU) {
			struct bc_mu_point mp;
			struct bc_vehicle vtmp;
			int j;

			if (bc_efficiency_at_mu(bc_vehicle_at_state(v, c->load, a.state, &vtmp), c->load, a.value, &mp) !=
			    BC_OK)
				for (j = 0; j < v->naxles; j++)
					mp.lock_pressure_pa[j] = BC_NAN;
			for (j = 0; j < v->naxles; j++)
				if (bc_state_axle_failed(v, a.state, j))
					mp.lock_pressure_pa[j] = BC_NAN; /* no service brake: it does not lock */
			bc_cli_lock_order(c, r, mp.lock_pressure_pa);
		}
	}
	if (a.state != BC_STATE_SERVICE && a.mode) {
		bool shorter = intact_ok && o.distance_m < oi.distance_m;

		bc_out_num(d, r, "intact_distance", "Intact system, same input: distance", BC_Q_LENGTH, 2,
			   intact_ok ? oi.distance_m : BC_NAN);
		bc_out_bool(d, r, "shorter_than_intact", "Stops shorter than the intact system", shorter);
		if (shorter)
			bc_out_str(d, r, "note", "Note",
				   a.mode == O_MU ? "the intact design is limited by the axle that failed: "
						    "its spring brake plus the other axle at its lock limit "
						    "stop shorter than the installed distribution does"
						  : "the spring brake is stronger than the failed axle's service "
						    "brake at this light application");
	}
	return BC_EXIT_OK;
}
