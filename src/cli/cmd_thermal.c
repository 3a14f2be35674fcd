/* brakecalc thermal: brake temperatures in a stop, a fade test of repeated
 * stops, a cycle from a file or a descent, and what fade costs (SPEC 4.16). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* ids above 31 are tracked here (the parser's bit set has 32) */
enum {
	O_SPEED = 1, O_FINAL, O_DECEL, O_FORCE, O_PRESSURE, O_PEDAL, O_STOPS, O_INTERVAL, O_HOLD, O_COOLING,
	O_CYCLE, O_PRESET, O_CATEGORY, O_MAXSPEED, O_DESCENT, O_GRADE, O_DISTANCE, O_TIME, O_NO_RET, O_HOT_STOP,
	O_HOT_P, O_HOT_PEDAL, O_AMBIENT, O_INIT_T, O_SLIP, O_NO_FADE, O_NO_AERO, O_NO_ROLLING, O_GEAR, O_CLEARANCE,
	O_RISE, O_EVERY, O_T_END, O_OVER_LIMIT, O_NOPTS
};
#define HI(id) ((id) | BC_OPT_MULTI) /* checked once here, not by the parser */

static const struct bc_optdef thermal_opts[] = {
	{ "speed", 1, O_SPEED },
	{ "final-speed", 1, O_FINAL },
	{ "decel", 1, O_DECEL },
	{ "force", 1, O_FORCE },
	{ "pressure", 1, O_PRESSURE },
	{ "pedal-force", 1, O_PEDAL },
	{ "stops", 1, O_STOPS },
	{ "interval", 1, O_INTERVAL },
	{ "hold", 0, O_HOLD },
	{ "cooling-speed", 1, O_COOLING },
	{ "cycle", 1, O_CYCLE },
	{ "preset", 1, O_PRESET },
	{ "category", 1, O_CATEGORY },
	{ "max-speed", 1, O_MAXSPEED },
	{ "descent", 0, O_DESCENT },
	{ "grade", 1, O_GRADE },
	{ "distance", 1, O_DISTANCE },
	{ "time", 1, O_TIME },
	{ "no-retarder", 0, O_NO_RET },
	{ "hot-stop", 1, O_HOT_STOP },
	{ "hot-pressure", 1, O_HOT_P },
	{ "hot-pedal-force", 1, O_HOT_PEDAL },
	{ "ambient", 1, O_AMBIENT },
	{ "initial-temperature", 1, O_INIT_T },
	{ "slip", 1, O_SLIP },
	{ "no-fade", 0, O_NO_FADE },
	{ "no-aero", 0, O_NO_AERO },
	{ "no-rolling", 0, O_NO_ROLLING },
	{ "gear", 1, O_GEAR },
	{ "clearance-time", 1, O_CLEARANCE },
	{ "rise-time", 1, O_RISE },
	{ "every", 1, HI(O_EVERY) },
	{ "t-end", 1, HI(O_T_END) },
	{ "allow-over-limit", 0, HI(O_OVER_LIMIT) },
};

const struct bc_optset bc_thermal_optset = BC_OPTSET(thermal_opts);

#define MAX_APPS 1000   /* applications in a run (a cycle file's rows) */
#define MAX_ROWS 100000 /* rows written (a warning says when more were due) */

struct cycle_row {
	double t, v1, v2, value;
};

struct thermal_args {
	unsigned seen;
	uint64_t seen_all;
	int ctrl_opt;                 /* O_DECEL .. O_PEDAL, or 0 */
	double speed, final_speed, value, interval, cooling, max_speed, grade, distance, time;
	double hot_stop, hot_value, ambient, initial, slip, clearance, rise, every, t_end;
	long stops;
	int gear, category;
	const char *preset, *cycle;
	int hot_opt;                  /* O_HOT_P, O_HOT_PEDAL or 0 */
};

static bool seen(const struct thermal_args *a, int id)
{
	return (a->seen_all >> id) & 1u;
}

static int thermal_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct thermal_args *a = state;
	int k = id & 0xff;

	if (seen(a, k)) {
		bc_err_set(&c->e, "%s: given twice", opt);
		return -1;
	}
	a->seen_all |= (uint64_t)1 << k;
	if (k >= O_DECEL && k <= O_PEDAL) {
		if (a->ctrl_opt) {
			bc_err_set(&c->e, "%s: give one of --decel, --force, --pressure and --pedal-force", opt);
			return -1;
		}
		a->ctrl_opt = k;
	}
	switch (k) {
	case O_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed);
	case O_FINAL: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->final_speed);
	case O_DECEL: return bc_cli_qty(c, opt, arg, BC_DIM_ACCEL, 0, &a->value);
	case O_FORCE: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->value);
	case O_PRESSURE: return bc_cli_qty(c, opt, arg, BC_DIM_PRESSURE, 0, &a->value);
	case O_PEDAL: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->value);
	case O_STOPS: {
		double n;

		if (bc_cli_num(c, opt, arg, 1, MAX_APPS, &n))
			return -1;
		if (!(n >= 1 && n <= MAX_APPS && floor(n) >= n)) {
			bc_err_set(&c->e, "%s: expected a whole number from 1 to %d, got '%s'", opt, MAX_APPS, arg);
			return -1;
		}
		a->stops = (long)n;
		return 0;
	}
	case O_INTERVAL: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->interval);
	case O_COOLING: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->cooling);
	case O_CYCLE: a->cycle = arg; return 0;
	case O_PRESET: a->preset = arg; return 0;
	case O_CATEGORY: return bc_cli_category(c, opt, arg, &a->category);
	case O_MAXSPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->max_speed);
	case O_GRADE: return bc_cli_qty(c, opt, arg, BC_DIM_NONE, BC_QF_GRADE, &a->grade);
	case O_DISTANCE: return bc_cli_qty(c, opt, arg, BC_DIM_LENGTH, 0, &a->distance);
	case O_TIME: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->time);
	case O_HOT_STOP: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->hot_stop);
	case O_HOT_P:
	case O_HOT_PEDAL:
		if (a->hot_opt) {
			bc_err_set(&c->e, "%s: give one of --hot-pressure and --hot-pedal-force", opt);
			return -1;
		}
		a->hot_opt = k;
		return bc_cli_qty(c, opt, arg, k == O_HOT_P ? BC_DIM_PRESSURE : BC_DIM_FORCE, 0, &a->hot_value);
	case O_AMBIENT: return bc_cli_qty(c, opt, arg, BC_DIM_TEMPERATURE, 0, &a->ambient);
	case O_INIT_T: return bc_cli_qty(c, opt, arg, BC_DIM_TEMPERATURE, 0, &a->initial);
	case O_SLIP:
		if (bc_cli_qty(c, opt, arg, BC_DIM_NONE, 0, &a->slip))
			return -1;
		if (!(a->slip >= 0 && a->slip < 1)) {
			bc_err_set(&c->e, "%s must lie in [0, 1) (got '%s')", opt, arg);
			return -1;
		}
		return 0;
	case O_GEAR: return bc_cli_gear_opt(c, opt, arg, &a->gear);
	case O_CLEARANCE: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->clearance);
	case O_RISE: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->rise);
	case O_EVERY: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->every);
	case O_T_END: return bc_cli_qty(c, opt, arg, BC_DIM_TIME, 0, &a->t_end);
	default: return 0;
	}
}

/* ---- presets (SPEC 4.16): Type-I's rows are the core's (bc_r13_type1_row);
 * the Type-II descents [U] ---- */
struct preset {
	const char *name;
	bool descent;
	double speed_kmh, grade, distance_m;
	bool retarder_alone, verified;
};

static const struct preset presets[] = {
	{ .name = "ece-r13-type1" },
	{ .name = "ece-r13-type2", .descent = true, .speed_kmh = 30, .grade = -0.06, .distance_m = 6000 },
	{ .name = "ece-r13-type2a", .descent = true, .speed_kmh = 30, .grade = -0.07, .distance_m = 6000,
	  .retarder_alone = true },
};

/* ---- the run's output ---- */
/* Rows are kept as the run makes them and written after the summaries. */
struct rows_ctx {
	struct bc_th_row *row;
	size_t n, cap;
	bool oom;
};

static void on_row(void *ctx, const struct bc_th_row *r)
{
	struct rows_ctx *rc = ctx;

	if (rc->n == rc->cap) {
		size_t cap = rc->cap ? 2 * rc->cap : 256;
		struct bc_th_row *nr = rc->oom ? NULL : realloc(rc->row, cap * sizeof *nr);

		if (!nr) {
			rc->oom = true;
			return;
		}
		rc->row = nr;
		rc->cap = cap;
	}
	rc->row[rc->n++] = *r;
}

static void out_row(struct bc_cli *c, struct bc_onode *arr, const char *const *keys, const struct bc_th_row *r)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *o = bc_out_row(d, arr);
	int j;

	bc_out_num(d, o, "t", "t", BC_Q_TIME, 2, r->t);
	bc_out_num(d, o, "speed", "speed", BC_Q_SPEED, 2, r->speed);
	bc_out_num(d, o, "distance", "distance", BC_Q_LENGTH, 2, r->distance);
	bc_out_num(d, o, "brake_force", "brake force", BC_Q_FORCE, 1, r->brake_force);
	for (j = 0; j < c->vdoc.v.naxles; j++)
		if (keys[j])
			bc_out_num(d, o, keys[j], keys[j], BC_Q_TEMP, 1, r->temp_k[j]);
}

static const char *kept(struct bc_doc *d, const char *prefix, const char *name)
{
	char buf[96];

	snprintf(buf, sizeof buf, "%s%s", prefix, name);
	return bc_doc_keep(d, buf);
}

/* The error of a run's status, naming the application (0: the hot stop). */
static int run_error(struct bc_cli *c, enum bc_status st, int app, const struct bc_th_app_out *o,
		     const struct bc_th_run *run)
{
	char what[40];

	if (app > 0)
		snprintf(what, sizeof what, "application %d", app);
	else
		snprintf(what, sizeof what, "the hot stop");
	if (run && run->stiff)
		bc_err_set(&c->e, "thermal: %s: at t = %.3f s the integration cannot hold its tolerance (a brake's m c "
			   "too small for its heating or cooling?)", what, run->t);
	else if (run && run->fade_error)
		bc_err_set(&c->e, "thermal: %s: a shoe self-locks at the lining friction of the fade table", what);
	else if (st == BC_ENOSTOP && o && o->unreachable)
		bc_err_set(&c->e, "thermal: %s: the vehicle cannot slow to %.2f km/h: the retarding force there is <= 0 "
			   "(brakes, rolling and drag against the grade)", what, o->fail_speed / BC_KMH_MPS);
	else if (st == BC_ENOSTOP && o && isfinite(o->fail_time))
		bc_err_set(&c->e, "thermal: %s: the brakes no longer slow the vehicle at t = %.2f s, "
			   "%.2f km/h (fade, or the retarding force at its onset is not > 0)", what, o->fail_time,
			   o->fail_speed / BC_KMH_MPS);
	else
		bc_err_set(&c->e, "thermal: %s: %s", what, bc_status_str(st));
	return BC_EXIT_USAGE;
}

/* A cycle file: header time,initial_speed,final_speed,decel|pressure, SI rows. */
static int read_cycle(struct bc_cli *c, const char *path, struct cycle_row *rows, int *n, enum bc_th_ctrl *ctrl)
{
	FILE *f = fopen(path, "r");
	char line[512];
	int ln = 0, k = 0;

	if (!f) {
		bc_err_set(&c->e, "%s: cannot open: %s", path, strerror(errno));
		return -1;
	}
	while (fgets(line, sizeof line, f)) {
		double x[4];
		char *p = line, *end;
		int i;

		ln++;
		line[strcspn(line, "\r\n")] = '\0';
		if (ln == 1) {
			if (strcmp(line, "time,initial_speed,final_speed,decel") == 0)
				*ctrl = BC_TH_DECEL;
			else if (strcmp(line, "time,initial_speed,final_speed,pressure") == 0)
				*ctrl = BC_TH_PRESSURE;
			else {
				bc_err_set(&c->e, "%s:1:1: expected the header time,initial_speed,final_speed,decel (or "
					   "pressure last)", path);
				fclose(f);
				return -1;
			}
			continue;
		}
		if (!line[0])
			continue;
		for (i = 0; i < 4; i++) {
			size_t used;

			if (bc_number_scan(p, &x[i], &used) != 0) {
				bc_err_set(&c->e, "%s:%d:%d: expected a number (SI units)", path, ln, (int)(p - line) + 1);
				fclose(f);
				return -1;
			}
			end = p + used;
			if (i < 3 && *end != ',') {
				bc_err_set(&c->e, "%s:%d:%d: expected 4 comma-separated numbers", path, ln, (int)(end - line) + 1);
				fclose(f);
				return -1;
			}
			if (i == 3 && *end) {
				bc_err_set(&c->e, "%s:%d:%d: expected the end of the row", path, ln, (int)(end - line) + 1);
				fclose(f);
				return -1;
			}
			p = end + 1;
		}
		if (k >= MAX_APPS) {
			bc_err_set(&c->e, "%s:%d:1: at most %d applications", path, ln, MAX_APPS);
			fclose(f);
			return -1;
		}
		if (!(x[0] >= 0) || (k > 0 && !(x[0] > rows[k - 1].t)) || !(x[1] > 0) || !(x[2] >= 0) || !(x[2] < x[1]) ||
		    !(x[3] > 0) || !(x[1] < 1e4) || !(x[3] < 1e12)) {
			bc_err_set(&c->e, "%s:%d:1: times increase from >= 0, 0 <= final speed < initial speed, a decel "
				   "or pressure > 0", path, ln);
			fclose(f);
			return -1;
		}
		rows[k].t = x[0];
		rows[k].v1 = x[1];
		rows[k].v2 = x[2];
		rows[k].value = x[3];
		k++;
	}
	fclose(f);
	if (ln == 0) {
		bc_err_set(&c->e, "%s:1:1: empty cycle file", path);
		return -1;
	}
	if (k == 0) {
		bc_err_set(&c->e, "%s:2:1: no applications", path);
		return -1;
	}
	*n = k;
	return 0;
}

struct plan {
	int mode;                     /* 0 stop, 1 cycle, 2 descent */
	int napps;
	struct cycle_row *app;        /* onset, v1, v2, control value */
	enum bc_th_ctrl ctrl;
	bool hold;
	double cooling;               /* < 0: each application's v1 (the next one's) */
	const struct preset *preset;
	int category;
	double interval;              /* a Type-I preset's */
	bool verified;
	double descent_speed, descent_time, descent_grade;
	bool retarder;
};

/* The heaviest load, or the gvwr role's (a preset's laden load). */
static void laden_load(struct bc_cli *c)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	size_t k, best = 0;

	if (c->load_name)
		return;
	for (k = 0; k < v->nloads; k++)
		if (v->loads[k].role == BC_ROLE_GVWR) {
			best = k;
			goto set;
		}
	for (k = 1; k < v->nloads; k++)
		if (v->loads[k].mass_kg > v->loads[best].mass_kg)
			best = k;
set:
	c->load_idx = best;
	c->load = &v->loads[best];
	bc_cli_valve_at_load(c);
}

static int plan_preset(struct bc_cli *c, struct thermal_args *a, struct plan *pl, struct cycle_row *apps)
{
	static const int forbidden[] = { O_SPEED, O_FINAL, O_STOPS, O_INTERVAL, O_DECEL, O_FORCE, O_PRESSURE, O_PEDAL,
					 O_GRADE, O_DISTANCE, O_TIME, O_DESCENT, O_CYCLE, O_HOLD };
	static const char *const fnames[] = { "--speed", "--final-speed", "--stops", "--interval", "--decel", "--force",
					      "--pressure", "--pedal-force", "--grade", "--distance", "--time",
					      "--descent", "--cycle", "--hold" };
	const struct bc_vehicle *v = &c->vdoc.v;
	const struct preset *p = NULL;
	size_t i;
	int k;

	for (i = 0; i < sizeof presets / sizeof presets[0]; i++)
		if (strcmp(presets[i].name, a->preset) == 0)
			p = &presets[i];
	if (!p) {
		bc_err_set(&c->e, "--preset: expected ece-r13-type1, ece-r13-type2 or ece-r13-type2a, got '%s'", a->preset);
		return -1;
	}
	for (i = 0; i < sizeof forbidden / sizeof forbidden[0]; i++)
		if (seen(a, forbidden[i])) {
			bc_err_set(&c->e, "--preset %s sets the speeds, counts and grade: %s is not taken with it", p->name,
				   fnames[i]);
			return -1;
		}
	pl->preset = p;
	laden_load(c);
	if (p->descent) {
		pl->mode = 2;
		pl->descent_speed = p->speed_kmh * BC_KMH_MPS;
		pl->descent_grade = p->grade;
		pl->descent_time = p->distance_m / pl->descent_speed;
		return 0;
	}
	pl->category = seen(a, O_CATEGORY) ? a->category : v->category;
	if (pl->category == BC_CAT_NONE) {
		bc_err_set(&c->e, "--preset %s needs the vehicle's category: --category M1..N3 or 'category:' in the file",
			   p->name);
		return -1;
	}
	{
		double vmax = seen(a, O_MAXSPEED) ? a->max_speed : v->max_speed_mps, v1, cap;

		if (!(vmax > 0)) {
			bc_err_set(&c->e, "--preset %s needs the maximum speed: --max-speed or 'max_speed:' in the file",
				   p->name);
			return -1;
		}
		bc_r13_type1_row(pl->category, &cap, &pl->interval, &pl->napps, &pl->verified);
		v1 = fmin(0.8 * vmax, cap);
		pl->mode = 1;
		pl->ctrl = BC_TH_DECEL;
		pl->hold = true;
		for (k = 0; k < pl->napps; k++) {
			apps[k].t = k * pl->interval;
			apps[k].v1 = v1;
			apps[k].v2 = v1 / 2;
			apps[k].value = BC_R13_TYPE1_DECEL;
		}
	}
	return 0;
}

/* Turn the options into a plan: applications, or a descent. */
static int make_plan(struct bc_cli *c, struct thermal_args *a, struct plan *pl, struct cycle_row *apps, double p_max,
		     enum bc_limited_by by)
{
	int k;

	pl->app = apps;
	pl->cooling = seen(a, O_COOLING) ? a->cooling : -1;
	pl->retarder = !seen(a, O_NO_RET);
	if (a->preset)
		return plan_preset(c, a, pl, apps);
	if (seen(a, O_DESCENT)) {
		if (!seen(a, O_SPEED) || !(a->speed > 0)) {
			bc_err_set(&c->e, "thermal --descent needs --speed > 0");
			return -1;
		}
		if (!seen(a, O_GRADE) || !(a->grade < 0)) {
			bc_err_set(&c->e, "--grade: a descent needs a downhill grade (< 0, e.g. --grade -6%%)");
			return -1;
		}
		if (seen(a, O_DISTANCE) == seen(a, O_TIME)) {
			bc_err_set(&c->e, "thermal --descent needs one of --distance and --time");
			return -1;
		}
		if (a->ctrl_opt || seen(a, O_STOPS) || seen(a, O_CYCLE) || seen(a, O_HOLD) || seen(a, O_INTERVAL) ||
		    seen(a, O_COOLING) || seen(a, O_T_END) || seen(a, O_FINAL)) {
			bc_err_set(&c->e, "thermal --descent holds its speed: no --decel, --force, --pressure, --pedal-force, "
				   "--stops, --interval, --cooling-speed, --cycle, --hold, --final-speed or --t-end");
			return -1;
		}
		if ((seen(a, O_DISTANCE) && !(a->distance > 0)) || (seen(a, O_TIME) && !(a->time > 0))) {
			bc_err_set(&c->e, "--distance and --time must be > 0");
			return -1;
		}
		pl->mode = 2;
		pl->descent_speed = a->speed;
		pl->descent_grade = a->grade;
		pl->descent_time = seen(a, O_TIME) ? a->time : a->distance / a->speed;
		return 0;
	}
	if (seen(a, O_CYCLE)) {
		if (a->ctrl_opt || seen(a, O_STOPS) || seen(a, O_SPEED) || seen(a, O_FINAL) || seen(a, O_INTERVAL)) {
			bc_err_set(&c->e, "--cycle gives the times, speeds and controls: no --speed, --final-speed, --stops, "
				   "--interval or --decel/--force/--pressure/--pedal-force");
			return -1;
		}
		if (read_cycle(c, a->cycle, apps, &pl->napps, &pl->ctrl))
			return -1;
		for (k = 0; k < pl->napps; k++)
			if (pl->ctrl == BC_TH_PRESSURE &&
			    bc_cli_check_over_limit(c, "--cycle's pressure", apps[k].value, p_max, by, seen(a, O_OVER_LIMIT)))
				return -1;
		pl->mode = 1;
		pl->hold = seen(a, O_HOLD);
		return 0;
	}
	if (!seen(a, O_SPEED) || !(a->speed > 0)) {
		bc_err_set(&c->e, "thermal needs --speed > 0 (or --cycle, --descent or --preset)");
		return -1;
	}
	if (!a->ctrl_opt) {
		bc_err_set(&c->e, "say how hard it brakes: --decel, --force, --pressure or --pedal-force");
		return -1;
	}
	if (!(a->final_speed >= 0) || !(a->final_speed < a->speed)) {
		bc_err_set(&c->e, "--final-speed must lie in [0, --speed)");
		return -1;
	}
	if (!(a->value > 0)) {
		bc_err_set(&c->e, "the braking control must be > 0");
		return -1;
	}
	if (seen(a, O_STOPS) != seen(a, O_INTERVAL)) {
		bc_err_set(&c->e, "--stops and --interval go together");
		return -1;
	}
	if (seen(a, O_INTERVAL) && !(a->interval > 0)) {
		bc_err_set(&c->e, "--interval must be > 0");
		return -1;
	}
	pl->ctrl = a->ctrl_opt == O_DECEL ? BC_TH_DECEL : a->ctrl_opt == O_FORCE ? BC_TH_FORCE : BC_TH_PRESSURE;
	if (a->ctrl_opt == O_PEDAL) {
		double pa;

		if (bc_cli_pedal_pressure(c, "thermal --pedal-force", "--pedal-force", a->value, &pa))
			return -1;
		a->value = pa;
	}
	if (pl->ctrl == BC_TH_PRESSURE &&
	    bc_cli_check_over_limit(c, a->ctrl_opt == O_PEDAL ? "--pedal-force" : "--pressure", a->value, p_max, by,
				    seen(a, O_OVER_LIMIT)))
		return -1;
	pl->mode = seen(a, O_STOPS) ? 1 : 0;
	pl->napps = seen(a, O_STOPS) ? (int)a->stops : 1;
	pl->hold = seen(a, O_HOLD);
	for (k = 0; k < pl->napps; k++) {
		apps[k].t = k * (seen(a, O_INTERVAL) ? a->interval : 0);
		apps[k].v1 = a->speed;
		apps[k].v2 = a->final_speed;
		apps[k].value = a->value;
	}
	return 0;
}

/* The file's retarder force at a speed, as `retarder --speed V` computes it. */
static double retarder_force(const struct bc_cli *c, double speed)
{
	const struct bc_retarder_spec *rs = &c->vdoc.retarder;
	double M = c->vdoc.v.rotating_mass_factor * c->load->mass_kg;

	if (!rs->present)
		return 0.0;
	switch (rs->kind) {
	case BC_RET_DECEL: return M * rs->value;
	case BC_RET_FORCE: return rs->value;
	default: return rs->value / speed;
	}
}

static void out_axle_temps(struct bc_cli *c, struct bc_onode *row, const double *t0, const double *t1, bool gain,
			   const double *g)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	int j;

	arr = bc_out_arr(d, row, "axles", "Axles");
	bc_out_json_only(row);
	for (j = 0; j < v->naxles; j++) {
		struct bc_onode *o;

		if (!v->thermal[j].present)
			continue;
		o = bc_out_row(d, arr);
		bc_out_str(d, o, "name", "axle", v->axle[j].name);
		bc_out_num(d, o, "temperature_start", "T start", BC_Q_TEMP, 1, t0[j]);
		bc_out_num(d, o, "temperature_end", "T end", BC_Q_TEMP, 1, t1[j]);
		if (gain)
			bc_out_num(d, o, "gain_factor_start", "gain factor", BC_Q_NONE, 4, g[j]);
	}
	/* tables and CSV: each axle's end temperature as a column */
	for (j = 0; j < v->naxles; j++)
		if (v->thermal[j].present) {
			const char *k = kept(d, "T_end_", v->axle[j].name);

			bc_out_num(d, row, k, k, BC_Q_TEMP, 1, t1[j]);
			bc_out_table_only(row);
		}
}

int cmd_thermal(struct bc_cli *c, int argc, char **argv)
{
	struct thermal_args a;
	struct plan pl;
	struct bc_th_opts o;
	struct bc_th_run *run = NULL, *twin = NULL;
	struct bc_th_app_out *outs = NULL, *colds = NULL, hot, hot_cold;
	struct bc_th_descent_out dout;
	struct cycle_row *apps = NULL;
	struct rows_ctx rc;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root, *arr;
	const char *row_keys[BC_MAX_AXLES];
	struct bc_th_rec *rec = NULL;
	size_t i;
	const struct bc_vehicle *v;
	double p_max, e_kin = 0, first_pressure = BC_NAN, hot_p = BC_NAN;
	enum bc_limited_by by;
	enum bc_status st;
	int j, k, rc_exit = BC_EXIT_USAGE;
	bool warned_late = false, warned_limit = false;

	memset(&a, 0, sizeof a);
	memset(&pl, 0, sizeof pl);
	memset(&o, 0, sizeof o);
	memset(&rc, 0, sizeof rc);
	if (bc_cli_parse(c, argc, argv, bc_thermal_optset.defs, bc_thermal_optset.n, thermal_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	if (bc_cli_no_combination(c, "thermal"))
		return BC_EXIT_USAGE;
	for (j = 0; j < v->naxles; j++) {
		char key[96];

		if (!(v->axle[j].count > 0 && v->axle[j].gain_m3 > 0))
			continue;
		if (!v->thermal[j].present || !(v->thermal[j].mass_kg > 0) || !(v->thermal[j].specific_heat > 0)) {
			char where[64];

			if (c->vdoc.axles_form)
				snprintf(where, sizeof where, "axles.%s.brakes", v->axle[j].name);
			else
				snprintf(where, sizeof where, "brakes.%s", j == 0 ? "front" : "rear");
			snprintf(key, sizeof key, "%s.thermal.rotor.%s", where,
				 !v->thermal[j].present || !(v->thermal[j].mass_kg > 0) ? "mass" : "specific_heat");
			bc_err_set(&c->e, "thermal needs %s for axle '%s' (every braked axle's rotor mass and specific heat)",
				   key, v->axle[j].name);
			return BC_EXIT_USAGE;
		}
	}
	if ((seen(&a, O_EVERY) && !(a.every > 0)) || (seen(&a, O_T_END) && !(a.t_end >= 0)) ||
	    (seen(&a, O_INTERVAL) && !(a.interval > 0)) || !(a.clearance >= 0) || !(a.rise >= 0)) {
		bc_err_set(&c->e, "%s", seen(&a, O_EVERY) && !(a.every > 0) ? "--every must be > 0"
					: seen(&a, O_INTERVAL) && !(a.interval > 0) ? "--interval must be > 0"
					: seen(&a, O_T_END) && !(a.t_end >= 0) ? "--t-end must be >= 0"
										 : "--clearance-time and --rise-time must be >= 0");
		return BC_EXIT_USAGE;
	}
	if (seen(&a, O_HOT_STOP) && !(a.hot_stop > 0)) {
		bc_err_set(&c->e, "--hot-stop must be > 0");
		return BC_EXIT_USAGE;
	}
	if (seen(&a, O_COOLING) && !(a.cooling >= 0)) {
		bc_err_set(&c->e, "--cooling-speed must be >= 0");
		return BC_EXIT_USAGE;
	}
	if (seen(&a, O_HOT_STOP) && !a.hot_opt && (seen(&a, O_DESCENT) || (a.preset && strcmp(a.preset, "ece-r13-type1")))) {
		bc_err_set(&c->e, "--hot-stop after a descent needs --hot-pressure or --hot-pedal-force (a descent "
			   "has no application pressure of its own to repeat)");
		return BC_EXIT_USAGE;
	}
	if (a.hot_opt && !seen(&a, O_HOT_STOP)) {
		bc_err_set(&c->e, "--hot-pressure and --hot-pedal-force need --hot-stop");
		return BC_EXIT_USAGE;
	}
	if (seen(&a, O_GEAR) && bc_cli_gear_check(c, a.gear))
		return BC_EXIT_USAGE;
	if (bc_cli_pressure_limit(c, "thermal", 0, &p_max, &by))
		return BC_EXIT_USAGE;
	apps = calloc(MAX_APPS, sizeof *apps);
	outs = calloc(MAX_APPS, sizeof *outs);
	colds = calloc(MAX_APPS, sizeof *colds);
	run = calloc(1, sizeof *run);
	twin = calloc(1, sizeof *twin);
	if (!apps || !outs || !colds || !run || !twin) {
		bc_err_set(&c->e, "out of memory");
		goto out;
	}
	if (make_plan(c, &a, &pl, apps, p_max, by))
		goto out;
	if (a.hot_opt == O_HOT_PEDAL) {
		if (bc_cli_pedal_pressure(c, "thermal --hot-pedal-force", "--hot-pedal-force", a.hot_value, &hot_p))
			goto out;
	} else if (a.hot_opt == O_HOT_P) {
		hot_p = a.hot_value;
	}
	if (isfinite(hot_p) && bc_cli_check_over_limit(c, a.hot_opt == O_HOT_P ? "--hot-pressure" : "--hot-pedal-force",
						      hot_p, p_max, by, seen(&a, O_OVER_LIMIT)))
		goto out;
	if (isfinite(hot_p) && !(hot_p > 0)) {
		bc_err_set(&c->e, "--hot-pressure and --hot-pedal-force must be > 0");
		goto out;
	}
	/* the run's options: the vehicle's, then these */
	bc_th_opts_default(&o, v, c->load);
	if (seen(&a, O_AMBIENT))
		o.ambient_k = a.ambient;
	for (j = 0; j < v->naxles; j++) {
		o.initial_k[j] = seen(&a, O_INIT_T) ? a.initial : o.ambient_k;
		if (seen(&a, O_CLEARANCE))
			o.resp[j].clearance_s = a.clearance;
		if (seen(&a, O_RISE))
			o.resp[j].rise_s = a.rise;
	}
	o.slip = a.slip;
	o.fade = !seen(&a, O_NO_FADE);
	o.aero = !seen(&a, O_NO_AERO);
	o.rolling = !seen(&a, O_NO_ROLLING);
	o.grade = pl.mode == 2 ? pl.descent_grade : seen(&a, O_GRADE) ? a.grade : 0;
	o.gear = a.gear;
	o.p_max_pa = p_max;
	o.every_s = seen(&a, O_EVERY) ? a.every : pl.mode == 0 ? 0.1 : 1.0;
	o.rows_from = pl.mode == 1 ? pl.app[0].t : 0.0; /* rows from the first onset */
	for (j = 0; j < v->naxles; j++)
		row_keys[j] = v->thermal[j].present ? kept(d, "temperature_", v->axle[j].name) : NULL;
	if (bc_th_init(run, v, &o) != BC_OK) {
		bc_err_set(&c->e, "thermal: bad options (--slip, --ambient or --initial-temperature)");
		goto out;
	}
	/* the document's head */
	bc_out_str(d, r, "mode", "Mode", pl.mode == 0 ? "stop" : pl.mode == 1 ? "cycle" : "descent");
	bc_out_str(d, r, "load", "Load", c->load->name);
	bc_out_num(d, r, "ambient_temperature", "Ambient temperature", BC_Q_TEMP, 1, o.ambient_k);
	bc_out_num(d, r, "initial_temperature", "Initial brake temperature", BC_Q_TEMP, 1, o.initial_k[0]);
	bc_out_num(d, r, "slip", "Tyre slip share of the work", BC_Q_NONE, 3, o.slip);
	{
		bool any_fade = false;

		for (j = 0; j < v->naxles; j++)
			any_fade = any_fade || v->thermal[j].nfade > 0;
		bc_out_bool(d, r, "fade_applied", "Fade applied", o.fade && any_fade);
	}
	if (pl.preset) {
		struct bc_onode *po = bc_out_obj(d, r, "preset", "Preset");
		const struct preset *p = pl.preset;

		bc_out_str(d, po, "name", "Name", p->name);
		bc_out_str(d, po, "category", "Category", p->descent ? NULL : bc_category_name(pl.category));
		bc_out_bool(d, po, "verified", "Parameters verified in the official text",
			    p->descent ? p->verified : pl.verified);
		bc_out_num(d, po, "initial_speed", "Initial speed", BC_Q_SPEED, 2, p->descent ? pl.descent_speed : apps[0].v1);
		bc_out_num(d, po, "final_speed", "Final speed", BC_Q_SPEED, 2, p->descent ? pl.descent_speed : apps[0].v2);
		bc_out_num(d, po, "interval", "Interval", BC_Q_TIME, 1, p->descent ? BC_NAN : pl.interval);
		bc_out_num(d, po, "applications", "Applications", BC_Q_COUNT, 0, p->descent ? BC_NAN : pl.napps);
		bc_out_num(d, po, "deceleration", "First application's deceleration", BC_Q_ACCEL, 2,
			   p->descent ? BC_NAN : BC_R13_TYPE1_DECEL);
		if (p->descent) {
			bc_out_num(d, po, "grade", "Grade", BC_Q_PERCENT, 1, p->grade);
			bc_out_num(d, po, "distance", "Distance", BC_Q_LENGTH, 0, p->distance_m);
		}
	}
	run->on_row = on_row;
	run->row_ctx = &rc;
	run->rows_left = MAX_ROWS + 1; /* one more: the warning's */
	if (pl.mode == 2) {
		double fret = pl.retarder ? retarder_force(c, pl.descent_speed) : 0.0;

		if (pl.preset && pl.preset->retarder_alone && !c->vdoc.retarder.present) {
			bc_err_set(&c->e, "--preset %s brakes on the retarder alone: the file has no 'retarder:'",
				   pl.preset->name);
			goto out;
		}
		st = bc_th_descent(run, pl.descent_speed, pl.descent_time, fret, &dout);
		if (st == BC_ENOSTOP) {
			bc_err_set(&c->e, "thermal --descent: the brakes can no longer hold %.2f km/h at t = %.0f s "
				   "(the pressure they need is beyond the %.6g kPa the system can make)",
				   pl.descent_speed / BC_KMH_MPS, dout.fail_time, p_max / 1e3);
			goto out;
		}
		if (st != BC_OK) {
			bc_err_set(&c->e, "thermal --descent: %s", bc_status_str(st));
			goto out;
		}
		if (!(dout.need_n > 0))
			fprintf(c->err, "brakecalc: warning: on this grade the vehicle would slow by itself (the need "
				"W sin|theta| - rolling - drag is %.1f N): no brake heat\n", dout.need_n);
	} else {
		for (k = 0; k < pl.napps; k++) {
			double onset = pl.app[k].t, value = pl.app[k].value;
			enum bc_th_ctrl ctrl = pl.ctrl;

			if (k > 0) {
				double vc = pl.cooling >= 0 ? pl.cooling : pl.app[k].v1;

				if (run->t > onset) {
					if (!warned_late)
						fprintf(c->err, "brakecalc: warning: application %d ends after the next onset "
							"(t = %.2f s): the next is delayed to its end\n", k, onset);
					warned_late = true;
					onset = run->t;
				}
				st = bc_th_cruise(run, vc, onset);
				if (st != BC_OK) {
					rc_exit = run_error(c, st, k + 1, NULL, run);
					goto out;
				}
			} else if (onset > 0) {
				st = bc_th_cruise(run, pl.cooling >= 0 ? pl.cooling : pl.app[0].v1, onset);
				if (st != BC_OK) {
					rc_exit = run_error(c, st, k + 1, NULL, run);
					goto out;
				}
			}
			if (pl.hold && k > 0) {
				ctrl = BC_TH_PRESSURE;
				value = first_pressure;
			}
			st = bc_th_apply(run, pl.app[k].v1, pl.app[k].v2, ctrl, value, &outs[k]);
			if (st != BC_OK) {
				rc_exit = run_error(c, st, k + 1, &outs[k], run);
				goto out;
			}
			if (k == 0)
				first_pressure = outs[0].pressure;
			if (outs[k].limited && !warned_limit) {
				fprintf(c->err, "brakecalc: warning: application %d needs more than the %.6g kPa the system "
					"can make (%s): held there, the application lengthens\n", k + 1, p_max / 1e3,
					bc_cli_limit_source(by));
				warned_limit = true;
			}
			e_kin += 0.5 * run->mass_eff_kg * (pl.app[k].v1 * pl.app[k].v1 - pl.app[k].v2 * pl.app[k].v2);
			/* the same application alone from the initial temperatures */
			if (bc_th_init(twin, v, &o) != BC_OK ||
			    bc_th_apply(twin, pl.app[k].v1, pl.app[k].v2, ctrl, value, &colds[k]) != BC_OK) {
				colds[k].distance = colds[k].mean_decel = BC_NAN;
			}
		}
		if (seen(&a, O_T_END) && a.t_end > run->t) {
			st = bc_th_cruise(run, pl.app[pl.napps - 1].v2, a.t_end);
			if (st != BC_OK) {
				rc_exit = run_error(c, st, pl.napps, NULL, run);
				goto out;
			}
		}
	}
	/* the run's end is a row */
	bc_th_emit_row(run);
	/* summaries */
	bc_out_num(d, r, "time", "Duration of the run", BC_Q_TIME, 2, run->t);
	bc_out_num(d, r, "distance", "Distance travelled", BC_Q_LENGTH, 1, run->x[BC_TH_S]);
	bc_out_num(d, r, "kinetic_energy", "Kinetic energy given up", BC_Q_ENERGY, 1, e_kin);
	bc_out_num(d, r, "potential_energy", "Potential energy released", BC_Q_ENERGY, 1, run->x[BC_TH_E_POT]);
	{
		double eb = 0;

		for (j = 0; j < v->naxles; j++)
			eb += run->x[BC_TH_W(run->n, j)];
		bc_out_num(d, r, "brake_energy", "Energy into the brakes", BC_Q_ENERGY, 1, eb);
	}
	bc_out_num(d, r, "rolling_energy", "Energy taken by rolling resistance", BC_Q_ENERGY, 1, run->x[BC_TH_E_ROLL]);
	bc_out_num(d, r, "drag_energy", "Energy taken by drag", BC_Q_ENERGY, 1, run->x[BC_TH_E_DRAG]);
	bc_out_num(d, r, "retarder_energy", "Energy taken by the retarder", BC_Q_ENERGY, 1, run->x[BC_TH_E_RET]);
	if (a.gear > 0)
		bc_out_num(d, r, "driveline_energy", "Energy taken by engine braking", BC_Q_ENERGY, 1, run->x[BC_TH_E_DRIVE]);
	if (pl.mode == 2) {
		double w = bc_load_weight(c->load), th = atan(-pl.descent_grade);

		bc_out_num(d, r, "speed", "Descent speed", BC_Q_SPEED, 2, pl.descent_speed);
		bc_out_num(d, r, "grade", "Grade (rise/run)", BC_Q_PERCENT, 2, pl.descent_grade);
		bc_out_num(d, r, "brake_force", "Brake force", BC_Q_FORCE, 1, dout.brake_force_n);
		bc_out_num(d, r, "retarder_force", "Retarder force", BC_Q_FORCE, 1, dout.retarder_n);
		bc_out_bool(d, r, "retarder_holds", "Retarder alone holds the speed", c->vdoc.retarder.present && pl.retarder &&
											   dout.retarder_holds);
		bc_out_num(d, r, "pressure", "Application pressure at the start", BC_Q_PRESSURE, 1, dout.pressure);
		/* g0 sin(theta) times the distance, per kg, and per second */
		bc_out_num(d, r, "specific_energy", "Potential energy per mass [J/kg]", BC_Q_NONE, 2,
			   w / c->load->mass_kg * sin(th) * pl.descent_speed * pl.descent_time);
		bc_out_num(d, r, "specific_power", "Potential power per mass [W/kg]", BC_Q_NONE, 4,
			   w / c->load->mass_kg * sin(th) * pl.descent_speed);
	}
	/* each axle */
	arr = bc_out_arr(d, r, "axles", "Axles (one brake each, heats its axle's share)");
	for (j = 0; j < v->naxles; j++) {
		const struct bc_thermal *th = &v->thermal[j];
		struct bc_onode *ao;
		double ha, vcool;
		int n = run->n;

		if (!th->present)
			continue;
		ao = bc_out_row(d, arr);
		vcool = pl.mode == 2 ? pl.descent_speed
			: pl.mode == 1 ? (pl.cooling >= 0 ? pl.cooling : pl.app[0].v1)
				       : pl.app[0].v2;
		ha = bc_thermal_ha(th, vcool);
		bc_out_str(d, ao, "name", "axle", v->axle[j].name);
		bc_out_num(d, ao, "count", "brakes", BC_Q_COUNT, 0, v->axle[j].count);
		bc_out_num(d, ao, "heat_partition", "gamma", BC_Q_NONE, 4, th->heat_partition);
		bc_out_num(d, ao, "temperature_start", "T start", BC_Q_TEMP, 1, o.initial_k[j]);
		bc_out_num(d, ao, "temperature_end", "T end", BC_Q_TEMP, 1, run->x[BC_TH_T(n, j)]);
		bc_out_num(d, ao, "temperature_max", "T max", BC_Q_TEMP, 1, run->temp_max_k[j]);
		bc_out_num(d, ao, "brake_work", "axle work", BC_Q_ENERGY, 1, run->x[BC_TH_W(n, j)]);
		bc_out_num(d, ao, "heat", "heat", BC_Q_HEAT, 1, run->x[BC_TH_Q(n, j)]);
		bc_out_num(d, ao, "heat_stored", "stored", BC_Q_HEAT, 1,
			   th->mass_kg * th->specific_heat * (run->x[BC_TH_T(n, j)] - o.initial_k[j]));
		bc_out_num(d, ao, "heat_convected", "convected", BC_Q_HEAT, 1, run->x[BC_TH_C(n, j)]);
		bc_out_num(d, ao, "heat_radiated", "radiated", BC_Q_HEAT, 1, run->x[BC_TH_R(n, j)]);
		bc_out_num(d, ao, "time_constant", "m c / hA", BC_Q_TIME, 0,
			   ha > 0 ? th->mass_kg * th->specific_heat / ha : BC_NAN);
		if (pl.mode == 0) {
			struct bc_onode *so;
			struct bc_th_surface sf;
			bool ok = false;

			if (th->density > 0 && th->conductivity > 0 && th->swept_area_m2 > 0) {
				/* a second pass of the stop, sampled for the Duhamel integral */
				if (!rec)
					rec = malloc(sizeof *rec);
				if (rec && bc_th_init(twin, v, &o) == BC_OK) {
					struct bc_th_app_out tmp;

					rec->n = 0;
					twin->rec = rec;
					twin->h_max = outs[0].duration / 1000;
					ok = bc_th_apply(twin, pl.app[0].v1, pl.app[0].v2, pl.ctrl, pl.app[0].value, &tmp) == BC_OK &&
					     bc_th_surface(v, j, rec, o.initial_k[j], o.slip, outs[0].duration,
							   outs[0].force_full_n[j], pl.app[0].v1, &sf) == BC_OK;
				}
			}
			if (!ok) {
				bc_out_str(d, ao, "surface", "surface", NULL); /* null without the keys */
				bc_out_json_only(ao);
			} else {
				so = bc_out_obj(d, ao, "surface", "surface");
				bc_out_json_only(ao);
				bc_out_num(d, so, "heat_flux_initial", "q0", BC_Q_NONE, 0, sf.heat_flux_initial);
				bc_out_num(d, so, "heat_partition", "gamma", BC_Q_NONE, 4, th->heat_partition);
				bc_out_num(d, so, "peak_temperature", "T surface peak", BC_Q_TEMP, 1, sf.peak_k);
				bc_out_num(d, so, "peak_time", "at", BC_Q_TIME, 3, sf.peak_time);
				bc_out_num(d, so, "penetration_depth", "depth", BC_Q_SHORT, 2, sf.penetration_depth);
				bc_out_num(d, so, "heated_depth", "heated depth", BC_Q_SHORT, 2, sf.heated_depth);
				if (sf.semi_infinite_valid >= 0)
					bc_out_bool(d, so, "semi_infinite_valid", "semi-infinite valid", sf.semi_infinite_valid);
				else
					bc_out_str(d, so, "semi_infinite_valid", "semi-infinite valid", NULL);
				/* tables and CSV: the peak as the axle row's columns */
				bc_out_num(d, ao, "surface_peak", "T surface", BC_Q_TEMP, 1, sf.peak_k);
				bc_out_table_only(ao);
				bc_out_num(d, ao, "surface_peak_time", "at", BC_Q_TIME, 3, sf.peak_time);
				bc_out_table_only(ao);
			}
		}
	}
	if (pl.mode != 2) {
		arr = bc_out_arr(d, r, "applications", "Applications");
		for (k = 0; k < pl.napps; k++) {
			struct bc_onode *ap = bc_out_row(d, arr);
			const struct bc_th_app_out *x = &outs[k];

			bc_out_num(d, ap, "index", "#", BC_Q_COUNT, 0, k + 1);
			bc_out_num(d, ap, "start_time", "start", BC_Q_TIME, 1, x->start_time);
			bc_out_num(d, ap, "initial_speed", "v1", BC_Q_SPEED, 1, pl.app[k].v1);
			bc_out_num(d, ap, "final_speed", "v2", BC_Q_SPEED, 1, pl.app[k].v2);
			bc_out_num(d, ap, "pressure", "pressure", BC_Q_PRESSURE, 1, x->pressure);
			bc_out_num(d, ap, "duration", "duration", BC_Q_TIME, 3, x->duration);
			bc_out_num(d, ap, "distance", "distance", BC_Q_LENGTH, 2, x->distance);
			bc_out_num(d, ap, "mean_deceleration", "mean decel", BC_Q_ACCEL, 3, x->mean_decel);
			bc_out_num(d, ap, "distance_cold", "cold distance", BC_Q_LENGTH, 2, colds[k].distance);
			bc_out_num(d, ap, "mean_deceleration_cold", "cold decel", BC_Q_ACCEL, 3, colds[k].mean_decel);
			bc_out_num(d, ap, "performance_ratio", "ratio", BC_Q_NONE, 4, x->mean_decel / colds[k].mean_decel);
			out_axle_temps(c, ap, x->temp_start_k, x->temp_end_k, true, x->gain_factor_start);
		}
	}
	if (seen(&a, O_HOT_STOP)) {
		struct bc_onode *ho = bc_out_obj(d, r, "hot_stop", "Hot stop");
		double p = isfinite(hot_p) ? hot_p : pl.mode == 2 ? dout.pressure : first_pressure;

		if (!(p > 0)) {
			bc_err_set(&c->e, "--hot-stop: the run gives no application pressure to repeat: give --hot-pressure "
				   "or --hot-pedal-force");
			goto out;
		}
		run->on_row = NULL;
		st = bc_th_apply(run, a.hot_stop, 0, BC_TH_PRESSURE, p, &hot);
		if (st != BC_OK) {
			rc_exit = run_error(c, st, 0, &hot, run);
			goto out;
		}
		if (bc_th_init(twin, v, &o) != BC_OK || bc_th_apply(twin, a.hot_stop, 0, BC_TH_PRESSURE, p, &hot_cold) != BC_OK)
			hot_cold.distance = hot_cold.mfdd = BC_NAN;
		bc_out_num(d, ho, "initial_speed", "Initial speed", BC_Q_SPEED, 2, a.hot_stop);
		bc_out_num(d, ho, "pressure", "Application pressure", BC_Q_PRESSURE, 1, p);
		bc_out_num(d, ho, "distance", "Distance, hot", BC_Q_LENGTH, 2, hot.distance);
		bc_out_num(d, ho, "mfdd", "MFDD, hot", BC_Q_ACCEL, 3, hot.mfdd);
		bc_out_num(d, ho, "distance_cold", "Distance, cold", BC_Q_LENGTH, 2, hot_cold.distance);
		bc_out_num(d, ho, "mfdd_cold", "MFDD, cold", BC_Q_ACCEL, 3, hot_cold.mfdd);
		bc_out_num(d, ho, "mfdd_ratio", "MFDD hot / cold", BC_Q_NONE, 4, hot.mfdd / hot_cold.mfdd);
		out_axle_temps(c, ho, hot.temp_start_k, hot.temp_end_k, false, NULL);
	}
	if (rc.oom) {
		bc_err_set(&c->e, "out of memory");
		goto out;
	}
	arr = bc_out_arr(d, r, "rows", "Rows");
	for (i = 0; i < rc.n && i < MAX_ROWS; i++)
		out_row(c, arr, row_keys, &rc.row[i]);
	if (rc.n > MAX_ROWS)
		fprintf(c->err, "brakecalc: warning: only the first %d rows are written (a larger --every)\n", MAX_ROWS);
	rc_exit = BC_EXIT_OK;
out:
	free(rc.row);
	free(rec);
	free(apps);
	free(outs);
	free(colds);
	free(run);
	free(twin);
	return rc_exit;
}
