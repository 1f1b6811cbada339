/* test_rotation.c - the rotational self-mobility and the coupling
 * (rotation.h) against their Arb twin (ref_rotation.h, closed forms
 * through acb_hypgeom_expint: another route than steady.h's kernels and
 * the quadrature), and the limits they must meet: the hard wall (groups
 * 0, moduli inf, omega -> 0), no membrane (omega -> inf), a perpendicular
 * axis that feels shear alone, passivity, and a coupling whose first
 * order vanishes at a hard wall. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "fdt.h"
#include "ref_rotation.h"
#include "rotation.h"
#include "rotation_td.h"
#include "tol.h"
#include "wall_exact.h"
#include "check_run.h"

static const char *const kind_names[MOB_ROT_KINDS_] = {
	"rotation par", "rotation perp", "coupling"
};

static mob_groups groups(double beta, double beta_t, double beta_b)
{
	mob_groups g = { 0 };

	g.beta = beta;
	g.beta_t = beta_t;
	g.beta_b = beta_b;
	return g;
}

/* One part against the twin: honest err, and within 1e-12 of each
 * component (steady.h's kernels are within 1e-12, measured 9e-15; the
 * K_2 combination amplifies their error by at most ~25 at b = 1e-10,
 * the quadrature of L errs by ~e^{-pi^2/h} = e^{-98}), or of 1e-13 of the
 * part's modulus where a component crosses zero (the coupling's shear
 * terms have both signs). */
static void check_part(const char *what, const mob_cresult *got,
		       double complex want)
{
	double floor = 1e-13 * cabs(want);

	ck_assert_msg(tol_err_honest(what, creal(got->val), creal(want),
				     got->err_re), "%s re", what);
	ck_assert_msg(tol_err_honest(what, cimag(got->val), cimag(want),
				     got->err_im), "%s im", what);
	ck_assert_msg(tol_check(what, creal(got->val), creal(want),
				got->err_re, 1e-12, floor), "%s re", what);
	ck_assert_msg(tol_check(what, cimag(got->val), cimag(want),
				got->err_im, 1e-12, floor), "%s im", what);
}

/* Over 1e-10..1e12 in every group, with beta_t = 101 beta (C = 100, the
 * rbc set), beta_t = inf (ks = 0, a vesicle) and beta = inf (ka = ks =
 * 0), and beta_b from its own sweep. */
START_TEST(test_against_twin)
{
	static const double ratio_t[3] = { 101, INFINITY, 1 };

	for (int k = 0; k < MOB_ROT_KINDS_; k++)
		for (int c = 0; c < 3; c++)
			for (double b = 1e-10; b <= 1e12; b *= 10) {
				double beta = c == 2 ? INFINITY : b;
				double beta_t = c == 2 ? b : b * ratio_t[c];
				double beta_b = 3.7 * cbrt(b);
				mob_groups g = groups(beta, beta_t, beta_b);
				double complex ws, wb, wt;
				mob_rotation r;
				char what[96];

				ck_assert_int_eq(mob_rotation_groups_e(k, &g, &r), 0);
				ck_assert_int_eq(mob_ref_rotation(k, beta, beta_t,
								  beta_b, &ws, &wb, &wt), 0);
				snprintf(what, sizeof what, "%s shear b=%g case %d",
					 kind_names[k], b, c);
				check_part(what, &r.shear, ws);
				snprintf(what, sizeof what, "%s bending b=%g case %d",
					 kind_names[k], b, c);
				check_part(what, &r.bending, wb);
				snprintf(what, sizeof what, "%s total b=%g case %d",
					 kind_names[k], b, c);
				check_part(what, &r.total, wt);
			}
}
END_TEST

/* Groups 0: every part is its hard-wall value exactly, and those sum to
 * -5/16 (par), -1/8 (perp) and 0 (coupling, first order). */
START_TEST(test_hard_wall_groups)
{
	static const double total[MOB_ROT_KINDS_] = { -5.0 / 16, -1.0 / 8, 0 };
	mob_groups g = groups(0, 0, 0);

	for (int k = 0; k < MOB_ROT_KINDS_; k++) {
		mob_rotation r;

		ck_assert_int_eq(mob_rotation_groups_e(k, &g, &r), 0);
		ck_assert(tol_check("wall shear", creal(r.shear.val),
				    mob_rotation_wall_part(k, 0), 0, 1e-15, 0));
		ck_assert(tol_check("wall bending", creal(r.bending.val),
				    mob_rotation_wall_part(k, 1), 0, 1e-15, 0));
		ck_assert(tol_check("wall total", creal(r.total.val), total[k],
				    0, 1e-15, 1e-17));
		ck_assert(tol_check("wall value", r.wall, total[k], 0, 0, 0));
		ck_assert(cimag(r.total.val) == 0);
	}
}
END_TEST

/* A set with all moduli inf at any frequency, and the rbc set as omega
 * -> 0: the totals are the hard-wall values times eps^3 (eps^2 for the
 * coupling: 0).  At f = 1e-9 Hz the rbc groups are beta ~ 3e-14, beta_b ~
 * 1.6e-4, and each part differs from its wall value by ~ its group (the
 * bending ~ beta_b^3 log, the shear ~ beta): 1e-9 of the wall value. */
START_TEST(test_hard_wall_limits)
{
	mob_params wall = mob_params_default(), rbc = mob_params_default();

	wall.ks = wall.ka = wall.kb = INFINITY;
	for (int k = 0; k < MOB_ROT_KINDS_; k++) {
		double eps_p = pow(mob_ratio(&rbc), mob_rotation_power(k));
		double w = (mob_rotation_wall_part(k, 0) +
			    mob_rotation_wall_part(k, 1)) * eps_p;
		mob_rotation r;

		for (double f = 1e-3; f <= 1e12; f *= 100) {
			ck_assert_int_eq(mob_rotation_at(&wall, k, 2 * M_PI * f, &r), 0);
			ck_assert(tol_check("moduli inf", creal(r.total.val), w, 0,
					    1e-15, 1e-18));
			ck_assert(cimag(r.total.val) == 0);
		}
		ck_assert_int_eq(mob_rotation_at(&rbc, k, 2 * M_PI * 1e-9, &r), 0);
		ck_assert(tol_check("omega -> 0 shear", creal(r.shear.val),
				    mob_rotation_wall_part(k, 0) * eps_p, 0, 1e-9, 0));
		ck_assert(tol_check("omega -> 0 bending", creal(r.bending.val),
				    mob_rotation_wall_part(k, 1) * eps_p, 0, 1e-9, 0));
		/* no membrane resistance at omega -> inf: every part -> 0, as
		 * the bending's omega^(-1/3) (beta_b^-3 ~ 1e-11 at 1e15 Hz) */
		ck_assert_int_eq(mob_rotation_at(&rbc, k, 2 * M_PI * 1e15, &r), 0);
		ck_assert(cabs(r.total.val) < 1e-8);
	}
}
END_TEST

/* The rotation's hard-wall values, the issue's: 1 - 5/16 eps^3 and
 * 1 - 1/8 eps^3, in the wall column of the set. */
START_TEST(test_wall_column)
{
	mob_params p = mob_params_default();
	double eps = mob_ratio(&p);
	mob_rotation r;

	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_PAR, 1e3, &r), 0);
	ck_assert(tol_check("par wall", 1 + r.wall, 1 - 5.0 / 16 * pow(eps, 3),
			    0, 1e-15, 0));
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_PERP, 1e3, &r), 0);
	ck_assert(tol_check("perp wall", 1 + r.wall, 1 - pow(eps, 3) / 8, 0,
			    1e-15, 0));
	/* the coupling's reference is the hard wall's next order, eps^4/8
	 * per 1/(8 pi eta R^2) = Swan & Brady's 3/32 per 1/(6 pi eta R^2) */
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 1e3, &r), 0);
	ck_assert(tol_check("coupling wall", r.wall * 6.0 / 8,
			    3.0 / 32 * pow(eps, 4), 0, 1e-15, 0));
}
END_TEST

/* The perpendicular axis feels shear alone: its bending part is exactly 0
 * at every frequency, for every bending modulus. */
START_TEST(test_perp_no_bending)
{
	mob_params p = mob_params_default();

	for (int m = 0; m < 3; m++) {
		p.kb = m == 0 ? 2e-19 : m == 1 ? 0 : INFINITY;
		for (double f = 1e-6; f <= 1e12; f *= 10) {
			mob_rotation r;

			ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_PERP, 2 * M_PI * f, &r), 0);
			ck_assert(r.bending.val == 0);
			ck_assert(r.total.val == r.shear.val);
		}
	}
}
END_TEST

/* Passivity: each part's kernel has Re i/(a - iy) = -y/(a^2 + y^2) in
 * [-1/y, 0], so Re of every rotation part lies between its hard-wall
 * value and 0 (and Im >= 0, e^{+i omega t}), for the rbc set and a
 * vesicle (ks = 0: no perp correction at all), at every frequency. */
START_TEST(test_passive)
{
	mob_params sets[2] = { mob_params_default(), mob_params_default() };

	sets[1].ks = 0;
	sets[1].ka = 0.24;
	sets[1].kb = 20 * MOB_KB * 300;
	for (int s = 0; s < 2; s++)
		for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++)
			for (double f = 1e-6; f <= 1e12; f *= 3) {
				double eps3 = pow(mob_ratio(&sets[s]), 3);
				mob_cresult *part[2];
				mob_rotation r;

				ck_assert_int_eq(mob_rotation_at(&sets[s], k, 2 * M_PI * f, &r), 0);
				part[0] = &r.shear;
				part[1] = &r.bending;
				for (int i = 0; i < 2; i++) {
					double w = mob_rotation_wall_part(k, i) * eps3;

					ck_assert(creal(part[i]->val) <= 0);
					ck_assert(creal(part[i]->val) >= w * (1 + 1e-14));
					ck_assert(cimag(part[i]->val) >= 0);
				}
				ck_assert(creal(r.total.val) >= r.wall * (1 + 1e-14));
			}
}
END_TEST

/* The vesicle's perp rotation is exactly 0: beta_t = inf without ks. */
START_TEST(test_vesicle_perp_zero)
{
	mob_params p = mob_params_default();
	mob_rotation r;

	p.ks = 0;
	p.ka = 0.24;
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_PERP, 1e3, &r), 0);
	ck_assert(r.total.val == 0);
}
END_TEST

/* The coupling's first order (eps^2) vanishes at a hard wall: exactly for
 * groups 0 and moduli inf, and for the rbc set as omega -> 0, where shear
 * (+1/8) and bending (-1/8) cancel to the groups' first order; a membrane
 * with shear alone (kb = 0) or bending alone (ks = ka = 0) keeps +-eps^2/8
 * at omega -> 0, the signature of each. */
START_TEST(test_coupling_vanishes_at_wall)
{
	mob_params p = mob_params_default();
	double eps2 = pow(mob_ratio(&p), 2);
	mob_rotation r;

	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 2 * M_PI * 1e-9, &r), 0);
	/* beta_b ~ 1.6e-4 at 1e-9 Hz: the bending part's deviation ~ beta_b */
	ck_assert(cabs(r.total.val) < 1e-3 * eps2);
	p.kb = 0;
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 2 * M_PI * 1e-9, &r), 0);
	ck_assert(tol_check("shear alone", creal(r.total.val), eps2 / 8, 0,
			    1e-9, 0));
	p = mob_params_default();
	p.ks = p.ka = 0;
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 2 * M_PI * 1e-9, &r), 0);
	ck_assert(tol_check("bending alone", creal(r.total.val), -eps2 / 8, 0,
			    1e-3, 0));
}
END_TEST

/* At low frequency the coupling's shear (+eps^2/8) and bending (-eps^2/8)
 * nearly cancel: the total must keep its own 1e-12, not the parts'
 * (rbc-like groups, beta_t = 101 beta, beta_b ~ 6 beta^(1/3) down to
 * beta = 1e-14; the twin's total is its ball sum, accurate to 1e-20 of
 * itself). */
START_TEST(test_coupling_total_cancelling)
{
	for (double b = 1e-14; b <= 1e2; b *= 10) {
		mob_groups g = groups(b, 101 * b, 6 * cbrt(b));
		double complex ws, wb, want;
		mob_rotation r;

		ck_assert_int_eq(mob_rotation_groups_e(MOB_ROT_COUPLING, &g, &r), 0);
		ck_assert_int_eq(mob_ref_rotation(MOB_ROT_COUPLING, g.beta, g.beta_t,
						  g.beta_b, &ws, &wb, &want), 0);
		ck_assert(tol_err_honest("total re", creal(r.total.val),
					 creal(want), r.total.err_re));
		ck_assert(tol_err_honest("total im", cimag(r.total.val),
					 cimag(want), r.total.err_im));
		ck_assert(tol_check("total re", creal(r.total.val), creal(want),
				    r.total.err_re, 1e-12, 0));
		ck_assert(tol_check("total im", cimag(r.total.val), cimag(want),
				    r.total.err_im, 1e-12, 0));
	}
}
END_TEST

/* Negative or NaN groups are refused by the twin; the fast path passes
 * the kernels' status on. */
START_TEST(test_bad_groups)
{
	double complex s, b, t;
	mob_groups g = groups(-1, 1, 1);
	mob_rotation r;

	ck_assert_int_eq(mob_ref_rotation(MOB_ROT_PAR, -1, 1, 1, &s, &b, &t), GSL_EDOM);
	ck_assert_int_eq(mob_ref_rotation(MOB_ROT_COUPLING, 1, NAN, 1, &s, &b, &t), GSL_EDOM);
	ck_assert_int_ne(mob_rotation_groups_e(MOB_ROT_PAR, &g, &r), 0);
	ck_assert_int_eq(mob_rotation_groups_e(MOB_ROT_KINDS_, &g, &r), GSL_EINVAL);
}
END_TEST


/* ---- the time domain (rotation_td.h) ----------------------------------- */

/* Time scales T_s, T_l, T_b: the rbc set's, a vesicle (ks = 0), no
 * bending (kb = 0), an incompressible membrane (T_l = 0), a hard wall. */
static mob_groups td_case(int c)
{
	mob_params p = mob_params_default();
	mob_groups g;

	if (c == 1)
		p.ks = 0, p.ka = 0.24;
	else if (c == 2)
		p.kb = 0;
	else if (c == 3)
		p.ka = INFINITY;
	else if (c == 4)
		p.ks = p.ka = p.kb = INFINITY;
	mob_groups_at(&p, 0, 0, &g);
	return g;
}
#define TD_CASES 5

/* a = t/T and inv = 1/T as balls, with reference.h's limits (T = 0: both
 * +inf; T = inf: both 0). */
static void scale_balls(arb_t a, arb_t inv, double t, double T)
{
	if (T == 0) {
		arb_pos_inf(a);
		arb_pos_inf(inv);
	} else if (isinf(T)) {
		arb_zero(a);
		arb_zero(inv);
	} else {
		arb_set_d(inv, T);
		arb_inv(inv, inv, 256);
		arb_set_d(a, t);
		arb_mul(a, a, inv, 256);
	}
}

static double ball_mid(const arb_t x)
{
	return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

/* Every part's Delta, t Delta' and VACF against the twin (Arb integrals
 * of each term, ref_rotation.c) over t = 1e-12..1e12 of the set's
 * shortest time: Delta and the VACF within 1e-10 relative, t Delta'
 * within 1e-12 absolute (timedomain.h's contracts for the integrals
 * these are 2/3 and 4/3 of; the terms have one sign, so their sums keep
 * them), with honest err.  Per eps^3. */
START_TEST(test_td_against_twin)
{
	for (int c = 0; c < TD_CASES; c++) {
		mob_groups g = td_case(c);
		double T0 = fmin(g.T_l > 0 ? g.T_l : 1e-3, g.T_b > 0 && isfinite(g.T_b) ? g.T_b : 1e-3);

		for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++)
			for (double x = 1e-12; x <= 1e12; x *= 10) {
				double t = x * T0;
				mob_td fast[2];
				mob_result fv[2];
				arb_ptr d = _arb_vec_init(2), q = _arb_vec_init(2),
					v = _arb_vec_init(2);
				arb_t as, al, ab, is, il, ib;
				mob_ref_args a = { 0 };
				char what[96];

				arb_init(as); arb_init(al); arb_init(ab);
				arb_init(is); arb_init(il); arb_init(ib);
				scale_balls(as, is, t, g.T_s);
				scale_balls(al, il, t, g.T_l);
				scale_balls(ab, ib, t, g.T_b);
				a.a_s = as; a.a_l = al; a.a_b = ab;
				a.inv_s = is; a.inv_l = il; a.inv_b = ib;
				ck_assert_int_eq(mob_rotation_td_parts_e(k, &g, t, fast), 0);
				ck_assert_int_eq(mob_rotation_vacf_parts_e(k, &g, t, fv), 0);
				ck_assert_int_eq(mob_ref_rotation_td_arb(k, &a, d, q, v), 0);
				for (int b = 0; b < 2; b++) {
					double wd = ball_mid(d + b), wq = ball_mid(q + b);
					double wv = ball_mid(v + b);

					snprintf(what, sizeof what, "%s part %d case %d t/T=%g",
						 kind_names[k], b, c, x);
					ck_assert(tol_err_honest(what, fast[b].delta.val, wd,
								 fast[b].delta.err));
					ck_assert(tol_check(what, fast[b].delta.val, wd,
							    fast[b].delta.err, 1e-10, 1e-300));
					ck_assert(tol_err_honest(what, fast[b].tdp.val, wq,
								 fast[b].tdp.err));
					ck_assert(tol_check(what, fast[b].tdp.val, wq,
							    fast[b].tdp.err, 0, 1e-12));
					ck_assert(tol_err_honest(what, fv[b].val, wv, fv[b].err));
					ck_assert(tol_check(what, fv[b].val, wv, fv[b].err,
							    1e-10, 1e-300));
				}
				_arb_vec_clear(d, 2); _arb_vec_clear(q, 2);
				_arb_vec_clear(v, 2);
				arb_clear(as); arb_clear(al); arb_clear(ab);
				arb_clear(is); arb_clear(il); arb_clear(ib);
			}
	}
}
END_TEST

/* Long times: MSAD/(2 D_r t) -> 1 - (5/16) eps^3 (par) and 1 - (1/8)
 * eps^3 (perp), the hard wall's, for the rbc set: at t = 1e12 T_l the
 * shear terms are within ~2 T/t of their limits and the bending's within
 * ~log(t/T_b) T_b/t (rotation_td.h: 1 - g ~ 1/y), so 1e-9 holds; a hard
 * wall is exact at every t.  alpha -> 1 as the MSAD turns diffusive. */
START_TEST(test_td_hard_wall_limit)
{
	static const double c[2] = { 5.0 / 16, 1.0 / 8 };
	mob_params rbc = mob_params_default(), wall = mob_params_default();
	double eps3 = pow(mob_ratio(&rbc), 3);

	wall.ks = wall.ka = wall.kb = INFINITY;
	for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++) {
		mob_rotation_msad m;
		double t = 1e12 * mob_T_l(&rbc);

		ck_assert_int_eq(mob_rotation_msad_at(&rbc, k, t, &m), 0);
		ck_assert(tol_check("msad long t", m.msad / m.msad_bulk,
				    1 - c[k] * eps3, m.err / m.msad_bulk, 1e-9, 0));
		ck_assert(tol_check("msad wall column", m.msad_wall / m.msad_bulk,
				    1 - c[k] * eps3, 0, 4e-16, 0));
		ck_assert(tol_check("alpha long t", m.alpha.val, 1, m.alpha.err,
				    1e-9, 0));
		for (double tw = 1e-9; tw <= 1e3; tw *= 100) {
			ck_assert_int_eq(mob_rotation_msad_at(&wall, k, tw, &m), 0);
			ck_assert(tol_check("hard wall", m.delta.val, c[k] * eps3,
					    m.delta.err, 4e-16, 0));
			ck_assert(m.alpha.val == 1);
		}
	}
}
END_TEST

/* Short times: the bulk, MSAD -> 2 D_r t with D_r = kB T/(8 pi eta R^3),
 * Delta = O(t): at t = 1e-9 of the shortest time Delta is below ~1e-9
 * of its hard-wall value (its slope there, c int P r e^{-2x} dx t/T), and
 * alpha differs from 1 by ~Delta. */
START_TEST(test_td_bulk_short_times)
{
	mob_params p = mob_params_default();
	double Dr = MOB_KB * p.T / (8 * M_PI * p.eta * pow(p.R, 3));
	double t = 1e-9 * fmin(mob_T_l(&p), mob_T_b(&p));

	ck_assert(tol_check("D_r", mob_rotation_D0(&p), Dr, 0, 1e-15, 0));
	for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++) {
		mob_rotation_msad m;

		ck_assert_int_eq(mob_rotation_msad_at(&p, k, t, &m), 0);
		ck_assert(tol_check("bulk", m.msad_bulk, 2 * Dr * t, 0, 1e-15, 0));
		ck_assert(m.delta.val > 0 && m.delta.val < 1e-8);
		ck_assert(fabs(m.alpha.val - 1) < 1e-8);
	}
}
END_TEST

/* m(omega) = mu_r/mu0^r = 1 + the rotation's total (rotation.h). */
typedef struct fdt_rot {
	const mob_params *p;
	mob_rot_kind kind;
} fdt_rot;

static int fdt_rotation(double omega, void *ctx, double complex *m,
			double *err)
{
	const fdt_rot *f = ctx;
	mob_rotation r;
	int status = mob_rotation_at(f->p, f->kind, omega, &r);

	*m = 1 + r.total.val;
	*err = r.total.err_re;
	return status;
}

/* The fluctuation-dissipation theorem: the MSAD from the frequency
 * domain, (4 kB T/pi) int Re mu_r (1 - cos omega t)/omega^2 domega
 * (fdt.h, an adaptive quadrature of rotation.c's mobility), equals the
 * time domain's exact integrals, ratio and alpha, for rbc, a vesicle,
 * kb = 0 and the guv (tension) over 1e-8..1e2 s.  Tolerance 1e-8 with the FDT's own err (its
 * request 1e-10; the time domain is within 1e-10): the two routes share
 * only the coefficients of rotation.h's terms, so this checks the map of
 * each kernel to its time domain. */
START_TEST(test_msad_fdt)
{
	mob_params sets[4] = { mob_params_default(), mob_params_default(),
			       mob_params_default(), mob_params_default() };

	sets[1].ks = 0;
	sets[1].ka = 0.24;
	sets[2].kb = 0;
	sets[3] = sets[1];	/* the guv preset: with tension */
	sets[3].kb = 20 * MOB_KB * 300;
	sets[3].tension = 1e-6;
	for (int s = 0; s < 4; s++)
		for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++)
			for (double t = 1e-8; t <= 1e2; t *= 10) {
				fdt_rot f = { &sets[s], k };
				mob_result ratio, alpha;
				mob_rotation_msad m;
				char what[80];
				int st = mob_fdt_msd_e(fdt_rotation, &f, t, 1e-10,
						       &ratio, &alpha);

				ck_assert_msg(st == 0 || st == GSL_ETOL, "fdt %d", st);
				ck_assert_int_eq(mob_rotation_msad_at(&sets[s], k, t, &m), 0);
				snprintf(what, sizeof what, "fdt %s set %d t=%g",
					 kind_names[k], s, t);
				ck_assert(tol_check(what, 1 - m.delta.val, ratio.val,
						    ratio.err, 1e-8, 0));
				ck_assert(tol_check(what, m.alpha.val, alpha.val,
						    alpha.err, 1e-8, 0));
			}
}
END_TEST

static double rvacf_part(double t, void *ctx)
{
	const int *kb = ctx;
	mob_groups g = td_case(0);
	mob_result v[2];

	if (mob_rotation_vacf_parts_e(kb[0], &g, t, v))
		return NAN;
	return v[kb[1]].val;
}

/* Green-Kubo: the integral of the rotational VACF over t > 0 is the
 * steady (zero-frequency) correction, each part's hard-wall value per
 * eps^3 (-3/16, -1/8 par; -1/8, 0 perp), by GSL's QAGIU over rbc's
 * VACF: within 1e-8 (the VACF decays as t^-2 (shear) and t^-4/3
 * (bending), which QAGIU's transformation resolves to ~1e-9). */
START_TEST(test_rvacf_green_kubo)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);

	for (int k = MOB_ROT_PAR; k <= MOB_ROT_PERP; k++)
		for (int b = 0; b < 2; b++) {
			int kb[2] = { k, b };
			gsl_function f = { rvacf_part, kb };
			double val, err;

			gsl_integration_qagiu(&f, 0, 1e-12, 1e-10, 2000, w, &val, &err);
			ck_assert(tol_check("green-kubo", val,
					    mob_rotation_wall_part(k, b), err,
					    1e-8, 1e-15));
		}
	gsl_integration_workspace_free(w);
}
END_TEST

/* The coupling's sign against Goldman, Cox & Brenner's exact hard wall
 * (wall_exact.h): the free sphere's Omega per F from the resistance
 * functions, 8 pi eta R^2 Omega/F = 4 tt/(3 ft tr - 4 tt^2) (the inverse
 * of [[6 ft, -8 tt], [-8 tt, 8 tr]] in units of pi eta R), with the sign
 * of the torque on a translating, non-rotating sphere.  Near contact
 * that torque is in the sense of rolling (the gap's fluid drags the near
 * side back), and tt keeps its sign from h = 1.0001 out to h = 200 (it
 * has no zero: the series is checked at each step), so far away the
 * coupling is in the rolling sense too, the sign of rotation.h's
 * eps^4/8 (positive = rolling; tools/rotation_derivation.py finds it
 * also from Blake's image system, both as Omega per F and, by
 * reciprocity, as U per T).  Its magnitude: GCB's tt = (3/32) h^-4 (1 -
 * 3/(8h) + ...) and ft = 1 + 9/(16h) + ..., so the exact value is the
 * leading eps^4/8 times 1 - 15/(16h) + O(h^-2): within 1/h^2 relative
 * (measured 0.08/h^2 at h = 10, 0.02/h^2 at 40).  Beyond h ~ 50 tt's series
 * loses digits (its err grows to 3e-3 relative at h = 180), so the
 * comparison stops at 40. */
START_TEST(test_coupling_sign_gcb)
{
	mob_params p = mob_params_default();
	mob_wall_resistance r;

	for (double h = 1.0001; h <= 200; h *= 1.5) {
		ck_assert_int_eq(mob_wall_exact_par_resistance_e(h, &r), 0);
		ck_assert_msg(r.tt.val > r.tt.err, "tt(%g) = %g +- %g", h,
			      r.tt.val, r.tt.err);
	}
	for (double h = 10; h <= 40; h *= 2) {
		mob_rotation rot;
		double gcb;

		ck_assert_int_eq(mob_wall_exact_par_resistance_e(h, &r), 0);
		gcb = 4 * r.tt.val / (3 * r.ft.val * r.tr.val -
				      4 * r.tt.val * r.tt.val);
		p.z0 = h * p.R;
		ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 1, &rot), 0);
		ck_assert(tol_check("coupling wall vs GCB",
				    rot.wall * (1 - 15 / (16 * h)), gcb,
				    r.tt.err, 1 / (h * h), 0));
	}
}
END_TEST

/* Tension (tension.h) enters the rotation's normal part, B5, as it
 * enters the translational one: the normal kernel x^3/(x^3 + i omega
 * T_b) becomes lambda/(lambda + i omega), lambda = x^3/T_b + x/T_t, so
 * the par bending part is 4/3 of the translational par normal part.  An
 * infinite tension is the hard wall's -1/8 eps^3 at every frequency;
 * without bending (kb = 0) the part is K3 at the group beta_n = 2 omega
 * T_t, whose time domain is (1/2) J_2(t/T_t), J_2(a) = a (a + 3)/(4 (2 +
 * a)^2) (rotation_td.h), exact in closed form (within 1e-13: J_2 and
 * timedomain.h's tension forms are a few roundings each). */
START_TEST(test_tension)
{
	mob_params p = mob_params_default();
	double eps3 = pow(mob_ratio(&p), 3);
	mob_rotation r;
	mob_groups g;

	p.tension = INFINITY;
	for (double f = 1e-3; f <= 1e9; f *= 100) {
		ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_PAR, 2 * M_PI * f, &r), 0);
		ck_assert(tol_check("tension inf", creal(r.bending.val),
				    -eps3 / 8, 0, 1e-15, 0));
		ck_assert(cimag(r.bending.val) == 0);
	}
	p.tension = 1e-5;
	p.kb = 0;
	mob_groups_at(&p, 0, 0, &g);
	for (double x = 1e-6; x <= 1e6; x *= 10) {
		double T_t = 4 * p.eta * p.z0 / p.tension, t = x * T_t;
		double a = t / T_t, want = 0.5 * a * (a + 3) / (4 * (2 + a) * (2 + a));
		mob_td part[2];

		ck_assert_int_eq(mob_rotation_td_parts_e(MOB_ROT_PAR, &g, t, part), 0);
		ck_assert(tol_err_honest("tension kb=0 td", part[1].delta.val,
					 want, part[1].delta.err));
		ck_assert(tol_check("tension kb=0 td", part[1].delta.val, want,
				    part[1].delta.err, 1e-13, 0));
	}
	/* the coupling's low-frequency cancellation is derived for bending
	 * alone: refused */
	ck_assert_int_eq(mob_rotation_at(&p, MOB_ROT_COUPLING, 1, &r), GSL_EUNIMPL);
}
END_TEST

static Suite *rotation_suite(void)
{
	Suite *s = suite_create("rotation");
	TCase *tc = tcase_create("rotation");

	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_against_twin);
	tcase_add_test(tc, test_hard_wall_groups);
	tcase_add_test(tc, test_hard_wall_limits);
	tcase_add_test(tc, test_wall_column);
	tcase_add_test(tc, test_perp_no_bending);
	tcase_add_test(tc, test_passive);
	tcase_add_test(tc, test_vesicle_perp_zero);
	tcase_add_test(tc, test_coupling_vanishes_at_wall);
	tcase_add_test(tc, test_coupling_total_cancelling);
	tcase_add_test(tc, test_bad_groups);
	tcase_add_test(tc, test_td_against_twin);
	tcase_add_test(tc, test_td_hard_wall_limit);
	tcase_add_test(tc, test_td_bulk_short_times);
	tcase_add_test(tc, test_msad_fdt);
	tcase_add_test(tc, test_rvacf_green_kubo);
	tcase_add_test(tc, test_coupling_sign_gcb);
	tcase_add_test(tc, test_tension);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(rotation_suite());
}
