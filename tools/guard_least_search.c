/* guard_least_search.c - the search behind guard.h's claim that at
 * order=3|5 the zero-frequency Re mu is the least over every frequency
 * wherever it is positive (tests/test_order.c's
 * test_zero_frequency_is_least checks its corners).  Not built by make:
 *
 *   cc -O2 -std=c11 -fopenmp -Isrc/theory -o /tmp/gls \
 *      tools/guard_least_search.c libmobtheory.a -lgsl -lgslcblas -lm
 *   /tmp/gls ORDER DIR R/z0...     (DIR 0 par, 1 perp)
 *
 * For each R/z0: the least over membranes (C = ka/ks from 0 to inf, and
 * ks = 0; T_b/T_l from 1e-8 to 1e8 a third of a decade apart, and kb =
 * inf, 0) and over 40 frequencies a decade (from 1e-5 below the slowest
 * time to 1e5 above the fastest) of Re mu(omega)/mu0 - Re mu(0)/mu0, and
 * where it is.  Measured (2026-12-15): >= -2.2e-16 for order 3 (par, perp)
 * and order 5 par up to R/z0 = 0.999 and order 5 perp up to 0.92;
 * -5.8e-7 at 0.94 and -6.9e-5 at 0.98 (rigid bending, omega T_l ~ 0.1),
 * where order 5 perp is negative at zero frequency (from R/z0 = 0.8619). */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <complex.h>
#include <gsl/gsl_errno.h>
#include "model.h"
#include "params.h"

static double re_mu(const mob_params *p, mob_dir d, double w, mob_model_kind m)
{
	mob_mobility mm;

	if (mob_model_mobility(p, d, w, m, &mm))
		return NAN;
	return creal(mob_model_mobility_ratio_e(&mm).val);
}

/* C < 0: ks = 0 (area resistance alone); lr: T_b = T_ref 10^(lr/3), the
 * ends -25 and 25 kb = inf and kb = 0. */
static mob_params membrane(double eps, double C, int lr, double *Tref,
			   double *Tb)
{
	mob_params p = mob_params_default();

	p.R = 1;
	p.z0 = 1 / eps;
	p.eta = 1;
	p.ks = C < 0 ? 0 : 1;
	p.ka = C < 0 ? 1 : isinf(C) ? INFINITY : C;
	*Tref = isinf(p.ka) ? 6 * p.z0 / p.ks : 12 * p.z0 / (p.ks + p.ka);
	*Tb = lr == -25 ? 0 : lr == 25 ? INFINITY : *Tref * pow(10, lr / 3.0);
	p.kb = lr == -25 ? INFINITY : lr == 25 ? 0 : 4 * pow(p.z0, 3) / *Tb;
	return p;
}

int main(int argc, char **argv)
{
	static const double Cs[] = { 0, 0.5, 1, 2, 5, 20, 100, INFINITY, -1 };
	mob_model_kind m;
	mob_dir d;

	if (argc < 4)
		return fprintf(stderr, "usage: %s ORDER DIR R/z0...\n", argv[0]), 2;
	m = atoi(argv[1]) == 3 ? MOB_STEADY_ORDER3 : MOB_STEADY_ORDER5;
	d = atoi(argv[2]) ? MOB_PERP : MOB_PAR;
	gsl_set_error_handler_off();
	for (int a = 3; a < argc; a++) {
		double eps = atof(argv[a]), worst = INFINITY;
		char where[200] = "";

		for (size_t ic = 0; ic < sizeof Cs / sizeof *Cs; ic++)
			for (int lr = -25; lr <= 25; lr++) {
				double Tref, Tb;
				mob_params p = membrane(eps, Cs[ic], lr, &Tref, &Tb);
				double w0 = re_mu(&p, d, 0, m);
				double lo = 1e-5 / fmax(Tref, isfinite(Tb) ? Tb : 0);
				double hi = 1e5 / fmin(Tref, Tb > 0 ? Tb : INFINITY);

				for (double lw = log10(lo); lw <= log10(hi); lw += 0.025) {
					double v = re_mu(&p, d, pow(10, lw), m) - w0;

					if (v < worst) {
						worst = v;
						snprintf(where, sizeof where,
							 "C %g T_b/T_l %.3g mu(0) %.6g omega T_l %.3g",
							 Cs[ic], Tb / Tref, w0, pow(10, lw) * Tref);
					}
				}
			}
		printf("order %s %s R/z0 %g: least %.3g (%s)\n", argv[1],
		       d == MOB_PAR ? "par" : "perp", eps, worst, where);
		fflush(stdout);
	}
	return 0;
}
