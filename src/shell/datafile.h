/* datafile.h - reading two columns of a whitespace-separated data file
 * (measurements, simulations, bench tables) for a figure overlay. */
#ifndef MOB_DATAFILE_H
#define MOB_DATAFILE_H

#include <stddef.h>
#include "errors.h"

#define MOB_DATA_MAX_POINTS 1000000
#define MOB_DATA_MAX_BYTES (256 << 20)

/* Columns xcol and ycol (1-based) of every line that is not blank and
 * does not start with '#'; lines where either column is not a number are
 * skipped (a header, a text column).  *x and *y are malloc'd.  A file is
 * read in bounded memory: at most MOB_DATA_MAX_POINTS points and
 * MOB_DATA_MAX_BYTES bytes, lines of at most MOB_MAX_LINE bytes and no
 * NUL bytes (anything else is no text table, and an error). */
int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e);

/* The same, split into groups by the text of column gcol (1-based; the
 * bench table's method names, say): one group per distinct value in
 * order of appearance, at most max. */
typedef struct mob_data_group {
	char name[48];
	double *x, *y;
	size_t n, cap;
} mob_data_group;

int mob_datafile_read_groups(const char *path, int xcol, int ycol, int gcol,
			     mob_data_group *groups, int max, int *ngroups,
			     mob_error *e);
void mob_datafile_free_groups(mob_data_group *groups, int n);

#endif
