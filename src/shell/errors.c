/* errors.c - filling mob_error values. */
#include <stdarg.h>
#include <stdio.h>
#include "errors.h"

static void fill(mob_error *e, mob_errkind kind, const char *fmt, va_list ap)
{
	e->kind = kind;
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
}

int mob_error_at(mob_error *e, mob_errkind kind, size_t off, size_t len,
		 const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fill(e, kind, fmt, ap);
	va_end(ap);
	e->has_pos = 1;
	e->off = off;
	e->len = len ? len : 1;
	return -1;
}

int mob_error_set(mob_error *e, mob_errkind kind, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fill(e, kind, fmt, ap);
	va_end(ap);
	e->has_pos = 0;
	return -1;
}

int mob_error_exit_status(mob_errkind kind)
{
	switch (kind) {
	case MOB_ERR_NONE: return MOB_EXIT_OK;
	case MOB_ERR_IO: return MOB_EXIT_IO;
	case MOB_ERR_NUMERIC: return MOB_EXIT_NUMERIC;
	default: return MOB_EXIT_COMMAND;
	}
}
