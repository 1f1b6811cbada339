/* rotation.c - rotational self-mobility and coupling (rotation.h): each
 * part a linear combination of steady.h's kernels; the coupling's, at
 * small groups, hard-wall values plus deviation integrals. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "quad.h"
#include "rotation.h"
#include "steady.h"
#include "tension.h"

/* acc += c r, with r's error bounds scaled by |c| and the rounding of the
 * product and the sum (a few ulp of each term). */
static void add_scaled(mob_cresult *acc, double c, const mob_cresult *r)
{
	double complex t = c * r->val;

	acc->val += t;
	acc->err_re += fabs(c) * r->err_re + 2 * MOB_EPS * fabs(creal(t));
	acc->err_im += fabs(c) * r->err_im + 2 * MOB_EPS * fabs(cimag(t));
}

/* The rounding of the group a kernel is called with (params.c: at most
 * 3 MOB_EPS relative, model.c's GROUP_ROUNDING) moves each steady.h
 * kernel, w(x) i/(a - i y) with w, y >= 0 and a = g or g^3/8, by at most
 * 2 k and k times its real and imaginary parts (k = d log a/d log g, 1
 * shear, 3 bending: model.c's add_group_rounding); added to r before it
 * is combined with others of either sign. */
#define GROUP_ROUNDING (3 * MOB_EPS)

static void add_group_rounding(mob_cresult *r, int k)
{
	r->err_re += 2 * k * GROUP_ROUNDING * fabs(creal(r->val));
	r->err_im += k * GROUP_ROUNDING * fabs(cimag(r->val));
}

static void zero(mob_cresult *r)
{
	r->val = 0;
	r->err_re = r->err_im = 0;
}

/* K_3(b) = int i x^3 e^{-2x}/(b - 2ix) dx = (2/3) perp_shear(b). */
static int k3(double b, double c, mob_cresult *acc)
{
	mob_cresult r;
	int status = mob_steady_perp_shear_e(b, &r);

	add_group_rounding(&r, 1);
	add_scaled(acc, c * 2.0 / 3, &r);
	return status;
}

/* K_2(b) = int i x^2 e^{-2x}/(b - 2ix) dx
 *        = (1/3)[par_shear(inf, b) + perp_shear(b) - 2 par_shear(b, inf)]:
 * the transverse term of par shear is (3/2) K_1, its longitudinal one
 * (3/4)(K_1 - 2 K_2 + K_3), perp shear (3/2) K_3. */
static int k2(double b, double c, mob_cresult *acc)
{
	mob_cresult t, l, p;
	int status = mob_steady_par_shear_e(INFINITY, b, &t);

	if (!status)
		status = mob_steady_par_shear_e(b, INFINITY, &l);
	if (!status)
		status = mob_steady_perp_shear_e(b, &p);
	add_group_rounding(&t, 1);
	add_group_rounding(&l, 1);
	add_group_rounding(&p, 1);
	add_scaled(acc, c / 3, &t);
	add_scaled(acc, c / 3, &p);
	add_scaled(acc, -2 * c / 3, &l);
	return status;
}

/* (1/2) int i x^5 e^{-2x}/(beta_b^3/8 - i x^3) dx = (4/3) par_bending;
 * with tension (beta_n finite) the normal kernel of tension.h, 4/3 of
 * its par part (beta_n = INFINITY: par_bending bit for bit). */
static int b5(double bb, double beta_n, double c, mob_cresult *acc)
{
	mob_cresult r;
	int status = mob_tension_steady_e(MOB_PAR, bb, beta_n, &r);

	add_group_rounding(&r, 3);
	add_scaled(acc, c * 4.0 / 3, &r);
	return status;
}

/* ---- the parts (rotation.h): sums of terms ----------------------------- */

/* Each part of the rotation, written once as its terms c K(group); the
 * time domain (rotation_td.c) maps the same terms. */
typedef struct term_list {
	int n;
	mob_rot_term t[MOB_ROT_MAX_TERMS];
} term_list;

static const term_list part_terms[2][2] = {
	[MOB_ROT_PAR] = {
		{ 2, { { 1, MOB_ROT_K3, MOB_ROT_BETA },
		       { 0.5, MOB_ROT_K3, MOB_ROT_BETA_T } } },
		{ 1, { { 1, MOB_ROT_B5, MOB_ROT_BETA_B } } } },
	/* a torque about the normal: shear alone (rotation.h) */
	[MOB_ROT_PERP] = {
		{ 1, { { 1, MOB_ROT_K3, MOB_ROT_BETA_T } } },
		{ 0, { { 0, MOB_ROT_K3, MOB_ROT_BETA } } } },
};

const mob_rot_term *mob_rotation_terms(mob_rot_kind kind, int bend, int *n)
{
	if (kind != MOB_ROT_PAR && kind != MOB_ROT_PERP) {
		*n = 0;
		return NULL;
	}
	*n = part_terms[kind][bend != 0].n;
	return part_terms[kind][bend != 0].t;
}

static double group_of(const mob_groups *g, mob_rot_group which)
{
	return which == MOB_ROT_BETA ? g->beta
	       : which == MOB_ROT_BETA_T ? g->beta_t : g->beta_b;
}

/* beta_n from its reciprocal (parts.h), INFINITY without tension. */
static double beta_n_of(const mob_groups *g)
{
	return g->inv_T_t != 0 ? 1 / g->inv_beta_n : INFINITY;
}

/* r = the sum of a part's terms at the groups g. */
static int part_sum(const term_list *tl, const mob_groups *g, mob_cresult *r)
{
	int status = GSL_SUCCESS;

	for (int i = 0; i < tl->n && !status; i++) {
		const mob_rot_term *t = &tl->t[i];
		double b = group_of(g, t->group);

		status = t->kernel == MOB_ROT_K3 ? k3(b, t->c, r)
						 : b5(b, beta_n_of(g), t->c, r);
	}
	return status;
}

/* ---- the coupling: hard-wall values and deviations --------------------- */

/* The coupling's terms cancel twice at low frequency: within its
 * longitudinal term L = K_3(beta) - K_2(beta) (hard-wall values -1/8 and
 * -1/8), and between -K_2(beta_t) -> +1/8 (shear) and the bending -> -1/8,
 * so the total is O(groups) out of parts O(1).  Below DEV_SMALL each term
 * is written as its hard-wall value plus the deviation from it, an
 * integral of its own computed by quadrature, and the total sums the
 * (exactly cancelling) hard-wall values and the deviations apart:
 *   L(b)                  = (c^2/2) int u (c u - 1) e^{-2cu} [1, u]/(1 + u^2) du
 *   -K_2(b) - 1/8         = -(c^2/2) int u e^{-2cu} [1, u]/(1 + u^2) du
 *   (each c = b/2: i/(b - 2ix) = (i b - 2x)/(b^2 + 4x^2), x = c u), and
 *   B(bb) + 1/8           = (c^3/2) int u^2 e^{-2cu} [1, u^3]/(1 + u^6) du
 *   (c = bb/2, B(bb) = (1/2) int i x^5 e^{-2x}/(bb^3/8 - i x^3) dx),
 * [re, im] the two components.  Scaled by c, the integrands neither
 * underflow nor lose the features at u ~ 1 (x ~ the group) and u ~ 1/c
 * (x ~ 1), which the trapezoid in log u resolves alike.  The nodes run
 * from u = 1e-8 (below, the integrands are O(u): cut below 1e-16 of
 * the integral) to x = 50 (e^{-100}); the poles at u = +-i (u^6 = -1,
 * arg pi/6) make the rule err by ~e^{-pi^2/h} (e^{-pi^2/(3h)}). */
#define DEV_SMALL 1.0
#define DEV_STEP 0.15
#define DEV_STEP_BEND 0.06
#define DEV_U_LO 1e-8

static void l_dev_fn(double u, void *ctx, double *out)
{
	double c = *(const double *)ctx;
	double w = u * (c * u - 1) * exp(-2 * c * u) / (1 + u * u);

	out[0] = w;
	out[1] = w * u;
}

static void t_dev_fn(double u, void *ctx, double *out)
{
	double c = *(const double *)ctx;
	double w = u * exp(-2 * c * u) / (1 + u * u);

	out[0] = w;
	out[1] = w * u;
}

static void b_dev_fn(double u, void *ctx, double *out)
{
	double c = *(const double *)ctx;
	double u3 = u * u * u;
	double w = u * u * exp(-2 * c * u) / (1 + u3 * u3);

	out[0] = w;
	out[1] = w * u3;
}

/* acc += scale int f du over [DEV_U_LO, 50/c], with its err. */
static int deviation(mob_quad_vfn f, double c, double scale, double h,
		     mob_cresult *acc)
{
	mob_result q[2];
	int status = mob_quad_logtrap_e(f, &c, 2, DEV_U_LO, 50 / c, h, q);
	double re = scale * q[0].val, im = scale * q[1].val;

	acc->val += CMPLX(re, im);
	acc->err_re += fabs(scale) * q[0].err + 4 * MOB_EPS * fabs(re);
	acc->err_im += fabs(scale) * q[1].err + 4 * MOB_EPS * fabs(im);
	return status;
}

/* A coupling term: its hard-wall value (added to *wall) and the rest
 * (into dev), by the deviation integral at small g, else by the kernels
 * (wall 0).  g = 0 is the hard wall itself, g = inf no term at all. */
typedef struct coupling_term {
	double wall;                       /* its value at g = 0 */
	mob_quad_vfn dev_fn;
	double dev_sign;                   /* the deviation's prefactor sign */
	int cube;                          /* c^3 (bending) or c^2 (shear) */
	double h;
	int (*kernels)(double g, mob_cresult *acc); /* the term, at large g */
} coupling_term;

static int l_kernels(double b, mob_cresult *acc)
{
	int status = k3(b, 1, acc);

	return status ? status : k2(b, -1, acc);
}

static int t_kernels(double b, mob_cresult *acc)
{
	return k2(b, -1, acc);
}

static int b_kernels(double bb, mob_cresult *acc)
{
	return b5(bb, INFINITY, 1, acc); /* no tension (coupling_all) */
}

static const coupling_term coupling_terms[3] = {
	{ 0, l_dev_fn, 1, 0, DEV_STEP, l_kernels },               /* L(beta) */
	{ 1.0 / 8, t_dev_fn, -1, 0, DEV_STEP, t_kernels },        /* -K_2(beta_t) */
	{ -1.0 / 8, b_dev_fn, 1, 1, DEV_STEP_BEND, b_kernels },   /* B(beta_b) */
};

static int coupling_term_at(const coupling_term *t, double g, double *wall,
			    mob_cresult *dev)
{
	double c = g / 2;

	if (isinf(g))
		return GSL_SUCCESS;
	if (!(g >= 0))
		return GSL_EDOM;
	if (g > DEV_SMALL)
		return t->kernels(g, dev);
	*wall += t->wall;
	if (g == 0)
		return GSL_SUCCESS;
	return deviation(t->dev_fn, c,
			 t->dev_sign * c * c * (t->cube ? c : 1) / 2, t->h, dev);
}

/* shear = L(beta) - K_2(beta_t), bending = B(beta_b), total = the
 * hard-wall values' sum (0) plus the deviations'. */
static int coupling_all(const mob_groups *g, mob_rotation *r)
{
	double gs[3] = { g->beta, g->beta_t, g->beta_b };
	double wall[2] = { 0, 0 };
	mob_cresult dev[2];
	int status = GSL_SUCCESS;

	zero(&dev[0]);
	zero(&dev[1]);
	if (g->inv_T_t != 0)	/* the deviations are of bending alone */
		return GSL_EUNIMPL;
	for (int i = 0; i < 3 && !status; i++)
		status = coupling_term_at(&coupling_terms[i], gs[i],
					  &wall[i == 2], &dev[i == 2]);
	zero(&r->shear);
	zero(&r->bending);
	zero(&r->total);
	r->shear.val = wall[0];
	add_scaled(&r->shear, 1, &dev[0]);
	r->bending.val = wall[1];
	add_scaled(&r->bending, 1, &dev[1]);
	r->total.val = wall[0] + wall[1]; /* exact: 0, 1/8 or -1/8 */
	add_scaled(&r->total, 1, &dev[0]);
	add_scaled(&r->total, 1, &dev[1]);
	return status;
}

/* A kind: its parts' terms, or (all) one function for parts and total
 * where they cancel. */
typedef struct rot_row {
	int power;                    /* of eps */
	double wall[2];               /* shear, bending at the hard wall */
	int (*all)(const mob_groups *g, mob_rotation *r); /* NULL: terms */
} rot_row;

static const rot_row rows[MOB_ROT_KINDS_] = {
	[MOB_ROT_PAR] = { 3, { -3.0 / 16, -1.0 / 8 }, NULL },
	[MOB_ROT_PERP] = { 3, { -1.0 / 8, 0 }, NULL },
	[MOB_ROT_COUPLING] = { 2, { 1.0 / 8, -1.0 / 8 }, coupling_all },
};

static int valid_kind(mob_rot_kind kind)
{
	return kind >= 0 && kind < MOB_ROT_KINDS_;
}

int mob_rotation_power(mob_rot_kind kind)
{
	return valid_kind(kind) ? rows[kind].power : 0;
}

double mob_rotation_wall_part(mob_rot_kind kind, int bend)
{
	return valid_kind(kind) ? rows[kind].wall[bend != 0] : NAN;
}

int mob_rotation_groups_e(mob_rot_kind kind, const mob_groups *g,
			  mob_rotation *r)
{
	mob_cresult *part[2] = { &r->shear, &r->bending };
	int status = GSL_SUCCESS;

	if (!valid_kind(kind))
		return GSL_EINVAL;
	r->wall = rows[kind].wall[0] + rows[kind].wall[1];
	if (rows[kind].all)
		return rows[kind].all(g, r);
	zero(&r->total);
	for (int i = 0; i < 2; i++) {
		zero(part[i]);
		if (!status)
			status = part_sum(&part_terms[kind][i], g, part[i]);
		add_scaled(&r->total, 1, part[i]);
	}
	return status;
}

int mob_rotation_at(const mob_params *p, mob_rot_kind kind, double omega,
		    mob_rotation *r)
{
	mob_groups g;
	mob_cresult *all[3] = { &r->shear, &r->bending, &r->total };
	double eps, scale;
	int status;

	if (!valid_kind(kind))
		return GSL_EINVAL;
	mob_groups_at(p, omega, 0, &g);
	status = mob_rotation_groups_e(kind, &g, r);
	eps = g.ratio;
	scale = pow(eps, rows[kind].power);
	for (int i = 0; i < 3; i++) {
		all[i]->val *= scale;
		/* pow and the product: a few ulp of the value */
		all[i]->err_re = all[i]->err_re * scale +
				 4 * MOB_EPS * fabs(creal(all[i]->val));
		all[i]->err_im = all[i]->err_im * scale +
				 4 * MOB_EPS * fabs(cimag(all[i]->val));
	}
	/* the coupling's hard wall is its next order (rotation.h) */
	r->wall = kind == MOB_ROT_COUPLING ? pow(eps, 4) / 8 : r->wall * scale;
	return status;
}
