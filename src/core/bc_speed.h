/* speed.c: the loads and friction at a speed (SPEC 4.17): downforce on each
 * support, the drag's moment, the tyre friction factor. */
#ifndef BC_SPEED_H
#define BC_SPEED_H

#include "bc_vehicle.h"

struct bc_speed_terms {
	double speed_mps;
	double lift_n[BC_NSUPPORTS];     /* F_L on each support (F_Lf, F_Lr) */
	double lift_axle_n[BC_MAX_AXLES]; /* each axle's: its share of its support's */
	double lift_total_n;             /* F_L */
	double drag_n;                   /* F_D = C v^2 */
	double drag_height_m;            /* h_D: the given one, else the CG height */
	double moment_n;                 /* F_D (h - h_D) / l_s, moved onto the first support */
	double friction_factor;          /* f_v(v) */
};

/* f_v(v): the table linear between rows and constant beyond, or 1 + slope v
 * (never below 0), else 1. */
double bc_friction_speed_factor(const struct bc_vehicle *v, double speed_mps);
/* True when the vehicle has downforce or a drag height of its own: a load
 * at a speed differs from the load at rest by more than the friction. */
bool bc_aero_moves_loads(const struct bc_vehicle *v);
/* The load ld at speed v (SPEC 4.17): out is ld with the support loads
 * W_1s + F_L1 + F_D (h - h_D)/l_s and W_2s + F_L2 - F_D (h - h_D)/l_s,
 * lift_n = F_L, a and b from them (the second support lifts off at z = a/h
 * as at rest); the mass is unchanged, so z = X / W. Every distribution
 * function then gives its result at that speed; the friction factor is the
 * caller's to apply (mu f_v). At v = 0, or without aero terms, out is ld.
 * BC_EINVAL for a negative speed, a support load <= 0 at that speed, or a
 * combination whose loads the aero terms would move (not modelled). t may be
 * NULL. */
enum bc_status bc_load_at_speed(const struct bc_vehicle *v, const struct bc_load *ld, double speed_mps,
				struct bc_load *out, struct bc_speed_terms *t);
/* Deceleration with the tyre force X and the drag at that speed: (X + F_D) / m. */
double bc_speed_decel(const struct bc_load *ld, const struct bc_speed_terms *t, double x_n);

/* The balance-bar setting s that puts the installed curve through the axle
 * forces given (an ideal point; SPEC 4.17): each circuit's pressure for its
 * axles' force through the valve's inverse and push-out, k = p_rear /
 * p_front, s = A_f / (A_f + k A_r). BC_EINVAL without a bar, BC_ENOROOT
 * (share NaN) where a circuit cannot give its force or the valve's slope is
 * 0 there. */
enum bc_status bc_bar_share_for_forces(const struct bc_vehicle *v, const double *axle_force_n, double *share);
/* The bar setting that gives the installed front share phi at low pressure
 * with the file's bores (SPEC 4.17): the rear line's ratio k that gives
 * phi (on two axles K_f (1 - phi) / (phi K_r), K the supports' forces per
 * line pressure), s = A_f / (A_f + k A_r). BC_ENOROOT where no k > 0 does. */
enum bc_status bc_bar_setting_for_share(const struct bc_vehicle *v, double phi, double *share, double *k);
/* s / (1 - s) outside [1/2, 2]: beyond a balance bar's usual adjustment. */
bool bc_bar_beyond_range(double share);

/* The driveline in gear (1 = first; SPEC 4.17): the wheel torque T_e i_N
 * i_f / eta (NaN without a driveline or that gear), and each axle's tyre
 * force T_w split_i / r_i at a speed above the declutch speed (else 0) into
 * force_n, the sum returned. */
double bc_driveline_wheel_torque(const struct bc_vehicle *v, int gear);
double bc_driveline_forces(const struct bc_vehicle *v, int gear, double speed_mps, double *force_n);
/* The first axle whose driveline force v->drive_n exceeds its lock limit
 * mu N_j with the brakes off (the wheels would lock on the engine), else -1. */
int bc_driveline_locks(const struct bc_vehicle *v, const struct bc_load *ld, double mu);

#endif
