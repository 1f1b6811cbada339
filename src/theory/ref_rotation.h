/* ref_rotation.h - Arb references of rotation.h: the rotational
 * self-mobility and the coupling, shear and bending parts per eps^power,
 * by a route of their own (closed forms through acb_hypgeom_expint, not
 * steady.h's kernels):
 *   K_m(b) = int i x^m e^{-2x}/(b - 2ix) dx = -(m!/2^(m+1)) F_{m+1}(i b),
 *   (1/2) int i x^5 e^{-2x}/(bb^3/8 - i x^3) dx
 *        = (5 i/(2 bb^3)) sum_k w_k F_6(w_k),  w_k = bb e^{i theta_k},
 *   theta_k = -pi/2, pi/6, 5pi/6 (partial fractions over the roots of
 *   x^3 = -i bb^3/8),
 * with F_n = e^z E_n(z), the working precision doubled from 128 bits until
 * each part's real and imaginary parts, and those of their sum total,
 * have relative radius below 1e-20 (absolute 1e-300 near zero), as
 * reference.h.  Groups are balls whose
 * midpoints are taken as exact; +inf (arb_pos_inf) gives 0, 0 the
 * hard-wall value.  GSL_SUCCESS, GSL_EDOM (a negative or NaN group), or
 * GSL_ETOL. */
#ifndef MOB_REF_ROTATION_H
#define MOB_REF_ROTATION_H

#include <complex.h>
#include <arb.h>
#include <acb.h>
#include "reference.h"
#include "rotation.h"

/* beta_n = 8 z0 eta omega/tension, or NULL without tension: then the par
 * bending part is 4/3 of the par normal part of mob_ref_tension_steady_arb
 * (reference.h) and the coupling GSL_EUNIMPL, as rotation.c. */
int mob_ref_rotation_arb(mob_rot_kind kind, const arb_t beta,
			 const arb_t beta_t, const arb_t beta_b,
			 arb_srcptr beta_n, acb_t shear, acb_t bending,
			 acb_t total);

/* The same with double groups (INFINITY allowed), rounded midpoints, no
 * tension. */
int mob_ref_rotation(mob_rot_kind kind, double beta, double beta_t,
		     double beta_b, double complex *shear,
		     double complex *bending, double complex *total);

/* The rotational time domain (rotation_td.h) per eps^3: Delta, t Delta'
 * and the VACF (1/s) of the shear ([0]) and bending ([1]) parts of kind
 * par or perp (GSL_EINVAL otherwise), from the time scales a_s, a_l, a_b
 * and inv_s, inv_l, inv_b of a (reference.h's conventions), each term of
 * this file's table through the Arb integrals of ref_timedomain.c at its
 * group's time (T_l, 2 T_s, T_b); with tension (a->a_t given)
 * the bending's through ref_tension.c's.  Relative radius below 1e-20, as
 * reference.h. */
int mob_ref_rotation_td_arb(mob_rot_kind kind, const mob_ref_args *a,
			    arb_ptr delta, arb_ptr tdp, arb_ptr vacf);

#endif
