/* test_render.c - the render layer: rendered PNGs decoded and checked
 * pixel by pixel (size, frame, ticks, curves through the pixels their data
 * predict, legend text, superscripts), SVG and PDF structure, the gnuplot
 * script and its run, inert hostile titles and file names, atomic output,
 * the markup converters on a table, and the speed goal.
 *
 * Pixel positions come from mob_render_layout, the same transform the
 * renderer uses; each test states its tolerance in pixels.
 */
#include <check.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cairo.h>

#include "axes.h"
#include "layout.h"
#include "markup.h"
#include "render.h"
#include "check_run.h"

/* ---- helpers --------------------------------------------------------- */

static char tmpdir[256];

static void make_tmpdir(void)
{
	snprintf(tmpdir, sizeof tmpdir, "/tmp/test_render.XXXXXX");
	ck_assert_ptr_nonnull(mkdtemp(tmpdir));
}

/* Remove the test directory and what is in it (one level). */
static void remove_tmpdir(void)
{
	DIR *d = opendir(tmpdir);
	struct dirent *e;
	char p[600];
	while (d && (e = readdir(d)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
			snprintf(p, sizeof p, "%s/%s", tmpdir, e->d_name);
			unlink(p);
		}
	if (d)
		closedir(d);
	rmdir(tmpdir);
}

static const char *tmp_path(const char *name)
{
	static char p[4][1200];
	static int k;
	k = (k + 1) % 4;
	snprintf(p[k], sizeof p[k], "%s/%s", tmpdir, name);
	return p[k];
}

static int count_files(void)
{
	DIR *d = opendir(tmpdir);
	struct dirent *e;
	int n = 0;
	while (d && (e = readdir(d)))
		n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
	if (d)
		closedir(d);
	return n;
}

static int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

static char *read_all(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	ck_assert_msg(f != NULL, "cannot open %s", path);
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *buf = malloc((size_t)n + 1);
	ck_assert_uint_eq(fread(buf, 1, (size_t)n, f), (size_t)n);
	buf[n] = '\0';
	fclose(f);
	if (len)
		*len = (size_t)n;
	return buf;
}

typedef struct image {
	cairo_surface_t *s;
	int w, h, stride;
	const unsigned char *data;
} image;

static image load_png(const char *path)
{
	image im;
	im.s = cairo_image_surface_create_from_png(path);
	ck_assert_msg(cairo_surface_status(im.s) == CAIRO_STATUS_SUCCESS,
		"cannot decode %s", path);
	cairo_surface_flush(im.s);
	im.w = cairo_image_surface_get_width(im.s);
	im.h = cairo_image_surface_get_height(im.s);
	im.stride = cairo_image_surface_get_stride(im.s);
	im.data = cairo_image_surface_get_data(im.s);
	return im;
}

/* 0xRRGGBB of a pixel (the figures are opaque). */
static unsigned pixel(const image *im, int x, int y)
{
	if (x < 0 || y < 0 || x >= im->w || y >= im->h)
		return 0xffffff;
	uint32_t v = *(const uint32_t *)(im->data + (size_t)y * im->stride + 4 * (size_t)x);
	return v & 0xffffff;
}

static int luma(unsigned rgb)
{
	return ((rgb >> 16 & 255) * 3 + (rgb >> 8 & 255) * 6 + (rgb & 255)) / 10;
}

static int near_colour(unsigned a, unsigned b, int tol)
{
	for (int sh = 0; sh <= 16; sh += 8)
		if (abs((int)(a >> sh & 255) - (int)(b >> sh & 255)) > tol)
			return 0;
	return 1;
}

/* A pixel within r pixels of (x, y) satisfying pred. */
static int found_near(const image *im, double x, double y, int r,
	int (*pred)(unsigned, unsigned), unsigned arg)
{
	int cx = (int)floor(x), cy = (int)floor(y);
	for (int dy = -r; dy <= r; dy++)
		for (int dx = -r; dx <= r; dx++)
			if (pred(pixel(im, cx + dx, cy + dy), arg))
				return 1;
	return 0;
}

static int is_dark(unsigned rgb, unsigned limit)
{
	return luma(rgb) < (int)limit;
}

static int is_colour(unsigned rgb, unsigned want)
{
	return near_colour(rgb, want, 70);
}

/* Ink bounding box of non-white pixels in a rectangle. */
static int ink_box(const image *im, int x0, int y0, int x1, int y1, int box[4])
{
	int n = 0;
	box[0] = box[1] = 1 << 30;
	box[2] = box[3] = -1;
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++)
			if (luma(pixel(im, x, y)) < 200) {
				n++;
				if (x < box[0]) box[0] = x;
				if (y < box[1]) box[1] = y;
				if (x > box[2]) box[2] = x;
				if (y > box[3]) box[3] = y;
			}
	return n;
}

#define NPT 101
static double lx[NPT], ly[NPT];

/* A one-panel figure of the line y = x over 0..10 (linear, fixed ranges). */
static mob_figure line_figure(mob_panel *p, mob_curve *c)
{
	for (int i = 0; i < NPT; i++)
		lx[i] = ly[i] = 10.0 * i / (NPT - 1);
	*c = (mob_curve){lx, ly, NPT, "reference curve",
		{.colour = MOB_COLOUR_VERMILION, .width = 2}, NULL, NULL};
	*p = (mob_panel){.x = {.has_range = 1, .min = 0, .max = 10, .label = "x"},
		.y = {.has_range = 1, .min = 0, .max = 10, .label = "y"},
		.curves = c, .ncurves = 1, .legend = MOB_LEGEND_BOTTOM_RIGHT};
	return (mob_figure){.width = 640, .height = 480, .rows = 1, .cols = 1,
		.panels = p};
}

static int have_gnuplot(void)
{
	char buf[1024];
	const char *path = getenv("PATH");
	while (path && *path) {
		const char *end = strchr(path, ':');
		size_t len = end ? (size_t)(end - path) : strlen(path);
		snprintf(buf, sizeof buf, "%.*s/gnuplot", (int)len, path);
		if (access(buf, X_OK) == 0)
			return 1;
		path = end ? end + 1 : NULL;
	}
	return 0;
}

/* ---- markup ------------------------------------------------------------ */

/* Pango scripts: a relative size and a baseline shift (see markup.c). */
#define PSUP "<span size=\"70%\" baseline_shift=\"superscript\">"
#define PSUB "<span size=\"70%\" baseline_shift=\"subscript\">"
#define PEND "</span>"

typedef struct markup_case {
	const char *in, *pango, *gnuplot;
} markup_case;

static const markup_case markup_cases[] = {
	{"t (s)", "t (s)", "t (s)"},
	{"\\Delta\\mu_\\parallel/\\mu_0", "\xce\x94\xce\xbc" PSUB "\xe2\x88\xa5" PEND "/"
		"\xce\xbc" PSUB "0" PEND, "\xce\x94\xce\xbc_{\xe2\x88\xa5}/\xce\xbc_{0}"},
	{"\\langle x^2\\rangle", "\xe2\x9f\xa8x" PSUP "2" PEND "\xe2\x9f\xa9",
		"\xe2\x9f\xa8x^{2}\xe2\x9f\xa9"},
	{"10^{-6}", "10" PSUP "\xe2\x88\x92" "6" PEND, "10^{\xe2\x88\x92" "6}"},
	{"a-b -1", "a-b \xe2\x88\x92" "1", "a-b \xe2\x88\x92" "1"},
	{"a & b < c > d", "a &amp; b &lt; c &gt; d", "a \\& b < c > d"},
	{"it's \"q\"", "it&apos;s &quot;q&quot;", "it's \"q\""},
	{"x_{\\perp,s}", "x" PSUB "\xe2\x8a\xa5,s" PEND, "x_{\xe2\x8a\xa5,s}"},
	{"50% @home ~x", "50% @home ~x", "50% \\@home \\~x"},
	{"\\{a\\} \\_ \\^ \\\\", "{a} _ ^ \\", "\\{a\\} \\_ \\^ \\\\"},
	{"{ab}c", "abc", "abc"},
	{"\\omega\\tau \\sigma\\eta\\kappa\\phi\\beta\\alpha",
		"\xcf\x89\xcf\x84\xcf\x83\xce\xb7\xce\xba\xcf\x86\xce\xb2\xce\xb1",
		"\xcf\x89\xcf\x84\xcf\x83\xce\xb7\xce\xba\xcf\x86\xce\xb2\xce\xb1"},
	{"e^{i\\omega t}", "e" PSUP "i\xcf\x89t" PEND, "e^{i\xcf\x89t}"},
	{"", "", ""},
};

START_TEST(test_markup_table)
{
	char out[512];
	mob_render_error err;
	for (size_t i = 0; i < sizeof markup_cases / sizeof markup_cases[0]; i++) {
		const markup_case *c = &markup_cases[i];
		ck_assert_int_eq(mob_markup_to_pango(c->in, out, sizeof out, &err), 0);
		ck_assert_msg(strcmp(out, c->pango) == 0, "pango(%s) = '%s', want '%s'",
			c->in, out, c->pango);
		ck_assert_int_eq(mob_markup_to_gnuplot(c->in, out, sizeof out, &err), 0);
		ck_assert_msg(strcmp(out, c->gnuplot) == 0,
			"gnuplot(%s) = '%s', want '%s'", c->in, out, c->gnuplot);
	}
}
END_TEST

START_TEST(test_markup_latex_and_quote)
{
	char out[512];
	mob_render_error err;
	ck_assert_int_eq(mob_markup_to_latex("\\Delta\\mu_\\parallel/\\mu_0 (50%)",
		out, sizeof out, &err), 0);
	ck_assert_str_eq(out, "$\\Delta{}\\mu{}_{\\parallel{}}$/$\\mu{}_{0}$ (50\\%)");
	ck_assert_int_eq(mob_markup_to_latex("a<b>c", out, sizeof out, &err), 0);
	ck_assert_str_eq(out, "a\\textless{}b\\textgreater{}c");
	ck_assert_int_eq(mob_markup_gnuplot_quote("a`b$c\"d'e\\f\ng;h#i@j",
		out, sizeof out, &err), 0);
	ck_assert_str_eq(out,
		"\"a\\140b\\044c\\042d\\047e\\\\f\\ng\\073h\\043i\\100j\"");
}
END_TEST

START_TEST(test_markup_errors)
{
	static const char *const bad[] = {"\\foo", "x_", "x^}", "{a", "a}", "\\"};
	char out[64];
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		mob_render_error err = {0};
		ck_assert_int_eq(mob_markup_to_pango(bad[i], out, sizeof out, &err), -1);
		ck_assert_msg(strstr(err.msg, "label") != NULL, "message for '%s': %s",
			bad[i], err.msg);
	}
	mob_render_error err = {0};
	ck_assert_int_eq(mob_markup_to_pango("&&&&&&&&&&&&&&&&&&&&", out, 32, &err),
		-1);
	ck_assert_ptr_nonnull(strstr(err.msg, "too long"));
}
END_TEST

/* ---- ticks ------------------------------------------------------------- */

static int estimate(void *ctx, const char *s, double size, double *w, double *h)
{
	(void)ctx;
	*w = 0.6 * size * mob_markup_width_em(s);
	*h = size;
	return 0;
}

START_TEST(test_ticks_log)
{
	mob_axes_measure m = {estimate, NULL, 10};
	mob_ticks t;
	mob_render_error err;
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 1e-6, 1, 400, 1, &m, &t, &err), 0);
	int majors = 0, minors = 0;
	for (int i = 0; i < t.n; i++) {
		majors += t.tick[i].label[0] != 0;
		minors += !t.tick[i].major;
	}
	ck_assert_int_eq(majors, 7);
	ck_assert_int_eq(minors, 6 * 8);        /* 2..9 in each decade */
	ck_assert_str_eq(t.tick[0].label, "10^{-6}");
	ck_assert_str_eq(t.tick[t.n - 1].label, "10^{0}");

	/* 40 decades on 200 pt: labels thinned so that none overlap. */
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 1e-20, 1e20, 200, 1, &m, &t,
		&err), 0);
	double last = -1e9, lastw = 0;
	int labels = 0;
	for (int i = 0; i < t.n; i++) {
		if (!t.tick[i].label[0])
			continue;
		double pos = mob_axes_frac(MOB_AXIS_LOG, 1e-20, 1e20, t.tick[i].value) * 200;
		double w = 0.6 * 10 * mob_markup_width_em(t.tick[i].label);
		ck_assert_msg(pos - last >= (w + lastw) / 2, "labels overlap at %s",
			t.tick[i].label);
		last = pos;
		lastw = w;
		labels++;
	}
	ck_assert_int_ge(labels, 3);
	ck_assert_int_le(labels, 9);
}
END_TEST

/* Labels of a tick set, counted; *has is set when one labels the value
 * want (to 1e-9 relative; want 0 looks for none). */
static int count_labels(const mob_ticks *t, double want, int *has)
{
	int n = 0;
	for (int i = 0; i < t->n; i++) {
		n += t->tick[i].label[0] != 0;
		if (want != 0 && t->tick[i].label[0]
		    && fabs(t->tick[i].value - want) <= 1e-9 * want)
			*has = 1;
	}
	return n;
}

/* A log axis of one decade or less still reads: at least three labelled
 * ticks (1, 2, 5 in a decade; other round values when even those do not
 * fall in the range), as gnuplot and matplotlib label such an axis. */
START_TEST(test_ticks_log_short)
{
	mob_axes_measure m = {estimate, NULL, 10};
	mob_ticks t;
	mob_render_error err;
	int has2 = 0, has5 = 0, dummy = 0;
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 1e-3, 1e-2, 300, 1, &m, &t,
		&err), 0);
	ck_assert_int_ge(count_labels(&t, 0.002, &has2), 3);
	count_labels(&t, 0.005, &has5);
	ck_assert_msg(has2 && has5, "no 2 and 5 between the decades");
	/* Decades written as the numbers beside them: 100, 200, 500, 1000. */
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 100, 1000, 300, 1, &m, &t,
		&err), 0);
	for (int i = 0; i < t.n; i++)
		ck_assert_msg(!t.tick[i].label[0] || !strchr(t.tick[i].label, '^'),
			"label %s beside plain numbers", t.tick[i].label);
	/* Vertical, 150 pt: still three labels. */
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 1e5, 1e6, 150, 0, &m, &t,
		&err), 0);
	ck_assert_int_ge(count_labels(&t, 0, &dummy), 3);
	/* Less than a decade, no decade inside: 3e-7..2e-6. */
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 3e-7, 2e-6, 300, 1, &m, &t,
		&err), 0);
	ck_assert_int_ge(count_labels(&t, 0, &dummy), 3);
	/* A narrow range holding none of 1, 2, 5: 6..9. */
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, 6, 9, 300, 1, &m, &t, &err),
		0);
	ck_assert_int_ge(count_labels(&t, 0, &dummy), 3);
	for (int i = 0; i < t.n; i++)
		ck_assert(t.tick[i].value >= 6 * (1 - 1e-9)
			&& t.tick[i].value <= 9 * (1 + 1e-9));
}
END_TEST

/* A log axis with fewer than three decades inside it labels 2 and 5
 * too, so that it still reads at three or more places: fig2's z0/R axis,
 * 1..30 (10^0 and 10^1 were its only labels), and 0.3..20 vertically. */
START_TEST(test_ticks_log_few_decades)
{
	static const struct { double lo, hi, length; int horizontal; } axes[] = {
		{1, 30, 430, 1}, {0.3, 20, 300, 0}, {2e-3, 0.05, 300, 1}};
	mob_axes_measure m = {estimate, NULL, 10};
	mob_render_error err;
	mob_ticks t;
	for (size_t i = 0; i < sizeof axes / sizeof axes[0]; i++) {
		int has2 = 0, has5 = 0;
		ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, axes[i].lo, axes[i].hi,
			axes[i].length, axes[i].horizontal, &m, &t, &err), 0);
		double two = 2 * pow(10, ceil(log10(axes[i].lo / 2) - 1e-9));
		int n = count_labels(&t, two, &has2);
		count_labels(&t, 2.5 * two, &has5);
		ck_assert_msg(n >= 3 && has2 && has5, "%g..%g: %d labels, %s2 and "
			"%s5 between the decades", axes[i].lo, axes[i].hi, n,
			has2 ? "" : "no ", has5 ? "" : "no ");
	}
}
END_TEST

/* One format for the labels of an axis: all written as powers of ten
 * (10^{-3}, 2x10^{-3}) or all as plain numbers (0.01, 0.02), never
 * 0.01 beside 5x10^{-3} (issue 9, bug 2d). */
START_TEST(test_ticks_one_format)
{
	static const double ranges[][2] = {{1e-3, 1e-2}, {5e-4, 2e-2},
		{3e-3, 3e-2}, {2e-3, 0.2}, {0.2, 20}, {0.5, 2}, {500, 2e4},
		{2e3, 5e4}, {1e-5, 1e-3}, {0.05, 0.9}};
	mob_axes_measure m = {estimate, NULL, 10};
	mob_render_error err;
	mob_ticks t;
	for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++)
		for (int horizontal = 0; horizontal < 2; horizontal++) {
			const char *first = NULL;
			ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LOG, ranges[r][0],
				ranges[r][1], horizontal ? 300 : 150, horizontal, &m, &t,
				&err), 0);
			for (int i = 0; i < t.n; i++) {
				const char *l = t.tick[i].label;
				if (!l[0])
					continue;
				if (!first)
					first = l;
				ck_assert_msg(!strchr(l, '^') == !strchr(first, '^'),
					"%g..%g: label %s beside %s", ranges[r][0],
					ranges[r][1], l, first);
			}
		}
}
END_TEST

/* A log auto-range ends at the first 1, 2 or 5 x 10^k outside the
 * data (1..9 x 10^k for data within a decade), as gnuplot and
 * matplotlib round, not a whole decade on: at each end at most
 * log10(5/2) = 0.398 decades are empty (the widest of those steps), so
 * data spanning D decades fill at least D/(D + 0.8) of the axis
 * (issue 9, bug 2c). */
START_TEST(test_log_auto_range)
{
	static const double data[][2] = {{1e-6, 1.2}, {2.3e-21, 4e-11},
		{3e-3, 7e-3}, {1e-7, 10}, {0.15, 0.9}, {1.5e2, 9.9e5},
		{1.01, 1.02e3}, {0.99e-3, 1.01}};
	const double gap = log10(2.5) + 1e-9;
	mob_axis ax = {.scale = MOB_AXIS_LOG};
	mob_render_error err;
	for (size_t i = 0; i < sizeof data / sizeof data[0]; i++) {
		double x[2] = {1, 2}, lo, hi;
		mob_curve c = {x, data[i], 2, NULL, {0}, NULL, NULL};
		ck_assert_int_eq(mob_axes_range(&ax, &c, 1, 1, &lo, &hi, &err), 0);
		double below = log10(data[i][0] / lo), above = log10(hi / data[i][1]);
		ck_assert_msg(below >= -1e-12 && above >= -1e-12,
			"%g..%g cuts the data %g..%g", lo, hi, data[i][0], data[i][1]);
		ck_assert_msg(below <= gap && above <= gap, "data %g..%g on an "
			"axis %g..%g: %.2f and %.2f decades empty", data[i][0],
			data[i][1], lo, hi, below, above);
	}
	/* A decade of data still gets a decade (10^k at both ends). */
	double x[2] = {1, 2}, y[2] = {1e-7, 1e-6}, lo, hi;
	mob_curve c = {x, y, 2, NULL, {0}, NULL, NULL};
	ck_assert_int_eq(mob_axes_range(&ax, &c, 1, 1, &lo, &hi, &err), 0);
	ck_assert(fabs(lo / 1e-7 - 1) < 1e-12 && fabs(hi / 1e-6 - 1) < 1e-12);
}
END_TEST

/* A minus sign is U+2212 in every backend's text: a number's sign, an
 * exponent's, a sign before a symbol (-\phi) or between spaces; a hyphen
 * inside a word stays (issue 9, bug 2e). */
START_TEST(test_markup_minus)
{
	static const char *const minus[] = {"-\\phi T_s/D_0", "-0.5", "10^{-3}",
		"a - b", "t^{-4/3}"};
	char out[256];
	for (size_t i = 0; i < sizeof minus / sizeof minus[0]; i++) {
		ck_assert_int_eq(mob_markup_to_pango(minus[i], out, sizeof out, NULL), 0);
		ck_assert_msg(strstr(out, "\xe2\x88\x92"), "pango %s: %s", minus[i], out);
		ck_assert_int_eq(mob_markup_to_gnuplot(minus[i], out, sizeof out, NULL), 0);
		ck_assert_msg(strstr(out, "\xe2\x88\x92") && !strchr(out, '-'),
			"gnuplot %s: %s", minus[i], out);
		ck_assert_int_eq(mob_markup_to_svg(minus[i], 4, 2, out, sizeof out, NULL), 0);
		ck_assert_msg(strstr(out, "\xe2\x88\x92"), "svg %s: %s", minus[i], out);
		ck_assert_int_eq(mob_markup_to_latex(minus[i], out, sizeof out, NULL), 0);
		ck_assert_msg(strstr(out, "$-") || strstr(out, "{-"), "latex %s: %s",
			minus[i], out);
	}
	ck_assert_int_eq(mob_markup_to_gnuplot("hard-wall x-axis", out, sizeof out,
		NULL), 0);
	ck_assert_str_eq(out, "hard-wall x-axis");
	ck_assert_int_eq(mob_markup_to_pango("hard-wall", out, sizeof out, NULL), 0);
	ck_assert_str_eq(out, "hard-wall");
}
END_TEST

START_TEST(test_ticks_linear)
{
	mob_axes_measure m = {estimate, NULL, 10};
	mob_ticks t;
	mob_render_error err;
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LINEAR, 0, 1, 400, 1, &m, &t, &err), 0);
	int k = 0;
	double step = 0;
	for (int i = 0; i < t.n; i++)
		if (t.tick[i].label[0]) {
			if (k == 1)
				step = t.tick[i].value;
			k++;
		}
	/* A 1-2-5 step: 0.1 or 0.2 on 400 pt. */
	ck_assert_msg(fabs(step - 0.1) < 1e-12 || fabs(step - 0.2) < 1e-12,
		"step %g", step);
	ck_assert_str_eq(t.tick[0].label, "0");
	ck_assert_int_eq(mob_axes_ticks(MOB_AXIS_LINEAR, -3e-7, 3e-7, 300, 1, &m,
		&t, &err), 0);
	ck_assert_ptr_nonnull(strstr(t.tick[0].label, "\\times10^{-7}"));

	double lo, hi;
	mob_axis ax = {.scale = MOB_AXIS_LOG, .has_range = 1, .min = 0, .max = 1};
	ck_assert_int_eq(mob_axes_range(&ax, NULL, 0, 0, &lo, &hi, &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "positive"));
}
END_TEST

/* A linear auto-range ends at its outermost major ticks, each at the
 * data's extreme when that is on a tick (to half a point: a curve that
 * ends a hair above 0, fig6's unsteady Re at 1e8 Hz, 1.3e-4 of a 0.37
 * range, keeps the axis at 0) or else at the next tick out, so that no
 * tick step is empty (issue 9; fig6 (a) ran to 0.10 with data ending at
 * 0, on ticks 0.05 apart).  Measured on the layout of a 300 x 300 pt
 * panel, the y data of fig6's four panels and of other shapes. */
START_TEST(test_linear_auto_range)
{
	static const double data[][2] = {{-0.3665, 1.28e-4}, {-0.6936, 8.65e-4},
		{0.0039, 0.097}, {0.0249, 0.1219}, {1.5, 20}, {0, 1}, {-3e-7, 2e-7},
		{97, 103}, {-1, -0.2}};
	mob_render_error err = {0};
	for (size_t i = 0; i < sizeof data / sizeof data[0]; i++) {
		double x[2] = {1, 2};
		mob_curve c = {x, data[i], 2, NULL, {0}, NULL, NULL};
		mob_panel p = {.x = {.has_range = 1, .min = 1, .max = 2},
			.y = {.label = "y"}, .curves = &c, .ncurves = 1};
		mob_figure fig = {.width = 300, .height = 300, .rows = 1, .cols = 1,
			.panels = &p};
		mob_layout *lay;
		ck_assert_msg(mob_render_layout(&fig, NULL, &lay, &err) == 0, "%s",
			err.msg);
		const mob_panel_layout *pl = &lay->panel[0];
		double lo = pl->ylo, hi = pl->yhi, first = NAN, last = NAN, step = 0;
		for (int k = 0; k < pl->yt.n; k++) {
			if (!pl->yt.tick[k].major)
				continue;
			if (isnan(first))
				first = pl->yt.tick[k].value;
			else if (step == 0)
				step = pl->yt.tick[k].value - first;
			last = pl->yt.tick[k].value;
		}
		double tol = 1e-9 * step, pt = (hi - lo) / pl->h;
		ck_assert_msg(fabs(first - lo) <= tol && fabs(last - hi) <= tol,
			"data %g..%g: axis %g..%g ends off its ticks %g..%g", data[i][0],
			data[i][1], lo, hi, first, last);
		ck_assert_msg(lo <= data[i][0] + 0.5 * pt + tol
			&& hi >= data[i][1] - 0.5 * pt - tol, "data %g..%g cut by the "
			"axis %g..%g", data[i][0], data[i][1], lo, hi);
		/* the tick inside each end would cut more than half a point */
		ck_assert_msg(lo + step > data[i][0] + 0.5 * pt - tol
			&& hi - step < data[i][1] - 0.5 * pt + tol, "data %g..%g on an "
			"axis %g..%g with ticks %g apart: a tick step is empty",
			data[i][0], data[i][1], lo, hi, step);
		mob_layout_free(lay);
	}
}
END_TEST

/* ---- PNG output ---------------------------------------------------------- */

START_TEST(test_png_size)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	make_tmpdir();
	ck_assert_msg(mob_render(&fig, tmp_path("a.png"), NULL, &err) == 0, "%s",
		err.msg);
	image im = load_png(tmp_path("a.png"));
	ck_assert_int_eq(im.w, 640);
	ck_assert_int_eq(im.h, 480);
	cairo_surface_destroy(im.s);
	fig.unit = MOB_SIZE_INCHES;
	fig.width = 4;
	fig.height = 3;
	fig.dpi = 100;
	ck_assert_msg(mob_render(&fig, tmp_path("b.png"), "cairo", &err) == 0, "%s",
		err.msg);
	im = load_png(tmp_path("b.png"));
	ck_assert_int_eq(im.w, 400);
	ck_assert_int_eq(im.h, 300);
	cairo_surface_destroy(im.s);
	remove_tmpdir();
}
END_TEST

/* Frame and ticks: dark pixels within 1 px of where the layout puts them. */
START_TEST(test_png_frame_ticks)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	mob_layout *lay;
	make_tmpdir();
	ck_assert_int_eq(mob_render(&fig, tmp_path("f.png"), NULL, &err), 0);
	ck_assert_msg(mob_render_layout(&fig, NULL, &lay, &err) == 0, "%s", err.msg);
	image im = load_png(tmp_path("f.png"));
	const mob_panel_layout *pl = &lay->panel[0];
	double s = lay->px_per_pt;
	for (int k = 1; k < 10; k++) {
		double f = k / 10.0;
		ck_assert(found_near(&im, (pl->x + f * pl->w) * s, pl->y * s, 1, is_dark, 128));
		ck_assert(found_near(&im, (pl->x + f * pl->w) * s, (pl->y + pl->h) * s, 1, is_dark, 128));
		ck_assert(found_near(&im, pl->x * s, (pl->y + f * pl->h) * s, 1, is_dark, 128));
		ck_assert(found_near(&im, (pl->x + pl->w) * s, (pl->y + f * pl->h) * s, 1, is_dark, 128));
	}
	int ticks = 0;
	for (int i = 0; i < pl->xt.n; i++) {
		double x, y;
		if (!pl->xt.tick[i].major)
			continue;
		mob_layout_map(pl, pl->xt.tick[i].value, 0, &x, &y);
		/* Inside the frame, half a tick length above the bottom edge. */
		ck_assert_msg(found_near(&im, x * s, (y - pl->tick_major / 2) * s, 1,
			is_dark, 160), "no tick at x = %g", pl->xt.tick[i].value);
		ticks++;
	}
	ck_assert_int_ge(ticks, 3);
	/* And nothing dark in the middle of an empty stretch of the frame. */
	ck_assert(!found_near(&im, (pl->x + 0.2 * pl->w) * s,
		(pl->y + 0.2 * pl->h) * s, 2, is_dark, 200));
	cairo_surface_destroy(im.s);
	mob_layout_free(lay);
	remove_tmpdir();
}
END_TEST

/* The line y = x passes within 2 px of the pixels its data predict. */
START_TEST(test_png_curve_pixels)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	mob_layout *lay;
	make_tmpdir();
	ck_assert_int_eq(mob_render(&fig, tmp_path("c.png"), NULL, &err), 0);
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	image im = load_png(tmp_path("c.png"));
	const mob_panel_layout *pl = &lay->panel[0];
	double s = lay->px_per_pt;
	unsigned want = mob_figure_palette[MOB_COLOUR_VERMILION];
	for (double v = 0.5; v < 6; v += 0.7) {
		double x, y;
		mob_layout_map(pl, v, v, &x, &y);
		ck_assert_msg(found_near(&im, x * s, y * s, 2, is_colour, want),
			"curve missing at data (%g, %g) = pixel (%.1f, %.1f)", v, v,
			x * s, y * s);
		/* Off the line (data (v, v + 2) is >= 20 px away) there is none. */
		mob_layout_map(pl, v, v + 2, &x, &y);
		ck_assert(!found_near(&im, x * s, y * s, 2, is_colour, want));
	}
	cairo_surface_destroy(im.s);
	mob_layout_free(lay);
	remove_tmpdir();
}
END_TEST

/* The legend box holds its entry's text (> 30 ink pixels right of the
 * sample line) and the sample line in the curve colour. */
START_TEST(test_png_legend)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	mob_layout *lay;
	make_tmpdir();
	ck_assert_int_eq(mob_render(&fig, tmp_path("l.png"), NULL, &err), 0);
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	image im = load_png(tmp_path("l.png"));
	const mob_panel_layout *pl = &lay->panel[0];
	double s = lay->px_per_pt;
	ck_assert_uint_eq(pl->legend_n, 1);
	ck_assert(pl->legend[2] > 0);
	int box[4];
	double tx = pl->legend[0] + pl->legend_sample + 0.4 * pl->font;
	int ink = ink_box(&im, (int)(tx * s), (int)(pl->legend[1] * s),
		(int)((pl->legend[0] + pl->legend[2]) * s),
		(int)((pl->legend[1] + pl->legend[3]) * s), box);
	ck_assert_int_gt(ink, 30);
	double yc = pl->legend[1] + 0.2 * pl->font + pl->legend_row / 2;
	ck_assert(found_near(&im, (pl->legend[0] + 0.4 * pl->font + pl->legend_sample / 2) * s,
		yc * s, 2, is_colour, mob_figure_palette[MOB_COLOUR_VERMILION]));
	cairo_surface_destroy(im.s);
	mob_layout_free(lay);
	p.legend = MOB_LEGEND_NONE;
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	ck_assert_uint_eq(lay->panel[0].legend_n, 0);
	mob_layout_free(lay);
	remove_tmpdir();
}
END_TEST

/* "10^{-6}" draws a raised, smaller "-6": its ink reaches at least 2 px
 * above the top of "10" drawn alone, while plain "10-6" does not (1 px). */
START_TEST(test_png_superscript)
{
	mob_backend be = mob_backend_cairo;
	mob_device dev = {&be, NULL, NULL};
	mob_render_error err = {0};
	mob_text_style ts = {.size = 20};
	make_tmpdir();
	mob_backend_complete(&be);
	ck_assert_int_eq(be.open(&dev, tmp_path("s.png"), MOB_FORMAT_PNG, 300, 60,
		1, &err), 0);
	ck_assert_int_eq(be.fill_rect(&dev, 0, 0, 300, 60, 0xffffff), 0);
	ck_assert_int_eq(be.text(&dev, 10, 20, "10", &ts), 0);
	ck_assert_int_eq(be.text(&dev, 110, 20, "10^{-6}", &ts), 0);
	ck_assert_int_eq(be.text(&dev, 210, 20, "10-6", &ts), 0);
	ck_assert_int_eq(be.close(&dev, 1, &err), 0);
	image im = load_png(tmp_path("s.png"));
	int a[4], b[4], c[4];
	ck_assert_int_gt(ink_box(&im, 0, 0, 100, 60, a), 0);
	ck_assert_int_gt(ink_box(&im, 100, 0, 200, 60, b), 0);
	ck_assert_int_gt(ink_box(&im, 200, 0, 300, 60, c), 0);
	ck_assert_msg(b[1] <= a[1] - 2, "superscript top %d, base top %d", b[1], a[1]);
	ck_assert_msg(abs(c[1] - a[1]) <= 1, "plain top %d, base top %d", c[1], a[1]);
	ck_assert_int_gt(b[2] - b[0], a[2] - a[0] + 8);
	/* Raised: the superscript's ink ends above the baseline's ink end. */
	int sup[4];
	ck_assert_int_gt(ink_box(&im, a[2] + 100 + 2, 0, 200, 60, sup), 0);
	ck_assert_msg(sup[3] < a[3] - 3, "superscript bottom %d, base bottom %d",
		sup[3], a[3]);
	cairo_surface_destroy(im.s);
	remove_tmpdir();
}
END_TEST

/* The longest run of ink (luma < 200) along row or column i. */
static int longest_run(const image *im, int i, int along_row)
{
	int best = 0, run = 0, n = along_row ? im->w : im->h;
	for (int k = 0; k < n; k++) {
		unsigned px = along_row ? pixel(im, k, i) : pixel(im, i, k);
		run = luma(px) < 200 ? run + 1 : 0;
		if (run > best)
			best = run;
	}
	return best;
}

/* The frame of a one-panel figure found from its pixels, as fractions of
 * the picture (left, top, right, bottom): the outermost rows and columns
 * whose ink runs are at least 90 % of the longest (the frame's sides). */
static void frame_from_pixels(const image *im, double f[4])
{
	for (int along_row = 1; along_row >= 0; along_row--) {
		int n = along_row ? im->h : im->w, max = 0, first = -1, last = -1;
		for (int i = 0; i < n; i++)
			if (longest_run(im, i, along_row) > max)
				max = longest_run(im, i, along_row);
		for (int i = 0; i < n; i++)
			if (longest_run(im, i, along_row) >= 0.9 * max) {
				if (first < 0)
					first = i;
				last = i;
			}
		/* rows give top and bottom, columns left and right */
		f[along_row ? 1 : 0] = (first + 0.5) / n;
		f[along_row ? 3 : 2] = (last + 0.5) / n;
	}
}

#define NLOG 61
static double logx[NLOG], logy[NLOG];

/* A log-log panel with superscripted tick and axis labels at W x H in. */
static mob_figure log_figure(mob_panel *p, mob_curve *c, double dpi)
{
	for (int i = 0; i < NLOG; i++) {
		logx[i] = pow(10, -7 + 8.0 * i / (NLOG - 1));
		logy[i] = 1e-12 * logx[i];
	}
	*c = (mob_curve){logx, logy, NLOG, "rbc", {.colour = MOB_COLOUR_VERMILION}, NULL, NULL};
	*p = (mob_panel){.x = {.scale = MOB_AXIS_LOG, .label = "t (s)"},
		.y = {.scale = MOB_AXIS_LOG, .label = "\\langle z^2\\rangle (m^2)"},
		.curves = c, .ncurves = 1};
	return (mob_figure){.width = 3.5, .height = 2.5, .unit = MOB_SIZE_INCHES,
		.dpi = dpi, .rows = 1, .cols = 1, .panels = p};
}

/* Sized in points: the frame sits at the same fractions of the picture
 * at 72, 150, 300 and 600 dpi as at 96 (within 1 %), with Cairo and with
 * gnuplot. */
START_TEST(test_png_same_at_any_dpi)
{
	static const char *const backends[] = {"cairo", "gnuplot"};
	static const double dpi[] = {96, 72, 150, 300, 600};
	mob_panel p;
	mob_curve c;
	mob_render_error err = {0};
	make_tmpdir();
	for (int b = 0; b < 2; b++) {
		double f[5][4];
		if (b == 1 && !have_gnuplot())
			break;
		for (int k = 0; k < 5; k++) {
			mob_figure fig = log_figure(&p, &c, dpi[k]);
			const char *path = tmp_path("d.png");
			ck_assert_msg(mob_render(&fig, path, backends[b], &err) == 0,
				"%s", err.msg);
			image im = load_png(path);
			ck_assert_int_eq(im.w, (int)lround(3.5 * fig.dpi));
			frame_from_pixels(&im, f[k]);
			cairo_surface_destroy(im.s);
			for (int i = 0; i < 4; i++)
				ck_assert_msg(fabs(f[0][i] - f[k][i]) < 0.01, "%s: frame "
					"side %d at %.4f of the picture at 96 dpi, %.4f at "
					"%g dpi", backends[b], i, f[0][i], f[k][i], dpi[k]);
		}
	}
	remove_tmpdir();
}
END_TEST

/* The thickness in pixels of the ink crossing column x near row y. */
static int ink_thickness(const image *im, int x, int y)
{
	int top = y, bottom = y;
	while (top > 0 && luma(pixel(im, x, top - 1)) < 200)
		top--;
	while (bottom < im->h - 1 && luma(pixel(im, x, bottom + 1)) < 200)
		bottom++;
	return luma(pixel(im, x, y)) < 200 ? bottom - top + 1 : 0;
}

/* The width in pixels of the ink along row y around column x. */
static int ink_width(const image *im, int x, int y, int reach)
{
	int lo = x + reach, hi = x - reach;
	for (int i = x - reach; i <= x + reach; i++)
		if (luma(pixel(im, i, y)) < 200) {
			if (i < lo) lo = i;
			if (i > hi) hi = i;
		}
	return hi >= lo ? hi - lo + 1 : 0;
}

/* gnuplot draws lines and markers in points too: a 3 pt horizontal line
 * is 4 px thick at 96 dpi and 12.5 px at 300 dpi (within a pixel), and a
 * marker is 300/96 times as wide at 300 dpi (within 15 %). */
START_TEST(test_gnuplot_lines_in_points)
{
	static double x[2] = {0, 10}, y[2] = {5, 5}, mx[1] = {5}, my[1] = {2};
	mob_render_error err = {0};
	int marker[2];
	if (!have_gnuplot())
		return;
	make_tmpdir();
	for (int k = 0; k < 2; k++) {
		double dpi = k ? 300 : 96;
		mob_curve c[2] = {{x, y, 2, NULL, {.colour = MOB_COLOUR_BLACK,
			.width = 3}, NULL, NULL}, {mx, my, 1, NULL,
			{.marker = MOB_MARKER_SQUARE, .marker_size = 10, .no_line = 1},
			NULL, NULL}};
		mob_panel p = {.x = {.has_range = 1, .min = 0, .max = 10},
			.y = {.has_range = 1, .min = 0, .max = 10}, .curves = c,
			.ncurves = 2, .legend = MOB_LEGEND_NONE};
		mob_figure fig = {.width = 3, .height = 2, .unit = MOB_SIZE_INCHES,
			.dpi = dpi, .rows = 1, .cols = 1, .panels = &p};
		mob_layout *lay;
		ck_assert_msg(mob_render(&fig, tmp_path("w.png"), "gnuplot", &err) == 0,
			"%s", err.msg);
		ck_assert_int_eq(mob_render_layout(&fig, "gnuplot", &lay, &err), 0);
		double px, py, s = lay->px_per_pt;
		mob_layout_map(&lay->panel[0], 5, 5, &px, &py);
		image im = load_png(tmp_path("w.png"));
		int t = ink_thickness(&im, (int)(px * s), (int)(py * s));
		ck_assert_msg(fabs(t - 3 * dpi / 72) <= 1.01, "a 3 pt line is %d px "
			"thick at %g dpi, want %.1f", t, dpi, 3 * dpi / 72);
		mob_layout_map(&lay->panel[0], 5, 2, &px, &py);
		marker[k] = ink_width(&im, (int)(px * s), (int)(py * s),
			(int)(20 * s));
		cairo_surface_destroy(im.s);
		mob_layout_free(lay);
	}
	ck_assert_msg(marker[0] > 0 && fabs((double)marker[1] / marker[0]
		- 300.0 / 96) < 0.15 * 300 / 96, "a marker is %d px wide at 96 dpi, "
		"%d px at 300 dpi", marker[0], marker[1]);
	remove_tmpdir();
}
END_TEST

/* Two panels and an inset: the inset sits inside its parent's plot area
 * and its white background hides the parent's curve (no curve-coloured
 * pixel more than 2 px inside the inset's frame). */
START_TEST(test_panels_inset)
{
	mob_panel p[2];
	mob_curve c;
	mob_figure fig = line_figure(&p[0], &c);
	mob_panel inset = {.x = {.has_range = 1, .min = 0, .max = 1},
		.y = {.has_range = 1, .min = 0, .max = 1}};
	mob_render_error err = {0};
	mob_layout *lay;
	p[0].inset = &inset;
	p[0].label = "(a)";
	p[1] = p[0];
	p[1].inset = NULL;
	p[1].label = "(b)";
	fig.cols = 2;
	fig.width = 1000;
	fig.panels = p;
	make_tmpdir();
	ck_assert_msg(mob_render(&fig, tmp_path("p.png"), NULL, &err) == 0, "%s",
		err.msg);
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	ck_assert_uint_eq(lay->n, 3);
	const mob_panel_layout *a = &lay->panel[0], *in = mob_layout_inset(lay, 0);
	ck_assert_ptr_nonnull(in);
	ck_assert_ptr_null(mob_layout_inset(lay, 1));
	ck_assert(in->cell[0] >= a->x && in->cell[0] + in->cell[2] <= a->x + a->w);
	ck_assert(in->cell[1] >= a->y && in->cell[1] + in->cell[3] <= a->y + a->h);
	ck_assert(lay->panel[1].x > a->x + a->w);
	image im = load_png(tmp_path("p.png"));
	double s = lay->px_per_pt;
	unsigned want = mob_figure_palette[MOB_COLOUR_VERMILION];
	int hits = 0;
	for (int y = (int)(in->y * s) + 2; y < (int)((in->y + in->h) * s) - 2; y++)
		for (int x = (int)(in->x * s) + 2; x < (int)((in->x + in->w) * s) - 2; x++)
			hits += is_colour(pixel(&im, x, y), want);
	ck_assert_int_eq(hits, 0);
	double x, y;
	mob_layout_map(a, 2, 2, &x, &y);
	ck_assert(found_near(&im, x * s, y * s, 2, is_colour, want));
	mob_layout_map(&lay->panel[1], 6, 6, &x, &y);
	ck_assert(found_near(&im, x * s, y * s, 2, is_colour, want));
	cairo_surface_destroy(im.s);
	mob_layout_free(lay);
	remove_tmpdir();
}
END_TEST

/* Whether a curve's drawn line passes through box (grown by 0.5 pt):
 * sampled every 0.25 pt along each segment, so that the check does not
 * share the layout's own clipping code. */
static int curve_hits_box(const mob_panel_layout *pl, const mob_curve *c,
	const double box[4])
{
	for (size_t i = 1; i < c->n; i++) {
		double x0, y0, x1, y1;
		mob_layout_map(pl, c->x[i - 1], c->y[i - 1], &x0, &y0);
		mob_layout_map(pl, c->x[i], c->y[i], &x1, &y1);
		int k = (int)ceil(hypot(x1 - x0, y1 - y0) / 0.25) + 1;
		for (int j = 0; j <= k; j++) {
			double x = x0 + (x1 - x0) * j / k, y = y0 + (y1 - y0) * j / k;
			if (x < pl->x || x > pl->x + pl->w || y < pl->y || y > pl->y + pl->h)
				continue;       /* not drawn: outside the plot area */
			if (x > box[0] - 0.5 && x < box[0] + box[2] + 0.5
			    && y > box[1] - 0.5 && y < box[1] + box[3] + 0.5)
				return 1;
		}
	}
	return 0;
}

/* Pixels of a colour in a picture. */
static long count_colour(const image *im, unsigned rgb)
{
	long n = 0;
	for (int y = 0; y < im->h; y++)
		for (int x = 0; x < im->w; x++)
			n += near_colour(pixel(im, x, y), rgb, 40);
	return n;
}

#define NMSD 81
static double msd_x[NMSD], msd_y[NMSD], msd_flat[NMSD], alpha_y[NMSD];

/* An MSD-like panel: a rising line corner to corner and a flat one at
 * 3/8 of the height, which the old default inset (lower right) cut. */
static void msd_like_panel(mob_panel *p, mob_curve c[2], mob_panel *inset,
	mob_curve *ic)
{
	for (int i = 0; i < NMSD; i++) {
		msd_x[i] = pow(10, -7 + 8.0 * i / (NMSD - 1));
		msd_y[i] = 1e-12 * msd_x[i];
		msd_flat[i] = 1e-16;
		alpha_y[i] = 0.9 + 0.1 * i / (NMSD - 1);
	}
	c[0] = (mob_curve){msd_x, msd_y, NMSD, "rbc", {.colour = MOB_COLOUR_VERMILION}, NULL, NULL};
	c[1] = (mob_curve){msd_x, msd_flat, NMSD, "flat", {.colour = MOB_COLOUR_BLUE}, NULL, NULL};
	*ic = (mob_curve){msd_x, alpha_y, NMSD, NULL, {.colour = MOB_COLOUR_GREEN}, NULL, NULL};
	*inset = (mob_panel){.x = {.scale = MOB_AXIS_LOG, .label = "t"},
		.y = {.label = "\\alpha"}, .curves = ic, .ncurves = 1,
		.legend = MOB_LEGEND_NONE};
	*p = (mob_panel){.x = {.scale = MOB_AXIS_LOG, .label = "t (s)"},
		.y = {.scale = MOB_AXIS_LOG, .label = "MSD"}, .curves = c,
		.ncurves = 2, .inset = inset};
}

/* An inset goes where no curve is, and the legend where neither curves
 * nor the inset are: the layout's boxes meet no segment of the curves,
 * and drawing the inset loses no pixel of the main panel's curves. */
START_TEST(test_inset_avoids_curves)
{
	mob_panel p, inset;
	mob_curve c[2], ic;
	mob_render_error err = {0};
	mob_layout *lay;
	msd_like_panel(&p, c, &inset, &ic);
	mob_figure fig = {.width = 800, .height = 600, .rows = 1, .cols = 1,
		.panels = &p};
	ck_assert_msg(mob_render_layout(&fig, NULL, &lay, &err) == 0, "%s", err.msg);
	const mob_panel_layout *pl = &lay->panel[0], *in = mob_layout_inset(lay, 0);
	ck_assert_ptr_nonnull(in);
	for (int i = 0; i < 2; i++) {
		ck_assert_msg(!curve_hits_box(pl, &c[i], in->cell), "the inset at "
			"(%.0f, %.0f) %.0f x %.0f pt hides curve %d", in->cell[0],
			in->cell[1], in->cell[2], in->cell[3], i);
		ck_assert_msg(!curve_hits_box(pl, &c[i], pl->legend), "the legend "
			"hides curve %d", i);
	}
	ck_assert(pl->legend[2] > 0);
	ck_assert(pl->legend[0] + pl->legend[2] <= in->cell[0]
		|| in->cell[0] + in->cell[2] <= pl->legend[0]
		|| pl->legend[1] + pl->legend[3] <= in->cell[1]
		|| in->cell[1] + in->cell[3] <= pl->legend[1]);
	ck_assert_str_eq(err.note, "");
	mob_layout_free(lay);

	/* The pixels of the main curves, drawn with and without the inset
	 * (and no legend, whose sample lines would count too). */
	p.legend = MOB_LEGEND_NONE;
	make_tmpdir();
	long with[2], without[2];
	for (int k = 0; k < 2; k++) {
		p.inset = k ? NULL : &inset;
		ck_assert_int_eq(mob_render(&fig, tmp_path("i.png"), NULL, &err), 0);
		image im = load_png(tmp_path("i.png"));
		for (int i = 0; i < 2; i++)
			(k ? without : with)[i] = count_colour(&im,
				mob_figure_palette[c[i].style.colour]);
		cairo_surface_destroy(im.s);
	}
	for (int i = 0; i < 2; i++)
		ck_assert_msg(with[i] >= without[i] * 0.99, "curve %d: %ld pixels "
			"with the inset, %ld without", i, with[i], without[i]);
	remove_tmpdir();
}
END_TEST

/* No empty place: eleven horizontal lines leave none, the inset hides
 * some of them and the note says so; a forced corner is kept. */
START_TEST(test_inset_no_room)
{
	static double x[2] = {0, 1}, y[11][2];
	mob_curve c[11];
	mob_panel inset = {.x = {.has_range = 1, .min = 0, .max = 1},
		.y = {.has_range = 1, .min = 0, .max = 1}};
	for (int k = 0; k < 11; k++) {
		y[k][0] = y[k][1] = k;
		c[k] = (mob_curve){x, y[k], 2, NULL, {.colour = MOB_COLOUR_BLACK}, NULL, NULL};
	}
	mob_panel p = {.x = {.has_range = 1, .min = 0, .max = 1},
		.y = {.has_range = 1, .min = -0.5, .max = 10.5}, .curves = c,
		.ncurves = 11, .inset = &inset, .inset_pos = MOB_INSET_TOP_LEFT};
	mob_figure fig = {.width = 800, .height = 600, .rows = 1, .cols = 1,
		.panels = &p};
	mob_render_error err = {0};
	mob_layout *lay;
	ck_assert_msg(mob_render_layout(&fig, NULL, &lay, &err) == 0, "%s", err.msg);
	ck_assert_msg(strstr(err.note, "inset") && strstr(err.note, "hides"),
		"note: '%s'", err.note);
	const mob_panel_layout *pl = &lay->panel[0], *in = mob_layout_inset(lay, 0);
	ck_assert(in->cell[0] < pl->x + pl->w / 4);
	ck_assert(in->cell[1] < pl->y + pl->h / 4);
	mob_layout_free(lay);
}
END_TEST

/* A legend=auto legend keeps off a line drawn between two points (the
 * points alone are outside every corner's box). */
START_TEST(test_legend_avoids_segments)
{
	static double x[2] = {0, 10}, y[2] = {0, 10};
	mob_curve c = {x, y, 2, "a long legend entry", {.colour = MOB_COLOUR_BLACK}, NULL, NULL};
	mob_panel p = {.x = {.has_range = 1, .min = 0, .max = 10},
		.y = {.has_range = 1, .min = 0, .max = 10}, .curves = &c, .ncurves = 1};
	mob_figure fig = {.width = 640, .height = 480, .rows = 1, .cols = 1,
		.panels = &p};
	mob_render_error err = {0};
	mob_layout *lay;
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	ck_assert(lay->panel[0].legend[2] > 0);
	ck_assert_msg(!curve_hits_box(&lay->panel[0], &c, lay->panel[0].legend),
		"the legend (corner %d) hides the line", lay->panel[0].legend_pos);
	mob_layout_free(lay);

	/* Lines along the top and the bottom leave no corner free: the
	 * legend moves in between, and no note is needed. */
	static double top[2] = {9.6, 9.6}, bottom[2] = {0.4, 0.4};
	mob_curve two[2] = {{x, top, 2, "top", {0}, NULL, NULL},
		{x, bottom, 2, "bottom", {0}, NULL, NULL}};
	p.curves = two;
	p.ncurves = 2;
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	for (int i = 0; i < 2; i++)
		ck_assert_msg(!curve_hits_box(&lay->panel[0], &two[i],
			lay->panel[0].legend), "the legend hides line %d", i);
	ck_assert_str_eq(err.note, "");
	mob_layout_free(lay);
}
END_TEST

/* Whether the error bar of point i of c (with its caps) reaches into
 * box b. */
static int bar_hits_box(const mob_panel_layout *pl, const mob_curve *c,
	size_t i, const double b[4])
{
	double x0, y0, x1, y1, cap = 2.5;
	mob_layout_map(pl, c->x[i], c->y[i] - c->yerr[i], &x0, &y0);
	mob_layout_map(pl, c->x[i], c->y[i] + c->yerr[i], &x1, &y1);
	return x0 + cap > b[0] && x0 - cap < b[0] + b[2] && y0 > b[1]
		&& y1 < b[1] + b[3];
}

/* The legend keeps off error bars as it does off lines: bars rising
 * from points at the bottom corners to the top leave no corner free of
 * them (the points alone leave the top ones free), so the legend goes
 * in between (issue 9, bug 2f). */
START_TEST(test_legend_avoids_error_bars)
{
	static double x[2] = {0.3, 9.7}, y[2] = {1, 1}, e[2] = {8.6, 8.6};
	mob_curve c = {x, y, 2, "data", {.marker = MOB_MARKER_CIRCLE,
		.no_line = 1}, NULL, e};
	mob_panel p = {.x = {.has_range = 1, .min = 0, .max = 10},
		.y = {.has_range = 1, .min = 0, .max = 10}, .curves = &c, .ncurves = 1};
	mob_figure fig = {.width = 640, .height = 480, .rows = 1, .cols = 1,
		.panels = &p};
	mob_render_error err = {0};
	mob_layout *lay;
	ck_assert_int_eq(mob_render_layout(&fig, NULL, &lay, &err), 0);
	ck_assert(lay->panel[0].legend[2] > 0);
	for (size_t i = 0; i < 2; i++)
		ck_assert_msg(!bar_hits_box(&lay->panel[0], &c, i,
			lay->panel[0].legend), "the legend (corner %d) hides bar %zu",
			lay->panel[0].legend_pos, i);
	mob_layout_free(lay);
}
END_TEST

/* Awkward data draws without failing: NaN and infinities, zeros and
 * negatives on log axes, a constant curve, huge values, no curves at all,
 * an all-NaN curve; and the same figure twice gives the same bytes. */
START_TEST(test_awkward_data)
{
	static double x[6] = {0, 1, NAN, 3, INFINITY, 5};
	static double y[6] = {-1, 1e300, 2, -INFINITY, 4, 0};
	static double k[6] = {2, 2, 2, 2, 2, 2}, nan6[6] = {NAN, NAN, NAN, NAN, NAN, NAN};
	mob_curve c[3] = {{x, y, 6, "awkward", {.marker = MOB_MARKER_SQUARE}, NULL, NULL},
		{k, k, 6, "constant", {.colour = 1}, NULL, NULL},
		{nan6, nan6, 6, "nan", {0}, NULL, NULL}};
	mob_panel p[4] = {
		{.x = {.scale = MOB_AXIS_LOG}, .y = {.scale = MOB_AXIS_LOG}, .curves = c,
			.ncurves = 3},
		{.curves = c, .ncurves = 3},
		{.curves = c + 1, .ncurves = 1, .x = {.scale = MOB_AXIS_LOG}},
		{.label = "(d) empty"},
	};
	mob_figure fig = {.rows = 2, .cols = 2, .panels = p, .title = "awkward"};
	mob_render_error err = {0};
	make_tmpdir();
	ck_assert_msg(mob_render(&fig, tmp_path("w1.png"), NULL, &err) == 0, "%s",
		err.msg);
	ck_assert_int_eq(mob_render(&fig, tmp_path("w2.png"), NULL, &err), 0);
	size_t n1, n2;
	char *a = read_all(tmp_path("w1.png"), &n1), *b = read_all(tmp_path("w2.png"), &n2);
	ck_assert(n1 == n2 && memcmp(a, b, n1) == 0);
	free(a);
	free(b);
	if (have_gnuplot())
		ck_assert_msg(mob_render(&fig, tmp_path("w3.png"), "gnuplot", &err) == 0,
			"%s", err.msg);
	/* A panel too small for its labels is an error, not a mess. */
	fig.width = 60;
	fig.height = 40;
	ck_assert_int_eq(mob_render(&fig, tmp_path("w4.png"), NULL, &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "too small"));
	ck_assert(!exists(tmp_path("w4.png")));
	remove_tmpdir();
}
END_TEST

/* ---- SVG and PDF ------------------------------------------------------- */

START_TEST(test_svg_pdf)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	make_tmpdir();
	ck_assert_msg(mob_render(&fig, tmp_path("v.svg"), NULL, &err) == 0, "%s",
		err.msg);
	char *svg = read_all(tmp_path("v.svg"), NULL);
	ck_assert_ptr_nonnull(strstr(svg, "<svg"));
	ck_assert_ptr_nonnull(strstr(svg, "width=\"480pt\""));    /* 640 px at 96 dpi */
	ck_assert_ptr_nonnull(strstr(svg, "<polyline"));
	ck_assert_ptr_nonnull(strstr(svg, "</svg>"));
	/* Text is text (svg.c), not glyph outlines; the curve colour
	 * appears as a stroke. */
	ck_assert_ptr_nonnull(strstr(svg, "<text font-family=\"DejaVu Sans\""));
	ck_assert_ptr_null(strstr(svg, "<symbol"));
	ck_assert_ptr_nonnull(strstr(svg, "stroke=\"#d55e00\""));
	free(svg);
	ck_assert_int_eq(mob_render(&fig, tmp_path("v.pdf"), NULL, &err), 0);
	size_t n;
	char *pdf = read_all(tmp_path("v.pdf"), &n);
	ck_assert(n > 100 && memcmp(pdf, "%PDF-", 5) == 0);
	ck_assert_ptr_nonnull(strstr(pdf + n - 8, "%%EOF"));
	free(pdf);
	ck_assert_int_eq(mob_render(&fig, tmp_path("v.jpg"), NULL, &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, ".png"));
	ck_assert_int_eq(mob_render(&fig, tmp_path("v.tex"), NULL, &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "cairo"));
	remove_tmpdir();
}
END_TEST

/* ---- atomic output -------------------------------------------------------- */

static int fail_end_page(mob_device *dev, mob_render_error *err)
{
	(void)dev;
	return mob_render_fail(err, "injected failure");
}

START_TEST(test_atomic)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	make_tmpdir();
	/* An unwritable place: a missing directory, a file as directory. */
	ck_assert_int_eq(mob_render(&fig, tmp_path("no/such/dir/x.png"), NULL,
		&err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "x.png"));
	FILE *f = fopen(tmp_path("old.png"), "w");
	fputs("old", f);
	fclose(f);
	ck_assert_int_eq(mob_render(&fig, tmp_path("old.png/x.png"), NULL, &err), -1);
	ck_assert_int_eq(count_files(), 1);
	/* Failing after everything is drawn: the old file stays, no temp. */
	mob_backend be = mob_backend_cairo;
	be.end_page = fail_end_page;
	ck_assert_int_eq(mob_render_with(&fig, tmp_path("old.png"), &be, &err), -1);
	ck_assert_str_eq(err.msg, "injected failure");
	ck_assert_int_eq(count_files(), 1);
	char *old = read_all(tmp_path("old.png"), NULL);
	ck_assert_str_eq(old, "old");
	free(old);
	/* A bad label fails before anything is written. */
	fig.title = "\\nosuchname";
	ck_assert_int_eq(mob_render(&fig, tmp_path("t.png"), NULL, &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "unknown name"));
	ck_assert_int_eq(count_files(), 1);
	/* And a good render replaces the old file. */
	fig.title = NULL;
	ck_assert_int_eq(mob_render(&fig, tmp_path("old.png"), NULL, &err), 0);
	image im = load_png(tmp_path("old.png"));
	ck_assert_int_eq(im.w, 640);
	cairo_surface_destroy(im.s);
	ck_assert_int_eq(count_files(), 1);
	remove_tmpdir();
}
END_TEST

/* ---- markers and error bars (both backends) ---------------------------- */

/* Two data points as blue circles of 10 pt on the 0..10 square: one at
 * the left end of the x axis (x = 0, y = 3.5, between tick labels), one
 * in the middle with error bars of 2 (y) and 1.5 (x) when errs is set. */
static double mk_x[2] = {0, 5}, mk_y[2] = {3.5, 5}, mk_ex[2] = {0, 1.5},
	mk_ey[2] = {0, 2};

static mob_figure marker_figure(mob_panel *p, mob_curve *c, int errs)
{
	*c = (mob_curve){mk_x, mk_y, 2, NULL,
		{.colour = MOB_COLOUR_BLUE, .marker = MOB_MARKER_CIRCLE,
		 .marker_size = 10, .no_line = 1},
		errs ? mk_ex : NULL, errs ? mk_ey : NULL};
	*p = (mob_panel){.x = {.has_range = 1, .min = 0, .max = 10},
		.y = {.has_range = 1, .min = 0, .max = 10},
		.curves = c, .ncurves = 1, .legend = MOB_LEGEND_NONE};
	return (mob_figure){.width = 640, .height = 480, .rows = 1, .cols = 1,
		.panels = p};
}

/* Renders the marker figure with a backend and checks: the marker at
 * the axis end is whole (its left rim, 5 pt left of the frame, has ink:
 * 2 px of tolerance for antialiasing and gnuplot's rounding), and with
 * errs the bars reach y +- 2 and x +- 1.5 (the middle of each half bar,
 * 2 px) and end there (no ink half a unit, 20+ px, beyond), capped. */
static void check_markers(const char *backend, int errs)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = marker_figure(&p, &c, errs);
	mob_render_error err = {0};
	mob_layout *lay;
	unsigned blue = mob_figure_palette[MOB_COLOUR_BLUE];
	make_tmpdir();
	ck_assert_msg(mob_render(&fig, tmp_path("m.png"), backend, &err) == 0,
		"%s", err.msg);
	ck_assert_int_eq(mob_render_layout(&fig, backend, &lay, &err), 0);
	image im = load_png(tmp_path("m.png"));
	const mob_panel_layout *pl = &lay->panel[0];
	double s = lay->px_per_pt, x, y;
	mob_layout_map(pl, 0, 3.5, &x, &y);
	ck_assert_msg(found_near(&im, (x - 5) * s, y * s, 2, is_colour, blue),
		"%s: the marker at the axis end is cut by the plot area", backend);
	if (errs) {
		static const double at[4][2] = {{5, 6}, {5, 4}, {5.75, 5}, {4.25, 5}};
		static const double past[4][2] = {{5, 7.5}, {5, 2.5}, {7, 5}, {3, 5}};
		for (int k = 0; k < 4; k++) {
			mob_layout_map(pl, at[k][0], at[k][1], &x, &y);
			ck_assert_msg(found_near(&im, x * s, y * s, 2, is_colour, blue),
				"%s: no error bar at (%g, %g)", backend, at[k][0], at[k][1]);
			mob_layout_map(pl, past[k][0], past[k][1], &x, &y);
			ck_assert_msg(!found_near(&im, x * s, y * s, 2, is_colour, blue),
				"%s: the error bar goes past (%g, %g)", backend, past[k][0],
				past[k][1]);
		}
		/* The y bar's end at 7 is capped: ink 1.5 pt to its side (the
		 * caps are 2.5 pt either side in Cairo, a little more in gnuplot;
		 * 1 px of tolerance). */
		mob_layout_map(pl, 5, 7, &x, &y);
		ck_assert_msg(found_near(&im, (x + 1.5) * s, y * s, 1, is_colour, blue),
			"%s: the error bar has no cap", backend);
	}
	cairo_surface_destroy(im.s);
	mob_layout_free(lay);
	remove_tmpdir();
}

START_TEST(test_png_markers_whole)
{
	check_markers("cairo", 0);
}
END_TEST

START_TEST(test_png_error_bars)
{
	mob_panel p;
	mob_curve c;
	double lo, hi;
	check_markers("cairo", 1);
	/* The bars are in the data range: y 3.5..5 +- 2 is 3..7 (exact in
	 * binary), x 0..5 + 1.5 is 0..6.5. */
	marker_figure(&p, &c, 1);
	ck_assert_int_eq(mob_axes_data_range(&c, 1, 1, MOB_AXIS_LINEAR, &lo, &hi), 0);
	ck_assert(lo == 3 && hi == 7);
	ck_assert_int_eq(mob_axes_data_range(&c, 1, 0, MOB_AXIS_LINEAR, &lo, &hi), 0);
	ck_assert(lo == 0 && hi == 6.5);
}
END_TEST

START_TEST(test_gnuplot_markers_error_bars)
{
	if (!have_gnuplot())
		return;
	check_markers("gnuplot", 0);
	check_markers("gnuplot", 1);
}
END_TEST

/* ---- gnuplot ------------------------------------------------------------- */

START_TEST(test_gnuplot_script)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	if (!have_gnuplot())
		return;         /* nothing to run; test_gnuplot_missing covers this */
	make_tmpdir();
	fig.title = "Fig. \\Delta\\mu_\\parallel{} \"quoted\"";
	ck_assert_msg(mob_render(&fig, tmp_path("g.png"), "gnuplot", &err) == 0,
		"%s", err.msg);
	char *gp = read_all(tmp_path("g.gp"), NULL);
	ck_assert_ptr_nonnull(strstr(gp, "set multiplot title \"Fig. \xce\x94\xce\xbc_{"
		"\xe2\x88\xa5} \\042quoted\\042\""));
	ck_assert_ptr_nonnull(strstr(gp, "set xtics in mirror"));
	ck_assert_ptr_nonnull(strstr(gp, "set terminal pngcairo size 640,480"));
	ck_assert_ptr_nonnull(strstr(gp, "title \"reference curve\""));
	free(gp);
	ck_assert(exists(tmp_path("g.dat")));
	image im = load_png(tmp_path("g.png"));
	ck_assert_int_eq(im.w, 640);
	ck_assert_int_eq(im.h, 480);
	/* gnuplot draws the curve through the same plot area (3 px). */
	mob_layout *lay;
	ck_assert_int_eq(mob_render_layout(&fig, "gnuplot", &lay, &err), 0);
	double x, y, s = lay->px_per_pt;
	mob_layout_map(&lay->panel[0], 5, 5, &x, &y);
	ck_assert(found_near(&im, x * s, y * s, 3, is_colour,
		mob_figure_palette[MOB_COLOUR_VERMILION]));
	mob_layout_free(lay);
	cairo_surface_destroy(im.s);
	ck_assert_int_eq(count_files(), 3);
	/* The other formats run too. */
	ck_assert_msg(mob_render(&fig, tmp_path("g.svg"), "gnuplot", &err) == 0,
		"%s", err.msg);
	ck_assert_msg(mob_render(&fig, tmp_path("g.pdf"), "gnuplot", &err) == 0,
		"%s", err.msg);
	ck_assert_msg(mob_render(&fig, tmp_path("h.tex"), "gnuplot", &err) == 0,
		"%s", err.msg);
	ck_assert(exists(tmp_path("h.tex")) && exists(tmp_path("h.pdf")));
	remove_tmpdir();
}
END_TEST

/* Hostile strings in titles, labels and the file name stay text: none of
 * the files they try to create appears, and the figure is still made. */
START_TEST(test_gnuplot_inert)
{
	char t1[700], t2[700], t3[700], t4[700], t5[700], name[700];
	mob_render_error err = {0};
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	if (!have_gnuplot())
		return;
	make_tmpdir();
	snprintf(t1, sizeof t1, "`touch %s/bq`", tmpdir);
	snprintf(t2, sizeof t2, "\"; system(\"touch %s/sys\"); print \"", tmpdir);
	snprintf(t3, sizeof t3, "$(touch %s/dollar) '; system('touch %s/sq'); '",
		tmpdir, tmpdir);
	snprintf(t4, sizeof t4, "a\nsystem(\"touch %s/nl\")\n@x", tmpdir);
	snprintf(t5, sizeof t5, "system(\"touch %s/x\")", tmpdir);
	fig.title = t1;
	p.x.label = t2;
	p.y.label = t3;
	p.label = t4;
	c.title = t5;
	snprintf(name, sizeof name, "q\"`touch %s/fn`';$(touch x).png", tmpdir);
	for (char *q = name; *q; q++)
		if (*q == '/')
			*q = '_';       /* keep it one file name in tmpdir */
	ck_assert_msg(mob_render(&fig, tmp_path(name), "gnuplot", &err) == 0, "%s",
		err.msg);
	static const char *const bad[] = {"bq", "sys", "dollar", "sq", "nl", "x",
		"fn"};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		ck_assert_msg(!exists(tmp_path(bad[i])), "%s was created", bad[i]);
	ck_assert(!exists("x"));
	image im = load_png(tmp_path(name));
	ck_assert_int_eq(im.w, 640);
	cairo_surface_destroy(im.s);
	remove_tmpdir();
}
END_TEST

START_TEST(test_gnuplot_missing)
{
	mob_panel p;
	mob_curve c;
	mob_figure fig = line_figure(&p, &c);
	mob_render_error err = {0};
	make_tmpdir();
	setenv("PATH", tmpdir, 1);      /* this test runs in its own process */
	ck_assert_int_eq(mob_render(&fig, tmp_path("m.png"), "gnuplot", &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "gnuplot-nox"));
	ck_assert_ptr_nonnull(strstr(err.msg, "backend=cairo"));
	ck_assert_int_eq(count_files(), 0);
	/* A gnuplot that fails: its message is reported, nothing is left. */
	FILE *f = fopen(tmp_path("gnuplot"), "w");
	fputs("#!/bin/sh\necho 'line 3: boom' >&2\nexit 1\n", f);
	fclose(f);
	chmod(tmp_path("gnuplot"), 0755);
	ck_assert_int_eq(mob_render(&fig, tmp_path("m.png"), "gnuplot", &err), -1);
	ck_assert_msg(strstr(err.msg, "boom") != NULL, "%s", err.msg);
	ck_assert_int_eq(count_files(), 1);
	ck_assert_int_eq(mob_render(&fig, tmp_path("m.png"), "gnuplott", &err), -1);
	ck_assert_ptr_nonnull(strstr(err.msg, "known: cairo, gnuplot"));
	remove_tmpdir();
}
END_TEST

/* ---- speed --------------------------------------------------------------- */

static Suite *render_suite(void)
{
	Suite *s = suite_create("render");
	TCase *m = tcase_create("markup");
	tcase_add_test(m, test_markup_table);
	tcase_add_test(m, test_markup_latex_and_quote);
	tcase_add_test(m, test_markup_errors);
	tcase_add_test(m, test_ticks_log);
	tcase_add_test(m, test_ticks_linear);
	tcase_add_test(m, test_ticks_log_short);
	tcase_add_test(m, test_ticks_log_few_decades);
	tcase_add_test(m, test_ticks_one_format);
	tcase_add_test(m, test_log_auto_range);
	tcase_add_test(m, test_markup_minus);
	suite_add_tcase(s, m);
	TCase *c = tcase_create("cairo");
	tcase_set_timeout(c, 30);
	tcase_add_test(c, test_png_size);
	tcase_add_test(c, test_png_frame_ticks);
	tcase_add_test(c, test_linear_auto_range);
	tcase_add_test(c, test_png_curve_pixels);
	tcase_add_test(c, test_png_legend);
	tcase_add_test(c, test_png_superscript);
	tcase_add_test(c, test_png_same_at_any_dpi);
	tcase_add_test(c, test_panels_inset);
	tcase_add_test(c, test_inset_avoids_curves);
	tcase_add_test(c, test_inset_no_room);
	tcase_add_test(c, test_legend_avoids_segments);
	tcase_add_test(c, test_legend_avoids_error_bars);
	tcase_add_test(c, test_awkward_data);
	tcase_add_test(c, test_svg_pdf);
	tcase_add_test(c, test_atomic);
	tcase_add_test(c, test_png_markers_whole);
	tcase_add_test(c, test_png_error_bars);
	suite_add_tcase(s, c);
	TCase *g = tcase_create("gnuplot");
	tcase_set_timeout(g, 60);
	tcase_add_test(g, test_gnuplot_script);
	tcase_add_test(g, test_gnuplot_inert);
	tcase_add_test(g, test_gnuplot_lines_in_points);
	tcase_add_test(g, test_gnuplot_missing);
	tcase_add_test(g, test_gnuplot_markers_error_bars);
	suite_add_tcase(s, g);
	return s;
}

int main(void)
{
	return mob_check_run(render_suite());
}
