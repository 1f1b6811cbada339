/* test_estimate.c - the estimators of estimate.h against processes whose
 * answer is known in closed form: an Ornstein-Uhlenbeck trace sampled
 * exactly (an AR(1) sequence, whose aliased discrete-time spectrum is
 * exact) for the blocked periodogram, Brownian motion for the MSD.  The
 * criterion is statistical and over all points: sum of z^2, z = (estimate
 * - exact)/(its stated standard error evaluated at the exact value), must
 * lie in the central 99 % band of chi-square with one degree of freedom
 * per point.  Seeds are fixed, so the runs are reproducible. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "datafile.h"
#include "estimate.h"
#include "check_run.h"

/* x_{k+1} = a x_k + sqrt(var (1 - a^2)) xi, x_0 from the stationary law:
 * the exact sampling of an OU process with variance var and correlation
 * time tau = -dt/ln a. */
static double *ou_trace(size_t n, double a, double var, unsigned long seed)
{
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
	double *x = malloc(n * sizeof *x), kick = sqrt(var * (1 - a * a));

	ck_assert_ptr_nonnull(x);
	gsl_rng_set(r, seed);
	x[0] = gsl_ran_gaussian_ziggurat(r, sqrt(var));
	for (size_t k = 1; k < n; k++)
		x[k] = a * x[k - 1] + gsl_ran_gaussian_ziggurat(r, kick);
	gsl_rng_free(r);
	return x;
}

/* The two-sided spectrum of the AR(1) sequence, m^2 s:
 * S(f) = dt var (1 - a^2)/(1 - 2 a cos(2 pi f dt) + a^2), which is the OU
 * Lorentzian summed over all its aliases. */
static double ar1_spectrum(double f, double dt, double a, double var)
{
	return dt * var * (1 - a * a) /
	       (1 - 2 * a * cos(2 * M_PI * f * dt) + a * a);
}

/* The expectation of a blocked point: the mean over its raw frequencies
 * f_k = k/(n dt) of the one-sided 2 S (S alone at Nyquist).  The
 * periodogram's own bias (leakage) is O(tau/(n dt)) relative: 4e-5 here,
 * far below the 1/sqrt(100) statistical error. */
static double blocked_expectation(size_t b, const mob_psd_opts *o, size_t n,
				  double a, double var)
{
	size_t k0 = 1 + b * o->block, last = n / 2, m = 0;
	double sum = 0;

	for (size_t k = k0; k < k0 + o->block && k <= last; k++, m++)
		sum += (2 * k == n ? 1 : 2) *
		       ar1_spectrum((double)k / ((double)n * o->dt), o->dt, a, var);
	return (o->two_sided ? 0.5 : 1) * sum / (double)m;
}

/* The chi-square band check; prints the statistic when it fails. */
static void assert_chi2_in_band(double chi2, size_t dof, const char *what)
{
	double lo = gsl_cdf_chisq_Pinv(0.005, (double)dof);
	double hi = gsl_cdf_chisq_Pinv(0.995, (double)dof);

	ck_assert_msg(chi2 >= lo && chi2 <= hi,
		      "%s: chi2 = %g over %zu points, 99 %% band [%g, %g]", what,
		      chi2, dof, lo, hi);
}

static void check_ou_psd(mob_window w, int two_sided, unsigned long seed)
{
	const size_t n = 1 << 18;
	const double dt = 1e-4, a = exp(-dt / 1e-3), var = 2.5e-15;
	double *x = ou_trace(n, a, var, seed), chi2 = 0;
	mob_psd_opts o = { dt, 100, w, 0, two_sided };
	size_t np = mob_estimate_psd_points(n, o.block);
	mob_est_point *p = malloc(np * sizeof *p);

	ck_assert_ptr_nonnull(p);
	ck_assert_int_eq(mob_estimate_psd(x, n, &o, p), 0);
	for (size_t b = 0; b < np; b++) {
		double exact = blocked_expectation(b, &o, n, a, var);
		double z = (p[b].val - exact) / (exact * p[b].err / p[b].val);

		chi2 += z * z;
	}
	/* Blocks of 100 are means of 100 exponentials: z^2 has variance
	 * 2 + 6/100, so the band is 1.5 % too narrow, not more. */
	assert_chi2_in_band(chi2, np, w == MOB_WINDOW_HANN ? "OU psd, hann"
				      : "OU psd");
	free(p);
	free(x);
}

START_TEST(test_ou_psd_within_errors)
{
	check_ou_psd(MOB_WINDOW_NONE, 0, 1);
	check_ou_psd(MOB_WINDOW_NONE, 1, 2);
}
END_TEST

/* A Hann window correlates neighbours; the stated err must count it. */
START_TEST(test_ou_psd_hann_within_errors)
{
	check_ou_psd(MOB_WINDOW_HANN, 1, 3);
}
END_TEST

/* Parseval: sum of the one-sided P df over all points = the variance of
 * the samples about their mean.  Both sides are sums of ~1e5 terms of
 * one sign; FFTW's rounding is O(eps log n): 1e-12 is 100 times that. */
static void check_parseval(size_t n, size_t block)
{
	const double dt = 1e-3;
	double *x = ou_trace(n, 0.95, 1e-12, 7), mean = 0, var = 0, sum = 0;
	mob_psd_opts o = { dt, block, MOB_WINDOW_NONE, 0, 0 };
	size_t np = mob_estimate_psd_points(n, block);
	mob_est_point *p = malloc(np * sizeof *p);

	ck_assert_ptr_nonnull(p);
	for (size_t i = 0; i < n; i++)
		x[i] += 3e-6; /* an offset the mean removal must take out */
	ck_assert_int_eq(mob_estimate_psd(x, n, &o, p), 0);
	for (size_t i = 0; i < n; i++)
		mean += x[i];
	mean /= (double)n;
	for (size_t i = 0; i < n; i++)
		var += (x[i] - mean) * (x[i] - mean);
	var /= (double)n;
	for (size_t b = 0; b < np; b++)
		sum += p[b].val * (double)p[b].n / ((double)n * dt);
	ck_assert_msg(fabs(sum - var) <= 1e-12 * var,
		      "n = %zu: sum P df = %.17g, variance %.17g (rel %g)", n,
		      sum, var, fabs(sum - var) / var);
	free(p);
	free(x);
}

START_TEST(test_parseval)
{
	check_parseval(1 << 16, 64); /* even n: the Nyquist point counts once */
	check_parseval(100001, 37);  /* odd n, a short last block */
}
END_TEST

/* detrend takes out a line exactly: x + ramp detrended is x detrended. */
START_TEST(test_detrend_removes_a_line)
{
	const size_t n = 4096;
	double *x = ou_trace(n, 0.9, 1.0, 11), *y = malloc(n * sizeof *y);
	mob_psd_opts o = { 1e-3, 8, MOB_WINDOW_NONE, 1, 0 };
	size_t np = mob_estimate_psd_points(n, o.block);
	mob_est_point *p = malloc(np * sizeof *p), *q = malloc(np * sizeof *q);

	for (size_t i = 0; i < n; i++)
		y[i] = x[i] + 5 + 0.01 * (double)i;
	ck_assert_int_eq(mob_estimate_psd(x, n, &o, p), 0);
	ck_assert_int_eq(mob_estimate_psd(y, n, &o, q), 0);
	/* the ramp reaches 41 against x ~ 1: the rounding of the fit is
	 * ~41 eps relative to x, 1e-9 leaves a wide margin */
	for (size_t b = 0; b < np; b++)
		ck_assert_msg(fabs(p[b].val - q[b].val) <= 1e-9 * p[b].val,
			      "block %zu: %g with the ramp, %g without", b,
			      q[b].val, p[b].val);
	free(p);
	free(q);
	free(x);
	free(y);
}
END_TEST

/* The relative variance against the double sum it stands for, for lags
 * below and above n/2 (the closed form of Qian et al. covers the first). */
START_TEST(test_msd_relvar_formula)
{
	const size_t n = 60;

	for (size_t m = 1; m < n; m++) {
		double K = (double)(n - m), mm = (double)m, sum = 0, want;

		for (long i = 0; i < (long)(n - m); i++)
			for (long j = 0; j < (long)(n - m); j++) {
				double o = mm - fabs((double)(i - j));

				sum += o > 0 ? o * o : 0;
			}
		want = 2 * sum / (K * K * mm * mm);
		ck_assert_msg(fabs(mob_estimate_msd_relvar(m, n) - want) <=
			      1e-13 * want, "m = %zu: %g, double sum %g", m,
			      mob_estimate_msd_relvar(m, n), want);
		if (m <= n - m)
			ck_assert_double_eq_tol(mob_estimate_msd_relvar(m, n),
				(4 * mm * mm * K + 2 * K + mm - mm * mm * mm) /
				(3 * mm * K * K), 1e-13 * want);
	}
}
END_TEST

/* Brownian motion with exact Gaussian increments, one fresh trace per
 * lag so the points are independent (the MSD at different lags of one
 * trace is strongly correlated, which would void the chi-square). */
START_TEST(test_brownian_msd_within_errors)
{
	const size_t n = 100000;
	const double D = 2e-13, dt = 1e-4;
	size_t lags[40], nl = mob_estimate_msd_lags(1, 2000, 40, lags);
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
	double *x = malloc(n * sizeof *x), chi2 = 0;

	gsl_rng_set(r, 5);
	ck_assert_uint_ge(nl, 30);
	for (size_t j = 0; j < nl; j++) {
		mob_est_point p;
		double exact;

		x[0] = 0;
		for (size_t i = 1; i < n; i++)
			x[i] = x[i - 1] + gsl_ran_gaussian_ziggurat(r, sqrt(2 * D * dt));
		mob_estimate_msd(x, n, dt, &lags[j], 1, &p);
		exact = 2 * D * p.x;
		ck_assert_double_eq_tol(p.x, (double)lags[j] * dt, 1e-15);
		chi2 += pow((p.val - exact) / (exact * p.err / p.val), 2);
	}
	assert_chi2_in_band(chi2, nl, "Brownian msd");
	gsl_rng_free(r);
	free(x);
}
END_TEST

START_TEST(test_msd_lags_distinct)
{
	size_t lags[50], nl = mob_estimate_msd_lags(1, 100, 50, lags);

	ck_assert_uint_eq(lags[0], 1);
	ck_assert_uint_eq(lags[nl - 1], 100);
	for (size_t i = 1; i < nl; i++)
		ck_assert_uint_gt(lags[i], lags[i - 1]);
}
END_TEST

START_TEST(test_grid_dt)
{
	double t[6] = { 0, 1e-3, 2e-3, 3e-3, 5e-3, 6e-3 }, dt;
	size_t bad;

	ck_assert_int_eq(mob_estimate_grid_dt(t, 4, &dt, &bad), 0);
	ck_assert_double_eq_tol(dt, 1e-3, 1e-18);
	ck_assert_int_eq(mob_estimate_grid_dt(t, 6, &dt, &bad), -1);
	ck_assert_uint_eq(bad, 4); /* the row after the gap */
}
END_TEST

/* ---- the trace reader (datafile.h) -------------------------------------- */

/* Cells as tables print them and as people write them: the reader's fast
 * path (up to 19 digits, |exponent| <= 22) and its strtod fallback must
 * both give strtod's double, bit for bit. */
static const char *const fixed_cells[] = {
	"0", "-0", "+1.5", ".5", "5.", "1e22", "1e23", "1e-22", "1e-23",
	"0.1", "0.3", "9007199254740992", "9007199254740993",
	"123456789012345678", "1.7976931348623157e308", "4.9e-324",
	"2.2250738585072014e-308", "0.000000000000000000001234",
	"12345678901234567890123", "3.0799061856433424e-17", "1E5", "-7e+03",
	"0x1p3", "1.0000000000000001e-05", "99.99999", "5.000183693e-08",
};

/* A file of the fixed cells and of random doubles printed with 6, 10, 15
 * and 17 digits in %g, %e and %f, two columns a line (CRLF on some), read
 * as t x, against strtod of the same text. */
START_TEST(test_trace_reader_is_strtod)
{
	enum { RANDOM = 4000 };
	static const char *const fmts[] = { "%.6g", "%.10g", "%.15g", "%.17g",
					    "%.9e", "%.8f" };
	char path[] = "/tmp/test_estimate_trace_XXXXXX";
	size_t nfix = sizeof fixed_cells / sizeof fixed_cells[0];
	size_t total = nfix + RANDOM, n;
	char (*text)[40] = malloc(2 * total * sizeof *text);
	double *t, *x;
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
	mob_error e;

	ck_assert_ptr_nonnull(f);
	for (size_t i = 0; i < 2 * total; i++) {
		if (i < nfix) {
			snprintf(text[i], sizeof text[i], "%s", fixed_cells[i]);
		} else {
			double v = (gsl_rng_uniform(r) - 0.5) *
				   pow(10, gsl_rng_uniform_int(r, 60) - 40.0);

			snprintf(text[i], sizeof text[i],
				 fmts[i % (sizeof fmts / sizeof fmts[0])], v);
		}
	}
	for (size_t i = 0; i < total; i++)
		fprintf(f, "%s\t %s%s", text[2 * i], text[2 * i + 1],
			i % 7 ? "\n" : "\r\n");
	fclose(f);
	gsl_rng_free(r);
	ck_assert_int_eq(mob_datafile_read_trace(path, 1, 2, 2 * total, &t, &x,
						 &n, &e), 0);
	unlink(path);
	ck_assert_uint_eq(n, total);
	for (size_t i = 0; i < total; i++) {
		double want_t = strtod(text[2 * i], NULL);
		double want_x = strtod(text[2 * i + 1], NULL);

		ck_assert_msg(memcmp(&t[i], &want_t, sizeof want_t) == 0,
			      "'%s' read as %a, strtod %a", text[2 * i], t[i], want_t);
		ck_assert_msg(memcmp(&x[i], &want_x, sizeof want_x) == 0,
			      "'%s' read as %a, strtod %a", text[2 * i + 1], x[i],
			      want_x);
	}
	free(t);
	free(x);
	free(text);
}
END_TEST

/* The fast path takes what tables print (10 significant digits of
 * values 1e-12 .. 1e12: exponents -21 .. 2) and gives strtod's double;
 * it leaves to strtod what it cannot do exactly. */
START_TEST(test_fast_number_path)
{
	static const char *const fast[] = { "0.1", "5.000183693e-08", "99.99999",
					    "-7e+03", "1E5", ".5", "5.", "-0",
					    "1e22", "1e-22", "9007199254740992" };
	static const char *const slow[] = { "1e23", "1e-23", "9007199254740993",
					    "0x1p3", "1.0000000000000001e-05",
					    "inf", "nan", "1e", "." };
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);

	for (size_t i = 0; i < sizeof fast / sizeof fast[0]; i++) {
		double v, want = strtod(fast[i], NULL);

		ck_assert_msg(mob_datafile_fast_number(fast[i], fast[i] + strlen(fast[i]),
						       &v) == 0, "'%s' not fast", fast[i]);
		ck_assert_msg(memcmp(&v, &want, sizeof v) == 0, "'%s': %a, strtod %a",
			      fast[i], v, want);
	}
	for (size_t i = 0; i < sizeof slow / sizeof slow[0]; i++) {
		double v;

		ck_assert_msg(mob_datafile_fast_number(slow[i], slow[i] + strlen(slow[i]),
						       &v) == -1, "'%s' taken", slow[i]);
	}
	for (int i = 0; i < 20000; i++) {
		char cell[40];
		double v, want, x = (i & 2 ? -1 : 1) * (1 + 9 * gsl_rng_uniform(r)) *
				    pow(10, gsl_rng_uniform_int(r, 24) - 12.0);

		snprintf(cell, sizeof cell, i & 1 ? "%.10g" : "%.9e", x);
		want = strtod(cell, NULL);
		ck_assert_msg(mob_datafile_fast_number(cell, cell + strlen(cell), &v) == 0,
			      "'%s' not fast", cell);
		ck_assert_msg(memcmp(&v, &want, sizeof v) == 0, "'%s': %a, strtod %a",
			      cell, v, want);
	}
	gsl_rng_free(r);
}
END_TEST

/* What strtod does not take all of stays an error naming the line. */
START_TEST(test_trace_reader_refuses)
{
	static const char *const bad[] = { "1e", "1.2.3", "--1", "e5", ".",
					   "1e5x", "+-1", "abc" };

	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		char path[] = "/tmp/test_estimate_bad_XXXXXX", want[80];
		FILE *f = fdopen(mkstemp(path), "w");
		double *t, *x;
		size_t n;
		mob_error e;

		fprintf(f, "0 1\n1 %s\n", bad[i]);
		fclose(f);
		ck_assert_int_ne(mob_datafile_read_trace(path, 1, 2, 10, &t, &x,
							 &n, &e), 0);
		unlink(path);
		snprintf(want, sizeof want, "line 2: column 2 is not a number: 1 %s",
			 bad[i]);
		ck_assert_msg(strstr(e.msg, want), "'%s': %s", bad[i], e.msg);
	}
}
END_TEST

static Suite *estimate_suite(void)
{
	Suite *s = suite_create("estimate");
	TCase *tc = tcase_create("estimate");

	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, test_ou_psd_within_errors);
	tcase_add_test(tc, test_ou_psd_hann_within_errors);
	tcase_add_test(tc, test_parseval);
	tcase_add_test(tc, test_detrend_removes_a_line);
	tcase_add_test(tc, test_msd_relvar_formula);
	tcase_add_test(tc, test_brownian_msd_within_errors);
	tcase_add_test(tc, test_msd_lags_distinct);
	tcase_add_test(tc, test_grid_dt);
	tcase_add_test(tc, test_trace_reader_is_strtod);
	tcase_add_test(tc, test_trace_reader_refuses);
	tcase_add_test(tc, test_fast_number_path);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(estimate_suite());
}
