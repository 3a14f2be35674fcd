/* Shared helpers for the Check unit tests. */
#ifndef BC_TEST_H
#define BC_TEST_H

#include <check.h>
#include <stdlib.h>

/* Run one suite; the process exit status is the failure count (0 = pass). */
#define BC_TEST_MAIN(make_suite)                                                \
	int main(void)                                                          \
	{                                                                       \
		SRunner *sr = srunner_create(make_suite());                     \
		int failed;                                                     \
		srunner_run_all(sr, CK_NORMAL);                                 \
		failed = srunner_ntests_failed(sr);                             \
		srunner_free(sr);                                               \
		return failed ? EXIT_FAILURE : EXIT_SUCCESS;                    \
	}

/* Relative tolerance comparison with an absolute floor. */
#define ck_assert_rel(x, y, rel)                                                \
	ck_assert_double_eq_tol((x), (y), (rel) * (fabs((double)(y)) > 1e-300 ? fabs((double)(y)) : 1.0))

#define LBF 4.4482216152605 /* N, 0.45359237 kg * g0 */
#define INCH 0.0254         /* m */
#define PSI (LBF / (INCH * INCH))
#define FOOT 0.3048

#endif
