/* expint.c - scaled complex exponential integrals F_n(z) = e^z E_n(z).
 *
 * Regimes (z first reflected into the closed upper half plane, since
 * F_n(conj z) = conj F_n(z); the sign of Im z picks the side of the cut):
 *
 *   asymptotic  |z| >= 30, when the series sum (-1)^k (n)_k / z^(k+1)
 *               reaches eps with n + K <= |z|/2 terms and the Stokes term
 *               2 pi i (-z)^(n-1) e^z / (n-1)! that it misses is negligible;
 *   power       |z| <= 1, or the strip around the negative real axis with
 *   series      |z| + Re z <= 2, where the terms of E_n's series cancel by
 *               at most e^2 (they have one sign on the axis itself);
 *   continued   everywhere else (the CF converges like
 *   fraction    exp(-4 sqrt(k |z|) cos(arg z / 2)), fast off the strip).
 *
 * Error bounds count the rounding of each step, the truncation of the
 * series and the convergence of the CF; they are bounds on |error| of the
 * complex value and are reported for both parts.
 */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "expint.h"

#define EPS MOB_EPS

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

static void set_result(mob_cresult *r, double complex val, double err)
{
	r->val = val;
	r->err_re = err;
	r->err_im = err;
}

/* Asymptotic series; returns 0 (and leaves r alone) when it cannot reach
 * full accuracy at this z.  Remainder = t_K z F_{n+K}(z) (from the
 * recurrence F_m = (1 - m F_{m+1})/z) and |z F_m| <= 2 for |z| >= 2m away
 * from the Stokes line; near it the Stokes term is added to the bound. */
static int asymptotic(int n, double complex z, double az, mob_cresult *r)
{
	double log_stokes = 0.0;
	double complex w = 1.0 / z, t = w, sum = w;
	double roundoff = 0.0, at = 1.0 / az;
	int k, kmax = (int)(0.5 * az) - n;

	if (creal(z) < 0.0) {
		/* Stokes term relative to |F| ~ 1/|z| */
		log_stokes = log(2.0 * M_PI) + n * log(az) + creal(z)
			     - log_fact[n - 1];
		if (log_stokes > log(EPS / 16))
			return 0;
	}
	for (k = 1; k <= kmax; k++) {
		t *= -(double)(n + k - 1) * w;
		at *= (n + k - 1) / az;
		if (at <= 0.0625 * EPS * cabs(sum)) {
			double err = 2.0 * at + roundoff
				     + 2.0 * EPS * cabs(sum);
			if (creal(z) < 0.0)
				err += exp(log_stokes) / az;
			set_result(r, sum, err);
			return 1;
		}
		sum += t;
		roundoff += (2.0 * k + 2.0) * EPS * at;
	}
	return 0;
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
		double at = cabs(t);

		if (k == n - 1) {
			sum += t * (psi_int[n - 1] - logz);
			abssum += at * (fabs(psi_int[n - 1]) + cabs(logz))
				  * (2.0 * k + 4.0);
		} else {
			double a = at / fabs(k - n + 1.0);
			double tail;

			sum -= t / (double)(k - n + 1);
			abssum += a * (2.0 * k + 3.0);
			/* the rest is below a geometric series of ratio az/(k+2) */
			tail = a * (k + 2.0) / (k + 2.0 - az);
			if (k > n - 1 && k + 2.0 > 2.0 * az
			    && tail <= 0.0625 * EPS * cabs(sum)) {
				abssum += tail / EPS;
				break;
			}
		}
		t *= -z / (double)(k + 1);
	}
	ez = cexp(z);
	val = ez * sum;
	err = cabs(ez) * EPS * abssum + 4.0 * EPS * cabs(val);
	set_result(r, val, err);
}

/* The CF's tail from depth N down, backwards (far more stable than
 * Lentz's forward product: measured <= ~7 eps against ~200 eps at depth
 * 1000).  Run from two starting tails, 0 and the next approximant, whose
 * results differ by about one step of convergence. */
static void cf_backward(int n, double complex z, int depth,
			double complex *h0, double complex *h1)
{
	double complex t0 = 0.0, t1, zn = z + n;
	int i;

	t1 = -(double)(depth + 1) * (n + depth) / (zn + 2.0 * (depth + 1));
	for (i = depth; i >= 1; i--) {
		double an = -(double)i * (n - 1 + i);

		t0 = an / (zn + 2.0 * i + t0);
		t1 = an / (zn + 2.0 * i + t1);
	}
	*h0 = 1.0 / (zn + t0);
	*h1 = 1.0 / (zn + t1);
}

/* F_n(z) by the even contraction of E_n's continued fraction (A&S 5.1.22):
 *   F_n = 1/(z + n - 1 n/(z + n + 2 - 2 (n + 1)/(z + n + 4 - ...))).
 * Approximant k errs by ~exp(-4 s sqrt(k)), s = Re sqrt(z), so k ~
 * (39/4s)^2 reaches eps; the step-to-step change times 1/(1 - ratio)
 * bounds the truncation, and the depth is doubled until it is small. */
static int cont_frac(int n, double complex z, double az, mob_cresult *r)
{
	double s = sqrt(0.5 * (az + creal(z))), q = 9.75 / s;
	int depth = (int)(q * q) + 4, tries;

	for (tries = 0; tries < 6; tries++, depth *= 2) {
		double complex h0, h1;
		double trunc, ah;

		cf_backward(n, z, depth, &h0, &h1);
		ah = cabs(h0);
		trunc = cabs(h1 - h0)
			* (1.0 + 0.5 * sqrt((double)depth) / s);
		if (trunc <= 0.25 * EPS * ah) {
			/* rounding measured below ~7 eps; bound it by depth */
			set_result(r, h0, trunc + (8.0 + 0.5 * sqrt(depth))
					      * EPS * ah);
			return GSL_SUCCESS;
		}
		if (tries == 5) {
			set_result(r, h0, trunc + ah * EPS);
			break;
		}
	}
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
	if (az >= 30.0 && asymptotic(n, z, az, r))
		return GSL_SUCCESS;
	if (az <= 1.0 || (creal(z) < 0.0 && az + creal(z) <= 2.0)) {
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

/* One step down, F_n = (1 - n F_{n+1}) / z, with its error. */
static void step_down(int n, double complex z, double az,
		      double complex f1, double e1,
		      double complex *f, double *e)
{
	double complex q = 1.0 - n * f1;

	*f = q / z;
	*e = (n * e1 + EPS * (n * cabs(f1) + cabs(q))) / az
	     + 3.0 * EPS * cabs(*f);
}

/* One step up, F_{n+1} = (1 - z F_n) / n, with its error. */
static void step_up(int n, double complex z, double az,
		    double complex f0, double e0,
		    double complex *f, double *e)
{
	double complex q = 1.0 - z * f0;

	*f = q / n;
	*e = (az * e0 + EPS * (2.0 * az * cabs(f0) + cabs(q))) / n
	     + EPS * cabs(*f);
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
		for (n = n_lo; n <= n_hi; n++)
			if (n != m)
				status = mob_expint_scaled_e(n, z, &r[n - n_lo]);
		return status;
	}
	f = r[m - n_lo].val;
	e = hypot(r[m - n_lo].err_re, r[m - n_lo].err_im);
	for (n = m - 1; n >= n_lo; n--) {
		step_down(n, z, az, f, e, &f, &e);
		set_result(&r[n - n_lo], f, e);
	}
	f = r[m - n_lo].val;
	e = hypot(r[m - n_lo].err_re, r[m - n_lo].err_im);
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
