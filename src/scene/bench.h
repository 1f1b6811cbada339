/* bench.h - speed against error: times each method on one core and
 * measures its error against the Arb references in the same run.
 * Prints the table `name points ns_per_point maxrelerr`. */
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

#endif
