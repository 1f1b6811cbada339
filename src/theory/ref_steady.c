/* ref_steady.c - Arb references for the steady membrane corrections.
 *
 * The paper's closed forms (eqs. paraShear, paraBen, perpShear, perpBen),
 * written with F_n(z) = e^z E_n(z), evaluated in ball arithmetic.  They
 * cancel catastrophically for small and large arguments; the working
 * precision is doubled from 128 bits until both parts of the ball have a
 * relative radius below 1e-20, which makes the cancellation harmless.
 * Arguments 0 and INFINITY return the exact limits.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <acb_hypgeom.h>
#include "reference.h"

#define REF_PREC_MIN 128
#define REF_PREC_MAX 4096
#define REF_GOAL_BITS 67 /* 2^-67 < 1e-20 */

/* A closed form evaluated at precision prec for the argument x. */
typedef void (*ref_form)(acb_t res, double x, slong prec);

/* Old Arb lacks the *_d arithmetic; these multiply or divide by an exact
 * double. */
static void ref_arb_mul_d(arb_t r, const arb_t x, double d, slong prec)
{
	arb_t t;

	arb_init(t);
	arb_set_d(t, d);
	arb_mul(r, x, t, prec);
	arb_clear(t);
}

static void ref_acb_mul_d(acb_t r, const acb_t x, double d, slong prec)
{
	arb_t t;

	arb_init(t);
	arb_set_d(t, d);
	acb_mul_arb(r, x, t, prec);
	arb_clear(t);
}

static void ref_acb_div_d(acb_t r, const acb_t x, double d, slong prec)
{
	arb_t t;

	arb_init(t);
	arb_set_d(t, d);
	acb_div_arb(r, x, t, prec);
	arb_clear(t);
}

/* res = F_n(z) = e^z E_n(z). */
static void ref_fn(acb_t res, slong n, const acb_t z, slong prec)
{
	acb_t s, ez;

	acb_init(s);
	acb_init(ez);
	acb_set_si(s, n);
	acb_hypgeom_expint(res, s, z, prec);
	acb_exp(ez, z, prec);
	acb_mul(res, res, ez, prec);
	acb_clear(s);
	acb_clear(ez);
}

/* res = F_n(i x) for real x. */
static void ref_fn_imag(acb_t res, slong n, double x, slong prec)
{
	acb_t z;

	acb_init(z);
	arb_set_d(acb_imagref(z), x);
	ref_fn(res, n, z, prec);
	acb_clear(z);
}

/* res = F_1(r e^{i pi q/6}) for q in {-3, 1, 5}: the paper's
 * e^{-i b} E_1(-i b), e^{-i z_b} E_1(-i z_b), e^{-i zbar_b} E_1(-i zbar_b). */
static void ref_f1_ray(acb_t res, double r, int q, slong prec)
{
	acb_t z;

	acb_init(z);
	if (q == -3) {
		arb_set_d(acb_imagref(z), -r);
	} else {
		arb_sqrt_ui(acb_realref(z), 3, prec);
		ref_arb_mul_d(acb_realref(z), acb_realref(z),
			  q == 1 ? 0.5 * r : -0.5 * r, prec);
		arb_set_d(acb_imagref(z), 0.5 * r);
	}
	ref_fn(res, 1, z, prec);
	acb_clear(z);
}

/* Transverse part of par shear: (3/8)(-1 + i bt F_1(i bt)). */
static void ref_par_shear_t(acb_t res, double bt, slong prec)
{
	acb_t f;

	acb_init(f);
	ref_fn_imag(f, 1, bt, prec);
	acb_mul_onei(f, f);
	ref_acb_mul_d(f, f, bt, prec);
	acb_sub_ui(f, f, 1, prec);
	ref_acb_mul_d(res, f, 0.375, prec);
	acb_clear(f);
}

/* Longitudinal part of par shear:
 * (3/8)(-1/4 + b^2/8 - 3ib/8 + (-b^2/2 + (ib/2)(1 - b^2/4)) F_1(ib)). */
static void ref_par_shear_l(acb_t res, double b, slong prec)
{
	acb_t f, c, p;
	arb_t b2;

	acb_init(f);
	acb_init(c);
	acb_init(p);
	arb_init(b2);
	arb_set_d(b2, b);
	arb_sqr(b2, b2, prec);
	ref_fn_imag(f, 1, b, prec);
	/* c = -b^2/2 + i (b/2)(1 - b^2/4) */
	arb_mul_2exp_si(acb_realref(c), b2, -1);
	arb_neg(acb_realref(c), acb_realref(c));
	arb_mul_2exp_si(acb_imagref(c), b2, -2);
	arb_sub_ui(acb_imagref(c), acb_imagref(c), 1, prec);
	arb_neg(acb_imagref(c), acb_imagref(c));
	ref_arb_mul_d(acb_imagref(c), acb_imagref(c), 0.5 * b, prec);
	acb_mul(f, f, c, prec);
	/* p = -1/4 + b^2/8 - 3ib/8 */
	arb_mul_2exp_si(acb_realref(p), b2, -3);
	arb_set_d(acb_imagref(p), 0.25);
	arb_sub(acb_realref(p), acb_realref(p), acb_imagref(p), prec);
	arb_set_d(acb_imagref(p), b);	/* -3b/8 in ball arithmetic */
	arb_mul_si(acb_imagref(p), acb_imagref(p), -3, prec);
	arb_mul_2exp_si(acb_imagref(p), acb_imagref(p), -3);
	acb_add(f, f, p, prec);
	ref_acb_mul_d(res, f, 0.375, prec);
	acb_clear(f);
	acb_clear(c);
	acb_clear(p);
	arb_clear(b2);
}

/* Perp shear: (9i/(16 b)) (1 - 4 F_5(ib)). */
static void ref_perp_shear(acb_t res, double b, slong prec)
{
	acb_t f;

	acb_init(f);
	ref_fn_imag(f, 5, b, prec);
	acb_mul_si(f, f, -4, prec);
	acb_add_ui(f, f, 1, prec);
	acb_mul_onei(f, f);
	ref_acb_div_d(f, f, b, prec);
	ref_acb_mul_d(res, f, 0.5625, prec);
	acb_clear(f);
}

/* The three bending values: g0 = F_1(-i b), phi+ and phi-. */
static void ref_bending_parts(acb_t g0, acb_t php, acb_t phm, double bb,
			      slong prec)
{
	acb_t a, c;

	acb_init(a);
	acb_init(c);
	ref_f1_ray(g0, bb, -3, prec);
	ref_f1_ray(a, bb, 5, prec);	/* -i zbar_b */
	ref_f1_ray(c, bb, 1, prec);	/* -i z_b */
	acb_add(php, a, c, prec);
	acb_sub(phm, a, c, prec);
	acb_clear(a);
	acb_clear(c);
}

/* Par bending: (3/64)(-2 + (i b^3/3)(phi+ + F_1(-ib))). */
static void ref_par_bending(acb_t res, double bb, slong prec)
{
	acb_t g0, php, phm;
	arb_t b3;

	acb_init(g0);
	acb_init(php);
	acb_init(phm);
	arb_init(b3);
	ref_bending_parts(g0, php, phm, bb, prec);
	arb_set_d(b3, bb);
	arb_pow_ui(b3, b3, 3, prec);
	arb_div_ui(b3, b3, 3, prec);
	acb_add(php, php, g0, prec);
	acb_mul_arb(php, php, b3, prec);
	acb_mul_onei(php, php);
	acb_sub_ui(php, php, 2, prec);
	ref_acb_mul_d(res, php, 3.0 / 64, prec);
	acb_clear(g0);
	acb_clear(php);
	acb_clear(phm);
	arb_clear(b3);
}

/* Perp bending: (3 i b/8) ((b^2/12 + ib/6 + 1/6) phi+
 *   + (sqrt3/6)(b + i) phi- + 5i/(2b) + F_1(-ib)(b^2/12 - ib/3 - 1/3)). */
static void ref_perp_bending(acb_t res, double bb, slong prec)
{
	acb_t g0, php, phm, c, s;
	arb_t b, b2, r3;

	acb_init(g0);
	acb_init(php);
	acb_init(phm);
	acb_init(c);
	acb_init(s);
	arb_init(b);
	arb_init(b2);
	arb_init(r3);
	ref_bending_parts(g0, php, phm, bb, prec);
	arb_set_d(b, bb);
	arb_sqr(b2, b, prec);
	arb_div_ui(b2, b2, 12, prec);
	/* (b^2/12 + 1/6 + i b/6) phi+ */
	arb_set_ui(acb_realref(c), 1);
	arb_div_ui(acb_realref(c), acb_realref(c), 6, prec);
	arb_add(acb_realref(c), acb_realref(c), b2, prec);
	arb_div_ui(acb_imagref(c), b, 6, prec);
	acb_mul(s, c, php, prec);
	/* (sqrt3/6)(b + i) phi- */
	arb_set(acb_realref(c), b);
	arb_one(acb_imagref(c));
	acb_mul(c, c, phm, prec);
	arb_sqrt_ui(r3, 3, prec);
	arb_div_ui(r3, r3, 6, prec);
	acb_mul_arb(c, c, r3, prec);
	acb_add(s, s, c, prec);
	/* (b^2/12 - 1/3 - i b/3) F_1(-ib) */
	arb_set_ui(acb_realref(c), 1);
	arb_div_ui(acb_realref(c), acb_realref(c), 3, prec);
	arb_sub(acb_realref(c), b2, acb_realref(c), prec);
	arb_div_ui(acb_imagref(c), b, 3, prec);
	arb_neg(acb_imagref(c), acb_imagref(c));
	acb_mul(c, c, g0, prec);
	acb_add(s, s, c, prec);
	/* + 5i/(2b) */
	arb_set_ui(acb_realref(c), 5);
	arb_div(acb_realref(c), acb_realref(c), b, prec);
	arb_mul_2exp_si(acb_realref(c), acb_realref(c), -1);
	arb_add(acb_imagref(s), acb_imagref(s), acb_realref(c), prec);
	/* times 3 i b/8 */
	acb_mul_arb(s, s, b, prec);
	acb_mul_onei(s, s);
	ref_acb_mul_d(res, s, 0.375, prec);
	acb_clear(g0);
	acb_clear(php);
	acb_clear(phm);
	acb_clear(c);
	acb_clear(s);
	arb_clear(b);
	arb_clear(b2);
	arb_clear(r3);
}

/* Relative radius below 1e-20, or absolute below 1e-300 (reference.h). */
static int ref_part_accurate(const arb_t x)
{
	return arb_rel_accuracy_bits(x) >= REF_GOAL_BITS ||
	       mag_cmp_2exp_si(arb_radref(x), -997) < 0;
}

static int ref_accurate(const acb_t v)
{
	return ref_part_accurate(acb_realref(v)) &&
	       ref_part_accurate(acb_imagref(v));
}

static double complex ref_mid(const acb_t v)
{
	return arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR) +
	       I * arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR);
}

/* Raise the precision until form(x) is accurate; *v = its midpoint. */
static int ref_eval(ref_form form, double x, double complex *v)
{
	acb_t res;
	slong prec;
	int status = GSL_ETOL;

	acb_init(res);
	for (prec = REF_PREC_MIN; prec <= REF_PREC_MAX; prec *= 2) {
		form(res, x, prec);
		if (ref_accurate(res)) {
			status = GSL_SUCCESS;
			break;
		}
	}
	*v = ref_mid(res);
	acb_clear(res);
	return status;
}

static int ref_bad(double x)
{
	return !(x >= 0);	/* negative or NaN */
}

int mob_ref_steady_par_shear(double beta, double beta_t, double complex *v)
{
	double complex l = -3.0 / 32, t = -3.0 / 8;
	int st = GSL_SUCCESS;

	if (ref_bad(beta) || ref_bad(beta_t))
		return GSL_EDOM;
	if (isinf(beta))
		l = 0;
	else if (beta > 0)
		st = ref_eval(ref_par_shear_l, beta, &l);
	if (isinf(beta_t))
		t = 0;
	else if (beta_t > 0 && st == GSL_SUCCESS)
		st = ref_eval(ref_par_shear_t, beta_t, &t);
	*v = l + t;
	return st;
}

int mob_ref_steady_par_bending(double beta_b, double complex *v)
{
	if (ref_bad(beta_b))
		return GSL_EDOM;
	*v = beta_b == 0 ? -3.0 / 32 : 0;
	if (beta_b == 0 || isinf(beta_b))
		return GSL_SUCCESS;
	return ref_eval(ref_par_bending, beta_b, v);
}

int mob_ref_steady_perp_shear(double beta, double complex *v)
{
	if (ref_bad(beta))
		return GSL_EDOM;
	*v = beta == 0 ? -3.0 / 16 : 0;
	if (beta == 0 || isinf(beta))
		return GSL_SUCCESS;
	return ref_eval(ref_perp_shear, beta, v);
}

int mob_ref_steady_perp_bending(double beta_b, double complex *v)
{
	if (ref_bad(beta_b))
		return GSL_EDOM;
	*v = beta_b == 0 ? -15.0 / 16 : 0;
	if (beta_b == 0 || isinf(beta_b))
		return GSL_SUCCESS;
	return ref_eval(ref_perp_bending, beta_b, v);
}
