/* quad.c - quadrature rules for the theory layer (see quad.h). */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "quad.h"

/* The error of T_h from d = |T_h - T_{2h}|: for an integrand analytic in
 * a strip the rule errs by ~C e^{-2 pi a/h}, so T_{2h} by ~C e^{-pi a/h}
 * ~ d and T_h by ~d^2/C; with C no smaller than |T_h|/SQ_SAFETY that is
 * below SQ_SAFETY d^2/|T_h| (never taken above d itself). */
#define SQ_SAFETY 100.0

static double trap_error(double t1, double t2)
{
	double d = fabs(t1 - t2);

	return t1 != 0 ? fmin(d, SQ_SAFETY * d * (d / fabs(t1))) : d;
}

/* Trapezoid in u = ln x.  Odd and even nodes are summed apart, so that
 * T_{2h} = 2 h (even sum) comes for free as the error check of T_h. */
int mob_quad_logtrap_e(mob_quad_vfn f, void *ctx, int nf, double x_lo,
		       double x_hi, double h, mob_result *res)
{
	double even[MOB_QUAD_MAXF] = { 0 }, odd[MOB_QUAD_MAXF] = { 0 };
	double absum[MOB_QUAD_MAXF] = { 0 }, ends[MOB_QUAD_MAXF] = { 0 };
	double v[MOB_QUAD_MAXF];
	double step, x;
	long k, n;
	int i;

	if (nf < 1 || nf > MOB_QUAD_MAXF || !(x_lo > 0) || !(x_hi > x_lo) ||
	    !(h > 0) || !isfinite(x_hi))
		return GSL_EINVAL;
	n = (long)ceil(log(x_hi / x_lo) / h);
	if (n > 100000)
		return GSL_EINVAL;
	step = exp(h);
	for (k = 0, x = x_lo; k <= n; k++) {
		/* recompute now and then so the product does not drift */
		if ((k & 31) == 0)
			x = x_lo * exp(k * h);
		f(x, ctx, v);
		for (i = 0; i < nf; i++) {
			double fx = v[i] * x;

			if (k & 1)
				odd[i] += fx;
			else
				even[i] += fx;
			absum[i] += fabs(fx);
			if (k == 0 || k == n)
				ends[i] += fabs(fx);
		}
		x *= step;
	}
	for (i = 0; i < nf; i++) {
		double t1 = h * (even[i] + odd[i]);
		double t2 = 2 * h * even[i];

		res[i].val = t1;
		/* rounding: the sum, the nodes (a few ulp each) and f itself */
		/* beyond an end where |f x| falls like e^{-|u|} or faster, the
		 * cut part is below |f x| at the end node */
		res[i].err = trap_error(t1, t2) + 16 * MOB_EPS * h * absum[i] +
			     ends[i];
	}
	return GSL_SUCCESS;
}

/* P_n(x) and P_{n-1}(x) by the three-term recurrence (n >= 1). */
static void legendre_pair(int n, double x, double *pn, double *pn1)
{
	double p0 = 1, p1 = x;

	for (int k = 1; k < n; k++) {
		double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);

		p0 = p1;
		p1 = p2;
	}
	*pn = p1;
	*pn1 = p0;
}

/* Newton's step for a root of P_n(cos(theta)), in theta: near x = +-1
 * the weight 2/((1 - x^2) P_n'^2) needs 1 - x^2 = sin^2(theta) to full
 * relative accuracy, which x itself would lose (2e-12 at n = 1024).
 * With (1 - x^2) P_n' = n (P_{n-1} - x P_n), d P_n/d theta =
 * -n (P_{n-1} - x P_n)/sin(theta). */
static double newton_step(int n, double th)
{
	double c = cos(th), p, p1;

	legendre_pair(n, c, &p, &p1);
	return p * sin(th) / (n * (p1 - c * p));
}

int mob_quad_gauss_legendre(int n, double *x, double *w)
{
	if (n < 1 || n > MOB_QUAD_GL_MAX)
		return GSL_EINVAL;
	for (int k = 0; k < (n + 1) / 2; k++) {
		/* the k-th smallest theta, from Tricomi's first term; the
		 * middle root of odd n exactly */
		double th = 2 * k + 1 == n ? M_PI / 2
					   : M_PI * (k + 0.75) / (n + 0.5);
		double c, s, p, p1;

		/* quadratic convergence (the error after a step ~ n d^2):
		 * one more step after one below 1e-8 leaves theta as good
		 * as the recurrence (waiting for a step at the rounding
		 * level may never end) */
		for (int it = 0; it < 100 && 2 * k + 1 != n; it++) {
			double d = newton_step(n, th);

			th += d;
			if (fabs(d) < 1e-8 * th) {
				th += newton_step(n, th);
				break;
			}
		}
		c = 2 * k + 1 == n ? 0 : cos(th);
		s = sin(th);
		legendre_pair(n, c, &p, &p1);
		x[n - 1 - k] = c;
		x[k] = -c;
		w[k] = w[n - 1 - k] = 2 * s * s / (n * n * (p1 - c * p) * (p1 - c * p));
	}
	return GSL_SUCCESS;
}
