/* test_bench.c - bench (src/scene/bench.c) times what the quantity table
 * says: every bench entry of every quantity row is a line of bench's
 * table, once, with its points, a time and an error measured against the
 * row's reference; and the error column is the reference's, not the fast
 * path's own estimate. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench.h"
#include "quantity.h"
#include "check_run.h"

#define MAX_LINES 64

typedef struct bench_line {
	char name[64];
	double points, ns, err;
} bench_line;

/* Runs bench with few points and one reference sample per line (the
 * numbers are not timed here, only listed) and reads its TSV table back. */
static int run_bench(bench_line *lines, int max)
{
	mob_bench_opts opts = { 1e-4, 1 };
	FILE *f = tmpfile();
	char buf[256];
	int n = 0;

	ck_assert_ptr_nonnull(f);
	ck_assert_int_eq(mob_bench_run_opts(f, MOB_FMT_TSV, 10, 1, &opts, NULL),
			 0);
	rewind(f);
	while (fgets(buf, sizeof buf, f) && n < max) {
		if (buf[0] == '#')
			continue;
		ck_assert_int_eq(sscanf(buf, "%63s %lf %lf %lf", lines[n].name,
					&lines[n].points, &lines[n].ns,
					&lines[n].err), 4);
		n++;
	}
	fclose(f);
	return n;
}

static const bench_line *find_line(const bench_line *lines, int n,
				   const char *name, int *count)
{
	const bench_line *found = NULL;

	*count = 0;
	for (int i = 0; i < n; i++)
		if (!strcmp(lines[i].name, name)) {
			found = &lines[i];
			(*count)++;
		}
	return found;
}

/* The one bench run every test reads: made once, before the tests fork
 * (an unchecked fixture runs in the parent), since a run costs seconds
 * (order=exact's lines) and each test would repeat it. */
static bench_line shared_lines[MAX_LINES];
static int shared_n;

static void bench_once(void)
{
	shared_n = run_bench(shared_lines, MAX_LINES);
}

static int bench_lines(bench_line *lines, int max)
{
	for (int i = 0; i < shared_n && i < max; i++)
		lines[i] = shared_lines[i];
	return shared_n < max ? shared_n : max;
}

/* Every entry of the quantity table is benched once, with a reference
 * to measure it against; a row given a bench entry that bench does not
 * run, or runs twice, fails here. */
START_TEST(test_bench_lists_every_entry)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), nq, entries = 0;
	const mob_quantity_desc *qt = mob_quantity_table(&nq);

	for (int q = 0; q < nq; q++) {
		if (!qt[q].bench)
			continue;
		ck_assert_msg(qt[q].ref_row != NULL,
			      "%s has bench entries but no reference row",
			      qt[q].name);
		for (const mob_bench_entry *e = qt[q].bench; e->name; e++) {
			int count;
			const bench_line *l = find_line(lines, n, e->name, &count);

			entries++;
			ck_assert_msg(count == 1, "%s (%s): %d bench lines",
				      e->name, qt[q].name, count);
			ck_assert(l->points >= 1);
			ck_assert_msg(l->ns > 0 && isfinite(l->ns), "%s: %g ns",
				      e->name, l->ns);
			ck_assert_msg(l->err >= 0 && isfinite(l->err),
				      "%s: maxrelerr %g", e->name, l->err);
		}
	}
	ck_assert_int_gt(entries, 0);
	ck_assert_int_gt(n, entries);	/* and the kernel lines after them */
}
END_TEST

/* The error column measures against the exact reference: msd's
 * bending=fit line compares the paper's Batchelor fit with the exact
 * bending integrals and must show the fit's error, while the exact line
 * is at rounding level.  At the one sample, t = 1 ns, the fit's Delta is
 * 5.27962e-5 and the exact one 5.28130e-5 (`msd perp t=1ns [bending=fit]
 * precision 17`), 3.2e-4 apart, so > 1e-6 holds with a wide margin;
 * verify bounds the exact line's columns by 1.8e-15 there (`verify msd
 * perp t=1ns`), so < 1e-12 leaves a factor 500. */
START_TEST(test_bench_error_from_reference)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), c1, c2;
	const bench_line *fit = find_line(lines, n, "msd_perp_fit", &c1);
	const bench_line *exact = find_line(lines, n, "msd_perp", &c2);

	ck_assert(fit && exact);
	ck_assert_msg(exact->err < 1e-12, "msd_perp: %g", exact->err);
	ck_assert_msg(fit->err > 1e-6, "msd_perp_fit: %g", fit->err);
}
END_TEST

/* The simulate line: one trapped path, timed whole, its error the
 * sample variance's deviation from kT/K.  At the 1000 samples of this
 * run (the least it takes) its standard deviation is sqrt(2 * 87/1000)
 * = 0.42 (the trap's time is ~87 steps), so 3 leaves seven of them. */
START_TEST(test_bench_simulate_line)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), count;
	const bench_line *l = find_line(lines, n, "simulate_trap", &count);

	ck_assert_int_eq(count, 1);
	ck_assert_double_eq(l->points, 1000);
	ck_assert(l->ns > 0 && isfinite(l->ns));
	ck_assert(l->err >= 0 && l->err < 3);
}
END_TEST

/* The free simulate line: one free path, timed whole, its error the
 * largest distance of the interpolated covariance from the direct second
 * difference of the msd, relative to c(0).  At the 1000 samples of this
 * run the direct difference rounds by ~4 eps k c(0) < 1e-12 and the
 * interpolation is stated exact to ~1e-9 of c(k) <= c(0), so < 1e-8. */
START_TEST(test_bench_simulate_free_line)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), count;
	const bench_line *l = find_line(lines, n, "simulate_free", &count);

	ck_assert_int_eq(count, 1);
	ck_assert_double_eq(l->points, 1000);
	ck_assert(l->ns > 0 && isfinite(l->ns));
	ck_assert_msg(l->err >= 0 && l->err < 1e-8, "simulate_free: %g", l->err);
}
END_TEST

/* The estimate line: the blocked periodogram of 1e4 samples (the least
 * it takes) of an AR(1) trace, its error the mean of estimate/exact - 1
 * over the points, of standard deviation sqrt(2/1e4) = 0.014: < 0.1
 * leaves seven of them. */
START_TEST(test_bench_estimate_line)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), count;
	const bench_line *l = find_line(lines, n, "estimate_psd", &count);

	ck_assert_int_eq(count, 1);
	ck_assert_double_eq(l->points, 10000);
	ck_assert(l->ns > 0 && isfinite(l->ns));
	ck_assert_msg(l->err >= 0 && l->err < 0.1, "estimate_psd: %g", l->err);
}
END_TEST

/* The fit line (fit_psd_3free): one line, timed, and its error the
 * distance of the fitted ks, kb, K from the set that made the noise-free
 * spectrum; the solver stops at steps of 1e-10 in log, and the forward-
 * difference Jacobian costs ~1e-8 relative, so < 1e-6 holds with room. */
START_TEST(test_bench_fit_line)
{
	bench_line lines[MAX_LINES];
	int n = bench_lines(lines, MAX_LINES), count;
	const bench_line *l = find_line(lines, n, "fit_psd_3free", &count);

	ck_assert_int_eq(count, 1);
	ck_assert(l->points >= 10 && l->ns > 0 && isfinite(l->ns));
	ck_assert_msg(l->err < 1e-6, "fit_psd_3free: %g", l->err);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("bench");
	TCase *tc = tcase_create("lines");

	tcase_set_timeout(tc, 120);
	tcase_add_unchecked_fixture(tc, bench_once, NULL);
	tcase_add_test(tc, test_bench_lists_every_entry);
	tcase_add_test(tc, test_bench_error_from_reference);
	tcase_add_test(tc, test_bench_simulate_line);
	tcase_add_test(tc, test_bench_simulate_free_line);
	tcase_add_test(tc, test_bench_estimate_line);
	tcase_add_test(tc, test_bench_fit_line);
	suite_add_tcase(s, tc);
	return mob_check_run(s);
}
