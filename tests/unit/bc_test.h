/* Shared helpers for the Check unit tests. */
#ifndef BC_TEST_H
#define BC_TEST_H

#include <check.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bc_core.h"

/* Run one suite; the process exit status is the failure count (0 = pass). */
#define BC_TEST_MAIN(make_suite)                                                \
	int main(void)                                                          \
	{                                                                       \
		SRunner *sr = srunner_create(make_suite());                     \
		int failed;                                                     \
		srunner_run_all(sr, CK_NORMAL);                                 \
		failed = srunner_ntests_failed(sr);                             \
		srunner_free(sr);                                               \
		return failed ? EXIT_FAILURE : EXIT_SUCCESS;                    \
	}

/* Relative tolerance comparison with an absolute floor. */
#define ck_assert_rel(x, y, rel)                                                \
	ck_assert_double_eq_tol((x), (y), (rel) * (fabs((double)(y)) > 1e-300 ? fabs((double)(y)) : 1.0))

/* A 64-bit LCG's next value in [0, 1). */
static inline double bc_test_urand(uint64_t *rng)
{
	*rng = *rng * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(*rng >> 11) / 9007199254740992.0;
}

/* A random vehicle of 2 to 5 axles: the first one or two on the first
 * support; shares and c_j random (c_j summing to 0 on a group), gains,
 * push-outs and tyres random; a load with its CG between the supports. */
static inline void bc_test_random_vehicle(struct bc_vehicle *v, struct bc_load *ld, uint64_t *rng)
{
	int n = 2 + (int)(bc_test_urand(rng) * 4), n1 = n > 2 && bc_test_urand(rng) < 0.3 ? 2 : 1, j, s;
	double x = 0;

	memset(v, 0, sizeof *v);
	memset(ld, 0, sizeof *ld);
	v->naxles = n;
	for (j = 0; j < n; j++) {
		struct bc_axle *a = &v->axle[j];

		a->count = 2;
		a->type = BC_BRAKE_GAIN;
		a->gain_m3 = (0.5 + bc_test_urand(rng)) * 1e-3;
		a->brake_factor = BC_NAN;
		a->tire_radius_m = 0.3 + 0.3 * bc_test_urand(rng);
		a->pushout_pa = bc_test_urand(rng) < 0.5 ? 0 : 50e3 * bc_test_urand(rng);
		a->support = a->circuit = j < n1 ? 0 : 1;
		a->valved = a->support == 1;
		x += j == 0 ? 0 : j == n1 ? 2.5 + 3 * bc_test_urand(rng) : 1.0 + 0.5 * bc_test_urand(rng);
		a->position_m = x;
	}
	for (s = 0; s < 2; s++) {
		int first = s == 0 ? 0 : n1, m = s == 0 ? n1 : n - n1;
		double ssum = 0, csum = 0;

		for (j = first; j < first + m; j++) {
			v->axle[j].share = m == 1 ? 1 : 0.5 + bc_test_urand(rng);
			v->axle[j].transfer_c = m == 1 ? 0 : 0.4 * bc_test_urand(rng) - 0.2;
			ssum += v->axle[j].share;
			csum += v->axle[j].transfer_c;
		}
		for (j = first; j < first + m; j++) {
			v->axle[j].share /= ssum;
			v->axle[j].transfer_c -= csum / m;
		}
	}
	ck_assert_int_eq(bc_supports_resolve(v), BC_OK);
	v->rotating_mass_factor = 1;
	ld->name = "r";
	ld->mass_kg = (5e3 + 3e4 * bc_test_urand(rng)) / BC_G0 * 10;
	ld->h_m = 0.5 + 1.0 * bc_test_urand(rng);
	ld->static_n[0] = bc_load_weight(ld) * (0.3 + 0.4 * bc_test_urand(rng));
	ck_assert_int_eq(bc_load_resolve(ld, v->wheelbase_m), BC_OK);
	v->loads = ld;
	v->nloads = 1;
}

/* A plain car: W = 10 kN, Wfs = 6 kN, L = 2.5 m, h = 0.5 m (b = 1.5 m), two
 * gain brakes per axle of gf and gr (N*m/Pa), tyres of 0.3 m. */
static inline void bc_test_car(struct bc_vehicle *v, struct bc_load *ld, double gf, double gr)
{
	memset(v, 0, sizeof *v);
	memset(ld, 0, sizeof *ld);
	ld->name = "l";
	ld->mass_kg = 10000 / BC_G0;
	ld->static_n[0] = 6000;
	ld->h_m = 0.5;
	v->wheelbase_m = 2.5;
	bc_two_axle_layout(v);
	v->rotating_mass_factor = 1;
	ck_assert_int_eq(bc_load_resolve(ld, 2.5), BC_OK);
	v->loads = ld;
	v->nloads = 1;
	for (int i = 0; i < BC_MAX_AXLES; i++) {
		v->axle[i].count = 2;
		v->axle[i].type = BC_BRAKE_GAIN;
		v->axle[i].gain_m3 = i == 0 ? gf : gr;
		v->axle[i].tire_radius_m = 0.3;
		v->axle[i].brake_factor = BC_NAN;
	}
}

/* Two lone axles L apart, no brakes: the vehicle the support-level
 * functions (ideal, lockup lines) need beside a load. */
static inline const struct bc_vehicle *bc_test_lone(double L)
{
	static struct bc_vehicle v;

	memset(&v, 0, sizeof v);
	v.wheelbase_m = L;
	bc_two_axle_layout(&v);
	return &v;
}

#define LBF 4.4482216152605 /* N, 0.45359237 kg * g0 */
#define INCH 0.0254         /* m */
#define PSI (LBF / (INCH * INCH))
#define FOOT 0.3048

#endif
