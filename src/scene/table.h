/* table.h - the table contract.  Every table is a header line of column
 * names, a units line "# units: ..." (one token per column, `1` for
 * dimensionless; left out when the caller has no units), then one row per
 * point, numbers with `precision` significant digits; several tables are
 * separated by a blank line.  Three layouts:
 *
 *   tsv     "# t<TAB>msd", "# units: s<TAB>m^2", rows tab-separated
 *   csv     "t,msd" (no '#': pandas takes it as the header),
 *           "# units: s,m^2" (a comment to pandas' comment='#' and to
 *           gnuplot), rows comma-separated, RFC 4180 quoting of text
 *   column  the tsv lines with every column right-aligned in a fixed
 *           width, two spaces apart: the width comes from the names, the
 *           units and the widest number the precision can print, never
 *           from the rows, so a table of 1e8 rows still streams.
 *
 * MOB_FMT_AUTO is column when the stream is a terminal, tsv otherwise. */
#ifndef MOB_TABLE_H
#define MOB_TABLE_H

#include <stddef.h>
#include <stdio.h>

typedef enum mob_table_fmt {
	MOB_FMT_AUTO, MOB_FMT_TSV, MOB_FMT_CSV, MOB_FMT_COLUMN
} mob_table_fmt;

#define MOB_TABLE_MAX_COLUMNS 32

typedef struct mob_table {
	FILE *out;
	mob_table_fmt fmt;                 /* resolved: never AUTO */
	int precision;
	int ncol;
	int width[MOB_TABLE_MAX_COLUMNS];  /* column layout only */
	long rows;
} mob_table;

/* The name of a layout ("auto", "tsv", ...); parse returns 0 and sets *f,
 * or -1 for an unknown name.  list writes the names, comma-separated. */
const char *mob_table_fmt_name(mob_table_fmt f);
int mob_table_fmt_parse(const char *name, mob_table_fmt *f);
void mob_table_fmt_list(char *buf, size_t n);

/* The layout a table written to out gets: f, or for AUTO column on a
 * terminal and tsv elsewhere. */
mob_table_fmt mob_table_fmt_resolve(mob_table_fmt f, FILE *out);

/* The widest text mob_table_format can give at this precision
 * ("-1.234e-300" is precision + 7 characters). */
int mob_table_number_width(int precision);

/* Writes the header lines (after a blank line unless first).  units may
 * be NULL (no units line); ncol is at most MOB_TABLE_MAX_COLUMNS. */
void mob_table_begin(mob_table *t, FILE *out, mob_table_fmt fmt,
		     int precision, const char **names, const char **units,
		     int ncol, int first);

/* The same for a table with text cells: min_width[i] > 0 is the longest
 * text column i will hold (NULL: numbers only). */
void mob_table_begin_widths(mob_table *t, FILE *out, mob_table_fmt fmt,
			    int precision, const char **names,
			    const char **units, const int *min_width, int ncol,
			    int first);

/* Writes one row of numbers, or of cells already formatted; returns
 * nonzero on a write error. */
int mob_table_row(mob_table *t, const double *row, int ncol);
int mob_table_row_cells(mob_table *t, const char *const *cells, int ncol);

/* Formats one number as the tables do (no "-0", "inf", never "nan"
 * silently: nan prints as "nan"). */
void mob_table_format(char *buf, size_t n, double v, int precision);

#endif
