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
#include <arb.h>
#include <acb.h>
#include "result.h" /* mob_dir */

/* res = F_n(z) = e^z E_n(z) (acb_hypgeom_expint), the closed forms'
 * building block, shared by the reference files. */
void mob_ref_fn(acb_t res, slong n, const acb_t z, slong prec);

/* The double API through the ball one: b = x as an exact ball (+inf as
 * arb_pos_inf, "that part is 0"), and the midpoint of v rounded to the
 * nearest double. */
void mob_ref_ball_of(arb_t b, double x);
double complex mob_ref_mid_of(const acb_t v);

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

/* Ball variants, for references computed from the raw parameters
 * (src/scene/refrows.c): the groups are high-precision values (their
 * midpoints are taken as exact, so the caller computes them at a precision,
 * say 256 bits, whose rounding is far below 1e-20; a radius is ignored), a
 * group may be +inf (arb_pos_inf: that part is exactly 0) or exactly 0 (the
 * hard-wall limit), and the result is the ball itself, of relative radius
 * below 1e-20 on success.  The double functions above are these with exact
 * balls.  Time domain: a_s = t/T_s, a_l = t/T_l, a_b = t/T_b (+inf where
 * T = 0); VACF: inv_T_* = 1/T_* (0 or +inf: no contribution for t > 0). */
int mob_ref_steady_par_shear_arb(acb_t v, const arb_t beta,
				 const arb_t beta_t);
int mob_ref_steady_par_bending_arb(acb_t v, const arb_t beta_b);
int mob_ref_steady_perp_shear_arb(acb_t v, const arb_t beta);
int mob_ref_steady_perp_bending_arb(acb_t v, const arb_t beta_b);

int mob_ref_unsteady_par_shear_arb(acb_t v, const arb_t beta,
				   const arb_t beta_t, const arb_t sigma);
int mob_ref_unsteady_par_bending_arb(acb_t v, const arb_t beta_b,
				     const arb_t sigma);
int mob_ref_unsteady_perp_shear_arb(acb_t v, const arb_t beta,
				    const arb_t sigma);
int mob_ref_unsteady_perp_bending_arb(acb_t v, const arb_t beta_b,
				      const arb_t sigma);

int mob_ref_td_par_shear_arb(arb_t delta, arb_t tdp, const arb_t a_s,
			     const arb_t a_l);
int mob_ref_td_par_bending_arb(arb_t delta, arb_t tdp, const arb_t a_b);
int mob_ref_td_perp_shear_arb(arb_t delta, arb_t tdp, const arb_t a_l);
int mob_ref_td_perp_bending_arb(arb_t delta, arb_t tdp, const arb_t a_b);
int mob_ref_vacf_par_shear_arb(arb_t v, const arb_t a_s, const arb_t a_l,
			       const arb_t inv_T_s, const arb_t inv_T_l);
int mob_ref_vacf_par_bending_arb(arb_t v, const arb_t a_b,
				 const arb_t inv_T_b);
int mob_ref_vacf_perp_shear_arb(arb_t v, const arb_t a_l,
				const arb_t inv_T_l);
int mob_ref_vacf_perp_bending_arb(arb_t v, const arb_t a_b,
				  const arb_t inv_T_b);

/* The bulk mobility mu/mu0 with fluid and particle inertia, exact
 * (bulk.h): 1/(1 + sqrt(i w_f) + i w_m) with w_f = omega tau_f and w_m =
 * omega tau_m; and the paper's exp(-R lambda sqrt(i)) (bulk=paper).  Both
 * in the e^{+i omega t} convention, at precision prec (the balls are
 * those of the inputs carried through). */
void mob_ref_bulk_exact_arb(acb_t m, const arb_t w_f, const arb_t w_m,
			    slong prec);
void mob_ref_bulk_paper_arb(acb_t m, const arb_t R_lambda, slong prec);

/* M(y) = (1 - e^{-y})/y on balls, also those containing 0 (ref_timedomain.c). */
void mob_ref_m_eval(acb_t r, const acb_t y, slong prec);

/* The normal part with tension (tension.h) by acb_calc_integrate of its
 * x-integrals, tails bounded into the radius.  Steady: beta_b (may be +inf:
 * kb = 0) and beta_n finite > 0.  Time domain: a_b = t/T_b, a_t = t/T_t,
 * inv_b = 1/T_b, inv_t = 1/T_t, a_t and inv_t finite > 0 (a_b, inv_b may
 * be 0; +inf: the hard wall).  Same conventions as the rest. */
int mob_ref_tension_steady_arb(acb_t v, mob_dir dir, const arb_t beta_b,
			       const arb_t beta_n);
int mob_ref_tension_td_arb(arb_t delta, arb_t tdp, mob_dir dir,
			   const arb_t a_b, const arb_t a_t);
int mob_ref_tension_vacf_arb(arb_t v, mob_dir dir, const arb_t a_b,
			     const arb_t a_t, const arb_t inv_b,
			     const arb_t inv_t);

/* The shear parts with surface viscosity (viscous.h) through the closed
 * forms of closed.h at the complex groups 1/(1/beta + i inv_v) (ref_viscous.c);
 * beta, beta_t as for the steady parts, inv_vs and inv_va >= 0 (+inf: the
 * wall). */
int mob_ref_viscous_steady_arb(acb_t v, mob_dir dir, const arb_t beta,
			       const arb_t beta_t, const arb_t inv_vs,
			       const arb_t inv_va);
/* The same from the complex inverse groups (NULL: infinite, the wall). */
int mob_ref_viscoelastic_steady_arb(acb_t v, mob_dir dir, const acb_t inv_b,
				    const acb_t inv_bt);
/* Its time domain, viscous.h's Debye integrals: a_s = t/T_s, a_l = t/T_l
 * (0: no modulus, +inf: the wall), inv_s = 1/T_s, inv_l = 1/T_l. */
int mob_ref_viscous_td_arb(arb_t delta, arb_t tdp, mob_dir dir,
			   const arb_t a_s, const arb_t a_l,
			   const arb_t inv_vs, const arb_t inv_va);
int mob_ref_viscous_vacf_arb(arb_t v, mob_dir dir, const arb_t a_s,
			     const arb_t a_l, const arb_t inv_s,
			     const arb_t inv_l, const arb_t inv_vs,
			     const arb_t inv_va);

/* The part table of the references: row i is the twin of row i of
 * mob_parts (parts.h), the same part of the same direction.  Its kernels
 * take what they need of these (the others may be NULL). */
typedef struct mob_ref_args {
	arb_srcptr beta, beta_t, beta_b, sigma;       /* frequency domain */
	arb_srcptr a_s, a_l, a_b, inv_s, inv_l, inv_b; /* time domain */
	/* tension (NULL: none): beta_n = 8 z0 eta omega/tension; t/T_t, 1/T_t */
	arb_srcptr beta_n, a_t, inv_t;
	/* surface viscosity (NULL: none): etas/(12 z0 eta), (etas +
	 * etaa)/(12 z0 eta) (viscous.h) */
	arb_srcptr inv_vs, inv_va;
	/* a power-law modulus (ksexp > 0; else NULL, the groups from beta,
	 * beta_t and inv_v): the complex inverse groups 1/beta, 1/beta_t of
	 * viscous.h, NULL where a modulus is infinite (the wall) */
	acb_srcptr cinv_b, cinv_bt;
	int power_law;
} mob_ref_args;

typedef struct mob_ref_part {
	const char *name;
	mob_dir dir;
	int (*steady)(acb_t v, const mob_ref_args *a);
	int (*unsteady)(acb_t v, const mob_ref_args *a);
	int (*td)(arb_t delta, arb_t tdp, const mob_ref_args *a);
	int (*vacf)(arb_t v, const mob_ref_args *a);
} mob_ref_part;

const mob_ref_part *mob_ref_parts(mob_dir dir, int *n);

/* The steady terms beyond first order of a part (order.h), per R/z0, up
 * to order, by closed forms in F_n (ref_order.c): beta for the area
 * kernel, beta_t for the transverse shear kernel, beta_b for the bending
 * kernel, ratio = R/z0. */
int mob_ref_order_steady_arb(acb_t v, mob_dir dir, const char *part,
			     const arb_t beta, const arb_t beta_t,
			     const arb_t beta_b, const arb_t ratio, int order);

#endif
