/* test_exact.c - the exact finite-size solver (exact.h) against the
 * exact hard wall (Brenner perp, O'Neill par: wall_exact.h, itself
 * checked against Arb), the invisible membrane, the far field (first
 * order and order 3, parts.h and order.h), and membrane limits. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "model.h"
#include "order.h"
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"
#include "physics_checks.h"

static const mob_exact_kernels WALL = { 0, 0, 0, 1, 1, 1, 0 };
static const mob_exact_kernels INVISIBLE = { INFINITY, INFINITY, INFINITY,
					     1, 1, 1, 0 };

/* The hard wall at z0/R from 1.05 to 20: the solver equals Brenner and
 * O'Neill to 1e-8 relative (wall_exact.c is good to 1e-12 and 1e-10),
 * its err is honest and itself below 1e-8. */
START_TEST(test_wall)
{
	static const double h[] = { 1.05, 1.1, 1.2, 1.54, 2, 5, 20 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof h / sizeof h[0]; i++) {
			mob_cresult r;
			mob_result w;
			char what[64];

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, h[i], &w), 0);
			ck_assert_int_eq(mob_exact_mobility_e(dir, h[i], &WALL, &r), 0);
			snprintf(what, sizeof what, "%s wall h=%g",
				 dir ? "perp" : "par", h[i]);
			ck_assert(tol_check(what, 1 + creal(r.val), w.val, r.err_re,
					    1e-8, 0));
			ck_assert(tol_err_honest(what, 1 + creal(r.val), w.val,
						 r.err_re + w.err));
			ck_assert(r.err_re < 1e-8 * w.val);
			ck_assert(fabs(cimag(r.val)) <= 1e-15);
		}
}
END_TEST

/* Below the reach, a clear refusal. */
START_TEST(test_refuses_near_contact)
{
	mob_cresult r;
	mob_exact_geom *g;

	ck_assert_int_eq(mob_exact_mobility_e(MOB_PERP, 1.04, &WALL, &r), GSL_EDOM);
	ck_assert_int_eq(mob_exact_geom_new(1.01, MOB_PAR, 10, &g), GSL_EDOM);
}
END_TEST

/* ks = ka = kb = 0: every kernel is 0, the Galerkin system is the free
 * sphere's, Delta mu = 0 to rounding. */
START_TEST(test_invisible)
{
	static const double h[] = { 1.05, 1.54, 100 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 3; i++) {
			mob_cresult r;

			ck_assert_int_eq(mob_exact_mobility_e(dir, h[i], &INVISIBLE, &r), 0);
			ck_assert(cabs(r.val) <= 1e-12);
		}
}
END_TEST

/* Far from the wall the exact mobility is the Rotne-Prager-Blake series:
 * (mu - 1 - c1 eps)/eps^3 = 1/8 par, 1/2 perp, and what order 3 leaves is
 * Faxen's -45/256 eps^4 (par) and -135/256 eps^4 (perp, Brenner's sum:
 * wall_exact.h).  The tolerances are the next term, O(eps) relative, plus
 * the solver's rounding (1e-15) over eps^3 or eps^4. */
START_TEST(test_far_field_wall)
{
	static const double c3[2] = { 1.0 / 8, 1.0 / 2 };
	static const double c4[2] = { -45.0 / 256, -135.0 / 256 };

	for (int dir = 0; dir < 2; dir++) {
		double h = 100, e = 1 / h;
		mob_cresult r;
		double mu, o3;

		ck_assert_int_eq(mob_exact_mobility_e(dir, h, &WALL, &r), 0);
		mu = 1 + creal(r.val);
		o3 = mob_order_wall_mobility(dir, e, 3);
		ck_assert(tol_check("eps^3 coefficient",
				    (mu - 1 - mob_wall_coefficient(dir) * e) / (e * e * e),
				    c3[dir], 0, 0, 2 * e));
		ck_assert(tol_check("eps^4 coefficient", (mu - o3) / (e * e * e * e),
				    c4[dir], 0, 0, 2 * e + 1e-6));
	}
}
END_TEST

/* The rbc membrane far away (z0 = 100 R, 1e3 R) at frequencies through
 * its features: the exact correction differs from first order by O(eps^3)
 * and from order 3 by O(eps^4) (bounded by the wall's coefficients, 1/2
 * and 135/256, since each kernel lies between the wall and nothing). */
START_TEST(test_far_field_membrane)
{
	static const double hs[] = { 100, 1000 };
	static const double f[] = { 1, 1e3, 1e5, 1e7 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 2; i++)
			for (size_t j = 0; j < 4; j++) {
				mob_params p = mob_params_default();
				mob_mobility m1, m3;
				mob_groups g;
				mob_exact_kernels k;
				mob_cresult r;
				double e = 1 / hs[i], w = 2 * M_PI * f[j];

				p.z0 = hs[i] * p.R;
				mob_groups_at(&p, w, 0, &g);
				mob_exact_kernels_of(&g, &k);
				ck_assert_int_eq(mob_exact_mobility_e(dir, hs[i], &k, &r), 0);
				ck_assert_int_eq(mob_model_mobility(&p, dir, w, MOB_STEADY, &m1), 0);
				ck_assert_int_eq(mob_model_mobility(&p, dir, w,
					mob_model_with_order(MOB_STEADY, 3), &m3), 0);
				ck_assert(cabs(r.val - m1.total.val) <= 0.6 * e * e * e);
				ck_assert(cabs(r.val - m3.total.val) <= 0.6 * e * e * e * e
					  + 1e-14);
			}
}
END_TEST


/* The presets at height h and frequency f (Hz). */
static mob_params preset(int which, double h)
{
	mob_params p = mob_params_default();

	if (which == 1) {	/* guv: ks = 0, ka = 0.24 N/m, kb = 20 kT */
		p.ks = 0;
		p.ka = 0.24;
		p.kb = 20 * MOB_KB * p.T;
	} else if (which == 2) {	/* wall */
		p.ks = p.ka = p.kb = INFINITY;
	}
	p.z0 = h * p.R;
	return p;
}

static void kernels_at_f(const mob_params *p, double f, mob_exact_kernels *k)
{
	mob_exact_kernels_at(p, 2 * M_PI * f, k);
}

/* Order 5 less its second reflection (the eps^4 products): one reflection,
 * Delta mu/mu0 at f. */
static double complex order5_one_reflection(const mob_params *p, int dir,
					    double f)
{
	static const char *parts[] = { "shear", "bending" };
	mob_mobility m5;
	mob_groups g;
	double complex d;

	ck_assert_int_eq(mob_model_mobility(p, dir, 2 * M_PI * f,
		mob_model_with_order(MOB_STEADY, 5), &m5), 0);
	d = m5.total.val;
	mob_groups_at(p, 2 * M_PI * f, 0, &g);
	for (size_t i = 0; i < 2; i++) {
		mob_cresult two;

		ck_assert_int_eq(mob_order_second_reflection_e((mob_dir)dir,
			parts[i], &g, &two), 0);
		d -= g.ratio * two.val;
	}
	return d;
}

/* Second route for the membrane matrix: the solver's single reflection of
 * the uniform traction equals order 5 of order.h without its second
 * reflection (Faxen at both ends, one reflection; first order of parts.h
 * plus the eps^3 and eps^5 terms),
 * which integrates the same kernels in one dimension by another
 * quadrature (checked against Arb there).  Both are good to ~1e-13; the
 * tolerance 1e-11 allows the solver's floor (exact.c). */
START_TEST(test_first_reflection_is_order5)
{
	static const double hs[] = { 1.54, 3, 20 };
	static const double f[] = { 1e-2, 1e2, 1e4, 1e6, 1e9 };

	for (int dir = 0; dir < 2; dir++)
		for (int which = 0; which < 3; which++)
			for (size_t i = 0; i < 3; i++) {
				mob_exact_geom *g;

				ck_assert_int_eq(mob_exact_geom_new(hs[i], dir, 4, &g), 0);
				for (size_t j = 0; j < 5; j++) {
					mob_params p = preset(which, hs[i]);
					mob_exact_kernels k;
					double complex d, one;
					char what[80];

					kernels_at_f(&p, f[j], &k);
					ck_assert_int_eq(mob_exact_first_reflection(g, &k, &d), 0);
					one = order5_one_reflection(&p, dir, f[j]);
					snprintf(what, sizeof what, "%s preset %d h=%g f=%g",
						 dir ? "perp" : "par", which, hs[i], f[j]);
					ck_assert(tol_check(what, creal(d), creal(one),
							    0, 0, 1e-11));
					ck_assert(tol_check(what, cimag(d), cimag(one),
							    0, 0, 1e-11));
				}
				mob_exact_geom_free(g);
			}
}
END_TEST

/* Every preset is passive at every frequency (Re mu > 0; Im Delta mu >=
 * 0 in the e^{+i omega t} convention), lies between the wall and the free
 * sphere in its real part, and err stays below 1e-8.  beta and beta_b
 * from 1e-6 to 1e6: f spans 1e-7..1e9 Hz at rbc's h = 1.53. */
START_TEST(test_passive_everywhere)
{
	static const double hs[] = { 1.1, 1.53, 4 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < 3; i++) {
			mob_exact_ctx c;
			mob_result w;

			ck_assert_int_eq(mob_exact_ctx_init(&c, dir, hs[i]), 0);
			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, hs[i], &w), 0);
			for (int which = 0; which < 2; which++)
				for (double f = 1e-7; f <= 1.1e9; f *= 10) {
					mob_params p = preset(which, hs[i]);

					ck_assert(physics_exact_bounded(
						which ? "guv" : "rbc", &c, &p, f,
						w.val));
				}
			mob_exact_ctx_free(&c);
		}
}
END_TEST

/* The fast route (L D L^T without pivoting, each node's triangle cut at
 * 1e-18) against the reference route (degree L + 8, finer quadratures,
 * the pivoted LU) over the kernels' whole range, beta and beta_b from
 * 1e-6 to 1e6 and two viscous (complex) groups: the two agree within
 * the sum of their errs, so the factorisation without pivoting holds
 * where the real part of the matrix is least dominant (a soft membrane
 * near contact) as where the membrane is hard.  At h = 1.1 and 3, both
 * directions (~0.6 s; under MOBSH_SKIP_HEAVY h = 3 alone). */
START_TEST(test_fast_matches_reference)
{
	static const double hs[] = { 3, 1.1 };
	static const double scale[] = { 1e-6, 1e-2, 1, 1e2, 1e6 };
	static const double complex viscous[][2] = {
		{ 1 - 2 * I, 0.5 - 0.1 * I }, { 1e-3 - 10 * I, 20 - 1e3 * I }
	};
	int nh = getenv("MOBSH_SKIP_HEAVY") ? 1 : 2;

	for (int ih = 0; ih < nh; ih++)
		for (int dir = 0; dir < 2; dir++) {
			mob_exact_ctx fast, ref;

			ck_assert_int_eq(mob_exact_ctx_init(&fast, dir, hs[ih]), 0);
			ck_assert_int_eq(mob_exact_ctx_init_reference(&ref, dir, hs[ih]), 0);
			for (int i = 0; i < 5 * 5 + 2; i++) {
				mob_exact_kernels k = WALL;
				mob_cresult a, b;
				char what[96];

				if (i < 25) {
					k.beta = k.beta_t = scale[i / 5];
					k.beta_b = scale[i % 5];
				} else {
					k.beta = viscous[i - 25][0];
					k.beta_t = viscous[i - 25][1];
					k.beta_b = 3;
				}
				ck_assert_int_eq(mob_exact_delta_e(&fast, &k, &a), 0);
				ck_assert_int_eq(mob_exact_delta_e(&ref, &k, &b), 0);
				snprintf(what, sizeof what, "%s h=%g kernels %d: re",
					 dir ? "perp" : "par", hs[ih], i);
				ck_assert(tol_check(what, creal(a.val), creal(b.val), a.err_re,
						    0, a.err_re + b.err_re));
				snprintf(what, sizeof what, "%s h=%g kernels %d: im",
					 dir ? "perp" : "par", hs[ih], i);
				ck_assert(tol_check(what, cimag(a.val), cimag(b.val), a.err_im,
						    0, a.err_im + b.err_im));
			}
			mob_exact_ctx_free(&fast);
			mob_exact_ctx_free(&ref);
		}
}
END_TEST

/* omega -> 0: every membrane is a hard wall (each kernel tends to 1,
 * parts.h); omega -> inf: it is invisible.  With beta and beta_b at most
 * 1e-8 the first-order distance to the wall is ~ beta ln beta, with both
 * at least 1e8 the correction itself ~ 1/beta; 1e-5 bounds both. */
START_TEST(test_frequency_limits)
{
	for (int dir = 0; dir < 2; dir++) {
		mob_params p = preset(0, 1.53);
		mob_exact_ctx c;
		mob_exact_kernels k;
		mob_cresult lo, hi;
		mob_result w;
		mob_groups g;

		ck_assert_int_eq(mob_exact_ctx_init(&c, dir, 1.53), 0);
		ck_assert_int_eq(mob_wall_exact_mobility_e(dir, 1.53, &w), 0);
		mob_groups_at(&p, fmin(mob_omega_from_beta(&p, 1e-8),
				       mob_omega_from_beta_b(&p, 1e-8)), 0, &g);
		mob_exact_kernels_of(&g, &k);
		ck_assert_int_eq(mob_exact_delta_e(&c, &k, &lo), 0);
		ck_assert(fabs(1 + creal(lo.val) - w.val) < 1e-5);
		mob_groups_at(&p, fmax(mob_omega_from_beta(&p, 1e8),
				       mob_omega_from_beta_b(&p, 1e8)), 0, &g);
		mob_exact_kernels_of(&g, &k);
		ck_assert_int_eq(mob_exact_delta_e(&c, &k, &hi), 0);
		ck_assert(cabs(hi.val) < 1e-5);
		mob_exact_ctx_free(&c);
	}
}
END_TEST

/* The tabulation of Re Delta mu(omega) (exact_table.c) against the solver
 * between its nodes, for the rbc set: within its err (and 1e-9). */
START_TEST(test_table_interpolates)
{
	mob_params p = mob_params_default();

	for (int dir = 0; dir < 2; dir++) {
		mob_exact_table t;
		mob_exact_ctx c;

		ck_assert_int_eq(mob_exact_table_build(&p, dir, &t), 0);
		ck_assert_int_eq(mob_exact_ctx_init(&c, dir, p.z0 / p.R), 0);
		ck_assert(t.err < 1e-9);
		for (double f = 0.37; f < 1e10; f *= 13.7) {
			mob_exact_kernels k;
			mob_cresult r;

			kernels_at_f(&p, f, &k);
			ck_assert_int_eq(mob_exact_delta_e(&c, &k, &r), 0);
			ck_assert(fabs(mob_exact_table_re(&t, 2 * M_PI * f) -
				       creal(r.val)) <= t.err + r.err_re);
		}
		mob_exact_ctx_free(&c);
		mob_exact_table_free(&t);
	}
}
END_TEST

/* Far away (z0 = 100 R, eps = 0.01) the exact MSD through the FDT of the
 * table is first order's exact time domain (timedomain.h) to O(eps^3):
 * Delta and alpha within eps^3 (the eps^3 coefficient is at most 1/2,
 * the FDT's tolerance 1e-9). */
START_TEST(test_table_msd_far_field)
{
	mob_params p = mob_params_default();

	p.z0 = 100 * p.R;
	for (int dir = 0; dir < 2; dir++) {
		mob_exact_table t;

		ck_assert_int_eq(mob_exact_table_build(&p, dir, &t), 0);
		for (double time = 1e-7; time < 10; time *= 10) {
			mob_result ratio, alpha;
			mob_msd m;

			ck_assert_int_eq(mob_exact_table_msd_e(&t, time, 1e-9,
							       1e-9, &ratio,
							       &alpha), 0);
			ck_assert_int_eq(mob_model_msd(&p, dir, time, MOB_BEND_EXACT,
						       MOB_STEADY, &m), 0);
			ck_assert(fabs((1 - ratio.val) - m.delta.val) <= 1e-6);
			ck_assert(fabs(alpha.val - m.alpha.val) <= 1e-6);
		}
		mob_exact_table_free(&t);
	}
}
END_TEST

/* One cache serves two sets of different z0/R in turn (a figure with
 * two curves): every value through it equals the uncached one bit for
 * bit (the same context, so the same arithmetic), and a set never gets
 * the other set's projections. */
START_TEST(test_cache_keys_on_h)
{
	mob_params a = mob_params_default(), b = a;
	mob_exact_cache *cache;

	b.z0 = 3 * b.R;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int pass = 0; pass < 2; pass++)
		for (int dir = 0; dir < 2; dir++)
			for (int s = 0; s < 2; s++) {
				const mob_params *p = s ? &b : &a;
				double omega = 2 * M_PI * 1e3;
				mob_mobility with, without;

				ck_assert_int_eq(mob_model_mobility_cached(
					p, dir, omega, MOB_STEADY_EXACT, cache, &with), 0);
				ck_assert_int_eq(mob_model_mobility(
					p, dir, omega, MOB_STEADY_EXACT, &without), 0);
				ck_assert(with.total.val == without.total.val);
				ck_assert(with.total.err_re == without.total.err_re);
			}
	mob_exact_cache_free(cache);
}
END_TEST

/* The commands' route (mob_model_msd_cached at order=exact, the table
 * kept in a cache) far away: z0 = 100 R (eps = 0.01) gives first order's
 * time domain within eps^3 (the eps^3 coefficient is at most 1/2, the
 * FDT's tolerance 1e-8 relative), with an err below 1e-7 (the table's
 * ~1e-10 plus the FDT's). */
START_TEST(test_model_msd_far_field)
{
	mob_params p = mob_params_default();
	mob_exact_cache *cache;

	p.z0 = 100 * p.R;
	ck_assert_int_eq(mob_exact_cache_new(&cache), 0);
	for (int dir = 0; dir < 2; dir++)
		for (double time = 1e-7; time < 10; time *= 10) {
			mob_msd e;

			ck_assert(physics_exact_msd_is_first_order(
				"far field", &p, dir, time, cache, 1e-6, &e));
			ck_assert(e.delta.err < 1e-7 && e.alpha.err < 1e-7);
			ck_assert(fabs(e.msd / e.msd_bulk - (1 - e.delta.val)) <
				  1e-15);
		}
	mob_exact_cache_free(cache);
}
END_TEST

/* The wall preset at order=exact: a hard wall's Delta mu does not depend
 * on omega, so MSD/(2 D0 t) is the constant mu/mu0 of Brenner and
 * O'Neill (wall_exact.h, good to 1e-12 and 1e-10; the solver to 1e-8, as
 * test_wall) and alpha is 1, at every t. */
START_TEST(test_wall_msd)
{
	static const double h[] = { 1.2, 1.53, 4 };

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof h / sizeof h[0]; i++) {
			mob_params p = preset(2, h[i]);
			mob_result w;

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, h[i], &w), 0);
			for (double time = 1e-6; time < 1e2; time *= 100) {
				mob_msd e;
				double ratio;

				ck_assert_int_eq(mob_model_msd(&p, dir, time,
					MOB_BEND_EXACT, MOB_STEADY_EXACT, &e), 0);
				ratio = e.msd / e.msd_bulk;
				ck_assert(fabs(ratio - w.val) <= 1e-8 * w.val);
				ck_assert(fabs(ratio - w.val) <=
					  e.delta.err + w.err);
				ck_assert(e.alpha.val == 1);
				ck_assert(fabs(e.msd_wall / e.msd_bulk - w.val) <=
					  1e-14);
			}
		}
}
END_TEST

static Suite *exact_suite(void)
{
	Suite *s = suite_create("exact");
	TCase *tc = tcase_create("exact");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_wall);
	tcase_add_test(tc, test_refuses_near_contact);
	tcase_add_test(tc, test_invisible);
	tcase_add_test(tc, test_far_field_wall);
	tcase_add_test(tc, test_far_field_membrane);
	tcase_add_test(tc, test_first_reflection_is_order5);
	tcase_add_test(tc, test_passive_everywhere);
	tcase_add_test(tc, test_fast_matches_reference);
	tcase_add_test(tc, test_frequency_limits);
	tcase_add_test(tc, test_table_interpolates);
	tcase_add_test(tc, test_table_msd_far_field);
	tcase_add_test(tc, test_cache_keys_on_h);
	tcase_add_test(tc, test_model_msd_far_field);
	tcase_add_test(tc, test_wall_msd);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(exact_suite());
}
