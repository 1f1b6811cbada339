/* verify.c - the fast path against the Arb references, value by value. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "fdt_panels.h"
#include "refrows.h"
#include "table.h"
#include "verify.h"
#include "exact_unsteady.h"
#include "model.h"

double mob_verify_relerr(double got, double want)
{
	double d = fabs(got - want);

	return want != 0 ? d / fabs(want) : d;
}

#define REF_ROUNDING (0.5 * MOB_EPS * (1 + 1e-6))

/* How a request's table is checked: the fast row's columns, their
 * kinds (refrows.h) as the first reference row gives them, and the
 * layout of verify's own table. */
typedef struct verify_plan {
	mob_row_fn row;
	mob_ref_row_fn ref_row;
	int nq;                       /* the quantity's columns */
	const char *qnames[MOB_MAX_COLUMNS], *qunits[MOB_MAX_COLUMNS];
	double kind[MOB_MAX_COLUMNS]; /* est of the first row */
	int errcol;                   /* the row's err column, or -1 */
	int ycol;                     /* the reference value printed, or -1 */
	int ncol;                     /* verify's columns */
	const char *names[MOB_TABLE_MAX_COLUMNS];
	const char *units[MOB_TABLE_MAX_COLUMNS];
	char obs[MOB_MAX_COLUMNS][40], est[MOB_MAX_COLUMNS][40];
} verify_plan;

static int is_compared(double kind)
{
	return kind != MOB_REF_EXACT && kind != MOB_REF_SKIP;
}

/* verify's table: the exact columns (inputs) and the reference value of
 * the column a plot draws, then obs.NAME and est.NAME (relative errors)
 * for every other column. */
static int plan_layout(verify_plan *v, const mob_quantity_desc *qd)
{
	int pairs = 0;

	for (int c = 0; c < v->nq; c++)
		pairs += is_compared(v->kind[c]);
	if (v->nq + pairs > MOB_TABLE_MAX_COLUMNS)
		return -1;	/* at most every column, one more per pair */
	v->ncol = 0;
	v->ycol = -1;
	for (int c = 0; c < v->nq; c++)
		if (v->kind[c] == MOB_REF_EXACT) {
			v->units[v->ncol] = v->qunits[c];
			v->names[v->ncol++] = v->qnames[c];
		}
	for (int c = 0; c < v->nq; c++)
		if (qd->ycol && !strcmp(v->qnames[c], qd->ycol) &&
		    is_compared(v->kind[c])) {
			v->ycol = c;
			v->units[v->ncol] = v->qunits[c];
			v->names[v->ncol++] = v->qnames[c];
		}
	for (int c = 0; c < v->nq; c++) {
		if (!is_compared(v->kind[c]))
			continue;
		snprintf(v->obs[c], sizeof v->obs[c], "obs.%s", v->qnames[c]);
		snprintf(v->est[c], sizeof v->est[c], "est.%s", v->qnames[c]);
		v->units[v->ncol] = "1";
		v->names[v->ncol++] = v->obs[c];
		v->units[v->ncol] = "1";
		v->names[v->ncol++] = v->est[c];
	}
	return 0;
}

/* Records one comparison in the summary; writes obs and est to out
 * (NULL: an exact column, which must be equal). */
static void compare(mob_verify_summary *sum, double got, double want,
		    double err, double *out)
{
	double scale = want != 0 ? fabs(want) : 1;
	double obs = fabs(got - want) / scale, est = err / scale;

	sum->values++;
	if (!out) {
		if (!(got == want)) {
			sum->above++;
			sum->max_obs = fmax(sum->max_obs, obs);
		}
		return;
	}
	out[0] = obs;
	out[1] = est;
	/* the reference is the Arb ball's midpoint rounded to double: its
	 * own error is at most half an ulp (MOB_EPS/2 relative), allowed with
	 * a margin for the rounding of obs; a NaN on either side is above */
	if (!(obs <= est + REF_ROUNDING))
		sum->above++;
	sum->max_obs = fmax(sum->max_obs, obs);
	sum->max_est = fmax(sum->max_est, est);
}

/* One row of verify's table from the fast row and the reference row. */
static void verify_row(verify_plan *v, const double *got, const double *ref,
		       const double *est, double *out,
		       mob_verify_summary *sum)
{
	int k = 0;

	for (int c = 0; c < v->nq; c++)
		if (v->kind[c] == MOB_REF_EXACT) {
			out[k++] = ref[c];
			compare(sum, got[c], ref[c], 0, NULL);
		}
	if (v->ycol >= 0)
		out[k++] = ref[v->ycol];
	for (int c = 0; c < v->nq; c++) {
		double err;

		if (!is_compared(v->kind[c]))
			continue;
		err = v->kind[c] == MOB_REF_ERRCOL
			      ? (v->errcol >= 0 ? got[v->errcol] : 0)
			      : est[c];
		compare(sum, got[c], ref[c], err, out + k);
		k += 2;
	}
}

static int plan_init(verify_plan *v, const mob_request *rq, mob_row_fn row,
		     mob_ref_row_fn ref_row)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);

	v->row = row;
	v->ref_row = ref_row;
	v->nq = 0;
	v->errcol = -1;
	for (const mob_column *c = qd->cols; c->name; c++) {
		if (!strcmp(c->name, "err"))
			v->errcol = v->nq;
		v->qunits[v->nq] = c->unit;
		v->qnames[v->nq++] = c->name;
	}
	return v->nq;
}

static int row_failed(mob_verify_summary *sum, int status, double x,
		      const char *what)
{
	sum->status = status;
	snprintf(sum->message, sizeof sum->message, "%sat %g: %s", what, x,
		 gsl_strerror(status));
	return -1;
}

int mob_verify_run_with(const mob_params *p, const mob_request *rq,
			mob_row_fn row, mob_ref_row_fn ref_row, FILE *out,
			mob_table_fmt fmt, int precision, int first_table,
			volatile sig_atomic_t *cancel, mob_verify_summary *sum)
{
	verify_plan v;
	double got[MOB_MAX_COLUMNS], ref[MOB_MAX_COLUMNS];
	double est[MOB_MAX_COLUMNS], line[MOB_TABLE_MAX_COLUMNS];
	mob_table t;

	memset(sum, 0, sizeof *sum);
	plan_init(&v, rq, row, ref_row);
	for (long i = 0; i < rq->range.n; i++) {
		double x = mob_range_at(&rq->range, i);
		int status;

		if (cancel && *cancel) {
			snprintf(sum->message, sizeof sum->message, "interrupted");
			return -1;
		}
		status = row(p, rq, x, got);
		if (status)
			return row_failed(sum, status, x, "");
		status = ref_row(p, rq, x, ref, est);
		if (status)
			return row_failed(sum, status, x, "the reference ");
		if (i == 0) {
			memcpy(v.kind, est, sizeof est);
			if (plan_layout(&v, mob_quantity_of(rq->q))) {
				snprintf(sum->message, sizeof sum->message,
					 "too many columns for one table");
				return -1;
			}
			mob_table_begin(&t, out, fmt, precision, v.names,
					v.units, v.ncol, first_table);
		}
		verify_row(&v, got, ref, est, line, sum);
		if (mob_table_row(&t, line, v.ncol)) {
			snprintf(sum->message, sizeof sum->message,
				 "cannot write the table");
			return -1;
		}
	}
	fprintf(out, "# verify: %ld values, largest observed relative error %.3g, largest estimate %.3g, %s\n",
		sum->values, sum->max_obs, sum->max_est,
		sum->above ? "SOME ABOVE THEIR ESTIMATE" : "all within their estimates");
	if (sum->above)
		fprintf(out, "# verify: %ld values exceed their estimate\n",
			sum->above);
	return 0;
}

/* What the second FDT route integrates: the request's mobility mu/mu0 as
 * the fast path computes it (verify mobility model=unsteady checks that
 * against Arb), in total or its bulk alone; at order=exact (exact holds a
 * reference table, exact_unsteady.h) the bulk plus the steady solver's
 * reference route (ref_ctx, at every frequency) plus the reference
 * table's inertial difference, and the table's tail beyond sigma = 10. */
typedef struct fdt_ref_ctx {
	const mob_params *p;
	mob_dir dir;
	mob_model_kind model;
	int bulk;		/* 0 the total, 1 the bulk, 2 the membrane alone */
	const mob_exact_inertia_table *exact;
	const mob_exact_ctx *ref_ctx;
} fdt_ref_ctx;

/* The membrane's Re Delta mu/mu0 of the exact route (fdt_ref_ctx). */
static int exact_membrane(const fdt_ref_ctx *c, double omega, double *re,
			  double *err)
{
	mob_exact_kernels k;
	mob_cresult s;
	double e;
	int status;

	if (omega > c->exact->omega_hi) {
		*re = mob_exact_inertia_re(c->exact, omega, err);
		return GSL_SUCCESS;
	}
	mob_exact_kernels_at(c->p, omega, &k);
	status = mob_exact_delta_e(c->ref_ctx, &k, &s);
	*re = creal(s.val) + mob_exact_inertia_difference(c->exact, omega, &e);
	*err = s.err_re + e;
	return status;
}

static int ref_mobility(double omega, void *vctx, double complex *m,
			double *err)
{
	const fdt_ref_ctx *c = vctx;
	mob_mobility mob;
	mob_cresult b = mob_model_bulk_ratio(c->p, omega, c->model);
	double re, e;
	int status;

	if (c->bulk == 1) {
		*m = b.val;
		*err = b.err_re;
		return GSL_SUCCESS;
	}
	if (c->bulk == 2)	/* the membrane alone */
		b = (mob_cresult){ 0, 0, 0 };
	if (c->exact) {
		status = exact_membrane(c, omega, &re, &e);
		*m = creal(b.val) + re;
		*err = b.err_re + e;
		return status;
	}
	status = mob_model_mobility(c->p, c->dir, omega, c->model, &mob);
	if (status)
		return status;
	if (c->bulk == 2) {
		*m = creal(mob.total.val);
		*err = mob.total.err_re;
		return GSL_SUCCESS;
	}
	*m = mob_model_mobility_ratio(&mob, err);
	return GSL_SUCCESS;
}

/* The reference row of `verify msd model=unsteady` (layout of the msd
 * row): the FDT integrals by fdt_panels.h's fixed panels and asymptotic
 * tail instead of fdt.c's adaptive ones, of the total for msd, delta and
 * alpha, of the bulk for msd_bulk (the fast path's closed form, bulk.h,
 * good to 1e-11).  At order=exact the total is fdt_ref_ctx's exact
 * route: the reference table (other nodes, degree L + 8) from rq's cache
 * and the steady reference route at every frequency.  Each bound is the
 * fast row's err plus the second route's own, so that a value within it
 * agrees with both; msd_wall (the wall's FDT, wall_unsteady.h) and err
 * are not compared. */
/* At order=exact: the reference table from rq's cache (built into *own
 * when the cache has no room) and the steady reference route, into c. */
static int exact_route_init(fdt_ref_ctx *c, const mob_params *p,
			    const mob_request *rq, mob_exact_inertia_table *own,
			    mob_exact_ctx *ctx)
{
	int status = mob_exact_cache_inertia_reference_table(rq->exact, p,
							      rq->dir, own,
							      &c->exact);

	if (!status)
		status = mob_exact_ctx_init_reference(ctx, rq->dir,
						      p->z0 / p->R);
	c->ref_ctx = status ? NULL : ctx;
	return status;
}

static void exact_route_free(fdt_ref_ctx *c, mob_exact_inertia_table *own,
			     mob_exact_ctx *ctx)
{
	if (c->ref_ctx)
		mob_exact_ctx_free(ctx);
	if (c->exact == own)
		mob_exact_inertia_table_free(own);
}

static int ref_row_msd_unsteady(const mob_params *p, const mob_request *rq,
				double t, double *ref, double *est)
{
	fdt_ref_ctx c = { p, rq->dir, rq->model, 0, NULL, NULL };
	double scale = 2 * mob_D0(p) * t;
	mob_result ratio, alpha, bulk;
	mob_exact_inertia_table own;
	mob_exact_ctx ctx;
	mob_msd m;
	int status = mob_model_msd_cached(p, rq->dir, t, rq->bending,
					  rq->model, rq->exact, &m), exact;

	exact = mob_model_is_exact(rq->model);
	if (!status && exact)
		status = exact_route_init(&c, p, rq, &own, &ctx);
	if (!status)
		status = mob_fdt_panels_e(ref_mobility, &c, t, &ratio, &alpha);
	if (exact)
		exact_route_free(&c, &own, &ctx);
	c.bulk = 1;
	if (!status)
		status = mob_fdt_panels_e(ref_mobility, &c, t, &bulk, NULL);
	if (status)
		return status;
	ref[0] = t;
	est[0] = MOB_REF_EXACT;
	ref[1] = scale * ratio.val;
	est[1] = m.err + scale * ratio.err;
	ref[2] = 1 - ratio.val;
	est[2] = m.delta.err + ratio.err;
	ref[3] = alpha.val;
	est[3] = m.alpha.err + alpha.err;
	ref[4] = scale * bulk.val;
	est[4] = scale * bulk.err + 1e-11 * fabs(ref[4]);
	ref[5] = m.msd_wall;
	est[5] = MOB_REF_SKIP;
	ref[6] = 0;
	est[6] = MOB_REF_SKIP;
	return GSL_SUCCESS;
}

/* The reference row of `verify vacf model=unsteady`: the bulk's VACF in
 * closed form (bulk.h, as the fast path: shared) plus the membrane's by
 * fdt_panels.h's cosine transform of Re Delta mu (the fast path takes
 * the sine transform of its slope, adaptively), its limit at high
 * frequency 0 (with fluid inertia every part's Delta mu vanishes there);
 * at order=exact Re Delta mu is fdt_ref_ctx's exact route.  vacf is
 * compared (bound: the fast err plus the reference's own); scaled, the
 * parts and err are not. */
static int ref_row_vacf_unsteady(const mob_params *p, const mob_request *rq,
				 double t, double *ref, double *est)
{
	fdt_ref_ctx c = { p, rq->dir, rq->model, 2, NULL, NULL };
	const mob_quantity_desc *qd = mob_quantity_of(MOB_Q_VACF);
	mob_exact_inertia_table own;
	mob_exact_ctx ctx;
	mob_result phi, b;
	mob_vacf fast;
	double D0 = mob_D0(p);
	int exact = mob_model_is_exact(rq->model);
	int status = mob_model_vacf_cached_with(p, rq->dir, t, rq->bending,
						rq->model, rq->exact,
						!rq->no_parts, &fast);

	if (!status)
		status = mob_model_bulk_vacf(p, rq->model, t, &b);
	if (!status && exact)
		status = exact_route_init(&c, p, rq, &own, &ctx);
	if (!status)
		status = mob_fdt_panels_vacf_e(ref_mobility, &c, t, 0, &phi);
	if (exact)
		exact_route_free(&c, &own, &ctx);
	if (status)
		return status;
	for (int k = 0; qd->cols[k].name; k++) {
		ref[k] = NAN;
		est[k] = MOB_REF_SKIP;
		if (!strcmp(qd->cols[k].name, "t")) {
			ref[k] = t;
			est[k] = MOB_REF_EXACT;
		} else if (!strcmp(qd->cols[k].name, "vacf")) {
			ref[k] = D0 * (b.val + phi.val);
			est[k] = fast.phi.err + D0 * (b.err + phi.err) +
				 2 * MOB_EPS * fabs(ref[k]);
		}
	}
	return GSL_SUCCESS;
}

static int is_time_domain(mob_quantity q)
{
	return q == MOB_Q_MSD || q == MOB_Q_VACF;
}

/* Whether the request's order has a reference: first order everywhere;
 * orders 3 and 5 for mobility and psd (their time domain is checked by
 * tests/test_order.c); order=exact also for the steady msd and vacf. */
static int order_has_reference(const mob_request *rq)
{
	return mob_model_order(rq->model) <= 1 || rq->q == MOB_Q_MOBILITY ||
	       rq->q == MOB_Q_PSD ||
	       (mob_model_is_exact(rq->model) && is_time_domain(rq->q));
}

long mob_verify_default_points(const mob_request *rq)
{
	return mob_model_is_exact(rq->model) && is_time_domain(rq->q) ? 3 : 21;
}

/* verify msd|vacf model=unsteady; at order=exact with one cache for the
 * run, so that the fast table and the reference table are built once. */
static int verify_time_domain_unsteady(const mob_params *p,
				       const mob_request *rq, FILE *out,
				       mob_table_fmt fmt, int precision,
				       int first_table,
				       volatile sig_atomic_t *cancel,
				       mob_verify_summary *sum)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);
	mob_ref_row_fn ref_row = rq->q == MOB_Q_MSD ? ref_row_msd_unsteady
						    : ref_row_vacf_unsteady;
	mob_request r = *rq;
	int status;

	if (!mob_model_is_exact(rq->model) || rq->exact)
		return mob_verify_run_with(p, rq, qd->row, ref_row, out, fmt,
					   precision, first_table, cancel, sum);
	r.no_parts = 1;	/* not compared: no part's table (~0.5 s each) */
	r.no_wall = 1;	/* nor the wall's */
	if (mob_exact_cache_new(&r.exact)) {
		sum->status = GSL_ENOMEM;
		snprintf(sum->message, sizeof sum->message, "out of memory");
		return -1;
	}
	status = mob_verify_run_with(p, &r, qd->row, ref_row, out, fmt,
				     precision, first_table, cancel, sum);
	mob_exact_cache_free(r.exact);
	return status;
}

int mob_verify_run(const mob_params *p, const mob_request *rq, FILE *out,
		   mob_table_fmt fmt, int precision, int first_table,
		   volatile sig_atomic_t *cancel, mob_verify_summary *sum)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);

	memset(sum, 0, sizeof *sum);
	if (rq->bending == MOB_BEND_FIT ||
	    (mob_model_has_inertia(rq->model) && rq->q != MOB_Q_MOBILITY &&
	     rq->q != MOB_Q_PSD && !is_time_domain(rq->q))) {
		sum->status = GSL_EINVAL;
		snprintf(sum->message, sizeof sum->message,
			 "only the exact steady time domain has a reference, and with model=unsteady the msd and vacf (drop bending=fit, or model=unsteady for other quantities)");
		return -1;
	}
	if (mob_model_has_inertia(rq->model) && is_time_domain(rq->q))
		return verify_time_domain_unsteady(p, rq, out, fmt, precision,
						   first_table, cancel, sum);
	if (!order_has_reference(rq)) {
		sum->status = GSL_EINVAL;
		if (mob_model_is_exact(rq->model))	/* none takes it today */
			snprintf(sum->message, sizeof sum->message,
				 "order=exact has a reference for mobility, psd, msd and vacf only");
		else
			snprintf(sum->message, sizeof sum->message,
				 "order=%s has a reference for mobility and psd only (its time domain is checked by tests/test_order.c; order=exact has one for msd and vacf)",
				 mob_model_order_name(rq->model));
		return -1;
	}
	if (mob_series_check_viscous(p, rq, sum->message,
				     sizeof sum->message)) {
		sum->status = GSL_EINVAL;	/* what has no viscosity */
		return -1;
	}
	if (p->ksexp > 0 && rq->q != MOB_Q_MOBILITY && rq->q != MOB_Q_PSD &&
	    !(rq->q == MOB_Q_MSD && mob_model_is_exact(rq->model))) {
		sum->status = GSL_EINVAL;
		snprintf(sum->message, sizeof sum->message,
			 "a power-law modulus (ksexp > 0) has a reference for mobility and psd only, and msd at order=exact (test_viscous.c checks its first-order FDT)");
		return -1;
	}
	if (!qd->ref_row) {
		sum->status = GSL_EINVAL;
		snprintf(sum->message, sizeof sum->message,
			 "'%s' has no reference", qd->name);
		return -1;
	}
	return mob_verify_run_with(p, rq, qd->row, qd->ref_row, out, fmt,
				   precision, first_table, cancel, sum);
}
