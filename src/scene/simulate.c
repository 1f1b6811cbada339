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
#include <gsl/gsl_integration.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "parts.h"
#include "simulate.h"

#define SIM_EPS DBL_EPSILON
#define SIM_IMAGES 32     /* aliased images of S - L summed one by one */
#define SIM_CHEB 32       /* Chebyshev intervals of the image sum */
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

/* What the aliased spectrum is built from: the Lorentzian L of a bead of
 * constant mobility mu_h in the trap (the OU process) and S - L. */
typedef struct trap_spec {
	const mob_params *p;
	const mob_sim_opts *o;
	double kT, K, mu_h, gamma, Omega;
} trap_spec;

/* mu_h: the steady mobility's limit at high frequency (mu0 for finite
 * moduli, the hard-wall value for infinite ones), where S ~ 2 kT mu_h/omega^2;
 * with inertia mu -> 0 and there is no Lorentzian to subtract. */
static int trap_spec_init(trap_spec *ts, const mob_params *p,
			  const mob_sim_opts *o)
{
	mob_mobility mob;
	double err;
	int status;

	ts->p = p;
	ts->o = o;
	ts->kT = MOB_KB * p->T;
	ts->K = p->K;
	ts->Omega = 2 * M_PI / o->dt;
	ts->mu_h = 0;
	if (!mob_model_has_inertia(o->model)) {
		double wh = 1e-3 * mob_model_highest_omega(p, o->model);

		status = mob_model_mobility(p, o->dir, wh, o->model, &mob);
		if (status)
			return status;
		ts->mu_h = mob_mu0(p) * creal(mob_model_mobility_ratio(&mob, &err));
	}
	ts->gamma = ts->K * ts->mu_h;
	return GSL_SUCCESS;
}

/* The OU spectrum sampled at dt, sum_m L(omega + m Omega), in closed form:
 * (kT/K) dt (1 - a^2)/|1 - a e^{-i omega dt}|^2, a = e^{-gamma dt}. */
static double lorentz_aliased(const trap_spec *ts, double omega)
{
	double dt = ts->o->dt, gd = ts->gamma * dt, a = exp(-gd);
	double s = sin(0.5 * omega * dt), em = expm1(-gd);

	if (ts->mu_h == 0)
		return 0;
	return ts->kT / ts->K * dt * -expm1(-2 * gd) / (em * em + 4 * a * s * s);
}

/* D = S - L at omega > 0, with the error of S. */
static int spec_diff(const trap_spec *ts, double omega, double *d,
		     double *err)
{
	mob_psd q;
	int status = mob_model_psd(ts->p, ts->o->dir, omega, ts->K,
				   ts->o->model, &q);
	double L = ts->mu_h > 0 ? 2 * ts->kT * ts->mu_h /
				  (omega * omega + ts->gamma * ts->gamma) : 0;

	*d = q.psd.val - L;
	*err = q.psd.err + SIM_EPS * (fabs(q.psd.val) + L);
	return status;
}

/* D(e^u) e^u: the tail integral in u = ln omega, where D's features
 * are a decade or so wide; 0 beyond the theory's range (1e-3 of
 * mob_model_highest_omega, ~1e304 rad/s for rbc). */
static double diff_integrand(double u, void *v)
{
	const trap_spec *ts = v;
	double omega = exp(u), d, e;

	if (omega > 1e-3 * mob_model_highest_omega(ts->p, ts->o->model))
		return 0;
	return spec_diff(ts, omega, &d, &e) ? NAN : d * omega;
}

/* sum_{m > SIM_IMAGES} D(omega_0 + m Omega) as the midpoint rule's
 * integral (1/Omega) int_{omega_0 + (M + 1/2) Omega}^inf D, with the
 * quadrature's error and the rule's, f'/24 at the edge (Euler-Maclaurin;
 * f' from the last two images).  The integral runs over 16 decades (D
 * falls as omega^-3 or faster: what is beyond is 1e-32 of it), adaptive
 * Gauss-Kronrod in ln omega. */
static int image_tail(const trap_spec *ts, double omega0, double last,
		      double before, double *sum, double *err)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
	gsl_function F = { diff_integrand, (void *)ts };
	double a = log(omega0 + (SIM_IMAGES + 0.5) * ts->Omega), v = 0, e = 0;
	/* absolute: 1e-10 of the tail of the bulk's S, 2 kT mu0/omega */
	double tol = 1e-10 * 2 * ts->kT * mob_mu0(ts->p) / exp(a);
	int status;

	if (!w)
		return GSL_ENOMEM;
	status = gsl_integration_qag(&F, a, a + 16 * M_LN10, tol, 1e-8, 200,
				     GSL_INTEG_GAUSS21, w, &v, &e);
	gsl_integration_workspace_free(w);
	if (status == GSL_EROUND || status == GSL_EMAXITER)
		status = GSL_SUCCESS;	/* the estimate e says how good */
	*sum = v / ts->Omega;
	*err = e / ts->Omega + fabs(last - before) / 24;
	return isfinite(v) ? status : GSL_EDOM;
}

/* The images m = 1 .. SIM_IMAGES of D at the baseband omega on both
 * sides, then the rest by image_tail; the sum and its error. */
static int image_sum(const trap_spec *ts, double omega, double *sum,
		     double *err)
{
	double s = 0, e = 0, prev[2] = { 0, 0 }, last[2] = { 0, 0 };

	for (int m = 1; m <= SIM_IMAGES; m++) {
		for (int side = 0; side < 2; side++) {
			double w = m * ts->Omega + (side ? -omega : omega), d, ed;
			int status = spec_diff(ts, w, &d, &ed);

			if (status)
				return status;
			s += d;
			e += ed;
			prev[side] = last[side];
			last[side] = d;
		}
	}
	for (int side = 0; side < 2; side++) {
		double t, et;
		int status = image_tail(ts, side ? -omega : omega, last[side],
					prev[side], &t, &et);

		if (status)
			return status;
		s += t;
		e += et;
	}
	*sum = s;
	*err = e;
	return GSL_SUCCESS;
}

/* A Chebyshev interpolant over [lo, hi]: values at the SIM_CHEB + 1
 * points of the second kind, evaluated by the barycentric formula
 * (stride 2: the interpolant on every other point), and a bound on its
 * error. */
typedef struct cheb {
	double lo, hi, v[SIM_CHEB + 1], err;
	double x[SIM_CHEB + 1];  /* cos(pi i/SIM_CHEB), the nodes on [-1, 1] */
} cheb;

static void cheb_init(cheb *c, double lo, double hi)
{
	c->lo = lo;
	c->hi = hi;
	for (int i = 0; i <= SIM_CHEB; i++)
		c->x[i] = cos(M_PI * i / SIM_CHEB);
}

static double cheb_node(const cheb *c, int i)
{
	return c->lo + 0.5 * (c->hi - c->lo) * (1 + c->x[i]);
}

static double cheb_eval(const cheb *c, double x, int stride)
{
	double u = (2 * x - c->lo - c->hi) / (c->hi - c->lo), num = 0, den = 0;
	int last = SIM_CHEB / stride;

	for (int k = 0; k <= last; k++) {
		int i = k * stride;
		double xi = c->x[i], w = (k & 1) ? -1 : 1;

		if (k == 0 || k == last)
			w *= 0.5;
		if (u == xi)
			return c->v[i];
		num += w / (u - xi) * c->v[i];
		den += w / (u - xi);
	}
	return num / den;
}

/* The full interpolant against the half one at the points the half one
 * leaves out: an overestimate of the full one's error (for a function
 * analytic in a Bernstein ellipse of parameter rho the errors go as
 * rho^-32 and rho^-16). */
static double cheb_half_error(const cheb *c)
{
	double e = 0;

	for (int i = 1; i < SIM_CHEB; i += 2)
		e = fmax(e, fabs(c->v[i] - cheb_eval(c, cheb_node(c, i), 2)));
	return e;
}

/* The image sum over the baseband [0, Omega/2]: smooth there (the
 * nearest singularity, the cusp of S at 0 seen from the image m = 1, is
 * at Omega, half the interval away: rho = 3 + sqrt 8). */
static int cheb_fit_images(const trap_spec *ts, cheb *c)
{
	double tail = 0;

	cheb_init(c, 0, 0.5 * ts->Omega);
	for (int i = 0; i <= SIM_CHEB; i++) {
		double e;
		int status = image_sum(ts, cheb_node(c, i), &c->v[i], &e);

		if (status)
			return status;
		tail = fmax(tail, e);
	}
	c->err = tail + cheb_half_error(c);
	return GSL_SUCCESS;
}

/* D itself over the baseband above SIM_DIRECT grid steps, in panels of a
 * factor SIM_PANEL in omega, interpolated in u = ln omega: every
 * singularity of S (the trap's poles, the membrane's and the bulk's
 * branch points) lies on the imaginary omega axis, so at Im u = +-pi/2,
 * which makes rho ~ 4.7 for panels of a factor 4: the 33-point
 * interpolant is at rounding, the 17-point one it is measured against
 * at ~1e-11 of the panel's values.  So the 1e6 grid points of a long
 * path cost ~400 evaluations of the theory, not 1e6. */
#define SIM_DIRECT 64
#define SIM_PANEL 4.0

typedef struct baseband {
	double u0, du;       /* panels start at u0, each du wide */
	int npanels;
	cheb *panel;
	double err;          /* the largest error of a panel, of D */
} baseband;

static int cheb_fit_panel(const trap_spec *ts, cheb *c)
{
	double perr = 0;

	for (int i = 0; i <= SIM_CHEB; i++) {
		double e;
		int status = spec_diff(ts, exp(cheb_node(c, i)), &c->v[i], &e);

		if (status)
			return status;
		perr = fmax(perr, e);
	}
	c->err = perr + cheb_half_error(c);
	return GSL_SUCCESS;
}

static int baseband_fit(const trap_spec *ts, double w_lo, double w_hi,
			baseband *b)
{
	b->u0 = log(w_lo);
	b->du = log(SIM_PANEL);
	b->npanels = (int)ceil((log(w_hi) - b->u0) / b->du);
	if (b->npanels < 1)
		b->npanels = 1;
	b->panel = malloc((size_t)b->npanels * sizeof *b->panel);
	b->err = 0;
	if (!b->panel)
		return GSL_ENOMEM;
	for (int k = 0; k < b->npanels; k++) {
		cheb *c = &b->panel[k];
		int status;

		cheb_init(c, b->u0 + k * b->du, b->u0 + (k + 1) * b->du);
		status = cheb_fit_panel(ts, c);
		if (status)
			return status;
		b->err = fmax(b->err, c->err);
	}
	return GSL_SUCCESS;
}

static double baseband_eval(const baseband *b, double omega)
{
	double u = log(omega);
	int k = (int)floor((u - b->u0) / b->du);

	k = k < 0 ? 0 : k >= b->npanels ? b->npanels - 1 : k;
	return cheb_eval(&b->panel[k], u, 1);
}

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

/* D at grid point j: one by one below SIM_DIRECT (S is continuous at
 * 0: the point 0 at a frequency far below any of the model's), from the
 * panels above; with its error. */
static int grid_diff(const trap_spec *ts, const baseband *b, long j,
		     double dw, double *d, double *err)
{
	if (j < SIM_DIRECT)
		return spec_diff(ts, j ? (double)j * dw : 1e-20 * dw, d, err);
	*d = baseband_eval(b, (double)j * dw);
	*err = b->err;
	return GSL_SUCCESS;
}

/* lambda_j = S_d(j dw)/dt, and the largest relative error so far. */
static int grid_point(const trap_spec *ts, const baseband *b,
		      const cheb *images, long j, double dw, double *lambda,
		      double *relerr)
{
	double d, e, s;
	int status = grid_diff(ts, b, j, dw, &d, &e);

	s = lorentz_aliased(ts, (double)j * dw) + d +
	    cheb_eval(images, (double)j * dw, 1);
	lambda[j] = s / ts->o->dt;
	*relerr = fmax(*relerr, (e + images->err) / fabs(s));
	return status;
}

int mob_simulate_trap_eigs(const mob_params *p, const mob_sim_opts *o,
			   size_t N, double *lambda, mob_sim_info *info,
			   volatile sig_atomic_t *cancel)
{
	trap_spec ts;
	cheb images;
	baseband bb = { 0, 0, 0, NULL, 0 };
	int status = trap_spec_init(&ts, p, o);
	double dw = ts.Omega / (double)N, relerr = 0;
	long h = (long)(N / 2);

	if (!status)
		status = cheb_fit_images(&ts, &images);
	if (!status && h > SIM_DIRECT)
		status = baseband_fit(&ts, SIM_DIRECT * dw, (double)h * dw, &bb);
	if (!status && cancelled(cancel))
		status = MOB_SIM_ECANCEL;
	/* the theory is called below SIM_DIRECT only, before the loop
	 * over the panels, which cannot fail */
	for (long j = 0; !status && j <= h && j < SIM_DIRECT; j++)
		status = grid_point(&ts, &bb, &images, j, dw, lambda, &relerr);
#pragma omp parallel for schedule(static) reduction(max:relerr)
	for (long j = SIM_DIRECT; j <= (status ? -1 : h); j++)
		grid_point(&ts, &bb, &images, j, dw, lambda, &relerr);
	free(bb.panel);
	info->spec_relerr = relerr;
	if (status == MOB_SIM_ECANCEL)
		return status;
	if (status) {
		info->theory_status = status;
		info->fail_x = 0;
		return MOB_SIM_ETHEORY;
	}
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
 * error (cheb_half_error). */
static int fit_cov_panels(const mob_params *p, const mob_sim_opts *o,
			  cheb *panel, int np, mob_sim_info *info,
			  volatile sig_atomic_t *cancel)
{
	long nodes = (long)np * (SIM_CHEB + 1);
	double *nerr = malloc((size_t)nodes * sizeof *nerr);
	int status = nerr ? 0 : MOB_SIM_ENOMEM;

#pragma omp parallel for schedule(dynamic)
	for (long q = 0; q < (status ? 0 : nodes); q++) {
		cheb *c = &panel[q / (SIM_CHEB + 1)];
		int i = (int)(q % (SIM_CHEB + 1)), why;
		double kappa = exp(cheb_node(c, i));

		if (status || cancelled(cancel))
			continue;
		why = cov_node(p, o, kappa, &c->v[i], &nerr[q]);
		if (why)
			fail_once(&status, info, why, kappa * o->dt);
	}
	info->msd_calls += 3 * (size_t)nodes;
	for (int k = 0; !status && k < np; k++) {
		panel[k].err = cheb_half_error(&panel[k]);
		for (int i = 0; i <= SIM_CHEB; i++)
			panel[k].err = fmax(panel[k].err, nerr[k * (SIM_CHEB + 1) + i]);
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
 * are interpolated at rounding by SIM_CHEB + 1 Chebyshev nodes (the
 * half interpolant it is measured against at ~1e-11).  A path of 1e6
 * samples costs ~700 evaluations of the msd, not 1e6. */
static int free_cov_panels(const mob_params *p, const mob_sim_opts *o,
			   size_t lo, size_t m, double *c, double *cerr,
			   mob_sim_info *info, volatile sig_atomic_t *cancel)
{
	double u0 = log((double)lo), span = log((double)m) - u0;
	int np = (int)ceil(span / log(SIM_PANEL));
	cheb *panel;
	int status;

	np = np < 1 ? 1 : np;
	panel = malloc((size_t)np * sizeof *panel);
	if (!panel)
		return MOB_SIM_ENOMEM;
	for (int k = 0; k < np; k++)
		cheb_init(&panel[k], u0 + span * k / np, u0 + span * (k + 1) / np);
	status = fit_cov_panels(p, o, panel, np, info, cancel);
#pragma omp parallel for schedule(static)
	for (size_t k = lo; k <= (status ? 0 : m); k++) {
		double u = log((double)k);
		int q = (int)floor((u - u0) / span * np);
		const cheb *pk = &panel[q < 0 ? 0 : q >= np ? np - 1 : q];

		c[k] = cheb_eval(pk, u, 1);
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
