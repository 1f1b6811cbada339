/* PLACEHOLDER: being written; every function reports GSL_EUNIMPL. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include "fdt.h"

int mob_fdt_msd_e(mob_fdt_mobility f, void *ctx, double t, double tol, mob_result *ratio, mob_result *alpha)
{
	return GSL_EUNIMPL;
}
