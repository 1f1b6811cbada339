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
 * feature: the flatness of Re m there is sampled; mob_fdt_msd_rate_e's
 * sum-rule route goes lower and higher), so large arguments must work.
 * err counts where it is reported: times the kernel's weight there.  A
 * non-GSL_SUCCESS return aborts the integration. */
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
/* The same with alpha held to alpha_tol (its err is the ratio's and the
 * rate's amplified by S/C: a tabulated mobility with a tolerance of its
 * own for alpha, exact.h). */
int mob_fdt_msd_tols_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		       double alpha_tol, mob_result *ratio, mob_result *alpha);

/* ratio = MSD(t)/(2 D0 t) and rate = (dMSD/dt)/(2 D0) (alpha =
 * rate/ratio; rates of two parts add where alphas do not), each with an
 * honest error, for a mobility or a correction to one.  With no_jump the
 * caller asserts that the VACF of m has no jump at t = 0: m(omega) causal
 * and o(1/omega) at high frequency, so that by the initial-value theorem
 * int_0^inf Re m domega = (pi/2) phi(0+) = 0 (true of the unsteady
 * membrane corrections with finite moduli; not of a hard wall, whose
 * Delta mu ~ 1/omega, nor of m = 1).  Where the plain route cancels
 * (short times: F ~ m(0) over u << 1 while the MSD ~ t^4) the sum rule
 * then subtracts the kernels' values at 0, which leaves no cancellation;
 * the callback is then also called up to omega ~ 1e41/t.  The more
 * accurate of the two results is returned.  Statuses as mob_fdt_msd_e
 * (rate must not be NULL). */
int mob_fdt_msd_rate_e(mob_fdt_mobility f, void *ctx, double t, double tol,
		       int no_jump, mob_result *ratio, mob_result *rate);

/* phi(t)/D0 = -(1/t) (2/pi) int_0^inf G(omega) sin(omega t)/omega domega,
 * the rate integral above with the callback's G = d Re m/d ln omega in
 * place of Re m (vacf_unsteady.c derives it: no finite differences in
 * t); no_jump as above, for G.  mob_fdt_msd_rate_e's statuses (GSL_ETOL
 * with the value and an honest err filled). */
int mob_fdt_vacf_of_slope_e(mob_fdt_mobility slope, void *ctx, double t,
			    double tol, int no_jump, mob_result *phi);

#endif
