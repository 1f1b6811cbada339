/* exact_inertia.c - the time domain of the exact solver with fluid
 * inertia (exact_unsteady.h, stage 4: mob_exact_inertia_table). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "exact_unsteady.h"
#include "fdt.h"

/* Chebyshev nodes per decade of the inertial difference: d is smooth on
 * the scale of a decade (its features are the membrane's rates and the
 * viscous rate sigma ~ 1) and each node costs a solve of 5-70 ms; 12
 * leave tail coefficients of ~1e-11 (the table's err). */
#define NC_INERTIA 12
/* verify's reference table: other nodes (and the solvers' reference
 * routes) */
#define NC_INERTIA_REFERENCE 16
/* Below the slowest membrane rate d approaches 0 as a power of omega;
 * the table reaches this many decades below it, and at least
 * SIGMA_DECADES decades of omega below sigma = 10. */
#define DECADES_BELOW_RATES 5
#define SIGMA_DECADES 10
/* Where |Re Delta mu_u| is sampled for the tail's bound: the last
 * TAIL_DECADES of the table, at TAIL_SAMPLES + 1 points. */
#define TAIL_DECADES 0.25
#define TAIL_SAMPLES 16

/* What inertia_value reads: the set, its direction, the part whose
 * kernels alone are kept (NULL: the whole membrane), the steady
 * solver's projections and the unsteady solver's polar rules. */
typedef struct inertia_ctx {
	const mob_params *p;
	mob_dir dir;
	const char *part;
	double h, rp;
	int reference;		/* both solvers' reference routes (L + 8) */
	mob_exact_ctx c;
	mob_exact_unsteady_geom *ug;
} inertia_ctx;

/* Re d = Re (Delta mu_u - Delta mu_s)/mu0 at omega, err the two solvers'
 * (mob_exact_table_fill's f). */
static int inertia_value(double omega, const void *vctx, double *re,
			 double *err)
{
	const inertia_ctx *c = vctx;
	mob_exact_kernels k;
	mob_cresult u, s;
	double lambda = mob_sigma(c->p, omega) / c->h;
	int status;

	mob_exact_kernels_at(c->p, omega, &k);
	status = mob_exact_kernels_select_part(c->p, c->part, &k);
	if (status)
		return status;
	status = mob_exact_unsteady_delta_geom_e(c->ug, lambda, c->rp, 1, &k, &u);
	if (!status)
		status = mob_exact_delta_e(&c->c, &k, &s);
	if (status)
		return status;
	*re = creal(u.val) - creal(s.val);
	*err = u.err_re + s.err_re;
	return GSL_SUCCESS;
}

/* The steady part: the table's value and err, or the constant of a set
 * without time scales. */
static double steady_re(const mob_exact_inertia_table *t, double omega,
			double *err)
{
	if (!t->steady.coef) {
		*err = t->steady_err;
		return t->steady_re;
	}
	*err = t->steady.err;
	return mob_exact_table_re(&t->steady, omega);
}

static double steady_slope(const mob_exact_inertia_table *t, double omega,
			   double *err)
{
	if (!t->steady.coef) {
		*err = 0;
		return 0;
	}
	*err = t->steady.slope_err;
	return mob_exact_table_slope(&t->steady, omega);
}

/* The steady table of c's part, or for a set without time scales (a
 * wall: GSL_EDOM from the table) its constant Delta mu. */
static int build_steady(const mob_params *p, const inertia_ctx *c,
			mob_exact_inertia_table *t)
{
	mob_exact_kernels k;
	mob_cresult s;
	int status = mob_exact_table_build_part(p, c->dir, c->part,
						&t->steady);

	if (status != GSL_EDOM)
		return status;
	t->steady.coef = t->steady.piece_err = NULL;
	mob_exact_kernels_at(p, 1, &k);
	status = mob_exact_kernels_select_part(p, c->part, &k);
	if (!status)
		status = mob_exact_delta_e(&c->c, &k, &s);
	t->steady_re = creal(s.val);
	t->steady_err = s.err_re;
	return status;
}

/* The tail's scale: the largest |Re Delta mu_u| over the last quarter
 * decade (sigma from 7.5 to 10). */
static double tail_bound(const mob_exact_inertia_table *t)
{
	double m = 0, e;

	for (int i = 0; i <= TAIL_SAMPLES; i++) {
		double w = pow(10, t->d.u_hi - TAIL_DECADES * i / TAIL_SAMPLES);

		m = fmax(m, fabs(steady_re(t, w, &e) +
				 mob_exact_table_re(&t->d, w)));
	}
	return m;
}

/* The table of part (NULL: the whole membrane) with nc nodes a decade,
 * from the solvers' fast or reference routes. */
static int build(const mob_params *p, mob_dir dir, const char *part,
		 int reference, int nc, mob_exact_inertia_table *t)
{
	inertia_ctx c = { .p = p, .dir = dir, .part = part,
			  .h = p->z0 / p->R, .reference = reference };
	mob_exact_kernels k;
	double lo, hi, u_want, e;
	int status;

	t->steady.coef = t->d.coef = NULL;
	t->steady.piece_err = t->d.piece_err = NULL;
	if (p->ksexp > 0)
		return GSL_EUNIMPL;
	mob_exact_kernels_at(p, 1, &k);
	if (!(p->rho > 0) || k.inv_beta_n != 0 || cimag(k.beta) != 0 ||
	    cimag(k.beta_t) != 0)
		return GSL_EDOM;	/* what the unsteady reflection refuses */
	if (mob_exact_kernels_select_part(p, part, &k))
		return GSL_EDOM;	/* before build_steady's EDOM means a wall */
	c.rp = mob_rhop(p) / p->rho;
	status = reference ? mob_exact_ctx_init_reference(&c.c, dir, c.h)
			   : mob_exact_ctx_init(&c.c, dir, c.h);
	if (status)
		return status;
	/* the unsteady reference route is degree L + 8 */
	status = mob_exact_unsteady_geom_new(dir, c.h, mob_exact_degree(c.h) +
					     (reference ? 8 : 0), &c.ug);
	if (!status)
		status = build_steady(p, &c, t);
	if (status) {
		mob_exact_unsteady_geom_free(c.ug);
		mob_exact_ctx_free(&c.c);
		return status;
	}
	/* sigma = MOB_EXACT_UNSTEADY_SIGMA_MAX, a hair inside */
	t->omega_hi = (1 - 1e-12) * p->eta / p->rho *
		      pow(MOB_EXACT_UNSTEADY_SIGMA_MAX / p->z0, 2);
	t->d.u_hi = log10(t->omega_hi);
	u_want = t->d.u_hi - SIGMA_DECADES;
	mob_exact_rates(p, &lo, &hi);
	if (isfinite(lo))
		u_want = fmin(u_want, log10(lo) - DECADES_BELOW_RATES);
	t->d.npieces = (int)ceil(t->d.u_hi - u_want);
	t->d.u_lo = t->d.u_hi - t->d.npieces;
	t->d.nc = nc;
	t->d.re_zero = 0;
	t->d.re_inf = 0;
	status = mob_exact_table_fill(&t->d, inertia_value, &c);
	if (!status) {
		mob_exact_table_set_lo_drift(&t->d);
		t->d.re_hi = mob_exact_table_re(&t->d, t->omega_hi);
		t->re_hi = steady_re(t, t->omega_hi, &e) + t->d.re_hi;
		t->tail = tail_bound(t);
	}
	mob_exact_unsteady_geom_free(c.ug);
	mob_exact_ctx_free(&c.c);
	if (status)
		mob_exact_inertia_table_free(t);
	return status;
}

int mob_exact_inertia_table_build(const mob_params *p, mob_dir dir,
				  mob_exact_inertia_table *t)
{
	return build(p, dir, NULL, 0, NC_INERTIA, t);
}

int mob_exact_inertia_table_build_part(const mob_params *p, mob_dir dir,
				       const char *part,
				       mob_exact_inertia_table *t)
{
	return build(p, dir, part, 0, NC_INERTIA, t);
}

int mob_exact_inertia_table_build_reference(const mob_params *p, mob_dir dir,
					    mob_exact_inertia_table *t)
{
	return build(p, dir, NULL, 1, NC_INERTIA_REFERENCE, t);
}

void mob_exact_inertia_table_free(mob_exact_inertia_table *t)
{
	mob_exact_table_free(&t->steady);
	mob_exact_table_free(&t->d);
}

/* Above omega_hi the value falls like omega^-2 (the membrane fades as
 * 1/beta under an inertial image; the vortical waves as e^{-2 sigma})
 * and err is tail omega_hi/omega (the slope's twice that): what is
 * assumed is only that |Re Delta mu_u| beyond sigma = 10 stays below its
 * largest value over the last quarter decade and falls at least like
 * 1/omega (rbc perp: it falls 100-fold from sigma = 7.5 to 10). */
static double tail_ratio(const mob_exact_inertia_table *t, double omega)
{
	return t->omega_hi / omega;
}

double mob_exact_inertia_re(const mob_exact_inertia_table *t, double omega,
			    double *err)
{
	double es, s, d, x;

	if (omega > t->omega_hi) {
		x = tail_ratio(t, omega);
		*err = t->tail * x;
		return t->re_hi * x * x;
	}
	d = mob_exact_inertia_difference(t, omega, err);
	s = steady_re(t, omega, &es);
	*err += es;
	return s + d;
}

double mob_exact_inertia_difference(const mob_exact_inertia_table *t,
				    double omega, double *err)
{
	double d = mob_exact_table_re(&t->d, omega), x;

	mob_exact_table_local_err(&t->d, omega, err, &x);
	if (omega < pow(10, t->d.u_lo))
		*err += fabs(d) * mob_exact_table_below_rel(&t->d, omega, &x);
	return d;
}

double mob_exact_inertia_slope(const mob_exact_inertia_table *t,
			       double omega, double *err)
{
	double es, g, x;

	if (omega > t->omega_hi) {
		x = tail_ratio(t, omega);
		*err = 2 * t->tail * x;
		return -2 * t->re_hi * x * x;
	}
	g = mob_exact_table_slope(&t->d, omega);
	mob_exact_table_local_err(&t->d, omega, &x, err);
	if (omega < pow(10, t->d.u_lo)) {
		mob_exact_table_below_rel(&t->d, omega, &x);
		*err += fabs(g) * x;
	}
	g += steady_slope(t, omega, &es);
	*err += es;
	return g;
}

static int inertia_mobility(double omega, void *ctx, double complex *m,
			    double *err)
{
	*m = mob_exact_inertia_re(ctx, omega, err);
	return GSL_SUCCESS;
}

int mob_exact_inertia_msd_rate_e(const mob_exact_inertia_table *t,
				 double time, double tol, mob_result *ratio,
				 mob_result *rate)
{
	return mob_fdt_msd_rate_e(inertia_mobility, (void *)t, time, tol, 0,
				  ratio, rate);
}

static int inertia_slope(double omega, void *ctx, double complex *m,
			 double *err)
{
	*m = mob_exact_inertia_slope(ctx, omega, err);
	return GSL_SUCCESS;
}

/* phi/D0 through the slope's rate integral (fdt.h), plain route. */
int mob_exact_inertia_vacf_e(const mob_exact_inertia_table *t, double time,
			     double tol, mob_result *phi)
{
	return mob_fdt_vacf_of_slope_e(inertia_slope, (void *)t, time, tol, 0,
				       phi);
}
