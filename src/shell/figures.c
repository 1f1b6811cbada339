/* figures.c - plot, scene, panel and render: the figure commands.  They
 * parse a panel's words (args.h for the quantity part), read data
 * overlays, and hand the scene to the scene layer (scene.h). */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "datafile.h"
#include "figure.h"
#include "figures.h"
#include "scene.h"
#include "state.h"

/* What each figure option sets (mob_option_spec.id); `parsers` below
 * holds, per id, the function that takes its value. */
enum {
	P_SETS, P_REF, P_INSET, P_PART, P_COMPONENT, P_MODELS, P_BENDINGS,
	P_DIRS, P_Y, P_DATA, P_USING, P_DATATITLE, P_BY, P_LINES, P_LABEL, P_GUIDES, P_XOVER,
	P_XSCALE, P_YSCALE, P_TITLE, P_XLABEL, P_YLABEL, P_XRANGE, P_YRANGE,
	P_LEGEND, P_SIZE, P_DPI, P_BACKEND, P_COUNT_
};

/* The figure options of one command as given.  The words are kept as
 * copies: take_plot_words compacts the command's word array, so a
 * pointer into it would come to name another word (the word's text
 * lives in the line's buffer and stays).  given[id] points at word[id]
 * when the option was given. */
typedef struct plot_words {
	mob_word word[P_COUNT_];
	const mob_word *given[P_COUNT_];
	const mob_word *data;    /* data=FILE (or plot data FILE) */
	mob_word data_w;
	mob_data_cols cols;      /* using=X:Y[:YERR | :XERR:YERR] */
	size_t using_off[MOB_DATA_MAX_COLS], using_len[MOB_DATA_MAX_COLS];
	int by;                  /* by=N: one curve per text of column N */
	const char *to;          /* `to FILE` */
	size_t to_off, to_len;
	const char *backend;
} plot_words;

static const char *const ref_names[] = { "bulk", "wall", "wall:exact", NULL };
static const char *const inset_names[] = { "alpha", "alpha@ul", "alpha@ur",
	"alpha@ll", "alpha@lr", "none", NULL };
static const char *const part_names[] = { "shear", "bending", "total", NULL };
static const char *const component_names[] = { "re", "im", NULL };
static const char *const model_names[] = { "steady", "unsteady", NULL };
static const char *const bending_names[] = { "exact", "fit", NULL };
static const char *const dir_names[] = { "par", "perp", NULL };
static const char *const scale_names[] = { "lin", "log", NULL };
static const char *const xover_names[] = { "T_s", "T_l", "T_b", "R", NULL };
static const char *const legend_names[] = { "auto", "on", "off",
	"topright", "topleft", "bottomleft", "bottomright", "none", NULL };
static const char *const backend_names[] = { "cairo", "gnuplot", NULL };

#define SPEC(key, kind, choices, def, doc, id) \
	{ key, kind, choices, MOB_DIM_NONE, def, doc, id }

/* The options of plot and panel besides those of the quantity. */
static const mob_option_spec plot_specs[] = {
	SPEC("sets", MOB_OPT_SETS, NULL, "current set", "sets to draw, comma-separated", P_SETS),
	SPEC("ref", MOB_OPT_LIST, ref_names, "none", "reference curves: the bulk and hard-wall limits of the quantity, where it has them; wall:exact, the exact steady hard wall (mobility, friction)", P_REF),
	SPEC("inset", MOB_OPT_CHOICE, inset_names, "none", "the local exponent in an inset (msd), where it hides no curve, or @ a corner (upper/lower left/right)", P_INSET),
	SPEC("part", MOB_OPT_LIST, part_names, "total", "parts drawn (mobility, vacf)", P_PART),
	SPEC("component", MOB_OPT_LIST, component_names, "re,im", "components drawn (mobility)", P_COMPONENT),
	SPEC("models", MOB_OPT_LIST, model_names, "", "one curve per model", P_MODELS),
	SPEC("bendings", MOB_OPT_LIST, bending_names, "", "one curve per bending form", P_BENDINGS),
	SPEC("dirs", MOB_OPT_LIST, dir_names, "", "one curve per direction (both in one panel: dirs=par,perp)", P_DIRS),
	SPEC("y", MOB_OPT_COLUMN, NULL, "by quantity", "the column of the quantity's table drawn as the curve, with its own axis label and scale", P_Y),
	SPEC("data", MOB_OPT_FILE, NULL, "", "points to overlay as markers, from a whitespace or CSV (, or ;) table (also: plot data FILE ...); in a script relative to it, as source", P_DATA),
	SPEC("using", MOB_OPT_TEXT, NULL, "1:2", "X:Y, X:Y:YERR or X:Y:XERR:YERR: the data file's columns (error bars), by number or header name", P_USING),
	SPEC("datatitle", MOB_OPT_TEXT, NULL, "", "legend entry of the data", P_DATATITLE),
	SPEC("by", MOB_OPT_COUNT, NULL, "", "one marker series per text of column N (e.g. bench's names)", P_BY),
	SPEC("lines", MOB_OPT_TEXT, NULL, "", "NAME,..: the groups of by= (which it needs) with these texts drawn as lines, not markers (fit curve=FILE's fit)", P_LINES),
	SPEC("label", MOB_OPT_TEXT, NULL, "", "panel label, e.g. (a)", P_LABEL),
	SPEC("guides", MOB_OPT_TEXT, NULL, "", "SLOPE@X:Y[:LABEL],...: power-law guide lines through (X, Y); SLOPE may be P/Q; LABEL defaults to the x symbol to the power, t^{-4/3}", P_GUIDES),
	SPEC("xover", MOB_OPT_CHOICE, xover_names, "", "plot x in units of the first set's scale (T_s, T_l, T_b on a time axis, R on a length axis; a vacf then as -phi T/D0 with that T)", P_XOVER),
	SPEC("xscale", MOB_OPT_CHOICE, scale_names, "by quantity", "x axis scale", P_XSCALE),
	SPEC("yscale", MOB_OPT_CHOICE, scale_names, "by quantity", "y axis scale", P_YSCALE),
	SPEC("title", MOB_OPT_TEXT, NULL, "", "panel title (markup: \\alpha, x_0, x^2)", P_TITLE),
	SPEC("xlabel", MOB_OPT_TEXT, NULL, "by quantity", "x-axis label (markup)", P_XLABEL),
	SPEC("ylabel", MOB_OPT_TEXT, NULL, "by quantity", "y-axis label (markup)", P_YLABEL),
	SPEC("xrange", MOB_OPT_TEXT, NULL, "auto", "A..B in the units of the x axis (1us..1s, 10Hz..1MHz) or SI; in units of the scale with xover=", P_XRANGE),
	SPEC("yrange", MOB_OPT_TEXT, NULL, "auto", "A..B", P_YRANGE),
	SPEC("legend", MOB_OPT_CHOICE, legend_names, "auto", "auto: a legend where it hides least when the panel has two entries or more; on: even for one; a corner: there; none or off: no legend", P_LEGEND),
	SPEC("size", MOB_OPT_TEXT, NULL, "800x600", "WxH pixels or WxHin inches", P_SIZE),
	SPEC("dpi", MOB_OPT_NUMBER, NULL, "96", "dots per inch for sizes in inches", P_DPI),
	SPEC("backend", MOB_OPT_CHOICE, backend_names, "cairo", "cairo | gnuplot (also writes FILE.gp and FILE.dat)", P_BACKEND),
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

_Static_assert(sizeof plot_specs / sizeof plot_specs[0] == P_COUNT_ + 1,
	       "one figure option spec per P_ id");

const mob_option_spec *mob_figures_plot_specs(void)
{
	return plot_specs;
}

int mob_figures_panel_takes(const mob_option_spec *o)
{
	return o->id != P_SIZE && o->id != P_DPI && o->id != P_BACKEND;
}

/* The word of option id, or NULL when it was not given. */
static const mob_word *option_word(const plot_words *pw, int id)
{
	return pw->given[id];
}

/* ---- values by kind ------------------------------------------------------ */

/* A choice's index in o's choices; an error naming them otherwise. */
static int choice_value(const mob_word *w, const mob_option_spec *o,
			int *choice, mob_error *e)
{
	char allowed[160];

	mob_option_choices_text(o, ", ", allowed, sizeof allowed);
	return mob_args_parse_choice(w, o->choices, choice, allowed, e);
}

/* A list's entries as bits, bit i for choice i; every entry must be one
 * of o's choices. */
static int list_value(const mob_word *w, const mob_option_spec *o,
		      unsigned *mask, mob_error *e)
{
	const char *p = w->value;
	char allowed[160];

	*mask = 0;
	while (*p) {
		size_t n = strcspn(p, ",");
		int i = mob_option_choice_index(o, p, n);

		if (i < 0) {
			mob_option_choices_text(o, ",", allowed, sizeof allowed);
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + (size_t)(p - w->value),
					    n, "unknown entry '%.*s' in %s (allowed: %s)",
					    (int)n, p, w->text, allowed);
		}
		*mask |= 1u << i;
		p += n + (p[n] == ',');
	}
	return 0;
}

/* The bits of the choices in mask: bits[i] for choice i. */
static unsigned bits_of(unsigned mask, const unsigned *bits, int n)
{
	unsigned out = 0;

	for (int i = 0; i < n; i++)
		if (mask & (1u << i))
			out |= bits[i];
	return out;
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

/* The dimension of the plotted x axis before any xover= (a scan's
 * parameter, or the quantity's range key). */
static mob_dim axis_dim(const mob_plot_spec *ps)
{
	const mob_axis_key *ax;

	if (ps->rq.scan)
		return ps->rq.scan->dim;
	ax = mob_quantity_axis(mob_quantity_of(ps->rq.q), ps->rq.axis);
	return ax ? ax->dim : MOB_DIM_NONE;
}

/* The dimension xrange= is typed in: that of the plotted x axis. */
static mob_dim x_dim(const mob_plot_spec *ps)
{
	if (ps->x_unit[0])
		return MOB_DIM_NONE; /* xover=: in units of a time or of R */
	if (ps->rq.scan && !strcmp(ps->rq.scan->name, "z0"))
		return MOB_DIM_NONE; /* z0 is drawn in units of R */
	return axis_dim(ps);
}

/* xrange=A..B in the x axis's units (xrange=1us..1s, xrange=10Hz..1MHz),
 * bare numbers in SI or in the axis's own scale (z0/R, t/T_s). */
static int parse_xrange(mob_session *s, const mob_word *w, mob_plot_spec *ps,
			mob_error *e)
{
	mob_range r;
	int is_range;

	if (mob_args_parse_range(s, w, x_dim(ps), &r, &is_range, e))
		return -1;
	if (!is_range || !(r.lo < r.hi) || !isfinite(r.lo) || !isfinite(r.hi))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%s needs A..B with A < B", w->text);
	ps->xrange[0] = r.lo;
	ps->xrange[1] = r.hi;
	return 0;
}

/* ---- taking each option ------------------------------------------------- */

/* Where a figure option's value goes: the panel's spec, or the words
 * kept for later (files, size, the x range). */
typedef struct plot_target {
	mob_plot_spec *ps;
	plot_words *pw;
} plot_target;

typedef struct plot_parser plot_parser;
typedef int (*plot_take_fn)(mob_session *s, const mob_word *w,
			    const mob_option_spec *o, const plot_parser *how,
			    plot_target *t, mob_error *e);

/* What an option needs to apply (plot_parser.needs). */
enum {
	NEEDS_THEORY = 1,  /* a quantity's curves, not a data panel alone */
	NEEDS_DATA = 2,    /* a data file (data=FILE or plot data FILE) */
	NEEDS_DIR = 4,     /* a quantity with directions (not coupling) */
	NEEDS_BY = 8       /* the groups of by= */
};

/* The function that takes an option's value; for those that store into
 * a field of the spec, the field and its size; the MOB_QOPT_* bit a
 * quantity must have for the option to apply, and its NEEDS_* bits. */
struct plot_parser {
	plot_take_fn take;
	size_t field, size;
	unsigned qopt, needs;
};

/* Options read once the whole command is known (the x range needs the
 * x axis, y= the quantity, size= and dpi= the scene): kept as given. */
static int take_later(mob_session *s, const mob_word *w,
		      const mob_option_spec *o, const plot_parser *how,
		      plot_target *t, mob_error *e)
{
	(void)s, (void)o, (void)how, (void)t, (void)w, (void)e;
	return 0;
}

static int take_sets(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	mob_plot_spec *ps = t->ps;
	const char *p = w->value;

	(void)o, (void)how;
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
		mob_session_warn_once(s, set);
		ps->sets[ps->nsets] = set->p;
		mob_set_legend(set, ps->set_labels[ps->nsets],
			       sizeof ps->set_labels[0]);
		snprintf(ps->set_names[ps->nsets++], 32, "%s", set->name);
		p += n + (p[n] == ',');
	}
	return 0;
}

/* ref=bulk,wall,wall:exact, or ref=none for none. */
static int take_refs(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	unsigned mask = 0;

	(void)s, (void)how;
	if (strcmp(w->value, "none") && list_value(w, o, &mask, e))
		return -1;
	t->ps->ref_bulk = (mask & 1) != 0;
	t->ps->ref_wall = (mask & 2) != 0;
	t->ps->ref_wall_exact = (mask & 4) != 0;
	return 0;
}

/* inset=alpha|none, alpha@ul|ur|ll|lr forcing a corner (values of
 * mob_inset_pos; without one the layout finds the emptiest place).  Its
 * own parse: a bad corner is named apart from a bad quantity. */
static int take_inset(mob_session *s, const mob_word *w,
		      const mob_option_spec *o, const plot_parser *how,
		      plot_target *t, mob_error *e)
{
	static const char *const corners[] = { "ur", "ul", "ll", "lr" };
	const char *at = strchr(w->value, '@');
	size_t n = at ? (size_t)(at - w->value) : strlen(w->value);
	mob_plot_spec *ps = t->ps;

	(void)s, (void)o, (void)how;
	if (!(n == 5 && !strncmp(w->value, "alpha", 5)) &&
	    !(!at && !strcmp(w->value, "none")))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, n,
				    "unknown inset '%.*s' in %s (allowed: alpha, "
				    "alpha@ul|ur|ll|lr, none)", (int)n, w->value,
				    w->text);
	ps->inset_alpha = n == 5;
	ps->inset_corner = 0;
	for (int i = 0; at && i < 4; i++)
		if (!strcmp(at + 1, corners[i]))
			ps->inset_corner = i + 1;
	if (at && !ps->inset_corner)
		return mob_error_at(e, MOB_ERR_COMMAND,
				    w->value_off + n + 1, strlen(at + 1),
				    "unknown corner '%s' in %s (allowed: ul, ur, "
				    "ll, lr: upper or lower, left or right)", at + 1,
				    w->text);
	return 0;
}

/* part=shear,bending,total and component=re,im: bits of ps->show. */
static int take_show(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	static const unsigned part_bits[] = { MOB_SHOW_SHEAR, MOB_SHOW_BENDING,
					      MOB_SHOW_TOTAL };
	static const unsigned component_bits[] = { MOB_SHOW_RE, MOB_SHOW_IM };
	int part = o->id == P_PART;
	unsigned keep = part ? MOB_SHOW_RE | MOB_SHOW_IM
			     : MOB_SHOW_SHEAR | MOB_SHOW_BENDING | MOB_SHOW_TOTAL;
	unsigned mask;

	(void)s, (void)how;
	if (list_value(w, o, &mask, e))
		return -1;
	t->ps->show = (t->ps->show & keep) |
		      bits_of(mask, part ? part_bits : component_bits,
			      part ? 3 : 2);
	return 0;
}

/* models=steady,unsteady and bendings=exact,fit: one curve per entry, in
 * the order of the choices (the index is the mob_model_kind or
 * mob_bending_kind). */
static int take_variants(mob_session *s, const mob_word *w,
			 const mob_option_spec *o, const plot_parser *how,
			 plot_target *t, mob_error *e)
{
	int models = o->id == P_MODELS;
	int *n = models ? &t->ps->nmodels : &t->ps->nbendings;
	int *list = models ? t->ps->models : t->ps->bendings;
	unsigned mask;

	(void)s, (void)how;
	if (list_value(w, o, &mask, e))
		return -1;
	*n = 0;
	for (int i = 0; i < 2; i++)
		if (mask & (1u << i))
			list[(*n)++] = i;
	return 0;
}

/* dirs=par,perp: one curve per direction, in that order. */
static int take_dirs(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	unsigned mask;

	(void)s, (void)how;
	if (list_value(w, o, &mask, e))
		return -1;
	t->ps->ndirs = 0;
	for (int d = MOB_PAR; d <= MOB_PERP; d++)
		if (mask & (1u << d))
			t->ps->dirs[t->ps->ndirs++] = (mob_dir)d;
	return 0;
}

static int take_data(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	(void)s, (void)o, (void)how, (void)e;
	t->pw->data_w = *w;
	t->pw->data = &t->pw->data_w;
	return 0;
}

/* One column of using=: a number from 1 to 64, or a header name. */
static int using_column(const char *p, size_t n, mob_data_cols *c, int k)
{
	char *end;
	long v = strtol(p, &end, 10);

	c->index[k] = 0;
	c->name[k][0] = '\0';
	if (n == 0 || n >= sizeof c->name[k])
		return -1;
	if (end == p + n)
		return v >= 1 && v <= 64 ? (c->index[k] = (int)v, 0) : -1;
	if (*p >= '0' && *p <= '9')
		return -1;
	snprintf(c->name[k], sizeof c->name[k], "%.*s", (int)n, p);
	return 0;
}

/* using=X:Y[:YERR] or X:Y:XERR:YERR, each a column number or name. */
static int take_using(mob_session *s, const mob_word *w,
		      const mob_option_spec *o, const plot_parser *how,
		      plot_target *t, mob_error *e)
{
	const char *p = w->value;
	plot_words *pw = t->pw;
	mob_data_cols *c = &pw->cols;

	(void)s, (void)o, (void)how;
	c->n = 0;
	for (;;) {
		size_t n = strcspn(p, ":");

		if (c->n == MOB_DATA_MAX_COLS || using_column(p, n, c, c->n))
			goto bad;
		pw->using_off[c->n] = w->value_off + (size_t)(p - w->value);
		pw->using_len[c->n++] = n;
		if (!p[n])
			break;
		p += n + 1;
	}
	if (c->n >= 2)
		return 0;
bad:
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "using = %s must be X:Y, X:Y:YERR or X:Y:XERR:YERR, columns numbered 1 to 64 or named by the header",
			    w->value);
}

static int take_by(mob_session *s, const mob_word *w,
		   const mob_option_spec *o, const plot_parser *how,
		   plot_target *t, mob_error *e)
{
	char *end;
	long k = strtol(w->value, &end, 10);

	(void)s, (void)o, (void)how;
	if (*end || k < 1 || k > 64)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "by = %s must be a column number from 1 to 64",
				    w->value);
	t->pw->by = (int)k;
	return 0;
}

static int take_text(mob_session *s, const mob_word *w,
		     const mob_option_spec *o, const plot_parser *how,
		     plot_target *t, mob_error *e)
{
	char *dst = (char *)t->ps + how->field;
	size_t n = how->size;

	(void)s, (void)o;
	if (strlen(w->value) >= n)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%.*s is too long (at most %zu bytes)",
				    (int)mob_args_key_len(w), w->text, n - 1);
	snprintf(dst, n, "%s", w->value);
	return 0;
}

/* A guide's slope: a number, or a fraction P/Q (-4/3). */
static double guide_slope(const char *p, char **end)
{
	double a = strtod(p, end), b;

	if (**end != '/')
		return a;
	b = strtod(*end + 1, end);
	return b != 0 ? a / b : NAN;
}

/* guides=SLOPE@X:Y[:LABEL],...: power-law guide lines through (X, Y),
 * in the plotted units; SLOPE may be a fraction (-4/3); LABEL (markup,
 * up to the next comma) is the legend entry, by default the x symbol
 * to the power. */
static int take_guides(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, const plot_parser *how,
		       plot_target *t, mob_error *e)
{
	mob_plot_spec *ps = t->ps;
	const char *p = w->value;

	(void)s, (void)o, (void)how;
	ps->nguides = 0;
	while (*p) {
		double *g = ps->guide[ps->nguides];
		char *lab = ps->guide_label[ps->nguides];
		char *end;

		if (ps->nguides == 4)
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "at most 4 guides");
		g[0] = guide_slope(p, &end);
		if (*end != '@')
			goto bad;
		g[1] = strtod(end + 1, &end);
		if (*end != ':')
			goto bad;
		g[2] = strtod(end + 1, &end);
		lab[0] = '\0';
		if (*end == ':') {
			size_t n = strcspn(end + 1, ",");

			if (n == 0 || n >= sizeof ps->guide_label[0])
				goto bad;
			snprintf(lab, sizeof ps->guide_label[0], "%.*s", (int)n,
				 end + 1);
			end += 1 + n;
		}
		if ((*end && *end != ',') || !isfinite(g[0]) || !(g[1] > 0) ||
		    !(g[2] > 0) || !isfinite(g[1]) || !isfinite(g[2]))
			goto bad;
		ps->nguides++;
		p = *end ? end + 1 : end;
	}
	return 0;
bad:
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off, strlen(w->value),
			    "guides = %s must be SLOPE@X:Y[:LABEL][,...] with X, Y > 0 (SLOPE a number or P/Q, LABEL at most %zu bytes)",
			    w->value, sizeof ps->guide_label[0] - 1);
}

static int take_xover(mob_session *s, const mob_word *w,
		      const mob_option_spec *o, const plot_parser *how,
		      plot_target *t, mob_error *e)
{
	int choice;

	(void)s, (void)how;
	if (choice_value(w, o, &choice, e))
		return -1;
	snprintf(t->ps->x_unit, sizeof t->ps->x_unit, "%s", o->choices[choice]);
	return 0;
}

/* xscale=, yscale=: the int at field, 1 linear, 2 log (0: by quantity). */
static int take_scale(mob_session *s, const mob_word *w,
		      const mob_option_spec *o, const plot_parser *how,
		      plot_target *t, mob_error *e)
{
	int choice;

	(void)s;
	if (choice_value(w, o, &choice, e))
		return -1;
	*(int *)((char *)t->ps + how->field) = choice + 1;
	return 0;
}

static int take_yrange(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, const plot_parser *how,
		       plot_target *t, mob_error *e)
{
	(void)s, (void)o, (void)how;
	t->ps->has_yrange = 1;
	return parse_pair(w, &t->ps->yrange[0], &t->ps->yrange[1], e);
}

static int take_xrange(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, const plot_parser *how,
		       plot_target *t, mob_error *e)
{
	(void)s, (void)o, (void)how, (void)w, (void)e;
	t->ps->has_xrange = 1; /* parsed once the x axis is known */
	return 0;
}

static int take_legend(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, const plot_parser *how,
		       plot_target *t, mob_error *e)
{
	/* the mob_legend_pos of each of legend_names */
	static const mob_legend_pos pos[] = { MOB_LEGEND_AUTO, MOB_LEGEND_AUTO,
		MOB_LEGEND_NONE, MOB_LEGEND_TOP_RIGHT, MOB_LEGEND_TOP_LEFT,
		MOB_LEGEND_BOTTOM_LEFT, MOB_LEGEND_BOTTOM_RIGHT, MOB_LEGEND_NONE };
	int choice;

	(void)s, (void)how;
	if (choice_value(w, o, &choice, e))
		return -1;
	t->ps->legend = pos[choice];
	t->ps->legend_on = choice != 0 && pos[choice] != MOB_LEGEND_NONE;
	return 0;
}

static int take_backend(mob_session *s, const mob_word *w,
			const mob_option_spec *o, const plot_parser *how,
			plot_target *t, mob_error *e)
{
	char allowed[64];

	(void)s, (void)how;
	if (mob_option_choice_index(o, w->value, strlen(w->value)) < 0) {
		mob_option_choices_text(o, ", ", allowed, sizeof allowed);
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "unknown backend '%s' (allowed: %s)",
				    w->value, allowed);
	}
	t->pw->backend = w->value;
	return 0;
}

#define FIELD(f) .field = offsetof(mob_plot_spec, f), \
		 .size = sizeof ((mob_plot_spec *)0)->f

/* Per option id, how its value is taken and where it applies. */
static const plot_parser parsers[P_COUNT_] = {
	[P_SETS] = { take_sets, .needs = NEEDS_THEORY },
	[P_REF] = { take_refs, .needs = NEEDS_THEORY },
	[P_INSET] = { take_inset, .qopt = MOB_QOPT_INSET, .needs = NEEDS_THEORY },
	[P_PART] = { take_show, .qopt = MOB_QOPT_PARTS, .needs = NEEDS_THEORY },
	[P_COMPONENT] = { take_show, .qopt = MOB_QOPT_COMPONENTS,
			  .needs = NEEDS_THEORY },
	[P_MODELS] = { take_variants, .qopt = MOB_QOPT_MODEL,
		       .needs = NEEDS_THEORY },
	[P_BENDINGS] = { take_variants, .qopt = MOB_QOPT_BENDING,
			 .needs = NEEDS_THEORY },
	[P_DIRS] = { take_dirs, .needs = NEEDS_THEORY | NEEDS_DIR },
	[P_Y] = { take_later, .needs = NEEDS_THEORY },
	[P_DATA] = { take_data },
	[P_USING] = { take_using, .needs = NEEDS_DATA },
	[P_DATATITLE] = { take_text, FIELD(data_title[0]), .needs = NEEDS_DATA },
	[P_BY] = { take_by, .needs = NEEDS_DATA },
	[P_LINES] = { take_text, FIELD(data_lines),
		      .needs = NEEDS_DATA | NEEDS_BY },
	[P_LABEL] = { take_text, FIELD(label) },
	[P_GUIDES] = { take_guides },
	[P_XOVER] = { take_xover, .needs = NEEDS_THEORY },
	[P_XSCALE] = { take_scale, FIELD(xscale) },
	[P_YSCALE] = { take_scale, FIELD(yscale) },
	[P_TITLE] = { take_text, FIELD(title) },
	[P_XLABEL] = { take_text, FIELD(xlabel) },
	[P_YLABEL] = { take_text, FIELD(ylabel) },
	[P_XRANGE] = { take_xrange },
	[P_YRANGE] = { take_yrange },
	[P_LEGEND] = { take_legend },
	[P_SIZE] = { take_later },
	[P_DPI] = { take_later },
	[P_BACKEND] = { take_backend },
};

int mob_figures_data_takes(const mob_option_spec *o)
{
	return !(parsers[o->id].needs & NEEDS_THEORY);
}

int mob_figures_dirless_takes(const mob_option_spec *o)
{
	return !(parsers[o->id].needs & NEEDS_DIR);
}

/* Applies one figure option (spec o) to the spec, keeping its word. */
static int plot_option(mob_session *s, const mob_word *w,
		       const mob_option_spec *o, mob_plot_spec *ps,
		       plot_words *pw, mob_error *e)
{
	plot_target t = { ps, pw };
	const plot_parser *p = &parsers[o->id];

	pw->word[o->id] = *w;
	pw->given[o->id] = &pw->word[o->id];
	return p->take(s, w, o, p, &t, e);
}

/* Takes the plot-only words (and `to FILE`) out of cl, applying them. */
static int take_plot_words(mob_session *s, mob_command_line *cl, int first,
			   mob_plot_spec *ps, plot_words *pw, mob_error *e)
{
	int n = first;
	const mob_word *to = NULL;

	for (int i = first; i < cl->n; i++) {
		mob_word *w = &cl->w[i];
		const mob_option_spec *o;

		if (!w->value && !strcmp(w->text, "to")) {
			if (to)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "to is given twice (first at column %zu)",
						    to->off + 1);
			to = w;
			if (i + 1 >= cl->n)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len, "to needs a file name");
			pw->to = cl->w[i + 1].text;
			pw->to_off = cl->w[i + 1].off;
			pw->to_len = cl->w[i + 1].len;
			i++;
			continue;
		}
		o = w->value ? mob_option_find(plot_specs, w->text,
					       mob_args_key_len(w)) : NULL;
		if (o) {
			const mob_word *first_given = option_word(pw, o->id);

			if (first_given)
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "%.*s is given twice (first as %s)",
						    (int)mob_args_key_len(w), w->text,
						    first_given->text);
			if (plot_option(s, w, o, ps, pw, e))
				return -1;
			continue;
		}
		cl->w[n++] = *w;
	}
	cl->n = n;
	return 0;
}

/* ---- what applies where ------------------------------------------------ */

/* The x scales of xover=: the first set's T_s, T_l, T_b for a time axis,
 * its R for a length axis (found by the choice's name). */
static double radius_of(const mob_params *p)
{
	return p->R;
}

static const struct xover_scale {
	const char *name;
	mob_dim dim;
	double (*of)(const mob_params *p);
} xover_scales[] = {
	{ "T_s", MOB_DIM_TIME, mob_T_s }, { "T_l", MOB_DIM_TIME, mob_T_l },
	{ "T_b", MOB_DIM_TIME, mob_T_b }, { "R", MOB_DIM_LENGTH, radius_of },
};

#define NXOVER (sizeof xover_scales / sizeof xover_scales[0])

/* A dimension as the word a message calls an axis by. */
static const char *axis_word(mob_dim dim)
{
	switch (dim) {
	case MOB_DIM_TIME: return "time";
	case MOB_DIM_LENGTH: return "length";
	case MOB_DIM_FREQUENCY: return "frequency";
	case MOB_DIM_ANGFREQ: return "angular-frequency";
	case MOB_DIM_NONE: return "dimensionless";
	default: return "parameter";
	}
}

/* xover=NAME: x in units of the first set's scale, which must be of the
 * x axis's dimension. */
static int apply_xover(mob_plot_spec *ps, const plot_words *pw, mob_error *e)
{
	const mob_word *w = option_word(pw, P_XOVER);
	const struct xover_scale *sc = NULL;
	mob_dim dim = axis_dim(ps);
	char allowed[64] = "";
	size_t used = 0;
	double u;

	if (!w)
		return 0;
	for (size_t i = 0; i < NXOVER; i++) {
		if (!strcmp(xover_scales[i].name, ps->x_unit))
			sc = &xover_scales[i];
		if (xover_scales[i].dim == dim)
			used += (size_t)snprintf(allowed + used, sizeof allowed - used,
						 "%s%s", used ? ", " : "",
						 xover_scales[i].name);
	}
	if (!sc || sc->dim != dim)
		return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
				    "%s does not apply to the %s axis %s (%s%s)",
				    w->text, axis_word(dim),
				    ps->rq.scan ? ps->rq.scan->name
				    : mob_quantity_axis(mob_quantity_of(ps->rq.q),
							ps->rq.axis)->key,
				    used ? "allowed there: " : "no xover= applies there",
				    allowed);
	u = sc->of(&ps->sets[0]);
	if (!(u > 0 && isfinite(u)))
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "xover=%s: the scale is %g in set %s (need 0 < scale < inf)",
				     ps->x_unit, u, ps->set_names[0]);
	ps->x_scale = u;
	return 0;
}

/* The plottable quantities with all bits of qopt, ", "-separated. */
static void quantities_with(unsigned qopt, char *buf, size_t n)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < nq && used < n; i++)
		if ((q[i].uses & MOB_QUSE_PLOT) && (q[i].options & qopt) == qopt)
			used += (size_t)snprintf(buf + used, n - used, "%s%s",
						 used ? ", " : "", q[i].name);
}

/* Why the option given as w (parser how) does not apply to quantity qd
 * (NULL: a data panel alone), written to why; 0 when it applies. */
static int not_applying(const plot_parser *how, const mob_quantity_desc *qd,
			int scan, const plot_words *pw, char *why, size_t n)
{
	char names[160];

	if ((how->needs & NEEDS_DATA) && !pw->data) {
		snprintf(why, n, "needs data=FILE (or plot data FILE)");
		return 1;
	}
	if ((how->needs & NEEDS_BY) && !pw->by) {
		snprintf(why, n, "needs by=N (the column whose texts make the groups it names)");
		return 1;
	}
	if ((how->needs & NEEDS_THEORY) && !qd) {
		snprintf(why, n, "does not apply to a data panel (it draws no quantity)");
		return 1;
	}
	if ((how->needs & NEEDS_DIR) && qd && qd->no_dir) {
		snprintf(why, n, "does not apply to %s (it takes no direction)",
			 qd->name);
		return 1;
	}
	if (qd && how->qopt && (qd->options & how->qopt) != how->qopt) {
		quantities_with(how->qopt, names, sizeof names);
		snprintf(why, n, "does not apply to %s%s (it applies to %s)",
			 scan ? "scan " : "", qd->name, names);
		return 1;
	}
	return 0;
}

/* y=COLUMN draws that column alone: part= and component= choose
 * among the quantity's own curves, and the references are values of
 * one column (mob_quantity_ref_column), so with another y they do not
 * apply. */
static int not_with_y(int id, const mob_quantity_desc *qd,
		      const mob_plot_spec *ps, const plot_words *pw,
		      char *why, size_t n)
{
	const mob_word *y = option_word(pw, P_Y);

	if (!y || !qd)
		return 0;
	if (id == P_PART || id == P_COMPONENT) {
		snprintf(why, n, "does not apply with %s (it draws that column alone)",
			 y->text);
		return 1;
	}
	if (id == P_REF && (ps->ref_bulk || ps->ref_wall || ps->ref_wall_exact) &&
	    strcmp(y->value, mob_quantity_ref_column(qd))) {
		snprintf(why, n, "does not apply with %s (the references are those of y=%s)",
			 y->text, mob_quantity_ref_column(qd));
		return 1;
	}
	return 0;
}

/* Whether quantity q draws reference i of ref_names (bulk, wall,
 * wall:exact): a column of its table, the constant hard-wall limit, or
 * the exact hard wall. */
static int has_ref(const mob_quantity_desc *q, int i)
{
	return i == 0 ? q->bulk_col != NULL
	     : i == 1 ? q->wall_col || (q->options & MOB_QOPT_WALL_LIMIT)
		      : q->wall_exact != NULL;
}

/* Each entry of ref=bulk,wall must be a reference qd has: an error at
 * the first that is not, naming the quantities that have it. */
static int check_refs(const mob_quantity_desc *qd, int scan,
		      const mob_word *w, mob_error *e)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);

	for (const char *p = w->value; *p; ) {
		size_t n = strcspn(p, ","), used = 0;
		int i = 0;
		char names[160] = "";

		while (ref_names[i] && !(strlen(ref_names[i]) == n &&
					 !strncmp(ref_names[i], p, n)))
			i++;
		if (ref_names[i] && !has_ref(qd, i)) {
			for (int k = 0; k < nq && used < sizeof names; k++)
				if ((q[k].uses & MOB_QUSE_PLOT) && has_ref(&q[k], i))
					used += (size_t)snprintf(names + used,
								 sizeof names - used, "%s%s",
								 used ? ", " : "", q[k].name);
			return mob_error_at(e, MOB_ERR_COMMAND,
					    w->value_off + (size_t)(p - w->value), n,
					    "%.*s in %s does not apply to %s%s (%.*s applies to %s)",
					    (int)n, p, w->text, scan ? "scan " : "",
					    qd->name, (int)n, p, names);
		}
		p += n + (p[n] == ',');
	}
	return 0;
}

/* Options given that do not apply here are errors at their word (an
 * inset on a PSD, part= on an MSD, using= without data=). */
static int check_applies(const mob_quantity_desc *qd, int scan,
			 const mob_plot_spec *ps, const plot_words *pw,
			 mob_error *e)
{
	char why[240];

	for (int id = 0; id < P_COUNT_; id++) {
		const mob_word *w = option_word(pw, id);

		if (!w || (id == P_INSET && !ps->inset_alpha))
			continue; /* inset=none asks for nothing */
		if (not_applying(&parsers[id], qd, scan, pw, why, sizeof why) ||
		    not_with_y(id, qd, ps, pw, why, sizeof why))
			return mob_error_at(e, MOB_ERR_COMMAND, w->off, w->len,
					    "%s %s", w->text, why);
	}
	return qd && option_word(pw, P_REF)
		       ? check_refs(qd, scan, option_word(pw, P_REF), e) : 0;
}

/* y=COLUMN: one column of the quantity's table drawn alone. */
static int take_y(const mob_quantity_desc *qd, const plot_words *pw,
		  mob_plot_spec *ps, mob_error *e)
{
	const mob_word *w = option_word(pw, P_Y);
	char allowed[200];

	if (!w)
		return 0;
	if (!mob_quantity_column(qd, w->value, strlen(w->value))) {
		mob_quantity_column_names(qd, ", ", allowed, sizeof allowed);
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "unknown column '%s' in %s (allowed: %s)",
				    w->value, w->text, allowed);
	}
	snprintf(ps->ycol, sizeof ps->ycol, "%s", w->value);
	return 0;
}

/* A unit as label markup: kT is k_BT, a u prefix is \mu (uN/m). */
static void unit_markup(const char *unit, char *buf, size_t n)
{
	if (!strcmp(unit, "kT"))
		snprintf(buf, n, "k_BT");
	else if (unit[0] == 'u' && unit[1])
		snprintf(buf, n, "\\mu{}%s", unit + 1);
	else
		snprintf(buf, n, "%s", unit);
}

/* A scan's x axis in the unit its range was typed in when that is a
 * unit (kb=1kT..100kT: in k_BT), else in SI (ps->x_scale, x_scan_unit);
 * z0 stays in units of R. */
static void scan_axis_unit(mob_session *s, const mob_qparse *qp,
			   mob_plot_spec *ps)
{
	const mob_word *w = qp->range_word;
	mob_dim dim = qp->rq.scan->dim;
	const char *dots = strstr(w->value, "..");
	char *unit, text[48];
	mob_error scratch;
	double f;

	snprintf(ps->x_scan_unit, sizeof ps->x_scan_unit, "%s",
		 mob_units_unit_text(dim));
	strtod(dots ? dots + 2 : w->value, &unit);
	if (!*unit || (size_t)snprintf(text, sizeof text, "1%s", unit) >= sizeof text ||
	    mob_args_parse_number(s, w, text, strlen(text), w->value_off, dim, 0,
				  &f, &scratch) || !(f > 0 && isfinite(f)))
		return;
	ps->x_scale = f;
	unit_markup(unit, ps->x_scan_unit, sizeof ps->x_scan_unit);
}

/* QUANTITY DIR [options] into ps (the words after the command name). */
static int parse_plot_spec(mob_session *s, mob_command_line *cl,
			   mob_plot_spec *ps, plot_words *pw, mob_error *e)
{
	const mob_quantity_desc *qd = NULL;
	char names[160];
	int first = 2, scan = 0;
	mob_set *cur = mob_session_set(s);
	mob_qparse qp;

	memset(ps, 0, sizeof *ps);
	ps->nsets = 1;
	ps->sets[0] = cur->p;
	snprintf(ps->set_names[0], 32, "%s", cur->name);
	mob_set_legend(cur, ps->set_labels[0], sizeof ps->set_labels[0]);
	ps->show = MOB_SHOW_TOTAL | MOB_SHOW_RE | MOB_SHOW_IM;
	ps->x_scale = 1;
	mob_quantity_names(MOB_QUSE_PLOT, names, sizeof names);
	if (cl->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "%s needs a quantity (%s, scan, data)",
				    cl->w[0].text, names);
	if (!strcmp(cl->w[1].text, "data")) {
		/* plot data FILE [using=X:Y] ...: measurements alone */
		if (cl->n < 3)
			return mob_error_at(e, MOB_ERR_COMMAND, cl->w[1].off,
					    cl->w[1].len, "data needs a file name");
		ps->data_only = 1;
		pw->data = &cl->w[2];
		if (take_plot_words(s, cl, 3, ps, pw, e) ||
		    check_applies(NULL, 0, ps, pw, e))
			return -1;
		if (cl->n > 3)
			return mob_args_bad_word(e, &cl->w[3], "unexpected word '%s' (%s)",
					"a data panel takes plot options only");
		return option_word(pw, P_XRANGE)
			       ? parse_pair(option_word(pw, P_XRANGE),
					    &ps->xrange[0], &ps->xrange[1], e)
			       : 0;
	}
	if (!strcmp(cl->w[1].text, "scan") && cl->n > 2) {
		scan = 1;
		first = 3;
		qd = mob_args_quantity_word(&cl->w[2], MOB_QUSE_SCAN,
					    "cannot plot a scan of '%s' (allowed: %s)", e);
		if (!qd)
			return -1;
	} else {
		qd = mob_quantity_find(cl->w[1].text);
		if (!qd || !(qd->uses & MOB_QUSE_PLOT)) {
			char allowed[200];

			snprintf(allowed, sizeof allowed, "%s, scan QUANTITY, data FILE",
				 names);
			return mob_args_bad_word(e, &cl->w[1], "cannot plot '%s' (allowed: %s)",
					allowed);
		}
	}
	mob_session_warn_once(s, cur);
	if (take_plot_words(s, cl, first, ps, pw, e) ||
	    mob_args_parse_quantity(s, cl, first, qd, scan, &qp, e))
		return -1;
	ps->rq = qp.rq;
	if ((scan && !strcmp(qp.rq.scan->name, "z0")) || qp.rq.axis == MOB_AX_Z0)
		ps->x_scale = ps->sets[0].R; /* z0 in units of R */
	else if (scan)
		scan_axis_unit(s, &qp, ps);
	if (check_applies(qd, scan, ps, pw, e) || take_y(qd, pw, ps, e) ||
	    apply_xover(ps, pw, e))
		return -1;
	if (option_word(pw, P_XRANGE) &&
	    parse_xrange(s, option_word(pw, P_XRANGE), ps, e))
		return -1;
	if (option_word(pw, P_XRANGE) && scan && x_dim(ps) != MOB_DIM_NONE) {
		/* typed in SI or units, drawn in the axis's unit */
		ps->xrange[0] /= ps->x_scale;
		ps->xrange[1] /= ps->x_scale;
	}
	return 0;
}

/* size=WxH (pixels) or WxHin (inches), dpi=N. */
static int apply_size(mob_scene *sc, const plot_words *pw, mob_error *e)
{
	const mob_word *size = option_word(pw, P_SIZE);
	const mob_word *dpi = option_word(pw, P_DPI);

	if (size) {
		const mob_word *w = size;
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
	if (dpi) {
		char *end;

		sc->dpi = strtod(dpi->value, &end);
		if (*end || !(sc->dpi >= 10 && sc->dpi <= 2400))
			return mob_error_at(e, MOB_ERR_COMMAND, dpi->value_off,
					    strlen(dpi->value),
					    "dpi = %s must be a number from 10 to 2400",
					    dpi->value);
	}
	return 0;
bad:
	return mob_error_at(e, MOB_ERR_COMMAND, size->value_off,
			    strlen(size->value),
			    "size = %s must be WxH pixels (at most 20000) or WxHin inches (at most 100)",
			    size->value);
}

static void report_stats(mob_session *s, const mob_scene_stats *st)
{
	if (!s->time_on)
		return;
	fprintf(s->msg, "evaluated:");
	for (int q = 0; q < MOB_Q_COUNT_; q++)
		if (st->points[q])
			fprintf(s->msg, " %s %ld points",
				mob_quantity_of((mob_quantity)q)->name,
				st->points[q]);
	fprintf(s->msg, " (%ld series, %ld reused)\n", st->series, st->reused);
}

/* Status 3 is for files alone: a figure that cannot be drawn as asked
 * (a .jpg, .tex with Cairo, an inset too small) is a failed command. */
static mob_errkind error_kind_of(mob_scene_failure failure)
{
	switch (failure) {
	case MOB_SCENE_FAIL_FILE: return MOB_ERR_IO;
	case MOB_SCENE_FAIL_COMPUTATION: return MOB_ERR_NUMERIC;
	default: return MOB_ERR_COMMAND;
	}
}

static int render_scene(mob_session *s, const mob_scene *sc,
			const plot_words *pw, mob_error *e)
{
	mob_scene_stats st;
	char msg[600];

	if (!pw->to)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "the figure needs `to FILE` (.png, .pdf, .svg; .tex with backend=gnuplot)");
	int status = mob_scene_render(sc, pw->to, pw->backend, s->cancel, &st,
				      msg, sizeof msg);

	/* each warning once, not once a session: a font substitution noted
	 * at the first figure must not hide a later inset or points one */
	if (st.note[0] && strcmp(st.note, s->render_note)) {
		snprintf(s->render_note, sizeof s->render_note, "%s", st.note);
		fprintf(s->msg, "warning: %s\n", st.note);
	}
	if (status) {
		mob_error_at(e, error_kind_of(st.failure), pw->to_off, pw->to_len,
			     "%s", msg);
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

/* Whether name is one of the comma-separated list. */
static int in_list(const char *list, const char *name)
{
	size_t len = strlen(name);

	for (const char *p = list; *p;) {
		size_t n = strcspn(p, ",");

		if (n == len && !strncmp(p, name, n))
			return 1;
		p += n + (p[n] == ',');
	}
	return 0;
}

/* Reads the data overlay of a panel (data=FILE using=X:Y [by=N]); FILE
 * is relative to the script, as `source` (mob_session_path).  read gets
 * the path that was read. */
static int load_data(mob_session *s, const plot_words *pw, mob_plot_spec *ps,
		     char read[PATH_MAX], mob_error *e)
{
	mob_data_group g[MOB_SCENE_MAX_DATA];
	mob_data_cols cols = pw->cols;
	double *v[MOB_DATA_MAX_COLS] = { NULL };
	char buf[PATH_MAX];
	const char *path;
	int n = 0;

	if (!pw->data)
		return 0;
	path = mob_session_path(s, pw->data->value ? pw->data->value
				   : pw->data->text, buf, sizeof buf, e);
	if (path)
		snprintf(read, PATH_MAX, "%s", path);
	if (cols.n == 0)
		cols = (mob_data_cols){ 2, { 1, 2, 0, 0 }, { "" }, -1 };
	cols.bad = -1;
	if (pw->by && cols.n > 2)
		return mob_error_at(e, MOB_ERR_COMMAND, pw->using_off[2],
				    pw->using_len[2],
				    "error columns are not taken with by= (using=X:Y)");
	if (!path ||
	    (pw->by ? mob_datafile_read_groups_cols(path, &cols, pw->by, g,
						    MOB_SCENE_MAX_DATA, &n, e)
		    : mob_datafile_read_cols(path, &cols, v, &g[0].n, e))) {
		/* at the column that failed when it is one of using=, else
		 * at the file */
		int at = cols.bad >= 0 && pw->cols.n > 0;

		e->has_pos = 1;
		e->off = at ? pw->using_off[cols.bad] : pw->data->off;
		e->len = at ? pw->using_len[cols.bad] : pw->data->len;
		return -1;
	}
	if (!pw->by) {
		n = 1;
		g[0].x = v[0];
		g[0].y = v[1];
		ps->data_xerr[0] = cols.n == 4 ? v[2] : NULL;
		ps->data_yerr[0] = cols.n == 4 ? v[3] : cols.n == 3 ? v[2] : NULL;
	}
	for (int i = 0; i < n; i++) {
		ps->data_x[i] = g[i].x;
		ps->data_y[i] = g[i].y;
		ps->data_n[i] = g[i].n;
		if (pw->by)
			markup_literal(ps->data_title[i], sizeof ps->data_title[i],
				       g[i].name);
		ps->data_line[i] = pw->by && in_list(ps->data_lines, g[i].name);
	}
	ps->ndata = n;
	return 0;
}

/* Frees what a panel owns: its data overlays and at='s x values. */
static void free_data(mob_plot_spec *ps)
{
	free((void *)ps->rq.range.x);
	ps->rq.range.x = NULL;
	for (int i = 0; i < ps->ndata; i++) {
		free((void *)ps->data_x[i]);
		free((void *)ps->data_y[i]);
		free((void *)ps->data_xerr[i]);
		free((void *)ps->data_yerr[i]);
		ps->data_x[i] = ps->data_y[i] = NULL;
		ps->data_xerr[i] = ps->data_yerr[i] = NULL;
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
int mob_figures_plot(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_scene *sc = &s->scratch; /* large: not on the stack */
	plot_words pw = { 0 };
	char read[PATH_MAX];
	int status;

	mob_scene_init(sc);
	if (parse_plot_spec(s, cl, &sc->panel[0], &pw, e) ||
	    apply_size(sc, &pw, e) || load_data(s, &pw, &sc->panel[0], read, e)) {
		free_data(&sc->panel[0]);
		return -1;
	}
	sc->npanels = 1;
	status = render_scene(s, sc, &pw, e);
	free_data(&sc->panel[0]);
	return status;
}

void mob_figures_clear(mob_session *s)
{
	free_scene_data(&s->scene);
	for (int i = 0; i < s->scene.npanels; i++) {
		free(s->panel_source[i].command);
		s->panel_source[i].command = NULL;
	}
	free(s->scene_command);
	s->scene_command = NULL;
	mob_scene_init(&s->scene);
}

/* scene [rows=R] [cols=C] [size=] [dpi=] [title=]: start a figure (the
 * one being built is replaced only when the command is valid). */
int mob_figures_scene(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_scene *sc = &s->scratch; /* large: not on the stack */
	plot_words pw = { 0 };
	char *command;
	long n;

	mob_scene_init(sc);
	for (int i = 1; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];

		if (mob_args_key_is(w, "rows") || mob_args_key_is(w, "cols")) {
			if (mob_units_parse_count(w->value, strlen(w->value),
						  "rows", 3, &n, NULL))
				return mob_error_at(e, MOB_ERR_COMMAND,
						    w->value_off, strlen(w->value),
						    "%s must be 1, 2 or 3", w->text);
			*(mob_args_key_is(w, "rows") ? &sc->rows : &sc->cols) = (int)n;
		} else if (mob_args_key_is(w, "title")) {
			if (strlen(w->value) >= sizeof sc->title)
				return mob_args_bad_word(e, w, "%s is too long (%s)",
						"at most 159 bytes");
			snprintf(sc->title, sizeof sc->title, "%s", w->value);
		} else if (mob_args_key_is(w, "size")) {
			pw.given[P_SIZE] = w;
		} else if (mob_args_key_is(w, "dpi")) {
			pw.given[P_DPI] = w;
		} else {
			return mob_args_bad_word(e, w, "unknown option '%s' (allowed: %s)",
					"rows=, cols=, size=, dpi=, title=");
		}
	}
	if (apply_size(sc, &pw, e))
		return -1;
	command = mob_state_command_text(cl->w, cl->n);
	if (!command)
		return mob_error_set(e, MOB_ERR_COMMAND, "out of memory");
	mob_figures_clear(s);
	s->scene = *sc;
	s->scene_command = command;
	return 0;
}

/* The words of a panel command with each data file replaced by the
 * absolute path of the file that was read (words of plot_words' kind:
 * data=FILE, or `panel data FILE`), so that a saved session finds it
 * from wherever it is replayed.  texts holds the new words' text. */
static void with_data_path(mob_word *words, int n, const char *read,
			   char texts[2][PATH_MAX + 8])
{
	char abs[PATH_MAX];
	const char *path = realpath(read, abs) ? abs : read;

	for (int i = 1; i < n; i++) {
		mob_word *w = &words[i];

		if (w->value && mob_args_key_is(w, "data")) {
			snprintf(texts[0], sizeof texts[0], "data=%s", path);
			w->text = texts[0];
			w->value = texts[0] + 5;
		} else if (i == 2 && !w->value && !words[1].value &&
			   !strcmp(words[1].text, "data")) {
			snprintf(texts[1], sizeof texts[1], "%s", path);
			w->text = texts[1];
		}
	}
}

/* Adds a set's name and state to src, once. */
static void remember_set(mob_panel_source *src, const mob_set *set)
{
	for (int i = 0; i < src->nsets; i++)
		if (!strcmp(src->sets[i].name, set->name))
			return;
	src->sets[src->nsets++] = *set;
}

/* Keeps how the panel spec was made in src (see mob_panel_source):
 * words are the command's words as given, read the data file read. */
static int remember_panel(mob_session *s, mob_panel_source *src,
			  mob_word *words, int n, const mob_plot_spec *spec,
			  const char *read)
{
	char texts[2][PATH_MAX + 8];

	if (spec->ndata)
		with_data_path(words, n, read, texts);
	src->command = mob_state_command_text(words, n);
	if (!src->command)
		return -1;
	snprintf(src->cur, sizeof src->cur, "%s", mob_session_set(s)->name);
	src->nsets = 0;
	remember_set(src, mob_session_set(s));
	for (int k = 0; k < spec->nsets; k++) {
		const mob_set *set = mob_session_find(s, spec->set_names[k]);

		if (set)
			remember_set(src, set);
	}
	return 0;
}

/* panel QUANTITY DIR [options]: the next panel of the scene. */
int mob_figures_panel(mob_session *s, mob_command_line *cl, mob_error *e)
{
	mob_scene *sc = &s->scene;
	mob_plot_spec spec;
	plot_words pw = { 0 };
	mob_word words[MOB_MAX_WORDS];
	int nwords = cl->n;
	char read[PATH_MAX];

	/* parsing takes words out of cl: keep them as given for `save` */
	memcpy(words, cl->w, sizeof words[0] * (size_t)nwords);
	if (sc->npanels >= sc->rows * sc->cols)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "the scene's %dx%d grid is full (start one with `scene rows=R cols=C`)",
				    sc->rows, sc->cols);
	if (parse_plot_spec(s, cl, &spec, &pw, e)) {
		free_data(&spec);
		return -1;
	}
	if (pw.to || pw.backend || option_word(&pw, P_SIZE) ||
	    option_word(&pw, P_DPI)) {
		free_data(&spec);
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "panel takes no to/backend/size/dpi (give them to scene and render)");
	}
	if (load_data(s, &pw, &spec, read, e)) {
		free_data(&spec);
		return -1;
	}
	if (remember_panel(s, &s->panel_source[sc->npanels], words, nwords,
			   &spec, read)) {
		free_data(&spec);
		return mob_error_set(e, MOB_ERR_COMMAND, "out of memory");
	}
	sc->panel[sc->npanels++] = spec;
	return 0;
}

/* render [backend=] to FILE: draws the scene. */
int mob_figures_render(mob_session *s, mob_command_line *cl, mob_error *e)
{
	plot_words pw = { 0 };

	for (int i = 1; i < cl->n; i++) {
		const mob_word *w = &cl->w[i];

		if (!w->value && !strcmp(w->text, "to") && i + 1 < cl->n) {
			pw.to = cl->w[i + 1].text;
			pw.to_off = cl->w[i + 1].off;
			pw.to_len = cl->w[i + 1].len;
			i++;
		} else if (mob_args_key_is(w, "backend")) {
			mob_plot_spec dummy;

			if (plot_option(s, w, mob_option_find(plot_specs, "backend", 7),
					&dummy, &pw, e))
				return -1;
		} else {
			return mob_args_bad_word(e, w, "unexpected word '%s' (%s)",
					"usage: render [backend=cairo|gnuplot] to FILE");
		}
	}
	if (s->scene.npanels == 0)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "the scene has no panels (add them with `panel`)");
	return render_scene(s, &s->scene, &pw, e);
}
