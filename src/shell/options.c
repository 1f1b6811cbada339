/* options.c - lookups and texts of option specs (options.h). */
#include <stdio.h>
#include <string.h>
#include "options.h"

const mob_option_spec *mob_option_find(const mob_option_spec *specs,
				       const char *key, size_t len)
{
	for (const mob_option_spec *o = specs; o && o->key; o++)
		if (o->kind != MOB_OPT_PARAM_RANGE && strlen(o->key) == len &&
		    !strncmp(o->key, key, len))
			return o;
	return NULL;
}

int mob_option_has_value(const mob_option_spec *o)
{
	return o->kind != MOB_OPT_BARE;
}

void mob_option_choices_text(const mob_option_spec *o, const char *sep,
			     char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; o->choices && o->choices[i] && used < n; i++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 i ? sep : "", o->choices[i]);
}

void mob_option_value_text(const mob_option_spec *o, char *buf, size_t n)
{
	switch (o->kind) {
	case MOB_OPT_BARE: snprintf(buf, n, "%s", ""); break;
	case MOB_OPT_CHOICE: mob_option_choices_text(o, "|", buf, n); break;
	case MOB_OPT_LIST: mob_option_choices_text(o, ",", buf, n); break;
	case MOB_OPT_NUMBER: snprintf(buf, n, "%s", "VALUE"); break;
	case MOB_OPT_RANGE:
	case MOB_OPT_PARAM_RANGE: snprintf(buf, n, "%s", "A..B"); break;
	case MOB_OPT_COUNT: snprintf(buf, n, "%s", "N"); break;
	case MOB_OPT_TEXT: snprintf(buf, n, "%s", "TEXT"); break;
	case MOB_OPT_FILE: snprintf(buf, n, "%s", "FILE"); break;
	case MOB_OPT_SETS: snprintf(buf, n, "%s", "SET,..."); break;
	case MOB_OPT_COLUMN: snprintf(buf, n, "%s", "COLUMN"); break;
	}
}

void mob_option_keys_text(const mob_option_spec *specs, char *buf,
			  size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (const mob_option_spec *o = specs; o && o->key && used < n; o++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s%s",
					 used ? ", " : "", o->key,
					 o->kind == MOB_OPT_BARE ? ""
					 : o->kind == MOB_OPT_PARAM_RANGE ? "=A..B"
					 : "=");
}

int mob_option_choice_index(const mob_option_spec *o, const char *text,
			    size_t len)
{
	for (int i = 0; o->choices && o->choices[i]; i++)
		if (strlen(o->choices[i]) == len &&
		    !strncmp(o->choices[i], text, len))
			return i;
	return -1;
}

static int has_bare_option(const mob_option_spec *specs)
{
	for (const mob_option_spec *o = specs; o->key; o++)
		if (!mob_option_has_value(o))
			return 1;
	return 0;
}

const mob_option_spec *mob_option_of_word(const mob_option_spec *specs,
					  const mob_word *w, mob_error *e)
{
	size_t key_len = w->value ? (size_t)(w->value - 1 - w->text)
				  : strlen(w->text);
	const mob_option_spec *o = mob_option_find(specs, w->text, key_len);
	char allowed[200];

	if (o && mob_option_has_value(o) == !!w->value)
		return o;
	mob_option_keys_text(specs, allowed, sizeof allowed);
	mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
		     w->value || has_bare_option(specs)
		     ? "unknown option '%s' (allowed: %s)"
		     : "unexpected word '%s' (allowed: %s)",
		     w->text, allowed);
	return NULL;
}
