/* unsteady.h - membrane corrections with fluid inertia (the paper's
 * s-integrals, r = sqrt(s^2 + i sigma^2)), and the bulk inertial term.
 *
 * Same normalisation as steady.h (Delta mu/mu0 divided by R/z0), plus
 * sigma = z0 (rho omega/eta)^(1/2).  r - s is computed as
 * i sigma^2/(r + s) and differences of exponentials with expm1, so the
 * results tend continuously to the steady ones as sigma -> 0 (sigma = 0
 * gives the steady value).  tol is the requested relative accuracy (1e-8
 * is the default used by the shell); err_re/err_im are honest bounds.
 *
 * A group of INFINITY means no resistance of that kind: that part is
 * exactly 0 (par shear: each of its two terms separately, so ks = 0,
 * beta_t = INFINITY, leaves the beta term); 0 is the hard-wall limit.
 * tol is clamped to [1e-14, 1e-2].  Status: GSL_SUCCESS when err is within
 * tol (per part; relative to |val| for a part below 1e-2 |val|); GSL_EDOM
 * for NaN or negative arguments, sigma > 1e100 or tol <= 0 (val NaN);
 * GSL_EMAXITER or GSL_EROUND when the target was not reached (val and the
 * honest err are still filled in).
 */
#ifndef MOB_UNSTEADY_H
#define MOB_UNSTEADY_H

#include "result.h"

int mob_unsteady_par_shear_e(double beta, double beta_t, double sigma,
			     double tol, mob_cresult *r);
int mob_unsteady_par_bending_e(double beta_b, double sigma, double tol,
			       mob_cresult *r);
int mob_unsteady_perp_shear_e(double beta, double sigma, double tol,
			      mob_cresult *r);
int mob_unsteady_perp_bending_e(double beta_b, double sigma, double tol,
				mob_cresult *r);

/* mu0^u/mu0 = exp(-R lambda sqrt(-i)) - 1 with R lambda = R (rho w/eta)^(1/2)
 * (computed with expm1, exact to rounding). */
double complex mob_unsteady_bulk(double R_lambda);

#endif
