/* svg.c - the SVG backend: a figure as SVG elements that keep text as
 * text (<text> in DejaVu Sans, scripts as <tspan>), so that an editor
 * such as Inkscape changes a label as words, not glyph outlines.
 *
 * The user unit is the point: width and height carry the page in pt and
 * the viewBox counts points, so every coordinate, line width and
 * font-size below is in points.  Text is measured and placed with the
 * Cairo backend's Pango metrics (cairo_text.h), so the layout is that of the
 * PNG and PDF.  Written atomically (atomic.h).
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "backend.h"
#include "cairo_text.h"
#include "markup.h"

#define MOB_SVG_FONT "DejaVu Sans"

typedef struct svg_ctx {
	FILE *fp;
	char *tmp;              /* the temporary (atomic.h), NULL measuring */
	char path[1024];
	int write_errno;        /* the first failed write, or 0 */
	int clips;              /* clip paths defined so far */
	int clipped;            /* a clipped group is open */
	mob_device measure;     /* Cairo, measuring only */
	char text[8192];        /* scratch for converted labels */
} svg_ctx;

static void out(svg_ctx *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void out(svg_ctx *c, const char *fmt, ...)
{
	va_list ap;
	if (!c->fp)
		return;
	va_start(ap, fmt);
	if (vfprintf(c->fp, fmt, ap) < 0 && !c->write_errno)
		c->write_errno = errno ? errno : EIO;
	va_end(ap);
}

static void destroy(svg_ctx *c)
{
	if (c->fp)
		mob_atomic_abort(c->fp, c->tmp);
	free(c->tmp);
	if (c->measure.ctx)
		mob_backend_cairo.close(&c->measure, 0, NULL);
	free(c);
}

static int svg_open(mob_device *dev, const char *path, mob_render_format fmt,
	double w, double h, double s, mob_render_error *err)
{
	svg_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return mob_render_fail(err, "out of memory opening '%s'", path);
	c->measure.be = &mob_backend_cairo;
	if (mob_backend_cairo.open(&c->measure, NULL, fmt, w, h, s, err)) {
		free(c);
		return -1;
	}
	if (path) {
		snprintf(c->path, sizeof c->path, "%s", path);
		c->fp = mob_atomic_open(path, &c->tmp);
		if (!c->fp) {
			int e = errno;
			destroy(c);
			return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
				"cannot write '%s': %s", path, strerror(e));
		}
	}
	dev->ctx = c;
	out(c, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
		"<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
		"width=\"%.4gpt\" height=\"%.4gpt\" viewBox=\"0 0 %.4g %.4g\">\n",
		w, h, w, h);
	return 0;
}

static void end_clip(svg_ctx *c)
{
	if (c->clipped)
		out(c, "</g>\n");
	c->clipped = 0;
}

static int svg_close(mob_device *dev, int commit, mob_render_error *err)
{
	svg_ctx *c = dev->ctx;
	int status = 0;
	dev->ctx = NULL;
	if (commit && c->fp) {
		end_clip(c);
		out(c, "</svg>\n");
		int e = c->write_errno;
		FILE *fp = c->fp;
		c->fp = NULL;
		if (e) {
			mob_atomic_abort(fp, c->tmp);
		} else {
			e = mob_atomic_commit(fp, c->tmp);
		}
		if (e)
			status = mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
				"cannot write '%s': %s", c->path, strerror(e));
	}
	destroy(c);
	return status;
}

/* The stroke attributes: colour, width, dashes, caps. */
static void stroke_attrs(svg_ctx *c, const mob_stroke *k)
{
	out(c, " fill=\"none\" stroke=\"#%06x\" stroke-width=\"%.3g\" "
		"stroke-linejoin=\"round\"", k->rgb, k->width);
	if (k->ndash) {
		out(c, " stroke-dasharray=\"");
		for (int i = 0; i < k->ndash; i++)
			out(c, "%s%.3g", i ? " " : "", k->dash[i]);
		out(c, "\"");
	}
	if (k->round_caps)
		out(c, " stroke-linecap=\"round\"");
}

static int svg_polyline(mob_device *dev, const double *x, const double *y,
	size_t n, const mob_style *st)
{
	svg_ctx *c = dev->ctx;
	if (n < 2)
		return 0;
	out(c, "<polyline points=\"");
	for (size_t i = 0; i < n; i++)
		out(c, "%s%.2f,%.2f", i ? " " : "", x[i], y[i]);
	out(c, "\"");
	mob_stroke k = mob_figure_stroke(st);
	stroke_attrs(c, &k);
	out(c, "/>\n");
	return 0;
}

static int svg_line(mob_device *dev, double x0, double y0, double x1,
	double y1, const mob_style *st)
{
	svg_ctx *c = dev->ctx;
	out(c, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"", x0, y0,
		x1, y1);
	mob_stroke k = mob_figure_stroke(st);
	stroke_attrs(c, &k);
	out(c, "/>\n");
	return 0;
}

/* One marker of radius r at (x, y), the shapes of the Cairo backend. */
static void marker(svg_ctx *c, mob_marker m, double x, double y, double r)
{
	switch (m) {
	case MOB_MARKER_SQUARE:
		out(c, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/>",
			x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
		break;
	case MOB_MARKER_TRIANGLE:
		out(c, "<path d=\"M%.2f %.2fL%.2f %.2fL%.2f %.2fZ\"/>", x,
			y - 1.1 * r, x + r, y + 0.7 * r, x - r, y + 0.7 * r);
		break;
	case MOB_MARKER_CROSS:
		out(c, "<path d=\"M%.2f %.2fL%.2f %.2fM%.2f %.2fL%.2f %.2f\"/>",
			x - r, y - r, x + r, y + r, x - r, y + r, x + r, y - r);
		break;
	default:
		out(c, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"/>", x, y, r);
	}
}

/* Markers as outlines 1 pt wide in one group of the curve's colour. */
static int svg_markers(mob_device *dev, const double *x, const double *y,
	size_t n, const mob_style *st)
{
	svg_ctx *c = dev->ctx;
	double r = (st->marker_size > 0 ? st->marker_size : 5) / 2;
	mob_stroke k = mob_figure_marker_stroke(st);
	out(c, "<g");
	stroke_attrs(c, &k);
	out(c, ">");
	for (size_t i = 0; i < n; i++)
		marker(c, st->marker, x[i], y[i], r);
	out(c, "</g>\n");
	return 0;
}

/* A clip to the rectangle opens a group that the next clip call (or
 * the end) closes: the curves of one plot area are drawn inside it. */
static int svg_clip(mob_device *dev, double x, double y, double w, double h)
{
	svg_ctx *c = dev->ctx;
	end_clip(c);
	if (w <= 0 || h <= 0)
		return 0;
	c->clips++;
	out(c, "<clipPath id=\"clip%d\"><rect x=\"%.2f\" y=\"%.2f\" "
		"width=\"%.2f\" height=\"%.2f\"/></clipPath>\n"
		"<g clip-path=\"url(#clip%d)\">\n", c->clips, x, y, w, h, c->clips);
	c->clipped = 1;
	return 0;
}

static int svg_fill_rect(mob_device *dev, double x, double y, double w,
	double h, unsigned rgb)
{
	svg_ctx *c = dev->ctx;
	out(c, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
		"fill=\"#%06x\"/>\n", x, y, w, h, rgb & 0xffffff);
	return 0;
}

static int svg_text_extent(mob_device *dev, const char *markup, double size,
	double *w, double *h)
{
	svg_ctx *c = dev->ctx;
	return c->measure.be->text_extent(&c->measure, markup, size, w, h);
}

/* The anchor nearest halign: text-anchor keeps a label centred or
 * right-aligned where it was put when an editor changes its words. */
static const char *anchor_of(double halign, double *frac)
{
	*frac = halign < 0.25 ? 0 : halign < 0.75 ? 0.5 : 1;
	return *frac == 0 ? "start" : *frac == 0.5 ? "middle" : "end";
}

/* A label where the Cairo backend draws it: its logical box aligned at
 * (x, y), rotated about that point, the text on the box's baseline. */
static int svg_text(mob_device *dev, double x, double y, const char *markup,
	const mob_text_style *ts)
{
	svg_ctx *c = dev->ctx;
	mob_text_metrics m;
	double frac;
	if (mob_cairo_text_metrics(&c->measure, markup, ts->size, ts->bold, &m)
	    || mob_markup_to_svg(markup, m.sup, m.sub, c->text, sizeof c->text,
		    NULL))
		return -1;
	const char *anchor = anchor_of(ts->halign, &frac);
	double dx = (frac - ts->halign) * m.w, dy = m.baseline - ts->valign * m.h;
	out(c, "<text font-family=\"%s\" font-size=\"%.3g\" text-anchor=\"%s\"",
		MOB_SVG_FONT, ts->size, anchor);
	if (ts->bold)
		out(c, " font-weight=\"bold\"");
	if (ts->colour != MOB_COLOUR_BLACK)
		out(c, " fill=\"#%06x\"", mob_figure_colour(ts->colour));
	if (ts->angle != 0)
		out(c, " transform=\"translate(%.2f %.2f) rotate(%.6g)\" x=\"%.2f\" "
			"y=\"%.2f\">", x, y, -ts->angle, dx, dy);
	else
		out(c, " x=\"%.2f\" y=\"%.2f\">", x + dx, y + dy);
	out(c, "%s</text>\n", c->text);
	return 0;
}

const mob_backend mob_backend_svg = {
	.name = "svg",
	.caps = MOB_CAP_SVG | MOB_CAP_ROTATE | MOB_CAP_MEASURE,
	.open = svg_open,
	.close = svg_close,
	.polyline = svg_polyline,
	.text = svg_text,
	.text_extent = svg_text_extent,
	.markers = svg_markers,
	.clip = svg_clip,
	.line = svg_line,
	.fill_rect = svg_fill_rect,
};
