/* test_exact.c - the exact finite-size solver (exact.h) against the
 * exact hard wall (Brenner perp, O'Neill par: wall_exact.h, itself
 * checked against Arb), the invisible membrane, the far field (first
 * order and order 3, parts.h and order.h), and membrane limits. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "model.h"
#include "order.h"
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"

static const mob_exact_kernels WALL = { 0, 0, 0, 1, 1, 1 };
static const mob_exact_kernels INVISIBLE = { INFINITY, INFINITY, INFINITY,
					     1, 1, 1 };

/* The hard wall at z0/R from 1.05 to 20: the solver equals Brenner and
 * O'Neill to 1e-8 relative (wall_exact.c is good to 1e-12 and 1e-10),
 * its err is honest and itself below 1e-8. */
START_TEST(test_wall)
{
	static const double h[] = { 1.05, 1.1, 1.2, 1.54, 2, 5, 20 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof h / sizeof h[0]; i++) {
			mob_cresult r;
			mob_result w;
			char what[64];

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, h[i], &w), 0);
			ck_assert_int_eq(mob_exact_mobility_e(dir, h[i], &WALL, &r), 0);
			snprintf(what, sizeof what, "%s wall h=%g",
				 dir ? "perp" : "par", h[i]);
			ck_assert(tol_check(what, 1 + creal(r.val), w.val, r.err_re,
					    1e-8, 0));
			ck_assert(tol_err_honest(what, 1 + creal(r.val), w.val,
						 r.err_re + w.err));
			ck_assert(r.err_re < 1e-8 * w.val);
			ck_assert(fabs(cimag(r.val)) <= 1e-15);
		}
}
END_TEST

/* Below the reach, a clear refusal. */
START_TEST(test_refuses_near_contact)
{
	mob_cresult r;
	mob_exact_geom *g;

	ck_assert_int_eq(mob_exact_mobility_e(MOB_PERP, 1.04, &WALL, &r), GSL_EDOM);
	ck_assert_int_eq(mob_exact_geom_new(1.01, MOB_PAR, 10, &g), GSL_EDOM);
}
END_TEST

/* ks = ka = kb = 0: every kernel is 0, the Galerkin system is the free
 * sphere's, Delta mu = 0 to rounding. */
START_TEST(test_invisible)
{
	static const double h[] = { 1.05, 1.54, 100 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 3; i++) {
			mob_cresult r;

			ck_assert_int_eq(mob_exact_mobility_e(dir, h[i], &INVISIBLE, &r), 0);
			ck_assert(cabs(r.val) <= 1e-12);
		}
}
END_TEST

/* Far from the wall the exact mobility is the Rotne-Prager-Blake series:
 * (mu - 1 - c1 eps)/eps^3 = 1/8 par, 1/2 perp, and what order 3 leaves is
 * Faxen's -45/256 eps^4 (par) and -135/256 eps^4 (perp, Brenner's sum:
 * wall_exact.h).  The tolerances are the next term, O(eps) relative, plus
 * the solver's rounding (1e-15) over eps^3 or eps^4. */
START_TEST(test_far_field_wall)
{
	static const double c3[2] = { 1.0 / 8, 1.0 / 2 };
	static const double c4[2] = { -45.0 / 256, -135.0 / 256 };

	for (int dir = 0; dir < 2; dir++) {
		double h = 100, e = 1 / h;
		mob_cresult r;
		double mu, o3;

		ck_assert_int_eq(mob_exact_mobility_e(dir, h, &WALL, &r), 0);
		mu = 1 + creal(r.val);
		o3 = mob_order_wall_mobility(dir, e, 3);
		ck_assert(tol_check("eps^3 coefficient",
				    (mu - 1 - mob_wall_coefficient(dir) * e) / (e * e * e),
				    c3[dir], 0, 0, 2 * e));
		ck_assert(tol_check("eps^4 coefficient", (mu - o3) / (e * e * e * e),
				    c4[dir], 0, 0, 2 * e + 1e-6));
	}
}
END_TEST

/* The rbc membrane far away (z0 = 100 R, 1e3 R) at frequencies through
 * its features: the exact correction differs from first order by O(eps^3)
 * and from order 3 by O(eps^4) (bounded by the wall's coefficients, 1/2
 * and 135/256, since each kernel lies between the wall and nothing). */
START_TEST(test_far_field_membrane)
{
	static const double hs[] = { 100, 1000 };
	static const double f[] = { 1, 1e3, 1e5, 1e7 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 2; i++)
			for (size_t j = 0; j < 4; j++) {
				mob_params p = mob_params_default();
				mob_mobility m1, m3;
				mob_groups g;
				mob_exact_kernels k;
				mob_cresult r;
				double e = 1 / hs[i], w = 2 * M_PI * f[j];

				p.z0 = hs[i] * p.R;
				mob_groups_at(&p, w, 0, &g);
				mob_exact_kernels_of(&g, &k);
				ck_assert_int_eq(mob_exact_mobility_e(dir, hs[i], &k, &r), 0);
				ck_assert_int_eq(mob_model_mobility(&p, dir, w, MOB_STEADY, &m1), 0);
				ck_assert_int_eq(mob_model_mobility(&p, dir, w,
					mob_model_with_order(MOB_STEADY, 3), &m3), 0);
				ck_assert(cabs(r.val - m1.total.val) <= 0.6 * e * e * e);
				ck_assert(cabs(r.val - m3.total.val) <= 0.6 * e * e * e * e
					  + 1e-14);
			}
}
END_TEST

static Suite *exact_suite(void)
{
	Suite *s = suite_create("exact");
	TCase *tc = tcase_create("exact");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_wall);
	tcase_add_test(tc, test_refuses_near_contact);
	tcase_add_test(tc, test_invisible);
	tcase_add_test(tc, test_far_field_wall);
	tcase_add_test(tc, test_far_field_membrane);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(exact_suite());
}
