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

/* A position trace for the estimators, read strictly: every line that
 * is not blank and does not start with '#' must hold a finite number in
 * column xcol (and in tcol when tcol > 0), else it is an error naming the
 * line; a trace may not skip rows silently.  At most max points; *t (NULL
 * when tcol is 0) and *x are malloc'd.  The same bounds on bytes, line
 * length and NUL bytes as mob_datafile_read. */
int mob_datafile_read_trace(const char *path, int tcol, int xcol, size_t max,
			    double **t, double **x, size_t *n, mob_error *e);

#endif
