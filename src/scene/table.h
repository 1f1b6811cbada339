/* table.h - the table contract: a header line "# name1<TAB>name2 ...",
 * then one row per point, numbers with `precision` significant digits,
 * tab-separated; several tables separated by a blank line. */
#ifndef MOB_TABLE_H
#define MOB_TABLE_H

#include <stdio.h>

typedef struct mob_table {
	FILE *out;
	int precision;
	long rows;
} mob_table;

void mob_table_begin(mob_table *t, FILE *out, int precision,
		     const char **names, int ncol, int first);

/* Writes one row; returns nonzero on a write error. */
int mob_table_row(mob_table *t, const double *row, int ncol);

/* Formats one number as the tables do (no "-0", "inf", never "nan"
 * silently: nan prints as "nan"). */
void mob_table_format(char *buf, size_t n, double v, int precision);

#endif
