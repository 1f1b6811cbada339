/* physics_checks.h - identities that every membrane model keeps, shared
 * by the suites of the membrane's parts (test_tension.c, test_viscous.c)
 * and of the exact solver (test_exact.c, test_exact_membrane.c): the
 * steady mobility is passive over a sweep of frequencies, the trapped
 * bead's PSD keeps equipartition, and the exact solver stays between
 * the free sphere and the hard wall.  Each check prints what failed
 * (tol.h's report for numbers) and returns 1 when it holds, 0 otherwise,
 * so a suite can run all its sets before it asserts. */
#ifndef MOB_TEST_PHYSICS_CHECKS_H
#define MOB_TEST_PHYSICS_CHECKS_H

#include "exact.h"
#include "model.h"
#include "params.h"

/* f = lo, lo step, lo step^2, ... while f < hi (Hz). */
typedef struct physics_sweep {
	double lo, hi, step;
} physics_sweep;

/* At every f of the sweep, mob_model_mobility succeeds (steady) and the
 * membrane only dissipates: every part of Delta mu/mu0 has Re <= 0 and
 * Im >= 0 (e^{+i omega t}), and Re mu/mu0 > 0.  wall, when not NULL,
 * gives per part a lower bound of Re Delta mu per mu0 R/z0 (the part's
 * hard wall; -INFINITY for none), with 1e-15 for the rounding of the
 * division by R/z0.  Names `what`, the direction, f and the part of the
 * first failure. */
int physics_passive(const char *what, const mob_params *p, mob_dir dir,
		    physics_sweep sweep, const double *wall);

/* (1/pi) int_0^inf S(omega) domega of the steady PSD in the set's trap
 * K: QAG (Gauss 41) in ln omega over [1e-10, 1e20] rad/s at relative
 * 1e-12.  The tails left out are below 1e-13 kT/K (test_model.c's
 * argument: S(0) 1e-10/pi below, 2 mu0 K/(pi 1e20) above). */
int physics_psd_integral(const mob_params *p, mob_dir dir, double *val,
			 double *err);

/* Equipartition: that integral is kB T/K within the relative tol. */
int physics_equipartition(const char *what, const mob_params *p,
			  mob_dir dir, double tol);

/* The exact solver (context c) for set p at f (Hz) keeps the bounds of a
 * passive membrane between nothing and the hard wall: 0 < mu/mu0 <= 1
 * (to 1e-12), mu/mu0 >= wall (the hard wall's, to 1e-8 relative), Im
 * Delta mu >= 0 (to 1e-12), and err below 1e-8 of mu on both parts.
 * Names `what` and f when it fails. */
int physics_exact_bounded(const char *what, const mob_exact_ctx *c,
			  const mob_params *p, double f, double wall);

/* The exact MSD (mob_model_msd_cached, steady order=exact, tables kept in
 * cache) of set p at time t into *exact, and its delta and alpha within
 * the absolute tol of first order's (far from the membrane, or where the
 * finite size does not enter).  Names `what` and t when it fails. */
int physics_exact_msd_is_first_order(const char *what, const mob_params *p,
				     mob_dir dir, double t,
				     mob_exact_cache *cache, double tol,
				     mob_msd *exact);

#endif
