/* The resolved vehicle: status codes, units, loads, brakes, valves, the
 * air and hydraulic systems, and pressure to force (SPEC 2, 4.1, 4.2, 4.5). */
#ifndef BC_VEHICLE_H
#define BC_VEHICLE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define BC_G0 9.80665 /* m/s^2, standard gravity */
#define BC_PI 3.14159265358979323846
/* Conversion factors to SI, each from its definition. */
#define BC_INCH_M 0.0254              /* exact */
#define BC_FOOT_M 0.3048              /* exact */
#define BC_LBM_KG 0.45359237          /* exact */
#define BC_LBF_N (BC_LBM_KG * BC_G0)  /* 4.4482216152605 N */
#define BC_MILE_M 1609.344            /* exact */
#define BC_KMH_MPS (1 / 3.6)          /* m/s per km/h */
#define BC_NAN ((double)NAN)      /* undefined result: JSON null */
#define BC_INF ((double)INFINITY)

enum bc_status {
	BC_OK = 0,
	BC_EINVAL,   /* an input is out of its physical range */
	BC_ENOSTOP,  /* the retarding force cannot bring the vehicle to the speed asked */
	BC_ELIFTOFF, /* rear axle lifts off: z >= a/h */
	BC_ENOROOT,  /* no solution (an axle cannot lock, a target cannot be reached) */
	BC_EOPT      /* the optimizer failed */
};

const char *bc_status_str(enum bc_status s);

/* A vehicle rests on two supports (SPEC 4.14): the first (BC_FRONT) and the
 * second (BC_REAR); a support is a lone axle or a group of axles. The two
 * brake circuits carry the same names. */
enum bc_support_id { BC_FRONT = 0, BC_REAR = 1, BC_NSUPPORTS = 2 };
#define BC_MAX_AXLES 8
/* A combination (SPEC 4.15) is a list of units coupled front to back. */
#define BC_MAX_UNITS 4

/* The load conditions the standards name (SPEC 4.4). */
enum bc_load_role { BC_ROLE_NONE = 0, BC_ROLE_GVWR, BC_ROLE_LIGHT };

/* A load condition resolved to what every model needs. */
struct bc_load {
	const char *name;
	double mass_kg;
	double static_n[BC_NSUPPORTS]; /* static support loads (Wfs, Wrs on two axles) */
	double a_m;            /* CG to the first support point */
	double b_m;            /* CG to the second support point */
	double h_m;            /* CG height */
	enum bc_load_role role; /* given by the file's role: key, else NONE */
	/* a combination (nunits > 1; mass_kg is their sum, static_n, a, b and
	 * h the lead unit's with its coupling's static load): each unit's mass,
	 * CG from the unit's origin (its first axle, or the coupling it rests
	 * on) rearwards, and CG height */
	int nunits;
	double unit_mass_kg[BC_MAX_UNITS], unit_cg_x_m[BC_MAX_UNITS], unit_cg_h_m[BC_MAX_UNITS];
	/* a load at a speed (bc_load_at_speed, SPEC 4.17): the downforce F_L
	 * included in static_n, which then sum to W + F_L (0 at rest) */
	double lift_n;
};

/* ECE vehicle categories (SPEC 4.16's `category`). */
enum bc_category { BC_CAT_NONE = 0, BC_CAT_M1, BC_CAT_M2, BC_CAT_M3, BC_CAT_N1, BC_CAT_N2, BC_CAT_N3 };

enum bc_brake_type { BC_BRAKE_GAIN = 0, BC_BRAKE_DISC, BC_BRAKE_DRUM, BC_BRAKE_SCAM };
enum bc_shoe_kind { BC_SHOE_LEADING = 0, BC_SHOE_TRAILING };
enum bc_shoe_layout { BC_SHOES_LEADING_TRAILING = 0, BC_SHOES_TWO_LEADING, BC_SHOES_TWO_TRAILING };

/* Simple drum shoe pivoted at one end (Gillespie 3-16). Arms in m. */
struct bc_shoes {
	enum bc_shoe_layout layout;
	double e_m; /* actuation force arm */
	double m_m; /* normal force arm */
	double n_m; /* friction force arm */
	double lining_mu;
};

struct bc_response {
	double clearance_s; /* no force during this time */
	double rise_s;      /* force rises linearly to full during this time */
};

/* S-cam air drum brake geometry [Mining truck] eq 1-10. Lengths in m, angles
 * in rad. A groove of zero width (b = 0) has no effect. */
enum bc_scam_variant {
	BC_SCAM_SEED = 0,       /* eq (8) as printed: U_c in both shoe denominators */
	BC_SCAM_LINING_FRICTION /* m_e - U_e n_e and m_t + U_e n_t */
};
struct bc_scam {
	enum bc_scam_variant variant;
	double chamber_d_m;      /* d: effective chamber diameter */
	double lever_arm_m;      /* r_c: slack adjuster length */
	double cam_base_d_m;     /* D_g */
	double cam_roller_mu;    /* U_c */
	double cam_roller_arm_m; /* S */
	double drum_radius_m;    /* r_d */
	double lining_width_m;   /* B */
	double groove_width_m;   /* b */
	double lining_mu;        /* U_e */
	double pivot_m;          /* l */
	double m_e_m, m_t_m;     /* leading / trailing normal-force arms */
	double n_e_m, n_t_m;     /* leading / trailing friction arms */
	double theta1, theta2;   /* lining span */
	double psi[4];           /* groove spans psi1..psi2, psi3..psi4 */
	double efficiency;       /* eta */
};
/* The integrals of eq 1-10, in closed form. */
struct bc_scam_integrals { double X, Y, Z, U, V, W; };
void bc_scam_integrals(const struct bc_scam *g, struct bc_scam_integrals *out);
/* Gain of one brake, torque per chamber pressure (N*m/Pa = m^3); BC_EINVAL
 * when a shoe would self-lock (a denominator <= 0) or the result is not > 0. */
enum bc_status bc_scam_gain(const struct bc_scam *g, double *gain_m3);

/* Spring (emergency) brake of one brake: a fixed torque and its own response. */
struct bc_spring {
	bool present;
	double torque_nm;        /* per brake */
	struct bc_response response;
};

/* One brake's thermal model (SPEC 4.16): a lumped rotor heated by its share
 * gamma of the brake's work, cooled by convection and radiation; an optional
 * fade table of gain factor (or lining friction) against bulk temperature.
 * Optional sizes are 0 when absent. Temperatures in K. */
#define BC_MAX_FADE_ROWS 16
enum bc_gamma_source { BC_GAMMA_DEFAULT = 0, BC_GAMMA_GIVEN, BC_GAMMA_PAD };
enum bc_convection { BC_CONV_NONE = 0, BC_CONV_HA, BC_CONV_H, BC_CONV_CORRELATION };
struct bc_thermal {
	bool present;
	double mass_kg, specific_heat;      /* rotor: J/(kg K) */
	double density, conductivity;       /* rotor: kg/m^3, W/(m K) (surface estimate) */
	double diameter_m, thickness_m, swept_area_m2;
	int faces;                          /* rubbed faces: 2 (disc) or 1 (drum) */
	bool has_pad;
	double pad_density, pad_specific_heat, pad_conductivity;
	double heat_partition;              /* gamma, resolved */
	enum bc_gamma_source gamma_source;
	enum bc_convection conv;
	double hA_w_per_k, h_w_per_m2k, conv_area_m2, h_still_w_per_m2k;
	double emissivity, rad_area_m2;     /* emissivity 0: no radiation */
	int nfade;                          /* rows; 0: no fade */
	bool fade_friction;                 /* rows are lining friction, not gain factors */
	double fade_t_k[BC_MAX_FADE_ROWS], fade_v[BC_MAX_FADE_ROWS];
};

/* Brakes of one axle. gain_m3 is torque per pressure of one brake (N*m/Pa = m^3). */
struct bc_axle {
	int count;
	enum bc_brake_type type;
	double gain_m3;          /* resolved gain, one brake */
	double brake_factor;     /* C*; NaN when only a gain was given */
	double piston_diameter_m;
	int pistons;             /* per side (disc) or per wheel cylinder (drum) */
	double effective_radius_m;
	double pad_friction;
	bool has_shoes;
	struct bc_shoes shoes;
	bool has_scam;           /* S-cam geometry given */
	struct bc_scam scam;
	double gain_geometry_m3; /* gain from the S-cam geometry; NaN without one */
	bool gain_is_geometry;   /* no gain was given: gain_m3 is the geometry's */
	struct bc_spring spring;
	double pushout_pa;
	double tire_radius_m;
	struct bc_response response;
	/* where it sits and how it shares its support's load (SPEC 4.14) */
	double position_m;       /* from the first axle, rearwards */
	double share;            /* of its support's static load (a lone axle: 1) */
	double transfer_c;       /* in-group load transfer c_j (a lone axle: 0) */
	int support;             /* BC_FRONT or BC_REAR */
	int circuit;             /* BC_FRONT or BC_REAR: the circuit its brakes are on */
	bool valved;             /* the proportioning valve acts on its pressure */
	double chamber_volume_m3; /* air chamber at full stroke, one brake; 0 when not given */
	const char *name;        /* "front"/"rear" in the two-axle form, the file's in the axles form */
	const char *group;       /* its group's name; NULL for a lone axle */
	int unit;                /* a combination's unit it belongs to (0 otherwise) */
};

/* Couplings (SPEC 4.15): a fifth wheel carries a semitrailer (the coupling
 * is the semitrailer's first support), a drawbar a full trailer (two
 * supports of its own; only a horizontal force at the bar), a hitch a
 * centre-axle trailer (one support of its own and a vertical load on the
 * hitch). */
enum bc_coupling_type { BC_COUPLING_NONE = 0, BC_COUPLING_FIFTH_WHEEL, BC_COUPLING_DRAWBAR, BC_COUPLING_HITCH };

/* One unit of a combination: its axles axle[first .. first + naxles), the
 * coupling it offers the next unit, and its two supports in its own
 * coordinates (from its first axle, or from the coupling it rests on,
 * rearwards). A unit resting on a fifth wheel or hitch has that coupling as
 * its first support (at 0, no axles) and its axles on the second. */
struct bc_unit {
	const char *name;
	int first, naxles;
	enum bc_coupling_type towed_by;     /* the coupling it hangs on (NONE: the lead unit) */
	enum bc_coupling_type coupling;     /* the coupling it offers behind (NONE: the last unit) */
	double coupling_x_m, coupling_h_m;  /* that coupling's position (its coordinates) and height */
	double support_x_m[BC_NSUPPORTS], support_k_m[BC_NSUPPORTS], l_m;
};

/* Proportioning valves (Gillespie ch. 3, SPEC 4.13): a fixed knee, a knee
 * that follows the sensed (rear) static load, or an inertia valve whose knee
 * is the application pressure at which z(Pa) reaches cut_in. */
enum bc_valve_type { BC_VALVE_FIXED = 0, BC_VALVE_LOAD_SENSING, BC_VALVE_INERTIA };
struct bc_valve {
	bool present;
	double knee_pa;          /* the knee in force (sensing types: at the load resolved last) */
	double slope;
	enum bc_valve_type type;
	double sense_load_n[2];  /* load-sensing: static rear loads W1 < W2 ... */
	double sense_knee_pa[2]; /* ... and the knees there, clamped outside */
	double cut_in_z;         /* inertia: cut-in deceleration / g0 */
	double time_constant_s;  /* inertia: first-order lag of the sensed deceleration (simulate) */
};

/* Air supply (SPEC 4.13; [Mining truck]: 0.86 MPa, alarm 550 kPa, spring
 * brakes apply at 310 kPa). Gauge pressures. */
struct bc_air_system {
	bool present;
	double supply_pa, warning_pa, spring_apply_pa; /* warning / spring: 0 when not given */
	double reservoir_m3;                            /* 0 when not given */
};

struct bc_booster {
	bool present;
	double ratio;      /* NaN when the file leaves it to `booster` */
	double diameter_m; /* 0 when not given */
	double vacuum_pa;  /* pressure difference below atmosphere */
};

struct bc_hydraulics {
	bool present;
	double pedal_ratio;
	double mc_diameter_m;
	struct bc_booster booster;
	double compliance_m3;     /* fluid volume taken by the system ... */
	double compliance_pa;     /* ... at this pressure; 0/0 when absent */
	double max_pressure_pa;   /* line / caliper rating; 0 when not given */
	/* a balance bar (SPEC 4.17): the pushrod force splits s F to the front
	 * master cylinder and (1 - s) F to the rear; the front line's pressure
	 * s F / A_f is the application pressure (mc_diameter_m is then the
	 * equivalent bore, A_mc = A_f / s) and the rear line carries k Pa,
	 * k = (1 - s) A_f / (s A_r) */
	struct {
		bool present;
		double front_share;               /* s */
		double front_mc_m, rear_mc_m;     /* bores */
		double k;                         /* rear pressure ratio */
		double clevis_m;                  /* given by position: the clevis spacing (else 0) */
		double compliance_m3[2], compliance_pa[2]; /* per circuit; 0/0 when absent */
	} bar;
};

/* Downforce F_L = K v^2 on each support (SPEC 4.17: a {front, rear} pair,
 * or one K split by `balance` or a centre of pressure), the drag's line of
 * action. All zero / absent: no downforce, the drag through the CG. */
struct bc_aero {
	bool downforce;                     /* some downforce key given */
	double lift_k[BC_NSUPPORTS];        /* kg/m: F_L on support s is lift_k[s] v^2 */
	double balance;                     /* front share of F_L (lift_k[0] / sum) */
	bool has_cop;
	double cop_m;                       /* centre of pressure behind the first support point */
	bool has_drag_height;
	double drag_height_m;               /* else the load's CG height */
	/* one number's downforce (a tolerance moves it): the key's value and
	 * K per unit of it (rho A / 2, 1, 1 / speed^2); pair: {front, rear} */
	double df_value, df_to_k;
	bool pair;
};

/* Tyre friction factor against speed (SPEC 4.17): a table linear between
 * rows and constant beyond, or 1 + slope v. None: 1. */
#define BC_MAX_FRICTION_ROWS 16
struct bc_friction {
	int nspeed;                         /* table rows; 0: none */
	double speed_mps[BC_MAX_FRICTION_ROWS], factor[BC_MAX_FRICTION_ROWS];
	bool has_slope;
	double slope_spm;                   /* s/m */
	/* against load: f_N = 1 + s (N_tyre / N_ref - 1), axle j's lock limit
	 * mu (1 - s) N + mu s N^2 / (n_j N_ref); s in (-1, 0] */
	bool has_load;
	double ref_load_n, sensitivity;
	int tyres[BC_MAX_AXLES];            /* n_j (the file's `tyres`, default 2) */
};
/* The tyre load beyond which mu N falls with load: N_ref (1 - s) / (-2 s)
 * (inf with s = 0). */
static inline bool bc_friction_by_load(const struct bc_friction *f)
{
	return f->has_load && f->sensitivity < 0; /* s = 0: constant friction */
}
static inline double bc_friction_peak_load(const struct bc_friction *f)
{
	return f->sensitivity < 0 ? f->ref_load_n * (1 - f->sensitivity) / (-2 * f->sensitivity) : (double)INFINITY;
}

/* The driveline's engine braking (SPEC 4.17, Gillespie ch. 3 "Driveline
 * Drag"): with gear N engaged above the declutch speed the wheels carry
 * T_e i_N i_f / eta, split over the driven axles. */
#define BC_MAX_GEARS 16
struct bc_driveline {
	bool present;
	double split[BC_MAX_AXLES];         /* each axle's share of the wheel torque (0: not driven) */
	double engine_braking_nm;           /* motoring torque at the crankshaft, closed throttle */
	int ngears;
	double gear_ratio[BC_MAX_GEARS];
	double final_drive, efficiency, declutch_mps;
};

struct bc_requirement {
	const char *name;
	size_t load;   /* index into the vehicle's loads */
	double mu;
	double z;      /* required deceleration / g0 */
};

/* The resolved vehicle. Arrays are owned by whoever built it (the loader). */
struct bc_vehicle {
	const char *name;
	double wheelbase_m;       /* l_s: between the two support points (two axles: the wheelbase) */
	const struct bc_load *loads;
	size_t nloads;
	int naxles;               /* 2 .. BC_MAX_AXLES, front to rear */
	struct bc_axle axle[BC_MAX_AXLES];
	/* derived by bc_supports_resolve */
	double support_x_m[BC_NSUPPORTS]; /* share-weighted mean axle position of each support */
	double support_k_m[BC_NSUPPORTS]; /* sum over the support's axles of c_j x_j */
	struct bc_valve valve;
	struct bc_hydraulics hyd;
	double drag_c_kg_per_m;   /* aero: F = C v^2 */
	struct bc_aero aero;      /* downforce and drag height (SPEC 4.17) */
	struct bc_friction friction; /* tyre friction against speed (SPEC 4.17) */
	struct bc_driveline driveline; /* engine braking through the gears (SPEC 4.17) */
	/* the engaged driveline's tyre force on each axle at the speed an
	 * analysis is made at (SPEC 4.17): the installed curve adds it to the
	 * axle's brake force; 0 (the file's vehicle) without --gear */
	double drive_n[BC_MAX_AXLES];
	double rolling_resistance; /* f0 */
	double rolling_f2_s2pm2;   /* f2 of f0 + f2 v^2 (SPEC 4.17; 0: constant) */
	bool rolling_split;        /* the file gave {f0, f2} */
	double rotating_mass_factor;
	bool per_axle_response;   /* response given per axle */
	bool has_wet_road_valve;
	double wet_road_valve;    /* front pressure factor of the wet-road valve, (0, 1] */
	bool wet_road_engaged;    /* --wet-road: the front line pressure is scaled by it */
	const struct bc_requirement *reqs;
	size_t nreqs;
	struct bc_air_system air;
	/* SPEC 4.16: the ambient temperature (K), the vehicle category (ECE:
	 * BC_CAT_NONE without the key) and its maximum speed (0: not given) */
	double ambient_k;
	int category;
	double max_speed_mps;
	int nunits;               /* a combination: 2 .. BC_MAX_UNITS; 0 a single vehicle */
	struct bc_unit unit[BC_MAX_UNITS];
	/* each axle's brake thermal model (SPEC 4.16), kept out of struct
	 * bc_axle, whose fields the distribution loops read */
	struct bc_thermal thermal[BC_MAX_AXLES];
};
/* A combination of units (SPEC 4.15), not one vehicle. */
static inline bool bc_is_combination(const struct bc_vehicle *v)
{
	return v->nunits > 1;
}
/* The side axle j counts to in front/rear summaries: its support; in a
 * combination the lead unit's first support is the front, the rest rear. */
static inline int bc_axle_side(const struct bc_vehicle *v, int j)
{
	return v->axle[j].unit == 0 ? v->axle[j].support : 1;
}

/* ---- vehicle.c: geometry, components, pressures and forces ---- */

/* Fill a, b and the second support's static load from mass, the first's,
 * h and l_s. */
enum bc_status bc_load_resolve(struct bc_load *ld, double wheelbase_m);
/* Derive the support points, l_s (wheelbase_m) and k of each support from
 * the axles: front to rear, the first support's axles ahead of the
 * second's, both supports used, each support's shares summing to 1 and its
 * c_j to 0 (1e-9), l_s > 0. BC_EINVAL otherwise. A lone axle: share 1, c 0. */
enum bc_status bc_supports_resolve(struct bc_vehicle *v);
/* k of each support, sum over its axles of c_j x_j, from the axles' c_j
 * (after a change to them). */
void bc_supports_transfer(struct bc_vehicle *v);
/* Two-axle walking beam: C = h_p / s (the axles clamped to the beam, the brake
 * torque reacted inside it; SPEC 4.14). NaN for s <= 0 or h_p < 0. */
double bc_walking_beam_c(double pivot_height_m, double spread_m);
/* The two-axle vehicle's axle list: front at 0 on the first support, rear at
 * wheelbase_m on the second, the valve on the rear (the N = 2 case). */
void bc_two_axle_layout(struct bc_vehicle *v);
double bc_load_weight(const struct bc_load *ld);

/* Disc brake factor and gain: C* = 2 mu, G = C* A r_eff (SPEC 4.5). */
double bc_disc_brake_factor(double pad_mu);
double bc_piston_area(int pistons, double diameter_m);
/* Drum C* from shoe geometry (Gillespie 3-16); BC_EINVAL for a self-locking shoe. */
enum bc_status bc_drum_brake_factor(const struct bc_shoes *s, double *cstar);
/* Resolve gain_m3 (and brake_factor) of an axle from its components. */
enum bc_status bc_axle_resolve(struct bc_axle *ax);

/* Pressure to force: inline, as every sweep and Monte Carlo sample runs them. */
/* Pressure after the proportioning valve (Gillespie 3-32): P below the knee,
 * knee + slope (P - knee) above. */
static inline double bc_valve_pressure(const struct bc_valve *v, double pa)
{
	if (!v->present || pa <= v->knee_pa)
		return pa;
	return v->knee_pa + v->slope * (pa - v->knee_pa);
}
/* Axle force per unit pressure above push-out: n G / r. */
static inline double bc_axle_force_per_pa(const struct bc_axle *ax)
{
	return ax->count * ax->gain_m3 / ax->tire_radius_m;
}
/* Ground force of one axle at its own line pressure (Gillespie 3-31):
 * F = n G (P - P_pushout) / r. */
static inline double bc_axle_force(const struct bc_axle *ax, double p_pa)
{
	double p = p_pa - ax->pushout_pa;

	return p > 0 ? bc_axle_force_per_pa(ax) * p : 0.0;
}
/* Pressure of a circuit at application pressure pa: the wet-road valve
 * scales the front circuit's ([Mining truck], SPEC 4.8). */
static inline double bc_circuit_pressure(const struct bc_vehicle *v, int circuit, double pa)
{
	if (circuit == BC_REAR && v->hyd.bar.present)
		return v->hyd.bar.k * pa; /* the balance bar's rear master cylinder (SPEC 4.17) */
	return circuit == BC_FRONT && v->wet_road_engaged ? v->wet_road_valve * pa : pa;
}
/* Line pressure of axle j at application pressure pa: its circuit's, then
 * the proportioning valve where it acts on the axle; push-out acts on it. */
static inline double bc_axle_pressure(const struct bc_vehicle *v, int j, double pa)
{
	const struct bc_axle *ax = &v->axle[j];
	double p = bc_circuit_pressure(v, ax->circuit, pa);

	return ax->valved ? bc_valve_pressure(&v->valve, p) : p;
}
/* Every axle's ground force at application pressure pa (force_n[naxles]). */
static inline void bc_axle_forces(const struct bc_vehicle *v, double pa, double *force_n)
{
	int j;

	for (j = 0; j < v->naxles; j++)
		force_n[j] = bc_axle_force(&v->axle[j], bc_axle_pressure(v, j, pa));
}
/* The two supports' ground forces (the sum of their axles'). */
static inline void bc_support_forces(const struct bc_vehicle *v, double pa, double out_n[BC_NSUPPORTS])
{
	double f[BC_MAX_AXLES];
	int j;

	bc_axle_forces(v, pa, f);
	out_n[0] = out_n[1] = 0;
	for (j = 0; j < v->naxles; j++)
		out_n[bc_axle_side(v, j)] += f[j];
}
/* The same as two values: the first and the second support's force. */
static inline void bc_support_forces_at(const struct bc_vehicle *v, double pa, double *first_n, double *second_n)
{
	double s[BC_NSUPPORTS];

	bc_support_forces(v, pa, s);
	*first_n = s[0];
	*second_n = s[1];
}
/* The total ground force at application pressure pa. */
static inline double bc_total_force(const struct bc_vehicle *v, double pa)
{
	double f[BC_MAX_AXLES], x = 0;
	int j;

	bc_axle_forces(v, pa, f);
	for (j = 0; j < v->naxles; j++)
		x += f[j];
	return x;
}
/* Share of full brake force at time t after application: 0 through the
 * clearance time, then linear over the rise time. */
double bc_response_factor(const struct bc_response *r, double t);
/* Ground force of an axle's spring brakes, n T / r (0 without them). */
double bc_axle_spring_force(const struct bc_axle *ax);

#endif
