/* sets.c - parameter table, presets, and checks with messages. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "sets.h"

static const mob_param_info params[] = {
	{ "R", MOB_DIM_LENGTH, 0, "particle radius" },
	{ "z0", MOB_DIM_LENGTH, 0, "distance from the particle centre to the membrane" },
	{ "eta", MOB_DIM_VISCOSITY, 0, "fluid viscosity" },
	{ "rho", MOB_DIM_DENSITY, 0, "fluid density (model=unsteady)" },
	{ "T", MOB_DIM_TEMPERATURE, 0, "temperature" },
	{ "ks", MOB_DIM_TENSION, 1, "membrane shear modulus (Skalak)" },
	{ "ka", MOB_DIM_TENSION, 1, "membrane area-dilatation modulus" },
	{ "C", MOB_DIM_NONE, 1, "ka/ks (sets ka = C ks, kept when ks changes)" },
	{ "kb", MOB_DIM_ENERGY, 1, "membrane bending modulus (Helfrich)" },
	{ "K", MOB_DIM_TENSION, 0, "optical-trap stiffness (psd)" },
};

const mob_param_info *mob_param_table(int *n)
{
	*n = (int)(sizeof params / sizeof params[0]);
	return params;
}

const mob_param_info *mob_param_find(const char *name, size_t len)
{
	for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
		if (strlen(params[i].name) == len &&
		    !strncmp(params[i].name, name, len))
			return &params[i];
	return NULL;
}

static void fill_rbc(mob_set *s)
{
	s->p = mob_params_default();
	s->C = 100;
}

/* Rawicz et al., Biophys. J. 79, 328 (2000): fluid lipid bilayer. */
static void fill_guv(mob_set *s)
{
	s->p = mob_params_default();
	s->p.ks = 0;
	s->p.ka = 0.24;
	s->p.kb = 20 * MOB_KB * s->p.T;
	s->C = NAN;
}

static void fill_wall(mob_set *s)
{
	s->p = mob_params_default();
	s->p.ks = s->p.ka = s->p.kb = INFINITY;
	s->C = NAN;
}

static const mob_preset presets[] = {
	{ "rbc", "red blood cell, Daddi-Moussa-Ider et al., PRE 93, 012612 (2016)", fill_rbc },
	{ "guv", "fluid lipid vesicle, Rawicz et al., Biophys. J. 79, 328 (2000)", fill_guv },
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
	const char *n = pi->name;

	if (!strcmp(n, "R")) s->p.R = v;
	else if (!strcmp(n, "z0")) s->p.z0 = v;
	else if (!strcmp(n, "eta")) s->p.eta = v;
	else if (!strcmp(n, "rho")) s->p.rho = v;
	else if (!strcmp(n, "T")) s->p.T = v;
	else if (!strcmp(n, "ks")) s->p.ks = v;
	else if (!strcmp(n, "ka")) { s->p.ka = v; s->C = NAN; }
	else if (!strcmp(n, "C")) s->C = v;
	else if (!strcmp(n, "kb")) s->p.kb = v;
	else if (!strcmp(n, "K")) s->p.K = v;
	if (!isnan(s->C))
		s->p.ka = ka_from_C(s->C, s->p.ks);
}

double mob_set_value(const mob_set *s, const mob_param_info *pi)
{
	const char *n = pi->name;

	if (!strcmp(n, "R")) return s->p.R;
	if (!strcmp(n, "z0")) return s->p.z0;
	if (!strcmp(n, "eta")) return s->p.eta;
	if (!strcmp(n, "rho")) return s->p.rho;
	if (!strcmp(n, "T")) return s->p.T;
	if (!strcmp(n, "ks")) return s->p.ks;
	if (!strcmp(n, "ka")) return s->p.ka;
	if (!strcmp(n, "C"))
		return isnan(s->C) ? s->p.ka / s->p.ks : s->C;
	if (!strcmp(n, "kb")) return s->p.kb;
	return s->p.K;
}

static void fmt(char *buf, size_t n, double v, mob_dim dim)
{
	mob_units_format(buf, n, v, dim, 6, 0, 0);
}

int mob_set_check(const mob_set *s, mob_error *e, const char **which)
{
	char a[MOB_UNITS_FMT_MAX], b[MOB_UNITS_FMT_MAX];
	mob_param_id bad;
	const mob_params *p = &s->p;

	static const char *names[] = { "R", "z0", "eta", "rho", "T",
				       "ks", "ka", "kb", "K" };

	*which = "C";
	if (!isnan(s->C) && !(s->C >= 0))
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "C = %g must be >= 0 (or inf)", s->C);
	if (!mob_params_check(p, &bad))
		return 0;
	*which = names[bad];
	switch (bad) {
	case MOB_P_Z0:
		fmt(a, sizeof a, p->z0, MOB_DIM_LENGTH);
		fmt(b, sizeof b, p->R, MOB_DIM_LENGTH);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "z0 = %s must exceed R = %s (the particle would touch the membrane)",
				     a, b);
	case MOB_P_R:
		fmt(a, sizeof a, p->R, MOB_DIM_LENGTH);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "R = %s must be positive and finite", a);
	case MOB_P_ETA:
		fmt(a, sizeof a, p->eta, MOB_DIM_VISCOSITY);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "eta = %s must be positive and finite", a);
	case MOB_P_RHO:
		fmt(a, sizeof a, p->rho, MOB_DIM_DENSITY);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "rho = %s must be >= 0 and finite", a);
	case MOB_P_T:
		fmt(a, sizeof a, p->T, MOB_DIM_TEMPERATURE);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "T = %s must be positive and finite", a);
	case MOB_P_KS: case MOB_P_KA: case MOB_P_KB: {
		const char *name = bad == MOB_P_KS ? "ks" : bad == MOB_P_KA ? "ka" : "kb";
		double v = bad == MOB_P_KS ? p->ks : bad == MOB_P_KA ? p->ka : p->kb;

		fmt(a, sizeof a, v, bad == MOB_P_KB ? MOB_DIM_ENERGY : MOB_DIM_TENSION);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "%s = %s must be >= 0 (0 and inf are allowed)",
				     name, a);
	}
	default:
		fmt(a, sizeof a, p->K, MOB_DIM_TENSION);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "K = %s must be >= 0 and finite", a);
	}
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
