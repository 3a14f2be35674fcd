/* Grid coordinates as decimals (SPEC 4.18): k times a step is the double
 * nearest the decimal k x step, not k x step in binary. */
#ifndef BC_GRID_H
#define BC_GRID_H

/* k step, with step read as the shortest decimal S / 10^d (d <= 17) whose
 * double it is: one correctly rounded (k S) / 10^d; k step when the step
 * has no such decimal or k S is not exact. */
double bc_decimal_multiple(double step, long k);

#endif
