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

/* Fills *m = mu(omega)/mu0 and *err a bound on |error of Re m|.  It is
 * called for omega from ~1e-6 tol/t to ~3e13/(tol t) (far beyond any
 * feature: the flatness of Re m there is sampled), so large arguments must
 * work.  A non-GSL_SUCCESS return aborts the integration. */
typedef int (*mob_fdt_mobility)(double omega, void *ctx, double complex *m,
				double *err);

/* ratio (and alpha unless alpha is NULL, which saves ~40 % of the time)
 * at time t > 0, relative accuracy tol (worked to within [2e-13, 0.1]).
 * Returns GSL_SUCCESS when err <= tol |val| for both; GSL_ETOL with the
 * values and honest errors filled when not (e.g. the bulk inertial MSD at
 * t << tau_f, exponentially small under an integrand of size ~t/tau_f);
 * GSL_EDOM for t <= 0 or not finite, tol <= 0 or NaN, f or ratio NULL;
 * the callback's status unchanged if it fails; GSL_ERANGE if it returns
 * a non-finite Re m or a negative err; GSL_ENOMEM.  GSL's integrators
 * report through the GSL error handler: switch it off first. */
int mob_fdt_msd_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		  mob_result *ratio, mob_result *alpha);

#endif
