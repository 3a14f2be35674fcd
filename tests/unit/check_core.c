/* Physics core: golden numbers from the seeds and property tests. */
#include <math.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"

/* Gillespie's efficiency example car (seeds/000): 2210/1864 lb, gains 20/14
 * in*lb/psi, valve 290/0.3, h 20.5 in, L 108.5 in, r 12.11 in (the values that
 * reproduce the seed's table; its OCR lost them). */
static struct bc_load gl_load;
static struct bc_vehicle gl_car(void)
{
	struct bc_vehicle v = { 0 };

	v.wheelbase_m = 108.5 * INCH;
	bc_two_axle_layout(&v);
	gl_load.name = "gvwr";
	gl_load.mass_kg = 4074 * LBF / BC_G0;
	gl_load.static_n[0] = 2210 * LBF;
	gl_load.h_m = 20.5 * INCH;
	bc_load_resolve(&gl_load, v.wheelbase_m);
	v.loads = &gl_load;
	v.nloads = 1;
	for (int i = 0; i < 2; i++) {
		v.axle[i].count = 2;
		v.axle[i].tire_radius_m = 12.11 * INCH;
		v.axle[i].brake_factor = BC_NAN;
	}
	v.axle[BC_FRONT].gain_m3 = 20 * INCH * LBF / PSI;
	v.axle[BC_REAR].gain_m3 = 14 * INCH * LBF / PSI;
	v.valve.present = true;
	v.valve.knee_pa = 290 * PSI;
	v.valve.slope = 0.3;
	v.rotating_mass_factor = 1;
	return v;
}

/* A fixed-share car: front share phi exactly, no valve. */
static struct bc_vehicle share_car(struct bc_load *ld, double mass, double front_frac, double h,
				   double L, double phi)
{
	struct bc_vehicle v = { 0 };

	v.wheelbase_m = L;
	bc_two_axle_layout(&v);
	memset(ld, 0, sizeof *ld);
	ld->name = "x";
	ld->mass_kg = mass;
	ld->static_n[0] = front_frac * mass * BC_G0;
	ld->h_m = h;
	bc_load_resolve(ld, L);
	v.loads = ld;
	v.nloads = 1;
	for (int i = 0; i < 2; i++) {
		v.axle[i].count = 2;
		v.axle[i].tire_radius_m = 0.3;
	}
	v.axle[BC_FRONT].gain_m3 = phi * 1e-4;
	v.axle[BC_REAR].gain_m3 = (1 - phi) * 1e-4;
	v.rotating_mass_factor = 1;
	return v;
}

START_TEST(gillespie_efficiency_table)
{
	/* seeds/000 worked example, columns Pf Pr Ff Fr Dx Wf Wr mu_f mu_r eta.
	 * The seed rounds its intermediate values (forces to 1 lb, z and mu to
	 * 0.001, efficiency to 1 %), hence the tolerances. */
	static const double t[7][10] = {
		{ 100, 100, 330, 231, .138, 2316, 1758, .142, .131, 97 },
		{ 200, 200, 661, 462, .276, 2422, 1652, .273, .280, 99 },
		{ 300, 293, 991, 677, .409, 2525, 1549, .393, .437, 94 },
		{ 400, 323, 1321, 747, .508, 2601, 1473, .508, .507, 100 },
		{ 500, 353, 1651, 816, .606, 2676, 1398, .617, .583, 98 },
		{ 600, 383, 1982, 886, .704, 2752, 1322, .720, .670, 98 },
		{ 700, 413, 2312, 955, .802, 2827, 1247, .818, .766, 98 },
	};
	struct bc_vehicle v = gl_car();

	for (int i = 0; i < 7; i++) {
		struct bc_pressure_point p;

		ck_assert_int_eq(bc_efficiency_at_pressure(&v, &gl_load, t[i][0] * PSI, &p), BC_OK);
		ck_assert_double_eq_tol(p.pressure_rear_pa / PSI, t[i][1], 1e-9);
		ck_assert_double_eq_tol(p.force_front_n / LBF, t[i][2], 1.0);
		ck_assert_double_eq_tol(p.force_rear_n / LBF, t[i][3], 1.0);
		ck_assert_double_eq_tol(p.z, t[i][4], 0.001);
		ck_assert_double_eq_tol(p.load_front_n / LBF, t[i][5], 1.0);
		ck_assert_double_eq_tol(p.load_rear_n / LBF, t[i][6], 1.0);
		/* mu_f at 100 psi: 330.3/2316.1 = 0.1426; the seed prints .142 */
		ck_assert_double_eq_tol(p.mu_front, t[i][7], 0.0011);
		ck_assert_double_eq_tol(p.mu_rear, t[i][8], 0.0011);
		ck_assert_double_eq_tol(p.efficiency * 100, t[i][9], 1.0);
	}
}
END_TEST

START_TEST(surrey_ideal_13g)
{
	/* seeds/001: unladen 1300 kg, 55:45, h 0.52, L 2.75, at 1.3 g the seed
	 * gives 13,180 N front and 3,382 N rear (g = 9.8, rear printed with a
	 * minus sign); with g0: 13,189 N and 3,384 N; share 79.6:20.4. */
	struct bc_load ld;
	struct bc_ideal_point p;

	share_car(&ld, 1300, 0.55, 0.52, 2.75, 0.8);
	ck_assert_int_eq(bc_ideal_at(bc_test_lone(2.75), &ld, 1.3, &p), BC_OK);
	ck_assert_double_eq_tol(p.front_force_n, 13189.4, 0.5);
	ck_assert_double_eq_tol(p.rear_force_n, 3383.9, 0.5);
	ck_assert_double_eq_tol(p.front_share, 0.7958, 0.00005);
	/* with g = 9.8 the same arithmetic gives the seed's numbers */
	ck_assert_double_eq_tol(p.front_force_n * 9.8 / BC_G0, 13180, 1);
	ck_assert_double_eq_tol(p.rear_force_n * 9.8 / BC_G0, 3382, 1);
}
END_TEST

START_TEST(surrey_a3_fixed_share)
{
	/* seeds/001 Appendix A3, laden, phi = 0.8 and b = 1.51 m exactly as the
	 * seed took them: E_F and E_R at mu = 0.1 .. 1.6. */
	static const double ef[] = { 0.70298, 0.72042, 0.738748, 0.758032, 0.778351, 0.799788, 0.82244,
				     0.846413, 0.871824, 0.89881, 0.927518, 0.958122, 0.990814,
				     1.025815, 1.06338, 1.103801 };
	static const double er[] = { 2.059801, 1.896024, 1.756374, 1.635884, 1.530864, 1.438515,
				     1.356674, 1.283644, 1.218075, 1.158879, 1.105169, 1.056218,
				     1.011419, 0.970266, 0.932331, 0.89725 };
	struct bc_load ld;
	struct bc_vehicle v = share_car(&ld, 1635, 1.51 / 2.75, 0.52, 2.75, 0.8);

	for (int i = 0; i < 16; i++) {
		double mu = 0.1 * (i + 1);
		struct bc_mu_point p;

		ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, mu, &p), BC_OK);
		ck_assert_double_eq_tol(p.efficiency_axle[BC_FRONT], ef[i], 1e-6);
		ck_assert_double_eq_tol(p.efficiency_axle[BC_REAR], er[i], 1e-6);
		/* closed forms agree with the segment solver */
		ck_assert_double_eq_tol(bc_fixed_share_eff_front(&ld, 2.75, 0.8, mu), ef[i], 1e-6);
		ck_assert_double_eq_tol(bc_fixed_share_eff_rear(&ld, 2.75, 0.8, mu), er[i], 1e-6);
		/* front limits up to z_c = (0.8*2.75 - 1.51)/0.52 = 1.327 */
		ck_assert_int_eq(p.limiting, mu < 1.3269 ? BC_FRONT : BC_REAR);
	}
	ck_assert_double_eq_tol(bc_critical_z(&ld, 2.75, 0.8), 1.32692, 1e-5);
}
END_TEST

START_TEST(efficiency_at_critical_z)
{
	/* At z_c both axles lock together: both efficiencies are 1. */
	struct bc_load ld;
	struct bc_vehicle v = share_car(&ld, 1500, 0.6, 0.55, 2.6, 0.75);
	double zc = bc_critical_z(&ld, 2.6, 0.75);
	struct bc_mu_point p;

	ck_assert(zc > 0 && zc < 1.5);
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, zc, &p), BC_OK);
	ck_assert_double_eq_tol(p.efficiency_axle[BC_FRONT], 1.0, 1e-12);
	ck_assert_double_eq_tol(p.efficiency_axle[BC_REAR], 1.0, 1e-12);
}
END_TEST

START_TEST(efficiency_properties)
{
	struct bc_vehicle v = gl_car(), nv = gl_car(), big = gl_car();

	nv.valve.present = false;
	big.axle[BC_REAR].gain_m3 *= 1.5;
	for (int i = 1; i <= 14; i++) {
		double mu = 0.1 * i;
		struct bc_mu_point p, q, s;
		struct bc_vehicle one = gl_car();

		ck_assert_int_eq(bc_efficiency_at_mu(&v, &gl_load, mu, &p), BC_OK);
		ck_assert(p.efficiency <= 1 + 1e-12);
		ck_assert_double_eq_tol(p.z_max, p.efficiency * mu, 1e-15);
		/* a valve with slope 1 equals no valve */
		one.valve.slope = 1;
		ck_assert_int_eq(bc_efficiency_at_mu(&one, &gl_load, mu, &q), BC_OK);
		ck_assert_int_eq(bc_efficiency_at_mu(&nv, &gl_load, mu, &s), BC_OK);
		ck_assert_double_eq_tol(q.efficiency, s.efficiency, 1e-12);
		ck_assert_int_eq(q.limiting, s.limiting);
		/* a larger rear gain never moves the limit from the rear to the front */
		ck_assert_int_eq(bc_efficiency_at_mu(&big, &gl_load, mu, &q), BC_OK);
		if (s.limiting == BC_REAR)
			ck_assert_int_eq(q.limiting, BC_REAR);
		/* lock condition holds exactly at the lock pressure */
		{
			double ff, fr, pa = p.lock_pressure_pa[p.limiting], z;
			struct bc_axle_loads al;

			bc_support_forces_at(&v, pa, &ff, &fr);
			z = (ff + fr) / bc_load_weight(&gl_load);
			bc_dynamic_loads(&gl_load, v.wheelbase_m, z, &al);
			if (p.limiting == BC_FRONT)
				ck_assert_double_eq_tol(ff, mu * al.front_n, 1e-9 * ff);
			else
				ck_assert_double_eq_tol(fr, mu * al.rear_n, 1e-9 * fr);
		}
	}
}
END_TEST

START_TEST(lock_pressure_knee_boundary)
{
	/* The valve knee itself: with the rear locking exactly at the knee the
	 * segment solver must return the knee. */
	struct bc_vehicle v = gl_car();
	double ff, fr, z, mu, pa;
	struct bc_axle_loads al;

	bc_support_forces_at(&v, v.valve.knee_pa, &ff, &fr);
	z = (ff + fr) / bc_load_weight(&gl_load);
	bc_dynamic_loads(&gl_load, v.wheelbase_m, z, &al);
	mu = fr / al.rear_n;
	ck_assert_int_eq(bc_lock_pressure(&v, &gl_load, BC_REAR, mu, &pa), BC_OK);
	ck_assert_double_eq_tol(pa, v.valve.knee_pa, 1e-6 * v.valve.knee_pa);
}
END_TEST

START_TEST(front_cannot_lock)
{
	/* Fixed share phi <= mu h/L: the front lock equation has no root. */
	struct bc_load ld;
	struct bc_vehicle v = share_car(&ld, 1000, 0.5, 1.0, 2.0, 0.3);
	struct bc_mu_point p;

	ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, 0.9, &p), BC_OK);
	ck_assert(isnan(p.efficiency_axle[BC_FRONT]));
	ck_assert(isnan(bc_fixed_share_eff_front(&ld, 2.0, 0.3, 0.9)));
	ck_assert_int_eq(p.limiting, BC_REAR);
}
END_TEST

START_TEST(front_only_liftoff)
{
	/* Found by the vehicle fuzzer: front brakes only, h/L = 0.55. On a
	 * grippy surface the front would lock only at z = 2.5, far beyond the
	 * rear lift-off at z = a/h = 0.814: the limit is the lift-off. */
	struct bc_load ld;
	struct bc_vehicle v = share_car(&ld, 1635, 0.55, 1.52, 2.75, 1.0);
	struct bc_mu_point p;

	ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, 1.3, &p), BC_OK);
	ck_assert(p.rear_liftoff);
	ck_assert_int_eq(p.limiting, BC_REAR);
	ck_assert_double_eq_tol(p.z_max, ld.a_m / ld.h_m, 1e-15);
	ck_assert(isnan(p.efficiency_axle[BC_FRONT]));
	ck_assert(p.z_max <= 1.3);
	/* on a slippery surface the front locks first, well before lift-off */
	ck_assert_int_eq(bc_efficiency_at_mu(&v, &ld, 0.3, &p), BC_OK);
	ck_assert(!p.rear_liftoff);
	ck_assert_double_eq_tol(p.efficiency_axle[BC_FRONT], bc_fixed_share_eff_front(&ld, 2.75, 1.0, 0.3), 1e-12);
}
END_TEST

/* SPEC 4.18's cap of the default pressure grid: the highest application
 * pressure whose efficiency point exists, below the rear lift-off (z = a/h). */
START_TEST(pressure_liftoff_cap)
{
	struct bc_load ld;
	struct bc_vehicle v = share_car(&ld, 1635, 0.55, 1.52, 2.75, 1.0);
	struct bc_pressure_point pt;
	double p = bc_pressure_liftoff(&v, &ld, 1e9);

	ck_assert(isfinite(p) && p > 0);
	ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, p, &pt), BC_OK);
	ck_assert_int_ne(bc_efficiency_at_pressure(&v, &ld, p * (1 + 1e-9), &pt), BC_OK);
	/* the point at the cap lies at the lift-off's z */
	ck_assert_int_eq(bc_efficiency_at_pressure(&v, &ld, p, &pt), BC_OK);
	ck_assert_double_eq_tol(pt.z, ld.a_m / ld.h_m, 1e-6);
	/* a range that ends before the lift-off has no cap */
	ck_assert(isinf(bc_pressure_liftoff(&v, &ld, 0.5 * p)));
	ck_assert(isinf(bc_pressure_liftoff(&v, &ld, 0)));
}
END_TEST

START_TEST(lockup_lines_meet_at_ideal)
{
	struct bc_lockup lk;
	struct bc_ideal_point ip;
	double L = 108.5 * INCH;

	gl_car();
	ck_assert_int_eq(bc_lockup_lines(bc_test_lone(L), &gl_load, 0.81, &lk), BC_OK);
	bc_ideal_at(bc_test_lone(L), &gl_load, 0.81, &ip);
	ck_assert_double_eq_tol(lk.meet_front_n, ip.front_force_n, 1e-9 * ip.front_force_n);
	ck_assert_double_eq_tol(lk.meet_rear_n, ip.rear_force_n, 1e-9 * ip.rear_force_n);
	/* both lines pass through that point */
	ck_assert_double_eq_tol(lk.front_intercept_n + lk.front_slope * lk.meet_rear_n, lk.meet_front_n, 1e-6);
	ck_assert_double_eq_tol(lk.rear_intercept_n + lk.rear_slope * lk.meet_rear_n, lk.meet_front_n, 1e-6);
}
END_TEST

START_TEST(ideal_liftoff)
{
	struct bc_ideal_point p;

	gl_car();
	ck_assert_int_eq(bc_ideal_at(bc_test_lone(108.5 * INCH), &gl_load, gl_load.a_m / gl_load.h_m, &p), BC_ELIFTOFF);
	ck_assert_int_eq(bc_ideal_at(bc_test_lone(108.5 * INCH), &gl_load, 0.99 * gl_load.a_m / gl_load.h_m, &p), BC_OK);
	ck_assert(p.rear_load_n > 0);
}
END_TEST

START_TEST(disc_and_drum_gains)
{
	/* Surrey front disc: C* = 2 * 0.3, A = pi 0.056^2/4, r 0.135 m. */
	struct bc_axle ax = { 0 };
	struct bc_shoes s = { BC_SHOES_LEADING_TRAILING, 0.1, 0.08, 0.1, 0.3 };
	double c;

	ax.type = BC_BRAKE_DISC;
	ax.pistons = 1;
	ax.piston_diameter_m = 0.056;
	ax.effective_radius_m = 0.135;
	ax.pad_friction = 0.3;
	ax.brake_factor = BC_NAN;
	ck_assert_int_eq(bc_axle_resolve(&ax), BC_OK);
	ck_assert_double_eq_tol(ax.gain_m3, 0.6 * BC_PI * 0.056 * 0.056 / 4 * 0.135, 1e-15);
	ck_assert_double_eq_tol(ax.gain_m3 * 1e6, 199.504, 1e-3);
	/* Gillespie 3-16 by hand: leading 0.3*0.1/(0.08-0.03) = 0.6,
	 * trailing 0.3*0.1/(0.08+0.03) = 0.272727 */
	ck_assert_int_eq(bc_drum_brake_factor(&s, &c), BC_OK);
	ck_assert_double_eq_tol(c, 0.6 + 0.03 / 0.11, 1e-12);
	s.layout = BC_SHOES_TWO_LEADING;
	ck_assert_int_eq(bc_drum_brake_factor(&s, &c), BC_OK);
	ck_assert_double_eq_tol(c, 1.2, 1e-12);
	s.layout = BC_SHOES_TWO_TRAILING;
	ck_assert_int_eq(bc_drum_brake_factor(&s, &c), BC_OK);
	ck_assert_double_eq_tol(c, 0.06 / 0.11, 1e-12);
	/* self-locking: m <= mu n */
	s.layout = BC_SHOES_LEADING_TRAILING;
	s.m_m = 0.03;
	ck_assert_int_eq(bc_drum_brake_factor(&s, &c), BC_EINVAL);
}
END_TEST

START_TEST(valve_and_pushout)
{
	struct bc_valve vl = { .present = true, .knee_pa = 290 * PSI, .slope = 0.3 };
	struct bc_axle ax = { 0 };

	ck_assert_double_eq_tol(bc_valve_pressure(&vl, 290 * PSI) / PSI, 290, 1e-9);
	ck_assert_double_eq_tol(bc_valve_pressure(&vl, 390 * PSI) / PSI, 320, 1e-9);
	vl.present = false;
	ck_assert_double_eq_tol(bc_valve_pressure(&vl, 390 * PSI) / PSI, 390, 1e-9);
	ax.count = 2;
	ax.gain_m3 = 1e-4;
	ax.tire_radius_m = 0.3;
	ax.pushout_pa = 50e3;
	ck_assert_double_eq_tol(bc_axle_force(&ax, 40e3), 0, 1e-300);
	ck_assert_double_eq_tol(bc_axle_force(&ax, 150e3), 2 * 1e-4 * 100e3 / 0.3, 1e-9);
}
END_TEST

START_TEST(pressure_for_force_inverts)
{
	struct bc_vehicle v = gl_car();

	v.axle[BC_FRONT].pushout_pa = 10 * PSI;
	v.axle[BC_REAR].pushout_pa = 400 * PSI; /* above the knee */
	for (int i = 1; i < 40; i++) {
		double p = i * 25 * PSI, ff, fr, back;

		bc_support_forces_at(&v, p, &ff, &fr);
		ck_assert_int_eq(bc_pressure_for_force(&v, ff + fr, &back), BC_OK);
		ck_assert_double_eq_tol(back, p, 1e-9 * p);
	}
}
END_TEST

Suite *core_suite(void);
Suite *core_suite(void)
{
	Suite *s = suite_create("core");
	TCase *t = tcase_create("distribution");

	tcase_add_test(t, gillespie_efficiency_table);
	tcase_add_test(t, surrey_ideal_13g);
	tcase_add_test(t, surrey_a3_fixed_share);
	tcase_add_test(t, efficiency_at_critical_z);
	tcase_add_test(t, efficiency_properties);
	tcase_add_test(t, lock_pressure_knee_boundary);
	tcase_add_test(t, front_cannot_lock);
	tcase_add_test(t, front_only_liftoff);
	tcase_add_test(t, pressure_liftoff_cap);
	tcase_add_test(t, lockup_lines_meet_at_ideal);
	tcase_add_test(t, ideal_liftoff);
	tcase_add_test(t, disc_and_drum_gains);
	tcase_add_test(t, valve_and_pushout);
	tcase_add_test(t, pressure_for_force_inverts);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(core_suite)
