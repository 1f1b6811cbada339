/* test_closed.c - the closed-form route (closed.h, through expint.c)
 * against the Arb references: its error estimates are honest everywhere,
 * and it is accurate where its forms do not cancel. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "closed.h"
#include "reference.h"
#include "tol.h"
#include "check_run.h"

typedef int (*closed_fn)(double, mob_cresult *);
typedef int (*ref_fn)(double, double complex *);

/* par shear with C = 1 (beta_t = 2 beta), to fit the one-argument form */
static int closed_par_shear(double b, mob_cresult *r)
{
	return mob_closed_par_shear_e(b, 2 * b, r);
}

static int ref_par_shear(double b, double complex *v)
{
	return mob_ref_steady_par_shear(b, 2 * b, v);
}

static const struct part {
	const char *name;
	closed_fn closed;
	ref_fn ref;
	double lo, hi; /* where the form keeps 1e-12 (see below) */
} parts[] = {
	/* shear: F_n on the imaginary axis; only the real part (~1/b of
	 * |F|) loses digits above ~1e5, to ~6e-12 at 3e6 (measured) */
	{ "par shear", closed_par_shear, ref_par_shear, 1e-10, 1e5 },
	{ "perp shear", mob_closed_perp_shear_e, mob_ref_steady_perp_shear, 1e-10, 1e5 },
	/* bending: the partial fractions cancel like bb^-2 below and the
	 * real part (~bb^-3 of the sum) above */
	{ "par bending", mob_closed_par_bending_e, mob_ref_steady_par_bending, 0.5, 30 },
	{ "perp bending", mob_closed_perp_bending_e, mob_ref_steady_perp_bending, 0.5, 30 },
};

START_TEST(test_closed_vs_arb)
{
	const struct part *p = &parts[_i];
	int bad = 0;

	for (double x = 1e-8; x < 1e10; x *= 1.2589254117941673) {
		mob_cresult c;
		double complex v;
		char what[96];

		ck_assert_int_eq(p->closed(x, &c), GSL_SUCCESS);
		ck_assert_int_eq(p->ref(x, &v), GSL_SUCCESS);
		snprintf(what, sizeof what, "%s re at %g", p->name, x);
		bad += !tol_err_honest(what, creal(c.val), creal(v), c.err_re);
		snprintf(what, sizeof what, "%s im at %g", p->name, x);
		bad += !tol_err_honest(what, cimag(c.val), cimag(v), c.err_im);
		if (x >= p->lo && x <= p->hi) {
			/* 1e-12: 1e2 times the expint's own 1e-14 */
			bad += !tol_check(what, cimag(c.val), cimag(v), c.err_im, 1e-12, 0);
			snprintf(what, sizeof what, "%s re at %g", p->name, x);
			bad += !tol_check(what, creal(c.val), creal(v), c.err_re, 1e-12, 0);
		}
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

START_TEST(test_closed_limits)
{
	mob_cresult r;

	mob_closed_perp_shear_e(0, &r);
	ck_assert(r.val == -3.0 / 16);
	mob_closed_par_shear_e(0, 0, &r);
	ck_assert(tol_check("par shear 0", creal(r.val), -15.0 / 32, 0, 2 * TOL_EPS, 0));
	mob_closed_par_bending_e(0, &r);
	ck_assert(r.val == -3.0 / 32);
	mob_closed_perp_bending_e(INFINITY, &r);
	ck_assert(r.val == 0);
	mob_closed_par_shear_e(INFINITY, INFINITY, &r);
	ck_assert(r.val == 0);
	ck_assert_int_eq(mob_closed_perp_bending_e(-1, &r), GSL_EDOM);
}
END_TEST

static Suite *closed_suite(void)
{
	Suite *s = suite_create("closed");
	TCase *tc = tcase_create("closed");

	tcase_set_timeout(tc, 120);
	tcase_add_loop_test(tc, test_closed_vs_arb, 0, 4);
	tcase_add_test(tc, test_closed_limits);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(closed_suite());
}
