/* tolerances: dotted key paths of the vehicle file with a spread (SPEC 4.11). */
#include <stdio.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

/* A key a tolerance can name: what it moves, its dimension and range (the
 * loader's), and the factor from the key's SI unit to the moved quantity's. */
struct tol_key {
	const char *key;
	enum bc_param_id param;
	const struct bc_dim *dim;
	unsigned flags;
	double lo, hi;
	bool lo_open, hi_open;
	double to_param;
};

#define POS_ 0, BC_INF, true, true
#define NONNEG_ 0, BC_INF, false, true

static const struct tol_key top_keys[] = {
	{ "wheelbase", BC_P_WHEELBASE, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "tire_radius", BC_P_TIRE_RADIUS, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "wet_road_valve", BC_P_WET_ROAD, &BC_DIM_NONE, 0, 0, 1, true, false, 1 },
};
static const struct tol_key load_keys[] = {
	{ "mass", BC_P_LOAD_MASS, &BC_DIM_MASS, BC_QF_WEIGHT_AS_MASS, POS_, 1 },
	{ "weight", BC_P_LOAD_MASS, &BC_DIM_FORCE, BC_QF_MASS_AS_WEIGHT, POS_, 1 / BC_G0 },
	{ "front", BC_P_LOAD_FRONT, &BC_DIM_FORCE, BC_QF_MASS_AS_WEIGHT, POS_, 1 },
	{ "front_fraction", BC_P_LOAD_FRONT_FRACTION, &BC_DIM_NONE, 0, 0, 1, true, true, 1 },
	{ "cg_height", BC_P_LOAD_CG, &BC_DIM_LENGTH, 0, POS_, 1 },
};
static const struct tol_key axle_keys[] = {
	{ "gain", BC_P_GAIN, &BC_DIM_GAIN, 0, NONNEG_, 1 },
	{ "pad_friction", BC_P_PAD_FRICTION, &BC_DIM_NONE, 0, POS_, 1 },
	{ "piston_diameter", BC_P_PISTON_DIAMETER, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "effective_radius", BC_P_EFFECTIVE_RADIUS, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "brake_factor", BC_P_BRAKE_FACTOR, &BC_DIM_NONE, 0, POS_, 1 },
	{ "pushout_pressure", BC_P_PUSHOUT, &BC_DIM_PRESSURE, 0, NONNEG_, 1 },
};
static const struct tol_key shoe_keys[] = {
	{ "actuation_arm", BC_P_SHOE_E, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "normal_arm", BC_P_SHOE_M, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "friction_arm", BC_P_SHOE_N, &BC_DIM_LENGTH, 0, NONNEG_, 1 },
	{ "lining_friction", BC_P_SHOE_MU, &BC_DIM_NONE, 0, POS_, 1 },
};
/* SPEC 4.17 */
static const struct tol_key aero_keys[] = {
	{ "balance", BC_P_AERO_BALANCE, &BC_DIM_NONE, 0, 0, 1, false, false, 1 },
	{ "drag_height", BC_P_DRAG_HEIGHT, &BC_DIM_LENGTH, 0, NONNEG_, 1 },
	{ "downforce_coefficient", BC_P_DOWNFORCE, &BC_DIM_NONE, 0, -BC_INF, BC_INF, true, true, 1 },
	{ "downforce_factor", BC_P_DOWNFORCE, &BC_DIM_DRAG, 0, -BC_INF, BC_INF, true, true, 1 },
};
static const struct tol_key downforce_force_key = { "force", BC_P_DOWNFORCE, &BC_DIM_FORCE, 0, -BC_INF, BC_INF,
						    true, true, 1 };
static const struct tol_key sens_key = { "sensitivity", BC_P_FRICTION_SENS, &BC_DIM_NONE, 0, -1, 0, true, false, 1 };
static const struct tol_key bar_keys[] = {
	{ "front_share", BC_P_BAR_SHARE, &BC_DIM_NONE, 0, 0, 1, true, true, 1 },
	{ "front_master_cylinder_diameter", BC_P_BAR_FRONT_MC, &BC_DIM_LENGTH, 0, POS_, 1 },
	{ "rear_master_cylinder_diameter", BC_P_BAR_REAR_MC, &BC_DIM_LENGTH, 0, POS_, 1 },
};
static const struct tol_key valve_keys[] = {
	{ "knee", BC_P_KNEE, &BC_DIM_PRESSURE, 0, NONNEG_, 1 },
	{ "slope", BC_P_SLOPE, &BC_DIM_NONE, 0, 0, 1, false, false, 1 },
	{ "cut_in", BC_P_CUT_IN, &BC_DIM_ACCEL, 0, 0, 1.5, true, false, 1 / BC_G0 }, /* z, (0, 1.5] */
};

const char bc_tolerance_paths[] =
	"wheelbase, tire_radius[.front|.rear], wet_road_valve, "
	"loads.NAME.{mass|weight|front|front_fraction|cg_height}, "
	"brakes.AXLE.{gain|pad_friction|piston_diameter|effective_radius|brake_factor|pushout_pressure}, "
	"brakes.AXLE.shoes.{actuation_arm|normal_arm|friction_arm|lining_friction}, "
	"proportioning.{knee|slope|cut_in}, aero.{balance|drag_height|downforce_coefficient|downforce_factor}, "
	"aero.downforce.force, friction.load.sensitivity, hydraulics.balance_bar.{front_share|front_master_cylinder_diameter|"
	"rear_master_cylinder_diameter}, brakes.AXLE.thermal.{rotor.mass|rotor.specific_heat|heat_partition|convection.hA|"
	"radiation.emissivity}; in the axles form axles.NAME.brakes.{...} and "
	"axles.NAME.brakes.shoes.{...} as brakes.AXLE, axles.NAME.tire_radius, groups.NAME.load_transfer; in a "
	"combination the same under units.UNIT. and loads.NAME.UNIT.cg_height";
/* SPEC 4.16: a brake spec's thermal keys, brakes.AXLE.thermal.... */
static const struct tol_key thermal_keys[] = {
	{ "rotor.mass", BC_P_TH_MASS, &BC_DIM_MASS, BC_QF_WEIGHT_AS_MASS, POS_, 1 },
	{ "rotor.specific_heat", BC_P_TH_C, &BC_DIM_SPECIFIC_HEAT, 0, POS_, 1 },
	{ "heat_partition", BC_P_TH_GAMMA, &BC_DIM_NONE, 0, 0, 1, true, false, 1 },
	{ "convection.hA", BC_P_TH_HA, &BC_DIM_CONDUCTANCE, 0, POS_, 1 },
	{ "radiation.emissivity", BC_P_TH_EMISSIVITY, &BC_DIM_NONE, 0, 0, 1, false, false, 1 },
};
static const struct tol_key transfer_key = { "load_transfer", BC_P_LOAD_TRANSFER, &BC_DIM_NONE, 0, -1, 1, true, true, 1 };
static const struct tol_key axle_radius_key = { "tire_radius", BC_P_TIRE_RADIUS, &BC_DIM_LENGTH, 0, POS_, 1 };
static const struct tol_key unit_cg_key = { "cg_height", BC_P_UNIT_CG, &BC_DIM_LENGTH, 0, POS_, 1 };

/* The axle named so; -1 when none is. */
static int axle_named(const struct bc_vehicle *v, const char *name)
{
	int j;

	for (j = 0; j < v->naxles; j++)
		if (strcmp(v->axle[j].name, name) == 0)
			return j;
	return -1;
}

#define N(a) (sizeof(a) / sizeof((a)[0]))

static const struct tol_key *find_key(const struct tol_key *k, size_t n, const char *name)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (strcmp(k[i].key, name) == 0)
			return &k[i];
	return NULL;
}

/* A thermal key from the path's parts after 'thermal' (rotor.mass, ...). */
static const struct tol_key *thermal_key(char *const *part, int n)
{
	char buf[64];

	if (n == 1)
		snprintf(buf, sizeof buf, "%s", part[0]);
	else if (n == 2)
		snprintf(buf, sizeof buf, "%s.%s", part[0], part[1]);
	else
		return NULL;
	return find_key(thermal_keys, N(thermal_keys), buf);
}

/* Path -> key, index and its node in the tree (NULL when the file lacks it). */
static int resolve_path(const struct bc_vehicle_doc *d, const char *path, const struct bc_pos *pos,
			const struct tol_key **key, int *index, const struct bc_ynode **node, struct bc_err *e)
{
	char buf[96], *part[6];
	int np = 0, i, first = 0;
	const struct bc_ynode *n = d->tree;
	char *s;

	if (strlen(path) >= sizeof buf || !path[0]) {
		bc_err_at(e, pos, "tolerance path '%.60s': empty or too long", path);
		return -1;
	}
	strcpy(buf, path);
	for (s = buf; np < 6; np++) {
		part[np] = s;
		s = strchr(s, '.');
		if (!s) {
			np++;
			break;
		}
		*s++ = '\0';
	}
	*key = NULL;
	*index = 0;
	if (d->units_form && np >= 4 && strcmp(part[0], "units") == 0 &&
	    (strcmp(part[2], "axles") == 0 || strcmp(part[2], "groups") == 0)) {
		/* SPEC 4.15: units.UNIT.axles.NAME... and units.UNIT.groups.NAME...
		 * are the axles form's paths inside the unit (names are unique
		 * across the combination); the tree walk starts at the unit */
		const struct bc_ynode *u = bc_ytree_get(d->tree, "units");
		int ui, j;

		for (ui = 0; ui < d->v.nunits && strcmp(d->v.unit[ui].name, part[1]) != 0; ui++)
			;
		if (ui == d->v.nunits) {
			bc_err_at(e, pos, "tolerance path '%.60s': no unit '%.40s'", path, part[1]);
			return -1;
		}
		for (u = u ? u->child : NULL, j = 0; u && j < ui; u = u->next)
			j++;
		if (strcmp(part[2], "axles") == 0) {
			j = axle_named(&d->v, part[3]);
			if (j >= 0 && d->v.axle[j].unit != ui) {
				bc_err_at(e, pos, "tolerance path '%.60s': axle '%.40s' belongs to unit '%s'", path, part[3],
					  d->v.unit[d->v.axle[j].unit].name);
				return -1;
			}
		}
		n = u;
		for (j = 0; j + 2 < np; j++)
			part[j] = part[j + 2];
		np -= 2;
	}
	if (d->units_form && np == 3 && strcmp(part[0], "loads") == 0) {
		bc_err_at(e, pos, "tolerance path '%.60s': a combination's loads are per unit: loads.%.30s.UNIT.cg_height",
			  path, part[1]);
		return -1;
	}
	if (d->units_form && np == 4 && strcmp(part[0], "loads") == 0) {
		/* loads.NAME.UNIT.cg_height: one unit's CG height in one load */
		long li = bc_vehicle_find_load(&d->v, part[1]);
		int ui;

		for (ui = 0; ui < d->v.nunits && strcmp(d->v.unit[ui].name, part[2]) != 0; ui++)
			;
		if (li < 0 || ui == d->v.nunits) {
			bc_err_at(e, pos, "tolerance path '%.60s': no load '%.30s' with a unit '%.30s'", path, part[1],
				  part[2]);
			return -1;
		}
		if (strcmp(part[3], "cg_height") == 0) {
			/* one unit: the vehicle's own CG height */
			*index = d->v.nunits == 1 ? (int)li : (int)li * BC_MAX_UNITS + ui;
			*key = d->v.nunits == 1 ? &load_keys[4] : &unit_cg_key;
		}
	} else if (np == 1)
		*key = find_key(top_keys, N(top_keys), part[0]);
	else if (np == 2 && strcmp(part[0], "tire_radius") == 0 &&
		 (strcmp(part[1], "front") == 0 || strcmp(part[1], "rear") == 0)) {
		*key = &top_keys[1];
		*index = strcmp(part[1], "front") == 0 ? BC_FRONT : BC_REAR;
	} else if (np == 2 && strcmp(part[0], "proportioning") == 0)
		*key = find_key(valve_keys, N(valve_keys), part[1]);
	else if (np == 2 && strcmp(part[0], "aero") == 0)
		*key = find_key(aero_keys, N(aero_keys), part[1]);
	else if (np == 3 && strcmp(part[0], "aero") == 0 && strcmp(part[1], "downforce") == 0 &&
		 strcmp(part[2], "force") == 0)
		*key = &downforce_force_key;
	else if (np == 3 && strcmp(part[0], "friction") == 0 && strcmp(part[1], "load") == 0 &&
		 strcmp(part[2], "sensitivity") == 0)
		*key = &sens_key;
	else if (np == 3 && strcmp(part[0], "hydraulics") == 0 && strcmp(part[1], "balance_bar") == 0)
		*key = find_key(bar_keys, N(bar_keys), part[2]);
	else if (np == 3 && strcmp(part[0], "loads") == 0) {
		long li = bc_vehicle_find_load(&d->v, part[1]);

		if (li < 0) {
			bc_err_at(e, pos, "tolerance path '%.60s': no load condition '%.40s'", path, part[1]);
			return -1;
		}
		*index = (int)li;
		*key = find_key(load_keys, N(load_keys), part[2]);
	} else if (d->axles_form && np >= 2 && strcmp(part[0], "axles") == 0) {
		/* axles.NAME.brakes.KEY, axles.NAME.brakes.shoes.KEY, axles.NAME.tire_radius */
		*index = axle_named(&d->v, part[1]);
		if (*index < 0) {
			bc_err_at(e, pos, "tolerance path '%.60s': no axle '%.40s'", path, part[1]);
			return -1;
		}
		if (np == 3 && strcmp(part[2], "tire_radius") == 0)
			*key = &axle_radius_key;
		else if (np >= 5 && strcmp(part[2], "brakes") == 0 && strcmp(part[3], "thermal") == 0)
			*key = thermal_key(part + 4, np - 4);
		else if ((np == 4 || (np == 5 && strcmp(part[3], "shoes") == 0)) && strcmp(part[2], "brakes") == 0)
			*key = np == 4 ? find_key(axle_keys, N(axle_keys), part[3]) : find_key(shoe_keys, N(shoe_keys), part[4]);
		first = 2; /* the brake keys' tree walk starts at the axle's map */
		if (*key && d->v.axle[*index].type == BC_BRAKE_SCAM && (*key)->param != BC_P_GAIN &&
		    (*key)->param != BC_P_PUSHOUT && (*key)->param != BC_P_TIRE_RADIUS) {
			bc_err_at(e, pos, "tolerance path '%.60s': S-cam geometry takes no tolerance; give one on "
				  "axles.%s.brakes.gain", path, part[1]);
			return -1;
		}
	} else if (d->axles_form && np == 3 && strcmp(part[0], "groups") == 0 && strcmp(part[2], "load_transfer") == 0) {
		int j, lead = -1, count = 0;

		for (j = 0; j < d->v.naxles; j++)
			if (d->v.axle[j].group && strcmp(d->v.axle[j].group, part[1]) == 0) {
				if (lead < 0)
					lead = j;
				count++;
			}
		if (count != 2) {
			bc_err_at(e, pos, "tolerance path '%.60s': load_transfer takes a tolerance on a two-axle group "
				  "(C); '%.40s' is not one", path, part[1]);
			return -1;
		}
		*index = lead;
		*key = &transfer_key;
	} else if (np >= 4 && strcmp(part[0], "brakes") == 0 && strcmp(part[2], "thermal") == 0 &&
		   (strcmp(part[1], "front") == 0 || strcmp(part[1], "rear") == 0)) {
		*index = strcmp(part[1], "front") == 0 ? BC_FRONT : BC_REAR;
		*key = thermal_key(part + 3, np - 3);
	} else if ((np == 3 || (np == 4 && strcmp(part[2], "shoes") == 0)) && strcmp(part[0], "brakes") == 0 &&
		   (strcmp(part[1], "front") == 0 || strcmp(part[1], "rear") == 0)) {
		*index = strcmp(part[1], "front") == 0 ? BC_FRONT : BC_REAR;
		*key = np == 3 ? find_key(axle_keys, N(axle_keys), part[2]) : find_key(shoe_keys, N(shoe_keys), part[3]);
		if (*key && d->v.axle[*index].type == BC_BRAKE_SCAM && (*key)->param != BC_P_GAIN &&
		    (*key)->param != BC_P_PUSHOUT) {
			bc_err_at(e, pos, "tolerance path '%.60s': S-cam geometry takes no tolerance; give one on brakes.%s.gain",
				  path, part[1]);
			return -1;
		}
	}
	if (!*key) {
		bc_err_at(e, pos, "tolerance path '%.60s' names no key a tolerance can move (%s)", path,
			  bc_tolerance_paths);
		return -1;
	}
	if (first) {
		n = bc_ld_axle_map(d->tree, d, *index); /* the axle's map in the axles list */
	}
	for (i = first; i < np && n; i++)
		n = n->type == BC_Y_MAP ? bc_ytree_get(n, part[i]) : NULL;
	if (n && np == 1 && (*key)->param == BC_P_TIRE_RADIUS && n->type == BC_Y_MAP) {
		bc_err_at(e, pos, "tolerance path '%.60s': tire_radius is given per axle; use tire_radius.front or .rear",
			  path);
		return -1;
	}
	if (n && n->type != BC_Y_SCALAR && (*key)->param == BC_P_DOWNFORCE) {
		bc_err_at(e, pos, "tolerance path '%.60s': a {front, rear} downforce takes no tolerance (give one "
			  "number and its balance)", path);
		return -1;
	}
	if (n && n->type != BC_Y_SCALAR && (*key)->param == BC_P_KNEE) {
		bc_err_at(e, pos, "tolerance path '%.60s': a load-sensing valve's knee is a list of points, not a "
			  "number (vary the loads, or the slope)", path);
		return -1;
	}
	if (n && n->type != BC_Y_SCALAR) {
		bc_err_at(e, pos, "tolerance path '%.60s' is %s, not a number", path, bc_ytree_type_name(n->type));
		return -1;
	}
	*node = n;
	if (np == 1 && (*key)->param == BC_P_TIRE_RADIUS)
		*index = -1;
	return 0;
}

/* Does the key move anything here? (a pad friction under a given C* does not) */
static int check_effect(const struct bc_vehicle_doc *d, const char *path, const struct tol_key *k, int index,
			const struct bc_pos *pos, struct bc_err *e)
{
	const struct bc_axle *ax = index >= 0 && index < BC_MAX_AXLES ? &d->v.axle[index] : NULL;
	bool moot = false;

	switch (k->param) {
	case BC_P_PAD_FRICTION:
	case BC_P_SHOE_E:
	case BC_P_SHOE_M:
	case BC_P_SHOE_N:
	case BC_P_SHOE_MU:
		moot = ax && d->tols.brake_factor_given[index];
		break;
	case BC_P_KNEE:
	case BC_P_SLOPE:
		moot = !d->v.valve.present;
		break;
	case BC_P_CUT_IN:
		moot = !d->v.valve.present || d->v.valve.type != BC_VALVE_INERTIA;
		break;
	default:
		break;
	}
	if (k->param == BC_P_KNEE && d->v.valve.present && d->v.valve.type != BC_VALVE_FIXED) {
		bc_err_at(e, pos, "tolerance path '%.60s': a %s valve's knee is sensed, not a file value "
			  "(vary the loads, or the slope)", path,
			  d->v.valve.type == BC_VALVE_INERTIA ? "inertia" : "load-sensing");
		return -1;
	}
	if (moot) {
		bc_err_at(e, pos, "tolerance path '%.60s' would move nothing (%s)", path,
			  k->param == BC_P_CUT_IN ? "only an inertia valve has a cut-in"
			  : k->param == BC_P_KNEE || k->param == BC_P_SLOPE ? "the vehicle has no valve"
									: "the file gives brake_factor");
		return -1;
	}
	return 0;
}

/* kind "sigma" or "range", value text: into a tolerance of that key. */
static int make_tol(struct bc_vehicle_doc *d, const char *path, const struct tol_key *k, int index,
		    const char *kind, const char *value, const struct bc_pos *kpos, const struct bc_pos *vpos,
		    struct bc_err *e)
{
	struct bc_tolerance t;
	struct bc_mc_model m;
	char why[256];
	size_t len = strlen(value), i;
	double x, rel = BC_NAN;

	memset(&t, 0, sizeof t);
	t.param = k->param;
	t.index = index;
	t.lo = k->lo;
	t.hi = k->hi;
	t.lo_open = k->lo_open;
	t.hi_open = k->hi_open;
	if (strcmp(kind, "sigma") == 0)
		t.dist = BC_DIST_NORMAL;
	else if (strcmp(kind, "range") == 0)
		t.dist = BC_DIST_UNIFORM;
	else {
		bc_err_at(e, kpos, "tolerance of '%.60s': expected sigma or range, got '%.20s'", path, kind);
		return -1;
	}
	bc_tolerance_model(d, 1, &m);
	t.nominal = bc_mc_nominal(&m, &t);
	while (len > 0 && value[len - 1] == ' ')
		len--;
	if (len > 0 && value[len - 1] == '%') {
		/* relative to the nominal */
		if (bc_quantity_parse(value, BC_DIM_NONE, 0, &x, why, sizeof why)) {
			bc_err_at(e, vpos, "%s of '%.60s': %s", kind, path, why);
			return -1;
		}
		t.spread = x * fabs(t.nominal);
		rel = x;
	} else {
		if (bc_quantity_parse(value, *k->dim, k->flags, &x, why, sizeof why)) {
			bc_err_at(e, vpos, "%s of '%.60s': %s", kind, path, why);
			return -1;
		}
		t.spread = x * k->to_param;
	}
	if (!(x >= 0) || !isfinite(t.spread)) {
		bc_err_at(e, vpos, "%s of '%.60s' must be >= 0 (got '%.40s')", kind, path, value);
		return -1;
	}
	for (i = 0; i < d->tols.n && strcmp(d->tols.path[i], path) != 0; i++)
		;
	if (i == d->tols.n) {
		if (d->tols.n >= BC_MAX_TOL) {
			bc_err_at(e, kpos, "at most %d tolerances", BC_MAX_TOL);
			return -1;
		}
		d->tols.n++;
	}
	d->tols.t[i] = t;
	d->tols.rel[i] = rel;
	snprintf(d->tols.path[i], sizeof d->tols.path[i], "%s", path);
	return 0;
}

void bc_tolerance_model(const struct bc_vehicle_doc *d, uint64_t seed, struct bc_mc_model *m)
{
	m->v = &d->v;
	m->front_fraction = d->tols.front_fraction;
	m->brake_factor_given[BC_FRONT] = d->tols.brake_factor_given[BC_FRONT];
	m->brake_factor_given[BC_REAR] = d->tols.brake_factor_given[BC_REAR];
	m->tol = d->tols.t;
	m->ntol = d->tols.n;
	m->seed = seed;
}

/* What the file gave: fractions and brake factors. */
static int record_given(struct bc_vehicle_doc *d, struct bc_err *e)
{
	const struct bc_ynode *loads = bc_ytree_get(d->tree, "loads"), *c, *b = bc_ytree_get(d->tree, "brakes");
	static const char *const axles[] = { "front", "rear" };
	size_t i = 0;
	char why[256];
	int a;

	for (c = loads ? loads->child : NULL; c && i < BC_MAX_LOADS; c = c->next, i++) {
		const struct bc_ynode *f = bc_ytree_get(c, "front_fraction");

		d->tols.front_fraction[i] = BC_NAN;
		if (f && bc_quantity_parse(f->value, BC_DIM_NONE, 0, &d->tols.front_fraction[i], why, sizeof why)) {
			bc_err_at(e, &f->pos, "front_fraction: %s", why); /* the loader has read it already */
			return -1;
		}
	}
	if (d->axles_form) {
		/* each axle's brakes in the axles list */
		for (a = 0; (c = bc_ld_axle_map(d->tree, d, a)) != NULL; a++) {
			const struct bc_ynode *ax = bc_ytree_get(c, "brakes");

			d->tols.brake_factor_given[a] = ax && ax->type == BC_Y_MAP && bc_ytree_get(ax, "brake_factor");
		}
		return 0;
	}
	for (a = 0; a < 2; a++) {
		const struct bc_ynode *ax = b ? bc_ytree_get(b, axles[a]) : NULL;

		d->tols.brake_factor_given[a] = ax && ax->type == BC_Y_MAP && bc_ytree_get(ax, "brake_factor");
	}
	return 0;
}

static int add_one(struct bc_vehicle_doc *d, const char *path, const char *kind, const char *value,
		   bool allow_absent, const struct bc_pos *kpos, const struct bc_pos *vpos, struct bc_err *e)
{
	const struct tol_key *k;
	const struct bc_ynode *node;
	int index;

	if (resolve_path(d, path, kpos, &k, &index, &node, e))
		return -1;
	if (!node && !(allow_absent && (k->param == BC_P_KNEE || k->param == BC_P_SLOPE))) {
		bc_err_at(e, kpos, "tolerance path '%.60s': the vehicle file has no such key", path);
		return -1;
	}
	if ((node || !allow_absent) && check_effect(d, path, k, index, kpos, e))
		return -1;
	return make_tol(d, path, k, index, kind, value, kpos, vpos, e);
}

int bc_tolerances_load(struct bc_vehicle_doc *d, struct bc_err *e)
{
	const struct bc_ynode *m = bc_ytree_get(d->tree, "tolerances"), *c, *o;

	if (record_given(d, e))
		return -1;
	if (!m)
		return 0;
	if (m->type != BC_Y_MAP) {
		bc_err_at(e, &m->pos, "tolerances: expected a map of key paths, got %s", bc_ytree_type_name(m->type));
		return -1;
	}
	for (c = m->child; c; c = c->next) {
		const struct bc_ynode *s;

		for (o = m->child; o != c; o = o->next)
			if (strcmp(o->key, c->key) == 0) {
				bc_err_at(e, &c->key_pos, "tolerance '%.60s' given twice", c->key);
				return -1;
			}
		if (c->type != BC_Y_MAP || bc_ytree_count(c) != 1 || c->child->type != BC_Y_SCALAR) {
			bc_err_at(e, &c->pos, "tolerance of '%.60s': expected {sigma: X} or {range: X}", c->key);
			return -1;
		}
		s = c->child;
		if (add_one(d, c->key, s->key, s->value, false, &c->key_pos, &s->pos, e))
			return -1;
	}
	return 0;
}

int bc_tolerance_option(struct bc_vehicle_doc *d, const char *arg, bool allow_absent, struct bc_err *e)
{
	struct bc_pos pos = { "--tolerance", 0, 0 };
	char path[96], kind[16], value[128];
	const char *eq = strchr(arg, '='), *s, *colon;
	size_t len;

	if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof path) {
		bc_err_at(e, &pos, "expected PATH=sigma:X or PATH=range:X, got '%.60s'", arg);
		return -1;
	}
	memcpy(path, arg, (size_t)(eq - arg));
	path[eq - arg] = '\0';
	s = eq + 1;
	while (*s == ' ' || *s == '{')
		s++;
	colon = strchr(s, ':');
	if (!colon || colon == s || (size_t)(colon - s) >= sizeof kind) {
		bc_err_at(e, &pos, "expected PATH=sigma:X or PATH=range:X, got '%.60s'", arg);
		return -1;
	}
	memcpy(kind, s, (size_t)(colon - s));
	kind[colon - s] = '\0';
	for (s = colon + 1; *s == ' '; s++)
		;
	len = strlen(s);
	while (len > 0 && (s[len - 1] == '}' || s[len - 1] == ' '))
		len--;
	if (len == 0 || len >= sizeof value) {
		bc_err_at(e, &pos, "expected PATH=sigma:X or PATH=range:X, got '%.60s'", arg);
		return -1;
	}
	memcpy(value, s, len);
	value[len] = '\0';
	return add_one(d, path, kind, value, allow_absent, &pos, &pos, e);
}

int bc_tolerances_refresh(struct bc_vehicle_doc *d, struct bc_err *e)
{
	struct bc_mc_model m;
	size_t i;

	bc_tolerance_model(d, 1, &m);
	for (i = 0; i < d->tols.n; i++) {
		struct bc_tolerance *t = &d->tols.t[i];

		t->nominal = bc_mc_nominal(&m, t);
		if (!isnan(d->tols.rel[i]))
			t->spread = d->tols.rel[i] * fabs(t->nominal);
	}
	if (bc_mc_model_check(&m) != BC_OK) {
		bc_err_set(e, "tolerances: a nominal value lies outside its key's range");
		return -1;
	}
	return 0;
}
