/* fdt_panels.h - a second route to the FDT integrals of fdt.h, for
 * `verify msd model=unsteady` and order=exact: the same two integrals (u = omega t,
 * F(u) = Re m(u/t))
 *
 *   C = int_0^inf F (1 - cos u)/u^2 du,  S = int_0^inf F sin u/u du,
 *   ratio = MSD/(2 D0 t) = (2/pi) C,     alpha = S/C,
 *
 * by fixed rules that share nothing with fdt.c's adaptive panels, QAWO
 * and flatness test:
 *
 *   [0, U0]       U0 = 1e-12: the kernels are 1/2 and 1, F(U0) times U0;
 *   [U0, pi]      Gauss-Legendre on panels of width 1 in ln u (F's
 *                 features have a fixed width in ln u: poles of the
 *                 membrane's and the bulk's kernels lie pi/2 off the axis);
 *   [pi, A]       Gauss-Legendre per half period, A = 2 pi K (K = 32);
 *   [A, inf)      C: int F/u^2 on panels in ln u (until the panels add
 *                 nothing) minus int F cos u/u^2 by its asymptotic series
 *                 -f'(A) + f'''(A) (f = F/u^2, sin A = 0, cos A = 1);
 *                 S: f(A) - f''(A) + f''''(A) (f = F/u), derivatives by
 *                 seven-point central differences of step A/10.  The
 *                 series holds where F is smooth on the scale of a
 *                 period, which it is beyond u = A (its features are
 *                 ~1 wide in ln u); its next term, ~720 F/A^7 ~ 4e-14
 *                 relative, is added to err.
 *
 * Each panel is summed with 10 and with 12 nodes; the 12-node value is
 * kept and the difference is its error bound (the 10-node rule's error,
 * larger than the 12-node one's for analytic integrands), plus the
 * callback's err times the kernel's weight, plus the rounding of the sums.
 * Cost: ~3000 callback evaluations per t (~0.6 s for the unsteady
 * membrane).  Statuses as mob_fdt_msd_e (GSL_EDOM for t not positive or
 * not finite, the callback's own, GSL_ERANGE for a non-finite Re m). */
#ifndef MOB_FDT_PANELS_H
#define MOB_FDT_PANELS_H

#include "fdt.h"

int mob_fdt_panels_e(mob_fdt_mobility f, void *ctx, double t,
		     mob_result *ratio, mob_result *alpha);

/* The VACF per D0 for `verify vacf order=exact`, the cosine transform of
 * the mobility itself (not fdt.c's sine transform of its slope):
 *
 *   phi(t)/D0 = (2/pi) int_0^inf (Re m(omega) - m_inf) cos(omega t) domega
 *             = (2/(pi t)) int_0^inf G cos u du,  G(u) = F(u) - m_inf,
 *
 * m_inf the limit of Re m at high frequency, whose delta at t = 0 is not
 * phi(t > 0) (the bulk's 1 and a hard part's constant).  The same panels
 * as above on [0, 64 pi]; beyond, -G'(A) + G'''(A), which needs G -> 0
 * smoothly (G ~ omega^-2 beyond a membrane's kernels).  err: the rules'
 * differences, the callback's err under |cos u|, the tail's next term,
 * and the rounding of the sum of |terms| (the oscillating panels cancel
 * where G is flat over them, at t beyond the slowest time scale).
 * ~2000 callback evaluations.  GSL_EDOM for t not positive or not
 * finite, m_inf not finite, f or phi NULL; the callback's status;
 * GSL_ERANGE for a non-finite Re m. */
int mob_fdt_panels_vacf_e(mob_fdt_mobility f, void *ctx, double t,
			  double m_inf, mob_result *phi);

#endif
