/* units_of.c - units of the quantity tables' columns (see units_of.h). */
#include <stddef.h>
#include <string.h>
#include "units_of.h"

typedef struct column_unit {
	const char *name;
	const char *unit;
	int bounded;      /* the main value: what the table's err bounds */
} column_unit;

static const column_unit column_units[] = {
	/* range variables */
	{ "f", "Hz", 0 }, { "omega", "rad/s", 0 }, { "t", "s", 0 },
	/* mobility: corrections divided by mu0 */
	{ "beta", "1", 0 }, { "betab", "1", 0 }, { "betat", "1", 0 },
	{ "sigma", "1", 0 },
	{ "shear.re", "1", 0 }, { "shear.im", "1", 0 },
	{ "bending.re", "1", 0 }, { "bending.im", "1", 0 },
	{ "total.re", "1", 1 }, { "total.im", "1", 0 },
	{ "bulk.re", "1", 0 }, { "bulk.im", "1", 0 },
	/* msd */
	{ "msd", "m^2", 1 }, { "delta", "1", 0 }, { "alpha", "1", 1 },
	{ "msd_bulk", "m^2", 0 }, { "msd_wall", "m^2", 0 },
	/* vacf: phi(t) and the paper's scaled forms */
	{ "vacf", "m^2/s^2", 1 }, { "scaled", "1", 0 },
	{ "shear.scaled", "1", 0 }, { "bending.scaled", "1", 0 },
	/* psd: two-sided S(omega), per unit of omega/(2 pi) */
	{ "psd", "m^2.s", 1 }, { "psd_bulk", "m^2.s", 0 },
	{ "psd_wall", "m^2.s", 0 },
	/* td */
	{ "td", "s", 1 }, { "td_bulk", "s", 0 }, { "ratio", "1", 0 },
	/* verify: observed and estimated relative errors */
	{ "obs", "1", 0 }, { "est", "1", 0 },
	/* scan parameters */
	{ "R", "m", 0 }, { "z0", "m", 0 }, { "eta", "Pa.s", 0 },
	{ "rho", "kg/m^3", 0 }, { "T", "K", 0 }, { "ks", "N/m", 0 },
	{ "ka", "N/m", 0 }, { "C", "1", 0 }, { "kb", "J", 0 },
	{ "K", "N/m", 0 },
};
#define NUNITS (sizeof column_units / sizeof column_units[0])

static const column_unit *find(const char *name)
{
	for (size_t i = 0; i < NUNITS; i++)
		if (!strcmp(column_units[i].name, name))
			return &column_units[i];
	return NULL;
}

const char *mob_series_column_unit(const char *column_name)
{
	const column_unit *c = find(column_name);

	/* verify's obs.X and est.X are relative errors of X */
	if (!c && (!strncmp(column_name, "obs.", 4) ||
		   !strncmp(column_name, "est.", 4)))
		return "1";
	return c ? c->unit : NULL;
}

void mob_series_column_units(const char **names, int ncol,
			     const char **units)
{
	const char *bounded = "?";

	for (int i = 0; i < ncol; i++) {
		const column_unit *c = find(names[i]);

		if (c && c->bounded) {
			bounded = c->unit;
			break;
		}
	}
	for (int i = 0; i < ncol; i++) {
		const char *u = mob_series_column_unit(names[i]);

		units[i] = !strcmp(names[i], "err") ? bounded : u ? u : "?";
	}
}
