/* result.h - values that carry their error (GSL's {val, err} pattern).
 *
 * Every theory function that is not exact returns a GSL status
 * (GSL_SUCCESS, GSL_EDOM, GSL_EMAXITER, ...) and fills one of these.
 * err is an absolute error bound on val (for complex values: on the real
 * and on the imaginary part separately, so that a tiny real part next to a
 * large imaginary part still has an honest relative error).
 */
#ifndef MOB_RESULT_H
#define MOB_RESULT_H

#include <complex.h>

typedef struct mob_result {
	double val;
	double err;
} mob_result;

typedef struct mob_cresult {
	double complex val;
	double err_re;
	double err_im;
} mob_cresult;

/* Which way the particle moves relative to the membrane plane. */
typedef enum mob_dir { MOB_PAR = 0, MOB_PERP = 1 } mob_dir;

#define MOB_EPS 2.220446049250313e-16

#endif
