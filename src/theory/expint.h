/* expint.h - scaled complex exponential integrals F_n(z) = e^z E_n(z).
 *
 * E_n(z) = int_1^inf e^{-z t} t^{-n} dt, continued analytically to the plane
 * cut along the negative real axis.  On the cut the sign of the imaginary
 * zero picks the side (+0: upper, arg z = pi; -0: lower, arg z = -pi), as
 * C99's csqrt does.  The scaling by e^z keeps F_n finite wherever E_n
 * overflows or underflows (|z| up to 1e15 and beyond).
 *
 * Accuracy: relative error <= 1e-14 for |arg z| <= 5 pi/6 and <= 1e-13 up
 * to the cut, for 1e-12 <= |z| <= 1e15 and 1 <= n <= MOB_EXPINT_NMAX.
 * Pure special function: no allocation, no printing.
 */
#ifndef MOB_EXPINT_H
#define MOB_EXPINT_H

#include <complex.h>
#include "result.h"

#define MOB_EXPINT_NMAX 12

/* F_n(z).  GSL_EDOM for n < 1, n > MOB_EXPINT_NMAX, z = 0 with n = 1, or a
 * non-finite z. err_re/err_im bound the error of each part; both are the
 * same bound on |error| of the complex value, so a part much smaller than
 * |F_n| (Re F_n(i b) ~ n/b^2) is better had from a recurrence. */
int mob_expint_scaled_e(int n, double complex z, mob_cresult *r);

/* F_n(z) for n = n_lo..n_hi at one z (r has n_hi - n_lo + 1 entries), by a
 * recurrence run in its stable direction; cheaper than separate calls.
 * GSL_EDOM (and NaN entries when the range is valid) when any n of the
 * range is, e.g. z = 0 with n_lo = 1. */
int mob_expint_scaled_range_e(int n_lo, int n_hi, double complex z,
			      mob_cresult *r);

/* Value-only convenience form (NaN on a domain error). */
double complex mob_expint_scaled(int n, double complex z);

#endif
