/* datafile.c - two numeric columns of a text table. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "datafile.h"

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

int mob_datafile_read(const char *path, int xcol, int ycol, double **x,
		      double **y, size_t *n, mob_error *e)
{
	FILE *f = fopen(path, "r");
	char *line = NULL;
	size_t cap = 0, lcap = 0;

	*x = *y = NULL;
	*n = 0;
	if (!f)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	while (getline(&line, &lcap, f) > 0) {
		double a, b;

		if (line[0] == '#' || field(line, xcol, &a) || field(line, ycol, &b))
			continue;
		if (*n == MOB_DATA_MAX_POINTS ||
		    (*n == cap && grow(x, y, &cap))) {
			fclose(f);
			free(line);
			free(*x);
			free(*y);
			*x = *y = NULL;
			return mob_error_set(e, MOB_ERR_IO,
					     "'%s' has more than %d points or memory ran out",
					     path, MOB_DATA_MAX_POINTS);
		}
		(*x)[*n] = a;
		(*y)[*n] = b;
		(*n)++;
	}
	free(line);
	fclose(f);
	if (*n == 0)
		return mob_error_set(e, MOB_ERR_IO,
				     "'%s' has no rows with numbers in columns %d and %d",
				     path, xcol, ycol);
	return 0;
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

int mob_datafile_read_groups(const char *path, int xcol, int ycol, int gcol,
			     mob_data_group *groups, int max, int *ngroups,
			     mob_error *e)
{
	FILE *f = fopen(path, "r");
	char *line = NULL, name[48];
	size_t lcap = 0, total = 0;
	int status = 0;

	*ngroups = 0;
	if (!f)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	while (!status && getline(&line, &lcap, f) > 0) {
		mob_data_group *g;
		double a, b;

		if (line[0] == '#' || field(line, xcol, &a) ||
		    field(line, ycol, &b) || field_text(line, gcol, name, sizeof name))
			continue;
		g = group_of(groups, max, ngroups, name);
		if (!g)
			status = mob_error_set(e, MOB_ERR_IO,
					       "'%s' has more than %d groups in column %d",
					       path, max, gcol);
		else if (++total > MOB_DATA_MAX_POINTS ||
			 (g->n == g->cap && grow(&g->x, &g->y, &g->cap)))
			status = mob_error_set(e, MOB_ERR_IO,
					       "'%s' has more than %d points or memory ran out",
					       path, MOB_DATA_MAX_POINTS);
		else {
			g->x[g->n] = a;
			g->y[g->n++] = b;
		}
	}
	free(line);
	fclose(f);
	if (!status && *ngroups == 0)
		status = mob_error_set(e, MOB_ERR_IO,
				       "'%s' has no rows with numbers in columns %d and %d",
				       path, xcol, ycol);
	if (status)
		mob_datafile_free_groups(groups, *ngroups), *ngroups = 0;
	return status;
}
