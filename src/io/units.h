/* Quantities with units: `number [unit-expression]` (SPEC 1). Parsing is done
 * at the edges only; everything inside is SI. */
#ifndef BC_UNITS_H
#define BC_UNITS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Exponents of length, mass, time, plane angle and temperature. */
struct bc_dim {
	signed char L, M, T, A, K;
};

extern const struct bc_dim BC_DIM_NONE, BC_DIM_LENGTH, BC_DIM_MASS, BC_DIM_TIME, BC_DIM_FORCE,
	BC_DIM_PRESSURE, BC_DIM_SPEED, BC_DIM_ACCEL, BC_DIM_GAIN, BC_DIM_VOLUME, BC_DIM_AREA,
	BC_DIM_DENSITY, BC_DIM_DRAG, BC_DIM_ENERGY, BC_DIM_POWER, BC_DIM_ANGLE, BC_DIM_INV_SPEED2,
	BC_DIM_TEMPERATURE, BC_DIM_SPECIFIC_HEAT, BC_DIM_CONDUCTIVITY, BC_DIM_HTC, BC_DIM_CONDUCTANCE;

bool bc_dim_eq(struct bc_dim a, struct bc_dim b);
/* "a length", "a pressure", ... or the exponents when the dimension has no name. */
void bc_dim_name(struct bc_dim d, char *buf, size_t len);

/* Largest magnitude accepted, in SI base units: keeps every product the models
 * form (v^2 C, W h / L, ...) far from overflow. */
#define BC_QTY_MAX 1e15

enum bc_qflags {
	BC_QF_WEIGHT_AS_MASS = 1, /* a mass key may be a weight: divided by g0 */
	BC_QF_MASS_AS_WEIGHT = 2, /* a force (axle load) key may be a mass: times g0 */
	BC_QF_GRADE = 4           /* dimensionless rise/run, or an angle (tan taken) */
};

/* Strict number: [+-]digits[.digits][e[+-]digits]; no space, hex, nan, inf,
 * no overflow or underflow. The length used is returned in *used. */
int bc_number_scan(const char *s, double *out, size_t *used);

/* A quantity of BC_DIM_TEMPERATURE is an absolute temperature (SPEC 4.16):
 * its whole unit is K, degC (+273.15) or degF ((x - 32) 5/9 + 273.15), a
 * bare number kelvin, and it must lie in 150-3000 K. Inside a compound unit
 * K and degC are 1 K and degF 5/9 K. */
#define BC_TEMP_MIN_K 150.0
#define BC_TEMP_MAX_K 3000.0

/* Parse s into SI in *out, checking its dimension against want. On error
 * returns -1 and writes a message (without position) into why. */
int bc_quantity_parse(const char *s, struct bc_dim want, unsigned flags, double *out, char *why,
		      size_t whylen);

/* A value's decimal as written (SPEC 4.18): m 10^e in the written unit,
 * whose SI factor is factor (10^p10 when a power of ten). */
#define BC_QDEC_NOT_P10 (-1000)
struct bc_qdec {
	int64_t m;
	int e;
	double factor;
	int p10;
	bool exact; /* m, e hold the text (at most 18 significant digits) */
};
/* k when f is 10^k (to 1e-12), else BC_QDEC_NOT_P10. */
int bc_quantity_pow10(double f);
/* bc_quantity_parse that also fills *dec (NULL: not wanted). */
int bc_quantity_parse_dec(const char *s, struct bc_dim want, unsigned flags, double *out, struct bc_qdec *dec,
			  char *why, size_t whylen);
/* i times the decimal: in the written unit, or in SI (si) as the unit parser
 * reads it: a power-of-ten unit shifts the decimal point, any other is one
 * multiplication. */
double bc_qdec_value(const struct bc_qdec *d, int64_t i, bool si);

/* Factor of one unit symbol to SI (for tests and writers); 0 when unknown. */
double bc_unit_factor(const char *sym, bool mass_context);

#endif
