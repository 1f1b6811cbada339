/* test_model.c - the theory summed per parameter set: every extreme of
 * DESIGN.md §3 without NaN, the exact hard-wall limits, the paper's
 * numbers, and physical identities (equipartition of the PSD, MSD(T_D) =
 * R^2) that check the assembly independently of the parts' own tests. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "derived.h"
#include "model.h"
#include "params.h"
#include "tol.h"
#include "check_run.h"

static mob_params with(double ks, double ka, double kb)
{
	mob_params p = mob_params_default();

	p.ks = ks;
	p.ka = ka;
	p.kb = kb;
	return p;
}

/* The extremes of DESIGN.md §3. */
static mob_params extreme(int i)
{
	switch (i) {
	case 0: return with(0, 0.24, 2e-19);              /* fluid membrane */
	case 1: return with(5e-6, INFINITY, 2e-19);       /* incompressible */
	case 2: return with(5e-6, 5e-4, 0);               /* no bending */
	case 3: return with(5e-6, 5e-4, INFINITY);        /* rigid bending */
	case 4: return with(INFINITY, INFINITY, INFINITY);/* hard wall */
	case 5: return with(5e-6, 0, 2e-19);              /* C = 0 */
	case 6: return with(0, 0, 0);                     /* no membrane */
	default: return mob_params_default();
	}
}
#define N_EXTREMES 8

START_TEST(test_params_checks)
{
	mob_params p = mob_params_default();
	mob_param_id bad;

	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_SUCCESS);
	p.z0 = 90e-9;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_Z0);
	p = mob_params_default();
	p.eta = 0;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_ETA);
	p = mob_params_default();
	p.T = -1;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_T);
	p = mob_params_default();
	p.ks = -1e-6;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_KS);
	p = mob_params_default();
	p.kb = NAN;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_KB);
	for (int i = 0; i < N_EXTREMES; i++) {
		p = extreme(i);
		ck_assert_int_eq(mob_params_check(&p, &bad), GSL_SUCCESS);
	}
}
END_TEST

/* The validity notes: R/z0 > 2/3, and exactly where the first-order
 * perpendicular mobility 1 + c R/z0 (c of mob_wall_coefficient) stops
 * being positive, z0 <= 9R/8. */
START_TEST(test_params_notes)
{
	mob_params p = mob_params_default();
	double c = mob_wall_coefficient(MOB_PERP);

	ck_assert_uint_eq(mob_params_notes(&p), 0);
	p.z0 = 1.49 * p.R;
	ck_assert_uint_eq(mob_params_notes(&p), MOB_NOTE_BEYOND_VALIDATED);
	p.z0 = 1.51 * p.R;
	ck_assert_uint_eq(mob_params_notes(&p), 0);
	for (double z = 1.0; z < 1.3; z += 1.0 / 512) {
		int perp;

		p.z0 = z * p.R;
		perp = 1 + c * mob_ratio(&p) <= 0;
		ck_assert_int_eq(!!(mob_params_notes(&p) & MOB_NOTE_PERP_NOT_POSITIVE),
				 perp);
		ck_assert(mob_params_notes(&p) & MOB_NOTE_BEYOND_VALIDATED);
	}
	p.z0 = 9.0 / 8 * p.R;
	ck_assert(mob_params_notes(&p) & MOB_NOTE_PERP_NOT_POSITIVE);
}
END_TEST

START_TEST(test_groups_limits)
{
	mob_params p = with(0, 0.24, 0);

	ck_assert(isinf(mob_beta_t(&p, 1)));
	ck_assert(isfinite(mob_beta(&p, 1)) && mob_beta(&p, 1) > 0);
	ck_assert(isinf(mob_beta_b(&p, 1)));
	p = with(INFINITY, INFINITY, INFINITY);
	ck_assert(mob_beta(&p, 1) == 0 && mob_beta_t(&p, 1) == 0 &&
		  mob_beta_b(&p, 1) == 0);
	ck_assert(mob_T_s(&p) == 0 && mob_T_b(&p) == 0);
	ck_assert(mob_beta(&p, 0) == 0);
	p = mob_params_default();
	/* tau_s ~ 37 us and tau_b ~ 22 us (the paper's text, 2 digits) */
	ck_assert(fabs(mob_tau_s(&p) - 37e-6) < 0.5e-6);
	ck_assert(fabs(mob_tau_b(&p) - 22e-6) < 0.6e-6);
}
END_TEST

/* Every extreme, both directions, 24 decades of frequency: finite. */
START_TEST(test_mobility_extremes_finite)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double f = 1e-12; f < 1e13; f *= 10) {
				mob_mobility m;
				int s = mob_model_mobility(&p, (mob_dir)d,
							   2 * M_PI * f,
							   MOB_STEADY, &m);

				ck_assert_msg(s == GSL_SUCCESS,
					      "extreme %d dir %d f %g: %s", i,
					      d, f, gsl_strerror(s));
				ck_assert_msg(isfinite(creal(m.total.val)) &&
						      isfinite(cimag(m.total.val)),
					      "extreme %d dir %d f %g not finite",
					      i, d, f);
			}
		}
	}
}
END_TEST

/* All moduli infinite: exactly the hard wall at every frequency; no
 * moduli: exactly no correction. */
START_TEST(test_mobility_wall_exact)
{
	mob_params wall = extreme(4), none = extreme(6);

	for (int d = 0; d < 2; d++) {
		double want = mob_wall_coefficient((mob_dir)d) * mob_ratio(&wall);

		for (double f = 1e-6; f < 1e12; f *= 10) {
			mob_mobility m;

			ck_assert_int_eq(mob_model_mobility(&wall, (mob_dir)d,
							    2 * M_PI * f,
							    MOB_STEADY, &m), 0);
			ck_assert(tol_check("wall re", creal(m.total.val), want,
					    0, 4 * TOL_EPS, 0));
			ck_assert(cimag(m.total.val) == 0);
			ck_assert_int_eq(mob_model_mobility(&none, (mob_dir)d,
							    2 * M_PI * f,
							    MOB_STEADY, &m), 0);
			ck_assert(m.total.val == 0);
		}
	}
}
END_TEST

/* Low frequency -> hard wall, high frequency -> bulk (default set). */
START_TEST(test_mobility_frequency_limits)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		double want = mob_wall_coefficient((mob_dir)d) * mob_ratio(&p);
		mob_mobility lo, hi;

		mob_model_mobility(&p, (mob_dir)d, 2 * M_PI * 1e-15, MOB_STEADY, &lo);
		mob_model_mobility(&p, (mob_dir)d, 2 * M_PI * 1e12, MOB_STEADY, &hi);
		/* the approach is linear in beta_b ~ omega^(1/3) (0.35 beta_b
		 * relative for perp): 6e-7 at 1e-15 Hz */
		ck_assert(tol_check("low f", creal(lo.total.val), want, 0, 1e-5, 0));
		ck_assert(cabs(hi.total.val) < 1e-5);
	}
}
END_TEST

/* Delta(t) finite for every extreme over 18 decades; the wall gives the
 * exact constant and alpha = 1. */
START_TEST(test_time_extremes)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double t = 1e-12; t < 1e7; t *= 10) {
				mob_msd m;
				int s = mob_model_msd(&p, (mob_dir)d, t,
						      MOB_BEND_EXACT, MOB_STEADY,
						      &m);

				ck_assert_msg(s == 0 && isfinite(m.delta.val) &&
						      isfinite(m.alpha.val),
					      "extreme %d dir %d t %g", i, d, t);
				if (i == 4) {
					double want = -mob_wall_coefficient((mob_dir)d) *
						      mob_ratio(&p);

					ck_assert(tol_check("wall delta", m.delta.val,
							    want, m.delta.err,
							    4 * TOL_EPS, 0));
					ck_assert(fabs(m.alpha.val - 1) < 1e-15);
				}
			}
		}
	}
}
END_TEST

/* VACF, PSD and the unsteady mobility of every extreme: finite. */
START_TEST(test_other_extremes_finite)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double x = 1e-9; x < 1e7; x *= 100) {
				mob_vacf v;
				mob_psd s;
				mob_mobility m;
				mob_dir dir = (mob_dir)d;

				ck_assert_int_eq(mob_model_vacf(&p, dir, x, MOB_BEND_EXACT, &v), 0);
				ck_assert_int_eq(mob_model_vacf(&p, dir, x, MOB_BEND_FIT, &v), 0);
				ck_assert_msg(isfinite(v.phi.val) && isfinite(v.scaled),
					      "vacf extreme %d dir %d t %g", i, d, x);
				ck_assert_int_eq(mob_model_psd(&p, dir, 1 / x, p.K, MOB_STEADY, &s), 0);
				ck_assert_msg(isfinite(s.psd.val) && s.psd.val > 0,
					      "psd extreme %d dir %d f %g", i, d, 1 / x);
				ck_assert_int_eq(mob_model_mobility(&p, dir, 1 / x, MOB_UNSTEADY, &m), 0);
				ck_assert_msg(isfinite(creal(m.total.val)) && isfinite(cimag(m.total.val)),
					      "unsteady extreme %d dir %d omega %g", i, d, 1 / x);
			}
		}
	}
}
END_TEST

/* Long times: the hard-wall diffusion D0 (1 - 9/16 R/z0), D0 (1 - 9/8 R/z0)
 * (the paper's statement); the slowest part approaches like t^(-1/3). */
START_TEST(test_long_time_wall)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		double wall = 1 + mob_wall_coefficient((mob_dir)d) * mob_ratio(&p);
		mob_msd a, b;

		mob_model_msd(&p, (mob_dir)d, 1e2, MOB_BEND_EXACT, MOB_STEADY, &a);
		mob_model_msd(&p, (mob_dir)d, 1e8, MOB_BEND_EXACT, MOB_STEADY, &b);
		ck_assert(fabs(b.msd / b.msd_bulk - wall) <
			  fabs(a.msd / a.msd_bulk - wall));
		/* the bending part approaches like (T_b/t)^(1/3) ~ 1e-4 at
		 * 1e8 s, with an O(1) coefficient */
		ck_assert(tol_check("D(1e8 s)/D0", b.msd / b.msd_bulk, wall, 0,
				    1e-3, 0));
		/* short times: bulk */
		mob_model_msd(&p, (mob_dir)d, 1e-10, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert(fabs(a.msd / a.msd_bulk - 1) < 1e-3);
	}
}
END_TEST

/* The paper's numbers: minimum local exponent 0.92 (par) and 0.87 (perp);
 * with exact bending 0.9225 and 0.8714 (DESIGN.md §3, 4 digits). */
START_TEST(test_paper_minalpha)
{
	mob_params p = mob_params_default();
	mob_minalpha par, perp, par_fit, perp_fit;

	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PAR, MOB_BEND_EXACT,
					      MOB_STEADY, &par), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PERP, MOB_BEND_EXACT,
					      MOB_STEADY, &perp), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PAR, MOB_BEND_FIT,
					      MOB_STEADY, &par_fit), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PERP, MOB_BEND_FIT,
					      MOB_STEADY, &perp_fit), 0);
	ck_assert_msg(fabs(par.alpha.val - 0.9225) < 5e-5, "par %.6f", par.alpha.val);
	ck_assert_msg(fabs(perp.alpha.val - 0.8714) < 5e-5, "perp %.6f", perp.alpha.val);
	ck_assert_msg(fabs(par_fit.alpha.val - 0.92) < 5e-3, "par fit %.6f", par_fit.alpha.val);
	ck_assert_msg(fabs(perp_fit.alpha.val - 0.87) < 5e-3, "perp fit %.6f", perp_fit.alpha.val);
	/* the minimum is a minimum: alpha is larger a factor 2 either side */
	for (int d = 0; d < 2; d++) {
		const mob_minalpha *m = d ? &perp : &par;
		mob_msd a, b;

		mob_model_msd(&p, (mob_dir)d, m->t / 2, MOB_BEND_EXACT, MOB_STEADY, &a);
		mob_model_msd(&p, (mob_dir)d, m->t * 2, MOB_BEND_EXACT, MOB_STEADY, &b);
		ck_assert(a.alpha.val > m->alpha.val && b.alpha.val > m->alpha.val);
	}
	/* the subdiffusive regime lasts to ~10 ms (par) and beyond (perp) */
	{
		mob_msd a;

		mob_model_msd(&p, MOB_PAR, 1e-3, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert_msg(a.alpha.val < 0.99, "par alpha(1 ms) %.4f", a.alpha.val);
		mob_model_msd(&p, MOB_PERP, 1e-2, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert_msg(a.alpha.val < 0.99, "perp alpha(10 ms) %.4f", a.alpha.val);
	}
}
END_TEST

/* T_D solves MSD(T_D) = R^2 and exceeds the bulk time. */
START_TEST(test_td)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		mob_td_result r;
		mob_msd m;

		ck_assert_int_eq(mob_derived_td(&p, (mob_dir)d, MOB_BEND_EXACT,
						MOB_STEADY, &r), 0);
		ck_assert(tol_check("td_bulk", r.td_bulk,
				    p.R * p.R / (2 * mob_D0(&p)), 0, 4 * TOL_EPS, 0));
		ck_assert(r.ratio > 1);
		mob_model_msd(&p, (mob_dir)d, r.td.val, MOB_BEND_EXACT, MOB_STEADY, &m);
		ck_assert(tol_check("MSD(T_D)", m.msd, p.R * p.R, m.err, 1e-10, 0));
	}
}
END_TEST

/* Equipartition: (1/pi) int_0^inf S(omega) domega = kB T/K for any
 * mobility, an identity that checks the PSD assembly independently. */
typedef struct psd_ctx {
	mob_params p;
	mob_dir dir;
	int which; /* 0 membrane, 1 bulk, 2 wall */
} psd_ctx;

static double psd_integrand(double u, void *v)
{
	psd_ctx *c = v;
	double omega = exp(u);
	mob_psd s;

	mob_model_psd(&c->p, c->dir, omega, c->p.K, MOB_STEADY, &s);
	return omega * (c->which == 0 ? s.psd.val
			: c->which == 1 ? s.psd_bulk : s.psd_wall) / M_PI;
}

START_TEST(test_psd_equipartition)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
	psd_ctx c = { mob_params_default(), MOB_PAR, 0 };
	gsl_function f = { psd_integrand, &c };
	double want = MOB_KB * c.p.T / c.p.K;

	for (int d = 0; d < 2; d++) {
		for (int which = 0; which < 3; which++) {
			double val, err;

			c.dir = (mob_dir)d;
			c.which = which;
			gsl_integration_qag(&f, log(1e-6), log(1e14), 0, 1e-10,
					    2000, GSL_INTEG_GAUSS41, w, &val, &err);
			/* the tails beyond 1e-6 and 1e14 rad/s are < 1e-9 */
			ck_assert(tol_check("equipartition", val, want, err,
					    1e-7, 0));
		}
	}
	gsl_integration_workspace_free(w);
}
END_TEST

static Suite *model_suite(void)
{
	Suite *s = suite_create("model");
	TCase *tc = tcase_create("model");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_params_checks);
	tcase_add_test(tc, test_params_notes);
	tcase_add_test(tc, test_groups_limits);
	tcase_add_test(tc, test_mobility_extremes_finite);
	tcase_add_test(tc, test_mobility_wall_exact);
	tcase_add_test(tc, test_mobility_frequency_limits);
	tcase_add_test(tc, test_time_extremes);
	tcase_add_test(tc, test_other_extremes_finite);
	tcase_add_test(tc, test_long_time_wall);
	tcase_add_test(tc, test_paper_minalpha);
	tcase_add_test(tc, test_td);
	tcase_add_test(tc, test_psd_equipartition);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(model_suite());
}
