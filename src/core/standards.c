/*
 * Regulation checks (SPEC 4.10). A standard is a table of tests; each test has
 * a kind, and the kind is evaluated by one function here. Adding a standard is
 * adding a table to bc_standards(); adding a kind of test is adding a case.
 */
#include <math.h>

#include "bc_core.h"

#define FT 0.3048 /* m */
#define KMH (1 / 3.6)
#define LB_KG 0.45359237

/* ECE R13-H Annex 5 (M1) and R13 Annex 10 (N1): adhesion utilisation. */
static const struct bc_std_test r13h_tests[] = {
	{ "adhesion-front-above-rear", "R13-H Annex 5, 3.1.2", BC_TEST_R13_M1_ORDER, BC_ROLE_NONE, 0, 0, false },
	{ "adhesion-k-line", "R13-H Annex 5, 3.1.1", BC_TEST_R13_KLINE, BC_ROLE_NONE, 0, 0, false },
};
static const struct bc_std_test r13n1_tests[] = {
	{ "adhesion-order-or-corridor", "R13 Annex 10, 3.1.2", BC_TEST_R13_N1_ORDER, BC_ROLE_NONE, 0, 0, false },
};
/* FMVSS 135 (49 CFR 571.135): S = a V + b V^2, V in km/h, S in m. */
static const struct bc_std_test fmvss135_tests[] = {
	{ "cold-effectiveness", "S7.5", BC_TEST_STOP, BC_ROLE_GVWR, 0.10, 0.0060, false },
	{ "cold-effectiveness", "S7.5", BC_TEST_STOP, BC_ROLE_LIGHT, 0.10, 0.0060, false },
	{ "power-assist-inoperative", "S7.11", BC_TEST_STOP, BC_ROLE_GVWR, 0.10, 0.0158, true },
	{ "power-assist-inoperative", "S7.11", BC_TEST_STOP, BC_ROLE_LIGHT, 0.10, 0.0158, true },
};
/* Gillespie's summary of FMVSS 105 (Fig 3.9): the four performance triangles,
 * in the order of bc_fmvss105_requirements(). */
static const struct bc_std_test fmvss105_tests[] = {
	{ "dry-gvwr", "S5.1 (second effectiveness)", BC_TEST_TRIANGLE, BC_ROLE_GVWR, 0, 0, false },
	{ "dry-lightly-loaded", "S5.1 (third effectiveness)", BC_TEST_TRIANGLE, BC_ROLE_LIGHT, 1, 0, false },
	{ "wet-gvwr", "design goal 0.25 g on mu 0.3", BC_TEST_TRIANGLE, BC_ROLE_GVWR, 2, 0, false },
	{ "wet-lightly-loaded", "design goal 0.25 g on mu 0.3", BC_TEST_TRIANGLE, BC_ROLE_LIGHT, 3, 0, false },
	/* partial failure: S5.1.2.1, 60 mph with one subsystem failed, pedal
	 * <= 150 lb (S6.13); Gillespie: mean deceleration >= 8.5 ft/s^2 */
	{ "partial-failure-front", "S5.1.2.1", BC_TEST_PARTIAL, BC_ROLE_GVWR, BC_FRONT, 0, false },
	{ "partial-failure-front", "S5.1.2.1", BC_TEST_PARTIAL, BC_ROLE_LIGHT, BC_FRONT, 0, false },
	{ "partial-failure-rear", "S5.1.2.1", BC_TEST_PARTIAL, BC_ROLE_GVWR, BC_REAR, 0, false },
	{ "partial-failure-rear", "S5.1.2.1", BC_TEST_PARTIAL, BC_ROLE_LIGHT, BC_REAR, 0, false },
};
/* MSHA 30 CFR 57.14101 Table M-1. */
static const struct bc_std_test fmvss121_tests[] = {
	{ "stopping-distance-loaded", "S5.3.1, Table II", BC_TEST_FMVSS121, BC_ROLE_GVWR, 0, 0, false },
	{ "stopping-distance-lightly-loaded", "S5.3.1, Table II", BC_TEST_FMVSS121, BC_ROLE_LIGHT, 1, 0, false },
};
/* ECE R13 Annex 4 1.5.3.1.1 [V]: the hot performance at least 60 % of the
 * Type-0 figure (taken as the model's own cold twin of the hot stop) */
static const struct bc_std_test r13_type1_tests[] = {
	{ "hot-vs-type0", "Annex 4 1.5.3.1.1", BC_TEST_R13_TYPE1, BC_ROLE_NONE, 0.60, 0, false },
};
static const struct bc_std_test msha_tests[] = {
	{ "service-brake-stopping-distance", "57.14101(a)(1), Table M-1", BC_TEST_MSHA, BC_ROLE_NONE, 0, 0, false },
};

#define TESTS(t) t, sizeof t / sizeof t[0]

const struct bc_standard *bc_standards(size_t *n)
{
	static const struct bc_standard all[] = {
		{ "ece-r13h", "ECE R13-H, M1 passenger cars: adhesion utilisation", "UN ECE Regulation 13-H, Annex 5",
		  TESTS(r13h_tests), BC_INF, false, false, false, 0, 0, false },
		{ "ece-r13-n1", "ECE R13, N1 light goods vehicles: adhesion utilisation",
		  "UN ECE Regulation 13, Annex 10", TESTS(r13n1_tests), 3500, false, false, false, 0, 0, false },
		{ "fmvss135", "FMVSS 135 light vehicle brake systems: cold effectiveness, power assist inoperative",
		  "49 CFR 571.135", TESTS(fmvss135_tests), 3500, true, true, false, 100 * KMH, 0.9, false },
		{ "fmvss105-gillespie", "FMVSS 105 performance triangles as Gillespie summarises them, partial failure",
		  "49 CFR 571.105; Gillespie, Fundamentals of Vehicle Dynamics, Fig 3.9", TESTS(fmvss105_tests), 3500,
		  true, false, false, 0, 0.9, false },
		{ "msha-57.14101", "MSHA 57.14101 mobile equipment: service brake stopping distance",
		  "30 CFR 57.14101, Table M-1", TESTS(msha_tests), BC_INF, false, false, true, 0, 0.9, false },
		{ "fmvss121", "FMVSS 121 truck tractors: service brake stopping distance, wheels unlocked",
		  "49 CFR 571.121 S5.3.1, Table II, S6.1.10 (control trailer)", TESTS(fmvss121_tests), BC_INF, true,
		  false, false, BC_FMVSS121_SPEED_MPS, 0.9, true },
		{ "ece-r13-type1", "ECE R13 Type-I fade: the hot stop after the heating applications (SPEC 4.16)",
		  "UN ECE Regulation 13, Annex 4 1.5.1, 1.5.3.1.1", TESTS(r13_type1_tests), BC_INF, false, false, false,
		  0, 0, false },
	};

	*n = sizeof all / sizeof all[0];
	return all;
}

/* ---- adhesion utilisation along the installed curve ---- */

#define Z_STEP 0.0005

/* f_i = T_i / N_i at deceleration z on the installed curve. */
enum bc_status bc_adhesion_at(const struct bc_vehicle *v, const struct bc_load *ld, double z, struct bc_adh *a)
{
	double pa, f[BC_MAX_AXLES], n[BC_MAX_AXLES];
	enum bc_status st;
	int j;

	a->z = z;
	a->naxles = v->naxles;
	st = bc_pressure_for_force(v, z * bc_load_weight(ld), &pa);
	if (st != BC_OK)
		return st;
	bc_axle_forces(v, pa, f);
	st = bc_axle_loads_at(v, ld, f, z, n, NULL);
	if (st != BC_OK)
		return st;
	for (j = 0; j < v->naxles; j++) {
		a->f[j] = f[j] / n[j];
		a->support[j] = (unsigned char)v->axle[j].support;
	}
	return BC_OK;
}

/* The smallest (lo) or largest f_j of a support's axles. */
static double support_f(const struct bc_adh *a, int s, bool lo)
{
	double r = BC_NAN;
	int j;

	for (j = 0; j < a->naxles; j++)
		if (a->support[j] == s && !(lo ? a->f[j] >= r : a->f[j] <= r))
			r = a->f[j];
	return r;
}

/* The order test: every first-support axle at or above every later axle. */
static double order_slack(const struct bc_adh *a)
{
	return support_f(a, BC_FRONT, true) - support_f(a, BC_REAR, false);
}

/* Slack of one rule at one point (>= 0 holds), or NaN where it says nothing. */
static double m1_order(const struct bc_adh *a)
{
	double s = order_slack(a);

	if (!(a->z >= 0.15 - 1e-12 && a->z <= 0.8 + 1e-12))
		return BC_NAN;
	/* 0.30..0.45: an inversion is allowed while the rear stays within k = z + 0.05 */
	if (a->z >= 0.30 - 1e-12 && a->z <= 0.45 + 1e-12)
		s = fmax(s, a->z + 0.05 - support_f(a, BC_REAR, false));
	return s;
}

static double kline(const struct bc_adh *a)
{
	double s = BC_NAN;
	int i;

	/* for 0.2 <= k <= 0.8: z >= 0.10 + 0.85 (k - 0.20), each axle */
	for (i = 0; i < a->naxles; i++) {
		double k = a->f[i];

		if (k >= 0.2 && k <= 0.8) {
			double si = a->z - (0.10 + 0.85 * (k - 0.20));

			s = isnan(s) ? si : fmin(s, si);
		}
	}
	return s;
}

static double n1_order(const struct bc_adh *a)
{
	double s = order_slack(a);

	return a->z >= 0.15 - 1e-12 && a->z <= 0.5 + 1e-12 ? s : BC_NAN;
}

static double n1_corridor(const struct bc_adh *a)
{
	double z = a->z, fr = support_f(a, BC_REAR, false);

	if (z >= 0.15 - 1e-12 && z <= 0.30 + 1e-12) /* both within z +/- 0.08; the rear may cross below */
		return fmin(fmin(support_f(a, BC_FRONT, true) - (z - 0.08), z + 0.08 - support_f(a, BC_FRONT, false)),
			    z + 0.08 - fr);
	if (z > 0.30 && z <= 0.50 + 1e-12) /* rear: z >= k - 0.08 */
		return z + 0.08 - fr;
	if (z > 0.50 && z <= 0.61 + 1e-12) /* rear: z >= 0.5 k + 0.21 */
		return 2 * (z - 0.21) - fr;
	return BC_NAN;
}

struct sweep { double worst, first_fail; bool any; };

static enum bc_status sweep_rule(const struct bc_vehicle *v, const struct bc_load *ld, double (*rule)(const struct bc_adh *),
				 struct sweep *out)
{
	double zmax = fmin(1.0, ld->a_m / ld->h_m * (1 - 1e-9));
	long n = (long)floor(zmax / Z_STEP), i;

	out->worst = BC_INF;
	out->first_fail = BC_NAN;
	out->any = false;
	for (i = 1; i <= n; i++) {
		struct bc_adh a;
		double s;
		/* z = 5i / 10^4, one correctly rounded division (SPEC 4.18's grid) */
		enum bc_status st = bc_adhesion_at(v, ld, (double)(5 * i) / 10000, &a);

		if (st == BC_ELIFTOFF)
			break;
		if (st != BC_OK)
			return st;
		s = rule(&a);
		if (isnan(s))
			continue;
		out->any = true;
		if (s < out->worst)
			out->worst = s;
		if (s < -1e-12 && isnan(out->first_fail))
			out->first_fail = a.z;
	}
	if (!out->any)
		out->worst = BC_NAN;
	return BC_OK;
}

/* ---- stops ---- */

/* Table M-1: system response by gross weight (lb), then 1 s for the operator. */
double bc_msha_response_s(double mass_kg)
{
	static const struct { double lb, s; } rows[] = {
		{ 36000, 0.5 }, { 70000, 1.0 }, { 140000, 1.5 }, { 250000, 2.0 }, { 400000, 2.25 },
	};
	double lb = mass_kg / LB_KG;
	size_t i;

	for (i = 0; i < sizeof rows / sizeof rows[0]; i++)
		if (lb <= rows[i].lb)
			return rows[i].s;
	return 2.5;
}

double bc_msha_limit_m(double mass_kg, double v_mps)
{
	/* a constant 9.66 ft/s^2 after the system response and 1 s operator time */
	return v_mps * (bc_msha_response_s(mass_kg) + 1.0) + v_mps * v_mps / (2 * 9.66 * FT);
}

/* The largest wheels-unlocked application on mu, capped at what the system
 * can make (SPEC 4.13), recorded in the result. */
static enum bc_status capped_pressure(const struct bc_vehicle *v, const struct bc_load *ld, double mu, double p_max,
				      enum bc_limited_by by, struct bc_check_result *out, double *pa)
{
	struct bc_application app;
	/* the tyres' friction factor at rest (SPEC 4.17; 1 without one) */
	enum bc_status st = bc_unlocked_application(v, ld, mu * bc_friction_speed_factor(v, 0), p_max, by, &app);
	int i;

	if (st != BC_OK)
		return st;
	*pa = app.pa;
	out->has_axles = true;
	out->capped = app.capped || app.by[0] == BC_LIM_LIFTOFF;
	out->locks_first = app.limiting;
	out->p_max = p_max;
	for (i = 0; i < v->naxles; i++) {
		out->axle_pressure_pa[i] = app.pressure_pa[i];
		out->by[i] = app.by[i];
	}
	return BC_OK;
}

static enum bc_status stop_with(const struct bc_vehicle *v, const struct bc_load *ld, struct bc_stop_in *in,
				struct bc_check_result *out)
{
	struct bc_stop_out so;
	enum bc_status st;

	in->aero = in->rolling = true;
	st = bc_stop(v, ld, in, &so);
	if (st != BC_OK)
		return st;
	out->value = so.distance_m;
	out->z = so.z;
	return BC_OK;
}

static enum bc_status stop_at_pressure(const struct bc_vehicle *v, const struct bc_load *ld, double pa, double v0,
				       double grade, struct bc_check_result *out)
{
	struct bc_stop_in in = { 0 };
	double f[BC_MAX_AXLES];
	int j;

	bc_axle_forces(v, pa, f);
	in.v0_mps = v0;
	for (j = 0; j < v->naxles; j++) {
		in.brake_force_n += f[j];
		in.resp[j] = v->axle[j].response;
	}
	bc_stop_shares(&in, f, v->naxles);
	in.grade = grade;
	out->pressure_pa = pa;
	return stop_with(v, ld, &in, out);
}

/* SPEC 4.17: where downforce, a drag height or the friction against speed
 * moves the lock limit with the speed, the stop on a surface follows it
 * (stop --mu's force), its pressure capped at p_max; else the stop at the
 * application pa found at rest. */
static bool limit_moves_with_speed(const struct bc_vehicle *v)
{
	return bc_aero_moves_loads(v) || v->friction.nspeed > 0 || v->friction.has_slope;
}

static enum bc_status stop_on_surface(const struct bc_vehicle *v, const struct bc_load *ld, double pa, double mu,
				      double p_max, double v0, double grade, struct bc_check_result *out)
{
	struct bc_stop_in in = { 0 };
	double f[BC_MAX_AXLES];
	int j;

	if (!limit_moves_with_speed(v))
		return stop_at_pressure(v, ld, pa, v0, grade, out);
	bc_axle_forces(v, pa, f);
	in.v0_mps = v0;
	for (j = 0; j < v->naxles; j++)
		in.resp[j] = v->axle[j].response;
	bc_stop_shares(&in, f, v->naxles);
	in.grade = grade;
	in.surface_mu = mu;
	in.surface_p_max_pa = p_max;
	out->pressure_pa = pa;
	return stop_with(v, ld, &in, out);
}

/* One circuit failed (SPEC 4.13): the intact axle's pressure rises to its
 * lock limit on mu, at most to what the pedal limit gives; the failed axle
 * brakes with its spring brake, if any. The value is the mean deceleration
 * v0^2 / (2 s) over the whole stop. */
static enum bc_status partial_failure(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_std_test *t,
				      const struct bc_check_in *in, struct bc_check_result *out)
{
	enum bc_brake_state s = (int)t->a == BC_FRONT ? BC_STATE_FAIL_FRONT : BC_STATE_FAIL_REAR;
	int intact = -1, i;
	double p_max, v0 = BC_FMVSS105_PARTIAL_SPEED_MPS, sum = 0, pl, pai;
	enum bc_limited_by by;
	struct bc_state_forces sf;
	struct bc_stop_in si = { 0 };
	struct bc_vehicle tmp;
	enum bc_status st;

	st = bc_pressure_limit(v, BC_FMVSS105_PARTIAL_PEDAL_N, false, &p_max, &by);
	if (st == BC_OK)
		st = bc_state_forces(v, ld, s, 0, in->mu, p_max, &sf);
	if (st != BC_OK)
		return st;
	for (i = 0; i < v->naxles; i++) {
		sum += sf.force_n[i];
		si.resp[i] = sf.resp[i];
		/* the intact axle that sets the application: the first with force */
		if (!bc_state_axle_failed(v, s, i) && (intact < 0 || !(sf.force_n[intact] > 0)))
			intact = i;
	}
	si.v0_mps = v0;
	si.brake_force_n = sum;
	bc_stop_shares(&si, sf.force_n, v->naxles);
	si.grade = in->grade;
	if (!(sum > 0) || intact < 0)
		return BC_ENOSTOP;
	pl = bc_axle_pressure_for_force(&v->axle[intact], sf.force_n[intact]);
	pai = bc_application_for_axle_pressure(bc_vehicle_at_state(v, ld, s, &tmp), intact, pl);
	out->has_axles = true;
	out->p_max = p_max;
	out->locks_first = intact;
	out->capped = !sf.locked[intact] && !(pai < p_max * (1 - 1e-9));
	for (i = 0; i < v->naxles; i++) {
		bool failed = bc_state_axle_failed(v, s, i);

		out->axle_pressure_pa[i] = failed ? BC_NAN : bc_axle_pressure_for_force(&v->axle[i], sf.force_n[i]);
		out->by[i] = failed || !(sf.force_n[i] > 0) ? BC_LIM_NONE
			: pai < p_max * (1 - 1e-9) ? BC_LIM_LOCK : by;
	}
	out->pressure_pa = pai;
	st = stop_with(v, ld, &si, out);
	if (st != BC_OK)
		return st;
	/* a deceleration: the larger passes */
	out->value = v0 * v0 / (2 * out->value);
	out->limit = BC_FMVSS105_PARTIAL_DECEL_MPS2;
	out->margin = out->value / out->limit - 1;
	out->pass = out->value >= out->limit;
	return BC_OK;
}

double bc_fmvss121_limit_m(int tractor_axles, double gvwr_n, bool loaded)
{
	if (!loaded)
		return 235 * BC_FOOT_M;
	if ((tractor_axles == 3 && gvwr_n > 70000 * BC_LBF_N) || (tractor_axles >= 4 && gvwr_n > 85000 * BC_LBF_N))
		return 310 * BC_FOOT_M;
	return 250 * BC_FOOT_M;
}

/* FMVSS 121 S5.3.1 predicted: the tractor (with the control trailer, or
 * alone) at the supply pressure or its first lock on mu, whichever is
 * lower, its response times, rolling resistance but no aero (the drag of
 * the test combination is not the file's). */
static enum bc_status fmvss121_stop(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_std_test *t,
				    const struct bc_check_in *in, struct bc_check_result *out)
{
	struct bc_vehicle tv;
	struct bc_load tl;
	double us[2 * BC_MAX_UNITS], an[BC_MAX_AXLES], gvwr, p_max, pa, f[BC_MAX_AXLES];
	const struct bc_unit *u = &v->unit[0];
	struct bc_stop_in si = { 0 };
	struct bc_stop_out so;
	enum bc_limited_by by;
	enum bc_status st;
	int j;

	if (!bc_is_combination(v) || u->coupling != BC_COUPLING_FIFTH_WHEEL)
		return BC_EINVAL;
	/* the tractor's GVWR: its ground load in this (the GVWR) condition */
	bc_combination_static(v, ld, an, us, NULL);
	gvwr = us[0] + us[1];
	if ((int)t->a == 0) {
		struct bc_axle ax = v->axle[u->first + u->naxles - 1];

		/* unbraked: no gain, no push-out, no spring brake */
		ax.gain_m3 = 0;
		ax.pushout_pa = 0;
		ax.spring.present = false;
		ax.response = (struct bc_response){ 0, 0 };
		ax.chamber_volume_m3 = 0;
		/* loaded to GVWR above the kingpin (S6.1.10.4) */
		st = bc_with_towed_unit(v, ld, &ax, BC_FMVSS121_CONTROL_AXLE_M, gvwr - ld->unit_mass_kg[0] * BC_G0, BC_FMVSS121_CONTROL_AXLE_LOAD_N,
					u->coupling_h_m + BC_FMVSS121_CONTROL_CG_ABOVE_M, &tv, &tl);
	} else {
		st = bc_lead_unit_alone(v, ld, &tv, &tl);
	}
	if (st != BC_OK)
		return st;
	/* a sensing valve senses the test vehicle's loads */
	if (tv.valve.present && tv.valve.type == BC_VALVE_LOAD_SENSING)
		tv.valve.knee_pa = bc_valve_knee_at(&tv, &tl);
	st = bc_pressure_limit(&tv, 0, false, &p_max, &by);
	if (st == BC_OK)
		st = capped_pressure(&tv, &tl, in->mu, p_max, by, out, &pa);
	if (st != BC_OK)
		return st;
	bc_axle_forces(&tv, pa, f);
	si.v0_mps = in->speed_mps;
	for (j = 0; j < tv.naxles; j++) {
		si.brake_force_n += f[j];
		si.resp[j] = tv.axle[j].response;
	}
	bc_stop_shares(&si, f, tv.naxles);
	si.grade = in->grade;
	si.aero = false;
	si.rolling = true;
	out->pressure_pa = pa;
	st = bc_stop(&tv, &tl, &si, &so);
	if (st != BC_OK)
		return st;
	out->value = so.distance_m;
	out->z = so.z;
	/* the file's towed axles take no part: no pressure of theirs */
	for (j = u->naxles; j < v->naxles; j++) {
		out->axle_pressure_pa[j] = BC_NAN;
		out->by[j] = BC_LIM_NONE;
	}
	out->limit = bc_fmvss121_limit_m(u->naxles, gvwr, (int)t->a == 0);
	return BC_OK;
}

enum bc_status bc_std_eval(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_std_test *t,
			   const struct bc_check_in *in, struct bc_check_result *out)
{
	struct sweep a, b;
	struct bc_vehicle tmp;
	enum bc_status st;
	double pa;

	v = bc_vehicle_at_load(v, ld, &tmp); /* a sensing valve's knee at this load */
	out->first_failing_z = BC_NAN;
	out->z = out->pressure_pa = BC_NAN;
	out->has_axles = out->capped = false;
	switch (t->kind) {
	case BC_TEST_R13_M1_ORDER:
	case BC_TEST_R13_KLINE:
		st = sweep_rule(v, ld, t->kind == BC_TEST_R13_KLINE ? kline : m1_order, &a);
		if (st != BC_OK)
			return st;
		out->limit = 0;
		out->value = a.any ? a.worst : 0; /* a rule that never applies holds */
		out->first_failing_z = a.first_fail;
		out->pass = isnan(a.first_fail);
		out->margin = out->value;
		return BC_OK;
	case BC_TEST_R13_N1_ORDER:
		st = sweep_rule(v, ld, n1_order, &a);
		if (st == BC_OK)
			st = sweep_rule(v, ld, n1_corridor, &b);
		if (st != BC_OK)
			return st;
		/* either alternative holding is enough: report the better */
		if (!a.any)
			a.worst = 0;
		if (!b.any)
			b.worst = 0;
		out->limit = 0;
		out->pass = isnan(a.first_fail) || isnan(b.first_fail);
		if (isnan(a.first_fail) || (!isnan(b.first_fail) && a.worst >= b.worst)) {
			out->value = a.worst;
			out->first_failing_z = a.first_fail;
		} else {
			out->value = b.worst;
			out->first_failing_z = b.first_fail;
		}
		if (out->pass)
			out->first_failing_z = BC_NAN;
		out->margin = out->value;
		return BC_OK;
	case BC_TEST_STOP: {
		double vk = in->speed_mps / KMH, p_max;
		enum bc_limited_by by;

		if (!v->hyd.present)
			return BC_EINVAL;
		/* the pedal limit through the booster (or without it), and the
		 * line rating, cap the wheels-unlocked application */
		st = bc_pressure_limit(v, in->pedal_max_n, t->assist_off, &p_max, &by);
		if (st == BC_OK)
			st = capped_pressure(v, ld, in->mu, p_max, by, out, &pa);
		if (st != BC_OK)
			return st;
		st = stop_on_surface(v, ld, pa, in->mu, p_max, in->speed_mps, in->grade, out);
		if (st != BC_OK)
			return st;
		out->limit = t->a * vk + t->b * vk * vk;
		break;
	}
	case BC_TEST_TRIANGLE: {
		struct bc_req_result rr;
		struct bc_requirement r[BC_FMVSS105_NREQS];

		bc_fmvss105_requirements(&in->roles, r);
		st = bc_requirement_eval(v, &r[(int)t->a], &rr);
		if (st != BC_OK)
			return st;
		out->limit = r[(int)t->a].z;
		out->value = rr.achieved_z;
		out->margin = rr.margin;
		out->pass = rr.pass;
		out->z = rr.achieved_z;
		out->locks_first = rr.locks_first;
		return BC_OK;
	}
	case BC_TEST_PARTIAL:
		return partial_failure(v, ld, t, in, out);
	case BC_TEST_R13_TYPE1: {
		struct bc_th_opts o;

		if (!in->thermal)
			return BC_EINVAL;
		o = *in->thermal;
		o.ld = ld;
		st = bc_r13_type1(v, &o, in->category, in->max_speed_mps, in->hot_stop_mps, in->hot_pressure_pa, &out->type1);
		if (st != BC_OK)
			return st;
		out->limit = t->a * out->type1.cold.mfdd;
		out->value = out->type1.hot.mfdd;
		out->margin = out->value / out->limit - 1;
		out->pass = out->value >= out->limit;
		out->pressure_pa = out->type1.hot.pressure;
		return isfinite(out->value) && isfinite(out->limit) ? BC_OK : BC_ENOROOT;
	}
	case BC_TEST_FMVSS121:
		st = fmvss121_stop(v, ld, t, in, out);
		if (st != BC_OK)
			return st;
		break;
	case BC_TEST_MSHA: {
		double p_max;
		enum bc_limited_by by;

		st = bc_pressure_limit(v, 0, false, &p_max, &by);
		if (st == BC_OK)
			st = capped_pressure(v, ld, in->mu, p_max, by, out, &pa);
		if (st != BC_OK)
			return st;
		st = stop_on_surface(v, ld, pa, in->mu, p_max, in->speed_mps, in->grade, out);
		if (st != BC_OK)
			return st;
		out->limit = bc_msha_limit_m(ld->mass_kg, in->speed_mps);
		break;
	}
	}
	/* stopping distances: the limit is the longest allowed */
	out->margin = out->limit / out->value - 1;
	out->pass = out->value <= out->limit;
	return BC_OK;
}

/* ---- master-cylinder sizing for booster failure (SPEC 4.13) ---- */

enum bc_status bc_booster_failure_bore(const struct bc_vehicle *v, const struct bc_load *ld, double pedal_n, double mu,
				       double speed_mps, double *d_m, double *limit_m)
{
	struct bc_vehicle tmp, w;
	struct bc_application app;
	struct bc_check_result r;
	double vk = speed_mps / KMH, lo = 1e-3, hi = 0.2, p_lock, rating;
	enum bc_status st;
	int k;

	v = bc_vehicle_at_load(v, ld, &tmp);
	if (!v->hyd.present || !(pedal_n > 0) || !(mu > 0) || !(speed_mps > 0) || !(v->hyd.pedal_ratio > 0))
		return BC_EINVAL;
	/* FMVSS 135 S7.11: S <= 0.10 V + 0.0158 V^2 (m, km/h) */
	*limit_m = 0.10 * vk + 0.0158 * vk * vk;
	st = bc_unlocked_application(v, ld, mu, BC_INF, BC_LIM_NONE, &app);
	if (st != BC_OK)
		return st;
	p_lock = app.pa;
	rating = v->hyd.max_pressure_pa > 0 ? v->hyd.max_pressure_pa : BC_INF;
	w = *v;
	/* the smallest distance any bore gives: the wheels-unlocked limit */
	st = stop_at_pressure(&w, ld, fmin(p_lock, rating), speed_mps, 0, &r);
	if (st != BC_OK)
		return st;
	if (!(r.value <= *limit_m)) {
		*d_m = BC_NAN; /* no bore meets it: the brakes or the surface fall short */
		return BC_ENOROOT;
	}
	/* the distance grows with the bore (less pressure per pedal force):
	 * bisect on the bore for the limit, unboosted p = F i / A_mc */
	for (k = 0; k < 100 && hi - lo > 1e-12; k++) {
		double d = 0.5 * (lo + hi), p;

		w.hyd.mc_diameter_m = d;
		w.hyd.booster.present = false;
		if (bc_line_pressure(&w.hyd, pedal_n, &p) != BC_OK)
			return BC_EINVAL;
		p = fmin(p, fmin(p_lock, rating));
		st = stop_at_pressure(&w, ld, p, speed_mps, 0, &r);
		if (st == BC_OK && r.value <= *limit_m)
			lo = d;
		else if (st == BC_OK || st == BC_ENOSTOP)
			hi = d;
		else
			return st;
	}
	*d_m = lo;
	return BC_OK;
}
