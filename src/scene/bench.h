/* bench.h - speed against error: times each method on one core and
 * measures its error against the Arb references in the same run.
 * Prints the table `name points ns_per_point maxrelerr`: first a line per
 * bench entry of the quantity table (quantity.h: the row function against
 * the row's reference from the raw parameters; maxrelerr is the largest
 * relative error of any compared column, real and imaginary parts apart),
 * then the kernel lines (a kernel of every part of parts.h against its
 * reference twin, fed the same groups). */
#ifndef MOB_BENCH_H
#define MOB_BENCH_H

#include <signal.h>
#include <stdio.h>
#include "table.h"

enum { MOB_BENCH_FAILED = -1, MOB_BENCH_CANCELLED = -2 };

/* scale multiplies the number of timed points.  Returns 0, MOB_BENCH_FAILED
 * when a computation failed, or MOB_BENCH_CANCELLED when *cancel (may be
 * NULL) became nonzero; it is looked at every few points, so Ctrl-C stops
 * even the longest case at once.  Rows already printed stay printed. */
int mob_bench_run(FILE *out, mob_table_fmt fmt, int precision,
		  int first_table, double scale,
		  volatile sig_atomic_t *cancel);

/* What a run times and compares: scale multiplies the timed points;
 * samples >= 0 compares that many points of each line with the
 * reference instead of the line's own count (the tests use 1). */
typedef struct mob_bench_opts {
	double scale;
	long samples;
} mob_bench_opts;

int mob_bench_run_opts(FILE *out, mob_table_fmt fmt, int precision,
		       int first_table, const mob_bench_opts *opts,
		       volatile sig_atomic_t *cancel);

#endif
