/* bench.h - speed against error: times each method on one core and
 * measures its error against the Arb references in the same run.
 * Prints the table `name points ns_per_point maxrelerr`. */
#ifndef MOB_BENCH_H
#define MOB_BENCH_H

#include <stdio.h>

/* scale multiplies the number of timed points.  Returns 0, or -1 when a
 * computation failed. */
int mob_bench_run(FILE *out, int precision, int first_table, double scale);

#endif
