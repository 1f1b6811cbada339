/* test_wall_exact.c - the exact hard-wall mobilities (wall_exact.h)
 * against their Arb twins (the perpendicular series summed in Brenner's
 * own form with a rigorous tail, the parallel system solved in balls),
 * against the known limits (the far-field series, Cox & Brenner's and
 * O'Neill & Stewartson's lubrication asymptotics), the reciprocity of the
 * parallel resistance functions, and the honesty of every err. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"

/* The test grid in z0/R: h = 1 + delta for delta = 1e-4..1e2 (steps of
 * 10^(1/4)), then h = 1e2..1e6 by decades. */
static int grid(double *h, int max)
{
	int n = 0;

	for (int i = -16; i <= 8 && n < max; i++)
		h[n++] = 1 + pow(10, i / 4.0);
	for (int i = 3; i <= 6 && n < max; i++)
		h[n++] = pow(10, i);
	return n;
}

/* Brenner's series, fast against Arb, to 1e-12 over the whole range, and
 * err honest and no looser than 1e-12.  The fast path sums positive terms
 * with a rounding of ~10 ulp each and a bounded tail (observed 2e-15). */
START_TEST(test_perp_against_arb)
{
	double h[40];
	int n = grid(h, 40);

	for (int i = 0; i < n; i++) {
		mob_result lam;
		double ref;

		ck_assert_int_eq(mob_wall_exact_perp_friction_e(h[i], &lam), 0);
		ck_assert_int_eq(mob_ref_wall_perp_friction(h[i], &ref), 0);
		ck_assert(tol_check("brenner lambda", lam.val, ref, lam.err, 1e-12, 0));
		ck_assert(tol_err_honest("brenner lambda", lam.val, ref, lam.err));
		ck_assert(lam.err <= 1e-12 * ref);
	}
}
END_TEST

/* The issue's value: at z0/R = 1.53 the exact perpendicular mobility is
 * 0.324 (three digits as quoted), where first order gives 0.265. */
START_TEST(test_perp_issue_value)
{
	mob_result mu;

	ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PERP, 1.53, &mu), 0);
	ck_assert(tol_check("mu perp at 1.53", mu.val, 0.324, mu.err, 0, 5e-4));
	ck_assert(tol_check("first order at 1.53", 1 - 9.0 / 8 / 1.53, 0.265,
			    0, 0, 5e-4));
}
END_TEST

/* Far field: (mu - (1 - 9/8 e + 1/2 e^3))/e^4 tends to -135/256, with the
 * next term c5 e (c5 = -0.12, measured on the Arb twin between h = 30 and
 * 3e3) and the rounding 1e-16/e^4 (below 1e-6 here): 0.2 e bounds both.
 * The often quoted -57/100 is 0.043 away, beyond that tolerance at every
 * h here: the series with it is a fit, not the expansion. */
START_TEST(test_perp_far_field)
{
	for (double h = 30; h <= 300; h *= 3.1622776601683795) {
		double e = 1 / h, ref, c4;

		ck_assert_int_eq(mob_ref_wall_perp_friction(h, &ref), 0);
		c4 = (1 / ref - (1 - 9.0 / 8 * e + 0.5 * e * e * e)) / pow(e, 4);
		ck_assert(tol_check("perp e^4 coefficient", c4, -135.0 / 256, 0, 0,
				    0.2 * e));
		ck_assert(fabs(c4 + 0.57) > 0.2 * e);
	}
	/* beyond the switch the series is the value, its remainder in err */
	{
		mob_result mu;

		ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PERP, 1e9, &mu), 0);
		ck_assert(mu.val == mob_wall_exact_far_series(MOB_PERP, 1e-9));
		ck_assert(mu.err < 1e-15);
	}
}
END_TEST

/* Near contact (Cox & Brenner 1967): lambda = 1/delta + (1/5) ln(1/delta)
 * + 0.971264 + O(delta ln delta); 2 delta ln(1/delta) bounds the rest
 * (observed 0.08 delta ln(1/delta) at delta = 1e-4). */
START_TEST(test_perp_lubrication)
{
	for (double d = 1e-4; d <= 1.01e-3; d *= 3.1622776601683795) {
		mob_result lam;
		double c;

		ck_assert_int_eq(mob_wall_exact_perp_friction_e(1 + d, &lam), 0);
		c = lam.val - 1 / d - 0.2 * log(1 / d);
		ck_assert(tol_check("perp lubrication constant", c, 0.971264, lam.err,
				    0, 2 * d * log(1 / d)));
	}
}
END_TEST

/* The parallel functions against the Arb solve of the same system at a
 * twice larger truncation (so the comparison covers the truncation as
 * well as the rounding): ft, tr and the mobility to 1e-10 with honest
 * err; tt and fr, whose sums cancel far from the wall, honest. */
START_TEST(test_par_against_arb)
{
	double h[40];
	int n = grid(h, 40);

	for (int i = 0; i < n; i++) {
		mob_wall_resistance r;
		mob_result mu;
		double ft, tt, fr, tr, want_mu;

		ck_assert_int_eq(mob_wall_exact_par_resistance_e(h[i], &r), 0);
		ck_assert_int_eq(mob_ref_wall_par_resistance(h[i], 2 * r.N, &ft, &tt,
							    &fr, &tr), 0);
		ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PAR, h[i], &mu), 0);
		want_mu = tr / (ft * tr - fr * tt);
		ck_assert(tol_check("ft", r.ft.val, ft, r.ft.err, 1e-10, 0));
		ck_assert(tol_check("tr", r.tr.val, tr, r.tr.err, 1e-10, 0));
		ck_assert(tol_check("mu par", mu.val, want_mu, mu.err, 1e-10, 0));
		ck_assert(tol_err_honest("ft", r.ft.val, ft, r.ft.err));
		ck_assert(tol_err_honest("tr", r.tr.val, tr, r.tr.err));
		ck_assert(tol_err_honest("tt", r.tt.val, tt, r.tt.err));
		ck_assert(tol_err_honest("fr", r.fr.val, fr, r.fr.err));
		ck_assert(tol_err_honest("mu par", mu.val, want_mu, mu.err));
		ck_assert(mu.err <= 1e-10 * mu.val);
	}
}
END_TEST

/* Lorentz reciprocity on the Arb twin, which solves the translation and
 * the rotation problems separately: 6 fr = 8 tt.  The balls are exact to
 * 1e-20; the truncation error of either function is e^{-N alpha}-small,
 * below 1e-14 at N alpha = 30. */
START_TEST(test_par_reciprocity)
{
	for (double h = 1.001; h <= 1000; h *= 3) {
		double ft, tt, fr, tr;
		int N = (int)ceil(30 / acosh(h)) + 16;

		ck_assert_int_eq(mob_ref_wall_par_resistance(h, N, &ft, &tt, &fr, &tr), 0);
		ck_assert(tol_check("6 fr = 8 tt", 6 * fr, 8 * tt, 0, 1e-13, 0));
	}
}
END_TEST

/* Far field, Faxen: mu = 1 - 9/16 e + 1/8 e^3 - 45/256 e^4 - 1/16 e^5
 * + O(e^6); the remainder is 0.18 e^6 at h = 10 (measured), 0.5 e^6
 * bounds it.  A wrong coefficient would show at once: the e^5 term alone
 * is 12 times the tolerance at h = 10 and 120 times at h = 100. */
START_TEST(test_par_far_field)
{
	for (double h = 10; h <= 1000; h *= 3.1622776601683795) {
		double e = 1 / h;
		mob_result mu;

		ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PAR, h, &mu), 0);
		ck_assert(tol_check("faxen", mu.val,
				    mob_wall_exact_far_series(MOB_PAR, e), mu.err, 0,
				    0.5 * pow(e, 6) + 4 * TOL_EPS));
	}
}
END_TEST

/* Near contact (O'Neill & Stewartson 1967; Cooley & O'Neill 1969):
 * ft = (8/15) L + 0.9543, tr = (2/5) L + 0.3709, fr = (2/15) L - 0.2573,
 * L = ln(1/delta), each + O(delta L): at delta = 1e-4 the remainder is
 * below delta L (observed 0.2-0.5 delta L), plus the constants' printed
 * half-unit 5e-5. */
START_TEST(test_par_lubrication)
{
	double d = 1e-4, L = log(1 / d), tol = d * L + 5e-5;
	mob_wall_resistance r;

	ck_assert_int_eq(mob_wall_exact_par_resistance_e(1 + d, &r), 0);
	ck_assert(tol_check("ft lubrication", r.ft.val - 8.0 / 15 * L, 0.9543,
			    r.ft.err, 0, tol));
	ck_assert(tol_check("tr lubrication", r.tr.val - 0.4 * L, 0.3709,
			    r.tr.err, 0, tol));
	ck_assert(tol_check("fr lubrication", r.fr.val - 2.0 / 15 * L, -0.2573,
			    r.fr.err, 0, tol));
}
END_TEST

/* The free sphere is more mobile than one held from turning, by the
 * coupling alone: mu (ft - fr tt/tr) = 1, and mu > 1/ft where the coupling
 * (~ (R/z0)^8 far away) is above rounding, h <= 10. */
START_TEST(test_par_free_rotation)
{
	for (double h = 1.0001; h <= 100; h *= 2) {
		mob_wall_resistance r;
		mob_result mu;

		ck_assert_int_eq(mob_wall_exact_par_resistance_e(h, &r), 0);
		ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PAR, h, &mu), 0);
		ck_assert(tol_check("mu (ft - fr tt/tr)",
				    mu.val * (r.ft.val - r.fr.val * r.tt.val / r.tr.val),
				    1, 0, 8 * TOL_EPS, 0));
		if (h <= 10)
			ck_assert(mu.val > 1 / r.ft.val);
	}
}
END_TEST

/* Outside 1.0001 <= z0/R the functions refuse. */
START_TEST(test_domain)
{
	mob_result mu;

	ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PERP, 1, &mu), GSL_EDOM);
	ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PAR, 1.00001, &mu), GSL_EDOM);
	ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PAR, NAN, &mu), GSL_EDOM);
}
END_TEST

static Suite *wall_exact_suite(void)
{
	Suite *s = suite_create("wall_exact");
	TCase *tc = tcase_create("core");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_perp_against_arb);
	tcase_add_test(tc, test_perp_issue_value);
	tcase_add_test(tc, test_perp_far_field);
	tcase_add_test(tc, test_perp_lubrication);
	tcase_add_test(tc, test_par_against_arb);
	tcase_add_test(tc, test_par_reciprocity);
	tcase_add_test(tc, test_par_far_field);
	tcase_add_test(tc, test_par_lubrication);
	tcase_add_test(tc, test_par_free_rotation);
	tcase_add_test(tc, test_domain);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(wall_exact_suite());
}
