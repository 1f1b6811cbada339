/* units_of.h - the unit of each column of the quantity tables, by column
 * name, in plain ASCII ("m^2", "Pa.s", "1" for dimensionless).  A stand-in
 * until the quantity table of series.c carries a unit per column. */
#ifndef MOB_UNITS_OF_H
#define MOB_UNITS_OF_H

/* The unit of a known column, or NULL.  "err" has no unit of its own: it
 * bounds the table's main value column (see mob_series_column_units). */
const char *mob_series_column_unit(const char *column_name);

/* Fills units[0..ncol) for a table's columns: err takes the unit of the
 * main value column it bounds (total.re, msd, vacf, psd, td or alpha,
 * whichever the table has); an unknown column gets "?". */
void mob_series_column_units(const char **names, int ncol,
			     const char **units);

#endif
