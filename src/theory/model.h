/* model.h - the physical quantities of one parameter set: the parts of
 * the theory (steady.h, unsteady.h, timedomain.h, fdt.h) summed, scaled by
 * R/z0 and put into SI units.  Each function computes only what its caller
 * asks for: one direction, one model.
 */
#ifndef MOB_MODEL_H
#define MOB_MODEL_H

#include <complex.h>
#include "params.h"
#include "result.h"

typedef enum mob_model_kind { MOB_STEADY = 0, MOB_UNSTEADY = 1 } mob_model_kind;
typedef enum mob_bending_kind { MOB_BEND_EXACT = 0, MOB_BEND_FIT = 1 } mob_bending_kind;

/* Requested relative accuracy of the quadratures of the unsteady model. */
#define MOB_UNSTEADY_TOL 1e-8
#define MOB_FDT_TOL 1e-6

/* Hard-wall limit of Delta mu/mu0 per R/z0: -9/16 (par), -9/8 (perp). */
double mob_wall_coefficient(mob_dir dir);

/* The mobility at angular frequency omega: membrane corrections Delta
 * mu/mu0 with R/z0 included, and the bulk inertial term mu0^u/mu0 (0 for
 * the steady model). */
typedef struct mob_mobility {
	double beta, beta_t, beta_b, sigma;
	mob_cresult shear, bending, total;
	double complex bulk;
} mob_mobility;

int mob_model_mobility(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, mob_mobility *out);

/* mu(omega)/mu0 = 1 + bulk + total, with a bound on its error. */
double complex mob_model_mobility_ratio(const mob_mobility *m, double *err);

/* MSD and its local exponent at time t (s).  delta = 1 - MSD/(2 D0 t). */
typedef struct mob_msd {
	mob_result delta, alpha;
	double msd, msd_bulk, msd_wall;  /* m^2 */
	double err;                      /* bound on the error of msd, m^2 */
} mob_msd;

int mob_model_msd(const mob_params *p, mob_dir dir, double t,
		  mob_bending_kind bending, mob_model_kind model, mob_msd *out);

/* Delta and t Delta' (R/z0 included) of the steady model, summed over the
 * parts; the building block of msd, td and minalpha. */
int mob_model_delta(const mob_params *p, mob_dir dir, double t,
		    mob_bending_kind bending, mob_result *delta,
		    mob_result *tdp);

/* VACF for t > 0: phi(t) = D0 Delta mu(t)/mu0 (m^2/s^2) and the paper's
 * scaled form -phi T_s/D0, in total and per part. */
typedef struct mob_vacf {
	mob_result phi;
	double scaled, scaled_shear, scaled_bending;
} mob_vacf;

int mob_model_vacf(const mob_params *p, mob_dir dir, double t,
		   mob_bending_kind bending, mob_vacf *out);

/* Power spectral density of a bead in a trap of stiffness K (the paper's
 * S(omega), two-sided, m^2 s), with the bulk and hard-wall references. */
typedef struct mob_psd {
	mob_result psd;
	double psd_bulk, psd_wall;
} mob_psd;

/* S(omega) for a given mobility ratio m = mu/mu0 (used by verify). */
double mob_model_psd_of(const mob_params *p, double omega, double K,
			double complex m);

int mob_model_psd(const mob_params *p, mob_dir dir, double omega, double K,
		  mob_model_kind model, mob_psd *out);

#endif
