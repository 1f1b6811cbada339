/* ref_wall_exact.c - Arb twins of the exact hard-wall mobilities
 * (wall_exact.h).  The perpendicular series is summed in Brenner's own
 * form, "ratio - 1" (a different route from the fast path's rearranged
 * terms: ball arithmetic absorbs the cancellation), plus the tail bound of
 * wall_exact.h evaluated in balls and added as a radius.  The parallel
 * truncated system is solved in balls by the same elimination.  The
 * working precision is doubled from 128 bits until the relative radius
 * is below 1e-20. */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include "wall_exact.h"

#define PREC_MIN 128
#define PREC_MAX 2048
#define GOAL_BITS 67 /* 2^-67 < 1e-20 */

static int good_enough(const arb_t x)
{
	return arb_rel_accuracy_bits(x) >= GOAL_BITS;
}

/* Brenner's n-th term, n(n+1)/((2n-1)(2n+3)) [(2 sinh m a + m sinh 2a)/
 * (4 sinh^2 k a - m^2 sinh^2 a) - 1], m = 2n+1, k = n+1/2. */
static void brenner_term(arb_t t, slong n, const arb_t a, const arb_t sh,
			 const arb_t sh2a, slong prec)
{
	arb_t x, num, den;

	arb_init(x);
	arb_init(num);
	arb_init(den);
	arb_mul_si(x, a, 2 * n + 1, prec);
	arb_sinh(num, x, prec);
	arb_mul_2exp_si(num, num, 1);
	arb_addmul_si(num, sh2a, 2 * n + 1, prec);
	arb_mul_2exp_si(x, x, -1);
	arb_sinh(den, x, prec);
	arb_sqr(den, den, prec);
	arb_mul_2exp_si(den, den, 2);
	arb_mul_si(x, sh, 2 * n + 1, prec);
	arb_sqr(x, x, prec);
	arb_sub(den, den, x, prec);
	arb_div(t, num, den, prec);
	arb_sub_ui(t, t, 1, prec);
	arb_mul_si(t, t, n * (n + 1), prec);
	arb_div_si(t, t, (2 * n - 1) * (2 * n + 3), prec);
	arb_clear(x);
	arb_clear(num);
	arb_clear(den);
}

/* The tail bound of wall_exact.h from M on, in balls; 0 when it does not
 * apply yet (the caller goes on summing). */
static int brenner_tail(arb_t tail, slong M, const arb_t a, const arb_t sh,
			const arb_t sh2a, slong prec)
{
	arb_t x, ex, rho, lhs, rhs;
	slong m = 2 * M + 1;
	int ok;

	arb_init(x);
	arb_init(ex);
	arb_init(rho);
	arb_init(lhs);
	arb_init(rhs);
	arb_mul_si(x, a, m, prec);
	arb_exp(ex, x, prec);
	arb_mul_si(rho, a, -2, prec);
	arb_exp(rho, rho, prec);
	arb_mul_si(rho, rho, (m + 2) * (m + 2), prec);
	arb_div_si(rho, rho, m * m, prec);
	arb_mul_2exp_si(lhs, ex, -1);
	arb_sub_ui(lhs, lhs, 2, prec);
	arb_mul_si(rhs, sh, m, prec);
	arb_sqr(rhs, rhs, prec);
	arb_sub(lhs, lhs, rhs, prec);
	arb_sub_ui(rhs, rho, 1, prec);
	ok = arb_is_negative(rhs) && arb_is_nonnegative(lhs);
	if (ok) {
		/* 0.8 A m^2 e^{-x}/(1 - rho), A = 2 + sinh 2a + sinh^2 a */
		arb_sqr(tail, sh, prec);
		arb_add(tail, tail, sh2a, prec);
		arb_add_ui(tail, tail, 2, prec);
		arb_mul_si(tail, tail, 4 * m * m, prec);
		arb_div_ui(tail, tail, 5, prec);
		arb_div(tail, tail, ex, prec);
		arb_sub_ui(rho, rho, 1, prec);
		arb_neg(rho, rho);
		arb_div(tail, tail, rho, prec);
	}
	arb_clear(x);
	arb_clear(ex);
	arb_clear(rho);
	arb_clear(lhs);
	arb_clear(rhs);
	return ok;
}

static void perp_at(arb_t lam, double h, slong prec)
{
	arb_t a, sh, sh2a, t, tail, sum;

	arb_init(a);
	arb_init(sh);
	arb_init(sh2a);
	arb_init(t);
	arb_init(tail);
	arb_init(sum);
	arb_set_d(a, h);
	arb_acosh(a, a, prec);
	arb_sinh(sh, a, prec);
	arb_mul_2exp_si(t, a, 1);
	arb_sinh(sh2a, t, prec);
	for (slong n = 1; n < 1000000; n++) {
		brenner_term(t, n, a, sh, sh2a, prec);
		arb_add(sum, sum, t, prec);
		if (!brenner_tail(tail, n + 1, a, sh, sh2a, prec))
			continue;
		arb_mul_2exp_si(t, sum, -80);
		if (arb_lt(tail, t)) {
			/* the tail lies in [0, tail]: widen the ball by it */
			arb_add_error(sum, tail);
			break;
		}
	}
	arb_mul(lam, sum, sh, prec);
	arb_mul_ui(lam, lam, 4, prec);
	arb_div_ui(lam, lam, 3, prec);
	arb_clear(a);
	arb_clear(sh);
	arb_clear(sh2a);
	arb_clear(t);
	arb_clear(tail);
	arb_clear(sum);
}

int mob_ref_wall_perp_friction(double h, double *lambda)
{
	arb_t lam;
	int status = GSL_ETOL;

	if (!(h > 1 && h <= 1e8))
		return GSL_EDOM;
	arb_init(lam);
	for (slong prec = PREC_MIN; prec <= PREC_MAX; prec *= 2) {
		perp_at(lam, h, prec);
		if (good_enough(lam)) {
			status = GSL_SUCCESS;
			break;
		}
	}
	*lambda = arf_get_d(arb_midref(lam), ARF_RND_NEAR);
	arb_clear(lam);
	return status;
}

/* ---- parallel -------------------------------------------------------------- */

typedef struct ref_oneill {
	slong N, prec;
	arb_t a, sh, cth;
	arb_ptr k, A, rt, rr, cp;
} ref_oneill;

/* r = nu a for nu a multiple of 1/2 (exact). */
static void mul_half(arb_t r, const arb_t a, double nu, slong prec)
{
	arb_mul_si(r, a, (slong)(2 * nu), prec);
	arb_mul_2exp_si(r, r, -1);
}

/* r = csch(nu a), r = exp(-nu a). */
static void csch_of(arb_t r, const arb_t a, double nu, slong prec)
{
	mul_half(r, a, nu, prec);
	arb_sinh(r, r, prec);
	arb_inv(r, r, prec);
}

static void exp_of(arb_t r, const arb_t a, double nu, slong prec)
{
	mul_half(r, a, -nu, prec);
	arb_exp(r, r, prec);
}

static void ref_oneill_init(ref_oneill *o, double h, slong N, slong prec)
{
	arb_t t, u;

	o->N = N;
	o->prec = prec;
	arb_init(o->a);
	arb_init(o->sh);
	arb_init(o->cth);
	arb_init(t);
	arb_init(u);
	o->k = _arb_vec_init(N + 2);
	o->A = _arb_vec_init(N + 2);
	o->rt = _arb_vec_init(N + 2);
	o->rr = _arb_vec_init(N + 2);
	o->cp = _arb_vec_init(N + 2);
	arb_set_d(o->a, h);
	arb_acosh(o->a, o->a, prec);
	arb_sinh(o->sh, o->a, prec);
	arb_coth(o->cth, o->a, prec);
	for (slong n = 0; n <= N + 1; n++) {
		double k = n + 0.5, m = 2 * n + 1;

		/* k_n = k coth(k a) - coth a, directly: the balls absorb it */
		mul_half(t, o->a, k, prec);
		arb_coth(t, t, prec);
		mul_half(t, t, k, prec);
		arb_sub(o->k + n, t, o->cth, prec);
		if (n == 0)
			continue;
		/* translation: sqrt2 (2 coth(k a) - coth((k-1)a) - coth((k+1)a)) */
		mul_half(t, o->a, k, prec);
		arb_coth(t, t, prec);
		arb_mul_2exp_si(o->rt + n, t, 1);
		mul_half(t, o->a, k - 1, prec);
		arb_coth(t, t, prec);
		arb_sub(o->rt + n, o->rt + n, t, prec);
		mul_half(t, o->a, k + 1, prec);
		arb_coth(t, t, prec);
		arb_sub(o->rt + n, o->rt + n, t, prec);
		arb_sqrt_ui(t, 2, prec);
		arb_mul(o->rt + n, o->rt + n, t, prec);
		/* rotation (Dean & O'Neill) */
		arb_exp(t, o->a, prec);
		arb_div_si(t, t, (slong)m - 2, prec);
		arb_neg(u, o->a);
		arb_exp(u, u, prec);
		arb_div_si(u, u, (slong)m + 2, prec);
		arb_add(t, t, u, prec);
		arb_mul_si(t, t, (slong)(m * m), prec);
		csch_of(u, o->a, k, prec);
		arb_mul(o->rr + n, t, u, prec);
		csch_of(u, o->a, k - 1, prec);
		arb_submul_si(o->rr + n, u, (slong)m - 2, prec);
		csch_of(u, o->a, k + 1, prec);
		arb_submul_si(o->rr + n, u, (slong)m + 2, prec);
		exp_of(u, o->a, k, prec);
		arb_mul(o->rr + n, o->rr + n, u, prec);
		arb_div(o->rr + n, o->rr + n, o->sh, prec);
		arb_div_si(o->rr + n, o->rr + n, (slong)m, prec);
		arb_sqrt_ui(u, 2, prec);
		arb_mul(o->rr + n, o->rr + n, u, prec);
		arb_neg(o->rr + n, o->rr + n);
	}
	arb_clear(t);
	arb_clear(u);
}

static void ref_oneill_clear(ref_oneill *o)
{
	slong n = o->N + 2;

	arb_clear(o->a);
	arb_clear(o->sh);
	arb_clear(o->cth);
	_arb_vec_clear(o->k, n);
	_arb_vec_clear(o->A, n);
	_arb_vec_clear(o->rt, n);
	_arb_vec_clear(o->rr, n);
	_arb_vec_clear(o->cp, n);
}

/* Thomas elimination of the tridiagonal system (wall_exact.c). */
static void ref_oneill_solve(ref_oneill *o, arb_srcptr rhs)
{
	slong N = o->N, prec = o->prec;
	arb_t ca, cb, lo, di, up, t;

	arb_init(ca);
	arb_init(cb);
	arb_init(lo);
	arb_init(di);
	arb_init(up);
	arb_init(t);
	arb_zero(o->A);
	arb_zero(o->A + N + 1);
	for (slong i = 1; i <= N; i++) {
		arb_mul_si(ca, o->k + i - 1, 2 * i - 1, prec);
		arb_submul_si(ca, o->k + i, 2 * i - 3, prec);
		arb_mul_si(cb, o->k + i, 2 * i + 5, prec);
		arb_submul_si(cb, o->k + i + 1, 2 * i + 3, prec);
		arb_mul_si(lo, ca, i - 1, prec);
		arb_div_si(lo, lo, 2 * i - 1, prec);
		arb_mul_si(di, ca, -i, prec);
		arb_submul_si(di, cb, i + 1, prec);
		arb_div_si(di, di, 2 * i + 1, prec);
		arb_mul_si(up, cb, i + 2, prec);
		arb_div_si(up, up, 2 * i + 3, prec);
		if (i > 1)
			arb_submul(di, lo, o->cp + i - 1, prec);
		arb_div(o->cp + i, up, di, prec);
		arb_set(t, rhs + i);
		if (i > 1)
			arb_submul(t, lo, o->A + i - 1, prec);
		arb_div(o->A + i, t, di, prec);
	}
	for (slong i = N - 1; i >= 1; i--)
		arb_submul(o->A + i, o->cp + i, o->A + i + 1, prec);
	arb_clear(ca);
	arb_clear(cb);
	arb_clear(lo);
	arb_clear(di);
	arb_clear(up);
	arb_clear(t);
}

/* The force and torque sums (wall_exact.c's oneill_sums), in balls. */
static void ref_oneill_sums(ref_oneill *o, int rot, arb_t f, arb_t g)
{
	slong prec = o->prec;
	arb_t E, C, B, D, L, t, u, e2, csk, s2;

	arb_init(E);
	arb_init(C);
	arb_init(B);
	arb_init(D);
	arb_init(L);
	arb_init(t);
	arb_init(u);
	arb_init(e2);
	arb_init(csk);
	arb_init(s2);
	arb_sqrt_ui(s2, 2, prec);
	arb_zero(f);
	arb_zero(g);
	for (slong n = 0; n <= o->N; n++) {
		double k = n + 0.5;
		slong m = 2 * n + 1, nn = n * (n + 1);
		arb_srcptr an = o->A + n, ap = o->A + n + 1, kn = o->k + n;
		arb_t am;

		arb_init(am);
		if (n >= 2)
			arb_set(am, o->A + n - 1);
		csch_of(csk, o->a, k, prec);
		exp_of(e2, o->a, m, prec);
		/* E = k_n ((n-1)n/(m-2) A_{n-1} - (n+1)(n+2)/(m+2) A_{n+1}) */
		arb_mul_si(E, am, (n - 1) * n, prec);
		arb_div_si(E, E, m - 2, prec);
		arb_mul_si(t, ap, (n + 1) * (n + 2), prec);
		arb_div_si(t, t, m + 2, prec);
		arb_sub(E, E, t, prec);
		arb_mul(E, E, kn, prec);
		arb_zero(C);
		arb_zero(B);
		if (n >= 1) {
			arb_mul_si(C, am, n - 1, prec);
			arb_div_si(C, C, m - 2, prec);
			arb_sub(C, C, an, prec);
			arb_mul_si(t, ap, n + 2, prec);
			arb_div_si(t, t, m + 2, prec);
			arb_add(C, C, t, prec);
			arb_mul(C, C, kn, prec);
			arb_mul_si(C, C, -2, prec);
			arb_mul_si(B, am, n - 1, prec);
			arb_submul_si(B, an, m, prec);
			arb_addmul_si(B, ap, n + 2, prec);
		}
		arb_mul_si(D, ap, (n + 1) * (n + 2), prec);
		arb_submul_si(D, am, (n - 1) * n, prec);
		arb_mul_2exp_si(D, D, -1);
		exp_of(u, o->a, k, prec);
		if (!rot) {
			arb_mul(t, u, csk, prec);
			arb_mul(t, t, s2, prec);
			arb_mul_2exp_si(t, t, 1);
			arb_add(E, E, t, prec);
		} else {
			exp_of(L, o->a, k - 1, prec);
			arb_div_si(L, L, m - 2, prec);
			exp_of(t, o->a, k + 1, prec);
			arb_div_si(t, t, m + 2, prec);
			arb_sub(L, L, t, prec);
			arb_div(L, L, s2, prec);
			arb_neg(L, L);
			arb_mul(t, u, s2, prec);
			arb_mul_si(t, t, m, prec);
			arb_div(u, L, o->sh, prec);
			arb_sub(t, t, u, prec);
			arb_mul(t, t, csk, prec);
			arb_add(E, E, t, prec);
			if (n >= 1) {
				arb_mul(t, u, csk, prec);
				arb_mul_2exp_si(t, t, 2);
				arb_add(C, C, t, prec);
			}
		}
		arb_add(f, f, E, prec);
		arb_addmul_si(f, C, nn, prec);
		/* (2 + e2)(nn (2 A_n + C coth) - (m - coth) E) */
		arb_mul(t, C, o->cth, prec);
		arb_addmul_si(t, an, 2, prec);
		arb_mul_si(t, t, nn, prec);
		arb_sub_si(u, o->cth, m, prec);
		arb_addmul(t, u, E, prec);
		arb_add_ui(u, e2, 2, prec);
		arb_addmul(g, t, u, prec);
		/* (2 - e2)(nn B coth - (m - coth) D) */
		arb_mul(t, B, o->cth, prec);
		arb_mul_si(t, t, nn, prec);
		arb_sub_si(u, o->cth, m, prec);
		arb_addmul(t, u, D, prec);
		arb_sub_ui(u, e2, 2, prec);
		arb_submul(g, t, u, prec);
		arb_clear(am);
	}
	arb_clear(E);
	arb_clear(C);
	arb_clear(B);
	arb_clear(D);
	arb_clear(L);
	arb_clear(t);
	arb_clear(u);
	arb_clear(e2);
	arb_clear(csk);
	arb_clear(s2);
}

/* The four functions at one precision; 1 when all are good enough. */
static int par_at(double h, slong N, slong prec, double *out)
{
	ref_oneill o;
	arb_t f, g, r[4], s2;
	int good = 1;

	arb_init(f);
	arb_init(g);
	arb_init(s2);
	for (int i = 0; i < 4; i++)
		arb_init(r[i]);
	ref_oneill_init(&o, h, N, prec);
	arb_sqrt_ui(s2, 2, prec);
	ref_oneill_solve(&o, o.rt);
	ref_oneill_sums(&o, 0, f, g);
	/* ft = sqrt2/6 sh f, tt = sh^2 g/(12 sqrt2) */
	arb_mul(r[0], f, o.sh, prec);
	arb_mul(r[0], r[0], s2, prec);
	arb_div_ui(r[0], r[0], 6, prec);
	arb_sqr(r[1], o.sh, prec);
	arb_mul(r[1], r[1], g, prec);
	arb_div(r[1], r[1], s2, prec);
	arb_div_ui(r[1], r[1], 12, prec);
	ref_oneill_solve(&o, o.rr);
	ref_oneill_sums(&o, 1, f, g);
	/* fr = -sqrt2/6 sh^2 f, tr = (1 - g sh^3/(4 sqrt2))/3 */
	arb_sqr(r[2], o.sh, prec);
	arb_mul(r[2], r[2], f, prec);
	arb_mul(r[2], r[2], s2, prec);
	arb_div_si(r[2], r[2], -6, prec);
	arb_pow_ui(r[3], o.sh, 3, prec);
	arb_mul(r[3], r[3], g, prec);
	arb_div(r[3], r[3], s2, prec);
	arb_mul_2exp_si(r[3], r[3], -2);
	arb_sub_ui(r[3], r[3], 1, prec);
	arb_div_si(r[3], r[3], -3, prec);
	for (int i = 0; i < 4; i++) {
		good = good && good_enough(r[i]);
		out[i] = arf_get_d(arb_midref(r[i]), ARF_RND_NEAR);
	}
	ref_oneill_clear(&o);
	arb_clear(f);
	arb_clear(g);
	arb_clear(s2);
	for (int i = 0; i < 4; i++)
		arb_clear(r[i]);
	return good;
}

int mob_ref_wall_par_resistance(double h, int N, double *ft, double *tt,
				double *fr, double *tr)
{
	double out[4];

	if (!(h > 1 && h <= 1e8) || N < 1)
		return GSL_EDOM;
	for (slong prec = PREC_MIN; prec <= PREC_MAX; prec *= 2) {
		if (par_at(h, N, prec, out)) {
			*ft = out[0];
			*tt = out[1];
			*fr = out[2];
			*tr = out[3];
			return GSL_SUCCESS;
		}
	}
	return GSL_ETOL;
}
