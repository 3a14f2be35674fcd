/* quad.c: adaptive Gauss-Kronrod quadrature of a vector of integrands */
#ifndef BC_QUAD_H
#define BC_QUAD_H

#include "bc_vehicle.h"

#define BC_QUAD_MAX_N 8
/* f(ctx, x, y): the n integrands at x into y; a nonzero return stops the
 * integration (the caller's reason, e.g. a force <= 0 there). */
typedef int (*bc_quad_fn)(const void *ctx, double x, double *y);
/* The integrals of the n <= BC_QUAD_MAX_N integrands over [a, b] by 15-point
 * Gauss-Kronrod on adaptively bisected intervals, until the estimated error
 * of each of the first n_ctl integrals is below rtol of its magnitude (or
 * the interval budget is spent: BC_ENOROOT, with the best estimate in
 * out). BC_EINVAL when f stops it (out undefined). */
enum bc_status bc_quad_gk15(bc_quad_fn f, const void *ctx, double a, double b, int n, int n_ctl, double rtol,
			    double *out);

#endif
