/* commands.c - the command table and its handlers.  Handlers parse their
 * words, build a request and hand it to the scene layer; they do no
 * numerics themselves. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include "bench.h"
#include "commands.h"
#include "datafile.h"
#include "figure.h"
#include "model.h"
#include "scene.h"
#include "series.h"
#include "state.h"
#include "table.h"
#include "units.h"
#include "verify.h"

#define MOB_MAX_ROWS 100000000L /* rows of one table (they stream) */
#define MOB_MAX_SCAN 100000L    /* points of one scan (each is a solve) */

/* ---- words ------------------------------------------------------------ */

/* Length of the key of a key=value word. */
static size_t key_len(const mob_word *w)
{
	return (size_t)(w->value - 1 - w->text);
}

static int key_is(const mob_word *w, const char *key)
{
	return w->value && key_len(w) == strlen(key) &&
	       !strncmp(w->text, key, key_len(w));
}

static int bad_word(mob_error *e, const mob_word *w, const char *fmt,
		    const char *allowed)
{
	return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len, fmt, w->text,
			    allowed);
}

/* The line offset of the value of w, for carets. */
static void value_error(mob_error *e, const mob_word *w, size_t off,
			size_t len, const char *msg)
{
	mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off, len, "%s in %s",
		     msg, w->text);
}

static mob_units_spec spec_for(mob_session *s, const char *key, mob_dim dim,
			       int allow_inf)
{
	mob_set *set = mob_session_set(s);
	mob_units_spec spec = { dim, key, allow_inf, set->p.T, set->p.R };

	return spec;
}

/* Parses text (a part of w's value at offset off) in the given dimension. */
static int parse_number(mob_session *s, const mob_word *w, const char *text,
			size_t len, size_t off, mob_dim dim, int allow_inf,
			double *v, mob_error *e)
{
	char key[32];
	mob_units_error ue;
	mob_units_spec spec;

	snprintf(key, sizeof key, "%.*s", (int)key_len(w), w->text);
	spec = spec_for(s, key, dim, allow_inf);
	if (mob_units_parse(text, len, &spec, v, &ue)) {
		value_error(e, w, off + ue.off, ue.len, ue.msg);
		return -1;
	}
	return 0;
}

/* A range value `A..B` or a single value `A`. */
static int parse_range(mob_session *s, const mob_word *w, mob_dim dim,
		       mob_range *r, int *is_range, mob_error *e)
{
	const char *v = w->value, *dots = strstr(v, "..");

	*is_range = dots != NULL;
	if (!dots) {
		if (parse_number(s, w, v, strlen(v), 0, dim, 0, &r->lo, e))
			return -1;
		r->hi = r->lo;
		return 0;
	}
	if (parse_number(s, w, v, (size_t)(dots - v), 0, dim, 0, &r->lo, e) ||
	    parse_number(s, w, dots + 2, strlen(dots + 2),
			 (size_t)(dots + 2 - v), dim, 0, &r->hi, e))
		return -1;
	return 0;
}

static int parse_dir(const mob_word *w, mob_dir *dir, mob_error *e)
{
	if (!strcmp(w->text, "par"))
		*dir = MOB_PAR;
	else if (!strcmp(w->text, "perp"))
		*dir = MOB_PERP;
	else
		return bad_word(e, w, "unknown direction '%s' (allowed: %s)",
				"par, perp");
	return 0;
}

static int parse_choice(const mob_word *w, const char *const *choices,
			int *out, const char *allowed, mob_error *e)
{
	for (int i = 0; choices[i]; i++) {
		if (!strcmp(w->value, choices[i])) {
			*out = i;
			return 0;
		}
	}
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
			    strlen(w->value),
			    "unknown value '%s' in %s (allowed: %s)", w->value,
			    w->text, allowed);
}

/* ---- quantity requests -------------------------------------------------- */

/* One range key a quantity accepts. */
typedef struct axis_key {
	const char *key;
	mob_xaxis axis;
	mob_dim dim;
} axis_key;

static const axis_key freq_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ },
	{ "beta", MOB_AX_BETA, MOB_DIM_NONE },
	{ "betab", MOB_AX_BETAB, MOB_DIM_NONE },
	{ NULL, 0, 0 }
};
static const axis_key psd_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ },
	{ NULL, 0, 0 }
};
static const axis_key time_axes[] = {
	{ "t", MOB_AX_T, MOB_DIM_TIME },
	{ NULL, 0, 0 }
};
static const axis_key no_axes[] = { { NULL, 0, 0 } };

/* What a quantity command accepts, and its default range. */
typedef struct quantity_info {
	mob_quantity q;
	const axis_key *axes;
	mob_range def;
	int has_model, has_bending, has_K;
} quantity_info;

static const quantity_info quantities[] = {
	{ MOB_Q_MOBILITY, freq_axes, { 1, 1e8, 81, 0 }, 1, 0, 0 },
	{ MOB_Q_MSD, time_axes, { 1e-7, 10, 81, 0 }, 1, 1, 0 },
	{ MOB_Q_VACF, time_axes, { 1e-7, 0.1, 61, 0 }, 0, 1, 0 },
	{ MOB_Q_PSD, psd_axes, { 1, 1e6, 61, 0 }, 1, 0, 1 },
	{ MOB_Q_TD, no_axes, { 0, 0, 1, 0 }, 1, 1, 0 },
	{ MOB_Q_MINALPHA, no_axes, { 0, 0, 1, 0 }, 1, 1, 0 },
};

static const char *const model_names[] = { "steady", "unsteady", NULL };
static const char *const bending_names[] = { "exact", "fit", NULL };

/* Scan setters: one per parameter (C keeps ka = C ks). */
static void scan_R(mob_params *p, double v) { p->R = v; }
static void scan_z0(mob_params *p, double v) { p->z0 = v; }
static void scan_eta(mob_params *p, double v) { p->eta = v; }
static void scan_rho(mob_params *p, double v) { p->rho = v; }
static void scan_T(mob_params *p, double v) { p->T = v; }
static void scan_ks(mob_params *p, double v) { double C = p->ka / p->ks; p->ks = v; if (isfinite(C)) p->ka = C * v; }
static void scan_ka(mob_params *p, double v) { p->ka = v; }
static void scan_C(mob_params *p, double v) { p->ka = v * p->ks; }
static void scan_kb(mob_params *p, double v) { p->kb = v; }
static void scan_K(mob_params *p, double v) { p->K = v; }

static const mob_scan_key scan_keys[] = {
	{ "R", scan_R }, { "z0", scan_z0 }, { "eta", scan_eta },
	{ "rho", scan_rho }, { "T", scan_T }, { "ks", scan_ks },
	{ "ka", scan_ka }, { "C", scan_C }, { "kb", scan_kb }, { "K", scan_K },
};

static const mob_scan_key *scan_key_find(const mob_word *w)
{
	for (size_t i = 0; i < sizeof scan_keys / sizeof scan_keys[0]; i++)
		if (key_is(w, scan_keys[i].name))
			return &scan_keys[i];
	return NULL;
}

static const axis_key *axis_find(const axis_key *axes, const mob_word *w)
{
	for (; axes->key; axes++)
		if (key_is(w, axes->key))
			return axes;
	return NULL;
}

/* Parsed options of a quantity or scan command. */
typedef struct qparse {
	mob_request rq;
	const mob_word *range_word, *n_word;
	int is_range, n_given, lin_given;
	long max_rows;
} qparse;

static int check_range(const qparse *qp, mob_error *e)
{
	const mob_range *r = &qp->rq.range;
	const mob_word *w = qp->range_word;

	if (qp->n_given && w && !qp->is_range && r->n > 1)
		return mob_error_at(e, MOB_ERR_COMMAND, qp->n_word->off,
				    qp->n_word->len,
				    "%s needs a range A..B for more than one point",
				    qp->n_word->text);
	if (!w)
		return 0;
	if (!r->lin && (!(r->lo > 0) || !(r->hi > 0)))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: a log-spaced range needs values > 0 (use lin for a linear one from 0)",
				    w->text);
	if (r->lin && (!(r->lo >= 0) || !(r->hi >= 0)))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: values must be >= 0", w->text);
	if (qp->rq.axis == MOB_AX_T && !(r->lo > 0 && r->hi > 0))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: times must be > 0", w->text);
	return 0;
}

/* An option common to quantity commands (model, bending, K, n, lin). */
static int parse_common(mob_session *s, const quantity_info *qi,
			const mob_word *w, qparse *qp, mob_error *e)
{
	int choice;

	if (!w->value && (!strcmp(w->text, "lin") || !strcmp(w->text, "log"))) {
		qp->rq.range.lin = !strcmp(w->text, "lin");
		qp->lin_given = 1;
		return 0;
	}
	if (key_is(w, "n")) {
		if (mob_units_parse_count(w->value, strlen(w->value), "n",
					  qp->max_rows, &qp->rq.range.n, NULL)) {
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "n = %s must be a whole number from 1 to %ld",
					    w->value, qp->max_rows);
		}
		qp->n_given = 1;
		qp->n_word = w;
		return 0;
	}
	if (qi->has_model && key_is(w, "model")) {
		if (parse_choice(w, model_names, &choice, "steady, unsteady", e))
			return -1;
		qp->rq.model = (mob_model_kind)choice;
		return 0;
	}
	if (qi->has_bending && key_is(w, "bending")) {
		if (parse_choice(w, bending_names, &choice, "exact, fit", e))
			return -1;
		qp->rq.bending = (mob_bending_kind)choice;
		return 0;
	}
	if (qi->has_K && key_is(w, "K"))
		return parse_number(s, w, w->value, strlen(w->value), 0,
				    MOB_DIM_TENSION, 0, &qp->rq.K, e);
	return 1; /* not a common option */
}

/* Allowed option keys of a quantity, for messages. */
static void allowed_keys(const quantity_info *qi, int scan, char *buf,
			 size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (const axis_key *a = qi->axes; a->key && !scan; a++)
		used += (size_t)snprintf(buf + used, n - used, "%s=, ", a->key);
	if (scan)
		used += (size_t)snprintf(buf + used, n - used, "a parameter=A..B, ");
	used += (size_t)snprintf(buf + used, n - used, "n=");
	if (qi->has_model)
		used += (size_t)snprintf(buf + used, n - used, ", model=");
	if (qi->has_bending)
		used += (size_t)snprintf(buf + used, n - used, ", bending=");
	if (qi->has_K)
		snprintf(buf + used, n - used, ", K=");
}

static int parse_options(mob_session *s, mob_command_line *cl, int first,
			 const quantity_info *qi, int scan, qparse *qp,
			 mob_error *e)
{
	char allowed[160];

	for (int i = first; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];
		const axis_key *ax = scan ? NULL : axis_find(qi->axes, w);
		int r;

		if (ax || (scan && w->value && scan_key_find(w))) {
			mob_dim dim = ax ? ax->dim : MOB_DIM_NONE;

			if (qp->range_word)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "%s: only one range may be given (already %s)",
						    w->text, qp->range_word->text);
			if (scan) {
				const mob_param_info *pi =
					mob_param_find(w->text, key_len(w));

				qp->rq.scan = scan_key_find(w);
				dim = pi->dim;
			} else {
				qp->rq.axis = ax->axis;
			}
			qp->range_word = w;
			if (parse_range(s, w, dim, &qp->rq.range, &qp->is_range,
					e))
				return -1;
			continue;
		}
		r = parse_common(s, qi, w, qp, e);
		if (r <= 0) {
			if (r < 0)
				return -1;
			continue;
		}
		allowed_keys(qi, scan, allowed, sizeof allowed);
		return bad_word(e, w, w->value ? "unknown option '%s' (allowed: %s)"
					       : "unexpected word '%s' (allowed: %s)",
				allowed);
	}
	return 0;
}

/* Fills qp from words[first..] with the quantity's defaults. */
static int parse_quantity(mob_session *s, mob_command_line *cl, int first,
			  const quantity_info *qi, int scan, qparse *qp,
			  mob_error *e)
{
	mob_range given;

	memset(qp, 0, sizeof *qp);
	qp->rq.q = qi->q;
	qp->rq.axis = qi->axes[0].key ? qi->axes[0].axis : MOB_AX_NONE;
	qp->rq.range = qi->def;
	qp->rq.K = mob_session_set(s)->p.K;
	qp->max_rows = scan ? MOB_MAX_SCAN : MOB_MAX_ROWS;
	if (first >= cl->n)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "%s needs a direction (par or perp)",
				    cl->w[0].text);
	if (parse_dir(&cl->w[first], &qp->rq.dir, e))
		return -1;
	given = qp->rq.range;
	if (parse_options(s, cl, first + 1, qi, scan, qp, e))
		return -1;
	if (qp->range_word && !qp->is_range && !qp->n_given)
		qp->rq.range.n = 1;
	if (scan && !qp->range_word)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[first].off + cl->w[first].len -
					    cl->w[0].off,
				    "scan needs a parameter range, e.g. z0=1.5R..20R");
	if (!qp->range_word && qp->lin_given)
		qp->rq.range.lin = given.lin || qp->rq.range.lin;
	return check_range(qp, e);
}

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

/* Prints the set's validity warnings once. */
static void warn_once(mob_session *s, mob_set *set)
{
	const mob_params *p = &set->p;

	if (set->warned)
		return;
	set->warned = 1;
	if (mob_params_beyond_validated(p))
		fprintf(s->msg,
			"warning: set %s: R/z0 = %.4g exceeds 2/3, beyond the R/z0 = 100/153 the paper validated\n",
			set->name, mob_ratio(p));
	if (1 + mob_wall_coefficient(MOB_PERP) * mob_ratio(p) <= 0)
		fprintf(s->msg,
			"warning: set %s: z0 <= 9R/8, the first-order theory gives a non-positive perpendicular mobility\n",
			set->name);
}

static const char *axis_unit(mob_xaxis a)
{
	switch (a) {
	case MOB_AX_F: return "Hz";
	case MOB_AX_OMEGA: return "rad/s";
	case MOB_AX_T: return "s";
	default: return "";
	}
}

static int run_request(mob_session *s, const mob_request *rq, mob_error *e)
{
	const char *names[MOB_MAX_COLUMNS];
	mob_set *set = mob_session_set(s);
	int ncol = mob_series_columns(rq, names), status;
	int tty = isatty(STDERR_FILENO) && rq->range.n > 1 &&
		  (rq->scan || rq->range.n > 100000);
	table_sink sink;
	mob_series_failure fail = { 0, 0, 0 };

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
	warn_once(s, set);
	mob_table_begin(&sink.table, s->out, s->precision, names, ncol,
			s->tables++ == 0);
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
		char x[64];

		mob_table_format(x, sizeof x, fail.x, 6);
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "the computation failed at row %ld (%s%s%s): %s",
				     fail.row + 1,
				     rq->scan ? rq->scan->name : "x", " = ", x,
				     gsl_strerror(fail.status));
	}
	(void)axis_unit;
	return fflush(s->out) ? mob_error_set(e, MOB_ERR_IO,
					       "cannot write the table")
			      : 0;
}

static const quantity_info *quantity_of(mob_quantity q)
{
	for (size_t i = 0; i < sizeof quantities / sizeof quantities[0]; i++)
		if (quantities[i].q == q)
			return &quantities[i];
	return NULL;
}

static int run_quantity(mob_session *s, mob_command_line *cl, mob_error *e,
			mob_quantity q)
{
	qparse qp;

	if (parse_quantity(s, cl, 1, quantity_of(q), 0, &qp, e))
		return -1;
	return run_request(s, &qp.rq, e);
}

static int cmd_mobility(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_MOBILITY);
}

static int cmd_msd(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_MSD);
}

static int cmd_vacf(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_VACF);
}

static int cmd_psd(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_PSD);
}

static int cmd_td(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_TD);
}

static int cmd_minalpha(mob_session *s, mob_command_line *cl, mob_error *e)
{
	return run_quantity(s, cl, e, MOB_Q_MINALPHA);
}

static int cmd_scan(mob_session *s, mob_command_line *cl, mob_error *e)
{
	qparse qp;
	const quantity_info *qi;

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "scan needs a quantity (td, minalpha)");
	if (!strcmp(cl->w[1].text, "td"))
		qi = quantity_of(MOB_Q_TD);
	else if (!strcmp(cl->w[1].text, "minalpha"))
		qi = quantity_of(MOB_Q_MINALPHA);
	else
		return bad_word(e, &cl->w[1],
				"scan cannot derive '%s' (allowed: %s)",
				"td, minalpha");
	if (parse_quantity(s, cl, 2, qi, 1, &qp, e))
		return -1;
	return run_request(s, &qp.rq, e);
}

/* verify QUANTITY ...: the same syntax as the quantity command. */
static int cmd_verify(mob_session *s, mob_command_line *cl, mob_error *e)
{
	static const struct { const char *name; mob_quantity q; } vq[] = {
		{ "mobility", MOB_Q_MOBILITY }, { "msd", MOB_Q_MSD },
		{ "vacf", MOB_Q_VACF }, { "psd", MOB_Q_PSD },
	};
	mob_verify_summary sum;
	qparse qp;
	size_t i;

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "verify needs a quantity (mobility, msd, vacf, psd)");
	for (i = 0; i < sizeof vq / sizeof vq[0]; i++)
		if (!strcmp(cl->w[1].text, vq[i].name))
			break;
	if (i == sizeof vq / sizeof vq[0])
		return bad_word(e, &cl->w[1],
				"verify cannot check '%s' (allowed: %s)",
				"mobility, msd, vacf, psd");
	if (parse_quantity(s, cl, 2, quantity_of(vq[i].q), 0, &qp, e))
		return -1;
	if (!qp.n_given && qp.rq.range.n > 21)
		qp.rq.range.n = 21; /* Arb is slow: a sample unless asked */
	warn_once(s, mob_session_set(s));
	if (mob_verify_run(&mob_session_set(s)->p, &qp.rq, s->out,
			   s->precision, s->tables++ == 0, s->cancel, &sum))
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

		if (key_is(w, "scale")) {
			char *end;

			scale = strtod(w->value, &end);
			if (*end || !(scale > 0 && scale <= 100))
				return mob_error_at(e, MOB_ERR_COMMAND,
						    w->value_off,
						    strlen(w->value),
						    "scale = %s must be a number in (0, 100]",
						    w->value);
		} else {
			return bad_word(e, w, "unknown option '%s' (allowed: %s)",
					"scale=");
		}
	}
	if (mob_bench_run(s->out, s->precision, s->tables++ == 0, scale))
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "bench: a computation failed");
	return 0;
}

/* ---- sets --------------------------------------------------------------- */

/* Applies key=value words[first..] to a copy of set; commits only when
 * all are valid.  NAME.KEY= addresses another set. */
static int apply_assignments(mob_session *s, mob_command_line *cl, int first,
			     mob_set *target, mob_error *e)
{
	mob_set copy = *target;
	const mob_word *by_param[16] = { 0 };
	const char *which;
	int n;
	const mob_param_info *table = mob_param_table(&n);

	for (int i = first; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];
		const mob_param_info *pi;
		double v;

		if (!w->value)
			return bad_word(e, w,
					"expected KEY=VALUE, got '%s' (keys: %s)",
					"R z0 eta rho T ks ka C kb K");
		pi = mob_param_find(w->text, key_len(w));
		if (!pi)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off,
					    key_len(w),
					    "unknown parameter '%.*s' (allowed: R z0 eta rho T ks ka C kb K)",
					    (int)key_len(w), w->text);
		if (parse_number(s, w, w->value, strlen(w->value), 0, pi->dim,
				 pi->allow_inf, &v, e))
			return -1;
		mob_set_assign(&copy, pi, v);
		by_param[pi - table] = w;
	}
	if (mob_set_check(&copy, e, &which)) {
		const mob_param_info *pi = mob_param_find(which, strlen(which));
		const mob_word *w = pi ? by_param[pi - table] : NULL;

		if (!w && !strcmp(which, "ka"))
			w = by_param[mob_param_find("C", 1) - table];
		if (!w && !strcmp(which, "z0"))
			w = by_param[mob_param_find("R", 1) - table];
		if (w) {
			e->has_pos = 1;
			e->off = w->off;
			e->len = w->len;
		}
		return -1;
	}
	copy.warned = 0;
	*target = copy;
	return 0;
}

static int cmd_new(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_preset *preset = NULL;
	mob_set fresh;
	int first = 2;

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "new needs a set name");
	if (!mob_set_name_ok(cl->w[1].text))
		return bad_word(e, &cl->w[1],
				"bad set name '%s' (%s)",
				"a letter, then letters, digits, _ or -, at most 31");
	if (mob_session_find(s, cl->w[1].text))
		return bad_word(e, &cl->w[1], "set '%s' exists already (%s)",
				"use it, or drop it first");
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
		} else if (preset) {
			mob_set_init(&fresh, cl->w[1].text, preset);
		} else {
			return bad_word(e, &cl->w[3],
					"no set or preset named '%s' (presets: %s)",
					"rbc, guv, wall");
		}
		first = 4;
	}
	s->sets[s->nsets] = fresh;
	if (apply_assignments(s, cl, first, &s->sets[s->nsets], e))
		return -1;
	s->cur = s->nsets++;
	return 0;
}

static int find_set_word(mob_session *s, const mob_word *w, mob_set **set,
			 mob_error *e)
{
	*set = mob_session_find(s, w->text);
	if (!*set)
		return bad_word(e, w, "no set named '%s' (%s)",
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
				    "usage: set KEY=VALUE ... (keys: R z0 eta rho T ks ka C kb K)");
	for (int i = 1; i < cl->n; i++) {
		mob_word *w = &cl->w[i];
		const char *dot = w->value ? memchr(w->text, '.', key_len(w))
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
	return apply_assignments(s, cl, 1, target, e);
}

static void show_line(FILE *out, const char *name, const char *value,
		      const char *help)
{
	fprintf(out, "  %-6s = %-22s %s\n", name, value, help);
}

static void show_scale(FILE *out, const char *name, double v, mob_dim dim,
		       const char *help)
{
	char buf[MOB_UNITS_FMT_MAX];

	mob_units_format(buf, sizeof buf, v, dim, 4, 0, 0);
	show_line(out, name, buf, help);
}

static void show_set(mob_session *s, const mob_set *set)
{
	const mob_params *p = &set->p;
	const mob_preset *pr = mob_preset_find(set->preset);
	char buf[MOB_UNITS_FMT_MAX];
	int n;
	const mob_param_info *table = mob_param_table(&n);

	fprintf(s->out, "set %s%s (from preset %s: %s)\n", set->name,
		set == mob_session_set(s) ? " [current]" : "", set->preset,
		pr ? pr->source : "?");
	for (int i = 0; i < n; i++) {
		mob_units_format(buf, sizeof buf, mob_set_value(set, &table[i]),
				 table[i].dim, 6,
				 table[i].dim == MOB_DIM_ENERGY ? MOB_UNITS_KT : 0,
				 p->T);
		show_line(s->out, table[i].name, buf, table[i].help);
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
	show_scale(s->out, "tau_s", mob_tau_s(p), MOB_DIM_TIME, "eta z0/ks (the paper's ~37 us)");
	show_scale(s->out, "tau_b", mob_tau_b(p), MOB_DIM_TIME, "eta z0^3/kb (the paper's ~22 us)");
	fprintf(s->out, "notes:\n");
	if (mob_params_beyond_validated(p))
		fprintf(s->out, "  R/z0 > 2/3: beyond the R/z0 = 100/153 the paper validated\n");
	else
		fprintf(s->out, "  R/z0 <= 2/3: within the range the paper validated against simulations\n");
	if (1 + mob_wall_coefficient(MOB_PERP) * mob_ratio(p) <= 0)
		fprintf(s->out, "  z0 <= 9R/8: the first-order perpendicular mobility is not positive\n");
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
		return bad_word(e, &cl->w[1], "cannot drop '%s', %s",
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
		return bad_word(e, &cl->w[2], "bad set name '%s' (%s)",
				"a letter, then letters, digits, _ or -");
	if (mob_session_find(s, cl->w[2].text))
		return bad_word(e, &cl->w[2], "set '%s' exists already (%s)",
				"choose another name");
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
		return bad_word(e, &cl->w[1],
				"precision '%s' must be a whole number %s",
				"from 1 to 17");
	s->precision = (int)n;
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

static int cmd_source(mob_session *s, mob_command_line *cl, mob_error *e)
{
	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: source FILE");
	if (s->depth >= MOB_MAX_DEPTH)
		return bad_word(e, &cl->w[1],
				"cannot source '%s': %s",
				"nesting deeper than 16 (a script that sources itself?)");
	if (mob_session_run_file(s, cl->w[1].text, e)) {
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

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: save FILE");
	f = mob_atomic_open(cl->w[1].text, &tmp, e);
	if (!f)
		return at_word(e, &cl->w[1]);
	if (mob_state_write(s, f)) {
		mob_atomic_abort(f, tmp);
		free(tmp);
		mob_error_set(e, MOB_ERR_IO, "cannot write '%s'", cl->w[1].text);
		return at_word(e, &cl->w[1]);
	}
	if (mob_atomic_commit(f, tmp, cl->w[1].text, e)) {
		free(tmp);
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

/* ---- figures ------------------------------------------------------------ */

/* Options of plot/panel that are not the quantity's own. */
typedef struct plot_words {
	const mob_word *data;    /* data=FILE (or plot data FILE) */
	int using_x, using_y;
	int by;                  /* by=N: one curve per text of column N */
	const char *to;          /* `to FILE` */
	size_t to_off, to_len;
	const char *backend;
	const mob_word *size;    /* size=WxH[in] */
	const mob_word *dpi;
} plot_words;

static int is_plot_key(const mob_word *w)
{
	static const char *const keys[] = { "sets", "ref", "inset", "part",
		"component", "title", "xlabel", "ylabel", "xrange", "yrange",
		"legend", "backend", "size", "dpi", "models", "bendings",
		"xscale", "yscale", "data", "using", "datatitle", "label", "xover",
		"guides", "by", NULL };

	for (int i = 0; keys[i]; i++)
		if (key_is(w, keys[i]))
			return 1;
	return 0;
}

/* A comma-separated list: is item one of its entries? */
static int list_has(const char *list, const char *item)
{
	size_t n = strlen(item);

	for (const char *p = list; p && *p; p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL)
		if (!strncmp(p, item, n) && (p[n] == ',' || p[n] == '\0'))
			return 1;
	return 0;
}

/* Every entry of list must be one of allowed (comma-separated too). */
static int list_check(const mob_word *w, const char *allowed, mob_error *e)
{
	char item[64];
	const char *p = w->value;

	while (*p) {
		size_t n = strcspn(p, ",");

		snprintf(item, sizeof item, "%.*s", (int)n, p);
		if (!list_has(allowed, item))
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + (size_t)(p - w->value),
					    n, "unknown entry '%s' in %s (allowed: %s)",
					    item, w->text, allowed);
		p += n + (p[n] == ',');
	}
	return 0;
}

static int parse_pair(const mob_word *w, double *a, double *b, mob_error *e)
{
	const char *dots = strstr(w->value, "..");
	char lo[64], *end;

	/* the low end alone: strtod would read "1." of "1..30" */
	if (dots && (size_t)(dots - w->value) < sizeof lo) {
		snprintf(lo, sizeof lo, "%.*s", (int)(dots - w->value), w->value);
		*a = strtod(lo, &end);
		if (*lo && !*end) {
			*b = strtod(dots + 2, &end);
			if (dots[2] && !*end && isfinite(*a) && isfinite(*b) && *a < *b)
				return 0;
		}
	}
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "%s needs A..B with A < B (SI numbers)", w->text);
}

static int copy_text(char *dst, size_t n, const mob_word *w, mob_error *e)
{
	if (strlen(w->value) >= n)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%.*s is too long (at most %zu bytes)",
				    (int)key_len(w), w->text, n - 1);
	snprintf(dst, n, "%s", w->value);
	return 0;
}

static int plot_sets(mob_session *s, const mob_word *w, mob_plot_spec *ps,
		     mob_error *e)
{
	const char *p = w->value;

	ps->nsets = 0;
	while (*p) {
		size_t n = strcspn(p, ",");
		char name[MOB_SET_NAME_MAX];
		mob_set *set;

		snprintf(name, sizeof name, "%.*s", (int)n, p);
		set = mob_session_find(s, name);
		if (!set)
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + (size_t)(p - w->value),
					    n, "no set named '%s' (see `sets`)", name);
		if (ps->nsets == MOB_SCENE_MAX_SETS)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "at most %d sets in one plot",
					    MOB_SCENE_MAX_SETS);
		warn_once(s, set);
		ps->sets[ps->nsets] = set->p;
		snprintf(ps->set_names[ps->nsets++], 32, "%s", set->name);
		p += n + (p[n] == ',');
	}
	return 0;
}

static int plot_legend(const mob_word *w, mob_plot_spec *ps, mob_error *e)
{
	static const char *const names[] = { "auto", "topright", "topleft",
		"bottomleft", "bottomright", "none", NULL };
	int choice;

	if (parse_choice(w, names, &choice,
			 "auto, topright, topleft, bottomleft, bottomright, none", e))
		return -1;
	ps->legend = choice == 0 ? MOB_LEGEND_AUTO : choice == 1 ? MOB_LEGEND_TOP_RIGHT
		   : choice == 2 ? MOB_LEGEND_TOP_LEFT : choice == 3 ? MOB_LEGEND_BOTTOM_LEFT
		   : choice == 4 ? MOB_LEGEND_BOTTOM_RIGHT : MOB_LEGEND_NONE;
	return 0;
}

/* guides=SLOPE@X:Y,...: power-law guide lines through (X, Y), in the
 * plotted units. */
static int plot_guides(const mob_word *w, mob_plot_spec *ps, mob_error *e)
{
	const char *p = w->value;

	ps->nguides = 0;
	while (*p) {
		double *g = ps->guide[ps->nguides];
		char *end;

		if (ps->nguides == 4)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "at most 4 guides");
		g[0] = strtod(p, &end);
		if (*end != '@')
			goto bad;
		g[1] = strtod(end + 1, &end);
		if (*end != ':')
			goto bad;
		g[2] = strtod(end + 1, &end);
		if ((*end && *end != ',') || !isfinite(g[0]) || !(g[1] > 0) ||
		    !(g[2] > 0) || !isfinite(g[1]) || !isfinite(g[2]))
			goto bad;
		ps->nguides++;
		p = *end ? end + 1 : end;
	}
	return 0;
bad:
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "guides = %s must be SLOPE@X:Y[,...] with X, Y > 0",
			    w->value);
}

/* Applies one plot-only option to the spec. */
static int plot_option(mob_session *s, const mob_word *w, mob_plot_spec *ps,
		       plot_words *pw, mob_error *e)
{
	if (key_is(w, "sets"))
		return plot_sets(s, w, ps, e);
	if (key_is(w, "ref")) {
		if (list_check(w, "bulk,wall,none", e))
			return -1;
		ps->ref_bulk = list_has(w->value, "bulk");
		ps->ref_wall = list_has(w->value, "wall");
		return 0;
	}
	if (key_is(w, "inset")) {
		if (list_check(w, "alpha,none", e))
			return -1;
		ps->inset_alpha = list_has(w->value, "alpha");
		return 0;
	}
	if (key_is(w, "part") || key_is(w, "component")) {
		int part = key_is(w, "part");

		if (list_check(w, part ? "shear,bending,total" : "re,im", e))
			return -1;
		ps->show &= part ? (MOB_SHOW_RE | MOB_SHOW_IM)
				 : (MOB_SHOW_SHEAR | MOB_SHOW_BENDING | MOB_SHOW_TOTAL);
		ps->show |= part ? (list_has(w->value, "shear") * MOB_SHOW_SHEAR |
				    list_has(w->value, "bending") * MOB_SHOW_BENDING |
				    list_has(w->value, "total") * MOB_SHOW_TOTAL)
				 : (list_has(w->value, "re") * MOB_SHOW_RE |
				    list_has(w->value, "im") * MOB_SHOW_IM);
		return 0;
	}
	if (key_is(w, "models") || key_is(w, "bendings")) {
		int m = key_is(w, "models");
		const char *a = m ? "steady" : "exact", *b = m ? "unsteady" : "fit";
		int *n = m ? &ps->nmodels : &ps->nbendings;
		int *list = m ? ps->models : ps->bendings;

		if (list_check(w, m ? "steady,unsteady" : "exact,fit", e))
			return -1;
		*n = 0;
		if (list_has(w->value, a))
			list[(*n)++] = 0;
		if (list_has(w->value, b))
			list[(*n)++] = 1;
		return 0;
	}
	if (key_is(w, "xscale") || key_is(w, "yscale")) {
		int *sc = key_is(w, "xscale") ? &ps->xscale : &ps->yscale;

		if (strcmp(w->value, "lin") && strcmp(w->value, "log"))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "unknown value '%s' in %s (allowed: lin, log)",
					    w->value, w->text);
		*sc = strcmp(w->value, "lin") ? 2 : 1;
		return 0;
	}
	if (key_is(w, "data")) {
		pw->data = w;
		return 0;
	}
	if (key_is(w, "using")) {
		char *end;
		long a = strtol(w->value, &end, 10), b = 0;

		if (*end == ':')
			b = strtol(end + 1, &end, 10);
		if (*end || a < 1 || b < 1 || a > 64 || b > 64)
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "using = %s must be X:Y, two column numbers from 1 to 64",
					    w->value);
		pw->using_x = (int)a;
		pw->using_y = (int)b;
		return 0;
	}
	if (key_is(w, "guides"))
		return plot_guides(w, ps, e);
	if (key_is(w, "label"))
		return copy_text(ps->label, sizeof ps->label, w, e);
	if (key_is(w, "xover")) {
		static const char *const names[] = { "T_s", "T_l", "T_b", "R", NULL };
		int choice;

		if (parse_choice(w, names, &choice, "T_s, T_l, T_b, R", e))
			return -1;
		snprintf(ps->x_unit, sizeof ps->x_unit, "%s", names[choice]);
		return 0;
	}
	if (key_is(w, "datatitle"))
		return copy_text(ps->data_title[0], sizeof ps->data_title[0], w, e);
	if (key_is(w, "by")) {
		char *end;
		long k = strtol(w->value, &end, 10);

		if (*end || k < 1 || k > 64)
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "by = %s must be a column number from 1 to 64",
					    w->value);
		pw->by = (int)k;
		return 0;
	}
	if (key_is(w, "title"))
		return copy_text(ps->title, sizeof ps->title, w, e);
	if (key_is(w, "xlabel"))
		return copy_text(ps->xlabel, sizeof ps->xlabel, w, e);
	if (key_is(w, "ylabel"))
		return copy_text(ps->ylabel, sizeof ps->ylabel, w, e);
	if (key_is(w, "xrange")) {
		ps->has_xrange = 1;
		return parse_pair(w, &ps->xrange[0], &ps->xrange[1], e);
	}
	if (key_is(w, "yrange")) {
		ps->has_yrange = 1;
		return parse_pair(w, &ps->yrange[0], &ps->yrange[1], e);
	}
	if (key_is(w, "legend"))
		return plot_legend(w, ps, e);
	if (key_is(w, "backend")) {
		if (strcmp(w->value, "cairo") && strcmp(w->value, "gnuplot"))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "unknown backend '%s' (allowed: cairo, gnuplot)",
					    w->value);
		pw->backend = w->value;
		return 0;
	}
	if (key_is(w, "size"))
		pw->size = w;
	else
		pw->dpi = w;
	return 0;
}

/* Takes the plot-only words (and `to FILE`) out of cl, applying them. */
static int take_plot_words(mob_session *s, mob_command_line *cl, int first,
			   mob_plot_spec *ps, plot_words *pw, mob_error *e)
{
	int n = first;

	for (int i = first; i < cl->n; i++) {
		mob_word *w = &cl->w[i];

		if (!w->value && !strcmp(w->text, "to")) {
			if (i + 1 >= cl->n)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len, "to needs a file name");
			pw->to = cl->w[i + 1].text;
			pw->to_off = cl->w[i + 1].off;
			pw->to_len = cl->w[i + 1].len;
			i++;
			continue;
		}
		if (w->value && is_plot_key(w)) {
			if (plot_option(s, w, ps, pw, e))
				return -1;
			continue;
		}
		cl->w[n++] = *w;
	}
	cl->n = n;
	return 0;
}

/* QUANTITY DIR [options] into ps (the words after the command name). */
static int parse_plot_spec(mob_session *s, mob_command_line *cl,
			   mob_plot_spec *ps, plot_words *pw, mob_error *e)
{
	static const struct { const char *name; mob_quantity q; } pq[] = {
		{ "mobility", MOB_Q_MOBILITY }, { "msd", MOB_Q_MSD },
		{ "psd", MOB_Q_PSD }, { "vacf", MOB_Q_VACF },
	};
	const quantity_info *qi = NULL;
	int first = 2, scan = 0;
	mob_set *cur = mob_session_set(s);
	qparse qp;

	memset(ps, 0, sizeof *ps);
	ps->nsets = 1;
	ps->sets[0] = cur->p;
	snprintf(ps->set_names[0], 32, "%s", cur->name);
	ps->show = MOB_SHOW_TOTAL | MOB_SHOW_RE | MOB_SHOW_IM;
	ps->x_scale = 1;
	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "%s needs a quantity (mobility, msd, psd, vacf, scan)",
				    cl->w[0].text);
	if (!strcmp(cl->w[1].text, "data")) {
		/* plot data FILE [using=X:Y] ...: measurements alone */
		if (cl->n < 3)
			return mob_error_at(e, MOB_ERR_COMMAND, cl->w[1].off,
					    cl->w[1].len, "data needs a file name");
		ps->data_only = 1;
		pw->data = &cl->w[2];
		if (take_plot_words(s, cl, 3, ps, pw, e))
			return -1;
		if (cl->n > 3)
			return bad_word(e, &cl->w[3], "unexpected word '%s' (%s)",
					"a data panel takes plot options only");
		return 0;
	}
	for (size_t i = 0; i < sizeof pq / sizeof pq[0]; i++)
		if (!strcmp(cl->w[1].text, pq[i].name))
			qi = quantity_of(pq[i].q);
	if (!qi && !strcmp(cl->w[1].text, "scan") && cl->n > 2) {
		scan = 1;
		first = 3;
		if (!strcmp(cl->w[2].text, "td"))
			qi = quantity_of(MOB_Q_TD);
		else if (!strcmp(cl->w[2].text, "minalpha"))
			qi = quantity_of(MOB_Q_MINALPHA);
		else
			return bad_word(e, &cl->w[2],
					"cannot plot a scan of '%s' (allowed: %s)",
					"td, minalpha");
	}
	if (!qi)
		return bad_word(e, &cl->w[1], "cannot plot '%s' (allowed: %s)",
				"mobility, msd, psd, vacf, scan td|minalpha");
	warn_once(s, cur);
	if (take_plot_words(s, cl, first, ps, pw, e) ||
	    parse_quantity(s, cl, first, qi, scan, &qp, e))
		return -1;
	ps->rq = qp.rq;
	if (scan && !strcmp(qp.rq.scan->name, "z0"))
		ps->x_scale = ps->sets[0].R; /* z0 in units of R */
	if (ps->x_unit[0]) {
		const mob_params *p = &ps->sets[0];
		double u = !strcmp(ps->x_unit, "T_s") ? mob_T_s(p)
			 : !strcmp(ps->x_unit, "T_l") ? mob_T_l(p)
			 : !strcmp(ps->x_unit, "T_b") ? mob_T_b(p) : p->R;

		if (!(u > 0 && isfinite(u)))
			return mob_error_set(e, MOB_ERR_COMMAND,
					     "xover=%s: the scale is %g in set %s (need 0 < scale < inf)",
					     ps->x_unit, u, ps->set_names[0]);
		ps->x_scale = u;
	}
	return 0;
}

/* size=WxH (pixels) or WxHin (inches), dpi=N. */
static int apply_size(mob_scene *sc, const plot_words *pw, mob_error *e)
{
	if (pw->size) {
		const mob_word *w = pw->size;
		char *end;
		double wd = strtod(w->value, &end), ht;

		if (*end != 'x')
			goto bad;
		ht = strtod(end + 1, &end);
		sc->inches = !strcmp(end, "in");
		if ((*end && !sc->inches) || !(wd > 0 && ht > 0) ||
		    (sc->inches ? wd > 100 || ht > 100 : wd > 20000 || ht > 20000))
			goto bad;
		sc->width = wd;
		sc->height = ht;
	}
	if (pw->dpi) {
		char *end;

		sc->dpi = strtod(pw->dpi->value, &end);
		if (*end || !(sc->dpi >= 10 && sc->dpi <= 2400))
			return mob_error_at(e, MOB_ERR_COMMAND, pw->dpi->value_off,
					    strlen(pw->dpi->value),
					    "dpi = %s must be a number from 10 to 2400",
					    pw->dpi->value);
	}
	return 0;
bad:
	return mob_error_at(e, MOB_ERR_COMMAND, pw->size->value_off,
			    strlen(pw->size->value),
			    "size = %s must be WxH pixels (at most 20000) or WxHin inches (at most 100)",
			    pw->size->value);
}

static void report_stats(mob_session *s, const mob_scene_stats *st)
{
	static const char *names[] = { "mobility", "msd", "vacf", "psd", "td",
				       "minalpha" };

	if (!s->time_on)
		return;
	fprintf(s->msg, "evaluated:");
	for (int q = 0; q <= MOB_Q_MINALPHA; q++)
		if (st->points[q])
			fprintf(s->msg, " %s %ld points", names[q], st->points[q]);
	fprintf(s->msg, " (%ld series, %ld reused)\n", st->series, st->reused);
}

static int render_scene(mob_session *s, const mob_scene *sc,
			const plot_words *pw, mob_error *e)
{
	mob_scene_stats st;
	char msg[600];

	if (!pw->to)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "the figure needs `to FILE` (.png, .pdf, .svg; .tex with backend=gnuplot)");
	if (mob_scene_render(sc, pw->to, pw->backend, s->cancel, &st, msg,
			     sizeof msg)) {
		mob_error_at(e, strstr(msg, "computation") ? MOB_ERR_NUMERIC
				: strstr(msg, "interrupted") ? MOB_ERR_COMMAND
				: MOB_ERR_IO, pw->to_off, pw->to_len, "%s", msg);
		return -1;
	}
	report_stats(s, &st);
	return 0;
}

/* Text from a data file as label markup that shows it literally
 * (bench's `msd_par` must not become a subscript). */
static void markup_literal(char *dst, size_t n, const char *src)
{
	size_t k = 0;

	for (; *src && k + 2 < n; src++) {
		if (strchr("\\_^{}", *src))
			dst[k++] = '\\';
		dst[k++] = *src;
	}
	dst[k] = '\0';
}

/* Reads the data overlay of a panel (data=FILE using=X:Y [by=N]). */
static int load_data(const plot_words *pw, mob_plot_spec *ps, mob_error *e)
{
	mob_data_group g[MOB_SCENE_MAX_DATA];
	const char *path;
	int n = 0, xc, yc;

	if (!pw->data)
		return 0;
	path = pw->data->value ? pw->data->value : pw->data->text;
	xc = pw->using_x ? pw->using_x : 1;
	yc = pw->using_y ? pw->using_y : 2;
	if (pw->by ? mob_datafile_read_groups(path, xc, yc, pw->by, g,
					      MOB_SCENE_MAX_DATA, &n, e)
		   : mob_datafile_read(path, xc, yc, &g[0].x, &g[0].y,
				       &g[0].n, e)) {
		e->has_pos = 1;
		e->off = pw->data->off;
		e->len = pw->data->len;
		return -1;
	}
	if (!pw->by)
		n = 1;
	for (int i = 0; i < n; i++) {
		ps->data_x[i] = g[i].x;
		ps->data_y[i] = g[i].y;
		ps->data_n[i] = g[i].n;
		if (pw->by)
			markup_literal(ps->data_title[i], sizeof ps->data_title[i],
				       g[i].name);
	}
	ps->ndata = n;
	return 0;
}

static void free_data(mob_plot_spec *ps)
{
	for (int i = 0; i < ps->ndata; i++) {
		free((void *)ps->data_x[i]);
		free((void *)ps->data_y[i]);
		ps->data_x[i] = ps->data_y[i] = NULL;
	}
	ps->ndata = 0;
}

/* Frees the data overlays of the session's scene (before a new one). */
static void free_scene_data(mob_scene *sc)
{
	for (int i = 0; i < sc->npanels; i++)
		free_data(&sc->panel[i]);
}

/* plot QUANTITY DIR [options] to FILE: a one-panel figure. */
static int cmd_plot(mob_session *s, mob_command_line *cl, mob_error *e)
{
	static mob_scene sc;
	plot_words pw = { 0 };
	int status;

	mob_scene_init(&sc);
	if (parse_plot_spec(s, cl, &sc.panel[0], &pw, e) ||
	    apply_size(&sc, &pw, e) || load_data(&pw, &sc.panel[0], e))
		return -1;
	sc.npanels = 1;
	status = render_scene(s, &sc, &pw, e);
	free_data(&sc.panel[0]);
	return status;
}

/* scene [rows=R] [cols=C] [size=] [dpi=] [title=]: start a figure. */
static int cmd_scene(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_scene *sc = &s->scene;
	plot_words pw = { 0 };
	long n;

	free_scene_data(sc);
	mob_scene_init(sc);
	for (int i = 1; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];

		if (key_is(w, "rows") || key_is(w, "cols")) {
			if (mob_units_parse_count(w->value, strlen(w->value),
						  "rows", 3, &n, NULL))
				return mob_error_at(e, MOB_ERR_COMMAND,
						    w->value_off, strlen(w->value),
						    "%s must be 1, 2 or 3", w->text);
			*(key_is(w, "rows") ? &sc->rows : &sc->cols) = (int)n;
		} else if (key_is(w, "title")) {
			if (strlen(w->value) >= sizeof sc->title)
				return bad_word(e, w, "%s is too long (%s)",
						"at most 159 bytes");
			snprintf(sc->title, sizeof sc->title, "%s", w->value);
		} else if (key_is(w, "size")) {
			pw.size = w;
		} else if (key_is(w, "dpi")) {
			pw.dpi = w;
		} else {
			return bad_word(e, w, "unknown option '%s' (allowed: %s)",
					"rows=, cols=, size=, dpi=, title=");
		}
	}
	return apply_size(sc, &pw, e);
}

/* panel QUANTITY DIR [options]: the next panel of the scene. */
static int cmd_panel(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_scene *sc = &s->scene;
	mob_plot_spec spec;
	plot_words pw = { 0 };

	if (sc->npanels >= sc->rows * sc->cols)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "the scene's %dx%d grid is full (start one with `scene rows=R cols=C`)",
				    sc->rows, sc->cols);
	if (parse_plot_spec(s, cl, &spec, &pw, e))
		return -1;
	if (pw.to || pw.backend || pw.size)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "panel takes no to/backend/size (give them to scene and render)");
	if (load_data(&pw, &spec, e))
		return -1;
	sc->panel[sc->npanels++] = spec;
	return 0;
}

/* render [backend=] to FILE: draws the scene. */
static int cmd_render(mob_session *s, mob_command_line *cl, mob_error *e)
{
	plot_words pw = { 0 };

	for (int i = 1; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];

		if (!w->value && !strcmp(w->text, "to") && i + 1 < cl->n) {
			pw.to = cl->w[i + 1].text;
			pw.to_off = cl->w[i + 1].off;
			pw.to_len = cl->w[i + 1].len;
			i++;
		} else if (key_is(w, "backend")) {
			mob_plot_spec dummy;

			if (plot_option(s, w, &dummy, &pw, e))
				return -1;
		} else {
			return bad_word(e, w, "unexpected word '%s' (%s)",
					"usage: render [backend=cairo|gnuplot] to FILE");
		}
	}
	if (s->scene.npanels == 0)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "the scene has no panels (add them with `panel`)");
	return render_scene(s, &s->scene, &pw, e);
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

static const mob_option_doc range_f_opts[] = {
	{ "f", "1..1e8 Hz", "frequency range A..B (or one value)" },
	{ "omega", "", "angular frequency range instead of f" },
	{ "beta", "", "range of the dimensionless beta instead of f" },
	{ "betab", "", "range of beta_b instead of f" },
	{ "n", "81", "number of points" },
	{ "lin", "log", "linear instead of log spacing (bare word)" },
	{ "model", "steady", "steady | unsteady (fluid inertia)" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc msd_opts[] = {
	{ "t", "1e-7..10 s", "time range" },
	{ "n", "81", "number of points" },
	{ "bending", "exact", "exact | fit (the paper's Batchelor fit)" },
	{ "model", "steady", "steady | unsteady (through the FDT integral)" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc vacf_opts[] = {
	{ "t", "1e-7..0.1 s", "time range (t > 0)" },
	{ "n", "61", "number of points" },
	{ "bending", "exact", "exact | fit" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc psd_opts[] = {
	{ "f", "1..1e6 Hz", "frequency range" },
	{ "n", "61", "number of points" },
	{ "K", "the set's K", "trap stiffness" },
	{ "model", "steady", "steady | unsteady" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc derived_opts[] = {
	{ "bending", "exact", "exact | fit" },
	{ "model", "steady", "steady | unsteady" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc scan_opts[] = {
	{ "KEY", "", "a parameter and its range, e.g. z0=1.5R..20R" },
	{ "n", "81", "number of points" },
	{ "bending", "exact", "exact | fit" },
	{ "model", "steady", "steady | unsteady" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc plot_opts[] = {
	{ "sets", "current set", "sets to draw, comma-separated" },
	{ "ref", "none", "bulk,wall: reference curves (msd, psd; wall for mobility)" },
	{ "inset", "none", "alpha: the local exponent in an inset (msd)" },
	{ "part", "total", "shear,bending,total (mobility, vacf)" },
	{ "models", "", "steady,unsteady: one curve per model" },
	{ "data", "", "FILE: points to overlay as markers (also: plot data FILE ...)" },
	{ "using", "1:2", "X:Y: the columns of the data file" },
	{ "datatitle", "", "legend entry of the data" },
	{ "by", "", "N: one marker series per text of column N (e.g. bench's names)" },
	{ "label", "", "panel label, e.g. (a)" },
	{ "guides", "", "SLOPE@X:Y,...: power-law guide lines through (X, Y)" },
	{ "xover", "", "T_s | T_l | T_b | R: plot x in units of the first set's scale" },
	{ "xscale", "by quantity", "lin | log" },
	{ "yscale", "by quantity", "lin | log" },
	{ "bendings", "", "exact,fit: one curve per bending form" },
	{ "component", "re,im", "re,im (mobility)" },
	{ "title", "", "panel title (markup: \\alpha, x_0, x^2)" },
	{ "xlabel", "by quantity", "x-axis label (markup)" },
	{ "ylabel", "by quantity", "y-axis label (markup)" },
	{ "xrange", "auto", "A..B in the plotted units" },
	{ "yrange", "auto", "A..B" },
	{ "legend", "auto", "auto | topright | topleft | bottomleft | bottomright | none" },
	{ "size", "800x600", "WxH pixels or WxHin inches" },
	{ "dpi", "96", "dots per inch for sizes in inches" },
	{ "backend", "cairo", "cairo | gnuplot (also writes FILE.gp and FILE.dat)" },
	{ NULL, NULL, NULL }
};
static const mob_option_doc bench_opts[] = {
	{ "scale", "1", "multiply the number of points timed" },
	{ NULL, NULL, NULL }
};

static const mob_command commands[] = {
	{ "new", cmd_new, "new NAME [from SET|PRESET] [KEY=VALUE ...]",
	  "create a parameter set (default: the paper's red-blood-cell set) and make it current",
	  NULL, "new guv1 from guv z0=200nm", 0 },
	{ "use", cmd_use, "use NAME", "make a set current", NULL, "use rbc", 0 },
	{ "set", cmd_set, "set KEY=VALUE ... | set NAME.KEY=VALUE ...",
	  "change parameters of the current (or the named) set; keys R z0 eta rho T ks ka C kb K",
	  NULL, "set z0=2R ks=5uN/m kb=50kT", 0 },
	{ "show", cmd_show, "show [NAME]",
	  "print a set with units, derived scales and validity notes", NULL,
	  "show", 1 },
	{ "sets", cmd_sets, "sets", "list the sets, * marks the current one",
	  NULL, "sets", 1 },
	{ "drop", cmd_drop, "drop NAME", "delete a set", NULL, "drop guv1", 0 },
	{ "rename", cmd_rename, "rename OLD NEW", "rename a set", NULL,
	  "rename guv1 vesicle", 0 },
	{ "mobility", cmd_mobility, "mobility DIR [f=A..B|omega=|beta=|betab=] [n=N] [lin] [model=steady|unsteady]",
	  "membrane corrections to the mobility, shear and bending parts, divided by mu0",
	  range_f_opts, "mobility perp f=1..1e9 n=91", 1 },
	{ "msd", cmd_msd, "msd DIR [t=A..B] [n=N] [bending=exact|fit] [model=steady|unsteady]",
	  "mean-square displacement, Delta = 1 - MSD/(2 D0 t) and the local exponent",
	  msd_opts, "msd par t=1us..1s n=61", 1 },
	{ "vacf", cmd_vacf, "vacf DIR [t=A..B] [n=N] [bending=exact|fit]",
	  "velocity autocorrelation for t > 0 and the paper's scaled form",
	  vacf_opts, "vacf perp t=1us..10ms", 1 },
	{ "psd", cmd_psd, "psd DIR [f=A..B] [n=N] [K=STIFFNESS] [model=steady|unsteady]",
	  "power spectral density of a trapped bead, with bulk and hard-wall references",
	  psd_opts, "psd par f=1..1e5 K=1e-5N/m", 1 },
	{ "td", cmd_td, "td DIR [bending=exact|fit] [model=steady|unsteady]",
	  "time T_D to diffuse one radius, MSD(T_D) = R^2, and its bulk value",
	  derived_opts, "td perp", 1 },
	{ "minalpha", cmd_minalpha, "minalpha DIR [bending=exact|fit] [model=steady|unsteady]",
	  "minimum of the local exponent and the time where it occurs",
	  derived_opts, "minalpha par", 1 },
	{ "scan", cmd_scan, "scan td|minalpha DIR KEY=A..B [n=N] [lin] [bending=] [model=]",
	  "a derived quantity over a parameter range (parallel over the cores)",
	  scan_opts, "scan minalpha perp z0=1.5R..20R n=40", 1 },
	{ "plot", cmd_plot, "plot QUANTITY DIR | plot data FILE [range and options of the quantity] [sets=a,b] [ref=bulk,wall] [inset=alpha] [part=shear,bending,total] [component=re,im] [models=steady,unsteady] [bendings=exact,fit] [title=] [xlabel=] [ylabel=] [xrange=A..B] [yrange=A..B] [legend=] [size=WxH[in]] [dpi=] [backend=cairo|gnuplot] to FILE",
	  "draw a one-panel figure of mobility, msd, psd, vacf or a scan (scan td|minalpha DIR KEY=A..B) to PNG, PDF or SVG",
	  plot_opts, "plot msd perp t=1us..1s ref=bulk,wall inset=alpha to msd.png", 0 },
	{ "scene", cmd_scene, "scene [rows=R] [cols=C] [size=WxH[in]] [dpi=N] [title=TEXT]",
	  "start a multi-panel figure (panels are filled row by row)", NULL,
	  "scene rows=2 cols=1 size=6x8in", 0 },
	{ "panel", cmd_panel, "panel QUANTITY DIR [options of plot, without to/backend/size]",
	  "add the next panel to the scene", NULL,
	  "panel msd par ref=bulk,wall inset=alpha", 0 },
	{ "render", cmd_render, "render [backend=cairo|gnuplot] to FILE",
	  "draw the scene", NULL, "render to fig1.png", 0 },
	{ "verify", cmd_verify, "verify mobility|msd|vacf|psd DIR [range and options as the quantity]",
	  "recompute a table in Arb ball arithmetic and print the observed error next to the estimate",
	  NULL, "verify mobility perp f=1..1e9 n=10", 1 },
	{ "bench", cmd_bench, "bench [scale=S]",
	  "time each method and measure its error against Arb in the same run",
	  bench_opts, "bench", 1 },
	{ "precision", cmd_precision, "precision N",
	  "significant digits in tables (1..17; 17 round-trips doubles)", NULL,
	  "precision 17", 0 },
	{ "time", cmd_time, "time on|off",
	  "after each command print its wall time and largest error estimate",
	  NULL, "time on", 0 },
	{ "source", cmd_source, "source FILE", "run a script (nests up to 16 deep)",
	  NULL, "source fig1.mob", 0 },
	{ "save", cmd_save, "save FILE",
	  "write the whole session (sets, current set, settings) as a script, atomically",
	  NULL, "save session.mob", 0 },
	{ "record", cmd_record, "record FILE | record off",
	  "write the session's state to FILE, then append every command that succeeds",
	  NULL, "record fig.mob", 0 },
	{ "reset", cmd_reset, "reset",
	  "back to a new session's state: the set rbc only, default settings",
	  NULL, "reset", 0 },
	{ "output", NULL, "output FILE | output -",
	  "send tables to FILE (written atomically when output changes or mobsh ends), or back to standard output",
	  NULL, "output tables.dat", 0 },
	{ "help", cmd_help, "help [COMMAND]", "list commands, or explain one",
	  NULL, "help msd", 1 },
	{ "quit", cmd_quit, "quit", "leave mobsh (also: exit, Ctrl-D)", NULL,
	  "quit", 0 },
	{ "exit", cmd_quit, "exit", "leave mobsh", NULL, "exit", 0 },
};

const mob_command *mob_command_table(int *n)
{
	*n = (int)(sizeof commands / sizeof commands[0]);
	return commands;
}

const mob_command *mob_command_find(const char *name)
{
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (!strcmp(commands[i].name, name))
			return &commands[i];
	return NULL;
}

static int cmd_help(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_command *c;

	if (cl->n == 1) {
		for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
			fprintf(s->out, "  %-10s %s\n", commands[i].name,
				commands[i].help);
		fprintf(s->out, "help COMMAND gives its usage, options and an example.\n");
		return 0;
	}
	c = mob_command_find(cl->w[1].text);
	if (!c)
		return bad_word(e, &cl->w[1], "no command '%s' (%s)",
				"see `help`");
	fprintf(s->out, "usage: %s\n  %s\n", c->usage, c->help);
	if (c->options) {
		fprintf(s->out, "options:\n");
		for (const mob_option_doc *o = c->options; o->key; o++)
			fprintf(s->out, "  %-8s %-14s %s\n", o->key,
				o->def[0] ? o->def : "-", o->help);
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

void mob_commands_write_man(FILE *out)
{
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
		const mob_command *c = &commands[i];

		fputs(".TP\n.B ", out);
		roff_text(out, c->usage);
		fputc('\n', out);
		roff_text(out, c->help);
		fputs(".\n", out);
		if (c->options) {
			for (const mob_option_doc *o = c->options; o->key; o++) {
				fputs(".br\n\\fB", out);
				roff_text(out, o->key);
				fputs("\\fR ", out);
				if (o->def[0]) {
					fputs("(default ", out);
					roff_text(out, o->def);
					fputs(") ", out);
				}
				roff_text(out, o->help);
				fputc('\n', out);
			}
		}
		fputs(".br\nExample: \\fB", out);
		roff_text(out, c->example);
		fputs("\\fR\n", out);
	}
}
