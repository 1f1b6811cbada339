/* quantity.c - the quantity table (quantity.h) and the row of each. */
#include <assert.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <threads.h>
#include <gsl/gsl_errno.h>
#include "exact_unsteady.h"
#include "derived.h"
#include "friction.h"
#include "quantity.h"
#include "refrows.h"
#include "rotation.h"
#include "rotation_td.h"
#include "wall_exact.h"
#include "wall_unsteady.h"

static double omega_of(const mob_params *p, mob_xaxis axis, double x)
{
	switch (axis) {
	case MOB_AX_OMEGA: return x;
	case MOB_AX_BETA: return mob_omega_from_beta(p, x);
	case MOB_AX_BETAB: return mob_omega_from_beta_b(p, x);
	default: return 2 * M_PI * x;
	}
}

/* ---- the parts' columns ------------------------------------------------- */

/* The mobility and vacf tables have columns per membrane part, generated
 * from the part table (parts.h) at first use, so that a new part is a row
 * there and nothing here: NAME.re, NAME.im between sigma and total.re of
 * mobility, NAME.scaled at the end of vacf.  The parts with columns are
 * the union of both directions' parts by name, in table order (par's,
 * then perp's own); a part absent from a direction has 0 there.  Built
 * once (call_once: rows run in OpenMP threads) and constant after. */
#define MOBILITY_FIXED_COLS 11  /* mobility_head and _tail (checked there) */
#define VACF_FIXED_COLS 4       /* vacf_head */

typedef struct part_columns {
	int n;                          /* parts with columns */
	const mob_part *part[MOB_MAX_PARTS]; /* the first row of each name */
	int slot[2][MOB_MAX_PARTS];     /* [dir][i]: part i's place among them */
	int mobility_first, vacf_first; /* the first part column's index */
	/* the tables, with their end marks */
	mob_column mobility_cols[MOBILITY_FIXED_COLS + 2 * MOB_MAX_PARTS + 1];
	mob_column vacf_cols[VACF_FIXED_COLS + MOB_MAX_PARTS + 1];
	/* the generated names and labels: five columns per part of at most
	 * ~100 characters each */
	char text[MOB_MAX_PARTS * 5 * 128];
	size_t text_used;
} part_columns;

static part_columns built;
static once_flag built_once = ONCE_FLAG_INIT;

/* The place of part among built's parts, added there when its name is
 * new. */
static int part_slot(const mob_part *part)
{
	for (int k = 0; k < built.n; k++)
		if (!strcmp(built.part[k]->name, part->name))
			return k;
	assert(built.n < MOB_MAX_PARTS); /* the tables' room */
	built.part[built.n] = part;
	return built.n++;
}

/* Each direction's parts placed among built's (built.n, built.slot). */
static void layout_build(void)
{
	for (int d = 0; d < 2; d++) {
		int n;
		const mob_part *parts = mob_parts((mob_dir)d, &n);

		for (int i = 0; i < n; i++)
			built.slot[d][i] = part_slot(&parts[i]);
	}
}

static void columns_build(void);

static void parts_columns_once(void)
{
	layout_build();
	columns_build();
}

static void parts_columns_ready(void)
{
	call_once(&built_once, parts_columns_once);
}

/* ---- rows ---------------------------------------------------------------- */

static int mobility_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	double omega = omega_of(p, rq->axis, x);
	int first = built.mobility_first, tail = first + 2 * built.n;
	mob_mobility m;
	int status = mob_model_mobility_cached(p, rq->dir, omega, rq->model,
					       rq->exact, &m);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = m.beta;
	row[3] = m.beta_b;
	row[4] = m.sigma;
	for (int c = first; c < tail; c++)
		row[c] = 0;
	for (int i = 0; i < m.nparts; i++) {	/* NAME.re, NAME.im */
		int c = first + 2 * built.slot[rq->dir][i];

		row[c] = creal(m.part[i].val);
		row[c + 1] = cimag(m.part[i].val);
	}
	row[tail] = creal(m.total.val);		/* total.re */
	row[tail + 1] = cimag(m.total.val);
	row[tail + 2] = creal(m.bulk);
	row[tail + 3] = cimag(m.bulk);
	row[tail + 4] = fmax(m.total.err_re, m.total.err_im);
	row[tail + 5] = m.beta_t;
	return GSL_SUCCESS;
}

static int msd_row(const mob_params *p, const mob_request *rq, double t,
		   double *row)
{
	mob_msd m;
	int status = mob_model_msd_cached(p, rq->dir, t, rq->bending, rq->model,
					  rq->exact, &m);

	if (status)
		return status;
	row[0] = t;
	row[1] = m.msd;
	row[2] = m.delta.val;
	row[3] = m.alpha.val;
	row[4] = m.msd_bulk;
	row[5] = m.msd_wall;
	row[6] = m.err;
	/* the wall with inertia: first order's (wall_unsteady.h); at
	 * order=exact the wall's own exact MSD (a table of its own; NaN when
	 * the request does not read it) */
	if (mob_model_has_inertia(rq->model) && mob_model_is_exact(rq->model))
		row[5] = rq->no_wall ? NAN
				     : mob_model_exact_wall_msd(p, rq->dir, t,
								rq->model,
								rq->exact);
	else if (mob_model_has_inertia(rq->model))
		return mob_wall_unsteady_msd(p, rq->dir, t, m.msd_bulk,
					     &row[5], &(double){ 0 });
	return GSL_SUCCESS;
}

static int vacf_row(const mob_params *p, const mob_request *rq, double t,
		    double *row)
{
	mob_vacf v;
	int status = mob_model_vacf_cached_with(p, rq->dir, t, rq->bending,
						rq->model, rq->exact,
						!rq->no_parts, &v);

	if (status)
		return status;
	row[0] = t;
	row[1] = v.phi.val;
	row[2] = v.scaled;
	row[3] = v.phi.err;
	/* 0 for a part the direction lacks; NaN for parts left out */
	for (int k = 0; k < built.n; k++)
		row[built.vacf_first + k] = v.nparts ? 0 : NAN;
	for (int i = 0; i < v.nparts; i++)	/* NAME.scaled */
		row[built.vacf_first + built.slot[rq->dir][i]] =
			v.scaled_part[i];
	return GSL_SUCCESS;
}

static int psd_row(const mob_params *p, const mob_request *rq, double x,
		   double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_psd s;
	int status = mob_model_psd_cached(p, rq->dir, omega, rq->K, rq->model,
					  rq->exact, &s);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = s.psd.val;
	row[2] = s.psd_bulk;
	row[3] = s.psd_wall;
	row[4] = s.psd.err;
	return GSL_SUCCESS;
}

static int td_row(const mob_params *p, const mob_request *rq, double x,
		  double *row)
{
	mob_td_result r;
	/* a scan has a new set per row: its table is the row's own, kept
	 * for the row's search (mob_derived_td), not rebuilt per MSD */
	int status = rq->scan
		? mob_derived_td(p, rq->dir, rq->bending, rq->model, &r)
		: mob_derived_td_cached(p, rq->dir, rq->bending, rq->model,
					rq->exact, &r);

	(void)x;
	if (status)
		return status;
	row[0] = r.td.val;
	row[1] = r.td_bulk;
	row[2] = r.ratio;
	row[3] = r.td.err;
	return GSL_SUCCESS;
}

static int minalpha_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	mob_minalpha r;
	/* a scan's row: as td_row */
	int status = rq->scan
		? mob_derived_minalpha(p, rq->dir, rq->bending, rq->model, &r)
		: mob_derived_minalpha_cached(p, rq->dir, rq->bending,
					      rq->model, rq->exact, &r);

	(void)x;
	if (status)
		return status;
	row[0] = r.alpha.val;
	row[1] = r.t;
	row[2] = r.alpha.err;
	return GSL_SUCCESS;
}

static int friction_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_friction fr;
	int status = mob_friction_at_cached(p, rq->dir, omega, rq->model,
					    rq->exact, &fr);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = creal(fr.gamma.val);
	row[3] = cimag(fr.gamma.val);
	row[4] = fr.wall;
	row[5] = fmax(fr.gamma.err_re, fr.gamma.err_im);
	return GSL_SUCCESS;
}

/* rotation and coupling share one layout: f omega beta betab betat,
 * shear, bending and total (re, im), the hard-wall value and err. */
static int rotation_fill(const mob_params *p, const mob_request *rq,
			 mob_rot_kind kind, double x, double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_rotation r;
	int status = mob_rotation_at(p, kind, omega, &r);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = mob_beta(p, omega);
	row[3] = mob_beta_b(p, omega);
	row[4] = mob_beta_t(p, omega);
	row[5] = creal(r.shear.val);
	row[6] = cimag(r.shear.val);
	row[7] = creal(r.bending.val);
	row[8] = cimag(r.bending.val);
	row[9] = creal(r.total.val);
	row[10] = cimag(r.total.val);
	row[11] = r.wall;
	row[12] = fmax(r.total.err_re, r.total.err_im);
	return GSL_SUCCESS;
}

/* the rotation's axis is the request's direction */
static int rotation_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	return rotation_fill(p, rq, (mob_rot_kind)rq->dir, x, row);
}

static int coupling_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	return rotation_fill(p, rq, MOB_ROT_COUPLING, x, row);
}

/* The rotational MSAD about the request's axis (rotation_td.h): the
 * columns of msd. */
static int msad_row(const mob_params *p, const mob_request *rq, double t,
		    double *row)
{
	mob_rotation_msad m;
	int status = mob_rotation_msad_at(p, (mob_rot_kind)rq->dir, t, &m);

	if (status)
		return status;
	row[0] = t;
	row[1] = m.msad;
	row[2] = m.delta.val;
	row[3] = m.alpha.val;
	row[4] = m.msad_bulk;
	row[5] = m.msad_wall;
	row[6] = m.err;
	return GSL_SUCCESS;
}

/* The angular velocity autocorrelation: t rvacf scaled err, then the
 * parts' scaled. */
static int rvacf_row(const mob_params *p, const mob_request *rq, double t,
		     double *row)
{
	mob_rotation_vacf v;
	int status = mob_rotation_vacf_at(p, (mob_rot_kind)rq->dir, t, &v);

	if (status)
		return status;
	row[0] = t;
	row[1] = v.phi.val;
	row[2] = v.scaled;
	row[3] = v.phi.err;
	row[4] = v.scaled_part[0];
	row[5] = v.scaled_part[1];
	return GSL_SUCCESS;
}

/* The exact steady hard wall against first order at z0 = x (m): z0/R,
 * 1 + c R/z0, the exact mu/mu0 (wall_exact.h) and its err. */
static int wall_row(const mob_params *p, const mob_request *rq, double x,
		    double *row)
{
	mob_params q = *p;
	mob_result mu;
	int status;

	q.z0 = x;
	status = mob_wall_exact_mobility_e(rq->dir, x / p->R, &mu);
	if (status)
		return status;
	row[0] = x;
	row[1] = x / p->R;
	row[2] = mob_wall_mobility(&q, rq->dir);
	row[3] = mu.val;
	row[4] = mu.err;
	return GSL_SUCCESS;
}

/* ref=wall:exact of mobility (the correction mu/mu0 - 1) and of friction
 * (gamma/gamma0 = mu0/mu) at the set's z0/R. */
static int wall_exact_correction(const mob_params *p, mob_dir dir, double *y)
{
	mob_result mu;
	int status = mob_wall_exact_mobility_e(dir, p->z0 / p->R, &mu);

	*y = mu.val - 1;
	return status;
}

static int wall_exact_friction(const mob_params *p, mob_dir dir, double *y)
{
	mob_result mu;
	int status = mob_wall_exact_mobility_e(dir, p->z0 / p->R, &mu);

	*y = 1 / mu.val;
	return status;
}

/* "f = 1.23e+300 Hz", or "omega = ..." when the request's axis is omega.
 * The callers move an edge 0.5 % into the working side first, so that
 * its 3 printed digits lie inside. */
static void freq_text(const mob_request *rq, double omega, char *buf,
		      size_t n)
{
	if (rq->axis == MOB_AX_OMEGA)
		snprintf(buf, n, "omega = %.3g rad/s", omega);
	else
		snprintf(buf, n, "f = %.3g Hz", omega / (2 * M_PI));
}

/* The smaller and the larger end of the request's range (A..B may run
 * downwards). */
static void range_ends(const mob_request *rq, double *lo, double *hi)
{
	*lo = fmin(rq->range.lo, rq->range.hi);
	*hi = fmax(rq->range.lo, rq->range.hi);
}

/* order=exact with model=unsteady reaches sigma <= 10
 * (exact_unsteady.h): 1 with the message when the range's top hi goes
 * beyond. */
static int exact_unsteady_reach(const mob_params *p, const mob_request *rq,
				double hi, char *msg, size_t n)
{
	double c = mob_sigma(p, 1), r = MOB_EXACT_UNSTEADY_SIGMA_MAX / c;
	char edge[64];

	if (!mob_model_is_exact(rq->model) || !mob_model_has_inertia(rq->model) ||
	    !(c > 0 && isfinite(c)) || omega_of(p, rq->axis, hi) <= r * r)
		return 0;
	freq_text(rq, r * r / 1.005, edge, sizeof edge);
	snprintf(msg, n,
		 "order=exact with model=unsteady reaches sigma = z0 (rho omega/eta)^(1/2) <= %g, %s for this set: the range must end there or below (%g asked), or use order=1",
		 (double)MOB_EXACT_UNSTEADY_SIGMA_MAX, edge, hi);
	return 1;
}

/* The dimensionless groups overflow a double at the highest frequencies
 * (f ~ 1e300 Hz, less with extreme parameters): refused there. */
static int freq_range_check(const mob_params *p, const mob_request *rq,
			    char *msg, size_t n)
{
	double highest = mob_model_highest_omega(p, rq->model), lo, hi;
	char edge[64];

	range_ends(rq, &lo, &hi);
	if (exact_unsteady_reach(p, rq, hi, msg, n))
		return GSL_EOVRFLW;
	if (omega_of(p, rq->axis, hi) <= highest)
		return GSL_SUCCESS;
	freq_text(rq, highest / 1.005, edge, sizeof edge);
	snprintf(msg, n,
		 "omega or the groups beta, beta_t, beta_b (and sigma) overflow a double above %s: the range must end there or below (%g asked)",
		 edge, hi);
	return GSL_EOVRFLW;
}

/* With K = 0 the psd grows as 1/f^2 and overflows a double at the
 * lowest frequencies: refused there, with the frequency where it stops;
 * and the groups' edge at the highest. */
static int psd_range_check(const mob_params *p, const mob_request *rq,
			   char *msg, size_t n)
{
	double lowest = mob_model_psd_lowest_omega(p, rq->K), lo, hi;
	char edge[64];

	range_ends(rq, &lo, &hi);
	if (omega_of(p, rq->axis, lo) < lowest) {
		freq_text(rq, lowest * 1.005, edge, sizeof edge);
		snprintf(msg, n,
			 "with K = 0 the spectrum 2 kB T Re(mu)/omega^2 overflows a double below %s: the range must start there or above (%g asked), or K > 0",
			 edge, lo);
		return GSL_EOVRFLW;
	}
	return freq_range_check(p, rq, msg, n);
}

/* The MSD ~ 2 D0 t overflows a double at the longest times; the unsteady
 * model without a ballistic limit stops at its shortest (model.h). */
static int msd_range_check(const mob_params *p, const mob_request *rq,
			   char *msg, size_t n)
{
	double longest = mob_model_longest_t(p), lo, hi;
	double shortest = mob_model_shortest_t(p, rq->model);

	range_ends(rq, &lo, &hi);
	if (lo < shortest) {
		snprintf(msg, n,
			 "model=unsteady computes the msd of this set from t = %.3g s up (with bulk=paper, which has no ballistic limit, or a rigid part, its FDT integral does not converge below): the range must start there or above (%g s asked)",
			 shortest * 1.005, lo);
		return GSL_EDOM;
	}
	if (hi <= longest)
		return GSL_SUCCESS;
	snprintf(msg, n,
		 "the msd 2 D0 t overflows a double above t = %.3g s: the range must end there or below (%g s asked)",
		 longest / 1.005, hi);
	return GSL_EOVRFLW;
}

/* The MSAD ~ 2 D_r t overflows a double at the longest times. */
static int msad_range_check(const mob_params *p, const mob_request *rq,
			    char *msg, size_t n)
{
	double longest = mob_rotation_longest_t(p), lo, hi;

	range_ends(rq, &lo, &hi);
	if (hi <= longest)
		return GSL_SUCCESS;
	snprintf(msg, n,
		 "the msad 2 D_r t overflows a double above t = %.3g s: the range must end there or below (%g s asked)",
		 longest / 1.005, hi);
	return GSL_EOVRFLW;
}

/* ---- the table ----------------------------------------------------------- */

static const mob_axis_key freq_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY, "f (Hz)" },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ, "\\omega (rad/s)" },
	{ "beta", MOB_AX_BETA, MOB_DIM_NONE, "\\beta" },
	{ "betab", MOB_AX_BETAB, MOB_DIM_NONE, "\\beta_b" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key psd_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY, "f (Hz)" },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ, "\\omega (rad/s)" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key time_axes[] = {
	{ "t", MOB_AX_T, MOB_DIM_TIME, "t (s)" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key no_axes[] = { { NULL, 0, 0, NULL } };
/* figures draw z0 in units of R (figures.c sets the x scale) */
static const mob_axis_key z0_axes[] = {
	{ "z0", MOB_AX_Z0, MOB_DIM_LENGTH, "z_0/R" },
	{ NULL, 0, 0, NULL }
};

/* bench's entries: the ranges of the paper's figures and beyond, with
 * points enough for a stable time (a few tenths of a second each). */
#define BOTH_DIRS (MOB_BENCH_PAR | MOB_BENCH_PERP)
static const mob_bench_entry mobility_bench[] = {
	{ "mobility", BOTH_DIRS, MOB_STEADY, MOB_BEND_EXACT, 1e-2, 1e10, 200000, 60, 0 },
	{ "unsteady", MOB_BENCH_PERP, MOB_UNSTEADY, MOB_BEND_EXACT, 1, 1e8, 400, 6, 0 },
	/* order=3, order=5 (order.h): the quadrature of the new terms */
	{ "mobility_order3", BOTH_DIRS, MOB_STEADY_ORDER3, MOB_BEND_EXACT, 1e-2, 1e10, 4000, 20, 0 },
	{ "mobility_order5", BOTH_DIRS, MOB_STEADY_ORDER5, MOB_BEND_EXACT, 1e-2, 1e10, 4000, 20, 0 },
	/* order=exact (exact.h): per frequency the assembly and the Galerkin
	 * solves, the projections built once before the clock (bench.c, as a
	 * table keeps them: series.c), against its reference route; one line
	 * per direction, each against the target of 1 ms per frequency */
	{ "mobility_exact_perp", MOB_BENCH_PERP, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-2, 1e10, 1000, 4, 0 },
	{ "mobility_exact_par", MOB_BENCH_PAR, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-2, 1e10, 400, 4, 0 },
	/* the same near contact, z0 = 1.05 R (degree 49, 458 q nodes), the
	 * slowest set the solver takes at 1e-8 */
	{ "mobility_exact_contact_perp", MOB_BENCH_PERP, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-2, 1e10, 200, 2, 1.05 },
	{ "mobility_exact_contact_par", MOB_BENCH_PAR, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-2, 1e10, 100, 2, 1.05 },
	/* with fluid inertia (exact_unsteady.h): the projections depend on
	 * omega, rebuilt per frequency, up to sigma ~ 8 at the default set;
	 * perp only: par costs 2-3 times more and would double test_bench */
	{ "mobility_exact_unsteady_perp", MOB_BENCH_PERP, MOB_UNSTEADY_EXACT, MOB_BEND_EXACT, 1e2, 5e8, 12, 2, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry msd_bench[] = {
	{ "msd_par", MOB_BENCH_PAR, MOB_STEADY, MOB_BEND_EXACT, 1e-9, 1e2, 20000, 30, 0 },
	{ "msd_perp", MOB_BENCH_PERP, MOB_STEADY, MOB_BEND_EXACT, 1e-9, 1e2, 20000, 30, 0 },
	{ "msd_perp_fit", MOB_BENCH_PERP, MOB_STEADY, MOB_BEND_FIT, 1e-9, 1e2, 200000, 30, 0 },
	/* order=exact: the FDT of the set's table (built before the clock
	 * with the cache), against the reference route at every frequency
	 * (~0.8 s a sample) */
	{ "msd_exact_perp", MOB_BENCH_PERP, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-7, 1, 400, 2, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry vacf_bench[] = {
	{ "vacf_perp", MOB_BENCH_PERP, MOB_STEADY, MOB_BEND_EXACT, 1e-9, 1e2, 20000, 30, 0 },
	{ "vacf_exact_perp", MOB_BENCH_PERP, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-7, 1, 400, 2, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
/* z0 in metres for the default set's R = 100 nm: z0/R from 1.0001 to 1e6 */
static const mob_bench_entry wall_bench[] = {
	{ "wall_exact_perp", MOB_BENCH_PERP, MOB_STEADY, MOB_BEND_EXACT, 1.0001e-7, 1e-1, 4000, 10, 0 },
	{ "wall_exact_par", MOB_BENCH_PAR, MOB_STEADY, MOB_BEND_EXACT, 1.0001e-7, 1e-1, 2000, 10, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry rotation_bench[] = {
	{ "rotation", BOTH_DIRS, MOB_STEADY, MOB_BEND_EXACT, 1e-2, 1e10, 100000, 30, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry coupling_bench[] = {
	{ "coupling", MOB_BENCH_PAR, MOB_STEADY, MOB_BEND_EXACT, 1e-2, 1e10, 100000, 30, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry msad_bench[] = {
	{ "msad", BOTH_DIRS, MOB_STEADY, MOB_BEND_EXACT, 1e-9, 1e2, 20000, 30, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry rvacf_bench[] = {
	{ "rvacf", BOTH_DIRS, MOB_STEADY, MOB_BEND_EXACT, 1e-9, 1e2, 20000, 30, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};
static const mob_bench_entry psd_bench[] = {
	{ "psd", MOB_BENCH_PAR, MOB_STEADY, MOB_BEND_EXACT, 1e-1, 1e7, 200000, 30, 0 },
	/* order=exact: the solver per frequency, as mobility_exact */
	{ "psd_exact", MOB_BENCH_PERP, MOB_STEADY_EXACT, MOB_BEND_EXACT, 1e-1, 1e7, 400, 3, 0 },
	{ NULL, 0, 0, 0, 0, 0, 0, 0, 0 }
};

#define PAR_MU "\\Delta\\mu_\\parallel/\\mu_0"
#define PERP_MU "\\Delta\\mu_\\perp/\\mu_0"
#define MSD_PAR "\\langle x^2\\rangle{} (m^2)"
#define MSD_PERP "\\langle z^2\\rangle{} (m^2)"
#define SCALED_VACF "-\\phi T_s/D_0"
#define PSD "S(\\omega) (m^2 s)"
#define TD "T_D (s)"
#define MIN_ALPHA "min \\alpha"

/* Columns every frequency or time table shares. */
#define COL_F { "f", "Hz", "f (Hz)", NULL, 1 }
#define COL_OMEGA { "omega", "rad/s", "\\omega (rad/s)", NULL, 1 }
#define COL_T { "t", "s", "t (s)", NULL, 1 }
#define COL_END { NULL, NULL, NULL, NULL, 0 }

/* mobility's columns before and after its parts' */
static const mob_column mobility_head[] = {
	COL_F, COL_OMEGA,
	{ "beta", "1", "\\beta", NULL, 1 },
	{ "betab", "1", "\\beta_b", NULL, 1 },
	{ "sigma", "1", "\\sigma", NULL, 1 },
	COL_END
};
static const mob_column mobility_tail[] = {
	{ "total.re", "1", "Re " PAR_MU, "Re " PERP_MU, 0 },
	{ "total.im", "1", "Im " PAR_MU, "Im " PERP_MU, 0 },
	{ "bulk.re", "1", "Re \\mu_0^u/\\mu_0", NULL, 0 },
	{ "bulk.im", "1", "Im \\mu_0^u/\\mu_0", NULL, 0 },
	{ "err", "1", "error of \\Delta\\mu/\\mu_0", NULL, 1 },
	{ "betat", "1", "\\beta_t", NULL, 1 },
	COL_END
};
#define COUNT(a) (sizeof (a) / sizeof (a)[0])
_Static_assert(COUNT(mobility_head) - 1 + COUNT(mobility_tail) - 1 ==
		       MOBILITY_FIXED_COLS, "MOBILITY_FIXED_COLS");
/* a scan's row is the scanned value and a quantity's row (series.c) */
_Static_assert(MOBILITY_FIXED_COLS + 2 * MOB_MAX_PARTS + 1 <= MOB_MAX_COLUMNS,
	       "MOB_MAX_COLUMNS holds a scan of a mobility with MOB_MAX_PARTS parts");
static const mob_column msd_cols[] = {
	COL_T,
	{ "msd", "m^2", MSD_PAR, MSD_PERP, 1 },
	{ "delta", "1", "\\Delta_\\parallel", "\\Delta_\\perp", 0 },
	{ "alpha", "1", "\\alpha", NULL, 0 },
	{ "msd_bulk", "m^2", "\\langle x^2\\rangle{}_{bulk} (m^2)",
	  "\\langle z^2\\rangle{}_{bulk} (m^2)", 1 },
	{ "msd_wall", "m^2", "\\langle x^2\\rangle{}_{wall} (m^2)",
	  "\\langle z^2\\rangle{}_{wall} (m^2)", 1 },
	{ "err", "m^2", "error of the MSD (m^2)", NULL, 1 },
	COL_END
};
/* vacf's columns before its parts' */
static const mob_column vacf_head[] = {
	COL_T,
	{ "vacf", "m^2/s^2", "\\phi_\\parallel (m^2/s^2)",
	  "\\phi_\\perp (m^2/s^2)", 0 }, /* negative for t > 0 */
	{ "scaled", "1", SCALED_VACF, NULL, 1 },
	{ "err", "m^2/s^2", "error of \\phi (m^2/s^2)", NULL, 1 },
	COL_END
};
_Static_assert(COUNT(vacf_head) - 1 == VACF_FIXED_COLS, "VACF_FIXED_COLS");

/* A copy of the formatted text in built.text. */
static const char *column_printf(const char *fmt, ...)
{
	char *out = built.text + built.text_used;
	size_t room = sizeof built.text - built.text_used;
	va_list ap;
	int len;

	va_start(ap, fmt);
	len = vsnprintf(out, room, fmt, ap);
	va_end(ap);
	assert(len >= 0 && (size_t)len < room);
	built.text_used += (size_t)len + 1;
	return out;
}

/* Appends the columns of src up to its end mark to dst at *k. */
static void columns_append(mob_column *dst, int *k, const mob_column *src)
{
	for (; src->name; src++)
		dst[(*k)++] = *src;
}

/* mobility's NAME.re or NAME.im of a part, the part's symbol in the
 * labels: Re \Delta\mu_{\parallel,s}/\mu_0. */
static mob_column mobility_part_column(const mob_part *part,
				       const char *suffix,
				       const char *component)
{
	mob_column col = {
		column_printf("%s.%s", part->name, suffix), "1",
		column_printf("%s \\Delta\\mu_{\\parallel,%s}/\\mu_0", component,
			      part->symbol),
		column_printf("%s \\Delta\\mu_{\\perp,%s}/\\mu_0", component,
			      part->symbol), 0 };

	return col;
}

/* vacf's NAME.scaled of a part: -\phi_s T_s/D_0. */
static mob_column vacf_part_column(const mob_part *part)
{
	mob_column col = { column_printf("%s.scaled", part->name), "1",
			   column_printf("-\\phi_%s T_s/D_0", part->symbol),
			   NULL, 1 };

	return col;
}

static void columns_build(void)
{
	int k = 0;

	columns_append(built.mobility_cols, &k, mobility_head);
	built.mobility_first = k;
	for (int i = 0; i < built.n; i++) {
		mob_column *c = &built.mobility_cols[k];

		c[0] = mobility_part_column(built.part[i], "re", "Re");
		c[1] = mobility_part_column(built.part[i], "im", "Im");
		k += 2;
	}
	columns_append(built.mobility_cols, &k, mobility_tail);
	k = 0;
	columns_append(built.vacf_cols, &k, vacf_head);
	built.vacf_first = k;
	for (int i = 0; i < built.n; i++)
		built.vacf_cols[k++] = vacf_part_column(built.part[i]);
}

static const mob_column psd_cols[] = {
	COL_F,
	{ "psd", "m^2.s", PSD, NULL, 1 },
	{ "psd_bulk", "m^2.s", "S_{bulk}(\\omega) (m^2 s)", NULL, 1 },
	{ "psd_wall", "m^2.s", "S_{wall}(\\omega) (m^2 s)", NULL, 1 },
	{ "err", "m^2.s", "error of S(\\omega) (m^2 s)", NULL, 1 },
	COL_END
};
static const mob_column td_cols[] = {
	{ "td", "s", TD, NULL, 1 },
	{ "td_bulk", "s", "T_D^{bulk} (s)", NULL, 1 },
	{ "ratio", "1", "T_D/T_D^{bulk}", NULL, 0 },
	{ "err", "s", "error of T_D (s)", NULL, 1 },
	COL_END
};
static const mob_column minalpha_cols[] = {
	{ "alpha", "1", MIN_ALPHA, NULL, 0 },
	{ "t", "s", "t of min \\alpha (s)", NULL, 1 },
	{ "err", "1", "error of min \\alpha", NULL, 1 },
	COL_END
};
static const mob_column friction_cols[] = {
	COL_F, COL_OMEGA,
	{ "friction.re", "1", "Re \\gamma_\\parallel/\\gamma_0",
	  "Re \\gamma_\\perp/\\gamma_0", 0 },
	{ "friction.im", "1", "Im \\gamma_\\parallel/\\gamma_0",
	  "Im \\gamma_\\perp/\\gamma_0", 0 },
	{ "friction_wall", "1", "\\gamma_\\parallel^{wall}/\\gamma_0",
	  "\\gamma_\\perp^{wall}/\\gamma_0", 0 },
	{ "err", "1", "error of \\gamma/\\gamma_0", NULL, 1 },
	COL_END
};
static const mob_column wall_cols[] = {
	{ "z0", "m", "z_0 (m)", NULL, 1 },
	{ "z0_over_R", "1", "z_0/R", NULL, 1 },
	{ "first", "1", "first order \\mu_\\parallel/\\mu_0",
	  "first order \\mu_\\perp/\\mu_0", 0 },
	{ "exact", "1", "\\mu_\\parallel/\\mu_0", "\\mu_\\perp/\\mu_0", 0 },
	{ "err", "1", "error of \\mu/\\mu_0", NULL, 1 },
	COL_END
};

#define ROT_PAR "\\Delta\\mu^r_\\parallel/\\mu^r_0"
#define ROT_PERP "\\Delta\\mu^r_\\perp/\\mu^r_0"
#define COUPLING "8\\pi\\eta R^2 \\mu^{rt}"
/* rotation's columns (rotation_fill): per mu0^r = 1/(8 pi eta R^3) */
static const mob_column rotation_cols[] = {
	COL_F, COL_OMEGA,
	{ "beta", "1", "\\beta", NULL, 1 },
	{ "betab", "1", "\\beta_b", NULL, 1 },
	{ "betat", "1", "\\beta_t", NULL, 1 },
	{ "shear.re", "1", "Re \\Delta\\mu^r_{\\parallel,s}/\\mu^r_0",
	  "Re \\Delta\\mu^r_{\\perp,s}/\\mu^r_0", 0 },
	{ "shear.im", "1", "Im \\Delta\\mu^r_{\\parallel,s}/\\mu^r_0",
	  "Im \\Delta\\mu^r_{\\perp,s}/\\mu^r_0", 0 },
	{ "bending.re", "1", "Re \\Delta\\mu^r_{\\parallel,b}/\\mu^r_0",
	  "Re \\Delta\\mu^r_{\\perp,b}/\\mu^r_0", 0 },
	{ "bending.im", "1", "Im \\Delta\\mu^r_{\\parallel,b}/\\mu^r_0",
	  "Im \\Delta\\mu^r_{\\perp,b}/\\mu^r_0", 0 },
	{ "total.re", "1", "Re " ROT_PAR, "Re " ROT_PERP, 0 },
	{ "total.im", "1", "Im " ROT_PAR, "Im " ROT_PERP, 0 },
	{ "wall", "1", ROT_PAR " (hard wall)", ROT_PERP " (hard wall)", 0 },
	{ "err", "1", "error of \\Delta\\mu^r/\\mu^r_0", NULL, 1 },
	COL_END
};
/* coupling's: Omega_y per F_x in units of 1/(8 pi eta R^2) */
static const mob_column coupling_cols[] = {
	COL_F, COL_OMEGA,
	{ "beta", "1", "\\beta", NULL, 1 },
	{ "betab", "1", "\\beta_b", NULL, 1 },
	{ "betat", "1", "\\beta_t", NULL, 1 },
	{ "shear.re", "1", "Re " COUPLING "_s", NULL, 0 },
	{ "shear.im", "1", "Im " COUPLING "_s", NULL, 0 },
	{ "bending.re", "1", "Re " COUPLING "_b", NULL, 0 },
	{ "bending.im", "1", "Im " COUPLING "_b", NULL, 0 },
	{ "total.re", "1", "Re " COUPLING, NULL, 0 },
	{ "total.im", "1", "Im " COUPLING, NULL, 0 },
	{ "wall", "1", COUPLING " (hard wall, \\epsilon^4)", NULL, 0 },
	{ "err", "1", "error of " COUPLING, NULL, 1 },
	COL_END
};

#define MSAD_PAR "\\langle \\theta_\\parallel^2\\rangle{} (rad^2)"
#define MSAD_PERP "\\langle \\theta_\\perp^2\\rangle{} (rad^2)"
#define SCALED_RVACF "-\\phi_r T_s/D_r"
/* msad's columns: those of msd, in rad^2 (rotation_td.h) */
static const mob_column msad_cols[] = {
	COL_T,
	{ "msad", "rad^2", MSAD_PAR, MSAD_PERP, 1 },
	{ "delta", "1", "\\Delta^r_\\parallel", "\\Delta^r_\\perp", 0 },
	{ "alpha", "1", "\\alpha", NULL, 0 },
	{ "msad_bulk", "rad^2", "\\langle \\theta^2\\rangle{}_{bulk} (rad^2)",
	  NULL, 1 },
	{ "msad_wall", "rad^2", "\\langle \\theta^2\\rangle{}_{wall} (rad^2)",
	  NULL, 1 },
	{ "err", "rad^2", "error of the MSAD (rad^2)", NULL, 1 },
	COL_END
};
/* rvacf's: those of vacf, per D_r, with the two parts */
static const mob_column rvacf_cols[] = {
	COL_T,
	{ "rvacf", "rad^2/s^2", "\\phi^r_\\parallel (rad^2/s^2)",
	  "\\phi^r_\\perp (rad^2/s^2)", 0 }, /* negative for t > 0 */
	{ "scaled", "1", SCALED_RVACF, NULL, 1 },
	{ "err", "rad^2/s^2", "error of \\phi^r (rad^2/s^2)", NULL, 1 },
	{ "shear.scaled", "1", "-\\phi^r_s T_s/D_r", NULL, 1 },
	{ "bending.scaled", "1", "-\\phi^r_b T_s/D_r", NULL, 1 },
	COL_END
};

static const mob_quantity_desc quantities[MOB_Q_COUNT_] = {
	[MOB_Q_MOBILITY] = {
		MOB_Q_MOBILITY, "mobility",
		"membrane corrections to the mobility, shear and bending parts, divided by mu0",
		"mobility perp f=1..1e9 n=91",
		freq_axes, { 1, 1e8, 81, 0 }, built.mobility_cols, mobility_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_PARTS |
			MOB_QOPT_COMPONENTS | MOB_QOPT_WALL_LIMIT |
			MOB_QOPT_ORDER | MOB_QOPT_EXACT | MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"total.im", PAR_MU, PERP_MU, 0, NULL, NULL, mob_refrow_mobility,
		wall_exact_correction, 0, 0, mobility_bench,
		.range_check = freq_range_check, .ref_ycol = "total.re" },
	[MOB_Q_MSD] = {
		MOB_Q_MSD, "msd",
		"mean-square displacement, Delta = 1 - MSD/(2 D0 t) and the local exponent",
		"msd par t=1us..1s n=61",
		time_axes, { 1e-7, 10, 81, 0 }, msd_cols, msd_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_BENDING |
			MOB_QOPT_INSET | MOB_QOPT_ORDER | MOB_QOPT_EXACT |
			MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"msd", MSD_PAR, MSD_PERP, 1, "msd_bulk", "msd_wall",
		mob_refrow_msd, NULL, 0, 0, msd_bench,
		.range_check = msd_range_check },
	[MOB_Q_VACF] = {
		MOB_Q_VACF, "vacf",
		"velocity autocorrelation for t > 0 and the paper's scaled form",
		"vacf perp t=1us..10ms",
		time_axes, { 1e-7, 0.1, 61, 0 }, built.vacf_cols, vacf_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_BENDING |
			MOB_QOPT_PARTS | MOB_QOPT_ORDER | MOB_QOPT_EXACT |
			MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"scaled", SCALED_VACF, SCALED_VACF, 1, NULL, NULL,
		mob_refrow_vacf, NULL, 0, 0, vacf_bench },
	[MOB_Q_PSD] = {
		MOB_Q_PSD, "psd",
		"power spectral density of a trapped bead, with bulk and hard-wall references",
		"psd par f=1..1e5 K=1e-5N/m",
		psd_axes, { 1, 1e6, 61, 0 }, psd_cols, psd_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_K | MOB_QOPT_ORDER |
			MOB_QOPT_EXACT | MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"psd", PSD, PSD, 1,
		"psd_bulk", "psd_wall", mob_refrow_psd, NULL, 0, 0, psd_bench,
		.range_check = psd_range_check },
	[MOB_Q_TD] = {
		MOB_Q_TD, "td",
		"time T_D to diffuse one radius, MSD(T_D) = R^2, and its bulk value",
		"td perp",
		no_axes, { 0, 0, 1, 0 }, td_cols, td_row,
		MOB_QOPT_MODEL | MOB_QOPT_BENDING | MOB_QOPT_ORDER |
			MOB_QOPT_EXACT |
			MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_SCAN, 1,
		"td", TD, TD, 1, NULL, NULL, NULL },
	[MOB_Q_MINALPHA] = {
		MOB_Q_MINALPHA, "minalpha",
		"minimum of the local exponent and the time where it occurs",
		"minalpha par",
		no_axes, { 0, 0, 1, 0 }, minalpha_cols, minalpha_row,
		MOB_QOPT_MODEL | MOB_QOPT_BENDING | MOB_QOPT_ORDER |
			MOB_QOPT_EXACT |
			MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_SCAN, 1,
		"alpha", MIN_ALPHA, MIN_ALPHA, 0, NULL, NULL, NULL },
	[MOB_Q_FRICTION] = {
		MOB_Q_FRICTION, "friction",
		"friction coefficient gamma/gamma0 = mu0/mu (Re and Im) with its hard-wall value",
		"friction perp f=1..1e8",
		freq_axes, { 1, 1e8, 81, 0 }, friction_cols, friction_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_ORDER |
			MOB_QOPT_EXACT | MOB_QOPT_EXACT_UNSTEADY,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT, 1,
		"friction.re", "\\gamma_\\parallel/\\gamma_0",
		"\\gamma_\\perp/\\gamma_0", 0, NULL, "friction_wall", NULL,
		wall_exact_friction, 0, 0, NULL,
		.range_check = freq_range_check },
	[MOB_Q_WALL] = {
		MOB_Q_WALL, "wall",
		"the exact steady mobility mu/mu0 at a hard wall (Brenner perp, O'Neill par, free sphere) against first order 1 + c R/z0",
		"wall perp z0=1.0001R..1e3R n=61",
		z0_axes, { 1.0001, 1e3, 61, 0 }, wall_cols, wall_row,
		MOB_QOPT_RANGE, MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 0,
		"exact", "\\mu_\\parallel/\\mu_0", "\\mu_\\perp/\\mu_0", 0,
		NULL, "first", mob_refrow_wall, NULL, 1, MOB_WALL_EXACT_H_MIN,
		wall_bench },
	[MOB_Q_ROTATION] = {
		MOB_Q_ROTATION, "rotation",
		"rotational self-mobility correction about an axis par(allel) or perp(endicular) to the membrane, shear and bending parts, divided by mu0^r = 1/(8 pi eta R^3), (R/z0)^3 included",
		"rotation par f=1..1e8",
		freq_axes, { 1, 1e8, 81, 0 }, rotation_cols, rotation_row,
		MOB_QOPT_RANGE | MOB_QOPT_PARTS | MOB_QOPT_COMPONENTS,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 0,
		"total.im", ROT_PAR, ROT_PERP, 0, NULL, "wall",
		mob_refrow_rotation, NULL, 0, 0, rotation_bench,
		.range_check = freq_range_check,
		.no_viscosity = "its rotational kernels are elastic" },
	[MOB_Q_COUPLING] = {
		MOB_Q_COUPLING, "coupling",
		"rotation-translation coupling Omega_y/F_x in units of 1/(8 pi eta R^2), shear and bending parts, (R/z0)^2 included (0 at a hard wall to this order; wall: its (R/z0)^4/8)",
		"coupling f=1..1e8",
		freq_axes, { 1, 1e8, 81, 0 }, coupling_cols, coupling_row,
		MOB_QOPT_RANGE | MOB_QOPT_PARTS | MOB_QOPT_COMPONENTS,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 0,
		"total.re", COUPLING, COUPLING, 0, NULL, "wall",
		mob_refrow_coupling, NULL, 0, 0, coupling_bench,
		.range_check = freq_range_check, .no_dir = 1,
		.no_tension = "its low-frequency cancellation of shear and bending is derived for bending alone",
		.no_viscosity = "its rotational kernels are elastic" },
	[MOB_Q_MSAD] = {
		MOB_Q_MSAD, "msad",
		"mean-square angular displacement about an axis par(allel) or perp(endicular) to the membrane, Delta = 1 - MSAD/(2 D_r t) (D_r = kB T/(8 pi eta R^3)) and the local exponent, first order",
		"msad par t=1us..1s n=61",
		time_axes, { 1e-7, 10, 81, 0 }, msad_cols, msad_row,
		MOB_QOPT_RANGE | MOB_QOPT_INSET,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 0,
		"msad", MSAD_PAR, MSAD_PERP, 1, "msad_bulk", "msad_wall",
		mob_refrow_msad, NULL, 0, 0, msad_bench,
		.range_check = msad_range_check,
		.no_viscosity = "its rotational kernels are elastic" },
	[MOB_Q_RVACF] = {
		MOB_Q_RVACF, "rvacf",
		"angular velocity autocorrelation for t > 0 about an axis par or perp, and its scaled form -phi_r T_s/D_r, first order",
		"rvacf par t=1us..10ms",
		time_axes, { 1e-7, 0.1, 61, 0 }, rvacf_cols, rvacf_row,
		MOB_QOPT_RANGE,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 0,
		"scaled", SCALED_RVACF, SCALED_RVACF, 1, NULL, NULL,
		mob_refrow_rvacf, NULL, 0, 0, rvacf_bench,
		.no_viscosity = "its rotational kernels are elastic" },
};

const mob_quantity_desc *mob_quantity_table(int *n)
{
	parts_columns_ready();
	*n = MOB_Q_COUNT_;
	return quantities;
}

const mob_quantity_desc *mob_quantity_of(mob_quantity q)
{
	parts_columns_ready();
	return q >= 0 && q < MOB_Q_COUNT_ ? &quantities[q] : NULL;
}

const mob_quantity_desc *mob_quantity_find(const char *name)
{
	parts_columns_ready();
	for (int i = 0; i < MOB_Q_COUNT_; i++)
		if (!strcmp(quantities[i].name, name))
			return &quantities[i];
	return NULL;
}

void mob_quantity_names(unsigned use, char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < MOB_Q_COUNT_ && used < n; i++)
		if ((quantities[i].uses & use) == use)
			used += (size_t)snprintf(buf + used, n - used, "%s%s",
						 used ? ", " : "",
						 quantities[i].name);
}

const mob_axis_key *mob_quantity_axis(const mob_quantity_desc *qd,
				      mob_xaxis axis)
{
	for (const mob_axis_key *a = qd->axes; a->key; a++)
		if (a->axis == axis)
			return a;
	return NULL;
}

const mob_column *mob_quantity_column(const mob_quantity_desc *qd,
				      const char *name, size_t len)
{
	for (const mob_column *c = qd->cols; c->name; c++)
		if (strlen(c->name) == len && !strncmp(c->name, name, len))
			return c;
	return NULL;
}

int mob_quantity_is_part_column(const char *name)
{
	parts_columns_ready();
	for (int k = 0; k < built.n; k++) {
		size_t len = strlen(built.part[k]->name);

		if (!strncmp(name, built.part[k]->name, len) && name[len] == '.')
			return 1;
	}
	return 0;
}

void mob_quantity_column_names(const mob_quantity_desc *qd, const char *sep,
			       char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (const mob_column *c = qd->cols; c->name && used < n; c++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 used ? sep : "", c->name);
}

const char *mob_quantity_ref_column(const mob_quantity_desc *qd)
{
	return qd->ref_ycol ? qd->ref_ycol : qd->ycol;
}

const char *mob_column_label(const mob_column *c, mob_dir dir)
{
	return dir == MOB_PERP && c->label_perp ? c->label_perp : c->label;
}
