/* test_exact_unsteady.c - the exact solver with fluid inertia
 * (exact_unsteady.h): the free sphere against Stokes' admittance
 * (bulk.h), the single layer's Bessel ratios against GSL's, and the
 * steady limit against exact.h's blocks. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include "bulk.h"
#include "exact_unsteady.h"
#include "tol.h"
#include "check_run.h"

/* Complex comparison, relative to |want|. */
static int ctol(const char *what, double complex got, double complex want,
		double tol)
{
	double a = cabs(want) * tol;

	return tol_check(what, creal(got), creal(want), 0, 0, a) &
	       tol_check(what, cimag(got), cimag(want), 0, 0, a);
}

/* The free sphere at degree 1 is Stokes' oscillating sphere: mu/mu0 =
 * 1/(1 + alpha + i omega tau_m) of bulk.h, the particle's mass included.
 * In units R = eta = omega = 1, rho = lambda^2: tau_f = lambda^2, tau_m =
 * lambda^2 (1 + 2 rhop/rho)/9.  The blocks are a few rational operations
 * on ratios good to rounding, so 1e-12 holds with margin (observed
 * ~1e-15) from lambda = 1e-3 to 30. */
START_TEST(test_free_sphere_is_stokes)
{
	static const double lam[] = { 1e-3, 0.1, 1, 3.7, 10, 30 };
	static const double rp[] = { 0, 1, 2.5 };

	for (size_t i = 0; i < sizeof lam / sizeof lam[0]; i++)
		for (size_t j = 0; j < sizeof rp / sizeof rp[0]; j++) {
			double l2 = lam[i] * lam[i];
			mob_bulk_times bt = { l2, l2 * (1 + 2 * rp[j]) / 9 };
			mob_cresult want = mob_bulk_ratio(1, bt);
			double complex mu;
			char what[64];

			ck_assert_int_eq(mob_exact_unsteady_free_mobility(
				mob_exact_unsteady_alpha(lam[i]), rp[j], &mu), 0);
			snprintf(what, sizeof what, "free lambda=%g rhop/rho=%g",
				 lam[i], rp[j]);
			ck_assert(ctol(what, mu, want.val, 1e-12));
		}
}
END_TEST

/* The exact.h steady blocks of degree l. */
static void steady_block(int l, mob_exact_unsteady_block *b)
{
	double L1 = l * (l + 1.0), den = (2 * l - 1.0) * (2 * l + 1) * (2 * l + 3);

	b->rr = 2 * L1 / den;
	b->rg = 3 * sqrt(L1) / den;
	b->gg = (2 * L1 + 3) / den;
	b->tt = 1 / (2 * l + 1.0);
}

/* alpha = 0 gives exact.h's blocks to rounding, and alpha = 1e-7 sqrt(i)
 * stays next to them (no 0/0 as alpha -> 0): by O(alpha) at l = 1, where
 * the Basset term enters through bt_1 = 1/(1 + alpha), by O(alpha^2) =
 * 1e-14 from l = 2 on. */
START_TEST(test_steady_limit)
{
	enum { L = 60 };
	mob_exact_unsteady_block b0[L], b1[L], s;
	double complex rot;

	ck_assert_int_eq(mob_exact_unsteady_blocks(0, L, b0, &rot), 0);
	ck_assert(rot == 0);
	ck_assert_int_eq(mob_exact_unsteady_blocks(
		mob_exact_unsteady_alpha(1e-7), L, b1, NULL), 0);
	for (int l = 1; l <= L; l++) {
		char what[32];

		steady_block(l, &s);
		snprintf(what, sizeof what, "steady l=%d", l);
		ck_assert(ctol(what, b0[l - 1].rr, s.rr, 4 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].rg, s.rg, 8 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].gg, s.gg, 4 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].tt, s.tt, 2 * TOL_EPS));
		ck_assert(ctol(what, b1[l - 1].gg, s.gg, l == 1 ? 4e-7 : 1e-13));
		ck_assert(ctol(what, b1[l - 1].tt, s.tt, l == 1 ? 4e-7 : 1e-13));
	}
}
END_TEST

/* For real alpha the ratios at_l = i_{l+1}/(alpha i_l) and bt_l =
 * k_{l-1}/(alpha k_l) are GSL's scaled spherical Bessel functions (good
 * to ~1e-14 relative); the toroidal entry 1/S = 1/((2l+1) + alpha^2 (at
 * + bt)) checks both recurrences (real alpha >= 0 is inside the domain). */
START_TEST(test_ratios_against_gsl)
{
	static const double al[] = { 0.3, 2, 11 };

	for (size_t i = 0; i < sizeof al / sizeof al[0]; i++) {
		enum { L = 30 };
		mob_exact_unsteady_block b[L];
		double a = al[i];

		ck_assert_int_eq(mob_exact_unsteady_blocks(a, L, b, NULL), 0);
		for (int l = 1; l <= L; l++) {
			double at = gsl_sf_bessel_il_scaled(l + 1, a) /
				    (a * gsl_sf_bessel_il_scaled(l, a));
			double bt = gsl_sf_bessel_kl_scaled(l - 1, a) /
				    (a * gsl_sf_bessel_kl_scaled(l, a));
			char what[48];

			snprintf(what, sizeof what, "tt alpha=%g l=%d", a, l);
			ck_assert(ctol(what, b[l - 1].tt,
				       1 / ((2 * l + 1) + a * a * (at + bt)), 1e-13));
		}
	}
}
END_TEST

/* Outside the domain: a clear refusal. */
START_TEST(test_refuses)
{
	mob_exact_unsteady_block b[2];

	ck_assert_int_eq(mob_exact_unsteady_blocks(-1, 2, b, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_blocks(1, 0, b, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_blocks(NAN, 2, b, NULL), GSL_EDOM);
}
END_TEST

static Suite *suite(void)
{
	Suite *s = suite_create("exact_unsteady");
	TCase *tc = tcase_create("exact_unsteady");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_free_sphere_is_stokes);
	tcase_add_test(tc, test_steady_limit);
	tcase_add_test(tc, test_ratios_against_gsl);
	tcase_add_test(tc, test_refuses);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(suite());
}
