/* Adaptive 15-point Gauss-Kronrod quadrature (the nodes and weights of
 * QUADPACK's QK15), integrating several functions on one set of nodes. */
#include <math.h>
#include <string.h>

#include "bc_core.h"

#define QUAD_MAX_INTERVALS 400 /* 35 kB of stack */

static const double xgk[8] = {
	0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
	0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
	0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
	0.207784955007898467600689403773245, 0.000000000000000000000000000000000,
};
static const double wgk[8] = {
	0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
	0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
	0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
	0.204432940075298892414161999234649, 0.209482141084727828012999174891714,
};
static const double wg[4] = {
	0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
	0.381830050505118944950369775488975, 0.417959183673469387755102040816327,
};

struct interval {
	double a, b, val[BC_QUAD_MAX_N], err;
};

static int gk15(bc_quad_fn f, const void *ctx, double a, double b, int n, int n_ctl, struct interval *iv)
{
	double c = 0.5 * (a + b), h = 0.5 * (b - a), y[BC_QUAD_MAX_N], y2[BC_QUAD_MAX_N];
	double k[BC_QUAD_MAX_N], g[BC_QUAD_MAX_N];
	int i, j;

	if (f(ctx, c, y))
		return -1;
	for (i = 0; i < n; i++) {
		k[i] = wgk[7] * y[i];
		g[i] = wg[3] * y[i];
	}
	for (j = 0; j < 7; j++) {
		double dx = h * xgk[j];

		if (f(ctx, c - dx, y) || f(ctx, c + dx, y2))
			return -1;
		for (i = 0; i < n; i++) {
			k[i] += wgk[j] * (y[i] + y2[i]);
			if (j % 2 == 1)
				g[i] += wg[j / 2] * (y[i] + y2[i]);
		}
	}
	iv->a = a;
	iv->b = b;
	iv->err = 0;
	for (i = 0; i < n; i++) {
		iv->val[i] = k[i] * h;
		if (i < n_ctl)
			iv->err = fmax(iv->err, fabs((k[i] - g[i]) * h));
	}
	return 0;
}

enum bc_status bc_quad_gk15(bc_quad_fn f, const void *ctx, double a, double b, int n, int n_ctl, double rtol,
			    double *out)
{
	struct interval iv[QUAD_MAX_INTERVALS];
	double tot[BC_QUAD_MAX_N], err = 0, scale;
	int m = 1, i, worst;

	if (n < 1 || n > BC_QUAD_MAX_N || n_ctl < 1 || n_ctl > n || !isfinite(a) || !isfinite(b))
		return BC_EINVAL;
	if (gk15(f, ctx, a, b, n, n_ctl, &iv[0]))
		return BC_EINVAL;
	for (;;) {
		memset(tot, 0, sizeof tot);
		err = 0;
		worst = 0;
		for (i = 0; i < m; i++) {
			int k;

			for (k = 0; k < n; k++)
				tot[k] += iv[i].val[k];
			err += iv[i].err;
			if (iv[i].err > iv[worst].err)
				worst = i;
		}
		scale = 0;
		for (i = 0; i < n_ctl; i++)
			scale = fmax(scale, fabs(tot[i]));
		if (err <= rtol * scale || !(err > 0))
			break;
		if (m + 1 >= QUAD_MAX_INTERVALS) {
			memcpy(out, tot, (size_t)n * sizeof *out);
			return BC_ENOROOT;
		}
		{
			struct interval w = iv[worst];
			double mid = 0.5 * (w.a + w.b);

			if (gk15(f, ctx, w.a, mid, n, n_ctl, &iv[worst]) || gk15(f, ctx, mid, w.b, n, n_ctl, &iv[m]))
				return BC_EINVAL;
			m++;
		}
	}
	memcpy(out, tot, (size_t)n * sizeof *out);
	return BC_OK;
}
