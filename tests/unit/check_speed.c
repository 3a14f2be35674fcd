/* Loads and lock limits at a speed (SPEC 4.17): the PoliTo FSAE car by hand,
 * the balance-bar setting's round trip, and properties on random vehicles
 * of 2 to 5 axles with random downforce, drag and drag height: the loads
 * sum to W + F_L, the ideal point puts every axle at u = X / (W + F_L),
 * efficiencies never exceed 1, zero speed is the load at rest bit for bit,
 * z_max does not fall with more downforce, and b/L with the drag through
 * the CG gives the ideal share b/L + mu f_v h/L at every speed; the
 * quadrature on known integrals and against stop's closed form, the
 * driveline by hand, and the load sensitivity's ideal point and efficiency
 * on random vehicles. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"
#include "vehicle_load.h"

static uint64_t rng = 0x9e3779b97f4a7c15ULL;

START_TEST(polito_by_hand)
{
	/* m 275 kg, W = 2696.829 N, L 1.525, b 0.717, h 0.245; K_f = 0.58 x
	 * 1.504 = 0.87232, K_r = 0.58 x 1.696 = 0.98368, C = 0.58 x 1.12 =
	 * 0.6496 kg/m. At 110 km/h (v^2 = 933.642): F_Lf = 814.435, F_Lr =
	 * 918.405, F_D = 606.494 N; on mu 1.4 X = 1.4 (W + F_L) = 6201.536 N,
	 * N_f = W b/L + F_Lf + X h/L = 1267.96 + 814.435 + 996.31 = 3078.70 N,
	 * N_r = 1350.97 N, a = (X + F_D)/m = 24.7565 m/s^2. */
	struct bc_vehicle_doc d;
	struct bc_err e;
	struct bc_load ldv;
	struct bc_speed_terms t;
	struct bc_ideal_point ip;
	double w, x;

	ck_assert_msg(bc_vehicle_load_file("vehicles/polito-fsae.yaml", NULL, 0, &d, &e) == 0, "%s", e.msg);
	ck_assert_int_eq(bc_load_at_speed(&d.v, &d.v.loads[0], 110 / 3.6, &ldv, &t), BC_OK);
	ck_assert_rel(t.lift_n[0], 814.4346, 1e-6);
	ck_assert_rel(t.lift_n[1], 918.4049, 1e-6);
	ck_assert_rel(t.drag_n, 606.4938, 1e-6);
	ck_assert_double_eq_tol(t.moment_n, 0, 1e-12);
	w = bc_load_weight(&ldv);
	x = 1.4 * (w + ldv.lift_n);
	ck_assert_int_eq(bc_ideal_at(&d.v, &ldv, x / w, &ip), BC_OK);
	ck_assert_rel(ip.front_load_n, 3078.70, 2e-6);
	ck_assert_rel(ip.rear_load_n, 1350.97, 4e-6);
	ck_assert_rel(ip.front_share, 0.695018, 1e-6);
	ck_assert_rel(bc_speed_decel(&ldv, &t, x), 24.7565, 2e-6);
	ck_assert_rel(ip.front_force_n + ip.rear_force_n, x, 1e-12);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(bar_share_round_trip)
{
	/* the installed forces at any bar setting give that setting back,
	 * with push-out on both axles and a valve below its knee */
	struct bc_vehicle_doc d;
	struct bc_err e;
	int k;

	ck_assert_msg(bc_vehicle_load_file("vehicles/polito-fsae.yaml", NULL, 0, &d, &e) == 0, "%s", e.msg);
	d.v.axle[0].pushout_pa = 40e3;
	d.v.axle[1].pushout_pa = 70e3;
	d.v.valve.present = true;
	d.v.valve.knee_pa = 20e6;
	d.v.valve.slope = 0.3;
	for (k = 0; k < 9; k++) {
		double s = 0.35 + 0.04 * k, af = bc_piston_area(1, d.v.hyd.bar.front_mc_m);
		double ar = bc_piston_area(1, d.v.hyd.bar.rear_mc_m), f[BC_MAX_AXLES], got;

		d.v.hyd.bar.front_share = s;
		d.v.hyd.bar.k = (1 - s) * af / (s * ar);
		bc_axle_forces(&d.v, 3e6, f);
		ck_assert_int_eq(bc_bar_share_for_forces(&d.v, f, &got), BC_OK);
		ck_assert_rel(got, s, 1e-12);
	}
	/* above a knee of slope 0 the rear force says nothing about the bar */
	{
		double f[BC_MAX_AXLES], got;

		d.v.valve.knee_pa = 1e6;
		d.v.valve.slope = 0;
		bc_axle_forces(&d.v, 3e6, f);
		ck_assert_int_eq(bc_bar_share_for_forces(&d.v, f, &got), BC_ENOROOT);
		ck_assert(isnan(got));
	}
	bc_vehicle_doc_release(&d);
}
END_TEST

/* Random downforce (sometimes a lift), balance, drag and drag height. */
static void random_aero(struct bc_vehicle *v)
{
	double k = (bc_test_urand(&rng) - 0.2) * 8, beta = bc_test_urand(&rng);

	v->aero.downforce = true;
	v->aero.lift_k[0] = beta * k;
	v->aero.lift_k[1] = k - beta * k;
	v->aero.balance = beta;
	v->drag_c_kg_per_m = 4 * bc_test_urand(&rng);
	v->aero.has_drag_height = bc_test_urand(&rng) < 0.5;
	v->aero.drag_height_m = 2 * bc_test_urand(&rng);
}

START_TEST(random_vehicles_at_speed)
{
	int r, nok = 0, ngroups = 0;

	for (r = 0; r < 400; r++) {
		struct bc_vehicle v;
		struct bc_load ld, ldv, ld0;
		struct bc_speed_terms t;
		struct bc_ideal_point ip;
		double w, sp = 60 * bc_test_urand(&rng), n[BC_MAX_AXLES], sum = 0, mu, x;
		int j, k;

		bc_test_random_vehicle(&v, &ld, &rng);
		random_aero(&v);
		/* zero speed: the load at rest, bit for bit */
		ck_assert_int_eq(bc_load_at_speed(&v, &ld, 0, &ld0, NULL), BC_OK);
		ck_assert(memcmp(&ld0, &ld, sizeof ld) == 0);
		if (bc_load_at_speed(&v, &ld, sp, &ldv, &t) != BC_OK)
			continue; /* a lift that unloads a support: an error, tested by the CLI */
		nok++;
		ngroups += v.naxles > 2;
		w = bc_load_weight(&ldv);
		bc_static_axle_loads(&v, &ldv, n);
		for (j = 0; j < v.naxles; j++)
			sum += n[j];
		ck_assert_rel(sum, w + t.lift_total_n, 1e-12);
		/* every f_j at u at the ideal point, the forces summing to X */
		mu = 0.3 + 0.9 * bc_test_urand(&rng);
		x = mu * (w + ldv.lift_n);
		if (bc_ideal_at(&v, &ldv, x / w, &ip) == BC_OK) {
			double fx = 0, nx = 0;

			for (j = 0; j < v.naxles; j++) {
				ck_assert_rel(ip.axle_force_n[j] / ip.axle_load_n[j], mu, 1e-9);
				fx += ip.axle_force_n[j];
				nx += ip.axle_load_n[j];
			}
			ck_assert_rel(fx, x, 1e-9);
			ck_assert_rel(nx, w + ldv.lift_n, 1e-9);
		}
		/* efficiency against pressure and against mu never above 1 */
		for (k = 1; k <= 20; k++) {
			struct bc_pressure_point p;

			if (bc_efficiency_at_pressure(&v, &ldv, k * 0.5e6, &p) != BC_OK)
				break;
			ck_assert(p.efficiency <= 1 + 1e-12);
			ck_assert_rel(p.utilisation, p.z * w / (w + ldv.lift_n), 1e-12);
		}
		{
			struct bc_mu_point mp;

			if (bc_efficiency_at_mu(&v, &ldv, mu, &mp) == BC_OK && !mp.rear_liftoff) {
				ck_assert(mp.efficiency <= 1 + 1e-9);
				/* z_max is X / W at the first lock: efficiency x mu (W + F_L) / W */
				ck_assert_rel(mp.z_max, mp.efficiency * mu * (w + ldv.lift_n) / w, 1e-12);
			}
		}
	}
	ck_assert_int_ge(nok, 300);
	ck_assert_int_ge(ngroups, 100);
}
END_TEST

START_TEST(more_downforce_never_lowers_z_max)
{
	int r, j;

	for (r = 0; r < 200; r++) {
		struct bc_vehicle v;
		struct bc_load ld;
		double prev = -1, mu = 0.4 + bc_test_urand(&rng), beta = bc_test_urand(&rng);

		bc_test_random_vehicle(&v, &ld, &rng);
		v.aero.downforce = true;
		v.drag_c_kg_per_m = 2 * bc_test_urand(&rng);
		for (j = 0; j <= 8; j++) {
			struct bc_load ldv;
			struct bc_mu_point mp;
			double k = 0.5 * j;

			v.aero.lift_k[0] = beta * k;
			v.aero.lift_k[1] = k - beta * k;
			ck_assert_int_eq(bc_load_at_speed(&v, &ld, 40, &ldv, NULL), BC_OK);
			if (bc_efficiency_at_mu(&v, &ldv, mu, &mp) != BC_OK || mp.rear_liftoff)
				break;
			ck_assert(mp.z_max >= prev * (1 - 1e-12));
			prev = mp.z_max;
		}
	}
}
END_TEST

START_TEST(invariant_balance_at_b_over_l)
{
	/* beta = b/L and h_D = h: the ideal front share b/L + mu f_v h/L at
	 * every speed, the car's own (Gillespie 3-29 with z = mu f_v) */
	int r;

	for (r = 0; r < 200; r++) {
		struct bc_vehicle v;
		struct bc_load ld, ldv;
		struct bc_speed_terms t;
		struct bc_ideal_point ip;
		double L, b, k = 6 * bc_test_urand(&rng), mu = 0.2 + 1.5 * bc_test_urand(&rng), w;

		bc_test_car(&v, &ld, 1e-4, 1e-4);
		ld.static_n[0] = bc_load_weight(&ld) * (0.3 + 0.4 * bc_test_urand(&rng));
		ld.h_m = 0.2 + 0.5 * bc_test_urand(&rng);
		ck_assert_int_eq(bc_load_resolve(&ld, v.wheelbase_m), BC_OK);
		L = v.wheelbase_m;
		b = ld.b_m;
		v.drag_c_kg_per_m = 3 * bc_test_urand(&rng);
		v.aero.downforce = true;
		v.aero.lift_k[0] = k * b / L;
		v.aero.lift_k[1] = k - k * b / L;
		v.friction.has_slope = true;
		v.friction.slope_spm = -2e-3 * bc_test_urand(&rng);
		ck_assert_int_eq(bc_load_at_speed(&v, &ld, 70 * bc_test_urand(&rng), &ldv, &t), BC_OK);
		w = bc_load_weight(&ldv);
		if (bc_ideal_at(&v, &ldv, mu * t.friction_factor * (w + ldv.lift_n) / w, &ip) != BC_OK)
			continue;
		ck_assert_rel(ip.front_share, b / L + mu * t.friction_factor * ld.h_m / L, 1e-12);
	}
}
END_TEST

START_TEST(friction_factor_table_and_slope)
{
	struct bc_vehicle v;

	memset(&v, 0, sizeof v);
	ck_assert_double_eq(bc_friction_speed_factor(&v, 30), 1);
	v.friction.nspeed = 2;
	v.friction.speed_mps[0] = 0;
	v.friction.factor[0] = 1;
	v.friction.speed_mps[1] = 200 / 3.6;
	v.friction.factor[1] = 0.88;
	ck_assert_rel(bc_friction_speed_factor(&v, 100 / 3.6), 0.94, 1e-14);
	ck_assert_rel(bc_friction_speed_factor(&v, 300 / 3.6), 0.88, 1e-14); /* constant beyond */
	ck_assert_rel(bc_friction_speed_factor(&v, 0), 1, 1e-14);
	memset(&v.friction, 0, sizeof v.friction);
	v.friction.has_slope = true;
	v.friction.slope_spm = -6e-4;
	ck_assert_rel(bc_friction_speed_factor(&v, 50), 0.97, 1e-14);
	ck_assert_double_eq(bc_friction_speed_factor(&v, 1e5), 0); /* never below 0 */
}
END_TEST

/* int_0^1 x^5 = 1/6, int_0^pi sin = 2, int_0^2 |x - 1| = 1 (a kink in the
 * middle of a GK15 interval), all to 1e-12 */
static int quad_test_fn(const void *ctx, double x, double *y)
{
	(void)ctx;
	y[0] = x * x * x * x * x;
	y[1] = sin(x * BC_PI);
	y[2] = fabs(2 * x - 1);
	return 0;
}

START_TEST(quadrature_by_hand)
{
	double q[3];

	ck_assert_int_eq(bc_quad_gk15(quad_test_fn, NULL, 0, 1, 3, 3, 1e-13, q), BC_OK);
	ck_assert_rel(q[0], 1.0 / 6, 1e-12);
	ck_assert_rel(q[1], 2 / BC_PI, 1e-12);
	ck_assert_rel(q[2], 0.5, 1e-12);
}
END_TEST

START_TEST(stop_quadrature_is_the_closed_form)
{
	/* a constant friction table makes --mu's force follow the speed model
	 * (the quadrature) though it is constant: the closed form's answer */
	struct bc_vehicle v;
	struct bc_load ld;
	struct bc_stop_in in;
	struct bc_stop_out a, b;
	struct bc_application app;

	bc_test_car(&v, &ld, 1.2e-4, 0.5e-4);
	v.drag_c_kg_per_m = 0.4;
	v.rolling_resistance = 0.012;
	memset(&in, 0, sizeof in);
	in.v0_mps = 35;
	in.aero = in.rolling = true;
	in.energy_terms = true;
	bc_stop_front_share(&in, 0.7);
	ck_assert_int_eq(bc_unlocked_application(&v, &ld, 0.9, BC_INF, BC_LIM_NONE, &app), BC_OK);
	in.brake_force_n = app.z * bc_load_weight(&ld);
	ck_assert_int_eq(bc_stop(&v, &ld, &in, &a), BC_OK);
	ck_assert(!a.quadrature);
	v.friction.nspeed = 1;
	v.friction.factor[0] = 1;
	in.surface_mu = 0.9;
	in.surface_p_max_pa = BC_INF;
	ck_assert_int_eq(bc_stop(&v, &ld, &in, &b), BC_OK);
	ck_assert(b.quadrature);
	ck_assert_rel(b.distance_m, a.distance_m, 1e-10);
	ck_assert_rel(b.time_s, a.time_s, 1e-10);
	/* the energies: brake + rolling + drag = kinetic */
	ck_assert_rel(b.brake_energy_j + b.rolling_energy_j + b.drag_energy_j, b.kinetic_energy_j, 1e-9);
	ck_assert_rel(a.brake_energy_j + a.rolling_energy_j + a.drag_energy_j, a.kinetic_energy_j, 1e-9);
}
END_TEST

START_TEST(driveline_by_hand)
{
	/* T_w = 20 x 1.6 x 3.5 / 0.9 = 124.444 N*m on the rear, F_E = T_w /
	 * 0.3 = 414.815 N above the declutch speed, 0 at or below it */
	struct bc_vehicle v;
	struct bc_load ld;
	double f[BC_MAX_AXLES];

	bc_test_car(&v, &ld, 1e-4, 1e-4);
	v.driveline.present = true;
	v.driveline.split[1] = 1;
	v.driveline.engine_braking_nm = 20;
	v.driveline.ngears = 3;
	v.driveline.gear_ratio[0] = 2.6;
	v.driveline.gear_ratio[1] = 2.0;
	v.driveline.gear_ratio[2] = 1.6;
	v.driveline.final_drive = 3.5;
	v.driveline.efficiency = 0.9;
	v.driveline.declutch_mps = 4;
	ck_assert_rel(bc_driveline_wheel_torque(&v, 3), 20 * 1.6 * 3.5 / 0.9, 1e-15);
	ck_assert_rel(bc_driveline_forces(&v, 3, 10, f), 20 * 1.6 * 3.5 / 0.9 / 0.3, 1e-15);
	ck_assert_double_eq(f[0], 0);
	ck_assert_double_eq(bc_driveline_forces(&v, 3, 4, f), 0);
	ck_assert(isnan(bc_driveline_wheel_torque(&v, 4)));
	/* engaged, the installed curve starts at the driveline's force: the
	 * rear's lock on mu comes at a lower pressure by F_E / (n G / r) */
	{
		struct bc_vehicle w = v;
		double p0, p1;

		bc_driveline_forces(&w, 3, 10, w.drive_n);
		ck_assert_int_eq(bc_lock_pressure(&v, &ld, 1, 0.8, &p0), BC_OK);
		ck_assert_int_eq(bc_lock_pressure(&w, &ld, 1, 0.8, &p1), BC_OK);
		ck_assert(p1 < p0);
		ck_assert_int_eq(bc_driveline_locks(&w, &ld, 0.8), -1);
		ck_assert_int_eq(bc_driveline_locks(&w, &ld, 0.05), 1); /* 415 N > 0.05 x 4 kN */
	}
}
END_TEST

START_TEST(load_sensitivity_properties)
{
	/* random two- and more-axle vehicles without in-group transfer: at the
	 * ideal point every axle is at its limit mu ((1 - s) N + s N^2 / (n
	 * N_ref)), the forces sum to X; the installed first lock gives an
	 * efficiency <= 1 at the point; s = 0 is constant friction */
	int r, nok = 0;

	for (r = 0; r < 300; r++) {
		struct bc_vehicle v;
		struct bc_load ld;
		struct bc_ideal_point ip, ip0;
		struct bc_mu_point mp, mp0;
		double mu = 0.3 + bc_test_urand(&rng), w, xsum = 0;
		bool falling;
		int j;

		bc_test_random_vehicle(&v, &ld, &rng);
		for (j = 0; j < v.naxles; j++)
			v.axle[j].transfer_c = 0;
		bc_supports_transfer(&v);
		w = bc_load_weight(&ld);
		v.friction.has_load = true;
		v.friction.ref_load_n = w / v.naxles / 2 * (0.8 + 0.6 * bc_test_urand(&rng));
		for (j = 0; j < v.naxles; j++)
			v.friction.tyres[j] = 2;
		v.friction.sensitivity = 0;
		{
			struct bc_vehicle c = v;
			struct bc_mu_point mc;

			c.friction.has_load = false;
			if (bc_efficiency_at_mu(&c, &ld, mu, &mc) == BC_OK && bc_efficiency_at_mu(&v, &ld, mu, &mp0) == BC_OK) {
				ck_assert_rel(mp0.z_max, mc.z_max, 1e-9);
				ck_assert_rel(mp0.efficiency, mc.efficiency, 1e-9);
			}
			ck_assert_int_eq(bc_ideal_on_mu(&v, &ld, mu, &ip0, &falling), bc_ideal_on_mu(&c, &ld, mu, &ip, &falling));
		}
		v.friction.sensitivity = -0.3 * bc_test_urand(&rng);
		if (bc_ideal_on_mu(&v, &ld, mu, &ip, &falling) != BC_OK || falling)
			continue;
		for (j = 0; j < v.naxles; j++) {
			double n = ip.axle_load_n[j], s = v.friction.sensitivity;

			ck_assert_rel(ip.axle_force_n[j], mu * ((1 - s) * n + s * n * n / (2 * v.friction.ref_load_n)), 1e-12);
			xsum += ip.axle_force_n[j];
		}
		ck_assert_rel(xsum, ip.z * w, 1e-12);
		if (bc_efficiency_at_mu(&v, &ld, mu, &mp) == BC_OK && !mp.rear_liftoff) {
			ck_assert(mp.efficiency <= 1 + 1e-9);
			nok++;
		}
	}
	ck_assert_int_ge(nok, 100);
}
END_TEST

static Suite *speed_suite(void)
{
	Suite *s = suite_create("speed");
	TCase *t = tcase_create("core");

	tcase_add_test(t, polito_by_hand);
	tcase_add_test(t, bar_share_round_trip);
	tcase_add_test(t, random_vehicles_at_speed);
	tcase_add_test(t, more_downforce_never_lowers_z_max);
	tcase_add_test(t, invariant_balance_at_b_over_l);
	tcase_add_test(t, friction_factor_table_and_slope);
	tcase_add_test(t, quadrature_by_hand);
	tcase_add_test(t, stop_quadrature_is_the_closed_form);
	tcase_add_test(t, driveline_by_hand);
	tcase_add_test(t, load_sensitivity_properties);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(speed_suite)
