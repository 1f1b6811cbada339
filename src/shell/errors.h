/* errors.h - errors are data: a command fills a mob_error that knows
 * which part of the line was wrong; only the session prints it, as
 *     FILE:LINE: message
 *         the line
 *                 ^~~~
 * The kind decides the exit status of a script that stops on it. */
#ifndef MOB_ERRORS_H
#define MOB_ERRORS_H

#include <stddef.h>

/* Exit statuses of mobsh (documented in mobsh(1)). */
enum {
	MOB_EXIT_OK = 0,
	MOB_EXIT_COMMAND = 1, /* a command in a script failed */
	MOB_EXIT_USAGE = 2,   /* bad command line */
	MOB_EXIT_IO = 3,      /* a file could not be read or written, only */
	MOB_EXIT_NUMERIC = 4  /* a computation failed */
};

typedef enum mob_errkind {
	MOB_ERR_NONE = 0,
	MOB_ERR_COMMAND,  /* unknown command, bad option, bad value, a
			   * figure that cannot be drawn as asked */
	MOB_ERR_IO,       /* cannot open, read or write a file */
	MOB_ERR_NUMERIC   /* the theory could not compute a point */
} mob_errkind;

#define MOB_ERR_MSG_MAX 320

typedef struct mob_error {
	mob_errkind kind;
	int has_pos;     /* off/len point into the current line */
	size_t off, len;
	char msg[MOB_ERR_MSG_MAX];
} mob_error;

/* Fills e (printf-style message) and returns -1, so a handler can write
 * `return mob_error_at(e, ...)`. */
int mob_error_at(mob_error *e, mob_errkind kind, size_t off, size_t len,
		 const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));
int mob_error_set(mob_error *e, mob_errkind kind, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

int mob_error_exit_status(mob_errkind kind);

#endif
