/* steady.c - steady (sigma = 0) membrane corrections to the mobility.
 *
 * With F_n(z) = e^z E_n(z) and  int x^m e^{-2x}/(x + a) dx = m! 2^-m F_{m+1}(2a):
 *   perp shear = -(9/16) F_4(i b)
 *   par shear  = -(3/8) F_2(i bt) - (3/8) [F_2/2 - F_3 + (3/4) F_4](i b)
 * and, by partial fractions over the roots x_k of x^3 = -i B (B = bb^3/8),
 * with w_k = -2 x_k = bb e^{i theta_k}, theta_k = -pi/2, pi/6, 5pi/6,
 *   int x^m e^{-2x}/(B - i x^3) dx = (4 m!/(3 2^m bb^3)) S_m,
 *   S_m = sum_k w_k F_{m+1}(w_k),
 *   par bend = (15 i/(8 bb^3)) S_5,
 *   perp bend = (i/bb^3) [(3/4) S_3 + 3 S_4 + (15/4) S_5].
 *
 * Regimes; each part keeps its own relative accuracy (the real part is
 * ~1/b of the imaginary part for large b):
 *   small  (b <= SHEAR_SMALL, bb <= BEND_SMALL): power series of F_n with
 *          its log terms, F_n = sum c_j z^j + log z sum d_j z^j, where from
 *          z F_n' = (z + n - 1) F_n - 1:  (j-n+1) c_j = c_{j-1} - d_j - [j=0],
 *          (j-n+1) d_j = d_{j-1}, d_{n-1} = c_{n-2}, c_{n-1} from A&S 5.1.12.
 *          The powers of i (shear) and the ray sums sum_k w_k^p, exactly 0
 *          unless 3 | p (bending: this removes the ~bb^-2 cancellation of
 *          the partial fractions), are folded into real tables, so each
 *          part is sum_j x^j (a_j + b_j log x), summed forward until two
 *          successive terms sum below 2^-58 of both parts;
 *   middle: piecewise polynomials in t = log b for each part (interpolants
 *          at Chebyshev nodes of the F_n forms above, evaluated at 32
 *          digits with mpmath, in the power basis of the interval's
 *          x in [-1, 1], summed Estrin-style); the nearest singularities,
 *          at Im t = -pi/2 (shear) and +-pi/6 (bending), fix the interval
 *          widths (shear: 18 of width 0.5, degree 16, over 0.03..250;
 *          bending: 26 of width 0.25, degree 19, over 0.1..70);
 *   large  (b >= SHEAR_LARGE, bb >= BEND_LARGE): the integrand's
 *          1/(b - 2ix) or 1/(B - i x^3) expanded geometrically; the terms
 *          alternate between the parts, which are summed in real
 *          arithmetic.  Each part's error is below its first omitted term
 *          (|1/(1-u)| <= 1 and 0 < Re 1/(1-u) <= 1 for imaginary u).
 * Switch points (SHEAR_SMALL = 0.03, SHEAR_LARGE = 250, BEND_SMALL = 0.1,
 * BEND_LARGE = 70).  A table lookup is latency-bound (log, index, x, a
 * depth-5 tree): ~26 ns per part anywhere for ~300 instructions.  The
 * series take ~19 ns (b <= 1e-4) to ~25 ns (b = 0.03, ~12 rows) and ~29
 * ns at bb = 0.1; the asymptotic sums ~22 ns at b = 250 and ~24 ns at
 * bb = 70 (12-16 terms), ~14 ns far above (single-core sweeps, min of 7
 * runs).  Moving the switch points inward would gain < 1 ns per
 * frequency on the bench; widening the tables (tried: 1e-4..2000,
 * 0.01..150) costs time, as a lookup is slower than the asymptotic sums
 * above b = 250 (16-22 ns up to 2000) and no faster than the series
 * below 0.03.  Accuracy: the smallest
 * asymptotic term is below 1e-18 of the real part from b = 60
 * ((k+3)!/(24 b^(k-1))) and bb = 70 ((m+3k)!/((m+3)! bb^(3k-3))).
 * Measured against Arb on 3000-point grids over 1e-10..1e12, both parts
 * of all four stay within 8.8e-15 (the largest from log b's rounding in
 * the bending tables, at bb ~ 62).
 *
 * expint.c is not called: through it the middle regime took ~4.8 us for
 * the four parts (continued fraction depth ~300 on the 5pi/6 ray), far
 * over the 200 ns budget; the tables come from the same F_n forms, by
 * tools/steady_tables.py, which writes steady_tables.c whole (make check
 * regenerates it and compares).
 */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "steady.h"
#include "steady_tables.h"

#define EPS MOB_EPS
/* Results below the normal range lose precision as they underflow; every
 * error bound includes this floor. */
#define ERR_FLOOR DBL_MIN

#define SHEAR_SMALL 0.03
#define SHEAR_LARGE 250.0
#define BEND_SMALL 0.1
#define BEND_LARGE 70.0

#define ASYMP_KMAX 200

/* coefficients per interval of the middle tables (steady_tables.h) */
#define SHEAR_NCOEF MOB_STEADY_SHEAR_NCOEF
#define BEND_NCOEF MOB_STEADY_BEND_NCOEF
typedef mob_steady_poly poly_set;

/* ---------------------------------------------------------------------
 * Small arguments: the series tables summed forward.
 */

/* Running sums of series_eval. */
typedef struct ser_sum {
	double re, im, sr, si, last, prev;
} ser_sum;

static inline void ser_row(ser_sum *s, const double *c, double xp, double L)
{
	double tr = xp * (c[0] + c[1] * L), ti = xp * (c[2] + c[3] * L);

	s->re += tr;
	s->im += ti;
	s->sr += fabs(tr);
	s->si += fabs(ti);
	s->prev = s->last;
	s->last = fabs(tr) + fabs(ti);
}

/* For x <= 1/4 (the callers use x <= 0.1).  Stops once two successive
 * terms past row 5 sum below 2^-58 of both parts (taken at row 5: the
 * later rows change them by < x^2); the rows then fall faster than 1/2
 * per step, so the tail is below twice the last term.  Rounding: (j + 5)
 * eps times the sum of |terms|, j rows.  Rows 0..5 go unchecked and the
 * check is one comparison: a row itself is only ~20 instructions. */
static void series_eval(const double (*rows)[4], int len, double x,
			mob_cresult *r)
{
	double L = log(x), xp = 1, thr, g;
	ser_sum s = { 0, 0, 0, 0, 0, 0 };
	int j;

	for (j = 0; j <= 5; j++, xp *= x)
		ser_row(&s, rows[j], xp, L);
	/* (fmin is a library call at -O2) */
	thr = 0x1p-58 * (fabs(s.re) < fabs(s.im) ? fabs(s.re) : fabs(s.im));
	for (j = 6; j < len && s.last + s.prev > thr; j++, xp *= x)
		ser_row(&s, rows[j], xp, L);
	if (s.last + s.prev > thr)
		s.last *= 1e3;	/* table exhausted: never for x <= 1/4 */
	g = (j + 5.0) * EPS;
	r->val = s.re + I * s.im;
	r->err_re = g * s.sr + 2 * s.last + ERR_FLOOR;
	r->err_im = g * s.si + 2 * s.last + ERR_FLOOR;
}

/* ---------------------------------------------------------------------
 * Middle: piecewise polynomials in t = log b.
 */

/* c_0 + c_1 x + ... with len = 1..4 coefficients, depth <= 2. */
static inline double block4(const double *c, int len, double x, double x2)
{
	switch (len) {
	case 1: return c[0];
	case 2: return c[0] + x * c[1];
	case 3: return (c[0] + x * c[1]) + x2 * c[2];
	default: return (c[0] + x * c[1]) + x2 * (c[2] + x * c[3]);
	}
}

/* sum_m c_m x^m for 17 <= n <= 20 (both table families), Estrin's tree
 * on blocks of four: depth 5 multiply-adds (a Horner chain has n - 1).
 * Inlined with n a constant, so the switch folds. */
static inline double estrin(const double *c, int n, const double *xp)
{
	double q0 = block4(c, 4, xp[0], xp[1]);
	double q1 = block4(c + 4, 4, xp[0], xp[1]);
	double q2 = block4(c + 8, 4, xp[0], xp[1]);
	double q3 = block4(c + 12, 4, xp[0], xp[1]);
	double q4 = block4(c + 16, n - 16, xp[0], xp[1]);

	return ((q0 + xp[2] * q1) + xp[3] * (q2 + xp[2] * q3)) + xp[4] * q4;
}

/* The table evaluation is latency-bound (~100 cycles from b to the parts
 * with a Horner-like chain), so the chain is kept short: log, the index,
 * x from the interval's midpoint, then the depth-5 tree for both parts. */
static inline void mid_eval(const poly_set *ps, int ncoef, double b,
			    mob_cresult *r)
{
	double t = log(b), xp[5], re, im;
	double mid0 = ps->t0 + 0.5 * ps->h, scale = 2 * ps->inv_h;
	int i = (int)((t - ps->t0) * ps->inv_h);

	if (i < 0)
		i = 0;
	if (i >= ps->nint)
		i = ps->nint - 1;
	/* x = 2 (t - (t0 + i h))/h - 1, rounded as before */
	xp[0] = (t - (mid0 + i * ps->h)) * scale;
	xp[1] = xp[0] * xp[0];
	xp[2] = xp[1] * xp[1];
	xp[3] = xp[2] * xp[2];
	xp[4] = xp[3] * xp[3];
	re = estrin(ps->re + i * ncoef, ncoef, xp);
	im = estrin(ps->im + i * ncoef, ncoef, xp);
	r->val = re + I * im;
	/* 4 err: the evaluation's rounding on top of the fit (the err column
	 * holds 3 eps sum |c_k|; the tree's rounding is below ~12 eps |c_0|
	 * + ~25 eps |c_k| for k >= 1, and |c_k| falls ~10x per degree); 40
	 * eps: log b's rounding, |d log|part|/dt| <= 6 and |t| <= 5.6 */
	r->err_re = 4 * ps->err_re[i] + 40 * EPS * fabs(re);
	r->err_im = 4 * ps->err_im[i] + 40 * EPS * fabs(im);
}

/* ---------------------------------------------------------------------
 * Large arguments.  With p(x) = sum_m a_m x^m (m <= 5):
 *   i int p e^{-2x}/(b - 2ix) dx = sum_k i^{k+1} sum_m a_m (m+k)!/(2^{m+1} b^{k+1})
 *   i int p e^{-2x}/(B - i x^3) dx = sum_k i^{k+1} sum_m a_m (m+3k)! 2^{2-m}/bb^{3k+3}
 * Terms k odd are real, k even imaginary; summed to optimal truncation.
 * The m sum is a polynomial in base = lo + step k (hi - lo <= 2 here):
 *   sum_m w_m a_m (m + step k)! = base! q(base),
 *   q(base) = q_0 + (base+1) (q_1 + (base+2) q_2),  q_j = w_{lo+j} a_{lo+j},
 * w_m = 2^-(m+1) (shear) or 2^(2-m) (bending); term k = u_k q(base) with
 * the one loop-carried chain u_k = base!/b^{k+1} (or /bb^{3k+3}).  This
 * replaced a generic loop over m per term (~50 instructions a term, then
 * 28 % of the mobility bench) by ~15.
 */

/* One part's asymptotic series: lo, lo! and the q_j above. */
typedef struct asym {
	double lo, lo_fact, q[3];
} asym;

static inline double asym_q(const asym *p, double base)
{
	return p->q[0] + (base + 1) * (p->q[1] + (base + 2) * p->q[2]);
}

/* u_{k+1}/u_k */
static inline double asym_ratio(int step, double base, double invp)
{
	return step == 1 ? (base + 1) * invp
			 : (base + 1) * (base + 2) * (base + 3) * invp;
}

/* step = 1 (shear, x^k) or 3 (bending, x^{3k}); inv = 1/b or 1/bb.  Two
 * terms per pass, the imaginary (k even) then the real one (k + 1); each
 * part stops when its terms grow (optimal truncation, the grown term is
 * omitted) or both have fallen below 2^-56 of their sums.  Inlined into
 * the two callers below, so step is a constant. */
static inline int asym_sum(const asym *p, int step, double inv,
			   mob_cresult *r)
{
	double invp = step == 1 ? inv : inv * inv * inv;
	double u = p->lo_fact * invp, base = p->lo;
	double re = 0, im = 0, grown = 0, last_re = INFINITY,
	       last_im = INFINITY, e_re, e_im;
	int k;

	for (k = 0; k < ASYMP_KMAX; k += 2) {
		double t = u * asym_q(p, base), at = fabs(t);

		u *= asym_ratio(step, base, invp);
		base += step;
		if (at > last_im) {
			grown = at;
			break;
		}
		last_im = at;
		im += (k & 2) ? -t : t;		/* i^{k+1} = i (-1)^{k/2} */

		t = u * asym_q(p, base);
		at = fabs(t);
		u *= asym_ratio(step, base, invp);
		base += step;
		if (at > last_re) {
			grown = at;
			break;
		}
		last_re = at;
		re += (k & 2) ? t : -t;		/* i^{k+2} = (-1)^{k/2+1} */
		if (last_re <= 0x1p-56 * fabs(re)
		    && last_im <= 0x1p-56 * fabs(im))
			break;
	}
	/* still decreasing: each part's first omitted term is below its last
	 * kept one (fmax is a library call at -O2) */
	e_re = last_re > grown ? last_re : grown;
	e_im = last_im > grown ? last_im : grown;
	r->val = re + I * im;
	r->err_re = e_re + 4 * EPS * fabs(re) + ERR_FLOOR;
	r->err_im = e_im + 4 * EPS * fabs(im) + ERR_FLOOR;
	return k < ASYMP_KMAX ? GSL_SUCCESS : GSL_EMAXITER;
}

static int asym_shear(const asym *p, double b, mob_cresult *r)
{
	return asym_sum(p, 1, 1 / b, r);
}

static int asym_bend(const asym *p, double bb, mob_cresult *r)
{
	return asym_sum(p, 3, 1 / bb, r);
}

/* ---------------------------------------------------------------------
 * Public functions.
 */

static int bad_arg(double x)
{
	return !(x >= 0);	/* negative or NaN */
}

static int domain_error(mob_cresult *r)
{
	r->val = NAN;
	r->err_re = r->err_im = NAN;
	return GSL_EDOM;
}

static void set_exact(mob_cresult *r, double v)
{
	r->val = v;
	r->err_re = r->err_im = 0;
}

/* One shear term, i int p(x) e^{-2x}/(b - 2ix) dx, for 0 < b < inf. */
static int shear_term(const double (*ser)[4], const poly_set *cs,
		      const asym *p, double b, mob_cresult *r)
{
	if (b <= SHEAR_SMALL) {
		series_eval(ser, MOB_STEADY_SHEAR_ROWS, b, r);
		return GSL_SUCCESS;
	}
	if (b < SHEAR_LARGE) {
		mid_eval(cs, SHEAR_NCOEF, b, r);
		return GSL_SUCCESS;
	}
	return asym_shear(p, b, r);
}

/* One bending part, i int p(x) e^{-2x}/(B - ix^3) dx, for 0 < bb < inf;
 * the series gives X with value = i X. */
static int bend_part(const double (*ser)[4], const poly_set *cs,
		     const asym *p, double bb, mob_cresult *r)
{
	mob_cresult x;

	if (bb >= BEND_LARGE)
		return asym_bend(p, bb, r);
	if (bb > BEND_SMALL) {
		mid_eval(cs, BEND_NCOEF, bb, r);
		return GSL_SUCCESS;
	}
	series_eval(ser, MOB_STEADY_BEND_ROWS, bb, &x);
	r->val = -cimag(x.val) + I * creal(x.val);
	r->err_re = x.err_im;
	r->err_im = x.err_re;
	return GSL_SUCCESS;
}

/* -(3/8) F_2(i bt) = (3/4) i int x e^{-2x}/(bt/2 - ix) dx. */
static int par_shear_transverse(double bt, mob_cresult *r)
{
	static const asym p = { 1, 1, { 0.25 * 1.5, 0, 0 } };	/* a_1 = 3/2 */

	if (bt == 0 || isinf(bt)) {
		set_exact(r, bt == 0 ? -0.375 : 0);
		return GSL_SUCCESS;
	}
	return shear_term(mob_steady_ser_trans_shear, &mob_steady_mid_trans_shear,
			  &p, bt, r);
}

/* -(3/8)[F_2/2 - F_3 + (3/4) F_4](i b)
 *   = (3/4) i int x (1-x)^2 e^{-2x}/(b - 2ix) dx. */
static int par_shear_longitudinal(double b, mob_cresult *r)
{
	/* a_1..3 = 3/4, -3/2, 3/4 */
	static const asym p = { 1, 1, { 0.25 * 0.75, 0.125 * -1.5,
					 0.0625 * 0.75 } };

	if (b == 0 || isinf(b)) {
		set_exact(r, b == 0 ? -3.0 / 32 : 0);
		return GSL_SUCCESS;
	}
	return shear_term(mob_steady_ser_long_shear, &mob_steady_mid_long_shear,
			  &p, b, r);
}

int mob_steady_par_shear_e(double beta, double beta_t, mob_cresult *r)
{
	mob_cresult t, l;
	int st;

	if (bad_arg(beta) || bad_arg(beta_t))
		return domain_error(r);
	st = par_shear_transverse(beta_t, &t);
	if (!st)
		st = par_shear_longitudinal(beta, &l);
	if (st) {
		domain_error(r);
		return st;
	}
	/* both integrands have one sign in each part: no cancellation */
	r->val = t.val + l.val;
	r->err_re = t.err_re + l.err_re + EPS * fabs(creal(r->val));
	r->err_im = t.err_im + l.err_im + EPS * fabs(cimag(r->val));
	return GSL_SUCCESS;
}

int mob_steady_perp_shear_e(double beta, mob_cresult *r)
{
	static const asym p = { 3, 6, { 0.0625 * 1.5, 0, 0 } };	/* a_3 = 3/2 */

	if (bad_arg(beta))
		return domain_error(r);
	if (beta == 0 || isinf(beta)) {
		set_exact(r, beta == 0 ? -3.0 / 16 : 0);
		return GSL_SUCCESS;
	}
	return shear_term(mob_steady_ser_perp_shear, &mob_steady_mid_perp_shear,
			  &p, beta, r);
}

int mob_steady_par_bending_e(double beta_b, mob_cresult *r)
{
	static const asym p = { 5, 120, { 0.125 * 0.375, 0, 0 } };	/* a_5 = 3/8 */

	if (bad_arg(beta_b))
		return domain_error(r);
	if (beta_b == 0 || isinf(beta_b)) {
		set_exact(r, beta_b == 0 ? -3.0 / 32 : 0);
		return GSL_SUCCESS;
	}
	return bend_part(mob_steady_ser_par_bend, &mob_steady_mid_par_bend,
			 &p, beta_b, r);
}

int mob_steady_perp_bending_e(double beta_b, mob_cresult *r)
{
	/* a_3..5 = 3/4, 3/2, 3/4 */
	static const asym p = { 3, 6, { 0.5 * 0.75, 0.25 * 1.5,
					 0.125 * 0.75 } };

	if (bad_arg(beta_b))
		return domain_error(r);
	if (beta_b == 0 || isinf(beta_b)) {
		set_exact(r, beta_b == 0 ? -15.0 / 16 : 0);
		return GSL_SUCCESS;
	}
	return bend_part(mob_steady_ser_perp_bend, &mob_steady_mid_perp_bend,
			 &p, beta_b, r);
}

