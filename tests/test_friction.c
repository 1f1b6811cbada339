/* test_friction.c - gamma/gamma0 = mu0/mu against an independent route
 * (the Arb references of the mobility, inverted here), and the identities
 * a friction coefficient must satisfy: the hard-wall value at every
 * frequency for a hard wall, 1 where the membrane cannot follow (omega ->
 * inf), passivity (Re gamma > 0) and the sign of Im gamma fixed by the
 * e^{+i omega t} convention (Im mu > 0, so Im gamma < 0). */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "friction.h"
#include "reference.h"
#include "tol.h"
#include "check_run.h"

/* 1/(1 + R/z0 (shear + bending)) from the Arb references. */
static double complex reference_friction(const mob_params *p, mob_dir dir,
					 double omega)
{
	double complex s, b;
	double beta = mob_beta(p, omega), beta_t = mob_beta_t(p, omega);
	double beta_b = mob_beta_b(p, omega);

	if (dir == MOB_PAR) {
		ck_assert_int_eq(mob_ref_steady_par_shear(beta, beta_t, &s), 0);
		ck_assert_int_eq(mob_ref_steady_par_bending(beta_b, &b), 0);
	} else {
		ck_assert_int_eq(mob_ref_steady_perp_shear(beta, &s), 0);
		ck_assert_int_eq(mob_ref_steady_perp_bending(beta_b, &b), 0);
	}
	return 1 / (1 + mob_ratio(p) * (s + b));
}

/* Over 16 decades of frequency, both directions, the paper's set and a
 * vesicle: the fast path agrees with the reference within its own err
 * (honest), and err is no looser than 1e-12 relative (useful).  The
 * reference is exact to double rounding; the fast parts carry ~1e-14. */
START_TEST(test_friction_against_reference)
{
	mob_params sets[2] = { mob_params_default(), mob_params_default() };

	sets[1].ks = 0;
	sets[1].ka = 0.24;
	sets[1].kb = 20 * MOB_KB * 300;
	for (int k = 0; k < 2; k++)
		for (int d = 0; d < 2; d++)
			for (double f = 1e-4; f <= 1e12; f *= 10) {
				double omega = 2 * M_PI * f;
				double complex want = reference_friction(&sets[k], d, omega);
				mob_friction fr;

				ck_assert_int_eq(mob_friction_at(&sets[k], d, omega,
								 MOB_STEADY, &fr), 0);
				ck_assert(tol_err_honest("friction re", creal(fr.gamma.val),
							 creal(want), fr.gamma.err_re));
				ck_assert(tol_err_honest("friction im", cimag(fr.gamma.val),
							 cimag(want), fr.gamma.err_im));
				ck_assert(fr.gamma.err_re <= 1e-12 * cabs(want));
			}
}
END_TEST

START_TEST(test_friction_hard_wall_and_limits)
{
	mob_params p = mob_params_default();
	mob_friction fr;

	/* hard wall: gamma = 1/(1 - 9/8 R/z0) (perp) at every frequency */
	p.ks = p.ka = p.kb = INFINITY;
	for (double f = 1e-3; f <= 1e9; f *= 100) {
		ck_assert_int_eq(mob_friction_at(&p, MOB_PERP, 2 * M_PI * f,
						 MOB_STEADY, &fr), 0);
		ck_assert(tol_check("wall perp", creal(fr.gamma.val),
				    1 / (1 - 9.0 / 8 * mob_ratio(&p)), 0,
				    1e-14, 0));
		ck_assert(fabs(cimag(fr.gamma.val)) <= 1e-14);
	}
	/* an elastic membrane cannot follow at high frequency: gamma -> 1
	 * like the bending part, (omega)^(-1/3) */
	p = mob_params_default();
	ck_assert_int_eq(mob_friction_at(&p, MOB_PAR, 2 * M_PI * 1e15,
					 MOB_STEADY, &fr), 0);
	ck_assert(fabs(creal(fr.gamma.val) - 1) < 1e-3);
	/* zero frequency: the hard-wall value */
	ck_assert_int_eq(mob_friction_at(&p, MOB_PAR, 2 * M_PI * 1e-9,
					 MOB_STEADY, &fr), 0);
	ck_assert(tol_check("omega -> 0", creal(fr.gamma.val), fr.wall, 0,
			    1e-6, 0));
	ck_assert(tol_check("wall par", fr.wall,
			    1 / (1 - 9.0 / 16 * mob_ratio(&p)), 0, 1e-15, 0));
}
END_TEST

/* Passivity and the sign of the dissipative part (steady model; the
 * paper's bulk term exp(-R lambda sqrt(i)) - 1 of the unsteady model is
 * not passive above R lambda/sqrt 2 = pi/2: Re mu < 0 near 100 MHz for
 * the rbc set, which the exact Stokes admittance of issue 11 removes). */
START_TEST(test_friction_passive)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++)
		for (double f = 1e-2; f <= 1e12; f *= 10) {
			mob_friction fr;

			ck_assert_int_eq(mob_friction_at(&p, d, 2 * M_PI * f,
							 MOB_STEADY, &fr), 0);
			ck_assert(creal(fr.gamma.val) > 0);
			ck_assert(cimag(fr.gamma.val) < 0);
		}
}
END_TEST

/* Where first order fails (z0 <= 9R/8 perp) the friction is refused. */
START_TEST(test_friction_refused_below_first_order)
{
	mob_params p = mob_params_default();
	mob_friction fr;

	p.z0 = 1.1 * p.R;
	ck_assert(mob_wall_mobility(&p, MOB_PERP) < 0);
	ck_assert_int_eq(mob_friction_at(&p, MOB_PERP, 1, MOB_STEADY, &fr),
			 GSL_EDOM);
	ck_assert_int_eq(mob_friction_at(&p, MOB_PAR, 1, MOB_STEADY, &fr), 0);
}
END_TEST

static Suite *friction_suite(void)
{
	Suite *s = suite_create("friction");
	TCase *tc = tcase_create("friction");

	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, test_friction_against_reference);
	tcase_add_test(tc, test_friction_hard_wall_and_limits);
	tcase_add_test(tc, test_friction_passive);
	tcase_add_test(tc, test_friction_refused_below_first_order);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(friction_suite());
}
