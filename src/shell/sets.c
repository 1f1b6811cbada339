/* sets.c - parameter table, presets, and checks with messages. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stddef.h>
#include <string.h>
#include "markup.h"
#include "sets.h"

const mob_param_info *mob_param_at(int i)
{
	int n;
	const mob_param_desc *d = mob_param_descs(&n);

	if (i == MOB_P_KA + 1)
		return mob_param_C();
	return i <= MOB_P_KA ? &d[i] : &d[i - 1];
}

int mob_param_index(const mob_param_info *pi)
{
	mob_param_id id = mob_param_desc_id(pi);

	if (pi == mob_param_C())
		return MOB_P_KA + 1;
	return id <= MOB_P_KA ? (int)id : (int)id + 1;
}

int mob_param_is_C(const mob_param_info *pi)
{
	return pi == mob_param_C();
}

const mob_param_info *mob_param_find(const char *name, size_t len)
{
	return mob_param_desc_find(name, len);
}

const char *mob_param_names(void)
{
	static char names[128]; /* the same text every time: set once */

	if (!names[0]) {
		size_t used = 0;

		for (int i = 0; i < MOB_SET_PARAMS; i++)
			used += (size_t)snprintf(names + used,
						 sizeof names - used, "%s%s",
						 i ? " " : "",
						 mob_param_at(i)->name);
	}
	return names;
}

static const mob_set_text texts[MOB_SET_TEXTS] = {
	{ "label", offsetof(mob_set, label), MOB_SET_LABEL_MAX,
	  "legend text, markup as in titles (z_0 = 1.5 R); the set's name when not given" },
};

const mob_set_text *mob_set_text_at(int i)
{
	return i >= 0 && i < MOB_SET_TEXTS ? &texts[i] : NULL;
}

const mob_set_text *mob_set_text_find(const char *name, size_t len)
{
	for (int i = 0; i < MOB_SET_TEXTS; i++)
		if (strlen(texts[i].name) == len && !strncmp(texts[i].name, name, len))
			return &texts[i];
	return NULL;
}

const char *mob_set_text_get(const mob_set *s, const mob_set_text *t)
{
	return (const char *)s + t->offset;
}

int mob_set_text_put(mob_set *s, const mob_set_text *t, const char *text,
		     size_t off, size_t len, mob_error *e)
{
	char plain[4 * MOB_SET_LABEL_MAX];
	mob_render_error err = { 0 };
	size_t n = strlen(text);

	if (n >= t->size)
		return mob_error_at(e, MOB_ERR_COMMAND, off, len,
				    "%s is %zu bytes long (at most %zu)",
				    t->name, n, t->size - 1);
	if (mob_markup_to_plain(text, plain, sizeof plain, &err))
		return mob_error_at(e, MOB_ERR_COMMAND, off, len,
				    "%s is not valid markup: %s", t->name, err.msg);
	memcpy((char *)s + t->offset, text, n + 1);
	return 0;
}

void mob_set_legend(const mob_set *s, char *buf, size_t n)
{
	size_t k = 0;

	if (s->label[0]) {
		snprintf(buf, n, "%s", s->label);
		return;
	}
	for (const char *p = s->name; *p && k + 2 < n; p++) {
		if (strchr("\\_^{}", *p))
			buf[k++] = '\\';
		buf[k++] = *p;
	}
	buf[k] = '\0';
}

const char *mob_set_key_names(void)
{
	static char names[160]; /* the same text every time: set once */

	if (!names[0]) {
		size_t used = (size_t)snprintf(names, sizeof names, "%s",
					       mob_param_names());

		for (int i = 0; i < MOB_SET_TEXTS; i++)
			used += (size_t)snprintf(names + used, sizeof names - used,
						 " %s", texts[i].name);
	}
	return names;
}

static void fill_rbc(mob_set *s)
{
	s->p = mob_params_default();
	s->C = 100;
}

/* A giant unilamellar vesicle, fluid (ks = 0).  Rawicz et al., Biophys.
 * J. 79, 328 (2000), micropipette aspiration of PC bilayers: kb ~ 20 kT
 * and the area-stretch modulus ka ~ 0.24 N/m (kept: a bilayer is nearly
 * inextensible, so its in-plane longitudinal mode is stiff, T_l ~ 10 ns);
 * tension 1 uN/m, in the low-tension (entropic) regime of the same
 * aspiration experiments (Evans & Rawicz, PRL 64, 2094 (1990): 1e-6 to
 * 1e-4 N/m), where tension and bending both act at z0 ~ 100 nm (tension
 * z0^2/kb ~ 0.3). */
static void fill_guv(mob_set *s)
{
	s->p = mob_params_default();
	s->p.ks = 0;
	s->p.ka = 0.24;
	s->p.kb = 20 * MOB_KB * s->p.T;
	s->p.tension = 1e-6;
	s->C = NAN;
}

static void fill_wall(mob_set *s)
{
	mob_params d = mob_params_default();

	s->p = mob_params_hard_wall(&d);
	s->C = NAN;
}

static const mob_preset presets[] = {
	{ "rbc", "red blood cell, Daddi-Moussa-Ider et al., PRE 93, 012612 (2016)", fill_rbc },
	{ "guv", "fluid lipid vesicle under tension 1 uN/m, Rawicz et al., Biophys. J. 79, 328 (2000); Evans & Rawicz, PRL 64, 2094 (1990)", fill_guv },
	{ "wall", "hard wall: all moduli infinite", fill_wall },
};

const mob_preset *mob_preset_table(int *n)
{
	*n = (int)(sizeof presets / sizeof presets[0]);
	return presets;
}

const mob_preset *mob_preset_find(const char *name)
{
	for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
		if (!strcmp(presets[i].name, name))
			return &presets[i];
	return NULL;
}

void mob_set_init(mob_set *s, const char *name, const mob_preset *preset)
{
	memset(s, 0, sizeof *s);
	snprintf(s->name, sizeof s->name, "%s", name);
	if (!preset)
		preset = &presets[0];
	preset->fill(s);
	snprintf(s->preset, sizeof s->preset, "%s", preset->name);
}

/* ka = C ks with 0 * inf read as the incompressible limit of a finite C. */
static double ka_from_C(double C, double ks)
{
	if (ks == 0 || C == 0)
		return isinf(C) && ks == 0 ? INFINITY : 0;
	return C * ks;
}

void mob_set_assign(mob_set *s, const mob_param_info *pi, double v)
{
	if (mob_param_is_C(pi)) {
		s->C = v;
	} else {
		mob_param_put(&s->p, pi, v);
		if (mob_param_desc_id(pi) == MOB_P_KA)
			s->C = NAN;
	}
	if (!isnan(s->C))
		s->p.ka = ka_from_C(s->C, s->p.ks);
}

double mob_set_value(const mob_set *s, const mob_param_info *pi)
{
	if (mob_param_is_C(pi))
		return isnan(s->C) ? s->p.ka / s->p.ks : s->C;
	return mob_param_get(&s->p, pi);
}

static void fmt(char *buf, size_t n, double v, mob_dim dim)
{
	mob_units_format(buf, n, v, dim, 6, 0, 0);
}

const char *mob_set_rule_text(const mob_param_desc *d, double v, char *buf,
			      size_t n)
{
	char a[MOB_UNITS_FMT_MAX], b[MOB_UNITS_FMT_MAX];
	double lo, hi;

	if (isnan(v) || mob_param_in_working_range(d, v))
		return mob_param_rule_text(d);
	mob_param_working_range(d, &lo, &hi);
	fmt(a, sizeof a, lo, d->dim);
	fmt(b, sizeof b, hi, d->dim);
	snprintf(buf, n,
		 "is outside %s..%s, the working range of %s (its typical range widened by %d decades each way), where every quantity is computed without overflow",
		 a, b, d->name, MOB_WORKING_DECADES);
	return buf;
}

int mob_set_check(const mob_set *s, mob_error *e, const char **which)
{
	char a[MOB_UNITS_FMT_MAX], b[MOB_UNITS_FMT_MAX], rule[MOB_RULE_TEXT_MAX];
	mob_param_id bad;
	const mob_params *p = &s->p;
	const mob_param_desc *d;
	int n;

	*which = "C";
	if (!isnan(s->C) && !mob_param_allowed(mob_param_C(), s->C, 0))
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "C = %g %s", s->C,
				     mob_set_rule_text(mob_param_C(), s->C,
						       rule, sizeof rule));
	if (!mob_params_check(p, &bad))
		return 0;
	d = mob_param_descs(&n) + bad;
	*which = d->name;
	fmt(a, sizeof a, mob_param_get(p, d), d->dim);
	if (d->rule == MOB_RULE_ABOVE_R &&
	    mob_param_in_working_range(d, mob_param_get(p, d))) {
		fmt(b, sizeof b, p->R, MOB_DIM_LENGTH);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "%s = %s must exceed R = %s (the particle would touch the membrane)",
				     d->name, a, b);
	}
	return mob_error_set(e, MOB_ERR_COMMAND, "%s = %s %s", d->name, a,
			     mob_set_rule_text(d, mob_param_get(p, d), rule,
					       sizeof rule));
}

int mob_set_name_ok(const char *name)
{
	size_t n = strlen(name);

	if (n == 0 || n >= MOB_SET_NAME_MAX || !isalpha((unsigned char)name[0]))
		return 0;
	for (size_t i = 0; i < n; i++)
		if (!isalnum((unsigned char)name[i]) && name[i] != '_' &&
		    name[i] != '-')
			return 0;
	return 1;
}
