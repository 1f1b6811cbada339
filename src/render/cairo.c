/* cairo.c - the Cairo backend: PNG and PDF, text through Pango in
 * DejaVu Sans (its SVG files are the SVG backend's, svg.c), written atomically (a temporary file beside the target,
 * renamed when complete). */
#include <errno.h>
#include <stdint.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cairo.h>
#include <cairo-pdf.h>
#include <png.h>
#include <pango/pangocairo.h>

#include "atomic.h"
#include "backend.h"
#include "cairo_text.h"
#include "markup.h"

#define MOB_CAIRO_FONT "DejaVu Sans"

/* A measured label: the layout measures each tick label once per pass
 * and candidate tick set, the same few labels again and again. */
#define MOB_CAIRO_EXTENTS 64
typedef struct extent_memo {
	char markup[48];
	double size, w, h;
} extent_memo;

typedef struct cairo_ctx {
	cairo_surface_t *surface;
	cairo_t *cr;
	PangoLayout *layout;
	PangoFontDescription *font;
	mob_render_format fmt;
	FILE *fp;
	int write_errno;        /* the first failed write, or 0 */
	char path[PATH_MAX];
	char tmp[PATH_MAX];
	char markup[4096];      /* scratch for converted labels */
	extent_memo extents[MOB_CAIRO_EXTENTS];
	int nextents;           /* entries filled; then replaced in turn */
} cairo_ctx;

/* Cairo's PDF surface does not always pass a write error on to its
 * status, so the stream remembers it (close looks at the FILE too). */
static cairo_status_t write_stream(void *closure, const unsigned char *data,
	unsigned int n)
{
	cairo_ctx *c = closure;
	if (fwrite(data, 1, n, c->fp) == n)
		return CAIRO_STATUS_SUCCESS;
	if (!c->write_errno)
		c->write_errno = errno ? errno : EIO;
	return CAIRO_STATUS_WRITE_ERROR;
}

/* A temporary file in the target's directory, so rename is atomic. */
static int open_temp(cairo_ctx *c, const char *named, mob_render_error *err)
{
	char real[PATH_MAX];
	const char *path = mob_atomic_follow(named, real);
	const char *slash = strrchr(path, '/');
	int dirlen = slash ? (int)(slash - path + 1) : 0;
	if (snprintf(c->path, sizeof c->path, "%s", path) >= (int)sizeof c->path
	    || snprintf(c->tmp, sizeof c->tmp, "%.*s.%s.XXXXXX", dirlen, path,
		    slash ? slash + 1 : path) >= (int)sizeof c->tmp)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"output path '%.200s' is too long", named);
	int fd = mkstemp(c->tmp);
	if (fd < 0) {
		c->tmp[0] = '\0';
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"cannot write '%s': %s", named,
			strerror(errno));
	}
	fchmod(fd, (mode_t)mob_atomic_file_mode());
	c->fp = fdopen(fd, "wb");
	if (!c->fp) {
		close(fd);
		unlink(c->tmp);
		c->tmp[0] = '\0';
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"cannot write '%s': %s", path,
			strerror(errno));
	}
	return 0;
}

/* PDFs carry a creation date; SOURCE_DATE_EPOCH (the reproducible-builds
 * convention) fixes it so that `make figures` gives identical files. */
static void pdf_date(cairo_surface_t *sf)
{
	const char *e = getenv("SOURCE_DATE_EPOCH");
	char *end, buf[32];
	struct tm tm;
	if (!e || !*e)
		return;
	time_t t = (time_t)strtoll(e, &end, 10);
	if (*end || !gmtime_r(&t, &tm))
		return;
	strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
	cairo_pdf_surface_set_metadata(sf, CAIRO_PDF_METADATA_CREATE_DATE, buf);
}

static cairo_surface_t *make_surface(cairo_ctx *c, double w, double h,
	double s)
{
	if (!c->fp)
		return cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
	switch (c->fmt) {
	case MOB_FORMAT_PDF: {
		cairo_surface_t *sf = cairo_pdf_surface_create_for_stream(write_stream,
			c, w, h);
		pdf_date(sf);
		return sf;
	}
	default:
		return cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
			(int)lround(w * s), (int)lround(h * s));
	}
}

/* The font text will really be drawn in.  Fontconfig substitutes a
 * missing family silently (the figure then differs from the reference
 * images: a note says so), and with no font at all Pango would crash in
 * the first drawing call: refuse that here. */
static int check_font(cairo_ctx *c, mob_render_error *err)
{
	PangoContext *pc = pango_layout_get_context(c->layout);
	PangoFont *f;
	PangoFontDescription *d;
	const char *family;

	pango_font_description_set_absolute_size(c->font, 10 * PANGO_SCALE);
	f = pango_context_load_font(pc, c->font);
	if (!f)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"no font to draw text with: fontconfig "
			"finds none (install fonts-dejavu-core)");
	d = pango_font_describe(f);
	family = d ? pango_font_description_get_family(d) : NULL;
	if (err && (!family || g_ascii_strcasecmp(family, MOB_CAIRO_FONT)))
		snprintf(err->note, sizeof err->note, "font '%s' not found, text "
			"is drawn in '%s' (install fonts-dejavu-core)",
			MOB_CAIRO_FONT, family ? family : "an unnamed font");
	if (d)
		pango_font_description_free(d);
	g_object_unref(f);
	return 0;
}

/* Pango text with hinting off so that output does not depend on the
 * machine's font settings. */
static int setup_text(cairo_ctx *c)
{
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
	c->layout = pango_cairo_create_layout(c->cr);
	PangoContext *pc = pango_layout_get_context(c->layout);
	pango_cairo_context_set_font_options(pc, fo);
	pango_cairo_context_set_resolution(pc, 72);
	cairo_font_options_destroy(fo);
	pango_layout_context_changed(c->layout);
	c->font = pango_font_description_from_string(MOB_CAIRO_FONT);
	return c->layout && c->font ? 0 : -1;
}

static void destroy(cairo_ctx *c)
{
	if (c->font) pango_font_description_free(c->font);
	if (c->layout) g_object_unref(c->layout);
	if (c->cr) cairo_destroy(c->cr);
	if (c->surface) cairo_surface_destroy(c->surface);
	if (c->fp) fclose(c->fp);
	if (c->tmp[0]) unlink(c->tmp);
	free(c);
}

static int cr_open(mob_device *dev, const char *path, mob_render_format fmt,
	double w, double h, double s, mob_render_error *err)
{
	cairo_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return mob_render_fail(err, "out of memory opening '%s'", path);
	c->fmt = fmt;
	if (path && open_temp(c, path, err)) {
		free(c);
		return -1;
	}
	c->surface = make_surface(c, w, h, s);
	if (cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS)
		c->cr = cairo_create(c->surface);
	if (!c->cr || cairo_status(c->cr) != CAIRO_STATUS_SUCCESS
	    || setup_text(c)) {
		mob_render_fail(err, "cannot create a %.0f x %.0f pt drawing for "
			"'%s': %s", w, h, path ? path : "measuring",
			cairo_status_to_string(cairo_surface_status(c->surface)));
		destroy(c);
		return -1;
	}
	if (check_font(c, err)) {
		destroy(c);
		return -1;
	}
	if (fmt == MOB_FORMAT_PNG && path) {
		/* the whole raster white: a page that ends inside a pixel
		 * would leave that last row or column see-through */
		cairo_set_source_rgb(c->cr, 1, 1, 1);
		cairo_paint(c->cr);
		cairo_scale(c->cr, s, s);
	}
	pango_cairo_update_layout(c->cr, c->layout);
	dev->ctx = c;
	return 0;
}

/* Closes the temporary and renames it over the target: 0, or errno
 * (the first failed write's, which a later fclose may not report). */
static int finish_file(cairo_ctx *c)
{
	FILE *fp = c->fp;
	int bad = ferror(fp);
	c->fp = NULL;
	if (fclose(fp) != 0 || bad || c->write_errno)
		return c->write_errno ? c->write_errno : errno ? errno : EIO;
	if (rename(c->tmp, c->path) != 0)
		return errno;
	c->tmp[0] = '\0';
	return 0;
}

/* ---- PNG ---- */

static void png_write_data(png_structp png, png_bytep data, size_t n)
{
	if (write_stream(png_get_io_ptr(png), data, (unsigned int)n)
	    != CAIRO_STATUS_SUCCESS)
		png_error(png, "write failed");
}

static void png_flush_data(png_structp png)
{
	(void)png;
}

/* Whether every pixel of the ARGB32 raster is opaque (the page is
 * filled white first, so it is, and the PNG needs no alpha). */
static int opaque(const unsigned char *data, int w, int h, int stride)
{
	for (int y = 0; y < h; y++) {
		const uint32_t *p = (const uint32_t *)(data + (size_t)y * stride);
		for (int x = 0; x < w; x++)
			if ((p[x] >> 24) != 255)
				return 0;
	}
	return 1;
}

/* Row y of Cairo's premultiplied native-endian ARGB32 as RGB or RGBA.
 * An opaque row (every figure's: the page is white) is a plain copy of
 * the colour bytes, which is most of the pixels' cost otherwise. */
static void png_row(const unsigned char *data, int stride, int w, int y,
	int alpha, unsigned char *out)
{
	const uint32_t *p = (const uint32_t *)(data + (size_t)y * stride);
	if (!alpha) {
		for (int x = 0; x < w; x++) {
			*out++ = (unsigned char)(p[x] >> 16);
			*out++ = (unsigned char)(p[x] >> 8);
			*out++ = (unsigned char)p[x];
		}
		return;
	}
	for (int x = 0; x < w; x++) {
		unsigned a = p[x] >> 24, v[3] = {p[x] >> 16 & 255, p[x] >> 8 & 255,
			p[x] & 255};
		for (int k = 0; k < 3; k++)
			*out++ = (unsigned char)(a == 255 || a == 0 ? v[k]
				: (v[k] * 255 + a / 2) / a);
		if (alpha)
			*out++ = (unsigned char)a;
	}
}

/* The raster as a PNG.  Cairo's own writer leaves libpng at its
 * defaults (zlib level 6, every filter tried on every row, RGBA): a
 * third of the time of a four-curve figure.  A plot is flat colour and
 * thin lines, which zlib packs well unfiltered: no filter, level 1, RGB
 * when opaque writes a file as small in a fifth of the time (measured:
 * 45.0 -> 44.5 kB, see the commit). */
static int write_png(cairo_ctx *c)
{
	cairo_surface_flush(c->surface);
	const unsigned char *data = cairo_image_surface_get_data(c->surface);
	int w = cairo_image_surface_get_width(c->surface);
	int h = cairo_image_surface_get_height(c->surface);
	int stride = cairo_image_surface_get_stride(c->surface);
	int alpha = !opaque(data, w, h, stride);
	unsigned char *row = malloc((size_t)w * 4);
	png_structp png = row ? png_create_write_struct(PNG_LIBPNG_VER_STRING,
		NULL, NULL, NULL) : NULL;
	png_infop info = png ? png_create_info_struct(png) : NULL;
	if (!info || setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		free(row);
		return -1;
	}
	png_set_write_fn(png, c, png_write_data, png_flush_data);
	png_set_compression_level(png, 1);
	png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
	png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8,
		alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
		PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
	png_write_info(png, info);
	for (int y = 0; y < h; y++) {
		png_row(data, stride, w, y, alpha, row);
		png_write_row(png, row);
	}
	png_write_end(png, info);
	png_destroy_write_struct(&png, &info);
	free(row);
	return 0;
}

/* Finish the file and rename it over the target; discard when !commit. */
static int cr_close(mob_device *dev, int commit, mob_render_error *err)
{
	cairo_ctx *c = dev->ctx;
	int status = 0;
	dev->ctx = NULL;
	if (commit && c->fp) {
		cairo_status_t st = cairo_status(c->cr);
		if (st == CAIRO_STATUS_SUCCESS && c->fmt == MOB_FORMAT_PNG
		    && write_png(c))
			st = CAIRO_STATUS_WRITE_ERROR;
		cairo_surface_finish(c->surface);
		if (st == CAIRO_STATUS_SUCCESS)
			st = cairo_surface_status(c->surface);
		int e = finish_file(c);
		if (e || st != CAIRO_STATUS_SUCCESS)
			status = mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
				"cannot write '%s': %s", c->path,
				e ? strerror(e) : cairo_status_to_string(st));
	}
	destroy(c);
	return status;
}

static void set_rgb(cairo_t *cr, unsigned rgb)
{
	cairo_set_source_rgb(cr, (rgb >> 16 & 255) / 255.0,
		(rgb >> 8 & 255) / 255.0, (rgb & 255) / 255.0);
}

static void set_line(cairo_t *cr, const mob_stroke *k)
{
	set_rgb(cr, k->rgb);
	cairo_set_line_width(cr, k->width);
	cairo_set_dash(cr, k->dash, k->ndash, 0);
	cairo_set_line_cap(cr, k->round_caps ? CAIRO_LINE_CAP_ROUND
		: CAIRO_LINE_CAP_BUTT);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

static int cr_polyline(mob_device *dev, const double *x, const double *y,
	size_t n, const mob_style *st)
{
	cairo_t *cr = ((cairo_ctx *)dev->ctx)->cr;
	if (n < 2)
		return 0;
	mob_stroke k = mob_figure_stroke(st);
	set_line(cr, &k);
	cairo_move_to(cr, x[0], y[0]);
	for (size_t i = 1; i < n; i++)
		cairo_line_to(cr, x[i], y[i]);
	cairo_stroke(cr);
	return cairo_status(cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

static void marker_path(cairo_t *cr, mob_marker m, double x, double y,
	double r)
{
	switch (m) {
	case MOB_MARKER_SQUARE:
		cairo_rectangle(cr, x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
		break;
	case MOB_MARKER_TRIANGLE:
		cairo_move_to(cr, x, y - r * 1.1);
		cairo_line_to(cr, x + r, y + r * 0.7);
		cairo_line_to(cr, x - r, y + r * 0.7);
		cairo_close_path(cr);
		break;
	case MOB_MARKER_CROSS:
		cairo_move_to(cr, x - r, y - r);
		cairo_line_to(cr, x + r, y + r);
		cairo_move_to(cr, x - r, y + r);
		cairo_line_to(cr, x + r, y - r);
		break;
	default:
		cairo_new_sub_path(cr);
		cairo_arc(cr, x, y, r, 0, 2 * M_PI);
	}
}

static int cr_markers(mob_device *dev, const double *x, const double *y,
	size_t n, const mob_style *st)
{
	cairo_t *cr = ((cairo_ctx *)dev->ctx)->cr;
	double r = (st->marker_size > 0 ? st->marker_size : 5) / 2;
	mob_stroke k = mob_figure_marker_stroke(st);
	set_line(cr, &k);
	for (size_t i = 0; i < n; i++)
		marker_path(cr, st->marker, x[i], y[i], r);
	cairo_stroke(cr);
	return cairo_status(cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

/* Load markup into the layout at a size; 0 on success. */
static int set_text(cairo_ctx *c, const char *markup, double size, int bold)
{
	if (mob_markup_to_pango(markup, c->markup, sizeof c->markup, NULL))
		return -1;
	pango_font_description_set_absolute_size(c->font, size * PANGO_SCALE);
	pango_font_description_set_weight(c->font, bold ? PANGO_WEIGHT_BOLD
		: PANGO_WEIGHT_NORMAL);
	pango_layout_set_font_description(c->layout, c->font);
	pango_layout_set_markup(c->layout, c->markup, -1);
	return 0;
}

/* The memo of markup at size, or NULL. */
static const extent_memo *extent_recall(const cairo_ctx *c,
	const char *markup, double size)
{
	int n = c->nextents < MOB_CAIRO_EXTENTS ? c->nextents : MOB_CAIRO_EXTENTS;
	for (int i = 0; i < n; i++)
		if (c->extents[i].size == size && !strcmp(c->extents[i].markup, markup))
			return &c->extents[i];
	return NULL;
}

static void extent_remember(cairo_ctx *c, const char *markup, double size,
	double w, double h)
{
	if (strlen(markup) >= sizeof c->extents[0].markup)
		return;
	extent_memo *e = &c->extents[c->nextents++ % MOB_CAIRO_EXTENTS];
	snprintf(e->markup, sizeof e->markup, "%s", markup);
	e->size = size;
	e->w = w;
	e->h = h;
}

static int cr_text_extent(mob_device *dev, const char *markup, double size,
	double *w, double *h)
{
	cairo_ctx *c = dev->ctx;
	PangoRectangle logical;
	const extent_memo *e = extent_recall(c, markup ? markup : "", size);
	if (e) {
		*w = e->w;
		*h = e->h;
		return 0;
	}
	if (set_text(c, markup, size, 0))
		return -1;
	pango_layout_get_extents(c->layout, NULL, &logical);
	*w = (double)logical.width / PANGO_SCALE;
	*h = (double)logical.height / PANGO_SCALE;
	extent_remember(c, markup ? markup : "", size, *w, *h);
	return 0;
}

/* How far Pango moves the baseline of a script of a label at size:
 * the second run's baseline against the first's in "x^x" or "x_x". */
static double script_shift(cairo_ctx *c, double size, int sup)
{
	PangoLayoutIter *it;
	double shift = 0;
	if (set_text(c, sup ? "x^x" : "x_x", size, 0))
		return 0;
	it = pango_layout_get_iter(c->layout);
	int b0 = pango_layout_iter_get_run_baseline(it);
	if (pango_layout_iter_next_run(it) && pango_layout_iter_get_run(it))
		shift = (double)(b0 - pango_layout_iter_get_run_baseline(it))
			/ PANGO_SCALE;
	pango_layout_iter_free(it);
	return fabs(shift);
}

int mob_cairo_text_metrics(mob_device *dev, const char *markup, double size,
	int bold, mob_text_metrics *m)
{
	cairo_ctx *c = dev->ctx;
	PangoRectangle logical;
	m->sup = script_shift(c, size, 1);
	m->sub = script_shift(c, size, 0);
	if (set_text(c, markup, size, bold))
		return -1;
	pango_layout_get_extents(c->layout, NULL, &logical);
	m->w = (double)logical.width / PANGO_SCALE;
	m->h = (double)logical.height / PANGO_SCALE;
	m->baseline = (double)(pango_layout_get_baseline(c->layout) - logical.y)
		/ PANGO_SCALE;
	return 0;
}

static int cr_text(mob_device *dev, double x, double y, const char *markup,
	const mob_text_style *ts)
{
	cairo_ctx *c = dev->ctx;
	PangoRectangle logical;
	if (set_text(c, markup, ts->size, ts->bold))
		return -1;
	pango_layout_get_extents(c->layout, NULL, &logical);
	double w = (double)logical.width / PANGO_SCALE;
	double h = (double)logical.height / PANGO_SCALE;
	cairo_save(c->cr);
	cairo_translate(c->cr, x, y);
	cairo_rotate(c->cr, -ts->angle * M_PI / 180);
	cairo_move_to(c->cr, -ts->halign * w - (double)logical.x / PANGO_SCALE,
		-ts->valign * h - (double)logical.y / PANGO_SCALE);
	set_rgb(c->cr, mob_figure_colour(ts->colour));
	pango_cairo_update_layout(c->cr, c->layout);
	pango_cairo_show_layout(c->cr, c->layout);
	cairo_restore(c->cr);
	return cairo_status(c->cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

static int cr_clip(mob_device *dev, double x, double y, double w, double h)
{
	cairo_t *cr = ((cairo_ctx *)dev->ctx)->cr;
	cairo_reset_clip(cr);
	if (w > 0 && h > 0) {
		cairo_rectangle(cr, x, y, w, h);
		cairo_clip(cr);
	}
	return 0;
}

static int cr_fill_rect(mob_device *dev, double x, double y, double w,
	double h, unsigned rgb)
{
	cairo_t *cr = ((cairo_ctx *)dev->ctx)->cr;
	cairo_set_source_rgb(cr, (rgb >> 16 & 255) / 255.0,
		(rgb >> 8 & 255) / 255.0, (rgb & 255) / 255.0);
	cairo_rectangle(cr, x, y, w, h);
	cairo_fill(cr);
	return cairo_status(cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

const mob_backend mob_backend_cairo = {
	.name = "cairo",
	.caps = MOB_CAP_PNG | MOB_CAP_PDF | MOB_CAP_ROTATE
		| MOB_CAP_MEASURE,
	.open = cr_open,
	.close = cr_close,
	.polyline = cr_polyline,
	.text = cr_text,
	.text_extent = cr_text_extent,
	.markers = cr_markers,
	.clip = cr_clip,
	.fill_rect = cr_fill_rect,
};
