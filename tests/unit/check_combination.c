/* Combination vehicles (SPEC 4.15) by hand: the 3-S2's coupling forces and
 * axle loads at two pressures, the car and caravan on a hitch, a full
 * trailer on a drawbar, static loads at z = 0, the axle loads summing to the
 * weight, the one-unit balance as the N-axle model, ideal braking (f_j = z,
 * H = z V), the lock order's three consequences, FMVSS 121's limits and
 * control trailer, and Gillespie Fig 3.12's shape on the shipped 3-S2.
 *
 * The expected values are the hand calculations below; an independent
 * Python transcription of SPEC 4.15's balance (written apart from this code,
 * checked unit by unit for its force and moment balance) gave the same
 * numbers to the digits quoted. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"
#include "vehicle_load.h"


static void load(const char *path, struct bc_vehicle_doc *d)
{
	struct bc_err e;

	ck_assert_msg(bc_vehicle_load_file(path, NULL, 0, d, &e) == 0, "%s", e.msg);
}

/* Every axle's force at application pressure pa and z = sum / W. */
static double forces(const struct bc_vehicle *v, const struct bc_load *ld, double pa, double *f)
{
	double x = 0;
	int j;

	bc_axle_forces(v, pa, f);
	for (j = 0; j < v->naxles; j++)
		x += f[j];
	return x / bc_load_weight(ld);
}

START_TEST(three_s2_hand_calculation)
{
	/* vehicles/tractor-semitrailer-3s2.yaml, laden (lbf, in, psi; r =
	 * 516 mm = 20.3150 in). At 60 psi:
	 *   steer 2 x 1210 x (60 - 5)/20.3150 = 6551.82; drive 2 x 2000 x 53/20.3150
	 *   = 10435.66 each; trailer 2 x 2000 x 50/20.3150 = 9844.96 each;
	 *   X = 47113.06, z = X / 80000 = 0.588913.
	 * Semitrailer (L_s = 467.5, a_s = 256.37097, h_s = 77, h_5 = 48):
	 *   H = W_s z - F_s = 62000 x 0.588913 - 19689.92 = 16822.70
	 *   V = [62000 x 211.12903 + 62000 x 0.588913 x 77 - 16822.70 x 48] / 467.5
	 *     = 32286.59; trailer axles (62000 - V)/2 = 14856.70 each.
	 * Tractor (l_t = 259.2, a_t = 105.06667, h_t = 42, d_5 = 12):
	 *   W_f = [18000 x 154.13333 + 32286.59 x 12 + 18000 x 0.588913 x 42
	 *         + 16822.70 x 48] / 259.2 = 17031.43
	 *   drives (18000 + 32286.59 - 17031.43)/2 = 16627.58 each.
	 *   f = 0.38469 / 0.62761 / 0.66266, eta = 0.588913 / 0.66266 = 0.88871.
	 * At 20 psi the same steps give z = 0.135553, H = 4466.3, V = 28925.7,
	 * steer 13265.3, drives 16830.2, trailer axles 16537.2 lbf. */
	static const double p[2] = { 20, 60 };
	static const double want_z[2] = { 0.135553, 0.588913 }, want_h[2] = { 4466.3, 16822.70 };
	static const double want_v[2] = { 28925.7, 32286.59 }, want_n[2][5] = {
		{ 13265.3, 16830.2, 16830.2, 16537.2, 16537.2 },
		{ 17031.43, 16627.58, 16627.58, 14856.70, 14856.70 },
	};
	struct bc_vehicle_doc d;
	struct bc_couplings cpl;
	double f[BC_MAX_AXLES], n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS], z;
	struct bc_pressure_point pp;
	int k, j;

	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	ck_assert(bc_is_combination(&d.v));
	ck_assert_int_eq(d.v.nunits, 2);
	for (k = 0; k < 2; k++) {
		z = forces(&d.v, &d.loads[0], p[k] * PSI, f);
		ck_assert_rel(z, want_z[k], 2e-6);
		ck_assert_int_eq(bc_combination_loads(&d.v, &d.loads[0], f, z, n, us, &cpl), BC_OK);
		ck_assert_rel(cpl.h_n[0] / BC_LBF_N, want_h[k], 1e-5);
		ck_assert_rel(cpl.v_n[0] / BC_LBF_N, want_v[k], 1e-5);
		ck_assert_rel(us[2], cpl.v_n[0], 1e-15); /* the semitrailer's first support is the kingpin */
		for (j = 0; j < 5; j++)
			ck_assert_rel(n[j] / BC_LBF_N, want_n[k][j], 1e-5);
	}
	/* the efficiency row of the CLI: the same loads, and eta */
	ck_assert_int_eq(bc_efficiency_at_pressure(&d.v, &d.loads[0], 60 * PSI, &pp), BC_OK);
	ck_assert_rel(pp.coefficient[0], 0.38469, 2e-5);
	ck_assert_rel(pp.coefficient[1], 0.62761, 2e-5);
	ck_assert_rel(pp.coefficient[3], 0.66266, 2e-5);
	ck_assert_rel(pp.efficiency, 0.88871, 2e-5);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(static_loads_and_sums)
{
	/* z = 0: the file's federal axle loads come back exactly, 12,000 lb on
	 * the steer axle, 17,000 on each of the four others, the kingpin 28,000
	 * (empty: 5,600); and at every pressure the axle loads sum to W */
	struct bc_vehicle_doc d;
	struct bc_couplings cpl;
	double n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS], f[BC_MAX_AXLES];
	int j, k;

	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	bc_combination_static(&d.v, &d.loads[0], n, us, &cpl);
	/* (the file gives the CG positions to 1e-5 in: 1e-7) */
	ck_assert_rel(n[0] / BC_LBF_N, 12000, 1e-7);
	for (j = 1; j < 5; j++)
		ck_assert_rel(n[j] / BC_LBF_N, 17000, 1e-7);
	ck_assert_rel(cpl.v_n[0] / BC_LBF_N, 28000, 1e-7);
	ck_assert_double_eq_tol(cpl.h_n[0], 0, 1e-9);
	bc_combination_static(&d.v, &d.loads[1], n, us, &cpl);
	ck_assert_rel(cpl.v_n[0] / BC_LBF_N, 5600, 1e-7);
	for (k = 0; k <= 60; k++)
		for (j = 0; j < 2; j++) {
			const struct bc_load *ld = &d.loads[j];
			double z = forces(&d.v, ld, (double)k * 2 * PSI, f), sum = 0;
			int i;

			bc_combination_loads(&d.v, ld, f, z, n, us, &cpl);
			for (i = 0; i < d.v.naxles; i++)
				sum += n[i];
			ck_assert_rel(sum, bc_load_weight(ld), 1e-12);
			/* each unit's horizontal balance: the semitrailer's H */
			ck_assert_rel(cpl.h_n[0], ld->unit_mass_kg[1] * BC_G0 * z - f[3] - f[4], 1e-9);
		}
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(caravan_on_a_hitch)
{
	/* vehicles/car-caravan.yaml laden at 6 MPa (N, m): F_front =
	 * 2 x 199.5037e-6 x 6e6 / 0.3 = 7980.15, F_rear = 1992.59, the caravan
	 * unbraked; z = 9972.73 / (16033.873 + 13670.470) = 0.335733.
	 * H = W_s z = 4589.63 (the car decelerates the caravan);
	 * V = [13670.470 x 0.322 + 13670.470 x 0.335733 x 0.95 - 4589.63 x 0.40] / 4.60
	 *   = 1505.69; the hitch 1.05 m behind the rear axle (d = -1.05 m):
	 * W_f = [16033.873 x 1.5125 - 1505.69 x 1.05 + 16033.873 x 0.335733 x 0.52
	 *       + 4589.63 x 0.40] / 2.75 = 9929.21; rear 7610.36; caravan 12164.78.
	 * Static: nose load 956.93 N (7 % of the caravan), car 8453.26 / 8537.55. */
	struct bc_vehicle_doc d;
	struct bc_couplings cpl;
	double f[BC_MAX_AXLES], n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS], z;

	load("vehicles/car-caravan.yaml", &d);
	z = forces(&d.v, &d.loads[0], 6e6, f);
	ck_assert_rel(z, 0.335733, 2e-6);
	ck_assert_int_eq(bc_combination_loads(&d.v, &d.loads[0], f, z, n, us, &cpl), BC_OK);
	/* (the hand values to 0.01 N) */
	ck_assert_double_eq_tol(cpl.h_n[0], 4589.63, 0.01);
	ck_assert_double_eq_tol(cpl.v_n[0], 1505.69, 0.01);
	ck_assert_double_eq_tol(n[0], 9929.21, 0.01);
	ck_assert_double_eq_tol(n[1], 7610.36, 0.01);
	ck_assert_double_eq_tol(n[2], 12164.78, 0.01);
	bc_combination_static(&d.v, &d.loads[0], n, us, &cpl);
	ck_assert_double_eq_tol(cpl.v_n[0], 956.93, 0.01);
	ck_assert_rel(cpl.v_n[0] / (d.loads[0].unit_mass_kg[1] * BC_G0), 0.07, 1e-3);
	ck_assert_double_eq_tol(n[0], 8453.26, 0.01);
	ck_assert_double_eq_tol(n[1], 8537.55, 0.01);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(full_trailer_on_a_drawbar)
{
	/* tests/cli/data/truck-drawbar.yaml at 40 psi (lbf): the bar carries no
	 * vertical load; H = W z - F of the trailer = 30000 x 0.385618 - 12601.56
	 * = -1033.00 (the trailer brakes harder than its share: it pulls); the
	 * trailer's front axle [30000 x 100 + 30000 x 0.385618 x 60 + 1033.00 x 30]
	 * / 200 = 18625.51, rear 11374.49; the truck W_f = [52500 x 109.67
	 * + 52500 x 0.385618 x 70 - 1033.00 x 30 + M_c] / 238 with the bogie's
	 * C = 0.12: 23919.44, drives 15944.23 / 12636.33. */
	static const double want[5] = { 23919.44, 15944.23, 12636.33, 18625.51, 11374.49 };
	struct bc_vehicle_doc d;
	struct bc_couplings cpl;
	double f[BC_MAX_AXLES], n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS], z;
	int j;

	load("tests/cli/data/truck-drawbar.yaml", &d);
	z = forces(&d.v, &d.loads[0], 40 * PSI, f);
	ck_assert_rel(z, 0.385618, 2e-6);
	ck_assert_int_eq(bc_combination_loads(&d.v, &d.loads[0], f, z, n, us, &cpl), BC_OK);
	ck_assert_rel(cpl.h_n[0] / BC_LBF_N, -1033.00, 1e-5);
	ck_assert_double_eq_tol(cpl.v_n[0], 0, 1e-300);
	for (j = 0; j < 5; j++)
		ck_assert_rel(n[j] / BC_LBF_N, want[j], 1e-6);
	/* static: the trailer's own two supports, 15,000 lb each */
	bc_combination_static(&d.v, &d.loads[0], n, us, &cpl);
	ck_assert_rel(n[3] / BC_LBF_N, 15000, 1e-12);
	ck_assert_rel(n[4] / BC_LBF_N, 15000, 1e-12);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(one_unit_is_the_n_axle_model)
{
	/* the balance with one unit (no coupling) is SPEC 4.14's moment balance
	 * with the in-group transfer: the 6x4 truck (C = 0.12) both ways */
	struct bc_vehicle_doc d;
	struct bc_vehicle u;
	struct bc_load ul;
	double f[BC_MAX_AXLES], n1[BC_MAX_AXLES], n2[BC_MAX_AXLES], us[2 * BC_MAX_UNITS], sup[2], z;
	int k, j;

	load("vehicles/truck-6x4.yaml", &d);
	u = d.v;
	ul = d.loads[0];
	u.nunits = 1;
	u.unit[0] = (struct bc_unit){ .name = "truck", .first = 0, .naxles = 3, .l_m = d.v.wheelbase_m,
				      .support_x_m = { d.v.support_x_m[0], d.v.support_x_m[1] },
				      .support_k_m = { d.v.support_k_m[0], d.v.support_k_m[1] } };
	ul.nunits = 1;
	ul.unit_mass_kg[0] = ul.mass_kg;
	ul.unit_cg_x_m[0] = d.v.support_x_m[0] + ul.a_m;
	ul.unit_cg_h_m[0] = ul.h_m;
	for (k = 1; k <= 12; k++) {
		z = forces(&d.v, &d.loads[0], 1e5 * k, f);
		bc_axle_loads_at(&d.v, &d.loads[0], f, z, n1, sup);
		bc_combination_loads(&u, &ul, f, z, n2, us, NULL);
		for (j = 0; j < 3; j++)
			ck_assert_rel(n2[j], n1[j], 1e-12);
		ck_assert_rel(us[0], sup[0], 1e-12);
		ck_assert_rel(us[1], sup[1], 1e-12);
	}
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(ideal_every_axle_at_z)
{
	/* ideal braking: every f_j = z, the couplings H = z V (0 at a drawbar),
	 * the loads summing to W; each unit's horizontal balance holds */
	static const char *const files[] = { "vehicles/tractor-semitrailer-3s2.yaml", "vehicles/car-caravan.yaml",
					     "tests/cli/data/truck-drawbar.yaml" };
	size_t q;

	for (q = 0; q < 3; q++) {
		struct bc_vehicle_doc d;
		int k, j;

		load(files[q], &d);
		for (k = 1; k <= 10; k++) {
			struct bc_ideal_point ip;
			double z = 0.08 * k, sum = 0, x = 0, fl[BC_MAX_AXLES], us[2 * BC_MAX_UNITS];
			struct bc_couplings cpl;

			if (bc_ideal_at(&d.v, &d.loads[0], z, &ip) != BC_OK)
				break;
			for (j = 0; j < d.v.naxles; j++) {
				ck_assert_rel(ip.axle_force_n[j] / ip.axle_load_n[j], z, 1e-12);
				sum += ip.axle_load_n[j];
				x += ip.axle_force_n[j];
			}
			ck_assert_rel(sum, bc_load_weight(&d.loads[0]), 1e-12);
			ck_assert_rel(x / sum, z, 1e-12);
			ck_assert_double_eq_tol(ip.coupling_h_n[0], z * ip.coupling_v_n[0], 1e-9 * sum);
			/* the balance with these forces gives these loads back */
			bc_combination_loads(&d.v, &d.loads[0], ip.axle_force_n, z, fl, us, &cpl);
			for (j = 0; j < d.v.naxles; j++)
				ck_assert_rel(fl[j], ip.axle_load_n[j], 1e-9);
			ck_assert_double_eq_tol(cpl.h_n[0], ip.coupling_h_n[0], 1e-8 * sum);
		}
		ck_assert_int_ge(k, 4);
		bc_vehicle_doc_release(&d);
	}
}
END_TEST

START_TEST(lock_order_consequences)
{
	/* constructed from the 3-S2: each kind of first lock on mu 0.5, by
	 * making its axles' brakes the strongest */
	struct bc_vehicle_doc d;
	struct bc_mu_point mp;
	struct bc_vehicle v;
	int j;

	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	v = d.v;
	v.axle[0].gain_m3 *= 6; /* steer */
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &d.loads[0], 0.5, &mp), BC_OK);
	ck_assert_int_eq(bc_lock_consequence(&v, mp.limiting), BC_LOCK_STEERING);
	v = d.v;
	for (j = 1; j <= 2; j++)
		v.axle[j].gain_m3 *= 3; /* drives */
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &d.loads[0], 0.5, &mp), BC_OK);
	ck_assert_int_eq(bc_lock_consequence(&v, mp.limiting), BC_LOCK_JACKKNIFE);
	v = d.v;
	for (j = 3; j <= 4; j++)
		v.axle[j].gain_m3 *= 3; /* trailer */
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &d.loads[0], 0.5, &mp), BC_OK);
	ck_assert_int_eq(bc_lock_consequence(&v, mp.limiting), BC_LOCK_TRAILER_SWING);
	ck_assert_str_eq(bc_lock_consequence_str(BC_LOCK_JACKKNIFE), "jackknife");
	ck_assert_str_eq(bc_lock_consequence_str(BC_LOCK_TRAILER_SWING), "trailer-swing");
	/* the lock is exact: at its pressure the axle's force is mu N_j */
	{
		double f[BC_MAX_AXLES], n[BC_MAX_AXLES], pa = mp.lock_pressure_pa[mp.limiting], z;

		z = forces(&v, &d.loads[0], pa, f);
		bc_combination_loads(&v, &d.loads[0], f, z, n, NULL, NULL);
		ck_assert_rel(f[mp.limiting], 0.5 * n[mp.limiting], 1e-9);
		for (j = 0; j < v.naxles; j++)
			ck_assert(f[j] <= 0.5 * n[j] * (1 + 1e-9));
	}
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(fmvss121_limits_and_control_trailer)
{
	/* Table II (49 CFR 571.121): 250 ft loaded (column 3), 310 ft for three
	 * axles above 70,000 lb GVWR or four and more above 85,000 lb (column 4),
	 * 235 ft lightly loaded (column 6); both sides of each boundary */
	struct bc_vehicle_doc d;
	struct bc_vehicle v;
	struct bc_load l;
	struct bc_axle ax;
	double n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS];
	struct bc_couplings cpl;

	ck_assert_rel(bc_fmvss121_limit_m(3, 70000 * BC_LBF_N, true), 250 * BC_FOOT_M, 1e-15);
	ck_assert_rel(bc_fmvss121_limit_m(3, 70001 * BC_LBF_N, true), 310 * BC_FOOT_M, 1e-15);
	ck_assert_rel(bc_fmvss121_limit_m(4, 85000 * BC_LBF_N, true), 250 * BC_FOOT_M, 1e-15);
	ck_assert_rel(bc_fmvss121_limit_m(4, 85001 * BC_LBF_N, true), 310 * BC_FOOT_M, 1e-15);
	ck_assert_rel(bc_fmvss121_limit_m(2, 95000 * BC_LBF_N, true), 250 * BC_FOOT_M, 1e-15);
	ck_assert_rel(bc_fmvss121_limit_m(3, 95000 * BC_LBF_N, false), 235 * BC_FOOT_M, 1e-15);
	/* S6.1.10: the tractor at its GVWR (46,000 lb on its axles here) with
	 * the control trailer's 4,500 lb axle at 258 in */
	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	ax = d.v.axle[4];
	ax.gain_m3 = 0;
	ck_assert_int_eq(bc_with_towed_unit(&d.v, &d.loads[0], &ax, BC_FMVSS121_CONTROL_AXLE_M,
					    28000 * BC_LBF_N, BC_FMVSS121_CONTROL_AXLE_LOAD_N, 2 * BC_FOOT_M + 1.2, &v, &l),
			 BC_OK);
	ck_assert_int_eq(v.naxles, 4);
	bc_combination_static(&v, &l, n, us, &cpl);
	ck_assert_rel(n[3] / BC_LBF_N, 4500, 1e-12);
	ck_assert_rel(cpl.v_n[0] / BC_LBF_N, 28000, 1e-12);
	ck_assert_rel((n[0] + n[1] + n[2]) / BC_LBF_N, 46000, 1e-12);
	/* the tractor alone: its own weight on its two supports */
	ck_assert_int_eq(bc_lead_unit_alone(&d.v, &d.loads[0], &v, &l), BC_OK);
	ck_assert_int_eq(v.naxles, 3);
	ck_assert(!bc_is_combination(&v));
	ck_assert_rel(l.static_n[0] / BC_LBF_N, 18000 * 154.13333 / 259.2, 1e-5); /* 10,704 lb */
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(fig_3_12_shape)
{
	/* Gillespie Fig 3.12 as properties of the shipped 3-S2 (laden): the
	 * efficiency is below 0.9 at low pressure, rises to a maximum near 0.9
	 * and falls again at high pressure as the coefficients spread */
	struct bc_vehicle_doc d;
	struct bc_pressure_point pp;
	double best = 0, p_best = 0;
	int k;

	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	ck_assert_int_eq(bc_efficiency_at_pressure(&d.v, &d.loads[0], 8 * PSI, &pp), BC_OK);
	ck_assert(pp.efficiency < 0.9 - 0.1);
	for (k = 6; k <= 120; k++) {
		ck_assert_int_eq(bc_efficiency_at_pressure(&d.v, &d.loads[0], k * PSI, &pp), BC_OK);
		if (pp.efficiency > best) {
			best = pp.efficiency;
			p_best = k;
		}
	}
	ck_assert(best > 0.85 && best < 0.95);
	ck_assert(p_best > 15 && p_best < 80);
	ck_assert_int_eq(bc_efficiency_at_pressure(&d.v, &d.loads[0], 110 * PSI, &pp), BC_OK);
	ck_assert(pp.efficiency < best - 0.1);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(circuit_failure_surface_limit)
{
	/* --circuit-failure with --mu on a combination: the intact axles rise
	 * on their common line to the first lock, then each is held at its own
	 * limit (the active set on the balance's linear loads): no axle above
	 * mu N_j, and an axle below its limit takes what the line gives */
	struct bc_vehicle_doc d;
	int s, m;

	load("vehicles/tractor-semitrailer-3s2.yaml", &d);
	for (s = BC_STATE_FAIL_FRONT; s <= BC_STATE_FAIL_REAR; s++)
		for (m = 1; m <= 8; m++) {
			struct bc_state_forces sf;
			double mu = 0.1 * m, n[BC_MAX_AXLES], x = 0;
			int j;

			if (bc_state_forces(&d.v, &d.loads[0], (enum bc_brake_state)s, 0, mu, BC_INF, &sf) != BC_OK)
				continue;
			for (j = 0; j < d.v.naxles; j++)
				x += sf.force_n[j];
			bc_combination_loads(&d.v, &d.loads[0], sf.force_n, x / bc_load_weight(&d.loads[0]), n, NULL, NULL);
			for (j = 0; j < d.v.naxles; j++) {
				ck_assert(sf.force_n[j] <= mu * n[j] * (1 + 1e-9) + 1e-6);
				if (bc_state_axle_failed(&d.v, (enum bc_brake_state)s, j))
					ck_assert_double_eq_tol(sf.force_n[j], 0, 1e-9);
			}
			ck_assert(x > 0);
		}
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(state_forces_never_above_a_lock_limit)
{
	/* tests/fuzz/regress/vehicle/drawbar-state-lock-cycle.yaml: the active
	 * set cycled and its last iterate came back, the steer axle 7 % over
	 * its lock limit; a result is now within every limit, or none */
	static struct bc_vehicle_doc d;
	struct bc_state_forces sf;
	struct bc_err e;
	double n[BC_MAX_AXLES];
	int j;
	enum bc_status st;

	ck_assert_msg(bc_vehicle_load_file("tests/fuzz/regress/vehicle/drawbar-state-lock-cycle.yaml", NULL, 0, &d, &e) == 0,
		      "%s", e.msg);
	st = bc_state_forces(&d.v, &d.v.loads[0], BC_STATE_FAIL_REAR, 5e5, 0.9, BC_INF, &sf);
	if (st == BC_OK && bc_axle_loads(&d.v, &d.v.loads[0], sf.force_n, n, NULL) == BC_OK)
		for (j = 0; j < d.v.naxles; j++)
			ck_assert(sf.force_n[j] <= 0.9 * n[j] * (1 + 1e-9) + 1e-6);
	else
		ck_assert_int_eq(st, BC_ENOROOT);
	bc_vehicle_doc_release(&d);
}
END_TEST

static Suite *combination_suite(void)
{
	Suite *s = suite_create("combination");
	TCase *t = tcase_create("units");

	tcase_add_test(t, three_s2_hand_calculation);
	tcase_add_test(t, static_loads_and_sums);
	tcase_add_test(t, caravan_on_a_hitch);
	tcase_add_test(t, full_trailer_on_a_drawbar);
	tcase_add_test(t, one_unit_is_the_n_axle_model);
	tcase_add_test(t, ideal_every_axle_at_z);
	tcase_add_test(t, lock_order_consequences);
	tcase_add_test(t, fmvss121_limits_and_control_trailer);
	tcase_add_test(t, fig_3_12_shape);
	tcase_add_test(t, circuit_failure_surface_limit);
	tcase_add_test(t, state_forces_never_above_a_lock_limit);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(combination_suite)
