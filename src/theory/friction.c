/* friction.c - gamma/gamma0 = 1/(mu/mu0), with its error bound. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "friction.h"

int mob_friction_at(const mob_params *p, mob_dir dir, double omega,
		    mob_model_kind model, mob_friction *out)
{
	return mob_friction_at_cached(p, dir, omega, model, NULL, out);
}

int mob_friction_at_cached(const mob_params *p, mob_dir dir, double omega,
			   mob_model_kind model, mob_exact_cache *cache,
			   mob_friction *out)
{
	double m0 = mob_model_wall_mobility(p, dir, model), err, a2;
	double complex m, g;
	mob_mobility mob;
	int status;

	if (!(m0 > 0))
		return GSL_EDOM;
	status = mob_model_mobility_cached(p, dir, omega, model, cache, &mob);
	if (status)
		return status;
	m = mob_model_mobility_ratio(&mob, &err);
	/* |d(1/m)| <= |dm|/|m|^2 to first order, |dm| <= sqrt(2) err; the
	 * division rounds each part by a few ulp of |g| */
	a2 = creal(m) * creal(m) + cimag(m) * cimag(m);
	g = 1 / m;
	out->gamma.val = g;
	out->gamma.err_re = M_SQRT2 * err / a2 + 4 * MOB_EPS * cabs(g);
	out->gamma.err_im = out->gamma.err_re;
	out->wall = 1 / m0;
	return GSL_SUCCESS;
}
