/* wall_exact.c - the exact hard-wall mobilities (wall_exact.h): Brenner's
 * series (perpendicular) and O'Neill's truncated system (parallel). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "wall_exact.h"

#define FAR_H MOB_WALL_EXACT_FAR_H
/* z0/R = 1.0001 typed as z0 = 1.0001R arrives as (1.0001 R)/R: a few ulp
 * below it must pass */
#define H_MIN (MOB_WALL_EXACT_H_MIN * (1 - 4 * MOB_EPS))

double mob_wall_exact_far_series(mob_dir dir, double e)
{
	if (dir == MOB_PERP)
		return 1 + e * (-9.0 / 8 + e * e * (0.5 - e * 135.0 / 256));
	return 1 + e * (-9.0 / 16 + e * e * (1.0 / 8 + e * (-45.0 / 256 - e / 16)));
}

/* ---- perpendicular: Brenner's series -------------------------------------- */

/* sinh(k a) - k sinh(a), k > 1, as sum_{j>=1} (k^{2j+1} - k) a^{2j+1}/(2j+1)!
 * (positive terms) when k a < 1, else directly; *rel is its relative
 * rounding error. */
static double sinh_excess(double k, double a, double *rel)
{
	double ska = sinh(k * a), ks = k * sinh(a), sum = 0;
	double apow = a, k2 = k * k, kpow = k;

	if (k * a >= 1) {
		*rel = 4 * MOB_EPS * (ska + ks) / (ska - ks);
		return ska - ks;
	}
	for (int j = 1; j < 40; j++) {
		double t;

		apow *= a * a / ((2 * j) * (2 * j + 1));
		kpow *= k2;
		t = (kpow - k) * apow;
		sum += t;
		if (t < 1e-18 * sum)
			break;
	}
	*rel = 8 * MOB_EPS;
	return sum;
}

/* The n-th term n(n+1)/((2n-1)(2n+3)) N_n/D_n, with its relative error. */
static double brenner_term(int n, double a, double sh, double sh2a,
			   double *rel)
{
	double k = n + 0.5, m = 2 * n + 1, rel_d;
	double excess = sinh_excess(k, a, &rel_d);
	double num = -2 * expm1(-m * a) + m * sh2a + m * m * sh * sh;
	double den = 4 * excess * (sinh(k * a) + k * sh);
	double w = (double)n * (n + 1) / ((2.0 * n - 1) * (2.0 * n + 3));

	*rel = rel_d + 12 * MOB_EPS;
	return w * num / den;
}

/* The bound of the tail sum_{n>=M} t_n (wall_exact.h), or INFINITY when
 * the bound does not yet apply at M. */
static double brenner_tail(int M, double a, double sh, double sh2a)
{
	double m = 2 * M + 1, x = m * a;
	double rho = (m + 2) * (m + 2) / (m * m) * exp(-2 * a);

	if (rho >= 1 || x > 700 || exp(x) / 2 - 2 < m * m * sh * sh)
		return INFINITY;
	return 0.8 * (2 + sh2a + sh * sh) * m * m * exp(-x) / (1 - rho);
}

static int far_field(mob_dir dir, double h, mob_result *mu)
{
	double e = 1 / h;

	mu->val = mob_wall_exact_far_series(dir, e);
	mu->err = (dir == MOB_PERP ? pow(e, 5) : pow(e, 6)) + 2 * MOB_EPS;
	return GSL_SUCCESS;
}

int mob_wall_exact_perp_friction_e(double h, mob_result *lambda)
{
	double a, sh, sh2a, pre, sum = 0, comp = 0, err = 0;

	if (!(h >= H_MIN && h <= MOB_WALL_EXACT_H_MAX))
		return GSL_EDOM;
	if (h > FAR_H) {
		mob_result mu;

		far_field(MOB_PERP, h, &mu);
		lambda->val = 1 / mu.val;
		lambda->err = mu.err;
		return GSL_SUCCESS;
	}
	a = acosh(h);
	sh = sinh(a);
	sh2a = sinh(2 * a);
	pre = 4.0 / 3 * sh;
	for (int n = 1; n < 1000000; n++) {
		double rel, t = brenner_term(n, a, sh, sh2a, &rel);
		double y = t - comp, s = sum + y, tail;

		comp = (s - sum) - y; /* Kahan: the sum has ~2000 terms */
		sum = s;
		err += rel * t;
		tail = brenner_tail(n + 1, a, sh, sh2a);
		if (pre * tail < 1e-17 * pre * sum) {
			lambda->val = pre * sum;
			lambda->err = pre * (tail + err) +
				      4 * MOB_EPS * lambda->val;
			return GSL_SUCCESS;
		}
	}
	return GSL_EMAXITER;
}

/* ---- parallel: O'Neill's system ------------------------------------------- */

/* coth(x) - 1/x for x > 0, as (x cosh x - sinh x)/(x sinh x) with the
 * numerator summed as sum_{j>=1} 2j x^{2j+1}/(2j+1)! for x < 1. */
static double coth_minus_inv(double x)
{
	double num = 0, p = x;

	if (x >= 1)
		return 1 / tanh(x) - 1 / x;
	for (int j = 1; j < 30; j++) {
		double t;

		p *= x * x / ((2 * j) * (2 * j + 1));
		t = 2 * j * p;
		num += t;
		if (t < 1e-18 * num)
			break;
	}
	return num / (x * sinh(x));
}

/* 1/sinh(x) for x > 0 without overflow. */
static double csch(double x)
{
	return x > 20 ? 2 * exp(-x) / -expm1(-2 * x) : 1 / sinh(x);
}

static double coth(double x)
{
	return 1 / tanh(x);
}

/* What the systems of truncation N <= nmax and their sums need, per
 * n = 0..nmax+1, computed once for both truncations. */
typedef struct oneill {
	double a, sh, cth;
	int nmax;
	double *k;       /* k_n = (n+1/2) coth((n+1/2) a) - coth a */
	double *rt, *rr; /* right-hand sides (translation, rotation) */
	double *csk;     /* csch((n+1/2) a) */
	double *ek;      /* e^{-(n+1/2) a} */
	double *A, *cp;  /* the solution and the elimination's scratch */
} oneill;

/* k_n = k g(k a) - g(a), g(x) = coth x - 1/x: the two 1/a cancel. */
static double oneill_k(int n, double a)
{
	double k = n + 0.5;

	return k * coth_minus_inv(k * a) - coth_minus_inv(a);
}

/* Translation: sqrt2 (2 coth(k a) - coth((k-1) a) - coth((k+1) a)),
 * rewritten as -2 sqrt2 sinh^2 a coth(k a)/(sinh((k-1)a) sinh((k+1)a)). */
static double oneill_rhs_translation(const oneill *o, int n)
{
	return -2 * M_SQRT2 * o->sh * o->sh * coth((n + 0.5) * o->a) *
	       o->csk[n - 1] * o->csk[n + 1];
}

static double oneill_rhs_rotation(const oneill *o, int n, double ea)
{
	double m = 2 * n + 1;
	double br = m * m * (ea / (m - 2) + 1 / (ea * (m + 2))) * o->csk[n] -
		    (m - 2) * o->csk[n - 1] - (m + 2) * o->csk[n + 1];

	return -M_SQRT2 * o->ek[n] / (m * o->sh) * br;
}

static int oneill_init(oneill *o, double a, int nmax)
{
	size_t len = (size_t)nmax + 2;
	double *mem = malloc(sizeof(double) * 7 * len), ea = exp(a);

	if (!mem)
		return GSL_ENOMEM;
	o->a = a;
	o->sh = sinh(a);
	o->cth = coth(a);
	o->nmax = nmax;
	o->k = mem;
	o->rt = mem + len;
	o->rr = mem + 2 * len;
	o->csk = mem + 3 * len;
	o->ek = mem + 4 * len;
	o->A = mem + 5 * len;
	o->cp = mem + 6 * len;
	for (int n = 0; n <= nmax + 1; n++) {
		o->k[n] = oneill_k(n, a);
		o->csk[n] = csch((n + 0.5) * a);
		o->ek[n] = exp(-(n + 0.5) * a);
	}
	o->rt[0] = o->rr[0] = 0;
	for (int n = 1; n <= nmax; n++) {
		o->rt[n] = oneill_rhs_translation(o, n);
		o->rr[n] = oneill_rhs_rotation(o, n, ea);
	}
	return GSL_SUCCESS;
}

/* Solves the tridiagonal system of truncation N for the right-hand side
 * rhs (Thomas); o->A[1..N] receives the solution, A_0 = A_{N+1} = 0. */
static void oneill_solve(oneill *o, int N, const double *rhs)
{
	double *A = o->A, *cp = o->cp;

	A[0] = A[N + 1] = 0;
	for (int i = 1; i <= N; i++) {
		double ca = (2 * i - 1) * o->k[i - 1] - (2 * i - 3) * o->k[i];
		double cb = (2 * i + 5) * o->k[i] - (2 * i + 3) * o->k[i + 1];
		double lo = ca * (i - 1) / (2 * i - 1);
		double di = -ca * i / (2 * i + 1) - cb * (i + 1) / (2 * i + 1);
		double up = cb * (i + 2) / (2 * i + 3);
		double piv = di - (i > 1 ? lo * cp[i - 1] : 0);

		cp[i] = up / piv;
		A[i] = (rhs[i] - (i > 1 ? lo * A[i - 1] : 0)) / piv;
	}
	for (int i = N - 1; i >= 1; i--)
		A[i] -= cp[i] * A[i + 1];
}

/* The force and torque sums of O'Neill (translation: rot = 0) or of Dean
 * & O'Neill (rotation: rot = 1) from the solution of truncation N, with
 * the sums of the terms' magnitudes. */
static void oneill_sums(const oneill *o, int N, int rot, double sum[2],
			double abs_sum[2])
{
	const double *A = o->A;
	double sh = o->sh, cth = o->cth, f = 0, g = 0, fa = 0, ga = 0;

	for (int n = 0; n <= N; n++) {
		double m = 2 * n + 1, nn = (double)n * (n + 1);
		double am = n >= 2 ? A[n - 1] : 0, an = n >= 1 ? A[n] : 0;
		double ap = A[n + 1], kn = o->k[n], ek = o->ek[n];
		double e2 = ek * ek, csk = o->csk[n];
		double E = kn * ((n - 1) * n / (m - 2) * am -
				 (n + 1) * (n + 2) / (m + 2) * ap);
		double C = n >= 1 ? -2 * kn * ((n - 1) / (m - 2) * am - an +
					       (n + 2) / (m + 2) * ap) : 0;
		double B = n >= 1 ? (n - 1) * am - m * an + (n + 2) * ap : 0;
		double D = 0.5 * ((n + 1) * (n + 2) * ap - (n - 1) * n * am);
		double gt1, gt2;

		if (!rot) {
			E += 2 * M_SQRT2 * ek * csk;
		} else {
			/* e^{-(k-1) a} is 1/ek[0] for n = 0 */
			double em = n >= 1 ? o->ek[n - 1] : 1 / o->ek[0];
			double L = -(em / (m - 2) - o->ek[n + 1] / (m + 2)) / M_SQRT2;

			E += (M_SQRT2 * m * ek - L / sh) * csk;
			if (n >= 1)
				C += 4 * L / sh * csk;
		}
		gt1 = (2 + e2) * (nn * (2 * an + C * cth) - (m - cth) * E);
		gt2 = (2 - e2) * (nn * B * cth - (m - cth) * D);
		f += E + nn * C;
		g += gt1 + gt2;
		fa += fabs(E) + fabs(nn * C);
		ga += fabs(gt1) + fabs(gt2);
	}
	sum[0] = f;
	sum[1] = g;
	abs_sum[0] = fa;
	abs_sum[1] = ga;
}

/* The four resistance functions of the system of truncation N, and for
 * each the scale of the terms whose sum it is (its rounding is a few ulp
 * of it). */
static void oneill_at(oneill *o, int N, double v[4], double scale[4])
{
	double sh = o->sh, s[2], sa[2];

	oneill_solve(o, N, o->rt);
	oneill_sums(o, N, 0, s, sa);
	v[0] = M_SQRT2 / 6 * sh * s[0];
	scale[0] = M_SQRT2 / 6 * sh * sa[0];
	v[1] = sh * sh * s[1] / (12 * M_SQRT2);
	scale[1] = sh * sh * sa[1] / (12 * M_SQRT2);
	oneill_solve(o, N, o->rr);
	oneill_sums(o, N, 1, s, sa);
	v[2] = -M_SQRT2 / 6 * sh * sh * s[0];
	scale[2] = M_SQRT2 / 6 * sh * sh * sa[0];
	v[3] = (1 - s[1] * sh * sh * sh / (4 * M_SQRT2)) / 3;
	scale[3] = (1 + sa[1] * sh * sh * sh / (4 * M_SQRT2)) / 3;
}

/* The truncation: A_n falls like e^{-n alpha}; at N alpha = 30 the
 * functions have converged to ~1e-13 (measured against N = 4N). */
static int oneill_truncation(double a)
{
	return (int)ceil(30 / a) + 16;
}

/* Rounding of a function whose terms have the scale s, at truncation N:
 * against the Arb twin the observed error is below (1 + N/400) ulp of s
 * from h = 1.0001 (N ~ 4300) to 1e6 (test_wall_exact.c measures it);
 * four times that is claimed. */
static double oneill_rounding(double s, int N)
{
	return MOB_EPS * s * (4 + N / 100.0);
}

int mob_wall_exact_par_resistance_e(double h, mob_wall_resistance *r)
{
	double a, v1[4], v2[4], s1[4], s2[4];
	mob_result *out[4] = { &r->ft, &r->tt, &r->fr, &r->tr };
	oneill o;
	int N, status;

	if (!(h >= H_MIN && h <= FAR_H))
		return GSL_EDOM;
	a = acosh(h);
	N = oneill_truncation(a);
	status = oneill_init(&o, a, 2 * N);
	if (status)
		return status;
	oneill_at(&o, N, v1, s1);
	oneill_at(&o, 2 * N, v2, s2);
	free(o.k);
	for (int i = 0; i < 4; i++) {
		out[i]->val = v2[i];
		out[i]->err = fabs(v2[i] - v1[i]) + oneill_rounding(s2[i], 2 * N);
	}
	/* The rotation's force sum cancels far from the wall beyond what its
	 * term scale tells; reciprocity (6 fr = 8 tt, Lorentz) gives it from
	 * the translation's torque, whose rounding its scale does bound. */
	r->fr.val = 4.0 / 3 * r->tt.val;
	r->fr.err = 4.0 / 3 * r->tt.err;
	r->N = 2 * N;
	return GSL_SUCCESS;
}

/* The free sphere's 1/(ft - fr tt/tr), with the first-order propagation
 * of each function's err. */
static int par_mobility(double h, mob_result *mu)
{
	mob_wall_resistance r;
	double c, dc, m;
	int status = mob_wall_exact_par_resistance_e(h, &r);

	if (status)
		return status;
	c = r.fr.val * r.tt.val / r.tr.val;
	dc = (fabs(r.tt.val) * r.fr.err + fabs(r.fr.val) * r.tt.err +
	      fabs(c) * r.tr.err) / r.tr.val;
	m = 1 / (r.ft.val - c);
	mu->val = m;
	mu->err = m * m * (r.ft.err + dc) + 4 * MOB_EPS * m;
	return GSL_SUCCESS;
}

int mob_wall_exact_mobility_e(mob_dir dir, double h, mob_result *mu)
{
	mob_result lam;
	int status;

	if (!(h >= H_MIN && h <= MOB_WALL_EXACT_H_MAX))
		return GSL_EDOM;
	if (h > FAR_H)
		return far_field(dir, h, mu);
	if (dir == MOB_PAR)
		return par_mobility(h, mu);
	status = mob_wall_exact_perp_friction_e(h, &lam);
	if (status)
		return status;
	mu->val = 1 / lam.val;
	mu->err = lam.err / (lam.val * lam.val) + 2 * MOB_EPS * mu->val;
	return GSL_SUCCESS;
}

