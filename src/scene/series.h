/* series.h - the evaluator: turns a request (quantity, direction, model,
 * range) into rows of numbers, computing only the columns of that request,
 * in chunks spread over the cores, streaming to a sink so that a table of
 * a million rows runs in constant memory. */
#ifndef MOB_SERIES_H
#define MOB_SERIES_H

#include <signal.h>
#include <stddef.h>
#include "model.h"

/* The quantities; quantity.h has a row for each. */
typedef enum mob_quantity {
	MOB_Q_MOBILITY, MOB_Q_MSD, MOB_Q_VACF, MOB_Q_PSD, MOB_Q_TD,
	MOB_Q_MINALPHA, MOB_Q_FRICTION, MOB_Q_WALL,
	MOB_Q_ROTATION, MOB_Q_COUPLING,
	MOB_Q_MSAD, MOB_Q_RVACF,
	MOB_Q_COUNT_
} mob_quantity;

/* What the range variable of a table is. */
typedef enum mob_xaxis {
	MOB_AX_F, MOB_AX_OMEGA, MOB_AX_BETA, MOB_AX_BETAB, MOB_AX_T,
	MOB_AX_Z0,  /* the centre-to-wall distance, m */
	MOB_AX_NONE
} mob_xaxis;

/* A range A..B with n points, log-spaced unless lin; n = 1 is one value.
 * When x is not NULL the points are exactly x[0..n) (at=FILE: a data
 * file's column, borrowed from whoever read it), and lo, hi are their
 * least and greatest. */
typedef struct mob_range {
	double lo, hi;
	long n;
	int lin;
	const double *x;
} mob_range;

double mob_range_at(const mob_range *r, long i);

typedef struct mob_request {
	mob_quantity q;
	mob_dir dir;
	mob_model_kind model;
	mob_bending_kind bending;
	mob_xaxis axis;
	mob_range range;
	double K;                   /* psd: trap stiffness */
	const mob_param_desc *scan; /* non-NULL: scan this parameter over range */
	/* a figure that reads no part's column (part=total; y= not a
	 * part's): the rows leave the part columns NaN where each part costs
	 * work of its own (vacf at order=exact: a table per part).  0 in a
	 * table, which keeps its columns. */
	int no_parts;
	/* the same for the wall column (a figure without ref=wall, verify):
	 * msd_wall at order=exact with inertia stays NaN instead of the
	 * wall's own table */
	int no_wall;
	/* order=exact: the solver's projections kept across the rows, set
	 * by mob_series_run (or bench) for the run and freed after it; not
	 * part of what the request asks (NULL elsewhere) */
	mob_exact_cache *exact;
} mob_request;

#define MOB_MAX_COLUMNS 20

/* Column names and units of a request's table, in order (units may be
 * NULL); returns the count. */
int mob_series_columns(const mob_request *rq, const char **names,
		       const char **units);

/* Index of the column called name in a request's table, or -1. */
int mob_series_column(const mob_request *rq, const char *name);

/* GSL_EDOM with a message when p has a tension (or rq scans it) and rq
 * asks for what has none: model=unsteady or bending=fit (tension.h). */
int mob_series_check_tension(const mob_params *p, const mob_request *rq,
			     char *msg, size_t n);
/* The same for surface viscosity (etas, etaa; viscous.h): model=unsteady,
 * order=3|5, tension, rotation and coupling have none. */
int mob_series_check_viscous(const mob_params *p, const mob_request *rq,
			     char *msg, size_t n);

/* Checks what rows cannot: the quantity's range check (psd: no overflow
 * with K = 0; GSL_EOVRFLW), and that the mobility the request evaluates
 * has a positive real part (guard.h; GSL_EDOM).  GSL_SUCCESS, or the
 * status with a message naming the cause in msg.  Every consumer of a
 * request calls it before the rows: tables, scans and figures. */
int mob_series_check(const mob_params *p, const mob_request *rq, char *msg,
		     size_t n);

/* Receives one row (ncol values); returns nonzero to stop (e.g. a write
 * error).  Rows arrive in order. */
typedef int (*mob_row_sink)(const double *row, int ncol, void *ctx);

/* Why a row failed: its index and the theory's GSL status. */
typedef struct mob_series_failure {
	long row;
	double x;
	int status;
} mob_series_failure;

/* Evaluates every row and passes it to sink.  Returns GSL_SUCCESS, the
 * theory's status (with *fail filled), GSL_EINTR-like -1 when *cancel
 * became nonzero, or the sink's nonzero value.  *max_err receives the
 * largest err column seen (for `time on`). */
int mob_series_run(const mob_params *p, const mob_request *rq,
		   mob_row_sink sink, void *ctx,
		   volatile sig_atomic_t *cancel,
		   void (*progress)(long done, long total, void *ctx),
		   mob_series_failure *fail, double *max_err);

/* Whether each row of rq is slow (~0.05 s or more: order=exact with
 * fluid inertia solves with projections of its own per frequency, a
 * scan searches per row): run then reports progress every
 * MOB_SERIES_SLOW_CHUNK rows rather than every 1024, and the shell shows
 * it for a table of any length. */
#define MOB_SERIES_SLOW_CHUNK 8
int mob_series_slow_rows(const mob_request *rq);

/* One row (used by run, verify and bench). */
int mob_series_row(const mob_params *p, const mob_request *rq, double x,
		   double *row);

#endif
