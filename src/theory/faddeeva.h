/* faddeeva.h - the scaled complementary error function of a complex
 * argument, erfcx(u) = e^{u^2} erfc(u), in the closed right half-plane.
 *
 * erfcx(u) = w(i u) with Faddeeva's w(z) = e^{-z^2} erfc(-i z); it is
 * bounded there (|erfcx(u)| <= 1 for Re u >= 0) and decays like
 * 1/(sqrt(pi) u) for large |u|, so it neither overflows nor underflows
 * where e^{u^2} and erfc(u) separately would.  Evaluated by Gautschi's
 * method (SIAM J. Numer. Anal. 7, 187 (1970)): Laplace's continued
 * fraction, and inside a small region around 0 a truncated Taylor series
 * about a shifted point summed with the same recurrence.
 *
 * Accuracy: |error| <= MOB_ERFCX_REL |erfcx(u)| for Re u >= 0 and
 * |u| <= 1e150 (tests/test_bulk.c: against Arb's acb_hypgeom_erfc on a
 * polar grid of the half-plane, 1e-4 <= |u| <= 1e6, where the largest
 * error measured is 3.1e-13, on the imaginary axis near |u| = 5 where w
 * oscillates; deeper truncations do not lower it, so it is rounding).  Pure special function:
 * no allocation, no printing.
 */
#ifndef MOB_FADDEEVA_H
#define MOB_FADDEEVA_H

#include <complex.h>

#define MOB_ERFCX_REL 1e-12

/* erfcx(u) for Re u >= 0 (NaN for Re u < 0 or a NaN part; 0 for an
 * infinite u). */
double complex mob_faddeeva_erfcx(double complex u);

#endif
