/* state.c - writing the session as a replayable script. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config.h"
#include "figures.h"
#include "state.h"
#include "units.h"

/* The shortest compact text of v (in dim) that parses back to v exactly. */
static void exact_text(char *buf, size_t n, double v, mob_dim dim)
{
	mob_units_spec spec = { dim, NULL, 1, 300, 1 };

	for (int digits = 1; digits <= 17; digits++) {
		double back;

		mob_units_format(buf, n, v, dim, digits, MOB_UNITS_COMPACT, 0);
		if (!mob_units_parse(buf, strlen(buf), &spec, &back, NULL) &&
		    back == v)
			return;
	}
	snprintf(buf, n, "%.17g", v); /* bare SI always round-trips */
}

/* Whether the parameter is written: C rather than ka when the user fixed
 * the ratio. */
static int param_written(const mob_set *set, const mob_param_info *pi)
{
	if (mob_param_is_C(pi))
		return !isnan(set->C);
	if (mob_param_desc_id(pi) == MOB_P_KA)
		return isnan(set->C);
	return !(pi->unset && isnan(mob_set_value(set, pi))); /* as new */
}

static void put_text(FILE *out, const char *text);

/* [PREFIX.]KEY=VALUE for every parameter of the set, then its texts
 * (label="..."; PREFIX names the set in `set NAME.KEY=VALUE`, NULL for
 * none).  A text not given is left out of a new set's line, and written
 * as "" where a `set` may have to take it back. */
static void write_params(FILE *out, const char *prefix, const mob_set *set)
{
	char buf[MOB_UNITS_FMT_MAX];

	for (int i = 0; i < MOB_SET_PARAMS; i++) {
		const mob_param_info *pi = mob_param_at(i);
		const char *name = pi->name;

		if (!param_written(set, pi))
			continue;
		exact_text(buf, sizeof buf, mob_set_value(set, pi), pi->dim);
		fprintf(out, " %s%s%s=%s", prefix ? prefix : "",
			prefix ? "." : "", name, buf);
	}
	for (int i = 0; i < MOB_SET_TEXTS; i++) {
		const mob_set_text *t = mob_set_text_at(i);
		const char *text = mob_set_text_get(set, t);

		if (!text[0] && !prefix)
			continue;
		fprintf(out, " %s%s%s=", prefix ? prefix : "", prefix ? "." : "",
			t->name);
		put_text(out, text);
	}
	fputc('\n', out);
}

/* Whether replaying a and b's parameters and texts gives the same set. */
static int same_params(const mob_set *a, const mob_set *b)
{
	if (isnan(a->C) != isnan(b->C) || strcmp(a->preset, b->preset))
		return 0;
	for (int i = 0; i < MOB_SET_PARAMS; i++) {
		const mob_param_info *pi = mob_param_at(i);

		if (param_written(a, pi) != param_written(b, pi) ||
		    (param_written(a, pi) &&
		     mob_set_value(a, pi) != mob_set_value(b, pi)))
			return 0;
	}
	for (int i = 0; i < MOB_SET_TEXTS; i++)
		if (strcmp(mob_set_text_get(a, mob_set_text_at(i)),
			   mob_set_text_get(b, mob_set_text_at(i))))
			return 0;
	return 1;
}

/* Text that the lexer reads back as the one word text: in quotes (with
 * \" and \\ inside) when it is empty or holds a space, a quote, a
 * backslash, ; or #, or begins with > (a redirection). */
static void put_text(FILE *out, const char *text)
{
	int quote = !*text || *text == '>';

	for (const char *p = text; *p && !quote; p++)
		quote = isspace((unsigned char)*p) || strchr("\"\\;#", *p);
	if (!quote) {
		fputs(text, out);
		return;
	}
	fputc('"', out);
	for (const char *p = text; *p; p++) {
		if (*p == '"' || *p == '\\')
			fputc('\\', out);
		fputc(*p, out);
	}
	fputc('"', out);
}

char *mob_state_command_text(const mob_word *w, int n)
{
	char *text = NULL;
	size_t len = 0;
	FILE *out = open_memstream(&text, &len);

	if (!out)
		return NULL;
	for (int i = 0; i < n; i++) {
		if (i)
			fputc(' ', out);
		if (w[i].value) { /* KEY= as it is, the value quoted if need be */
			fprintf(out, "%.*s", (int)(w[i].value - w[i].text),
				w[i].text);
			put_text(out, w[i].value);
		} else {
			put_text(out, w[i].text);
		}
	}
	if (fclose(out) != 0) {
		free(text);
		return NULL;
	}
	return text;
}

/* The set name as the saved script has made it by the scene's turn: the
 * session's set, or (the set rbc dropped later) rbc as `reset` makes it. */
static const mob_set *set_as_written(mob_session *s, const char *name,
				     mob_set *rbc)
{
	const mob_set *set = mob_session_find(s, name);

	if (!set && !strcmp(name, "rbc")) {
		mob_set_init(rbc, "rbc", NULL);
		return rbc;
	}
	return set;
}

/* A panel with the sets it drew as they were when it was added: each is
 * made or changed to that state, the panel command given, and the set
 * put back (or dropped) after it. */
static void write_panel(mob_session *s, const mob_panel_source *src,
			FILE *out)
{
	const mob_set *now[MOB_SCENE_MAX_SETS + 1];
	mob_set rbc;

	for (int k = 0; k < src->nsets; k++) {
		const mob_set *then = &src->sets[k];

		now[k] = set_as_written(s, then->name, &rbc);
		if (!now[k]) {
			fprintf(out, "new %s from %s", then->name, then->preset);
			write_params(out, NULL, then);
		} else if (!same_params(now[k], then)) {
			fprintf(out, "set");
			write_params(out, then->name, then);
		}
	}
	fprintf(out, "use %s\n%s\n", src->cur, src->command);
	for (int k = 0; k < src->nsets; k++) {
		const mob_set *then = &src->sets[k];

		if (!now[k]) {
			fprintf(out, "drop %s\n", then->name);
		} else if (!same_params(now[k], then)) {
			fprintf(out, "set");
			write_params(out, then->name, now[k]);
		}
	}
}

/* The scene being built, if any: `scene` as it was given, then every
 * panel. */
static void write_scene(mob_session *s, FILE *out)
{
	if (!s->scene_command && s->scene.npanels == 0)
		return;
	fprintf(out, "# the scene being built (each panel with its sets as they were)\n");
	if (s->scene_command)
		fprintf(out, "%s\n", s->scene_command);
	for (int i = 0; i < s->scene.npanels; i++)
		write_panel(s, &s->panel_source[i], out);
}

int mob_state_write(mob_session *s, FILE *out)
{
	int has_rbc = mob_session_find(s, "rbc") != NULL;

	fprintf(out, "# mobsh %s session: `source` this file to restore it\n",
		PACKAGE_VERSION);
	fprintf(out, "reset\nprecision %d\ntime %s\noutput ", s->precision,
		s->time_on ? "on" : "off");
	put_text(out, s->out_path ? s->out_path : "-");
	fprintf(out, "\nuse rbc\n");
	fprintf(out, "format %s\n", mob_table_fmt_name(s->table_format));
	/* rbc first: replaying puts it first, so a second save is equal */
	if (has_rbc) {
		fprintf(out, "set");
		write_params(out, NULL, mob_session_find(s, "rbc"));
	}
	for (int i = 0; i < s->nsets; i++) {
		const mob_set *set = &s->sets[i];

		if (strcmp(set->name, "rbc")) {
			fprintf(out, "new %s from %s", set->name, set->preset);
			write_params(out, NULL, set);
		}
	}
	write_scene(s, out);
	if (!has_rbc)
		fprintf(out, "drop rbc\n");
	fprintf(out, "use %s\n", mob_session_set(s)->name);
	return ferror(out) ? -1 : 0;
}

void mob_state_reset(mob_session *s)
{
	mob_set_init(&s->sets[0], "rbc", NULL);
	s->nsets = 1;
	s->cur = 0;
	s->precision = 10;
	s->time_on = 0;
	mob_figures_clear(s);
	s->table_format = MOB_FMT_AUTO;
}
