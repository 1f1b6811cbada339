/* layout.c - margins from the measured labels, plot areas, legends. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "layout.h"
#include "markup.h"

#define MOB_LAYOUT_MAX_PANELS 64

typedef struct measurer {
	mob_device *dev;
	mob_render_error *err;
} measurer;

/* The axes module measures through a plain callback. */
static int device_extent(void *ctx, const char *s, double size, double *w,
	double *h)
{
	mob_device *dev = ctx;
	return dev->be->text_extent(dev, s, size, w, h);
}

/* Width and height of markup s (0 for NULL or ""). */
static int measure(const measurer *m, const char *s, double size, double *w,
	double *h)
{
	*w = *h = 0;
	if (!s || !*s)
		return 0;
	if (m->dev->be->text_extent(m->dev, s, size, w, h))
		return mob_render_fail(m->err, "cannot lay out the label \"%.80s\"", s);
	return 0;
}

/* Appends a warning to the render's note (err may be NULL). */
static void add_note(mob_render_error *err, const char *text)
{
	size_t len;
	if (!err)
		return;
	len = strlen(err->note);
	if (len < sizeof err->note - 1 && !strstr(err->note, text))
		snprintf(err->note + len, sizeof err->note - len, "%s%s",
			len ? "; " : "", text);
}

static int boxes_overlap(const double a[4], const double b[4])
{
	return a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3]
		&& b[1] < a[1] + a[3];
}

static int in_box(const double b[4], double x, double y)
{
	return x >= b[0] && x <= b[0] + b[2] && y >= b[1] && y <= b[1] + b[3];
}

/* The length of segment (x0,y0)-(x1,y1) inside both boxes; an end that
 * is not finite (an error bar's end a log axis cannot show) is moved to
 * the area's edge along the segment's axis. */
static double segment_ink(const double area[4], const double b[4], double x0,
	double y0, double x1, double y1)
{
	if (!isfinite(x0)) x0 = area[0];
	if (!isfinite(x1)) x1 = area[0] + area[2];
	if (!isfinite(y0)) y0 = area[1] + area[3];
	if (!isfinite(y1)) y1 = area[1];
	if (!mob_layout_clip_segment(area, &x0, &y0, &x1, &y1)
	    || !mob_layout_clip_segment(b, &x0, &y0, &x1, &y1))
		return 0;
	return hypot(x1 - x0, y1 - y0) + 1e-3;
}

/* The error bars of point j of cv inside the boxes (as segment_ink). */
static double bar_ink(const mob_panel_layout *pl, const mob_curve *cv,
	size_t j, const double area[4], const double b[4])
{
	double ink = 0, x0, y0, x1, y1;
	double ye = cv->yerr && isfinite(cv->yerr[j]) ? cv->yerr[j] : 0;
	double xe = cv->xerr && isfinite(cv->xerr[j]) ? cv->xerr[j] : 0;
	if (ye > 0) {
		mob_layout_map(pl, cv->x[j], cv->y[j] - ye, &x0, &y0);
		mob_layout_map(pl, cv->x[j], cv->y[j] + ye, &x1, &y1);
		ink += segment_ink(area, b, x0, y0, x1, y1);
	}
	if (xe > 0) {
		mob_layout_map(pl, cv->x[j] - xe, cv->y[j], &x0, &y0);
		mob_layout_map(pl, cv->x[j] + xe, cv->y[j], &x1, &y1);
		ink += segment_ink(area, b, x0, y0, x1, y1);
	}
	return ink;
}

/* How much of a panel's curves a box would hide, in points: the length
 * of their drawn segments and error bars (within the plot area) inside
 * the box grown by 2 pt (half a line's width and a gap), and the size of
 * each marker in it.  0 when it hides nothing. */
static double hidden_ink(const mob_panel_layout *pl, const double box[4])
{
	const mob_panel *p = pl->panel;
	double area[4] = {pl->x, pl->y, pl->w, pl->h};
	double b[4] = {box[0] - 2, box[1] - 2, box[2] + 4, box[3] + 4};
	double ink = 0;
	for (size_t i = 0; i < p->ncurves; i++) {
		const mob_curve *cv = &p->curves[i];
		int line = !cv->style.no_line || cv->style.marker == MOB_MARKER_NONE;
		int have = 0;
		double px = 0, py = 0;
		for (size_t j = 0; j < cv->n; j++) {
			double qx, qy, x0, y0, x1, y1;
			if (!mob_layout_point(pl, cv, j, &qx, &qy)) {
				have = 0;
				continue;
			}
			if (cv->style.marker != MOB_MARKER_NONE && in_box(b, qx, qy)
			    && in_box(area, qx, qy))
				ink += cv->style.marker_size > 0 ? cv->style.marker_size : 5;
			if (cv->xerr || cv->yerr)
				ink += bar_ink(pl, cv, j, area, b);
			x0 = px, y0 = py, x1 = qx, y1 = qy;
			if (line && have && mob_layout_clip_segment(area, &x0, &y0, &x1, &y1)
			    && mob_layout_clip_segment(b, &x0, &y0, &x1, &y1))
				ink += hypot(x1 - x0, y1 - y0) + 1e-3;
			px = qx;
			py = qy;
			have = 1;
		}
	}
	return ink;
}

/* The legend's box of size w x h in a corner of the plot area. */
static void legend_box(const mob_panel_layout *pl, mob_legend_pos pos,
	double w, double h, double box[4])
{
	double pad = 0.4 * pl->font;
	int right = pos == MOB_LEGEND_TOP_RIGHT || pos == MOB_LEGEND_BOTTOM_RIGHT;
	int top = pos == MOB_LEGEND_TOP_RIGHT || pos == MOB_LEGEND_TOP_LEFT;
	box[0] = right ? pl->x + pl->w - w - pad : pl->x + pad;
	box[1] = top ? pl->y + pad : pl->y + pl->h - h - pad;
	box[2] = w;
	box[3] = h;
}

/* How much a legend box would hide: the curves under it, and an inset
 * at inset (w = 0 for none), which counts as more than any curve. */
static double legend_cost(const mob_panel_layout *pl, const double box[4],
	const double inset[4])
{
	double cost = hidden_ink(pl, box);
	if (inset[2] > 0 && boxes_overlap(inset, box))
		cost += 1e12;
	return cost;
}

/* The legend's size (w = 0 without a legend); sets the row and sample. */
static int legend_size(const measurer *m, mob_panel_layout *pl, double *w,
	double *h)
{
	const mob_panel *p = pl->panel;
	double mw = 0, mh = 0, pad = 0.4 * pl->font;
	pl->legend_n = 0;
	*w = *h = 0;
	if (p->legend == MOB_LEGEND_NONE)
		return 0;
	for (size_t i = 0; i < p->ncurves; i++) {
		double tw, th;
		if (!p->curves[i].title || !p->curves[i].title[0])
			continue;
		if (measure(m, p->curves[i].title, pl->font, &tw, &th))
			return -1;
		mw = fmax(mw, tw);
		mh = fmax(mh, th);
		pl->legend_n++;
	}
	if (pl->legend_n == 0)
		return 0;
	pl->legend_row = mh * 1.1;
	pl->legend_sample = 2.2 * pl->font;
	*w = 3 * pad + pl->legend_sample + mw;
	*h = pl->legend_n * pl->legend_row + pad;
	return 0;
}

/* The corner for a w x h legend: the one asked for, or (AUTO) the first
 * of top right, top left, bottom right, bottom left that hides least,
 * given an inset at inset.  *cost is what it hides. */
static mob_legend_pos legend_corner(const mob_panel_layout *pl, double w,
	double h, const double inset[4], double *cost)
{
	static const mob_legend_pos order[] = {MOB_LEGEND_TOP_RIGHT,
		MOB_LEGEND_TOP_LEFT, MOB_LEGEND_BOTTOM_RIGHT, MOB_LEGEND_BOTTOM_LEFT};
	mob_legend_pos pos = pl->panel->legend;
	double box[4];
	if (pos != MOB_LEGEND_AUTO) {
		legend_box(pl, pos, w, h, box);
		*cost = legend_cost(pl, box, inset);
		return pos;
	}
	*cost = INFINITY;
	for (int i = 0; i < 4 && *cost > 0; i++) {
		legend_box(pl, order[i], w, h, box);
		double c = legend_cost(pl, box, inset);
		if (c < *cost) {
			*cost = c;
			pos = order[i];
		}
	}
	return pos;
}

/* A w x h legend box at fractions (ax, ay) of the plot area's free
 * range (0 left/bottom, 1 right/top), a pad off the frame. */
static void legend_at(const mob_panel_layout *pl, double ax, double ay,
	double w, double h, double box[4])
{
	double pad = 0.4 * pl->font;
	box[0] = pl->x + pad + ax * (pl->w - 2 * pad - w);
	box[1] = pl->y + pad + (1 - ay) * (pl->h - 2 * pad - h);
	box[2] = w;
	box[3] = h;
}

/* The legend placed for the inset chosen: its corner, or when no corner
 * is free (AUTO) the first free place of a 5 x 5 grid, column by column
 * from the right, each from the top;
 * a legend that has to hide part of a curve says so in the note. */
static void place_legend(const measurer *m, mob_panel_layout *pl, double w,
	double h)
{
	double cost, box[4];
	pl->legend[2] = pl->legend[3] = 0;
	if (pl->legend_n == 0)
		return;
	pl->legend_pos = legend_corner(pl, w, h, pl->inset_cell, &cost);
	legend_box(pl, pl->legend_pos, w, h, pl->legend);
	if (cost == 0 || pl->panel->legend != MOB_LEGEND_AUTO)
		return;
	for (int i = 0; i < 25; i++) {
		legend_at(pl, 1 - (i / 5) / 4.0, 1 - (i % 5) / 4.0, w, h, box);
		if (legend_cost(pl, box, pl->inset_cell) == 0) {
			memcpy(pl->legend, box, sizeof box);
			return;
		}
	}
	add_note(m->err, "no place in a panel is free for its legend: it "
		"hides part of a curve");
}

static int layout_panel(const measurer *m, const mob_panel *p,
	const double cell[4], double font, int is_inset, const double min[4],
	mob_panel_layout *pl);

/* Where an inset may go: a fraction of the free range along x and y
 * (0 left/bottom, 1 right/top). Corners first, the old default (lower
 * right) leading, then the middles of the sides. */
static const double inset_anchor[][2] = {
	{1, 0}, {0, 1}, {1, 1}, {0, 0}, {1, 0.5}, {0.5, 0}, {0.5, 1}, {0, 0.5}
};
static const double inset_scale[] = {1, 0.85, 0.7, 0.55};

/* The anchor a forced corner names (inset_anchor's row). */
static int corner_anchor(mob_inset_pos pos)
{
	switch (pos) {
	case MOB_INSET_TOP_RIGHT: return 2;
	case MOB_INSET_TOP_LEFT: return 1;
	case MOB_INSET_BOTTOM_LEFT: return 3;
	default: return 0;
	}
}

/* The cell of an inset w x h points at an anchor of the plot area, kept
 * off the frame by its ticks. */
static void anchored_cell(const mob_panel_layout *pl, const double a[2],
	double w, double h, double cell[4])
{
	double gap = pl->tick_major + 0.3 * pl->font;
	cell[0] = pl->x + gap + a[0] * (pl->w - 2 * gap - w);
	cell[1] = pl->y + gap + (1 - a[1]) * (pl->h - 2 * gap - h);
	cell[2] = w;
	cell[3] = h;
}

/* Whether an inset fits its labels in a cell of w x h points. */
static int inset_fits(const measurer *m, const mob_panel_layout *pl,
	double w, double h)
{
	static const double none[4] = {0, 0, 0, 0};
	mob_panel_layout trial;
	mob_render_error scratch = {0};
	measurer quiet = {m->dev, &scratch};
	double cell[4] = {0, 0, w, h};
	return layout_panel(&quiet, pl->panel->inset, cell, 0.8 * pl->font, 1,
		none, &trial) == 0;
}

/* The inset's cell: at its box (BOX), or the first anchor and largest
 * size at which it hides no curve and leaves the legend a free corner;
 * else the place that hides least.  Shrinking or covering is noted. */
static void place_inset(const measurer *m, mob_panel_layout *pl,
	double lw, double lh)
{
	const mob_panel *p = pl->panel;
	double w = (p->inset_box[2] > 0 ? p->inset_box[2] : 0.46) * pl->w;
	double h = (p->inset_box[3] > 0 ? p->inset_box[3] : 0.46) * pl->h;
	double best[4], best_ink = INFINITY, best_leg = INFINITY, best_scale = 1;
	int na = sizeof inset_anchor / sizeof inset_anchor[0];
	if (p->inset_pos == MOB_INSET_BOX) {
		pl->inset_cell[0] = pl->x + p->inset_box[0] * pl->w;
		pl->inset_cell[1] = pl->y + pl->h - p->inset_box[1] * pl->h - h;
		pl->inset_cell[2] = w;
		pl->inset_cell[3] = h;
		return;
	}
	anchored_cell(pl, inset_anchor[corner_anchor(p->inset_pos)], w, h, best);
	for (int k = 0; k < 4 && best_ink + best_leg > 0; k++) {
		double s = inset_scale[k];
		if (k > 0 && !inset_fits(m, pl, s * w, s * h))
			break;
		for (int a = 0; a < na && best_ink + best_leg > 0; a++) {
			double cell[4], leg = 0;
			if (p->inset_pos != MOB_INSET_AUTO && a != corner_anchor(p->inset_pos))
				continue;
			anchored_cell(pl, inset_anchor[a], s * w, s * h, cell);
			double ink = hidden_ink(pl, cell);
			if (pl->legend_n > 0)
				legend_corner(pl, lw, lh, cell, &leg);
			if (ink < best_ink || (ink == best_ink && leg < best_leg)) {
				memcpy(best, cell, sizeof best);
				best_ink = ink;
				best_leg = leg;
				best_scale = s;
			}
		}
	}
	memcpy(pl->inset_cell, best, sizeof best);
	if (best_ink > 0)
		add_note(m->err, "no place in a panel is free for its inset: it "
			"hides part of a curve");
	else if (best_scale < 1)
		add_note(m->err, "an inset is drawn smaller than asked, to keep "
			"clear of the curves");
}

/* Ranges and ticks for the current plot area (a linear auto-range ends
 * on the ticks it gets) and the label boxes they need. */
static int layout_ticks(const measurer *m, mob_panel_layout *pl, double *xw,
	double *xh, double *yw, double *yh)
{
	const mob_panel *p = pl->panel;
	mob_axes_measure am = {device_extent, m->dev, pl->font};
	if (mob_axes_fit(&p->x, p->curves, p->ncurves, 0, pl->w, 1, &am,
		    &pl->xlo, &pl->xhi, &pl->xt, m->err)
	    || mob_axes_fit(&p->y, p->curves, p->ncurves, 1, pl->h, 0, &am,
		    &pl->ylo, &pl->yhi, &pl->yt, m->err))
		return -1;
	if (mob_axes_label_box(&pl->xt, &am, xw, xh)
	    || mob_axes_label_box(&pl->yt, &am, yw, yh))
		return mob_render_fail(m->err, "cannot measure tick labels");
	return 0;
}

/* Plot area inside cell: margins (at least min: left, top, right, bottom)
 * grow until the labels fit; three passes suffice, since ticks depend on
 * the area only through label thinning. */
static int layout_panel(const measurer *m, const mob_panel *p,
	const double cell[4], double font, int is_inset, const double min[4],
	mob_panel_layout *pl)
{
	double xl_w, xl_h, yl_w, yl_h, t_w, t_h, l_w, l_h;
	double pad = 0.4 * font;
	memset(pl, 0, sizeof *pl);
	pl->panel = p;
	pl->is_inset = is_inset;
	pl->inset = -1;
	memcpy(pl->cell, cell, sizeof pl->cell);
	pl->font = font;
	pl->tick_major = 0.55 * font;
	pl->tick_minor = 0.3 * font;
	if (mob_axes_range(&p->x, p->curves, p->ncurves, 0, &pl->xlo, &pl->xhi,
		    m->err)
	    || mob_axes_range(&p->y, p->curves, p->ncurves, 1, &pl->ylo, &pl->yhi,
		    m->err))
		return -1;
	if (measure(m, p->x.label, font, &xl_w, &xl_h)
	    || measure(m, p->y.label, font, &yl_w, &yl_h)
	    || measure(m, p->title, font, &t_w, &t_h)
	    || measure(m, p->label, font, &l_w, &l_h))
		return -1;
	double left = 4 * font, bottom = 3 * font, right = pad, top = pad;
	for (int pass = 0; pass < 3; pass++) {
		double xw, xh, yw, yh;
		pl->x = cell[0] + left;
		pl->y = cell[1] + top;
		pl->w = cell[2] - left - right;
		pl->h = cell[3] - top - bottom;
		if (pl->w < 2 * font || pl->h < 2 * font)
			return mob_render_fail(m->err, "%s of %.0f x %.0f pt is too "
				"small for its labels", is_inset ? "an inset" : "a panel",
				cell[2], cell[3]);
		if (layout_ticks(m, pl, &xw, &xh, &yw, &yh))
			return -1;
		left = 1.5 * pad + yw + (yl_h > 0 ? pad + yl_h : 0);
		bottom = 1.5 * pad + xh + (xl_h > 0 ? pad + xl_h : 0);
		right = fmax(1.5 * pad, xw / 2 + pad);
		top = fmax(1.5 * pad, yh / 2 + pad);
		if (t_h > 0)
			top += t_h + pad;
		if (l_h > 0)
			top = fmax(top, l_h + yh / 2 + pad);
		left = fmax(left, min[0]);
		top = fmax(top, min[1]);
		right = fmax(right, min[2]);
		bottom = fmax(bottom, min[3]);
	}
	double lw, lh;
	if (legend_size(m, pl, &lw, &lh))
		return -1;
	if (p->inset && !is_inset)
		place_inset(m, pl, lw, lh);
	place_legend(m, pl, lw, lh);
	return 0;
}

static size_t count_insets(const mob_figure *fig)
{
	size_t n = 0;
	for (int i = 0; i < fig->rows * fig->cols; i++)
		n += fig->panels[i].inset != NULL;
	return n;
}

static int check_figure(const mob_figure *fig, mob_render_error *err)
{
	if (!fig || !fig->panels || fig->rows < 1 || fig->cols < 1)
		return mob_render_fail(err, "a figure needs at least one panel "
			"(rows and cols >= 1)");
	if (fig->rows * fig->cols > MOB_LAYOUT_MAX_PANELS)
		return mob_render_fail(err, "%d x %d panels: at most %d allowed",
			fig->rows, fig->cols, MOB_LAYOUT_MAX_PANELS);
	for (int i = 0; i < fig->rows * fig->cols; i++) {
		const mob_panel *p = &fig->panels[i];
		for (size_t j = 0; j < p->ncurves; j++)
			if (p->curves[j].n > 0 && (!p->curves[j].x || !p->curves[j].y))
				return mob_render_fail(err, "panel %d curve %zu has %zu "
					"points but no data", i + 1, j + 1, p->curves[j].n);
	}
	return 0;
}

/* The cell of grid panel i. */
static void grid_cell(const mob_figure *fig, const mob_layout *lay, int i,
	double cell[4])
{
	double cw = lay->width / fig->cols;
	double ch = (lay->height - lay->title_h) / fig->rows;
	cell[0] = (i % fig->cols) * cw;
	cell[1] = lay->title_h + (i / fig->cols) * ch;
	cell[2] = cw;
	cell[3] = ch;
}

/* Margins shared along rows (top, bottom) and columns (left, right), so
 * that the plot areas of a grid line up. */
static void shared_margins(const mob_figure *fig, const mob_layout *lay,
	int i, double min[4])
{
	min[0] = min[1] = min[2] = min[3] = 0;
	for (int j = 0; j < fig->rows * fig->cols; j++) {
		const mob_panel_layout *q = &lay->panel[j];
		if (j % fig->cols == i % fig->cols) {
			min[0] = fmax(min[0], q->x - q->cell[0]);
			min[2] = fmax(min[2], q->cell[0] + q->cell[2] - q->x - q->w);
		}
		if (j / fig->cols == i / fig->cols) {
			min[1] = fmax(min[1], q->y - q->cell[1]);
			min[3] = fmax(min[3], q->cell[1] + q->cell[3] - q->y - q->h);
		}
	}
}

static int layout_grid(const measurer *m, const mob_figure *fig,
	mob_layout *lay)
{
	static const double none[4] = {0, 0, 0, 0};
	int np = fig->rows * fig->cols;
	double cell[4], min[MOB_LAYOUT_MAX_PANELS][4];
	size_t next = (size_t)np;
	for (int i = 0; i < np; i++) {
		grid_cell(fig, lay, i, cell);
		if (layout_panel(m, &fig->panels[i], cell, lay->font, 0, none,
			    &lay->panel[i]))
			return -1;
	}
	for (int i = 0; np > 1 && i < np; i++)
		shared_margins(fig, lay, i, min[i]);
	for (int i = 0; np > 1 && i < np; i++) {
		grid_cell(fig, lay, i, cell);
		if (layout_panel(m, &fig->panels[i], cell, lay->font, 0, min[i],
			    &lay->panel[i]))
			return -1;
	}
	for (int i = 0; i < np; i++) {
		mob_panel_layout *pl = &lay->panel[i];
		if (!fig->panels[i].inset)
			continue;
		pl->inset = (long)next;
		if (layout_panel(m, fig->panels[i].inset, pl->inset_cell,
			    0.8 * lay->font, 1,
			    none, &lay->panel[next++]))
			return -1;
	}
	return 0;
}

int mob_layout_compute(const mob_figure *fig, mob_device *dev,
	mob_layout **out, mob_render_error *err)
{
	*out = NULL;
	if (check_figure(fig, err))
		return -1;
	mob_layout *lay = calloc(1, sizeof *lay);
	size_t n = (size_t)(fig->rows * fig->cols) + count_insets(fig);
	if (lay)
		lay->panel = calloc(n, sizeof *lay->panel);
	if (!lay || !lay->panel) {
		mob_layout_free(lay);
		return mob_render_fail(err, "out of memory laying out %zu panels", n);
	}
	lay->n = n;
	mob_figure_size_pt(fig, &lay->width, &lay->height);
	mob_figure_size_px(fig, &lay->width_px, &lay->height_px);
	lay->px_per_pt = lay->width_px / lay->width;
	lay->font = fig->font_size > 0 ? fig->font_size : 10;
	measurer m = {dev, err};
	double tw, th;
	int st = measure(&m, fig->title, 1.2 * lay->font, &tw, &th);
	lay->title_h = th > 0 ? th + 0.8 * lay->font : 0;
	if (st || layout_grid(&m, fig, lay)) {
		mob_layout_free(lay);
		return -1;
	}
	*out = lay;
	return 0;
}

void mob_layout_free(mob_layout *lay)
{
	if (!lay)
		return;
	free(lay->panel);
	free(lay);
}

void mob_layout_map(const mob_panel_layout *pl, double x, double y,
	double *px, double *py)
{
	const mob_panel *p = pl->panel;
	*px = pl->x + mob_axes_frac(p->x.scale, pl->xlo, pl->xhi, x) * pl->w;
	*py = pl->y + pl->h
		- mob_axes_frac(p->y.scale, pl->ylo, pl->yhi, y) * pl->h;
}

const mob_panel_layout *mob_layout_inset(const mob_layout *lay, size_t i)
{
	if (i >= lay->n || lay->panel[i].inset < 0)
		return NULL;
	return &lay->panel[lay->panel[i].inset];
}

int mob_layout_point(const mob_panel_layout *pl, const mob_curve *c, size_t i,
	double *px, double *py)
{
	double x = c->x[i], y = c->y[i];
	if (!isfinite(x) || !isfinite(y))
		return 0;
	if ((pl->panel->x.scale == MOB_AXIS_LOG && x <= 0)
	    || (pl->panel->y.scale == MOB_AXIS_LOG && y <= 0))
		return 0;
	mob_layout_map(pl, x, y, px, py);
	return isfinite(*px) && isfinite(*py);
}

int mob_layout_clip_segment(const double b[4], double *x0, double *y0,
	double *x1, double *y1)
{
	double t0 = 0, t1 = 1, dx = *x1 - *x0, dy = *y1 - *y0;
	double p[4] = {-dx, dx, -dy, dy};
	double q[4] = {*x0 - b[0], b[0] + b[2] - *x0, *y0 - b[1], b[1] + b[3] - *y0};
	for (int i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return 0;
			continue;
		}
		double t = q[i] / p[i];
		if (p[i] < 0 && t > t0) t0 = t;
		if (p[i] > 0 && t < t1) t1 = t;
		if (t0 > t1)
			return 0;
	}
	double ax = *x0 + t0 * dx, ay = *y0 + t0 * dy;
	*x1 = *x0 + t1 * dx;
	*y1 = *y0 + t1 * dy;
	*x0 = ax;
	*y0 = ay;
	return 1;
}
