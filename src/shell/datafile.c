/* datafile.c - two numeric columns of a text table. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "datafile.h"
#include "lines.h"

/* Field k (1-based) of a line split on blanks, as a number. */
static int field(const char *line, int k, double *v)
{
	const char *p = line;
	char *end;

	for (int i = 1;; i++) {
		p += strspn(p, " \t");
		if (!*p || *p == '\n')
			return -1;
		if (i == k)
			break;
		p += strcspn(p, " \t\n");
	}
	*v = strtod(p, &end);
	return end != p && (*end == '\0' || strchr(" \t\n\r", *end)) ? 0 : -1;
}

static int grow(double **x, double **y, size_t *cap)
{
	size_t c = *cap ? 2 * *cap : 256;
	double *nx = realloc(*x, c * sizeof **x), *ny;

	if (!nx)
		return -1;
	*x = nx;
	ny = realloc(*y, c * sizeof **y);
	if (!ny)
		return -1;
	*y = ny;
	*cap = c;
	return 0;
}

/* Calls row(ctx, x, y, line) for every line with numbers in both
 * columns, in bounded memory: a file of more than MOB_DATA_MAX_BYTES, a
 * line longer than MOB_MAX_LINE or one holding a NUL byte (no text
 * table: /dev/zero, a binary file) is an error, as is a directory.  row
 * returns 0 to go on, else it has set *e and reading stops. */
typedef int (*row_fn)(void *ctx, double x, double y, const char *line,
		      mob_error *e);

static int each_row(const char *path, int xcol, int ycol, row_fn row,
		    void *ctx, mob_error *e)
{
	FILE *f = fopen(path, "r");
	mob_lines *r;
	struct stat st;
	int status = 0;

	if (!f)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(f);
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(EISDIR));
	}
	r = malloc(sizeof *r);
	if (!r) {
		fclose(f);
		return mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'",
				     path);
	}
	mob_lines_init(r, f);
	while (!status) {
		mob_line_status ls = mob_lines_next(r);
		double a, b;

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
		else if (r->buf[0] != '#' && !field(r->buf, xcol, &a) &&
			 !field(r->buf, ycol, &b))
			status = row(ctx, a, b, r->buf, e);
	}
	free(r);
	fclose(f);
	return status;
}

typedef struct points {
	const char *path;
	double *x, *y;
	size_t n, cap;
} points;

static int too_many(const char *path, mob_error *e)
{
	return mob_error_set(e, MOB_ERR_IO,
			     "'%s' has more than %d points or memory ran out",
			     path, MOB_DATA_MAX_POINTS);
}

static int add_point(points *p, double a, double b, mob_error *e)
{
	if (p->n == MOB_DATA_MAX_POINTS ||
	    (p->n == p->cap && grow(&p->x, &p->y, &p->cap)))
		return too_many(p->path, e);
	p->x[p->n] = a;
	p->y[p->n++] = b;
	return 0;
}

static int one_row(void *ctx, double a, double b, const char *line,
		   mob_error *e)
{
	(void)line;
	return add_point(ctx, a, b, e);
}

static int no_rows(const char *path, int xcol, int ycol, mob_error *e)
{
	return mob_error_set(e, MOB_ERR_IO,
			     "'%s' has no rows with numbers in columns %d and %d",
			     path, xcol, ycol);
}

int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e)
{
	points p = { path, NULL, NULL, 0, 0 };
	int status = each_row(path, xcol, ycol, one_row, &p, e);

	if (!status && p.n == 0)
		status = no_rows(path, xcol, ycol, e);
	if (status) {
		free(p.x);
		free(p.y);
		p.x = p.y = NULL;
		p.n = 0;
	}
	*x = p.x;
	*y = p.y;
	*n = p.n;
	return status;
}

/* Field k of a line as text (up to n - 1 bytes). */
static int field_text(const char *line, int k, char *out, size_t n)
{
	const char *p = line;
	size_t len;

	for (int i = 1;; i++) {
		p += strspn(p, " \t");
		if (!*p || *p == '\n')
			return -1;
		if (i == k)
			break;
		p += strcspn(p, " \t\n");
	}
	len = strcspn(p, " \t\n\r");
	snprintf(out, n, "%.*s", (int)len, p);
	return 0;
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

static int group_row(void *ctx, double a, double b, const char *line,
		     mob_error *e)
{
	groups *gs = ctx;
	char name[48];
	mob_data_group *g;

	if (field_text(line, gs->gcol, name, sizeof name))
		return 0; /* no group column: not a data row */
	g = group_of(gs->g, gs->max, &gs->n, name);
	if (!g)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' has more than %d groups in column %d",
				     gs->path, gs->max, gs->gcol);
	if (++gs->total > MOB_DATA_MAX_POINTS ||
	    (g->n == g->cap && grow(&g->x, &g->y, &g->cap)))
		return too_many(gs->path, e);
	g->x[g->n] = a;
	g->y[g->n++] = b;
	return 0;
}

int mob_datafile_read_groups(const char *path, int xcol, int ycol, int gcol,
			     mob_data_group *groups_out, int max, int *ngroups,
			     mob_error *e)
{
	groups gs = { path, gcol, max, 0, 0, groups_out };
	int status = each_row(path, xcol, ycol, group_row, &gs, e);

	if (!status && gs.n == 0)
		status = no_rows(path, xcol, ycol, e);
	if (status) {
		mob_datafile_free_groups(groups_out, gs.n);
		gs.n = 0;
	}
	*ngroups = gs.n;
	return status;
}

/* ---- strict traces (mob_datafile_read_trace) ---------------------------- */

typedef struct trace {
	const char *path;
	int tcol, xcol;
	size_t max, n, cap;
	double *t, *x;
} trace;

static int is_blank(const char *line)
{
	return line[strspn(line, " \t\r\n")] == '\0';
}

/* What is wrong with the line just read (a read error, too long, NUL,
 * too many bytes), as mob_datafile_read sees it; 0 when nothing. */
static int trace_line_problem(const mob_lines *r, mob_line_status ls,
			      const char *path, mob_error *e)
{
	if (ls == MOB_LINE_ERROR)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	if (ls == MOB_LINE_NO_END || r->total > r->len)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld is longer than %d bytes: not a text table",
				     path, r->number + (ls != MOB_LINE_OK),
				     MOB_MAX_LINE);
	if (strlen(r->buf) != r->len)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld holds a NUL byte: not a text table",
				     path, r->number);
	if (r->bytes > MOB_DATA_MAX_BYTES)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' is longer than %d MiB, the limit of a data file",
				     path, MOB_DATA_MAX_BYTES >> 20);
	return 0;
}

/* The number in column col of line number, or an error naming both. */
static int trace_field(const trace *tr, const char *line, long number,
		       int col, double *v, mob_error *e)
{
	if (field(line, col, v))
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld: column %d is not a number: %.40s",
				     tr->path, number, col,
				     line + strspn(line, " \t"));
	if (!isfinite(*v))
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' line %ld: column %d is %g (a trace needs finite numbers)",
				     tr->path, number, col, *v);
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

static int trace_lines(trace *tr, FILE *f, mob_error *e)
{
	mob_lines *r = malloc(sizeof *r);
	int status = 0;

	if (!r)
		return mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'",
				     tr->path);
	mob_lines_init(r, f);
	while (!status) {
		mob_line_status ls = mob_lines_next(r);
		double t = 0, x;

		if (ls == MOB_LINE_END)
			break;
		status = trace_line_problem(r, ls, tr->path, e);
		if (status || r->buf[0] == '#' || is_blank(r->buf))
			continue;
		status = (tr->tcol &&
			  trace_field(tr, r->buf, r->number, tr->tcol, &t, e)) ||
			 trace_field(tr, r->buf, r->number, tr->xcol, &x, e) ||
			 trace_add(tr, t, x, e) ? -1 : 0;
	}
	free(r);
	return status;
}

int mob_datafile_read_trace(const char *path, int tcol, int xcol, size_t max,
			    double **t, double **x, size_t *n, mob_error *e)
{
	trace tr = { path, tcol, xcol, max, 0, 0, NULL, NULL };
	FILE *f = fopen(path, "r");
	struct stat st;
	int status;

	*t = *x = NULL;
	*n = 0;
	if (!f)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(f);
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(EISDIR));
	}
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
