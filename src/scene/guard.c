/* guard.c - refuses a request whose mobility has a real part <= 0 where
 * it is evaluated (guard.h). */
#include <math.h>
#include <stdio.h>
#include <gsl/gsl_errno.h>
#include "bulk.h"
#include "guard.h"
#include "exact.h"
#include "order.h"
#include "quantity.h"
#include "wall_exact.h"

#define GUARD_PER_DECADE 10
/* the grid of a time-domain request spans the set's features (rates
 * 1/T) from this factor below the slowest to this factor above the
 * fastest; beyond, Re mu tends to its limits (the hard wall's 1 + c R/z0
 * below, the bulk's 0+ above) without a turn */
#define GUARD_MARGIN 1e4

static const char *dir_word(mob_dir dir)
{
	return dir == MOB_PAR ? "parallel" : "perpendicular";
}

/* What holds where first order fails: the exact hard wall. */
static void what_holds(char *buf, size_t n, mob_dir dir)
{
	snprintf(buf, n,
		 "the first-order theory fails there, the exact hard wall holds (wall %s z0=..., from z0 = %gR)",
		 dir == MOB_PAR ? "par" : "perp", MOB_WALL_EXACT_H_MIN);
}

/* Appends to msg (used characters of n) one "order=K V" item, the
 * first (named 0) saying what V is. */
static int add_order_item(char *msg, size_t n, int used, int named,
			  const char *order, double m)
{
	if (used < 0 || (size_t)used >= n)
		return used;
	return used + snprintf(msg + used, n - (size_t)used,
			       named ? ", order=%s %.4g"
				     : "; order=%s gives %.4g at zero frequency",
			       order, m);
}

/* Appends the orders other than the request's whose mobility at zero
 * frequency is positive (for them the least over every frequency,
 * guard.h), with that value, for a steady command that takes order=:
 * the expansions, then order=exact where the quantity takes it and the
 * solver reaches z0/R. */
static void orders_that_hold(const mob_params *p, const mob_request *rq,
			     char *msg, size_t n, int used)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);
	int asked = mob_model_order(rq->model), named = 0;
	char name[4];

	if (!(qd->options & MOB_QOPT_ORDER) || mob_model_has_inertia(rq->model))
		return;
	for (int order = 1; order <= MOB_ORDER_MAX; order += 2) {
		double m = mob_model_wall_mobility(p, rq->dir,
				mob_model_with_order(rq->model, order));

		snprintf(name, sizeof name, "%d", order);
		if (order != asked && m > 0)
			used = add_order_item(msg, n, used, named++, name, m);
	}
	if ((qd->options & MOB_QOPT_EXACT) && !mob_model_is_exact(rq->model) &&
	    p->z0 / p->R >= MOB_EXACT_H_MIN * (1 - 4 * MOB_EPS))
		add_order_item(msg, n, used, named, "exact",
			       mob_model_wall_mobility(p, rq->dir,
						       MOB_STEADY_EXACT));
}

/* The mobility of the request's order at zero frequency must be
 * positive. */
static int zero_frequency_holds(const mob_params *p, const mob_request *rq,
				const char *where, char *msg, size_t n)
{
	mob_dir dir = rq->dir;
	int order = mob_model_order(rq->model), used;
	double m0 = mob_model_wall_mobility(p, dir, rq->model);
	double c = -mob_wall_coefficient(dir);

	if (m0 > 0)
		return GSL_SUCCESS;
	if (order > 1)
		used = snprintf(msg, n,
			 "R/z0 = %.4g%s is too large for order=%d: the %s mobility at zero frequency is %.4g, not positive; the exact hard wall holds there (wall %s z0=..., from z0 = %gR)",
			 mob_ratio(p), where, order, dir_word(dir), m0,
			 dir == MOB_PAR ? "par" : "perp", MOB_WALL_EXACT_H_MIN);
	else
		used = snprintf(msg, n,
		 "R/z0 = %.4g%s is too large for the first-order theory: the %s mobility 1 - %g R/z0 = %.4g is not positive (z0 must exceed %g R); the exact hard wall holds there (wall %s z0=..., from z0 = %gR)",
		 mob_ratio(p), where, dir_word(dir), c, m0, c,
		 dir == MOB_PAR ? "par" : "perp", MOB_WALL_EXACT_H_MIN);
	orders_that_hold(p, rq, msg, n, used);
	return GSL_EDOM;
}

/* Re mu/mu0 of the model at omega, and its ratio to the bulk's Re
 * mu/mu0 (the part of the bulk's dissipation the membrane leaves; the
 * value itself where the bulk's is not positive: bulk=paper). */
static int re_mobility(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, double *re, double *rel)
{
	mob_mobility m;
	int status = mob_model_mobility(p, dir, omega, model, &m);
	double bulk;

	if (status)
		return status;
	*re = creal(mob_model_mobility_ratio_e(&m).val);
	bulk = creal(m.bulk_ratio.val);
	*rel = bulk > 0 ? *re / bulk : *re;
	if (bulk == 0 && *re == 0) /* both underflowed (f ~ 1e300 Hz): no */
		*rel = INFINITY;   /* sign to judge, nothing failed */
	return GSL_SUCCESS;
}

/* Widens [*lo, *hi] to hold the rate 1/T when T is finite and > 0. */
static void add_rate(double T, double *lo, double *hi)
{
	if (T > 0 && isfinite(T)) {
		*lo = fmin(*lo, 1 / T);
		*hi = fmax(*hi, 1 / T);
	}
}

/* The angular frequencies where the set's mobility has its features:
 * the membrane's times, the bulk's and the time over which vorticity
 * diffuses across z0 (sigma = 1). */
static void feature_span(const mob_params *p, mob_model_kind model,
			 double *lo, double *hi)
{
	mob_bulk_times bt = mob_bulk_times_of(p);

	*lo = INFINITY;
	*hi = 0;
	add_rate(mob_T_s(p), lo, hi);
	add_rate(mob_T_l(p), lo, hi);
	add_rate(mob_T_b(p), lo, hi);
	add_rate(bt.tau_f, lo, hi);
	add_rate(bt.tau_m, lo, hi);
	add_rate(p->rho * p->z0 * p->z0 / p->eta, lo, hi);
	*lo /= GUARD_MARGIN;
	*hi = fmin(*hi * GUARD_MARGIN, mob_model_highest_omega(p, model));
}

/* The least of Re mu/mu0 relative to the bulk's seen so far (rel),
 * with Re mu/mu0 itself there and where. */
typedef struct least_seen {
	double rel, re, omega;
} least_seen;

static int look_at(const mob_params *p, mob_dir dir, mob_model_kind model,
		   double omega, least_seen *l)
{
	double re, rel;
	int status = re_mobility(p, dir, omega, model, &re, &rel);

	if (status)
		return status;
	if (rel < l->rel)
		*l = (least_seen){ rel, re, omega };
	return GSL_SUCCESS;
}

/* Re mu/mu0 on a log grid over [lo, hi] (both > 0). */
static int look_on_grid(const mob_params *p, mob_dir dir, mob_model_kind model,
			double lo, double hi, least_seen *l)
{
	long m = (long)ceil(GUARD_PER_DECADE * log10(hi / lo));
	int status = GSL_SUCCESS;

	if (!(lo > 0) || !(hi >= lo))
		return GSL_SUCCESS;
	if (m < 1)
		m = 1;
#pragma omp parallel for schedule(dynamic, 4) reduction(| : status)
	for (long i = 0; i <= m; i++) {
		double omega = i == m ? hi : lo * pow(hi / lo, (double)i / m);
		least_seen one = { INFINITY, INFINITY, 0 };

		status |= look_at(p, dir, model, omega, &one);
#pragma omp critical(mob_guard)
		if (one.rel < l->rel)
			*l = one;
	}
	return status ? GSL_EFAILED : GSL_SUCCESS;
}

int mob_guard_least(const mob_params *p, mob_dir dir, mob_model_kind model,
		    double *least, double *omega)
{
	double m0 = mob_model_wall_mobility(p, dir, model); /* its order */
	least_seen l = { m0, m0, 0 };
	double lo, hi;
	int status = GSL_SUCCESS;

	if (mob_model_is_exact(model)) {	/* steady: the exact wall at 0 */
		if (!(p->z0 / p->R >= MOB_EXACT_H_MIN * (1 - 4 * MOB_EPS)))
			return GSL_EDOM;
		l.re = l.rel = mob_model_wall_mobility(p, dir, model);
	}

	if (mob_model_has_inertia(model)) {
		feature_span(p, model, &lo, &hi);
		status = look_on_grid(p, dir, model, lo, hi, &l);
	}
	*least = l.rel;
	*omega = l.omega;
	return status;
}

/* The angular frequency of a frequency table's x. */
static double omega_of(const mob_params *p, mob_xaxis axis, double x)
{
	switch (axis) {
	case MOB_AX_OMEGA: return x;
	case MOB_AX_BETA: return mob_omega_from_beta(p, x);
	case MOB_AX_BETAB: return mob_omega_from_beta_b(p, x);
	default: return 2 * M_PI * x;
	}
}

static int is_frequency_axis(mob_xaxis axis)
{
	return axis == MOB_AX_F || axis == MOB_AX_OMEGA || axis == MOB_AX_BETA ||
	       axis == MOB_AX_BETAB;
}

/* Re mu/mu0 at a frequency table's points, or on a grid over a range of
 * more than MOB_GUARD_MAX_POINTS. */
static int look_at_points(const mob_params *p, const mob_request *rq,
			  least_seen *l)
{
	double a = omega_of(p, rq->axis, rq->range.lo);
	double b = omega_of(p, rq->axis, rq->range.hi);
	int status = GSL_SUCCESS;

	if (rq->range.n > MOB_GUARD_MAX_POINTS && !rq->range.x)
		return look_on_grid(p, rq->dir, rq->model, fmin(a, b),
				    fmax(a, b), l);
	for (long i = 0; i < rq->range.n && !status; i++)
		status = look_at(p, rq->dir, rq->model,
				 omega_of(p, rq->axis, mob_range_at(&rq->range, i)),
				 l);
	return status;
}

/* The model whose positivity a request needs: its own, but the exact
 * bulk for the time domain of bulk=paper (guard.h). */
static mob_model_kind guarded_model(const mob_request *rq, int frequency)
{
	if (!frequency && mob_model_paper_bulk(rq->model))
		return MOB_UNSTEADY;
	return rq->model;
}

static int inertia_holds(const mob_params *p, const mob_request *rq,
			 const char *where, char *msg, size_t n)
{
	int frequency = is_frequency_axis(rq->axis);
	mob_model_kind model = guarded_model(rq, frequency);
	least_seen l = { INFINITY, INFINITY, 0 };
	mob_request at = *rq;
	char holds[160];
	int status;

	at.model = model;
	if (frequency) {
		status = look_at_points(p, &at, &l);
	} else {
		double lo, hi;

		feature_span(p, model, &lo, &hi);
		status = look_on_grid(p, rq->dir, model, lo, hi, &l);
	}
	if (status) /* the rows meet the failure and name it */
		return GSL_SUCCESS;
	if (l.rel > 0)
		return GSL_SUCCESS;
	if (mob_model_paper_bulk(model))
		snprintf(holds, sizeof holds,
			 "the paper's bulk exp(-R lambda sqrt(i)) is not passive there, bulk=exact (the default) is");
	else
		what_holds(holds, sizeof holds, rq->dir);
	snprintf(msg, n,
		 "R/z0 = %.4g%s: the %s mobility with fluid inertia has Re mu/mu0 = %.4g, not positive, at f = %.4g Hz: %s",
		 mob_ratio(p), where, dir_word(rq->dir), l.re,
		 l.omega / (2 * M_PI), holds);
	return GSL_EDOM;
}

/* One set: the zero-frequency value, then with inertia the frequencies
 * the request evaluates (not at order=exact: guard.h). */
static int set_holds(const mob_params *p, const mob_request *rq,
		     const char *where, char *msg, size_t n)
{
	if (zero_frequency_holds(p, rq, where, msg, n))
		return GSL_EDOM;
	if (!mob_model_has_inertia(rq->model) || mob_model_is_exact(rq->model))
		return GSL_SUCCESS;
	return inertia_holds(p, rq, where, msg, n);
}

/* Every point of a scan with inertia; the ends of a steady one. */
static int scan_holds(const mob_params *p, const mob_request *rq, char *msg,
		      size_t n)
{
	int inertia = mob_model_has_inertia(rq->model);
	long npts = inertia ? rq->range.n : 2;

	for (long i = 0; i < npts; i++) {
		mob_params q = *p;
		double x = inertia ? mob_range_at(&rq->range, i)
			   : i == 0 ? rq->range.lo : rq->range.hi;
		char where[80];

		mob_params_scan_set(&q, rq->scan, x);
		if (mob_params_check(&q, NULL))
			continue;	/* the row names the bad parameter */
		snprintf(where, sizeof where, " at %s = %.4g of the scan",
			 rq->scan->name, x);
		if (set_holds(&q, rq, where, msg, n))
			return GSL_EDOM;
	}
	return GSL_SUCCESS;
}

int mob_guard_check(const mob_params *p, const mob_request *rq, char *msg,
		    size_t n)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);

	if (!qd->needs_positive_mobility)
		return GSL_SUCCESS;
	if (rq->scan)
		return scan_holds(p, rq, msg, n);
	return set_holds(p, rq, "", msg, n);
}
