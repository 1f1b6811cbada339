/* table.c - writes tables in the whitespace-separated contract. */
#include <math.h>
#include <stdio.h>
#include "table.h"

void mob_table_format(char *buf, size_t n, double v, int precision)
{
	if (v == 0)
		v = 0; /* turns -0 into 0 */
	if (isinf(v))
		snprintf(buf, n, v > 0 ? "inf" : "-inf");
	else
		snprintf(buf, n, "%.*g", precision, v);
}

void mob_table_begin(mob_table *t, FILE *out, int precision,
		     const char **names, int ncol, int first)
{
	t->out = out;
	t->precision = precision;
	t->rows = 0;
	if (!first)
		fputc('\n', out);
	fputs("# ", out);
	for (int i = 0; i < ncol; i++)
		fprintf(out, "%s%c", names[i], i + 1 < ncol ? '\t' : '\n');
}

int mob_table_row(mob_table *t, const double *row, int ncol)
{
	char buf[64];

	for (int i = 0; i < ncol; i++) {
		mob_table_format(buf, sizeof buf, row[i], t->precision);
		fputs(buf, t->out);
		fputc(i + 1 < ncol ? '\t' : '\n', t->out);
	}
	t->rows++;
	return ferror(t->out) ? -1 : 0;
}
