/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "unsteady.h"

int mob_unsteady_par_shear_e(double beta, double beta_t, double sigma, double tol, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_unsteady_par_bending_e(double beta_b, double sigma, double tol, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_unsteady_perp_shear_e(double beta, double sigma, double tol, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_unsteady_perp_bending_e(double beta_b, double sigma, double tol, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
double complex mob_unsteady_bulk(double R_lambda)
{
	return NAN;
}
