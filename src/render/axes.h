/* axes.h - ticks and their labels, computed once outside the backends.
 *
 * Log axes: a tick at every decade, labelled 10^{k} (markup, drawn as a
 * real superscript), minor ticks at 2..9 while decades are wide enough,
 * labels thinned to every 2nd, 5th, 10th... decade when they would
 * overlap.  Linear axes: 1-2-5 steps, the finest whose labels do not
 * overlap.  Labels are measured through a callback (the backend's
 * text_extent), so no two labels overlap in the drawn figure.
 */
#ifndef MOB_RENDER_AXES_H
#define MOB_RENDER_AXES_H

#include "backend.h"
#include "figure.h"

#define MOB_AXES_MAX_TICKS 200
#define MOB_AXES_LABEL_MAX 40

typedef struct mob_tick {
	double value;
	int major;                      /* long tick */
	char label[MOB_AXES_LABEL_MAX]; /* markup; "" for none */
} mob_tick;

typedef struct mob_ticks {
	mob_tick tick[MOB_AXES_MAX_TICKS];
	int n;
} mob_ticks;

/* Measures markup at a size in points: width and height in points. */
typedef struct mob_axes_measure {
	int (*extent)(void *ctx, const char *markup, double size,
		double *w, double *h);
	void *ctx;
	double size;
} mob_axes_measure;

/* The data range of the curves' x (which = 0) or y (which = 1) values,
 * finite and, on a log axis, positive, with their error bars.  -1 when
 * there is none. */
int mob_axes_data_range(const mob_curve *c, size_t nc, int which,
	mob_axis_scale scale, double *lo, double *hi);

/* The drawn range of an axis: its own when set, else rounded outward from
 * the data.  Checks the range is usable (log: positive). */
int mob_axes_range(const mob_axis *ax, const mob_curve *c, size_t nc,
	int which, double *lo, double *hi, mob_render_error *err);

/* Ticks for [lo, hi] on an axis length points long; horizontal != 0 for
 * an x axis (labels side by side), else labels stacked. */
int mob_axes_ticks(mob_axis_scale scale, double lo, double hi, double length,
	int horizontal, const mob_axes_measure *m, mob_ticks *out,
	mob_render_error *err);

/* The drawn range of an axis length points long and its ticks: the
 * range of mob_axes_range, except that an auto-ranged linear axis ends
 * at its outermost major ticks, each at the data's extreme when that is
 * on a tick (to half a point) or else at the next tick out, so that no
 * tick step is empty. */
int mob_axes_fit(const mob_axis *ax, const mob_curve *c, size_t nc,
	int which, double length, int horizontal, const mob_axes_measure *m,
	double *lo, double *hi, mob_ticks *out, mob_render_error *err);

/* Position of v in [lo, hi] as a fraction 0..1 (log or linear). */
double mob_axes_frac(mob_axis_scale scale, double lo, double hi, double v);

/* The largest label width and height of a tick set, in points. */
int mob_axes_label_box(const mob_ticks *t, const mob_axes_measure *m,
	double *w, double *h);

#endif
