/* args.c - the words of a command into values and requests (args.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "args.h"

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


static const mob_axis_key freq_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ },
	{ "beta", MOB_AX_BETA, MOB_DIM_NONE },
	{ "betab", MOB_AX_BETAB, MOB_DIM_NONE },
	{ NULL, 0, 0 }
};
static const mob_axis_key psd_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ },
	{ NULL, 0, 0 }
};
static const mob_axis_key time_axes[] = {
	{ "t", MOB_AX_T, MOB_DIM_TIME },
	{ NULL, 0, 0 }
};
static const mob_axis_key no_axes[] = { { NULL, 0, 0 } };


static const mob_quantity_info quantities[] = {
	{ MOB_Q_MOBILITY, freq_axes, { 1, 1e8, 81, 0 }, 1, 0, 0 },
	{ MOB_Q_MSD, time_axes, { 1e-7, 10, 81, 0 }, 1, 1, 0 },
	{ MOB_Q_VACF, time_axes, { 1e-7, 0.1, 61, 0 }, 0, 1, 0 },
	{ MOB_Q_PSD, psd_axes, { 1, 1e6, 61, 0 }, 1, 0, 1 },
	{ MOB_Q_TD, no_axes, { 0, 0, 1, 0 }, 1, 1, 0 },
	{ MOB_Q_MINALPHA, no_axes, { 0, 0, 1, 0 }, 1, 1, 0 },
};

static const char *const model_names[] = { "steady", "unsteady", NULL };
static const char *const bending_names[] = { "exact", "fit", NULL };

/* The parameter a scan word names (w is KEY=A..B), or NULL. */
static const mob_param_desc *scan_key_find(const mob_word *w)
{
	return w->value ? mob_param_desc_find(w->text, mob_args_key_len(w))
			: NULL;
}

static const mob_axis_key *axis_find(const mob_axis_key *axes, const mob_word *w)
{
	for (; axes->key; axes++)
		if (mob_args_key_is(w, axes->key))
			return axes;
	return NULL;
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

/* An option common to quantity commands (model, bending, K, n, lin). */
static int parse_common(mob_session *s, const mob_quantity_info *qi,
			const mob_word *w, mob_qparse *qp, mob_error *e)
{
	int choice;

	if (!w->value && (!strcmp(w->text, "lin") || !strcmp(w->text, "log"))) {
		qp->rq.range.lin = !strcmp(w->text, "lin");
		qp->lin_given = 1;
		return 0;
	}
	if (mob_args_key_is(w, "n")) {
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
	if (qi->has_model && mob_args_key_is(w, "model")) {
		if (mob_args_parse_choice(w, model_names, &choice, "steady, unsteady", e))
			return -1;
		qp->rq.model = (mob_model_kind)choice;
		return 0;
	}
	if (qi->has_bending && mob_args_key_is(w, "bending")) {
		if (mob_args_parse_choice(w, bending_names, &choice, "exact, fit", e))
			return -1;
		qp->rq.bending = (mob_bending_kind)choice;
		return 0;
	}
	if (qi->has_K && mob_args_key_is(w, "K"))
		return mob_args_parse_number(s, w, w->value, strlen(w->value), 0,
				    MOB_DIM_TENSION, 0, &qp->rq.K, e);
	return 1; /* not a common option */
}

/* Allowed option keys of a quantity, for messages. */
static void allowed_keys(const mob_quantity_info *qi, int scan, char *buf,
			 size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (const mob_axis_key *a = qi->axes; a->key && !scan; a++)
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
			 const mob_quantity_info *qi, int scan, mob_qparse *qp,
			 mob_error *e)
{
	char allowed[160];

	for (int i = first; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];
		const mob_axis_key *ax = scan ? NULL : axis_find(qi->axes, w);
		int r;

		if (ax || (scan && w->value && scan_key_find(w))) {
			mob_dim dim = ax ? ax->dim : MOB_DIM_NONE;

			if (qp->range_word)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "%s: only one range may be given (already %s)",
						    w->text, qp->range_word->text);
			if (scan) {
				qp->rq.scan = scan_key_find(w);
				dim = qp->rq.scan->dim;
			} else {
				qp->rq.axis = ax->axis;
			}
			qp->range_word = w;
			if (mob_args_parse_range(s, w, dim, &qp->rq.range, &qp->is_range,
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
		return mob_args_bad_word(e, w, w->value ? "unknown option '%s' (allowed: %s)"
					       : "unexpected word '%s' (allowed: %s)",
				allowed);
	}
	return 0;
}

/* Fills qp from words[first..] with the quantity's defaults. */
int mob_args_parse_quantity(mob_session *s, mob_command_line *cl, int first,
			  const mob_quantity_info *qi, int scan, mob_qparse *qp,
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
	if (mob_args_parse_dir(&cl->w[first], &qp->rq.dir, e))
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

const mob_quantity_info *mob_args_quantity_of(mob_quantity q)
{
	for (size_t i = 0; i < sizeof quantities / sizeof quantities[0]; i++)
		if (quantities[i].q == q)
			return &quantities[i];
	return NULL;
}
