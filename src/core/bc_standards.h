/* standards.c: regulation checks as tables (SPEC 4.10) */
#ifndef BC_STANDARDS_H
#define BC_STANDARDS_H

#include "bc_vehicle.h"
#include "bc_limits.h"
#include "bc_proportion.h"
#include "bc_thermal.h"

enum bc_test_kind {
	BC_TEST_R13_M1_ORDER, /* front adhesion curve above the rear, 0.15..0.8 */
	BC_TEST_R13_KLINE,    /* z >= 0.10 + 0.85 (k - 0.20) for 0.2 <= k <= 0.8 */
	BC_TEST_R13_N1_ORDER, /* front above rear 0.15..0.5, or the N1 corridor */
	BC_TEST_STOP,         /* stopping distance a V + b V^2 at a pedal-force limit */
	BC_TEST_TRIANGLE,     /* a performance triangle (a = index of the requirement) */
	BC_TEST_MSHA,         /* Table M-1 distance at speed and grade */
	BC_TEST_PARTIAL,      /* one circuit failed (a = the failed axle): mean deceleration at a pedal limit */
	BC_TEST_FMVSS121,     /* truck tractor stop at supply pressure, wheels unlocked: a = 0 loaded with the
			       * control trailer, 1 lightly loaded (the tractor alone) */
	BC_TEST_R13_TYPE1     /* ECE R13 Type-I fade: the hot stop's MFDD >= a x its cold twin's (SPEC 4.16) */
};
struct bc_std_test {
	const char *name, *clause;
	enum bc_test_kind kind;
	enum bc_load_role role;  /* the load it runs at; NONE: every load */
	double a, b;             /* stop limits: S = a V + b V^2 (km/h, m) */
	bool assist_off;         /* booster output = input */
};
struct bc_standard {
	const char *name, *title, *source;
	const struct bc_std_test *tests;
	size_t ntests;
	double max_gvwr_kg;      /* applies at or below this GVWR (inf: any) */
	bool needs_roles, needs_hydraulics, needs_speed;
	double default_speed_mps, default_mu;
	bool tractor;            /* judges a truck tractor (a combination's fifth-wheel lead unit) alone */
};
/* Every built-in standard. */
const struct bc_standard *bc_standards(size_t *n);

struct bc_check_in {
	double speed_mps, mu, grade, pedal_max_n;
	struct bc_roles roles;   /* when the standard needs them */
	/* Type-I (SPEC 4.16): the category, the maximum speed, the hot stop's
	 * speed and pressure (NaN: the Type-I pressure), the pressure limit and
	 * the thermal run's options (ambient, initial temperatures, responses) */
	int category;
	double max_speed_mps, hot_stop_mps, hot_pressure_pa;
	const struct bc_th_opts *thermal;
};
struct bc_check_result {
	double limit, value, margin;  /* margin >= 0 passes */
	bool pass;
	double first_failing_z;       /* adhesion rules; NaN when it holds */
	double z, pressure_pa;        /* of the predicted stop or triangle */
	int locks_first;
	/* stops: what reached each brake (SPEC 4.13) */
	bool has_axles;
	bool capped;                  /* the limit, not a lock, set the application */
	double p_max;                 /* inf: no limit */
	double axle_pressure_pa[BC_MAX_AXLES];
	enum bc_limited_by by[BC_MAX_AXLES];
	struct bc_r13_type1_out type1;  /* BC_TEST_R13_TYPE1's run */
};
/* FMVSS 105 partial failure: S5.1.2.1 (60 mph), pedal force at most 150 lb
 * (S6.13), and Gillespie's 8.5 ft/s^2 mean deceleration. */
#define BC_FMVSS105_PARTIAL_PEDAL_N (150 * BC_LBF_N)
#define BC_FMVSS105_PARTIAL_SPEED_MPS (60 * BC_MILE_M / 3600)
#define BC_FMVSS105_PARTIAL_DECEL_MPS2 (8.5 * BC_FOOT_M)
enum bc_status bc_std_eval(const struct bc_vehicle *v, const struct bc_load *ld, const struct bc_std_test *t,
			   const struct bc_check_in *in, struct bc_check_result *out);
/* Largest master-cylinder bore with which the pedal force, unboosted (the
 * booster inoperative: F x pedal_ratio / A_mc), still stops within FMVSS 135
 * S7.11's S <= 0.10 V + 0.0158 V^2 from speed_mps on mu (the file's response,
 * wheels unlocked, the rating). *limit_m is that limit. BC_ENOROOT (d NaN)
 * when no bore does. */
enum bc_status bc_booster_failure_bore(const struct bc_vehicle *v, const struct bc_load *ld, double pedal_n, double mu,
				       double speed_mps, double *d_m, double *limit_m);
/* Utilised adhesion f_i = T_i/N_i of each axle at z along the installed curve. */
struct bc_adh {
	double z, f[BC_MAX_AXLES];
	int naxles;
	unsigned char support[BC_MAX_AXLES];
};
enum bc_status bc_adhesion_at(const struct bc_vehicle *v, const struct bc_load *ld, double z, struct bc_adh *a);
/* FMVSS 121 (49 CFR 571.121): S6.1.10's control trailer (an unbraked
 * single-axle flatbed semitrailer, kingpin to axle 258 +/- 6 in, the axle
 * loaded to 4,500 lb, the ballast's CG less than 24 in above the top of the
 * fifth wheel: taken at 24 in), and Table II's truck-tractor limits from
 * 60 mph (S5.3.1.1): 250 ft loaded (column 3), 310 ft loaded for three-axle
 * tractors above 70,000 lb GVWR and four or more axles above 85,000 lb
 * (column 4), 235 ft lightly loaded (column 6). */
#define BC_FMVSS121_CONTROL_AXLE_M (258 * BC_INCH_M)
#define BC_FMVSS121_CONTROL_AXLE_LOAD_N (4500 * BC_LBF_N)
#define BC_FMVSS121_CONTROL_CG_ABOVE_M (24 * BC_INCH_M)
#define BC_FMVSS121_SPEED_MPS (60 * BC_MILE_M / 3600)
double bc_fmvss121_limit_m(int tractor_axles, double gvwr_n, bool loaded);
/* MSHA Table M-1: system response time by gross weight, and the distance limit. */
double bc_msha_response_s(double mass_kg);
double bc_msha_limit_m(double mass_kg, double v_mps);

#endif
