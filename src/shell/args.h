/* args.h - parsing the words of a command: key=value words, numbers
 * with units (through units.h) and ranges, directions and choices, and
 * the options of a quantity (range, n, lin, model, bending, K) into a
 * request for the scene layer.  Errors point at the offending word. */
#ifndef MOB_ARGS_H
#define MOB_ARGS_H

#include <stddef.h>
#include "errors.h"
#include "lexer.h"
#include "series.h"
#include "session.h"
#include "units.h"

#define MOB_MAX_ROWS 100000000L /* rows of one table (they stream) */
#define MOB_MAX_SCAN 100000L    /* points of one scan (each is a solve) */

/* One range key a quantity accepts. */
typedef struct mob_axis_key {
	const char *key;
	mob_xaxis axis;
	mob_dim dim;
} mob_axis_key;

/* What a quantity command accepts, and its default range. */
typedef struct mob_quantity_info {
	mob_quantity q;
	const mob_axis_key *axes;
	mob_range def;
	int has_model, has_bending, has_K;
} mob_quantity_info;

/* Parsed options of a quantity or scan command. */
typedef struct mob_qparse {
	mob_request rq;
	const mob_word *range_word, *n_word;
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

/* The quantity's description, and its options from words[first] (the
 * direction) on, with the defaults of qi; scan: a parameter range. */
const mob_quantity_info *mob_args_quantity_of(mob_quantity q);
int mob_args_parse_quantity(mob_session *s, mob_command_line *cl, int first,
			    const mob_quantity_info *qi, int scan,
			    mob_qparse *qp, mob_error *e);

#endif
