/* fdt_panels.c - the FDT integrals by fixed Gauss-Legendre panels and an
 * asymptotic tail (fdt_panels.h). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "fdt_panels.h"

#define U0 1e-12	/* below: the kernels are constant */
#define K_PERIODS 32	/* A = 2 pi K */
#define TAIL_PANELS 400	/* at most, of width 1 in ln u beyond A */

/* The two sums and what bounds their error. */
typedef struct sums {
	double c, s;		/* C and S */
	double err_c, err_s;	/* rule, callback and tail errors */
	double abs_c, abs_s;	/* sums of |terms|, for the rounding */
} sums;

typedef struct route {
	mob_fdt_mobility f;
	void *ctx;
	double t;
	int status;
	gsl_integration_glfixed_table *lo, *hi;	/* 10 and 12 nodes */
} route;

/* F(u) and its err; a failure is kept in r->status (F = 0 then). */
static double F_at(route *r, double u, double *err)
{
	double complex m;
	int st;

	*err = 0;
	if (r->status)
		return 0;
	st = r->f(u / r->t, r->ctx, &m, err);
	if (!st && !isfinite(creal(m)))
		st = GSL_ERANGE;
	if (st) {
		r->status = st;
		return 0;
	}
	return creal(m);
}

static double kernel_c(double u)	/* (1 - cos u)/u^2 without cancellation */
{
	double h = sin(u / 2) / u;

	return 2 * h * h;
}

static double kernel_s(double u)
{
	return sin(u) / u;
}

/* One rule over [a, b] in v, u = e^v when in_log (Jacobian u), else u = v:
 * the C and S integrals and the callback's err under each kernel. */
static void rule(route *r, const gsl_integration_glfixed_table *tab,
		 double a, double b, int in_log, double *out)
{
	out[0] = out[1] = out[2] = out[3] = out[4] = out[5] = 0;
	for (size_t i = 0; i < tab->n; i++) {
		double v, w, err, u, F, kc, ks;

		gsl_integration_glfixed_point(a, b, i, &v, &w, tab);
		u = in_log ? exp(v) : v;
		if (in_log)
			w *= u;
		F = F_at(r, u, &err);
		kc = kernel_c(u);
		ks = kernel_s(u);
		out[0] += w * F * kc;
		out[1] += w * F * ks;
		out[2] += w * err * kc;
		out[3] += w * err * fabs(ks);
		out[4] += fabs(w * F * kc);
		out[5] += fabs(w * F * ks);
	}
}

/* Adds one panel: the 12-node value, the 10-node difference as its bound. */
static void panel(route *r, sums *s, double a, double b, int in_log)
{
	double l[6], h[6];

	rule(r, r->lo, a, b, in_log, l);
	rule(r, r->hi, a, b, in_log, h);
	s->c += h[0];
	s->s += h[1];
	s->err_c += fabs(h[0] - l[0]) + h[2];
	s->err_s += fabs(h[1] - l[1]) + h[3];
	s->abs_c += h[4];
	s->abs_s += h[5];
}

/* int_A^inf F/u^2 du on panels of width 1 in ln u, 12 nodes (the 10-node
 * difference bounds each), until a panel adds below 1e-18 of the sum. */
static void flat_tail(route *r, sums *s, double A)
{
	for (int k = 0; k < TAIL_PANELS && !r->status; k++) {
		double a = log(A) + k, c = 0, c10 = 0, abs = 0, e = 0;

		for (int pass = 0; pass < 2; pass++) {
			const gsl_integration_glfixed_table *tab = pass ? r->hi : r->lo;
			double sum = 0;

			for (size_t i = 0; i < tab->n; i++) {
				double v, w, err, u, F;

				gsl_integration_glfixed_point(a, a + 1, i, &v, &w, tab);
				u = exp(v);
				F = F_at(r, u, &err);
				sum += w * F / u;	/* F/u^2 times the Jacobian u */
				if (pass) {
					abs += fabs(w * F / u);
					e += w * err / u;
				}
			}
			if (pass)
				c = sum;
			else
				c10 = sum;
		}
		s->c += c;
		s->err_c += fabs(c - c10) + e;
		s->abs_c += abs;
		if (abs < 1e-18 * s->abs_c && k > 2)
			break;
	}
}

/* Seven-point central differences: the first and third derivatives
 * (the tails' asymptotic series of both routes). */
static const double d1[7] = { -1, 9, -45, 0, 45, -9, 1 };	/* /60 */
static const double d3[7] = { 1, -8, 13, 0, -13, 8, -1 };	/* /8 */

/* The oscillatory tails from A = 2 pi K by their asymptotic series, with
 * f^(n) by seven-point central differences of step A/100 (the
 * stencils err by ~(h/A)^6 n!-ish factors: 1e-9 of f' at A/100). */
static void oscillatory_tail(route *r, sums *s, double A)
{
	static const double d2[7] = { 2, -27, 270, -490, 270, -27, 2 }; /* /180 */
	static const double d4[7] = { -1, 12, -39, 56, -39, 12, -1 };	 /* /6 */
	double h = A / 100, fc[7], fs[7], e[7];
	double c1 = 0, c3 = 0, s0, s2 = 0, s4 = 0, emax = 0;

	for (int k = 0; k < 7; k++) {
		double u = A + (k - 3) * h, F = F_at(r, u, &e[k]);

		fc[k] = F / (u * u);
		fs[k] = F / u;
		emax = fmax(emax, e[k] / u);
	}
	for (int k = 0; k < 7; k++) {
		c1 += d1[k] * fc[k];
		c3 += d3[k] * fc[k];
		s2 += d2[k] * fs[k];
		s4 += d4[k] * fs[k];
	}
	c1 /= 60 * h;
	c3 /= 8 * h * h * h;
	s0 = fs[3];
	s2 /= 180 * h * h;
	s4 /= 6 * h * h * h * h;
	/* int_A^inf f cos = -f' + f''' - ...; int_A^inf f sin = f - f'' + f'''' */
	s->c -= -c1 + c3;
	s->s += s0 - s2 + s4;
	/* the next terms ~ f^(5), f^(6) ~ (n+1)(n+2)/A^2 times the last, the
	 * differences' own error (~1e-2 of the highest), and F's err */
	s->err_c += fabs(c3) * (42 / (A * A) + 1e-2) + 2 * emax / A;
	s->err_s += fabs(s4) * (56 / (A * A) + 1e-2) + 2 * emax;
	s->abs_c += fabs(c1) + fabs(c3);
	s->abs_s += fabs(s0) + fabs(s2) + fabs(s4);
}

static int run(route *r, mob_result *ratio, mob_result *alpha)
{
	sums s = { 0 };
	double A = 2 * M_PI * K_PERIODS, err0, F0, Flo;

	/* [0, U0]: the kernels are 1/2 and 1 to O(U0^2); F may still move
	 * (its sqrt(u) term): the change over three decades below bounds it */
	F0 = F_at(r, U0, &err0);
	Flo = F_at(r, U0 * 1e-3, &err0);
	s.c = F0 * U0 / 2;
	s.s = F0 * U0;
	s.err_c = (fabs(F0 - Flo) + err0) * U0 / 2;
	s.err_s = (fabs(F0 - Flo) + err0) * U0;
	for (double v = log(U0); v < log(M_PI) && !r->status; v += 1)
		panel(r, &s, v, fmin(v + 1, log(M_PI)), 1);
	for (int k = 1; k < 2 * K_PERIODS && !r->status; k++)
		panel(r, &s, k * M_PI, (k + 1) * M_PI, 0);
	flat_tail(r, &s, A);
	oscillatory_tail(r, &s, A);
	if (r->status)
		return r->status;
	s.err_c += 8 * MOB_EPS * s.abs_c;
	s.err_s += 8 * MOB_EPS * s.abs_s;
	ratio->val = (2 / M_PI) * s.c;
	ratio->err = (2 / M_PI) * s.err_c + MOB_EPS * fabs(ratio->val);
	if (alpha) {
		alpha->val = s.s / s.c;
		alpha->err = fabs(alpha->val) *
			     (s.err_s / fabs(s.s) + s.err_c / fabs(s.c) + 2 * MOB_EPS);
	}
	return GSL_SUCCESS;
}

/* ---- the VACF: a cosine transform ----------------------------------------- */

/* The cosine integral of G = F - m_inf and what bounds its error. */
typedef struct cosine_sum {
	double v;	/* the integral */
	double err;	/* rule, callback and tail errors */
	double abs;	/* sum of |terms|, for the rounding */
} cosine_sum;

/* int_a^b G cos u du by one rule (in v = ln u when in_log); the
 * callback's err under |cos u| into *err, the sum of |terms| into *abs. */
static double cosine_rule(route *r, const gsl_integration_glfixed_table *tab,
			  double m_inf, double a, double b, int in_log,
			  double *err, double *abs)
{
	double sum = 0;

	*err = *abs = 0;
	for (size_t i = 0; i < tab->n; i++) {
		double v, w, e, u, G;

		gsl_integration_glfixed_point(a, b, i, &v, &w, tab);
		u = in_log ? exp(v) : v;
		if (in_log)
			w *= u;
		G = F_at(r, u, &e) - m_inf;
		sum += w * G * cos(u);
		*err += w * e * fabs(cos(u));
		*abs += fabs(w * G * cos(u));
	}
	return sum;
}

/* Adds one panel: the 12-node value, the 10-node difference as its bound. */
static void cosine_panel(route *r, cosine_sum *s, double m_inf, double a,
			 double b, int in_log)
{
	double e10, a10, e12, a12;
	double v10 = cosine_rule(r, r->lo, m_inf, a, b, in_log, &e10, &a10);
	double v12 = cosine_rule(r, r->hi, m_inf, a, b, in_log, &e12, &a12);

	s->v += v12;
	s->err += fabs(v12 - v10) + e12;
	s->abs += a12;
}

/* int_A^inf G cos u du = -G'(A) + G'''(A) - ... (sin A = 0, cos A = 1),
 * the derivatives by the seven-point differences of oscillatory_tail. */
static void cosine_tail(route *r, cosine_sum *s, double m_inf, double A)
{
	double h = A / 100, g1 = 0, g3 = 0, emax = 0;

	for (int k = 0; k < 7; k++) {
		double e, G = F_at(r, A + (k - 3) * h, &e) - m_inf;

		g1 += d1[k] * G;
		g3 += d3[k] * G;
		emax = fmax(emax, e);
	}
	g1 /= 60 * h;
	g3 /= 8 * h * h * h;
	s->v += -g1 + g3;
	/* the next term, G^(5) ~ (n+3)(n+4)/A^2 times G''' for G ~ u^-n
	 * (n = 2 beyond the kernels: 30/A^2), the differences' own error, and
	 * the callback's err (smooth on the scale of A: its slope ~ err/A) */
	s->err += fabs(g3) * (42 / (A * A) + 1e-2) + 2 * emax / A;
	s->abs += fabs(g1) + fabs(g3);
}

static int run_cosine(route *r, double m_inf, mob_result *phi)
{
	cosine_sum s = { 0 };
	double A = 2 * M_PI * K_PERIODS, e0, G0, Glo;

	/* [0, U0]: cos u = 1 to O(U0^2); G's change below U0 bounded by its
	 * change over three decades, as in run */
	G0 = F_at(r, U0, &e0) - m_inf;
	Glo = F_at(r, U0 * 1e-3, &e0) - m_inf;
	s.v = G0 * U0;
	s.err = (fabs(G0 - Glo) + e0) * U0;
	s.abs = fabs(s.v);
	for (double v = log(U0); v < log(M_PI) && !r->status; v += 1)
		cosine_panel(r, &s, m_inf, v, fmin(v + 1, log(M_PI)), 1);
	for (int k = 1; k < 2 * K_PERIODS && !r->status; k++)
		cosine_panel(r, &s, m_inf, k * M_PI, (k + 1) * M_PI, 0);
	cosine_tail(r, &s, m_inf, A);
	if (r->status)
		return r->status;
	phi->val = 2 / (M_PI * r->t) * s.v;
	phi->err = 2 / (M_PI * r->t) * (s.err + 8 * MOB_EPS * s.abs) +
		   MOB_EPS * fabs(phi->val);
	return GSL_SUCCESS;
}

/* Runs the MSD's integrals (cosine 0) or the VACF's between the
 * allocation and the release of the two Gauss-Legendre tables. */
static int with_tables(route *r, int cosine, double m_inf, mob_result *a,
		       mob_result *b)
{
	int st;

	r->lo = gsl_integration_glfixed_table_alloc(10);
	r->hi = gsl_integration_glfixed_table_alloc(12);
	if (!r->lo || !r->hi)
		st = GSL_ENOMEM;
	else
		st = cosine ? run_cosine(r, m_inf, a) : run(r, a, b);
	if (r->lo)
		gsl_integration_glfixed_table_free(r->lo);
	if (r->hi)
		gsl_integration_glfixed_table_free(r->hi);
	return st;
}

int mob_fdt_panels_vacf_e(mob_fdt_mobility f, void *ctx, double t,
			  double m_inf, mob_result *phi)
{
	route r = { f, ctx, t, 0, NULL, NULL };

	if (!f || !phi || !(t > 0) || !isfinite(t) || !isfinite(m_inf))
		return GSL_EDOM;
	return with_tables(&r, 1, m_inf, phi, NULL);
}

int mob_fdt_panels_e(mob_fdt_mobility f, void *ctx, double t,
		     mob_result *ratio, mob_result *alpha)
{
	route r = { f, ctx, t, 0, NULL, NULL };

	if (!f || !ratio || !(t > 0) || !isfinite(t))
		return GSL_EDOM;
	return with_tables(&r, 0, 0, ratio, alpha);
}
