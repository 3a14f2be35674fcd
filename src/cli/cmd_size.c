/* brakecalc size: rear caliper piston for a front share (Surrey eq 5-8). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

enum { O_SHARE = 1, O_IDEAL_AT, O_STANDARD, O_BOOSTER_FAILURE, O_PEDAL_LIMIT, O_MU, O_AXLE, O_BAR, O_BAR_SHARE,
       O_SPEED, O_TARGET, O_PEDAL };

#define MAX_SIZES 64

static const struct bc_optdef size_opts[] = {
	{ "front-share", 1, O_SHARE }, { "ideal-at", 1, O_IDEAL_AT }, { "standard-sizes", 1, O_STANDARD },
	{ "booster-failure", 0, O_BOOSTER_FAILURE }, { "pedal-force-limit", 1, O_PEDAL_LIMIT }, { "mu", 1, O_MU },
	{ "axle", 1, O_AXLE }, { "balance-bar", 0, O_BAR }, { "bar-share", 1, O_BAR_SHARE }, { "speed", 1, O_SPEED },
	{ "target-decel", 1, O_TARGET }, { "pedal-force", 1, O_PEDAL },
};

const struct bc_optset bc_size_optset = BC_OPTSET(size_opts);

struct size_args {
	unsigned seen;
	double share, z, pedal_limit, mu, bar_share, speed_mps, target, pedal;
	double sizes[MAX_SIZES];
	size_t nsizes;
	const char *axle;  /* --axle NAME */
};

static int size_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct size_args *a = state;
	char buf[1024], *tok, *save = NULL;

	switch (id) {
	case O_SHARE: return bc_cli_num(c, opt, arg, 1e-9, 1 - 1e-9, &a->share);
	case O_IDEAL_AT: return bc_cli_qty(c, opt, arg, BC_DIM_ACCEL, 0, &a->z);
	case O_PEDAL_LIMIT: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal_limit);
	case O_MU: return bc_cli_num(c, opt, arg, 1e-3, 2, &a->mu);
	case O_AXLE: a->axle = arg; return 0;
	case O_BAR_SHARE: return bc_cli_num(c, opt, arg, 1e-6, 1 - 1e-6, &a->bar_share);
	case O_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_mps);
	case O_TARGET: return bc_cli_qty(c, opt, arg, BC_DIM_ACCEL, 0, &a->target);
	case O_PEDAL: return bc_cli_qty(c, opt, arg, BC_DIM_FORCE, 0, &a->pedal);
	case O_STANDARD:
		if (strlen(arg) >= sizeof buf) {
			bc_err_set(&c->e, "%s: list too long", opt);
			return -1;
		}
		memcpy(buf, arg, strlen(arg) + 1);
		for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
			if (a->nsizes >= MAX_SIZES) {
				bc_err_set(&c->e, "%s: at most %d sizes", opt, MAX_SIZES);
				return -1;
			}
			if (bc_cli_qty(c, opt, tok, BC_DIM_LENGTH, 0, &a->sizes[a->nsizes]))
				return -1;
			if (!(a->sizes[a->nsizes] > 0)) {
				bc_err_set(&c->e, "%s: sizes must be > 0", opt);
				return -1;
			}
			a->nsizes++;
		}
		if (!a->nsizes) {
			bc_err_set(&c->e, "%s: give a list such as 28mm,30mm,32mm", opt);
			return -1;
		}
		return 0;
	default: return 0;
	}
}

/* Front share with the sized axle's piston set to d. */
static double share_with(const struct bc_vehicle *v, int axle, double d)
{
	struct bc_vehicle w = *v;

	w.axle[axle].piston_diameter_m = d;
	bc_axle_resolve(&w.axle[axle]);
	return bc_installed_share_low(&w);
}

/* The axle --axle names, else the last braked axle (SPEC 4.14); -1 after an error. */
static int sized_axle(struct bc_cli *c, const struct size_args *a)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	int j;

	if (a->axle) {
		for (j = 0; j < v->naxles; j++)
			if (strcmp(a->axle, v->axle[j].name) == 0)
				return j;
		bc_err_set(&c->e, "--axle: no axle '%.40s' in the vehicle", a->axle);
		return -1;
	}
	for (j = v->naxles - 1; j > 0 && !(v->axle[j].count > 0); j--)
		;
	return j;
}

/* size --booster-failure (SPEC 4.13): the largest master-cylinder bore with
 * which the pedal-force limit, unboosted, still meets FMVSS 135 S7.11 at each
 * load role, and the pedal travel per deceleration it costs (booster working). */
static int booster_failure(struct bc_cli *c, const struct size_args *a)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root, *arr;
	struct bc_roles ro;
	size_t idx[2], nidx, i, bind = 0;
	const char *roles[2] = { "gvwr", "lightly_loaded" };
	double pedal = BC_SEEN(a, O_PEDAL_LIMIT) ? a->pedal_limit : 500, mu = BC_SEEN(a, O_MU) ? a->mu : 0.9;
	double speed = 100 * BC_KMH_MPS, best = BC_INF, limit = BC_NAN;

	if (!v->hyd.present)
		return bc_cli_needs(c, "size --booster-failure", "hydraulics");
	if (v->hyd.bar.present) {
		/* it sizes the one master cylinder; a bar's two bores are not it */
		bc_err_set(&c->e, "size --booster-failure sizes one master cylinder, not a balance bar's two");
		return -1;
	}
	if (!(pedal > 0)) {
		bc_err_set(&c->e, "--pedal-force-limit must be > 0");
		return -1;
	}
	if (bc_vehicle_roles(v, &ro) == BC_OK) {
		idx[0] = ro.gvwr;
		idx[1] = ro.light;
		nidx = 2;
	} else {
		idx[0] = c->load_idx; /* no roles: the selected load */
		roles[0] = NULL;
		nidx = 1;
		fprintf(c->err, "brakecalc: warning: size --booster-failure: no GVWR and lightly loaded roles (give the "
			"loads 'role: gvwr' and 'role: lightly_loaded'); sizing at load '%s' only\n", c->load->name);
	}
	bc_out_num(d, r, "pedal_force_limit", "Pedal-force limit (booster inoperative)", BC_Q_FORCE, 1, pedal);
	bc_out_num(d, r, "speed", "Test speed (FMVSS 135 S7.11)", BC_Q_SPEED, 2, speed);
	bc_out_num(d, r, "mu", "Peak friction", BC_Q_NONE, 3, mu);
	arr = bc_out_arr(d, r, "booster_failure", "Largest master-cylinder bore");
	for (i = 0; i < nidx; i++) {
		const struct bc_load *ld = &v->loads[idx[i]];
		struct bc_onode *row = bc_out_row(d, arr);
		struct bc_hydraulics h = v->hyd;
		struct bc_vehicle tmp;
		const struct bc_vehicle *vl = bc_vehicle_at_load(v, ld, &tmp);
		double dmax = BC_NAN, travel = BC_NAN, kz;
		enum bc_status st = bc_booster_failure_bore(v, ld, pedal, mu, speed, &dmax, &limit);

		if (st != BC_OK && st != BC_ENOROOT) {
			bc_err_set(&c->e, "size --booster-failure at load '%s': %s", ld->name, bc_status_str(st));
			return -1;
		}
		/* travel per deceleration at that bore, booster working: pedal
		 * ratio x V(p) / A_mc with dp/dD of the installed curve at low pressure */
		h.mc_diameter_m = dmax;
		kz = (bc_circuit_pressure(vl, BC_FRONT, bc_axle_force_per_pa(&vl->axle[BC_FRONT])) +
		      bc_axle_force_per_pa(&vl->axle[BC_REAR])) / (vl->rotating_mass_factor * ld->mass_kg);
		if (h.compliance_pa > 0 && isfinite(dmax) && kz > 0)
			travel = h.pedal_ratio * (h.compliance_m3 / h.compliance_pa) / bc_mc_area(&h) / kz;
		bc_out_str(d, row, "role", "role", roles[i]);
		bc_out_str(d, row, "load", "load", ld->name);
		bc_out_num(d, row, "max_master_cylinder_diameter", "largest bore", BC_Q_SHORT, 2, dmax);
		bc_out_num(d, row, "file_master_cylinder_diameter", "file's bore", BC_Q_SHORT, 2, v->hyd.mc_diameter_m);
		bc_out_num(d, row, "margin", "margin", BC_Q_PERCENT, 2, dmax / v->hyd.mc_diameter_m - 1);
		bc_out_num(d, row, "pedal_travel_per_deceleration", "pedal travel per m/s^2", BC_Q_NONE, 6, travel);
		bc_out_json_only(row); /* SI: m per m/s^2; tables show it per g */
		bc_out_num(d, row, "pedal_travel_per_g", "pedal travel per g", BC_Q_SHORT, 1, travel * BC_G0);
		if (!(dmax >= best)) {
			best = isfinite(dmax) ? dmax : -BC_INF;
			bind = i;
		}
	}
	bc_out_num(d, r, "limit", "Stopping-distance limit 0.10 V + 0.0158 V^2", BC_Q_LENGTH, 2, limit);
	bc_out_str(d, r, "binding_role", "Binding role", roles[bind]);
	bc_out_str(d, r, "binding_load", "Binding load", v->loads[idx[bind]].name);
	return 0;
}

/* The nearest of the standard sizes to d. */
static double nearest_size(const struct size_args *a, double d)
{
	size_t i, best = 0;

	for (i = 1; i < a->nsizes; i++)
		if (fabs(a->sizes[i] - d) < fabs(a->sizes[best] - d))
			best = i;
	return a->sizes[best];
}

/* size --balance-bar (SPEC 4.17): the bar setting that gives the front share
 * with the file's master cylinders; the rear bore that gives it at
 * --bar-share with the front bore, the nearest standard size and the
 * setting it needs; with --target-decel and --pedal-force the pedal ratio
 * that reaches that deceleration at that force with the bar so set. */
static int balance_bar(struct bc_cli *c, struct size_args *a)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root;
	double s, k, af, dr, pr = BC_NAN, pf_line = BC_NAN, pr_line = BC_NAN;
	double S = BC_SEEN(a, O_BAR_SHARE) ? a->bar_share : 0.5;

	if (!v->hyd.bar.present)
		return bc_cli_needs(c, "size --balance-bar", "hydraulics.balance_bar"), -1;
	if (BC_SEEN(a, O_TARGET) != BC_SEEN(a, O_PEDAL)) {
		bc_err_set(&c->e, "size --balance-bar: --target-decel and --pedal-force go together");
		return -1;
	}
	if (BC_SEEN(a, O_IDEAL_AT)) {
		/* the ideal point at deceleration Z ((X + F_D) / m at --speed) */
		struct bc_load ldv;
		struct bc_speed_terms t;
		struct bc_ideal_point ip;
		double x;

		if (bc_cli_load_at_speed(c, c->load, BC_SEEN(a, O_SPEED) ? a->speed_mps : 0, &ldv, &t))
			return -1;
		x = a->z * ldv.mass_kg - t.drag_n;
		if (!(x > 0) || bc_ideal_at(v, &ldv, x / bc_load_weight(&ldv), &ip) != BC_OK) {
			bc_err_set(&c->e, "--ideal-at: no ideal distribution at %.3f m/s^2", a->z);
			return -1;
		}
		a->share = ip.front_share;
	} else if (BC_SEEN(a, O_SPEED)) {
		bc_err_set(&c->e, "--speed goes with --ideal-at");
		return -1;
	}
	if (bc_bar_setting_for_share(v, a->share, &s, &k) != BC_OK) {
		bc_err_set(&c->e, "size --balance-bar: no bar setting gives a front share of %.4f (both circuits "
			   "must brake)", a->share);
		return -1;
	}
	af = bc_piston_area(1, v->hyd.bar.front_mc_m);
	/* the rear bore with k = (1 - S) A_f / (S A_r) at the bar's share S */
	dr = v->hyd.bar.front_mc_m * sqrt((1 - S) / (S * k));
	if (BC_SEEN(a, O_TARGET) && v->hyd.booster.present && !(v->hyd.booster.ratio > 1))
		return bc_cli_needs(c, "size --balance-bar --target-decel", "hydraulics.booster.ratio"), -1;
	if (BC_SEEN(a, O_TARGET)) {
		/* the bar at s: Pa for X = m D, pushrod s F = Pa A_f */
		struct bc_vehicle w = *v;
		struct bc_hydraulics h;
		double pa, fin;

		w.hyd.bar.front_share = s;
		w.hyd.bar.k = k;
		w.hyd.mc_diameter_m = w.hyd.bar.front_mc_m / sqrt(s);
		h = w.hyd;
		h.pedal_ratio = 1;
		if (!(a->target > 0) || !(a->pedal > 0) ||
		    bc_pressure_for_force(&w, a->target * c->load->mass_kg, &pa) != BC_OK ||
		    bc_pedal_for_pressure(&h, pa, &fin) != BC_OK) {
			bc_err_set(&c->e, "size --balance-bar: the brakes cannot give %.4g m/s^2 (or the pedal force is "
				   "not > 0)", a->target);
			return -1;
		}
		pr = fin / a->pedal;
		pf_line = pa;
		pr_line = k * pa;
	}
	bc_out_str(d, r, "load", "Load", c->load->name);
	if (BC_SEEN(a, O_IDEAL_AT))
		bc_out_num(d, r, "ideal_at", "Ideal share taken at", BC_Q_ACCEL, 3, a->z);
	if (BC_SEEN(a, O_SPEED))
		bc_out_num(d, r, "speed", "At the speed", BC_Q_SPEED, 1, a->speed_mps);
	bc_out_num(d, r, "front_share", "Target front share", BC_Q_NONE, 4, a->share);
	bc_out_num(d, r, "bar_front_share", "Bar setting s with the file's bores", BC_Q_NONE, 4, s);
	bc_out_num(d, r, "bar_ratio", "s/(1 - s)", BC_Q_NONE, 4, s / (1 - s));
	bc_out_bool(d, r, "beyond_range", "Beyond 2:1", bc_bar_beyond_range(s));
	bc_out_num(d, r, "rear_pressure_ratio", "Rear line per front line k", BC_Q_NONE, 4, k);
	bc_out_num(d, r, "bar_share", "Bar share for the bore", BC_Q_NONE, 4, S);
	bc_out_num(d, r, "front_master_cylinder_diameter", "Front master cylinder", BC_Q_SHORT, 2,
		   v->hyd.bar.front_mc_m);
	bc_out_num(d, r, "rear_master_cylinder_diameter", "Rear master cylinder for it", BC_Q_SHORT, 2, dr);
	bc_out_num(d, r, "current_rear_master_cylinder_diameter", "Rear master cylinder in the file", BC_Q_SHORT, 2,
		   v->hyd.bar.rear_mc_m);
	if (a->nsizes) {
		double std = nearest_size(a, dr), as = bc_piston_area(1, std);

		bc_out_num(d, r, "standard_master_cylinder_diameter", "Nearest standard size", BC_Q_SHORT, 2, std);
		bc_out_num(d, r, "standard_bar_front_share", "Bar setting it needs", BC_Q_NONE, 4, af / (af + k * as));
	}
	if (BC_SEEN(a, O_TARGET)) {
		bc_out_num(d, r, "target_decel", "Target deceleration", BC_Q_ACCEL, 3, a->target);
		bc_out_num(d, r, "pedal_force", "At pedal force", BC_Q_FORCE, 1, a->pedal);
		bc_out_num(d, r, "pedal_ratio", "Pedal ratio", BC_Q_NONE, 4, pr);
		bc_out_num(d, r, "pressure_front", "Front line pressure there", BC_Q_PRESSURE, 1, pf_line);
		bc_out_num(d, r, "pressure_rear", "Rear line pressure there", BC_Q_PRESSURE, 1, pr_line);
	}
	return 0;
}

int cmd_size(struct bc_cli *c, int argc, char **argv)
{
	struct size_args a;
	const struct bc_vehicle *v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root;
	double dia;
	int ax;

	memset(&a, 0, sizeof a);
	if (bc_cli_parse(c, argc, argv, bc_size_optset.defs, bc_size_optset.n, size_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (bc_cli_no_combination(c, "size"))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	if (BC_SEEN(&a, O_BAR)) {
		if (BC_SEEN(&a, O_BOOSTER_FAILURE) || BC_SEEN(&a, O_AXLE) || BC_SEEN(&a, O_PEDAL_LIMIT) || BC_SEEN(&a, O_MU)) {
			bc_err_set(&c->e, "size --balance-bar sizes the bar and its bores: --booster-failure, --axle, "
				   "--pedal-force-limit and --mu do not go with it");
			return BC_EXIT_USAGE;
		}
		if (BC_SEEN(&a, O_SHARE) + BC_SEEN(&a, O_IDEAL_AT) != 1) {
			bc_err_set(&c->e, "size --balance-bar needs one of --front-share and --ideal-at (with --bar-share, "
				   "--speed, --standard-sizes, --target-decel and --pedal-force)");
			return BC_EXIT_USAGE;
		}
		return balance_bar(c, &a) ? BC_EXIT_USAGE : BC_EXIT_OK;
	}
	if (BC_SEEN(&a, O_BAR_SHARE) || BC_SEEN(&a, O_SPEED) || BC_SEEN(&a, O_TARGET) || BC_SEEN(&a, O_PEDAL)) {
		bc_err_set(&c->e, "--bar-share, --speed, --target-decel and --pedal-force go with --balance-bar");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_SHARE) + BC_SEEN(&a, O_IDEAL_AT) + BC_SEEN(&a, O_BOOSTER_FAILURE) != 1) {
		bc_err_set(&c->e, "size needs exactly one of --front-share, --ideal-at and --booster-failure");
		return BC_EXIT_USAGE;
	}
	if ((BC_SEEN(&a, O_PEDAL_LIMIT) || BC_SEEN(&a, O_MU)) && !BC_SEEN(&a, O_BOOSTER_FAILURE)) {
		bc_err_set(&c->e, "--pedal-force-limit and --mu go with --booster-failure");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_BOOSTER_FAILURE))
		return booster_failure(c, &a) ? BC_EXIT_USAGE : BC_EXIT_OK;
	if (BC_SEEN(&a, O_IDEAL_AT)) {
		struct bc_ideal_point ip;

		if (!(a.z > 0) || bc_ideal_at(v, c->load, a.z / BC_G0, &ip) != BC_OK) {
			bc_err_set(&c->e, "--ideal-at: no ideal distribution at %.3f g (rear lift-off at %.3f g)",
				   a.z / BC_G0, c->load->a_m / c->load->h_m);
			return BC_EXIT_USAGE;
		}
		a.share = ip.front_share;
	}
	ax = sized_axle(c, &a);
	if (ax < 0)
		return BC_EXIT_USAGE;
	if (bc_piston_for_share(v, ax, a.share, &dia) != BC_OK) {
		bc_err_set(&c->e, "%s: size needs every axle from components (type: disc or drum with "
			   "piston_diameter, effective_radius and a brake factor), and a share the other axles "
			   "leave room for", c->vehicle_path);
		return BC_EXIT_USAGE;
	}
	bc_out_str(d, r, "load", "Load", c->load->name);
	if (a.axle || v->naxles > 2) {
		bc_out_str(d, r, "axle", "Sized axle", v->axle[ax].name);
		bc_out_num(d, r, "piston_diameter", "Its piston diameter", BC_Q_SHORT, 2, dia);
	}
	if (BC_SEEN(&a, O_IDEAL_AT))
		bc_out_num(d, r, "ideal_at_z", "Ideal share taken at", BC_Q_Z, 4, a.z / BC_G0);
	bc_out_num(d, r, "front_share", "Target front share", BC_Q_NONE, 4, a.share);
	bc_out_num(d, r, "rear_piston_diameter", "Rear piston diameter", BC_Q_SHORT, 2, dia);
	bc_out_num(d, r, "current_rear_piston_diameter", "Rear piston diameter in the file", BC_Q_SHORT, 2,
		   v->axle[ax].piston_diameter_m);
	bc_out_num(d, r, "current_front_share", "Front share with the file's pistons", BC_Q_NONE, 4,
		   bc_installed_share_low(v));
	if (a.nsizes) {
		double std = nearest_size(&a, dia);

		bc_out_num(d, r, "standard_piston_diameter", "Nearest standard size", BC_Q_SHORT, 2, std);
		bc_out_num(d, r, "standard_front_share", "Front share with it", BC_Q_NONE, 4, share_with(v, ax, std));
	}
	return BC_EXIT_OK;
}
