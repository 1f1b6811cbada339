/* test_unsteady.c - the inertial membrane corrections (unsteady.c) against
 * the Arb integrals of the paper's forms (ref_unsteady.c), their sigma -> 0
 * limit, the bulk inertial term against acb_exp, and robustness. */
#include <check.h>
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <arb.h>
#include <acb.h>
#include "unsteady.h"
#include "reference.h"
#include "tol.h"
#include "check_run.h"

/* The target: 1e-8 relative per part, relative to |value| for a
 * part below 1e-2 |value| (the same rule unsteady.c aims at). */
#define TOL_TARGET 1e-8
#define TINY_PART 1e-2

enum part { PS, PB, QS, QB };
static const char *const part_name[] = { "par_shear", "par_bending",
					 "perp_shear", "perp_bending" };

static int fast(enum part k, double b, double bt, double sigma,
		mob_cresult *r)
{
	switch (k) {
	case PS: return mob_unsteady_par_shear_e(b, bt, sigma, TOL_TARGET, r);
	case PB: return mob_unsteady_par_bending_e(b, sigma, TOL_TARGET, r);
	case QS: return mob_unsteady_perp_shear_e(b, sigma, TOL_TARGET, r);
	default: return mob_unsteady_perp_bending_e(b, sigma, TOL_TARGET, r);
	}
}

static int ref(enum part k, double b, double bt, double sigma,
	       double complex *v)
{
	switch (k) {
	case PS: return mob_ref_unsteady_par_shear(b, bt, sigma, v);
	case PB: return mob_ref_unsteady_par_bending(b, sigma, v);
	case QS: return mob_ref_unsteady_perp_shear(b, sigma, v);
	default: return mob_ref_unsteady_perp_bending(b, sigma, v);
	}
}

static double g_max_rel;        /* largest relative error seen (report) */

/* fast vs Arb at one point: within TOL_TARGET per part, err honest. */
static int check_point(enum part k, double b, double bt, double sigma)
{
	mob_cresult r;
	double complex v;
	char what[160];
	int st = fast(k, b, bt, sigma, &r), rs = ref(k, b, bt, sigma, &v);
	double floor_abs = TOL_TARGET * TINY_PART * cabs(v);
	double dre = fabs(creal(r.val) - creal(v));
	double dim = fabs(cimag(r.val) - cimag(v));
	int ok = 1;

	snprintf(what, sizeof(what), "%s(beta=%g, beta_t=%g, sigma=%g)",
		 part_name[k], b, bt, sigma);
	if (st != GSL_SUCCESS || rs != GSL_SUCCESS) {
		fprintf(stderr, "FAIL %s: status fast %d, ref %d\n", what, st,
			rs);
		return 0;
	}
	g_max_rel = fmax(g_max_rel,
			 dre / fmax(fabs(creal(v)), TINY_PART * cabs(v)));
	g_max_rel = fmax(g_max_rel,
			 dim / fmax(fabs(cimag(v)), TINY_PART * cabs(v)));
	ok &= tol_check(what, creal(r.val), creal(v), r.err_re, TOL_TARGET,
			floor_abs);
	ok &= tol_check(what, cimag(r.val), cimag(v), r.err_im, TOL_TARGET,
			floor_abs);
	ok &= tol_err_honest(what, creal(r.val), creal(v), r.err_re);
	ok &= tol_err_honest(what, cimag(r.val), cimag(v), r.err_im);
	/* the bound must also be useful: no wider than the target */
	if (r.err_re > TOL_TARGET * fmax(fabs(creal(v)), TINY_PART * cabs(v)) ||
	    r.err_im > TOL_TARGET * fmax(fabs(cimag(v)), TINY_PART * cabs(v))) {
		fprintf(stderr, "FAIL %s: err %.3g %.3g above target\n", what,
			r.err_re, r.err_im);
		ok = 0;
	}
	return ok;
}

/* The paper's red-blood-cell scalings: beta ~ 224 sigma^2, C = 1 so
 * beta_t = 2 beta, beta_b ~ 5 sigma^(2/3); sigma 1e-6 .. 10. */
START_TEST(test_physical_vs_arb)
{
	int ok = 1;
	double ls;

	for (ls = -6; ls <= 1.0001; ls += 0.5) {
		double s = pow(10, ls), b = 224 * s * s, bb = 5 * cbrt(s * s);

		ok &= check_point(PS, b, 2 * b, s);
		ok &= check_point(QS, b, 0, s);
		ok &= check_point(PB, bb, 0, s);
		ok &= check_point(QB, bb, 0, s);
	}
	ck_assert_msg(ok, "physical grid: fast vs Arb");
}
END_TEST

/* Independent sweeps: beta (and beta_b) over 1e-6..1e6 at each sigma,
 * including beta_t = INFINITY (ks = 0) and the hard-wall beta = 0. */
START_TEST(test_independent_vs_arb)
{
	static const double sig[] = { 1e-6, 1e-3, 0.1, 1, 10 };
	static const double grp[] = { 0, 1e-6, 1e-3, 1, 1e3, 1e6 };
	int ok = 1;
	size_t i, j;

	for (i = 0; i < sizeof(sig) / sizeof(sig[0]); i++) {
		for (j = 0; j < sizeof(grp) / sizeof(grp[0]); j++) {
			double s = sig[i], b = grp[j];

			ok &= check_point(PS, b, (j % 2) ? INFINITY : 3 * b, s);
			ok &= check_point(QS, b, 0, s);
			ok &= check_point(PB, b, 0, s);
			ok &= check_point(QB, b, 0, s);
		}
	}
	/* bending at intermediate beta_b where the inertial resonance
	 * 16 s^5 = beta_b^3 sigma^2 sits inside the integrand's bulk */
	ok &= check_point(PB, 0.05, 0, 10);
	ok &= check_point(QB, 0.05, 0, 10);
	ok &= check_point(PB, 0.3, 0, 3);
	ok &= check_point(QB, 0.3, 0, 3);
	fprintf(stderr, "test_unsteady: max relative error vs Arb %.3g\n",
		g_max_rel);
	ck_assert_msg(ok, "independent grid: fast vs Arb");
}
END_TEST

/* sigma -> 0: sigma = 1e-8 within 1e-7 (relative to |value|) of the steady
 * value (sigma = 0, the code's own steady quadrature); the inertial
 * correction is O(sigma) ~ 1e-8 relative, so 1e-7 leaves room for it and
 * catches any O(1) break of continuity.  sigma = 0 itself against the Arb
 * steady integrals and the paper's exact hard-wall limits. */
START_TEST(test_sigma_to_zero)
{
	static const double grp[] = { 0, 1e-6, 0.01, 1, 100, 1e6 };
	static const double wall[] = { -15.0 / 32, -3.0 / 32, -3.0 / 16,
				       -15.0 / 16 };
	int ok = 1, k;
	size_t j;

	for (k = PS; k <= QB; k++) {
		for (j = 0; j < sizeof(grp) / sizeof(grp[0]); j++) {
			mob_cresult r0, r1;
			double b = grp[j], a;
			char what[120];

			ck_assert_int_eq(fast(k, b, 2 * b, 0, &r0), GSL_SUCCESS);
			ck_assert_int_eq(fast(k, b, 2 * b, 1e-8, &r1),
					 GSL_SUCCESS);
			a = cabs(r0.val);
			snprintf(what, sizeof(what), "%s(beta=%g) sigma=1e-8 vs 0",
				 part_name[k], b);
			ok &= tol_check(what, creal(r1.val), creal(r0.val),
					r1.err_re, 0, 1e-7 * a);
			ok &= tol_check(what, cimag(r1.val), cimag(r0.val),
					r1.err_im, 0, 1e-7 * a);
			ok &= check_point(k, b, 2 * b, 0);
		}
		{
			mob_cresult r;

			fast(k, 0, 0, 0, &r);
			/* exact rational limit; the quadrature's own error */
			ok &= tol_check("hard wall", creal(r.val), wall[k],
					r.err_re, TOL_TARGET, 0);
			ok &= tol_err_honest("hard wall", creal(r.val), wall[k],
					     r.err_re);
			ok &= tol_check("hard wall im", cimag(r.val), 0,
					r.err_im, 0, 1e-15);
		}
	}
	ck_assert_msg(ok, "sigma -> 0 continuity");
}
END_TEST

/* mu0^u/mu0 = exp(-x e^{-i pi/4}) - 1 against acb_exp at 256 bits; 1e-14
 * relative (to |value| for a tiny part): a closed form, a few roundings. */
START_TEST(test_bulk)
{
	static const double xs[] = { 1e-8, 1e-3, 0.5, 1, 3, 30, 1e3 };
	int ok = 1;
	size_t i;
	acb_t z, c;

	acb_init(z);
	acb_init(c);
	for (i = 0; i < sizeof(xs) / sizeof(xs[0]); i++) {
		double complex got = mob_unsteady_bulk(xs[i]), want;
		char what[64];

		/* c = x (-1 + i)/sqrt(2) */
		arb_set_ui(acb_realref(z), 2);
		arb_rsqrt(acb_realref(z), acb_realref(z), 256);
		arb_set_d(acb_imagref(z), xs[i]);
		arb_mul(acb_realref(z), acb_realref(z), acb_imagref(z), 256);
		arb_neg(acb_realref(c), acb_realref(z));
		arb_set(acb_imagref(c), acb_realref(z));
		acb_exp(c, c, 256);
		acb_sub_ui(c, c, 1, 256);
		want = CMPLX(arf_get_d(arb_midref(acb_realref(c)), ARF_RND_NEAR),
			     arf_get_d(arb_midref(acb_imagref(c)), ARF_RND_NEAR));
		snprintf(what, sizeof(what), "bulk(%g)", xs[i]);
		ok &= tol_check(what, creal(got), creal(want), 0, 1e-14,
				1e-14 * cabs(want));
		ok &= tol_check(what, cimag(got), cimag(want), 0, 1e-14,
				1e-14 * cabs(want));
	}
	acb_clear(z);
	acb_clear(c);
	ck_assert(mob_unsteady_bulk(0) == 0);
	ck_assert(creal(mob_unsteady_bulk(INFINITY)) == -1);
	ck_assert_msg(ok, "bulk term vs acb_exp");
}
END_TEST

static int finite_result(int st, const mob_cresult *r)
{
	return (st == GSL_SUCCESS || st == GSL_ETOL || st == GSL_EMAXITER ||
		st == GSL_EROUND) &&
	       isfinite(creal(r->val)) && isfinite(cimag(r->val)) &&
	       isfinite(r->err_re) && isfinite(r->err_im);
}

/* No NaN anywhere on the physical-and-beyond box; bad input is EDOM. */
START_TEST(test_no_nan)
{
	static const double sig[] = { 0, 1e-300, 1e-8, 1, 30, 1e3 };
	static const double grp[] = { 0, 1e-300, 1e-6, 1, 1e6, 1e300,
				      INFINITY };
	size_t i, j, l;
	mob_cresult r;
	int ok = 1, st;

	for (i = 0; i < sizeof(sig) / sizeof(sig[0]); i++) {
		for (j = 0; j < sizeof(grp) / sizeof(grp[0]); j++) {
			double s = sig[i], b = grp[j];

			for (l = 0; l < sizeof(grp) / sizeof(grp[0]); l++) {
				st = mob_unsteady_par_shear_e(b, grp[l], s,
							      TOL_TARGET, &r);
				if (!finite_result(st, &r)) {
					fprintf(stderr, "NaN par_shear(%g, %g, %g)"
						" st %d\n", b, grp[l], s, st);
					ok = 0;
				}
			}
			for (l = PB; l <= QB; l++) {
				st = fast(l, b, 0, s, &r);
				if (!finite_result(st, &r)) {
					fprintf(stderr, "NaN %s(%g, %g) st %d\n",
						part_name[l], b, s, st);
					ok = 0;
				}
			}
		}
	}
	ck_assert_msg(ok, "finite results on the extreme grid");
	ck_assert_int_eq(mob_unsteady_perp_shear_e(NAN, 1, 1e-8, &r), GSL_EDOM);
	ck_assert_int_eq(mob_unsteady_par_bending_e(1, -1, 1e-8, &r), GSL_EDOM);
	ck_assert_int_eq(mob_unsteady_par_shear_e(1, -2, 1, 1e-8, &r),
			 GSL_EDOM);
	ck_assert_int_eq(mob_unsteady_perp_bending_e(1, NAN, 1e-8, &r),
			 GSL_EDOM);
	/* INFINITY: no membrane resistance, exactly zero */
	ck_assert_int_eq(mob_unsteady_perp_bending_e(INFINITY, 1, 1e-8, &r),
			 GSL_SUCCESS);
	ck_assert(r.val == 0 && r.err_re == 0);
}
END_TEST

static Suite *unsteady_suite(void)
{
	Suite *s = suite_create("unsteady");
	TCase *tc = tcase_create("core");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_bulk);
	tcase_add_test(tc, test_no_nan);
	tcase_add_test(tc, test_sigma_to_zero);
	tcase_add_test(tc, test_physical_vs_arb);
	tcase_add_test(tc, test_independent_vs_arb);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	int status = mob_check_run(unsteady_suite());

	flint_cleanup();
	return status;
}
