/* estimate.c - blocked periodogram and time-averaged MSD of a trace
 * (estimate.h).  FFTW3 does the one transform of the whole trace. */
#include <math.h>
#include <string.h>
#include <stdint.h>
#include <sys/mman.h>
#include <fftw3.h>
#include "estimate.h"

void mob_estimate_huge_pages(void *p, size_t bytes)
{
#ifdef MADV_HUGEPAGE
	uintptr_t page = 4096, lo = ((uintptr_t)p + page - 1) & ~(page - 1);
	uintptr_t hi = ((uintptr_t)p + bytes) & ~(page - 1);

	if (hi > lo)
		(void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
#else
	(void)p;
	(void)bytes;
#endif
}

/* What a window does to the raw points: the correlation coefficients of
 * |X_k|^2 with |X_{k+1}|^2 and |X_{k+2}|^2 for a smooth spectrum.  For
 * Hann, X_k = Y_k/2 - (Y_{k-1} + Y_{k+1})/4 with Y the unwindowed
 * transform (independent between bins), so the complex correlations are
 * -2/3 and 1/6 and those of the powers their squares. */
typedef struct window_row {
	double rho1, rho2;
} window_row;

static const window_row windows[] = {
	[MOB_WINDOW_NONE] = { 0, 0 },
	[MOB_WINDOW_HANN] = { 4.0 / 9, 1.0 / 36 },
};

double mob_estimate_psd_relerr(mob_window w, size_t m)
{
	const window_row *r = &windows[w];
	double k = (double)m;
	double v = k + 2 * (k - 1) * r->rho1 + 2 * (k > 2 ? k - 2 : 0) * r->rho2;

	return sqrt(v) / k;
}

size_t mob_estimate_psd_points(size_t n, size_t block)
{
	if (n < 2 || block == 0)
		return 0;
	return (n / 2 + block - 1) / block;
}

/* in[j] = w_j (x_j - trend_j): the mean (and with detrend the
 * least-squares line in j) taken out, then the window applied; returns
 * the window's mean power W = (1/n) sum w_j^2. */
static double prepare(const double *x, size_t n, const mob_psd_opts *o,
		      double *in)
{
	double mean = 0, slope = 0, jbar = 0.5 * (double)(n - 1), power = 0;

	for (size_t j = 0; j < n; j++)
		mean += x[j];
	mean /= (double)n;
	if (o->detrend) {
		double sxy = 0, sxx = 0;

		for (size_t j = 0; j < n; j++) {
			double d = (double)j - jbar;

			sxy += d * (x[j] - mean);
			sxx += d * d;
		}
		slope = sxx > 0 ? sxy / sxx : 0;
	}
	for (size_t j = 0; j < n; j++) {
		double w = 1;

		if (o->window == MOB_WINDOW_HANN)
			w = 0.5 * (1 - cos(2 * M_PI * (double)j / (double)n));
		in[j] = w * (x[j] - mean - slope * ((double)j - jbar));
		power += w * w;
	}
	return power / (double)n;
}

/* Averages the raw points raw[1 .. n/2] in blocks into out. */
static void block_points(const double *raw, size_t n, const mob_psd_opts *o,
			 mob_est_point *out)
{
	size_t last = n / 2, k = 1;
	double df = 1 / ((double)n * o->dt), side = o->two_sided ? 0.5 : 1;

	for (size_t b = 0; k <= last; b++) {
		size_t m = 0;
		double sum = 0, fsum = 0;

		for (; m < o->block && k <= last; m++, k++) {
			sum += raw[k];
			fsum += (double)k * df;
		}
		out[b].x = fsum / (double)m;
		out[b].val = side * sum / (double)m;
		out[b].err = out[b].val * mob_estimate_psd_relerr(o->window, m);
		out[b].n = m;
	}
}

int mob_estimate_psd(const double *x, size_t n, const mob_psd_opts *o,
		     mob_est_point *out)
{
	size_t nc = n / 2 + 1;
	double *in, scale;
	fftw_complex *X;
	fftw_plan plan;

	if (n < 2 || o->block == 0)
		return -1;
	/* in place: the trace in the first n of 2 nc doubles, its transform
	 * over all of them (half the memory of two arrays, fewer faults) */
	in = fftw_malloc(2 * nc * sizeof *in);
	if (!in)
		return -1;
	mob_estimate_huge_pages(in, 2 * nc * sizeof *in);
	X = (fftw_complex *)in;
	/* FFTW_ESTIMATE plans without touching in, so it may be filled after */
	plan = fftw_plan_dft_r2c_1d((int)n, in, X, FFTW_ESTIMATE);
	if (!plan) {
		fftw_free(in);
		return -1;
	}
	scale = o->dt / ((double)n * prepare(x, n, o, in));
	fftw_execute(plan);
	fftw_destroy_plan(plan);
	/* the raw one-sided periodogram over in[1 .. n/2]: in[k] is written
	 * after X[k/2] (doubles 2k, 2k + 1 hold X[k]), never before its read */
	for (size_t k = 1; k < nc; k++) {
		double p2 = X[k][0] * X[k][0] + X[k][1] * X[k][1];

		in[k] = (2 * k == n ? 1 : 2) * scale * p2;
	}
	block_points(in, n, o, out);
	fftw_free(in);
	return 0;
}

/* sum_{h=1}^{L} h^p for p = 1, 2, 3. */
static double power_sum(double L, int p)
{
	switch (p) {
	case 1: return L * (L + 1) / 2;
	case 2: return L * (L + 1) * (2 * L + 1) / 6;
	default: return L * L * (L + 1) * (L + 1) / 4;
	}
}

double mob_estimate_msd_relvar(size_t m_, size_t n)
{
	/* Cov(d_i^2, d_j^2) = 2 Cov(d_i, d_j)^2 = 2 s^4 (m - |i-j|)_+^2 for
	 * Gaussian displacements d_i over m steps of variance s^2 each;
	 * sum (K - h)(m - h)^2 over h = 1 .. L expanded in powers of h. */
	double m = (double)m_, K = (double)(n - m_);
	double L = (double)(m_ < n - m_ ? m_ : n - m_) - 1;
	double sum = K * m * m +
		     2 * (K * m * m * L - (2 * m * K + m * m) * power_sum(L, 1) +
			  (K + 2 * m) * power_sum(L, 2) - power_sum(L, 3));

	return 2 * sum / (K * K * m * m);
}

size_t mob_estimate_msd_lags(size_t lo, size_t hi, size_t npts, size_t *lags)
{
	size_t k = 0;

	for (size_t i = 0; i < npts; i++) {
		double u = npts > 1 ? (double)i / (double)(npts - 1) : 0;
		size_t lag = (size_t)llround((double)lo *
					     pow((double)hi / (double)lo, u));

		if (lag < lo)
			lag = lo;
		if (lag > hi)
			lag = hi;
		if (k == 0 || lag > lags[k - 1])
			lags[k++] = lag;
	}
	return k;
}

void mob_estimate_msd(const double *x, size_t n, double dt,
		      const size_t *lags, size_t nlags, mob_est_point *out)
{
	for (size_t j = 0; j < nlags; j++) {
		size_t m = lags[j], K = n - m;
		double sum = 0;

		for (size_t i = 0; i < K; i++) {
			double d = x[i + m] - x[i];

			sum += d * d;
		}
		out[j].x = (double)m * dt;
		out[j].val = sum / (double)K;
		out[j].err = out[j].val * sqrt(mob_estimate_msd_relvar(m, n));
		out[j].n = K;
	}
}

int mob_estimate_grid_dt(const double *t, size_t n, double *dt, size_t *bad)
{
	double least = INFINITY;

	/* the shortest step is the grid's (a gap is longer, a repeat 0) */
	for (size_t i = 1; i < n; i++) {
		double step = t[i] - t[i - 1];

		if (!(step > 0)) {
			*dt = 0;
			*bad = i;
			return -1;
		}
		if (step < least)
			least = step;
	}
	for (size_t i = 1; i < n; i++) {
		if (!(t[i] - t[i - 1] <= 1.01 * least)) {
			*dt = least;
			*bad = i;
			return -1;
		}
	}
	*dt = (t[n - 1] - t[0]) / (double)(n - 1);
	*bad = 0;
	return 0;
}
