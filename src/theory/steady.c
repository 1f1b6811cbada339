/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "steady.h"

int mob_steady_par_shear_e(double beta, double beta_t, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_steady_par_bending_e(double beta_b, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_steady_perp_shear_e(double beta, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_steady_perp_bending_e(double beta_b, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
