/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "expint.h"

int mob_expint_scaled_e(int n, double complex z, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
int mob_expint_scaled_range_e(int n_lo, int n_hi, double complex z, mob_cresult *r)
{
	return GSL_EUNIMPL;
}
double complex mob_expint_scaled(int n, double complex z)
{
	return NAN;
}
