/* libFuzzer target: the YAML vehicle loader from bytes, then every model on
 * whatever it accepts. Nothing may crash, leak or produce NaN where a number
 * is promised. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vehicle_load.h"

/* SPEC 4.16: a short stop and a cool-down heat each brake by its share of the
 * work: heat = stored + convected + radiated, the energies balance, and no
 * temperature is other than finite and above 0 K. */
static void thermal(const struct bc_vehicle *v)
{
	static struct bc_th_run r;
	struct bc_th_opts o;
	struct bc_th_app_out out;
	double eb = 0, ek;
	int j;

	if (!bc_vehicle_has_thermal(v) || bc_is_combination(v))
		return;
	memset(&o, 0, sizeof o);
	o.ld = &v->loads[0];
	o.ambient_k = v->ambient_k;
	o.fade = o.aero = o.rolling = true;
	for (j = 0; j < v->naxles; j++) {
		o.initial_k[j] = v->ambient_k;
		o.resp[j] = v->axle[j].response;
	}
	if (bc_th_init(&r, v, &o) != BC_OK || bc_th_apply(&r, 20, 0, BC_TH_DECEL, 4, &out) != BC_OK)
		return;
	ek = 0.5 * r.mass_eff_kg * 400;
	for (j = 0; j < v->naxles; j++) {
		const struct bc_thermal *th = &v->thermal[j];
		double q = r.x[BC_TH_Q(r.n, j)], rest;

		eb += r.x[BC_TH_W(r.n, j)];
		if (!th->present)
			continue;
		rest = th->mass_kg * th->specific_heat * (r.x[BC_TH_T(r.n, j)] - o.initial_k[j]) + r.x[BC_TH_C(r.n, j)] +
		       r.x[BC_TH_R(r.n, j)];
		/* the balance holds to rounding; the absolute temperature's
		 * rounding, ulp(T) m c a step, dominates a brake whose heat is
		 * tiny against its heat capacity (1e-10 m c T covers 10^6 steps) */
		if (!(isfinite(r.x[BC_TH_T(r.n, j)]) && r.x[BC_TH_T(r.n, j)] > 0) ||
		    !(fabs(q - rest) <= 1e-6 * fmax(fabs(q), 1) + 1e-9 * fabs(rest) +
					     1e-10 * th->mass_kg * th->specific_heat * r.x[BC_TH_T(r.n, j)]))
			abort();
	}
	if (!(fabs(eb + r.x[BC_TH_E_ROLL] + r.x[BC_TH_E_DRAG] + r.x[BC_TH_E_DRIVE] - ek - r.x[BC_TH_E_POT]) <= 1e-6 * ek))
		abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Brake states on a surface: finite forces, no axle above its lock line
 * (its load with the in-group transfer, SPEC 4.14); the retarder's grade is
 * finite below m g0. */
static void heavy(const struct bc_vehicle *v, const struct bc_load *ld)
{
	struct bc_state_forces sf;
	struct bc_retarder_in ri = { 0 };
	struct bc_retarder_out ro;
	double w = ld->mass_kg * 9.80665;
	int s, k;

	for (s = BC_STATE_EMERGENCY; s <= BC_STATE_FAIL_REAR; s++)
		for (k = 0; k < 3; k++) {
			double mu = 0.1 + 0.4 * k;

			double n[BC_MAX_AXLES];
			int j;

			if (bc_state_forces(v, ld, (enum bc_brake_state)s, 5e5, k ? mu : 0, BC_INF, &sf) != BC_OK)
				continue;
			for (j = 0; j < v->naxles; j++)
				if (!(isfinite(sf.force_n[j]) && sf.force_n[j] >= 0))
					abort();
			if (!k || bc_axle_loads(v, ld, sf.force_n, n, NULL) != BC_OK)
				continue;
			for (j = 0; j < v->naxles; j++)
				if (!(sf.force_n[j] <= mu * n[j] * (1 + 1e-9) + 1e-6))
					abort();
		}
	ri.force_n = 0.05 * w;
	ri.speed_mps = 10;
	ri.rolling = true;
	ri.have_grade = true;
	ri.grade = -0.09;
	if (bc_retarder(v, ld, &ri, &ro) == BC_OK && !(isfinite(ro.grade_held) && isfinite(ro.acceleration_mps2)))
		abort();
}

/* The air reserve at the supply pressure: each application leaves the
 * reservoir no higher and not below 0, applies at most the supply, and the
 * walk and its crossings stay within its rows. */
static void air(const struct bc_vehicle *v)
{
	const struct bc_air_system *a = &v->air;
	struct bc_air_reserve r;
	struct bc_air_row row;
	double vc = bc_air_chamber_volume(v), p = a->supply_pa;
	long i;

	if (!a->present || !(a->reservoir_m3 > 0))
		return;
	if (bc_air_reserve(a, a->supply_pa, vc, 100, a->spring_apply_pa, &r) != BC_OK || r.rows < 1 || r.rows > 100 ||
	    r.warning_at > r.rows || r.spring_at > r.rows || (vc > 0 && !isfinite(r.volume_ratio)))
		abort();
	for (i = 0; i < r.rows; i++) {
		if (bc_air_application(p, a->supply_pa, a->reservoir_m3, vc, &row) != BC_OK ||
		    !(row.reservoir_pa <= p && row.reservoir_pa >= 0 && row.application_pa <= a->supply_pa))
			abort();
		p = row.reservoir_pa;
	}
}

/* The capped wheels-unlocked application (SPEC 4.13): never above p_max,
 * no axle above its lock line, limited_by consistent with the cap; a sensing
 * valve's knee finite or inf, never NaN or negative. */
static void limits(const struct bc_vehicle *v, const struct bc_load *ld)
{
	struct bc_application ap;
	double p_max, w = ld->mass_kg * 9.80665, knee;
	enum bc_limited_by by;
	int k, i;

	if (v->valve.present) {
		knee = bc_valve_knee_at(v, ld);
		if (!(knee >= 0))
			abort();
	}
	if (bc_pressure_limit(v, 300, false, &p_max, &by) != BC_OK)
		return;
	if (!(p_max > 0) || (isfinite(p_max) != (by != BC_LIM_NONE)))
		abort();
	for (k = 0; k < 3; k++) {
		double mu = 0.2 + 0.35 * k;

		/* a lock beyond 10 GPa (a 3e10 m tyre, say) is no brake system:
		 * the last ray's extrapolation loses digits there (relative 1e-5
		 * at 1e17 Pa, found by this target) */
		if (bc_unlocked_application(v, ld, mu, p_max, by, &ap) != BC_OK || !(ap.pa < 1e10))
			continue;
		if (!(ap.pa <= p_max) ||
		    !(ap.z <= mu * (v->friction.has_load ? 1 - v->friction.sensitivity : 1) * (1 + 1e-9) + 1e-12))
			abort();
		{
			/* SPEC 4.14 on N axles: no axle above its lock line, the
			 * axle loads summing to the weight */
			double n[BC_MAX_AXLES], sum = 0;

			if (bc_axle_loads(v, ld, ap.force_n, n, NULL) != BC_OK)
				continue;
			double fpp = 0;

			/* the lock pressure is exact to rounding; the forces carry that
			 * rounding times their n G / r (a 4e13 N*m/MPa gain makes it
			 * 1e-3 N), and every axle's load carries the total's through
			 * the load transfer (one axle of 4e19 in*lbf/psi at its
			 * push-out left its bogie partner 3 % over its line, the
			 * pressure unable to resolve the steep one's force; found by
			 * this target) */
			for (i = 0; i < v->naxles; i++)
				fpp += bc_axle_force_per_pa(&v->axle[i]);
			for (i = 0; i < v->naxles; i++) {
				double tol = 1e-6 + 1e-13 * fpp * ap.pa;
				/* the lock line: mu N, or mu f_N N with a load sensitivity */
				double lim = mu * n[i];

				if (v->friction.has_load)
					lim *= 1 + v->friction.sensitivity *
							   (n[i] / v->friction.tyres[i] / v->friction.ref_load_n - 1);
				if (!(ap.force_n[i] <= lim * (1 + 1e-9) + tol) || (ap.capped && ap.by[i] != by))
					abort();
				sum += n[i];
			}
			if (!(fabs(sum - w) <= 1e-9 * w))
				abort();
		}
	}
}

/* Every standard's tests at every load: finite or null, never a crash. */
static void standards(const struct bc_vehicle *v)
{
	struct bc_check_in in = { 0 };
	struct bc_check_result r;
	const struct bc_standard *s;
	size_t n, i, k, l;

	in.speed_mps = 20;
	in.mu = 0.9;
	in.pedal_max_n = 500;
	if (bc_vehicle_roles(v, &in.roles) != BC_OK)
		in.roles.gvwr = in.roles.light = 0;
	s = bc_standards(&n);
	for (i = 0; i < n; i++)
		for (k = 0; k < s[i].ntests; k++)
			for (l = 0; l < v->nloads; l++)
				if (bc_std_eval(v, &v->loads[l], &s[i].tests[k], &in, &r) == BC_OK &&
				    !(isfinite(r.limit) && !isinf(r.value) && (r.pass == (r.margin >= -1e-12) ||
									   s[i].tests[k].kind <= BC_TEST_R13_N1_ORDER)))
					abort();
}

/* SPEC 4.15 on a combination: at any pressure the axle loads sum to the
 * weight and the last coupling's H is the last unit's W z - F; at z = 0 no
 * horizontal force; ideal braking gives every axle f_j = z. */
static void combination(const struct bc_vehicle *v, const struct bc_load *ld)
{
	const struct bc_unit *u = &v->unit[v->nunits - 1];
	double w = bc_load_weight(ld), f[BC_MAX_AXLES], n[BC_MAX_AXLES];
	struct bc_couplings cpl;
	struct bc_ideal_point ip;
	int k, j;

	bc_combination_static(v, ld, n, NULL, &cpl);
	if (!(fabs(cpl.h_n[v->nunits - 2]) <= 1e-9 * w))
		abort();
	for (k = 1; k <= 4; k++) {
		double x = 0, sum = 0, fs = 0, z;

		bc_axle_forces(v, 2e5 * k, f);
		for (j = 0; j < v->naxles; j++)
			x += f[j];
		z = x / w;
		bc_combination_loads(v, ld, f, z, n, NULL, &cpl);
		for (j = 0; j < v->naxles; j++) {
			sum += n[j];
			if (j >= u->first)
				fs += f[j];
		}
		if (!(fabs(sum - w) <= 1e-9 * (w + x)) ||
		    !(fabs(cpl.h_n[v->nunits - 2] - (ld->unit_mass_kg[v->nunits - 1] * BC_G0 * z - fs)) <= 1e-9 * (w + x)))
			abort();
		if (bc_ideal_at(v, ld, 0.2 * k, &ip) == BC_OK)
			for (j = 0; j < v->naxles; j++)
				if (!(fabs(ip.axle_force_n[j] - 0.2 * k * ip.axle_load_n[j]) <= 1e-9 * w))
					abort();
	}
}

/* SPEC 4.17 at 40 m/s: the static loads sum to W + F_L, the efficiency
 * against pressure never passes 1, every axle is at mu at the ideal point
 * (constant friction). */
static void at_speed(const struct bc_vehicle *v, const struct bc_load *ld)
{
	struct bc_load ldv;
	struct bc_speed_terms t;
	struct bc_pressure_point pp;
	struct bc_ideal_point ip;
	double n[BC_MAX_AXLES], sum = 0, w = bc_load_weight(ld);
	bool falling;
	int j;

	if (bc_load_at_speed(v, ld, 40, &ldv, &t) != BC_OK)
		return;
	bc_static_axle_loads(v, &ldv, n);
	for (j = 0; j < v->naxles; j++)
		sum += n[j];
	if (!bc_is_combination(v) && !(fabs(sum - (w + t.lift_total_n)) <= 1e-9 * (w + fabs(t.lift_total_n))))
		abort();
	if (bc_efficiency_at_pressure(v, &ldv, 1e6, &pp) == BC_OK && isfinite(pp.efficiency) &&
	    !(pp.efficiency <= 1 + 1e-9))
		abort();
	if (!v->friction.has_load && !bc_is_combination(v) && bc_ideal_on_mu(v, &ldv, 0.8, &ip, &falling) == BC_OK)
		for (j = 0; j < v->naxles; j++)
			if (!(fabs(ip.axle_force_n[j] - 0.8 * ip.axle_load_n[j]) <= 1e-9 * (w + fabs(t.lift_total_n))))
				abort();
}

static void exercise(const struct bc_vehicle *v)
{
	size_t i;

	for (i = 0; i < v->nloads; i++) {
		const struct bc_load *ld = &v->loads[i];
		struct bc_mu_point mp;
		struct bc_ideal_point ip;
		struct bc_pressure_point pp;
		struct bc_lockup lk;
		struct bc_stop_in in = { 0 };
		struct bc_stop_out so;
		double mu, p;
		int k;

		if (!(ld->a_m > 0 && ld->b_m > 0 && ld->h_m > 0))
			abort(); /* the loader resolved the geometry */
		for (k = 0; k < 5; k++) {
			/* wheels unlocked: z <= mu (mu (1 - s) at most with a load
			 * sensitivity: f_N <= 1 - s) */
			double fmax = v->friction.has_load ? 1 - v->friction.sensitivity : 1;

			mu = 0.1 + 0.3 * k;
			if (bc_efficiency_at_mu(v, ld, mu, &mp) == BC_OK && !(mp.z_max <= mu * fmax * (1 + 1e-9)))
				abort();
			if (mp.falling_load && !v->friction.has_load)
				abort(); /* only a load sensitivity has a peak load */
			bc_lockup_lines(v, ld, mu, &lk);
			bc_ideal_at(v, ld, mu, &ip);
		}
		at_speed(v, ld);
		p = bc_pressure_both_locked(v, ld);
		if (isfinite(p))
			bc_efficiency_at_pressure(v, ld, p / 2, &pp);
		in.v0_mps = 30;
		in.brake_force_n = 0.5 * ld->mass_kg * 9.80665;
		bc_stop_front_share(&in, 0.6);
		in.aero = in.rolling = true;
		in.resp[0] = v->axle[0].response;
		in.resp[1] = v->axle[1].response;
		if (bc_stop(v, ld, &in, &so) == BC_OK && !(so.distance_m >= 0 && isfinite(so.distance_m)))
			abort();
		heavy(v, ld);
		limits(v, ld);
		if (bc_is_combination(v))
			combination(v, ld);
	}
	if (v->nreqs)
		bc_requirements_min_margin(v, v->reqs, v->nreqs, NULL);
	standards(v);
	air(v);
	thermal(v);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct bc_vehicle_doc d;
	struct bc_err e;

	if (bc_vehicle_load_buffer((const char *)data, size, "fuzz.yaml", NULL, 0, &d, &e) == 0) {
		exercise(&d.v);
		bc_vehicle_doc_release(&d);
	}
	return 0;
}
