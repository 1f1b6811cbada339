/* test_exact_membrane.c - order=exact with the membrane physics of
 * first order (exact.h): tension in the normal kernel, surface viscosity
 * and the power-law modulus in the tangential ones.  Checked against
 * first order far away (parts.h: tension.h, viscous.h), against the
 * elastic solver they must leave alone, and by passivity and the hard
 * limits; the power law's time domain against first order far away, its
 * table against the solver and its elastic limit.  Every case builds its
 * own small contexts: each test runs in well under 0.3 s natively, or
 * leaves its dearer cases to the native run (MOBSH_SKIP_HEAVY: the power
 * law's rbc tables, 0.5 s together). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "model.h"
#include "parts.h"
#include "tol.h"
#include "check_run.h"
#include "physics_checks.h"

/* The membranes beyond the elastic one: index 0..NSETS-1. */
enum { S_TENSION, S_GUV_TENSION, S_PURE_TENSION, S_VISCOUS, S_PURE_VISCOUS,
       S_POWER_LAW, S_BOTH, NSETS };

static mob_params membrane(int which, double h)
{
	mob_params p = mob_params_default();

	switch (which) {
	case S_TENSION:		/* rbc with tension */
		p.tension = 1e-5;
		break;
	case S_GUV_TENSION:	/* guv: ks = 0, ka = 0.24 N/m, kb = 20 kT */
		p.ks = 0;
		p.ka = 0.24;
		p.kb = 20 * MOB_KB * p.T;
		p.tension = 1e-6;
		break;
	case S_PURE_TENSION:	/* no bending: K_B of the area kernel's form */
		p.kb = 0;
		p.tension = 1e-6;
		break;
	case S_VISCOUS:
		p.etas = 1e-8;
		p.etaa = 1e-8;
		break;
	case S_PURE_VISCOUS:	/* ks = ka = 0: frequency-independent K_A, K_T */
		p.ks = p.ka = 0;
		p.etas = 1e-9;
		p.etaa = 1e-9;
		break;
	case S_POWER_LAW:	/* a cortex: ks (i omega/w0)^0.3 */
		p.ksexp = 0.3;
		p.ksw0 = 1;
		break;
	case S_BOTH:
		p.tension = 1e-5;
		p.etas = 1e-8;
		break;
	}
	p.z0 = h * p.R;
	return p;
}

static void kernels_at_f(const mob_params *p, double f, mob_exact_kernels *k)
{
	mob_exact_kernels_at(p, 2 * M_PI * f, k);
}

/* Without tension and viscosity the kernels are today's, the real
 * groups, so every value is the same bit for bit; a tension or a
 * viscosity of 1e-300 (the new branches of exact.c, with groups of
 * ~1e-290) changes Delta mu by less than 1e-15. */
START_TEST(test_elastic_unchanged)
{
	static const double f[] = { 1e-2, 1e2, 1e4, 1e6, 1e9 };

	for (int dir = 0; dir < 2; dir++) {
		mob_exact_ctx c;

		ck_assert_int_eq(mob_exact_ctx_init(&c, dir, 1.53), 0);
		for (size_t j = 0; j < sizeof f / sizeof f[0]; j++) {
			mob_params p = membrane(-1, 1.53), pt = p, pv = p;
			mob_groups g;
			mob_exact_kernels k, old;
			mob_cresult r, r0, rt, rv;

			pt.tension = 1e-300;
			pv.etas = pv.etaa = 1e-300;
			mob_groups_at(&p, 2 * M_PI * f[j], 0, &g);
			mob_exact_kernels_of(&g, &k);
			old = (mob_exact_kernels){ g.beta, g.beta_t, g.beta_b,
						   1, 1, 1, 0 };
			ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
			ck_assert_int_eq(mob_exact_delta_e(&c, &old, &r0), 0);
			ck_assert(r.val == r0.val && r.err_re == r0.err_re);
			kernels_at_f(&pt, f[j], &k);
			ck_assert(k.inv_beta_n > 0);
			ck_assert_int_eq(mob_exact_delta_e(&c, &k, &rt), 0);
			kernels_at_f(&pv, f[j], &k);
			ck_assert(cimag(k.beta_t) < 0);
			ck_assert_int_eq(mob_exact_delta_e(&c, &k, &rv), 0);
			ck_assert(cabs(rt.val - r0.val) <= 1e-15);
			ck_assert(cabs(rv.val - r0.val) <= 1e-15);
		}
		mob_exact_ctx_free(&c);
	}
}
END_TEST

/* Far away (z0 = 100 R, eps = 0.01) the exact correction is first
 * order's (parts.h: tension.h's normal kernel, viscous.h's complex
 * groups) to O(eps^3): within 0.6 eps^3, as test_exact's elastic far
 * field (each kernel lies in the disc |K - 1/2| <= 1/2, so the eps^3
 * coefficient is bounded by the wall's, 1/8 par and 1/2 perp).  So that
 * the check has teeth, each set's membrane physics moves first order by
 * more than 20 times that somewhere in the frequencies.  The solver's
 * single reflection (mob_exact_first_reflection, no solve) agrees with
 * first order to the same order. */
START_TEST(test_far_field)
{
	static const double f[] = { 1, 1e2, 1e4, 1e6, 1e8 };
	const double h = 100, e = 1 / h, tol = 0.6 * e * e * e;

	for (int dir = 0; dir < 2; dir++) {
		mob_exact_ctx c;
		mob_exact_geom *g1;

		ck_assert_int_eq(mob_exact_ctx_init(&c, dir, h), 0);
		ck_assert_int_eq(mob_exact_geom_new(h, dir, 4, &g1), 0);
		for (int s = 0; s < NSETS; s++) {
			mob_params p = membrane(s, h), el = membrane(-1, h);
			double moved = 0;

			for (size_t j = 0; j < sizeof f / sizeof f[0]; j++) {
				double w = 2 * M_PI * f[j];
				mob_mobility m1, m0;
				mob_exact_kernels k;
				mob_cresult r;
				double complex d1;
				char what[80];

				kernels_at_f(&p, f[j], &k);
				ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
				ck_assert_int_eq(mob_exact_first_reflection(g1, &k, &d1), 0);
				ck_assert_int_eq(mob_model_mobility(&p, dir, w, MOB_STEADY,
								    &m1), 0);
				ck_assert_int_eq(mob_model_mobility(&el, dir, w, MOB_STEADY,
								    &m0), 0);
				moved = fmax(moved, cabs(m1.total.val - m0.total.val));
				snprintf(what, sizeof what, "%s set %d f=%g",
					 dir ? "perp" : "par", s, f[j]);
				ck_assert_msg(cabs(r.val - m1.total.val) <= tol,
					      "%s: exact %g%+gi first %g%+gi", what,
					      creal(r.val), cimag(r.val),
					      creal(m1.total.val), cimag(m1.total.val));
				ck_assert_msg(cabs(d1 - m1.total.val) <= tol,
					      "%s: reflection", what);
			}
			ck_assert_msg(moved > 20 * tol, "set %d moved %g", s, moved);
		}
		mob_exact_geom_free(g1);
		mob_exact_ctx_free(&c);
	}
}
END_TEST

/* Passivity near the membrane (h = 1.53 and 4) from 1e-6 Hz to 1e9 Hz:
 * 0 < Re mu <= 1 (the membrane only slows the sphere), Re mu at or
 * above the exact hard wall's (the solver's own, K = 1: each kernel lies
 * between the wall and nothing), Im Delta mu >= 0 (e^{+i omega t}), and
 * err below 1e-8, for every membrane of this file. */
START_TEST(test_passive)
{
	static const double hs[] = { 1.53, 4 };
	static const mob_exact_kernels wall = { 0, 0, 0, 1, 1, 1, 0 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 2; i++) {
			mob_exact_ctx c;
			mob_cresult w;

			ck_assert_int_eq(mob_exact_ctx_init(&c, dir, hs[i]), 0);
			ck_assert_int_eq(mob_exact_delta_e(&c, &wall, &w), 0);
			for (int s = 0; s < NSETS; s++)
				for (double f = 1e-6; f <= 1.1e9; f *= 1e3) {
					mob_params p = membrane(s, hs[i]);
					char what[48];

					snprintf(what, sizeof what, "set %d h %g",
						 s, hs[i]);
					ck_assert(physics_exact_bounded(
						what, &c, &p, f,
						1 + creal(w.val)));
				}
			mob_exact_ctx_free(&c);
		}
}
END_TEST

/* tension -> inf: the normal kernel is the hard wall's, K_B = 1, as
 * first order's tension.h gives the bending part's hard-wall value
 * (-3/32 par, -15/16 perp per R/z0) there: tension = inf equals the
 * solver with beta_b = 0 bit for bit, and tension = 1e6 N/m (beta_n
 * ~ 1e-11 at 1 kHz) within 1e-9 of it (the distance to the wall goes
 * like beta_n ln(1/beta_n), as for beta_b -> 0: measured 6e-11 perp,
 * 3e-13 par, and ten times more at ten times less tension).  Likewise
 * etas = etaa = inf makes the tangential kernels hard. */
START_TEST(test_hard_limits)
{
	for (int dir = 0; dir < 2; dir++) {
		mob_exact_ctx c;
		mob_params p = membrane(S_TENSION, 1.53), big = p, visc = p;
		mob_groups g;
		mob_exact_kernels k, hard;
		mob_cresult r, rh;

		ck_assert_int_eq(mob_exact_ctx_init(&c, dir, 1.53), 0);
		p.tension = INFINITY;
		big.tension = 1e6;
		mob_groups_at(&p, 2 * M_PI * 1e3, 0, &g);
		mob_exact_kernels_of(&g, &k);
		hard = (mob_exact_kernels){ g.beta, g.beta_t, 0, 1, 1, 1, 0 };
		ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
		ck_assert_int_eq(mob_exact_delta_e(&c, &hard, &rh), 0);
		ck_assert(r.val == rh.val);
		kernels_at_f(&big, 1e3, &k);
		ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
		ck_assert(cabs(r.val - rh.val) <= 1e-9);

		visc.tension = 0;
		visc.etas = visc.etaa = INFINITY;
		mob_groups_at(&visc, 2 * M_PI * 1e3, 0, &g);
		mob_exact_kernels_of(&g, &k);
		hard = (mob_exact_kernels){ 0, 0, g.beta_b, 1, 1, 1, 0 };
		ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
		ck_assert_int_eq(mob_exact_delta_e(&c, &hard, &rh), 0);
		ck_assert(r.val == rh.val);
		mob_exact_ctx_free(&c);
	}
}
END_TEST

/* The commands' time domain far away (z0 = 100 R): MSD/(2 D0 t) and
 * alpha at order=exact (the table of exact_table.c through the FDT)
 * equal first order's exact time domain (tension.h, viscous.h) within
 * eps^3 = 1e-6, as test_exact's elastic test_model_msd_far_field, from
 * 1 ns (where surface viscosity's high-frequency plateau, or a hard
 * normal part, kb = inf, is all that is left of the membrane) to 10 s.
 * One direction per membrane: each table costs ~0.1 s natively, so the
 * sanitizer and valgrind passes (MOBSH_SKIP_HEAVY) check the first only. */
START_TEST(test_msd_far_field)
{
	static const struct { int set; mob_dir dir; } cases[] = {
		{ S_VISCOUS, MOB_PAR }, { S_TENSION, MOB_PERP }, { -2, MOB_PERP },
	};
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");
	size_t n = heavy && *heavy ? 1 : sizeof cases / sizeof cases[0];
	mob_exact_cache *cache;

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (size_t s = 0; s < n; s++) {
		mob_params p = membrane(cases[s].set, 100);
		mob_dir dir = cases[s].dir;

		if (cases[s].set == -2)	/* elastic shear, hard normal part */
			p.kb = INFINITY;
		for (double t = 1e-9; t < 20; t *= 100) {
			mob_msd e;
			char what[32];

			snprintf(what, sizeof what, "case %zu", s);
			ck_assert(physics_exact_msd_is_first_order(
				what, &p, dir, t, cache, 1e-6, &e));
		}
	}
	mob_exact_cache_free(cache);
}
END_TEST

/* The power law's table refuses a = 1 (a viscosity, no power-law tail)
 * and a span over MOB_EXACT_TABLE_MAX_PIECES decades (a = 0.99: |beta_t|
 * ~ omega^0.01, ~450 decades); a purely viscous membrane without bending
 * has no time scale and a constant MSD/(2 D0 t), its Delta mu at any
 * frequency. */
START_TEST(test_table_limits)
{
	mob_params pl = membrane(S_POWER_LAW, 1.53), pv = membrane(S_PURE_VISCOUS, 1.53);
	mob_exact_table t;
	mob_exact_kernels k;
	mob_cresult r;
	mob_msd m;

	pl.ksexp = 1;
	ck_assert_int_eq(mob_exact_table_build(&pl, MOB_PERP, &t), GSL_EUNIMPL);
	pl.ksexp = 0.99;
	ck_assert_int_eq(mob_exact_table_build(&pl, MOB_PERP, &t), GSL_EUNIMPL);
	pv.kb = 0;
	ck_assert_int_eq(mob_exact_table_build(&pv, MOB_PERP, &t), GSL_EDOM);
	ck_assert_int_eq(mob_model_msd(&pv, MOB_PERP, 1e-3, MOB_BEND_EXACT,
				       MOB_STEADY_EXACT, &m), 0);
	kernels_at_f(&pv, 1e3, &k);
	ck_assert_int_eq(mob_exact_mobility_e(MOB_PERP, 1.53, &k, &r), 0);
	ck_assert(creal(r.val) < -0.01);
	ck_assert(fabs(m.delta.val + creal(r.val)) <= 1e-14);
	ck_assert(m.alpha.val == 1);
}
END_TEST

/* ---- the power law in the time domain (exact_table.c) ---------------- */

/* The sanitizer and valgrind passes (MOBSH_SKIP_HEAVY) look for memory
 * errors, which the cheap cases reach as well. */
static int skip_heavy(void)
{
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");

	return heavy && *heavy;
}

/* The power-law table against the solver off its nodes (0.37 of the way
 * into every piece) and beyond both ends, where its tails extrapolate
 * (above: omega^(a-1) derived; below: the measured power with its drift
 * bound): |table - solver| within the table's err there
 * (mob_exact_table_err) plus the solver's; observed at most 0.32 of it.
 * A tail with the elastic omega^-2 above misses by 7 times err (a = 0.7,
 * h = 100, half a decade up).  Below, 8/(1 - a) decades under the
 * slowest rate, the drift bound stays under the table's err here (the
 * drift term is not what this test sees).
 * rbc (h = 1.53) par, where the shear's approach to the wall has a log,
 * and perp; the far field (h = 100) costs 0.08 s a table, the rbc tables
 * 0.3-0.5 s (left to the native run). */
START_TEST(test_power_law_table_off_nodes)
{
	static const struct { double a, h; mob_dir dir; } cases[] = {
		{ 0.7, 100, MOB_PAR }, { 0.3, 100, MOB_PERP },
		{ 0.3, 1.53, MOB_PAR }, { 0.7, 1.53, MOB_PERP },
		{ 0.7, 1.53, MOB_PAR },
	};
	static const double beyond[] = { 0.5, 2, 6 };
	size_t n = skip_heavy() ? 2 : sizeof cases / sizeof cases[0];
	double worst = 0;

	for (size_t s = 0; s < n; s++) {
		mob_params p = membrane(S_POWER_LAW, cases[s].h);
		mob_exact_table t;
		mob_exact_ctx c;
		int npts;

		p.ksexp = cases[s].a;
		ck_assert_int_eq(mob_exact_table_build(&p, cases[s].dir, &t), 0);
		ck_assert_int_eq(mob_exact_ctx_init(&c, cases[s].dir, cases[s].h), 0);
		npts = t.npieces + 6;
		for (int j = 0; j < npts; j++) {
			double u = j < t.npieces ? t.u_lo + j + 0.37
				: j < t.npieces + 3 ? t.u_hi + beyond[j - t.npieces]
				: t.u_lo - beyond[j - t.npieces - 3];
			double w = pow(10, u), got = mob_exact_table_re(&t, w);
			mob_exact_kernels k;
			mob_cresult r;
			double bound;

			mob_exact_kernels_at(&p, w, &k);
			ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
			bound = mob_exact_table_err(&t, w) + r.err_re;
			worst = fmax(worst, fabs(got - creal(r.val)) / bound);
			ck_assert_msg(fabs(got - creal(r.val)) <= bound,
				      "a %g h %g dir %d u %g: table %.12g solver %.12g err %g",
				      cases[s].a, cases[s].h, cases[s].dir, u,
				      got, creal(r.val), bound);
		}
		mob_exact_ctx_free(&c);
		mob_exact_table_free(&t);
	}
	printf("power-law table off nodes: largest |table - solver|/err %.3g\n",
	       worst);
}
END_TEST

/* Far away (z0 = 100 R, eps = 0.01) the exact MSD's membrane part Delta
 * = 1 - MSD/(2 D0 t) of a power-law membrane equals first order's (the
 * FDT of its steady shear part, parts.c) within 3 eps^2 of it: the
 * finite size adds O(eps^3) to Delta ~ eps (test_msd_far_field's eps^3 =
 * 1e-6 absolute is the same statement), from 1 us to 1 s, a = 0.3 and
 * 0.7, both directions (a = 0.3 perp alone under MOBSH_SKIP_HEAVY). */
START_TEST(test_power_law_msd_far_field)
{
	static const struct { double a; mob_dir dir; } cases[] = {
		{ 0.3, MOB_PERP }, { 0.3, MOB_PAR }, { 0.7, MOB_PERP },
		{ 0.7, MOB_PAR },
	};
	size_t n = skip_heavy() ? 1 : sizeof cases / sizeof cases[0];
	mob_exact_cache *cache;

	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (size_t s = 0; s < n; s++) {
		mob_params p = membrane(S_POWER_LAW, 100);

		p.ksexp = cases[s].a;
		for (double t = 1e-6; t < 2; t *= 10) {
			mob_msd e, m;

			ck_assert_int_eq(mob_model_msd_cached(&p, cases[s].dir, t,
				MOB_BEND_EXACT, MOB_STEADY_EXACT, cache, &e), 0);
			ck_assert_int_eq(mob_model_msd(&p, cases[s].dir, t,
				MOB_BEND_EXACT, MOB_STEADY, &m), 0);
			ck_assert_msg(fabs(e.delta.val - m.delta.val) <=
				      3e-4 * fabs(m.delta.val),
				      "a %g dir %d t %g: exact %.10g first %.10g",
				      cases[s].a, cases[s].dir, t, e.delta.val,
				      m.delta.val);
		}
	}
	mob_exact_cache_free(cache);
}
END_TEST

/* As a -> 0 the power law is the elastic membrane: ks (i omega/w0)^a =
 * ks (1 + a (l + i pi/2) + O(a^2)), l = ln(omega/w0), so ln beta_t and
 * ln beta move by at most a |l + i pi/2|; a tangential kernel K moves by
 * beta dK/dbeta = -K (1 - K) times that, |K (1 - K)| <= 1/2 (K on the
 * circle |K - 1/2| = 1/2 for a real beta), so Re Delta mu by at most
 * a |l + i pi/2|/2 of the shear part's wall value, which |re_zero| (all
 * parts of one sign) bounds; MSD/(2 D0 t) is an average of Re mu with
 * positive weights (fdt.h), so Delta moves by no more, l taken at the
 * table's farther end (beyond it the kernels' K (1 - K) -> 0).  a =
 * 1e-6, rbc perp: the bound is ~1e-5 |Delta|, rounding and the tables'
 * err 1e-9. */
START_TEST(test_power_law_elastic_limit)
{
	mob_params p = membrane(-1, 1.53), pa = membrane(S_POWER_LAW, 1.53);
	mob_exact_cache *cache;
	mob_exact_table own;
	const mob_exact_table *ta;
	double l, move;

	pa.ksexp = 1e-6;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	ck_assert_int_eq(mob_exact_cache_table(cache, &pa, MOB_PERP, &own, &ta), 0);
	ck_assert(ta != &own);
	l = M_LN10 * fmax(fabs(ta->u_lo), fabs(ta->u_hi)) + fabs(log(pa.ksw0));
	move = 0.5 * pa.ksexp * hypot(l, M_PI_2) * fabs(ta->re_zero);
	for (double t = 1e-7; t < 2; t *= 10) {
		mob_msd e, a;

		ck_assert_int_eq(mob_model_msd_cached(&p, MOB_PERP, t,
			MOB_BEND_EXACT, MOB_STEADY_EXACT, cache, &e), 0);
		ck_assert_int_eq(mob_model_msd_cached(&pa, MOB_PERP, t,
			MOB_BEND_EXACT, MOB_STEADY_EXACT, cache, &a), 0);
		ck_assert_msg(fabs(a.delta.val - e.delta.val) <=
			      move + e.delta.err + a.delta.err,
			      "t %g: a = 1e-6 %.12g elastic %.12g", t,
			      a.delta.val, e.delta.val);
	}
	mob_exact_cache_free(cache);
}
END_TEST

/* One case per test, so that CK_RUN_CASE=name times one. */
static void add_case(Suite *s, const char *name, const TTest *test)
{
	TCase *tc = tcase_create(name);

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test);
	suite_add_tcase(s, tc);
}

static Suite *exact_membrane_suite(void)
{
	Suite *s = suite_create("exact_membrane");

	add_case(s, "elastic_unchanged", test_elastic_unchanged);
	add_case(s, "far_field", test_far_field);
	add_case(s, "passive", test_passive);
	add_case(s, "hard_limits", test_hard_limits);
	add_case(s, "msd_far_field", test_msd_far_field);
	add_case(s, "table_limits", test_table_limits);
	add_case(s, "power_law_table_off_nodes", test_power_law_table_off_nodes);
	add_case(s, "power_law_msd_far_field", test_power_law_msd_far_field);
	add_case(s, "power_law_elastic_limit", test_power_law_elastic_limit);
	return s;
}

int main(void)
{
	return mob_check_run(exact_membrane_suite());
}
