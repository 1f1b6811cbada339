/* commands.c - the command table and the handlers of the quantities, sets
 * and session settings (the figure commands are in figures.c, word
 * parsing in args.c).  Handlers build a request and hand it to the scene
 * layer; they do no numerics themselves. */
#include <ctype.h>
#include <limits.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include "args.h"
#include "bulk.h"
#include "atomic.h"
#include "bench.h"
#include "commands.h"
#include "estimate_cmd.h"
#include "fit_cmd.h"
#include "figures.h"
#include "guard.h"
#include "model.h"
#include "scene.h"
#include "series.h"
#include "simulate_cmd.h"
#include "state.h"
#include "table.h"
#include "units.h"
#include "verify.h"
#include "wall_exact.h"


/* ---- running a request -------------------------------------------------- */

typedef struct table_sink {
	mob_table table;
} table_sink;

static int write_row(const double *row, int ncol, void *ctx)
{
	table_sink *t = ctx;

	return mob_table_row(&t->table, row, ncol);
}

static void show_progress(long done, long total, void *ctx)
{
	(void)ctx;
	fprintf(stderr, "\r%ld/%ld", done, total);
	if (done == total)
		fputs("\r          \r", stderr);
}


/* What a failed row was computed at: "f = 1000" or, for td and the
 * like, nothing; a scan names its parameter. */
static void failure_place(const mob_request *rq, const mob_series_failure *f,
			  char *buf, size_t n)
{
	const mob_quantity_desc *qd = mob_quantity_of(rq->q);
	const mob_axis_key *ax = mob_quantity_axis(qd, rq->axis);
	char x[64];

	mob_table_format(x, sizeof x, f->x, 6);
	if (rq->scan)
		snprintf(buf, n, " at %s = %s", rq->scan->name, x);
	else if (ax && rq->range.n > 1)
		snprintf(buf, n, " at %s = %s (row %ld)", ax->key, x, f->row + 1);
	else if (ax)
		snprintf(buf, n, " at %s = %s", ax->key, x);
	else
		buf[0] = '\0';
}

/* Warns once per command when a scan passes R/z0 > 2/3. */
static void warn_scan_validity(mob_session *s, const mob_request *rq)
{
	mob_params lo = mob_session_set(s)->p, hi = lo;

	if (!rq->scan)
		return;
	mob_params_scan_set(&lo, rq->scan, rq->range.lo);
	mob_params_scan_set(&hi, rq->scan, rq->range.hi);
	if (mob_params_beyond_validated(&lo) || mob_params_beyond_validated(&hi))
		fprintf(s->msg,
			"warning: the scan passes R/z0 > 2/3, beyond the R/z0 = 100/153 the paper validated\n");
}

/* Runs a request; at is the word of its range (NULL: none), which a
 * range the quantity refuses is pointed at. */
static int run_request(mob_session *s, const mob_request *rq,
		       const mob_word *at, mob_error *e)
{
	const char *names[MOB_MAX_COLUMNS], *units[MOB_MAX_COLUMNS];
	mob_set *set = mob_session_set(s);
	int ncol = mob_series_columns(rq, names, units), status;
	int tty = isatty(STDERR_FILENO) && rq->range.n > 1 &&
		  (mob_series_slow_rows(rq) || rq->range.n > 100000);
	table_sink sink;
	mob_series_failure fail = { 0, 0, 0 };
	char why[512];

	if (rq->axis == MOB_AX_BETA && !(mob_beta(&set->p, 1) > 0 &&
					 isfinite(mob_beta(&set->p, 1))))
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "beta= needs 0 < ks + ka < inf in set %s",
				     set->name);
	if (rq->axis == MOB_AX_BETAB && !(mob_beta_b(&set->p, 1) > 0 &&
					  isfinite(mob_beta_b(&set->p, 1))))
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "betab= needs 0 < kb < inf in set %s",
				     set->name);
	if (mob_series_check(&set->p, rq, why, sizeof why))
		return at ? mob_error_at(e, MOB_ERR_NUMERIC, at->off, at->len,
					 "%s: %s", mob_quantity_of(rq->q)->name,
					 why)
			  : mob_error_set(e, MOB_ERR_NUMERIC, "%s: %s",
					  mob_quantity_of(rq->q)->name, why);
	mob_session_warn_once(s, set);
	warn_scan_validity(s, rq);
	mob_table_begin(&sink.table, s->out, s->table_format, s->precision,
			names, units, ncol, s->tables++ == 0);
	status = mob_series_run(&set->p, rq, write_row, &sink, s->cancel,
				tty ? show_progress : NULL, &fail, &s->last_err);
	if (tty && status)
		fputs("\r                         \r", stderr);
	if (status == -1 && s->cancel && *s->cancel)
		return mob_error_set(e, MOB_ERR_COMMAND, "interrupted");
	if (status && ferror(s->out))
		return mob_error_set(e, MOB_ERR_IO, "cannot write the table");
	if (status == GSL_ENOMEM)
		return mob_error_set(e, MOB_ERR_NUMERIC, "out of memory");
	if (status) {
		failure_place(rq, &fail, why, sizeof why);
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "%s failed%s: %s",
				     mob_quantity_of(rq->q)->name, why,
				     gsl_strerror(fail.status));
	}
	return fflush(s->out) ? mob_error_set(e, MOB_ERR_IO,
					       "cannot write the table")
			      : 0;
}

/* Every quantity command: its row of the quantity table says the rest. */
static int cmd_quantity(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_qparse qp;
	int status;

	if (mob_args_parse_quantity(s, cl, 1, mob_quantity_find(cl->w[0].text),
				    0, &qp, e))
		return -1;
	status = run_request(s, &qp.rq, qp.range_word, e);
	mob_args_qparse_free(&qp);
	return status;
}

static int cmd_scan(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_quantity_desc *qd;
	char names[160];
	mob_qparse qp;

	if (cl->n < 2) {
		mob_quantity_names(MOB_QUSE_SCAN, names, sizeof names);
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "scan needs a quantity (%s)",
				    names);
	}
	qd = mob_args_quantity_word(&cl->w[1], MOB_QUSE_SCAN,
				    "scan cannot derive '%s' (allowed: %s)", e);
	if (!qd || mob_args_parse_quantity(s, cl, 2, qd, 1, &qp, e))
		return -1;
	return run_request(s, &qp.rq, qp.range_word, e);
}

/* verify QUANTITY ...: the same syntax as the quantity command. */
static int cmd_verify(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_quantity_desc *qd;
	mob_verify_summary sum;
	mob_qparse qp;
	char names[160];
	int status;

	if (cl->n < 2) {
		mob_quantity_names(MOB_QUSE_VERIFY, names, sizeof names);
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "verify needs a quantity (%s)", names);
	}
	qd = mob_args_quantity_word(&cl->w[1], MOB_QUSE_VERIFY,
				    "verify cannot check '%s' (allowed: %s)", e);
	if (!qd || mob_args_parse_quantity(s, cl, 2, qd, 0, &qp, e))
		return -1;
	/* Arb is slow: a sample unless asked */
	if (!qp.n_given && !qp.at_word &&
	    qp.rq.range.n > mob_verify_default_points(&qp.rq))
		qp.rq.range.n = mob_verify_default_points(&qp.rq);
	mob_session_warn_once(s, mob_session_set(s));
	status = mob_verify_run(&mob_session_set(s)->p, &qp.rq, s->out,
				s->table_format, s->precision, s->tables++ == 0,
				s->cancel, &sum);
	mob_args_qparse_free(&qp);
	if (status)
		return mob_error_set(e, sum.status == GSL_EINVAL ? MOB_ERR_COMMAND
				     : sum.status ? MOB_ERR_NUMERIC : MOB_ERR_IO,
				     "verify failed: %s", sum.message);
	s->last_err = sum.max_est;
	return 0;
}

static int cmd_bench(mob_session *s, mob_command_line *cl, mob_error *e)
{
	double scale = 1;

	for (int i = 1; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];

		if (mob_args_key_is(w, "scale")) {
			char *end;

			scale = strtod(w->value, &end);
			if (*end || !(scale > 0 && scale <= 100))
				return mob_error_at(e, MOB_ERR_COMMAND,
						    w->value_off,
						    strlen(w->value),
						    "scale = %s must be a number in (0, 100]",
						    w->value);
		} else {
			return mob_args_bad_word(e, w, "unknown option '%s' (allowed: %s)",
					"scale=");
		}
	}
	switch (mob_bench_run(s->out, s->table_format, s->precision,
			      s->tables++ == 0, scale, s->cancel)) {
	case 0:
		break;
	case MOB_BENCH_CANCELLED:
		return mob_error_set(e, MOB_ERR_COMMAND, "interrupted");
	default:
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "bench: a computation failed");
	}
	if (ferror(s->out))
		return mob_error_set(e, MOB_ERR_IO, "cannot write the bench table");
	return 0;
}

/* ---- sets --------------------------------------------------------------- */

/* A unit a user may have meant, for the warning about a bare number. */
static const char *unit_example(mob_dim dim)
{
	switch (dim) {
	case MOB_DIM_LENGTH: return "nm";
	case MOB_DIM_VISCOSITY: return "mPa.s";
	case MOB_DIM_TENSION: return "uN/m";
	case MOB_DIM_ENERGY: return "kT";
	default: return mob_dim_si_unit(dim);
	}
}

/* A bare number is SI: where that gives a value no experiment has (z0
 * beyond 1000 R, a modulus of 20 J), the unit was probably forgotten. */
static void warn_bare_number(FILE *msg, const mob_set *set,
			     const mob_param_info *pi, const mob_word *w)
{
	double v = mob_set_value(set, pi);
	char *end, shown[MOB_UNITS_FMT_MAX], why[160];

	strtod(w->value, &end);
	if (*end || pi->dim == MOB_DIM_NONE || v == 0 || !isfinite(v))
		return;
	if (mob_param_desc_id(pi) == MOB_P_Z0) {
		if (!(v > 1e3 * set->p.R))
			return;
		snprintf(why, sizeof why, "more than 1000 R");
	} else if (v >= pi->typical_lo && v <= pi->typical_hi) {
		return;
	} else {
		snprintf(why, sizeof why, "outside %g..%g %s, the range of a %s",
			 pi->typical_lo, pi->typical_hi, mob_dim_si_unit(pi->dim),
			 pi->help);
	}
	mob_units_format(shown, sizeof shown, v, pi->dim, 6, 0, 0);
	fprintf(msg, "warning: %s: a bare number is SI, so %s = %s, %s",
		w->text, pi->name, shown, why);
	if (v >= 1) /* a forgotten unit, not a forgotten exponent */
		fprintf(msg, " (write the unit, e.g. %s=%s%s)", pi->name,
			w->value, unit_example(pi->dim));
	fputc('\n', msg);
}

/* ka = C ks is 0 when ks is 0: the membrane loses its area resistance,
 * which a user who set a fluid membrane (ks=0) rarely means. */
static int area_lost_with_ks(const mob_set *set)
{
	return !isnan(set->C) && set->C > 0 && set->p.ks == 0 &&
	       set->p.ka == 0;
}

/* What a set command should tell about the values it stored. */
static void assignment_notes(FILE *msg, const mob_set *set,
			     const mob_word *const *by_param, int is_new)
{
	const mob_param_info *ks = mob_param_find("ks", 2);
	const mob_param_info *C = mob_param_find("C", 1);

	for (int i = 0; i < MOB_SET_PARAMS; i++)
		if (by_param[i])
			warn_bare_number(msg, set, mob_param_at(i), by_param[i]);
	if (area_lost_with_ks(set) &&
	    (is_new || by_param[mob_param_index(ks)] ||
	     by_param[mob_param_index(C)]))
		fprintf(msg, "note: set %s: ks = 0 with C = %g gives ka = C ks = 0: the membrane has no area resistance (give ka=VALUE to keep one)\n",
			set->name, set->C);
}

/* Whether w is KEY= of one of a set's text keys (label=): 1, noting it
 * in by_text; 0 when it is not one; -1 with e set when it is given twice. */
static int text_key(const mob_word *w, const mob_word **by_text, mob_error *e)
{
	const mob_set_text *t = mob_set_text_find(w->text, mob_args_key_len(w));
	int i = 0;

	if (!t)
		return 0;
	while (mob_set_text_at(i) != t)
		i++;
	if (by_text[i])
		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "%s is given twice (first as %s)", t->name,
				    by_text[i]->text);
	by_text[i] = w;
	return 1;
}

/* Applies key=value words[first..] to a copy of set; commits only when
 * all are valid, then tells what msg should know of the values (NULL:
 * nothing).  NAME.KEY= addresses another set. */
static int apply_assignments(mob_command_line *cl, int first, mob_set *target,
			     FILE *msg, int is_new, mob_error *e)
{
	mob_set copy = *target;
	const mob_word *by_param[MOB_SET_PARAMS] = { 0 };
	const mob_word *by_text[MOB_SET_TEXTS] = { 0 };
	const char *which;

	for (int i = first; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];
		const mob_param_info *pi;

		if (!w->value)
			return mob_args_bad_word(e, w,
					"expected KEY=VALUE, got '%s' (keys: %s)",
					mob_set_key_names());
		switch (text_key(w, by_text, e)) {
		case -1: return -1;
		case 1: continue;
		}
		pi = mob_param_find(w->text, mob_args_key_len(w));
		if (!pi)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off,
					    mob_args_key_len(w),
					    "unknown parameter '%.*s' (allowed: %s)",
					    (int)mob_args_key_len(w), w->text,
					    mob_set_key_names());
		if (by_param[mob_param_index(pi)])
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%s is given twice (first as %s)",
					    pi->name,
					    by_param[mob_param_index(pi)]->text);
		by_param[mob_param_index(pi)] = w;
	}
	/* T and R first: kT and lengths in units of R mean the set's own,
	 * as changed by this command (`new a R=200nm z0=2R` puts z0 at 400
	 * nm), whatever the order of the words and the current set */
	for (int pass = 0; pass < 2; pass++)
		for (int i = first; i < cl->n; i++) {
			const mob_word *w = &cl->w[i];
			const mob_param_info *pi =
				mob_param_find(w->text, mob_args_key_len(w));
			mob_param_id id;
			int first_pass;
			double v;

			if (!pi)
				continue; /* a text key, stored below */
			id = mob_param_desc_id(pi);
			first_pass = id == MOB_P_T || id == MOB_P_R;
			if (first_pass != (pass == 0))
				continue;
			if (mob_args_parse_number_of(&copy.p, w, w->value,
						     strlen(w->value), 0, pi->dim,
						     pi->rule == MOB_RULE_MODULUS, &v, e))
				return -1;
			mob_set_assign(&copy, pi, v);
		}
	for (int i = 0; i < MOB_SET_TEXTS; i++)
		if (by_text[i] &&
		    mob_set_text_put(&copy, mob_set_text_at(i), by_text[i]->value,
				     by_text[i]->value_off, by_text[i]->off +
				     by_text[i]->len - by_text[i]->value_off, e))
			return -1;
	if (mob_set_check(&copy, e, &which)) {
		const mob_param_info *pi = mob_param_find(which, strlen(which));
		const mob_word *w = pi ? by_param[mob_param_index(pi)] : NULL;

		if (!w && !strcmp(which, "ka"))
			w = by_param[mob_param_index(mob_param_find("C", 1))];
		if (!w && !strcmp(which, "z0"))
			w = by_param[mob_param_index(mob_param_find("R", 1))];
		if (w) {
			e->has_pos = 1;
			e->off = w->off;
			e->len = w->len;
		}
		return -1;
	}
	copy.warned = 0;
	*target = copy;
	if (msg)
		assignment_notes(msg, target, by_param, is_new);
	return 0;
}

/* The presets' names, comma-separated, from the preset table. */
static const char *preset_names(char *buf, size_t n)
{
	int np;
	const mob_preset *pr = mob_preset_table(&np);
	size_t k = 0;

	buf[0] = '\0';
	for (int i = 0; i < np && k < n; i++)
		k += (size_t)snprintf(buf + k, n - k, "%s%s", i ? ", " : "",
				      pr[i].name);
	return buf;
}

/* A set named like a preset would hide it in `new X from NAME`.  The
 * session's first set, rbc, is the exception: it is made (by the session
 * and by `reset`) from that very preset, never by `new` or `rename`. */
static int refuse_preset_name(const mob_word *w, mob_error *e)
{
	char names[64];

	if (!mob_preset_find(w->text))
		return 0;
	return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
			    "'%s' is the name of a preset (presets: %s); a set of that name would hide it: choose another name",
			    w->text, preset_names(names, sizeof names));
}

static int cmd_new(mob_session *s, mob_command_line *cl, mob_error *e)
{
	char names[64];
	const mob_preset *preset = NULL;
	mob_set fresh;
	int first = 2;

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "new needs a set name");
	if (!mob_set_name_ok(cl->w[1].text))
		return mob_args_bad_word(e, &cl->w[1],
				"bad set name '%s' (%s)",
				"a letter, then letters, digits, _ or -, at most 31");
	if (mob_session_find(s, cl->w[1].text))
		return mob_args_bad_word(e, &cl->w[1], "set '%s' exists already (%s)",
				"use it, or drop it first");
	if (refuse_preset_name(&cl->w[1], e))
		return -1;
	if (s->nsets == MOB_MAX_SETS)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "too many sets (the limit is %d)",
				     MOB_MAX_SETS);
	mob_set_init(&fresh, cl->w[1].text, NULL);
	if (cl->n > 2 && !strcmp(cl->w[2].text, "from")) {
		const mob_set *other;

		if (cl->n < 4)
			return mob_error_at(e, MOB_ERR_COMMAND, cl->w[2].off,
					    cl->w[2].len,
					    "from needs a set or preset name");
		other = mob_session_find(s, cl->w[3].text);
		preset = mob_preset_find(cl->w[3].text);
		if (other) {
			fresh = *other;
			snprintf(fresh.name, sizeof fresh.name, "%s",
				 cl->w[1].text);
			fresh.label[0] = '\0'; /* a label names one set */
		} else if (preset) {
			mob_set_init(&fresh, cl->w[1].text, preset);
		} else {
			return mob_args_bad_word(e, &cl->w[3],
					"no set or preset named '%s' (presets: %s)",
					preset_names(names, sizeof names));
		}
		first = 4;
	}
	s->sets[s->nsets] = fresh;
	if (apply_assignments(cl, first, &s->sets[s->nsets], s->msg, 1, e))
		return -1;
	s->cur = s->nsets++;
	return 0;
}

static int find_set_word(mob_session *s, const mob_word *w, mob_set **set,
			 mob_error *e)
{
	*set = mob_session_find(s, w->text);
	if (!*set)
		return mob_args_bad_word(e, w, "no set named '%s' (%s)",
				"see `sets`");
	return 0;
}

static int cmd_use(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_set *set;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: use NAME");
	if (find_set_word(s, &cl->w[1], &set, e))
		return -1;
	s->cur = (int)(set - s->sets);
	return 0;
}

/* set KEY=VALUE ... or set NAME.KEY=VALUE ... (one set per command). */
static int cmd_set(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_set *target = mob_session_set(s);
	size_t skip = 0;

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "usage: set KEY=VALUE ... (keys: %s)",
				    mob_set_key_names());
	for (int i = 1; i < cl->n; i++) {
		mob_word *w = &cl->w[i];
		const char *dot = w->value ? memchr(w->text, '.', mob_args_key_len(w))
					   : NULL;

		if (!dot)
			continue;
		{
			char name[MOB_SET_NAME_MAX];
			size_t n = (size_t)(dot - w->text);
			mob_set *named;

			snprintf(name, sizeof name, "%.*s", (int)n, w->text);
			named = mob_session_find(s, name);
			if (!named)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off, n,
						    "no set named '%s' (see `sets`)",
						    name);
			if (skip && named != target)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "one set per set command");
			target = named;
			skip = n + 1;
			w->text += skip;
			w->off += skip;
			w->len -= skip;
		}
	}
	return apply_assignments(cl, 1, target, s->msg, 0, e);
}

static void show_line(FILE *out, const char *name, const char *value,
		      const char *help)
{
	/* a name longer than 6 (tension) takes from the value's width, so
	 * the help column stays aligned */
	int w = 22 - ((int)strlen(name) > 6 ? (int)strlen(name) - 6 : 0);

	fprintf(out, "  %-6s = %-*s %s\n", name, w, value, help);
}

static void show_scale(FILE *out, const char *name, double v, mob_dim dim,
		       const char *help)
{
	char buf[MOB_UNITS_FMT_MAX];

	mob_units_format(buf, sizeof buf, v, dim, 4, 0, 0);
	show_line(out, name, buf, help);
}

/* A parameter's value with its unit; an unset one (rhop) as the value of
 * the parameter it follows, "1000 kg/m^3 (= rho)". */
static void show_value(char *buf, size_t n, const mob_set *set,
		       const mob_param_info *pi)
{
	double v = mob_set_value(set, pi);
	const mob_param_info *follows = NULL;
	size_t used;

	if (isnan(v) && pi->unset) {
		follows = mob_param_find(pi->unset, strlen(pi->unset));
		v = mob_set_value(set, follows);
	}
	mob_units_format(buf, n, v, pi->dim, 6,
			 pi->dim == MOB_DIM_ENERGY ? MOB_UNITS_KT : 0,
			 set->p.T);
	used = strlen(buf);
	if (follows && used < n)
		snprintf(buf + used, n - used, " (= %s)", follows->name);
}

/* What `show` says of each way to compute: the model, its typical cost
 * per point (user time of the rbc set on one core, measured with
 * `time on` over a long table) and, for the exact hard wall, its
 * range. */
typedef struct show_model {
	const char *name;
	mob_model_kind model;
	const char *cost;
} show_model;

static const show_model show_models[] = {
	{ "model=steady", MOB_STEADY,
	  "~10 us per frequency or time (closed forms, exact time domain)" },
	{ "model=unsteady", MOB_UNSTEADY,
	  "~0.2 ms per frequency, ~0.1 s per time (the FDT integral)" },
	{ "order=3", MOB_STEADY_ORDER3,
	  "right to (R/z0)^3; ~60 us per frequency or time" },
	{ "order=5", MOB_STEADY_ORDER5,
	  "right to (R/z0)^5 (second reflection); ~0.1 ms per frequency, ~10 to 25 ms per time (its double integrals)" },
	{ "order=exact", MOB_STEADY_EXACT,
	  "~15 ms at 1.53R (0.2 s at 1.05R) for the sphere's projections, then ~0.05 ms (perp) to 0.2 ms (par) per frequency (0.3 to 1.7 ms at 1.05R); a time-domain table ~0.05 to 0.15 s (with model=unsteady ~0.5 to 1.5 s of CPU); from z0 = 1.05R" },
};

/* Whether the set has what the model is not derived for (tension or
 * surface viscosity with model=unsteady): the series checks say so. */
static int model_refused(const mob_params *p, mob_model_kind model)
{
	mob_request rq;
	char msg[300];

	memset(&rq, 0, sizeof rq);
	rq.q = MOB_Q_MOBILITY;
	rq.model = model;
	return mob_series_check_tension(p, &rq, msg, sizeof msg) ||
	       mob_series_check_viscous(p, &rq, msg, sizeof msg);
}

/* One line per model: whether the first-order theory holds for the set
 * (the least Re mu/mu0 of each direction over every frequency, guard.h)
 * and what it costs; then the exact hard wall. */
static void show_validity(FILE *out, const mob_params *p)
{
	fprintf(out, "validity (least Re mu/Re mu_bulk over all frequencies, par and perp; cost):\n");
	for (size_t i = 0; i < sizeof show_models / sizeof show_models[0]; i++) {
		const show_model *m = &show_models[i];
		double least[2], omega[2];
		int ok = 1;

		if (model_refused(p, m->model)) {
			fprintf(out, "  %-15s not derived for this set's tension or surface viscosity\n",
				m->name);
			continue;
		}

		for (int d = 0; d < 2; d++) {
			if (mob_guard_least(p, (mob_dir)d, m->model, &least[d],
					    &omega[d]))
				least[d] = NAN;
			ok = ok && least[d] > 0;
		}
		fprintf(out, "  %-15s %-6s par %.4g (f = %.3g Hz), perp %.4g (f = %.3g Hz); %s\n",
			m->name, ok ? "valid" : "FAILS", least[MOB_PAR],
			omega[MOB_PAR] / (2 * M_PI), least[MOB_PERP],
			omega[MOB_PERP] / (2 * M_PI), m->cost);
	}
	fprintf(out, "  %-15s %-6s z0/R = %.4g (from %g); ~10 us (perp) to 50 us (par) per z0\n",
		"wall (exact)", p->z0 / p->R >= MOB_WALL_EXACT_H_MIN ? "valid" : "FAILS",
		p->z0 / p->R, MOB_WALL_EXACT_H_MIN);
}

/* The surface viscosity's scales (viscous.h), when it has one: the
 * Kelvin-Voigt times and the frequency-independent groups. */
static void show_viscous(FILE *out, const mob_params *p)
{
	char buf[64];

	if (p->etas == 0 && p->etaa == 0)
		return;
	show_scale(out, "T_vs", mob_T_vs(p), MOB_DIM_TIME, "shear Kelvin-Voigt time etas/ks");
	show_scale(out, "T_va", mob_T_va(p), MOB_DIM_TIME, "area Kelvin-Voigt time (etas + etaa)/(ks + ka)");
	snprintf(buf, sizeof buf, "%.4g", 1 / mob_inv_beta_vs(p));
	show_line(out, "beta_vs", buf, "12 z0 eta/etas: beta_t with ks = 0, -i beta_vs at every f");
	snprintf(buf, sizeof buf, "%.4g", 1 / mob_inv_beta_va(p));
	show_line(out, "beta_va", buf, "12 z0 eta/(etas + etaa): beta with ks + ka = 0");
}

static void show_set(mob_session *s, const mob_set *set)
{
	const mob_params *p = &set->p;
	const mob_preset *pr = mob_preset_find(set->preset);
	char buf[MOB_UNITS_FMT_MAX];

	fprintf(s->out, "set %s%s (from preset %s: %s)\n", set->name,
		set == mob_session_set(s) ? " [current]" : "", set->preset,
		pr ? pr->source : "?");
	for (int i = 0; i < MOB_SET_PARAMS; i++) {
		const mob_param_info *pi = mob_param_at(i);

		show_value(buf, sizeof buf, set, pi);
		show_line(s->out, pi->name, buf, pi->help);
	}
	for (int i = 0; i < MOB_SET_TEXTS; i++) {
		const mob_set_text *t = mob_set_text_at(i);
		const char *text = mob_set_text_get(set, t);

		show_line(s->out, t->name, text[0] ? text : set->name, t->help);
	}
	fprintf(s->out, "derived:\n");
	snprintf(buf, sizeof buf, "%.4g", mob_ratio(p));
	show_line(s->out, "R/z0", buf, "first-order parameter of the theory");
	snprintf(buf, sizeof buf, "%.4g s/kg", mob_mu0(p));
	show_line(s->out, "mu0", buf, "bulk mobility 1/(6 pi eta R)");
	snprintf(buf, sizeof buf, "%.4g m^2/s", mob_D0(p));
	show_line(s->out, "D0", buf, "bulk diffusion coefficient kB T mu0");
	show_scale(s->out, "T_s", mob_T_s(p), MOB_DIM_TIME, "shear time 6 z0 eta/ks");
	show_scale(s->out, "T_l", mob_T_l(p), MOB_DIM_TIME, "area time 12 z0 eta/(ks + ka)");
	show_scale(s->out, "T_b", mob_T_b(p), MOB_DIM_TIME, "bending time 4 eta z0^3/kb");
	if (p->tension > 0)
		show_scale(s->out, "T_t", mob_T_t(p), MOB_DIM_TIME, "tension time 4 eta z0/tension");
	show_viscous(s->out, p);
	show_scale(s->out, "tau_s", mob_tau_s(p), MOB_DIM_TIME, "eta z0/ks (the paper's ~37 us)");
	show_scale(s->out, "tau_b", mob_tau_b(p), MOB_DIM_TIME, "eta z0^3/kb (the paper's ~22 us)");
	show_scale(s->out, "tau_f", mob_bulk_times_of(p).tau_f, MOB_DIM_TIME, "rho R^2/eta, vorticity diffusion over R (model=unsteady)");
	show_scale(s->out, "tau_m", mob_bulk_times_of(p).tau_m, MOB_DIM_TIME, "R^2 (rho + 2 rhop)/(9 eta), mass with added mass over 6 pi eta R");
	fprintf(s->out, "notes:\n");
	if (mob_params_notes(p) & MOB_NOTE_BEYOND_VALIDATED)
		fprintf(s->out, "  R/z0 > 2/3: beyond the R/z0 = 100/153 the paper validated\n");
	else
		fprintf(s->out, "  R/z0 <= 2/3: within the range the paper validated against simulations\n");
	if (mob_params_notes(p) & MOB_NOTE_PERP_NOT_POSITIVE)
		fprintf(s->out, "  z0 <= 9R/8: the first-order perpendicular mobility is not positive\n");
	if (area_lost_with_ks(set))
		fprintf(s->out, "  ks = 0 with C = %g: ka = C ks = 0, no area resistance (give ka= to keep one)\n",
			set->C);
	show_validity(s->out, p);
}

static int cmd_show(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_set *set = mob_session_set(s);

	if (cl->n > 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[2].off,
				    cl->w[2].len, "usage: show [NAME]");
	if (cl->n == 2 && find_set_word(s, &cl->w[1], &set, e))
		return -1;
	show_set(s, set);
	return fflush(s->out) ? mob_error_set(e, MOB_ERR_IO, "cannot write") : 0;
}

static int cmd_sets(mob_session *s, mob_command_line *cl, mob_error *e)
{
	if (cl->n > 1)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[1].off,
				    cl->w[1].len, "usage: sets");
	for (int i = 0; i < s->nsets; i++)
		fprintf(s->out, "%c %s\n", i == s->cur ? '*' : ' ',
			s->sets[i].name);
	return 0;
}

static int cmd_drop(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_set *set;
	int i;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: drop NAME");
	if (find_set_word(s, &cl->w[1], &set, e))
		return -1;
	if (s->nsets == 1)
		return mob_args_bad_word(e, &cl->w[1], "cannot drop '%s', %s",
				"the only set");
	i = (int)(set - s->sets);
	memmove(&s->sets[i], &s->sets[i + 1],
		sizeof s->sets[0] * (size_t)(s->nsets - i - 1));
	s->nsets--;
	if (s->cur == i)
		s->cur = 0;
	else if (s->cur > i)
		s->cur--;
	return 0;
}

static int cmd_rename(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_set *set;

	if (cl->n != 3)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: rename OLD NEW");
	if (find_set_word(s, &cl->w[1], &set, e))
		return -1;
	if (!mob_set_name_ok(cl->w[2].text))
		return mob_args_bad_word(e, &cl->w[2], "bad set name '%s' (%s)",
				"a letter, then letters, digits, _ or -");
	if (mob_session_find(s, cl->w[2].text))
		return mob_args_bad_word(e, &cl->w[2], "set '%s' exists already (%s)",
				"choose another name");
	if (refuse_preset_name(&cl->w[2], e))
		return -1;
	snprintf(set->name, sizeof set->name, "%s", cl->w[2].text);
	return 0;
}

/* ---- session settings --------------------------------------------------- */

static int cmd_precision(mob_session *s, mob_command_line *cl, mob_error *e)
{
	long n;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: precision N (1..17)");
	if (mob_units_parse_count(cl->w[1].text, strlen(cl->w[1].text),
				  "precision", 17, &n, NULL))
		return mob_args_bad_word(e, &cl->w[1],
				"precision '%s' must be a whole number %s",
				"from 1 to 17");
	s->precision = (int)n;
	return 0;
}

/* format tsv|csv|column|auto; bare `format` says which one tables get. */
static int cmd_format(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_table_fmt f = s->table_format;
	char allowed[64];

	mob_table_fmt_list(allowed, sizeof allowed);
	if (cl->n == 1) {
		fprintf(s->out, "%s", mob_table_fmt_name(f));
		if (f == MOB_FMT_AUTO)
			fprintf(s->out, " (here %s: the output is %sa terminal)",
				mob_table_fmt_name(mob_table_fmt_resolve(f, s->out)),
				isatty(fileno(s->out)) ? "" : "not ");
		fputc('\n', s->out);
		return 0;
	}
	if (cl->n > 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[2].off,
				    cl->w[2].len, "usage: format [%s]", allowed);
	if (mob_table_fmt_parse(cl->w[1].text, &f))
		return mob_args_bad_word(e, &cl->w[1],
				"unknown table format '%s' (allowed: %s)",
				allowed);
	s->table_format = f;
	return 0;
}

static int cmd_time(mob_session *s, mob_command_line *cl, mob_error *e)
{
	if (cl->n != 2 || (strcmp(cl->w[1].text, "on") &&
			   strcmp(cl->w[1].text, "off")))
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: time on|off");
	s->time_on = !strcmp(cl->w[1].text, "on");
	return 0;
}

/* source FILE: FILE is relative to the sourcing script's directory (see
 * mob_session_path). */
static int cmd_source(mob_session *s, mob_command_line *cl, mob_error *e)
{
	char buf[PATH_MAX];
	const char *path;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: source FILE");
	if (s->depth >= MOB_MAX_DEPTH)
		return mob_args_bad_word(e, &cl->w[1],
				"cannot source '%s': %s",
				"nesting deeper than 16 (a script that sources itself?)");
	path = mob_session_path(s, cl->w[1].text, buf, sizeof buf, e);
	if (!path || mob_session_run_file(s, path, e)) {
		if (e->kind == MOB_ERR_IO) {
			e->has_pos = 1;
			e->off = cl->w[1].off;
			e->len = cl->w[1].len;
		} else {
			e->kind = MOB_ERR_NONE; /* reported inside */
		}
		return -1;
	}
	return 0;
}

/* Points e at word w (for I/O errors found below the command). */
static int at_word(mob_error *e, const mob_word *w)
{
	e->has_pos = 1;
	e->off = w->off;
	e->len = w->len;
	return -1;
}

static int cmd_save(mob_session *s, mob_command_line *cl, mob_error *e)
{
	char *tmp;
	FILE *f;
	int err;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: save FILE");
	f = mob_atomic_open(cl->w[1].text, &tmp);
	if (!f) {
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s': %s",
			      cl->w[1].text, strerror(errno));
		return at_word(e, &cl->w[1]);
	}
	if (mob_state_write(s, f)) {
		mob_atomic_abort(f, tmp);
		free(tmp);
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s'", cl->w[1].text);
		return at_word(e, &cl->w[1]);
	}
	if ((err = mob_atomic_commit(f, tmp)) != 0) {
		free(tmp);
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s': %s",
			      cl->w[1].text, strerror(err));
		return at_word(e, &cl->w[1]);
	}
	free(tmp);
	return 0;
}

/* record FILE: the state now, then every command that succeeds, each
 * flushed at once; record off: stop. */
static int cmd_record(mob_session *s, mob_command_line *cl, mob_error *e)
{
	FILE *f;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: record FILE | record off");
	if (!strcmp(cl->w[1].text, "off")) {
		if (s->record && fclose(s->record) != 0) {
			s->record = NULL;
			return mob_error_set(e, MOB_ERR_IO,
					     "cannot finish the record file");
		}
		s->record = NULL;
		return 0;
	}
	f = fopen(cl->w[1].text, "w");
	if (!f) {
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s': %s",
			      cl->w[1].text, strerror(errno));
		return at_word(e, &cl->w[1]);
	}
	if (mob_state_write(s, f) || fflush(f) != 0) {
		fclose(f);
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s'", cl->w[1].text);
		return at_word(e, &cl->w[1]);
	}
	if (s->record)
		fclose(s->record);
	s->record = f;
	s->record_depth = s->depth;
	return 0;
}

static int cmd_reset(mob_session *s, mob_command_line *cl, mob_error *e)
{
	if (cl->n != 1)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[1].off,
				    cl->w[1].len, "usage: reset");
	mob_state_reset(s);
	return 0;
}

static int cmd_quit(mob_session *s, mob_command_line *cl, mob_error *e)
{
	(void)cl;
	(void)e;
	s->quit = 1;
	return 0;
}

static int cmd_help(mob_session *s, mob_command_line *cl, mob_error *e);

/* ---- the table ---------------------------------------------------------- */

static const mob_option_spec bench_opts[] = {
	{ "scale", MOB_OPT_NUMBER, NULL, MOB_DIM_NONE, "1",
	  "multiply the number of points timed", 0 },
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};
/* The formats are bare words, documented (and completed) as options. */
static const mob_option_spec format_opts[] = {
	{ "tsv", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "'# name<TAB>...', '# units: s<TAB>m^2...', rows tab-separated", 0 },
	{ "csv", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "'name,...' (no #: pandas' header), '# units: s,m^2,...' (a comment to read_csv(comment='#') and gnuplot), rows comma-separated", 0 },
	{ "column", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "the tsv lines right-aligned in fixed widths (from the names, units and precision), two spaces apart", 0 },
	{ "auto", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "the default: column when tables go to a terminal, tsv to files and pipes", 0 },
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

static const mob_command commands[] = {
	{ "new", cmd_new, "new NAME [from SET|PRESET] [KEY=VALUE ...] [label=TEXT]",
	  "create a parameter set (default: the paper's red-blood-cell set) and make it current; NAME may not be a preset's; label= is its legend entry (markup, not copied from SET)",
	  NULL, "new z15 from rbc z0=1.5R label=\"z_0 = 1.5 R\"", 0 },
	{ "use", cmd_use, "use NAME", "make a set current", NULL, "use rbc", 0 },
	{ "set", cmd_set, "set KEY=VALUE ... | set NAME.KEY=VALUE ...",
	  "change parameters of the current (or the named) set; keys R z0 eta rho rhop T ks ka C kb K tension etas etaa ksexp ksw0, and label (the legend entry, markup; \"\" for the set's name)",
	  NULL, "set z0=2R ks=5uN/m kb=50kT", 0 },
	{ "show", cmd_show, "show [NAME]",
	  "print a set with units, derived scales, validity notes, and per model whether the first-order theory holds (the least Re mu/Re mu_bulk over all frequencies, par and perp) and what a point costs", NULL,
	  "show", 1 },
	{ "sets", cmd_sets, "sets", "list the sets, * marks the current one",
	  NULL, "sets", 1 },
	{ "drop", cmd_drop, "drop NAME", "delete a set", NULL, "drop guv1", 0 },
	{ "rename", cmd_rename, "rename OLD NEW",
	  "rename a set (NEW may not be a preset's name)", NULL,
	  "rename guv1 vesicle", 0 },
	/* the quantities and scan come here, from the quantity table */
	{ "plot", mob_figures_plot, "plot QUANTITY DIR [options of the quantity] [figure options] to FILE | plot scan QUANTITY DIR KEY=A..B [options] to FILE | plot data FILE [figure options] to FILE",
	  "draw a one-panel figure of a quantity (see help QUANTITY for its options; DIR is par or perp, coupling takes none), of a scan, or of data, to PNG, PDF or SVG",
	  NULL, "plot msd perp t=1us..1s ref=bulk,wall inset=alpha to msd.png", 0 },
	{ "scene", mob_figures_scene, "scene [rows=R] [cols=C] [size=WxH[in]] [dpi=N] [title=TEXT]",
	  "start a multi-panel figure (panels are filled row by row)", NULL,
	  "scene rows=2 cols=1 size=6x8in", 0 },
	{ "panel", mob_figures_panel, "panel QUANTITY DIR [options of the quantity] [figure options] | panel scan QUANTITY DIR KEY=A..B [options] | panel data FILE [figure options]",
	  "add the next panel to the scene", NULL,
	  "panel msd par ref=bulk,wall inset=alpha", 0 },
	{ "render", mob_figures_render, "render [backend=cairo|gnuplot] to FILE",
	  "draw the scene", NULL, "render to fig1.png", 0 },
	{ "estimate", mob_estimate_cmd, "estimate psd TRAJ [dt=..|fs=..] [using=COL] [blocks=N] [window=none|hann] [detrend] [sided=one|two] | estimate msd TRAJ [dt=..|fs=..] [using=COL] [lags=A..B] [n=N]",
	  "the blocked periodogram (columns f psd err n) or the time-averaged MSD (t msd err n) of a position trace TRAJ: columns t x (t evenly spaced), or x alone with dt= or fs=; in a script TRAJ is relative to it, as source",
	  NULL, "estimate psd trace.dat blocks=50 sided=one", 1 },
	{ "simulate", mob_simulate_cmd, "simulate DIR [trap] [dt=..] [n=..] [seed=..] [model=steady|unsteady]",
	  "an exact Gaussian sample path of the current set's theory, columns t x: the free particle (increments with the msd's covariance) or with trap the bead in the trap K (positions with the psd's covariance); circulant embedding (Davies-Harte), not an Euler scheme",
	  NULL, "simulate perp trap dt=10us n=100000 seed=7 > trace.dat", 1 },
	{ "fit", mob_fit_cmd, "fit psd|msd|friction DIR data=FILE free=KEY,.. [using=X:Y[:ERR]] [f=A..B|t=A..B] [blocks=N] [fs=F] [like=gamma|lsq] [sided=one|two] [as=NAME] | fit traj TRAJ DIR free=KEY,.. [trap] [dt=..|fs=..] [using=COL] [f=A..B] [as=NAME]",
	  "weighted nonlinear least squares of the theory to data from the current set (GSL trust region, positive keys in log), or with traj the Whittle likelihood of a trajectory's periodogram: a table param value stderr lo95 hi95 unit, then chi2, dof, support, correlations and warnings as # lines",
	  mob_fit_cmd_specs, "fit psd perp data=spec.dat free=ks,kb,K as=fitted", 1 },
	{ "verify", cmd_verify, "verify QUANTITY DIR [range and options as the quantity]",
	  "recompute every column of a table from the raw parameters in Arb ball arithmetic and print each one's observed error next to its estimate (DIR is par or perp, coupling takes none); without n= a sample of 21 points of the range, 3 for msd and vacf at order=exact (the solver's reference route at ~2000 frequencies a point)",
	  NULL, "verify mobility perp f=1..1e9 n=10", 1 },
	{ "bench", cmd_bench, "bench [scale=S]",
	  "time each method and measure its error against Arb in the same run",
	  bench_opts, "bench", 1 },
	{ "precision", cmd_precision, "precision N",
	  "significant digits in tables (1..17; 17 round-trips doubles)", NULL,
	  "precision 17", 0 },
	{ "format", cmd_format, "format [tsv|csv|column|auto]",
	  "how tables are laid out (bare: show it); every table has a names line, then '# units: ...' with a token per column (1: dimensionless, -: text; err has the unit of the value it bounds: total, msd, vacf, psd, td or alpha)",
	  format_opts, "format csv", 0 },
	{ "time", cmd_time, "time on|off",
	  "after each command print its wall time, its CPU time (all threads) and largest error estimate",
	  NULL, "time on", 0 },
	{ "source", cmd_source, "source FILE",
	  "run a script (nests up to 16 deep); in a script FILE is relative to that script's directory (then to the current one), typed it is relative to the current directory",
	  NULL, "source fig1.mob", 0 },
	{ "save", cmd_save, "save FILE",
	  "write the whole session as a script, atomically: precision, time, output, the sets, the scene being built, the current set",
	  NULL, "save session.mob", 0 },
	{ "record", cmd_record, "record FILE | record off",
	  "write the session's state to FILE (as save), then append every command that succeeds, output included",
	  NULL, "record fig.mob", 0 },
	{ "reset", cmd_reset, "reset",
	  "back to a new session's state: the set rbc only, default settings, no scene (output stays)",
	  NULL, "reset", 0 },
	{ "output", NULL, "output FILE | output -",
	  "send tables to FILE (written as they come and flushed after each command, so `tail -f` follows it; a failed command's part is taken out), or back to standard output",
	  NULL, "output tables.dat", 0 },
	{ "help", cmd_help, "help [COMMAND]", "list commands, or explain one",
	  NULL, "help msd", 1 },
	{ "quit", cmd_quit, "quit", "leave mobsh (also: exit, Ctrl-D)", NULL,
	  "quit", 0 },
	{ "exit", cmd_quit, "exit", "leave mobsh", NULL, "exit", 0 },
};

/* The command table: the fixed commands with, after `rename`, one
 * command per quantity that has one and `scan`, their usage and options
 * built from the quantity table once. */
#define NFIXED (sizeof commands / sizeof commands[0])
#define NQCMDS (MOB_Q_COUNT_ + 1)

typedef struct built_table {
	mob_command cmd[NFIXED + NQCMDS];
	int n;
	mob_qspecs specs[NQCMDS];
	mob_option_spec panel[48];
	char usage[NQCMDS][240], help[160];
} built_table;

static built_table built; /* constant once made: the same every time */

/* "msd DIR [t=A..B] [n=N] [lin] [bending=exact|fit]" from the specs (no
 * DIR for a quantity of one component). */
static void quantity_usage(const char *head, int no_dir,
			   const mob_qspecs *qs, char *buf, size_t n)
{
	size_t used = (size_t)snprintf(buf, n, "%s%s", head,
				       no_dir ? "" : " DIR");
	int axes = 0;

	for (const mob_option_spec *o = qs->spec; o->key && used < n; o++) {
		char v[64];

		mob_option_value_text(o, v, sizeof v);
		if (o->kind == MOB_OPT_RANGE) {
			used += (size_t)snprintf(buf + used, n - used, "%s%s=%s",
						 axes ? "|" : " [", o->key,
						 axes ? "" : v);
			axes++;
			if (!o[1].key || o[1].kind != MOB_OPT_RANGE)
				used += (size_t)snprintf(buf + used, n - used, "]");
		} else if (o->kind == MOB_OPT_PARAM_RANGE) {
			used += (size_t)snprintf(buf + used, n - used, " KEY=A..B");
		} else if (o->kind == MOB_OPT_BARE) {
			used += (size_t)snprintf(buf + used, n - used, " [%s]", o->key);
		} else {
			used += (size_t)snprintf(buf + used, n - used, " [%s=%s]",
						 o->key, v);
		}
	}
}

static void add_quantity_commands(built_table *t)
{
	int nq, k = 0;
	const mob_quantity_desc *q = mob_quantity_table(&nq), *scan = NULL;
	char names[120];

	for (int i = 0; i < nq; i++) {
		if (!(q[i].uses & MOB_QUSE_TABLE))
			continue;
		if (!scan && (q[i].uses & MOB_QUSE_SCAN))
			scan = &q[i];
		mob_args_quantity_specs(&q[i], 0, &t->specs[k]);
		quantity_usage(q[i].name, q[i].no_dir, &t->specs[k], t->usage[k],
			       sizeof t->usage[k]);
		t->cmd[t->n++] = (mob_command){ q[i].name, cmd_quantity, t->usage[k],
				    q[i].summary, t->specs[k].spec,
				    q[i].example, 1 };
		k++;
	}
	if (!scan)
		return;
	mob_quantity_names(MOB_QUSE_SCAN, names, sizeof names);
	for (char *c = names; (c = strstr(c, ", ")); )
		memmove(c + 1, c + 2, strlen(c + 2) + 1), *c = '|';
	mob_args_quantity_specs(scan, 1, &t->specs[k]);
	quantity_usage(names, 0, &t->specs[k], t->usage[k] + 5,
		       sizeof t->usage[k] - 5);
	memcpy(t->usage[k], "scan ", 5);
	t->cmd[t->n++] = (mob_command){ "scan", cmd_scan, t->usage[k],
		"a derived quantity over a parameter range (parallel over the cores)",
		t->specs[k].spec, "scan minalpha perp z0=1.5R..20R n=40", 1 };
}

/* The figure options that panel takes, into out (NULL-key ended). */
static const mob_option_spec *panel_specs(mob_option_spec *out, size_t max)
{
	size_t k = 0;

	for (const mob_option_spec *o = mob_figures_plot_specs();
	     o->key && k + 1 < max; o++)
		if (mob_figures_panel_takes(o))
			out[k++] = *o;
	out[k].key = NULL;
	return out;
}

const mob_command *mob_command_table(int *n)
{
	if (!built.n) {
		for (size_t i = 0; i < NFIXED; i++) {
			built.cmd[built.n++] = commands[i];
			if (!strcmp(commands[i].name, "plot"))
				built.cmd[built.n - 1].options =
					mob_figures_plot_specs();
			if (!strcmp(commands[i].name, "panel"))
				built.cmd[built.n - 1].options =
					panel_specs(built.panel,
						    sizeof built.panel /
							    sizeof built.panel[0]);
			if (!strcmp(commands[i].name, "estimate"))
				built.cmd[built.n - 1].options =
					mob_estimate_cmd_specs();
			if (!strcmp(commands[i].name, "simulate"))
				built.cmd[built.n - 1].options =
					mob_simulate_cmd_specs();
			if (!strcmp(commands[i].name, "rename"))
				add_quantity_commands(&built);
		}
	}
	*n = built.n;
	return built.cmd;
}

const mob_command *mob_command_find(const char *name)
{
	int n;
	const mob_command *t = mob_command_table(&n);

	for (int i = 0; i < n; i++)
		if (!strcmp(t[i].name, name))
			return &t[i];
	return NULL;
}

/* One option as help shows it: "model=steady|unsteady". */
static void option_usage(const mob_option_spec *o, char *buf, size_t n)
{
	char v[96];

	mob_option_value_text(o, v, sizeof v);
	if (o->kind == MOB_OPT_BARE)
		snprintf(buf, n, "%s", o->key);
	else
		snprintf(buf, n, "%s=%s", o->key, v);
}

/* The values of a y=COLUMN option: per quantity a figure draws (or
 * scans), its columns, "msd: t, msd, delta, ..." into buf. */
static void column_values(const mob_quantity_desc *qd, char *buf, size_t n)
{
	size_t used = (size_t)snprintf(buf, n, "%s%s: ",
				       qd->uses & MOB_QUSE_PLOT ? "" : "scan ",
				       qd->name);

	if (used < n)
		mob_quantity_column_names(qd, ", ", buf + used, n - used);
}

static int figure_quantity(const mob_quantity_desc *qd)
{
	return (qd->uses & (MOB_QUSE_PLOT | MOB_QUSE_SCAN)) != 0;
}

static int cmd_help(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_command *c;
	const mob_quantity_desc *q;
	int nq;

	if (cl->n == 1) {
		int n;
		const mob_command *t = mob_command_table(&n);

		for (int i = 0; i < n; i++)
			fprintf(s->out, "  %-10s %s\n", t[i].name, t[i].help);
		fprintf(s->out, "help COMMAND gives its usage, options and an example.\n");
		return 0;
	}
	c = mob_command_find(cl->w[1].text);
	if (!c)
		return mob_args_bad_word(e, &cl->w[1], "no command '%s' (%s)",
				"see `help`");
	q = mob_quantity_table(&nq);
	fprintf(s->out, "usage: %s\n  %s\n", c->usage, c->help);
	if (c->options) {
		fprintf(s->out, "options:\n");
		for (const mob_option_spec *o = c->options; o->key; o++) {
			char u[128];

			option_usage(o, u, sizeof u);
			fprintf(s->out, "  %-22s %-14s %s\n", u,
				o->def[0] ? o->def : "-", o->doc);
			for (int i = 0; o->kind == MOB_OPT_COLUMN && i < nq; i++) {
				char v[240];

				if (!figure_quantity(&q[i]))
					continue;
				column_values(&q[i], v, sizeof v);
				fprintf(s->out, "      %s\n", v);
			}
		}
	}
	fprintf(s->out, "example:\n  %s\n", c->example);
	return 0;
}

/* roff needs backslashes and leading dots escaped. */
static void roff_text(FILE *out, const char *s)
{
	if (*s == '.' || *s == '\'')
		fputs("\\&", out);
	for (; *s; s++) {
		if (*s == '\\')
			fputs("\\e", out);
		else if (*s == '-')
			fputs("\\-", out);
		else
			fputc(*s, out);
	}
}

/* The columns y=COLUMN takes, one quantity a line. */
static void man_column_values(FILE *out)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);

	for (int i = 0; i < nq; i++) {
		char v[240];

		if (!figure_quantity(&q[i]))
			continue;
		column_values(&q[i], v, sizeof v);
		fputs(".br\n\\ \\ ", out);
		roff_text(out, v);
		fputc('\n', out);
	}
}

void mob_commands_write_man(FILE *out)
{
	int n;
	const mob_command *t = mob_command_table(&n);

	for (int i = 0; i < n; i++) {
		const mob_command *c = &t[i];

		fputs(".TP\n.B ", out);
		roff_text(out, c->usage);
		fputc('\n', out);
		roff_text(out, c->help);
		fputs(".\n", out);
		if (c->options) {
			for (const mob_option_spec *o = c->options; o->key; o++) {
				char u[128];

				option_usage(o, u, sizeof u);
				fputs(".br\n\\fB", out);
				roff_text(out, u);
				fputs("\\fR ", out);
				if (o->def[0]) {
					fputs("(default ", out);
					roff_text(out, o->def);
					fputs(") ", out);
				}
				roff_text(out, o->doc);
				fputc('\n', out);
				if (o->kind == MOB_OPT_COLUMN)
					man_column_values(out);
			}
		}
		fputs(".br\nExample: \\fB", out);
		roff_text(out, c->example);
		fputs("\\fR\n", out);
	}
}
