/* rotation.h - rotational self-mobility and rotation-translation coupling
 * of a sphere near the elastic membrane, first order in the paper's
 * framework (point particle; leading power of eps = R/z0), steady Stokes
 * flow, e^{+i omega t}.
 *
 * Derivation (Daddi-Moussa-Ider, Lisicki, Gekle, Menzel, Loewen, J. Chem.
 * Phys. 149, 014901 (2018) has these results; they are derived here from
 * the seed paper's Fourier-space Green's function).  With G^R(x, x0) the
 * reflected part of the Green's function (Stokeslet field minus the free
 * one), the angular velocity of the particle is
 *   Omega = (1/2) curl_x [G^R F] + (1/4) curl_x curl_x0 [G^R] T
 * at x = x0: a torque T is the antisymmetric part of a force dipole (the
 * rotlet (1/2) curl_x0 of G), and Faxen's law for rotation takes half the
 * vorticity.  In Fourier space (q, phi) the x, y derivatives are i q_x,
 * i q_y at x and -i q_x, -i q_y at x0; averaging over phi leaves integrals
 * over q of the l, t, z components G_ll, G_lz, G_zl, G_zz, G_tt and their
 * z, z0 derivatives, solved from the paper's equations (its eqs. for the
 * transverse and the fourth-order normal problem with the membrane's jump
 * conditions; tools/rotation_derivation.py, in sympy).  Its diagonal
 * components at z = z0 reproduce the translational integrals of
 * DESIGN.md §3 exactly.  With x = q z0, D_l = beta - 2 i x,
 * D_t = beta_t - 2 i x and D_b = beta_b^3/8 - i x^3:
 *
 *   rotation, axis par  (per mu0^r eps^3, mu0^r = 1/(8 pi eta R^3)):
 *     shear   int i x^3 e^{-2x} [1/D_l + (1/2)/D_t] dx     -> -3/16
 *     bending (1/2) int i x^5 e^{-2x}/D_b dx                -> -1/8
 *   with tension (tension.h) the normal kernel x^3/(x^3 + i omega T_b)
 *   becomes lambda/(lambda + i omega), lambda = x^3/T_b + x/T_t, so the
 *   par bending part is 4/3 of the translational par normal part (the
 *   coupling, whose low-frequency cancellation below is derived for
 *   bending alone, returns GSL_EUNIMPL with tension)
 *   rotation, axis perp:
 *     shear   int i x^3 e^{-2x}/D_t dx                    -> -1/8
 *     bending 0 (a torque about the normal moves the membrane in its
 *             plane only, without area change: ks alone, through beta_t)
 *   coupling Omega_y per F_x (per eps^2/(8 pi eta R^2); x along the
 *   force, z from the membrane to the particle, positive = the sense of
 *   rolling on the membrane):
 *     shear   int i x^2 e^{-2x} [(x - 1)/D_l - 1/D_t] dx   -> +1/8
 *     bending (1/2) int i x^5 e^{-2x}/D_b dx                -> -1/8
 *
 * The arrows are the hard-wall limits (groups -> 0): the rotation totals
 * are 1 - (5/16) eps^3 (par) and 1 - (1/8) eps^3 (perp), the coupling's
 * eps^2 term cancels at a hard wall (and is 0 at omega = inf), so the
 * coupling of an elastic membrane is first order in eps^2 where a hard wall
 * starts at eps^4.  That eps^4 term (Faxen's a^2/6 Laplacian of the force's
 * own field, curl of G^R at x0) is eps^4/8 per 1/(8 pi eta R^2), i.e.
 * Swan & Brady's (Phys. Fluids 19, 113306 (2007)) 3/32 eps^4 per
 * 1/(6 pi eta R^2); it is given as the hard-wall reference.  The reverse
 * coupling (velocity per torque) is the same integral (reciprocity,
 * checked in the derivation).  The sign (positive = rolling) is settled
 * by routes independent of this one: Blake's real-space image system
 * gives +(a/h)^4/8 both as Omega_y per F_x and as U_x per T_y, the
 * Fourier framework above gives the same at a hard wall
 * (tools/rotation_derivation.py), and Goldman, Cox & Brenner's exact
 * torque on a translating sphere keeps the sign it has near contact,
 * where lubrication makes it the rolling sense (test_coupling_sign_gcb).
 * RigidMultiblobsWall's Swan & Brady self-mobility (epsilon_{z l m}
 * (3/32) h^-4) has the opposite sign.
 *
 * Every kernel is one of the translational ones of steady.h:
 *   K_3(b) = int i x^3 e^{-2x}/(b - 2ix) dx = (2/3) perp_shear(b)
 *   K_2(b) = (1/3)[par_shear(inf, b) + perp_shear(b) - 2 par_shear(b, inf)]
 *   (1/2) int i x^5 e^{-2x}/D_b dx = (4/3) par_bending(beta_b)
 * so the parts have the translational parts' frequency structure (beta
 * and beta_t for shear, beta_b for bending) and their accuracy: each part
 * within 1e-12 relative of its real and imaginary parts (the K_2
 * combination cancels little: its terms' real parts are at most twice
 * its own, their imaginary parts grow like log(1/b) over its own as b ->
 * 0, 8 times at b = 0.01), with err_re/err_im carried through, each
 * kernel's with the rounding of its group (model.c's bound).  The
 * coupling cancels where the rotation does not: at groups <= 1 each of
 * its terms is its hard-wall value plus a deviation integral by
 * quadrature (rotation.c), so that its parts and its total, O(groups) as
 * omega -> 0, keep 1e-12 of themselves (~10 us a point there, ~0.2 us
 * above).  Measured against ref_rotation.c's closed forms (Arb) over
 * groups 1e-14..1e12: 2.6e-14.  Arguments as steady.h: 0 is the hard
 * wall, INFINITY no resistance (exactly 0).
 */
#ifndef MOB_ROTATION_H
#define MOB_ROTATION_H

#include "params.h"
#include "parts.h"
#include "result.h"

typedef enum mob_rot_kind {
	MOB_ROT_PAR = MOB_PAR,   /* rotation about an axis in the plane */
	MOB_ROT_PERP = MOB_PERP, /* rotation about the membrane normal */
	MOB_ROT_COUPLING,        /* Omega_y per F_x */
	MOB_ROT_KINDS_
} mob_rot_kind;

typedef struct mob_rotation {
	mob_cresult shear, bending, total;
	double wall;   /* the hard-wall value of total (coupling: eps^4/8) */
} mob_rotation;

/* The rotation's parts (par, perp) as sums of terms c K(group), written
 * once here and mapped by the frequency domain (rotation.c) and the time
 * domain (rotation_td.h):
 *   K3 (group beta or beta_t): int i x^3 e^{-2x}/(g - 2ix) dx
 *   B5 (group beta_b):         (1/2) int i x^5 e^{-2x}/(g^3/8 - i x^3) dx
 * par shear = K3(beta) + (1/2) K3(beta_t), par bending = B5(beta_b),
 * perp shear = K3(beta_t), perp bending none (the integrals above). */
typedef enum mob_rot_kernel { MOB_ROT_K3, MOB_ROT_B5 } mob_rot_kernel;
typedef enum mob_rot_group {
	MOB_ROT_BETA, MOB_ROT_BETA_T, MOB_ROT_BETA_B
} mob_rot_group;
typedef struct mob_rot_term {
	double c;
	mob_rot_kernel kernel;
	mob_rot_group group;
} mob_rot_term;
#define MOB_ROT_MAX_TERMS 2

/* The terms of the shear (bend = 0) or bending part of kind (par or
 * perp), n of them (0: the part is 0); NULL and 0 for the coupling,
 * whose terms cancel and are computed apart. */
const mob_rot_term *mob_rotation_terms(mob_rot_kind kind, int bend, int *n);

/* The parts per eps^power (no eps) from the groups beta, beta_t, beta_b
 * of g; wall per eps^power as well (coupling: 0, its first order). */
int mob_rotation_groups_e(mob_rot_kind kind, const mob_groups *g,
			  mob_rotation *r);

/* The hard-wall limit per eps^power of each part (shear, bending). */
double mob_rotation_wall_part(mob_rot_kind kind, int bending);

/* The power of eps = R/z0 of the first order: 3 rotation, 2 coupling. */
int mob_rotation_power(mob_rot_kind kind);

/* The corrections of set p at angular frequency omega, eps^power
 * included: rotation per mu0^r = 1/(8 pi eta R^3), coupling per
 * 1/(8 pi eta R^2); wall the hard-wall value (coupling: eps^4/8). */
int mob_rotation_at(const mob_params *p, mob_rot_kind kind, double omega,
		    mob_rotation *r);

#endif
