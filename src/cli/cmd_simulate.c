/* brakecalc simulate: a time-domain stop with tyre slip, wheel dynamics, EBD
 * and ABS (SPEC 4.9; the Surrey report's Q2 model and Q3 EBD). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

enum {
	O_SPEED = 1, O_PEDAL, O_PRESSURE, O_MU, O_ABS, O_EBD, O_RELAX, O_DT, O_TEND, O_FINAL, O_EVERY, O_GRADE,
	O_WET, O_CIRCUIT, O_PEDAL_LIMIT, O_GEAR
};

static const struct bc_optdef sim_opts[] = {
	{ "speed", 1, O_SPEED }, { "pedal", 1, O_PEDAL },   { "pressure", 1, O_PRESSURE },
	{ "mu", 1, O_MU },       { "abs", 0, O_ABS },       { "ebd", 0, O_EBD },
	{ "relaxation-length", 1, O_RELAX }, { "dt", 1, O_DT }, { "t-end", 1, O_TEND },
	{ "final-speed", 1, O_FINAL }, { "every", 1, O_EVERY }, { "grade", 1, O_GRADE },
	{ "wet-road", 0, O_WET }, { "circuit-failure", 1, O_CIRCUIT }, { "pedal-force-limit", 1, O_PEDAL_LIMIT },
	{ "gear", 1, O_GEAR },
};

const struct bc_optset bc_simulate_optset = BC_OPTSET(sim_opts);

#define MAX_KNOTS BC_PROFILE_MAX
#define MAX_ROWS 200000

struct sim_args {
	unsigned seen;
	double speed, mu, relax, dt, t_end, v_final, every, grade, pedal_limit;
	int gear;
	const char *input;
	const char *failed;  /* --circuit-failure's circuit or axle */
};

static int sim_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct sim_args *a = state;

	switch (id) {
	case O_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed);
	case O_PEDAL:
	case O_PRESSURE:
		a->input = arg;
		return 0;
	case O_MU: return bc_cli_num(c, opt, arg, 1e-3, 2, &a->mu);
	case O_RELAX: return bc_cli_qty(c, opt, arg, BC_DIM_LENGTH, 0, &a->relax);
	case O_DT: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->dt);
	case O_TEND: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->t_end);
	case O_FINAL: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->v_final);
	case O_EVERY: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->every);
	case O_GRADE: return bc_cli_qty(c, opt, arg, BC_DIM_NONE, BC_QF_GRADE, &a->grade);
	case O_PEDAL_LIMIT: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal_limit);
	case O_GEAR: return bc_cli_gear_opt(c, opt, arg, &a->gear);
	case O_CIRCUIT: a->failed = arg; return 0;
	default: return 0;
	}
}

/* The input profile: step:X@T, ramp:X@T0-T1 or a CSV file of time,value. */
struct knots {
	double t[MAX_KNOTS], x[MAX_KNOTS];
	size_t n;
};

static int parse_csv(struct bc_cli *c, const char *path, struct bc_dim dim, struct knots *k)
{
	FILE *f = fopen(path, "r");
	char line[256];
	int ln = 0;

	if (!f) {
		bc_err_set(&c->e, "%.200s: cannot open: %s", path, strerror(errno));
		return -1;
	}
	k->n = 0;
	while (fgets(line, sizeof line, f)) {
		char *comma, *end = line + strlen(line), why[256];
		struct bc_pos pos = { path, ++ln, 1 };
		double t, x;

		while (end > line && (end[-1] == '\n' || end[-1] == '\r' || end[-1] == ' '))
			*--end = '\0';
		if (ln == 1 || !line[0])
			continue; /* the header, and blank lines */
		comma = strchr(line, ',');
		if (!comma) {
			bc_err_at(&c->e, &pos, "expected time,value");
			goto fail;
		}
		*comma = '\0';
		if (bc_quantity_parse(line, BC_DIM_TIME, 0, &t, why, sizeof why)) {
			bc_err_at(&c->e, &pos, "time: %s", why);
			goto fail;
		}
		pos.col = (int)(comma - line) + 2;
		if (bc_quantity_parse(comma + 1, dim, 0, &x, why, sizeof why)) {
			bc_err_at(&c->e, &pos, "value: %s", why);
			goto fail;
		}
		if (!(x >= 0)) {
			bc_err_at(&c->e, &pos, "value must be >= 0 (got '%.40s')", comma + 1);
			goto fail;
		}
		pos.col = 1;
		if (k->n > 0 && !(t >= k->t[k->n - 1])) {
			bc_err_at(&c->e, &pos, "time goes back (%g s after %g s): rows must increase in time", t,
				  k->t[k->n - 1]);
			goto fail;
		}
		if (k->n >= MAX_KNOTS) {
			bc_err_at(&c->e, &pos, "more than %d rows", MAX_KNOTS);
			goto fail;
		}
		k->t[k->n] = t;
		k->x[k->n++] = x;
	}
	fclose(f);
	if (k->n == 0) {
		bc_err_set(&c->e, "%.200s: no rows after the header", path);
		return -1;
	}
	return 0;
fail:
	fclose(f);
	return -1;
}

static int parse_input(struct bc_cli *c, const char *opt, const char *spec, struct bc_dim dim, struct knots *k)
{
	char buf[128], *at, *dash;
	double x, t0, t1;
	bool step = strncmp(spec, "step:", 5) == 0, ramp = strncmp(spec, "ramp:", 5) == 0;

	if (!step && !ramp)
		return parse_csv(c, spec, dim, k);
	if (strlen(spec) >= sizeof buf) {
		bc_err_set(&c->e, "%s: too long", opt);
		return -1;
	}
	strcpy(buf, spec + 5);
	at = strchr(buf, '@');
	if (!at) {
		bc_err_set(&c->e, "%s: expected step:X@T, ramp:X@T0-T1 or FILE.csv, got '%.60s'", opt, spec);
		return -1;
	}
	*at = '\0';
	if (bc_cli_qty(c, opt, buf, dim, 0, &x))
		return -1;
	if (!(x >= 0)) {
		bc_err_set(&c->e, "%s: the value must be >= 0 (got '%.40s')", opt, buf);
		return -1;
	}
	if (step) {
		if (bc_cli_qty(c, opt, at + 1, BC_DIM_TIME, 0, &t0))
			return -1;
		t1 = t0;
	} else {
		dash = strchr(at + 1, '-');
		if (!dash) {
			bc_err_set(&c->e, "%s: expected ramp:X@T0-T1, got '%.60s'", opt, spec);
			return -1;
		}
		*dash = '\0';
		if (bc_cli_qty(c, opt, at + 1, BC_DIM_TIME, 0, &t0) || bc_cli_qty(c, opt, dash + 1, BC_DIM_TIME, 0, &t1))
			return -1;
		if (!(t1 > t0)) {
			bc_err_set(&c->e, "%s: the ramp must end after it starts (T0 < T1)", opt);
			return -1;
		}
	}
	if (!(t0 >= 0)) {
		bc_err_set(&c->e, "%s: times must be >= 0", opt);
		return -1;
	}
	k->t[0] = 0;
	k->x[0] = 0;
	k->t[1] = t0;
	k->x[1] = 0;
	k->t[2] = t1;
	k->x[2] = x;
	k->n = 3;
	return 0;
}

#define NQ 6 /* per-axle quantities of a row */

struct row_ctx {
	struct bc_doc *d;
	struct bc_onode *arr;
	long n;
	int naxles;
	/* <quantity>_<axle> keys and their labels (SPEC 4.14): front/rear on two
	 * axles, the axles' names on more */
	char key[NQ][BC_MAX_AXLES][64];
	const char *label[NQ][BC_MAX_AXLES]; /* kept in the document */
	char sk[BC_MAX_AXLES][3][64];        /* the summary's keys, on more than two axles */
	bool thermal;                        /* SPEC 4.16: temperature_<axle> columns */
	const char *tkey[BC_MAX_AXLES];
};

/* The per-axle columns' keys and labels. */
static void row_keys(struct row_ctx *rc, struct bc_doc *d, const struct bc_vehicle *v)
{
	char buf[80];
	static const char *const q[NQ] = { "wheel_speed", "slip", "force", "load", "torque", "pressure" };
	static const char *const l[NQ] = { "w", "slip", "Fx", "Fz", "T", "p" };
	int i, j;

	rc->naxles = v->naxles;
	rc->thermal = bc_vehicle_has_thermal(v);
	for (j = 0; j < v->naxles; j++) {
		snprintf(buf, sizeof buf, "temperature_%s", v->axle[j].name);
		rc->tkey[j] = v->thermal[j].present ? bc_doc_keep(d, buf) : NULL;
	}
	for (j = 0; j < v->naxles; j++) {
		const char *sfx = v->naxles == 2 ? (j == 0 ? "front" : "rear") : v->axle[j].name;
		const char *lsfx = v->naxles == 2 ? (j == 0 ? "f" : "r") : v->axle[j].name;

		for (i = 0; i < NQ; i++) {
			snprintf(rc->key[i][j], sizeof rc->key[i][j], "%s_%s", q[i], sfx);
			snprintf(buf, sizeof buf, "%s_%s%s", l[i], lsfx, i == 0 ? " [rad/s]" : "");
			rc->label[i][j] = bc_doc_keep(d, buf);
		}
	}
}

static void on_row(void *ctx, const struct bc_sim_row *r)
{
	struct row_ctx *rc = ctx;
	struct bc_doc *d = rc->d;
	struct bc_onode *row;

	if (rc->n++ >= MAX_ROWS)
		return;
	row = bc_out_row(d, rc->arr);
	bc_out_num(d, row, "t", "t", BC_Q_TIME, 3, r->t);
	bc_out_num(d, row, "speed", "v", BC_Q_SPEED, 2, r->speed);
	bc_out_num(d, row, "distance", "s", BC_Q_LENGTH, 2, r->distance);
	bc_out_num(d, row, "deceleration", "decel", BC_Q_ACCEL, 3, r->deceleration);
	{
		static const enum bc_qty qty[NQ] = { BC_Q_NONE, BC_Q_NONE, BC_Q_FORCE, BC_Q_FORCE, BC_Q_TORQUE,
						    BC_Q_PRESSURE };
		static const int prec[NQ] = { 2, 4, 0, 0, 0, 1 };
		const double *val[NQ] = { r->wheel_speed, r->slip, r->force, r->load, r->torque, r->pressure };
		int i, j;

		/* quantity by quantity, each axle's column (two axles: f, r) */
		for (i = 0; i < NQ; i++)
			for (j = 0; j < rc->naxles; j++)
				bc_out_num(d, row, rc->key[i][j], rc->label[i][j], qty[i], prec[i], val[i][j]);
	}
	bc_out_num(d, row, "ebd_flag", "EBD", BC_Q_COUNT, 0, r->ebd_flag);
	for (int j = 0; rc->thermal && j < rc->naxles; j++)
		if (rc->tkey[j])
			bc_out_num(d, row, rc->tkey[j], rc->tkey[j], BC_Q_TEMP, 1, r->temp_k[j]);
}

/* The default tyre is the report's passenger-car tyre: refuse it above 15 kN
 * per tyre (SPEC 4.9), where its D turns over and its stiffness grows. */
static int check_tyre_load(struct bc_cli *c, const struct bc_sim_in *in)
{
	int i;

	if (c->vdoc.has_tyre)
		return 0;
	for (i = 0; i < c->vdoc.v.naxles; i++) {
		const struct bc_axle *ax = &c->vdoc.v.axle[i];
		double fz = ax->share * c->load->static_n[ax->support] / in->tyres[i];

		if (fz > 15e3) {
			const struct bc_ynode *n = bc_ytree_get(c->vdoc.tree, "loads");
			struct bc_pos pos = n ? n->pos : (struct bc_pos){ c->vehicle_path, 0, 0 };

			bc_err_at(&c->e, &pos, "simulate: %.1f kN per %s tyre is beyond the default (passenger-car) tyre's "
				  "15 kN: give a 'tyre:' block (pacejka89 or fiala)", fz / 1e3,
				  c->vdoc.v.naxles == 2 ? (i ? "rear" : "front") : ax->name);
			return -1;
		}
	}
	return 0;
}

int cmd_simulate(struct bc_cli *c, int argc, char **argv)
{
	struct sim_args a;
	struct bc_sim_in in;
	struct bc_sim_out o;
	static struct knots k; /* 1.6 MB: not on the stack */
	struct row_ctx rc;
	int i;
	struct bc_doc *d = &c->doc;
	struct bc_onode *s;
	enum bc_status st;
	bool pressure;

	memset(&a, 0, sizeof a);
	if (bc_cli_parse(c, argc, argv, bc_simulate_optset.defs, bc_simulate_optset.n, sim_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (bc_cli_no_combination(c, "simulate"))
		return BC_EXIT_USAGE;
	in = c->vdoc.sim;
	if (!c->vdoc.has_wheel_inertia)
		return bc_cli_needs(c, "simulate", "wheel_inertia");
	if (!BC_SEEN(&a, O_SPEED)) {
		bc_err_set(&c->e, "simulate needs --speed");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_PEDAL) == BC_SEEN(&a, O_PRESSURE)) {
		bc_err_set(&c->e, "simulate needs one of --pedal (force) and --pressure (application pressure)");
		return BC_EXIT_USAGE;
	}
	pressure = BC_SEEN(&a, O_PRESSURE);
	if (!pressure && !c->vdoc.v.hyd.present)
		return bc_cli_needs(c, "simulate --pedal", "hydraulics");
	if (!pressure && isnan(c->vdoc.v.hyd.booster.ratio) && c->vdoc.v.hyd.booster.present)
		return bc_cli_needs(c, "simulate --pedal", "hydraulics.booster.ratio");
	if (parse_input(c, pressure ? "--pressure" : "--pedal", a.input, pressure ? BC_DIM_PRESSURE : BC_DIM_FORCE, &k))
		return BC_EXIT_USAGE;
	if (!(a.speed > 0) || a.speed > 200) {
		bc_err_set(&c->e, "--speed must lie in (0, 200 m/s]");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "simulate --wet-road"))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_PEDAL_LIMIT) && !(a.pedal_limit > 0)) {
		bc_err_set(&c->e, "--pedal-force-limit must be > 0");
		return BC_EXIT_USAGE;
	}
	{
		enum bc_limited_by by;

		/* simulate caps its application pressure at what the system can make */
		if (bc_cli_pressure_limit(c, "simulate --pedal-force-limit", BC_SEEN(&a, O_PEDAL_LIMIT) ? a.pedal_limit : 0,
					  &in.p_max, &by))
			return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_GEAR)) {
		if (bc_cli_gear_check(c, a.gear))
			return BC_EXIT_USAGE;
		in.gear = a.gear;
	}
	if (a.failed && bc_cli_failure(c, "--circuit-failure", a.failed, &in.failure))
		return BC_EXIT_USAGE;
	in.v = &c->vdoc.v;
	in.ld = c->load;
	in.v0 = a.speed;
	in.input.t = k.t;
	in.input.x = k.x;
	in.input.n = k.n;
	in.input_is_pressure = pressure;
	in.abs = BC_SEEN(&a, O_ABS);
	in.ebd = BC_SEEN(&a, O_EBD);
	if (BC_SEEN(&a, O_MU))
		in.mu = a.mu;
	if (BC_SEEN(&a, O_RELAX))
		in.relaxation_m = a.relax;
	if (BC_SEEN(&a, O_DT))
		in.dt = a.dt;
	if (BC_SEEN(&a, O_TEND))
		in.t_end = a.t_end;
	if (BC_SEEN(&a, O_FINAL))
		in.v_final = a.v_final;
	if (BC_SEEN(&a, O_EVERY))
		in.every = a.every;
	in.grade = a.grade;
	if (!(in.dt > 0) || in.dt > 0.1) {
		bc_err_set(&c->e, "--dt must lie in (0, 0.1 s]");
		return BC_EXIT_USAGE;
	}
	if (!(in.relaxation_m >= 0)) {
		bc_err_set(&c->e, "--relaxation-length must be >= 0");
		return BC_EXIT_USAGE;
	}
	if (!(in.t_end > 0) || in.t_end > 3600) {
		bc_err_set(&c->e, "--t-end must lie in (0, 3600 s]");
		return BC_EXIT_USAGE;
	}
	if (!(in.v_final >= 0) || !(in.v_final < in.v0)) {
		bc_err_set(&c->e, "--final-speed must lie in [0, --speed)");
		return BC_EXIT_USAGE;
	}
	if (in.t_end / in.dt > 1e7) {
		bc_err_set(&c->e, "--t-end / --dt: at most 10,000,000 control periods");
		return BC_EXIT_USAGE;
	}
	if (!(in.every >= in.dt) || in.t_end / in.every > MAX_ROWS) {
		bc_err_set(&c->e, "--every must be at least --dt and give at most %d rows over --t-end", MAX_ROWS);
		return BC_EXIT_USAGE;
	}
	if (check_tyre_load(c, &in))
		return BC_EXIT_USAGE;
	bc_out_str(d, &d->root, "load", "Load", c->load->name);
	s = bc_out_obj(d, &d->root, "summary", "Summary");
	rc.d = d;
	rc.arr = bc_out_arr(d, &d->root, "rows", "Time series");
	rc.n = 0;
	row_keys(&rc, d, &c->vdoc.v);
	st = bc_simulate(&in, on_row, &rc, &o);
	if (st != BC_OK) {
		bc_err_set(&c->e, "simulate: %s", st == BC_ENOSTOP ? "the integrator gave up (more than 2,000,000 sub-steps)"
								  : bc_status_str(st));
		return BC_EXIT_USAGE;
	}
	bc_out_num(d, s, "distance", "Distance", BC_Q_LENGTH, 2, o.distance);
	bc_out_num(d, s, "time", "Time", BC_Q_TIME, 3, o.time);
	bc_out_bool(d, s, "stopped", "Reached the final speed", o.stopped);
	bc_out_num(d, s, "speed_end", "Speed at the end", BC_Q_SPEED, 2, o.speed_end);
	bc_out_num(d, s, "mfdd", "MFDD", BC_Q_ACCEL, 3, o.mfdd);
	if (c->vdoc.v.naxles == 2) {
		bc_out_num(d, s, "peak_slip_front", "Peak |slip| front (above 2 m/s)", BC_Q_NONE, 4, o.peak_slip[BC_FRONT]);
		bc_out_num(d, s, "peak_slip_rear", "Peak |slip| rear (above 2 m/s)", BC_Q_NONE, 4, o.peak_slip[BC_REAR]);
		bc_out_bool(d, s, "front_locked", "Front locked", o.locked[BC_FRONT]);
		bc_out_bool(d, s, "rear_locked", "Rear locked", o.locked[BC_REAR]);
		bc_out_num(d, s, "front_lock_time", "Front lock time", BC_Q_TIME, 3, o.lock_time[BC_FRONT]);
		bc_out_num(d, s, "rear_lock_time", "Rear lock time", BC_Q_TIME, 3, o.lock_time[BC_REAR]);
	} else {
		/* more axles: each by its name, in the table and CSV too */
		for (i = 0; i < c->vdoc.v.naxles; i++) {
			const char *nm = c->vdoc.v.axle[i].name;
			char lb[3][96];

			snprintf(rc.sk[i][0], sizeof rc.sk[i][0], "peak_slip_%s", nm);
			snprintf(rc.sk[i][1], sizeof rc.sk[i][1], "%s_locked", nm);
			snprintf(rc.sk[i][2], sizeof rc.sk[i][2], "%s_lock_time", nm);
			snprintf(lb[0], sizeof lb[0], "Peak |slip| %s (above 2 m/s)", nm);
			snprintf(lb[1], sizeof lb[1], "%s locked", nm);
			snprintf(lb[2], sizeof lb[2], "%s lock time", nm);
			bc_out_num(d, s, rc.sk[i][0], bc_doc_keep(d, lb[0]), BC_Q_NONE, 4, o.peak_slip[i]);
			bc_out_bool(d, s, rc.sk[i][1], bc_doc_keep(d, lb[1]), o.locked[i]);
			bc_out_num(d, s, rc.sk[i][2], bc_doc_keep(d, lb[2]), BC_Q_TIME, 3, o.lock_time[i]);
		}
	}
	bc_out_num(d, s, "abs_cycles", "ABS cycles", BC_Q_COUNT, 0, (double)o.abs_cycles);
	bc_out_bool(d, s, "ebd_active", "EBD acted", o.ebd_steps > 0);
	bc_out_num(d, s, "ebd_active_time", "EBD first acted at", BC_Q_TIME, 3, o.ebd_active_time);
	bc_out_num(d, s, "min_wheel_speed", "Lowest wheel speed [rad/s]", BC_Q_NONE, 4, o.min_wheel_speed);
	bc_out_num(d, s, "energy_kinetic_lost", "Kinetic energy lost", BC_Q_ENERGY, 1, o.energy_kinetic_lost);
	bc_out_num(d, s, "energy_brake", "Energy into the brakes", BC_Q_ENERGY, 1, o.energy_brake);
	bc_out_num(d, s, "energy_slip", "Energy into tyre slip", BC_Q_ENERGY, 1, o.energy_slip);
	bc_out_num(d, s, "energy_aero", "Energy into drag", BC_Q_ENERGY, 1, o.energy_aero);
	bc_out_num(d, s, "energy_rolling", "Energy into rolling resistance", BC_Q_ENERGY, 1, o.energy_rolling);
	bc_out_num(d, s, "energy_grade", "Energy into the grade", BC_Q_ENERGY, 1, o.energy_grade);
	if (in.gear > 0) {
		bc_out_num(d, s, "gear", "Gear", BC_Q_COUNT, 0, in.gear);
		bc_out_num(d, s, "energy_driveline", "Energy into the driveline", BC_Q_ENERGY, 1, o.energy_driveline);
	}
	bc_out_num(d, s, "substeps", "Integrator sub-steps", BC_Q_COUNT, 0, (double)o.substeps);
	/* SPEC 4.13: shown in tables only where the vehicle or the options use them */
	bc_out_bool(d, s, "pressure_limited", "Application pressure capped at the limit", o.pressure_limited);
	if (!isfinite(in.p_max))
		bc_out_json_only(s);
	else
		bc_out_num(d, s, "pressure_limit", "Pressure the system can make", BC_Q_PRESSURE, 1, in.p_max);
	if (c->vdoc.v.valve.present && c->vdoc.v.valve.type == BC_VALVE_INERTIA) {
		bc_out_num(d, s, "valve_switch_time", "Inertia valve closed at", BC_Q_TIME, 3, o.valve_switch_time);
		bc_out_num(d, s, "valve_switch_pressure", "Inertia valve knee (its Pa then)", BC_Q_PRESSURE, 1,
			   o.valve_switch_pressure);
	}
	if (bc_state_is_failure(in.failure)) {
		char buf[56];

		bc_out_str(d, s, "circuit_failure", "Failed circuit", bc_cli_failure_name(c, in.failure, buf, sizeof buf));
	}
	{
		/* SPEC 4.14: summary.axles [{name, peak_slip, locked, lock_time}], JSON only */
		static const char *const keys[] = { "peak_slip", "lock_time" };
		static const enum bc_qty q[] = { BC_Q_NONE, BC_Q_TIME };
		const double *const vals[] = { o.peak_slip, o.lock_time };
		struct bc_onode *ax;

		bc_cli_axle_table(c, s, keys, q, 2, vals);
		i = 0;
		for (ax = bc_cli_axle_groups(c) && s->last && s->last->t == BC_O_ARR ? s->last->child : NULL; ax; ax = ax->next, i++) {
			bc_out_bool(d, ax, "locked", "locked", o.locked[i]);
			if (o.thermal && c->vdoc.v.thermal[i].present) /* SPEC 4.16 */
				bc_out_num(d, ax, "temperature_end", "T end", BC_Q_TEMP, 1, o.temperature_end[i]);
		}
		for (i = 0; o.thermal && c->fmt != BC_FMT_JSON && i < c->vdoc.v.naxles; i++)
			if (c->vdoc.v.thermal[i].present) {
				char lb[96];

				snprintf(lb, sizeof lb, "Brake temperature at the end, %s", c->vdoc.v.axle[i].name);
				bc_out_num(d, s, bc_doc_keep(d, lb), bc_doc_keep(d, lb), BC_Q_TEMP, 1, o.temperature_end[i]);
			}
	}
	if (c->vdoc.v.wet_road_engaged)
		bc_out_num(d, s, "wet_road_valve", "Wet-road valve (front pressure factor)", BC_Q_NONE, 3,
			   c->vdoc.v.wet_road_valve);
	if (rc.n > MAX_ROWS)
		fprintf(c->err, "brakecalc: warning: only the first %d rows are written\n", MAX_ROWS);
	return BC_EXIT_OK;
}
