/* table.c - writes tables in the contract of table.h: tsv, csv or fixed
 * width columns, each with a names line and a units line. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "table.h"

static const char *const fmt_names[] = {
	[MOB_FMT_AUTO] = "auto", [MOB_FMT_TSV] = "tsv",
	[MOB_FMT_CSV] = "csv", [MOB_FMT_COLUMN] = "column",
};
#define NFMT (int)(sizeof fmt_names / sizeof fmt_names[0])

const char *mob_table_fmt_name(mob_table_fmt f)
{
	return f >= 0 && (int)f < NFMT ? fmt_names[f] : "?";
}

int mob_table_fmt_parse(const char *name, mob_table_fmt *f)
{
	for (int i = 0; i < NFMT; i++)
		if (!strcmp(name, fmt_names[i])) {
			*f = (mob_table_fmt)i;
			return 0;
		}
	return -1;
}

void mob_table_fmt_list(char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < NFMT && used < n; i++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 i ? ", " : "", fmt_names[i]);
}

mob_table_fmt mob_table_fmt_resolve(mob_table_fmt f, FILE *out)
{
	if (f != MOB_FMT_AUTO)
		return f;
	return isatty(fileno(out)) ? MOB_FMT_COLUMN : MOB_FMT_TSV;
}

void mob_table_format(char *buf, size_t n, double v, int precision)
{
	if (v == 0)
		v = 0; /* turns -0 into 0 */
	if (isinf(v))
		snprintf(buf, n, v > 0 ? "inf" : "-inf");
	else
		snprintf(buf, n, "%.*g", precision, v);
}

/* %g's longest forms: sign, one digit, point, precision - 1 digits and
 * "e-300" (the fixed form "-0.000123" is one shorter). */
int mob_table_number_width(int precision)
{
	return precision + 7;
}

static int max_int(int a, int b)
{
	return a > b ? a : b;
}

/* Column i's width: its name (column 0 also holds "# "), its unit
 * (column 0 also "# units: "), the widest number or the caller's text. */
static int column_width(const mob_table *t, int i, const char **names,
			const char **units, const int *min_width)
{
	int w = mob_table_number_width(t->precision);

	w = max_int(w, (int)strlen(names[i]) + (i == 0 ? 2 : 0));
	if (units)
		w = max_int(w, (int)strlen(units[i]) + (i == 0 ? 9 : 0));
	if (min_width)
		w = max_int(w, min_width[i]);
	return w;
}

/* A csv field, quoted when it holds a comma, a quote or a line break
 * (RFC 4180: quotes inside are doubled). */
static void put_csv_field(FILE *out, const char *s)
{
	if (!strpbrk(s, ",\"\r\n")) {
		fputs(s, out);
		return;
	}
	fputc('"', out);
	for (; *s; s++) {
		if (*s == '"')
			fputc('"', out);
		fputc(*s, out);
	}
	fputc('"', out);
}

/* One cell of column i, with what goes before it. */
static void put_cell(const mob_table *t, int i, const char *s)
{
	switch (t->fmt) {
	case MOB_FMT_CSV:
		if (i)
			fputc(',', t->out);
		put_csv_field(t->out, s);
		break;
	case MOB_FMT_COLUMN:
		fprintf(t->out, "%s%*s", i ? "  " : "", t->width[i], s);
		break;
	default:
		if (i)
			fputc('\t', t->out);
		fputs(s, t->out);
		break;
	}
}

/* A header line: lead ("#" or "# units:"; none for csv's names) then one
 * word per column.  In tsv and csv a space follows the lead; in column
 * layout the lead fills the left of column 0, whose width has room. */
static void put_header_line(const mob_table *t, const char *lead,
			    const char **words)
{
	int i = 0;

	fputs(lead, t->out);
	if (t->fmt == MOB_FMT_COLUMN && t->ncol > 0) {
		fprintf(t->out, "%*s", t->width[0] - (int)strlen(lead), words[0]);
		i = 1;
	} else if (*lead) {
		fputc(' ', t->out);
	}
	for (; i < t->ncol; i++)
		put_cell(t, i, words[i]);
	fputc('\n', t->out);
}

void mob_table_begin_widths(mob_table *t, FILE *out, mob_table_fmt fmt,
			    int precision, const char **names,
			    const char **units, const int *min_width, int ncol,
			    int first)
{
	t->out = out;
	t->fmt = mob_table_fmt_resolve(fmt, out);
	t->precision = precision;
	t->ncol = ncol < MOB_TABLE_MAX_COLUMNS ? ncol : MOB_TABLE_MAX_COLUMNS;
	t->rows = 0;
	for (int i = 0; i < t->ncol; i++)
		t->width[i] = column_width(t, i, names, units, min_width);
	if (!first)
		fputc('\n', out);
	put_header_line(t, t->fmt == MOB_FMT_CSV ? "" : "#", names);
	if (units)
		put_header_line(t, "# units:", units);
}

void mob_table_begin(mob_table *t, FILE *out, mob_table_fmt fmt,
		     int precision, const char **names, const char **units,
		     int ncol, int first)
{
	mob_table_begin_widths(t, out, fmt, precision, names, units, NULL,
			       ncol, first);
}

int mob_table_row_cells(mob_table *t, const char *const *cells, int ncol)
{
	for (int i = 0; i < ncol && i < t->ncol; i++)
		put_cell(t, i, cells[i]);
	fputc('\n', t->out);
	t->rows++;
	return ferror(t->out) ? -1 : 0;
}

int mob_table_row(mob_table *t, const double *row, int ncol)
{
	char buf[MOB_TABLE_MAX_COLUMNS][64];
	const char *cells[MOB_TABLE_MAX_COLUMNS];

	for (int i = 0; i < ncol && i < MOB_TABLE_MAX_COLUMNS; i++) {
		mob_table_format(buf[i], sizeof buf[i], row[i], t->precision);
		cells[i] = buf[i];
	}
	return mob_table_row_cells(t, cells, ncol);
}
