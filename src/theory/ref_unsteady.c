/* ref_unsteady.c - Arb references for the unsteady membrane corrections:
 * acb_calc_integrate of the paper's main-text s-integrands (per R/z0),
 * with r = sqrt(s^2 + i sigma^2) through acb_sqrt_analytic.
 *
 * At the quadrature nodes (balls of tiny radius) the integrand is the
 * paper's expression as written; its cancellations (r - s ~ sigma^2/2s)
 * cost bits, not correctness, at raised precision.  On the wide balls on
 * which Arb bounds the truncation error the same expression would blow up
 * by interval dependency (e^{-r} - e^{-s} on a ball of width ~ s), so there
 * the algebraically equal cancellation-free form of unsteady.c is used
 * (d = i sigma^2/(r + s), expm1); it only enters the error radii.  sigma = 0
 * uses the steady integrands of DESIGN.md §3.  [0, inf) is cut at L with
 * the tail bound of unsteady.c added to the radius.  Precision starts at
 * 128 bits and is raised until the relative radius is below 1e-20.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include <acb.h>
#include <acb_calc.h>
#include "reference.h"

enum rpart { R_PAR_SHEAR1, R_PAR_SHEAR2, R_PAR_BEND, R_PERP_SHEAR,
	     R_PERP_BEND };

struct rparams {
	enum rpart part;
	arb_srcptr g;      /* beta, beta_t or beta_b (midpoint taken as exact) */
	arb_srcptr sigma;
	double gd, sd;     /* the same rounded, for bounds and limits */
};

#define REL_GOAL 1e-20     /* reference.h */

/* A ball is "wide" (an enclosure, not a node) when its radius is above
 * 2^(-prec/2) of its magnitude. */
static int is_wide(const acb_t s, slong prec)
{
	return acb_rel_accuracy_bits(s) < prec / 2;
}

/* Integrand of the paper (main text), sigma > 0, at a node. */
static void paper_form(acb_t out, const struct rparams *p, const acb_t s,
		       const acb_t r, slong prec)
{
	acb_t t, u, w, num, den, sig2;
	arb_t g;

	acb_init(t); acb_init(u); acb_init(w); acb_init(num); acb_init(den);
	acb_init(sig2); arb_init(g);
	arb_set(g, p->g);
	acb_set_arb(sig2, p->sigma);
	acb_sqr(sig2, sig2, prec);
	acb_sub(w, r, s, prec);                 /* r - s */
	switch (p->part) {
	case R_PAR_SHEAR1:
	case R_PERP_SHEAR:
		/* 4 (r - s) s^2 - beta sigma^2 */
		acb_sqr(den, s, prec);
		acb_mul(den, den, w, prec);
		acb_mul_2exp_si(den, den, 2);
		acb_mul_arb(t, sig2, g, prec);
		acb_sub(den, den, t, prec);
		if (p->part == R_PAR_SHEAR1) {
			/* 3i/sigma^2 s^3 (r e^{-r} - s e^{-s})^2 */
			acb_neg(t, r); acb_exp(t, t, prec); acb_mul(t, t, r, prec);
			acb_neg(u, s); acb_exp(u, u, prec); acb_mul(u, u, s, prec);
			acb_sub(num, t, u, prec);
			acb_sqr(num, num, prec);
			acb_pow_ui(t, s, 3, prec);
			acb_mul(num, num, t, prec);
			acb_mul_ui(num, num, 3, prec);
		} else {
			/* 6i/sigma^2 s^5 (e^{-s} - e^{-r})^2 */
			acb_neg(t, r); acb_exp(t, t, prec);
			acb_neg(u, s); acb_exp(u, u, prec);
			acb_sub(num, u, t, prec);
			acb_sqr(num, num, prec);
			acb_pow_ui(t, s, 5, prec);
			acb_mul(num, num, t, prec);
			acb_mul_ui(num, num, 6, prec);
		}
		acb_div(num, num, sig2, prec);
		break;
	case R_PAR_SHEAR2:
		/* (3i/4) s^3 e^{-2r} / (r (beta_t r/2 - i s^2)) */
		acb_mul_arb(den, r, g, prec);
		acb_mul_2exp_si(den, den, -1);
		acb_sqr(t, s, prec);
		acb_mul_onei(t, t);
		acb_sub(den, den, t, prec);
		acb_mul(den, den, r, prec);
		acb_mul_2exp_si(t, r, 1);
		acb_neg(t, t);
		acb_exp(num, t, prec);
		acb_pow_ui(t, s, 3, prec);
		acb_mul(num, num, t, prec);
		acb_mul_ui(num, num, 3, prec);
		acb_mul_2exp_si(num, num, -2);
		break;
	case R_PAR_BEND:
	case R_PERP_BEND:
		/* 16 s^5 (r - s) - r beta_b^3 sigma^2 */
		acb_pow_ui(den, s, 5, prec);
		acb_mul(den, den, w, prec);
		acb_mul_2exp_si(den, den, 4);
		arb_pow_ui(g, g, 3, prec);
		acb_mul_arb(t, sig2, g, prec);
		acb_mul(t, t, r, prec);
		acb_sub(den, den, t, prec);
		acb_neg(t, r); acb_exp(t, t, prec);
		acb_neg(u, s); acb_exp(u, u, prec);
		if (p->part == R_PAR_BEND) {
			/* 3i/sigma^2 4 r s^7 (e^{-r} - e^{-s})^2 */
			acb_sub(num, t, u, prec);
			acb_sqr(num, num, prec);
			acb_mul(num, num, r, prec);
			acb_mul_ui(num, num, 12, prec);
		} else {
			/* 6i/sigma^2 4 s^7 (s e^{-r} - r e^{-s})^2 / r */
			acb_mul(t, t, s, prec);
			acb_mul(u, u, r, prec);
			acb_sub(num, t, u, prec);
			acb_sqr(num, num, prec);
			acb_div(num, num, r, prec);
			acb_mul_ui(num, num, 24, prec);
		}
		acb_pow_ui(t, s, 7, prec);
		acb_mul(num, num, t, prec);
		acb_div(num, num, sig2, prec);
		break;
	}
	acb_mul_onei(num, num);
	acb_div(out, num, den, prec);
	acb_clear(t); acb_clear(u); acb_clear(w); acb_clear(num);
	acb_clear(den); acb_clear(sig2); arb_clear(g);
}

/* E = expm1(-d)/d with d = i sigma^2/(r + s); also e^{-d}. */
static void stable_pieces(acb_t E, acb_t emd, acb_t q, const acb_t s,
			  const acb_t r, const arb_t sigma, slong prec)
{
	acb_t d;

	acb_init(d);
	acb_add(q, r, s, prec);
	acb_set_arb(d, sigma);
	acb_sqr(d, d, prec);
	acb_mul_onei(d, d);
	acb_div(d, d, q, prec);
	acb_neg(d, d);
	acb_expm1(emd, d, prec);
	acb_div(E, emd, d, prec);
	acb_neg(E, E);                          /* E = expm1(-d)/d */
	acb_add_ui(emd, emd, 1, prec);
	acb_clear(d);
}

/* The cancellation-free form (see unsteady.c); the s-powers that would
 * give 0/0 at s = 0 for a vanishing group are cancelled by hand. */
static void stable_form(acb_t out, const struct rparams *p, const acb_t s,
			const acb_t r, slong prec)
{
	acb_t E, emd, q, a, t, den;
	arb_t g;
	int zero = arb_is_zero(p->g);

	acb_init(E); acb_init(emd); acb_init(q); acb_init(a); acb_init(t);
	acb_init(den); arb_init(g);
	arb_set(g, p->g);
	stable_pieces(E, emd, q, s, r, p->sigma, prec);
	acb_neg(t, s);
	acb_mul_2exp_si(t, t, 1);
	acb_exp(t, t, prec);                    /* e^{-2s} */
	switch (p->part) {
	case R_PAR_SHEAR1:
	case R_PERP_SHEAR:
		if (p->part == R_PAR_SHEAR1) {
			acb_mul(a, s, E, prec);
			acb_add(a, a, emd, prec);
			acb_sqr(a, a, prec);
			acb_mul(a, a, s, prec);
			acb_mul_si(a, a, -3, prec);     /* -3 s a^2 */
		} else {
			acb_sqr(a, E, prec);
			acb_pow_ui(den, s, 3, prec);
			acb_mul(a, a, den, prec);
			acb_mul_si(a, a, -6, prec);     /* -6 s^3 E^2 */
		}
		acb_mul(a, a, t, prec);
		if (zero) {                             /* / (4 q) */
			acb_mul_2exp_si(den, q, 2);
		} else {                                /* s^2/(q(4s^2+i b q)) */
			acb_mul_arb(den, q, g, prec);
			acb_mul_onei(den, den);
			acb_sqr(t, s, prec);
			acb_mul(a, a, t, prec);
			acb_mul_2exp_si(t, t, 2);
			acb_add(den, den, t, prec);
			acb_mul(den, den, q, prec);
		}
		break;
	case R_PAR_SHEAR2:
		/* (3i/4) s^3 e^{-2s} e^{-2d} / (r (beta_t r/2 - i s^2)) */
		acb_sqr(a, emd, prec);
		acb_mul(a, a, t, prec);
		acb_mul(a, a, s, prec);
		acb_mul_onei(a, a);
		acb_mul_ui(a, a, 3, prec);
		acb_mul_2exp_si(a, a, -2);
		if (zero) {                             /* / (-i r) */
			acb_mul_onei(den, r);
			acb_neg(den, den);
		} else {
			acb_sqr(t, s, prec);
			acb_mul(a, a, t, prec);
			acb_mul_onei(t, t);
			acb_mul_arb(den, r, g, prec);
			acb_mul_2exp_si(den, den, -1);
			acb_sub(den, den, t, prec);
			acb_mul(den, den, r, prec);
		}
		break;
	case R_PAR_BEND:
	case R_PERP_BEND:
		if (p->part == R_PAR_BEND) {
			acb_sqr(a, E, prec);
			acb_mul(a, a, r, prec);
			acb_mul_si(a, a, -12, prec);    /* -12 r E^2 */
		} else {
			acb_mul(a, s, E, prec);
			acb_sub_ui(a, a, 1, prec);
			acb_sqr(a, a, prec);
			acb_div(a, a, r, prec);
			acb_mul_si(a, a, -24, prec);    /* -24 b^2/r */
		}
		acb_mul(a, a, t, prec);
		acb_sqr(t, s, prec);
		acb_mul(a, a, t, prec);                 /* times s^2 */
		if (zero) {                             /* / (16 q) */
			acb_mul_2exp_si(den, q, 4);
		} else {                /* s^5/(q (16 s^5 + i b^3 r q)) */
			arb_pow_ui(g, g, 3, prec);
			acb_pow_ui(t, s, 5, prec);
			acb_mul(a, a, t, prec);
			acb_mul_2exp_si(t, t, 4);
			acb_mul(den, r, q, prec);
			acb_mul_arb(den, den, g, prec);
			acb_mul_onei(den, den);
			acb_add(den, den, t, prec);
			acb_mul(den, den, q, prec);
		}
		break;
	}
	acb_div(out, a, den, prec);
	acb_clear(E); acb_clear(emd); acb_clear(q); acb_clear(a); acb_clear(t);
	acb_clear(den); arb_clear(g);
}

/* Steady integrands (sigma = 0), DESIGN.md §3, with s-powers cancelled for
 * a vanishing group. */
static void steady_form(acb_t out, const struct rparams *p, const acb_t s,
			slong prec)
{
	acb_t a, t, den;
	arb_t g;
	int zero = arb_is_zero(p->g);

	acb_init(a); acb_init(t); acb_init(den); arb_init(g);
	arb_set(g, p->g);
	acb_neg(t, s);
	acb_mul_2exp_si(t, t, 1);
	acb_exp(a, t, prec);                    /* e^{-2s} */
	switch (p->part) {
	case R_PAR_SHEAR1:      /* (3/4) i s (1-s)^2 / (beta - 2 i s) */
	case R_PERP_SHEAR:      /* (3/2) i s^3 / (beta - 2 i s) */
		if (p->part == R_PAR_SHEAR1) {
			acb_sub_ui(t, s, 1, prec);
			acb_sqr(t, t, prec);
			acb_mul(a, a, t, prec);
			acb_mul_ui(a, a, 3, prec);
			acb_mul_2exp_si(a, a, -2);
		} else {
			acb_sqr(t, s, prec);
			acb_mul(a, a, t, prec);
			acb_mul_ui(a, a, 3, prec);
			acb_mul_2exp_si(a, a, -1);
		}
		if (zero) {
			acb_set_si(den, -2);
		} else {
			acb_mul(a, a, s, prec);
			acb_mul_onei(a, a);
			acb_mul_onei(den, s);
			acb_mul_si(den, den, -2, prec);
			acb_add_arb(den, den, g, prec);
		}
		break;
	case R_PAR_SHEAR2:      /* (3/4) i s / (beta_t/2 - i s) */
		acb_mul_ui(a, a, 3, prec);
		acb_mul_2exp_si(a, a, -2);
		if (zero) {
			acb_set_si(den, -1);
		} else {
			acb_mul(a, a, s, prec);
			acb_mul_onei(a, a);
			acb_mul_onei(den, s);
			acb_neg(den, den);
			arb_mul_2exp_si(g, g, -1);
			acb_add_arb(den, den, g, prec);
		}
		break;
	case R_PAR_BEND:        /* (3/8) i s^5 / (beta_b^3/8 - i s^3) */
	case R_PERP_BEND:       /* (3/4) i s^3 (1+s)^2 / (beta_b^3/8 - i s^3) */
		if (p->part == R_PAR_BEND) {
			acb_sqr(t, s, prec);
			acb_mul(a, a, t, prec);
			acb_mul_ui(a, a, 3, prec);
			acb_mul_2exp_si(a, a, -3);
		} else {
			acb_add_ui(t, s, 1, prec);
			acb_sqr(t, t, prec);
			acb_mul(a, a, t, prec);
			acb_mul_ui(a, a, 3, prec);
			acb_mul_2exp_si(a, a, -2);
		}
		if (zero) {
			acb_set_si(den, -1);
		} else {
			acb_pow_ui(t, s, 3, prec);
			acb_mul(a, a, t, prec);
			acb_mul_onei(a, a);
			acb_mul_onei(den, t);
			acb_neg(den, den);
			arb_pow_ui(g, g, 3, prec);
			arb_mul_2exp_si(g, g, -3);
			acb_add_arb(den, den, g, prec);
		}
		break;
	}
	acb_div(out, a, den, prec);
	acb_clear(a); acb_clear(t); acb_clear(den); arb_clear(g);
}

static int integrand(acb_ptr out, const acb_t s, void *param, slong order,
		     slong prec)
{
	const struct rparams *p = param;
	acb_t r;
	arb_t sig2;

	if (order > 1)
		flint_abort();
	if (arb_is_zero(p->sigma)) {
		steady_form(out, p, s, prec);
		return 0;
	}
	acb_init(r);
	arb_init(sig2);
	acb_sqr(r, s, prec);
	arb_set(sig2, p->sigma);
	arb_sqr(sig2, sig2, prec);
	arb_add(acb_imagref(r), acb_imagref(r), sig2, prec);
	acb_sqrt_analytic(r, r, order != 0, prec);
	if (is_wide(s, prec))
		stable_form(out, p, s, r, prec);
	else
		paper_form(out, p, s, r, prec);
	acb_clear(r);
	arb_clear(sig2);
	return 0;
}

/* Tail bound int_L^inf |f| (as in unsteady.c, valid for L >= sigma, L > m/2),
 * times 2 for the rounding of this double computation. */
static double tail_bound(const struct rparams *p, double L)
{
	double s2 = L * L, b = p->gd, v;
	int m = 9;

	switch (p->part) {
	case R_PAR_SHEAR1:
		v = 3 * s2 * (1 + L) * (1 + L) /
		    (2 * 0.541 * fmax(4 * s2, 2 * b * L));
		break;
	case R_PAR_SHEAR2:
		v = 0.75 * s2 / (0.541 * fmax(b * L / 2, s2));
		break;
	case R_PERP_SHEAR:
		v = 3 * s2 * s2 / (0.541 * fmax(4 * s2, 2 * b * L));
		break;
	case R_PAR_BEND:
		v = 6 * s2 * s2 * L / (0.541 * fmax(8 * L * s2, pow(b, 3)));
		break;
	default:
		v = 6 * s2 * L * (1 + L) * (1 + L) /
		    (0.541 * fmax(8 * L * s2, pow(b, 3)));
		break;
	}
	return 4 * v * exp(-2 * L) / (2 - m / L);
}

/* Relative radius of the ball (largest part radius over |mid|). */
static double rel_radius(const acb_t v)
{
	double rr = mag_get_d(arb_radref(acb_realref(v)));
	double ri = mag_get_d(arb_radref(acb_imagref(v)));
	double mr = arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR);
	double mi = arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR);
	double a = hypot(mr, mi);

	if (a == 0)
		return INFINITY;
	return fmax(rr, ri) / a;
}

static int integrate_part(const struct rparams *p, acb_t res)
{
	acb_t a, b;
	mag_t tol;
	acb_calc_integrate_opt_t opt;
	double L = fmax(40, 1.01 * p->sd);
	slong prec;
	int status = GSL_ETOL;

	acb_init(a); acb_init(b); mag_init(tol);
	acb_calc_integrate_opt_init(opt);
	opt->eval_limit = 4000000;
	opt->depth_limit = 1000;
	for (prec = 128; prec <= 1024; prec *= 2) {
		double tail = tail_bound(p, L), mid;

		acb_zero(a);
		acb_set_d(b, L);
		mag_set_ui_2exp_si(tol, 1, -prec - 60);
		acb_calc_integrate(res, integrand, (void *)p, a, b, prec, tol,
				   opt, prec);
		mag_set_d(tol, tail);
		acb_add_error_mag(res, tol);
		if (rel_radius(res) < REL_GOAL) {
			status = GSL_SUCCESS;
			break;
		}
		mid = hypot(arf_get_d(arb_midref(acb_realref(res)), ARF_RND_NEAR),
			    arf_get_d(arb_midref(acb_imagref(res)), ARF_RND_NEAR));
		if (!(tail < 1e-3 * REL_GOAL * mid))
			L *= 1.5;
	}
	acb_clear(a); acb_clear(b); mag_clear(tol);
	return status;
}

/* Sum of the given parts into v (a group of INFINITY contributes exactly 0). */
static int ref_parts_ball(struct rparams *ps, int n, acb_t v)
{
	acb_t t;
	int i, status = GSL_SUCCESS;

	acb_init(t);
	acb_zero(v);
	for (i = 0; i < n; i++) {
		arb_t gm, sm;

		if (arf_is_pos_inf(arb_midref(ps[i].g)))
			continue;
		/* the midpoints, exact (reference.h) */
		arb_init(gm);
		arb_init(sm);
		arf_set(arb_midref(gm), arb_midref(ps[i].g));
		arf_set(arb_midref(sm), arb_midref(ps[i].sigma));
		ps[i].g = gm;
		ps[i].sigma = sm;
		ps[i].gd = arf_get_d(arb_midref(gm), ARF_RND_NEAR);
		ps[i].sd = arf_get_d(arb_midref(sm), ARF_RND_NEAR);
		if (integrate_part(&ps[i], t) != GSL_SUCCESS)
			status = GSL_ETOL;
		acb_add(v, v, t, 256);
		arb_clear(gm);
		arb_clear(sm);
	}
	acb_clear(t);
	return status;
}

static int bad_ball(const arb_t g, const arb_t sigma)
{
	int g_ok = arf_is_pos_inf(arb_midref(g)) ||
		   (arb_is_finite(g) && arf_sgn(arb_midref(g)) >= 0);

	return !g_ok || !arb_is_finite(sigma) ||
	       arf_sgn(arb_midref(sigma)) < 0;
}

int mob_ref_unsteady_par_shear_arb(acb_t v, const arb_t beta,
				   const arb_t beta_t, const arb_t sigma)
{
	struct rparams ps[2] = {
		{ R_PAR_SHEAR1, beta, sigma, 0, 0 },
		{ R_PAR_SHEAR2, beta_t, sigma, 0, 0 }
	};

	if (bad_ball(beta, sigma) || bad_ball(beta_t, sigma))
		return GSL_EDOM;
	return ref_parts_ball(ps, 2, v);
}

int mob_ref_unsteady_par_bending_arb(acb_t v, const arb_t beta_b,
				     const arb_t sigma)
{
	struct rparams ps[1] = { { R_PAR_BEND, beta_b, sigma, 0, 0 } };

	if (bad_ball(beta_b, sigma))
		return GSL_EDOM;
	return ref_parts_ball(ps, 1, v);
}

int mob_ref_unsteady_perp_shear_arb(acb_t v, const arb_t beta,
				    const arb_t sigma)
{
	struct rparams ps[1] = { { R_PERP_SHEAR, beta, sigma, 0, 0 } };

	if (bad_ball(beta, sigma))
		return GSL_EDOM;
	return ref_parts_ball(ps, 1, v);
}

int mob_ref_unsteady_perp_bending_arb(acb_t v, const arb_t beta_b,
				      const arb_t sigma)
{
	struct rparams ps[1] = { { R_PERP_BEND, beta_b, sigma, 0, 0 } };

	if (bad_ball(beta_b, sigma))
		return GSL_EDOM;
	return ref_parts_ball(ps, 1, v);
}

/* The double API through the ball one. */
void mob_ref_ball_of(arb_t b, double x)
{
	if (isinf(x) && x > 0)
		arb_pos_inf(b);
	else
		arb_set_d(b, x);
}

double complex mob_ref_mid_of(const acb_t v)
{
	return CMPLX(arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR),
		     arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR));
}

static int bad(double g, double sigma, double complex *v)
{
	if (isnan(g) || g < 0 || isnan(sigma) || sigma < 0 || isinf(sigma)) {
		*v = CMPLX(NAN, NAN);
		return 1;
	}
	return 0;
}

/* kind 0: par shear (g2 = beta_t), 1: par bending, 2: perp shear,
 * 3: perp bending. */
static int ref_double(int kind, double g, double g2, double sigma,
		      double complex *v)
{
	arb_t bg, bg2, bs;
	acb_t r;
	int st;

	if (bad(g, sigma, v) || (kind == 0 && bad(g2, sigma, v)))
		return GSL_EDOM;
	arb_init(bg); arb_init(bg2); arb_init(bs); acb_init(r);
	mob_ref_ball_of(bg, g);
	mob_ref_ball_of(bg2, g2);
	mob_ref_ball_of(bs, sigma);
	st = kind == 0 ? mob_ref_unsteady_par_shear_arb(r, bg, bg2, bs)
	   : kind == 1 ? mob_ref_unsteady_par_bending_arb(r, bg, bs)
	   : kind == 2 ? mob_ref_unsteady_perp_shear_arb(r, bg, bs)
	   : mob_ref_unsteady_perp_bending_arb(r, bg, bs);
	*v = mob_ref_mid_of(r);
	arb_clear(bg); arb_clear(bg2); arb_clear(bs); acb_clear(r);
	return st;
}

int mob_ref_unsteady_par_shear(double beta, double beta_t, double sigma,
			       double complex *v)
{
	return ref_double(0, beta, beta_t, sigma, v);
}

int mob_ref_unsteady_par_bending(double beta_b, double sigma,
				 double complex *v)
{
	return ref_double(1, beta_b, 0, sigma, v);
}

int mob_ref_unsteady_perp_shear(double beta, double sigma, double complex *v)
{
	return ref_double(2, beta, 0, sigma, v);
}

int mob_ref_unsteady_perp_bending(double beta_b, double sigma,
				  double complex *v)
{
	return ref_double(3, beta_b, 0, sigma, v);
}

/* ---- the bulk ------------------------------------------------------------ */

void mob_ref_bulk_exact_arb(acb_t m, const arb_t w_f, const arb_t w_m,
			    slong prec)
{
	acb_t g;

	acb_init(g);
	acb_onei(g);
	acb_mul_arb(g, g, w_f, prec);
	acb_sqrt(g, g, prec);		/* sqrt(i w_f), principal branch */
	acb_add_ui(g, g, 1, prec);
	arb_add(acb_imagref(g), acb_imagref(g), w_m, prec);
	acb_inv(m, g, prec);
	acb_clear(g);
}

void mob_ref_bulk_paper_arb(acb_t m, const arb_t R_lambda, slong prec)
{
	arb_t h;

	arb_init(h);
	arb_sqrt_ui(h, 2, prec);
	arb_div(h, R_lambda, h, prec);
	arb_neg(h, h);
	acb_set_arb_arb(m, h, h);	/* -R lambda sqrt(i) */
	acb_exp(m, m, prec);
	arb_clear(h);
}
