/* montecarlo.c: tolerances and sampling (SPEC 4.11) */
#ifndef BC_MONTECARLO_H
#define BC_MONTECARLO_H

#include "bc_vehicle.h"
#include "bc_limits.h"

/* Counter-based generator: the word for (seed, sample, path, attempt) depends
 * on those four numbers only, so any split of the samples over threads draws
 * the same numbers. uniform is strictly inside (0, 1). */
uint64_t bc_rng_u64(uint64_t seed, uint64_t sample, uint32_t path, uint32_t attempt);
double bc_rng_uniform(uint64_t seed, uint64_t sample, uint32_t path, uint32_t attempt);
/* Inverse standard normal CDF (Acklam, relative error < 1.2e-9). */
double bc_norm_inv(double p);

/* The resolved quantities a tolerance can move; index is the axle or the
 * load (BC_P_TIRE_RADIUS with index -1: both axles' radius, one key). */
enum bc_param_id {
	BC_P_WHEELBASE, BC_P_TIRE_RADIUS,
	BC_P_LOAD_MASS, BC_P_LOAD_FRONT, BC_P_LOAD_FRONT_FRACTION, BC_P_LOAD_CG,
	BC_P_GAIN, BC_P_PAD_FRICTION, BC_P_PISTON_DIAMETER, BC_P_EFFECTIVE_RADIUS, BC_P_BRAKE_FACTOR,
	BC_P_PUSHOUT, BC_P_SHOE_E, BC_P_SHOE_M, BC_P_SHOE_N, BC_P_SHOE_MU,
	BC_P_KNEE, BC_P_SLOPE, BC_P_WET_ROAD, BC_P_CUT_IN,
	BC_P_LOAD_TRANSFER, /* a two-axle group's C: index its leading axle (c = +C, -C) */
	BC_P_UNIT_CG,       /* a combination's unit CG height: index load * BC_MAX_UNITS + unit */
	/* SPEC 4.17: the balance bar's share and bores, the downforce's split,
	 * value and the drag height */
	BC_P_BAR_SHARE, BC_P_BAR_FRONT_MC, BC_P_BAR_REAR_MC, BC_P_AERO_BALANCE, BC_P_DOWNFORCE, BC_P_DRAG_HEIGHT,
	BC_P_FRICTION_SENS,
	/* SPEC 4.16: a brake's thermal keys (index the axle); no Monte Carlo
	 * command reads them yet, so they move nothing it reports */
	BC_P_TH_MASS, BC_P_TH_C, BC_P_TH_GAMMA, BC_P_TH_HA, BC_P_TH_EMISSIVITY
};
enum bc_dist { BC_DIST_NORMAL = 0, BC_DIST_UNIFORM };
struct bc_tolerance {
	enum bc_param_id param;
	int index;
	enum bc_dist dist;
	double spread;        /* sigma, or the half-width of the uniform range (SI) */
	double nominal;       /* the value the draws centre on */
	double lo, hi;        /* the key's physical range ... */
	bool lo_open, hi_open;/* ... open or closed at each end */
};
#define BC_TOL_ATTEMPTS 64
#define BC_MC_MAX_LOADS 64
/* One truncated draw: nominal + spread z, z standard normal or uniform on
 * [-1, 1), drawn again (attempt 1, 2, ...) while outside the range;
 * BC_ENOROOT after BC_TOL_ATTEMPTS. */
enum bc_status bc_tolerance_draw(const struct bc_tolerance *t, double nominal, uint64_t seed, uint64_t sample,
				 uint32_t path, double *x);

/* The nominal vehicle and what its file gave (which values are derived). */
struct bc_mc_model {
	const struct bc_vehicle *v;     /* resolved; v->loads its load conditions */
	const double *front_fraction;   /* per load; NaN where the file gave the axle load */
	bool brake_factor_given[BC_MAX_AXLES];
	const struct bc_tolerance *tol;
	size_t ntol;
	uint64_t seed;
};
/* The model's current value of a tolerance's quantity. */
double bc_mc_nominal(const struct bc_mc_model *m, const struct bc_tolerance *t);
/* BC_EINVAL when an index, spread or nominal is out of place. */
enum bc_status bc_mc_model_check(const struct bc_mc_model *m);
/* Sample number `sample`: every tolerance drawn, the loads and brakes resolved
 * again from what the file gave (a disc gain from its pad friction, a front
 * fraction of the drawn weight). loads must hold v->nloads entries; v->loads
 * points to them. BC_EINVAL when the draws give an impossible vehicle (a
 * front load above the weight, a self-locking shoe). */
enum bc_status bc_mc_sample(const struct bc_mc_model *m, uint64_t sample, struct bc_vehicle *v,
			    struct bc_load *loads);
/* The same without copying the nominal vehicle again: v and loads must come
 * from an earlier bc_mc_sample of this model (any sample, failed or not). */
enum bc_status bc_mc_sample_again(const struct bc_mc_model *m, uint64_t sample, struct bc_vehicle *v,
				  struct bc_load *loads);

/* A sample's sensing valve resolved for the load it is evaluated at (the
 * sampled loads move a load-sensing or inertia knee). */
static inline void bc_mc_valve_at_load(struct bc_vehicle *v, const struct bc_load *ld)
{
	if (v->valve.present && v->valve.type != BC_VALVE_FIXED)
		v->valve.knee_pa = bc_valve_knee_at(v, ld);
}
/* Histogram bins over [lo, lo + nbins/inv_width), the end bins open-ended. */
struct bc_hist_range { double lo, inv_width; int nbins; };
void bc_hist_range_set(struct bc_hist_range *r, double lo, double hi, int nbins);
/* The bin of x; below and above the range fall in the end bins (NaN in the first). */
static inline int bc_hist_bin(const struct bc_hist_range *r, double x)
{
	double f = (x - r->lo) * r->inv_width;

	if (!(f >= 1))
		return 0;
	if (!(f < r->nbins - 1))
		return r->nbins - 1;
	return (int)f;
}
/* The k-th smallest (0-based) of n values (no NaN); reorders a. */
double bc_select_kth(double *a, size_t n, size_t k);
/* Lognormal through two exceedance points P(Z > z1) = p1, P(Z > z2) = p2. */
enum bc_status bc_lognormal_fit(double z1, double p1, double z2, double p2, double *median, double *sigma);

#endif
