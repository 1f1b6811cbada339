/* estimate_cmd.c - `estimate psd|msd TRAJ ...`: option words into the
 * estimators' settings, the trace read strictly, the table written as
 * every quantity's (formats, units line, > FILE).  No numerics here. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "datafile.h"
#include "estimate.h"
#include "estimate_cmd.h"
#include "table.h"

#define TRACE_MAX_POINTS 100000000L /* bounded by MOB_DATA_MAX_BYTES anyway */
#define MSD_MAX_LAGS 10000L

/* Which estimator takes an option: the high bits of its spec's id. */
enum { FOR_PSD = 0x100, FOR_MSD = 0x200, KEY_MASK = 0xff };
enum { E_DT, E_FS, E_USING, E_BLOCKS, E_WINDOW, E_DETREND, E_SIDED,
       E_LAGS, E_N };

static const char *const window_names[] = { "none", "hann", NULL };
static const char *const sided_names[] = { "two", "one", NULL };

static const mob_option_spec specs[] = {
	{ "dt", MOB_OPT_NUMBER, NULL, MOB_DIM_TIME, "from t",
	  "sampling interval: the file is x alone (column using=); without dt= or fs= column 1 is t, evenly spaced", E_DT | FOR_PSD | FOR_MSD },
	{ "fs", MOB_OPT_NUMBER, NULL, MOB_DIM_FREQUENCY, "",
	  "sampling frequency, instead of dt= (dt = 1/fs)", E_FS | FOR_PSD | FOR_MSD },
	{ "using", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "2 (1 with dt=)",
	  "the column of x", E_USING | FOR_PSD | FOR_MSD },
	{ "blocks", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "100",
	  "psd: raw periodogram points averaged into each output point (adjacent frequencies of one transform, Berg-Sorensen & Flyvbjerg 2004); n says how many; err = psd/sqrt(n) (window=none), the standard error of a mean of n exponential variables", E_BLOCKS | FOR_PSD },
	{ "window", MOB_OPT_CHOICE, window_names, MOB_DIM_NONE, "none",
	  "psd: none | hann (the spectrum divided by the window's mean power; err then counts the correlation of neighbouring points, about sqrt(35/18) more)", E_WINDOW | FOR_PSD },
	{ "detrend", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "psd: take out the least-squares line of x (the mean always goes)", E_DETREND | FOR_PSD },
	{ "sided", MOB_OPT_CHOICE, sided_names, MOB_DIM_NONE, "two",
	  "psd: two: S(omega) in m^2 s as the psd command (int S domega/2pi = <x^2>); one: P(f) = 2 S in m^2/Hz (int_0^inf P df = <x^2>)", E_SIDED | FOR_PSD },
	{ "lags", MOB_OPT_RANGE, NULL, MOB_DIM_TIME, "dt..(N/10) dt",
	  "msd: the lag times, log-spaced and rounded to distinct whole steps; err from the covariance of Brownian motion's time-averaged MSD (Qian, Sheetz & Elson 1991, one dimension)", E_LAGS | FOR_MSD },
	{ "n", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "30",
	  "msd: the number of lags (fewer when short ones round to the same step)", E_N | FOR_MSD },
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

const mob_option_spec *mob_estimate_cmd_specs(void)
{
	return specs;
}

/* What the words say; a word pointer is kept to put a caret on it. */
typedef struct est_args {
	unsigned kind;                 /* FOR_PSD or FOR_MSD */
	const mob_word *traj, *blocks_w, *lags_w, *step_w;
	double dt;                     /* 0: from the t column */
	long using_col, blocks, npts;
	int window, detrend, sided_one;
	mob_range lags;
	int lags_given;
} est_args;

/* The estimators, one row each. */
typedef struct est_kind {
	const char *name;
	unsigned mask;
	int (*run)(mob_session *s, const est_args *a, const double *x,
		   size_t n, double dt, mob_error *e);
} est_kind;

static int at(mob_error *e, const mob_word *w, mob_errkind kind,
	      const char *msg)
{
	return mob_error_at(e, kind, w->off, w->len, "%s", msg);
}

/* Moves a message the reader made (no position) onto word w. */
static int on_word(mob_error *e, const mob_word *w)
{
	e->has_pos = 1;
	e->off = w->off;
	e->len = w->len;
	return -1;
}

static int parse_count(const mob_word *w, long max, long *v, mob_error *e)
{
	char *end;
	long c = strtol(w->value, &end, 10);

	if (end == w->value || *end || c < 1 || c > max)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s must be a whole number in 1..%ld", w->text,
				    max);
	*v = c;
	return 0;
}

static int parse_step(mob_session *s, const mob_option_spec *o,
		      const mob_word *w, est_args *a, mob_error *e)
{
	double v;

	if (mob_args_parse_step(s, w, o->dim, &a->step_w, &v, e))
		return -1;
	a->dt = (o->id & KEY_MASK) == E_FS ? 1 / v : v;
	return 0;
}

/* One option word into a; the spec says which estimator takes it. */
static int parse_option(mob_session *s, const mob_word *w, est_args *a,
			mob_error *e)
{
	const mob_option_spec *o = mob_option_find(specs, w->text,
		w->value ? mob_args_key_len(w) : strlen(w->text));
	char allowed[200], v[64];
	int choice, is_range;

	if (!o || !(o->id & a->kind) || mob_option_has_value(o) != !!w->value) {
		size_t k = 0;
		mob_option_spec mine[sizeof specs / sizeof specs[0]];

		for (const mob_option_spec *p = specs; p->key; p++)
			if (p->id & a->kind)
				mine[k++] = *p;
		mine[k].key = NULL;
		mob_option_keys_text(mine, allowed, sizeof allowed);
		return mob_args_bad_word(e, w, "unknown option '%s' (allowed: %s)",
					 allowed);
	}
	switch (o->id & KEY_MASK) {
	case E_DT:
	case E_FS:
		return parse_step(s, o, w, a, e);
	case E_USING:
		return parse_count(w, 1000, &a->using_col, e);
	case E_BLOCKS:
		a->blocks_w = w;
		return parse_count(w, LONG_MAX / 2, &a->blocks, e);
	case E_N:
		return parse_count(w, MSD_MAX_LAGS, &a->npts, e);
	case E_DETREND:
		a->detrend = 1;
		return 0;
	case E_WINDOW:
	case E_SIDED:
		mob_option_choices_text(o, ", ", v, sizeof v);
		if (mob_args_parse_choice(w, o->choices, &choice, v, e))
			return -1;
		if ((o->id & KEY_MASK) == E_WINDOW)
			a->window = choice;
		else
			a->sided_one = choice == 1;
		return 0;
	case E_LAGS:
		a->lags_w = w;
		a->lags_given = 1;
		if (mob_args_parse_range(s, w, o->dim, &a->lags, &is_range, e))
			return -1;
		if (!(a->lags.lo > 0) || a->lags.hi < a->lags.lo)
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "lags=%s must be A..B with 0 < A <= B",
					    w->value);
		return 0;
	}
	return 0;
}

/* The trace's x (and its dt, from dt=/fs= or the t column). */
static int read_trace(mob_session *s, const est_args *a, double **x,
		      size_t *n, double *dt, mob_error *e)
{
	char buf[4096];
	const char *path = mob_session_path(s, a->traj->text, buf, sizeof buf, e);
	int tcol = a->dt > 0 ? 0 : 1;
	long xcol = a->using_col ? a->using_col : a->dt > 0 ? 1 : 2;
	double *t;
	size_t bad;

	if (!path)
		return on_word(e, a->traj);
	if (mob_datafile_read_trace(path, tcol, (int)xcol,
				    (size_t)TRACE_MAX_POINTS, &t, x, n, e))
		return on_word(e, a->traj);
	*dt = a->dt;
	if (*n < 2 || tcol == 0) {
		free(t);
		if (*n < 2) {
			free(*x);
			return mob_error_at(e, MOB_ERR_IO, a->traj->off,
					    a->traj->len,
					    "'%s' has %zu sample: a trace needs two or more",
					    a->traj->text, *n);
		}
		return 0;
	}
	if (mob_estimate_grid_dt(t, *n, dt, &bad)) {
		mob_error_at(e, MOB_ERR_IO, a->traj->off, a->traj->len,
			     "'%s' is not evenly sampled: t goes from %g to %g at row %zu (the shortest step is %g s; a gap or a repeat in t)",
			     a->traj->text, t[bad - 1], t[bad], bad + 1, *dt);
		free(t);
		free(*x);
		return -1;
	}
	free(t);
	return 0;
}

/* Writes points as a table f psd err n or t msd err n. */
static int write_points(mob_session *s, const char **names,
			const char **units, const mob_est_point *p, size_t n,
			mob_error *e)
{
	mob_table t;

	mob_table_begin(&t, s->out, s->table_format, s->precision, names,
			units, 4, s->tables++ == 0);
	for (size_t i = 0; i < n; i++) {
		double row[4] = { p[i].x, p[i].val, p[i].err, (double)p[i].n };

		if (mob_table_row(&t, row, 4))
			break;
	}
	if (ferror(s->out) || fflush(s->out))
		return mob_error_set(e, MOB_ERR_IO, "cannot write the table");
	return 0;
}

static int run_psd(mob_session *s, const est_args *a, const double *x,
		   size_t n, double dt, mob_error *e)
{
	static const char *names[] = { "f", "psd", "err", "n" };
	const char *units[] = { "Hz", a->sided_one ? "m^2/Hz" : "m^2.s",
				a->sided_one ? "m^2/Hz" : "m^2.s", "1" };
	mob_psd_opts o = { dt, (size_t)a->blocks, (mob_window)a->window,
			   a->detrend, !a->sided_one };
	size_t np = mob_estimate_psd_points(n, o.block);
	mob_est_point *p;
	int status;

	if (np < 2) {
		const mob_word *w = a->blocks_w ? a->blocks_w : a->traj;

		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "fewer than 2 blocks: %zu samples give %zu raw periodogram points, blocks=%ld of them a block (allowed: blocks < %zu)",
				    n, n / 2, a->blocks, n / 2);
	}
	p = malloc(np * sizeof *p);
	if (!p || mob_estimate_psd(x, n, &o, p)) {
		free(p);
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "out of memory for the periodogram of %zu samples", n);
	}
	status = write_points(s, names, units, p, np, e);
	free(p);
	return status;
}

static int run_msd(mob_session *s, const est_args *a, const double *x,
		   size_t n, double dt, mob_error *e)
{
	static const char *names[] = { "t", "msd", "err", "n" };
	static const char *units[] = { "s", "m^2", "m^2", "1" };
	double lo = a->lags_given ? a->lags.lo / dt : 1;
	double hi = a->lags_given ? a->lags.hi / dt : (double)(n / 10 ? n / 10 : 1);
	size_t *lags, nl;
	mob_est_point *p;
	int status;

	if (!(llround(lo) >= 1 && llround(hi) <= (long long)n - 1)) {
		const mob_word *w = a->lags_given ? a->lags_w : a->traj;

		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "lags %g..%g s outside what %zu samples at dt = %g s allow: %g..%g s",
				    lo * dt, hi * dt, n, dt, dt, (double)(n - 1) * dt);
	}
	lags = malloc((size_t)a->npts * sizeof *lags);
	p = malloc((size_t)a->npts * sizeof *p);
	if (!lags || !p) {
		free(lags);
		free(p);
		return mob_error_set(e, MOB_ERR_NUMERIC, "out of memory");
	}
	nl = mob_estimate_msd_lags((size_t)llround(lo), (size_t)llround(hi),
				   (size_t)a->npts, lags);
	mob_estimate_msd(x, n, dt, lags, nl, p);
	status = write_points(s, names, units, p, nl, e);
	free(lags);
	free(p);
	return status;
}

static const est_kind kinds[] = {
	{ "psd", FOR_PSD, run_psd },
	{ "msd", FOR_MSD, run_msd },
};

static const est_kind *kind_of(const mob_word *w)
{
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (!strcmp(w->text, kinds[i].name))
			return &kinds[i];
	return NULL;
}

int mob_estimate_cmd(mob_session *s, mob_command_line *cl, mob_error *e)
{
	est_args a = { .blocks = 100, .npts = 30 };
	const est_kind *k;
	double *x, dt;
	size_t n;
	int status;

	if (cl->n < 2)
		return at(e, &cl->w[0], MOB_ERR_COMMAND,
			  "estimate needs what to estimate (psd, msd) and a trace file");
	k = kind_of(&cl->w[1]);
	if (!k)
		return mob_args_bad_word(e, &cl->w[1],
					 "cannot estimate '%s' (allowed: %s)",
					 "psd, msd");
	if (cl->n < 3 || cl->w[2].value)
		return at(e, &cl->w[cl->n < 3 ? 1 : 2], MOB_ERR_COMMAND,
			  "estimate needs a trace file (columns t x, or x with dt= or fs=)");
	a.kind = k->mask;
	a.traj = &cl->w[2];
	for (int i = 3; i < cl->n; i++)
		if (parse_option(s, &cl->w[i], &a, e))
			return -1;
	if (read_trace(s, &a, &x, &n, &dt, e))
		return -1;
	status = k->run(s, &a, x, n, dt, e);
	free(x);
	return status;
}
