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
#include "exact_unsteady.h"
#include "wall_exact.h"
#include "wall_unsteady.h"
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

/* The same at any model. */
static void psd_add_model(const mob_params *p, mob_dir dir, double omega,
			  double w, mob_model_kind model,
			  mob_exact_cache *cache, double sum[3])
{
	mob_psd s;

	ck_assert_int_eq(mob_model_psd_cached(p, dir, omega, p->K, model, cache,
					      &s), 0);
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

/* ---- psd with fluid inertia (exact_unsteady.h) ------------------------- */

#define UNSTEADY_EXACT ((mob_model_kind)(MOB_UNSTEADY | MOB_STEADY_EXACT))

/* A bound on the relative change of S = c Re m/|k m + i omega|^2 when m
 * moves by at most dm (to first order in dm): dS/S = d Re m/Re m -
 * 2 Re[k dm conj(k m + i omega)]/|k m + i omega|^2, and |k m + i omega|
 * >= k Re m bounds the second term by 2 |dm|/Re m, so |dS/S| <=
 * 3 |dm|/Re m (re_m: a value of Re m no larger than the true one's). */
static double psd_rel_bound(double dm, double re_m)
{
	return 3 * dm / re_m;
}

/* got against want within the bound of a mobility within dm of want's
 * (Re m = re_m), and the solver's err. */
static int psd_within(const char *what, double got, double got_err,
		      double want, double dm, double re_m)
{
	return tol_check(what, got, want, got_err,
			 psd_rel_bound(dm, re_m) + 2 * got_err / want, 0);
}

/* got's psd and psd_wall against want_psd and want_wall, each within the
 * bound of a mobility within dm (psd_within), named by test, dir and f. */
static int psd_and_wall_within(const char *test, int dir, double f,
			       const mob_psd *got, double want_psd,
			       double want_wall, double dm, double re_m,
			       double re_w)
{
	char what[80];
	int ok;

	snprintf(what, sizeof what, "%s psd %s f=%g", test,
		 dir ? "perp" : "par", f);
	ok = psd_within(what, got->psd.val, got->psd.err, want_psd, dm, re_m);
	snprintf(what, sizeof what, "%s psd_wall %s f=%g", test,
		 dir ? "perp" : "par", f);
	return ok & psd_within(what, got->psd_wall, 0, want_wall, dm, re_w);
}

/* The unsteady exact psd e and first order's o at omega (unsteady.h and
 * wall_unsteady.h over the same bulk), with first order's Re mu/mu0 of
 * the set (*re_m) and of its hard wall (*re_w). */
static void psd_exact_and_first(const mob_params *p, mob_dir dir,
				double omega, mob_psd *e, mob_psd *o,
				double *re_m, double *re_w)
{
	mob_mobility m;
	mob_cresult w;

	ck_assert_int_eq(mob_model_psd_cached(p, dir, omega, p->K,
					      UNSTEADY_EXACT, NULL, e), 0);
	ck_assert_int_eq(mob_model_psd(p, dir, omega, p->K, MOB_UNSTEADY, o), 0);
	ck_assert_int_eq(mob_model_mobility(p, dir, omega, MOB_UNSTEADY, &m), 0);
	ck_assert_int_eq(mob_wall_unsteady_mobility(p, dir, omega, MOB_UNSTEADY,
						    &w), 0);
	*re_m = creal(mob_model_mobility_ratio_e(&m).val);
	*re_w = creal(w.val);
}

/* Far field: at z0 = 30 R (eps = 1/30) the exact unsteady psd is first
 * order's (unsteady.h, with the same exact bulk) up to the next order:
 * the exact Delta mu is first order's within eps^3 in Re and Im (the
 * wall's eps^3 coefficients are 1/8 and 1/2, and test_exact_unsteady's
 * far-field cases assert eps^3 at 100 R), so |dm| <= sqrt(2) eps^3 and S
 * within 3 sqrt(2) eps^3/Re m, ~1.6e-4: a few eps^2 of the membrane's
 * part S - S_bulk, which is ~eps of S (asserted below to exceed the
 * tolerance ten times, so that the test can fail).  psd_wall, the exact
 * wall with inertia (its own solve), against wall_unsteady.h's first
 * order likewise.  sigma = 0.04..1.2 over f = 30 Hz..30 kHz, across the
 * membrane's rates (37 Hz shear, 0.2 Hz bending) and the trap's corner
 * (700 Hz). */
START_TEST(test_unsteady_psd_far_field)
{
	static const double f[] = { 30, 1e3, 3e4 };
	mob_params p = mob_params_default();
	double eps = 1.0 / 30, dm = sqrt(2) * eps * eps * eps, largest = 0;
	int ok = 1;

	p.z0 = p.R / eps;
	for (int d = skip_heavy() ? 1 : 0; d < 2; d++)
		for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
			mob_psd e, o;
			double re_m, re_w, tol;

			psd_exact_and_first(&p, (mob_dir)d, 2 * M_PI * f[i], &e, &o,
					    &re_m, &re_w);
			re_m -= dm;	/* bounds below the exact Re mu */
			re_w -= dm;
			tol = psd_rel_bound(dm, re_m);
			largest = fmax(largest, fabs(o.psd.val / o.psd_bulk - 1) / tol);
			ok &= psd_and_wall_within("far field", d, f[i], &e, o.psd.val,
						  o.psd_wall, dm, re_m, re_w);
			ok &= tol_check("far field psd_bulk", e.psd_bulk, o.psd_bulk,
					0, 1e-14, 0);
		}
	ck_assert_msg(ok, "far field unsteady psd");
	ck_assert_msg(largest > 10, "membrane part %g tolerances", largest);
}
END_TEST

/* sigma -> 0: the unsteady exact psd tends to the steady exact one.  The
 * mobilities differ by the bulk's inertial term b - 1 (b = bulk.h's
 * mu_bulk/mu0, ~ -R lambda sqrt(i), R lambda = sigma R/z0) and the
 * membrane's inertial term, which at low frequency cancels the bulk's
 * sqrt(omega) term near a wall (Felderhof 2005; test_exact_unsteady),
 * so is at most |b - 1| again; with a factor 1.5 of margin |dm| <=
 * 3 |b - 1|, and S within 9 |b - 1|/Re m (psd_rel_bound).  At f = 10 mHz,
 * 1 Hz and 100 Hz for the rbc set (sigma = 3.5e-5, 3.5e-4, 3.5e-3; b - 1
 * from 2e-5 to 2e-3), both columns that depend on the wall; psd_bulk
 * against the Lorentzian of b. */
START_TEST(test_unsteady_psd_steady_limit)
{
	static const double f[] = { 1e-2, 1, 100 };
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	/* 0.65 s natively, 0.1 s with one frequency and direction */
	size_t nf = skip_heavy() ? 1 : sizeof f / sizeof f[0];
	int ok = 1;

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int d = skip_heavy() ? 1 : 0; d < 2; d++)
		for (size_t i = 0; i < nf; i++) {
			double omega = 2 * M_PI * f[i];
			mob_cresult b = mob_model_bulk_ratio(&p, omega, MOB_UNSTEADY);
			double dm = 3 * cabs(b.val - 1), re_m, re_w;
			mob_psd u, s;
			mob_mobility m;
			mob_result w;

			ck_assert_int_eq(mob_model_psd_cached(&p, (mob_dir)d, omega, p.K,
							      UNSTEADY_EXACT, NULL, &u), 0);
			ck_assert_int_eq(mob_model_psd_cached(&p, (mob_dir)d, omega, p.K,
							      MOB_STEADY_EXACT, cache, &s), 0);
			ck_assert_int_eq(mob_model_mobility_cached(&p, (mob_dir)d, omega,
								   MOB_STEADY_EXACT, cache, &m), 0);
			ck_assert_int_eq(mob_wall_exact_mobility_e((mob_dir)d, p.z0 / p.R, &w), 0);
			re_m = 1 + creal(m.total.val) - dm;
			re_w = w.val - dm;
			ok &= psd_and_wall_within("steady limit", d, f[i], &u,
						  s.psd.val, s.psd_wall, dm, re_m,
						  re_w);
			ok &= tol_check("steady limit psd_bulk", u.psd_bulk,
					mob_model_psd_of(&p, omega, p.K, b.val), 0,
					1e-14, 0);
		}
	mob_exact_cache_free(cache);
	ck_assert_msg(ok, "steady limit of the unsteady psd");
}
END_TEST

/* Passivity: with S = c Re m/|k m + i omega|^2 every column is positive
 * exactly where its Re mu is, so S > 0 is Re mu > 0 of the membrane's
 * mobility (psd), the exact wall's (psd_wall) and the bulk's (psd_bulk);
 * and err is small (below 1e-6 of S: the solver's err is below 1e-8 of
 * mu at sigma <= 10, exact_unsteady.h).  The rbc set, up to sigma = 10
 * (f = 8.1e8 Hz), where the bulk's Re m has fallen to ~0.015. */
START_TEST(test_unsteady_psd_positive)
{
	static const double f[] = { 8.1e8, 1e3, 1e6 };
	mob_params p = mob_params_default();
	/* 0.7 s natively, 0.13 s with sigma = 10 perp alone */
	size_t nf = skip_heavy() ? 1 : sizeof f / sizeof f[0];
	int ok = 1;

	for (int d = skip_heavy() ? 1 : 0; d < 2; d++)
		for (size_t i = 0; i < nf; i++) {
			mob_psd s;

			ck_assert_int_eq(mob_model_psd_cached(&p, (mob_dir)d, 2 * M_PI * f[i],
							      p.K, UNSTEADY_EXACT, NULL, &s), 0);
			if (!(s.psd.val > 0 && s.psd_wall > 0 && s.psd_bulk > 0 &&
			      s.psd.err < 1e-6 * s.psd.val)) {
				fprintf(stderr, "FAIL passive %s f=%g: %g %g %g err %g\n",
					d ? "perp" : "par", f[i], s.psd.val,
					s.psd_wall, s.psd_bulk, s.psd.err);
				ok = 0;
			}
		}
	ck_assert_msg(ok, "unsteady psd positive");
}
END_TEST

/* The wall preset at z0 = 100 R: the exact unsteady psd is the
 * Lorentzian of the first-order wall with inertia (wall_unsteady.h,
 * Felderhof) and the same bulk, up to the next order: the exact wall is
 * first order's within eps^3 per component (test_exact_unsteady's
 * test_wall_far_field, observed 0.1-0.6 eps^3), so S within 3 sqrt(2)
 * eps^3/Re m (psd_rel_bound), 4e-6; sigma = 0.23, 2.3, 8.9. */
START_TEST(test_unsteady_psd_wall_far)
{
	static const double f[] = { 1e2, 1e4, 1.5e5 };
	mob_params p = wall_set(100);
	double eps = 0.01, dm = sqrt(2) * eps * eps * eps;
	int ok = 1;

	if (skip_heavy())	/* 0.17 s natively; far_field has the paths */
		return;
	for (int d = 0; d < 2; d++)
		for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
			mob_psd e, o;
			double re_m, re_w;
			char what[64];

			psd_exact_and_first(&p, (mob_dir)d, 2 * M_PI * f[i], &e, &o,
					    &re_m, &re_w);
			snprintf(what, sizeof what, "wall far psd %s f=%g",
				 d ? "perp" : "par", f[i]);
			ok &= psd_within(what, e.psd.val, e.psd.err, o.psd.val, dm,
					 re_w - dm);
			ok &= e.psd_wall == e.psd.val;	/* the same solve */
		}
	ck_assert_msg(ok, "wall far field unsteady psd");
}
END_TEST

/* (1/pi) int S domega over [a, b] of each column at the model, by
 * 6-point Gauss-Legendre on each decade of ln omega (psd_integrals'
 * strip: 3^-12 ~ 2e-6 per decade), added to sum[]. */
static void psd_panels(const mob_params *p, mob_dir dir, double a, double b,
		       mob_model_kind model, mob_exact_cache *cache,
		       double sum[3])
{
	gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(6);

	for (double u = log(a); u < log(b); u += M_LN10) {
		double v = fmin(u + M_LN10, log(b));

		for (size_t i = 0; i < 6; i++) {
			double x, w;

			gsl_integration_glfixed_point(u, v, i, &x, &w, gl);
			psd_add_model(p, dir, exp(x), w, model, cache, sum);
		}
	}
	gsl_integration_glfixed_table_free(gl);
}

/* Equipartition, (1/pi) int_0^inf S domega = kB T/K, can only be checked
 * in part: the solver stops at sigma = 10 (omega_max).  Above it, with
 * 0 < Re m <= 1 and |m| <= 1 (passive, and the membrane only lowers
 * the mobility), S = c Re m/((k Re m)^2 + (omega + k Im m)^2) <=
 * c/(omega - k)^2, so the rest is between 0 and c/(pi (omega_max - k)),
 * that is 2k/(pi (omega_max - k)) kB T/K (5.8e-5 here).  Below omega_lo
 * = k/1000 (sigma = 3e-3) the steady exact psd stands for the unsteady
 * one (cheap: its projections are kept), within 9 |b - 1|/Re m of it
 * (test_unsteady_psd_steady_limit's bound, at omega_lo where it is
 * largest), down to 1e-10 omega_lo and S flat below.  Panels: 3^-12 per
 * decade; 1e-5 for them.  The rbc set at z0 = 5 R (membrane rates
 * 3e2..7e4 s^-1, perp bending's approach to the wall ~omega^(1/3)) in
 * a trap K = 1e-4 N/m (k = K mu0 = 4.4e4 s^-1), perp, every column; a
 * conjugated mu misses by 1.9 % (seen).  Heavy: 3 s natively (43
 * unsteady frequencies, two solves each). */
START_TEST(test_unsteady_psd_equipartition_below_reach)
{
	static const char *const col[3] = { "psd", "psd_bulk", "psd_wall" };
	mob_params p = mob_params_default();
	mob_exact_cache *cache;
	mob_result wall;
	double k, lo, hi, tail, low[3] = { 0, 0, 0 }, sum[3] = { 0, 0, 0 };
	double c, dm, sub;
	int ok = 1;

	if (skip_heavy())
		return;
	p.z0 = 5 * p.R;
	p.K = 1e-4;
	k = p.K * mob_mu0(&p);
	c = MOB_EXACT_UNSTEADY_SIGMA_MAX / p.z0;
	hi = c * c * p.eta / p.rho * (1 - 1e-9);	/* sigma = 10 */
	lo = k / 1000;
	tail = 2 * k / (M_PI * (hi - k));
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	psd_panels(&p, MOB_PERP, 1e-10 * lo, lo, MOB_STEADY_EXACT, cache, low);
	psd_add_model(&p, MOB_PERP, 1e-10 * lo, 1, MOB_STEADY_EXACT, cache, low);
	mob_exact_cache_free(cache);
	psd_panels(&p, MOB_PERP, lo, hi, UNSTEADY_EXACT, NULL, sum);
	ck_assert_int_eq(mob_wall_exact_mobility_e(MOB_PERP, 5, &wall), 0);
	dm = 3 * cabs(mob_model_bulk_ratio(&p, lo, MOB_UNSTEADY).val - 1);
	for (int i = 0; i < 3; i++) {
		double r = (sum[i] + low[i]) * p.K / (MOB_KB * p.T);

		sub = psd_rel_bound(dm, wall.val - dm) * low[i] * p.K /
		      (MOB_KB * p.T);
		if (!(r >= 1 - tail - sub - 1e-5 && r <= 1 + sub + 1e-5)) {
			fprintf(stderr, "FAIL equipartition below sigma = 10, %s: %.10g kT/K, allowed [%.10g, %.10g]\n",
				col[i], r, 1 - tail - sub - 1e-5, 1 + sub + 1e-5);
			ok = 0;
		}
	}
	ck_assert_msg(ok, "equipartition below the solver's reach");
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
 * eps^2), from 1 us to 1 s, both directions; so does each part's
 * column (that part's own exact VACF). */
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
			/* each part's own exact VACF is first order's part
			 * within the same 3 eps^2 (measured 1.2 eps^2 at 30R),
			 * plus the total's absolute err in scaled units (a
			 * part table has the same slope err) */
			for (int i = 0; i < e.nparts; i++) {
				double to_scaled = fabs(e.scaled / e.phi.val);

				snprintf(what, sizeof what,
					 "far field vacf %s part %d t=%g",
					 d ? "perp" : "par", i, t);
				ok &= tol_check(what, e.scaled_part[i],
						f.scaled_part[i],
						e.phi.err * to_scaled,
						3 * eps * eps,
						e.phi.err * to_scaled);
			}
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
	tcase_add_test(tc, test_unsteady_psd_far_field);
	tcase_add_test(tc, test_unsteady_psd_steady_limit);
	tcase_add_test(tc, test_unsteady_psd_positive);
	tcase_add_test(tc, test_unsteady_psd_wall_far);
	tcase_add_test(tc, test_unsteady_psd_equipartition_below_reach);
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
