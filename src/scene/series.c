/* series.c - evaluates the rows of a table request, in parallel chunks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "derived.h"
#include "series.h"

double mob_range_at(const mob_range *r, long i)
{
	double u;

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

static const char *mobility_cols[] = {
	"f", "omega", "beta", "betab", "sigma", "shear.re", "shear.im",
	"bending.re", "bending.im", "total.re", "total.im", "bulk.re",
	"bulk.im", "err", "betat", NULL
};
static const char *msd_cols[] = {
	"t", "msd", "delta", "alpha", "msd_bulk", "msd_wall", "err", NULL
};
static const char *vacf_cols[] = { "t", "vacf", "scaled", "err",
				   "shear.scaled", "bending.scaled", NULL };
static const char *psd_cols[] = {
	"f", "psd", "psd_bulk", "psd_wall", "err", NULL
};
static const char *td_cols[] = { "td", "td_bulk", "ratio", "err", NULL };
static const char *minalpha_cols[] = { "alpha", "t", "err", NULL };

static const char **quantity_columns(mob_quantity q)
{
	switch (q) {
	case MOB_Q_MOBILITY: return mobility_cols;
	case MOB_Q_MSD: return msd_cols;
	case MOB_Q_VACF: return vacf_cols;
	case MOB_Q_PSD: return psd_cols;
	case MOB_Q_TD: return td_cols;
	case MOB_Q_MINALPHA: return minalpha_cols;
	}
	return NULL;
}

int mob_series_columns(const mob_request *rq, const char **names)
{
	const char **cols = quantity_columns(rq->q);
	int n = 0;

	if (rq->scan)
		names[n++] = rq->scan->name;
	for (; *cols; cols++)
		names[n++] = *cols;
	return n;
}

static double omega_of(const mob_params *p, mob_xaxis axis, double x)
{
	switch (axis) {
	case MOB_AX_OMEGA: return x;
	case MOB_AX_BETA: return mob_omega_from_beta(p, x);
	case MOB_AX_BETAB: return mob_omega_from_beta_b(p, x);
	default: return 2 * M_PI * x;
	}
}

static int mobility_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_mobility m;
	int status = mob_model_mobility(p, rq->dir, omega, rq->model, &m);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = m.beta;
	row[3] = m.beta_b;
	row[4] = m.sigma;
	row[5] = creal(m.shear.val);
	row[6] = cimag(m.shear.val);
	row[7] = creal(m.bending.val);
	row[8] = cimag(m.bending.val);
	row[9] = creal(m.total.val);
	row[10] = cimag(m.total.val);
	row[11] = creal(m.bulk);
	row[12] = cimag(m.bulk);
	row[13] = fmax(m.total.err_re, m.total.err_im);
	row[14] = m.beta_t;
	return GSL_SUCCESS;
}

static int msd_row(const mob_params *p, const mob_request *rq, double t,
		   double *row)
{
	mob_msd m;
	int status = mob_model_msd(p, rq->dir, t, rq->bending, rq->model, &m);

	if (status)
		return status;
	row[0] = t;
	row[1] = m.msd;
	row[2] = m.delta.val;
	row[3] = m.alpha.val;
	row[4] = m.msd_bulk;
	row[5] = m.msd_wall;
	row[6] = m.err;
	return GSL_SUCCESS;
}

static int vacf_row(const mob_params *p, const mob_request *rq, double t,
		    double *row)
{
	mob_vacf v;
	int status = mob_model_vacf(p, rq->dir, t, rq->bending, &v);

	if (status)
		return status;
	row[0] = t;
	row[1] = v.phi.val;
	row[2] = v.scaled;
	row[3] = v.phi.err;
	row[4] = v.scaled_shear;
	row[5] = v.scaled_bending;
	return GSL_SUCCESS;
}

static int psd_row(const mob_params *p, const mob_request *rq, double x,
		   double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_psd s;
	int status = mob_model_psd(p, rq->dir, omega, rq->K, rq->model, &s);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = s.psd.val;
	row[2] = s.psd_bulk;
	row[3] = s.psd_wall;
	row[4] = s.psd.err;
	return GSL_SUCCESS;
}

static int td_row(const mob_params *p, const mob_request *rq, double *row)
{
	mob_td_result r;
	int status = mob_derived_td(p, rq->dir, rq->bending, rq->model, &r);

	if (status)
		return status;
	row[0] = r.td.val;
	row[1] = r.td_bulk;
	row[2] = r.ratio;
	row[3] = r.td.err;
	return GSL_SUCCESS;
}

static int minalpha_row(const mob_params *p, const mob_request *rq,
			double *row)
{
	mob_minalpha r;
	int status = mob_derived_minalpha(p, rq->dir, rq->bending, rq->model,
					  &r);

	if (status)
		return status;
	row[0] = r.alpha.val;
	row[1] = r.t;
	row[2] = r.alpha.err;
	return GSL_SUCCESS;
}

/* The row of the unscanned quantity at range value x. */
static int quantity_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	switch (rq->q) {
	case MOB_Q_MOBILITY: return mobility_row(p, rq, x, row);
	case MOB_Q_MSD: return msd_row(p, rq, x, row);
	case MOB_Q_VACF: return vacf_row(p, rq, x, row);
	case MOB_Q_PSD: return psd_row(p, rq, x, row);
	case MOB_Q_TD: return td_row(p, rq, row);
	case MOB_Q_MINALPHA: return minalpha_row(p, rq, row);
	}
	return GSL_EINVAL;
}

int mob_series_row(const mob_params *p, const mob_request *rq, double x,
		   double *row)
{
	mob_params q;

	if (!rq->scan)
		return quantity_row(p, rq, x, row);
	q = *p;
	mob_params_scan_set(&q, rq->scan, x);
	if (mob_params_check(&q, NULL))
		return GSL_EDOM;
	row[0] = x;
	return quantity_row(&q, rq, x, row + 1);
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

int mob_series_run(const mob_params *p, const mob_request *rq,
		   mob_row_sink sink, void *ctx,
		   volatile sig_atomic_t *cancel,
		   void (*progress)(long done, long total, void *ctx),
		   mob_series_failure *fail, double *max_err)
{
	const char *names[MOB_MAX_COLUMNS];
	int ncol = mob_series_columns(rq, names), ecol = err_column(names, ncol);
	long total = rq->range.n, chunk = total < CHUNK ? total : CHUNK;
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
