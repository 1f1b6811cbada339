/* test_property.c - the error bars over random parameter sets (issue 14):
 * at every point the fast row's err column must bound the observed error
 * against the Arb row computed from the raw parameters (refrows.c, which
 * shares nothing with the fast path but the inputs), and must be useful:
 * within RATIO_MAX of the observed error, or of a floor of FLOOR_ULPS ulps
 * of the value where the observed error is smaller (an error of 0 or a
 * fraction of an ulp says only that the value is rounded right).
 *
 * Parameters are drawn log-uniformly over physical ranges with fixed
 * seeds, so a failure is reproducible: it prints the set as a mobsh
 * command.  The distribution of err/observed per kind (quantiles) goes to
 * the log for the note.  Under valgrind (MOBSH_SKIP_HEAVY, set by
 * scripts/check) the counts shrink a hundredfold; MOB_PROPERTY_ONLY=NAME
 * runs one kind.  About 14k points, ~30 s of CPU (the Arb references of
 * the unsteady rows and of the time domain are most of it). */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "model.h"
#include "quantity.h"
#include "refrows.h"
#include "check_run.h"

#define RATIO_MAX 100.0  /* the target: err within 100x */
#define FLOOR_ULPS 4.0   /* "a few ulps": 4 eps |value| */
/* the reference is the Arb midpoint rounded to double: half an ulp */
#define REF_ROUNDING (0.5 * MOB_EPS * (1 + 1e-6))

/* ---- a reproducible generator (splitmix64) ------------------------------ */

static uint64_t rng_state;

static uint64_t rng_next(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static double uniform(void)
{
	return (double)(rng_next() >> 11) * 0x1p-53;
}

/* 10^u, u uniform in [lo, hi] (decades) */
static double log_uniform(double lo, double hi)
{
	return pow(10, lo + (hi - lo) * uniform());
}

/* A physical set: R 10 nm .. 10 um, z0/R 1.6 .. 1e3, water to glycerol,
 * moduli over decades (sometimes 0: a fluid or a bending-free membrane),
 * a trap over four decades. */
static mob_params random_set(void)
{
	mob_params p = mob_params_default();

	p.R = log_uniform(-8, -5);
	p.z0 = p.R * log_uniform(log10(1.6), 3);
	p.eta = log_uniform(-3.3, 0);
	p.rho = log_uniform(2.9, 3.3);
	p.T = 250 + 100 * uniform();
	p.ks = uniform() < 0.1 ? 0 : log_uniform(-9, -3);
	p.ka = p.ks * log_uniform(-2, 3);
	if (p.ks == 0)
		p.ka = log_uniform(-4, 0);
	p.kb = uniform() < 0.1 ? 0 : log_uniform(-21, -17);
	p.K = log_uniform(-7, -3);
	return p;
}

/* ---- one kind of row ---------------------------------------------------- */

typedef struct kind {
	const char *name;
	mob_quantity q;
	mob_model_kind model;
	double x_lo, x_hi;  /* decades of f (Hz) or t (s) */
	long points;
	uint64_t seed;
	int rho0;  /* rho = 0: the unsteady model's FDT route to the steady
		    * MSD, whose reference is the steady time domain; only
		    * the err column is compared (the others' bounds are the
		    * steady path's) */
} kind;

/* What the points of a kind showed. */
typedef struct tally {
	double *ratio;      /* err / max(observed, floor), one per point */
	long n, floored, dishonest, loose, failed, noref, re_small;
	double worst_re_small; /* largest ratio among the re_small points */
	double worst_under; /* largest observed/err */
} tally;

static mob_request request_of(const kind *k, mob_dir dir, double K)
{
	mob_request rq = { 0 };

	rq.q = k->q;
	rq.dir = dir;
	rq.model = k->model;
	rq.bending = MOB_BEND_EXACT;
	rq.axis = k->q == MOB_Q_MSD || k->q == MOB_Q_VACF ? MOB_AX_T
							   : MOB_AX_F;
	rq.range = (mob_range){ 1, 1, 1, 0, NULL };
	rq.K = K;
	return rq;
}

static void print_set(const char *why, const kind *k, const mob_params *p,
		      mob_dir dir, double x, double obs, double err)
{
	fprintf(stderr,
		"%s %s: new x R=%.17g z0=%.17g eta=%.17g rho=%.17g T=%.17g "
		"ks=%.17g ka=%.17g kb=%.17g K=%.17g; %s %s %s=%.17g%s "
		"(observed %.3g, err %.3g)\n",
		why, k->name, p->R, p->z0, p->eta, p->rho, p->T, p->ks, p->ka,
		p->kb, p->K, mob_quantity_of(k->q)->name,
		dir == MOB_PAR ? "par" : "perp",
		k->q == MOB_Q_MSD || k->q == MOB_Q_VACF ? "t" : "f", x,
		k->model == MOB_UNSTEADY ? " model=unsteady" : "", obs, err);
}

/* Whether the PSD hangs on a real part of mu/mu0 below 1e-6 of its
 * modulus (the unsteady model far above the membrane's and the fluid's
 * frequencies): unsteady.c bounds the rounding of Re and Im alike by eps
 * times the integral of |f| (a complex bound), while such a Re is
 * computed far more accurately than that, so err is honest but may be
 * looser than RATIO_MAX there.  Counted and reported apart. */
static int re_negligible(const kind *k, const mob_params *p, mob_dir dir,
			 double x)
{
	mob_mobility m;
	double complex u;

	if (k->q != MOB_Q_PSD || k->model != MOB_UNSTEADY ||
	    mob_model_mobility(p, dir, 2 * M_PI * x, k->model, &m))
		return 0;
	u = mob_model_mobility_ratio(&m, NULL);
	return fabs(creal(u)) < 1e-6 * cabs(u);
}

/* One point: the err column against the largest observed error of the
 * columns it covers (MOB_REF_ERRCOL), and every other compared column
 * against its own bound.  Returns 0 when the point could not be
 * evaluated (a first-order mobility that is not positive: skipped). */
static int check_point(const kind *k, tally *t)
{
	const mob_quantity_desc *qd = mob_quantity_of(k->q);
	mob_params p = random_set();
	mob_dir dir = uniform() < 0.5 ? MOB_PAR : MOB_PERP;
	double x = log_uniform(k->x_lo, k->x_hi);
	mob_request rq = request_of(k, dir, p.K);
	double got[MOB_MAX_COLUMNS], ref[MOB_MAX_COLUMNS], est[MOB_MAX_COLUMNS];
	double obs = 0, size = 0, err = -1, floor_v, r;
	int errcol = -1, c = 0;

	if (k->rho0)
		p.rho = 0;
	for (const mob_column *col = qd->cols; col->name; col++, c++)
		if (!strcmp(col->name, "err"))
			errcol = c;
	if (qd->row(&p, &rq, x, got) != GSL_SUCCESS) {
		t->failed++;
		print_set("FAILED", k, &p, dir, x, 0, 0);
		return 0;
	}
	/* the Arb reference gives up on some extreme points (sigma in the
	 * thousands): nothing to compare there, counted */
	if (qd->ref_row(&p, &rq, x, ref, est) != GSL_SUCCESS) {
		t->noref++;
		return 0;
	}
	err = got[errcol];
	for (int i = 0; i < c; i++) {
		double d = fabs(got[i] - ref[i]);
		double bound = est[i] == MOB_REF_ERRCOL ? err : est[i];

		if (est[i] == MOB_REF_EXACT || est[i] == MOB_REF_SKIP ||
		    (k->rho0 && est[i] != MOB_REF_ERRCOL))
			continue;
		if (!(d <= bound + REF_ROUNDING * fabs(ref[i]))) {
			t->dishonest++;
			print_set("DISHONEST", k, &p, dir, x, d, bound);
			fprintf(stderr, "  column %s: fast %.17g ref %.17g\n",
				qd->cols[i].name, got[i], ref[i]);
		}
		if (est[i] == MOB_REF_ERRCOL) {
			obs = fmax(obs, d);
			size = fmax(size, fabs(ref[i]));
			if (bound > 0)
				t->worst_under = fmax(t->worst_under, d / bound);
		}
	}
	floor_v = FLOOR_ULPS * MOB_EPS * size;
	if (obs < floor_v)
		t->floored++;
	r = err / fmax(obs, floor_v);
	if (re_negligible(k, &p, dir, x)) {
		t->re_small++;
		t->worst_re_small = fmax(t->worst_re_small, r);
		return 1;
	}
	if (!(r <= RATIO_MAX)) {
		t->loose++;
		if (t->loose <= 5)
			print_set("LOOSE", k, &p, dir, x, obs, err);
	}
	t->ratio[t->n++] = r;
	return 1;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double quantile(const double *v, long n, double q)
{
	return n ? v[(long)floor(q * (double)(n - 1))] : NAN;
}

static void report(const kind *k, tally *t)
{
	qsort(t->ratio, (size_t)t->n, sizeof(double), cmp_double);
	fprintf(stderr,
		"property %-18s n=%5ld err/max(obs,%g ulp): min %.3g q10 %.3g "
		"median %.3g q90 %.3g q99 %.3g max %.3g; floored %ld; "
		"largest obs/err %.3g; dishonest %ld, loose %ld, failed %ld, "
		"no reference %ld; Re mu/mu0 < 1e-6 |mu/mu0|: %ld (largest "
		"ratio %.3g)\n",
		k->name, t->n, FLOOR_ULPS, quantile(t->ratio, t->n, 0),
		quantile(t->ratio, t->n, 0.1), quantile(t->ratio, t->n, 0.5),
		quantile(t->ratio, t->n, 0.9), quantile(t->ratio, t->n, 0.99),
		quantile(t->ratio, t->n, 1), t->floored, t->worst_under,
		t->dishonest, t->loose, t->failed, t->noref, t->re_small,
		t->worst_re_small);
}

/* Under valgrind and the sanitizers a hundredth of the points
 * (scripts/check sets MOBSH_SKIP_HEAVY there: they look for memory
 * errors, not for a rare loose bound, which the native run covers). */
static long scaled_count(long n)
{
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");

	return heavy && *heavy ? (n + 99) / 100 : n;
}

static void run_kind(const kind *k)
{
	const char *only = getenv("MOB_PROPERTY_ONLY");
	long n = scaled_count(k->points);

	if (only && strcmp(only, k->name))
		return;
	tally t = { 0 };

	t.ratio = malloc((size_t)n * sizeof(double));
	ck_assert_ptr_nonnull(t.ratio);
	rng_state = k->seed;
	for (long i = 0; i < n; i++)
		check_point(k, &t);
	report(k, &t);
	free(t.ratio);
	ck_assert_msg(t.dishonest == 0, "%s: %ld points above their err",
		      k->name, t.dishonest);
	ck_assert_msg(t.loose == 0, "%s: %ld points with err > %g x observed",
		      k->name, t.loose, RATIO_MAX);
	ck_assert_msg(t.failed == 0, "%s: %ld points failed", k->name,
		      t.failed);
	ck_assert_msg(t.n >= n / 2, "%s: only %ld of %ld points evaluated",
		      k->name, t.n, n);
}

/* The kinds, with the decades of their variable: f over 1e-3 .. 1e9 Hz
 * (beyond, the unsteady bulk term is another engineer's), t over 1e-9 ..
 * 1e3 s. */
static const kind kinds[] = {
	{ "mobility.steady", MOB_Q_MOBILITY, MOB_STEADY, -3, 9, 5000, 1, 0 },
	{ "mobility.unsteady", MOB_Q_MOBILITY, MOB_UNSTEADY, -3, 9, 200, 2, 0 },
	{ "msd.steady", MOB_Q_MSD, MOB_STEADY, -9, 3, 400, 3, 0 },
	{ "vacf.steady", MOB_Q_VACF, MOB_STEADY, -9, 3, 3000, 4, 0 },
	{ "psd.steady", MOB_Q_PSD, MOB_STEADY, -3, 9, 5000, 5, 0 },
	{ "psd.unsteady", MOB_Q_PSD, MOB_UNSTEADY, -3, 9, 120, 6, 0 },
	{ "msd.fdt.rho0", MOB_Q_MSD, MOB_UNSTEADY, -9, 3, 24, 7, 1 },
};

START_TEST(test_kind)
{
	run_kind(&kinds[_i]);
}
END_TEST

static Suite *property_suite(void)
{
	Suite *s = suite_create("property");
	TCase *tc = tcase_create("err bounds the observed error, within 100x");

	tcase_set_timeout(tc, 600);
	tcase_add_loop_test(tc, test_kind, 0,
			    (int)(sizeof kinds / sizeof kinds[0]));
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(property_suite());
}
