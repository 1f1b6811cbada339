/* session.h - the state of one mobsh session and the line reader that
 * keyboard, -c, scripts, standard input and `source` all go through. */
#ifndef MOB_SESSION_H
#define MOB_SESSION_H

#include <signal.h>
#include <stdio.h>
#include <sys/types.h>
#include "errors.h"
#include "scene.h"
#include "sets.h"
#include "table.h"

#define MOB_MAX_DEPTH 16

/* How a panel of the scene being built was made, for `save` and `record`
 * (state.c): its command (a data file as the absolute path that was
 * read), the set current then and the sets it drew, as they were then. */
typedef struct mob_panel_source {
	char *command;
	char cur[MOB_SET_NAME_MAX];
	int nsets;
	mob_set sets[MOB_SCENE_MAX_SETS + 1];
} mob_panel_source;

typedef struct mob_session {
	mob_set sets[MOB_MAX_SETS];
	int nsets, cur;
	int precision;        /* significant digits in tables */
	mob_table_fmt table_format; /* `format`; MOB_FMT_AUTO (0) by default */
	int time_on;          /* report wall time and largest err */
	int keep_going;       /* continue a script after an error */
	int interactive;      /* a person is typing */
	int quit;             /* `quit` was given */
	int depth;            /* source nesting */
	int tables;           /* tables written to out so far */
	FILE *out;            /* where tables go */
	FILE *msg;            /* where errors and warnings go */
	char *out_path;       /* `output FILE`: its name (out writes to it) */
	off_t out_good;       /* its length after the last command that
				 succeeded (-1: no regular file to cut) */
	const char *file;     /* name of the current input, for messages */
	char *dir;            /* the directory of the script being read, where
			       * its relative `source` and data= paths start;
			       * NULL for the keyboard, -c and standard input */
	long line;            /* its line number */
	mob_errkind worst;    /* most serious error so far */
	double last_err;      /* largest error estimate of the last command */
	FILE *record;         /* `record FILE`: commands that succeeded */
	int record_depth;     /* the source level `record` was given at */
	volatile sig_atomic_t *cancel;
	char render_note[256]; /* the renderer's last warning shown */
	mob_scene scene;      /* the figure `scene`/`panel` build, `render` draws */
	char *scene_command;  /* the `scene` that started it, or NULL */
	mob_panel_source panel_source[MOB_SCENE_MAX_PANELS]; /* one a panel */
	mob_scene scratch;    /* `plot`'s figure, a `scene` being checked */
	/* the words of the line being run, one a source level (`source`
	 * runs lines inside a command), allocated on first use */
	struct mob_command_line *lines[MOB_MAX_DEPTH + 1];
} mob_session;

void mob_session_init(mob_session *s);
void mob_session_free(mob_session *s);

/* The current set. */
mob_set *mob_session_set(mob_session *s);
mob_set *mob_session_find(mob_session *s, const char *name);

/* Runs one line of input (may hold several commands; the first that
 * fails ends the line unless keep_going). Returns 0, or -1 when a command
 * failed (already reported on s->msg). */
int mob_session_run_line(mob_session *s, const char *line);

/* Runs a whole stream as a script; name is used in messages. Stops at the
 * first error unless keep_going. Returns 0 or -1. */
int mob_session_run_stream(mob_session *s, FILE *in, const char *name);
/* Runs the script at path (as given: see mob_session_path); while it
 * runs, its directory is s->dir. */
int mob_session_run_file(mob_session *s, const char *path, mob_error *e);

/* The path a script names for a file it reads (`source`, data=): a
 * relative path is looked up in the directory of the script being read,
 * then (when it is not there) in the current directory, as C's
 * #include "..."; for the keyboard, -c and standard input it is taken
 * from the current directory; an absolute path stays.  Returns path or
 * buf (of n bytes), or NULL with e set when the joined path does not fit. */
const char *mob_session_path(const mob_session *s, const char *path,
			     char *buf, size_t n, mob_error *e);

/* Prints the validity warnings of a set (DESIGN.md §3) once. */
void mob_session_warn_once(mob_session *s, mob_set *set);

/* Prints an error as FILE:LINE: message, the line, and a caret. */
void mob_session_report(mob_session *s, const char *line, const mob_error *e);

#endif
