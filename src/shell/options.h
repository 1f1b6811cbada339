/* options.h - option specs as data: one row per option of a command,
 * {key, kind, choices, dimension, default, doc}.  The same row drives
 * parsing (args.c, figures.c), `help`, the man page (commands.c) and
 * completion (interactive.c), so they cannot disagree. */
#ifndef MOB_OPTIONS_H
#define MOB_OPTIONS_H

#include <stddef.h>
#include "lexer.h"
#include "units.h"

typedef enum mob_opt_kind {
	MOB_OPT_BARE,        /* a word alone: lin */
	MOB_OPT_CHOICE,      /* key=one of choices */
	MOB_OPT_LIST,        /* key=a,b: some of choices */
	MOB_OPT_NUMBER,      /* key=value in dim (units) */
	MOB_OPT_RANGE,       /* key=A..B or key=A in dim */
	MOB_OPT_COUNT,       /* key=N, a whole number */
	MOB_OPT_TEXT,        /* key=any text */
	MOB_OPT_FILE,        /* key=a file name */
	MOB_OPT_SETS,        /* key=set names, comma-separated */
	MOB_OPT_PARAM_RANGE, /* PARAMETER=A..B for any parameter (scan) */
	MOB_OPT_COLUMN       /* key=a column of the quantity's table */
} mob_opt_kind;

typedef struct mob_option_spec {
	const char *key;             /* NULL ends a list */
	mob_opt_kind kind;
	const char *const *choices;  /* CHOICE, LIST: NULL-terminated */
	mob_dim dim;                 /* NUMBER, RANGE */
	const char *def;             /* the default as help shows it, or "" */
	const char *doc;
	int id;                      /* what it sets, for its parser */
} mob_option_spec;

/* The spec of key in a NULL-key-terminated list (bare words match by
 * text), or NULL. */
const mob_option_spec *mob_option_find(const mob_option_spec *specs,
				       const char *key, size_t len);

/* Whether the option is written KEY=VALUE (everything but bare words). */
int mob_option_has_value(const mob_option_spec *o);

/* "steady | unsteady": the choices joined by sep into buf. */
void mob_option_choices_text(const mob_option_spec *o, const char *sep,
			     char *buf, size_t n);

/* What the value is, for help and usage: "steady|unsteady", "A..B",
 * "N", "FILE", "TEXT", "a,b", "COLUMN"; "" for a bare word. */
void mob_option_value_text(const mob_option_spec *o, char *buf, size_t n);

/* The allowed keys, "f=, n=, lin, model=", for messages. */
void mob_option_keys_text(const mob_option_spec *specs, char *buf,
			  size_t n);

/* The spec of option word w, a KEY=VALUE or a bare word in the form of
 * its row, or NULL with an error on w that names the allowed keys: an
 * "unknown option", or an "unexpected word" where no option is bare.  The
 * prologue of a command's own option parser (fit, simulate). */
const mob_option_spec *mob_option_of_word(const mob_option_spec *specs,
					  const mob_word *w, mob_error *e);

/* The index of choice text[0..len) in o's choices, or -1. */
int mob_option_choice_index(const mob_option_spec *o, const char *text,
			    size_t len);

#endif
