/* timedomain.c - membrane corrections in the time domain (timedomain.h).
 *
 * Shear parts: the x-integrals are elementary.  With
 *   J_m(a) = int x^m e^{-2x} g(a x) dx,  K_m(a) = int x^m e^{-2x} h(a x) dx = a J_m'(a)
 *   J_0 = (1 - ln(1+b)/b)/2, J_1 = a/(4(2+a)), J_2 = a(a+3)/(4(2+a)^2)   (b = a/2)
 *   K_0 = (ln(1+b)/b - 1/(1+b))/2, K_1 = a/(2(2+a)^2), K_2 = a(a+6)/(4(2+a)^3)
 * (J_2 reproduces the paper's DeltaDiffusionPerpShear).  Only J_0, K_0
 * cancel as a -> 0: a series in b there.
 * Bending parts: an alternating moment series for t/T_b <= 1e-4 (its
 * remainder is bounded by the next term, since the Taylor remainders of
 * e^{-u} are), else the trapezoidal rule in ln x (quad.h), which resolves
 * the layer at x ~ (T_b/t)^{1/3} at any t.
 * Fits: the paper's Batchelor forms integrated in closed form, by a
 * convergent series in tau^{1/2} (par) or tau^{1/3} (perp) at small tau.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "quad.h"
#include "timedomain.h"

#define SMALL_LAMBDA 1e-4  /* t/T_b below which the moment series is used */
#define X_HI 25.0          /* e^{-2x} x^5 beyond is < 6e-16 of the moments */
#define HUGE_LAMBDA 1e40   /* above, Delta is the hard wall's within 1e-12 */
#define LOG_STEP 0.0625     /* trapezoid step in ln x: error ~ e^{-pi^2/(3h)} */

/* ---- g, h and the scaled time ------------------------------------------ */

/* (-1)^{k+1}/(k+1)!, the Taylor coefficients of g. */
static const double g_coef[] = {
	1.0 / 2.0, -1.0 / 6.0, 1.0 / 24.0, -1.0 / 120.0, 1.0 / 720.0,
	-1.0 / 5040.0, 1.0 / 40320.0, -1.0 / 362880.0, 1.0 / 3628800.0,
	-1.0 / 39916800.0, 1.0 / 479001600.0, -1.0 / 6227020800.0,
	1.0 / 87178291200.0, -1.0 / 1307674368000.0,
	1.0 / 20922789888000.0, -1.0 / 355687428096000.0,
	1.0 / 6402373705728000.0,
};
#define N_GCOEF ((int)(sizeof g_coef / sizeof g_coef[0]))

/* g(y) and h(y) for y >= 0; Taylor below 1/2, where 1 - (1-e^{-y})/y
 * cancels (17 terms leave < 1e-18 relative). */
static void g_and_h(double y, double *g, double *h)
{
	if (y < 0.5) {
		double sg = 0, sh = 0;
		int k;

		for (k = N_GCOEF; k >= 1; k--) {
			sg = sg * y + g_coef[k - 1];
			sh = sh * y + k * g_coef[k - 1];
		}
		*g = sg * y;
		*h = sh * y;
	} else if (y > 50) {
		/* e^{-y} (1 + y) < 1e-20: drop it and save the exp */
		*g = 1 - 1 / y;
		*h = 1 / y;
	} else {
		double e = exp(-y), q = (1 - e) / y;

		*g = 1 - q;
		*h = q - e;
	}
}

void mob_td_g_and_h(double y, double *g, double *h)
{
	g_and_h(y, g, h);
}

/* a = c t/T with the limits T = 0 (a = inf) and T = inf (a = 0). */
static int scaled_time(double t, double T, double c, double *a)
{
	if (!(t >= 0) || !(T >= 0))
		return GSL_EDOM;
	if (isinf(T))
		*a = 0;
	else if (T == 0)
		*a = INFINITY;
	else
		*a = c * t / T;
	return GSL_SUCCESS;
}

static mob_result res_scale(mob_result r, double c)
{
	mob_result o = { c * r.val, fabs(c) * r.err + MOB_EPS * fabs(c * r.val) };

	return o;
}

/* ---- shear: J_m, K_m -------------------------------------------------- */

typedef struct jk {
	mob_result j[3], k[3];
} jk;

/* J_0 and K_0 by series in b = a/2 for b < 0.1 (alternating, terms
 * decreasing: the remainder is below the next term). */
static void jk0(double a, jk *r)
{
	double b = a / 2;

	if (isinf(a)) {
		r->j[0] = (mob_result){ 0.5, 0 };
		r->k[0] = (mob_result){ 0, 0 };
	} else if (b < 0.1) {
		double p = b, sj = 0, sk = 0;
		int n;

		for (n = 1; n <= 18; n++, p *= -b) {
			sj += p / (n + 1);
			sk += p * n / (n + 1);
		}
		r->j[0] = (mob_result){ sj / 2, fabs(p) / 2 + 2 * MOB_EPS * sj };
		r->k[0] = (mob_result){ sk / 2, fabs(p) / 2 + 2 * MOB_EPS * sk };
	} else {
		double q = log1p(b) / b, w = 1 / (1 + b);

		r->j[0] = (mob_result){ (1 - q) / 2, 2 * MOB_EPS * (1 + q) };
		r->k[0] = (mob_result){ (q - w) / 2, 2 * MOB_EPS * (q + w) };
	}
}

/* J_m, K_m for m = 0, 1, 2, written in ratios that neither overflow nor
 * cancel for large a. */
static void jk_all(double a, jk *r)
{
	jk0(a, r);
	if (isinf(a)) {
		r->j[1] = (mob_result){ 0.25, 0 };
		r->j[2] = (mob_result){ 0.25, 0 };
		r->k[1] = r->k[2] = (mob_result){ 0, 0 };
		return;
	}
	double u = a / (2 + a), v = 1 / (2 + a);

	r->j[1].val = u / 4;
	r->j[2].val = u * ((a + 3) * v) / 4;
	r->k[1].val = u * v / 2;
	r->k[2].val = u * ((a + 6) * v) * v / 4;
	r->j[1].err = 4 * MOB_EPS * r->j[1].val;
	r->j[2].err = 6 * MOB_EPS * r->j[2].val;
	r->k[1].err = 6 * MOB_EPS * r->k[1].val;
	r->k[2].err = 8 * MOB_EPS * r->k[2].val;
}

/* c0 r0 + c1 r1 + c2 r2 with the errors and the rounding of the sum. */
static mob_result combine3(const mob_result *r, double c0, double c1,
			   double c2)
{
	mob_result o;
	double s = c0 * r[0].val + c1 * r[1].val + c2 * r[2].val;

	o.val = s;
	o.err = fabs(c0) * r[0].err + fabs(c1) * r[1].err + fabs(c2) * r[2].err +
		3 * MOB_EPS * (fabs(c0 * r[0].val) + fabs(c1 * r[1].val) +
			       fabs(c2 * r[2].val));
	return o;
}

static mob_result res_add(mob_result x, mob_result y)
{
	mob_result o = { x.val + y.val,
			 x.err + y.err + MOB_EPS * fabs(x.val + y.val) };

	return o;
}

int mob_td_par_shear_e(double t, double T_s, double T_l, mob_td *r)
{
	double as, al;
	jk s, l;

	if (scaled_time(t, T_s, 1, &as) || scaled_time(t, T_l, 2, &al))
		return GSL_EDOM;
	jk_all(as, &s);
	jk_all(al, &l);
	/* (3/4) J_0(t/T_s) + (3/8) [J_0 - 2 J_1 + J_2](2t/T_l) */
	r->delta = res_add(res_scale(s.j[0], 0.75),
			   combine3(l.j, 0.375, -0.75, 0.375));
	r->tdp = res_add(res_scale(s.k[0], 0.75),
			 combine3(l.k, 0.375, -0.75, 0.375));
	return GSL_SUCCESS;
}

int mob_td_perp_shear_e(double t, double T_l, mob_td *r)
{
	double al;
	jk l;

	if (scaled_time(t, T_l, 2, &al))
		return GSL_EDOM;
	jk_all(al, &l);
	r->delta = res_scale(l.j[2], 0.75);
	r->tdp = res_scale(l.k[2], 0.75);
	return GSL_SUCCESS;
}

/* ---- tension without bending: the J_m, K_m of the shear parts ---------- */

/* (3/8) J_2(t/T_t) (par) and (3/4) [J_0 + 2 J_1 + J_2](t/T_t) (perp):
 * the normal part with tension alone (tension.h); m is J (delta) or K
 * (t delta'). */
static mob_result tension_part(const mob_result m[3], int perp)
{
	return perp ? res_scale(combine3(m, 1, 2, 1), 0.75)
		    : res_scale(m[2], 0.375);
}

static int td_tension(double t, double T_t, int perp, mob_td *r)
{
	double a;
	jk l;

	if (scaled_time(t, T_t, 1, &a))
		return GSL_EDOM;
	jk_all(a, &l);
	r->delta = tension_part(l.j, perp);
	r->tdp = tension_part(l.k, perp);
	return GSL_SUCCESS;
}

int mob_td_par_tension_e(double t, double T_t, mob_td *r)
{
	return td_tension(t, T_t, 0, r);
}

int mob_td_perp_tension_e(double t, double T_t, mob_td *r)
{
	return td_tension(t, T_t, 1, r);
}

/* ---- bending: moment series and quadrature ----------------------------- */

/* W(n)/M(n) with M(n) = n!/2^{n+1}, W(n) = int w(x) x^n e^{-2x} dx,
 * w = x^2 (par) or (1+x)^2 (perp). */
static double weight_ratio(int perp, double n)
{
	double r2 = (n + 1) * (n + 2) / 4;

	return perp ? 1 + (n + 1) + r2 : r2;
}

/* int w e^{-2x} g(lam x^3), and with h, by the moment series
 * sum_k (-1)^{k+1} lam^k/(k+1)! W(3k) (h: times k).  GSL_EMAXITER if the
 * terms do not fall below 1e-17 of the sum before they start to grow. */
static int bend_series(double lam, int perp, mob_result *ig, mob_result *ih)
{
	double a = 3 * lam / 16;  /* lam/2! M(3) */
	double sg = 0, sh = 0, sabs = 0, prev = INFINITY;
	int k;

	for (k = 1; k <= 40; k++) {
		double term = a * weight_ratio(perp, 3 * k);
		double sgn = (k & 1) ? 1 : -1;

		if (k * term > prev)
			return GSL_EMAXITER;
		if (term < 1e-17 * fabs(sg) && k * term < 1e-17 * fabs(sh)) {
			/* the remainder bounds of the header comment */
			ig->val = sg;
			ig->err = term + 2 * MOB_EPS * sabs;
			ih->val = sh;
			ih->err = term * (k + 2) + 2 * MOB_EPS * k * sabs;
			return GSL_SUCCESS;
		}
		sg += sgn * term;
		sh += sgn * k * term;
		sabs += term;
		prev = k * term;
		a *= lam / (k + 2) * (3.0 * k + 1) * (3.0 * k + 2) * (3.0 * k + 3) / 8;
	}
	return GSL_EMAXITER;
}

/* int w x^3 e^{-2x - lam x^3} = sum_k (-lam)^k/k! W(3k+3). */
static int vacf_series(double lam, int perp, mob_result *iv)
{
	double b = 3.0 / 8;  /* M(3) */
	double s = 0, sabs = 0, prev = INFINITY;
	int k;

	for (k = 0; k <= 40; k++) {
		double term = b * weight_ratio(perp, 3 * k + 3);

		if (term > prev)
			return GSL_EMAXITER;
		if (k > 0 && term < 1e-17 * fabs(s)) {
			iv->val = s;
			iv->err = term + 2 * MOB_EPS * sabs;
			return GSL_SUCCESS;
		}
		s += (k & 1) ? -term : term;
		sabs += term;
		prev = term;
		b *= lam / (k + 1) * (3.0 * k + 4) * (3.0 * k + 5) * (3.0 * k + 6) / 8;
	}
	return GSL_EMAXITER;
}

typedef struct bend_ctx {
	double lam;
	int perp;
} bend_ctx;

static double bend_weight(const bend_ctx *c, double x)
{
	return c->perp ? (1 + x) * (1 + x) : x * x;
}

static void bend_delta_fn(double x, void *ctx, double *out)
{
	const bend_ctx *c = ctx;
	double g, h, w = bend_weight(c, x) * exp(-2 * x);

	g_and_h(c->lam * x * x * x, &g, &h);
	out[0] = w * g;
	out[1] = w * h;
}

static void bend_vacf_fn(double x, void *ctx, double *out)
{
	const bend_ctx *c = ctx;
	double x3 = x * x * x, arg = 2 * x + c->lam * x3;

	/* e^{-750} underflows: skip the exp */
	out[0] = arg > 750 ? 0 : bend_weight(c, x) * x3 * exp(-arg);
}

/* int_0^{x_lo} w x^3 dx: bounds what lies below the quadrature's range
 * (g, h <= y/2 there, and e^{-2x - lam x^3} <= 1). */
static double below_bound(int perp, double x_lo)
{
	double x4 = x_lo * x_lo * x_lo * x_lo;

	return perp ? (1 + x_lo) * (1 + x_lo) * x4 / 4 : x4 * x_lo * x_lo / 6;
}

/* int_{X}^inf w x^3 e^{-2x} dx <= (1+1/X)^2 X^5 e^{-2X}/(2 - 5/X); doubled
 * because the rule's nodes above X_HI sum to more than the integral. */
static double above_bound(void)
{
	double X = X_HI, r = 1 + 1 / X;

	return 2 * r * r * pow(X, 5) * exp(-2 * X) / (2 - 5 / X);
}

/* The lower end, a fraction of the layer x_c = lam^{-1/3} (or of 1) where
 * the integrand, ~ x^6 (par) or x^4 (perp) in d ln x, has fallen by 1e-16. */
static double quad_x_lo(double lam, int perp)
{
	return (perp ? 1e-4 : 2e-3) * fmin(1, cbrt(1 / lam));
}

static int bend_quad(double lam, int perp, mob_result *ig, mob_result *ih)
{
	bend_ctx c = { lam, perp };
	mob_result r[2];
	double x_lo = quad_x_lo(lam, perp), yX = lam * X_HI * X_HI * X_HI;
	double up = above_bound() / (X_HI * X_HI * X_HI);
	int st;

	st = mob_quad_logtrap_e(bend_delta_fn, &c, 2, x_lo, X_HI, LOG_STEP, r);
	if (st)
		return st;
	/* g(y)/y and h(y)/y decrease: the tails are below phi(lam X^3)/X^3
	 * times the moment bound; below x_lo, g, h <= lam x^3/2. */
	ig->val = r[0].val;
	ig->err = r[0].err + lam / 2 * below_bound(perp, x_lo) +
		  up * fmin(1, yX / 2);
	ih->val = r[1].val;
	ih->err = r[1].err + lam / 2 * below_bound(perp, x_lo) +
		  up * fmin(yX / 2, 1 / yX);
	return GSL_SUCCESS;
}

static int vacf_quad(double lam, int perp, mob_result *iv)
{
	bend_ctx c = { lam, perp };
	double x_lo = quad_x_lo(lam, perp);
	int st;

	st = mob_quad_logtrap_e(bend_vacf_fn, &c, 1, x_lo, X_HI, LOG_STEP, iv);
	if (st)
		return st;
	iv->err += below_bound(perp, x_lo) +
		   above_bound() * exp(-lam * X_HI * X_HI * X_HI);
	return GSL_SUCCESS;
}

/* W(0) = int w e^{-2x}: the hard-wall values of the g-integrals. */
static double bend_wall(int perp)
{
	return perp ? 1.25 : 0.25;
}

/* For x_c = lam^{-1/3} < 1: int w e^{-2x} (1 - g) <= int w e^{-2x}
 * min(1, 1/y) <= 7 x_c and int w e^{-2x} h <= 4 x_c (w <= 4 on [0, 1]). */
static int td_bending_huge(double lam, int perp, double coef, mob_td *r)
{
	double xc = cbrt(1 / lam);

	r->delta = (mob_result){ coef * bend_wall(perp), coef * 7 * xc };
	r->tdp = (mob_result){ 0, coef * 4 * xc };
	return GSL_SUCCESS;
}

static int td_bending(double t, double T_b, int perp, mob_td *r)
{
	double lam, coef = perp ? 0.75 : 0.375;
	mob_result ig, ih;
	int st;

	if (scaled_time(t, T_b, 1, &lam))
		return GSL_EDOM;
	if (lam == 0 || isinf(lam)) {
		r->delta = (mob_result){ lam == 0 ? 0 : coef * bend_wall(perp), 0 };
		r->tdp = (mob_result){ 0, 0 };
		return GSL_SUCCESS;
	}
	if (lam > HUGE_LAMBDA)
		return td_bending_huge(lam, perp, coef, r);
	st = GSL_EMAXITER;
	if (lam <= SMALL_LAMBDA)
		st = bend_series(lam, perp, &ig, &ih);
	if (st)
		st = bend_quad(lam, perp, &ig, &ih);
	if (st)
		return st;
	r->delta = res_scale(ig, coef);
	r->tdp = res_scale(ih, coef);
	return GSL_SUCCESS;
}

int mob_td_par_bending_e(double t, double T_b, mob_td *r)
{
	return td_bending(t, T_b, 0, r);
}

int mob_td_perp_bending_e(double t, double T_b, mob_td *r)
{
	return td_bending(t, T_b, 1, r);
}

/* ---- VACF ----------------------------------------------------------- */

/* 1/(T (2 + t/T)^2) = int x e^{-2x - x t/T} dx / T, without overflow. */
static double vacf_x1(double t, double T)
{
	return 1 / ((2 * T + t) * (2 + t / T));
}

int mob_vacf_par_shear_e(double t, double T_s, double T_l, mob_result *r)
{
	double as, al, vs = 0, vl = 0;

	if (scaled_time(t, T_s, 1, &as) || scaled_time(t, T_l, 2, &al))
		return GSL_EDOM;
	/* T = 0 (hard wall) acts only at t = 0; T = inf not at all */
	if (isfinite(as) && T_s > 0 && isfinite(T_s))
		vs = vacf_x1(t, T_s);
	if (isfinite(al) && T_l > 0 && isfinite(T_l)) {
		/* int x (1-x)^2 e^{-cx} = ((c-2)^2 + 2)/c^4, c = 2 + a */
		double v = 1 / (2 + al), u = al * v;

		vl = (u * u + 2 * v * v) * v * v / T_l;
	}
	r->val = -0.75 * (vs + vl);
	r->err = 8 * MOB_EPS * fabs(r->val);
	return GSL_SUCCESS;
}

int mob_vacf_perp_shear_e(double t, double T_l, mob_result *r)
{
	double al, s;

	if (scaled_time(t, T_l, 1, &al))
		return GSL_EDOM;
	r->val = 0;
	r->err = 0;
	if (isfinite(al) && T_l > 0 && isfinite(T_l)) {
		/* -(3/2) 6/c^4/T_l with c = 2(1 + t/T_l) */
		s = 1 + al;
		r->val = -9.0 / 16 / ((T_l + t) * s * s * s);
		r->err = 8 * MOB_EPS * fabs(r->val);
	}
	return GSL_SUCCESS;
}

/* The normal part with tension alone: with c = 2 + t/T_t and v = 1/c,
 * -(3/8) int x^3 e^{-cx}/T_t = -(9/4)/(T_t c^4) (par) and
 * -(3/4) int x (1+x)^2 e^{-cx}/T_t = -(3/4) v (1 + 4v + 6v^2)/(2 T_t + t)
 * (perp), T_t c = 2 T_t + t without overflow. */
static int vacf_tension(double t, double T_t, int perp, mob_result *r)
{
	double a, v, d;

	if (scaled_time(t, T_t, 1, &a))
		return GSL_EDOM;
	*r = (mob_result){ 0, 0 };
	if (!isfinite(a) || !(T_t > 0) || isinf(T_t))
		return GSL_SUCCESS;
	v = 1 / (2 + a);
	d = 2 * T_t + t;
	r->val = perp ? -0.75 * v * (1 + v * (4 + 6 * v)) / d
		      : -2.25 * v * v * v / d;
	r->err = 8 * MOB_EPS * fabs(r->val);
	return GSL_SUCCESS;
}

int mob_vacf_par_tension_e(double t, double T_t, mob_result *r)
{
	return vacf_tension(t, T_t, 0, r);
}

int mob_vacf_perp_tension_e(double t, double T_t, mob_result *r)
{
	return vacf_tension(t, T_t, 1, r);
}

static int vacf_bending(double t, double T_b, int perp, mob_result *r)
{
	double lam, coef = perp ? -0.75 : -0.375;
	mob_result iv;
	int st;

	if (scaled_time(t, T_b, 1, &lam))
		return GSL_EDOM;
	if (isinf(lam) || isinf(T_b)) {
		*r = (mob_result){ 0, 0 };
		return GSL_SUCCESS;
	}
	st = GSL_EMAXITER;
	if (lam <= SMALL_LAMBDA)
		st = vacf_series(lam, perp, &iv);
	if (st)
		st = vacf_quad(lam, perp, &iv);
	if (st)
		return st;
	*r = res_scale(iv, coef / T_b);
	return GSL_SUCCESS;
}

int mob_vacf_par_bending_e(double t, double T_b, mob_result *r)
{
	return vacf_bending(t, T_b, 0, r);
}

int mob_vacf_perp_bending_e(double t, double T_b, mob_result *r)
{
	return vacf_bending(t, T_b, 1, r);
}

/* ---- the paper's Batchelor fits --------------------------------------- */

/* With m(t) = -(c0/T_b) f(tau), tau = c t/T_b, Delta = (c0/c) F(tau) and
 * t Delta' = (c0/c) G(tau): G = (1/tau) int_0^tau u f du, F = int_0^tau f - G. */

/* Par: f = (1 + s)^{-4}, s = tau^{1/2}.  Series in s below 1/2:
 *   F = sum (-1)^n C(n+3,3) 4 s^{n+2}/((n+2)(n+4)),
 *   G = sum (-1)^n C(n+3,3) 2 s^{n+2}/(n+4)
 * (terms fall by 2/3 or faster from n = 8: remainder < 3 next terms). */
static void fit_par_fg(double s, mob_result *F, mob_result *G)
{
	if (s < 0.5) {
		double c = 1, p = s * s, sf = 0, sg = 0;
		int n;

		for (n = 0; n < 90; n++) {
			sf += c * p * 4 / ((n + 2.0) * (n + 4));
			sg += c * p * 2 / (n + 4.0);
			c *= -(n + 4.0) / (n + 1);
			p *= s;
		}
		F->val = sf;
		G->val = sg;
		F->err = 3 * fabs(c * p) + 16 * MOB_EPS * sf;
		G->err = 3 * fabs(c * p) + 16 * MOB_EPS * sg;
	} else if (isinf(s)) {
		*F = (mob_result){ 1.0 / 3, 0 };
		*G = (mob_result){ 0, 0 };
	} else {
		double w = 1 / (1 + s), lw = log1p(s);
		double A = 1.0 / 3 - w * w + 2.0 / 3 * w * w * w;
		double B = 2 * (lw + 3 * w - 1.5 * w * w + w * w * w / 3 - 11.0 / 6);
		double eB = 8 * MOB_EPS * (lw + 7);

		G->val = B / s / s;
		G->err = eB / s / s + 2 * MOB_EPS * fabs(G->val);
		F->val = A - G->val;
		F->err = 8 * MOB_EPS + G->err + MOB_EPS * fabs(F->val);
	}
}

/* Perp: f = (1 + s^2)^{-2}, s = tau^{1/3}.  Series in s below 1/2:
 *   F = sum (-1)^n (n+1) 9 s^{2n+3}/((2n+3)(2n+6)),
 *   G = sum (-1)^n (n+1) 3 s^{2n+3}/(2n+6)   (ratio < 1/2: remainder < 2 next). */
static void fit_perp_fg(double s, mob_result *F, mob_result *G)
{
	if (s < 0.5) {
		double p = s * s * s, sf = 0, sg = 0;
		int n;

		for (n = 0; n < 30; n++) {
			double sg_n = (n & 1) ? -1.0 : 1.0;

			sf += sg_n * (n + 1) * 9 * p / ((2 * n + 3.0) * (2 * n + 6));
			sg += sg_n * (n + 1) * 3 * p / (2 * n + 6.0);
			p *= s * s;
		}
		F->val = sf;
		G->val = sg;
		F->err = 2 * 31 * 9 * p / (63.0 * 66) + 8 * MOB_EPS * sf;
		G->err = 2 * 31 * 3 * p / 66.0 + 8 * MOB_EPS * sg;
	} else if (isinf(s)) {
		*F = (mob_result){ 0.75 * M_PI, 0 };
		*G = (mob_result){ 0, 0 };
	} else {
		double A = 1.5 * (atan(s) - 1 / (s + 1 / s));

		if (s > 1e50) {
			G->val = 1.5 / s;  /* B/s^3 = (3/2)(1/s + O(ln s/s^3)) */
			G->err = 1.5 * 4 * log(s) / (s * s * s);
		} else {
			double P = s * s, lp = log1p(P);
			double B = 1.5 * (P - 2 * lp + P / (1 + P));

			G->val = B / (s * s * s);
			G->err = 1.5 * 8 * MOB_EPS * (2 * P + 2 * lp) / (s * s * s);
		}
		G->err += 2 * MOB_EPS * fabs(G->val);
		F->val = A - G->val;
		F->err = 8 * MOB_EPS * 1.5 * (M_PI / 2 + 1) + G->err +
			 MOB_EPS * fabs(F->val);
	}
}

static int td_fit(double t, double T_b, int perp, mob_td *r)
{
	double c = perp ? 9 * M_PI / 4 : 2.5, tau, K, s;
	mob_result F, G;

	/* c0/c: (45/64)/(5/2) = 9/32 and (45/16)/(9 pi/4) = 5/(4 pi) */
	K = perp ? 5 / (4 * M_PI) : 9.0 / 32;
	if (scaled_time(t, T_b, c, &tau))
		return GSL_EDOM;
	s = perp ? cbrt(tau) : sqrt(tau);
	if (perp)
		fit_perp_fg(s, &F, &G);
	else
		fit_par_fg(s, &F, &G);
	r->delta = res_scale(F, K);
	r->tdp = res_scale(G, K);
	return GSL_SUCCESS;
}

int mob_td_par_bending_fit_e(double t, double T_b, mob_td *r)
{
	return td_fit(t, T_b, 0, r);
}

int mob_td_perp_bending_fit_e(double t, double T_b, mob_td *r)
{
	return td_fit(t, T_b, 1, r);
}

static int vacf_fit(double t, double T_b, int perp, mob_result *r)
{
	double c = perp ? 9 * M_PI / 4 : 2.5, tau, s, d;

	if (scaled_time(t, T_b, c, &tau))
		return GSL_EDOM;
	*r = (mob_result){ 0, 0 };
	if (isinf(tau) || isinf(T_b))
		return GSL_SUCCESS;
	/* -(45/64)/(T_b (1 + tau^{1/2})^4), -(45/16)/(T_b (1 + tau^{2/3})^2) */
	if (perp) {
		s = cbrt(tau);
		d = 1 + s * s;
		r->val = -45.0 / 16 / (T_b * d) / d;
	} else {
		d = 1 + sqrt(tau);
		r->val = -45.0 / 64 / (T_b * d) / (d * d * d);
	}
	r->err = 8 * MOB_EPS * fabs(r->val);
	return GSL_SUCCESS;
}

int mob_vacf_par_bending_fit_e(double t, double T_b, mob_result *r)
{
	return vacf_fit(t, T_b, 0, r);
}

int mob_vacf_perp_bending_fit_e(double t, double T_b, mob_result *r)
{
	return vacf_fit(t, T_b, 1, r);
}
