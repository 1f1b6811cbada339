/* test_fdt_panels.c - the second FDT route (fdt_panels.h, verify's
 * reference for the unsteady msd) against closed forms:
 * - m = 1: ratio = alpha = 1;
 * - Debye m = 1 - a/(1 + i omega tau): ratio = 1 - a g(t/tau), g(y) = 1 -
 *   (1 - e^{-y})/y, and t ratio' = a (... ) through h(y) of timedomain.h,
 *   over 12 decades of t/tau;
 * - the exact bulk with fluid and particle inertia against Hinch's
 *   closed form (bulk.h, mob_bulk_time_e: good to 1e-11, ~1e-14 at short
 *   and long times) from 1e-3 to 1e6 tau_m;
 * - the VACF's cosine route against Debye's exponential, with a hard
 *   part's constant left out (test_vacf_debye states its tolerance).
 * Tolerance: the route's own err, which must bound the observed error
 * (honest), and 1e-12 relative for m = 1 and Debye (the panels are
 * analytic-integrand Gauss rules, ~1e-15; the asymptotic tail's next term
 * is ~4e-14), 1e-10 for the bulk (the closed form's 1e-11 with margin). */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "bulk.h"
#include "fdt_panels.h"
#include "timedomain.h"
#include "tol.h"
#include "check_run.h"

typedef struct debye {
	double a, tau;
} debye;

static int mob_debye(double w, void *vctx, double complex *m, double *err)
{
	const debye *d = vctx;

	*m = 1 - d->a / (1 + I * w * d->tau);
	*err = 0;
	return GSL_SUCCESS;
}

START_TEST(test_debye)
{
	debye d = { 0.4, 1.0 };
	int bad = 0;

	for (double y = 1e-6; y < 1e6; y *= 10) {
		mob_result ratio, alpha;
		double g, h, want_r, want_a;
		char what[64];

		ck_assert_int_eq(mob_fdt_panels_e(mob_debye, &d, y, &ratio, &alpha),
				 GSL_SUCCESS);
		mob_td_g_and_h(y, &g, &h);
		want_r = 1 - d.a * g;
		want_a = 1 - d.a * h / want_r;	/* alpha = 1 - t Delta'/(1 - Delta) */
		snprintf(what, sizeof what, "debye ratio at t/tau %g", y);
		bad += !tol_check(what, ratio.val, want_r, ratio.err, 1e-12, 0);
		bad += !tol_err_honest(what, ratio.val, want_r, ratio.err);
		snprintf(what, sizeof what, "debye alpha at t/tau %g", y);
		bad += !tol_check(what, alpha.val, want_a, alpha.err, 1e-12, 0);
		bad += !tol_err_honest(what, alpha.val, want_a, alpha.err);
	}
	d.a = 0;	/* m = 1 */
	for (double t = 1e-9; t < 1e9; t *= 1e3) {
		mob_result ratio, alpha;

		ck_assert_int_eq(mob_fdt_panels_e(mob_debye, &d, t, &ratio, &alpha),
				 GSL_SUCCESS);
		bad += !tol_check("unity ratio", ratio.val, 1, ratio.err, 1e-12, 0);
		bad += !tol_check("unity alpha", alpha.val, 1, alpha.err, 1e-12, 0);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

static int mob_bulk(double w, void *vctx, double complex *m, double *err)
{
	const mob_bulk_times *bt = vctx;
	mob_cresult r = mob_bulk_ratio(w, *bt);

	*m = r.val;
	*err = r.err_re;
	return GSL_SUCCESS;
}

START_TEST(test_bulk_closed_form)
{
	mob_params p = mob_params_default();
	mob_bulk_times bt = mob_bulk_times_of(&p);
	int bad = 0;

	for (double s = 1e-3; s < 1e6; s *= 10) {
		double t = s * bt.tau_m;
		mob_bulk_td b;
		mob_result ratio, alpha;
		char what[64];

		ck_assert_int_eq(mob_bulk_time_e(t, bt, &b), GSL_SUCCESS);
		ck_assert_int_eq(mob_fdt_panels_e(mob_bulk, &bt, t, &ratio, &alpha),
				 GSL_SUCCESS);
		snprintf(what, sizeof what, "bulk ratio at t/tau_m %g", s);
		bad += !tol_check(what, ratio.val, b.ratio.val, ratio.err, 1e-10, 0);
		snprintf(what, sizeof what, "bulk alpha at t/tau_m %g", s);
		bad += !tol_check(what, alpha.val, b.rate.val / b.ratio.val,
				  alpha.err, 1e-10, 0);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* The VACF of a Debye mobility m = 1 - b - a/(1 + i omega tau) is
 * phi/D0 = -(a/tau) e^{-t/tau} at t > 0; 1 - b (m_inf) is the delta at 0
 * (b = 0.3: a hard part's constant).  From 1e-6 to 10 tau: 1e-10 of
 * a/tau (the Gauss rules on an analytic integrand are ~1e-15 and the
 * tail's next term ~1e-14, but Re m - m_inf keeps Re m's rounding, ~1e-16
 * where the true G is ~0, and at t << tau the integral is small, ~t/tau:
 * 3.8e-11 observed at 1e-6 tau, 3e-10 estimated), and the route's err
 * honest there. */
typedef struct debye_hard {
	double a, b, tau;
} debye_hard;

static int mob_debye_hard(double w, void *vctx, double complex *m,
			  double *err)
{
	const debye_hard *d = vctx;

	*m = 1 - d->b - d->a / (1 + I * w * d->tau);
	*err = 0;
	return GSL_SUCCESS;
}

START_TEST(test_vacf_debye)
{
	debye_hard d = { 0.4, 0.3, 2.0 };
	int bad = 0;

	for (double y = 1e-6; y <= 20; y *= 10) {	/* to 10 tau */
		double t = y * d.tau, want = -(d.a / d.tau) * exp(-y);
		mob_result phi;
		char what[64];

		ck_assert_int_eq(mob_fdt_panels_vacf_e(mob_debye_hard, &d, t,
						       1 - d.b, &phi),
				 GSL_SUCCESS);
		snprintf(what, sizeof what, "debye vacf at t/tau %g", y);
		bad += !tol_check(what, phi.val, want, phi.err, 0,
				  1e-10 * d.a / d.tau);
		bad += !tol_err_honest(what, phi.val, want, phi.err);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

START_TEST(test_refusals)
{
	debye d = { 0, 1 };
	mob_result r;

	ck_assert_int_eq(mob_fdt_panels_e(mob_debye, &d, 0, &r, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_fdt_panels_e(mob_debye, &d, INFINITY, &r, NULL),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_panels_e(NULL, &d, 1, &r, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_fdt_panels_vacf_e(mob_debye, &d, 0, 1, &r),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_panels_vacf_e(mob_debye, &d, 1, NAN, &r),
			 GSL_EDOM);
}
END_TEST

static Suite *panels_suite(void)
{
	Suite *s = suite_create("fdt_panels");
	TCase *tc = tcase_create("fdt_panels");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_debye);
	tcase_add_test(tc, test_bulk_closed_form);
	tcase_add_test(tc, test_vacf_debye);
	tcase_add_test(tc, test_refusals);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	gsl_set_error_handler_off();
	return mob_check_run(panels_suite());
}
