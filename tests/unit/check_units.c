/* Units: every symbol against an independent factor, compound units, round
 * trips and errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"
#include "units.h"

static double q(const char *s, struct bc_dim d, unsigned flags)
{
	double x = -12345;
	char why[256];

	ck_assert_msg(bc_quantity_parse(s, d, flags, &x, why, sizeof why) == 0, "'%s': %s", s, why);
	return x;
}

static void bad(const char *s, struct bc_dim d, const char *needle)
{
	double x;
	char why[256] = "";

	ck_assert_msg(bc_quantity_parse(s, d, 0, &x, why, sizeof why) != 0, "'%s' accepted", s);
	ck_assert_msg(strstr(why, needle) != NULL, "'%s': message '%s' lacks '%s'", s, why, needle);
}

START_TEST(every_symbol)
{
	/* Independent factors: NIST SP 811 definitions. */
	ck_assert_double_eq_tol(q("1 m", BC_DIM_LENGTH, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 cm", BC_DIM_LENGTH, 0), 0.01, 1e-15);
	ck_assert_double_eq_tol(q("1 mm", BC_DIM_LENGTH, 0), 0.001, 1e-15);
	ck_assert_double_eq_tol(q("1 km", BC_DIM_LENGTH, 0), 1000, 1e-12);
	ck_assert_double_eq_tol(q("1 in", BC_DIM_LENGTH, 0), 0.0254, 1e-15);
	ck_assert_double_eq_tol(q("1 ft", BC_DIM_LENGTH, 0), 12 * 0.0254, 1e-15);
	ck_assert_double_eq_tol(q("1 kg", BC_DIM_MASS, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 g", BC_DIM_MASS, 0), 0.001, 1e-15);
	ck_assert_double_eq_tol(q("1 lbm", BC_DIM_MASS, 0), 0.45359237, 1e-15);
	ck_assert_double_eq_tol(q("1 t", BC_DIM_MASS, 0), 1000, 1e-12);
	ck_assert_double_eq_tol(q("1 N", BC_DIM_FORCE, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 kN", BC_DIM_FORCE, 0), 1000, 1e-12);
	ck_assert_double_eq_tol(q("1 lbf", BC_DIM_FORCE, 0), 4.4482216152605, 1e-12);
	ck_assert_double_eq_tol(q("1 lb", BC_DIM_FORCE, 0), 4.4482216152605, 1e-12);
	ck_assert_double_eq_tol(q("1 s", BC_DIM_TIME, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 ms", BC_DIM_TIME, 0), 0.001, 1e-15);
	ck_assert_double_eq_tol(q("1 min", BC_DIM_TIME, 0), 60, 1e-12);
	ck_assert_double_eq_tol(q("1 h", BC_DIM_TIME, 0), 3600, 1e-12);
	ck_assert_double_eq_tol(q("1 Pa", BC_DIM_PRESSURE, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 kPa", BC_DIM_PRESSURE, 0), 1e3, 1e-12);
	ck_assert_double_eq_tol(q("1 MPa", BC_DIM_PRESSURE, 0), 1e6, 1e-9);
	ck_assert_double_eq_tol(q("1 bar", BC_DIM_PRESSURE, 0), 1e5, 1e-10);
	ck_assert_double_eq_tol(q("1 psi", BC_DIM_PRESSURE, 0), 6894.757293168361, 1e-9);
	ck_assert_double_eq_tol(q("1 m/s", BC_DIM_SPEED, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("36 km/h", BC_DIM_SPEED, 0), 10, 1e-12);
	ck_assert_double_eq_tol(q("36 kph", BC_DIM_SPEED, 0), 10, 1e-12);
	ck_assert_double_eq_tol(q("1 mph", BC_DIM_SPEED, 0), 0.44704, 1e-15);
	ck_assert_double_eq_tol(q("1 ft/s", BC_DIM_SPEED, 0), 0.3048, 1e-15);
	ck_assert_double_eq_tol(q("1 g", BC_DIM_ACCEL, 0), 9.80665, 1e-15);
	ck_assert_double_eq_tol(q("9 %", BC_DIM_NONE, 0), 0.09, 1e-15);
	ck_assert_double_eq_tol(q("45 deg", BC_DIM_NONE, BC_QF_GRADE), 1.0, 1e-15);
	ck_assert_double_eq_tol(q("1 J", BC_DIM_ENERGY, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 kJ", BC_DIM_ENERGY, 0), 1e3, 1e-12);
	ck_assert_double_eq_tol(q("1 W", BC_DIM_POWER, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 kW", BC_DIM_POWER, 0), 1e3, 1e-12);
	ck_assert_double_eq_tol(q("1 hp", BC_DIM_POWER, 0), 745.69987158227022, 1e-9);
	ck_assert_double_eq_tol(q("2", BC_DIM_LENGTH, 0), 2, 1e-15); /* bare = SI */
}
END_TEST

START_TEST(compound_units)
{
	/* 20 in*lbf/psi = 20 in^3 */
	ck_assert_double_eq_tol(q("20 in*lbf/psi", BC_DIM_GAIN, 0), 20 * pow(0.0254, 3), 1e-18);
	ck_assert_double_eq_tol(q("23487 N*m/MPa", BC_DIM_GAIN, 0), 23487e-6, 1e-15);
	ck_assert_double_eq_tol(q("0.00935 lbf*s^2/ft^2", BC_DIM_DRAG, 0),
				0.00935 * 4.4482216152605 / (0.3048 * 0.3048), 1e-15);
	ck_assert_double_eq_tol(q("17.7 ft/s^2", BC_DIM_ACCEL, 0), 17.7 * 0.3048, 1e-13);
	ck_assert_double_eq_tol(q("10 cm^3", BC_DIM_VOLUME, 0), 1e-5, 1e-18);
	/* the litre is 1 dm^3: 120 L = 0.12 m^3 */
	ck_assert_double_eq_tol(q("120 L", BC_DIM_VOLUME, 0), 0.12, 1e-16);
	ck_assert_double_eq_tol(q("2.0 m^2", BC_DIM_AREA, 0), 2, 1e-15);
	ck_assert_double_eq_tol(q("1.2 kg/m^3", BC_DIM_DENSITY, 0), 1.2, 1e-15);
	ck_assert_double_eq_tol(q("5 N m", BC_DIM_ENERGY, 0), 5, 1e-15);
	ck_assert_double_eq_tol(q("100km/h", BC_DIM_SPEED, 0), 100 / 3.6, 1e-12);
	ck_assert_double_eq_tol(q("0.55g", BC_DIM_ACCEL, 0), 0.55 * 9.80665, 1e-14);
	ck_assert_double_eq_tol(q("1 kg*m*s^-2", BC_DIM_FORCE, 0), 1, 1e-15);
	ck_assert_double_eq_tol(q("1 lbf * s^2 / ft^2", BC_DIM_DRAG, 0), 4.4482216152605 / 0.09290304, 1e-12);
	ck_assert_double_eq_tol(q("-9%", BC_DIM_NONE, BC_QF_GRADE), -0.09, 1e-15);
	ck_assert_double_eq_tol(q("1.5e3 N", BC_DIM_FORCE, 0), 1500, 1e-12);
	ck_assert_double_eq_tol(q(".5 m", BC_DIM_LENGTH, 0), 0.5, 1e-15);
}
END_TEST

START_TEST(mass_weight_rule)
{
	/* a mass key may be a weight: 4074 lbf -> 1847.9 kg */
	ck_assert_double_eq_tol(q("4074 lbf", BC_DIM_MASS, BC_QF_WEIGHT_AS_MASS), 4074 * 0.45359237, 1e-9);
	/* an axle-load key may be a mass: 100 kg -> 980.665 N */
	ck_assert_double_eq_tol(q("100 kg", BC_DIM_FORCE, BC_QF_MASS_AS_WEIGHT), 980.665, 1e-10);
	/* without the flag a weight is not a mass */
	bad("4074 lbf", BC_DIM_MASS, "expected a mass, got a force");
}
END_TEST

START_TEST(round_trips)
{
	/* SI -> US -> SI for each writer unit, to 1 ulp-ish. */
	static const char *const pairs[][2] = {
		{ "1 ft", "0.3048 m" }, { "1 mph", "1.609344 km/h" }, { "1 psi", "6.894757293168361 kPa" },
		{ "1 lbm", "0.45359237 kg" }, { "1 in^3", "16.387064 cm^3" },
	};
	for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
		struct bc_dim d = BC_DIM_NONE;
		double a, b;
		char why[128];

		/* find the dimension from the first */
		const struct bc_dim *dims[] = { &BC_DIM_LENGTH, &BC_DIM_SPEED, &BC_DIM_PRESSURE,
						&BC_DIM_MASS, &BC_DIM_VOLUME };
		d = *dims[i];
		ck_assert_int_eq(bc_quantity_parse(pairs[i][0], d, 0, &a, why, sizeof why), 0);
		ck_assert_int_eq(bc_quantity_parse(pairs[i][1], d, 0, &b, why, sizeof why), 0);
		ck_assert_double_eq_tol(a, b, 1e-14 * fabs(a));
	}
	/* a value converted to feet and back is the same double */
	{
		double x = 0.52, ft = x / bc_unit_factor("ft", false), back = ft * bc_unit_factor("ft", false);

		ck_assert_double_eq_tol(back, x, 1e-16);
	}
}
END_TEST

START_TEST(errors)
{
	bad("", BC_DIM_LENGTH, "empty");
	bad("12 furlong", BC_DIM_LENGTH, "unknown unit 'furlong'");
	bad("12 lbf", BC_DIM_LENGTH, "expected a length, got a force");
	bad("12 m garbage", BC_DIM_LENGTH, "unknown unit 'garbage'");
	bad("12 m)", BC_DIM_LENGTH, "unexpected ')'");
	bad("nan", BC_DIM_NONE, "expected a number");
	bad("inf", BC_DIM_NONE, "expected a number");
	bad("-inf m", BC_DIM_LENGTH, "expected a number");
	bad("1e400", BC_DIM_NONE, "out of range");
	bad("1e-400", BC_DIM_NONE, "out of range");
	bad("1e308 km", BC_DIM_LENGTH, "out of range");
	bad("1e16", BC_DIM_NONE, "magnitude over 1e15");
	bad("2e12 km", BC_DIM_LENGTH, "magnitude over 1e15");
	bad("1e-310", BC_DIM_NONE, "out of range"); /* a denormal */
	bad(" 12 m", BC_DIM_LENGTH, "leading space");
	bad("12 m ", BC_DIM_LENGTH, "trailing space");
	bad("0x1p3", BC_DIM_NONE, "hexadecimal");
	bad("12 m^", BC_DIM_LENGTH, "exponent");
	bad("12 m/", BC_DIM_LENGTH, "unit missing");
	bad("m", BC_DIM_LENGTH, "expected a number");
	bad("12 deg", BC_DIM_NONE, "expected a plain number, got an angle");
	bad("90 deg", BC_DIM_NONE, "expected"); /* no grade flag */
	{
		double x;
		char why[128];

		ck_assert_int_ne(bc_quantity_parse("90 deg", BC_DIM_NONE, BC_QF_GRADE, &x, why, sizeof why), 0);
		ck_assert_ptr_nonnull(strstr(why, "(-90, 90)"));
	}
}
END_TEST

START_TEST(negative_zero_and_tiny)
{
	double x = q("-0", BC_DIM_NONE, 0);

	ck_assert(!signbit(x));
	ck_assert_double_eq_tol(q("1e-300", BC_DIM_NONE, 0), 1e-300, 1e-310);
	ck_assert_double_eq_tol(q("1e15", BC_DIM_NONE, 0), 1e15, 1);
}
END_TEST

/* SPEC 4.18: a power-of-ten unit shifts the decimal point; any other unit is
 * one multiplication; the decimal of a value as written. */
/* Bit-equal doubles (the decimals are exact: no tolerance). */
static int same(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

START_TEST(decimal_shift)
{
	double x;
	char why[128];
	struct bc_qdec d;

	ck_assert_int_eq(bc_quantity_parse("0.035bar", BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, 3500.0)); /* not 3500.0000000000005 */
	ck_assert_int_eq(bc_quantity_parse("56mm", BC_DIM_LENGTH, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, strtod("0.056", NULL)));
	ck_assert_int_eq(bc_quantity_parse("1.5e-3MPa", BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, 1500.0));
	ck_assert_int_eq(bc_quantity_parse("-0.7bar", BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, -70000.0));
	ck_assert_int_eq(bc_quantity_parse("500psi", BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, 500 * (0.45359237 * 9.80665 / (0.0254 * 0.0254))));
	ck_assert_int_eq(bc_quantity_parse_dec("0.035bar", BC_DIM_PRESSURE, 0, &x, &d, why, sizeof why), 0);
	ck_assert(d.m == 35 && d.e == -3 && d.p10 == 5 && d.exact);
	for (int i = 1; i <= 1000; i++) {
		char b[64];

		snprintf(b, sizeof b, "%de-3bar", 35 * i);
		ck_assert_int_eq(bc_quantity_parse(b, BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
		ck_assert(same(bc_qdec_value(&d, i, true), x));
		ck_assert(same(bc_qdec_value(&d, i, true), 3500.0 * i));
	}
	ck_assert_int_eq(bc_quantity_parse_dec("100psi", BC_DIM_PRESSURE, 0, &x, &d, why, sizeof why), 0);
	ck_assert(d.p10 == BC_QDEC_NOT_P10);
	ck_assert_int_eq(bc_quantity_parse("500psi", BC_DIM_PRESSURE, 0, &x, why, sizeof why), 0);
	ck_assert(same(bc_qdec_value(&d, 5, true), x));
	ck_assert(same(bc_qdec_value(&d, 5, false), 500.0));
	ck_assert_int_eq(bc_quantity_parse_dec("12.50km/h", BC_DIM_SPEED, 0, &x, &d, why, sizeof why), 0);
	ck_assert(d.m == 125 && d.e == -1);
	/* a zero's exponent may be any length; a 17-digit step times 10^5 rows
	 * leaves 64 bits (found by fuzz_units and by hand) */
	ck_assert_int_eq(bc_quantity_parse("0e46666666666666666666666666t", BC_DIM_MASS, 0, &x, why, sizeof why), 0);
	ck_assert(same(x, 0.0));
	ck_assert_int_eq(bc_quantity_parse_dec("1.2345678901234567kPa", BC_DIM_PRESSURE, 0, &x, &d, why, sizeof why), 0);
	ck_assert(isfinite(bc_qdec_value(&d, 100000, true)) && bc_qdec_value(&d, 100000, true) > 1.2e8);
	ck_assert_int_eq(bc_quantity_pow10(1e6), 6);
	ck_assert_int_eq(bc_quantity_pow10(1 / (1e-3 * 1e-3)), 6);
	ck_assert_int_eq(bc_quantity_pow10(3.6), BC_QDEC_NOT_P10);
}
END_TEST

/* k x step as the decimal k x step: 3 x 0.1 is 0.3 */
START_TEST(decimal_multiples)
{
	ck_assert(same(bc_decimal_multiple(0.1, 3), 0.3));
	ck_assert(same(bc_decimal_multiple(0.05, 7), 0.35));
	ck_assert(same(bc_decimal_multiple(0.003, 7), 0.021));
	ck_assert(same(bc_decimal_multiple(1e-3, 18), 0.018));
	ck_assert(same(bc_decimal_multiple(2.5, 4), 10.0));
	for (long k = 0; k <= 100000; k += 7) {
		char b[48];

		snprintf(b, sizeof b, "%lde-4", 5 * k);
		ck_assert(same(bc_decimal_multiple(0.0005, k), strtod(b, NULL)));
	}
	/* no short decimal: k x step */
	ck_assert(same(bc_decimal_multiple(1.0 / 3, 3), 3 * (1.0 / 3)));
}
END_TEST

Suite *units_suite(void);
Suite *units_suite(void)
{
	Suite *s = suite_create("units");
	TCase *t = tcase_create("units");

	tcase_add_test(t, every_symbol);
	tcase_add_test(t, compound_units);
	tcase_add_test(t, mass_weight_rule);
	tcase_add_test(t, round_trips);
	tcase_add_test(t, errors);
	tcase_add_test(t, negative_zero_and_tiny);
	tcase_add_test(t, decimal_shift);
	tcase_add_test(t, decimal_multiples);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(units_suite)
