/* Performance triangles and the NLopt valve fit against a dense brute-force grid. */
#include <math.h>
#include <string.h>

#include "bc_test.h"
#include "vehicle_load.h"

#define FT 0.3048

/* FMVSS 105 as Gillespie summarises it (SPEC 4.4); loads 0 = gvwr, 1 = lightly. */
static const struct bc_requirement fmvss[4] = {
	{ "dry-gvwr", 0, 0.81, 19 * FT / BC_G0 },
	{ "dry-lightly-loaded", 1, 0.81, 20 * FT / BC_G0 },
	{ "wet-gvwr", 0, 0.30, 8 * FT / BC_G0 },
	{ "wet-lightly-loaded", 1, 0.30, 8 * FT / BC_G0 },
};

static void load(const char *path, const char *set, struct bc_vehicle_doc *d)
{
	struct bc_err e;
	const char *sets[1] = { set };

	ck_assert_msg(bc_vehicle_load_file(path, sets, set ? 1 : 0, d, &e) == 0, "%s", e.msg);
}

/* Best smallest margin over a (n+1)^2 grid of knee in [0, pmax], slope in [0, 1]. */
static double grid_best(const struct bc_vehicle *v0, const struct bc_requirement *r, size_t nr, double pmax,
			int n, bool front_first)
{
	struct bc_vehicle v = *v0;
	double best = -BC_INF;

	v.valve.present = true;
	for (int i = 0; i <= n; i++)
		for (int j = 0; j <= n; j++) {
			double m;

			v.valve.knee_pa = pmax * i / n;
			v.valve.slope = (double)j / n;
			if (front_first && bc_front_first_violation(&v, r, nr) > 0)
				continue;
			m = bc_requirements_min_margin(&v, r, nr, NULL);
			if (m > best)
				best = m;
		}
	return best;
}

static double pmax_of(const struct bc_vehicle *v0)
{
	struct bc_vehicle v = *v0;
	double p = 0;

	v.valve.present = false;
	for (size_t i = 0; i < v.nloads; i++)
		p = fmax(p, bc_pressure_both_locked(&v, &v.loads[i]));
	return p;
}

static void optimum_vs_grid(const struct bc_vehicle *v, const struct bc_requirement *r, size_t nr,
			    bool front_first, struct bc_opt_out *oo)
{
	struct bc_opt_in in = { r, nr, pmax_of(v), front_first, false, 0, 0 };
	double g;

	ck_assert_int_eq(bc_opt_valve(v, &in, oo), BC_OK);
	g = grid_best(v, r, nr, in.pressure_max_pa, 400, front_first);
	ck_assert_msg(oo->objective >= g - 1e-4, "optimizer %.6f < grid %.6f - 1e-4", oo->objective, g);
	/* the reported optimum is what the valve really gives */
	{
		struct bc_vehicle w = *v;

		w.valve.present = true;
		w.valve.knee_pa = oo->knee_pa;
		w.valve.slope = oo->slope;
		ck_assert_double_eq_tol(bc_requirements_min_margin(&w, r, nr, NULL), oo->objective, 1e-12);
	}
}

START_TEST(seed_car_grid)
{
	/* Gillespie's car (seeds/000) with the file's assumed lightly loaded
	 * condition: without a valve the dry lightly loaded case fails. */
	struct bc_vehicle_doc d;
	struct bc_opt_out oo;
	struct bc_vehicle straight;

	load("vehicles/gillespie-car.yaml", NULL, &d);
	straight = d.v;
	straight.valve.present = false;
	ck_assert(bc_requirements_min_margin(&straight, fmvss, 4, NULL) < 0);
	/* the seed's own 290/0.3 valve passes */
	ck_assert(bc_requirements_min_margin(&d.v, fmvss, 4, NULL) > 0);
	optimum_vs_grid(&d.v, fmvss, 4, false, &oo);
	ck_assert(oo.objective > bc_requirements_min_margin(&d.v, fmvss, 4, NULL));
	optimum_vs_grid(&d.v, fmvss, 4, true, &oo);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(valve_essential_grid)
{
	/* Constructed: a light truck whose load moves far aft when laden (45 %
	 * front laden, 60 % empty, high CG laden). Without a valve the rear of
	 * the empty truck locks early; a valve passes. */
	struct bc_vehicle_doc d;
	struct bc_opt_out oo;
	struct bc_vehicle straight;
	static const char yaml[] =
		"brakecalc: 1\nwheelbase: 3.3 m\ntire_radius: 0.36 m\n"
		"loads:\n  gvwr: { mass: 3000 kg, front_fraction: 0.45, cg_height: 0.75 m }\n"
		"  lightly_loaded: { mass: 2000 kg, front_fraction: 0.60, cg_height: 0.65 m }\n"
		"brakes:\n  front: { gain: 30 in*lbf/psi }\n  rear: { gain: 20 in*lbf/psi }\n";
	struct bc_err e;

	ck_assert_msg(bc_vehicle_load_buffer(yaml, strlen(yaml), "t", NULL, 0, &d, &e) == 0, "%s", e.msg);
	straight = d.v;
	ck_assert(bc_requirements_min_margin(&straight, fmvss, 4, NULL) < 0);
	optimum_vs_grid(&d.v, fmvss, 4, false, &oo);
	ck_assert_msg(oo.objective > 0, "objective %.4f", oo.objective);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(no_valve_passes_grid)
{
	/* Constructed: near-ideal braking asked of two loads whose ideal
	 * distributions differ: z = 0.78 on mu 0.81 for both, while the laden CG
	 * sits far aft. No valve can pass; the optimizer must find the best
	 * compromise, and freeing the gain ratio cannot make it worse. */
	static const struct bc_requirement hard[3] = {
		{ "dry-gvwr", 0, 0.81, 0.78 }, { "dry-lightly-loaded", 1, 0.81, 0.78 }, { "wet-gvwr", 0, 0.3, 0.2486 },
	};
	struct bc_vehicle_doc d;
	struct bc_opt_out oo, og;
	static const char yaml[] =
		"brakecalc: 1\nwheelbase: 3.0 m\ntire_radius: 0.33 m\n"
		"loads:\n  gvwr: { mass: 2600 kg, front_fraction: 0.42, cg_height: 0.80 m }\n"
		"  lightly_loaded: { mass: 1700 kg, front_fraction: 0.64, cg_height: 0.60 m }\n"
		"brakes:\n  front: { gain: 25 in*lbf/psi }\n  rear: { gain: 15 in*lbf/psi }\n";
	struct bc_err e;

	ck_assert_msg(bc_vehicle_load_buffer(yaml, strlen(yaml), "t", NULL, 0, &d, &e) == 0, "%s", e.msg);
	optimum_vs_grid(&d.v, hard, 3, false, &oo);
	ck_assert_msg(oo.objective < 0, "objective %.4f", oo.objective);
	{
		struct bc_opt_in in = { hard, 3, pmax_of(&d.v), false, true, 0.3, 1.5 };

		ck_assert_int_eq(bc_opt_valve(&d.v, &in, &og), BC_OK);
		ck_assert(og.objective >= oo.objective - 1e-9);
		ck_assert(og.gain_ratio >= 0.3 && og.gain_ratio <= 1.5);
	}
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(requirement_eval)
{
	/* A requirement on mu is met up to z = efficiency x mu; the margin is
	 * achieved / required - 1. 8 ft/s^2 is z = 0.2486 (SPEC 4.4). */
	struct bc_vehicle_doc d;
	struct bc_req_result rr;
	struct bc_mu_point p;

	ck_assert_double_eq_tol(fmvss[2].z, 0.2486, 0.00005);
	load("vehicles/gillespie-car.yaml", NULL, &d);
	ck_assert_int_eq(bc_requirement_eval(&d.v, &fmvss[0], &rr), BC_OK);
	bc_efficiency_at_mu(&d.v, &d.v.loads[0], 0.81, &p);
	ck_assert_double_eq_tol(rr.achieved_z, p.z_max, 1e-15);
	ck_assert_double_eq_tol(rr.margin, p.z_max / fmvss[0].z - 1, 1e-15);
	ck_assert(rr.pass);
	ck_assert(rr.achieved_z <= 0.81);
	bc_vehicle_doc_release(&d);
}
END_TEST

START_TEST(repeatable)
{
	struct bc_vehicle_doc d;
	struct bc_opt_out a, b;
	struct bc_opt_in in;

	load("vehicles/gillespie-car.yaml", NULL, &d);
	in = (struct bc_opt_in){ fmvss, 4, pmax_of(&d.v), false, false, 0, 0 };
	ck_assert_int_eq(bc_opt_valve(&d.v, &in, &a), BC_OK);
	ck_assert_int_eq(bc_opt_valve(&d.v, &in, &b), BC_OK);
	ck_assert(a.knee_pa >= b.knee_pa && a.knee_pa <= b.knee_pa);
	ck_assert(a.slope >= b.slope && a.slope <= b.slope);
	ck_assert_int_eq((int)a.evaluations, (int)b.evaluations);
	in.pressure_max_pa = 0;
	ck_assert_int_eq(bc_opt_valve(&d.v, &in, &a), BC_EINVAL);
	bc_vehicle_doc_release(&d);
}
END_TEST

Suite *proportion_suite(void);
Suite *proportion_suite(void)
{
	Suite *s = suite_create("proportion");
	TCase *t = tcase_create("proportion");

	tcase_set_timeout(t, 60);
	tcase_add_test(t, requirement_eval);
	tcase_add_test(t, seed_car_grid);
	tcase_add_test(t, valve_essential_grid);
	tcase_add_test(t, no_valve_passes_grid);
	tcase_add_test(t, repeatable);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(proportion_suite)
