/* exact_unsteady.c - the exact finite-size solver with fluid inertia
 * (exact_unsteady.h). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact_unsteady.h"

double complex mob_exact_unsteady_alpha(double lambda)
{
	return lambda * (1 + I) / M_SQRT2;
}

/* at_l = i_{l+1}/(alpha i_l) for l = 0..L by the backward recurrence
 * at_l = 1/((2l+3) + alpha^2 at_{l+1}) (from i_{l-1} - i_{l+1} =
 * (2l+1) i_l/alpha), started far enough beyond L that the start's error
 * has decayed like prod (alpha/2n)^2 below rounding. */
static void interior_ratios(double complex alpha, int L, double complex *at)
{
	double complex a2 = alpha * alpha, t;
	int N = L + 40 + (int)(4 * cabs(alpha));

	t = 1.0 / (2 * N + 3);
	for (int l = N - 1; l >= 0; l--) {
		t = 1 / ((2 * l + 3) + a2 * t);
		if (l <= L)
			at[l] = t;
	}
}

/* bt_l = k_{l-1}/(alpha k_l) = 1/b_{l-1} for l = 1..L, with b_l =
 * alpha k_{l+1}/k_l: b_0 = 1 + alpha and b_l = (2l+1) + alpha^2/b_{l-1}
 * (k_{l+1} = k_{l-1} + (2l+1) k_l/alpha), forward: k_l is the dominant
 * solution, so the recurrence is stable.  dl_l = b_{l-1} - (2l-1), the
 * departure from the steady value, kept apart (block_rg).  Index 0 is
 * not used. */
static void exterior_ratios(double complex alpha, int L, double complex *bt,
			    double complex *dl)
{
	double complex d = alpha;

	bt[0] = dl[0] = 0;
	for (int l = 1; l <= L; l++) {
		dl[l] = d;
		bt[l] = 1 / ((2 * l - 1) + d);
		d = alpha * alpha * bt[l];
	}
}

/* l at_l - (l+1) bt_l without the cancellation of its steady parts
 * l/(2l+3) - (l+1)/(2l-1) (which lose ~l^2 ulp): each ratio as its
 * steady value plus its departure, at_l - 1/(2l+3) = -alpha^2 at_{l+1}
 * at_l/(2l+3) and bt_l - 1/(2l-1) = -dl_l bt_l/(2l-1). */
static double complex block_rg_core(int l, double complex a2,
				    const double complex *at,
				    const double complex *bt,
				    const double complex *dl)
{
	double k = 2 * l + 1, kp = 2 * l + 3, km = 2 * l - 1;

	return -3 * k / (kp * km) - l * a2 * at[l + 1] * at[l] / kp +
	       (l + 1) * dl[l] * bt[l] / km;
}

int mob_exact_unsteady_blocks(double complex alpha, int L,
			      mob_exact_unsteady_block *out,
			      double complex *rot_in)
{
	double complex *at, *bt, *dl, a2 = alpha * alpha;

	if (L < 1 || !(creal(alpha) >= 0) || !(cabs(alpha) <=
	    MOB_EXACT_UNSTEADY_ALPHA_MAX))
		return GSL_EDOM;
	at = malloc(sizeof *at * (L + 2));
	bt = malloc(sizeof *bt * (L + 1));
	dl = malloc(sizeof *dl * (L + 1));
	if (!at || !bt || !dl) {
		free(at);
		free(bt);
		free(dl);
		return GSL_ENOMEM;
	}
	interior_ratios(alpha, L + 1, at);
	exterior_ratios(alpha, L, bt, dl);
	for (int l = 1; l <= L; l++) {
		double L1 = l * (l + 1.0), k = 2 * l + 1;
		double complex s = at[l] + bt[l], S = k + a2 * s;
		mob_exact_unsteady_block *o = &out[l - 1];

		o->rr = L1 * s / (k * S);
		o->rg = -sqrt(L1) * block_rg_core(l, a2, at, bt, dl) / (k * S);
		o->gg = (l * l * s + k * bt[l] * (1 + a2 * at[l])) / (k * S);
		o->tt = 1 / S;
	}
	if (rot_in)
		*rot_in = a2 * at[1];
	free(at);
	free(bt);
	free(dl);
	return GSL_SUCCESS;
}

int mob_exact_unsteady_free_mobility(double complex alpha, double rhop_over_rho,
				     double complex *mu)
{
	mob_exact_unsteady_block b;
	/* the translation mode's coefficients (1, sqrt 2)/N and the force's
	 * factor kappa (exact.c's rigid_modes and solve_block): kappa/N^2 =
	 * 4 pi/3 in both directions */
	double complex u0 = 1, u1 = M_SQRT2, det, c0, c1, Z;
	double scale = 4 * M_PI / 3;
	int status = mob_exact_unsteady_blocks(alpha, 1, &b, NULL);

	if (status)
		return status;
	det = b.rr * b.gg - b.rg * b.rg;
	c0 = (b.gg * u0 - b.rg * u1) / det;
	c1 = (b.rr * u1 - b.rg * u0) / det;
	/* the displaced fluid's inertia alpha^2 |u0|^2 leaves the moment */
	Z = scale * (u0 * c0 + u1 * c1 - alpha * alpha * u0 * u0);
	Z += 6 * M_PI * (2.0 / 9) * rhop_over_rho * alpha * alpha;
	*mu = 6 * M_PI / Z;
	return GSL_SUCCESS;
}
