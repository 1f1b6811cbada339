/* datafile.h - reading two columns of a whitespace-separated data file
 * (measurements, simulations, bench tables) for a figure overlay. */
#ifndef MOB_DATAFILE_H
#define MOB_DATAFILE_H

#include <stddef.h>
#include "errors.h"

#define MOB_DATA_MAX_POINTS 1000000

/* Columns xcol and ycol (1-based) of every line that is not blank and
 * does not start with '#'; lines where either column is not a number are
 * skipped (a header, a text column).  *x and *y are malloc'd. */
int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e);

#endif
