/* args.c - the words of a command into values and requests (args.h). */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include "args.h"
#include "datafile.h"
#include "sets.h"
#include "exact.h"
#include "wall_exact.h"

/* Length of the key of a key=value word. */
size_t mob_args_key_len(const mob_word *w)
{
	return (size_t)(w->value - 1 - w->text);
}

int mob_args_key_is(const mob_word *w, const char *key)
{
	return w->value && mob_args_key_len(w) == strlen(key) &&
	       !strncmp(w->text, key, mob_args_key_len(w));
}

int mob_args_bad_word(mob_error *e, const mob_word *w, const char *fmt,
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

/* Parses text (a part of w's value at offset off) in the given dimension. */
int mob_args_parse_number(mob_session *s, const mob_word *w, const char *text,
			size_t len, size_t off, mob_dim dim, int allow_inf,
			double *v, mob_error *e)
{
	const mob_params *p = &mob_session_set(s)->p;

	return mob_args_parse_number_of(p, w, text, len, off, dim, allow_inf, v,
					e);
}

int mob_args_parse_step(mob_session *s, const mob_word *w, mob_dim dim,
			const mob_word **step_w, double *v, mob_error *e)
{
	if (*step_w)
		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "%s: the sampling is already given by %s (one of dt=, fs=)",
				    w->text, (*step_w)->text);
	if (mob_args_parse_number(s, w, w->value, strlen(w->value), 0, dim, 0,
				  v, e))
		return -1;
	if (!(*v > 0) || !isfinite(*v))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s must be positive and finite", w->text);
	*step_w = w;
	return 0;
}

int mob_args_parse_number_of(const mob_params *p, const mob_word *w,
			     const char *text, size_t len, size_t off,
			     mob_dim dim, int allow_inf, double *v, mob_error *e)
{
	char key[32];
	mob_units_error ue;
	mob_units_spec spec = { dim, key, allow_inf, p->T, p->R };

	snprintf(key, sizeof key, "%.*s", (int)mob_args_key_len(w), w->text);
	if (mob_units_parse(text, len, &spec, v, &ue)) {
		value_error(e, w, off + ue.off, ue.len, ue.msg);
		return -1;
	}
	return 0;
}

/* A range value `A..B` or a single value `A`. */
int mob_args_parse_range(mob_session *s, const mob_word *w, mob_dim dim,
		       mob_range *r, int *is_range, mob_error *e)
{
	const char *v = w->value, *dots = strstr(v, "..");

	*is_range = dots != NULL;
	if (dots && dots[2] == '.') /* 1us...1s would read as 1us .. .1s */
		return mob_error_at(e, MOB_ERR_COMMAND,
				    w->value_off + (size_t)(dots - v),
				    strspn(dots, "."),
				    "'%.*s' in %s: a range is A..B with two dots",
				    (int)strspn(dots, "."), dots, w->text);
	if (!dots) {
		if (mob_args_parse_number(s, w, v, strlen(v), 0, dim, 0, &r->lo, e))
			return -1;
		r->hi = r->lo;
		return 0;
	}
	if (mob_args_parse_number(s, w, v, (size_t)(dots - v), 0, dim, 0, &r->lo, e) ||
	    mob_args_parse_number(s, w, dots + 2, strlen(dots + 2),
			 (size_t)(dots + 2 - v), dim, 0, &r->hi, e))
		return -1;
	return 0;
}

int mob_args_parse_dir(const mob_word *w, mob_dir *dir, mob_error *e)
{
	if (!strcmp(w->text, "par"))
		*dir = MOB_PAR;
	else if (!strcmp(w->text, "perp"))
		*dir = MOB_PERP;
	else
		return mob_args_bad_word(e, w, "unknown direction '%s' (allowed: %s)",
				"par, perp");
	return 0;
}

int mob_args_parse_choice(const mob_word *w, const char *const *choices,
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

/* What an option of a quantity sets (mob_option_spec.id). */
enum { Q_RANGE, Q_N, Q_LIN, Q_LOG, Q_MODEL, Q_BENDING, Q_K, Q_SCAN, Q_BULK,
       Q_AT, Q_ORDER };

static const char *const model_names[] = { "steady", "unsteady", NULL };
static const char *const bending_names[] = { "exact", "fit", NULL };
static const char *const bulk_names[] = { "exact", "paper", NULL };
/* choice i is order 2i + 1 */
static const char *const order_names[] = { "1", "3", "5", NULL };
static const char *const order_exact_names[] = { "1", "3", "5", "exact", NULL };

/* The options every quantity shares, by MOB_QOPT_* bit. */
static const mob_option_spec lin_spec = {
	"lin", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	"linear instead of log spacing", Q_LIN };
static const mob_option_spec log_spec = {
	"log", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "on",
	"log spacing (the default)", Q_LOG };
static const mob_option_spec model_spec = {
	"model", MOB_OPT_CHOICE, model_names, MOB_DIM_NONE, "steady",
	"unsteady: with fluid inertia", Q_MODEL };
static const mob_option_spec bulk_spec = {
	"bulk", MOB_OPT_CHOICE, bulk_names, MOB_DIM_NONE, "exact",
	"bulk term of model=unsteady: exact (Stokes' oscillating sphere with the particle's mass, rhop) or paper (its exp(-R lambda sqrt(i)), Fig. 7)",
	Q_BULK };
static const mob_option_spec order_spec = {
	"order", MOB_OPT_CHOICE, order_names, MOB_DIM_NONE, "1",
	"order in R/z0: 1 (point force, the paper), 3 (Faxen terms of one reflection; right to (R/z0)^3) or 5 (with the second reflection's (R/z0)^4 and the (R/z0)^5 term; right to (R/z0)^5); steady model only",
	Q_ORDER };
/* the same for a quantity that also computes order=exact (MOB_QOPT_EXACT) */
static const mob_option_spec order_exact_spec = {
	"order", MOB_OPT_CHOICE, order_exact_names, MOB_DIM_NONE, "1",
	"order in R/z0: 1 (point force, the paper), 3 (Faxen terms of one reflection; right to (R/z0)^3) or 5 (with the second reflection's (R/z0)^4 and the (R/z0)^5 term; right to (R/z0)^5), steady model only; exact (the converged finite-size solver, z0 >= 1.05R: steady, with tension and surface viscosity; or unsteady, elastic membrane: mobility, friction and psd up to sigma = 10, msd, vacf, td and minalpha through a table to sigma = 10 with a bounded tail beyond)",
	Q_ORDER };
static const mob_option_spec bending_spec = {
	"bending", MOB_OPT_CHOICE, bending_names, MOB_DIM_NONE, "exact",
	"fit: the paper's Batchelor fit of the bending part", Q_BENDING };
static const mob_option_spec K_spec = {
	"K", MOB_OPT_NUMBER, NULL, MOB_DIM_TENSION, "the set's K",
	"trap stiffness", Q_K };
static const mob_option_spec at_spec = {
	"at", MOB_OPT_FILE, NULL, MOB_DIM_NONE, "",
	"FILE[:COLUMN] instead of a range: at the x values of a data file's column (number or header name, default 1; SI unit of the first axis, or of the axis the column is named after)",
	Q_AT };
static const mob_option_spec scan_spec = {
	"PARAMETER", MOB_OPT_PARAM_RANGE, NULL, MOB_DIM_NONE, "",
	"the parameter to scan and its range, e.g. z0=1.5R..20R", Q_SCAN };

static void add_spec(mob_qspecs *qs, const mob_option_spec *o)
{
	if (qs->n < MOB_QSPECS_MAX - 1)
		qs->spec[qs->n++] = *o;
	qs->spec[qs->n].key = NULL;
}

void mob_args_quantity_specs(const mob_quantity_desc *qd, int scan,
			     mob_qspecs *qs)
{
	const mob_range *d = &qd->def;

	memset(qs, 0, sizeof *qs);
	if (scan) {
		add_spec(qs, &scan_spec);
	} else if (qd->options & MOB_QOPT_RANGE) {
		for (const mob_axis_key *a = qd->axes; a->key; a++) {
			mob_option_spec o = { a->key, MOB_OPT_RANGE, NULL, a->dim,
					      "", "", Q_RANGE };

			if (a == qd->axes && qd->def_in_R) {
				snprintf(qs->def, sizeof qs->def, "%gR..%gR",
					 d->lo, d->hi);
				o.def = qs->def;
				o.doc = "range A..B (or one value)";
			} else if (a == qd->axes) {
				snprintf(qs->def, sizeof qs->def, "%g..%g%s%s",
					 d->lo, d->hi,
					 a->dim == MOB_DIM_NONE ? "" : " ",
					 mob_dim_si_unit(a->dim));
				o.def = qs->def;
				o.doc = "range A..B (or one value)";
			} else {
				snprintf(qs->doc[a - qd->axes], sizeof qs->doc[0],
					 "range of %s instead of %s", a->key,
					 qd->axes[0].key);
				o.doc = qs->doc[a - qd->axes];
			}
			add_spec(qs, &o);
		}
	}
	if (scan || (qd->options & MOB_QOPT_RANGE)) {
		mob_option_spec n = { "n", MOB_OPT_COUNT, NULL, MOB_DIM_NONE,
				      qs->n_def, "number of points", Q_N };

		snprintf(qs->n_def, sizeof qs->n_def, "%ld",
			 scan ? 81L : d->n);
		add_spec(qs, &n);
		add_spec(qs, &lin_spec);
		add_spec(qs, &log_spec);
	}
	if (!scan && (qd->options & MOB_QOPT_RANGE))
		add_spec(qs, &at_spec);
	if (qd->options & MOB_QOPT_BENDING)
		add_spec(qs, &bending_spec);
	if (qd->options & MOB_QOPT_MODEL) {
		add_spec(qs, &model_spec);
		add_spec(qs, &bulk_spec);
	}
	if (qd->options & MOB_QOPT_K)
		add_spec(qs, &K_spec);
	if (qd->options & MOB_QOPT_ORDER)
		add_spec(qs, qd->options & MOB_QOPT_EXACT ? &order_exact_spec
							  : &order_spec);
}

static const mob_axis_key *axis_find(const mob_axis_key *axes,
				     const char *key)
{
	for (; axes->key; axes++)
		if (!strcmp(axes->key, key))
			return axes;
	return NULL;
}

/* A range in units of R that must not start below qd->min_in_R. */
static int check_range_R(mob_session *s, const mob_qparse *qp, mob_error *e)
{
	const mob_quantity_desc *qd = mob_quantity_of(qp->rq.q);
	const mob_word *w = qp->range_word;
	double R = mob_session_set(s)->p.R, lo = fmin(qp->rq.range.lo,
						      qp->rq.range.hi);

	/* a few ulp of slack: 1.0001R arrives as (1.0001 R)/R */
	if (!w || !(qd->min_in_R > 0) || lo / R >= qd->min_in_R * (1 - 1e-15))
		return 0;
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "%.*s = %.6gR is below what %s covers: %.*s must be at least %gR (R = %g m)",
			    (int)mob_args_key_len(w), w->text, lo / R, qd->name,
			    (int)mob_args_key_len(w), w->text, qd->min_in_R, R);
}

static int check_range(const mob_qparse *qp, mob_error *e)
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

/* The quantities whose row takes order=exact with model=unsteady, as
 * "a, b, c", for the refusal of the others. */
static void exact_unsteady_names(char *buf, size_t n)
{
	int nq;
	const mob_quantity_desc *qs = mob_quantity_table(&nq);
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < nq && used < n; i++)
		if (qs[i].options & MOB_QOPT_EXACT_UNSTEADY)
			used += (size_t)snprintf(buf + used, n - used, "%s%s",
						 used ? ", " : "", qs[i].name);
}

/* Terms beyond first order exist for the steady model only (order.h);
 * order=exact also with fluid inertia for the quantities whose row says
 * so (exact_unsteady.h), with the exact bulk it is built on. */
static int check_order(const mob_qparse *qp, mob_error *e)
{
	const mob_word *w = qp->order_word;
	const mob_quantity_desc *qd = mob_quantity_of(qp->rq.q);
	char names[256];

	if (!w || mob_model_order(qp->rq.model) == 1 ||
	    !mob_model_has_inertia(qp->rq.model))
		return 0;
	if (mob_model_is_exact(qp->rq.model) &&
	    !(qd->options & MOB_QOPT_EXACT_UNSTEADY)) {
		exact_unsteady_names(names, sizeof names);
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s with model=unsteady: %s has no exact unsteady solution yet (the unsteady solver serves %s only); use model=steady, or order=1",
				    w->text, qd->name, names);
	}
	if (mob_model_is_exact(qp->rq.model) && mob_model_paper_bulk(qp->rq.model))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: bulk=paper is the paper's first-order bulk term; the exact solver's bulk is Stokes' sphere (bulk=exact)",
				    w->text);
	if (mob_model_is_exact(qp->rq.model))
		return 0;
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "%s needs model=steady: the terms beyond first order are derived for steady Stokes flow (allowed with model=unsteady: order=1, and order=exact where the quantity has it)",
			    w->text);
}

/* order=exact (exact.h; offered only by the quantities that compute it):
 * the steady model or, where the quantity has it, the unsteady (checked
 * by check_order), bending=exact, and z0 within the solver's reach
 * (tension and surface viscosity are its steady kernels'; series.c
 * refuses what they cannot do). */
static int check_exact(mob_session *s, const mob_qparse *qp, mob_error *e)
{
	const mob_word *w = qp->order_word;
	const mob_params *p = &mob_session_set(s)->p;

	if (!w || !mob_model_is_exact(qp->rq.model))
		return 0;
	if (qp->rq.bending == MOB_BEND_FIT)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: bending=fit is the paper's first-order fit; use bending=exact with order=exact",
				    w->text);
	if (!(p->z0 / p->R >= MOB_EXACT_H_MIN * (1 - 4 * MOB_EPS)))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: z0/R = %.4g is below the exact solver's reach, z0 >= %gR (its degree grows like 1/sqrt(z0/R - 1)); the exact hard wall holds from %gR (wall DIR)",
				    w->text, p->z0 / p->R, MOB_EXACT_H_MIN,
				    MOB_WALL_EXACT_H_MIN);
	return 0;
}

/* A scan's parameters must be valid at both ends of its range (the
 * parameters are monotonic in the scanned one, so the ends bound it). */
static int check_scan_ends(mob_session *s, const mob_qparse *qp,
			   mob_error *e)
{
	const mob_params *p = &mob_session_set(s)->p;
	const mob_word *w = qp->range_word;

	for (int end = 0; end < 2; end++) {
		mob_params q = *p;
		mob_param_id bad;
		const mob_param_desc *d;
		char v[MOB_UNITS_FMT_MAX], r[MOB_UNITS_FMT_MAX];
		char rule[MOB_RULE_TEXT_MAX];
		int n, in_range;

		mob_params_scan_set(&q, qp->rq.scan,
				    end ? qp->rq.range.hi : qp->rq.range.lo);
		if (!mob_params_check(&q, &bad))
			continue;
		d = mob_param_descs(&n) + bad;
		in_range = mob_param_in_working_range(d, mob_param_get(&q, d));
		mob_units_format(v, sizeof v, mob_param_get(&q, d), d->dim, 6,
				 0, 0);
		mob_units_format(r, sizeof r, q.R, MOB_DIM_LENGTH, 6, 0, 0);
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s: at the %s of the scan %s = %s %s%s%s",
				    w->text, end ? "end" : "start", d->name, v,
				    mob_set_rule_text(d, mob_param_get(&q, d),
						      rule, sizeof rule),
				    in_range && d->rule == MOB_RULE_ABOVE_R
					    ? " = " : "",
				    in_range && d->rule == MOB_RULE_ABOVE_R
					    ? r : "");
	}
	return 0;
}

/* The range word: an axis of the quantity or, in a scan, a parameter. */
static int take_range(mob_session *s, const mob_word *w,
		      const mob_quantity_desc *qd,
		      const mob_param_desc *scan_param, mob_qparse *qp,
		      mob_error *e)
{
	mob_dim dim;
	char key[32];

	snprintf(key, sizeof key, "%.*s", (int)mob_args_key_len(w), w->text);
	if (qp->range_word)
		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "%s: only one range may be given (already %s)",
				    w->text, qp->range_word->text);
	if (scan_param) {
		qp->rq.scan = scan_param;
		dim = scan_param->dim;
	} else {
		const mob_axis_key *ax = axis_find(qd->axes, key);

		qp->rq.axis = ax->axis;
		dim = ax->dim;
	}
	qp->range_word = w;
	return mob_args_parse_range(s, w, dim, &qp->rq.range, &qp->is_range,
				    e);
}

/* Applies one option word whose spec is o. */
static int take_option(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, const mob_quantity_desc *qd,
		       mob_qparse *qp, mob_error *e)
{
	const mob_param_desc *K = mob_param_desc_find("K", 1);
	char rule[MOB_RULE_TEXT_MAX];
	int choice;

	switch (o->id) {
	case Q_RANGE:
		return take_range(s, w, qd, NULL, qp, e);
	case Q_AT:
		qp->at_word = w; /* read once the rest is known valid */
		return 0;
	case Q_N:
		if (mob_units_parse_count(w->value, strlen(w->value), "n",
					  qp->max_rows, &qp->rq.range.n, NULL))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "n = %s must be a whole number from 1 to %ld",
					    w->value, qp->max_rows);
		qp->n_given = 1;
		qp->n_word = w;
		return 0;
	case Q_LIN:
	case Q_LOG:
		qp->rq.range.lin = o->id == Q_LIN;
		qp->lin_given = 1;
		return 0;
	case Q_MODEL:
	case Q_BULK:
	case Q_ORDER:
	case Q_BENDING: {
		char allowed[64];

		mob_option_choices_text(o, ", ", allowed, sizeof allowed);
		if (mob_args_parse_choice(w, o->choices, &choice, allowed, e))
			return -1;
		if (o->id == Q_MODEL) /* keeps a bulk=, order= given before */
			qp->rq.model = (mob_model_kind)(choice |
				(qp->rq.model & ~MOB_UNSTEADY));
		else if (o->id == Q_ORDER) {
			qp->rq.model = mob_model_with_order(qp->rq.model,
							    2 * choice + 1);
			qp->order_word = w;
		}
		else if (o->id == Q_BULK)
			qp->rq.model = (mob_model_kind)((qp->rq.model &
				~MOB_MODEL_PAPER_BULK) |
				(choice ? MOB_MODEL_PAPER_BULK : 0));
		else
			qp->rq.bending = (mob_bending_kind)choice;
		return 0;
	}
	case Q_K:
		if (mob_args_parse_number(s, w, w->value, strlen(w->value), 0,
					  o->dim, 0, &qp->rq.K, e))
			return -1;
		if (!mob_param_allowed(K, qp->rq.K, 0))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "K = %s %s", w->value,
					    mob_set_rule_text(K, qp->rq.K, rule,
							      sizeof rule));
		return 0;
	}
	return 0;
}

/* The spec a word stands for: a key=value or a bare word of specs, or
 * in a scan a parameter; NULL when none. */
static const mob_option_spec *spec_of(const mob_option_spec *specs,
				      const mob_word *w,
				      const mob_param_desc **param)
{
	const mob_option_spec *o;

	*param = NULL;
	if (!w->value) {
		o = mob_option_find(specs, w->text, strlen(w->text));
		return o && !mob_option_has_value(o) ? o : NULL;
	}
	o = mob_option_find(specs, w->text, mob_args_key_len(w));
	if (o)
		return mob_option_has_value(o) ? o : NULL;
	for (o = specs; o->key; o++)
		if (o->kind == MOB_OPT_PARAM_RANGE) {
			*param = mob_param_desc_find(w->text, mob_args_key_len(w));
			return *param ? o : NULL;
		}
	return NULL;
}

static int parse_options(mob_session *s, mob_command_line *cl, int first,
			 const mob_quantity_desc *qd, const mob_qspecs *qs,
			 mob_qparse *qp, mob_error *e)
{
	const mob_word *given[MOB_QSPECS_MAX] = { 0 };
	char allowed[200];

	for (int i = first; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];
		const mob_param_desc *param;
		const mob_option_spec *o = spec_of(qs->spec, w, &param);
		int k;

		if (!o) {
			mob_option_keys_text(qs->spec, allowed, sizeof allowed);
			return mob_args_bad_word(e, w, w->value
					? "unknown option '%s' (allowed: %s)"
					: "unexpected word '%s' (allowed: %s)",
					allowed);
		}
		k = (int)(o - qs->spec);
		if (given[k] && o->id != Q_RANGE && o->id != Q_SCAN)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%.*s is given twice (first as %s)",
					    (int)(w->value ? mob_args_key_len(w)
							   : strlen(w->text)),
					    w->text, given[k]->text);
		given[k] = w;
		if (param ? take_range(s, w, qd, param, qp, e)
			  : take_option(s, w, o, qd, qp, e))
			return -1;
	}
	return 0;
}

/* ---- at=FILE[:COLUMN]: the x values of a data file ---------------------- */

/* An error at part [off, off + len) of the at= word's value. */
static int at_error(mob_error *e, const mob_word *w, size_t off, size_t len)
{
	e->has_pos = 1;
	e->off = w->value_off + off;
	e->len = len ? len : 1;
	return -1;
}

/* at= takes the place of a range: none may be given with it. */
static int at_alone(const mob_qparse *qp, mob_error *e)
{
	const mob_word *w = qp->range_word ? qp->range_word : qp->n_word;

	if (!w)
		return 0;
	return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
			    "%s: %s already gives the x values (no range or n= with it)",
			    w->text, qp->at_word->text);
}

/* Splits FILE[:COLUMN] at its last ':' into c (number or header name,
 * default column 1); *path_len is the length of FILE. */
static int at_column(const mob_word *w, mob_data_cols *c, size_t *path_len,
		     mob_error *e)
{
	const char *v = w->value, *colon = strrchr(v, ':');
	const char *col = colon ? colon + 1 : "";
	size_t len = strlen(col), off = (size_t)(col - v);

	memset(c, 0, sizeof *c);
	c->n = 1;
	c->index[0] = 1;
	c->bad = -1;
	*path_len = colon ? (size_t)(colon - v) : strlen(v);
	if (*path_len == 0)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, 1,
				    "%s names no file (at=FILE[:COLUMN])", w->text);
	if (!colon)
		return 0;
	if (len == 0 || len >= MOB_DATA_NAME_MAX)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off - 1,
				    len + 1,
				    "%s: a column is a number from 1 or a header name of at most %d characters",
				    w->text, MOB_DATA_NAME_MAX - 1);
	if (strspn(col, "0123456789") < len) {
		c->index[0] = 0;
		memcpy(c->name[0], col, len + 1);
		return 0;
	}
	c->index[0] = atoi(col);
	if (c->index[0] < 1 || len > 6)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off, len,
				    "column %s in %s: columns are numbered from 1",
				    col, w->text);
	return 0;
}

/* Every x must be a finite positive value of the axis (as a log range's
 * ends must be), and not below the quantity's smallest z0; an error
 * names the data row (comments and blank lines not counted). */
static int at_check_points(mob_session *s, const mob_qparse *qp,
			   const double *x, size_t n, size_t path_len,
			   mob_error *e)
{
	const mob_quantity_desc *qd = mob_quantity_of(qp->rq.q);
	const mob_axis_key *ax = mob_quantity_axis(qd, qp->rq.axis);
	const mob_word *w = qp->at_word;
	double R = mob_session_set(s)->p.R;

	for (size_t i = 0; i < n; i++) {
		if (!(isfinite(x[i]) && x[i] > 0))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    path_len,
					    "'%.*s' data row %zu: %s = %g, but at= needs finite %s values > 0",
					    (int)path_len, w->value, i + 1,
					    ax->key, x[i], ax->key);
		if (qd->min_in_R > 0 && x[i] / R < qd->min_in_R * (1 - 1e-15))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    path_len,
					    "'%.*s' data row %zu: %s = %g m is below what %s covers: at least %gR (R = %g m)",
					    (int)path_len, w->value, i + 1,
					    ax->key, x[i], qd->name,
					    qd->min_in_R, R);
	}
	return 0;
}

/* The x range of the request: exactly the points of x, owned by qp. */
static void at_take_points(mob_qparse *qp, double *x, size_t n)
{
	mob_range *r = &qp->rq.range;

	r->x = qp->at_x = x;
	r->n = (long)n;
	r->lo = r->hi = x[0];
	for (size_t i = 1; i < n; i++) {
		r->lo = fmin(r->lo, x[i]);
		r->hi = fmax(r->hi, x[i]);
	}
}

/* Reads the at= word's file; a column named after an axis of the
 * quantity (omega=) puts the x values on that axis. */
static int take_at(mob_session *s, const mob_quantity_desc *qd,
		   mob_qparse *qp, mob_error *e)
{
	const mob_word *w = qp->at_word;
	double *v[MOB_DATA_MAX_COLS] = { NULL };
	char path_text[PATH_MAX], buf[PATH_MAX];
	mob_data_cols c;
	const mob_axis_key *ax;
	const char *path;
	size_t path_len, n;

	if (at_alone(qp, e) || at_column(w, &c, &path_len, e))
		return -1;
	if (path_len >= sizeof path_text)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, path_len,
				    "%s: the file name is too long", w->text);
	memcpy(path_text, w->value, path_len);
	path_text[path_len] = '\0';
	path = mob_session_path(s, path_text, buf, sizeof buf, e);
	if (!path)
		return at_error(e, w, 0, path_len);
	if (mob_datafile_read_cols(path, &c, v, &n, e))
		return c.bad >= 0 && w->value[path_len] == ':'
			       ? at_error(e, w, path_len + 1,
					  strlen(w->value) - path_len - 1)
			       : at_error(e, w, 0, path_len);
	/* (reading numbers a named column: look at the name) */
	ax = c.name[0][0] ? axis_find(qd->axes, c.name[0]) : NULL;
	if (ax)
		qp->rq.axis = ax->axis;
	if (at_check_points(s, qp, v[0], n, path_len, e)) {
		free(v[0]);
		return -1;
	}
	at_take_points(qp, v[0], n);
	return 0;
}

void mob_args_qparse_free(mob_qparse *qp)
{
	free(qp->at_x);
	qp->at_x = NULL;
	qp->rq.range.x = NULL;
}

/* A bare par or perp. */
static int is_direction(const mob_word *w)
{
	return !w->value && (!strcmp(w->text, "par") || !strcmp(w->text, "perp"));
}

/* Fills qp from words[first..] with the quantity's defaults. */
int mob_args_parse_quantity(mob_session *s, mob_command_line *cl, int first,
			    const mob_quantity_desc *qd, int scan,
			    mob_qparse *qp, mob_error *e)
{
	mob_qspecs qs;
	mob_range given;

	memset(qp, 0, sizeof *qp);
	qp->rq.q = qd->q;
	qp->rq.axis = qd->axes[0].key ? qd->axes[0].axis : MOB_AX_NONE;
	qp->rq.range = qd->def;
	if (qd->def_in_R) {
		qp->rq.range.lo *= mob_session_set(s)->p.R;
		qp->rq.range.hi *= mob_session_set(s)->p.R;
	}
	if (scan)
		qp->rq.range.n = 81;
	qp->rq.K = mob_session_set(s)->p.K;
	qp->max_rows = scan ? MOB_MAX_SCAN : MOB_MAX_ROWS;
	if (qd->no_dir) {	/* one component: the options start here */
		if (first < cl->n && is_direction(&cl->w[first]))
			return mob_error_at(e, MOB_ERR_COMMAND, cl->w[first].off,
					    cl->w[first].len,
					    "%s takes no direction (it has one component); drop '%s'",
					    qd->name, cl->w[first].text);
		first--;
	} else if (first >= cl->n)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[first - 1].off + cl->w[first - 1].len -
					    cl->w[0].off,
				    "%s needs a direction (par or perp)",
				    qd->name);
	else if (mob_args_parse_dir(&cl->w[first], &qp->rq.dir, e))
		return -1;
	given = qp->rq.range;
	mob_args_quantity_specs(qd, scan, &qs);
	if (parse_options(s, cl, first + 1, qd, &qs, qp, e) ||
	    (qp->at_word && take_at(s, qd, qp, e)))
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
	if (check_range(qp, e) || check_range_R(s, qp, e) ||
	    check_order(qp, e) || check_exact(s, qp, e))
		return -1;
	return scan ? check_scan_ends(s, qp, e) : 0;
}

const mob_quantity_desc *mob_args_quantity_word(const mob_word *w,
						unsigned use, const char *what,
						mob_error *e)
{
	const mob_quantity_desc *qd = mob_quantity_find(w->text);
	char names[160];

	if (qd && (qd->uses & use) == use)
		return qd;
	mob_quantity_names(use, names, sizeof names);
	mob_args_bad_word(e, w, what, names);
	return NULL;
}
