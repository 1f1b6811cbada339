/* gnuplot.c - the gnuplot backend: a readable FILE.gp and its data
 * FILE.dat beside the output, run by gnuplot found on PATH (fork/exec, no
 * shell).  It draws whole figures from the shared layout: the plot areas
 * (as screen margins), ranges and ticks (set xtics explicitly) are those
 * the Cairo backend draws.  Every string is written as a quoted gnuplot
 * constant (mob_markup_gnuplot_quote), so titles and file names stay text.
 *
 * Everything is written under temporary names and renamed when gnuplot
 * succeeded; .tex output (FILE.tex and FILE.pdf, which refer to each
 * other by name) is made in a private temporary directory beside the
 * target.  gnuplot runs in its own process group, at most
 * MOBSH_GNUPLOT_TIMEOUT seconds (default 60), and is killed when the
 * device's cancel flag is raised.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "atomic.h"
#include "backend.h"
#include "layout.h"
#include "markup.h"

typedef struct gp_ctx {
	mob_render_format fmt;
	double w, h, s;
	char dir[PATH_MAX];             /* "" for the current directory */
	char base[NAME_MAX + 1];        /* output file name */
	char stem[NAME_MAX + 1];        /* without its extension */
	char tmp_out[NAME_MAX + 1], tmp_gp[NAME_MAX + 1], tmp_dat[NAME_MAX + 1];
	char tmp_dir[NAME_MAX + 1];     /* .tex: where gnuplot runs, or "" */
	FILE *gp;
	int failed;                     /* a write to the script failed */
	mob_device measure;             /* Cairo, measuring only: gnuplot's
	                                 * cairo terminals draw with Pango too */
} gp_ctx;

/* ---- files ---- */

static void dir_file(const gp_ctx *c, const char *name, char *out, size_t n)
{
	snprintf(out, n, "%s%s", c->dir, name);
}

static void remove_file(const gp_ctx *c, char *name)
{
	char p[PATH_MAX + NAME_MAX + 2];
	if (!name[0])
		return;
	dir_file(c, name, p, sizeof p);
	unlink(p);
	name[0] = '\0';
}

/* An empty temporary file named after suffix in the output directory. */
static int make_temp(gp_ctx *c, const char *suffix, char *name,
	mob_render_error *err)
{
	char p[PATH_MAX + NAME_MAX + 2];
	int n = snprintf(p, sizeof p, "%s.%s%s.XXXXXX", c->dir, c->stem, suffix);
	if (n >= (int)sizeof p || strlen(p) - strlen(c->dir) > NAME_MAX)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"output name '%s' is too long", c->base);
	int fd = mkstemp(p);
	if (fd < 0)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"cannot write in '%s': %s",
			c->dir[0] ? c->dir : ".", strerror(errno));
	fchmod(fd, (mode_t)mob_atomic_file_mode());
	close(fd);
	snprintf(name, NAME_MAX + 1, "%s", p + strlen(c->dir));
	return 0;
}

/* The private directory a .tex render is made in (see the top). */
static int make_temp_dir(gp_ctx *c, mob_render_error *err)
{
	char p[PATH_MAX + NAME_MAX + 2];
	int n = snprintf(p, sizeof p, "%s.%s.tex.XXXXXX", c->dir, c->stem);
	if (n >= (int)sizeof p || strlen(p) - strlen(c->dir) > NAME_MAX)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"output name '%s' is too long", c->base);
	if (!mkdtemp(p))
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"cannot write in '%s': %s",
			c->dir[0] ? c->dir : ".", strerror(errno));
	snprintf(c->tmp_dir, sizeof c->tmp_dir, "%s", p + strlen(c->dir));
	return 0;
}

/* NAME inside the temporary directory, relative to the output's. */
static void in_tmp_dir(const gp_ctx *c, const char *name, char *out, size_t n)
{
	snprintf(out, n, "%s/%s", c->tmp_dir, name);
}

/* The temporary directory and whatever gnuplot left in it: it is ours
 * (mkdtemp, mode 0700), and gnuplot makes no subdirectories. */
static void remove_tmp_dir(gp_ctx *c)
{
	char p[PATH_MAX + 2 * NAME_MAX + 16];
	if (!c->tmp_dir[0])
		return;
	dir_file(c, c->tmp_dir, p, sizeof p);
	DIR *d = opendir(p);
	struct dirent *e;
	while (d && (e = readdir(d)) != NULL) {
		char f[sizeof p + NAME_MAX + 2];
		if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
			continue;
		if (snprintf(f, sizeof f, "%s/%s", p, e->d_name) < (int)sizeof f)
			unlink(f);
	}
	if (d)
		closedir(d);
	rmdir(p);
	c->tmp_dir[0] = '\0';
}

static int rename_into_place(const gp_ctx *c, char *tmp, const char *final,
	mob_render_error *err)
{
	char a[PATH_MAX + 2 * NAME_MAX + 16], b[PATH_MAX + 2 * NAME_MAX + 16];
	dir_file(c, tmp, a, sizeof a);
	dir_file(c, final, b, sizeof b);
	if (rename(a, b) != 0)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"cannot write '%s': %s", b,
			strerror(errno));
	tmp[0] = '\0';
	return 0;
}

/* ---- the gnuplot program ---- */

/* gnuplot's full path from PATH, or -1. */
static int find_gnuplot(char *out, size_t n)
{
	const char *path = getenv("PATH");
	while (path && *path) {
		const char *end = strchr(path, ':');
		size_t len = end ? (size_t)(end - path) : strlen(path);
		struct stat st;
		snprintf(out, n, "%.*s/gnuplot", len ? (int)len : 1,
			len ? path : ".");
		if (stat(out, &st) == 0 && S_ISREG(st.st_mode)
		    && access(out, X_OK) == 0)
			return 0;
		path = end ? end + 1 : NULL;
	}
	return -1;
}

/* The child: run gnuplot in the output directory (the temporary one for
 * .tex), stderr to the pipe, in a process group of its own so that a
 * timeout or a cancel can kill whatever it started. */
static void run_child(const gp_ctx *c, const char *prog, char *const argv[],
	int fd)
{
	setpgid(0, 0);
	signal(SIGINT, SIG_DFL);
	signal(SIGTERM, SIG_DFL);
	signal(SIGHUP, SIG_DFL);
	signal(SIGPIPE, SIG_DFL);
	signal(SIGXFSZ, SIG_DFL); /* a write past ulimit -f kills, not truncates */
	dup2(fd, STDOUT_FILENO);
	dup2(fd, STDERR_FILENO);
	close(fd);
	int null = open("/dev/null", O_RDONLY);
	if (null >= 0) {
		dup2(null, STDIN_FILENO);
		close(null);
	}
	if ((c->dir[0] && chdir(c->dir) != 0)
	    || (c->tmp_dir[0] && chdir(c->tmp_dir) != 0))
		_exit(126);
	execv(prog, argv);
	_exit(127);
}

/* First line of gnuplot's messages, for the error. */
static void first_line(char *buf)
{
	char *p = buf;
	while (*p == '\n' || *p == ' ')
		p++;
	memmove(buf, p, strlen(p) + 1);
	for (p = buf; *p; p++)
		if (*p == '\n' && p[1] != ' ' && p[1] != '\t' && p[1] != '\0'
		    && p - buf > 40) {
			*p = '\0';
			break;
		}
}

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* MOBSH_GNUPLOT_TIMEOUT in seconds (default 60; a drawing takes well under
 * a second, so this only bounds a gnuplot that hangs). */
static double gnuplot_timeout(void)
{
	const char *v = getenv("MOBSH_GNUPLOT_TIMEOUT");
	char *end;
	double t = v ? strtod(v, &end) : 0;
	return v && *v && !*end && t > 0 && t <= 86400 ? t : 60;
}

/* Reads gnuplot's messages into msg until it closes the pipe; stops early
 * (returning why) when the deadline passes or *cancel is raised. */
static const char *collect(int fd, char *msg, size_t n,
	volatile sig_atomic_t *cancel, double timeout)
{
	double deadline = now_s() + timeout;
	size_t len = 0;
	char sink[512];
	for (;;) {
		if (cancel && *cancel)
			return "interrupted";
		double left = deadline - now_s();
		if (left <= 0)
			return "timeout";
		struct pollfd pf = {fd, POLLIN, 0};
		int r = poll(&pf, 1, left < 0.1 ? (int)(left * 1000) + 1 : 100);
		if (r <= 0)
			continue; /* EINTR or the 100 ms tick: look at the flags */
		ssize_t got = read(fd, len + 1 < n ? msg + len : sink,
			len + 1 < n ? n - 1 - len : sizeof sink);
		if (got < 0 && errno == EINTR)
			continue;
		if (got <= 0)
			break;
		if (len + 1 < n)
			len += (size_t)got;
		msg[len] = '\0';
	}
	return NULL;
}

static int run_gnuplot(const gp_ctx *c, const char *prog, const char *setup,
	volatile sig_atomic_t *cancel, mob_render_error *err)
{
	char script[2 * NAME_MAX + 16];
	char *argv[] = {"gnuplot", "-e", (char *)setup, script, NULL};
	char msg[2048] = "";
	int fds[2], status;
	double timeout = gnuplot_timeout();
	snprintf(script, sizeof script, "%s%s", c->tmp_dir[0] ? "../" : "",
		c->tmp_gp);
	if (pipe(fds) != 0)
		return mob_render_fail(err, "cannot start gnuplot: %s", strerror(errno));
	pid_t pid = fork();
	if (pid < 0) {
		close(fds[0]);
		close(fds[1]);
		return mob_render_fail(err, "cannot start gnuplot: %s", strerror(errno));
	}
	if (pid == 0) {
		close(fds[0]);
		run_child(c, prog, argv, fds[1]);
	}
	setpgid(pid, pid); /* also here: the child may not have run yet */
	close(fds[1]);
	const char *stopped = collect(fds[0], msg, sizeof msg, cancel, timeout);
	close(fds[0]);
	if (stopped)
		kill(-pid, SIGKILL);
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	if (stopped && !strcmp(stopped, "interrupted"))
		return mob_render_fail_as(err, MOB_RENDER_ERR_INTERRUPTED,
			"interrupted while gnuplot drew '%s%s'",
			c->dir, c->base);
	if (stopped)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"gnuplot did not finish '%s%s' within "
			"%g s (MOBSH_GNUPLOT_TIMEOUT) and was stopped", c->dir,
			c->base, timeout);
	if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
		return 0;
	first_line(msg);
	if (WIFSIGNALED(status))
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"gnuplot failed on '%s%s' (killed by "
			"signal %d, %s)%s%s", c->dir, c->base, WTERMSIG(status),
			strsignal(WTERMSIG(status)), msg[0] ? ": " : "", msg);
	return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
		"gnuplot failed on '%s%s' (exit status "
		"%d)%s%s", c->dir, c->base, WEXITSTATUS(status), msg[0] ? ": " : "",
		msg);
}

/* ---- writing the script ---- */

static void emit(gp_ctx *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void emit(gp_ctx *c, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (vfprintf(c->gp, fmt, ap) < 0)
		c->failed = 1;
	va_end(ap);
}

/* A label (markup) as a quoted gnuplot string, converted for the format. */
static const char *qlabel(const gp_ctx *c, const char *markup, char *out,
	size_t n)
{
	char conv[2048];
	int st = c->fmt == MOB_FORMAT_TEX
		? mob_markup_to_latex(markup ? markup : "", conv, sizeof conv, NULL)
		: mob_markup_to_gnuplot(markup ? markup : "", conv, sizeof conv, NULL);
	if (st || mob_markup_gnuplot_quote(conv, out, n, NULL))
		snprintf(out, n, "\"\"");
	return out;
}

static const char *qstring(const char *s, char *out, size_t n)
{
	if (mob_markup_gnuplot_quote(s, out, n, NULL))
		snprintf(out, n, "\"\"");
	return out;
}

/* Everything in the script is in points, as in the layout; the terminal
 * options turn points into what each terminal counts (measured).  The
 * cairo terminals draw a font point as 96/72 of their unit (pixel, or
 * point in a PDF), so fontscale, which also sizes the ticks, is the
 * units per point times 72/96 (pdfcairo's default of 0.5 is overridden);
 * a line width of 1 is one pixel in pngcairo, 0.5 pt in pdfcairo and
 * cairolatex; pngcairo's points (markers) are sized in pixels, 5 pt at
 * 96 dpi for ps 1, so pointscale is the fontscale too. */
static void emit_terminal(gp_ctx *c, const mob_layout *lay)
{
	char q[512];
	double f = lay->font;
	switch (c->fmt) {
	case MOB_FORMAT_PDF:
		emit(c, "set terminal pdfcairo size %.4gin,%.4gin enhanced "
			"font \"DejaVu Sans,%g\" fontscale 0.75 linewidth 2\n",
			c->w / 72, c->h / 72, f);
		break;
	case MOB_FORMAT_SVG:
		emit(c, "set terminal svg size %.0f,%.0f enhanced "
			"font \"DejaVu Sans,%g\" background rgb \"white\"\n",
			c->w, c->h, f);
		break;
	case MOB_FORMAT_TEX:
		emit(c, "set terminal cairolatex pdf size %.4gin,%.4gin "
			"linewidth 2\n", c->w / 72, c->h / 72);
		break;
	default:
		emit(c, "set terminal pngcairo size %d,%d enhanced "
			"font \"DejaVu Sans,%g\" fontscale %.6g linewidth %.6g "
			"pointscale %.6g background rgb \"white\"\n", lay->width_px,
			lay->height_px, f, c->s * 72 / 96, c->s, c->s * 72 / 96);
	}
	emit(c, "if (!exists(\"outfile\")) outfile = %s\n",
		qstring(c->base, q, sizeof q));
	snprintf(q, sizeof q, "%s.dat", c->stem);
	char q2[512];
	emit(c, "if (!exists(\"datafile\")) datafile = %s\n",
		qstring(q, q2, sizeof q2));
	emit(c, "set output outfile\nset encoding utf8\n");
}

/* Ticks exactly as the layout computed them: (label value level). */
static void emit_tics(gp_ctx *c, const char *axis, const mob_ticks *t)
{
	char q[256];
	emit(c, "set %stics in mirror scale 1,0.55 (", axis);
	for (int i = 0; i < t->n; i++)
		emit(c, "%s%s %.12g %d", i ? ", " : "",
			t->tick[i].label[0] ? qlabel(c, t->tick[i].label, q, sizeof q)
			: "\"\"", t->tick[i].value, !t->tick[i].major);
	emit(c, ")\nset m%stics 1\n", axis);
}

static void emit_axis(gp_ctx *c, const char *axis, const mob_axis *ax,
	double lo, double hi, const mob_ticks *t)
{
	if (ax->scale == MOB_AXIS_LOG)
		emit(c, "set logscale %s 10\n", axis);
	else
		emit(c, "unset logscale %s\n", axis);
	/* Widened by 1e-9 so that gnuplot keeps the ticks at the ends. */
	if (ax->scale == MOB_AXIS_LOG)
		emit(c, "set %srange [%.12g:%.12g]\n", axis, lo * (1 - 1e-9),
			hi * (1 + 1e-9));
	else
		emit(c, "set %srange [%.12g:%.12g]\n", axis, lo - (hi - lo) * 1e-9,
			hi + (hi - lo) * 1e-9);
	emit_tics(c, axis, t);
}

static void emit_margins(gp_ctx *c, const mob_layout *lay,
	const mob_panel_layout *pl)
{
	emit(c, "set lmargin at screen %.6f\nset rmargin at screen %.6f\n",
		pl->x / lay->width, (pl->x + pl->w) / lay->width);
	emit(c, "set tmargin at screen %.6f\nset bmargin at screen %.6f\n",
		1 - pl->y / lay->height, 1 - (pl->y + pl->h) / lay->height);
}

/* The key at the legend box the layout chose (its top left corner). */
static void emit_key(gp_ctx *c, const mob_layout *lay,
	const mob_panel_layout *pl)
{
	if (pl->legend_n == 0 || pl->legend[2] <= 0)
		emit(c, "unset key\n");
	else
		emit(c, "set key at screen %.6f,%.6f left top Left reverse opaque "
			"nobox samplen 2.5\n", pl->legend[0] / lay->width,
			1 - pl->legend[1] / lay->height);
}

/* Height of a label as measured for the layout (0 when empty). */
static double label_height(gp_ctx *c, const char *markup, double size)
{
	double w = 0, h = 0;
	if (markup && *markup)
		c->measure.be->text_extent(&c->measure, markup, size, &w, &h);
	return h;
}

/* Axis labels and the panel label at the places the Cairo backend puts
 * them (screen coordinates, centred), not where gnuplot would. */
static void emit_labels(gp_ctx *c, const mob_layout *lay,
	const mob_panel_layout *pl)
{
	const mob_panel *p = pl->panel;
	const double *cell = pl->cell;
	double pad = 0.4 * pl->font, W = lay->width, H = lay->height;
	char q[1024];
	emit(c, "set title %s\nunset label\nset xlabel \"\"\nset ylabel \"\"\n",
		qlabel(c, p->title, q, sizeof q));
	if (p->x.label && p->x.label[0])
		emit(c, "set label 2 %s at screen %.6f,%.6f center front\n",
			qlabel(c, p->x.label, q, sizeof q), (pl->x + pl->w / 2) / W,
			1 - (cell[1] + cell[3] - pad / 2
				- label_height(c, p->x.label, pl->font) / 2) / H);
	if (p->y.label && p->y.label[0])
		emit(c, "set label 3 %s at screen %.6f,%.6f center rotate by 90 "
			"front\n", qlabel(c, p->y.label, q, sizeof q),
			(cell[0] + pad / 2 + label_height(c, p->y.label, pl->font) / 2) / W,
			1 - (pl->y + pl->h / 2) / H);
	if (p->label && p->label[0])
		emit(c, "set label 1 %s at screen %.6f,%.6f left front font "
			"\"%s,%g\"\n", qlabel(c, p->label, q, sizeof q),
			(cell[0] + pad / 2) / W,
			1 - (cell[1] + pad / 2
				+ label_height(c, p->label, pl->font) / 2) / H,
			c->fmt == MOB_FORMAT_TEX ? "" : "DejaVu Sans Bold",
			pl->font);
	emit(c, "set tics font \",%g\"\nset label font \",%g\"\n"
		"set key font \",%g\"\n", pl->font, pl->font,
		pl->font);
}

static int curve_drawable(const mob_panel *p, const mob_curve *cv)
{
	for (size_t i = 0; i < cv->n; i++)
		if (isfinite(cv->x[i]) && isfinite(cv->y[i])
		    && (p->x.scale != MOB_AXIS_LOG || cv->x[i] > 0)
		    && (p->y.scale != MOB_AXIS_LOG || cv->y[i] > 0))
			return 1;
	return 0;
}

static void emit_curve_style(gp_ctx *c, const mob_style *st)
{
	static const int dt[] = {1, 2, 4, 3};
	static const int pt[] = {0, 6, 4, 8, 2};
	unsigned rgb = mob_figure_palette[st->colour >= 0
		&& st->colour < MOB_COLOUR_COUNT ? st->colour : 0];
	int marks = st->marker != MOB_MARKER_NONE;
	const char *with = marks ? (st->no_line ? "points" : "linespoints")
		: "lines";
	emit(c, " with %s lc rgb \"#%06X\" lw %.3g dt %d", with, rgb,
		(st->width > 0 ? st->width : 1.5), dt[st->dash & 3]);
	if (marks)
		emit(c, " pt %d ps %.3g", pt[st->marker <= 4 ? st->marker : 1],
			(st->marker_size > 0 ? st->marker_size : 5) / 5);
}

/* Error bars of a curve as gnuplot draws them from the data block's
 * columns (x y [xerr] [yerr], see write_curve_data): the same marker,
 * bars 1 pt wide in the curve's colour, caps the marker's width. */
static void emit_error_bars(gp_ctx *c, const mob_curve *cv, int index)
{
	const mob_style *st = &cv->style;
	static const int pt[] = {0, 6, 4, 8, 2};
	unsigned rgb = mob_figure_palette[st->colour >= 0
		&& st->colour < MOB_COLOUR_COUNT ? st->colour : 0];
	const char *with = cv->xerr && cv->yerr ? "xyerrorbars"
		: cv->xerr ? "xerrorbars" : "yerrorbars";
	emit(c, ", \\\n     datafile index %d using 1:2:3%s with %s lc rgb "
		"\"#%06X\" lw 1 dt 1 pt %d ps %.3g notitle", index,
		cv->xerr && cv->yerr ? ":4" : "", with, rgb,
		st->marker != MOB_MARKER_NONE ? pt[st->marker <= 4 ? st->marker : 1]
		: 0, (st->marker_size > 0 ? st->marker_size : 5) / 5);
}

/* The plot command of a panel; *index counts data blocks. */
static void emit_plot(gp_ctx *c, const mob_panel *p, int *index)
{
	char q[1024];
	int any = 0;
	for (size_t i = 0; i < p->ncurves; i++) {
		const mob_curve *cv = &p->curves[i];
		if (!curve_drawable(p, cv))
			continue;
		emit(c, "%s datafile index %d using 1:2", any ? ", \\\n     "
			: "plot", *index);
		emit_curve_style(c, &cv->style);
		if (cv->title && cv->title[0])
			emit(c, " title %s", qlabel(c, cv->title, q, sizeof q));
		else
			emit(c, " notitle");
		if (cv->xerr || cv->yerr)
			emit_error_bars(c, cv, *index);
		(*index)++;
		any = 1;
	}
	emit(c, any ? "\n" : "plot 1/0 notitle\n");
}

static void emit_panel(gp_ctx *c, const mob_layout *lay, size_t i,
	int *index)
{
	const mob_panel_layout *pl = &lay->panel[i];
	emit(c, "\n# ---- %s %zu ----\n", pl->is_inset ? "inset of panel" : "panel",
		pl->is_inset ? (size_t)0 : i + 1);
	emit_margins(c, lay, pl);
	emit_axis(c, "x", &pl->panel->x, pl->xlo, pl->xhi, &pl->xt);
	emit_axis(c, "y", &pl->panel->y, pl->ylo, pl->yhi, &pl->yt);
	emit_key(c, lay, pl);
	emit_labels(c, lay, pl);
	if (pl->is_inset)
		emit(c, "set object 1 rectangle from screen %.6f,%.6f to screen "
			"%.6f,%.6f fillcolor rgb \"white\" fillstyle solid 1.0 noborder "
			"behind\n", pl->cell[0] / lay->width,
			1 - (pl->cell[1] + pl->cell[3]) / lay->height,
			(pl->cell[0] + pl->cell[2]) / lay->width,
			1 - pl->cell[1] / lay->height);
	emit_plot(c, pl->panel, index);
	if (pl->is_inset)
		emit(c, "unset object 1\n");
	if (pl->inset >= 0)
		emit_panel(c, lay, (size_t)pl->inset, index);
}

static int write_script(gp_ctx *c, const mob_figure *fig,
	const mob_layout *lay)
{
	char q[1024];
	int index = 0;
	emit(c, "# %s: a mobsh figure for gnuplot, written by mobsh's gnuplot "
		"backend.\n# Edit freely; remake it with `gnuplot %s.gp` in this "
		"directory.\n# Data: %s.dat, one block per curve (index N), "
		"columns x y [xerr] [yerr].\n# Plot areas, ranges and ticks are "
		"those of the Cairo backend.\n\n", c->base, c->stem, c->stem);
	emit_terminal(c, lay);
	/* points are drawn whole at the axis ends, as the Cairo backend does */
	emit(c, "set border lw 0.8\nset samples 2\nunset clip points\n"
		"set errorbars 1\n");
	if (fig->title && fig->title[0])
		emit(c, "set multiplot title %s font \",%g\"\n",
			qlabel(c, fig->title, q, sizeof q), 1.2 * lay->font);
	else
		emit(c, "set multiplot\n");
	for (int i = 0; i < fig->rows * fig->cols; i++)
		emit_panel(c, lay, (size_t)i, &index);
	emit(c, "\nunset multiplot\nset output\n");
	return c->failed ? -1 : 0;
}

/* ---- the data file ---- */

/* An error bar's half-length as written: 0 (no bar) when not usable. */
static double error_of(double e)
{
	return isfinite(e) && e > 0 ? e : 0;
}

/* One block per drawable curve: x y, then xerr and yerr when it has
 * them (the columns emit_error_bars reads). */
static int write_panel_data(FILE *f, const mob_panel *p, int panel)
{
	for (size_t i = 0; i < p->ncurves; i++) {
		const mob_curve *cv = &p->curves[i];
		if (!curve_drawable(p, cv))
			continue;
		fprintf(f, "# panel %d curve %zu\n", panel, i + 1);
		for (size_t j = 0; j < cv->n; j++) {
			double x = cv->x[j], y = cv->y[j];
			if (!isfinite(x) || !isfinite(y)
			    || (p->x.scale == MOB_AXIS_LOG && x <= 0)
			    || (p->y.scale == MOB_AXIS_LOG && y <= 0)) {
				fputc('\n', f);
				continue;
			}
			fprintf(f, "%.10g %.10g", x, y);
			if (cv->xerr)
				fprintf(f, " %.10g", error_of(cv->xerr[j]));
			if (cv->yerr)
				fprintf(f, " %.10g", error_of(cv->yerr[j]));
			fputc('\n', f);
		}
		fputs("\n\n", f);
	}
	return ferror(f) ? -1 : 0;
}

/* Closes a file written through stdio: 0, or the errno of a failed write
 * (failed is nonzero when the writer already saw one). */
static int close_written(FILE *f, int failed)
{
	int e = failed || ferror(f) ? (errno ? errno : EIO) : 0;
	if (fclose(f) != 0 && !e)
		e = errno ? errno : EIO;
	return e;
}

/* The error for the .gp or .dat beside the output, by its final name
 * (the temporary's is of no use to the reader); 0 when e is 0. */
static int written(const gp_ctx *c, const char *suffix, int e,
	mob_render_error *err)
{
	return e ? mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
		"cannot write '%s%s%s': %s", c->dir,
		c->stem, suffix, strerror(e)) : 0;
}

/* Blocks in the order emit_plot numbers them (panels, each then its inset). */
static int write_data(const gp_ctx *c, const mob_figure *fig,
	mob_render_error *err)
{
	char p[PATH_MAX + NAME_MAX + 2];
	dir_file(c, c->tmp_dat, p, sizeof p);
	FILE *f = fopen(p, "w");
	if (!f)
		return written(c, ".dat", errno, err);
	int st = 0;
	for (int i = 0; st == 0 && i < fig->rows * fig->cols; i++) {
		st = write_panel_data(f, &fig->panels[i], i + 1);
		if (st == 0 && fig->panels[i].inset)
			st = write_panel_data(f, fig->panels[i].inset, i + 1);
	}
	return written(c, ".dat", close_written(f, st), err);
}

/* ---- the backend entries ---- */

static int gp_open(mob_device *dev, const char *path, mob_render_format fmt,
	double w, double h, double s, mob_render_error *err)
{
	gp_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return mob_render_fail(err, "out of memory");
	c->fmt = fmt;
	c->w = w;
	c->h = h;
	c->s = s;
	if (mob_backend_cairo.open(&c->measure, NULL, fmt, w, h, s, err)) {
		free(c);
		return -1;
	}
	c->measure.be = &mob_backend_cairo;
	char real[PATH_MAX];
	if (path) {
		path = mob_atomic_follow(path, real); /* write beside a link's target */
		const char *slash = strrchr(path, '/');
		const char *base = slash ? slash + 1 : path;
		const char *dot = strrchr(base, '.');
		if ((size_t)(base - path) >= sizeof c->dir || strlen(base) > NAME_MAX
		    || !dot || dot == base) {
			mob_backend_cairo.close(&c->measure, 0, err);
			free(c);
			return mob_render_fail(err, "output '%s': need a file name with "
				"an extension", path);
		}
		snprintf(c->dir, sizeof c->dir, "%.*s", (int)(base - path), path);
		snprintf(c->base, sizeof c->base, "%s", base);
		snprintf(c->stem, sizeof c->stem, "%.*s", (int)(dot - base), base);
	}
	dev->ctx = c;
	return 0;
}

static void discard(gp_ctx *c)
{
	if (c->gp)
		fclose(c->gp);
	c->gp = NULL;
	remove_file(c, c->tmp_gp);
	remove_file(c, c->tmp_dat);
	remove_file(c, c->tmp_out);
	remove_tmp_dir(c);
}

static int gp_close(mob_device *dev, int commit, mob_render_error *err)
{
	gp_ctx *c = dev->ctx;
	(void)commit;
	(void)err;
	discard(c);
	mob_backend_cairo.close(&c->measure, 0, err);
	free(c);
	dev->ctx = NULL;
	return 0;
}

/* Labels measured as gnuplot's cairo terminals will draw them. */
static int gp_text_extent(mob_device *dev, const char *markup, double size,
	double *w, double *h)
{
	gp_ctx *c = dev->ctx;
	return c->measure.be->text_extent(&c->measure, markup, size, w, h);
}

/* The setup passed with -e: where gnuplot writes and reads. */
static int setup_line(const gp_ctx *c, char *out, size_t n,
	mob_render_error *err)
{
	char a[NAME_MAX * 4 + 8], b[NAME_MAX * 8 + 16], dat[NAME_MAX + 8];
	snprintf(dat, sizeof dat, "%s%s", c->tmp_dir[0] ? "../" : "", c->tmp_dat);
	if (mob_markup_gnuplot_quote(c->fmt == MOB_FORMAT_TEX ? c->base : c->tmp_out,
		    a, sizeof a, err)
	    || mob_markup_gnuplot_quote(dat, b, sizeof b, err))
		return -1;
	if (snprintf(out, n, "outfile=%s; datafile=%s", a, b) >= (int)n)
		return mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
			"output name '%s' is too long", c->base);
	return 0;
}

/* Whether a file gnuplot wrote ends as a whole file of its format does:
 * gnuplot may exit 0 having written part of it (a full disk). */
static int ends_with(const char *path, const char *tail, size_t tlen)
{
	char buf[64];
	FILE *f = fopen(path, "rb");
	if (!f)
		return 0;
	long size = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
	size_t n = 0;
	if (size > 0 && fseek(f, size > (long)sizeof buf ? size - (long)sizeof buf
		    : 0, SEEK_SET) == 0)
		n = fread(buf, 1, sizeof buf, f);
	fclose(f);
	while (n > 0 && (buf[n - 1] == '\n' || buf[n - 1] == '\r'
		    || buf[n - 1] == ' '))
		n--; /* trailing white space */
	return n >= tlen && memcmp(buf + n - tlen, tail, tlen) == 0;
}

static int check_complete(const gp_ctx *c, const char *name,
	mob_render_format fmt, mob_render_error *err)
{
	static const char png_end[] = "IEND\xae\x42\x60\x82";
	char p[PATH_MAX + 2 * NAME_MAX + 16];
	int ok;
	dir_file(c, name, p, sizeof p);
	switch (fmt) {
	case MOB_FORMAT_PNG: ok = ends_with(p, png_end, 8); break;
	case MOB_FORMAT_PDF: ok = ends_with(p, "%%EOF", 5); break;
	case MOB_FORMAT_SVG: ok = ends_with(p, "</svg>", 6); break;
	default: ok = ends_with(p, "\\endgroup", 9); break;
	}
	return ok ? 0 : mob_render_fail_as(err, MOB_RENDER_ERR_FILE,
		"gnuplot ended without finishing "
		"'%s%s' (the file it wrote is cut short or missing)", c->dir, c->base);
}

/* Moves cairolatex's FILE.pdf, then FILE.tex, out of the temporary
 * directory (the .tex last: it is what a document includes). */
static int commit_tex(gp_ctx *c, mob_render_error *err)
{
	char pdf[NAME_MAX + 8], tmp[2 * NAME_MAX + 16];
	snprintf(pdf, sizeof pdf, "%s.pdf", c->stem);
	in_tmp_dir(c, pdf, tmp, sizeof tmp);
	if (rename_into_place(c, tmp, pdf, err))
		return -1;
	in_tmp_dir(c, c->base, tmp, sizeof tmp);
	if (rename_into_place(c, tmp, c->base, err)) {
		char p[PATH_MAX + 2 * NAME_MAX + 16];
		dir_file(c, pdf, p, sizeof p);
		unlink(p);
		return -1;
	}
	return 0;
}

static int gp_figure(mob_device *dev, const mob_figure *fig,
	const mob_layout *lay, mob_render_error *err)
{
	gp_ctx *c = dev->ctx;
	char prog[PATH_MAX], setup[8 * NAME_MAX + 64], p[PATH_MAX + NAME_MAX + 2];
	char gp_name[NAME_MAX + 8], dat_name[NAME_MAX + 8];
	if (find_gnuplot(prog, sizeof prog))
		return mob_render_fail(err, "gnuplot not found on PATH: install the "
			"package gnuplot-nox (apt-get install gnuplot-nox), or use "
			"backend=cairo");
	if ((c->fmt != MOB_FORMAT_TEX && make_temp(c, "", c->tmp_out, err))
	    || (c->fmt == MOB_FORMAT_TEX && make_temp_dir(c, err))
	    || make_temp(c, ".gp", c->tmp_gp, err)
	    || make_temp(c, ".dat", c->tmp_dat, err)
	    || write_data(c, fig, err) || setup_line(c, setup, sizeof setup, err))
		return -1;
	dir_file(c, c->tmp_gp, p, sizeof p);
	c->gp = fopen(p, "w");
	if (!c->gp)
		return written(c, ".gp", errno, err);
	int st = write_script(c, fig, lay);
	FILE *gp = c->gp;
	c->gp = NULL;
	if (written(c, ".gp", close_written(gp, st), err))
		return -1;
	if (run_gnuplot(c, prog, setup, dev->cancel, err))
		return -1;
	if (c->fmt == MOB_FORMAT_TEX) {
		char tex[2 * NAME_MAX + 16], pdf[2 * NAME_MAX + 16];
		in_tmp_dir(c, c->base, tex, sizeof tex);
		snprintf(pdf, sizeof pdf, "%s/%s.pdf", c->tmp_dir, c->stem);
		if (check_complete(c, tex, MOB_FORMAT_TEX, err)
		    || check_complete(c, pdf, MOB_FORMAT_PDF, err))
			return -1;
	} else if (check_complete(c, c->tmp_out, c->fmt, err)) {
		return -1;
	}
	snprintf(gp_name, sizeof gp_name, "%s.gp", c->stem);
	snprintf(dat_name, sizeof dat_name, "%s.dat", c->stem);
	return (c->fmt == MOB_FORMAT_TEX ? commit_tex(c, err)
		: rename_into_place(c, c->tmp_out, c->base, err))
		|| rename_into_place(c, c->tmp_dat, dat_name, err)
		|| rename_into_place(c, c->tmp_gp, gp_name, err) ? -1 : 0;
}

const mob_backend mob_backend_gnuplot = {
	.name = "gnuplot",
	.caps = MOB_CAP_PNG | MOB_CAP_PDF | MOB_CAP_SVG | MOB_CAP_TEX
		| MOB_CAP_ROTATE | MOB_CAP_MEASURE | MOB_CAP_FIGURE,
	.open = gp_open,
	.close = gp_close,
	.text_extent = gp_text_extent,
	.figure = gp_figure,
};
