/* viscous.h - the shear parts with membrane surface viscosity
 * (Kelvin-Voigt): in the e^{+i omega t} convention of model.h the shear
 * and area moduli become ks + i omega etas and ka + i omega etaa, so the
 * groups of steady.h become complex,
 *   1/beta_t = ks/(12 z0 eta omega) + i etas/(12 z0 eta) = 1/beta_t,el + i/beta_vs,
 *   1/beta   = (ks + ka)/(12 z0 eta omega) + i/beta_va,
 * with the frequency-independent viscous groups beta_vs = 12 z0 eta/etas
 * and beta_va = 12 z0 eta/(etas + etaa) (params.h).  A purely viscous
 * membrane (ks = 0) has beta_t = -i beta_vs at every omega: its
 * correction is a real constant between 0 (bulk) and the wall's.
 *
 * Sign (passivity): with omega > 0, 1/b lies in the first quadrant, b in
 * the fourth, and each integrand of steady.h, w(x) i/(b - 2ix) with
 * w >= 0, has Re = -w (2x + |Im b|)/|b - 2ix|^2 <= 0 and
 * Im = w Re b/|b - 2ix|^2 >= 0: Re Delta mu <= 0 (the membrane only
 * slows the particle) and Im Delta mu >= 0 at every frequency.  The other
 * sign, ks - i omega etas, puts a pole of the integrand on the real axis
 * for a viscous membrane: no mobility at all.
 *
 * Steady: the trapezoidal rule in ln x (quad.h) of the integrals of
 * steady.h with complex b; each part of each integrand has one sign, so
 * real and imaginary parts each keep their relative accuracy (~1e-15,
 * with honest err_re, err_im); tails are bounded into err.
 *
 * Time domain, exact: for each x the kernel is a Debye relaxation with an
 * instantaneous part.  With y = 2x, T = 2 T_s (transverse) or T_l
 * (longitudinal) and v = inv_beta_v (1/beta_vs or 1/beta_va),
 *   i/(b - iy) = -(1/y) [f + (1 - f)/(1 + i omega tau)],
 *   f = y v/(1 + y v),  tau = T/y + T v,
 * so that, with g and h of timedomain.h and the weights of timedomain.h,
 *   Delta  = int W [f + (1 - f) g(t/tau)] dx,   t Delta' = int W (1 - f) h(t/tau) dx,
 *   Delta mu(t)/mu0 = -int W (1 - f) e^{-t/tau}/tau dx   (t > 0),
 * the instantaneous part f being the delta of the VACF at t = 0 (left
 * out).  v = 0 is the elastic membrane (timedomain.h), T = inf (no
 * elastic modulus) a constant Delta = int W f, v = inf the hard wall.
 * By the trapezoidal rule in ln x with tail bounds; Delta within relative
 * 1e-13, honest err.
 *
 * Per R/z0, as steady.h and timedomain.h.  GSL_EDOM for a NaN group or a
 * negative time scale or viscous group.
 */
#ifndef MOB_VISCOUS_H
#define MOB_VISCOUS_H

#include <complex.h>
#include "result.h"
#include "timedomain.h"

/* The complex group 1/(1/beta + i v) of the elastic group beta (>= 0, inf
 * allowed) and v = 1/beta_v (>= 0, inf allowed): 0 where either is 0 or
 * v inf; -i/v where beta is inf; beta itself where v = 0. */
double complex mob_viscous_group(double beta, double v);

/* A power-law shear modulus ks (i omega/w0)^a, 0 < a <= 1 (a cell
 * cortex's rheology), is the same with 1/beta_t = k_s (i omega/w0)^a/omega
 * + i/beta_vs and 1/beta = (k_s (i omega/w0)^a + k_a)/omega + i/beta_va,
 * k_s = ks/(12 z0 eta), k_a = ka/(12 z0 eta): (i)^a = e^{i pi a/2} keeps
 * 1/b in the first quadrant, so passivity holds as above; a = 1 is a
 * viscosity ks/w0.  Its time domain has no Debye form: the FDT (fdt.h)
 * of the steady part (parts.c). */
double complex mob_viscous_power_factor(double omega, double w0, double a);

/* The group 1/inv of a complex inverse group (0 where inv is infinite,
 * inf where it is 0: no resistance). */
double complex mob_viscous_group_of_inverse(double complex inv);

/* Steady corrections with complex groups b (longitudinal) and bt
 * (transverse) from mob_viscous_group. */
int mob_viscous_par_shear_e(double complex b, double complex bt,
			    mob_cresult *r);
int mob_viscous_perp_shear_e(double complex b, mob_cresult *r);

/* The same through the closed forms of closed.h with complex arguments
 * (expint.h accepts them: i b lies in the first quadrant): bench's
 * second route and a cross-check. */
int mob_viscous_closed_par_shear_e(double complex b, double complex bt,
				   mob_cresult *r);
int mob_viscous_closed_perp_shear_e(double complex b, mob_cresult *r);

/* Time domain at t >= 0: T_s, T_l (s, 0 and inf allowed), v_s = 1/beta_vs,
 * v_l = 1/beta_va. */
int mob_viscous_td_par_shear_e(double t, double T_s, double T_l, double v_s,
			       double v_l, mob_td *r);
int mob_viscous_td_perp_shear_e(double t, double T_l, double v_l, mob_td *r);
int mob_viscous_vacf_par_shear_e(double t, double T_s, double T_l,
				 double v_s, double v_l, mob_result *r);
int mob_viscous_vacf_perp_shear_e(double t, double T_l, double v_l,
				  mob_result *r);

#endif
