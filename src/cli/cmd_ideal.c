/* brakecalc ideal: ideal distribution, lockup lines, critical deceleration (SPEC 4.1). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

enum { O_ZMAX = 1, O_ZSTEP, O_MU, O_ALL, O_WET, O_SPEED };

#define MAX_MU 32

static const struct bc_optdef ideal_opts[] = {
	{ "z-max", 1, O_ZMAX }, { "z-step", 1, O_ZSTEP }, { "mu", 1, O_MU }, { "all-loads", 0, O_ALL },
	{ "wet-road", 0, O_WET }, { "speed", 1, O_SPEED },
};

const struct bc_optset bc_ideal_optset = BC_OPTSET(ideal_opts);

struct ideal_args {
	unsigned seen;
	double z_max, z_step, speed_mps;
	double mu[MAX_MU];
	size_t nmu;
};

static int ideal_opt(struct bc_cli *c, void *state, int id, const char *opt, const char *arg)
{
	struct ideal_args *a = state;

	switch (id) {
	case O_ZMAX: return bc_cli_num(c, opt, arg, 1e-6, 10, &a->z_max);
	case O_ZSTEP: return bc_cli_num(c, opt, arg, 1e-6, 10, &a->z_step);
	case O_MU: return bc_cli_mu_list(c, arg, a->mu, MAX_MU, &a->nmu);
	case O_SPEED: return bc_cli_qty(c, opt, arg, BC_DIM_SPEED, 0, &a->speed_mps);
	default: return 0;
	}
}

static int ideal_load(struct bc_cli *c, const struct ideal_args *a, const struct bc_load *ld0,
		      struct bc_onode *o, long nrows)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr, *row;
	double L = v->wheelbase_m, phi = bc_installed_share_low(v), fv = bc_friction_speed_factor(v, 0), n_total;
	bool linear = bc_installed_is_linear(v), at_speed = BC_SEEN(a, O_SPEED);
	struct bc_speed_terms t;
	struct bc_load ldv;
	const struct bc_load *ld = ld0;
	long i;
	size_t k;

	if (at_speed) {
		/* SPEC 4.17: the loads, lockup lines and limits at that speed */
		if (bc_cli_load_at_speed(c, ld0, a->speed_mps, &ldv, &t))
			return -1;
		ld = &ldv;
		fv = t.friction_factor;
	}
	n_total = bc_load_weight(ld) + ld->lift_n;
	bc_out_str(d, o, "load", "Load", ld->name);
	if (at_speed) {
		bc_out_num(d, o, "speed", "Speed", BC_Q_SPEED, 1, a->speed_mps);
		bc_cli_speed_aero(c, o, &t, o == &d->root);
	}
	bc_out_num(d, o, "installed_front_share", "Installed front share (low pressure)", BC_Q_NONE, 4, phi);
	bc_out_num(d, o, "critical_z", "Critical deceleration z_c (both axles lock)", BC_Q_Z, 4,
		   linear && !bc_is_combination(v) ? bc_critical_z(ld, L, phi) : BC_NAN);
	/* a combination lifts off where its balance says (the rows end there) */
	bc_out_num(d, o, "liftoff_z", at_speed ? "Rear lift-off at that speed" : "Rear lift-off at z = a/h", BC_Q_Z, 4,
		   bc_is_combination(v) ? BC_NAN : ld->a_m / ld->h_m);
	arr = bc_out_arr(d, o, "rows", "Ideal distribution");
	for (i = 0; i <= nrows; i++) {
		struct bc_ideal_point p;

		if (bc_ideal_at(v, ld, bc_cli_step_value(i, a->z_step), &p) != BC_OK)
			break; /* the rear axle has lifted off: no negative loads */
		row = bc_out_row(d, arr);
		bc_out_num(d, row, "z", "z", BC_Q_Z, 3, p.z);
		bc_out_num(d, row, "front_force", "Ff", BC_Q_FORCE, 1, p.front_force_n);
		bc_out_num(d, row, "rear_force", "Fr", BC_Q_FORCE, 1, p.rear_force_n);
		bc_out_num(d, row, "front_share", "Ff/(Ff+Fr)", BC_Q_NONE, 4, p.front_share);
		bc_out_num(d, row, "front_load", "Wf", BC_Q_FORCE, 1, p.front_load_n);
		bc_out_num(d, row, "rear_load", "Wr", BC_Q_FORCE, 1, p.rear_load_n);
		if (at_speed)
			bc_out_num(d, row, "utilisation", "u", BC_Q_NONE, 4, p.z * bc_load_weight(ld) / n_total);
		{
			/* SPEC 4.14: each axle at f_j = z, its share of the brake force */
			static const char *const keys[] = { "force", "load", "share" };
			static const enum bc_qty q[] = { BC_Q_FORCE, BC_Q_FORCE, BC_Q_NONE };
			double share[BC_MAX_AXLES];
			const double *const vals[] = { p.axle_force_n, p.axle_load_n, share };
			int j;

			for (j = 0; j < v->naxles; j++)
				share[j] = p.axle_load_n[j] / n_total;

			bc_cli_axle_table(c, row, keys, q, 3, vals);
		}
		/* SPEC 4.15: the couplings that follow (H = z V) */
		bc_cli_couplings_of(c, row, p.coupling_h_n, p.coupling_v_n, true);
	}
	if (!a->nmu)
		return 0;
	arr = bc_out_arr(d, o, "lockup",
			 bc_is_combination(v) ? "Installed distribution's locks" : "Lockup lines (Ff = intercept + slope Fr)");
	for (k = 0; k < a->nmu; k++) {
		struct bc_lockup lk;

		double mu = a->mu[k] * fv; /* the tyres' friction at that speed */

		bc_lockup_lines(v, ld, mu, &lk);
		row = bc_out_row(d, arr);
		bc_out_num(d, row, "mu", "mu", BC_Q_NONE, 3, a->mu[k]);
		if (bc_is_combination(v)) {
			/* no two-support lines: each axle's lock z and the order */
			struct bc_mu_point mp;
			int j;

			if (bc_efficiency_at_mu(v, ld, mu, &mp) != BC_OK)
				for (j = 0; j < v->naxles; j++)
					mp.lock_pressure_pa[j] = mp.efficiency_axle[j] = BC_NAN;
			bc_out_num(d, row, "z_max", "z max", BC_Q_Z, 4, mp.efficiency * mu);
			bc_cli_lock_order(c, row, mp.lock_pressure_pa);
			if (bc_cli_axle_groups(c)) {
				static const char *const keys[] = { "lock_z", "lock_pressure" };
				static const enum bc_qty q[] = { BC_Q_NONE, BC_Q_PRESSURE };
				double lz[BC_MAX_AXLES];
				const double *const vals[] = { lz, mp.lock_pressure_pa };

				for (j = 0; j < v->naxles; j++)
					lz[j] = mp.efficiency_axle[j] * mu;
				bc_cli_axle_table(c, row, keys, q, 2, vals);
			}
			continue;
		}
		if (bc_friction_by_load(&v->friction)) {
			/* SPEC 4.17: with a load sensitivity the lockup lines are curves:
			 * only their meeting point, the ideal point on mu */
			struct bc_ideal_point ip;
			bool falling = false;
			bool ok = bc_ideal_on_mu(v, ld, mu, &ip, &falling) == BC_OK && !falling;

			lk.front_intercept_n = lk.front_slope = lk.rear_intercept_n = lk.rear_slope = BC_NAN;
			lk.meet_front_n = ok ? ip.front_force_n : BC_NAN;
			lk.meet_rear_n = ok ? ip.rear_force_n : BC_NAN;
			bc_out_bool(d, row, "falling_load", "falling load", falling);
			if (falling && !c->warned) {
				fprintf(c->err, "brakecalc: warning: on mu %g the ideal point puts an axle's tyres beyond "
					"the peak of mu N (friction.load): its lockup entry is null\n", a->mu[k]);
				c->warned = true;
			}
		}
		bc_out_num(d, row, "front_intercept", "front Ff(0)", BC_Q_FORCE, 1, lk.front_intercept_n);
		bc_out_num(d, row, "front_slope", "front dFf/dFr", BC_Q_NONE, 4, lk.front_slope);
		bc_out_num(d, row, "rear_intercept", "rear Ff(0)", BC_Q_FORCE, 1, lk.rear_intercept_n);
		bc_out_num(d, row, "rear_slope", "rear dFf/dFr", BC_Q_NONE, 4, lk.rear_slope);
		bc_out_num(d, row, "meet_front_force", "meet Ff", BC_Q_FORCE, 1, lk.meet_front_n);
		bc_out_num(d, row, "meet_rear_force", "meet Fr", BC_Q_FORCE, 1, lk.meet_rear_n);
		if (bc_cli_axle_groups(c)) {
			/* SPEC 4.14: the installed distribution's lock on this mu, per
			 * axle: the z at which it locks (null where it cannot) */
			static const char *const keys[] = { "lock_z", "lock_pressure" };
			static const enum bc_qty q[] = { BC_Q_NONE, BC_Q_PRESSURE };
			struct bc_vehicle vtmp;
			struct bc_mu_point mp;
			double lz[BC_MAX_AXLES];
			const double *const vals[] = { lz, mp.lock_pressure_pa };
			int j;

			if (bc_efficiency_at_mu(bc_vehicle_at_load(v, ld0, &vtmp), ld, mu, &mp) != BC_OK)
				for (j = 0; j < v->naxles; j++)
					mp.lock_pressure_pa[j] = mp.efficiency_axle[j] = BC_NAN;
			if (mp.falling_load) {
				for (j = 0; j < v->naxles; j++)
					lz[j] = mp.lock_pressure_pa[j] = BC_NAN;
			} else if (bc_friction_by_load(&v->friction)) {
				/* the efficiency is X at the lock over X at the ideal point */
				struct bc_ideal_point ip;
				bool falling;
				double xi = bc_ideal_on_mu(v, ld, mu, &ip, &falling) == BC_OK
						    ? ip.front_force_n + ip.rear_force_n : BC_NAN;

				for (j = 0; j < v->naxles; j++)
					lz[j] = mp.efficiency_axle[j] * xi / bc_load_weight(ld);
			} else {
				for (j = 0; j < v->naxles; j++)
					lz[j] = at_speed ? mp.efficiency_axle[j] * mu * n_total / bc_load_weight(ld)
							 : mp.efficiency_axle[j] * mu;
			}
			bc_cli_axle_table(c, row, keys, q, 2, vals);
		}
	}
	return 0;
}

int cmd_ideal(struct bc_cli *c, int argc, char **argv)
{
	struct ideal_args a;
	struct bc_doc *d = &c->doc;
	long nrows;
	size_t i;

	memset(&a, 0, sizeof a);
	a.z_max = 1.2;
	a.z_step = 0.05;
	if (bc_cli_parse(c, argc, argv, bc_ideal_optset.defs, bc_ideal_optset.n, ideal_opt, &a, &a.seen))
		return BC_EXIT_USAGE;
	if (BC_SEEN(&a, O_WET) && bc_cli_wet_road(c, "ideal --wet-road"))
		return BC_EXIT_USAGE;
	nrows = bc_cli_steps(c, a.z_step, a.z_max, "--z-step/--z-max");
	if (nrows < 0)
		return BC_EXIT_USAGE;
	if (!BC_SEEN(&a, O_ALL)) {
		if (ideal_load(c, &a, c->load, &d->root, nrows))
			return BC_EXIT_USAGE;
	} else {
		struct bc_onode *arr = bc_out_arr(d, &d->root, "loads", "Load conditions");

		d->main_table = "loads.rows";

		for (i = 0; i < c->vdoc.v.nloads; i++)
			if (ideal_load(c, &a, &c->vdoc.v.loads[i], bc_out_row(d, arr), nrows))
				return BC_EXIT_USAGE;
	}
	return BC_EXIT_OK;
}
