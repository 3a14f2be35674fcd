/* thermal.c: brake temperatures, fade and the surface estimate (SPEC 4.16).
 * One brake stands for its axle's (they are alike and share its force); its
 * rotor is one body at one bulk temperature, heated by gamma (1 - s) F v / n
 * and cooled by h A (T - T_amb) and eps sigma A (T^4 - T_amb^4). */
#ifndef BC_THERMAL_H
#define BC_THERMAL_H

#include "bc_distribution.h"
#include "bc_ode.h"
#include "bc_vehicle.h"

#define BC_SIGMA_SB 5.670374419e-8 /* W/(m^2 K^4), Stefan-Boltzmann (CODATA 2018, exact) */
#define BC_BTU_J 1055.05585262     /* International Table BTU */
#define BC_AIR_K 0.0263            /* W/(m K), air at 300 K (Incropera & DeWitt, Table A.4) */
#define BC_AIR_NU 15.89e-6         /* m^2/s, the same */
#define BC_CELSIUS_K 273.15

/* gamma = 1 / (1 + sqrt((rho c k)_pad / (rho c k)_rotor)) (Limpert); NaN
 * unless the rotor's density and conductivity and the whole pad are given. */
double bc_thermal_gamma_pad(const struct bc_thermal *th);
/* h A at a vehicle speed: the given hA or h area, or the turbulent
 * solid-rotor correlation h = max(h_still, 0.04 (k_air / D) Re^0.8), Re =
 * v D / nu_air, on the convection area; 0 without convection. */
double bc_thermal_ha(const struct bc_thermal *th, double speed_mps);
/* The fade table's value at bulk temperature T: linear between rows, held at
 * the end rows (1 without a table). */
double bc_fade_value(const struct bc_thermal *th, double temp_k);
/* The brake's gain factor at T: the table's factor, or for a lining-friction
 * table C*(mu(T)) / C*(mu_0) by the brake's own formula (disc mu / mu_0,
 * drum shoes by 3-16, S-cam eq 1-10 with U_e = mu). BC_EINVAL where a shoe
 * self-locks at that friction or the brake has no friction to scale. */
enum bc_status bc_fade_factor(const struct bc_axle *ax, const struct bc_thermal *th, double temp_k, double *factor);
/* Every braked axle (count > 0) has a thermal model with its rotor's mass
 * and specific heat. */
bool bc_vehicle_has_thermal(const struct bc_vehicle *v);
/* Repeated stops with instant heating dT and beta = hA t_c / (m c): T_n -
 * T_amb after application n from a rise r0 at the first (SPEC 4.16). */
double bc_thermal_series(double r0, double dT, double beta, int n);

/* ---- a run: applications, cruising and descents on one state ---- */
enum bc_th_ctrl { BC_TH_DECEL = 0, BC_TH_FORCE, BC_TH_PRESSURE };

struct bc_th_opts {
	const struct bc_load *ld;
	double ambient_k;
	double initial_k[BC_MAX_AXLES];
	double slip;                 /* the tyre's share, [0, 1) */
	bool fade, aero, rolling;
	double grade;                /* tan(theta), + uphill */
	int gear;                    /* > 0: the driveline engaged (SPEC 4.17) */
	double p_max_pa;             /* SPEC 4.13's limit (inf: none) */
	struct bc_response resp[BC_MAX_AXLES];
	double every_s;              /* rows at rows_from + k every_s (0: none) */
	double rows_from;            /* the first onset (0 for a single stop or a descent) */
	/* `stop`'s forces (SPEC 4.16): with fixed_shares a force control puts
	 * share[j] of it on axle j (its response ramp on top), not the curve's
	 * split at a pressure */
	bool fixed_shares;
	double share[BC_MAX_AXLES];
	double rtol;                 /* 0: 1e-10 */
};

struct bc_th_row {
	double t, speed, distance, brake_force;
	double temp_k[BC_MAX_AXLES];
};
typedef void (*bc_th_row_fn)(void *ctx, const struct bc_th_row *r);

/* The state vector: speed, distance, the run's energies, then per axle its
 * bulk temperature, brake work (the axle), and one brake's heat, convected
 * and radiated heat. */
enum { BC_TH_V = 0, BC_TH_S, BC_TH_E_ROLL, BC_TH_E_DRAG, BC_TH_E_DRIVE, BC_TH_E_RET, BC_TH_E_POT, BC_TH_NFIX };
#define BC_TH_T(n, j) (BC_TH_NFIX + (j))
#define BC_TH_W(n, j) (BC_TH_NFIX + (n) + (j))
#define BC_TH_Q(n, j) (BC_TH_NFIX + 2 * (n) + (j))
#define BC_TH_C(n, j) (BC_TH_NFIX + 3 * (n) + (j))
#define BC_TH_R(n, j) (BC_TH_NFIX + 4 * (n) + (j))

enum bc_th_phase { BC_TH_IDLE = 0, BC_TH_APPLY, BC_TH_CRUISE, BC_TH_DESCENT };

/* Samples of each axle's F v at step ends (the surface estimate's flux). */
#define BC_TH_REC_MAX 2048
struct bc_th_rec {
	size_t n;
	double t[BC_TH_REC_MAX];
	double fv[BC_MAX_AXLES][BC_TH_REC_MAX];
};

struct bc_th_run {
	const struct bc_vehicle *v;
	struct bc_th_opts o;
	int n;                        /* axles */
	double mass_eff_kg, weight_n, sin_th, cos_th;
	int nbreak;                   /* the installed curve's breaks ... */
	double p_break[BC_CURVE_MAX]; /* ... and each axle's unfaded force there */
	double f_break[BC_CURVE_MAX][BC_MAX_AXLES];
	/* the state */
	double t;
	double x[BC_ODE_MAX];
	double temp_max_k[BC_MAX_AXLES];
	double h;                     /* the step the error control chose last */
	double t_step;                /* the present step's start */
	double t_row;                 /* the next row's time, rows_from + k_row every_s */
	double k_row;
	double t_last_row;            /* the last row's (rows_out: one was emitted) */
	bool rows_out;
	long rows_left;               /* > 0: rows still wanted; at 0 no step ends on a row time (0 at init: no cap) */
	bool rows_capped;
	bc_th_row_fn on_row;
	void *row_ctx;
	struct bc_th_rec *rec;        /* NULL: no samples */
	double h_max;                 /* 0: none */
	/* the present phase */
	enum bc_th_phase phase;
	enum bc_th_ctrl ctrl;
	double ctrl_value;            /* m/s^2, N or Pa */
	double onset;
	double speed_const;           /* cruising or descent speed */
	double need_n;                /* a descent's brake force */
	double retarder_n;            /* a descent's retarder force */
	bool limited;                 /* the application pressure was held at p_max */
	bool fade_error;              /* a shoe self-locked at a table's friction */
	bool stiff;                   /* a step could not meet the tolerance (BC_ENOROOT) */
};

/* The options a run starts from: load ld, the vehicle's ambient temperature
 * and every brake at it, each axle's file response, fade, drag and rolling
 * on, no grade, slip, gear, limit or rows. */
void bc_th_opts_default(struct bc_th_opts *o, const struct bc_vehicle *v, const struct bc_load *ld);
/* Start a run at t = 0, at rest with the initial temperatures. BC_EINVAL
 * for a bad option (slip, an initial temperature <= 0). */
enum bc_status bc_th_init(struct bc_th_run *r, const struct bc_vehicle *v, const struct bc_th_opts *o);

/* One application from the present state's speed (set to v1 at its onset,
 * the present time) to v2 with the given control; the results. */
struct bc_th_app_out {
	double start_time, duration, distance, mean_decel;
	double pressure;              /* the application pressure at the onset */
	double temp_start_k[BC_MAX_AXLES], temp_end_k[BC_MAX_AXLES], gain_factor_start[BC_MAX_AXLES];
	double force_full_n[BC_MAX_AXLES]; /* each axle's force at the onset at full application */
	bool limited;                 /* the pressure reached p_max */
	double s_at_vb, s_at_ve;      /* distance at 0.8 v1 and 0.1 v1 (mfdd) */
	double mfdd;                  /* (vb^2 - ve^2) / (2 (s_e - s_b)); NaN when v2 > 0.1 v1 */
	double fail_time, fail_speed; /* BC_ENOSTOP: where the brakes stopped slowing the vehicle */
	bool unreachable;             /* BC_ENOSTOP: no retarding force at v2 (fail_speed), even unfaded */
};
enum bc_status bc_th_apply(struct bc_th_run *r, double v1, double v2, enum bc_th_ctrl ctrl, double value,
			   struct bc_th_app_out *out);
/* Cruise at a constant speed until time t_until: the brakes only cool. */
enum bc_status bc_th_cruise(struct bc_th_run *r, double speed_mps, double t_until);
/* A descent at constant speed (grade < 0 from the options) for a time: the
 * need W sin|theta| - rolling - drag - driveline, the retarder's
 * min(F_ret, need), the brakes the rest split by the installed curve with
 * faded gains. BC_ENOSTOP when the brakes can no longer hold the speed at
 * p_max (*fail_time where). */
struct bc_th_descent_out {
	double need_n, brake_force_n, retarder_n, pressure;
	bool retarder_holds;
	double fail_time;
};
enum bc_status bc_th_descent(struct bc_th_run *r, double speed_mps, double duration_s, double retarder_max_n,
			     struct bc_th_descent_out *out);
/* Emit the present state as a row (the run's end) unless the last row was
 * at this time. */
void bc_th_emit_row(struct bc_th_run *r);

/* The surface estimate of one application's samples (SPEC 4.16, Duhamel on
 * a semi-infinite rotor): the peak of T_i + gamma / sqrt(pi rho c k) int_0^t
 * q(u) / sqrt(t - u) du, q = (1 - s) F v / (n A_swept) linear between
 * samples, and its time from the first sample. */
struct bc_th_surface {
	double heat_flux_initial, peak_k, peak_time, penetration_depth, heated_depth;
	int semi_infinite_valid;      /* 1, 0, or -1 unknown (no thickness) */
};
enum bc_status bc_th_surface(const struct bc_vehicle *v, int axle, const struct bc_th_rec *rec, double temp_start_k,
			     double slip, double duration, double force_full_n, double v1, struct bc_th_surface *out);

/* ---- ECE R13 Type-I (SPEC 4.16) ---- */
/* The preset row of a category: the speed cap v1 <= cap (v1 = min(0.8
 * vmax, cap)), the interval, the count, and whether the row is verified in
 * the official text (R13 Annex 4 1.5.1.1 [V]; M1 is R13-H's own Type-I,
 * [U]: a preset only). BC_EINVAL for no category. */
#define BC_R13_TYPE1_DECEL 3.0 /* m/s^2, the first application, its pressure held */
enum bc_status bc_r13_type1_row(int category, double *cap_mps, double *interval_s, int *n, bool *verified);
/* The Type-I run from the options' state (laden load, temperatures) and its
 * hot stop from hot_v at hot_pa (NaN: the Type-I pressure), with the same
 * stop from the initial temperatures (its cold twin, the Type-0 figure the
 * model predicts at that control). */
struct bc_r13_type1_out {
	double v1, v2, interval_s, pressure;
	int n;
	struct bc_th_app_out last, hot, cold;
};
enum bc_status bc_r13_type1(const struct bc_vehicle *v, const struct bc_th_opts *o, int category, double vmax_mps,
			    double hot_v, double hot_pa, struct bc_r13_type1_out *out);

#endif
