/* guard.h - the positivity guard (issue 11 §6): a mobility whose real
 * part is <= 0 anywhere a request evaluates it means that the
 * first-order theory has failed there (a passive body has Re mu > 0 at
 * every frequency), and every consumer of the mobility (tables, scans,
 * figures) refuses the request before its first row, with a message that
 * names R/z0, where it failed, and what holds there instead.
 *
 * What is checked, per request:
 *  - the zero-frequency (hard-wall) value 1 + c R/z0 of the request's
 *    order: for the steady model it is also the least Re mu over all
 *    frequencies, so it alone decides a steady request.  At first order
 *    a theorem: every kernel's real part is largest in size at omega =
 *    0 and every weight has the wall's sign (parts.h).  At order=3|5 the
 *    eps^3, eps^5 terms and the products of two kernels have weights of
 *    the other or of both signs, so it is measured instead (test_order's
 *    test_zero_frequency_is_least; tools/guard_least_search.c, R/z0 up
 *    to 0.999, C and T_b/T_l over 16 decades): wherever the
 *    zero-frequency value is positive no frequency has less.  The one
 *    dip below it, perp order 5 from R/z0 ~ 0.93, lies where that value
 *    is already negative (below z0 = 1.1602R).  order=exact: its wall
 *    (Brenner, O'Neill) is the least, Re mu lying between wall and free
 *    sphere (test_exact's test_passive_everywhere, for its presets);
 *  - with fluid inertia, Re mu/mu0 at the frequencies the request
 *    evaluates: a frequency table's own points (up to MOB_GUARD_MAX_POINTS
 *    of them; a longer range is sampled GUARD_PER_DECADE times a decade),
 *    and for a time-domain quantity (msd, vacf, td, minalpha: an integral
 *    over every frequency) a grid over all frequencies where the set has
 *    a feature.  A grid can miss a dip narrower than its spacing; the
 *    mobility is smooth on the scale of a decade, whose tenth the grid
 *    resolves.  The time domain of bulk=paper is checked with the exact
 *    bulk: the paper's form exp(-R lambda sqrt(i)) is not passive itself
 *    (Re < 0 for R lambda from 2.2 to 6.7), its MSD is the closed form of
 *    that form, and it is kept only to redraw the paper's Fig. 7.  Not
 *    at order=exact: its rows are the converged solution of a passive
 *    problem (Re mu > 0 near contact up to sigma = 10: test_exact_unsteady's
 *    test_passive, test_exact_quantities' test_unsteady_psd_positive),
 *    and the look solved every point again with its part columns, three
 *    solves of 0.05-0.6 s each (psd: 15 solves for 3 points, 6 without);
 *  - a scan, at each of its points (the steady model: at its ends, since
 *    the zero-frequency value is independent of all but R/z0, falls
 *    with R/z0 at orders 1 and 5 and the exact wall, and at order 3,
 *    where it does not (perp: least 0.3505 at R/z0 = 0.866), is
 *    positive for every R/z0 < 1). */
#ifndef MOB_GUARD_H
#define MOB_GUARD_H

#include <stddef.h>
#include "series.h"

#define MOB_GUARD_MAX_POINTS 512

/* GSL_SUCCESS, or GSL_EDOM with the reason in msg. */
int mob_guard_check(const mob_params *p, const mob_request *rq, char *msg,
		    size_t n);

/* The least over every frequency (the zero-frequency value and, with
 * inertia, the grid) of Re mu/mu0 relative to the bulk's Re mu/mu0 (the
 * fraction of the bulk's dissipation left near the membrane; 1 + c R/z0
 * for the steady model, and positive exactly where Re mu is), and the
 * angular frequency where it is (0: at zero frequency).  GSL_SUCCESS or
 * the theory's status. */
int mob_guard_least(const mob_params *p, mob_dir dir, mob_model_kind model,
		    double *least, double *omega);

#endif
