/* refrows.c - reference rows from the raw parameters (refrows.h). */
#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <arb.h>
#include <acb.h>
#include "model.h"
#include "quantity.h"
#include "ref_rotation.h"
#include "reference.h"
#include "refrows.h"
#include "exact.h"
#include "exact_unsteady.h"
#include "fdt_panels.h"
#include "rotation_td.h"
#include "timedomain.h"
#include "wall_exact.h"
#include "wall_unsteady.h"

#define REF_PREC 256

/* Bounds on the rounding of the fast path's columns that carry no err, in
 * units of MOB_EPS (= 2u): each counts the roundings of its double formula
 * in params.c and model.c (a result of k roundings is within k u), cbrt and
 * sqrt taken as one rounding each and M_PI, MOB_KB as half a rounding. */
#define GROUP_ROUNDINGS 3  /* beta, beta_t: 5 u; beta_b: ~4 u; sigma: 4 u */
#define TWO_D0T_ROUNDINGS 4 /* 2 D0 t: 7.9 u */
#define WALL_ROUNDINGS 5   /* 2 D0 t (1 + c R/z0): 9.9 u + c R/z0's 2 u */

/* ---- the raw parameters as balls ----------------------------------------- */

static double mid_d(const arb_t b)
{
	return arf_get_d(arb_midref(b), ARF_RND_NEAR);
}

/* res = num/(k1 + k2) for num >= 0 and moduli k in [0, inf], with the
 * limits of params.c: num = 0 gives 0, a zero sum inf, an infinite one 0. */
static void over_moduli(arb_t res, const arb_t num, double k1, double k2)
{
	arb_t den;

	if (arb_is_zero(num) || isinf(k1) || isinf(k2)) {
		arb_zero(res);
		return;
	}
	if (k1 == 0 && k2 == 0) {
		arb_pos_inf(res);
		return;
	}
	arb_init(den);
	arb_set_d(den, k1);
	if (k2 != 0) {
		arb_t b;

		arb_init(b);
		arb_set_d(b, k2);
		arb_add(den, den, b, REF_PREC);
		arb_clear(b);
	}
	arb_div(res, num, den, REF_PREC);
	arb_clear(den);
}

/* x *= d for a double d (exact). */
static void mul_d(arb_t x, double d)
{
	arb_t b;

	arb_init(b);
	arb_set_d(b, d);
	arb_mul(x, x, b, REF_PREC);
	arb_clear(b);
}

/* res = R/z0. */
static void ratio_of(arb_t res, const mob_params *p)
{
	arb_t z0;

	arb_init(z0);
	arb_set_d(res, p->R);
	arb_set_d(z0, p->z0);
	arb_div(res, res, z0, REF_PREC);
	arb_clear(z0);
}

/* res = mu0 = 1/(6 pi eta R). */
static void mu0_of(arb_t res, const mob_params *p)
{
	arb_const_pi(res, REF_PREC);
	arb_mul_ui(res, res, 6, REF_PREC);
	mul_d(res, p->eta);
	mul_d(res, p->R);
	arb_inv(res, res, REF_PREC);
}

/* res = kB T with kB = 1.380649e-23 J/K exactly (SI 2019), not its
 * double. */
static void kT_of(arb_t res, const mob_params *p)
{
	arb_t ten;

	arb_init(ten);
	arb_set_ui(res, 1380649);
	arb_ui_pow_ui(ten, 10, 29, REF_PREC);
	arb_div(res, res, ten, REF_PREC);
	mul_d(res, p->T);
	arb_clear(ten);
}

/* ---- mobility ------------------------------------------------------------ */

/* The groups of DESIGN.md §3 at omega. */
typedef struct ref_groups {
	arb_t beta, beta_t, beta_b, sigma, R_lambda;
	arb_t w_f, w_m;	/* omega tau_f, omega tau_m of the exact bulk */
	arb_t beta_n;	/* 8 z0 eta omega/tension (tension > 0 only) */
	int tension;
	arb_t inv_vs, inv_va;	/* etas, etas + etaa over 12 z0 eta */
	int viscous;
	/* a power-law modulus: the complex inverse groups, and whether ks,
	 * ka are finite (else that group is the wall's, NULL) */
	acb_t inv_b, inv_bt;
	int power_law, lon_finite, trans_finite;
} ref_groups;

/* res = (k1 + k2)/(12 z0 eta), +inf for an infinite viscosity. */
static void viscous_group(arb_t res, const mob_params *p, double k1,
			  double k2)
{
	arb_t den, k;

	if (isinf(k1) || isinf(k2)) {
		arb_pos_inf(res);
		return;
	}
	arb_init(den);
	arb_init(k);
	arb_set_d(den, p->z0);
	arb_mul_ui(den, den, 12, REF_PREC);
	mul_d(den, p->eta);
	arb_set_d(res, k1);
	arb_set_d(k, k2);
	arb_add(res, res, k, REF_PREC);
	arb_div(res, res, den, REF_PREC);
	arb_clear(den);
	arb_clear(k);
}

/* w_f = omega rho R^2/eta, w_m = omega R^2 (rho + 2 rhop)/(9 eta), rhop
 * = rho where it is unset (bulk.h). */
static void bulk_groups(ref_groups *g, const mob_params *p, double omega)
{
	arb_t q, r, rho;

	arb_init(q);
	arb_init(r);
	arb_init(rho);
	arb_set_d(q, p->R);
	arb_sqr(q, q, REF_PREC);
	mul_d(q, omega);
	arb_set_d(r, p->eta);
	arb_div(q, q, r, REF_PREC);		/* omega R^2/eta */
	arb_set_d(rho, p->rho);
	arb_mul(g->w_f, rho, q, REF_PREC);
	arb_set_d(r, isnan(p->rhop) ? p->rho : p->rhop);
	arb_mul_2exp_si(r, r, 1);
	arb_add(r, r, rho, REF_PREC);		/* rho + 2 rhop */
	arb_mul(g->w_m, r, q, REF_PREC);
	arb_div_ui(g->w_m, g->w_m, 9, REF_PREC);
	arb_clear(q);
	arb_clear(r);
	arb_clear(rho);
}

/* inv = (ks (i omega/w0)^a + k2)/(12 z0 eta omega) + i v (viscous.h). */
static void power_law_inverse(acb_t inv, const mob_params *p, double omega,
			      double k2, const arb_t v)
{
	acb_t z;
	arb_t a, den;

	acb_init(z);
	arb_init(a);
	arb_init(den);
	arb_set_d(acb_imagref(z), omega);
	arb_set_d(den, p->ksw0);
	arb_div(acb_imagref(z), acb_imagref(z), den, REF_PREC);
	arb_zero(acb_realref(z));
	arb_set_d(a, p->ksexp);
	acb_pow_arb(z, z, a, REF_PREC);		/* (i omega/w0)^a */
	arb_set_d(a, p->ks);
	acb_mul_arb(z, z, a, REF_PREC);
	arb_set_d(a, k2);
	arb_add(acb_realref(z), acb_realref(z), a, REF_PREC);
	arb_set_d(den, p->z0);
	arb_mul_ui(den, den, 12, REF_PREC);
	mul_d(den, p->eta);
	mul_d(den, omega);
	acb_div_arb(inv, z, den, REF_PREC);
	arb_add(acb_imagref(inv), acb_imagref(inv), v, REF_PREC);
	acb_clear(z);
	arb_clear(a);
	arb_clear(den);
}

static void groups_init(ref_groups *g, const mob_params *p, double omega,
			mob_model_kind model)
{
	arb_t num, den;

	arb_init(g->beta);
	arb_init(g->beta_t);
	arb_init(g->beta_b);
	arb_init(g->sigma);
	arb_init(g->R_lambda);
	arb_init(g->w_f);
	arb_init(g->w_m);
	arb_init(g->beta_n);
	arb_init(g->inv_vs);
	arb_init(g->inv_va);
	g->viscous = p->etas > 0 || p->etaa > 0;
	viscous_group(g->inv_vs, p, p->etas, 0);
	viscous_group(g->inv_va, p, p->etas, p->etaa);
	acb_init(g->inv_b);
	acb_init(g->inv_bt);
	g->power_law = p->ksexp > 0 && omega > 0;
	g->trans_finite = isfinite(p->ks) && isfinite(p->etas);
	g->lon_finite = g->trans_finite && isfinite(p->ka) &&
			isfinite(p->etaa);
	if (g->power_law && g->trans_finite)
		power_law_inverse(g->inv_bt, p, omega, 0, g->inv_vs);
	if (g->power_law && g->lon_finite)
		power_law_inverse(g->inv_b, p, omega, p->ka, g->inv_va);
	arb_init(num);
	arb_init(den);
	/* 8 z0 eta omega over the tension */
	g->tension = p->tension > 0;
	arb_set_d(num, p->z0);
	arb_mul_ui(num, num, 8, REF_PREC);
	mul_d(num, p->eta);
	mul_d(num, omega);
	over_moduli(g->beta_n, num, p->tension, 0);
	/* 12 z0 eta omega over ks + ka and over ks */
	arb_set_d(num, p->z0);
	arb_mul_ui(num, num, 12, REF_PREC);
	mul_d(num, p->eta);
	mul_d(num, omega);
	over_moduli(g->beta, num, p->ks, p->ka);
	over_moduli(g->beta_t, num, p->ks, 0);
	/* 2 z0 (4 eta omega/kb)^(1/3) */
	arb_set_d(num, p->eta);
	arb_mul_2exp_si(num, num, 2);
	mul_d(num, omega);
	over_moduli(g->beta_b, num, p->kb, 0);
	if (arb_is_finite(g->beta_b)) {
		arb_root_ui(g->beta_b, g->beta_b, 3, REF_PREC);
		mul_d(g->beta_b, p->z0);
		arb_mul_2exp_si(g->beta_b, g->beta_b, 1);
	}
	/* sigma = z0 lambda, R lambda, lambda = (rho omega/eta)^(1/2) */
	if (mob_model_has_inertia(model)) {
		bulk_groups(g, p, omega);
		arb_set_d(num, p->rho);
		mul_d(num, omega);
		arb_set_d(den, p->eta);
		arb_div(num, num, den, REF_PREC);
		arb_sqrt(num, num, REF_PREC);
		arb_set(g->sigma, num);
		mul_d(g->sigma, p->z0);
		arb_set(g->R_lambda, num);
		mul_d(g->R_lambda, p->R);
	}
	arb_clear(num);
	arb_clear(den);
}

static void groups_clear(ref_groups *g)
{
	arb_clear(g->beta);
	arb_clear(g->beta_t);
	arb_clear(g->beta_b);
	arb_clear(g->sigma);
	arb_clear(g->R_lambda);
	arb_clear(g->w_f);
	arb_clear(g->w_m);
	arb_clear(g->beta_n);
	arb_clear(g->inv_vs);
	arb_clear(g->inv_va);
	acb_clear(g->inv_b);
	acb_clear(g->inv_bt);
}

/* The membrane's parts: out[i] = part i of the reference part table
 * (n rows, in the order of the fast one), R/z0 included. */
static int ref_parts(acb_ptr out, const mob_ref_part *parts, int n,
		     const mob_params *p, mob_model_kind model,
		     const ref_groups *g)
{
	mob_ref_args a = { g->beta, g->beta_t, g->beta_b, g->sigma,
			   NULL, NULL, NULL, NULL, NULL, NULL,
			   g->tension ? g->beta_n : NULL, NULL, NULL,
			   g->viscous ? g->inv_vs : NULL,
			   g->viscous ? g->inv_va : NULL,
			   g->lon_finite ? g->inv_b : NULL,
			   g->trans_finite ? g->inv_bt : NULL,
			   g->power_law };
	int status = GSL_SUCCESS;
	arb_t ratio;

	arb_init(ratio);
	ratio_of(ratio, p);
	for (int i = 0; i < n; i++) {
		int s = mob_model_has_inertia(model)
				? parts[i].unsteady(out + i, &a)
				: parts[i].steady(out + i, &a);

		status = status ? status : s;
		if (!mob_model_has_inertia(model) && mob_model_order(model) > 1) {
			acb_t extra;

			acb_init(extra);
			s = mob_ref_order_steady_arb(extra, parts[i].dir,
						     parts[i].name, g->beta,
						     g->beta_t, g->beta_b, ratio,
						     mob_model_order(model));
			status = status ? status : s;
			acb_add(out + i, out + i, extra, REF_PREC);
			acb_clear(extra);
		}
		acb_mul_arb(out + i, out + i, ratio, REF_PREC);
	}
	arb_clear(ratio);
	return status;
}

/* ---- the row's columns, by name ------------------------------------------ */

/* The index of column name of quantity q (quantity.c generates the parts'
 * columns from the part table, so they are found by name). */
static int col_of(mob_quantity q, const char *name)
{
	const mob_quantity_desc *qd = mob_quantity_of(q);
	const mob_column *c = mob_quantity_column(qd, name, strlen(name));

	assert(c);
	return (int)(c - qd->cols);
}

/* The index of column PART.SUFFIX of quantity q. */
static int part_col(mob_quantity q, const char *part, const char *suffix)
{
	char name[64];

	snprintf(name, sizeof name, "%s.%s", part, suffix);
	return col_of(q, name);
}

/* Every column of q's row 0 and exact: what the columns of a part that
 * the request's direction lacks hold (the fast row puts 0 there). */
static void row_zero(mob_quantity q, double *ref, double *est)
{
	const mob_quantity_desc *qd = mob_quantity_of(q);

	for (int c = 0; qd->cols[c].name; c++) {
		ref[c] = 0;
		est[c] = MOB_REF_EXACT;
	}
}

/* mu_bulk/mu0 in the e^{+i omega t} convention: exact (bulk.h) or, with
 * bulk=paper, e^{-R lambda sqrt(i)}; 1 for the steady model. */
static void ref_bulk_ratio(acb_t b, mob_model_kind model, const ref_groups *g)
{
	if (!mob_model_has_inertia(model))
		acb_one(b);
	else if (mob_model_paper_bulk(model))
		mob_ref_bulk_paper_arb(b, g->R_lambda, REF_PREC);
	else
		mob_ref_bulk_exact_arb(b, g->w_f, g->w_m, REF_PREC);
}

/* The angular frequency the fast row is evaluated at: the same double
 * expression as quantity.c's, since omega is the row's input. */
static double omega_input(const mob_params *p, mob_xaxis axis, double x)
{
	switch (axis) {
	case MOB_AX_OMEGA: return x;
	case MOB_AX_BETA: return mob_omega_from_beta(p, x);
	case MOB_AX_BETAB: return mob_omega_from_beta_b(p, x);
	default: return 2 * M_PI * x;
	}
}

static void put_c(double *re, double *im, const acb_t v)
{
	*re = mid_d(acb_realref(v));
	*im = mid_d(acb_imagref(v));
}

/* The rounding bound of a group's double formula (0 and inf are exact). */
static double group_est(double v)
{
	return isfinite(v) ? GROUP_ROUNDINGS * MOB_EPS * v : MOB_REF_EXACT;
}

/* The mobility row's columns that are not the parts'. */
typedef struct mobility_cols {
	int f, omega, beta, betab, sigma, total_re, total_im, bulk_re, bulk_im;
	int err, betat;
} mobility_cols;

static mobility_cols mobility_cols_find(void)
{
	mobility_cols c = {
		col_of(MOB_Q_MOBILITY, "f"), col_of(MOB_Q_MOBILITY, "omega"),
		col_of(MOB_Q_MOBILITY, "beta"), col_of(MOB_Q_MOBILITY, "betab"),
		col_of(MOB_Q_MOBILITY, "sigma"),
		col_of(MOB_Q_MOBILITY, "total.re"),
		col_of(MOB_Q_MOBILITY, "total.im"),
		col_of(MOB_Q_MOBILITY, "bulk.re"),
		col_of(MOB_Q_MOBILITY, "bulk.im"), col_of(MOB_Q_MOBILITY, "err"),
		col_of(MOB_Q_MOBILITY, "betat") };

	return c;
}

/* est of the mobility row's columns other than the parts'; m: the fast
 * path's own {val, err}. */
static void mobility_est(const mob_mobility *m, mob_model_kind model,
			 const mobility_cols *c, const double *ref,
			 double *est)
{
	double bulk_abs = hypot(ref[c->bulk_re], ref[c->bulk_im]);

	est[c->f] = est[c->omega] = MOB_REF_EXACT;
	est[c->beta] = group_est(ref[c->beta]);
	est[c->betab] = group_est(ref[c->betab]);
	est[c->sigma] = mob_model_has_inertia(model) ? group_est(ref[c->sigma])
						      : MOB_REF_EXACT;
	est[c->total_re] = est[c->total_im] = MOB_REF_ERRCOL;
	if (mob_model_has_inertia(model)) {
		est[c->bulk_re] = m->bulk_ratio.err_re + 8 * MOB_EPS * bulk_abs;
		est[c->bulk_im] = m->bulk_ratio.err_im + 8 * MOB_EPS * bulk_abs;
	} else {
		est[c->bulk_re] = est[c->bulk_im] = MOB_REF_EXACT;
	}
	est[c->err] = MOB_REF_SKIP;
	est[c->betat] = group_est(ref[c->betat]);
}

/* Each part's NAME.re, NAME.im: the reference's value and the fast
 * part's err as its bound (part i of both tables is the same part). */
static void mobility_parts_put(const mob_mobility *m,
			       const mob_ref_part *parts, int n, acb_srcptr v,
			       double *ref, double *est)
{
	for (int i = 0; i < n; i++) {
		int re = part_col(MOB_Q_MOBILITY, parts[i].name, "re");
		int im = part_col(MOB_Q_MOBILITY, parts[i].name, "im");

		put_c(&ref[re], &ref[im], v + i);
		est[re] = m->part[i].err_re;
		est[im] = m->part[i].err_im;
	}
}

/* The reference route's selections sel: steady, exact.h's (degree
 * L + 8, other quadratures in q and cos theta); with fluid inertia,
 * exact_unsteady.h's at degree L + 8. */
static int exact_reference_sets(const mob_params *p, const mob_request *rq,
				const mob_groups *g, int n,
				const mob_exact_kernels *sel, mob_cresult *r)
{
	double h = p->z0 / p->R;
	mob_exact_ctx ctx;
	int status;

	if (mob_model_has_inertia(rq->model)) {
		double rp = p->rho > 0 ? mob_rhop(p) / p->rho : 0;

		status = GSL_SUCCESS;
		for (int i = 0; i < n && !status; i++)
			status = mob_exact_unsteady_delta_reference_e(
				rq->dir, h, g->sigma / h, rp, &sel[i], &r[i]);
		return status;
	}
	status = mob_exact_ctx_init_reference(&ctx, rq->dir, h);
	if (status)
		return status;
	status = mob_exact_delta_sets_e(&ctx, &sel[0], n, sel, r);
	mob_exact_ctx_free(&ctx);
	return status;
}

/* order=exact: the reference route, each column as the fast path defines
 * it, bounded by the fast path's err; with fluid inertia the bulk columns
 * are the Arb Stokes admittance of the first-order row. */
static int refrow_mobility_exact(const mob_params *p, const mob_request *rq,
				 double omega, double *ref, double *est)
{
	mobility_cols c = mobility_cols_find();
	mob_exact_kernels sel[1 + MOB_MAX_PARTS];
	mob_cresult r[1 + MOB_MAX_PARTS];
	mob_mobility m;
	mob_groups g;
	int n, status = mob_model_mobility(p, rq->dir, omega, rq->model, &m);
	const mob_part *parts = mob_parts(rq->dir, &n);

	if (status)
		return status;
	mob_groups_at(p, omega, mob_model_has_inertia(rq->model), &g);
	mob_exact_kernels_of(&g, &sel[0]);
	for (int i = 0; i < n && !status; i++)
		status = mob_exact_kernels_of_part(&g, parts[i].name, &sel[1 + i]);
	if (!status)
		status = exact_reference_sets(p, rq, &g, 1 + n, sel, r);
	if (status)
		return status;
	row_zero(MOB_Q_MOBILITY, ref, est);
	ref[c.f] = omega / (2 * M_PI);
	ref[c.omega] = omega;
	ref[c.beta] = g.beta;
	ref[c.betab] = g.beta_b;
	ref[c.betat] = g.beta_t;
	if (mob_model_has_inertia(rq->model)) {
		ref_groups rg;
		acb_t v;

		acb_init(v);
		groups_init(&rg, p, omega, rq->model);
		ref[c.sigma] = mid_d(rg.sigma);
		ref_bulk_ratio(v, rq->model, &rg);
		acb_sub_ui(v, v, 1, REF_PREC);
		put_c(&ref[c.bulk_re], &ref[c.bulk_im], v);
		groups_clear(&rg);
		acb_clear(v);
	}
	for (int i = 0; i < n; i++) {
		int re = part_col(MOB_Q_MOBILITY, parts[i].name, "re");
		int im = part_col(MOB_Q_MOBILITY, parts[i].name, "im");

		ref[re] = creal(r[1 + i].val);
		ref[im] = cimag(r[1 + i].val);
		est[re] = m.part[i].err_re;
		est[im] = m.part[i].err_im;
	}
	ref[c.total_re] = creal(r[0].val);
	ref[c.total_im] = cimag(r[0].val);
	mobility_est(&m, rq->model, &c, ref, est);
	return status;
}

int mob_refrow_mobility(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est)
{
	double omega = omega_input(p, rq->axis, x);

	if (mob_model_is_exact(rq->model))
		return refrow_mobility_exact(p, rq, omega, ref, est);
	mobility_cols c = mobility_cols_find();
	ref_groups g;
	int n;
	const mob_ref_part *parts = mob_ref_parts(rq->dir, &n);
	acb_ptr part;
	acb_t v;
	mob_mobility m;
	int status = mob_model_mobility(p, rq->dir, omega, rq->model, &m);

	if (status)
		return status;
	part = _acb_vec_init(n);
	acb_init(v);
	groups_init(&g, p, omega, rq->model);
	status = ref_parts(part, parts, n, p, rq->model, &g);
	row_zero(MOB_Q_MOBILITY, ref, est);
	ref[c.f] = omega / (2 * M_PI);
	ref[c.omega] = omega;
	ref[c.beta] = mid_d(g.beta);
	ref[c.betab] = mid_d(g.beta_b);
	ref[c.sigma] = mid_d(g.sigma);
	mobility_parts_put(&m, parts, n, part, ref, est);
	acb_zero(v);
	for (int i = 0; i < n; i++)
		acb_add(v, v, part + i, REF_PREC);
	put_c(&ref[c.total_re], &ref[c.total_im], v);
	ref_bulk_ratio(v, rq->model, &g);
	acb_sub_ui(v, v, 1, REF_PREC);
	put_c(&ref[c.bulk_re], &ref[c.bulk_im], v);
	ref[c.err] = 0;
	ref[c.betat] = mid_d(g.beta_t);
	mobility_est(&m, rq->model, &c, ref, est);
	groups_clear(&g);
	_acb_vec_clear(part, n);
	acb_clear(v);
	return status;
}

/* ---- PSD ----------------------------------------------------------------- */

/* S = 2 kB T mu0 Re m / |K mu0 m + i omega|^2 for m = mu/mu0: the FDT
 * S = -(2 kB T/omega) Im chi (e^{+i omega t}) of the response
 * chi = 1/(K + i omega/mu) = mu/(K mu + i omega), whose imaginary part is
 * -omega Re mu/|K mu + i omega|^2.  For m = 1 it is the Lorentzian
 * 2 kB T mu0/((K mu0)^2 + omega^2), whose integral over omega/(2 pi) is
 * kB T/K (tests/test_verify.c checks it for the membrane's m). */
static void ref_psd(arb_t S, const mob_params *p, double omega, double K,
		    const acb_t m)
{
	arb_t mu0, k, c;
	acb_t d;

	arb_init(mu0);
	arb_init(k);
	arb_init(c);
	acb_init(d);
	mu0_of(mu0, p);
	arb_set_d(k, K);
	arb_mul(k, k, mu0, REF_PREC);
	acb_mul_arb(d, m, k, REF_PREC);
	arb_set_d(c, omega);
	arb_add(acb_imagref(d), acb_imagref(d), c, REF_PREC);
	acb_abs(c, d, REF_PREC);
	arb_sqr(c, c, REF_PREC);                  /* |K mu0 m + i omega|^2 */
	kT_of(S, p);
	arb_mul_2exp_si(S, S, 1);
	arb_mul(S, S, mu0, REF_PREC);
	arb_mul(S, S, acb_realref(m), REF_PREC);
	arb_div(S, S, c, REF_PREC);
	arb_clear(mu0);
	arb_clear(k);
	arb_clear(c);
	acb_clear(d);
}

/* The wall's m = 1 + c R/z0 (+ the terms of the model's order, order.h)
 * as a ball. */
static void wall_m(acb_t m, const mob_params *p, mob_dir dir,
		   mob_model_kind model)
{
	int n;
	const mob_ref_part *parts = mob_ref_parts(dir, &n);
	arb_t r, zero;
	acb_t extra;

	arb_init(r);
	arb_init(zero);
	acb_init(extra);
	ratio_of(r, p);
	acb_zero(m);
	for (int i = 0; i < n && mob_model_order(model) > 1; i++) {
		mob_ref_order_steady_arb(extra, dir, parts[i].name, zero, zero,
					 zero, r, mob_model_order(model));
		acb_add(m, m, extra, REF_PREC);
	}
	acb_mul_arb(m, m, r, REF_PREC);		/* the extra, R/z0 included */
	mul_d(r, mob_wall_coefficient(dir));
	arb_add_ui(r, r, 1, REF_PREC);
	acb_add_arb(m, m, r, REF_PREC);
	acb_clear(extra);
	arb_clear(zero);
	arb_clear(r);
}

/* The model's hard wall in Arb: 1 + c R/z0 when steady; with inertia the
 * reference bulk plus R/z0 times the reference parts at zero groups and
 * the row's sigma (wall_unsteady.h's limit, from reference.h's kernels,
 * which take 0 as the hard wall), into m. */
static int ref_wall_model(acb_t m, const mob_params *p, mob_dir dir,
			  mob_model_kind model, const ref_groups *g)
{
	int n, status = GSL_SUCCESS;
	const mob_ref_part *parts = mob_ref_parts(dir, &n);
	arb_t zero, ratio;
	acb_t v;

	if (!mob_model_has_inertia(model)) {
		wall_m(m, p, dir, model);
		return GSL_SUCCESS;
	}
	arb_init(zero);
	arb_init(ratio);
	acb_init(v);
	ratio_of(ratio, p);
	{
		mob_ref_args a = { zero, zero, zero, g->sigma,
				   NULL, NULL, NULL, NULL, NULL, NULL,
				   NULL, NULL, NULL, NULL, NULL, NULL, NULL,
				   0 };

		ref_bulk_ratio(m, model, g);
		for (int i = 0; i < n; i++) {
			int st = parts[i].unsteady(v, &a);

			status = status ? status : st;
			acb_mul_arb(v, v, ratio, REF_PREC);
			acb_add(m, m, v, REF_PREC);
		}
	}
	arb_clear(zero);
	arb_clear(ratio);
	acb_clear(v);
	return status;
}

static int ref_wall_exact_mu(mob_dir dir, double h, double *mu);

/* S of a double mobility ratio m (exact in Arb) at 256 bits. */
static double ref_psd_of(const mob_params *p, double omega, double K,
			 double complex m)
{
	acb_t a;
	arb_t S;
	double v;

	acb_init(a);
	arb_init(S);
	acb_set_d_d(a, creal(m), cimag(m));
	ref_psd(S, p, omega, K, a);
	v = mid_d(S);
	arb_clear(S);
	acb_clear(a);
	return v;
}

/* order=exact: psd from the reference route of exact.h (degree L + 8,
 * other quadratures) and psd_wall from the Arb twins of the exact wall
 * (mob_refrow_wall's), each S in Arb; held by the fast row's err column,
 * and the wall column by the fast wall's err through the formula. */
static int refrow_psd_exact(const mob_params *p, const mob_request *rq,
			    double omega, double *ref, double *est)
{
	double h = p->z0 / p->R, mu_wall;
	mob_exact_kernels k;
	mob_exact_ctx ctx;
	mob_cresult d;
	mob_result w;
	int status = mob_wall_exact_mobility_e(rq->dir, h, &w);

	if (!status)
		status = ref_wall_exact_mu(rq->dir, h, &mu_wall);
	if (status)
		return status;
	mob_exact_kernels_at(p, omega, &k);
	status = mob_exact_ctx_init_reference(&ctx, rq->dir, h);
	if (status)
		return status;
	status = mob_exact_delta_e(&ctx, &k, &d);
	mob_exact_ctx_free(&ctx);
	if (status)
		return status;
	ref[0] = omega / (2 * M_PI);
	ref[1] = ref_psd_of(p, omega, rq->K, 1 + d.val);
	ref[2] = ref_psd_of(p, omega, rq->K, 1);
	ref[3] = ref_psd_of(p, omega, rq->K, mu_wall);
	ref[4] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	mob_model_psd_err(p, omega, rq->K, (mob_cresult){ 1, MOB_EPS, 0 },
			  &est[2]);
	mob_model_psd_err(p, omega, rq->K, (mob_cresult){ w.val, w.err, 0 },
			  &est[3]);
	est[4] = MOB_REF_SKIP;
	return GSL_SUCCESS;
}

/* order=exact with fluid inertia: psd and psd_wall (every kernel hard)
 * from exact_unsteady.h's reference route (degree L + 8) over the Arb
 * Stokes admittance (rounded to a double, 1e-16 of it), psd_bulk from
 * that admittance alone, each S in Arb; psd_wall held
 * by the fast wall solve's err through the formula (a solve of its own:
 * the fast row does not report it). */
static int refrow_psd_exact_unsteady(const mob_params *p,
				     const mob_request *rq, double omega,
				     double *ref, double *est)
{
	double h = p->z0 / p->R, rp = p->rho > 0 ? mob_rhop(p) / p->rho : 0;
	mob_cresult bulk = mob_model_bulk_ratio(p, omega, rq->model);
	mob_exact_kernels k, hard;
	mob_cresult d, dw, fw;
	mob_groups g;
	ref_groups rg;
	acb_t b;
	double complex bd;
	int status;

	mob_groups_at(p, omega, 1, &g);
	mob_exact_kernels_of(&g, &k);
	mob_exact_kernels_hard_wall(&hard);
	status = mob_exact_unsteady_delta_reference_e(rq->dir, h, g.sigma / h,
						      rp, &k, &d);
	if (!status)
		status = mob_exact_unsteady_delta_reference_e(
			rq->dir, h, g.sigma / h, rp, &hard, &dw);
	if (!status)
		status = mob_exact_unsteady_delta_e(rq->dir, h, g.sigma / h, rp,
						    &hard, &fw);
	if (status)
		return status;
	acb_init(b);
	groups_init(&rg, p, omega, rq->model);
	ref_bulk_ratio(b, rq->model, &rg);
	bd = mid_d(acb_realref(b)) + I * mid_d(acb_imagref(b));
	ref[0] = omega / (2 * M_PI);
	ref[1] = ref_psd_of(p, omega, rq->K, bd + d.val);
	ref[2] = ref_psd_of(p, omega, rq->K, bd);
	ref[3] = ref_psd_of(p, omega, rq->K, bd + dw.val);
	ref[4] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	mob_model_psd_err(p, omega, rq->K, bulk, &est[2]);
	fw.val += bulk.val;
	fw.err_re += bulk.err_re + MOB_EPS * fabs(creal(fw.val));
	fw.err_im += bulk.err_im + MOB_EPS * fabs(cimag(fw.val));
	mob_model_psd_err(p, omega, rq->K, fw, &est[3]);
	est[4] = MOB_REF_SKIP;
	groups_clear(&rg);
	acb_clear(b);
	return GSL_SUCCESS;
}

int mob_refrow_psd(const mob_params *p, const mob_request *rq, double x,
		   double *ref, double *est)
{
	double omega = rq->axis == MOB_AX_OMEGA ? x : 2 * M_PI * x;

	if (mob_model_is_exact(rq->model) && mob_model_has_inertia(rq->model))
		return refrow_psd_exact_unsteady(p, rq, omega, ref, est);
	if (mob_model_is_exact(rq->model))
		return refrow_psd_exact(p, rq, omega, ref, est);
	double cr = mob_wall_coefficient(rq->dir) * mob_ratio(p);
	ref_groups g;
	int n;
	const mob_ref_part *parts = mob_ref_parts(rq->dir, &n);
	acb_ptr part;
	acb_t m;
	arb_t S;
	mob_mobility fast;
	mob_cresult wall = { 1 + cr, MOB_EPS * (fabs(cr) + fabs(1 + cr)), 0 };
	int status = mob_model_mobility(p, rq->dir, omega, rq->model, &fast);

	if (status)
		return status;
	part = _acb_vec_init(n);
	acb_init(m);
	arb_init(S);
	groups_init(&g, p, omega, rq->model);
	status = ref_parts(part, parts, n, p, rq->model, &g);
	ref[0] = omega / (2 * M_PI);
	ref_bulk_ratio(m, rq->model, &g);
	ref_psd(S, p, omega, rq->K, m);
	ref[2] = mid_d(S);
	for (int i = 0; i < n; i++)
		acb_add(m, m, part + i, REF_PREC);
	ref_psd(S, p, omega, rq->K, m);
	ref[1] = mid_d(S);
	if (!status)
		status = ref_wall_model(m, p, rq->dir, rq->model, &g);
	if (!status && mob_model_has_inertia(rq->model))
		status = mob_wall_unsteady_mobility(p, rq->dir, omega,
						    rq->model, &wall);
	ref_psd(S, p, omega, rq->K, m);
	ref[3] = mid_d(S);
	ref[4] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	mob_model_psd_err(p, omega, rq->K, fast.bulk_ratio, &est[2]);
	mob_model_psd_err(p, omega, rq->K, wall, &est[3]);
	est[4] = MOB_REF_SKIP;
	groups_clear(&g);
	_acb_vec_clear(part, n);
	acb_clear(m);
	arb_clear(S);
	return status;
}

/* ---- time domain --------------------------------------------------------- */

/* The time domain's scales at t: a = t/T and 1/T for T_s = 6 z0 eta/ks,
 * T_l = 12 z0 eta/(ks + ka), T_b = 4 eta z0^3/kb (a = inf where T = 0),
 * and D0 = kB T mu0. */
typedef struct ref_times {
	arb_t a_s, a_l, a_b, inv_s, inv_l, inv_b, D0, ratio;
	arb_t a_t, inv_t;	/* T_t = 4 eta z0/tension (tension > 0 only) */
	int tension;
	arb_t inv_vs, inv_va;	/* etas, etas + etaa over 12 z0 eta */
	int viscous;
} ref_times;

/* inv = k/(c eta z0^n), a = t inv, with params.c's limits. */
static void time_scale(arb_t a, arb_t inv, const mob_params *p, double t,
		       int c, int n, double k1, double k2)
{
	arb_t num;

	arb_init(num);
	arb_one(num);	/* 1/(c eta z0^n) times the moduli */
	for (int i = 0; i < n; i++)
		mul_d(num, p->z0);
	mul_d(num, p->eta);
	arb_mul_ui(num, num, (ulong)c, REF_PREC);
	arb_inv(num, num, REF_PREC);
	if (isinf(k1) || isinf(k2)) {
		arb_pos_inf(inv);
	} else {
		arb_set_d(inv, k1);
		if (k2 != 0) {
			arb_t b;

			arb_init(b);
			arb_set_d(b, k2);
			arb_add(inv, inv, b, REF_PREC);
			arb_clear(b);
		}
		arb_mul(inv, inv, num, REF_PREC);
	}
	if (arf_is_pos_inf(arb_midref(inv))) {
		arb_pos_inf(a);
	} else {
		arb_set(a, inv);
		mul_d(a, t);
	}
	arb_clear(num);
}

static void times_init(ref_times *r, const mob_params *p, double t)
{
	arb_init(r->a_s); arb_init(r->a_l); arb_init(r->a_b);
	arb_init(r->inv_s); arb_init(r->inv_l); arb_init(r->inv_b);
	arb_init(r->D0); arb_init(r->ratio);
	time_scale(r->a_s, r->inv_s, p, t, 6, 1, p->ks, 0);
	time_scale(r->a_l, r->inv_l, p, t, 12, 1, p->ks, p->ka);
	time_scale(r->a_b, r->inv_b, p, t, 4, 3, p->kb, 0);
	arb_init(r->a_t); arb_init(r->inv_t);
	r->tension = p->tension > 0;
	time_scale(r->a_t, r->inv_t, p, t, 4, 1, p->tension, 0);
	arb_init(r->inv_vs); arb_init(r->inv_va);
	r->viscous = p->etas > 0 || p->etaa > 0;
	viscous_group(r->inv_vs, p, p->etas, 0);
	viscous_group(r->inv_va, p, p->etas, p->etaa);
	mu0_of(r->D0, p);
	{
		arb_t kT;

		arb_init(kT);
		kT_of(kT, p);
		arb_mul(r->D0, r->D0, kT, REF_PREC);
		arb_clear(kT);
	}
	ratio_of(r->ratio, p);
}

static void times_clear(ref_times *r)
{
	arb_clear(r->a_s); arb_clear(r->a_l); arb_clear(r->a_b);
	arb_clear(r->inv_s); arb_clear(r->inv_l); arb_clear(r->inv_b);
	arb_clear(r->D0); arb_clear(r->ratio);
	arb_clear(r->a_t); arb_clear(r->inv_t);
	arb_clear(r->inv_vs); arb_clear(r->inv_va);
}

/* 2 D0 t */
static void two_d0t(arb_t res, const ref_times *r, double t)
{
	arb_set(res, r->D0);
	mul_d(res, t);
	arb_mul_2exp_si(res, res, 1);
}

static mob_ref_args time_args(const ref_times *r)
{
	mob_ref_args a = { NULL, NULL, NULL, NULL, r->a_s, r->a_l, r->a_b,
			   r->inv_s, r->inv_l, r->inv_b, NULL,
			   r->tension ? r->a_t : NULL,
			   r->tension ? r->inv_t : NULL,
			   r->viscous ? r->inv_vs : NULL,
			   r->viscous ? r->inv_va : NULL, NULL, NULL, 0 };

	return a;
}

/* Delta and t Delta' summed over the reference parts (per R/z0); d, q
 * are scratch for one part. */
static int ref_td_sum(arb_t delta, arb_t tdp, arb_t d, arb_t q, mob_dir dir,
		      const ref_times *r)
{
	mob_ref_args a = time_args(r);
	int n, status = GSL_SUCCESS;
	const mob_ref_part *parts = mob_ref_parts(dir, &n);

	arb_zero(delta);
	arb_zero(tdp);
	for (int i = 0; i < n; i++) {
		int s = parts[i].td(d, q, &a);

		status = status ? status : s;
		arb_add(delta, delta, d, REF_PREC);
		arb_add(tdp, tdp, q, REF_PREC);
	}
	return status;
}

/* The VACF of each part, out[i] for part i of the reference part table
 * (n rows; per R/z0). */
static int ref_vacf_parts(arb_ptr out, const mob_ref_part *parts, int n,
			  const ref_times *r)
{
	mob_ref_args a = time_args(r);
	int status = GSL_SUCCESS;

	for (int i = 0; i < n; i++) {
		int s = parts[i].vacf(out + i, &a);

		status = status ? status : s;
	}
	return status;
}

/* ---- order=exact in the time domain -------------------------------------- */

/* What the reference FDT integrates: base + Delta mu/mu0 (R/z0 included)
 * of exact.h's reference route (degree L + 8, other q and cos theta rules:
 * mob_exact_ctx_init_reference) at every frequency it asks for, with no
 * table; base 1 for the MSD's mu/mu0, 0 for the VACF's correction. */
typedef struct exact_fdt_ref {
	const mob_params *p;
	mob_exact_ctx ctx;
	double base;
} exact_fdt_ref;

static int exact_ref_delta(const exact_fdt_ref *r, const mob_exact_kernels *k,
			   double complex *m, double *err)
{
	mob_cresult d;
	int status = mob_exact_delta_e(&r->ctx, k, &d);

	*m = r->base + d.val;
	*err = d.err_re;
	return status;
}

static int exact_ref_mobility(double omega, void *vctx, double complex *m,
			      double *err)
{
	const exact_fdt_ref *r = vctx;
	mob_exact_kernels k;

	mob_exact_kernels_at(r->p, omega, &k);
	return exact_ref_delta(r, &k, m, err);
}

/* Re Delta mu/mu0 as omega -> inf: the reference route at the kernels'
 * limit (exact.h; 0 to rounding for an elastic membrane, whose kernels
 * vanish there, a hard part's or a viscous plateau's value otherwise):
 * the delta at t = 0 that phi(t > 0) leaves out. */
static int exact_ref_high_frequency(const exact_fdt_ref *r, double *re_inf)
{
	mob_groups g;
	mob_exact_kernels k;
	double complex m;
	double err;
	int status;

	mob_groups_at(r->p, 1, 0, &g);
	status = mob_exact_kernels_high_frequency(&g, &k);
	if (!status)
		status = exact_ref_delta(r, &k, &m, &err);
	*re_inf = creal(m);
	return status;
}

/* The fast path's exact wall (its {val, err}) and the Arb twins' value. */
static int exact_wall_pair(const mob_params *p, mob_dir dir, mob_result *fast,
			   double *ref)
{
	double h = p->z0 / p->R;
	int status = mob_wall_exact_mobility_e(dir, h, fast);

	return status ? status : ref_wall_exact_mu(dir, h, ref);
}

/* order=exact, steady: the msd row from the reference route's Re mu (no
 * table) through fdt_panels.h's fixed panels (not fdt.c's adaptive ones):
 * msd, delta and alpha (S/C: no differencing), each bounded by the fast
 * row's err plus the second route's own; msd_bulk, 2 D0 t, in Arb;
 * msd_wall 2 D0 t times the Arb twins of the exact wall (as
 * mob_refrow_wall's), bounded by the fast wall's err and the roundings. */
static int refrow_msd_exact(const mob_params *p, const mob_request *rq,
			    double t, double *ref, double *est)
{
	exact_fdt_ref c = { p, { 0 }, 1 };
	mob_result ratio, alpha, wall;
	mob_msd m;
	ref_times r;
	arb_t x;
	double mu_wall;
	int status = mob_model_msd_cached(p, rq->dir, t, rq->bending,
					  rq->model, rq->exact, &m);

	if (!status)
		status = exact_wall_pair(p, rq->dir, &wall, &mu_wall);
	if (!status)
		status = mob_exact_ctx_init_reference(&c.ctx, rq->dir,
						      p->z0 / p->R);
	if (status)
		return status;
	status = mob_fdt_panels_e(exact_ref_mobility, &c, t, &ratio, &alpha);
	mob_exact_ctx_free(&c.ctx);
	if (status)
		return status;
	times_init(&r, p, t);
	arb_init(x);
	two_d0t(x, &r, t);
	ref[0] = t;
	ref[4] = mid_d(x);
	ref[1] = ref[4] * ratio.val;
	ref[2] = 1 - ratio.val;
	ref[3] = alpha.val;
	ref[5] = ref[4] * mu_wall;
	ref[6] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = m.err + ref[4] * ratio.err + MOB_EPS * fabs(ref[1]);
	est[2] = m.delta.err + ratio.err + MOB_EPS;
	est[3] = m.alpha.err + alpha.err;
	est[4] = TWO_D0T_ROUNDINGS * MOB_EPS * fabs(ref[4]);
	/* the fast 2 D0 t times w, and this row's product: two roundings */
	est[5] = ref[4] * wall.err +
		 (TWO_D0T_ROUNDINGS + 2) * MOB_EPS * fabs(ref[5]);
	est[6] = MOB_REF_SKIP;
	arb_clear(x);
	times_clear(&r);
	return GSL_SUCCESS;
}

int mob_refrow_msd(const mob_params *p, const mob_request *rq, double t,
		   double *ref, double *est)
{
	ref_times r;
	arb_t d1, d2, q1, q2, one_minus, x;
	mob_msd m;
	double cr = mob_wall_coefficient(rq->dir) * mob_ratio(p);
	int status;

	if (mob_model_is_exact(rq->model))
		return refrow_msd_exact(p, rq, t, ref, est);
	status = mob_model_msd(p, rq->dir, t, MOB_BEND_EXACT, MOB_STEADY, &m);
	if (status)
		return status;
	times_init(&r, p, t);
	arb_init(d1); arb_init(d2); arb_init(q1); arb_init(q2);
	arb_init(one_minus); arb_init(x);
	status = ref_td_sum(d1, q1, d2, q2, rq->dir, &r);
	arb_mul(d1, d1, r.ratio, REF_PREC);           /* Delta */
	arb_mul(q1, q1, r.ratio, REF_PREC);           /* t Delta' */
	arb_sub_ui(one_minus, d1, 1, REF_PREC);
	arb_neg(one_minus, one_minus);                /* 1 - Delta */
	ref[0] = t;
	two_d0t(x, &r, t);
	ref[4] = mid_d(x);
	arb_mul(x, x, one_minus, REF_PREC);
	ref[1] = mid_d(x);
	ref[2] = mid_d(d1);
	arb_div(x, q1, one_minus, REF_PREC);
	arb_sub_ui(x, x, 1, REF_PREC);
	arb_neg(x, x);                                /* alpha */
	ref[3] = mid_d(x);
	ratio_of(d2, p);
	mul_d(d2, mob_wall_coefficient(rq->dir));
	arb_add_ui(d2, d2, 1, REF_PREC);
	two_d0t(x, &r, t);
	arb_mul(x, x, d2, REF_PREC);
	ref[5] = mid_d(x);
	ref[6] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	est[2] = m.delta.err;
	est[3] = m.alpha.err;
	est[4] = TWO_D0T_ROUNDINGS * MOB_EPS * fabs(ref[4]);
	est[5] = (WALL_ROUNDINGS + fabs(cr) / fabs(1 + cr)) * MOB_EPS *
		 fabs(ref[5]);
	est[6] = MOB_REF_SKIP;
	arb_clear(d1); arb_clear(d2); arb_clear(q1); arb_clear(q2);
	arb_clear(one_minus); arb_clear(x);
	times_clear(&r);
	return status;
}

/* The scaled VACF's time scale as the fast path picks it (model.c): T_s,
 * or T_b without a finite nonzero T_s, or 0; as a ball, 1/inv. */
static void vacf_scale_ball(arb_t T, const ref_times *r)
{
	if (arb_is_finite(r->inv_s) && !arb_is_zero(r->inv_s))
		arb_inv(T, r->inv_s, REF_PREC);
	else if (arb_is_finite(r->inv_b) && !arb_is_zero(r->inv_b))
		arb_inv(T, r->inv_b, REF_PREC);
	else
		arb_zero(T);
}

/* The fast path's bound of each part, err[i] for part i of the part
 * table (R/z0 included). */
static int vacf_part_errs(const mob_params *p, mob_dir dir, double t,
			  double *err)
{
	int n, status = GSL_SUCCESS;
	const mob_part *parts = mob_parts(dir, &n);
	mob_groups g;

	mob_groups_at(p, 0, 0, &g);
	for (int i = 0; i < n; i++) {
		mob_result r;
		int s = parts[i].vacf(&g, t, MOB_BEND_EXACT, &r);

		status = status ? status : s;
		err[i] = g.ratio * r.err;
	}
	return status;
}

/* Each part's NAME.scaled = -phi_part T/D0 (v: per R/z0, R/z0 in r) with
 * the fast part's err times T plus the roundings of T and D0 (4 eps). */
static void vacf_parts_put(const mob_ref_part *parts, int n, arb_srcptr v,
			   const double *err, const arb_t T, double Td,
			   double *ref, double *est)
{
	arb_t x;

	arb_init(x);
	for (int i = 0; i < n; i++) {
		int c = part_col(MOB_Q_VACF, parts[i].name, "scaled");

		arb_mul(x, v + i, T, REF_PREC);
		arb_neg(x, x);
		ref[c] = mid_d(x);
		est[c] = err[i] * Td + 4 * MOB_EPS * fabs(ref[c]);
	}
	arb_clear(x);
}

/* order=exact, steady: the vacf row from the reference route's Re Delta mu
 * (no table) by fdt_panels.h's cosine transform, phi/D0 = (2/pi) int
 * (Re Delta mu - re_inf) cos(omega t) domega (the fast path takes the
 * sine transform of the table's slope); vacf and scaled bounded by the
 * fast row's err plus the second route's own.  The parts' NAME.scaled
 * (each part's own exact VACF, a table each) are not compared: a second
 * route for each would double the row's ~1 s; test_exact_quantities
 * checks them against first order far from the membrane. */
static int refrow_vacf_exact(const mob_params *p, const mob_request *rq,
			     double t, double *ref, double *est)
{
	int cv = col_of(MOB_Q_VACF, "vacf"), cs = col_of(MOB_Q_VACF, "scaled");
	exact_fdt_ref c = { p, { 0 }, 0 };
	const mob_quantity_desc *qd = mob_quantity_of(MOB_Q_VACF);
	mob_vacf fast;
	mob_result phi;
	ref_times r;
	arb_t T, x;
	double re_inf, Td, D0;
	int status = mob_model_vacf_cached(p, rq->dir, t, rq->bending,
					   rq->model, rq->exact, &fast);

	if (!status)
		status = mob_exact_ctx_init_reference(&c.ctx, rq->dir,
						      p->z0 / p->R);
	if (status)
		return status;
	status = exact_ref_high_frequency(&c, &re_inf);
	if (!status)
		status = mob_fdt_panels_vacf_e(exact_ref_mobility, &c, t,
					       re_inf, &phi);
	mob_exact_ctx_free(&c.ctx);
	if (status)
		return status;
	times_init(&r, p, t);
	arb_init(T);
	arb_init(x);
	vacf_scale_ball(T, &r);
	Td = mid_d(T);
	D0 = mid_d(r.D0);
	for (int k = 0; qd->cols[k].name; k++) {	/* the parts' columns */
		ref[k] = NAN;
		est[k] = MOB_REF_SKIP;
	}
	ref[col_of(MOB_Q_VACF, "t")] = t;
	est[col_of(MOB_Q_VACF, "t")] = MOB_REF_EXACT;
	arb_set_d(x, phi.val);
	arb_mul(x, x, r.D0, REF_PREC);
	ref[cv] = mid_d(x);                        /* phi */
	est[cv] = fast.phi.err + D0 * phi.err + MOB_EPS * fabs(ref[cv]);
	arb_set_d(x, phi.val);
	arb_mul(x, x, T, REF_PREC);
	arb_neg(x, x);
	ref[cs] = mid_d(x);                        /* -phi T/D0 */
	est[cs] = (fast.phi.err / mob_D0(p) + phi.err) * Td +
		  4 * MOB_EPS * fabs(ref[cs]);
	arb_clear(T);
	arb_clear(x);
	times_clear(&r);
	return GSL_SUCCESS;
}

int mob_refrow_vacf(const mob_params *p, const mob_request *rq, double t,
		    double *ref, double *est)
{
	ref_times r;
	int n, cv = col_of(MOB_Q_VACF, "vacf"), cs = col_of(MOB_Q_VACF, "scaled");
	const mob_ref_part *parts = mob_ref_parts(rq->dir, &n);
	arb_ptr v;
	arb_t sum, T, x;
	mob_vacf fast;
	double err[MOB_MAX_PARTS], Td;
	int status;

	if (mob_model_is_exact(rq->model))
		return refrow_vacf_exact(p, rq, t, ref, est);
	status = mob_model_vacf(p, rq->dir, t, MOB_BEND_EXACT, &fast);
	if (!status)
		status = vacf_part_errs(p, rq->dir, t, err);
	if (status)
		return status;
	times_init(&r, p, t);
	v = _arb_vec_init(n);
	arb_init(sum); arb_init(T); arb_init(x);
	status = ref_vacf_parts(v, parts, n, &r);
	arb_zero(sum);
	for (int i = 0; i < n; i++) {
		arb_mul(v + i, v + i, r.ratio, REF_PREC); /* R/z0 in */
		arb_add(sum, sum, v + i, REF_PREC);
	}
	vacf_scale_ball(T, &r);
	Td = mid_d(T);
	row_zero(MOB_Q_VACF, ref, est);
	ref[col_of(MOB_Q_VACF, "t")] = t;
	arb_mul(x, sum, r.D0, REF_PREC);
	ref[cv] = mid_d(x);                        /* phi */
	arb_mul(x, sum, T, REF_PREC);
	arb_neg(x, x);
	ref[cs] = mid_d(x);                        /* -phi T/D0 */
	vacf_parts_put(parts, n, v, err, T, Td, ref, est);
	est[col_of(MOB_Q_VACF, "t")] = MOB_REF_EXACT;
	est[cv] = MOB_REF_ERRCOL;
	est[cs] = fast.phi.err * Td / mob_D0(p) + 4 * MOB_EPS * fabs(ref[cs]);
	est[col_of(MOB_Q_VACF, "err")] = MOB_REF_SKIP;
	_arb_vec_clear(v, n);
	arb_clear(sum); arb_clear(T); arb_clear(x);
	times_clear(&r);
	return status;
}

/* ---- the exact hard wall ------------------------------------------------- */

/* The wall row (wall_exact.h) from the Arb twins at the row's z0/R: the
 * reference is taken at the printed z0_over_R, the double x/R, as the row
 * is.  Perpendicular: Brenner's series with a rigorous tail; parallel: the
 * truncated system solved exactly at twice the fast path's finer
 * truncation, so that its own truncation error is far below the fast
 * path's err, which must bound the difference. */
static int ref_wall_exact_mu(mob_dir dir, double h, double *mu)
{
	double lam, ft, tt, fr, tr;
	mob_wall_resistance r;
	int status;

	if (dir == MOB_PERP) {
		status = mob_ref_wall_perp_friction(h, &lam);
		*mu = 1 / lam;
		return status;
	}
	status = mob_wall_exact_par_resistance_e(h, &r);
	if (!status)
		status = mob_ref_wall_par_resistance(h, 2 * r.N, &ft, &tt, &fr,
						     &tr);
	*mu = tr / (ft * tr - fr * tt);
	return status;
}

int mob_refrow_wall(const mob_params *p, const mob_request *rq, double x,
		    double *ref, double *est)
{
	double h = x / p->R;
	arb_t first;
	int status = ref_wall_exact_mu(rq->dir, h, &ref[3]);

	if (status)
		return status;
	arb_init(first);
	arb_set_d(first, x);
	arb_ui_div(first, 1, first, REF_PREC);
	mul_d(first, p->R);
	mul_d(first, mob_wall_coefficient(rq->dir));
	arb_add_si(first, first, 1, REF_PREC);
	ref[0] = x;
	ref[1] = h;
	ref[2] = mid_d(first);
	ref[4] = 0;
	est[0] = est[1] = MOB_REF_EXACT;
	/* 1 + c R/z0 in double: R/z0 and c times it round by u |c R/z0| each,
	 * the sum by u |first| (near contact the sum cancels) */
	est[2] = MOB_EPS * (fabs(ref[2] - 1) + fabs(ref[2]));
	est[3] = MOB_REF_ERRCOL;
	est[4] = MOB_REF_SKIP;
	arb_clear(first);
	return GSL_SUCCESS;
}

/* ---- rotation and coupling ----------------------------------------------- */

/* The rotation and coupling rows (quantity.c's rotation_fill): the parts
 * from the Arb twin (ref_rotation.h) at this file's groups, times
 * (R/z0)^power at 256 bits; the hard-wall column as an exact rational
 * times that power. */
static int refrow_rotation_kind(const mob_params *p, const mob_request *rq,
				mob_rot_kind kind, double x, double *ref,
				double *est)
{
	double omega = omega_input(p, rq->axis, x);
	int power = mob_rotation_power(kind);
	mob_rotation fast;
	ref_groups g;
	acb_t shear, bending, total;
	arb_t scale, wall;
	int status = mob_rotation_at(p, kind, omega, &fast);

	if (status)
		return status;
	acb_init(shear);
	acb_init(bending);
	acb_init(total);
	arb_init(scale);
	arb_init(wall);
	groups_init(&g, p, omega, MOB_STEADY);
	status = mob_ref_rotation_arb(kind, g.beta, g.beta_t, g.beta_b,
				      g.tension ? g.beta_n : NULL, shear,
				      bending, total);
	ratio_of(scale, p);
	/* the coupling's hard wall is its next order, eps^4/8 */
	arb_pow_ui(wall, scale, kind == MOB_ROT_COUPLING ? 4 : (ulong)power,
		   REF_PREC);
	mul_d(wall, kind == MOB_ROT_COUPLING
			    ? 0.125
			    : mob_rotation_wall_part(kind, 0) +
				      mob_rotation_wall_part(kind, 1));
	arb_pow_ui(scale, scale, (ulong)power, REF_PREC);
	acb_mul_arb(shear, shear, scale, REF_PREC);
	acb_mul_arb(bending, bending, scale, REF_PREC);
	acb_mul_arb(total, total, scale, REF_PREC);
	ref[0] = omega / (2 * M_PI);
	ref[1] = omega;
	ref[2] = mid_d(g.beta);
	ref[3] = mid_d(g.beta_b);
	ref[4] = mid_d(g.beta_t);
	put_c(&ref[5], &ref[6], shear);
	put_c(&ref[7], &ref[8], bending);
	put_c(&ref[9], &ref[10], total);
	ref[11] = mid_d(wall);
	ref[12] = 0;
	est[0] = est[1] = MOB_REF_EXACT;
	for (int c = 2; c <= 4; c++)
		est[c] = group_est(ref[c]);
	est[5] = fast.shear.err_re;
	est[6] = fast.shear.err_im;
	est[7] = fast.bending.err_re;
	est[8] = fast.bending.err_im;
	est[9] = est[10] = MOB_REF_ERRCOL;
	/* R/z0, its power and the product: 5 roundings */
	est[11] = 4 * MOB_EPS * fabs(ref[11]);
	est[12] = MOB_REF_SKIP;
	groups_clear(&g);
	acb_clear(shear);
	acb_clear(bending);
	acb_clear(total);
	arb_clear(scale);
	arb_clear(wall);
	return status;
}

int mob_refrow_rotation(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est)
{
	return refrow_rotation_kind(p, rq, (mob_rot_kind)rq->dir, x, ref, est);
}

int mob_refrow_coupling(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est)
{
	return refrow_rotation_kind(p, rq, MOB_ROT_COUPLING, x, ref, est);
}

/* ---- the rotational time domain ------------------------------------------ */

/* 2 D_r t in double (rotation_td.c): D0's roundings, 3/(4 R^2) and 2 t;
 * its bound of 6 MOB_EPS (12 u), and the wall's 1 + c eps^3 four more. */
#define TWO_DRT_ROUNDINGS 6
#define ROT_WALL_ROUNDINGS 10

/* res = D_r = kB T/(8 pi eta R^3). */
static void rot_D0_of(arb_t res, const mob_params *p)
{
	arb_t kT;

	arb_init(kT);
	arb_const_pi(res, REF_PREC);
	arb_mul_ui(res, res, 8, REF_PREC);
	mul_d(res, p->eta);
	for (int i = 0; i < 3; i++)
		mul_d(res, p->R);
	arb_inv(res, res, REF_PREC);
	kT_of(kT, p);
	arb_mul(res, res, kT, REF_PREC);
	arb_clear(kT);
}

/* Delta and t Delta' summed over the parts and each part's VACF (1/s),
 * eps^3 included, from the twin (ref_rotation.h). */
static int ref_rotation_time(mob_rot_kind kind, const ref_times *r,
			     arb_t delta, arb_t tdp, arb_ptr vacf)
{
	mob_ref_args a = time_args(r);
	arb_ptr d = _arb_vec_init(2), q = _arb_vec_init(2);
	arb_t eps3;
	int status = mob_ref_rotation_td_arb(kind, &a, d, q, vacf);

	arb_init(eps3);
	arb_pow_ui(eps3, r->ratio, 3, REF_PREC);
	arb_add(delta, d, d + 1, REF_PREC);
	arb_mul(delta, delta, eps3, REF_PREC);
	arb_add(tdp, q, q + 1, REF_PREC);
	arb_mul(tdp, tdp, eps3, REF_PREC);
	for (int b = 0; b < 2; b++)
		arb_mul(vacf + b, vacf + b, eps3, REF_PREC);
	_arb_vec_clear(d, 2);
	_arb_vec_clear(q, 2);
	arb_clear(eps3);
	return status;
}

int mob_refrow_msad(const mob_params *p, const mob_request *rq, double t,
		    double *ref, double *est)
{
	mob_rot_kind kind = (mob_rot_kind)rq->dir;
	mob_rotation_msad m;
	ref_times r;
	arb_ptr v;
	arb_t delta, tdp, one_minus, x, drt;
	double c = mob_rotation_wall_part(kind, 0) +
		   mob_rotation_wall_part(kind, 1);
	int status = mob_rotation_msad_at(p, kind, t, &m);

	if (status)
		return status;
	times_init(&r, p, t);
	v = _arb_vec_init(2);
	arb_init(delta); arb_init(tdp); arb_init(one_minus); arb_init(x);
	arb_init(drt);
	status = ref_rotation_time(kind, &r, delta, tdp, v);
	arb_sub_ui(one_minus, delta, 1, REF_PREC);
	arb_neg(one_minus, one_minus);                /* 1 - Delta */
	rot_D0_of(drt, p);
	mul_d(drt, 2 * t);                            /* 2 D_r t (2t exact) */
	ref[0] = t;
	arb_mul(x, drt, one_minus, REF_PREC);
	ref[1] = mid_d(x);
	ref[2] = mid_d(delta);
	arb_div(x, tdp, one_minus, REF_PREC);
	arb_sub_ui(x, x, 1, REF_PREC);
	arb_neg(x, x);                                /* alpha */
	ref[3] = mid_d(x);
	ref[4] = mid_d(drt);
	arb_pow_ui(x, r.ratio, 3, REF_PREC);
	mul_d(x, c);
	arb_add_ui(x, x, 1, REF_PREC);
	arb_mul(x, x, drt, REF_PREC);                 /* 2 D_r t (1 + c eps^3) */
	ref[5] = mid_d(x);
	ref[6] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	est[2] = m.delta.err;
	est[3] = m.alpha.err;
	est[4] = TWO_DRT_ROUNDINGS * MOB_EPS * fabs(ref[4]);
	est[5] = ROT_WALL_ROUNDINGS * MOB_EPS * fabs(ref[5]);
	est[6] = MOB_REF_SKIP;
	_arb_vec_clear(v, 2);
	arb_clear(delta); arb_clear(tdp); arb_clear(one_minus); arb_clear(x);
	arb_clear(drt);
	times_clear(&r);
	return status;
}

int mob_refrow_rvacf(const mob_params *p, const mob_request *rq, double t,
		     double *ref, double *est)
{
	mob_rot_kind kind = (mob_rot_kind)rq->dir;
	mob_rotation_vacf fast;
	mob_result parts[2];
	mob_groups g;
	ref_times r;
	arb_ptr v;
	arb_t delta, tdp, sum, T, x;
	double Td, eps3;
	int status = mob_rotation_vacf_at(p, kind, t, &fast);

	mob_groups_at(p, 0, 0, &g);
	eps3 = g.ratio * g.ratio * g.ratio;
	if (!status)	/* the fast parts' bounds */
		status = mob_rotation_vacf_parts_e(kind, &g, t, parts);
	if (status)
		return status;
	times_init(&r, p, t);
	v = _arb_vec_init(2);
	arb_init(delta); arb_init(tdp); arb_init(sum); arb_init(T); arb_init(x);
	status = ref_rotation_time(kind, &r, delta, tdp, v);
	arb_add(sum, v, v + 1, REF_PREC);
	vacf_scale_ball(T, &r);
	Td = mid_d(T);
	ref[0] = t;
	rot_D0_of(x, p);
	arb_mul(x, x, sum, REF_PREC);
	ref[1] = mid_d(x);                            /* phi_r */
	arb_mul(x, sum, T, REF_PREC);
	arb_neg(x, x);
	ref[2] = mid_d(x);                            /* -phi_r T/D_r */
	ref[3] = 0;
	est[0] = MOB_REF_EXACT;
	est[1] = MOB_REF_ERRCOL;
	est[2] = fast.phi.err * Td / mob_rotation_D0(p) +
		 4 * MOB_EPS * fabs(ref[2]);
	est[3] = MOB_REF_SKIP;
	for (int b = 0; b < 2; b++) {	/* shear.scaled, bending.scaled */
		arb_mul(x, v + b, T, REF_PREC);
		arb_neg(x, x);
		ref[4 + b] = mid_d(x);
		est[4 + b] = parts[b].err * eps3 * Td +
			     4 * MOB_EPS * fabs(ref[4 + b]);
	}
	_arb_vec_clear(v, 2);
	arb_clear(delta); arb_clear(tdp); arb_clear(sum); arb_clear(T);
	arb_clear(x);
	times_clear(&r);
	return status;
}
