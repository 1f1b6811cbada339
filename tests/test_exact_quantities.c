/* test_exact_quantities.c - psd and vacf at order=exact (exact.h through
 * model.h): identities that hold for any passive mobility (equipartition
 * of the PSD), the exact hard wall (Brenner perp, O'Neill par:
 * wall_exact.h), the VACF against the MSD of the same table by another
 * route, and the far field (first order). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "exact.h"
#include "model.h"
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"

/* The sanitizer and valgrind passes (MOBSH_SKIP_HEAVY) look for memory
 * errors, which the cheap cases reach as well. */
static int skip_heavy(void)
{
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");

	return heavy && *heavy;
}

static mob_params wall_set(double h)
{
	mob_params p = mob_params_default();

	p.ks = p.ka = p.kb = INFINITY;
	p.z0 = h * p.R;
	return p;
}

/* ---- psd ---------------------------------------------------------------- */

/* The three columns of the exact psd (psd, psd_bulk, psd_wall) at omega,
 * times omega/pi (the integrand in ln omega), added to sum[] with
 * weight w. */
static void psd_add(const mob_params *p, mob_dir dir, double omega, double w,
		    mob_exact_cache *cache, double sum[3])
{
	mob_psd s;

	ck_assert_int_eq(mob_model_psd_cached(p, dir, omega, p->K,
					      MOB_STEADY_EXACT, cache, &s), 0);
	sum[0] += w * omega * s.psd.val / M_PI;
	sum[1] += w * omega * s.psd_bulk / M_PI;
	sum[2] += w * omega * s.psd_wall / M_PI;
}

/* (1/pi) int_0^inf S domega of each column by 12-point Gauss-Legendre on
 * each decade of omega in [lo, hi], in s = ln omega, plus the two tails:
 * S(lo) lo/pi below (S is flat there: lo is 1e-6 of the trap's corner K
 * mu and of every membrane rate, so the tail is ~1e-6 kT/K and its own
 * error O(1e-12)), S(hi) hi/pi above (S ~ 2 kT mu0/omega^2 exactly as
 * the membrane fades, the tail ~1e-9 kT/K).  S is analytic in s within
 * |Im s| < pi/2 (the kernels' poles sit at beta ~ i x, and the
 * denominator's zeros at omega ~ +-i K mu), a strip of 0.68 decades: on a
 * decade the 12-point rule converges as 3^-24, ~1e-11 relative. */
static void psd_integrals(const mob_params *p, mob_dir dir, double lo,
			  double hi, mob_exact_cache *cache, double sum[3])
{
	gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(12);

	sum[0] = sum[1] = sum[2] = 0;
	for (double u = log10(lo); u < log10(hi) - 0.5; u++)
		for (size_t k = 0; k < 12; k++) {
			double x, w;

			gsl_integration_glfixed_point(u * M_LN10, (u + 1) * M_LN10,
						      k, &x, &w, gl);
			psd_add(p, dir, exp(x), w, cache, sum);
		}
	psd_add(p, dir, lo, 1, cache, sum);
	psd_add(p, dir, hi, 1, cache, sum);
	gsl_integration_glfixed_table_free(gl);
}

/* Every column's integral against kB T/K within tol. */
static int psd_equipartition(const char *set, const mob_params *p,
			     mob_dir dir, double lo, double hi,
			     mob_exact_cache *cache)
{
	static const char *const col[3] = { "psd", "psd_bulk", "psd_wall" };
	double sum[3];
	int ok = 1;

	psd_integrals(p, dir, lo, hi, cache, sum);
	for (int c = 0; c < 3; c++) {
		char what[64];

		snprintf(what, sizeof what, "equipartition %s %s %s", set,
			 dir == MOB_PERP ? "perp" : "par", col[c]);
		ok &= tol_check(what, sum[c], MOB_KB * p->T / p->K, 0, 1e-8, 0);
	}
	return ok;
}

/* Equipartition, (1/pi) int_0^inf S domega = kB T/K, holds for any
 * causal passive mobility: it checks the exact solver's Re and Im mu
 * against each other (Kramers-Kronig) and the PSD assembly, per column
 * (psd_bulk is the free sphere's Lorentzian, psd_wall that of the exact
 * hard wall).  1e-8: the solver's err is ~1e-10 relative and the
 * quadrature's ~1e-11 (psd_integral).  The rbc set (z0 = 1.53 R): rates
 * from 4.5e3 s^-1 (shear) to 2.3e5 s^-1 (area) times (h/(h - 1))^3 ~ 24,
 * trap corner K mu0 = 4.4e3 s^-1: [1e-3, 1e14] rad/s. */
START_TEST(test_psd_equipartition_rbc)
{
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	int ok;

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	ok = psd_equipartition("rbc", &p, MOB_PERP, 1e-3, 1e14, cache);
	if (!skip_heavy())	/* par costs 4 times perp */
		ok &= psd_equipartition("rbc", &p, MOB_PAR, 1e-3, 1e14, cache);
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "equipartition rbc");
}
END_TEST

/* The wall preset (z0 = 1.54 R): every column integrates to kB T/K
 * (the corner K mu ~ 1e3 s^-1, no membrane rate). */
START_TEST(test_psd_equipartition_wall)
{
	mob_params p = wall_set(1.54);
	mob_exact_cache *cache;
	int ok;

	if (skip_heavy())	/* 0.4 s natively; no memory path of its own */
		return;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	ok = psd_equipartition("wall", &p, MOB_PERP, 1e-3, 1e12, cache) &
	     psd_equipartition("wall", &p, MOB_PAR, 1e-3, 1e12, cache);
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "equipartition wall");
}
END_TEST

/* The hard-wall limit: the wall preset's exact psd is the Lorentzian
 * 2 kT mu/(K^2 mu^2 + omega^2) of the Brenner (perp) and O'Neill (par)
 * mobility mu (wall_exact.c, good to 1e-12 and 1e-10), within 1e-8 (the
 * solver meets them within 1e-8, tests/test_exact.c), with an honest err;
 * near contact (1.1 R) and at the rbc height. */
START_TEST(test_psd_wall_lorentzian)
{
	static const double h[] = { 1.54, 1.1, 5 };
	static const double f[] = { 1, 300, 1e4, 1e7 };
	mob_exact_cache *cache;
	int ok = 1;
	/* near contact the projections take 0.2 s natively */
	size_t nh = skip_heavy() ? 1 : sizeof h / sizeof h[0];

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (size_t i = 0; i < nh; i++)
		for (int d = 0; d < 2; d++) {
			mob_params p = wall_set(h[i]);
			mob_result w;
			double mu;

			ck_assert_int_eq(mob_wall_exact_mobility_e((mob_dir)d, h[i], &w), 0);
			mu = mob_mu0(&p) * w.val;
			for (size_t k = 0; k < sizeof f / sizeof f[0]; k++) {
				double omega = 2 * M_PI * f[k];
				double want = 2 * MOB_KB * p.T * mu /
					      (p.K * p.K * mu * mu + omega * omega);
				mob_psd s;
				char what[64];

				ck_assert_int_eq(mob_model_psd_cached(&p, (mob_dir)d, omega, p.K,
								      MOB_STEADY_EXACT, cache, &s), 0);
				snprintf(what, sizeof what, "wall psd h=%g %s f=%g",
					 h[i], d ? "perp" : "par", f[k]);
				ok &= tol_check(what, s.psd.val, want, s.psd.err, 1e-8, 0);
				ok &= tol_err_honest(what, s.psd.val, want,
						     s.psd.err + 2 * w.err / w.val * want);
				ok &= tol_check(what, s.psd_wall, want, 0, 1e-13, 0);
			}
		}
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "wall lorentzian");
}
END_TEST

/* ---- vacf --------------------------------------------------------------- */

/* rate = (dMSD/dt)/(2 D0) = alpha MSD/(2 D0 t) at order=exact, the MSD's
 * own FDT route (the table's values under (1 - cos)/omega^2), with its
 * error bound. */
static double msd_rate(const mob_params *p, mob_dir dir, double t,
		       mob_exact_cache *cache, double *err)
{
	mob_msd m;
	double ratio;

	ck_assert_int_eq(mob_model_msd_cached(p, dir, t, MOB_BEND_EXACT,
					      MOB_STEADY_EXACT, cache, &m), 0);
	ratio = 1 - m.delta.val;
	*err = m.alpha.err * ratio + fabs(m.alpha.val) * m.delta.err;
	return m.alpha.val * ratio;
}

/* [rate(t e^h) - rate(t e^-h)]/(2h) and the larger err of the two. */
static double rate_central(const mob_params *p, mob_dir dir, double t,
			   double h, mob_exact_cache *cache, double *err)
{
	double ea, eb, a = msd_rate(p, dir, t * exp(h), cache, &ea);
	double b = msd_rate(p, dir, t * exp(-h), cache, &eb);

	*err = fmax(ea, eb);
	return (a - b) / (2 * h);
}

/* The VACF is half the MSD's second derivative: t phi(t)/D0 = d rate/d
 * ln t.  The VACF comes from the slope of the table's pieces through the
 * FDT's rate integral, the derivative here from the MSD's FDT by central
 * differences in ln t with steps 0.1 and 0.05 and one Richardson step:
 * its bound is |D(h/2) - D(h)| h^2 (the next term; the MSD's features are
 * a decade, 2.3 in ln t, wide) plus 3 err_rate/h, ~2e-7 relative (the
 * MSD's FDT works to 1e-8).  Within that bound and 1e-6 relative
 * (observed 1e-8 to 1.9e-7; a slope 1 % off fails by 1e-2), for the rbc
 * set at 10 us, 0.1 ms and 1 ms, where phi changes by 30 times. */
START_TEST(test_vacf_is_half_msd_second_derivative)
{
	static const double t[] = { 1e-5, 1e-4, 1e-3 };
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	int ok = 1, ndirs = skip_heavy() ? 1 : 2;

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int d = 0; d < ndirs; d++)
		for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
			mob_dir dir = d ? MOB_PAR : MOB_PERP;
			double e1, e2, d1 = rate_central(&p, dir, t[i], 0.1, cache, &e1);
			double d2 = rate_central(&p, dir, t[i], 0.05, cache, &e2);
			double want = (4 * d2 - d1) / 3;
			double bound = fabs(d2 - d1) * 0.01 + 3 * fmax(e1, e2) / 0.05;
			mob_vacf v;
			double got;
			char what[64];

			ck_assert_int_eq(mob_model_vacf_cached(&p, dir, t[i], MOB_BEND_EXACT,
							       MOB_STEADY_EXACT, cache, &v), 0);
			got = t[i] * v.phi.val / mob_D0(&p);
			snprintf(what, sizeof what, "vacf = msd''/2 %s t=%g",
				 d ? "par" : "perp", t[i]);
			ok &= tol_check(what, got, want, v.phi.err, 1e-6, 0);
			ok &= tol_err_honest(what, got, want,
					     bound + t[i] * v.phi.err / mob_D0(&p));
		}
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "vacf against the msd");
}
END_TEST

/* Far field: at z0 = 100 R (eps = 0.01) the exact VACF equals first
 * order (parts.h's closed forms) up to the eps^3 terms, that is within
 * 3 eps^2 of first order's eps-sized value (measured: 0.006 to 1.9
 * eps^2), from 1 us to 1 s, both directions. */
START_TEST(test_vacf_far_field)
{
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	double eps = 0.01;
	int ok = 1;

	p.z0 = p.R / eps;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int d = skip_heavy() ? 1 : 0; d < 2; d++)
		for (double t = 1e-6; t < 2; t *= 10) {
			mob_vacf e, f;
			char what[64];

			ck_assert_int_eq(mob_model_vacf_cached(&p, (mob_dir)d, t, MOB_BEND_EXACT,
							       MOB_STEADY_EXACT, cache, &e), 0);
			ck_assert_int_eq(mob_model_vacf(&p, (mob_dir)d, t, MOB_BEND_EXACT, &f), 0);
			snprintf(what, sizeof what, "far field vacf %s t=%g",
				 d ? "perp" : "par", t);
			ok &= tol_check(what, e.phi.val, f.phi.val, e.phi.err,
					3 * eps * eps, 0);
			/* err: the table's slope err (an absolute ~1e-10
			 * per ln omega) over phi, which falls 1e5 times */
			ok &= e.phi.err < 1e-4 * fabs(e.phi.val);
		}
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "far field");
}
END_TEST

/* The wall preset: mu is the same at every frequency (Brenner, O'Neill),
 * so the VACF is all in the delta at t = 0 and phi(t > 0) = 0; its MSD
 * ratio is the wall's (tests/test_exact.c). */
START_TEST(test_vacf_wall)
{
	mob_params p = wall_set(1.54);

	for (int d = 0; d < 2; d++)
		for (double t = 1e-7; t < 10; t *= 100) {
			mob_vacf v;

			ck_assert_int_eq(mob_model_vacf_cached(&p, (mob_dir)d, t, MOB_BEND_EXACT,
							       MOB_STEADY_EXACT, NULL, &v), 0);
			ck_assert(v.phi.val == 0 && v.scaled == 0);
			ck_assert(v.phi.err < 1e-300);
		}
}
END_TEST

/* ---- the table's low-frequency end -------------------------------------- */

/* At long times the exact MSD ratio tends to the exact wall's Re mu(0):
 * perp's bending correction approaches its wall value as omega^(1/3)
 * (Re(1 - K_B) = B^2/(x^6 + B^2), B ~ omega, over a weight finite at
 * x = 0), so 8 decades below the slowest rate it is still 7e-4 away, and
 * a table flat below that end left the MSD 1.5e-3 off the wall at 1e7 s
 * with an err of 1e-14.  The omega^(1/3) law leaves 4.9e-4 (t omega_lo)^(-1/3)
 * of Delta mu at time t (4e-5 relative at 1e10 s, as computed): at
 * 1e20 s ~2e-8, so within 1e-6 of Brenner and O'Neill. */
START_TEST(test_msd_long_time_is_wall)
{
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	int ok = 1;

	if (skip_heavy())	/* 0.2 s natively; the paths of the others */
		return;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int d = 0; d < 2; d++) {
		mob_result w;
		mob_msd m;
		char what[64];

		ck_assert_int_eq(mob_wall_exact_mobility_e((mob_dir)d, p.z0 / p.R, &w), 0);
		ck_assert_int_eq(mob_model_msd_cached(&p, (mob_dir)d, 1e20, MOB_BEND_EXACT,
						      MOB_STEADY_EXACT, cache, &m), 0);
		snprintf(what, sizeof what, "long-time msd %s", d ? "perp" : "par");
		ok &= tol_check(what, m.msd / m.msd_bulk, w.val, m.delta.err, 1e-6, 0);
	}
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "long-time msd");
}
END_TEST

static Suite *exact_quantities_suite(void)
{
	Suite *s = suite_create("exact_quantities");
	TCase *tc = tcase_create("exact_quantities");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_psd_equipartition_rbc);
	tcase_add_test(tc, test_psd_equipartition_wall);
	tcase_add_test(tc, test_psd_wall_lorentzian);
	tcase_add_test(tc, test_vacf_is_half_msd_second_derivative);
	tcase_add_test(tc, test_vacf_far_field);
	tcase_add_test(tc, test_vacf_wall);
	tcase_add_test(tc, test_msd_long_time_is_wall);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(exact_quantities_suite());
}
