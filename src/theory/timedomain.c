/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "timedomain.h"

int mob_td_par_shear_e(double t, double T_s, double T_l, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_td_par_bending_e(double t, double T_b, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_td_perp_shear_e(double t, double T_l, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_td_perp_bending_e(double t, double T_b, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_td_par_bending_fit_e(double t, double T_b, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_td_perp_bending_fit_e(double t, double T_b, mob_td *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_par_shear_e(double t, double T_s, double T_l, mob_result *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_par_bending_e(double t, double T_b, mob_result *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_perp_shear_e(double t, double T_l, mob_result *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_perp_bending_e(double t, double T_b, mob_result *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_par_bending_fit_e(double t, double T_b, mob_result *r)
{
	return GSL_EUNIMPL;
}
int mob_vacf_perp_bending_fit_e(double t, double T_b, mob_result *r)
{
	return GSL_EUNIMPL;
}
