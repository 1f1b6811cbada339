/* exact_table.c - the exact steady Re Delta mu(omega) of one set and
 * direction tabulated in log omega, and its MSD through the FDT
 * (exact.h, mob_exact_table). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "fdt.h"

#define NC 24			/* Chebyshev nodes per decade */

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

/* Re Delta mu/mu0 of the solver at omega. */
static int re_delta(const mob_params *p, const mob_exact_ctx *c, double omega,
		    double *re, double *err)
{
	mob_groups g;
	mob_exact_kernels k;
	mob_cresult r;
	int status;

	mob_groups_at(p, omega, 0, &g);
	mob_exact_kernels_of(&g, &k);
	status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	*err = r.err_re;
	return status;
}

/* Re Delta mu/mu0 as omega -> inf (mob_exact_kernels_high_frequency):
 * 0 when every kernel vanishes there (an elastic membrane), else the
 * solver's value with the hard parts and viscous plateaus left. */
static int re_high_frequency(const mob_params *p, const mob_exact_ctx *c,
			     double *re)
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
	status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	return status;
}

/* The Chebyshev interpolant of piece i on its NC nodes (values v). */
static void cheb_coefs(const double *v, double *a)
{
	for (int j = 0; j < NC; j++) {
		double s = 0;

		for (int k = 0; k < NC; k++)
			s += v[k] * cos(M_PI * j * (k + 0.5) / NC);
		a[j] = (j ? 2.0 : 1.0) * s / NC;
	}
}

static double cheb_eval(const double *a, double x)
{
	double b1 = 0, b2 = 0;

	for (int j = NC - 1; j >= 1; j--) {
		double b = 2 * x * b1 - b2 + a[j];

		b2 = b1;
		b1 = b;
	}
	return x * b1 - b2 + a[0];
}

double mob_exact_table_re(const mob_exact_table *t, double omega)
{
	double u = log10(omega);
	int i;

	if (u <= t->u_lo)
		return t->re_lo;
	if (u >= t->u_hi)	/* Re Delta mu - its limit ~ omega^-2 beyond
				   every kernel */
		return t->re_inf + (t->re_hi - t->re_inf) *
		       pow(10, 2 * (t->u_hi - u));
	i = (int)floor(u - t->u_lo);
	if (i >= t->npieces)
		i = t->npieces - 1;
	return cheb_eval(t->coef + (size_t)i * NC, 2 * (u - t->u_lo - i) - 1);
}

int mob_exact_table_build(const mob_params *p, mob_dir dir, mob_exact_table *t)
{
	mob_exact_ctx c;
	double lo = INFINITY, hi = 0, h = p->z0 / p->R, v[NC], e;
	int status;

	t->coef = NULL;
	if (p->ksexp > 0)
		return GSL_EUNIMPL;	/* tails like omega^(a-1), not rational */
	add_rate(mob_T_s(p), &lo, &hi);
	add_rate(mob_T_l(p), &lo, &hi);
	add_rate(mob_T_b(p), &lo, &hi);
	add_rate(mob_T_t(p), &lo, &hi);
	add_slow_rate(mob_T_vs(p), &lo);
	add_slow_rate(mob_T_va(p), &lo);
	if (!(hi > 0))
		return GSL_EDOM;	/* a wall or nothing: no frequency dependence */
	t->u_lo = floor(log10(lo) - 8);
	t->u_hi = ceil(log10(hi * pow(h / (h - 1), 3)) + 4);
	t->npieces = (int)(t->u_hi - t->u_lo);
	t->coef = malloc(sizeof(double) * NC * t->npieces);
	if (!t->coef)
		return GSL_ENOMEM;
	status = mob_exact_ctx_init(&c, dir, h);
	t->err = 0;
	for (int i = 0; i < t->npieces && !status; i++) {
		for (int k = 0; k < NC && !status; k++) {
			double x = cos(M_PI * (k + 0.5) / NC);

			status = re_delta(p, &c, pow(10, t->u_lo + i + (x + 1) / 2),
					  &v[k], &e);
			t->err = fmax(t->err, e);
		}
		cheb_coefs(v, t->coef + (size_t)i * NC);
	}
	if (!status)
		status = re_delta(p, &c, pow(10, t->u_lo), &t->re_lo, &e);
	if (!status)
		status = re_delta(p, &c, pow(10, t->u_hi), &t->re_hi, &e);
	if (!status)
		status = re_high_frequency(p, &c, &t->re_inf);
	/* the interpolation error: the last coefficients of each piece (the
	 * series converges geometrically, strip 0.68 decades wide) */
	for (int i = 0; i < t->npieces && !status; i++) {
		const double *a = t->coef + (size_t)i * NC;

		t->err += fabs(a[NC - 1]) + fabs(a[NC - 2]);
	}
	mob_exact_ctx_free(&c);
	if (status)
		mob_exact_table_free(t);
	return status;
}

void mob_exact_table_free(mob_exact_table *t)
{
	free(t->coef);
	t->coef = NULL;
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
