/* layout.h - where everything of a figure goes, computed once for all
 * backends: plot areas, axis ranges, ticks, legend boxes.  Points from the
 * top left of the page, y downwards. */
#ifndef MOB_RENDER_LAYOUT_H
#define MOB_RENDER_LAYOUT_H

#include "axes.h"
#include "backend.h"
#include "figure.h"

typedef struct mob_panel_layout {
	const mob_panel *panel;
	int is_inset;
	double cell[4];         /* x, y, w, h: the panel with its labels */
	double x, y, w, h;      /* the plot area (inside the frame) */
	double xlo, xhi, ylo, yhi;
	mob_ticks xt, yt;
	double font;            /* font size in points */
	double tick_major, tick_minor;
	double legend[4];       /* x, y, w, h; w = 0 without a legend */
	double legend_row;      /* height of one legend entry */
	double legend_sample;   /* length of the sample line */
	size_t legend_n;
	mob_legend_pos legend_pos;  /* the corner used (AUTO resolved) */
	long inset;             /* index of the inset's layout, -1 for none */
	double inset_cell[4];   /* where the inset goes (w = 0 without) */
} mob_panel_layout;

typedef struct mob_layout {
	double width, height;   /* page in points */
	double px_per_pt;
	int width_px, height_px;
	double font;
	double title_h;         /* height taken by the figure title */
	size_t n;               /* panels (rows x cols), then insets */
	mob_panel_layout *panel;
} mob_layout;

/* Compute the layout of fig, measuring text through an open device whose
 * table is completed.  *out is freed with mob_layout_free. */
int mob_layout_compute(const mob_figure *fig, mob_device *dev,
	mob_layout **out, mob_render_error *err);
void mob_layout_free(mob_layout *lay);

/* Data (x, y) to page points within a panel's plot area. */
void mob_layout_map(const mob_panel_layout *pl, double x, double y,
	double *px, double *py);

/* Point i of curve c mapped to the page, or 0 when it cannot be drawn
 * (not finite, or not positive on a log axis). */
int mob_layout_point(const mob_panel_layout *pl, const mob_curve *c, size_t i,
	double *px, double *py);

/* Clip segment (x0,y0)-(x1,y1) to the box b (x, y, w, h) in place
 * (Liang-Barsky); 0 when it lies outside. */
int mob_layout_clip_segment(const double b[4], double *x0, double *y0,
	double *x1, double *y1);

/* The inset layout of panel i, or NULL. */
const mob_panel_layout *mob_layout_inset(const mob_layout *lay, size_t i);

#endif
