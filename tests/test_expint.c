/* test_expint.c - F_n(z) = e^z E_n(z) against Arb.
 *
 * Reference: acb_hypgeom_expint(s = n, z) * acb_exp(z), the working
 * precision raised from 128 bits until the relative radius is < 1e-25.
 * Arb cannot hold a signed zero, so a point with Im z = -0 is referred to
 * conj(F_n(conj z)); that Arb takes the upper side on the cut is checked.
 */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include <acb.h>
#include <acb_hypgeom.h>
#include "expint.h"
#include "tol.h"
#include "check_run.h"

/* The brief's accuracy targets, relative error of the complex value. */
#define TOL_INNER 1e-14		/* |arg z| <= 5 pi/6 */
#define TOL_OUTER 1e-13		/* 5 pi/6 < |arg z| <= pi */

/* 2^-84 < 1e-25: the reference is exact to far below double rounding. */
#define REF_BITS 84

/* Worst relative error and worst error/bound ratio seen, for the log. */
struct tally {
	double worst_inner, worst_outer, worst_ratio;
	long points;
};

static void ref_upper(int n, double complex z, double complex *out)
{
	acb_t zz, s, e, res;
	slong prec;

	acb_init(zz);
	acb_init(s);
	acb_init(e);
	acb_init(res);
	acb_set_d_d(zz, creal(z), cimag(z));
	acb_set_si(s, n);
	for (prec = 128;; prec *= 2) {
		acb_hypgeom_expint(res, s, zz, prec);
		acb_exp(e, zz, prec);
		acb_mul(res, res, e, prec);
		if (acb_rel_accuracy_bits(res) >= REF_BITS || prec > 65536)
			break;
	}
	ck_assert_msg(acb_rel_accuracy_bits(res) >= REF_BITS,
		      "Arb reference not converged at n=%d z=%g%+gi", n,
		      creal(z), cimag(z));
	*out = arf_get_d(arb_midref(acb_realref(res)), ARF_RND_NEAR)
	       + I * arf_get_d(arb_midref(acb_imagref(res)), ARF_RND_NEAR);
	acb_clear(zz);
	acb_clear(s);
	acb_clear(e);
	acb_clear(res);
}

static double complex ref_F(int n, double complex z)
{
	double complex w;

	if (signbit(cimag(z))) {
		ref_upper(n, conj(z), &w);
		return conj(w);
	}
	ref_upper(n, z, &w);
	return w;
}

static int is_inner(double complex z)
{
	return fabs(carg(z)) <= 5.0 * M_PI / 6.0 * (1.0 + 1e-12);
}

/* Stricter than tol_err_honest's 4 eps slack: the only allowance is the
 * rounding of the reference to double, half an ulp of the wanted part. */
static int strictly_honest(const char *what, double diff, double err,
			   double want)
{
	if (diff <= err + 0.5 * TOL_EPS * fabs(want))
		return 1;
	fprintf(stderr, "DISHONEST (strict) %s\n  err est %.3g < actual "
		"%.3g\n", what, err, diff);
	return 0;
}

/* Compare one computed result against its reference; 1 when all is well. */
static int check_value(const char *what, int n, double complex z,
		       const mob_cresult *r, double complex want,
		       struct tally *t)
{
	char buf[160];
	double diff = cabs(r->val - want), rel = diff / cabs(want);
	double tol = is_inner(z) ? TOL_INNER : TOL_OUTER;
	double dre = fabs(creal(r->val) - creal(want));
	double dim = fabs(cimag(r->val) - cimag(want));
	int ok = 1;

	snprintf(buf, sizeof buf, "%s n=%d z=%.17g%+.17gi", what, n,
		 creal(z), cimag(z));
	if (!(rel <= tol)) {
		fprintf(stderr, "FAIL %s\n  expected %.17g%+.17gi\n"
			"  obtained %.17g%+.17gi\n  rel diff %.3g (tolerance "
			"%.3g)\n", buf, creal(want), cimag(want),
			creal(r->val), cimag(r->val), rel, tol);
		ok = 0;
	}
	ok &= tol_err_honest(buf, creal(r->val), creal(want), r->err_re);
	ok &= tol_err_honest(buf, cimag(r->val), cimag(want), r->err_im);
	ok &= strictly_honest(buf, dre, r->err_re, creal(want));
	ok &= strictly_honest(buf, dim, r->err_im, cimag(want));
	if (is_inner(z))
		t->worst_inner = fmax(t->worst_inner, rel);
	else
		t->worst_outer = fmax(t->worst_outer, rel);
	t->worst_ratio = fmax(t->worst_ratio, dre / fmax(r->err_re, 1e-300));
	t->worst_ratio = fmax(t->worst_ratio, dim / fmax(r->err_im, 1e-300));
	t->points++;
	return ok;
}

static int check_point(int n, double complex z, struct tally *t)
{
	mob_cresult r;
	int status = mob_expint_scaled_e(n, z, &r);

	if (status != GSL_SUCCESS) {
		fprintf(stderr, "FAIL status %d at n=%d z=%.17g%+.17gi\n",
			status, n, creal(z), cimag(z));
		return 0;
	}
	return check_value("F_n", n, z, &r, ref_F(n, z), t);
}

static void report(const char *what, const struct tally *t)
{
	printf("%-8s %6ld points: max rel err %.2e (|arg|<=5pi/6), "
	       "%.2e (beyond); max err/bound %.2f\n", what, t->points,
	       t->worst_inner, t->worst_outer, t->worst_ratio);
}

/* splitmix64: a fixed-seed generator, so failures are reproducible. */
static double uniform01(uint64_t *s)
{
	uint64_t x = (*s += 0x9e3779b97f4a7c15ULL);

	x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
	x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
	x ^= x >> 31;
	return (x >> 11) * 0x1.0p-53;
}

/* log-uniform |z| in [1e-12, 1e15], uniform arg in (-pi, pi] */
static double complex random_z(uint64_t *s)
{
	double r = pow(10.0, -12.0 + 27.0 * uniform01(s));
	double th = M_PI * (1.0 - 2.0 * uniform01(s));

	return r * cexp(I * th);
}

START_TEST(test_domain)
{
	mob_cresult r, rr[MOB_EXPINT_NMAX + 1];
	double complex nan_z = CMPLX(NAN, 1.0);

	ck_assert_int_eq(mob_expint_scaled_e(0, 1.0, &r), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(-1, 1.0, &r), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(MOB_EXPINT_NMAX + 1, 1.0, &r),
			 GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(1, 0.0, &r), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(1, CMPLX(-0.0, -0.0), &r),
			 GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(3, nan_z, &r), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(3, CMPLX(1.0, NAN), &r),
			 GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_e(3, CMPLX(INFINITY, 0.0), &r),
			 GSL_EDOM);
	ck_assert(isnan(creal(mob_expint_scaled(0, 1.0))));
	ck_assert(isnan(creal(mob_expint_scaled(1, 0.0))));
	ck_assert_int_eq(mob_expint_scaled_range_e(1, 3, 0.0, rr), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_range_e(0, 2, 1.0, rr), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_range_e(2, 13, 1.0, rr), GSL_EDOM);
	ck_assert_int_eq(mob_expint_scaled_range_e(2, 3, nan_z, rr),
			 GSL_EDOM);
}
END_TEST

/* E_n(0) = 1/(n-1) for n >= 2 (A&S 5.1.23), exactly in double. */
START_TEST(test_zero)
{
	mob_cresult r;
	int n;

	for (n = 2; n <= MOB_EXPINT_NMAX; n++) {
		ck_assert_int_eq(mob_expint_scaled_e(n, 0.0, &r), GSL_SUCCESS);
		ck_assert(creal(r.val) == 1.0 / (n - 1));
		ck_assert(cimag(r.val) == 0.0);
		ck_assert_int_eq(mob_expint_scaled_e(n, CMPLX(-0.0, -0.0), &r),
				 GSL_SUCCESS);
		ck_assert(creal(r.val) == 1.0 / (n - 1));
	}
}
END_TEST

/* Arb's E_1(-1 + 0i) must be the upper side, -Ei(1) - i pi, or the cut
 * tests below would compare against the wrong side. */
START_TEST(test_reference_side)
{
	double complex w = ref_F(1, CMPLX(-1.0, 0.0));

	/* 4 eps: the roundings of M_PI, M_E, their quotient and Arb's value */
	ck_assert(tol_check("Im F_1(-1+0i) = -pi/e", cimag(w), -M_PI / M_E,
			    0.0, 4 * TOL_EPS, 0.0));
}
END_TEST

START_TEST(test_random)
{
	/* n = 1..6 densely, the rest more thinly (Arb's time) */
	int n = _i + 1, count = n <= 6 ? 4000 : 1000, k, ok = 1;
	uint64_t seed = 12345u + 1000u * n;
	struct tally t = { 0 };
	char what[32];

	for (k = 0; k < count; k++)
		ok &= check_point(n, random_z(&seed), &t);
	snprintf(what, sizeof what, "random%d", n);
	report(what, &t);
	ck_assert(ok);
}
END_TEST

/* The rays the theory uses, both sides, and the real axis: |z| over the
 * whole range on a log grid, with a few extra points near |z| = 1..100
 * where the regimes meet. */
START_TEST(test_rays)
{
	static const double ray[] = { 0.0, M_PI / 6, M_PI / 2, 5 * M_PI / 6 };
	int n = _i + 1, j, k, s, ok = 1;
	struct tally t = { 0 };
	char what[32];

	for (j = 0; j < 4; j++)
		for (s = -1; s <= 1; s += 2)
			for (k = 0; k <= 270; k++) {
				double r = pow(10.0, -12.0 + 0.1 * k);

				ok &= check_point(n, r * cexp(I * s * ray[j]),
						  &t);
			}
	for (j = 0; j < 4; j++)
		for (k = 0; k < 100; k++) {
			double r = 1.0 + k;

			ok &= check_point(n, r * cexp(I * ray[j]), &t);
		}
	snprintf(what, sizeof what, "rays%d", n);
	report(what, &t);
	ck_assert(ok);
}
END_TEST

/* Both sides of the cut, -x + 0i and -x - 0i, and just off it. */
START_TEST(test_cut)
{
	int n = _i + 1, k, ok = 1;
	struct tally t = { 0 };
	char what[32];

	for (k = 0; k <= 270; k++) {
		double x = pow(10.0, -12.0 + 0.1 * k);

		ok &= check_point(n, CMPLX(-x, 0.0), &t);
		ok &= check_point(n, CMPLX(-x, -0.0), &t);
		ok &= check_point(n, CMPLX(-x, 1e-3 * x), &t);
		ok &= check_point(n, CMPLX(-x, -0.1 * x), &t);
	}
	for (k = 1; k <= 120; k++) {
		ok &= check_point(n, CMPLX(-k, 0.0), &t);
		ok &= check_point(n, CMPLX(-k, -0.0), &t);
		ok &= check_point(n, -k * cexp(I * 0.05), &t);
	}
	snprintf(what, sizeof what, "cut%d", n);
	report(what, &t);
	ck_assert(ok);
}
END_TEST

/* Extreme magnitudes: the scaling must keep F_n finite and accurate. */
START_TEST(test_extremes)
{
	static const double mags[] = { 5e-324, 1e-300, 1e-200, 1e20, 1e100,
				       1e300, 1.7e308 };
	static const double args[] = { 0.0, M_PI / 6, M_PI / 2, 5 * M_PI / 6,
				       M_PI };
	int n = _i + 1, j, k, ok = 1;
	struct tally t = { 0 };
	char what[32];

	for (j = 0; j < 7; j++)
		for (k = 0; k < 5; k++) {
			double complex z = mags[j] * cexp(I * args[k]);

			if (k == 4)	/* exactly on the cut, both sides */
				z = CMPLX(-mags[j], 0.0);
			ok &= check_point(n, z, &t);
			ok &= check_point(n, conj(z), &t);
		}
	snprintf(what, sizeof what, "extreme%d", n);
	report(what, &t);
	ck_assert(ok);
}
END_TEST

/* The range form against Arb, every n of the range, at random points. */
START_TEST(test_range)
{
	mob_cresult r[MOB_EXPINT_NMAX];
	uint64_t seed = 777;
	struct tally t = { 0 };
	int k, n, ok = 1;

	for (k = 0; k < 300; k++) {
		double complex z = random_z(&seed);
		int lo = 1 + k % 4, hi = MOB_EXPINT_NMAX - k % 3;

		ck_assert_int_eq(mob_expint_scaled_range_e(lo, hi, z, r),
				 GSL_SUCCESS);
		for (n = lo; n <= hi; n++)
			ok &= check_value("range", n, z, &r[n - lo],
					  ref_F(n, z), &t);
	}
	/* regime boundaries of the recurrence: m ~ |z| near n */
	for (k = 0; k < 60; k++) {
		double complex z = (0.5 + 0.2 * k)
				   * cexp(I * (k % 7 - 3) * 0.5);

		ck_assert_int_eq(mob_expint_scaled_range_e(1, MOB_EXPINT_NMAX,
							   z, r), GSL_SUCCESS);
		for (n = 1; n <= MOB_EXPINT_NMAX; n++)
			ok &= check_value("range", n, z, &r[n - 1],
					  ref_F(n, z), &t);
	}
	/* both sides of the cut, where the recurrence runs through F ~ 1/z */
	for (k = 0; k < 8; k++) {
		static const double x[] = { 0.5, 3.0, 20.0, 150.0 };
		double complex z = CMPLX(-x[k / 2], k % 2 ? -0.0 : 0.0);

		ck_assert_int_eq(mob_expint_scaled_range_e(1, MOB_EXPINT_NMAX,
							   z, r), GSL_SUCCESS);
		for (n = 1; n <= MOB_EXPINT_NMAX; n++)
			ok &= check_value("range", n, z, &r[n - 1],
					  ref_F(n, z), &t);
	}
	report("range", &t);
	ck_assert(ok);
}
END_TEST

static Suite *expint_suite(void)
{
	Suite *s = suite_create("expint");
	TCase *tc = tcase_create("core");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_domain);
	tcase_add_test(tc, test_zero);
	tcase_add_test(tc, test_reference_side);
	tcase_add_loop_test(tc, test_random, 0, MOB_EXPINT_NMAX);
	tcase_add_loop_test(tc, test_rays, 0, MOB_EXPINT_NMAX);
	tcase_add_loop_test(tc, test_cut, 0, MOB_EXPINT_NMAX);
	tcase_add_loop_test(tc, test_extremes, 0, MOB_EXPINT_NMAX);
	tcase_add_test(tc, test_range);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	int status = mob_check_run(expint_suite());

	flint_cleanup();
	return status;
}
