/* Brake temperatures and fade (SPEC 4.16): the PC-BRAKE single stop, the
 * repeated-stop series and the downhill of the SPEC by hand; the units of
 * temperature; and properties: the energy and heat balances to 1e-6, no
 * cooling is the adiabatic sum, temperatures rise with the stop count
 * towards the limit, fade with a held pressure lengthens the later stops,
 * a drum fades faster than its lining's friction and faster than a disc,
 * and more h A never warms a brake. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"
#include "units.h"
#include "vehicle_load.h"

static struct bc_vehicle_doc doc;

static void load(const char *path)
{
	struct bc_err e;

	ck_assert_msg(bc_vehicle_load_file(path, NULL, 0, &doc, &e) == 0, "%s", e.msg);
}

static void opts_for(struct bc_th_opts *o, const struct bc_vehicle *v)
{
	int j;

	memset(o, 0, sizeof *o);
	o->ld = &v->loads[0];
	o->ambient_k = v->ambient_k;
	for (j = 0; j < v->naxles; j++) {
		o->initial_k[j] = v->ambient_k;
		o->resp[j] = v->axle[j].response;
	}
	o->fade = o->aero = o->rolling = true;
}

static double quantity(const char *s, struct bc_dim dim)
{
	double x = BC_NAN;
	char why[160];

	ck_assert_msg(bc_quantity_parse(s, dim, 0, &x, why, sizeof why) == 0, "%s: %s", s, why);
	return x;
}

START_TEST(temperature_units)
{
	char why[160];
	double x;

	/* SPEC 4.16: 100 degF = (100 - 32) 5/9 + 273.15 = 310.9278 K */
	ck_assert_rel(quantity("100 degF", BC_DIM_TEMPERATURE), 310.92777777777775, 1e-15);
	ck_assert_rel(quantity("20 degC", BC_DIM_TEMPERATURE), 293.15, 1e-15);
	ck_assert_double_eq(quantity("300 K", BC_DIM_TEMPERATURE), 300);
	ck_assert_double_eq(quantity("300", BC_DIM_TEMPERATURE), 300);
	/* intervals inside compound units: 0.1 BTU/lbm/degF = 418.68 J/(kg K) */
	ck_assert_rel(quantity("0.1 BTU/lbm/degF", BC_DIM_SPECIFIC_HEAT), 418.68, 1e-12);
	ck_assert_double_eq(quantity("460 J/kg/K", BC_DIM_SPECIFIC_HEAT), 460);
	ck_assert_double_eq(quantity("460 J/kg/degC", BC_DIM_SPECIFIC_HEAT), 460);
	/* 1 BTU/(h ft F) = 1055.05585262 / (3600 x 0.3048 x 5/9) W/(m K) */
	ck_assert_rel(quantity("28 BTU/h/ft/degF", BC_DIM_CONDUCTIVITY), 28 * 1.7307346663713912, 1e-12);
	ck_assert_double_eq(quantity("40 W/m^2/K", BC_DIM_HTC), 40);
	ck_assert_double_eq(quantity("5 W/K", BC_DIM_CONDUCTANCE), 5);
	ck_assert_rel(quantity("455 lbm/ft^3", BC_DIM_DENSITY), 455 * 0.45359237 / pow(0.3048, 3), 1e-12);
	ck_assert_double_eq(quantity("1 BTU", BC_DIM_ENERGY), 1055.05585262);
	/* a bare temperature is kelvin: 20 is out of range, and says degC */
	ck_assert_int_eq(bc_quantity_parse("20", BC_DIM_TEMPERATURE, 0, &x, why, sizeof why), -1);
	ck_assert_msg(strstr(why, "degC") != NULL, "%s", why);
	ck_assert_int_eq(bc_quantity_parse("4000 K", BC_DIM_TEMPERATURE, 0, &x, why, sizeof why), -1);
	/* an offset unit is absolute only as the whole unit */
	ck_assert_int_eq(bc_quantity_parse("20 degC*m/m", BC_DIM_TEMPERATURE, 0, &x, why, sizeof why), -1);
	ck_assert_int_eq(bc_quantity_parse("20 m", BC_DIM_TEMPERATURE, 0, &x, why, sizeof why), -1);
	/* a specific heat of the wrong dimension */
	ck_assert_int_eq(bc_quantity_parse("460 J/kg", BC_DIM_SPECIFIC_HEAT, 0, &x, why, sizeof why), -1);
}
END_TEST

START_TEST(pcbrake_single_stop)
{
	/* tests/cli/data/thermal-pcbrake.yaml: with g0 and 0.8 g the stop is
	 * 35.746944 / 7.84532 = 4.5565 s; gamma 1 / (1 + sqrt(pad / rotor)) =
	 * 0.864843; q0 = (1 - s) F_i v0 / (n A) = 0.92 x 1296 lbf x 117.28 ft/s /
	 * 100 in^2 = 2.93867e6 W/m^2 (931,756 BTU/(h ft^2) with 778 ft*lbf/BTU);
	 * the peak 548.23 K (527.14 F) at t_s / 2 = 2.2782 s. The seed prints
	 * 527.1 F with the exact 4 / (3 sqrt(2 pi)) = 0.531923 but its own
	 * coefficient 0.527 gives 523.1 F: the exact one is used. */
	struct bc_th_opts o;
	static struct bc_th_run r;
	static struct bc_th_rec rec;
	struct bc_th_app_out out;
	struct bc_th_surface sf;
	const struct bc_thermal *th;
	double rck, rise;

	load("tests/cli/data/thermal-pcbrake.yaml");
	th = &doc.v.thermal[0];
	ck_assert_int_eq(th->gamma_source, BC_GAMMA_PAD);
	ck_assert_rel(th->heat_partition, 0.864843, 1e-6);
	ck_assert_rel(doc.v.ambient_k, 310.92777777777775, 1e-15);
	opts_for(&o, &doc.v);
	o.slip = 0.08;
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	rec.n = 0;
	r.rec = &rec;
	r.h_max = 4.5565 / 1000;
	ck_assert_int_eq(bc_th_apply(&r, 117.28 * 0.3048, 0, BC_TH_DECEL, 0.8 * BC_G0, &out), BC_OK);
	ck_assert_rel(out.duration, 117.28 * 0.3048 / (0.8 * BC_G0), 1e-9);
	ck_assert_rel(out.force_full_n[0] / (out.force_full_n[0] + out.force_full_n[1]), 0.72, 1e-12);
	ck_assert_int_eq(bc_th_surface(&doc.v, 0, &rec, o.initial_k[0], o.slip, out.duration, out.force_full_n[0],
				       117.28 * 0.3048, &sf),
			 BC_OK);
	ck_assert_rel(sf.heat_flux_initial, 2.93867e6, 1e-5);
	ck_assert_rel(sf.heat_flux_initial * 3600 / (BC_LBF_N * BC_FOOT_M * 778) * BC_FOOT_M * BC_FOOT_M, 931756, 1e-5);
	ck_assert_double_eq_tol(sf.peak_k, 548.23, 0.005);
	ck_assert_double_eq_tol((sf.peak_k - 273.15) * 9 / 5 + 32, 527.14, 0.005);
	ck_assert_double_eq_tol(sf.peak_time, out.duration / 2, 1e-4 * out.duration);
	/* the closed form: 4/(3 sqrt(2 pi)) gamma q0 sqrt(t_s / (rho c k)) */
	rck = th->density * th->specific_heat * th->conductivity;
	rise = 4 / (3 * sqrt(2 * BC_PI)) * th->heat_partition * sf.heat_flux_initial * sqrt(out.duration / rck);
	ck_assert_rel(sf.peak_k - o.initial_k[0], rise, 1e-6);
	ck_assert_double_eq_tol(sf.penetration_depth, 8.51e-3, 0.005e-3);
	ck_assert_int_eq(sf.semi_infinite_valid, 1);
	/* no cooling: each brake's rise is its heat over m c */
	ck_assert_rel(out.temp_end_k[0] - out.temp_start_k[0],
		      r.x[BC_TH_Q(2, 0)] / (th->mass_kg * th->specific_heat), 1e-9);
	bc_vehicle_doc_release(&doc);
}
END_TEST

START_TEST(series_closed_form)
{
	/* SPEC 4.16: dT 50 K, beta 0.1 */
	static const int n[] = { 1, 2, 5, 10, 15, 20, 50 };
	static const double want[] = { 50, 95.242, 206.735, 332.127, 408.180, 454.309, 521.876 };
	size_t i;

	for (i = 0; i < sizeof n / sizeof n[0]; i++)
		ck_assert_double_eq_tol(bc_thermal_series(0, 50, 0.1, n[i]), want[i], 0.0005);
	ck_assert_double_eq_tol(50 / (1 - exp(-0.1)), 525.417, 0.0005);
	ck_assert_double_eq_tol(bc_thermal_series(0, 50, 0.1, 2000), 525.417, 0.0005);
}
END_TEST

START_TEST(repeated_stops)
{
	/* the 4.16 car: the simple series within 0.05 %, the exact form with the
	 * heating spread over the stop (dT_eff = (1/mc) int_0^tb e^{-(tb-u)/tau}
	 * q du, q = 4600 N (v0 - 10 u) per brake) to 1e-9 */
	struct bc_th_opts o;
	static struct bc_th_run r;
	struct bc_th_app_out out;
	double mc = 4600, ha = 0.76667, tau = mc / ha, v0 = sqrt(1000), tb = v0 / 10, beta = ha * 600 / mc, dte, a;
	double prev = 0;
	int k;

	load("tests/cli/data/thermal-repeat.yaml");
	opts_for(&o, &doc.v);
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	a = 1 / tau;
	/* exact: int (v0 - 10 u) e^{a (u - tb)} du from 0 to tb */
	dte = 4600 / mc * (((v0 - 10 * tb) / a + 10 / (a * a)) - ((v0 / a + 10 / (a * a)) * exp(-a * tb)));
	for (k = 1; k <= 50; k++) {
		double rise, series;

		if (k > 1)
			ck_assert_int_eq(bc_th_cruise(&r, v0, (k - 1) * 600.0), BC_OK);
		ck_assert_int_eq(bc_th_apply(&r, v0, 0, BC_TH_DECEL, 10, &out), BC_OK);
		rise = out.temp_end_k[0] - doc.v.ambient_k;
		series = 50 * (1 - exp(-k * beta)) / (1 - exp(-beta));
		ck_assert_rel(rise, dte * (1 - exp(-k * beta)) / (1 - exp(-beta)), 1e-9);
		ck_assert_double_eq_tol(rise, series, 5e-4 * series);
		ck_assert(rise > prev); /* rises with n ... */
		ck_assert(rise < 50 / (1 - exp(-beta)) * 1.0005); /* ... towards the limit */
		prev = rise;
		ck_assert_rel(out.temp_end_k[1], out.temp_end_k[0], 1e-12); /* alike axles */
	}
	bc_vehicle_doc_release(&doc);
}
END_TEST

struct rows {
	double t[64], temp[64];
	int n;
};

static void keep_row(void *ctx, const struct bc_th_row *row)
{
	struct rows *rs = ctx;

	if (rs->n < 64) {
		rs->t[rs->n] = row->t;
		rs->temp[rs->n++] = row->temp_k[0];
	}
}

START_TEST(downhill)
{
	/* T - T_amb = (P / hA)(1 - e^{-t/tau}), P = 2 kW, hA 5 W/K, tau 920 s */
	static const double at[] = { 60, 300, 720, 1800 }, want[] = { 25.25, 111.30, 217.12, 343.46 };
	struct bc_th_opts o;
	static struct bc_th_run r;
	struct bc_th_descent_out dout;
	struct rows rs = { .n = 0 };
	int i, k, found = 0;

	load("tests/cli/data/thermal-downhill.yaml");
	opts_for(&o, &doc.v);
	o.grade = -0.05;
	o.every_s = 60;
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	r.on_row = keep_row;
	r.row_ctx = &rs;
	ck_assert_int_eq(bc_th_descent(&r, 10, 1800, 0, &dout), BC_OK);
	ck_assert_rel(dout.brake_force_n * 10 / 4, 2000, 1e-5);
	for (i = 0; i < 4; i++)
		for (k = 0; k < rs.n; k++)
			if (fabs(rs.t[k] - at[i]) < 1e-9) {
				ck_assert_double_eq_tol(rs.temp[k] - 293.15, want[i], 0.005);
				/* the exact curve with the vehicle's own P */
				ck_assert_rel(rs.temp[k] - 293.15,
					      dout.brake_force_n * 10 / 4 / 5 * (1 - exp(-at[i] / 920)), 1e-9);
				found++;
			}
	ck_assert_int_eq(found, 4);
	/* the brakes take W sin(theta) v: the potential energy */
	ck_assert_rel(r.x[BC_TH_W(2, 0)] + r.x[BC_TH_W(2, 1)], r.x[BC_TH_E_POT], 1e-9);
	bc_vehicle_doc_release(&doc);
}
END_TEST

/* A run of three stops with cooling, drag, rolling, a grade and radiation:
 * brakes + rolling + drag = kinetic + potential, and per brake heat =
 * stored + convected + radiated, both to 1e-6. */
START_TEST(energy_and_heat_balances)
{
	struct bc_th_opts o;
	static struct bc_th_run r;
	struct bc_th_app_out out;
	double ekin = 0, eb = 0;
	int k, j;

	load("vehicles/surrey-fwd-car.yaml");
	ck_assert(bc_vehicle_has_thermal(&doc.v));
	opts_for(&o, &doc.v);
	o.grade = -0.03;
	o.slip = 0.05;
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	for (k = 0; k < 3; k++) {
		if (k > 0)
			ck_assert_int_eq(bc_th_cruise(&r, 30, k * 40.0), BC_OK);
		ck_assert_int_eq(bc_th_apply(&r, 30, 5, BC_TH_DECEL, 6, &out), BC_OK);
		ekin += 0.5 * r.mass_eff_kg * (30 * 30 - 5 * 5);
	}
	for (j = 0; j < doc.v.naxles; j++) {
		const struct bc_thermal *th = &doc.v.thermal[j];
		double stored = th->mass_kg * th->specific_heat * (r.x[BC_TH_T(r.n, j)] - o.initial_k[j]);
		double q = r.x[BC_TH_Q(r.n, j)];

		eb += r.x[BC_TH_W(r.n, j)];
		ck_assert(r.x[BC_TH_C(r.n, j)] > 0);
		ck_assert_rel(stored + r.x[BC_TH_C(r.n, j)] + r.x[BC_TH_R(r.n, j)], q, 1e-6);
		/* gamma (1 - s) of the work per brake */
		ck_assert_rel(q, th->heat_partition * (1 - o.slip) * r.x[BC_TH_W(r.n, j)] / doc.v.axle[j].count, 1e-9);
	}
	ck_assert_rel(eb + r.x[BC_TH_E_ROLL] + r.x[BC_TH_E_DRAG], ekin + r.x[BC_TH_E_POT], 1e-6);
	bc_vehicle_doc_release(&doc);
}
END_TEST

START_TEST(more_cooling_never_warms)
{
	struct bc_th_opts o;
	static struct bc_th_run r;
	struct bc_th_app_out out;
	double last = BC_INF;
	int i, k;

	load("tests/cli/data/thermal-repeat.yaml");
	for (i = 0; i < 5; i++) {
		doc.v.thermal[0].hA_w_per_k = doc.v.thermal[1].hA_w_per_k = 0.5 * i;
		opts_for(&o, &doc.v);
		ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
		for (k = 0; k < 5; k++) {
			if (k > 0)
				ck_assert_int_eq(bc_th_cruise(&r, 20, k * 60.0), BC_OK);
			ck_assert_int_eq(bc_th_apply(&r, 30, 0, BC_TH_DECEL, 8, &out), BC_OK);
		}
		ck_assert(out.temp_end_k[0] <= last);
		if (i == 0) /* no cooling: the adiabatic sum */
			ck_assert_rel(out.temp_end_k[0] - 293.15, 5 * 0.5 * 1840 * 900 / 4 / 4600, 1e-9);
		last = out.temp_end_k[0];
	}
	bc_vehicle_doc_release(&doc);
}
END_TEST

START_TEST(held_pressure_fade_lengthens_stops)
{
	/* a fade table on the repeated-stop car: with the first stop's pressure
	 * held, each later stop is longer; held deceleration keeps them alike */
	struct bc_th_opts o;
	static struct bc_th_run r;
	struct bc_th_app_out out, first;
	double last = 0;
	int k, j;

	load("tests/cli/data/thermal-repeat.yaml");
	for (j = 0; j < 2; j++) {
		struct bc_thermal *th = &doc.v.thermal[j];

		th->nfade = 3;
		th->fade_t_k[0] = 373.15, th->fade_v[0] = 1.0;
		th->fade_t_k[1] = 573.15, th->fade_v[1] = 0.9;
		th->fade_t_k[2] = 773.15, th->fade_v[2] = 0.6;
	}
	opts_for(&o, &doc.v);
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	for (k = 0; k < 10; k++) {
		if (k > 0)
			ck_assert_int_eq(bc_th_cruise(&r, sqrt(1000), k * 30.0), BC_OK);
		ck_assert_int_eq(bc_th_apply(&r, sqrt(1000), 0, k ? BC_TH_PRESSURE : BC_TH_DECEL, k ? first.pressure : 10,
					     &out),
				 BC_OK);
		if (k == 0)
			first = out;
		if (out.temp_start_k[0] > 373.15)
			ck_assert(out.duration > last);
		else
			ck_assert(out.duration >= last * (1 - 1e-9));
		last = out.duration;
	}
	ck_assert(out.gain_factor_start[0] < 1);
	/* --no-fade: every stop as the first */
	o.fade = false;
	ck_assert_int_eq(bc_th_init(&r, &doc.v, &o), BC_OK);
	for (k = 0; k < 10; k++) {
		if (k > 0)
			ck_assert_int_eq(bc_th_cruise(&r, sqrt(1000), k * 30.0), BC_OK);
		ck_assert_int_eq(bc_th_apply(&r, sqrt(1000), 0, BC_TH_PRESSURE, first.pressure, &out), BC_OK);
		ck_assert_rel(out.duration, first.duration, 1e-9);
	}
	bc_vehicle_doc_release(&doc);
}
END_TEST

START_TEST(drum_fades_more_than_disc)
{
	/* the same lining-friction table: a disc's factor is mu / mu_0, a
	 * leading-trailing drum's (3-16) falls faster (its leading shoe's
	 * mu e / (m - mu n) amplifies a friction change) */
	struct bc_axle disc, drum;
	struct bc_thermal th;
	double fd, fr, c0, c1;
	int k;

	memset(&disc, 0, sizeof disc);
	memset(&drum, 0, sizeof drum);
	memset(&th, 0, sizeof th);
	disc.type = BC_BRAKE_DISC;
	disc.pad_friction = 0.4;
	drum.type = BC_BRAKE_DRUM;
	drum.has_shoes = true;
	drum.shoes.layout = BC_SHOES_LEADING_TRAILING;
	drum.shoes.e_m = 0.2, drum.shoes.m_m = 0.16, drum.shoes.n_m = 0.1, drum.shoes.lining_mu = 0.4;
	th.present = true;
	th.fade_friction = true;
	th.nfade = 2;
	th.fade_t_k[0] = 373.15, th.fade_v[0] = 0.4;
	th.fade_t_k[1] = 773.15, th.fade_v[1] = 0.25;
	for (k = 0; k <= 10; k++) {
		double t = 373.15 + 40 * k;

		ck_assert_int_eq(bc_fade_factor(&disc, &th, t, &fd), BC_OK);
		ck_assert_int_eq(bc_fade_factor(&drum, &th, t, &fr), BC_OK);
		ck_assert_rel(fd, bc_fade_value(&th, t) / 0.4, 1e-12);
		ck_assert(fr <= fd + 1e-12);
		if (k > 0)
			ck_assert(fr < fd);
	}
	/* 3-16 by hand at mu 0.25: lead 0.25 x 0.2 / (0.16 - 0.025), trail 0.05 / 0.185 */
	c0 = 0.4 * 0.2 / (0.16 - 0.04) + 0.4 * 0.2 / (0.16 + 0.04);
	c1 = 0.25 * 0.2 / (0.16 - 0.025) + 0.25 * 0.2 / (0.16 + 0.025);
	ck_assert_int_eq(bc_fade_factor(&drum, &th, 900, &fr), BC_OK);
	ck_assert_rel(fr, c1 / c0, 1e-12);
	/* a friction that self-locks the leading shoe (m <= mu n) */
	th.fade_v[1] = 1.7;
	ck_assert_int_eq(bc_fade_factor(&drum, &th, 900, &fr), BC_EINVAL);
}
END_TEST

START_TEST(fade_table_interpolation)
{
	struct bc_thermal th;

	memset(&th, 0, sizeof th);
	ck_assert_double_eq(bc_fade_value(&th, 500), 1);
	th.nfade = 1;
	th.fade_t_k[0] = 400, th.fade_v[0] = 0.8;
	ck_assert_double_eq(bc_fade_value(&th, 300), 0.8); /* one row: a constant */
	ck_assert_double_eq(bc_fade_value(&th, 900), 0.8);
	th.nfade = 3;
	th.fade_t_k[1] = 600, th.fade_v[1] = 0.6;
	th.fade_t_k[2] = 700, th.fade_v[2] = 0.5;
	ck_assert_rel(bc_fade_value(&th, 500), 0.7, 1e-15);
	ck_assert_rel(bc_fade_value(&th, 650), 0.55, 1e-15);
	ck_assert_double_eq(bc_fade_value(&th, 1000), 0.5); /* held at the end rows */
}
END_TEST

START_TEST(correlation_by_hand)
{
	/* h = max(h_still, 0.04 (k_air / D) Re^0.8), Re = v D / nu */
	struct bc_thermal th;
	double re = 20 * 0.32 / 15.89e-6;

	memset(&th, 0, sizeof th);
	th.conv = BC_CONV_CORRELATION;
	th.diameter_m = 0.32;
	th.conv_area_m2 = 0.113;
	th.h_still_w_per_m2k = 5;
	ck_assert_rel(bc_thermal_ha(&th, 20), 0.04 * (0.0263 / 0.32) * pow(re, 0.8) * 0.113, 1e-12);
	ck_assert_rel(bc_thermal_ha(&th, 0), 5 * 0.113, 1e-15);
	ck_assert_rel(bc_thermal_ha(&th, 0.01), 5 * 0.113, 1e-15);
}
END_TEST

static Suite *thermal_suite(void)
{
	Suite *s = suite_create("thermal");
	TCase *t = tcase_create("core");

	tcase_set_timeout(t, 60);
	tcase_add_test(t, temperature_units);
	tcase_add_test(t, pcbrake_single_stop);
	tcase_add_test(t, series_closed_form);
	tcase_add_test(t, repeated_stops);
	tcase_add_test(t, downhill);
	tcase_add_test(t, energy_and_heat_balances);
	tcase_add_test(t, more_cooling_never_warms);
	tcase_add_test(t, held_pressure_fade_lengthens_stops);
	tcase_add_test(t, drum_fades_more_than_disc);
	tcase_add_test(t, fade_table_interpolation);
	tcase_add_test(t, correlation_by_hand);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(thermal_suite)
