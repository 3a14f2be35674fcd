/* libFuzzer target: the quantity parser on arbitrary text, every dimension. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const struct bc_dim *const dims[] = { &BC_DIM_NONE, &BC_DIM_LENGTH, &BC_DIM_MASS, &BC_DIM_FORCE,
						     &BC_DIM_PRESSURE, &BC_DIM_SPEED, &BC_DIM_ACCEL, &BC_DIM_GAIN,
						     &BC_DIM_DRAG, &BC_DIM_TIME };
	static const unsigned flags[] = { 0, BC_QF_WEIGHT_AS_MASS, BC_QF_MASS_AS_WEIGHT, BC_QF_GRADE };
	char *s, why[256];
	double x;
	size_t i, j;

	if (size > 4096)
		return 0;
	s = malloc(size + 1);
	if (!s)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	for (i = 0; i < sizeof dims / sizeof dims[0]; i++)
		for (j = 0; j < sizeof flags / sizeof flags[0]; j++) {
			why[0] = '\0';
			if (bc_quantity_parse(s, *dims[i], flags[j], &x, why, sizeof why) == 0) {
				if (!isfinite(x))
					abort(); /* a parsed quantity is always finite */
			} else if (!why[0] || !memchr(why, '\0', sizeof why)) {
				abort(); /* every error says why */
			}
		}
	free(s);
	return 0;
}
