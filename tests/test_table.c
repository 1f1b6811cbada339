/* test_table.c - the table writer: the column width holds the longest
 * number %g gives at each precision, csv quoting, the header lines of
 * each format, and a known unit for every column of every quantity. */
#define _GNU_SOURCE
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "series.h"
#include "table.h"
#include "quantity.h"
#include "check_run.h"

/* The whole output of one table: names, units, rows of cells. */
static char *write_table(mob_table_fmt fmt, int precision, const char **names,
			 const char **units, int ncol, const char *const *cells,
			 int nrows)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	mob_table t;

	ck_assert_ptr_nonnull(f);
	mob_table_begin(&t, f, fmt, precision, names, units, ncol, 1);
	for (int r = 0; r < nrows; r++)
		mob_table_row_cells(&t, cells + r * ncol, ncol);
	fclose(f);
	return buf;
}

/* Values at the ends of %g's forms: largest and smallest exponents, the
 * longest fixed forms just above 1e-4 and just below 10^precision. */
START_TEST(test_number_width_bound)
{
	const double v[] = { -DBL_MAX, -DBL_MIN, -4.9406564584124654e-324,
			     -1.2345678901234567e-300, -1.2345678901234567e+300,
			     -0.00012345678901234567, -0.00099999999999999999,
			     -123456789012345678.0, -9.9999999999999999e16,
			     NAN, -INFINITY, -0.0 };

	for (int p = 1; p <= 17; p++)
		for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
			char buf[64];

			mob_table_format(buf, sizeof buf, v[i], p);
			ck_assert_msg((int)strlen(buf) <= mob_table_number_width(p),
				      "'%s' (precision %d) is wider than %d", buf,
				      p, mob_table_number_width(p));
		}
}
END_TEST

START_TEST(test_csv_quoting)
{
	const char *names[] = { "name", "x" }, *units[] = { "-", "m" };
	const char *cells[] = { "a,\"b\"", "1", "plain", "2" };
	char *out = write_table(MOB_FMT_CSV, 6, names, units, 2, cells, 2);

	ck_assert_str_eq(out, "name,x\n# units: -,m\n\"a,\"\"b\"\"\",1\nplain,2\n");
	free(out);
}
END_TEST

START_TEST(test_tsv_lines)
{
	const char *names[] = { "t", "msd" }, *units[] = { "s", "m^2" };
	const char *cells[] = { "1", "2" };
	char *out = write_table(MOB_FMT_TSV, 6, names, units, 2, cells, 1);

	ck_assert_str_eq(out, "# t\tmsd\n# units: s\tm^2\n1\t2\n");
	free(out);
	out = write_table(MOB_FMT_TSV, 6, names, NULL, 2, cells, 1);
	ck_assert_str_eq(out, "# t\tmsd\n1\t2\n");
	free(out);
}
END_TEST

/* Column layout: names, units and the widest numbers end at the same
 * places; a long name or unit widens its column. */
START_TEST(test_column_lines)
{
	const char *names[] = { "t", "a_rather_long_name" };
	const char *units[] = { "a_long_unit", "1" };
	const char *cells[] = { "-1.23e-300", "1", "1", "-1.23e-300" };
	char *out = write_table(MOB_FMT_COLUMN, 3, names, units, 2, cells, 2);
	/* column 0: max(3 + 7, 1 + 2, 11 + 9) = 20; column 1: 18 */
	const char *want =
		"#                  t  a_rather_long_name\n"
		"# units: a_long_unit                   1\n"
		"          -1.23e-300                   1\n"
		"                   1          -1.23e-300\n";

	ck_assert_str_eq(out, want);
	free(out);
}
END_TEST

START_TEST(test_fmt_names)
{
	mob_table_fmt f;
	char list[64];

	for (int i = MOB_FMT_AUTO; i <= MOB_FMT_COLUMN; i++) {
		ck_assert_int_eq(mob_table_fmt_parse(mob_table_fmt_name(i), &f), 0);
		ck_assert_int_eq(f, i);
	}
	ck_assert_int_eq(mob_table_fmt_parse("xml", &f), -1);
	mob_table_fmt_list(list, sizeof list);
	ck_assert_str_eq(list, "auto, tsv, csv, column");
}
END_TEST

/* Every column of every quantity of the quantity table, scanned over
 * every parameter or not, has a unit, and err has that of the value it
 * bounds (written out here: the specification the table must meet). */
START_TEST(test_every_column_has_a_unit)
{
	static const char *err_unit[MOB_Q_COUNT_] = {
		[MOB_Q_MOBILITY] = "1", [MOB_Q_MSD] = "m^2",
		[MOB_Q_VACF] = "m^2/s^2", [MOB_Q_PSD] = "m^2.s",
		[MOB_Q_TD] = "s", [MOB_Q_MINALPHA] = "1",
		[MOB_Q_FRICTION] = "1", [MOB_Q_WALL] = "1",
		[MOB_Q_ROTATION] = "1", [MOB_Q_COUPLING] = "1",
		[MOB_Q_MSAD] = "rad^2", [MOB_Q_RVACF] = "rad^2/s^2",
	};
	int nq, np;
	const mob_param_desc *params = mob_param_descs(&np);

	mob_quantity_table(&nq);
	for (int q = 0; q < nq; q++)
		for (int k = 0; k <= np + 1; k++) {
			mob_request rq = { .q = (mob_quantity)q };
			const char *names[MOB_MAX_COLUMNS], *units[MOB_MAX_COLUMNS];
			int n;

			rq.scan = k == 0 ? NULL : k <= np ? &params[k - 1]
							  : mob_param_C();
			n = mob_series_columns(&rq, names, units);
			ck_assert_ptr_nonnull(err_unit[q]);
			for (int c = 0; c < n; c++) {
				ck_assert_msg(units[c] && units[c][0],
					      "column %s has no unit", names[c]);
				if (!strcmp(names[c], "err"))
					ck_assert_str_eq(units[c], err_unit[q]);
			}
			if (rq.scan)
				ck_assert_str_eq(units[0],
						 mob_dim_unit(rq.scan->dim));
		}
}
END_TEST

static Suite *table_suite(void)
{
	Suite *s = suite_create("table");
	TCase *tc = tcase_create("table");

	tcase_set_timeout(tc, 60); /* as the other suites: a loaded CI machine */

	tcase_add_test(tc, test_number_width_bound);
	tcase_add_test(tc, test_csv_quoting);
	tcase_add_test(tc, test_tsv_lines);
	tcase_add_test(tc, test_column_lines);
	tcase_add_test(tc, test_fmt_names);
	tcase_add_test(tc, test_every_column_has_a_unit);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(table_suite());
}
