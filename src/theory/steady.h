/* steady.h - steady (sigma = 0) membrane corrections to the mobility.
 *
 * Each function returns Delta mu / mu0 divided by R/z0 (the caller
 * multiplies by R/z0), for one part (shear: Skalak; bending: Helfrich) and
 * one direction, as a function of the dimensionless groups
 *   beta   = 12 z0 eta omega/(ks + ka)   (longitudinal shear)
 *   beta_t = 12 z0 eta omega/ks          (transverse shear, = beta (1 + C))
 *   beta_b = 2 z0 (4 eta omega/kb)^(1/3)
 * Every argument may be 0 (exact hard-wall limit: -15/32, -3/32, -3/16,
 * -15/16) or INFINITY (no membrane resistance: exactly 0).  Real and
 * imaginary parts are each within relative 1e-12 of the exact value for
 * arguments 1e-10..1e12, with honest err_re/err_im.
 * Definitions (x = q z0), DESIGN.md §3:
 *   par shear : (3/4) int i x e^{-2x} [1/(beta_t/2 - i x) + (1-x)^2/(beta - 2 i x)] dx
 *   par bend  : (3/8) int i x^5 e^{-2x} / (beta_b^3/8 - i x^3) dx
 *   perp shear: (3/2) int i x^3 e^{-2x} / (beta - 2 i x) dx
 *   perp bend : (3/4) int i x^3 (1+x)^2 e^{-2x} / (beta_b^3/8 - i x^3) dx
 */
#ifndef MOB_STEADY_H
#define MOB_STEADY_H

#include "result.h"

int mob_steady_par_shear_e(double beta, double beta_t, mob_cresult *r);
int mob_steady_par_bending_e(double beta_b, mob_cresult *r);
int mob_steady_perp_shear_e(double beta, mob_cresult *r);
int mob_steady_perp_bending_e(double beta_b, mob_cresult *r);

#endif
