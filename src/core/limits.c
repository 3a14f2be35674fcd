/*
 * The pressure that reaches each brake (SPEC 4.13): the achievable
 * application pressure (air supply, hydraulic rating, pedal-force limit
 * through the booster), the largest wheels-unlocked application capped at
 * it, sensing valves resolved per load, and air reserves.
 */
#include <math.h>

#include "bc_core.h"

/* a == b without -Wfloat-equal's complaint: both the same number (NaN is
 * never the same) */
static bool same(double a, double b)
{
	return a <= b && a >= b;
}

double bc_valve_knee_at(const struct bc_vehicle *v, const struct bc_load *ld)
{
	const struct bc_valve *vl = &v->valve;

	switch (vl->type) {
	case BC_VALVE_FIXED:
		return vl->knee_pa;
	case BC_VALVE_LOAD_SENSING: {
		/* linear between the two points, clamped outside them */
		double w = ld->static_n[1], w1 = vl->sense_load_n[0], w2 = vl->sense_load_n[1];
		double p1 = vl->sense_knee_pa[0], p2 = vl->sense_knee_pa[1];

		if (!(w > w1))
			return p1;
		if (!(w < w2))
			return p2;
		return p1 + (p2 - p1) * (w - w1) / (w2 - w1);
	}
	case BC_VALVE_INERTIA: {
		/* below the knee both lines carry Pa: the knee is where the straight
		 * line's z(Pa) reaches cut_in (on the level, 4.3) */
		struct bc_vehicle s = *v;
		double pa;

		s.valve.present = false;
		if (bc_pressure_for_force(&s, vl->cut_in_z * bc_load_weight(ld), &pa) != BC_OK)
			return BC_INF;
		return pa;
	}
	}
	return vl->knee_pa;
}

const struct bc_vehicle *bc_vehicle_at_load(const struct bc_vehicle *v, const struct bc_load *ld,
					    struct bc_vehicle *tmp)
{
	double knee;

	if (!v->valve.present || v->valve.type == BC_VALVE_FIXED)
		return v;
	knee = bc_valve_knee_at(v, ld);
	if (same(knee, v->valve.knee_pa))
		return v;
	*tmp = *v;
	tmp->valve.knee_pa = knee;
	return tmp;
}

const struct bc_vehicle *bc_vehicle_at_state(const struct bc_vehicle *v, const struct bc_load *ld,
					     enum bc_brake_state state, struct bc_vehicle *tmp)
{
	struct bc_vehicle s;
	double want, pa;
	int j;

	if (!bc_state_is_failure(state) || !v->valve.present ||
	    v->valve.type != BC_VALVE_INERTIA)
		return bc_vehicle_at_load(v, ld, tmp);
	/* the valve senses the vehicle's deceleration: the intact axles on the
	 * straight line plus the failed axles' spring brakes */
	s = *v;
	s.valve.present = false;
	want = v->valve.cut_in_z * bc_load_weight(ld);
	for (j = 0; j < v->naxles; j++)
		if (bc_state_axle_failed(v, state, j)) {
			s.axle[j].gain_m3 = 0;
			want -= bc_axle_spring_force(&v->axle[j]);
		}
	*tmp = *v;
	if (!(want > 0))
		tmp->valve.knee_pa = 0; /* the spring brake alone passes cut_in: closed from the start */
	else
		tmp->valve.knee_pa = bc_pressure_for_force(&s, want, &pa) == BC_OK ? pa : BC_INF;
	return tmp;
}

const char *bc_limited_by_str(enum bc_limited_by b)
{
	switch (b) {
	case BC_LIM_NONE: return "none";
	case BC_LIM_LOCK: return "lock";
	case BC_LIM_AXLE: return "axle";
	case BC_LIM_SUPPLY: return "supply";
	case BC_LIM_PEDAL: return "pedal";
	case BC_LIM_RATING: return "rating";
	case BC_LIM_LIFTOFF: return "liftoff";
	}
	return "none";
}

enum bc_status bc_pressure_limit(const struct bc_vehicle *v, double pedal_limit_n, bool assist_off, double *p_max,
				 enum bc_limited_by *by)
{
	double best = BC_INF;
	enum bc_limited_by b = BC_LIM_NONE;

	if (v->air.present && v->air.supply_pa < best) {
		best = v->air.supply_pa;
		b = BC_LIM_SUPPLY;
	}
	if (v->hyd.present && v->hyd.max_pressure_pa > 0) {
		/* the rating caps each line: with a balance bar the rear's k Pa
		 * reaches it at Pa = rating / k (SPEC 4.17) */
		double pr = v->hyd.bar.present && v->hyd.bar.k > 1 ? v->hyd.max_pressure_pa / v->hyd.bar.k
								     : v->hyd.max_pressure_pa;

		if (pr < best) {
			best = pr;
			b = BC_LIM_RATING;
		}
	}
	if (pedal_limit_n > 0 && v->hyd.present) {
		struct bc_hydraulics h = v->hyd;
		double p;

		if (assist_off)
			h.booster.present = false; /* the booster's output equals its input */
		if (bc_line_pressure(&h, pedal_limit_n, &p) != BC_OK)
			return BC_EINVAL;
		if (p < best) {
			best = p;
			b = BC_LIM_PEDAL;
		}
	}
	*p_max = best;
	*by = b;
	return BC_OK;
}

double bc_axle_pressure_for_force(const struct bc_axle *ax, double force_n)
{
	double k = bc_axle_force_per_pa(ax);

	if (!(force_n > 0))
		return 0.0;
	if (!(k > 0))
		return BC_NAN;
	return ax->pushout_pa + force_n / k;
}

double bc_application_for_axle_pressure(const struct bc_vehicle *v, int axle, double p_line)
{
	const struct bc_valve *vl = &v->valve;
	double scale = bc_circuit_pressure(v, v->axle[axle].circuit, 1.0);

	if (!(p_line >= 0))
		return BC_NAN;
	if (!v->axle[axle].valved || !vl->present || p_line <= vl->knee_pa)
		return p_line / scale;
	if (vl->slope > 0)
		return (vl->knee_pa + (p_line - vl->knee_pa) / vl->slope) / scale;
	/* a flat valve never passes its knee: any Pa from the knee on gives it
	 * (rounding may put p_line a hair above) */
	return p_line <= vl->knee_pa * (1 + 1e-9) ? vl->knee_pa / scale : BC_NAN;
}

enum bc_status bc_unlocked_application(const struct bc_vehicle *v, const struct bc_load *ld, double mu, double p_max,
				       enum bc_limited_by p_max_by, struct bc_application *out)
{
	struct bc_vehicle tmp;
	struct bc_mu_point mp;
	double pa_lock, x;
	enum bc_status st;
	int i;

	v = bc_vehicle_at_load(v, ld, &tmp);
	if (!(mu > 0) || !(p_max >= 0))
		return BC_EINVAL;
	st = bc_efficiency_at_mu(v, ld, mu, &mp);
	if (st != BC_OK)
		return st;
	if (mp.first_falling)
		return BC_ENOROOT; /* the first lock past the peak of mu N (SPEC 4.17) */
	if (mp.rear_liftoff) {
		st = bc_pressure_for_force(v, mp.z_max * bc_load_weight(ld), &pa_lock);
		if (st != BC_OK)
			return st;
	} else {
		pa_lock = mp.lock_pressure_pa[mp.limiting];
	}
	out->p_max = p_max;
	out->limiting = mp.limiting;
	out->capped = p_max < pa_lock;
	out->pa = out->capped ? p_max : pa_lock;
	for (i = 0; i < v->naxles; i++) {
		if (out->capped)
			out->by[i] = p_max_by;
		else if (mp.rear_liftoff)
			out->by[i] = BC_LIM_LIFTOFF;
		else if (i == (int)mp.limiting ||
			 fabs(mp.lock_pressure_pa[i] - pa_lock) <= 1e-12 * fmax(1.0, pa_lock))
			out->by[i] = BC_LIM_LOCK; /* both lock together at the ideal point */
		else
			out->by[i] = BC_LIM_AXLE;
	}
	x = 0;
	for (i = 0; i < v->naxles; i++) {
		out->pressure_pa[i] = bc_axle_pressure(v, i, out->pa);
		out->force_n[i] = bc_axle_force(&v->axle[i], out->pressure_pa[i]);
		x += out->force_n[i];
	}
	out->z = x / bc_load_weight(ld);
	return BC_OK;
}

enum bc_status bc_air_application(double reservoir_pa, double want_pa, double v_res_m3, double v_ch_m3,
				  struct bc_air_row *out)
{
	double after;

	if (!(v_res_m3 > 0) || !(v_ch_m3 >= 0) || !(reservoir_pa >= 0) || !(want_pa >= 0))
		return BC_EINVAL;
	/* isothermal, gauge: the chambers fill from atmospheric at P and vent on release */
	after = reservoir_pa - want_pa * v_ch_m3 / v_res_m3;
	if (after >= want_pa) {
		out->application_pa = want_pa;
		out->reservoir_pa = after;
		return BC_OK;
	}
	/* the reservoir cannot reach P: chambers and reservoir equalise */
	out->reservoir_pa = reservoir_pa * v_res_m3 / (v_res_m3 + v_ch_m3);
	out->application_pa = out->reservoir_pa;
	return BC_OK;
}

double bc_air_chamber_volume(const struct bc_vehicle *v)
{
	double s = 0;
	int i;

	for (i = 0; i < v->naxles; i++)
		s += v->axle[i].count * v->axle[i].chamber_volume_m3;
	return s;
}

enum bc_status bc_air_reserve(const struct bc_air_system *air, double want_pa, double v_ch_m3, long n_max,
			      double stop_pa, struct bc_air_reserve *out)
{
	struct bc_air_row row;
	double p = air->supply_pa;
	long i;

	if (!(air->supply_pa > 0) || !(want_pa > 0 && want_pa <= air->supply_pa) || !(v_ch_m3 >= 0) ||
	    !(air->reservoir_m3 > 0) || n_max < 1 || !(stop_pa >= 0))
		return BC_EINVAL;
	out->rows = out->warning_at = out->spring_at = 0;
	out->volume_ratio = v_ch_m3 > 0 ? air->reservoir_m3 / v_ch_m3 : BC_NAN;
	for (i = 1; i <= n_max; i++) {
		if (bc_air_application(p, want_pa, air->reservoir_m3, v_ch_m3, &row) != BC_OK)
			return BC_EINVAL;
		p = row.reservoir_pa;
		out->rows = i;
		if (!out->warning_at && air->warning_pa > 0 && p < air->warning_pa)
			out->warning_at = i;
		if (!out->spring_at && air->spring_apply_pa > 0 && p < air->spring_apply_pa)
			out->spring_at = i;
		if (p < stop_pa)
			break;
	}
	return BC_OK;
}
