/* derived.c - T_D and the minimum local exponent, by one-dimensional root
 * finding and minimisation in log t (GSL's Brent solvers). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>
#include "derived.h"
#include "exact.h"

typedef struct msd_ctx {
	const mob_params *p;
	mob_dir dir;
	mob_bending_kind bending;
	mob_model_kind model;
	mob_exact_cache *cache; /* order=exact: the set's table (exact.h) */
	int status;      /* first failure seen inside a GSL callback */
	mob_result last; /* the quantity at the last evaluation */
} msd_ctx;

static mob_msd eval_msd(msd_ctx *c, double log_t)
{
	mob_msd m = { 0 };
	int status = mob_model_msd_cached(c->p, c->dir, exp(log_t), c->bending,
					  c->model, c->cache, &m);

	if (status && !c->status)
		c->status = status;
	return m;
}

/* log(MSD/R^2): zero at T_D, increasing in t. */
static double td_residual(double log_t, void *vctx)
{
	msd_ctx *c = vctx;
	mob_msd m = eval_msd(c, log_t);

	c->last.val = m.msd;
	c->last.err = m.err;
	return log(m.msd / (c->p->R * c->p->R));
}

/* Moves the upper end of the bracket out until the MSD there reaches
 * R^2 (at most a factor e^8 in t); 0 when it does. */
static int widen_upper(msd_ctx *c, double *hi)
{
	for (int k = 0; k < 16 && td_residual(*hi, c) < 0 && !c->status; k++)
		*hi += 0.5;
	return td_residual(*hi, c) < 0;
}

/* The root lies between the bulk time and the time at the strongest
 * slow-down: at first order the hard wall's (the membrane never slows
 * more); beyond it the wall of the request's order, from which the
 * bracket widens where the eps^3 and eps^4 terms, with their own time
 * scales and signs, let the membrane slow more for a while.  First
 * order's wall would refuse T_D where it is not positive (z0 <= 9R/8,
 * perp) but the order's wall is. */
int mob_derived_td_cached(const mob_params *p, mob_dir dir,
			  mob_bending_kind bending, mob_model_kind model,
			  mob_exact_cache *cache, mob_td_result *out)
{
	double td_bulk = p->R * p->R / (2 * mob_D0(p));
	double wall = mob_model_wall_mobility(p, dir, model);
	msd_ctx c = { p, dir, bending, model, cache, 0, { 0, 0 } };
	gsl_function f = { td_residual, &c };
	gsl_root_fsolver *s;
	double lo, hi, root = 0, slope;
	int status, iter = 0;

	if (wall <= 0)
		return GSL_EDOM;
	lo = log(td_bulk) - 1e-3;
	hi = log(td_bulk / wall) + 1e-3;
	if (mob_model_has_inertia(model)) /* inertia can delay the bulk time */
		lo -= 1, hi += 1;
	if (td_residual(lo, &c) > 0 || widen_upper(&c, &hi))
		return c.status ? c.status : GSL_EDOM;
	s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
	if (!s)
		return GSL_ENOMEM;
	gsl_root_fsolver_set(s, &f, lo, hi);
	do {
		status = gsl_root_fsolver_iterate(s);
		root = gsl_root_fsolver_root(s);
		lo = gsl_root_fsolver_x_lower(s);
		hi = gsl_root_fsolver_x_upper(s);
		if (!status)
			status = gsl_root_test_interval(lo, hi, 0, 1e-14);
	} while (status == GSL_CONTINUE && ++iter < 200 && !c.status);
	gsl_root_fsolver_free(s);
	if (c.status)
		return c.status;
	if (status)
		return status;
	td_residual(root, &c);
	/* error in log t from the MSD's relative error over the log slope,
	 * which is alpha (>= ~0.5 in this theory), plus the bracket width */
	slope = 0.5;
	out->td.val = exp(root);
	out->td.err = out->td.val *
		      (c.last.err / fabs(c.last.val) / slope + (hi - lo));
	out->td_bulk = td_bulk;
	out->ratio = out->td.val / td_bulk;
	return GSL_SUCCESS;
}

static double alpha_at(double log_t, void *vctx)
{
	msd_ctx *c = vctx;
	mob_msd m = eval_msd(c, log_t);

	c->last = m.alpha;
	return m.alpha.val;
}

/* The log-time window where the membrane acts: six decades either side of
 * its finite time scales (a default window when it has none).  With fluid
 * inertia it starts no earlier than tau_f = rho R^2/eta: below, the MSD is
 * in its inertial regime (alpha > 1, up to 2 for the exact bulk's
 * ballistic kB T t^2/m; with bulk=paper, which has no mass, growing as
 * tau_f/(4 t), and below ~tau_f/50 the MSD is the membrane's negative t^4
 * term, where alpha crosses a pole and means nothing). */
static void time_window(const mob_params *p, mob_model_kind model,
			double *lo, double *hi)
{
	double T[3] = { mob_T_s(p), mob_T_l(p), mob_T_b(p) };
	double tmin = INFINITY, tmax = 0;

	for (int i = 0; i < 3; i++) {
		if (T[i] > 0 && isfinite(T[i])) {
			tmin = fmin(tmin, T[i]);
			tmax = fmax(tmax, T[i]);
		}
	}
	if (tmax == 0)
		tmin = tmax = 1e-4;
	*lo = log(tmin) - 6 * M_LN10;
	*hi = log(tmax) + 6 * M_LN10;
	if (mob_model_has_inertia(model) && p->rho > 0) {
		double tau_f = p->rho * p->R * p->R / p->eta;

		*lo = fmax(*lo, log(tau_f));
		*hi = fmax(*hi, *lo + 2 * M_LN10);
	}
}

#define MINALPHA_GRID 97
/* The unsteady MSD costs ~50 ms a point (an FDT integral of quadratures):
 * a coarser start, ~3 points a decade (alpha's features are a decade or
 * more wide), Brent does the rest. */
#define MINALPHA_GRID_UNSTEADY 33

int mob_derived_minalpha_cached(const mob_params *p, mob_dir dir,
				mob_bending_kind bending, mob_model_kind model,
				mob_exact_cache *cache, mob_minalpha *out)
{
	msd_ctx c = { p, dir, bending, model, cache, 0, { 0, 0 } };
	gsl_function f = { alpha_at, &c };
	gsl_min_fminimizer *s;
	double lo, hi, step, x[MINALPHA_GRID], a[MINALPHA_GRID];
	double ea[MINALPHA_GRID];
	double curv, tol_x;
	int imin = 0, status, iter = 0;
	int n = mob_model_has_inertia(model) ? MINALPHA_GRID_UNSTEADY
					     : MINALPHA_GRID;

	time_window(p, model, &lo, &hi);
	step = (hi - lo) / (n - 1);
	for (int i = 0; i < n; i++) {
		x[i] = lo + i * step;
		a[i] = alpha_at(x[i], &c);
		ea[i] = c.last.err;
		if (a[i] < a[imin])
			imin = i;
	}
	if (c.status)
		return c.status;
	if (imin == 0 || imin == n - 1 ||
	    !(a[imin] < a[imin - 1] && a[imin] < a[imin + 1])) {
		/* flat (no membrane effect) or monotone: report the grid's */
		out->alpha.val = a[imin];
		out->alpha.err = c.last.err;
		out->t = exp(x[imin]);
		return GSL_SUCCESS;
	}
	/* alpha is quadratic near its minimum: a bracket of width w costs at
	 * most curv w^2/8, so a bracket narrower than sqrt(8 err/curv) (err
	 * of one alpha) gains nothing; Brent cannot get there through the
	 * noise of alpha anyway */
	curv = (a[imin + 1] - 2 * a[imin] + a[imin - 1]) / (step * step);
	tol_x = fmax(1e-7, sqrt(8 * ea[imin] / fabs(curv)));
	s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
	if (!s)
		return GSL_ENOMEM;
	status = gsl_min_fminimizer_set_with_values(s, &f, x[imin], a[imin],
						    x[imin - 1], a[imin - 1],
						    x[imin + 1], a[imin + 1]);
	while (!status) {
		status = gsl_min_fminimizer_iterate(s);
		if (status || c.status)
			break;
		status = gsl_min_test_interval(
			gsl_min_fminimizer_x_lower(s),
			gsl_min_fminimizer_x_upper(s), tol_x, 0);
		if (status == GSL_CONTINUE && ++iter < 200)
			status = 0;
		else
			break;
	}
	if (status == GSL_SUCCESS || status == GSL_CONTINUE) {
		double xm = gsl_min_fminimizer_x_minimum(s);
		double width = gsl_min_fminimizer_x_upper(s) -
			       gsl_min_fminimizer_x_lower(s);
		double am = alpha_at(xm, &c);

		out->alpha.val = am;
		out->alpha.err = c.last.err + fabs(curv) * width * width / 8;
		out->t = exp(xm);
		status = GSL_SUCCESS;
	}
	gsl_min_fminimizer_free(s);
	return c.status ? c.status : status;
}

/* Without the caller's cache, order=exact keeps the set's table for the
 * one search (it evaluates the MSD ~100 times). */
int mob_derived_td(const mob_params *p, mob_dir dir, mob_bending_kind bending,
		   mob_model_kind model, mob_td_result *out)
{
	mob_exact_cache *cache = NULL;
	int status;

	if (mob_model_is_exact(model) && mob_exact_cache_new(&cache))
		return GSL_ENOMEM;
	status = mob_derived_td_cached(p, dir, bending, model, cache, out);
	mob_exact_cache_free(cache);
	return status;
}

int mob_derived_minalpha(const mob_params *p, mob_dir dir,
			 mob_bending_kind bending, mob_model_kind model,
			 mob_minalpha *out)
{
	mob_exact_cache *cache = NULL;
	int status;

	if (mob_model_is_exact(model) && mob_exact_cache_new(&cache))
		return GSL_ENOMEM;
	status = mob_derived_minalpha_cached(p, dir, bending, model, cache,
					     out);
	mob_exact_cache_free(cache);
	return status;
}
