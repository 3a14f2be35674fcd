/*
 * Heavy vehicles and air brakes (SPEC 4.8, [Mining truck] = "Virtual Prototype
 * and Experiment Study on Mining Truck Air Brake System"): S-cam drum torque
 * from shoe geometry (eq 1-10), spring brakes and circuit failure, axle forces
 * held at their lock limits on a surface, retarder grade capability (eq 15).
 */
#include <math.h>

#include "bc_core.h"

/* ---- S-cam drum, eq 1-10 ---- */

/* int sin^2 = t/2 - sin 2t/4; int sin cos = -cos 2t/4; int sin = -cos t. */
static double int_sin2(double a, double b) { return (b - a) / 2 - (sin(2 * b) - sin(2 * a)) / 4; }
static double int_sincos(double a, double b) { return (cos(2 * a) - cos(2 * b)) / 4; }
static double int_sin(double a, double b) { return cos(a) - cos(b); }

void bc_scam_integrals(const struct bc_scam *g, struct bc_scam_integrals *out)
{
	out->X = int_sin2(g->theta1, g->theta2);
	out->Y = int_sincos(g->theta1, g->theta2);
	out->Z = int_sin(g->theta1, g->theta2);
	out->U = int_sin2(g->psi[0], g->psi[1]) + int_sin2(g->psi[2], g->psi[3]);
	out->V = int_sincos(g->psi[0], g->psi[1]) + int_sincos(g->psi[2], g->psi[3]);
	out->W = int_sin(g->psi[0], g->psi[1]) + int_sin(g->psi[2], g->psi[3]);
}

enum bc_status bc_scam_gain(const struct bc_scam *g, double *gain_m3)
{
	struct bc_scam_integrals I;
	double q_per_pa, cam, den_e, den_t, lead, trail, p_per_pa, torque;
	double rd = g->drum_radius_m, B = g->lining_width_m, b = g->groove_width_m, l = g->pivot_m;
	double ue = g->lining_mu;

	bc_scam_integrals(g, &I);
	/* eq 1: Q = pi (d/2)^2 p; eq 3: C_e + C_t = Q r_c / (D_g/2 + U_c S) */
	q_per_pa = BC_PI * (g->chamber_d_m / 2) * (g->chamber_d_m / 2);
	cam = q_per_pa * g->lever_arm_m / (g->cam_base_d_m / 2 + g->cam_roller_mu * g->cam_roller_arm_m);
	if (g->variant == BC_SCAM_SEED) {
		den_e = g->m_e_m - g->cam_roller_mu * g->n_e_m;
		den_t = g->m_t_m - g->cam_roller_mu * g->n_t_m;
	} else {
		den_e = g->m_e_m - ue * g->n_e_m;
		den_t = g->m_t_m + ue * g->n_t_m;
	}
	if (!(den_e > 0) || !(den_t > 0))
		return BC_EINVAL;
	/* eq 6-7: shoe forces per unit shoe pressure P */
	lead = B * (l * I.X - ue * (rd * I.Z - l * I.Y)) / den_e;
	trail = (B * (l * I.X + ue * (rd * I.Z - l * I.Y)) - b * (l * I.U + ue * (rd * I.W - l * I.V))) / den_t;
	/* eq 8: P per chamber pressure p */
	p_per_pa = cam / (rd * (lead + trail));
	/* eq 9-10 and the total: M_b = U_e P rd^2 [B Z + (B Z - b W)] eta */
	torque = ue * p_per_pa * rd * rd * (B * I.Z + (B * I.Z - b * I.W)) * g->efficiency;
	if (!(torque > 0) || !isfinite(torque) || !(p_per_pa > 0))
		return BC_EINVAL;
	*gain_m3 = torque;
	return BC_OK;
}

/* ---- brake states and surface limits ---- */

bool bc_state_axle_failed(const struct bc_vehicle *v, enum bc_brake_state s, int axle)
{
	switch (s) {
	case BC_STATE_SERVICE: return false;
	case BC_STATE_EMERGENCY: return true;
	case BC_STATE_FAIL_FRONT: return v->axle[axle].circuit == BC_FRONT;
	case BC_STATE_FAIL_REAR: return v->axle[axle].circuit == BC_REAR;
	default: return bc_state_is_failure(s) && axle == (int)s - BC_STATE_FAIL_AXLE0;
	}
}

/* Gillespie (3-27, 3-28): the most force each axle takes before it locks,
 * given the other axle's force. */
static double front_limit(const struct bc_load *ld, double hl, double mu, double fr)
{
	double k = mu * hl;

	return k < 1 ? mu * (ld->static_n[0] + hl * fr) / (1 - k) : BC_INF;
}

static double rear_limit(const struct bc_load *ld, double hl, double mu, double ff)
{
	return fmax(0.0, mu * (ld->static_n[1] - hl * ff) / (1 + mu * hl));
}

static enum bc_status surface_limit(const struct bc_load *ld, double L, double mu, const double want_n[BC_NSUPPORTS],
				    struct bc_surface_forces *out)
{
	double hl = ld->h_m / L, wf = want_n[BC_FRONT], wr = want_n[BC_REAR], ff, fr;

	if (!(mu > 0) || !(wf >= 0) || !(wr >= 0))
		return BC_EINVAL;
	out->locked[BC_FRONT] = out->locked[BC_REAR] = false;
	/* The three cases are exclusive (the front limit grows with the rear
	 * force, the rear limit falls with the front force). */
	if (wf <= front_limit(ld, hl, mu, wr) && wr <= rear_limit(ld, hl, mu, wf)) {
		out->force_n[BC_FRONT] = wf;
		out->force_n[BC_REAR] = wr;
		return BC_OK;
	}
	ff = front_limit(ld, hl, mu, wr);
	if (wf > ff && wr <= rear_limit(ld, hl, mu, ff)) {
		out->force_n[BC_FRONT] = ff;
		out->force_n[BC_REAR] = wr;
		out->locked[BC_FRONT] = true;
		return BC_OK;
	}
	fr = rear_limit(ld, hl, mu, wf);
	if (wr > fr && wf <= front_limit(ld, hl, mu, fr)) {
		out->force_n[BC_FRONT] = wf;
		out->force_n[BC_REAR] = fr;
		out->locked[BC_REAR] = true;
		return BC_OK;
	}
	/* both at their limits: the ideal point for z = mu (3-29) */
	ff = mu * (ld->static_n[0] + mu * hl * bc_load_weight(ld));
	fr = mu * (ld->static_n[1] - mu * hl * bc_load_weight(ld));
	if (!(fr >= 0) || !isfinite(ff))
		return BC_ELIFTOFF;
	out->force_n[BC_FRONT] = ff;
	out->force_n[BC_REAR] = fr;
	out->locked[BC_FRONT] = out->locked[BC_REAR] = true;
	return BC_OK;
}

enum bc_status bc_surface_limit(const struct bc_load *ld, double L, double mu, const double want_n[BC_NSUPPORTS],
				struct bc_surface_forces *out)
{
	enum bc_status st = surface_limit(ld, L, mu, want_n, out);

	/* "as much as it gives" on an axle that cannot lock (mu h/L >= 1) */
	if (st == BC_OK && !(isfinite(out->force_n[BC_FRONT]) && isfinite(out->force_n[BC_REAR])))
		return BC_ENOROOT;
	/* the front lock would come only after the rear has lifted off:
	 * the quasi-static model ends there (z >= a/h) */
	if (st == BC_OK && (out->force_n[BC_FRONT] + out->force_n[BC_REAR]) / bc_load_weight(ld) >= ld->a_m / ld->h_m)
		return BC_ELIFTOFF;
	return st;
}

/* Solve the n x n system M f = r in place (Gaussian elimination with partial
 * pivoting); false when it is singular. */
static bool solve(int n, double M[BC_MAX_AXLES][BC_MAX_AXLES], double *r, double *f)
{
	int i, j, k;

	for (k = 0; k < n; k++) {
		int p = k;

		for (i = k + 1; i < n; i++)
			if (fabs(M[i][k]) > fabs(M[p][k]))
				p = i;
		if (!(fabs(M[p][k]) > 1e-300))
			return false;
		if (p != k) {
			double t;

			for (j = 0; j < n; j++) {
				t = M[k][j];
				M[k][j] = M[p][j];
				M[p][j] = t;
			}
			t = r[k];
			r[k] = r[p];
			r[p] = t;
		}
		for (i = k + 1; i < n; i++) {
			double m = M[i][k] / M[k][k];

			for (j = k; j < n; j++)
				M[i][j] -= m * M[k][j];
			r[i] -= m * r[k];
		}
	}
	for (i = n - 1; i >= 0; i--) {
		double s = r[i];

		for (j = i + 1; j < n; j++)
			s -= M[i][j] * f[j];
		f[i] = s / M[i][i];
	}
	return true;
}

enum bc_status bc_axle_surface_limit(const struct bc_vehicle *v, const struct bc_load *ld, double mu,
				     const double *want_n, double *force_n, bool *locked)
{
	double a[BC_MAX_AXLES], B[BC_MAX_AXLES][BC_MAX_AXLES], L = v->wheelbase_m, h = ld->h_m;
	int n = v->naxles, i, j, it;

	if (!(mu > 0) || n < 1 || n > BC_MAX_AXLES)
		return BC_EINVAL;
	/* N_j = a_j + sum_i B_ji F_i (SPEC 4.14's loads, linear in the forces) */
	if (bc_is_combination(v)) {
		/* SPEC 4.15's coupling balance is linear in the forces as well
		 * (z = sum F / W): its columns from unit forces */
		double f[BC_MAX_AXLES] = { 0 }, nb[BC_MAX_AXLES], w = bc_load_weight(ld), unit = 1e-3 * w;

		bc_combination_loads(v, ld, f, 0.0, a, NULL, NULL);
		for (i = 0; i < n; i++) {
			f[i] = unit;
			bc_combination_loads(v, ld, f, unit / w, nb, NULL, NULL);
			for (j = 0; j < n; j++)
				B[j][i] = (nb[j] - a[j]) / unit;
			f[i] = 0;
		}
		for (j = 0; j < n; j++) {
			if (!(want_n[j] >= 0))
				return BC_EINVAL;
			locked[j] = !isfinite(want_n[j]);
		}
	}
	for (j = 0; j < n && !bc_is_combination(v); j++) {
		const struct bc_axle *aj = &v->axle[j];
		double sg = aj->support == 0 ? 1 : -1;

		if (!(want_n[j] >= 0))
			return BC_EINVAL;
		a[j] = aj->share * ld->static_n[aj->support];
		for (i = 0; i < n; i++)
			B[j][i] = aj->share * sg * (h + v->support_k_m[v->axle[i].support]) / L +
				  (v->axle[i].support == aj->support ? aj->transfer_c : 0);
		locked[j] = !isfinite(want_n[j]); /* "as much as the surface gives" */
	}
	/* the active set: an axle wanting more than its lock limit is held at
	 * it (F_j = mu N_j), the others take what they want */
	for (it = 0; it < 4 * n + 4; it++) {
		double M[BC_MAX_AXLES][BC_MAX_AXLES], r[BC_MAX_AXLES], worst = 0;
		int add = -1, drop = -1;

		for (j = 0; j < n; j++) {
			for (i = 0; i < n; i++)
				M[j][i] = locked[j] ? (i == j ? 1 : 0) - mu * B[j][i] : i == j ? 1 : 0;
			r[j] = locked[j] ? mu * a[j] : want_n[j];
		}
		if (!solve(n, M, r, force_n))
			return BC_ENOROOT;
		for (j = 0; j < n; j++) {
			double lim = a[j], ex;

			for (i = 0; i < n; i++)
				lim += B[j][i] * force_n[i];
			lim *= mu;
			if (locked[j] && force_n[j] > want_n[j] * (1 + 1e-12)) {
				drop = j; /* it wants less than the surface gives */
				break;
			}
			ex = force_n[j] - lim;
			if (!locked[j] && ex > 1e-9 * fmax(1.0, fabs(lim)) && ex > worst) {
				worst = ex;
				add = j;
			}
		}
		if (drop >= 0)
			locked[drop] = false;
		else if (add >= 0)
			locked[add] = true;
		else
			break;
	}
	if (it == 4 * n + 4)
		return BC_ENOROOT; /* the active set cycles (a strongly coupled combination): no consistent lock set */
	for (j = 0; j < n; j++) {
		if (!isfinite(force_n[j]))
			return BC_ENOROOT;
		if (force_n[j] < 0)
			return BC_ELIFTOFF; /* a lock limit below zero: its load has gone */
	}
	return BC_OK;
}

/* With groups the intact axles share their line pressure: the largest
 * application pressure (at most p_hi) at which none of them is above its
 * lock limit, the failed axles at their fixed forces (bisection: the excess
 * grows with the pressure). */
static double shared_lock_pressure(const struct bc_vehicle *v, const struct bc_load *ld, enum bc_brake_state s,
				   double mu, const double *fixed, double p_hi)
{
	double lo = 0, hi = p_hi;
	int k;

	for (k = 0; k < 200 && hi - lo > 1e-9 * hi; k++) {
		double pa = k == 0 ? hi : 0.5 * (lo + hi), f[BC_MAX_AXLES], n[BC_MAX_AXLES];
		bool ok = true;
		int j;

		bc_axle_forces(v, pa, f);
		for (j = 0; j < v->naxles; j++)
			if (bc_state_axle_failed(v, s, j))
				f[j] = fixed[j];
		bc_axle_loads(v, ld, f, n, NULL);
		for (j = 0; j < v->naxles; j++)
			if (!bc_state_axle_failed(v, s, j) && f[j] > mu * n[j] * (1 + 1e-12))
				ok = false;
		if (k == 0 && ok)
			return hi; /* nothing locks up to p_hi */
		if (ok)
			lo = pa;
		else
			hi = pa;
	}
	return lo;
}

enum bc_status bc_state_forces(const struct bc_vehicle *v, const struct bc_load *ld, enum bc_brake_state s,
			       double pa, double mu, double p_max, struct bc_state_forces *out)
{
	double service[BC_MAX_AXLES], want[BC_MAX_AXLES], sw[BC_NSUPPORTS] = { 0, 0 }, sum;
	bool held[BC_MAX_AXLES];
	int count[BC_NSUPPORTS] = { 0, 0 };
	struct bc_surface_forces sf;
	struct bc_vehicle tmp;
	enum bc_status st;
	int i;

	v = bc_vehicle_at_state(v, ld, s, &tmp);
	/* the intact system on a surface follows its installed curve:
	 * bc_efficiency_at_mu, not this */
	if (!(mu >= 0) || (!(mu > 0) && s != BC_STATE_EMERGENCY && !(pa >= 0)) ||
	    (mu > 0 && s == BC_STATE_SERVICE))
		return BC_EINVAL;
	if (!(mu > 0) && s != BC_STATE_EMERGENCY)
		bc_axle_forces(v, pa, service);
	else if (mu > 0 && s != BC_STATE_EMERGENCY && isfinite(p_max))
		/* up to the lock limit, but no further than the system can push */
		bc_axle_forces(v, fmax(p_max, 0.0), service);
	else
		for (i = 0; i < v->naxles; i++)
			service[i] = BC_INF; /* up to the lock limit */
	for (i = 0; i < v->naxles; i++) {
		const struct bc_axle *ax = &v->axle[i];
		bool failed = bc_state_axle_failed(v, s, i);

		out->on_spring[i] = failed && ax->spring.present;
		if (failed) {
			want[i] = bc_axle_spring_force(ax);
			out->resp[i] = ax->spring.present ? ax->spring.response : ax->response;
		} else {
			/* an axle with no service brake cannot take the surface's force */
			want[i] = bc_axle_force_per_pa(ax) > 0 ? service[i] : 0.0;
			out->resp[i] = ax->response;
		}
		out->force_n[i] = want[i];
		out->locked[i] = false;
		sw[ax->support] += want[i];
		count[ax->support]++;
	}
	if (!(mu > 0))
		return BC_OK;
	if (count[0] == 1 && count[1] == 1) {
		/* two lone axles: the closed form of the same lock conditions
		 * (Gillespie 3-27, 3-28) */
		st = bc_surface_limit(ld, v->wheelbase_m, mu, sw, &sf);
		if (st != BC_OK)
			return st;
		for (i = 0; i < v->naxles; i++) {
			out->force_n[i] = sf.force_n[v->axle[i].support];
			held[i] = sf.locked[v->axle[i].support];
		}
	} else {
		/* axle groups: the intact axles' common pressure up to the first
		 * lock (or p_max), then every axle's own lock limit with the
		 * in-group transfer (a spring brake may be held at its) */
		if (s != BC_STATE_EMERGENCY) {
			double cap = isfinite(p_max) ? fmax(p_max, 0.0) : 1e9, pl, f[BC_MAX_AXLES];

			pl = shared_lock_pressure(v, ld, s, mu, want, cap);
			if (!isfinite(p_max) && !(pl < cap))
				return BC_ENOROOT; /* nothing locks: no limit on this surface */
			bc_axle_forces(v, pl, f);
			for (i = 0; i < v->naxles; i++)
				if (!bc_state_axle_failed(v, s, i))
					want[i] = bc_axle_force_per_pa(&v->axle[i]) > 0 ? f[i] : 0.0;
		}
		st = bc_axle_surface_limit(v, ld, mu, want, out->force_n, held);
		if (st != BC_OK)
			return st;
		sum = 0;
		for (i = 0; i < v->naxles; i++)
			sum += out->force_n[i];
		if (bc_is_combination(v) ? !(bc_combination_min_load(v, ld, out->force_n, sum / bc_load_weight(ld)) > 0)
					 : sum / bc_load_weight(ld) >= ld->a_m / ld->h_m)
			return BC_ELIFTOFF;
	}
	for (i = 0; i < v->naxles; i++)
		/* an intact axle at its limit is the wheels-unlocked maximum that
		 * --mu asks for; a spring brake held there has locked */
		out->locked[i] = held[i] && isfinite(want[i]) && bc_state_axle_failed(v, s, i);
	return BC_OK;
}

/* ---- retarder, eq 15 ---- */

enum bc_status bc_retarder(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_retarder_in *in,
			   struct bc_retarder_out *out)
{
	/* rolling resistance at the retarder's speed: f0 + f2 v^2 (SPEC 4.17) */
	double w = bc_load_weight(ld), q = in->force_n / w,
	       f = in->rolling ? v->rolling_resistance + v->rolling_f2_s2pm2 * in->speed_mps * in->speed_mps : 0.0;
	double M = v->rotating_mass_factor * ld->mass_kg, alpha, theta;

	if (!(in->force_n >= 0) || !(q < 1) || !(in->speed_mps >= 0) || !isfinite(in->speed_mps) ||
	    !(v->rotating_mass_factor >= 1))
		return BC_EINVAL;
	out->force_n = in->force_n;
	out->power_w = in->force_n * in->speed_mps;
	out->deceleration_mps2 = in->force_n / M;
	/* m g0 sin(alpha) = F_r + f_r m g0 cos(alpha):
	 * sqrt(1 + f^2) sin(alpha - atan f) = F_r / (m g0) */
	alpha = atan(f) + asin(q / sqrt(1 + f * f));
	out->grade_held = tan(alpha);
	out->acceleration_mps2 = BC_NAN;
	if (in->have_grade) {
		if (!isfinite(in->grade))
			return BC_EINVAL;
		theta = atan(in->grade);
		out->acceleration_mps2 = -(in->force_n + f * w * cos(theta) + w * sin(theta)) / M;
	}
	return BC_OK;
}
