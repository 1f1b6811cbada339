/* fit.h - nonlinear least squares of the theory to data: free parameters
 * of a set (rows of the parameter table, params.h) and the extra keys of
 * the data (an amplitude `scale`, an additive `noise` floor), fitted with
 * GSL's trust-region solver (gsl_multifit_nlinear_trust, Levenberg-
 * Marquardt steps).  Numerics only: nothing here prints or reads files
 * (the shell's `fit` does).
 *
 * Model: y(x) = scale * Q(x; p) + noise, Q a row of the model table
 * (psd: S(omega = 2 pi f), two-sided, m^2 s, as the psd command, or
 * P(f) = 2 S in m^2/Hz, as estimate psd sided=one, see mob_fit_spectrum; msd:
 * the steady MSD with exact bending, m^2, as the msd command).
 *
 * Coordinates: a positive parameter is fitted as u = log v (z0 as
 * log(z0 - R), so that it stays above R), noise as itself in units of
 * the smallest y (so that the solver's steps are of order one).  The
 * stated stderr is the delta method's v * stderr(u) (noise: its own);
 * lo95/hi95 are u -+ 1.96 stderr(u) mapped back, so a log parameter's
 * interval is asymmetric and never crosses 0.
 *
 * Weights:
 *  - MOB_FIT_W_ERR: sigma_i = err_i, absolute (not rescaled by chi2/dof).
 *  - MOB_FIT_W_COUNT: a blocked spectrum, each y the mean of n_i raw
 *    periodogram points (Berg-Soerensen & Flyvbjerg, Rev. Sci. Instrum.
 *    75, 594 (2004)): sigma_i = y_theory(x_i)/sqrt(n_i) at the current
 *    fit, refitted with the new weights until no parameter moves by more
 *    than MOB_FIT_SETTLE of its stderr.  The fixed point is the maximum
 *    of the Gamma(n_i, y_i/n_i) likelihood (its score is the weighted
 *    normal equations with these sigma), so the estimate has no
 *    first-order bias, unlike weights taken from the data.
 *  - like=lsq (MOB_FIT_LIKE_LSQ) for a blocked spectrum instead: BSF's
 *    least squares, chi2 = sum n_i (1 - y_i/y_theory(x_i))^2 minimized
 *    with the theory in the denominator varied too, in one pass.  Its
 *    estimate of an amplitude is biased by a factor 1 + 1/n (for
 *    y = a S g, g ~ Gamma(n, 1/n): a = <g^2>/<g> = 1 + 1/n); the Gamma
 *    likelihood's is not.
 * Aliasing: with fs > 0 (psd only) the theory is the spectrum folded by
 * sampling at dt = 1/fs (alias.h), S_d(omega) = sum_m S(omega + 2 pi m fs),
 * which is what a periodogram of samples estimates; every x must then be
 * at most fs/2.
 * The covariance is the inverse of J^T J (J the weighted Jacobian of the
 * residuals in u, forward differences of step sqrt(eps) max(|u|, 1)) at
 * the fixed point: for MOB_FIT_W_COUNT, the inverse Fisher information
 * of that likelihood; with `observed` set, the inverse of the observed
 * information of the Gamma likelihood, the Hessian of
 *     -log L = sum_i n_i (log q_i + y_i/q_i),  q_i the model at x_i,
 * which is sum n_i [(1 - y_i/q_i) g_i'' + (y_i/q_i) g_i' g_i'^T] in
 * g_i = log q_i, differentiated in u by central differences of step
 * MOB_FIT_HSTEP (with n_i = 1 this is the Whittle likelihood of a raw
 * periodogram, fit traj). */
#ifndef MOB_FIT_H
#define MOB_FIT_H

#include <stddef.h>
#include "params.h"
#include "result.h"

#define MOB_FIT_MAX_FREE 8
#define MOB_FIT_SETTLE 1e-3   /* reweighting stops: moves < this x stderr */
#define MOB_FIT_MAX_REWEIGHT 30
#define MOB_FIT_MAX_ITER 200  /* trust-region iterations per weighting */
#define MOB_FIT_SINGULAR 1e8  /* condition number of the scaled J^T J */

#define MOB_FIT_HSTEP 1e-3    /* the observed information's step in u */

typedef enum mob_fit_weight { MOB_FIT_W_ERR, MOB_FIT_W_COUNT } mob_fit_weight;

/* What the data of a spectrum are: S(omega) (two-sided, m^2 s, as the
 * psd command), P(f) = 2 S (one-sided, m^2/Hz), or the two-sided
 * spectrum of the increments x_{k+1} - x_k of a free particle sampled at
 * dt = 1/fs, 4 sin^2(pi f dt) S_d(f) with S_d the fold of the free S (K
 * = 0; fs required). */
typedef enum mob_fit_spectrum {
	MOB_FIT_TWO_SIDED = 0, MOB_FIT_ONE_SIDED, MOB_FIT_INCREMENTS
} mob_fit_spectrum;

/* The likelihood of a blocked spectrum (MOB_FIT_W_COUNT). */
typedef enum mob_fit_like { MOB_FIT_LIKE_GAMMA = 0, MOB_FIT_LIKE_LSQ } mob_fit_like;

/* A quantity the fit can compare with data: y = Q(x; p) at one point
 * (GSL status; K is p->K), and how its data are usually weighted. */
typedef struct mob_fit_model {
	const char *name;        /* "psd" */
	const char *x_name;      /* "f" */
	mob_dim x_dim;
	const char *y_name;      /* "psd" */
	const char *y_unit;      /* "m^2.s" */
	const char *y_positive;  /* the rule for y: "must be > 0 (a power ...)" */
	const char *weight_col;  /* the column weights come from by default
				    (as estimate writes it): "n" or "err" */
	mob_fit_weight weight;   /* what that column holds */
	const char *note;        /* a caveat the output states, or NULL */
	int (*eval)(const mob_params *p, mob_dir dir, double x, double *y);
	/* y[0..n) at x[0..n) folded by sampling at 1/fs (alias.h), *bad the
	 * point where it failed; NULL: the quantity does not fold */
	int (*fold)(const mob_params *p, mob_dir dir, double fs,
		    const double *x, size_t n, double *y, size_t *bad);
} mob_fit_model;

const mob_fit_model *mob_fit_model_find(const char *name);
/* The names, ", "-separated. */
void mob_fit_model_names(char *buf, size_t n);

/* A free key that is not a parameter of the set. */
typedef enum mob_fit_extra_id { MOB_FIT_SCALE, MOB_FIT_NOISE } mob_fit_extra_id;

typedef struct mob_fit_extra {
	const char *name;        /* "scale" */
	mob_fit_extra_id id;
	int in_log;              /* fitted as log v (v > 0) */
	double start;            /* its value before the fit */
	const char *help;
} mob_fit_extra;

const mob_fit_extra *mob_fit_extras(int *n);
const mob_fit_extra *mob_fit_extra_find(const char *name, size_t len);

/* One free key: a parameter row (C included) or an extra row. */
typedef struct mob_fit_key {
	const mob_param_desc *param;
	const mob_fit_extra *extra;
} mob_fit_key;

const char *mob_fit_key_name(const mob_fit_key *k);

typedef struct mob_fit_problem {
	const mob_fit_model *model;
	mob_dir dir;
	mob_params start;        /* the set the fit starts from */
	double C;                /* ka = C ks is kept when C is finite and
				    neither ka nor C is free (the set's C);
				    NAN: ka stays as it is */
	int nfree;
	mob_fit_key free[MOB_FIT_MAX_FREE];
	const double *x, *y;     /* n points */
	const double *w;         /* err_i (W_ERR) or n_i (W_COUNT) */
	mob_fit_weight weight;
	size_t n;
	double fs;               /* > 0: fold the theory (model->fold) */
	mob_fit_like like;       /* MOB_FIT_W_COUNT: gamma (default) or lsq */
	int observed;            /* covariance from the observed information */
	mob_fit_spectrum spectrum; /* psd: what y is */
} mob_fit_problem;

typedef enum mob_fit_status {
	MOB_FIT_OK = 0,
	MOB_FIT_BAD_START,       /* free key `which` cannot be fitted from its
				    start value (0, inf: not in log) */
	MOB_FIT_MODEL_FAILED,    /* the theory fails at the start, point `point` */
	MOB_FIT_RUNAWAY,         /* no convergence: key `which` ran away */
	MOB_FIT_NOMEM
} mob_fit_status;

typedef struct mob_fit_result {
	int nfree;
	double value[MOB_FIT_MAX_FREE], stderr_[MOB_FIT_MAX_FREE];
	double lo95[MOB_FIT_MAX_FREE], hi95[MOB_FIT_MAX_FREE];
	double corr[MOB_FIT_MAX_FREE][MOB_FIT_MAX_FREE];
	double chi2, support;    /* support = P(chi2_dof > chi2) */
	size_t dof;
	double cond;             /* condition number of the scaled J^T J */
	int weak[MOB_FIT_MAX_FREE]; /* near singular: the keys that make up
				       the least determined direction */
	int reweights;           /* weightings done (1 for W_ERR) */
	int observed;            /* cov is the observed information's inverse
				    (0 with pb->observed: it was not positive
				    definite, cov is the expected one's) */
	size_t iterations;       /* trust-region iterations, all weightings */
	mob_params best;         /* start with the fitted parameters */
	double scale, noise;
	/* on failure */
	int which;               /* the key at fault, or -1 */
	size_t point;            /* MOB_FIT_MODEL_FAILED */
	double from, to;         /* MOB_FIT_RUNAWAY: its start and last value */
} mob_fit_result;

/* Fits pb (n > nfree points, finite; y > 0 and w > 0 checked by the
 * caller) and fills r.  Returns a mob_fit_status. */
int mob_fit_run(const mob_fit_problem *pb, mob_fit_result *r);

/* The points of fit traj: the raw two-sided periodogram (estimate.h,
 * blocks of 1) of the positions x[0..n) of a trapped bead, or of the
 * increments x_{k+1} - x_k of a free one, at f_k = k/(m dt), k = 1 ..
 * (m - 1)/2 for the m samples transformed (the Nyquist point of an even
 * m is left out: its two-sided estimate has mean S_d/2 and one degree of
 * freedom, not two).  Each is exponential about its mean (Gamma of shape
 * 1): with n_i = 1, MOB_FIT_W_COUNT is the Whittle likelihood.  *f and
 * *y malloc'd (n_i = 1 is for the caller); 0, or -1 (too short, out of
 * memory). */
int mob_fit_traj_points(const double *x, size_t n, double dt,
			int increments, double **f, double **y, size_t *np);

/* The fitted curve at x[0..n): scale * Q(x; best) + noise, folded when
 * pb->fs > 0.  A GSL status. */
int mob_fit_curve(const mob_fit_problem *pb, const mob_fit_result *r,
		  const double *x, size_t n, double *y);

#endif
