/* test_simulate.c - the exact Gaussian paths of simulate.h.
 *
 * Deterministic parts against independent computations: the embedding's
 * eigenvalues against the direct cosine sum (and a covariance that is not
 * one, whose negative eigenvalue must be reported); the generation step
 * against the documented recipe redone by hand (same deviates, a direct
 * DFT); the trap's aliased spectrum against a brute-force image sum; its
 * covariance against the OU closed form (hard wall) and against the
 * Fourier integral of the psd by GSL's QAWF; equipartition C(0) = kT/K.
 *
 * Statistical parts, with fixed seeds (so each run is the same; a
 * failure is a real change): the time-averaged MSD of free paths over
 * seeds against the theory's msd, the sample variance of trapped paths
 * against kT/K, their blocked periodogram against the aliased spectrum,
 * for the rbc and wall presets. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "estimate.h"
#include "parts.h"
#include "simulate.h"
#include "check_run.h"

/* ---- presets (as sets.c fills them) ------------------------------------ */

static mob_params preset(const char *name)
{
	mob_params p = mob_params_default();

	if (!strcmp(name, "wall"))
		p.ks = p.ka = p.kb = INFINITY;
	else if (!strcmp(name, "guv")) {
		p.ks = 0;
		p.ka = 0.24;
		p.kb = 20 * MOB_KB * p.T;
	}
	return p;
}

static mob_sim_opts opts(mob_dir dir, int trap, double dt, size_t n,
			 unsigned long seed)
{
	mob_sim_opts o = { dir, trap, dt, n, seed, MOB_STEADY, MOB_BEND_EXACT };

	return o;
}

/* ---- embedding ------------------------------------------------------------ */

static double direct_eig(const double *c, size_t m, size_t j)
{
	double s = c[0] + ((j & 1) ? -c[m] : c[m]);

	for (size_t k = 1; k < m; k++)
		s += 2 * c[k] * cos(M_PI * (double)(j * k) / (double)m);
	return s;
}

/* c_k = a^k (AR(1)) is a covariance: its eigenvalues are the direct
 * cosine sums (to a few ulp of sum |c_k| = 1/(1 - a): 1e-13 covers the
 * FFT's log2(2m) roundings), and the inverse transform gives c back. */
START_TEST(test_embed_matches_direct_sum)
{
	enum { M = 37 };
	double c[M + 1], lambda[M + 1], back[M + 1], least;

	for (size_t k = 0; k <= M; k++)
		c[k] = pow(0.8, (double)k);
	ck_assert_int_eq(mob_simulate_embed(c, M, 0, lambda, &least), 0);
	for (size_t j = 0; j <= M; j++)
		ck_assert_double_eq_tol(lambda[j], direct_eig(c, M, j), 1e-13 * 5);
	ck_assert_double_gt(least, 0);
	ck_assert_int_eq(mob_simulate_covariance(lambda, 2 * M, back), 0);
	for (size_t k = 0; k <= M; k++)
		ck_assert_double_eq_tol(back[k], c[k], 1e-14 * 5);
}
END_TEST

/* c = 1, 0.9, -0.9 is no covariance: the circulant's last eigenvalue is
 * 1 - 0.9 - 1.8 = -1.7; it is reported, not clamped. */
START_TEST(test_embed_reports_negative_eigenvalue)
{
	double c[3] = { 1, 0.9, -0.9 }, lambda[3], least;
	double tol = mob_simulate_embed_tol(c, NULL, 2);

	ck_assert_int_eq(mob_simulate_embed(c, 2, tol, lambda, &least),
			 MOB_SIM_ENEGEIG);
	ck_assert_double_eq_tol(least, direct_eig(c, 2, 2), 1e-15);
	ck_assert_double_lt(least, -1);
}
END_TEST

/* An eigenvalue negative by less than the tolerance is rounding: set to
 * 0.  c_0 = 1, c_1 = 0.5: the eigenvalues of m = 1 are 1.5 and 0.5 -
 * 0.5 = 0; c_1 a few ulp above 1/2... here c_1 = c_0 gives 0 exactly, so
 * c_1 = c_0 (1 + 2^-50) gives -2^-50 (within the tolerance 2 sum 4 eps
 * log2(2m) |c|). */
START_TEST(test_embed_clamps_rounding)
{
	double c[2] = { 1, 1 + ldexp(1, -50) }, lambda[2], least;
	double tol = mob_simulate_embed_tol(c, NULL, 1);

	ck_assert_double_gt(tol, ldexp(1, -50));
	ck_assert_int_eq(mob_simulate_embed(c, 1, tol, lambda, &least), 0);
	ck_assert_double_lt(least, 0);
	ck_assert_double_eq(lambda[1], 0);
}
END_TEST

/* The generation step is the documented recipe: w_0 = sqrt(l_0) xi,
 * w_j = sqrt(l_j/2)(xi + i eta) for 0 < j < N/2, w_{N/2} = sqrt(l_{N/2})
 * xi, x_k = N^-1/2 sum_j w_j e^{2 pi i jk/N} (Hermitian), the deviates
 * of mt19937 by ziggurat in that order.  Redone here with a direct DFT;
 * agreement to 1e-13 relative (the FFT and the direct sum round
 * differently; N = 16 terms of size ~1). */
START_TEST(test_generation_is_the_recipe)
{
	enum { N = 16, H = N / 2 };
	double lambda[H + 1], x[N], re[H + 1], im[H + 1];
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);

	for (size_t j = 0; j <= H; j++)
		lambda[j] = 1 + 0.5 * cos((double)j);
	gsl_rng_set(r, 42);
	ck_assert_int_eq(mob_simulate_from_eigs(lambda, N, r, x, N), 0);
	gsl_rng_set(r, 42);
	for (size_t j = 0; j <= H; j++) {
		int edge = j == 0 || j == H;
		double s = sqrt(edge ? lambda[j] : lambda[j] / 2);

		re[j] = s * gsl_ran_gaussian_ziggurat(r, 1);
		im[j] = edge ? 0 : s * gsl_ran_gaussian_ziggurat(r, 1);
	}
	gsl_rng_free(r);
	for (size_t k = 0; k < N; k++) {
		double y = re[0] + ((k & 1) ? -re[H] : re[H]);

		for (size_t j = 1; j < H; j++) {
			double ph = 2 * M_PI * (double)(j * k % N) / N;

			y += 2 * (re[j] * cos(ph) - im[j] * sin(ph));
		}
		ck_assert_double_eq_tol(x[k], y / sqrt((double)N), 1e-13);
	}
}
END_TEST

/* The same seed gives the same path, bit for bit; another seed another. */
START_TEST(test_seed_reproducible)
{
	mob_params p = preset("rbc");
	mob_sim_opts o = opts(MOB_PERP, 1, 1e-5, 256, 7);
	double a[256], b[256], c[256];
	mob_sim_info info;

	ck_assert_int_eq(mob_simulate(&p, &o, a, &info, NULL), 0);
	ck_assert_int_eq(mob_simulate(&p, &o, b, &info, NULL), 0);
	o.seed = 8;
	ck_assert_int_eq(mob_simulate(&p, &o, c, &info, NULL), 0);
	ck_assert_mem_eq(a, b, sizeof a);
	for (int k = 0; k < 256; k++)
		ck_assert_double_ne(a[k], c[k]);
}
END_TEST

/* A fixed seed's first values stay what they are: the free path at a
 * hard wall (white increments), seed 1, as this generator (mt19937,
 * ziggurat, the draw order of mob_simulate_from_eigs) gives them.  A
 * change of generator, order or recipe changes them; the last bits may
 * differ between machines (FFTW's codelets, libm), which 1e-12 relative
 * allows. */
START_TEST(test_seed_first_values_stable)
{
	static const double want[4] = { 0, -2.7835436138189269e-09,
					-6.1422193862959368e-09,
					-4.1922400179112412e-09 };
	mob_params p = preset("wall");
	mob_sim_opts o = opts(MOB_PERP, 0, 1e-5, 4, 1);
	double x[4];
	mob_sim_info info;

	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), 0);
	ck_assert_double_eq(x[0], 0);
	for (int k = 1; k < 4; k++)
		ck_assert_double_eq_tol(x[k], want[k], 1e-12 * fabs(want[k]));
}
END_TEST

START_TEST(test_bad_options)
{
	mob_params p = preset("rbc");
	mob_sim_opts o = opts(MOB_PERP, 0, 1e-5, 1, 1);
	double x[4];
	mob_sim_info info;

	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), MOB_SIM_EDOM);
	o.n = 4;
	o.dt = 0;
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), MOB_SIM_EDOM);
	o.dt = -1e-5;
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), MOB_SIM_EDOM);
	o.dt = 1e-5;
	o.seed = 0;
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), MOB_SIM_EDOM);
	o.seed = 1;
	o.trap = 1;
	p.K = 0;
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), MOB_SIM_EDOM);
}
END_TEST

/* ---- the trap's spectrum and covariance ----------------------------------- */

static double psd_at(const mob_params *p, mob_dir dir, mob_model_kind model,
		     double w)
{
	mob_psd q;

	ck_assert_int_eq(mob_model_psd(p, dir, w, p->K, model, &q), 0);
	return q.psd.val;
}

/* sum_m S(w + m Omega) by brute force: |m| <= M one by one, the rest as
 * the midpoint rule's integral (1/Omega) int S over w' > (M + 1/2) Omega
 * + w and -w; at M = 300 the rule's error, ~S(M Omega)/(12 M),
 * is below 1e-10 of S_d.  (The simulator sums 32 images of S minus a
 * Lorentzian: another split, another reference.) */
typedef struct psd_ctx {
	const mob_params *p;
	mob_dir dir;
	mob_model_kind model;
} psd_ctx;

static double psd_integrand(double w, void *v)
{
	const psd_ctx *c = v;
	mob_psd q;

	if (!(w > 0))
		w = 1e-30;
	if (w > 1e-3 * mob_model_highest_omega(c->p, c->model))
		return 0;
	if (mob_model_psd(c->p, c->dir, w, c->p->K, c->model, &q))
		return NAN;
	return q.psd.val;
}

/* int_a^inf S dw as int S(e^u) e^u du over 20 decades (S ~ w^-2: the
 * rest is 1e-20 of it), adaptive Gauss-Kronrod to 1e-10. */
static double psd_times_w(double u, void *v)
{
	return psd_integrand(exp(u), v) * exp(u);
}

static double tail_integral(psd_ctx *ctx, double a)
{
	gsl_integration_workspace *ws = gsl_integration_workspace_alloc(500);
	gsl_function F = { psd_times_w, ctx };
	double v, e;

	ck_assert_int_eq(gsl_integration_qag(&F, log(a), log(a) + 20 * M_LN10,
					     0, 1e-10, 500, GSL_INTEG_GAUSS21,
					     ws, &v, &e), 0);
	gsl_integration_workspace_free(ws);
	return v;
}

static double brute_aliased(const mob_params *p, mob_dir dir, double w,
			    double dt, int M)
{
	double Omega = 2 * M_PI / dt, s = psd_at(p, dir, MOB_STEADY, w);
	psd_ctx ctx = { p, dir, MOB_STEADY };

	for (int m = 1; m <= M; m++)
		s += psd_at(p, dir, MOB_STEADY, m * Omega + w) +
		     psd_at(p, dir, MOB_STEADY, m * Omega - w);
	return s + (tail_integral(&ctx, (M + 0.5) * Omega + w) +
		    tail_integral(&ctx, (M + 0.5) * Omega - w)) / Omega;
}

/* The eigenvalues times dt are the aliased spectrum at the grid, within
 * the stated spec_relerr (plus the brute force's 1e-9: its psd errors
 * summed over 601 images and its tail). */
static void check_spectrum(const char *name, mob_dir dir)
{
	mob_params p = preset(name);
	mob_sim_opts o = opts(dir, 1, 1e-5, 1000, 1);
	size_t N = mob_simulate_trap_size(&p, &o);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	mob_sim_info info = { 0 };
	static const double where[] = { 0.001, 0.01, 0.1, 0.3, 0.5 };

	ck_assert_ptr_nonnull(lambda);
	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	ck_assert_double_lt(info.spec_relerr, 1e-3);
	for (size_t i = 0; i < sizeof where / sizeof where[0]; i++) {
		size_t j = (size_t)(where[i] * (double)N);
		double w = 2 * M_PI * (double)j / ((double)N * o.dt);
		double want = brute_aliased(&p, dir, w, o.dt, 300);

		ck_assert_msg(fabs(lambda[j] * o.dt / want - 1) <=
				      info.spec_relerr + 1e-9,
			      "%s: S_d at f = %g Hz: %.12g, brute force %.12g (spec_relerr %g)",
			      name, w / (2 * M_PI), lambda[j] * o.dt, want,
			      info.spec_relerr);
	}
	free(lambda);
}

START_TEST(test_trap_spectrum_rbc)
{
	check_spectrum("rbc", MOB_PERP);
	check_spectrum("rbc", MOB_PAR);
}
END_TEST

START_TEST(test_trap_spectrum_guv_wall)
{
	check_spectrum("guv", MOB_PERP);
	check_spectrum("wall", MOB_PERP);
}
END_TEST

/* At a hard wall the bead is an OU process: C(k dt) = (kT/K) a^k, a =
 * e^{-K mu_w dt}, mu_w = mu0 (1 - 9/8 R/z0).  The circulant's
 * covariance is that to 1e-12 relative to kT/K (the wrap-around e^{-N K
 * mu_w dt/2} is e^-32 at the least). */
START_TEST(test_trap_wall_is_ou)
{
	mob_params p = preset("wall");
	mob_sim_opts o = opts(MOB_PERP, 1, 1e-5, 1000, 1);
	size_t N = mob_simulate_trap_size(&p, &o);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	double *c = malloc((N / 2 + 1) * sizeof *c);
	double var = MOB_KB * p.T / p.K;
	double a = exp(-p.K * mob_mu0(&p) * mob_wall_mobility(&p, MOB_PERP) * o.dt);
	mob_sim_info info = { 0 };

	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	ck_assert_int_eq(mob_simulate_covariance(lambda, N, c), 0);
	for (size_t k = 0; k < 2000; k += 37)
		ck_assert_msg(fabs(c[k] - var * pow(a, (double)k)) <= 1e-12 * var,
			      "C(%zu dt) = %.15g, OU %.15g", k, c[k],
			      var * pow(a, (double)k));
	free(lambda);
	free(c);
}
END_TEST

/* Equipartition: the embedded variance (1/N) sum lambda is kT/K within
 * the stated errors (images and wrap-around), and those are small. */
static void check_equipartition(const char *name, mob_dir dir,
				mob_model_kind model, size_t n, double most)
{
	mob_params p = preset(name);
	mob_sim_opts o = opts(dir, 1, 1e-5, n, 1);
	double *x = malloc(n * sizeof *x);
	mob_sim_info info;

	o.model = model;
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), 0);
	ck_assert_double_eq(info.var_theory, MOB_KB * p.T / p.K);
	ck_assert_double_lt(info.wrap_relerr + info.spec_relerr, most);
	ck_assert_msg(fabs(info.var_embedded / info.var_theory - 1) <=
			      info.wrap_relerr + info.spec_relerr + 1e-12,
		      "%s: C(0) = %.12g, kT/K = %.12g (wrap %g, spec %g)", name,
		      info.var_embedded, info.var_theory, info.wrap_relerr,
		      info.spec_relerr);
	free(x);
}

START_TEST(test_trap_equipartition)
{
	check_equipartition("rbc", MOB_PERP, MOB_STEADY, 1000, 1e-3);
	check_equipartition("rbc", MOB_PAR, MOB_STEADY, 100000, 1e-4);
	check_equipartition("guv", MOB_PERP, MOB_STEADY, 1000, 1e-3);
	check_equipartition("wall", MOB_PAR, MOB_STEADY, 1000, 1e-10);
}
END_TEST

/* model=unsteady: the psd with inertia, no Lorentzian subtracted (its
 * mobility vanishes at high frequency); a shorter circulant (each point
 * is slow), so more wraps around. */
START_TEST(test_trap_equipartition_unsteady)
{
	check_equipartition("rbc", MOB_PERP, MOB_UNSTEADY, 100, 1e-2);
}
END_TEST

/* C(t) = (1/pi) int_0^inf S(w) cos(w t) dw by QAWF, at a few lags:
 * independent of the aliasing.  Tolerance: the stated wrap-around and
 * image errors (relative to kT/K) plus QAWF's own error estimate. */
static double psd_over_pi(double w, void *v)
{
	return psd_integrand(w, v) / M_PI;
}

START_TEST(test_trap_covariance_is_fourier_integral)
{
	mob_params p = preset("rbc");
	mob_sim_opts o = opts(MOB_PERP, 1, 1e-5, 1000, 1);
	size_t N = mob_simulate_trap_size(&p, &o);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	double *c = malloc((N / 2 + 1) * sizeof *c), var = MOB_KB * p.T / p.K;
	mob_sim_info info = { 0 };
	psd_ctx ctx = { &p, MOB_PERP, MOB_STEADY };
	gsl_function F = { psd_over_pi, &ctx };
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
	gsl_integration_workspace *cw = gsl_integration_workspace_alloc(2000);
	gsl_integration_qawo_table *t =
		gsl_integration_qawo_table_alloc(1, 1, GSL_INTEG_COSINE, 100);
	static const size_t lags[] = { 1, 10, 100, 300 };

	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	ck_assert_int_eq(mob_simulate_covariance(lambda, N, c), 0);
	info.wrap_relerr = fabs(c[N / 2]) / var;
	for (size_t i = 0; i < sizeof lags / sizeof lags[0]; i++) {
		double tk = (double)lags[i] * o.dt, got, err;

		gsl_integration_qawo_table_set(t, tk, 1, GSL_INTEG_COSINE);
		ck_assert_int_eq(gsl_integration_qawf(&F, 0, 1e-10, 2000, w, cw,
						      t, &got, &err), 0);
		ck_assert_msg(fabs(c[lags[i]] - got) <=
				      (info.wrap_relerr + info.spec_relerr) * var +
					      2 * err + 1e-9 * var,
			      "C(%zu dt) = %.12g, Fourier integral %.12g +- %g", lags[i],
			      c[lags[i]], got, err);
	}
	gsl_integration_qawo_table_free(t);
	gsl_integration_workspace_free(w);
	gsl_integration_workspace_free(cw);
	free(lambda);
	free(c);
}
END_TEST

/* ---- the free increments' covariance -------------------------------------- */

/* c(k) = (MSD((k+1)dt) - 2 MSD(k dt) + MSD((k-1)dt))/2 straight from the
 * theory's msd, as simulate.h defines it, with a bound on its error: the
 * msd's own err and the rounding of the difference (4 eps of the terms). */
static double direct_cov(const mob_params *p, mob_dir dir, double dt,
			 size_t k, double *err)
{
	double v[3], e[3];

	for (int i = 0; i < 3; i++) {
		mob_msd m = { { 0, 0 }, { 0, 0 }, 0, 0, 0, 0 };
		double t = ((double)k + i - 1) * dt;

		if (t > 0)
			ck_assert_int_eq(mob_model_msd(p, dir, t, MOB_BEND_EXACT,
						       MOB_STEADY, &m), 0);
		v[i] = m.msd;
		e[i] = m.err;
	}
	if (k == 0) {	/* MSD(-dt) = MSD(dt) */
		v[0] = v[2];
		e[0] = e[2];
	}
	*err = 0.5 * (e[0] + 2 * e[1] + e[2]) +
	       2 * DBL_EPSILON * (v[0] + 2 * v[1] + v[2]);
	return 0.5 * (v[2] - 2 * v[1] + v[0]);
}

/* The simulator's c(0..m) (exact near 0, interpolated in ln k beyond)
 * against the direct second differences: at every k up to 300 and at
 * every 7th beyond, |c - direct| within the simulator's stated cerr plus
 * the direct one's bound.  And the stated bound is itself small: the
 * interpolation costs at most 1e-9 of c(0) = MSD(dt) anywhere (the
 * eigenvalues sum m of these: 2e-5 of c(0) at m = 2e4, far below the
 * statistical error of any estimate from 2e4 samples, ~1e-2). */
static void check_free_cov(const char *name, mob_dir dir, size_t m)
{
	mob_params p = preset(name);
	mob_sim_opts o = opts(dir, 0, 1e-5, m + 1, 1);
	double *c = malloc((m + 1) * sizeof *c), *cerr = malloc((m + 1) * sizeof *cerr);
	mob_sim_info info = { 0 };

	ck_assert_int_eq(mob_simulate_free_cov(&p, &o, m, c, cerr, &info, NULL), 0);
	ck_assert_msg(info.interp_err <= 1e-9 * c[0],
		      "%s: interpolation error bound %g, c(0) = %g", name,
		      info.interp_err, c[0]);
	for (size_t k = 0; k <= m; k += k < 300 ? 1 : 7) {
		double derr, want = direct_cov(&p, dir, o.dt, k, &derr);

		ck_assert_msg(fabs(c[k] - want) <= cerr[k] + derr,
			      "%s: c(%zu) = %.15g, direct %.15g (|diff| %.3g, cerr %.3g, direct err %.3g)",
			      name, k, c[k], want, fabs(c[k] - want), cerr[k], derr);
	}
	free(c);
	free(cerr);
}

START_TEST(test_free_cov_rbc)
{
	check_free_cov("rbc", MOB_PERP, 20000);
	check_free_cov("rbc", MOB_PAR, 20000);
}
END_TEST

START_TEST(test_free_cov_guv_wall)
{
	check_free_cov("guv", MOB_PERP, 20000);
	check_free_cov("guv", MOB_PAR, 5000);
	check_free_cov("wall", MOB_PERP, 5000);
}
END_TEST

/* The cost: a path of 1e5 free samples takes a few hundred evaluations
 * of the msd (64 directly, 3 per Chebyshev node of the ln k panels), not
 * one per lag; this is what makes 1e6 samples take a second, not ten. */
START_TEST(test_free_cov_few_msd_calls)
{
	mob_params p = preset("rbc");
	size_t m = 99999;
	mob_sim_opts o = opts(MOB_PERP, 0, 1e-5, m + 1, 1);
	double *c = malloc((m + 1) * sizeof *c);
	mob_sim_info info = { 0 };

	ck_assert_int_eq(mob_simulate_free_cov(&p, &o, m, c, NULL, &info, NULL), 0);
	ck_assert_msg(info.msd_calls <= 1000, "%zu msd evaluations for m = %zu",
		      info.msd_calls, m);
	free(c);
}
END_TEST

/* ---- statistics of paths -------------------------------------------------- */

/* The time-averaged MSD of S free paths (seeds 1..S) at log-spaced lags
 * against the theory's msd: per lag, the mean over the seeds with the
 * standard error from their scatter (independent paths: a t statistic
 * with S - 1 degrees of freedom) within the central 99 % band.  Lags of
 * one path are strongly correlated, so each lag is judged alone. */
static void check_free_msd(const char *name, mob_dir dir)
{
	enum { S = 16, NL = 12 };
	const size_t n = 4096;
	const double dt = 1e-5;
	mob_params p = preset(name);
	double *x = malloc(n * sizeof *x), sum[NL] = { 0 }, sum2[NL] = { 0 };
	double tq = gsl_cdf_tdist_Pinv(0.995, S - 1);
	size_t lags[NL], nl = mob_estimate_msd_lags(1, n / 10, NL, lags);
	mob_est_point pt[NL];
	mob_sim_info info;

	for (unsigned long seed = 1; seed <= S; seed++) {
		mob_sim_opts o = opts(dir, 0, dt, n, seed);

		ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), 0);
		ck_assert_double_eq(x[0], 0);
		mob_estimate_msd(x, n, dt, lags, nl, pt);
		for (size_t i = 0; i < nl; i++) {
			sum[i] += pt[i].val;
			sum2[i] += pt[i].val * pt[i].val;
		}
	}
	for (size_t i = 0; i < nl; i++) {
		double mean = sum[i] / S;
		double se = sqrt((sum2[i] / S - mean * mean) * S / (S - 1) / S);
		mob_msd m;

		ck_assert_int_eq(mob_model_msd(&p, dir, (double)lags[i] * dt,
					       MOB_BEND_EXACT, MOB_STEADY, &m), 0);
		ck_assert_msg(fabs(mean - m.msd) <= tq * se,
			      "%s: msd(%zu dt) simulated %.6g +- %.2g, theory %.6g (|t| > %.3f)",
			      name, lags[i], mean, se, m.msd, tq);
	}
	free(x);
}

START_TEST(test_free_msd_rbc)
{
	check_free_msd("rbc", MOB_PERP);
	check_free_msd("rbc", MOB_PAR);
}
END_TEST

START_TEST(test_free_msd_wall)
{
	check_free_msd("wall", MOB_PERP);
}
END_TEST

START_TEST(test_free_msd_guv)
{
	check_free_msd("guv", MOB_PERP);
	check_free_msd("guv", MOB_PAR);
}
END_TEST

/* A trapped path's sample variance (1/n) sum x^2 (the mean 0 is known)
 * against kT/K, its standard deviation sqrt(2 sum_{i,j} C(i-j)^2)/n from
 * the path's covariance; and its blocked periodogram (blocks of 100, the
 * estimate code) against the aliased spectrum at the same frequencies:
 * sum z^2 within the 99 % band of chi-square with one degree per point
 * (the raw points are independent exponentials to O(tau/(n dt)) = 7e-4,
 * the leakage, far below their 1/sqrt(100) error). */
static void check_trap_path(const char *name, mob_dir dir, unsigned long seed)
{
	const size_t n = 1 << 17, block = 100;
	const double dt = 1e-5;
	mob_params p = preset(name);
	mob_sim_opts o = opts(dir, 1, dt, n, seed);
	size_t N = mob_simulate_trap_size(&p, &o), np = mob_estimate_psd_points(n, block);
	double *x = malloc(n * sizeof *x), *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	double *c = malloc((N / 2 + 1) * sizeof *c), v = 0, sd = 0, chi2 = 0;
	mob_est_point *pt = malloc(np * sizeof *pt);
	mob_psd_opts po = { dt, block, MOB_WINDOW_NONE, 0, 1 };
	mob_sim_info info;

	ck_assert_int_eq(N % n, 0);
	ck_assert_int_eq(mob_simulate(&p, &o, x, &info, NULL), 0);
	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	ck_assert_int_eq(mob_simulate_covariance(lambda, N, c), 0);
	for (size_t k = 0; k < n; k++)
		v += x[k] * x[k];
	v /= (double)n;
	for (size_t k = 0; k < n && k <= N / 2; k++)
		sd += (k ? 2.0 * (double)(n - k) : (double)n) * c[k] * c[k];
	sd = sqrt(2 * sd) / (double)n;
	ck_assert_msg(fabs(v - info.var_theory) <= 2.576 * sd,
		      "%s seed %lu: <x^2> = %.6g, kT/K = %.6g, sd %.2g", name,
		      seed, v, info.var_theory, sd);
	ck_assert_int_eq(mob_estimate_psd(x, n, &po, pt), 0);
	for (size_t b = 0; b < np; b++) {
		size_t k0 = 1 + b * block, m = 0;
		double want = 0, z;

		for (size_t k = k0; k < k0 + block && k <= n / 2; k++, m++)
			want += (2 * k == n ? 0.5 : 1) * lambda[k * (N / n)] * dt;
		want /= (double)m;
		z = (pt[b].val - want) / (want * mob_estimate_psd_relerr(MOB_WINDOW_NONE, m));
		chi2 += z * z;
	}
	ck_assert_msg(chi2 >= gsl_cdf_chisq_Pinv(0.005, (double)np) &&
			      chi2 <= gsl_cdf_chisq_Pinv(0.995, (double)np),
		      "%s seed %lu: periodogram chi2 = %g over %zu points", name,
		      seed, chi2, np);
	free(x);
	free(lambda);
	free(c);
	free(pt);
}

START_TEST(test_trap_path_rbc)
{
	check_trap_path("rbc", MOB_PERP, 1);
	check_trap_path("rbc", MOB_PAR, 2);
}
END_TEST

START_TEST(test_trap_path_wall)
{
	check_trap_path("wall", MOB_PERP, 3);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("simulate");
	TCase *emb = tcase_create("embedding");
	TCase *trap = tcase_create("trap");
	TCase *cov = tcase_create("free covariance");
	TCase *stat = tcase_create("statistics");

	tcase_add_test(emb, test_embed_matches_direct_sum);
	tcase_add_test(emb, test_embed_reports_negative_eigenvalue);
	tcase_add_test(emb, test_embed_clamps_rounding);
	tcase_add_test(emb, test_generation_is_the_recipe);
	tcase_add_test(emb, test_seed_reproducible);
	tcase_add_test(emb, test_seed_first_values_stable);
	tcase_add_test(emb, test_bad_options);
	tcase_set_timeout(trap, 300);
	tcase_add_test(trap, test_trap_spectrum_rbc);
	tcase_add_test(trap, test_trap_spectrum_guv_wall);
	tcase_add_test(trap, test_trap_wall_is_ou);
	tcase_add_test(trap, test_trap_equipartition);
	tcase_add_test(trap, test_trap_equipartition_unsteady);
	tcase_add_test(trap, test_trap_covariance_is_fourier_integral);
	tcase_set_timeout(cov, 300);
	tcase_add_test(cov, test_free_cov_rbc);
	tcase_add_test(cov, test_free_cov_guv_wall);
	tcase_add_test(cov, test_free_cov_few_msd_calls);
	tcase_set_timeout(stat, 300);
	tcase_add_test(stat, test_free_msd_rbc);
	tcase_add_test(stat, test_free_msd_wall);
	tcase_add_test(stat, test_free_msd_guv);
	tcase_add_test(stat, test_trap_path_rbc);
	tcase_add_test(stat, test_trap_path_wall);
	suite_add_tcase(s, emb);
	suite_add_tcase(s, trap);
	suite_add_tcase(s, cov);
	suite_add_tcase(s, stat);
	return mob_check_run(s);
}
