/* ref_order.c - the Arb reference of the terms beyond first order
 * (order.h), through closed forms instead of order.c's quadrature: with
 * F_n(z) = e^z E_n(z),
 *   int x^m e^{-2x} 2x/(2x + i b) dx = (m+1)! 2^-(m+1) F_{m+2}(i b),
 *   int x^m e^{-2x} x^3/(x^3 + i bb^3/8) dx
 *       = -i (4 (m+3)!/(3 2^(m+3) bb^3)) S_{m+3},
 *   S_j = sum_k w_k F_{j+1}(w_k), w_k = bb e^{i theta_k}, theta_k = -pi/2,
 *   pi/6, 5 pi/6 (partial fractions, as closed.h).  The precision is
 * doubled until both parts are accurate to 1e-20 (the bending sums cancel
 * like bb^-(m+1) at small bb).  The transverse kernel x/(x + i bt/2) is
 * the area one with bt; the second reflection's products multiply two
 * such sums. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <acb_hypgeom.h>
#include "order.h"
#include "reference.h"

#define PREC_MIN 128
#define PREC_MAX 8192
#define GOAL_BITS 67

/* res = int x^m e^{-2x} 2x/(2x + i b) dx. */
static void area_moment(acb_t res, int m, const arb_t b, slong prec)
{
	acb_t z;
	arb_t f;

	acb_init(z);
	arb_init(f);
	arb_set(acb_imagref(z), b);
	mob_ref_fn(res, m + 2, z, prec);
	arb_fac_ui(f, (ulong)(m + 1), prec);
	arb_mul_2exp_si(f, f, -(m + 1));
	acb_mul_arb(res, res, f, prec);
	acb_clear(z);
	arb_clear(f);
}

/* res = int x^m e^{-2x} x^3/(x^3 + i bb^3/8) dx. */
static void bend_moment(acb_t res, int m, const arb_t bb, slong prec)
{
	static const int theta_sixths[3] = { -3, 1, 5 };	/* pi/6 units */
	acb_t w, f, s;
	arb_t c, t;

	acb_init(w);
	acb_init(f);
	acb_init(s);
	arb_init(c);
	arb_init(t);
	for (int k = 0; k < 3; k++) {
		arb_const_pi(t, prec);
		arb_mul_si(t, t, theta_sixths[k], prec);
		arb_div_ui(t, t, 6, prec);
		arb_sin_cos(acb_imagref(w), acb_realref(w), t, prec);
		acb_mul_arb(w, w, bb, prec);
		mob_ref_fn(f, m + 4, w, prec);
		acb_mul(f, f, w, prec);
		acb_add(s, s, f, prec);
	}
	/* times -i 4 (m+3)!/(3 2^(m+3) bb^3) */
	arb_fac_ui(c, (ulong)(m + 3), prec);
	arb_mul_2exp_si(c, c, 2 - (m + 3));
	arb_div_ui(c, c, 3, prec);
	arb_pow_ui(t, bb, 3, prec);
	arb_div(c, c, t, prec);
	acb_mul_arb(s, s, c, prec);
	acb_div_onei(res, s);
	acb_clear(w);
	acb_clear(f);
	acb_clear(s);
	arb_clear(c);
	arb_clear(t);
}

/* res = the term per R/z0 at precision prec: c eps^(power-1) sum p_m
 * moment_m; a group 0 is the hard wall (moments m!/2^(m+1)), inf none. */
static void term_value(acb_t res, const mob_order_term *t, const arb_t group,
		       const arb_t ratio, slong prec)
{
	acb_t mom;
	arb_t f;

	acb_init(mom);
	arb_init(f);
	acb_zero(res);
	for (int m = 0; m < MOB_ORDER_NPOLY; m++) {
		if (t->poly[m] == 0)
			continue;
		if (arb_is_zero(group)) {
			arb_fac_ui(f, (ulong)m, prec);
			arb_mul_2exp_si(f, f, -(m + 1));
			acb_set_arb(mom, f);
		} else if (t->kernel != MOB_KERNEL_BEND) {
			/* x/(x + i bt/2) = 2x/(2x + i bt): the area form */
			area_moment(mom, m, group, prec);
		} else {
			bend_moment(mom, m, group, prec);
		}
		arb_set_d(f, t->poly[m]);
		acb_mul_arb(mom, mom, f, prec);
		acb_add(res, res, mom, prec);
	}
	arb_pow_ui(f, ratio, (ulong)(t->power - 1), prec);
	acb_mul_arb(res, res, f, prec);
	arb_set_d(f, t->c);
	acb_mul_arb(res, res, f, prec);
	acb_clear(mom);
	arb_clear(f);
}

static int accurate(const arb_t x)
{
	return arb_is_zero(x) || arb_rel_accuracy_bits(x) >= GOAL_BITS ||
	       mag_cmp_2exp_si(arb_radref(x), -997) < 0;
}

/* The term at the midpoints of group and ratio (taken as exact, as
 * ref_steady.c does: the groups' rounding is the fast path's to bound),
 * its precision raised until both parts are accurate. */
static int term_ball(acb_t res, const mob_order_term *t, const arb_t group,
		     const arb_t ratio)
{
	arb_t g, r;
	int status = GSL_ETOL;

	if (arf_is_pos_inf(arb_midref(group))) {
		acb_zero(res);
		return GSL_SUCCESS;
	}
	arb_init(g);
	arb_init(r);
	arf_set(arb_midref(g), arb_midref(group));
	arf_set(arb_midref(r), arb_midref(ratio));
	for (slong prec = PREC_MIN; prec <= PREC_MAX; prec *= 2) {
		term_value(res, t, g, r, prec);
		if (accurate(acb_realref(res)) && accurate(acb_imagref(res))) {
			status = GSL_SUCCESS;
			break;
		}
	}
	arb_clear(g);
	arb_clear(r);
	return status;
}

/* The group of a kernel. */
static const arb_struct *kernel_group(mob_kernel_kind k, const arb_t beta,
				      const arb_t beta_t, const arb_t beta_b)
{
	switch (k) {
	case MOB_KERNEL_AREA:
		return beta;
	case MOB_KERNEL_TRANS:
		return beta_t;
	default:
		return beta_b;
	}
}

/* The second reflection's products of the part (order.h), per R/z0: each
 * factor a term of its own (c = 1, power 1), multiplied in Arb. */
static int add_products(acb_t v, mob_dir dir, const char *part,
			const arb_t beta, const arb_t beta_t,
			const arb_t beta_b, const arb_t ratio)
{
	int n, status = GSL_SUCCESS;
	const mob_order_product *pr = mob_order_products(&n);
	acb_t f[2];
	arb_t one, c;

	acb_init(f[0]);
	acb_init(f[1]);
	arb_init(one);
	arb_init(c);
	arb_one(one);
	for (int i = 0; i < n && !status; i++) {
		if (pr[i].dir != dir || strcmp(pr[i].part, part))
			continue;
		for (int k = 0; k < 2 && !status; k++) {
			mob_order_term t = { dir, part, 1, pr[i].kernel[k], 1.0,
					     { 0 } };

			memcpy(t.poly, pr[i].poly[k], sizeof t.poly);
			status = term_ball(f[k], &t,
					   kernel_group(t.kernel, beta, beta_t,
							beta_b),
					   one);
		}
		acb_mul(f[0], f[0], f[1], 2 * PREC_MAX);
		arb_pow_ui(c, ratio, 3, 2 * PREC_MAX);
		acb_mul_arb(f[0], f[0], c, 2 * PREC_MAX);
		arb_set_d(c, pr[i].c);
		acb_mul_arb(f[0], f[0], c, 2 * PREC_MAX);
		acb_add(v, v, f[0], 2 * PREC_MAX);
	}
	acb_clear(f[0]);
	acb_clear(f[1]);
	arb_clear(one);
	arb_clear(c);
	return status;
}

int mob_ref_order_steady_arb(acb_t v, mob_dir dir, const char *part,
			     const arb_t beta, const arb_t beta_t,
			     const arb_t beta_b, const arb_t ratio, int order)
{
	int n, status = GSL_SUCCESS;
	const mob_order_term *terms = mob_order_terms(&n);
	acb_t one;

	acb_zero(v);
	if (!mob_order_valid(order))
		return GSL_EDOM;
	if (order > 1 && !mob_order_has_terms(dir, part))
		return GSL_EDOM;
	acb_init(one);
	for (int i = 0; i < n && !status; i++) {
		const mob_order_term *t = &terms[i];

		if (t->dir != dir || strcmp(t->part, part) || t->power > order)
			continue;
		status = term_ball(one, t, kernel_group(t->kernel, beta, beta_t,
							 beta_b),
				   ratio);
		acb_add(v, v, one, 2 * PREC_MAX);
	}
	acb_clear(one);
	if (!status && order >= 5)
		status = add_products(v, dir, part, beta, beta_t, beta_b, ratio);
	return status;
}
