/* test_timedomain.c - the time-domain corrections (timedomain.c, quad.c)
 * against Arb (ref_timedomain.c), the paper's closed forms, its fits, and
 * the exact limits. */
#include <check.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "quad.h"
#include "reference.h"
#include "timedomain.h"
#include "tol.h"

/* Targets of timedomain.h: Delta relative 1e-10, t Delta' absolute 1e-12. */
#define TOL_DELTA 1e-10
#define TOL_TDP 1e-12
/* The VACF is held to the same relative accuracy as Delta. */
#define TOL_VACF 1e-10

#define N_GRID 97  /* t/T = 10^{-12 + k/4}: hits the regime switch 1e-4 */

static double grid(int k)
{
	return pow(10, -12 + 24.0 * k / (N_GRID - 1));
}

/* Largest relative errors seen, reported at the end. */
static double max_rel_delta, max_abs_tdp, max_rel_vacf;

typedef int (*td_fn)(double t, const double *T, mob_td *r);
typedef int (*td_ref)(double t, const double *T, double *d, double *p);
typedef int (*vacf_fn)(double t, const double *T, mob_result *r);
typedef int (*vacf_ref)(double t, const double *T, double *v);

static int f_par_shear(double t, const double *T, mob_td *r)
{
	return mob_td_par_shear_e(t, T[0], T[1], r);
}
static int f_par_bend(double t, const double *T, mob_td *r)
{
	return mob_td_par_bending_e(t, T[0], r);
}
static int f_perp_shear(double t, const double *T, mob_td *r)
{
	return mob_td_perp_shear_e(t, T[0], r);
}
static int f_perp_bend(double t, const double *T, mob_td *r)
{
	return mob_td_perp_bending_e(t, T[0], r);
}
static int r_par_shear(double t, const double *T, double *d, double *p)
{
	return mob_ref_td_par_shear(t, T[0], T[1], d, p);
}
static int r_par_bend(double t, const double *T, double *d, double *p)
{
	return mob_ref_td_par_bending(t, T[0], d, p);
}
static int r_perp_shear(double t, const double *T, double *d, double *p)
{
	return mob_ref_td_perp_shear(t, T[0], d, p);
}
static int r_perp_bend(double t, const double *T, double *d, double *p)
{
	return mob_ref_td_perp_bending(t, T[0], d, p);
}
static int v_par_shear(double t, const double *T, mob_result *r)
{
	return mob_vacf_par_shear_e(t, T[0], T[1], r);
}
static int v_par_bend(double t, const double *T, mob_result *r)
{
	return mob_vacf_par_bending_e(t, T[0], r);
}
static int v_perp_shear(double t, const double *T, mob_result *r)
{
	return mob_vacf_perp_shear_e(t, T[0], r);
}
static int v_perp_bend(double t, const double *T, mob_result *r)
{
	return mob_vacf_perp_bending_e(t, T[0], r);
}
static int rv_par_shear(double t, const double *T, double *v)
{
	return mob_ref_vacf_par_shear(t, T[0], T[1], v);
}
static int rv_par_bend(double t, const double *T, double *v)
{
	return mob_ref_vacf_par_bending(t, T[0], v);
}
static int rv_perp_shear(double t, const double *T, double *v)
{
	return mob_ref_vacf_perp_shear(t, T[0], v);
}
static int rv_perp_bend(double t, const double *T, double *v)
{
	return mob_ref_vacf_perp_bending(t, T[0], v);
}

typedef struct part {
	const char *name;
	td_fn f;
	td_ref ref;
	vacf_fn vf;
	vacf_ref vref;
	double T[2];  /* the time scales; t = (t/T) T[0] */
} part;

/* par shear for C = 0, 1, 100 (T_l/T_s = B = 2/(1+C)). */
static const part parts[] = {
	{ "par shear C=0", f_par_shear, r_par_shear, v_par_shear, rv_par_shear, { 1, 2 } },
	{ "par shear C=1", f_par_shear, r_par_shear, v_par_shear, rv_par_shear, { 1, 1 } },
	{ "par shear C=100", f_par_shear, r_par_shear, v_par_shear, rv_par_shear, { 1, 2.0 / 101 } },
	{ "par bending", f_par_bend, r_par_bend, v_par_bend, rv_par_bend, { 1, 0 } },
	{ "perp shear", f_perp_shear, r_perp_shear, v_perp_shear, rv_perp_shear, { 1, 0 } },
	{ "perp bending", f_perp_bend, r_perp_bend, v_perp_bend, rv_perp_bend, { 1, 0 } },
};
#define N_PARTS ((int)(sizeof parts / sizeof parts[0]))

static int check_td_point(const part *p, double t)
{
	char what[128];
	double d, dp;
	mob_td r;
	int ok = 1;

	if (p->f(t, p->T, &r) != GSL_SUCCESS || p->ref(t, p->T, &d, &dp) != GSL_SUCCESS) {
		fprintf(stderr, "FAIL %s t=%g: status\n", p->name, t);
		return 0;
	}
	snprintf(what, sizeof what, "%s Delta t=%g", p->name, t);
	ok &= tol_check(what, r.delta.val, d, r.delta.err, TOL_DELTA, 0);
	ok &= tol_err_honest(what, r.delta.val, d, r.delta.err);
	snprintf(what, sizeof what, "%s tDelta' t=%g", p->name, t);
	ok &= tol_check(what, r.tdp.val, dp, r.tdp.err, 0, TOL_TDP);
	ok &= tol_err_honest(what, r.tdp.val, dp, r.tdp.err);
	max_rel_delta = fmax(max_rel_delta, fabs(r.delta.val - d) / fabs(d));
	max_abs_tdp = fmax(max_abs_tdp, fabs(r.tdp.val - dp));
	return ok;
}

START_TEST(test_td_vs_arb)
{
	int i, k, fails = 0;

	for (i = 0; i < N_PARTS; i++)
		for (k = 0; k < N_GRID; k++)
			fails += !check_td_point(&parts[i], grid(k) * parts[i].T[0]);
	/* beyond the target range only honesty is asked for */
	for (i = 0; i < N_PARTS; i++) {
		double beyond[] = { 1e15, 3e41, 1e60 };

		for (k = 0; k < 3; k++) {
			double d, dp;
			mob_td r;

			parts[i].f(beyond[k], parts[i].T, &r);
			parts[i].ref(beyond[k], parts[i].T, &d, &dp);
			fails += !tol_err_honest(parts[i].name, r.delta.val, d, r.delta.err);
			fails += !tol_err_honest(parts[i].name, r.tdp.val, dp, r.tdp.err);
		}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

START_TEST(test_vacf_vs_arb)
{
	int i, k, fails = 0;

	for (i = 0; i < N_PARTS; i++) {
		for (k = 0; k < N_GRID; k++) {
			double t = grid(k) * parts[i].T[0], v;
			mob_result r;
			char what[128];

			snprintf(what, sizeof what, "%s VACF t=%g", parts[i].name, t);
			ck_assert_int_eq(parts[i].vf(t, parts[i].T, &r), GSL_SUCCESS);
			ck_assert_int_eq(parts[i].vref(t, parts[i].T, &v), GSL_SUCCESS);
			fails += !tol_check(what, r.val, v, r.err, TOL_VACF, 0);
			fails += !tol_err_honest(what, r.val, v, r.err);
			max_rel_vacf = fmax(max_rel_vacf, fabs(r.val - v) / fabs(v));
		}
		/* beyond the target range: honest errors */
		for (k = 0; k < 3; k++) {
			const double beyond[] = { 1e15, 3e41, 1e60 };
			double v;
			mob_result r;

			parts[i].vf(beyond[k], parts[i].T, &r);
			parts[i].vref(beyond[k], parts[i].T, &v);
			fails += !tol_err_honest(parts[i].name, r.val, v, r.err);
		}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* ---- the paper's shear closed forms, in long double --------------------- */

/* DeltaDiffusionPerpShear and excessPara, per R/z0; tau = t/T_s. */
static long double paper_perp_shear(long double tau, long double B)
{
	return 3.0L / 16 * tau * (3 * B + 2 * tau) / (2 * (B + tau) * (B + tau));
}

static long double paper_par_shear(long double tau, long double B)
{
	return 15.0L / 32 / 10 *
	       ((2 * tau + 3 * B) * (5 * tau + 4 * B) / ((B + tau) * (B + tau)) -
		4 * B / tau * log1pl(tau / B) - 16 / tau * log1pl(tau / 2));
}

/* DeltaMuTimeParaShear and DeltaMuTimePerpShear, per R/z0, T_s = 1. */
static long double paper_vacf_par_shear(long double tau, long double B)
{
	long double N = 4 * B * B * B * (1 + 2 * B) + 36 * B * B * B * tau +
			B * (B * B + 48 * B + 8) * tau * tau +
			40 * B * tau * tau * tau + 2 * (B + 4) * powl(tau, 4);

	return -3.0L / 32 * N / ((2 + tau) * (2 + tau) * powl(tau + B, 4));
}

static long double paper_vacf_perp_shear(long double tau, long double B)
{
	return -9.0L / 16 * B * B * B / powl(tau + B, 4);
}

/* Tolerance 1e-13: the Arb value is exact to 1e-20, the long-double forms
 * lose at most ~1e-15; the rest is the rounding of tau/B in double. */
static int paper_agrees(const char *what, long double paper, double integral)
{
	return tol_check(what, (double)paper, integral, 0, 1e-13, 0);
}

START_TEST(test_paper_shear_forms)
{
	/* C = 0, 1, 100 as B = T_l/T_s = 2/(1+C) */
	const double Bs[] = { 2, 1, 2.0 / 101 };
	int i, k, fails = 0;

	for (i = 0; i < 3; i++) {
		for (k = 0; k <= 36; k++) {
			/* tau from 1e-3 up: excessPara cancels ~ 12/tau, in long
			 * double (1e-19) that is < 1e-15 here */
			double tau = pow(10, -3 + k / 4.0), B = Bs[i], d, dp, v;

			mob_ref_td_par_shear(tau, 1, B, &d, &dp);
			fails += !paper_agrees("excessPara", paper_par_shear(tau, B), d);
			mob_ref_td_perp_shear(tau, B, &d, &dp);
			fails += !paper_agrees("DeltaDiffusionPerpShear",
					       paper_perp_shear(tau, B), d);
			mob_ref_vacf_par_shear(tau, 1, B, &v);
			fails += !paper_agrees("DeltaMuTimeParaShear",
					       paper_vacf_par_shear(tau, B), v);
			/* the paper writes it per T_s: -(9/16) B^3/(tau+B)^4 / T_s */
			mob_ref_vacf_perp_shear(tau, B, &v);
			fails += !paper_agrees("DeltaMuTimePerpShear",
					       paper_vacf_perp_shear(tau, B), v);
		}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* ---- the Batchelor fits ------------------------------------------------ */

/* DeltaDiffusionParaBending and DeltaDiffusionPerpBending as printed. */
static long double paper_par_fit(long double tau)
{
	long double s = sqrtl(tau);

	return 3.0L / 32 * ((tau * s + 2 * tau + 9 * s + 6) / (s * (1 + s) * (1 + s)) -
			    6 / tau * log1pl(s));
}

static long double paper_perp_fit(long double tau)
{
	long double s = cbrtl(tau);

	return 15.0L / 16 * 2 / M_PI *
	       (atanl(s) - 2 / s + 2 / tau * log1pl(s * s));
}

START_TEST(test_fit_vs_paper)
{
	int k, fails = 0;

	for (k = 0; k <= 40; k++) {
		/* tau_b from 1e-2 (the printed forms cancel as 4/tau^{3/2} and
		 * 1/tau^{4/3}: < 1e-15 in long double there) to 1e8 */
		double tau = pow(10, -2 + k / 4.0);
		mob_td r;

		/* tolerance 1e-12: our closed form near tau ~ 1 errs ~1e-13 */
		mob_td_par_bending_fit_e(tau / 2.5, 1, &r);
		fails += !tol_check("par fit vs DeltaDiffusionParaBending",
				    r.delta.val, (double)paper_par_fit(tau), r.delta.err, 1e-12, 0);
		mob_td_perp_bending_fit_e(tau / (9 * M_PI / 4), 1, &r);
		fails += !tol_check("perp fit vs DeltaDiffusionPerpBending",
				    r.delta.val, (double)paper_perp_fit(tau), r.delta.err, 1e-12, 0);
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* t Delta' of the fits against a 4-point central difference in ln t
 * (truncation ~ e^4 = 1e-12, rounding ~ eps/e = 1e-13 at e = 1e-3):
 * tolerance 1e-10 absolute; and the series/closed-form switch is smooth. */
START_TEST(test_fit_derivative)
{
	int k, j, fails = 0;

	for (k = 0; k <= 60; k++) {
		double t = pow(10, -6 + k / 5.0), e = 1e-3, D[4], fd;
		const double mult[] = { -2, -1, 1, 2 };
		mob_td r, q;
		int perp;

		for (perp = 0; perp < 2; perp++) {
			int (*f)(double, double, mob_td *) =
				perp ? mob_td_perp_bending_fit_e : mob_td_par_bending_fit_e;

			f(t, 1, &r);
			for (j = 0; j < 4; j++) {
				f(t * exp(mult[j] * e), 1, &q);
				D[j] = q.delta.val;
			}
			fd = (8 * (D[2] - D[1]) - (D[3] - D[0])) / (12 * e);
			fails += !tol_check("fit t Delta'", r.tdp.val, fd, r.tdp.err, 0, 1e-10);
			/* Delta keeps relative accuracy at small t: ~ tau/2 times
			 * 9/32 or 5/(4 pi); the next term is 2.1 tau^{1/2} < 1e-4
			 * relative at t < 1e-9, hence 1e-3 */
			if (t < 1e-9)
				fails += !tol_check("fit Delta at small t", r.delta.val,
						    perp ? 45.0 / 32 * t : 45.0 / 128 * t,
						    r.delta.err, 1e-3, 0);
		}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* The fit differs from the exact bending integrals by up to ~20 % (DESIGN.md
 * §3; measured: 21 % par, 5.4 % perp): assert the largest relative
 * difference of Delta over t/T_b in 1e-3..1e6 lies in [10 %, 30 %] (par)
 * and [2 %, 15 %] (perp) -- a fit that were exact, or off by a factor or a
 * wrong time scale, fails -- and that both have the same t = 0 VACF. */
START_TEST(test_fit_vs_exact)
{
	double maxd[2] = { 0, 0 }, maxv[2] = { 0, 0 };
	int k, perp;

	for (perp = 0; perp < 2; perp++) {
		for (k = 0; k <= 90; k++) {
			double t = pow(10, -3 + k / 10.0);
			mob_td e, f;
			mob_result ve, vf;

			if (perp) {
				mob_td_perp_bending_e(t, 1, &e);
				mob_td_perp_bending_fit_e(t, 1, &f);
				mob_vacf_perp_bending_e(t, 1, &ve);
				mob_vacf_perp_bending_fit_e(t, 1, &vf);
			} else {
				mob_td_par_bending_e(t, 1, &e);
				mob_td_par_bending_fit_e(t, 1, &f);
				mob_vacf_par_bending_e(t, 1, &ve);
				mob_vacf_par_bending_fit_e(t, 1, &vf);
			}
			maxd[perp] = fmax(maxd[perp], fabs(f.delta.val / e.delta.val - 1));
			maxv[perp] = fmax(maxv[perp], fabs(vf.val / ve.val - 1));
		}
		ck_assert_msg(perp ? maxd[1] > 0.02 && maxd[1] < 0.15
				   : maxd[0] > 0.1 && maxd[0] < 0.3,
			      "fit vs exact Delta %s: max rel diff %g",
			      perp ? "perp" : "par", maxd[perp]);
	}
	fprintf(stderr, "fit vs exact bending, t/T_b in 1e-3..1e6: max rel diff "
		"Delta par %.3f perp %.3f, VACF par %.3f perp %.3f\n",
		maxd[0], maxd[1], maxv[0], maxv[1]);
	/* same t = 0 value of the VACF (exact moments 15/8 and 15/4) */
	{
		mob_result a, b;

		mob_vacf_par_bending_fit_e(0, 1, &a);
		mob_vacf_par_bending_e(0, 1, &b);
		ck_assert(tol_check("VACF par bending t=0", a.val, -45.0 / 64, a.err, 1e-15, 0));
		ck_assert(tol_check("VACF par bending t=0 exact", b.val, -45.0 / 64, b.err, 1e-15, 0));
		mob_vacf_perp_bending_fit_e(0, 1, &a);
		mob_vacf_perp_bending_e(0, 1, &b);
		ck_assert(tol_check("VACF perp bending t=0", a.val, -45.0 / 16, a.err, 1e-15, 0));
		ck_assert(tol_check("VACF perp bending t=0 exact", b.val, -45.0 / 16, b.err, 1e-15, 0));
	}
}
END_TEST

/* ---- limits ----------------------------------------------------------- */

static void expect_td(const char *what, int st, const mob_td *r, double d)
{
	ck_assert_msg(st == GSL_SUCCESS, "%s: status %d", what, st);
	ck_assert_msg(r->delta.val == d && r->tdp.val == 0,
		      "%s: Delta %.17g (want %.17g), t Delta' %g", what,
		      r->delta.val, d, r->tdp.val);
}

START_TEST(test_limits)
{
	const double ts[] = { 0, 1e-300, 1e-3, 1, 1e300, INFINITY };
	mob_td r;
	mob_result v;
	unsigned i;

	for (i = 0; i < sizeof ts / sizeof ts[0]; i++) {
		double t = ts[i];

		/* hard wall (T = 0): the exact constants 15/32, 3/32, 3/16, 15/16 */
		expect_td("par shear T=0", mob_td_par_shear_e(t, 0, 0, &r), &r, 15.0 / 32);
		expect_td("par bending T=0", mob_td_par_bending_e(t, 0, &r), &r, 3.0 / 32);
		expect_td("perp shear T=0", mob_td_perp_shear_e(t, 0, &r), &r, 3.0 / 16);
		expect_td("perp bending T=0", mob_td_perp_bending_e(t, 0, &r), &r, 15.0 / 16);
		expect_td("par fit T=0", mob_td_par_bending_fit_e(t, 0, &r), &r, 3.0 / 32);
		expect_td("perp fit T=0", mob_td_perp_bending_fit_e(t, 0, &r), &r, 15.0 / 16);
		/* ks = 0 with ka = inf: T_s = inf, T_l = 0 */
		expect_td("par shear T_s=inf, T_l=0", mob_td_par_shear_e(t, INFINITY, 0, &r), &r, 3.0 / 32);
		expect_td("par shear T_s=0, T_l=inf", mob_td_par_shear_e(t, 0, INFINITY, &r), &r, 3.0 / 8);
		/* no membrane (T = inf) */
		expect_td("par shear T=inf", mob_td_par_shear_e(t, INFINITY, INFINITY, &r), &r, 0);
		expect_td("par bending T=inf", mob_td_par_bending_e(t, INFINITY, &r), &r, 0);
		expect_td("perp shear T=inf", mob_td_perp_shear_e(t, INFINITY, &r), &r, 0);
		expect_td("perp bending T=inf", mob_td_perp_bending_e(t, INFINITY, &r), &r, 0);
		expect_td("par fit T=inf", mob_td_par_bending_fit_e(t, INFINITY, &r), &r, 0);
		expect_td("perp fit T=inf", mob_td_perp_bending_fit_e(t, INFINITY, &r), &r, 0);
		/* the VACF of the hard wall and of no membrane vanishes for t > 0 */
		ck_assert(mob_vacf_par_shear_e(t, 0, INFINITY, &v) == 0 && v.val == 0);
		ck_assert(mob_vacf_perp_shear_e(t, 0, &v) == 0 && v.val == 0);
		ck_assert(mob_vacf_par_bending_e(t, INFINITY, &v) == 0 && v.val == 0);
		ck_assert(mob_vacf_perp_bending_e(t, 0, &v) == 0 && v.val == 0);
		ck_assert(mob_vacf_par_bending_fit_e(t, 0, &v) == 0 && v.val == 0);
		ck_assert(mob_vacf_perp_bending_fit_e(t, INFINITY, &v) == 0 && v.val == 0);
	}
	/* t = 0 with a finite membrane: Delta = 0; t = inf: the hard wall */
	expect_td("par shear t=0", mob_td_par_shear_e(0, 1, 1, &r), &r, 0);
	expect_td("perp bending t=0", mob_td_perp_bending_e(0, 1, &r), &r, 0);
	expect_td("par fit t=0", mob_td_par_bending_fit_e(0, 1, &r), &r, 0);
	expect_td("par shear t=inf", mob_td_par_shear_e(INFINITY, 1, 1, &r), &r, 15.0 / 32);
	expect_td("perp bending t=inf", mob_td_perp_bending_e(INFINITY, 1, &r), &r, 15.0 / 16);
	expect_td("perp fit t=inf", mob_td_perp_bending_fit_e(INFINITY, 1, &r), &r, 15.0 / 16);
	/* bad input */
	ck_assert_int_eq(mob_td_par_shear_e(-1, 1, 1, &r), GSL_EDOM);
	ck_assert_int_eq(mob_td_perp_bending_e(NAN, 1, &r), GSL_EDOM);
	ck_assert_int_eq(mob_td_perp_shear_e(1, -1, &r), GSL_EDOM);
	ck_assert_int_eq(mob_vacf_par_bending_e(1, NAN, &v), GSL_EDOM);
	ck_assert_int_eq(mob_vacf_perp_bending_fit_e(-1, 1, &v), GSL_EDOM);
}
END_TEST

/* No NaN or Inf for t/T over 1e-300..1e300 and the time scales' extremes. */
START_TEST(test_no_nan)
{
	const double Ts[] = { 1e-300, 1e-12, 1, 1e12, 1e300 };
	int k, fails = 0;
	unsigned j;

	for (j = 0; j < sizeof Ts / sizeof Ts[0]; j++) {
		for (k = 0; k <= 60; k++) {
			double t = Ts[j] * pow(10, -300 + 10 * k);
			mob_td r[6];
			mob_result v[6];
			int i, st = 0;

			if (!isfinite(t))
				continue;
			st |= mob_td_par_shear_e(t, Ts[j], 0.5 * Ts[j], &r[0]);
			st |= mob_td_par_bending_e(t, Ts[j], &r[1]);
			st |= mob_td_perp_shear_e(t, Ts[j], &r[2]);
			st |= mob_td_perp_bending_e(t, Ts[j], &r[3]);
			st |= mob_td_par_bending_fit_e(t, Ts[j], &r[4]);
			st |= mob_td_perp_bending_fit_e(t, Ts[j], &r[5]);
			st |= mob_vacf_par_shear_e(t, Ts[j], 0.5 * Ts[j], &v[0]);
			st |= mob_vacf_par_bending_e(t, Ts[j], &v[1]);
			st |= mob_vacf_perp_shear_e(t, Ts[j], &v[2]);
			st |= mob_vacf_perp_bending_e(t, Ts[j], &v[3]);
			st |= mob_vacf_par_bending_fit_e(t, Ts[j], &v[4]);
			st |= mob_vacf_perp_bending_fit_e(t, Ts[j], &v[5]);
			for (i = 0; i < 6; i++) {
				int bad = !isfinite(r[i].delta.val) || !isfinite(r[i].delta.err) ||
					  !isfinite(r[i].tdp.val) || !isfinite(r[i].tdp.err) ||
					  r[i].delta.val < 0 || r[i].tdp.val < 0;

				/* the VACF ~ 1/T_b may overflow only when 1/T does */
				bad |= isnan(v[i].val) || isnan(v[i].err);
				if (bad || st) {
					fprintf(stderr, "NaN/Inf or status %d: part %d t=%g T=%g\n",
						st, i, t, Ts[j]);
					fails++;
				}
			}
		}
	}
	ck_assert_int_eq(fails, 0);
}
END_TEST

/* ---- the quadrature module -------------------------------------------- */

static void exp_and_layer(double x, void *ctx, double *out)
{
	(void)ctx;
	out[0] = exp(-x);
	out[1] = 1 / (1 + 1e12 * x * x);  /* layer of width 1e-6 at 0 */
}

START_TEST(test_quad_logtrap)
{
	mob_result r[2];
	/* ranges that hold all but < 1e-17 of either integral over (0, inf)
	 * (the Lorentzian's cut parts are 1e-24 and 1e-20) */
	double want0 = 1, want1 = M_PI / 2 * 1e-6;

	ck_assert_int_eq(mob_quad_logtrap_e(exp_and_layer, NULL, 2, 1e-24, 1e8,
					    1.0 / 16, r), GSL_SUCCESS);
	/* 1e-13: the rule's error e^{-pi^2/h} is far below; rounding of ~700
	 * nodes and the cut ends are < 1e-14 */
	ck_assert(tol_check("logtrap e^{-x}", r[0].val, want0, r[0].err, 1e-13, 0));
	ck_assert(tol_err_honest("logtrap e^{-x}", r[0].val, want0, r[0].err));
	/* the Lorentzian's poles at arg x = +-pi/2: error also ~ e^{-pi^2/h} */
	ck_assert(tol_check("logtrap layer", r[1].val, want1, r[1].err, 1e-13, 0));
	ck_assert(tol_err_honest("logtrap layer", r[1].val, want1, r[1].err));
	/* a cut that drops a real part of the integral shows in err */
	ck_assert_int_eq(mob_quad_logtrap_e(exp_and_layer, NULL, 1, 1e-3, 1,
					    1.0 / 16, r), GSL_SUCCESS);
	ck_assert(tol_err_honest("logtrap cut ends", r[0].val,
				 exp(-1e-3) - exp(-1), r[0].err));
	ck_assert_int_eq(mob_quad_logtrap_e(exp_and_layer, NULL, 5, 1, 2, 0.1, r), GSL_EINVAL);
	ck_assert_int_eq(mob_quad_logtrap_e(exp_and_layer, NULL, 1, 0, 2, 0.1, r), GSL_EINVAL);
	ck_assert_int_eq(mob_quad_logtrap_e(exp_and_layer, NULL, 1, 2, 1, 0.1, r), GSL_EINVAL);
}
END_TEST

static Suite *timedomain_suite(void)
{
	Suite *s = suite_create("timedomain");
	TCase *tc = tcase_create("core");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_quad_logtrap);
	tcase_add_test(tc, test_limits);
	tcase_add_test(tc, test_no_nan);
	tcase_add_test(tc, test_fit_vs_paper);
	tcase_add_test(tc, test_fit_derivative);
	tcase_add_test(tc, test_fit_vs_exact);
	tcase_add_test(tc, test_paper_shear_forms);
	tcase_add_test(tc, test_td_vs_arb);
	tcase_add_test(tc, test_vacf_vs_arb);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	SRunner *sr = srunner_create(timedomain_suite());
	int failed;

	/* no fork: the maxima below are kept in this process */
	srunner_set_fork_status(sr, CK_NOFORK);
	srunner_run_all(sr, CK_NORMAL);
	failed = srunner_ntests_failed(sr);
	srunner_free(sr);
	fprintf(stderr, "max errors vs Arb: Delta rel %.2e, t Delta' abs %.2e, "
		"VACF rel %.2e\n", max_rel_delta, max_abs_tdp, max_rel_vacf);
	return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
