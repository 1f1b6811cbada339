/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include "reference.h"
int mob_ref_td_par_shear(double t, double T_s, double T_l, double *delta, double *tdp)
{
	return GSL_EUNIMPL;
}
int mob_ref_td_par_bending(double t, double T_b, double *delta, double *tdp)
{
	return GSL_EUNIMPL;
}
int mob_ref_td_perp_shear(double t, double T_l, double *delta, double *tdp)
{
	return GSL_EUNIMPL;
}
int mob_ref_td_perp_bending(double t, double T_b, double *delta, double *tdp)
{
	return GSL_EUNIMPL;
}
int mob_ref_vacf_par_shear(double t, double T_s, double T_l, double *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_vacf_par_bending(double t, double T_b, double *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_vacf_perp_shear(double t, double T_l, double *v)
{
	return GSL_EUNIMPL;
}
int mob_ref_vacf_perp_bending(double t, double T_b, double *v)
{
	return GSL_EUNIMPL;
}
