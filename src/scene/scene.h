/* scene.h - figures of the theory: what each panel shows (quantity,
 * direction, sets, references, inset) turned into series and then into a
 * render-layer figure.  The evaluator computes only the series a panel
 * shows, each once per render (a panel's curve and its inset share the
 * rows of one series), and counts the points it evaluated.  A curve is
 * evaluated at no more points than its figure resolves (4 per horizontal
 * pixel of a panel's cell; the stats' note says so when n was larger). */
#ifndef MOB_SCENE_H
#define MOB_SCENE_H

#include <signal.h>
#include <stddef.h>
#include "series.h"

#define MOB_SCENE_MAX_SETS 8
#define MOB_SCENE_MAX_PANELS 9
#define MOB_SCENE_MAX_DATA 48 /* data curves of a panel (groups of by=):
				 bench's table has a group per line, 26 */

/* Mobility parts and components a panel shows (bits). */
enum {
	MOB_SHOW_SHEAR = 1, MOB_SHOW_BENDING = 2, MOB_SHOW_TOTAL = 4,
	MOB_SHOW_RE = 8, MOB_SHOW_IM = 16
};

typedef struct mob_plot_spec {
	mob_request rq;
	int nsets;
	mob_params sets[MOB_SCENE_MAX_SETS];
	char set_names[MOB_SCENE_MAX_SETS][32];
	char set_labels[MOB_SCENE_MAX_SETS][64]; /* legend entries (markup) */
	int ref_bulk, ref_wall;
	int ref_wall_exact;        /* the exact steady hard wall (wall_exact.h) */
	int inset_alpha;           /* msd: the local exponent in an inset */
	int inset_corner;          /* a mob_inset_pos: 0 where no curve is */
	unsigned show;             /* mobility: MOB_SHOW_* bits */
	char ycol[24];             /* y=: the one column drawn, or "" for
	                            * the quantity's own curves */
	char title[160], xlabel[160], ylabel[160], label[16];
	char x_unit[16];           /* x divided by this scale ("T_s"), or "" */
	char x_scan_unit[24];      /* a scan's x unit (markup: "k_BT"), or "" */
	int has_xrange, has_yrange;
	double xrange[2], yrange[2];
	int legend;                /* a mob_legend_pos; AUTO draws a legend
	                            * only when it has two entries or more */
	int legend_on;             /* legend=on or a corner: even for one */
	double x_scale;            /* divide x by this (z0 in units of R) */
	int nmodels, nbendings;    /* models=/bendings= lists: one curve each */
	int models[2], bendings[2];
	int ndirs, dirs[2];        /* dirs= list (mob_dir): one curve each */
	int xscale, yscale;        /* 0 by quantity, 1 linear, 2 log */
	/* measured or simulated points drawn as markers (borrowed arrays),
	 * one curve per group of the data file */
	int ndata;
	const double *data_x[MOB_SCENE_MAX_DATA], *data_y[MOB_SCENE_MAX_DATA];
	/* their error bars' half-lengths, or NULL (using=X:Y:YERR) */
	const double *data_xerr[MOB_SCENE_MAX_DATA], *data_yerr[MOB_SCENE_MAX_DATA];
	size_t data_n[MOB_SCENE_MAX_DATA];
	char data_title[MOB_SCENE_MAX_DATA][48];
	char data_lines[64];       /* lines=: groups drawn as lines */
	int data_line[MOB_SCENE_MAX_DATA]; /* group drawn as a line */
	int data_only;             /* a panel of data alone, no theory */
	/* power-law guides y = y0 (x/x0)^slope, drawn dashed grey-free */
	int nguides;
	double guide[4][3];        /* slope, x0, y0 */
	char guide_label[4][48];   /* legend entry markup, "" for the default */
} mob_plot_spec;

typedef struct mob_scene {
	int rows, cols;
	int npanels;               /* filled row by row */
	mob_plot_spec panel[MOB_SCENE_MAX_PANELS];
	double width, height;      /* 0: default */
	int inches;                /* size in inches (else pixels) */
	double dpi;
	char title[160];
} mob_scene;

/* Why a render failed (the shell's exit status follows it). */
typedef enum mob_scene_failure {
	MOB_SCENE_FAIL_REQUEST = 0, /* the figure cannot be drawn as asked */
	MOB_SCENE_FAIL_FILE,        /* a file could not be written or read */
	MOB_SCENE_FAIL_COMPUTATION, /* the theory could not compute a point */
	MOB_SCENE_FAIL_INTERRUPTED
} mob_scene_failure;

/* Points evaluated by the last render, per quantity. */
typedef struct mob_scene_stats {
	long points[MOB_Q_COUNT_];
	long series;               /* distinct series computed */
	long reused;               /* series served from the render's cache */
	char note[256];            /* the scene's and the renderer's
	                            * warnings ("; " between), or "" */
	mob_scene_failure failure; /* when the render failed: why */
} mob_scene_stats;

void mob_scene_init(mob_scene *sc);

/* Computes and renders; 0, or -1 with msg set (the theory's or the
 * renderer's reason).  backend: "cairo" (default) or "gnuplot". */
int mob_scene_render(const mob_scene *sc, const char *path,
		     const char *backend, volatile sig_atomic_t *cancel,
		     mob_scene_stats *stats, char *msg, size_t msglen);

#endif
