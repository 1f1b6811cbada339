/* datafile.h - reading columns of a data file (measurements, simulations,
 * bench tables) for a figure overlay.
 *
 * A file is a whitespace-separated table (mobsh's own tsv and column
 * formats) or CSV, comma- or semicolon-separated (the separator is the
 * first of ';' and ',' that the first data or header line holds; cells
 * are trimmed, and "double quotes" around a cell are dropped).  Blank
 * lines and lines starting with '#' are skipped.  Columns are numbered
 * from 1 or named by the header: the first line that is not a comment
 * when one of its cells is not a number (a CSV header), else the first
 * comment line before the data other than "# units: ..." (mobsh's tsv
 * header "# t<TAB>msd ...").  Every row after the header must hold a
 * number in each column asked for: a text cell or a short row is an
 * error naming the line.  A file is read in bounded memory: at most
 * MOB_DATA_MAX_POINTS points and MOB_DATA_MAX_BYTES bytes, lines of at
 * most MOB_MAX_LINE bytes and no NUL bytes. */
#ifndef MOB_DATAFILE_H
#define MOB_DATAFILE_H

#include <stddef.h>
#include "errors.h"

#define MOB_DATA_MAX_POINTS 1000000
#define MOB_DATA_MAX_BYTES (256 << 20)
#define MOB_DATA_MAX_COLS 4
#define MOB_DATA_NAME_MAX 48

/* The columns asked for: x, y, then the error columns (3: y error;
 * 4: x error and y error, as gnuplot's xyerrorbars), each a 1-based
 * number, or 0 and a header name.  On an error about one of them,
 * mob_datafile_read_cols sets bad to its position (else -1), so that
 * the caller can point at it. */
typedef struct mob_data_cols {
	int n;
	int index[MOB_DATA_MAX_COLS];
	char name[MOB_DATA_MAX_COLS][MOB_DATA_NAME_MAX];
	int bad;
} mob_data_cols;

/* The columns of c, every row: v[k] (malloc'd, n values) is column k of
 * c.  On failure nothing is allocated. */
int mob_datafile_read_cols(const char *path, mob_data_cols *c,
			   double *v[MOB_DATA_MAX_COLS], size_t *n, mob_error *e);

/* The same, and v[c->n] the number of the line each row came from
 * (c->n < MOB_DATA_MAX_COLS), so that a caller checking the values can
 * name the line. */
int mob_datafile_read_cols_lines(const char *path, mob_data_cols *c,
				 double *v[MOB_DATA_MAX_COLS], size_t *n,
				 mob_error *e);

/* Columns xcol and ycol (1-based), as above. */
int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e);

/* The x and y columns of c, split into groups by the text of column
 * gcol (1-based; the bench table's method names, say): one group per
 * distinct value in order of appearance, at most max. */
typedef struct mob_data_group {
	char name[48];
	double *x, *y;
	size_t n, cap;
} mob_data_group;

int mob_datafile_read_groups_cols(const char *path, mob_data_cols *c,
				  int gcol, mob_data_group *groups, int max,
				  int *ngroups, mob_error *e);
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

/* The number s..end (end at a blank or the NUL after it) by the exact
 * fast path of the trace reader alone: [+-]digits[.digits][e[+-]digits]
 * with at most 19 significant digits, a significand w <= 2^53 and a
 * decimal exponent |e| <= 22, so that w and 10^|e| are exact doubles and
 * w * 10^e (or w / 10^-e) is one correctly rounded operation: strtod's
 * double, bit for bit (Clinger, PLDI 1990).  0, or -1 when the cell needs
 * strtod itself. */
int mob_datafile_fast_number(const char *s, const char *end, double *v);

#endif
