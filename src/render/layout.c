/* layout.c - margins from the measured labels, plot areas, legends. */
#include <math.h>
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

static void inset_cell(const mob_panel_layout *parent, double cell[4]);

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

static int in_box(const double b[4], double x, double y)
{
	return x >= b[0] && x <= b[0] + b[2] && y >= b[1] && y <= b[1] + b[3];
}

/* How much a legend box would hide: data points under it, and the inset
 * (which counts as more than any number of points). */
static double legend_cost(const mob_panel_layout *pl, const double box[4])
{
	const mob_panel *p = pl->panel;
	double cost = 0;
	if (p->inset) {
		double c[4];
		inset_cell(pl, c);
		if (c[0] < box[0] + box[2] && box[0] < c[0] + c[2]
		    && c[1] < box[1] + box[3] && box[1] < c[1] + c[3])
			cost += 1e12;
	}
	for (size_t i = 0; i < p->ncurves; i++) {
		const mob_curve *cv = &p->curves[i];
		for (size_t j = 0; j < cv->n; j++) {
			double x, y;
			if (!isfinite(cv->x[j]) || !isfinite(cv->y[j])
			    || (p->x.scale == MOB_AXIS_LOG && cv->x[j] <= 0)
			    || (p->y.scale == MOB_AXIS_LOG && cv->y[j] <= 0))
				continue;
			mob_layout_map(pl, cv->x[j], cv->y[j], &x, &y);
			cost += in_box(box, x, y);
		}
	}
	return cost;
}

/* Legend box of a panel's titled curves in the corner it asks for. */
static int layout_legend(const measurer *m, mob_panel_layout *pl)
{
	const mob_panel *p = pl->panel;
	double mw = 0, mh = 0, pad = 0.4 * pl->font;
	pl->legend_n = 0;
	pl->legend[2] = pl->legend[3] = 0;
	if (p->legend == MOB_LEGEND_NONE)
		return 0;
	for (size_t i = 0; i < p->ncurves; i++) {
		double w, h;
		if (!p->curves[i].title || !p->curves[i].title[0])
			continue;
		if (measure(m, p->curves[i].title, pl->font, &w, &h))
			return -1;
		mw = fmax(mw, w);
		mh = fmax(mh, h);
		pl->legend_n++;
	}
	if (pl->legend_n == 0)
		return 0;
	pl->legend_row = mh * 1.1;
	pl->legend_sample = 2.2 * pl->font;
	double w = 3 * pad + pl->legend_sample + mw;
	double h = pl->legend_n * pl->legend_row + pad;
	mob_legend_pos pos = p->legend;
	if (pos == MOB_LEGEND_AUTO) {
		static const mob_legend_pos order[] = {MOB_LEGEND_TOP_RIGHT,
			MOB_LEGEND_TOP_LEFT, MOB_LEGEND_BOTTOM_RIGHT,
			MOB_LEGEND_BOTTOM_LEFT};
		double best = INFINITY, box[4];
		for (int i = 0; i < 4; i++) {
			legend_box(pl, order[i], w, h, box);
			double cost = legend_cost(pl, box);
			if (cost < best) {
				best = cost;
				pos = order[i];
			}
		}
	}
	pl->legend_pos = pos;
	legend_box(pl, pos, w, h, pl->legend);
	return 0;
}

/* Ticks for the current plot area and the label boxes they need. */
static int layout_ticks(const measurer *m, mob_panel_layout *pl, double *xw,
	double *xh, double *yw, double *yh)
{
	const mob_panel *p = pl->panel;
	mob_axes_measure am = {device_extent, m->dev, pl->font};
	if (mob_axes_ticks(p->x.scale, pl->xlo, pl->xhi, pl->w, 1, &am, &pl->xt,
		    m->err)
	    || mob_axes_ticks(p->y.scale, pl->ylo, pl->yhi, pl->h, 0, &am, &pl->yt,
		    m->err))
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
	return layout_legend(m, pl);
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

/* The inset's cell inside its parent's plot area. */
static void inset_cell(const mob_panel_layout *parent, double cell[4])
{
	static const double def[4] = {0.5, 0.1, 0.46, 0.46};
	const double *b = parent->panel->inset_box;
	if (b[2] <= 0 || b[3] <= 0)
		b = def;
	cell[0] = parent->x + b[0] * parent->w;
	cell[1] = parent->y + parent->h - (b[1] + b[3]) * parent->h;
	cell[2] = b[2] * parent->w;
	cell[3] = b[3] * parent->h;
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
		inset_cell(pl, cell);
		pl->inset = (long)next;
		if (layout_panel(m, fig->panels[i].inset, cell, 0.8 * lay->font, 1,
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
