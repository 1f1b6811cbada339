/* series.c - evaluates the rows of a table request, in parallel chunks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "guard.h"
#include "quantity.h"
#include "series.h"
#include "order.h"
#include "exact.h"

double mob_range_at(const mob_range *r, long i)
{
	double u;

	if (r->x)
		return r->x[i];
	if (r->n <= 1)
		return r->lo;
	if (i == r->n - 1)
		return r->hi; /* exactly the end the user typed */
	u = (double)i / (double)(r->n - 1);
	if (r->lin)
		return isfinite(r->hi - r->lo) ? r->lo + u * (r->hi - r->lo)
					       : r->lo * (1 - u) + r->hi * u;
	if (!isfinite(r->hi / r->lo)) /* e.g. 1e-300..1e300 */
		return exp(log(r->lo) + u * (log(r->hi) - log(r->lo)));
	return r->lo * pow(r->hi / r->lo, u);
}

int mob_series_columns(const mob_request *rq, const char **names,
		       const char **units)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);
	int n = 0;

	if (rq->scan) {
		if (units)
			units[n] = mob_dim_unit(rq->scan->dim);
		names[n++] = rq->scan->name;
	}
	for (const mob_column *c = qd->cols; c->name; c++) {
		if (units)
			units[n] = c->unit;
		names[n++] = c->name;
	}
	return n;
}

int mob_series_column(const mob_request *rq, const char *name)
{
	const char *names[MOB_MAX_COLUMNS];
	int n = mob_series_columns(rq, names, NULL);

	for (int i = 0; i < n; i++)
		if (!strcmp(names[i], name))
			return i;
	return -1;
}

/* Tension enters the steady model's exact first-order normal kernel only
 * (tension.h): neither the unsteady kernel, nor the terms of order=3|5,
 * nor the Batchelor fit of bending has it. */
int mob_series_check_tension(const mob_params *p, const mob_request *rq,
			     char *msg, size_t n)
{
	int scanned = rq->scan && mob_param_desc_id(rq->scan) == MOB_P_TENSION;

	const char *none = mob_quantity_of(rq->q)->no_tension;

	if (p->tension == 0 && !scanned)
		return GSL_SUCCESS;
	if (none) {
		snprintf(msg, n, "tension = %g N/m: not derived with tension (%s); use tension=0",
			 p->tension, none);
		return GSL_EDOM;
	}
	if (mob_model_has_inertia(rq->model)) {
		snprintf(msg, n,
			 "tension = %g N/m: model=unsteady has no tension (its normal kernel with fluid inertia is not derived); use model=steady or tension=0",
			 p->tension);
		return GSL_EDOM;
	}
	if (mob_model_order(rq->model) > 1 && !mob_model_is_exact(rq->model)) {
		snprintf(msg, n,
			 "tension = %g N/m: order=%s has no tension (its eps^3 and eps^5 terms are derived for bending alone); use order=1, order=exact or tension=0",
			 p->tension, mob_model_order_name(rq->model));
		return GSL_EDOM;
	}
	if (rq->bending == MOB_BEND_FIT) {
		snprintf(msg, n,
			 "tension = %g N/m: bending=fit is the paper's fit of bending alone; use bending=exact (the default) or tension=0",
			 p->tension);
		return GSL_EDOM;
	}
	return GSL_SUCCESS;
}

/* A power law's VACF is refused at every order: its time domain is the
 * FDT of Re mu, and the VACF's of its slope is not derived. */
static const char power_law_vacf[] =
	"vacf of a power-law modulus is not derived (its time domain is the FDT of the MSD); use msd, td or minalpha";

/* What order=exact's time domain refuses of a power law (NULL: none):
 * the vacf, a >= 1 (a viscosity) and a table wider than the theory
 * takes (exact.h, mob_exact_table_span). */
static const char *exact_power_law_refusal(const mob_params *p,
					   const mob_request *rq, char *why,
					   size_t n)
{
	double lo, hi;

	if (rq->q == MOB_Q_VACF)
		return power_law_vacf;
	if (p->ksexp >= 1)
		return "order=exact's time domain takes 0 < ksexp < 1 (ksexp = 1 is the surface viscosity ks/ksw0: use ks=0 with ka kept and add ks/ksw0 to etas)";
	if (mob_exact_table_span(p, &lo, &hi) != GSL_EUNIMPL)
		return NULL;
	snprintf(why, n, "order=exact's time domain would tabulate omega over %g decades for it (1e%g..1e%g rad/s), at most %d; use a smaller ksexp or order=1",
		 hi - lo, lo, hi, MOB_EXACT_TABLE_MAX_PIECES);
	return why;
}

/* Surface viscosity (viscous.h) enters the steady first-order shear
 * parts of translation only: the unsteady kernels, the terms of
 * order=3|5, tension's normal part (which shares no kernel, but whose
 * combination with it is not tested) and the rotational parts are
 * derived without it. */
static int viscous_scanned(const mob_request *rq)
{
	mob_param_id id = rq->scan ? mob_param_desc_id(rq->scan) : MOB_P_NONE;

	return id == MOB_P_ETAS || id == MOB_P_ETAA || id == MOB_P_KSEXP;
}

int mob_series_check_viscous(const mob_params *p, const mob_request *rq,
			     char *msg, size_t n)
{
	const char *what = NULL;
	char why[200];

	if (p->etas == 0 && p->etaa == 0 && p->ksexp == 0 &&
	    !viscous_scanned(rq))
		return GSL_SUCCESS;
	if (mob_model_has_inertia(rq->model))
		what = "model=unsteady has no surface viscosity (its kernels with fluid inertia are not derived); use model=steady";
	else if (mob_model_is_exact(rq->model)) {
		/* its kernels take viscosity, tension and the power law
		 * (exact.h), its time domain's table a power law's tails */
		if (p->ksexp > 0 && mob_quantity_of(rq->q)->options & MOB_QOPT_BENDING)
			what = exact_power_law_refusal(p, rq, why, sizeof why);
	}
	else if (mob_model_order(rq->model) > 1)
		what = "order=3|5 have no surface viscosity (their eps^3 and eps^5 terms are elastic); use order=1";
	else if (p->tension > 0)
		what = "tension with surface viscosity is not derived; use tension=0";
	else if (mob_quantity_of(rq->q)->no_viscosity) {
		snprintf(why, sizeof why, "%s has no surface viscosity (%s); use mobility, friction, psd, msd, vacf, td or minalpha",
			 mob_quantity_of(rq->q)->name,
			 mob_quantity_of(rq->q)->no_viscosity);
		what = why;
	}
	else if (p->ksexp > 0 && rq->q == MOB_Q_VACF)
		what = power_law_vacf;
	if (!what)
		return GSL_SUCCESS;
	if (p->ksexp > 0)
		snprintf(msg, n, "ksexp = %g (a power-law modulus): %s, or ksexp=0",
			 p->ksexp, what);
	else
		snprintf(msg, n, "etas = %g Pa.s.m, etaa = %g Pa.s.m: %s, or etas=0 etaa=0",
			 p->etas, p->etaa, what);
	return GSL_EDOM;
}

int mob_series_check(const mob_params *p, const mob_request *rq, char *msg,
		     size_t n)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);

	if (mob_series_check_tension(p, rq, msg, n) ||
	    mob_series_check_viscous(p, rq, msg, n))
		return GSL_EDOM;
	if (qd->range_check && qd->range_check(p, rq, msg, n))
		return GSL_EOVRFLW;
	return mob_guard_check(p, rq, msg, n);
}

int mob_series_row(const mob_params *p, const mob_request *rq, double x,
		   double *row)
{
	mob_params q;

	if (!rq->scan)
		return mob_quantity_of(rq->q)->row(p, rq, x, row);
	q = *p;
	mob_params_scan_set(&q, rq->scan, x);
	if (mob_params_check(&q, NULL))
		return GSL_EDOM;
	row[0] = x;
	return mob_quantity_of(rq->q)->row(&q, rq, x, row + 1);
}

/* Index of the err column (the last one named "err"), or -1. */
static int err_column(const char **names, int n)
{
	for (int i = n - 1; i >= 0; i--)
		if (!strcmp(names[i], "err"))
			return i;
	return -1;
}

#define CHUNK 1024

int mob_series_slow_rows(const mob_request *rq)
{
	return rq->scan || (mob_model_is_exact(rq->model) &&
			    mob_model_has_inertia(rq->model));
}

static int series_rows(const mob_params *p, const mob_request *rq,
		       mob_row_sink sink, void *ctx,
		       volatile sig_atomic_t *cancel,
		       void (*progress)(long done, long total, void *ctx),
		       mob_series_failure *fail, double *max_err);

/* order=exact: the rows share one cache of the solver's projections
 * and tables (exact.h), which lives as long as the run. */
int mob_series_run(const mob_params *p, const mob_request *rq,
		   mob_row_sink sink, void *ctx,
		   volatile sig_atomic_t *cancel,
		   void (*progress)(long done, long total, void *ctx),
		   mob_series_failure *fail, double *max_err)
{
	mob_request r = *rq;
	int status;

	if (!mob_model_is_exact(rq->model) || rq->exact)
		return series_rows(p, rq, sink, ctx, cancel, progress, fail,
				   max_err);
	status = mob_exact_cache_new(&r.exact);
	/* a time axis reads a table of the set: built here, outside the
	 * rows' parallel loop, so that it is built in parallel itself (a
	 * failure is left to the rows, which report it) */
	if (!status && rq->axis == MOB_AX_T && !rq->scan)
		mob_model_exact_prepare(p, rq->dir, rq->model, r.exact);
	/* the wall's own (msd_wall at order=exact with inertia) when read */
	if (!status && rq->axis == MOB_AX_T && !rq->scan && !rq->no_wall &&
	    mob_model_has_inertia(rq->model) && mob_quantity_of(rq->q)->wall_col)
		mob_model_exact_prepare_wall(p, rq->dir, rq->model, r.exact);
	/* and the tables of the part columns (vacf's) when they are read */
	if (!status && rq->axis == MOB_AX_T && !rq->scan && !rq->no_parts &&
	    (mob_quantity_of(rq->q)->options & MOB_QOPT_PARTS))
		mob_model_exact_prepare_parts(p, rq->dir, rq->model, r.exact);
	if (!status)
		status = series_rows(p, &r, sink, ctx, cancel, progress, fail,
				     max_err);
	mob_exact_cache_free(r.exact);
	return status;
}

static int series_rows(const mob_params *p, const mob_request *rq,
		       mob_row_sink sink, void *ctx,
		       volatile sig_atomic_t *cancel,
		       void (*progress)(long done, long total, void *ctx),
		       mob_series_failure *fail, double *max_err)
{
	const char *names[MOB_MAX_COLUMNS];
	int ncol = mob_series_columns(rq, names, NULL);
	int ecol = err_column(names, ncol);
	long total = rq->range.n;
	long most = mob_series_slow_rows(rq) ? MOB_SERIES_SLOW_CHUNK : CHUNK;
	long chunk = total < most ? total : most;
	double *rows = malloc(sizeof(double) * (size_t)(chunk * ncol));
	int *status = malloc(sizeof(int) * (size_t)chunk);
	int result = GSL_SUCCESS;

	if (max_err)
		*max_err = 0;
	if (!rows || !status) {
		free(rows);
		free(status);
		return GSL_ENOMEM;
	}
	for (long start = 0; start < total && !result; start += chunk) {
		long m = total - start < chunk ? total - start : chunk;

		/* derived quantities are slow per row: finer scheduling */
#pragma omp parallel for schedule(dynamic, 1)
		for (long i = 0; i < m; i++) {
			if (cancel && *cancel) {
				status[i] = -1;
				continue;
			}
			status[i] = mob_series_row(
				p, rq, mob_range_at(&rq->range, start + i),
				rows + i * ncol);
		}
		for (long i = 0; i < m && !result; i++) {
			if (status[i]) {
				result = status[i];
				if (fail) {
					fail->row = start + i;
					fail->x = mob_range_at(&rq->range,
							       start + i);
					fail->status = status[i];
				}
				break;
			}
			if (max_err && ecol >= 0)
				*max_err = fmax(*max_err, rows[i * ncol + ecol]);
			result = sink(rows + i * ncol, ncol, ctx);
		}
		if (progress && !result)
			progress(start + m, total, ctx);
	}
	free(rows);
	free(status);
	return result;
}
