/* test_fdt.c - the FDT route to the MSD against closed forms evaluated
 * in Arb, for mobilities whose time-domain kernel k(s) is known:
 * m(omega) = int_0^inf k(s) e^{-i omega s} ds gives
 *   ratio = (1/t) int_0^t (t - s) k(s) ds,  t ratio' = (1/t) int_0^t s k ds.
 * Kernels: Debye a e^{-s/tau}/tau; 1/(1 + sqrt(i omega tau)) <- (1/tau)
 * [1/sqrt(pi x) - e^x erfc(sqrt x)], x = s/tau; and the bulk inertial
 * exp(-sqrt(i omega tau_f)) <- the Levy density sqrt(tau_f/(4 pi s^3))
 * e^{-tau_f/(4 s)}.  One bulk value is also checked by acb_calc_integrate
 * of the frequency integral itself, so the closed forms are not trusted
 * blindly. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include <acb.h>
#include <arb_hypgeom.h>
#include <acb_calc.h>
#include "fdt.h"
#include "unsteady.h"
#include "tol.h"
#include "check_run.h"

#define PREC 256
#define TOL_REQ 1e-8	/* the accuracy the shell asks for */

/* ---- mobilities ---- */

static int mob_one(double w, void *ctx, double complex *m, double *err)
{
	(void)w;
	(void)ctx;
	*m = 1;
	*err = 0;
	return GSL_SUCCESS;
}

/* 1 - sum a_i/(1 + i omega tau_i) */
struct debye {
	int n;
	double a[2], tau[2];
};

static int mob_debye(double w, void *ctx, double complex *m, double *err)
{
	const struct debye *d = ctx;
	int i;

	*m = 1;
	for (i = 0; i < d->n; i++)
		*m -= d->a[i] / (1 + I * w * d->tau[i]);
	*err = 4 * TOL_EPS;
	return GSL_SUCCESS;
}

/* -sum a_i/(1 + i omega tau_i): a correction alone (no 1), with the
 * rounding of its real part (each term's real part a few eps relative) */
static int mob_debye_corr(double w, void *ctx, double complex *m,
			  double *err)
{
	const struct debye *d = ctx;
	double sum_abs = 0;
	int i;

	*m = 0;
	for (i = 0; i < d->n; i++) {
		double complex term = d->a[i] / (1 + I * w * d->tau[i]);

		*m -= term;
		sum_abs += fabs(creal(term));
	}
	*err = 8 * TOL_EPS * sum_abs;
	return GSL_SUCCESS;
}

/* 1 - a/(1 + sqrt(i omega tau)) */
struct power {
	double a, tau;
};

static int mob_power(double w, void *ctx, double complex *m, double *err)
{
	const struct power *p = ctx;

	*m = 1 - p->a / (1 + csqrt(I * w * p->tau));
	*err = 4 * TOL_EPS;
	return GSL_SUCCESS;
}

/* bulk with fluid inertia: exp(-x e^{i pi/4}) = exp(-sqrt(i omega tau_f)),
 * x = sqrt(omega tau_f) (the e^{+i omega t} convention of unsteady.h) */
static int mob_bulk(double w, void *ctx, double complex *m, double *err)
{
	double x = sqrt(w * *(double *)ctx);

	*m = cexp(-x * cexp(I * M_PI / 4));
	*err = 4 * TOL_EPS * (1 + x) * cabs(*m);
	return GSL_SUCCESS;
}

/* m = 1 + eps sin(ln omega), reporting err = eps: a callback error */
static int mob_noisy(double w, void *ctx, double complex *m, double *err)
{
	double eps = *(double *)ctx;

	*m = 1 + eps * sin(log(w));
	*err = eps;
	return GSL_SUCCESS;
}

/* fails above omega = *ctx */
static int mob_fail(double w, void *ctx, double complex *m, double *err)
{
	*m = 1;
	*err = 0;
	return w > *(double *)ctx ? GSL_EFAILED : GSL_SUCCESS;
}

static int mob_nan(double w, void *ctx, double complex *m, double *err)
{
	(void)ctx;
	*m = w > 1e6 ? NAN : 1;
	*err = 0;
	return GSL_SUCCESS;
}

/* ---- references in Arb ---- */

static double arb_d(const arb_t x)
{
	return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

/* Debye term: ratio -= a g(x), t ratio' -= a h(x), with
 * g = 1 - (1 - e^{-x})/x and h = (1 - e^{-x})/x - e^{-x}. */
static void debye_ref_add(double a_d, double x_d, arb_t ratio, arb_t tdr)
{
	arb_t x, a, e, q, y;

	arb_init(x); arb_init(a); arb_init(e); arb_init(q); arb_init(y);
	arb_set_d(x, x_d);
	arb_set_d(a, a_d);
	arb_neg(e, x);
	arb_exp(e, e, PREC);
	arb_sub_si(q, e, 1, PREC);
	arb_neg(q, q);
	arb_div(q, q, x, PREC);
	arb_sub_si(y, q, 1, PREC);		/* -g */
	arb_addmul(ratio, a, y, PREC);
	arb_sub(y, q, e, PREC);			/* h */
	arb_submul(tdr, a, y, PREC);
	arb_clear(x); arb_clear(a); arb_clear(e); arb_clear(q); arb_clear(y);
}

/* The same with x = t/tau formed in Arb (exact for the doubles t, tau). */
static void debye_ref_add_t(double a_d, double t_d, double tau_d, arb_t ratio,
			    arb_t tdr)
{
	arb_t x, a, e, q, y;

	arb_init(x); arb_init(a); arb_init(e); arb_init(q); arb_init(y);
	arb_set_d(x, t_d);
	arb_set_d(y, tau_d);
	arb_div(x, x, y, PREC);
	arb_set_d(a, a_d);
	arb_neg(e, x);
	arb_exp(e, e, PREC);
	arb_sub_si(q, e, 1, PREC);
	arb_neg(q, q);
	arb_div(q, q, x, PREC);
	arb_sub_si(y, q, 1, PREC);		/* -g */
	arb_addmul(ratio, a, y, PREC);
	arb_sub(y, q, e, PREC);			/* h */
	arb_submul(tdr, a, y, PREC);
	arb_clear(x); arb_clear(a); arb_clear(e); arb_clear(q); arb_clear(y);
}

/* 1/(1 + sqrt(i omega tau)): with X = e^x erfc(sqrt x),
 * int_0^t k = 1 - X and int_0^t (t - s) k = tau (x + 1 - 2 sqrt(x/pi) - X),
 * so ratio -= a G, t ratio' -= a (1 - X - G),
 * G = (x + 1 - 2 sqrt(x/pi) - X)/x. */
static void power_ref_add(double a_d, double x_d, arb_t ratio, arb_t tdr)
{
	arb_t x, a, big_x, g, y;

	arb_init(x); arb_init(a); arb_init(big_x); arb_init(g); arb_init(y);
	arb_set_d(x, x_d);
	arb_set_d(a, a_d);
	arb_sqrt(y, x, PREC);
	arb_hypgeom_erfc(big_x, y, PREC);
	arb_exp(y, x, PREC);
	arb_mul(big_x, big_x, y, PREC);
	arb_const_pi(y, PREC);
	arb_div(y, x, y, PREC);
	arb_sqrt(y, y, PREC);
	arb_mul_2exp_si(y, y, 1);		/* 2 sqrt(x/pi) */
	arb_add_si(g, x, 1, PREC);
	arb_sub(g, g, y, PREC);
	arb_sub(g, g, big_x, PREC);
	arb_div(g, g, x, PREC);			/* G */
	arb_submul(ratio, a, g, PREC);
	arb_sub_si(y, big_x, 1, PREC);
	arb_add(y, y, g, PREC);			/* -(1 - X - G) */
	arb_addmul(tdr, a, y, PREC);
	arb_clear(x); arb_clear(a); arb_clear(big_x); arb_clear(g);
	arb_clear(y);
}

/* Bulk with inertia, y = sqrt(tau_f/(4 t)): int_0^t k = erfc y and
 * ratio = (1 + 2y^2) erfc y - 2y e^{-y^2}/sqrt(pi),
 * t ratio' = erfc y - ratio. */
static void bulk_ref(double x_d, arb_t ratio, arb_t tdr)
{
	arb_t y, ec, q;

	arb_init(y); arb_init(ec); arb_init(q);
	arb_set_d(y, x_d);
	arb_mul_2exp_si(y, y, 2);
	arb_rsqrt(y, y, PREC);
	arb_hypgeom_erfc(ec, y, PREC);
	arb_sqr(q, y, PREC);
	arb_mul_2exp_si(q, q, 1);
	arb_add_si(q, q, 1, PREC);
	arb_mul(ratio, q, ec, PREC);
	arb_sqr(q, y, PREC);
	arb_neg(q, q);
	arb_exp(q, q, PREC);
	arb_mul(q, q, y, PREC);
	arb_mul_2exp_si(q, q, 1);
	arb_const_sqrt_pi(tdr, PREC);
	arb_div(q, q, tdr, PREC);
	arb_sub(ratio, ratio, q, PREC);
	arb_sub(tdr, ec, ratio, PREC);
	arb_clear(y); arb_clear(ec); arb_clear(q);
}

/* alpha = 1 + t ratio'/ratio */
static void ref_out(const arb_t ratio, const arb_t tdr, double *r, double *al)
{
	arb_t q;

	arb_init(q);
	arb_div(q, tdr, ratio, PREC);
	arb_add_si(q, q, 1, PREC);
	*r = arb_d(ratio);
	*al = arb_d(q);
	arb_clear(q);
}

/* ---- comparisons ---- */

static int failures;

/* ratio to rel_r, alpha to abs_a, both errors honest */
static void compare(const char *what, double x, int status,
		    const mob_result *r, const mob_result *al, double want_r,
		    double want_a, double rel_r, double abs_a)
{
	char buf[160];
	int ok = 1;

	snprintf(buf, sizeof buf, "%s ratio t/tau=%g", what, x);
	ok &= tol_check(buf, r->val, want_r, r->err, rel_r, 0);
	ok &= tol_err_honest(buf, r->val, want_r, r->err);
	snprintf(buf, sizeof buf, "%s alpha t/tau=%g", what, x);
	ok &= tol_check(buf, al->val, want_a, al->err, 0, abs_a);
	ok &= tol_err_honest(buf, al->val, want_a, al->err);
	if (status != GSL_SUCCESS) {
		fprintf(stderr, "FAIL %s t/tau=%g: status %d\n", what, x,
			status);
		ok = 0;
	}
	failures += !ok;
}

/* ---- tests ---- */

START_TEST(test_one)
{
	/* F = 1 is flat: every tail is the analytic one, so only the
	 * Gauss-Kronrod rounding remains (1e-12 leaves 4 digits of margin) */
	double t;
	mob_result r, al;
	int status;

	failures = 0;
	for (t = 1e-9; t <= 1e2; t *= 10) {
		status = mob_fdt_msd_e(mob_one, NULL, t, TOL_REQ, &r, &al);
		compare("m=1", t, status, &r, &al, 1, 1, 1e-12, 1e-12);
	}
	ck_assert_int_eq(failures, 0);
}
END_TEST

START_TEST(test_debye)
{
	/* one relaxation, a = 0.6, tau = 0.1 ms; 1e-8 is what the shell
	 * asks for, so the result must meet it */
	struct debye d = { 1, { 0.6, 0 }, { 1e-4, 0 } };
	double lx, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr;
	int status;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (lx = -6; lx <= 6.001; lx += 0.25) {
		double x = pow(10, lx);

		arb_one(ratio);
		arb_zero(tdr);
		debye_ref_add(d.a[0], x, ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_debye, &d, x * d.tau[0], TOL_REQ,
				       &r, &al);
		compare("debye", x, status, &r, &al, want_r, want_a, 1e-8,
			1e-8);
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_int_eq(failures, 0);
}
END_TEST

START_TEST(test_two_debye)
{
	/* tau 1e3 apart: two features, a plateau between; same 1e-8 */
	struct debye d = { 2, { 0.3, 0.45 }, { 1e-6, 1e-3 } };
	double lt, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr;
	int status, i;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (lt = -10; lt <= 2.001; lt += 0.25) {
		double t = pow(10, lt);

		arb_one(ratio);
		arb_zero(tdr);
		for (i = 0; i < d.n; i++)
			debye_ref_add(d.a[i], t / d.tau[i], ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_debye, &d, t, TOL_REQ, &r, &al);
		compare("two debye", t / d.tau[0], status, &r, &al, want_r,
			want_a, 1e-8, 1e-8);
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_int_eq(failures, 0);
}
END_TEST

START_TEST(test_power)
{
	/* 1 - a/(1 + sqrt(i omega tau)): a slow t^{-1/2} approach to 1 - a
	 * at long times and to 1 at short ones; same 1e-8 */
	struct power p = { 0.5, 1e-5 };
	double lx, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr;
	int status;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (lx = -6; lx <= 6.001; lx += 0.25) {
		double x = pow(10, lx);

		arb_one(ratio);
		arb_zero(tdr);
		power_ref_add(p.a, x, ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_power, &p, x * p.tau, TOL_REQ, &r,
				       &al);
		compare("power", x, status, &r, &al, want_r, want_a, 1e-8,
			1e-8);
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_int_eq(failures, 0);
}
END_TEST

/* bulk inertial time R^2 rho/eta of the paper's particle (100 nm, water) */
#define TAU_F 8.333333333333333e-9

START_TEST(test_bulk)
{
	/* where the MSD is not exponentially small (t >= 0.05 tau_f) the
	 * integrand cancels by < 1e3 and 1e-8 holds */
	static const double xs[] = { 0.05, 0.1, 0.3, 1, 3, 10, 100, 1e3 };
	double tau = TAU_F, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr;
	size_t i;
	int status;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (i = 0; i < sizeof xs / sizeof xs[0]; i++) {
		bulk_ref(xs[i], ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_bulk, &tau, xs[i] * tau, TOL_REQ,
				       &r, &al);
		compare("bulk", xs[i], status, &r, &al, want_r, want_a, 1e-8,
			1e-8);
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_int_eq(failures, 0);
}
END_TEST

START_TEST(test_bulk_limits)
{
	/* long times: ratio = 1 - 2 sqrt(tau_f/(pi t)) + O(tau_f/t), the
	 * next term 2y^2 is 4e-4 of the first at t = 1e6 tau_f (tol 1e-3) */
	double tau = TAU_F, x = 1e6, lead;
	mob_result r, al;
	arb_t ratio, tdr;
	int status;

	status = mob_fdt_msd_e(mob_bulk, &tau, x * tau, TOL_REQ, &r, &al);
	ck_assert_int_eq(status, GSL_SUCCESS);
	lead = 2 * sqrt(1 / (M_PI * x));
	ck_assert(tol_check("bulk 1 - ratio, t = 1e6 tau_f", 1 - r.val, lead,
			    r.err, 1e-3, 0));
	/* alpha - 1 = sqrt(tau_f/(pi t)) (1 + O(y)), O(y) ~ 1e-4 here */
	ck_assert(tol_check("bulk alpha - 1, t = 1e6 tau_f", al.val - 1,
			    sqrt(1 / (M_PI * x)), al.err, 1e-3, 0));

	/* short times: ratio = e^{-y^2}/(sqrt(pi) y^3) (1 - 3/y^2 + O(y^-4)),
	 * y^2 = tau_f/(4t): exponentially small, not ballistic (m -> 0 too
	 * fast for a finite mass), alpha = y^2 (1 + O(1/y^2)) grows without
	 * bound.  At t = 0.02 tau_f (y^2 = 12.5) the O(y^-4) term is ~10 %;
	 * accuracy there is absolute, tol times the size of the integrand */
	x = 0.02;
	status = mob_fdt_msd_e(mob_bulk, &tau, x * tau, TOL_REQ, &r, &al);
	ck_assert(status == GSL_SUCCESS || status == GSL_ETOL);
	arb_init(ratio); arb_init(tdr);
	bulk_ref(x, ratio, tdr);
	{
		double y2 = 0.25 / x, want_r, want_a;

		ref_out(ratio, tdr, &want_r, &want_a);
		lead = exp(-y2) / (sqrt(M_PI) * y2 * sqrt(y2));
		ck_assert(tol_err_honest("bulk ratio t=0.02 tau_f", r.val,
					 want_r, r.err));
		ck_assert(tol_err_honest("bulk alpha t=0.02 tau_f", al.val,
					 want_a, al.err));
		ck_assert(tol_check("bulk ratio vs asymptote", r.val,
				    lead * (1 - 3 / y2), r.err, 0.15, 0));
		ck_assert(tol_check("bulk alpha vs y^2", al.val, y2, al.err,
				    0.3, 0));
		/* and 1e-6 relative still reached */
		ck_assert(tol_check("bulk ratio t=0.02 tau_f", r.val, want_r,
				    r.err, 1e-6, 0));
	}
	/* t = 1e-3 tau_f: MSD/(2 D0 t) ~ 1e-110, below every rounding:
	 * the result must be ~0 within its honest error */
	x = 1e-3;
	status = mob_fdt_msd_e(mob_bulk, &tau, x * tau, TOL_REQ, &r, &al);
	ck_assert(status == GSL_SUCCESS || status == GSL_ETOL);
	bulk_ref(x, ratio, tdr);
	ck_assert(tol_err_honest("bulk ratio t=1e-3 tau_f", r.val,
				 arb_d(ratio), r.err));
	ck_assert(tol_check("bulk ratio t=1e-3 tau_f ~ 0", r.val, 0, r.err,
			    0, 1e-12));
	arb_clear(ratio); arb_clear(tdr);
}
END_TEST

/* bulk with inertia plus two Debye terms: the shape of model=unsteady */
struct bulk_debye {
	double tau_f;
	struct debye d;
};

static int mob_bulk_debye(double w, void *ctx, double complex *m, double *err)
{
	struct bulk_debye *b = ctx;
	double complex mb, md;
	double eb, ed;

	mob_bulk(w, &b->tau_f, &mb, &eb);
	mob_debye(w, &b->d, &md, &ed);
	*m = mb + (md - 1);
	*err = eb + ed;
	return GSL_SUCCESS;
}

START_TEST(test_bulk_debye)
{
	/* the paper's scales: tau_f ~ 8 ns, membrane times 1 us and 0.1 ms,
	 * t over the shell's 1e-9..1e2 s; Re m oscillates under a decaying
	 * envelope past omega ~ 1/tau_f (bounding the tail needs the dense
	 * panel nodes, not only the half-decade samples); 1e-8 as above */
	struct bulk_debye b = { TAU_F, { 2, { 0.2, 0.3 }, { 1e-6, 1e-4 } } };
	double lt, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr, r2, t2;
	int status, i;

	arb_init(ratio); arb_init(tdr); arb_init(r2); arb_init(t2);
	failures = 0;
	for (lt = -9; lt <= 2.001; lt += 0.125) {
		double t = pow(10, lt);

		bulk_ref(t / b.tau_f, ratio, tdr);
		arb_zero(r2);
		arb_zero(t2);
		for (i = 0; i < b.d.n; i++)
			debye_ref_add(b.d.a[i], t / b.d.tau[i], r2, t2);
		arb_add(ratio, ratio, r2, PREC);
		arb_add(tdr, tdr, t2, PREC);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_bulk_debye, &b, t, TOL_REQ, &r, &al);
		compare("bulk+debye", t / b.tau_f, status, &r, &al, want_r,
			want_a, 1e-8, 1e-8);
	}
	arb_clear(ratio); arb_clear(tdr); arb_clear(r2); arb_clear(t2);
	ck_assert_int_eq(failures, 0);
}
END_TEST

/* (2x/pi) e^{-v/sqrt2} cos(v/sqrt2) v sinc^2(x v^2/2)   (kind 0, C) or
 * (2x/pi) e^{-v/sqrt2} cos(v/sqrt2) v sinc(x v^2)       (kind 1, S):
 * the frequency integrals for the bulk in v = sqrt(omega tau_f), entire. */
struct bulk_arb {
	double x;
	int kind;
};

static int bulk_integrand(acb_ptr res, const acb_t v, void *param,
			  slong order, slong prec)
{
	const struct bulk_arb *b = param;
	acb_t w, q;
	arb_t c;

	(void)order;	/* entire: no holomorphy check needed */
	acb_init(w); acb_init(q); arb_init(c);
	arb_set_ui(c, 2);
	arb_rsqrt(c, c, prec);
	acb_mul_arb(w, v, c, prec);		/* v/sqrt2 */
	acb_cos(q, w, prec);
	acb_neg(w, w);
	acb_exp(w, w, prec);
	acb_mul(q, q, w, prec);
	acb_mul(q, q, v, prec);
	acb_sqr(w, v, prec);
	arb_set_d(c, b->x);
	acb_mul_arb(w, w, c, prec);		/* x v^2 */
	if (b->kind == 0) {
		acb_mul_2exp_si(w, w, -1);
		acb_sinc(w, w, prec);
		acb_sqr(w, w, prec);
	} else {
		acb_sinc(w, w, prec);
	}
	acb_mul(res, q, w, prec);
	arb_const_pi(c, prec);
	acb_div_arb(res, res, c, prec);
	arb_set_d(c, 2 * b->x);
	acb_mul_arb(res, res, c, prec);
	acb_clear(w); acb_clear(q); arb_clear(c);
	return 0;
}

/* the integral over [0, N] plus a ball for |integrand| <= (2x/pi) v
 * e^{-v/sqrt2} beyond: int_N^inf = (2x/pi) e^{-N/sqrt2} (sqrt2 N + 2) */
static void bulk_arb_integral(double x, int kind, arb_t out)
{
	struct bulk_arb b = { x, kind };
	acb_calc_integrate_opt_t opt;
	acb_t res, lo, hi;
	mag_t tol;
	double n = 100;
	slong prec = 64;

	acb_calc_integrate_opt_init(opt);
	acb_init(res); acb_init(lo); acb_init(hi);
	mag_init(tol);
	mag_set_ui_2exp_si(tol, 1, -70);
	acb_set_d(hi, n);
	acb_calc_integrate(res, bulk_integrand, &b, lo, hi, prec, tol, opt,
			   prec);
	arb_set(out, acb_realref(res));
	arb_add_error_2exp_si(out, -60);	/* > tail 2x e^{-70.7} 143/pi */
	acb_clear(res); acb_clear(lo); acb_clear(hi);
	mag_clear(tol);
}

START_TEST(test_bulk_integral)
{
	/* the closed form against Arb's quadrature of the frequency integrals
	 * themselves, and the FDT result against both */
	double tau = TAU_F, x = 1, want_r, want_a, want_r2, want_a2;
	arb_t c, s, q, ratio, tdr;
	mob_result r, al;
	int status;

	arb_init(c); arb_init(s); arb_init(q); arb_init(ratio); arb_init(tdr);
	bulk_arb_integral(x, 0, c);
	bulk_arb_integral(x, 1, s);
	ck_assert(arb_rel_accuracy_bits(c) > 45);
	ck_assert(arb_rel_accuracy_bits(s) > 45);
	arb_div(q, s, c, 64);
	arb_mul_2exp_si(q, q, 1);	/* alpha = S/C = 2 (kind 1)/(kind 0) */
	want_r = arb_d(c);
	want_a = arb_d(q);
	bulk_ref(x, ratio, tdr);
	ref_out(ratio, tdr, &want_r2, &want_a2);
	/* the two references agree to their precision (2^-45 ~ 3e-14) */
	ck_assert(tol_check("bulk closed form vs Arb integral", want_r2,
			    want_r, 0, 1e-13, 0));
	ck_assert(tol_check("bulk alpha closed form vs Arb", want_a2, want_a,
			    0, 1e-13, 0));
	status = mob_fdt_msd_e(mob_bulk, &tau, x * tau, TOL_REQ, &r, &al);
	ck_assert_int_eq(status, GSL_SUCCESS);
	ck_assert(tol_check("bulk ratio vs Arb integral", r.val, want_r, r.err,
			    1e-8, 0));
	ck_assert(tol_check("bulk alpha vs Arb integral", al.val, want_a,
			    al.err, 0, 1e-8));
	arb_clear(c); arb_clear(s); arb_clear(q); arb_clear(ratio);
	arb_clear(tdr);
}
END_TEST

START_TEST(test_tight)
{
	/* at tol = 1e-12 a SUCCESS must mean what it says: within 1e-12
	 * relative on ratio (and absolute on alpha, ~1), and honest */
	struct debye d = { 1, { 0.6, 0 }, { 1e-4, 0 } };
	struct power p = { 0.5, 1e-5 };
	double lx, want_r, want_a;
	mob_result r, al;
	arb_t ratio, tdr;
	int status;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (lx = -6; lx <= 6.001; lx += 1.5) {
		double x = pow(10, lx);

		status = mob_fdt_msd_e(mob_one, NULL, x, 1e-12, &r, &al);
		compare("m=1 tight", x, status, &r, &al, 1, 1, 1e-12, 1e-12);
		arb_one(ratio);
		arb_zero(tdr);
		debye_ref_add(d.a[0], x, ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_debye, &d, x * d.tau[0], 1e-12, &r,
				       &al);
		compare("debye tight", x, status, &r, &al, want_r, want_a,
			1e-12, 1e-12);
		arb_one(ratio);
		arb_zero(tdr);
		power_ref_add(p.a, x, ratio, tdr);
		ref_out(ratio, tdr, &want_r, &want_a);
		status = mob_fdt_msd_e(mob_power, &p, x * p.tau, 1e-12, &r,
				       &al);
		compare("power tight", x, status, &r, &al, want_r, want_a,
			1e-12, 1e-12);
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_int_eq(failures, 0);
	/* below the 2e-13 the integrators can work to, the status says so
	 * (the value is still the best there is: rounding level, 1e-12) */
	status = mob_fdt_msd_e(mob_one, NULL, 1, 1e-15, &r, &al);
	ck_assert_int_eq(status, GSL_ETOL);
	ck_assert(r.err > 1e-15);
	ck_assert(tol_check("m=1 at tol 1e-15", r.val, 1, r.err, 1e-12, 0));
}
END_TEST

START_TEST(test_alpha_optional)
{
	/* alpha = NULL skips S; the ratio is the same computation */
	struct debye d = { 1, { 0.6, 0 }, { 1e-4, 0 } };
	mob_result r1, r2, al;

	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 3e-4, TOL_REQ, &r1, &al),
			 GSL_SUCCESS);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 3e-4, TOL_REQ, &r2, NULL),
			 GSL_SUCCESS);
	ck_assert(r1.val == r2.val && r1.err == r2.err);
}
END_TEST

START_TEST(test_callback_error)
{
	/* a callback error of 1e-6 on Re m must reach err: the true answer
	 * for m = 1 + eps sin(ln omega) is not 1, and err must cover it */
	double eps = 1e-6, t;
	mob_result r, al;
	int status;

	for (t = 1e-6; t <= 1e2; t *= 100) {
		status = mob_fdt_msd_e(mob_noisy, &eps, t, TOL_REQ, &r, &al);
		ck_assert(status == GSL_SUCCESS || status == GSL_ETOL);
		ck_assert(r.err >= eps);
		ck_assert(tol_err_honest("noisy ratio", r.val, 1, r.err + eps));
		ck_assert(fabs(r.val - 1) <= 2 * eps);
	}
}
END_TEST

START_TEST(test_domain)
{
	struct debye d = { 1, { 0.6, 0 }, { 1e-4, 0 } };
	mob_result r, al;
	double lim = 1e3;

	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 0, TOL_REQ, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, -1, TOL_REQ, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, NAN, TOL_REQ, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, INFINITY, TOL_REQ, &r,
				       &al), GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 1, 0, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 1, NAN, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(NULL, &d, 1, TOL_REQ, &r, &al),
			 GSL_EDOM);
	ck_assert_int_eq(mob_fdt_msd_e(mob_debye, &d, 1, TOL_REQ, NULL, &al),
			 GSL_EDOM);
	/* the callback's own failure comes back unchanged; NaN is ERANGE */
	ck_assert_int_eq(mob_fdt_msd_e(mob_fail, &lim, 1, TOL_REQ, &r, &al),
			 GSL_EFAILED);
	ck_assert_int_eq(mob_fdt_msd_e(mob_fail, &lim, 1, TOL_REQ, &r, NULL),
			 GSL_EFAILED);
	ck_assert_int_eq(mob_fdt_msd_e(mob_nan, NULL, 1, TOL_REQ, &r, &al),
			 GSL_ERANGE);
}
END_TEST

/* The bulk inertial MSD in closed form (mob_unsteady_bulk_msd_e, which
 * model=unsteady now uses instead of the FDT integral) against the Arb
 * closed form: 1e-12 relative from t = 0.01 tau_f (ratio ~1e-11; Arb's
 * 256 bits still hold 50 digits through its cancellation) to 1e6 tau_f;
 * errors honest; below, the asymptote e^{-y^2}/(sqrt(pi) y^3) (1 - 3/y^2
 * + 11.25/y^4 - 52.5/y^6 ...) within 100/y^6 relative, and exactly 0 once
 * e^{-y^2} underflows (never NaN). */
START_TEST(test_bulk_closed_form)
{
	static const double xs[] = { 0.01, 0.02, 0.05, 0.1, 0.3, 1, 3, 10,
				     100, 1e3, 1e6 };
	static const double small[] = { 1e-3, 4e-4 };
	arb_t ratio, tdr;
	mob_result r, q, al;
	size_t i;
	int ok = 1;

	arb_init(ratio); arb_init(tdr);
	for (i = 0; i < sizeof xs / sizeof xs[0]; i++) {
		double want_r, want_q;
		char buf[80];

		bulk_ref(xs[i], ratio, tdr);
		arb_add(tdr, tdr, ratio, PREC);
		want_r = arb_d(ratio);
		want_q = arb_d(tdr);
		ok &= mob_unsteady_bulk_msd_e(xs[i], &r, &q, &al) == GSL_SUCCESS;
		snprintf(buf, sizeof buf, "bulk closed ratio t/tau=%g", xs[i]);
		ok &= tol_check(buf, r.val, want_r, r.err, 1e-12, 0);
		ok &= tol_err_honest(buf, r.val, want_r, r.err);
		snprintf(buf, sizeof buf, "bulk closed rate t/tau=%g", xs[i]);
		ok &= tol_check(buf, q.val, want_q, q.err, 1e-12, 0);
		ok &= tol_err_honest(buf, q.val, want_q, q.err);
	}
	arb_clear(ratio); arb_clear(tdr);
	for (i = 0; i < sizeof small / sizeof small[0]; i++) {
		double y2 = 0.25 / small[i];
		double lead = exp(-y2) / (sqrt(M_PI) * y2 * sqrt(y2));

		mob_unsteady_bulk_msd_e(small[i], &r, &q, &al);
		ok &= tol_check("bulk closed ratio, asymptote", r.val,
				lead * (1 - 3 / y2 + 11.25 / (y2 * y2)), r.err,
				100 / (y2 * y2 * y2), 0);
		ok &= tol_check("bulk closed alpha ~ 1 + y^2", q.val / r.val,
				1 + y2, 0, 3 / y2, 0);
	}
	ok &= mob_unsteady_bulk_msd_e(1e-6, &r, &q, &al) == GSL_SUCCESS;
	ok &= r.val == 0 && q.val == 0 && r.err >= 0 && q.err >= 0;
	ok &= tol_check("bulk closed alpha, underflowed", al.val, 1 + 0.25e6,
			0, 1e-5, 0);
	ok &= mob_unsteady_bulk_msd_e(INFINITY, &r, &q, &al) == GSL_SUCCESS &&
	      r.val == 1 && q.val == 1;
	ok &= mob_unsteady_bulk_msd_e(0, &r, &q, &al) == GSL_EDOM;
	ok &= mob_unsteady_bulk_msd_e(NAN, &r, &q, &al) == GSL_EDOM;
	ck_assert_msg(ok, "bulk MSD closed form");
}
END_TEST

/* mob_fdt_msd_rate_e (no_jump) on a correction whose VACF has no jump at 0:
 * -a1/(1 + i w tau1) - a2/(1 + i w tau2) with a1/tau1 + a2/tau2 = 0 (the
 * kernel a1 e^{-s/tau1}/tau1 + a2 e^{-s/tau2}/tau2 vanishes at s = 0; tau
 * binary so that the sum rule holds exactly in doubles too), so
 * ratio ~ t^2 at short times under an integrand ~ t^0: at t = 1e-9 tau1
 * the plain route (mob_fdt_msd_e) cancels by 1e9 and misses 1e-8; the
 * sum-rule route must reach 1e-8 relative (ratio and rate = ratio + t
 * ratio') from 1e-9 to 1e3 tau1, errors honest, reference in Arb. */
START_TEST(test_no_jump)
{
	struct debye d = { 2, { 1, -3 }, { 0x1p-20, 3 * 0x1p-20 } };
	double lt, want_r, want_q;
	mob_result r, q, plain, al;
	arb_t ratio, tdr;
	int status, i, plain_failed = 0;

	arb_init(ratio); arb_init(tdr);
	failures = 0;
	for (lt = -9; lt <= 3.001; lt += 0.5) {
		double t = pow(10, lt) * d.tau[0];
		char buf[96];
		int ok = 1;

		arb_zero(ratio);
		arb_zero(tdr);
		for (i = 0; i < d.n; i++)
			debye_ref_add_t(d.a[i], t, d.tau[i], ratio, tdr);
		arb_add(tdr, tdr, ratio, PREC);		/* rate */
		want_r = arb_d(ratio);
		want_q = arb_d(tdr);
		status = mob_fdt_msd_rate_e(mob_debye_corr, &d, t, TOL_REQ, 1,
					    &r, &q);
		snprintf(buf, sizeof buf, "no-jump ratio t/tau=%g", t / d.tau[0]);
		ok &= tol_check(buf, r.val, want_r, r.err, TOL_REQ, 0);
		ok &= tol_err_honest(buf, r.val, want_r, r.err);
		snprintf(buf, sizeof buf, "no-jump rate t/tau=%g", t / d.tau[0]);
		ok &= tol_check(buf, q.val, want_q, q.err, TOL_REQ, 0);
		ok &= tol_err_honest(buf, q.val, want_q, q.err);
		if (status != GSL_SUCCESS) {
			fprintf(stderr, "FAIL no-jump t/tau=%g: status %d\n",
				t / d.tau[0], status);
			ok = 0;
		}
		failures += !ok;
		if (lt <= -8.999) {
			status = mob_fdt_msd_e(mob_debye_corr, &d, t, TOL_REQ,
					       &plain, &al);
			plain_failed = status == GSL_ETOL &&
				       plain.err > 1e-6 * fabs(want_r);
		}
	}
	arb_clear(ratio); arb_clear(tdr);
	ck_assert_msg(plain_failed, "the plain route should cancel at 1e-9 tau");
	ck_assert_int_eq(failures, 0);
	ck_assert_int_eq(mob_fdt_msd_rate_e(mob_debye_corr, &d, 1, 1e-8, 1,
					    &r, NULL), GSL_EDOM);
}
END_TEST

static Suite *fdt_suite(void)
{
	Suite *s = suite_create("fdt");
	TCase *tc = tcase_create("msd");

	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, test_one);
	tcase_add_test(tc, test_debye);
	tcase_add_test(tc, test_two_debye);
	tcase_add_test(tc, test_power);
	tcase_add_test(tc, test_bulk);
	tcase_add_test(tc, test_no_jump);
	tcase_add_test(tc, test_bulk_closed_form);
	tcase_add_test(tc, test_bulk_limits);
	tcase_add_test(tc, test_bulk_integral);
	tcase_add_test(tc, test_bulk_debye);
	tcase_add_test(tc, test_tight);
	tcase_add_test(tc, test_alpha_optional);
	tcase_add_test(tc, test_callback_error);
	tcase_add_test(tc, test_domain);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	int status = mob_check_run(fdt_suite());

	flint_cleanup();
	return status;
}
