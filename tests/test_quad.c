/* test_quad.c - the Gauss-Legendre rule of quad.h against Arb.
 *
 * Reference: arb_hypgeom_legendre_p_ui_root (the k-th root of P_n and its
 * weight as balls) at 128 bits, far below double rounding.  What a rule's
 * errors cost an integral of |f| <= 1 is sum_k |dw_k| (plus f' times the
 * nodes' errors), so the nodes are held to 4 ulp each (they lie in
 * [-1, 1]; Newton's root is the recurrence's, good to ~ulp) and the
 * weights to 8 sqrt(n) ulp in sum_k |dw_k| (of a total weight 2; the
 * recurrence rounds like a random walk: observed 1.2 to 1.3 sqrt(n) ulp
 * at n = 24 to 1024).  The extreme
 * weights err relatively by ~ulp n^2 (the root's ulp in x is relative
 * ulp/(1 - x) of 1 - x: 1.6e-11 of w_0 at n = 1024), but absolutely by
 * 1e-16.  GSL's computed tables miss by 3e-11 to 3e-10 in that sum
 * (seen failing on them at n = 80, 136 and 257; 24 and 1024 it stores).
 */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <arb.h>
#include <arb_hypgeom.h>
#include "quad.h"
#include "tol.h"
#include "check_run.h"

#define NODE_TOL (4 * TOL_EPS)
#define WEIGHT_SUM_TOL(n) (8 * sqrt(n) * TOL_EPS)

/* Sizes GSL stores (32, 64) and computes (the rest), up to the largest
 * exact.c takes (1024). */
static const int sizes[] = { 1, 2, 3, 7, 24, 32, 64, 80, 136, 257, 1024 };

START_TEST(test_against_arb)
{
	int n = sizes[_i], ok = 1;
	double *x = malloc(sizeof(double) * n), *w = malloc(sizeof(double) * n);
	double dw = 0;
	arb_t r, wt;

	ck_assert(x && w);
	ck_assert_int_eq(mob_quad_gauss_legendre(n, x, w), 0);
	arb_init(r);
	arb_init(wt);
	for (int k = 0; k < n && ok; k++) {
		char what[64];

		/* Arb's k-th root is the k-th largest: x[n - 1 - k] */
		arb_hypgeom_legendre_p_ui_root(r, wt, n, k, 128);
		snprintf(what, sizeof what, "node %d of n = %d", k, n);
		ok = tol_check(what, x[n - 1 - k],
			       arf_get_d(arb_midref(r), ARF_RND_NEAR), 0, 0,
			       NODE_TOL);
		dw += fabs(w[n - 1 - k] - arf_get_d(arb_midref(wt), ARF_RND_NEAR));
	}
	arb_clear(r);
	arb_clear(wt);
	free(x);
	free(w);
	ck_assert(ok);
	ck_assert_msg(dw <= WEIGHT_SUM_TOL(n), "n = %d: sum |dw| = %.3g > %.3g", n,
		      dw, WEIGHT_SUM_TOL(n));
}
END_TEST

/* The rule of n points integrates x^(2j) exactly for 2j < 2n: each sum
 * of positive terms rounds to a few ulp of its value. */
START_TEST(test_exact_for_polynomials)
{
	enum { N = 40 };
	double x[N], w[N];
	int ok = 1;

	ck_assert_int_eq(mob_quad_gauss_legendre(N, x, w), 0);
	for (int j = 0; j < N && ok; j++) {
		double s = 0;
		char what[48];

		for (int i = 0; i < N; i++)
			s += w[i] * pow(x[i], 2 * j);
		snprintf(what, sizeof what, "int x^%d", 2 * j);
		ok = tol_check(what, s, 2.0 / (2 * j + 1), 0, 8 * N * TOL_EPS, 0);
	}
	ck_assert(ok);
}
END_TEST

START_TEST(test_refuses_sizes)
{
	double x[1], w[1];

	ck_assert_int_ne(mob_quad_gauss_legendre(0, x, w), 0);
	ck_assert_int_ne(mob_quad_gauss_legendre(MOB_QUAD_GL_MAX + 1, x, w), 0);
}
END_TEST

static Suite *quad_suite(void)
{
	Suite *s = suite_create("quad");
	TCase *tc = tcase_create("gauss_legendre");

	tcase_set_timeout(tc, 60);
	tcase_add_loop_test(tc, test_against_arb, 0,
			    sizeof sizes / sizeof sizes[0]);
	tcase_add_test(tc, test_exact_for_polynomials);
	tcase_add_test(tc, test_refuses_sizes);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	int status = mob_check_run(quad_suite());

	flint_cleanup();
	return status;
}
