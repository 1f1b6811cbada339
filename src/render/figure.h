/* figure.h - the description of a figure, filled by the scene layer.
 *
 * Knows nothing of physics: a figure is a grid of panels, a panel has two
 * axes, curves, a legend, a label and an optional inset.  All pointers are
 * borrowed: the render layer reads them during mob_render() and keeps
 * nothing.  A zero-initialised struct is a valid default everywhere
 * (auto ranges, linear axes, solid black lines, legend placed where
 * it hides the fewest points).
 */
#ifndef MOB_RENDER_FIGURE_H
#define MOB_RENDER_FIGURE_H

#include <stddef.h>

/* Okabe-Ito colour-blind-safe palette; indices into mob_figure_palette. */
enum mob_colour {
	MOB_COLOUR_BLACK = 0,
	MOB_COLOUR_ORANGE,
	MOB_COLOUR_SKYBLUE,
	MOB_COLOUR_GREEN,
	MOB_COLOUR_YELLOW,
	MOB_COLOUR_BLUE,
	MOB_COLOUR_VERMILION,
	MOB_COLOUR_PURPLE,
	MOB_COLOUR_COUNT
};

typedef enum mob_dash {
	MOB_DASH_SOLID = 0,
	MOB_DASH_DASHED,
	MOB_DASH_DASHDOT,
	MOB_DASH_DOTTED
} mob_dash;

typedef enum mob_marker {
	MOB_MARKER_NONE = 0,
	MOB_MARKER_CIRCLE,
	MOB_MARKER_SQUARE,
	MOB_MARKER_TRIANGLE,
	MOB_MARKER_CROSS
} mob_marker;

/* How a curve is drawn.  width and marker_size are in points; 0 means the
 * default (1.5 pt lines, 5 pt markers).  A curve with a marker and
 * no_line set is drawn as data points only. */
typedef struct mob_style {
	int colour;             /* enum mob_colour */
	mob_dash dash;
	double width;
	mob_marker marker;
	double marker_size;
	int no_line;
} mob_style;

typedef enum mob_axis_scale {
	MOB_AXIS_LINEAR = 0,
	MOB_AXIS_LOG
} mob_axis_scale;

/* One axis.  With has_range == 0 the range is taken from the data (log:
 * whole decades when the data span more than one; linear: tick multiples). */
typedef struct mob_axis {
	mob_axis_scale scale;
	int has_range;
	double min, max;
	const char *label;      /* label markup (markup.h), NULL for none */
} mob_axis;

/* A curve; xerr and yerr (NULL for none) are the half-lengths of the
 * error bars drawn through each marker, in data units (a log axis draws
 * v - err <= 0 down to its lower end). */
typedef struct mob_curve {
	const double *x, *y;
	size_t n;
	const char *title;      /* legend entry markup; NULL or "" for none */
	mob_style style;
	const double *xerr, *yerr;
} mob_curve;

/* AUTO picks the corner that hides the fewest data points (and not the
 * inset), preferring top right. */
typedef enum mob_legend_pos {
	MOB_LEGEND_AUTO = 0,
	MOB_LEGEND_TOP_RIGHT,
	MOB_LEGEND_TOP_LEFT,
	MOB_LEGEND_BOTTOM_LEFT,
	MOB_LEGEND_BOTTOM_RIGHT,
	MOB_LEGEND_NONE
} mob_legend_pos;

/* Where an inset goes.  AUTO: the first place, at the largest of a few
 * sizes, where it hides no curve and leaves the legend a corner that
 * hides none (corners first, then the middles of the sides); when there
 * is none it takes the place that hides least and the render's note says
 * so.  A corner forces the corner (the size still shrinks to keep clear
 * of curves).  BOX puts it at inset_box as given. */
typedef enum mob_inset_pos {
	MOB_INSET_AUTO = 0,
	MOB_INSET_TOP_RIGHT,
	MOB_INSET_TOP_LEFT,
	MOB_INSET_BOTTOM_LEFT,
	MOB_INSET_BOTTOM_RIGHT,
	MOB_INSET_BOX
} mob_inset_pos;

typedef struct mob_panel mob_panel;

/* A panel: axes, curves, legend, label ("(a)") and an optional inset.
 * The inset box is in fractions of the parent's plot area, measured from
 * its lower left corner: x, y are used with MOB_INSET_BOX only, w, h are
 * the inset's largest size (0 for the default, 0.46 x 0.46). */
struct mob_panel {
	mob_axis x, y;
	const mob_curve *curves;
	size_t ncurves;
	mob_legend_pos legend;
	const char *label;
	const char *title;      /* panel title above the plot, NULL for none */
	const mob_panel *inset;
	double inset_box[4];    /* x, y, w, h */
	mob_inset_pos inset_pos;
};

typedef enum mob_size_unit {
	MOB_SIZE_PIXELS = 0,
	MOB_SIZE_INCHES
} mob_size_unit;

/* A figure: size (0 = 800 x 600 pixels), dpi (0 = 96; converts between
 * pixels and the points used by PDF/SVG), a title, font size in points
 * (0 = 10) and rows x cols panels stored row by row. */
typedef struct mob_figure {
	double width, height;
	mob_size_unit unit;
	double dpi;
	double font_size;
	const char *title;
	int rows, cols;
	const mob_panel *panels;
} mob_figure;

/* Okabe-Ito colours as 0xRRGGBB. */
extern const unsigned mob_figure_palette[MOB_COLOUR_COUNT];

/* Reference-curve styles of the paper: bulk dashed black, hard wall
 * dash-dotted blue. */
mob_style mob_figure_style_bulk(void);
mob_style mob_figure_style_wall(void);

/* The dash pattern of a style in points (at most 4 lengths, returned
 * as the count; 0 for solid), scaled with lines wider than 1.5 pt, and
 * the line width in *width: what every drawing backend strokes. */
int mob_figure_dash(const mob_style *st, double *width, double pattern[4]);

/* A palette index as 0xRRGGBB; an index out of range is the first
 * colour. */
unsigned mob_figure_colour(int colour);

/* What a drawing backend strokes for a style: colour, width and dashes
 * (mob_figure_dash), round caps for dotted lines (their dots are the caps
 * of short dashes), and always round joins. */
typedef struct mob_stroke {
	unsigned rgb;
	double width;
	double dash[4];
	int ndash;        /* 0: solid */
	int round_caps;
} mob_stroke;

mob_stroke mob_figure_stroke(const mob_style *st);

/* The stroke of markers' outlines: the curve's colour, solid, 1 pt. */
mob_stroke mob_figure_marker_stroke(const mob_style *st);

/* The figure's size in points (1/72 in) and in pixels for raster output. */
void mob_figure_size_pt(const mob_figure *fig, double *w, double *h);
void mob_figure_size_px(const mob_figure *fig, int *w, int *h);

#endif
