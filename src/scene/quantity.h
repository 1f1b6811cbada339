/* quantity.h - the quantity table: one row per quantity a table, a scan,
 * a figure or `verify` can show.  Everything the program knows about a
 * quantity is written here once: its command name, its x axis keys and
 * default range, its columns with units, the function that computes a
 * row, which options it takes, how a figure draws it, how bench times
 * it.  The shell's parsing, help, man page and completion, the evaluator,
 * the scene, verify and bench iterate it; a new quantity is its kernel
 * and one row. */
#ifndef MOB_QUANTITY_H
#define MOB_QUANTITY_H

#include "series.h"

/* A range key a quantity accepts (the first of a row is its default). */
typedef struct mob_axis_key {
	const char *key;     /* "f" */
	mob_xaxis axis;
	mob_dim dim;         /* what the value is typed in */
	const char *label;   /* x label of a figure, markup: "f (Hz)" */
} mob_axis_key;

/* One column of a quantity's table, and how a figure draws it as y
 * (plot QUANTITY DIR y=COLUMN). */
typedef struct mob_column {
	const char *name;    /* "msd" */
	const char *unit;    /* "m^2"; "1" for a pure number */
	const char *label;   /* y label, markup: for par (and perp) ... */
	const char *label_perp; /* ... for perp when it differs, or NULL */
	int logy;            /* drawn on a log y axis */
} mob_column;

/* Options a quantity takes besides its range (bits). */
enum {
	MOB_QOPT_RANGE = 1,    /* a range key, n=, lin/log */
	MOB_QOPT_MODEL = 2,    /* model=steady|unsteady */
	MOB_QOPT_BENDING = 4,  /* bending=exact|fit */
	MOB_QOPT_K = 8,        /* K= trap stiffness */
	MOB_QOPT_PARTS = 16,   /* figures: part=shear,bending,total */
	MOB_QOPT_COMPONENTS = 32, /* figures: component=re,im */
	MOB_QOPT_INSET = 64,   /* figures: inset=alpha (its alpha column) */
	MOB_QOPT_WALL_LIMIT = 128, /* figures: ref=wall is the constant
	                           * hard-wall value (no wall column) */
	MOB_QOPT_ORDER = 256,     /* order=1|3|5 in R/z0 (order.h) */
	MOB_QOPT_EXACT = 512,     /* and order=exact (exact.h) */
	MOB_QOPT_EXACT_UNSTEADY = 1024 /* order=exact also with model=unsteady
	                                  * (exact_unsteady.h) */
};

/* Where a quantity may be used (bits). */
enum {
	MOB_QUSE_TABLE = 1,   /* a command of its own */
	MOB_QUSE_SCAN = 2,    /* scan QUANTITY DIR KEY=A..B */
	MOB_QUSE_PLOT = 4,    /* plot/panel QUANTITY */
	MOB_QUSE_VERIFY = 8   /* verify QUANTITY */
};

typedef int (*mob_row_fn)(const mob_params *p, const mob_request *rq,
			  double x, double *row);

/* A reference row (refrows.h): the row recomputed from the raw
 * parameters in Arb, and per column how verify holds the fast row. */
typedef int (*mob_ref_row_fn)(const mob_params *p, const mob_request *rq,
			      double x, double *ref, double *est);

/* ref=wall:exact: the plotted column's value at the exact hard wall of
 * the steady theory (Brenner, O'Neill: wall_exact.h) for set p. */
typedef int (*mob_wall_exact_fn)(const mob_params *p, mob_dir dir,
				 double *y);
/* Directions a bench entry times together, per point (bits). */
enum { MOB_BENCH_PAR = 1 << MOB_PAR, MOB_BENCH_PERP = 1 << MOB_PERP };

/* One line of `bench` (bench.h): the quantity's row function timed over a
 * log range of its first axis key, and its error measured against the
 * row's ref_row on a sample of the same range. */
typedef struct mob_bench_entry {
	const char *name;     /* bench's name for it: "msd_perp_fit" */
	unsigned dirs;        /* MOB_BENCH_* */
	mob_model_kind model;
	mob_bending_kind bending;
	double lo, hi;        /* the range, in the first axis key's unit */
	long points;          /* timed points at scale 1 */
	long samples;         /* points compared with ref_row */
	double z0_over_R;     /* the line's z0/R; 0: the default set's */
} mob_bench_entry;

typedef struct mob_quantity_desc {
	mob_quantity q;
	const char *name;          /* the command */
	const char *summary;       /* one line for help */
	const char *example;
	const mob_axis_key *axes;  /* NULL-key terminated; empty: no range */
	mob_range def;             /* default range */
	const mob_column *cols;    /* NULL-name terminated */
	mob_row_fn row;
	unsigned options;          /* MOB_QOPT_* */
	unsigned uses;             /* MOB_QUSE_* */
	int needs_positive_mobility; /* refused where first order fails */
	/* figures */
	const char *ycol;          /* the column a plot draws */
	const char *ylabel_par, *ylabel_perp; /* markup */
	int logy;
	const char *bulk_col, *wall_col; /* ref=bulk / ref=wall columns */
	mob_ref_row_fn ref_row;    /* verify's reference (NULL: none) */
	mob_wall_exact_fn wall_exact; /* ref=wall:exact (NULL: none) */
	int def_in_R;              /* def's range is in units of the set's R */
	double min_in_R;           /* the range starts at or above this many
				      R (0: any) */
	/* bench's entries, NULL-name terminated (NULL: not benched; needs
	 * ref_row and a range) */
	const mob_bench_entry *bench;
	/* refuses, before the first row, a range where the quantity
	 * overflows a double, naming the range that works (NULL: none) */
	int (*range_check)(const mob_params *p, const mob_request *rq,
			   char *msg, size_t n);
	/* the column the references (ref=) are values of, when that is
	 * not ycol: the mobility's hard-wall limit is real (NULL: ycol) */
	const char *ref_ycol;
	/* takes no DIR word: one component only (coupling; the request's
	 * dir is MOB_PAR) */
	int no_dir;
	/* why the quantity has no tension, for the refusal (NULL: it has) */
	const char *no_tension;
	/* why it has no surface viscosity (viscous.h), for the refusal
	 * (NULL: it has) */
	const char *no_viscosity;
} mob_quantity_desc;

/* The rows (n of them, in the order of mob_quantity). */
const mob_quantity_desc *mob_quantity_table(int *n);
const mob_quantity_desc *mob_quantity_of(mob_quantity q);
/* By command name (NULL when none). */
const mob_quantity_desc *mob_quantity_find(const char *name);
/* The names of the quantities with all bits of use, ", "-separated. */
void mob_quantity_names(unsigned use, char *buf, size_t n);
/* The column of qd named name[0..len), or NULL. */
const mob_column *mob_quantity_column(const mob_quantity_desc *qd,
				      const char *name, size_t len);
/* Whether a column called name is a membrane part's (NAME.re, NAME.im,
 * NAME.scaled of a part of parts.h). */
int mob_quantity_is_part_column(const char *name);
/* qd's column names joined by sep into buf. */
void mob_quantity_column_names(const mob_quantity_desc *qd, const char *sep,
			       char *buf, size_t n);
/* The column qd's references (ref=bulk, wall, wall:exact) go with. */
const char *mob_quantity_ref_column(const mob_quantity_desc *qd);
/* The y label of column c for direction dir (markup). */
const char *mob_column_label(const mob_column *c, mob_dir dir);
/* The axis key of q for axis (NULL when q has no such axis). */
const mob_axis_key *mob_quantity_axis(const mob_quantity_desc *qd,
				      mob_xaxis axis);

#endif
