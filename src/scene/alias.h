/* alias.h - the theory's power spectrum as a sampled trace sees it:
 * sampling every dt folds S(omega) onto the baseband |omega| <= pi/dt,
 *     S_d(omega) = sum_m S(omega + m Omega),   Omega = 2 pi/dt,
 * (Berg-Soerensen & Flyvbjerg, Rev. Sci. Instrum. 75, 594 (2004), eq. 9
 * for the Lorentzian), so that dt |X_k|^2/n of n samples has the mean
 * S_d(2 pi k/(n dt)) (two-sided, m^2 s, as the psd command).  One piece
 * of code for `simulate ... trap` (its circulant's eigenvalues are
 * S_d/dt) and `fit psd ... fs=` (the theory the data are compared with).
 * Numerics only: nothing here prints.
 *
 * How: S = L + D, with L the Lorentzian of a bead of constant mobility
 * mu_h (the steady model's high-frequency limit; 0 with inertia), whose
 * folded sum is closed (the Ornstein-Uhlenbeck process sampled at dt),
 * and D = S - L, which decays like omega^-4 (omega^-3.5 unsteady):
 *   - D at the baseband frequency itself is evaluated (mob_alias_psd) or,
 *     on a dense grid (mob_alias_grid), evaluated at the lowest
 *     MOB_ALIAS_DIRECT points and interpolated above from Chebyshev
 *     panels in ln omega (every singularity of S lies on the imaginary
 *     omega axis, pi/2 away in ln omega);
 *   - the images m != 0 of D: m = 1 .. 32 on both sides summed one by
 *     one, the rest as the midpoint rule's integral (Euler-Maclaurin: the
 *     rule's error f'/24 is counted); their sum is smooth over the
 *     baseband and is interpolated from 33 Chebyshev points, computed once
 *     per set by mob_alias_init.
 * Each interpolant's error is measured against the interpolant on every
 * other node, and all of it, with the theory's own error, goes into the
 * stated error. */
#ifndef MOB_ALIAS_H
#define MOB_ALIAS_H

#include <signal.h>
#include <stddef.h>
#include "model.h"

#define MOB_ALIAS_CHEB 32     /* Chebyshev intervals of an interpolant */
#define MOB_ALIAS_DIRECT 64   /* grid points evaluated one by one */

/* An interpolant over [lo, hi] from its values at the MOB_ALIAS_CHEB + 1
 * Chebyshev points of the second kind, with a bound on its error. */
typedef struct mob_alias_cheb {
	double lo, hi, err;
	double v[MOB_ALIAS_CHEB + 1];
	double x[MOB_ALIAS_CHEB + 1];  /* cos(pi i/MOB_ALIAS_CHEB) */
} mob_alias_cheb;

/* The nodes of c over [lo, hi] (its values c->v are the caller's). */
void mob_alias_cheb_init(mob_alias_cheb *c, double lo, double hi);
/* The i-th node, lo + (hi - lo)(1 + x_i)/2. */
double mob_alias_cheb_node(const mob_alias_cheb *c, int i);
/* The barycentric interpolant at x on every stride-th node (stride 2: the
 * interpolant of half the nodes). */
double mob_alias_cheb_eval(const mob_alias_cheb *c, double x, int stride);
/* The full interpolant against the half one at the nodes that one leaves
 * out: an overestimate of the full one's error. */
double mob_alias_cheb_half_error(const mob_alias_cheb *c);

/* The folded spectrum of one set, direction, model and K at step dt. */
typedef struct mob_alias {
	mob_params p;
	mob_dir dir;
	mob_model_kind model;
	double K;                /* the trap (0: free) */
	double dt, Omega;        /* Omega = 2 pi/dt */
	double kT, mu_h, gamma;  /* L: 2 kT mu_h/(omega^2 + gamma^2) */
	double lz_a, lz_em, lz_num; /* L's fold: its constants (alias.c) */
	mob_alias_cheb images;   /* sum over m != 0 of D(omega + m Omega) */
} mob_alias;

/* Prepares the fold of the psd of p (direction dir, model, trap K >= 0)
 * sampled at dt > 0: mu_h and the images' interpolant.  A GSL status
 * (the theory's, where it failed).  K = 0 is the free particle, whose
 * S = 2 kT Re mu/omega^2 is not integrable at 0: S_d is then finite for
 * omega > 0 only (times 4 sin^2(omega dt/2) it is the spectrum of the
 * increments, fit.h). */
int mob_alias_init(mob_alias *a, const mob_params *p, mob_dir dir,
		   mob_model_kind model, double K, double dt);

/* S_d(omega) for 0 <= omega <= Omega/2 (m^2 s) and a bound on its
 * error: L folded, D at omega itself, the images interpolated. */
int mob_alias_psd(const mob_alias *a, double omega, double *s, double *err);

/* S_d at omega[0..n) (each in (0, Omega/2]) into s[0..n), and the
 * largest relative error of a point (*relerr): D evaluated at each
 * point, or, when that costs more than the panels of mob_alias_grid over
 * [min omega, max omega] (n above MOB_ALIAS_MANY per panel), interpolated
 * from them.  A GSL status; *bad is the point where the theory failed. */
#define MOB_ALIAS_MANY 100
int mob_alias_psd_n(const mob_alias *a, const double *omega, size_t n,
		    double *s, double *relerr, size_t *bad);

/* S_d at the grid omega_j = j Omega/N, j = 0 .. N/2 (N even), into
 * s[0..N/2], and the largest relative error of a point (*relerr); the
 * point j = 0 is taken at 1e-20 of a step (S is continuous at 0).
 * cancel (may be NULL) is looked at before the loop.  A GSL status, or
 * -1 when cancelled. */
int mob_alias_grid(const mob_alias *a, size_t N, double *s, double *relerr,
		   volatile sig_atomic_t *cancel);

#endif
