/* tension.c - the normal part with membrane tension (tension.h). */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "quad.h"
#include "steady.h"
#include "tension.h"

#define EPS MOB_EPS
#define ERR_FLOOR DBL_MIN
#define LOG_STEP 0.0625	/* trapezoid step in ln x: error ~ e^{-pi^2/(3h)} ~ 1e-23 */
#define X_HI 45.0	/* x^9 e^{-2x} at 45 is ~1e-24 of its peak */
#define LO_FRACTION 1e-10	/* x_lo as a fraction of the layer */
#define TINY_LAYER 1e-250	/* below: the hard-wall value with a bound */

/* The hard-wall value per R/z0 and the weight w (c w of tension.h). */
static double wall_value(mob_dir dir)
{
	return dir == MOB_PAR ? -3.0 / 32 : -15.0 / 16;
}

static double weight(mob_dir dir, double x)
{
	return dir == MOB_PAR ? 0.375 * x * x : 0.75 * (1 + x) * (1 + x);
}

/* int_X^inf w (x/X)^k e^{-2x} dx <= w(X) e^{-2X}/(2 - (k + 2)/X) for
 * X > (k + 2)/2, as w x^k/X^k grows slower than x^(k+2). */
static double tail_bound(mob_dir dir, double X, int k)
{
	return weight(dir, X) * exp(-2 * X) / (2 - (k + 2) / X);
}

static int bad(double x)
{
	return !(x >= 0);
}

/* ---- steady, kb = 0: the shear terms of steady.c ----------------------- */

static void cadd(mob_cresult *acc, const mob_cresult *t, double c)
{
	acc->val += c * t->val;
	acc->err_re += fabs(c) * t->err_re;
	acc->err_im += fabs(c) * t->err_im;
}

static int steady_no_bending(mob_dir dir, double bn, mob_cresult *r)
{
	mob_cresult tr, lo, ps;
	int st = mob_steady_perp_shear_e(bn, &ps);

	*r = (mob_cresult){ 0, 0, 0 };
	if (dir == MOB_PAR) {
		cadd(r, &ps, 0.5);
		return st;
	}
	if (!st)
		st = mob_steady_par_shear_e(INFINITY, bn, &tr);
	if (!st)
		st = mob_steady_par_shear_e(bn, INFINITY, &lo);
	if (st)
		return st;
	cadd(r, &tr, 2);
	cadd(r, &ps, 2);
	cadd(r, &lo, -2);
	/* the rounding of the sum, relative to its terms' magnitudes */
	r->err_re += 3 * EPS * 2 * (fabs(creal(tr.val)) + fabs(creal(ps.val)) +
				    fabs(creal(lo.val)));
	r->err_im += 3 * EPS * 2 * (fabs(cimag(tr.val)) + fabs(cimag(ps.val)) +
				    fabs(cimag(lo.val)));
	return GSL_SUCCESS;
}

/* ---- the frame of the kb > 0, tension > 0 integrals --------------------- */

/* A layer x_c thinner than TINY_LAYER is not resolved: the hard-wall
 * value, within this bound (|F - 1|, 1 - g and h are <= min(1, x_c/x)). */
static double thin_layer_bound(mob_dir dir, double xc)
{
	return 4 * xc * (1 - log(xc)) * (dir == MOB_PAR ? 1 : 4);
}

/* Both outputs of fn integrated (trapezoid in ln x) from x_lo, far below
 * the layer x_c, to X_HI; the tails outside are the caller's bounds. */
static int layer_quad(mob_quad_vfn fn, void *ctx, double xc, double *x_lo,
		      mob_result q[2])
{
	*x_lo = LO_FRACTION * xc;
	return mob_quad_logtrap_e(fn, ctx, 2, *x_lo, X_HI, LOG_STEP, q);
}

/* The error of a quadrature with the bounds of its two tails and its
 * own rounding. */
static double frame_err(mob_result q, double tail_lo, double tail_hi)
{
	return q.err + tail_lo + tail_hi + 2 * EPS * q.val;
}

/* ---- steady, kb > 0 and tension > 0: trapezoid in ln x ----------------- */

/* lambda/omega = (2x/bb)^3 + 2x/bn, as products that do not overflow. */
typedef struct steady_ctx {
	mob_dir dir;
	double inv_bb2, inv_bn2;	/* 2/bb, 2/bn */
} steady_ctx;

static double rate(const steady_ctx *c, double x)
{
	double u = x * c->inv_bb2;

	return u * u * u + x * c->inv_bn2;
}

/* w e^{-2x} times -Re F and -Im F (so both outputs are >= 0 for par and
 * perp alike: Re F >= 0, Im F <= 0). */
static void steady_fn(double x, void *vc, double *out)
{
	const steady_ctx *c = vc;
	double l = rate(c, x), w = weight(c->dir, x) * exp(-2 * x), re, im;

	if (l > 1) {
		double s = 1 / l, d = 1 + s * s;

		re = 1 / d;
		im = s / d;
	} else {
		double d = 1 + l * l;

		re = l * l / d;
		im = l / d;
	}
	out[0] = w * re;
	out[1] = w * im;
}

/* The layer: where lambda/omega reaches 1, no farther than x = 1. */
static double steady_layer(double bb, double bn)
{
	return fmin(1, fmin(bb, bn) / 2);
}

static int steady_both(mob_dir dir, double bb, double bn, mob_cresult *r)
{
	steady_ctx c = { dir, 2 / bb, 2 / bn };
	double xc = steady_layer(bb, bn), x_lo, l_lo, l_hi, w_lo, b_re, b_im;
	mob_result q[2];
	int st;

	if (xc < TINY_LAYER) {
		r->val = wall_value(dir);
		r->err_re = r->err_im = thin_layer_bound(dir, xc);
		return GSL_SUCCESS;
	}
	st = layer_quad(steady_fn, &c, xc, &x_lo, q);
	if (st)
		return st;
	/* below x_lo, lambda(x) <= lambda(x_lo) x/x_lo (lambda/x increases);
	 * above X_HI, lambda(x) <= lambda(X_HI) (x/X_HI)^3 */
	l_lo = rate(&c, x_lo);
	l_hi = rate(&c, X_HI);
	w_lo = weight(dir, x_lo);
	b_re = w_lo * x_lo * fmin(1, l_lo * l_lo / 3) +
	       fmin(tail_bound(dir, X_HI, 0), l_hi * l_hi * tail_bound(dir, X_HI, 6));
	b_im = w_lo * x_lo * fmin(1, l_lo / 2) +
	       fmin(tail_bound(dir, X_HI, 0), l_hi * tail_bound(dir, X_HI, 3));
	r->val = -q[0].val + I * q[1].val;
	r->err_re = frame_err(q[0], b_re, 0) + ERR_FLOOR;
	r->err_im = frame_err(q[1], b_im, 0) + ERR_FLOOR;
	return GSL_SUCCESS;
}

static int steady_bending_only(mob_dir dir, double bb, mob_cresult *r)
{
	return dir == MOB_PAR ? mob_steady_par_bending_e(bb, r)
			      : mob_steady_perp_bending_e(bb, r);
}

int mob_tension_steady_e(mob_dir dir, double beta_b, double beta_n,
			 mob_cresult *r)
{
	if (bad(beta_b) || bad(beta_n)) {
		r->val = NAN;
		r->err_re = r->err_im = NAN;
		return GSL_EDOM;
	}
	if (isinf(beta_n))
		return steady_bending_only(dir, beta_b, r);
	if (beta_b == 0 || beta_n == 0) {
		*r = (mob_cresult){ wall_value(dir), 0, 0 };
		return GSL_SUCCESS;
	}
	if (isinf(beta_b))
		return steady_no_bending(dir, beta_n, r);
	return steady_both(dir, beta_b, beta_n, r);
}

/* ---- time domain, kb > 0 and tension > 0 -------------------------------- */

/* y = lambda(x) t = a_b x^3 + a_t x; the VACF also needs lambda itself. */
typedef struct td_ctx {
	mob_dir dir;
	double a_b, a_t;	/* t/T_b, t/T_t */
	double r_b, r_t;	/* 1/T_b, 1/T_t (VACF) */
} td_ctx;

static double td_y(const td_ctx *c, double x)
{
	return (c->a_b * x * x + c->a_t) * x;
}

/* g(y) = 1 - (1 - e^{-y})/y and h(y) = (1 - e^{-y})/y - e^{-y}, without
 * the cancellation of small y (expm1 keeps 1 - e^{-y} exact to rounding;
 * g by its series below 1e-2). */
static void g_and_h(double y, double *g, double *h)
{
	if (y < 1e-2) {
		/* y/2 - y^2/6 + y^3/24 - y^4/120 + ...: 6 terms < 1e-17 */
		*g = y * (0.5 - y * (1.0 / 6 - y * (1.0 / 24 - y * (1.0 / 120 -
			 y * (1.0 / 720 - y / 5040)))));
		*h = y * (0.5 - y * (2.0 / 6 - y * (3.0 / 24 - y * (4.0 / 120 -
			 y * (5.0 / 720 - 6 * y / 5040)))));
	} else if (y > 50) {
		*g = 1 - 1 / y;
		*h = 1 / y;
	} else {
		double q = -expm1(-y) / y, e = exp(-y);

		*g = 1 - q;
		*h = q - e;
	}
}

static void td_fn(double x, void *vc, double *out)
{
	const td_ctx *c = vc;
	double g, h, w = weight(c->dir, x) * exp(-2 * x);

	g_and_h(td_y(c, x), &g, &h);
	out[0] = w * g;
	out[1] = w * h;
}

static void vacf_fn(double x, void *vc, double *out)
{
	const td_ctx *c = vc;
	double y = td_y(c, x) + 2 * x;
	double l = (c->r_b * x * x + c->r_t) * x;

	out[0] = y > 745 ? 0 : weight(c->dir, x) * l * exp(-y);
}

/* The layer x_c where y = 1, no farther than x = 1. */
static double td_layer(double a_b, double a_t)
{
	return fmin(1, fmin(1 / a_t, cbrt(1 / a_b)));
}

static int td_both(mob_dir dir, double a_b, double a_t, mob_td *r)
{
	td_ctx c = { dir, a_b, a_t, 0, 0 };
	double xc = td_layer(a_b, a_t), x_lo, y_lo, y_hi, lo, hi;
	mob_result q[2];
	int st;

	if (xc < TINY_LAYER) {
		double e = thin_layer_bound(dir, xc);

		r->delta = (mob_result){ -wall_value(dir), e };
		r->tdp = (mob_result){ 0, e };
		return GSL_SUCCESS;
	}
	st = layer_quad(td_fn, &c, xc, &x_lo, q);
	if (st)
		return st;
	/* g, h <= y/2 and <= 1; y(x) <= y(x_lo) x/x_lo below x_lo and
	 * y(x) <= y(X_HI) (x/X_HI)^3 above X_HI */
	y_lo = td_y(&c, x_lo);
	y_hi = td_y(&c, X_HI);
	lo = weight(dir, x_lo) * x_lo * fmin(1, y_lo / 4);
	hi = fmin(tail_bound(dir, X_HI, 0), y_hi / 2 * tail_bound(dir, X_HI, 3));
	r->delta = (mob_result){ q[0].val, frame_err(q[0], lo, hi) };
	r->tdp = (mob_result){ q[1].val, frame_err(q[1], lo, hi) };
	return GSL_SUCCESS;
}

/* a = t/T with T = 0 -> inf and T = inf -> 0. */
static double scaled(double t, double T)
{
	if (isinf(T))
		return 0;
	return T == 0 ? INFINITY : t / T;
}

static int td_bending_only(mob_dir dir, double t, double T_b, mob_td *r)
{
	return dir == MOB_PAR ? mob_td_par_bending_e(t, T_b, r)
			      : mob_td_perp_bending_e(t, T_b, r);
}

int mob_tension_td_e(mob_dir dir, double t, double T_b, double T_t,
		     mob_td *r)
{
	double a_b, a_t;

	if (bad(t) || bad(T_b) || bad(T_t))
		return GSL_EDOM;
	if (isinf(T_t))
		return td_bending_only(dir, t, T_b, r);
	if (isinf(T_b))
		return dir == MOB_PAR ? mob_td_par_tension_e(t, T_t, r)
				      : mob_td_perp_tension_e(t, T_t, r);
	a_b = scaled(t, T_b);
	a_t = scaled(t, T_t);
	if (t == 0 || isinf(a_b) || isinf(a_t)) {
		/* t = 0: no time to react; a stiff part: the wall from t > 0 */
		double d = t == 0 ? 0 : -wall_value(dir);

		r->delta = (mob_result){ d, 0 };
		r->tdp = (mob_result){ 0, 0 };
		return GSL_SUCCESS;
	}
	return td_both(dir, a_b, a_t, r);
}

static int vacf_both(mob_dir dir, double t, double T_b, double T_t,
		     mob_result *r)
{
	td_ctx c = { dir, t / T_b, t / T_t, 1 / T_b, 1 / T_t };
	double xc = td_layer(c.a_b, c.a_t), x_lo, l_lo, l_hi;
	mob_result q;
	int st;

	x_lo = LO_FRACTION * fmax(xc, TINY_LAYER);
	st = mob_quad_logtrap_e(vacf_fn, &c, 1, x_lo, X_HI, LOG_STEP, &q);
	if (st)
		return st;
	/* below x_lo: lambda <= lambda(x_lo) x/x_lo; above: e^{-y} <= e^{-y(X)} */
	l_lo = (c.r_b * x_lo * x_lo + c.r_t) * x_lo;
	l_hi = (c.r_b * X_HI * X_HI + c.r_t) * X_HI;
	q.err += weight(dir, x_lo) * x_lo * l_lo / 2 +
		 l_hi * exp(-fmin(745, td_y(&c, X_HI))) * tail_bound(dir, X_HI, 3);
	r->val = -q.val;
	r->err = q.err + 2 * EPS * q.val;
	return GSL_SUCCESS;
}

static int vacf_bending_only(mob_dir dir, double t, double T_b,
			     mob_result *r)
{
	return dir == MOB_PAR ? mob_vacf_par_bending_e(t, T_b, r)
			      : mob_vacf_perp_bending_e(t, T_b, r);
}

int mob_tension_vacf_e(mob_dir dir, double t, double T_b, double T_t,
		       mob_result *r)
{
	if (bad(t) || bad(T_b) || bad(T_t))
		return GSL_EDOM;
	if (isinf(T_t))
		return vacf_bending_only(dir, t, T_b, r);
	if (isinf(T_b))
		return dir == MOB_PAR ? mob_vacf_par_tension_e(t, T_t, r)
				      : mob_vacf_perp_tension_e(t, T_t, r);
	if (T_b == 0 || T_t == 0) {
		/* a hard wall acts only at t = 0 (timedomain.h) */
		*r = (mob_result){ 0, 0 };
		return GSL_SUCCESS;
	}
	return vacf_both(dir, t, T_b, T_t, r);
}
