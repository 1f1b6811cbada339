/* test_tension.c - the normal part with membrane tension (tension.h):
 * its limits (tension -> 0 is bending alone, kb = 0 the closed forms,
 * tension -> inf the hard wall), passivity, equipartition of the PSD, and
 * the Arb twin (ref_tension.c, an independent quadrature). */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <acb.h>
#include "model.h"
#include "params.h"
#include "parts.h"
#include "reference.h"
#include "steady.h"
#include "tension.h"
#include "timedomain.h"
#include "tol.h"
#include "physics_checks.h"
#include "check_run.h"
#include "closed.h"

static const mob_dir dirs[2] = { MOB_PAR, MOB_PERP };
static const double walls[2] = { -3.0 / 32, -15.0 / 16 };

/* The guv preset with a tension (sets.c: ks = 0, ka = 0.24 N/m, kb = 20 kT). */
static mob_params guv(double tension, double kb)
{
	mob_params p = mob_params_default();

	p.ks = 0;
	p.ka = 0.24;
	p.kb = kb;
	p.tension = tension;
	return p;
}

static double kT20(void)
{
	return 20 * MOB_KB * 300;
}

static int cclose(const char *what, mob_cresult got, double complex want,
		  double tol)
{
	int ok = tol_check(what, creal(got.val), creal(want), got.err_re, tol, 0);

	ok &= tol_check(what, cimag(got.val), cimag(want), got.err_im, tol, 0);
	return ok;
}

/* tension = 0: the bending functions of steady.h and timedomain.h bit for
 * bit, through the part table as the model calls it. */
START_TEST(test_zero_tension_is_bending)
{
	mob_params p = mob_params_default();
	int ok = 1;

	for (int d = 0; d < 2; d++) {
		int n;
		const mob_part *parts = mob_parts(dirs[d], &n);

		for (double f = 1e-3; f < 1e12; f *= 17) {
			mob_groups g;
			mob_cresult a, b;

			mob_groups_at(&p, 2 * M_PI * f, 0, &g);
			parts[1].steady(&g, &a);
			if (d == 0)
				mob_steady_par_bending_e(g.beta_b, &b);
			else
				mob_steady_perp_bending_e(g.beta_b, &b);
			ok &= a.val == b.val && a.err_re == b.err_re &&
			      a.err_im == b.err_im;
		}
		for (double t = 1e-9; t < 1e3; t *= 13) {
			mob_groups g;
			mob_td a, b;

			mob_groups_at(&p, 0, 0, &g);
			parts[1].td(&g, t, MOB_BEND_EXACT, &a);
			if (d == 0)
				mob_td_par_bending_e(t, g.T_b, &b);
			else
				mob_td_perp_bending_e(t, g.T_b, &b);
			ok &= a.delta.val == b.delta.val && a.tdp.val == b.tdp.val;
		}
	}
	ck_assert_msg(ok, "tension = 0 differs from bending alone");
}
END_TEST

/* tension -> 0+: beta_n = 1e30 beta_b puts 2x/beta_n 1e-30 below
 * (2x/beta_b)^3 wherever the integrand matters (x ~ 1e-3..45), so the
 * quadrature must agree with the bending tables to their 1e-12 and its
 * own rounding: tolerance 2e-12. */
START_TEST(test_small_tension_limit)
{
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double bb = 0.01; bb < 1e4; bb *= 3.7) {
			mob_cresult a, b;
			char what[80];

			mob_tension_steady_e(dirs[d], bb, 1e30 * bb, &a);
			mob_tension_steady_e(dirs[d], bb, INFINITY, &b);
			snprintf(what, sizeof what, "small tension %s bb=%g",
				 d ? "perp" : "par", bb);
			ok &= cclose(what, a, b.val, 2e-12);
		}
	ck_assert(ok);
}
END_TEST

/* kb = 0 (beta_b = inf) goes through steady.c's closed-form tables; the
 * quadrature with beta_b = 1e12 beta_n + 1e12 (its x^3 term below 1e-30 of
 * the x term for x <= 45) must agree within 2e-12; the closed form itself
 * also by its identity at beta_n -> 0 (the wall) and the Arb twin below. */
START_TEST(test_no_bending_closed_form)
{
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double bn = 1e-6; bn < 1e8; bn *= 4.3) {
			mob_cresult a, b;
			char what[80];

			mob_tension_steady_e(dirs[d], INFINITY, bn, &a);
			mob_tension_steady_e(dirs[d], 1e12 * (bn + 1), bn, &b);
			snprintf(what, sizeof what, "kb=0 closed vs quadrature %s bn=%g",
				 d ? "perp" : "par", bn);
			ok &= cclose(what, a, b.val, 2e-12);
			ok &= tol_err_honest(what, creal(a.val), creal(b.val),
					     a.err_re + b.err_re);
		}
	ck_assert(ok);
}
END_TEST

/* tension -> inf: the normal part tends to its hard-wall value.  With
 * lambda >= 2x/beta_n, |F - 1| <= beta_n/(2x) and <= 1, so |value - wall|
 * <= c w(0..) beta_n (1 + ln(1/beta_n)): tolerance 4 beta_n (1 +
 * ln(1/beta_n)), met with room at every beta_b. */
START_TEST(test_large_tension_wall)
{
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double bn = 1e-3; bn > 1e-15; bn /= 10)
			for (double bb = 0.1; bb < 1e6; bb *= 31) {
				mob_cresult a;
				double dev;

				mob_tension_steady_e(dirs[d], bb, bn, &a);
				dev = cabs(a.val - walls[d]);
				ok &= dev <= 4 * bn * (1 - log(bn));
			}
	/* and exactly at tension = inf through the model */
	{
		mob_params p = guv(INFINITY, kT20());
		mob_mobility m;

		for (int d = 0; d < 2; d++) {
			mob_model_mobility(&p, dirs[d], 2 * M_PI * 1e4, MOB_STEADY, &m);
			ok &= m.part[1].val == walls[d] * mob_ratio(&p);
		}
	}
	ck_assert(ok);
}
END_TEST

/* Passivity: the membrane dissipates, so every part has Re <= 0 and
 * Im >= 0 (e^{+i omega t}), the normal part's Re stays above its hard
 * wall (Re F in [0, 1]), and Re mu/mu0 > 0, for the GUV with tension at
 * every frequency. */
START_TEST(test_passivity)
{
	const double tensions[3] = { 1e-8, 1e-6, 1e-3 };
	const physics_sweep sweep = { 1e-4, 1e12, 7 };
	int ok = 1;

	for (int k = 0; k < 6; k++) {
		mob_params p = guv(tensions[k % 3], k < 3 ? kT20() : 0);

		for (int d = 0; d < 2; d++) {
			const double wall[2] = { -INFINITY, walls[d] };
			char what[64];

			snprintf(what, sizeof what, "tension k=%d", k);
			ok &= physics_passive(what, &p, dirs[d], sweep, wall);
		}
	}
	ck_assert_msg(ok, "passivity");
}
END_TEST

/* Equipartition (test_model.c): (1/pi) int S domega = kB T/K for any
 * causal passive mobility; the tension mobility must keep it.  The
 * quadrature of physics_checks.h leaves out below 1e-13 kT/K; tolerance
 * 1e-8 as in test_model.c. */
START_TEST(test_psd_equipartition)
{
	int ok = 1;

	for (int k = 0; k < 4; k++) {
		mob_params p = guv(k < 2 ? 1e-6 : 1e-4, k % 2 ? 0 : kT20());
		char what[64];

		snprintf(what, sizeof what, "equipartition tension k=%d", k);
		ok &= physics_equipartition(what, &p, dirs[k % 2], 1e-8);
	}
	ck_assert(ok);
}
END_TEST

/* The closed form through the cubic's roots (closed.c, bench's second
 * route) against the quadrature, where the root sums do not cancel much
 * (beta_b, beta_n from 0.3 to 300): within the sum of both errs, which
 * must stay below 1e-9 (expint's 1e-14 times the root sums' growth). */
START_TEST(test_closed_roots)
{
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double bb = 0.3; bb < 300; bb *= 2.9)
			for (double bn = 0.3; bn < 300; bn *= 3.7) {
				mob_cresult a, b;
				char what[80];

				ck_assert_int_eq(mob_closed_tension_e(dirs[d], bb, bn, &a), 0);
				mob_tension_steady_e(dirs[d], bb, bn, &b);
				snprintf(what, sizeof what, "roots %s bb=%g bn=%g",
					 d ? "perp" : "par", bb, bn);
				ok &= tol_err_honest(what, creal(a.val), creal(b.val),
						     a.err_re + b.err_re);
				ok &= tol_err_honest(what, cimag(a.val), cimag(b.val),
						     a.err_im + b.err_im);
				ok &= a.err_re < 1e-9 && a.err_im < 1e-9;
			}
	/* kb = 0 through F_n(i beta_n) */
	for (int d = 0; d < 2; d++)
		for (double bn = 1e-3; bn < 1e6; bn *= 7.7) {
			mob_cresult a, b;

			mob_closed_tension_e(dirs[d], INFINITY, bn, &a);
			mob_tension_steady_e(dirs[d], INFINITY, bn, &b);
			ok &= tol_err_honest("roots kb=0", creal(a.val), creal(b.val),
					     a.err_re + b.err_re);
			ok &= tol_err_honest("roots kb=0", cimag(a.val), cimag(b.val),
					     a.err_im + b.err_im);
		}
	ck_assert(ok);
}
END_TEST

/* ---- the Arb twin ---------------------------------------------------------- */

static void ball(arb_t b, double x)
{
	if (isinf(x))
		arb_pos_inf(b);
	else
		arb_set_d(b, x);
}

static double complex acb_mid_d(const acb_t v)
{
	return arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR) +
	       I * arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR);
}

/* Steady within 1e-12 of the Arb integral (the contract of steady.h), with
 * honest err, over beta_b, beta_n from 1e-3 to 1e5 and kb = 0. */
START_TEST(test_arb_steady)
{
	arb_t bb, bn;
	acb_t v;
	int ok = 1;

	arb_init(bb);
	arb_init(bn);
	acb_init(v);
	for (int d = 0; d < 2; d++)
		for (double x = 1e-3; x < 1e5; x *= 9.1)
			for (double y = 1e-3; y < 2e5; y *= 23.3) {
				double b_b = y > 1e5 ? INFINITY : y;
				mob_cresult r;
				double complex want;
				char what[96];

				ball(bb, b_b);
				ball(bn, x);
				ck_assert_int_eq(mob_ref_tension_steady_arb(v, dirs[d], bb, bn), 0);
				want = acb_mid_d(v);
				mob_tension_steady_e(dirs[d], b_b, x, &r);
				snprintf(what, sizeof what, "arb steady %s bb=%g bn=%g",
					 d ? "perp" : "par", b_b, x);
				ok &= cclose(what, r, want, 1e-12);
				ok &= tol_err_honest(what, creal(r.val), creal(want), r.err_re);
				ok &= tol_err_honest(what, cimag(r.val), cimag(want), r.err_im);
			}
	arb_clear(bb);
	arb_clear(bn);
	acb_clear(v);
	ck_assert(ok);
}
END_TEST

/* Delta and the VACF within 1e-10 (timedomain.h's contract) of Arb, t Delta'
 * within 1e-12 absolute, for T_t/T_b from 1e-3 to 1e3 and kb = 0, t/T_t
 * from 1e-6 to 1e6. */
START_TEST(test_arb_time_domain)
{
	arb_t ab, at, ib, it, d, q;
	int ok = 1;

	arb_init(ab); arb_init(at); arb_init(ib); arb_init(it);
	arb_init(d); arb_init(q);
	for (int k = 0; k < 2; k++)
		for (double ratio = 1e-3; ratio < 4e4; ratio *= 31.6) {
			double T_t = 1e-4, T_b = ratio > 1e3 ? INFINITY : ratio * T_t;

			for (double t = 1e-10; t < 1e2; t *= 15) {
				mob_td r;
				mob_result vf;
				char what[96];

				ball(ab, t / T_b);
				ball(at, t / T_t);
				ball(ib, 1 / T_b);
				ball(it, 1 / T_t);
				ck_assert_int_eq(mob_ref_tension_td_arb(d, q, dirs[k], ab, at), 0);
				mob_tension_td_e(dirs[k], t, T_b, T_t, &r);
				snprintf(what, sizeof what, "arb td %s T_b/T_t=%g t=%g",
					 k ? "perp" : "par", T_b / T_t, t);
				ok &= tol_check(what, r.delta.val,
						arf_get_d(arb_midref(d), ARF_RND_NEAR),
						r.delta.err, 1e-10, 0);
				ok &= tol_check(what, r.tdp.val,
						arf_get_d(arb_midref(q), ARF_RND_NEAR),
						r.tdp.err, 0, 1e-12);
				ck_assert_int_eq(mob_ref_tension_vacf_arb(d, dirs[k], ab, at, ib, it), 0);
				mob_tension_vacf_e(dirs[k], t, T_b, T_t, &vf);
				ok &= tol_check(what, vf.val,
						arf_get_d(arb_midref(d), ARF_RND_NEAR),
						vf.err, 1e-10, 0);
			}
		}
	arb_clear(ab); arb_clear(at); arb_clear(ib); arb_clear(it);
	arb_clear(d); arb_clear(q);
	ck_assert(ok);
}
END_TEST

/* The long-time MSD tends to the hard wall's: Delta(t -> inf) = -wall. */
START_TEST(test_long_time_wall)
{
	int ok = 1;

	for (int d = 0; d < 2; d++) {
		mob_td r;

		mob_tension_td_e(dirs[d], 1e3, 1e-4, 1e-4, &r);
		/* t/T = 1e7: 1 - g <= 1/y, so Delta is within ~7 (T/t)^(1/3) of it */
		ok &= tol_check("long time", r.delta.val, -walls[d], r.delta.err,
				2e-2, 0);
	}
	ck_assert(ok);
}
END_TEST

static Suite *tension_suite(void)
{
	Suite *s = suite_create("tension");
	TCase *tc = tcase_create("tension");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_zero_tension_is_bending);
	tcase_add_test(tc, test_small_tension_limit);
	tcase_add_test(tc, test_no_bending_closed_form);
	tcase_add_test(tc, test_large_tension_wall);
	tcase_add_test(tc, test_passivity);
	tcase_add_test(tc, test_psd_equipartition);
	tcase_add_test(tc, test_closed_roots);
	tcase_add_test(tc, test_arb_steady);
	tcase_add_test(tc, test_arb_time_domain);
	tcase_add_test(tc, test_long_time_wall);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(tension_suite());
}
