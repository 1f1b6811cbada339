/* tol.h - tolerance classes and a uniform failure report for numeric
 * tests (after GSL's test_sf): each comparison names its tolerance, and a
 * failure prints what, expected, obtained, the error estimate and the
 * relative difference, so a failing run says everything at once. */
#ifndef MOB_TEST_TOL_H
#define MOB_TEST_TOL_H

#include <math.h>
#include <stdio.h>

#define TOL_EPS 2.220446049250313e-16

/* |got - want| <= tol |want| (or <= abs_floor when want is ~0).
 * Returns 1 when within; prints a report and returns 0 otherwise. */
static inline int tol_check(const char *what, double got, double want,
			    double err_est, double tol, double abs_floor)
{
	double diff = fabs(got - want);
	double allowed = fmax(tol * fabs(want), abs_floor);

	if (isfinite(got) && diff <= allowed)
		return 1;
	fprintf(stderr,
		"FAIL %s\n  expected %.17g\n  obtained %.17g\n  err est  %.3g\n"
		"  rel diff %.3g (tolerance %.3g, abs floor %.3g)\n",
		what, want, got, err_est, want != 0 ? diff / fabs(want) : diff,
		tol, abs_floor);
	return 0;
}

/* The error estimate must not be below the actual error (honest err). */
static inline int tol_err_honest(const char *what, double got, double want,
				 double err_est)
{
	double diff = fabs(got - want);

	/* allow the rounding of the comparison itself */
	if (diff <= err_est + 4 * TOL_EPS * fabs(want))
		return 1;
	fprintf(stderr,
		"DISHONEST %s\n  expected %.17g\n  obtained %.17g\n"
		"  err est  %.3g < actual %.3g\n",
		what, want, got, err_est, diff);
	return 0;
}

#endif
