/* scene.c - panels of the theory to a render-layer figure.  Each series
 * (set, request) is computed once per render, in parallel rows, into a
 * cache that the panel's curves, references and inset all read. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "model.h"
#include "render.h"
#include "quantity.h"
#include "scene.h"

#define MAX_SERIES (MOB_SCENE_MAX_PANELS * MOB_SCENE_MAX_SETS)
#define MAX_CURVES 24

/* The rows of one request for one set. */
typedef struct series_data {
	mob_params p;
	mob_request rq;
	const char *names[MOB_MAX_COLUMNS];
	int ncol;
	long n;
	double *rows;
} series_data;

typedef struct cache {
	series_data s[MAX_SERIES];
	int n;
	mob_scene_stats *stats;
	volatile sig_atomic_t *cancel;
} cache;

void mob_scene_init(mob_scene *sc)
{
	memset(sc, 0, sizeof *sc);
	sc->rows = sc->cols = 1;
}

static int same_request(const mob_request *a, const mob_request *b)
{
	return a->q == b->q && a->dir == b->dir && a->model == b->model &&
	       a->bending == b->bending && a->axis == b->axis &&
	       a->range.lo == b->range.lo && a->range.hi == b->range.hi &&
	       a->range.n == b->range.n && a->range.lin == b->range.lin &&
	       a->K == b->K && a->scan == b->scan;
}

typedef struct fill_ctx {
	double *rows;
	long at;
} fill_ctx;

static int store_row(const double *row, int ncol, void *vctx)
{
	fill_ctx *c = vctx;

	memcpy(c->rows + c->at * ncol, row, sizeof(double) * (size_t)ncol);
	c->at++;
	return 0;
}

/* The series of (p, rq), computed on first use. */
static const series_data *series_get(cache *c, const mob_params *p,
				     const mob_request *rq, char *msg,
				     size_t msglen)
{
	series_data *s;
	mob_series_failure fail;
	fill_ctx fc;
	int status;

	for (int i = 0; i < c->n; i++) {
		if (mob_params_equal(&c->s[i].p, p) && same_request(&c->s[i].rq, rq)) {
			c->stats->reused++;
			return &c->s[i];
		}
	}
	if (c->n == MAX_SERIES) {
		snprintf(msg, msglen, "too many series in one figure");
		return NULL;
	}
	s = &c->s[c->n];
	s->p = *p;
	s->rq = *rq;
	s->ncol = mob_series_columns(rq, s->names, NULL);
	s->n = rq->range.n;
	s->rows = malloc(sizeof(double) * (size_t)(s->n * s->ncol));
	if (!s->rows) {
		snprintf(msg, msglen, "out of memory for %ld points", s->n);
		return NULL;
	}
	fc.rows = s->rows;
	fc.at = 0;
	status = mob_series_run(p, rq, store_row, &fc, c->cancel, NULL, &fail,
				NULL);
	if (status) {
		free(s->rows);
		c->stats->failure = status == -1 ? MOB_SCENE_FAIL_INTERRUPTED
						 : MOB_SCENE_FAIL_COMPUTATION;
		if (status == -1)
			snprintf(msg, msglen, "interrupted");
		else
			snprintf(msg, msglen, "the computation failed at x = %g: %s",
				 fail.x, gsl_strerror(status));
		return NULL;
	}
	c->n++;
	c->stats->series++;
	c->stats->points[rq->q] += s->n;
	return s;
}

static int column(const series_data *s, const char *name)
{
	for (int i = 0; i < s->ncol; i++)
		if (!strcmp(s->names[i], name))
			return i;
	return -1;
}

/* x and y columns of a series copied into fresh arrays (the figure
 * borrows them; freed after the render). */
typedef struct arrays {
	double *mem[MAX_CURVES * 2 * MOB_SCENE_MAX_PANELS * 2];
	int n;
} arrays;

static double *column_copy(arrays *a, const series_data *s, int col,
			   double scale)
{
	double *v = col < 0 ? NULL : malloc(sizeof(double) * (size_t)s->n);

	if (!v || a->n == (int)(sizeof a->mem / sizeof a->mem[0])) {
		free(v);
		return NULL;
	}
	for (long i = 0; i < s->n; i++)
		v[i] = s->rows[i * s->ncol + col] / scale;
	a->mem[a->n++] = v;
	return v;
}

/* The column of the x axis: the scanned parameter or the range key. */
static const char *x_column(const mob_request *rq)
{
	const mob_axis_key *ax =
		mob_quantity_axis(mob_quantity_of(rq->q), rq->axis);

	if (rq->scan)
		return rq->scan->name;
	return ax ? ax->key : "f";
}

/* The x label by quantity; a composed one ("t/T_s") is written to buf. */
static const char *default_xlabel(const mob_plot_spec *ps, char *buf,
				  size_t n)
{
	const mob_axis_key *ax =
		mob_quantity_axis(mob_quantity_of(ps->rq.q), ps->rq.axis);

	if (ps->x_unit[0]) {
		snprintf(buf, n, "%s/%s", x_column(&ps->rq)[0] == 't'
			 ? "t" : x_column(&ps->rq), ps->x_unit);
		return buf;
	}
	if (ps->rq.scan)
		return !strcmp(ps->rq.scan->name, "z0") && ps->x_scale != 1
			       ? "z_0/R" : ps->rq.scan->name;
	return ax ? ax->label : "f (Hz)";
}

/* The column y= chose (NULL for the quantity's own curves). */
static const mob_column *y_column(const mob_plot_spec *ps)
{
	return ps->ycol[0] ? mob_quantity_column(mob_quantity_of(ps->rq.q),
						 ps->ycol, strlen(ps->ycol))
			   : NULL;
}

/* The y label by quantity, or by the column y= chose. */
static const char *default_ylabel(const mob_plot_spec *ps)
{
	const mob_quantity_desc *qd = mob_quantity_of(ps->rq.q);
	const mob_column *yc = y_column(ps);

	if (yc)
		return mob_column_label(yc, ps->rq.dir);
	return ps->rq.dir == MOB_PAR ? qd->ylabel_par : qd->ylabel_perp;
}

/* Whether the y axis is logarithmic by quantity, or by y='s column. */
static int default_logy(const mob_plot_spec *ps)
{
	const mob_column *yc = y_column(ps);

	return yc ? yc->logy : mob_quantity_of(ps->rq.q)->logy;
}

/* Everything one panel needs while the figure is alive. */
typedef struct panel_build {
	mob_curve curves[MAX_CURVES], inset_curves[MOB_SCENE_MAX_SETS];
	char titles[MAX_CURVES][96];
	char xlabel[40];
	mob_panel inset;
} panel_build;

static int add_curve(mob_panel *pn, mob_curve *curves, const double *x,
		     const double *y, long n, const char *title,
		     mob_style style)
{
	mob_curve *c;

	if (pn->ncurves == MAX_CURVES || !x || !y)
		return -1;
	c = &curves[pn->ncurves++];
	c->x = x;
	c->y = y;
	c->n = (size_t)n;
	c->title = title;
	c->style = style;
	return 0;
}

static mob_style colour_style(int colour, mob_dash dash)
{
	mob_style st = { 0 };

	st.colour = colour;
	st.dash = dash;
	return st;
}

/* The name of a curve: set, variant and part, each only when the panel
 * has more than one of them. */
static void curve_title(char *buf, size_t n, const mob_plot_spec *ps, int set,
			const char *variant, const char *part)
{
	snprintf(buf, n, "%s%s%s%s%s", ps->nsets > 1 || (!variant && !part)
		 ? ps->set_names[set] : "",
		 ps->nsets > 1 && (variant || part) ? " " : "",
		 variant ? variant : "", variant && part ? " " : "",
		 part ? part : "");
}

/* Parts (mobility, vacf) and components (mobility) asked for, per set. */
static int part_curves(const mob_plot_spec *ps, const series_data *s,
		       int set, const char *variant, int variant_i,
		       mob_panel *pn, panel_build *pb, arrays *a,
		       const double *x)
{
	static const char *parts[3] = { "total", "shear", "bending" };
	static const unsigned bits[3] = { MOB_SHOW_TOTAL, MOB_SHOW_SHEAR,
					  MOB_SHOW_BENDING };
	static const int colours[3] = { MOB_COLOUR_BLACK, MOB_COLOUR_GREEN,
					MOB_COLOUR_VERMILION };
	int mobility = ps->rq.q == MOB_Q_MOBILITY;

	for (int k = 0; k < 3; k++) {
		for (int im = 0; im < 2; im++) {
			char col[32], part[32];
			size_t t = pn->ncurves;
			int colour = ps->nsets > 1 ? set + 1 : colours[k];
			mob_dash dash;

			if (!(ps->show & bits[k]))
				continue;
			if (mobility && !(ps->show & (im ? MOB_SHOW_IM : MOB_SHOW_RE)))
				continue;
			if (!mobility && im)
				continue;
			if (mobility)
				snprintf(col, sizeof col, "%s.%s", parts[k], im ? "im" : "re");
			else
				snprintf(col, sizeof col, "%s", k ? (k == 1 ? "shear.scaled"
						: "bending.scaled") : "scaled");
			snprintf(part, sizeof part, "%s%s", parts[k],
				 mobility ? (im ? " Im" : " Re") : "");
			if (t < MAX_CURVES)
				curve_title(pb->titles[t], sizeof pb->titles[t], ps,
					    set, variant, part);
			dash = mobility ? (im ? MOB_DASH_SOLID : MOB_DASH_DASHED)
					: MOB_DASH_SOLID;
			if (variant_i > 0)
				dash = MOB_DASH_DOTTED;
			if (add_curve(pn, pb->curves, x,
				      column_copy(a, s, column(s, col), 1), s->n,
				      t < MAX_CURVES ? pb->titles[t] : NULL,
				      colour_style(colour, dash)))
				return -1;
		}
	}
	return 0;
}

/* A constant curve over the series' x range (the hard-wall mobility). */
static int constant_curve(mob_panel *pn, panel_build *pb, arrays *a,
			  const series_data *s, const double *x, double v,
			  const char *title, mob_style st)
{
	double *y = column_copy(a, s, 0, 1);

	if (!y)
		return -1;
	for (long i = 0; i < s->n; i++)
		y[i] = v;
	return add_curve(pn, pb->curves, x, y, s->n, title, st);
}

static int references(const mob_plot_spec *ps, const series_data *s,
		      mob_panel *pn, panel_build *pb, arrays *a,
		      const double *x)
{
	const mob_quantity_desc *qd = mob_quantity_of(ps->rq.q);
	const char *bulk = qd->bulk_col, *wall = qd->wall_col;

	if (ps->ref_bulk && bulk &&
	    add_curve(pn, pb->curves, x, column_copy(a, s, column(s, bulk), 1),
		      s->n, "bulk", mob_figure_style_bulk()))
		return -1;
	if (ps->ref_wall && wall &&
	    add_curve(pn, pb->curves, x, column_copy(a, s, column(s, wall), 1),
		      s->n, "hard wall", mob_figure_style_wall()))
		return -1;
	if (ps->ref_wall && ps->rq.q == MOB_Q_MOBILITY &&
	    constant_curve(pn, pb, a, s, x,
			   mob_wall_coefficient(ps->rq.dir) * mob_ratio(&s->p),
			   "hard wall", mob_figure_style_wall()))
		return -1;
	return 0;
}

static void set_axes(const mob_plot_spec *ps, mob_panel *pn, panel_build *pb)
{
	int logy = default_logy(ps);

	pn->x.scale = ps->rq.range.lin ? MOB_AXIS_LINEAR : MOB_AXIS_LOG;
	pn->y.scale = logy ? MOB_AXIS_LOG : MOB_AXIS_LINEAR;
	if (ps->data_only)
		pn->x.scale = pn->y.scale = MOB_AXIS_LOG;
	if (ps->xscale)
		pn->x.scale = ps->xscale == 2 ? MOB_AXIS_LOG : MOB_AXIS_LINEAR;
	if (ps->yscale)
		pn->y.scale = ps->yscale == 2 ? MOB_AXIS_LOG : MOB_AXIS_LINEAR;
	pn->x.label = ps->xlabel[0] ? ps->xlabel
		    : ps->data_only ? NULL
				    : default_xlabel(ps, pb->xlabel, sizeof pb->xlabel);
	pn->y.label = ps->ylabel[0] ? ps->ylabel
		    : ps->data_only ? NULL : default_ylabel(ps);
	pn->x.has_range = ps->has_xrange;
	pn->x.min = ps->xrange[0];
	pn->x.max = ps->xrange[1];
	pn->y.has_range = ps->has_yrange;
	pn->y.min = ps->yrange[0];
	pn->y.max = ps->yrange[1];
	pn->legend = (mob_legend_pos)ps->legend;
	pn->label = ps->label[0] ? ps->label : NULL;
	pn->title = ps->title[0] ? ps->title : NULL;
}

/* The inset of the local exponent for an MSD panel. */
static void alpha_inset(const mob_plot_spec *ps, mob_panel *pn,
			panel_build *pb)
{
	pb->inset.x.scale = MOB_AXIS_LOG;
	pb->inset.y.scale = MOB_AXIS_LINEAR;
	pb->inset.x.label = "t (s)";
	pb->inset.y.label = "\\alpha";
	pb->inset.curves = pb->inset_curves;
	pb->inset.legend = MOB_LEGEND_NONE;
	pn->inset = &pb->inset;
	pn->inset_box[2] = 0.45;
	pn->inset_box[3] = 0.42;
	pn->inset_pos = (mob_inset_pos)ps->inset_corner;
}

/* A curve never needs more points than its figure resolves: at most
 * this many per horizontal pixel of a panel's cell (which holds its plot
 * area); the user's n when that is smaller.  A table keeps its n. */
#define POINTS_PER_PIXEL 4

/* The model/bending variants of a panel: one request each, with at most
 * cap points. */
static int variants(const mob_plot_spec *ps, long cap, mob_request *rq,
		    const char **names)
{
	static const char *model_names[2] = { "steady", "unsteady" };
	static const char *bending_names[2] = { "exact", "fit" };
	int n = 0;

	for (int m = 0; m < (ps->nmodels ? ps->nmodels : 1); m++) {
		for (int b = 0; b < (ps->nbendings ? ps->nbendings : 1); b++) {
			rq[n] = ps->rq;
			if (rq[n].range.n > cap)
				rq[n].range.n = cap;
			names[n] = NULL;
			if (ps->nmodels) {
				rq[n].model = (mob_model_kind)ps->models[m];
				names[n] = model_names[ps->models[m]];
			}
			if (ps->nbendings) {
				rq[n].bending = (mob_bending_kind)ps->bendings[b];
				names[n] = bending_names[ps->bendings[b]];
			}
			n++;
		}
	}
	return n;
}

static int main_curve(const mob_plot_spec *ps, const series_data *s, int k,
		      const char *variant, int v, mob_panel *pn,
		      panel_build *pb, arrays *a, const double *x)
{
	size_t t = pn->ncurves;
	const char *ycol = ps->ycol[0] ? ps->ycol : mob_quantity_of(ps->rq.q)->ycol;

	if (!ps->ycol[0] && (ps->rq.q == MOB_Q_MOBILITY ||
	    (ps->rq.q == MOB_Q_VACF && ps->show != (MOB_SHOW_TOTAL | MOB_SHOW_RE | MOB_SHOW_IM))))
		return part_curves(ps, s, k, variant, v, pn, pb, a, x);
	if (t < MAX_CURVES)
		curve_title(pb->titles[t], sizeof pb->titles[t], ps, k, variant,
			    NULL);
	return add_curve(pn, pb->curves, x,
			 column_copy(a, s, column(s, ycol), 1),
			 s->n, t < MAX_CURVES ? pb->titles[t] : NULL,
			 colour_style(ps->nsets > 1 ? k + 1 : v ? MOB_COLOUR_SKYBLUE
							    : MOB_COLOUR_VERMILION,
				      v ? MOB_DASH_DASHED : MOB_DASH_SOLID));
}

/* A slope guide over the panel's range, a decade and a half either side
 * of its anchor, titled by its power. */
static int guide_curve(const mob_plot_spec *ps, int g, mob_panel *pn,
		       panel_build *pb, arrays *a)
{
	const double *gd = ps->guide[g];
	double *xy;
	size_t t = pn->ncurves;

	if (a->n == (int)(sizeof a->mem / sizeof a->mem[0]) ||
	    !(xy = malloc(4 * sizeof *xy)))
		return -1;
	a->mem[a->n++] = xy;
	xy[0] = gd[1] / 30;
	xy[1] = gd[1] * 30;
	xy[2] = gd[2] * pow(xy[0] / gd[1], gd[0]);
	xy[3] = gd[2] * pow(xy[1] / gd[1], gd[0]);
	if (t < MAX_CURVES)
		snprintf(pb->titles[t], sizeof pb->titles[t], "x^{%g}", gd[0]);
	return add_curve(pn, pb->curves, xy, xy + 2, 2,
			 t < MAX_CURVES ? pb->titles[t] : NULL,
			 colour_style(MOB_COLOUR_PURPLE, MOB_DASH_DOTTED));
}

static int build_panel(const mob_plot_spec *ps, long cap, cache *c,
		       mob_panel *pn, panel_build *pb, arrays *a, char *msg,
		       size_t msglen)
{
	mob_request rq[4];
	const char *names[4];
	int nv = variants(ps, cap, rq, names);

	memset(pn, 0, sizeof *pn);
	memset(pb, 0, sizeof *pb);
	pn->curves = pb->curves;
	set_axes(ps, pn, pb);
	if (ps->inset_alpha && !ps->data_only &&
	    (mob_quantity_of(ps->rq.q)->options & MOB_QOPT_INSET))
		alpha_inset(ps, pn, pb);
	for (int k = 0; k < ps->nsets && !ps->data_only; k++) {
		for (int v = 0; v < nv; v++) {
			const series_data *s = series_get(c, &ps->sets[k], &rq[v],
							  msg, msglen);
			double *x;

			if (!s)
				return -1;
			x = column_copy(a, s, column(s, x_column(&ps->rq)),
					ps->x_scale > 0 ? ps->x_scale : 1);
			if (!x || main_curve(ps, s, k, names[v], v, pn, pb, a, x))
				goto full;
			if (k == 0 && v == 0 && references(ps, s, pn, pb, a, x))
				goto full;
			if (pn->inset && pb->inset.ncurves < MOB_SCENE_MAX_SETS) {
				mob_curve *ic = &pb->inset_curves[pb->inset.ncurves++];

				ic->x = x;
				ic->y = column_copy(a, s, column(s, "alpha"), 1);
				ic->n = (size_t)s->n;
				ic->style = colour_style(ps->nsets > 1 ? k + 1
							 : v ? MOB_COLOUR_SKYBLUE
							     : MOB_COLOUR_VERMILION,
							 v ? MOB_DASH_DASHED : MOB_DASH_SOLID);
				if (!ic->y)
					goto full;
			}
		}
	}
	for (int g = 0; g < ps->nguides; g++)
		if (guide_curve(ps, g, pn, pb, a))
			goto full;
	for (int g = 0; g < ps->ndata; g++) {
		/* one group alone is black circles; groups cycle through the
		 * palette (yellow last: faint on white) and the markers */
		static const int colours[] = { MOB_COLOUR_BLACK, MOB_COLOUR_BLUE,
			MOB_COLOUR_VERMILION, MOB_COLOUR_GREEN, MOB_COLOUR_PURPLE,
			MOB_COLOUR_ORANGE, MOB_COLOUR_SKYBLUE, MOB_COLOUR_YELLOW };
		mob_style st = colour_style(colours[g % 8], MOB_DASH_SOLID);

		st.marker = (mob_marker)(MOB_MARKER_CIRCLE + (g + g / 8) % 4);
		st.no_line = 1;
		if (add_curve(pn, pb->curves, ps->data_x[g], ps->data_y[g],
			      (long)ps->data_n[g], ps->data_title[g], st))
			goto full;
	}
	return 0;
full:
	snprintf(msg, msglen, "out of memory or too many curves in one panel");
	return -1;
}

static void free_all(cache *c, arrays *a)
{
	for (int i = 0; i < c->n; i++)
		free(c->s[i].rows);
	for (int i = 0; i < a->n; i++)
		free(a->mem[i]);
}

static void figure_from(const mob_scene *sc, mob_figure *fig,
			const mob_panel *panels)
{
	memset(fig, 0, sizeof *fig);
	fig->width = sc->width;
	fig->height = sc->height;
	fig->unit = sc->inches ? MOB_SIZE_INCHES : MOB_SIZE_PIXELS;
	fig->dpi = sc->dpi;
	fig->title = sc->title[0] ? sc->title : NULL;
	fig->rows = sc->rows;
	fig->cols = sc->cols;
	fig->panels = panels;
}

/* The most points a curve of the scene needs (POINTS_PER_PIXEL). */
static long points_cap(const mob_scene *sc)
{
	mob_figure fig;
	int w, h;

	figure_from(sc, &fig, NULL);
	mob_figure_size_px(&fig, &w, &h);
	return POINTS_PER_PIXEL * (long)ceil((double)(w > 1 ? w : 1) / sc->cols);
}

/* Says once that the scene evaluates fewer points than some panel's n. */
static void note_cap(const mob_scene *sc, long cap, mob_scene_stats *stats)
{
	long n = 0;

	for (int i = 0; i < sc->npanels; i++)
		if (!sc->panel[i].data_only && sc->panel[i].rq.range.n > n)
			n = sc->panel[i].rq.range.n;
	if (n > cap)
		snprintf(stats->note, sizeof stats->note,
			 "n = %ld is more than the figure shows: each curve is "
			 "evaluated at %ld points (%d per pixel of its panel; "
			 "a table keeps n)", n, cap, POINTS_PER_PIXEL);
}

/* The renderer's note after the scene's own, if any. */
static void add_note(mob_scene_stats *stats, const char *note)
{
	size_t len = strlen(stats->note);

	if (!note[0])
		return;
	snprintf(stats->note + len, sizeof stats->note - len, "%s%s",
		 len ? "; " : "", note);
}

static mob_scene_failure failure_of(mob_render_errkind kind)
{
	switch (kind) {
	case MOB_RENDER_ERR_FILE: return MOB_SCENE_FAIL_FILE;
	case MOB_RENDER_ERR_INTERRUPTED: return MOB_SCENE_FAIL_INTERRUPTED;
	default: return MOB_SCENE_FAIL_REQUEST;
	}
}

/* Everything one render needs, on the heap (large, and no static state
 * below the shell layer). */
typedef struct render_state {
	cache c;
	arrays a;
	panel_build pb[MOB_SCENE_MAX_PANELS];
	mob_panel panels[MOB_SCENE_MAX_PANELS];
} render_state;

int mob_scene_render(const mob_scene *sc, const char *path,
		     const char *backend, volatile sig_atomic_t *cancel,
		     mob_scene_stats *stats, char *msg, size_t msglen)
{
	render_state *st;
	mob_figure fig;
	mob_render_error err = { 0 };
	int status = 0;
	long cap;

	memset(stats, 0, sizeof *stats);
	if (sc->npanels < 1 || sc->npanels > sc->rows * sc->cols) {
		snprintf(msg, msglen, "the scene has %d panels for a %dx%d grid",
			 sc->npanels, sc->rows, sc->cols);
		return -1;
	}
	st = calloc(1, sizeof *st);
	if (!st) {
		snprintf(msg, msglen, "out of memory");
		return -1;
	}
	st->c.stats = stats;
	st->c.cancel = cancel;
	cap = points_cap(sc);
	note_cap(sc, cap, stats);
	for (int i = 0; i < sc->npanels && !status; i++)
		status = build_panel(&sc->panel[i], cap, &st->c, &st->panels[i],
				     &st->pb[i], &st->a, msg, msglen);
	if (!status) {
		figure_from(sc, &fig, st->panels);
		if (mob_render_stoppable(&fig, path, backend, cancel, &err)) {
			snprintf(msg, msglen, "%s", err.msg);
			stats->failure = failure_of(err.kind);
			status = -1;
		}
		add_note(stats, err.note);
	}
	free_all(&st->c, &st->a);
	free(st);
	return status;
}
