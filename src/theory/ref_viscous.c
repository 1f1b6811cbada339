/* ref_viscous.c - the Arb twin of viscous.h's steady shear parts: the
 * closed forms of closed.h, F_n = e^z E_n(z) (acb_hypgeom_expint), at the
 * complex groups b = 1/(1/beta + i v) formed in ball arithmetic, with the
 * precision doubled until both parts are accurate (reference.h).  A route
 * independent of viscous.c's quadrature.  The time domain: the Debye
 * integrals of viscous.h by acb_calc_integrate (adaptive Gauss-Legendre in
 * balls, split at the smallest feature), the tails below x_lo and above
 * X = 60 bounded into the radius. */
#include <math.h>
#include <acb_calc.h>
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

/* b = 1/inv: 0 where inv is NULL (an infinite modulus), inf where inv
 * is 0 (no resistance). */
static void group_of_inverse(acb_t b, const acb_t inv, slong prec)
{
	if (inv == NULL)
		acb_zero(b);
	else if (acb_is_zero(inv))
		acb_indeterminate(b);	/* not finite: the term is left out */
	else
		acb_inv(b, inv, prec);
}

/* Relative radius below 1e-20 or absolute below 1e-300 in both parts. */
static int part_accurate(const arb_t x)
{
	return arb_rel_accuracy_bits(x) >= GOAL_BITS ||
	       mag_cmp_2exp_si(arb_radref(x), -997) < 0;
}

/* One evaluation at prec from the groups b (area) and bt (shear): perp
 * -(9/16) F_4(i b); par -(3/8) F_2(i bt) - (3/8) [F_2/2 - F_3 +
 * (3/4) F_4](i b). */
static void forms_of_groups(acb_t v, mob_dir dir, const acb_t b,
			    const acb_t bt, slong prec)
{
	static const double perp[1] = { -9.0 / 16 };
	static const double trans[1] = { -3.0 / 8 };
	static const double lon[3] = { -3.0 / 16, 3.0 / 8, -9.0 / 32 };

	acb_zero(v);
	if (dir == MOB_PERP) {
		add_forms(v, b, 4, 1, perp, -3.0 / 16, prec);
	} else {
		add_forms(v, b, 2, 3, lon, -3.0 / 32, prec);
		add_forms(v, bt, 2, 1, trans, -3.0 / 8, prec);
	}
}

/* forms_of_groups of the Kelvin-Voigt groups (beta, 1/beta_va) and
 * (beta_t, 1/beta_vs). */
static void viscous_forms(acb_t v, mob_dir dir, const arb_t beta,
			  const arb_t beta_t, const arb_t inv_vs,
			  const arb_t inv_va, slong prec)
{
	acb_t b, bt;

	acb_init(b);
	acb_init(bt);
	complex_group(b, beta, inv_va, prec);
	complex_group(bt, beta_t, inv_vs, prec);
	forms_of_groups(v, dir, b, bt, prec);
	acb_clear(b);
	acb_clear(bt);
}

/* forms_of_groups from the inverse groups. */
static void viscoelastic_forms(acb_t v, mob_dir dir, const acb_t inv_b,
			       const acb_t inv_bt, slong prec)
{
	acb_t b, bt;

	acb_init(b);
	acb_init(bt);
	group_of_inverse(b, inv_b, prec);
	group_of_inverse(bt, inv_bt, prec);
	forms_of_groups(v, dir, b, bt, prec);
	acb_clear(b);
	acb_clear(bt);
}

/* The inputs' midpoints are taken as exact (reference.h). */
int mob_ref_viscoelastic_steady_arb(acb_t v, mob_dir dir, const acb_t inv_b,
				    const acb_t inv_bt)
{
	acb_t b, bt;
	int st = GSL_ETOL;

	acb_init(b);
	acb_init(bt);
	if (inv_b)
		acb_get_mid(b, inv_b);
	if (inv_bt)
		acb_get_mid(bt, inv_bt);
	for (slong prec = PREC_MIN; prec <= PREC_MAX && st; prec *= 2) {
		viscoelastic_forms(v, dir, inv_b ? b : NULL,
				   inv_bt ? bt : NULL, prec);
		if (part_accurate(acb_realref(v)) &&
		    part_accurate(acb_imagref(v)))
			st = GSL_SUCCESS;
	}
	acb_clear(b);
	acb_clear(bt);
	return st;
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

/* ---- time domain (viscous.h's Debye form) -------------------------------- */

/* One term: its weight, alpha = t/T, v = 1/beta_v and, for the VACF, r =
 * 1/T.  The weights of timedomain.h: (3/4) e^{-2x} (transverse), (3/8)
 * (1 - x)^2 e^{-2x} (par longitudinal), (3/4) x^2 e^{-2x} (perp). */
enum td_weight { W_TRANS, W_PAR_LONG, W_PERP };
enum td_kind { K_DELTA, K_TDP, K_VACF };

typedef struct td_ctx {
	enum td_weight w;
	enum td_kind kind;
	arb_t alpha, v, r;
} td_ctx;

static void td_weight_at(acb_t res, const acb_t x, enum td_weight w,
			 slong prec)
{
	acb_t e;

	acb_init(e);
	switch (w) {
	case W_TRANS:
		acb_one(res);
		break;
	case W_PAR_LONG:
		acb_sub_ui(res, x, 1, prec);
		acb_sqr(res, res, prec);
		acb_mul_2exp_si(res, res, -1);
		break;
	case W_PERP:
		acb_sqr(res, x, prec);
		break;
	}
	acb_mul_ui(res, res, 3, prec);
	acb_mul_2exp_si(res, res, -2);
	acb_mul_2exp_si(e, x, 1);
	acb_neg(e, e);
	acb_exp(e, e, prec);
	acb_mul(res, res, e, prec);
	acb_clear(e);
}

/* With y = 2x, q = 1/(1 + y v) = 1 - f and s = alpha y q:
 * Delta: W [1 - q M(s)]   (f + (1 - f)(1 - M) = 1 - q M)
 * t Delta': W q (M(s) - e^{-s});  VACF: -W q^2 r y e^{-s}. */
static int td_integrand(acb_ptr res, const acb_t x, void *param, slong order,
			slong prec)
{
	const td_ctx *c = param;
	acb_t y, q, s, m, e;

	(void)order;
	acb_init(y); acb_init(q); acb_init(s); acb_init(m); acb_init(e);
	acb_mul_2exp_si(y, x, 1);
	acb_mul_arb(q, y, c->v, prec);
	acb_add_ui(q, q, 1, prec);
	acb_inv(q, q, prec);
	acb_mul(s, y, q, prec);
	acb_mul_arb(s, s, c->alpha, prec);
	acb_neg(e, s);
	acb_exp(e, e, prec);
	switch (c->kind) {
	case K_DELTA:
		mob_ref_m_eval(m, s, prec);
		acb_mul(m, m, q, prec);
		acb_sub_ui(m, m, 1, prec);
		acb_neg(m, m);
		break;
	case K_TDP:
		mob_ref_m_eval(m, s, prec);
		acb_sub(m, m, e, prec);
		acb_mul(m, m, q, prec);
		break;
	case K_VACF:
		acb_mul(m, q, q, prec);
		acb_mul(m, m, y, prec);
		acb_mul_arb(m, m, c->r, prec);
		acb_mul(m, m, e, prec);
		acb_neg(m, m);
		break;
	}
	td_weight_at(e, x, c->w, prec);
	acb_mul(res, m, e, prec);
	acb_clear(y); acb_clear(q); acb_clear(s); acb_clear(m); acb_clear(e);
	return 0;
}

static double mid_of(const arb_t x)
{
	return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

#define TD_X 60.0

/* int_X^inf W x^k <= (3/4) X^(2+k) e^{-2X}/(2 - (2 + k)/X) for every
 * weight ((1 - x)^2/2 <= x^2 there). */
static double td_upper_tail(int k)
{
	return 0.75 * pow(TD_X, 2 + k) * exp(-2 * TD_X) /
	       (2 - (2 + k) / TD_X);
}

/* The integral of one term from x_lo to TD_X plus the bounds of what lies
 * outside, into out, at rising precision. */
static int td_term(arb_t out, enum td_weight w, enum td_kind kind,
		   const arb_t alpha, const arb_t v, const arb_t r)
{
	double al = mid_of(alpha), vv = mid_of(v), rr = r ? mid_of(r) : 0;
	double xc = fmin(1, fmin(vv > 0 ? 0.5 / vv : 1, al > 0 ? 0.5 / al : 1));
	double x_lo = 1e-30 * xc, low, up;
	int m = w == W_PERP ? 2 : 0, st = GSL_ETOL;
	td_ctx c;
	acb_t res, a, b;
	mag_t tol;

	/* below x_lo: 1 - q M <= y v + s/2 <= x (2v + alpha); q (M - e^{-s})
	 * <= s/2 <= alpha x; q^2 r y e^{-s} <= 2 r x; W <= (3/4) x^m */
	low = 0.75 * pow(x_lo, m + 2) / (m + 2) *
	      (kind == K_DELTA ? 2 * vv + al : kind == K_TDP ? al : 2 * rr);
	up = kind == K_VACF ? 2 * rr * td_upper_tail(1) : td_upper_tail(0);
	c.w = w;
	c.kind = kind;
	arb_init(c.alpha); arb_init(c.v); arb_init(c.r);
	arb_set(c.alpha, alpha);
	arb_set(c.v, v);
	if (r)
		arb_set(c.r, r);
	acb_init(res); acb_init(a); acb_init(b);
	mag_init(tol);
	for (slong prec = PREC_MIN; prec <= PREC_MAX; prec *= 2) {
		acb_t p;

		acb_init(p);
		mag_set_ui_2exp_si(tol, 1, -prec - 40);
		acb_set_d(a, x_lo);
		acb_set_d(b, xc);
		st = acb_calc_integrate(res, td_integrand, &c, a, b,
					prec - 24, tol, NULL, prec) !=
		     ARB_CALC_SUCCESS;
		acb_set_d(a, TD_X);
		st |= acb_calc_integrate(p, td_integrand, &c, b, a, prec - 24,
					 tol, NULL, prec) != ARB_CALC_SUCCESS;
		acb_add(res, res, p, prec);
		acb_clear(p);
		if (st) {
			st = GSL_ETOL;
			continue;
		}
		arb_set(out, acb_realref(res));
		arb_add_error_2exp_si(out, (slong)ceil(log2(low + up)));
		if (arb_rel_accuracy_bits(out) >= GOAL_BITS ||
		    mag_cmp_2exp_si(arb_radref(out), -997) < 0) {
			st = GSL_SUCCESS;
			break;
		}
		st = GSL_ETOL;
	}
	arb_clear(c.alpha); arb_clear(c.v); arb_clear(c.r);
	acb_clear(res); acb_clear(a); acb_clear(b);
	mag_clear(tol);
	return st;
}

/* The wall (alpha = inf: T = 0, or v = inf) and no membrane (alpha = 0
 * and v = 0) are exact, and so are t Delta' and the VACF with alpha = 0
 * (their integrands vanish): 1 when one of them, with the value. */
static double td_wall(enum td_weight w)
{
	return w == W_TRANS ? 3.0 / 8 : w == W_PAR_LONG ? 3.0 / 32 : 3.0 / 16;
}

static int td_exact(arb_t out, enum td_weight w, enum td_kind kind,
		    const arb_t alpha, const arb_t v)
{
	if (arf_is_pos_inf(arb_midref(alpha)) ||
	    arf_is_pos_inf(arb_midref(v))) {
		if (kind == K_DELTA)
			arb_set_d(out, td_wall(w));
		else
			arb_zero(out);
		return 1;
	}
	/* no elastic modulus: no relaxation (t Delta', VACF), and with no
	 * viscosity either, nothing */
	if (arb_is_zero(alpha) && (kind != K_DELTA || arb_is_zero(v))) {
		arb_zero(out);
		return 1;
	}
	return 0;
}

/* out += the term (exact where td_exact applies). */
static int td_add(arb_t out, enum td_weight w, enum td_kind kind,
		  const arb_t alpha, const arb_t v, const arb_t r)
{
	arb_t t;
	int st = GSL_SUCCESS;

	arb_init(t);
	if (!td_exact(t, w, kind, alpha, v))
		st = td_term(t, w, kind, alpha, v, r);
	arb_add(out, out, t, 4 * PREC_MAX);
	arb_clear(t);
	return st;
}

/* alpha_t = a_s/2 (T = 2 T_s), r_t = inv_s/2; longitudinal a_l, inv_l. */
static void half(arb_t h, const arb_t x)
{
	arb_mul_2exp_si(h, x, -1);
}

int mob_ref_viscous_td_arb(arb_t delta, arb_t tdp, mob_dir dir,
			   const arb_t a_s, const arb_t a_l,
			   const arb_t inv_vs, const arb_t inv_va)
{
	int st = GSL_SUCCESS;

	arb_zero(delta);
	arb_zero(tdp);
	if (dir == MOB_PAR) {
		arb_t h;

		arb_init(h);
		half(h, a_s);
		st |= td_add(delta, W_TRANS, K_DELTA, h, inv_vs, NULL);
		st |= td_add(tdp, W_TRANS, K_TDP, h, inv_vs, NULL);
		arb_clear(h);
	}
	st |= td_add(delta, dir == MOB_PAR ? W_PAR_LONG : W_PERP, K_DELTA, a_l,
		     inv_va, NULL);
	st |= td_add(tdp, dir == MOB_PAR ? W_PAR_LONG : W_PERP, K_TDP, a_l,
		     inv_va, NULL);
	return st ? GSL_ETOL : GSL_SUCCESS;
}

int mob_ref_viscous_vacf_arb(arb_t v, mob_dir dir, const arb_t a_s,
			     const arb_t a_l, const arb_t inv_s,
			     const arb_t inv_l, const arb_t inv_vs,
			     const arb_t inv_va)
{
	int st = GSL_SUCCESS;

	arb_zero(v);
	if (dir == MOB_PAR) {
		arb_t h, r;

		arb_init(h);
		arb_init(r);
		half(h, a_s);
		half(r, inv_s);
		st |= td_add(v, W_TRANS, K_VACF, h, inv_vs, r);
		arb_clear(h);
		arb_clear(r);
	}
	st |= td_add(v, dir == MOB_PAR ? W_PAR_LONG : W_PERP, K_VACF, a_l,
		     inv_va, inv_l);
	return st ? GSL_ETOL : GSL_SUCCESS;
}
