/* estimate.h - estimators over a measured (or simulated) position trace
 * x_0 .. x_{n-1} sampled every dt: the blocked periodogram and the
 * time-averaged MSD, each point with its standard error.  Numerics only:
 * nothing here prints or reads files (the shell's `estimate` does).
 *
 * Power spectrum (Berg-Soerensen & Flyvbjerg, Rev. Sci. Instrum. 75, 594
 * (2004)).  The trace minus its mean (or its least-squares line, detrend)
 * is transformed once over its whole length; the raw one-sided
 * periodogram at f_k = k/(n dt), k = 1 .. n/2, is
 *     P_k = 2 dt |X_k|^2 / (n W)     (the Nyquist point k = n/2: dt |X_k|^2/(n W))
 * with X_k = sum_j w_j x_j e^{-2 pi i jk/n} and W = (1/n) sum w_j^2 the
 * window's mean power (1 without a window), so that sum_k P_k df =
 * (1/n) sum x_j^2 (Parseval, df = 1/(n dt)) exactly without a window and
 * in expectation with one.  Blocking is BSF's "data compression by
 * blocking" of one spectrum (not the average of segment spectra): each
 * output point is the mean of `block` adjacent raw points, at the mean of
 * their frequencies; the last block holds what is left (its n says how
 * many).  A raw point is exponentially distributed about its expectation,
 * so the mean of n of them has relative standard error 1/sqrt(n):
 * err = psd/sqrt(n) without a window; a Hann window correlates
 * neighbouring points, and err grows to about psd sqrt(35/(18 n))
 * (mob_estimate_psd_relerr).  Two-sided (the theory's S(omega), m^2 s, with
 * int S domega/2pi = <x^2>) is P/2 at the same f. */
#ifndef MOB_ESTIMATE_H
#define MOB_ESTIMATE_H

#include <stddef.h>

typedef enum mob_window { MOB_WINDOW_NONE = 0, MOB_WINDOW_HANN } mob_window;

typedef struct mob_psd_opts {
	double dt;         /* sampling interval, s (> 0) */
	size_t block;      /* raw points per output point (>= 1) */
	mob_window window;
	int detrend;       /* remove the least-squares line, not only the mean */
	int two_sided;     /* S(omega) = P/2 instead of P(f) */
} mob_psd_opts;

/* One output point: f psd err n, or t msd err n. */
typedef struct mob_est_point {
	double x, val, err;
	size_t n;
} mob_est_point;

/* Asks the kernel for transparent huge pages over the whole pages of
 * p[0..bytes) (a buffer of a long trace): 1e7 samples touch 80 MB, 20000
 * page faults of 4 KiB, which on a virtual machine cost more than the
 * trace's transform.  Only advice: where there is none, nothing changes. */
void mob_estimate_huge_pages(void *p, size_t bytes);

/* The relative standard error of the mean of m adjacent raw points
 * under window w: 1/sqrt(m) for none. */
double mob_estimate_psd_relerr(mob_window w, size_t m);

/* The number of points the blocked periodogram of n samples has:
 * ceil((n/2) / block); 0 when n < 2. */
size_t mob_estimate_psd_points(size_t n, size_t block);

/* The blocked periodogram of x[0..n) into out (mob_estimate_psd_points
 * entries).  0, or -1 when memory ran out or n < 2.  x is not changed. */
int mob_estimate_psd(const double *x, size_t n, const mob_psd_opts *o,
		     mob_est_point *out);

/* Time-averaged MSD (one dimension) at integer lag m (in steps):
 *     msd(m) = 1/(n - m) sum_{i < n-m} (x_{i+m} - x_i)^2,
 * with err from the exact covariance of the squared displacements of
 * Brownian motion sampled at dt (Qian, Sheetz & Elson, Biophys. J. 60,
 * 910 (1991), whose formula is for two dimensions; in one dimension the
 * relative variance is twice theirs): see mob_estimate_msd_relvar.  For
 * another process (a trapped or subdiffusive bead) it is the
 * Brownian-motion value, a guide and not a bound. */

/* Relative variance Var[msd(m)]/<msd(m)>^2 of the time average of a
 * Brownian trace of n samples at lag m, 1 <= m < n; with K = n - m
 * displacements, sum over the overlaps h of (K - |h|)(m - |h|)^2, times
 * 2/(K m)^2.  For m <= K this is (4m^2K + 2K + m - m^3)/(3mK^2). */
double mob_estimate_msd_relvar(size_t m, size_t n);

/* Distinct integer lags, log-spaced from lo to hi steps (1 <= lo <= hi
 * < n), at most npts of them (rounding merges the short ones) into
 * lags[npts]; returns how many. */
size_t mob_estimate_msd_lags(size_t lo, size_t hi, size_t npts, size_t *lags);

/* The MSD of x[0..n) at lags[0..nlags) (each 1 <= lag < n) into out, t =
 * lag dt, n = the number of displacements averaged. */
void mob_estimate_msd(const double *x, size_t n, double dt,
		      const size_t *lags, size_t nlags, mob_est_point *out);

/* The sampling interval of times t[0..n) (n >= 2) that lie on an even
 * grid: every step t[i] - t[i-1] positive and within 1 % of the
 * shortest (a table printed with 10 digits rounds t of 1e8 steps by
 * 0.5 % of a step at most; a gap adds a whole step, a repeat has none);
 * then *dt = (t[n-1] - t[0])/(n-1).  0, or -1 with *bad the first row
 * off the grid and *dt the shortest step (0 when a step is not positive). */
int mob_estimate_grid_dt(const double *t, size_t n, double *dt, size_t *bad);

#endif
