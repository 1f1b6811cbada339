/* fdt.h - the MSD of any model through the fluctuation-dissipation
 * theorem, for models without a time-domain form (model=unsteady):
 *
 *   MSD(t) = (4 kB T/pi) int_0^inf Re mu(omega) (1 - cos omega t)/omega^2 domega
 *
 * The mobility is supplied as m(omega) = mu(omega)/mu0 by a callback, so
 * this module knows nothing of membranes.  Returns
 *   ratio = MSD(t)/(2 D0 t)   (1 for m = 1)
 *   alpha = d log MSD/d log t (exact integral, no differencing)
 * each with an honest error, at relative accuracy tol.
 */
#ifndef MOB_FDT_H
#define MOB_FDT_H

#include <complex.h>
#include "result.h"

/* Fills *m = mu(omega)/mu0 and *err a bound on |error of Re m|. */
typedef int (*mob_fdt_mobility)(double omega, void *ctx, double complex *m,
				double *err);

int mob_fdt_msd_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		  mob_result *ratio, mob_result *alpha);

#endif
