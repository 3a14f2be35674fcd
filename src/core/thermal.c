/* Brake temperatures and fade (SPEC 4.16): the lumped rotor of each axle on
 * the core's Dormand-Prince step, the work and heat integrals as extra
 * components, the pressure that holds a force with faded gains exact by the
 * installed curve's segments, and the Duhamel surface estimate. */
#include <math.h>
#include <string.h>

#include "bc_core.h"
#include "bc_thermal.h"
#include "bc_grid.h"

double bc_thermal_gamma_pad(const struct bc_thermal *th)
{
	double rotor = th->density * th->specific_heat * th->conductivity;
	double pad = th->pad_density * th->pad_specific_heat * th->pad_conductivity;

	if (!th->has_pad || !(th->density > 0) || !(th->conductivity > 0) || !(rotor > 0) || !(pad > 0))
		return BC_NAN;
	return 1 / (1 + sqrt(pad / rotor));
}

double bc_thermal_ha(const struct bc_thermal *th, double speed_mps)
{
	double re, h;

	switch (th->conv) {
	case BC_CONV_HA: return th->hA_w_per_k;
	case BC_CONV_H: return th->h_w_per_m2k * th->conv_area_m2;
	case BC_CONV_CORRELATION:
		re = fabs(speed_mps) * th->diameter_m / BC_AIR_NU;
		h = 0.04 * (BC_AIR_K / th->diameter_m) * pow(re, 0.8);
		return fmax(th->h_still_w_per_m2k, h) * th->conv_area_m2;
	default: return 0.0;
	}
}

double bc_fade_value(const struct bc_thermal *th, double temp_k)
{
	int n = th->nfade, i;

	if (n <= 0)
		return 1.0;
	if (!(temp_k > th->fade_t_k[0]))
		return th->fade_v[0];
	for (i = 1; i < n; i++)
		if (temp_k <= th->fade_t_k[i]) {
			double u = (temp_k - th->fade_t_k[i - 1]) / (th->fade_t_k[i] - th->fade_t_k[i - 1]);

			return th->fade_v[i - 1] + u * (th->fade_v[i] - th->fade_v[i - 1]);
		}
	return th->fade_v[n - 1];
}

/* The brake factor (or S-cam gain) at a lining friction, by the brake's own
 * formula; its nominal friction in *mu0. */
static enum bc_status cstar_at(const struct bc_axle *ax, double mu, double *cs, double *mu0)
{
	struct bc_shoes sh;
	struct bc_scam sc;

	switch (ax->type) {
	case BC_BRAKE_DISC:
		if (!(ax->pad_friction > 0))
			return BC_EINVAL;
		*mu0 = ax->pad_friction;
		*cs = bc_disc_brake_factor(mu);
		return BC_OK;
	case BC_BRAKE_DRUM:
		if (!ax->has_shoes)
			return BC_EINVAL;
		sh = ax->shoes;
		*mu0 = sh.lining_mu;
		sh.lining_mu = mu;
		return bc_drum_brake_factor(&sh, cs);
	case BC_BRAKE_SCAM:
		if (!ax->has_scam)
			return BC_EINVAL;
		sc = ax->scam;
		*mu0 = sc.lining_mu;
		sc.lining_mu = mu;
		return bc_scam_gain(&sc, cs);
	default: return BC_EINVAL;
	}
}

enum bc_status bc_fade_factor(const struct bc_axle *ax, const struct bc_thermal *th, double temp_k, double *factor)
{
	double mu, c, c0, mu0;
	enum bc_status st;

	if (!th->fade_friction) {
		*factor = bc_fade_value(th, temp_k);
		return BC_OK;
	}
	mu = bc_fade_value(th, temp_k);
	st = cstar_at(ax, mu, &c, &mu0);
	if (st != BC_OK)
		return st;
	st = cstar_at(ax, mu0, &c0, &mu0);
	if (st != BC_OK || !(c0 > 0) || !(c >= 0) || !isfinite(c))
		return BC_EINVAL;
	*factor = c / c0;
	return BC_OK;
}

static bool braked(const struct bc_vehicle *v, int j)
{
	return v->axle[j].count > 0 && v->axle[j].gain_m3 > 0;
}

bool bc_vehicle_has_thermal(const struct bc_vehicle *v)
{
	int j, nb = 0;

	for (j = 0; j < v->naxles; j++) {
		if (!braked(v, j))
			continue;
		nb++;
		if (!v->thermal[j].present || !(v->thermal[j].mass_kg > 0) || !(v->thermal[j].specific_heat > 0))
			return false;
	}
	return nb > 0;
}

double bc_thermal_series(double r0, double dT, double beta, int n)
{
	return r0 * exp(-(n - 1) * beta) + dT * (1 - exp(-n * beta)) / (1 - exp(-beta));
}

/* ---- the run ---- */

/* The application pressure at which the faded axles give force fb (exact on
 * the installed curve's segments; the last ray extended); inf where no
 * pressure does. */
static double pressure_for(const struct bc_th_run *r, const double *kf, double fb)
{
	double s0 = 0, s1;
	int k, j;

	for (j = 0; j < r->n; j++)
		s0 += kf[j] * r->f_break[0][j];
	if (fb <= s0)
		return 0.0;
	for (k = 1; k <= r->nbreak; k++) {
		s1 = 0;
		for (j = 0; j < r->n; j++)
			s1 += kf[j] * r->f_break[k][j];
		if (s1 >= fb || k == r->nbreak) {
			double p;

			if (!(s1 > s0))
				return BC_INF;
			p = r->p_break[k - 1] + (r->p_break[k] - r->p_break[k - 1]) * (fb - s0) / (s1 - s0);
			return isfinite(p) ? p : BC_INF;
		}
		s0 = s1;
	}
	return BC_INF;
}

/* Each axle's gain factor at the state's temperatures. */
static void gain_factors(struct bc_th_run *r, const double *x, double *kf)
{
	int j;

	for (j = 0; j < r->n; j++) {
		kf[j] = 1.0;
		if (r->o.fade && r->v->thermal[j].present && r->v->thermal[j].nfade > 0 &&
		    bc_fade_factor(&r->v->axle[j], &r->v->thermal[j], x[BC_TH_T(r->n, j)], &kf[j]) != BC_OK) {
			r->fade_error = true;
			kf[j] = 1.0;
		}
	}
}

/* The share of full force at time t of an application: a ramp (4.7), or a
 * step at the clearance time, taken on the side of it the present step
 * lies (its start r->t_step), so that no step straddles a jump. */
static double ramp_factor(const struct bc_th_run *r, const struct bc_response *rs, double t)
{
	if (!(rs->rise_s > 0))
		return r->t_step - r->onset >= rs->clearance_s - 1e-12 ? 1.0 : 0.0;
	return bc_response_factor(rs, t - r->onset);
}

/* The axle brake forces at (t, x) in the present phase; the application
 * pressure in *pa. */
static void brake_forces(struct bc_th_run *r, double t, const double *x, double *f, double *pa)
{
	double kf[BC_MAX_AXLES], f0[BC_MAX_AXLES], p = 0, fb;
	int j;

	for (j = 0; j < r->n; j++)
		f[j] = 0;
	*pa = 0;
	if (r->phase != BC_TH_APPLY && r->phase != BC_TH_DESCENT)
		return;
	gain_factors(r, x, kf);
	if (r->phase == BC_TH_APPLY && r->ctrl != BC_TH_PRESSURE && r->o.fixed_shares) {
		fb = r->ctrl == BC_TH_DECEL ? r->mass_eff_kg * r->ctrl_value : r->ctrl_value;
		*pa = BC_NAN;
		for (j = 0; j < r->n; j++)
			f[j] = ramp_factor(r, &r->o.resp[j], t) * kf[j] * r->o.share[j] * fb;
		return;
	}
	if (r->phase == BC_TH_APPLY && r->ctrl == BC_TH_PRESSURE) {
		p = r->ctrl_value;
	} else {
		fb = r->phase == BC_TH_DESCENT ? r->need_n
		     : r->ctrl == BC_TH_DECEL  ? r->mass_eff_kg * r->ctrl_value
					       : r->ctrl_value;
		p = pressure_for(r, kf, fb);
		if (p > r->o.p_max_pa) {
			p = r->o.p_max_pa;
			r->limited = true;
		}
	}
	*pa = p;
	bc_axle_forces(r->v, p, f0);
	for (j = 0; j < r->n; j++) {
		double ramp = r->phase == BC_TH_APPLY ? ramp_factor(r, &r->o.resp[j], t) : 1.0;

		f[j] = ramp * kf[j] * f0[j];
	}
}

struct terms {
	double roll, drag, drive, grade;
};

static void road_terms(const struct bc_th_run *r, double speed, struct terms *tm)
{
	const struct bc_vehicle *v = r->v;
	double lift = r->o.aero ? (v->aero.lift_k[0] + v->aero.lift_k[1]) * speed * speed : 0.0;
	double fd[BC_MAX_AXLES];

	tm->roll = r->o.rolling ? (v->rolling_resistance + v->rolling_f2_s2pm2 * speed * speed) *
					  (r->weight_n * r->cos_th + lift)
				: 0.0;
	tm->drag = r->o.aero ? v->drag_c_kg_per_m * speed * speed : 0.0;
	tm->drive = r->o.gear > 0 ? bc_driveline_forces(v, r->o.gear, speed, fd) : 0.0;
	tm->grade = r->weight_n * r->sin_th;
}

static void deriv(const void *ctx, double t, const double *x, double *dx)
{
	struct bc_th_run *r = (struct bc_th_run *)ctx; /* the phase's flags are set from here */
	const struct bc_vehicle *v = r->v;
	double f[BC_MAX_AXLES], pa, sum = 0, speed;
	struct terms tm;
	int j, n = r->n;

	brake_forces(r, t, x, f, &pa);
	for (j = 0; j < n; j++)
		sum += f[j];
	speed = r->phase == BC_TH_APPLY ? x[BC_TH_V] : r->speed_const;
	for (j = 0; j < BC_TH_NFIX + 5 * n; j++)
		dx[j] = 0;
	dx[BC_TH_S] = speed;
	if (r->phase == BC_TH_APPLY || r->phase == BC_TH_DESCENT) {
		road_terms(r, speed, &tm);
		if (r->phase == BC_TH_APPLY)
			dx[BC_TH_V] = -(sum + tm.roll + tm.grade + tm.drag + tm.drive) / r->mass_eff_kg;
		dx[BC_TH_E_ROLL] = tm.roll * speed;
		dx[BC_TH_E_DRAG] = tm.drag * speed;
		dx[BC_TH_E_DRIVE] = tm.drive * speed;
		dx[BC_TH_E_POT] = -tm.grade * speed;
		dx[BC_TH_E_RET] = r->phase == BC_TH_DESCENT ? r->retarder_n * speed : 0.0;
	}
	for (j = 0; j < n; j++) {
		const struct bc_thermal *th = &v->thermal[j];
		double temp = x[BC_TH_T(n, j)], q = 0, conv = 0, rad = 0;

		dx[BC_TH_W(n, j)] = f[j] * speed;
		if (!th->present)
			continue;
		if (v->axle[j].count > 0)
			q = th->heat_partition * (1 - r->o.slip) * f[j] * speed / v->axle[j].count;
		conv = bc_thermal_ha(th, speed) * (temp - r->o.ambient_k);
		if (th->emissivity > 0) {
			double t2 = temp * temp, a2 = r->o.ambient_k * r->o.ambient_k;

			rad = th->emissivity * BC_SIGMA_SB * th->rad_area_m2 * (t2 * t2 - a2 * a2);
		}
		dx[BC_TH_T(n, j)] = (q - conv - rad) / (th->mass_kg * th->specific_heat);
		dx[BC_TH_Q(n, j)] = q;
		dx[BC_TH_C(n, j)] = conv;
		dx[BC_TH_R(n, j)] = rad;
	}
}

void bc_th_opts_default(struct bc_th_opts *o, const struct bc_vehicle *v, const struct bc_load *ld)
{
	int j;

	memset(o, 0, sizeof *o);
	o->ld = ld;
	o->ambient_k = v->ambient_k;
	for (j = 0; j < v->naxles && j < BC_MAX_AXLES; j++) {
		o->initial_k[j] = v->ambient_k;
		o->resp[j] = v->axle[j].response;
	}
	o->fade = o->aero = o->rolling = true;
	o->p_max_pa = BC_INF;
}

enum bc_status bc_th_init(struct bc_th_run *r, const struct bc_vehicle *v, const struct bc_th_opts *o)
{
	struct bc_curve cv;
	double cth;
	int k, j;

	memset(r, 0, sizeof *r);
	if (!o->ld || !(o->slip >= 0 && o->slip < 1) || !(o->ambient_k > 0) || v->naxles > BC_MAX_AXLES ||
	    BC_TH_NFIX + 5 * v->naxles > BC_ODE_MAX)
		return BC_EINVAL;
	r->v = v;
	r->o = *o;
	if (!(r->o.rtol > 0))
		r->o.rtol = 1e-10;
	if (!(r->o.p_max_pa > 0))
		r->o.p_max_pa = BC_INF;
	r->n = v->naxles;
	r->mass_eff_kg = v->rotating_mass_factor * o->ld->mass_kg;
	r->weight_n = bc_load_weight(o->ld);
	cth = 1 / sqrt(1 + o->grade * o->grade);
	r->cos_th = cth;
	r->sin_th = o->grade * cth;
	bc_curve_init(v, &cv);
	r->nbreak = cv.n;
	for (k = 0; k <= cv.n; k++) {
		r->p_break[k] = cv.p[k];
		bc_axle_forces(v, cv.p[k], r->f_break[k]);
	}
	for (j = 0; j < r->n; j++) {
		if (!(o->initial_k[j] > 0))
			return BC_EINVAL;
		r->x[BC_TH_T(r->n, j)] = o->initial_k[j];
		r->temp_max_k[j] = o->initial_k[j];
	}
	r->k_row = 0;
	r->t_row = o->every_s > 0 ? o->rows_from : BC_INF;
	r->h = 1e-3;
	return BC_OK;
}

static void state_row(struct bc_th_run *r, double t, const double *x, struct bc_th_row *row)
{
	double f[BC_MAX_AXLES], pa;
	int j;

	r->t_step = t;
	brake_forces(r, t, x, f, &pa);
	row->t = t;
	row->speed = r->phase == BC_TH_APPLY ? x[BC_TH_V] : r->speed_const;
	row->distance = x[BC_TH_S];
	row->brake_force = 0;
	for (j = 0; j < r->n; j++) {
		row->brake_force += f[j];
		row->temp_k[j] = x[BC_TH_T(r->n, j)];
	}
}

/* k every as a decimal (0.3, not 0.30000000000000004; SPEC 4.18). */
static double row_offset(double every, double k)
{
	return bc_decimal_multiple(every, (long)k);
}

void bc_th_emit_row(struct bc_th_run *r)
{
	struct bc_th_row row;

	if (!r->on_row || (r->rows_out && !(r->t > r->t_last_row)))
		return;
	if (r->rows_capped)
		return;
	state_row(r, r->t, r->x, &row);
	r->on_row(r->row_ctx, &row);
	r->rows_out = true;
	r->t_last_row = r->t;
	if (r->rows_left > 0 && --r->rows_left == 0) {
		r->rows_capped = true; /* no more rows: steps no longer end on their times */
		r->t_row = BC_INF;
		return;
	}
	/* the next row: rows_from + k every, k the first past this time (never
	 * an accumulated sum, and no loop however small every is) */
	if (r->o.every_s > 0) {
		double k = floor((r->t - r->o.rows_from) / r->o.every_s) + 1;

		if (k <= r->k_row)
			k = r->k_row + 1;
		r->k_row = k;
		r->t_row = r->o.rows_from + row_offset(r->o.every_s, k);
		if (!(r->t_row > r->t)) /* every below the spacing of doubles at t */
			r->t_row = BC_INF;
	}
}

static void record(struct bc_th_run *r)
{
	double f[BC_MAX_AXLES], pa, speed;
	size_t i;
	int j;

	if (!r->rec || r->rec->n >= BC_TH_REC_MAX)
		return;
	r->t_step = r->t;
	brake_forces(r, r->t, r->x, f, &pa);
	speed = r->phase == BC_TH_APPLY ? r->x[BC_TH_V] : r->speed_const;
	i = r->rec->n++;
	r->rec->t[i] = r->t;
	for (j = 0; j < r->n; j++)
		r->rec->fv[j][i] = f[j] * speed;
}

/* The times the present phase's forces kink (ramp ends): a step ends on each. */
static double next_kink(const struct bc_th_run *r, double t)
{
	double best = BC_INF;
	int j;

	if (r->phase != BC_TH_APPLY)
		return best;
	for (j = 0; j < r->n; j++) {
		double k1 = r->onset + r->o.resp[j].clearance_s, k2 = k1 + r->o.resp[j].rise_s;

		if (k1 > t + 1e-12 && k1 < best)
			best = k1;
		if (k2 > t + 1e-12 && k2 < best)
			best = k2;
	}
	return best;
}

static void accept(struct bc_th_run *r, double t, const double *xn)
{
	int j;

	r->t = t;
	memcpy(r->x, xn, sizeof r->x);
	for (j = 0; j < r->n; j++)
		if (xn[BC_TH_T(r->n, j)] > r->temp_max_k[j])
			r->temp_max_k[j] = xn[BC_TH_T(r->n, j)];
	record(r);
	if (r->on_row && t >= r->t_row - 1e-9 * fmax(1, fabs(t)))
		bc_th_emit_row(r); /* (and the next row's time) */
}

/* One adaptive step of at most h_lim from the state: the accepted length. */
static double try_step(struct bc_th_run *r, double h_lim, double *xn)
{
	double atol[BC_ODE_MAX], err, h;
	size_t nx = (size_t)(BC_TH_NFIX + 5 * r->n), i;

	for (i = 0; i < nx; i++)
		atol[i] = 1e-9;
	r->t_step = r->t;
	for (;;) {
		h = fmin(r->h, h_lim);
		if (r->h_max > 0)
			h = fmin(h, r->h_max);
		err = bc_dp45_step(deriv, r, r->t, r->x, nx, h, atol, xn);
		for (i = 0; i < nx; i++)
			if (!isfinite(xn[i]))
				err = BC_INF; /* (the norm's fmax passes a NaN by) */
		if (!(err <= r->o.rtol) && h < 1e-12 * fmax(1, fabs(r->t))) {
			r->stiff = true; /* the tolerance cannot be met: no silent blow-up */
			return h;
		}
		if (err <= r->o.rtol) {
			double g = err > 0 ? 0.9 * pow(r->o.rtol / err, 0.2) : 5;

			/* the error control's step, not the cut one */
			if (h >= r->h * 0.999 || g < 1)
				r->h = h * fmin(5, fmax(0.2, g));
			return h;
		}
		r->h = h * (isfinite(err) ? fmax(0.1, 0.9 * pow(r->o.rtol / err, 0.2)) : 0.1);
	}
}

/* Integrate the present phase to time t_end (a constant-speed phase) or,
 * in an application, until the speed falls to v_stop (then *hit is set).
 * Steps end on kinks and row times. */
static enum bc_status advance(struct bc_th_run *r, double t_end, double v_stop, bool *hit)
{
	double xn[BC_ODE_MAX];
	long steps = 0;

	if (hit)
		*hit = false;
	while (r->t < t_end) {
		double target = fmin(t_end, fmin(next_kink(r, r->t), r->on_row ? r->t_row : BC_INF)), lim, h;

		if (!(target > r->t))
			target = t_end;
		lim = target - r->t;
		if (++steps > 20000000L)
			return BC_ENOSTOP;
		h = try_step(r, lim, xn);
		if (r->stiff)
			return BC_ENOROOT;
		if (r->phase == BC_TH_APPLY && xn[BC_TH_V] <= v_stop) {
			/* the event: a step that ends at v_stop by the secant on h */
			double ha = 0, va = r->x[BC_TH_V], hb = h, vb = xn[BC_TH_V], hm, x2[BC_ODE_MAX];
			double atol[BC_ODE_MAX];
			size_t nx = (size_t)(BC_TH_NFIX + 5 * r->n), i;
			int it;

			for (i = 0; i < nx; i++)
				atol[i] = 1e-9;
			memcpy(x2, xn, sizeof x2);
			hm = hb;
			for (it = 0; it < 60; it++) {
				double vm;

				hm = ha + (hb - ha) * (va - v_stop) / (va - vb);
				if (!(hm > ha && hm < hb))
					hm = 0.5 * (ha + hb);
				bc_dp45_step(deriv, r, r->t, r->x, nx, hm, atol, x2);
				vm = x2[BC_TH_V];
				if (fabs(vm - v_stop) <= 1e-13 * fmax(1, fabs(v_stop)) || hb - ha < 1e-15)
					break;
				if (vm > v_stop) {
					ha = hm;
					va = vm;
				} else {
					hb = hm;
					vb = vm;
				}
			}
			x2[BC_TH_V] = v_stop;
			accept(r, r->t + hm, x2);
			if (hit)
				*hit = true;
			return BC_OK;
		}
		/* a step to the limit ends on it exactly (a row's k every, a kink) */
		accept(r, h >= lim ? target : r->t + h, xn);
	}
	return BC_OK;
}

static void row_due(struct bc_th_run *r);

enum bc_status bc_th_cruise(struct bc_th_run *r, double speed_mps, double t_until)
{
	if (!(speed_mps >= 0))
		return BC_EINVAL;
	r->phase = BC_TH_CRUISE;
	r->speed_const = speed_mps;
	row_due(r);
	return advance(r, t_until, 0, NULL);
}

/* The retarding force at full application at the onset: > 0 or the
 * application cannot reach v2. */
static double onset_force(struct bc_th_run *r, double v1, double *f, double *pa)
{
	double x[BC_ODE_MAX], sum = 0, save_onset = r->onset;
	struct terms tm;
	int j;

	memcpy(x, r->x, sizeof x);
	x[BC_TH_V] = v1;
	r->onset = -BC_INF; /* every ramp done */
	r->t_step = r->t;
	brake_forces(r, r->t, x, f, pa);
	r->onset = save_onset;
	for (j = 0; j < r->n; j++)
		sum += f[j];
	road_terms(r, v1, &tm);
	return sum + tm.roll + tm.grade + tm.drag + tm.drive;
}

/* Emit a row due at the present time (the run's first, or one a phase
 * starts on). */
static void row_due(struct bc_th_run *r)
{
	if (r->on_row && r->t >= r->t_row - 1e-9 * fmax(1, fabs(r->t)))
		bc_th_emit_row(r);
}

#define BC_TH_APP_MAX_S 1e12 /* an application this long no longer slows the vehicle */

enum bc_status bc_th_apply(struct bc_th_run *r, double v1, double v2, enum bc_th_ctrl ctrl, double value,
			   struct bc_th_app_out *out)
{
	double kf[BC_MAX_AXLES], ramp_end = 0, s0, vb = 0.8 * v1, ve = 0.1 * v1, targets[4];
	int j, nt = 0, i, kind[4];
	enum bc_status st;
	bool hit;

	memset(out, 0, sizeof *out);
	out->mfdd = out->fail_time = out->fail_speed = out->s_at_vb = out->s_at_ve = BC_NAN;
	if (!(v1 > 0) || !(v2 >= 0) || !(v2 < v1) || !(value >= 0))
		return BC_EINVAL;
	r->phase = BC_TH_APPLY;
	r->ctrl = ctrl;
	r->ctrl_value = value;
	r->onset = r->t;
	r->limited = false;
	r->x[BC_TH_V] = v1;
	out->start_time = r->t;
	row_due(r);
	gain_factors(r, r->x, kf);
	for (j = 0; j < r->n; j++) {
		out->temp_start_k[j] = r->x[BC_TH_T(r->n, j)];
		out->gain_factor_start[j] = kf[j];
		ramp_end = fmax(ramp_end, r->o.resp[j].clearance_s + r->o.resp[j].rise_s);
	}
	if (r->fade_error)
		return BC_EINVAL;
	if (!(onset_force(r, v1, out->force_full_n, &out->pressure) > 0)) {
		out->fail_time = r->t;
		out->fail_speed = v1;
		return BC_ENOSTOP;
	}
	{
		/* the force grows with speed (drag, f2): reaching v2 needs it > 0
		 * there (4.7's terminal speed) */
		double f2[BC_MAX_AXLES], p2;

		if (!(onset_force(r, v2, f2, &p2) > 0)) {
			out->fail_speed = v2;
			out->unreachable = true;
			return BC_ENOSTOP;
		}
	}
	out->limited = r->limited;
	s0 = r->x[BC_TH_S];
	record(r); /* the onset's sample */
	/* the speeds where a step must end, falling: 0.8 v1 and 0.1 v1 (the
	 * MFDD's), the declutch speed (the driveline's force drops), v2 */
	if (vb > v2) {
		kind[nt] = 0;
		targets[nt++] = vb;
	}
	if (ve > v2) {
		kind[nt] = 1;
		targets[nt++] = ve;
	}
	kind[nt] = 2;
	targets[nt++] = v2;
	if (r->o.gear > 0) {
		double vd = r->v->driveline.declutch_mps;

		for (i = 0; i < nt; i++)
			if (vd > targets[i] && vd < v1 && (i == 0 || vd < targets[i - 1])) {
				memmove(&targets[i + 1], &targets[i], (size_t)(nt - i) * sizeof targets[0]);
				memmove(&kind[i + 1], &kind[i], (size_t)(nt - i) * sizeof kind[0]);
				targets[i] = vd;
				kind[i] = 3;
				nt++;
				break;
			}
	}
	for (i = 0; i < nt; i++) {
		double vs = targets[i];

		for (;;) {
			double v0s = r->x[BC_TH_V];

			/* windows of a minute, growing with the application (a gentle
			 * one takes few of them) */
			st = advance(r, r->t + fmax(60.0, r->t - r->onset), vs, &hit);
			if (st != BC_OK)
				return st;
			if (r->fade_error)
				return BC_EINVAL;
			if (hit)
				break;
			/* a minute without reaching vs: the brakes no longer slow
			 * the vehicle once every ramp is done */
			if ((r->t - r->onset > ramp_end && r->x[BC_TH_V] >= v0s) || r->t - r->onset > BC_TH_APP_MAX_S) {
				out->fail_time = r->t;
				out->fail_speed = r->x[BC_TH_V];
				return BC_ENOSTOP;
			}
		}
		if (kind[i] == 0)
			out->s_at_vb = r->x[BC_TH_S] - s0;
		else if (kind[i] == 1)
			out->s_at_ve = r->x[BC_TH_S] - s0;
	}
	out->limited = out->limited || r->limited;
	out->duration = r->t - r->onset;
	out->distance = r->x[BC_TH_S] - s0;
	out->mean_decel = out->duration > 0 ? (v1 - v2) / out->duration : BC_NAN;
	if (isfinite(out->s_at_vb) && isfinite(out->s_at_ve) && out->s_at_ve > out->s_at_vb)
		out->mfdd = (vb * vb - ve * ve) / (2 * (out->s_at_ve - out->s_at_vb));
	for (j = 0; j < r->n; j++)
		out->temp_end_k[j] = r->x[BC_TH_T(r->n, j)];
	r->x[BC_TH_V] = v2;
	r->phase = BC_TH_IDLE;
	r->speed_const = v2;
	return BC_OK;
}

enum bc_status bc_th_descent(struct bc_th_run *r, double speed_mps, double duration_s, double retarder_max_n,
			     struct bc_th_descent_out *out)
{
	struct terms tm;
	double f[BC_MAX_AXLES], pa, t_end;
	enum bc_status st = BC_OK;

	memset(out, 0, sizeof *out);
	out->fail_time = BC_NAN;
	if (!(speed_mps > 0) || !(duration_s > 0) || !(retarder_max_n >= 0))
		return BC_EINVAL;
	r->phase = BC_TH_DESCENT;
	r->speed_const = speed_mps;
	r->x[BC_TH_V] = speed_mps;
	road_terms(r, speed_mps, &tm);
	out->need_n = -(tm.roll + tm.grade + tm.drag + tm.drive); /* W sin|theta| - the rest */
	out->retarder_n = fmin(retarder_max_n, fmax(out->need_n, 0.0));
	out->retarder_holds = retarder_max_n >= out->need_n;
	r->retarder_n = out->retarder_n;
	r->need_n = fmax(out->need_n - out->retarder_n, 0.0);
	out->brake_force_n = r->need_n;
	r->limited = false;
	brake_forces(r, r->t, r->x, f, &pa);
	out->pressure = pa;
	if (r->limited) {
		out->fail_time = r->t;
		return BC_ENOSTOP;
	}
	/* integrate; the first step past p_max is refined to the time it is reached */
	t_end = r->t + duration_s;
	row_due(r);
	while (r->t < t_end) {
		/* a second at a time, or 1/20000 of a long descent: a chunk where
		 * p_max first falls short is run again a second at a time, so the
		 * time is known to the second */
		double chunk = fmax(1.0, duration_s / 20000);
		struct bc_th_run save = *r;

		st = advance(r, fmin(t_end, r->t + chunk), 0, NULL);
		if (st != BC_OK)
			return st;
		if (r->fade_error)
			return BC_EINVAL;
		if (r->limited && chunk > 1.0) {
			*r = save;
			r->on_row = NULL; /* the error writes no rows */
			while (r->t < t_end && !r->limited) {
				st = advance(r, fmin(t_end, r->t + 1.0), 0, NULL);
				if (st != BC_OK)
					return st;
			}
		}
		if (r->limited) {
			out->fail_time = r->t;
			return BC_ENOSTOP;
		}
	}
	return BC_OK;
}

enum bc_status bc_r13_type1_row(int category, double *cap_mps, double *interval_s, int *n, bool *verified)
{
	/* R13 Annex 4 1.5.1.1 [V]: M2 100 km/h, 55 s, 15; N1 120 km/h, 55 s, 15;
	 * M3, N2, N3 60 km/h, 60 s, 20. M1: R13-H's Type-I [U], 120 km/h, 45 s, 15. */
	static const struct {
		double cap_kmh, interval_s;
		int n;
		bool verified;
	} rows[] = { [BC_CAT_M1] = { 120, 45, 15, false }, [BC_CAT_M2] = { 100, 55, 15, true },
		     [BC_CAT_M3] = { 60, 60, 20, true },   [BC_CAT_N1] = { 120, 55, 15, true },
		     [BC_CAT_N2] = { 60, 60, 20, true },   [BC_CAT_N3] = { 60, 60, 20, true } };

	if (category <= BC_CAT_NONE || category > BC_CAT_N3)
		return BC_EINVAL;
	*cap_mps = rows[category].cap_kmh * BC_KMH_MPS;
	*interval_s = rows[category].interval_s;
	*n = rows[category].n;
	*verified = rows[category].verified;
	return BC_OK;
}

enum bc_status bc_r13_type1(const struct bc_vehicle *v, const struct bc_th_opts *o, int category, double vmax_mps,
			    double hot_v, double hot_pa, struct bc_r13_type1_out *out)
{
	struct bc_th_run r, twin;
	double cap;
	bool verified;
	enum bc_status st;
	int k;

	memset(out, 0, sizeof *out);
	st = bc_r13_type1_row(category, &cap, &out->interval_s, &out->n, &verified);
	if (st != BC_OK || !(vmax_mps > 0) || !(hot_v > 0))
		return BC_EINVAL;
	out->v1 = fmin(0.8 * vmax_mps, cap);
	out->v2 = out->v1 / 2;
	st = bc_th_init(&r, v, o);
	if (st != BC_OK)
		return st;
	r.on_row = NULL;
	for (k = 0; k < out->n; k++) {
		if (k > 0) {
			double onset = fmax(k * out->interval_s, r.t);

			st = bc_th_cruise(&r, out->v1, onset);
			if (st != BC_OK)
				return st;
		}
		st = bc_th_apply(&r, out->v1, out->v2, k ? BC_TH_PRESSURE : BC_TH_DECEL, k ? out->pressure : BC_R13_TYPE1_DECEL,
				 &out->last);
		if (st != BC_OK)
			return st;
		if (k == 0)
			out->pressure = out->last.pressure;
	}
	if (!(hot_pa > 0))
		hot_pa = out->pressure;
	st = bc_th_apply(&r, hot_v, 0, BC_TH_PRESSURE, hot_pa, &out->hot);
	if (st != BC_OK)
		return st;
	st = bc_th_init(&twin, v, o);
	if (st == BC_OK)
		st = bc_th_apply(&twin, hot_v, 0, BC_TH_PRESSURE, hot_pa, &out->cold);
	return st;
}

/* int over [ua, ub] of (qa + m (u - ua)) / sqrt(t - u) du, t >= ub */
static double duhamel_piece(double t, double ua, double ub, double qa, double qb)
{
	double A = t - ua, B = fmax(t - ub, 0.0), sa = sqrt(A), sb = sqrt(B), m;

	if (!(ub > ua))
		return 0.0;
	m = (qb - qa) / (ub - ua);
	return (qa + m * A) * 2 * (sa - sb) - m * (2.0 / 3.0) * (A * sa - B * sb);
}

/* The rise T_s - T_i at time t from the samples' flux (per unit of
 * gamma / sqrt(pi rho c k)). */
static double duhamel(const struct bc_th_rec *rec, const double *q, double t)
{
	double sum = 0;
	size_t i;

	for (i = 0; i + 1 < rec->n && rec->t[i] < t; i++) {
		double ub = rec->t[i + 1], qb = q[i + 1];

		if (ub > t) {
			/* the sample interval holding t: q linear up to t */
			qb = q[i] + (q[i + 1] - q[i]) * (t - rec->t[i]) / (rec->t[i + 1] - rec->t[i]);
			ub = t;
		}
		sum += duhamel_piece(t, rec->t[i], ub, q[i], qb);
	}
	return sum;
}

enum bc_status bc_th_surface(const struct bc_vehicle *v, int axle, const struct bc_th_rec *rec, double temp_start_k,
			     double slip, double duration, double force_full_n, double v1, struct bc_th_surface *out)
{
	const struct bc_thermal *th = &v->thermal[axle];
	double q[BC_TH_REC_MAX], coef, best = -BC_INF, tbest = 0, lo, hi, t0;
	double rck, alpha;
	size_t i;
	int it, cnt = v->axle[axle].count;

	memset(out, 0, sizeof *out);
	out->semi_infinite_valid = -1;
	out->heated_depth = BC_NAN;
	if (!th->present || !(th->density > 0) || !(th->conductivity > 0) || !(th->swept_area_m2 > 0) || cnt <= 0 ||
	    rec->n < 2)
		return BC_EINVAL;
	rck = th->density * th->specific_heat * th->conductivity;
	coef = th->heat_partition / sqrt(BC_PI * rck);
	t0 = rec->t[0];
	for (i = 0; i < rec->n; i++)
		q[i] = (1 - slip) * rec->fv[axle][i] / (cnt * th->swept_area_m2);
	{
		struct bc_th_rec shifted;

		/* times from the first sample */
		shifted.n = rec->n;
		for (i = 0; i < rec->n; i++)
			shifted.t[i] = rec->t[i] - t0;
		for (i = 1; i < rec->n; i++) {
			double rise = duhamel(&shifted, q, shifted.t[i]);

			if (rise > best) {
				best = rise;
				tbest = shifted.t[i];
			}
		}
		/* golden-section refinement between the neighbouring samples */
		lo = tbest, hi = tbest;
		for (i = 1; i < rec->n; i++)
			if (shifted.t[i] >= tbest) {
				lo = shifted.t[i - 1];
				hi = i + 1 < rec->n ? shifted.t[i + 1] : shifted.t[i];
				break;
			}
		for (it = 0; it < 80 && hi - lo > 1e-12 * fmax(1, hi); it++) {
			double g = 0.381966011250105, a = lo + g * (hi - lo), b = hi - g * (hi - lo);

			if (duhamel(&shifted, q, a) > duhamel(&shifted, q, b))
				hi = b;
			else
				lo = a;
		}
		if (duhamel(&shifted, q, 0.5 * (lo + hi)) > best) {
			tbest = 0.5 * (lo + hi);
			best = duhamel(&shifted, q, tbest);
		}
	}
	out->peak_k = temp_start_k + coef * best;
	out->peak_time = tbest;
	out->heat_flux_initial = (1 - slip) * force_full_n * v1 / (cnt * th->swept_area_m2);
	alpha = th->conductivity / (th->density * th->specific_heat);
	out->penetration_depth = sqrt(alpha * duration);
	if (th->thickness_m > 0) {
		out->heated_depth = th->thickness_m / (th->faces > 0 ? th->faces : 1);
		out->semi_infinite_valid = out->penetration_depth < out->heated_depth;
	}
	return BC_OK;
}
