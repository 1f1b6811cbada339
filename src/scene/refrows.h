/* refrows.h - reference rows: a quantity's table row (quantity.h)
 * recomputed from the raw parameters (R, z0, eta, rho, T, ks, ka, kb, K and
 * the row's omega or t, each double exact in Arb) in ball arithmetic.  The
 * dimensionless groups, R/z0, mu0, D0, the time scales, the bulk term
 * e^{-R lambda sqrt(i)} and the PSD are formed here at 256 bits and handed
 * to the Arb references (reference.h); nothing of the fast path's own
 * groups, bulk or PSD formula is reused, so verify sees their rounding and
 * any error in them.  The order=exact rows are the exception: exact.h's
 * reference route (degree L + 8, other quadratures) has no Arb twin and
 * takes the fast double groups (a few eps off, far below the solver's
 * err); in the time domain (msd, vacf) it is integrated at every
 * frequency by fdt_panels.h, where the fast path integrates a table of
 * it by fdt.c, and each bound is the fast err plus the reference's own.
 *
 * A reference row has the layout of the quantity's row.  Beside it, est[c]
 * says how verify holds the fast row's column c:
 *   >= 0             an absolute bound on its error (the theory's per-part
 *                    err, or the rounding of a column that has no err:
 *                    beta, betab, sigma, betat, msd_bulk, msd_wall, ...);
 *   MOB_REF_EXACT    an exact input (f, omega, t) or an exact value (the
 *                    steady bulk): compared for equality;
 *   MOB_REF_ERRCOL   bounded by the row's own err column (total, msd,
 *                    vacf, psd);
 *   MOB_REF_SKIP     not compared (the err column itself).
 * The kind of each column depends only on the request, not on x.
 * Returns GSL_SUCCESS, the theory's status, or GSL_ETOL when a reference
 * missed its 1e-20. */
#ifndef MOB_REFROWS_H
#define MOB_REFROWS_H

#include "series.h"

#define MOB_REF_EXACT (-1.0)
#define MOB_REF_ERRCOL (-2.0)
#define MOB_REF_SKIP (-3.0)

int mob_refrow_mobility(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est);
int mob_refrow_msd(const mob_params *p, const mob_request *rq, double t,
		   double *ref, double *est);
int mob_refrow_vacf(const mob_params *p, const mob_request *rq, double t,
		    double *ref, double *est);
int mob_refrow_psd(const mob_params *p, const mob_request *rq, double x,
		   double *ref, double *est);
int mob_refrow_wall(const mob_params *p, const mob_request *rq, double x,
		    double *ref, double *est);
/* rotation DIR (the axis) and coupling (rotation.h, ref_rotation.h) */
int mob_refrow_rotation(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est);
int mob_refrow_coupling(const mob_params *p, const mob_request *rq, double x,
			double *ref, double *est);
/* msad DIR and rvacf DIR (rotation_td.h, ref_rotation.h) */
int mob_refrow_msad(const mob_params *p, const mob_request *rq, double t,
		    double *ref, double *est);
int mob_refrow_rvacf(const mob_params *p, const mob_request *rq, double t,
		     double *ref, double *est);

#endif
