/* test_fit.c - the fit of fit.h against data whose truth is known.
 *
 * Blocked spectra are simulated exactly from the theory: for a Gaussian
 * stationary process a raw periodogram point is exponential about the
 * spectrum, so the mean of n of them is Gamma(shape n, scale S/n)
 * (gsl_ran_gamma; the generator is GSL's mt19937 with the seed given,
 * so every run is the same).  The frequencies are those `estimate psd`
 * gives a trace of N samples at dt, blocked by B.
 *
 * Coverage: over many seeds the stated 95 % interval must hold the truth
 * in 90-99 % of the fits for each parameter, and the stated stderr must
 * agree with the scatter of the fitted values within 20 %.  The full
 * study (200 seeds) runs with MOBSH_COVERAGE=1 and prints its table; make
 * check runs 20 seeds with bounds as wide as 20 samples allow (below). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "alias.h"
#include "check_run.h"
#include "estimate.h"
#include "fit.h"
#include "model.h"
#include "simulate.h"

#define N_SAMPLES (1L << 20)   /* a 10.5 s trace at 100 kHz */
#define DT 1e-5
#define BLOCK 500

/* The rbc set with its trap (K = 1e-5 N/m), ka = C ks with C = 100. */
static mob_params truth(void)
{
	return mob_params_default();
}

/* The blocked frequencies and counts of estimate psd; returns how many. */
static size_t blocked_grid(double *f, double *n)
{
	size_t last = (size_t)N_SAMPLES / 2, k = 1, b = 0;
	double df = 1 / ((double)N_SAMPLES * DT);

	for (; k <= last; b++) {
		size_t m = 0;
		double sum = 0;

		for (; m < BLOCK && k <= last; m++, k++)
			sum += (double)k * df;
		f[b] = sum / (double)m;
		n[b] = (double)m;
	}
	return b;
}

#define MAX_POINTS ((size_t)N_SAMPLES / 2 / BLOCK + 1)

typedef struct sim {
	double f[MAX_POINTS], n[MAX_POINTS], y[MAX_POINTS], s[MAX_POINTS];
	size_t np;
} sim;

static void sim_init(sim *d, mob_dir dir, const mob_params *p)
{
	const mob_fit_model *m = mob_fit_model_find("psd");

	d->np = blocked_grid(d->f, d->n);
	for (size_t i = 0; i < d->np; i++)
		ck_assert_int_eq(m->eval(p, dir, d->f[i], &d->s[i]), 0);
}

static void simulate(sim *d, unsigned long seed)
{
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);

	gsl_rng_set(r, seed);
	for (size_t i = 0; i < d->np; i++)
		d->y[i] = gsl_ran_gamma(r, d->n[i], d->s[i] / d->n[i]);
	gsl_rng_free(r);
}

static mob_fit_key key(const char *name)
{
	mob_fit_key k = { mob_param_desc_find(name, strlen(name)),
			  mob_fit_extra_find(name, strlen(name)) };

	ck_assert(k.param || k.extra);
	return k;
}

/* Points of a blocked spectrum held elsewhere. */
typedef struct sim_view {
	double *f, *y, *n;
	size_t np;
} sim_view;

static mob_fit_problem problem_of(const sim_view *d, mob_dir dir,
				  const char **free, int nfree)
{
	mob_fit_problem pb;

	memset(&pb, 0, sizeof pb);
	pb.model = mob_fit_model_find("psd");
	pb.dir = dir;
	pb.start = truth();
	pb.C = 100;
	pb.nfree = nfree;
	for (int j = 0; j < nfree; j++)
		pb.free[j] = key(free[j]);
	pb.x = d->f;
	pb.y = d->y;
	pb.w = d->n;
	pb.weight = MOB_FIT_W_COUNT;
	pb.n = d->np;
	return pb;
}

static mob_fit_problem problem(sim *d, mob_dir dir, const char **free,
			       int nfree)
{
	sim_view v = { d->f, d->y, d->n, d->np };

	return problem_of(&v, dir, free, nfree);
}

/* What a coverage study adds up over its runs, for keys ks, kb, K. */
typedef struct tally {
	const char *title;
	int runs;
	double sum[3], sum2[3], se[3], hit[3];
} tally;

static const char *coverage_keys[] = { "ks", "kb", "K" };

static void tally_add(tally *t, const mob_fit_problem *pb,
		      const mob_fit_result *r, const mob_params *p)
{
	for (int j = 0; j < 3; j++) {
		double v = mob_param_get(p, pb->free[j].param);

		t->sum[j] += r->value[j];
		t->sum2[j] += r->value[j] * r->value[j];
		t->se[j] += r->stderr_[j];
		t->hit[j] += r->lo95[j] <= v && v <= r->hi95[j];
	}
	t->runs++;
}

/* Prints the table; cover[j] the fraction of intervals holding the
 * truth, ratio[j] mean stated stderr / scatter of the values. */
static void tally_report(const tally *t, const mob_params *p, double *cover,
			 double *ratio)
{
	int runs = t->runs;

	printf("# %s, %d runs\n", t->title, runs);
	printf("# param\ttruth\tmean\tscatter\tmean_stderr\tstderr/scatter\tcoverage95\n");
	for (int j = 0; j < 3; j++) {
		const char *name = coverage_keys[j];
		double mean = t->sum[j] / runs;
		double sd = sqrt((t->sum2[j] - runs * mean * mean) / (runs - 1));

		cover[j] = t->hit[j] / runs;
		ratio[j] = t->se[j] / runs / sd;
		printf("%s\t%.4g\t%.4g\t%.3g\t%.3g\t%.3f\t%.3f\n", name,
		       mob_param_get(p, mob_param_desc_find(name, strlen(name))),
		       mean, sd, t->se[j] / runs, ratio[j], cover[j]);
	}
	fflush(stdout);
}

/* The coverage study over seeds 1..runs of exact Gamma draws. */
static void coverage(int runs, double *cover, double *ratio)
{
	static sim d;
	mob_params p = truth();
	tally t = { "exact Gamma draws of the blocked spectrum", 0, { 0 },
		    { 0 }, { 0 }, { 0 } };

	sim_init(&d, MOB_PERP, &p);
	for (int s = 1; s <= runs; s++) {
		mob_fit_problem pb;
		mob_fit_result r;

		simulate(&d, (unsigned long)s);
		pb = problem(&d, MOB_PERP, coverage_keys, 3);
		ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
		tally_add(&t, &pb, &r, &p);
	}
	tally_report(&t, &p, cover, ratio);
}

/* The closed loop of the issue: a trapped bead simulated exactly
 * (simulate.h: the circulant's eigenvalues once, then per seed the very
 * path `simulate perp trap dt=10us n=N seed=s` writes), its blocked
 * periodogram (estimate.h, blocks=100, two-sided: `estimate psd
 * blocks=100`) and the fit of ks, kb, K with the theory folded at fs =
 * 1/dt (`fit psd ... fs=100kHz`), seeds 1..runs. */
static void closed_loop(int runs, size_t n, double *cover, double *ratio)
{
	mob_params p = truth();
	mob_sim_opts o = { MOB_PERP, 1, DT, n, 1, MOB_STEADY, MOB_BEND_EXACT };
	mob_psd_opts po = { DT, 100, MOB_WINDOW_NONE, 0, 1 };
	size_t N = mob_simulate_trap_size(&p, &o);
	size_t np = mob_estimate_psd_points(n, po.block);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	double *x = malloc(n * sizeof *x), *f = malloc(3 * np * sizeof *f);
	mob_est_point *pts = malloc(np * sizeof *pts);
	mob_sim_info info;
	tally t = { "closed loop: simulate perp trap -> estimate psd blocks=100 -> fit psd fs=1/dt",
		    0, { 0 }, { 0 }, { 0 }, { 0 } };

	ck_assert(lambda && x && f && pts);
	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	for (int s = 1; s <= runs; s++) {
		gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
		sim_view v = { f, f + np, f + 2 * np, np };
		mob_fit_problem pb;
		mob_fit_result res;

		gsl_rng_set(r, (unsigned long)s);
		ck_assert_int_eq(mob_simulate_from_eigs(lambda, N, r, x, n), 0);
		gsl_rng_free(r);
		ck_assert_int_eq(mob_estimate_psd(x, n, &po, pts), 0);
		for (size_t i = 0; i < np; i++) {
			v.f[i] = pts[i].x;
			v.y[i] = pts[i].val;
			v.n[i] = (double)pts[i].n;
		}
		pb = problem_of(&v, MOB_PERP, coverage_keys, 3);
		pb.fs = 1 / DT;
		ck_assert_int_eq(mob_fit_run(&pb, &res), MOB_FIT_OK);
		tally_add(&t, &pb, &res, &p);
	}
	tally_report(&t, &p, cover, ratio);
	free(lambda);
	free(x);
	free(f);
	free(pts);
}

/* fit traj's study: the same trajectories as closed_loop, fitted by the
 * Whittle likelihood of their raw periodogram (mob_fit_traj_points,
 * n_i = 1, folded at fs = 1/dt, stderr from the observed information). */
static void traj_loop(int runs, size_t n, double *cover, double *ratio)
{
	mob_params p = truth();
	mob_sim_opts o = { MOB_PERP, 1, DT, n, 1, MOB_STEADY, MOB_BEND_EXACT };
	size_t N = mob_simulate_trap_size(&p, &o);
	double *lambda = malloc((N / 2 + 1) * sizeof *lambda);
	double *x = malloc(n * sizeof *x), *ones = malloc(n * sizeof *ones);
	mob_sim_info info;
	tally t = { "fit traj: simulate perp trap -> Whittle likelihood, observed information",
		    0, { 0 }, { 0 }, { 0 }, { 0 } };

	ck_assert(lambda && x && ones);
	for (size_t i = 0; i < n; i++)
		ones[i] = 1;
	ck_assert_int_eq(mob_simulate_trap_eigs(&p, &o, N, lambda, &info, NULL), 0);
	for (int s = 1; s <= runs; s++) {
		gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
		sim_view v = { NULL, NULL, ones, 0 };
		mob_fit_problem pb;
		mob_fit_result res;

		gsl_rng_set(r, (unsigned long)s);
		ck_assert_int_eq(mob_simulate_from_eigs(lambda, N, r, x, n), 0);
		gsl_rng_free(r);
		ck_assert_int_eq(mob_fit_traj_points(x, n, DT, 0, &v.f, &v.y, &v.np), 0);
		pb = problem_of(&v, MOB_PERP, coverage_keys, 3);
		pb.fs = 1 / DT;
		pb.observed = 1;
		ck_assert_int_eq(mob_fit_run(&pb, &res), MOB_FIT_OK);
		ck_assert(res.observed);
		tally_add(&t, &pb, &res, &p);
		free(v.f);
		free(v.y);
	}
	tally_report(&t, &p, cover, ratio);
	free(lambda);
	free(x);
	free(ones);
}

/* The bounds of a coverage study of `runs` runs: 200 runs, the brief's
 * (90-99 %, 20 %); 20 runs: a binomial(20, 0.95) count is >= 16 with
 * probability 0.997, and a sample standard deviation of 20 values has a
 * relative scatter of 1/sqrt(38) = 16 %, so the ratio is held to 1 +- 0.4
 * (2.5 of those); 10 runs: >= 7 of 10 (probability 0.999) and 1 +- 0.6
 * (2.5 of 1/sqrt(18)). */
static void assert_coverage(int runs, const double *cover,
			    const double *ratio)
{
	int full = runs >= 200, few = runs < 20;
	double lo = full ? 0.90 : few ? 0.70 : 0.80, hi = full ? 0.99 : 1.0;
	double tol = full ? 0.20 : few ? 0.60 : 0.40;

	for (int j = 0; j < 3; j++) {
		ck_assert_msg(cover[j] >= lo && cover[j] <= hi,
			      "coverage %g of %s outside %g..%g", cover[j],
			      coverage_keys[j], lo, hi);
		ck_assert_msg(fabs(ratio[j] - 1) <= tol,
			      "stderr/scatter %g of %s beyond 1 +- %g",
			      ratio[j], coverage_keys[j], tol);
	}
}

/* The samples of a full study's trajectories: MOBSH_COVERAGE_SAMPLES or
 * def. */
static size_t samples(size_t def)
{
	const char *env = getenv("MOBSH_COVERAGE_SAMPLES");

	return env && atol(env) >= 1024 ? (size_t)atol(env) : def;
}

/* MOBSH_COVERAGE=closed: the study, 200 trajectories of 1e6
 * samples (about 1 s each); make check: 20 of 2^18 samples. */
START_TEST(test_closed_loop)
{
	const char *env = getenv("MOBSH_COVERAGE");
	int full = env && !strcmp(env, "closed");
	int runs = full ? 200 : 20;
	double cover[3], ratio[3];

	closed_loop(runs, full ? 1000000 : (size_t)1 << 18, cover, ratio);
	assert_coverage(runs, cover, ratio);
}
END_TEST

/* MOBSH_COVERAGE=traj: fit traj's study over 200 trajectories of 1e6
 * samples (MOBSH_COVERAGE_SAMPLES=N: of N; 1e6 take ~8 s of CPU each);
 * make check: 10 of 2^16 (about 11 s of CPU; 20 took 22 s). */
START_TEST(test_traj_loop)
{
	const char *env = getenv("MOBSH_COVERAGE");
	int full = env && !strcmp(env, "traj");
	int runs = full ? 200 : 10;
	double cover[3], ratio[3];

	traj_loop(runs, full ? samples(1000000) : (size_t)1 << 16, cover, ratio);
	assert_coverage(runs, cover, ratio);
}
END_TEST

/* MOBSH_COVERAGE=1: 200 seeds; make check: 20 (assert_coverage). */
START_TEST(test_coverage)
{
	const char *env = getenv("MOBSH_COVERAGE");
	int runs = env && !strcmp(env, "1") ? 200 : 20;
	double cover[3], ratio[3];

	coverage(runs, cover, ratio);
	assert_coverage(runs, cover, ratio);
}
END_TEST

/* Noise-free data (y = the theory itself) from a start 30 % off: the fit
 * must land on the truth.  The tolerance 1e-6 relative is what the
 * solver's step tolerance (1e-10 in log) and the forward-difference
 * Jacobian (relative error ~1e-8) leave, far above the rounding. */
START_TEST(test_exact_recovery)
{
	static const char *names[] = { "ks", "kb", "K", "scale" };
	static sim d;
	mob_params p = truth();
	mob_fit_problem pb;
	mob_fit_result r;

	sim_init(&d, MOB_PAR, &p);
	memcpy(d.y, d.s, d.np * sizeof d.y[0]);
	pb = problem(&d, MOB_PAR, names, 4);
	pb.start.ks *= 1.3;
	pb.start.kb *= 0.7;
	pb.start.K *= 1.3;
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
	for (int j = 0; j < 3; j++) {
		double t = mob_param_get(&p, pb.free[j].param);

		ck_assert_msg(fabs(r.value[j] / t - 1) < 1e-6,
			      "%s = %g, truth %g", names[j], r.value[j], t);
	}
	ck_assert_msg(fabs(r.scale - 1) < 1e-6, "scale = %g", r.scale);
	/* every key has an uncertainty, scale too: it ends at log 1 = 0,
	 * where a finite-difference step relative to u would vanish */
	for (int j = 0; j < 4; j++)
		ck_assert_msg(isfinite(r.stderr_[j]) && r.stderr_[j] > 0,
			      "stderr of %s = %g", names[j], r.stderr_[j]);
	ck_assert_msg(r.chi2 < 1e-6, "chi2 = %g of exact data", r.chi2);
	/* ka follows ks with the set's C */
	ck_assert(fabs(r.best.ka / r.best.ks - 100) < 1e-9);
}
END_TEST

/* Noise-free data that are the folded spectrum at fs = 1/DT (what a
 * periodogram of samples estimates): fitted with fs= from a start 30 %
 * off they give back the truth (tolerance as test_exact_recovery); the
 * same data fitted without folding do not (the images lift the spectrum
 * near Nyquist by a factor ~2, which an unfolded theory can only follow
 * with wrong moduli, or not at all). */
START_TEST(test_fold_recovery)
{
	static sim d;
	mob_params p = truth();
	const mob_fit_model *m = mob_fit_model_find("psd");
	mob_fit_problem pb;
	mob_fit_result r;
	size_t bad;
	int status;

	d.np = blocked_grid(d.f, d.n);
	ck_assert_int_eq(m->fold(&p, MOB_PERP, 1 / DT, d.f, d.np, d.y, &bad), 0);
	pb = problem(&d, MOB_PERP, coverage_keys, 3);
	pb.start.ks *= 1.3;
	pb.start.kb *= 0.7;
	pb.start.K *= 1.3;
	pb.fs = 1 / DT;
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
	for (int j = 0; j < 3; j++) {
		double t = mob_param_get(&p, pb.free[j].param);

		ck_assert_msg(fabs(r.value[j] / t - 1) < 1e-6,
			      "%s = %g, truth %g", coverage_keys[j], r.value[j], t);
	}
	pb.fs = 0;
	status = mob_fit_run(&pb, &r);
	ck_assert_msg(status != MOB_FIT_OK || fabs(r.value[0] / p.ks - 1) > 0.1,
		      "unfolded: ks = %g, truth %g", r.value[0], p.ks);
}
END_TEST

/* The fold at arbitrary points agrees with the fold on simulate's grid
 * (which test_simulate checks against a brute-force image sum), by both
 * of its paths: a few points (the theory at each) and many (interpolated
 * from panels in ln omega).  Tolerance: the stated relative errors of
 * the two sides added, plus 1e-12 for the rounding of the frequencies. */
START_TEST(test_fold_paths)
{
	enum { NGRID = 1 << 14, STRIDE = 3 };
	static double grid[NGRID / 2 + 1], omega[NGRID / 2], s[NGRID / 2];
	static const mob_dir dirs[] = { MOB_PAR, MOB_PERP };
	mob_params p = truth();

	for (int k = 0; k < 2; k++) {
		mob_alias a;
		double gerr, rel;
		size_t n = 0, bad;

		ck_assert_int_eq(mob_alias_init(&a, &p, dirs[k], MOB_STEADY, p.K, DT), 0);
		ck_assert_int_eq(mob_alias_grid(&a, NGRID, grid, &gerr, NULL), 0);
		for (size_t j = 1; j <= NGRID / 2; j += STRIDE)
			omega[n++] = a.Omega * (double)j / NGRID;
		for (int pass = 0; pass < 2; pass++) {
			size_t m = pass ? n : 12;  /* 12: direct; n: panels */

			ck_assert_int_eq(mob_alias_psd_n(&a, omega, m, s, &rel, &bad), 0);
			for (size_t i = 0; i < m; i++) {
				double g = grid[1 + i * STRIDE];

				ck_assert_msg(fabs(s[i] / g - 1) <= rel + gerr + 1e-12,
					      "pass %d, omega = %g: %.15g, grid %.15g (relerr %g + %g)",
					      pass, omega[i], s[i], g, rel, gerr);
			}
		}
	}
}
END_TEST

/* like=lsq against like=gamma on means of n = 4 exponential points:
 * y_i = S_i g_i with g ~ Gamma(4, 1/4), free=scale.  The Gamma
 * likelihood's scale is unbiased; BSF's least squares sum n (1 -
 * y/(a S))^2 is least at a = sum g^2/sum g, whose expectation is <g^2>/<g>
 * = 1 + 1/n = 1.25.  Tolerance: 4 stated stderr of each (~1.5 % for 1049
 * points of n = 4), around 1 and 1.25. */
START_TEST(test_like_lsq_bias)
{
	static const char *names[] = { "scale" };
	static sim d;
	mob_params p = truth();
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	double want[2] = { 1, 1.25 };

	sim_init(&d, MOB_PERP, &p);
	gsl_rng_set(rng, 11);
	for (size_t i = 0; i < d.np; i++) {
		d.n[i] = 4;
		d.y[i] = gsl_ran_gamma(rng, 4, d.s[i] / 4);
	}
	gsl_rng_free(rng);
	for (int lsq = 0; lsq < 2; lsq++) {
		mob_fit_problem pb = problem(&d, MOB_PERP, names, 1);
		mob_fit_result r;

		pb.like = lsq ? MOB_FIT_LIKE_LSQ : MOB_FIT_LIKE_GAMMA;
		ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
		ck_assert_msg(fabs(r.scale - want[lsq]) < 4 * r.stderr_[0],
			      "like=%s: scale = %g +- %g, expected %g",
			      lsq ? "lsq" : "gamma", r.scale, r.stderr_[0],
			      want[lsq]);
		if (lsq)
			ck_assert_int_eq(r.reweights, 1);
	}
}
END_TEST

/* C = ka/ks free with ks, in either order: ka = C ks is formed after
 * ks is put, so both orders recover the truth of noise-free parallel
 * data (which see ks and ka apart; tolerance as test_exact_recovery). */
START_TEST(test_ratio_C_after_ks)
{
	static const char *orders[2][3] = { { "C", "ks", "K" },
					    { "ks", "C", "K" } };
	static sim d;
	mob_params p = truth();

	p.ks = 6e-6;
	p.ka = 50 * p.ks;
	sim_init(&d, MOB_PAR, &p);
	memcpy(d.y, d.s, d.np * sizeof d.y[0]);
	for (int o = 0; o < 2; o++) {
		mob_fit_problem pb = problem(&d, MOB_PAR, orders[o], 3);
		mob_fit_result r;

		int c = o == 0 ? 0 : 1; /* where C is in the order */

		ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
		ck_assert_msg(fabs(r.best.ks / p.ks - 1) < 1e-6 &&
			      fabs(r.best.ka / p.ka - 1) < 1e-6,
			      "order %d: ks = %g, ka = %g", o, r.best.ks,
			      r.best.ka);
		/* the stated C is the set's ka/ks, not ka over the start's ks */
		ck_assert_msg(fabs(r.value[c] / 50 - 1) < 1e-6,
			      "order %d: C = %g, truth 50", o, r.value[c]);
	}
}
END_TEST

/* A noise floor added to exact data is found in its own unit. */
START_TEST(test_noise_floor)
{
	static const char *names[] = { "K", "noise" };
	static sim d;
	mob_params p = truth();
	mob_fit_problem pb;
	mob_fit_result r;
	double floor = 1e-24;

	sim_init(&d, MOB_PERP, &p);
	for (size_t i = 0; i < d.np; i++)
		d.y[i] = d.s[i] + floor;
	pb = problem(&d, MOB_PERP, names, 2);
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
	ck_assert_msg(fabs(r.noise / floor - 1) < 1e-6, "noise = %g", r.noise);
	ck_assert_msg(isfinite(r.stderr_[1]) && r.stderr_[1] > 0,
		      "stderr of noise = %g", r.stderr_[1]);
	ck_assert_msg(fabs(r.value[0] / p.K - 1) < 1e-6, "K = %g", r.value[0]);
}
END_TEST

/* Perpendicular motion sees ks and ka only through ks + ka (beta): the
 * two apart are not determined, and the condition number says so. */
START_TEST(test_singular_ks_ka)
{
	static const char *names[] = { "ks", "ka", "K" };
	static sim d;
	mob_params p = truth();
	mob_fit_problem pb;
	mob_fit_result r;

	sim_init(&d, MOB_PERP, &p);
	simulate(&d, 7);
	pb = problem(&d, MOB_PERP, names, 3);
	pb.C = NAN;
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
	ck_assert_msg(r.cond > MOB_FIT_SINGULAR, "cond = %g", r.cond);
	ck_assert(r.weak[0] && r.weak[1] && !r.weak[2]);
}
END_TEST

/* A stiff trap's spectrum fitted from the rbc set with free=ks, when the
 * data come from a hard wall: ks runs off to infinity, and the fit says
 * which key ran away instead of printing a value. */
START_TEST(test_runaway)
{
	static const char *names[] = { "ks" };
	static sim d;
	mob_params wall = truth();
	mob_fit_problem pb;
	mob_fit_result r;

	wall.ks = wall.ka = wall.kb = INFINITY;
	sim_init(&d, MOB_PAR, &wall);
	memcpy(d.y, d.s, d.np * sizeof d.y[0]);
	pb = problem(&d, MOB_PAR, names, 1);
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_RUNAWAY);
	ck_assert_int_eq(r.which, 0);
	ck_assert_msg(r.to > 1e2, "ks ran to %g", r.to);
}
END_TEST

/* A modulus of 0 cannot be fitted in log: the start is refused. */
START_TEST(test_bad_start)
{
	static const char *names[] = { "K", "ks" };
	static sim d;
	mob_params p = truth();
	mob_fit_problem pb;
	mob_fit_result r;

	sim_init(&d, MOB_PERP, &p);
	memcpy(d.y, d.s, d.np * sizeof d.y[0]);
	pb = problem(&d, MOB_PERP, names, 2);
	pb.start.ks = 0;
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_BAD_START);
	ck_assert_int_eq(r.which, 1);
}
END_TEST

/* Given errors are used as they are: y = theory + 1 err exactly gives
 * chi2 = n (minus what the fit absorbs: with scale free, the fit takes
 * up the common 1 % offset and chi2 drops near 0). */
START_TEST(test_given_errors)
{
	static const char *names[] = { "K" };
	static sim d;
	mob_params p = truth();
	mob_fit_problem pb;
	mob_fit_result r;
	double err[MAX_POINTS];

	sim_init(&d, MOB_PERP, &p);
	for (size_t i = 0; i < d.np; i++) {
		err[i] = 0.01 * d.s[i];
		d.y[i] = d.s[i] + ((i & 1) ? err[i] : -err[i]);
	}
	pb = problem(&d, MOB_PERP, names, 1);
	pb.w = err;
	pb.weight = MOB_FIT_W_ERR;
	ck_assert_int_eq(mob_fit_run(&pb, &r), MOB_FIT_OK);
	ck_assert_int_eq(r.reweights, 1);
	/* alternating +-1 err: the best K barely moves, chi2 ~ n (to 1 %) */
	ck_assert_msg(fabs(r.chi2 / (double)d.np - 1) < 0.01, "chi2 = %g over %zu",
		      r.chi2, d.np);
	ck_assert_uint_eq(r.dof, d.np - 1);
}
END_TEST

static Suite *suite(void)
{
	Suite *s = suite_create("fit");
	TCase *t = tcase_create("fit");

	tcase_set_timeout(t, 3600);
	tcase_add_test(t, test_exact_recovery);
	tcase_add_test(t, test_fold_recovery);
	tcase_add_test(t, test_fold_paths);
	tcase_add_test(t, test_like_lsq_bias);
	tcase_add_test(t, test_noise_floor);
	tcase_add_test(t, test_ratio_C_after_ks);
	tcase_add_test(t, test_singular_ks_ka);
	tcase_add_test(t, test_runaway);
	tcase_add_test(t, test_bad_start);
	tcase_add_test(t, test_given_errors);
	tcase_add_test(t, test_coverage);
	tcase_add_test(t, test_closed_loop);
	tcase_add_test(t, test_traj_loop);
	suite_add_tcase(s, t);
	return s;
}

int main(void)
{
	return mob_check_run(suite());
}
