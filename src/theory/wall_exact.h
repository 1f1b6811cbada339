/* wall_exact.h - the exact steady mobility of a rigid sphere of radius R,
 * centre at height z0 above a plane hard (no-slip) wall, in Stokes flow:
 * the reference that the first-order theory 1 + c R/z0 approximates.
 *
 * Geometry: bispherical coordinates with cosh(alpha) = h = z0/R; the wall
 * is xi = 0, the sphere xi = alpha.  All results are dimensionless.
 *
 * Perpendicular (Brenner, Chem. Eng. Sci. 16, 242 (1961)):
 *   lambda = F/(6 pi eta R U)
 *          = (4/3) sinh(alpha) sum_{n>=1} n(n+1)/((2n-1)(2n+3)) N_n/D_n
 *   written without cancellation (the original is "ratio - 1"):
 *     N_n = 2 (1 - e^{-(2n+1) alpha}) + (2n+1) sinh 2alpha
 *           + (2n+1)^2 sinh^2 alpha,
 *     D_n = 4 (sinh k alpha - k sinh alpha)(sinh k alpha + k sinh alpha),
 *           k = n + 1/2,
 *   with sinh k alpha - k sinh alpha summed as a series of positive terms
 *   where k alpha < 1.  Every term is positive, so the sum loses no digits
 *   at large h (where it approaches 1 + 9/8 R/z0) and the mobility is
 *   mu/mu0 = 1/lambda.  Tail: for n >= M with e^{x}/2 - 2 >= (2n+1)^2
 *   sinh^2 alpha (x = (2n+1) alpha), D_n >= e^x/2 and N_n <= (2n+1)^2 A,
 *   A = 2 + sinh 2alpha + sinh^2 alpha, so t_n <= 0.8 A (2n+1)^2 e^{-x},
 *   a sequence whose ratio is at most rho = ((2M+3)/(2M+1))^2 e^{-2 alpha}
 *   from M on: the tail is below its first bound over (1 - rho).  Near
 *   contact (h = 1.0001, alpha = 0.0141) that takes ~1800 terms.  Beyond
 *   h = 1e8 the far-field series (below) is used, its remainder in err.
 *   Far field, e = R/z0: mu/mu0 = 1 - 9/8 e + 1/2 e^3 - 135/256 e^4
 *   + c5 e^5 with c5 = -0.12 measured (the series often quoted, with
 *   -57/100 e^4 + 1/5 e^5, is a fit: its e^4 term is off by 0.043, which
 *   the sum shows at h = 100 already; tests/test_wall_exact.c).
 *
 * Parallel (O'Neill, Mathematika 11, 67 (1964) for translation; Dean &
 * O'Neill, Mathematika 10, 13 (1963) for rotation; Goldman, Cox & Brenner,
 * Chem. Eng. Sci. 22, 637 (1967)): the coefficients A_n of the Legendre
 * expansion of the flow solve a tridiagonal system, truncated at n = N
 * (A_{N+1} = 0), whose matrix is the same for translation and rotation.
 * From them, the four resistance functions (GCB's normalisation):
 *   translating at U, not rotating:  F = -6 pi eta R U  ft,
 *                                    T =  8 pi eta R^2 U tt,
 *   rotating at Omega, not moving:   F =  6 pi eta R^2 Omega fr,
 *                                    T = -8 pi eta R^3 Omega tr,
 * with ft, tr -> 1 far from the wall, tt and fr the (positive) coupling
 * magnitudes and the Lorentz reciprocity 6 fr = 8 tt (checked on the Arb
 * twin, which solves both problems; the fast path takes fr from tt,
 * because the rotation's force sum cancels far from the wall).  Near
 * contact, delta = h - 1 -> 0 (O'Neill & Stewartson 1967; Cooley & O'Neill
 * 1969): ft ~ (8/15) ln(1/delta) + 0.9543, tr ~ (2/5) ln(1/delta) + 0.3709,
 * fr ~ (2/15) ln(1/delta) - 0.2573, each + O(delta ln delta).  A free sphere pushed by a force
 * parallel to the wall also turns (it is torque-free).  Write the drag as
 * (F, T) = -Rm (U, Omega) with the symmetric positive matrix
 *   Rm = [ 6 pi eta R ft        8 pi eta R^2 tt ]
 *        [ 8 pi eta R^2 tt      8 pi eta R^3 tr ]
 * (signs of the off-diagonal entries drop out below).  A force F with no
 * torque gives Omega = -(Rm21/Rm22) U and F = (Rm11 - Rm12^2/Rm22) U, so
 * the translational mobility is the (1,1) entry of the inverse matrix:
 *   mu_par/mu0 = 1/(ft - (4/3) tt^2/tr) = tr/(ft tr - fr tt),
 * larger than the non-rotating 1/ft (by ~1e-2 near contact, by (R/z0)^8
 * far away).  The system is solved at N and at 2N; err is their
 * difference plus the rounding, N from the decay e^{-n alpha} of A_n, so
 * near contact N grows like 1/alpha (h = 1.0001: N = 2138 and 4276).
 *
 * Accuracy (tests/test_wall_exact.c): perpendicular 1e-12 relative for
 * h from 1.0001 to 1e6 against the Arb twin (observed 2e-15); parallel
 * 1e-10 (observed 5e-15 for ft, tr and mu).  Cost per value (the best
 * of three runs on a shared machine at load ~6 per core, so an upper
 * bound): perpendicular 0.25 ms at h = 1.0001, 1.4 us at 1.53, 0.2 us at
 * 1e3; parallel (both truncations) 1.3 ms at 1.0001, 0.06 ms at 1.01,
 * 11 us at 1.53, 3 us at 1e3 (the cost grows like 1/alpha in both;
 * `bench` has a row for each).
 */
#ifndef MOB_WALL_EXACT_H
#define MOB_WALL_EXACT_H

#include "result.h"

/* The smallest and largest h = z0/R accepted (GSL_EDOM outside). */
#define MOB_WALL_EXACT_H_MIN 1.0001
#define MOB_WALL_EXACT_H_MAX 1e300
/* Beyond this h only the far-field series is used (and the Arb twins
 * refuse: they are for the tests). */
#define MOB_WALL_EXACT_FAR_H 1e8

/* Brenner's lambda = F/(6 pi eta R U) for a sphere moving towards the
 * wall, h = z0/R. */
int mob_wall_exact_perp_friction_e(double h, mob_result *lambda);

/* GCB's four resistance functions at h = z0/R (see above). */
typedef struct mob_wall_resistance {
	mob_result ft, tt, fr, tr;
	int N;               /* the truncation of the more accurate solve */
} mob_wall_resistance;

/* Needs h <= MOB_WALL_EXACT_FAR_H.  fr is (4/3) tt; err is the
 * difference between truncations N/2 and N plus the rounding. */
int mob_wall_exact_par_resistance_e(double h, mob_wall_resistance *r);

/* mu/mu0 of a free sphere (force- and torque-free but for the applied
 * force) at h = z0/R: 1/lambda (perp) or tr/(ft tr - fr tt) (par). */
int mob_wall_exact_mobility_e(mob_dir dir, double h, mob_result *mu);

/* The far-field series of mu/mu0 in e = R/z0 through e^5 (perp:
 * 1 - 9/8 e + 1/2 e^3 - 57/100 e^4 + 1/5 e^5; par, Faxen:
 * 1 - 9/16 e + 1/8 e^3 - 45/256 e^4 - 1/16 e^5). */
double mob_wall_exact_far_series(mob_dir dir, double e);

/* The Arb twin of the perpendicular series (src/theory/ref_wall_exact.c,
 * in libmobref): the same sum in ball arithmetic with the same tail bound
 * made rigorous, precision raised until the ball is below 1e-20
 * relative; *lambda is its midpoint.  GSL_SUCCESS or GSL_ETOL. */
int mob_ref_wall_perp_friction(double h, double *lambda);

/* The Arb twin of the parallel truncated system at truncation N: the
 * resistance functions of the N-term system, exact to 1e-20 (the
 * truncation error is not in them). */
int mob_ref_wall_par_resistance(double h, int N, double *ft, double *tt,
				double *fr, double *tr);

#endif
