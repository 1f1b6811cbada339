/* fdt_panels.h - a second route to the FDT integrals of fdt.h, for
 * `verify msd model=unsteady`: the same two integrals (u = omega t,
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

#endif
