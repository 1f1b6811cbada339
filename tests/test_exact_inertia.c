/* test_exact_inertia.c - the time domain of the exact solver with fluid
 * inertia (exact_unsteady.h, stage 4): the table against the solvers it
 * tabulates, its inertial part against first order far from the
 * membrane, the hard wall's long-time tail, the VACF against the
 * derivative of the MSD's rate, and each membrane part's own table (the
 * vacf's part columns) against first order far away and against the set
 * that has that part alone.  Each table costs 3-6 s of solves at
 * the rbc set: all but the refusals and the wall at 10R are heavy
 * (MOBSH_SKIP_HEAVY leaves them out). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact_unsteady.h"
#include "model.h"
#include "params.h"
#include "check_run.h"

/* The rbc set's perp table, built once for the tests that read it. */
static const mob_exact_inertia_table *rbc_perp(void)
{
	static mob_exact_inertia_table t;
	static int built;

	if (!built) {
		mob_params p = mob_params_default();

		ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PERP, &t),
				 GSL_SUCCESS);
		built = 1;
	}
	return &t;
}

/* What the unsteady reflection does not have is refused before any
 * solve: no fluid density, tension, surface viscosity, a power law. */
START_TEST(test_refuses)
{
	mob_params p = mob_params_default();
	mob_exact_inertia_table t;

	p.rho = 0;
	ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PERP, &t),
			 GSL_EDOM);
	p = mob_params_default();
	p.tension = 1e-5;
	ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PERP, &t),
			 GSL_EDOM);
	p = mob_params_default();
	p.etas = 1e-9;
	ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PAR, &t),
			 GSL_EDOM);
	p = mob_params_default();
	p.ksexp = 0.3;
	ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PAR, &t),
			 GSL_EUNIMPL);
	/* a part the solver does not know (else the steady table's EDOM
	 * would read as a wall's and the whole membrane's constant come) */
	p = mob_params_default();
	ck_assert_int_eq(mob_exact_inertia_table_build_part(&p, MOB_PERP,
							    "tension", &t),
			 GSL_EDOM);
}
END_TEST

/* Between its nodes (at points no node hits, over every decade) the
 * table is the steady solver plus the unsteady solver's difference: Re
 * Delta mu_u of mob_exact_unsteady_delta_e within the table's err plus
 * the solver's own (observed 1e-13 against err ~1e-9). */
START_TEST(test_table_is_the_solver)
{
	const mob_exact_inertia_table *t = rbc_perp();
	mob_params p = mob_params_default();
	double h = p.z0 / p.R;

	for (double u = t->d.u_lo + 0.37; u < t->d.u_hi; u += 0.83) {
		double w = pow(10, u), err, tab;
		mob_exact_kernels k;
		mob_cresult a;

		mob_exact_kernels_at(&p, w, &k);
		ck_assert_int_eq(mob_exact_unsteady_delta_e(
					 MOB_PERP, h, mob_sigma(&p, w) / h, 1,
					 &k, &a),
				 GSL_SUCCESS);
		tab = mob_exact_inertia_re(t, w, &err);
		ck_assert_msg(fabs(tab - creal(a.val)) <= err + a.err_re,
			      "omega %g: table %.12g, solver %.12g (err %g)", w,
			      tab, creal(a.val), err + a.err_re);
	}
}
END_TEST

/* Far from the membrane (z0 = 30R, eps = 1/30) the inertial part of the
 * membrane's MSD, R_d = ratio(unsteady) - ratio(steady), is first
 * order's (model.h's unsteady and steady MSDs, a different route: the
 * point force's closed forms and their FDT) up to the finite size's
 * relative eps^2: measured 1.3 eps^2 at z0 = 10R and 30R; 3 eps^2 bounds
 * it, and a wrong bulk or sign in d would miss by O(1). */
START_TEST(test_inertial_part_is_first_order_far)
{
	mob_params p = mob_params_default();
	mob_exact_inertia_table t;
	mob_exact_table s;
	double eps;

	p.z0 = 30 * p.R;
	eps = p.R / p.z0;
	ck_assert_int_eq(mob_exact_inertia_table_build(&p, MOB_PERP, &t),
			 GSL_SUCCESS);
	ck_assert_int_eq(mob_exact_table_build(&p, MOB_PERP, &s), GSL_SUCCESS);
	for (double tt = 1e-6; tt < 1.1; tt *= 100) {
		mob_result ru, qu, rs, as;
		mob_msd mu, ms;
		double rb, exact, first;

		mob_exact_inertia_msd_rate_e(&t, tt, 1e-8, &ru, &qu);
		mob_exact_table_msd_e(&s, tt, 1e-8, 1e-8, &rs, &as);
		mob_model_msd(&p, MOB_PERP, tt, MOB_BEND_EXACT, MOB_UNSTEADY,
			      &mu);
		mob_model_msd(&p, MOB_PERP, tt, MOB_BEND_EXACT, MOB_STEADY, &ms);
		rb = mu.msd_bulk / (2 * mob_D0(&p) * tt);
		exact = ru.val - (rs.val - 1);
		first = (1 - mu.delta.val - rb) + ms.delta.val;
		ck_assert_msg(fabs(exact - first) <=
				      3 * eps * eps * fabs(first) + ru.err +
					      rs.err,
			      "t %g: R_d exact %.9g, first order %.9g", tt,
			      exact, first);
	}
	mob_exact_inertia_table_free(&t);
	mob_exact_table_free(&s);
}
END_TEST

/* Each part's own VACF with inertia (its kernels alone in the steady
 * table and in both solvers of d: the vacf's part columns) far from the
 * membrane (z0 = 30R, eps = 1/30) is first order's unsteady part (the
 * point force's closed forms through the FDT of their slopes: another
 * route) up to the finite size's next order: a part is an eps-sized
 * correction whose next terms are eps^3, relative eps^2 (measured 0.8
 * eps^2 for both parts, perp); 3 eps^2 bounds it, as
 * test_vacf_far_field does for the steady parts.  Inertia moves the
 * shear part 6-fold at 1 us here (0.90 steady, 0.14 with it), so a part
 * without its own inertial difference misses by O(1); the values stay
 * of one sign over 1 us to 1 s (no zero crossing to make the relative
 * bound vacuous). */
START_TEST(test_parts_are_first_order_far)
{
	mob_params p = mob_params_default();
	mob_exact_inertia_table t[MOB_MAX_PARTS];
	double eps, T_s;
	int n, ok = 1;
	const mob_part *parts = mob_parts(MOB_PERP, &n);

	p.z0 = 30 * p.R;
	eps = p.R / p.z0;
	T_s = mob_T_s(&p);	/* first order's scaled = -phi T_s/D0 */
	for (int i = 0; i < n; i++)
		ck_assert_int_eq(mob_exact_inertia_table_build_part(
					 &p, MOB_PERP, parts[i].name, &t[i]),
				 GSL_SUCCESS);
	for (double tt = 1e-6; tt < 1.1; tt *= 100) {
		mob_vacf f;

		ck_assert_int_eq(mob_model_vacf_of(&p, MOB_PERP, tt,
						   MOB_BEND_EXACT,
						   MOB_UNSTEADY, &f),
				 GSL_SUCCESS);
		for (int i = 0; i < n; i++) {
			double first = -f.scaled_part[i] / T_s;
			mob_result phi;

			mob_exact_inertia_vacf_e(&t[i], tt, 1e-8, &phi);
			if (!(fabs(phi.val - first) <=
			      3 * eps * eps * fabs(first) + phi.err)) {
				printf("t %g %s: exact %.9g, first order %.9g (%.2g eps^2)\n",
				       tt, parts[i].name, phi.val, first,
				       fabs(phi.val / first - 1) / (eps * eps));
				fflush(stdout);
				ok = 0;
			}
		}
	}
	for (int i = 0; i < n; i++)
		mob_exact_inertia_table_free(&t[i]);
	ck_assert_msg(ok, "a part's VACF with inertia is not first order's far away");
}
END_TEST

/* A part alone is the whole membrane of a set that has only it: the
 * bending part of the rbc set is the membrane of the set with ks = ka =
 * 0, its shear part that of the set with kb = 0 (an absent modulus is a
 * kernel of 0, as a dropped one).  The tables differ (the reduced set's
 * span and nodes follow its own rates), so they agree within their errs
 * and no closer: the value at omega within the two tables' err, the
 * VACF within the two FDTs' err.  At z0 = 1.53R, where the parts interact
 * most (the total is not their sum), a part that kept the other kernels
 * in either solver, or the whole membrane's inertial difference, misses
 * by O(1). */
START_TEST(test_part_alone_is_a_set_of_it)
{
	static const struct {
		const char *part;
		double ks, ka, kb;	/* NAN: the rbc value */
	} cases[] = {
		{ "bending", 0, 0, NAN },
		{ "shear", NAN, NAN, 0 },
	};
	int ok = 1;

	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
		mob_params p = mob_params_default(), q = p;
		mob_exact_inertia_table tp, tq;

		if (!isnan(cases[c].ks)) {
			q.ks = cases[c].ks;
			q.ka = cases[c].ka;
		}
		if (!isnan(cases[c].kb))
			q.kb = cases[c].kb;
		ck_assert_int_eq(mob_exact_inertia_table_build_part(
					 &p, MOB_PERP, cases[c].part, &tp),
				 GSL_SUCCESS);
		ck_assert_int_eq(mob_exact_inertia_table_build(&q, MOB_PERP, &tq),
				 GSL_SUCCESS);
		for (double u = -1.37; u < tp.d.u_hi; u += 1.9) {
			double w = pow(10, u), ep, eq;
			double a = mob_exact_inertia_re(&tp, w, &ep);
			double b = mob_exact_inertia_re(&tq, w, &eq);

			if (!(fabs(a - b) <= ep + eq)) {
				printf("%s omega %g: part %.12g, set of it %.12g (err %g)\n",
				       cases[c].part, w, a, b, ep + eq);
				fflush(stdout);
				ok = 0;
			}
		}
		for (double tt = 1e-6; tt < 1.1e-2; tt *= 100) {
			mob_result a, b;

			mob_exact_inertia_vacf_e(&tp, tt, 1e-8, &a);
			mob_exact_inertia_vacf_e(&tq, tt, 1e-8, &b);
			if (!(fabs(a.val - b.val) <= a.err + b.err)) {
				printf("%s t %g: part %.12g, set of it %.12g (err %g)\n",
				       cases[c].part, tt, a.val, b.val,
				       a.err + b.err);
				fflush(stdout);
				ok = 0;
			}
		}
		mob_exact_inertia_table_free(&tp);
		mob_exact_inertia_table_free(&tq);
	}
	ck_assert_msg(ok, "a part alone is not the set of it alone");
}
END_TEST

/* Near a hard wall the bulk's sqrt(omega) term cancels (Felderhof 2005):
 * the MSD ratio approaches the wall's steady mobility like 1/t, not like
 * the free sphere's t^(-1/2).  The deviation falls by ~100 over two
 * decades of t (t^(-1/2) would give 10): between 30 and 300 is asked,
 * and the deviation at the longer time must exceed its err.  At z0 = 10R
 * (the cheapest table, ~2 s natively: small degree L) it is the one test
 * of the table's build that the sanitizer pass runs. */
START_TEST(test_wall_tail_cancels)
{
	mob_params p = mob_params_default();
	mob_model_kind exact_u = MOB_UNSTEADY_EXACT;
	mob_exact_cache *cache;
	double dev[2], t0 = 1e-4;

	p.ks = p.ka = p.kb = INFINITY;	/* a hard wall */
	p.z0 = 10 * p.R;
	ck_assert_int_eq(mob_exact_cache_new(&cache), GSL_SUCCESS);
	for (int i = 0; i < 2; i++) {
		double tt = t0 * pow(100, i), w = mob_model_wall_mobility(
			&p, MOB_PERP, MOB_STEADY_EXACT);
		mob_msd m;

		mob_model_msd_cached(&p, MOB_PERP, tt, MOB_BEND_EXACT, exact_u,
				     cache, &m);
		dev[i] = fabs(m.msd / (2 * mob_D0(&p) * tt) - w);
		ck_assert_msg(dev[i] > m.err / (2 * mob_D0(&p) * tt),
			      "t %g: deviation %g within its err", tt, dev[i]);
	}
	ck_assert_msg(dev[0] / dev[1] > 30 && dev[0] / dev[1] < 300,
		      "deviation %g at %g s, %g at 100x: falls %g-fold", dev[0],
		      t0, dev[1], dev[0] / dev[1]);
	mob_exact_cache_free(cache);
}
END_TEST

/* phi/D0 = d rate/dt (phi = MSD''/2): the VACF's slope route against a
 * central difference of the MSD's rate from the same table (steps 1e-3
 * and 2e-3 of t; their difference bounds the truncation, the rates' err
 * over the step the rounding). */
START_TEST(test_vacf_is_rate_derivative)
{
	const mob_exact_inertia_table *t = rbc_perp();

	for (double tt = 1e-7; tt < 1e-2; tt *= 100) {
		double d[2], e = 0;
		mob_result phi;

		for (int k = 0; k < 2; k++) {
			double hstep = 1e-3 * (k + 1);
			mob_result r1, q1, r2, q2;

			mob_exact_inertia_msd_rate_e(t, tt * (1 + hstep), 1e-10,
						     &r1, &q1);
			mob_exact_inertia_msd_rate_e(t, tt * (1 - hstep), 1e-10,
						     &r2, &q2);
			d[k] = (q1.val - q2.val) / (2 * hstep * tt);
			e = fmax(e, (q1.err + q2.err) / (2 * hstep * tt));
		}
		mob_exact_inertia_vacf_e(t, tt, 1e-8, &phi);
		ck_assert_msg(fabs(phi.val - d[0]) <=
				      phi.err + e + 2 * fabs(d[1] - d[0]),
			      "t %g: phi/D0 %.10g, d rate/dt %.10g (err %g + %g)",
			      tt, phi.val, d[0], phi.err, e);
	}
}
END_TEST

static Suite *suite(void)
{
	Suite *s = suite_create("exact_inertia");
	TCase *tc = tcase_create("exact_inertia");
	const char *skip = getenv("MOBSH_SKIP_HEAVY");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_refuses);
	tcase_add_test(tc, test_wall_tail_cancels);
	suite_add_tcase(s, tc);
	if (!(skip && *skip)) {
		TCase *hv = tcase_create("heavy");

		tcase_set_timeout(hv, 600);
		tcase_add_test(hv, test_table_is_the_solver);
		tcase_add_test(hv, test_inertial_part_is_first_order_far);
		tcase_add_test(hv, test_vacf_is_rate_derivative);
		tcase_add_test(hv, test_parts_are_first_order_far);
		tcase_add_test(hv, test_part_alone_is_a_set_of_it);
		suite_add_tcase(s, hv);
	}
	return s;
}

int main(void)
{
	return mob_check_run(suite());
}
