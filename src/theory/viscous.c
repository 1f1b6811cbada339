/* viscous.c - the shear parts with surface viscosity (viscous.h). */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "closed.h"
#include "expint.h"
#include "quad.h"
#include "viscous.h"

#define EPS MOB_EPS
#define ERR_FLOOR DBL_MIN
/* trapezoid step in ln x: the integrands are analytic for |arg x| <
 * pi/2 (the poles lie at arg x in [-pi, -pi/2], e^{-2x} is bounded), so
 * the rule errs by ~e^{-pi^2/h} ~ 1e-21 */
#define LOG_STEP 0.2
#define X_HI 45.0	/* x^3 e^{-2x} at 45 is ~1e-34 of its peak */
#define LO_FRACTION 1e-12	/* x_lo as a fraction of the smallest feature */

/* The three weights of steady.h, w(x) = c x^lo (...) e^{-2x}:
 * transverse (3/2) x, par longitudinal (3/4) x (1-x)^2, perp (3/2) x^3.
 * Below x_lo w <= c x^lo; above X_HI w <= c x^hi e^{-2x}.  The time
 * domain weights of timedomain.h are w/(2x). */
typedef enum kind { TRANS, PAR_LONG, PERP } kind;

typedef struct weight_desc {
	double c;
	int lo, hi;
} weight_desc;

static const weight_desc weights[] = {
	[TRANS] = { 1.5, 1, 1 },
	[PAR_LONG] = { 0.75, 1, 3 },
	[PERP] = { 1.5, 3, 3 },
};

static double weight(kind k, double x)
{
	double e = exp(-2 * x);

	switch (k) {
	case TRANS: return 1.5 * x * e;
	case PAR_LONG: return 0.75 * x * (1 - x) * (1 - x) * e;
	case PERP: return 1.5 * x * x * x * e;
	}
	return 0;
}

/* The hard-wall value of a term (b = 0): -int w/(2x) dx. */
static double wall_value(kind k)
{
	switch (k) {
	case TRANS: return -3.0 / 8;
	case PAR_LONG: return -3.0 / 32;
	case PERP: return -3.0 / 16;
	}
	return 0;
}

/* int_X^inf x^m e^{-2x} dx <= X^m e^{-2X}/(2 - m/X) for X > m/2. */
static double upper_tail(double X, int m)
{
	return pow(X, m) * exp(-2 * X) / (2 - m / X);
}

double complex mob_viscous_group(double beta, double v)
{
	if (beta == 0 || isinf(v))
		return 0;
	if (v == 0)
		return beta;
	if (isinf(beta))
		return -I / v;
	return 1 / (1 / beta + I * v);
}

/* e^{i pi a/2} through the complement b = 1 - a (exact for a >= 1/2):
 * cos(pi a/2) = sin(pi b/2) is exactly 0 at a = 1, the viscous limit,
 * where cos(M_PI_2) would leave 6e-17 of an elastic part. */
double complex mob_viscous_power_factor(double omega, double w0, double a)
{
	double m = pow(omega / w0, a), b = 1 - a;

	return m * (sin(M_PI_2 * b) + I * cos(M_PI_2 * b));
}

double complex mob_viscous_group_of_inverse(double complex inv)
{
	if (!isfinite(creal(inv)) || !isfinite(cimag(inv)))
		return 0;
	if (inv == 0)
		return INFINITY;
	return 1 / inv;
}

/* ---- steady ------------------------------------------------------------- */

typedef struct steady_ctx {
	int n;
	kind k[2];
	double complex b[2];
} steady_ctx;

/* -Re and Im of w i/(b - 2ix): w (2x + |Im b|)/D and w Re b/D. */
static void steady_fn(double x, void *vc, double *out)
{
	const steady_ctx *c = vc;

	for (int i = 0; i < c->n; i++) {
		double br = creal(c->b[i]), bi = fabs(cimag(c->b[i]));
		double d = br * br + (2 * x + bi) * (2 * x + bi);
		double w = weight(c->k[i], x) / d;

		out[2 * i] = w * (2 * x + bi);
		out[2 * i + 1] = w * br;
	}
}

/* |w i/(b - 2ix)| <= w/max(|b|, 2x): the integral below x_lo. */
static double steady_lower_tail(kind k, double complex b, double x_lo)
{
	const weight_desc *d = &weights[k];
	double p = pow(x_lo, d->lo);

	return d->c * p * fmin(x_lo / ((d->lo + 1) * cabs(b)), 0.5 / d->lo);
}

/* The terms of c summed into r; terms with b = 0 (the wall) or |b| = inf
 * (no resistance) exactly, the rest by the trapezoidal rule. */
static int steady_sum(steady_ctx *c, mob_cresult *r)
{
	steady_ctx q = { 0, { TRANS, TRANS }, { 0, 0 } };
	double x_lo = 1, err_re = 0, err_im = 0;
	mob_result s[4];

	*r = (mob_cresult){ 0, 0, 0 };
	for (int i = 0; i < c->n; i++) {
		if (isnan(creal(c->b[i])) || isnan(cimag(c->b[i])) ||
		    creal(c->b[i]) < 0 || cimag(c->b[i]) > 0) {
			r->val = NAN;
			r->err_re = r->err_im = NAN;
			return GSL_EDOM;
		}
		if (c->b[i] == 0)
			r->val += wall_value(c->k[i]);
		else if (isfinite(cabs(c->b[i]))) {
			q.k[q.n] = c->k[i];
			q.b[q.n++] = c->b[i];
			x_lo = fmin(x_lo, cabs(c->b[i]) / 2);
		}
	}
	if (q.n == 0)
		return GSL_SUCCESS;
	x_lo *= LO_FRACTION;
	int st = mob_quad_logtrap_e(steady_fn, &q, 2 * q.n, x_lo, X_HI,
				    LOG_STEP, s);
	if (st)
		return st;
	for (int i = 0; i < q.n; i++) {
		const weight_desc *d = &weights[q.k[i]];
		double tails = steady_lower_tail(q.k[i], q.b[i], x_lo) +
			       0.5 * d->c * upper_tail(X_HI, d->hi - 1);

		r->val += -s[2 * i].val + I * s[2 * i + 1].val;
		err_re += s[2 * i].err + tails + 2 * EPS * s[2 * i].val;
		err_im += s[2 * i + 1].err + tails + 2 * EPS * s[2 * i + 1].val;
	}
	r->err_re = err_re + EPS * fabs(creal(r->val)) + ERR_FLOOR;
	r->err_im = err_im + EPS * fabs(cimag(r->val)) + ERR_FLOOR;
	return GSL_SUCCESS;
}

int mob_viscous_par_shear_e(double complex b, double complex bt,
			    mob_cresult *r)
{
	steady_ctx c = { 2, { TRANS, PAR_LONG }, { bt, b } };

	return steady_sum(&c, r);
}

int mob_viscous_perp_shear_e(double complex b, mob_cresult *r)
{
	steady_ctx c = { 1, { PERP, PERP }, { b, 0 } };

	return steady_sum(&c, r);
}

/* ---- closed forms (bench's second route) -------------------------------- */

/* acc += coef F, with F's bound on |error| (expint.h) in both parts. */
static void add_fn(mob_cresult *acc, double coef, const mob_cresult *f)
{
	double e = fabs(coef) * fmax(f->err_re, f->err_im);

	acc->val += coef * f->val;
	acc->err_re += e;
	acc->err_im += e;
}

static int bad_group(double complex b)
{
	return isnan(creal(b)) || isnan(cimag(b)) || creal(b) < 0 ||
	       cimag(b) > 0;
}

/* coef[0] F_lo + coef[1] F_lo+1 + ... at i b, into acc (b = 0: the wall
 * value instead, |b| = inf: nothing). */
static int closed_terms(double complex b, int lo, int n, const double *coef,
			double wall, mob_cresult *acc)
{
	mob_cresult f[3];
	int st;

	if (b == 0) {
		acc->val += wall;
		return GSL_SUCCESS;
	}
	if (!isfinite(cabs(b)))
		return GSL_SUCCESS;
	st = mob_expint_scaled_range_e(lo, lo + n - 1, I * b, f);
	for (int i = 0; i < n && !st; i++)
		add_fn(acc, coef[i], &f[i]);
	return st;
}

static void closed_rounding(mob_cresult *r, int terms)
{
	r->err_re += terms * EPS * fabs(creal(r->val));
	r->err_im += terms * EPS * fabs(cimag(r->val));
}

/* -(3/8) F_2(i bt) - (3/8) [F_2/2 - F_3 + (3/4) F_4](i b) (closed.h) */
int mob_viscous_closed_par_shear_e(double complex b, double complex bt,
				   mob_cresult *r)
{
	static const double ct[1] = { -3.0 / 8 };
	static const double cl[3] = { -3.0 / 16, 3.0 / 8, -9.0 / 32 };
	int st;

	*r = (mob_cresult){ 0, 0, 0 };
	if (bad_group(b) || bad_group(bt)) {
		r->val = NAN;
		r->err_re = r->err_im = NAN;
		return GSL_EDOM;
	}
	st = closed_terms(bt, 2, 1, ct, wall_value(TRANS), r);
	if (!st)
		st = closed_terms(b, 2, 3, cl, wall_value(PAR_LONG), r);
	closed_rounding(r, 4);
	return st;
}

/* -(9/16) F_4(i b) */
int mob_viscous_closed_perp_shear_e(double complex b, mob_cresult *r)
{
	static const double c[1] = { -9.0 / 16 };
	int st;

	*r = (mob_cresult){ 0, 0, 0 };
	if (bad_group(b)) {
		r->val = NAN;
		r->err_re = r->err_im = NAN;
		return GSL_EDOM;
	}
	st = closed_terms(b, 4, 1, c, wall_value(PERP), r);
	closed_rounding(r, 1);
	return st;
}

/* ---- time domain -------------------------------------------------------- */

/* One term of the time domain: its weight, T and v (viscous.h). */
typedef struct td_term {
	kind k;
	double T, v;
} td_term;

typedef struct td_ctx {
	int n;
	td_term term[2];
	double t;
	int vacf;	/* 1: the VACF integrand, else Delta and t Delta' */
} td_ctx;

/* f = y v/(1 + y v) and the rate 1/tau = y/(T (1 + y v)) at y = 2x. */
static void debye_at(const td_term *d, double x, double *f, double *rate)
{
	double y = 2 * x, yv = y * d->v;

	*f = yv / (1 + yv);
	*rate = isinf(d->T) ? 0 : y / (d->T * (1 + yv));
}

static void td_fn(double x, void *vc, double *out)
{
	const td_ctx *c = vc;

	for (int i = 0; i < c->n; i++) {
		const td_term *d = &c->term[i];
		double f, rate, g, h, W = weight(d->k, x) / (2 * x);

		debye_at(d, x, &f, &rate);
		if (c->vacf) {
			double s = rate * c->t;

			out[i] = s > 745 ? 0 : W * (1 - f) * rate * exp(-s);
			continue;
		}
		mob_td_g_and_h(rate * c->t, &g, &h);
		out[2 * i] = W * (f + (1 - f) * g);
		out[2 * i + 1] = W * (1 - f) * h;
	}
}

/* Below x_lo the integrands are at most (c/2) x^(lo-1) times
 * (2x v + x t/T) (Delta: f <= y v, g(s) <= s/2, s <= t y/T), x t/T
 * (t Delta') and 2x/T (VACF). */
static double td_lower_tail(const td_term *d, double t, double x_lo,
			    int which)
{
	const weight_desc *w = &weights[d->k];
	int m = w->lo + 1;
	double base = 0.5 * w->c * pow(x_lo, m) / m;
	double inv_T = isinf(d->T) ? 0 : 1 / d->T;

	switch (which) {
	case 0: return base * (2 * d->v + t * inv_T);
	case 1: return base * t * inv_T;
	default: return base * 2 * inv_T;
	}
}

/* The smallest feature: f turns at x ~ 1/(2v), g(s) at x ~ T/(2t). */
static double td_x_lo(const td_ctx *c)
{
	double x = 1;

	for (int i = 0; i < c->n; i++) {
		const td_term *d = &c->term[i];

		if (d->v > 0)
			x = fmin(x, 0.5 / d->v);
		if (c->t > 0 && d->T > 0)
			x = fmin(x, 0.5 * d->T / c->t);
	}
	return LO_FRACTION * x;
}

/* A term that needs no quadrature: the wall (T = 0 or v = inf), no
 * membrane (T = inf and v = 0).  1 when it is one, with its values. */
static int td_exact(const td_term *d, int vacf, double *a, double *b)
{
	if (d->T == 0 || isinf(d->v)) {
		*a = vacf ? 0 : -wall_value(d->k);
		*b = 0;
		return 1;
	}
	if (isinf(d->T) && d->v == 0) {
		*a = *b = 0;
		return 1;
	}
	return 0;
}

static int td_bad(const td_ctx *c)
{
	if (!(c->t >= 0) || isinf(c->t))
		return 1;
	for (int i = 0; i < c->n; i++)
		if (!(c->term[i].T >= 0) || !(c->term[i].v >= 0))
			return 1;
	return 0;
}

/* Delta and t Delta' (vacf = 0) or the VACF integral (vacf = 1, into
 * r->delta) of c's terms summed. */
static int td_sum(const td_ctx *c, mob_td *r)
{
	td_ctx q = *c;
	mob_result s[4];
	double x_lo;
	int st, nf;

	r->delta = r->tdp = (mob_result){ 0, 0 };
	if (td_bad(c))
		return GSL_EDOM;
	q.n = 0;
	for (int i = 0; i < c->n; i++) {
		double a, b;

		if (td_exact(&c->term[i], c->vacf, &a, &b)) {
			r->delta.val += a;
			r->tdp.val += b;
		} else {
			q.term[q.n++] = c->term[i];
		}
	}
	if (q.n == 0)
		return GSL_SUCCESS;
	x_lo = td_x_lo(&q);
	nf = q.vacf ? q.n : 2 * q.n;
	st = mob_quad_logtrap_e(td_fn, &q, nf, x_lo, X_HI, LOG_STEP, s);
	if (st)
		return st;
	for (int i = 0; i < q.n; i++) {
		const td_term *d = &q.term[i];
		const weight_desc *w = &weights[d->k];
		double up = 0.5 * w->c * upper_tail(X_HI, w->hi - 1);

		if (q.vacf) {
			double inv_T = 1 / d->T;

			r->delta.val += s[i].val;
			r->delta.err += s[i].err + td_lower_tail(d, q.t, x_lo, 2) +
					up * fmin(2 * X_HI * inv_T,
						  1 / (M_E * q.t)) +
					2 * EPS * s[i].val;
			continue;
		}
		r->delta.val += s[2 * i].val;
		r->delta.err += s[2 * i].err + td_lower_tail(d, q.t, x_lo, 0) +
				up + 2 * EPS * s[2 * i].val;
		r->tdp.val += s[2 * i + 1].val;
		r->tdp.err += s[2 * i + 1].err +
			      td_lower_tail(d, q.t, x_lo, 1) + up +
			      2 * EPS * s[2 * i + 1].val;
	}
	r->delta.err += EPS * fabs(r->delta.val) + ERR_FLOOR;
	r->tdp.err += EPS * fabs(r->tdp.val) + ERR_FLOOR;
	return GSL_SUCCESS;
}

int mob_viscous_td_par_shear_e(double t, double T_s, double T_l, double v_s,
			       double v_l, mob_td *r)
{
	td_ctx c = { 2, { { TRANS, 2 * T_s, v_s }, { PAR_LONG, T_l, v_l } },
		     t, 0 };

	return td_sum(&c, r);
}

int mob_viscous_td_perp_shear_e(double t, double T_l, double v_l, mob_td *r)
{
	td_ctx c = { 1, { { PERP, T_l, v_l }, { PERP, T_l, v_l } }, t, 0 };

	return td_sum(&c, r);
}

/* Delta mu(t)/mu0 = -(the integral): t > 0 only. */
static int vacf_of(td_ctx *c, mob_result *r)
{
	mob_td d;
	int st;

	if (!(c->t > 0))
		return GSL_EDOM;
	st = td_sum(c, &d);
	r->val = -d.delta.val;
	r->err = d.delta.err;
	return st;
}

int mob_viscous_vacf_par_shear_e(double t, double T_s, double T_l,
				 double v_s, double v_l, mob_result *r)
{
	td_ctx c = { 2, { { TRANS, 2 * T_s, v_s }, { PAR_LONG, T_l, v_l } },
		     t, 1 };

	return vacf_of(&c, r);
}

int mob_viscous_vacf_perp_shear_e(double t, double T_l, double v_l,
				  mob_result *r)
{
	td_ctx c = { 1, { { PERP, T_l, v_l }, { PERP, T_l, v_l } }, t, 1 };

	return vacf_of(&c, r);
}
