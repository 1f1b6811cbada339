/* test_units.c - units for the shell: every unit and prefix, errors with
 * their message and caret position, kT and R, inf, overflow, garbage,
 * format -> parse round trips, counts, and a comma LC_NUMERIC.
 *
 * Reference values are the same quantity written as a plain SI decimal
 * ("100nm" against "100e-9") read by strtod in the C locale: an independent
 * route that must agree exactly, since a decimal unit is a power of ten.
 * kT and R scales are checked against Arb's exact product.
 */
#include <check.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arb.h>
#include <gsl/gsl_errno.h>

#include "params.h"
#include "tol.h"
#include "units.h"
#include "check_run.h"

/* ---- helpers --------------------------------------------------------- */

static mob_units_spec spec_of(mob_dim dim, const char *key)
{
	mob_units_spec s = { dim, key, 0, 300, 100e-9 };

	return s;
}

static int parse_s(const char *text, const mob_units_spec *s, double *v,
		   mob_units_error *e)
{
	return mob_units_parse(text, strlen(text), s, v, e);
}

/* SI decimal text read in the C locale (the independent route). */
static double si(const char *decimal)
{
	char *end;
	double v = strtod(decimal, &end);

	ck_assert_msg(*end == '\0', "bad reference text %s", decimal);
	return v;
}

static void assert_parses(const char *text, mob_dim dim, double want)
{
	mob_units_spec s = spec_of(dim, "x");
	mob_units_error e;
	double v = NAN;
	int st = parse_s(text, &s, &v, &e);

	ck_assert_msg(st == GSL_SUCCESS, "'%s' failed: %s", text, e.msg);
	ck_assert_msg(v == want, "'%s' gave %.17g, want %.17g", text, v, want);
}

/* Parse must fail with the given status, code, caret and message start. */
static void assert_fails(const char *text, const mob_units_spec *s,
			 int status, mob_units_errcode code, size_t off,
			 size_t len, const char *msg)
{
	mob_units_error e;
	double v = 12345;
	int st = parse_s(text, s, &v, &e);

	ck_assert_msg(st == status, "'%s': status %d, want %d (%s)", text, st,
		      status, e.msg);
	ck_assert_msg(e.code == code, "'%s': code %d, want %d (%s)", text,
		      e.code, code, e.msg);
	ck_assert_msg(e.off == off && e.len == len,
		      "'%s': caret at %zu+%zu, want %zu+%zu (%s)", text, e.off,
		      e.len, off, len, e.msg);
	ck_assert_msg(strncmp(e.msg, msg, strlen(msg)) == 0,
		      "'%s': message '%s', want it to start '%s'", text, e.msg,
		      msg);
	ck_assert_msg(v == 12345, "'%s': value written on failure", text);
}

/* ---- every unit ------------------------------------------------------ */

struct case_ {
	const char *text;
	mob_dim dim;
	const char *si;
};

static const struct case_ unit_cases[] = {
	{ "153", MOB_DIM_LENGTH, "153" },
	{ "100nm", MOB_DIM_LENGTH, "100e-9" },
	{ "1.5um", MOB_DIM_LENGTH, "1.5e-6" },
	{ "1.5\xc2\xb5m", MOB_DIM_LENGTH, "1.5e-6" },  /* µ micro sign */
	{ "1.5\xce\xbcm", MOB_DIM_LENGTH, "1.5e-6" },  /* μ Greek mu */
	{ "2mm", MOB_DIM_LENGTH, "2e-3" },
	{ "3m", MOB_DIM_LENGTH, "3" },
	{ "1.2mPa.s", MOB_DIM_VISCOSITY, "1.2e-3" },
	{ "1.2Pa.s", MOB_DIM_VISCOSITY, "1.2" },
	{ "1.2cP", MOB_DIM_VISCOSITY, "1.2e-3" },
	{ "1000kg/m^3", MOB_DIM_DENSITY, "1000" },
	{ "1.05g/cm^3", MOB_DIM_DENSITY, "1.05e3" },
	{ "300K", MOB_DIM_TEMPERATURE, "300" },
	{ "0.24N/m", MOB_DIM_TENSION, "0.24" },
	{ "5uN/m", MOB_DIM_TENSION, "5e-6" },
	{ "5mN/m", MOB_DIM_TENSION, "5e-3" },
	{ "2mJ/m^2", MOB_DIM_TENSION, "2e-3" },
	{ "10pN/nm", MOB_DIM_TENSION, "10e-3" },
	{ "10pN/um", MOB_DIM_TENSION, "10e-6" },
	{ "2e-19J", MOB_DIM_ENERGY, "2e-19" },
	{ "200zJ", MOB_DIM_ENERGY, "2e-19" },
	{ "2e-19N.m", MOB_DIM_ENERGY, "2e-19" },
	{ "2e-19Nm", MOB_DIM_ENERGY, "2e-19" },
	{ "4.1pN.nm", MOB_DIM_ENERGY, "4.1e-21" },
	{ "1kHz", MOB_DIM_FREQUENCY, "1e3" },
	{ "1Hz", MOB_DIM_FREQUENCY, "1" },
	{ "2.5MHz", MOB_DIM_FREQUENCY, "2.5e6" },
	{ "6.28rad/s", MOB_DIM_ANGFREQ, "6.28" },
	{ "3krad/s", MOB_DIM_ANGFREQ, "3e3" },
	{ "10us", MOB_DIM_TIME, "10e-6" },
	{ "10\xc2\xb5s", MOB_DIM_TIME, "10e-6" },
	{ "2ms", MOB_DIM_TIME, "2e-3" },
	{ "7ns", MOB_DIM_TIME, "7e-9" },
	{ "4s", MOB_DIM_TIME, "4" },
	{ "0.5", MOB_DIM_NONE, "0.5" },
	{ "100", MOB_DIM_NONE, "100" },
	/* number syntax */
	{ "+1.5e+2nm", MOB_DIM_LENGTH, "1.5e-7" },
	{ "-2.5E-3ms", MOB_DIM_TIME, "-2.5e-6" },
	{ ".5um", MOB_DIM_LENGTH, "0.5e-6" },
	{ "5.um", MOB_DIM_LENGTH, "5e-6" },
	{ "1e-320", MOB_DIM_NONE, "1e-320" },  /* subnormal, not underflow */
	{ "0nm", MOB_DIM_LENGTH, "0" },
};

START_TEST(test_every_unit)
{
	size_t i;

	for (i = 0; i < sizeof unit_cases / sizeof unit_cases[0]; i++)
		assert_parses(unit_cases[i].text, unit_cases[i].dim,
			      si(unit_cases[i].si));
}
END_TEST

/* Prefix letters and the units that take them (the API has no list). */
static const struct { const char *p; int e; } prefix_cases[] = {
	{ "z", -21 }, { "a", -18 }, { "f", -15 }, { "p", -12 }, { "n", -9 }, { "u", -6 },
	{ "\xc2\xb5", -6 }, { "\xce\xbc", -6 }, { "m", -3 }, { "", 0 },
	{ "k", 3 }, { "M", 6 }, { "G", 9 }, { "T", 12 },
};
static const struct { const char *u; mob_dim d; } prefixable[] = {
	{ "m", MOB_DIM_LENGTH }, { "Pa.s", MOB_DIM_VISCOSITY },
	{ "N/m", MOB_DIM_TENSION }, { "J/m^2", MOB_DIM_TENSION },
	{ "J", MOB_DIM_ENERGY }, { "N.m", MOB_DIM_ENERGY },
	{ "Nm", MOB_DIM_ENERGY }, { "Hz", MOB_DIM_FREQUENCY },
	{ "rad/s", MOB_DIM_ANGFREQ }, { "s", MOB_DIM_TIME },
};

START_TEST(test_every_prefix)
{
	char text[64], ref[64];
	size_t i, j;

	for (i = 0; i < sizeof prefix_cases / sizeof prefix_cases[0]; i++)
		for (j = 0; j < sizeof prefixable / sizeof prefixable[0]; j++) {
			snprintf(text, sizeof text, "3.7%s%s", prefix_cases[i].p,
				 prefixable[j].u);
			snprintf(ref, sizeof ref, "3.7e%d", prefix_cases[i].e);
			assert_parses(text, prefixable[j].d, si(ref));
		}
}
END_TEST

/* Units that take no prefix refuse one. */
START_TEST(test_no_prefix)
{
	mob_units_spec t = spec_of(MOB_DIM_TEMPERATURE, "T");
	mob_units_spec d = spec_of(MOB_DIM_DENSITY, "rho");
	mob_units_spec e = spec_of(MOB_DIM_ENERGY, "kb");
	mob_units_spec l = spec_of(MOB_DIM_LENGTH, "z0");

	assert_fails("300mK", &t, GSL_EINVAL, MOB_UNITS_UNKNOWN, 3, 2,
		     "unknown unit 'mK'");
	assert_fails("1mkg/m^3", &d, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 7,
		     "unknown unit 'mkg/m^3'");
	assert_fails("2mkT", &e, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 3,
		     "unknown unit 'mkT'");
	assert_fails("2nR", &l, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 2,
		     "unknown unit 'nR'");
	/* case matters: Nm is an energy, nm a length, NM nothing */
	assert_fails("2NM", &e, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 2,
		     "unknown unit 'NM'");
}
END_TEST

/* ---- errors ---------------------------------------------------------- */

START_TEST(test_wrong_dimension)
{
	mob_units_spec ks = spec_of(MOB_DIM_TENSION, "ks");
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");
	mob_units_spec kb = spec_of(MOB_DIM_ENERGY, "kb");
	mob_units_spec n = spec_of(MOB_DIM_NONE, "C");
	mob_units_spec anon = spec_of(MOB_DIM_TIME, NULL);
	mob_units_spec w = spec_of(MOB_DIM_ANGFREQ, "omega");

	assert_fails("100nm", &ks, GSL_EDOM, MOB_UNITS_WRONGDIM, 3, 2,
		     "unit 'nm' is a length; ks needs a tension (N/m)");
	assert_fails("5uN/m", &z0, GSL_EDOM, MOB_UNITS_WRONGDIM, 1, 4,
		     "unit 'uN/m' is a tension; z0 needs a length (m)");
	assert_fails("2R", &kb, GSL_EDOM, MOB_UNITS_WRONGDIM, 1, 1,
		     "unit 'R' is a length; kb needs an energy (J)");
	assert_fails("20kT", &ks, GSL_EDOM, MOB_UNITS_WRONGDIM, 2, 2,
		     "unit 'kT' is an energy; ks needs a tension (N/m)");
	assert_fails("1kHz", &w, GSL_EDOM, MOB_UNITS_WRONGDIM, 1, 3,
		     "unit 'kHz' is a frequency; omega needs an angular "
		     "frequency (rad/s)");
	assert_fails("3s", &n, GSL_EDOM, MOB_UNITS_WRONGDIM, 1, 1,
		     "unit 's' is a time; C needs a dimensionless number");
	assert_fails("1.2mPa.s", &anon, GSL_EDOM, MOB_UNITS_WRONGDIM, 3, 5,
		     "unit 'mPa.s' is a viscosity; the value needs a time (s)");
}
END_TEST

START_TEST(test_unknown_unit)
{
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");

	assert_fails("12parsec", &z0, GSL_EINVAL, MOB_UNITS_UNKNOWN, 2, 6,
		     "unknown unit 'parsec'");
	assert_fails("1nmm", &z0, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 3,
		     "unknown unit 'nmm'");
	assert_fails("0x10", &z0, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 3,
		     "unknown unit 'x10'");
	assert_fails("1Pa s", &z0, GSL_EINVAL, MOB_UNITS_SPACE, 3, 1,
		     "space inside the value '1Pa s'");
	assert_fails("1 nm", &z0, GSL_EINVAL, MOB_UNITS_SPACE, 1, 1,
		     "space inside the value");
}
END_TEST

START_TEST(test_garbage)
{
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");

	assert_fails("1..2", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 4,
		     "malformed number '1..2'");
	assert_fails("nm", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 2,
		     "expected a number before unit 'nm'");
	assert_fails("1e", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 2,
		     "malformed number '1e'");
	assert_fails("1e+nm", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 3,
		     "malformed number '1e+'");
	assert_fails("", &z0, GSL_EINVAL, MOB_UNITS_EMPTY, 0, 0,
		     "empty value; z0 needs a length (m)");
	assert_fails(".", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 1,
		     "malformed number '.'");
	assert_fails("-", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 1,
		     "malformed number '-'");
	assert_fails("1.2.3nm", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 5,
		     "malformed number '1.2.3'");
	assert_fails("1e5.3", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 5,
		     "malformed number '1e5.3'");
	assert_fails("5-3", &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 3,
		     "malformed number '5-3'");
	assert_fails("1,5nm", &z0, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 4,
		     "unknown unit ',5nm'");
	{
		char big[501];
		mob_units_error e;
		double v = 0;

		memset(big, '1', 500);
		big[500] = '\0';
		assert_fails(big, &z0, GSL_EINVAL, MOB_UNITS_BADNUM, 0, 500,
			     "number too long (500 characters)");
		/* a NUL inside the slice is not the end of the unit */
		ck_assert_int_eq(mob_units_parse("1nm\0x", 5, &z0, &v, &e),
				 GSL_EINVAL);
		ck_assert_int_eq(e.code, MOB_UNITS_UNKNOWN);
	}
}
END_TEST

/* The length argument is honoured: the text need not end in NUL. */
START_TEST(test_slice)
{
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");
	const char *line = "z0=100nm..2um";
	mob_units_error e;
	double v = 0;

	ck_assert_int_eq(mob_units_parse(line + 3, 5, &z0, &v, &e),
			 GSL_SUCCESS);
	ck_assert(v == si("100e-9"));
	ck_assert_int_eq(mob_units_parse(line + 10, 3, &z0, &v, &e),
			 GSL_SUCCESS);
	ck_assert(v == si("2e-6"));
	ck_assert_int_eq(mob_units_parse(line + 3, 7, &z0, &v, &e),
			 GSL_EINVAL);
	ck_assert_int_eq(e.code, MOB_UNITS_UNKNOWN);
	ck_assert_int_eq(e.off, 3);
	ck_assert_int_eq(e.len, 4);
	/* a NULL error pointer is allowed */
	ck_assert_int_eq(mob_units_parse("1x", 2, &z0, &v, NULL), GSL_EINVAL);
}
END_TEST

/* ---- kT and R -------------------------------------------------------- */

/* Exact x * a * b by Arb, rounded once to double. */
static double arb_product(const char *x, double a, double b)
{
	arb_t r, t;
	double d;

	arb_init(r);
	arb_init(t);
	arb_set_str(r, x, 256);
	arb_set_d(t, a);
	arb_mul(r, r, t, 256);
	arb_set_d(t, b);
	arb_mul(r, r, t, 256);
	d = arf_get_d(arb_midref(r), ARF_RND_NEAR);
	arb_clear(r);
	arb_clear(t);
	return d;
}

/* x kB T with kB = 1.380649e-23 J/K exactly (SI 2019), rounded once. */
static double arb_kT(const char *x, double T)
{
	arb_t r, t;
	double d;

	arb_init(r);
	arb_init(t);
	arb_set_str(r, x, 256);
	arb_set_str(t, "1.380649e-23", 256);
	arb_mul(r, r, t, 256);
	arb_set_d(t, T);
	arb_mul(r, r, t, 256);
	d = arf_get_d(arb_midref(r), ARF_RND_NEAR);
	arb_clear(r);
	arb_clear(t);
	return d;
}

START_TEST(test_kT)
{
	mob_units_spec kb = spec_of(MOB_DIM_ENERGY, "kb");
	static const char *texts[] = { "20", "50", "1", "0.3", "1e3" };
	char buf[32];
	size_t i;
	double v = 0, T[] = { 300, 310.15, 4.2 };
	size_t k;

	for (k = 0; k < 3; k++) {
		kb.T = T[k];
		for (i = 0; i < 5; i++) {
			snprintf(buf, sizeof buf, "%skT", texts[i]);
			ck_assert_int_eq(parse_s(buf, &kb, &v, NULL),
					 GSL_SUCCESS);
			/* kB, x, kB T and the product: four roundings of
			 * at most half an ulp each */
			ck_assert(tol_check(buf, v,
					    arb_kT(texts[i], T[k]),
					    0, 2.5 * TOL_EPS, 0));
		}
	}
	kb.T = 0;
	assert_fails("20kT", &kb, GSL_EDOM, MOB_UNITS_NEEDS_T, 2, 2,
		     "'kT' needs a temperature T > 0");
	kb.T = NAN;
	assert_fails("20kT", &kb, GSL_EDOM, MOB_UNITS_NEEDS_T, 2, 2,
		     "'kT' needs a temperature");
	/* without kT the temperature is not needed */
	ck_assert_int_eq(parse_s("2e-19J", &kb, &v, NULL), GSL_SUCCESS);
}
END_TEST

START_TEST(test_R_relative)
{
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");
	static const char *texts[] = { "2", "1.5", "20", "1.53", "1e-3" };
	double Rs[] = { 100e-9, 1e-6, 3.3e-7 };
	double v = 0;
	char buf[32];
	size_t i, k;

	for (k = 0; k < 3; k++) {
		z0.R = Rs[k];
		for (i = 0; i < 5; i++) {
			snprintf(buf, sizeof buf, "%sR", texts[i]);
			ck_assert_int_eq(parse_s(buf, &z0, &v, NULL),
					 GSL_SUCCESS);
			/* x and x R: two roundings of half an ulp, and
			 * the rounding of the reference */
			ck_assert(tol_check(buf, v,
					    arb_product(texts[i], Rs[k], 1),
					    0, 1.5 * TOL_EPS, 0));
		}
	}
	z0.R = 0;
	assert_fails("2R", &z0, GSL_EDOM, MOB_UNITS_NEEDS_R, 1, 1,
		     "'R' needs a particle radius R > 0");
}
END_TEST

/* ---- inf, nan, overflow ---------------------------------------------- */

START_TEST(test_inf)
{
	mob_units_spec ka = spec_of(MOB_DIM_TENSION, "ka");
	double v = 0;

	ka.allow_inf = 1;
	ck_assert_int_eq(parse_s("inf", &ka, &v, NULL), GSL_SUCCESS);
	ck_assert(isinf(v) && v > 0);
	ck_assert_int_eq(parse_s("infinity", &ka, &v, NULL), GSL_SUCCESS);
	ck_assert(isinf(v) && v > 0);
	ck_assert_int_eq(parse_s("infN/m", &ka, &v, NULL), GSL_SUCCESS);
	ck_assert(isinf(v) && v > 0);
	ck_assert_int_eq(parse_s("-inf", &ka, &v, NULL), GSL_SUCCESS);
	ck_assert(isinf(v) && v < 0);
	assert_fails("infnm", &ka, GSL_EDOM, MOB_UNITS_WRONGDIM, 3, 2,
		     "unit 'nm' is a length; ka needs a tension (N/m)");
	ka.allow_inf = 0;
	assert_fails("inf", &ka, GSL_EDOM, MOB_UNITS_INF, 0, 3,
		     "ka cannot be infinite");
	assert_fails("nan", &ka, GSL_EDOM, MOB_UNITS_NAN, 0, 3,
		     "'nan' is not a number");
	ka.allow_inf = 1;
	assert_fails("-NaN", &ka, GSL_EDOM, MOB_UNITS_NAN, 0, 4,
		     "'-NaN' is not a number");
}
END_TEST

START_TEST(test_overflow)
{
	mob_units_spec z0 = spec_of(MOB_DIM_LENGTH, "z0");
	double v = 0;

	assert_fails("1e999", &z0, GSL_EOVRFLW, MOB_UNITS_INF, 0, 5,
		     "'1e999' overflows a double");
	/* the prefix pushes it over */
	assert_fails("1e306Gm", &z0, GSL_EOVRFLW, MOB_UNITS_INF, 0, 5,
		     "'1e306' overflows");
	assert_fails("1e99999999999999999999", &z0, GSL_EOVRFLW,
		     MOB_UNITS_INF, 0, 22, "'1e99999999999999999999' overflows");
	z0.R = 1e10; /* the R scale pushes it over */
	assert_fails("1e300R", &z0, GSL_EOVRFLW, MOB_UNITS_INF, 0, 5,
		     "'1e300' overflows");
	z0.R = 100e-9;
	assert_fails("1e-999", &z0, GSL_EUNDRFLW, MOB_UNITS_UNDERFLOW, 0, 6,
		     "'1e-999' underflows to 0");
	assert_fails("1e-310am", &z0, GSL_EUNDRFLW, MOB_UNITS_UNDERFLOW, 0, 6,
		     "'1e-310' underflows");
	/* where inf is allowed, overflow is inf */
	z0.allow_inf = 1;
	ck_assert_int_eq(parse_s("1e999", &z0, &v, NULL), GSL_SUCCESS);
	ck_assert(isinf(v));
	/* largest double survives, and -0 reads as +0 */
	ck_assert_int_eq(parse_s("1.7976931348623157e308", &z0, &v, NULL),
			 GSL_SUCCESS);
	ck_assert(v == 1.7976931348623157e308);
	ck_assert_int_eq(parse_s("-0nm", &z0, &v, NULL), GSL_SUCCESS);
	ck_assert(v == 0 && !signbit(v));
}
END_TEST

/* ---- formatting ------------------------------------------------------ */

static void assert_formats(double v, mob_dim dim, int digits, unsigned fl,
			   const char *want)
{
	char buf[MOB_UNITS_FMT_MAX];
	int st = mob_units_format(buf, sizeof buf, v, dim, digits, fl, 300);

	ck_assert_int_eq(st, GSL_SUCCESS);
	ck_assert_msg(strcmp(buf, want) == 0, "%.17g: '%s', want '%s'", v, buf,
		      want);
}

/* The text layout (which prefix, where the point goes), not the numbers:
 * those are covered by the round trips below. */
START_TEST(test_format_layout)
{
	assert_formats(153e-9, MOB_DIM_LENGTH, 10, 0, "153 nm");
	assert_formats(1.2e-3, MOB_DIM_VISCOSITY, 10, 0, "1.2 mPa.s");
	assert_formats(5e-6, MOB_DIM_TENSION, 10, 0, "5 uN/m");
	assert_formats(0.24, MOB_DIM_TENSION, 10, 0, "240 mN/m");
	assert_formats(2e-19, MOB_DIM_ENERGY, 10, 0, "2e-19 J");
	assert_formats(300, MOB_DIM_TEMPERATURE, 10, 0, "300 K");
	assert_formats(37.14e-6, MOB_DIM_TIME, 3, 0, "37.1 us");
	assert_formats(1000, MOB_DIM_DENSITY, 10, 0, "1000 kg/m^3");
	assert_formats(1e3, MOB_DIM_FREQUENCY, 10, 0, "1 kHz");
	assert_formats(62.83, MOB_DIM_ANGFREQ, 10, 0, "62.83 rad/s");
	assert_formats(0.5, MOB_DIM_NONE, 10, 0, "0.5");
	assert_formats(100, MOB_DIM_NONE, 10, 0, "100");
	assert_formats(153e-9, MOB_DIM_LENGTH, 10, MOB_UNITS_COMPACT, "153nm");
	assert_formats(-5e-6, MOB_DIM_TENSION, 10, MOB_UNITS_COMPACT, "-5uN/m");
	assert_formats(999.96e-9, MOB_DIM_LENGTH, 4, 0, "1 um"); /* carry */
	assert_formats(1e-20, MOB_DIM_LENGTH, 10, 0, "1e-20 m"); /* no prefix */
	assert_formats(5e6, MOB_DIM_LENGTH, 10, 0, "5e6 m");
	assert_formats(1.5e-5, MOB_DIM_NONE, 10, 0, "1.5e-5");
	assert_formats(1.5e-4, MOB_DIM_NONE, 10, 0, "0.00015");
	/* 0, -0, inf, nan */
	assert_formats(0.0, MOB_DIM_TENSION, 10, 0, "0 N/m");
	assert_formats(-0.0, MOB_DIM_LENGTH, 10, 0, "0 m");
	assert_formats(-0.0, MOB_DIM_NONE, 10, MOB_UNITS_COMPACT, "0");
	assert_formats(INFINITY, MOB_DIM_TENSION, 10, 0, "inf N/m");
	assert_formats(INFINITY, MOB_DIM_TENSION, 10, MOB_UNITS_COMPACT, "inf");
	assert_formats(-INFINITY, MOB_DIM_ENERGY, 10, 0, "-inf J");
	assert_formats(NAN, MOB_DIM_LENGTH, 10, 0, "nan");
	assert_formats(-NAN, MOB_DIM_LENGTH, 10, MOB_UNITS_KT, "nan");
	/* kT only for energies and only when not compact */
	assert_formats(2e-19, MOB_DIM_TENSION, 10, MOB_UNITS_KT, "2e-19 N/m");
	assert_formats(2e-19, MOB_DIM_ENERGY, 10,
		       MOB_UNITS_KT | MOB_UNITS_COMPACT, "2e-19J");
}
END_TEST

START_TEST(test_format_kT)
{
	char buf[MOB_UNITS_FMT_MAX], *end;
	double T = 300, kt;
	arb_t x, t;

	ck_assert_int_eq(mob_units_format(buf, sizeof buf, 2e-19,
					  MOB_DIM_ENERGY, 6, MOB_UNITS_KT, T),
			 GSL_SUCCESS);
	ck_assert_msg(strncmp(buf, "2e-19 J (", 9) == 0, "'%s'", buf);
	kt = strtod(buf + 9, &end);
	ck_assert_msg(strcmp(end, " kT)") == 0, "'%s'", buf);
	arb_init(x);
	arb_init(t);
	arb_set_d(x, 2e-19);
	arb_set_d(t, MOB_KB * T);
	arb_div(x, x, t, 128);
	/* 6 significant digits: half a unit in the 6th */
	ck_assert(tol_check("kT of 2e-19 J", kt,
			    arf_get_d(arb_midref(x), ARF_RND_NEAR), 0, 5e-6, 0));
	arb_clear(x);
	arb_clear(t);
	/* kB T so small that the ratio overflows: no garbage */
	ck_assert_int_eq(mob_units_format(buf, sizeof buf, -1e300,
					  MOB_DIM_ENERGY, 3, MOB_UNITS_KT,
					  1e-300), GSL_SUCCESS);
	ck_assert_str_eq(buf, "-1e300 J (-inf kT)");
	/* no T: no kT part */
	mob_units_format(buf, sizeof buf, 2e-19, MOB_DIM_ENERGY, 6,
			 MOB_UNITS_KT, 0);
	ck_assert_str_eq(buf, "2e-19 J");
}
END_TEST

START_TEST(test_format_bad_args)
{
	char buf[8], big[MOB_UNITS_FMT_MAX];
	size_t i;

	ck_assert_int_eq(mob_units_format(big, sizeof big, 1, MOB_DIM_TIME, 0,
					  0, 0), GSL_EINVAL);
	ck_assert_int_eq(mob_units_format(big, sizeof big, 1, MOB_DIM_TIME, 18,
					  0, 0), GSL_EINVAL);
	ck_assert_int_eq(mob_units_format(big, sizeof big, 1, MOB_DIM_COUNT_,
					  3, 0, 0), GSL_EINVAL);
	/* too small a buffer: truncated but terminated */
	ck_assert_int_eq(mob_units_format(buf, sizeof buf, 1.2345e-3,
					  MOB_DIM_VISCOSITY, 5, 0, 0),
			 GSL_EINVAL);
	ck_assert_int_eq(strlen(buf), sizeof buf - 1);
	ck_assert_int_eq(mob_units_format(NULL, 0, 1, MOB_DIM_TIME, 3, 0, 0),
			 GSL_EINVAL);
	/* the longest outputs fit MOB_UNITS_FMT_MAX */
	for (i = 0; i < MOB_DIM_COUNT_; i++) {
		ck_assert_int_eq(mob_units_format(big, sizeof big,
						  -1.2345678901234567e-300,
						  (mob_dim)i, 17, MOB_UNITS_KT,
						  1e-300), GSL_SUCCESS);
		ck_assert_int_eq(mob_units_format(big, sizeof big,
						  -1.2345678901234567e-4,
						  (mob_dim)i, 17, MOB_UNITS_KT,
						  1.7e308), GSL_SUCCESS);
	}
}
END_TEST

/* Each dimension's own unit text reads back in that dimension. */
START_TEST(test_unit_text)
{
	char buf[32];
	size_t i;

	for (i = 0; i < MOB_DIM_COUNT_; i++) {
		ck_assert(mob_units_dim_name((mob_dim)i)[0] != '\0');
		snprintf(buf, sizeof buf, "7%s", mob_units_unit_text((mob_dim)i));
		assert_parses(buf, (mob_dim)i, 7);
	}
	ck_assert_str_eq(mob_units_unit_text(MOB_DIM_VISCOSITY), "Pa.s");
	ck_assert_str_eq(mob_units_dim_name(MOB_DIM_TENSION), "tension");
	ck_assert_str_eq(mob_units_unit_text(MOB_DIM_NONE), "");
}
END_TEST

/* xorshift64*: reproducible random doubles without global state. */
static uint64_t next_u64(uint64_t *s)
{
	*s ^= *s >> 12;
	*s ^= *s << 25;
	*s ^= *s >> 27;
	return *s * 2685821657736338717ULL;
}

/* Random finite double, sign and exponent spread over 10^-300..10^300,
 * mantissa using all 52 bits. */
static double random_double(uint64_t *s)
{
	double m = (double)(next_u64(s) >> 11) / 9007199254740992.0;
	int e = (int)(next_u64(s) % 1995) - 997;
	double v = ldexp(1 + m, e);

	return (next_u64(s) & 1) ? -v : v;
}

/* Values near the typical range (1e-25..1e5), where prefixes are used. */
static double random_typical(uint64_t *s)
{
	double m = (double)(next_u64(s) >> 11) / 9007199254740992.0;
	int e = (int)(next_u64(s) % 101) - 84;

	return ldexp(1 + m, e);
}

static void round_trip(double v, mob_dim dim, int digits)
{
	char buf[MOB_UNITS_FMT_MAX];
	mob_units_spec s = spec_of(dim, "x");
	mob_units_error e;
	double back = NAN;

	ck_assert_int_eq(mob_units_format(buf, sizeof buf, v, dim, digits,
					  MOB_UNITS_COMPACT, 0), GSL_SUCCESS);
	ck_assert_msg(parse_s(buf, &s, &back, &e) == GSL_SUCCESS,
		      "'%s' does not parse: %s", buf, e.msg);
	if (digits == 17) /* 17 digits identify a double */
		ck_assert_msg(back == v, "%.17g -> '%s' -> %.17g", v, buf, back);
	else /* rounding to d digits: half a unit in the last, plus the read */
		ck_assert(tol_check(buf, back, v, 0,
				    0.5 * pow(10, 1 - digits) + 2 * TOL_EPS, 0));
}

START_TEST(test_round_trip)
{
	uint64_t s = 0x9E3779B97F4A7C15ULL;
	int d, i, digits;

	for (d = 0; d < MOB_DIM_COUNT_; d++)
		for (i = 0; i < 3000; i++) {
			round_trip(random_double(&s), (mob_dim)d, 17);
			round_trip(random_typical(&s), (mob_dim)d, 17);
			digits = 1 + (int)(next_u64(&s) % 16);
			round_trip(random_typical(&s), (mob_dim)d, digits);
		}
	/* edges: extremes, subnormals, powers of ten, prefix boundaries */
	{
		static const double edge[] = {
			DBL_MAX, 2.2250738585072014e-308,
			4.9406564584124654e-324, 1e-15, 1e-18, 999.9999999999999e-9,
			1e3, 1e-3, 0.1, 1, 10, 100, 0
		};
		size_t k;

		for (d = 0; d < MOB_DIM_COUNT_; d++)
			for (k = 0; k < sizeof edge / sizeof edge[0]; k++) {
				round_trip(edge[k], (mob_dim)d, 17);
				round_trip(-edge[k], (mob_dim)d, 17);
			}
	}
}
END_TEST


/* Random short texts from the characters values are made of: no crash,
 * the caret stays inside the text, failures say something, successes are
 * finite (inf is not allowed here). */
START_TEST(test_fuzz)
{
	static const char alphabet[] = "0123456789.eE+-infaNmkuMGTpzsHJKRPa/^3"
				       "\xc2\xb5 ,x";
	uint64_t s = 0xC0FFEE;
	char text[16];
	int i;
	mob_dim dims[] = { MOB_DIM_LENGTH, MOB_DIM_NONE, MOB_DIM_ENERGY,
			   MOB_DIM_TIME };

	for (i = 0; i < 200000; i++) {
		size_t n = next_u64(&s) % sizeof text, k;
		mob_units_spec sp = spec_of(dims[i % 4], "x");
		mob_units_error e;
		double v = 0;
		int st;

		for (k = 0; k < n; k++)
			text[k] = alphabet[next_u64(&s) % (sizeof alphabet - 1)];
		st = mob_units_parse(text, n, &sp, &v, &e);
		if (st == GSL_SUCCESS) {
			ck_assert_msg(isfinite(v), "'%.*s' gave %g", (int)n,
				      text, v);
			ck_assert_int_eq(e.code, MOB_UNITS_OK);
		} else {
			ck_assert_msg(e.code != MOB_UNITS_OK && e.msg[0] &&
				      e.off + e.len <= n,
				      "'%.*s': code %d caret %zu+%zu msg '%s'",
				      (int)n, text, e.code, e.off, e.len,
				      e.msg);
		}
	}
}
END_TEST

/* ---- counts ---------------------------------------------------------- */

static void assert_count_fails(const char *text, long max, int status,
			       mob_units_errcode code, const char *msg)
{
	mob_units_error e;
	long n = -7;

	ck_assert_int_eq(mob_units_parse_count(text, strlen(text), "n", max,
					       &n, &e), status);
	ck_assert_int_eq(e.code, code);
	ck_assert_msg(strcmp(e.msg, msg) == 0, "'%s': '%s', want '%s'", text,
		      e.msg, msg);
	ck_assert_int_eq(n, -7);
}

START_TEST(test_count)
{
	long n = 0;

	ck_assert_int_eq(mob_units_parse_count("1000", 4, "n", 1000000, &n,
					       NULL), GSL_SUCCESS);
	ck_assert_int_eq(n, 1000);
	ck_assert_int_eq(mob_units_parse_count("1e6", 3, "n", 1000000, &n,
					       NULL), GSL_SUCCESS);
	ck_assert_int_eq(n, 1000000);
	ck_assert_int_eq(mob_units_parse_count("1", 1, "n", 1, &n, NULL),
			 GSL_SUCCESS);
	ck_assert_int_eq(n, 1);
	ck_assert_int_eq(mob_units_parse_count("9007199254740992", 16, "n",
					       9007199254740992L, &n, NULL),
			 GSL_SUCCESS);
	ck_assert_int_eq(n, 9007199254740992L);
	assert_count_fails("2.5", 100, GSL_EDOM, MOB_UNITS_RANGE,
			   "n = 2.5 is not a whole number");
	assert_count_fails("0", 100, GSL_EDOM, MOB_UNITS_RANGE,
			   "n = 0 must be at least 1");
	assert_count_fails("-3", 100, GSL_EDOM, MOB_UNITS_RANGE,
			   "n = -3 must be at least 1");
	assert_count_fails("1e9", 1000000, GSL_EDOM, MOB_UNITS_RANGE,
			   "n = 1e9 exceeds the limit 1000000");
	assert_count_fails("1001", 1000, GSL_EDOM, MOB_UNITS_RANGE,
			   "n = 1001 exceeds the limit 1000");
	assert_count_fails("5nm", 100, GSL_EDOM, MOB_UNITS_WRONGDIM,
			   "unit 'nm' is a length; n needs a dimensionless number");
	assert_count_fails("inf", 100, GSL_EDOM, MOB_UNITS_INF,
			   "n cannot be infinite");
	assert_count_fails("1e999", 100, GSL_EOVRFLW, MOB_UNITS_INF,
			   "'1e999' overflows a double");
	assert_count_fails("", 100, GSL_EINVAL, MOB_UNITS_EMPTY,
			   "empty value; n needs a dimensionless number");
	assert_count_fails("1..3", 100, GSL_EINVAL, MOB_UNITS_BADNUM,
			   "malformed number '1..3'");
}
END_TEST

/* ---- a comma locale -------------------------------------------------- */

static const char *comma_locale(void)
{
	static const char *names[] = { "de_DE.UTF-8", "de_DE.utf8", "de_DE",
				       "fr_FR.UTF-8", "fr_FR.utf8", "nl_NL.UTF-8",
				       "ru_RU.UTF-8" };
	size_t i;

	for (i = 0; i < sizeof names / sizeof names[0]; i++)
		if (setlocale(LC_NUMERIC, names[i]) &&
		    strcmp(localeconv()->decimal_point, ",") == 0)
			return names[i];
	setlocale(LC_NUMERIC, "C");
	return NULL;
}

START_TEST(test_comma_locale)
{
	/* references first, in the C locale */
	double eta = si("1.2e-3"), z0 = si("153.5e-9"), v = 0;
	char buf[MOB_UNITS_FMT_MAX];
	mob_units_spec se = spec_of(MOB_DIM_VISCOSITY, "eta");
	mob_units_spec sz = spec_of(MOB_DIM_LENGTH, "z0");
	uint64_t s = 12345;
	const char *name = comma_locale();
	int i;

	if (!name) {
		fprintf(stderr, "test_units: SKIP comma-locale test: no "
			"de_DE/fr_FR/nl_NL/ru_RU locale installed "
			"(try LOCPATH with localedef)\n");
		return;
	}
	ck_assert_msg(parse_s("1.2mPa.s", &se, &v, NULL) == GSL_SUCCESS &&
		      v == eta, "under %s: 1.2mPa.s gave %.17g", name, v);
	ck_assert_msg(parse_s("153.5nm", &sz, &v, NULL) == GSL_SUCCESS &&
		      v == z0, "under %s: 153.5nm gave %.17g", name, v);
	assert_fails("1,2mPa.s", &se, GSL_EINVAL, MOB_UNITS_UNKNOWN, 1, 7,
		     "unknown unit ',2mPa.s'");
	mob_units_format(buf, sizeof buf, 1.2e-3, MOB_DIM_VISCOSITY, 10, 0, 0);
	ck_assert_str_eq(buf, "1.2 mPa.s");
	mob_units_format(buf, sizeof buf, 2e-19, MOB_DIM_ENERGY, 4,
			 MOB_UNITS_KT, 300);
	ck_assert_msg(strchr(buf, ',') == NULL, "comma in '%s'", buf);
	for (i = 0; i < 2000; i++)
		round_trip(random_typical(&s), (mob_dim)(i % MOB_DIM_COUNT_),
			   17);
	fprintf(stderr, "test_units: comma-locale test ran under %s\n", name);
	setlocale(LC_NUMERIC, "C");
}
END_TEST

/* ---- suite ----------------------------------------------------------- */

static Suite *units_suite(void)
{
	Suite *s = suite_create("units");
	TCase *tc = tcase_create("units");

	/* the round trip grows with the dimension table (11 x 9000 values):
	 * past Check's 4 s default on a loaded machine */
	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, test_every_unit);
	tcase_add_test(tc, test_every_prefix);
	tcase_add_test(tc, test_no_prefix);
	tcase_add_test(tc, test_wrong_dimension);
	tcase_add_test(tc, test_unknown_unit);
	tcase_add_test(tc, test_garbage);
	tcase_add_test(tc, test_slice);
	tcase_add_test(tc, test_kT);
	tcase_add_test(tc, test_R_relative);
	tcase_add_test(tc, test_inf);
	tcase_add_test(tc, test_overflow);
	tcase_add_test(tc, test_format_layout);
	tcase_add_test(tc, test_format_kT);
	tcase_add_test(tc, test_format_bad_args);
	tcase_add_test(tc, test_unit_text);
	tcase_add_test(tc, test_round_trip);
	tcase_add_test(tc, test_fuzz);
	tcase_add_test(tc, test_count);
	tcase_add_test(tc, test_comma_locale);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(units_suite());
}
