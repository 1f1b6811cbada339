/* render.h - the render layer's entry points.
 *
 * mob_render draws a figure to a file with a named backend ("cairo", the
 * default when backend is NULL or "", or "gnuplot").  The format comes
 * from the file's extension (.png .pdf .svg; .tex with gnuplot).  Errors
 * are data: 0 on success, else -1 with err->msg set; nothing is printed,
 * and a failed render leaves no file behind.
 */
#ifndef MOB_RENDER_RENDER_H
#define MOB_RENDER_RENDER_H

#include "backend.h"
#include "figure.h"
#include "layout.h"

int mob_render(const mob_figure *fig, const char *path, const char *backend,
	mob_render_error *err);

/* The same, stopped (no file left, err says "interrupted") when *cancel
 * becomes nonzero while the backend waits on another program. */
int mob_render_stoppable(const mob_figure *fig, const char *path,
	const char *backend, volatile sig_atomic_t *cancel, mob_render_error *err);

/* The same with an explicit backend table (completed with defaults on a
 * private copy; the table itself is not changed). */
int mob_render_with(const mob_figure *fig, const char *path,
	const mob_backend *be, mob_render_error *err);

/* The backend table of a name, or NULL (err says which names exist). */
const mob_backend *mob_render_backend(const char *name, mob_render_error *err);

/* The layout a backend would use for fig (free with mob_layout_free):
 * lets callers and tests map data to the pixels of the output. */
int mob_render_layout(const mob_figure *fig, const char *backend,
	mob_layout **out, mob_render_error *err);

#endif
