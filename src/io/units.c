#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bc_core.h"
#include "units.h"

#define D(l, m, t, a) { l, m, t, a, 0 }
#define DK(l, m, t, k) { l, m, t, 0, k }
const struct bc_dim BC_DIM_NONE = D(0, 0, 0, 0), BC_DIM_LENGTH = D(1, 0, 0, 0),
		    BC_DIM_MASS = D(0, 1, 0, 0), BC_DIM_TIME = D(0, 0, 1, 0),
		    BC_DIM_FORCE = D(1, 1, -2, 0), BC_DIM_PRESSURE = D(-1, 1, -2, 0),
		    BC_DIM_SPEED = D(1, 0, -1, 0), BC_DIM_ACCEL = D(1, 0, -2, 0),
		    BC_DIM_GAIN = D(3, 0, 0, 0), BC_DIM_VOLUME = D(3, 0, 0, 0),
		    BC_DIM_AREA = D(2, 0, 0, 0), BC_DIM_DENSITY = D(-3, 1, 0, 0),
		    BC_DIM_DRAG = D(-1, 1, 0, 0), BC_DIM_INV_SPEED2 = D(-2, 0, 2, 0), BC_DIM_ENERGY = D(2, 1, -2, 0),
		    BC_DIM_POWER = D(2, 1, -3, 0), BC_DIM_ANGLE = D(0, 0, 0, 1),
		    BC_DIM_TEMPERATURE = DK(0, 0, 0, 1), BC_DIM_SPECIFIC_HEAT = DK(2, 0, -2, -1),
		    BC_DIM_CONDUCTIVITY = DK(1, 1, -3, -1), BC_DIM_HTC = DK(0, 1, -3, -1),
		    BC_DIM_CONDUCTANCE = DK(2, 1, -3, -1);

/* Conversion factors to SI: BC_INCH_M ... BC_MILE_M in bc_vehicle.h. */

struct unit_sym {
	const char *sym;
	struct bc_dim dim;
	double factor;
};

static const struct unit_sym unit_table[] = {
	{ "m", D(1, 0, 0, 0), 1.0 },
	{ "cm", D(1, 0, 0, 0), 1e-2 },
	{ "mm", D(1, 0, 0, 0), 1e-3 },
	{ "km", D(1, 0, 0, 0), 1e3 },
	{ "in", D(1, 0, 0, 0), BC_INCH_M },
	{ "ft", D(1, 0, 0, 0), BC_FOOT_M },
	{ "L", D(3, 0, 0, 0), 1e-3 }, /* litre, exactly 1 dm^3: air reservoirs (SPEC 4.13) */
	{ "kg", D(0, 1, 0, 0), 1.0 },
	{ "lbm", D(0, 1, 0, 0), BC_LBM_KG },
	{ "t", D(0, 1, 0, 0), 1e3 },
	{ "N", D(1, 1, -2, 0), 1.0 },
	{ "kN", D(1, 1, -2, 0), 1e3 },
	{ "lbf", D(1, 1, -2, 0), BC_LBF_N },
	{ "lb", D(1, 1, -2, 0), BC_LBF_N }, /* pound-force, as in US brake practice */
	{ "s", D(0, 0, 1, 0), 1.0 },
	{ "ms", D(0, 0, 1, 0), 1e-3 },
	{ "min", D(0, 0, 1, 0), 60.0 },
	{ "h", D(0, 0, 1, 0), 3600.0 },
	{ "Pa", D(-1, 1, -2, 0), 1.0 },
	{ "kPa", D(-1, 1, -2, 0), 1e3 },
	{ "MPa", D(-1, 1, -2, 0), 1e6 },
	{ "bar", D(-1, 1, -2, 0), 1e5 },
	{ "psi", D(-1, 1, -2, 0), BC_LBF_N / (BC_INCH_M * BC_INCH_M) },
	{ "kph", D(1, 0, -1, 0), 1e3 / 3600.0 },
	{ "mph", D(1, 0, -1, 0), BC_MILE_M / 3600.0 },
	{ "%", D(0, 0, 0, 0), 1e-2 },
	{ "deg", D(0, 0, 0, 1), BC_PI / 180.0 },
	{ "rad", D(0, 0, 0, 1), 1.0 },
	{ "J", D(2, 1, -2, 0), 1.0 },
	{ "kJ", D(2, 1, -2, 0), 1e3 },
	{ "W", D(2, 1, -3, 0), 1.0 },
	{ "kW", D(2, 1, -3, 0), 1e3 },
	{ "hp", D(2, 1, -3, 0), 550.0 * BC_FOOT_M * BC_LBF_N }, /* 550 ft*lbf/s */
	{ "BTU", D(2, 1, -2, 0), BC_BTU_J },                 /* International Table (SPEC 4.16) */
	{ "K", DK(0, 0, 0, 1), 1.0 },                        /* as an interval; absolute: see below */
	{ "degC", DK(0, 0, 0, 1), 1.0 },
	{ "degF", DK(0, 0, 0, 1), 5.0 / 9.0 },
};

bool bc_dim_eq(struct bc_dim a, struct bc_dim b)
{
	return a.L == b.L && a.M == b.M && a.T == b.T && a.A == b.A && a.K == b.K;
}

void bc_dim_name(struct bc_dim d, char *buf, size_t len)
{
	static const struct {
		const struct bc_dim *dim;
		const char *name;
	} names[] = {
		{ &BC_DIM_NONE, "a plain number" }, { &BC_DIM_LENGTH, "a length" },
		{ &BC_DIM_MASS, "a mass" },         { &BC_DIM_TIME, "a time" },
		{ &BC_DIM_FORCE, "a force" },       { &BC_DIM_PRESSURE, "a pressure" },
		{ &BC_DIM_SPEED, "a speed" },       { &BC_DIM_ACCEL, "an acceleration" },
		{ &BC_DIM_GAIN, "a torque per pressure or a volume (length^3)" },
		{ &BC_DIM_AREA, "an area" },        { &BC_DIM_DENSITY, "a density" },
		{ &BC_DIM_DRAG, "a drag factor (force*time^2/length^2)" },
		{ &BC_DIM_INV_SPEED2, "a coefficient per speed squared (time^2/length^2)" },
		{ &BC_DIM_ENERGY, "an energy or a torque (N*m)" },    { &BC_DIM_POWER, "a power" },
		{ &BC_DIM_ANGLE, "an angle" },      { &BC_DIM_TEMPERATURE, "a temperature" },
		{ &BC_DIM_SPECIFIC_HEAT, "a specific heat (energy/mass/temperature)" },
		{ &BC_DIM_CONDUCTIVITY, "a thermal conductivity (power/length/temperature)" },
		{ &BC_DIM_HTC, "a heat-transfer coefficient (power/area/temperature)" },
		{ &BC_DIM_CONDUCTANCE, "a thermal conductance (power/temperature)" },
	};
	static const struct bc_dim inertia = { 2, 1, 0, 0, 0 }, rate = { -1, 1, -3, 0, 0 };
	size_t i;

	for (i = 0; i < sizeof names / sizeof names[0]; i++)
		if (bc_dim_eq(d, *names[i].dim)) {
			snprintf(buf, len, "%s", names[i].name);
			return;
		}
	if (bc_dim_eq(d, inertia))
		snprintf(buf, len, "a moment of inertia (mass*length^2)");
	else if (bc_dim_eq(d, rate))
		snprintf(buf, len, "a pressure rate (pressure/time)");
	else if (d.K)
		snprintf(buf, len, "m^%d kg^%d s^%d rad^%d K^%d", d.L, d.M, d.T, d.A, d.K);
	else
		snprintf(buf, len, "m^%d kg^%d s^%d rad^%d", d.L, d.M, d.T, d.A);
}

static int is_digit(char c)
{
	return c >= '0' && c <= '9';
}

static int is_unit_char(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '%';
}

int bc_number_scan(const char *s, double *out, size_t *used)
{
	const char *p = s;
	char buf[128];
	size_t n;
	int digits = 0;
	double x;
	char *end;

	if (*p == '+' || *p == '-')
		p++;
	while (is_digit(*p)) {
		p++;
		digits++;
	}
	if (*p == '.') {
		p++;
		while (is_digit(*p)) {
			p++;
			digits++;
		}
	}
	if (!digits)
		return -1;
	if ((*p == 'e' || *p == 'E') &&
	    (is_digit(p[1]) || ((p[1] == '+' || p[1] == '-') && is_digit(p[2])))) {
		p += 2;
		while (is_digit(*p))
			p++;
	}
	n = (size_t)(p - s);
	if (n >= sizeof buf)
		return -2;
	memcpy(buf, s, n);
	buf[n] = '\0';
	errno = 0;
	x = strtod(buf, &end);
	if (end != buf + n)
		return -1;
	if (errno == ERANGE || !isfinite(x))
		return -2;
	*out = x + 0.0; /* -0 becomes 0 */
	*used = n;
	return 0;
}

static const struct unit_sym *find_unit(const char *sym, size_t len)
{
	size_t i;

	for (i = 0; i < sizeof unit_table / sizeof unit_table[0]; i++)
		if (strlen(unit_table[i].sym) == len && memcmp(unit_table[i].sym, sym, len) == 0)
			return &unit_table[i];
	return NULL;
}

double bc_unit_factor(const char *sym, bool mass_context)
{
	const struct unit_sym *u;

	if (strcmp(sym, "g") == 0)
		return mass_context ? 1e-3 : BC_G0;
	u = find_unit(sym, strlen(sym));
	return u ? u->factor : 0.0;
}

static void dim_add(struct bc_dim *d, struct bc_dim u, int power)
{
	d->L = (signed char)(d->L + u.L * power);
	d->M = (signed char)(d->M + u.M * power);
	d->T = (signed char)(d->T + u.T * power);
	d->A = (signed char)(d->A + u.A * power);
	d->K = (signed char)(d->K + u.K * power);
}

/* unit-expr = factor { ('*' | ' ' | '/') factor }, factor = symbol ['^' int] */
static int parse_units(const char *p, bool mass_context, struct bc_dim *dim, double *factor,
		       char *why, size_t whylen)
{
	static const struct unit_sym gram = { "g", D(0, 1, 0, 0), 1e-3 };
	static const struct unit_sym gee = { "g", D(1, 0, -2, 0), BC_G0 };
	int sign = 1, first = 1;

	*dim = BC_DIM_NONE;
	*factor = 1.0;
	while (*p) {
		const char *sym;
		size_t len;
		const struct unit_sym *u;
		int power = 1;

		if (!first) {
			if (*p == '/') {
				sign = -1;
				p++;
			} else if (*p == '*') {
				sign = 1;
				p++;
			} else if (*p == ' ') {
				sign = 1;
			} else {
				snprintf(why, whylen, "unexpected '%c' in unit", *p);
				return -1;
			}
			while (*p == ' ')
				p++;
		}
		first = 0;
		sym = p;
		while (is_unit_char(*p))
			p++;
		len = (size_t)(p - sym);
		if (len == 0) {
			if (*p)
				snprintf(why, whylen, "unexpected '%c' in unit", *p);
			else
				snprintf(why, whylen, "unit missing after an operator");
			return -1;
		}
		if (len == 1 && sym[0] == 'g')
			u = mass_context ? &gram : &gee;
		else
			u = find_unit(sym, len);
		if (!u) {
			snprintf(why, whylen, "unknown unit '%.*s'", (int)(len > 32 ? 32 : len), sym);
			return -1;
		}
		if (*p == '^') {
			int neg = 0;

			p++;
			if (*p == '-') {
				neg = 1;
				p++;
			}
			if (!is_digit(*p) || is_digit(p[1])) {
				snprintf(why, whylen, "exponent must be a single digit after '^'");
				return -1;
			}
			power = *p++ - '0';
			if (neg)
				power = -power;
		}
		dim_add(dim, u->dim, sign * power);
		*factor *= pow(u->factor, sign * power);
		while (*p == ' ' && (p[1] == ' ' || p[1] == '*' || p[1] == '/'))
			p++;
		if (*p == ' ' && p[1] == '\0') {
			snprintf(why, whylen, "trailing space");
			return -1;
		}
	}
	return 0;
}

/* An absolute temperature: the number x and its whole unit p (SPEC 4.16). */
static int absolute_temperature(const char *s, double x, const char *p, double *out, char *why, size_t whylen)
{
	double k;

	if (*p == '\0' || strcmp(p, "K") == 0) {
		k = x;
	} else if (strcmp(p, "degC") == 0) {
		k = x + 273.15;
	} else if (strcmp(p, "degF") == 0) {
		k = (x - 32) * 5.0 / 9.0 + 273.15;
	} else {
		struct bc_dim got;
		double f;

		if (parse_units(p, false, &got, &f, why, whylen) != 0)
			return -1;
		if (!bc_dim_eq(got, BC_DIM_TEMPERATURE)) {
			char gn[80];

			bc_dim_name(got, gn, sizeof gn);
			snprintf(why, whylen, "expected a temperature, got %s ('%.40s')", gn, s);
		} else {
			snprintf(why, whylen, "a temperature takes K, degC or degF as its whole unit, got '%.40s'", s);
		}
		return -1;
	}
	if (!(k >= BC_TEMP_MIN_K && k <= BC_TEMP_MAX_K)) {
		snprintf(why, whylen, "temperature '%.40s' is %.6g K, outside 150-3000 K%s", s, k,
			 *p == '\0' ? " (a bare number is kelvin: write degC or degF for those scales)" : "");
		return -1;
	}
	*out = k;
	return 0;
}

/* k when f is 10^k (to 1e-12: N/mm^2 is 1e6), else BC_QDEC_NOT_P10. */
int bc_quantity_pow10(double f)
{
	int k;

	if (!(f > 0))
		return BC_QDEC_NOT_P10;
	k = (int)floor(log10(f) + 0.5);
	if (k < -30 || k > 30 || fabs(f / pow(10, k) - 1) > 1e-12)
		return BC_QDEC_NOT_P10;
	return k;
}

/* The number text s[0..n) with its decimal point shifted by k places, read
 * once (correctly rounded). */
static double shift_decimal(const char *s, size_t n, int k)
{
	char buf[160];
	const char *e = memchr(s, 'e', n);
	size_t mn;
	long ex = 0;

	if (!e)
		e = memchr(s, 'E', n);
	mn = e ? (size_t)(e - s) : n;
	if (e)
		ex = strtol(e + 1, NULL, 10);
	/* a zero's exponent may be any length (0e4666...6): clamp before the shift */
	if (ex > 100000)
		ex = 100000;
	if (ex < -100000)
		ex = -100000;
	if (mn > 120)
		mn = 120;
	snprintf(buf, sizeof buf, "%.*se%ld", (int)mn, s, ex + k);
	return strtod(buf, NULL);
}

/* The decimal m 10^e of the number text s[0..n) (exact when it has at most
 * 18 significant digits). */
static void scan_decimal(const char *s, size_t n, struct bc_qdec *d)
{
	size_t i = 0;
	int digits = 0;
	bool neg = false, frac = false;
	int64_t m = 0;
	int e = 0;

	d->exact = true;
	if (i < n && (s[i] == '+' || s[i] == '-'))
		neg = s[i++] == '-';
	for (; i < n && (is_digit(s[i]) || s[i] == '.'); i++) {
		if (s[i] == '.') {
			frac = true;
			continue;
		}
		if (m == 0 && s[i] == '0') {
			if (frac)
				e--;
			continue;
		}
		if (digits >= 18) {
			d->exact = false;
			if (!frac)
				e++;
			continue;
		}
		m = m * 10 + (s[i] - '0');
		digits++;
		if (frac)
			e--;
	}
	if (i < n && (s[i] == 'e' || s[i] == 'E')) {
		long x = strtol(s + i + 1, NULL, 10);

		if (x > 400 || x < -400)
			d->exact = false;
		else
			e += (int)x;
	}
	while (m != 0 && m % 10 == 0) {
		m /= 10;
		e++;
	}
	d->m = neg ? -m : m;
	d->e = e;
}

/* m 10^k correctly rounded: one exact operation when m and 10^|k| are exact
 * doubles, else strtod of the decimal. */
static double dec_round(int64_t m, int k)
{
	static const double p10[] = { 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
				      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };
	char buf[64];

	if (m > -9007199254740992LL && m < 9007199254740992LL && k >= -22 && k <= 22)
		return k >= 0 ? (double)m * p10[k] : (double)m / p10[-k];
	snprintf(buf, sizeof buf, "%" PRId64 "e%d", m, k);
	return strtod(buf, NULL);
}

double bc_qdec_value(const struct bc_qdec *d, int64_t i, bool si)
{
	int64_t mi;

	if (__builtin_mul_overflow(d->m, i, &mi)) {
		/* beyond 64 bits (a step of 17 digits times 10^5 rows): in binary */
		double x = (double)d->m * (double)i * pow(10, d->e);

		return si ? x * d->factor : x;
	}
	if (si && d->p10 != BC_QDEC_NOT_P10)
		return dec_round(mi, d->e + d->p10);
	return si ? dec_round(mi, d->e) * d->factor : dec_round(mi, d->e);
}

int bc_quantity_parse(const char *s, struct bc_dim want, unsigned flags, double *out, char *why,
		      size_t whylen)
{
	return bc_quantity_parse_dec(s, want, flags, out, NULL, why, whylen);
}

int bc_quantity_parse_dec(const char *s, struct bc_dim want, unsigned flags, double *out, struct bc_qdec *dec,
			  char *why, size_t whylen)
{
	double x, factor;
	size_t used;
	struct bc_dim got;
	const char *p;
	bool mass_ctx = bc_dim_eq(want, BC_DIM_MASS) || (flags & BC_QF_MASS_AS_WEIGHT);
	char wn[80], gn[80];
	int rc;

	if (!s || !*s) {
		snprintf(why, whylen, "empty value");
		return -1;
	}
	if (s[0] == ' ' || s[0] == '\t') {
		snprintf(why, whylen, "leading space in '%.40s'", s);
		return -1;
	}
	rc = bc_number_scan(s, &x, &used);
	if (rc == -2) {
		snprintf(why, whylen, "number out of range in '%.40s'", s);
		return -1;
	}
	if (rc != 0) {
		snprintf(why, whylen, "expected a number, got '%.40s'", s);
		return -1;
	}
	p = s + used;
	if (p[0] == 'x' || p[0] == 'X') {
		snprintf(why, whylen, "hexadecimal numbers are not accepted: '%.40s'", s);
		return -1;
	}
	while (*p == ' ')
		p++;
	if (*p == '\0' && p != s + used) {
		snprintf(why, whylen, "trailing space");
		return -1;
	}
	if (bc_dim_eq(want, BC_DIM_TEMPERATURE))
		return absolute_temperature(s, x, p, out, why, whylen);
	if (dec) {
		scan_decimal(s, used, dec);
		dec->factor = 1;
		dec->p10 = 0;
	}
	if (*p == '\0') {
		/* a bare number is in SI base units of the key's dimension */
		if (!(fabs(x) <= BC_QTY_MAX)) {
			snprintf(why, whylen, "value out of range (magnitude over 1e15 in SI units): '%.40s'", s);
			return -1;
		}
		*out = x;
		return 0;
	}
	if (parse_units(p, mass_ctx, &got, &factor, why, whylen) != 0)
		return -1;
	if (dec) {
		dec->factor = factor;
		dec->p10 = bc_quantity_pow10(factor);
	}
	/* a power-of-ten unit shifts the decimal point (0.035 bar is 3500 Pa,
	 * not 3500.0000000000005); any other is one multiplication (SPEC 4.18) */
	if (bc_quantity_pow10(factor) != BC_QDEC_NOT_P10)
		x = shift_decimal(s, used, bc_quantity_pow10(factor));
	else
		x *= factor;
	if (!bc_dim_eq(got, want)) {
		if (dec)
			dec->m = 0, dec->exact = false; /* converted: no decimal in a unit of the key */
		if ((flags & BC_QF_WEIGHT_AS_MASS) && bc_dim_eq(got, BC_DIM_FORCE)) {
			x /= BC_G0;
		} else if ((flags & BC_QF_MASS_AS_WEIGHT) && bc_dim_eq(got, BC_DIM_MASS)) {
			x *= BC_G0;
		} else if ((flags & BC_QF_GRADE) && bc_dim_eq(got, BC_DIM_ANGLE)) {
			if (!(fabs(x) < BC_PI / 2)) {
				snprintf(why, whylen, "grade angle must lie within (-90, 90) deg");
				return -1;
			}
			x = tan(x);
		} else {
			bc_dim_name(want, wn, sizeof wn);
			bc_dim_name(got, gn, sizeof gn);
			snprintf(why, whylen, "expected %s, got %s ('%.40s')", wn, gn, s);
			return -1;
		}
	}
	if (!(fabs(x) <= BC_QTY_MAX)) {
		snprintf(why, whylen, "value out of range (magnitude over 1e15 in SI units): '%.40s'", s);
		return -1;
	}
	*out = x + 0.0;
	return 0;
}
