/* fdt.c - the MSD of a mobility model through the fluctuation-dissipation
 * theorem.
 *
 * With u = omega t and F(u) = Re m(u/t), the two integrals
 *
 *   C = int_0^inf F(u) (1 - cos u)/u^2 du,   ratio = (2/pi) C,
 *   S = int_0^inf F(u) sin u/u du,           alpha = S/C
 *
 * (t dMSD/dt is (4 kB T mu0/pi) t S and MSD the same with C, so alpha needs
 * no differencing; F = 1 gives C = S = pi/2).  The range is split in three:
 *
 *   [0, u_lo]   the kernels are 1/2 and 1 there: one integral of F;
 *   [u_lo, 10]  a Gauss-Kronrod panel per decade of s = ln u, since the
 *               features of F have a fixed width in s wherever they are;
 *   [10, inf)   C = int F/u^2 - int F cos u/u^2, S = int F sin u/u: the
 *               first per decade of s, the oscillatory ones by QAWO
 *               (Chebyshev moments, any number of periods) on half-decade
 *               panels.  Each stops at the first grid point A beyond which
 *               F is flat enough: there F is replaced by F(A), whose tail
 *               integral is known (Si), and the rest is bounded by parts
 *               through the variation of F, taken over the nodes of the
 *               last panel and per half-decade over the next ten decades
 *               (a heuristic bound: F is assumed to have no feature
 *               narrower than a half-decade that these samples miss).
 *
 * Every panel adds its GSL error estimate and the callback's largest error
 * over the panel times a bound on the kernel's integral there (so that at
 * short times, where F's features sit at u << 1 under little kernel, the
 * callback's error counts only where it acts), the sums their rounding,
 * so err bounds the actual error.
 *
 * Sum-rule route (mob_fdt_msd_rate_e with no_jump): when int_0^inf F du
 * = 0, C = int_0^10 F (k_C - 1/2) - (1/2) int_10^inf F + the [10, inf)
 * parts above, and S likewise with k_S - 1; the subtracted kernels are
 * O(u^2) at 0, so a short-time MSD ~ t^4 under F ~ m(0) does not cancel.
 */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_expint.h>
#include "fdt.h"

#define LIMIT 200	/* subintervals per adaptive integral */
#define QAWO_LEVELS 3	/* bisections with cached QAWO moments */
#define NGRID 72	/* half-decade grid u_j = 10^(j/2) */
#define J_START 2	/* u = 10: a little over a period */
#define J_AHEAD 20	/* ten decades of samples for the flatness test */
#define MEMO 256	/* evaluations shared by the C and S panels */

enum memo_mode { MEMO_OFF, MEMO_RECORD, MEMO_REPLAY };

/* What an integrand needs, what the callback told it, and F on the grid. */
struct fdt_eval {
	mob_fdt_mobility f;
	void *ctx;
	double t;
	int status;	/* first failure of the callback */
	double max_err;	/* largest error the callback reported on Re m */
	double seg_err;	/* largest such error since seg_start() */
	double f_lo, f_hi;	/* range of F since panel_start() */
	double grid_f[NGRID], grid_err[NGRID];
	unsigned char have[NGRID];
	/* the C panel records F at its nodes, the S panel over the same
	 * interval asks for the same nodes in the same order */
	enum memo_mode memo;
	int memo_n, memo_pos;
	double memo_x[MEMO], memo_f[MEMO];
};

/* A sum of pieces with its error bound. */
struct fdt_sum {
	double val;
	double err;
	double abs;	/* sum of |piece|, for the rounding of the sum */
};

/* Scratch space of one call. */
struct fdt_work {
	gsl_integration_workspace *w;
	gsl_integration_qawo_table *cos_tab;
	gsl_integration_qawo_table *sin_tab;
};

/* F(u) = Re m(u/t); a failing callback is recorded and contributes 0, so
 * that GSL finishes quickly and the status is returned afterwards. */
static double re_m(double u, struct fdt_eval *e)
{
	double complex m;
	double err = 0;
	int status;

	if (e->status != GSL_SUCCESS)
		return 0;
	status = e->f(u / e->t, e->ctx, &m, &err);
	if (status == GSL_SUCCESS && !(isfinite(creal(m)) && err >= 0))
		status = GSL_ERANGE;
	if (status != GSL_SUCCESS) {
		e->status = status;
		return 0;
	}
	if (err > e->max_err)
		e->max_err = err;
	if (err > e->seg_err)
		e->seg_err = err;
	e->f_lo = fmin(e->f_lo, creal(m));
	e->f_hi = fmax(e->f_hi, creal(m));
	return creal(m);
}

/* Starts recording the range of F over one panel's nodes. */
static void panel_start(struct fdt_eval *e)
{
	e->f_lo = INFINITY;
	e->f_hi = -INFINITY;
}

/* Starts recording the callback's error over one interval: that error
 * times a bound on int |kernel| over the interval is added to the sum
 * (so that at short times, where F's features sit at u << 1 under a small
 * kernel mass, the callback's error counts only where it acts). */
static void seg_start(struct fdt_eval *e)
{
	e->seg_err = 0;
}

static double grid_u(int j)
{
	return pow(10, 0.5 * j);
}

static double grid_f(struct fdt_eval *e, int j)
{
	if (!e->have[j]) {
		double saved = e->seg_err;

		e->seg_err = 0;
		e->grid_f[j] = re_m(grid_u(j), e);
		e->grid_err[j] = e->seg_err;
		e->seg_err = fmax(saved, e->seg_err);
		e->have[j] = 1;
	}
	return e->grid_f[j];
}

/* max |F(u) - F(u_j)| over the nodes of the panel just done left of u_j
 * (dense: an F that oscillates under a decaying envelope, like the bulk
 * term, is seen there) and over the grid for ten decades on (sparse: a
 * feature still to come is seen there); and the largest |F| of those. */
static double variation_after(struct fdt_eval *e, int j, double *sup)
{
	double fa = grid_f(e, j), var = 0;
	int i;

	*sup = fabs(fa);
	if (e->f_lo <= e->f_hi) {
		var = fmax(e->f_hi - fa, fa - e->f_lo);
		*sup = fmax(*sup, fmax(fabs(e->f_lo), fabs(e->f_hi)));
	}
	for (i = j + 1; i <= j + J_AHEAD; i++) {
		var = fmax(var, fabs(grid_f(e, i) - fa));
		*sup = fmax(*sup, fabs(grid_f(e, i)));
	}
	return var;
}

/* (1 - cos u)/u^2 = 2 sin^2(u/2)/u^2 without cancellation near 0. */
static double one_minus_cos_over_u2(double u)
{
	double h = 0.5 * u;
	double sinc = h == 0 ? 1 : sin(h) / h;

	return 0.5 * sinc * sinc;
}

/* (1 - cos u)/u^2 - 1/2 and sin u/u - 1 (the kernels minus their values
 * at 0, for mobilities with int_0^inf F du = 0): Taylor series below 0.5
 * (remainders < 1e-17 relative), directly above (cancellation < 50x). */
static double kc_sub(double u)
{
	double v = u * u;

	if (u < 0.5)
		return -v / 24 * (1 - v / 30 * (1 - v / 56 * (1 - v / 90 *
			(1 - v / 132 * (1 - v / 182)))));
	return one_minus_cos_over_u2(u) - 0.5;
}

static double ks_sub(double u)
{
	double v = u * u;

	if (u < 0.5)
		return -v / 6 * (1 - v / 20 * (1 - v / 42 * (1 - v / 72 *
			(1 - v / 110 * (1 - v / 156)))));
	return sin(u) / u - 1;
}

/* Bounds on int_a^b |kernel| du: (1 - cos u)/u^2 <= min(1/2, 2/u^2),
 * |sin u/u| <= min(1, 1/u), |kc_sub| <= min(u^2/24, 1/2),
 * |ks_sub| <= min(u^2/6, 2). */
/* int_a^b min(c0, c2 u^2) du (the switch at u = sqrt(c0/c2)) */
static double mass_min_sq(double a, double b, double c0, double c2)
{
	double sw = sqrt(c0 / c2), lo = fmin(b, sw), m = 0;

	if (a < lo)
		m += c2 * (lo * lo * lo - a * a * a) / 3;
	if (b > sw)
		m += c0 * (b - fmax(a, sw));
	return m;
}

static double mass_kc(double a, double b)
{
	double m = 0;

	if (a < 2)
		m += 0.5 * (fmin(b, 2) - a);
	if (b > 2)
		m += 2 / fmax(a, 2) - 2 / b;
	return m;
}

static double mass_ks(double a, double b)
{
	double m = 0;

	if (a < 1)
		m += fmin(b, 1) - a;
	if (b > 1)
		m += log(b / fmax(a, 1));
	return m;
}

static double mass_kc_sub(double a, double b)
{
	return mass_min_sq(a, b, 0.5, 1.0 / 24);
}

static double mass_ks_sub(double a, double b)
{
	return mass_min_sq(a, b, 2, 1.0 / 6);
}

static double plain_f(double u, void *p)
{
	return re_m(u, p);
}

static void memo_set(struct fdt_eval *e, enum memo_mode mode)
{
	e->memo = mode;
	e->memo_pos = 0;
	if (mode == MEMO_RECORD)
		e->memo_n = 0;
}

/* F(u) for the integrand argument x (u or ln u), through the memo. */
static double re_m_memo(double x, double u, struct fdt_eval *e)
{
	double fx;
	int i;

	if (e->memo == MEMO_REPLAY) {
		if (e->memo_pos < e->memo_n && e->memo_x[e->memo_pos] == x)
			return e->memo_f[e->memo_pos++];
		for (i = 0; i < e->memo_n; i++)
			if (e->memo_x[i] == x)
				return e->memo_f[i];
	}
	fx = re_m(u, e);
	if (e->memo == MEMO_RECORD && e->memo_n < MEMO) {
		e->memo_x[e->memo_n] = x;
		e->memo_f[e->memo_n++] = fx;
	}
	return fx;
}

/* The integrands in s = ln u carry the Jacobian u. */
static double log_c(double s, void *p)
{
	double u = exp(s);

	return re_m_memo(s, u, p) * one_minus_cos_over_u2(u) * u;
}

static double log_s(double s, void *p)
{
	double u = exp(s);

	return re_m_memo(s, u, p) * sin(u);
}

static double log_c_sub(double s, void *p)
{
	double u = exp(s);

	return re_m_memo(s, u, p) * kc_sub(u) * u;
}

static double log_s_sub(double s, void *p)
{
	double u = exp(s);

	return re_m_memo(s, u, p) * ks_sub(u) * u;
}

static double log_plain(double s, void *p)
{
	double u = exp(s);

	return re_m(u, p) * u;
}

static double log_nonosc(double s, void *p)
{
	return re_m(exp(s), p) * exp(-s);
}

static double amp_c(double u, void *p)
{
	return re_m_memo(u, u, p) / (u * u);
}

static double amp_s(double u, void *p)
{
	return re_m_memo(u, u, p) / u;
}

static void sum_add(struct fdt_sum *s, double sign, double val, double err)
{
	s->val += sign * val;
	s->err += err;
	s->abs += fabs(val);
}

/* Statuses with which GSL still returns its best estimate and an error
 * estimate; the final accuracy is checked by the caller. */
static int integ_ok(int status)
{
	return status == GSL_SUCCESS || status == GSL_EROUND ||
	       status == GSL_EMAXITER || status == GSL_ESING ||
	       status == GSL_EDIVERGE;
}

/* GSL refuses epsrel below 50 eps when the absolute goal is 0 (a first
 * panel): the tightest it accepts. */
static double qag_epsrel(double epsrel)
{
	return fmax(epsrel, 64 * DBL_EPSILON);
}

/* One adaptive Gauss-Kronrod panel; abs_goal keeps panels that are
 * negligible next to the sum from chasing relative accuracy. */
static int panel_qag(double (*fn)(double, void *), struct fdt_eval *e,
		     struct fdt_work *wk, double a, double b, double epsrel,
		     double abs_goal, struct fdt_sum *sum)
{
	gsl_function g = { fn, e };
	double val, err;
	int status;

	status = gsl_integration_qag(&g, a, b, abs_goal, qag_epsrel(epsrel),
				     LIMIT,
				     GSL_INTEG_GAUSS21, wk->w, &val, &err);
	if (e->status != GSL_SUCCESS)
		return e->status;
	if (!integ_ok(status))
		return status;
	sum_add(sum, 1, val, err);
	return GSL_SUCCESS;
}

/* One panel of int fn(u) w(u) du with w = cos or sin (the table's).  The
 * table caches moments for QAWO_LEVELS bisections only (recomputing them is
 * most of the cost); a panel that needs more is split in two. */
static int panel_qawo(double (*fn)(double, void *), struct fdt_eval *e,
		      struct fdt_work *wk, gsl_integration_qawo_table *tab,
		      double a, double b, double epsrel, double abs_goal,
		      double sign, struct fdt_sum *sum, int depth)
{
	gsl_function g = { fn, e };
	double val, err, m = 0.5 * (a + b);
	int status, out_of_table;

	status = gsl_integration_qawo_table_set_length(tab, b - a);
	if (status != GSL_SUCCESS)
		return status;
	status = gsl_integration_qawo(&g, a, abs_goal, qag_epsrel(epsrel),
				      LIMIT, wk->w,
				      tab, &val, &err);
	if (e->status != GSL_SUCCESS)
		return e->status;
	/* GSL_ETABLE (GSL_ECACHE in some versions): the table is exhausted */
	out_of_table = status == GSL_ETABLE || status == GSL_ECACHE;
	if (out_of_table && depth < 4) {
		status = panel_qawo(fn, e, wk, tab, a, m, epsrel, abs_goal / 2,
				    sign, sum, depth + 1);
		if (!status)
			status = panel_qawo(fn, e, wk, tab, m, b, epsrel,
					    abs_goal / 2, sign, sum, depth + 1);
		return status;
	}
	if (!integ_ok(status) && !out_of_table)
		return status;
	sum_add(sum, sign, val, err);
	return GSL_SUCCESS;
}

/* Accuracy goal of a sum: relative to its value, or to the size of its
 * pieces when they cancel (nothing better is possible then). */
static double goal(const struct fdt_sum *s, double tol)
{
	return tol / 16 * fmax(fabs(s->val), 1e-2 * s->abs);
}

/* Last grid index the tails may run to: there a variation of order sup|F|
 * costs ~ 1e-3 tol sup|F| in S. */
static int grid_cap(double tol)
{
	int j = J_START;

	while (grid_u(j) < 3e3 / tol && j + J_AHEAD < NGRID - 1)
		j++;
	return j;
}

/* [0, 10]: decade panels top down (so that abs_goal follows the largest
 * panel), then [0, u_lo] where the kernels are constant. */
static int low_part(struct fdt_eval *e, struct fdt_work *wk, double tol,
		    int want_s, struct fdt_sum *c, struct fdt_sum *s)
{
	double u_lo = 1e-3 * tol;	/* [0, u_lo] adds < u_lo sup|F| */
	double epsrel = tol / 16, b = grid_u(J_START);
	struct fdt_sum f0 = { 0, 0, 0 };
	int status;

	while (b > u_lo) {
		double a = fmax(b / 10, u_lo);

		seg_start(e);
		memo_set(e, MEMO_RECORD);
		status = panel_qag(log_c, e, wk, log(a), log(b), epsrel,
				   1e-2 * epsrel * c->abs, c);
		memo_set(e, MEMO_REPLAY);
		if (!status && want_s)
			status = panel_qag(log_s, e, wk, log(a), log(b), epsrel,
					   1e-2 * epsrel * s->abs, s);
		memo_set(e, MEMO_OFF);
		if (status)
			return status;
		c->err += e->seg_err * mass_kc(a, b);
		s->err += e->seg_err * mass_ks(a, b);
		b = a;
	}
	seg_start(e);
	status = panel_qag(plain_f, e, wk, 0, u_lo, epsrel,
			   1e-2 * epsrel * fmax(c->abs, s->abs), &f0);
	if (status)
		return status;
	c->err += e->seg_err * 0.5 * u_lo;
	s->err += e->seg_err * u_lo;
	/* kernels 1/2 - u^2/24 and 1 - u^2/6 */
	sum_add(c, 1, 0.5 * f0.val, 0.5 * f0.err + u_lo * u_lo * fabs(f0.val));
	if (want_s)
		sum_add(s, 1, f0.val, f0.err + u_lo * u_lo * fabs(f0.val));
	return GSL_SUCCESS;
}

/* int_10^inf F/u^2 du per decade of s, until F is flat beyond u = A:
 * there int_A^inf (F - F(A))/u^2 <= sup|F - F(A)|/A. */
static int nonosc_part(struct fdt_eval *e, struct fdt_work *wk, double tol,
		       double goal_c, struct fdt_sum *c)
{
	int j, cap = grid_cap(tol);
	double var, sup, a, bound;
	int status;

	panel_start(e);
	for (j = J_START;; j += 2) {
		a = grid_u(j);
		var = variation_after(e, j, &sup);
		/* twice the sampled variation, and 2 sup|F| past the samples */
		bound = 2 * var / a + 2 * sup / grid_u(j + J_AHEAD);
		if (e->status)
			return e->status;
		if ((bound <= goal_c && j > J_START) || j + 2 > cap)
			break;
		panel_start(e);
		seg_start(e);
		status = panel_qag(log_nonosc, e, wk, log(a),
				   log(grid_u(j + 2)), tol / 16, goal_c / 32,
				   c);
		if (status)
			return status;
		c->err += e->seg_err * (1 / a - 1 / grid_u(j + 2));
	}
	sum_add(c, 1, grid_f(e, j) / a,
		bound + 2 * DBL_EPSILON / a * sup + e->grid_err[j] / a);
	return GSL_SUCCESS;
}

/* int_A^inf cos u/u^2 du and int_A^inf sin u/u du (absolute error ~eps). */
static double cos_tail(double a)
{
	return cos(a) / a - (M_PI_2 - gsl_sf_Si(a));
}

static double sin_tail(double a)
{
	return M_PI_2 - gsl_sf_Si(a);
}

/* Closes an oscillatory sum at u_j if F is flat enough beyond (or the
 * cap is reached): F(u_j) times the known tail, and by parts the rest is
 * <= (TV(F) + sup|F - F(A)|)/A^n (n = 2 for C, 1 for S), with TV taken as
 * twice the sampled variation.  Returns whether it closed. */
static int osc_close(struct fdt_eval *e, int j, int is_s, int cap,
		     double goal_x, struct fdt_sum *x)
{
	double a = grid_u(j), var, sup, bound, fa;
	int n = is_s ? 1 : 2;

	var = variation_after(e, j, &sup);
	bound = 3 * var / pow(a, n) + 4 * sup / pow(grid_u(j + J_AHEAD), n);
	if (e->status || (bound > goal_x && j + 1 <= cap))
		return 0;
	fa = grid_f(e, j);
	bound += 4 * DBL_EPSILON * fabs(fa);
	if (is_s)
		sum_add(x, 1, fa * sin_tail(a),
			bound + e->grid_err[j] * fabs(sin_tail(a)));
	else
		sum_add(x, -1, fa * cos_tail(a),
			bound + e->grid_err[j] * fabs(cos_tail(a)));
	return 1;
}

/* -int F cos u/u^2 (into C) and int F sin u/u (into S) over [10, inf):
 * half-decade QAWO panels, both on the same nodes, until each closes. */
static int osc_part(struct fdt_eval *e, struct fdt_work *wk, double tol,
		    int want_s, double goal_c, double goal_s,
		    struct fdt_sum *c, struct fdt_sum *s)
{
	int j, cap = grid_cap(tol), done_c = 0, done_s = !want_s;
	int status = GSL_SUCCESS;

	for (j = J_START; !(done_c && done_s); j++) {
		double a = grid_u(j), b = grid_u(j + 1);

		if (j >= J_START + 2) {	/* past a few periods */
			done_c = done_c || osc_close(e, j, 0, cap, goal_c, c);
			done_s = done_s || osc_close(e, j, 1, cap, goal_s, s);
			if (e->status)
				return e->status;
		}
		panel_start(e);
		seg_start(e);
		memo_set(e, MEMO_RECORD);
		if (!done_c)
			status = panel_qawo(amp_c, e, wk, wk->cos_tab, a, b,
					    tol / 16, goal_c / 32, -1, c, 0);
		memo_set(e, done_c ? MEMO_OFF : MEMO_REPLAY);
		if (!status && !done_s)
			status = panel_qawo(amp_s, e, wk, wk->sin_tab, a, b,
					    tol / 16, goal_s / 32, 1, s, 0);
		memo_set(e, MEMO_OFF);
		if (status)
			return status;
		if (!done_c)
			c->err += e->seg_err * (1 / a - 1 / b);
		if (!done_s)
			s->err += e->seg_err * log(b / a);
	}
	return GSL_SUCCESS;
}

static void work_free(struct fdt_work *wk)
{
	if (wk->w)
		gsl_integration_workspace_free(wk->w);
	if (wk->cos_tab)
		gsl_integration_qawo_table_free(wk->cos_tab);
	if (wk->sin_tab)
		gsl_integration_qawo_table_free(wk->sin_tab);
}

static int work_alloc(struct fdt_work *wk)
{
	wk->w = gsl_integration_workspace_alloc(LIMIT);
	wk->cos_tab = gsl_integration_qawo_table_alloc(1, 1, GSL_INTEG_COSINE,
						       QAWO_LEVELS);
	wk->sin_tab = gsl_integration_qawo_table_alloc(1, 1, GSL_INTEG_SINE,
						       QAWO_LEVELS);
	if (!wk->w || !wk->cos_tab || !wk->sin_tab) {
		work_free(wk);
		return GSL_ENOMEM;
	}
	return GSL_SUCCESS;
}

/* [0, 10] with the sum rule int_0^inf F du = 0 used: the kernels minus
 * their values at 0 (kc_sub, ks_sub ~ u^2 there), so that at short times,
 * where F ~ F(0) over u << 1 and int F du cancels to nothing, no
 * cancellation is left.  Decade panels top down until the rest, [0, a],
 * is below the goal: |kc_sub| <= u^2/24 gives <= sup|F| a^3/72 (S: a^3/18),
 * with sup|F| on [0, a] taken as twice that of the last panel (heuristic:
 * F has no feature below the panels that sampled it). */
static int low_part_sub(struct fdt_eval *e, struct fdt_work *wk, double tol,
			int want_s, struct fdt_sum *c, struct fdt_sum *s)
{
	/* the panels of F kc_sub partly cancel (F changes sign): finer */
	double epsrel = tol / 256, b = grid_u(J_START), a, sup = 0, rc, rs;
	int status, n;

	for (n = 0; n < 400; n++, b = a) {
		a = b / 10;
		panel_start(e);
		seg_start(e);
		memo_set(e, MEMO_RECORD);
		status = panel_qag(log_c_sub, e, wk, log(a), log(b), epsrel,
				   1e-2 * epsrel * c->abs, c);
		memo_set(e, MEMO_REPLAY);
		if (!status && want_s)
			status = panel_qag(log_s_sub, e, wk, log(a), log(b),
					   epsrel, 1e-2 * epsrel * s->abs, s);
		memo_set(e, MEMO_OFF);
		if (status)
			return status;
		c->err += e->seg_err * mass_kc_sub(a, b);
		s->err += e->seg_err * mass_ks_sub(a, b);
		if (e->f_lo <= e->f_hi)
			sup = 2 * fmax(fabs(e->f_lo), fabs(e->f_hi));
		rc = sup * a * a * a / 72;
		rs = sup * a * a * a / 18;
		if (rc <= goal(c, tol) / 64 &&
		    (!want_s || rs <= goal(s, tol) / 64))
			break;
	}
	c->err += rc;
	if (want_s)
		s->err += rs;
	return GSL_SUCCESS;
}

/* int_10^inf F du per decade (the sum rule's other half: -1/2 of it goes
 * into C, -1 into S), until the rest, taken as the geometric series of
 * the last decade's ratio q to the one before (q <= 1/2; heuristic: past
 * its last feature F decays at least that fast, as a power law does), is
 * below the goal: twice last q/(1 - q) is then added to the error.  At
 * most MEAN_DECADES decades (the callback is then asked for omega up to
 * 10^(MEAN_DECADES + 1)/t). */
#define MEAN_DECADES 40

static int mean_tail_part(struct fdt_eval *e, struct fdt_work *wk, double tol,
			  int want_s, struct fdt_sum *c, struct fdt_sum *s)
{
	struct fdt_sum m = { 0, 0, 0 };
	double prev = INFINITY, rest = INFINITY, goal_m;
	int k, status;

	goal_m = fmin(2 * goal(c, tol), want_s ? goal(s, tol) : INFINITY);
	for (k = 0; k < MEAN_DECADES; k++) {
		double a = grid_u(J_START + 2 * k), b = 10 * a, before = m.val;
		double last, q;

		seg_start(e);
		status = panel_qag(log_plain, e, wk, log(a), log(b), tol / 16,
				   goal_m / 32, &m);
		if (status)
			return status;
		m.err += e->seg_err * (b - a);
		last = fabs(m.val - before);
		q = last / prev;
		prev = last;
		/* the rest as estimated after this decade; the last estimate
		 * stands if the goal is not reached within MEAN_DECADES (a
		 * tight tol: the sum is then as good as that rest allows) */
		rest = INFINITY;
		if (k > 0 && (last == 0 || q <= 0.5)) {
			rest = last == 0 ? 0 : 2 * last * q / (1 - q);
			if (rest <= goal_m / 64)
				break;
		}
	}
	m.err += rest;
	sum_add(c, -0.5, m.val, 0.5 * m.err);
	if (want_s)
		sum_add(s, -1, m.val, m.err);
	return GSL_SUCCESS;
}

/* C and S; with sub, the low part uses the sum rule (low_part_sub) and
 * the mean tail is added. */
static int integrate(struct fdt_eval *e, double tol, int want_s, int sub,
		     struct fdt_sum *c, struct fdt_sum *s)
{
	struct fdt_work wk = { 0, 0, 0 };
	double goal_c, goal_s;
	int status = work_alloc(&wk);

	if (status)
		return status;
	status = sub ? low_part_sub(e, &wk, tol, want_s, c, s)
		     : low_part(e, &wk, tol, want_s, c, s);
	goal_c = goal(c, tol);
	goal_s = goal(s, tol);
	if (!status && sub)
		status = mean_tail_part(e, &wk, tol, want_s, c, s);
	if (!status)
		status = nonosc_part(e, &wk, tol, goal_c, c);
	if (!status)
		status = osc_part(e, &wk, tol, want_s, goal_c, goal_s, c, s);
	work_free(&wk);
	return status;
}

/* Final error of a sum: the pieces' (each with the callback's error over
 * its interval times its kernel mass) and the rounding of the sum. */
static double sum_error(const struct fdt_sum *s)
{
	return s->err + 4 * DBL_EPSILON * s->abs;
}

/* C and S with their errors, by one of the two routes. */
static int fdt_sums(mob_fdt_mobility f, void *ctx, double t, double tol,
		    int want_s, int sub, mob_result *c, mob_result *s)
{
	struct fdt_eval e = { .f = f, .ctx = ctx, .t = t, .f_lo = INFINITY,
			      .f_hi = -INFINITY };
	struct fdt_sum cs = { 0, 0, 0 }, ss = { 0, 0, 0 };
	int status = integrate(&e, tol, want_s, sub, &cs, &ss);

	c->val = cs.val;
	c->err = sum_error(&cs);
	s->val = ss.val;
	s->err = sum_error(&ss);
	return status;
}

static int check_args(mob_fdt_mobility f, double t, double tol,
		      mob_result *ratio, double *tol_int)
{
	if (!f || !ratio || !(t > 0) || !isfinite(t) || !(tol > 0))
		return GSL_EDOM;
	/* QAG needs epsrel >= 50 eps; beyond 0.1 nothing is gained */
	*tol_int = fmin(fmax(tol, 2e-13), 0.1);
	return GSL_SUCCESS;
}

int mob_fdt_msd_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		  mob_result *ratio, mob_result *alpha)
{
	return mob_fdt_msd_tols_e(f, ctx, t, tol, tol, ratio, alpha);
}

int mob_fdt_msd_tols_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		       double alpha_tol, mob_result *ratio, mob_result *alpha)
{
	mob_result c, s;
	double tol_int;
	int status = check_args(f, t, tol, ratio, &tol_int);

	if (status)
		return status;
	status = fdt_sums(f, ctx, t, tol_int, alpha != NULL, 0, &c, &s);
	if (status)
		return status;
	ratio->val = M_2_PI * c.val;
	ratio->err = M_2_PI * c.err + DBL_EPSILON * fabs(ratio->val);
	if (!(ratio->err <= tol * fabs(ratio->val)))
		status = GSL_ETOL;
	if (!alpha)
		return status;
	alpha->val = c.val != 0 ? s.val / c.val : 0;
	/* S/C - (S - dS)/(C - dC) <= (|dS| + |S/C| |dC|)/(|C| - |dC|) */
	alpha->err = c.err < fabs(c.val) ?
		(s.err + fabs(alpha->val) * c.err) / (fabs(c.val) - c.err) +
		2 * DBL_EPSILON * fabs(alpha->val) : INFINITY;
	if (!(alpha->err <= alpha_tol * fabs(alpha->val)))
		status = GSL_ETOL;
	return status;
}

/* ratio = (2/pi) C and rate = (2/pi) S, and whether both are within tol. */
static int rate_result(const mob_result *c, const mob_result *s,
			  double tol, mob_result *ratio, mob_result *rate)
{
	int ok;

	ratio->val = M_2_PI * c->val;
	ratio->err = M_2_PI * c->err + DBL_EPSILON * fabs(ratio->val);
	rate->val = M_2_PI * s->val;
	rate->err = M_2_PI * s->err + DBL_EPSILON * fabs(rate->val);
	ok = ratio->err <= tol * fabs(ratio->val) &&
	     rate->err <= tol * fabs(rate->val);
	return ok ? GSL_SUCCESS : GSL_ETOL;
}

/* The larger relative error of the two (INFINITY for an error on 0 or a
 * NaN). */
static double worst_rel(const mob_result *a, const mob_result *b)
{
	double ra = a->err / fabs(a->val), rb = b->err / fabs(b->val);

	if (!(ra >= 0) || !(rb >= 0))
		return INFINITY;
	return fmax(ra, rb);
}

int mob_fdt_msd_rate_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		       int no_jump, mob_result *ratio, mob_result *rate)
{
	mob_result c, s, c2, s2, r2, q2;
	double tol_int;
	int status = check_args(f, t, tol, ratio, &tol_int);

	if (status || !rate)
		return status ? status : GSL_EDOM;
	status = fdt_sums(f, ctx, t, tol_int, 1, 0, &c, &s);
	if (status)
		return status;
	status = rate_result(&c, &s, tol, ratio, rate);
	if (status != GSL_ETOL || !no_jump)
		return status;
	/* short times: the sum-rule route, kept if it is more accurate */
	if (fdt_sums(f, ctx, t, tol_int, 1, 1, &c2, &s2))
		return GSL_ETOL;	/* the plain route's result stands */
	status = rate_result(&c2, &s2, tol, &r2, &q2);
	if (worst_rel(&r2, &q2) < worst_rel(ratio, rate)) {
		*ratio = r2;
		*rate = q2;
		return status;
	}
	return GSL_ETOL;
}

int mob_fdt_vacf_of_slope_e(mob_fdt_mobility slope, void *ctx, double t,
			    double tol, int no_jump, mob_result *phi)
{
	mob_result ratio, rate;
	int status = mob_fdt_msd_rate_e(slope, ctx, t, tol, no_jump, &ratio,
					&rate);

	if (status && status != GSL_ETOL)
		return status;
	phi->val = -rate.val / t;
	phi->err = rate.err / t + MOB_EPS * fabs(phi->val);
	return status;
}
