/* test_exact_unsteady.c - the exact solver with fluid inertia
 * (exact_unsteady.h): the free sphere against Stokes' admittance
 * (bulk.h), the single layer's Bessel ratios against GSL's, and the
 * steady limit against exact.h's blocks; the membrane's plane-wave
 * reflection against exact.h's steady kernels and, at the source point,
 * against the first-order unsteady parts of unsteady.h. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include "bulk.h"
#include "exact_unsteady.h"
#include "unsteady.h"
#include "wall_unsteady.h"
#include "tol.h"
#include "check_run.h"

/* Complex comparison, relative to |want|. */
static int ctol(const char *what, double complex got, double complex want,
		double tol)
{
	double a = cabs(want) * tol;

	return tol_check(what, creal(got), creal(want), 0, 0, a) &
	       tol_check(what, cimag(got), cimag(want), 0, 0, a);
}

/* The free sphere at degree 1 is Stokes' oscillating sphere: mu/mu0 =
 * 1/(1 + alpha + i omega tau_m) of bulk.h, the particle's mass included.
 * In units R = eta = omega = 1, rho = lambda^2: tau_f = lambda^2, tau_m =
 * lambda^2 (1 + 2 rhop/rho)/9.  The blocks are a few rational operations
 * on ratios good to rounding, so 1e-12 holds with margin (observed
 * ~1e-15) from lambda = 1e-3 to 30. */
START_TEST(test_free_sphere_is_stokes)
{
	static const double lam[] = { 1e-3, 0.1, 1, 3.7, 10, 30 };
	static const double rp[] = { 0, 1, 2.5 };

	for (size_t i = 0; i < sizeof lam / sizeof lam[0]; i++)
		for (size_t j = 0; j < sizeof rp / sizeof rp[0]; j++) {
			double l2 = lam[i] * lam[i];
			mob_bulk_times bt = { l2, l2 * (1 + 2 * rp[j]) / 9 };
			mob_cresult want = mob_bulk_ratio(1, bt);
			double complex mu;
			char what[64];

			ck_assert_int_eq(mob_exact_unsteady_free_mobility(
				mob_exact_unsteady_alpha(lam[i]), rp[j], &mu), 0);
			snprintf(what, sizeof what, "free lambda=%g rhop/rho=%g",
				 lam[i], rp[j]);
			ck_assert(ctol(what, mu, want.val, 1e-12));
		}
}
END_TEST

/* The exact.h steady blocks of degree l. */
static void steady_block(int l, mob_exact_unsteady_block *b)
{
	double L1 = l * (l + 1.0), den = (2 * l - 1.0) * (2 * l + 1) * (2 * l + 3);

	b->rr = 2 * L1 / den;
	b->rg = 3 * sqrt(L1) / den;
	b->gg = (2 * L1 + 3) / den;
	b->tt = 1 / (2 * l + 1.0);
}

/* alpha = 0 gives exact.h's blocks to rounding, and alpha = 1e-7 sqrt(i)
 * stays next to them (no 0/0 as alpha -> 0): by O(alpha) at l = 1, where
 * the Basset term enters through bt_1 = 1/(1 + alpha), by O(alpha^2) =
 * 1e-14 from l = 2 on. */
START_TEST(test_steady_limit)
{
	enum { L = 60 };
	mob_exact_unsteady_block b0[L], b1[L], s;
	double complex rot;

	ck_assert_int_eq(mob_exact_unsteady_blocks(0, L, b0, &rot), 0);
	ck_assert(rot == 0);
	ck_assert_int_eq(mob_exact_unsteady_blocks(
		mob_exact_unsteady_alpha(1e-7), L, b1, NULL), 0);
	for (int l = 1; l <= L; l++) {
		char what[32];

		steady_block(l, &s);
		snprintf(what, sizeof what, "steady l=%d", l);
		ck_assert(ctol(what, b0[l - 1].rr, s.rr, 4 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].rg, s.rg, 8 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].gg, s.gg, 4 * TOL_EPS));
		ck_assert(ctol(what, b0[l - 1].tt, s.tt, 2 * TOL_EPS));
		ck_assert(ctol(what, b1[l - 1].gg, s.gg, l == 1 ? 4e-7 : 1e-13));
		ck_assert(ctol(what, b1[l - 1].tt, s.tt, l == 1 ? 4e-7 : 1e-13));
	}
}
END_TEST

/* For real alpha the ratios at_l = i_{l+1}/(alpha i_l) and bt_l =
 * k_{l-1}/(alpha k_l) are GSL's scaled spherical Bessel functions (good
 * to ~1e-14 relative); the toroidal entry 1/S = 1/((2l+1) + alpha^2 (at
 * + bt)) checks both recurrences (real alpha >= 0 is inside the domain). */
START_TEST(test_ratios_against_gsl)
{
	static const double al[] = { 0.3, 2, 11 };

	for (size_t i = 0; i < sizeof al / sizeof al[0]; i++) {
		enum { L = 30 };
		mob_exact_unsteady_block b[L];
		double a = al[i];

		ck_assert_int_eq(mob_exact_unsteady_blocks(a, L, b, NULL), 0);
		for (int l = 1; l <= L; l++) {
			double at = gsl_sf_bessel_il_scaled(l + 1, a) /
				    (a * gsl_sf_bessel_il_scaled(l, a));
			double bt = gsl_sf_bessel_kl_scaled(l - 1, a) /
				    (a * gsl_sf_bessel_kl_scaled(l, a));
			char what[48];

			snprintf(what, sizeof what, "tt alpha=%g l=%d", a, l);
			ck_assert(ctol(what, b[l - 1].tt,
				       1 / ((2 * l + 1) + a * a * (at + bt)), 1e-13));
		}
	}
}
END_TEST

/* exact.h's steady reflection G_ll, G_tt, G_zz at (z, zp). */
static void steady_green(double q, double h, const mob_exact_kernels *k,
			 double z, double zp, double complex G[3])
{
	double x = q * h, B = k->beta_b * k->beta_b * k->beta_b / 8;
	double complex KA = 2 * x / (2 * x + I * k->beta);
	double complex KT = 2 * x / (2 * x + I * k->beta_t);
	double complex KB = x * x * x / (x * x * x + I * B);
	double e = exp(-q * (z + zp)) / (4 * q);

	G[0] = -e * (KA * (1 - q * z) * (1 - q * zp) + KB * q * z * q * zp);
	G[1] = -2 * e * KT;
	G[2] = -e * (KA * q * z * q * zp + KB * (1 + q * z) * (1 + q * zp));
}

/* At alpha = 0 the reflection is exact.h's three kernels with their
 * o_k, p_k vectors (a 4 x 4 solve against closed forms: 1e-12 of the
 * largest entry), and at alpha = 1e-6 sqrt(i) it differs by O(alpha) at
 * most (no 0/0 where the two kinds of waves merge). */
START_TEST(test_reflection_steady_limit)
{
	static const mob_exact_kernels k = { .beta = 0.7, .beta_t = 3.1, .beta_b = 1.9, .area = 1, .shear = 1, .bend = 1 };
	static const double qs[] = { 1e-3, 0.2, 1, 7, 60 };
	static const double zs[][2] = { { 1.5, 1.5 }, { 0.6, 2.4 }, { 3, 1 } };
	double h = 1.5;

	for (size_t i = 0; i < sizeof qs / sizeof qs[0]; i++)
		for (size_t j = 0; j < sizeof zs / sizeof zs[0]; j++)
			for (int small = 0; small < 2; small++) {
				mob_exact_unsteady_wave w;
				double complex G[3], S[3];
				double complex al = small ? mob_exact_unsteady_alpha(1e-6) : 0;
				char what[64];

				ck_assert_int_eq(mob_exact_unsteady_reflect(qs[i], al, h,
									&k, &w), 0);
				mob_exact_unsteady_green(&w, zs[j][0], zs[j][1], G);
				steady_green(qs[i], h, &k, zs[j][0], zs[j][1], S);
				for (int c = 0; c < 3; c++) {
					double big = fmax(fmax(cabs(S[0]), cabs(S[1])), cabs(S[2]));

					snprintf(what, sizeof what, "q=%g z=%g,%g c=%d a=%d",
						 qs[i], zs[j][0], zs[j][1], c, small);
					ck_assert(tol_check(what, creal(G[c]), creal(S[c]), 0, 0,
							    (small ? 1e-5 : 1e-12) * big));
					ck_assert(tol_check(what, cimag(G[c]), cimag(S[c]), 0, 0,
							    (small ? 1e-5 : 1e-12) * big));
				}
			}
}
END_TEST

/* The point force's own reflection, Delta mu/mu0 = (3/2) int q (G_ll +
 * G_tt) dq (par) or 3 int q G_zz dq (perp) at z = zp = h. */
typedef struct point_ctx {
	double h;
	double complex alpha;
	const mob_exact_kernels *k;
	int dir, im;
} point_ctx;

static double point_integrand(double q, void *p)
{
	const point_ctx *c = p;
	mob_exact_unsteady_wave w;
	double complex G[3], v;

	if (mob_exact_unsteady_reflect(q, c->alpha, c->h, c->k, &w))
		return NAN;
	mob_exact_unsteady_green(&w, c->h, c->h, G);
	v = c->dir == MOB_PAR ? 1.5 * q * (G[0] + G[1]) : 3 * q * G[2];
	return c->im ? cimag(v) : creal(v);
}

static double complex point_reflection(int dir, double h, double sigma,
				       const mob_exact_kernels *k)
{
	gsl_integration_workspace *ws = gsl_integration_workspace_alloc(500);
	point_ctx c = { h, mob_exact_unsteady_alpha(sigma / h), k, dir, 0 };
	gsl_function f = { point_integrand, &c };
	double re, im, err;

	gsl_integration_qagiu(&f, 0, 1e-14, 1e-12, 500, ws, &re, &err);
	c.im = 1;
	gsl_integration_qagiu(&f, 0, 1e-14, 1e-12, 500, ws, &im, &err);
	gsl_integration_workspace_free(ws);
	return re + I * im;
}

/* First order's unsteady membrane correction Delta mu/mu0 (unsteady.h,
 * per R/z0 there) at h for the elastic kernels k. */
static double complex first_order(int dir, const mob_exact_kernels *k,
				  double sigma, double h)
{
	mob_cresult s, b;

	if (dir == MOB_PAR) {
		mob_unsteady_par_shear_e(creal(k->beta), creal(k->beta_t), sigma,
					 1e-16, &s);
		mob_unsteady_par_bending_e(k->beta_b, sigma, 1e-16, &b);
	} else {
		mob_unsteady_perp_shear_e(creal(k->beta), sigma, 1e-16, &s);
		mob_unsteady_perp_bending_e(k->beta_b, sigma, 1e-16, &b);
	}
	return (s.val + b.val) / h;
}

/* At the source point the reflection's q-integral is the first-order
 * unsteady correction (unsteady.h, per R/z0, so divided by h here): a
 * different route (the paper's s-integrals in closed form per part)
 * through the same physics.  QAGIU to 1e-12 and unsteady.c's rounding
 * tolerance, so 1e-10 of the correction holds (observed ~1e-14); sigma from 0.3 to 8 and
 * the hard wall (moduli 0). */
START_TEST(test_reflection_is_first_order)
{
	static const mob_exact_kernels ks[] = { { .beta = 0.7, .beta_t = 3.1, .beta_b = 1.9, .area = 1, .shear = 1, .bend = 1 },
						{ .beta = 0, .beta_t = 0, .beta_b = 0, .area = 1, .shear = 1, .bend = 1 } };
	static const double sig[] = { 0.3, 2, 8 };
	double h = 2;

	for (size_t n = 0; n < sizeof ks / sizeof ks[0]; n++)
		for (size_t i = 0; i < sizeof sig / sizeof sig[0]; i++)
			for (int dir = 0; dir < 2; dir++) {
				const mob_exact_kernels *k = &ks[n];
				double complex want, got;
				char what[64];

				want = first_order(dir, k, sig[i], h);
				got = point_reflection(dir, h, sig[i], k);
				snprintf(what, sizeof what, "%s first order sigma=%g set %zu",
					 dir ? "perp" : "par", sig[i], n);
				ck_assert(ctol(what, got, want, 1e-10));
			}
}
END_TEST

/* Outside the domain: a clear refusal. */
START_TEST(test_refuses)
{
	mob_exact_unsteady_block b[2];

	ck_assert_int_eq(mob_exact_unsteady_blocks(-1, 2, b, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_blocks(1, 0, b, NULL), GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_blocks(NAN, 2, b, NULL), GSL_EDOM);
}
END_TEST

/* An elastic membrane only: complex moduli (surface viscosity, the power
 * law) and tension are not derived with inertia; their imaginary part
 * would otherwise be dropped silently. */
START_TEST(test_refuses_inelastic)
{
	mob_exact_kernels k = { .beta = 0.7, .beta_t = 3.1, .beta_b = 1.9,
				.area = 1, .shear = 1, .bend = 1 };
	mob_exact_unsteady_wave w;

	ck_assert_int_eq(mob_exact_unsteady_reflect(1, 1, 2, &k, &w),
			 GSL_SUCCESS);
	k.beta_t = 3.1 - 0.2 * I;
	ck_assert_int_eq(mob_exact_unsteady_reflect(1, 1, 2, &k, &w), GSL_EDOM);
	k.beta_t = 3.1;
	k.beta = 0.7 - 0.1 * I;
	ck_assert_int_eq(mob_exact_unsteady_reflect(1, 1, 2, &k, &w), GSL_EDOM);
	k.beta = 0.7;
	k.inv_beta_n = 0.5;
	ck_assert_int_eq(mob_exact_unsteady_reflect(1, 1, 2, &k, &w), GSL_EDOM);
}
END_TEST

/* Stage 3, the solver. */
static const mob_exact_kernels MEMBRANE = { .beta = 0.7, .beta_t = 3.1, .beta_b = 1.9, .area = 1, .shear = 1, .bend = 1 };
static const mob_exact_kernels HARD = { .beta = 0, .beta_t = 0, .beta_b = 0, .area = 1, .shear = 1, .bend = 1 };

/* sigma = 0 and sigma = 1e-12 are steady order=exact (exact.h) to 1e-10:
 * the same Galerkin with the inertial blocks at alpha = 0 and the
 * reflection's 4 x 4 solve in place of the closed-form kernels (observed
 * ~1e-13); the departure at sigma = 1e-12 is O(sigma). */
START_TEST(test_solver_steady_limit)
{
	static const double sig[] = { 0, 1e-12 };
	const mob_exact_kernels *ks[] = { &MEMBRANE, &HARD };
	double h = 1.54;

	for (int n = 0; n < 2; n++)
		for (int dir = 0; dir < 2; dir++)
			for (int i = 0; i < 2; i++) {
				mob_cresult u, s;
				char what[64];

				ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, sig[i] / h,
									0, ks[n], &u), 0);
				ck_assert_int_eq(mob_exact_mobility_e(dir, h, ks[n], &s), 0);
				snprintf(what, sizeof what, "%s steady limit set %d sigma=%g",
					 dir ? "perp" : "par", n, sig[i]);
				ck_assert(ctol(what, u.val, s.val, 1e-10));
			}
}
END_TEST

/* A hard wall far away (h = 100, L = 8) is the first-order unsteady wall
 * (wall_unsteady.h) up to the next order: |Delta mu - first order| <=
 * eps^3 (the steady wall's eps^3 coefficients are 1/8 and 1/2; observed
 * 0.09..0.6 eps^3 for sigma up to 10, while the correction itself is
 * ~eps = 1e-2 and its sigma dependence ~1e-3). */
START_TEST(test_wall_far_field)
{
	static const double sig[] = { 0.5, 3, 10 };
	double h = 100, e3 = 1 / (h * h * h);

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof sig / sizeof sig[0]; i++) {
			mob_cresult u, w;
			char what[64];

			ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, sig[i] / h, 0,
								    &HARD, &u), 0);
			ck_assert_int_eq(mob_wall_unsteady_e(dir, sig[i], &w), 0);
			snprintf(what, sizeof what, "%s wall far sigma=%g",
				 dir ? "perp" : "par", sig[i]);
			ck_assert(tol_check(what, creal(u.val), creal(w.val) / h, 0, 0, e3));
			ck_assert(tol_check(what, cimag(u.val), cimag(w.val) / h, 0, 0, e3));
		}
}
END_TEST

/* The membrane far away (h = 100) is unsteady.h's first order within
 * eps^2 of the correction, that is eps^3 (the correction is O(eps); the
 * next order's coefficient is at most the wall's 1/2). */
START_TEST(test_membrane_far_field)
{
	static const double sig[] = { 0.5, 3 };
	const mob_exact_kernels *k = &MEMBRANE;
	double h = 100, e3 = 1 / (h * h * h);

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof sig / sizeof sig[0]; i++) {
			mob_cresult u;
			double complex fo;
			char what[64];

			ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, sig[i] / h, 0,
								    k, &u), 0);
			fo = first_order(dir, k, sig[i], h);
			snprintf(what, sizeof what, "%s membrane far sigma=%g",
				 dir ? "perp" : "par", sig[i]);
			ck_assert(tol_check(what, creal(u.val), creal(fo), 0, 0, e3));
			ck_assert(tol_check(what, cimag(u.val), cimag(fo), 0, 0, e3));
		}
}
END_TEST

/* Passivity: Re mu > 0 for sigma up to 10 near contact, membrane and
 * wall, with and without the particle's mass; and err below 1e-8. */
START_TEST(test_passive)
{
	static const double sig[] = { 0.1, 1, 10 };
	const mob_exact_kernels *ks[] = { &MEMBRANE, &HARD };
	double h = 1.2;

	for (int n = 0; n < 2; n++)
		for (int dir = 0; dir < 2; dir++)
			for (size_t i = 0; i < sizeof sig / sizeof sig[0]; i++) {
				double lam = sig[i] / h, l2 = lam * lam;
				mob_bulk_times bt = { l2, l2 * (1 + 2 * n) / 9 };
				mob_cresult u, b = mob_bulk_ratio(1, bt);

				ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, lam, n,
									ks[n], &u), 0);
				ck_assert(creal(b.val + u.val) > 0);
				ck_assert(u.err_re < 1e-8 && u.err_im < 1e-8);
			}
}
END_TEST

/* At a hard wall the sqrt(omega) term of the bulk, -R lambda sqrt(i),
 * cancels (Felderhof 2005): Im mu/mu0 = O(omega) = O(sigma^2), while the
 * bulk's alone is -sigma/(h sqrt 2).  Exactly, not only at first order:
 * at sigma = 1e-3 and 1e-4, h = 1.54, |Im mu| <= sigma^2 (observed
 * 0.78 sigma^2), 1e-3 of the bulk's. */
START_TEST(test_wall_sqrt_omega_cancels)
{
	static const double sig[] = { 1e-3, 1e-4 };
	double h = 1.54;

	for (int dir = 0; dir < 2; dir++)
		for (size_t i = 0; i < sizeof sig / sizeof sig[0]; i++) {
			double lam = sig[i] / h, l2 = lam * lam;
			mob_bulk_times bt = { l2, l2 / 9 };
			mob_cresult u, b = mob_bulk_ratio(1, bt);
			double im = cimag(b.val + u.val);

			ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, lam, 0,
								    &HARD, &u), 0);
			im = cimag(b.val + u.val);
			if (!(fabs(im) <= sig[i] * sig[i]))
				fprintf(stderr, "FAIL %s Im mu = %g at sigma = %g (bulk %g)\n",
					dir ? "perp" : "par", im, sig[i], cimag(b.val));
			ck_assert(fabs(im) <= sig[i] * sig[i]);
		}
}
END_TEST

/* The fast path's err is honest against the reference of degree L + 8
 * (exact.c's truncation pair moved): a membrane near contact at sigma =
 * 3, both directions. */
START_TEST(test_err_honest)
{
	double h = 1.2, lam = 3 / h;

	for (int dir = 0; dir < 2; dir++) {
		mob_cresult u, v;
		char what[48];

		ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, lam, 0, &MEMBRANE,
							    &u), 0);
		ck_assert_int_eq(mob_exact_unsteady_delta_reference_e(dir, h, lam, 0,
								      &MEMBRANE, &v), 0);
		snprintf(what, sizeof what, "%s honest err", dir ? "perp" : "par");
		ck_assert(tol_err_honest(what, creal(u.val), creal(v.val),
					 u.err_re + v.err_re));
		ck_assert(tol_err_honest(what, cimag(u.val), cimag(v.val),
					 u.err_im + v.err_im));
		ck_assert(u.err_re < 1e-8 && u.err_im < 1e-8);
	}
}
END_TEST

/* The per-node truncation in degree (exact_unsteady.c, NODE_TOL) against
 * the whole sum: each node leaves out entries bounded by 1e-20, below
 * the rounding of the entries kept, so the two agree bit for bit
 * (observed at h = 1.2, 1.53, 5, sigma = 0.01..10, both sets and
 * directions).  1e-15 allows a few ulp of mu/mu0 ~ 1; one degree too
 * few at every node moves Delta mu by 2e-15 to 4e-14 at these h (seen:
 * both tests fail then). */
static void check_truncation(int dir, double h, double sigma)
{
	const mob_exact_kernels *ks[] = { &MEMBRANE, &HARD };

	for (int n = 0; n < 2; n++) {
		mob_cresult u, v;
		char what[80];

		ck_assert_int_eq(mob_exact_unsteady_delta_e(dir, h, sigma / h, 1,
							    ks[n], &u), 0);
		ck_assert_int_eq(mob_exact_unsteady_delta_whole_e(dir, h, sigma / h,
								  1, ks[n], &v), 0);
		snprintf(what, sizeof what, "%s truncation h=%g sigma=%g set %d",
			 dir ? "perp" : "par", h, sigma, n);
		ck_assert(tol_check(what, creal(u.val), creal(v.val), 0, 0, 1e-15));
		ck_assert(tol_check(what, cimag(u.val), cimag(v.val), 0, 0, 1e-15));
	}
}

/* One corner cheap enough for the sanitizers: the rbc set's h, perp,
 * sigma = 4 (the vortical waves' projections reach high degrees). */
START_TEST(test_truncation_rbc)
{
	check_truncation(MOB_PERP, 1.53, 4);
}
END_TEST

/* Near contact and at the rbc set's h, quasi-steady to the reach. */
START_TEST(test_truncation)
{
	static const double hs[] = { 1.2, 1.53 }, sig[] = { 0.01, 1, 10 };

	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 3; j++)
			for (int dir = 0; dir < 2; dir++)
				check_truncation(dir, hs[i], sig[j]);
}
END_TEST

/* The selections of one call (mobility's total and parts) share the
 * projections but keep their own halving levels: each is its single
 * solve bit for bit (the same sums in the same order), here with
 * selections that stop at different levels (a membrane at sigma = 4
 * halves further than the wall). */
START_TEST(test_sets_are_single_solves)
{
	mob_exact_kernels sel[3] = { MEMBRANE, HARD, MEMBRANE };
	mob_cresult r[3], one;
	double h = 5, lam = 4 / h;

	sel[2].bend = 0;
	ck_assert_int_eq(mob_exact_unsteady_delta_sets_e(MOB_PAR, h, lam, 1, 3, sel,
							  r), 0);
	for (int i = 0; i < 3; i++) {
		ck_assert_int_eq(mob_exact_unsteady_delta_e(MOB_PAR, h, lam, 1, &sel[i],
							    &one), 0);
		ck_assert(r[i].val == one.val);
		ck_assert(r[i].err_re == one.err_re && r[i].err_im == one.err_im);
	}
}
END_TEST

/* One geometry (the polar rules) serves every frequency: solves on a
 * geometry built once and reused are the per-call solves bit for bit,
 * for the fast degree; at the reference's degree L + 8, the reference. */
START_TEST(test_geometry_is_reused)
{
	static const double sig[] = { 0.3, 4 };
	mob_exact_unsteady_geom *g, *gr;
	double h = 5;

	ck_assert_int_eq(mob_exact_unsteady_geom_new(MOB_PERP, h, mob_exact_degree(h),
						     &g), 0);
	ck_assert_int_eq(mob_exact_unsteady_geom_new(MOB_PERP, h,
						     mob_exact_degree(h) + 8, &gr), 0);
	for (int i = 0; i < 2; i++) {
		mob_cresult a, b, ar, br;

		ck_assert_int_eq(mob_exact_unsteady_delta_geom_e(g, sig[i] / h, 1, 1,
								 &MEMBRANE, &a), 0);
		ck_assert_int_eq(mob_exact_unsteady_delta_e(MOB_PERP, h, sig[i] / h, 1,
							    &MEMBRANE, &b), 0);
		ck_assert(a.val == b.val && a.err_re == b.err_re);
		ck_assert_int_eq(mob_exact_unsteady_delta_geom_e(gr, sig[i] / h, 1, 1,
								 &MEMBRANE, &ar), 0);
		ck_assert_int_eq(mob_exact_unsteady_delta_reference_e(MOB_PERP, h,
			sig[i] / h, 1, &MEMBRANE, &br), 0);
		ck_assert(ar.val == br.val && ar.err_re == br.err_re);
	}
	mob_exact_unsteady_geom_free(g);
	mob_exact_unsteady_geom_free(gr);
	ck_assert_int_eq(mob_exact_unsteady_geom_new(MOB_PERP, 1.04, 20, &g), GSL_EDOM);
	ck_assert(g == NULL);
}
END_TEST

/* Outside the reach: a clear refusal. */
START_TEST(test_solver_refuses)
{
	mob_cresult u;

	ck_assert_int_eq(mob_exact_unsteady_delta_e(MOB_PERP, 1.04, 0.1, 0, &HARD, &u),
			 GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_delta_e(MOB_PERP, 2, 5.1, 0, &HARD, &u),
			 GSL_EDOM);
	ck_assert_int_eq(mob_exact_unsteady_delta_e(MOB_PAR, 2, -1, 0, &HARD, &u),
			 GSL_EDOM);
}
END_TEST

/* The solver's cases beyond the cheap far field (0.2-1.5 s each
 * natively: h <= 1.54 and the membrane at sigma >= 3, where the q rule is
 * halved up to four times) run only in the native make check: MOBSH_SKIP_HEAVY (the
 * sanitizer and valgrind passes) leaves them out. */
static Suite *suite(void)
{
	Suite *s = suite_create("exact_unsteady");
	TCase *tc = tcase_create("exact_unsteady");
	const char *skip = getenv("MOBSH_SKIP_HEAVY");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_free_sphere_is_stokes);
	tcase_add_test(tc, test_steady_limit);
	tcase_add_test(tc, test_ratios_against_gsl);
	tcase_add_test(tc, test_reflection_steady_limit);
	tcase_add_test(tc, test_reflection_is_first_order);
	tcase_add_test(tc, test_refuses);
	tcase_add_test(tc, test_refuses_inelastic);
	tcase_add_test(tc, test_wall_far_field);
	tcase_add_test(tc, test_solver_refuses);
	tcase_add_test(tc, test_truncation_rbc);
	tcase_add_test(tc, test_sets_are_single_solves);
	tcase_add_test(tc, test_geometry_is_reused);
	suite_add_tcase(s, tc);
	if (!(skip && *skip)) {
		TCase *hv = tcase_create("heavy");

		tcase_set_timeout(hv, 600);
		tcase_add_test(hv, test_solver_steady_limit);
		tcase_add_test(hv, test_wall_sqrt_omega_cancels);
		tcase_add_test(hv, test_membrane_far_field);
		tcase_add_test(hv, test_passive);
		tcase_add_test(hv, test_err_honest);
		tcase_add_test(hv, test_truncation);
		suite_add_tcase(s, hv);
	}
	return s;
}

int main(void)
{
	return mob_check_run(suite());
}
