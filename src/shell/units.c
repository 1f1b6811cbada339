/* units.c - SI units and prefixes for values typed in the shell, and
 * engineering-notation output.
 *
 * Two tables drive everything: units (name, dimension, power of ten,
 * whether an SI prefix may precede it, special scale) and prefixes.  Adding
 * a unit is one line in units[].  A decimal unit is applied by adding its
 * power of ten to the number's exponent before one strtod, so `1.5nm` is
 * the double nearest to 1.5e-9 (no second rounding) and formatted text
 * with 17 digits reads back exactly.
 */
#include "units.h"

#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <gsl/gsl_errno.h>

#include "params.h"

/* ---- tables ---------------------------------------------------------- */

struct dim_info {
	const char *name;   /* "length" */
	const char *phrase; /* "a length": for messages */
	int pmin, pmax;     /* prefixes used on output; pmin > pmax: none */
};

static const struct dim_info dims[MOB_DIM_COUNT_] = {
	[MOB_DIM_NONE] = { "dimensionless", "a dimensionless number", 1, 0 },
	[MOB_DIM_LENGTH] = { "length", "a length", -15, 3 },
	[MOB_DIM_VISCOSITY] = { "viscosity", "a viscosity", -6, 3 },
	[MOB_DIM_DENSITY] = { "density", "a density", 1, 0 },
	[MOB_DIM_TEMPERATURE] = { "temperature", "a temperature", 1, 0 },
	[MOB_DIM_TENSION] = { "tension", "a tension", -12, 3 },
	[MOB_DIM_ENERGY] = { "energy", "an energy", 1, 0 },
	[MOB_DIM_FREQUENCY] = { "frequency", "a frequency", -3, 12 },
	[MOB_DIM_ANGFREQ] = { "angular frequency", "an angular frequency", 1, 0 },
	[MOB_DIM_TIME] = { "time", "a time", -18, 0 },
	[MOB_DIM_SURFACE_VISCOSITY] = { "surface viscosity",
					"a surface viscosity", -12, 0 },
};

enum unit_flag {
	U_PREFIX = 1, /* takes an SI prefix: mPa.s, uN/m */
	U_KT = 2,     /* times kB T of the spec */
	U_R = 4,      /* times the spec's particle radius */
};

/* A unit name must not start with e or E: `1e5` is an exponent. */
struct unit {
	const char *name;
	mob_dim dim;
	int exp10; /* value = number * 10^exp10 (* kB T or R) */
	unsigned flags;
};

static const struct unit units[] = {
	{ "m", MOB_DIM_LENGTH, 0, U_PREFIX },
	{ "R", MOB_DIM_LENGTH, 0, U_R },
	{ "Pa.s", MOB_DIM_VISCOSITY, 0, U_PREFIX },
	{ "cP", MOB_DIM_VISCOSITY, -3, 0 },
	{ "kg/m^3", MOB_DIM_DENSITY, 0, 0 },
	{ "g/cm^3", MOB_DIM_DENSITY, 3, 0 },
	{ "K", MOB_DIM_TEMPERATURE, 0, 0 },
	{ "N/m", MOB_DIM_TENSION, 0, U_PREFIX },
	{ "J/m^2", MOB_DIM_TENSION, 0, U_PREFIX },
	{ "pN/nm", MOB_DIM_TENSION, -3, 0 },
	{ "pN/um", MOB_DIM_TENSION, -6, 0 },
	{ "J", MOB_DIM_ENERGY, 0, U_PREFIX },
	{ "N.m", MOB_DIM_ENERGY, 0, U_PREFIX },
	{ "Nm", MOB_DIM_ENERGY, 0, U_PREFIX },
	{ "pN.nm", MOB_DIM_ENERGY, -21, 0 },
	{ "kT", MOB_DIM_ENERGY, 0, U_KT },
	{ "Hz", MOB_DIM_FREQUENCY, 0, U_PREFIX },
	{ "rad/s", MOB_DIM_ANGFREQ, 0, U_PREFIX },
	{ "s", MOB_DIM_TIME, 0, U_PREFIX },
	{ "Pa.s.m", MOB_DIM_SURFACE_VISCOSITY, 0, U_PREFIX },
	{ "N.s/m", MOB_DIM_SURFACE_VISCOSITY, 0, U_PREFIX },
};

struct prefix {
	char c; /* micro is 'u'; µ and μ are mapped to it before lookup */
	int exp10;
};

static const struct prefix prefixes[] = {
	{ 'z', -21 }, { 'a', -18 }, { 'f', -15 }, { 'p', -12 }, { 'n', -9 }, { 'u', -6 },
	{ 'm', -3 }, { 'k', 3 }, { 'M', 6 }, { 'G', 9 }, { 'T', 12 },
};

#define N_UNITS (sizeof units / sizeof units[0])
#define N_PREFIXES (sizeof prefixes / sizeof prefixes[0])
#define UNIT_NAME_MAX 32   /* longer unit text is unknown */
#define MANTISSA_MAX 400   /* longer numbers are refused */
#define EXP_CLAMP 100000L  /* beyond this every double over/underflows */

static int valid_dim(mob_dim d)
{
	return (int)d >= 0 && d < MOB_DIM_COUNT_;
}

const char *mob_units_unit_text(mob_dim dim)
{
	return mob_dim_si_unit(dim);
}

const char *mob_units_dim_name(mob_dim dim)
{
	return valid_dim(dim) ? dims[dim].name : "unknown";
}

/* ---- errors ---------------------------------------------------------- */

static void set_error(mob_units_error *err, mob_units_errcode code,
		      size_t off, size_t len, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));

static void set_error(mob_units_error *err, mob_units_errcode code,
		      size_t off, size_t len, const char *fmt, ...)
{
	va_list ap;

	if (!err)
		return;
	err->code = code;
	err->off = off;
	err->len = len;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
}

static const char *key_name(const mob_units_spec *spec)
{
	return spec->key ? spec->key : "the value";
}

/* "ks needs a tension (N/m)" */
static void needs_phrase(const mob_units_spec *spec, char *out, size_t n)
{
	const struct dim_info *d = &dims[spec->dim];

	if (spec->dim == MOB_DIM_NONE)
		snprintf(out, n, "%s needs %s", key_name(spec), d->phrase);
	else
		snprintf(out, n, "%s needs %s (%s)", key_name(spec), d->phrase,
			 mob_dim_si_unit(spec->dim));
}

/* ---- numbers --------------------------------------------------------- */

/* The extent and pieces of the number at the start of a value. */
struct num_scan {
	size_t end;      /* first byte after the number */
	size_t mant_end; /* end of sign, digits and point */
	long exp10;      /* the written exponent, clamped */
	int nonzero;     /* a nonzero digit in the mantissa */
	int is_inf;
	int negative;
};

static int is_digit(char c)
{
	return c >= '0' && c <= '9';
}

static int is_numchar(char c)
{
	return is_digit(c) || c == '.' || c == 'e' || c == 'E' || c == '+' ||
	       c == '-';
}

static int starts_with_ci(const char *s, size_t n, const char *word)
{
	size_t w = strlen(word);

	return n >= w && strncasecmp(s, word, w) == 0;
}

static size_t scan_digits(const char *s, size_t n, size_t i, int *nonzero)
{
	while (i < n && is_digit(s[i])) {
		if (s[i] != '0')
			*nonzero = 1;
		i++;
	}
	return i;
}

/* Decimal exponent digits from s[i], clamped to +-EXP_CLAMP. */
static size_t scan_exponent(const char *s, size_t n, size_t i, long *e)
{
	int neg = 0;
	long v = 0;

	if (i < n && (s[i] == '+' || s[i] == '-'))
		neg = s[i++] == '-';
	for (; i < n && is_digit(s[i]); i++)
		if (v < EXP_CLAMP)
			v = v * 10 + (s[i] - '0');
	*e = neg ? -v : v;
	return i;
}

/* Length of the malformed run that starts the value, for the caret. */
static size_t bad_run(const char *s, size_t n)
{
	size_t i = 0;

	while (i < n && is_numchar(s[i]))
		i++;
	return i ? i : n;
}

static int bad_number(const char *s, size_t n, mob_units_error *err)
{
	size_t run = bad_run(s, n);

	set_error(err, MOB_UNITS_BADNUM, 0, run, "malformed number '%.*s'",
		  (int)run, s);
	return GSL_EINVAL;
}

/* Scan [+-](inf|infinity|digits[.digits][(e|E)[+-]digits]). */
static int scan_number(const char *s, size_t n, struct num_scan *ns,
		       mob_units_error *err)
{
	size_t i = 0, d0, ndigits;

	memset(ns, 0, sizeof *ns);
	if (i < n && (s[i] == '+' || s[i] == '-'))
		ns->negative = s[i++] == '-';
	if (starts_with_ci(s + i, n - i, "nan")) {
		set_error(err, MOB_UNITS_NAN, 0, i + 3, "'%.*s' is not a number",
			  (int)(i + 3), s);
		return GSL_EDOM;
	}
	if (starts_with_ci(s + i, n - i, "inf")) {
		ns->is_inf = 1;
		i += starts_with_ci(s + i, n - i, "infinity") ? 8 : 3;
		ns->end = ns->mant_end = i;
		return GSL_SUCCESS;
	}
	d0 = i;
	i = scan_digits(s, n, i, &ns->nonzero);
	ndigits = i - d0;
	if (i < n && s[i] == '.') {
		d0 = i + 1;
		i = scan_digits(s, n, d0, &ns->nonzero);
		ndigits += i - d0;
	}
	if (ndigits == 0) {
		if (i < n && !is_numchar(s[i])) {
			set_error(err, MOB_UNITS_BADNUM, 0, n,
				  "expected a number before unit '%.*s'",
				  (int)(n - i), s + i);
			return GSL_EINVAL;
		}
		return bad_number(s, n, err);
	}
	ns->mant_end = i;
	if (i < n && (s[i] == 'e' || s[i] == 'E')) {
		size_t j = i + 1;

		if (j < n && (s[j] == '+' || s[j] == '-'))
			j++;
		if (j >= n || !is_digit(s[j]))
			return bad_number(s, n, err);
		i = scan_exponent(s, n, i + 1, &ns->exp10);
	}
	if (i < n && (is_digit(s[i]) || s[i] == '.' || s[i] == '+' ||
		      s[i] == '-'))
		return bad_number(s, n, err);
	ns->end = i;
	return GSL_SUCCESS;
}

/* strtod in the C locale, whatever LC_NUMERIC the process runs under. */
static int strtod_c(const char *s, double *v)
{
	locale_t c = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	locale_t old;

	if (c == (locale_t)0)
		return GSL_ENOMEM;
	old = uselocale(c);
	*v = strtod(s, NULL);
	uselocale(old);
	freelocale(c);
	return GSL_SUCCESS;
}

/* The number times 10^extra, rounded once. */
static int decimal_value(const char *s, const struct num_scan *ns,
			 long extra, double *v)
{
	char buf[MANTISSA_MAX + 32];
	long e = ns->exp10 + extra;

	if (ns->mant_end > MANTISSA_MAX)
		return GSL_EINVAL;
	snprintf(buf, sizeof buf, "%.*se%ld", (int)ns->mant_end, s, e);
	return strtod_c(buf, v);
}

/* ---- units ----------------------------------------------------------- */

/* Copy a unit's text with the micro signs µ (U+00B5) and μ (U+03BC)
 * mapped to 'u'.  0 if it does not fit. */
static size_t normalize_unit(const char *u, size_t n, char *out)
{
	size_t i = 0, k = 0;

	while (i < n) {
		if (k + 1 >= UNIT_NAME_MAX || u[i] == '\0')
			return 0;
		if (i + 1 < n && ((u[i] == '\xc2' && u[i + 1] == '\xb5') ||
				  (u[i] == '\xce' && u[i + 1] == '\xbc'))) {
			out[k++] = 'u';
			i += 2;
		} else {
			out[k++] = u[i++];
		}
	}
	out[k] = '\0';
	return k;
}

static const struct unit *unit_named(const char *name, unsigned need)
{
	size_t i;

	for (i = 0; i < N_UNITS; i++)
		if (strcmp(units[i].name, name) == 0 &&
		    (units[i].flags & need) == need)
			return &units[i];
	return NULL;
}

/* A unit as written, possibly with one prefix; *pexp gets the prefix. */
static const struct unit *find_unit(const char *u, size_t n, int *pexp)
{
	char name[UNIT_NAME_MAX];
	const struct unit *unit;
	size_t i;

	*pexp = 0;
	if (normalize_unit(u, n, name) == 0)
		return NULL;
	unit = unit_named(name, 0);
	if (unit)
		return unit;
	for (i = 0; i < N_PREFIXES; i++) {
		if (name[0] != prefixes[i].c)
			continue;
		unit = unit_named(name + 1, U_PREFIX);
		if (unit) {
			*pexp = prefixes[i].exp10;
			return unit;
		}
	}
	return NULL;
}

static int usable_scale(double x)
{
	return isfinite(x) && x > 0;
}

/* Check the unit after the number; *u is NULL for a bare number. */
static int check_unit(const char *s, size_t n, size_t at,
		      const mob_units_spec *spec, const struct unit **u,
		      int *pexp, mob_units_error *err)
{
	char needs[96];

	*u = NULL;
	*pexp = 0;
	if (at == n)
		return GSL_SUCCESS;
	*u = find_unit(s + at, n - at, pexp);
	if (!*u) {
		set_error(err, MOB_UNITS_UNKNOWN, at, n - at,
			  "unknown unit '%.*s'", (int)(n - at), s + at);
		return GSL_EINVAL;
	}
	if ((*u)->dim != spec->dim) {
		needs_phrase(spec, needs, sizeof needs);
		set_error(err, MOB_UNITS_WRONGDIM, at, n - at,
			  "unit '%.*s' is %s; %s", (int)(n - at), s + at,
			  dims[(*u)->dim].phrase, needs);
		return GSL_EDOM;
	}
	if (((*u)->flags & U_KT) && !usable_scale(spec->T)) {
		set_error(err, MOB_UNITS_NEEDS_T, at, n - at,
			  "'%.*s' needs a temperature T > 0", (int)(n - at),
			  s + at);
		return GSL_EDOM;
	}
	if (((*u)->flags & U_R) && !usable_scale(spec->R)) {
		set_error(err, MOB_UNITS_NEEDS_R, at, n - at,
			  "'%.*s' needs a particle radius R > 0", (int)(n - at),
			  s + at);
		return GSL_EDOM;
	}
	return GSL_SUCCESS;
}

static double unit_scale(const struct unit *u, const mob_units_spec *spec)
{
	if (!u)
		return 1;
	if (u->flags & U_KT)
		return MOB_KB * spec->T;
	if (u->flags & U_R)
		return spec->R;
	return 1;
}

static int find_space(const char *s, size_t n, size_t *at)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' ||
		    s[i] == '\r' || s[i] == '\v' || s[i] == '\f') {
			*at = i;
			return 1;
		}
	return 0;
}

/* The value of a scanned number with its unit, with range errors. */
static int number_value(const char *s, const struct num_scan *ns,
			const struct unit *u, int pexp,
			const mob_units_spec *spec, double *v,
			mob_units_error *err)
{
	int status;

	if (ns->is_inf) {
		*v = ns->negative ? -INFINITY : INFINITY;
		return GSL_SUCCESS;
	}
	if (ns->mant_end > MANTISSA_MAX) {
		set_error(err, MOB_UNITS_BADNUM, 0, ns->end,
			  "number too long (%zu characters)", ns->end);
		return GSL_EINVAL;
	}
	status = decimal_value(s, ns, (u ? u->exp10 : 0) + pexp, v);
	if (status) {
		set_error(err, MOB_UNITS_NOMEM, 0, ns->end,
			  "cannot get the C locale to read a number");
		return status;
	}
	*v *= unit_scale(u, spec);
	if (isinf(*v) && !spec->allow_inf) {
		set_error(err, MOB_UNITS_INF, 0, ns->end,
			  "'%.*s' overflows a double", (int)ns->end, s);
		return GSL_EOVRFLW;
	}
	if (*v == 0 && ns->nonzero) {
		set_error(err, MOB_UNITS_UNDERFLOW, 0, ns->end,
			  "'%.*s' underflows to 0", (int)ns->end, s);
		return GSL_EUNDRFLW;
	}
	if (*v == 0)
		*v = 0; /* no -0 */
	return GSL_SUCCESS;
}

int mob_units_parse(const char *text, size_t len, const mob_units_spec *spec,
		    double *val, mob_units_error *err)
{
	struct num_scan ns;
	const struct unit *u;
	size_t sp;
	int pexp, status;
	double v;

	if (!valid_dim(spec->dim)) {
		set_error(err, MOB_UNITS_WRONGDIM, 0, len, "bad dimension");
		return GSL_EINVAL;
	}
	if (len == 0) {
		char needs[96];

		needs_phrase(spec, needs, sizeof needs);
		set_error(err, MOB_UNITS_EMPTY, 0, 0, "empty value; %s", needs);
		return GSL_EINVAL;
	}
	if (find_space(text, len, &sp)) {
		set_error(err, MOB_UNITS_SPACE, sp, 1,
			  "space inside the value '%.*s'; write it without spaces",
			  (int)len, text);
		return GSL_EINVAL;
	}
	status = scan_number(text, len, &ns, err);
	if (status)
		return status;
	status = check_unit(text, len, ns.end, spec, &u, &pexp, err);
	if (status)
		return status;
	if (ns.is_inf && !spec->allow_inf) {
		set_error(err, MOB_UNITS_INF, 0, ns.end,
			  "%s cannot be infinite", key_name(spec));
		return GSL_EDOM;
	}
	status = number_value(text, &ns, u, pexp, spec, &v, err);
	if (status)
		return status;
	*val = v;
	if (err)
		set_error(err, MOB_UNITS_OK, 0, 0, "%s", "");
	return GSL_SUCCESS;
}

int mob_units_parse_count(const char *text, size_t len, const char *key,
			  long max, long *n, mob_units_error *err)
{
	mob_units_spec spec = { MOB_DIM_NONE, key, 0, 0, 0 };
	const char *k = key ? key : "the count";
	double v;
	int status = mob_units_parse(text, len, &spec, &v, err);

	if (status)
		return status;
	if (v != floor(v)) {
		set_error(err, MOB_UNITS_RANGE, 0, len,
			  "%s = %.*s is not a whole number", k, (int)len, text);
		return GSL_EDOM;
	}
	if (v < 1) {
		set_error(err, MOB_UNITS_RANGE, 0, len,
			  "%s = %.*s must be at least 1", k, (int)len, text);
		return GSL_EDOM;
	}
	if (v > (double)max) {
		set_error(err, MOB_UNITS_RANGE, 0, len,
			  "%s = %.*s exceeds the limit %ld", k, (int)len, text,
			  max);
		return GSL_EDOM;
	}
	*n = (long)v;
	return GSL_SUCCESS;
}

/* ---- formatting ------------------------------------------------------ */

/* A bounded string builder that remembers truncation. */
struct sbuf {
	char *buf;
	size_t size, n;
	int truncated;
};

static void put(struct sbuf *b, const char *s, size_t len)
{
	size_t room = b->size ? b->size - 1 - b->n : 0;

	if (len > room) {
		b->truncated = 1;
		len = room;
	}
	if (b->size == 0)
		return;
	memcpy(b->buf + b->n, s, len);
	b->n += len;
	b->buf[b->n] = '\0';
}

static void puts_(struct sbuf *b, const char *s)
{
	put(b, s, strlen(s));
}

static void put_char(struct sbuf *b, char c, int count)
{
	while (count-- > 0)
		put(b, &c, 1);
}

/* a > 0 finite as digits d[0..nd) (no trailing zeros) times 10^(e - nd + 1):
 * the value is d0.d1d2... x 10^e, correctly rounded to the given digits. */
struct decimal {
	char d[24];
	int nd;
	int e;
};

static void to_decimal(double a, int digits, struct decimal *dec)
{
	char tmp[48];
	const char *p;

	/* %e is correctly rounded in glibc; only its decimal point depends
	 * on the locale, and it is skipped as a non-digit. */
	snprintf(tmp, sizeof tmp, "%.*e", digits - 1, a);
	dec->nd = 0;
	for (p = tmp; *p && *p != 'e'; p++)
		if (is_digit(*p))
			dec->d[dec->nd++] = *p;
	dec->e = *p == 'e' ? atoi(p + 1) : 0;
	while (dec->nd > 1 && dec->d[dec->nd - 1] == '0')
		dec->nd--;
}

/* The decimal written as d.ddd x 10^k without an exponent. */
static void put_fixed(struct sbuf *b, const struct decimal *dec, int k)
{
	if (k < 0) {
		puts_(b, "0.");
		put_char(b, '0', -k - 1);
		put(b, dec->d, dec->nd);
		return;
	}
	if (dec->nd <= k + 1) {
		put(b, dec->d, dec->nd);
		put_char(b, '0', k + 1 - dec->nd);
		return;
	}
	put(b, dec->d, k + 1);
	put_char(b, '.', 1);
	put(b, dec->d + k + 1, dec->nd - k - 1);
}

static void put_scientific(struct sbuf *b, const struct decimal *dec)
{
	char e[16];

	put_fixed(b, dec, 0);
	if (dec->e != 0) {
		snprintf(e, sizeof e, "e%d", dec->e);
		puts_(b, e);
	}
}

/* %g-like: fixed for moderate exponents, else scientific. */
static void put_general(struct sbuf *b, const struct decimal *dec, int digits)
{
	if (dec->e >= -4 && (dec->e < 6 || dec->e < digits))
		put_fixed(b, dec, dec->e);
	else
		put_scientific(b, dec);
}

static int floor3(int e)
{
	return e >= 0 ? e / 3 * 3 : -((-e + 2) / 3) * 3;
}

static char prefix_char(int exp10)
{
	size_t i;

	for (i = 0; i < N_PREFIXES; i++)
		if (prefixes[i].exp10 == exp10)
			return prefixes[i].c;
	return '\0';
}

static void put_unit(struct sbuf *b, const char *unit, char prefix,
		     unsigned flags)
{
	if (!unit[0])
		return;
	if (!(flags & MOB_UNITS_COMPACT))
		put_char(b, ' ', 1);
	if (prefix)
		put_char(b, prefix, 1);
	puts_(b, unit);
}

/* |val| > 0 finite with its unit, in engineering notation if the
 * dimension takes prefixes and a prefix fits. */
static void put_magnitude(struct sbuf *b, double a, mob_dim dim, int digits,
			  unsigned flags)
{
	const struct dim_info *d = &dims[dim];
	struct decimal dec;
	int p;

	to_decimal(a, digits, &dec);
	p = floor3(dec.e);
	if (d->pmin <= d->pmax && p >= d->pmin && p <= d->pmax) {
		put_fixed(b, &dec, dec.e - p);
		put_unit(b, mob_dim_si_unit(dim), p ? prefix_char(p) : '\0', flags);
	} else if (d->pmin <= d->pmax) {
		put_scientific(b, &dec);
		put_unit(b, mob_dim_si_unit(dim), '\0', flags);
	} else {
		put_general(b, &dec, digits);
		put_unit(b, mob_dim_si_unit(dim), '\0', flags);
	}
}

/* " (48.3 kT)" */
static void put_kt(struct sbuf *b, double val, int digits, double T)
{
	double x = val / (MOB_KB * T);
	struct decimal dec;

	puts_(b, " (");
	if (x < 0)
		put_char(b, '-', 1);
	if (x == 0) {
		put_char(b, '0', 1);
	} else if (isinf(x)) { /* kB T underflowed to a subnormal */
		puts_(b, "inf");
	} else {
		to_decimal(fabs(x), digits, &dec);
		put_general(b, &dec, digits);
	}
	puts_(b, " kT)");
}

int mob_units_format(char *buf, size_t size, double val, mob_dim dim,
		     int digits, unsigned flags, double T)
{
	struct sbuf b = { buf, size, 0, 0 };

	if (size > 0)
		buf[0] = '\0';
	if (!valid_dim(dim) || digits < 1 || digits > 17)
		return GSL_EINVAL;
	if (isnan(val)) {
		puts_(&b, "nan");
		return b.truncated ? GSL_EINVAL : GSL_SUCCESS;
	}
	if (val < 0)
		put_char(&b, '-', 1);
	if (isinf(val)) {
		puts_(&b, "inf");
		if (!(flags & MOB_UNITS_COMPACT))
			put_unit(&b, mob_dim_si_unit(dim), '\0', flags);
	} else if (val == 0) {
		put_char(&b, '0', 1);
		put_unit(&b, mob_dim_si_unit(dim), '\0', flags);
	} else {
		put_magnitude(&b, fabs(val), dim, digits, flags);
	}
	if ((flags & MOB_UNITS_KT) && !(flags & MOB_UNITS_COMPACT) &&
	    dim == MOB_DIM_ENERGY && isfinite(val) && usable_scale(T))
		put_kt(&b, val, digits, T);
	return b.truncated ? GSL_EINVAL : GSL_SUCCESS;
}
