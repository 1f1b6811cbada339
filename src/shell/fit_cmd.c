/* fit_cmd.c - `fit QUANTITY DIR data=FILE free=KEY,.. ...`: the words
 * into a fit problem (fit.h), the data read and checked line by line,
 * the result written as a table with comment lines.  No numerics here. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "atomic.h"
#include "datafile.h"
#include "estimate.h"
#include "fit.h"
#include "fit_cmd.h"
#include "table.h"

enum { F_DATA, F_USING, F_FREE, F_RANGE, F_BLOCKS, F_FS, F_LIKE, F_SIDED,
       F_AS, F_DT, F_TRAP, F_CURVE };

/* Which form takes an option: fit psd|msd (data=) or fit traj. */
enum { FOR_DATA = 0x100, FOR_TRAJ = 0x200, KEY_MASK = 0xff };

static const char *const like_names[] = { "gamma", "lsq", NULL };
static const char *const sided_names[] = { "two", "one", NULL };

const mob_option_spec mob_fit_cmd_specs[] = {
	{ "data", MOB_OPT_FILE, NULL, MOB_DIM_NONE, "",
	  "psd, msd: the data file (required): a blocked spectrum of estimate psd (columns f psd err n), an MSD of estimate msd (t msd err n), or any table; a spectrum in the psd command's two-sided S (sided=one for P(f) = 2 S); in a script relative to it", F_DATA | FOR_DATA },
	{ "using", MOB_OPT_TEXT, NULL, MOB_DIM_NONE, "1:2",
	  "psd, msd: X:Y[:ERR] columns (numbers from 1 or header names); with ERR the fit weighs by these absolute errors (chi2 not rescaled); msd without ERR: the column named err (estimate msd's); traj: the column of x (default 2, 1 with dt= or fs=)", F_USING | FOR_DATA | FOR_TRAJ },
	{ "free", MOB_OPT_TEXT, NULL, MOB_DIM_NONE, "",
	  "KEY,KEY,.. fitted (required): any parameter of the set (the keys of set, C included), scale (the theory times scale: detector calibration) and noise (an additive floor); the others stay as the current set has them, ka = C ks when the set keeps C", F_FREE | FOR_DATA | FOR_TRAJ },
	{ "f", MOB_OPT_RANGE, NULL, MOB_DIM_FREQUENCY, "all",
	  "psd, traj: fit only the points with f in A..B", F_RANGE | FOR_DATA | FOR_TRAJ },
	{ "t", MOB_OPT_RANGE, NULL, MOB_DIM_TIME, "all",
	  "msd: fit only the points with t in A..B", F_RANGE | FOR_DATA },
	{ "blocks", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "column n",
	  "psd without ERR: each point is the mean of N raw periodogram points, sigma = theory/sqrt(N) iterated (Berg-Sorensen & Flyvbjerg 2004); by default N comes from a column named n (estimate psd's)", F_BLOCKS | FOR_DATA },
	{ "fs", MOB_OPT_NUMBER, NULL, MOB_DIM_FREQUENCY, "none",
	  "psd: the sampling frequency of the trace the spectrum came from: the theory is folded by aliasing, S_d(f) = sum over m of S(f + m fs) (Berg-Sorensen & Flyvbjerg 2004), which is what a periodogram of samples estimates; every f must be <= fs/2; traj: the sampling frequency of the trace, instead of dt=", F_FS | FOR_DATA | FOR_TRAJ },
	{ "like", MOB_OPT_CHOICE, like_names, MOB_DIM_NONE, "gamma",
	  "psd of a blocked spectrum: gamma, the likelihood of means of n exponential points (Gamma of shape n; sigma = theory/sqrt(n) iterated to its maximum, unbiased); lsq, Berg-Sorensen & Flyvbjerg's least squares sum n (1 - psd/theory)^2 in one pass (biases an amplitude by 1/n)", F_LIKE | FOR_DATA },
	{ "sided", MOB_OPT_CHOICE, sided_names, MOB_DIM_NONE, "two",
	  "psd: two: the data are S(omega) in m^2 s, as the psd command and estimate psd by default; one: P(f) = 2 S in m^2/Hz (estimate psd sided=one)", F_SIDED | FOR_DATA },
	{ "as", MOB_OPT_TEXT, NULL, MOB_DIM_NONE, "",
	  "make a set NAME of the current one with the fitted parameters (the current set stays current)", F_AS | FOR_DATA | FOR_TRAJ },
	{ "curve", MOB_OPT_FILE, NULL, MOB_DIM_NONE, "",
	  "write the data and the fit to FILE, a table f y err residual group: a row per point with group data (y the data, err its sigma, residual = (y - fit)/err), then one with group fit (y the fitted theory, folded as fitted, err and residual 0); plot it with panel data FILE using=1:2 by=5 lines=fit, residuals with using=1:4", F_CURVE | FOR_DATA | FOR_TRAJ },
	{ "dt", MOB_OPT_NUMBER, NULL, MOB_DIM_TIME, "from t",
	  "traj: the sampling interval (the file is then x alone); without dt= or fs= column 1 is t, evenly spaced", F_DT | FOR_TRAJ },
	{ "trap", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "traj: the bead is in the set's trap K (the positions are fitted); without it the particle is free and its increments are fitted (K is not used)", F_TRAP | FOR_TRAJ },
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

/* What the words say; a word pointer is kept to put a caret on it. */
typedef struct fit_args {
	const mob_fit_model *model;
	mob_dir dir;
	const mob_word *data_w, *using_w, *free_w, *range_w, *blocks_w, *as_w;
	const mob_word *fs_w, *like_w, *curve_w;
	int traj;           /* fit traj: TRAJ is traj_w */
	const mob_word *traj_w, *step_w; /* the trace; its dt= or fs= */
	int trap;
	long x_col;         /* traj: the column of x, 0: the default */
	double fs;          /* 0: no folding */
	mob_fit_like like;
	int one_sided;
	mob_range range;
	long blocks;
	int nfree;
	mob_fit_key keys[MOB_FIT_MAX_FREE];
	size_t key_off[MOB_FIT_MAX_FREE], key_len[MOB_FIT_MAX_FREE]; /* in
					  the line, for a caret at a key */
	mob_data_cols cols;
	int has_err;        /* using= named an ERR column */
	mob_fit_weight weight; /* what the third column holds */
	const char *err_col; /* its text in using= */
	int err_len;
} fit_args;

/* The data, checked, and the points kept (inside the range). */
typedef struct fit_data {
	double *v[MOB_DATA_MAX_COLS];  /* x, y, err or n, line numbers */
	size_t n;
	double *x, *y, *w;             /* the kept points */
	size_t kept;
} fit_data;

static void fit_data_free(fit_data *d)
{
	for (int k = 0; k < MOB_DATA_MAX_COLS; k++)
		free(d->v[k]);
	free(d->x);
	free(d->y);
	free(d->w);
}

/* An error on part [off, off + len) of w's value. */
static int value_at(mob_error *e, const mob_word *w, size_t off, size_t len)
{
	e->has_pos = 1;
	e->off = w->value_off + off;
	e->len = len ? len : 1;
	return -1;
}

/* ---- free=KEY,KEY -------------------------------------------------------- */

/* The free keys, "R z0 ... K scale noise", into buf. */
static const char *free_names(char *buf, size_t size)
{
	int n;
	const mob_fit_extra *x = mob_fit_extras(&n);
	size_t used = (size_t)snprintf(buf, size, "%s", mob_param_names());

	for (int i = 0; i < n && used < size; i++)
		used += (size_t)snprintf(buf + used, size - used, " %s",
					 x[i].name);
	return buf;
}

static int same_key(const mob_fit_key *a, const mob_fit_key *b)
{
	return a->param == b->param && a->extra == b->extra;
}

/* One key text[0..len) at offset off of the free= value. */
static int parse_key(const mob_word *w, const char *text, size_t len,
		     size_t off, fit_args *a, mob_error *e)
{
	mob_fit_key k = { mob_param_find(text, len),
			  mob_fit_extra_find(text, len) };
	char names[200];

	if (!k.param && !k.extra)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off,
				    len ? len : 1,
				    "unknown free key '%.*s' in %s (allowed: %s)",
				    (int)len, text, w->text,
				    free_names(names, sizeof names));
	for (int j = 0; j < a->nfree; j++)
		if (same_key(&a->keys[j], &k))
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + off, len,
					    "free key '%.*s' is given twice in %s",
					    (int)len, text, w->text);
	if (a->nfree == MOB_FIT_MAX_FREE)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off, len,
				    "at most %d free keys", MOB_FIT_MAX_FREE);
	a->key_off[a->nfree] = w->value_off + off;
	a->key_len[a->nfree] = len;
	a->keys[a->nfree++] = k;
	return 0;
}

static int parse_free(const mob_word *w, fit_args *a, mob_error *e)
{
	const char *v = w->value;

	a->free_w = w;
	for (size_t off = 0;;) {
		size_t len = strcspn(v + off, ",");

		if (parse_key(w, v + off, len, off, a, e))
			return -1;
		if (!v[off + len])
			return 0;
		off += len + 1;
	}
}

/* ---- using=X:Y[:ERR] ----------------------------------------------------- */

/* Column k of a->cols from text[0..len): a number from 1 or a name. */
static int parse_column(const mob_word *w, const char *text, size_t len,
			size_t off, int k, fit_args *a, mob_error *e)
{
	mob_data_cols *c = &a->cols;

	if (len == 0 || len >= MOB_DATA_NAME_MAX)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off,
				    len ? len : 1,
				    "%s: a column is a number from 1 or a header name of at most %d characters (using=X:Y[:ERR])",
				    w->text, MOB_DATA_NAME_MAX - 1);
	if (strspn(text, "0123456789") >= len) {
		c->index[k] = len <= 6 ? atoi(text) : 0;
		if (c->index[k] < 1)
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + off, len,
					    "column '%.*s' in %s: columns are numbered from 1",
					    (int)len, text, w->text);
		return 0;
	}
	c->index[k] = 0;
	memcpy(c->name[k], text, len);
	c->name[k][len] = '\0';
	return 0;
}

static int parse_using(const mob_word *w, fit_args *a, mob_error *e)
{
	const char *v = w->value;
	int k = 0;

	a->using_w = w;
	for (size_t off = 0;; k++) {
		size_t len = strcspn(v + off, ":");

		if (k == 3)
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + off - 1,
					    strlen(v) - off + 1,
					    "%s: at most three columns X:Y:ERR", w->text);
		if (parse_column(w, v + off, len, off, k, a, e))
			return -1;
		a->err_col = v + off;
		a->err_len = (int)len;
		if (!v[off + len])
			break;
		off += len + 1;
	}
	if (k < 1)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(v),
				    "%s needs X:Y or X:Y:ERR", w->text);
	a->has_err = k == 2;
	return 0;
}

/* ---- the words ----------------------------------------------------------- */

static int parse_count(const mob_word *w, long *v, mob_error *e)
{
	char *end;
	long c = strtol(w->value, &end, 10);

	if (end == w->value || *end || c < 1 || c > LONG_MAX / 2)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s must be a whole number >= 1", w->text);
	*v = c;
	return 0;
}

/* A new set's name: free, no preset's, room for it. */
static int check_as(mob_session *s, const mob_word *w, mob_error *e)
{
	const char *name = w->value;

	if (!mob_set_name_ok(name))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(name) ? strlen(name) : 1,
				    "bad set name '%s' in %s (a letter, then letters, digits, _ or -, at most %d)",
				    name, w->text, MOB_SET_NAME_MAX - 1);
	if (mob_session_find(s, name) || mob_preset_find(name))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(name),
				    "%s: '%s' is %s (drop it first, or pick another name)",
				    w->text, name,
				    mob_preset_find(name) ? "a preset's name"
							  : "a set already");
	if (s->nsets == MOB_MAX_SETS)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "too many sets (the limit is %d)",
				     MOB_MAX_SETS);
	return 0;
}

/* fs=, like=, sided=: options of a spectrum (a model that folds). */
static int parse_spectrum_option(mob_session *s, const mob_option_spec *o,
				 const mob_word *w, fit_args *a, mob_error *e)
{
	char v[64];
	int choice;

	if (!a->model->fold)
		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "%s: fit %s is not of a spectrum, %s= is for fit psd",
				    w->text, a->model->name, o->key);
	if ((o->id & KEY_MASK) == F_FS) {
		a->fs_w = w;
		if (mob_args_parse_number(s, w, w->value, strlen(w->value), 0,
					  o->dim, 0, &a->fs, e))
			return -1;
		if (!(a->fs > 0) || !isfinite(a->fs))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "%s must be positive and finite (the sampling frequency)",
					    w->text);
		return 0;
	}
	mob_option_choices_text(o, ", ", v, sizeof v);
	if (mob_args_parse_choice(w, o->choices, &choice, v, e))
		return -1;
	if ((o->id & KEY_MASK) == F_LIKE) {
		a->like_w = w;
		a->like = choice ? MOB_FIT_LIKE_LSQ : MOB_FIT_LIKE_GAMMA;
	} else {
		a->one_sided = choice == 1;
	}
	return 0;
}

#define FIT_NSPECS (sizeof mob_fit_cmd_specs / sizeof mob_fit_cmd_specs[0])

/* The rows of this form (fit psd|msd or fit traj) copied to mine (of
 * FIT_NSPECS), NULL-key-terminated. */
static const mob_option_spec *form_specs(const fit_args *a,
					 mob_option_spec *mine)
{
	unsigned form = a->traj ? FOR_TRAJ : FOR_DATA;
	size_t k = 0;

	for (const mob_option_spec *p = mob_fit_cmd_specs; p->key; p++)
		if ((unsigned)p->id & form)
			mine[k++] = *p;
	mine[k].key = NULL;
	return mine;
}

/* fit traj's dt= or fs=: one of them, positive. */
static int parse_step(mob_session *s, const mob_option_spec *o,
		      const mob_word *w, fit_args *a, mob_error *e)
{
	double v;

	if (mob_args_parse_step(s, w, o->dim, &a->step_w, &v, e))
		return -1;
	a->fs = (o->id & KEY_MASK) == F_FS ? v : 1 / v;
	return 0;
}

static int parse_option(mob_session *s, const mob_word *w, fit_args *a,
			mob_error *e)
{
	mob_option_spec mine[FIT_NSPECS];
	const mob_option_spec *o = mob_option_of_word(form_specs(a, mine), w, e);
	int is_range;

	if (!o)
		return -1;
	if (a->traj) {
		switch (o->id & KEY_MASK) {
		case F_DT:
		case F_FS:
			return parse_step(s, o, w, a, e);
		case F_TRAP:
			a->trap = 1;
			return 0;
		case F_USING:
			return parse_count(w, &a->x_col, e);
		}
	}
	switch (o->id & KEY_MASK) {
	case F_DATA:
		a->data_w = w;
		return 0;
	case F_USING:
		return parse_using(w, a, e);
	case F_FREE:
		return parse_free(w, a, e);
	case F_RANGE:
		if (!mob_args_key_is(w, a->model->x_name))
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%s: fit %s takes a range of %s (%s=A..B)",
					    w->text, a->model->name,
					    a->model->x_name, a->model->x_name);
		if (a->range_w)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%s: only one range may be given (already %s)",
					    w->text, a->range_w->text);
		a->range_w = w;
		if (mob_args_parse_range(s, w, o->dim, &a->range, &is_range, e))
			return -1;
		if (a->range.hi < a->range.lo)
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "%s must be A..B with A <= B", w->text);
		return 0;
	case F_BLOCKS:
		if (a->model->weight != MOB_FIT_W_COUNT)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%s: fit %s weighs by its %s column, blocks= is for a blocked spectrum (fit psd)",
					    w->text, a->model->name,
					    a->model->weight_col);
		a->blocks_w = w;
		return parse_count(w, &a->blocks, e);
	case F_FS:
	case F_LIKE:
	case F_SIDED:
		return parse_spectrum_option(s, o, w, a, e);
	case F_AS:
		a->as_w = w;
		return check_as(s, w, e);
	case F_CURVE:
		a->curve_w = w;
		return 0;
	}
	return 0;
}

/* fit traj TRAJ DIR free=.. [trap] [dt=..|fs=..] [using=COL] [f=A..B]
 * [as=NAME]: the spectrum's row, whose theory is folded. */
static int parse_traj_words(mob_session *s, mob_command_line *cl,
			    fit_args *a, mob_error *e)
{
	a->traj = 1;
	a->model = mob_fit_model_find("psd");
	a->weight = MOB_FIT_W_COUNT;
	if (cl->n < 4 || cl->w[2].value)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[cl->n - 1].off + cl->w[cl->n - 1].len -
					    cl->w[0].off,
				    "fit traj needs a trace and a direction (fit traj TRAJ par|perp free=KEY,.. [trap])");
	a->traj_w = &cl->w[2];
	if (mob_args_parse_dir(&cl->w[3], &a->dir, e))
		return -1;
	for (int i = 4; i < cl->n; i++)
		if (parse_option(s, &cl->w[i], a, e))
			return -1;
	if (!a->free_w)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[3].off + cl->w[3].len - cl->w[0].off,
				    "fit traj needs free=KEY,.. (fit traj %s %s free=KEY,..)",
				    cl->w[2].text, cl->w[3].text);
	return 0;
}

static int parse_words(mob_session *s, mob_command_line *cl, fit_args *a,
		       mob_error *e)
{
	char names[64];

	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "fit needs a quantity, a direction, data=FILE and free=KEY,..");
	if (!strcmp(cl->w[1].text, "traj"))
		return parse_traj_words(s, cl, a, e);
	a->model = mob_fit_model_find(cl->w[1].text);
	mob_fit_model_names(names, sizeof names);
	if (!a->model)
		return mob_args_bad_word(e, &cl->w[1],
					 "cannot fit '%s' (allowed: %s, traj)", names);
	if (cl->n < 3)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[1].off,
				    cl->w[1].len,
				    "fit %s needs a direction (par or perp)",
				    a->model->name);
	if (mob_args_parse_dir(&cl->w[2], &a->dir, e))
		return -1;
	for (int i = 3; i < cl->n; i++)
		if (parse_option(s, &cl->w[i], a, e))
			return -1;
	if (!a->data_w || !a->free_w)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[2].off + cl->w[2].len - cl->w[0].off,
				    "fit needs %s (fit %s %s data=FILE free=KEY,..)",
				    a->data_w ? "free=KEY,.." : "data=FILE",
				    a->model->name, cl->w[2].text);
	if (a->has_err && a->blocks_w)
		return mob_error_at(e, MOB_ERR_COMMAND, a->blocks_w->off,
				    a->blocks_w->len,
				    "%s: the weights already come from the ERR column of %s",
				    a->blocks_w->text, a->using_w->text);
	a->weight = a->has_err ? MOB_FIT_W_ERR
		    : a->blocks_w ? MOB_FIT_W_COUNT : a->model->weight;
	if (a->like_w && a->weight != MOB_FIT_W_COUNT)
		return mob_error_at(e, MOB_ERR_COMMAND, a->like_w->off,
				    a->like_w->len,
				    "%s: the weights come from the ERR column of %s; like= is for a blocked spectrum (a column n or blocks=N)",
				    a->like_w->text, a->using_w->text);
	return 0;
}

/* ---- the data ------------------------------------------------------------ */

/* The columns to read: X, Y, then ERR, or the model's weight column
 * by name (n, err) unless blocks= gives the weights. */
static void data_columns(fit_args *a)
{
	mob_data_cols *c = &a->cols;

	c->bad = -1;
	if (!a->using_w) {
		c->index[0] = 1;
		c->index[1] = 2;
	}
	c->n = a->blocks_w ? 2 : 3;
	if (!a->has_err && !a->blocks_w) {
		c->index[2] = 0;
		snprintf(c->name[2], sizeof c->name[2], "%s",
			 a->model->weight_col);
	}
}

static int no_weights(const fit_args *a, const char *path, mob_error *e)
{
	return mob_error_at(e, MOB_ERR_COMMAND, a->data_w->value_off,
			    strlen(a->data_w->value),
			    "'%s' gives no weights: no column named %s (as estimate %s writes); give using=X:Y:ERR%s",
			    path, a->model->weight_col, a->model->name,
			    a->model->weight == MOB_FIT_W_COUNT
				    ? ", or blocks=N for a spectrum of means of N raw points"
				    : "");
}

/* A message on the data word about line `line` of the file. */
static int bad_line(const fit_args *a, double line, mob_error *e,
		    const char *what, double v, const char *rule)
{
	return mob_error_at(e, MOB_ERR_IO, a->data_w->value_off,
			    strlen(a->data_w->value),
			    "'%s' line %.0f: %s = %g %s", a->data_w->value, line,
			    what, v, rule);
}

/* Every row: finite numbers, x > 0, y > 0 for a spectrum, err > 0,
 * n >= 1; the first row that fails names its line. */
static int check_rows(const fit_args *a, const fit_data *d, mob_error *e)
{
	const char *wname = a->has_err ? "err" : a->model->weight_col;
	double *line = d->v[a->cols.n];

	for (size_t i = 0; i < d->n; i++) {
		double x = d->v[0][i], y = d->v[1][i];
		double w = a->cols.n > 2 ? d->v[2][i] : 1;

		if (!isfinite(x) || !isfinite(y) || !isfinite(w))
			return bad_line(a, line[i], e,
					!isfinite(x) ? a->model->x_name
					: !isfinite(y) ? a->model->y_name : wname,
					!isfinite(x) ? x : !isfinite(y) ? y : w,
					"(fit needs finite numbers)");
		if (!(x > 0))
			return bad_line(a, line[i], e, a->model->x_name, x,
					"must be > 0");
		if (!(y > 0))
			return bad_line(a, line[i], e, a->model->y_name, y,
					a->model->y_positive);
		if (a->weight == MOB_FIT_W_ERR && !(w > 0))
			return bad_line(a, line[i], e, wname, w,
					"must be > 0 (an error of 0 or less weighs a point infinitely or not at all)");
		if (a->weight == MOB_FIT_W_COUNT && !a->blocks_w && !(w >= 1))
			return bad_line(a, line[i], e, wname, w,
					"must be >= 1 (raw points in the block)");
	}
	return 0;
}

/* An f as printed at the Nyquist frequency may be above fs/2 by its
 * rounding to `precision` digits (6 at least). */
#define NYQUIST_ROUNDING 1e-6

static int above_nyquist(const fit_args *a, double f, double line,
			 mob_error *e)
{
	return mob_error_at(e, MOB_ERR_COMMAND, a->fs_w->off, a->fs_w->len,
			    "'%s' line %.0f: f = %g Hz is above the Nyquist frequency fs/2 = %g Hz of %s (a spectrum of samples at fs ends there; fit f=A..%gHz, or give the fs of the trace)",
			    a->data_w->value, line, f, 0.5 * a->fs,
			    a->fs_w->text, 0.5 * a->fs);
}

/* x inside the range given (every x when none is). */
static int in_range(const fit_args *a, double x)
{
	return !a->range_w || (x >= a->range.lo && x <= a->range.hi);
}

/* A spectrum of samples at fs= ends at fs/2: the first point of the
 * range above it is refused by line. */
static int check_nyquist(const fit_args *a, const fit_data *d, mob_error *e)
{
	for (size_t i = 0; a->fs_w && i < d->n; i++) {
		double x = d->v[0][i];

		if (in_range(a, x) && x > 0.5 * a->fs * (1 + NYQUIST_ROUNDING))
			return above_nyquist(a, x, d->v[a->cols.n][i], e);
	}
	return 0;
}

/* How one source of points weighs row i, and how its message names the
 * points when too few are kept. */
typedef struct keep_rule {
	double (*weight)(const fit_args *a, const fit_data *d, size_t i);
	const char *verb, *noun, *why;
} keep_rule;

/* A data file's row: its ERR or n column, or blocks= for all. */
static double file_weight(const fit_args *a, const fit_data *d, size_t i)
{
	return a->cols.n > 2 ? d->v[2][i] : (double)a->blocks;
}

/* A raw periodogram point is one exponential point: n = 1. */
static double periodogram_weight(const fit_args *a, const fit_data *d,
				 size_t i)
{
	(void)a, (void)d, (void)i;
	return 1;
}

static const keep_rule file_points = {
	file_weight, "has", "point", " (chi2 needs a degree of freedom)"
};
static const keep_rule periodogram_points = {
	periodogram_weight, "gives", "periodogram point", ""
};

/* The points of d->v inside the range into d->x, d->y and d->w (weights
 * by the rule); more than the free keys must be kept. */
static int keep_points(const fit_args *a, const keep_rule *rule,
		       fit_data *d, mob_error *e)
{
	const char *source = a->traj ? a->traj_w->text : a->data_w->value;

	d->x = malloc(d->n * sizeof *d->x);
	d->y = malloc(d->n * sizeof *d->y);
	d->w = malloc(d->n * sizeof *d->w);
	if (!d->x || !d->y || !d->w)
		return mob_error_set(e, MOB_ERR_NUMERIC, "out of memory");
	d->kept = 0;
	for (size_t i = 0; i < d->n; i++) {
		if (!in_range(a, d->v[0][i]))
			continue;
		d->x[d->kept] = d->v[0][i];
		d->y[d->kept] = d->v[1][i];
		d->w[d->kept++] = rule->weight(a, d, i);
	}
	if (d->kept > (size_t)a->nfree)
		return 0;
	return mob_error_at(e, MOB_ERR_COMMAND, a->free_w->off, a->free_w->len,
			    "'%s' %s %zu %s%s%s%s: fewer than the %d free keys plus one%s",
			    source, rule->verb, d->kept, rule->noun,
			    d->kept == 1 ? "" : "s", a->range_w ? " in " : "",
			    a->range_w ? a->range_w->text : "", a->nfree,
			    rule->why);
}

static int read_data(mob_session *s, fit_args *a, fit_data *d,
		     mob_error *e)
{
	char buf[PATH_MAX];
	const char *path = mob_session_path(s, a->data_w->value, buf,
					    sizeof buf, e);

	if (!path)
		return value_at(e, a->data_w, 0, strlen(a->data_w->value));
	data_columns(a);
	if (mob_datafile_read_cols_lines(path, &a->cols, d->v, &d->n, e)) {
		if (a->cols.bad == 2 && !a->has_err)
			return no_weights(a, a->data_w->value, e);
		if (a->cols.bad >= 0 && a->using_w)
			return value_at(e, a->using_w, 0,
					strlen(a->using_w->value));
		return value_at(e, a->data_w, 0, strlen(a->data_w->value));
	}
	return check_rows(a, d, e) || check_nyquist(a, d, e) ||
	       keep_points(a, &file_points, d, e) ? -1 : 0;
}

/* ---- fit traj's trace ------------------------------------------------------ */

#define TRAJ_MAX_POINTS 100000000L  /* bounded by MOB_DATA_MAX_BYTES anyway */

/* An error on the trace's word. */
static int on_traj(const fit_args *a, mob_error *e)
{
	if (!e->has_pos) {
		e->has_pos = 1;
		e->off = a->traj_w->off;
		e->len = a->traj_w->len;
	}
	return -1;
}

/* The trace's x and its sampling frequency (given, or from an even t
 * column) into *x, *n and a->fs. */
static int read_trace_x(mob_session *s, fit_args *a, double **x, size_t *n,
			mob_error *e)
{
	char buf[PATH_MAX];
	const char *path = mob_session_path(s, a->traj_w->text, buf,
					    sizeof buf, e);
	int tcol = a->step_w ? 0 : 1;
	long xcol = a->x_col ? a->x_col : a->step_w ? 1 : 2;
	double *t = NULL, dt;
	size_t bad;

	if (!path || mob_datafile_read_trace(path, tcol, (int)xcol,
					     (size_t)TRAJ_MAX_POINTS, &t, x,
					     n, e))
		return on_traj(a, e);
	if (*n >= 4 && tcol && mob_estimate_grid_dt(t, *n, &dt, &bad)) {
		mob_error_at(e, MOB_ERR_IO, a->traj_w->off, a->traj_w->len,
			     "'%s' is not evenly sampled: t goes from %g to %g at row %zu (the shortest step is %g s; a gap or a repeat in t)",
			     a->traj_w->text, t[bad - 1], t[bad], bad + 1, dt);
		free(t);
		free(*x);
		return -1;
	}
	if (tcol && *n >= 4)
		a->fs = 1 / dt;
	free(t);
	if (*n >= 4)
		return 0;
	free(*x);
	return mob_error_at(e, MOB_ERR_IO, a->traj_w->off, a->traj_w->len,
			    "'%s' has %zu sample%s: fit traj needs four or more",
			    a->traj_w->text, *n, *n == 1 ? "" : "s");
}

/* The periodogram points of the trace inside f=A..B into d (n = 1). */
static int read_traj(mob_session *s, fit_args *a, fit_data *d, mob_error *e)
{
	double *x, *f, *y;
	size_t n, np;
	int status;

	if (a->trap && !(mob_session_set(s)->p.K > 0))
		return mob_error_at(e, MOB_ERR_COMMAND, a->traj_w->off,
				    a->traj_w->len,
				    "fit traj ... trap needs the set's trap K > 0 (set K=...)");
	for (int j = 0; j < a->nfree; j++)
		if (!a->trap && a->keys[j].param &&
		    mob_param_desc_id(a->keys[j].param) == MOB_P_K)
			return mob_error_at(e, MOB_ERR_COMMAND, a->key_off[j],
					    a->key_len[j],
					    "free key K is the trap's stiffness: a free particle has none (add trap, or leave K out)");
	if (read_trace_x(s, a, &x, &n, e))
		return -1;
	status = mob_fit_traj_points(x, n, 1 / a->fs, !a->trap, &f, &y, &np);
	free(x);
	if (status)
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "out of memory for the periodogram");
	d->v[0] = f;
	d->v[1] = y;
	d->n = np;
	return keep_points(a, &periodogram_points, d, e);
}

/* ---- the fit and its table ----------------------------------------------- */

static const char *key_unit(const fit_args *a, const mob_fit_key *k)
{
	if (k->param)
		return k->param->dim == MOB_DIM_NONE ? "1"
						      : mob_dim_si_unit(k->param->dim);
	return k->extra->id == MOB_FIT_NOISE ? a->model->y_unit : "1";
}

/* " (its typical range: 1e-12..100 N/m)" for a parameter key. */
static void typical_text(const fit_args *a, const mob_fit_key *k, char *buf,
			 size_t n)
{
	buf[0] = '\0';
	if (k->param)
		snprintf(buf, n, " (its typical range: %g..%g %s)",
			 k->param->typical_lo, k->param->typical_hi,
			 key_unit(a, k));
}

/* A fit that failed, as a message at the key at fault (or free=). */
static int fit_failed(const fit_args *a, const fit_data *d, int status,
		      const mob_fit_result *r, mob_error *e)
{
	const mob_word *w = a->free_w;
	const mob_fit_key *k = r->which >= 0 ? &a->keys[r->which] : NULL;
	size_t off = k ? a->key_off[r->which] : w->off;
	size_t len = k ? a->key_len[r->which] : w->len;
	char range[96];

	if (k)
		typical_text(a, k, range, sizeof range);
	switch (status) {
	case MOB_FIT_BAD_START:
		return mob_error_at(e, MOB_ERR_COMMAND, off, len,
				    "%s = %g %s cannot be fitted: it is fitted in log from the current set's value, which must be > 0 and finite%s (set %s=... first)",
				    mob_fit_key_name(k), r->from, key_unit(a, k),
				    k->param && k->param->rule == MOB_RULE_ABOVE_R
					    ? " above R" : "",
				    mob_fit_key_name(k));
	case MOB_FIT_MODEL_FAILED:
		return mob_error_at(e, MOB_ERR_NUMERIC, w->off, w->len,
				    "the theory cannot be computed at the start, %s = %g (data point %zu)",
				    a->model->x_name, d->x[r->point], r->point + 1);
	case MOB_FIT_RUNAWAY:
		return mob_error_at(e, MOB_ERR_NUMERIC, off, len,
				    "the fit does not converge: %s ran away from %g to %g %s%s; the data do not determine it: fix it, or start nearer",
				    mob_fit_key_name(k), r->from, r->to,
				    key_unit(a, k), range);
	}
	return mob_error_set(e, MOB_ERR_NUMERIC, "out of memory for the fit");
}

static void write_values(mob_session *s, const fit_args *a,
			 const mob_fit_result *r)
{
	static const char *names[] = { "param", "value", "stderr", "lo95",
				       "hi95", "unit" };
	static const char *units[] = { "-", "SI", "SI", "SI", "SI", "-" };
	int widths[6] = { 6, 0, 0, 0, 0, 6 };
	mob_table t;

	mob_table_begin_widths(&t, s->out, s->table_format, s->precision,
			       names, units, widths, 6, s->tables++ == 0);
	for (int j = 0; j < r->nfree; j++) {
		char b[4][64];
		const char *cells[6] = { mob_fit_key_name(&a->keys[j]), b[0], b[1],
					 b[2], b[3], key_unit(a, &a->keys[j]) };
		double v[4] = { r->value[j], r->stderr_[j], r->lo95[j],
				r->hi95[j] };

		for (int k = 0; k < 4; k++)
			mob_table_format(b[k], sizeof b[k], v[k], s->precision);
		mob_table_row_cells(&t, cells, 6);
	}
}

static void write_weights(mob_session *s, const fit_args *a,
			  const mob_fit_result *r)
{
	if (a->traj)
		fprintf(s->out, "# likelihood: Whittle, of the raw periodogram of the %s of '%s' (two-sided, Nyquist point left out; each point exponential about the folded theory: the Gamma likelihood of shape 1), maximized by weights sigma = theory recomputed %d time%s\n",
			a->trap ? "positions" : "increments", a->traj_w->text,
			r->reweights, r->reweights == 1 ? "" : "s");
	else if (a->weight == MOB_FIT_W_ERR)
		fprintf(s->out, "# weights: sigma = column %.*s of the data, absolute (chi2 not rescaled)\n",
			a->has_err ? a->err_len : (int)strlen(a->model->weight_col),
			a->has_err ? a->err_col : a->model->weight_col);
	else if (a->like == MOB_FIT_LIKE_LSQ)
		fprintf(s->out, "# weights: like=lsq, chi2 = sum n (1 - %s/theory)^2 with the theory varied in the denominator too (Berg-Sorensen & Flyvbjerg 2004), n %s; an amplitude is biased by 1/n (like=gamma is not)\n",
			a->model->y_name,
			a->blocks_w ? a->blocks_w->text : "from column n");
	else
		fprintf(s->out, "# weights: sigma = %s_theory/sqrt(n) (Berg-Sorensen & Flyvbjerg 2004), n %s, recomputed from the fit %d time%s until no key moved by %g stderr\n",
			a->model->y_name,
			a->blocks_w ? a->blocks_w->text : "from column n",
			r->reweights, r->reweights == 1 ? "" : "s",
			MOB_FIT_SETTLE);
}

static void write_comments(mob_session *s, const fit_args *a,
			   const mob_fit_result *r)
{
	int p = r->nfree;

	write_weights(s, a, r);
	if (a->fs > 0)
		fprintf(s->out, "# theory: folded by sampling at fs = %g Hz, S_d(f) = sum over m of S(f + m fs) (aliasing)\n",
			a->fs);
	if (a->model->note)
		fprintf(s->out, "# note: %s\n", a->model->note);
	fprintf(s->out, "# chi2 = %.6g, dof = %zu, chi2/dof = %.4g, support P(chi2 > observed) = %.4g\n",
		r->chi2, r->dof, r->chi2 / (double)r->dof, r->support);
	fprintf(s->out, "# stderr from %s at the fit, in the fitted coordinates (log v; z0: log(z0 - R); noise: linear); lo95..hi95 = those coordinates -+ 1.96 stderr\n",
		r->observed ? "the inverse observed information (the Hessian of -log L, central differences)"
			    : "(J^T J)^-1");
	if (a->traj && !r->observed)
		fprintf(s->out, "# warning: the observed information is not positive definite at the fit; stderr is from the expected information (J^T J)^-1\n");
	fprintf(s->out, "# correlation");
	for (int j = 0; j < p; j++)
		fprintf(s->out, "\t%s", mob_fit_key_name(&a->keys[j]));
	fputc('\n', s->out);
	for (int j = 0; j < p; j++) {
		fprintf(s->out, "# %s", mob_fit_key_name(&a->keys[j]));
		for (int m = 0; m < p; m++)
			fprintf(s->out, "\t%.4f", r->corr[j][m]);
		fputc('\n', s->out);
	}
	fprintf(s->out, "# condition number %.3g, %zu trust-region iterations\n",
		r->cond, r->iterations);
}

/* The warning of a near-singular covariance: which keys. */
static void warn_singular(mob_session *s, const fit_args *a,
			  const mob_fit_result *r)
{
	char keys[160];
	size_t used = 0;

	if (!(r->cond > MOB_FIT_SINGULAR))
		return;
	keys[0] = '\0';
	for (int j = 0; j < r->nfree; j++)
		if (r->weak[j])
			used += (size_t)snprintf(keys + used, sizeof keys - used,
						 "%s%s", used ? ", " : "",
						 mob_fit_key_name(&a->keys[j]));
	fprintf(s->out, "# warning: the covariance is near singular (condition number %.3g > %g): the data determine only a combination of %s, not each; fix all but one of them\n",
		r->cond, MOB_FIT_SINGULAR, keys);
	fprintf(s->msg, "warning: fit: the covariance is near singular (condition number %.3g): the data determine only a combination of %s\n",
		r->cond, keys);
}

/* The rows of curve=FILE: the points (group data), then the fit. */
static int write_curve_rows(mob_session *s, FILE *f, const fit_args *a,
			    const mob_fit_problem *pb, const double *fit)
{
	const char *names[] = { a->model->x_name, "y", "err", "residual",
				"group" };
	const char *units[] = { a->model->x_dim == MOB_DIM_TIME ? "s" : "Hz",
				a->model->y_unit, a->model->y_unit, "1", "-" };
	int widths[5] = { 0, 0, 0, 0, 5 };
	mob_table t;

	mob_table_begin_widths(&t, f, s->table_format, s->precision, names,
			       units, widths, 5, 1);
	for (int pass = 0; pass < 2; pass++)
		for (size_t i = 0; i < pb->n; i++) {
			double sig = pb->weight == MOB_FIT_W_ERR
				? pb->w[i] : fit[i] / sqrt(pb->w[i]);
			double v[4] = { pb->x[i], pass ? fit[i] : pb->y[i],
					pass ? 0 : sig,
					pass ? 0 : (pb->y[i] - fit[i]) / sig };
			char b[4][64];
			const char *cells[5] = { b[0], b[1], b[2], b[3],
						 pass ? "fit" : "data" };

			for (int k = 0; k < 4; k++)
				mob_table_format(b[k], sizeof b[k], v[k],
						 s->precision);
			if (mob_table_row_cells(&t, cells, 5))
				return -1;
		}
	return 0;
}

/* curve=FILE, written atomically. */
static int write_curve(mob_session *s, const fit_args *a,
		       const mob_fit_problem *pb, const mob_fit_result *r,
		       mob_error *e)
{
	const char *path = a->curve_w->value;
	double *fit = malloc(pb->n * sizeof *fit);
	char *tmp = NULL;
	FILE *f = NULL;
	int status = fit ? 0 : -1;

	if (!status && mob_fit_curve(pb, r, pb->x, pb->n, fit))
		status = mob_error_at(e, MOB_ERR_NUMERIC, a->curve_w->off,
				      a->curve_w->len,
				      "%s: the fitted theory cannot be computed at the data",
				      a->curve_w->text);
	if (!status && !(f = mob_atomic_open(path, &tmp)))
		status = -1;
	if (!status && write_curve_rows(s, f, a, pb, fit)) {
		mob_atomic_abort(f, tmp);
		status = -1;
	} else if (!status && mob_atomic_commit(f, tmp)) {
		status = -1;
	}
	free(tmp);
	free(fit);
	if (status && !e->kind)
		return mob_error_at(e, MOB_ERR_IO, a->curve_w->value_off,
				    strlen(path) ? strlen(path) : 1,
				    "cannot write '%s'", path);
	return status;
}

/* as=NAME: the current set with the fitted parameters. */
static void make_set(mob_session *s, const fit_args *a,
		     const mob_fit_result *r)
{
	mob_set fresh = *mob_session_set(s);

	snprintf(fresh.name, sizeof fresh.name, "%s", a->as_w->value);
	fresh.label[0] = '\0';
	for (int j = 0; j < r->nfree; j++)
		if (a->keys[j].param)
			mob_set_assign(&fresh, a->keys[j].param, r->value[j]);
	s->sets[s->nsets++] = fresh;
	fprintf(s->out, "# set %s holds the fitted parameters%s\n", fresh.name,
		r->scale != 1 || r->noise != 0
			? " (scale and noise belong to the data, not to the set)"
			: "");
}

static int run_fit(mob_session *s, const fit_args *a, const fit_data *d,
		   mob_error *e)
{
	const mob_set *cur = mob_session_set(s);
	mob_fit_problem pb = { a->model, a->dir, cur->p, cur->C, a->nfree,
			       { { 0 } }, d->x, d->y, d->w,
			       a->weight,
			       d->kept, a->fs, a->like, 0,
			       a->one_sided ? MOB_FIT_ONE_SIDED : MOB_FIT_TWO_SIDED };
	mob_fit_result r;
	int status;

	memcpy(pb.free, a->keys, sizeof a->keys);
	if (a->traj) {
		pb.observed = 1;
		pb.spectrum = a->trap ? MOB_FIT_TWO_SIDED : MOB_FIT_INCREMENTS;
		if (!a->trap)
			pb.start.K = 0;
	}
	status = mob_fit_run(&pb, &r);
	if (status)
		return fit_failed(a, d, status, &r, e);
	write_values(s, a, &r);
	write_comments(s, a, &r);
	if (a->model->note && a->weight == MOB_FIT_W_ERR)
		fprintf(s->msg, "warning: fit %s: %s\n", a->model->name,
			a->model->note);
	warn_singular(s, a, &r);
	if (a->curve_w && write_curve(s, a, &pb, &r, e))
		return -1;
	if (a->as_w)
		make_set(s, a, &r);
	if (ferror(s->out) || fflush(s->out))
		return mob_error_set(e, MOB_ERR_IO, "cannot write the table");
	return 0;
}

int mob_fit_cmd(mob_session *s, mob_command_line *cl, mob_error *e)
{
	fit_args a;
	fit_data d;
	int status;

	memset(&a, 0, sizeof a);
	memset(&d, 0, sizeof d);
	if (parse_words(s, cl, &a, e))
		return -1;
	status = a.traj ? read_traj(s, &a, &d, e) : read_data(s, &a, &d, e);
	if (!status)
		status = run_fit(s, &a, &d, e);
	fit_data_free(&d);
	return status;
}
