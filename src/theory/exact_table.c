/* exact_table.c - the exact steady Re Delta mu(omega) of one set and
 * direction tabulated in log omega, and its MSD through the FDT
 * (exact.h, mob_exact_table). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "fdt.h"

#define NC 24			/* Chebyshev nodes per decade (steady) */

/* Widens [*lo, *hi] by the rate 1/T when it is finite and > 0. */
static void add_rate(double T, double *lo, double *hi)
{
	if (T > 0 && isfinite(T)) {
		*lo = fmin(*lo, 1 / T);
		*hi = fmax(*hi, 1 / T);
	}
}

/* Widens the lower end by the rate 1/T: a slow feature that does not
 * reach the top (surface viscosity's Kelvin-Voigt times, exact.h: the
 * viscous kernels' rates 2x/(T (1 + 2x v)) lie below the elastic 2x/T
 * and saturate at 1/T_v for x > 1/v). */
static void add_slow_rate(double T, double *lo)
{
	if (T > 0 && isfinite(T))
		*lo = fmin(*lo, 1 / T);
}

void mob_exact_rates(const mob_params *p, double *lo, double *hi)
{
	*lo = INFINITY;
	*hi = 0;
	add_rate(mob_T_s(p), lo, hi);
	add_rate(mob_T_l(p), lo, hi);
	add_rate(mob_T_b(p), lo, hi);
	add_rate(mob_T_t(p), lo, hi);
	add_slow_rate(mob_T_vs(p), lo);
	add_slow_rate(mob_T_va(p), lo);
}

/* Keeps in k only the kernels of part (parts.h; NULL: all of them). */
static int select_part(const mob_params *p, const char *part,
		       mob_exact_kernels *k)
{
	mob_groups g;
	mob_exact_kernels kp;
	int status;

	if (!part)
		return GSL_SUCCESS;
	mob_groups_at(p, 1, 0, &g);
	status = mob_exact_kernels_of_part(&g, part, &kp);
	k->area = kp.area;
	k->shear = kp.shear;
	k->bend = kp.bend;
	return status;
}

/* Re Delta mu/mu0 of the solver at omega, with part's kernels. */
static int re_delta(const mob_params *p, const char *part,
		    const mob_exact_ctx *c, double omega, double *re,
		    double *err)
{
	mob_exact_kernels k;
	mob_cresult r;
	int status;

	mob_exact_kernels_at(p, omega, &k);
	status = select_part(p, part, &k);
	if (!status)
		status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	*err = r.err_re;
	return status;
}

/* Re Delta mu/mu0 as omega -> inf (mob_exact_kernels_high_frequency):
 * 0 when every kernel vanishes there (an elastic membrane), else the
 * solver's value with the hard parts and viscous plateaus left. */
static int re_high_frequency(const mob_params *p, const char *part,
			     const mob_exact_ctx *c, double *re)
{
	mob_groups g;
	mob_exact_kernels k;
	mob_cresult r;
	int status;

	mob_groups_at(p, 1, 0, &g);
	status = mob_exact_kernels_high_frequency(&g, &k);
	*re = 0;
	if (status || (isinf(creal(k.beta)) && isinf(creal(k.beta_t)) &&
		       isinf(k.beta_b)))
		return status;
	status = select_part(p, part, &k);
	if (!status)
		status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	return status;
}

/* The Chebyshev interpolant of a piece on its n nodes (values v). */
static void cheb_coefs(int n, const double *v, double *a)
{
	for (int j = 0; j < n; j++) {
		double s = 0;

		for (int k = 0; k < n; k++)
			s += v[k] * cos(M_PI * j * (k + 0.5) / n);
		a[j] = (j ? 2.0 : 1.0) * s / n;
	}
}

static double cheb_eval(int n, const double *a, double x)
{
	double b1 = 0, b2 = 0;

	for (int j = n - 1; j >= 1; j--) {
		double b = 2 * x * b1 - b2 + a[j];

		b2 = b1;
		b1 = b;
	}
	return x * b1 - b2 + a[0];
}

/* d/dx of the series a at x: sum_j a_j j U_{j-1}(x), by Clenshaw's
 * recurrence for the U series with coefficients (k + 1) a_{k+1}. */
static double cheb_slope(int n, const double *a, double x)
{
	double b1 = 0, b2 = 0;

	for (int k = n - 2; k >= 0; k--) {
		double b = (k + 1) * a[k + 1] + 2 * x * b1 - b2;

		b2 = b1;
		b1 = b;
	}
	return b1;
}

/* An error bound on d/dx of piece a: the last two coefficients times
 * |T_j'| <= j^2 (the series converges geometrically, so the terms left
 * out are smaller than these). */
static double cheb_slope_tail(int n, const double *a)
{
	return (n - 2) * (n - 2) * fabs(a[n - 2]) +
	       (n - 1) * (n - 1) * fabs(a[n - 1]);
}

/* The piece of u (log10 omega) and its variable x in [-1, 1]. */
static const double *piece_of(const mob_exact_table *t, double u, double *x)
{
	int i = (int)floor(u - t->u_lo);

	if (i >= t->npieces)
		i = t->npieces - 1;
	*x = 2 * (u - t->u_lo - i) - 1;
	return t->coef + (size_t)i * t->nc;
}

double mob_exact_table_re(const mob_exact_table *t, double omega)
{
	double u = log10(omega), x;
	const double *a;

	if (u <= t->u_lo)	/* the power law to the wall's value */
		return t->re_zero + (t->re_lo - t->re_zero) *
				    pow(10, t->p_lo * (u - t->u_lo));
	if (u > t->u_hi)	/* Re Delta mu - its limit ~ omega^-2 beyond
				   every kernel */
		return t->re_inf + (t->re_hi - t->re_inf) *
		       pow(10, 2 * (t->u_hi - u));
	a = piece_of(t, u, &x);
	return cheb_eval(t->nc, a, x);
}

void mob_exact_table_local_err(const mob_exact_table *t, double omega,
			       double *err, double *slope_err)
{
	double u = log10(omega);
	int i = (int)floor(u - t->u_lo);

	if (i < 0)
		i = 0;
	if (i >= t->npieces)
		i = t->npieces - 1;
	*err = t->piece_err[2 * i];
	*slope_err = t->piece_err[2 * i + 1];
}

/* d/d ln omega = (2/ln 10) d/dx on a piece; the power law's below the
 * table, -2 (Re Delta mu - re_inf) on the omega^-2 tail above. */
double mob_exact_table_slope(const mob_exact_table *t, double omega)
{
	double u = log10(omega), x;
	const double *a;

	if (u <= t->u_lo)
		return t->p_lo * (mob_exact_table_re(t, omega) - t->re_zero);
	if (u > t->u_hi)
		return -2 * (mob_exact_table_re(t, omega) - t->re_inf);
	a = piece_of(t, u, &x);
	return 2 / M_LN10 * cheb_slope(t->nc, a, x);
}

/* Below u_lo Re Delta mu approaches its zero-frequency (wall) value as a
 * power of omega, omega^(1/3) for perp's bending (Re(1 - K_B) = B^2/(x^6
 * + B^2) over a weight finite at x = 0), omega^1 or faster otherwise,
 * still ~1e-3 of it away at 1e-8 of the slowest rate: the tail is the
 * power law F0 + (F(lo) - F0) (omega/lo)^p, F0 the solver's value at 0,
 * p the log slope of the first piece at lo over F(lo) - F0 (0 when it
 * does not fall: the value at lo). */
static void low_end(mob_exact_table *t)
{
	double d, slope;

	t->re_lo = cheb_eval(t->nc, t->coef, -1);	/* continuous at u_lo */
	d = t->re_lo - t->re_zero;
	slope = 2 / M_LN10 * cheb_slope(t->nc, t->coef, -1);
	t->p_lo = d != 0 && slope / d > 0 ? slope / d : 0;
}

/* Fills the pieces of t (u_lo, npieces and nc set) with the values of f
 * at each piece's nc Chebyshev nodes, in parallel over the nodes (the
 * solver's calls are independent and f's context is read-only); err the
 * largest value err f reports plus each piece's last two coefficients
 * (the series converges geometrically, strip one decade wide); slope_err
 * the value err (a smooth function of omega, analytic in the strip |Im
 * ln omega| < pi/2 like the kernels: by Cauchy's estimate on a disc of
 * radius pi/2 its slope in ln omega is at most 2/pi of its size) plus
 * the derivative of each piece's tail; piece_err the same per piece
 * (mob_exact_table_local_err); then the power law below u_lo (low_end,
 * to re_zero). */
int mob_exact_table_fill(mob_exact_table *t, mob_exact_table_value f,
			 const void *ctx)
{
	int n = t->npieces * t->nc, status = GSL_SUCCESS;
	double *v = malloc(sizeof(double) * n), *e = malloc(sizeof(double) * n);
	double verr = 0;

	t->coef = malloc(sizeof(double) * n);
	t->piece_err = malloc(sizeof(double) * 2 * t->npieces);
	if (!v || !e || !t->coef || !t->piece_err) {
		free(v);
		free(e);
		mob_exact_table_free(t);
		return GSL_ENOMEM;
	}
#pragma omp parallel for schedule(dynamic, 1) reduction(| : status)
	for (int j = 0; j < n; j++) {
		double x = cos(M_PI * (j % t->nc + 0.5) / t->nc);

		e[j] = 0;
		status |= f(pow(10, t->u_lo + j / t->nc + (x + 1) / 2), ctx,
			    &v[j], &e[j]);
	}
	for (int j = 0; j < n; j++)
		verr = fmax(verr, e[j]);
	t->err = t->slope_err = verr;
	for (int i = 0; i < t->npieces && !status; i++) {
		double *a = t->coef + (size_t)i * t->nc, ve = 0, tail, stail;

		for (int k = 0; k < t->nc; k++)
			ve = fmax(ve, e[i * t->nc + k]);
		cheb_coefs(t->nc, v + (size_t)i * t->nc, a);
		tail = fabs(a[t->nc - 1]) + fabs(a[t->nc - 2]);
		stail = 2 / M_LN10 * cheb_slope_tail(t->nc, a);
		t->err += tail;
		t->slope_err += stail;
		t->piece_err[2 * i] = ve + tail;
		t->piece_err[2 * i + 1] = ve + stail;
	}
	free(v);
	free(e);
	if (status)
		return GSL_EFAILED;
	low_end(t);
	return GSL_SUCCESS;
}

/* The set and the solver's projections: what steady_value reads. */
struct steady_ctx {
	const mob_params *p;
	const char *part;
	mob_exact_ctx c;
};

/* The steady solver's Re Delta mu at omega (mob_exact_table_fill's f). */
static int steady_value(double omega, const void *ctx, double *re,
			double *err)
{
	const struct steady_ctx *s = ctx;

	return re_delta(s->p, s->part, &s->c, omega, re, err);
}

int mob_exact_table_build(const mob_params *p, mob_dir dir, mob_exact_table *t)
{
	return mob_exact_table_build_part(p, dir, NULL, t);
}

int mob_exact_table_build_part(const mob_params *p, mob_dir dir,
			       const char *part, mob_exact_table *t)
{
	struct steady_ctx s;
	double lo, hi, h = p->z0 / p->R, e;
	int status;

	t->coef = t->piece_err = NULL;
	if (p->ksexp > 0)
		return GSL_EUNIMPL;	/* tails like omega^(a-1), not rational */
	mob_exact_rates(p, &lo, &hi);
	if (!(hi > 0))
		return GSL_EDOM;	/* a wall or nothing: no frequency dependence */
	t->u_lo = floor(log10(lo) - 8);
	t->u_hi = ceil(log10(hi * pow(h / (h - 1), 3)) + 4);
	t->npieces = (int)(t->u_hi - t->u_lo);
	t->nc = NC;
	s.p = p;
	s.part = part;
	status = mob_exact_ctx_init(&s.c, dir, h);
	if (status)
		return status;
	status = re_delta(p, part, &s.c, 0, &t->re_zero, &e);
	if (!status)
		status = mob_exact_table_fill(t, steady_value, &s);
	if (!status)
		status = re_delta(p, part, &s.c, pow(10, t->u_hi), &t->re_hi, &e);
	if (!status)
		status = re_high_frequency(p, part, &s.c, &t->re_inf);
	mob_exact_ctx_free(&s.c);
	if (status)
		mob_exact_table_free(t);
	return status;
}

void mob_exact_table_free(mob_exact_table *t)
{
	free(t->coef);
	free(t->piece_err);
	t->coef = NULL;
	t->piece_err = NULL;
}

static int table_mobility(double omega, void *ctx, double complex *m,
			  double *err)
{
	const mob_exact_table *t = ctx;

	*m = 1 + mob_exact_table_re(t, omega);
	*err = t->err;
	return GSL_SUCCESS;
}

int mob_exact_table_msd_e(const mob_exact_table *t, double time, double tol,
			  mob_result *ratio, mob_result *alpha)
{
	return mob_fdt_msd_e(table_mobility, (void *)t, time, tol, ratio, alpha);
}

/* The FDT callback of the VACF: G = d Re m/d ln omega, with its err. */
static int table_slope(double omega, void *ctx, double complex *m,
		       double *err)
{
	const mob_exact_table *t = ctx;

	*m = mob_exact_table_slope(t, omega);
	*err = t->slope_err;
	return GSL_SUCCESS;
}

/* phi(t)/D0 = -(1/t) (2/pi) int_0^inf G sin(omega t)/omega domega, the
 * rate integral of fdt.h with G in place of Re m (vacf_unsteady.c derives
 * it); plain route (no_jump 0): the steady membrane's Re Delta mu ~
 * omega^-2, its VACF jumps at 0. */
int mob_exact_table_vacf_e(const mob_exact_table *t, double time, double tol,
			   mob_result *phi)
{
	return mob_fdt_vacf_of_slope_e(table_slope, (void *)t, time, tol, 0,
				       phi);
}
