/* lines.h - reading text a line at a time in bounded memory, for scripts
 * (session.c) and data files (datafile.c).  A line keeps at most
 * MOB_MAX_LINE bytes; the rest of a longer one is skipped and counted, up
 * to MOB_LINE_ENDLESS bytes, beyond which the input is given up on
 * (/dev/zero has no newline).  "\n" and "\r\n" end a line; NUL bytes are
 * kept (strlen(r->buf) < r->len shows them). */
#ifndef MOB_LINES_H
#define MOB_LINES_H

#include <stdio.h>
#include "lexer.h"

#define MOB_LINE_ENDLESS (16L << 20)

typedef struct mob_lines {
	FILE *in;
	char buf[MOB_MAX_LINE + 1];
	size_t len;       /* bytes kept in buf (without the newline) */
	size_t total;     /* the line's whole length */
	size_t bytes;     /* read from in so far, newlines included */
	long number;      /* 1-based number of the last line read */
} mob_lines;

typedef enum mob_line_status {
	MOB_LINE_OK = 1,       /* a line; r->total > r->len when too long */
	MOB_LINE_END = 0,      /* end of input */
	MOB_LINE_ERROR = -1,   /* a read error; errno says which */
	MOB_LINE_NO_END = -2   /* more than MOB_LINE_ENDLESS bytes, no newline */
} mob_line_status;

void mob_lines_init(mob_lines *r, FILE *in);
mob_line_status mob_lines_next(mob_lines *r);

#endif
