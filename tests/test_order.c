/* test_order.c - the (R/z0)^3 and (R/z0)^5 terms of order.h: exact
 * hard-wall limits (Rotne-Prager-Blake), the exact wall of wall_exact.h at
 * large z0 (which orders are right, and the size of the omitted eps^4
 * term), the closed forms through F_n = e^z E_n, and the time domain
 * against the frequency domain (FDT) and against its own derivative. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "closed.h"
#include "expint.h"
#include "fdt.h"
#include "model.h"
#include "order.h"
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"

static mob_params wall_set(double z0_over_R)
{
	mob_params p = mob_params_default();

	p.ks = p.ka = p.kb = INFINITY;
	p.z0 = z0_over_R * p.R;
	return p;
}

static double steady_total(const mob_params *p, mob_dir dir, double omega,
			   int order)
{
	mob_mobility m;

	ck_assert_int_eq(mob_model_mobility(p, dir, omega,
					    mob_model_with_order(MOB_STEADY, order),
					    &m), GSL_SUCCESS);
	return creal(m.total.val);
}

/* The hard wall to each order: par 1 - 9/16 e + 1/8 e^3 - 1/16 e^5, perp
 * 1 - 9/8 e + 1/2 e^3 - 1/8 e^5 (Rotne-Prager-Blake self-mobility). */
static double rpb(mob_dir dir, double e, int order)
{
	double c1 = dir == MOB_PAR ? -9.0 / 16 : -9.0 / 8;
	double c3 = dir == MOB_PAR ? 1.0 / 8 : 1.0 / 2;
	double c5 = dir == MOB_PAR ? -1.0 / 16 : -1.0 / 8;

	return c1 * e + (order >= 3 ? c3 * e * e * e : 0) +
	       (order >= 5 ? c5 * e * e * e * e * e : 0);
}

START_TEST(test_wall_limits)
{
	static const int orders[] = { 1, 3, 5 };
	mob_params w = wall_set(1.53), rbc = mob_params_default();
	double e = mob_ratio(&w);
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (int k = 0; k < 3; k++) {
			mob_dir dir = (mob_dir)d;
			int o = orders[k];
			char what[64];

			/* moduli inf: the moments are exact, a few roundings */
			snprintf(what, sizeof what, "wall dir %d order %d", d, o);
			bad += !tol_check(what, steady_total(&w, dir, 1, o),
					  rpb(dir, e, o), 0, 8 * TOL_EPS, 0);
			bad += !tol_check(what, mob_order_wall_mobility(dir, e, o),
					  1 + rpb(dir, e, o), 0, 4 * TOL_EPS, 0);
			/* the rbc membrane at omega = 1e-40 rad/s: through the
			 * quadrature; it departs from the wall by ~beta_b ~
			 * 4e-15 (first order's perp bending weight is 1 at
			 * x = 0; the new terms' weights ~x^2: ~beta_b^3) */
			snprintf(what, sizeof what, "rbc dir %d order %d", d, o);
			bad += !tol_check(what, steady_total(&rbc, dir, 1e-40, o),
					  rpb(dir, e, o), 0, 1e-12, 0);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* Against the exact hard wall (Brenner perp, O'Neill par) at large z0,
 * eps = R/z0 = 0.01, 0.005:
 * - order 1 errs by the eps^3 term (1/8 par, 1/2 perp);
 * - orders 3 and 5 by the eps^4 term of a second reflection, which they
 *   leave out: -45/256 par (Faxen's series), -135/256 perp (three times
 *   par's; measured here from Brenner's series: -0.52732 at eps = 0.005);
 *   tolerance 3 %: the next term is O(eps) of it (< 1 % here), and
 *   wall_exact's 1e-12 is < 1e-3 of the eps^4 difference (> 6e-10);
 * - with that term taken off, order 5 is right to eps^5 (its eps^5 is
 *   the exact one, Rotne-Prager-Blake's -1/16, -1/8): the rest over eps^5
 *   is O(eps), below 0.01 here, where order 3 leaves -1/16 and -1/8. */
START_TEST(test_against_exact_wall)
{
	static const double h[] = { 100, 200 };
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (int i = 0; i < 2; i++) {
			mob_dir dir = (mob_dir)d;
			mob_params w = wall_set(h[i]);
			double e = 1 / h[i], e3 = e * e * e, e4 = e3 * e, e5 = e4 * e;
			double c4 = d == MOB_PAR ? -45.0 / 256 : -135.0 / 256;
			double r5;
			mob_result ex;
			char what[64];

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, h[i], &ex),
					 GSL_SUCCESS);
			snprintf(what, sizeof what, "eps^3 of dir %d at %g", d, h[i]);
			bad += !tol_check(what,
					  (ex.val - 1 - steady_total(&w, dir, 1, 1)) / e3,
					  d == MOB_PAR ? 1.0 / 8 : 1.0 / 2, 0, 0.03, 0);
			for (int o = 3; o <= 5; o += 2) {
				snprintf(what, sizeof what,
					 "eps^4 of dir %d order %d at %g", d, o, h[i]);
				bad += !tol_check(what,
						  (ex.val - 1 - steady_total(&w, dir, 1, o)) / e4,
						  c4, 0, 0.03, 0);
			}
			r5 = ex.val - 1 - steady_total(&w, dir, 1, 5) - c4 * e4;
			snprintf(what, sizeof what, "eps^5 of dir %d order 5 at %g",
				 d, h[i]);
			bad += !tol_check(what, r5 / e5, 0, 0, 0, 0.01);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

static mob_groups groups(double ratio, double beta, double beta_b)
{
	mob_groups g = { ratio, 1, 1, 1, beta, beta, beta_b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };

	return g;
}

/* The eps^3 terms by their closed forms:
 *   perp shear:  (1/2) int x^3 e^{-2x} 2x/(2x + i b) = (3/4) F_5(i b);
 *   par bending: (1/4) int x^3 e^{-2x} kB = -(15 i/(4 bb^3)) S_6,
 * S_m = sum_k w_k F_{m+1}(w_k) over w_k = bb e^{i theta_k} (closed.h).
 * Tolerance 1e-12: F_n is good to 1e-14 and the quadrature to ~1e-14;
 * the bending sum cancels like bb^-2, kept small on [1, 30] (at 0.5
 * it loses 1.5e-12). */
START_TEST(test_closed_forms)
{
	static const double theta[3] = { -M_PI / 2, M_PI / 6, 5 * M_PI / 6 };
	double e = 0.1;
	int bad = 0;

	for (double b = 1e-3; b < 1e3; b *= 3.1) {
		mob_groups g = groups(e, b, 1);
		mob_cresult r, f;
		char what[64];

		ck_assert_int_eq(mob_order_steady_e(MOB_PERP, "shear", &g, 3, &r),
				 GSL_SUCCESS);
		ck_assert_int_eq(mob_expint_scaled_e(5, I * b, &f), GSL_SUCCESS);
		snprintf(what, sizeof what, "perp shear re at %g", b);
		bad += !tol_check(what, creal(r.val) / (e * e),
				  0.75 * creal(f.val), r.err_re, 1e-12, 0);
		bad += !tol_err_honest(what, creal(r.val) / (e * e),
				       0.75 * creal(f.val),
				       r.err_re / (e * e) + f.err_re);
		snprintf(what, sizeof what, "perp shear im at %g", b);
		bad += !tol_check(what, cimag(r.val) / (e * e),
				  0.75 * cimag(f.val), r.err_im, 1e-12, 0);
	}
	for (double bb = 1; bb < 30; bb *= 1.7) {
		mob_groups g = groups(e, 1, bb);
		mob_cresult r, f;
		double complex s6 = 0;
		char what[64];

		for (int k = 0; k < 3; k++) {
			double complex w = bb * cexp(I * theta[k]);

			ck_assert_int_eq(mob_expint_scaled_e(7, w, &f), GSL_SUCCESS);
			s6 += w * f.val;
		}
		s6 *= -15 * I / (4 * bb * bb * bb);
		ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "bending", &g, 3, &r),
				 GSL_SUCCESS);
		snprintf(what, sizeof what, "par bending re at %g", bb);
		bad += !tol_check(what, creal(r.val) / (e * e), creal(s6),
				  r.err_re, 1e-12, 0);
		snprintf(what, sizeof what, "par bending im at %g", bb);
		bad += !tol_check(what, cimag(r.val) / (e * e), cimag(s6),
				  r.err_im, 1e-12, 0);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

typedef struct fdt_ctx {
	const mob_params *p;
	mob_dir dir;
	int order;
} fdt_ctx;

/* mu/mu0 of the steady model at the order. */
static int steady_mu(double omega, void *vctx, double complex *m,
		     double *err)
{
	const fdt_ctx *c = vctx;
	mob_mobility mob;
	int st = mob_model_mobility(c->p, c->dir, omega,
				    mob_model_with_order(MOB_STEADY, c->order),
				    &mob);

	*m = mob_model_mobility_ratio(&mob, err);
	return st;
}

/* The time domain of the new terms against the frequency domain: the FDT
 * of the steady order-3 and order-5 mobility gives 1 - Delta(t) of
 * mob_model_delta_order.  Tolerance 1e-7: the FDT is asked for 1e-9,
 * both sides' errors are honest and far below. */
START_TEST(test_fdt_consistency)
{
	mob_params p = mob_params_default();
	int bad = 0;

	p.z0 = 1.2 * p.R;	/* eps = 0.83: the new terms are large */
	for (int d = 0; d < 2; d++)
		for (int o = 3; o <= 5; o += 2)
			for (double t = 1e-7; t < 1e-2; t *= 10) {
				fdt_ctx c = { &p, (mob_dir)d, o };
				mob_result ratio, alpha, delta, tdp;
				char what[64];

				ck_assert_int_eq(mob_fdt_msd_e(steady_mu, &c, t, 1e-9,
							       &ratio, &alpha),
						 GSL_SUCCESS);
				ck_assert_int_eq(mob_model_delta_order(&p, (mob_dir)d, t,
								       MOB_BEND_EXACT, o,
								       &delta, &tdp),
						 GSL_SUCCESS);
				snprintf(what, sizeof what, "dir %d order %d t %g", d, o, t);
				bad += !tol_check(what, 1 - delta.val, ratio.val,
						  delta.err, 1e-7, 0);
				bad += !tol_check(what, 1 - tdp.val / (1 - delta.val),
						  alpha.val, tdp.err, 1e-7, 0);
			}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* (Delta + t Delta') of the terms beyond first order at time t. */
static double slope_sum(const mob_params *p, mob_dir dir, double t, int o)
{
	mob_result d1, q1, d, q;

	mob_model_delta_order(p, dir, t, MOB_BEND_EXACT, 1, &d1, &q1);
	mob_model_delta_order(p, dir, t, MOB_BEND_EXACT, o, &d, &q);
	return (d.val - d1.val) + (q.val - q1.val);
}

/* The VACF of the new terms is -D0 d^2(t Delta)/dt^2 = -(D0/t) d(Delta + t
 * Delta')/d ln t, by central differences of step 1e-3 in ln t (error
 * ~1e-7 of the value; tolerance 1e-5), and Delta -> the wall's extra
 * terms at t >> T (t = 1e3 s, t/T ~ 1e8: g = 1 - O(T/t)). */
START_TEST(test_vacf_and_long_times)
{
	mob_params p = mob_params_default();
	double D0 = mob_D0(&p), e = mob_ratio(&p), hs = 1e-3;
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (int o = 3; o <= 5; o += 2) {
			mob_dir dir = (mob_dir)d;
			mob_result d1, q1, dd, q;
			char what[64];

			for (double t = 1e-7; t < 1e-2; t *= 10) {
				mob_vacf v1, v;
				double fd = -(D0 / t) *
					    (slope_sum(&p, dir, t * exp(hs), o) -
					     slope_sum(&p, dir, t * exp(-hs), o)) /
					    (2 * hs);

				ck_assert_int_eq(mob_model_vacf_order(&p, dir, t,
								      MOB_BEND_EXACT, 1, &v1),
						 GSL_SUCCESS);
				ck_assert_int_eq(mob_model_vacf_order(&p, dir, t,
								      MOB_BEND_EXACT, o, &v),
						 GSL_SUCCESS);
				snprintf(what, sizeof what, "vacf dir %d order %d t %g",
					 d, o, t);
				bad += !tol_check(what, v.phi.val - v1.phi.val, fd, 0,
						  1e-5, 0);
			}
			mob_model_delta_order(&p, dir, 1e3, MOB_BEND_EXACT, 1, &d1, &q1);
			mob_model_delta_order(&p, dir, 1e3, MOB_BEND_EXACT, o, &dd, &q);
			snprintf(what, sizeof what, "long time dir %d order %d", d, o);
			bad += !tol_check(what, dd.val - d1.val,
					  -mob_order_wall_extra(dir, e, o), 0, 1e-6, 0);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

START_TEST(test_refusals)
{
	mob_groups g = groups(0.5, 1, 1);
	mob_params p = mob_params_default();
	mob_mobility m;
	mob_msd msd;
	mob_cresult r;

	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "shear", &g, 2, &r), GSL_EDOM);
	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "tension", &g, 3, &r), GSL_EDOM);
	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "tension", &g, 1, &r),
			 GSL_SUCCESS);
	ck_assert(r.val == 0);
	/* the terms have bending's normal kernel alone: with tension (its
	 * group 1/T_t nonzero) they are refused, by the model too */
	g.inv_T_t = 1;
	ck_assert_int_eq(mob_order_steady_e(MOB_PERP, "bending", &g, 3, &r), GSL_EDOM);
	p.tension = 1e-6;
	ck_assert_int_eq(mob_model_mobility(&p, MOB_PERP, 1e3,
					    mob_model_with_order(MOB_STEADY, 3), &m),
			 GSL_EDOM);
	p.tension = 0;
	/* no unsteady terms: refused, not first order in disguise */
	ck_assert_int_eq(mob_model_mobility(&p, MOB_PERP, 1e3,
					    mob_model_with_order(MOB_UNSTEADY, 3), &m),
			 GSL_EDOM);
	ck_assert_int_eq(mob_model_msd(&p, MOB_PERP, 1e-4, MOB_BEND_EXACT,
				       mob_model_with_order(MOB_UNSTEADY, 3), &msd),
			 GSL_EDOM);
	/* order 1 is today's model bit for bit */
	ck_assert_int_eq(mob_model_with_order(MOB_UNSTEADY_PAPER, 1),
			 MOB_UNSTEADY_PAPER);
	ck_assert_int_eq(mob_model_order(mob_model_with_order(MOB_UNSTEADY_PAPER, 5)), 5);
}
END_TEST

static Suite *order_suite(void)
{
	Suite *s = suite_create("order");
	TCase *tc = tcase_create("order");

	tcase_set_timeout(tc, 300);
	tcase_add_test(tc, test_wall_limits);
	tcase_add_test(tc, test_against_exact_wall);
	tcase_add_test(tc, test_closed_forms);
	tcase_add_test(tc, test_fdt_consistency);
	tcase_add_test(tc, test_vacf_and_long_times);
	tcase_add_test(tc, test_refusals);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(order_suite());
}
