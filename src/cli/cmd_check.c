/* brakecalc check: does the design comply? Walks a standard's table of tests
 * (src/core/standards.c) over the file's load conditions (SPEC 4.10). */
#include <string.h>

#include "cli.h"

enum {
	O_STANDARD = 1, O_LIST, O_MU, O_SPEED, O_GRADE, O_WET, O_PEDAL, O_CATEGORY, O_MAXSPEED, O_HOT_STOP, O_HOT_P,
	O_HOT_PEDAL, O_OVER_LIMIT
};

static const struct bc_optdef check_opts[] = {
	{ "standard", 1, O_STANDARD }, { "list", 0, O_LIST },   { "mu", 1, O_MU },
	{ "speed", 1, O_SPEED },       { "grade", 1, O_GRADE }, { "wet-road", 0, O_WET },
	{ "pedal-force", 1, O_PEDAL }, { "category", 1, O_CATEGORY }, { "max-speed", 1, O_MAXSPEED },
	{ "hot-stop", 1, O_HOT_STOP }, { "hot-pressure", 1, O_HOT_P }, { "hot-pedal-force", 1, O_HOT_PEDAL },
	{ "allow-over-limit", 0, O_OVER_LIMIT },
};

const struct bc_optset bc_check_optset = BC_OPTSET(check_opts);

struct check_args {
	unsigned seen;
	const char *standard;
	double mu, speed, grade, pedal;
	int category;
	double max_speed, hot_stop, hot_value;
	int hot_opt;         /* O_HOT_P or O_HOT_PEDAL, the one given */
};

static int check_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct check_args *a = state;

	switch (id) {
	case O_STANDARD: a->standard = arg; return 0;
	case O_MU: return bc_cli_num(c, opt, arg, 1e-3, 10, &a->mu);
	case O_SPEED:
		if (bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed))
			return -1;
		if (!(a->speed > 0)) {
			bc_err_set(&c->e, "--speed must be > 0");
			return -1;
		}
		return 0;
	case O_GRADE: return bc_cli_qty(c, opt, arg, BC_DIM_NONE, BC_QF_GRADE, &a->grade);
	case O_CATEGORY: return bc_cli_category(c, opt, arg, &a->category);
	case O_MAXSPEED:
	case O_HOT_STOP:
		if (bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, id == O_MAXSPEED ? &a->max_speed : &a->hot_stop))
			return -1;
		if (!((id == O_MAXSPEED ? a->max_speed : a->hot_stop) > 0)) {
			bc_err_set(&c->e, "%s must be > 0", opt);
			return -1;
		}
		return 0;
	case O_HOT_P:
	case O_HOT_PEDAL:
		/* (the parser has set this option's own bit already) */
		if (a->hot_opt) {
			bc_err_set(&c->e, "%s: give one of --hot-pressure and --hot-pedal-force", opt);
			return -1;
		}
		a->hot_opt = id;
		if (bc_cli_qty(c, opt, arg, id == O_HOT_P ? BC_DIM_PRESSURE : BC_DIM_FORCE, 0, &a->hot_value))
			return -1;
		if (!(a->hot_value > 0)) {
			bc_err_set(&c->e, "%s must be > 0", opt);
			return -1;
		}
		return 0;
	case O_PEDAL:
		if (bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal))
			return -1;
		if (!(a->pedal > 0)) {
			bc_err_set(&c->e, "--pedal-force must be > 0");
			return -1;
		}
		return 0;
	default: return 0;
	}
}

static const struct bc_standard *find_standard(const char *name)
{
	size_t n, i;
	const struct bc_standard *s = bc_standards(&n);

	for (i = 0; i < n; i++)
		if (strcmp(s[i].name, name) == 0)
			return &s[i];
	return NULL;
}

static int unknown_standard(struct bc_cli *c, const char *name)
{
	const char *names[16], *hint;
	size_t n, i;
	const struct bc_standard *s = bc_standards(&n);

	for (i = 0; i < n && i < 16; i++)
		names[i] = s[i].name;
	hint = bc_did_you_mean(name, names, i);
	if (hint)
		bc_err_set(&c->e, "--standard: unknown standard '%.60s' (did you mean '%s'?)", name, hint);
	else
		bc_err_set(&c->e, "--standard: unknown standard '%.60s' (see brakecalc check --list)", name);
	return -1;
}

static void list_standards(struct bc_cli *c)
{
	struct bc_onode *arr = bc_out_arr(&c->doc, &c->doc.root, "standards", "Standards"), *row;
	size_t n, i;
	const struct bc_standard *s = bc_standards(&n);

	for (i = 0; i < n; i++) {
		row = bc_out_row(&c->doc, arr);
		bc_out_str(&c->doc, row, "name", "name", s[i].name);
		bc_out_num(&c->doc, row, "tests", "tests", BC_Q_COUNT, 0, (double)s[i].ntests);
		bc_out_str(&c->doc, row, "title", "what it checks", s[i].title);
		bc_out_str(&c->doc, row, "source", "source", s[i].source);
	}
}

static const char *role_name(enum bc_load_role r)
{
	return r == BC_ROLE_GVWR ? "gvwr" : r == BC_ROLE_LIGHT ? "lightly_loaded" : "";
}

/* Why a standard does not apply, or NULL. */
static const char *not_applicable(struct bc_cli *c, const struct bc_standard *s, struct bc_check_in *in,
				  char *why, size_t len)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	double gvwr_kg = 0;
	size_t i;

	if (s->tractor != bc_is_combination(v) ||
	    (s->tractor && v->unit[0].coupling != BC_COUPLING_FIFTH_WHEEL)) {
		if (s->tractor)
			snprintf(why, len, "%s judges truck tractors: a combination whose first unit carries the next "
				 "on a fifth wheel (give the file's 'units')", s->name);
		else if (strncmp(s->name, "ece-r13", 7) == 0)
			snprintf(why, len, "%s judges single vehicles; a combination's compatibility bands (R13 Annex 10) "
				 "are drawings whose coordinates brakecalc has not transcribed from the regulation, so it "
				 "does not judge them", s->name);
		else
			snprintf(why, len, "%s judges single vehicles, not combinations (SPEC 4.15: fmvss121 for truck "
				 "tractors)", s->name);
		return why;
	}
	/* SPEC 4.16: the file's (or --category's) category */
	if (strcmp(s->name, "ece-r13h") == 0 && in->category != BC_CAT_NONE && in->category != BC_CAT_M1) {
		snprintf(why, len, "ece-r13h judges M1 vehicles; this one is %s (category)", bc_category_name(in->category));
		return why;
	}
	if (strcmp(s->name, "ece-r13-n1") == 0 && in->category != BC_CAT_NONE && in->category != BC_CAT_N1) {
		snprintf(why, len, "ece-r13-n1 judges N1 vehicles; this one is %s (category)", bc_category_name(in->category));
		return why;
	}
	if (s->tests[0].kind == BC_TEST_R13_TYPE1 && in->category == BC_CAT_M1) {
		snprintf(why, len, "R13 does not cover M1; R13-H's own Type-I is not transcribed (a preset only)");
		return why;
	}
	if (s->needs_roles) {
		if (bc_vehicle_roles(v, &in->roles) != BC_OK) {
			snprintf(why, len, "%s needs a GVWR and a lightly loaded condition: give the loads "
				 "'role: gvwr' and 'role: lightly_loaded'", s->name);
			return why;
		}
		gvwr_kg = v->loads[in->roles.gvwr].mass_kg;
	} else {
		for (i = 0; i < v->nloads; i++)
			gvwr_kg = fmax(gvwr_kg, v->loads[i].mass_kg);
	}
	if (gvwr_kg > s->max_gvwr_kg) {
		snprintf(why, len, "%s covers vehicles up to %.0f kg GVWR; this one is %.0f kg", s->name,
			 s->max_gvwr_kg, gvwr_kg);
		return why;
	}
	return NULL;
}

static void condition_text(const struct bc_std_test *t, const struct bc_check_in *in, const struct bc_load *ld,
			   char *buf, size_t len)
{
	switch (t->kind) {
	case BC_TEST_R13_M1_ORDER:
		snprintf(buf, len, "f_front >= f_rear for 0.15 <= z <= 0.8 (0.30-0.45: rear <= z + 0.05)");
		break;
	case BC_TEST_R13_KLINE: snprintf(buf, len, "z >= 0.10 + 0.85 (k - 0.20) for 0.2 <= k <= 0.8"); break;
	case BC_TEST_R13_N1_ORDER:
		snprintf(buf, len, "f_front >= f_rear for 0.15 <= z <= 0.5, or the N1 corridor");
		break;
	case BC_TEST_STOP:
		snprintf(buf, len, "%.0f km/h, pedal <= %.0f N%s, mu %.2f, S <= %.2f V + %.4f V^2", in->speed_mps * 3.6,
			 in->pedal_max_n, t->assist_off ? ", booster inoperative" : "", in->mu, t->a, t->b);
		break;
	case BC_TEST_TRIANGLE: snprintf(buf, len, "largest wheels-unlocked z on the triangle's mu"); break;
	case BC_TEST_PARTIAL:
		snprintf(buf, len, "%s failed, 60 mph, pedal <= 150 lb, mu %.2f, v0^2/2s >= 8.5 ft/s^2",
			 (int)t->a == BC_FRONT ? "front" : "rear", in->mu);
		break;
	case BC_TEST_MSHA:
		snprintf(buf, len, "%.1f km/h, grade %.1f %%, mu %.2f; 9.66 ft/s^2 after %.2f s system + 1 s operator",
			 in->speed_mps * 3.6, in->grade * 100, in->mu, bc_msha_response_s(ld->mass_kg));
		break;
	case BC_TEST_R13_TYPE1: {
		double cap = 0, ivl = 0, p = in->hot_pressure_pa;
		int n = 0;
		bool ver;

		bc_r13_type1_row(in->category, &cap, &ivl, &n, &ver);
		snprintf(buf, len, "%d x %.0f-%.0f km/h /%.0f s, 3 m/s^2 held; hot stop %.0f km/h at %s", n,
			 fmin(0.8 * in->max_speed_mps, cap) * 3.6, fmin(0.8 * in->max_speed_mps, cap) * 1.8, ivl,
			 in->hot_stop_mps * 3.6, isfinite(p) ? "P given" : "that P");
		break;
	}
	case BC_TEST_FMVSS121:
		snprintf(buf, len, "%.0f mph, mu %.2f, supply pressure, no wheel lock; %s", in->speed_mps * 3600 / BC_MILE_M,
			 in->mu, (int)t->a == 0 ? "tractor at GVWR with the S6.1.10 control trailer (unbraked, 4,500 lb "
						  "axle at 258 in)" : "tractor alone");
		break;
	}
}

/* A test row's first columns: the test, its clause, load, role, condition
 * and what it measures. */
static struct bc_onode *test_row(struct bc_cli *c, struct bc_onode *arr, const struct bc_std_test *t,
				 const struct bc_check_in *in, const struct bc_load *ld, const char *quantity)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *row = bc_out_row(d, arr);
	char cond[200];

	condition_text(t, in, ld, cond, sizeof cond);
	bc_out_str(d, row, "name", "test", t->name);
	bc_out_str(d, row, "clause", "clause", t->clause);
	bc_out_str(d, row, "load", "load", ld->name);
	bc_out_str(d, row, "role", "role", role_name(t->role));
	bc_out_str(d, row, "condition", "condition", cond);
	bc_out_str(d, row, "quantity", "of", quantity);
	return row;
}

/* A stop test's application (SPEC 4.13), JSON only: the test table keeps its
 * columns. */
static void put_axles(struct bc_cli *c, struct bc_onode *row, const struct bc_check_result *res)
{
	struct bc_doc *d = &c->doc;

	bc_out_num(d, row, "application_pressure", "application pressure", BC_Q_PRESSURE, 1, res->pressure_pa);
	bc_out_json_only(row);
	if (isfinite(res->p_max)) {
		bc_out_num(d, row, "pressure_limit", "pressure limit", BC_Q_PRESSURE, 1, res->p_max);
		bc_out_json_only(row);
	}
	bc_out_str(d, row, "limiting_axle", "limiting axle", res->capped ? NULL : c->vdoc.v.axle[res->locks_first].name);
	bc_out_json_only(row);
	bc_cli_axle_rows(c, row, "axles", res->axle_pressure_pa, res->by, NULL, NULL);
	bc_out_json_only(row);
}

/* The Type-I run and its hot stop (SPEC 4.16), JSON only. */
static void put_type1(struct bc_cli *c, struct bc_onode *row, const struct bc_r13_type1_out *t, double hot_v)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *o = bc_out_obj(d, row, "type1", "Type-I"), *h, *arr;
	int j;

	bc_out_json_only(row);
	bc_out_num(d, o, "initial_speed", "v1", BC_Q_SPEED, 1, t->v1);
	bc_out_num(d, o, "final_speed", "v2", BC_Q_SPEED, 1, t->v2);
	bc_out_num(d, o, "interval", "interval", BC_Q_TIME, 0, t->interval_s);
	bc_out_num(d, o, "applications", "applications", BC_Q_COUNT, 0, t->n);
	bc_out_num(d, o, "pressure", "held pressure", BC_Q_PRESSURE, 1, t->pressure);
	bc_out_num(d, o, "last_duration", "last application", BC_Q_TIME, 3, t->last.duration);
	h = bc_out_obj(d, row, "hot_stop", "hot stop");
	bc_out_json_only(row);
	bc_out_num(d, h, "initial_speed", "from", BC_Q_SPEED, 1, hot_v);
	bc_out_num(d, h, "pressure", "pressure", BC_Q_PRESSURE, 1, t->hot.pressure);
	bc_out_num(d, h, "distance", "distance", BC_Q_LENGTH, 2, t->hot.distance);
	bc_out_num(d, h, "mfdd", "MFDD", BC_Q_ACCEL, 3, t->hot.mfdd);
	bc_out_num(d, h, "distance_cold", "cold distance", BC_Q_LENGTH, 2, t->cold.distance);
	bc_out_num(d, h, "mfdd_cold", "cold MFDD", BC_Q_ACCEL, 3, t->cold.mfdd);
	bc_out_num(d, h, "mfdd_ratio", "ratio", BC_Q_NONE, 4, t->hot.mfdd / t->cold.mfdd);
	arr = bc_out_arr(d, h, "axles", "axles");
	for (j = 0; j < c->vdoc.v.naxles; j++) {
		struct bc_onode *r;

		if (!c->vdoc.v.thermal[j].present)
			continue;
		r = bc_out_row(d, arr);
		bc_out_str(d, r, "name", "axle", c->vdoc.v.axle[j].name);
		bc_out_num(d, r, "temperature_start", "T start", BC_Q_TEMP, 1, t->hot.temp_start_k[j]);
		bc_out_num(d, r, "temperature_end", "T end", BC_Q_TEMP, 1, t->hot.temp_end_k[j]);
	}
}

/* The partial-failure tests need the pedal path: without hydraulics each is a
 * row that says so (the standard's triangles still judge). */
static bool partial_ok(struct bc_cli *c, const struct bc_std_test *t, const struct bc_check_in *in,
		       const struct bc_load *ld, struct bc_onode *arr)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	const char *why = !v->hyd.present ? "needs hydraulics (pedal ratio and master cylinder) for the 150 lb pedal limit"
			  : v->hyd.booster.present && isnan(v->hyd.booster.ratio) ? "needs hydraulics.booster.ratio"
			  : NULL;
	struct bc_doc *d = &c->doc;
	struct bc_onode *row;

	if (!why)
		return true;
	row = test_row(c, arr, t, in, ld, "n/a");
	bc_out_num(d, row, "limit", "limit", BC_Q_NONE, 3, BC_FMVSS105_PARTIAL_DECEL_MPS2);
	bc_out_num(d, row, "value", "predicted", BC_Q_NONE, 3, BC_NAN);
	bc_out_num(d, row, "margin", "margin", BC_Q_NONE, 4, BC_NAN);
	bc_out_bool(d, row, "pass", "pass", true);
	bc_out_bool(d, row, "applicable", "applicable", false);
	bc_out_json_only(row);
	bc_out_str(d, row, "reason", "reason", why);
	bc_out_json_only(row);
	return false;
}

/* Run one standard into obj; returns 1 when a test fails, 0 when all pass or
 * it does not apply, -1 on error. */
static int run_standard(struct bc_cli *c, const struct bc_standard *s, const struct check_args *a,
			struct bc_onode *obj)
{
	struct bc_doc *d = &c->doc;
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_check_in in;
	struct bc_onode *arr, *row;
	char why[256];
	const char *na;
	bool all = true, type1 = s->tests[0].kind == BC_TEST_R13_TYPE1;
	size_t i, k, laden = 0;
	struct bc_th_opts th;
	enum bc_limited_by by;

	memset(&in, 0, sizeof in);
	/* options, else the file's review: conditions, else the standard's */
	in.speed_mps = BC_SEEN(a, O_SPEED) ? a->speed
		       : c->vdoc.review_has_speed ? c->vdoc.review_speed_mps : s->default_speed_mps;
	in.mu = BC_SEEN(a, O_MU) ? a->mu : s->default_mu;
	in.grade = BC_SEEN(a, O_GRADE) ? a->grade : c->vdoc.review_has_grade ? c->vdoc.review_grade : 0;
	in.pedal_max_n = BC_SEEN(a, O_PEDAL) ? a->pedal : 500;
	in.category = BC_SEEN(a, O_CATEGORY) ? a->category : v->category;
	bc_out_str(d, obj, "standard", "Standard", s->name);
	bc_out_str(d, obj, "title", "Checks", s->title);
	bc_out_str(d, obj, "source", "Source", s->source);
	na = not_applicable(c, s, &in, why, sizeof why);
	bc_out_bool(d, obj, "applicable", "Applicable", na == NULL);
	if (na) {
		bc_out_str(d, obj, "reason", "Reason", na);
		bc_out_bool(d, obj, "pass", "Pass", true);
		return 0;
	}
	if (s->needs_hydraulics && !v->hyd.present)
		return bc_cli_needs(c, "check", "hydraulics"), -1;
	if (s->needs_hydraulics && v->hyd.booster.present && isnan(v->hyd.booster.ratio))
		return bc_cli_needs(c, "check", "hydraulics.booster.ratio"), -1;
	if (s->needs_speed && !BC_SEEN(a, O_SPEED) && !c->vdoc.review_has_speed) {
		bc_err_set(&c->e, "check --standard %s needs --speed (and --grade on a slope), or review: {speed: ..} "
			   "in the file", s->name);
		return -1;
	}
	if (type1) {
		/* SPEC 4.16: the thermal keys, the category's row, the hot stop */
		bc_out_str(d, obj, "category", "Category", bc_category_name(in.category));
		bc_out_json_only(obj); /* the standards' table keeps its columns */
		if (!bc_vehicle_has_thermal(v)) {
			bc_err_set(&c->e, "check --standard ece-r13-type1 needs the brakes' thermal keys: "
				   "thermal.rotor.mass and thermal.rotor.specific_heat on every braked axle");
			return -1;
		}
		if (in.category == BC_CAT_NONE) {
			bc_err_set(&c->e, "check --standard ece-r13-type1 needs the vehicle's category: --category M2..N3 "
				   "or 'category:' in the file");
			return -1;
		}
		in.max_speed_mps = BC_SEEN(a, O_MAXSPEED) ? a->max_speed : v->max_speed_mps;
		if (!(in.max_speed_mps > 0)) {
			bc_err_set(&c->e, "check --standard ece-r13-type1 needs the maximum speed: --max-speed or "
				   "'max_speed:' in the file");
			return -1;
		}
		if (!BC_SEEN(a, O_HOT_STOP)) {
			bc_err_set(&c->e, "check --standard ece-r13-type1 needs --hot-stop V: the Type-0 speed of each "
				   "category (R13 Annex 4 2.1.1) is not yet transcribed");
			return -1;
		}
		in.hot_stop_mps = a->hot_stop;
		in.hot_pressure_pa = BC_NAN;
		if (BC_SEEN(a, O_HOT_P)) {
			in.hot_pressure_pa = a->hot_value;
		} else if (BC_SEEN(a, O_HOT_PEDAL) &&
			   bc_cli_pedal_pressure(c, "check --hot-pedal-force", "--hot-pedal-force", a->hot_value,
						 &in.hot_pressure_pa)) {
			return -1;
		}
		bc_th_opts_default(&th, v, c->load); /* (the laden load is set per test) */
		if (bc_cli_pressure_limit(c, "check --standard ece-r13-type1", 0, &th.p_max_pa, &by))
			return -1;
		if (isfinite(in.hot_pressure_pa) &&
		    bc_cli_check_over_limit(c, BC_SEEN(a, O_HOT_P) ? "--hot-pressure" : "--hot-pedal-force",
					    in.hot_pressure_pa, th.p_max_pa, by, BC_SEEN(a, O_OVER_LIMIT)))
			return -1;
		in.thermal = &th;
		/* the laden load: the gvwr role's, else the heaviest, unless --load */
		laden = c->load_idx;
		if (!c->load_name) {
			laden = 0;
			for (k = 0; k < v->nloads; k++)
				if (v->loads[k].role == BC_ROLE_GVWR || (v->loads[laden].role != BC_ROLE_GVWR &&
									 v->loads[k].mass_kg > v->loads[laden].mass_kg))
					laden = k;
		}
	}
	arr = bc_out_arr(d, obj, "tests", "Tests");
	for (i = 0; i < s->ntests; i++) {
		const struct bc_std_test *t = &s->tests[i];

		for (k = 0; k < v->nloads; k++) {
			const struct bc_load *ld = &v->loads[k];
			struct bc_check_result res;
			enum bc_status st;
			bool adhesion = t->kind == BC_TEST_R13_M1_ORDER || t->kind == BC_TEST_R13_KLINE ||
					t->kind == BC_TEST_R13_N1_ORDER;

			if (t->role == BC_ROLE_GVWR && k != in.roles.gvwr)
				continue;
			if (type1 && k != laden)
				continue;
			if (t->role == BC_ROLE_LIGHT && k != in.roles.light)
				continue;
			if (t->kind == BC_TEST_PARTIAL && !partial_ok(c, t, &in, ld, arr))
				continue;
			st = bc_std_eval(v, ld, t, &in, &res);
			if (st != BC_OK) {
				bc_err_set(&c->e, "check %s: %s at load '%s': %s", s->name, t->name, ld->name,
					   bc_status_str(st));
				return -1;
			}
			row = test_row(c, arr, t, &in, ld,
				       adhesion ? "adhesion slack" : t->kind == BC_TEST_TRIANGLE ? "z"
				       : t->kind == BC_TEST_PARTIAL ? "mean decel [m/s^2]"
				       : type1 ? "hot MFDD [m/s^2]" : "distance [m]");
			bc_out_num(d, row, "limit", "limit", BC_Q_NONE, 3, res.limit);
			bc_out_num(d, row, "value", "predicted", BC_Q_NONE, 3, res.value);
			bc_out_num(d, row, "margin", "margin", BC_Q_NONE, 4, res.margin);
			bc_out_bool(d, row, "pass", "pass", res.pass);
			if (adhesion)
				bc_out_num(d, row, "first_failing_z", "first failing z", BC_Q_NONE, 4, res.first_failing_z);
			if (res.has_axles)
				put_axles(c, row, &res);
			if (type1)
				put_type1(c, row, &res.type1, in.hot_stop_mps);
			all = all && res.pass;
		}
	}
	bc_out_bool(d, obj, "pass", "Pass", all);
	return all ? 0 : 1;
}

int cmd_check(struct bc_cli *c, int argc, char **argv)
{
	struct check_args a;
	const struct bc_standard *std[16];
	size_t nstd = 0, i;
	int rc, worst = 0;

	memset(&a, 0, sizeof a);
	/* --list needs no vehicle */
	for (i = 1; i < (size_t)argc; i++)
		if (strcmp(argv[i], "--list") == 0)
			c->vehicle_optional = true;
	if (bc_cli_parse(c, argc, argv, bc_check_optset.defs, bc_check_optset.n, check_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_LIST)) {
		c->doc.main_table = "standards";
		list_standards(c);
		return BC_EXIT_OK;
	}
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "check --wet-road"))
		return BC_EXIT_USAGE;
	if (a.standard) {
		std[nstd] = find_standard(a.standard);
		if (!std[nstd])
			return unknown_standard(c, a.standard), BC_EXIT_USAGE;
		nstd++;
	} else {
		for (i = 0; i < c->vdoc.nreview && nstd < 16; i++) {
			std[nstd] = find_standard(c->vdoc.review[i].name);
			if (!std[nstd]) {
				bc_err_at(&c->e, &c->vdoc.review[i].pos, "review: unknown standard '%.60s' (see brakecalc "
					  "check --list)", c->vdoc.review[i].name);
				return BC_EXIT_USAGE;
			}
			nstd++;
		}
		if (nstd == 0) {
			bc_err_set(&c->e, "check: give --standard NAME (see --list), or review: {standards: [...]} in %s",
				   c->vehicle_path);
			return BC_EXIT_USAGE;
		}
	}
	c->doc.main_table = nstd == 1 ? "tests" : "standards.tests";
	if (nstd == 1) {
		rc = run_standard(c, std[0], &a, &c->doc.root);
		return rc < 0 ? BC_EXIT_USAGE : rc ? BC_EXIT_FAIL : BC_EXIT_OK;
	}
	{
		struct bc_onode *arr = bc_out_arr(&c->doc, &c->doc.root, "standards", "Standards");
		bool all = true;

		for (i = 0; i < nstd; i++) {
			rc = run_standard(c, std[i], &a, bc_out_row(&c->doc, arr));
			if (rc < 0)
				return BC_EXIT_USAGE;
			if (rc)
				all = false;
			worst = rc > worst ? rc : worst;
		}
		bc_out_bool(&c->doc, &c->doc.root, "pass", "Pass", all);
	}
	return worst ? BC_EXIT_FAIL : BC_EXIT_OK;
}
