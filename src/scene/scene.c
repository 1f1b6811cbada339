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
#include "wall_exact.h"

#define MAX_SERIES (MOB_SCENE_MAX_PANELS * MOB_SCENE_MAX_SETS)
#define MAX_CURVES MOB_SCENE_MAX_DATA /* a panel: its data groups or curves */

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
	       a->range.x == b->range.x &&
	       a->K == b->K && a->scan == b->scan &&
	       a->no_parts == b->no_parts && a->no_wall == b->no_wall;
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
	if (mob_series_check(p, rq, msg, msglen)) {
		c->stats->failure = MOB_SCENE_FAIL_COMPUTATION;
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

/* A scanned parameter's symbol on an axis (markup); its name when the
 * table has none. */
/* A parameter's symbol in a label ("k_b" for kb), from its row. */
static const char *param_symbol(const char *name)
{
	const mob_param_desc *d = mob_param_desc_find(name, strlen(name));

	return d && d->symbol ? d->symbol : name;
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
	if (ps->rq.scan && !strcmp(ps->rq.scan->name, "z0") && ps->x_scale != 1)
		return "z_0/R";
	if (ps->rq.scan) {
		snprintf(buf, n, "%s%s%s%s", param_symbol(ps->rq.scan->name),
			 ps->x_scan_unit[0] ? " (" : "", ps->x_scan_unit,
			 ps->x_scan_unit[0] ? ")" : "");
		return buf;
	}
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

/* The reference curves a panel can draw for each set. */
enum { REF_BULK, REF_WALL, REF_WALL_EXACT, REF_KINDS };

/* The reference curves of one set (over its first variant's x). */
typedef struct set_refs {
	const double *x, *y[REF_KINDS];
	long n;
	int owner[REF_KINDS], sharers[REF_KINDS];
} set_refs;

/* Whether the y axis is logarithmic by quantity, or by y='s column. */
static int default_logy(const mob_plot_spec *ps)
{
	const mob_column *yc = y_column(ps);

	return yc ? yc->logy : mob_quantity_of(ps->rq.q)->logy;
}

/* Everything one panel needs while the figure is alive. */
typedef struct panel_build {
	set_refs refs[MOB_SCENE_MAX_SETS];
	mob_curve curves[MAX_CURVES], inset_curves[MOB_SCENE_MAX_SETS];
	char titles[MAX_CURVES][96];
	char xlabel[40], ylabel[40];
	mob_panel inset;
} panel_build;

/* A VACF against t/T_X (xover=T_s, T_l, T_b) is scaled by the same
 * time: y = -phi T_X/D0, T_X the axis's (the first set's).  The table's
 * scaled columns are -phi T_s/D0: their divisor for set k, else 1. */
static double vacf_y_divisor(const mob_plot_spec *ps, int k)
{
	if (ps->rq.q != MOB_Q_VACF || ps->x_unit[0] != 'T' || !(ps->x_scale > 0) ||
	    (ps->ycol[0] && strcmp(ps->ycol, "scaled")))
		return 1;
	return mob_T_s(&ps->sets[k]) / ps->x_scale;
}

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

/* The name of a curve: set (its label), variant and part, each only when
 * the panel has more than one of them. */
static void curve_title(char *buf, size_t n, const mob_plot_spec *ps, int set,
			const char *variant, const char *part)
{
	snprintf(buf, n, "%s%s%s%s%s", ps->nsets > 1 || (!variant && !part)
		 ? ps->set_labels[set] : "",
		 ps->nsets > 1 && (variant || part) ? " " : "",
		 variant ? variant : "", variant && part ? " " : "",
		 part ? part : "");
}

/* A variant's dash (models=, bendings=, dirs=): one of its own each. */
static mob_dash variant_dash(int v)
{
	static const mob_dash dashes[4] = { MOB_DASH_SOLID, MOB_DASH_DASHED,
					    MOB_DASH_DASHDOT, MOB_DASH_DOTTED };

	return dashes[v % 4];
}

/* How part k's component (im or Re) of a set and variant v (-1: the
 * panel has none) is drawn.  Without variants the component has the
 * dash (Re dashed, Im solid) and the part or set the colour.  With
 * variants the variant has the dash, so when both components are shown
 * Re differs from Im by its part's paired colour, or, where the colour
 * is the set's, by a thinner line. */
static mob_style part_style(const mob_plot_spec *ps, int set, int k, int im,
			    int v, int mobility)
{
	static const int colours[3] = { MOB_COLOUR_BLACK, MOB_COLOUR_GREEN,
					MOB_COLOUR_VERMILION };
	static const int re_colours[3] = { MOB_COLOUR_BLUE, MOB_COLOUR_SKYBLUE,
					   MOB_COLOUR_ORANGE };
	int both = mobility && (ps->show & MOB_SHOW_RE) && (ps->show & MOB_SHOW_IM);
	mob_style st = colour_style(ps->nsets > 1 ? set + 1 : colours[k],
				    mobility && !im ? MOB_DASH_DASHED
						    : MOB_DASH_SOLID);

	if (v < 0)
		return st;
	st.dash = variant_dash(v);
	if (both && !im && ps->nsets > 1)
		st.width = 0.75;
	else if (both && !im)
		st.colour = re_colours[k];
	return st;
}

/* Parts (mobility, rotation, coupling, vacf) and components (those with
 * re and im columns) asked for, per set. */
static int part_curves(const mob_plot_spec *ps, const series_data *s,
		       int set, const char *variant, int variant_i,
		       mob_panel *pn, panel_build *pb, arrays *a,
		       const double *x)
{
	static const char *parts[3] = { "total", "shear", "bending" };
	static const unsigned bits[3] = { MOB_SHOW_TOTAL, MOB_SHOW_SHEAR,
					  MOB_SHOW_BENDING };
	/* the quantities with re and im columns per part (mobility, rotation,
	 * coupling) */
	int mobility = (mob_quantity_of(ps->rq.q)->options &
			MOB_QOPT_COMPONENTS) != 0;

	for (int k = 0; k < 3; k++) {
		for (int im = 0; im < 2; im++) {
			char col[32], part[32];
			size_t t = pn->ncurves;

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
			if (add_curve(pn, pb->curves, x,
				      column_copy(a, s, column(s, col),
						  mobility ? 1 : vacf_y_divisor(ps, set)),
				      s->n,
				      t < MAX_CURVES ? pb->titles[t] : NULL,
				      part_style(ps, set, k, im,
						 variant ? variant_i : -1, mobility)))
				return -1;
		}
	}
	return 0;
}

/* A reference's legend entry. */
static const char *const ref_titles[REF_KINDS] = {
	"bulk", "hard wall", "hard wall (exact)"
};

static mob_style ref_style(int r)
{
	mob_style st = r == REF_BULK ? mob_figure_style_bulk()
				     : mob_figure_style_wall();

	if (r == REF_WALL_EXACT)
		st.dash = MOB_DASH_DOTTED; /* the first-order wall is dash-dotted */
	return st;
}

/* A constant reference over the series' range, in *y. */
static int constant_y(arrays *a, const series_data *s, double v,
		      const double **y)
{
	double *c = column_copy(a, s, 0, 1);

	if (!c)
		return -1;
	for (long i = 0; i < s->n; i++)
		c[i] = v;
	*y = c;
	return 0;
}

/* ref=wall:exact: the quantity's value at the exact hard wall, a
 * constant.  -2 (msg set) when the theory cannot compute it. */
static int wall_exact_y(const mob_plot_spec *ps, const series_data *s,
			arrays *a, const double **y, char *msg, size_t msglen)
{
	const mob_quantity_desc *qd = mob_quantity_of(ps->rq.q);
	double v;

	if (!ps->ref_wall_exact || !qd->wall_exact)
		return 0;
	if (qd->wall_exact(&s->p, ps->rq.dir, &v)) {
		snprintf(msg, msglen,
			 "ref=wall:exact: z0/R = %g is outside the exact hard wall's range (z0/R >= %g)",
			 s->p.z0 / s->p.R, MOB_WALL_EXACT_H_MIN);
		return -2;
	}
	return constant_y(a, s, v, y);
}

/* ref=wall of a mobility series with fluid inertia: the hard wall's
 * Delta mu/mu0 of the curve's order at each row's omega (first order's,
 * wall_unsteady.h; at order=exact the solver's with every kernel hard),
 * in the component the panel draws (Re when it draws Re, else Im).  -2
 * (msg set) when the theory cannot compute a point. */
static int unsteady_wall_y(const mob_plot_spec *ps, const series_data *s,
			   arrays *a, const double **y, char *msg,
			   size_t msglen)
{
	int im = ps->ycol[0] ? strstr(ps->ycol, ".im") != NULL
			     : !(ps->show & MOB_SHOW_RE);
	const double *omega = s->rows + column(s, "omega");
	double *c = column_copy(a, s, 0, 1);

	if (!c)
		return -1;
	for (long i = 0; i < s->n; i++) {
		mob_cresult w;

		if (mob_model_unsteady_wall_delta(&s->p, ps->rq.dir,
						  omega[i * s->ncol],
						  s->rq.model, &w)) {
			snprintf(msg, msglen,
				 "ref=wall: the unsteady hard wall failed at omega = %g rad/s",
				 omega[i * s->ncol]);
			return -2;
		}
		c[i] = im ? cimag(w.val) : creal(w.val);
	}
	*y = c;
	return 0;
}

/* Set s's curve of reference r over x, or *y = NULL when the panel does
 * not draw it: the quantity's bulk_col or wall_col, for the mobility the
 * hard-wall constant of the curve's order, or the exact hard wall.  -1 out of
 * memory, -2 (msg set) when the reference cannot be computed. */
static int reference_y(const mob_plot_spec *ps, int r, const series_data *s,
		       arrays *a, const double **y, char *msg, size_t msglen)
{
	const mob_quantity_desc *qd = mob_quantity_of(ps->rq.q);
	const char *col = r == REF_BULK ? qd->bulk_col : qd->wall_col;

	*y = NULL;
	if (r == REF_WALL_EXACT)
		return wall_exact_y(ps, s, a, y, msg, msglen);
	if (!(r == REF_BULK ? ps->ref_bulk : ps->ref_wall))
		return 0;
	if (col) {
		*y = column_copy(a, s, column(s, col), 1);
		return *y ? 0 : -1;
	}
	if (r != REF_WALL || ps->rq.q != MOB_Q_MOBILITY)
		return 0;
	if (mob_model_has_inertia(s->rq.model))
		return unsteady_wall_y(ps, s, a, y, msg, msglen);
	/* the wall of the curve's order (order.h), real: on a panel of Im
	 * alone (component=im) its value there, 0 */
	if (!ps->ycol[0] && !(ps->show & MOB_SHOW_RE))
		return constant_y(a, s, 0, y);
	return constant_y(a, s, mob_model_wall_mobility(&s->p, ps->rq.dir,
							ps->rq.model) - 1, y);
}

/* Two values the same line: equal to 1e-12 relative, a millionth of a
 * pixel on any axis (NaNs, which are not drawn, equal). */
static int same_value(double a, double b)
{
	return a == b || (isnan(a) && isnan(b)) ||
	       fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

static int same_line(const double *xa, const double *ya, const double *xb,
		     const double *yb, long n)
{
	for (long i = 0; i < n; i++)
		if (!same_value(xa[i], xb[i]) || !same_value(ya[i], yb[i]))
			return 0;
	return 1;
}

/* Marks which sets' references are the same line: owner[k][r] is the
 * first set whose reference r coincides with set k's, and sharers[k][r]
 * (for an owner) how many sets draw it. */
static void share_references(const mob_plot_spec *ps, set_refs *sr)
{
	for (int k = 0; k < ps->nsets; k++)
		for (int r = 0; r < REF_KINDS; r++) {
			sr[k].owner[r] = k;
			sr[k].sharers[r] = 0;
			if (!sr[k].y[r])
				continue;
			for (int j = 0; j < k; j++)
				if (sr[j].y[r] && sr[j].n == sr[k].n &&
				    same_line(sr[j].x, sr[j].y[r], sr[k].x,
					      sr[k].y[r], sr[k].n)) {
					sr[k].owner[r] = sr[j].owner[r];
					break;
				}
			sr[sr[k].owner[r]].sharers[r]++;
		}
}

/* The references that set k alone draws, right after its curves: in the
 * set's colour with the reference's dash when the panel has several
 * sets, titled with the set's label. */
static int own_references(const mob_plot_spec *ps, int k, const set_refs *sr,
			  mob_panel *pn, panel_build *pb)
{
	for (int r = 0; r < REF_KINDS; r++) {
		size_t t = pn->ncurves;
		mob_style st = ref_style(r);

		if (!sr->y[r] || sr->owner[r] != k || sr->sharers[r] != 1)
			continue;
		if (ps->nsets > 1)
			st.colour = k + 1;
		if (t < MAX_CURVES)
			curve_title(pb->titles[t], sizeof pb->titles[t], ps, k,
				    NULL, ref_titles[r]);
		if (add_curve(pn, pb->curves, sr->x, sr->y[r], sr->n,
			      t < MAX_CURVES ? pb->titles[t] : NULL, st))
			return -1;
	}
	return 0;
}

/* The references several sets share, once each after all the sets, in
 * the reference's own style. */
static int shared_references(const mob_plot_spec *ps, const set_refs *sr,
			     mob_panel *pn, panel_build *pb)
{
	for (int k = 0; k < ps->nsets; k++)
		for (int r = 0; r < REF_KINDS; r++)
			if (sr[k].y[r] && sr[k].owner[r] == k &&
			    sr[k].sharers[r] > 1 &&
			    add_curve(pn, pb->curves, sr[k].x, sr[k].y[r],
				      sr[k].n, ref_titles[r], ref_style(r)))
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
	if (!ps->ylabel[0] && vacf_y_divisor(ps, 0) != 1) {
		snprintf(pb->ylabel, sizeof pb->ylabel, "-\\phi %s/D_0", ps->x_unit);
		pn->y.label = pb->ylabel;
	}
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

/* Whether a panel draws a membrane part's column (part=shear|bending,
 * or y= a part's column): else its requests leave the parts out. */
static int panel_reads_parts(const mob_plot_spec *ps)
{
	if (ps->ycol[0])
		return mob_quantity_is_part_column(ps->ycol);
	return (ps->show & (MOB_SHOW_SHEAR | MOB_SHOW_BENDING)) != 0;
}

/* Whether the panel draws the quantity's wall column (ref=wall, or y=
 * it). */
static int panel_reads_wall(const mob_plot_spec *ps)
{
	const char *col = mob_quantity_of(ps->rq.q)->wall_col;

	if (ps->ref_wall)
		return 1;
	return col && ps->ycol[0] && !strcmp(ps->ycol, col);
}

/* The direction/model/bending variants of a panel: one request each
 * (at most MAX_VARIANTS), with at most cap points. */
#define MAX_VARIANTS 8

static int variants(const mob_plot_spec *ps, long cap, mob_request *rq,
		    const char **names)
{
	static const char *model_names[2] = { "steady", "unsteady" };
	static const char *bending_names[2] = { "exact", "fit" };
	int n = 0;

	for (int d = 0; d < (ps->ndirs ? ps->ndirs : 1); d++)
	for (int m = 0; m < (ps->nmodels ? ps->nmodels : 1); m++) {
		for (int b = 0; b < (ps->nbendings ? ps->nbendings : 1); b++) {
			rq[n] = ps->rq;
			rq[n].no_parts = !panel_reads_parts(ps);
			/* only where it saves work: equal requests share a
			 * series */
			rq[n].no_wall = mob_model_is_exact(ps->rq.model) &&
					mob_model_has_inertia(ps->rq.model) &&
					!panel_reads_wall(ps);
			if (ps->ndirs)
				rq[n].dir = (mob_dir)ps->dirs[d];
			if (rq[n].range.n > cap && !rq[n].range.x)
				rq[n].range.n = cap; /* a file's x are all drawn */
			names[n] = NULL;
			if (ps->nmodels) {
				rq[n].model = (mob_model_kind)(ps->models[m] |
					(ps->rq.model & ~MOB_UNSTEADY));
				names[n] = model_names[ps->models[m]];
			}
			if (ps->nbendings) {
				rq[n].bending = (mob_bending_kind)ps->bendings[b];
				names[n] = bending_names[ps->bendings[b]];
			}
			if (ps->ndirs)
				names[n] = ps->dirs[d] == MOB_PAR ? "parallel"
								  : "perpendicular";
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

	if (!ps->ycol[0] && ((mob_quantity_of(ps->rq.q)->options &
			      MOB_QOPT_COMPONENTS) ||
	    (ps->rq.q == MOB_Q_VACF && ps->show != (MOB_SHOW_TOTAL | MOB_SHOW_RE | MOB_SHOW_IM))))
		return part_curves(ps, s, k, variant, v, pn, pb, a, x);
	if (t < MAX_CURVES)
		curve_title(pb->titles[t], sizeof pb->titles[t], ps, k, variant,
			    NULL);
	return add_curve(pn, pb->curves, x,
			 column_copy(a, s, column(s, ycol),
				     strcmp(ycol, "scaled") ? 1
							    : vacf_y_divisor(ps, k)),
			 s->n, t < MAX_CURVES ? pb->titles[t] : NULL,
			 colour_style(ps->nsets > 1 ? k + 1 : v ? MOB_COLOUR_SKYBLUE
							    : MOB_COLOUR_VERMILION,
				      variant_dash(v)));
}

/* The power p as markup: a fraction P/Q when it is one with Q <= 12
 * (to 1e-9), else %g. */
static void power_text(double p, char *buf, size_t n)
{
	for (int q = 1; q <= 12; q++) {
		double num = p * q;

		if (fabs(num - round(num)) <= 1e-9 * fmax(1, fabs(num))) {
			if (q == 1)
				snprintf(buf, n, "%.0f", round(num));
			else
				snprintf(buf, n, "%.0f/%d", round(num), q);
			return;
		}
	}
	snprintf(buf, n, "%g", p);
}

/* The x variable's symbol: the default x label up to its unit or its
 * scale ("t" of "t (s)" and of "t/T_s", "z_0" of "z_0/R"). */
static void x_symbol(const mob_plot_spec *ps, char *buf, size_t n)
{
	char label[64];
	const char *l = ps->data_only ? "x"
		      : default_xlabel(ps, label, sizeof label);

	snprintf(buf, n, "%.*s", (int)strcspn(l, " /"), l);
}

/* A guide's legend entry: its label, else the x symbol to its power
 * (t^{-4/3}). */
static void guide_title(const mob_plot_spec *ps, int g, char *buf, size_t n)
{
	char sym[32], pw[32];

	if (ps->guide_label[g][0]) {
		snprintf(buf, n, "%s", ps->guide_label[g]);
		return;
	}
	x_symbol(ps, sym, sizeof sym);
	power_text(ps->guide[g][0], pw, sizeof pw);
	snprintf(buf, n, "%s^{%s}", sym[0] ? sym : "x", pw);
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
		guide_title(ps, g, pb->titles[t], sizeof pb->titles[t]);
	return add_curve(pn, pb->curves, xy, xy + 2, 2,
			 t < MAX_CURVES ? pb->titles[t] : NULL,
			 colour_style(MOB_COLOUR_PURPLE, MOB_DASH_DOTTED));
}

/* The inset's local exponent of one series, styled as its curve. */
static int inset_curve(const mob_plot_spec *ps, const series_data *s, int k,
		       int v, panel_build *pb, arrays *a, const double *x)
{
	mob_curve *ic;

	if (pb->inset.ncurves == MOB_SCENE_MAX_SETS)
		return 0;
	ic = &pb->inset_curves[pb->inset.ncurves++];
	ic->x = x;
	ic->y = column_copy(a, s, column(s, "alpha"), 1);
	ic->n = (size_t)s->n;
	ic->style = colour_style(ps->nsets > 1 ? k + 1
				 : v ? MOB_COLOUR_SKYBLUE : MOB_COLOUR_VERMILION,
				 variant_dash(v));
	return ic->y ? 0 : -1;
}

/* Every set's curves (each variant), each set followed by the
 * references it alone has, then the references sets share: the series
 * and references are all evaluated first, since whether a reference is
 * shared depends on the later sets. */
static int set_curves(const mob_plot_spec *ps, const mob_request *rq,
		      const char *const *names, int nv, cache *c,
		      mob_panel *pn, panel_build *pb, arrays *a, char *msg,
		      size_t msglen)
{
	const series_data *s[MOB_SCENE_MAX_SETS][4];
	const double *x[MOB_SCENE_MAX_SETS][4];

	for (int k = 0; k < ps->nsets; k++) {
		for (int v = 0; v < nv; v++) {
			s[k][v] = series_get(c, &ps->sets[k], &rq[v], msg, msglen);
			if (!s[k][v])
				return -1;
			x[k][v] = column_copy(a, s[k][v], column(s[k][v],
					      x_column(&ps->rq)),
					      ps->x_scale > 0 ? ps->x_scale : 1);
			if (!x[k][v])
				goto full;
		}
		pb->refs[k].x = x[k][0];
		pb->refs[k].n = s[k][0]->n;
		for (int r = 0; r < REF_KINDS; r++) {
			int st = reference_y(ps, r, s[k][0], a,
					     &pb->refs[k].y[r], msg, msglen);

			if (st == -2) {
				c->stats->failure = MOB_SCENE_FAIL_COMPUTATION;
				return -1;
			}
			if (st)
				goto full;
		}
	}
	share_references(ps, pb->refs);
	for (int k = 0; k < ps->nsets; k++) {
		for (int v = 0; v < nv; v++)
			if (main_curve(ps, s[k][v], k, names[v], v, pn, pb, a,
				       x[k][v]) ||
			    (pn->inset && inset_curve(ps, s[k][v], k, v, pb, a,
						      x[k][v])))
				goto full;
		if (own_references(ps, k, &pb->refs[k], pn, pb))
			goto full;
	}
	if (shared_references(ps, pb->refs, pn, pb))
		goto full;
	return 0;
full:
	snprintf(msg, msglen, "out of memory or too many curves in one panel");
	return -1;
}

/* Entries a legend of the panel would have (curves with a title). */
static int legend_entries(const mob_panel *pn)
{
	int n = 0;

	for (size_t i = 0; i < pn->ncurves; i++)
		n += pn->curves[i].title && pn->curves[i].title[0];
	return n;
}

static int build_panel(const mob_plot_spec *ps, long cap, cache *c,
		       mob_panel *pn, panel_build *pb, arrays *a, char *msg,
		       size_t msglen)
{
	mob_request rq[MAX_VARIANTS];
	const char *names[MAX_VARIANTS];
	int nv = variants(ps, cap, rq, names);

	memset(pn, 0, sizeof *pn);
	memset(pb, 0, sizeof *pb);
	pn->curves = pb->curves;
	set_axes(ps, pn, pb);
	if (ps->inset_alpha && !ps->data_only &&
	    (mob_quantity_of(ps->rq.q)->options & MOB_QOPT_INSET))
		alpha_inset(ps, pn, pb);
	if (!ps->data_only && set_curves(ps, rq, names, nv, c, pn, pb, a, msg,
					 msglen))
		return -1;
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

		st.marker = ps->data_line[g] ? MOB_MARKER_NONE
			: (mob_marker)(MOB_MARKER_CIRCLE + (g + g / 8) % 4);
		st.no_line = !ps->data_line[g];
		if (add_curve(pn, pb->curves, ps->data_x[g], ps->data_y[g],
			      (long)ps->data_n[g], ps->data_title[g], st))
			goto full;
		pb->curves[pn->ncurves - 1].xerr = ps->data_xerr[g];
		pb->curves[pn->ncurves - 1].yerr = ps->data_yerr[g];
	}
	if (!ps->legend_on && legend_entries(pn) < 2)
		pn->legend = MOB_LEGEND_NONE; /* a lone curve needs no key */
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
