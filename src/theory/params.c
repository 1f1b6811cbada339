/* params.c - parameter sets: defaults, checks, dimensionless groups.
 *
 * Moduli may be 0 or INFINITY; the groups then become INFINITY or 0 (a
 * division by an infinite modulus gives 0, by a zero modulus INFINITY),
 * which the mobility and time-domain functions take as exact limits.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "params.h"

mob_params mob_params_default(void)
{
	mob_params p = {
		.R = 100e-9, .z0 = 153e-9, .eta = 1.2e-3, .rho = 1000.0,
		.T = 300.0, .ks = 5e-6, .ka = 100 * 5e-6, .kb = 2e-19,
		.K = 1e-5,
	};
	return p;
}

/* A modulus may be any value in [0, inf]. */
static int modulus_ok(double k)
{
	return !isnan(k) && k >= 0;
}

static int positive_finite(double v)
{
	return isfinite(v) && v > 0;
}

int mob_params_check(const mob_params *p, mob_param_id *bad)
{
	mob_param_id id = MOB_P_NONE;

	if (!positive_finite(p->R))
		id = MOB_P_R;
	else if (!positive_finite(p->z0) || p->z0 <= p->R)
		id = MOB_P_Z0;
	else if (!positive_finite(p->eta))
		id = MOB_P_ETA;
	else if (!(isfinite(p->rho) && p->rho >= 0))
		id = MOB_P_RHO;
	else if (!positive_finite(p->T))
		id = MOB_P_T;
	else if (!modulus_ok(p->ks))
		id = MOB_P_KS;
	else if (!modulus_ok(p->ka))
		id = MOB_P_KA;
	else if (!modulus_ok(p->kb))
		id = MOB_P_KB;
	else if (!(isfinite(p->K) && p->K >= 0))
		id = MOB_P_K;
	if (bad)
		*bad = id;
	return id == MOB_P_NONE ? GSL_SUCCESS : GSL_EDOM;
}

int mob_params_beyond_validated(const mob_params *p)
{
	return mob_ratio(p) > 2.0 / 3.0;
}

/* x / k with the limits k = 0 -> inf (x > 0) and k = inf -> 0. */
static double over_modulus(double x, double k)
{
	if (x == 0)
		return 0;
	if (k == 0)
		return INFINITY;
	return x / k;
}

double mob_beta(const mob_params *p, double omega)
{
	return over_modulus(12 * p->z0 * p->eta * omega, p->ks + p->ka);
}

double mob_beta_t(const mob_params *p, double omega)
{
	return over_modulus(12 * p->z0 * p->eta * omega, p->ks);
}

double mob_beta_b(const mob_params *p, double omega)
{
	return 2 * p->z0 * cbrt(over_modulus(4 * p->eta * omega, p->kb));
}

double mob_sigma(const mob_params *p, double omega)
{
	return p->z0 * sqrt(p->rho * omega / p->eta);
}

double mob_ratio(const mob_params *p)
{
	return p->R / p->z0;
}

double mob_mu0(const mob_params *p)
{
	return 1.0 / (6 * M_PI * p->eta * p->R);
}

double mob_D0(const mob_params *p)
{
	return MOB_KB * p->T * mob_mu0(p);
}

double mob_T_s(const mob_params *p)
{
	return over_modulus(6 * p->z0 * p->eta, p->ks);
}

double mob_T_l(const mob_params *p)
{
	return over_modulus(12 * p->z0 * p->eta, p->ks + p->ka);
}

double mob_T_b(const mob_params *p)
{
	return over_modulus(4 * p->eta * p->z0 * p->z0 * p->z0, p->kb);
}

double mob_tau_s(const mob_params *p)
{
	return over_modulus(p->eta * p->z0, p->ks);
}

double mob_tau_b(const mob_params *p)
{
	return over_modulus(p->eta * p->z0 * p->z0 * p->z0, p->kb);
}

/* beta is linear in omega: omega = beta / beta(1). */
double mob_omega_from_beta(const mob_params *p, double beta)
{
	return beta / mob_beta(p, 1.0);
}

/* beta_b grows like omega^(1/3). */
double mob_omega_from_beta_b(const mob_params *p, double beta_b)
{
	double b1 = mob_beta_b(p, 1.0);
	double x = beta_b / b1;

	return x * x * x;
}
