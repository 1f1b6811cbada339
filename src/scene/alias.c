/* alias.c - the theory's spectrum folded by sampling (alias.h): the
 * Lorentzian's fold in closed form, the rest image by image and as an
 * integral beyond, interpolated where it is smooth. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "alias.h"
#include "parts.h"

#define ALIAS_EPS DBL_EPSILON
#define ALIAS_IMAGES 32   /* aliased images of D summed one by one */
#define ALIAS_CHEB MOB_ALIAS_CHEB

/* mu_h: the steady mobility's limit at high frequency (mu0 for finite
 * moduli, the hard-wall value for infinite ones), where S ~ 2 kT mu_h/omega^2;
 * with inertia mu -> 0 and there is no Lorentzian to subtract. */
static int high_mobility(mob_alias *a)
{
	mob_mobility mob;
	double err, wh;
	int status;

	a->mu_h = 0;
	if (mob_model_has_inertia(a->model))
		return GSL_SUCCESS;
	wh = 1e-3 * mob_model_highest_omega(&a->p, a->model);
	status = mob_model_mobility(&a->p, a->dir, wh, a->model, &mob);
	if (status)
		return status;
	a->mu_h = mob_mu0(&a->p) * creal(mob_model_mobility_ratio(&mob, &err));
	return GSL_SUCCESS;
}

/* The OU spectrum sampled at dt, sum_m L(omega + m Omega), in closed form:
 * (kT/K) dt (1 - a^2)/|1 - a e^{-i omega dt}|^2, a = e^{-gamma dt}; for
 * K = 0 (free) 2 kT mu_h (dt/2)^2/sin^2(omega dt/2). */
static double lorentz_aliased(const mob_alias *al, double omega)
{
	double dt = al->dt, s = sin(0.5 * omega * dt);

	if (al->mu_h == 0)
		return 0;
	if (al->K == 0)	/* sum 1/(x + m pi)^2 = 1/sin^2 x */
		return 2 * al->kT * al->mu_h * 0.25 * dt * dt / (s * s);
	return al->lz_num / (al->lz_em * al->lz_em + 4 * al->lz_a * s * s);
}

/* The constants of lorentz_aliased: a = e^{-gamma dt}, em = a - 1 and
 * the numerator (kT/K) dt (1 - a^2). */
static void lorentz_init(mob_alias *al)
{
	double gd = al->gamma * al->dt;

	al->lz_a = exp(-gd);
	al->lz_em = expm1(-gd);
	al->lz_num = al->K > 0 ? al->kT / al->K * al->dt * -expm1(-2 * gd) : 0;
}

/* D = S - L at omega > 0, with the error of S. */
static int spec_diff(const mob_alias *a, double omega, double *d, double *err)
{
	mob_psd q;
	int status = mob_model_psd(&a->p, a->dir, omega, a->K, a->model, &q);
	double L = a->mu_h > 0 ? 2 * a->kT * a->mu_h /
				 (omega * omega + a->gamma * a->gamma) : 0;

	*d = q.psd.val - L;
	*err = q.psd.err + ALIAS_EPS * (fabs(q.psd.val) + L);
	return status;
}

/* D(e^u) e^u: the tail integral in u = ln omega, where D's features
 * are a decade or so wide; 0 beyond the theory's range (1e-3 of
 * mob_model_highest_omega, ~1e304 rad/s for rbc). */
static double diff_integrand(double u, void *v)
{
	const mob_alias *a = v;
	double omega = exp(u), d, e;

	if (omega > 1e-3 * mob_model_highest_omega(&a->p, a->model))
		return 0;
	return spec_diff(a, omega, &d, &e) ? NAN : d * omega;
}

/* sum_{m > ALIAS_IMAGES} D(omega_0 + m Omega) as the midpoint rule's
 * integral (1/Omega) int_{omega_0 + (M + 1/2) Omega}^inf D, with the
 * quadrature's error and the rule's, f'/24 at the edge (Euler-Maclaurin;
 * f' from the last two images).  The integral runs over 16 decades (D
 * falls as omega^-3 or faster: what is beyond is 1e-32 of it), adaptive
 * Gauss-Kronrod in ln omega. */
static int image_tail(const mob_alias *al, double omega0, double last,
		      double before, double *sum, double *err)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
	gsl_function F = { diff_integrand, (void *)al };
	double a = log(omega0 + (ALIAS_IMAGES + 0.5) * al->Omega), v = 0, e = 0;
	/* absolute: 1e-10 of the tail of the bulk's S, 2 kT mu0/omega */
	double tol = 1e-10 * 2 * al->kT * mob_mu0(&al->p) / exp(a);
	int status;

	if (!w)
		return GSL_ENOMEM;
	status = gsl_integration_qag(&F, a, a + 16 * M_LN10, tol, 1e-8, 200,
				     GSL_INTEG_GAUSS21, w, &v, &e);
	gsl_integration_workspace_free(w);
	if (status == GSL_EROUND || status == GSL_EMAXITER)
		status = GSL_SUCCESS;	/* the estimate e says how good */
	*sum = v / al->Omega;
	*err = e / al->Omega + fabs(last - before) / 24;
	return isfinite(v) ? status : GSL_EDOM;
}

/* The images m = 1 .. ALIAS_IMAGES of D at the baseband omega on both
 * sides, then the rest by image_tail; the sum and its error. */
static int image_sum(const mob_alias *a, double omega, double *sum,
		     double *err)
{
	double s = 0, e = 0, prev[2] = { 0, 0 }, last[2] = { 0, 0 };

	for (int m = 1; m <= ALIAS_IMAGES; m++) {
		for (int side = 0; side < 2; side++) {
			double w = m * a->Omega + (side ? -omega : omega), d, ed;
			int status = spec_diff(a, w, &d, &ed);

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
		int status = image_tail(a, side ? -omega : omega, last[side],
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

/* ---- Chebyshev interpolants ---------------------------------------------- */

void mob_alias_cheb_init(mob_alias_cheb *c, double lo, double hi)
{
	c->lo = lo;
	c->hi = hi;
	for (int i = 0; i <= ALIAS_CHEB; i++)
		c->x[i] = cos(M_PI * i / ALIAS_CHEB);
}

double mob_alias_cheb_node(const mob_alias_cheb *c, int i)
{
	return c->lo + 0.5 * (c->hi - c->lo) * (1 + c->x[i]);
}

/* The barycentric formula on every stride-th node (stride 2: the
 * interpolant on every other point). */
double mob_alias_cheb_eval(const mob_alias_cheb *c, double x, int stride)
{
	double u = (2 * x - c->lo - c->hi) / (c->hi - c->lo), num = 0, den = 0;
	int last = ALIAS_CHEB / stride;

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
double mob_alias_cheb_half_error(const mob_alias_cheb *c)
{
	double e = 0;

	for (int i = 1; i < ALIAS_CHEB; i += 2)
		e = fmax(e, fabs(c->v[i] - mob_alias_cheb_eval(c, mob_alias_cheb_node(c, i), 2)));
	return e;
}

/* The image sum over the baseband [0, Omega/2]: smooth there (the
 * nearest singularity, the cusp of S at 0 seen from the image m = 1, is
 * at Omega, half the interval away: rho = 3 + sqrt 8). */
static int cheb_fit_images(const mob_alias *a, mob_alias_cheb *c)
{
	double tail = 0;

	mob_alias_cheb_init(c, 0, 0.5 * a->Omega);
	for (int i = 0; i <= ALIAS_CHEB; i++) {
		double e;
		int status = image_sum(a, mob_alias_cheb_node(c, i), &c->v[i], &e);

		if (status)
			return status;
		tail = fmax(tail, e);
	}
	c->err = tail + mob_alias_cheb_half_error(c);
	return GSL_SUCCESS;
}

int mob_alias_init(mob_alias *a, const mob_params *p, mob_dir dir,
		   mob_model_kind model, double K, double dt)
{
	int status;

	a->p = *p;
	a->dir = dir;
	a->model = model;
	a->K = K;
	a->dt = dt;
	a->Omega = 2 * M_PI / dt;
	a->kT = MOB_KB * p->T;
	if (!(K >= 0 && isfinite(K) && dt > 0 && isfinite(dt)))
		return GSL_EDOM;
	status = high_mobility(a);
	a->gamma = K * a->mu_h;
	lorentz_init(a);
	return status ? status : cheb_fit_images(a, &a->images);
}

int mob_alias_psd(const mob_alias *a, double omega, double *s, double *err)
{
	double d, e;
	int status = spec_diff(a, omega > 0 ? omega : 1e-20 * a->Omega, &d, &e);

	*s = lorentz_aliased(a, omega) + d + mob_alias_cheb_eval(&a->images, omega, 1);
	*err = e + a->images.err + ALIAS_EPS * fabs(*s);
	return status;
}

/* ---- a dense grid -------------------------------------------------------- */

/* D itself over the baseband above MOB_ALIAS_DIRECT grid steps, in
 * panels of a factor ALIAS_PANEL in omega, interpolated in u = ln omega:
 * every singularity of S (the trap's poles, the membrane's and the
 * bulk's branch points) lies on the imaginary omega axis, so at Im u =
 * +-pi/2, which makes rho ~ 4.7 for panels of a factor 4: the 33-point
 * interpolant is at rounding, the 17-point one it is measured against
 * at ~1e-11 of the panel's values.  So the 1e6 grid points of a long
 * path cost ~400 evaluations of the theory, not 1e6. */
#define ALIAS_PANEL 4.0

typedef struct baseband {
	double u0, du;       /* panels start at u0, each du wide */
	int npanels;
	mob_alias_cheb *panel;
	double err;          /* the largest error of a panel, of D */
} baseband;

static int cheb_fit_panel(const mob_alias *a, mob_alias_cheb *c)
{
	double perr = 0;

	for (int i = 0; i <= ALIAS_CHEB; i++) {
		double e;
		int status = spec_diff(a, exp(mob_alias_cheb_node(c, i)), &c->v[i], &e);

		if (status)
			return status;
		perr = fmax(perr, e);
	}
	c->err = perr + mob_alias_cheb_half_error(c);
	return GSL_SUCCESS;
}

static int baseband_fit(const mob_alias *a, double w_lo, double w_hi,
			baseband *b)
{
	b->u0 = log(w_lo);
	b->du = log(ALIAS_PANEL);
	b->npanels = (int)ceil((log(w_hi) - b->u0) / b->du);
	if (b->npanels < 1)
		b->npanels = 1;
	b->panel = malloc((size_t)b->npanels * sizeof *b->panel);
	b->err = 0;
	if (!b->panel)
		return GSL_ENOMEM;
	for (int k = 0; k < b->npanels; k++) {
		mob_alias_cheb *c = &b->panel[k];
		int status;

		mob_alias_cheb_init(c, b->u0 + k * b->du, b->u0 + (k + 1) * b->du);
		status = cheb_fit_panel(a, c);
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
	return mob_alias_cheb_eval(&b->panel[k], u, 1);
}

/* D at grid point j: one by one below MOB_ALIAS_DIRECT (S is continuous
 * at 0: the point 0 at a frequency far below any of the model's), from
 * the panels above; with its error. */
static int grid_diff(const mob_alias *a, const baseband *b, long j,
		     double dw, double *d, double *err)
{
	if (j < MOB_ALIAS_DIRECT)
		return spec_diff(a, j ? (double)j * dw : 1e-20 * dw, d, err);
	*d = baseband_eval(b, (double)j * dw);
	*err = b->err;
	return GSL_SUCCESS;
}

/* s[j] = S_d(j dw), and the largest relative error so far. */
static int grid_point(const mob_alias *a, const baseband *b, long j,
		      double dw, double *s, double *relerr)
{
	double d, e;
	int status = grid_diff(a, b, j, dw, &d, &e);

	s[j] = lorentz_aliased(a, (double)j * dw) + d +
	       mob_alias_cheb_eval(&a->images, (double)j * dw, 1);
	*relerr = fmax(*relerr, (e + a->images.err) / fabs(s[j]));
	return status;
}

int mob_alias_grid(const mob_alias *a, size_t N, double *s, double *relerr,
		   volatile sig_atomic_t *cancel)
{
	baseband bb = { 0, 0, 0, NULL, 0 };
	double dw = a->Omega / (double)N, rel = 0;
	long h = (long)(N / 2);
	int status = 0;

	if (h > MOB_ALIAS_DIRECT)
		status = baseband_fit(a, MOB_ALIAS_DIRECT * dw, (double)h * dw,
				      &bb);
	if (!status && cancel && *cancel)
		status = -1;
	/* the theory is called below MOB_ALIAS_DIRECT only, before the
	 * loop over the panels, which cannot fail */
	for (long j = 0; !status && j <= h && j < MOB_ALIAS_DIRECT; j++)
		status = grid_point(a, &bb, j, dw, s, &rel);
#pragma omp parallel for schedule(static) reduction(max:rel)
	for (long j = MOB_ALIAS_DIRECT; j <= (status ? -1 : h); j++)
		grid_point(a, &bb, j, dw, s, &rel);
	free(bb.panel);
	*relerr = rel;
	return status;
}

/* The points' range: the smallest and largest omega. */
static void span(const double *omega, size_t n, double *lo, double *hi)
{
	*lo = INFINITY;
	*hi = 0;
	for (size_t i = 0; i < n; i++) {
		*lo = fmin(*lo, omega[i]);
		*hi = fmax(*hi, omega[i]);
	}
}

/* S_d at each point from D evaluated there. */
static int psd_direct(const mob_alias *a, const double *omega, size_t n,
		      double *s, double *relerr, size_t *bad)
{
	for (size_t i = 0; i < n; i++) {
		double e;
		int status = mob_alias_psd(a, omega[i], &s[i], &e);

		if (status) {
			*bad = i;
			return status;
		}
		*relerr = fmax(*relerr, e / fabs(s[i]));
	}
	return GSL_SUCCESS;
}

/* The Chebyshev coefficients coef[0..N] of c's interpolant, p(x) =
 * sum'' coef_k T_k(x) over the Lobatto nodes x_i = cos(pi i/N): coef_k
 * = (2/N) sum'' v_i cos(pi k i/N), '' halving the first and last terms. */
static void cheb_coeffs(const mob_alias_cheb *c, double *coef)
{
	for (int k = 0; k <= ALIAS_CHEB; k++) {
		double sum = 0;

		for (int i = 0; i <= ALIAS_CHEB; i++) {
			double t = c->v[i] * cos(M_PI * (double)((k * i) % (2 * ALIAS_CHEB)) /
						 ALIAS_CHEB);

			sum += i == 0 || i == ALIAS_CHEB ? 0.5 * t : t;
		}
		coef[k] = 2.0 / ALIAS_CHEB * sum;
	}
	coef[0] *= 0.5;
	coef[ALIAS_CHEB] *= 0.5;
}

/* The same interpolant as mob_alias_cheb_eval(c, x, 1) by Clenshaw's recurrence
 * over coef (no divisions: several times faster on many points). */
static double cheb_clenshaw(const mob_alias_cheb *c, const double *coef,
			    double x)
{
	double u = (2 * x - c->lo - c->hi) / (c->hi - c->lo), b1 = 0, b2 = 0;

	for (int k = ALIAS_CHEB; k >= 1; k--) {
		double b0 = coef[k] + 2 * u * b1 - b2;

		b2 = b1;
		b1 = b0;
	}
	return coef[0] + u * b1 - b2;
}

/* S_d at every point from the panels of D and the images, interpolated
 * by Clenshaw. */
static int psd_panels(const mob_alias *a, const baseband *bb,
		      const double *omega, size_t n, double *s,
		      double *relerr)
{
	double (*coef)[ALIAS_CHEB + 1] = malloc((size_t)(bb->npanels + 1) *
						sizeof *coef);
	double *icoef;

	if (!coef)
		return GSL_ENOMEM;
	icoef = coef[bb->npanels];
	for (int k = 0; k < bb->npanels; k++)
		cheb_coeffs(&bb->panel[k], coef[k]);
	cheb_coeffs(&a->images, icoef);
	for (size_t i = 0; i < n; i++) {
		double w = omega[i], u = log(w);
		int k = (int)floor((u - bb->u0) / bb->du);

		k = k < 0 ? 0 : k >= bb->npanels ? bb->npanels - 1 : k;
		s[i] = lorentz_aliased(a, w) +
		       cheb_clenshaw(&bb->panel[k], coef[k], u) +
		       cheb_clenshaw(&a->images, icoef, w);
		*relerr = fmax(*relerr, (bb->err + a->images.err) / fabs(s[i]));
	}
	free(coef);
	return GSL_SUCCESS;
}

int mob_alias_psd_n(const mob_alias *a, const double *omega, size_t n,
		    double *s, double *relerr, size_t *bad)
{
	baseband bb = { 0, 0, 0, NULL, 0 };
	double lo, hi;
	int status;

	*relerr = 0;
	*bad = 0;
	span(omega, n, &lo, &hi);
	if (!(lo > 0) || hi > 0.5 * a->Omega * (1 + 1e-12))
		return GSL_EDOM;
	if ((double)n <= MOB_ALIAS_MANY * ceil(log(hi / lo) / log(ALIAS_PANEL) + 1))
		return psd_direct(a, omega, n, s, relerr, bad);
	status = baseband_fit(a, lo, hi * (1 + 1e-12), &bb);
	if (!status)
		status = psd_panels(a, &bb, omega, n, s, relerr);
	free(bb.panel);
	return status;
}
