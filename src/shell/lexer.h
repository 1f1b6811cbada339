/* lexer.h - splits a line into commands (`;`, `#` comments) and a command
 * into words, keeping every word's byte offset in the line so errors can
 * point at it.  "..." groups a word with spaces (quotes removed into the
 * word's own buffer; inside quotes \" and \\ stand for " and \).  An
 * unquoted `>` or `>>` ends the word before it and starts a redirection
 * to the next word, with or without spaces: `td par>x.dat`. */
#ifndef MOB_LEXER_H
#define MOB_LEXER_H

#include <stddef.h>
#include "errors.h"

#define MOB_MAX_WORDS 64
#define MOB_MAX_LINE 65536

typedef struct mob_word {
	const char *text; /* NUL-terminated copy */
	size_t off;       /* offset of the word in the line */
	size_t len;       /* its length in the line */
	const char *value; /* for key=value: text after '=' (else NULL) */
	size_t value_off;  /* offset of the value in the line */
} mob_word;

typedef struct mob_command_line {
	mob_word w[MOB_MAX_WORDS];
	int n;
	const char *redirect;   /* file after `>` or `>>`, or NULL */
	size_t redirect_off, redirect_len;
	int redirect_append;    /* it was `>>` */
	char buf[MOB_MAX_LINE + MOB_MAX_WORDS]; /* storage for the words */
} mob_command_line;

/* The next command of line starting at *pos: [*start, *end) is its text;
 * *pos moves past the `;`.  Returns 0 at the end of the line. */
int mob_lex_next_command(const char *line, size_t *pos, size_t *start,
			 size_t *end);

/* Splits line[start..end) into words. */
int mob_lex_words(const char *line, size_t start, size_t end,
		  mob_command_line *cl, mob_error *e);

#endif
