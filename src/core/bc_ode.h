/* ode.c: the integrator of stop and simulate */
#ifndef BC_ODE_H
#define BC_ODE_H

#include "bc_vehicle.h"

/* dx/dt at (t, x) into dxdt (n components, the caller's n). */
typedef void (*bc_ode_fn)(const void *ctx, double t, const double *x, double *dxdt);
#define BC_ODE_MAX (8 + 5 * BC_MAX_AXLES) /* simulate: speed, distance, 6 energies, a wheel and a slip per axle; thermal: 7 and 5 per axle */
/* One embedded Dormand-Prince 5(4) step of length h from (t, x), n <= BC_ODE_MAX:
 * the fifth-order result in out, and the error estimate
 * max |e_i| / (max(|x_i|, |out_i|) + atol_i) over the components whose atol is
 * finite (an infinite atol leaves a component out of the norm). */
double bc_dp45_step(bc_ode_fn f, const void *ctx, double t, const double *x, size_t n, double h,
		    const double *atol, double *out);

#endif
