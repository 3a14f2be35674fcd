/* brakecalc diagram: SVG pictures of a distribution design (SPEC 4.12):
 * the brake-force diagram (Gillespie Figs 3.8-3.9), ECE R13 adhesion
 * utilisation, and efficiency against friction. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "svg.h"

enum { O_KIND = 1, O_OUTPUT, O_MU, O_REQS, O_CATEGORY, O_WET };

static const struct bc_optdef diagram_opts[] = {
	{ "kind", 1, O_KIND },         { "mu", 1, O_MU },
	{ "requirements", 1, O_REQS }, { "category", 1, O_CATEGORY }, { "wet-road", 0, O_WET },
};

const struct bc_optset bc_diagram_optset = BC_OPTSET(diagram_opts);

enum kind { K_FORCE, K_ADHESION, K_EFFICIENCY, K_COEFFICIENT };

#define MAX_MU 8
#define MAXPTS 512
#define W_PX 900.0
#define H_PX 620.0
#define PX0 90.0  /* plot area, pixels */
#define PX1 690.0
#define PY0 560.0 /* bottom */
#define PY1 60.0  /* top */

struct diagram_args {
	unsigned seen;
	enum kind kind;
	const char *reqs;
	double mu[MAX_MU];
	size_t nmu;
	bool n1;
};

static int parse_mu_list(struct bc_cli *c, const char *opt, const char *arg, struct diagram_args *a)
{
	char buf[64];
	const char *p = arg;

	a->nmu = 0;
	while (*p) {
		const char *comma = strchr(p, ',');
		size_t len = comma ? (size_t)(comma - p) : strlen(p);

		if (len >= sizeof buf || a->nmu >= MAX_MU) {
			bc_err_set(&c->e, "%s: at most %d values, each a number", opt, MAX_MU);
			return -1;
		}
		memcpy(buf, p, len);
		buf[len] = '\0';
		if (bc_cli_num(c, opt, buf, 0.01, 2, &a->mu[a->nmu]))
			return -1;
		a->nmu++;
		p += len + (comma ? 1 : 0);
		if (comma && !*p) {
			bc_err_set(&c->e, "%s: a value after every comma", opt);
			return -1;
		}
	}
	if (a->nmu == 0) {
		bc_err_set(&c->e, "%s: give at least one value", opt);
		return -1;
	}
	return 0;
}

static int diagram_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct diagram_args *a = state;

	switch (id) {
	case O_KIND:
		if (strcmp(arg, "force") == 0)
			a->kind = K_FORCE;
		else if (strcmp(arg, "adhesion") == 0)
			a->kind = K_ADHESION;
		else if (strcmp(arg, "efficiency") == 0)
			a->kind = K_EFFICIENCY;
		else if (strcmp(arg, "coefficient") == 0)
			a->kind = K_COEFFICIENT;
		else {
			bc_err_set(&c->e, "--kind: expected force, adhesion, efficiency or coefficient, got '%.40s'", arg);
			return -1;
		}
		return 0;
	case O_MU: return parse_mu_list(c, opt, arg, a);
	case O_REQS: a->reqs = arg; return 0;
	case O_CATEGORY:
		if (strcmp(arg, "M1") == 0)
			a->n1 = false;
		else if (strcmp(arg, "N1") == 0)
			a->n1 = true;
		else {
			bc_err_set(&c->e, "--category: expected M1 or N1, got '%.40s'", arg);
			return -1;
		}
		return 0;
	default: return 0;
	}
}

/* ---- drawing helpers ---- */

struct plot {
	FILE *f;
	struct bc_axis ax, ay;
	double xs, ys;        /* SI per display unit of each axis */
	const char *xunit, *yunit;
	int nlegend;
};

static void series_of(struct plot *p, const char *tag, const char *cls, const char *load, const char *axle, double mu,
		      double z, const double *x, const double *y, size_t n, const char *dash)
{
	struct bc_svg_series s = { .tag = tag, .cls = cls, .load = load, .mu = mu, .z = z, .x = x, .y = y, .n = n,
				   .axle = axle };

	if (dash)
		fprintf(p->f, "<g style=\"stroke-dasharray: %s\">\n", dash);
	bc_svg_series(p->f, &s, &p->ax, &p->ay);
	if (dash)
		fputs("</g>\n", p->f);
}

static void series(struct plot *p, const char *tag, const char *cls, const char *load, double mu, double z,
		   const double *x, const double *y, size_t n, const char *dash)
{
	series_of(p, tag, cls, load, NULL, mu, z, x, y, n, dash);
}

/* Grid, ticks (1-2-5, in display units), labels and title. */
static void frame(struct plot *p, const char *title, const char *xlabel, const char *ylabel, double xstep,
		  double ystep)
{
	char buf[256];
	double first, t;
	int n, i;

	bc_svg_text(p->f, W_PX / 2, 30, "title", "middle", 0, title);
	/* ticks k step as decimals (0.3, not 0.30000000000000004; SPEC 4.18) */
	n = bc_ticks(p->ax.d0 / p->xs, p->ax.d1 / p->xs, xstep, &first);
	for (i = 0; i < n; i++) {
		t = bc_decimal_multiple(xstep, lround(first / xstep) + i);
		bc_svg_line(p->f, bc_axis_px(&p->ax, t * p->xs), PY0, bc_axis_px(&p->ax, t * p->xs), PY1, "grid");
		snprintf(buf, sizeof buf, "%g", t);
		bc_svg_text(p->f, bc_axis_px(&p->ax, t * p->xs), PY0 + 18, NULL, "middle", 0, buf);
	}
	n = bc_ticks(p->ay.d0 / p->ys, p->ay.d1 / p->ys, ystep, &first);
	for (i = 0; i < n; i++) {
		t = bc_decimal_multiple(ystep, lround(first / ystep) + i);
		bc_svg_line(p->f, PX0, bc_axis_px(&p->ay, t * p->ys), PX1, bc_axis_px(&p->ay, t * p->ys), "grid");
		snprintf(buf, sizeof buf, "%g", t);
		bc_svg_text(p->f, PX0 - 6, bc_axis_px(&p->ay, t * p->ys) + 4, NULL, "end", 0, buf);
	}
	bc_svg_plot_area(p->f, &p->ax, &p->ay);
	bc_svg_text(p->f, (PX0 + PX1) / 2, PY0 + 42, NULL, "middle", 0, xlabel);
	bc_svg_text(p->f, 24, (PY0 + PY1) / 2, NULL, "middle", -90, ylabel);
}

static void legend(struct plot *p, const char *cls, const char *text)
{
	double y = PY1 + 10 + 22 * p->nlegend;
	char c[64];

	snprintf(c, sizeof c, "legend-%s", cls);
	if (strncmp(cls, "triangle", 8) == 0 || strcmp(cls, "knee") == 0)
		fprintf(p->f, "<rect class=\"%s\" x=\"%.1f\" y=\"%.1f\" width=\"26\" height=\"12\"/>\n", c, PX1 + 20, y - 6);
	else
		bc_svg_line(p->f, PX1 + 20, y, PX1 + 46, y, c);
	bc_svg_text(p->f, PX1 + 54, y + 4, NULL, "start", 0, text);
	p->nlegend++;
}

static const char *load_dash(size_t i)
{
	static const char *const d[] = { NULL, "8 4", "2 3", "12 3 2 3" };

	return d[i % 4];
}

/* One legend line per load condition, in the dash its curves use. */
static void legend_loads(struct plot *p, const struct bc_vehicle *v)
{
	char text[200];
	size_t k;

	if (v->nloads < 2)
		return;
	for (k = 0; k < v->nloads && k < 8; k++) {
		double y = PY1 + 10 + 22 * p->nlegend;
		const char *dash = load_dash(k);

		if (dash)
			fprintf(p->f, "<g style=\"stroke-dasharray: %s\">\n", dash);
		bc_svg_line(p->f, PX1 + 20, y, PX1 + 46, y, "axis");
		if (dash)
			fputs("</g>\n", p->f);
		snprintf(text, sizeof text, "load %.150s", v->loads[k].name);
		bc_svg_text(p->f, PX1 + 54, y + 4, NULL, "start", 0, text);
		p->nlegend++;
	}
}

/* ---- force diagram ---- */

/* Curves run to z = 1 (or the largest mu + 0.1), stopping before lift-off. */
static double z_end(const struct bc_load *ld, double z_top)
{
	return fmin(z_top, 0.999 * ld->a_m / ld->h_m);
}

static int requirements(struct bc_cli *c, const struct diagram_args *a, struct bc_requirement *builtin,
			const struct bc_requirement **reqs, size_t *n)
{
	struct bc_roles ro;

	*n = 0;
	if (a->reqs && strcmp(a->reqs, "fmvss105") != 0) {
		if (bc_requirements_load_file(a->reqs, &c->vdoc, &c->e))
			return -1;
		*reqs = c->vdoc.v.reqs;
		*n = c->vdoc.v.nreqs;
	} else if (!a->reqs && c->vdoc.has_requirements) {
		*reqs = c->vdoc.v.reqs;
		*n = c->vdoc.v.nreqs;
	} else if (bc_vehicle_roles(&c->vdoc.v, &ro) == BC_OK) {
		bc_fmvss105_requirements(&ro, builtin);
		*reqs = builtin;
		*n = BC_FMVSS105_NREQS;
	} else if (a->reqs) {
		bc_err_set(&c->e, "--requirements fmvss105 needs a GVWR and a lightly loaded condition "
			   "(role: gvwr, role: lightly_loaded)");
		return -1;
	}
	return 0;
}

static int force_diagram(struct bc_cli *c, const struct diagram_args *a, struct plot *p)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	const struct bc_load *sel = c->load;
	struct bc_requirement builtin[BC_FMVSS105_NREQS];
	const struct bc_requirement *reqs = NULL;
	double x[MAXPTS], y[MAXPTS], pr[BC_CURVE_MAX + 1], z_top = 1.0, xmax = 0, ymax = 0, wmax = 0, s, step, pend;
	size_t nreq, i, k, n, np = 0;
	struct bc_curve cv;
	char title[320], buf[96];
	bool any_pass = false, any_fail = false;

	if (requirements(c, a, builtin, &reqs, &nreq))
		return -1;
	for (i = 0; i < a->nmu; i++)
		z_top = fmax(z_top, a->mu[i] + 0.1);
	/* extents: ideal curves, meet points, the installed curve to z_top */
	for (k = 0; k < v->nloads; k++) {
		struct bc_ideal_point ip;

		bc_ideal_at(v, &v->loads[k], z_end(&v->loads[k], z_top), &ip);
		xmax = fmax(xmax, ip.rear_force_n);
		ymax = fmax(ymax, ip.front_force_n);
		wmax = fmax(wmax, bc_load_weight(&v->loads[k]));
	}
	if (bc_pressure_for_force(v, z_top * wmax, &pend) != BC_OK) {
		bc_err_set(&c->e, "diagram: the brakes give no force");
		return -1;
	}
	/* the installed curve bends at the push-outs and the knee: vertices at
	 * its breaks (bc_curve's), up to pend */
	bc_curve_init(v, &cv);
	for (i = 0; i < (size_t)cv.n && cv.p[i] < pend; i++)
		pr[np++] = cv.p[i];
	pr[np++] = pend;
	for (i = 1; i < np; i++) /* sort */
		for (k = i; k > 0 && pr[k - 1] > pr[k]; k--) {
			double t = pr[k];

			pr[k] = pr[k - 1];
			pr[k - 1] = t;
		}
	for (i = 0, n = 0; i < np; i++) {
		if (!(pr[i] <= pend) || (n && !(pr[i] > pr[i - 1])))
			continue;
		bc_support_forces_at(v, pr[i], &y[n], &x[n]);
		xmax = fmax(xmax, x[n]);
		ymax = fmax(ymax, y[n]);
		n++;
	}
	/* equal scales: the same newtons per pixel on both axes */
	s = fmax(xmax * 1.05 / (PX1 - PX0), ymax * 1.05 / (PY0 - PY1));
	p->ax = (struct bc_axis){ 0, s * (PX1 - PX0), PX0, PX1 };
	p->ay = (struct bc_axis){ 0, s * (PY0 - PY1), PY0, PY1 };
	step = bc_nice_step(fmax(p->ax.d1 / p->xs, p->ay.d1 / p->ys), 8);
	snprintf(title, sizeof title, "%s: brake force diagram", v->name[0] ? v->name : c->vehicle_path);
	{
		char xl[80], yl[80];

		snprintf(xl, sizeof xl, "Rear axle brake force [%s]", p->xunit);
		snprintf(yl, sizeof yl, "Front axle brake force [%s]", p->yunit);
		frame(p, title, xl, yl, step, step);
	}
	/* lines of constant deceleration, labelled in g (the selected load) */
	for (i = 1; i <= 20; i++) {
		double z = (double)i / 10, zw = z * bc_load_weight(sel), zx[2] = { zw, 0 }, zy[2] = { 0, zw };

		if (zw > p->ax.d1 && zw > p->ay.d1)
			break;
		series(p, "polyline", "z-line", sel->name, BC_NAN, z, zx, zy, 2, NULL);
		snprintf(buf, sizeof buf, "%.1f g", z);
		if (zw < p->ax.d1)
			bc_svg_text(p->f, bc_axis_px(&p->ax, zw) - 2, PY0 - 6, NULL, "end", 0, buf);
	}
	/* the installed curve, with the knee marked */
	series(p, "polyline", "installed", NULL, BC_NAN, BC_NAN, x, y, n, NULL);
	if (v->valve.present && v->valve.knee_pa < pend) {
		double kx, ky;

		bc_support_forces_at(v, v->valve.knee_pa, &ky, &kx);
		series(p, "path", "knee", NULL, BC_NAN, BC_NAN, &kx, &ky, 1, NULL);
	}
	/* the ideal distribution of every load */
	for (k = 0; k < v->nloads; k++) {
		const struct bc_load *ld = &v->loads[k];
		double ze = z_end(ld, z_top);
		struct bc_ideal_point ip;

		for (n = 0; n < MAXPTS - 1 && (double)n / 50 < ze; n++) {
			bc_ideal_at(v, ld, (double)n / 50, &ip); /* z = 0.02 n, a decimal (SPEC 4.18) */
			x[n] = ip.rear_force_n;
			y[n] = ip.front_force_n;
		}
		bc_ideal_at(v, ld, ze, &ip);
		x[n] = ip.rear_force_n;
		y[n++] = ip.front_force_n;
		series(p, "polyline", "ideal", ld->name, BC_NAN, BC_NAN, x, y, n, load_dash(k));
		bc_svg_text(p->f, bc_axis_px(&p->ax, x[n - 1]) + 4, bc_axis_px(&p->ay, y[n - 1]) - 4, NULL, "start", 0,
			    ld->name);
	}
	/* lockup lines of the selected load on each mu (Gillespie 3-27, 3-28) */
	for (i = 0; i < a->nmu; i++) {
		struct bc_lockup lk;
		double lx[2], ly[2];

		if (bc_lockup_lines(v, sel, a->mu[i], &lk) != BC_OK)
			continue;
		if (isfinite(lk.front_intercept_n)) {
			lx[0] = 0;
			ly[0] = lk.front_intercept_n;
			lx[1] = p->ax.d1;
			ly[1] = lk.front_intercept_n + lk.front_slope * p->ax.d1;
			series(p, "polyline", "lockup-front", sel->name, a->mu[i], BC_NAN, lx, ly, 2, NULL);
		}
		lx[0] = -lk.rear_intercept_n / lk.rear_slope; /* Ff = 0 */
		ly[0] = 0;
		lx[1] = fmax(0, (p->ay.d1 - lk.rear_intercept_n) / lk.rear_slope);
		ly[1] = lk.rear_intercept_n + lk.rear_slope * lx[1];
		series(p, "polyline", "lockup-rear", sel->name, a->mu[i], BC_NAN, lx, ly, 2, NULL);
		snprintf(buf, sizeof buf, "mu %.2f", a->mu[i]);
		bc_svg_text(p->f, bc_axis_px(&p->ax, lx[0]) + 4, PY0 - 20 - 14 * (double)i, NULL, "start", 0, buf);
	}
	/* performance triangles, shaded by proportion's verdict */
	for (i = 0; i < nreq; i++) {
		const struct bc_requirement *r = &reqs[i];
		const struct bc_load *ld = &v->loads[r->load];
		struct bc_lockup lk;
		struct bc_req_result rr;
		double zw = r->z * bc_load_weight(ld), tx[3], ty[3];

		if (bc_lockup_lines(v, ld, r->mu, &lk) != BC_OK || !isfinite(lk.front_intercept_n) ||
		    !(r->z < r->mu) || bc_requirement_eval(v, r, &rr) != BC_OK)
			continue;
		/* the z_req line meets the front lockup line, the ideal point
		 * at z = mu, the z_req line meets the rear lockup line */
		tx[0] = (zw - lk.front_intercept_n) / (1 + lk.front_slope);
		ty[0] = zw - tx[0];
		tx[1] = lk.meet_rear_n;
		ty[1] = lk.meet_front_n;
		tx[2] = (zw - lk.rear_intercept_n) / (1 + lk.rear_slope);
		ty[2] = zw - tx[2];
		series(p, "polygon", rr.pass ? "triangle pass" : "triangle fail", ld->name, r->mu, r->z, tx, ty, 3, NULL);
		any_pass = any_pass || rr.pass;
		any_fail = any_fail || !rr.pass;
	}
	legend(p, "ideal", "ideal distribution");
	legend(p, "installed", v->valve.present ? "installed (with valve)" : "installed");
	if (v->valve.present && v->valve.knee_pa < pend)
		legend(p, "knee", "valve knee");
	legend(p, "lockup-front", "front lockup line");
	legend(p, "lockup-rear", "rear lockup line");
	legend(p, "z-line", "constant z");
	if (any_pass)
		legend(p, "triangle-pass", "requirement met");
	if (any_fail)
		legend(p, "triangle-fail", "requirement missed");
	legend_loads(p, v);
	return 0;
}

/* ---- adhesion utilisation ---- */

static int adhesion_diagram(struct bc_cli *c, const struct diagram_args *a, struct plot *p)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_vehicle vtmp;
	struct bc_adh ad[MAXPTS]; /* 45 kB */
	double x[MAXPTS], y[MAXPTS];
	char title[320];
	size_t k, n;
	int i, j;

	p->ax = (struct bc_axis){ 0, 1.0, PX0, PX1 };
	p->ay = (struct bc_axis){ 0, 1.2, PY0, PY1 };
	snprintf(title, sizeof title, "%s: adhesion utilisation (ECE R13 %s)", v->name[0] ? v->name : c->vehicle_path,
		 a->n1 ? "N1" : "M1");
	frame(p, title, "Braking rate z [g]", "Utilised adhesion f = T/N", 0.1, 0.1);
	/* k = z */
	x[0] = y[0] = 0;
	x[1] = y[1] = 1.0;
	series(p, "polyline", "ideal", NULL, BC_NAN, BC_NAN, x, y, 2, NULL);
	/* the corridor (SPEC 4.10) */
	if (!a->n1) {
		for (n = 0; n <= 51; n++) { /* z >= 0.10 + 0.85 (k - 0.20): k = 0.2 .. 0.8 */
			x[n] = (double)(10 + n) / 100;
			y[n] = (x[n] - 0.10) / 0.85 + 0.20;
		}
		series(p, "polyline", "corridor", NULL, BC_NAN, BC_NAN, x, y, 52, NULL);
		x[0] = 0.30, y[0] = 0.35, x[1] = 0.45, y[1] = 0.50; /* inversion band: rear within z + 0.05 */
		series(p, "polyline", "corridor", NULL, BC_NAN, BC_NAN, x, y, 2, NULL);
	} else {
		x[0] = 0.15, y[0] = 0.23, x[1] = 0.50, y[1] = 0.58; /* k = z + 0.08 */
		series(p, "polyline", "corridor", NULL, BC_NAN, BC_NAN, x, y, 2, NULL);
		x[0] = 0.15, y[0] = 0.07, x[1] = 0.30, y[1] = 0.22; /* k = z - 0.08 */
		series(p, "polyline", "corridor", NULL, BC_NAN, BC_NAN, x, y, 2, NULL);
		x[0] = 0.50, y[0] = 0.58, x[1] = 0.61, y[1] = 0.80; /* z = 0.5 k + 0.21 */
		series(p, "polyline", "corridor", NULL, BC_NAN, BC_NAN, x, y, 2, NULL);
	}
	for (k = 0; k < v->nloads; k++) {
		const struct bc_load *ld = &v->loads[k];
		double ze = z_end(ld, 1.0);

		for (n = 0, i = 1; n < MAXPTS && 0.01 * i <= ze + 1e-12; i++) {
			if (bc_adhesion_at(bc_vehicle_at_load(v, ld, &vtmp), ld, 0.01 * i, &ad[n]) != BC_OK)
				break;
			x[n++] = 0.01 * i;
		}
		/* a curve per axle, classed by its support (SPEC 4.14) */
		for (j = 0; j < v->naxles; j++) {
			for (i = 0; i < (int)n; i++) {
				x[i] = ad[i].z;
				y[i] = ad[i].f[j];
			}
			series_of(p, "polyline", v->axle[j].support == BC_FRONT ? "adhesion-front" : "adhesion-rear",
				  ld->name, v->axle[j].name, BC_NAN, BC_NAN, x, y, n, load_dash(k));
		}
	}
	legend(p, "adhesion-front", "front axle");
	legend(p, "adhesion-rear", "rear axle");
	legend(p, "ideal", "k = z");
	legend(p, "corridor", a->n1 ? "R13 N1 corridor" : "R13-H limits");
	legend_loads(p, v);
	return 0;
}

/* ---- efficiency against friction ---- */

static void eff_series(struct plot *p, const char *cls, const char *load, const char *axle, const double *mu,
		       const double *e, size_t n, const char *dash)
{
	size_t i = 0, j;

	/* a gap (the axle cannot lock there) splits the curve */
	while (i < n) {
		while (i < n && isnan(e[i]))
			i++;
		for (j = i; j < n && !isnan(e[j]); j++)
			;
		if (j > i)
			series_of(p, "polyline", cls, load, axle, BC_NAN, BC_NAN, mu + i, e + i, j - i, dash);
		i = j;
	}
}

static int efficiency_diagram(struct bc_cli *c, const struct diagram_args *a, struct plot *p)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_vehicle vtmp;
	double mu[100], ea[BC_MAX_AXLES][100], ev[100];
	char title[320];
	size_t k, n;
	int j;

	(void)a;
	p->ax = (struct bc_axis){ 0, 1.0, PX0, PX1 };
	p->ay = (struct bc_axis){ 0, 1.5, PY0, PY1 };
	snprintf(title, sizeof title, "%s: braking efficiency", v->name[0] ? v->name : c->vehicle_path);
	frame(p, title, "Tyre-road friction mu", "Braking efficiency z/mu", 0.1, 0.1);
	for (k = 0; k < v->nloads; k++) {
		for (n = 0; n < 100; n++) {
			struct bc_mu_point mp;

			mu[n] = (double)(n + 1) / 100;
			ev[n] = BC_NAN;
			for (j = 0; j < v->naxles; j++)
				ea[j][n] = BC_NAN;
			/* each load its own knee (a sensing valve) */
			if (bc_efficiency_at_mu(bc_vehicle_at_load(v, &v->loads[k], &vtmp), &v->loads[k], mu[n], &mp) == BC_OK) {
				for (j = 0; j < v->naxles; j++)
					ea[j][n] = mp.efficiency_axle[j];
				ev[n] = mp.efficiency;
			}
		}
		/* a curve per axle, classed by its support (SPEC 4.14) */
		for (j = 0; j < v->naxles; j++)
			eff_series(p, v->axle[j].support == BC_FRONT ? "efficiency-front" : "efficiency-rear",
				   v->loads[k].name, v->axle[j].name, mu, ea[j], n, load_dash(k));
		eff_series(p, "efficiency-vehicle", v->loads[k].name, NULL, mu, ev, n, load_dash(k));
	}
	legend(p, "efficiency-front", "front axle");
	legend(p, "efficiency-rear", "rear axle");
	legend(p, "efficiency-vehicle", "vehicle (the smaller)");
	legend_loads(p, v);
	return 0;
}

/* ---- braking coefficient against application pressure (Gillespie Fig 3.13) ---- */

static const char *const axle_colour[8] = { "#2ca02c", "#9467bd", "#d62728", "#1f77b4",
					     "#ff7f0e", "#8c564b", "#e377c2", "#17becf" };

static int coefficient_diagram(struct bc_cli *c, const struct diagram_args *a, struct plot *p)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_vehicle vtmp;
	double pmax, fmax_all = 0, x[MAXPTS], f[BC_MAX_AXLES][MAXPTS];
	char title[320];
	size_t k, n, i;
	int j;

	(void)a;
	/* to the pressure the system can make, else to where every axle has
	 * locked on mu = 1 (efficiency's default) */
	pmax = c->vdoc.v.air.present ? c->vdoc.v.air.supply_pa
	       : c->vdoc.v.hyd.max_pressure_pa > 0 ? c->vdoc.v.hyd.max_pressure_pa : bc_pressure_both_locked(v, c->load);
	if (!(pmax > 0) || !isfinite(pmax)) {
		bc_err_set(&c->e, "diagram --kind coefficient: the brakes never lock and the file gives no pressure limit");
		return -1;
	}
	p->ax = (struct bc_axis){ 0, pmax, PX0, PX1 };
	/* the y range: the largest coefficient drawn, in steps of 0.2 */
	for (k = 0; k < v->nloads; k++)
		for (i = 1; i <= 50; i++) {
			struct bc_pressure_point pp;

			if (bc_efficiency_at_pressure(bc_vehicle_at_load(v, &v->loads[k], &vtmp), &v->loads[k],
						      pmax * (double)i / 50, &pp) != BC_OK)
				break;
			for (j = 0; j < v->naxles; j++)
				fmax_all = fmax(fmax_all, pp.coefficient[j]);
		}
	p->ay = (struct bc_axis){ 0, fmin(2.0, fmax(0.2, ceil(fmax_all / 0.2) * 0.2)), PY0, PY1 };
	snprintf(title, sizeof title, "%s: braking coefficient of each axle", v->name[0] ? v->name : c->vehicle_path);
	{
		char xl[64];

		snprintf(xl, sizeof xl, "Application pressure [%s]", p->xunit);
		frame(p, title, xl, "Braking coefficient f = F/N", bc_nice_step(pmax / p->xs, 8), 0.2);
	}
	for (k = 0; k < v->nloads; k++) {
		const struct bc_vehicle *vl = bc_vehicle_at_load(v, &v->loads[k], &vtmp);

		for (n = 0, i = 0; i <= 100 && n < MAXPTS; i++) {
			struct bc_pressure_point pp;

			x[n] = pmax * (double)i / 100;
			if (i > 0 && bc_efficiency_at_pressure(vl, &v->loads[k], x[n], &pp) != BC_OK)
				break; /* lift-off: beyond what the model describes */
			for (j = 0; j < v->naxles; j++)
				f[j][n] = i == 0 ? 0 : pp.coefficient[j];
			n++;
		}
		for (j = 0; j < v->naxles; j++) {
			size_t m = 0;

			while (m < n && f[j][m] <= p->ay.d1)
				m++; /* up to the top of the plot */
			/* a combination's axles grouped by unit (SPEC 4.15) */
			if (bc_is_combination(v) && (j == 0 || v->axle[j].unit != v->axle[j - 1].unit))
				fprintf(p->f, "<g class=\"unit\" data-unit=\"%s\">\n", v->unit[v->axle[j].unit].name);
			/* each axle its colour, the curve's class inheriting it */
			fprintf(p->f, "<g style=\"stroke: %s\">\n", axle_colour[j % 8]);
			series_of(p, "polyline", "coefficient", v->loads[k].name, v->axle[j].name, BC_NAN, BC_NAN, x,
				  f[j], m, load_dash(k));
			fputs("</g>\n", p->f);
			if (bc_is_combination(v) && (j + 1 == v->naxles || v->axle[j].unit != v->axle[j + 1].unit))
				fputs("</g>\n", p->f);
		}
	}
	for (j = 0; j < v->naxles; j++) {
		double y = PY1 + 10 + 22 * p->nlegend;

		fprintf(p->f, "<g style=\"stroke: %s\">\n", axle_colour[j % 8]);
		bc_svg_line(p->f, PX1 + 20, y, PX1 + 46, y, "legend-coefficient");
		fputs("</g>\n", p->f);
		if (bc_is_combination(v)) {
			char lab[96];

			snprintf(lab, sizeof lab, "%s (%s)", v->axle[j].name, v->unit[v->axle[j].unit].name);
			bc_svg_text(p->f, PX1 + 54, y + 4, NULL, "start", 0, lab);
		} else {
			bc_svg_text(p->f, PX1 + 54, y + 4, NULL, "start", 0, v->axle[j].name);
		}
		p->nlegend++;
	}
	legend_loads(p, v);
	return 0;
}

int cmd_diagram(struct bc_cli *c, int argc, char **argv)
{
	struct diagram_args a;
	struct plot p;
	char *buf = NULL;
	size_t len = 0;
	int rc = -1;

	memset(&a, 0, sizeof a);
	a.mu[0] = 0.3;
	a.mu[1] = 0.81;
	a.nmu = 2;
	if (bc_cli_parse(c, argc, argv, bc_diagram_optset.defs, bc_diagram_optset.n, diagram_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "diagram --wet-road"))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_CATEGORY) && a.kind != K_ADHESION) {
		bc_err_set(&c->e, "--category goes with --kind adhesion");
		return BC_EXIT_USAGE;
	}
	if (!BC_SEEN(&a, O_CATEGORY) && c->vdoc.v.category == BC_CAT_N1)
		a.n1 = true; /* SPEC 4.16: the file's category where it is M1 or N1 (another keeps M1) */
	if (BC_SEEN(&a, O_REQS) && a.kind != K_FORCE) {
		bc_err_set(&c->e, "--requirements goes with --kind force");
		return BC_EXIT_USAGE;
	}
	if ((a.kind == K_FORCE || a.kind == K_ADHESION) &&
	    bc_cli_no_combination(c, a.kind == K_FORCE ? "diagram --kind force" : "diagram --kind adhesion"))
		return BC_EXIT_USAGE;
	memset(&p, 0, sizeof p);
	p.f = open_memstream(&buf, &len);
	if (!p.f) {
		bc_err_set(&c->e, "out of memory");
		return BC_EXIT_USAGE;
	}
	p.xunit = bc_qty_unit(BC_Q_FORCE, c->units, &p.xs);
	p.yunit = bc_qty_unit(BC_Q_FORCE, c->units, &p.ys);
	if (a.kind == K_COEFFICIENT) {
		p.xunit = bc_qty_unit(BC_Q_PRESSURE, c->units, &p.xs);
		p.ys = 1;
	} else if (a.kind != K_FORCE) {
		p.xs = p.ys = 1;
	}
	bc_svg_begin(p.f, W_PX, H_PX);
	switch (a.kind) {
	case K_FORCE: rc = force_diagram(c, &a, &p); break;
	case K_ADHESION: rc = adhesion_diagram(c, &a, &p); break;
	case K_EFFICIENCY: rc = efficiency_diagram(c, &a, &p); break;
	case K_COEFFICIENT: rc = coefficient_diagram(c, &a, &p); break;
	}
	bc_svg_end(p.f);
	if (fclose(p.f) != 0 && rc == 0) {
		bc_err_set(&c->e, "out of memory");
		rc = -1;
	}
	c->raw_output = true;
	if (rc == 0)
		rc = bc_cli_write_file(c, c->output, buf, len);
	free(buf);
	return rc == 0 ? BC_EXIT_OK : BC_EXIT_USAGE;
}
