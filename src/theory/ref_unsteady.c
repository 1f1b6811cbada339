/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include "reference.h"
int mob_ref_unsteady_par_shear(double beta, double beta_t, double sigma, double complex *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_unsteady_par_bending(double beta_b, double sigma, double complex *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_unsteady_perp_shear(double beta, double sigma, double complex *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_unsteady_perp_bending(double beta_b, double sigma, double complex *v)
{
	return GSL_EUNIMPL;
}
