/* lines.c - bounded line reading (lines.h). */
#include <errno.h>
#include "lines.h"

void mob_lines_init(mob_lines *r, FILE *in)
{
	r->in = in;
	r->buf[0] = '\0';
	r->len = r->total = r->bytes = 0;
	r->number = 0;
}

mob_line_status mob_lines_next(mob_lines *r)
{
	size_t kept = 0, total = 0;
	int c;

	errno = 0;
	while ((c = getc_unlocked(r->in)) != EOF && c != '\n') {
		if (kept < MOB_MAX_LINE)
			r->buf[kept++] = (char)c;
		if (++total > (size_t)MOB_LINE_ENDLESS)
			break;
	}
	r->bytes += total + (c == '\n');
	r->buf[kept] = '\0';
	r->len = kept;
	r->total = total;
	if (total > (size_t)MOB_LINE_ENDLESS)
		return MOB_LINE_NO_END;
	if (c == EOF && ferror(r->in))
		return MOB_LINE_ERROR;
	if (c == EOF && total == 0)
		return MOB_LINE_END;
	r->number++;
	if (kept == total && kept > 0 && r->buf[kept - 1] == '\r') {
		r->buf[--kept] = '\0';
		r->len = r->total = kept;
	}
	return MOB_LINE_OK;
}
