/* Loads and friction at a speed (SPEC 4.17). */
#include <math.h>

#include "bc_core.h"

double bc_friction_speed_factor(const struct bc_vehicle *v, double speed_mps)
{
	const struct bc_friction *f = &v->friction;
	int i;

	if (f->has_slope)
		return fmax(0.0, 1 + f->slope_spm * speed_mps);
	if (f->nspeed <= 0)
		return 1;
	if (speed_mps <= f->speed_mps[0])
		return f->factor[0];
	for (i = 1; i < f->nspeed; i++)
		if (speed_mps <= f->speed_mps[i]) {
			double u = (speed_mps - f->speed_mps[i - 1]) / (f->speed_mps[i] - f->speed_mps[i - 1]);

			return f->factor[i - 1] + u * (f->factor[i] - f->factor[i - 1]);
		}
	return f->factor[f->nspeed - 1];
}

bool bc_aero_moves_loads(const struct bc_vehicle *v)
{
	return v->aero.downforce || v->aero.has_drag_height;
}

double bc_speed_decel(const struct bc_load *ld, const struct bc_speed_terms *t, double x_n)
{
	return (x_n + (t ? t->drag_n : 0)) / ld->mass_kg;
}

enum bc_status bc_load_at_speed(const struct bc_vehicle *v, const struct bc_load *ld, double speed_mps,
				struct bc_load *out, struct bc_speed_terms *t)
{
	struct bc_speed_terms tt;
	double v2 = speed_mps * speed_mps, w = bc_load_weight(ld), L = v->wheelbase_m;
	int s, j;

	if (!t)
		t = &tt;
	*out = *ld;
	t->speed_mps = speed_mps;
	t->friction_factor = bc_friction_speed_factor(v, speed_mps);
	t->drag_n = v->drag_c_kg_per_m * v2;
	t->drag_height_m = v->aero.has_drag_height ? v->aero.drag_height_m : ld->h_m;
	t->lift_total_n = 0;
	for (s = 0; s < BC_NSUPPORTS; s++) {
		t->lift_n[s] = v->aero.lift_k[s] * v2;
		t->lift_total_n += t->lift_n[s];
	}
	for (j = 0; j < v->naxles; j++)
		t->lift_axle_n[j] = v->axle[j].share * t->lift_n[v->axle[j].support];
	/* moments about the second support's contact: a drag above the CG
	 * (h_D > h) lifts the first support's load, below it adds to it */
	t->moment_n = t->drag_n * (ld->h_m - t->drag_height_m) / L;
	if (!(speed_mps >= 0) || !isfinite(speed_mps))
		return BC_EINVAL;
	if (!(fabs(t->lift_n[0]) > 0) && !(fabs(t->lift_n[1]) > 0) && !(fabs(t->moment_n) > 0))
		return BC_OK; /* at rest, or no aero term moves a load */
	if (bc_is_combination(v))
		return BC_EINVAL;
	out->static_n[0] = ld->static_n[0] + t->lift_n[0] + t->moment_n;
	out->static_n[1] = ld->static_n[1] + t->lift_n[1] - t->moment_n;
	out->lift_n = t->lift_total_n;
	out->b_m = out->static_n[0] * L / w;
	out->a_m = out->static_n[1] * L / w; /* W a / L is the second support's load */
	if (!(out->static_n[0] > 0) || !(out->static_n[1] > 0))
		return BC_EINVAL;
	return BC_OK;
}

/* Ground force of circuit c's axles at their circuit pressure q (the
 * valve, then push-out, as installed). */
static double circuit_force(const struct bc_vehicle *v, int c, double q)
{
	double f = 0;
	int j;

	for (j = 0; j < v->naxles; j++) {
		const struct bc_axle *ax = &v->axle[j];

		if (ax->circuit == c)
			f += bc_axle_force(ax, ax->valved ? bc_valve_pressure(&v->valve, q) : q);
	}
	return f;
}

/* The least circuit pressure at which circuit c gives force_n: bisection on
 * the monotone installed force to the last bit. NaN where it never does,
 * or where its valve's slope is 0 there (any pressure above the knee). */
static double circuit_pressure_for(const struct bc_vehicle *v, int c, double force_n)
{
	double lo = 0, hi = 1e5;
	int i, j;

	if (!(force_n > 0))
		return BC_NAN;
	for (i = 0; circuit_force(v, c, hi) < force_n; i++) {
		if (i >= 60)
			return BC_NAN; /* beyond 1e23 Pa: never */
		lo = hi;
		hi *= 2;
	}
	for (i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
		double mid = 0.5 * (lo + hi);

		if (circuit_force(v, c, mid) < force_n)
			lo = mid;
		else
			hi = mid;
	}
	for (j = 0; j < v->naxles; j++)
		if (v->axle[j].circuit == c && v->axle[j].valved && v->valve.present && !(v->valve.slope > 0) &&
		    hi >= v->valve.knee_pa)
			return BC_NAN;
	return hi;
}

enum bc_status bc_bar_share_for_forces(const struct bc_vehicle *v, const double *axle_force_n, double *share)
{
	double f[2] = { 0, 0 }, q[2], k, af, ar;
	int j, c;

	*share = BC_NAN;
	if (!v->hyd.bar.present)
		return BC_EINVAL;
	for (j = 0; j < v->naxles; j++)
		f[v->axle[j].circuit == BC_FRONT ? 0 : 1] += axle_force_n[j];
	for (c = 0; c < 2; c++) {
		q[c] = circuit_pressure_for(v, c, f[c]);
		if (!isfinite(q[c]))
			return BC_ENOROOT;
	}
	k = q[1] / q[0];
	af = bc_piston_area(1, v->hyd.bar.front_mc_m);
	ar = bc_piston_area(1, v->hyd.bar.rear_mc_m);
	*share = af / (af + k * ar); /* k = (1 - s) A_f / (s A_r) */
	return BC_OK;
}

bool bc_bar_beyond_range(double share)
{
	double r = share / (1 - share);

	return !(r >= 0.5 && r <= 2);
}

enum bc_status bc_bar_setting_for_share(const struct bc_vehicle *v, double phi, double *share, double *k)
{
	struct bc_vehicle w = *v;
	double r[2][2] = { { 0, 0 }, { 0, 0 } }, num, den, af, ar; /* [support][circuit] */
	int j;

	*share = *k = BC_NAN;
	if (!v->hyd.bar.present || !(phi > 0) || !(phi < 1))
		return BC_EINVAL;
	w.hyd.bar.k = 1; /* each circuit's force per unit of its own line pressure */
	for (j = 0; j < w.naxles; j++)
		r[bc_axle_side(&w, j)][w.axle[j].circuit == BC_FRONT ? 0 : 1] +=
			bc_circuit_pressure(&w, w.axle[j].circuit, bc_axle_force_per_pa(&w.axle[j]));
	/* phi = (r00 + k r01) / (r00 + r10 + k (r01 + r11)), solved for k */
	num = r[0][0] - phi * (r[0][0] + r[1][0]);
	den = phi * (r[0][1] + r[1][1]) - r[0][1];
	if (!(fabs(den) > 0) || !(num / den > 0) || !isfinite(num / den))
		return BC_ENOROOT;
	*k = num / den;
	af = bc_piston_area(1, v->hyd.bar.front_mc_m);
	ar = bc_piston_area(1, v->hyd.bar.rear_mc_m);
	*share = af / (af + *k * ar);
	return BC_OK;
}

double bc_driveline_wheel_torque(const struct bc_vehicle *v, int gear)
{
	const struct bc_driveline *d = &v->driveline;

	if (!d->present || gear < 1 || gear > d->ngears)
		return BC_NAN;
	/* power flows from the wheels into the engine: the losses add to the
	 * retarding torque */
	return d->engine_braking_nm * d->gear_ratio[gear - 1] * d->final_drive / d->efficiency;
}

double bc_driveline_forces(const struct bc_vehicle *v, int gear, double speed_mps, double *force_n)
{
	double tw = bc_driveline_wheel_torque(v, gear), sum = 0;
	bool engaged = isfinite(tw) && speed_mps > v->driveline.declutch_mps;
	int j;

	for (j = 0; j < v->naxles; j++) {
		force_n[j] = engaged && v->driveline.split[j] > 0
				     ? tw * v->driveline.split[j] / v->axle[j].tire_radius_m : 0.0;
		sum += force_n[j];
	}
	return sum;
}

int bc_driveline_locks(const struct bc_vehicle *v, const struct bc_load *ld, double mu)
{
	double n[BC_MAX_AXLES];
	int j;

	/* the brakes off: the tyres carry the driveline's force alone */
	bc_axle_loads(v, ld, v->drive_n, n, NULL);
	for (j = 0; j < v->naxles; j++) {
		/* the lock limit mu N, or mu f_N N with a load sensitivity */
		double lim = mu * n[j];

		if (v->friction.has_load)
			lim *= 1 + v->friction.sensitivity * (n[j] / v->friction.tyres[j] / v->friction.ref_load_n - 1);
		if (v->drive_n[j] > 0 && !(v->drive_n[j] <= lim))
			return j;
	}
	return -1;
}
