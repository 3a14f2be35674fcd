/* brakecalc efficiency: braking efficiency vs pressure (Gillespie) or vs mu (Surrey A3). */
#include <string.h>

#include "cli.h"
#include "mc.h"

enum {
	O_PMAX = 1, O_PSTEP, O_VS_MU, O_MUMAX, O_MUSTEP, O_WET, O_RISK, O_DEMAND, O_ROADMU, O_SPEED, O_GEAR, O_APM, O_MPY
};

static const struct bc_optdef eff_opts[] = {
	{ "pressure-max", 1, O_PMAX }, { "pressure-step", 1, O_PSTEP }, { "vs-mu", 0, O_VS_MU },
	{ "mu-max", 1, O_MUMAX },      { "mu-step", 1, O_MUSTEP },      { "wet-road", 0, O_WET },
	{ "lockup-risk", 0, O_RISK },  { "demand", 1, O_DEMAND },       { "road-mu", 1, O_ROADMU },
	{ "speed", 1, O_SPEED },       { "gear", 1, O_GEAR },
	{ "applications-per-mile", 1, O_APM }, { "miles-per-year", 1, O_MPY },
	BC_MC_OPTDEFS,
};

const struct bc_optset bc_efficiency_optset = BC_OPTSET(eff_opts);

/* A distribution of one draw: nominal + spread z, truncated (core draw). */
struct eff_dist {
	struct bc_tolerance t;
	bool log;          /* the draw is ln z: a lognormal */
};

struct eff_args {
	unsigned seen;
	double p_max, p_step, mu_max, mu_step, speed_mps;
	struct bc_qdec p_step_dec; /* the step as written (SPEC 4.18) */
	struct bc_mc_opts mc;
	/* the load the sweep uses: the selected one, at --speed V (SPEC 4.17) */
	const struct bc_load *ld;
	struct bc_load ld_speed;
	struct bc_speed_terms terms;
	bool at_speed;
	double fv;            /* the friction factor at that speed (at rest: f_v(0), 1 without one) */
	int gear;             /* --gear N with --vs-mu (SPEC 4.17) */
	struct bc_vehicle vg; /* the vehicle with that gear engaged at the speed */
	const char *demand, *road_mu;
	double per_mile, miles_per_year; /* Gillespie Fig 3.16's use (SPEC 4.18) */
};

static int eff_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct eff_args *a = state;
	int rc = bc_cli_mc_opt(c, &a->mc, id, opt, arg);

	if (rc <= 0)
		return rc;
	switch (id) {
	case O_DEMAND: a->demand = arg; return 0;
	case O_ROADMU: a->road_mu = arg; return 0;
	case O_PMAX: return bc_cli_qty(c, opt, arg, BC_DIM_PRESSURE, 0, &a->p_max);
	case O_PSTEP: return bc_cli_qty_dec(c, opt, arg, BC_DIM_PRESSURE, 0, &a->p_step, &a->p_step_dec);
	case O_MUMAX: return bc_cli_num(c, opt, arg, 1e-6, 10, &a->mu_max);
	case O_MUSTEP: return bc_cli_num(c, opt, arg, 1e-6, 10, &a->mu_step);
	case O_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_mps);
	case O_GEAR: return bc_cli_gear_opt(c, opt, arg, &a->gear);
	case O_APM: return bc_cli_num(c, opt, arg, 1e-9, 1e9, &a->per_mile);
	case O_MPY: return bc_cli_num(c, opt, arg, 1e-9, 1e9, &a->miles_per_year);
	default: return 0;
	}
}

static int vs_pressure(struct bc_cli *c, struct eff_args *a)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	long n, i;

	if (BC_SEEN(a, O_MUMAX) || BC_SEEN(a, O_MUSTEP)) {
		bc_err_set(&c->e, "--mu-max and --mu-step go with --vs-mu");
		return BC_EXIT_USAGE;
	}
	if (!BC_SEEN(a, O_PMAX)) {
		/* SPEC 4.18: R the pressure at which every axle has locked on mu
		 * = 1, capped at the second support's lift-off and 4.13's p_max */
		double cap = BC_INF, lift, r = bc_pressure_both_locked(v, a->ld);
		enum bc_limited_by by;

		if (!(r > 0) || !isfinite(r)) {
			bc_err_set(&c->e, "efficiency: the brakes never lock; give --pressure-max");
			return BC_EXIT_USAGE;
		}
		if (bc_cli_pressure_limit(c, "efficiency", 0, &cap, &by) != 0 || !(cap > 0))
			cap = BC_INF;
		n = bc_cli_grid(c, BC_Q_PRESSURE, r < cap ? r : cap, cap, BC_SEEN(a, O_PSTEP), false, 0, &a->p_step_dec,
				"--pressure-step/--pressure-max");
		if (n < 0)
			return BC_EXIT_USAGE;
		lift = bc_pressure_liftoff(v, a->ld, bc_qdec_value(&a->p_step_dec, n, true));
		if (lift < cap) {
			cap = lift;
			n = bc_cli_grid(c, BC_Q_PRESSURE, r < cap ? r : cap, cap, BC_SEEN(a, O_PSTEP), false, 0,
					&a->p_step_dec, "--pressure-step/--pressure-max");
		}
	} else {
		n = bc_cli_grid(c, BC_Q_PRESSURE, 0, BC_INF, BC_SEEN(a, O_PSTEP), true, a->p_max, &a->p_step_dec,
				"--pressure-step/--pressure-max");
	}
	if (n < 0)
		return BC_EXIT_USAGE;
	bc_out_str(d, &d->root, "load", "Load", c->load->name);
	if (a->at_speed)
		bc_out_num(d, &d->root, "speed", "Speed", BC_Q_SPEED, 1, a->speed_mps);
	arr = bc_out_arr(d, &d->root, "rows", "Braking efficiency vs application pressure");
	for (i = 1; i <= n; i++) {
		struct bc_pressure_point p;
		struct bc_onode *row;

		double pa = bc_qdec_value(&a->p_step_dec, i, true);

		if (bc_efficiency_at_pressure(v, a->ld, pa, &p) != BC_OK)
			break; /* rear lift-off: beyond what the model describes */
		row = bc_out_row(d, arr);
		/* a circuit at the application pressure shows the grid's decimal */
		bc_out_num(d, row, "pressure_front", "Pf", BC_Q_PRESSURE, 1, p.pressure_front_pa);
		if (!(p.pressure_front_pa < pa) && !(p.pressure_front_pa > pa))
			bc_out_grid(row);
		bc_out_num(d, row, "pressure_rear", "Pr", BC_Q_PRESSURE, 1, p.pressure_rear_pa);
		if (!(p.pressure_rear_pa < pa) && !(p.pressure_rear_pa > pa))
			bc_out_grid(row);
		bc_out_num(d, row, "force_front", "Ff", BC_Q_FORCE, 1, p.force_front_n);
		bc_out_num(d, row, "force_rear", "Fr", BC_Q_FORCE, 1, p.force_rear_n);
		bc_out_num(d, row, "z", "z", BC_Q_Z, 3, p.z);
		bc_out_num(d, row, "load_front", "Wf", BC_Q_FORCE, 1, p.load_front_n);
		bc_out_num(d, row, "load_rear", "Wr", BC_Q_FORCE, 1, p.load_rear_n);
		bc_out_num(d, row, "mu_front", "f_f", BC_Q_NONE, 3, p.mu_front);
		bc_out_num(d, row, "mu_rear", "f_r", BC_Q_NONE, 3, p.mu_rear);
		bc_out_num(d, row, "efficiency", "eta", BC_Q_PERCENT, 1, p.efficiency);
		if (a->at_speed)
			bc_out_num(d, row, "utilisation", "u", BC_Q_NONE, 3, p.utilisation);
		if (v->naxles > 2) {
			/* Gillespie Fig 3.13: each axle's braking coefficient
			 * against the application pressure, a column per axle */
			char key[64];
			int j;

			bc_out_num(d, row, "application_pressure", "Pa", BC_Q_PRESSURE, 1, pa);
			bc_out_grid(row);
			for (j = 0; j < v->naxles; j++) {
				snprintf(key, sizeof key, "f_%s", v->axle[j].name);
				/* the label lives in the document; the key is copied */
				bc_out_num(d, row, key, bc_doc_keep(d, key), BC_Q_NONE, 3, p.coefficient[j]);
			}
		}
		if (bc_cli_axle_groups(c)) {
			/* SPEC 4.14: the application pressure and the Fig 3.13 columns per axle */
			static const char *const keys[] = { "pressure", "force", "load", "braking_coefficient" };
			static const enum bc_qty q[] = { BC_Q_PRESSURE, BC_Q_FORCE, BC_Q_FORCE, BC_Q_NONE };
			const double *const vals[] = { p.pressure_pa, p.force_n, p.load_n, p.coefficient };

			if (v->naxles <= 2) {
				bc_out_num(d, row, "application_pressure", "Pa", BC_Q_PRESSURE, 1, pa);
				bc_out_json_only(row);
			}
			bc_cli_axle_table(c, row, keys, q, 4, vals);
		}
		bc_cli_couplings(c, row, p.force_n, p.z, true);
	}
	return BC_EXIT_OK;
}

static int vs_mu(struct bc_cli *c, struct eff_args *a)
{
	const struct bc_vehicle *v = a->gear > 0 ? &a->vg : &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	bool falling_warned = false;
	long n, i;

	if (BC_SEEN(a, O_PMAX) || BC_SEEN(a, O_PSTEP)) {
		bc_err_set(&c->e, "--pressure-max and --pressure-step do not go with --vs-mu");
		return BC_EXIT_USAGE;
	}
	n = bc_cli_steps(c, a->mu_step, a->mu_max, "--mu-step/--mu-max");
	if (n < 0)
		return BC_EXIT_USAGE;
	bc_out_str(d, &d->root, "load", "Load", c->load->name);
	if (a->at_speed)
		bc_out_num(d, &d->root, "speed", "Speed", BC_Q_SPEED, 1, a->speed_mps);
	arr = bc_out_arr(d, &d->root, "rows", "Braking efficiency vs tyre-road friction");
	for (i = 1; i <= n; i++) {
		struct bc_mu_point p;
		struct bc_onode *row;
		double mu = bc_cli_step_value(i, a->mu_step);
		/* the tyres' friction at the speed: mu f_v (1 at rest) */
		enum bc_status st = bc_efficiency_at_mu(v, a->ld, mu * a->fv, &p);

		p.mu = mu;
		if (p.falling_load) {
			/* SPEC 4.17: past the peak of mu N the row's lock values are null */
			int j;

			for (j = 0; j < v->naxles; j++)
				p.lock_pressure_pa[j] = p.efficiency_axle[j] = BC_NAN;
			p.efficiency = p.z_max = BC_NAN;
			p.rear_liftoff = false;
			st = BC_ENOROOT;
		}
		if (a->gear > 0 && bc_cli_gear_locks(c, &c->vdoc.v, a->gear, mu, a->speed_mps, a->speed_mps))
			return BC_EXIT_USAGE;

		row = bc_out_row(d, arr);
		bc_out_num(d, row, "mu", "mu", BC_Q_NONE, 3, p.mu);
		bc_out_num(d, row, "efficiency_front", "E_f", BC_Q_NONE, 4, bc_support_efficiency(v, &p, BC_FRONT));
		bc_out_num(d, row, "efficiency_rear", "E_r", BC_Q_NONE, 4, bc_support_efficiency(v, &p, BC_REAR));
		bc_out_num(d, row, "efficiency", "E", BC_Q_NONE, 4, p.efficiency);
		bc_out_num(d, row, "z_max", "z max", BC_Q_Z, 4, p.z_max);
		if (a->at_speed)
			bc_out_num(d, row, "deceleration_max", "decel max", BC_Q_ACCEL, 3,
				   st == BC_OK ? bc_speed_decel(a->ld, &a->terms, p.z_max * bc_load_weight(a->ld)) : BC_NAN);
		bc_out_str(d, row, "limiting_axle", "locks first",
			   st != BC_OK ? NULL : c->vdoc.v.axle[p.limiting].name);
		bc_out_num(d, row, "lock_pressure_front", "Pa lock f", BC_Q_PRESSURE, 1,
			   bc_support_lock_pressure(v, &p, BC_FRONT));
		bc_out_num(d, row, "lock_pressure_rear", "Pa lock r", BC_Q_PRESSURE, 1,
			   bc_support_lock_pressure(v, &p, BC_REAR));
		bc_out_bool(d, row, "rear_liftoff", "lift-off", p.rear_liftoff);
		if (v->friction.has_load) {
			/* SPEC 4.17: past the peak of mu N the row is null */
			bc_out_bool(d, row, "falling_load", "falling load", p.falling_load);
			if (p.falling_load && !falling_warned) {
				fprintf(c->err, "brakecalc: warning: from mu %g an axle's lock or the ideal point puts its "
					"tyres beyond the peak of mu N (friction.load): those rows are null\n", mu);
				falling_warned = true;
			}
		}
		{
			static const char *const keys[] = { "lock_pressure", "efficiency" };
			static const enum bc_qty q[] = { BC_Q_PRESSURE, BC_Q_NONE };
			const double *const vals[] = { p.lock_pressure_pa, p.efficiency_axle };

			bc_cli_axle_table(c, row, keys, q, 2, vals);
		}
		if (bc_is_combination(v)) {
			/* SPEC 4.15: the lock order, and the couplings at the first lock */
			double f[BC_MAX_AXLES], x = 0;
			int j;

			bc_cli_lock_order(c, row, p.lock_pressure_pa);
			if (st == BC_OK && !p.rear_liftoff) {
				bc_axle_forces(v, p.lock_pressure_pa[p.limiting], f);
				for (j = 0; j < v->naxles; j++)
					x += f[j];
				bc_cli_couplings(c, row, f, x / bc_load_weight(a->ld), true);
			}
		}
	}
	return BC_EXIT_OK;
}


/* ---- Monte Carlo (SPEC 4.11) ---- */

#define MC_MAX_MU 32
/* draw counters of the lockup-risk inputs, apart from the tolerances' */
#define PATH_DEMAND 1000u
#define PATH_ROAD_MU 1001u

struct eff_mc {
	struct bc_mc_model model;
	size_t load;
	long nmu;
	double mu[MC_MAX_MU];
	struct eff_dist demand, road_mu;
	int stride;           /* q per mu: 3, and 3 more on a combination */
	bool at_speed;        /* each sample's load at this speed (SPEC 4.17) */
	double speed_mps, fv; /* fv: the friction factor at rest (1 without one) */
};

struct eff_scratch {
	struct bc_vehicle v;
	struct bc_load loads[BC_MAX_LOADS];
	bool init;            /* v holds an earlier sample (bc_mc_sample_again) */
	double e[MC_MAX_MU], z[MC_MAX_MU], rf[MC_MAX_MU];
};

/* q: per mu, efficiency, z_max and whether the rear locks first */
static int eval_vs_mu(const void *ctx, void *scratch, uint64_t i, double *q)
{
	const struct eff_mc *m = ctx;
	struct eff_scratch *s = scratch;
	struct bc_curve cv;
	struct bc_load ldv;
	const struct bc_load *ld = &s->loads[m->load];
	double mu_speed[MC_MAX_MU];
	const double *mu = m->mu;
	long k;

	if ((s->init ? bc_mc_sample_again : bc_mc_sample)(&m->model, i, &s->v, s->loads) != BC_OK)
		return -1;
	s->init = true;
	bc_mc_valve_at_load(&s->v, &s->loads[m->load]);
	bc_curve_init(&s->v, &cv);
	if (m->at_speed) {
		struct bc_speed_terms t;

		if (bc_load_at_speed(&s->v, ld, m->speed_mps, &ldv, &t) != BC_OK)
			return -1;
		ld = &ldv;
		for (k = 0; k < m->nmu; k++)
			mu_speed[k] = m->mu[k] * t.friction_factor;
		mu = mu_speed;
	} else if (fabs(m->fv - 1) > 0) {
		for (k = 0; k < m->nmu; k++)
			mu_speed[k] = m->mu[k] * m->fv;
		mu = mu_speed;
	}
	if (m->stride > 3) {
		/* a combination: which axle locks first, and what follows (SPEC 4.15) */
		struct bc_mu_point p[MC_MAX_MU];
		enum bc_status st[MC_MAX_MU];

		bc_curve_efficiency_sweep(&cv, ld, mu, (size_t)m->nmu, p, st);
		for (k = 0; k < m->nmu; k++) {
			double *o = &q[m->stride * k];
			enum bc_lock_consequence lc = st[k] == BC_OK && !p[k].rear_liftoff
							      ? bc_lock_consequence(&s->v, p[k].limiting) : BC_LOCK_NONE;

			o[0] = st[k] == BC_OK ? p[k].efficiency : BC_NAN;
			o[1] = st[k] == BC_OK ? p[k].z_max : BC_NAN;
			o[2] = lc != BC_LOCK_NONE && bc_axle_side(&s->v, p[k].limiting) == BC_REAR ? 1 : 0;
			o[3] = lc == BC_LOCK_STEERING ? 1 : 0;
			o[4] = lc == BC_LOCK_JACKKNIFE ? 1 : 0;
			o[5] = lc == BC_LOCK_TRAILER_SWING ? 1 : 0;
		}
		return 0;
	}
	bc_curve_zmax_sweep(&cv, ld, mu, (size_t)m->nmu, s->e, s->z, s->rf);
	for (k = 0; k < m->nmu; k++) {
		q[3 * k] = s->e[k];
		q[3 * k + 1] = s->z[k];
		q[3 * k + 2] = s->rf[k];
	}
	return 0;
}

static double dist_draw(const struct eff_dist *d, uint64_t seed, uint64_t i, uint32_t path, bool *ok)
{
	double x;

	*ok = bc_tolerance_draw(&d->t, d->t.nominal, seed, i, path, &x) == BC_OK;
	return d->log ? exp(x) : x;
}

/* q: rear locks first, any wheel locks (per application) */
static int eval_risk(const void *ctx, void *scratch, uint64_t i, double *q)
{
	const struct eff_mc *m = ctx;
	struct eff_scratch *s = scratch;
	struct bc_curve cv;
	struct bc_mu_point p;
	double z, mu;
	bool ok1, ok2;

	if ((s->init ? bc_mc_sample_again : bc_mc_sample)(&m->model, i, &s->v, s->loads) != BC_OK)
		return -1;
	s->init = true;
	z = dist_draw(&m->demand, m->model.seed, i, PATH_DEMAND, &ok1);
	mu = dist_draw(&m->road_mu, m->model.seed, i, PATH_ROAD_MU, &ok2);
	if (!ok1 || !ok2)
		return -1;
	bc_mc_valve_at_load(&s->v, &s->loads[m->load]);
	bc_curve_init(&s->v, &cv);
	if (bc_curve_efficiency_at_mu(&cv, &s->loads[m->load], mu, &p) != BC_OK || !(z > p.z_max)) {
		q[0] = q[1] = 0; /* nothing locks, or the demand stays below the first lock */
		return 0;
	}
	q[0] = bc_axle_side(&s->v, p.limiting) == BC_REAR ? 1 : 0;
	q[1] = 1;
	return 0;
}

static int run_mc(struct bc_cli *c, struct eff_args *a, struct eff_mc *m, struct bc_mc_run *r)
{
	bc_tolerance_model(&c->vdoc, a->mc.seed, &m->model);
	m->load = c->load_idx;
	r->ctx = m;
	r->scratch_size = sizeof(struct eff_scratch);
	if (bc_mc_execute(r, &c->e))
		return BC_EXIT_USAGE;
	bc_cli_mc_report(c, &a->mc, r);
	return BC_EXIT_OK;
}

/* The rows of vs_mu gain the Monte Carlo columns. */
static int vs_mu_mc(struct bc_cli *c, struct eff_args *a, long n)
{
	struct eff_mc m;
	struct bc_mc_run r;
	struct bc_onode *row;
	long k;
	int rc;

	if (n > MC_MAX_MU) {
		bc_err_set(&c->e, "efficiency --monte-carlo: at most %d friction values (got %ld)", MC_MAX_MU, n);
		return BC_EXIT_USAGE;
	}
	memset(&m, 0, sizeof m);
	m.nmu = n;
	m.at_speed = a->at_speed;
	m.speed_mps = a->speed_mps;
	m.fv = a->fv;
	m.stride = bc_is_combination(&c->vdoc.v) ? 6 : 3;
	for (k = 0; k < n; k++)
		m.mu[k] = bc_cli_step_value(k + 1, a->mu_step);
	bc_cli_mc_run_init(c, &a->mc, &r);
	r.nq = (size_t)(m.stride * n);
	r.eval = eval_vs_mu;
	for (k = 0; k < n; k++) {
		static const double p[] = { 0.05, 0.50, 0.95 };

		/* z_max = efficiency x mu in every sample, a non-decreasing map:
		 * its order statistics are the efficiency's times mu, exactly */
		for (int j = 0; j < 3; j++) {
			r.target_q[r.ntargets] = (size_t)(m.stride * k);
			r.target_p[r.ntargets++] = p[j];
		}
	}
	rc = run_mc(c, a, &m, &r);
	if (rc != BC_EXIT_OK)
		return rc;
	row = bc_cli_rows(c, "rows");
	for (k = 0; k < n && row; k++, row = row->next) {
		struct bc_doc *d = &c->doc;
		const double *pc = &r.pct[3 * k], *mean = &r.mean[m.stride * k];

		bc_out_num(d, row, "efficiency_mean", "E mean", BC_Q_NONE, 4, mean[0]);
		if (a->mc.percentiles) {
			bc_out_num(d, row, "efficiency_p05", "E p5", BC_Q_NONE, 4, pc[0]);
			bc_out_num(d, row, "efficiency_p50", "E p50", BC_Q_NONE, 4, pc[1]);
			bc_out_num(d, row, "efficiency_p95", "E p95", BC_Q_NONE, 4, pc[2]);
		}
		bc_out_num(d, row, "z_max_mean", "z max mean", BC_Q_Z, 4, mean[1]);
		if (a->mc.percentiles && !a->at_speed && !c->vdoc.v.friction.has_load && !(fabs(a->fv - 1) > 0)) {
			bc_out_num(d, row, "z_max_p05", "z max p5", BC_Q_Z, 4, pc[0] * m.mu[k]);
			bc_out_num(d, row, "z_max_p50", "z max p50", BC_Q_Z, 4, pc[1] * m.mu[k]);
			bc_out_num(d, row, "z_max_p95", "z max p95", BC_Q_Z, 4, pc[2] * m.mu[k]);
		}
		bc_out_num(d, row, "p_rear_first", "P(rear first)", BC_Q_NONE, 4, mean[2]);
		if (m.stride > 3) {
			/* SPEC 4.15: what the first lock is, in probability */
			if (c->fmt != BC_FMT_JSON) {
				bc_out_num(d, row, "p_steering", "P(steering)", BC_Q_NONE, 4, mean[3]);
				bc_out_num(d, row, "p_jackknife", "P(jackknife)", BC_Q_NONE, 4, mean[4]);
				bc_out_num(d, row, "p_trailer_swing", "P(trailer swing)", BC_Q_NONE, 4, mean[5]);
			} else {
				struct bc_onode *o = bc_out_obj(d, row, "p_first_lock", "P(first lock)");

				bc_out_num(d, o, "steering", "steering", BC_Q_NONE, 4, mean[3]);
				bc_out_num(d, o, "jackknife", "jackknife", BC_Q_NONE, 4, mean[4]);
				bc_out_num(d, o, "trailer_swing", "trailer swing", BC_Q_NONE, 4, mean[5]);
			}
		}
	}
	return BC_EXIT_OK;
}

/* "Z1:P1,Z2:P2" (exceedance points) or "lognormal:MEDIAN,SIGMA". */
static int parse_demand(struct bc_cli *c, const char *spec, struct eff_dist *d, double *median, double *sigma)
{
	char buf[128], *comma, *c1, *c2;
	double z1, p1, z2, p2;

	memset(d, 0, sizeof *d);
	if (strlen(spec) >= sizeof buf)
		goto bad;
	strcpy(buf, spec);
	if (strncmp(buf, "lognormal:", 10) == 0) {
		comma = strchr(buf + 10, ',');
		if (!comma)
			goto bad;
		*comma = '\0';
		if (bc_cli_qty(c, "--demand", buf + 10, BC_DIM_ACCEL, 0, median) ||
		    bc_cli_num(c, "--demand", comma + 1, 1e-6, 10, sigma))
			return -1;
		*median /= BC_G0;
		if (!(*median > 0)) {
			bc_err_set(&c->e, "--demand: the median must be > 0");
			return -1;
		}
	} else {
		comma = strchr(buf, ',');
		if (!comma)
			goto bad;
		*comma = '\0';
		c1 = strrchr(buf, ':');
		c2 = strrchr(comma + 1, ':');
		if (!c1 || !c2)
			goto bad;
		*c1 = *c2 = '\0';
		if (bc_cli_qty(c, "--demand", buf, BC_DIM_ACCEL, 0, &z1) ||
		    bc_cli_num(c, "--demand", c1 + 1, 1e-12, 1 - 1e-12, &p1) ||
		    bc_cli_qty(c, "--demand", comma + 1, BC_DIM_ACCEL, 0, &z2) ||
		    bc_cli_num(c, "--demand", c2 + 1, 1e-12, 1 - 1e-12, &p2))
			return -1;
		if (bc_lognormal_fit(z1 / BC_G0, p1, z2 / BC_G0, p2, median, sigma) != BC_OK) {
			bc_err_set(&c->e, "--demand: want 0 < Z1 < Z2 with P1 > P2 (a larger demand is rarer), got '%.60s'",
				   spec);
			return -1;
		}
	}
	d->log = true;
	d->t.dist = BC_DIST_NORMAL;
	d->t.nominal = log(*median);
	d->t.spread = *sigma;
	d->t.lo = -BC_INF;
	d->t.hi = BC_INF;
	return 0;
bad:
	bc_err_set(&c->e, "--demand: expected Z1:P1,Z2:P2 (e.g. 0.2g:20%%,0.35g:1%%) or lognormal:MEDIAN,SIGMA, got '%.60s'",
		   spec);
	return -1;
}

/* "MU", "uniform:LO,HI" or "normal:MEAN,SIGMA" (truncated to (0, 2]). */
static int parse_road_mu(struct bc_cli *c, const char *spec, struct eff_dist *d)
{
	char buf[128], *comma;
	double x, y;
	bool uni;

	memset(d, 0, sizeof *d);
	d->t.lo = 0;
	d->t.lo_open = true;
	d->t.hi = 2;
	if (strlen(spec) >= sizeof buf)
		goto bad;
	strcpy(buf, spec);
	uni = strncmp(buf, "uniform:", 8) == 0;
	if (!uni && strncmp(buf, "normal:", 7) != 0) {
		if (bc_cli_num(c, "--road-mu", buf, 1e-6, 2, &d->t.nominal))
			return -1;
		return 0;
	}
	comma = strchr(buf, ',');
	if (!comma)
		goto bad;
	*comma = '\0';
	if (bc_cli_num(c, "--road-mu", buf + (uni ? 8 : 7), uni ? 0 : 1e-6, 2, &x) ||
	    bc_cli_num(c, "--road-mu", comma + 1, 0, 2, &y))
		return -1;
	if (uni) {
		if (!(y > x)) {
			bc_err_set(&c->e, "--road-mu uniform:LO,HI wants LO < HI");
			return -1;
		}
		d->t.dist = BC_DIST_UNIFORM;
		d->t.nominal = (x + y) / 2;
		d->t.spread = (y - x) / 2;
		d->t.lo = x;
		d->t.lo_open = false;
		d->t.hi = y;
	} else {
		d->t.dist = BC_DIST_NORMAL;
		d->t.nominal = x;
		d->t.spread = y;
	}
	return 0;
bad:
	bc_err_set(&c->e, "--road-mu: expected MU, uniform:LO,HI or normal:MEAN,SIGMA, got '%.60s'", spec);
	return -1;
}

/* An option-style message about a file's lockup_risk: value, located there. */
static int file_spec_error(struct bc_cli *c, const char *key, const struct bc_pos *pos)
{
	char msg[sizeof c->e.msg];
	const char *m = c->e.msg;

	if (strncmp(m, "--", 2) == 0) { /* drop the option's name */
		m += strcspn(m, " :");
		m += strspn(m, " :");
	}
	snprintf(msg, sizeof msg, "%s", m);
	bc_err_at(&c->e, pos, "lockup_risk.%s: %s", key, msg);
	return BC_EXIT_USAGE;
}

/* "one in 3.5 weeks": the mean interval between lockups, in days, weeks or
 * years (365.25 days a year). */
static void interval_text(char *buf, size_t len, double per_year)
{
	double years = 1 / per_year;

	if (!(per_year > 0))
		snprintf(buf, len, "never");
	else if (years * 365.25 < 14)
		snprintf(buf, len, "one in %.1f days", years * 365.25);
	else if (years < 1)
		snprintf(buf, len, "one in %.1f weeks", years * 365.25 / 7);
	else
		snprintf(buf, len, "one in %.1f years", years);
}

/* Lockups a year (Gillespie ch. 3, Fig 3.16; SPEC 4.18): the probability per
 * application times applications per mile times miles a year. */
static void lockups_per_year(struct bc_cli *c, const struct eff_args *a, double p_any, double p_rear)
{
	struct bc_doc *d = &c->doc;
	double n = a->per_mile * a->miles_per_year;
	char buf[64];

	bc_out_num(d, &d->root, "applications_per_mile", "Brake applications per mile", BC_Q_NONE, 4, a->per_mile);
	bc_out_num(d, &d->root, "miles_per_year", "Miles a year", BC_Q_NONE, 0, a->miles_per_year);
	bc_out_num(d, &d->root, "applications_per_year", "Brake applications a year", BC_Q_NONE, 0, n);
	bc_out_num(d, &d->root, "lockups_per_year", "Lockups a year, any wheel", BC_Q_NONE, 2, p_any * n);
	interval_text(buf, sizeof buf, p_any * n);
	bc_out_str(d, &d->root, "lockup_interval", "Lockups, any wheel", buf);
	bc_out_table_only(&d->root);
	bc_out_num(d, &d->root, "rear_first_lockups_per_year", "Lockups a year, rear first", BC_Q_NONE, 2, p_rear * n);
	interval_text(buf, sizeof buf, p_rear * n);
	bc_out_str(d, &d->root, "rear_first_lockup_interval", "Lockups, rear first", buf);
	bc_out_table_only(&d->root);
}

static int lockup_risk(struct bc_cli *c, struct eff_args *a)
{
	struct eff_mc m;
	struct bc_mc_run r;
	struct bc_doc *d = &c->doc;
	struct bc_onode *o;
	double median, sigma;
	int rc;

	if (!(a->mc.seen & (1u << (BC_O_MC & 31)))) {
		bc_err_set(&c->e, "--lockup-risk needs --monte-carlo N");
		return BC_EXIT_USAGE;
	}
	if (!a->road_mu && !c->vdoc.risk_road_mu) {
		bc_err_set(&c->e, "--lockup-risk needs --road-mu MU, uniform:LO,HI or normal:MEAN,SIGMA "
			   "(or lockup_risk: {road_mu: ...} in the vehicle file)");
		return BC_EXIT_USAGE;
	}
	memset(&m, 0, sizeof m);
	/* the options, else the file's lockup_risk: (errors located there) */
	if (a->demand || !c->vdoc.risk_demand) {
		if (parse_demand(c, a->demand ? a->demand : "0.2g:20%,0.35g:1%", &m.demand, &median, &sigma))
			return BC_EXIT_USAGE;
	} else if (parse_demand(c, c->vdoc.risk_demand, &m.demand, &median, &sigma)) {
		return file_spec_error(c, "demand", &c->vdoc.risk_demand_pos);
	}
	if (a->road_mu) {
		if (parse_road_mu(c, a->road_mu, &m.road_mu))
			return BC_EXIT_USAGE;
	} else if (parse_road_mu(c, c->vdoc.risk_road_mu, &m.road_mu)) {
		return file_spec_error(c, "road_mu", &c->vdoc.risk_road_mu_pos);
	}
	bc_cli_mc_run_init(c, &a->mc, &r);
	r.nq = 2;
	r.eval = eval_risk;
	rc = run_mc(c, a, &m, &r);
	if (rc != BC_EXIT_OK)
		return rc;
	bc_out_str(d, &d->root, "load", "Load", c->load->name);
	o = bc_out_obj(d, &d->root, "demand", "Deceleration demand (lognormal)");
	bc_out_num(d, o, "median_z", "median", BC_Q_Z, 4, median);
	bc_out_num(d, o, "sigma", "sigma of ln z", BC_Q_NONE, 4, sigma);
	o = bc_out_obj(d, &d->root, "road_mu", "Road friction");
	bc_out_str(d, o, "distribution", "distribution",
		   !(m.road_mu.t.spread > 0) ? "fixed" : m.road_mu.t.dist == BC_DIST_UNIFORM ? "uniform" : "normal");
	bc_out_num(d, o, "center", "centre", BC_Q_NONE, 4, m.road_mu.t.nominal);
	bc_out_num(d, o, "spread", "sigma or half range", BC_Q_NONE, 4, m.road_mu.t.spread);
	bc_out_num(d, &d->root, "p_rear_first_per_application", "P(rear locks first) per application", BC_Q_NONE, 6,
		   r.mean[0]);
	bc_out_num(d, &d->root, "p_any_lock_per_application", "P(any wheel locks) per application", BC_Q_NONE, 6,
		   r.mean[1]);
	lockups_per_year(c, a, r.mean[1], r.mean[0]);
	return BC_EXIT_OK;
}

int cmd_efficiency(struct bc_cli *c, int argc, char **argv)
{
	struct eff_args a;

	int rc;

	memset(&a, 0, sizeof a);
	a.mu_max = 1.0;
	a.mu_step = 0.1;
	a.per_mile = 1.5;          /* Gillespie Fig 3.16 */
	a.miles_per_year = 10000;
	bc_cli_mc_init(&a.mc);
	if (bc_cli_parse(c, argc, argv, bc_efficiency_optset.defs, bc_efficiency_optset.n, eff_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "efficiency --wet-road"))
		return BC_EXIT_USAGE;
	if ((BC_SEEN(&a, O_DEMAND) || BC_SEEN(&a, O_ROADMU) || BC_SEEN(&a, O_APM) || BC_SEEN(&a, O_MPY)) &&
	    !BC_SEEN(&a, O_RISK)) {
		bc_err_set(&c->e, "--demand, --road-mu, --applications-per-mile and --miles-per-year go with --lockup-risk");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_RISK) && (BC_SEEN(&a, O_VS_MU) || BC_SEEN(&a, O_PMAX) || BC_SEEN(&a, O_PSTEP) ||
				    BC_SEEN(&a, O_MUMAX) || BC_SEEN(&a, O_MUSTEP))) {
		bc_err_set(&c->e, "--lockup-risk takes no sweep options (--vs-mu, --pressure-*, --mu-*)");
		return BC_EXIT_USAGE;
	}
	if ((a.mc.seen & (1u << (BC_O_MC & 31))) && !BC_SEEN(&a, O_VS_MU) && !BC_SEEN(&a, O_RISK)) {
		bc_err_set(&c->e, "--monte-carlo goes with --vs-mu or --lockup-risk");
		return BC_EXIT_USAGE;
	}
	if (bc_cli_mc_setup(c, &a.mc, false))
		return BC_EXIT_USAGE;
	a.ld = c->load;
	a.fv = bc_friction_speed_factor(&c->vdoc.v, 0);
	if (BC_SEEN(&a, O_SPEED)) {
		if (BC_SEEN(&a, O_RISK)) {
			bc_err_set(&c->e, "--speed does not go with --lockup-risk (its demand is at rest)");
			return BC_EXIT_USAGE;
		}
		if (bc_cli_load_at_speed(c, c->load, a.speed_mps, &a.ld_speed, &a.terms))
			return BC_EXIT_USAGE;
		a.ld = &a.ld_speed;
		a.at_speed = true;
		a.fv = a.terms.friction_factor;
	}
	if (BC_SEEN(&a, O_GEAR)) {
		if (!BC_SEEN(&a, O_VS_MU) || (a.mc.seen & (1u << (BC_O_MC & 31)))) {
			bc_err_set(&c->e, "--gear goes with --vs-mu (not with --monte-carlo)");
			return BC_EXIT_USAGE;
		}
		if (bc_cli_gear_check(c, a.gear))
			return BC_EXIT_USAGE;
		a.vg = c->vdoc.v;
		bc_driveline_forces(&a.vg, a.gear, a.speed_mps, a.vg.drive_n);
	}
	if (BC_SEEN(&a, O_RISK))
		return lockup_risk(c, &a);
	rc = BC_SEEN(&a, O_VS_MU) ? vs_mu(c, &a) : vs_pressure(c, &a);
	if (rc == BC_EXIT_OK && (a.mc.seen & (1u << (BC_O_MC & 31))))
		rc = vs_mu_mc(c, &a, bc_cli_steps(c, a.mu_step, a.mu_max, "--mu-step/--mu-max"));
	return rc;
}
