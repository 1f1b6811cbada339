/* order.h - the (R/z0)^3, (R/z0)^4 and (R/z0)^5 terms of the
 * self-mobility near the membrane (order=3, order=5; first order is
 * parts.h).
 *
 * Faxén's theorem at both ends applied to the membrane-reflected
 * Green's function G*, eps = R/z0:
 *   Delta mu = [(1 + R^2/6 lap)(1 + R^2/6 lap') G*](x0, x0),
 * eps^1: G*; eps^3: (R^2/6)(lap + lap') G*; eps^5: (R^2/6)^2 lap lap' G*.
 * In the plane-wave representation (x = q z0) the reflected field of the
 * longitudinal and normal modes is (a + b q z) e^{-q z} with a, b linear
 * in (1, q z0) e^{-q z0}, so each Laplacian picks the coefficient of
 * q z (or q z0) times -2 q^2; the transverse mode (beta_t) is harmonic in
 * both points and gives nothing beyond first order.  What is left are
 * integrals over the same kernels as first order,
 *   area/shear  kS(x) = 2x/(2x + i beta)          (time T_l, r = 2x)
 *   bending     kB(x) = x^3/(x^3 + i beta_b^3/8)  (time T_b, r = x^3)
 * per R/z0 (the caller multiplies by R/z0, like parts.h):
 *   perp shear   + eps^2 (1/2) int x^3 e^{-2x} kS   - eps^4 (1/12) int x^4 e^{-2x} kS
 *   perp bending + eps^2 (1/2) int x^2 (1+x) e^{-2x} kB - eps^4 (1/12) int x^4 e^{-2x} kB
 *   par shear    + eps^2 (1/4) int x^2 (x-1) e^{-2x} kS - eps^4 (1/24) int x^4 e^{-2x} kS
 *   par bending  + eps^2 (1/4) int x^3 e^{-2x} kB      - eps^4 (1/24) int x^4 e^{-2x} kB
 * At a hard wall (k = 1) these are par 1/8 eps^3 - 1/16 eps^5 and perp
 * 1/2 eps^3 - 1/8 eps^5: the Rotne-Prager-Blake self-mobility.
 *
 * The second reflection (order 5, tools/order4_derivation.py): the
 * reflected flow's strain E at the sphere makes the force- and
 * torque-free sphere exert the stresslet S = -(20/3) pi eta R^3 E on the
 * fluid (Faxen's second law); its reflected flow at the sphere is the
 * eps^4 term.  Each reflection carries its own kernels, so the term is a
 * sum of products of two integrals over the kernels above and the
 * transverse one (mob_order_product rows, order.c).  At a hard wall it
 * is -45/256 eps^4 par (Faxen's exact series) and -135/256 eps^4 perp.
 * Its own corrections (Faxen's R^2 terms at either end, a third
 * reflection) are O(eps^6), so order=3 is right to eps^3 (its error is
 * O(eps^4)) and order=5 right to eps^5 (error O(eps^6); tests/
 * test_order.c measures both against the exact wall).  There is no
 * order=4: the eps^4 term alone would claim nothing more than order 5.
 *
 * Time domain (steady model): the kernels are k = r/(r + i omega T), so
 * each term c int P e^{-2x} k dx is, as at first order,
 *   Delta(t) = -c int P e^{-2x} g(r t/T) dx,  t Delta' with h for g,
 *   Delta mu(t)/mu0 = c int P e^{-2x} (r/T) e^{-r t/T} dx  (t > 0),
 * g and h of timedomain.h.  A product k1(x) k2(y) is the transform of
 * the convolution of the two exponentials (partial fractions in omega:
 * still exponentials in t), so a product term is a double integral of
 * a(x) b(y) e^{-2x-2y} times G, H or V/t of mob_order_pair_g_and_h.
 *
 * Method: the trapezoidal rule in ln x (quad.h), x from 1e-6 (times the
 * kernel's layer where it lies lower) to 40, step 0.075 (the nearest
 * singularity, of kB at arg x = -pi/6, makes the rule's error ~e^-44);
 * the cut ends are bounded and added to err.  Accuracy: relative ~1e-14
 * of each part of the term, err honest (against ref_order.c's closed
 * forms in Arb: `verify mobility ... order=3`); a few hundred nodes per
 * term, so order 3 costs about 6 times first order's table lookups
 * (bench rows mobility_order3, mobility_order5).  A product's double
 * integral in the time domain nests the same rule (its inner errors
 * summed with the outer weights): ~5e4 nodes a product, the contract
 * (1e-10) with room.  The extra terms are not defined for the unsteady
 * model (Faxén's operators change with fluid inertia): the callers
 * refuse order > 1 there.
 */
#ifndef MOB_ORDER_H
#define MOB_ORDER_H

#include "parts.h"
#include "result.h"

/* Which of first order's kernels a term integrates: the longitudinal
 * shear (area) kernel 2x/(2x + i beta), time T_l, rate r = 2x; the
 * bending kernel x^3/(x^3 + i beta_b^3/8), time T_b, rate r = x^3; or
 * the transverse shear kernel x/(x + i beta_t/2), time T_s, rate r = x
 * (only in the second reflection's strain). */
typedef enum mob_kernel_kind {
	MOB_KERNEL_AREA, MOB_KERNEL_BEND, MOB_KERNEL_TRANS
} mob_kernel_kind;

#define MOB_ORDER_NPOLY 5

/* One term: c eps^(power-1) int P(x) e^{-2x} k(x) dx per R/z0, P(x) =
 * sum poly[m] x^m.  The rows (order.c, n of them) are also what the Arb
 * reference (ref_order.c) evaluates, through closed forms in F_n. */
typedef struct mob_order_term {
	mob_dir dir;
	const char *part;	/* the part of parts.h it belongs to */
	int power;		/* 3 or 5 */
	mob_kernel_kind kernel;
	double c;
	double poly[MOB_ORDER_NPOLY];
} mob_order_term;

const mob_order_term *mob_order_terms(int *n);

/* One product term of the second reflection: c eps^3 (int a(x) e^{-2x}
 * k1(x) dx)(int b(y) e^{-2y} k2(y) dy) per R/z0, a = poly[0], b =
 * poly[1]; part of order 5 (the eps^4 term).  A product of a shear-type
 * and the bending kernel is put half in each part (two rows of c/2), so
 * that neither column depends on which reflection is which. */
typedef struct mob_order_product {
	mob_dir dir;
	const char *part;
	mob_kernel_kind kernel[2];
	double c;
	double poly[2][MOB_ORDER_NPOLY];
} mob_order_product;

const mob_order_product *mob_order_products(int *n);

/* The time functions of a product of two kernels at y1 = r1 t/T1, y2 =
 * r2 t/T2 (y >= 0, finite), as g and h (timedomain.h) of one:
 * G = int_0^t (1 - s/t) K12, H = t G', V = t K12(t), K12 the
 * convolution of r_i/T_i e^{-r_i s/T_i}; symmetric in y1, y2. */
void mob_order_pair_g_and_h(double y1, double y2, double *G, double *H);
double mob_order_pair_v(double y1, double y2);

/* The orders of the expansion in R/z0 that mobsh computes. */
#define MOB_ORDER_MAX 5
int mob_order_valid(int order);	/* 1, 3 or 5 */

/* Whether a part (by direction and name, "shear", "bending") has
 * higher-order terms: a part without them refuses order > 1. */
int mob_order_has_terms(mob_dir dir, const char *part);

/* The steady terms beyond first order of one part, per R/z0 (R/z0 is
 * g->ratio), up to order (1: exactly 0).  GSL_EDOM for an order not
 * valid or a part without terms. */
int mob_order_steady_e(mob_dir dir, const char *part, const mob_groups *g,
		       int order, mob_cresult *r);

/* The eps^4 term of the second reflection alone (the product rows, part
 * of order 5), per R/z0: what order 5 adds beyond one reflection. */
int mob_order_second_reflection_e(mob_dir dir, const char *part,
				  const mob_groups *g, mob_cresult *r);

/* The same in the time domain: Delta and t Delta' per R/z0 at t. */
int mob_order_td_e(mob_dir dir, const char *part, const mob_groups *g,
		   double t, int order, mob_td *r);

/* Delta mu(t)/mu0 per R/z0 (1/s), t > 0. */
int mob_order_vacf_e(mob_dir dir, const char *part, const mob_groups *g,
		     double t, int order, mob_result *r);

/* The hard-wall value of the terms beyond first order of the whole
 * direction, mu/mu0 - (1 + c1 eps): par eps^3/8 (- 45/256 eps^4 - eps^5/16),
 * perp eps^3/2 (- 135/256 eps^4 - eps^5/8); exact rationals. */
double mob_order_wall_extra(mob_dir dir, double ratio, int order);

/* mu/mu0 at a hard wall to the given order: 1 + c1 eps + the extra terms
 * (the zero-frequency mobility of every membrane; unlike first order, not
 * a bound on Re mu at other frequencies by construction, as the eps^3
 * terms have the other sign, but measured to be the least wherever it is
 * positive: guard.h). */
double mob_order_wall_mobility(mob_dir dir, double ratio, int order);

#endif
