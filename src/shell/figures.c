/* figures.c - plot, scene, panel and render: the figure commands.  They
 * parse a panel's words (args.h for the quantity part), read data
 * overlays, and hand the scene to the scene layer (scene.h). */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "datafile.h"
#include "figure.h"
#include "figures.h"
#include "scene.h"
#include "state.h"

/* Options of plot/panel that are not the quantity's own. */
/* The words are kept as copies: take_plot_words compacts the command's
 * word array, so a pointer into it would come to name another word (the
 * word's text lives in the line's buffer and stays). */
typedef struct plot_words {
	const mob_word *data;    /* data=FILE (or plot data FILE) */
	mob_data_cols cols;      /* using=X:Y[:YERR | :XERR:YERR] */
	size_t using_off[MOB_DATA_MAX_COLS], using_len[MOB_DATA_MAX_COLS];
	int by;                  /* by=N: one curve per text of column N */
	const char *to;          /* `to FILE` */
	size_t to_off, to_len;
	const char *backend;
	const mob_word *size;    /* size=WxH[in] */
	const mob_word *dpi;
	const mob_word *xrange;  /* parsed once the x axis is known */
	const mob_word *ref;     /* checked once the quantity is known */
	mob_word data_w, size_w, dpi_w, xrange_w, ref_w;
} plot_words;

/* Keeps a copy of w in *copy and points *slot at it. */
static void keep_word(const mob_word **slot, mob_word *copy, const mob_word *w)
{
	*copy = *w;
	*slot = copy;
}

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

#define SPEC(key, kind, choices, def, doc) \
	{ key, kind, choices, MOB_DIM_NONE, def, doc, 0 }

/* The options of plot and panel besides those of the quantity. */
static const mob_option_spec plot_specs[] = {
	SPEC("sets", MOB_OPT_SETS, NULL, "current set", "sets to draw, comma-separated"),
	SPEC("ref", MOB_OPT_LIST, ref_names, "none", "reference curves (msd, psd; wall for mobility; wall:exact, the exact steady hard wall, for mobility and friction)"),
	SPEC("inset", MOB_OPT_CHOICE, inset_names, "none", "the local exponent in an inset (msd), where it hides no curve, or @ a corner (upper/lower left/right)"),
	SPEC("part", MOB_OPT_LIST, part_names, "total", "parts drawn (mobility, vacf)"),
	SPEC("component", MOB_OPT_LIST, component_names, "re,im", "components drawn (mobility)"),
	SPEC("models", MOB_OPT_LIST, model_names, "", "one curve per model"),
	SPEC("bendings", MOB_OPT_LIST, bending_names, "", "one curve per bending form"),
	SPEC("dirs", MOB_OPT_LIST, dir_names, "", "one curve per direction (both in one panel: dirs=par,perp)"),
	SPEC("data", MOB_OPT_FILE, NULL, "", "points to overlay as markers, from a whitespace or CSV (, or ;) table (also: plot data FILE ...); in a script relative to it, as source"),
	SPEC("using", MOB_OPT_TEXT, NULL, "1:2", "X:Y, X:Y:YERR or X:Y:XERR:YERR: the data file's columns (error bars), by number or header name"),
	SPEC("datatitle", MOB_OPT_TEXT, NULL, "", "legend entry of the data"),
	SPEC("by", MOB_OPT_COUNT, NULL, "", "one marker series per text of column N (e.g. bench's names)"),
	SPEC("label", MOB_OPT_TEXT, NULL, "", "panel label, e.g. (a)"),
	SPEC("guides", MOB_OPT_TEXT, NULL, "", "SLOPE@X:Y[:LABEL],...: power-law guide lines through (X, Y); SLOPE may be P/Q; LABEL defaults to the x symbol to the power, t^{-4/3}"),
	SPEC("xover", MOB_OPT_CHOICE, xover_names, "", "plot x in units of the first set's scale (a vacf then as -phi T/D0 with that T)"),
	SPEC("xscale", MOB_OPT_CHOICE, scale_names, "by quantity", "x axis scale"),
	SPEC("yscale", MOB_OPT_CHOICE, scale_names, "by quantity", "y axis scale"),
	SPEC("title", MOB_OPT_TEXT, NULL, "", "panel title (markup: \\alpha, x_0, x^2)"),
	SPEC("xlabel", MOB_OPT_TEXT, NULL, "by quantity", "x-axis label (markup)"),
	SPEC("ylabel", MOB_OPT_TEXT, NULL, "by quantity", "y-axis label (markup)"),
	SPEC("xrange", MOB_OPT_TEXT, NULL, "auto", "A..B in the units of the x axis (1us..1s, 10Hz..1MHz) or SI; in units of the scale with xover="),
	SPEC("yrange", MOB_OPT_TEXT, NULL, "auto", "A..B"),
	SPEC("legend", MOB_OPT_CHOICE, legend_names, "auto", "auto: a legend where it hides least when the panel has two entries or more; on: even for one; a corner: there; none or off: no legend"),
	SPEC("size", MOB_OPT_TEXT, NULL, "800x600", "WxH pixels or WxHin inches"),
	SPEC("dpi", MOB_OPT_NUMBER, NULL, "96", "dots per inch for sizes in inches"),
	SPEC("backend", MOB_OPT_CHOICE, backend_names, "cairo", "cairo | gnuplot (also writes FILE.gp and FILE.dat)"),
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

const mob_option_spec *mob_figures_plot_specs(void)
{
	return plot_specs;
}

int mob_figures_panel_takes(const mob_option_spec *o)
{
	return strcmp(o->key, "size") && strcmp(o->key, "dpi") &&
	       strcmp(o->key, "backend");
}

static int is_plot_key(const mob_word *w)
{
	return w->value &&
	       mob_option_find(plot_specs, w->text, mob_args_key_len(w));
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

/* The dimension of the plotted x axis: what xrange= is typed in. */
static mob_dim x_dim(const mob_plot_spec *ps)
{
	if (ps->x_unit[0])
		return MOB_DIM_NONE; /* xover=: in units of a time or of R */
	if (ps->rq.scan) {
		const mob_param_info *pi = mob_param_find(ps->rq.scan->name,
							  strlen(ps->rq.scan->name));

		return !pi || !strcmp(pi->name, "z0") ? MOB_DIM_NONE : pi->dim;
	}
	switch (ps->rq.axis) {
	case MOB_AX_F: return MOB_DIM_FREQUENCY;
	case MOB_AX_OMEGA: return MOB_DIM_ANGFREQ;
	case MOB_AX_T: return MOB_DIM_TIME;
	default: return MOB_DIM_NONE;
	}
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

static int copy_text(char *dst, size_t n, const mob_word *w, mob_error *e)
{
	if (strlen(w->value) >= n)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%.*s is too long (at most %zu bytes)",
				    (int)mob_args_key_len(w), w->text, n - 1);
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
		mob_session_warn_once(s, set);
		ps->sets[ps->nsets] = set->p;
		mob_set_legend(set, ps->set_labels[ps->nsets],
			       sizeof ps->set_labels[0]);
		snprintf(ps->set_names[ps->nsets++], 32, "%s", set->name);
		p += n + (p[n] == ',');
	}
	return 0;
}

static int plot_legend(const mob_word *w, mob_plot_spec *ps, mob_error *e)
{
	/* the mob_legend_pos of each of legend_names */
	static const mob_legend_pos pos[] = { MOB_LEGEND_AUTO, MOB_LEGEND_AUTO,
		MOB_LEGEND_NONE, MOB_LEGEND_TOP_RIGHT, MOB_LEGEND_TOP_LEFT,
		MOB_LEGEND_BOTTOM_LEFT, MOB_LEGEND_BOTTOM_RIGHT, MOB_LEGEND_NONE };
	int choice;

	if (mob_args_parse_choice(w, legend_names, &choice,
			 "auto, on, off, topright, topleft, bottomleft, bottomright, none", e))
		return -1;
	ps->legend = pos[choice];
	ps->legend_on = choice != 0 && pos[choice] != MOB_LEGEND_NONE;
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
static int plot_guides(const mob_word *w, mob_plot_spec *ps, mob_error *e)
{
	const char *p = w->value;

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

/* inset=alpha|none, alpha@ul|ur|ll|lr forcing a corner (values of
 * mob_inset_pos; without one the layout finds the emptiest place). */
static int inset_option(const mob_word *w, mob_plot_spec *ps, mob_error *e)
{
	static const char *const corners[] = { "ur", "ul", "ll", "lr" };
	const char *at = strchr(w->value, '@');
	size_t n = at ? (size_t)(at - w->value) : strlen(w->value);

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

/* ref=wall:exact on a quantity without an exact hard-wall value; the
 * caret marks the item, the message names those that have one. */
static int wall_exact_refused(const mob_word *w, const char *quantity,
			      mob_error *e)
{
	const char *at = strstr(w->value, "wall:exact");
	char names[160];
	size_t used = 0;
	int n;
	const mob_quantity_desc *q = mob_quantity_table(&n);

	names[0] = '\0';
	for (int i = 0; i < n && used < sizeof names; i++)
		if (q[i].wall_exact)
			used += (size_t)snprintf(names + used, sizeof names - used,
						 "%s%s", used ? ", " : "", q[i].name);
	return mob_error_at(e, MOB_ERR_COMMAND, w->value_off + (size_t)(at - w->value),
			    strlen("wall:exact"),
			    "ref=wall:exact: %s has no exact hard-wall value (allowed for: %s)",
			    quantity, names);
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
static int parse_using(const mob_word *w, plot_words *pw, mob_error *e)
{
	const char *p = w->value;
	mob_data_cols *c = &pw->cols;

	c->n = 0;
	for (;;) {
		size_t n = strcspn(p, ":");

		if (c->n == MOB_DATA_MAX_COLS ||
		    using_column(p, n, c, c->n))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "using = %s must be X:Y, X:Y:YERR or X:Y:XERR:YERR, columns numbered 1 to 64 or named by the header",
					    w->value);
		pw->using_off[c->n] = w->value_off + (size_t)(p - w->value);
		pw->using_len[c->n++] = n;
		if (!p[n])
			break;
		p += n + 1;
	}
	if (c->n < 2)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "using = %s must be X:Y, X:Y:YERR or X:Y:XERR:YERR, columns numbered 1 to 64 or named by the header",
				    w->value);
	return 0;
}

/* Applies one plot-only option to the spec. */
static int plot_option(mob_session *s, const mob_word *w, mob_plot_spec *ps,
		       plot_words *pw, mob_error *e)
{
	if (mob_args_key_is(w, "sets"))
		return plot_sets(s, w, ps, e);
	if (mob_args_key_is(w, "ref")) {
		if (list_check(w, "bulk,wall,wall:exact,none", e))
			return -1;
		ps->ref_bulk = list_has(w->value, "bulk");
		ps->ref_wall = list_has(w->value, "wall");
		ps->ref_wall_exact = list_has(w->value, "wall:exact");
		keep_word(&pw->ref, &pw->ref_w, w);
		return 0;
	}
	if (mob_args_key_is(w, "inset"))
		return inset_option(w, ps, e);
	if (mob_args_key_is(w, "part") || mob_args_key_is(w, "component")) {
		int part = mob_args_key_is(w, "part");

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
	if (mob_args_key_is(w, "dirs")) {
		if (list_check(w, "par,perp", e))
			return -1;
		ps->ndirs = 0;
		if (list_has(w->value, "par"))
			ps->dirs[ps->ndirs++] = MOB_PAR;
		if (list_has(w->value, "perp"))
			ps->dirs[ps->ndirs++] = MOB_PERP;
		return 0;
	}
	if (mob_args_key_is(w, "models") || mob_args_key_is(w, "bendings")) {
		int m = mob_args_key_is(w, "models");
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
	if (mob_args_key_is(w, "xscale") || mob_args_key_is(w, "yscale")) {
		int *sc = mob_args_key_is(w, "xscale") ? &ps->xscale : &ps->yscale;

		if (strcmp(w->value, "lin") && strcmp(w->value, "log"))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "unknown value '%s' in %s (allowed: lin, log)",
					    w->value, w->text);
		*sc = strcmp(w->value, "lin") ? 2 : 1;
		return 0;
	}
	if (mob_args_key_is(w, "data")) {
		keep_word(&pw->data, &pw->data_w, w);
		return 0;
	}
	if (mob_args_key_is(w, "using"))
		return parse_using(w, pw, e);
	if (mob_args_key_is(w, "guides"))
		return plot_guides(w, ps, e);
	if (mob_args_key_is(w, "label"))
		return copy_text(ps->label, sizeof ps->label, w, e);
	if (mob_args_key_is(w, "xover")) {
		static const char *const names[] = { "T_s", "T_l", "T_b", "R", NULL };
		int choice;

		if (mob_args_parse_choice(w, names, &choice, "T_s, T_l, T_b, R", e))
			return -1;
		snprintf(ps->x_unit, sizeof ps->x_unit, "%s", names[choice]);
		return 0;
	}
	if (mob_args_key_is(w, "datatitle"))
		return copy_text(ps->data_title[0], sizeof ps->data_title[0], w, e);
	if (mob_args_key_is(w, "by")) {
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
	if (mob_args_key_is(w, "title"))
		return copy_text(ps->title, sizeof ps->title, w, e);
	if (mob_args_key_is(w, "xlabel"))
		return copy_text(ps->xlabel, sizeof ps->xlabel, w, e);
	if (mob_args_key_is(w, "ylabel"))
		return copy_text(ps->ylabel, sizeof ps->ylabel, w, e);
	if (mob_args_key_is(w, "xrange")) {
		ps->has_xrange = 1;
		keep_word(&pw->xrange, &pw->xrange_w, w);
		return 0;
	}
	if (mob_args_key_is(w, "yrange")) {
		ps->has_yrange = 1;
		return parse_pair(w, &ps->yrange[0], &ps->yrange[1], e);
	}
	if (mob_args_key_is(w, "legend"))
		return plot_legend(w, ps, e);
	if (mob_args_key_is(w, "backend")) {
		if (strcmp(w->value, "cairo") && strcmp(w->value, "gnuplot"))
			return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
					    strlen(w->value),
					    "unknown backend '%s' (allowed: cairo, gnuplot)",
					    w->value);
		pw->backend = w->value;
		return 0;
	}
	if (mob_args_key_is(w, "size"))
		keep_word(&pw->size, &pw->size_w, w);
	else
		keep_word(&pw->dpi, &pw->dpi_w, w);
	return 0;
}

/* Takes the plot-only words (and `to FILE`) out of cl, applying them. */
static int take_plot_words(mob_session *s, mob_command_line *cl, int first,
			   mob_plot_spec *ps, plot_words *pw, mob_error *e)
{
	int n = first;
	const mob_word *given[sizeof plot_specs / sizeof plot_specs[0]] = { 0 };
	const mob_word *to = NULL;

	for (int i = first; i < cl->n; i++) {
		mob_word *w = &cl->w[i];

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
		if (w->value && is_plot_key(w)) {
			size_t k = (size_t)(mob_option_find(plot_specs, w->text,
							    mob_args_key_len(w)) -
					    plot_specs);

			if (given[k])
				return mob_error_at(e, MOB_ERR_COMMAND, w->off,
						    w->len,
						    "%.*s is given twice (first as %s)",
						    (int)mob_args_key_len(w), w->text,
						    given[k]->text);
			given[k] = w;
			if (plot_option(s, w, ps, pw, e))
				return -1;
			continue;
		}
		cl->w[n++] = *w;
	}
	cl->n = n;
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
		if (take_plot_words(s, cl, 3, ps, pw, e))
			return -1;
		if (cl->n > 3)
			return mob_args_bad_word(e, &cl->w[3], "unexpected word '%s' (%s)",
					"a data panel takes plot options only");
		return pw->xrange ? parse_pair(pw->xrange, &ps->xrange[0],
					       &ps->xrange[1], e) : 0;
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
	if (ps->ref_wall_exact && !qd->wall_exact)
		return wall_exact_refused(pw->ref, qd->name, e);
	if ((scan && !strcmp(qp.rq.scan->name, "z0")) || qp.rq.axis == MOB_AX_Z0)
		ps->x_scale = ps->sets[0].R; /* z0 in units of R */
	else if (scan)
		scan_axis_unit(s, &qp, ps);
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
	if (pw->xrange && parse_xrange(s, pw->xrange, ps, e))
		return -1;
	if (pw->xrange && scan && x_dim(ps) != MOB_DIM_NONE) {
		/* typed in SI or units, drawn in the axis's unit */
		ps->xrange[0] /= ps->x_scale;
		ps->xrange[1] /= ps->x_scale;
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
	}
	ps->ndata = n;
	return 0;
}

static void free_data(mob_plot_spec *ps)
{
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
	    apply_size(sc, &pw, e) || load_data(s, &pw, &sc->panel[0], read, e))
		return -1;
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
			pw.size = w;
		} else if (mob_args_key_is(w, "dpi")) {
			pw.dpi = w;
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
	if (parse_plot_spec(s, cl, &spec, &pw, e))
		return -1;
	if (pw.to || pw.backend || pw.size || pw.dpi)
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "panel takes no to/backend/size/dpi (give them to scene and render)");
	if (load_data(s, &pw, &spec, read, e))
		return -1;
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

			if (plot_option(s, w, &dummy, &pw, e))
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
