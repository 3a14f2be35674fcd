/* stop.c: stopping distance and time (4.7) */
#ifndef BC_STOP_H
#define BC_STOP_H

#include "bc_vehicle.h"

struct bc_stop_in {
	double v0_mps, v1_mps;
	double brake_force_n;     /* full brake force, every axle */
	double grade;             /* tan(theta), + uphill */
	bool aero, rolling;
	double share[BC_MAX_AXLES];            /* each axle's of brake_force_n, for its response */
	/* SPEC 4.17: with surface_mu > 0 the brake force at each speed is the
	 * largest wheels-unlocked one on that surface at that speed (loads and
	 * friction at the speed, bc_load_at_speed), its application pressure
	 * capped at surface_p_max_pa; brake_force_n is then ignored */
	double surface_mu, surface_p_max_pa;
	int gear;                 /* > 0: the driveline engaged in that gear (SPEC 4.17) */
	bool energy_terms;        /* fill the rolling, drag and driveline energies where a closed
	                             form gives the stop (the quadrature always does) */
	struct bc_response resp[BC_MAX_AXLES]; /* equal for all when given once */
};
/* The two-axle split: share[0] = s, share[1] = 1 - s. */
static inline void bc_stop_front_share(struct bc_stop_in *in, double s)
{
	in->share[0] = s;
	in->share[1] = 1 - s;
}
/* Shares from each axle's force (equal when they sum to 0); the last takes
 * what the others leave, so that they sum to 1. */
static inline void bc_stop_shares(struct bc_stop_in *in, const double *force_n, int naxles)
{
	double sum = 0, rest = 1;
	int j;

	for (j = 0; j < naxles; j++)
		sum += force_n[j];
	for (j = 0; j + 1 < naxles; j++) {
		in->share[j] = sum > 0 ? force_n[j] / sum : 1.0 / naxles;
		rest -= in->share[j];
	}
	in->share[naxles - 1] = fmax(rest, 0.0);
}

struct bc_stop_out {
	double brake_force_n, deceleration_mps2, z;
	double mass_eff_kg;
	double f0_n;              /* F_b + rolling + grade at full brake */
	double distance_m, time_s;
	double response_distance_m, response_time_s; /* until full force on both axles */
	double braking_distance_m, braking_time_s;   /* after that */
	double approx_distance_m; /* v0 (t1 + t2/2) + v0^2/(2 D), D = F0/M */
	double kinetic_energy_j, brake_energy_j;
	double power_initial_w, power_mean_w;
	double mfdd_mps2;         /* NaN when the run does not pass 0.1 v0 */
	double terminal_speed_mps;/* NaN unless F0 < 0 with aero */
	/* SPEC 4.17's terms: rolling (f0 + f2 v^2)(W cos th + F_L), drag C v^2,
	 * the potential energy released (-W sin th s); the brake force and its
	 * limiting axle at the final speed (-1: none), the downforce and rolling
	 * force at the initial speed; quadrature: the full-force phase was
	 * integrated in speed (no closed form) */
	double drag_energy_j, rolling_energy_j, potential_energy_j, driveline_energy_j;
	double driveline_force_n; /* at the tyres, engaged */
	double brake_force_final_n, downforce_initial_n, rolling_force_initial_n;
	int limiting_initial, limiting_final;
	bool quadrature;
	double stop_speed_mps;    /* BC_ENOSTOP with F <= 0 at this speed (NaN: otherwise) */
	double surface_fail_mps;  /* BC_ENOROOT: no wheels-unlocked force on the surface at this speed */
};

enum bc_status bc_stop(const struct bc_vehicle *v, const struct bc_load *ld,
		       const struct bc_stop_in *in, struct bc_stop_out *out);

#endif
