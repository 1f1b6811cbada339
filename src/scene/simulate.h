/* simulate.h - exact Gaussian sample paths of the theory: a position
 * trace x_0 .. x_{n-1} at step dt whose covariance is the theory's, by
 * circulant embedding (Davies & Harte, Biometrika 74, 95 (1987);
 * Dietrich & Newsam, SIAM J. Sci. Comput. 18, 1088 (1997)), not by
 * integrating a Langevin equation.  Numerics only: nothing here prints.
 *
 * Free particle: the increments dx_k = x_{k+1} - x_k are stationary with
 *     c(k) = (MSD((k+1)dt) - 2 MSD(k dt) + MSD((k-1)dt))/2,
 * MSD(0) = 0, MSD(-t) = MSD(t), from the theory's MSD (model.h; with
 * model=unsteady the FDT integral, fdt.h): at each lag k < 64, and
 * beyond from Chebyshev panels in ln k (a factor 4 each, 33 nodes, c at
 * a node from the MSD at its three lags), since c is smooth there (its
 * singularities lie near |Im ln k| = pi/2, the MSD being analytic for
 * Re t > 0).  Each panel's error is measured against the interpolant on
 * every other node and goes into cerr (with the nodes' own error, that
 * of the MSD and the rounding of the difference, ~4 eps k MSD(dt) as
 * for a direct difference), so the covariance stays exact to its stated
 * bound (mob_sim_info.interp_err: 8e-9 of c(0) at 1e6 rbc samples, 2e-10
 * at 2e4; the interpolation alone is below 1e-10 of c(0), bench's
 * simulate_free line): 1e6 samples cost 757 MSD evaluations, not 1e6.  c(0..m), m = n - 1, is
 * embedded in a circulant of size 2m whose eigenvalues (a DCT-I, FFTW3)
 * must not be negative beyond the rounding and the covariance's own
 * error; then x_0 = 0 and x is the cumulative sum.
 *
 * Trapped bead (stiffness K of the set): the positions are stationary,
 * C(t) = int S(omega) e^{i omega t} domega/2pi with S the theory's PSD.
 * The theory has no closed form of C(t); sampling it at t = k dt aliases
 * the spectrum exactly:
 *     C(k dt) = int_{-pi/dt}^{pi/dt} S_d(omega) e^{i omega k dt} domega/2pi,
 *     S_d(omega) = sum_m S(omega + 2 pi m/dt),
 * and a circulant of size N whose eigenvalues are S_d(2 pi j/(N dt))/dt
 * (never negative: S > 0) has the covariance C_N(k) = sum_p C((k + pN)dt),
 * C wrapped around its period N dt.  So the generated path has the true
 * covariance up to two errors, both reported (mob_sim_info):
 *   - the fold's (alias.h, shared with `fit psd fs=`), in spec_relerr;
 *   - the wrap-around: N >= 2n, 65536 and N dt >= 64/(K mu(0)) (the slowest
 *     exponential relaxation); the membrane's power-law tails decay
 *     slower, so the size of C_N at lags N/2 - N/16 .. N/2 (where
 *     C_N ~ 2 C) estimates what wraps onto the lags of the path.
 * C_N(0) = (1/N) sum of the eigenvalues is the equipartition check: it
 * must be kT/K.
 *
 * Generator: GSL's gsl_rng_mt19937 seeded with `seed` (1 .. 2^32 - 1;
 * GSL maps 0 to its default 4357, so 0 is not taken), normal deviates by
 * gsl_ran_gaussian_ziggurat (Marsaglia & Tsang), drawn in a fixed order:
 * the same seed gives the same path on every machine (up to the last
 * bits of libm's log/exp in the ziggurat's rare tail draws and FFTW's
 * rounding).
 */
#ifndef MOB_SIMULATE_H
#define MOB_SIMULATE_H

#include <signal.h>
#include <stddef.h>
#include <gsl/gsl_rng.h>
#include "model.h"

#define MOB_SIM_MAX_N 100000000L  /* samples of one path */
#define MOB_SIM_MAX_FFT (1L << 28) /* the trap's circulant (2n at most) */

typedef struct mob_sim_opts {
	mob_dir dir;
	int trap;                /* the bead in the set's trap K */
	double dt;               /* > 0, s */
	size_t n;                /* samples, >= 2 */
	unsigned long seed;      /* 1 .. 2^32 - 1 */
	mob_model_kind model;
	mob_bending_kind bending;
} mob_sim_opts;

/* Statuses (0 is success). */
enum {
	MOB_SIM_EDOM = 1,   /* n < 2, dt <= 0, seed 0, trap with K <= 0 */
	MOB_SIM_ENOMEM,
	MOB_SIM_ETHEORY,    /* the theory failed at fail_x (s or rad/s) */
	MOB_SIM_ENEGEIG,    /* an embedding eigenvalue below -tol */
	MOB_SIM_ECANCEL
};

/* What a run did and how exact it is. */
typedef struct mob_sim_info {
	size_t N;            /* circulant size */
	double min_eig;      /* the smallest eigenvalue (m^2) */
	double max_eig;
	double eig_tol;      /* what rounding and the covariance's error allow */
	double var_theory;   /* c(0) = MSD(dt) (free) or kT/K (trap), m^2 */
	double var_embedded; /* the generated process's variance (1/N) sum lambda */
	double spec_relerr;  /* trap: relative error estimate of S_d (images) */
	double wrap_relerr;  /* trap: wrap-around estimate, relative to kT/K */
	int theory_status;   /* the GSL status when ETHEORY */
	double fail_x;       /* where */
	size_t msd_calls;    /* free: evaluations of the theory's msd */
	double interp_err;   /* free: the largest error bound of an
			      * interpolated c(k), m^2 (0: none) */
} mob_sim_info;

/* The eigenvalues lambda[0..m] of the symmetric circulant of size 2m
 * (m >= 1) whose first row is c[0..m], c[m-1], .., c[1]:
 *     lambda_j = c_0 + (-1)^j c_m + 2 sum_{k=1}^{m-1} c_k cos(pi jk/m),
 * and the smallest.  With tol >= 0, eigenvalues in [-tol, 0) are set to
 * 0 and MOB_SIM_ENEGEIG is returned (lambda filled, *min_eig the
 * smallest) when one is below -tol.  0 or MOB_SIM_ENOMEM. */
int mob_simulate_embed(const double *c, size_t m, double tol, double *lambda,
		       double *min_eig);

/* The rounding bound of mob_simulate_embed's eigenvalues for c[0..m]
 * with errors cerr[0..m] (NULL: exact): 2 sum (cerr_k + 4 eps log2(2m)
 * |c_k|). */
double mob_simulate_embed_tol(const double *c, const double *cerr, size_t m);

/* x[0..n) (n <= N) of the stationary Gaussian process whose circulant
 * of even size N has eigenvalues lambda[0..N/2] (>= 0): the deviates of
 * r drawn in the order j = 0 (one), 1 .. N/2 - 1 (real, imaginary), N/2
 * (one), weighted by sqrt(lambda_j) and transformed once.  0 or
 * MOB_SIM_ENOMEM. */
int mob_simulate_from_eigs(const double *lambda, size_t N, gsl_rng *r,
			   double *x, size_t n);

/* The free increments' covariance c[0..m] (m^2) at step dt and a bound
 * cerr[0..m] on its error (cerr may be NULL), from the theory's MSD. */
int mob_simulate_free_cov(const mob_params *p, const mob_sim_opts *o,
			  size_t m, double *c, double *cerr,
			  mob_sim_info *info,
			  volatile sig_atomic_t *cancel);

/* The trap's circulant size for o (a power of two, see above). */
size_t mob_simulate_trap_size(const mob_params *p, const mob_sim_opts *o);

/* The trap's eigenvalues lambda[0..N/2] = S_d(2 pi j/(N dt))/dt, with
 * info->spec_relerr. */
int mob_simulate_trap_eigs(const mob_params *p, const mob_sim_opts *o,
			   size_t N, double *lambda, mob_sim_info *info,
			   volatile sig_atomic_t *cancel);

/* The covariance C_N(0..N/2) the eigenvalues lambda[0..N/2] of a
 * circulant of size N stand for (the inverse of mob_simulate_embed). */
int mob_simulate_covariance(const double *lambda, size_t N, double *c);

/* The path x[0..o->n) (m) of o for the set p; info says how exact it
 * is (and where it failed).  cancel (may be NULL) is looked at while the
 * theory is evaluated. */
int mob_simulate(const mob_params *p, const mob_sim_opts *o, double *x,
		 mob_sim_info *info, volatile sig_atomic_t *cancel);

#endif
