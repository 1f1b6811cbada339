/* lexer.c - commands and words with their positions. */
#include <ctype.h>
#include <string.h>
#include "lexer.h"

int mob_lex_next_command(const char *line, size_t *pos, size_t *start,
			 size_t *end)
{
	size_t i = *pos;
	int quoted = 0;

	if (!line[i])
		return 0;
	*start = i;
	for (; line[i]; i++) {
		if (quoted && line[i] == '\\' && (line[i + 1] == '"' || line[i + 1] == '\\'))
			i++; /* an escaped quote or backslash inside quotes */
		else if (line[i] == '"')
			quoted = !quoted;
		else if (!quoted && (line[i] == ';' || line[i] == '#'))
			break;
	}
	*end = i;
	if (line[i] == '#') /* a comment ends the line */
		i += strlen(line + i);
	else if (line[i] == ';')
		i++;
	*pos = i;
	return 1;
}

/* Copies one word (quotes removed) into out; returns the line index after
 * it, or 0 on an unterminated quote. */
static size_t scan_word(const char *line, size_t i, size_t end, char *out,
			size_t *out_len)
{
	int quoted = 0;
	size_t n = 0;

	for (; i < end; i++) {
		char c = line[i];

		if (quoted && c == '\\' && i + 1 < end &&
		    (line[i + 1] == '"' || line[i + 1] == '\\')) {
			out[n++] = line[++i];
			continue;
		}
		if (c == '"') {
			quoted = !quoted;
			continue;
		}
		if (!quoted && (isspace((unsigned char)c) || c == '>'))
			break;
		out[n++] = c;
	}
	out[n] = '\0';
	*out_len = n;
	return quoted ? 0 : i;
}

static void set_value(mob_word *w, const char *line)
{
	const char *eq = strchr(w->text, '=');

	w->value = NULL;
	if (eq && eq != w->text && w->text[0] != '"') {
		const char *raw = memchr(line + w->off, '=', w->len);

		w->value = eq + 1;
		w->value_off = raw ? (size_t)(raw - line) + 1 : w->off;
	}
}

/* The `>` or `>>` at line[i]: remembered in cl; returns its length. */
static int scan_redirect(const char *line, size_t i, size_t end,
			 int want_redirect, mob_command_line *cl, mob_error *e)
{
	int n = i + 1 < end && line[i + 1] == '>' ? 2 : 1;

	if (want_redirect) /* `> >x`: the first one has no file */
		return mob_error_at(e, MOB_ERR_COMMAND, i, (size_t)n,
				    "'%s' needs a file name, not '%.*s'",
				    cl->redirect_append ? ">>" : ">", n,
				    line + i);
	if (cl->redirect)
		return mob_error_at(e, MOB_ERR_COMMAND, i, (size_t)n,
				    "a second '%.*s': a command writes its table to one file",
				    n, line + i);
	cl->redirect_append = n == 2;
	return n;
}

int mob_lex_words(const char *line, size_t start, size_t end,
		  mob_command_line *cl, mob_error *e)
{
	char *buf = cl->buf;
	size_t i = start, len, op_off = 0;
	int want_redirect = 0;

	cl->n = 0;
	cl->redirect = NULL;
	cl->redirect_append = 0;
	if (end - start > MOB_MAX_LINE)
		return mob_error_at(e, MOB_ERR_COMMAND, start, end - start,
				    "line too long (%zu bytes; the limit is %d)",
				    end - start, MOB_MAX_LINE);
	while (i < end) {
		size_t wstart, next;

		while (i < end && isspace((unsigned char)line[i]))
			i++;
		if (i >= end)
			break;
		wstart = i;
		if (line[i] == '>') {
			int n = scan_redirect(line, i, end, want_redirect, cl, e);

			if (n < 0)
				return -1;
			want_redirect = 1;
			op_off = i;
			i += (size_t)n;
			continue;
		}
		next = scan_word(line, i, end, buf, &len);
		if (!next)
			return mob_error_at(e, MOB_ERR_COMMAND, wstart,
					    end - wstart,
					    "unterminated quote");
		if (want_redirect) {
			cl->redirect = buf;
			cl->redirect_off = wstart;
			cl->redirect_len = next - wstart;
			want_redirect = 0;
		} else {
			mob_word *w;

			if (cl->n == MOB_MAX_WORDS)
				return mob_error_at(e, MOB_ERR_COMMAND, wstart,
						    end - wstart,
						    "too many words (the limit is %d)",
						    MOB_MAX_WORDS);
			w = &cl->w[cl->n++];
			w->text = buf;
			w->off = wstart;
			w->len = next - wstart;
			set_value(w, line);
		}
		buf += len + 1;
		i = next;
	}
	if (want_redirect)
		return mob_error_at(e, MOB_ERR_COMMAND, op_off,
				    cl->redirect_append ? 2 : 1,
				    "'%s' needs a file name",
				    cl->redirect_append ? ">>" : ">");
	return 0;
}
