/* verify.c - the fast path against the Arb references, value by value. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "reference.h"
#include "table.h"
#include "unsteady.h"
#include "verify.h"

double mob_verify_relerr(double got, double want)
{
	double d = fabs(got - want);

	return want != 0 ? d / fabs(want) : d;
}

int mob_verify_ref_mobility(const mob_params *p, mob_dir dir, double omega,
			    mob_model_kind model, double complex *shear,
			    double complex *bending)
{
	double beta = mob_beta(p, omega), beta_t = mob_beta_t(p, omega);
	double beta_b = mob_beta_b(p, omega), ratio = mob_ratio(p);
	double sigma = mob_sigma(p, omega);
	int s1, s2;

	if (model == MOB_UNSTEADY && dir == MOB_PAR) {
		s1 = mob_ref_unsteady_par_shear(beta, beta_t, sigma, shear);
		s2 = mob_ref_unsteady_par_bending(beta_b, sigma, bending);
	} else if (model == MOB_UNSTEADY) {
		s1 = mob_ref_unsteady_perp_shear(beta, sigma, shear);
		s2 = mob_ref_unsteady_perp_bending(beta_b, sigma, bending);
	} else if (dir == MOB_PAR) {
		s1 = mob_ref_steady_par_shear(beta, beta_t, shear);
		s2 = mob_ref_steady_par_bending(beta_b, bending);
	} else {
		s1 = mob_ref_steady_perp_shear(beta, shear);
		s2 = mob_ref_steady_perp_bending(beta_b, bending);
	}
	*shear *= ratio;
	*bending *= ratio;
	return s1 ? s1 : s2;
}

int mob_verify_ref_delta(const mob_params *p, mob_dir dir, double t,
			 double *delta, double *tdp)
{
	double d1, d2, t1, t2, ratio = mob_ratio(p);
	int s1, s2;

	if (dir == MOB_PAR) {
		s1 = mob_ref_td_par_shear(t, mob_T_s(p), mob_T_l(p), &d1, &t1);
		s2 = mob_ref_td_par_bending(t, mob_T_b(p), &d2, &t2);
	} else {
		s1 = mob_ref_td_perp_shear(t, mob_T_l(p), &d1, &t1);
		s2 = mob_ref_td_perp_bending(t, mob_T_b(p), &d2, &t2);
	}
	*delta = ratio * (d1 + d2);
	*tdp = ratio * (t1 + t2);
	return s1 ? s1 : s2;
}

int mob_verify_ref_vacf(const mob_params *p, mob_dir dir, double t,
			double *phi)
{
	double v1, v2;
	int s1, s2;

	if (dir == MOB_PAR) {
		s1 = mob_ref_vacf_par_shear(t, mob_T_s(p), mob_T_l(p), &v1);
		s2 = mob_ref_vacf_par_bending(t, mob_T_b(p), &v2);
	} else {
		s1 = mob_ref_vacf_perp_shear(t, mob_T_l(p), &v1);
		s2 = mob_ref_vacf_perp_bending(t, mob_T_b(p), &v2);
	}
	*phi = mob_D0(p) * mob_ratio(p) * (v1 + v2);
	return s1 ? s1 : s2;
}

/* Records one comparison in the summary; writes obs and est to row. */
static void compare(mob_verify_summary *sum, double got, double want,
		    double err, double *row)
{
	double scale = want != 0 ? fabs(want) : 1;
	double obs = fabs(got - want) / scale, est = err / scale;

	row[0] = obs;
	row[1] = est;
	sum->values++;
	/* the reference itself is rounded to double: allow one rounding */
	if (obs > est + 2 * MOB_EPS)
		sum->above++;
	sum->max_obs = fmax(sum->max_obs, obs);
	sum->max_est = fmax(sum->max_est, est);
}

static const char *mobility_cols[] = {
	"f", "shear.re", "shear.im", "bending.re", "bending.im",
	"obs.shear.re", "est.shear.re", "obs.shear.im", "est.shear.im",
	"obs.bending.re", "est.bending.re", "obs.bending.im", "est.bending.im"
};

static int verify_mobility_row(const mob_params *p, const mob_request *rq,
			       double x, double *row, mob_verify_summary *sum)
{
	double omega = rq->axis == MOB_AX_OMEGA ? x
		     : rq->axis == MOB_AX_BETA ? mob_omega_from_beta(p, x)
		     : rq->axis == MOB_AX_BETAB ? mob_omega_from_beta_b(p, x)
		     : 2 * M_PI * x;
	double complex rs, rb;
	mob_mobility m;
	int status = mob_model_mobility(p, rq->dir, omega, rq->model, &m);

	if (!status)
		status = mob_verify_ref_mobility(p, rq->dir, omega, rq->model,
						 &rs, &rb);
	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = creal(rs), row[2] = cimag(rs);
	row[3] = creal(rb), row[4] = cimag(rb);
	compare(sum, creal(m.shear.val), creal(rs), m.shear.err_re, row + 5);
	compare(sum, cimag(m.shear.val), cimag(rs), m.shear.err_im, row + 7);
	compare(sum, creal(m.bending.val), creal(rb), m.bending.err_re, row + 9);
	compare(sum, cimag(m.bending.val), cimag(rb), m.bending.err_im, row + 11);
	return 0;
}

static const char *msd_cols[] = {
	"t", "delta", "alpha", "obs.delta", "est.delta", "obs.alpha",
	"est.alpha"
};

static int verify_msd_row(const mob_params *p, const mob_request *rq,
			  double t, double *row, mob_verify_summary *sum)
{
	double delta, tdp, alpha;
	mob_msd m;
	int status = mob_model_msd(p, rq->dir, t, MOB_BEND_EXACT, MOB_STEADY,
				   &m);

	if (!status)
		status = mob_verify_ref_delta(p, rq->dir, t, &delta, &tdp);
	if (status)
		return status;
	alpha = 1 - tdp / (1 - delta);
	row[0] = t, row[1] = delta, row[2] = alpha;
	compare(sum, m.delta.val, delta, m.delta.err, row + 3);
	compare(sum, m.alpha.val, alpha, m.alpha.err, row + 5);
	return 0;
}

static const char *vacf_cols[] = { "t", "vacf", "obs", "est" };

static int verify_vacf_row(const mob_params *p, const mob_request *rq,
			   double t, double *row, mob_verify_summary *sum)
{
	double phi;
	mob_vacf v;
	int status = mob_model_vacf(p, rq->dir, t, MOB_BEND_EXACT, &v);

	if (!status)
		status = mob_verify_ref_vacf(p, rq->dir, t, &phi);
	if (status)
		return status;
	row[0] = t, row[1] = phi;
	compare(sum, v.phi.val, phi, v.phi.err, row + 2);
	return 0;
}

static const char *psd_cols[] = { "f", "psd", "obs", "est" };

static int verify_psd_row(const mob_params *p, const mob_request *rq,
			  double x, double *row, mob_verify_summary *sum)
{
	double omega = rq->axis == MOB_AX_OMEGA ? x : 2 * M_PI * x, ref;
	double complex rs, rb;
	mob_psd s;
	int status = mob_model_psd(p, rq->dir, omega, rq->K, rq->model, &s);

	if (!status)
		status = mob_verify_ref_mobility(p, rq->dir, omega, rq->model,
						 &rs, &rb);
	if (status)
		return status;
	ref = mob_model_psd_of(p, omega, rq->K,
			       (rq->model == MOB_UNSTEADY
					? mob_unsteady_bulk_ratio(p->R * sqrt(p->rho * omega / p->eta)).val
					: 1) + rs + rb);
	row[0] = omega / (2 * M_PI), row[1] = ref;
	compare(sum, s.psd.val, ref, s.psd.err, row + 2);
	return 0;
}

/* The units of verify's columns: those of the quantity's own columns of
 * the same name; obs.* and est.* are relative errors. */
static void column_units(const mob_request *rq, const char **cols, int ncol,
			 const char **units)
{
	const char *names[MOB_MAX_COLUMNS], *qunits[MOB_MAX_COLUMNS];
	int n = mob_series_columns(rq, names, qunits);

	for (int i = 0; i < ncol; i++) {
		units[i] = "1";
		for (int k = 0; k < n; k++)
			if (!strcmp(cols[i], names[k]))
				units[i] = qunits[k];
	}
}

int mob_verify_run(const mob_params *p, const mob_request *rq, FILE *out,
		   mob_table_fmt fmt, int precision, int first_table,
		   volatile sig_atomic_t *cancel, mob_verify_summary *sum)
{
	const char **cols, *units[16];
	int ncol;
	double row[16];
	mob_table t;

	memset(sum, 0, sizeof *sum);
	if (rq->bending == MOB_BEND_FIT ||
	    (rq->model == MOB_UNSTEADY && rq->q != MOB_Q_MOBILITY &&
	     rq->q != MOB_Q_PSD)) {
		sum->status = GSL_EINVAL;
		snprintf(sum->message, sizeof sum->message,
			 "only the exact steady time domain has a reference (drop bending=fit / model=unsteady)");
		return -1;
	}
	switch (rq->q) {
	case MOB_Q_MOBILITY: cols = mobility_cols; ncol = 13; break;
	case MOB_Q_MSD: cols = msd_cols; ncol = 7; break;
	case MOB_Q_VACF: cols = vacf_cols; ncol = 4; break;
	default: cols = psd_cols; ncol = 4; break;
	}
	column_units(rq, cols, ncol, units);
	mob_table_begin(&t, out, fmt, precision, cols, units, ncol, first_table);
	for (long i = 0; i < rq->range.n; i++) {
		double x = mob_range_at(&rq->range, i);
		int status;

		if (cancel && *cancel) {
			snprintf(sum->message, sizeof sum->message, "interrupted");
			return -1;
		}
		switch (rq->q) {
		case MOB_Q_MOBILITY: status = verify_mobility_row(p, rq, x, row, sum); break;
		case MOB_Q_MSD: status = verify_msd_row(p, rq, x, row, sum); break;
		case MOB_Q_VACF: status = verify_vacf_row(p, rq, x, row, sum); break;
		default: status = verify_psd_row(p, rq, x, row, sum); break;
		}
		if (status) {
			sum->status = status;
			snprintf(sum->message, sizeof sum->message,
				 "at %g: %s", x, gsl_strerror(status));
			return -1;
		}
		if (mob_table_row(&t, row, ncol)) {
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
