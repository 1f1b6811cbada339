/* faddeeva.c - erfcx(u) = w(i u) by Gautschi's method (faddeeva.h). */
#include <math.h>
#include "faddeeva.h"

/* The half-axes of the region (an ellipse) where the continued fraction alone
 * converges too slowly and the Taylor shift is used (Gautschi's values
 * with the deeper truncations of Poppe & Wijers, ACM TOMS 16, 38 (1990)). */
#define X_LIM 5.33
#define Y_LIM 4.29

/* w(z) for Re z >= 0, Im z >= 0.  Continued fraction
 * w(z) = (i/sqrt(pi)) / (z - (1/2)/(z - 1/(z - (3/2)/(z - ...)))),
 * run backwards as r <- (1/2)/(h - i z + (n + 1) r); with h > 0 it
 * gives w at z + i h, and the partial sums s <- r ((2h)^n + s) are the
 * Taylor series about that point taken back to z. */
static double complex w_first_quadrant(double x, double y)
{
	double complex mz = CMPLX(y, -x); /* -i z */
	double complex r = 0, s = 0;
	double h = 0, lambda = 0;
	int N = 0, nu;

	double qrho = (x / X_LIM) * (x / X_LIM) + (y / Y_LIM) * (y / Y_LIM);

	if (qrho < 1) {
		double q = (1 - y / Y_LIM) * sqrt(1 - qrho);

		h = 1.88 * q;
		N = 7 + (int)(34 * q);
		nu = 16 + (int)(26 * q);
		lambda = pow(2 * h, N);
	} else {
		nu = 3 + (int)(1442 / (26 * sqrt(qrho) + 77));
	}
	for (int n = nu; n >= 0; n--) {
		r = 0.5 / (h + mz + (n + 1) * r);
		if (h > 0 && n <= N) {
			s = r * (lambda + s);
			lambda /= 2 * h;
		}
	}
	return M_2_SQRTPI * (h > 0 ? s : r);
}

double complex mob_faddeeva_erfcx(double complex u)
{
	double x = -cimag(u), y = creal(u); /* z = i u */

	if (isnan(x) || isnan(y) || y < 0)
		return CMPLX(NAN, NAN);
	if (isinf(x) || isinf(y))
		return 0;
	if (x >= 0)
		return w_first_quadrant(x, y);
	return conj(w_first_quadrant(-x, y)); /* w(-conj z) = conj w(z) */
}
