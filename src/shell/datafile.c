/* datafile.c - numeric columns of a text table: whitespace or CSV, by
 * number or by header name (datafile.h). */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "datafile.h"
#include "estimate.h"
#include "lines.h"

#define MAX_FIELDS 256

/* What is known of a file while it is read. */
typedef struct reader {
	const char *path;
	mob_data_cols *c;
	int gcol;                   /* group column, 0 for none */
	int sep;                    /* ',' ';', 0 for blanks, -1 undecided */
	int started;                /* the first non-comment line was seen */
	char comment[MOB_MAX_LINE + 1]; /* the last comment before the data */
	char names[MOB_MAX_LINE + 1];   /* the header line's text */
	char *name[MAX_FIELDS];
	int nnames;
	char cells[MOB_MAX_LINE + 1];   /* the current line, split */
	char *cell[MAX_FIELDS];
	int ncells;
	long line;
	mob_error bad_row;          /* the first row that is no data, kept */
	int have_bad_row;           /* while the rest is read (see each_row) */
} reader;

/* Splits s in place on sep (0: runs of blanks), trimming each cell and
 * dropping the double quotes around it; returns the number of cells. */
static int split(char *s, int sep, char **cell, int max)
{
	int n = 0;

	if (!sep) {
		char *save = NULL;

		for (char *p = strtok_r(s, " \t\r\n", &save); p && n < max;
		     p = strtok_r(NULL, " \t\r\n", &save))
			cell[n++] = p;
		return n;
	}
	for (char *p = s; p && n < max;) {
		char *end = strchr(p, sep), *q;

		if (end)
			*end = '\0';
		p += strspn(p, " \t");
		q = p + strlen(p);
		while (q > p && strchr(" \t\r\n", q[-1]))
			*--q = '\0';
		if (q - p >= 2 && *p == '"' && q[-1] == '"') {
			q[-1] = '\0';
			p++;
		}
		cell[n++] = p;
		p = end ? end + 1 : NULL;
	}
	return n;
}

static int number(const char *s, double *v)
{
	char *end;

	*v = strtod(s, &end);
	return end != s && *end == '\0' ? 0 : -1;
}

/* A column's display: "3" or "3 ('S')". */
static void col_text(const reader *r, int k, int index, char *out, size_t n)
{
	if (r->c->name[k][0])
		snprintf(out, n, "%d ('%s')", index, r->c->name[k]);
	else
		snprintf(out, n, "%d", index);
}

/* The names of the header, comma-separated, for a message. */
static void name_list(const reader *r, char *out, size_t n)
{
	size_t len = 0;

	out[0] = '\0';
	for (int i = 0; i < r->nnames && len + 1 < n; i++)
		len += (size_t)snprintf(out + len, n - len, "%s%s", i ? ", " : "",
					r->name[i]);
}

/* Names the columns given by name from the header (if any). */
static int resolve(reader *r, mob_error *e)
{
	mob_data_cols *c = r->c;

	for (int k = 0; k < c->n; k++) {
		char list[400];

		if (c->index[k])
			continue;
		for (int i = 0; i < r->nnames && !c->index[k]; i++)
			if (!strcmp(r->name[i], c->name[k]))
				c->index[k] = i + 1;
		if (c->index[k])
			continue;
		c->bad = k;
		if (!r->nnames)
			return mob_error_set(e, MOB_ERR_COMMAND,
					     "'%s' has no header line naming its columns, so no column '%s' (number them from 1: using=1:2)",
					     r->path, c->name[k]);
		name_list(r, list, sizeof list);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "'%s' has no column '%s' (its columns: %s)",
				     r->path, c->name[k], list);
	}
	return 0;
}

static void take_names(reader *r, const char *text)
{
	snprintf(r->names, sizeof r->names, "%s", text);
	r->nnames = split(r->names, r->sep, r->name, MAX_FIELDS);
}

/* The first line that is not a comment is the header when none of its
 * cells is a number, or a numbered column asked for holds text. */
static int is_header(const reader *r)
{
	int numbers = 0;
	double v;

	for (int i = 0; i < r->ncells; i++)
		numbers += number(r->cell[i], &v) == 0;
	if (!numbers)
		return 1;
	for (int k = 0; k < r->c->n; k++) {
		int i = r->c->index[k];

		if (i && i <= r->ncells && number(r->cell[i - 1], &v))
			return 1;
	}
	return 0;
}

/* The first line that is not a comment: the separator, the header. */
static int start(reader *r, const char *line, int *header, mob_error *e)
{
	r->started = 1;
	r->sep = strchr(line, ';') ? ';' : strchr(line, ',') ? ',' : 0;
	r->ncells = split(r->cells, r->sep, r->cell, MAX_FIELDS);
	*header = is_header(r);
	if (*header)
		take_names(r, line);
	else if (r->comment[0])
		take_names(r, r->comment);
	return resolve(r, e);
}

/* The values of the asked columns in the current line (split). */
static int row_values(reader *r, double v[MOB_DATA_MAX_COLS], mob_error *e)
{
	for (int k = 0; k < r->c->n; k++) {
		int i = r->c->index[k];
		char col[80];

		col_text(r, k, i, col, sizeof col);
		if (i > r->ncells)
			return mob_error_set(e, MOB_ERR_IO,
					     "'%s' line %ld has %d columns: no column %s",
					     r->path, r->line, r->ncells, col);
		if (number(r->cell[i - 1], &v[k]))
			return mob_error_set(e, MOB_ERR_IO,
					     "'%s' line %ld: column %s is '%.40s', not a number",
					     r->path, r->line, col, r->cell[i - 1]);
	}
	return 0;
}

/* Calls row(ctx, v, group text, e) for every data row. */
typedef int (*row_fn)(void *ctx, const double *v, const char *group,
		      mob_error *e);

/* One line of the file: a comment, the header or a data row (a row
 * that is none is kept in r->bad_row, and the rest only checked). */
static int take_line(reader *r, const char *line, row_fn row, void *ctx,
		     mob_error *e)
{
	double v[MOB_DATA_MAX_COLS];
	int header = 0;

	if (line[strspn(line, " \t\r")] == '\0')
		return 0;
	if (line[0] == '#') {
		const char *t = line + 1 + strspn(line + 1, " \t");

		if (!r->started && strncmp(t, "units:", 6))
			snprintf(r->comment, sizeof r->comment, "%s", t);
		return 0;
	}
	snprintf(r->cells, sizeof r->cells, "%s", line);
	if (!r->started) {
		if (start(r, line, &header, e))
			return -1;
		if (header)
			return 0;
	} else {
		r->ncells = split(r->cells, r->sep, r->cell, MAX_FIELDS);
	}
	if (r->have_bad_row)
		return 0;
	if (row_values(r, v, &r->bad_row) == 0) {
		if (r->gcol <= r->ncells)
			return row(ctx, v, r->gcol ? r->cell[r->gcol - 1] : NULL,
				   e);
		mob_error_set(&r->bad_row, MOB_ERR_IO,
			      "'%s' line %ld has %d columns: no group column %d",
			      r->path, r->line, r->ncells, r->gcol);
	}
	r->have_bad_row = 1;
	return 0;
}

/* Reads every line in bounded memory: a file of more than
 * MOB_DATA_MAX_BYTES, a line longer than MOB_MAX_LINE or one holding a
 * NUL byte (no text table: /dev/zero, a binary file) is an error, as is
 * a directory.  row returns 0 to go on, else it has set *e. */
/* path opened for reading, or NULL with *e set: a file that cannot be
 * opened, or a directory (which fopen opens). */
static FILE *open_table(const char *path, mob_error *e)
{
	FILE *f = fopen(path, "r");
	struct stat st;

	if (!f) {
		mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
			      strerror(errno));
		return NULL;
	}
	if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(f);
		mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
			      strerror(EISDIR));
		return NULL;
	}
	return f;
}

static int each_row(reader *rd, row_fn row, void *ctx, mob_error *e)
{
	const char *path = rd->path;
	FILE *f = open_table(path, e);
	mob_lines *r;
	int status = 0;

	if (!f)
		return -1;
	r = malloc(sizeof *r);
	if (!r) {
		fclose(f);
		return mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'",
				     path);
	}
	mob_lines_init(r, f);
	while (!status) {
		mob_line_status ls = mob_lines_next(r);

		if (ls == MOB_LINE_END)
			break;
		if (ls == MOB_LINE_ERROR)
			status = mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s",
					       path, strerror(errno));
		else if (ls == MOB_LINE_NO_END || r->total > r->len)
			status = mob_error_set(e, MOB_ERR_IO,
					       "'%s' line %ld is longer than %d bytes: not a text table",
					       path, r->number + (ls != MOB_LINE_OK),
					       MOB_MAX_LINE);
		else if (strlen(r->buf) != r->len)
			status = mob_error_set(e, MOB_ERR_IO,
					       "'%s' line %ld holds a NUL byte: not a text table",
					       path, r->number);
		else if (r->bytes > MOB_DATA_MAX_BYTES)
			status = mob_error_set(e, MOB_ERR_IO,
					       "'%s' is longer than %d MiB, the limit of a data file",
					       path, MOB_DATA_MAX_BYTES >> 20);
		else {
			rd->line = r->number;
			status = take_line(rd, r->buf, row, ctx, e);
		}
	}
	free(r);
	fclose(f);
	/* a bad row is reported once the whole file was read, so that a file
	 * that is no text table (/dev/urandom: NUL bytes a few lines on)
	 * says so rather than naming a cell of junk */
	if (!status && rd->have_bad_row) {
		*e = rd->bad_row;
		status = -1;
	}
	/* names asked of a file with no line but comments */
	if (!status && !rd->started) {
		if (rd->comment[0])
			take_names(rd, rd->comment);
		status = resolve(rd, e);
	}
	return status;
}

static reader *new_reader(const char *path, mob_data_cols *c, int gcol,
			  mob_error *e)
{
	reader *r = calloc(1, sizeof *r);

	if (!r) {
		mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'", path);
		return NULL;
	}
	r->path = path;
	r->c = c;
	r->gcol = gcol;
	r->sep = -1;
	c->bad = -1;
	return r;
}

static int too_many(const char *path, mob_error *e)
{
	return mob_error_set(e, MOB_ERR_IO,
			     "'%s' has more than %d points or memory ran out",
			     path, MOB_DATA_MAX_POINTS);
}

static int grow(double **v, int nv, size_t *cap)
{
	size_t c = *cap ? 2 * *cap : 256;

	for (int k = 0; k < nv; k++) {
		double *nx = realloc(v[k], c * sizeof *nx);

		if (!nx)
			return -1;
		v[k] = nx;
	}
	*cap = c;
	return 0;
}

typedef struct points {
	const char *path;
	int nv;
	double *v[MOB_DATA_MAX_COLS];
	size_t n, cap;
	const reader *rd;           /* with_lines: v[nv] gets the line numbers */
	int with_lines;
} points;

static int add_point(void *ctx, const double *v, const char *group,
		     mob_error *e)
{
	points *p = ctx;

	(void)group;
	if (p->n == MOB_DATA_MAX_POINTS ||
	    (p->n == p->cap && grow(p->v, p->nv + p->with_lines, &p->cap)))
		return too_many(p->path, e);
	for (int k = 0; k < p->nv; k++)
		p->v[k][p->n] = v[k];
	if (p->with_lines)
		p->v[p->nv][p->n] = (double)p->rd->line;
	p->n++;
	return 0;
}

static int no_rows(const char *path, mob_error *e)
{
	return mob_error_set(e, MOB_ERR_IO, "'%s' has no rows of numbers", path);
}

/* The columns of c, and with with_lines the line numbers in v[c->n]. */
static int read_cols(const char *path, mob_data_cols *c, int with_lines,
		     double *v[MOB_DATA_MAX_COLS], size_t *n, mob_error *e)
{
	points p = { path, c->n, { NULL }, 0, 0, NULL, with_lines };
	reader *r = new_reader(path, c, 0, e);
	int status;

	p.rd = r;
	status = r ? each_row(r, add_point, &p, e) : -1;

	free(r);
	if (!status && p.n == 0)
		status = no_rows(path, e);
	for (int k = 0; k < MOB_DATA_MAX_COLS; k++) {
		if (status) {
			free(p.v[k]);
			p.v[k] = NULL;
		}
		v[k] = p.v[k];
	}
	*n = status ? 0 : p.n;
	return status;
}

int mob_datafile_read_cols(const char *path, mob_data_cols *c,
			   double *v[MOB_DATA_MAX_COLS], size_t *n, mob_error *e)
{
	return read_cols(path, c, 0, v, n, e);
}

int mob_datafile_read_cols_lines(const char *path, mob_data_cols *c,
				 double *v[MOB_DATA_MAX_COLS], size_t *n,
				 mob_error *e)
{
	if (c->n >= MOB_DATA_MAX_COLS)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "at most %d columns with line numbers",
				     MOB_DATA_MAX_COLS - 1);
	return read_cols(path, c, 1, v, n, e);
}

static mob_data_cols numbered(int xcol, int ycol)
{
	mob_data_cols c = { 2, { xcol, ycol, 0, 0 }, { "" }, -1 };

	return c;
}

int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e)
{
	mob_data_cols c = numbered(xcol, ycol);
	double *v[MOB_DATA_MAX_COLS];
	int status = mob_datafile_read_cols(path, &c, v, n, e);

	*x = v[0];
	*y = v[1];
	return status;
}

static mob_data_group *group_of(mob_data_group *g, int max, int *n,
				const char *name)
{
	for (int i = 0; i < *n; i++)
		if (!strcmp(g[i].name, name))
			return &g[i];
	if (*n == max)
		return NULL;
	memset(&g[*n], 0, sizeof g[*n]);
	snprintf(g[*n].name, sizeof g[*n].name, "%s", name);
	return &g[(*n)++];
}

void mob_datafile_free_groups(mob_data_group *groups, int n)
{
	for (int i = 0; i < n; i++) {
		free(groups[i].x);
		free(groups[i].y);
		groups[i].x = groups[i].y = NULL;
	}
}

typedef struct groups {
	const char *path;
	int gcol, max, n;
	size_t total;
	mob_data_group *g;
} groups;

static int group_row(void *ctx, const double *v, const char *name,
		     mob_error *e)
{
	groups *gs = ctx;
	mob_data_group *g = group_of(gs->g, gs->max, &gs->n, name);
	double *xy[2];

	if (!g)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' has more than %d groups in column %d",
				     gs->path, gs->max, gs->gcol);
	xy[0] = g->x;
	xy[1] = g->y;
	if (++gs->total > MOB_DATA_MAX_POINTS ||
	    (g->n == g->cap && grow(xy, 2, &g->cap))) {
		g->x = xy[0];
		g->y = xy[1];
		return too_many(gs->path, e);
	}
	g->x = xy[0];
	g->y = xy[1];
	g->x[g->n] = v[0];
	g->y[g->n++] = v[1];
	return 0;
}

int mob_datafile_read_groups_cols(const char *path, mob_data_cols *c,
				  int gcol, mob_data_group *groups_out, int max,
				  int *ngroups, mob_error *e)
{
	groups gs = { path, gcol, max, 0, 0, groups_out };
	reader *r = new_reader(path, c, gcol, e);
	int status = r ? each_row(r, group_row, &gs, e) : -1;

	free(r);
	if (!status && gs.n == 0)
		status = no_rows(path, e);
	if (status) {
		mob_datafile_free_groups(groups_out, gs.n);
		gs.n = 0;
	}
	*ngroups = gs.n;
	return status;
}

int mob_datafile_read_groups(const char *path, int xcol, int ycol, int gcol,
			     mob_data_group *groups_out, int max, int *ngroups,
			     mob_error *e)
{
	mob_data_cols c = numbered(xcol, ycol);

	return mob_datafile_read_groups_cols(path, &c, gcol, groups_out, max,
					     ngroups, e);
}

/* ---- strict traces (mob_datafile_read_trace) ---------------------------- */

typedef struct trace {
	const char *path;
	int tcol, xcol;
	size_t max, n, cap;
	double *t, *x;
} trace;

/* ---- the trace's lines: read in large blocks, cut in place ---------- */

/* The trace reader's hot loop reads 1e7 lines: the file comes in blocks
 * of TRACE_BLOCK bytes and each line is cut out of the block in place
 * (no copy, no getc per byte), with the rules of mob_lines and
 * mob_datafile_read: "\n" or "\r\n" ends a line, at most MOB_MAX_LINE
 * bytes a line, no NUL byte, at most MOB_DATA_MAX_BYTES a file. */
#define TRACE_BLOCK (1 << 20)

typedef struct blocks {
	FILE *in;
	const char *path;
	char *buf;           /* TRACE_BLOCK + MOB_MAX_LINE + 2 bytes */
	size_t start, end;   /* the unread bytes */
	int eof;
	long number;         /* of the last line cut */
	size_t bytes;        /* cut so far, newlines included */
} blocks;

static int too_long(const blocks *b, long line, mob_error *e)
{
	return mob_error_set(e, MOB_ERR_IO,
			     "'%s' line %ld is longer than %d bytes: not a text table",
			     b->path, line, MOB_MAX_LINE);
}

/* Moves what is left of the block to its front and reads more behind. */
static int refill(blocks *b, mob_error *e)
{
	size_t left = b->end - b->start, got;

	if (left > MOB_MAX_LINE)
		return too_long(b, b->number + 1, e);
	memmove(b->buf, b->buf + b->start, left);
	b->start = 0;
	got = fread(b->buf + left, 1, TRACE_BLOCK, b->in);
	b->end = left + got;
	if (got < TRACE_BLOCK) {
		if (ferror(b->in))
			return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s",
					     b->path, strerror(errno));
		b->eof = 1;
	}
	return 0;
}

/* The line of s[0..n) (its newline at s[n] or the end of the file),
 * checked and ended by a NUL in place of its "\n" or "\r\n". */
static int cut_line(blocks *b, char *s, size_t n, int newline, char **line,
		    mob_error *e)
{
	b->number++;
	b->bytes += n + (size_t)newline;
	b->start += n + (size_t)newline;
	if (n > MOB_MAX_LINE)
		return too_long(b, b->number, e);
	if (n && s[n - 1] == '\r')
		n--;
	s[n] = '\0';
	if (memchr(s, '\0', n))
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld holds a NUL byte: not a text table",
				     b->path, b->number);
	if (b->bytes > MOB_DATA_MAX_BYTES)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' is longer than %d MiB, the limit of a data file",
				     b->path, MOB_DATA_MAX_BYTES >> 20);
	*line = s;
	return 0;
}

/* The next line into *line (NUL-terminated, in the block): 1, 0 at the
 * end of the file, -1 with *e set. */
static int next_line(blocks *b, char **line, mob_error *e)
{
	for (;;) {
		char *s = b->buf + b->start;
		size_t avail = b->end - b->start;
		char *nl = memchr(s, '\n', avail);

		if (nl || (b->eof && avail))
			return cut_line(b, s, nl ? (size_t)(nl - s) : avail,
					nl != NULL, line, e) ? -1 : 1;
		if (b->eof)
			return 0;
		if (refill(b, e))
			return -1;
	}
}

/* ---- the trace's numbers ------------------------------------------------ */

static int is_sep(char c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

static int is_blank(const char *line)
{
	while (is_sep(*line))
		line++;
	return *line == '\0';
}

/* The col-th (1-based) cell of line separated by runs of blanks, as
 * split() cuts it: its start and *end, or NULL when the line has fewer. */
static char *cell_of(char *line, int col, char **end)
{
	char *p = line;

	for (int k = 1;; k++) {
		char *q;

		while (is_sep(*p))
			p++;
		if (!*p)
			return NULL;
		for (q = p; *q && !is_sep(*q); q++)
			;
		if (k == col) {
			*end = q;
			return p;
		}
		p = q;
	}
}

static const double exact_tens[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

static int is_digit(char c)
{
	return (unsigned)(c - '0') < 10;
}

/* The digits at *p into *w (10 w + d each; wraps beyond 19 digits, which
 * the caller refuses), *p moved past them; how many. */
static long take_digits(const char **p, uint64_t *w)
{
	const char *q = *p;

	long n;

	for (; is_digit(*q); q++)
		*w = 10 * *w + (uint64_t)(*q - '0');
	n = q - *p;
	*p = q;
	return n;
}

/* The decimal s..end, [+-]digits[.digits][(e|E)[+-]digits], as w 10^exp10
 * with w < 2^64; -1 when it is not of that form or has more than 19
 * significant digits (strtod's business).  The cell ends at a blank or
 * the line's NUL, where every loop here stops. */
static int decimal_parts(const char *s, const char *end, uint64_t *w,
			 int *exp10, int *neg)
{
	const char *p = s + (*s == '-' || *s == '+'), *lead = p;
	long sig, frac = 0;

	*neg = *s == '-';
	*w = 0;
	while (*p == '0')
		p++;
	sig = take_digits(&p, w);
	if (*p == '.') {
		const char *f = ++p;

		if (*w == 0)	/* 0.000123: zeros that are no digits of w */
			while (*p == '0')
				p++;
		sig += take_digits(&p, w);
		frac = p - f;
	}
	if (p == lead || (p == lead + 1 && *lead == '.') || sig > 19)
		return -1;
	*exp10 = -(int)frac;
	if (*p == 'e' || *p == 'E') {
		int eneg = p[1] == '-', ev = 0;

		p += 1 + (p[1] == '-' || p[1] == '+');
		if (!is_digit(*p))
			return -1;
		for (; is_digit(*p); p++)
			if (ev < 100000)
				ev = 10 * ev + (*p - '0');
		*exp10 += eneg ? -ev : ev;
	}
	return p == end ? 0 : -1;
}

int mob_datafile_fast_number(const char *s, const char *end, double *v)
{
	uint64_t w;
	int exp10, neg;
	double d;

	if (decimal_parts(s, end, &w, &exp10, &neg) ||
	    w > (UINT64_C(1) << 53) || exp10 < -22 || exp10 > 22)
		return -1;
	d = (double)w;
	d = exp10 < 0 ? d / exact_tens[-exp10] : d * exact_tens[exp10];
	*v = neg ? -d : d;
	return 0;
}

/* The cell s..end as strtod reads it (all of it, else -1), bit for bit:
 * by the fast path, or strtod for every other cell (more digits, a far
 * exponent, inf, nan, hex). */
static int cell_number(char *s, char *end, double *v)
{
	int status;
	char keep;

	if (mob_datafile_fast_number(s, end, v) == 0)
		return 0;
	keep = *end;
	*end = '\0';
	status = number(s, v);
	*end = keep;
	return status;
}

/* The finite number in column col of the line, or an error naming both. */
static int trace_field(const trace *tr, char *line, long lineno, int col,
		       double *v, mob_error *e)
{
	char *end = NULL, *cell = cell_of(line, col, &end);

	if (!cell || cell_number(cell, end, v)) {
		const char *text = line + strspn(line, " \t");

		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld: column %d is not a number: %.40s",
				     tr->path, lineno, col, text);
	}
	if (!isfinite(*v))
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld: column %d is %g (a trace needs finite numbers)",
				     tr->path, lineno, col, *v);
	return 0;
}

static int trace_add(trace *tr, double t, double x, mob_error *e)
{
	double *nt = NULL;

	if (tr->n == tr->max)
		return mob_error_set(e, MOB_ERR_IO, "'%s' has more than %zu points",
				     tr->path, tr->max);
	if (tr->n == tr->cap) {
		size_t c = tr->cap ? 2 * tr->cap : 4096;
		double *nx = realloc(tr->x, c * sizeof *nx);

		if (nx)
			tr->x = nx;
		if (nx && tr->tcol) {
			nt = realloc(tr->t, c * sizeof *nt);
			if (nt)
				tr->t = nt;
		}
		if (!nx || (tr->tcol && !nt))
			return mob_error_set(e, MOB_ERR_IO,
					     "out of memory reading '%s'", tr->path);
		tr->cap = c;

	}
	if (tr->tcol)
		tr->t[tr->n] = t;
	tr->x[tr->n++] = x;
	return 0;
}

/* Room for the lines the file will hold, guessed from the first block's
 * (a guess short by a little grows as before): one allocation, asked to
 * come in huge pages, in place of ~12 doublings and their page faults. */
static void trace_reserve(trace *tr, const blocks *b)
{
	struct stat st;
	size_t lines = 0, cap;

	if (fstat(fileno(b->in), &st) || !S_ISREG(st.st_mode) || b->end == 0)
		return;
	for (const char *p = b->buf; (p = memchr(p, '\n', (size_t)(b->buf + b->end - p)));
	     p++)
		lines++;
	cap = (size_t)((double)st.st_size / (double)b->end * (double)(lines + 1) *
		       1.02) + 4096;
	cap = cap < tr->max ? cap : tr->max;
	tr->x = malloc(cap * sizeof *tr->x);
	tr->t = tr->tcol ? malloc(cap * sizeof *tr->t) : NULL;
	if (!tr->x || (tr->tcol && !tr->t)) {
		free(tr->x);
		free(tr->t);
		tr->x = tr->t = NULL;
		return;
	}
	mob_estimate_huge_pages(tr->x, cap * sizeof *tr->x);
	if (tr->t)
		mob_estimate_huge_pages(tr->t, cap * sizeof *tr->t);
	tr->cap = cap;
}

static int trace_lines(trace *tr, FILE *f, mob_error *e)
{
	blocks b = { f, tr->path, malloc(TRACE_BLOCK + MOB_MAX_LINE + 2), 0, 0,
		     0, 0, 0 };
	char *line = NULL;
	int status = 0, got;

	if (!b.buf)
		return mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'",
				     tr->path);
	if (refill(&b, e)) {
		free(b.buf);
		return -1;
	}
	trace_reserve(tr, &b);
	while (!status && (got = next_line(&b, &line, e)) != 0) {
		double t = 0, x;

		if (got < 0) {
			status = -1;
			break;
		}
		if (line[0] == '#' || is_blank(line))
			continue;
		status = (tr->tcol &&
			  trace_field(tr, line, b.number, tr->tcol, &t, e)) ||
			 trace_field(tr, line, b.number, tr->xcol, &x, e) ||
			 trace_add(tr, t, x, e) ? -1 : 0;
	}
	free(b.buf);
	return status;
}

int mob_datafile_read_trace(const char *path, int tcol, int xcol, size_t max,
			    double **t, double **x, size_t *n, mob_error *e)
{
	trace tr = { path, tcol, xcol, max, 0, 0, NULL, NULL };
	FILE *f;
	int status;

	*t = *x = NULL;
	*n = 0;
	f = open_table(path, e);
	if (!f)
		return -1;
	status = trace_lines(&tr, f, e);
	fclose(f);
	if (!status && tr.n == 0)
		status = mob_error_set(e, MOB_ERR_IO, "'%s' has no data rows",
				       path);
	if (status) {
		free(tr.t);
		free(tr.x);
		return status;
	}
	*t = tr.t;
	*x = tr.x;
	*n = tr.n;
	return 0;
}
