/* axes.c - tick generation and label thinning. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axes.h"

int mob_axes_data_range(const mob_curve *c, size_t nc, int which,
	mob_axis_scale scale, double *lo, double *hi)
{
	double a = INFINITY, b = -INFINITY;
	for (size_t i = 0; i < nc; i++) {
		const double *v = which ? c[i].y : c[i].x;
		const double *e = which ? c[i].yerr : c[i].xerr;
		for (size_t j = 0; v && j < c[i].n; j++) {
			if (!isfinite(v[j]) || (scale == MOB_AXIS_LOG && v[j] <= 0))
				continue;
			/* the error bars are in the range too (the lower end only
			 * where a log axis can show it) */
			double d = e && isfinite(e[j]) && e[j] > 0 ? e[j] : 0;
			double lo = scale == MOB_AXIS_LOG && v[j] - d <= 0 ? v[j]
				: v[j] - d;
			if (lo < a) a = lo;
			if (v[j] + d > b) b = v[j] + d;
		}
	}
	if (!(a <= b))
		return -1;
	*lo = a;
	*hi = b;
	return 0;
}

/* 1, 2 or 5 times a power of ten, the smallest not below x > 0. */
static double nice_step(double x)
{
	double p = pow(10, floor(log10(x)));
	double m = x / p;
	return (m <= 1 + 1e-9 ? 1 : m <= 2 + 1e-9 ? 2 : m <= 5 + 1e-9 ? 5 : 10) * p;
}

/* v rounded down (up) to the nearest step x 10^k, the steps ascending
 * from 1 to 10. */
static double round_to_steps(double v, int up, const double *steps, int n)
{
	double p = pow(10, floor(log10(v))), m = v / p;
	if (up) {
		for (int i = 0; i < n; i++)
			if (steps[i] >= m * (1 - 1e-9))
				return steps[i] * p;
		return 10 * p;
	}
	for (int i = n - 1; i >= 0; i--)
		if (steps[i] <= m * (1 + 1e-9))
			return steps[i] * p;
	return p;
}

/* A log auto-range ends at the first 1, 2 or 5 x 10^k beyond the data
 * (any m x 10^k for data within a decade), as gnuplot's and
 * matplotlib's do, so that no decade opens empty. */
static void auto_range_log(double *lo, double *hi)
{
	static const double wide[] = {1, 2, 5, 10};
	static const double narrow[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
	int within = log10(*hi) - log10(*lo) <= 1 + 1e-9;
	const double *steps = within ? narrow : wide;
	int n = within ? 10 : 4;
	if (*lo == *hi) {
		*lo /= 10;
		*hi *= 10;
		return;
	}
	*lo = round_to_steps(*lo, 0, steps, n);
	*hi = round_to_steps(*hi, 1, steps, n);
}

static void auto_range(mob_axis_scale scale, double *lo, double *hi)
{
	if (scale == MOB_AXIS_LOG) {
		auto_range_log(lo, hi);
		return;
	}
	if (*lo == *hi) {
		double d = *lo == 0 ? 1 : fabs(*lo) * 0.1;
		*lo -= d;
		*hi += d;
	}
	double step = nice_step((*hi - *lo) / 5);
	*lo = floor(*lo / step + 1e-9) * step;
	*hi = ceil(*hi / step - 1e-9) * step;
}

int mob_axes_range(const mob_axis *ax, const mob_curve *c, size_t nc,
	int which, double *lo, double *hi, mob_render_error *err)
{
	const char *name = which ? "y" : "x";
	if (ax->has_range) {
		*lo = ax->min;
		*hi = ax->max;
	} else if (mob_axes_data_range(c, nc, which, ax->scale, lo, hi) == 0) {
		auto_range(ax->scale, lo, hi);
	} else {
		*lo = ax->scale == MOB_AXIS_LOG ? 1 : 0;
		*hi = 10;
	}
	if (!isfinite(*lo) || !isfinite(*hi) || !(*lo < *hi))
		return mob_render_fail(err, "%s range %g..%g must be finite with "
			"min < max", name, *lo, *hi);
	if (ax->scale == MOB_AXIS_LOG && *lo <= 0)
		return mob_render_fail(err, "log %s range %g..%g must be positive",
			name, *lo, *hi);
	return 0;
}

double mob_axes_frac(mob_axis_scale scale, double lo, double hi, double v)
{
	if (scale == MOB_AXIS_LOG)
		return (log10(v) - log10(lo)) / (log10(hi) - log10(lo));
	return (v - lo) / (hi - lo);
}

static int add_tick(mob_ticks *t, double v, int major, const char *label)
{
	if (t->n >= MOB_AXES_MAX_TICKS)
		return -1;
	mob_tick *k = &t->tick[t->n++];
	k->value = v;
	k->major = major;
	snprintf(k->label, sizeof k->label, "%s", label ? label : "");
	return 0;
}

/* True when the labels of t, placed along an axis, do not overlap. */
static int labels_fit(const mob_ticks *t, mob_axis_scale scale, double lo,
	double hi, double length, int horizontal, const mob_axes_measure *m)
{
	double gap = 0.6 * m->size, prev_pos = 0, prev_half = 0;
	int have_prev = 0;
	for (int i = 0; i < t->n; i++) {
		if (!t->tick[i].label[0])
			continue;
		double w = 0, h = 0;
		if (m->extent(m->ctx, t->tick[i].label, m->size, &w, &h))
			return 0;
		double half = (horizontal ? w : h) / 2;
		double pos = mob_axes_frac(scale, lo, hi, t->tick[i].value) * length;
		if (have_prev && pos - prev_pos < half + prev_half + gap)
			return 0;
		prev_pos = pos;
		prev_half = half;
		have_prev = 1;
	}
	return 1;
}

/* A linear tick label: fixed decimals from the step, or m x 10^k when the
 * numbers are very large or very small. */
static void linear_label(double v, double step, double vmax, char *buf,
	size_t n)
{
	if (fabs(v) < step * 1e-6) {
		snprintf(buf, n, "0");
		return;
	}
	if (vmax >= 1e5 || vmax < 1e-3) {
		int k = (int)floor(log10(fabs(v)) + 1e-9);
		double s = pow(10, k);
		int dec = (int)fmax(0, -floor(log10(step / s) + 1e-9));
		snprintf(buf, n, "%.*f\\times10^{%d}", dec, v / s, k);
		return;
	}
	int dec = (int)fmax(0, -floor(log10(step) + 1e-9));
	snprintf(buf, n, "%.*f", dec, v);
}

static int linear_ticks(double lo, double hi, double step, double length,
	mob_ticks *t)
{
	double vmax = fmax(fabs(lo), fabs(hi));
	long i0 = (long)ceil(lo / step - 1e-9), i1 = (long)floor(hi / step + 1e-9);
	double m = step / pow(10, floor(log10(step) + 1e-9));
	int sub = fabs(m - 2) < 1e-6 ? 4 : 5;
	int minors = step / sub / (hi - lo) * length >= 4;
	t->n = 0;
	for (long i = i0 - 1; i <= i1; i++) {
		double v = i * step;
		char buf[MOB_AXES_LABEL_MAX];
		if (i >= i0) {
			linear_label(v, step, vmax, buf, sizeof buf);
			if (add_tick(t, v, 1, buf))
				return -1;
		}
		for (int j = 1; minors && j < sub; j++) {
			double u = v + j * step / sub;
			if (u > lo - 1e-9 * step && u < hi + 1e-9 * step
			    && add_tick(t, u, 0, NULL))
				return -1;
		}
	}
	return 0;
}

static int axis_linear(double lo, double hi, double length, int horizontal,
	const mob_axes_measure *m, mob_ticks *out)
{
	double step = nice_step((hi - lo) / 12);
	for (int tries = 0; tries < 12; tries++, step = nice_step(step * 1.01)) {
		long count = (long)(floor(hi / step + 1e-9) - ceil(lo / step - 1e-9)) + 1;
		if (count > 12)
			continue;
		if (linear_ticks(lo, hi, step, length, out) == 0
		    && (labels_fit(out, MOB_AXIS_LINEAR, lo, hi, length, horizontal, m)
			|| count <= 2))
			return 0;
	}
	return linear_ticks(lo, hi, nice_step(hi - lo), length, out);
}

/* Whether m x 10^k reads as a plain number (0.01 .. 9000). */
static int plain_decade(int k)
{
	return k >= -2 && k <= 3;
}

/* Label of m x 10^k on a log axis; with plain set, the decades too are
 * written as numbers where the others are (200 beside 100, not 10^2). */
static void log_label(int mant, int k, int plain, char *buf, size_t n)
{
	if (mant == 1 && !(plain && plain_decade(k)))
		snprintf(buf, n, "10^{%d}", k);
	else if (plain_decade(k))
		snprintf(buf, n, "%g", mant * pow(10, k));
	else
		snprintf(buf, n, "%d\\times10^{%d}", mant, k);
}

/* One format on an axis: when one label needs a power of ten, every
 * label is written as one (10^{-3}, 2x10^{-3}, 10^{-2}), never 0.01
 * beside 5x10^{-3}. */
static void one_log_format(mob_ticks *t)
{
	int power = 0;
	for (int i = 0; i < t->n; i++)
		if (t->tick[i].label[0])
			power |= !plain_decade((int)floor(log10(t->tick[i].value)
				+ 1e-9));
	for (int i = 0; power && i < t->n; i++) {
		mob_tick *k = &t->tick[i];
		int e = (int)floor(log10(k->value) + 1e-9);
		int mant = (int)lround(k->value / pow(10, e));
		if (!k->label[0])
			continue;
		if (mant == 1)
			snprintf(k->label, sizeof k->label, "10^{%d}", e);
		else
			snprintf(k->label, sizeof k->label, "%d\\times10^{%d}", mant, e);
	}
}

/* Log ticks labelling every stride-th decade, and the mantissas in
 * labelled (1: only decades; 3: 1, 2, 5; 9: all). */
static int log_ticks(double lo, double hi, double length, int stride,
	int labelled, mob_ticks *t)
{
	int k0 = (int)floor(log10(lo) + 1e-9), k1 = (int)ceil(log10(hi) - 1e-9);
	double decade = length / (log10(hi) - log10(lo));
	int minors = decade >= 30;
	t->n = 0;
	for (int k = k0; k <= k1; k++) {
		for (int mant = 1; mant <= 9; mant++) {
			double v = mant * pow(10, k);
			if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9))
				continue;
			int on = ((k % stride) + stride) % stride == 0;
			int lab = mant == 1 ? on : labelled == 9
				|| (labelled == 3 && (mant == 2 || mant == 5));
			char buf[MOB_AXES_LABEL_MAX] = "";
			if ((mant > 1 && !minors) || (mant == 1 && !on && decade < 3))
				continue;
			if (lab)
				log_label(mant, k, labelled > 1, buf, sizeof buf);
			if (add_tick(t, v, lab || (mant == 1 && (on || decade >= 8)), buf))
				return -1;
		}
	}
	if (labelled > 1)
		one_log_format(t);
	return 0;
}

static int count_labels(const mob_ticks *t)
{
	int n = 0;
	for (int i = 0; i < t->n; i++)
		n += t->tick[i].label[0] != 0;
	return n;
}

/* A log axis of a decade or less: 1..9 or 1, 2, 5 in each decade, the
 * first that fits and labels three ticks; else the 1-2-5 steps of a
 * linear axis placed on the log scale (6..9 holds none of 1, 2, 5).
 * Returns 1 when it found none. */
static int axis_log_short(double lo, double hi, double length, int horizontal,
	const mob_axes_measure *m, mob_ticks *out)
{
	static const int sets[] = {9, 3};
	for (int i = 0; i < 2; i++)
		if (log_ticks(lo, hi, length, 1, sets[i], out) == 0
		    && count_labels(out) >= 3
		    && labels_fit(out, MOB_AXIS_LOG, lo, hi, length, horizontal, m))
			return 0;
	if (axis_linear(lo, hi, length, horizontal, m, out) == 0
	    && count_labels(out) >= 3
	    && labels_fit(out, MOB_AXIS_LOG, lo, hi, length, horizontal, m))
		return 0;
	return 1;
}

static int axis_log(double lo, double hi, double length, int horizontal,
	const mob_axes_measure *m, mob_ticks *out)
{
	double decades = log10(hi) - log10(lo);
	int inside = (int)(floor(log10(hi) + 1e-9) - ceil(log10(lo) - 1e-9)) + 1;
	static const int strides[] = {1, 2, 3, 4, 5, 10, 20, 50, 100};
	if (decades <= 1 + 1e-9
	    && axis_log_short(lo, hi, length, horizontal, m, out) == 0)
		return 0;
	if (inside < 2 && decades < 2) {
		static const int sets[] = {9, 3};
		for (int i = 0; i < 2; i++)
			if (log_ticks(lo, hi, length, 1, sets[i], out) == 0
			    && labels_fit(out, MOB_AXIS_LOG, lo, hi, length, horizontal, m))
				return 0;
	}
	/* fewer than three decades to label: 2 and 5 as well, as long as
	 * they fit, so that the axis reads at three places or more */
	if (inside < 3 && log_ticks(lo, hi, length, 1, 3, out) == 0
	    && labels_fit(out, MOB_AXIS_LOG, lo, hi, length, horizontal, m))
		return 0;
	for (size_t i = 0; i < sizeof strides / sizeof strides[0]; i++)
		if (log_ticks(lo, hi, length, strides[i], 1, out) == 0
		    && labels_fit(out, MOB_AXIS_LOG, lo, hi, length, horizontal, m))
			return 0;
	return log_ticks(lo, hi, length, 1000, 1, out);
}

int mob_axes_ticks(mob_axis_scale scale, double lo, double hi, double length,
	int horizontal, const mob_axes_measure *m, mob_ticks *out,
	mob_render_error *err)
{
	out->n = 0;
	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi)
	    || (scale == MOB_AXIS_LOG && lo <= 0))
		return mob_render_fail(err, "cannot place ticks on %g..%g", lo, hi);
	if (scale == MOB_AXIS_LOG && log10(hi) - log10(lo) > 300)
		return mob_render_fail(err, "log range %g..%g spans more than 300 "
			"decades", lo, hi);
	int st = scale == MOB_AXIS_LOG
		? axis_log(lo, hi, length, horizontal, m, out)
		: axis_linear(lo, hi, length, horizontal, m, out);
	if (st)
		return mob_render_fail(err, "too many ticks on %g..%g", lo, hi);
	return 0;
}

/* The step between the first two major ticks of t; 0 with fewer. */
static double major_step(const mob_ticks *t)
{
	int first = -1;
	for (int i = 0; i < t->n; i++) {
		if (!t->tick[i].major)
			continue;
		if (first >= 0)
			return t->tick[i].value - t->tick[first].value;
		first = i;
	}
	return 0;
}

/* [dlo, dhi] out to multiples of step: an end stays at the data's
 * extreme when that is within slack of a tick (so a curve that ends a
 * hair above 0 does not open a tick step for itself), else goes on to
 * the next tick. */
static void snap_to_step(double dlo, double dhi, double step, double slack,
	double *lo, double *hi)
{
	*lo = step * floor((dlo + slack) / step + 1e-9);
	*hi = step * ceil((dhi - slack) / step - 1e-9);
}

/* An auto-ranged linear axis ends at its own outermost major ticks:
 * the ticks are chosen for the range, the range snapped to their step,
 * and again while that changes the range (the step only shrinks with
 * the range, so a few rounds settle it). */
static int fit_linear(double dlo, double dhi, double length, int horizontal,
	const mob_axes_measure *m, double *lo, double *hi, mob_ticks *out,
	mob_render_error *err)
{
	for (int round = 0; round < 6; round++) {
		double step = major_step(out), a, b;
		/* half a point: less than the half width of a drawn curve */
		double slack = 0.5 / length * (*hi - *lo);
		if (!(step > 0))
			return 0;
		snap_to_step(dlo, dhi, step, slack, &a, &b);
		if (!(a < b) || (fabs(a - *lo) <= 1e-9 * step
			&& fabs(b - *hi) <= 1e-9 * step))
			return 0;
		*lo = a;
		*hi = b;
		if (mob_axes_ticks(MOB_AXIS_LINEAR, a, b, length, horizontal, m, out,
			    err))
			return -1;
	}
	return 0;
}

int mob_axes_fit(const mob_axis *ax, const mob_curve *c, size_t nc,
	int which, double length, int horizontal, const mob_axes_measure *m,
	double *lo, double *hi, mob_ticks *out, mob_render_error *err)
{
	double dlo, dhi;
	if (mob_axes_range(ax, c, nc, which, lo, hi, err)
	    || mob_axes_ticks(ax->scale, *lo, *hi, length, horizontal, m, out, err))
		return -1;
	if (ax->has_range || ax->scale != MOB_AXIS_LINEAR
	    || mob_axes_data_range(c, nc, which, ax->scale, &dlo, &dhi)
	    || !(dlo < dhi))
		return 0;
	return fit_linear(dlo, dhi, length, horizontal, m, lo, hi, out, err);
}

int mob_axes_label_box(const mob_ticks *t, const mob_axes_measure *m,
	double *w, double *h)
{
	*w = *h = 0;
	for (int i = 0; i < t->n; i++) {
		double a, b;
		if (!t->tick[i].label[0])
			continue;
		if (m->extent(m->ctx, t->tick[i].label, m->size, &a, &b))
			return -1;
		*w = fmax(*w, a);
		*h = fmax(*h, b);
	}
	return 0;
}
