/* bulk.h - the bulk mobility of a sphere with fluid and particle inertia:
 * the exact Stokes admittance of an oscillating sphere (Stokes 1851;
 * Landau & Lifshitz, Fluid Mechanics §24) plus the particle's own mass,
 *
 *   gamma(omega)/gamma0 = 1 + sqrt(i omega tau_f) + i omega tau_m,
 *   tau_f = rho R^2/eta,  tau_m = m_eff/gamma0 = R^2 (rho + 2 rhop)/(9 eta),
 *
 * in the e^{+i omega t} convention of model.h (lambda = sqrt(omega
 * rho/eta), R lambda sqrt(i) = sqrt(i omega tau_f)); m_eff = m_p + m_f/2 is
 * the particle's mass with the added mass of the displaced fluid.  The
 * mobility mu/mu0 = gamma0/gamma is passive: Re gamma/gamma0 = 1 + R
 * lambda/sqrt 2 > 0 at every frequency, so Re mu > 0 (the paper's
 * exp(-R lambda sqrt(i)) is not: its real part changes sign at R lambda =
 * pi/sqrt 2, ~100 MHz for the rbc set).
 *
 * Time domain (Hinch, J. Fluid Mech. 72, 499 (1975); Clercx & Schram,
 * Phys. Rev. A 46, 1942 (1992)): in units of tau_m and with x = sqrt(s)
 * (Laplace variable s), mu/mu0 = 1/(x^2 + c x + 1), c = sqrt(tau_f/tau_m)
 * in [0, 3]; with x1, x2 the roots of x^2 + c x + 1 and
 * S_k(u) = [erfcx(-u) - sum_{n<k} u^n/Gamma(n/2+1)]/u^k, the quantities
 * Q_k(tau) = tau^{k/2} [x1 S_k(x1 sqrt tau) - x2 S_k(x2 sqrt tau)]/(x1 - x2)
 * give, at tau = t/tau_m:
 *   vacf  = phi(t)/phi(0+)         = Q_0,  phi(0+) = kB T/m_eff
 *   rate  = (dMSD/dt)/(2 D0)       = Q_2
 *   ratio = MSD/(2 D0 t)           = Q_4/tau.
 * Limits (tests/test_bulk.c): ratio -> tau/2 (MSD -> kB T t^2/m_eff) and
 * vacf -> 1 as t -> 0; vacf -> c/(2 sqrt(pi)) tau^{-3/2}, that is
 * phi(t) -> kB T/(12 rho (pi nu t)^{3/2}), and ratio -> 1 - 2 sqrt(tau_f/
 * (pi t)) as t -> inf.
 */
#ifndef MOB_BULK_H
#define MOB_BULK_H

#include <complex.h>
#include "params.h"
#include "result.h"

/* The two inertial times of a set, s (0 without fluid and particle mass;
 * tau_f = 0 without fluid). */
typedef struct mob_bulk_times {
	double tau_f, tau_m;
} mob_bulk_times;

mob_bulk_times mob_bulk_times_of(const mob_params *p);

/* mu/mu0 at angular frequency omega >= 0 (finite), with a bound on the
 * rounding of each part (the times' own rounding included: ~4 eps each);
 * exactly 1 at omega = 0 or without inertia. */
mob_cresult mob_bulk_ratio(double omega, mob_bulk_times bt);

/* mu/mu0 - 1 = -(gamma/gamma0 - 1) mu/mu0, with no cancellation (the
 * mobility table's bulk column). */
double complex mob_bulk_minus_one(double omega, mob_bulk_times bt);

/* The time domain above at t > 0 (INFINITY: ratio = rate = 1, vacf = 0;
 * no inertia: the same at every t).  GSL_EDOM for t <= 0 or NaN; GSL_ETOL
 * when the bound on ratio or rate exceeds 1e-8 relative (values and
 * honest errors still filled).  Accuracy (tests/test_bulk.c, against
 * the formula in Arb): ratio and rate within 1e-11, ~1e-14 at short and
 * long times; within 1e-9 near rhop = 5 rho/8, where the two roots meet
 * (c = 2) and divided differences become derivatives.  vacf, whose t^{-3/2} tail is what is left
 * of two O(t^{-1/2}) terms, keeps ~1e-13 t/tau_m relative accuracy at
 * long times (its err says so); ratio and rate lose nothing there. */
typedef struct mob_bulk_td {
	mob_result ratio, rate, vacf;
} mob_bulk_td;

int mob_bulk_time_e(double t, mob_bulk_times bt, mob_bulk_td *out);

#endif
