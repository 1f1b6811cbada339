/* fail.c - the render layer's error reporting (mob_render_fail and
 * mob_render_fail_as, declared in backend.h beside mob_render_error).
 * Its own file, below render.c and the backends: markup.c and the
 * backends report errors without depending on render.c, which uses them. */
#include <stdarg.h>
#include <stdio.h>

#include "backend.h"

static void fill_error(mob_render_error *err, mob_render_errkind kind,
	const char *fmt, va_list ap)
{
	if (err) {
		vsnprintf(err->msg, sizeof err->msg, fmt, ap);
		err->kind = kind;
	}
}

int mob_render_fail(mob_render_error *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fill_error(err, MOB_RENDER_ERR_REQUEST, fmt, ap);
	va_end(ap);
	return -1;
}

int mob_render_fail_as(mob_render_error *err, mob_render_errkind kind,
	const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fill_error(err, kind, fmt, ap);
	va_end(ap);
	return -1;
}
