#include <math.h>
#include <string.h>

#include "bc_grid.h"

double bc_decimal_multiple(double step, long k)
{
	double p = 1;
	int d;

	if (!isfinite(step) || !(fabs(step) > 0))
		return (double)k * step;
	for (d = 0; d <= 17; d++, p *= 10) {
		double r = nearbyint(step * p), back = r / p;

		if (memcmp(&back, &step, sizeof back) == 0) {
			/* k r exact below 2^53: one rounding in the division (p = 10^d is exact) */
			if (fabs(r) * fabs((double)k) < 9007199254740992.0)
				return (double)k * r / p;
			break;
		}
	}
	return (double)k * step;
}
