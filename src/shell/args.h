/* args.h - parsing the words of a command: key=value words, numbers
 * with units (through units.h) and ranges, directions and choices, and
 * the options of a quantity (range, n, lin, model, bending, K) into a
 * request for the scene layer.  Errors point at the offending word. */
#ifndef MOB_ARGS_H
#define MOB_ARGS_H

#include <stddef.h>
#include "errors.h"
#include "lexer.h"
#include "options.h"
#include "quantity.h"
#include "series.h"
#include "session.h"
#include "units.h"

#define MOB_MAX_ROWS 100000000L /* rows of one table (they stream) */
#define MOB_MAX_SCAN 100000L    /* points of one scan (each is a solve) */

/* The option specs of a quantity command, built from its row of the
 * quantity table (with the texts they point to). */
#define MOB_QSPECS_MAX 16
typedef struct mob_qspecs {
	mob_option_spec spec[MOB_QSPECS_MAX]; /* NULL-key terminated */
	int n;
	char def[64], n_def[16], doc[8][48];
} mob_qspecs;

void mob_args_quantity_specs(const mob_quantity_desc *qd, int scan,
			     mob_qspecs *qs);

/* Parsed options of a quantity or scan command. */
typedef struct mob_qparse {
	mob_request rq;
	const mob_word *range_word, *n_word;
	const mob_word *at_word;    /* at=FILE[:COLUMN], or NULL */
	const mob_word *order_word; /* order=, or NULL */
	double *at_x;               /* its x values (rq.range.x), owned */
	int is_range, n_given, lin_given;
	long max_rows;
} mob_qparse;

/* The key of a key=value word: its length, and whether it is key. */
size_t mob_args_key_len(const mob_word *w);
int mob_args_key_is(const mob_word *w, const char *key);

/* Fills e with fmt (first %s: the word, second: allowed) at w; -1. */
int mob_args_bad_word(mob_error *e, const mob_word *w, const char *fmt,
		      const char *allowed);

/* text[0..len) (a part of w's value at offset off) in dimension dim;
 * kT and lengths in units of R are those of the current set ... */
int mob_args_parse_number(mob_session *s, const mob_word *w, const char *text,
			  size_t len, size_t off, mob_dim dim, int allow_inf,
			  double *v, mob_error *e);
/* The sampling of a trace, dt= or fs= in w, as typed (*v, in dim):
 * positive and finite, and only one of the two (*step_w, the word that
 * gave it, or NULL); *step_w becomes w.  -1 with e. */
int mob_args_parse_step(mob_session *s, const mob_word *w, mob_dim dim,
			const mob_word **step_w, double *v, mob_error *e);
/* ... or of the parameters p (a set being changed). */
int mob_args_parse_number_of(const mob_params *p, const mob_word *w,
			     const char *text, size_t len, size_t off,
			     mob_dim dim, int allow_inf, double *v, mob_error *e);
/* w's value as A..B (is_range) or a single value. */
int mob_args_parse_range(mob_session *s, const mob_word *w, mob_dim dim,
			 mob_range *r, int *is_range, mob_error *e);
int mob_args_parse_dir(const mob_word *w, mob_dir *dir, mob_error *e);
/* w's value as one of choices (NULL-terminated); *out its index. */
int mob_args_parse_choice(const mob_word *w, const char *const *choices,
			  int *out, const char *allowed, mob_error *e);

/* The quantity named by w that has all bits of use (MOB_QUSE_*), or
 * NULL with e filled from what (a format: %s the word, %s the names). */
const mob_quantity_desc *mob_args_quantity_word(const mob_word *w,
						unsigned use, const char *what,
						mob_error *e);

/* The options of quantity qd from words[first] (the direction) on, with
 * its defaults; scan: a parameter range instead of the x range.  Every
 * value is checked here, before the first row is computed.  With at=
 * the x values are read from the file into qp->at_x (rq.range.x points
 * to them): the caller frees them with mob_args_qparse_free, or takes
 * them over.  On failure nothing is left allocated. */
int mob_args_parse_quantity(mob_session *s, mob_command_line *cl, int first,
			    const mob_quantity_desc *qd, int scan,
			    mob_qparse *qp, mob_error *e);
void mob_args_qparse_free(mob_qparse *qp);

#endif
