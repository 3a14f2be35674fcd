/* simulate.c: time-domain stop with slip, EBD and ABS (4.9) */
#ifndef BC_SIMULATE_H
#define BC_SIMULATE_H

#include "bc_vehicle.h"
#include "bc_heavy.h"

enum bc_tyre_model { BC_TYRE_PACEJKA89 = 0, BC_TYRE_FIALA };
struct bc_tyre {
	enum bc_tyre_model model;
	double a[10];             /* Pacejka 89 a1..a10: Fz in kN, slip in %, force in N */
	double slip_stiffness_n;  /* Fiala C: N per unit slip */
	double mu_static, mu_sliding;  /* Fiala U0, U1 */
	double mu_ref;            /* the surface the data describe; --mu scales by mu/mu_ref */
};
/* The Surrey report's Appendix E3 tyre (passenger-car loads). */
void bc_tyre_default(struct bc_tyre *t);
/* Longitudinal force of one tyre (N, negative braking) at vertical load fz and
 * slip kappa (negative braking) on a surface of friction mu. */
double bc_tyre_force(const struct bc_tyre *t, double fz_n, double kappa, double mu);

/* A time profile: piecewise linear through (t_i, x_i); a repeated time is a step. */
#define BC_PROFILE_MAX 100000
struct bc_profile {
	const double *t, *x;
	size_t n;
};
double bc_profile_at(const struct bc_profile *p, double t);

/* EBD (the Surrey report's Q3): signal 100 (rear - front rim speed) / faster
 * rim speed; thresholds in that unit, rates in Pa/s. */
struct bc_ebd { double activate, rise, reduce, reduce_rate, rise_rate; };
/* ABS per axle: release below slip_release or above a rim deceleration
 * (m/s^2), hold once the slip recovers above slip_reapply or after
 * release_max_s, then reapply; off below min_speed. Rates in Pa/s. */
struct bc_abs {
	double slip_release, decel_release, slip_reapply, release_rate, reapply_rate;
	double release_max_s, hold_s, min_speed;
	double reapply_step;  /* reapply starts at this share of the pressure that locked */
};
enum bc_abs_phase { BC_ABS_APPLY = 0, BC_ABS_RELEASE, BC_ABS_HOLD };

struct bc_sim_in {
	const struct bc_vehicle *v;
	const struct bc_load *ld;
	struct bc_tyre tyre[BC_MAX_AXLES];
	int tyres[BC_MAX_AXLES];        /* tyres per axle */
	double inertia[BC_MAX_AXLES];   /* wheel inertia per axle, kg m^2 */
	double v0, v_final, t_end, dt, every;
	double mu, grade, relaxation_m;
	struct bc_profile input;     /* pedal force (N) or application pressure (Pa) */
	bool input_is_pressure;
	bool ebd, abs;
	struct bc_ebd ebd_params;
	struct bc_abs abs_params;
	double p_max;                /* application pressure cap (SPEC 4.13); <= 0 or inf: none */
	enum bc_brake_state failure; /* BC_STATE_SERVICE, or a failed circuit or axle: its axles brake
	                                with their spring brakes, or not at all */
	int gear;                    /* > 0: the driveline engaged in that gear (SPEC 4.17) */
};
/* The defaults of SPEC 4.9 (the seed's tyre, 1 ms, 10 ms rows, EBD -7/17/-35). */
void bc_sim_defaults(struct bc_sim_in *in);

struct bc_sim_row {
	double t, speed, distance, deceleration;
	double wheel_speed[BC_MAX_AXLES], slip[BC_MAX_AXLES], force[BC_MAX_AXLES], load[BC_MAX_AXLES];
	double torque[BC_MAX_AXLES], pressure[BC_MAX_AXLES];
	double temp_k[BC_MAX_AXLES];   /* one brake's bulk temperature (SPEC 4.16; NaN without the keys) */
	int ebd_flag;
};
typedef void (*bc_sim_row_fn)(void *ctx, const struct bc_sim_row *row);

struct bc_sim_out {
	double distance, time, speed_end, mfdd;
	bool stopped;
	double peak_slip[BC_MAX_AXLES];   /* largest |slip| above 2 m/s */
	bool locked[BC_MAX_AXLES];
	double lock_time[BC_MAX_AXLES];   /* NaN when never */
	double min_wheel_speed;        /* rad/s, the lowest over the run */
	long abs_cycles, ebd_steps, substeps, rows;
	double ebd_active_time;        /* NaN when EBD never acted */
	bool pressure_limited;         /* the demanded application pressure passed p_max */
	double valve_switch_time;      /* inertia valve: when the lagged deceleration reached cut_in (NaN: never) */
	double valve_switch_pressure;  /* ... and the application pressure then, its knee */
	double energy_kinetic_lost, energy_brake, energy_slip, energy_aero, energy_rolling, energy_grade;
	double energy_driveline;
	bool thermal;                  /* every braked axle has the thermal keys (SPEC 4.16) ... */
	double temperature_end[BC_MAX_AXLES]; /* ... and each axle's brake temperature at the end */
};
/* Run until v <= v_final or t_end; on_row gets a row every `every` seconds
 * and the last state. BC_EINVAL on bad input, BC_ENOSTOP when the integrator
 * gives up. */
enum bc_status bc_simulate(const struct bc_sim_in *in, bc_sim_row_fn on_row, void *row_ctx, struct bc_sim_out *out);

#endif
