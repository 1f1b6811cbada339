/* bench.c - each method timed on one core over a log range of its
 * variable, and its error measured against the Arb references on a
 * sample of the same range, in the same run. */
#include <math.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "bench.h"
#include "closed.h"
#include "reference.h"
#include "unsteady.h"
#include "model.h"
#include "series.h"
#include "table.h"
#include "verify.h"

typedef struct bench_case {
	const char *name;
	long points;     /* timed points at scale 1 */
	double lo, hi;   /* log range of the variable */
	long samples;    /* points compared with the reference */
	int (*run)(const mob_params *p, double x, double *acc);
	int (*error)(const mob_params *p, double x, double *relerr);
} bench_case;

static double now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* All four parts, both directions, at frequency x (Hz). */
static int run_mobility(const mob_params *p, double f, double *acc)
{
	mob_mobility a, b;
	int s1 = mob_model_mobility(p, MOB_PAR, 2 * M_PI * f, MOB_STEADY, &a);
	int s2 = mob_model_mobility(p, MOB_PERP, 2 * M_PI * f, MOB_STEADY, &b);

	*acc += creal(a.total.val) + cimag(b.total.val);
	return s1 ? s1 : s2;
}

static double part_err(mob_cresult got, double complex want)
{
	return fmax(mob_verify_relerr(creal(got.val), creal(want)),
		    mob_verify_relerr(cimag(got.val), cimag(want)));
}

static int mobility_err_dir(const mob_params *p, mob_dir dir, double omega,
			    mob_model_kind model, double *err)
{
	double complex rs, rb;
	mob_mobility m;
	int status = mob_model_mobility(p, dir, omega, model, &m);

	if (!status)
		status = mob_verify_ref_mobility(p, dir, omega, model, &rs, &rb);
	*err = fmax(part_err(m.part[0], rs), part_err(m.part[1], rb));
	return status;
}

static int err_mobility(const mob_params *p, double f, double *err)
{
	double e1, e2;
	int s1 = mobility_err_dir(p, MOB_PAR, 2 * M_PI * f, MOB_STEADY, &e1);
	int s2 = mobility_err_dir(p, MOB_PERP, 2 * M_PI * f, MOB_STEADY, &e2);

	*err = fmax(e1, e2);
	return s1 ? s1 : s2;
}

/* The same four parts through the closed forms and expint (closed.h). */
static int closed_parts(const mob_params *p, double f, mob_cresult *r)
{
	double w = 2 * M_PI * f, b = mob_beta(p, w), bb = mob_beta_b(p, w);
	int s[4];

	s[0] = mob_closed_par_shear_e(b, mob_beta_t(p, w), &r[0]);
	s[1] = mob_closed_par_bending_e(bb, &r[1]);
	s[2] = mob_closed_perp_shear_e(b, &r[2]);
	s[3] = mob_closed_perp_bending_e(bb, &r[3]);
	return s[0] ? s[0] : s[1] ? s[1] : s[2] ? s[2] : s[3];
}

static int run_closed(const mob_params *p, double f, double *acc)
{
	mob_cresult r[4];
	int s = closed_parts(p, f, r);

	*acc += creal(r[0].val) + cimag(r[3].val);
	return s;
}

static int err_closed(const mob_params *p, double f, double *err)
{
	double w = 2 * M_PI * f, b = mob_beta(p, w), bb = mob_beta_b(p, w);
	double complex v[4];
	mob_cresult r[4];
	int s = closed_parts(p, f, r);

	s = s ? s : mob_ref_steady_par_shear(b, mob_beta_t(p, w), &v[0]);
	s = s ? s : mob_ref_steady_par_bending(bb, &v[1]);
	s = s ? s : mob_ref_steady_perp_shear(b, &v[2]);
	s = s ? s : mob_ref_steady_perp_bending(bb, &v[3]);
	*err = 0;
	for (int k = 0; k < 4; k++)
		*err = fmax(*err, part_err(r[k], v[k]));
	return s;
}

/* The perpendicular unsteady parts at a given quadrature tolerance. */
static int unsteady_at(const mob_params *p, double f, double tol,
		       mob_cresult *shear, mob_cresult *bend)
{
	double w = 2 * M_PI * f, sigma = mob_sigma(p, w);
	int s1 = mob_unsteady_perp_shear_e(mob_beta(p, w), sigma, tol, shear);
	int s2 = mob_unsteady_perp_bending_e(mob_beta_b(p, w), sigma, tol, bend);

	return s1 ? s1 : s2;
}

static int unsteady_err_at(const mob_params *p, double f, double tol,
			   double *err)
{
	double w = 2 * M_PI * f, sigma = mob_sigma(p, w);
	double complex vs, vb;
	mob_cresult s, b;
	int st = unsteady_at(p, f, tol, &s, &b);

	st = st ? st : mob_ref_unsteady_perp_shear(mob_beta(p, w), sigma, &vs);
	st = st ? st : mob_ref_unsteady_perp_bending(mob_beta_b(p, w), sigma, &vb);
	*err = fmax(part_err(s, vs), part_err(b, vb));
	return st;
}

#define UNSTEADY_AT(name, tol)                                               \
	static int run_##name(const mob_params *p, double f, double *acc)     \
	{                                                                     \
		mob_cresult s, b;                                             \
		int st = unsteady_at(p, f, tol, &s, &b);                      \
		*acc += creal(s.val + b.val);                                 \
		return st;                                                    \
	}                                                                     \
	static int err_##name(const mob_params *p, double f, double *err)     \
	{                                                                     \
		return unsteady_err_at(p, f, tol, err);                       \
	}
UNSTEADY_AT(unsteady_1e6, 1e-6)
UNSTEADY_AT(unsteady_1e10, 1e-10)

static int run_unsteady(const mob_params *p, double f, double *acc)
{
	mob_mobility m;
	int s = mob_model_mobility(p, MOB_PERP, 2 * M_PI * f, MOB_UNSTEADY, &m);

	*acc += creal(m.total.val);
	return s;
}

static int err_unsteady(const mob_params *p, double f, double *err)
{
	return mobility_err_dir(p, MOB_PERP, 2 * M_PI * f, MOB_UNSTEADY, err);
}

static int run_msd(const mob_params *p, mob_dir dir, mob_bending_kind b,
		   double t, double *acc)
{
	mob_msd m;
	int s = mob_model_msd(p, dir, t, b, MOB_STEADY, &m);

	*acc += m.alpha.val;
	return s;
}

/* Relative error of Delta and absolute error of alpha, the larger. */
static int err_msd(const mob_params *p, mob_dir dir, mob_bending_kind b,
		   double t, double *err)
{
	double delta, tdp;
	mob_msd m;
	int status = mob_model_msd(p, dir, t, b, MOB_STEADY, &m);

	if (!status)
		status = mob_verify_ref_delta(p, dir, t, &delta, &tdp);
	*err = fmax(mob_verify_relerr(m.delta.val, delta),
		    fabs(m.alpha.val - (1 - tdp / (1 - delta))));
	return status;
}

static int run_msd_par(const mob_params *p, double t, double *acc)
{
	return run_msd(p, MOB_PAR, MOB_BEND_EXACT, t, acc);
}
static int err_msd_par(const mob_params *p, double t, double *err)
{
	return err_msd(p, MOB_PAR, MOB_BEND_EXACT, t, err);
}
static int run_msd_perp(const mob_params *p, double t, double *acc)
{
	return run_msd(p, MOB_PERP, MOB_BEND_EXACT, t, acc);
}
static int err_msd_perp(const mob_params *p, double t, double *err)
{
	return err_msd(p, MOB_PERP, MOB_BEND_EXACT, t, err);
}
static int run_msd_fit(const mob_params *p, double t, double *acc)
{
	return run_msd(p, MOB_PERP, MOB_BEND_FIT, t, acc);
}
static int err_msd_fit(const mob_params *p, double t, double *err)
{
	return err_msd(p, MOB_PERP, MOB_BEND_FIT, t, err);
}

static int run_vacf(const mob_params *p, double t, double *acc)
{
	mob_vacf v;
	int s = mob_model_vacf(p, MOB_PERP, t, MOB_BEND_EXACT, &v);

	*acc += v.phi.val;
	return s;
}

static int err_vacf(const mob_params *p, double t, double *err)
{
	double phi;
	mob_vacf v;
	int status = mob_model_vacf(p, MOB_PERP, t, MOB_BEND_EXACT, &v);

	if (!status)
		status = mob_verify_ref_vacf(p, MOB_PERP, t, &phi);
	*err = mob_verify_relerr(v.phi.val, phi);
	return status;
}

static int run_psd(const mob_params *p, double f, double *acc)
{
	mob_psd s;
	int st = mob_model_psd(p, MOB_PAR, 2 * M_PI * f, p->K, MOB_STEADY, &s);

	*acc += s.psd.val;
	return st;
}

static int err_psd(const mob_params *p, double f, double *err)
{
	double complex rs, rb;
	double omega = 2 * M_PI * f;
	mob_psd s;
	int status = mob_model_psd(p, MOB_PAR, omega, p->K, MOB_STEADY, &s);

	if (!status)
		status = mob_verify_ref_mobility(p, MOB_PAR, omega, MOB_STEADY,
						 &rs, &rb);
	*err = mob_verify_relerr(s.psd.val,
				 mob_model_psd_of(p, omega, p->K, 1 + rs + rb));
	return status;
}

static const bench_case cases[] = {
	{ "mobility", 200000, 1e-2, 1e10, 60, run_mobility, err_mobility },
	{ "msd_par", 20000, 1e-9, 1e2, 30, run_msd_par, err_msd_par },
	{ "msd_perp", 20000, 1e-9, 1e2, 30, run_msd_perp, err_msd_perp },
	{ "msd_perp_fit", 200000, 1e-9, 1e2, 30, run_msd_fit, err_msd_fit },
	{ "vacf_perp", 20000, 1e-9, 1e2, 30, run_vacf, err_vacf },
	{ "psd", 200000, 1e-1, 1e7, 30, run_psd, err_psd },
	{ "unsteady", 400, 1, 1e8, 6, run_unsteady, err_unsteady },
	{ "unsteady_tol1e-6", 400, 1, 1e8, 6, run_unsteady_1e6, err_unsteady_1e6 },
	{ "unsteady_tol1e-10", 400, 1, 1e8, 6, run_unsteady_1e10, err_unsteady_1e10 },
	{ "mobility_closed", 20000, 1e-2, 1e10, 60, run_closed, err_closed },
};

static int cancelled(volatile sig_atomic_t *cancel)
{
	return cancel && *cancel;
}

/* The flag is read every 64 points: a few microseconds to milliseconds
 * (unsteady) apart, and too rare to show in the timing. */
static int bench_one(const bench_case *c, const mob_params *p, double scale,
		     volatile sig_atomic_t *cancel, double *row)
{
	long n = (long)fmax(1, c->points * scale);
	mob_range r = { c->lo, c->hi, n, 0 };
	mob_range rs = { c->lo, c->hi, c->samples, 0 };
	double acc = 0, t0, t1, maxerr = 0;

	t0 = now();
	for (long i = 0; i < n; i++) {
		if (i % 64 == 0 && cancelled(cancel))
			return MOB_BENCH_CANCELLED;
		if (c->run(p, mob_range_at(&r, i), &acc))
			return MOB_BENCH_FAILED;
	}
	t1 = now();
	for (long i = 0; i < c->samples; i++) {
		double err;

		if (cancelled(cancel))
			return MOB_BENCH_CANCELLED;
		if (c->error(p, mob_range_at(&rs, i), &err))
			return MOB_BENCH_FAILED;
		maxerr = fmax(maxerr, err);
	}
	row[0] = (double)n;
	row[1] = 1e9 * (t1 - t0) / (double)n + 0 * acc;
	row[2] = maxerr;
	return 0;
}

/* The longest case name: the width of the text column. */
static int longest_name(void)
{
	int w = 0;

	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		if ((int)strlen(cases[i].name) > w)
			w = (int)strlen(cases[i].name);
	return w;
}

int mob_bench_run(FILE *out, mob_table_fmt fmt, int precision,
		  int first_table, double scale,
		  volatile sig_atomic_t *cancel)
{
	static const char *cols[] = { "name", "points", "ns_per_point",
				      "maxrelerr" };
	static const char *units[] = { "-", "1", "ns", "1" };
	int digits = precision < 6 ? precision : 6;
	int widths[4] = { longest_name(), 0, 0, mob_table_number_width(3) };
	mob_params p = mob_params_default();
	char buf[3][64];
	mob_table t;

	/* the numbers have at most 6 digits: the columns are as narrow */
	mob_table_begin_widths(&t, out, fmt, digits, cols, units, widths, 4,
			       first_table);
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const char *cells[4] = { cases[i].name, buf[0], buf[1], buf[2] };
		double row[3];
		int status = bench_one(&cases[i], &p, scale, cancel, row);

		if (status)
			return status;
		for (int k = 0; k < 3; k++)
			mob_table_format(buf[k], sizeof buf[k], row[k],
					 k == 2 ? 3 : digits);
		mob_table_row_cells(&t, cells, 4);
		fflush(out);
	}
	return 0;
}
