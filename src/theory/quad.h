/* quad.h - quadrature rules for the theory layer.
 *
 * mob_quad_logtrap_e: the trapezoidal rule after x = e^u,
 *   int_0^inf f(x) dx = int f(e^u) e^u du ~ h sum_k f(x_k) x_k,
 * over the nodes x_k = x_lo e^{k h} from x_lo up to the first >= x_hi.
 * For f analytic in the sector |arg x| < d the error of the infinite rule
 * is ~ e^{-2 pi d/h}, so it resolves features at every scale of x (layers
 * at x ~ 1e-6 and at x ~ 10 cost the same) with one uniform step.  The
 * integrand is vector-valued (nf <= MOB_QUAD_MAXF components share the
 * nodes; res[0..nf-1] receive the integrals).  err = min(d, 100 d^2/|T_h|)
 * with d = |T_h - T_{2h}| (T_{2h} uses every other node and errs by about
 * the square root of T_h's error, so d alone would overstate it by that
 * root: 1e-9 where T_h is exact) plus the rounding of the sum plus the end nodes'
 * |f x| (what is cut off when |f x| falls like e^{-|u|} or faster beyond).
 * The caller chooses x_lo, x_hi so that the integral outside is
 * negligible, and adds its own bounds for it.
 * No allocation; f must not fail (it returns values only).
 */
#ifndef MOB_QUAD_H
#define MOB_QUAD_H

#include "result.h"

#define MOB_QUAD_MAXF 4

/* Fill out[0..nf-1] with the integrand at x. */
typedef void (*mob_quad_vfn)(double x, void *ctx, double *out);

int mob_quad_logtrap_e(mob_quad_vfn f, void *ctx, int nf, double x_lo,
		       double x_hi, double h, mob_result *res);

/* The n-point Gauss-Legendre rule on [-1, 1], nodes x ascending and
 * weights w, to a few ulp (Newton's iteration on P_n from the asymptotic
 * guess, run to convergence; n from 1 to MOB_QUAD_GL_MAX, else
 * GSL_EINVAL).  GSL's gsl_integration_glfixed_table_alloc computes the
 * sizes it does not store (all but 2-20, 32, 64, 96, 100, 128, ...)
 * to ~1e-11 only (its weights' sum is 2 - 7.7e-11 at n = 136), which
 * put a floor of that size under every projection of exact.c. */
#define MOB_QUAD_GL_MAX 4096
int mob_quad_gauss_legendre(int n, double *x, double *w);

#endif
