/* rotation_td.h - the rotational time domain: the mean-square angular
 * displacement (MSAD), its local exponent and the angular velocity
 * autocorrelation of a sphere near the membrane, first order (rotation.h),
 * steady Stokes flow, exact as the translational ones (timedomain.h).
 *
 * Derivation.  Each term of rotation.h, c K(g), is a relaxation kernel
 * of the form of the translational ones: with g = omega T_g (beta =
 * omega T_l, beta_t = 2 omega T_s, beta_b^3/8 = omega T_b),
 *   K3(g) = -(1/2) int x^2 e^{-2x} r/(r + i omega T_g) dx,  r = 2x,
 *   B5(g) = -(1/2) int x^2 e^{-2x} r/(r + i omega T_b) dx,  r = x^3,
 * and a kernel -c int P e^{-2x} r/(r + i omega T) dx of the mobility is,
 * in e^{+i omega t}, the response (c/T) int P r e^{-2x - r t/T} dx for t
 * > 0 beside the bulk's delta at 0; integrated twice (Kubo) it gives
 *   Delta(t) = 1 - MSAD/(2 D_r t) = c int P e^{-2x} g(r t/T) dx,
 * g(y) = 1 - (1 - e^{-y})/y, t Delta' the same with h(y) = (1 - e^{-y})/y
 * - e^{-y}, and the VACF phi_r(t) = D_r Delta mu_r(t)/mu0^r.  The
 * integrals are those of timedomain.h's perp shear (x^2, r = 2x) and par
 * bending (x^2, r = x^3), so that (per eps^3 = (R/z0)^3)
 *   K3(g) <-> (2/3) perp shear(T_g),  B5(beta_b) <-> (4/3) par bending(T_b)
 * with the same coefficients as in the frequency domain (the map from the
 * mobility to the time domain is linear):
 *   par  : Delta = (1/2) J_2(2t/T_l) + (1/4) J_2(t/T_s)
 *                  + (1/2) int x^2 e^{-2x} g(x^3 t/T_b) dx
 *   perp : Delta = (1/4) J_2(t/T_s),   J_2(a) = int x^2 e^{-2x} g(a x) dx
 *                                            = a (a + 3)/(4 (2 + a)^2).
 * Limits: t -> inf gives the hard wall, MSAD/(2 D_r t) -> 1 - (5/16)
 * eps^3 (par) and 1 - (1/8) eps^3 (perp); t -> 0 the bulk, Delta = O(t).
 * D_r = kB T mu0^r = kB T/(8 pi eta R^3) = (3/(4 R^2)) D0.  Accuracy as
 * timedomain.h: Delta within 1e-10 relative (the terms are of one sign,
 * no cancellation), t Delta' within 1e-12 absolute, with honest errors.
 * With tension B5's kernel is tension.h's (r = lambda T_b = x^3 + x
 * T_b/T_t): 4/3 of its par part.  The scaled VACF is -phi_r T/D_r with the translational vacf's T (T_s,
 * or T_b without a finite nonzero T_s).  The coupling has no time domain
 * here (its cross-correlation is not built).
 */
#ifndef MOB_ROTATION_TD_H
#define MOB_ROTATION_TD_H

#include "params.h"
#include "parts.h"
#include "rotation.h"
#include "timedomain.h"

/* The rotational diffusion coefficient kB T/(8 pi eta R^3), rad^2/s. */
double mob_rotation_D0(const mob_params *p);

/* Delta and t Delta' of the shear (part[0]) and bending (part[1]) parts
 * per eps^3, for kind par or perp (GSL_EINVAL otherwise), from the time
 * scales of g. */
int mob_rotation_td_parts_e(mob_rot_kind kind, const mob_groups *g, double t,
			    mob_td part[2]);
/* Delta mu_r(t)/mu0^r per eps^3 of each part, t > 0 (1/s). */
int mob_rotation_vacf_parts_e(mob_rot_kind kind, const mob_groups *g,
			      double t, mob_result part[2]);

/* The MSAD at t (s) about an axis par or perp to the membrane: delta = 1 -
 * MSAD/(2 D_r t) and alpha with eps^3 included; msad, its bulk 2 D_r t
 * and hard wall 2 D_r t (1 + c eps^3), rad^2, and err a bound on msad's
 * error.  GSL_EDOM for t <= 0, NaN or inf, GSL_EOVRFLW above
 * mob_rotation_longest_t. */
typedef struct mob_rotation_msad {
	mob_result delta, alpha;
	double msad, msad_bulk, msad_wall;
	double err;
} mob_rotation_msad;

int mob_rotation_msad_at(const mob_params *p, mob_rot_kind kind, double t,
			 mob_rotation_msad *out);

/* DBL_MAX/(4 D_r): the longest t at which the MSAD cannot overflow. */
double mob_rotation_longest_t(const mob_params *p);

/* The angular velocity autocorrelation for t > 0, phi_r = D_r Delta
 * mu_r(t)/mu0^r (rad^2/s^2), with err, and -phi_r T/D_r in total and per
 * part (shear, bending). */
typedef struct mob_rotation_vacf {
	mob_result phi;
	double scaled, scaled_part[2];
} mob_rotation_vacf;

int mob_rotation_vacf_at(const mob_params *p, mob_rot_kind kind, double t,
			 mob_rotation_vacf *out);

#endif
