/* expint.c - scaled complex exponential integrals F_n(z) = e^z E_n(z).
 *
 * Regimes (z first reflected into the closed upper half plane, since
 * F_n(conj z) = conj F_n(z); the sign of Im z picks the side of the cut):
 *
 *   asymptotic  |z| >= asym_min[n] (51..89), where the series
 *               sum (-1)^k (n)_k / z^(k+1) reaches eps with n + K <= |z|/2
 *               terms, unless the Stokes term 2 pi i (-z)^(n-1) e^z/(n-1)!
 *               that it misses is not negligible (near the cut);
 *   power       |z| + Re z <= 2 (|z| <= 1 at least, a strip around the
 *   series      negative real axis), where the terms of E_n's series,
 *               summing to ~e^|z|/|z| against |E_n| ~ e^-Re z/|z|, cancel
 *               by at most e^2 (on the axis itself they have one sign);
 *   continued   everywhere else, evaluated backwards (the approximants
 *   fraction    converge like exp(-4 Re sqrt(k z)), so the strip bounds
 *               the depth by ~110).
 *
 * Error bounds count the rounding of each step, the truncation of the
 * series and the convergence of the CF; they bound |error| of the complex
 * value and are reported for both parts.  Magnitudes in the loops are l1
 * norms, |a| <= |re a| + |im a| <= sqrt(2) |a|, to avoid hypot.
 */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "expint.h"

#define EPS MOB_EPS
#define PI 3.14159265358979323846	/* M_PI and M_LN2 are not C11 */
#define LN2 0.69314718055994530942

/* psi(n) = -gamma + sum_{j<n} 1/j, n = 1..12 (index n - 1). */
static const double psi_int[MOB_EXPINT_NMAX] = {
	-5.77215664901532866e-01, 4.22784335098467134e-01,
	9.22784335098467134e-01, 1.25611766843180050e+00,
	1.50611766843180050e+00, 1.70611766843180046e+00,
	1.87278433509846720e+00, 2.01564147795561022e+00,
	2.14064147795561022e+00, 2.25175258906672093e+00,
	2.35175258906672102e+00, 2.44266167997581185e+00,
};

/* log((n-1)!) for n = 1..12 (index n - 1). */
static const double log_fact[MOB_EXPINT_NMAX] = {
	0.0, 0.0, 6.93147180559945309e-01, 1.79175946922805500e+00,
	3.17805383034794562e+00, 4.78749174278204599e+00,
	6.57925121201010100e+00, 8.52516136106541430e+00,
	1.06046029027452502e+01, 1.28018274800814696e+01,
	1.51044125730755153e+01, 1.75023078458738858e+01,
};

/* Smallest |z| at which the asymptotic series reaches 0.03 eps relative
 * with n + K <= |z|/2 terms (computed with mpmath, index n - 1). */
static const double asym_min[MOB_EXPINT_NMAX] = {
	51, 56, 60, 64, 68, 71, 74, 78, 80, 84, 86, 89,
};

/* A subnormal result is rounded absolutely: allow a few of its ulps. */
static void set_result(mob_cresult *r, double complex val, double err)
{
	r->val = val;
	r->err_re = err + 4 * DBL_TRUE_MIN;
	r->err_im = err + 4 * DBL_TRUE_MIN;
}

static double l1(double complex a)
{
	return fabs(creal(a)) + fabs(cimag(a));
}

/* 1/w by Smith's method, rescaled near the overflow threshold: no
 * overflow for any finite nonzero w (the result may be subnormal). */
static double complex inverse(double complex w)
{
	double a = creal(w), b = cimag(w), q, d;

	if (fabs(a) > 1e300 || fabs(b) > 1e300) {
		double complex v = inverse(CMPLX(ldexp(a, -64), ldexp(b, -64)));

		return CMPLX(ldexp(creal(v), -64), ldexp(cimag(v), -64));
	}
	if (fabs(a) >= fabs(b)) {
		q = b / a;
		d = 1.0 / (a + b * q);
		return CMPLX(d, -q * d);
	}
	q = a / b;
	d = 1.0 / (a * q + b);
	return CMPLX(q * d, -d);
}

/* u * v without the NaN-checking library call (__muldc3). */
static double complex cmul(double complex u, double complex v)
{
	return CMPLX(creal(u) * creal(v) - cimag(u) * cimag(v),
		     creal(u) * cimag(v) + cimag(u) * creal(v));
}

/* Asymptotic series; returns 0 (and leaves r alone) when the Stokes term
 * is not negligible.  The remainder is at most the first neglected term
 * for Re z >= 0, and (1 + chi(n + K)) times it up to the cut, with
 * chi(p) = sqrt(pi) Gamma(p/2 + 1)/Gamma(p/2 + 1/2) <= sqrt(pi (p/2 + 1))
 * (Olver's bounds, DLMF 2.11(ii), 8.20(i)); the Stokes term is added too.
 * The terms fall by >= 2 each, so |sum| >= (1 - 2n/|z|)/|z| >= 0.7/|z|. */
static int asymptotic(int n, double complex z, double az, mob_cresult *r)
{
	double log_stokes = 0.0;
	double complex w = inverse(z), t = w, sum = w;
	double roundoff = 0.0, at = 1.0 / az, stop = 0.03 * EPS / az;
	/* n + K <= |z|/2; beyond 1e4 a few terms reach eps anyway */
	int k, kmax = (az < 1e4 ? (int)(0.5 * az) : 5000) - n;

	if (creal(z) < 0.0) {
		/* log of the Stokes term relative to |F| ~ 1/|z|, first with
		 * log|z| <= e ln 2 (|z| = f 2^e, f < 1) to skip log and exp */
		int e;

		frexp(az, &e);
		log_stokes = 1.8378770664093453 + n * e * LN2 + creal(z)
			     - log_fact[n - 1];
		if (log_stokes > -40.0)
			log_stokes = 1.8378770664093453 + n * log(az)
				     + creal(z) - log_fact[n - 1];
		if (log_stokes > -40.0)		/* e^-40 = 4e-18 */
			return 0;
	}
	for (k = 1; k <= kmax; k++) {
		double m = n + k - 1;

		t = -m * cmul(t, w);
		at *= m / az;
		if (at <= stop)
			break;
		sum += t;
		roundoff += (2.0 * k + 2.0) * at;
	}
	if (k > kmax)		/* cannot happen for |z| >= asym_min[n] */
		return 0;
	/* terms' recurrence, the summation, and the final rounding */
	roundoff = at + EPS * (roundoff + 4.0 * l1(sum));
	if (creal(z) < 0.0)	/* 4.3e-18 >= e^log_stokes */
		roundoff += at * sqrt(PI * (0.5 * (n + k) + 1.0))
			    + 4.3e-18 / az;
	set_result(r, sum, roundoff);
	return 1;
}

/* E_n(z) by its power series (A&S 5.1.12),
 *   E_n = (-z)^(n-1)/(n-1)! [psi(n) - log z]
 *         - sum_{k != n-1} (-z)^k / ((k - n + 1) k!),
 * times e^z.  The k-th term carries ~(2k + 2) eps from its recurrence. */
static void series(int n, double complex z, double az, mob_cresult *r)
{
	double complex t = 1.0, sum = 0.0, logz = clog(z), ez, val;
	double abssum = 0.0, err;
	int k;

	for (k = 0;; k++) {
		double at = l1(t);

		if (k == n - 1) {
			sum += cmul(t, psi_int[n - 1] - logz);
			abssum += at * (fabs(psi_int[n - 1]) + l1(logz))
				  * (2.0 * k + 4.0);
		} else {
			double rk = 1.0 / (k - n + 1.0);
			double a = at * fabs(rk), tail;

			sum -= rk * t;
			abssum += a * (2.0 * k + 3.0);
			/* the rest is below a geometric series of ratio
			 * az/(k+2); l1 norms misstate by sqrt 2 at most */
			tail = a * (k + 2.0) / (k + 2.0 - az);
			if (k > n - 1 && k + 2.0 > 2.0 * az
			    && tail <= 0.03 * EPS * l1(sum)) {
				abssum += 2.0 * tail / EPS;
				break;
			}
		}
		t = cmul(t, z) * (-1.0 / (k + 1));
	}
	ez = cexp(z);
	val = cmul(ez, sum);
	err = cabs(ez) * EPS * abssum + 4.0 * EPS * cabs(val);
	set_result(r, val, err);
}

/* The CF's tail from depth N down, backwards (far more stable than
 * Lentz's forward product: measured <= ~7 eps against ~200 eps at depth
 * 1000), as a ratio P/Q so that a step, P <- a Q, Q <- b Q + P, needs no
 * division (it is the same map, t = a/(b + t), on P/Q); rescaled every
 * 8 steps.  Two starting tails, 0 and the next approximant: their results
 * differ by about one step of convergence, and that difference is known
 * without rounding noise from det = p0 q1 - p1 q0, which a step multiplies
 * by -a: t0 - t1 = det/(q0 q1), h0 - h1 = (t1 - t0) h0 h1.  *dh gets
 * |h0 - h1|. */
static void cf_backward(int n, double complex z, int depth,
			double complex *h0, double *dh)
{
	double complex zn = z + n, p0 = 0.0, q0 = 1.0, p1, q1, b, tmp, h1;
	double det;
	int i;

	p1 = -(double)(depth + 1) * (n + depth);
	q1 = zn + 2.0 * (depth + 1);
	det = -creal(p1);
	for (i = depth; i >= 1; i--) {
		double a = -(double)i * (n - 1 + i);

		b = zn + 2.0 * i;
		tmp = a * q0;
		q0 = cmul(b, q0) + p0;
		p0 = tmp;
		tmp = a * q1;
		q1 = cmul(b, q1) + p1;
		p1 = tmp;
		det *= -a;
		if ((i & 7) == 0) {	/* |b|^8 < 1e21: no overflow between */
			double s0 = 1.0 / l1(q0), s1 = 1.0 / l1(q1);

			p0 *= s0;
			q0 *= s0;
			p1 *= s1;
			q1 *= s1;
			det *= s0 * s1;
		}
	}
	/* h = 1/(zn + p/q) = q/(zn q + p) */
	*h0 = cmul(q0, inverse(cmul(zn, q0) + p0));
	h1 = cmul(q1, inverse(cmul(zn, q1) + p1));
	*dh = fabs(det) / (cabs(q0) * cabs(q1)) * cabs(*h0) * cabs(h1);
}

/* F_n(z) by the even contraction of E_n's continued fraction (A&S 5.1.22):
 *   F_n = 1/(z + n - 1 n/(z + n + 2 - 2 (n + 1)/(z + n + 4 - ...))).
 * Approximant k errs by ~exp(-4 s sqrt(k)), s = Re sqrt(z); the depth
 * 1.1 (9.75/s)^2 + 6 + n/2 was fitted to the depth that passes the check
 * (the step-to-step change times 1/(1 - ratio) bounds the truncation). */
static int cont_frac(int n, double complex z, double az, mob_cresult *r)
{
	double s = sqrt(0.5 * (az + creal(z))), q = 9.75 / s;
	double complex h0 = 0.0;
	double trunc = 0.0, ah = 0.0, dh;
	int depth = (int)(1.1 * q * q + 6.0 + 0.5 * n), tries;

	for (tries = 0; tries < 8; tries++, depth += depth / 2) {
		cf_backward(n, z, depth, &h0, &dh);
		ah = cabs(h0);
		trunc = dh * (1.0 + 0.5 * sqrt((double)depth) / s);
		if (trunc <= 0.25 * EPS * ah) {
			/* rounding measured below ~7 eps; bound it by depth */
			set_result(r, h0, trunc + (8.0 + 0.5 * sqrt(depth))
					      * EPS * ah);
			return GSL_SUCCESS;
		}
	}
	set_result(r, h0, trunc + ah * EPS);
	return GSL_EMAXITER;
}

static int bad_args(int n, double complex z)
{
	return n < 1 || n > MOB_EXPINT_NMAX || !isfinite(creal(z))
	       || !isfinite(cimag(z)) || (n == 1 && z == 0.0);
}

/* F_n for z in the closed upper half plane (Im z = +0 included). */
static int scaled_upper(int n, double complex z, mob_cresult *r)
{
	double az = cabs(z);

	if (az == 0.0) {
		set_result(r, 1.0 / (n - 1), 0.5 * EPS / (n - 1));
		return GSL_SUCCESS;
	}
	if (az >= asym_min[n - 1] && asymptotic(n, z, az, r))
		return GSL_SUCCESS;
	if (az + creal(z) <= 2.0) {
		series(n, z, az, r);
		return GSL_SUCCESS;
	}
	return cont_frac(n, z, az, r);
}

int mob_expint_scaled_e(int n, double complex z, mob_cresult *r)
{
	int lower, status;

	if (bad_args(n, z)) {
		set_result(r, NAN, NAN);
		return GSL_EDOM;
	}
	lower = signbit(cimag(z));
	status = scaled_upper(n, lower ? conj(z) : z, r);
	if (lower)
		r->val = conj(r->val);
	return status;
}

/* One step down, F_n = (1 - n F_{n+1}) / z, with its error; w = 1/z
 * (carrying ~2 eps), l1 norms bound the moduli from above. */
static void step_down(int n, double complex w, double aw,
		      double complex f1, double e1,
		      double complex *f, double *e)
{
	double complex q = 1.0 - n * f1;

	*f = cmul(q, w);
	*e = (n * e1 + EPS * (n * l1(f1) + l1(q))) * aw
	     + 4.0 * EPS * l1(*f);
}

/* One step up, F_{n+1} = (1 - z F_n) / n, with its error. */
static void step_up(int n, double complex z, double az,
		    double complex f0, double e0,
		    double complex *f, double *e)
{
	double complex q = 1.0 - cmul(z, f0);

	*f = q * (1.0 / n);
	*e = (az * e0 + EPS * (2.0 * l1(z) * l1(f0) + l1(q))) / n
	     + 2.0 * EPS * l1(*f);
}

/* The recurrence is run away from m ~ |z| in both directions: downwards
 * it damps errors by n/|z| < 1, upwards by |z|/n < 1. */
int mob_expint_scaled_range_e(int n_lo, int n_hi, double complex z,
			      mob_cresult *r)
{
	double az = cabs(z), e;
	double complex f;
	int m, n, status;

	if (n_lo > n_hi || bad_args(n_lo, z) || bad_args(n_hi, z)) {
		/* r's length is only known for a valid range */
		for (n = n_lo; n >= 1 && n <= n_hi && n_hi <= MOB_EXPINT_NMAX;
		     n++)
			set_result(&r[n - n_lo], NAN, NAN);
		return GSL_EDOM;
	}
	m = az < n_lo ? n_lo : (az > n_hi ? n_hi : (int)az);
	status = mob_expint_scaled_e(m, z, &r[m - n_lo]);
	if (status || az == 0.0) {
		/* each n on its own; report the first failure */
		for (n = n_lo; n <= n_hi; n++) {
			int s = n == m ? status : mob_expint_scaled_e(n, z,
							&r[n - n_lo]);

			if (s && !status)
				status = s;
		}
		return status;
	}
	f = r[m - n_lo].val;
	e = r[m - n_lo].err_re + r[m - n_lo].err_im;
	if (m > n_lo) {
		double complex w = inverse(z);

		for (n = m - 1; n >= n_lo; n--) {
			step_down(n, w, 1.0 / az, f, e, &f, &e);
			set_result(&r[n - n_lo], f, e);
		}
	}
	f = r[m - n_lo].val;
	e = r[m - n_lo].err_re + r[m - n_lo].err_im;
	for (n = m; n < n_hi; n++) {
		step_up(n, z, az, f, e, &f, &e);
		set_result(&r[n + 1 - n_lo], f, e);
	}
	return GSL_SUCCESS;
}

double complex mob_expint_scaled(int n, double complex z)
{
	mob_cresult r;

	if (mob_expint_scaled_e(n, z, &r) != GSL_SUCCESS)
		return NAN;
	return r.val;
}
