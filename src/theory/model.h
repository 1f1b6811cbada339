/* model.h - the physical quantities of one parameter set: the parts of
 * the theory (steady.h, unsteady.h, timedomain.h, fdt.h) summed, scaled by
 * R/z0 and put into SI units.  Each function computes only what its caller
 * asks for: one direction, one model.
 *
 * Time convention: e^{+i omega t} throughout, the bulk term included
 * (unsteady.h): mu/mu0 = exp(-R lambda sqrt(i)) + Delta mu/mu0, Im Delta
 * mu > 0, and the trapped bead's response x = F/(K + i omega/mu).
 */
#ifndef MOB_MODEL_H
#define MOB_MODEL_H

#include <complex.h>
#include "params.h"
#include "parts.h"  /* mob_bending_kind, mob_wall_coefficient */
#include "result.h"

typedef enum mob_model_kind { MOB_STEADY = 0, MOB_UNSTEADY = 1 } mob_model_kind;

/* Requested relative accuracy of the quadratures of the unsteady model:
 * below the rounding, so that they are refined to it and err is within a
 * small factor of the actual error (unsteady.h). */
#define MOB_UNSTEADY_TOL 1e-16
#define MOB_FDT_TOL 1e-6


/* The mobility at angular frequency omega: membrane corrections Delta
 * mu/mu0 with R/z0 included, and the bulk inertial term: bulk = mu0^u/mu0
 * - 1 (0 for the steady model, the table's column) and bulk_ratio =
 * mu0^u/mu0 itself (1 for the steady model), computed directly so that it
 * keeps its relative accuracy where it is tiny (unsteady.h). */
typedef struct mob_mobility {
	double beta, beta_t, beta_b, sigma;
	mob_cresult shear, bending, total;
	double complex bulk;
	mob_cresult bulk_ratio;
} mob_mobility;

int mob_model_mobility(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, mob_mobility *out);

/* mu(omega)/mu0 = bulk_ratio + total (that is 1 + bulk + total, without
 * the cancellation of 1 + (x - 1)), with a bound on its error (the larger
 * of the two parts' bounds). */
double complex mob_model_mobility_ratio(const mob_mobility *m, double *err);

/* The same with separate bounds on the real and the imaginary part. */
mob_cresult mob_model_mobility_ratio_e(const mob_mobility *m);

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
 * S(omega), two-sided, m^2 s), with the bulk and hard-wall references.
 * psd.err bounds the error of psd from the mobility's error and every
 * rounding; it is never negative or NaN.  Where mu/mu0 underflows (the
 * bulk term at R lambda > ~1055, far beyond any membrane feature) a
 * column is 0, its true value below the smallest double. */
typedef struct mob_psd {
	mob_result psd;
	double psd_bulk, psd_wall;
} mob_psd;

/* S(omega) for a given mobility ratio m = mu/mu0 (used by verify):
 * 2 kB T mu0 Re m/|K mu0 m + i omega|^2, which is the DESIGN.md form with
 * 1/mu multiplied out, so that no reciprocal of a tiny m is formed.
 * mob_model_psd_err adds the error bound given bounds on Re m and Im m. */
double mob_model_psd_of(const mob_params *p, double omega, double K,
			double complex m);
double mob_model_psd_err(const mob_params *p, double omega, double K,
			 mob_cresult m, double *err);

int mob_model_psd(const mob_params *p, mob_dir dir, double omega, double K,
		  mob_model_kind model, mob_psd *out);

#endif
