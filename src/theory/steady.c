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
 * Regimes, each chosen so that both parts keep their own relative
 * accuracy (the real part is ~1/b of the imaginary part for large b):
 *   small  (b <= SHEAR_SMALL, bb <= BEND_SMALL): power series of F_n with
 *          its log terms, real and imaginary parts summed separately; for
 *          bending the ray sums sum_k w_k^p are done exactly, which removes
 *          the ~bb^-2 cancellation of the partial fractions;
 *   middle: F_n from expint.c, each part taken from the form in which it is
 *          dominant: Re F_n(ib) = -n Im F_{n+1}(ib)/b (recurrence), and
 *          S_m = 3 - (n)_3 sum_k w_k^-2 F_{n+3}(w_k) for Im S_m;
 *   large  (b >= SHEAR_LARGE, bb >= BEND_LARGE): the integrand's 1/(b - 2ix)
 *          or 1/(B - i x^3) expanded geometrically; the terms alternate
 *          between the parts, which are summed in real arithmetic.  Each
 *          part's error is below its first omitted term (|1/(1-u)| <= 1
 *          and 0 < Re 1/(1-u) <= 1 for imaginary u).
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "expint.h"
#include "steady.h"

#define EPS MOB_EPS

/* Switch points, measured against Arb: the series' terms grow like
 * ~b^(n-1) e^b, so its error rises to ~1e-14 at b = 2 (shear) and bb = 3
 * (bending); the middle forms' error falls to ~1e-15 by b = 1 and to
 * ~3e-14 at bb = 2.  Above the large thresholds the smallest asymptotic term is below 1e-18 of the real
 * part (shear: (k+3)!/(24 b^(k-1)) at b = 60; bending: (m+3k)!/((m+3)!
 * bb^(3k-3)) at bb = 70). */
#define SHEAR_SMALL 1.0
#define SHEAR_LARGE 60.0
#define BEND_SMALL 2.0
#define BEND_LARGE 70.0

#define SERIES_JMAX 120
#define ASYMP_KMAX 200

static const double euler_gamma = 0.57721566490153286061;

/* ---------------------------------------------------------------------
 * Power series F_n(z) = sum_j c_j z^j + log z sum_j d_j z^j.
 * From z F_n' = (z + n - 1) F_n - 1:
 *   (j - n + 1) c_j = c_{j-1} - d_j - [j = 0],  (j - n + 1) d_j = d_{j-1},
 * so d_j = 0 below j = n - 1, d_{n-1} = c_{n-2}, and c_{n-1} comes from
 * A&S 5.1.12 (the psi(n) term).
 */
typedef struct fn_coef {
	int n;
	double c, d;
} fn_coef;

static double psi_int(int n)
{
	double s = -euler_gamma;

	for (int k = 1; k < n; k++)
		s += 1.0 / k;
	return s;
}

/* c_{n-1}: coefficient of z^{n-1} in e^z E_n(z) without the log. */
static double fn_coef_middle(int n)
{
	double s = 0, fact_k = 1, sign = 1, fact_nk, fact_n1 = 1;
	int k, i;

	for (i = 1; i < n; i++)
		fact_n1 *= i;
	for (k = 0; k <= n - 2; k++) {
		fact_nk = 1;
		for (i = 2; i <= n - 1 - k; i++)
			fact_nk *= i;
		s += -sign / ((k - n + 1) * fact_k) / fact_nk;
		sign = -sign;
		fact_k *= k + 1;
	}
	return s + ((n - 1) % 2 ? -1 : 1) * psi_int(n) / fact_n1;
}

/* Advance (c, d) from j - 1 to j. */
static void fn_coef_next(fn_coef *f, int j, double c_mid)
{
	int n = f->n;

	if (j == 0) {
		f->c = 1.0 / (n - 1);
		f->d = 0;
	} else if (j < n - 1) {
		f->c = f->c / (j - n + 1);
	} else if (j == n - 1) {
		f->d = f->c;
		f->c = c_mid;
	} else {
		f->d = f->d / (j - n + 1);
		f->c = (f->c - f->d) / (j - n + 1);
	}
}

/* Weighted coefficient sums over the orders in use. */
typedef struct fn_combo {
	int cnt;
	fn_coef f[3];
	double wt[3], mid[3];
	int nmax;
} fn_combo;

static void combo_init(fn_combo *cb, int cnt, const int *n, const double *wt)
{
	cb->cnt = cnt;
	cb->nmax = 0;
	for (int i = 0; i < cnt; i++) {
		cb->f[i].n = n[i];
		cb->wt[i] = wt[i];
		cb->mid[i] = fn_coef_middle(n[i]);
		if (n[i] > cb->nmax)
			cb->nmax = n[i];
	}
}

/* C_j = sum wt c_j, D_j = sum wt d_j; returns sum |wt c_j| + |wt d_j|. */
static double combo_next(fn_combo *cb, int j, double *cj, double *dj)
{
	double c = 0, d = 0, a = 0;

	for (int i = 0; i < cb->cnt; i++) {
		fn_coef_next(&cb->f[i], j, cb->mid[i]);
		c += cb->wt[i] * cb->f[i].c;
		d += cb->wt[i] * cb->f[i].d;
		a += fabs(cb->wt[i] * cb->f[i].c) + fabs(cb->wt[i] * cb->f[i].d);
	}
	*cj = c;
	*dj = d;
	return a;
}

/* Accumulates a real and an imaginary part with their rounding. */
typedef struct part_sum {
	double re, im, abs_re, abs_im;
} part_sum;

static void part_add(part_sum *s, double re, double im)
{
	s->re += re;
	s->im += im;
	s->abs_re += fabs(re);
	s->abs_im += fabs(im);
}

/* Converged when two successive term bounds are below 2^-55 of both parts
 * (the coefficients then fall faster than a geometric series of ratio
 * 1/2, so the tail is below twice the last bound). */
static int part_converged(const part_sum *s, double bound, double prev)
{
	double lim = 0x1p-55 * fmin(fabs(s->re), fabs(s->im));

	return bound <= lim && prev <= lim;
}

static void part_result(const part_sum *s, double tail, double scale_re,
			double scale_im, mob_cresult *r)
{
	r->val = s->re * scale_re + I * (s->im * scale_im);
	r->err_re = fabs(scale_re) * (4 * EPS * s->abs_re + 2 * tail)
		    + EPS * fabs(creal(r->val));
	r->err_im = fabs(scale_im) * (4 * EPS * s->abs_im + 2 * tail)
		    + EPS * fabs(cimag(r->val));
}

/* sum wt_n F_n(i b) for small b: z^j = i^j b^j, log z = log b + i pi/2. */
static int shear_series(int cnt, const int *n, const double *wt, double b,
			mob_cresult *r)
{
	fn_combo cb;
	part_sum s = { 0, 0, 0, 0 };
	double lb = log(b), bj = 1, prev = INFINITY, bound = INFINITY;
	int j;

	combo_init(&cb, cnt, n, wt);
	for (j = 0; j < SERIES_JMAX; j++, bj *= b) {
		double c, d, a, im, ab;

		ab = combo_next(&cb, j, &c, &d);
		a = (c + d * lb) * bj;
		im = d * M_PI_2 * bj;
		switch (j & 3) {
		case 0: part_add(&s, a, im); break;
		case 1: part_add(&s, -im, a); break;
		case 2: part_add(&s, -a, -im); break;
		default: part_add(&s, im, -a); break;
		}
		prev = bound;
		bound = ab * (1 + fabs(lb) + M_PI_2) * bj;
		if (j > cb.nmax + 1 && part_converged(&s, bound, prev))
			break;
	}
	part_result(&s, bound, 1, 1, r);
	return j < SERIES_JMAX ? GSL_SUCCESS : GSL_EMAXITER;
}

/* ---------------------------------------------------------------------
 * Bending ray sums.  omega_k = e^{i pi q_k/6}, q = -3, 1, 5; omega_k^3 = i.
 * sum_k omega_k^p = 3 i^(p/3) when 3 | p, else 0 (exactly);
 * sum_k theta_k omega_k^p from the table of e^{i pi r/6}.
 */
static const double cos6[12] = {
	1, 0.86602540378443864676, 0.5, 0, -0.5, -0.86602540378443864676,
	-1, -0.86602540378443864676, -0.5, 0, 0.5, 0.86602540378443864676,
};

static const int ray_q[3] = { -3, 1, 5 };

static void ray_power_sum(int p, double *re, double *im)
{
	*re = *im = 0;
	if (p % 3)
		return;
	switch ((p / 3) & 3) {
	case 0: *re = 3; break;
	case 1: *im = 3; break;
	case 2: *re = -3; break;
	default: *im = -3; break;
	}
}

static void ray_theta_sum(int p, double *re, double *im)
{
	*re = *im = 0;
	for (int k = 0; k < 3; k++) {
		int r = ((ray_q[k] * p) % 12 + 12) % 12;
		double th = ray_q[k] * (M_PI / 6);

		*re += th * cos6[r];
		*im += th * cos6[(r + 9) % 12];	/* sin = cos(. - pi/2) */
	}
}

/* sum_k sum_n wt_n w_k F_n(w_k) / bb^3 for small bb, as a complex number:
 * sum_j bb^{j-2} [(C_j + D_j log bb) s_{j+1} + i D_j t_{j+1}]. */
static int bend_series(int cnt, const int *n, const double *wt, double bb,
		       mob_cresult *r)
{
	fn_combo cb;
	part_sum s = { 0, 0, 0, 0 };
	double lb = log(bb), bp = 1, prev = INFINITY, bound = INFINITY;
	int j;

	combo_init(&cb, cnt, n, wt);
	for (j = 0; j < SERIES_JMAX; j++) {
		double c, d, ab, sr, si, tr, ti, a;

		ab = combo_next(&cb, j, &c, &d);
		if (j < 2)
			continue;	/* s_1 = s_2 = 0 and d_0 = d_1 = 0 */
		ray_power_sum(j + 1, &sr, &si);
		ray_theta_sum(j + 1, &tr, &ti);
		a = c + d * lb;
		part_add(&s, (a * sr - d * ti) * bp, (a * si + d * tr) * bp);
		prev = bound;
		bound = ab * (3 * (1 + fabs(lb)) + 3 * M_PI) * bp;
		if (j > cb.nmax + 1 && part_converged(&s, bound, prev))
			break;
		bp *= bb;
	}
	part_result(&s, bound, 1, 1, r);
	return j < SERIES_JMAX ? GSL_SUCCESS : GSL_EMAXITER;
}

/* ---------------------------------------------------------------------
 * Middle regime through expint.c.
 */

/* sum wt_n F_n(i b), n = n[0] < n[1] < ... consecutive from n[0]:
 * Im from F_n itself (dominant part), Re from -n Im F_{n+1}(ib)/b, which
 * has no cancellation for b >~ 1 (F_n ~ 1/z, Re F_n ~ n/b^2). */
static int shear_expint(int cnt, const int *n, const double *wt, double b,
			mob_cresult *r)
{
	mob_cresult f[MOB_EXPINT_NMAX];
	double re = 0, im = 0, ere = 0, eim = 0, are = 0, aim = 0;
	int lo = n[0], hi = n[cnt - 1] + 1, st;

	st = mob_expint_scaled_range_e(lo, hi, I * b, f);
	if (st)
		return st;
	for (int i = 0; i < cnt; i++) {
		const mob_cresult *fn = &f[n[i] - lo], *fn1 = &f[n[i] + 1 - lo];
		double tr = -wt[i] * n[i] * cimag(fn1->val) / b;
		double ti = wt[i] * cimag(fn->val);

		re += tr;
		im += ti;
		are += fabs(tr);
		aim += fabs(ti);
		ere += fabs(wt[i]) * n[i] * fn1->err_im / b;
		eim += fabs(wt[i]) * fn->err_im;
	}
	r->val = re + I * im;
	r->err_re = ere + 3 * EPS * are;
	r->err_im = eim + 2 * EPS * aim;
	return GSL_SUCCESS;
}

/* sum_n wt_n S_{n-1} / bb^3 with S = sum_k w_k F_n(w_k):
 * Re S from that sum (dominated by its constant 3 for large bb),
 * Im S from S = 3 - (n)_3 sum_k w_k^-2 F_{n+3}(w_k) (the recurrence three
 * times), whose terms add up instead of cancelling to ~1/bb^3. */
static int bend_expint(int cnt, const int *n, const double *wt, double bb,
		       mob_cresult *r)
{
	mob_cresult f[MOB_EXPINT_NMAX];
	double re = 0, im = 0, ere = 0, eim = 0, are = 0, aim = 0;
	double ib3 = 1 / (bb * bb * bb);
	int lo = n[0], hi = n[cnt - 1] + 3, st;

	for (int k = 0; k < 3; k++) {
		double th = ray_q[k] * (M_PI / 6);
		double complex om = cos(th) + I * sin(th), w = bb * om;
		double complex iw2 = 1 / (w * w);

		st = mob_expint_scaled_range_e(lo, hi, w, f);
		if (st)
			return st;
		for (int i = 0; i < cnt; i++) {
			const mob_cresult *a = &f[n[i] - lo], *c = &f[n[i] + 3 - lo];
			double poch = (double)n[i] * (n[i] + 1) * (n[i] + 2);
			double tr = wt[i] * creal(w * a->val) * ib3;
			double ti = -wt[i] * poch * cimag(iw2 * c->val) * ib3;

			re += tr;
			im += ti;
			are += fabs(tr);
			aim += fabs(ti);
			ere += fabs(wt[i]) * bb * (a->err_re + a->err_im) * ib3;
			eim += fabs(wt[i]) * poch * (c->err_re + c->err_im)
			       / (bb * bb) * ib3;
		}
	}
	r->val = re + I * im;
	r->err_re = ere + 6 * EPS * are;
	r->err_im = eim + 6 * EPS * aim;
	return GSL_SUCCESS;
}

/* ---------------------------------------------------------------------
 * Large arguments.  With p(x) = sum_m a_m x^m (m <= 5):
 *   i int p e^{-2x}/(b - 2ix) dx = sum_k i^{k+1} sum_m a_m (m+k)!/(2^{m+1} b^{k+1})
 *   i int p e^{-2x}/(B - i x^3) dx = sum_k i^{k+1} sum_m a_m (m+3k)! 2^{2-m}/bb^{3k+3}
 * Terms k odd are real, k even imaginary; summed to optimal truncation.
 */
#define POLY_MAX 6

/* step = 1 (shear, x^k) or 3 (bending, x^{3k}); inv = 1/b or 1/bb. */
static int asymptotic(const double *a, int step, double inv, mob_cresult *r)
{
	double g[POLY_MAX], re = 0, im = 0, grown = 0, last_re = INFINITY,
	       last_im = INFINITY, invp = step == 1 ? inv : inv * inv * inv;
	int k, m;

	for (m = 0; m < POLY_MAX; m++) {
		double fact = 1;

		for (int i = 2; i <= m; i++)
			fact *= i;
		g[m] = step == 1 ? fact / ldexp(1, m + 1) * inv
				 : fact * ldexp(1, 2 - m) * invp;
	}
	for (k = 0; k < ASYMP_KMAX; k++) {
		double t = 0, at;

		for (m = 0; m < POLY_MAX; m++) {
			t += a[m] * g[m];
			if (step == 1) {
				g[m] *= (m + k + 1) * inv;
			} else {
				double q = m + 3.0 * k;

				g[m] *= (q + 1) * (q + 2) * (q + 3) * invp;
			}
		}
		at = fabs(t);
		if (at > ((k & 1) ? last_re : last_im)) {
			/* terms grow: optimal truncation; at is omitted */
			grown = at;
			break;
		}
		if (k & 1) {
			last_re = at;
			re += (k & 2) ? t : -t;	/* i^{k+1} = (-1)^{(k+1)/2} */
		} else {
			last_im = at;
			im += (k & 2) ? -t : t;	/* i^{k+1} = i (-1)^{k/2} */
		}
		if (k >= 1 && last_re <= 0x1p-56 * fabs(re)
		    && last_im <= 0x1p-56 * fabs(im))
			break;
	}
	/* still decreasing: each part's first omitted term is below its last
	 * kept one */
	r->val = re + I * im;
	r->err_re = fmax(last_re, grown) + 4 * EPS * fabs(re);
	r->err_im = fmax(last_im, grown) + 4 * EPS * fabs(im);
	return k < ASYMP_KMAX ? GSL_SUCCESS : GSL_EMAXITER;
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

/* A shear term sum wt_n F_n(i b) = i int p(x) e^{-2x}/(b - 2ix) dx. */
static int shear_term(int cnt, const int *n, const double *wt,
		      const double *poly, double b, mob_cresult *r)
{
	if (b <= SHEAR_SMALL)
		return shear_series(cnt, n, wt, b, r);
	if (b < SHEAR_LARGE)
		return shear_expint(cnt, n, wt, b, r);
	return asymptotic(poly, 1, 1 / b, r);
}

/* A bending part i sum wt_n S_{n-1}/bb^3 = i int p(x) e^{-2x}/(B - ix^3). */
static int bend_part(int cnt, const int *n, const double *wt,
		     const double *poly, double bb, mob_cresult *r)
{
	mob_cresult x;
	int st;

	if (bb >= BEND_LARGE)
		return asymptotic(poly, 3, 1 / bb, r);
	st = bb <= BEND_SMALL ? bend_series(cnt, n, wt, bb, &x)
			      : bend_expint(cnt, n, wt, bb, &x);
	r->val = I * x.val;
	r->err_re = x.err_im;
	r->err_im = x.err_re;
	return st;
}

/* -(3/8) F_2(i bt) = (3/4) i int x e^{-2x}/(bt/2 - ix) dx. */
static int par_shear_transverse(double bt, mob_cresult *r)
{
	static const int n[1] = { 2 };
	static const double wt[1] = { -0.375 };
	static const double poly[POLY_MAX] = { 0, 1.5 };

	if (bt == 0) {
		set_exact(r, -0.375);
		return GSL_SUCCESS;
	}
	if (isinf(bt)) {
		set_exact(r, 0);
		return GSL_SUCCESS;
	}
	return shear_term(1, n, wt, poly, bt, r);
}

/* -(3/8)[F_2/2 - F_3 + (3/4) F_4](i b)
 *   = (3/4) i int x (1-x)^2 e^{-2x}/(b - 2ix) dx. */
static int par_shear_longitudinal(double b, mob_cresult *r)
{
	static const int n[3] = { 2, 3, 4 };
	static const double wt[3] = { -0.1875, 0.375, -0.28125 };
	static const double poly[POLY_MAX] = { 0, 0.75, -1.5, 0.75 };

	if (b == 0) {
		set_exact(r, -3.0 / 32);
		return GSL_SUCCESS;
	}
	if (isinf(b)) {
		set_exact(r, 0);
		return GSL_SUCCESS;
	}
	return shear_term(3, n, wt, poly, b, r);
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
	if (st)
		return domain_error(r), st;
	/* both integrands have one sign in each part: no cancellation */
	r->val = t.val + l.val;
	r->err_re = t.err_re + l.err_re + EPS * fabs(creal(r->val));
	r->err_im = t.err_im + l.err_im + EPS * fabs(cimag(r->val));
	return GSL_SUCCESS;
}

int mob_steady_perp_shear_e(double beta, mob_cresult *r)
{
	static const int n[1] = { 4 };
	static const double wt[1] = { -0.5625 };
	static const double poly[POLY_MAX] = { 0, 0, 0, 1.5 };

	if (bad_arg(beta))
		return domain_error(r);
	if (beta == 0 || isinf(beta)) {
		set_exact(r, beta == 0 ? -3.0 / 16 : 0);
		return GSL_SUCCESS;
	}
	return shear_term(1, n, wt, poly, beta, r);
}

int mob_steady_par_bending_e(double beta_b, mob_cresult *r)
{
	static const int n[1] = { 6 };
	static const double wt[1] = { 1.875 };
	static const double poly[POLY_MAX] = { 0, 0, 0, 0, 0, 0.375 };

	if (bad_arg(beta_b))
		return domain_error(r);
	if (beta_b == 0 || isinf(beta_b)) {
		set_exact(r, beta_b == 0 ? -3.0 / 32 : 0);
		return GSL_SUCCESS;
	}
	return bend_part(1, n, wt, poly, beta_b, r);
}

int mob_steady_perp_bending_e(double beta_b, mob_cresult *r)
{
	static const int n[3] = { 4, 5, 6 };
	static const double wt[3] = { 0.75, 3, 3.75 };
	static const double poly[POLY_MAX] = { 0, 0, 0, 0.75, 1.5, 0.75 };

	if (bad_arg(beta_b))
		return domain_error(r);
	if (beta_b == 0 || isinf(beta_b)) {
		set_exact(r, beta_b == 0 ? -15.0 / 16 : 0);
		return GSL_SUCCESS;
	}
	return bend_part(3, n, wt, poly, beta_b, r);
}
