/* libFuzzer target: the YAML vehicle loader from bytes, then every model on
 * whatever it accepts. Nothing may crash, leak or produce NaN where a number
 * is promised. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "vehicle_load.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void exercise(const struct bc_vehicle *v)
{
	size_t i;

	for (i = 0; i < v->nloads; i++) {
		const struct bc_load *ld = &v->loads[i];
		struct bc_mu_point mp;
		struct bc_ideal_point ip;
		struct bc_pressure_point pp;
		struct bc_lockup lk;
		struct bc_stop_in in = { 0 };
		struct bc_stop_out so;
		double mu, p;
		int k;

		if (!(ld->a_m > 0 && ld->b_m > 0 && ld->h_m > 0))
			abort(); /* the loader resolved the geometry */
		for (k = 0; k < 5; k++) {
			mu = 0.1 + 0.3 * k;
			if (bc_efficiency_at_mu(v, ld, mu, &mp) == BC_OK && !(mp.z_max <= mu * (1 + 1e-9)))
				abort(); /* wheels unlocked: z <= mu */
			bc_lockup_lines(ld, v->wheelbase_m, mu, &lk);
			bc_ideal_at(ld, v->wheelbase_m, mu, &ip);
		}
		p = bc_pressure_both_locked(v, ld);
		if (isfinite(p))
			bc_efficiency_at_pressure(v, ld, p / 2, &pp);
		in.v0_mps = 30;
		in.brake_force_n = 0.5 * ld->mass_kg * 9.80665;
		in.front_share = 0.6;
		in.aero = in.rolling = true;
		in.resp[0] = v->axle[0].response;
		in.resp[1] = v->axle[1].response;
		if (bc_stop(v, ld, &in, &so) == BC_OK && !(so.distance_m >= 0 && isfinite(so.distance_m)))
			abort();
	}
	if (v->nreqs)
		bc_requirements_min_margin(v, v->reqs, v->nreqs, NULL);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct bc_vehicle_doc d;
	struct bc_err e;

	if (bc_vehicle_load_buffer((const char *)data, size, "fuzz.yaml", NULL, 0, &d, &e) == 0) {
		exercise(&d.v);
		bc_vehicle_doc_release(&d);
	}
	return 0;
}
