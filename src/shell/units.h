/* units.h - physical units for the shell: the text after `key=` to an SI
 * double, and SI doubles back to text.
 *
 * A value is a number followed, without spaces, by an optional unit:
 * `100nm`, `1.2mPa.s`, `5uN/m`, `2e-19J`, `20kT`, `1.5R`, `inf`.  A bare
 * number is SI.  The unit must have the dimension the caller asks for;
 * `kT` uses the caller's temperature and `R` the caller's particle radius.
 * Numbers are read in the C locale whatever LC_NUMERIC says.
 *
 * Errors are data: the parse functions fill a mob_units_error with a
 * message (no trailing newline) and the byte offset and length of the
 * offending part of the text, so the shell can print a caret under it.
 * Nothing here prints or keeps state.
 */
#ifndef MOB_UNITS_H
#define MOB_UNITS_H

#include <stddef.h>

#include "dims.h" /* mob_dim */

/* What a parse failed on (the GSL status says the category). */
typedef enum mob_units_errcode {
	MOB_UNITS_OK = 0,
	MOB_UNITS_EMPTY,       /* no text at all */
	MOB_UNITS_BADNUM,      /* malformed number: `1..2`, `1e`, `nm` */
	MOB_UNITS_SPACE,       /* a space inside the value */
	MOB_UNITS_UNKNOWN,     /* unknown unit 'parsec' */
	MOB_UNITS_WRONGDIM,    /* unit of another dimension */
	MOB_UNITS_NEEDS_T,     /* kT without a usable temperature */
	MOB_UNITS_NEEDS_R,     /* R-relative length without a usable radius */
	MOB_UNITS_INF,         /* inf (or overflow to inf) where not allowed */
	MOB_UNITS_NAN,         /* `nan` text */
	MOB_UNITS_UNDERFLOW,   /* nonzero number that underflows to 0 */
	MOB_UNITS_RANGE,       /* count not whole, below 1 or above the limit */
	MOB_UNITS_NOMEM        /* could not get the C locale */
} mob_units_errcode;

#define MOB_UNITS_MSG_MAX 160

typedef struct mob_units_error {
	mob_units_errcode code;
	size_t off;  /* byte offset of the offending part in the text */
	size_t len;  /* its length in bytes (0 only for an empty value) */
	char msg[MOB_UNITS_MSG_MAX];
} mob_units_error;

/* What the caller expects of one value. */
typedef struct mob_units_spec {
	mob_dim dim;
	const char *key; /* parameter name for messages ("ks"); NULL: "the value" */
	int allow_inf;   /* accept `inf` (and overflow to inf) */
	double T;        /* K, for kT; not > 0 and finite: kT is refused */
	double R;        /* m, for `2R`; not > 0 and finite: R is refused */
} mob_units_spec;

/* Parse text[0..len) (need not be NUL-terminated) into *val, in SI.
 * GSL_SUCCESS; GSL_EINVAL for syntax (empty, malformed number, space,
 * unknown unit); GSL_EDOM for a wrong dimension, inf or nan not allowed,
 * missing T or R; GSL_EOVRFLW / GSL_EUNDRFLW for a number out of range;
 * GSL_ENOMEM if the C locale is unavailable.  On failure *val is untouched
 * and *err (if not NULL) says what and where. */
int mob_units_parse(const char *text, size_t len, const mob_units_spec *spec,
		    double *val, mob_units_error *err);

/* Parse a plain count (`1000`, `1e6`) into 1 <= *n <= max (max <= 2^53).
 * key names it in messages.  GSL_EDOM when not whole or out of range
 * (code MOB_UNITS_RANGE), otherwise as mob_units_parse. */
int mob_units_parse_count(const char *text, size_t len, const char *key,
			  long max, long *n, mob_units_error *err);

/* Formatting flags. */
#define MOB_UNITS_COMPACT 1u /* `153nm`: no space, parses back (for save) */
#define MOB_UNITS_KT      2u /* energies: append ` (48.3 kT)` using T;
			       ignored with COMPACT */

/* Enough for any output of mob_units_format. */
#define MOB_UNITS_FMT_MAX 96

/* Format val with the given significant digits (1..17) in engineering
 * notation with the unit of dim: `153 nm`, `1.2 mPa.s`, `5 uN/m`,
 * `2e-19 J`, `300 K`, `37.1 us`, `0 N/m`, `inf N/m`, `nan`.  Never prints
 * -0.  With MOB_UNITS_COMPACT and 17 digits the text parses back to val
 * exactly (inf is written bare).  T is used only with MOB_UNITS_KT.
 * GSL_SUCCESS; GSL_EINVAL for digits out of range or a buffer too small
 * (the buffer then holds a truncated, terminated string if size > 0). */
int mob_units_format(char *buf, size_t size, double val, mob_dim dim,
		     int digits, unsigned flags, double T);

/* SI unit text for table headers and show: "m", "Pa.s", ... ("" for
 * dimensionless); and the dimension's name: "length", "viscosity", ... */
const char *mob_units_unit_text(mob_dim dim);
const char *mob_units_dim_name(mob_dim dim);

#endif
