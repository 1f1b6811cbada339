/* order.c - the (R/z0)^3 and (R/z0)^5 terms of the self-mobility
 * (order.h): one row per term, each an integral of a polynomial times
 * e^{-2x} times first order's kernel of its part. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "order.h"
#include "quad.h"
#include "timedomain.h"

#define X_LO 1e-6      /* below, P ~ x^2: the cut-off is < 1e-18 */
#define X_HI 40.0      /* above, x^4 e^{-2x} integrates to < 1e-28 */
#define LOG_STEP 0.075 /* error ~ e^{-2 pi (pi/6)/h} ~ 1e-19 */

/* The terms of order.h's table, par then perp. */
static const mob_order_term terms[] = {
	{ MOB_PAR, "shear", 3, MOB_KERNEL_AREA, 1.0 / 4, { 0, 0, -1, 1, 0 } },
	{ MOB_PAR, "shear", 5, MOB_KERNEL_AREA, -1.0 / 24, { 0, 0, 0, 0, 1 } },
	{ MOB_PAR, "bending", 3, MOB_KERNEL_BEND, 1.0 / 4, { 0, 0, 0, 1, 0 } },
	{ MOB_PAR, "bending", 5, MOB_KERNEL_BEND, -1.0 / 24, { 0, 0, 0, 0, 1 } },
	{ MOB_PERP, "shear", 3, MOB_KERNEL_AREA, 1.0 / 2, { 0, 0, 0, 1, 0 } },
	{ MOB_PERP, "shear", 5, MOB_KERNEL_AREA, -1.0 / 12, { 0, 0, 0, 0, 1 } },
	{ MOB_PERP, "bending", 3, MOB_KERNEL_BEND, 1.0 / 2, { 0, 0, 1, 1, 0 } },
	{ MOB_PERP, "bending", 5, MOB_KERNEL_BEND, -1.0 / 12, { 0, 0, 0, 0, 1 } },
};
#define NTERMS ((int)(sizeof terms / sizeof terms[0]))

/* The second reflection (order.h, tools/order4_derivation.py): par
 * -(5/16) eps^4 I^2, I = int e^{-2x} [x (x-1)^2 kS + x kT + x^3 kB];
 * perp -(15/16) eps^4 J^2, J = int e^{-2x} [x^2 (x-1) kS + x^2 (x+1) kB]
 * (hard walls: I = J = 3/4, so -45/256 and -135/256).  Expanded into
 * products of single kernels, per eps^3: c, then the two factors'
 * polynomials (x^0..x^4); a shear-bending product half in each part. */
#define P_AS { 0, 1, -2, 1, 0 }	/* par area: x (x-1)^2 */
#define P_T { 0, 1, 0, 0, 0 }		/* par transverse: x */
#define P_B { 0, 0, 0, 1, 0 }		/* par bending: x^3 */
#define Q_AS { 0, 0, -1, 1, 0 }	/* perp area: x^2 (x-1) */
#define Q_B { 0, 0, 1, 1, 0 }		/* perp bending: x^2 (x+1) */
#define C_PAR (-5.0 / 16)
#define C_PERP (-15.0 / 16)
static const mob_order_product products[] = {
	{ MOB_PAR, "shear", { MOB_KERNEL_AREA, MOB_KERNEL_AREA }, C_PAR, { P_AS, P_AS } },
	{ MOB_PAR, "shear", { MOB_KERNEL_AREA, MOB_KERNEL_TRANS }, 2 * C_PAR, { P_AS, P_T } },
	{ MOB_PAR, "shear", { MOB_KERNEL_TRANS, MOB_KERNEL_TRANS }, C_PAR, { P_T, P_T } },
	{ MOB_PAR, "shear", { MOB_KERNEL_AREA, MOB_KERNEL_BEND }, C_PAR, { P_AS, P_B } },
	{ MOB_PAR, "shear", { MOB_KERNEL_TRANS, MOB_KERNEL_BEND }, C_PAR, { P_T, P_B } },
	{ MOB_PAR, "bending", { MOB_KERNEL_BEND, MOB_KERNEL_BEND }, C_PAR, { P_B, P_B } },
	{ MOB_PAR, "bending", { MOB_KERNEL_AREA, MOB_KERNEL_BEND }, C_PAR, { P_AS, P_B } },
	{ MOB_PAR, "bending", { MOB_KERNEL_TRANS, MOB_KERNEL_BEND }, C_PAR, { P_T, P_B } },
	{ MOB_PERP, "shear", { MOB_KERNEL_AREA, MOB_KERNEL_AREA }, C_PERP, { Q_AS, Q_AS } },
	{ MOB_PERP, "shear", { MOB_KERNEL_AREA, MOB_KERNEL_BEND }, C_PERP, { Q_AS, Q_B } },
	{ MOB_PERP, "bending", { MOB_KERNEL_BEND, MOB_KERNEL_BEND }, C_PERP, { Q_B, Q_B } },
	{ MOB_PERP, "bending", { MOB_KERNEL_AREA, MOB_KERNEL_BEND }, C_PERP, { Q_AS, Q_B } },
};
#define NPRODUCTS ((int)(sizeof products / sizeof products[0]))

const mob_order_product *mob_order_products(int *n)
{
	*n = NPRODUCTS;
	return products;
}

const mob_order_term *mob_order_terms(int *n)
{
	*n = NTERMS;
	return terms;
}

int mob_order_valid(int order)
{
	return order == 1 || order == 3 || order == 5;
}

static int term_applies(const mob_order_term *t, mob_dir dir, const char *part,
			int order)
{
	return t->dir == dir && !strcmp(t->part, part) && t->power <= order;
}

int mob_order_has_terms(mob_dir dir, const char *part)
{
	for (int i = 0; i < NTERMS; i++)
		if (term_applies(&terms[i], dir, part, MOB_ORDER_MAX))
			return 1;
	for (int i = 0; i < NPRODUCTS; i++)
		if (products[i].dir == dir && !strcmp(products[i].part, part))
			return 1;
	return 0;
}

static double poly_at(const mob_order_term *t, double x)
{
	double s = 0;

	for (int m = MOB_ORDER_NPOLY - 1; m >= 0; m--)
		s = s * x + t->poly[m];
	return s;
}

/* int_0^inf P(x) e^{-2x} dx = sum p_m m!/2^{m+1}: the term at k = 1. */
static double poly_moment(const mob_order_term *t)
{
	double s = 0, f = 0.5;

	for (int m = 0; m < MOB_ORDER_NPOLY; m++) {
		s += t->poly[m] * f;
		f *= (m + 1) / 2.0;
	}
	return s;
}

/* Bounds int_0^{x_lo} |P| dx and int_{X_HI}^inf |P| e^{-2x} dx (the
 * latter by X^m e^{-2X}/(2 - m/X) per power). */
static double cut_bound(const mob_order_term *t, double x_lo)
{
	double b = 0;

	for (int m = 0; m < MOB_ORDER_NPOLY; m++)
		b += fabs(t->poly[m]) *
		     (pow(x_lo, m + 1) / (m + 1) +
		      pow(X_HI, m) * exp(-2 * X_HI) / (2 - m / X_HI));
	return b;
}

/* The rate r(x) of the kernel, in units of its time scale. */
static double rate(mob_kernel_kind k, double x)
{
	switch (k) {
	case MOB_KERNEL_AREA:
		return 2 * x;
	case MOB_KERNEL_TRANS:
		return x;
	default:
		return x * x * x;
	}
}

/* Where the kernel's argument r(x) s is 1. */
static double layer(mob_kernel_kind k, double s)
{
	switch (k) {
	case MOB_KERNEL_AREA:
		return 1 / (2 * s);
	case MOB_KERNEL_TRANS:
		return 1 / s;
	default:
		return cbrt(1 / s);
	}
}

/* What an integrand needs: the term, and s, the factor of r(x) in the
 * kernel's argument (frequency: u = r/(omega T); time: y = r t/T). */
typedef struct term_ctx {
	const mob_order_term *t;
	double s;
} term_ctx;

/* P e^{-2x} (Re, Im) of u/(u + i), u = r s (s = 1/(omega T)). */
static void steady_fn(double x, void *vctx, double *out)
{
	const term_ctx *c = vctx;
	double w = poly_at(c->t, x) * exp(-2 * x), u = rate(c->t->kernel, x) * c->s;

	if (u > 1) {
		double v = 1 / u, d = 1 + v * v;

		out[0] = w / d;
		out[1] = -w * v / d;
	} else {
		double d = 1 + u * u;

		out[0] = w * u * u / d;
		out[1] = -w * u / d;
	}
}

/* P e^{-2x} (g, h) at y = r s (s = t/T). */
static void td_fn(double x, void *vctx, double *out)
{
	const term_ctx *c = vctx;
	double w = poly_at(c->t, x) * exp(-2 * x), g, h;

	mob_td_g_and_h(rate(c->t->kernel, x) * c->s, &g, &h);
	out[0] = w * g;
	out[1] = w * h;
}

/* P e^{-2x} r e^{-r s} (s = t/T). */
static void vacf_fn(double x, void *vctx, double *out)
{
	const term_ctx *c = vctx;
	double r = rate(c->t->kernel, x), arg = 2 * x + r * c->s;

	out[0] = arg > 745 ? 0 : poly_at(c->t, x) * r * exp(-arg);
}

/* The lower end: X_LO, or that fraction of the layer where the kernel
 * turns over (layer_x) when it lies lower. */
static double lower_end(double layer_x)
{
	return X_LO * fmin(1, fmax(layer_x, 1e-250));
}

/* int of fn over (0, inf) with the cut ends in err, the lower one times
 * scale[i] (a bound on |kernel| below x_lo; 1 when none is known). */
static int integrate(mob_quad_vfn fn, term_ctx *c, int nf, double layer_x,
		     const double *scale, mob_result *res)
{
	double x_lo = lower_end(layer_x);
	int st = mob_quad_logtrap_e(fn, c, nf, x_lo, X_HI, LOG_STEP, res);
	double cut = cut_bound(c->t, x_lo);

	for (int i = 0; i < nf; i++)
		res[i].err += (scale ? fmin(1, scale[i]) : 1) * cut;
	return st;
}

/* The group of a term's kernel: beta (area), beta_t/2 (transverse) or
 * beta_b^3/8 (bending), i.e. omega T; as (2/beta_b)^3 for bending so
 * that no cube overflows. */
static double inverse_omega_T(const mob_order_term *t, const mob_groups *g)
{
	switch (t->kernel) {
	case MOB_KERNEL_AREA:
		return 1 / g->beta;
	case MOB_KERNEL_TRANS:
		return 2 / g->beta_t;
	default:
		return pow(2 / g->beta_b, 3);
	}
}

static double time_scale(const mob_order_term *t, const mob_groups *g)
{
	switch (t->kernel) {
	case MOB_KERNEL_AREA:
		return g->T_l;
	case MOB_KERNEL_TRANS:
		return g->T_s;
	default:
		return g->T_b;
	}
}

/* eps^(power-1) c: the term's factor per R/z0. */
static double term_factor(const mob_order_term *t, double ratio)
{
	return t->c * pow(ratio, t->power - 1);
}

static int one_steady(const mob_order_term *t, const mob_groups *g,
		      mob_cresult *r)
{
	double s = inverse_omega_T(t, g), f = term_factor(t, g->ratio);
	double u_lo, scale[2];
	term_ctx c = { t, s };
	mob_result res[2];
	int st;

	if (s == 0 || isinf(s)) {	/* no membrane; hard wall */
		r->val = s == 0 ? 0 : f * poly_moment(t);
		r->err_re = r->err_im = 0;
		return GSL_SUCCESS;
	}
	/* below x_lo, u = r s <= u(x_lo): |Re k| <= u^2, |Im k| <= u */
	u_lo = rate(t->kernel, lower_end(layer(t->kernel, s))) * s;
	scale[0] = u_lo * u_lo;
	scale[1] = u_lo;
	st = integrate(steady_fn, &c, 2, layer(t->kernel, s), scale, res);
	r->val = f * (res[0].val + I * res[1].val);
	r->err_re = fabs(f) * res[0].err + 2 * MOB_EPS * fabs(creal(r->val));
	r->err_im = fabs(f) * res[1].err + 2 * MOB_EPS * fabs(cimag(r->val));
	return st;
}

/* t/T with T = 0 (hard wall: inf) and T = inf (no membrane: 0). */
static double scaled_time(double t, double T)
{
	if (T == 0)
		return INFINITY;
	return isinf(T) ? 0 : t / T;
}

static int one_td(const mob_order_term *t, const mob_groups *g, double time,
		  mob_td *r)
{
	double s = scaled_time(time, time_scale(t, g));
	double f = -term_factor(t, g->ratio);
	term_ctx c = { t, s };
	mob_result res[2];
	int st;

	if (s == 0 || isinf(s)) {	/* g = 0 or 1, h = 0 */
		r->delta.val = s == 0 ? 0 : f * poly_moment(t);
		r->delta.err = r->tdp.val = r->tdp.err = 0;
		return GSL_SUCCESS;
	}
	st = integrate(td_fn, &c, 2, layer(t->kernel, s), NULL, res);
	r->delta.val = f * res[0].val;
	r->delta.err = fabs(f) * res[0].err + 2 * MOB_EPS * fabs(r->delta.val);
	r->tdp.val = f * res[1].val;
	r->tdp.err = fabs(f) * res[1].err + 2 * MOB_EPS * fabs(r->tdp.val);
	return st;
}

static int one_vacf(const mob_order_term *t, const mob_groups *g, double time,
		    mob_result *r)
{
	double T = time_scale(t, g), s = scaled_time(time, T);
	double f = term_factor(t, g->ratio);
	term_ctx c = { t, s };
	int st;

	if (T == 0 || isinf(T)) {	/* hard wall: all at t = 0; none */
		r->val = r->err = 0;
		return GSL_SUCCESS;
	}
	st = integrate(vacf_fn, &c, 1, layer(t->kernel, fmax(s, 1e-300)), NULL,
		       r);
	r->val *= f / T;
	r->err = fabs(f / T) * r->err + 2 * MOB_EPS * fabs(r->val);
	return st;
}

/* ---- the second reflection: products of two integrals ----------------- */

/* Factor i of a product as a term of its own (c = 1, power 1: no eps). */
static mob_order_term factor_term(const mob_order_product *pr, int i)
{
	mob_order_term t = { pr->dir, pr->part, 1, pr->kernel[i], 1.0, { 0 } };

	memcpy(t.poly, pr->poly[i], sizeof t.poly);
	return t;
}

/* c eps^3: a product's factor per R/z0. */
static double product_factor(const mob_order_product *pr, double ratio)
{
	return pr->c * ratio * ratio * ratio;
}

static int product_steady(const mob_order_product *pr, const mob_groups *g,
			  mob_cresult *r)
{
	mob_order_term t0 = factor_term(pr, 0), t1 = factor_term(pr, 1);
	double f = product_factor(pr, g->ratio), e0, e1;
	mob_cresult a, b;
	int st = one_steady(&t0, g, &a);

	*r = (mob_cresult){ 0, 0, 0 };
	if (!st)
		st = one_steady(&t1, g, &b);
	if (st)
		return st;
	e0 = a.err_re + a.err_im;	/* bounds on |error| of each factor */
	e1 = b.err_re + b.err_im;
	r->val = f * a.val * b.val;
	/* componentwise: Re(ab) = Re a Re b - Im a Im b, Im(ab) = Re a Im b
	 * + Im a Re b, so a small Im part is not charged Re's error */
	r->err_re = fabs(f) * (fabs(creal(b.val)) * a.err_re +
			       fabs(cimag(b.val)) * a.err_im +
			       fabs(creal(a.val)) * b.err_re +
			       fabs(cimag(a.val)) * b.err_im + e0 * e1) +
		    4 * MOB_EPS * fabs(f) * (fabs(creal(a.val) * creal(b.val)) +
					     fabs(cimag(a.val) * cimag(b.val)));
	r->err_im = fabs(f) * (fabs(cimag(b.val)) * a.err_re +
			       fabs(creal(b.val)) * a.err_im +
			       fabs(cimag(a.val)) * b.err_re +
			       fabs(creal(a.val)) * b.err_im + e0 * e1) +
		    4 * MOB_EPS * fabs(f) * (fabs(creal(a.val) * cimag(b.val)) +
					     fabs(cimag(a.val) * creal(b.val)));
	return GSL_SUCCESS;
}

/* The time functions of the product of two kernels with rates y1 = a1 t,
 * y2 = a2 t (a_i = r_i/T_i), of the response K12 = K1 * K2 (convolution
 * of K_i = a_i e^{-a_i s}), as g and h of timedomain.h are of one kernel:
 *   G = int_0^t (1 - s/t) K12 ds = (y2 g(y1) - y1 g(y2))/(y2 - y1),
 *   H = t G' = int_0^t (s/t) K12 ds,   V = t K12(t),
 * evaluated without cancellation: a series below y = 2 (G = y1 y2 sum_k
 * (-1)^k h_k(y1, y2)/(k+3)!, h_k the complete symmetric polynomial, from
 * G = y1 y2 e^mu[0, 0, -y1, -y2]); above, with y1 <= y2, d = y2 - y1,
 * E = (1 - e^{-d})/d, the exponentially small W, U of
 *   G = 1 - 1/y1 - 1/y2 + W, H = 1/y1 + 1/y2 - W - U,
 *   W = e^{-y1} (y1 + y2 + y1^2 E)/(y1 y2), U = e^{-y1} (1 + y1 E),
 * and between (y1 < 2 < y2) Q = e^{-y1}(1 + y1 E) - 1: G = g(y1) + Q/y2,
 * H = -(G + Q) (tools/order4_derivation.py checks all three). */
static double exp_ratio(double d)	/* (1 - e^{-d})/d, d >= 0 */
{
	return d < 1e-300 ? 1 : -expm1(-d) / d;
}

static void pair_series(double y1, double y2, double *G, double *H)
{
	double hk = 1, p1 = 1, fact = 6, sg = 0, sh = 0;

	for (int k = 0; k < 60; k++) {
		double term = hk / fact;

		sg += term;
		sh += (k + 2) * term;
		if (fabs(term) < 1e-18 * fabs(sg))
			break;
		p1 *= y1;
		hk = -y2 * hk + (k % 2 ? p1 : -p1); /* (-1)^k h_k */
		fact *= k + 4;
	}
	*G = y1 * y2 * sg;
	*H = y1 * y2 * sh;
}

void mob_order_pair_g_and_h(double y1, double y2, double *G, double *H)
{
	double d, E, g1, h1;

	if (y1 > y2) {
		d = y1;
		y1 = y2;
		y2 = d;
	}
	if (y2 <= 2) {
		pair_series(y1, y2, G, H);
		return;
	}
	d = y2 - y1;
	E = exp_ratio(d);
	if (y1 >= 2) {
		double e1 = exp(-y1);
		double W = e1 * (y1 + y2 + y1 * y1 * E) / (y1 * y2);
		double U = e1 * (1 + y1 * E);

		*G = 1 - 1 / y1 - 1 / y2 + W;
		*H = 1 / y1 + 1 / y2 - W - U;
		return;
	}
	{
		double Q = expm1(-y1) + y1 * exp(-y1) * E;

		mob_td_g_and_h(y1, &g1, &h1);
		*G = g1 + Q / y2;
		*H = -(*G + Q);
	}
}

double mob_order_pair_v(double y1, double y2)
{
	double lo = fmin(y1, y2), hi = fmax(y1, y2);

	return lo * hi * exp(-lo) * exp_ratio(hi - lo);
}

/* The double integral of a product in the time domain: the trapezoidal
 * rule of integrate() over x (outer, factor 0) with, at each node, the
 * same rule over y (inner, factor 1); the inner rules' errors, weighted
 * as the outer rule weights its nodes, are summed in inner_err. */
typedef struct pair_ctx {
	mob_order_term t[2];
	double s[2];		/* y_i = r_i(x) s_i, s_i = t/T_i */
	double y1;		/* the outer node's y1 */
	int vacf;		/* V (one function) rather than G, H */
	double inner_err[2];
	int status;
} pair_ctx;

static void pair_inner_fn(double y, void *vctx, double *out)
{
	const pair_ctx *c = vctx;
	double w = poly_at(&c->t[1], y) * exp(-2 * y);
	double y2 = rate(c->t[1].kernel, y) * c->s[1], G, H;

	if (c->vacf) {
		out[0] = w * mob_order_pair_v(c->y1, y2);
		return;
	}
	mob_order_pair_g_and_h(c->y1, y2, &G, &H);
	out[0] = w * G;
	out[1] = w * H;
}

static void pair_outer_fn(double x, void *vctx, double *out)
{
	pair_ctx *c = vctx;
	double w = poly_at(&c->t[0], x) * exp(-2 * x);
	double y_lo = lower_end(layer(c->t[1].kernel, fmax(c->s[1], 1e-300)));
	int nf = c->vacf ? 1 : 2, st;
	mob_result in[2];

	out[0] = out[1] = 0;
	if (w == 0)
		return;
	c->y1 = rate(c->t[0].kernel, x) * c->s[0];
	st = mob_quad_logtrap_e(pair_inner_fn, c, nf, y_lo, X_HI, LOG_STEP, in);
	if (st && !c->status)
		c->status = st;
	for (int i = 0; i < nf; i++) {
		out[i] = w * in[i].val;
		/* |G|, |H|, |V| <= 1 in the cut ends */
		c->inner_err[i] += fabs(w) * x * LOG_STEP *
				   (in[i].err + cut_bound(&c->t[1], y_lo));
	}
}

/* res[0..nf-1] = int int a b e^{-2x-2y} (G, H or V) dx dy. */
static int pair_integral(pair_ctx *c, mob_result *res)
{
	int nf = c->vacf ? 1 : 2;
	double x_lo = lower_end(layer(c->t[0].kernel, fmax(c->s[0], 1e-300)));
	int st = mob_quad_logtrap_e(pair_outer_fn, c, nf, x_lo, X_HI, LOG_STEP,
				    res);
	/* the outer cut ends, times the largest inner integral (sum |b_m|
	 * m!/2^{m+1}: |G|, |H|, |V| <= 1) */
	double inner_max = 0, f = 0.5;

	for (int m = 0; m < MOB_ORDER_NPOLY; m++, f *= m / 2.0)
		inner_max += fabs(c->t[1].poly[m]) * f;
	for (int i = 0; i < nf; i++)
		res[i].err += c->inner_err[i] + inner_max * cut_bound(&c->t[0], x_lo);
	return st ? st : c->status;
}

/* Which factor of a product has a rigid kernel (T = 0: the factor is its
 * hard-wall moment at every frequency), -1 for none. */
static int rigid_factor(const mob_order_term *t, const mob_groups *g)
{
	for (int i = 0; i < 2; i++)
		if (time_scale(&t[i], g) == 0)
			return i;
	return -1;
}

static int any_absent(const mob_order_term *t, const mob_groups *g)
{
	return isinf(time_scale(&t[0], g)) || isinf(time_scale(&t[1], g));
}

static int product_td(const mob_order_product *pr, const mob_groups *g,
		      double time, mob_td *r)
{
	pair_ctx c = { { factor_term(pr, 0), factor_term(pr, 1) }, { 0, 0 },
		       0, 0, { 0, 0 }, 0 };
	double f = -product_factor(pr, g->ratio);
	int k = rigid_factor(c.t, g), st;
	mob_result res[2];

	memset(r, 0, sizeof *r);
	if (any_absent(c.t, g))
		return GSL_SUCCESS;
	if (k >= 0) {	/* the other factor's own time domain, times a moment */
		mob_td one;

		f *= -poly_moment(&c.t[k]);
		st = one_td(&c.t[1 - k], g, time, &one);
		r->delta.val = f * one.delta.val;
		r->delta.err = fabs(f) * one.delta.err + MOB_EPS * fabs(r->delta.val);
		r->tdp.val = f * one.tdp.val;
		r->tdp.err = fabs(f) * one.tdp.err + MOB_EPS * fabs(r->tdp.val);
		return st;
	}
	for (int i = 0; i < 2; i++)
		c.s[i] = time / time_scale(&c.t[i], g);
	st = pair_integral(&c, res);
	r->delta.val = f * res[0].val;
	r->delta.err = fabs(f) * res[0].err + 2 * MOB_EPS * fabs(r->delta.val);
	r->tdp.val = f * res[1].val;
	r->tdp.err = fabs(f) * res[1].err + 2 * MOB_EPS * fabs(r->tdp.val);
	return st;
}

static int product_vacf(const mob_order_product *pr, const mob_groups *g,
			double time, mob_result *r)
{
	pair_ctx c = { { factor_term(pr, 0), factor_term(pr, 1) }, { 0, 0 },
		       0, 1, { 0, 0 }, 0 };
	double f = product_factor(pr, g->ratio);
	int k = rigid_factor(c.t, g), st;

	*r = (mob_result){ 0, 0 };
	if (any_absent(c.t, g))
		return GSL_SUCCESS;
	if (k >= 0) {
		mob_result one;

		if (time_scale(&c.t[1 - k], g) == 0)
			return GSL_SUCCESS;	/* both rigid: all at t = 0 */
		f *= poly_moment(&c.t[k]);
		st = one_vacf(&c.t[1 - k], g, time, &one);
		r->val = f * one.val;
		r->err = fabs(f) * one.err + MOB_EPS * fabs(r->val);
		return st;
	}
	for (int i = 0; i < 2; i++)
		c.s[i] = time / time_scale(&c.t[i], g);
	st = pair_integral(&c, r);
	r->val *= f / time;
	r->err = fabs(f / time) * r->err + 2 * MOB_EPS * fabs(r->val);
	return st;
}

static int product_applies(const mob_order_product *pr, mob_dir dir,
			   const char *part, int order)
{
	return pr->dir == dir && !strcmp(pr->part, part) && order >= 5;
}

/* Checks the arguments common to the three sums.  The terms' normal
 * kernel is bending's alone: with tension (tension.h) they would be
 * wrong, so they are refused, never summed without it. */
static int check_args(mob_dir dir, const char *part, const mob_groups *g,
		      int order)
{
	if (!mob_order_valid(order))
		return GSL_EDOM;
	if (order > 1 && !mob_order_has_terms(dir, part))
		return GSL_EDOM;
	if (order > 1 && g->inv_T_t != 0)
		return GSL_EDOM;
	return GSL_SUCCESS;
}

/* Sums with the rounding of each addition. */
static void add_cresult(mob_cresult *r, const mob_cresult *one)
{
	r->val += one->val;
	r->err_re += one->err_re + MOB_EPS * fabs(creal(r->val));
	r->err_im += one->err_im + MOB_EPS * fabs(cimag(r->val));
}

static void add_td(mob_td *r, const mob_td *one)
{
	r->delta.val += one->delta.val;
	r->delta.err += one->delta.err + MOB_EPS * fabs(r->delta.val);
	r->tdp.val += one->tdp.val;
	r->tdp.err += one->tdp.err + MOB_EPS * fabs(r->tdp.val);
}

static void add_result(mob_result *r, const mob_result *one)
{
	r->val += one->val;
	r->err += one->err + MOB_EPS * fabs(r->val);
}

int mob_order_steady_e(mob_dir dir, const char *part, const mob_groups *g,
		       int order, mob_cresult *r)
{
	int st = check_args(dir, part, g, order);

	*r = (mob_cresult){ 0, 0, 0 };
	for (int i = 0; i < NTERMS && !st; i++) {
		mob_cresult one;

		if (!term_applies(&terms[i], dir, part, order))
			continue;
		st = one_steady(&terms[i], g, &one);
		add_cresult(r, &one);
	}
	if (!st && order >= 5) {
		mob_cresult two;

		st = mob_order_second_reflection_e(dir, part, g, &two);
		add_cresult(r, &two);
	}
	return st;
}

int mob_order_second_reflection_e(mob_dir dir, const char *part,
				  const mob_groups *g, mob_cresult *r)
{
	int st = check_args(dir, part, g, 5);

	*r = (mob_cresult){ 0, 0, 0 };
	for (int i = 0; i < NPRODUCTS && !st; i++) {
		mob_cresult one;

		if (!product_applies(&products[i], dir, part, 5))
			continue;
		st = product_steady(&products[i], g, &one);
		add_cresult(r, &one);
	}
	return st;
}

int mob_order_td_e(mob_dir dir, const char *part, const mob_groups *g,
		   double t, int order, mob_td *r)
{
	int st = check_args(dir, part, g, order);

	memset(r, 0, sizeof *r);
	for (int i = 0; i < NTERMS && !st; i++) {
		mob_td one;

		if (!term_applies(&terms[i], dir, part, order))
			continue;
		st = one_td(&terms[i], g, t, &one);
		add_td(r, &one);
	}
	for (int i = 0; i < NPRODUCTS && !st; i++) {
		mob_td one;

		if (!product_applies(&products[i], dir, part, order))
			continue;
		st = product_td(&products[i], g, t, &one);
		add_td(r, &one);
	}
	return st;
}

int mob_order_vacf_e(mob_dir dir, const char *part, const mob_groups *g,
		     double t, int order, mob_result *r)
{
	int st = check_args(dir, part, g, order);

	*r = (mob_result){ 0, 0 };
	for (int i = 0; i < NTERMS && !st; i++) {
		mob_result one;

		if (!term_applies(&terms[i], dir, part, order))
			continue;
		st = one_vacf(&terms[i], g, t, &one);
		add_result(r, &one);
	}
	for (int i = 0; i < NPRODUCTS && !st; i++) {
		mob_result one;

		if (!product_applies(&products[i], dir, part, order))
			continue;
		st = product_vacf(&products[i], g, t, &one);
		add_result(r, &one);
	}
	return st;
}

double mob_order_wall_extra(mob_dir dir, double ratio, int order)
{
	double s = 0;

	for (int i = 0; i < NTERMS; i++)
		if (terms[i].dir == dir && terms[i].power <= order)
			s += term_factor(&terms[i], ratio) * ratio *
			     poly_moment(&terms[i]);
	for (int i = 0; i < NPRODUCTS && order >= 5; i++)
		if (products[i].dir == dir) {
			mob_order_term a = factor_term(&products[i], 0);
			mob_order_term b = factor_term(&products[i], 1);

			s += product_factor(&products[i], ratio) * ratio *
			     poly_moment(&a) * poly_moment(&b);
		}
	return s;
}

double mob_order_wall_mobility(mob_dir dir, double ratio, int order)
{
	return 1 + mob_wall_coefficient(dir) * ratio +
	       mob_order_wall_extra(dir, ratio, order);
}
