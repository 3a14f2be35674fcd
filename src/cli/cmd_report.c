/* brakecalc report (SPEC 4.18): one self-contained HTML5 design-review
 * document from the same document trees as the other outputs. Each part is
 * one subcommand run in this process (bc_run) whose JSON document the report
 * holds as it is; the HTML shows its tables and inlines its diagrams. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "html.h"
#include "sha256.h"

enum { O_STANDARD = 1, O_SPEEDS, O_MU, O_NOMC };

static const struct bc_optdef report_opts[] = {
	{ "standard", 1, O_STANDARD },	{ "speeds", 1, O_SPEEDS }, { "mu", 1, O_MU },
	{ "no-monte-carlo", 0, O_NOMC }, { "monte-carlo", 1, BC_O_MC }, { "seed", 1, BC_O_SEED },
	{ "jobs", 1, BC_O_JOBS },
};

const struct bc_optset bc_report_optset = BC_OPTSET(report_opts);

#define R_ARGS 48
#define R_LIST 16
#define R_POOL 16384
#define R_MC_DEFAULT "100000"

enum { S_SUMMARY, S_DISTRIBUTION, S_EFFICIENCY, S_VALVE, S_BOOSTER, S_STOPPING, S_COMPLIANCE, S_MC,
       S_AIR, S_THERMAL, S_BIAS, S_SOURCES, S_N };

static const struct {
	const char *id, *title;
} sections[S_N] = {
	{ "summary", "Summary" },	  { "distribution", "Brake-force distribution" },
	{ "efficiency", "Braking efficiency" }, { "valve", "Proportioning valve" },
	{ "booster", "Booster" },	  { "stopping", "Stopping" },
	{ "compliance", "Compliance" },	  { "monte-carlo", "Tolerances (Monte Carlo)" },
	/* SPEC 4.18: other features add sections when the file has their keys */
	{ "air", "Air system (SPEC 4.13)" },	  { "thermal", "Brake temperatures and fade (SPEC 4.16)" },
	{ "bias", "Dynamic bias with speed (SPEC 4.17)" },
	{ "sources", "Sources" },
};


struct rpart {
	int section, index;
	char id[32];
	char title[192];
	const char *argv[R_ARGS]; /* the command: the argument vector after brakecalc */
	int argc;
	const char *kind;         /* a diagram's --kind, else NULL */
	bool verdict;             /* proportion and check: data-pass */
	bool mc;                  /* a Monte Carlo run: -j goes to it */
	bool own;                 /* source-list: made by the report (command null) */
	int exit_status;
	bool applicable;
	char reason[512];
	struct bc_capture cap;
	char *out;                /* its stdout (a diagram's SVG) */
	size_t out_len;
	const char *stop_load, *stop_mu, *stop_speed;
};

struct rstate {
	struct bc_cli *c;
	struct rpart *part[512];
	size_t np;
	char pool[R_POOL];
	size_t used;
	unsigned seen;
	struct bc_mc_opts mc;
	const char *mc_n, *seed, *jobs, *std_arg, *speeds_arg, *mu_arg;
	const char *std[R_LIST], *speed[R_LIST], *mu[R_LIST];
	size_t nstd, nspeed, nmu;
	bool no_mc;
	struct bc_doc own; /* source-list's result */
	char sha[65];
	int pass;          /* -1 none applies, 0 a verdict part fails, 1 all pass */
};

static const char *keep(struct rstate *r, const char *s, size_t n)
{
	char *p;

	if (r->used + n + 1 > sizeof r->pool)
		return NULL;
	p = r->pool + r->used;
	memcpy(p, s, n);
	p[n] = '\0';
	r->used += n + 1;
	return p;
}

/* s without its spaces ("100 km/h" is the argument 100km/h), in the pool. */
static const char *nospace(struct rstate *r, const char *s)
{
	char b[128];
	size_t o = 0;

	for (; s && *s && o + 1 < sizeof b; s++)
		if (*s != ' ' && *s != '\t')
			b[o++] = *s;
	return keep(r, b, o);
}

/* A comma-separated list into items (copies in the pool). */
static int split(struct bc_cli *c, struct rstate *r, const char *opt, const char *arg, const char **items, size_t *n)
{
	const char *s = arg, *e;

	*n = 0;
	for (;;) {
		e = strchr(s, ',');
		if (!e)
			e = s + strlen(s);
		if (e == s || *n >= R_LIST || !(items[*n] = keep(r, s, (size_t)(e - s)))) {
			bc_err_set(&c->e, "%s: give 1 to %d comma-separated values (got '%.60s')", opt, R_LIST, arg);
			return -1;
		}
		(*n)++;
		if (!*e)
			return 0;
		s = e + 1;
	}
}

static int report_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct rstate *r = state;
	int rc = bc_cli_mc_opt(c, &r->mc, id, opt, arg);

	if (rc <= 0) {
		if (rc == 0 && id == BC_O_MC)
			r->mc_n = arg;
		else if (rc == 0 && id == BC_O_SEED)
			r->seed = arg;
		else if (rc == 0 && id == BC_O_JOBS)
			r->jobs = arg;
		return rc;
	}
	switch (id) {
	case O_STANDARD: r->std_arg = arg; return split(c, r, opt, arg, r->std, &r->nstd);
	case O_SPEEDS: {
		size_t i;
		double v;

		r->speeds_arg = arg;
		if (split(c, r, opt, arg, r->speed, &r->nspeed))
			return -1;
		for (i = 0; i < r->nspeed; i++) {
			r->speed[i] = nospace(r, r->speed[i]); /* "20 mph" is the argument 20mph */
			if (!r->speed[i]) {
				bc_err_set(&c->e, "%s: too long", opt);
				return -1;
			}
			if (bc_cli_qty(c, opt, r->speed[i], BC_DIM_SPEED, 0, &v))
				return -1;
			if (!(v > 0)) {
				bc_err_set(&c->e, "%s: a speed must be > 0 (got '%.40s')", opt, r->speed[i]);
				return -1;
			}
		}
		return 0;
	}
	case O_MU: {
		double mu[R_LIST];
		size_t n = 0;

		r->mu_arg = arg;
		if (bc_cli_mu_list(c, arg, mu, R_LIST, &n))
			return -1;
		return split(c, r, opt, arg, r->mu, &r->nmu);
	}
	case O_NOMC: r->no_mc = true; return 0;
	default: return 0;
	}
}

/* A new part of section s: its title and its command (NULL-terminated). */
static struct rpart *add_part(struct rstate *r, int s, const char *title, ...)
{
	struct rpart *p;
	va_list ap;
	const char *a;
	size_t i, k;

	if (r->np >= sizeof r->part / sizeof r->part[0] || !(p = calloc(1, sizeof *p)))
		return NULL;
	r->part[r->np++] = p;
	p->section = s;
	for (i = 0, k = 0; i + 1 < r->np; i++)
		k += r->part[i]->section == s;
	p->index = (int)k;
	snprintf(p->id, sizeof p->id, "%s-%d", sections[s].id, p->index + 1);
	snprintf(p->title, sizeof p->title, "%s", title);
	va_start(ap, title);
	while ((a = va_arg(ap, const char *)) != NULL && p->argc < R_ARGS - 1)
		p->argv[p->argc++] = a;
	va_end(ap);
	return p;
}

static void add_arg(struct rpart *p, const char *a)
{
	if (p && a && p->argc < R_ARGS - 1)
		p->argv[p->argc++] = a;
}

/* The report's -u, --set and --load go to every part; --load only to a part
 * without one of its own. */
static void add_globals(struct rstate *r, struct rpart *p, bool has_load)
{
	struct bc_cli *c = r->c;
	size_t i;

	if (!p)
		return;
	add_arg(p, "-u");
	add_arg(p, c->units == BC_UNITS_US ? "us" : "si");
	for (i = 0; i < c->nsets; i++) {
		add_arg(p, "--set");
		add_arg(p, c->sets[i]);
	}
	if (c->load_name && !has_load) {
		add_arg(p, "--load");
		add_arg(p, c->load_name);
	}
}

static void add_mc(struct rstate *r, struct rpart *p)
{
	if (!p)
		return;
	p->mc = true;
	add_arg(p, "--monte-carlo");
	add_arg(p, r->mc_n ? r->mc_n : R_MC_DEFAULT);
	if (r->seed) {
		add_arg(p, "--seed");
		add_arg(p, r->seed);
	}
}

/* The first line of a part's stderr, without "brakecalc: ". */
static void reason_of(char *dst, size_t len, const char *err)
{
	const char *s = err ? err : "", *e;

	if (strncmp(s, "brakecalc: ", 11) == 0)
		s += 11;
	e = strchr(s, '\n');
	snprintf(dst, len, "%.*s", (int)(e ? (size_t)(e - s) : strlen(s)), s);
}

static void run_part(struct rstate *r, struct rpart *p)
{
	const char *argv[R_ARGS + 8];
	char *eb = NULL;
	size_t el = 0;
	int n = 0, i;
	FILE *out, *err;

	argv[n++] = "brakecalc";
	for (i = 0; i < p->argc; i++)
		argv[n++] = p->argv[i];
	if (!p->kind) {
		argv[n++] = "-f";
		argv[n++] = "json";
	}
	if (p->mc && r->jobs) {
		argv[n++] = "-j";
		argv[n++] = r->jobs;
	}
	argv[n] = NULL;
	out = open_memstream(&p->out, &p->out_len);
	err = open_memstream(&eb, &el);
	if (!out || !err) {
		if (out)
			fclose(out);
		if (err)
			fclose(err);
		p->exit_status = BC_EXIT_USAGE;
		snprintf(p->reason, sizeof p->reason, "out of memory");
		return;
	}
	p->exit_status = bc_run(n, (char **)argv, out, err, &p->cap); /* bc_run reads argv only */
	fclose(out);
	fclose(err);
	p->applicable = p->exit_status != BC_EXIT_USAGE;
	if (!p->applicable) {
		reason_of(p->reason, sizeof p->reason, eb);
		bc_capture_free(&p->cap);
	} else if (el) {
		fputs(eb, r->c->err); /* the parts' warnings */
	}
	free(eb);
}

/* Is a check part's standard not applicable to this vehicle? */
static bool check_na(const struct rpart *p)
{
	const struct bc_onode *n;

	if (!p->applicable)
		return true;
	for (n = p->cap.doc.root.child; n; n = n->next)
		if (n->key && strcmp(n->key, "applicable") == 0 && n->t == BC_O_BOOL)
			return !n->b;
	return false;
}

/* A verdict part's data-pass: true, false or n/a. */
static const char *verdict_of(const struct rpart *p)
{
	if (!p->applicable || (strcmp(p->argv[0], "check") == 0 && check_na(p)))
		return "n/a";
	return p->exit_status == BC_EXIT_FAIL ? "false" : "true";
}

static int plan(struct rstate *r)
{
	struct bc_cli *c = r->c;
	const struct bc_vehicle_doc *vd = &c->vdoc;
	const char *veh = c->vehicle_path, *mu_list;
	const char *loads[BC_MAX_LOADS];
	char title[192];
	size_t nl = 0, i, j, k;
	struct rpart *p;

	if (c->load_name) {
		loads[nl++] = c->load->name;
	} else {
		for (i = 0; i < vd->v.nloads; i++)
			loads[nl++] = vd->v.loads[i].name;
	}
	mu_list = r->mu_arg ? r->mu_arg : "0.3,0.81";
	if (!r->mu_arg)
		split(c, r, "--mu", mu_list, r->mu, &r->nmu);
	/* the stop speeds: --speeds, review.stop_speeds (as written, without spaces), or the -u system's */
	if (!r->speeds_arg) {
		static const char *const si[] = { "30km/h", "50km/h", "80km/h", "100km/h", "120km/h" };
		static const char *const us[] = { "20mph", "30mph", "45mph", "60mph", "70mph" };

		if (vd->nstop_speeds) {
			for (i = 0; i < vd->nstop_speeds && i < R_LIST; i++)
				r->speed[i] = nospace(r, vd->review_stop_speed_text[i]);
			r->nspeed = i;
		} else {
			for (i = 0; i < 5; i++)
				r->speed[i] = c->units == BC_UNITS_US ? us[i] : si[i];
			r->nspeed = 5;
		}
	}
	if (!r->std_arg)
		for (i = 0; i < vd->nreview && i < R_LIST; i++)
			r->std[r->nstd++] = vd->review[i].name;

	p = add_part(r, S_SUMMARY, "The resolved vehicle", "show", veh, NULL);
	add_globals(r, p, false);

	p = add_part(r, S_DISTRIBUTION, "Ideal distribution and lockup lines, every load", "ideal", veh, "--all-loads",
		     "--mu", mu_list, NULL);
	add_globals(r, p, false);
	p = add_part(r, S_DISTRIBUTION, "Brake force diagram", "diagram", veh, "--kind", "force", "--mu", mu_list, NULL);
	if (p)
		p->kind = "force";
	add_globals(r, p, false);
	p = add_part(r, S_DISTRIBUTION, "Adhesion utilisation", "diagram", veh, "--kind", "adhesion", NULL);
	if (p)
		p->kind = "adhesion";
	add_globals(r, p, false);

	for (i = 0; i < nl; i++) {
		snprintf(title, sizeof title, "Efficiency against application pressure, %s", loads[i]);
		p = add_part(r, S_EFFICIENCY, title, "efficiency", veh, "--load", loads[i], NULL);
		add_globals(r, p, true);
		snprintf(title, sizeof title, "Efficiency against friction, %s", loads[i]);
		p = add_part(r, S_EFFICIENCY, title, "efficiency", veh, "--vs-mu", "--load", loads[i], NULL);
		add_globals(r, p, true);
	}
	p = add_part(r, S_EFFICIENCY, "Braking efficiency diagram", "diagram", veh, "--kind", "efficiency", NULL);
	if (p)
		p->kind = "efficiency";
	add_globals(r, p, false);

	p = add_part(r, S_VALVE, "The installed valve against the requirements", "proportion", veh, NULL);
	if (p)
		p->verdict = true;
	add_globals(r, p, false);
	p = add_part(r, S_VALVE, "The valve that meets the requirements best (NLopt)", "proportion", veh, "--optimize",
		     NULL);
	if (p)
		p->verdict = true;
	add_globals(r, p, false);

	p = add_part(r, S_BOOSTER, "Booster, pedal force and line pressure", "booster", veh, NULL);
	if (p && vd->review_has_booster && !(vd->v.hyd.present && vd->v.hyd.booster.present &&
					    isfinite(vd->v.hyd.booster.ratio))) {
		add_arg(p, "--target-decel");
		add_arg(p, nospace(r, vd->review_booster_decel_text));
		add_arg(p, "--pedal-force");
		add_arg(p, nospace(r, vd->review_booster_pedal_text));
	}
	add_globals(r, p, false);

	for (i = 0; i < nl; i++)
		for (j = 0; j < r->nmu; j++)
			for (k = 0; k < r->nspeed; k++) {
				snprintf(title, sizeof title, "Stop, %s, mu %s, %s", loads[i], r->mu[j], r->speed[k]);
				p = add_part(r, S_STOPPING, title, "stop", veh, "--load", loads[i], "--mu", r->mu[j],
					     "--speed", r->speed[k], NULL);
				add_globals(r, p, true);
				if (p) {
					p->stop_load = loads[i];
					p->stop_mu = r->mu[j];
					p->stop_speed = r->speed[k];
				}
			}

	for (i = 0; i < r->nstd; i++) {
		snprintf(title, sizeof title, "%s", r->std[i]);
		p = add_part(r, S_COMPLIANCE, title, "check", veh, "--standard", r->std[i], NULL);
		if (p)
			p->verdict = true;
		add_globals(r, p, false);
	}

	if (vd->tols.n > 0 && !r->no_mc) {
		p = add_part(r, S_MC, "Efficiency against friction over the tolerances", "efficiency", veh, "--vs-mu", NULL);
		add_mc(r, p);
		add_globals(r, p, false);
		p = add_part(r, S_MC, "The requirements' margins over the tolerances", "proportion", veh, NULL);
		add_mc(r, p);
		add_globals(r, p, false);
		if (vd->risk_road_mu) {
			p = add_part(r, S_MC, "Lockups a year (Gillespie Fig 3.16)", "efficiency", veh, "--lockup-risk", NULL);
			add_mc(r, p);
			add_globals(r, p, false);
		}
	}
	if (vd->v.air.present) {
		p = add_part(r, S_AIR, "Air consumption and reserves (FMVSS 121)", "air", veh, NULL);
		add_globals(r, p, false);
	}
	for (i = 0; i < (size_t)vd->v.naxles && !vd->v.thermal[i].present; i++)
		;
	if (i < (size_t)vd->v.naxles) {
		p = add_part(r, S_THERMAL, "ECE R13 Type-I fade test", "thermal", veh, "--preset", "ece-r13-type1", NULL);
		add_globals(r, p, false);
		p = add_part(r, S_THERMAL, "ECE R13 Type-II downhill test", "thermal", veh, "--preset", "ece-r13-type2", NULL);
		add_globals(r, p, false);
	}
	if (vd->has_aero || (vd->v.hyd.present && vd->v.hyd.bar.present)) {
		p = add_part(r, S_BIAS, "The ideal point against speed", "bias", veh, NULL);
		add_globals(r, p, false);
	}
	p = add_part(r, S_SOURCES, "Sources, references and the report's command", NULL);
	if (p) {
		p->own = true;
		snprintf(p->id, sizeof p->id, "source-list");
	}
	return r->np ? 0 : -1;
}

static const char *mc_reason(const struct rstate *r)
{
	if (r->no_mc)
		return "--no-monte-carlo was given";
	return "the vehicle file has no tolerances: map (its key paths and spreads)";
}

/* source-list's result: the file's sources and leading comment, the models'
 * and standards' references, the generator and the report's command. */
static void own_result(struct rstate *r, const char **argv, int argc)
{
	struct bc_doc *d = &r->own;
	const struct bc_vehicle_doc *vd = &r->c->vdoc;
	struct bc_onode *a, *row;
	size_t i, n;
	int k;
	const struct bc_standard *st = bc_standards(&n);

	bc_doc_init(d);
	a = bc_out_arr(d, &d->root, "source", "Sources of the vehicle file");
	for (i = 0; i < vd->nsource; i++)
		bc_out_str(d, a, NULL, NULL, vd->source[i]);
	bc_out_str(d, &d->root, "header_comment", "The file's leading comment", vd->header_comment);
	a = bc_out_arr(d, &d->root, "references", "References of the models and standards used");
	row = bc_out_row(d, a);
	bc_out_str(d, row, "name", "name", "Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3");
	bc_out_str(d, row, "used_for", "used for",
		   "axle loads and lockup lines, ideal distribution, braking efficiency, stopping, proportioning valve, "
		   "lockups a year");
	row = bc_out_row(d, a);
	bc_out_str(d, row, "name", "name", "Surrey ENG3170 brake-system design report");
	bc_out_str(d, row, "used_for", "used for",
		   "efficiency against friction, booster ratio and saturation, pedal force and travel");
	if (vd->v.air.present) {
		row = bc_out_row(d, a);
		bc_out_str(d, row, "name", "name", "Virtual Prototype and Experiment Study on Mining Truck Air Brake System");
		bc_out_str(d, row, "used_for", "used for", "air-brake response and reserves, stopping with application time");
	}
	for (k = 0; k < (int)r->nstd; k++)
		for (i = 0; i < n; i++)
			if (strcmp(st[i].name, r->std[k]) == 0) {
				char uf[96];

				row = bc_out_row(d, a);
				bc_out_str(d, row, "name", "name", st[i].source);
				snprintf(uf, sizeof uf, "compliance: %s", st[i].name);
				bc_out_str(d, row, "used_for", "used for", uf);
			}
	bc_out_str(d, &d->root, "generator", "Generator", "brakecalc " BC_VERSION);
	a = bc_out_arr(d, &d->root, "command", "The report's command");
	for (k = 0; k < argc; k++)
		bc_out_str(d, a, NULL, NULL, argv[k]);
}

/* The report's command: the options that change its content (not -o, -f, -j). */
static int report_command(struct rstate *r, const char **argv, int max)
{
	struct bc_cli *c = r->c;
	int n = 0;
	size_t i;

	argv[n++] = "report";
	argv[n++] = c->vehicle_path;
#define PUT(a, b) do { if (n + 2 <= max) { argv[n++] = (a); argv[n++] = (b); } } while (0)
	PUT("-u", c->units == BC_UNITS_US ? "us" : "si");
	for (i = 0; i < c->nsets; i++)
		PUT("--set", c->sets[i]);
	if (c->load_name)
		PUT("--load", c->load_name);
	if (r->std_arg)
		PUT("--standard", r->std_arg);
	if (r->speeds_arg)
		PUT("--speeds", r->speeds_arg);
	if (r->mu_arg)
		PUT("--mu", r->mu_arg);
	if (r->mc_n)
		PUT("--monte-carlo", r->mc_n);
	if (r->seed)
		PUT("--seed", r->seed);
#undef PUT
	if (r->no_mc && n < max)
		argv[n++] = "--no-monte-carlo";
	return n;
}

/* ---- the JSON tree ---- */

/* The sections of 4.18's list are always there; the others only with their keys. */
static bool section_shown(const struct rstate *r, int s)
{
	size_t i;

	if (s < S_AIR || s > S_BIAS)
		return true;
	for (i = 0; i < r->np; i++)
		if (r->part[i]->section == s)
			return true;
	return false;
}

static bool section_applies(const struct rstate *r, int s, const char **why)
{
	size_t i;
	const char *first = NULL;

	for (i = 0; i < r->np; i++)
		if (r->part[i]->section == s) {
			if (r->part[i]->applicable)
				return true;
			if (!first)
				first = r->part[i]->reason;
		}
	if (s == S_MC && !first)
		*why = mc_reason(r);
	else if (s == S_COMPLIANCE && !first)
		*why = "no standards: give --standard LIST or review: {standards: [...]} in the file";
	else
		*why = first ? first : "nothing to run";
	return false;
}

static void build_tree(struct rstate *r)
{
	struct bc_cli *c = r->c;
	struct bc_doc *d = &c->doc;
	struct bc_onode *rep, *secs, *sec, *parts, *po, *a;
	size_t i;
	int s, k;

	rep = bc_out_obj(d, &d->root, "report", "Report");
	bc_out_str(d, rep, "generator", "Generator", "brakecalc " BC_VERSION);
	bc_out_str(d, rep, "vehicle_file", "Vehicle file", c->vehicle_path);
	bc_out_str(d, rep, "vehicle_sha256", "SHA-256", r->sha);
	bc_out_str(d, rep, "name", "Vehicle", c->vdoc.v.name);
	bc_out_str(d, rep, "units", "Units", c->units == BC_UNITS_US ? "us" : "si");
	a = bc_out_arr(d, rep, "standards", "Standards");
	for (i = 0; i < r->nstd; i++)
		bc_out_str(d, a, NULL, NULL, r->std[i]);
	if (r->pass < 0)
		bc_out_str(d, rep, "pass", "Pass", NULL);
	else
		bc_out_bool(d, rep, "pass", "Pass", r->pass == 1);
	secs = bc_out_obj(d, &d->root, "sections", "Sections");
	for (s = 0; s < S_N; s++) {
		const char *why = NULL;
		bool ok = section_applies(r, s, &why);

		if (!section_shown(r, s))
			continue;
		sec = bc_out_obj(d, secs, sections[s].id, sections[s].title);
		bc_out_str(d, sec, "title", "Title", sections[s].title);
		bc_out_bool(d, sec, "applicable", "Applicable", ok);
		bc_out_str(d, sec, "reason", "Reason", ok ? NULL : why);
		parts = bc_out_arr(d, sec, "parts", "Parts");
		for (i = 0; i < r->np; i++) {
			struct rpart *p = r->part[i];

			if (p->section != s)
				continue;
			po = bc_out_row(d, parts);
			bc_out_str(d, po, "id", "id", p->id);
			bc_out_str(d, po, "title", "title", p->title);
			if (p->own) {
				bc_out_str(d, po, "command", "command", NULL);
			} else {
				a = bc_out_arr(d, po, "command", "command");
				for (k = 0; k < p->argc; k++)
					bc_out_str(d, a, NULL, NULL, p->argv[k]);
			}
			bc_out_num(d, po, "exit_status", "exit status", BC_Q_COUNT, 0, p->exit_status);
			bc_out_bool(d, po, "applicable", "applicable", p->applicable);
			bc_out_str(d, po, "reason", "reason", p->applicable ? NULL : p->reason);
			if (p->own)
				bc_out_graft(d, po, "result", "result", &r->own);
			else if (p->kind && p->applicable)
				bc_out_bool(d, po, "svg", "svg", true);
			else if (p->applicable)
				bc_out_graft(d, po, "result", "result", &p->cap.doc);
		}
	}
}

/* ---- HTML ---- */

static void command_code(FILE *f, const struct rpart *p)
{
	int k;

	fputs("<code class=\"command\">brakecalc", f);
	for (k = 0; k < p->argc; k++) {
		fputc(' ', f);
		bc_html_esc(f, p->argv[k]);
	}
	fputs("</code>\n", f);
}

static void html_part(FILE *f, const struct rstate *r, const struct rpart *p)
{
	char ptr[128];
	enum bc_units u = r->c->units;

	snprintf(ptr, sizeof ptr, "/sections/%s/parts/%d", sections[p->section].id, p->index);
	if (p->kind && p->applicable) {
		char desc[256];

		fprintf(f, "<figure class=\"part diagram\" id=\"%s\" data-json=\"%s\">\n", p->id, ptr);
		command_code(f, p);
		snprintf(desc, sizeof desc, "brakecalc diagram --kind %s of %s (SPEC 4.12): the data of every series "
			 "in SI units in its data-points", p->kind, r->c->vdoc.v.name ? r->c->vdoc.v.name : "the vehicle");
		if (bc_html_svg(f, p->out, p->out_len, p->id, p->kind, p->title, desc) != 0)
			fputs("<p class=\"na\">the diagram could not be read</p>\n", f);
		fputs("<figcaption>", f);
		bc_html_esc(f, p->title);
		fputs("</figcaption>\n</figure>\n", f);
		return;
	}
	fprintf(f, "<div class=\"part\" id=\"%s\" data-json=\"%s\"", p->id, ptr);
	if (p->verdict)
		fprintf(f, " data-pass=\"%s\"", verdict_of(p));
	fputs(">\n<h3>", f);
	bc_html_esc(f, p->title);
	fputs("</h3>\n", f);
	if (!p->own)
		command_code(f, p);
	if (!p->applicable) {
		fputs("<p class=\"na\">", f);
		bc_html_esc(f, p->reason);
		fputs("</p>\n</div>\n", f);
		return;
	}
	if (p->own) {
		const struct bc_vehicle_doc *vd = &r->c->vdoc;
		size_t i;
		char rp[160];

		fputs("<ul class=\"sources\">\n", f);
		for (i = 0; i < vd->nsource; i++) {
			fputs("<li>", f);
			bc_html_esc(f, vd->source[i]);
			fputs("</li>\n", f);
		}
		if (!vd->nsource)
			fputs("<li>the vehicle file names no source: (source: in the file)</li>\n", f);
		fputs("</ul>\n", f);
		if (vd->header_comment) {
			fputs("<pre class=\"comment\">", f);
			bc_html_esc(f, vd->header_comment);
			fputs("</pre>\n", f);
		}
		snprintf(rp, sizeof rp, "%s/result", ptr);
		bc_html_result(f, &r->own, &r->own.root, rp, "Generator and command", u);
		fputs("</div>\n", f);
		return;
	}
	{
		char rp[160];

		snprintf(rp, sizeof rp, "%s/result", ptr);
		bc_html_result(f, &p->cap.doc, &p->cap.doc.root, rp, p->title, u);
	}
	fputs("</div>\n", f);
}

/* The stopping section: one table, a row per stop. */
static void html_stops(FILE *f, const struct rstate *r)
{
	static const struct {
		const char *key;
		enum bc_qty q;
	} cols[] = { { "load", BC_Q_NONE },	   { "mu", BC_Q_NONE },	   { "initial_speed", BC_Q_SPEED },
		     { "distance", BC_Q_LENGTH }, { "time", BC_Q_TIME },	   { "deceleration", BC_Q_ACCEL },
		     { "z", BC_Q_Z },		   { "limiting_axle", BC_Q_NONE }, { "mfdd", BC_Q_ACCEL } };
	enum bc_units u = r->c->units;
	size_t i, k;
	double per;

	fputs("<table class=\"data\" data-json=\"/sections/stopping/parts\">\n<caption>Stops on each load, friction and "
	      "speed</caption>\n<thead><tr>",
	      f);
	for (k = 0; k < sizeof cols / sizeof cols[0]; k++) {
		const char *us = bc_qty_unit(cols[k].q, u, &per);

		fprintf(f, "<th scope=\"col\" data-key=\"result.%s\">%s", cols[k].key, cols[k].key);
		if (*us) {
			fputs(" [", f);
			bc_html_esc(f, us);
			fputc(']', f);
		}
		fputs("</th>", f);
	}
	fputs("<th scope=\"col\" data-key=\"command\">command</th></tr></thead>\n<tbody>\n", f);
	for (i = 0; i < r->np; i++) {
		const struct rpart *p = r->part[i];

		if (p->section != S_STOPPING)
			continue;
		fprintf(f, "<tr class=\"part\" id=\"%s\" data-json=\"/sections/stopping/parts/%d\">", p->id, p->index);
		for (k = 0; k < sizeof cols / sizeof cols[0]; k++)
			bc_html_cell(f, &p->cap.doc, p->applicable ? &p->cap.doc.root : NULL, cols[k].key, u);
		fputs("<td data-key=\"command\">", f);
		command_code(f, p);
		if (!p->applicable) {
			fputs("<p class=\"na\">", f);
			bc_html_esc(f, p->reason);
			fputs("</p>", f);
		}
		fputs("</td></tr>\n", f);
	}
	fputs("</tbody>\n</table>\n", f);
}

static void write_html(FILE *f, const struct rstate *r)
{
	const struct bc_cli *c = r->c;
	const char *name = c->vdoc.v.name ? c->vdoc.v.name : c->vehicle_path;
	const char *pass = r->pass < 0 ? "n/a" : r->pass ? "true" : "false";
	int s;
	size_t i;

	fputs("<!DOCTYPE html>\n<html lang=\"en\" xmlns=\"http://www.w3.org/1999/xhtml\">\n<head>\n"
	      "<meta charset=\"utf-8\"/>\n<meta name=\"generator\" content=\"brakecalc " BC_VERSION "\"/>\n"
	      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n<title>Design review: ",
	      f);
	bc_html_esc(f, name);
	fputs("</title>\n<style>\n", f);
	bc_html_style(f);
	fputs("</style>\n</head>\n<body>\n<header>\n<h1>Design review: ", f);
	bc_html_esc(f, name);
	fputs("</h1>\n<p>Vehicle file: <code>", f);
	bc_html_esc(f, c->vehicle_path);
	fprintf(f, "</code></p>\n<p>SHA-256: <code>%s</code></p>\n<p>Units: %s. Standards: ", r->sha,
		c->units == BC_UNITS_US ? "US customary" : "SI");
	for (i = 0; i < r->nstd; i++) {
		if (i)
			fputs(", ", f);
		bc_html_esc(f, r->std[i]);
	}
	if (!r->nstd)
		fputs("none", f);
	fprintf(f, ".</p>\n<p id=\"verdict\" data-pass=\"%s\">Verdict: %s</p>\n</header>\n", pass,
		r->pass < 0 ? "no requirement or standard applies"
		: r->pass ? "every requirement and standard checked is met"
			  : "a requirement or standard is not met");
	fputs("<nav aria-label=\"Contents\">\n<ul>\n", f);
	for (s = 0; s < S_N; s++)
		if (section_shown(r, s))
			fprintf(f, "<li><a href=\"#%s\">%s</a></li>\n", sections[s].id, sections[s].title);
	fputs("</ul>\n</nav>\n<main>\n", f);
	for (s = 0; s < S_N; s++) {
		const char *why = NULL;
		bool ok = section_applies(r, s, &why);

		if (!section_shown(r, s))
			continue;
		fprintf(f, "<section id=\"%s\" data-status=\"%s\">\n<h2>%s</h2>\n", sections[s].id, ok ? "ok" : "n/a",
			sections[s].title);
		if (!ok) {
			fputs("<p class=\"na\">", f);
			bc_html_esc(f, why);
			fputs("</p>\n", f);
		}
		if (s == S_STOPPING && ok) {
			html_stops(f, r);
		} else {
			for (i = 0; i < r->np; i++)
				if (r->part[i]->section == s && (ok || r->part[i]->verdict || s == S_SOURCES))
					html_part(f, r, r->part[i]);
		}
		fputs("</section>\n", f);
	}
	fputs("</main>\n</body>\n</html>\n", f);
}

static int file_sha(struct bc_cli *c, const char *path, char hex[65])
{
	FILE *f = fopen(path, "rb");
	char *buf = NULL;
	size_t len = 0, cap = 0, n;

	if (!f) {
		bc_err_set(&c->e, "%s: %s", path, strerror(errno));
		return -1;
	}
	for (;;) {
		if (len == cap) {
			char *nb = realloc(buf, cap ? 2 * cap : 65536);

			if (!nb) {
				free(buf);
				fclose(f);
				bc_err_set(&c->e, "out of memory");
				return -1;
			}
			buf = nb;
			cap = cap ? 2 * cap : 65536;
		}
		n = fread(buf + len, 1, cap - len, f);
		len += n;
		if (n == 0)
			break;
	}
	fclose(f);
	bc_sha256_hex(buf, len, hex);
	free(buf);
	return 0;
}

int cmd_report(struct bc_cli *c, int argc, char **argv)
{
	struct rstate *r = calloc(1, sizeof *r);
	const char *cmd[64];
	int ncmd, rc = BC_EXIT_OK;
	size_t i, j, n;
	const struct bc_standard *st = bc_standards(&n);

	if (!r) {
		bc_err_set(&c->e, "out of memory");
		return BC_EXIT_USAGE;
	}
	r->c = c;
	bc_cli_mc_init(&r->mc);
	if (bc_cli_parse(c, argc, argv, bc_report_optset.defs, bc_report_optset.n, report_opt, r, &r->seen))
		goto usage;
	if (r->no_mc && (r->mc_n || r->seed)) {
		bc_err_set(&c->e, "--no-monte-carlo does not go with --monte-carlo or --seed");
		goto usage;
	}
	for (i = 0; i < r->nstd; i++) {
		for (j = 0; j < n && strcmp(st[j].name, r->std[i]) != 0; j++)
			;
		if (j == n) {
			bc_err_set(&c->e, "--standard: unknown standard '%.60s' (see brakecalc check --list)", r->std[i]);
			goto usage;
		}
	}
	if (file_sha(c, c->vehicle_path, r->sha) || plan(r)) {
		if (!c->e.msg[0])
			bc_err_set(&c->e, "report: out of memory");
		goto usage;
	}
	ncmd = report_command(r, cmd, 64);
	own_result(r, cmd, ncmd);
	r->pass = -1;
	for (i = 0; i < r->np; i++) {
		struct rpart *p = r->part[i];

		if (p->own) {
			p->applicable = true;
			continue;
		}
		run_part(r, p);
		if (p->verdict) {
			const char *v = verdict_of(p);

			if (strcmp(v, "false") == 0) {
				r->pass = 0;
				rc = BC_EXIT_FAIL;
			} else if (strcmp(v, "true") == 0 && r->pass < 0) {
				r->pass = 1;
			}
		}
	}
	build_tree(r);
	if (c->fmt == BC_FMT_HTML) {
		char *buf = NULL;
		size_t len = 0;
		FILE *m = open_memstream(&buf, &len);

		if (!m) {
			bc_err_set(&c->e, "out of memory");
			rc = BC_EXIT_USAGE;
		} else {
			write_html(m, r);
			if (fclose(m) != 0) {
				bc_err_set(&c->e, "out of memory");
				rc = BC_EXIT_USAGE;
			} else if (bc_cli_write_file(c, c->output, buf, len) != 0) {
				rc = BC_EXIT_USAGE;
			}
		}
		free(buf);
		c->raw_output = true;
		/* the parts' documents back the tree: drop it before them */
		bc_doc_free(&c->doc);
	} else {
		/* JSON: the dispatcher writes c->doc, which holds the parts' nodes */
		c->keep = r;
		return rc;
	}
	bc_report_free(r);
	return rc;
usage:
	bc_report_free(r);
	return BC_EXIT_USAGE;
}

void bc_report_free(void *state)
{
	struct rstate *r = state;
	size_t i;

	if (!r)
		return;
	for (i = 0; i < r->np; i++) {
		bc_capture_free(&r->part[i]->cap);
		free(r->part[i]->out);
		free(r->part[i]);
	}
	bc_doc_free(&r->own);
	free(r);
}
