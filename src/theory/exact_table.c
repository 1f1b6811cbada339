/* exact_table.c - the exact steady Re Delta mu(omega) of one set and
 * direction tabulated in log omega, and its MSD through the FDT
 * (exact.h, mob_exact_table). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "fdt.h"

#define NC 24			/* Chebyshev nodes per decade (steady) */

/* Widens [*lo, *hi] by the rate 1/T when it is finite and > 0. */
static void add_rate(double T, double *lo, double *hi)
{
	if (T > 0 && isfinite(T)) {
		*lo = fmin(*lo, 1 / T);
		*hi = fmax(*hi, 1 / T);
	}
}

/* Widens the lower end by the rate 1/T: a slow feature that does not
 * reach the top (surface viscosity's Kelvin-Voigt times, exact.h: the
 * viscous kernels' rates 2x/(T (1 + 2x v)) lie below the elastic 2x/T
 * and saturate at 1/T_v for x > 1/v). */
static void add_slow_rate(double T, double *lo)
{
	if (T > 0 && isfinite(T))
		*lo = fmin(*lo, 1 / T);
}

/* ln |k_s (i omega/w0)^a + k_a| - ln omega - ln target at x = ln omega:
 * the log of a power-law kernel's inverse group (viscous.h, without
 * viscosity) over target; its slope in x lies in [-1, a - 1]. */
static double power_gap(double x, double k_s, double k_a, double a,
			double w0, double target)
{
	double m = k_s > 0 ? k_s * exp(a * (x - log(w0))) : 0;

	return log(hypot(m * cos(M_PI_2 * a) + k_a, m * sin(M_PI_2 * a))) -
	       x - log(target);
}

/* The rate of a power-law kernel: the omega > 0 where |k_s (i omega/w0)^a
 * + k_a|/omega = target, 0 < a < 1 (the quotient falls strictly).  At
 * w1 = max(k_a/target, (k_s w0^-a/target)^(1/(1-a))) it is >= target
 * (either term alone is), at w1 2^(1/(1-a)) <= target (each term is at
 * most half of it there): bisection in ln omega on that bracket. */
static double power_rate(double k_s, double k_a, double a, double w0,
			 double target)
{
	double x0 = fmax(log(k_a / target),
			 (log(k_s) - a * log(w0) - log(target)) / (1 - a));
	double x1 = x0 + M_LN2 / (1 - a);

	for (int i = 0; i < 64; i++) {
		double x = 0.5 * (x0 + x1);

		if (power_gap(x, k_s, k_a, a, w0, target) > 0)
			x0 = x;
		else
			x1 = x;
	}
	return exp(0.5 * (x0 + x1));
}

/* Widens [*lo, *hi] by the rate omega (or only *lo when slow) when it
 * is finite and > 0. */
static void add_omega(double omega, int slow, double *lo, double *hi)
{
	if (omega > 0 && isfinite(omega)) {
		*lo = fmin(*lo, omega);
		if (!slow)
			*hi = fmax(*hi, omega);
	}
}

/* The shear and area rates of a power-law modulus (0 < a < 1), the
 * elastic 1/T_s and 1/T_l at a = 0: the transverse |beta_t| = 2 (beta_t =
 * 2 omega T_s when elastic), the longitudinal |beta| = 1, and the
 * viscous crossovers, where the power law's part of an inverse group
 * meets its viscous part 1/beta_v (T_vs, T_va when elastic: slow rates,
 * as add_slow_rate's). */
static void add_power_law_rates(const mob_params *p, double *lo, double *hi)
{
	mob_groups g;
	double a = p->ksexp, w0 = p->ksw0;

	mob_groups_at(p, 1, 0, &g);
	if (g.k_s > 0 && isfinite(g.k_s)) {
		add_omega(power_rate(g.k_s, 0, a, w0, 0.5), 0, lo, hi);
		if (g.inv_beta_vs > 0 && isfinite(g.inv_beta_vs))
			add_omega(power_rate(g.k_s, 0, a, w0, g.inv_beta_vs),
				  1, lo, hi);
	}
	if (g.k_s + g.k_a > 0 && isfinite(g.k_s + g.k_a)) {
		add_omega(power_rate(g.k_s, g.k_a, a, w0, 1), 0, lo, hi);
		if (g.inv_beta_va > 0 && isfinite(g.inv_beta_va))
			add_omega(power_rate(g.k_s, g.k_a, a, w0, g.inv_beta_va),
				  1, lo, hi);
	}
}

void mob_exact_rates(const mob_params *p, double *lo, double *hi)
{
	*lo = INFINITY;
	*hi = 0;
	if (p->ksexp > 0 && p->ksexp < 1) {
		add_power_law_rates(p, lo, hi);
		add_rate(mob_T_b(p), lo, hi);
		add_rate(mob_T_t(p), lo, hi);
		return;
	}
	add_rate(mob_T_s(p), lo, hi);
	add_rate(mob_T_l(p), lo, hi);
	add_rate(mob_T_b(p), lo, hi);
	add_rate(mob_T_t(p), lo, hi);
	add_slow_rate(mob_T_vs(p), lo);
	add_slow_rate(mob_T_va(p), lo);
}

/* Re Delta mu/mu0 of the solver at omega, with part's kernels. */
static int re_delta(const mob_params *p, const char *part,
		    const mob_exact_ctx *c, double omega, double *re,
		    double *err)
{
	mob_exact_kernels k;
	mob_cresult r;
	int status;

	mob_exact_kernels_at(p, omega, &k);
	status = mob_exact_kernels_select_part(p, part, &k);
	if (!status)
		status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	*err = r.err_re;
	return status;
}

/* Re Delta mu/mu0 as omega -> inf (mob_exact_kernels_high_frequency):
 * 0 when every kernel vanishes there (an elastic membrane), else the
 * solver's value with the hard parts and viscous plateaus left. */
static int re_high_frequency(const mob_params *p, const char *part,
			     const mob_exact_ctx *c, double *re)
{
	mob_groups g;
	mob_exact_kernels k;
	mob_cresult r;
	int status;

	mob_groups_at(p, 1, 0, &g);
	status = mob_exact_kernels_high_frequency(&g, &k);
	*re = 0;
	if (status || (isinf(creal(k.beta)) && isinf(creal(k.beta_t)) &&
		       isinf(k.beta_b)))
		return status;
	status = mob_exact_kernels_select_part(p, part, &k);
	if (!status)
		status = mob_exact_delta_e(c, &k, &r);
	*re = creal(r.val);
	return status;
}

/* The Chebyshev interpolant of a piece on its n nodes (values v). */
static void cheb_coefs(int n, const double *v, double *a)
{
	for (int j = 0; j < n; j++) {
		double s = 0;

		for (int k = 0; k < n; k++)
			s += v[k] * cos(M_PI * j * (k + 0.5) / n);
		a[j] = (j ? 2.0 : 1.0) * s / n;
	}
}

static double cheb_eval(int n, const double *a, double x)
{
	double b1 = 0, b2 = 0;

	for (int j = n - 1; j >= 1; j--) {
		double b = 2 * x * b1 - b2 + a[j];

		b2 = b1;
		b1 = b;
	}
	return x * b1 - b2 + a[0];
}

/* d/dx of the series a at x: sum_j a_j j U_{j-1}(x), by Clenshaw's
 * recurrence for the U series with coefficients (k + 1) a_{k+1}. */
static double cheb_slope(int n, const double *a, double x)
{
	double b1 = 0, b2 = 0;

	for (int k = n - 2; k >= 0; k--) {
		double b = (k + 1) * a[k + 1] + 2 * x * b1 - b2;

		b2 = b1;
		b1 = b;
	}
	return b1;
}

/* An error bound on d/dx of piece a: the last two coefficients times
 * |T_j'| <= j^2 (the series converges geometrically, so the terms left
 * out are smaller than these). */
static double cheb_slope_tail(int n, const double *a)
{
	return (n - 2) * (n - 2) * fabs(a[n - 2]) +
	       (n - 1) * (n - 1) * fabs(a[n - 1]);
}

/* The piece of u (log10 omega) and its variable x in [-1, 1]. */
static const double *piece_of(const mob_exact_table *t, double u, double *x)
{
	int i = (int)floor(u - t->u_lo);

	if (i >= t->npieces)
		i = t->npieces - 1;
	*x = 2 * (u - t->u_lo - i) - 1;
	return t->coef + (size_t)i * t->nc;
}

double mob_exact_table_re(const mob_exact_table *t, double omega)
{
	double u = log10(omega), x;
	const double *a;

	if (u <= t->u_lo)	/* the power law to the wall's value */
		return t->re_zero + (t->re_lo - t->re_zero) *
				    pow(10, t->p_lo * (u - t->u_lo));
	if (u > t->u_hi)	/* Re Delta mu - its limit ~ omega^p_hi beyond
				   every kernel */
		return t->re_inf + (t->re_hi - t->re_inf) *
		       pow(10, t->p_hi * (u - t->u_hi));
	a = piece_of(t, u, &x);
	return cheb_eval(t->nc, a, x);
}

void mob_exact_table_local_err(const mob_exact_table *t, double omega,
			       double *err, double *slope_err)
{
	double u = log10(omega);
	int i = (int)floor(u - t->u_lo);

	if (i < 0)
		i = 0;
	if (i >= t->npieces)
		i = t->npieces - 1;
	*err = t->piece_err[2 * i];
	*slope_err = t->piece_err[2 * i + 1];
}

/* d/d ln omega = (2/ln 10) d/dx on a piece; the power law's below the
 * table, p_hi (Re Delta mu - re_inf) on the omega^p_hi tail above. */
double mob_exact_table_slope(const mob_exact_table *t, double omega)
{
	double u = log10(omega), x;
	const double *a;

	if (u <= t->u_lo)
		return t->p_lo * (mob_exact_table_re(t, omega) - t->re_zero);
	if (u > t->u_hi)
		return t->p_hi * (mob_exact_table_re(t, omega) - t->re_inf);
	a = piece_of(t, u, &x);
	return 2 / M_LN10 * cheb_slope(t->nc, a, x);
}

/* Below u_lo Re Delta mu approaches its zero-frequency (wall) value as a
 * power of omega, omega^(1/3) for perp's bending (Re(1 - K_B) = B^2/(x^6
 * + B^2) over a weight finite at x = 0), omega^1 or faster otherwise,
 * still ~1e-3 of it away at 1e-8 of the slowest rate: the tail is the
 * power law F0 + (F(lo) - F0) (omega/lo)^p, F0 the solver's value at 0,
 * p the log slope of the first piece at lo over F(lo) - F0 (0 when it
 * does not fall: the value at lo). */
static void low_end(mob_exact_table *t)
{
	double d, slope;

	t->re_lo = cheb_eval(t->nc, t->coef, -1);	/* continuous at u_lo */
	d = t->re_lo - t->re_zero;
	slope = 2 / M_LN10 * cheb_slope(t->nc, t->coef, -1);
	t->p_lo = d != 0 && slope / d > 0 ? slope / d : 0;
}

/* Fills the pieces of t (u_lo, npieces and nc set) with the values of f
 * at each piece's nc Chebyshev nodes, in parallel over the nodes (the
 * solver's calls are independent and f's context is read-only); err the
 * largest value err f reports plus each piece's last two coefficients
 * (the series converges geometrically, strip one decade wide); slope_err
 * the value err (a smooth function of omega, analytic in the strip |Im
 * ln omega| < pi/2 like the kernels: by Cauchy's estimate on a disc of
 * radius pi/2 its slope in ln omega is at most 2/pi of its size) plus
 * the derivative of each piece's tail; piece_err the same per piece
 * (mob_exact_table_local_err); then the power law below u_lo (low_end,
 * to re_zero). */
int mob_exact_table_fill(mob_exact_table *t, mob_exact_table_value f,
			 const void *ctx)
{
	int n = t->npieces * t->nc, status = GSL_SUCCESS;
	double *v = malloc(sizeof(double) * n), *e = malloc(sizeof(double) * n);
	double verr = 0;

	t->coef = malloc(sizeof(double) * n);
	t->piece_err = malloc(sizeof(double) * 2 * t->npieces);
	if (!v || !e || !t->coef || !t->piece_err) {
		free(v);
		free(e);
		mob_exact_table_free(t);
		return GSL_ENOMEM;
	}
#pragma omp parallel for schedule(dynamic, 1) reduction(| : status)
	for (int j = 0; j < n; j++) {
		double x = cos(M_PI * (j % t->nc + 0.5) / t->nc);

		e[j] = 0;
		status |= f(pow(10, t->u_lo + j / t->nc + (x + 1) / 2), ctx,
			    &v[j], &e[j]);
	}
	for (int j = 0; j < n; j++)
		verr = fmax(verr, e[j]);
	t->err = t->slope_err = verr;
	t->p_hi = -2;		/* the elastic tail; a power law's: its caller's */
	t->hi_rel = t->lo_drift = 0;
	for (int i = 0; i < t->npieces && !status; i++) {
		double *a = t->coef + (size_t)i * t->nc, ve = 0, tail, stail;

		for (int k = 0; k < t->nc; k++)
			ve = fmax(ve, e[i * t->nc + k]);
		cheb_coefs(t->nc, v + (size_t)i * t->nc, a);
		tail = fabs(a[t->nc - 1]) + fabs(a[t->nc - 2]);
		stail = 2 / M_LN10 * cheb_slope_tail(t->nc, a);
		t->err += tail;
		t->slope_err += stail;
		t->piece_err[2 * i] = ve + tail;
		t->piece_err[2 * i + 1] = ve + stail;
	}
	free(v);
	free(e);
	if (status)
		return GSL_EFAILED;
	low_end(t);
	return GSL_SUCCESS;
}

/* The set and the solver's projections: what steady_value reads. */
struct steady_ctx {
	const mob_params *p;
	const char *part;
	mob_exact_ctx c;
};

/* The steady solver's Re Delta mu at omega (mob_exact_table_fill's f). */
static int steady_value(double omega, const void *ctx, double *re,
			double *err)
{
	const struct steady_ctx *s = ctx;

	return re_delta(s->p, s->part, &s->c, omega, re, err);
}

int mob_exact_table_build(const mob_params *p, mob_dir dir, mob_exact_table *t)
{
	return mob_exact_table_build_part(p, dir, NULL, t);
}

/* Whether the power law moves a kernel: 0 < a < 1 and a finite ks > 0
 * (ks = 0 or inf leave the modulus absent or hard at every omega). */
static int power_law_live(const mob_params *p)
{
	return p->ksexp > 0 && p->ksexp < 1 && p->ks > 0 && isfinite(p->ks);
}

int mob_exact_table_span(const mob_params *p, double *u_lo, double *u_hi)
{
	double lo, hi, h = p->z0 / p->R, a = p->ksexp;

	*u_lo = *u_hi = NAN;
	if (a >= 1)
		return GSL_EUNIMPL;	/* a viscosity: no power-law tail */
	mob_exact_rates(p, &lo, &hi);
	if (!(hi > 0))
		return GSL_EDOM;	/* a wall or nothing: no frequency dependence */
	if (!power_law_live(p)) {
		*u_lo = floor(log10(lo) - 8);
		*u_hi = ceil(log10(hi * pow(h / (h - 1), 3)) + 4);
	} else {	/* |beta_t| ~ omega^(1-a): 1/(1-a) decades per elastic one */
		*u_lo = floor(log10(lo) - 8 / (1 - a));
		*u_hi = ceil(log10(hi) + fmax(3, 1 / (1 - a)) *
			     log10(h / (h - 1)) + 4 / (1 - a));
	}
	if (power_law_live(p) && !(*u_hi - *u_lo <= MOB_EXACT_TABLE_MAX_PIECES))
		return GSL_EUNIMPL;
	return GSL_SUCCESS;
}

/* The power law's ends (0 < a < 1).  Above u_hi Re Delta mu - re_inf ~
 * omega^(a-1): each tangential kernel there is K = w - w^2 + ..., w =
 * 2x/(i beta), and Re w = 2x Im(1/beta) = 2x k_s (omega/w0)^a sin(pi
 * a/2)/omega (viscous.h's inverse groups; viscosity and k_a/omega add to
 * Im and Re of 1/beta only a constant and omega^-1); the next terms,
 * Re w^2 ~ omega^(2a-2), omega^(a-2), omega^-2 (and bending's omega^-2),
 * are at least omega^(a-1) smaller.  If one term of relative size r
 * omega^-g, g >= 1 - a, is left, the local exponent at u_hi is off by
 * g r/(1 + r) and the tail matched there is off by at most r/(1 + r) of
 * itself: hi_rel is twice the measured offset over 1 - a (twice: the
 * terms left may be several), at most 1 (the tail stays below its value
 * at u_hi).  Below u_lo the approach to re_zero mixes powers and a log
 * (par's shear: |beta_t| ln(1/|beta_t|), its weight finite at x = 0,
 * omega^(1-a) ln omega; perp's bending omega^(1/3)), so the measured
 * p_lo drifts: lo_drift is its drift dp/d ln omega from u_lo to half a
 * decade up (mob_exact_table_set_lo_drift, which exact_inertia.c's
 * table of the inertial difference shares). */
static void power_law_ends(mob_exact_table *t, double a)
{
	double d = t->re_hi - t->re_inf, x;
	const double *last = piece_of(t, t->u_hi, &x);

	t->p_hi = a - 1;
	t->hi_rel = 0;
	if (d != 0) {	/* the measured exponent at u_hi */
		double p_end = 2 / M_LN10 * cheb_slope(t->nc, last, x) / d;

		t->hi_rel = fmin(1, 2 * fabs(p_end - t->p_hi) / (1 - a));
		if (!(t->hi_rel >= 0))
			t->hi_rel = 1;
	}
	mob_exact_table_set_lo_drift(t);
}

void mob_exact_table_set_lo_drift(mob_exact_table *t)
{
	double w0 = pow(10, t->u_lo), w1 = pow(10, t->u_lo + 0.5), p0, p1;

	p0 = mob_exact_table_slope(t, w0) / (mob_exact_table_re(t, w0) - t->re_zero);
	p1 = mob_exact_table_slope(t, w1) / (mob_exact_table_re(t, w1) - t->re_zero);
	t->lo_drift = isfinite(p1 - p0) ? fabs(p1 - p0) / (0.5 * M_LN10)
					: INFINITY;
}

/* The extrapolation's relative error below u_lo at L = ln(omega_lo/omega)
 * (the value's; *slope_rel the slope's): a drift dp of the local power
 * puts the law off by ~dp L^2/2 (its slope by dp L more); twice that (a
 * log's drift slows as omega falls, a crossover of two powers' may
 * not: observed up to 0.99 of dp L^2/2 at a = 0.9), at most 1. */
double mob_exact_table_below_rel(const mob_exact_table *t, double omega,
				 double *slope_rel)
{
	double L = M_LN10 * t->u_lo - log(omega), dp = t->lo_drift;

	*slope_rel = fmin(1, 2 * dp * L + dp * L * L);
	return fmin(1, dp * L * L);
}

double mob_exact_table_err(const mob_exact_table *t, double omega)
{
	double u = log10(omega), x;

	if (u > t->u_hi && t->hi_rel > 0)
		return t->err + t->hi_rel *
		       fabs(mob_exact_table_re(t, omega) - t->re_inf);
	if (u <= t->u_lo && t->lo_drift > 0)
		return t->err + mob_exact_table_below_rel(t, omega, &x) *
		       fabs(mob_exact_table_re(t, omega) - t->re_zero);
	return t->err;
}

/* The same for the slope: on the tail above, p_hi times the value's
 * error plus the slope's own offset (hi_rel of it again). */
static double table_slope_err(const mob_exact_table *t, double omega)
{
	double u = log10(omega), s;

	if (u > t->u_hi && t->hi_rel > 0)
		return t->slope_err + 2 * t->hi_rel *
		       fabs(mob_exact_table_slope(t, omega));
	if (u <= t->u_lo && t->lo_drift > 0) {
		mob_exact_table_below_rel(t, omega, &s);
		return t->slope_err + s * fabs(mob_exact_table_slope(t, omega));
	}
	return t->slope_err;
}

int mob_exact_table_build_part(const mob_params *p, mob_dir dir,
			       const char *part, mob_exact_table *t)
{
	struct steady_ctx s;
	double h = p->z0 / p->R, e;
	int status;

	t->coef = t->piece_err = NULL;
	status = mob_exact_table_span(p, &t->u_lo, &t->u_hi);
	if (status)
		return status;
	t->npieces = (int)(t->u_hi - t->u_lo);
	t->nc = NC;
	s.p = p;
	s.part = part;
	status = mob_exact_ctx_init(&s.c, dir, h);
	if (status)
		return status;
	status = re_delta(p, part, &s.c, 0, &t->re_zero, &e);
	if (!status)
		status = mob_exact_table_fill(t, steady_value, &s);
	if (!status)
		status = re_delta(p, part, &s.c, pow(10, t->u_hi), &t->re_hi, &e);
	if (!status)
		status = re_high_frequency(p, part, &s.c, &t->re_inf);
	if (!status && power_law_live(p))
		power_law_ends(t, p->ksexp);
	mob_exact_ctx_free(&s.c);
	if (status)
		mob_exact_table_free(t);
	return status;
}

void mob_exact_table_free(mob_exact_table *t)
{
	free(t->coef);
	free(t->piece_err);
	t->coef = NULL;
	t->piece_err = NULL;
}

static int table_mobility(double omega, void *ctx, double complex *m,
			  double *err)
{
	const mob_exact_table *t = ctx;

	*m = 1 + mob_exact_table_re(t, omega);
	*err = mob_exact_table_err(t, omega);
	return GSL_SUCCESS;
}

int mob_exact_table_msd_e(const mob_exact_table *t, double time, double tol,
			  double alpha_tol, mob_result *ratio,
			  mob_result *alpha)
{
	return mob_fdt_msd_tols_e(table_mobility, (void *)t, time, tol,
				  alpha_tol, ratio, alpha);
}

/* The FDT callback of the VACF: G = d Re m/d ln omega, with its err. */
static int table_slope(double omega, void *ctx, double complex *m,
		       double *err)
{
	const mob_exact_table *t = ctx;

	*m = mob_exact_table_slope(t, omega);
	*err = table_slope_err(t, omega);
	return GSL_SUCCESS;
}

/* phi(t)/D0 = -(1/t) (2/pi) int_0^inf G sin(omega t)/omega domega, the
 * rate integral of fdt.h with G in place of Re m (vacf_unsteady.c derives
 * it); plain route (no_jump 0): the steady membrane's Re Delta mu ~
 * omega^-2, its VACF jumps at 0. */
int mob_exact_table_vacf_e(const mob_exact_table *t, double time, double tol,
			   mob_result *phi)
{
	return mob_fdt_vacf_of_slope_e(table_slope, (void *)t, time, tol, 0,
				       phi);
}
