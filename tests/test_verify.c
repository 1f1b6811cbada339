/* test_verify.c - verify (src/scene/verify.c) against deliberately
 * perturbed fast paths: each perturbation is one of the defects of issue
 * 14 that the old verify could not see (the fast path's own groups, bulk
 * and PSD formula fed to the references; msd never compared), and verify
 * must report values above their estimate for it, while the unperturbed
 * path passes.  And the reference PSD of refrows.c, derived there from
 * the FDT, keeps equipartition: 2 int_0^inf S df = kB T/K. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "model.h"
#include "parts.h"
#include "quantity.h"
#include "reference.h"
#include "steady.h"
#include "verify.h"
#include "guard.h"
#include "check_run.h"

static mob_request request(mob_quantity q, mob_dir dir, mob_model_kind model,
			   double lo, double hi, long n)
{
	mob_request rq = { 0 };

	rq.q = q;
	rq.dir = dir;
	rq.model = model;
	rq.bending = MOB_BEND_EXACT;
	rq.axis = q == MOB_Q_MSD || q == MOB_Q_VACF ? MOB_AX_T : MOB_AX_F;
	rq.range = (mob_range){ lo, hi, n, 0, NULL };
	rq.K = mob_params_default().K;
	return rq;
}

/* Runs verify with the given fast row; its table goes to a scratch file.
 * Returns how many values were above their estimate. */
static long verify_above(const mob_params *p, const mob_request *rq,
			 mob_row_fn row)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);
	mob_verify_summary sum;
	FILE *out = tmpfile();
	int st;

	ck_assert_ptr_nonnull(out);
	ck_assert_ptr_nonnull(qd->ref_row);
	st = mob_verify_run_with(p, rq, row ? row : qd->row, qd->ref_row, out,
				 MOB_FMT_TSV, 10, 1, NULL, &sum);
	fclose(out);
	ck_assert_msg(st == 0, "verify failed: %s", sum.message);
	ck_assert_int_gt(sum.values, 0);
	return sum.above;
}

/* ---- the perturbations ------------------------------------------------- */

/* The steady mobility with beta_b 16 ulp too large (16 eps relative): the
 * kind of error of a group's rounding, which the references must not
 * share. */
static int row_beta_b_rounded(const mob_params *p, const mob_request *rq,
			      double x, double *row)
{
	const mob_quantity_desc *qd = mob_quantity_of(MOB_Q_MOBILITY);
	double ratio = mob_ratio(p);
	mob_cresult b;
	int st = qd->row(p, rq, x, row);

	if (st)
		return st;
	st = rq->dir == MOB_PAR
		? mob_steady_par_bending_e(row[3] * (1 + 16 * MOB_EPS), &b)
		: mob_steady_perp_bending_e(row[3] * (1 + 16 * MOB_EPS), &b);
	row[9] += ratio * creal(b.val) - row[7];
	row[10] += ratio * cimag(b.val) - row[8];
	row[7] = ratio * creal(b.val);
	row[8] = ratio * cimag(b.val);
	return st;
}

/* The PSD with the bulk formed as 1 + (x - 1), the defect of item 1. */
static int row_bulk_cancelled(const mob_params *p, const mob_request *rq,
			      double x, double *row)
{
	const mob_quantity_desc *qd = mob_quantity_of(MOB_Q_PSD);
	double omega = 2 * M_PI * x;
	mob_mobility m;
	int st = qd->row(p, rq, x, row);

	if (!st)
		st = mob_model_mobility(p, rq->dir, omega, rq->model, &m);
	if (st)
		return st;
	row[1] = mob_model_psd_of(p, omega, rq->K, 1 + m.bulk + m.total.val);
	return GSL_SUCCESS;
}

/* The MSD 1e-13 too large (relative). */
static int row_msd_off(const mob_params *p, const mob_request *rq, double t,
		       double *row)
{
	int st = mob_quantity_of(MOB_Q_MSD)->row(p, rq, t, row);

	row[1] *= 1 + 1e-13;
	return st;
}

/* ---- tests ------------------------------------------------------------- */

/* (b) of the issue: the row omega = 628318530.7179599 of f=1e-4..1e13
 * n=35, where the old verify fed the references the fast beta_b. */
START_TEST(test_catches_beta_b_rounding)
{
	mob_params p = mob_params_default();
	mob_request rq = request(MOB_Q_MOBILITY, MOB_PAR, MOB_STEADY, 1e-4,
				 1e13, 35);

	ck_assert_int_gt(verify_above(&p, &rq, row_beta_b_rounded), 0);
	/* the fast path's own err covers the rounding of its groups */
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
	rq.dir = MOB_PERP;
	ck_assert_int_gt(verify_above(&p, &rq, row_beta_b_rounded), 0);
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
}
END_TEST

START_TEST(test_mobility_unperturbed_passes)
{
	mob_params p = mob_params_default();
	mob_request rq = request(MOB_Q_MOBILITY, MOB_PAR, MOB_STEADY, 1, 1e9,
				 21);

	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
	rq.dir = MOB_PERP;
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
	rq.model = MOB_UNSTEADY;
	rq.range.n = 4;
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
}
END_TEST

/* (a): the unsteady PSD above ~1 GHz. */
START_TEST(test_catches_bulk_cancellation)
{
	mob_params p = mob_params_default();
	mob_request rq = request(MOB_Q_PSD, MOB_PAR, MOB_UNSTEADY, 1e7, 1e12,
				 11);

	ck_assert_int_gt(verify_above(&p, &rq, row_bulk_cancelled), 0);
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
}
END_TEST

/* (c): msd itself is compared, not only delta and alpha. */
START_TEST(test_catches_msd_offset)
{
	mob_params p = mob_params_default();
	mob_request rq = request(MOB_Q_MSD, MOB_PERP, MOB_STEADY, 1e-7, 1, 4);

	ck_assert_int_gt(verify_above(&p, &rq, row_msd_off), 0);
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
}
END_TEST

START_TEST(test_psd_vacf_unperturbed_pass)
{
	mob_params p = mob_params_default();
	mob_request rq = request(MOB_Q_PSD, MOB_PERP, MOB_STEADY, 1, 1e9, 9);

	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
	rq = request(MOB_Q_VACF, MOB_PAR, MOB_STEADY, 1e-9, 1e2, 6);
	ck_assert_int_eq(verify_above(&p, &rq, NULL), 0);
}
END_TEST

/* A column of the reference row (psd or psd_bulk) as a function of f. */
typedef struct psd_ctx {
	mob_params p;
	mob_request rq;
	int col;
	int failed;
} psd_ctx;

static double ref_psd_at(double f, void *vctx)
{
	psd_ctx *c = vctx;
	double ref[MOB_MAX_COLUMNS], est[MOB_MAX_COLUMNS];

	if (f == 0)
		f = 1e-300;	/* S is continuous at 0 */
	if (mob_quantity_of(MOB_Q_PSD)->ref_row(&c->p, &c->rq, f, ref, est))
		c->failed = 1;
	return ref[c->col];
}

/* Equipartition: int S domega/(2 pi) over the whole line = 2 int_0^inf
 * S df = kB T/K, for the membrane's steady mobility (psd, both
 * directions) and for fluid inertia's bulk term (the unsteady model with
 * all moduli 0, whose membrane parts are exactly 0: the sign of its
 * sqrt(i)); the unsteady membrane's Arb integrals are too slow for a
 * quadrature over f.  1e-8: the quadrature's
 * tolerance, the PSD being exact to ~1e-16. */
START_TEST(test_ref_psd_equipartition)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);

	for (int k = 0; k < 3; k++) {
		psd_ctx c = { mob_params_default(), { 0 }, 1, 0 };
		gsl_function F = { ref_psd_at, &c };
		double want, got, abserr;

		c.rq = request(MOB_Q_PSD, (mob_dir)(k % 2),
			       k < 2 ? MOB_STEADY : MOB_UNSTEADY, 1, 1, 1);
		if (k == 2)
			c.p.ks = c.p.ka = c.p.kb = 0;
		want = MOB_KB * c.p.T / c.p.K;
		ck_assert_int_eq(gsl_integration_qagiu(&F, 0, 0, 1e-10, 2000, w,
						       &got, &abserr), 0);
		ck_assert_int_eq(c.failed, 0);
		ck_assert_msg(fabs(2 * got - want) <= 1e-8 * want,
			      "case %d: 2 int S df = %.12g, kB T/K = %.12g", k,
			      2 * got, want);
	}
	gsl_integration_workspace_free(w);
}
END_TEST

/* Each part's columns of the mobility and vacf tables carry that part:
 * the column named NAME.re, NAME.im (NAME.scaled) holds part NAME of the
 * part table, found by name, whatever the order of parts and columns.
 * The row and the model are the same double computation, so equal. */
START_TEST(test_part_columns_named_by_parts)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		int n;
		const mob_part *parts = mob_parts((mob_dir)d, &n);
		mob_request rm = request(MOB_Q_MOBILITY, (mob_dir)d, MOB_STEADY,
					 1e3, 1e3, 1);
		mob_request rv = request(MOB_Q_VACF, (mob_dir)d, MOB_STEADY,
					 1e-5, 1e-5, 1);
		double row_m[MOB_MAX_COLUMNS], row_v[MOB_MAX_COLUMNS];
		mob_mobility m;
		mob_vacf v;

		ck_assert_int_eq(mob_quantity_of(MOB_Q_MOBILITY)->row(&p, &rm, 1e3,
								      row_m), 0);
		ck_assert_int_eq(mob_quantity_of(MOB_Q_VACF)->row(&p, &rv, 1e-5,
								  row_v), 0);
		ck_assert_int_eq(mob_model_mobility(&p, (mob_dir)d, 2 * M_PI * 1e3,
						    MOB_STEADY, &m), 0);
		ck_assert_int_eq(mob_model_vacf(&p, (mob_dir)d, 1e-5,
						MOB_BEND_EXACT, &v), 0);
		ck_assert_int_eq(m.nparts, n);
		ck_assert_int_eq(v.nparts, n);
		for (int i = 0; i < n; i++) {
			char re[40], im[40], sc[40];
			int cre, cim, csc;

			snprintf(re, sizeof re, "%s.re", parts[i].name);
			snprintf(im, sizeof im, "%s.im", parts[i].name);
			snprintf(sc, sizeof sc, "%s.scaled", parts[i].name);
			cre = mob_series_column(&rm, re);
			cim = mob_series_column(&rm, im);
			csc = mob_series_column(&rv, sc);
			ck_assert_msg(cre >= 0 && cim >= 0 && csc >= 0,
				      "no columns for part %s", parts[i].name);
			ck_assert_msg(row_m[cre] == creal(m.part[i].val) &&
				      row_m[cim] == cimag(m.part[i].val),
				      "%s: the columns hold another part", re);
			ck_assert_msg(row_v[csc] == v.scaled_part[i],
				      "%s: the column holds another part", sc);
		}
	}
}
END_TEST

/* Row i of the reference part table is the twin of row i of the fast
 * one: same name and direction, and at the same groups the same value
 * within the fast part's err (steady, over 12 decades of beta) and the
 * same Delta within its err (time domain). */
START_TEST(test_ref_part_table_mirrors_fast)
{
	for (int d = 0; d < 2; d++) {
		int n, nr;
		const mob_part *fast = mob_parts((mob_dir)d, &n);
		const mob_ref_part *ref = mob_ref_parts((mob_dir)d, &nr);

		ck_assert_int_eq(n, nr);
		for (int i = 0; i < n; i++) {
			ck_assert_str_eq(fast[i].name, ref[i].name);
			ck_assert_int_eq(fast[i].dir, ref[i].dir);
			for (double x = 1e-6; x <= 1e6; x *= 100) {
				mob_groups g = { 1, 1 / x, 1 / x, 1 / x, x, 2 * x,
						 x, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
				arb_t b, bt, bb, sg, as, al, ab, is, il, ib, q;
				acb_t v;
				mob_cresult r;
				mob_td td;
				mob_ref_args a = { b, bt, bb, sg, as, al, ab,
						   is, il, ib, NULL, NULL, NULL,
						   NULL, NULL, NULL, NULL, 0 };

				arb_init(b); arb_init(bt); arb_init(bb);
				arb_init(sg); arb_init(as); arb_init(al);
				arb_init(ab); arb_init(is); arb_init(il);
				arb_init(ib); arb_init(q); acb_init(v);
				arb_set_d(b, g.beta); arb_set_d(bt, g.beta_t);
				arb_set_d(bb, g.beta_b); arb_zero(sg);
				/* time domain at t = 1: a = 1/T, inv = 1/T */
				arb_set_d(as, x); arb_set_d(al, x); arb_set_d(ab, x);
				arb_set_d(is, x); arb_set_d(il, x); arb_set_d(ib, x);
				ck_assert_int_eq(fast[i].steady(&g, &r), 0);
				ck_assert_int_eq(ref[i].steady(v, &a), 0);
				ck_assert(fabs(creal(r.val) -
					       arf_get_d(arb_midref(acb_realref(v)),
							 ARF_RND_NEAR)) <=
					  r.err_re + 1e-300);
				ck_assert(fabs(cimag(r.val) -
					       arf_get_d(arb_midref(acb_imagref(v)),
							 ARF_RND_NEAR)) <=
					  r.err_im + 1e-300);
				ck_assert_int_eq(fast[i].td(&g, 1, MOB_BEND_EXACT,
							    &td), 0);
				ck_assert_int_eq(ref[i].td(b, q, &a), 0);
				ck_assert(fabs(td.delta.val -
					       arf_get_d(arb_midref(b), ARF_RND_NEAR)) <=
					  td.delta.err + 2 * MOB_EPS * fabs(td.delta.val));
				arb_clear(b); arb_clear(bt); arb_clear(bb);
				arb_clear(sg); arb_clear(as); arb_clear(al);
				arb_clear(ab); arb_clear(is); arb_clear(il);
				arb_clear(ib); arb_clear(q); acb_clear(v);
			}
		}
	}
}
END_TEST

/* The reference rows (refrows.c) cover every part of the part table:
 * each part's columns of the mobility (steady and unsteady) and vacf
 * reference rows carry a bound est >= 0, not the exact-0 default of a
 * column no part filled, and the fast row lies within it.  Tolerance:
 * est is the fast part's own err (plus the roundings refrows.c counts);
 * the reference, a 256-bit ball's midpoint rounded to double, adds at
 * most half an ulp, allowed as MOB_EPS |ref| (verify.c's margin). */
static void check_part_refs(mob_quantity q, mob_dir dir, mob_model_kind model,
			    double x, const char *suffix)
{
	const mob_quantity_desc *qd = mob_quantity_of(q);
	mob_params p = mob_params_default();
	mob_request rq = request(q, dir, model, x, x, 1);
	double row[MOB_MAX_COLUMNS], ref[MOB_MAX_COLUMNS], est[MOB_MAX_COLUMNS];
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	ck_assert_int_eq(qd->row(&p, &rq, x, row), 0);
	ck_assert_int_eq(qd->ref_row(&p, &rq, x, ref, est), 0);
	for (int i = 0; i < n; i++) {
		char name[40];
		int c;

		snprintf(name, sizeof name, "%s.%s", parts[i].name, suffix);
		c = mob_series_column(&rq, name);
		ck_assert_msg(c >= 0, "%s: no column %s", qd->name, name);
		ck_assert_msg(est[c] >= 0,
			      "%s %s: the reference has no bound (est %g)",
			      qd->name, name, est[c]);
		ck_assert_msg(ref[c] != 0 &&
				      fabs(row[c] - ref[c]) <=
					      est[c] + MOB_EPS * fabs(ref[c]),
			      "%s %s: fast %.17g, reference %.17g, est %g",
			      qd->name, name, row[c], ref[c], est[c]);
	}
}

START_TEST(test_ref_rows_cover_every_part)
{
	for (int d = 0; d < 2; d++) {
		/* f = 1 kHz, t = 10 us: every part of the default set is
		 * well away from 0 there (beta ~ 4e-3, beta_b ~ 0.3) */
		check_part_refs(MOB_Q_MOBILITY, (mob_dir)d, MOB_STEADY, 1e3, "re");
		check_part_refs(MOB_Q_MOBILITY, (mob_dir)d, MOB_STEADY, 1e3, "im");
		check_part_refs(MOB_Q_MOBILITY, (mob_dir)d, MOB_UNSTEADY, 1e3,
				"re");
		check_part_refs(MOB_Q_MOBILITY, (mob_dir)d, MOB_UNSTEADY, 1e3,
				"im");
		check_part_refs(MOB_Q_VACF, (mob_dir)d, MOB_STEADY, 1e-5,
				"scaled");
	}
}
END_TEST

/* The guard's frequency grid (guard.h) finds where Re mu turns negative:
 * the paper's bulk exp(-R lambda sqrt(i)) has Re < 0 for R lambda
 * sqrt(2)/2 in (pi/2, 3 pi/2), about f = 3e7..3e8 Hz for the rbc set
 * (tau_f = 8.3 ns), and the membrane's correction (|Delta mu| < 2e-3
 * of mu0 there) does not move that band by a grid step; the steady
 * model's least is its zero-frequency value 1 - 9/8 R/z0, exactly. */
START_TEST(test_guard_least)
{
	mob_params p = mob_params_default();
	double least, omega;

	ck_assert_int_eq(mob_guard_least(&p, MOB_PERP, MOB_STEADY, &least,
					 &omega), 0);
	ck_assert(least == mob_wall_mobility(&p, MOB_PERP) && omega == 0);
	ck_assert_int_eq(mob_guard_least(&p, MOB_PERP, MOB_UNSTEADY_PAPER,
					 &least, &omega), 0);
	ck_assert_msg(least < 0 && omega > 2 * M_PI * 3e7 &&
			      omega < 2 * M_PI * 3e8,
		      "least %g at f = %g Hz", least, omega / (2 * M_PI));
}
END_TEST

static Suite *verify_suite(void)
{
	Suite *s = suite_create("verify");
	TCase *tc = tcase_create("perturbed");

	/* 300 s: the unsteady psd reference rows also sum the Arb hard wall
	 * with inertia (refrows.c), and the equipartition quadrature calls
	 * them ~1e3 times; 36 s for the whole suite on an idle core */
	tcase_set_timeout(tc, 300);
	tcase_add_test(tc, test_catches_beta_b_rounding);
	tcase_add_test(tc, test_mobility_unperturbed_passes);
	tcase_add_test(tc, test_catches_bulk_cancellation);
	tcase_add_test(tc, test_catches_msd_offset);
	tcase_add_test(tc, test_psd_vacf_unperturbed_pass);
	tcase_add_test(tc, test_ref_psd_equipartition);
	tcase_add_test(tc, test_ref_part_table_mirrors_fast);
	tcase_add_test(tc, test_part_columns_named_by_parts);
	tcase_add_test(tc, test_ref_rows_cover_every_part);
	tcase_add_test(tc, test_guard_least);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(verify_suite());
}
