/* exact_unsteady.h - the exact finite-size solver of exact.h with fluid
 * inertia (order=exact model=unsteady), built in stages (issue 11 §4).
 * Units R = eta = 1, time dependence e^{+i omega t}: the fluid obeys
 * alpha^2 u = -grad p + lap u, alpha = lambda sqrt(i), lambda = R (rho
 * omega/eta)^(1/2), Re alpha >= 0.  tools/exact_unsteady_derivation.py
 * is the sympy derivation of every formula below.
 *
 * Stage 1, the free sphere: the single layer on the unit sphere per
 * degree l, in exact.h's orthonormal vector spherical harmonics (radial
 * Y r^, gradient r grad Y/sqrt(l(l+1)), toroidal r^ x r grad
 * Y/sqrt(l(l+1))).  Outside, p = -alpha^2 phi with phi = r^{-l-1} Y and
 * the vortical fields curl curl (x k_l(alpha r) Y), curl (x k_l Y);
 * inside the same with r^l and i_l (modified spherical Bessel functions);
 * velocity continuous at r = 1, traction jump -f.  With
 *   at_l = i_{l+1}(alpha)/(alpha i_l(alpha))          (-> 1/(2l+3)),
 *   bt_l = k_{l-1}(alpha)/(alpha k_l(alpha))           (-> 1/(2l-1)),
 *   S_l  = (2l+1) + alpha^2 (at_l + bt_l),
 * both regular at alpha = 0 (continued fraction for at, backward; the
 * forward recurrence of k for bt), the blocks are
 *   rr = l(l+1) (at + bt)/((2l+1) S)
 *   rg = gr = -sqrt(l(l+1)) (l at - (l+1) bt)/((2l+1) S)
 *   gg = (l^2 (at + bt) + (2l+1) bt (1 + alpha^2 at))/((2l+1) S)
 *   tt = 1/S,
 * which at alpha = 0 are exact.h's steady blocks exactly.
 *
 * Force and torque: the single-layer density f is the jump of traction
 * between the exterior flow and the interior one, and inside a rigidly
 * moving sphere the fluid is not traction-free with inertia: translation
 * U has p = -alpha^2 U.x, traction alpha^2 (U.r^) r^ (its radial l = 1
 * coefficient times alpha^2), and rotation's interior flow is the l = 1
 * toroidal field i_1(alpha r)/i_1(alpha), traction alpha^2 at_1 times its
 * coefficient.  The force and torque the sphere exerts on the fluid
 * outside are f's moments less these (the inertia of the displaced
 * fluid); for the free sphere that gives Stokes' gamma/gamma0 = 1 + alpha
 * + alpha^2/9 exactly (bulk.h; tests/test_exact_unsteady.c).
 */
#ifndef MOB_EXACT_UNSTEADY_H
#define MOB_EXACT_UNSTEADY_H

#include <complex.h>
#include "result.h"

/* The largest |alpha| the Bessel ratios take (the continued fraction's
 * length grows with it). */
#define MOB_EXACT_UNSTEADY_ALPHA_MAX 1e3

/* The free-space single layer of degree l: the radial/gradient block
 * (rr, rg = gr, gg) and the toroidal entry tt. */
typedef struct mob_exact_unsteady_block {
	double complex rr, rg, gg, tt;
} mob_exact_unsteady_block;

/* alpha = lambda sqrt(i) with lambda >= 0 (or any alpha with Re alpha >=
 * 0 and |alpha| <= MOB_EXACT_UNSTEADY_ALPHA_MAX): the blocks of degrees
 * 1..L into out[0..L-1] and, unless NULL, the interior rotation's
 * traction factor alpha^2 at_1 into *rot_in.  GSL_EDOM otherwise. */
int mob_exact_unsteady_blocks(double complex alpha, int L,
			      mob_exact_unsteady_block *out,
			      double complex *rot_in);

/* alpha = lambda sqrt(i) of lambda = R (rho omega/eta)^(1/2). */
double complex mob_exact_unsteady_alpha(double lambda);

/* mu/mu0 of the free sphere from the Galerkin system of degree 1 alone
 * (the translation mode; the same in both directions), with the particle's own inertia
 * i omega m_p/gamma0 = (2/9) (rhop/rho) alpha^2 added to the friction:
 * stage 1's check against bulk.h. */
int mob_exact_unsteady_free_mobility(double complex alpha, double rhop_over_rho,
				     double complex *mu);

#endif
