/* Tolerance analysis (SPEC 4.11): a counter-based generator, truncated draws,
 * and one sample vehicle resolved exactly as the nominal one. */
#include <stdint.h>
#include <string.h>

#include "bc_core.h"

/* ---- generator ---- */

/* The SplitMix64 finaliser: a bijection of 64-bit words with full avalanche. */
static uint64_t mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
	return z ^ (z >> 31);
}

uint64_t bc_rng_u64(uint64_t seed, uint64_t sample, uint32_t path, uint32_t attempt)
{
	/* Three rounds over (seed, sample, path:attempt): each word is mixed in
	 * through a bijection, so distinct counters give unrelated outputs. */
	uint64_t h = mix64(seed + 0x9E3779B97F4A7C15u);

	h = mix64(h ^ (sample * 0xD1B54A32D192ED03u + 0x8CB92BA72F3D8DD7u));
	return mix64(h ^ (((uint64_t)path << 32 | attempt) * 0xAEF17502108EF2D9u + 0x632BE59BD9B4E019u));
}

double bc_rng_uniform(uint64_t seed, uint64_t sample, uint32_t path, uint32_t attempt)
{
	/* 53 bits, centred in their cell: strictly inside (0, 1) */
	return ((double)(bc_rng_u64(seed, sample, path, attempt) >> 11) + 0.5) * 0x1p-53;
}

/* Acklam's rational approximation of the inverse normal CDF (relative error
 * below 1.2e-9 over (0, 1)): one rational function, a log and a sqrt only in
 * the tails. */
double bc_norm_inv(double p)
{
	static const double a[] = { -3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
				    1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00 };
	static const double b[] = { -5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
				    6.680131188771972e+01,  -1.328068155288572e+01 };
	static const double c[] = { -7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
				    -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00 };
	static const double d[] = { 7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
				    3.754408661907416e+00 };
	const double lo = 0.02425;
	double q, r;

	if (!(p > 0 && p < 1))
		return p <= 0 && p >= 0 ? -BC_INF : p >= 1 && p <= 1 ? BC_INF : BC_NAN;
	if (p < lo || p > 1 - lo) {
		q = sqrt(-2 * log(p < lo ? p : 1 - p));
		r = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
		    ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
		return p < lo ? r : -r;
	}
	q = p - 0.5;
	r = q * q;
	return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
	       (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

static bool in_range(const struct bc_tolerance *t, double x)
{
	if (t->lo_open ? !(x > t->lo) : !(x >= t->lo))
		return false;
	return t->hi_open ? x < t->hi : x <= t->hi;
}

enum bc_status bc_tolerance_draw(const struct bc_tolerance *t, double nominal, uint64_t seed, uint64_t sample,
				 uint32_t path, double *x)
{
	uint32_t j;

	if (!(t->spread > 0)) {
		*x = nominal;
		return BC_OK;
	}
	/* truncated: a draw outside the physical range is drawn again with the
	 * next attempt counter; the nominal is inside, so at least about half of
	 * the draws are accepted and 64 attempts fail with probability < 1e-19 */
	for (j = 0; j < BC_TOL_ATTEMPTS; j++) {
		double u = bc_rng_uniform(seed, sample, path, j);
		double z = t->dist == BC_DIST_NORMAL ? bc_norm_inv(u) : 2 * u - 1;

		*x = nominal + t->spread * z;
		if (in_range(t, *x))
			return BC_OK;
	}
	return BC_ENOROOT;
}

/* ---- parameters ---- */

static double *param_ptr(struct bc_vehicle *v, struct bc_load *loads, double *fraction, enum bc_param_id p,
			 int i)
{
	struct bc_axle *ax = i >= 0 && i < v->naxles ? &v->axle[i] : &v->axle[0];
	struct bc_load *ld = &loads[i >= 0 && p != BC_P_UNIT_CG ? i : 0];

	switch (p) {
	case BC_P_WHEELBASE: return &v->wheelbase_m;
	case BC_P_TIRE_RADIUS: return &ax->tire_radius_m;
	case BC_P_LOAD_MASS: return &ld->mass_kg;
	case BC_P_LOAD_FRONT: return &ld->static_n[0];
	case BC_P_LOAD_FRONT_FRACTION: return &fraction[i >= 0 ? i : 0];
	case BC_P_LOAD_CG: return &ld->h_m;
	case BC_P_GAIN: return &ax->gain_m3;
	case BC_P_PAD_FRICTION: return &ax->pad_friction;
	case BC_P_PISTON_DIAMETER: return &ax->piston_diameter_m;
	case BC_P_EFFECTIVE_RADIUS: return &ax->effective_radius_m;
	case BC_P_BRAKE_FACTOR: return &ax->brake_factor;
	case BC_P_PUSHOUT: return &ax->pushout_pa;
	case BC_P_SHOE_E: return &ax->shoes.e_m;
	case BC_P_SHOE_M: return &ax->shoes.m_m;
	case BC_P_SHOE_N: return &ax->shoes.n_m;
	case BC_P_SHOE_MU: return &ax->shoes.lining_mu;
	case BC_P_KNEE: return &v->valve.knee_pa;
	case BC_P_SLOPE: return &v->valve.slope;
	case BC_P_CUT_IN: return &v->valve.cut_in_z;
	case BC_P_WET_ROAD: return &v->wet_road_valve;
	case BC_P_LOAD_TRANSFER: return &ax->transfer_c;
	case BC_P_UNIT_CG: return &loads[i / BC_MAX_UNITS].unit_cg_h_m[i % BC_MAX_UNITS];
	case BC_P_BAR_SHARE: return &v->hyd.bar.front_share;
	case BC_P_BAR_FRONT_MC: return &v->hyd.bar.front_mc_m;
	case BC_P_BAR_REAR_MC: return &v->hyd.bar.rear_mc_m;
	case BC_P_AERO_BALANCE: return &v->aero.balance;
	case BC_P_DOWNFORCE: return &v->aero.df_value;
	case BC_P_DRAG_HEIGHT: return &v->aero.drag_height_m;
	case BC_P_FRICTION_SENS: return &v->friction.sensitivity;
	case BC_P_TH_MASS: return &v->thermal[i >= 0 && i < v->naxles ? i : 0].mass_kg;
	case BC_P_TH_C: return &v->thermal[i >= 0 && i < v->naxles ? i : 0].specific_heat;
	case BC_P_TH_GAMMA: return &v->thermal[i >= 0 && i < v->naxles ? i : 0].heat_partition;
	case BC_P_TH_HA: return &v->thermal[i >= 0 && i < v->naxles ? i : 0].hA_w_per_k;
	case BC_P_TH_EMISSIVITY: return &v->thermal[i >= 0 && i < v->naxles ? i : 0].emissivity;
	}
	return &v->wheelbase_m;
}

static bool param_is_axle(enum bc_param_id p)
{
	return p >= BC_P_GAIN && p <= BC_P_SHOE_MU;
}

/* A brake's thermal key (SPEC 4.16): indexed by the axle, nothing derived. */
static bool param_is_thermal(enum bc_param_id p)
{
	return p >= BC_P_TH_MASS && p <= BC_P_TH_EMISSIVITY;
}

static bool param_is_load(enum bc_param_id p)
{
	return p == BC_P_WHEELBASE || (p >= BC_P_LOAD_MASS && p <= BC_P_LOAD_CG) || p == BC_P_UNIT_CG;
}

double bc_mc_nominal(const struct bc_mc_model *m, const struct bc_tolerance *t)
{
	struct bc_vehicle v = *m->v;
	struct bc_load loads[BC_MC_MAX_LOADS];
	double fraction[BC_MC_MAX_LOADS];
	size_t n = m->v->nloads < BC_MC_MAX_LOADS ? m->v->nloads : BC_MC_MAX_LOADS;

	memcpy(loads, m->v->loads, n * sizeof loads[0]);
	memcpy(fraction, m->front_fraction, n * sizeof fraction[0]);
	if (t->param == BC_P_TIRE_RADIUS && t->index < 0)
		return v.axle[BC_FRONT].tire_radius_m;
	if (t->index >= (t->param == BC_P_UNIT_CG ? (int)n * BC_MAX_UNITS : (int)n) &&
	    !(param_is_axle(t->param) || param_is_thermal(t->param) || t->param == BC_P_TIRE_RADIUS ||
	      t->param == BC_P_LOAD_TRANSFER))
		return BC_NAN;
	return *param_ptr(&v, loads, fraction, t->param, t->index);
}

enum bc_status bc_mc_model_check(const struct bc_mc_model *m)
{
	size_t k;

	if (!m->v || m->v->nloads > BC_MC_MAX_LOADS)
		return BC_EINVAL;
	for (k = 0; k < m->ntol; k++) {
		const struct bc_tolerance *t = &m->tol[k];
		int lim = param_is_axle(t->param) || param_is_thermal(t->param) || t->param == BC_P_TIRE_RADIUS ||
					  t->param == BC_P_LOAD_TRANSFER
				  ? m->v->naxles
			: t->param == BC_P_UNIT_CG ? (int)m->v->nloads * BC_MAX_UNITS
			: param_is_load(t->param) && t->param != BC_P_WHEELBASE ? (int)m->v->nloads : 1;

		if (!(t->spread >= 0) || !isfinite(t->spread) || t->index >= lim ||
		    (t->index < 0 && t->param != BC_P_TIRE_RADIUS) || !in_range(t, t->nominal) ||
		    !(t->nominal >= bc_mc_nominal(m, t) && t->nominal <= bc_mc_nominal(m, t)))
			return BC_EINVAL;
		if (t->param == BC_P_LOAD_FRONT_FRACTION && isnan(m->front_fraction[t->index]))
			return BC_EINVAL;
	}
	return BC_OK;
}

enum bc_status bc_mc_sample(const struct bc_mc_model *m, uint64_t sample, struct bc_vehicle *v,
			    struct bc_load *loads)
{
	*v = *m->v;
	memcpy(loads, m->v->loads, m->v->nloads * sizeof loads[0]);
	v->loads = loads;
	return bc_mc_sample_again(m, sample, v, loads);
}

enum bc_status bc_mc_sample_again(const struct bc_mc_model *m, uint64_t sample, struct bc_vehicle *v,
				  struct bc_load *loads)
{
	double fraction[BC_MC_MAX_LOADS];
	bool loads_moved = false, transfer_moved = false, axle_moved[BC_MAX_AXLES] = { false, false };
	bool bar_moved = false, aero_moved = false;
	size_t k, n = m->v->nloads;
	int i;

	/* every value a tolerance moves is written below and every value derived
	 * from one is derived again, so what an earlier sample left is harmless */
	memcpy(fraction, m->front_fraction, n * sizeof fraction[0]);
	for (k = 0; k < m->ntol; k++) {
		const struct bc_tolerance *t = &m->tol[k];
		double x;

		if (bc_tolerance_draw(t, t->nominal, m->seed, sample, (uint32_t)k, &x) != BC_OK)
			return BC_ENOROOT;
		if (t->param == BC_P_TIRE_RADIUS && t->index < 0) {
			for (i = 0; i < v->naxles; i++)
				v->axle[i].tire_radius_m = x;
			continue;
		}
		*param_ptr(v, loads, fraction, t->param, t->index) = x;
		if (t->param == BC_P_LOAD_TRANSFER && t->index + 1 < v->naxles) {
			v->axle[t->index + 1].transfer_c = -x; /* c = (+C, -C) */
			transfer_moved = true;
		}
		loads_moved |= param_is_load(t->param);
		bar_moved |= t->param >= BC_P_BAR_SHARE && t->param <= BC_P_BAR_REAR_MC;
		aero_moved |= t->param == BC_P_AERO_BALANCE || t->param == BC_P_DOWNFORCE;
		if (param_is_axle(t->param))
			axle_moved[t->index] = true;
	}
	if (loads_moved && bc_is_combination(v))
		for (k = 0; k < n; k++) {
			/* a combination's per-unit loads: the balance gives the rest */
			double an[BC_MAX_AXLES], us[2 * BC_MAX_UNITS];

			bc_combination_static(v, &loads[k], an, us, NULL);
			if (!(us[0] > 0 && us[1] > 0))
				return BC_EINVAL;
			loads[k].static_n[0] = us[0];
			loads[k].static_n[1] = us[1];
			loads[k].h_m = loads[k].unit_cg_h_m[0];
		}
	else if (loads_moved)
		for (k = 0; k < n; k++) {
			/* what the file gave stays given: a fraction of the drawn
			 * weight, or the axle load itself */
			if (!isnan(fraction[k]))
				loads[k].static_n[0] = fraction[k] * bc_load_weight(&loads[k]);
			if (bc_load_resolve(&loads[k], v->wheelbase_m) != BC_OK)
				return BC_EINVAL;
		}
	if (bar_moved) {
		/* the bar's rear pressure ratio and equivalent bore again (SPEC 4.17) */
		struct bc_hydraulics *h = &v->hyd;
		double s = h->bar.front_share, af = bc_piston_area(1, h->bar.front_mc_m);
		double ar = bc_piston_area(1, h->bar.rear_mc_m);

		h->bar.k = (1 - s) * af / (s * ar);
		h->mc_diameter_m = h->bar.front_mc_m / sqrt(s);
	}
	if (aero_moved) {
		/* one number's downforce split by its balance again */
		double kk = v->aero.df_value * v->aero.df_to_k;

		v->aero.lift_k[0] = v->aero.balance * kk;
		v->aero.lift_k[1] = kk - v->aero.lift_k[0];
	}
	if (v->friction.has_load) {
		/* no static tyre load past the peak of mu N (SPEC 4.17) */
		double peak = bc_friction_peak_load(&v->friction), an[BC_MAX_AXLES];

		for (k = 0; k < n; k++) {
			bc_static_axle_loads(v, &loads[k], an);
			for (i = 0; i < v->naxles; i++)
				if (an[i] / v->friction.tyres[i] > peak)
					return BC_EINVAL;
		}
	}
	if (transfer_moved && bc_is_combination(v))
		bc_units_transfer(v);
	else if (transfer_moved)
		bc_supports_transfer(v);
	for (i = 0; i < v->naxles; i++) {
		struct bc_axle *ax = &v->axle[i];

		if (!axle_moved[i] || ax->type == BC_BRAKE_GAIN || ax->type == BC_BRAKE_SCAM)
			continue;
		if (!m->brake_factor_given[i])
			ax->brake_factor = BC_NAN; /* derived again from pad or shoes */
		if (bc_axle_resolve(ax) != BC_OK)
			return BC_EINVAL;
	}
	return BC_OK; /* a drawn gain is >= 0: its range says so */
}

/* ---- order statistics ---- */

void bc_hist_range_set(struct bc_hist_range *r, double lo, double hi, int nbins)
{
	r->lo = lo;
	r->nbins = nbins;
	r->inv_width = hi > lo ? nbins / (hi - lo) : 0;
}

double bc_select_kth(double *a, size_t n, size_t k)
{
	ptrdiff_t l = 0, m = (ptrdiff_t)n - 1, kk = (ptrdiff_t)k;

	/* Wirth's selection (Algorithms + Data Structures = Programs, 1976);
	 * k is 0-based; the array is reordered */
	if (n == 0 || k >= n)
		return BC_NAN;
	while (l < m) {
		double x = a[kk];
		ptrdiff_t i = l, j = m;

		do {
			while (a[i] < x)
				i++;
			while (x < a[j])
				j--;
			if (i <= j) {
				double t = a[i];

				a[i] = a[j];
				a[j] = t;
				i++;
				j--;
			}
		} while (i <= j);
		if (j < kk)
			l = i;
		if (kk < i)
			m = j;
	}
	return a[kk];
}

/* ---- deceleration demand (lockup risk) ---- */

enum bc_status bc_lognormal_fit(double z1, double p1, double z2, double p2, double *median, double *sigma)
{
	/* P(Z > z) = p: ln z = ln median + sigma * Phi^-1(1 - p) at both points */
	double q1 = bc_norm_inv(1 - p1), q2 = bc_norm_inv(1 - p2);

	if (!(z1 > 0) || !(z2 > z1) || !(p1 > p2) || !(p2 > 0) || !(p1 < 1))
		return BC_EINVAL;
	*sigma = (log(z2) - log(z1)) / (q2 - q1);
	*median = exp(log(z1) - *sigma * q1);
	return *sigma > 0 && isfinite(*median) ? BC_OK : BC_EINVAL;
}
