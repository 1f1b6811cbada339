/* simulate.c - exact Gaussian paths by circulant embedding (simulate.h).
 * FFTW3 does the transforms: a DCT-I (REDFT00) from covariance to
 * eigenvalues and back, a complex-to-real transform from the weighted
 * normal deviates to the path. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "alias.h"
#include "parts.h"
#include "simulate.h"

#define SIM_EPS DBL_EPSILON
#define SIM_PANEL 4.0     /* a free panel spans this factor in lag */
#define SIM_CHUNK 1024    /* points between looks at the cancel flag */

static int cancelled(volatile sig_atomic_t *cancel)
{
	return cancel && *cancel;
}

/* ---- circulant embedding ------------------------------------------------- */

static double largest(const double *lambda, size_t m)
{
	double big = -INFINITY;

	for (size_t j = 0; j <= m; j++)
		big = fmax(big, lambda[j]);
	return big;
}

static double smallest(const double *lambda, size_t m)
{
	double least = INFINITY;

	for (size_t j = 0; j <= m; j++)
		least = fmin(least, lambda[j]);
	return least;
}


/* out[0..m] = REDFT00 of in[0..m] (m >= 1); in and out may be equal. */
static int dct1(const double *in, double *out, size_t m)
{
	double *buf = fftw_malloc((m + 1) * sizeof *buf);
	fftw_plan plan;

	if (!buf)
		return MOB_SIM_ENOMEM;
	if (m == 1) {	/* FFTW wants a logical size 2(n - 1) > 0: n = 2 is fine */
		double a = in[0], b = in[1];

		out[0] = a + b;
		out[1] = a - b;
		fftw_free(buf);
		return 0;
	}
	plan = fftw_plan_r2r_1d((int)(m + 1), buf, buf, FFTW_REDFT00,
				FFTW_ESTIMATE);
	if (!plan) {
		fftw_free(buf);
		return MOB_SIM_ENOMEM;
	}
	memcpy(buf, in, (m + 1) * sizeof *buf);
	fftw_execute(plan);
	memcpy(out, buf, (m + 1) * sizeof *buf);
	fftw_destroy_plan(plan);
	fftw_free(buf);
	return 0;
}

double mob_simulate_embed_tol(const double *c, const double *cerr, size_t m)
{
	double sum = 0, lg = log2(2.0 * (double)m) + 1;

	for (size_t k = 0; k <= m; k++)
		sum += (cerr ? cerr[k] : 0) + 4 * SIM_EPS * lg * fabs(c[k]);
	return 2 * sum;
}

int mob_simulate_embed(const double *c, size_t m, double tol, double *lambda,
		       double *min_eig)
{
	int status;

	if (m < 1)
		return MOB_SIM_EDOM;
	status = dct1(c, lambda, m);
	if (status)
		return status;
	*min_eig = smallest(lambda, m);
	if (!(*min_eig >= -tol))
		return MOB_SIM_ENEGEIG;
	for (size_t j = 0; j <= m; j++)
		if (lambda[j] < 0)
			lambda[j] = 0;
	return 0;
}

int mob_simulate_covariance(const double *lambda, size_t N, double *c)
{
	int status = dct1(lambda, c, N / 2);

	for (size_t k = 0; !status && k <= N / 2; k++)
		c[k] /= (double)N;
	return status;
}

int mob_simulate_from_eigs(const double *lambda, size_t N, gsl_rng *r,
			   double *x, size_t n)
{
	size_t h = N / 2;
	fftw_complex *w = fftw_malloc((h + 1) * sizeof *w);
	double *y = fftw_malloc(N * sizeof *y), scale = 1 / sqrt((double)N);
	fftw_plan plan = NULL;

	if (w && y)
		plan = fftw_plan_dft_c2r_1d((int)N, w, y, FFTW_ESTIMATE);
	if (!plan) {
		fftw_free(w);
		fftw_free(y);
		return MOB_SIM_ENOMEM;
	}
	/* E|w_j|^2 = lambda_j, w_{N-j} = conj(w_j): x real with covariance
	 * (1/N) sum_j lambda_j e^{2 pi i j k/N}; 0 and N/2 are real */
	for (size_t j = 0; j <= h; j++) {
		double s = sqrt(lambda[j]);

		if (j == 0 || j == h) {
			w[j][0] = s * gsl_ran_gaussian_ziggurat(r, 1);
			w[j][1] = 0;
		} else {
			s *= M_SQRT1_2;
			w[j][0] = s * gsl_ran_gaussian_ziggurat(r, 1);
			w[j][1] = s * gsl_ran_gaussian_ziggurat(r, 1);
		}
	}
	fftw_execute(plan);
	for (size_t k = 0; k < n; k++)
		x[k] = scale * y[k];
	fftw_destroy_plan(plan);
	fftw_free(w);
	fftw_free(y);
	return 0;
}

/* ---- the free particle --------------------------------------------------- */

/* Delta(t) = 1 - MSD/(2 D0 t) of the model (R/z0 included), with its
 * error; GSL_ETOL of the FDT path keeps its honest error. */
static int delta_at(const mob_params *p, const mob_sim_opts *o, double t,
		    mob_result *d)
{
	mob_msd m;
	int status = mob_model_msd(p, o->dir, t, o->bending, o->model, &m);

	*d = m.delta;
	return status == GSL_ETOL ? GSL_SUCCESS : status;
}

/* Records the first failure (of a parallel loop) once. */
static void fail_once(int *status, mob_sim_info *info, int why, double x)
{
#pragma omp critical(mob_sim_fail)
	if (!*status) {
		*status = MOB_SIM_ETHEORY;
		info->theory_status = why;
		info->fail_x = x;
	}
}

/* F[k] = k Delta(k dt), k = 0 .. m + 1, and its error. */
static int free_F(const mob_params *p, const mob_sim_opts *o, size_t m,
		  double *F, double *Ferr, mob_sim_info *info,
		  volatile sig_atomic_t *cancel)
{
	int status = 0;
	long last = (long)m + 1;

	F[0] = Ferr[0] = 0;
#pragma omp parallel for schedule(dynamic, SIM_CHUNK)
	for (long k = 1; k <= last; k++) {
		mob_result d = { 0, 0 };
		double t = (double)k * o->dt;
		int why;

		if (status || ((k & (SIM_CHUNK - 1)) == 0 && cancelled(cancel)))
			continue;
		why = delta_at(p, o, t, &d);
		if (why)
			fail_once(&status, info, why, t);
		F[k] = (double)k * d.val;
		Ferr[k] = (double)k * (d.err + SIM_EPS * fabs(d.val));
	}
	if (!status && cancelled(cancel))
		return MOB_SIM_ECANCEL;
	return status;
}

/* c(k) at the lags lo .. m (lo >= 2) from a few evaluations, with its
 * error bound in cerr; defined below the Chebyshev panels it uses. */
static int free_cov_panels(const mob_params *p, const mob_sim_opts *o,
			   size_t lo, size_t m, double *c, double *cerr,
			   mob_sim_info *info, volatile sig_atomic_t *cancel);

/* c(k) of F[k-1 .. k+1] (MSD(k dt) = 2 D0 dt (k - F_k): the linear
 * part's second difference is 2 at k = 0, MSD being even, and 0 beyond,
 * exactly), and its error from theirs and the rounding of the sum. */
static double cov_of_F(const double F[3], const double Ferr[3], double d0dt,
		       int at_zero, double *err)
{
	double c = d0dt * ((at_zero ? 2 : 0) - (F[2] - 2 * F[1] + F[0]));

	*err = d0dt * (Ferr[2] + 2 * Ferr[1] + Ferr[0] +
		       4 * SIM_EPS * (fabs(F[2]) + 2 * fabs(F[1]) + fabs(F[0]))) +
	       4 * SIM_EPS * fabs(c);
	return c;
}

/* The lags below this are computed from the msd at each lag; above, c
 * is interpolated (free_cov_panels). */
#define SIM_FREE_DIRECT 64

int mob_simulate_free_cov(const mob_params *p, const mob_sim_opts *o,
			  size_t m, double *c, double *cerr,
			  mob_sim_info *info,
			  volatile sig_atomic_t *cancel)
{
	size_t nd = m < SIM_FREE_DIRECT ? m : SIM_FREE_DIRECT - 1;
	double F[SIM_FREE_DIRECT + 1], Ferr[SIM_FREE_DIRECT + 1];
	double d0dt = mob_D0(p) * o->dt;
	int status = free_F(p, o, nd, F, Ferr, info, cancel);

	info->msd_calls = nd + 1;
	info->interp_err = 0;
	for (size_t k = 0; !status && k <= nd; k++) {
		size_t km = k ? k - 1 : 1;
		double f3[3] = { F[km], F[k], F[k + 1] };
		double e3[3] = { Ferr[km], Ferr[k], Ferr[k + 1] }, e;

		c[k] = cov_of_F(f3, e3, d0dt, k == 0, &e);
		if (cerr)
			cerr[k] = e;
	}
	if (!status && m > nd)
		status = free_cov_panels(p, o, nd + 1, m, c, cerr, info, cancel);
	return status;
}

/* ---- the trapped bead ---------------------------------------------------- */

size_t mob_simulate_trap_size(const mob_params *p, const mob_sim_opts *o)
{
	double tau = 1 / (p->K * mob_mu0(p) * mob_wall_mobility(p, o->dir));
	double want = fmax(2.0 * (double)o->n,
			   (double)o->n + 64 * tau / o->dt);
	/* the rbc tail wraps by < 4e-4 at dt = 10 us */
	size_t N = (size_t)1 << 16;

	while ((double)N < want && N < (size_t)MOB_SIM_MAX_FFT)
		N *= 2;
	return N;
}

int mob_simulate_trap_eigs(const mob_params *p, const mob_sim_opts *o,
			   size_t N, double *lambda, mob_sim_info *info,
			   volatile sig_atomic_t *cancel)
{
	mob_alias a;
	int status = mob_alias_init(&a, p, o->dir, o->model, p->K, o->dt);

	info->spec_relerr = 0;
	if (!status)
		status = mob_alias_grid(&a, N, lambda, &info->spec_relerr,
					cancel);
	if (status == -1)
		return MOB_SIM_ECANCEL;
	if (status) {
		info->theory_status = status;
		info->fail_x = 0;
		return MOB_SIM_ETHEORY;
	}
	for (size_t j = 0; j <= N / 2; j++)
		lambda[j] /= o->dt;
	return 0;
}

/* ---- the free increments at long lags ----------------------------------- */

/* c(kappa) for real kappa >= 2 from the msd at (kappa - 1, kappa, kappa
 * + 1) dt: the smooth function whose values at whole kappa are c(k). */
static int cov_node(const mob_params *p, const mob_sim_opts *o, double kappa,
		    double *c, double *err)
{
	double F[3], Ferr[3];

	for (int i = 0; i < 3; i++) {
		double k = kappa + i - 1;
		mob_result d = { 0, 0 };
		int status = delta_at(p, o, k * o->dt, &d);

		if (status)
			return status;
		F[i] = k * d.val;
		Ferr[i] = k * (d.err + SIM_EPS * fabs(d.val));
	}
	*c = cov_of_F(F, Ferr, mob_D0(p) * o->dt, 0, err);
	return GSL_SUCCESS;
}

/* The panels' nodes, all of them evaluated in one parallel loop; each
 * panel's error is its nodes' largest plus the measured interpolation
 * error (mob_alias_cheb_half_error). */
static int fit_cov_panels(const mob_params *p, const mob_sim_opts *o,
			  mob_alias_cheb *panel, int np, mob_sim_info *info,
			  volatile sig_atomic_t *cancel)
{
	long nodes = (long)np * (MOB_ALIAS_CHEB + 1);
	double *nerr = malloc((size_t)nodes * sizeof *nerr);
	int status = nerr ? 0 : MOB_SIM_ENOMEM;

#pragma omp parallel for schedule(dynamic)
	for (long q = 0; q < (status ? 0 : nodes); q++) {
		mob_alias_cheb *c = &panel[q / (MOB_ALIAS_CHEB + 1)];
		int i = (int)(q % (MOB_ALIAS_CHEB + 1)), why;
		double kappa = exp(mob_alias_cheb_node(c, i));

		if (status || cancelled(cancel))
			continue;
		why = cov_node(p, o, kappa, &c->v[i], &nerr[q]);
		if (why)
			fail_once(&status, info, why, kappa * o->dt);
	}
	info->msd_calls += 3 * (size_t)nodes;
	for (int k = 0; !status && k < np; k++) {
		panel[k].err = mob_alias_cheb_half_error(&panel[k]);
		for (int i = 0; i <= MOB_ALIAS_CHEB; i++)
			panel[k].err = fmax(panel[k].err, nerr[k * (MOB_ALIAS_CHEB + 1) + i]);
		info->interp_err = fmax(info->interp_err, panel[k].err);
	}
	free(nerr);
	if (!status && cancelled(cancel))
		return MOB_SIM_ECANCEL;
	return status;
}

/* c is smooth in u = ln kappa: the msd continues analytically from t > 0
 * into Re t > 0 (the time-domain integrals of timedomain.h converge
 * there; the FDT's mobility is analytic off the imaginary frequency
 * axis), so the singularities of c lie near |Im u| = pi/2, as the trap's
 * spectrum's do in ln omega, and panels of a factor SIM_PANEL in kappa
 * are interpolated at rounding by MOB_ALIAS_CHEB + 1 Chebyshev nodes (the
 * half interpolant it is measured against at ~1e-11).  A path of 1e6
 * samples costs ~700 evaluations of the msd, not 1e6. */
static int free_cov_panels(const mob_params *p, const mob_sim_opts *o,
			   size_t lo, size_t m, double *c, double *cerr,
			   mob_sim_info *info, volatile sig_atomic_t *cancel)
{
	double u0 = log((double)lo), span = log((double)m) - u0;
	int np = (int)ceil(span / log(SIM_PANEL));
	mob_alias_cheb *panel;
	int status;

	np = np < 1 ? 1 : np;
	panel = malloc((size_t)np * sizeof *panel);
	if (!panel)
		return MOB_SIM_ENOMEM;
	for (int k = 0; k < np; k++)
		mob_alias_cheb_init(&panel[k], u0 + span * k / np,
				    u0 + span * (k + 1) / np);
	status = fit_cov_panels(p, o, panel, np, info, cancel);
#pragma omp parallel for schedule(static)
	for (size_t k = lo; k <= (status ? 0 : m); k++) {
		double u = log((double)k);
		int q = (int)floor((u - u0) / span * np);
		const mob_alias_cheb *pk = &panel[q < 0 ? 0 : q >= np ? np - 1 : q];

		c[k] = mob_alias_cheb_eval(pk, u, 1);
		if (cerr)
			cerr[k] = pk->err;
	}
	free(panel);
	return status;
}

/* ---- a path -------------------------------------------------------------- */

/* The increments' covariance embedded and the path summed from x_0 = 0. */
static int simulate_free(const mob_params *p, const mob_sim_opts *o,
			 gsl_rng *r, double *x, mob_sim_info *info,
			 volatile sig_atomic_t *cancel)
{
	size_t m = o->n - 1;
	double *c = malloc((m + 1) * sizeof *c);
	double *cerr = malloc((m + 1) * sizeof *cerr);
	double *lambda = malloc((m + 1) * sizeof *lambda);
	int status = c && cerr && lambda ? 0 : MOB_SIM_ENOMEM;

	if (!status)
		status = mob_simulate_free_cov(p, o, m, c, cerr, info, cancel);
	if (!status) {
		info->N = 2 * m;
		info->var_theory = c[0];
		info->eig_tol = mob_simulate_embed_tol(c, cerr, m);
		status = mob_simulate_embed(c, m, info->eig_tol, lambda,
					    &info->min_eig);
		info->max_eig = largest(lambda, m);
	}
	if (!status)
		status = mob_simulate_from_eigs(lambda, 2 * m, r, x + 1, m);
	if (!status) {
		info->var_embedded = c[0];
		x[0] = 0;
		for (size_t k = 1; k < o->n; k++)
			x[k] += x[k - 1];
	}
	free(c);
	free(cerr);
	free(lambda);
	return status;
}

/* C_N(k) = (1/N) sum_j lambda_j e^{2 pi i jk/N} at one lag, directly
 * (jk reduced mod N, so the cosines are exact to rounding). */
static double covariance_at(const double *lambda, size_t N, size_t k)
{
	size_t h = N / 2;
	double sum = 0;

#pragma omp parallel for schedule(static) reduction(+:sum)
	for (size_t j = 1; j < h; j++)
		sum += 2 * lambda[j] *
		       cos(2 * M_PI * (double)((j * k) % N) / (double)N);
	sum += lambda[0] + ((k & 1) ? -lambda[h] : lambda[h]);
	return sum / (double)N;
}

/* The wrap-around estimate: |C_N| at lags N/2 - N/16 .. N/2, where
 * C_N ~ 2 C, relative to var. */
static double wrap_estimate(const double *lambda, size_t N, double var)
{
	static const size_t back[] = { 0, 64, 32, 16 };
	double w = 0;

	for (size_t i = 0; i < sizeof back / sizeof back[0]; i++)
		w = fmax(w, fabs(covariance_at(lambda, N, N / 2 -
						(back[i] ? N / back[i] : 0))));
	return w / var;
}

static int simulate_trap(const mob_params *p, const mob_sim_opts *o,
			 gsl_rng *r, double *x, mob_sim_info *info,
			 volatile sig_atomic_t *cancel)
{
	size_t N = mob_simulate_trap_size(p, o);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	int status = lambda && N >= o->n ? 0 : MOB_SIM_ENOMEM;

	info->N = N;
	info->var_theory = MOB_KB * p->T / p->K;
	if (!status)
		status = mob_simulate_trap_eigs(p, o, N, lambda, info, cancel);
	if (!status) {
		info->min_eig = smallest(lambda, N / 2);
		info->max_eig = largest(lambda, N / 2);
		info->eig_tol = 0;
		if (!(info->min_eig >= 0))
			status = MOB_SIM_ENEGEIG;
	}
	if (!status) {
		info->var_embedded = covariance_at(lambda, N, 0);
		info->wrap_relerr = wrap_estimate(lambda, N, info->var_theory);
		status = mob_simulate_from_eigs(lambda, N, r, x, o->n);
	}
	free(lambda);
	return status;
}

int mob_simulate(const mob_params *p, const mob_sim_opts *o, double *x,
		 mob_sim_info *info, volatile sig_atomic_t *cancel)
{
	gsl_rng *r;
	int status;

	memset(info, 0, sizeof *info);
	if (o->n < 2 || o->n > (size_t)MOB_SIM_MAX_N || !(o->dt > 0) ||
	    !isfinite(o->dt) || o->seed < 1 || o->seed > 4294967295UL ||
	    (o->trap && !(p->K > 0 && isfinite(p->K))))
		return MOB_SIM_EDOM;
	r = gsl_rng_alloc(gsl_rng_mt19937);
	if (!r)
		return MOB_SIM_ENOMEM;
	gsl_rng_set(r, o->seed);
	status = o->trap ? simulate_trap(p, o, r, x, info, cancel)
			 : simulate_free(p, o, r, x, info, cancel);
	gsl_rng_free(r);
	return status;
}
