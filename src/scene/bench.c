/* bench.c - speed against error, in one run.  The quantity lines are the
 * bench entries of the quantity table (quantity.h): the quantity's row
 * function timed over a log range, and its error measured against the
 * row's reference row (refrows.h, recomputed from the raw parameters at
 * 256 bits) on a sample of the same range.  The kernel lines time a
 * kernel of every part of the part table (parts.h) and measure it against
 * its twin in the reference part table (reference.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "bench.h"
#include "estimate.h"
#include "exact.h"
#include "fit.h"
#include "parts.h"
#include "quantity.h"
#include "reference.h"
#include "refrows.h"
#include "series.h"
#include "simulate.h"
#include "table.h"
#include "verify.h"

/* One line of the table: what is timed at x and how its error is
 * measured there, on ctx. */
typedef struct bench_method {
	const char *name;
	double lo, hi;   /* log range of the variable */
	long points;     /* timed points at scale 1 */
	long samples;    /* points compared with the reference */
	int (*run)(const void *ctx, const mob_params *p, double x);
	int (*error)(const void *ctx, const mob_params *p, double x,
		     double *err);
	const void *ctx;
} bench_method;

static double now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The process's CPU time (every thread's), s: the simulate, estimate and
 * fit lines are timed so, since on a loaded machine the wall clock
 * counts the other processes' work too. */
static double cpu_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- quantity lines ------------------------------------------------------ */

/* A bench entry's requests, one per direction it times. */
typedef struct quantity_line {
	const mob_quantity_desc *qd;
	int n;
	mob_request rq[2];
} quantity_line;

static void quantity_line_init(quantity_line *l, const mob_quantity_desc *qd,
			       const mob_bench_entry *e, const mob_params *p)
{
	l->qd = qd;
	l->n = 0;
	for (int d = MOB_PAR; d <= MOB_PERP; d++) {
		mob_request *rq = &l->rq[l->n];

		if (!(e->dirs & (1u << d)))
			continue;
		memset(rq, 0, sizeof *rq);
		rq->q = qd->q;
		rq->dir = (mob_dir)d;
		rq->model = e->model;
		rq->bending = e->bending;
		rq->axis = qd->axes[0].axis;
		rq->range = (mob_range){ e->lo, e->hi, 1, 0, NULL };
		rq->K = p->K;
		l->n++;
	}
}

/* order=exact: the line's rows share one cache of the solver's
 * projections, as a table's do (series.c), built before the clock starts
 * (a row at the range's start), so the line times the cost per
 * frequency; the projections' own cost is the context's (exact.h). */
static int quantity_line_cache(quantity_line *l, const mob_params *p)
{
	mob_exact_cache *c;
	double row[MOB_MAX_COLUMNS];
	int status;

	if (!mob_model_is_exact(l->rq[0].model))
		return GSL_SUCCESS;
	status = mob_exact_cache_new(&c);
	for (int i = 0; i < l->n; i++)
		l->rq[i].exact = c;
	for (int i = 0; i < l->n && !status; i++)
		status = l->qd->row(p, &l->rq[i], l->rq[i].range.lo, row);
	return status;
}

static int run_quantity(const void *ctx, const mob_params *p, double x)
{
	const quantity_line *l = ctx;
	double row[MOB_MAX_COLUMNS];

	for (int i = 0; i < l->n; i++) {
		int status = l->qd->row(p, &l->rq[i], x, row);

		if (status)
			return status;
	}
	return GSL_SUCCESS;
}

/* The largest relative error of the row's compared columns (every one
 * but the exact inputs and the err column, refrows.h). */
static double row_error(const double *got, const double *ref,
			const double *est, int ncol)
{
	double err = 0;

	for (int c = 0; c < ncol; c++)
		if (est[c] != MOB_REF_EXACT && est[c] != MOB_REF_SKIP)
			err = fmax(err, mob_verify_relerr(got[c], ref[c]));
	return err;
}

static int column_count(const mob_quantity_desc *qd)
{
	int n = 0;

	while (qd->cols[n].name)
		n++;
	return n;
}

static int error_quantity(const void *ctx, const mob_params *p, double x,
			  double *err)
{
	const quantity_line *l = ctx;
	double got[MOB_MAX_COLUMNS], ref[MOB_MAX_COLUMNS];
	double est[MOB_MAX_COLUMNS];

	*err = 0;
	if (!l->qd->ref_row)
		return GSL_EUNIMPL;	/* a bench entry needs a reference */
	for (int i = 0; i < l->n; i++) {
		int status = l->qd->row(p, &l->rq[i], x, got);

		if (!status)
			status = l->qd->ref_row(p, &l->rq[i], x, ref, est);
		if (status)
			return status;
		*err = fmax(*err, row_error(got, ref, est,
					    column_count(l->qd)));
	}
	return GSL_SUCCESS;
}

/* ---- kernel lines -------------------------------------------------------- */

/* A kernel of every part: the fast one and its reference twin, both fed
 * the same double groups (a kernel's error is measured from its own
 * inputs; the groups' rounding is the quantity lines' business). */
typedef struct kernel_line {
	const char *name;
	unsigned dirs;       /* MOB_BENCH_* */
	int unsteady;        /* the groups with sigma */
	double tol;          /* the fast kernel's quadrature tolerance */
	int (*has)(const mob_part *part);   /* the part has this kernel */
	int (*fast)(const mob_part *part, const mob_groups *g, double tol,
		    mob_cresult *r);
	int (*ref)(const mob_ref_part *part, acb_t v, const mob_ref_args *a);
	double lo, hi;       /* frequency, Hz */
	long points, samples;
} kernel_line;

static int has_closed(const mob_part *part)
{
	return part->closed != NULL;
}

static int has_unsteady(const mob_part *part)
{
	return part->unsteady != NULL;
}

static int fast_closed(const mob_part *part, const mob_groups *g, double tol,
		       mob_cresult *r)
{
	(void)tol;
	return part->closed(g, r);
}

static int fast_unsteady(const mob_part *part, const mob_groups *g,
			 double tol, mob_cresult *r)
{
	return part->unsteady(g, tol, r);
}

static int ref_steady(const mob_ref_part *part, acb_t v,
		      const mob_ref_args *a)
{
	return part->steady(v, a);
}

static int ref_unsteady(const mob_ref_part *part, acb_t v,
			const mob_ref_args *a)
{
	return part->unsteady(v, a);
}

static const kernel_line kernels[] = {
	{ "unsteady_tol1e-6", MOB_BENCH_PERP, 1, 1e-6, has_unsteady,
	  fast_unsteady, ref_unsteady, 1, 1e8, 400, 6 },
	{ "unsteady_tol1e-10", MOB_BENCH_PERP, 1, 1e-10, has_unsteady,
	  fast_unsteady, ref_unsteady, 1, 1e8, 400, 6 },
	{ "mobility_closed", MOB_BENCH_PAR | MOB_BENCH_PERP, 0, 0, has_closed,
	  fast_closed, ref_steady, 1e-2, 1e10, 20000, 60 },
};

static int run_kernel(const void *ctx, const mob_params *p, double f)
{
	const kernel_line *k = ctx;
	mob_groups g;

	mob_groups_at(p, 2 * M_PI * f, k->unsteady, &g);
	for (int d = MOB_PAR; d <= MOB_PERP; d++) {
		int n;
		const mob_part *parts = mob_parts((mob_dir)d, &n);

		if (!(k->dirs & (1u << d)))
			continue;
		for (int i = 0; i < n; i++) {
			mob_cresult r;
			int status = k->has(&parts[i])
				? k->fast(&parts[i], &g, k->tol, &r) : 0;

			if (status)
				return status;
		}
	}
	return GSL_SUCCESS;
}

/* The reference groups: the fast groups as exact balls. */
typedef struct ref_groups {
	arb_t beta, beta_t, beta_b, sigma;
} ref_groups;

static void ref_groups_init(ref_groups *r, const mob_groups *g)
{
	arb_init(r->beta);
	arb_init(r->beta_t);
	arb_init(r->beta_b);
	arb_init(r->sigma);
	arb_set_d(r->beta, g->beta);
	arb_set_d(r->beta_t, g->beta_t);
	arb_set_d(r->beta_b, g->beta_b);
	arb_set_d(r->sigma, g->sigma);
}

static void ref_groups_clear(ref_groups *r)
{
	arb_clear(r->beta);
	arb_clear(r->beta_t);
	arb_clear(r->beta_b);
	arb_clear(r->sigma);
}

static double arb_mid(const arb_t b)
{
	return arf_get_d(arb_midref(b), ARF_RND_NEAR);
}

/* The larger relative error of the real and the imaginary part. */
static double part_error(mob_cresult got, const acb_t want)
{
	return fmax(mob_verify_relerr(creal(got.val), arb_mid(acb_realref(want))),
		    mob_verify_relerr(cimag(got.val), arb_mid(acb_imagref(want))));
}

static int kernel_error_dir(const kernel_line *k, mob_dir dir,
			    const mob_groups *g, acb_t v, double *err)
{
	int n, nr;
	const mob_part *parts = mob_parts(dir, &n);
	const mob_ref_part *refs = mob_ref_parts(dir, &nr);
	ref_groups rg;
	int status = n == nr ? GSL_SUCCESS : GSL_EUNIMPL;

	ref_groups_init(&rg, g);
	for (int i = 0; i < n && !status; i++) {
		mob_ref_args a = { rg.beta, rg.beta_t, rg.beta_b, rg.sigma,
				   NULL, NULL, NULL, NULL, NULL, NULL,
				   NULL, NULL, NULL, NULL, NULL, NULL, NULL,
				   0 };
		mob_cresult r;

		if (!k->has(&parts[i]))
			continue;
		status = k->fast(&parts[i], g, k->tol, &r);
		if (!status)
			status = k->ref(&refs[i], v, &a);
		if (!status)
			*err = fmax(*err, part_error(r, v));
	}
	ref_groups_clear(&rg);
	return status;
}

static int error_kernel(const void *ctx, const mob_params *p, double f,
			double *err)
{
	const kernel_line *k = ctx;
	mob_groups g;
	acb_t v;
	int status = GSL_SUCCESS;

	*err = 0;
	mob_groups_at(p, 2 * M_PI * f, k->unsteady, &g);
	acb_init(v);
	for (int d = MOB_PAR; d <= MOB_PERP && !status; d++)
		if (k->dirs & (1u << d))
			status = kernel_error_dir(k, (mob_dir)d, &g, v, err);
	acb_clear(v);
	return status;
}

/* ---- viscous lines -------------------------------------------------------- */

/* The shear parts with surface viscosity (viscous.h) on the default set
 * with a bilayer-like etas = 1 nPa.s.m and etaa = 10 nPa.s.m: the
 * quadrature (the parts' steady kernel) and the closed forms (bench's
 * second route), each against the Arb twin (ref_viscous.c) fed the same
 * double groups. */
typedef struct viscous_line {
	const char *name;
	int closed;	/* 1: the closed forms, else the quadrature */
	double lo, hi;	/* frequency, Hz */
	long points, samples;
} viscous_line;

static const viscous_line viscous_lines[] = {
	{ "viscous_quad", 0, 1e-2, 1e10, 4000, 40 },
	{ "viscous_closed", 1, 1e-2, 1e10, 4000, 40 },
};

static mob_params viscous_set(const mob_params *p)
{
	mob_params q = *p;

	q.etas = 1e-9;
	q.etaa = 1e-8;
	return q;
}

static int viscous_shear(const viscous_line *l, const mob_groups *g,
			 mob_dir dir, mob_cresult *r)
{
	int n;
	const mob_part *shear = &mob_parts(dir, &n)[0];

	return l->closed ? shear->closed(g, r) : shear->steady(g, r);
}

static int run_viscous(const void *ctx, const mob_params *p, double f)
{
	mob_params q = viscous_set(p);
	mob_groups g;

	mob_groups_at(&q, 2 * M_PI * f, 0, &g);
	for (int d = MOB_PAR; d <= MOB_PERP; d++) {
		mob_cresult r;
		int status = viscous_shear(ctx, &g, (mob_dir)d, &r);

		if (status)
			return status;
	}
	return GSL_SUCCESS;
}

static void arb_set_group(arb_t b, double x)
{
	if (isinf(x))
		arb_pos_inf(b);
	else
		arb_set_d(b, x);
}

static int error_viscous(const void *ctx, const mob_params *p, double f,
			 double *err)
{
	mob_params q = viscous_set(p);
	mob_groups g;
	arb_t b, bt, vs, va;
	acb_t v;
	int status = GSL_SUCCESS;

	*err = 0;
	mob_groups_at(&q, 2 * M_PI * f, 0, &g);
	arb_init(b); arb_init(bt); arb_init(vs); arb_init(va);
	acb_init(v);
	arb_set_group(b, g.beta);
	arb_set_group(bt, g.beta_t);
	arb_set_group(vs, g.inv_beta_vs);
	arb_set_group(va, g.inv_beta_va);
	for (int d = MOB_PAR; d <= MOB_PERP && !status; d++) {
		mob_cresult r;

		status = viscous_shear(ctx, &g, (mob_dir)d, &r);
		if (!status)
			status = mob_ref_viscous_steady_arb(v, (mob_dir)d, b,
							    bt, vs, va);
		if (!status)
			*err = fmax(*err, part_error(r, v));
	}
	arb_clear(b); arb_clear(bt); arb_clear(vs); arb_clear(va);
	acb_clear(v);
	return status;
}

/* ---- the table ----------------------------------------------------------- */

static int cancelled(volatile sig_atomic_t *cancel)
{
	return cancel && *cancel;
}

/* Times m over its range and measures its error on samples points of it
 * (opts->samples if >= 0).  The flag is read every 64 points: a few
 * microseconds to milliseconds (unsteady) apart, and too rare to show in
 * the timing. */
static int bench_one(const bench_method *m, const mob_params *p,
		     const mob_bench_opts *opts,
		     volatile sig_atomic_t *cancel, double *row)
{
	long n = (long)fmax(1, m->points * opts->scale);
	long ns = opts->samples >= 0 ? opts->samples : m->samples;
	mob_range r = { m->lo, m->hi, n, 0, NULL };
	mob_range rs = { m->lo, m->hi, ns, 0, NULL };
	double t0, t1, maxerr = 0;

	t0 = now();
	for (long i = 0; i < n; i++) {
		if (i % 64 == 0 && cancelled(cancel))
			return MOB_BENCH_CANCELLED;
		if (m->run(m->ctx, p, mob_range_at(&r, i)))
			return MOB_BENCH_FAILED;
	}
	t1 = now();
	for (long i = 0; i < ns; i++) {
		double err;

		if (cancelled(cancel))
			return MOB_BENCH_CANCELLED;
		if (m->error(m->ctx, p, mob_range_at(&rs, i), &err))
			return MOB_BENCH_FAILED;
		maxerr = fmax(maxerr, err);
	}
	row[0] = (double)n;
	row[1] = 1e9 * (t1 - t0) / (double)n;
	row[2] = maxerr;
	return 0;
}

/* The table being written, and what every line shares. */
typedef struct bench_out {
	mob_table t;
	FILE *out;
	int digits;
	mob_params p;
	const mob_bench_opts *opts;
	volatile sig_atomic_t *cancel;
} bench_out;

/* A line of m on set p (b->p, or a line's own). */
static int bench_line_on(bench_out *b, const bench_method *m,
			 const mob_params *p)
{
	char buf[3][64];
	const char *cells[4] = { m->name, buf[0], buf[1], buf[2] };
	double row[3];
	int status = bench_one(m, p, b->opts, b->cancel, row);

	if (status)
		return status;
	for (int k = 0; k < 3; k++)
		mob_table_format(buf[k], sizeof buf[k], row[k],
				 k == 2 ? 3 : b->digits);
	mob_table_row_cells(&b->t, cells, 4);
	fflush(b->out);
	return 0;
}

static int bench_line(bench_out *b, const bench_method *m)
{
	return bench_line_on(b, m, &b->p);
}

/* A line per bench entry of the quantity table, in its order. */
static int bench_quantities(bench_out *b)
{
	int nq;
	const mob_quantity_desc *qt = mob_quantity_table(&nq);

	for (int q = 0; q < nq; q++) {
		for (const mob_bench_entry *e = qt[q].bench; e && e->name; e++) {
			quantity_line l;
			bench_method m = { e->name, e->lo, e->hi, e->points,
					   e->samples, run_quantity,
					   error_quantity, &l };
			mob_params p = b->p;
			int status;

			if (e->z0_over_R > 0)
				p.z0 = e->z0_over_R * p.R;
			quantity_line_init(&l, &qt[q], e, &p);
			status = quantity_line_cache(&l, &p);
			if (!status)
				status = bench_line_on(b, &m, &p);
			mob_exact_cache_free(l.rq[0].exact);
			if (status)
				return status;
		}
	}
	return 0;
}

static int bench_viscous(bench_out *b)
{
	for (size_t i = 0; i < sizeof viscous_lines / sizeof viscous_lines[0];
	     i++) {
		const viscous_line *l = &viscous_lines[i];
		bench_method m = { l->name, l->lo, l->hi, l->points,
				   l->samples, run_viscous, error_viscous, l };
		int status = bench_line(b, &m);

		if (status)
			return status;
	}
	return 0;
}

static int bench_kernels(bench_out *b)
{
	for (size_t i = 0; i < sizeof kernels / sizeof kernels[0]; i++) {
		const kernel_line *k = &kernels[i];
		bench_method m = { k->name, k->lo, k->hi, k->points,
				   k->samples, run_kernel, error_kernel, k };
		int status = bench_line(b, &m);

		if (status)
			return status;
	}
	return 0;
}

/* One line of name and its three numbers (points, ns, maxrelerr). */
static int bench_extra_line(bench_out *b, const char *name,
			    const double *row)
{
	char buf[3][64];
	const char *cells[4] = { name, buf[0], buf[1], buf[2] };

	for (int k = 0; k < 3; k++)
		mob_table_format(buf[k], sizeof buf[k], row[k],
				 k == 2 ? 3 : b->digits);
	mob_table_row_cells(&b->t, cells, 4);
	fflush(b->out);
	return 0;
}

/* ---- the simulate line ------------------------------------------------- */

#define SIM_BENCH_NAME "simulate_trap"
#define SIM_BENCH_POINTS 1000000L

/* A trapped path of the default set (perp, dt = 10 us), 1e6 samples at
 * scale 1, timed whole (spectrum, transforms, deviates).  Its error is
 * equipartition's: the relative deviation of the sample variance (1/n)
 * sum x^2 from kT/K, a statistical error of expected size sqrt(2 sum_k
 * rho_k^2/n) ~ 0.013 at 1e6 samples (rho the normalised covariance,
 * sum rho_k^2 ~ 87: the trap's time 1/(K mu) is ~87 steps). */
static int bench_simulate(bench_out *b)
{
	long n = (long)fmax(1000, SIM_BENCH_POINTS * b->opts->scale);
	mob_sim_opts o = { MOB_PERP, 1, 1e-5, (size_t)n, 1, MOB_STEADY,
			   MOB_BEND_EXACT };
	double *x = malloc((size_t)n * sizeof *x), t0, t1, v = 0, row[3];
	mob_sim_info info;
	int status;

	if (!x)
		return MOB_BENCH_FAILED;
	t0 = cpu_now();
	status = mob_simulate(&b->p, &o, x, &info, b->cancel);
	t1 = cpu_now();
	for (long k = 0; !status && k < n; k++)
		v += x[k] * x[k];
	free(x);
	if (status)
		return cancelled(b->cancel) ? MOB_BENCH_CANCELLED
					     : MOB_BENCH_FAILED;
	row[0] = (double)n;
	row[1] = 1e9 * (t1 - t0) / (double)n;
	row[2] = fabs(v / (double)n / info.var_theory - 1);
	return bench_extra_line(b, SIM_BENCH_NAME, row);
}

/* The free increments' covariance c(k) straight from the msd at lags
 * k - 1, k, k + 1 (simulate.h's definition), m^2. */
static int direct_free_cov(const mob_params *p, const mob_sim_opts *o,
			   size_t k, double *c)
{
	double v[3];

	for (int i = 0; i < 3; i++) {
		mob_msd m;
		double t = fabs((double)k + i - 1) * o->dt;
		int status = t > 0 ? mob_model_msd(p, o->dir, t, o->bending,
						   o->model, &m) : 0;

		if (status)
			return status;
		v[i] = t > 0 ? m.msd : 0;
	}
	*c = 0.5 * (v[2] - 2 * v[1] + v[0]);
	return GSL_SUCCESS;
}

/* The largest |c(k) - direct c(k)| over 24 log-spaced lags of 1 .. m,
 * relative to c(0) = MSD(dt): how exact the interpolated covariance is.
 * The direct difference of MSDs ~ k c(0) rounds by ~4 eps k c(0) itself
 * (4e-10 at k = 1e6), which is what this shows at long paths. */
static int free_cov_error(const mob_params *p, const mob_sim_opts *o,
			  double *err)
{
	size_t m = o->n - 1;
	double *c = malloc((m + 1) * sizeof *c);
	mob_sim_info info;
	mob_range r = { 1, (double)m, 24, 0, NULL };
	int status = c ? mob_simulate_free_cov(p, o, m, c, NULL, &info, NULL)
		       : MOB_BENCH_FAILED;

	*err = 0;
	for (long i = 0; !status && i < r.n; i++) {
		size_t k = (size_t)llround(mob_range_at(&r, i));
		double want = 0;

		status = direct_free_cov(p, o, k, &want);
		*err = fmax(*err, fabs(c[k] - want) / c[0]);
	}
	free(c);
	return status;
}

#define SIM_FREE_BENCH_NAME "simulate_free"

/* A free path of the default set (perp, dt = 10 us), 1e6 samples at
 * scale 1, timed whole in CPU time; its error is the covariance's, the
 * interpolated c(k) against the direct second difference of the msd
 * (free_cov_error; the interpolation is stated exact to ~1e-9 of c(k)). */
static int bench_simulate_free(bench_out *b)
{
	long n = (long)fmax(1000, SIM_BENCH_POINTS * b->opts->scale);
	mob_sim_opts o = { MOB_PERP, 0, 1e-5, (size_t)n, 1, MOB_STEADY,
			   MOB_BEND_EXACT };
	double *x = malloc((size_t)n * sizeof *x), t0, t1, row[3];
	mob_sim_info info;
	int status;

	if (!x)
		return MOB_BENCH_FAILED;
	t0 = cpu_now();
	status = mob_simulate(&b->p, &o, x, &info, b->cancel);
	t1 = cpu_now();
	free(x);
	if (!status)
		status = free_cov_error(&b->p, &o, &row[2]);
	if (status)
		return cancelled(b->cancel) ? MOB_BENCH_CANCELLED
					     : MOB_BENCH_FAILED;
	row[0] = (double)n;
	row[1] = 1e9 * (t1 - t0) / (double)n;
	return bench_extra_line(b, SIM_FREE_BENCH_NAME, row);
}

/* ---- the estimate line --------------------------------------------------- */

#define EST_BENCH_NAME "estimate_psd"
#define EST_BENCH_POINTS 10000000L
#define EST_BENCH_BLOCK 1000

/* An exactly sampled OU trace (AR(1), a = e^-0.1: a correlation time of
 * 10 steps), 1e7 samples at scale 1, its blocked periodogram (blocks of
 * 1000) timed in CPU time.  Its error is the mean over the points of
 * estimate/exact - 1, with exact the AR(1)'s aliased spectrum: a
 * statistical error of expected size sqrt(2/n) (the mean of n/2
 * independent exponentials), 4.5e-4 at 1e7 samples.  Reading a trace
 * from a file is the shell's; scripts/bench times the whole command. */
static double ar1_blocked(size_t k0, size_t m, size_t n, double a)
{
	double sum = 0;

	for (size_t k = k0; k < k0 + m; k++)
		sum += (2 * k == n ? 0.5 : 1) * 2 * (1 - a * a) /
		       (1 - 2 * a * cos(2 * M_PI * (double)k / (double)n) + a * a);
	return sum / (double)m;
}

static int bench_estimate(bench_out *b)
{
	size_t n = (size_t)fmax(10000, EST_BENCH_POINTS * b->opts->scale);
	size_t np = mob_estimate_psd_points(n, EST_BENCH_BLOCK);
	mob_psd_opts o = { 1, EST_BENCH_BLOCK, MOB_WINDOW_NONE, 0, 0 };
	double *x = malloc(n * sizeof *x), a = exp(-0.1), kick = sqrt(1 - a * a);
	mob_est_point *pt = malloc(np * sizeof *pt);
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
	double t0, t1, mean = 0, row[3];
	int status = x && pt && r ? 0 : MOB_BENCH_FAILED;

	if (!status) {
		x[0] = gsl_ran_gaussian_ziggurat(r, 1);
		for (size_t k = 1; k < n; k++)
			x[k] = a * x[k - 1] + gsl_ran_gaussian_ziggurat(r, kick);
		t0 = cpu_now();
		status = mob_estimate_psd(x, n, &o, pt) ? MOB_BENCH_FAILED : 0;
		t1 = cpu_now();
		row[1] = 1e9 * (t1 - t0) / (double)n;
	}
	for (size_t i = 0; !status && i < np; i++)
		mean += pt[i].val / ar1_blocked(1 + i * EST_BENCH_BLOCK, pt[i].n,
						n, a);
	free(x);
	free(pt);
	gsl_rng_free(r);
	if (status)
		return status;
	row[0] = (double)n;
	row[2] = fabs(mean / (double)np - 1);
	return bench_extra_line(b, EST_BENCH_NAME, row);
}

/* ---- the fit line -------------------------------------------------------- */

#define FIT_LINE "fit_psd_3free"

/* A blocked spectrum of n points (f = 10 Hz .. 100 kHz at n = 1e4, 100
 * raw points each) that is exactly the theory of p, fitted with free ks,
 * kb, K from a start 30 % off: ns_per_point is the whole fit's time over
 * its points, maxrelerr the largest relative distance of a fitted key
 * from p's value. */
static int bench_fit_one(const mob_params *p, size_t n, double *row)
{
	static const char *keys[] = { "ks", "kb", "K" };
	double *f = malloc(3 * n * sizeof *f), *y = f + n, *w = f + 2 * n;
	mob_fit_problem pb = { mob_fit_model_find("psd"), MOB_PERP, *p, 100,
			       3, { { 0 } }, f, y, w, MOB_FIT_W_COUNT, n, 0,
			       MOB_FIT_LIKE_GAMMA, 0, 0 };
	mob_fit_result r;
	double t0, t1, err = 0;
	int status = f ? 0 : MOB_BENCH_FAILED;

	for (size_t i = 0; i < n && !status; i++) {
		f[i] = 10 * (double)(i + 1) * 1e4 / (double)n;
		w[i] = 100;
		status = pb.model->eval(p, MOB_PERP, f[i], &y[i]) ? MOB_BENCH_FAILED : 0;
	}
	for (int j = 0; j < 3; j++)
		pb.free[j].param = mob_param_desc_find(keys[j], strlen(keys[j]));
	pb.start.ks *= 1.3;
	pb.start.ka = 100 * pb.start.ks;
	pb.start.kb *= 0.7;
	pb.start.K *= 1.3;
	t0 = cpu_now();
	if (!status && mob_fit_run(&pb, &r) != MOB_FIT_OK)
		status = MOB_BENCH_FAILED;
	t1 = cpu_now();
	for (int j = 0; j < 3 && !status; j++)
		err = fmax(err, mob_verify_relerr(r.value[j],
						  mob_param_get(p, pb.free[j].param)));
	row[0] = (double)n;
	row[1] = 1e9 * (t1 - t0) / (double)n;
	row[2] = err;
	free(f);
	return status;
}

static int bench_fit(bench_out *b)
{
	double row[3];
	size_t n = (size_t)fmax(10, 1e4 * b->opts->scale);
	int status = cancelled(b->cancel) ? MOB_BENCH_CANCELLED
					  : bench_fit_one(&b->p, n, row);

	if (status)
		return status;
	return bench_extra_line(b, FIT_LINE, row);
}

/* The longest line name: the width of the text column. */
static int longest_name(void)
{
	int w = 0, nq;
	const mob_quantity_desc *qt = mob_quantity_table(&nq);

	for (int q = 0; q < nq; q++)
		for (const mob_bench_entry *e = qt[q].bench; e && e->name; e++)
			if ((int)strlen(e->name) > w)
				w = (int)strlen(e->name);
	for (size_t i = 0; i < sizeof kernels / sizeof kernels[0]; i++)
		if ((int)strlen(kernels[i].name) > w)
			w = (int)strlen(kernels[i].name);
	for (size_t i = 0; i < sizeof viscous_lines / sizeof viscous_lines[0];
	     i++)
		if ((int)strlen(viscous_lines[i].name) > w)
			w = (int)strlen(viscous_lines[i].name);
	if ((int)strlen(SIM_BENCH_NAME) > w)
		w = (int)strlen(SIM_BENCH_NAME);
	if ((int)strlen(SIM_FREE_BENCH_NAME) > w)
		w = (int)strlen(SIM_FREE_BENCH_NAME);
	if ((int)strlen(EST_BENCH_NAME) > w)
		w = (int)strlen(EST_BENCH_NAME);
	return w > (int)strlen(FIT_LINE) ? w : (int)strlen(FIT_LINE);
}

int mob_bench_run_opts(FILE *out, mob_table_fmt fmt, int precision,
		       int first_table, const mob_bench_opts *opts,
		       volatile sig_atomic_t *cancel)
{
	static const char *cols[] = { "name", "points", "ns_per_point",
				      "maxrelerr" };
	static const char *units[] = { "-", "1", "ns", "1" };
	int widths[4] = { longest_name(), 0, 0, mob_table_number_width(3) };
	bench_out b;
	int status;

	b.out = out;
	b.digits = precision < 6 ? precision : 6;
	b.p = mob_params_default();
	b.opts = opts;
	b.cancel = cancel;
	/* the numbers have at most 6 digits: the columns are as narrow */
	mob_table_begin_widths(&b.t, out, fmt, b.digits, cols, units, widths,
			       4, first_table);
	status = bench_quantities(&b);
	if (!status)
		status = bench_kernels(&b);
	if (!status)
		status = bench_viscous(&b);
	if (!status)
		status = bench_simulate(&b);
	if (!status)
		status = bench_simulate_free(&b);
	if (!status)
		status = bench_estimate(&b);
	return status ? status : bench_fit(&b);
}

int mob_bench_run(FILE *out, mob_table_fmt fmt, int precision,
		  int first_table, double scale,
		  volatile sig_atomic_t *cancel)
{
	mob_bench_opts opts = { scale, -1 };

	return mob_bench_run_opts(out, fmt, precision, first_table, &opts,
				  cancel);
}
