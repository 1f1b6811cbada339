/* ref_rotation.c - Arb references of the rotational mobility and the
 * coupling (ref_rotation.h). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <acb_hypgeom.h>
#include "ref_rotation.h"
#include "reference.h"

#define PREC_MIN 128
#define PREC_MAX 4096
#define GOAL_BITS 67 /* 2^-67 < 1e-20 */

/* One kernel of one group at precision prec (the group's midpoint). */
typedef void (*kernel_fn)(acb_t res, const arb_t g, slong prec);

/* res = -(m!/2^(m+1)) F_{m+1}(i b). */
static void k_m(acb_t res, const arb_t b, slong m, slong prec)
{
	acb_t z;
	arb_t f;

	acb_init(z);
	arb_init(f);
	arb_set(acb_imagref(z), b);
	mob_ref_fn(res, m + 1, z, prec);
	arb_fac_ui(f, (ulong)m, prec);
	arb_mul_2exp_si(f, f, -(m + 1));
	arb_neg(f, f);
	acb_mul_arb(res, res, f, prec);
	acb_clear(z);
	arb_clear(f);
}

static void k3(acb_t res, const arb_t b, slong prec)
{
	k_m(res, b, 3, prec);
}

static void k2(acb_t res, const arb_t b, slong prec)
{
	k_m(res, b, 2, prec);
}

/* res = (5 i/(2 bb^3)) sum_k w_k F_6(w_k). */
static void half_b5(acb_t res, const arb_t bb, slong prec)
{
	static const int sixths[3] = { -3, 1, 5 }; /* theta_k in pi/6 */
	acb_t w, f;
	arb_t b3;

	acb_init(w);
	acb_init(f);
	arb_init(b3);
	acb_zero(res);
	for (int k = 0; k < 3; k++) {
		arb_t t;

		arb_init(t);
		arb_const_pi(t, prec);
		arb_mul_si(t, t, sixths[k], prec);
		arb_div_ui(t, t, 6, prec);
		arb_sin_cos(acb_imagref(w), acb_realref(w), t, prec);
		acb_mul_arb(w, w, bb, prec);
		mob_ref_fn(f, 6, w, prec);
		acb_mul(f, f, w, prec);
		acb_add(res, res, f, prec);
		arb_clear(t);
	}
	arb_pow_ui(b3, bb, 3, prec);
	acb_div_arb(res, res, b3, prec);
	acb_mul_onei(res, res);
	acb_mul_ui(res, res, 5, prec);
	acb_mul_2exp_si(res, res, -1);
	acb_clear(w);
	acb_clear(f);
	arb_clear(b3);
}

/* Relative radius below 1e-20, or absolute below 1e-300. */
static int part_accurate(const arb_t x)
{
	return arb_rel_accuracy_bits(x) >= GOAL_BITS ||
	       mag_cmp_2exp_si(arb_radref(x), -997) < 0;
}

static int accurate(const acb_t v)
{
	return part_accurate(acb_realref(v)) && part_accurate(acb_imagref(v));
}

static int bad_group(const arb_t g)
{
	return !arb_is_finite(g) ? !arf_is_pos_inf(arb_midref(g))
				 : arf_sgn(arb_midref(g)) < 0;
}

/* One term c K(g) of a part, and the parts as rotation.h writes them. */
enum { G_BETA, G_BETA_T, G_BETA_B };
/* The time-domain twin of a kernel (rotation_td.h): Delta and t Delta'
 * (vacf NULL) or the VACF (delta NULL) of c K at the scales a = t/T_g,
 * inv = 1/T_g of the group's time. */
typedef int (*td_fn)(arb_t delta, arb_t tdp, arb_t vacf, const arb_t a,
		     const arb_t inv, const mob_ref_args *ra);

static int k3_td(arb_t delta, arb_t tdp, arb_t vacf, const arb_t a,
		 const arb_t inv, const mob_ref_args *ra);
static int b5_td(arb_t delta, arb_t tdp, arb_t vacf, const arb_t a,
		 const arb_t inv, const mob_ref_args *ra);

typedef struct term {
	double c;
	kernel_fn f;
	int group;
	double at0;   /* K at g = 0 (the hard wall); 0 at g = +inf */
	td_fn td;     /* its time domain (NULL: none, the coupling's K_2) */
} term;

#define MAX_TERMS 3
typedef struct part_terms {
	int n;
	term t[MAX_TERMS];
} part_terms;

static const part_terms parts[MOB_ROT_KINDS_][2] = {
	[MOB_ROT_PAR] = {
		{ 2, { { 1, k3, G_BETA, -1.0 / 8, k3_td },
		       { 0.5, k3, G_BETA_T, -1.0 / 8, k3_td } } },
		{ 1, { { 1, half_b5, G_BETA_B, -1.0 / 8, b5_td } } } },
	[MOB_ROT_PERP] = {
		{ 1, { { 1, k3, G_BETA_T, -1.0 / 8, k3_td } } },
		{ 0, { { 0, NULL, 0, 0, NULL } } } },
	[MOB_ROT_COUPLING] = {
		{ 3, { { 1, k3, G_BETA, -1.0 / 8, k3_td },
		       { -1, k2, G_BETA, -1.0 / 8, NULL },
		       { -1, k2, G_BETA_T, -1.0 / 8, NULL } } },
		{ 1, { { 1, half_b5, G_BETA_B, -1.0 / 8, b5_td } } } },
};

/* v = c K(g) at precision prec (g's midpoint exact in gm). */
static void term_at(acb_t v, const term *t, const arb_t gm, slong prec)
{
	arb_t c;

	arb_init(c);
	arb_set_d(c, t->c);
	if (arf_is_pos_inf(arb_midref(gm)))
		acb_zero(v);
	else if (arb_is_zero(gm))
		acb_set_d(v, t->at0);
	else
		t->f(v, gm, prec);
	acb_mul_arb(v, v, c, prec);
	arb_clear(c);
}

/* v = the sum of a part's terms at precision prec (gm: the groups'
 * midpoints, exact). */
static void part_at(const part_terms *pt, arb_t gm[3], acb_t v, slong prec)
{
	acb_t t;

	acb_init(t);
	acb_zero(v);
	for (int i = 0; i < pt->n; i++) {
		term_at(t, &pt->t[i], gm[pt->t[i].group], prec);
		acb_add(v, v, t, prec);
	}
	acb_clear(t);
}

/* Both parts and their sum, the precision raised until all three are
 * accurate (the coupling's total is far below its parts at low
 * frequency, where they cancel). */
static int kind_value(mob_rot_kind kind, arb_srcptr g[3], arb_srcptr beta_n,
		      acb_t shear, acb_t bending, acb_t total)
{
	arb_t gm[3];
	acb_t tb;
	int status = GSL_ETOL;

	if (beta_n && kind == MOB_ROT_COUPLING)
		return GSL_EUNIMPL; /* as rotation.c: bending alone */
	acb_init(tb);
	if (beta_n && kind == MOB_ROT_PAR) { /* 4/3 of the par normal part */
		int st = mob_ref_tension_steady_arb(tb, MOB_PAR, g[2], beta_n);

		acb_mul_ui(tb, tb, 4, PREC_MAX);
		acb_div_ui(tb, tb, 3, PREC_MAX);
		if (st) {
			acb_clear(tb);
			return st;
		}
	}
	for (int p = 0; p < 2; p++)
		for (int i = 0; i < parts[kind][p].n; i++)
			if (bad_group(g[parts[kind][p].t[i].group]))
				return GSL_EDOM;
	for (int k = 0; k < 3; k++) {
		arb_init(gm[k]);
		arf_set(arb_midref(gm[k]), arb_midref(g[k])); /* exact */
	}
	for (slong prec = PREC_MIN; status && prec <= PREC_MAX; prec *= 2) {
		part_at(&parts[kind][0], gm, shear, prec);
		if (beta_n)
			acb_set(bending, tb);
		else
			part_at(&parts[kind][1], gm, bending, prec);
		acb_add(total, shear, bending, prec);
		if (accurate(shear) && accurate(bending) && accurate(total))
			status = GSL_SUCCESS;
	}
	for (int k = 0; k < 3; k++)
		arb_clear(gm[k]);
	acb_clear(tb);
	return status;
}

int mob_ref_rotation_arb(mob_rot_kind kind, const arb_t beta,
			 const arb_t beta_t, const arb_t beta_b,
			 arb_srcptr beta_n, acb_t shear, acb_t bending,
			 acb_t total)
{
	arb_srcptr g[3] = { beta, beta_t, beta_b };

	if (kind < 0 || kind >= MOB_ROT_KINDS_)
		return GSL_EINVAL;
	return kind_value(kind, g, beta_n, shear, bending, total);
}

int mob_ref_rotation(mob_rot_kind kind, double beta, double beta_t,
		     double beta_b, double complex *shear,
		     double complex *bending, double complex *total)
{
	arb_t b, bt, bb;
	acb_t s, g, t;
	int st;

	if (!(beta >= 0) || !(beta_t >= 0) || !(beta_b >= 0))
		return GSL_EDOM;
	arb_init(b);
	arb_init(bt);
	arb_init(bb);
	acb_init(s);
	acb_init(g);
	acb_init(t);
	mob_ref_ball_of(b, beta);
	mob_ref_ball_of(bt, beta_t);
	mob_ref_ball_of(bb, beta_b);
	st = mob_ref_rotation_arb(kind, b, bt, bb, NULL, s, g, t);
	*shear = mob_ref_mid_of(s);
	*bending = mob_ref_mid_of(g);
	*total = mob_ref_mid_of(t);
	arb_clear(b);
	arb_clear(bt);
	arb_clear(bb);
	acb_clear(s);
	acb_clear(g);
	acb_clear(t);
	return st;
}

/* ---- the time domain (rotation_td.h) -------------------------------------- */

#define TD_PREC 256

/* x *= num/den (small integers: exact as a ball). */
static void mul_ratio(arb_t x, slong num, ulong den)
{
	arb_mul_si(x, x, num, TD_PREC);
	arb_div_ui(x, x, den, TD_PREC);
}

/* x *= c for a double c (exact as a ball). */
static void mul_c(arb_t x, double c)
{
	arb_t b;

	arb_init(b);
	arb_set_d(b, c);
	arb_mul(x, x, b, TD_PREC);
	arb_clear(b);
}

/* K_3(g) is -(1/2) int x^2 e^{-2x} 2x/(2x + i omega T_g): (2/3) of the
 * translational perp shear (reference.h) at T_l = T_g, which takes a =
 * t/T_l and doubles it itself. */
static int k3_td(arb_t delta, arb_t tdp, arb_t vacf, const arb_t a,
		 const arb_t inv, const mob_ref_args *ra)
{
	int st;

	(void)ra;
	if (vacf) {
		st = mob_ref_vacf_perp_shear_arb(vacf, a, inv);
		mul_ratio(vacf, 2, 3);
		return st;
	}
	st = mob_ref_td_perp_shear_arb(delta, tdp, a);
	mul_ratio(delta, 2, 3);
	mul_ratio(tdp, 2, 3);
	return st;
}

/* (1/2) int i x^5 e^{-2x}/(bb^3/8 - i x^3) is -(1/2) int x^2 e^{-2x}
 * x^3/(x^3 + i omega T_b): (4/3) of the translational par bending. */
static int b5_td(arb_t delta, arb_t tdp, arb_t vacf, const arb_t a,
		 const arb_t inv, const mob_ref_args *ra)
{
	int st;

	if (vacf) {	/* with tension (ra->a_t given) its normal kernel */
		st = ra->a_t ? mob_ref_tension_vacf_arb(vacf, MOB_PAR, a, ra->a_t,
							inv, ra->inv_t)
			     : mob_ref_vacf_par_bending_arb(vacf, a, inv);
		mul_ratio(vacf, 4, 3);
		return st;
	}
	st = ra->a_t ? mob_ref_tension_td_arb(delta, tdp, MOB_PAR, a, ra->a_t)
		     : mob_ref_td_par_bending_arb(delta, tdp, a);
	mul_ratio(delta, 4, 3);
	mul_ratio(tdp, 4, 3);
	return st;
}

/* The scales of a term's group time T_g: T_l (beta), 2 T_s (beta_t =
 * 2 omega T_s) or T_b: a = t/T_g, inv = 1/T_g. */
static void group_scales(int group, const mob_ref_args *ra, arb_t a,
			 arb_t inv)
{
	switch (group) {
	case G_BETA:
		arb_set(a, ra->a_l);
		arb_set(inv, ra->inv_l);
		break;
	case G_BETA_T:
		arb_mul_2exp_si(a, ra->a_s, -1);
		arb_mul_2exp_si(inv, ra->inv_s, -1);
		break;
	default:
		arb_set(a, ra->a_b);
		arb_set(inv, ra->inv_b);
	}
}

/* One part's Delta, t Delta' and VACF, the sums of its terms' c times
 * their twins. */
static int part_td(const part_terms *pt, const mob_ref_args *ra, arb_t delta,
		   arb_t tdp, arb_t vacf)
{
	arb_t a, inv, d, q, v;
	int status = GSL_SUCCESS;

	arb_init(a); arb_init(inv); arb_init(d); arb_init(q); arb_init(v);
	arb_zero(delta);
	arb_zero(tdp);
	arb_zero(vacf);
	for (int i = 0; i < pt->n && !status; i++) {
		const term *t = &pt->t[i];

		group_scales(t->group, ra, a, inv);
		status = t->td(d, q, NULL, a, inv, ra);
		if (!status)
			status = t->td(NULL, NULL, v, a, inv, ra);
		mul_c(d, t->c);
		mul_c(q, t->c);
		mul_c(v, t->c);
		arb_add(delta, delta, d, TD_PREC);
		arb_add(tdp, tdp, q, TD_PREC);
		arb_add(vacf, vacf, v, TD_PREC);
	}
	arb_clear(a); arb_clear(inv); arb_clear(d); arb_clear(q); arb_clear(v);
	return status;
}

int mob_ref_rotation_td_arb(mob_rot_kind kind, const mob_ref_args *a,
			    arb_ptr delta, arb_ptr tdp, arb_ptr vacf)
{
	int status = GSL_SUCCESS;

	if (kind != MOB_ROT_PAR && kind != MOB_ROT_PERP)
		return GSL_EINVAL;
	for (int b = 0; b < 2 && !status; b++)
		status = part_td(&parts[kind][b], a, delta + b, tdp + b,
				 vacf + b);
	return status;
}
