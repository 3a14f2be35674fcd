/*
 * Stopping distance and time (SPEC 4.7, Gillespie 3-1..3-12, seed 002 eq 13-14).
 *
 * While the brakes apply (clearance then linear rise, per axle) the brake force
 * depends on time, and with aero drag M dv/dt = -(Fb(t) + R + C v^2) is a Riccati
 * equation with no elementary solution: that phase is integrated with an
 * embedded Dormand-Prince 5(4) pair under a relative tolerance of 1e-12 (local
 * error per step), split at every kink of Fb(t). Without aero the right-hand
 * side is a polynomial in t of degree 1 and the fifth-order stage set integrates
 * it exactly. Once every brake is at full force, the closed forms of SPEC 4.7
 * take over.
 */
#include <math.h>
#include <string.h>

#include "bc_core.h"

#define STOP_RTOL 1e-12
#define STOP_MAX_STEPS 200000

struct stop_sys {
	double M, R, C, fb;
	double D4;                /* f2 K: the v^4 term of rolling on the downforce (SPEC 4.17) */
	double c_drag, f0, f2, w_cos, lift_k; /* rolling and drag apart, for their energies */
	int naxles;
	double share[BC_MAX_AXLES];
	struct bc_response resp[BC_MAX_AXLES];
	/* --mu at each speed (SPEC 4.17) */
	const struct bc_vehicle *v;
	const struct bc_load *ld;
	double mu, p_max;
	bool surface;
	/* the engaged driveline (SPEC 4.17): its tyre force above the declutch
	 * speed; folded into R where it acts over the whole stop */
	int gear;
	double drive_n, declutch_mps;
	bool drive_folded;
	size_t nstate;            /* 3: speed, distance, brake energy; 6 with the other energies */
};

/* State integrated over time: speed, distance, brake, rolling and drag
 * energy (one array for the shared integrator). */
struct stop_state { double v, s, e, er, ed, ee; };
#define STOP_N 6

/* The largest wheels-unlocked brake force on the surface at speed sp, its
 * pressure capped at p_max (SPEC 4.17); NaN where there is none. */
static double surface_force(const struct stop_sys *y, double sp, int *limiting)
{
	struct bc_load ldv;
	struct bc_speed_terms t;
	struct bc_application app;

	const struct bc_vehicle *v = y->v;
	struct bc_vehicle w;

	if (limiting)
		*limiting = -1;
	if (y->gear > 0) {
		/* the driven axles' brakes get their limit less the driveline's force */
		w = *y->v;
		bc_driveline_forces(&w, y->gear, sp, w.drive_n);
		v = &w;
	}
	if (bc_load_at_speed(v, y->ld, fmax(sp, 0.0), &ldv, &t) != BC_OK ||
	    bc_unlocked_application(v, &ldv, y->mu * t.friction_factor, y->p_max, BC_LIM_NONE, &app) != BC_OK)
		return BC_NAN;
	if (y->gear > 0 && bc_driveline_locks(v, &ldv, y->mu * t.friction_factor) >= 0)
		return BC_NAN; /* the wheels lock on the engine alone */
	if (limiting && !app.capped)
		*limiting = app.limiting;
	return app.z * bc_load_weight(&ldv);
}

static double full_brake_force(const struct stop_sys *y, double sp)
{
	return y->surface ? surface_force(y, sp, NULL) : y->fb;
}

static double ramp_at(const struct stop_sys *y, double t)
{
	double f = y->share[0] * bc_response_factor(&y->resp[0], t);
	int j;

	for (j = 1; j < y->naxles; j++)
		f += y->share[j] * bc_response_factor(&y->resp[j], t);
	return f;
}

/* The driveline's tyre force at speed sp, unless folded into R. */
static double drive_at(const struct stop_sys *y, double sp)
{
	return !y->drive_folded && sp > y->declutch_mps ? y->drive_n : 0.0;
}

/* ... and the whole of it, for its energy. */
static double drive_total_at(const struct stop_sys *y, double sp)
{
	return y->drive_folded ? y->drive_n : drive_at(y, sp);
}

/* Rolling resistance (f0 + f2 v^2)(W cos th + K v^2). */
static double rolling_at(const struct stop_sys *y, double sp)
{
	double v2 = sp * sp;

	return (y->f0 + y->f2 * v2) * (y->w_cos + y->lift_k * v2);
}

static void deriv(const void *ctx, double t, const double *x, double *d)
{
	const struct stop_sys *y = ctx;
	double fb = y->fb * ramp_at(y, t), v2 = x[0] * x[0];

	if (y->nstate == 3) {
		/* SPEC 4.7's force alone: no surface model, driveline or v^4 term */
		d[0] = -(fb + y->R + y->C * v2) / y->M;
		d[1] = x[0];
		d[2] = fb * x[0];
		return;
	}
	if (y->surface)
		fb = ramp_at(y, t) * surface_force(y, x[0], NULL);
	d[0] = -(fb + drive_at(y, x[0]) + y->R + y->C * v2 + y->D4 * v2 * v2) / y->M;
	d[1] = x[0];
	d[2] = fb * x[0];
	if (y->nstate > 3) {
		d[3] = rolling_at(y, x[0]) * x[0];
		d[4] = y->c_drag * v2 * x[0];
		d[5] = drive_total_at(y, x[0]) * x[0];
	}
}

/* One Dormand-Prince step; returns the error estimate (relative, on v and s). */
static double dp45_step(const struct stop_sys *y, double t, const struct stop_state *x, double h,
			struct stop_state *out)
{
	static const double atol[STOP_N] = { 1e-3, 1e-3, BC_INF, BC_INF, BC_INF, BC_INF };
	double xa[STOP_N] = { x->v, x->s, x->e, x->er, x->ed, x->ee }, o[STOP_N];
	double err = bc_dp45_step(deriv, y, t, xa, y->nstate, h, atol, o);

	out->v = o[0];
	out->s = o[1];
	out->e = o[2];
	if (y->nstate > 3) {
		out->er = o[3];
		out->ed = o[4];
		out->ee = o[5];
	} else {
		out->er = out->ed = out->ee = 0;
	}
	return err;
}

/* ---- the full-force phase in speed: s = int M v dv / F, t = int M dv / F ---- */

struct quad_ctx {
	const struct stop_sys *y;
	double stop_speed;        /* where F <= 0 stopped it */
	bool no_force;            /* ... or the surface had no force there */
};

/* s, t, brake, rolling and drag energy per unit speed at speed sp */
static int quad_fn(const void *ctx, double sp, double *q)
{
	const struct quad_ctx *c = ctx;
	const struct stop_sys *y = c->y;
	double fb = full_brake_force(y, sp), v2 = sp * sp;
	double f = fb + drive_at(y, sp) + y->R + y->C * v2 + y->D4 * v2 * v2;

	if (!(f > 0) || !isfinite(f)) {
		((struct quad_ctx *)c)->stop_speed = sp;
		((struct quad_ctx *)c)->no_force = !isfinite(fb);
		return -1;
	}
	q[0] = y->M * sp / f;
	q[1] = y->M / f;
	q[2] = fb * q[0];
	q[3] = rolling_at(y, sp) * q[0];
	q[4] = y->c_drag * v2 * q[0];
	q[5] = drive_total_at(y, sp) * q[0];
	return 0;
}

#define STOP_QUAD_RTOL 1e-12

/* From va down to vb; q = {s, t, brake, rolling, drag, driveline energy};
 * split at the declutch speed, where the force jumps. */
static enum bc_status quad_phase(const struct stop_sys *y, double va, double vb, double *q, double *stop_speed)
{
	struct quad_ctx c = { y, BC_NAN, false };
	double tmp[6];
	enum bc_status st;

	if (y->gear > 0 && !y->drive_folded && y->declutch_mps > vb && y->declutch_mps < va) {
		double q2[6];
		int i;

		st = quad_phase(y, va, y->declutch_mps, q, stop_speed);
		if (st == BC_OK)
			st = quad_phase(y, y->declutch_mps, vb, q2, stop_speed);
		for (i = 0; i < 6 && st == BC_OK; i++)
			q[i] += q2[i];
		return st;
	}
	memset(q, 0, 6 * sizeof *q);
	if (!(va > vb))
		return BC_OK;
	/* both ends first: a force <= 0 at the lowest speed is the usual case */
	if (quad_fn(&c, va, tmp) || quad_fn(&c, vb, tmp)) {
		*stop_speed = c.stop_speed;
		return c.no_force ? BC_ENOROOT : BC_ENOSTOP;
	}
	st = bc_quad_gk15(quad_fn, &c, vb, va, 6, 2, STOP_QUAD_RTOL, q);
	if (st == BC_EINVAL) {
		*stop_speed = c.stop_speed;
		return c.no_force ? BC_ENOROOT : BC_ENOSTOP;
	}
	return BC_OK; /* BC_ENOROOT: the budget spent, the best estimate kept */
}

/* Speeds whose crossing the stop records: the end, and MFDD's 0.8 v0 and 0.1 v0. */
enum { EV_END, EV_B, EV_E, EV_N };

struct stop_track {
	double speed[EV_N];
	double dist[EV_N];
	double when[EV_N];
	bool hit[EV_N];
	double e_end; /* brake energy at the end */
	double er_end, ed_end, ee_end; /* rolling, drag and driveline energy there */
	double fail_speed;    /* the surface had no wheels-unlocked force at this speed */
};

/* Record a crossing inside the accepted step (t, x) -> (t + h, xn) by bisection
 * on the step length, re-integrating from the step start. */
static void find_crossings(const struct stop_sys *y, double t, const struct stop_state *x, double h,
			   const struct stop_state *xn, struct stop_track *tr)
{
	int i, it;

	for (i = 0; i < EV_N; i++) {
		double lo = 0, hi = h;
		struct stop_state m = *xn;

		if (tr->hit[i] || !(xn->v <= tr->speed[i]))
			continue;
		if (x->v <= tr->speed[i]) {
			lo = hi = 0;
			m = *x;
		}
		for (it = 0; it < 200 && hi - lo > 1e-15 * (t + h); it++) {
			double mid = 0.5 * (lo + hi);

			dp45_step(y, t, x, mid, &m);
			if (m.v > tr->speed[i])
				lo = mid;
			else
				hi = mid;
		}
		if (hi > 0)
			dp45_step(y, t, x, hi, &m);
		tr->hit[i] = true;
		tr->when[i] = t + hi;
		tr->dist[i] = m.s;
		if (i == EV_END) {
			tr->e_end = m.e;
			tr->er_end = m.er;
			tr->ed_end = m.ed;
			tr->ee_end = m.ee;
		}
	}
}

/* Integrate from t0 to t1 (one smooth piece of Fb). Stops early at EV_END. */
static enum bc_status integrate(const struct stop_sys *y, double t0, double t1,
				struct stop_state *x, struct stop_track *tr)
{
	double t = t0, h = fmin(t1 - t0, 0.01);
	int steps = 0;

	while (t < t1 && !tr->hit[EV_END]) {
		struct stop_state xn;
		double err;

		if (t + h > t1)
			h = t1 - t;
		err = dp45_step(y, t, x, h, &xn);
		if (!isfinite(err) || !isfinite(xn.v) || !isfinite(xn.s)) {
			/* the surface's force is not a number here (SPEC 4.17: a lock
			 * past the peak of mu N, or the driveline locking its wheels) */
			tr->fail_speed = x->v;
			return BC_ENOROOT;
		}
		if (err > STOP_RTOL && h > 1e-12 * (t1 - t0)) {
			h *= fmax(0.1, 0.9 * pow(STOP_RTOL / err, 0.2));
			continue;
		}
		find_crossings(y, t, x, h, &xn, tr);
		*x = xn;
		t += h;
		h *= err > 0 ? fmin(5.0, 0.9 * pow(STOP_RTOL / err, 0.2)) : 5.0;
		if (++steps > STOP_MAX_STEPS)
			return BC_ENOSTOP;
	}
	return BC_OK;
}

/* Constant retarding force F0 + C v^2 from va down to vb (SPEC 4.7 closed forms). */
static enum bc_status const_phase(double M, double F0, double C, double va, double vb, double *s, double *t)
{
	if (vb >= va) {
		*s = *t = 0;
		return BC_OK;
	}
	if (C > 0) {
		if (F0 > 0) {
			double k = sqrt(C / F0);

			*s = M / (2 * C) * log1p(C * (va * va - vb * vb) / (F0 + C * vb * vb));
			*t = M / sqrt(C * F0) * (atan(va * k) - atan(vb * k));
			return BC_OK;
		}
		if (!(F0 < 0) && !(F0 > 0) && vb > 0) {
			*s = M / C * log(va / vb);
			*t = M / C * (1 / vb - 1 / va);
			return BC_OK;
		}
		if (F0 < 0) {
			double vt = sqrt(-F0 / C);

			if (vb <= vt)
				return BC_ENOSTOP;
			*s = M / (2 * C) * log((C * va * va + F0) / (C * vb * vb + F0));
			*t = M / (2 * sqrt(-C * F0)) * log((va - vt) * (vb + vt) / ((va + vt) * (vb - vt)));
			return BC_OK;
		}
		return BC_ENOSTOP;
	}
	if (!(F0 > 0))
		return BC_ENOSTOP;
	*s = M * (va * va - vb * vb) / (2 * F0);
	*t = M * (va - vb) / F0;
	return BC_OK;
}

static void sort_times(double *t, int n)
{
	int i, j;

	for (i = 1; i < n; i++)
		for (j = i; j > 0 && t[j - 1] > t[j]; j--) {
			double x = t[j];

			t[j] = t[j - 1];
			t[j - 1] = x;
		}
}

enum bc_status bc_stop(const struct bc_vehicle *v, const struct bc_load *ld,
		       const struct bc_stop_in *in, struct bc_stop_out *out)
{
	struct stop_sys y;
	struct stop_track tr = { { 0 }, { 0 }, { 0 }, { false }, 0, 0, 0, 0, BC_NAN };
	struct stop_state x = { 0, 0, 0, 0, 0, 0 };
	double w = bc_load_weight(ld), theta = atan(in->grade);
	double kinks[1 + 2 * BC_MAX_AXLES], t_full = 0, approx_delay = 0, t_first = BC_INF;
	double v0 = in->v0_mps, v1 = in->v1_mps;
	int i, nk = 0;
	enum bc_status st;

	if (!(v0 >= 0) || !(v1 >= 0) || v1 > v0 || !isfinite(v0) || !(in->brake_force_n >= 0) ||
	    !isfinite(in->brake_force_n) || !isfinite(in->grade) || !(v->rotating_mass_factor >= 1) ||
	    v->naxles < 1 || v->naxles > BC_MAX_AXLES)
		return BC_EINVAL;
	for (i = 0; i < v->naxles; i++)
		if (!(in->share[i] >= 0) || !(in->share[i] <= 1))
			return BC_EINVAL;
	y.M = v->rotating_mass_factor * ld->mass_kg;
	y.R = (in->rolling ? v->rolling_resistance * w * cos(theta) : 0.0) + w * sin(theta);
	/* rolling resistance (f0 + f2 v^2) W cos(theta) (SPEC 4.17): its f2
	 * part joins the drag's v^2 term */
	y.C = (in->aero ? v->drag_c_kg_per_m : 0.0) + (in->rolling ? v->rolling_f2_s2pm2 * w * cos(theta) : 0.0);
	/* the rolling term counts the downforce as tyre load (SPEC 4.17):
	 * (f0 + f2 v^2) K v^2 adds f0 K to C and f2 K v^4 */
	y.lift_k = in->aero ? v->aero.lift_k[0] + v->aero.lift_k[1] : 0.0;
	y.f0 = in->rolling ? v->rolling_resistance : 0.0;
	y.f2 = in->rolling ? v->rolling_f2_s2pm2 : 0.0;
	y.w_cos = w * cos(theta);
	y.c_drag = in->aero ? v->drag_c_kg_per_m : 0.0;
	if (fabs(y.lift_k) > 0)
		y.C += y.f0 * y.lift_k;
	y.D4 = y.f2 * y.lift_k;
	y.v = v;
	y.ld = ld;
	y.mu = in->surface_mu;
	y.p_max = in->surface_p_max_pa;
	y.surface = in->surface_mu > 0;
	y.fb = in->brake_force_n;
	y.gear = in->gear;
	y.nstate = 3; /* set below, once the terms are known */
	y.drive_n = 0;
	y.declutch_mps = v->driveline.declutch_mps;
	y.drive_folded = false;
	if (in->gear > 0) {
		double fe[BC_MAX_AXLES];

		y.drive_n = bc_driveline_forces(v, in->gear, BC_INF, fe); /* engaged */
		if (!isfinite(y.drive_n))
			return BC_EINVAL;
		if (y.declutch_mps <= v1) {
			/* engaged over the whole stop: a constant, the closed forms hold */
			y.drive_folded = true;
			y.R += y.drive_n;
		}
	}
	out->stop_speed_mps = out->surface_fail_mps = BC_NAN;
	out->limiting_initial = out->limiting_final = -1;
	out->quadrature = y.surface || fabs(y.D4) > 0 || (y.gear > 0 && !y.drive_folded && y.declutch_mps < v0);
	out->driveline_force_n = y.drive_n;
	if (y.surface) {
		y.fb = surface_force(&y, v0, &out->limiting_initial);
		if (!isfinite(y.fb)) {
			out->surface_fail_mps = v0;
			return BC_ENOROOT;
		}
	}
	y.nstate = in->energy_terms || y.surface || y.gear > 0 || fabs(y.D4) > 0 ? STOP_N : 3;
	out->downforce_initial_n = y.lift_k * v0 * v0;
	out->rolling_force_initial_n = rolling_at(&y, v0);
	y.naxles = v->naxles;
	kinks[nk++] = 0;
	for (i = 0; i < v->naxles; i++) {
		y.share[i] = in->share[i];
		y.resp[i] = in->resp[i];
		if (!(y.resp[i].clearance_s >= 0) || !(y.resp[i].rise_s >= 0) ||
		    !isfinite(y.resp[i].clearance_s + y.resp[i].rise_s))
			return BC_EINVAL;
		kinks[nk++] = y.resp[i].clearance_s;
		kinks[nk++] = y.resp[i].clearance_s + y.resp[i].rise_s;
		t_full = fmax(t_full, y.resp[i].clearance_s + y.resp[i].rise_s);
		approx_delay += y.share[i] * (y.resp[i].clearance_s + y.resp[i].rise_s / 2);
		if (y.share[i] > 0)
			t_first = fmin(t_first, y.resp[i].clearance_s);
	}
	if (!isfinite(t_first))
		t_first = 0;
	sort_times(kinks, nk);

	out->brake_force_n = y.fb;
	out->mass_eff_kg = y.M;
	out->deceleration_mps2 = y.fb / y.M;
	out->z = out->deceleration_mps2 / BC_G0;
	out->f0_n = y.fb + y.R;
	out->terminal_speed_mps = (y.C > 0 && out->f0_n < 0) ? sqrt(-out->f0_n / y.C) : BC_NAN;
	out->approx_distance_m = out->f0_n > 0 ? v0 * approx_delay + v0 * v0 * y.M / (2 * out->f0_n) : BC_NAN;

	tr.speed[EV_END] = v1;
	tr.speed[EV_B] = 0.8 * v0;
	tr.speed[EV_E] = 0.1 * v0;
	x.v = v0;
	if (v0 <= v1) {
		for (i = 0; i < EV_N; i++)
			tr.hit[i] = tr.speed[i] >= v0;
	}
	for (i = 0; i + 1 < nk && !(v0 <= v1); i++) {
		if (kinks[i + 1] > kinks[i]) {
			st = integrate(&y, kinks[i], kinks[i + 1], &x, &tr);
			if (st == BC_ENOROOT)
				out->surface_fail_mps = tr.fail_speed;
			if (st != BC_OK)
				return st;
		}
		if (tr.hit[EV_END])
			break;
	}
	if (tr.hit[EV_END]) {
		out->response_time_s = tr.when[EV_END];
		out->response_distance_m = tr.dist[EV_END];
		out->braking_time_s = out->braking_distance_m = 0;
		out->time_s = tr.when[EV_END];
		out->distance_m = tr.dist[EV_END];
		out->brake_energy_j = tr.e_end;
		out->rolling_energy_j = tr.er_end;
		out->drag_energy_j = tr.ed_end;
		out->driveline_energy_j = tr.ee_end;
	} else if (out->quadrature) {
		double q[6];

		/* no closed form: the quadrature in speed (SPEC 4.17) */
		out->response_time_s = t_full;
		out->response_distance_m = x.s;
		st = quad_phase(&y, x.v, v1, q, &out->stop_speed_mps);
		if (st == BC_ENOROOT) {
			out->surface_fail_mps = out->stop_speed_mps;
			out->stop_speed_mps = BC_NAN;
		}
		if (st != BC_OK)
			return st;
		out->braking_distance_m = q[0];
		out->braking_time_s = q[1];
		out->distance_m = x.s + q[0];
		out->time_s = t_full + q[1];
		out->brake_energy_j = x.e + q[2];
		out->rolling_energy_j = x.er + q[3];
		out->drag_energy_j = x.ed + q[4];
		out->driveline_energy_j = x.ee + q[5];
		for (i = EV_B; i < EV_N; i++) {
			double stop_speed;

			if (!tr.hit[i] && tr.speed[i] >= v1 && quad_phase(&y, x.v, tr.speed[i], q, &stop_speed) == BC_OK) {
				tr.hit[i] = true;
				tr.dist[i] = x.s + q[0];
			}
		}
	} else {
		double sb, tb, q[6];

		out->response_time_s = t_full;
		out->response_distance_m = x.s;
		st = const_phase(y.M, out->f0_n, y.C, x.v, v1, &sb, &tb);
		if (st != BC_OK)
			return st;
		out->braking_distance_m = sb;
		out->braking_time_s = tb;
		out->distance_m = x.s + sb;
		out->time_s = t_full + tb;
		out->brake_energy_j = x.e + y.fb * sb;
		/* the rolling and drag energies of the closed form's phase */
		if (in->energy_terms && quad_phase(&y, x.v, v1, q, &out->stop_speed_mps) == BC_OK) {
			out->rolling_energy_j = x.er + q[3];
			out->drag_energy_j = x.ed + q[4];
			out->driveline_energy_j = x.ee + q[5];
		} else {
			out->rolling_energy_j = out->drag_energy_j = out->driveline_energy_j = BC_NAN;
		}
		for (i = EV_B; i < EV_N; i++) {
			if (!tr.hit[i] && tr.speed[i] >= v1) {
				if (const_phase(y.M, out->f0_n, y.C, x.v, tr.speed[i], &sb, &tb) == BC_OK) {
					tr.hit[i] = true;
					tr.dist[i] = x.s + sb;
				}
			}
		}
	}
	out->potential_energy_j = fabs(theta) > 0 ? -w * sin(theta) * out->distance_m : 0.0;
	out->brake_force_final_n = y.surface ? surface_force(&y, v1, &out->limiting_final) : y.fb;
	if (!y.surface)
		out->limiting_final = out->limiting_initial;
	out->kinetic_energy_j = 0.5 * y.M * (v0 * v0 - v1 * v1);
	out->power_initial_w = y.fb * v0;
	out->power_mean_w = out->time_s > t_first ? out->brake_energy_j / (out->time_s - t_first) : BC_NAN;
	/* ECE R13 / ISO 611: (vb^2 - ve^2) / (2 (se - sb)) with vb = 0.8 v0, ve = 0.1 v0. */
	if (v0 > 0 && tr.hit[EV_B] && tr.hit[EV_E] && tr.dist[EV_E] > tr.dist[EV_B])
		out->mfdd_mps2 = (tr.speed[EV_B] * tr.speed[EV_B] - tr.speed[EV_E] * tr.speed[EV_E]) /
				 (2 * (tr.dist[EV_E] - tr.dist[EV_B]));
	else
		out->mfdd_mps2 = BC_NAN;
	return BC_OK;
}
