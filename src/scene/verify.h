/* verify.h - recompute a table from the raw parameters in Arb (each
 * quantity's reference row, refrows.h) and print, per column, the observed
 * error of the fast path next to its error estimate: the user's own proof
 * that the digits are right.  The table: the exact inputs (f, omega, t;
 * compared for equality), the reference value of the column a plot draws,
 * then obs.NAME and est.NAME (relative) for every other column but err. */
#ifndef MOB_VERIFY_H
#define MOB_VERIFY_H

#include <stdio.h>
#include "quantity.h"
#include "series.h"
#include "table.h"

typedef struct mob_verify_summary {
	int status;        /* GSL status of the first failure, or 0 */
	long values;       /* values compared */
	long above;        /* values whose observed error exceeds the estimate */
	double max_obs;    /* largest observed relative error */
	double max_est;    /* largest estimated relative error */
	char message[160];
} mob_verify_summary;

/* Prints verify's table for rq and its summary line: every column of the
 * quantity's row (quantity.h) against the quantity's reference row
 * (refrows.h), each against its own estimate. */
int mob_verify_run(const mob_params *p, const mob_request *rq, FILE *out,
		   mob_table_fmt fmt, int precision, int first_table,
		   volatile sig_atomic_t *cancel, mob_verify_summary *sum);

/* The same with a given fast row and reference row (the tests feed it a
 * perturbed fast path). */
int mob_verify_run_with(const mob_params *p, const mob_request *rq,
			mob_row_fn row, mob_ref_row_fn ref_row, FILE *out,
			mob_table_fmt fmt, int precision, int first_table,
			volatile sig_atomic_t *cancel, mob_verify_summary *sum);

/* How many points verify takes from rq's range when the user gives no
 * n=: a reference row costs seconds at order=exact in the time domain
 * (the solver's reference route at ~2000 frequencies a point), 3 there,
 * else 21. */
long mob_verify_default_points(const mob_request *rq);

/* Relative error of got against want (absolute when want is 0). */
double mob_verify_relerr(double got, double want);

#endif
