/*
 * Time-domain stop (SPEC 4.9, the Surrey report's Q2 model and Q3 EBD):
 * bicycle model with wheel rotation, longitudinal slip with first-order
 * relaxation, Pacejka 89 or Fiala tyres, quasi-static load transfer, brake
 * torque from the pedal through booster, master cylinder, valve and push-out,
 * and EBD / ABS pressure modulators.
 *
 * Integration: the controllers act every dt (the control period, --dt); within
 * it the state is integrated by the embedded Dormand-Prince 5(4) step of ode.c
 * with adaptive sub-steps (relative tolerance 1e-7). The wheel equations are
 * stiff near lock-up (tyre slip stiffness over wheel inertia at low speed):
 * the sub-steps shrink there, which keeps an explicit method stable.
 */
#include <math.h>
#include <string.h>

#include "bc_core.h"

/* The state: speed, distance, each axle's wheel speed and relaxed slip, and
 * the energies; on two axles V, S, W_f, W_r, K_f, K_r, E... as it always was. */
#define S_V 0
#define S_S 1
#define S_W(s, i) (2 + (i))
#define S_K(s, i) (2 + (s)->n + (i))
#define S_EB(s) (2 + 2 * (s)->n)
#define S_ESLIP(s) (S_EB(s) + 1)
#define S_EAERO(s) (S_EB(s) + 2)
#define S_EROLL(s) (S_EB(s) + 3)
#define S_EGRADE(s) (S_EB(s) + 4)
#define S_EDRIVE(s) (S_EB(s) + 5)
/* SPEC 4.16: one brake's bulk temperature per axle, outside the error norm
 * (as the energies), only where every braked axle has the thermal keys */
#define S_T(s, i) (S_EB(s) + 6 + (i))
#define S_NUM(s) (S_EB(s) + 6 + ((s)->thermal ? (s)->n : 0))
#define S_MAX (8 + 3 * BC_MAX_AXLES)

#define SIM_RTOL 1e-6
#define SIM_MAX_SUBSTEPS 2000000L
#define W_EPS 1.0     /* rad/s: tanh smoothing of brake and rolling torque */
#define V_SLIP_MIN 0.5 /* m/s: slip denominator floor */

/* ---- tyres ---- */

void bc_tyre_default(struct bc_tyre *t)
{
	/* the Surrey report's Appendix E3 (Fz in kN, slip in %) */
	static const double a[10] = { -7.6118, 1122.6, -7.36e-3, 144.82, -7.6614e-2,
				      -3.86e-3, -8.5055e-2, 7.5719e-2, 2.3655e-2, 2.3655e-2 };

	memset(t, 0, sizeof *t);
	t->model = BC_TYRE_PACEJKA89;
	memcpy(t->a, a, sizeof a);
	t->mu_ref = 1.0;
}

double bc_tyre_force(const struct bc_tyre *t, double fz_n, double kappa, double mu)
{
	double scale = mu / (t->mu_ref > 0 ? t->mu_ref : 1.0);

	if (!(fz_n > 0))
		return 0.0;
	if (t->model == BC_TYRE_FIALA) {
		/* U = U0 - (U0 - U1)|kappa|, both scaled by mu; linear C kappa up to
		 * the critical slip U Fz / (2 C), then saturating */
		double k = fabs(kappa) > 1 ? 1 : fabs(kappa);
		double u = scale * (t->mu_static - (t->mu_static - t->mu_sliding) * k);
		double uf = u * fz_n, kc;

		if (!(t->slip_stiffness_n > 0))
			return 0.0;
		kc = uf / (2 * t->slip_stiffness_n);
		if (fabs(kappa) <= kc)
			return t->slip_stiffness_n * kappa;
		return (kappa < 0 ? -1 : 1) * (uf - uf * uf / (4 * t->slip_stiffness_n * fabs(kappa)));
	} else {
		const double *a = t->a;
		double fz = fz_n / 1000, c = 1.65;
		double d = (a[0] * fz + a[1]) * fz;
		double bcd = (a[2] * fz * fz + a[3] * fz) * exp(-a[4] * fz);
		double b = bcd / (c * d);
		double e = a[5] * fz * fz + a[6] * fz + a[7];
		double x = 100 * kappa + a[8] * fz + a[9];
		double bx = b * x;

		if (!(d > 0))
			return 0.0;
		return scale * d * sin(c * atan(bx - e * (bx - atan(bx))));
	}
}

/* ---- inputs ---- */

double bc_profile_at(const struct bc_profile *p, double t)
{
	size_t i;

	/* piecewise linear through the knots; a repeated time is a step (the
	 * later knot holds from that time); before the first and after the last
	 * the end values hold */
	if (p->n == 0)
		return 0.0;
	if (t < p->t[0])
		return p->x[0];
	for (i = p->n - 1; i > 0; i--)
		if (t >= p->t[i])
			break;
	if (i == p->n - 1 || !(p->t[i + 1] > p->t[i]))
		return p->x[i];
	return p->x[i] + (p->x[i + 1] - p->x[i]) * (t - p->t[i]) / (p->t[i + 1] - p->t[i]);
}

/* ---- the model ---- */

struct sim {
	const struct bc_sim_in *in;
	const struct bc_vehicle *v;
	const struct bc_load *ld;
	int n;                       /* axles, one wheel each */
	double m, w, L, h, grade_sin, grade_cos;
	double r[BC_MAX_AXLES];
	double fx_prev[BC_MAX_AXLES];   /* the tyre forces of the last accepted step */
	double cap[BC_MAX_AXLES];       /* EBD / ABS pressure caps, Pa (inf: none) */
	double t_apply;              /* when the input first became non-zero */
	struct bc_valve valve;       /* the valve in force: an inertia valve's knee once it has switched */
	double z_lag;                /* the inertia valve's sensed deceleration (first-order lag) */
	bool valve_closed;
	bool thermal;                /* brake temperatures are integrated (SPEC 4.16) */
};

/* Application pressure the input demands at t, before the supply cap. */
static double demanded_pressure(const struct sim *s, double t)
{
	const struct bc_sim_in *in = s->in;
	double x = bc_profile_at(&in->input, t), pa;

	if (in->input_is_pressure)
		return x > 0 ? x : 0;
	if (!(x > 0) || bc_line_pressure(&s->v->hyd, x, &pa) != BC_OK)
		return 0;
	return pa;
}

/* Axle i's pressure at application pressure pa before the modulators: its
 * circuit's (the wet-road valve), then the valve in force where it acts. */
static double demand_at(const struct sim *s, int i, double pa)
{
	double pc = bc_circuit_pressure(s->v, s->v->axle[i].circuit, pa);

	return s->v->axle[i].valved ? bc_valve_pressure(&s->valve, pc) : pc;
}

/* Line pressure demanded at time t, and each axle's pressure after the
 * wet-road valve, the proportioning valve and the modulators' caps. */
static void pressures(const struct sim *s, double t, double *pa, double p[BC_MAX_AXLES])
{
	const struct bc_sim_in *in = s->in;
	int i;

	*pa = demanded_pressure(s, t);
	if (in->p_max > 0 && *pa > in->p_max)
		*pa = in->p_max; /* the system cannot make more (SPEC 4.13) */
	for (i = 0; i < s->n; i++) {
		/* a failed circuit carries no pressure */
		p[i] = bc_state_axle_failed(s->v, in->failure, i) ? 0 : fmin(demand_at(s, i, *pa), s->cap[i]);
	}
}

/* Brake torque of an axle at its line pressure (all its brakes), with the
 * file's response ramp from the first application. */
static double axle_torque(const struct sim *s, int i, double p, double t)
{
	const struct bc_axle *ax = &s->v->axle[i];
	double above = p - ax->pushout_pa;
	double k = s->t_apply >= 0 ? bc_response_factor(&ax->response, t - s->t_apply) : 0.0;

	/* a failed circuit's axle on its spring brake, applying from t = 0 (SPEC 4.8) */
	if (bc_state_axle_failed(s->v, s->in->failure, i))
		return ax->spring.present ? bc_response_factor(&ax->spring.response, t) * ax->count * ax->spring.torque_nm
					  : 0.0;
	return above > 0 ? k * ax->count * ax->gain_m3 * above : 0.0;
}

/* Vertical axle loads from the tyre forces of the last accepted step
 * (quasi-static transfer, the report's eq 40-41, with the in-group terms of
 * SPEC 4.14), grade included. */
static void axle_loads(const struct sim *s, double speed, double fz[BC_MAX_AXLES])
{
	const struct bc_vehicle *v = s->v;
	double x = 0, g[2] = { 0, 0 }, transfer, c = s->grade_cos, v2 = speed * speed, lift[2];
	int i;

	/* SPEC 4.17: each support's downforce, and the drag's moment about the
	 * ground F_D (h - h_D) / L moved onto the first (0 with the drag at the
	 * CG height, the default) */
	lift[0] = v->aero.lift_k[0] * v2;
	lift[1] = v->aero.lift_k[1] * v2;
	if (v->aero.has_drag_height) {
		double m = v->drag_c_kg_per_m * v2 * (s->h - v->aero.drag_height_m) / s->L;

		lift[0] += m;
		lift[1] -= m;
	}

	for (i = 0; i < s->n; i++) {
		x += s->fx_prev[i];
		g[v->axle[i].support] -= s->fx_prev[i]; /* retarding positive */
	}
	transfer = s->h / s->L * -x;
	if (fabs(v->support_k_m[0]) > 0 || fabs(v->support_k_m[1]) > 0)
		transfer += (g[0] * v->support_k_m[0] + g[1] * v->support_k_m[1]) / s->L;
	for (i = 0; i < s->n; i++) {
		const struct bc_axle *a = &v->axle[i];
		double ws = a->support == 0 ? s->ld->static_n[0] * c + transfer : s->ld->static_n[1] * c - transfer;

		ws += lift[a->support];
		fz[i] = a->share * ws + a->transfer_c * g[a->support];
		if (fz[i] < 0)
			fz[i] = 0;
	}
}

static double slip_of(double w, double r, double v)
{
	return (w * r - v) / fmax(v, V_SLIP_MIN);
}

struct forces {
	double fz[BC_MAX_AXLES], kappa[BC_MAX_AXLES], fx[BC_MAX_AXLES], tb[BC_MAX_AXLES], troll[BC_MAX_AXLES];
	double tdrive[BC_MAX_AXLES]; /* the engaged driveline's torque on the axle (SPEC 4.17) */
	double p[BC_MAX_AXLES], pa, aero, gradef;
};

static void eval_forces(const struct sim *s, double t, const double *x, struct forces *f)
{
	const struct bc_sim_in *in = s->in;
	double v = x[S_V] > 0 ? x[S_V] : 0, fv = bc_friction_speed_factor(s->v, v);
	int i;

	pressures(s, t, &f->pa, f->p);
	axle_loads(s, v, f->fz);
	for (i = 0; i < s->n; i++) {
		double w = x[S_W(s, i)];
		int n = in->tyres[i];
		double kraw = slip_of(w, s->r[i], v);

		f->kappa[i] = in->relaxation_m > 0 ? x[S_K(s, i)] : kraw;
		/* the tyre's friction against speed (SPEC 4.17: f_v, not f_N: the
		 * tyre models carry their own load dependence) */
		f->fx[i] = n * bc_tyre_force(&in->tyre[i], f->fz[i] / n, f->kappa[i], in->mu * fv);
		f->tb[i] = axle_torque(s, i, f->p[i], t) * tanh(w / W_EPS);
		/* (f0 + f2 v^2) N_i r_i (SPEC 4.17; f2 = 0 leaves f0 exactly) */
		f->troll[i] = (s->v->rolling_resistance + s->v->rolling_f2_s2pm2 * v * v) * f->fz[i] * s->r[i] *
			      tanh(w / W_EPS);
		/* --gear: T_w,i tanh(w / w_eps) above the declutch speed */
		f->tdrive[i] = in->gear > 0 && v > s->v->driveline.declutch_mps && s->v->driveline.split[i] > 0
				       ? bc_driveline_wheel_torque(s->v, in->gear) * s->v->driveline.split[i] * tanh(w / W_EPS)
				       : 0.0;
	}
	f->aero = s->v->drag_c_kg_per_m * v * v;
	f->gradef = s->w * s->grade_sin;
}

static void deriv(const void *ctx, double t, const double *x, double *d)
{
	const struct sim *s = ctx;
	const struct bc_sim_in *in = s->in;
	struct forces f;
	double v = x[S_V] > 0 ? x[S_V] : 0;
	int i;

	eval_forces(s, t, x, &f);
	double fx = f.fx[0];

	/* body: m dv/dt = sum Fx - aero - W sin(theta) (Fx < 0 braking) */
	for (i = 1; i < s->n; i++)
		fx += f.fx[i];
	d[S_V] = (fx - f.aero - f.gradef) / s->m;
	d[S_S] = v;
	d[S_EB(s)] = d[S_ESLIP(s)] = d[S_EROLL(s)] = d[S_EDRIVE(s)] = 0;
	for (i = 0; i < s->n; i++) {
		double w = x[S_W(s, i)];

		/* wheel: I dw/dt = -Fx r - T_b tanh(w/w_eps) - T_roll */
		d[S_W(s, i)] = (-f.fx[i] * s->r[i] - f.tb[i] - f.troll[i] - f.tdrive[i]) / in->inertia[i];
		if (in->relaxation_m > 0)
			d[S_K(s, i)] = v / in->relaxation_m * (slip_of(w, s->r[i], v) - x[S_K(s, i)]);
		else
			d[S_K(s, i)] = 0;
		d[S_EB(s)] += f.tb[i] * w;
		d[S_ESLIP(s)] += -f.fx[i] * (v - w * s->r[i]);
		d[S_EROLL(s)] += f.troll[i] * w;
		d[S_EDRIVE(s)] += f.tdrive[i] * w;
	}
	d[S_EAERO(s)] = f.aero * v;
	d[S_EGRADE(s)] = f.gradef * v;
	for (i = 0; s->thermal && i < s->n; i++) {
		/* one brake heated by gamma T_b omega / n, cooled as SPEC 4.16 */
		const struct bc_thermal *th = &s->v->thermal[i];
		double temp = x[S_T(s, i)], ta = s->v->ambient_k, q = 0, rad = 0;

		if (!th->present) {
			d[S_T(s, i)] = 0;
			continue;
		}
		if (s->v->axle[i].count > 0)
			q = th->heat_partition * f.tb[i] * x[S_W(s, i)] / s->v->axle[i].count;
		if (th->emissivity > 0)
			rad = th->emissivity * BC_SIGMA_SB * th->rad_area_m2 * (temp * temp * temp * temp - ta * ta * ta * ta);
		d[S_T(s, i)] = (q - bc_thermal_ha(th, v) * (temp - ta) - rad) / (th->mass_kg * th->specific_heat);
	}
}

/* ---- controllers (every dt) ---- */

struct bc_sim_ctl {
	double t;
	int ebd_flag;
	double ebd_active_time;
	long ebd_steps;
	enum bc_abs_phase abs_phase[BC_MAX_AXLES];
	double abs_time[BC_MAX_AXLES], abs_p_release[BC_MAX_AXLES];
	long abs_cycles;
};

static void ebd_update(const struct bc_sim_in *in, struct sim *s, const double *x, double dt, const struct forces *f,
		       struct bc_sim_ctl *c)
{
	const struct bc_ebd *e = &in->ebd_params;
	double rf = x[S_W(s, 0)] * s->r[0], rr = BC_INF, p_rear = 0, sig, cap;
	int i, r0 = -1;

	/* the second support's slowest wheel against the first axle's, one
	 * modulator for the second support (two axles: the rear against the front) */
	for (i = 0; i < s->n; i++)
		if (s->v->axle[i].support == BC_REAR) {
			if (r0 < 0) {
				r0 = i;
				p_rear = f->p[i];
			}
			rr = fmin(rr, x[S_W(s, i)] * s->r[i]);
		}
	sig = 100 * (rr - rf) / fmax(fmax(rf, rr), 1.0);
	cap = s->cap[r0];

	if (!in->ebd || !(x[S_V] > 1.0)) {
		if (in->ebd && c->ebd_flag != 0)
			c->ebd_flag = 1; /* hold below 1 m/s */
		return;
	}
	if (c->ebd_flag == 0) {
		if (!(sig <= e->activate))
			return;
		cap = p_rear; /* hold the rear pressure from here */
		c->ebd_active_time = c->t;
	}
	if (sig <= e->reduce) {
		c->ebd_flag = 3;
		cap = fmax(0, cap - e->reduce_rate * dt);
	} else if (sig >= e->rise) {
		c->ebd_flag = 2;
		cap = fmin(f->p[0] > cap ? f->p[0] : cap, cap + e->rise_rate * dt);
	} else {
		c->ebd_flag = 1;
	}
	for (i = 0; i < s->n; i++)
		if (s->v->axle[i].support == BC_REAR)
			s->cap[i] = cap;
	c->ebd_steps++;
}

static void abs_update(const struct bc_sim_in *in, struct sim *s, const double *x, const double *wdot, double dt,
		       const struct forces *f, struct bc_sim_ctl *c)
{
	const struct bc_abs *a = &in->abs_params;
	int i;

	for (i = 0; i < s->n; i++) {
		double kappa = slip_of(x[S_W(s, i)], s->r[i], x[S_V] > 0 ? x[S_V] : 0);
		double rim_decel = -wdot[i] * s->r[i];
		double demand = demand_at(s, i, f->pa);
		enum bc_abs_phase *ph = &c->abs_phase[i];

		if (bc_state_axle_failed(s->v, in->failure, i))
			continue; /* no service pressure to modulate: its spring brake, or nothing */
		if (!(x[S_V] > a->min_speed)) {
			*ph = BC_ABS_APPLY; /* below the cut-out speed: the driver's pressure */
			s->cap[i] = BC_INF;
			continue;
		}
		c->abs_time[i] += dt;
		switch (*ph) {
		case BC_ABS_APPLY:
			if (kappa < a->slip_release || rim_decel > a->decel_release) {
				*ph = BC_ABS_RELEASE;
				c->abs_time[i] = 0;
				c->abs_cycles++;
				c->abs_p_release[i] = f->p[i];
				s->cap[i] = fmin(s->cap[i], f->p[i]);
			} else if (isfinite(s->cap[i])) {
				s->cap[i] += a->reapply_rate * dt; /* back towards the driver's pressure */
				if (s->cap[i] >= demand)
					s->cap[i] = BC_INF;
			}
			break;
		case BC_ABS_RELEASE:
			/* dump until the wheel spins up again (or its slip recovers),
			 * at most release_max_s: waiting for dw/dt > 0 alone could
			 * stick on a wheel that stays locked */
			s->cap[i] = fmax(0, s->cap[i] - a->release_rate * dt);
			if (wdot[i] > 0 || kappa > a->slip_reapply || c->abs_time[i] >= a->release_max_s) {
				*ph = BC_ABS_HOLD;
				c->abs_time[i] = 0;
			}
			break;
		case BC_ABS_HOLD:
			if (kappa > a->slip_reapply || c->abs_time[i] >= a->hold_s) {
				/* reapply: a step to a share of the pressure that
				 * locked, then the reapply rate */
				*ph = BC_ABS_APPLY;
				c->abs_time[i] = 0;
				s->cap[i] = fmax(s->cap[i], a->reapply_step * c->abs_p_release[i]);
			}
			break;
		}
	}
}

/* ---- the run ---- */

void bc_sim_defaults(struct bc_sim_in *in)
{
	memset(in, 0, sizeof *in);
	for (int i = 0; i < BC_MAX_AXLES; i++) {
		bc_tyre_default(&in->tyre[i]);
		in->tyres[i] = 2;
	}
	in->mu = 1.0;
	in->dt = 1e-3;
	in->every = 1e-2;
	in->t_end = 60;
	in->v_final = 0.1;
	in->ebd_params.activate = -7;
	in->ebd_params.rise = 17;
	in->ebd_params.reduce = -35;
	in->ebd_params.reduce_rate = 20e6;
	in->ebd_params.rise_rate = 5e6;
	in->abs_params.slip_release = -0.15;
	in->abs_params.decel_release = 20.0;
	in->abs_params.slip_reapply = -0.05;
	in->abs_params.release_rate = 200e6;
	in->abs_params.reapply_rate = 20e6;
	in->abs_params.release_max_s = 0.15;
	in->abs_params.hold_s = 0.1;
	in->abs_params.reapply_step = 0.6;
	in->abs_params.min_speed = 2.0;
}

/* The inertia valve (SPEC 4.13) senses the simulated deceleration through a
 * first-order lag; when it reaches cut_in the valve closes and the
 * application pressure at that moment becomes its knee. It stays closed for
 * the rest of the stop (the ball is held on its seat while the pressure
 * difference lasts). */
static void inertia_update(struct sim *s, double t, double z, double dt, const struct forces *f,
			   struct bc_sim_out *out)
{
	double tau = s->valve.time_constant_s;

	s->z_lag = tau > 0 ? s->z_lag + (z - s->z_lag) * (1 - exp(-dt / tau)) : z;
	if (s->valve_closed || !(s->z_lag >= s->valve.cut_in_z))
		return;
	s->valve_closed = true;
	s->valve.knee_pa = f->pa;
	out->valve_switch_time = t;
	out->valve_switch_pressure = f->pa;
}

static void fill_row(const struct sim *s, double t, const double *x, struct bc_sim_row *row, int ebd_flag)
{
	struct forces f;
	double d[S_MAX];
	int i;

	eval_forces(s, t, x, &f);
	deriv(s, t, x, d);
	row->t = t;
	row->speed = x[S_V] > 0 ? x[S_V] : 0;
	row->distance = x[S_S];
	row->deceleration = -d[S_V];
	for (i = 0; i < s->n; i++) {
		row->wheel_speed[i] = x[S_W(s, i)];
		row->slip[i] = f.kappa[i];
		row->force[i] = f.fx[i];
		row->load[i] = f.fz[i];
		row->torque[i] = f.tb[i];
		row->pressure[i] = f.p[i];
		row->temp_k[i] = s->thermal ? x[S_T(s, i)] : BC_NAN;
	}
	row->ebd_flag = ebd_flag;
}

/* The end of period k: (k + 1) dt as a decimal (1 ms: 0.018, not
 * 0.018000000000000002; SPEC 4.18). */
static double period_end(double dt, long k)
{
	return bc_decimal_multiple(dt, k + 1);
}

enum bc_status bc_simulate(const struct bc_sim_in *in, bc_sim_row_fn on_row, void *row_ctx, struct bc_sim_out *out)
{
	struct sim s;
	struct bc_sim_ctl c;
	double x[S_MAX], t = 0, atol[S_MAX], h, v_b, v_e, ke0, ke1, s_b = 0, s_e = 0;
	bool have_b = false, have_e = false;
	long period = 0, every = 1;
	long sub = 0;
	int i;
	bool locked_now[BC_MAX_AXLES];

	memset(out, 0, sizeof *out);
	memset(&c, 0, sizeof c);
	memset(&s, 0, sizeof s);
	if (!in->v || !in->ld || in->v->naxles < 2 || in->v->naxles > BC_MAX_AXLES || !(in->v0 > 0) || !(in->dt > 0) ||
	    !(in->every > 0) || !(in->t_end > 0) || !(in->v_final >= 0) || !(in->mu > 0) || !(in->relaxation_m >= 0) ||
	    in->input.n == 0 || in->input.n > BC_PROFILE_MAX ||
	    (in->failure != BC_STATE_SERVICE && !bc_state_is_failure(in->failure)))
		return BC_EINVAL;
	for (i = 0; i < in->v->naxles; i++)
		if (!(in->inertia[i] > 0) || in->tyres[i] < 1)
			return BC_EINVAL;
	s.in = in;
	s.n = in->v->naxles;
	s.valve = in->v->valve;
	if (s.valve.present && s.valve.type == BC_VALVE_INERTIA)
		s.valve.knee_pa = BC_INF; /* open until the sensed deceleration reaches cut_in */
	else if (s.valve.present)
		s.valve.knee_pa = bc_valve_knee_at(in->v, in->ld);
	out->valve_switch_time = out->valve_switch_pressure = BC_NAN;
	s.v = in->v;
	s.ld = in->ld;
	s.m = in->ld->mass_kg;
	s.w = bc_load_weight(in->ld);
	s.L = in->v->wheelbase_m;
	s.h = in->ld->h_m;
	s.grade_sin = in->grade / sqrt(1 + in->grade * in->grade);
	s.grade_cos = 1 / sqrt(1 + in->grade * in->grade);
	s.t_apply = -1;
	for (i = 0; i < s.n; i++) {
		s.r[i] = in->v->axle[i].tire_radius_m;
		s.cap[i] = BC_INF;
		if (!(s.r[i] > 0))
			return BC_EINVAL;
	}
	s.thermal = bc_vehicle_has_thermal(in->v);
	out->thermal = s.thermal;
	memset(x, 0, sizeof x);
	x[S_V] = in->v0;
	for (i = 0; s.thermal && i < s.n; i++)
		x[S_T(&s, i)] = in->v->ambient_k;
	for (i = 0; i < S_NUM(&s); i++)
		atol[i] = i >= S_EB(&s) ? BC_INF : 1e-6;
	atol[S_V] = atol[S_S] = 1e-4;
	ke0 = 0.5 * s.m * x[S_V] * x[S_V];
	out->mfdd = BC_NAN;
	for (i = 0; i < s.n; i++) {
		x[S_W(&s, i)] = in->v0 / s.r[i];
		atol[S_W(&s, i)] = 1e-3;
		atol[S_K(&s, i)] = 1e-6;
		ke0 += 0.5 * in->inertia[i] * x[S_W(&s, i)] * x[S_W(&s, i)];
		out->lock_time[i] = BC_NAN;
		locked_now[i] = false;
		out->min_wheel_speed = i == 0 ? x[S_W(&s, i)] : fmin(out->min_wheel_speed, x[S_W(&s, i)]);
	}
	v_b = 0.8 * in->v0;
	v_e = 0.1 * in->v0;
	every = lround(in->every / in->dt); /* rows every this many periods */
	if (every < 1)
		every = 1;
	h = in->dt;
	for (;;) {
		double t1 = period_end(in->dt, period), wdot[BC_MAX_AXLES];
		struct forces f;

		/* controllers act on the state at the period's start */
		if (s.t_apply < 0 && bc_profile_at(&in->input, t) > 0)
			s.t_apply = t;
		{
			struct bc_sim_row r;
			double d[S_MAX];

			eval_forces(&s, t, x, &f);
			deriv(&s, t, x, d);
			for (i = 0; i < s.n; i++)
				wdot[i] = d[S_W(&s, i)];
			c.t = t;
			if (in->ebd)
				ebd_update(in, &s, x, in->dt, &f, &c);
			if (in->abs)
				abs_update(in, &s, x, wdot, in->dt, &f, &c);
			if (in->p_max > 0 && demanded_pressure(&s, t) > in->p_max)
				out->pressure_limited = true;
			if (s.valve.present && s.valve.type == BC_VALVE_INERTIA)
				inertia_update(&s, t, -d[S_V] / BC_G0, in->dt, &f, out);
			if (period % every == 0 || x[S_V] <= in->v_final || t >= in->t_end - 1e-12) {
				/* rows every --every, and the last state */
				fill_row(&s, t, x, &r, c.ebd_flag);
				if (on_row)
					on_row(row_ctx, &r);
				out->rows++;
			}
		}
		for (i = 0; i < s.n; i++) {
			double kappa = fabs(slip_of(x[S_W(s, i)], s.r[i], x[S_V] > 0 ? x[S_V] : 0));
			bool lk = x[S_V] > 2 && x[S_W(s, i)] * s.r[i] < 0.05 * x[S_V];

			if (x[S_V] > 2 && kappa > out->peak_slip[i])
				out->peak_slip[i] = kappa;
			if (lk && !locked_now[i] && isnan(out->lock_time[i]))
				out->lock_time[i] = t;
			out->locked[i] = out->locked[i] || lk;
			locked_now[i] = lk;
			if (x[S_W(s, i)] < out->min_wheel_speed)
				out->min_wheel_speed = x[S_W(s, i)];
		}
		if (x[S_V] <= in->v_final || t >= in->t_end - 1e-12)
			break;
		/* integrate the period with adaptive sub-steps */
		while (t < t1) {
			double xn[S_MAX], err, h_free = h;

			/* the period's end cuts the step; the next one starts from
			 * the step the error control chose, not from the cut */
			if (t + h > t1)
				h = t1 - t;
			err = bc_dp45_step(deriv, &s, t, x, (size_t)S_NUM(&s), h, atol, xn);
			if (!(err <= SIM_RTOL) && h > 1e-9) {
				h *= isfinite(err) ? fmax(0.1, 0.9 * pow(SIM_RTOL / err, 0.2)) : 0.1;
				continue;
			}
			/* crossings for MFDD, by linear interpolation inside the sub-step */
			if (x[S_V] > v_b && xn[S_V] <= v_b) {
				s_b = x[S_S] + (xn[S_S] - x[S_S]) * (x[S_V] - v_b) / (x[S_V] - xn[S_V]);
				have_b = true;
			}
			if (x[S_V] > v_e && xn[S_V] <= v_e) {
				s_e = x[S_S] + (xn[S_S] - x[S_S]) * (x[S_V] - v_e) / (x[S_V] - xn[S_V]);
				have_e = true;
			}
			memcpy(x, xn, (size_t)S_NUM(&s) * sizeof x[0]);
			t += h;
			{
				struct forces fa;

				eval_forces(&s, t, x, &fa);
				for (i = 0; i < s.n; i++)
					s.fx_prev[i] = fa.fx[i];
			}
			h = fmax(h, h_free) * (err > 0 ? fmin(5.0, 0.9 * pow(SIM_RTOL / err, 0.2)) : 5.0);
			if (h > in->dt)
				h = in->dt;
			if (++sub > SIM_MAX_SUBSTEPS)
				return BC_ENOSTOP;
			if (x[S_V] <= in->v_final)
				break; /* the end falls inside this period */
		}
		if (x[S_V] < 0)
			x[S_V] = 0;
		if (x[S_V] > in->v_final) {
			t = t1; /* the period's end, without the sub-steps' rounding */
			period++;
		}
	}
	out->time = t;
	out->distance = x[S_S];
	out->speed_end = x[S_V] > 0 ? x[S_V] : 0;
	out->stopped = x[S_V] <= in->v_final;
	out->substeps = sub;
	out->abs_cycles = c.abs_cycles;
	out->ebd_steps = c.ebd_steps;
	out->ebd_active_time = c.ebd_steps ? c.ebd_active_time : BC_NAN;
	if (have_b && have_e && s_e > s_b)
		out->mfdd = (v_b * v_b - v_e * v_e) / (2 * (s_e - s_b));
	ke1 = 0.5 * s.m * x[S_V] * x[S_V];
	for (i = 0; i < s.n; i++)
		ke1 += 0.5 * in->inertia[i] * x[S_W(&s, i)] * x[S_W(&s, i)];
	out->energy_kinetic_lost = ke0 - ke1;
	out->energy_brake = x[S_EB(&s)];
	for (i = 0; i < s.n; i++)
		out->temperature_end[i] = s.thermal ? x[S_T(&s, i)] : BC_NAN;
	out->energy_slip = x[S_ESLIP(&s)];
	out->energy_aero = x[S_EAERO(&s)];
	out->energy_rolling = x[S_EROLL(&s)];
	out->energy_grade = x[S_EGRADE(&s)];
	out->energy_driveline = x[S_EDRIVE(&s)];
	return BC_OK;
}
