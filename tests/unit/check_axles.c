/* The N-axle vehicle (SPEC 4.14) by hand: the walking beam of the SPEC's
 * hand calculation, the whole vehicle's moment balance with in-group
 * transfer, static loads at zero force, a tridem's c_j, the ideal
 * distribution, a tandem without transfer, the two-axle vehicle as the N = 2
 * case, the layouts bc_supports_resolve refuses, and the 6x4 truck's
 * per-axle table against an independent hand calculation
 * (tests/golden/truck-6x4-hand.txt). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"

/* A steer axle at 0 and a tandem at x1 / x1 + s sharing its load equally
 * with c = (+C, -C), gain brakes g0, g1, g2 (two per axle, 0.5 m tyres);
 * W with its CG at x_cg, height h. */
static void truck(struct bc_vehicle *v, struct bc_load *ld, double x1, double s, double C, double w, double xcg,
		  double h)
{
	const double g[3] = { 1.0e-3, 1.4e-3, 1.4e-3 };
	int j;

	memset(v, 0, sizeof *v);
	memset(ld, 0, sizeof *ld);
	v->naxles = 3;
	for (j = 0; j < 3; j++) {
		struct bc_axle *a = &v->axle[j];

		a->count = 2;
		a->type = BC_BRAKE_GAIN;
		a->gain_m3 = g[j];
		a->brake_factor = BC_NAN;
		a->tire_radius_m = 0.5;
		a->position_m = j == 0 ? 0 : j == 1 ? x1 : x1 + s;
		a->support = a->circuit = j == 0 ? 0 : 1;
		a->valved = j > 0;
		a->share = j == 0 ? 1 : 0.5;
		a->transfer_c = j == 0 ? 0 : j == 1 ? C : -C;
	}
	ck_assert_int_eq(bc_supports_resolve(v), BC_OK);
	v->rotating_mass_factor = 1;
	ld->name = "l";
	ld->mass_kg = w / BC_G0;
	ld->h_m = h;
	ld->static_n[0] = w * (v->support_x_m[1] - xcg) / v->wheelbase_m;
	ck_assert_int_eq(bc_load_resolve(ld, v->wheelbase_m), BC_OK);
	v->loads = ld;
	v->nloads = 1;
}

START_TEST(walking_beam_hand_calculation)
{
	/* SPEC 4.14: h_p 20 in, s 52 in: C = 0.3846; a 17,000 lbf group force
	 * moves a 34,000 lbf group to 23,538 / 10,462 lbf. With only the bogie
	 * braking and the CG at the pivot height, X h = h_p F_G: the frame sees
	 * X h - h_p F_G = 0, so the group keeps its 34,000 lbf and only the
	 * in-group term acts. W = 44,000 lbf, the CG where the group carries
	 * 34,000 (x_cg = 226 in x 34/44). */
	struct bc_vehicle v;
	struct bc_load ld;
	double C = bc_walking_beam_c(20 * INCH, 52 * INCH), sup[2], n[BC_MAX_AXLES];
	double f[BC_MAX_AXLES] = { 0, 8500 * LBF, 8500 * LBF };

	ck_assert_double_eq_tol(C, 20.0 / 52.0, 1e-15);
	ck_assert_double_eq_tol(C, 0.3846, 5e-5);
	truck(&v, &ld, 200 * INCH, 52 * INCH, C, 44000 * LBF, 226 * INCH * 34 / 44, 20 * INCH);
	ck_assert_double_eq_tol(v.support_x_m[1], 226 * INCH, 1e-12);
	ck_assert_double_eq_tol(v.support_k_m[1], -C * 52 * INCH, 1e-12); /* sum c_j x_j = -C s */
	ck_assert_int_eq(bc_axle_loads(&v, &ld, f, n, sup), BC_OK);
	ck_assert_double_eq_tol(sup[1] / LBF, 34000, 1e-6);
	ck_assert_double_eq_tol(n[0] / LBF, 10000, 1e-6);
	ck_assert_double_eq_tol(n[1] / LBF, 23538.46, 0.01);
	ck_assert_double_eq_tol(n[2] / LBF, 10461.54, 0.01);
	ck_assert_double_eq_tol(n[1] / LBF, 17000 * (1 + 20.0 / 52.0), 1e-6);
	ck_assert(isnan(bc_walking_beam_c(1, 0)));
}
END_TEST

START_TEST(moment_balance_and_sums_at_every_pressure)
{
	/* C != 0, every axle braking along the installed curve: sum N_j x_j =
	 * W x_cg - X h and sum N_j = W at every pressure; z = 0 the static loads */
	struct bc_vehicle v;
	struct bc_load ld;
	double W = 200e3, xcg = 3.0, h = 1.4;
	int k;

	truck(&v, &ld, 4.2, 1.37, 0.12, W, xcg, h);
	for (k = 0; k <= 20; k++) {
		struct bc_pressure_point p;
		double sn = 0, snx = 0, X = 0;
		int i;

		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, 0.04e6 * k, &p), BC_OK);
		for (i = 0; i < v.naxles; i++) {
			sn += p.load_n[i];
			snx += p.load_n[i] * v.axle[i].position_m;
			X += p.force_n[i];
			ck_assert(p.efficiency <= 1 + 1e-12 || k == 0);
		}
		ck_assert_double_eq_tol(sn, W, 1e-9 * W);
		ck_assert_double_eq_tol(snx, W * xcg - X * h, 1e-9 * W * xcg);
		ck_assert_double_eq_tol(p.load_front_n + p.load_rear_n, W, 1e-9 * W);
		if (k == 0) {
			double ns[BC_MAX_AXLES];

			bc_static_axle_loads(&v, &ld, ns);
			for (i = 0; i < v.naxles; i++)
				ck_assert_double_eq_tol(p.load_n[i], ns[i], 1e-9);
			ck_assert_double_eq_tol(ns[0], W * (v.support_x_m[1] - xcg) / v.wheelbase_m, 1e-9);
			ck_assert_double_eq_tol(ns[1], ns[2], 1e-9);
		}
	}
}
END_TEST

START_TEST(tandem_without_transfer)
{
	/* C = 0 and equal brakes on a tandem: equal braking coefficients */
	struct bc_vehicle v;
	struct bc_load ld;
	int k;

	truck(&v, &ld, 4.2, 1.37, 0, 200e3, 3.0, 1.4);
	for (k = 1; k <= 10; k++) {
		struct bc_pressure_point p;

		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, 0.05e6 * k, &p), BC_OK);
		ck_assert_double_eq_tol(p.coefficient[1], p.coefficient[2], 1e-14);
	}
}
END_TEST

START_TEST(tridem)
{
	/* a steer axle and a tridem at 4.0 / 5.3 / 6.6 m with c = (0.1, 0, -0.1):
	 * x_G = 5.3, k = 0.1 x 4.0 - 0.1 x 6.6 = -0.26 m; a group force of 30 kN
	 * (the steer unbraked) moves 0.2 x 30 kN between the outer axles */
	struct bc_vehicle v;
	struct bc_load ld;
	double f[BC_MAX_AXLES] = { 0, 1e4, 1e4, 1e4 }, n[BC_MAX_AXLES], sup[2];
	int j;

	truck(&v, &ld, 4.0, 1.3, 0, 300e3, 3.5, 1.8);
	v.naxles = 4;
	v.axle[3] = v.axle[2];
	v.axle[3].position_m = 6.6;
	for (j = 1; j < 4; j++) {
		v.axle[j].share = 1.0 / 3;
		v.axle[j].transfer_c = j == 1 ? 0.1 : j == 2 ? 0 : -0.1;
	}
	ck_assert_int_eq(bc_supports_resolve(&v), BC_OK);
	ck_assert_double_eq_tol(v.support_x_m[1], 5.3, 1e-12);
	ck_assert_double_eq_tol(v.support_k_m[1], -0.26, 1e-12);
	ld.static_n[0] = 300e3 * (5.3 - 3.5) / 5.3;
	ck_assert_int_eq(bc_load_resolve(&ld, v.wheelbase_m), BC_OK);
	ck_assert_int_eq(bc_axle_loads(&v, &ld, f, n, sup), BC_OK);
	ck_assert_double_eq_tol(n[2], sup[1] / 3, 1e-9);
	ck_assert_double_eq_tol(n[1] - n[3], 0.2 * 3e4, 1e-9);
	ck_assert_double_eq_tol(sup[1], ld.static_n[1] - (3e4 * 1.8 + 3e4 * -0.26) / 5.3, 1e-9);
}
END_TEST

START_TEST(two_lone_axles_are_the_two_axle_model)
{
	/* N = 2 lone axles: bc_dynamic_loads' Wf = Wfs + (h/L) W z, bit for bit */
	struct bc_vehicle v;
	struct bc_load ld;
	int k;

	bc_test_car(&v, &ld, 1e-3, 0.6e-3);
	ck_assert_int_eq(v.naxles, 2);
	for (k = 1; k <= 10; k++) {
		struct bc_axle_loads al;
		struct bc_pressure_point p;

		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, 0.02e6 * k, &p), BC_OK);
		ck_assert_int_eq(bc_dynamic_loads(&ld, 2.5, p.z, &al), BC_OK);
		ck_assert(p.load_n[0] <= al.front_n && p.load_n[0] >= al.front_n);
		ck_assert(p.load_n[1] <= al.rear_n && p.load_n[1] >= al.rear_n);
		ck_assert(p.mu_front <= p.coefficient[0] && p.mu_front >= p.coefficient[0]);
	}
}
END_TEST

START_TEST(ideal_puts_every_axle_at_z)
{
	struct bc_vehicle v;
	struct bc_load ld;
	int k, i;

	truck(&v, &ld, 4.2, 1.37, 0.2, 200e3, 3.0, 1.4);
	for (k = 1; k <= 8; k++) {
		double z = 0.1 * k, nd[BC_MAX_AXLES], s = 0;
		struct bc_ideal_point ip;

		ck_assert_int_eq(bc_ideal_at(&v, &ld, z, &ip), BC_OK);
		for (i = 0; i < v.naxles; i++) {
			ck_assert_double_eq_tol(ip.axle_force_n[i] / ip.axle_load_n[i], z, 1e-12);
			s += ip.axle_load_n[i];
		}
		ck_assert_double_eq_tol(s, 200e3, 1e-9 * 200e3);
		/* the dynamic loads under those forces are the ideal's loads */
		ck_assert_int_eq(bc_axle_loads(&v, &ld, ip.axle_force_n, nd, NULL), BC_OK);
		for (i = 0; i < v.naxles; i++)
			ck_assert_double_eq_tol(nd[i], ip.axle_load_n[i], 1e-9 * 200e3);
	}
	ld.h_m = 40;
	ck_assert_int_eq(bc_ideal_at(&v, &ld, 0.9, &(struct bc_ideal_point){ 0 }), BC_ELIFTOFF);
}
END_TEST

START_TEST(lock_order_on_the_curve)
{
	/* the first axle to lock on mu is the one whose braking coefficient
	 * reaches mu first along the pressure sweep */
	struct bc_vehicle v;
	struct bc_load ld;
	int m;

	truck(&v, &ld, 4.2, 1.37, 0.12, 200e3, 3.0, 1.4);
	for (m = 2; m <= 9; m++) {
		double mu = 0.1 * m;
		struct bc_mu_point mp;
		struct bc_pressure_point p;
		int i;

		ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, mu, &mp), BC_OK);
		ck_assert(mp.efficiency <= 1 + 1e-12);
		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, mp.lock_pressure_pa[mp.limiting], &p), BC_OK);
		ck_assert_double_eq_tol(p.coefficient[mp.limiting], mu, 1e-9);
		for (i = 0; i < v.naxles; i++)
			ck_assert(p.coefficient[i] <= mu + 1e-9);
	}
}
END_TEST

START_TEST(truck_6x4_hand_calculation)
{
	/* vehicles/truck-6x4.yaml laden, tests/golden/truck-6x4-hand.txt (an
	 * independent Python calculation of SPEC 4.14): steer at 0, drive at
	 * 212 / 264 in, C = 0.12, 18,500 / 34,000 lbf, h 70 in; gains 1600 /
	 * 2000 in*lbf/psi per brake, push-out 5 psi, r 524 / 516 mm */
	static const struct { double kpa, z, eta, f[3]; } gold[] = {
		{ 100, 0.0993666, 0.840732, { 0.0739445, 0.111845, 0.118191 } },
		{ 200, 0.251011, 0.746144, { 0.16829, 0.28964, 0.33641 } },
		{ 400, 0.554299, 0.556968, { 0.310181, 0.673484, 0.995207 } },
	};
	struct bc_vehicle v;
	struct bc_load ld;
	struct bc_mu_point mp;
	size_t k;
	int j;

	truck(&v, &ld, 212 * INCH, 52 * INCH, 0.12, 52500 * LBF, 100 * INCH, 70 * INCH);
	ld.static_n[0] = 18500 * LBF;
	ck_assert_int_eq(bc_load_resolve(&ld, v.wheelbase_m), BC_OK);
	for (j = 0; j < 3; j++) {
		v.axle[j].gain_m3 = (j == 0 ? 1600 : 2000) * INCH * LBF / PSI;
		v.axle[j].pushout_pa = 5 * PSI;
		v.axle[j].tire_radius_m = j == 0 ? 0.524 : 0.516;
	}
	for (k = 0; k < sizeof gold / sizeof gold[0]; k++) {
		struct bc_pressure_point p;

		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, gold[k].kpa * 1e3, &p), BC_OK);
		ck_assert_rel(p.z, gold[k].z, 5e-6);
		ck_assert_rel(p.efficiency, gold[k].eta, 5e-6);
		for (j = 0; j < 3; j++)
			ck_assert_rel(p.coefficient[j], gold[k].f[j], 5e-6);
	}
	/* mu 0.5: drive2 locks first at 261.357 kPa, efficiency 0.688108 */
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, 0.5, &mp), BC_OK);
	ck_assert_int_eq(mp.limiting, 2);
	ck_assert_rel(mp.lock_pressure_pa[2], 261.357e3, 5e-6);
	ck_assert_rel(mp.efficiency, 0.688108, 5e-6);
}
END_TEST

START_TEST(refused_layouts)
{
	struct bc_vehicle v;
	struct bc_load ld;

	truck(&v, &ld, 4.2, 1.37, 0.1, 200e3, 3.0, 1.4);
	v.axle[2].position_m = 4.0; /* behind the one before: no */
	ck_assert_int_eq(bc_supports_resolve(&v), BC_EINVAL);
	truck(&v, &ld, 4.2, 1.37, 0.1, 200e3, 3.0, 1.4);
	v.axle[2].share = 0.6; /* shares sum to 1.1 */
	ck_assert_int_eq(bc_supports_resolve(&v), BC_EINVAL);
	truck(&v, &ld, 4.2, 1.37, 0.1, 200e3, 3.0, 1.4);
	v.axle[2].transfer_c = 0; /* c_j sum to 0.1 */
	ck_assert_int_eq(bc_supports_resolve(&v), BC_EINVAL);
	truck(&v, &ld, 4.2, 1.37, 0.1, 200e3, 3.0, 1.4);
	v.axle[0].support = 1; /* one support only */
	ck_assert_int_eq(bc_supports_resolve(&v), BC_EINVAL);
	v.naxles = 1;
	ck_assert_int_eq(bc_supports_resolve(&v), BC_EINVAL);
}
END_TEST


/* ---- properties on random vehicles of 2 to 5 axles with random groups ---- */

static uint64_t rng = 0x2545f4914f6cdd1dULL;

static double urand(void)
{
	return bc_test_urand(&rng);
}

static void random_vehicle(struct bc_vehicle *v, struct bc_load *ld)
{
	bc_test_random_vehicle(v, ld, &rng);
}

START_TEST(random_vehicles)
{
	int r, k, j, nrows = 0, nlocks = 0, ngroups = 0;

	for (r = 0; r < 300; r++) {
		struct bc_vehicle v;
		struct bc_load ld;
		double zprev = -1, w;

		random_vehicle(&v, &ld);
		w = bc_load_weight(&ld);
		ngroups += v.naxles > 2;
		for (k = 1; k <= 30; k++) {
			struct bc_pressure_point p;
			double sn = 0, snx = 0, X = 0;

			if (bc_efficiency_at_pressure(&v, &ld, 0.03e6 * k, &p) != BC_OK)
				break; /* a support or a group's axle lifts off */
			for (j = 0; j < v.naxles; j++) {
				sn += p.load_n[j];
				snx += p.load_n[j] * v.axle[j].position_m;
				X += p.force_n[j];
			}
			/* the loads sum to the weight and keep the moment balance */
			ck_assert_double_eq_tol(sn, w, 1e-9 * w);
			ck_assert_double_eq_tol(snx, w * bc_load_cg_position(&v, &ld) - X * ld.h_m, 1e-8 * w * 10);
			/* z = sum N_j f_j / W is at most the largest f_j: eta <= 1 */
			ck_assert(!(p.efficiency > 1 + 1e-12));
			/* monotone in pressure */
			ck_assert(p.z >= zprev);
			zprev = p.z;
			nrows++;
		}
		for (k = 1; k <= 9; k++) {
			double mu = 0.1 * k;
			struct bc_mu_point mp;
			struct bc_pressure_point p;

			if (bc_efficiency_at_mu(&v, &ld, mu, &mp) != BC_OK || mp.rear_liftoff)
				continue;
			ck_assert(mp.efficiency <= 1 + 1e-9);
			/* the first to lock reaches mu at its lock pressure and no
			 * axle is above mu there: the order follows the coefficients */
			if (bc_efficiency_at_pressure(&v, &ld, mp.lock_pressure_pa[mp.limiting], &p) != BC_OK)
				continue;
			ck_assert_double_eq_tol(p.coefficient[mp.limiting], mu, 1e-7);
			nlocks++;
			for (j = 0; j < v.naxles; j++) {
				ck_assert(p.coefficient[j] <= mu + 1e-7);
				if (!isnan(mp.efficiency_axle[j]))
					ck_assert(mp.efficiency_axle[j] >= mp.efficiency - 1e-12);
			}
		}
		/* the ideal puts every axle at z */
		for (k = 1; k <= 5; k++) {
			struct bc_ideal_point ip;
			double z = 0.15 * k;

			if (bc_ideal_at(&v, &ld, z, &ip) != BC_OK)
				continue;
			for (j = 0; j < v.naxles; j++)
				ck_assert_double_eq_tol(ip.axle_force_n[j], z * ip.axle_load_n[j], 1e-9 * w);
		}
	}
	/* the properties were exercised, on grouped vehicles too */
	ck_assert_int_gt(nrows, 2000);
	ck_assert_int_gt(nlocks, 1000);
	ck_assert_int_gt(ngroups, 150);
}
END_TEST


START_TEST(surface_limit_on_axles)
{
	/* two lone axles: the active-set solve is Gillespie's closed form
	 * (bc_surface_limit); with groups each axle ends at min(want, mu N_j) */
	struct bc_vehicle v;
	struct bc_load ld;
	int r, j;

	bc_test_car(&v, &ld, 1e-3, 0.6e-3);
	for (r = 0; r < 200; r++) {
		double want[2] = { 20e3 * urand(), 20e3 * urand() }, f[BC_MAX_AXLES], mu = 0.1 + 0.8 * urand();
		struct bc_surface_forces sf;
		bool lk[BC_MAX_AXLES];

		if (bc_surface_limit(&ld, 2.5, mu, want, &sf) != BC_OK)
			continue;
		ck_assert_int_eq(bc_axle_surface_limit(&v, &ld, mu, want, f, lk), BC_OK);
		for (j = 0; j < 2; j++) {
			ck_assert_double_eq_tol(f[j], sf.force_n[j], 1e-9 * 1e4);
			ck_assert(lk[j] == sf.locked[j] || fabs(f[j] - want[j]) < 1e-6);
		}
	}
	for (r = 0; r < 200; r++) {
		double want[BC_MAX_AXLES], f[BC_MAX_AXLES], n[BC_MAX_AXLES], mu = 0.1 + 0.8 * urand();
		bool lk[BC_MAX_AXLES];

		random_vehicle(&v, &ld);
		for (j = 0; j < v.naxles; j++)
			want[j] = 0.3 * bc_load_weight(&ld) / v.naxles * urand();
		if (bc_axle_surface_limit(&v, &ld, mu, want, f, lk) != BC_OK)
			continue;
		bc_axle_loads(&v, &ld, f, n, NULL);
		for (j = 0; j < v.naxles; j++) {
			ck_assert(f[j] <= want[j] * (1 + 1e-12) + 1e-9);
			ck_assert(f[j] <= mu * n[j] * (1 + 1e-9) + 1e-6);
			/* complementarity: what it wants, or held at its limit */
			ck_assert(fabs(f[j] - want[j]) <= 1e-6 * fmax(1, want[j]) ||
				  (lk[j] && fabs(f[j] - mu * n[j]) <= 1e-6 * fmax(1, f[j])));
		}
	}
}
END_TEST

START_TEST(group_axle_liftoff_limits_the_locks)
{
	/* A bogie with a large C whose trailing axle has no brake: braking the
	 * leading axle moves load off the trailing one until it lifts (N = 0).
	 * Beyond that the model does not hold, so no lock counts there and the
	 * lift-off limits z (found by the vehicle fuzz target: z_max 3.04 on mu
	 * 1.3 before). */
	struct bc_vehicle v;
	struct bc_load ld;
	struct bc_mu_point mp;
	double f[BC_MAX_AXLES], n[BC_MAX_AXLES];
	int k;

	truck(&v, &ld, 4.0, 1.3, 0.72, 80000, 2.0, 1.1);
	v.axle[2].gain_m3 = 0;
	for (k = 1; k <= 13; k++) {
		double mu = 0.1 * k, x = 0;
		int j;

		if (bc_efficiency_at_mu(&v, &ld, mu, &mp) != BC_OK)
			continue;
		ck_assert(mp.z_max <= mu * (1 + 1e-12));
		if (mp.rear_liftoff)
			continue;
		/* a real lock: every axle still carries load there */
		bc_axle_forces(&v, mp.lock_pressure_pa[mp.limiting], f);
		for (j = 0; j < 3; j++)
			x += f[j];
		bc_axle_loads(&v, &ld, f, n, NULL);
		for (j = 0; j < 3; j++)
			ck_assert(n[j] > 0);
		ck_assert_rel(x / bc_load_weight(&ld), mp.z_max, 1e-12);
	}
	ck_assert(mp.rear_liftoff); /* on mu 1.3 the trailing axle lifts first */
}
END_TEST

static Suite *axles_suite(void)
{
	Suite *s = suite_create("axles");
	TCase *t = tcase_create("n-axle");

	tcase_add_test(t, walking_beam_hand_calculation);
	tcase_add_test(t, moment_balance_and_sums_at_every_pressure);
	tcase_add_test(t, tandem_without_transfer);
	tcase_add_test(t, tridem);
	tcase_add_test(t, two_lone_axles_are_the_two_axle_model);
	tcase_add_test(t, ideal_puts_every_axle_at_z);
	tcase_add_test(t, lock_order_on_the_curve);
	tcase_add_test(t, truck_6x4_hand_calculation);
	tcase_add_test(t, refused_layouts);
	tcase_add_test(t, random_vehicles);
	tcase_add_test(t, surface_limit_on_axles);
	tcase_add_test(t, group_axle_liftoff_limits_the_locks);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(axles_suite)
