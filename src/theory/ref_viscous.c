/* ref_viscous.c - the Arb twin of viscous.h's steady shear parts: the
 * closed forms of closed.h, F_n = e^z E_n(z) (acb_hypgeom_expint), at the
 * complex groups b = 1/(1/beta + i v) formed in ball arithmetic, with the
 * precision doubled until both parts are accurate (reference.h).  A route
 * independent of viscous.c's quadrature. */
#include <gsl/gsl_errno.h>
#include "reference.h"

#define PREC_MIN 128
#define PREC_MAX 4096
#define GOAL_BITS 67	/* 2^-67 < 1e-20 */

/* b = 1/(1/beta + i v): 0 where beta = 0 or v = inf, -i/v where beta =
 * inf, beta where v = 0 (v NULL: no viscosity). */
static void complex_group(acb_t b, const arb_t beta, const arb_t v,
			  slong prec)
{
	int v_zero = v == NULL || arb_is_zero(v);
	int v_inf = v != NULL && arf_is_pos_inf(arb_midref(v));

	if (arb_is_zero(beta) || v_inf) {
		acb_zero(b);
	} else if (v_zero) {
		acb_set_arb(b, beta);
	} else if (arf_is_pos_inf(arb_midref(beta))) {
		acb_set_arb(b, v);
		acb_inv(b, b, prec);
		acb_mul_onei(b, b);
		acb_neg(b, b);
	} else {
		acb_t d;

		acb_init(d);
		arb_inv(acb_realref(d), beta, prec);
		arb_set(acb_imagref(d), v);
		acb_inv(b, d, prec);
		acb_clear(d);
	}
}

static int is_inf_group(const acb_t b)
{
	return !acb_is_finite(b);
}

/* acc += sum_k c[k] F_{lo+k}(i b); the wall value where b = 0, nothing
 * where b is infinite (no resistance). */
static void add_forms(acb_t acc, const acb_t b, slong lo, int n,
		      const double *c, double wall, slong prec)
{
	acb_t z, f;
	arb_t k;

	acb_init(z);
	acb_init(f);
	arb_init(k);
	if (acb_is_zero(b)) {
		arb_set_d(k, wall);
		arb_add(acb_realref(acc), acb_realref(acc), k, prec);
	} else if (!is_inf_group(b)) {
		acb_mul_onei(z, b);
		for (int i = 0; i < n; i++) {
			mob_ref_fn(f, lo + i, z, prec);
			arb_set_d(k, c[i]);
			acb_mul_arb(f, f, k, prec);
			acb_add(acc, acc, f, prec);
		}
	}
	acb_clear(z);
	acb_clear(f);
	arb_clear(k);
}

/* Relative radius below 1e-20 or absolute below 1e-300 in both parts. */
static int part_accurate(const arb_t x)
{
	return arb_rel_accuracy_bits(x) >= GOAL_BITS ||
	       mag_cmp_2exp_si(arb_radref(x), -997) < 0;
}

/* One evaluation at prec: perp -(9/16) F_4(i b); par -(3/8) F_2(i bt)
 * - (3/8) [F_2/2 - F_3 + (3/4) F_4](i b). */
static void viscous_forms(acb_t v, mob_dir dir, const arb_t beta,
			  const arb_t beta_t, const arb_t inv_vs,
			  const arb_t inv_va, slong prec)
{
	static const double perp[1] = { -9.0 / 16 };
	static const double trans[1] = { -3.0 / 8 };
	static const double lon[3] = { -3.0 / 16, 3.0 / 8, -9.0 / 32 };
	acb_t b;

	acb_init(b);
	acb_zero(v);
	complex_group(b, beta, inv_va, prec);
	if (dir == MOB_PERP) {
		add_forms(v, b, 4, 1, perp, -3.0 / 16, prec);
	} else {
		add_forms(v, b, 2, 3, lon, -3.0 / 32, prec);
		complex_group(b, beta_t, inv_vs, prec);
		add_forms(v, b, 2, 1, trans, -3.0 / 8, prec);
	}
	acb_clear(b);
}

int mob_ref_viscous_steady_arb(acb_t v, mob_dir dir, const arb_t beta,
			       const arb_t beta_t, const arb_t inv_vs,
			       const arb_t inv_va)
{
	for (slong prec = PREC_MIN; prec <= PREC_MAX; prec *= 2) {
		viscous_forms(v, dir, beta, beta_t, inv_vs, inv_va, prec);
		if (part_accurate(acb_realref(v)) &&
		    part_accurate(acb_imagref(v)))
			return GSL_SUCCESS;
	}
	return GSL_ETOL;
}
