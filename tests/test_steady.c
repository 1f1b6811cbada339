/* test_steady.c - the steady membrane corrections against Arb.
 *
 * (1) steady.c against the paper's closed forms in Arb (ref_steady.c) on
 *     log grids over 1e-10..1e12, each part to relative 1e-12 with honest
 *     error estimates;
 * (2) the closed forms against the integral representations of steady.h
 *     (real and imaginary integrands separately, acb_calc_integrate), to
 *     check the closed forms and the derivation themselves;
 * (3) exact limits at 0 and INFINITY and continuity next to them;
 * (4) finite results for every argument from 0 through 1e300 to INFINITY.
 */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include <acb.h>
#include <acb_calc.h>
#include "steady.h"
#include "reference.h"
#include "tol.h"
#include "check_run.h"

/* The project's target for both parts of every function. */
#define TOL_TARGET 1e-12
/* Closed forms vs quadrature: the brief's check of the derivation; the
 * quadrature is asked for 2^-50, the references hold 1e-20. */
#define TOL_QUAD 1e-11

enum fn_id { F_PAR_SHEAR, F_PAR_BEND, F_PERP_SHEAR, F_PERP_BEND, F_COUNT };

static const char *fn_name[F_COUNT] = {
	"par shear", "par bending", "perp shear", "perp bending"
};

/* The fast function fn at (x, x (1 + C)); C only matters for par shear. */
static int fast(int fn, double x, double c, mob_cresult *r)
{
	switch (fn) {
	case F_PAR_SHEAR: return mob_steady_par_shear_e(x, x * (1 + c), r);
	case F_PAR_BEND: return mob_steady_par_bending_e(x, r);
	case F_PERP_SHEAR: return mob_steady_perp_shear_e(x, r);
	default: return mob_steady_perp_bending_e(x, r);
	}
}

static int ref(int fn, double x, double c, double complex *v)
{
	switch (fn) {
	case F_PAR_SHEAR: return mob_ref_steady_par_shear(x, x * (1 + c), v);
	case F_PAR_BEND: return mob_ref_steady_par_bending(x, v);
	case F_PERP_SHEAR: return mob_ref_steady_perp_shear(x, v);
	default: return mob_ref_steady_perp_bending(x, v);
	}
}

/* Both parts within tol of want, and their error estimates honest. */
static int check_parts(const char *what, const mob_cresult *r,
		       double complex want, double tol)
{
	char buf[160];
	int ok = 1;

	snprintf(buf, sizeof buf, "%s (real part)", what);
	ok &= tol_check(buf, creal(r->val), creal(want), r->err_re, tol, 0);
	ok &= tol_err_honest(buf, creal(r->val), creal(want), r->err_re);
	snprintf(buf, sizeof buf, "%s (imaginary part)", what);
	ok &= tol_check(buf, cimag(r->val), cimag(want), r->err_im, tol, 0);
	ok &= tol_err_honest(buf, cimag(r->val), cimag(want), r->err_im);
	return ok;
}

/* (1) ---------------------------------------------------------------- */

#define GRID_N 420

static double grid(int i, double lo, double hi, int n)
{
	return lo * pow(hi / lo, (i + 0.37) / n);	/* off the switch points */
}

static int sweep(int fn, double c)
{
	int fails = 0;

	for (int i = 0; i < GRID_N; i++) {
		double x = grid(i, 1e-10, 1e12, GRID_N);
		double complex want;
		mob_cresult r;
		char what[120];

		ck_assert_int_eq(ref(fn, x, c, &want), GSL_SUCCESS);
		ck_assert_int_eq(fast(fn, x, c, &r), GSL_SUCCESS);
		snprintf(what, sizeof what, "%s x=%.17g C=%g", fn_name[fn], x,
			 c);
		fails += !check_parts(what, &r, want, TOL_TARGET);
		/* the estimate must also be useful: below the target */
		fails += !tol_check("err_re small", r.err_re, 0, 0, 0,
				    TOL_TARGET * fabs(creal(want)));
		fails += !tol_check("err_im small", r.err_im, 0, 0, 0,
				    TOL_TARGET * fabs(cimag(want)));
	}
	return fails;
}

START_TEST(test_vs_arb_par_shear)
{
	static const double cs[4] = { 0, 1, 100, 1e4 };

	ck_assert_int_eq(sweep(F_PAR_SHEAR, cs[_i]), 0);
}
END_TEST

START_TEST(test_vs_arb_other)
{
	ck_assert_int_eq(sweep(F_PAR_BEND + _i, 0), 0);
}
END_TEST

/* Around the regime switches of steady.c (0.03, 250 for shear; 0.1, 70
 * for bending), on both sides, and where the error was largest (22). */
START_TEST(test_vs_arb_switches)
{
	static const double at[] = { 0.03, 0.1, 22, 70, 250 };
	int fails = 0;

	for (int fn = 0; fn < F_COUNT; fn++)
		for (unsigned s = 0; s < sizeof at / sizeof *at; s++)
			for (int k = -20; k <= 20; k++) {
				double x = at[s] * (1 + k * 1e-3);
				double complex want;
				mob_cresult r;
				char what[120];

				ck_assert_int_eq(ref(fn, x, 3, &want), 0);
				ck_assert_int_eq(fast(fn, x, 3, &r), 0);
				snprintf(what, sizeof what, "%s x=%.17g",
					 fn_name[fn], x);
				fails += !check_parts(what, &r, want,
						      TOL_TARGET);
			}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* At the ends of every middle-table interval (x = +-1 of the polynomial,
 * where the index can land in either neighbour): steady.c's shear tables
 * split 0.03..250 into 18 intervals of log b, the bending ones 0.1..70
 * into 26. */
START_TEST(test_vs_arb_table_edges)
{
	static const struct { double lo, hi; int n; } tab[2] = {
		{ 0.03, 250, 18 }, { 0.1, 70, 26 }
	};
	int fails = 0;

	for (int fn = 0; fn < F_COUNT; fn++) {
		int bend = fn == F_PAR_BEND || fn == F_PERP_BEND;

		for (int i = 0; i <= tab[bend].n; i++)
			for (int k = -1; k <= 1; k++) {
				double x = tab[bend].lo
					   * pow(tab[bend].hi / tab[bend].lo,
						 (double)i / tab[bend].n)
					   * (1 + k * 1e-12);
				double complex want;
				mob_cresult r;
				char what[120];

				ck_assert_int_eq(ref(fn, x, 1, &want), 0);
				ck_assert_int_eq(fast(fn, x, 1, &r), 0);
				snprintf(what, sizeof what, "%s x=%.17g (edge)",
					 fn_name[fn], x);
				fails += !check_parts(what, &r, want,
						      TOL_TARGET);
			}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* ks = 0: beta_t = INFINITY with beta finite leaves the longitudinal
 * part alone. */
START_TEST(test_vs_arb_fluid_membrane)
{
	int fails = 0;

	for (int i = 0; i < 60; i++) {
		double x = grid(i, 1e-10, 1e12, 60);
		double complex want;
		mob_cresult r;

		ck_assert_int_eq(mob_ref_steady_par_shear(x, INFINITY, &want),
				 GSL_SUCCESS);
		ck_assert_int_eq(mob_steady_par_shear_e(x, INFINITY, &r),
				 GSL_SUCCESS);
		fails += !check_parts("par shear, beta_t = inf", &r, want,
				      TOL_TARGET);
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* (2) ---------------------------------------------------------------- */

/* Real integrands (x = q z0), each of one sign, from steady.h's
 * definitions split into real and imaginary parts:
 *   par shear re: -(3/4) x^2/(bt^2/4 + x^2) - (3/2) x^2 (1-x)^2/(b^2 + 4x^2)
 *             im:  (3/8) bt x/(bt^2/4 + x^2) + (3/4) b x (1-x)^2/(b^2 + 4x^2)
 *   par bend  re: -(3/8) x^8/(B^2 + x^6)    im: (3/8) B x^5/(B^2 + x^6)
 *   perp shear re: -3 x^4/(b^2 + 4x^2)      im: (3/2) b x^3/(b^2 + 4x^2)
 *   perp bend re: -(3/4) x^6 (1+x)^2/(B^2 + x^6)
 *             im:  (3/4) B x^3 (1+x)^2/(B^2 + x^6)
 * all times e^{-2x}; B = bb^3/8. */
typedef struct quad_arg {
	int fn, imag;
	arb_t b, bt;	/* b, beta_t (shear) or B (bending) */
} quad_arg;

static void shear_frac(acb_t res, const acb_t x, const arb_t b, int lin,
		       slong prec)
{
	/* x^2/(b^2 + 4x^2) (lin = 0) or b x/(b^2 + 4x^2) (lin = 1) */
	acb_t d, n;

	acb_init(d);
	acb_init(n);
	acb_sqr(d, x, prec);
	acb_mul_2exp_si(d, d, 2);
	acb_set_arb(n, b);
	acb_sqr(n, n, prec);
	acb_add(d, d, n, prec);
	if (lin) {
		acb_mul_arb(n, x, b, prec);
	} else {
		acb_sqr(n, x, prec);
	}
	acb_div(res, n, d, prec);
	acb_clear(d);
	acb_clear(n);
}

static int integrand(acb_ptr res, const acb_t x, void *param, slong order,
		     slong prec)
{
	quad_arg *q = param;
	acb_t t, u, e;

	if (order > 1)
		flint_abort();	/* only 0 and 1 are asked for */
	acb_init(t);
	acb_init(u);
	acb_init(e);
	switch (q->fn) {
	case F_PAR_SHEAR:
		/* x^2/(bt^2/4 + x^2) = 4 x^2/(bt^2 + 4x^2), likewise the
		 * imaginary one */
		shear_frac(t, x, q->bt, q->imag, prec);
		shear_frac(u, x, q->b, q->imag, prec);
		acb_sub_ui(e, x, 1, prec);
		acb_sqr(e, e, prec);
		acb_mul(u, u, e, prec);
		if (q->imag) {
			acb_mul_si(t, t, 6, prec);	/* 3/2 t + 3/4 u */
			acb_mul_si(u, u, 3, prec);
		} else {
			acb_mul_si(t, t, -12, prec);	/* -3 t - 3/2 u */
			acb_mul_si(u, u, -6, prec);
		}
		acb_add(t, t, u, prec);
		acb_mul_2exp_si(t, t, -2);
		break;
	case F_PERP_SHEAR:
		shear_frac(t, x, q->b, q->imag, prec);
		acb_sqr(u, x, prec);
		if (q->imag) {
			acb_mul(t, t, u, prec);	/* b x^3/(..) */
			acb_mul_si(t, t, 3, prec);
			acb_mul_2exp_si(t, t, -1);
		} else {
			acb_mul(t, t, u, prec);	/* x^4/(..) */
			acb_mul_si(t, t, -3, prec);
		}
		break;
	default: {
		/* bending: x^p w(x)/(B^2 + x^6) */
		acb_t x3;

		acb_init(x3);
		acb_pow_ui(x3, x, 3, prec);
		acb_sqr(e, x3, prec);
		acb_set_arb(u, q->bt);
		acb_sqr(u, u, prec);
		acb_add(e, e, u, prec);	/* B^2 + x^6 */
		if (q->fn == F_PAR_BEND) {
			acb_sqr(t, x, prec);
			acb_mul(t, t, x3, prec);	/* x^5 */
			if (q->imag) {
				acb_mul_arb(t, t, q->bt, prec);
				acb_mul_si(t, t, 3, prec);
			} else {
				acb_mul(t, t, x3, prec);	/* x^8 */
				acb_mul_si(t, t, -3, prec);
			}
			acb_mul_2exp_si(t, t, -3);
		} else {
			acb_add_ui(u, x, 1, prec);
			acb_sqr(u, u, prec);
			acb_mul(t, x3, u, prec);	/* x^3 (1+x)^2 */
			if (q->imag) {
				acb_mul_arb(t, t, q->bt, prec);
				acb_mul_si(t, t, 3, prec);
			} else {
				acb_mul(t, t, x3, prec);
				acb_mul_si(t, t, -3, prec);
			}
			acb_mul_2exp_si(t, t, -2);
		}
		acb_div(t, t, e, prec);
		acb_clear(x3);
		break;
	}
	}
	acb_mul_2exp_si(e, x, 1);
	acb_neg(e, e);
	acb_exp(e, e, prec);
	acb_mul(res, t, e, prec);
	acb_clear(t);
	acb_clear(u);
	acb_clear(e);
	return 0;
}

/* One part of fn at x by quadrature over [0, 60] (the tail is below
 * e^-110 of the part); returns the midpoint. */
static double quad_part(int fn, double x, double c, int imag)
{
	quad_arg q;
	acb_t res, a, b;
	mag_t tol;
	slong prec = 128;
	double v;

	q.fn = fn;
	q.imag = imag;
	arb_init(q.b);
	arb_init(q.bt);
	acb_init(res);
	acb_init(a);
	acb_init(b);
	mag_init(tol);
	arb_set_d(q.b, x);
	if (fn == F_PAR_SHEAR) {
		arb_set_d(q.bt, x * (1 + c));
	} else {
		/* B = bb^3/8 */
		arb_pow_ui(q.bt, q.b, 3, prec);
		arb_mul_2exp_si(q.bt, q.bt, -3);
	}
	acb_zero(a);
	acb_set_ui(b, 60);
	mag_set_ui_2exp_si(tol, 1, -1000);	/* relative goal decides */
	acb_calc_integrate(res, integrand, &q, a, b, 50, tol, NULL, prec);
	v = arf_get_d(arb_midref(acb_realref(res)), ARF_RND_NEAR);
	ck_assert_msg(arb_rel_accuracy_bits(acb_realref(res)) >= 40,
		      "quadrature did not converge for %s x=%g", fn_name[fn],
		      x);
	arb_clear(q.b);
	arb_clear(q.bt);
	acb_clear(res);
	acb_clear(a);
	acb_clear(b);
	mag_clear(tol);
	return v;
}

START_TEST(test_closed_forms_vs_quadrature)
{
	int fn = _i, fails = 0;

	for (int i = 0; i < 20; i++) {
		double x = grid(i, 1e-4, 1e6, 20), c = i % 2 ? 2.5 : 0;
		double complex want;
		char what[120];

		ck_assert_int_eq(ref(fn, x, c, &want), GSL_SUCCESS);
		snprintf(what, sizeof what, "%s x=%g: closed form vs quadrature,"
			 " real part", fn_name[fn], x);
		fails += !tol_check(what, creal(want), quad_part(fn, x, c, 0),
				    0, TOL_QUAD, 0);
		snprintf(what, sizeof what, "%s x=%g: closed form vs quadrature,"
			 " imaginary part", fn_name[fn], x);
		fails += !tol_check(what, cimag(want), quad_part(fn, x, c, 1),
				    0, TOL_QUAD, 0);
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* (3) ---------------------------------------------------------------- */

static const double limit0[F_COUNT] = {
	-15.0 / 32, -3.0 / 32, -3.0 / 16, -15.0 / 16
};

START_TEST(test_exact_limits)
{
	for (int fn = 0; fn < F_COUNT; fn++) {
		mob_cresult r;

		ck_assert_int_eq(fast(fn, 0, 0, &r), GSL_SUCCESS);
		ck_assert(creal(r.val) == limit0[fn] && cimag(r.val) == 0);
		ck_assert_int_eq(fast(fn, INFINITY, 0, &r), GSL_SUCCESS);
		ck_assert(creal(r.val) == 0 && cimag(r.val) == 0);
	}
}
END_TEST

/* The parts of -15/32: -3/8 transverse, -3/32 longitudinal. */
START_TEST(test_par_shear_split_limits)
{
	mob_cresult r;

	ck_assert_int_eq(mob_steady_par_shear_e(0, INFINITY, &r), 0);
	ck_assert(creal(r.val) == -3.0 / 32 && cimag(r.val) == 0);
	ck_assert_int_eq(mob_steady_par_shear_e(INFINITY, 0, &r), 0);
	ck_assert(creal(r.val) == -3.0 / 8 && cimag(r.val) == 0);
}
END_TEST

START_TEST(test_continuity_at_limits)
{
	for (int fn = 0; fn < F_COUNT; fn++) {
		mob_cresult r;

		/* next to 0 the real part is the limit to ~x ln x: exact in
		 * double; the imaginary part is O(x ln x) */
		ck_assert_int_eq(fast(fn, 1e-300, 0, &r), GSL_SUCCESS);
		ck_assert(tol_check("near 0", creal(r.val), limit0[fn],
				    r.err_re, TOL_EPS, 0));
		ck_assert(fabs(cimag(r.val)) <= 1e-290);
		ck_assert(cimag(r.val) >= 0);
		/* near INFINITY |value| <= ~1/x (shear), ~6/x^3 (bending,
		 * which underflows to 0) */
		ck_assert_int_eq(fast(fn, 1e300, 0, &r), GSL_SUCCESS);
		ck_assert(cabs(r.val) <= 1e-299 && cimag(r.val) >= 0);
		if (fn == F_PAR_SHEAR || fn == F_PERP_SHEAR)
			ck_assert(cimag(r.val) > 0);
		ck_assert(creal(r.val) <= 0);
	}
}
END_TEST

/* (4) ---------------------------------------------------------------- */

static int finite_result(const mob_cresult *r)
{
	return isfinite(creal(r->val)) && isfinite(cimag(r->val))
	       && isfinite(r->err_re) && isfinite(r->err_im)
	       && r->err_re >= 0 && r->err_im >= 0;
}

static double wide_arg(int i)
{
	/* 0, 1e-300 .. 1e300 in steps of 10^(1/4) (and beyond), INFINITY */
	if (i == 0)
		return 0;
	if (i == 2402)
		return INFINITY;
	if (i == 2401)
		return 1.7976931348623157e308;
	return pow(10, -300 + (i - 1) * 0.25);
}

START_TEST(test_no_nan_anywhere)
{
	for (int i = 0; i <= 2402; i++) {
		double x = wide_arg(i);

		for (int fn = 0; fn < F_COUNT; fn++) {
			mob_cresult r;

			ck_assert_int_eq(fast(fn, x, 0, &r), GSL_SUCCESS);
			ck_assert_msg(finite_result(&r), "%s x=%g not finite",
				      fn_name[fn], x);
		}
	}
	/* par shear over pairs, including beta_t = inf and beta = inf */
	for (int i = 0; i <= 2402; i += 7)
		for (int j = 0; j <= 2402; j += 11) {
			mob_cresult r;

			ck_assert_int_eq(mob_steady_par_shear_e(wide_arg(i),
								 wide_arg(j),
								 &r),
					 GSL_SUCCESS);
			ck_assert(finite_result(&r));
		}
}
END_TEST

START_TEST(test_domain_errors)
{
	static const double bad[] = { -1, -1e-300, -INFINITY, NAN };
	mob_cresult r;

	for (unsigned i = 0; i < sizeof bad / sizeof *bad; i++) {
		ck_assert_int_eq(mob_steady_par_shear_e(bad[i], 1, &r),
				 GSL_EDOM);
		ck_assert_int_eq(mob_steady_par_shear_e(1, bad[i], &r),
				 GSL_EDOM);
		ck_assert_int_eq(mob_steady_par_bending_e(bad[i], &r),
				 GSL_EDOM);
		ck_assert_int_eq(mob_steady_perp_shear_e(bad[i], &r),
				 GSL_EDOM);
		ck_assert_int_eq(mob_steady_perp_bending_e(bad[i], &r),
				 GSL_EDOM);
	}
}
END_TEST

static Suite *steady_suite(void)
{
	Suite *s = suite_create("steady");
	TCase *arb = tcase_create("vs_arb"), *quad = tcase_create("quadrature"),
	      *lim = tcase_create("limits");

	tcase_set_timeout(arb, 60);
	tcase_set_timeout(quad, 60);
	tcase_add_loop_test(arb, test_vs_arb_par_shear, 0, 4);
	tcase_add_loop_test(arb, test_vs_arb_other, 0, 3);
	tcase_add_test(arb, test_vs_arb_switches);
	tcase_add_test(arb, test_vs_arb_table_edges);
	tcase_add_test(arb, test_vs_arb_fluid_membrane);
	tcase_add_loop_test(quad, test_closed_forms_vs_quadrature, 0, F_COUNT);
	tcase_add_test(lim, test_exact_limits);
	tcase_add_test(lim, test_par_shear_split_limits);
	tcase_add_test(lim, test_continuity_at_limits);
	tcase_add_test(lim, test_no_nan_anywhere);
	tcase_add_test(lim, test_domain_errors);
	suite_add_tcase(s, arb);
	suite_add_tcase(s, quad);
	suite_add_tcase(s, lim);
	return s;
}

int main(void)
{
	return mob_check_run(steady_suite());
}
