/* Ideal distribution, lockup lines and braking efficiency (SPEC 4.1-4.3). */
#include <math.h>

#include "bc_core.h"

enum bc_status bc_dynamic_loads(const struct bc_load *ld, double L, double z, struct bc_axle_loads *out)
{
	/* Gillespie (3-21, 3-22): load transfer (h/L) W z. */
	double transfer = ld->h_m / L * bc_load_weight(ld) * z;

	out->front_n = ld->static_n[0] + transfer;
	out->rear_n = ld->static_n[1] - transfer;
	if (ld->h_m > 0 && z >= ld->a_m / ld->h_m)
		return BC_ELIFTOFF;
	return BC_OK;
}

void bc_static_axle_loads(const struct bc_vehicle *v, const struct bc_load *ld, double *axle_n)
{
	int j;

	if (bc_is_combination(v)) {
		bc_combination_static(v, ld, axle_n, NULL, NULL);
		return;
	}
	for (j = 0; j < v->naxles; j++)
		axle_n[j] = v->axle[j].share * ld->static_n[v->axle[j].support];
}

double bc_load_cg_position(const struct bc_vehicle *v, const struct bc_load *ld)
{
	return v->support_x_m[0] + ld->a_m;
}

/* fabs(x) > 0 (neither 0 nor NaN), in one comparison. */
static inline bool nonzero(double x)
{
	return x > 0 || x < 0;
}

/* bc_load_weight where the hot paths read it: the same product, without a
 * call that would spill every live register. */
static inline double load_weight(const struct bc_load *ld)
{
	return ld->mass_kg * BC_G0;
}

/* Axle loads from the support loads and the supports' forces. */
static inline void share_loads(const struct bc_vehicle *v, const double support_n[2], const double group_n[2],
			       double *axle_n)
{
	int j;

	for (j = 0; j < v->naxles; j++) {
		const struct bc_axle *a = &v->axle[j];

		axle_n[j] = a->share * support_n[a->support] + a->transfer_c * group_n[a->support];
	}
}

enum bc_status bc_axle_loads(const struct bc_vehicle *v, const struct bc_load *ld, const double *force_n,
			     double *axle_n, double *support_n)
{
	double x = 0;
	int j;

	for (j = 0; j < v->naxles; j++)
		x += force_n[j];
	return bc_axle_loads_at(v, ld, force_n, x / bc_load_weight(ld), axle_n, support_n);
}

/* bc_axle_loads_at of a single vehicle on naxles axles (a constant where
 * inlined), from its weight w and the supports' forces g. */
static inline __attribute__((always_inline)) enum bc_status axle_loads_n(const struct bc_vehicle *v,
									   const struct bc_load *ld, double z, double w,
									   const double g[2], double *axle_n, double sup[2],
									   int naxles)
{
	double mc, t;
	int j;

	/* Gillespie (3-21, 3-22) plus the in-group terms of the whole vehicle's
	 * moment balance (SPEC 4.14) */
	mc = g[0] * v->support_k_m[0] + g[1] * v->support_k_m[1];
	t = ld->h_m / v->wheelbase_m * w * z;
	if (nonzero(mc))
		t += mc / v->wheelbase_m; /* (x + 0 is x: two lone axles skip it) */
	sup[0] = ld->static_n[0] + t;
	sup[1] = ld->static_n[1] - t;
	/* share_loads */
#pragma GCC unroll 8
	for (j = 0; j < naxles; j++) {
		const struct bc_axle *a = &v->axle[j];

		axle_n[j] = a->share * sup[a->support] + a->transfer_c * g[a->support];
	}
	if (!nonzero(mc) ? ld->h_m > 0 && z >= ld->a_m / ld->h_m : !(sup[1] > 0))
		return BC_ELIFTOFF;
#pragma GCC unroll 8
	for (j = 0; j < naxles; j++)
		if (nonzero(v->axle[j].transfer_c) && !(axle_n[j] > 0))
			return BC_ELIFTOFF; /* an axle of a group lifts off */
	return BC_OK;
}

enum bc_status bc_axle_loads_at(const struct bc_vehicle *v, const struct bc_load *ld, const double *force_n, double z,
				double *axle_n, double *support_n)
{
	double w = bc_load_weight(ld), g[2] = { 0, 0 }, sup[2];
	enum bc_status st;
	int j;

	if (bc_is_combination(v)) {
		/* SPEC 4.15: the first support is the lead unit's; the second
		 * carries the rest of the combination's weight */
		double us[2 * BC_MAX_UNITS];

		st = bc_combination_loads(v, ld, force_n, z, axle_n, us, NULL);
		if (support_n) {
			support_n[0] = us[0];
			support_n[1] = w - us[0];
		}
		return st;
	}
	for (j = 0; j < v->naxles; j++)
		g[v->axle[j].support] += force_n[j];
	st = v->naxles == 2 ? axle_loads_n(v, ld, z, w, g, axle_n, sup, 2)
			    : axle_loads_n(v, ld, z, w, g, axle_n, sup, v->naxles);
	if (support_n) {
		support_n[0] = sup[0];
		support_n[1] = sup[1];
	}
	return st;
}

enum bc_status bc_ideal_at(const struct bc_vehicle *v, const struct bc_load *ld, double z, struct bc_ideal_point *out)
{
	/* at a speed (SPEC 4.17) every f_j is the utilisation u = X / (W + F_L)
	 * with X = z W; at rest u = z and the support loads sum to W */
	double w = bc_load_weight(ld), L = v->wheelbase_m, k1 = v->support_k_m[0], dk = v->support_k_m[1] - k1;
	double nw = w + ld->lift_n, f = nonzero(ld->lift_n) ? z * w / nw : z;
	double den = L + f * dk, t, sup[2], g[2];
	int j;

	out->z = z;
	if (bc_is_combination(v)) {
		struct bc_couplings cpl;
		enum bc_status st = bc_combination_ideal(v, ld, z, out->axle_force_n, out->axle_load_n, &cpl);

		/* front: the lead unit's first support; rear: the rest */
		out->front_load_n = out->rear_load_n = 0;
		for (j = 0; j < v->naxles; j++) {
			if (v->axle[j].unit == 0 && v->axle[j].support == 0)
				out->front_load_n += out->axle_load_n[j];
			else
				out->rear_load_n += out->axle_load_n[j];
		}
		for (j = 0; j + 1 < v->nunits; j++) {
			out->coupling_h_n[j] = cpl.h_n[j];
			out->coupling_v_n[j] = cpl.v_n[j];
		}
		out->front_force_n = z * out->front_load_n;
		out->rear_force_n = z * out->rear_load_n;
		out->front_share = out->front_load_n / w;
		return st;
	}
	/* W_2 = W_2s - t with t the load transfer (h/L) W z on two lone axles;
	 * with in-group transfer t = ((h/L) W z L + W_2s z dk + W z k_1) / (L + z dk) */
	t = ld->h_m / L * w * z * (L / den) + (ld->static_n[1] * f * dk + nw * f * k1) / den;
	sup[0] = ld->static_n[0] + t;
	sup[1] = ld->static_n[1] - t;
	g[0] = f * sup[0];
	g[1] = f * sup[1];
	share_loads(v, sup, g, out->axle_load_n);
	for (j = 0; j < v->naxles; j++)
		out->axle_force_n[j] = f * out->axle_load_n[j];
	out->front_load_n = sup[0];
	out->rear_load_n = sup[1];
	out->front_force_n = f * sup[0];
	out->rear_force_n = f * sup[1];
	out->front_share = sup[0] / nw;
	if (!(den > 0) || (!nonzero(k1) && !nonzero(dk) ? ld->h_m > 0 && z >= ld->a_m / ld->h_m : !(sup[1] > 0)))
		return BC_ELIFTOFF;
	return BC_OK;
}

bool bc_installed_is_linear(const struct bc_vehicle *v)
{
	double k = 0;
	int j;

	for (j = 0; j < v->naxles; j++) {
		if (!(v->axle[j].pushout_pa <= 0))
			return false;
		k += bc_axle_force_per_pa(&v->axle[j]);
	}
	if (v->valve.present && !(v->valve.slope >= 1 && v->valve.slope <= 1))
		return false;
	return k > 0;
}

/* Force per unit application pressure of each support below every knee. */
static void support_rates(const struct bc_vehicle *v, double k[2])
{
	int j;

	k[0] = k[1] = 0;
	for (j = 0; j < v->naxles; j++)
		k[v->axle[j].support] += bc_circuit_pressure(v, v->axle[j].circuit, bc_axle_force_per_pa(&v->axle[j]));
}

double bc_installed_share_low(const struct bc_vehicle *v)
{
	double k[2];

	support_rates(v, k);
	if (!(k[0] + k[1] > 0))
		return BC_NAN;
	return k[0] / (k[0] + k[1]);
}

double bc_critical_z(const struct bc_load *ld, double L, double phi)
{
	double w = bc_load_weight(ld);

	/* at a speed with downforce both lock where phi (W + F_L) = W_1s + X h / L */
	if (nonzero(ld->lift_n))
		return (phi * (w + ld->lift_n) - ld->static_n[0]) * L / (ld->h_m * w);
	return (phi * L - ld->b_m) / ld->h_m;
}

/* A support's lock on mu with its internal split as installed: its axle j
 * carries r_j of the support's force F_G and share_j W_G + c_j F_G, so it
 * locks at F_G = mu W_G share_j / (r_j - mu c_j); the support at mu q W_G
 * with q the smallest such factor (a lone axle: 1). inf when none locks. */
static double support_lock_factor(const struct bc_vehicle *v, int s, double mu)
{
	double k[BC_MAX_AXLES], ks = 0, q = BC_INF;
	int j;

	for (j = 0; j < v->naxles; j++)
		if (v->axle[j].support == s) {
			k[j] = bc_circuit_pressure(v, v->axle[j].circuit, bc_axle_force_per_pa(&v->axle[j]));
			ks += k[j];
		}
	for (j = 0; j < v->naxles; j++) {
		const struct bc_axle *a = &v->axle[j];
		double r, den;

		if (a->support != s)
			continue;
		r = ks > 0 ? k[j] / ks : a->share; /* no brakes: the ideal's split */
		den = r - mu * a->transfer_c;
		if (den > 0 && a->share / den < q)
			q = a->share / den;
	}
	return q;
}

enum bc_status bc_lockup_lines(const struct bc_vehicle *v, const struct bc_load *ld, double mu,
			       struct bc_lockup *out)
{
	double L = v->wheelbase_m, h = ld->h_m, k1 = v->support_k_m[0], k2 = v->support_k_m[1];
	double m1, m2, kk, kr;
	struct bc_ideal_point ip;

	out->mu = mu;
	if (!(mu > 0))
		return BC_EINVAL;
	m1 = mu * support_lock_factor(v, 0, mu);
	m2 = mu * support_lock_factor(v, 1, mu);
	/* first support: F1 = m1 (W1s + ((h + k1) F1 + (h + k2) F2) / L)
	 * (Gillespie 3-27 on two axles: Ff = mu (Wfs + h Fr / L) / (1 - mu h / L)) */
	kk = m1 * (h + k1) / L;
	if (kk < 1 && isfinite(m1)) {
		out->front_intercept_n = m1 * ld->static_n[0] / (1 - kk);
		out->front_slope = m1 * (h + k2) / L / (1 - kk);
	} else {
		out->front_intercept_n = BC_NAN; /* the first support cannot lock on this surface */
		out->front_slope = BC_NAN;
	}
	/* second support: F2 = m2 (W2s - ((h + k1) F1 + (h + k2) F2) / L),
	 * written as F1(F2) (Gillespie 3-28) */
	kr = m2 * (h + k1) / L;
	out->rear_intercept_n = m2 * ld->static_n[1] / kr;
	out->rear_slope = -(1 + m2 * (h + k2) / L) / kr;
	/* (3-29): on lone axles both meet at the ideal point for z = mu */
	if (!nonzero(k1) && !nonzero(k2)) {
		double x = mu * (bc_load_weight(ld) + ld->lift_n); /* mu (W + F_L): X at the ideal point */

		out->meet_front_n = mu * (ld->static_n[0] + x * h / L);
		out->meet_rear_n = mu * (ld->static_n[1] - x * h / L);
	} else {
		bc_ideal_at(v, ld, nonzero(ld->lift_n) ? mu * (bc_load_weight(ld) + ld->lift_n) / bc_load_weight(ld) : mu, &ip);
		out->meet_front_n = ip.front_force_n;
		out->meet_rear_n = ip.rear_force_n;
	}
	return BC_OK;
}

/* bc_efficiency_at_pressure on naxles axles, comb: v is a combination
 * (constants where inlined). */
static inline __attribute__((always_inline)) enum bc_status efficiency_at_pressure_n(const struct bc_vehicle *v,
										       const struct bc_load *ld,
										       double pa,
										       struct bc_pressure_point *out,
										       int naxles, bool comb)
{
	double w = load_weight(ld), sup[2], g[2], g0 = 0, g1 = 0, x = 0, fworst = 0;
	int first0 = -1, first1 = -1, j;
	enum bc_status st;

#pragma GCC unroll 8
	for (j = 0; j < naxles; j++) {
		int s = comb ? bc_axle_side(v, j) : v->axle[j].support; /* a single vehicle's sides: its supports */
		double p = bc_axle_pressure(v, j, pa), f = bc_axle_force(&v->axle[j], p);

		out->pressure_pa[j] = p;
		out->force_n[j] = f;
		/* each side's total and first axle, in registers */
		if (s != 0) {
			g1 += f;
			if (first1 < 0)
				first1 = j;
		} else {
			g0 += f;
			if (first0 < 0)
				first0 = j;
		}
		x += f;
	}
	g[0] = g0;
	g[1] = g1;
	out->pressure_front_pa = out->pressure_pa[first0 < 0 ? 0 : first0];
	out->pressure_rear_pa = out->pressure_pa[first1 < 0 ? 0 : first1];
	out->force_front_n = g[0];
	out->force_rear_n = g[1];
	out->z = x / w;
	out->utilisation = nonzero(ld->lift_n) ? x / (w + ld->lift_n) : out->z;
	/* bc_axle_loads' z; a single vehicle's g is its supports' forces */
	st = comb ? bc_axle_loads_at(v, ld, out->force_n, out->z, out->load_n, sup)
		  : axle_loads_n(v, ld, out->z, w, g, out->load_n, sup, naxles);
	out->load_front_n = sup[0];
	out->load_rear_n = sup[1];
	if (st != BC_OK) {
		out->mu_front = out->mu_rear = out->efficiency = BC_NAN;
#pragma GCC unroll 8
		for (j = 0; j < naxles; j++)
			out->coefficient[j] = BC_NAN;
		return st;
	}
	out->mu_front = g[0] / sup[0];
	out->mu_rear = g[1] / sup[1];
#pragma GCC unroll 8
	for (j = 0; j < naxles; j++) {
		double c = out->force_n[j] / out->load_n[j];

		out->coefficient[j] = c;
		/* fmax(fworst, c): a NaN loses to a number (the sign of a zero
		 * does not matter below) */
		if (j == 0 || c > fworst || isnan(fworst))
			fworst = c;
	}
	out->efficiency = fworst > 0 ? out->utilisation / fworst : BC_NAN;
	return BC_OK;
}

enum bc_status bc_efficiency_at_pressure(const struct bc_vehicle *v, const struct bc_load *ld,
					 double pa, struct bc_pressure_point *out)
{
	if (bc_is_combination(v))
		return efficiency_at_pressure_n(v, ld, pa, out, v->naxles, true);
	if (v->naxles == 2)
		return efficiency_at_pressure_n(v, ld, pa, out, 2, false);
	return efficiency_at_pressure_n(v, ld, pa, out, v->naxles, false);
}

/* ---- exact lock pressures along the piecewise-linear installed curve ---- */

/* Insert x > 0 (finite) into the sorted breaks bp[0..n), bp[0] = 0, once
 * (a second equal break would make a segment of zero length, which never
 * holds a root); returns the new n. The breaks are distinct, so an equal one
 * can only sit just below where x goes; bp[0] < x stops both searches. */
static inline int add_break(double *bp, int n, double x)
{
	int i, j = n;

	if (!(x > 0 && x < BC_INF))
		return n;
	while (bp[j - 1] > x)
		j--;
	if (bp[j - 1] >= x)
		return n; /* bp[j - 1] is x */
	for (i = n; i > j; i--)
		bp[i] = bp[i - 1];
	bp[j] = x;
	return n + 1;
}

/* Axle j's force at application pressure pa: bc_axle_force with its n G / r
 * kept, the same arithmetic without its division. bc_axle_pressure: the
 * circuit's scale (1 exactly, the wet-road valve's or a balance bar's k),
 * then the valve where it acts (bc_valve_pressure; knee_pa is inf where it
 * does not), less the push-out. */
static inline double curve_axle_force(const struct bc_curve *c, int j, double pa)
{
	double pc = c->scale[j] * pa, kn = c->knee_pa[j];
	double p = (pc > kn ? kn + c->slope * (pc - kn) : pc) - c->pushout[j];

	return (p > 0 ? c->k[j] * p : 0.0) + c->drive[j]; /* + the driveline's (0.0 exactly without one) */
}

static inline __attribute__((always_inline)) double curve_forces_n(const struct bc_curve *c, double pa, double *f,
								     int naxles, int stride)
{
	/* bc_axle_forces from the curve's constants; returns the total */
	double x = 0;
	int j;

#pragma GCC unroll 8
	for (j = 0; j < naxles; j++) {
		f[j * stride] = curve_axle_force(c, j, pa);
		x += f[j * stride];
	}
	return x;
}

/* The same; the two-axle vehicle's loop unrolled by the compiler (the
 * arithmetic is the loop's, so the results are too). */
static inline double curve_forces(const struct bc_curve *c, double pa, double *f)
{
	return c->naxles == 2 ? curve_forces_n(c, pa, f, 2, 1) : curve_forces_n(c, pa, f, c->naxles, 1);
}

/* An axle that is its support: share 1, no in-group transfer (c neither
 * above nor below 0). */
static inline bool axle_lone(const struct bc_axle *ax)
{
	return ax->share >= 1 && !nonzero(ax->transfer_c);
}

/* bc_curve_init on naxles axles (a constant where inlined). The breaks:
 * every axle's push-out (through its circuit and valve) and the valve's
 * knee (on each valved axle's circuit), a sorted set. */
static inline __attribute__((always_inline)) void curve_init_n(const struct bc_vehicle *v, struct bc_curve *c,
								 int naxles)
{
	const struct bc_valve *vl = &v->valve;
	double knee = BC_NAN;
	unsigned lone = 0;
	int n = 1, k, j;

	c->v = v;
	c->naxles = naxles;
	c->slope = vl->slope;
	c->p[0] = 0.0;
#pragma GCC unroll 8
	for (j = 0; j < naxles; j++) {
		const struct bc_axle *ax = &v->axle[j];
		double s = bc_circuit_pressure(v, ax->circuit, 1.0), po = ax->pushout_pa, pc;
		bool valved = ax->valved && vl->present;

		c->k[j] = bc_axle_force_per_pa(ax);
		c->scale[j] = s;
		c->knee_pa[j] = valved ? vl->knee_pa : BC_INF;
		c->pushout[j] = po;
		c->drive[j] = v->drive_n[j];
		lone |= (unsigned)axle_lone(ax) << j;
		if (valved) {
			/* the knee on this circuit (x / 1 is x, so an unscaled
			 * circuit skips the division) */
			double x = s < 1 || s > 1 ? vl->knee_pa / s : vl->knee_pa;

			if (!(x >= knee && x <= knee)) {
				n = add_break(c->p, n, x);
				knee = x;
			}
		}
		if (!(po > 0))
			continue; /* no push-out: no bend */
		if (!valved || po <= vl->knee_pa)
			pc = po;
		else if (vl->slope > 0)
			pc = vl->knee_pa + (po - vl->knee_pa) / vl->slope;
		else
			continue; /* a flat valve never reaches it */
		/* the push-out acts on the (wet-road scaled) circuit pressure */
		n = add_break(c->p, n, s < 1 || s > 1 ? pc / s : pc);
	}
	c->n = n;
	c->lone = lone;
	/* the last ray is probed one step beyond the last break */
	c->p[n] = c->p[n - 1] + (c->p[n - 1] > 1e6 ? c->p[n - 1] : 1e6); /* fmax: both finite */
	c->transfer = nonzero(v->support_k_m[0]) || nonzero(v->support_k_m[1]);
	if (lone == (1u << naxles) - 1 && !c->transfer) {
		/* the supports' forces are the axles': nothing needs them */
		for (k = 0; k <= n; k++) /* each axle's force at the break, straight into its row */
			c->x[k] = curve_forces_n(c, c->p[k], &c->f[0][k], naxles, BC_CURVE_MAX);
		return;
	}
	for (k = 0; k <= n; k++) {
		/* curve_forces_n, each support's total beside the whole (in
		 * registers: a branch, not an index) */
		double x = 0, g0 = 0, g1 = 0;

#pragma GCC unroll 8
		for (j = 0; j < naxles; j++) {
			double f = curve_axle_force(c, j, c->p[k]);

			c->f[j][k] = f;
			x += f;
			if (v->axle[j].support != 0)
				g1 += f;
			else
				g0 += f;
		}
		c->x[k] = x;
		c->g[0][k] = g0;
		c->g[1][k] = g1;
	}
}

void bc_curve_init(const struct bc_vehicle *v, struct bc_curve *c)
{
	if (v->naxles == 2)
		curve_init_n(v, c, 2);
	else
		curve_init_n(v, c, v->naxles);
}

void bc_curve_forces(const struct bc_curve *c, double pa, double *force_n)
{
	curve_forces(c, pa, force_n);
}

/* Smallest Pa >= 0 with g(Pa) >= 0 for g = y - mu A, y and A given at the
 * curve's breaks. g is linear between breaks, so each segment's root is
 * exact by interpolation: O(1), no iteration. */
static inline enum bc_status pl_root(const struct bc_curve *cv, const double *y, const double *A, double mu, double *pa)
{
	int n = cv->n, k;
	double ga = y[0] - mu * A[0];

	if (ga >= 0) {
		*pa = 0.0;
		return BC_OK;
	}
	for (k = 0; k < n; k++) {
		double gb = y[k + 1] - mu * A[k + 1];

		if (gb >= 0 || (k + 1 == n && gb > ga)) {
			double p0 = cv->p[k], x = p0 + (cv->p[k + 1] - p0) * (-ga) / (gb - ga);

			if (!isfinite(x))
				return BC_ENOROOT;
			*pa = x;
			return BC_OK;
		}
		ga = gb;
	}
	return BC_ENOROOT;
}

/* What every lock on one load needs, computed once per load: each axle's
 * lock condition F_j = mu N_j with N_j its dynamic load (SPEC 4.14; on two
 * lone axles Gillespie 3-27, 3-28) as y - mu A at each break. A single lock
 * or row reads N_j where it needs it (row_load); a combination's, a sweep's
 * and the load sensitivity's rows are filled (rows). */
struct curve_load {
	const struct bc_curve *cv;
	const struct bc_load *ld;
	double inv_w, z_lift;
	bool sens;        /* the friction falls with load (SPEC 4.17) */
	bool lifted;      /* a load at a speed with downforce (SPEC 4.17) */
	bool rows;        /* A is filled */
	double w_over_n;  /* W / (W + F_L): the efficiency is X / (mu (W + F_L)); read only when lifted */
	double hl;        /* h / L */
	double t[BC_CURVE_MAX]; /* the support shifts, filled with in-group transfer */
	double A[BC_MAX_AXLES][BC_CURVE_MAX];
};

/* The support loads move by t at each break: (h/L) X, plus M_c / L with
 * in-group transfer. */
static inline void support_shifts(const struct bc_curve *cv, double hl, double *t)
{
	const struct bc_vehicle *v = cv->v;
	double k0 = v->support_k_m[0], k1 = v->support_k_m[1], L = v->wheelbase_m;
	int k = 0, n = cv->n;

	if (!cv->transfer) {
		do
			t[k] = hl * cv->x[k];
		while (++k <= n);
		return;
	}
	do
		t[k] = hl * cv->x[k] + (cv->g[0][k] * k0 + cv->g[1][k] * k1) / L;
	while (++k <= n);
}

/* Axle j's dynamic load at break k, the A of its lock condition: its
 * support's static load w less (second support) or plus its shift there, d
 * = sh src[k] (src the support shifts t with sh 1, or X with sh h/L), then
 * share_j of it plus c_j g[k] (a lone axle: the support's alone). A row read
 * where needed passes -h/L for the second support instead: (-hl) X is -(hl
 * X) and w + -d is w - d exactly. */
static inline __attribute__((always_inline)) double row_load(const double *src, double sh, double w, bool second,
							      bool lone, double share, double c, const double *g,
							      int k)
{
	double d = sh * src[k], ws = second ? w - d : w + d;

	return lone ? ws : share * ws + c * g[k];
}

/* Axle j's lock row read where needed: its constants. */
struct lock_src {
	const double *src, *g;
	double sh, w, share, c;
};

static inline __attribute__((always_inline)) void lock_row_k(const struct bc_curve *cv, const struct lock_src *r,
							      bool second, bool lone, double *A)
{
	int k = 0, n = cv->n;

	do /* n >= 1: p[0] = 0 and the probe */
		A[k] = row_load(r->src, 1.0, r->w, second, lone, r->share, r->c, r->g, k);
	while (++k <= n);
}

/* Axle j's dynamic load at every break from the support shifts t: its row
 * of A. */
static inline void lock_row(const struct bc_curve *cv, const struct bc_load *ld, const double *t, int j, double *A)
{
	/* the axle's constants read once: the stores to A may alias them */
	const struct bc_axle *ax = &cv->v->axle[j];
	struct lock_src r = { t, cv->g[ax->support], 1.0, ld->static_n[ax->support], ax->share, ax->transfer_c };

	if (cv->lone >> j & 1) {
		if (ax->support != 0)
			lock_row_k(cv, &r, true, true, A);
		else
			lock_row_k(cv, &r, false, true, A);
	} else if (ax->support != 0) {
		lock_row_k(cv, &r, true, false, A);
	} else {
		lock_row_k(cv, &r, false, false, A);
	}
}

/* pl_root on y - mu A with A axle j's row read where needed (row_load). */
static inline __attribute__((always_inline)) enum bc_status pl_root_src(const struct bc_curve *cv, const double *y,
									 const struct lock_src *r, bool lone, double mu,
									 double *pa)
{
	int n = cv->n, k;
	double ga = y[0] - mu * row_load(r->src, r->sh, r->w, false, lone, r->share, r->c, r->g, 0);

	if (ga >= 0) {
		*pa = 0.0;
		return BC_OK;
	}
	for (k = 0; k < n; k++) {
		double gb = y[k + 1] - mu * row_load(r->src, r->sh, r->w, false, lone, r->share, r->c, r->g, k + 1);

		if (gb >= 0 || (k + 1 == n && gb > ga)) {
			double p0 = cv->p[k], x = p0 + (cv->p[k + 1] - p0) * (-ga) / (gb - ga);

			if (!isfinite(x))
				return BC_ENOROOT;
			*pa = x;
			return BC_OK;
		}
		ga = gb;
	}
	return BC_ENOROOT;
}

/* pl_root on axle j's lock condition without in-group transfer, its row
 * read where needed. */
static inline __attribute__((always_inline)) enum bc_status pl_root_row(const struct bc_curve *cv,
									 const struct bc_load *ld, double hl, int j,
									 double mu, double *pa)
{
	const struct bc_axle *ax = &cv->v->axle[j];
	struct lock_src r = { cv->x, cv->g[ax->support], ax->support != 0 ? -hl : hl, ld->static_n[ax->support],
			      ax->share, ax->transfer_c };

	/* the lone axle's loop without the group's terms */
	if (cv->lone >> j & 1)
		return pl_root_src(cv, cv->f[j], &r, true, mu, pa);
	return pl_root_src(cv, cv->f[j], &r, false, mu, pa);
}

/* A combination's axle loads at the breaks from the coupling balance (SPEC
 * 4.15; linear in the forces and z, so linear between breaks as well), and
 * the first lift-off: each ground support's and group axle's load along the
 * curve, the earliest root of any. */
static void combination_load_init(struct curve_load *cl, const struct bc_curve *cv, const struct bc_load *ld)
{
	const struct bc_vehicle *v = cv->v;
	double us[BC_CURVE_MAX][2 * BC_MAX_UNITS], y[BC_CURVE_MAX] = { 0 }, zero[BC_CURVE_MAX] = { 0 };
	double p_lift = BC_INF, pl, f[BC_MAX_AXLES];
	int k, j, i, s;

	for (k = 0; k <= cv->n; k++) {
		double fk[BC_MAX_AXLES], nk[BC_MAX_AXLES];

		for (j = 0; j < cv->naxles; j++)
			fk[j] = cv->f[j][k];
		bc_combination_loads(v, ld, fk, cv->x[k] * cl->inv_w, nk, us[k], NULL);
		for (j = 0; j < cv->naxles; j++)
			cl->A[j][k] = nk[j];
	}
	for (i = 0; i < v->nunits; i++)
		for (s = 0; s < 2; s++) {
			const struct bc_unit *u = &v->unit[i];

			if (s == 0 && (u->towed_by == BC_COUPLING_FIFTH_WHEEL || u->towed_by == BC_COUPLING_HITCH))
				continue; /* a coupling, not a ground support */
			for (k = 0; k <= cv->n; k++)
				y[k] = -us[k][2 * i + s];
			if (pl_root(cv, y, zero, 1.0, &pl) == BC_OK && pl < p_lift)
				p_lift = pl;
		}
	for (j = 0; j < cv->naxles; j++)
		if (nonzero(v->axle[j].transfer_c)) {
			for (k = 0; k <= cv->n; k++)
				y[k] = -cl->A[j][k];
			if (pl_root(cv, y, zero, 1.0, &pl) == BC_OK && pl < p_lift)
				p_lift = pl;
		}
	cl->z_lift = isfinite(p_lift) ? curve_forces(cv, p_lift, f) * cl->inv_w : BC_INF;
}

/* fill: the rows of A as well (a sweep reads them at every mu; the load
 * sensitivity and a combination always have them). */
static inline __attribute__((always_inline)) void curve_load_init_n(struct curve_load *cl, const struct bc_curve *cv,
								      const struct bc_load *ld, int naxles, bool fill)
{
	const struct bc_vehicle *v = cv->v;
	double w = load_weight(ld);
	int k, j;

	cl->cv = cv;
	cl->ld = ld;
	cl->sens = bc_friction_by_load(&v->friction);
	cl->inv_w = 1 / w;
	cl->lifted = nonzero(ld->lift_n);
	cl->w_over_n = cl->lifted ? w / (w + ld->lift_n) : 1.0;
	cl->z_lift = ld->a_m / ld->h_m;
	if (bc_is_combination(v)) {
		cl->rows = true;
		combination_load_init(cl, cv, ld);
		return;
	}
	cl->hl = ld->h_m / v->wheelbase_m;
	/* with in-group transfer the lift-off needs the group axles' rows, and
	 * each is read at several breaks: all are filled */
	cl->rows = fill || cl->sens || cv->transfer;
	if (!cl->rows)
		return; /* row_load reads (h/L) X at the breaks */
	support_shifts(cv, cl->hl, cl->t);
#pragma GCC unroll 8
	for (j = 0; j < naxles; j++)
		lock_row(cv, ld, cl->t, j, cl->A[j]);
	if (cv->transfer) {
		/* the second support lifts off where its load reaches 0 along the
		 * curve (z = a/h without in-group transfer) */
		static const double zero[BC_CURVE_MAX] = { 0 };
		double W2[BC_CURVE_MAX], pl, f[BC_MAX_AXLES], p_lift = BC_INF;

		k = 0;
		do /* n >= 1 */
			W2[k] = cl->t[k] - ld->static_n[1];
		while (++k <= cv->n);
		if (pl_root(cv, W2, zero, 1.0, &pl) == BC_OK)
			p_lift = pl;
		/* an axle of a group lifts off where its load reaches 0 (the
		 * trailing axle of a braking bogie with a large C): 0 - A is -A
		 * (but for the sign of a zero, which pl_root does not see) */
#pragma GCC unroll 8
		for (j = 0; j < naxles; j++)
			if (nonzero(v->axle[j].transfer_c) && pl_root(cv, zero, cl->A[j], 1.0, &pl) == BC_OK &&
			    pl < p_lift)
				p_lift = pl;
		cl->z_lift = isfinite(p_lift) ? curve_forces_n(cv, p_lift, f, naxles, 1) * cl->inv_w : BC_INF;
	}
}

static void curve_load_init(struct curve_load *cl, const struct bc_curve *cv, const struct bc_load *ld, bool fill)
{
	if (cv->naxles == 2)
		curve_load_init_n(cl, cv, ld, 2, fill);
	else
		curve_load_init_n(cl, cv, ld, cv->naxles, fill);
}

/* pl_root on axle j's lock condition: its filled row or row_load's. */
static inline __attribute__((always_inline)) enum bc_status lock_root(const struct curve_load *cl, int j, double mu,
								       double *pa)
{
	const struct bc_curve *cv = cl->cv;

	if (cl->rows)
		return pl_root(cv, cv->f[j], cl->A[j], mu, pa);
	return pl_root_row(cv, cl->ld, cl->hl, j, mu, pa); /* no in-group transfer */
}

/* The smallest u in [0, umax] with c0 + c1 u + c2 u^2 >= 0, c0 < 0. */
static bool quad_first_root(double c0, double c1, double c2, double umax, double *u)
{
	double disc, q, r1, r2, r;

	if (c0 >= 0) {
		*u = 0; /* rounding left the segment's start at the lock already */
		return true;
	}
	if (!nonzero(c2)) {
		if (!(c1 > 0))
			return false;
		r = -c0 / c1;
		if (!(r <= umax))
			return false;
		*u = r;
		return true;
	}
	disc = c1 * c1 - 4 * c2 * c0;
	if (!(disc >= 0))
		return false;
	q = -0.5 * (c1 + (c1 >= 0 ? sqrt(disc) : -sqrt(disc)));
	r1 = q / c2;
	r2 = nonzero(q) ? c0 / q : BC_INF;
	if (r1 > r2) {
		r = r1;
		r1 = r2;
		r2 = r;
	}
	r = r1 >= 0 ? r1 : r2;
	if (!(r >= 0) || !(r <= umax))
		return false;
	*u = r;
	return true;
}

/* pl_root with a load sensitivity (SPEC 4.17): the lock condition y = mu
 * (a A + b A^2) is quadratic on each segment; its first root, and the
 * axle's load there. */
static enum bc_status pl_root_q(const struct bc_curve *cv, const double *y, const double *A, double mu, double a,
				double b, double *pa, double *load)
{
	int n = cv->n, k;

	if (y[0] - mu * (a * A[0] + b * A[0] * A[0]) >= 0) {
		*pa = 0.0;
		*load = A[0];
		return BC_OK;
	}
	for (k = 0; k < n; k++) {
		double dy = y[k + 1] - y[k], dA = A[k + 1] - A[k], u;
		double c2 = -mu * b * dA * dA, c1 = dy - mu * a * dA - 2 * mu * b * A[k] * dA;
		double c0 = y[k] - mu * (a * A[k] + b * A[k] * A[k]);

		if (quad_first_root(c0, c1, c2, k + 1 == n ? BC_INF : 1.0, &u)) {
			double x = cv->p[k] + (cv->p[k + 1] - cv->p[k]) * u;

			if (!isfinite(x))
				return BC_ENOROOT;
			*pa = x;
			*load = A[k] + dA * u;
			return BC_OK;
		}
	}
	return BC_ENOROOT;
}

/* Axle j's lock-limit coefficients: mu (a N + b N^2). */
static inline void load_coeffs(const struct bc_vehicle *v, int j, double *a, double *b)
{
	double s = v->friction.sensitivity;

	*a = 1 - s;
	*b = s / (v->friction.tyres[j] * v->friction.ref_load_n);
}

/* The lock of one axle and the total force there; with a load sensitivity
 * falling (when given) says whether its tyres are past the peak there. */
static inline enum bc_status curve_lock_f(const struct curve_load *cl, int axle, double mu, double *pa, double *x,
					  bool *falling)
{
	const struct bc_curve *cv = cl->cv;
	double f[BC_MAX_AXLES];
	enum bc_status st;

	if (!(mu >= 0) || axle < 0 || axle >= cv->naxles)
		return BC_EINVAL;
	if (cl->sens) {
		double a, b, load;

		load_coeffs(cv->v, axle, &a, &b);
		st = pl_root_q(cv, cv->f[axle], cl->A[axle], mu, a, b, pa, &load);
		if (st == BC_OK && falling)
			*falling = load / cv->v->friction.tyres[axle] > bc_friction_peak_load(&cv->v->friction);
	} else {
		st = lock_root(cl, axle, mu, pa);
	}
	if (st != BC_OK)
		return st;
	*x = curve_forces(cv, *pa, f);
	/* An axle with no brake force "locks" only where its load vanishes (the
	 * rear lifting off): that is not a lock. */
	if (mu > 0 && !(f[axle] > 0))
		return BC_ENOROOT;
	return BC_OK;
}

static inline enum bc_status curve_lock(const struct curve_load *cl, int axle, double mu, double *pa, double *x)
{
	return curve_lock_f(cl, axle, mu, pa, x, NULL);
}

/* curve_lock without a load sensitivity on naxles axles (a constant where
 * inlined). */
static inline __attribute__((always_inline)) enum bc_status curve_lock_n(const struct curve_load *cl, int axle,
									   double mu, double *pa, double *x, int naxles)
{
	const struct bc_curve *cv = cl->cv;
	double f[BC_MAX_AXLES];
	enum bc_status st;

	if (!(mu >= 0) || axle < 0 || axle >= naxles)
		return BC_EINVAL;
	st = lock_root(cl, axle, mu, pa);
	if (st != BC_OK)
		return st;
	*x = curve_forces_n(cv, *pa, f, naxles, 1);
	if (mu > 0 && !(f[axle] > 0))
		return BC_ENOROOT; /* no brake force: see curve_lock_f */
	return BC_OK;
}

static inline __attribute__((always_inline)) enum bc_status curve_lock_pressure(const struct bc_curve *cv,
										  const struct bc_load *ld, int axle,
										  double mu, double *pa)
{
	/* curve_lock on the one axle's row; its force at the root alone */
	double t[BC_CURVE_MAX], A[BC_CURVE_MAX], hl;
	enum bc_status st;

	if (!(mu >= 0) || axle < 0 || axle >= cv->naxles)
		return BC_EINVAL;
	if (bc_is_combination(cv->v) || cv->v->friction.has_load) {
		struct curve_load cl;
		double x;

		curve_load_init(&cl, cv, ld, false);
		return curve_lock(&cl, axle, mu, pa, &x);
	}
	hl = ld->h_m / cv->v->wheelbase_m;
	if (cv->transfer) {
		support_shifts(cv, hl, t);
		lock_row(cv, ld, t, axle, A);
		st = pl_root(cv, cv->f[axle], A, mu, pa);
	} else {
		st = pl_root_row(cv, ld, hl, axle, mu, pa);
	}
	if (st != BC_OK)
		return st;
	if (mu > 0 && !(curve_axle_force(cv, axle, *pa) > 0))
		return BC_ENOROOT; /* no brake force: see curve_lock */
	return BC_OK;
}

enum bc_status bc_curve_lock_pressure(const struct bc_curve *cv, const struct bc_load *ld, int axle,
				      double mu, double *pa)
{
	return curve_lock_pressure(cv, ld, axle, mu, pa);
}

/* The single-call forms build the curve inline, the two-axle one unrolled. */
static __attribute__((noinline)) enum bc_status lock_pressure_any(const struct bc_vehicle *v,
								  const struct bc_load *ld, int axle, double mu,
								  double *pa)
{
	struct bc_curve cv;

	/* as efficiency_at_mu_any */
	switch (v->naxles) {
	case 3:
		curve_init_n(v, &cv, 3);
		break;
	case 4:
		curve_init_n(v, &cv, 4);
		break;
	case 5:
		curve_init_n(v, &cv, 5);
		break;
	case 6:
		curve_init_n(v, &cv, 6);
		break;
	default:
		curve_init_n(v, &cv, v->naxles);
	}
	return curve_lock_pressure(&cv, ld, axle, mu, pa);
}

enum bc_status bc_lock_pressure(const struct bc_vehicle *v, const struct bc_load *ld,
				int axle, double mu, double *pa)
{
	struct bc_curve cv;

	if (v->naxles != 2)
		return lock_pressure_any(v, ld, axle, mu, pa); /* out of line: see efficiency_at_mu_any */
	curve_init_n(v, &cv, 2);
	return curve_lock_pressure(&cv, ld, axle, mu, pa);
}

enum bc_status bc_pressure_for_force(const struct bc_vehicle *v, double force_n, double *pa)
{
	struct bc_curve cv;
	double A[BC_CURVE_MAX] = { 0 };
	int k;

	if (!(force_n >= 0))
		return BC_EINVAL;
	bc_curve_init(v, &cv);
	for (k = 0; k <= cv.n; k++)
		A[k] = force_n;
	return pl_root(&cv, cv.x, A, 1.0, pa);
}


/* efficiency_at with a load sensitivity (SPEC 4.17): an axle's efficiency is
 * X at its own lock over X at the ideal point, where every axle is at its
 * limit; any of them past the peak load makes the point null. */
static enum bc_status efficiency_at_sens(const struct curve_load *cl, double mu, struct bc_mu_point *out)
{
	struct bc_ideal_point ip;
	bool falling = false, beyond_liftoff = false, fall_axle[BC_MAX_AXLES];
	double xi = BC_NAN, xlim = 0;
	int i, lim = -1;

	out->mu = mu;
	out->rear_liftoff = false;
	out->falling_load = out->first_falling = false;
	if (bc_ideal_on_mu(cl->cv->v, cl->ld, mu, &ip, &falling) == BC_OK)
		xi = ip.front_force_n + ip.rear_force_n; /* else no efficiency, the locks still */
	for (i = 0; i < cl->cv->naxles; i++) {
		double pa, x;
		bool f = false;

		fall_axle[i] = false;
		out->lock_pressure_pa[i] = BC_NAN;
		out->efficiency_axle[i] = BC_NAN;
		if (curve_lock_f(cl, i, mu, &pa, &x, &f) != BC_OK)
			continue;
		if (x * cl->inv_w >= cl->z_lift) {
			beyond_liftoff = true;
			continue;
		}
		fall_axle[i] = f;
		falling |= f;
		out->lock_pressure_pa[i] = pa;
		out->efficiency_axle[i] = x / xi;
		if (lim < 0 || x < xlim) {
			lim = i;
			xlim = x;
		}
	}
	out->falling_load = falling;
	out->limiting = lim < 0 ? 0 : lim;
	if (lim < 0) {
		if (beyond_liftoff) {
			out->rear_liftoff = true;
			out->limiting = cl->cv->naxles - 1;
			out->z_max = cl->z_lift;
			out->efficiency = cl->z_lift / cl->inv_w / xi;
			return BC_OK;
		}
		out->efficiency = out->z_max = BC_NAN;
		return BC_ENOROOT;
	}
	out->first_falling = fall_axle[lim];
	out->efficiency = out->efficiency_axle[lim];
	out->z_max = xlim * cl->inv_w;
	return BC_OK;
}

/* efficiency_at at constant friction on naxles axles (a constant where
 * inlined). */
static inline __attribute__((always_inline)) enum bc_status efficiency_at_n(const struct curve_load *cl, double mu,
									      struct bc_mu_point *out, int naxles)
{
	/* the load's constants read once (out could alias them, as far as the
	 * compiler knows) */
	double z_lift = cl->z_lift, inv_w = cl->inv_w, w_over_n = cl->w_over_n;
	bool lifted = cl->lifted, beyond_liftoff = false;
	double zlim = 0, elim = 0;
	int i, lim = -1;

	out->mu = mu;
	out->rear_liftoff = false;
	out->falling_load = out->first_falling = false;
#pragma GCC unroll 8
	for (i = 0; i < naxles; i++) {
		double pa, x, z, e;

		out->lock_pressure_pa[i] = BC_NAN;
		out->efficiency_axle[i] = BC_NAN;
		if (curve_lock_n(cl, i, mu, &pa, &x, naxles) != BC_OK)
			continue;
		z = x * inv_w;
		if (z >= z_lift) {
			/* the lock would come only after the rear has lifted off:
			 * it does not happen (only the front can get there) */
			beyond_liftoff = true;
			continue;
		}
		out->lock_pressure_pa[i] = pa;
		/* X at the lock over X at the ideal point, mu (W + F_L) */
		e = lifted ? z * w_over_n / mu : z / mu;
		out->efficiency_axle[i] = e;
		/* the first to lock; on a tie the one ahead */
		if (lim < 0 || e < elim) {
			lim = i;
			zlim = z;
			elim = e;
		}
	}
	if (lim < 0) {
		if (beyond_liftoff) {
			/* No axle locks before the rear lifts off at z = a/h:
			 * that is the limit (the unloaded rear wheels). */
			out->rear_liftoff = true;
			out->limiting = naxles - 1;
			out->efficiency = z_lift / mu;
			out->z_max = out->efficiency * mu; /* as below: z_max is always efficiency x mu */
			if (cl->lifted) {
				out->efficiency *= cl->w_over_n;
				out->z_max = z_lift;
			}
			return BC_OK;
		}
		out->efficiency = out->z_max = BC_NAN;
		out->limiting = 0;
		return BC_ENOROOT;
	}
	out->limiting = lim;
	out->efficiency = elim;
	out->z_max = lifted ? zlim : elim * mu;
	return BC_OK;
}

static enum bc_status efficiency_at(const struct curve_load *cl, double mu, struct bc_mu_point *out)
{
	if (cl->sens)
		return efficiency_at_sens(cl, mu, out);
	if (cl->cv->naxles == 2)
		return efficiency_at_n(cl, mu, out, 2);
	return efficiency_at_n(cl, mu, out, cl->cv->naxles);
}

int bc_support_first_lock(const struct bc_vehicle *v, const struct bc_mu_point *p, int s)
{
	int j, first = -1;

	for (j = 0; j < v->naxles; j++)
		if (bc_axle_side(v, j) == s && !isnan(p->efficiency_axle[j]) &&
		    (first < 0 || p->efficiency_axle[j] < p->efficiency_axle[first]))
			first = j;
	return first;
}

double bc_support_efficiency(const struct bc_vehicle *v, const struct bc_mu_point *p, int s)
{
	int j = bc_support_first_lock(v, p, s);

	return j < 0 ? BC_NAN : p->efficiency_axle[j];
}

double bc_support_lock_pressure(const struct bc_vehicle *v, const struct bc_mu_point *p, int s)
{
	int j = bc_support_first_lock(v, p, s);

	return j < 0 ? BC_NAN : p->lock_pressure_pa[j];
}

enum bc_status bc_curve_efficiency_at_mu(const struct bc_curve *cv, const struct bc_load *ld, double mu,
					 struct bc_mu_point *out)
{
	struct curve_load cl;

	curve_load_init(&cl, cv, ld, false);
	return efficiency_at(&cl, mu, out);
}

/* bc_curve_init, curve_load_init and efficiency_at on naxles axles (a
 * constant where inlined). */
static inline __attribute__((always_inline)) enum bc_status efficiency_at_mu_n(const struct bc_vehicle *v,
									         const struct bc_load *ld, double mu,
									         struct bc_mu_point *out, int naxles)
{
	struct bc_curve cv;
	struct curve_load cl;

	curve_init_n(v, &cv, naxles);
	curve_load_init_n(&cl, &cv, ld, naxles, false);
	if (cl.sens)
		return efficiency_at_sens(&cl, mu, out);
	return efficiency_at_n(&cl, mu, out, naxles);
}

/* Any number of axles: out of line, so that the two-axle instance's code
 * stays together. */
static __attribute__((noinline)) enum bc_status efficiency_at_mu_any(const struct bc_vehicle *v,
								     const struct bc_load *ld, double mu,
								     struct bc_mu_point *out)
{
	/* each count its own instance: the loops fully unrolled */
	switch (v->naxles) {
	case 3:
		return efficiency_at_mu_n(v, ld, mu, out, 3);
	case 4:
		return efficiency_at_mu_n(v, ld, mu, out, 4);
	case 5:
		return efficiency_at_mu_n(v, ld, mu, out, 5);
	case 6:
		return efficiency_at_mu_n(v, ld, mu, out, 6);
	default:
		return efficiency_at_mu_n(v, ld, mu, out, v->naxles);
	}
}

enum bc_status bc_efficiency_at_mu(const struct bc_vehicle *v, const struct bc_load *ld,
				   double mu, struct bc_mu_point *out)
{
	if (v->naxles == 2)
		return efficiency_at_mu_n(v, ld, mu, out, 2);
	return efficiency_at_mu_any(v, ld, mu, out);
}

void bc_curve_efficiency_sweep(const struct bc_curve *cv, const struct bc_load *ld, const double *mu, size_t n,
			       struct bc_mu_point *out, enum bc_status *st)
{
	struct curve_load cl;
	size_t i;

	curve_load_init(&cl, cv, ld, true);
	for (i = 0; i < n; i++)
		st[i] = efficiency_at(&cl, mu[i], &out[i]);
}

/* The sweep's points at constant friction on naxles axles (a constant where
 * inlined: the Monte Carlo's hot loop, every lock inlined). */
static inline __attribute__((always_inline)) void zmax_sweep_n(const struct curve_load *cl, const double *mu, size_t n,
								double *efficiency, double *z_max, double *rear_first,
								int naxles)
{
	const struct bc_vehicle *v = cl->cv->v;
	size_t j;
	int i;

	for (j = 0; j < n; j++) {
		double zl = 0, m = mu[j];
		bool beyond = false;
		int lim = -1;

#pragma GCC unroll 8
		for (i = 0; i < naxles; i++) {
			double pa, x, z;

			if (curve_lock_n(cl, i, m, &pa, &x, naxles) != BC_OK)
				continue;
			z = x * cl->inv_w;
			if (z >= cl->z_lift) {
				beyond = true;
				continue;
			}
			/* bc_mu_point's rule without the divisions: z/mu is
			 * monotone in z, so z_i < z_lim decides e_i < e_lim unless
			 * the two round to one value */
			if (lim < 0 || (z < zl && (zl - z > 1e-14 * zl || z / m < zl / m))) {
				lim = i;
				zl = z;
			}
		}
		if (lim < 0) {
			efficiency[j] = beyond ? cl->z_lift / m : BC_NAN;
			z_max[j] = efficiency[j] * m;
			if (cl->lifted) {
				efficiency[j] *= cl->w_over_n;
				z_max[j] = beyond ? cl->z_lift : BC_NAN;
			}
			rear_first[j] = 0;
			continue;
		}
		efficiency[j] = cl->lifted ? zl * cl->w_over_n / m : zl / m;
		z_max[j] = cl->lifted ? zl : efficiency[j] * m;
		rear_first[j] = bc_axle_side(v, lim) == 1 ? 1 : 0;
	}
}

void bc_curve_zmax_sweep(const struct bc_curve *cv, const struct bc_load *ld, const double *mu, size_t n,
			 double *efficiency, double *z_max, double *rear_first)
{
	const struct bc_vehicle *v = cv->v;
	struct curve_load cl;
	size_t j;

	curve_load_init(&cl, cv, ld, true);
	if (cl.sens) {
		/* the load sensitivity's efficiency needs each point's ideal X */
		for (j = 0; j < n; j++) {
			struct bc_mu_point p;
			bool ok = efficiency_at_sens(&cl, mu[j], &p) == BC_OK && !p.falling_load;

			efficiency[j] = ok ? p.efficiency : BC_NAN;
			z_max[j] = ok ? p.z_max : BC_NAN;
			rear_first[j] = ok && !p.rear_liftoff && bc_axle_side(v, p.limiting) == 1 ? 1 : 0;
		}
		return;
	}
	if (cv->naxles == 2)
		zmax_sweep_n(&cl, mu, n, efficiency, z_max, rear_first, 2);
	else
		zmax_sweep_n(&cl, mu, n, efficiency, z_max, rear_first, cv->naxles);
}

double bc_fixed_share_eff_front(const struct bc_load *ld, double L, double phi, double mu)
{
	double den = phi - mu * ld->h_m / L;

	return den > 0 ? (ld->b_m / L) / den : BC_NAN;
}

double bc_fixed_share_eff_rear(const struct bc_load *ld, double L, double phi, double mu)
{
	double den = (1 - phi) + mu * ld->h_m / L;

	return den > 0 ? (ld->a_m / L) / den : BC_NAN;
}

double bc_pressure_both_locked(const struct bc_vehicle *v, const struct bc_load *ld)
{
	double p = BC_NAN, pj;
	int j;

	for (j = 0; j < v->naxles; j++)
		if (bc_lock_pressure(v, ld, j, 1.0, &pj) == BC_OK && !(pj <= p))
			p = pj;
	return p;
}

double bc_pressure_liftoff(const struct bc_vehicle *v, const struct bc_load *ld, double p_hi)
{
	struct bc_pressure_point pt;
	double lo = 0, hi = p_hi;
	int k;

	if (!(p_hi > 0) || bc_efficiency_at_pressure(v, ld, p_hi, &pt) == BC_OK)
		return BC_INF;
	/* the point's status turns at the lift-off: bisect to a relative 1e-12 */
	for (k = 0; k < 200 && hi - lo > 1e-12 * hi; k++) {
		double mid = 0.5 * (lo + hi);

		if (bc_efficiency_at_pressure(v, ld, mid, &pt) == BC_OK)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

enum bc_status bc_ideal_on_mu(const struct bc_vehicle *v, const struct bc_load *ld, double mu,
			      struct bc_ideal_point *out, bool *falling)
{
	double w = bc_load_weight(ld), hl = ld->h_m / v->wheelbase_m, c2 = 0, c1 = -1, c0 = 0, disc, x, q;
	double p[BC_MAX_AXLES], g[BC_MAX_AXLES], peak = bc_friction_peak_load(&v->friction);
	int j;

	*falling = false;
	if (!bc_friction_by_load(&v->friction))
		return bc_ideal_at(v, ld, mu * (w + ld->lift_n) / w, out);
	if (bc_is_combination(v) || nonzero(v->support_k_m[0]) || nonzero(v->support_k_m[1]))
		return BC_EINVAL;
	/* N_j = p_j + g_j X: share_j (W_s +- (h/L) X); sum_j mu (a N_j + b_j
	 * N_j^2) = X is c2 X^2 + c1 X + c0 = 0 */
	for (j = 0; j < v->naxles; j++) {
		const struct bc_axle *ax = &v->axle[j];
		double a, b;

		load_coeffs(v, j, &a, &b);
		p[j] = ax->share * ld->static_n[ax->support];
		g[j] = (ax->support == 0 ? 1 : -1) * ax->share * hl;
		c2 += mu * b * g[j] * g[j];
		c1 += mu * (a * g[j] + 2 * b * p[j] * g[j]);
		c0 += mu * (a * p[j] + b * p[j] * p[j]);
	}
	/* the root that is -c0/c1 as c2 -> 0 (constant friction) */
	disc = c1 * c1 - 4 * c2 * c0;
	if (!(disc >= 0) || !(c0 > 0))
		return BC_ENOROOT;
	q = -0.5 * (c1 - sqrt(disc)); /* c1 < 0 for a physical point */
	x = nonzero(q) ? c0 / q : BC_NAN;
	if (!(x > 0) || !isfinite(x))
		return BC_ENOROOT;
	out->z = x / w;
	out->front_load_n = out->rear_load_n = out->front_force_n = out->rear_force_n = 0;
	for (j = 0; j < v->naxles; j++) {
		double a, b, n = p[j] + g[j] * x;

		load_coeffs(v, j, &a, &b);
		out->axle_load_n[j] = n;
		out->axle_force_n[j] = mu * (a * n + b * n * n);
		if (v->axle[j].support == 0) {
			out->front_load_n += n;
			out->front_force_n += out->axle_force_n[j];
		} else {
			out->rear_load_n += n;
			out->rear_force_n += out->axle_force_n[j];
		}
		if (n / v->friction.tyres[j] > peak)
			*falling = true;
	}
	out->front_share = out->front_force_n / x;
	for (j = 0; j < v->naxles; j++)
		if (!(out->axle_load_n[j] > 0))
			return BC_ELIFTOFF;
	return BC_OK;
}
