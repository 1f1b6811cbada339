/* physics_checks.c - see physics_checks.h. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "physics_checks.h"
#include "tol.h"

#define PSD_INTERVALS 4000

/* Part k of m against passivity (and its wall); prints when it fails. */
static int part_passive(const char *what, const mob_params *p, mob_dir dir,
			double f, const mob_mobility *m, int k,
			const double *wall)
{
	double complex v = m->part[k].val;
	double floor = wall ? wall[k] : -INFINITY;

	if (creal(v) <= 0 && cimag(v) >= 0 &&
	    creal(v) / mob_ratio(p) >= floor - 1e-15)
		return 1;
	fprintf(stderr, "FAIL passivity %s dir %s f %g Hz: part %d = %g%+gi (Re per R/z0 >= %g, <= 0; Im >= 0)\n",
		what, dir == MOB_PAR ? "par" : "perp", f, k, creal(v),
		cimag(v), floor);
	return 0;
}

int physics_passive(const char *what, const mob_params *p, mob_dir dir,
		    physics_sweep sweep, const double *wall)
{
	for (double f = sweep.lo; f < sweep.hi; f *= sweep.step) {
		mob_mobility m;
		double complex mu;

		if (mob_model_mobility(p, dir, 2 * M_PI * f, MOB_STEADY, &m) !=
		    GSL_SUCCESS) {
			fprintf(stderr, "FAIL passivity %s: no mobility at f %g Hz\n",
				what, f);
			return 0;
		}
		for (int k = 0; k < m.nparts; k++)
			if (!part_passive(what, p, dir, f, &m, k, wall))
				return 0;
		mu = mob_model_mobility_ratio(&m, NULL);
		if (!(creal(mu) > 0)) {
			fprintf(stderr, "FAIL passivity %s f %g Hz: Re mu/mu0 = %g\n",
				what, f, creal(mu));
			return 0;
		}
	}
	return 1;
}

typedef struct psd_ctx {
	const mob_params *p;
	mob_dir dir;
} psd_ctx;

/* S(omega) omega/pi: the integrand in u = ln omega. */
static double psd_integrand(double u, void *v)
{
	const psd_ctx *c = v;
	double omega = exp(u);
	mob_psd s;

	mob_model_psd(c->p, c->dir, omega, c->p->K, MOB_STEADY, &s);
	return omega * s.psd.val / M_PI;
}

int physics_psd_integral(const mob_params *p, mob_dir dir, double *val,
			 double *err)
{
	gsl_integration_workspace *w =
		gsl_integration_workspace_alloc(PSD_INTERVALS);
	psd_ctx c = { p, dir };
	gsl_function f = { psd_integrand, &c };
	int status;

	if (!w)
		return GSL_ENOMEM;
	status = gsl_integration_qag(&f, log(1e-10), log(1e20), 0, 1e-12,
				     PSD_INTERVALS, GSL_INTEG_GAUSS41, w, val,
				     err);
	gsl_integration_workspace_free(w);
	return status;
}

int physics_equipartition(const char *what, const mob_params *p,
			  mob_dir dir, double tol)
{
	double val, err;

	physics_psd_integral(p, dir, &val, &err);
	return tol_check(what, val, MOB_KB * p->T / p->K, err, tol, 0);
}

int physics_exact_bounded(const char *what, const mob_exact_ctx *c,
			  const mob_params *p, double f, double wall)
{
	mob_exact_kernels k;
	mob_cresult r;
	double mu;

	mob_exact_kernels_at(p, 2 * M_PI * f, &k);
	if (mob_exact_delta_e(c, &k, &r)) {
		fprintf(stderr, "FAIL %s f %g: the solver failed\n", what, f);
		return 0;
	}
	mu = 1 + creal(r.val);
	if (mu > 0 && mu <= 1 + 1e-12 && mu >= wall * (1 - 1e-8) &&
	    cimag(r.val) >= -1e-12 && r.err_re < 1e-8 * mu &&
	    r.err_im < 1e-8 * mu)
		return 1;
	fprintf(stderr,
		"FAIL %s f %g: mu/mu0 %.17g (wall %.17g), Im Delta mu %g, err %g %g\n",
		what, f, mu, wall, cimag(r.val), r.err_re, r.err_im);
	return 0;
}

int physics_exact_msd_is_first_order(const char *what, const mob_params *p,
				     mob_dir dir, double t,
				     mob_exact_cache *cache, double tol,
				     mob_msd *exact)
{
	mob_msd m;

	if (mob_model_msd_cached(p, dir, t, MOB_BEND_EXACT, MOB_STEADY_EXACT,
				 cache, exact) ||
	    mob_model_msd(p, dir, t, MOB_BEND_EXACT, MOB_STEADY, &m)) {
		fprintf(stderr, "FAIL %s t %g: an msd failed\n", what, t);
		return 0;
	}
	if (fabs(exact->delta.val - m.delta.val) <= tol &&
	    fabs(exact->alpha.val - m.alpha.val) <= tol)
		return 1;
	fprintf(stderr,
		"FAIL %s t %g: delta exact %.10g first %.10g, alpha exact %.10g first %.10g\n",
		what, t, exact->delta.val, m.delta.val, exact->alpha.val,
		m.alpha.val);
	return 0;
}
