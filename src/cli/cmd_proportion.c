/* brakecalc proportion: check a proportioning valve against performance
 * triangles, or fit it with NLopt (SPEC 4.4, Gillespie Fig 3.9). */
#include <string.h>
#include <time.h>

#include "cli.h"
#include "mc.h"

enum { O_KNEE = 1, O_SLOPE, O_STRAIGHT, O_REQS, O_OPTIMIZE, O_FRONT_FIRST, O_PMAX, O_GAIN, O_GAIN_RANGE, O_WET };

static const struct bc_optdef prop_opts[] = {
	{ "knee", 1, O_KNEE },         { "slope", 1, O_SLOPE },           { "straight", 0, O_STRAIGHT },
	{ "requirements", 1, O_REQS }, { "optimize", 0, O_OPTIMIZE },     { "front-first", 0, O_FRONT_FIRST },
	{ "pressure-max", 1, O_PMAX }, { "also-gain-ratio", 0, O_GAIN }, { "gain-ratio-range", 1, O_GAIN_RANGE },
	{ "wet-road", 0, O_WET },
	BC_MC_OPTDEFS,
};

const struct bc_optset bc_proportion_optset = BC_OPTSET(prop_opts);

struct prop_args {
	unsigned seen;
	double knee, slope, pmax, ratio_lo, ratio_hi;
	const char *reqs;
	struct bc_mc_opts mc;
};

static int prop_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct prop_args *a = state;
	int rc = bc_cli_mc_opt(c, &a->mc, id, opt, arg);

	if (rc <= 0)
		return rc;
	switch (id) {
	case O_KNEE:
		if (bc_cli_qty(c, opt, arg, BC_DIM_PRESSURE, 0, &a->knee))
			return -1;
		if (!(a->knee >= 0)) {
			bc_err_set(&c->e, "--knee must be >= 0");
			return -1;
		}
		return 0;
	case O_SLOPE: return bc_cli_num(c, opt, arg, 0, 1, &a->slope);
	case O_PMAX:
		if (bc_cli_qty(c, opt, arg, BC_DIM_PRESSURE, 0, &a->pmax))
			return -1;
		if (!(a->pmax > 0)) {
			bc_err_set(&c->e, "--pressure-max must be > 0");
			return -1;
		}
		return 0;
	case O_REQS: a->reqs = arg; return 0;
	case O_GAIN_RANGE: {
		const char *comma = strchr(arg, ',');
		char lo[64];

		if (!comma || (size_t)(comma - arg) >= sizeof lo) {
			bc_err_set(&c->e, "--gain-ratio-range wants LO,HI, e.g. 0.3,1.2");
			return -1;
		}
		memcpy(lo, arg, (size_t)(comma - arg));
		lo[comma - arg] = '\0';
		if (bc_cli_num(c, opt, lo, 1e-6, 100, &a->ratio_lo) || bc_cli_num(c, opt, comma + 1, 1e-6, 100, &a->ratio_hi))
			return -1;
		if (!(a->ratio_hi > a->ratio_lo)) {
			bc_err_set(&c->e, "--gain-ratio-range: HI must exceed LO");
			return -1;
		}
		return 0;
	}
	default: return 0;
	}
}

/* Gillespie's summary of FMVSS 105 for passenger cars (SPEC 4.4). */
static int builtin_fmvss105(struct bc_cli *c, struct bc_requirement *r, struct bc_roles *ro)
{
	if (bc_vehicle_roles(&c->vdoc.v, ro) != BC_OK) {
		bc_err_set(&c->e, "%s: the built-in fmvss105 requirements need a GVWR and a lightly loaded "
			   "condition: give the loads 'role: gvwr' and 'role: lightly_loaded' (or give "
			   "requirements: in the file, or --requirements FILE)", c->vehicle_path);
		return -1;
	}
	bc_fmvss105_requirements(ro, r);
	return 0;
}

/* ---- Monte Carlo: pass probabilities (SPEC 4.11) ---- */

struct prop_mc {
	struct bc_mc_model model;
	const struct bc_requirement *reqs;
	size_t nreqs;
};

struct prop_scratch {
	struct bc_vehicle v;
	struct bc_load loads[BC_MAX_LOADS];
	bool init;            /* v holds an earlier sample (bc_mc_sample_again) */
};

/* q: each requirement passes, then all of them */
static int eval_reqs(const void *ctx, void *scratch, uint64_t i, double *q)
{
	const struct prop_mc *m = ctx;
	struct prop_scratch *s = scratch;
	bool all = true;
	size_t k;

	if ((s->init ? bc_mc_sample_again : bc_mc_sample)(&m->model, i, &s->v, s->loads) != BC_OK)
		return -1;
	s->init = true;
	for (k = 0; k < m->nreqs; k++) {
		struct bc_req_result rr;

		if (bc_requirement_eval(&s->v, &m->reqs[k], &rr) != BC_OK)
			return -1;
		q[k] = rr.pass ? 1 : 0;
		all = all && rr.pass;
	}
	q[m->nreqs] = all ? 1 : 0;
	return 0;
}

static int prop_monte_carlo(struct bc_cli *c, struct prop_args *a, const struct bc_vehicle *v,
			    const struct bc_requirement *reqs, size_t nreqs)
{
	struct prop_mc m;
	struct bc_mc_run r;
	struct bc_onode *row;
	size_t k;

	if (nreqs + 1 > BC_MC_MAX_Q) {
		bc_err_set(&c->e, "proportion --monte-carlo: at most %d requirements", BC_MC_MAX_Q - 1);
		return -1;
	}
	/* the sampled design is the one checked: the file's, the options' or the optimum */
	c->vdoc.v = *v;
	if (bc_tolerances_refresh(&c->vdoc, &c->e))
		return -1;
	bc_tolerance_model(&c->vdoc, a->mc.seed, &m.model);
	m.reqs = reqs;
	m.nreqs = nreqs;
	bc_cli_mc_run_init(c, &a->mc, &r);
	r.nq = nreqs + 1;
	r.eval = eval_reqs;
	r.ctx = &m;
	r.scratch_size = sizeof(struct prop_scratch);
	if (bc_mc_execute(&r, &c->e))
		return -1;
	row = bc_cli_rows(c, "requirements");
	for (k = 0; k < nreqs && row; k++, row = row->next)
		bc_out_num(&c->doc, row, "pass_probability", "P(pass)", BC_Q_NONE, 4, r.mean[k]);
	bc_out_num(&c->doc, &c->doc.root, "pass_probability_all", "P(all pass)", BC_Q_NONE, 4, r.mean[nreqs]);
	bc_cli_mc_report(c, &a->mc, &r);
	return 0;
}

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int cmd_proportion(struct bc_cli *c, int argc, char **argv)
{
	struct prop_args a;
	struct bc_requirement builtin[4];
	const struct bc_requirement *reqs;
	const char *set_name;
	struct bc_vehicle v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *r = &d->root, *o, *arr;
	struct bc_opt_out oo;
	size_t nreqs, i, binding = 0;
	double min_margin, t0 = 0, wall = 0;
	bool all_pass = true, front_first, have_roles = false;
	struct bc_roles roles;

	memset(&a, 0, sizeof a);
	bc_cli_mc_init(&a.mc);
	c->doc.main_table = "requirements";
	if (bc_cli_parse(c, argc, argv, bc_proportion_optset.defs, bc_proportion_optset.n, prop_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (bc_cli_no_combination(c, "proportion"))
		return BC_EXIT_USAGE;
	if (bc_cli_mc_setup(c, &a.mc, BC_SEEN(&a, O_OPTIMIZE) || BC_SEEN(&a, O_KNEE) || BC_SEEN(&a, O_SLOPE)))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "proportion --wet-road"))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_OPTIMIZE) && (BC_SEEN(&a, O_KNEE) || BC_SEEN(&a, O_SLOPE) || BC_SEEN(&a, O_STRAIGHT))) {
		bc_err_set(&c->e, "--optimize chooses the knee and slope: not with --knee, --slope or --straight");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_STRAIGHT) && (BC_SEEN(&a, O_KNEE) || BC_SEEN(&a, O_SLOPE))) {
		bc_err_set(&c->e, "--straight means no valve: not with --knee or --slope");
		return BC_EXIT_USAGE;
	}
	if ((BC_SEEN(&a, O_FRONT_FIRST) || BC_SEEN(&a, O_GAIN) || BC_SEEN(&a, O_GAIN_RANGE)) && !BC_SEEN(&a, O_OPTIMIZE)) {
		bc_err_set(&c->e, "--front-first, --also-gain-ratio and --gain-ratio-range go with --optimize");
		return BC_EXIT_USAGE;
	}
	if (BC_SEEN(&a, O_GAIN_RANGE) && !BC_SEEN(&a, O_GAIN)) {
		bc_err_set(&c->e, "--gain-ratio-range goes with --also-gain-ratio");
		return BC_EXIT_USAGE;
	}
	/* which requirements */
	if (a.reqs && strcmp(a.reqs, "fmvss105") != 0) {
		if (bc_requirements_load_file(a.reqs, &c->vdoc, &c->e))
			return BC_EXIT_USAGE;
		set_name = a.reqs;
		reqs = c->vdoc.v.reqs;
		nreqs = c->vdoc.v.nreqs;
	} else if (!a.reqs && c->vdoc.has_requirements) {
		set_name = "file";
		reqs = c->vdoc.v.reqs;
		nreqs = c->vdoc.v.nreqs;
	} else {
		if (builtin_fmvss105(c, builtin, &roles))
			return BC_EXIT_USAGE;
		have_roles = true;
		set_name = "fmvss105";
		reqs = builtin;
		nreqs = 4;
	}
	if (nreqs == 0) {
		bc_err_set(&c->e, "proportion: the requirement list is empty");
		return BC_EXIT_USAGE;
	}
	v = c->vdoc.v;
	if (!BC_SEEN(&a, O_PMAX)) {
		struct bc_vehicle straight = v;

		/* default knee range: up to the pressure at which both axles of
		 * the brakes without a valve have locked on mu = 1, any load */
		straight.valve.present = false;
		for (i = 0; i < v.nloads; i++) {
			double p = bc_pressure_both_locked(&straight, &v.loads[i]);

			if (isfinite(p) && p > a.pmax)
				a.pmax = p;
		}
		if (!(a.pmax > 0)) {
			bc_err_set(&c->e, "proportion: the brakes never lock; give --pressure-max");
			return BC_EXIT_USAGE;
		}
	}
	if (BC_SEEN(&a, O_STRAIGHT)) {
		v.valve.present = false;
	} else if (BC_SEEN(&a, O_KNEE) || BC_SEEN(&a, O_SLOPE)) {
		if ((!BC_SEEN(&a, O_KNEE) || !BC_SEEN(&a, O_SLOPE)) && !v.valve.present) {
			bc_err_set(&c->e, "give both --knee and --slope (the file has no proportioning valve)");
			return BC_EXIT_USAGE;
		}
		if (BC_SEEN(&a, O_KNEE) && v.valve.present && v.valve.type != BC_VALVE_FIXED) {
			bc_err_set(&c->e, "--knee sets a fixed valve's knee; this one is %s (its knee is sensed)",
				   v.valve.type == BC_VALVE_INERTIA ? "an inertia valve" : "load-sensing");
			return BC_EXIT_USAGE;
		}
		v.valve.present = true;
		if (BC_SEEN(&a, O_KNEE))
			v.valve.knee_pa = a.knee;
		if (BC_SEEN(&a, O_SLOPE))
			v.valve.slope = a.slope;
	} else if (BC_SEEN(&a, O_OPTIMIZE)) {
		struct bc_opt_in in = { reqs, nreqs, a.pmax, BC_SEEN(&a, O_FRONT_FIRST) != 0, BC_SEEN(&a, O_GAIN) != 0,
					0, 0 };
		enum bc_status st;

		if (in.free_gain_ratio) {
			double r0 = v.axle[BC_REAR].gain_m3 / v.axle[BC_FRONT].gain_m3;

			in.ratio_lo = BC_SEEN(&a, O_GAIN_RANGE) ? a.ratio_lo : 0.5 * r0;
			in.ratio_hi = BC_SEEN(&a, O_GAIN_RANGE) ? a.ratio_hi : 2 * r0;
			if (!(v.axle[BC_FRONT].gain_m3 > 0) || !(in.ratio_hi > in.ratio_lo)) {
				bc_err_set(&c->e, "--also-gain-ratio needs a front gain > 0");
				return BC_EXIT_USAGE;
			}
		}
		t0 = now_s();
		st = bc_opt_valve(&v, &in, &oo);
		wall = now_s() - t0;
		if (st != BC_OK) {
			bc_err_set(&c->e, "proportion --optimize: %s%s%s", bc_status_str(st), *oo.detail ? ": " : "",
				   oo.detail);
			return BC_EXIT_USAGE;
		}
		v.valve.present = true;
		v.valve.type = oo.type;
		v.valve.knee_pa = oo.knee_pa;
		v.valve.sense_knee_pa[0] = oo.sense_knee_pa[0];
		v.valve.sense_knee_pa[1] = oo.sense_knee_pa[1];
		v.valve.cut_in_z = oo.cut_in_z;
		v.valve.slope = oo.slope;
		if (in.free_gain_ratio)
			v.axle[BC_REAR].gain_m3 = oo.rear_gain_m3;
	}

	if (v.valve.present)
		v.valve.knee_pa = bc_valve_knee_at(&v, c->load); /* the knee in force at the selected load */
	bc_out_str(d, r, "requirement_set", "Requirements", set_name);
	if (have_roles) {
		o = bc_out_obj(d, r, "roles", "Load roles");
		bc_out_str(d, o, "gvwr", "GVWR", v.loads[roles.gvwr].name);
		bc_out_str(d, o, "gvwr_by", "GVWR chosen by", bc_role_how_str(roles.how_gvwr));
		bc_out_str(d, o, "lightly_loaded", "Lightly loaded", v.loads[roles.light].name);
		bc_out_str(d, o, "lightly_loaded_by", "Lightly loaded chosen by", bc_role_how_str(roles.how_light));
	}
	o = bc_out_obj(d, r, "valve", "Valve");
	bc_out_bool(d, o, "present", "Present", v.valve.present);
	bc_out_num(d, o, "knee", "Knee", BC_Q_PRESSURE, 1, v.valve.present ? v.valve.knee_pa : BC_NAN);
	bc_out_num(d, o, "slope", "Slope", BC_Q_NONE, 4, v.valve.present ? v.valve.slope : BC_NAN);
	bc_cli_valve_kind(c, o, r, &v, reqs, nreqs);
	if (BC_SEEN(&a, O_GAIN)) {
		bc_out_num(d, r, "gain_ratio", "Rear/front gain ratio (per brake)", BC_Q_NONE, 4,
			   v.axle[BC_REAR].gain_m3 / v.axle[BC_FRONT].gain_m3);
		bc_out_num(d, r, "rear_gain", "Rear gain", BC_Q_GAIN, 3, v.axle[BC_REAR].gain_m3);
	}
	for (i = 0; i < nreqs; i++) {
		/* SPEC 4.17: a requirement whose lock lies past the peak of mu N
		 * has no answer */
		struct bc_req_result rr;

		bc_requirement_eval(&v, &reqs[i], &rr);
		if (rr.falling_load) {
			bc_err_set(&c->e, "requirement '%s': on mu %g (at rest) an axle would lock beyond the peak of "
				   "mu N (friction.load)", reqs[i].name, reqs[i].mu);
			return BC_EXIT_USAGE;
		}
	}
	arr = bc_out_arr(d, r, "requirements", "Requirements");
	for (i = 0; i < nreqs; i++) {
		struct bc_req_result rr;
		struct bc_onode *row = bc_out_row(d, arr);

		bc_requirement_eval(&v, &reqs[i], &rr);
		all_pass = all_pass && rr.pass;
		bc_out_str(d, row, "name", "name", reqs[i].name);
		bc_out_str(d, row, "load", "load", v.loads[reqs[i].load].name);
		bc_out_num(d, row, "mu", "mu", BC_Q_NONE, 3, reqs[i].mu);
		bc_out_num(d, row, "required_z", "required", BC_Q_Z, 4, reqs[i].z);
		bc_out_num(d, row, "achieved_z", "achieved", BC_Q_Z, 4, rr.achieved_z);
		bc_out_num(d, row, "margin", "margin", BC_Q_PERCENT, 2, rr.margin);
		bc_out_str(d, row, "locks_first", "locks first", rr.achieved_z > 0 ? v.axle[rr.locks_first].name : NULL);
		bc_out_bool(d, row, "pass", "pass", rr.pass);
	}
	min_margin = bc_requirements_min_margin(&v, reqs, nreqs, &binding);
	front_first = !(bc_front_first_violation(&v, reqs, nreqs) > 0);
	bc_out_num(d, r, "min_margin", "Smallest margin", BC_Q_PERCENT, 2, min_margin);
	bc_out_str(d, r, "binding", "Binding requirement", reqs[binding].name);
	bc_out_bool(d, r, "front_first", "Front locks first on every mu >= 0.5", front_first);
	bc_out_bool(d, r, "pass", "All requirements met", all_pass);
	if (BC_SEEN(&a, O_OPTIMIZE)) {
		o = bc_out_obj(d, r, "optimizer", "Optimizer");
		bc_out_str(d, o, "algorithm", "Algorithm", oo.algorithm);
		bc_out_num(d, o, "evaluations", "Evaluations", BC_Q_COUNT, 0, (double)oo.evaluations);
		bc_out_num(d, o, "objective", "Objective (smallest margin)", BC_Q_NONE, 6, oo.objective);
		bc_out_num(d, o, "grid_objective", "Best of the coarse grid", BC_Q_NONE, 6, oo.grid_objective);
		bc_out_json_only(o);
		bc_out_num(d, o, "pressure_max", "Knee searched up to", BC_Q_PRESSURE, 1, a.pmax);
		bc_out_num(d, o, "wall_time", "Wall time", BC_Q_TIME, 4, wall);
		if (!all_pass)
			fprintf(c->err, "brakecalc: warning: no design passes every requirement; best compromise "
				"shown, '%s' binds (margin %.2f %%)\n", reqs[binding].name, min_margin * 100);
		if (BC_SEEN(&a, O_FRONT_FIRST) && !front_first)
			fprintf(c->err, "brakecalc: warning: no design within the bounds makes the front lock first "
				"on every requirement with mu >= 0.5\n");
	}
	if ((a.mc.seen & (1u << (BC_O_MC & 31))) && prop_monte_carlo(c, &a, &v, reqs, nreqs))
		return BC_EXIT_USAGE;
	return all_pass ? BC_EXIT_OK : BC_EXIT_FAIL;
}
