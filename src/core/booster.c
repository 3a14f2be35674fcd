/* Pedal, booster and master cylinder (SPEC 4.6, Surrey Q1). */
#include "bc_core.h"

double bc_booster_saturation_input(const struct bc_booster *b)
{
	double ab = BC_PI * b->diameter_m * b->diameter_m / 4.0;

	if (!b->present || !(b->diameter_m > 0) || !(b->ratio > 1))
		return BC_INF;
	return b->vacuum_pa * ab / (b->ratio - 1.0); /* F_in,sat = dp A_b / (B - 1) */
}

double bc_booster_output(const struct bc_booster *b, double f_in)
{
	double sat;

	if (!b->present)
		return f_in;
	sat = bc_booster_saturation_input(b);
	if (f_in <= sat)
		return b->ratio * f_in;
	/* beyond saturation the booster adds its full dp A_b: slope 1 */
	return f_in + b->vacuum_pa * BC_PI * b->diameter_m * b->diameter_m / 4.0;
}

enum bc_status bc_line_pressure(const struct bc_hydraulics *h, double pedal_n, double *p_pa)
{
	double amc = bc_piston_area(1, h->mc_diameter_m);

	if (!h->present || !(amc > 0) || !(h->pedal_ratio > 0) || !(pedal_n >= 0))
		return BC_EINVAL;
	if (h->booster.present && !(h->booster.ratio > 1))
		return BC_EINVAL;
	*p_pa = bc_booster_output(&h->booster, pedal_n * h->pedal_ratio) / amc;
	return BC_OK;
}
