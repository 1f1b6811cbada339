/* test_order.c - the (R/z0)^3 and (R/z0)^5 terms of order.h: exact
 * hard-wall limits (Rotne-Prager-Blake), the exact wall of wall_exact.h at
 * large z0 (which orders are right, and the size of the omitted eps^4
 * term), the closed forms through F_n = e^z E_n, and the time domain
 * against the frequency domain (FDT) and against its own derivative. */
#include <check.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "closed.h"
#include "derived.h"
#include "expint.h"
#include "fdt.h"
#include "model.h"
#include "order.h"
#include "wall_exact.h"
#include "tol.h"
#include "check_run.h"

static mob_params wall_set(double z0_over_R)
{
	mob_params p = mob_params_default();

	p.ks = p.ka = p.kb = INFINITY;
	p.z0 = z0_over_R * p.R;
	return p;
}

static double steady_total(const mob_params *p, mob_dir dir, double omega,
			   int order)
{
	mob_mobility m;

	ck_assert_int_eq(mob_model_mobility(p, dir, omega,
					    mob_model_with_order(MOB_STEADY, order),
					    &m), GSL_SUCCESS);
	return creal(m.total.val);
}

/* The eps^4 coefficient of the hard wall: par -45/256 (Faxen's exact
 * series), perp -135/256 (the expansion of Brenner's exact series; the
 * note of issue 11 measured -0.52732 from wall_exact.c). */
static double wall_c4(mob_dir dir)
{
	return dir == MOB_PAR ? -45.0 / 256 : -135.0 / 256;
}

/* The hard wall to each order: par 1 - 9/16 e + 1/8 e^3 - 1/16 e^5, perp
 * 1 - 9/8 e + 1/2 e^3 - 1/8 e^5 (Rotne-Prager-Blake self-mobility), with
 * the second reflection's eps^4 at order 5. */
static double rpb(mob_dir dir, double e, int order)
{
	double c1 = dir == MOB_PAR ? -9.0 / 16 : -9.0 / 8;
	double c3 = dir == MOB_PAR ? 1.0 / 8 : 1.0 / 2;
	double c5 = dir == MOB_PAR ? -1.0 / 16 : -1.0 / 8;
	double e4 = e * e * e * e;

	return c1 * e + (order >= 3 ? c3 * e * e * e : 0) +
	       (order >= 5 ? wall_c4(dir) * e4 + c5 * e4 * e : 0);
}

START_TEST(test_wall_limits)
{
	static const int orders[] = { 1, 3, 5 };
	mob_params w = wall_set(1.53), rbc = mob_params_default();
	double e = mob_ratio(&w);
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (int k = 0; k < 3; k++) {
			mob_dir dir = (mob_dir)d;
			int o = orders[k];
			char what[64];

			/* moduli inf: the moments are exact, a few roundings */
			snprintf(what, sizeof what, "wall dir %d order %d", d, o);
			bad += !tol_check(what, steady_total(&w, dir, 1, o),
					  rpb(dir, e, o), 0, 8 * TOL_EPS, 0);
			bad += !tol_check(what, mob_order_wall_mobility(dir, e, o),
					  1 + rpb(dir, e, o), 0, 4 * TOL_EPS, 0);
			/* the rbc membrane at omega = 1e-40 rad/s: through the
			 * quadrature; it departs from the wall by ~beta_b ~
			 * 4e-15 (first order's perp bending weight is 1 at
			 * x = 0; the new terms' weights ~x^2: ~beta_b^3) */
			snprintf(what, sizeof what, "rbc dir %d order %d", d, o);
			bad += !tol_check(what, steady_total(&rbc, dir, 1e-40, o),
					  rpb(dir, e, o), 0, 1e-12, 0);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* Against the exact hard wall (Brenner perp, O'Neill par, wall_exact.h:
 * 1e-12) at large z0:
 * - eps = 0.01, 0.005: order 1 errs by the eps^3 term (1/8 par, 1/2
 *   perp), order 3 by the eps^4 term (par -45/256, perp -135/256), which
 *   order 5 has; tolerance 3 %: the next term is O(eps) of it (< 1 %
 *   here), and wall_exact's 1e-12 is < 1e-3 of the eps^4 difference;
 * - eps = 1/10, 1/20, 1/40: what order 5 leaves, over eps^5, is O(eps)
 *   (its eps^5 is the exact one: the second reflection's corrections are
 *   O(eps^6)): r = (exact - order 5)/eps^5 must halve with eps, within
 *   25 % (the eps^7 term), and |r| <= 2 eps; without its eps^5 term,
 *   (exact - order 5 + c5 eps^5)/eps^5 is the true c5, RPB's -1/16 and
 *   -1/8, to 2 eps (wall_exact's 1e-12 is < 1e-4 of eps^6 here). */
START_TEST(test_against_exact_wall)
{
	static const double h[] = { 100, 200 }, hh[] = { 10, 20, 40 };
	int bad = 0;

	for (int d = 0; d < 2; d++) {
		mob_dir dir = (mob_dir)d;
		double c5 = d == MOB_PAR ? -1.0 / 16 : -1.0 / 8, r[3];

		for (int i = 0; i < 2; i++) {
			mob_params w = wall_set(h[i]);
			double e = 1 / h[i], e3 = e * e * e, e4 = e3 * e;
			mob_result ex;
			char what[64];

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, h[i], &ex),
					 GSL_SUCCESS);
			snprintf(what, sizeof what, "eps^3 of dir %d at %g", d, h[i]);
			bad += !tol_check(what,
					  (ex.val - 1 - steady_total(&w, dir, 1, 1)) / e3,
					  d == MOB_PAR ? 1.0 / 8 : 1.0 / 2, 0, 0.03, 0);
			snprintf(what, sizeof what, "eps^4 of dir %d order 3 at %g",
				 d, h[i]);
			bad += !tol_check(what,
					  (ex.val - 1 - steady_total(&w, dir, 1, 3)) / e4,
					  wall_c4(dir), 0, 0.03, 0);
			snprintf(what, sizeof what, "eps^4 of dir %d order 5 at %g",
				 d, h[i]);
			bad += !tol_check(what,
					  (ex.val - 1 - steady_total(&w, dir, 1, 5)) / e4,
					  0, 0, 0, 0.03 * fabs(wall_c4(dir)));
		}
		for (int i = 0; i < 3; i++) {
			mob_params w = wall_set(hh[i]);
			double e = 1 / hh[i], e5 = e * e * e * e * e;
			mob_result ex;
			char what[64];

			ck_assert_int_eq(mob_wall_exact_mobility_e(dir, hh[i], &ex),
					 GSL_SUCCESS);
			r[i] = (ex.val - 1 - steady_total(&w, dir, 1, 5)) / e5;
			fprintf(stderr, "dir %d z0/R %g: (exact - order 5)/eps^5 = %.6g\n",
				d, hh[i], r[i]);
			snprintf(what, sizeof what, "eps^5 of dir %d at %g", d, hh[i]);
			bad += !tol_check(what, r[i] + c5, c5, 0, 0, 2 * e);
			bad += !tol_check(what, r[i], 0, 0, 0, 2 * e);
		}
		bad += !tol_check("eps^6 halves", r[1] / r[0], 0.5, 0, 0.25, 0);
		bad += !tol_check("eps^6 halves", r[2] / r[1], 0.5, 0, 0.25, 0);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

static mob_groups groups(double ratio, double beta, double beta_b)
{
	mob_groups g = { .ratio = ratio, .T_s = 1, .T_l = 1, .T_b = 1,
			 .beta = beta, .beta_t = beta, .beta_b = beta_b };

	return g;
}

/* The eps^3 terms by their closed forms:
 *   perp shear:  (1/2) int x^3 e^{-2x} 2x/(2x + i b) = (3/4) F_5(i b);
 *   par bending: (1/4) int x^3 e^{-2x} kB = -(15 i/(4 bb^3)) S_6,
 * S_m = sum_k w_k F_{m+1}(w_k) over w_k = bb e^{i theta_k} (closed.h).
 * Tolerance 1e-12: F_n is good to 1e-14 and the quadrature to ~1e-14;
 * the bending sum cancels like bb^-2, kept small on [1, 30] (at 0.5
 * it loses 1.5e-12). */
START_TEST(test_closed_forms)
{
	static const double theta[3] = { -M_PI / 2, M_PI / 6, 5 * M_PI / 6 };
	double e = 0.1;
	int bad = 0;

	for (double b = 1e-3; b < 1e3; b *= 3.1) {
		mob_groups g = groups(e, b, 1);
		mob_cresult r, f;
		char what[64];

		ck_assert_int_eq(mob_order_steady_e(MOB_PERP, "shear", &g, 3, &r),
				 GSL_SUCCESS);
		ck_assert_int_eq(mob_expint_scaled_e(5, I * b, &f), GSL_SUCCESS);
		snprintf(what, sizeof what, "perp shear re at %g", b);
		bad += !tol_check(what, creal(r.val) / (e * e),
				  0.75 * creal(f.val), r.err_re, 1e-12, 0);
		bad += !tol_err_honest(what, creal(r.val) / (e * e),
				       0.75 * creal(f.val),
				       r.err_re / (e * e) + f.err_re);
		snprintf(what, sizeof what, "perp shear im at %g", b);
		bad += !tol_check(what, cimag(r.val) / (e * e),
				  0.75 * cimag(f.val), r.err_im, 1e-12, 0);
	}
	for (double bb = 1; bb < 30; bb *= 1.7) {
		mob_groups g = groups(e, 1, bb);
		mob_cresult r, f;
		double complex s6 = 0;
		char what[64];

		for (int k = 0; k < 3; k++) {
			double complex w = bb * cexp(I * theta[k]);

			ck_assert_int_eq(mob_expint_scaled_e(7, w, &f), GSL_SUCCESS);
			s6 += w * f.val;
		}
		s6 *= -15 * I / (4 * bb * bb * bb);
		ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "bending", &g, 3, &r),
				 GSL_SUCCESS);
		snprintf(what, sizeof what, "par bending re at %g", bb);
		bad += !tol_check(what, creal(r.val) / (e * e), creal(s6),
				  r.err_re, 1e-12, 0);
		snprintf(what, sizeof what, "par bending im at %g", bb);
		bad += !tol_check(what, cimag(r.val) / (e * e), cimag(s6),
				  r.err_im, 1e-12, 0);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

typedef struct fdt_ctx {
	const mob_params *p;
	mob_dir dir;
	int order;
} fdt_ctx;

/* mu/mu0 of the steady model at the order. */
static int steady_mu(double omega, void *vctx, double complex *m,
		     double *err)
{
	const fdt_ctx *c = vctx;
	mob_mobility mob;
	int st = mob_model_mobility(c->p, c->dir, omega,
				    mob_model_with_order(MOB_STEADY, c->order),
				    &mob);

	*m = mob_model_mobility_ratio(&mob, err);
	return st;
}

/* The time domain of the new terms against the frequency domain: the FDT
 * of the steady order-3 and order-5 mobility gives 1 - Delta(t) of
 * mob_model_delta_order.  Tolerance 1e-7: the FDT is asked for 1e-9,
 * both sides' errors are honest and far below. */
START_TEST(test_fdt_consistency)
{
	mob_params p = mob_params_default();
	int bad = 0;

	p.z0 = 1.2 * p.R;	/* eps = 0.83: the new terms are large */
	for (int d = 0; d < 2; d++)
		for (int o = 3; o <= 5; o += 2)
			for (double t = 1e-7; t < 1e-2; t *= 10) {
				fdt_ctx c = { &p, (mob_dir)d, o };
				mob_result ratio, alpha, delta, tdp;
				char what[64];

				ck_assert_int_eq(mob_fdt_msd_e(steady_mu, &c, t, 1e-9,
							       &ratio, &alpha),
						 GSL_SUCCESS);
				ck_assert_int_eq(mob_model_delta_order(&p, (mob_dir)d, t,
								       MOB_BEND_EXACT, o,
								       &delta, &tdp),
						 GSL_SUCCESS);
				snprintf(what, sizeof what, "dir %d order %d t %g", d, o, t);
				bad += !tol_check(what, 1 - delta.val, ratio.val,
						  delta.err, 1e-7, 0);
				bad += !tol_check(what, 1 - tdp.val / (1 - delta.val),
						  alpha.val, tdp.err, 1e-7, 0);
			}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* (Delta + t Delta') of the terms beyond first order at time t. */
static double slope_sum(const mob_params *p, mob_dir dir, double t, int o)
{
	mob_result d1, q1, d, q;

	mob_model_delta_order(p, dir, t, MOB_BEND_EXACT, 1, &d1, &q1);
	mob_model_delta_order(p, dir, t, MOB_BEND_EXACT, o, &d, &q);
	return (d.val - d1.val) + (q.val - q1.val);
}

/* The VACF of the new terms is -D0 d^2(t Delta)/dt^2 = -(D0/t) d(Delta + t
 * Delta')/d ln t, by central differences of step 1e-3 in ln t (error
 * ~1e-7 of the value; tolerance 1e-5), and Delta -> the wall's extra
 * terms at t >> T (t = 1e6 s, t/T_b ~ 1e10: g = 1 - O(T/t); the eps^4
 * products, whose weights go as x^2 at 0 under the bending kernel of
 * rate x^3, approach the wall as T_b/t, 2e-6 at 1e3 s). */
START_TEST(test_vacf_and_long_times)
{
	mob_params p = mob_params_default();
	double D0 = mob_D0(&p), e = mob_ratio(&p), hs = 1e-3;
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (int o = 3; o <= 5; o += 2) {
			mob_dir dir = (mob_dir)d;
			mob_result d1, q1, dd, q;
			char what[64];

			for (double t = 1e-7; t < 1e-2; t *= 10) {
				mob_vacf v1, v;
				double fd = -(D0 / t) *
					    (slope_sum(&p, dir, t * exp(hs), o) -
					     slope_sum(&p, dir, t * exp(-hs), o)) /
					    (2 * hs);

				ck_assert_int_eq(mob_model_vacf_order(&p, dir, t,
								      MOB_BEND_EXACT, 1, &v1),
						 GSL_SUCCESS);
				ck_assert_int_eq(mob_model_vacf_order(&p, dir, t,
								      MOB_BEND_EXACT, o, &v),
						 GSL_SUCCESS);
				snprintf(what, sizeof what, "vacf dir %d order %d t %g",
					 d, o, t);
				bad += !tol_check(what, v.phi.val - v1.phi.val, fd, 0,
						  1e-5, 0);
			}
			mob_model_delta_order(&p, dir, 1e6, MOB_BEND_EXACT, 1, &d1, &q1);
			mob_model_delta_order(&p, dir, 1e6, MOB_BEND_EXACT, o, &dd, &q);
			snprintf(what, sizeof what, "long time dir %d order %d", d, o);
			bad += !tol_check(what, dd.val - d1.val,
					  -mob_order_wall_extra(dir, e, o), 0, 1e-6, 0);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* T_D near the wall, where the orders' walls differ: at z0 = 1.1 R the
 * first-order perpendicular wall is 1 - 9/8 eps < 0 while order 3's is
 * 0.35 > 0, so a bracket built on first order's wall refuses a T_D that
 * exists; at z0 = 1.5 R order 5's par wall (0.619, with the eps^4 term)
 * lies below first order's (0.625), so for the hard wall itself, whose
 * MSD is the wall's at every t, first order's bracket ends short of T_D
 * (the rbc membrane, far from its wall at T_D, never showed it).  At
 * z0 = 1.1 R order 5 itself fails (its perp wall is -0.085).
 * The root must satisfy MSD(T_D) = R^2 of its own order: the
 * solver stops at a log-t interval of 1e-14 and the MSD is accurate to
 * ~1e-13 (its err), so |ln(MSD/R^2)| < 1e-9 holds with a wide margin. */
START_TEST(test_td_near_wall)
{
	static const struct { mob_dir dir; double z0_over_R; int order, wall; } cases[] = {
		{ MOB_PERP, 1.1, 3, 0 }, { MOB_PAR, 1.5, 5, 1 }, { MOB_PERP, 1.5, 5, 0 },
	};
	int bad = 0;

	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		mob_params p = cases[i].wall ? wall_set(1) : mob_params_default();
		mob_model_kind model = mob_model_with_order(MOB_STEADY, cases[i].order);
		mob_td_result td;
		mob_msd m;
		char what[64];
		int st;

		p.z0 = cases[i].z0_over_R * p.R;
		snprintf(what, sizeof what, "td dir %d z0/R %g order %d",
			 (int)cases[i].dir, cases[i].z0_over_R, cases[i].order);
		st = mob_derived_td(&p, cases[i].dir, MOB_BEND_EXACT, model, &td);
		if (st) {
			fprintf(stderr, "FAIL %s: status %d (%s)\n", what, st,
				gsl_strerror(st));
			bad++;
			continue;
		}
		ck_assert_int_eq(mob_model_msd(&p, cases[i].dir, td.td.val,
					       MOB_BEND_EXACT, model, &m),
				 GSL_SUCCESS);
		bad += !tol_check(what, log(m.msd / (p.R * p.R)), 0, 0, 0, 1e-9);
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* The product kernels' time functions G, H, V of order.h against their
 * definitions by nested adaptive quadrature (no divided difference):
 * k12(u) = y1 y2 int_0^u e^{-y1 v - y2 (u - v)} dv (per unit t),
 * G = int_0^1 (1 - u) k12, H = int_0^1 u k12, V = k12(1).  Points span
 * the three regimes (series below 2, the small-exponential form above,
 * the mixed one), equal and nearly equal rates and 1e-8..1e3.  Tolerance
 * 1e-12 relative: QAG is asked for 1e-13 and both sides are sums of a few
 * positive or mildly cancelling terms (the mixed form loses < 1 digit). */
typedef struct pair_def {
	double y1, y2, u;
	gsl_integration_workspace *w;
} pair_def;

static double conv_inner(double v, void *vctx)
{
	const pair_def *c = vctx;

	return exp(-c->y1 * v - c->y2 * (c->u - v));
}

static double k12(pair_def *c, double u)
{
	gsl_function f = { conv_inner, c };
	double r, e;

	c->u = u;
	gsl_integration_qag(&f, 0, u, 0, 1e-13, 1000, 6, c->w, &r, &e);
	return c->y1 * c->y2 * r;
}

typedef struct pair_outer {
	pair_def *d;
	int kind;		/* 0: (1 - u) k12, 1: u k12 */
} pair_outer;

static double conv_outer(double u, void *vctx)
{
	const pair_outer *o = vctx;
	double k = k12(o->d, u);

	return o->kind ? u * k : (1 - u) * k;
}

static double pair_by_quadrature(double y1, double y2, int kind)
{
	gsl_integration_workspace *w1 = gsl_integration_workspace_alloc(1000);
	gsl_integration_workspace *w2 = gsl_integration_workspace_alloc(1000);
	pair_def d = { y1, y2, 0, w2 };
	pair_outer o = { &d, kind };
	gsl_function f = { conv_outer, &o };
	double r, e, pts[3] = { 0, fmin(1, 10 / fmax(y1, y2)), 1 };

	if (kind == 2)
		r = k12(&d, 1);
	else
		gsl_integration_qagp(&f, pts, pts[1] < 1 ? 3 : 2, 0, 1e-13,
				     1000, w1, &r, &e);
	gsl_integration_workspace_free(w1);
	gsl_integration_workspace_free(w2);
	return r;
}

START_TEST(test_pair_functions)
{
	static const double y[][2] = {
		{ 1e-8, 1e-8 }, { 1e-8, 0.3 }, { 0.5, 0.5 }, { 0.5, 1.9 },
		{ 1.5, 2.5 }, { 1e-6, 3 }, { 1.99, 2.01 }, { 2.5, 2.5 },
		{ 3, 3 + 1e-9 }, { 5, 40 }, { 0.1, 1e3 }, { 300, 1e3 },
	};
	int bad = 0;

	gsl_set_error_handler_off();
	for (size_t i = 0; i < sizeof y / sizeof y[0]; i++) {
		double G, H, G2, H2, want[3], got[3];
		char what[64];

		mob_order_pair_g_and_h(y[i][0], y[i][1], &G, &H);
		mob_order_pair_g_and_h(y[i][1], y[i][0], &G2, &H2);
		ck_assert(G == G2 && H == H2);	/* symmetric by construction */
		got[0] = G;
		got[1] = H;
		got[2] = mob_order_pair_v(y[i][0], y[i][1]);
		for (int k = 0; k < 3; k++) {
			want[k] = pair_by_quadrature(y[i][0], y[i][1], k);
			snprintf(what, sizeof what, "pair %c at %g, %g", "GHV"[k],
				 y[i][0], y[i][1]);
			bad += !tol_check(what, got[k], want[k], 0, 1e-12, 0);
		}
	}
	ck_assert_int_eq(bad, 0);
}
END_TEST

/* The groups at omega of a membrane with times T_s, T_l, T_b (s). */
static mob_groups groups_at(double ratio, double omega)
{
	static const double T_s = 1, T_l = 0.3, T_b = 5;
	mob_groups g = { .ratio = ratio, .T_s = T_s, .T_l = T_l, .T_b = T_b,
			 .beta = omega * T_l, .beta_t = 2 * omega * T_s,
			 .beta_b = 2 * cbrt(omega * T_b) };

	return g;
}

typedef struct diff_ctx {
	mob_dir dir;
	double ratio;
} diff_ctx;

/* What order 5 adds to order 3 (the eps^4 products and the eps^5 terms)
 * in the whole direction, per R/z0 over eps^3, as a mobility. */
static int order5_minus_3(double omega, void *vctx, double complex *m,
			  double *err)
{
	const diff_ctx *c = vctx;
	mob_groups g = groups_at(c->ratio, omega);
	static const char *parts[] = { "shear", "bending" };
	double e3 = c->ratio * c->ratio * c->ratio;

	*m = 0;
	*err = 0;
	for (int k = 0; k < 2; k++) {
		mob_cresult a, b;

		if (mob_order_steady_e(c->dir, parts[k], &g, 5, &a) ||
		    mob_order_steady_e(c->dir, parts[k], &g, 3, &b))
			return GSL_EFAILED;
		*m += (a.val - b.val) / e3;
		*err += (a.err_re + b.err_re) / e3;
	}
	return GSL_SUCCESS;
}

/* The time domain of what order 5 adds (the products' double integrals
 * with G and H of mob_order_pair_g_and_h) against the FDT of its
 * frequency domain (products of two single integrals): ratio = -Delta,
 * ratio (alpha - 1) = -t Delta'.  Tolerance 1e-10 relative (the time
 * domain's contract) plus both sides' err; the FDT is asked for 1e-11. */
START_TEST(test_products_time_domain)
{
	static const char *parts[] = { "shear", "bending" };
	int bad = 0;

	for (int d = 0; d < 2; d++)
		for (double t = 1e-3; t < 1e3; t *= 10) {
			diff_ctx c = { (mob_dir)d, 0.5 };
			mob_groups g = groups_at(c.ratio, 1);
			double e3 = c.ratio * c.ratio * c.ratio, dl = 0, tp = 0, er = 0;
			mob_result ratio, alpha;
			char what[64];
			int st = mob_fdt_msd_e(order5_minus_3, &c, t, 1e-11, &ratio,
					       &alpha);

			ck_assert(st == GSL_SUCCESS || st == GSL_ETOL);
			for (int k = 0; k < 2; k++) {
				mob_td a, b;

				ck_assert_int_eq(mob_order_td_e((mob_dir)d, parts[k], &g, t, 5, &a),
						 GSL_SUCCESS);
				ck_assert_int_eq(mob_order_td_e((mob_dir)d, parts[k], &g, t, 3, &b),
						 GSL_SUCCESS);
				dl += (a.delta.val - b.delta.val) / e3;
				tp += (a.tdp.val - b.tdp.val) / e3;
				er += (a.delta.err + b.delta.err + a.tdp.err + b.tdp.err) / e3;
			}
			snprintf(what, sizeof what, "order 5 - 3 dir %d t/T %g", d, t);
			bad += !tol_check(what, -dl, ratio.val, er, 1e-10,
					  ratio.err + er);
			bad += !tol_check(what, -tp, ratio.val * (alpha.val - 1), er,
					  1e-10, er + alpha.err * fabs(ratio.val) +
						  ratio.err);
		}
	ck_assert_int_eq(bad, 0);
}
END_TEST

START_TEST(test_refusals)
{
	mob_groups g = groups(0.5, 1, 1);
	mob_params p = mob_params_default();
	mob_mobility m;
	mob_msd msd;
	mob_cresult r;

	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "shear", &g, 2, &r), GSL_EDOM);
	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "tension", &g, 3, &r), GSL_EDOM);
	ck_assert_int_eq(mob_order_steady_e(MOB_PAR, "tension", &g, 1, &r),
			 GSL_SUCCESS);
	ck_assert(r.val == 0);
	/* the terms have bending's normal kernel alone: with tension (its
	 * group 1/T_t nonzero) they are refused, by the model too */
	g.inv_T_t = 1;
	ck_assert_int_eq(mob_order_steady_e(MOB_PERP, "bending", &g, 3, &r), GSL_EDOM);
	p.tension = 1e-6;
	ck_assert_int_eq(mob_model_mobility(&p, MOB_PERP, 1e3,
					    mob_model_with_order(MOB_STEADY, 3), &m),
			 GSL_EDOM);
	p.tension = 0;
	/* no unsteady terms: refused, not first order in disguise */
	ck_assert_int_eq(mob_model_mobility(&p, MOB_PERP, 1e3,
					    mob_model_with_order(MOB_UNSTEADY, 3), &m),
			 GSL_EDOM);
	ck_assert_int_eq(mob_model_msd(&p, MOB_PERP, 1e-4, MOB_BEND_EXACT,
				       mob_model_with_order(MOB_UNSTEADY, 3), &msd),
			 GSL_EDOM);
	/* order 1 is today's model bit for bit */
	ck_assert_int_eq(mob_model_with_order(MOB_UNSTEADY_PAPER, 1),
			 MOB_UNSTEADY_PAPER);
	ck_assert_int_eq(mob_model_order(mob_model_with_order(MOB_UNSTEADY_PAPER, 5)), 5);
}
END_TEST

/* A membrane for the least-Re-mu scan: ka = C ks (C < 0: ks = 0, ka
 * kept; C = inf: ka = inf) and T_b = tb T_l (tb = 0: kb = inf, rigid;
 * tb = inf: kb = 0). */
static mob_params scan_membrane(double eps, double C, double tb)
{
	mob_params p = mob_params_default();

	p.z0 = p.R / eps;
	if (C < 0)
		p.ks = 0;
	else
		p.ka = C * p.ks;
	p.kb = tb == 0 ? INFINITY
	       : isinf(tb) ? 0 : 4 * p.eta * pow(p.z0, 3) / (tb * mob_T_l(&p));
	return p;
}

/* min over omega of Re mu(omega)/mu0 - Re mu(0)/mu0, six points a decade
 * from 1e-4 below the slowest of T_s, T_l, T_b to 1e4 above the fastest
 * (beyond, every kernel is within 1e-8 of its limit). */
static double least_above_zero_frequency(const mob_params *p, mob_dir dir,
					 int order, double *at)
{
	double T[3] = { mob_T_s(p), mob_T_l(p), mob_T_b(p) }, lo = INFINITY,
	       hi = 0, m0 = 1 + steady_total(p, dir, 0, order), least = INFINITY;

	for (int i = 0; i < 3; i++)
		if (T[i] > 0 && isfinite(T[i])) {
			lo = fmin(lo, 1e-4 / T[i]);
			hi = fmax(hi, 1e4 / T[i]);
		}
	for (double w = lo; w <= hi; w *= pow(10, 1.0 / 6)) {
		double d = 1 + steady_total(p, dir, w, order) - m0;

		if (d < least) {
			least = d;
			*at = w;
		}
	}
	return least;
}

/* Why the guard judges order=3 and order=5 by their zero-frequency value
 * (guard.h): within its domain (that value positive) it is the least Re
 * mu over every frequency.  Each term is an integral of W(x) e^{-2x} Re
 * k, Re k = r^2/(r^2 + (omega T)^2) falling from 1 at omega = 0; first
 * order has W <= 0 (so Re mu >= its wall value), the eps^3 terms W >= 0
 * and the eps^5 terms and products of two kernels both signs, so it is
 * not a theorem beyond first order; it is measured here.  A search
 * (tools/guard_least_search.c) over R/z0 = 0.1..0.999, C = 0..inf and
 * ks = 0, T_b/T_l = 1e-8..1e8 a third of a decade apart and kb = 0,
 * inf, 40 frequencies a decade, found no
 * frequency where Re mu is below its zero-frequency value by more than
 * 2.2e-16 (rounding) except perp order 5 from R/z0 between 0.92 and
 * 0.94 on, with a stiff bending kernel (the slope at omega = 0 of its
 * shear terms per beta^2, 3/32 e - e^3/32 - 45/512 e^4 + e^5/192 with
 * the rigid bending's 5/8 in the product, turns negative at e =
 * 0.9297), where the zero-frequency value is already negative (below z0
 * = 1.1602R, e = 0.8619): refused there.  This test is that search's
 * corners, cheap: each (dir, order) at R/z0 = 0.5 and at its domain's
 * end, over seven membranes; and, to show the scan sees a dip where
 * there is one, perp order 5 at R/z0 = 0.97 with rigid bending (-3.5e-5
 * at omega T_l ~ 0.1).  Tolerance 1e-12: the terms are accurate to
 * ~1e-14 of each O(1) part (order.h). */
START_TEST(test_zero_frequency_is_least)
{
	static const struct { mob_dir dir; int order; double eps_end; } c[] = {
		{ MOB_PAR, 3, 0.999 }, { MOB_PERP, 3, 0.999 },
		{ MOB_PAR, 5, 0.999 }, { MOB_PERP, 5, 0.8619 },
	};
	static const double membrane[][2] = {	/* C, T_b/T_l */
		{ 1, 0 }, { 1, 1 }, { 0, 1e-3 }, { 100, 1e3 },
		{ INFINITY, 1 }, { -1, 1 }, { 1, INFINITY },
	};
	double at = 0, d;
	mob_params p;

	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
		for (int k = 0; k < 2; k++)
			for (size_t j = 0; j < sizeof membrane / sizeof membrane[0]; j++) {
				double eps = k ? c[i].eps_end : 0.5;

				p = scan_membrane(eps, membrane[j][0], membrane[j][1]);
				ck_assert(1 + steady_total(&p, c[i].dir, 0, c[i].order) > 0);
				d = least_above_zero_frequency(&p, c[i].dir, c[i].order, &at);
				ck_assert_msg(d > -1e-12,
					      "%s order %d R/z0 %g C %g T_b/T_l %g: Re mu %g below its zero-frequency value at omega T_l = %g",
					      c[i].dir == MOB_PAR ? "par" : "perp", c[i].order,
					      eps, membrane[j][0], membrane[j][1], d,
					      at * mob_T_l(&p));
			}
	p = scan_membrane(0.97, 1, 0);
	d = least_above_zero_frequency(&p, MOB_PERP, 5, &at);
	ck_assert_msg(d < -1e-5 && 1 + steady_total(&p, MOB_PERP, 0, 5) < 0,
		      "the dip beyond the domain: %g at omega T_l = %g", d,
		      at * mob_T_l(&p));
}
END_TEST

static Suite *order_suite(void)
{
	Suite *s = suite_create("order");
	TCase *tc = tcase_create("order");

	tcase_set_timeout(tc, 300);
	tcase_add_test(tc, test_wall_limits);
	tcase_add_test(tc, test_against_exact_wall);
	tcase_add_test(tc, test_closed_forms);
	tcase_add_test(tc, test_fdt_consistency);
	tcase_add_test(tc, test_vacf_and_long_times);
	tcase_add_test(tc, test_td_near_wall);
	tcase_add_test(tc, test_pair_functions);
	tcase_add_test(tc, test_products_time_domain);
	tcase_add_test(tc, test_refusals);
	tcase_add_test(tc, test_zero_frequency_is_least);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(order_suite());
}
