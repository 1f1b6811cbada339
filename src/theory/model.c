/* model.c - sums the parts of the theory for one parameter set and one
 * direction, scaled by R/z0, in SI units. */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "model.h"
#include "parts.h"
#include "order.h"
#include "steady.h"
#include "unsteady.h"
#include "bulk.h"
#include "timedomain.h"
#include "fdt.h"
#include "wall_unsteady.h"
#include "wall_exact.h"
#include "exact.h"
#include "exact_unsteady.h"

static void scale_cresult(mob_cresult *r, double s)
{
	r->val *= s;
	r->err_re *= s;
	r->err_im *= s;
}

/* A value below DBL_MIN (0 included: underflowed, the true value is not
 * 0) has lost its relative accuracy: two roundings into the subnormals
 * (2 D0 t, then the product) cost at most the subnormal spacing. */
static double subnormal_floor(double val, double err)
{
	return fabs(val) < DBL_MIN ? err + DBL_TRUE_MIN : err;
}

/* a + b, with the rounding of the sum added. */
static mob_cresult add_cresult(mob_cresult a, mob_cresult b)
{
	mob_cresult s;

	s.val = a.val + b.val;
	s.err_re = a.err_re + b.err_re + MOB_EPS * fabs(creal(s.val));
	s.err_im = a.err_im + b.err_im + MOB_EPS * fabs(cimag(s.val));
	return s;
}

/* Bound on the relative rounding of a group computed by params.c from
 * the raw parameters (beta: 5 u, beta_t: 4 u, beta_b: ~4 u with cbrt's
 * ulp; u = MOB_EPS/2), and of R/z0 with the product by it (2 u). */
#define GROUP_ROUNDING (3 * MOB_EPS)
#define RATIO_ROUNDING MOB_EPS

/* Adds to a steady part's err what the rounding of its group g moves it
 * by.  Every integrand of steady.h is w(x) i/(a - i y) with w >= 0, a = g
 * (shear) or g^3/8 (bending) and y >= 0, so its real part -w y/(a^2+y^2)
 * and imaginary part w a/(a^2+y^2) each have one sign, and d/d log a
 * changes them by at most 2 and 1 times themselves: |d Re/d log g| <=
 * 2 k |Re|, |d Im/d log g| <= k |Im| with k = d log a/d log g (1 or 3).
 * Par shear's two terms (beta and beta_t) share those signs. */
static void add_group_rounding(mob_cresult *r, int k)
{
	r->err_re += (2 * k * GROUP_ROUNDING + RATIO_ROUNDING) *
		     fabs(creal(r->val));
	r->err_im += (k * GROUP_ROUNDING + RATIO_ROUNDING) *
		     fabs(cimag(r->val));
}

/* Adds the rounding of R/z0 and of the product by it. */
static void add_ratio_rounding(mob_cresult *r)
{
	r->err_re += RATIO_ROUNDING * fabs(creal(r->val));
	r->err_im += RATIO_ROUNDING * fabs(cimag(r->val));
}

/* Adds a part's terms beyond first order (order.h) to its steady value. */
static int add_higher_orders(mob_dir dir, const mob_part *part,
			     const mob_groups *g, int order, mob_cresult *r)
{
	mob_cresult extra;
	int status;

	if (order == 1)
		return GSL_SUCCESS;
	status = mob_order_steady_e(dir, part->name, g, order, &extra);
	*r = add_cresult(*r, extra);
	return status;
}

/* Every part of the direction, steady or with fluid inertia (first order
 * only: order.h has no unsteady terms). */
static int mobility_parts(mob_dir dir, const mob_groups *g, int unsteady,
			  int order, double tol, mob_mobility *out)
{
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	out->nparts = n;
	for (int i = 0; i < n; i++) {
		mob_cresult *r = &out->part[i];
		int status = unsteady ? parts[i].unsteady(g, tol, r)
				      : parts[i].steady(g, r);

		if (status)
			return status;
		if (!unsteady)
			add_group_rounding(r, parts[i].group_power);
		else	/* unsteady.c's err has the groups' rounding */
			add_ratio_rounding(r);
		if (unsteady && order > 1)
			return GSL_EDOM;
		status = add_higher_orders(dir, &parts[i], g, order, r);
		if (status)
			return status;
	}
	return GSL_SUCCESS;
}


/* DBL_MAX/2/c^k, the argument at which a group c x^(1/k) reaches half of
 * DBL_MAX; inf when c is 0 or inf (a modulus 0 or inf: an exact limit). */
static double group_edge(double c, double k)
{
	return c > 0 && isfinite(c) ? pow(DBL_MAX / 2 / c, k) : INFINITY;
}

/* The omega at which sigma = z0 (rho omega/eta)^(1/2) reaches the
 * unsteady integrals' MOB_UNSTEADY_SIGMA_MAX, or its rho omega/eta overflows
 * (inf without fluid: sigma = 0). */
static double sigma_edge(const mob_params *p)
{
	double c = mob_sigma(p, 1), r = MOB_UNSTEADY_SIGMA_MAX / c;

	if (!(c > 0 && isfinite(c)))
		return INFINITY;
	return fmin(r * r, DBL_MAX / 2 / p->rho * fmin(p->eta, 1));
}

double mob_model_highest_omega(const mob_params *p, mob_model_kind model)
{
	double hi = fmin(group_edge(mob_beta(p, 1), 1),
			 group_edge(mob_beta_t(p, 1), 1));

	hi = fmin(hi, DBL_MAX / 2);	/* omega itself */
	hi = fmin(hi, group_edge(mob_beta_b(p, 1), 3));
	hi = fmin(hi, group_edge(mob_beta_n(p, 1), 1));	/* tension */
	if (mob_model_has_inertia(model))	/* sigma^2 finite: unsteady.h */
		hi = fmin(hi, sigma_edge(p));
	return hi;
}

/* The bulk term of the model: none (steady), exact (bulk.h) or the
 * paper's (unsteady.h). */
static void bulk_at(const mob_params *p, double omega, mob_model_kind model,
		    mob_mobility *out)
{
	if (!mob_model_has_inertia(model)) {
		out->bulk = 0;
		out->bulk_ratio = (mob_cresult){ 1, 0, 0 };
	} else if (mob_model_paper_bulk(model)) {
		double R_lambda = p->R * sqrt(p->rho * omega / p->eta);

		out->bulk = mob_unsteady_bulk(R_lambda);
		out->bulk_ratio = mob_unsteady_bulk_ratio(R_lambda);
	} else {
		mob_bulk_times bt = mob_bulk_times_of(p);

		out->bulk = mob_bulk_minus_one(omega, bt);
		out->bulk_ratio = mob_bulk_ratio(omega, bt);
	}
}

mob_cresult mob_model_bulk_ratio(const mob_params *p, double omega,
				 mob_model_kind model)
{
	mob_mobility m;

	bulk_at(p, omega, model, &m);
	return m.bulk_ratio;
}

/* The steady solver's selections sel through the cache's projections. */
static int exact_steady_sets(const mob_params *p, mob_dir dir,
			     mob_exact_cache *cache, int n,
			     const mob_exact_kernels *sel, mob_cresult *r)
{
	mob_exact_ctx own;
	const mob_exact_ctx *c;
	int status = mob_exact_cache_get(cache, dir, p->z0 / p->R, &own, &c);
	if (status)
		return status;
	status = mob_exact_delta_sets_e(c, &sel[0], n, sel, r);
	if (c == &own)
		mob_exact_ctx_free(&own);
	return status;
}

/* With fluid inertia (exact_unsteady.h): the selections solved together
 * (they share the projections) on the cache's polar rules, the
 * correction relative to the exact bulk (bulk.h, the particle's mass
 * included), lambda = sigma/h in units of R. */
static int exact_unsteady_sets(const mob_params *p, mob_dir dir,
			       const mob_groups *g, mob_exact_cache *cache,
			       int n, const mob_exact_kernels *sel,
			       mob_cresult *r)
{
	double h = p->z0 / p->R, rp = p->rho > 0 ? mob_rhop(p) / p->rho : 0;
	double lambda = g->sigma / h;
	mob_exact_unsteady_geom *own;
	const mob_exact_unsteady_geom *geom;
	int status;

	/* the solver's own refusal, before the rules are built */
	if (!(lambda >= 0) || !(lambda * h <= MOB_EXACT_UNSTEADY_SIGMA_MAX))
		return GSL_EDOM;
	status = mob_exact_cache_unsteady_geom(cache, dir, h, &own, &geom);
	if (!status)
		status = mob_exact_unsteady_delta_geom_e(geom, lambda, rp, n,
							 sel, r);
	mob_exact_unsteady_geom_free(own);
	return status;
}

/* The one place where order=exact's Delta mu comes from: the steady
 * solver or, with fluid inertia, exact_unsteady.h (an elastic membrane:
 * it refuses tension and complex moduli); every quantity at order=exact
 * (mobility's columns, the psd and its wall) goes through it. */
static int exact_sets(const mob_params *p, mob_dir dir, const mob_groups *g,
		      int unsteady, mob_exact_cache *cache, int n,
		      const mob_exact_kernels *sel, mob_cresult *r)
{
	if (unsteady)
		return exact_unsteady_sets(p, dir, g, cache, n, sel, r);
	return exact_steady_sets(p, dir, cache, n, sel, r);
}

/* order=exact (exact.h): total is the solver's whole correction, each
 * part's columns the exact solution with that part's kernels alone (the
 * rest of the membrane absent), so total is not the sum of the parts;
 * their difference is the parts' interaction through the sphere's
 * finite size.  Without with_parts only total is solved (nparts = 0):
 * each part is a solve of its own, which the psd does not show. */
static int exact_parts(const mob_params *p, mob_dir dir, const mob_groups *g,
		       int unsteady, int with_parts, mob_exact_cache *cache,
		       mob_mobility *out)
{
	mob_exact_kernels sel[1 + MOB_MAX_PARTS];
	mob_cresult r[1 + MOB_MAX_PARTS];
	int n, status;
	const mob_part *parts = mob_parts(dir, &n);

	if (!with_parts)
		n = 0;
	mob_exact_kernels_of(g, &sel[0]);
	for (int i = 0; i < n; i++) {
		status = mob_exact_kernels_of_part(g, parts[i].name, &sel[1 + i]);
		if (status)
			return status;
	}
	status = exact_sets(p, dir, g, unsteady, cache, 1 + n, sel, r);
	out->nparts = n;
	out->total = r[0];
	for (int i = 0; i < n; i++)
		out->part[i] = r[1 + i];
	return status;
}

/* The mobility with the unsteady parts asked for relative accuracy tol;
 * at order=exact the parts' own solutions only with with_parts. */
static int mobility_with(const mob_params *p, mob_dir dir, double omega,
			 mob_model_kind model, double tol, int with_parts,
			 mob_exact_cache *cache, mob_mobility *out)
{
	mob_groups g;
	int status;

	if (!(omega >= 0) || isinf(omega))
		return GSL_EDOM;
	if (omega > mob_model_highest_omega(p, model))
		return GSL_EOVRFLW;
	mob_groups_at(p, omega, mob_model_has_inertia(model), &g);
	out->beta = g.beta;
	out->beta_t = g.beta_t;
	out->beta_b = g.beta_b;
	out->sigma = g.sigma;
	if (mob_model_is_exact(model)) {
		bulk_at(p, omega, model, out);
		return exact_parts(p, dir, &g, mob_model_has_inertia(model),
				   with_parts, cache, out);
	}
	status = mobility_parts(dir, &g, mob_model_has_inertia(model),
				mob_model_order(model), tol, out);
	bulk_at(p, omega, model, out);
	if (status)
		return status;
	out->total = (mob_cresult){ 0, 0, 0 };
	for (int i = 0; i < out->nparts; i++) {
		scale_cresult(&out->part[i], g.ratio);
		out->total = add_cresult(out->total, out->part[i]);
	}
	return GSL_SUCCESS;
}

mob_cresult mob_model_mobility_ratio_e(const mob_mobility *m)
{
	mob_cresult r;

	r.val = m->bulk_ratio.val + m->total.val;
	r.err_re = m->bulk_ratio.err_re + m->total.err_re +
		   MOB_EPS * fabs(creal(r.val));
	r.err_im = m->bulk_ratio.err_im + m->total.err_im +
		   MOB_EPS * fabs(cimag(r.val));
	return r;
}

/* The same with every column. */
static int mobility_at(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, double tol, mob_exact_cache *cache,
		       mob_mobility *out)
{
	return mobility_with(p, dir, omega, model, tol, 1, cache, out);
}

int mob_model_mobility(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, mob_mobility *out)
{
	return mobility_at(p, dir, omega, model, MOB_UNSTEADY_TOL, NULL, out);
}

int mob_model_mobility_cached(const mob_params *p, mob_dir dir, double omega,
			      mob_model_kind model, mob_exact_cache *cache,
			      mob_mobility *out)
{
	return mobility_at(p, dir, omega, model, MOB_UNSTEADY_TOL, cache, out);
}

double complex mob_model_mobility_ratio(const mob_mobility *m, double *err)
{
	mob_cresult r = mob_model_mobility_ratio_e(m);

	if (err)
		*err = fmax(r.err_re, r.err_im);
	return r.val;
}

/* Adds a time-domain part to a sum, with the rounding of the sums. */
static void add_td(const mob_td *a, mob_result *delta, mob_result *tdp)
{
	delta->val += a->delta.val;
	delta->err += a->delta.err + MOB_EPS * fabs(delta->val);
	tdp->val += a->tdp.val;
	tdp->err += a->tdp.err + MOB_EPS * fabs(tdp->val);
}

int mob_model_delta(const mob_params *p, mob_dir dir, double t,
		    mob_bending_kind bending, mob_result *delta,
		    mob_result *tdp)
{
	return mob_model_delta_order(p, dir, t, bending, 1, delta, tdp);
}

int mob_model_delta_order(const mob_params *p, mob_dir dir, double t,
			  mob_bending_kind bending, int order,
			  mob_result *delta, mob_result *tdp)
{
	mob_groups g;
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	if (!(t >= 0) || isinf(t))
		return GSL_EDOM;
	mob_groups_at(p, 0, 0, &g);
	*delta = *tdp = (mob_result){ 0, 0 };
	for (int i = 0; i < n; i++) {
		mob_td part;
		int status = parts[i].td(&g, t, bending, &part);

		if (!status && order > 1) {
			add_td(&part, delta, tdp);
			status = mob_order_td_e(dir, parts[i].name, &g, t,
						order, &part);
		}
		if (status)
			return status;
		add_td(&part, delta, tdp);
	}
	delta->val *= g.ratio;
	delta->err *= g.ratio;
	tdp->val *= g.ratio;
	tdp->err *= g.ratio;
	return GSL_SUCCESS;
}

/* Relative rounding of 2 D0 t from the raw parameters: D0 = kB T/(6 pi
 * eta R) and the products by 2, t and a ratio take 7 roundings of half
 * an ulp each. */
#define D0T_ROUNDING (4 * MOB_EPS)

/* Context of the FDT callback: one set, one direction. */
typedef struct fdt_ctx {
	const mob_params *p;
	mob_dir dir;
} fdt_ctx;

/* The membrane's Delta mu/mu0 of the unsteady model (R/z0 included), its
 * parts refined to their rounding (MOB_UNSTEADY_TOL): their err counts in
 * the MSD's, which is to be within a small factor of the actual error. */
static int fdt_membrane(double omega, void *vctx, double complex *m,
			double *err)
{
	const fdt_ctx *c = vctx;
	mob_mobility mob;
	int status = mobility_at(c->p, c->dir, omega, MOB_UNSTEADY,
				 MOB_UNSTEADY_TOL, NULL, &mob);

	if (status)
		return status;
	*m = mob.total.val;
	*err = mob.total.err_re;
	return GSL_SUCCESS;
}

/* Whether no part of the membrane stays rigid at high frequency. */
static int membrane_softens(const mob_params *p)
{
	return isfinite(p->ks) && isfinite(p->ka) && isfinite(p->kb);
}

/* The bulk's MSD/(2 D0 t), (dMSD/dt)/(2 D0) and alpha in closed form:
 * exact (mob_bulk_time_e) or the paper's (mob_unsteady_bulk_msd_e). */
static int bulk_msd(const mob_params *p, mob_model_kind model, double t,
		    mob_result *ratio, mob_result *rate, mob_result *alpha)
{
	mob_bulk_td b;
	int status;

	if (mob_model_paper_bulk(model)) {
		double tau_f = p->rho * p->R * p->R / p->eta;

		return mob_unsteady_bulk_msd_e(tau_f > 0 ? t / tau_f : INFINITY,
					       ratio, rate, alpha);
	}
	status = mob_bulk_time_e(t, mob_bulk_times_of(p), &b);
	*ratio = b.ratio;
	*rate = b.rate;
	alpha->val = b.rate.val / b.ratio.val;
	alpha->err = (b.rate.err + fabs(alpha->val) * b.ratio.err) /
		     b.ratio.val + 2 * MOB_EPS * fabs(alpha->val);
	return status;
}

/* What the FDT integrals work to: near their rounding, so that err (the
 * integrators' estimates, the callback's error) is within a small factor
 * of the actual error (issue 14, item 4); MOB_FDT_TOL is what the status
 * promises. */
#define MOB_FDT_WORK_TOL 1e-12

/* The short-time anchor t_a: BALLISTIC_FRACTION of the shortest time of
 * the set (tau_f, tau_m, T_s, T_l, T_b), where the membrane's MSD has
 * reached its short-time power law and the FDT still converges in a
 * fraction of a second (0 without any finite time). */
#define BALLISTIC_FRACTION 1e-3

static double short_time_anchor(const mob_params *p)
{
	mob_bulk_times bt = mob_bulk_times_of(p);
	double T[5] = { bt.tau_f, bt.tau_m, mob_T_s(p), mob_T_l(p),
			mob_T_b(p) };
	double m = INFINITY;

	for (int i = 0; i < 5; i++)
		if (T[i] > 0 && isfinite(T[i]))
			m = fmin(m, T[i]);
	return isfinite(m) ? BALLISTIC_FRACTION * m : 0;
}

/* Whether msd_unsteady takes the ballistic branch below the anchor: the
 * exact bulk with mass (MSD -> kB T t^2/m_eff) and a membrane that
 * softens (its MSD ~ t^4). */
static int ballistic_applies(const mob_params *p, mob_model_kind model)
{
	return !mob_model_paper_bulk(model) &&
	       mob_bulk_times_of(p).tau_m > 0 && membrane_softens(p) &&
	       short_time_anchor(p) > 0;
}

/* The highest omega the FDT asks the callback for is ~1e41/t (fdt.h). */
#define FDT_REACH 1e42
/* With a rigid part and fluid inertia the FDT misses its tolerance from
 * ~1e-20 of the inertial times (wall preset: t ~ 1e-50 s, and it takes
 * seconds from 1e-30 s): it is computed down to this fraction of the
 * anchor. */
#define RIGID_FRACTION 1e-9
/* With bulk=paper (no mass, no ballistic limit) and finite moduli the
 * FDT at t is the only route: it takes ~0.5 s of CPU at 1e-5 of the
 * set's shortest time, 5 s at 1e-7 (rbc). */
#define PAPER_FRACTION 1e-2

double mob_model_wall_shortest_t(const mob_params *p, mob_model_kind model)
{
	if (!mob_model_has_inertia(model))
		return 0;
	return fmax(FDT_REACH / mob_model_highest_omega(p, model),
		    RIGID_FRACTION * short_time_anchor(p));
}

double mob_model_shortest_t(const mob_params *p, mob_model_kind model)
{
	double reach = FDT_REACH / mob_model_highest_omega(p, model);

	if (!mob_model_has_inertia(model) || ballistic_applies(p, model) ||
	    mob_model_is_exact(model))	/* its tables' FDT: any t, honest err */
		return 0;
	if (!(p->rho > 0))
		return reach;
	if (!membrane_softens(p))
		return fmax(reach, RIGID_FRACTION * short_time_anchor(p));
	return fmax(reach, PAPER_FRACTION * short_time_anchor(p)); /* paper */
}

/* The membrane's ratio and rate at t below the anchor t_a, where its MSD
 * is c t^4 (the exact bulk's kB T t^2/m_eff dominates by (t/tau)^-2):
 * from the FDT at t_a, scaled by (t/t_a)^3 (ratio = MSD/(2 D0 t); rate =
 * 4 ratio).  The local exponent k of the membrane's MSD at t_a, rate/ratio
 * there, tells how far t_a is from the power law: its coefficient then
 * differs from the limit by about |k - 4|/gamma, gamma >= 1/2 the power of
 * the next term, which err counts twice over, with the error of k.
 * GSL_ETOL (the caller computes at t) when k is not within 0.05 of 4 or
 * the anchor's values are not within 1 %. */
static int ballistic_membrane(fdt_ctx *ctx, double t, double t_a,
			      mob_result *rm, mob_result *qm)
{
	mob_result ra, qa;
	double k, rel, x, dev;
	int status = mob_fdt_msd_rate_e(fdt_membrane, ctx, t_a,
					MOB_FDT_WORK_TOL, 1, &ra, &qa);

	if (status && status != GSL_ETOL)
		return status;
	rel = ra.err / fabs(ra.val) + qa.err / fabs(qa.val);
	k = qa.val / ra.val;
	if (!(rel <= 1e-2) || !(fabs(k - 4) <= 0.05))
		return GSL_ETOL;
	x = (t / t_a) * (t / t_a) * (t / t_a);
	dev = 2 * (fabs(k - 4) + k * rel);
	rm->val = ra.val * x;
	rm->err = (fabs(rm->val) * dev + ra.err * x) * (1 + MOB_EPS);
	qm->val = 4 * rm->val;
	qm->err = 4 * rm->err;
	return GSL_SUCCESS;
}

/* The FDT's relative tolerance at order=exact: the table's own error is
 * ~1e-10 (exact.h), so a tighter one would buy nothing.  alpha = S/C
 * carries the table's error amplified (near contact, h = 1.05, the
 * solver's truncation err is 3e-9 of Delta mu and alpha's 4e-8 at
 * t = 100 s), and it has no err column: it is held to 1e-6, below what
 * any plot or fit resolves. */
#define EXACT_FDT_TOL 1e-8
#define EXACT_ALPHA_TOL 1e-6

/* order=exact with fluid inertia: the membrane's ratio and rate through
 * the FDT of the exact Re Delta mu_u (exact_unsteady.h's table, kept in
 * cache). */
static int exact_membrane_msd(const mob_params *p, mob_dir dir, double t,
			      mob_exact_cache *cache, mob_result *rm,
			      mob_result *qm)
{
	mob_exact_inertia_table own;
	const mob_exact_inertia_table *table;
	int status = mob_exact_cache_inertia_table(cache, p, dir, &own, &table);

	if (status)
		return status;
	status = mob_exact_inertia_msd_rate_e(table, t, EXACT_FDT_TOL, rm, qm);
	if (table == &own)
		mob_exact_inertia_table_free(&own);
	return status;
}

/* The membrane's ratio and rate: the ballistic branch below the anchor,
 * else (or where that branch cannot vouch for itself) the FDT at t; at
 * order=exact the exact solver's. */
static int membrane_msd(const mob_params *p, mob_dir dir, double t,
			mob_model_kind model, mob_exact_cache *cache,
			mob_result *rm, mob_result *qm)
{
	fdt_ctx ctx = { p, dir };
	double t_a = short_time_anchor(p);

	if (mob_model_is_exact(model))
		return exact_membrane_msd(p, dir, t, cache, rm, qm);

	if (ballistic_applies(p, model) && t < t_a &&
	    ballistic_membrane(&ctx, t, t_a, rm, qm) == GSL_SUCCESS)
		return GSL_SUCCESS;
	return mob_fdt_msd_rate_e(fdt_membrane, &ctx, t, MOB_FDT_WORK_TOL,
				  membrane_softens(p), rm, qm);
}

/* MSD = bulk + membrane: the bulk inertial term in closed form
 * (bulk_msd), the membrane's correction through the FDT.
 * With finite moduli the membrane softens at high frequency (Delta mu =
 * O(omega^-3), measured), its VACF has no jump at t = 0, and the FDT may
 * use the sum rule that keeps the short-time MSD (~ t^4, under an
 * integrand ~ t^0) free of cancellation; a rigid part (a modulus inf:
 * Delta mu ~ 1/omega, MSD ~ t^2) has a jump and takes the plain route.
 * The exact bulk's MSD is kB T t^2/m_eff at t << tau_m, which the membrane's
 * t^4 term does not reach.  With bulk=paper the bulk MSD is exponentially
 * small at t << tau_f (that form has no mass) and the membrane's negative
 * t^4 term is all that is left: the model's MSD turns negative there (t
 * below ~0.02 tau_f for the rbc set); it is reported as computed, with its
 * error.  Accuracy: MOB_FDT_TOL
 * relative to the MSD, or to the size of its two parts where they cancel. */
static int msd_unsteady(const mob_params *p, mob_dir dir, double t,
			mob_model_kind model, mob_exact_cache *cache,
			mob_msd *out)
{
	mob_result rb, qb, ab, rm, qm, ratio, rate;
	double two_d0t = 2 * mob_D0(p) * t;
	double size;
	int sb, sm;

	sb = bulk_msd(p, model, t, &rb, &qb, &ab);
	if (sb && sb != GSL_ETOL)
		return sb;
	sm = membrane_msd(p, dir, t, model, cache, &rm, &qm);
	if (sm && sm != GSL_ETOL)
		return sm;
	ratio.val = rb.val + rm.val;
	ratio.err = rb.err + rm.err + MOB_EPS * fabs(ratio.val);
	rate.val = qb.val + qm.val;
	rate.err = qb.err + qm.err + MOB_EPS * fabs(rate.val);
	out->delta.val = 1 - ratio.val;
	out->delta.err = ratio.err + MOB_EPS;
	if (rb.val == 0 && rm.val == 0 && qm.val == 0) {
		out->alpha = ab;	/* the bulk alone, underflowed */
	} else {
		out->alpha.val = ratio.val != 0 ? rate.val / ratio.val : 0;
		out->alpha.err = ratio.err < fabs(ratio.val)
			? (rate.err + fabs(out->alpha.val) * ratio.err) /
				  (fabs(ratio.val) - ratio.err) +
				  2 * MOB_EPS * fabs(out->alpha.val)
			: INFINITY;
	}
	out->msd = two_d0t * ratio.val;
	out->msd_bulk = two_d0t * rb.val;
	out->err = two_d0t * ratio.err + D0T_ROUNDING * fabs(out->msd);
	size = fmax(fabs(ratio.val), fabs(rb.val) + fabs(rm.val));
	return ratio.err <= MOB_FDT_TOL * size ? GSL_SUCCESS : GSL_ETOL;
}

static int msd_steady(const mob_params *p, mob_dir dir, double t,
		      mob_bending_kind bending, int order, mob_msd *out)
{
	double two_d0t = 2 * mob_D0(p) * t, one_minus;
	mob_result delta, tdp;
	int status = mob_model_delta_order(p, dir, t, bending, order, &delta,
					   &tdp);

	if (status)
		return status;
	one_minus = 1 - delta.val;
	out->delta = delta;
	out->alpha.val = 1 - tdp.val / one_minus;
	out->alpha.err = (tdp.err + fabs(1 - out->alpha.val) * delta.err) /
				 fabs(one_minus) +
			 2 * MOB_EPS;
	out->msd = two_d0t * one_minus;
	out->msd_bulk = two_d0t;
	out->err = two_d0t * (delta.err + MOB_EPS) + D0T_ROUNDING * fabs(out->msd);
	return GSL_SUCCESS;
}

/* A membrane with no time scale (a hard wall, or none): Delta mu is the
 * same at every frequency, so MSD/(2 D0 t) is the constant Re mu/mu0
 * and alpha is 1. */
static int exact_ratio_constant(const mob_params *p, mob_dir dir,
				mob_exact_cache *cache, mob_result *ratio,
				mob_result *alpha)
{
	mob_exact_kernels k;
	mob_exact_ctx own;
	const mob_exact_ctx *c;
	mob_cresult d;
	int status = mob_exact_cache_get(cache, dir, p->z0 / p->R, &own, &c);

	if (status)
		return status;
	/* at any omega > 0: at 0 a purely viscous membrane's groups would
	 * read as hard (its Delta mu is a constant, viscous.h) */
	mob_exact_kernels_at(p, 1, &k);
	status = mob_exact_delta_e(c, &k, &d);
	if (c == &own)
		mob_exact_ctx_free(&own);
	ratio->val = 1 + creal(d.val);
	ratio->err = d.err_re + MOB_EPS;
	*alpha = (mob_result){ 1, 0 };
	return status;
}

/* order=exact: MSD/(2 D0 t) and alpha through the FDT of the tabulated
 * exact Re Delta mu(omega) (exact_table.c); err the FDT's, which carries
 * the table's interpolation and solver error (its callback reports it). */
static int exact_ratio(const mob_params *p, mob_dir dir, double t,
		       mob_exact_cache *cache, mob_result *ratio,
		       mob_result *alpha)
{
	mob_exact_table own;
	const mob_exact_table *table;
	int status;

	status = mob_exact_cache_table(cache, p, dir, &own, &table);
	if (status == GSL_EDOM && p->z0 / p->R >= MOB_EXACT_H_MIN)
		return exact_ratio_constant(p, dir, cache, ratio, alpha);
	if (status)
		return status;
	status = mob_exact_table_msd_e(table, t, EXACT_FDT_TOL, EXACT_ALPHA_TOL,
				       ratio, alpha);
	if (table == &own)
		mob_exact_table_free(&own);
	return status;
}

static int msd_exact(const mob_params *p, mob_dir dir, double t,
		     mob_exact_cache *cache, mob_msd *out)
{
	double two_d0t = 2 * mob_D0(p) * t;
	mob_result ratio, alpha;
	int status = exact_ratio(p, dir, t, cache, &ratio, &alpha);

	if (status)
		return status;
	out->delta.val = 1 - ratio.val;
	out->delta.err = ratio.err + MOB_EPS;
	out->alpha = alpha;
	out->msd = two_d0t * ratio.val;
	out->msd_bulk = two_d0t;
	out->err = two_d0t * ratio.err + D0T_ROUNDING * fabs(out->msd);
	return GSL_SUCCESS;
}

/* Builds into cache the table of part (NULL: the whole membrane) that
 * order=exact's time domain of model reads. */
static int prepare_table(const mob_params *p, mob_dir dir, const char *part,
			 mob_model_kind model, mob_exact_cache *cache)
{
	const mob_exact_inertia_table *ti;
	const mob_exact_table *ts;
	mob_exact_inertia_table own_i;
	mob_exact_table own_s;
	int status;

	if (!cache || !mob_model_is_exact(model))
		return GSL_EINVAL;
	if (!mob_model_has_inertia(model)) {
		status = mob_exact_cache_part_table(cache, p, dir, part, &own_s,
						    &ts);
		if (!status && ts == &own_s)	/* the cache was full */
			mob_exact_table_free(&own_s);
		return status;
	}
	status = mob_exact_cache_inertia_part_table(cache, p, dir, part,
						    &own_i, &ti);
	if (!status && ti == &own_i)
		mob_exact_inertia_table_free(&own_i);
	return status;
}


int mob_model_exact_prepare(const mob_params *p, mob_dir dir,
			    mob_model_kind model, mob_exact_cache *cache)
{
	return prepare_table(p, dir, NULL, model, cache);
}

int mob_model_exact_prepare_wall(const mob_params *p, mob_dir dir,
				 mob_model_kind model, mob_exact_cache *cache)
{
	mob_params w = mob_params_hard_wall(p);

	return prepare_table(&w, dir, NULL, model, cache);
}

int mob_model_exact_prepare_parts(const mob_params *p, mob_dir dir,
				  mob_model_kind model, mob_exact_cache *cache)
{
	int n, status = GSL_SUCCESS;
	const mob_part *parts = mob_parts(dir, &n);

	for (int i = 0; i < n && !status; i++)
		status = prepare_table(p, dir, parts[i].name, model, cache);
	return status;
}

/* The MSD is at most ~2 D0 t (1 - Delta <= 1; inertia only delays it). */
double mob_model_longest_t(const mob_params *p)
{
	return DBL_MAX / (4 * mob_D0(p));
}

int mob_model_msd(const mob_params *p, mob_dir dir, double t,
		  mob_bending_kind bending, mob_model_kind model, mob_msd *out)
{
	return mob_model_msd_cached(p, dir, t, bending, model, NULL, out);
}

double mob_model_exact_wall_msd(const mob_params *p, mob_dir dir, double t,
				mob_model_kind model, mob_exact_cache *cache)
{
	mob_params w = mob_params_hard_wall(p);
	mob_msd m;

	if (!mob_model_is_exact(model) || !mob_model_has_inertia(model))
		return NAN;
	return msd_unsteady(&w, dir, t, model, cache, &m) ? NAN : m.msd;
}

int mob_model_msd_cached(const mob_params *p, mob_dir dir, double t,
			 mob_bending_kind bending, mob_model_kind model,
			 mob_exact_cache *cache, mob_msd *out)
{
	int status;

	if (!(t > 0) || isinf(t))
		return GSL_EDOM;
	if (t > mob_model_longest_t(p))
		return GSL_EOVRFLW;
	if (mob_model_has_inertia(model) && mob_model_order(model) > 1 &&
	    (!mob_model_is_exact(model) || mob_model_paper_bulk(model)))
		return GSL_EDOM;	/* order.h has no unsteady terms */
	if (mob_model_is_exact(model) && bending != MOB_BEND_EXACT)
		status = GSL_EDOM;	/* bending=fit has no exact twin */
	else if (mob_model_is_exact(model) && !mob_model_has_inertia(model))
		status = msd_exact(p, dir, t, cache, out);
	else
		status = mob_model_has_inertia(model)
				 ? msd_unsteady(p, dir, t, model, cache, out)
				 : msd_steady(p, dir, t, bending,
					      mob_model_order(model), out);
	out->msd_wall = mob_model_is_exact(model) && mob_model_has_inertia(model)
		? NAN	/* the wall's own table, read where it is shown */
		: 2 * mob_D0(p) * t * mob_model_wall_mobility(p, dir, model);
	out->err = subnormal_floor(out->msd, out->err);
	return status;
}

/* The time scale used for the paper's scaled VACF: T_s, or T_b when the
 * membrane has no finite nonzero shear time. */
static double vacf_scale(const mob_params *p)
{
	double T_s = mob_T_s(p), T_b = mob_T_b(p);

	if (T_s > 0 && isfinite(T_s))
		return T_s;
	return T_b > 0 && isfinite(T_b) ? T_b : 0;
}

int mob_model_vacf(const mob_params *p, mob_dir dir, double t,
		   mob_bending_kind bending, mob_vacf *out)
{
	return mob_model_vacf_order(p, dir, t, bending, 1, out);
}

int mob_model_vacf_order(const mob_params *p, mob_dir dir, double t,
			 mob_bending_kind bending, int order, mob_vacf *out)
{
	double D0 = mob_D0(p), scale = vacf_scale(p), sum = 0, err = 0;
	mob_groups g;
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	if (!(t > 0) || isinf(t))
		return GSL_EDOM;
	mob_groups_at(p, 0, 0, &g);
	out->nparts = n;
	for (int i = 0; i < n; i++) {
		mob_result part;
		int status = parts[i].vacf(&g, t, bending, &part);

		if (!status && order > 1) {
			mob_result extra;

			status = mob_order_vacf_e(dir, parts[i].name, &g, t,
						  order, &extra);
			part.val += extra.val;
			part.err += extra.err + MOB_EPS * fabs(part.val);
		}
		if (status)
			return status;
		sum += part.val;
		err += part.err;
		out->scaled_part[i] = -g.ratio * part.val * scale;
	}
	out->phi.val = D0 * g.ratio * sum;
	out->phi.err = subnormal_floor(out->phi.val,
				       D0 * g.ratio * err +
				       (n * MOB_EPS + D0T_ROUNDING) *
				       fabs(out->phi.val));
	out->scaled = -out->phi.val * scale / D0;
	return GSL_SUCCESS;
}

/* order=exact, steady: phi/D0 through the FDT of the tabulated exact Re
 * Delta mu's slope (exact_table.c) of the whole membrane (part NULL) or
 * one part alone; a set without time scales (the wall preset) has a
 * constant mu, whose VACF at t > 0 is 0 (all of it in the delta at 0). */
static int exact_steady_vacf(const mob_params *p, mob_dir dir,
			     const char *part, double t,
			     mob_exact_cache *cache, mob_result *phi)
{
	mob_exact_table own;
	const mob_exact_table *table;
	int status = mob_exact_cache_part_table(cache, p, dir, part, &own,
						&table);

	*phi = (mob_result){ 0, 0 };
	if (status == GSL_EDOM && p->z0 / p->R >= MOB_EXACT_H_MIN)
		return GSL_SUCCESS;
	if (status)
		return status;
	status = mob_exact_table_vacf_e(table, t, EXACT_FDT_TOL, phi);
	if (table == &own)
		mob_exact_table_free(&own);
	return status;
}

/* With fluid inertia: the membrane's phi/D0 alone, the FDT of the slope
 * of the exact Re Delta mu_u (exact_unsteady.h's table) of the whole
 * membrane (part NULL) or one part alone. */
static int exact_inertia_membrane_vacf(const mob_params *p, mob_dir dir,
				       const char *part, double t,
				       mob_exact_cache *cache,
				       mob_result *phi)
{
	mob_exact_inertia_table own;
	const mob_exact_inertia_table *table;
	int status = mob_exact_cache_inertia_part_table(cache, p, dir, part,
							&own, &table);

	if (status)
		return status;
	status = mob_exact_inertia_vacf_e(table, t, EXACT_FDT_TOL, phi);
	if (table == &own)
		mob_exact_inertia_table_free(&own);
	return status;
}

/* With fluid inertia: the bulk's phi/D0 in closed form plus the whole
 * membrane's. */
static int exact_inertia_vacf(const mob_params *p, mob_dir dir, double t,
			      mob_exact_cache *cache, mob_result *phi)
{
	mob_result b, m;
	int status = mob_model_bulk_vacf(p, MOB_UNSTEADY, t, &b);

	if (status)
		return status;
	status = exact_inertia_membrane_vacf(p, dir, NULL, t, cache, &m);
	if (status && status != GSL_ETOL)
		return status;
	phi->val = b.val + m.val;
	phi->err = b.err + m.err + MOB_EPS * fabs(phi->val);
	return status;
}

/* The parts' scaled columns at order=exact: each part's own exact VACF
 * (that part's kernels alone, as mobility's part columns), a table each:
 * steady ~50-150 ms at 1.53R; with fluid inertia the membrane part's
 * alone (as first order's unsteady parts: the bulk is in no part), its
 * steady table plus its own inertial difference, ~1-2 s of CPU each.
 * Without with_parts none is built (nparts 0). */
static int exact_vacf_parts(const mob_params *p, mob_dir dir, double t,
			    mob_model_kind model, mob_exact_cache *cache,
			    double scale, int with_parts, mob_vacf *out)
{
	int n, status = GSL_SUCCESS;
	const mob_part *parts = mob_parts(dir, &n);

	out->nparts = with_parts ? n : 0;
	for (int i = 0; i < out->nparts; i++) {
		mob_result phi;

		status = mob_model_has_inertia(model)
			? exact_inertia_membrane_vacf(p, dir, parts[i].name, t,
						      cache, &phi)
			: exact_steady_vacf(p, dir, parts[i].name, t, cache,
					    &phi);
		if (status && status != GSL_ETOL)
			return status;
		out->scaled_part[i] = -phi.val * scale;
	}
	return GSL_SUCCESS;
}

/* order=exact: phi = D0 times the exact VACF per D0, err the FDT's with
 * the table's (GSL_ETOL leaves the value and its honest err), and the
 * parts' columns (exact_vacf_parts). */
static int vacf_exact(const mob_params *p, mob_dir dir, double t,
		      mob_model_kind model, mob_exact_cache *cache,
		      int with_parts, mob_vacf *out)
{
	double D0 = mob_D0(p), scale = vacf_scale(p);
	mob_result phi;
	int status;

	status = mob_model_has_inertia(model)
			 ? exact_inertia_vacf(p, dir, t, cache, &phi)
			 : exact_steady_vacf(p, dir, NULL, t, cache, &phi);
	if (status && status != GSL_ETOL)
		return status;
	status = exact_vacf_parts(p, dir, t, model, cache, scale, with_parts,
				  out);
	if (status)
		return status;
	out->phi.val = D0 * phi.val;
	out->phi.err = subnormal_floor(out->phi.val,
				       D0 * phi.err + D0T_ROUNDING *
						      fabs(out->phi.val));
	out->scaled = -phi.val * scale;
	return GSL_SUCCESS;
}

int mob_model_vacf_cached(const mob_params *p, mob_dir dir, double t,
			  mob_bending_kind bending, mob_model_kind model,
			  mob_exact_cache *cache, mob_vacf *out)
{
	return mob_model_vacf_cached_with(p, dir, t, bending, model, cache, 1,
					  out);
}

int mob_model_vacf_cached_with(const mob_params *p, mob_dir dir, double t,
			       mob_bending_kind bending, mob_model_kind model,
			       mob_exact_cache *cache, int with_parts,
			       mob_vacf *out)
{
	if (!mob_model_is_exact(model))
		return mob_model_vacf_of(p, dir, t, bending, model, out);
	if (!(t > 0) || isinf(t) || mob_model_paper_bulk(model) ||
	    bending != MOB_BEND_EXACT)
		return GSL_EDOM;
	return vacf_exact(p, dir, t, model, cache, with_parts, out);
}

int mob_model_vacf_of(const mob_params *p, mob_dir dir, double t,
		      mob_bending_kind bending, mob_model_kind model,
		      mob_vacf *out)
{
	if (mob_model_is_exact(model))
		return mob_model_vacf_cached(p, dir, t, bending, model, NULL,
					     out);
	if (!mob_model_has_inertia(model))
		return mob_model_vacf_order(p, dir, t, bending,
					    mob_model_order(model), out);
	if (mob_model_order(model) > 1)
		return GSL_EDOM; /* the terms beyond first order are steady */
	return mob_model_vacf_unsteady(p, dir, t, model, vacf_scale(p), out);
}

/* S(omega) = 2 kB T Re g/|K + i omega g|^2 with g = 1/mu: the position
 * response of the trapped bead is x = F/(K + i omega g) in this paper's
 * e^{i omega t} convention.  The paper prints (omega Im g + K)^2, the form
 * for the opposite convention (Franosch et al.); with this paper's mobility
 * (Im Delta mu > 0) that form breaks equipartition, int S domega/(2 pi) =
 * kB T/K, by 14 % (par) and 29 % (perp), while this one keeps it
 * (tests/test_model.c).  Multiplied by mu0^2 |m|^2 it is
 * S = c u/D, c = 2 kB T mu0, D = (k u)^2 + (omega + k v)^2, k = K mu0,
 * u + i v = m: no reciprocal of m, so a tiny m (fluid inertia at high
 * frequency) keeps its relative accuracy. */
struct psd_terms {
	double c, k, u, v, w;
};

static struct psd_terms psd_terms(const mob_params *p, double omega,
				  double K, double complex m)
{
	struct psd_terms t;
	double mu0 = mob_mu0(p);

	t.c = 2 * MOB_KB * p->T * mu0;
	t.k = K * mu0;
	t.u = creal(m);
	t.v = cimag(m);
	t.w = omega;
	return t;
}

/* S = c u/D in scaled form: D = s^2 q with s = max(|k u|, |omega + k v|)
 * and q = (k u/s)^2 + ((omega + k v)/s)^2 in [1, 2], and c/D as a
 * mantissa times 2^e (frexp), so that no intermediate overflows or
 * underflows (K = 0 at f ~ 1e-300 Hz: D underflows; f ~ 1e200 Hz: c/D
 * does) and only the final ldexp can round into the subnormals.
 * a = k u/s, b = (omega + k v)/s, g = (omega + k |v|)/s for the error. */
struct psd_scaled {
	double cd_m;	/* c/D = cd_m 2^cd_e */
	int cd_e;
	double a, b, g, q;
};

static int psd_scale(const struct psd_terms *t, struct psd_scaled *z)
{
	double ku = t->k * t->u, kv = t->w + t->k * t->v;
	double s = fmax(fabs(ku), fabs(kv)), ms;
	int ec, es;

	if (!(s > 0))
		return 0;	/* omega = 0 and K m = 0: no spectrum */
	z->a = ku / s;
	z->b = kv / s;
	z->g = (t->w + t->k * fabs(t->v)) / s;
	z->q = z->a * z->a + z->b * z->b;
	ms = frexp(s, &es);
	z->cd_m = frexp(t->c, &ec) / (ms * ms * z->q);
	z->cd_e = ec - 2 * es;
	return 1;
}

/* x 2^e; a result below DBL_MIN (0 included) has lost its relative
 * accuracy: *floor is then the subnormal spacing, which bounds the
 * rounding of the ldexp (half of it) and of a bound that underflowed. */
static double scaled_value(double m, int e, double *floor)
{
	double x = ldexp(m, e);

	*floor = fabs(x) < DBL_MIN ? DBL_TRUE_MIN : 0;
	return x;
}

static double psd_value(const struct psd_terms *t, double *floor)
{
	struct psd_scaled z;
	double mu;
	int eu;

	if (!psd_scale(t, &z)) {
		*floor = 0;
		return 0;
	}
	mu = frexp(t->u, &eu);	/* c/D times u, u's exponent joined to c/D's */
	return scaled_value(z.cd_m * mu, z.cd_e + eu, floor);
}

double mob_model_psd_of(const mob_params *p, double omega, double K,
			double complex m)
{
	struct psd_terms t = psd_terms(p, omega, K, m);
	double floor;

	return psd_value(&t, &floor);
}

/* |dS/du| err_u + |dS/dv| err_v, with dS/du = (c/D)(1 - 2 k^2 u^2/D) and
 * dS/dv = -2 c u k (omega + k v)/D^2, plus the rounding: ~8 eps in c u
 * and the divisions, and 6 eps [(k u)^2 + (omega + k |v|)^2] in D.  In the
 * scaled terms of psd_scale every factor but c/D is at most ~1, and
 * |u| k/s = |a|: err = (c/D) [|1 - 2a^2/q| err_u + 2|a||b|/q err_v +
 * |u| (8 + 6 (a^2 + g^2)/q) eps], then the subnormal floor. */
double mob_model_psd_err(const mob_params *p, double omega, double K,
			 mob_cresult m, double *err)
{
	struct psd_terms t = psd_terms(p, omega, K, m.val);
	struct psd_scaled z;
	double s, floor, x;

	s = psd_value(&t, &floor);
	if (!psd_scale(&t, &z)) {
		*err = 0;
		return s;
	}
	x = fabs(1 - 2 * z.a * z.a / z.q) * m.err_re +
	    2 * fabs(z.a) * fabs(z.b) / z.q * m.err_im +
	    fabs(t.u) * (8 * MOB_EPS +
			 6 * MOB_EPS * (z.a * z.a + z.g * z.g) / z.q);
	*err = ldexp(z.cd_m * x, z.cd_e) + floor;
	if (!isfinite(*err))
		*err = INFINITY;
	return s;
}

/* With K = 0, S = c Re m/omega^2, and Re m <= 1 (the bulk term's real
 * part is at most 1, the membrane's correction is negative): S stays below
 * DBL_MAX/2 above omega = sqrt(2 c/DBL_MAX).  With K > 0, S <= c/(K^2
 * mu0^2 Re m) has no such edge in omega. */
double mob_model_psd_lowest_omega(const mob_params *p, double K)
{
	if (K > 0)
		return 0;
	return sqrt(2 * MOB_KB * p->T * mob_mu0(p)) * sqrt(2 / DBL_MAX);
}

/* A column that overflowed (K = 0 below mob_model_psd_lowest_omega, or
 * parameters at the ends of their working ranges together). */
static int psd_overflowed(const mob_psd *s)
{
	return !isfinite(s->psd.val) || !isfinite(s->psd_bulk) ||
	       !isfinite(s->psd_wall);
}

int mob_model_psd(const mob_params *p, mob_dir dir, double omega, double K,
		  mob_model_kind model, mob_psd *out)
{
	return mob_model_psd_cached(p, dir, omega, K, model, NULL, out);
}

static int kernels_equal(const mob_exact_kernels *a,
			 const mob_exact_kernels *b)
{
	return a->beta == b->beta && a->beta_t == b->beta_t &&
	       a->beta_b == b->beta_b && a->inv_beta_n == b->inv_beta_n &&
	       a->area == b->area && a->shear == b->shear && a->bend == b->bend;
}

/* The hard wall's mu/mu0 for psd_wall, of the model's order: at
 * order=exact with fluid inertia the unsteady solver's (wall_unsteady.h
 * is first order), the bulk added; a set that is a hard wall (the wall
 * preset) reuses its own solve, mob. */
static int psd_wall_mobility(const mob_params *p, mob_dir dir, double omega,
			     mob_model_kind model, const mob_mobility *mob,
			     mob_cresult *wall)
{
	mob_exact_kernels k, hard;
	mob_groups g;
	mob_cresult d;
	int status;

	if (!mob_model_is_exact(model) || !mob_model_has_inertia(model))
		return mob_wall_unsteady_mobility(p, dir, omega, model, wall);
	mob_groups_at(p, omega, 1, &g);
	mob_exact_kernels_of(&g, &k);
	mob_exact_kernels_hard_wall(&hard);
	if (kernels_equal(&k, &hard)) {
		*wall = mob_model_mobility_ratio_e(mob);
		return GSL_SUCCESS;
	}
	status = mob_model_unsteady_wall_delta(p, dir, omega, model, &d);
	*wall = add_cresult(mob->bulk_ratio, d);
	return status;
}

int mob_model_unsteady_wall_delta(const mob_params *p, mob_dir dir,
				  double omega, mob_model_kind model,
				  mob_cresult *d)
{
	mob_exact_kernels hard;
	mob_groups g;
	int status;

	if (!mob_model_is_exact(model)) {
		status = mob_wall_unsteady_e(dir, mob_sigma(p, omega), d);
		d->val *= mob_ratio(p);
		d->err_re *= mob_ratio(p);
		d->err_im *= mob_ratio(p);
		return status;
	}
	mob_groups_at(p, omega, 1, &g);
	mob_exact_kernels_hard_wall(&hard);
	return exact_sets(p, dir, &g, 1, NULL, 1, &hard, d);
}

int mob_model_psd_cached(const mob_params *p, mob_dir dir, double omega,
			 double K, mob_model_kind model,
			 mob_exact_cache *cache, mob_psd *out)
{
	mob_mobility mob;
	mob_cresult wall;
	int status;

	if (!(omega > 0) || isinf(omega) || !(K >= 0) || isinf(K))
		return GSL_EDOM;
	/* order=exact: the whole correction alone (psd has no part columns) */
	status = mobility_with(p, dir, omega, model, MOB_UNSTEADY_TOL, 0, cache,
			       &mob);
	if (status)
		return status;
	out->psd.val = mob_model_psd_err(p, omega, K,
					 mob_model_mobility_ratio_e(&mob),
					 &out->psd.err);
	out->psd_bulk = mob_model_psd_of(p, omega, K, mob.bulk_ratio.val);
	status = psd_wall_mobility(p, dir, omega, model, &mob, &wall);
	if (status)
		return status;
	out->psd_wall = mob_model_psd_of(p, omega, K, wall.val);
	return psd_overflowed(out) ? GSL_EOVRFLW : GSL_SUCCESS;
}

double mob_model_wall_mobility(const mob_params *p, mob_dir dir,
			       mob_model_kind model)
{
	if (mob_model_is_exact(model)) {	/* Brenner, O'Neill */
		mob_result w;

		return mob_wall_exact_mobility_e(dir, p->z0 / p->R, &w) ? NAN
									: w.val;
	}
	return mob_order_wall_mobility(dir, mob_ratio(p),
				       mob_model_order(model));
}
