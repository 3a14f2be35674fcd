/* distribution.c: ideal distribution, lockup, efficiency (4.1-4.3) */
#ifndef BC_DISTRIBUTION_H
#define BC_DISTRIBUTION_H

#include "bc_vehicle.h"

struct bc_axle_loads { double front_n, rear_n; };
/* Dynamic support loads at z without in-group transfer (Gillespie 3-21,
 * 3-22); BC_ELIFTOFF when z >= a/h. */
enum bc_status bc_dynamic_loads(const struct bc_load *ld, double L, double z, struct bc_axle_loads *out);

/* Static axle loads: share_j of the support's static load. */
void bc_static_axle_loads(const struct bc_vehicle *v, const struct bc_load *ld, double *axle_n);
/* Dynamic axle loads under the axles' ground brake forces F_j (positive
 * retarding), SPEC 4.14: X = sum F_j, the support forces F_G, M_c = sum_G
 * F_G k_G; the second support carries W_2s - (X h + M_c) / l_s, the first
 * W_1s + the same, axle j share_j W_G + c_j F_G, so that sum_j N_j x_j = W
 * x_cg - X h. support_n may be NULL. BC_ELIFTOFF when the second support
 * lifts off (z >= a/h without in-group transfer); the loads are still filled. */
enum bc_status bc_axle_loads(const struct bc_vehicle *v, const struct bc_load *ld, const double *force_n,
			     double *axle_n, double *support_n);
/* The same with z, the deceleration the forces give (sum F_j / W), known to
 * the caller. */
enum bc_status bc_axle_loads_at(const struct bc_vehicle *v, const struct bc_load *ld, const double *force_n, double z,
				double *axle_n, double *support_n);
/* Position of the load's CG from the first axle. */
double bc_load_cg_position(const struct bc_vehicle *v, const struct bc_load *ld);

/* The ideal distribution at z: every axle at f_j = z (SPEC 4.14): each
 * support's force is z W_G and W_1 (x_1 + z k_1) + W_2 (x_2 + z k_2) = W
 * (x_cg - z h). Support-level values and each axle's force and load. */
struct bc_ideal_point {
	double z, front_force_n, rear_force_n, front_share, front_load_n, rear_load_n;
	double axle_force_n[BC_MAX_AXLES], axle_load_n[BC_MAX_AXLES];
	double coupling_h_n[BC_MAX_UNITS], coupling_v_n[BC_MAX_UNITS]; /* a combination's (SPEC 4.15) */
};
enum bc_status bc_ideal_at(const struct bc_vehicle *v, const struct bc_load *ld, double z, struct bc_ideal_point *out);
/* The ideal point on mu: every axle at its lock limit (mu N_j at constant
 * friction, the ideal at z = mu (W + F_L) / W; with a load sensitivity
 * mu ((1 - s) N_j + s N_j^2 / (n_j N_ref)), the quadratic in X solved
 * exactly, SPEC 4.17). falling: a tyre beyond the peak load there (the
 * point is still filled). BC_ENOROOT: no such point; BC_ELIFTOFF past
 * lift-off; BC_EINVAL with in-group transfer and a sensitivity (not built). */
enum bc_status bc_ideal_on_mu(const struct bc_vehicle *v, const struct bc_load *ld, double mu,
			      struct bc_ideal_point *out, bool *falling);

/* Installed front share when both axles' forces are proportional to pressure
 * through the origin (no push-out difference, no valve acting); NaN otherwise.
 * With a valve, this is the share below the knee. */
double bc_installed_share_low(const struct bc_vehicle *v);
/* True when the installed curve is a straight line through the origin. */
bool bc_installed_is_linear(const struct bc_vehicle *v);
/* z_c = (phi L - b)/h (4.1). */
double bc_critical_z(const struct bc_load *ld, double L, double phi);

/* Lockup lines on mu (Gillespie 3-27/3-28) per support, in the diagram
 * convention F1 = intercept + slope * F2 (F1, F2 the supports' forces): where
 * the support's first axle to do so reaches mu with the support's internal
 * split as installed (SPEC 4.14; a lone axle is its support). */
struct bc_lockup {
	double mu;
	double front_intercept_n, front_slope; /* front lockup line */
	double rear_intercept_n, rear_slope;   /* rear lockup line, also as Ff(Fr) */
	double meet_front_n, meet_rear_n;      /* intersection = ideal point at z = mu */
};
enum bc_status bc_lockup_lines(const struct bc_vehicle *v, const struct bc_load *ld, double mu,
			       struct bc_lockup *out);

/* Support-level values (the first axle's pressure of each support, the
 * supports' forces, loads and force/load) and each axle's (Fig 3.13). */
struct bc_pressure_point {
	double pressure_front_pa, pressure_rear_pa, force_front_n, force_rear_n, z;
	double load_front_n, load_rear_n, mu_front, mu_rear, efficiency;
	double pressure_pa[BC_MAX_AXLES], force_n[BC_MAX_AXLES], load_n[BC_MAX_AXLES];
	double coefficient[BC_MAX_AXLES]; /* f_j = F_j / N_j */
	double utilisation;               /* u = X / (W + F_L): z at rest (SPEC 4.17) */
};
/* Gillespie's efficiency table at one application pressure (4.3, 4.14):
 * eta = u / max_j f_j, u = X / (W + F_L) (z at rest; SPEC 4.17). */
enum bc_status bc_efficiency_at_pressure(const struct bc_vehicle *v, const struct bc_load *ld,
					 double pa, struct bc_pressure_point *out);

struct bc_mu_point {
	double mu;
	double lock_pressure_pa[BC_MAX_AXLES]; /* NaN when that axle cannot lock (before lift-off) */
	double efficiency_axle[BC_MAX_AXLES];  /* NaN when that axle cannot lock (before lift-off) */
	double efficiency;                  /* vehicle: the smallest */
	double z_max;                       /* X / W at the first lock: efficiency * mu at rest */
	int limiting;                       /* the axle that locks first */
	bool rear_liftoff;                  /* no lock before the second support lifts off */
	/* SPEC 4.17's load sensitivity: an axle's lock, or the ideal point, puts
	 * its tyres beyond the peak of mu N (a row's lock values are then null:
	 * the caller's to blank); first_falling: the first lock itself does (a
	 * single result that needs it is an error). The values stay filled. */
	bool falling_load, first_falling;
};
/* The axle of support s that locks first on the point's mu (-1: none of its
 * axles locks), and its efficiency and lock pressure (NaN then): a lone
 * axle's own. */
int bc_support_first_lock(const struct bc_vehicle *v, const struct bc_mu_point *p, int s);
double bc_support_efficiency(const struct bc_vehicle *v, const struct bc_mu_point *p, int s);
double bc_support_lock_pressure(const struct bc_vehicle *v, const struct bc_mu_point *p, int s);
/* The installed curve: application pressures where it bends (push-outs,
 * knee) and the axle forces there, plus a probe on the last ray. Build it
 * once per vehicle for a sweep; the vehicle must outlive it. */
#define BC_CURVE_MAX (BC_MAX_AXLES + 4)
struct bc_curve {
	const struct bc_vehicle *v;
	int naxles;
	int n;                          /* breaks, p[0] = 0; p[n] is the probe */
	/* each axle's force law, copied so that the hot loops read this block
	 * alone: n G / r, its circuit's pressure per application pressure, the
	 * valve's knee where the valve acts on it (else inf), its push-out and
	 * the engaged driveline's force on it (v->drive_n) */
	double k[BC_MAX_AXLES], scale[BC_MAX_AXLES], knee_pa[BC_MAX_AXLES];
	double pushout[BC_MAX_AXLES], drive[BC_MAX_AXLES];
	double slope;                   /* the valve's */
	double p[BC_CURVE_MAX];
	double f[BC_MAX_AXLES][BC_CURVE_MAX]; /* each axle's force at the breaks */
	double x[BC_CURVE_MAX];         /* the total force there */
	double g[BC_NSUPPORTS][BC_CURVE_MAX]; /* each support's; filled unless every axle is lone, no transfer */
	bool transfer;                  /* some group has in-group load transfer */
	unsigned lone;                  /* bit j: axle j has share 1, c 0 (its own support) */
};
void bc_curve_init(const struct bc_vehicle *v, struct bc_curve *c);
/* Axle forces at application pressure pa: bit for bit bc_axle_forces. */
void bc_curve_forces(const struct bc_curve *c, double pa, double *force_n);
enum bc_status bc_curve_lock_pressure(const struct bc_curve *c, const struct bc_load *ld, int axle,
				      double mu, double *pa);
enum bc_status bc_curve_efficiency_at_mu(const struct bc_curve *c, const struct bc_load *ld, double mu,
					 struct bc_mu_point *out);
/* The same at n friction values (one load's constants computed once); st[i]
 * is point i's status. */
void bc_curve_efficiency_sweep(const struct bc_curve *c, const struct bc_load *ld, const double *mu, size_t n,
			       struct bc_mu_point *out, enum bc_status *st);
/* The sweep's efficiency, z_max and whether an axle of the second support
 * locks first (its efficiency the smallest, an axle that cannot lock never
 * first) only: the same values bit for bit
 * (NaN where the point has none), with one division per point fewer. */
void bc_curve_zmax_sweep(const struct bc_curve *c, const struct bc_load *ld, const double *mu, size_t n,
			 double *efficiency, double *z_max, double *rear_first);
/* Lock pressure of one axle on mu along the installed curve, exact by segments. */
enum bc_status bc_lock_pressure(const struct bc_vehicle *v, const struct bc_load *ld,
				int axle, double mu, double *pa);
enum bc_status bc_efficiency_at_mu(const struct bc_vehicle *v, const struct bc_load *ld,
				   double mu, struct bc_mu_point *out);
/* Fixed-share closed forms of 4.3 (NaN where that axle cannot lock). */
double bc_fixed_share_eff_front(const struct bc_load *ld, double L, double phi, double mu);
double bc_fixed_share_eff_rear(const struct bc_load *ld, double L, double phi, double mu);
/* Application pressure at which the axles together give force_n. */
enum bc_status bc_pressure_for_force(const struct bc_vehicle *v, double force_n, double *pa);
/* Application pressure at which every axle has locked on mu = 1 (display default). */
double bc_pressure_both_locked(const struct bc_vehicle *v, const struct bc_load *ld);
/* The highest application pressure at or below p_hi whose efficiency point
 * exists (below the second support's lift-off, SPEC 4.18's cap of the
 * default grid): p_hi's own point exists: infinity. */
double bc_pressure_liftoff(const struct bc_vehicle *v, const struct bc_load *ld, double p_hi);

#endif
