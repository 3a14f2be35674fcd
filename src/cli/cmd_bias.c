/* brakecalc bias: the dynamic brake bias (SPEC 4.17): for each friction and
 * speed the ideal point with downforce and drag, the installed brakes'
 * efficiency there and, with a balance bar, the setting that meets it. */
#include <math.h>
#include <string.h>

#include "cli.h"

enum { O_MU = 1, O_SPEED, O_SPEED_MAX, O_SPEED_STEP, O_MATCH_SPEED, O_MATCH_MU, O_GEAR };

#define BIAS_MAX_MU 32
#define BIAS_MAX_ROWS 100000

static const struct bc_optdef bias_opts[] = {
	{ "mu", 1, O_MU },
	{ "speed", 1, O_SPEED },
	{ "speed-max", 1, O_SPEED_MAX },
	{ "speed-step", 1, O_SPEED_STEP },
	{ "match-speed", 1, O_MATCH_SPEED },
	{ "match-mu", 1, O_MATCH_MU },
	{ "gear", 1, O_GEAR },
};

const struct bc_optset bc_bias_optset = BC_OPTSET(bias_opts);

struct bias_args {
	unsigned seen;
	double mu[BIAS_MAX_MU];
	size_t nmu;
	double speed_mps, speed_max_mps, speed_step_mps, match_speed_mps, match_mu;
	struct bc_qdec step_dec, speed_dec; /* as written (SPEC 4.18) */
	int gear;
};

static int bias_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct bias_args *a = state;

	switch (id) {
	case O_MU:
		a->nmu = 0; /* --mu replaces the default (an option comes once) */
		return bc_cli_mu_list(c, arg, a->mu, BIAS_MAX_MU, &a->nmu);
	case O_SPEED:
		/* a typed speed prints back as typed (SPEC 4.18) */
		if (bc_cli_qty_dec(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_mps, &a->speed_dec))
			return -1;
		c->doc.grid_unit_si = a->speed_dec.factor;
		return 0;
	case O_SPEED_MAX: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_max_mps);
	case O_SPEED_STEP: return bc_cli_qty_dec(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_step_mps, &a->step_dec);
	case O_MATCH_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->match_speed_mps);
	case O_MATCH_MU: return bc_cli_num(c, opt, arg, 1e-6, 10, &a->match_mu);
	case O_GEAR: return bc_cli_gear_opt(c, opt, arg, &a->gear);
	default: return 0;
	}
}

/* One operating point: the ideal point on mu at speed (every axle at the
 * utilisation mu f_v), the installed brakes' first lock there, and the bar
 * setting that meets the point. */
struct bias_point {
	struct bc_speed_terms t;
	struct bc_ideal_point ip;
	struct bc_mu_point mp;
	bool ideal_ok, lock_ok, falling, liftoff;
	double z, decel, bar_share;
	double drive[BC_MAX_AXLES];  /* the driveline's force on each axle (--gear) */
};

static int bias_at(struct bc_cli *c, double speed, double mu, int gear, struct bias_point *p)
{
	struct bc_vehicle vg = c->vdoc.v;
	const struct bc_vehicle *v = &vg;
	struct bc_load ldv;
	double w, x, brake[BC_MAX_AXLES];
	enum bc_status st;
	int j;

	if (gear > 0) {
		/* the tyre forces X_i are the brakes' and the driveline's */
		bc_driveline_forces(&vg, gear, speed, vg.drive_n);
		if (bc_cli_gear_locks(c, &c->vdoc.v, gear, mu, speed, speed))
			return -1;
	}
	for (j = 0; j < v->naxles; j++)
		p->drive[j] = vg.drive_n[j];
	if (bc_cli_load_at_speed(c, c->load, speed, &ldv, &p->t))
		return -1;
	w = bc_load_weight(&ldv);
	/* the ideal point: every axle at its limit (X = mu f_v (W + F_L) at
	 * constant friction) */
	p->ip.z = BC_NAN;
	st = bc_ideal_on_mu(v, &ldv, mu * p->t.friction_factor, &p->ip, &p->falling);
	p->ideal_ok = st == BC_OK;
	p->liftoff = st == BC_ELIFTOFF;
	x = p->ip.z * w;
	p->z = p->ip.z;
	p->decel = bc_speed_decel(&ldv, &p->t, x);
	p->lock_ok = bc_efficiency_at_mu(v, &ldv, mu * p->t.friction_factor, &p->mp) == BC_OK;
	p->falling |= p->mp.falling_load;
	if (p->falling)
		p->ideal_ok = p->lock_ok = false; /* past the peak load: the point is null (SPEC 4.17) */
	p->bar_share = BC_NAN;
	for (j = 0; j < v->naxles; j++)
		brake[j] = p->ideal_ok ? p->ip.axle_force_n[j] - p->drive[j] : BC_NAN;
	if (p->ideal_ok && v->hyd.bar.present)
		bc_bar_share_for_forces(v, brake, &p->bar_share);
	return 0;
}

/* The ideal point's front share of the brake forces: the tyre forces' less
 * the driveline's (the same without --gear). */
static double brake_front_share(const struct bc_vehicle *v, const struct bias_point *p)
{
	double f = 0, x = 0;
	int j;

	for (j = 0; j < v->naxles && !(fabs(p->drive[j]) > 0); j++)
		;
	if (j == v->naxles)
		return p->ip.front_share;
	for (j = 0; j < v->naxles; j++) {
		double b = p->ip.axle_force_n[j] - p->drive[j];

		x += b;
		if (bc_axle_side(v, j) == BC_FRONT)
			f += b;
	}
	return f / x;
}

static void bias_row(struct bc_cli *c, struct bc_onode *arr, double speed, double mu, const struct bias_point *p)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *row = bc_out_row(d, arr);
	bool ok = p->ideal_ok;
	double fr[BC_MAX_AXLES], dl[BC_MAX_AXLES], force[BC_MAX_AXLES], load[BC_MAX_AXLES];
	static const char *const keys[] = { "load", "downforce", "friction", "force", "driveline_force" };
	static const enum bc_qty q[] = { BC_Q_FORCE, BC_Q_FORCE, BC_Q_NONE, BC_Q_FORCE, BC_Q_FORCE };
	const double *const vals[] = { load, p->t.lift_axle_n, fr, force, dl };
	int j;

	bc_out_num(d, row, "speed", "speed", BC_Q_SPEED, 1, speed);
	bc_out_grid(row);
	bc_out_num(d, row, "mu", "mu", BC_Q_NONE, 3, mu);
	bc_out_num(d, row, "ideal_front_share", "ideal front", BC_Q_NONE, 4, ok ? brake_front_share(v, p) : BC_NAN);
	bc_out_num(d, row, "z", "z", BC_Q_Z, 4, ok ? p->z : BC_NAN);
	bc_out_num(d, row, "deceleration", "decel", BC_Q_ACCEL, 3, ok ? p->decel : BC_NAN);
	bc_out_num(d, row, "downforce", "F_L", BC_Q_FORCE, 1, p->t.lift_total_n);
	bc_out_num(d, row, "drag", "F_D", BC_Q_FORCE, 1, p->t.drag_n);
	bc_out_num(d, row, "efficiency", "E", BC_Q_NONE, 4, p->lock_ok ? p->mp.efficiency : BC_NAN);
	bc_out_num(d, row, "z_max", "z max", BC_Q_Z, 4, p->lock_ok ? p->mp.z_max : BC_NAN);
	bc_out_str(d, row, "limiting_axle", "locks first", p->lock_ok ? v->axle[p->mp.limiting].name : NULL);
	if (v->hyd.bar.present) {
		bc_out_num(d, row, "bar_front_share", "bar s", BC_Q_NONE, 4, p->bar_share);
		if (isfinite(p->bar_share))
			bc_out_bool(d, row, "bar_beyond_range", "beyond 2:1", bc_bar_beyond_range(p->bar_share));
		else
			bc_out_str(d, row, "bar_beyond_range", "beyond 2:1", NULL);
	} else {
		bc_out_num(d, row, "bar_front_share", "bar s", BC_Q_NONE, 4, BC_NAN);
		bc_out_str(d, row, "bar_beyond_range", "beyond 2:1", NULL);
	}
	bc_out_bool(d, row, "rear_liftoff", "lift-off", !p->falling && (p->liftoff || (p->lock_ok && p->mp.rear_liftoff)));
	if (v->friction.has_load)
		bc_out_bool(d, row, "falling_load", "falling load", p->falling);
	if (p->falling && !c->warned) {
		fprintf(c->err, "brakecalc: warning: on mu %g at %.1f km/h an axle's lock or the ideal point puts its "
			"tyres beyond the peak of mu N (friction.load): that row is null, and any like it\n", mu,
			speed * 3.6);
		c->warned = true;
	}
	for (j = 0; j < v->naxles; j++) {
		load[j] = ok ? p->ip.axle_load_n[j] : BC_NAN;
		force[j] = ok ? p->ip.axle_force_n[j] - p->drive[j] : BC_NAN; /* the brake's */
		fr[j] = ok && p->ip.axle_load_n[j] > 0 ? p->ip.axle_force_n[j] / p->ip.axle_load_n[j] : BC_NAN;
		dl[j] = p->drive[j]; /* 0: the clutch open */
	}
	bc_cli_axle_table(c, row, keys, q, 5, vals);
}

static void bar_object(struct bc_cli *c, struct bc_onode *o, const char *key, double s)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *b = bc_out_obj(d, o, key, "Balance bar");

	bc_out_num(d, b, "front_share", "front share s", BC_Q_NONE, 4, s);
	bc_out_num(d, b, "ratio", "s/(1 - s)", BC_Q_NONE, 4, s / (1 - s));
	bc_out_bool(d, b, "beyond_range", "beyond 2:1", bc_bar_beyond_range(s));
}

int cmd_bias(struct bc_cli *c, int argc, char **argv)
{
	struct bias_args a;
	struct bc_doc *d = &c->doc;
	const struct bc_vehicle *v;
	struct bc_onode *arr;
	long nsp, i;
	size_t k;

	memset(&a, 0, sizeof a);
	a.mu[0] = 1;
	a.nmu = 1;
	a.speed_max_mps = 200 / 3.6;
	a.speed_step_mps = 10 / 3.6;
	if (bc_cli_parse(c, argc, argv, bc_bias_optset.defs, bc_bias_optset.n, bias_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	v = &c->vdoc.v;
	if (BC_SEEN(&a, O_SPEED) && (BC_SEEN(&a, O_SPEED_MAX) || BC_SEEN(&a, O_SPEED_STEP))) {
		bc_err_set(&c->e, "bias: give --speed V or --speed-max/--speed-step, not both");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_MATCH_SPEED) != BC_SEEN(&a, O_MATCH_MU)) {
		bc_err_set(&c->e, "bias: --match-speed and --match-mu go together");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_MATCH_SPEED) && !v->hyd.bar.present)
		return bc_cli_needs(c, "bias --match-speed", "hydraulics.balance_bar"), BC_EXIT_USAGE;
	if (bc_cli_no_combination(c, "bias"))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_SPEED)) {
		nsp = 0;
	} else {
		/* SPEC 4.18: a round default grid to 200 km/h (or a given end) in the -u system */
		nsp = bc_cli_grid(c, BC_Q_SPEED, a.speed_max_mps, BC_INF, BC_SEEN(&a, O_SPEED_STEP), BC_SEEN(&a, O_SPEED_MAX),
				  a.speed_max_mps, &a.step_dec, "--speed-step/--speed-max");
		if (nsp < 0)
			return BC_EXIT_USAGE;
		if (nsp * (long)a.nmu > BIAS_MAX_ROWS) {
			bc_err_set(&c->e, "bias: at most %d rows", BIAS_MAX_ROWS);
			return BC_EXIT_USAGE;
		}
	}
	bc_out_str(d, &d->root, "load", "Load", c->load->name);
	if (BC_SEEN(&a, O_GEAR)) {
		if (bc_cli_gear_check(c, a.gear))
			return BC_EXIT_USAGE;
		bc_out_num(d, &d->root, "gear", "Gear", BC_Q_COUNT, 0, a.gear);
	} else {
		bc_out_str(d, &d->root, "gear", "Gear", NULL);
	}
	bc_out_num(d, &d->root, "installed_front_share", "Installed front share (low pressure)", BC_Q_NONE, 4,
		   bc_installed_share_low(v));
	if (v->hyd.bar.present)
		bar_object(c, &d->root, "balance_bar", v->hyd.bar.front_share);
	else
		bc_out_str(d, &d->root, "balance_bar", "Balance bar", NULL);
	arr = bc_out_arr(d, &d->root, "rows", "Dynamic bias: the ideal point at each friction and speed");
	for (k = 0; k < a.nmu; k++)
		for (i = 0; i <= nsp; i++) {
			double sp = BC_SEEN(&a, O_SPEED) ? a.speed_mps : bc_qdec_value(&a.step_dec, i, true);
			struct bias_point p;

			if (bias_at(c, sp, a.mu[k], a.gear, &p))
				return BC_EXIT_USAGE;
			bias_row(c, arr, sp, a.mu[k], &p);
		}
	if (BC_SEEN(&a, O_MATCH_SPEED)) {
		struct bias_point p;
		struct bc_onode *m = bc_out_obj(d, &d->root, "match", "Bar setting that meets the ideal point");
		double s;

		if (bias_at(c, a.match_speed_mps, a.match_mu, a.gear, &p))
			return BC_EXIT_USAGE;
		s = p.bar_share;
		bc_out_num(d, m, "speed", "speed", BC_Q_SPEED, 1, a.match_speed_mps);
		bc_out_num(d, m, "mu", "mu", BC_Q_NONE, 3, a.match_mu);
		bc_out_num(d, m, "ideal_front_share", "ideal front share", BC_Q_NONE, 4,
			   p.ideal_ok ? brake_front_share(v, &p) : BC_NAN);
		bc_out_num(d, m, "bar_front_share", "bar front share s", BC_Q_NONE, 4, s);
		bc_out_num(d, m, "bar_ratio", "s/(1 - s)", BC_Q_NONE, 4, s / (1 - s));
		if (isfinite(s))
			bc_out_bool(d, m, "beyond_range", "beyond 2:1", bc_bar_beyond_range(s));
		else
			bc_out_str(d, m, "beyond_range", "beyond 2:1", NULL);
		bc_out_num(d, m, "pivot_to_front", "pivot to front clevis", BC_Q_LENGTH, 4,
			   v->hyd.bar.clevis_m > 0 ? (1 - s) * v->hyd.bar.clevis_m : BC_NAN);
	}
	return BC_EXIT_OK;
}
