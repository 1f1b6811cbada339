/* reference.h - independent high-precision references in Arb ball
 * arithmetic, for `verify` and the tests.  Each mirrors a fast function of
 * steady.h, unsteady.h or timedomain.h (same arguments, same
 * normalisation) but is computed by a different route (closed forms through
 * acb_hypgeom_expint at raised precision, or acb_calc_integrate of the
 * integral representations), with the working precision raised until the
 * ball's relative radius is below 1e-20 (absolute 1e-300 for values that
 * are exactly or nearly zero).  Returns GSL_SUCCESS, or GSL_ETOL if that
 * could not be reached; *v is the ball's midpoint rounded to double.
 * Slow (micro- to milliseconds): never on a hot path.
 */
#ifndef MOB_REFERENCE_H
#define MOB_REFERENCE_H

#include <complex.h>

int mob_ref_steady_par_shear(double beta, double beta_t, double complex *v);
int mob_ref_steady_par_bending(double beta_b, double complex *v);
int mob_ref_steady_perp_shear(double beta, double complex *v);
int mob_ref_steady_perp_bending(double beta_b, double complex *v);

int mob_ref_unsteady_par_shear(double beta, double beta_t, double sigma,
			       double complex *v);
int mob_ref_unsteady_par_bending(double beta_b, double sigma,
				 double complex *v);
int mob_ref_unsteady_perp_shear(double beta, double sigma, double complex *v);
int mob_ref_unsteady_perp_bending(double beta_b, double sigma,
				  double complex *v);

/* delta = Delta, tdp = t Delta'(t) (timedomain.h). */
int mob_ref_td_par_shear(double t, double T_s, double T_l, double *delta,
			 double *tdp);
int mob_ref_td_par_bending(double t, double T_b, double *delta, double *tdp);
int mob_ref_td_perp_shear(double t, double T_l, double *delta, double *tdp);
int mob_ref_td_perp_bending(double t, double T_b, double *delta, double *tdp);
int mob_ref_vacf_par_shear(double t, double T_s, double T_l, double *v);
int mob_ref_vacf_par_bending(double t, double T_b, double *v);
int mob_ref_vacf_perp_shear(double t, double T_l, double *v);
int mob_ref_vacf_perp_bending(double t, double T_b, double *v);

#endif
