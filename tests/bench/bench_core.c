/* make bench: core evaluations per second on the shipped Gillespie car and
 * the mining truck, built against libbrakecalc.a (no process, no parsing). */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "bc_core.h"
#include "vehicle_load.h"

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Run fn in 5 windows of 0.1 s; print the best window's evaluations per
 * second (the least disturbed by the rest of the machine). */
#define RATE(label, ...)                                                                           \
	do {                                                                                       \
		double best = 0;                                                                   \
		for (int win = 0; win < 5; win++) {                                                \
			double t0 = now_s(), t;                                                    \
			long n = 0;                                                                \
			do {                                                                       \
				for (int rep = 0; rep < 1000; rep++, n++) {                        \
					__VA_ARGS__;                                                    \
				}                                                                  \
				t = now_s() - t0;                                                  \
			} while (t < 0.1);                                                         \
			if ((double)n / t > best)                                                  \
				best = (double)n / t;                                              \
		}                                                                                  \
		printf("  %-56s %10.3g /s  (%6.1f ns each)\n", label, best, 1e9 / best);            \
	} while (0)

int main(void)
{
	static struct bc_vehicle_doc car, truck, five; /* static: off the stack, whose alignment would move the figures */
	struct bc_err e;
	static volatile double sink;

	if (bc_vehicle_load_file("vehicles/gillespie-car.yaml", NULL, 0, &car, &e) ||
	    bc_vehicle_load_file("vehicles/mining-truck.yaml", NULL, 0, &truck, &e) ||
	    bc_vehicle_load_file("tests/cli/data/five-axle.yaml", NULL, 0, &five, &e)) {
		fprintf(stderr, "bench_core: %s\n", e.msg);
		return 2;
	}
	printf("core evaluations (in process):\n");
	RATE("efficiency row on mu (bc_efficiency_at_mu, gillespie)", {
		struct bc_mu_point p;
		bc_efficiency_at_mu(&car.v, &car.loads[0], 0.1 + 0.0001 * (rep % 9000), &p);
		sink += p.efficiency;
	});
	RATE("lock pressure, rear axle (bc_lock_pressure)", {
		double pa = 0;
		bc_lock_pressure(&car.v, &car.loads[0], BC_REAR, 0.1 + 0.0001 * (rep % 9000), &pa);
		sink += pa;
	});
	RATE("efficiency row on pressure (bc_efficiency_at_pressure)", {
		struct bc_pressure_point p;
		bc_efficiency_at_pressure(&car.v, &car.loads[0], 1e5 + 1e3 * (rep % 5000), &p);
		sink += p.efficiency;
	});
	/* SPEC 4.14: the same rows on five axles (a twin steer and a tridem with
	 * in-group transfer); aim: under 3x the two-axle rows */
	RATE("efficiency row on mu, 5 axles (tests/cli/data/five-axle)", {
		struct bc_mu_point p;
		bc_efficiency_at_mu(&five.v, &five.loads[0], 0.1 + 0.0001 * (rep % 9000), &p);
		sink += p.efficiency;
	});
	RATE("lock pressure, 5 axles, the tag axle", {
		double pa = 0;
		bc_lock_pressure(&five.v, &five.loads[0], 4, 0.1 + 0.0001 * (rep % 9000), &pa);
		sink += pa;
	});
	RATE("efficiency row on pressure, 5 axles", {
		struct bc_pressure_point p;
		bc_efficiency_at_pressure(&five.v, &five.loads[0], 1e5 + 1e2 * (rep % 5000), &p);
		sink += p.efficiency;
	});
	{
		/* SPEC 4.15: the 3-S2 tractor-semitrailer, the coupling balance
		 * on every row */
		static struct bc_vehicle_doc s2;
		static struct bc_mu_point mp[10];
		static enum bc_status mst[10];
		static const double mus[10] = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0 };

		if (bc_vehicle_load_file("vehicles/tractor-semitrailer-3s2.yaml", NULL, 0, &s2, &e)) {
			fprintf(stderr, "bench_core: %s\n", e.msg);
			return 2;
		}
		RATE("efficiency row on pressure, 3-S2 (5 axles, 2 units)", {
			struct bc_pressure_point p;
			bc_efficiency_at_pressure(&s2.v, &s2.loads[0], 1e5 + 1e2 * (rep % 5000), &p);
			sink += p.efficiency;
		});
		RATE("efficiency row on mu, 3-S2", {
			struct bc_mu_point p;
			bc_efficiency_at_mu(&s2.v, &s2.loads[0], 0.1 + 0.0001 * (rep % 9000), &p);
			sink += p.efficiency;
		});
		RATE("efficiency sweep, 10 mu values, 3-S2 (curve once)", {
			struct bc_curve cv;
			bc_curve_init(&s2.v, &cv);
			bc_curve_efficiency_sweep(&cv, &s2.loads[0], mus, 10, mp, mst);
			sink += mp[rep % 10].efficiency;
		});
	}
	RATE("stop with aero and response ramp (bc_stop, mining truck)", {
		struct bc_stop_in in = { .v0_mps = 25 / 3.6, .brake_force_n = 1.5e5 + rep, .grade = -0.09, .aero = true,
					  .rolling = true, .share = { 0.5, 0.5 }, .resp = { { 0.3, 0.5 }, { 0.3, 0.5 } } };
		struct bc_stop_out o;
		bc_stop(&truck.v, &truck.loads[0], &in, &o);
		sink += o.distance_m;
	});
	{
		/* simulate: the Surrey car from 30 m/s, 170 N of pedal ramped in
		 * 0.2 s, stops in about 5 s at 1 ms control steps */
		struct bc_vehicle_doc sc;
		const char *sets[] = { "hydraulics.booster.ratio=2.96" };
		static const double pt[] = { 0, 0.2 }, px[] = { 0, 170 };
		struct bc_sim_in in;
		struct bc_sim_out o;
		double t0, best = 1e9;

		if (bc_vehicle_load_file("vehicles/surrey-fwd-car.yaml", sets, 1, &sc, &e)) {
			fprintf(stderr, "bench_core: %s\n", e.msg);
			return 2;
		}
		in = sc.sim;
		in.v = &sc.v;
		in.ld = &sc.loads[0];
		in.v0 = 30;
		in.input.t = pt;
		in.input.x = px;
		in.input.n = 2;
		for (int r = 0; r < 5; r++) {
			t0 = now_s();
			bc_simulate(&in, NULL, NULL, &o);
			best = fmin(best, now_s() - t0);
		}
		printf("  %-56s %8.1f ms  (%.2f s simulated, %ld sub-steps)\n",
		       "simulate, Surrey car 30 m/s, 1 ms control steps", best * 1e3, o.time, o.substeps);
		in.abs = true;
		in.mu = 0.3;
		best = 1e9;
		for (int r = 0; r < 5; r++) {
			t0 = now_s();
			bc_simulate(&in, NULL, NULL, &o);
			best = fmin(best, now_s() - t0);
		}
		printf("  %-56s %8.1f ms  (%.2f s simulated, %ld sub-steps)\n",
		       "simulate, the same with ABS on mu 0.3", best * 1e3, o.time, o.substeps);
		bc_vehicle_doc_release(&sc);
	}
	{
		/* SPEC 4.17: the loads and lock limits at a speed, PoliTo with its
		 * downforce (aim: >= 5e6/s), MIT with its load sensitivity (>= 2e6/s),
		 * one point each: the load at the speed, the curve's first lock */
		static struct bc_vehicle_doc pf, mit, pfv;
		const char *valve[] = { "proportioning={knee: 2 MPa, slope: 0.4}" };
		const char *drive[] = { "driveline={driven: rear, engine_braking: 20 N*m, gear_ratios: [2.6, 2.0, 1.6], "
					"final_drive: 3.5, efficiency: 0.9, declutch_speed: 15 km/h}" };
		struct bc_curve cvp, cvm;

		if (bc_vehicle_load_file("vehicles/polito-fsae.yaml", NULL, 0, &pf, &e) ||
		    bc_vehicle_load_file("tests/cli/data/mit-fsae.yaml", NULL, 0, &mit, &e) ||
		    bc_vehicle_load_file("vehicles/polito-fsae.yaml", valve, 1, &pfv, &e)) {
			fprintf(stderr, "bench_core: %s\n", e.msg);
			return 2;
		}
		bc_curve_init(&pf.v, &cvp);
		bc_curve_init(&mit.v, &cvm);
		RATE("lock limit at a speed, PoliTo downforce (load + first lock)", {
			struct bc_load ldv;
			struct bc_mu_point mp;
			bc_load_at_speed(&pf.v, &pf.loads[0], 10 + 1e-3 * (rep % 1000), &ldv, NULL);
			bc_curve_efficiency_at_mu(&cvp, &ldv, 1.4, &mp);
			sink += mp.z_max;
		});
		RATE("lock limit at a speed, MIT load sensitivity (the same)", {
			struct bc_load ldv;
			struct bc_mu_point mp;
			bc_load_at_speed(&mit.v, &mit.loads[0], 10 + 1e-3 * (rep % 1000), &ldv, NULL);
			bc_curve_efficiency_at_mu(&cvm, &ldv, 1.5, &mp);
			sink += mp.z_max;
		});
		RATE("stop --mu 1.4 at 110 km/h, downforce and a valve (quadrature)", {
			struct bc_stop_in in = { .v0_mps = 110 / 3.6 + 1e-6 * rep, .aero = true, .rolling = true,
						  .share = { 0.6, 0.4 }, .surface_mu = 1.4, .surface_p_max_pa = BC_INF };
			struct bc_stop_out o;
			bc_stop(&pfv.v, &pfv.loads[0], &in, &o);
			sink += o.distance_m;
		});
		{
			/* simulate 5 s at 1 ms with downforce and engine braking (aim < 50 ms CPU) */
			static struct bc_vehicle_doc pd;
			static const double pt[] = { 0, 0.1 }, px[] = { 0, 1.2e6 };
			struct bc_sim_in in;
			struct bc_sim_out o;
			double t0, best = 1e9;
			clock_t c0, cbest = 0;

			if (bc_vehicle_load_file("vehicles/polito-fsae.yaml", drive, 1, &pd, &e)) {
				fprintf(stderr, "bench_core: %s\n", e.msg);
				return 2;
			}
			in = pd.sim;
			in.v = &pd.v;
			in.ld = &pd.loads[0];
			in.v0 = 30;
			in.gear = 3;
			in.t_end = 5;
			in.v_final = 0;
			in.input.t = pt;
			in.input.x = px;
			in.input.n = 2;
			in.input_is_pressure = true;
			for (int r = 0; r < 5; r++) {
				t0 = now_s();
				c0 = clock();
				bc_simulate(&in, NULL, NULL, &o);
				if (now_s() - t0 < best) {
					best = now_s() - t0;
					cbest = clock() - c0;
				}
			}
			printf("  %-56s %8.1f ms  (%.2f s simulated, %ld sub-steps, %.1f ms CPU)\n",
			       "simulate, PoliTo 30 m/s, downforce and --gear 3, 1 ms", best * 1e3, o.time, o.substeps,
			       (double)cbest * 1e3 / CLOCKS_PER_SEC);
			bc_vehicle_doc_release(&pd);
		}
		bc_vehicle_doc_release(&pf);
		bc_vehicle_doc_release(&mit);
		bc_vehicle_doc_release(&pfv);
	}
	bc_vehicle_doc_release(&car);
	bc_vehicle_doc_release(&truck);
	return sink > 0 ? 0 : 1;
}
