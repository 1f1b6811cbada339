/* fit.c - weighted nonlinear least squares of the theory to data
 * (fit.h): GSL's trust-region solver in log coordinates, reweighted
 * until the weights settle, the covariance from an SVD of the scaled
 * Jacobian. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>
#include "alias.h"
#include "estimate.h"
#include "fit.h"
#include "friction.h"
#include "model.h"

/* A residual where the theory fails (a trial step outside what it
 * computes): large enough that the solver rejects the step, small
 * enough that its square summed over 1e6 points stays finite. */
#define FAILED_RESIDUAL 1e100
#define Z95 1.959963984540054 /* the 97.5 % quantile of the normal law */

/* ---- the model table ----------------------------------------------------- */

static int psd_eval(const mob_params *p, mob_dir dir, double f, double *y)
{
	mob_psd s;
	int status = mob_model_psd(p, dir, 2 * M_PI * f, p->K, MOB_STEADY, &s);

	*y = s.psd.val;
	return status;
}

/* The spectrum at f[0..n) as samples at fs see it (alias.h); an f at
 * the Nyquist frequency as printed (rounded) is taken at fs/2. */
static int psd_fold(const mob_params *p, mob_dir dir, double fs,
		    const double *f, size_t n, double *y, size_t *bad)
{
	mob_alias a;
	double *omega = malloc(n * sizeof *omega), relerr;
	int status;

	*bad = 0;
	if (!omega)
		return GSL_ENOMEM;
	for (size_t i = 0; i < n; i++)
		omega[i] = 2 * M_PI * fmin(f[i], 0.5 * fs);
	status = mob_alias_init(&a, p, dir, MOB_STEADY, p->K, 1 / fs);
	if (!status)
		status = mob_alias_psd_n(&a, omega, n, y, &relerr, bad);
	free(omega);
	return status;
}

static int msd_eval(const mob_params *p, mob_dir dir, double t, double *y)
{
	mob_msd m;
	int status = mob_model_msd(p, dir, t, MOB_BEND_EXACT, MOB_STEADY, &m);

	*y = m.msd;
	return status;
}

/* Re gamma/gamma0 = Re mu0/mu: the in-phase drag of a bead driven at f
 * (active microrheology), positive by passivity. */
static int friction_eval(const mob_params *p, mob_dir dir, double f, double *y)
{
	mob_friction fr;
	int status = mob_friction_at(p, dir, 2 * M_PI * f, MOB_STEADY, &fr);

	*y = creal(fr.gamma.val);
	return status;
}

static const mob_fit_model models[] = {
	{ "psd", "f", MOB_DIM_FREQUENCY, "psd", "m^2.s",
	  "must be > 0 (a power spectrum is positive)", "n", MOB_FIT_W_COUNT, NULL, psd_eval, psd_fold },
	{ "msd", "t", MOB_DIM_TIME, "msd", "m^2",
	  "must be > 0 (a mean-square displacement is positive)", "err", MOB_FIT_W_ERR,
	  "msd points at different lags are strongly correlated: weighted as independent, stderr understates the uncertainty and chi2 is no test (Grimm, Franosch & Jeney, PRE 86, 021912 (2012)); fit traj on the trajectory itself has honest errors",
	  msd_eval, NULL },
	{ "friction", "f", MOB_DIM_FREQUENCY, "friction.re", "1",
	  "must be > 0 (the in-phase drag of a passive medium is positive)", "err", MOB_FIT_W_ERR, NULL,
	  friction_eval, NULL },
};

#define NMODELS (sizeof models / sizeof models[0])

const mob_fit_model *mob_fit_model_find(const char *name)
{
	for (size_t i = 0; i < NMODELS; i++)
		if (!strcmp(models[i].name, name))
			return &models[i];
	return NULL;
}

void mob_fit_model_names(char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (size_t i = 0; i < NMODELS && used < n; i++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 i ? ", " : "", models[i].name);
}

/* ---- the extra keys ------------------------------------------------------ */

static const mob_fit_extra extras[] = {
	{ "scale", MOB_FIT_SCALE, 1, 1,
	  "amplitude (detector calibration): the theory times scale (1 before the fit)" },
	{ "noise", MOB_FIT_NOISE, 0, 0,
	  "additive floor in the unit of the data (0 before the fit)" },
};

#define NEXTRAS ((int)(sizeof extras / sizeof extras[0]))

const mob_fit_extra *mob_fit_extras(int *n)
{
	*n = NEXTRAS;
	return extras;
}

const mob_fit_extra *mob_fit_extra_find(const char *name, size_t len)
{
	for (int i = 0; i < NEXTRAS; i++)
		if (strlen(extras[i].name) == len &&
		    !strncmp(extras[i].name, name, len))
			return &extras[i];
	return NULL;
}

const char *mob_fit_key_name(const mob_fit_key *k)
{
	return k->param ? k->param->name : k->extra->name;
}

/* ---- coordinates --------------------------------------------------------- */

/* What the solver sees. */
typedef struct fit_ctx {
	const mob_fit_problem *pb;
	double yref;        /* the smallest y: the unit of noise */
	double *inv_sigma;  /* 1/sigma_i of the current weighting */
	double *q;          /* scratch: the model at each point */
	int tie_C;          /* ka = C ks after every change of ks */
	gsl_vector *last_u; /* the last point residuals saw, and ... */
	double *last_f;     /* ... its residuals, for the Jacobian */
	gsl_vector *f1;     /* scratch: residuals at a shifted point */
	gsl_vector *u1;     /* scratch: the shifted point */
} fit_ctx;

static int is_above_R(const mob_fit_key *k)
{
	return k->param && k->param->rule == MOB_RULE_ABOVE_R;
}

/* When a key is put: z0 (above R) after R, C (ka = C ks) after ks. */
static int stage(const mob_fit_key *k)
{
	return is_above_R(k) ? 1 : k->param == mob_param_C() ? 2 : 0;
}

static int in_log(const mob_fit_key *k)
{
	return k->param ? 1 : k->extra->in_log;
}

/* The start value of key k. */
static double start_value(const fit_ctx *c, const mob_fit_key *k)
{
	return k->param ? mob_param_get(&c->pb->start, k->param) : k->extra->start;
}

/* v -> u; NAN when v cannot be fitted in log (0, inf, z0 <= R). */
static double to_u(const fit_ctx *c, const mob_fit_key *k, double v)
{
	if (!in_log(k))
		return v / c->yref;
	if (is_above_R(k))
		v -= c->pb->start.R;
	return v > 0 && isfinite(v) ? log(v) : NAN;
}

/* u -> v with R the current radius (z0 = R + e^u). */
static double from_u(const fit_ctx *c, const mob_fit_key *k, double u,
		     double R)
{
	if (!in_log(k))
		return u * c->yref;
	return is_above_R(k) ? R + exp(u) : exp(u);
}

/* dv/du at u. */
static double dv_du(const fit_ctx *c, const mob_fit_key *k, double u)
{
	return in_log(k) ? exp(u) : c->yref;
}

/* The parameters, scale and noise at u, each key at its stage. */
static void apply(const fit_ctx *c, const gsl_vector *u, mob_params *p,
		  double *scale, double *noise)
{
	const mob_fit_problem *pb = c->pb;

	*p = pb->start;
	*scale = 1;
	*noise = 0;
	for (int pass = 0; pass < 3; pass++) {
		for (int j = 0; j < pb->nfree; j++) {
			const mob_fit_key *k = &pb->free[j];
			double v;

			if (stage(k) != pass)
				continue;
			v = from_u(c, k, gsl_vector_get(u, (size_t)j), p->R);
			if (k->param)
				mob_param_put(p, k->param, v);
			else if (k->extra->id == MOB_FIT_SCALE)
				*scale = v;
			else
				*noise = v;
		}
	}
	if (c->tie_C)
		p->ka = pb->C * p->ks;
}

/* ---- residuals ----------------------------------------------------------- */

/* What the data's convention multiplies S_d by at f (mob_fit_spectrum):
 * the increments' transfer |1 - e^{-i omega dt}|^2 = 4 sin^2(pi f dt). */
static double spectrum_factor(const mob_fit_problem *pb, double f)
{
	double s;

	switch (pb->spectrum) {
	case MOB_FIT_ONE_SIDED:
		return 2;
	case MOB_FIT_INCREMENTS:
		s = sin(M_PI * f / pb->fs);
		return 4 * s * s;
	default:
		return 1;
	}
}

/* Q at every point of pb into y, folded when pb->fs > 0; *bad the
 * point where it failed. */
static int eval_points(const mob_fit_problem *pb, const mob_params *p,
		       const double *x, size_t n, double *y, size_t *bad)
{
	int status = GSL_SUCCESS;

	*bad = 0;
	if (pb->fs > 0)
		status = pb->model->fold(p, pb->dir, pb->fs, x, n, y, bad);
	for (size_t i = 0; !status && pb->fs <= 0 && i < n; i++) {
		status = pb->model->eval(p, pb->dir, x[i], &y[i]);
		*bad = i;
	}
	for (size_t i = 0; !status && i < n; i++)
		y[i] *= spectrum_factor(pb, x[i]);
	return status;
}

/* scale Q(x_i) + noise at every point into c->q; GSL_EDOM when the
 * parameters are outside what the theory computes or it fails. */
static int model_values(fit_ctx *c, const gsl_vector *u, size_t *bad)
{
	const mob_fit_problem *pb = c->pb;
	mob_params p;
	mob_param_id id;
	double scale, noise;

	apply(c, u, &p, &scale, &noise);
	*bad = 0;
	if (mob_params_check(&p, &id) || !isfinite(scale))
		return GSL_EDOM;
	if (eval_points(pb, &p, pb->x, pb->n, c->q, bad))
		return GSL_EDOM;
	for (size_t i = 0; i < pb->n; i++) {
		if (!isfinite(c->q[i])) {
			*bad = i;
			return GSL_EDOM;
		}
		c->q[i] = scale * c->q[i] + noise;
	}
	return GSL_SUCCESS;
}

/* Whether the residuals are BSF's least squares, sigma = model/sqrt(n)
 * with the model varied in the denominator too. */
static int is_lsq(const mob_fit_problem *pb)
{
	return pb->weight == MOB_FIT_W_COUNT && pb->like == MOB_FIT_LIKE_LSQ;
}

/* (model - y)/sigma at u into f. */
static void residuals_at(fit_ctx *c, const gsl_vector *u, gsl_vector *f)
{
	const mob_fit_problem *pb = c->pb;
	size_t bad;
	int failed = model_values(c, u, &bad) != GSL_SUCCESS;

	for (size_t i = 0; i < pb->n; i++)
		gsl_vector_set(f, i, failed ? FAILED_RESIDUAL
				     : (c->q[i] - pb->y[i]) * c->inv_sigma[i] /
					       (is_lsq(pb) ? c->q[i] : 1));
}

static int residuals(const gsl_vector *u, void *ctx, gsl_vector *f)
{
	fit_ctx *c = ctx;

	residuals_at(c, u, f);
	gsl_vector_memcpy(c->last_u, u);
	for (size_t i = 0; i < c->pb->n; i++)
		c->last_f[i] = gsl_vector_get(f, i);
	return GSL_SUCCESS;
}

static int same_point(const gsl_vector *a, const gsl_vector *b)
{
	for (size_t j = 0; j < a->size; j++)
		if (gsl_vector_get(a, j) != gsl_vector_get(b, j))
			return 0;
	return 1;
}

/* The Jacobian by forward differences with a step of sqrt(eps) max(|u|,
 * 1): GSL's own step, sqrt(eps) |u|, vanishes where u -> 0 (scale -> 1,
 * noise -> 0), and the column with it.  The residuals at u are those of
 * the last call when it was at u (the solver asks for f, then J). */
static int jacobian(const gsl_vector *u, void *ctx, gsl_matrix *J)
{
	fit_ctx *c = ctx;
	size_t n = c->pb->n;

	if (!same_point(u, c->last_u))
		residuals(u, c, c->f1);
	for (size_t j = 0; j < u->size; j++) {
		double uj = gsl_vector_get(u, j);
		double h = GSL_SQRT_DBL_EPSILON * fmax(fabs(uj), 1);

		gsl_vector_memcpy(c->u1, u);
		gsl_vector_set(c->u1, j, uj + h);
		h = gsl_vector_get(c->u1, j) - uj; /* the step as represented */
		residuals_at(c, c->u1, c->f1);
		for (size_t i = 0; i < n; i++)
			gsl_matrix_set(J, i, j,
				       (gsl_vector_get(c->f1, i) - c->last_f[i]) / h);
	}
	return GSL_SUCCESS;
}

/* The weights of the next pass: the given errors, or for a blocked
 * spectrum the theory at u over sqrt(n). */
static int set_weights(fit_ctx *c, const gsl_vector *u, size_t *bad)
{
	const mob_fit_problem *pb = c->pb;
	int status;

	if (pb->weight == MOB_FIT_W_ERR || is_lsq(pb)) {
		for (size_t i = 0; i < pb->n; i++)
			c->inv_sigma[i] = is_lsq(pb) ? sqrt(pb->w[i])
						     : 1 / pb->w[i];
		return GSL_SUCCESS;
	}
	status = model_values(c, u, bad);
	if (status)
		return status;
	for (size_t i = 0; i < pb->n; i++) {
		if (!(c->q[i] > 0)) {
			*bad = i;
			return GSL_EDOM;
		}
		c->inv_sigma[i] = sqrt(pb->w[i]) / c->q[i];
	}
	return GSL_SUCCESS;
}

/* ---- uncertainties ------------------------------------------------------- */

/* cov (p x p) of u from the weighted Jacobian J (n x p): the columns
 * scaled to unit length (so that the condition number is that of the
 * correlations, not of the units), then J = U S V^T and cov = D V S^-2
 * V^T D.  A zero singular value gives an infinite variance. */
static int covariance(const gsl_matrix *J, gsl_matrix *cov,
		      mob_fit_result *r)
{
	size_t n = J->size1, p = J->size2;
	gsl_matrix *A = gsl_matrix_alloc(n, p), *V = gsl_matrix_alloc(p, p);
	gsl_vector *S = gsl_vector_alloc(p), *work = gsl_vector_alloc(p);
	double d[MOB_FIT_MAX_FREE];
	int status = A && V && S && work ? GSL_SUCCESS : GSL_ENOMEM;

	if (!status) {
		gsl_matrix_memcpy(A, J);
		for (size_t j = 0; j < p; j++) {
			gsl_vector_view col = gsl_matrix_column(A, j);
			double norm = gsl_blas_dnrm2(&col.vector);

			d[j] = norm > 0 ? 1 / norm : 1;
			gsl_vector_scale(&col.vector, d[j]);
		}
		status = gsl_linalg_SV_decomp(A, V, S, work);
	}
	if (!status) {
		double smax = gsl_vector_get(S, 0), smin = gsl_vector_get(S, p - 1);

		r->cond = smin > 0 ? (smax / smin) * (smax / smin) : INFINITY;
		for (size_t a = 0; a < p; a++)
			for (size_t b = 0; b < p; b++) {
				double sum = 0;

				for (size_t k = 0; k < p; k++) {
					double s = gsl_vector_get(S, k);

					sum += gsl_matrix_get(V, a, k) *
					       gsl_matrix_get(V, b, k) /
					       (s > 0 ? s * s : 0.0);
				}
				gsl_matrix_set(cov, a, b, d[a] * d[b] * sum);
			}
		for (size_t j = 0; j < p; j++)
			r->weak[j] = r->cond > MOB_FIT_SINGULAR &&
				     fabs(gsl_matrix_get(V, j, p - 1)) > 0.3;
	}
	gsl_matrix_free(A);
	gsl_matrix_free(V);
	gsl_vector_free(S);
	gsl_vector_free(work);
	return status;
}

/* value, stderr, interval and correlations from u and its covariance. */
static void report(const fit_ctx *c, const gsl_vector *u,
		   const gsl_matrix *cov, mob_fit_result *r)
{
	const mob_fit_problem *pb = c->pb;
	int p = pb->nfree;

	apply(c, u, &r->best, &r->scale, &r->noise);
	for (int j = 0; j < p; j++) {
		const mob_fit_key *k = &pb->free[j];
		double uj = gsl_vector_get(u, (size_t)j);
		double var = gsl_matrix_get(cov, (size_t)j, (size_t)j);
		double su = var >= 0 ? sqrt(var) : NAN;

		r->value[j] = from_u(c, k, uj, r->best.R);
		r->stderr_[j] = dv_du(c, k, uj) * su;
		r->lo95[j] = from_u(c, k, uj - Z95 * su, r->best.R);
		r->hi95[j] = from_u(c, k, uj + Z95 * su, r->best.R);
		for (int m = 0; m < p; m++) {
			double vm = gsl_matrix_get(cov, (size_t)m, (size_t)m);

			r->corr[j][m] = gsl_matrix_get(cov, (size_t)j, (size_t)m) /
					sqrt(var * vm);
		}
	}
}

/* The observed information (fit.h) at u: g = log q at u, at u -+ h e_a
 * and at u -+ h (e_a + e_b), central differences for g' and g''. */
typedef struct hess_work {
	double *g0, *gp[MOB_FIT_MAX_FREE], *gm[MOB_FIT_MAX_FREE], *g2[2];
} hess_work;

/* g = log q at u + h (e_a + e_b) (b < 0: at u + h e_a). */
static int log_model_at(fit_ctx *c, const gsl_vector *u, int a, int b,
			double h, double *g)
{
	gsl_vector *v = c->u1;
	size_t bad;

	gsl_vector_memcpy(v, u);
	if (a >= 0)
		gsl_vector_set(v, (size_t)a, gsl_vector_get(u, (size_t)a) + h);
	if (b >= 0)
		gsl_vector_set(v, (size_t)b, gsl_vector_get(u, (size_t)b) + h);
	if (model_values(c, v, &bad))
		return GSL_EDOM;
	for (size_t i = 0; i < c->pb->n; i++) {
		if (!(c->q[i] > 0))
			return GSL_EDOM;
		g[i] = log(c->q[i]);
	}
	return GSL_SUCCESS;
}

/* H_ab = sum n_i [(1 - y_i/q_i) g''_ab + (y_i/q_i) g'_a g'_b]; g'_a
 * from gp/gm, g''_ab (a != b) from g2 = g at +-h(e_a + e_b). */
static double hess_entry(const fit_ctx *c, const hess_work *w, int a, int b,
			 double h)
{
	const mob_fit_problem *pb = c->pb;
	double sum = 0;

	for (size_t i = 0; i < pb->n; i++) {
		double r = pb->y[i] * exp(-w->g0[i]);
		double da = (w->gp[a][i] - w->gm[a][i]) / (2 * h);
		double db = (w->gp[b][i] - w->gm[b][i]) / (2 * h);
		double d2 = a == b
			? (w->gp[a][i] - 2 * w->g0[i] + w->gm[a][i]) / (h * h)
			: (w->g2[0][i] + w->g2[1][i] - w->gp[a][i] - w->gm[a][i] -
			   w->gp[b][i] - w->gm[b][i] + 2 * w->g0[i]) / (2 * h * h);

		sum += pb->w[i] * ((1 - r) * d2 + r * da * db);
	}
	return sum;
}

/* The observed information into H (p x p). */
static int observed_information(fit_ctx *c, const gsl_vector *u,
				hess_work *w, gsl_matrix *H)
{
	int p = c->pb->nfree;
	double h = MOB_FIT_HSTEP;
	int status = log_model_at(c, u, -1, -1, 0, w->g0);

	for (int a = 0; !status && a < p; a++) {
		status = log_model_at(c, u, a, -1, h, w->gp[a]);
		if (!status)
			status = log_model_at(c, u, a, -1, -h, w->gm[a]);
	}
	for (int a = 0; !status && a < p; a++)
		for (int b = a; !status && b < p; b++) {
			if (b != a)
				status = log_model_at(c, u, a, b, h, w->g2[0]);
			if (!status && b != a)
				status = log_model_at(c, u, a, b, -h, w->g2[1]);
			if (!status) {
				double v = hess_entry(c, w, a, b, h);

				gsl_matrix_set(H, (size_t)a, (size_t)b, v);
				gsl_matrix_set(H, (size_t)b, (size_t)a, v);
			}
		}
	return status;
}

/* cov = H^-1 by Cholesky; GSL_EDOM when H is not positive definite (the
 * expected information's covariance then stays). */
static int observed_covariance(fit_ctx *c, const gsl_vector *u,
			       gsl_matrix *cov)
{
	size_t n = c->pb->n, p = (size_t)c->pb->nfree;
	hess_work w = { malloc(n * sizeof(double)), { NULL }, { NULL },
			{ malloc(n * sizeof(double)), malloc(n * sizeof(double)) } };
	gsl_matrix *H = gsl_matrix_alloc(p, p);
	int status = w.g0 && w.g2[0] && w.g2[1] && H ? GSL_SUCCESS : GSL_ENOMEM;

	for (size_t a = 0; a < p; a++) {
		w.gp[a] = malloc(n * sizeof(double));
		w.gm[a] = malloc(n * sizeof(double));
		if (!w.gp[a] || !w.gm[a])
			status = GSL_ENOMEM;
	}
	if (!status)
		status = observed_information(c, u, &w, H);
	if (!status) {
		gsl_error_handler_t *old = gsl_set_error_handler_off();

		status = gsl_linalg_cholesky_decomp1(H);
		if (!status)
			status = gsl_linalg_cholesky_invert(H);
		gsl_set_error_handler(old);
	}
	if (!status)
		gsl_matrix_memcpy(cov, H);
	for (size_t a = 0; a < p; a++) {
		free(w.gp[a]);
		free(w.gm[a]);
	}
	free(w.g0);
	free(w.g2[0]);
	free(w.g2[1]);
	gsl_matrix_free(H);
	return status;
}

/* The support P(chi2 > observed).  Given errors: the chi2 law of dof.
 * A blocked spectrum: chi2 = sum n_i (1 - y_i/q_i)^2 has mean 1 and
 * variance 2 + 6/n_i per point (Gamma(n_i, 1/n_i) ratios: central fourth
 * moment 3/n^2 + 6/n^3), so the chi2 law is matched to both moments,
 * c chi2_nu (Satterthwaite): for n = 1 (a raw periodogram, fit traj) the
 * plain chi2 law would be four times too narrow. */
static double support(const mob_fit_problem *pb, double chi2, size_t dof)
{
	double var = 0, mean = (double)dof, c, nu;

	if (pb->weight == MOB_FIT_W_ERR || dof == 0)
		return gsl_cdf_chisq_Q(chi2, mean);
	for (size_t i = 0; i < pb->n; i++)
		var += 2 + 6 / pb->w[i];
	var *= mean / (double)pb->n;
	c = var / (2 * mean);
	nu = 2 * mean * mean / var;
	return gsl_cdf_chisq_Q(chi2 / c, nu);
}

/* ---- the solver ---------------------------------------------------------- */

/* A key that left its plausible range: a parameter outside its typical
 * range (params.c), scale beyond 1e-6..1e6; -1 when none. */
static int runaway_key(const fit_ctx *c, const mob_fit_result *r)
{
	for (int j = 0; j < c->pb->nfree; j++) {
		const mob_fit_key *k = &c->pb->free[j];
		double v = r->value[j];

		if (k->param && !(v >= k->param->typical_lo &&
				  v <= k->param->typical_hi))
			return j;
		if (!k->param && k->extra->in_log && !(v > 1e-6 && v < 1e6))
			return j;
	}
	return -1;
}

/* The key that moved farthest in u from u0. */
static int farthest_key(const gsl_vector *u, const gsl_vector *u0)
{
	int far = 0;
	double most = -1;

	for (size_t j = 0; j < u->size; j++) {
		double d = fabs(gsl_vector_get(u, j) - gsl_vector_get(u0, j));

		if (d > most || isnan(d)) {
			most = isnan(d) ? INFINITY : d;
			far = (int)j;
		}
	}
	return far;
}

/* MOB_FIT_RUNAWAY naming key j, its start and its value at u. */
static int runaway(const fit_ctx *c, const gsl_vector *u, int j,
		   mob_fit_result *r)
{
	const mob_fit_key *k = &c->pb->free[j];

	r->which = j;
	r->from = start_value(c, k);
	r->to = from_u(c, k, gsl_vector_get(u, (size_t)j), c->pb->start.R);
	return MOB_FIT_RUNAWAY;
}

/* The largest move of any key between two weightings, in stderr. */
static double moved(const gsl_vector *a, const gsl_vector *b,
		    const gsl_matrix *cov)
{
	double most = 0;

	for (size_t j = 0; j < a->size; j++) {
		double s = sqrt(gsl_matrix_get(cov, j, j));
		double d = fabs(gsl_vector_get(a, j) - gsl_vector_get(b, j));

		most = fmax(most, s > 0 ? d / s : d > 0 ? INFINITY : 0);
	}
	return most;
}

/* u0 from the start values; MOB_FIT_BAD_START naming the key. */
static int start_point(const fit_ctx *c, gsl_vector *u0, mob_fit_result *r)
{
	for (int j = 0; j < c->pb->nfree; j++) {
		const mob_fit_key *k = &c->pb->free[j];
		double u = to_u(c, k, start_value(c, k));

		if (isnan(u)) {
			r->which = j;
			r->from = start_value(c, k);
			return MOB_FIT_BAD_START;
		}
		gsl_vector_set(u0, (size_t)j, u);
	}
	return MOB_FIT_OK;
}

/* Whether the driver stopped at a minimum: by its tests, or because no
 * step from the start lowers the cost (it returns GSL_EMAXITER with info
 * GSL_ENOPROG then: a reweighting that changed nothing starts there). */
static int converged(int status, int info)
{
	return status == GSL_SUCCESS || status == GSL_ENOPROG ||
	       (status == GSL_EMAXITER && info == GSL_ENOPROG);
}

/* The weightings: solve, reweight from the solution, until it settles. */
static int iterate(fit_ctx *c, gsl_multifit_nlinear_workspace *w,
		   gsl_multifit_nlinear_fdf *fdf, gsl_vector *u,
		   const gsl_vector *u0, gsl_matrix *cov, mob_fit_result *r)
{
	gsl_vector *prev = gsl_vector_alloc(u->size);
	int status = prev ? MOB_FIT_OK : MOB_FIT_NOMEM, settled = 0;

	for (r->reweights = 0; !status && r->reweights < MOB_FIT_MAX_REWEIGHT;) {
		size_t bad;
		int info, gs;

		gsl_vector_memcpy(prev, u);
		if (set_weights(c, u, &bad)) {
			status = r->reweights ? runaway(c, u, farthest_key(u, u0), r)
					      : MOB_FIT_MODEL_FAILED;
			r->point = bad;
			break;
		}
		gsl_multifit_nlinear_init(u, fdf, w);
		gs = gsl_multifit_nlinear_driver(MOB_FIT_MAX_ITER, 1e-10, 1e-10,
						 0.0, NULL, NULL, &info, w);
		r->iterations += gsl_multifit_nlinear_niter(w);
		r->reweights++;
		gsl_vector_memcpy(u, gsl_multifit_nlinear_position(w));
		if (!converged(gs, info)) {
			status = runaway(c, u, farthest_key(u, u0), r);
			break;
		}
		if (covariance(gsl_multifit_nlinear_jac(w), cov, r)) {
			status = MOB_FIT_NOMEM;
			break;
		}
		settled = c->pb->weight == MOB_FIT_W_ERR || is_lsq(c->pb) ||
			  moved(u, prev, cov) < MOB_FIT_SETTLE;
		if (settled)
			break;
	}
	if (!status && !settled)
		status = runaway(c, u, farthest_key(u, prev), r);
	gsl_vector_free(prev);
	return status;
}

static void result_init(const mob_fit_problem *pb, mob_fit_result *r)
{
	memset(r, 0, sizeof *r);
	r->nfree = pb->nfree;
	r->which = -1;
	r->best = pb->start;
	r->scale = 1;
	r->dof = pb->n - (size_t)pb->nfree;
}

static double smallest(const double *y, size_t n)
{
	double m = INFINITY;

	for (size_t i = 0; i < n; i++)
		if (fabs(y[i]) > 0)
			m = fmin(m, fabs(y[i]));
	return isfinite(m) ? m : 1;
}

/* Whether key j is ka or C (either breaks the tie ka = C ks). */
static int frees_ka(const mob_fit_problem *pb)
{
	for (int j = 0; j < pb->nfree; j++) {
		const mob_param_desc *d = pb->free[j].param;

		if (d && (d == mob_param_C() ||
			  mob_param_desc_id(d) == MOB_P_KA))
			return 1;
	}
	return 0;
}

int mob_fit_run(const mob_fit_problem *pb, mob_fit_result *r)
{
	size_t p = (size_t)pb->nfree;
	fit_ctx c = { pb, smallest(pb->y, pb->n), NULL, NULL,
		      isfinite(pb->C) && !frees_ka(pb), gsl_vector_alloc(p),
		      malloc(pb->n * sizeof(double)), gsl_vector_alloc(pb->n),
		      gsl_vector_alloc(p) };
	gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
	gsl_multifit_nlinear_fdf fdf = { residuals, jacobian, NULL, pb->n, p,
					 &c, 0, 0, 0 };
	gsl_multifit_nlinear_workspace *w = NULL;
	gsl_vector *u = gsl_vector_alloc(p), *u0 = gsl_vector_alloc(p);
	gsl_matrix *cov = gsl_matrix_alloc(p, p);
	int status;

	result_init(pb, r);
	c.inv_sigma = malloc(pb->n * sizeof *c.inv_sigma);
	c.q = malloc(pb->n * sizeof *c.q);
	w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, pb->n, p);
	status = u && u0 && cov && c.inv_sigma && c.q && w && c.last_u &&
		 c.last_f && c.f1 && c.u1 ? MOB_FIT_OK : MOB_FIT_NOMEM;
	if (c.last_u)
		gsl_vector_set_all(c.last_u, NAN); /* no residuals seen yet */
	if (!status)
		status = start_point(&c, u0, r);
	if (!status) {
		gsl_vector_memcpy(u, u0);
		status = iterate(&c, w, &fdf, u, u0, cov, r);
	}
	if (!status) {
		double chi2;
		int j;

		gsl_blas_ddot(gsl_multifit_nlinear_residual(w),
			      gsl_multifit_nlinear_residual(w), &chi2);
		r->chi2 = chi2;
		r->support = support(pb, chi2, r->dof);
		if (pb->observed)
			r->observed = observed_covariance(&c, u, cov) == GSL_SUCCESS;
		report(&c, u, cov, r);
		j = runaway_key(&c, r);
		if (j >= 0)
			status = runaway(&c, u, j, r);
	}
	gsl_multifit_nlinear_free(w);
	gsl_vector_free(u);
	gsl_vector_free(u0);
	gsl_matrix_free(cov);
	free(c.inv_sigma);
	free(c.q);
	gsl_vector_free(c.last_u);
	free(c.last_f);
	gsl_vector_free(c.f1);
	gsl_vector_free(c.u1);
	return status;
}

int mob_fit_curve(const mob_fit_problem *pb, const mob_fit_result *r,
		  const double *x, size_t n, double *y)
{
	size_t bad;
	int status = eval_points(pb, &r->best, x, n, y, &bad);

	for (size_t i = 0; i < n; i++)
		y[i] = r->scale * y[i] + r->noise;
	return status;
}

/* The periodogram of v[0..m) into *f, *y without the Nyquist point. */
static int raw_periodogram(const double *v, size_t m, double dt, double **f,
			   double **y, size_t *np)
{
	mob_psd_opts o = { dt, 1, MOB_WINDOW_NONE, 0, 1 };
	size_t all = mob_estimate_psd_points(m, 1), k = (m - 1) / 2;
	mob_est_point *pt = malloc(all * sizeof *pt);

	*f = malloc(k * sizeof **f);
	*y = malloc(k * sizeof **y);
	if (!pt || !*f || !*y || mob_estimate_psd(v, m, &o, pt)) {
		free(pt);
		free(*f);
		free(*y);
		return -1;
	}
	for (size_t i = 0; i < k; i++) {
		(*f)[i] = pt[i].x;
		(*y)[i] = pt[i].val;
	}
	*np = k;
	free(pt);
	return 0;
}

int mob_fit_traj_points(const double *x, size_t n, double dt,
			int increments, double **f, double **y, size_t *np)
{
	size_t m = increments ? n - 1 : n;
	double *d;
	int status;

	*f = *y = NULL;
	if (n < 4)
		return -1;
	if (!increments)
		return raw_periodogram(x, m, dt, f, y, np);
	d = malloc(m * sizeof *d);
	if (!d)
		return -1;
	for (size_t k = 0; k < m; k++)
		d[k] = x[k + 1] - x[k];
	status = raw_periodogram(d, m, dt, f, y, np);
	free(d);
	return status;
}
