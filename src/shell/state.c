/* state.c - writing the session as a replayable script. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "config.h"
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

/* KEY=VALUE for every parameter of the set; C rather than ka when the
 * user fixed the ratio. */
static void write_params(FILE *out, const mob_set *set)
{
	int n;
	const mob_param_info *table = mob_param_table(&n);
	char buf[MOB_UNITS_FMT_MAX];

	for (int i = 0; i < n; i++) {
		const char *name = table[i].name;

		if (!strcmp(name, "C") && isnan(set->C))
			continue;
		if (!strcmp(name, "ka") && !isnan(set->C))
			continue;
		exact_text(buf, sizeof buf, mob_set_value(set, &table[i]),
			   table[i].dim);
		fprintf(out, " %s=%s", name, buf);
	}
	fputc('\n', out);
}

int mob_state_write(mob_session *s, FILE *out)
{
	int has_rbc = mob_session_find(s, "rbc") != NULL;

	fprintf(out, "# mobsh %s session: `source` this file to restore it\n",
		PACKAGE_VERSION);
	fprintf(out, "reset\nprecision %d\ntime %s\nuse rbc\n", s->precision,
		s->time_on ? "on" : "off");
	fprintf(out, "format %s\n", mob_table_fmt_name(s->table_format));
	/* rbc first: replaying puts it first, so a second save is equal */
	if (has_rbc) {
		fprintf(out, "set");
		write_params(out, mob_session_find(s, "rbc"));
	}
	for (int i = 0; i < s->nsets; i++) {
		const mob_set *set = &s->sets[i];

		if (strcmp(set->name, "rbc")) {
			fprintf(out, "new %s from %s", set->name, set->preset);
			write_params(out, set);
		}
	}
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
	s->table_format = MOB_FMT_AUTO;
}
