/* Output layer: one document, three renderings. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bc_core.h"
#include "bc_test.h"
#include "output.h"

static char *render(const struct bc_doc *d, enum bc_format f, enum bc_units u)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);

	ck_assert_ptr_nonnull(m);
	ck_assert_int_eq(bc_doc_write(m, d, f, u), 0);
	fclose(m);
	return buf;
}

static void sample(struct bc_doc *d)
{
	struct bc_onode *arr, *row;

	bc_doc_init(d);
	bc_out_str(d, &d->root, "name", "Name", "say \"hi\", ok");
	bc_out_num(d, &d->root, "distance", "Distance", BC_Q_LENGTH, 2, 66.6695);
	bc_out_num(d, &d->root, "undefined", "Undefined", BC_Q_Z, 3, BC_NAN);
	arr = bc_out_arr(d, &d->root, "rows", "Rows");
	for (int i = 1; i <= 2; i++) {
		row = bc_out_row(d, arr);
		bc_out_num(d, row, "pressure", "P", BC_Q_PRESSURE, 1, i * 100 * PSI);
		bc_out_num(d, row, "z", "z", BC_Q_Z, 3, 0.1 * i);
		bc_out_str(d, row, "axle", "axle", i == 1 ? "front" : NULL);
	}
}

START_TEST(json_rendering)
{
	struct bc_doc d;
	char *s;

	sample(&d);
	s = render(&d, BC_FMT_JSON, BC_UNITS_US);
	/* JSON is SI whatever --units says, shortest round-trip digits, null for NaN */
	ck_assert_ptr_nonnull(strstr(s, "\"name\": \"say \\\"hi\\\", ok\""));
	ck_assert_ptr_nonnull(strstr(s, "\"distance\": 66.6695"));
	ck_assert_ptr_nonnull(strstr(s, "\"undefined\": null"));
	ck_assert_ptr_nonnull(strstr(s, "\"pressure\": 689475.7293168361"));
	ck_assert_ptr_nonnull(strstr(s, "\"z\": 0.2"));
	ck_assert_ptr_nonnull(strstr(s, "\"axle\": null"));
	free(s);
	bc_doc_free(&d);
}
END_TEST

START_TEST(csv_rendering)
{
	struct bc_doc d;
	char *s;

	sample(&d);
	s = render(&d, BC_FMT_CSV, BC_UNITS_US);
	ck_assert_str_eq(s, "pressure [psi],z [g],axle\r\n100,0.1,front\r\n200,0.2,\r\n");
	free(s);
	bc_doc_free(&d);
	/* no table: the scalars as one row, quoted per RFC 4180 */
	bc_doc_init(&d);
	bc_out_str(&d, &d.root, "name", "Name", "say \"hi\", ok");
	bc_out_num(&d, &d.root, "speed", "Speed", BC_Q_SPEED, 1, 10);
	s = render(&d, BC_FMT_CSV, BC_UNITS_SI);
	ck_assert_str_eq(s, "name,speed [km/h]\r\n\"say \"\"hi\"\", ok\",36\r\n");
	free(s);
	bc_doc_free(&d);
}
END_TEST

START_TEST(table_rendering)
{
	struct bc_doc d;
	char *s;

	sample(&d);
	s = render(&d, BC_FMT_TABLE, BC_UNITS_SI);
	ck_assert_ptr_nonnull(strstr(s, "Distance   66.67 m\n"));
	ck_assert_ptr_nonnull(strstr(s, "Undefined  -\n"));
	ck_assert_ptr_nonnull(strstr(s, "[kPa]"));
	ck_assert_ptr_nonnull(strstr(s, "689.5"));
	free(s);
	s = render(&d, BC_FMT_TABLE, BC_UNITS_US);
	ck_assert_ptr_nonnull(strstr(s, "218.73 ft"));
	ck_assert_ptr_nonnull(strstr(s, "[psi]"));
	free(s);
	bc_doc_free(&d);
}
END_TEST

START_TEST(shortest_round_trip)
{
	static const double xs[] = { 0.1, 1.0 / 3, 2.0 / 3 * 1e-300, 6894.757293168361, 1e22, 5e-324 };
	char buf[40];

	for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
		bc_fmt_double(buf, sizeof buf, xs[i]);
		ck_assert(strtod(buf, NULL) >= xs[i] && strtod(buf, NULL) <= xs[i]);
	}
	bc_fmt_double(buf, sizeof buf, 0.1);
	ck_assert_str_eq(buf, "0.1");
}
END_TEST

/* The old formatter, obviously right: the shortest of %.15g..%.17g that
 * strtod reads back as x. The fast one must print the same bytes. */
static void oracle(char *buf, size_t len, double x)
{
	for (int p = 15; p <= 17; p++) {
		snprintf(buf, len, "%.*g", p, x);
		if (strtod(buf, NULL) >= x && strtod(buf, NULL) <= x)
			return;
	}
}

/* 200,000 here (valgrind runs this too); 10,000,000 were run once, by hand */
#ifndef FMT_SAMPLES
#define FMT_SAMPLES 200000L
#endif

START_TEST(fast_format_matches_oracle)
{
	/* random bit patterns (every exponent), short decimals (the common
	 * case: k x 0.1, k x 1e-3), powers of two and their neighbours, and
	 * unit conversions of sweep values */
	unsigned long long st = 88172645463325252ULL;
	char a[48], b[48];
	long n = 0;

	for (long k = 0; k < FMT_SAMPLES; k++) {
		double x;

		st ^= st << 13;
		st ^= st >> 7;
		st ^= st << 17;
		switch (k % 5) {
		case 0: memcpy(&x, &st, sizeof x); break;
		case 1: x = (double)(st % 100000) * 0.1; break;
		case 2: x = (double)(st % 1000000) * 1e-3 - 500; break;
		case 3: x = ldexp(1.0, (int)(st % 2000) - 1000) * (1 + ((double)((st >> 20) % 3) - 1) * 0x1p-52); break;
		default: x = 100.0 * (double)(st % 100000) / 4.4482216152605 * 0.0254; break;
		}
		if (!isfinite(x))
			continue;
		bc_fmt_double(a, sizeof a, x);
		oracle(b, sizeof b, x);
		ck_assert_msg(strcmp(a, b) == 0, "%.17g: fast '%s', oracle '%s'", x, a, b);
		n++;
	}
	ck_assert(n > FMT_SAMPLES / 10 * 9);
	/* edges: zero, negative zero, subnormal, the largest and smallest normals */
	{
		static const double e[] = { 0.0, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
					    -1.7976931348623157e308, 0.1, 1e21, 1e-5, 123456789012345678.0,
					    9.999999999999999e22 };

		for (size_t i = 0; i < sizeof e / sizeof e[0]; i++) {
			bc_fmt_double(a, sizeof a, e[i]);
			oracle(b, sizeof b, e[i]);
			ck_assert_str_eq(a, b);
		}
	}
}
END_TEST

/* SPEC 4.18's flattening: a nested table leads with its enclosing arrays'
 * naming members; per-axle arrays are column groups; columns are the union
 * over the rows in first-seen order (a row without one: empty); plain
 * arrays join with ';'; lock_order joins its names. */
START_TEST(csv_flattening)
{
	struct bc_doc d;
	struct bc_onode *loads, *ld, *rows, *row, *ax, *a, *lo, *pl;
	char *s, names[256];

	bc_doc_init(&d);
	loads = bc_out_arr(&d, &d.root, "loads", "Loads");
	for (int l = 0; l < 2; l++) {
		ld = bc_out_row(&d, loads);
		bc_out_str(&d, ld, "load", "Load", l ? "unladen" : "laden");
		rows = bc_out_arr(&d, ld, "rows", "Rows");
		for (int i = 0; i < 2; i++) {
			row = bc_out_row(&d, rows);
			bc_out_num(&d, row, "z", "z", BC_Q_Z, 3, 0.5 * i);
			if (l == 1 && i == 1)
				bc_out_num(&d, row, "extra", "extra", BC_Q_NONE, 3, 7);
			ax = bc_out_arr(&d, row, "axles", "axles");
			for (int j = 0; j < 2; j++) {
				a = bc_out_row(&d, ax);
				bc_out_str(&d, a, "name", "axle", j ? "drive" : "steer");
				bc_out_num(&d, a, "load", "load", BC_Q_FORCE, 1, 1000.0 * (j + 1));
			}
			lo = bc_out_arr(&d, row, "lock_order", "lock order");
			a = bc_out_row(&d, lo);
			bc_out_str(&d, a, "name", "axle", "drive");
			a = bc_out_row(&d, lo);
			bc_out_str(&d, a, "name", "axle", "steer");
			pl = bc_out_arr(&d, row, "list", "list");
			bc_out_num(&d, pl, NULL, NULL, BC_Q_NONE, 1, 1);
			bc_out_num(&d, pl, NULL, NULL, BC_Q_NONE, 1, 2.5);
		}
	}
	d.main_table = "loads.rows";
	s = render(&d, BC_FMT_CSV, BC_UNITS_SI);
	ck_assert_str_eq(s, "load,z [g],axles.steer.load [N],axles.drive.load [N],lock_order,list,extra\r\n"
			    "laden,0,1000,2000,drive;steer,1;2.5,\r\n"
			    "laden,0.5,1000,2000,drive;steer,1;2.5,\r\n"
			    "unladen,0,1000,2000,drive;steer,1;2.5,\r\n"
			    "unladen,0.5,1000,2000,drive;steer,1;2.5,7\r\n");
	free(s);
	ck_assert(bc_doc_has_table(&d, "loads"));
	ck_assert(bc_doc_has_table(&d, "loads.rows"));
	ck_assert(bc_doc_has_table(&d, "summary"));
	ck_assert(!bc_doc_has_table(&d, "rows"));
	ck_assert(!bc_doc_has_table(&d, "loads.rows.z"));
	bc_doc_table_names(&d, names, sizeof names);
	ck_assert_str_eq(names, "loads, loads.rows, summary");
	/* the enclosing array's naming column takes ARRAY.KEY when the table has that key */
	d.main_table = "loads";
	s = render(&d, BC_FMT_CSV, BC_UNITS_SI);
	ck_assert_str_eq(s, "load\r\nladen\r\nunladen\r\n");
	free(s);
	/* --table: the aligned table of one flattened table */
	d.pick = "loads.rows";
	s = render(&d, BC_FMT_TABLE, BC_UNITS_SI);
	ck_assert_ptr_nonnull(strstr(s, "   load      z"));
	ck_assert_ptr_nonnull(strstr(s, "unladen"));
	free(s);
	bc_doc_free(&d);
	/* an empty table: no row names its columns, so no record at all */
	bc_doc_init(&d);
	bc_out_arr(&d, &d.root, "rows", "Rows");
	s = render(&d, BC_FMT_CSV, BC_UNITS_SI);
	ck_assert_str_eq(s, "");
	free(s);
	bc_doc_free(&d);
}
END_TEST

/* A grid coordinate in its grid unit (or a power-of-ten multiple) shows its
 * decimal; in another unit the SI value converted. */
START_TEST(grid_cells)
{
	struct bc_doc d;
	struct bc_onode *arr, *row;
	char *s;

	bc_doc_init(&d);
	d.grid_unit_si = PSI;
	arr = bc_out_arr(&d, &d.root, "rows", "Rows");
	row = bc_out_row(&d, arr);
	bc_out_num(&d, row, "p", "p", BC_Q_PRESSURE, 1, 500 * PSI);
	bc_out_grid(row);
	bc_out_num(&d, row, "q", "q", BC_Q_PRESSURE, 1, 5 * (100 * PSI));
	s = render(&d, BC_FMT_CSV, BC_UNITS_US);
	ck_assert_str_eq(s, "p [psi],q [psi]\r\n500,500.00000000000006\r\n");
	free(s);
	s = render(&d, BC_FMT_CSV, BC_UNITS_SI);
	/* kPa is no power-of-ten multiple of psi: the SI values converted */
	ck_assert_ptr_nonnull(strstr(s, "p [kPa],q [kPa]\r\n3447.3786465841804,"));
	free(s);
	bc_doc_free(&d);
}
END_TEST

Suite *output_suite(void);
Suite *output_suite(void)
{
	Suite *s = suite_create("output");
	TCase *t = tcase_create("output");

	tcase_add_test(t, json_rendering);
	tcase_add_test(t, csv_rendering);
	tcase_add_test(t, table_rendering);
	tcase_add_test(t, shortest_round_trip);
	tcase_add_test(t, fast_format_matches_oracle);
	tcase_add_test(t, csv_flattening);
	tcase_add_test(t, grid_cells);
	tcase_set_timeout(t, 120);
	suite_add_tcase(s, t);
	return s;
}

BC_TEST_MAIN(output_suite)
