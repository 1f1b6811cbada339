/* parts.h - the part table: each membrane part (shear with area
 * dilatation, bending) of each direction, with its steady and unsteady
 * mobility, its time-domain Delta and VACF, its hard-wall limit and the
 * closed form of its steady mobility (bench's second route), all
 * called through the dimensionless groups of one parameter set computed
 * once.  model.c sums the parts by looping over this table; a new
 * membrane part (tension, surface viscosity) is its kernels and a row. */
#ifndef MOB_PARTS_H
#define MOB_PARTS_H

#include "params.h"
#include "result.h"
#include "timedomain.h"

typedef enum mob_bending_kind { MOB_BEND_EXACT = 0, MOB_BEND_FIT = 1 } mob_bending_kind;

/* The dimensionless groups and scales of DESIGN.md §3 for one set at one
 * angular frequency (omega = 0 for the time domain). */
typedef struct mob_groups {
	double ratio;                     /* R/z0 */
	double T_s, T_l, T_b;             /* shear, area, bending times, s */
	double beta, beta_t, beta_b, sigma;
	/* tension (tension.h), last and zero without it, so that a set of
	 * groups written without them has none: 1/T_t and 1/beta_n */
	double inv_T_t, inv_beta_n;
	/* surface viscosity (viscous.h), zero without it: 1/beta_vs =
	 * etas/(12 z0 eta) and 1/beta_va = (etas + etaa)/(12 z0 eta) */
	double inv_beta_vs, inv_beta_va;
	/* the power-law shear modulus ks (i omega/ks_w0)^ks_exp (viscous.h),
	 * ks_exp = 0 without it: omega itself, ks_w0, and the moduli over
	 * 12 z0 eta, k_s = ks/(12 z0 eta), k_a = ka/(12 z0 eta) (1/s) */
	double omega, ks_exp, ks_w0, k_s, k_a;
} mob_groups;

/* Whether g carries a power-law shear modulus. */
static inline int mob_groups_power_law(const mob_groups *g)
{
	return g->ks_exp > 0;
}

/* Whether g carries surface viscosity or a power-law modulus (the shear
 * parts of viscous.h). */
static inline int mob_groups_viscous(const mob_groups *g)
{
	return g->inv_beta_vs != 0 || g->inv_beta_va != 0 ||
	       mob_groups_power_law(g);
}

/* The longitudinal and transverse groups beta, beta_t of g, complex with
 * surface viscosity or a power-law modulus (viscous.h), g's own real
 * ones without. */
double complex mob_groups_beta(const mob_groups *g);
double complex mob_groups_beta_t(const mob_groups *g);

/* The groups of p at omega; sigma only with fluid inertia (else 0). */
void mob_groups_at(const mob_params *p, double omega, int unsteady,
		   mob_groups *g);

typedef struct mob_part {
	const char *name;   /* "shear", "bending": the table columns' prefix */
	mob_dir dir;
	double wall;        /* Delta mu/mu0 per R/z0 as the part stiffens */
	int group_power;    /* d log(kernel argument)/d log(group): 1 for
			       beta (shear), 3 for beta_b^3 (bending) */
	int (*steady)(const mob_groups *g, mob_cresult *r);
	int (*unsteady)(const mob_groups *g, double tol, mob_cresult *r);
	/* Delta and t Delta' (per R/z0) at time t */
	int (*td)(const mob_groups *g, double t, mob_bending_kind b,
		  mob_td *r);
	/* Delta mu(t)/mu0 per R/z0, t > 0 (1/s) */
	int (*vacf)(const mob_groups *g, double t, mob_bending_kind b,
		    mob_result *r);
	/* the steady part through its closed form (closed.h): a second
	 * route, timed by bench (NULL: none) */
	int (*closed)(const mob_groups *g, mob_cresult *r);
	const char *symbol; /* its subscript in figure labels: "s", "b" */
} mob_part;

/* The parts of direction dir in table order (shear, then bending), n of
 * them (at most MOB_MAX_PARTS). */
#define MOB_MAX_PARTS 4
const mob_part *mob_parts(mob_dir dir, int *n);

/* The hard-wall limit of Delta mu/mu0 per R/z0: the sum of the parts'
 * (-9/16 par, -9/8 perp). */
double mob_wall_coefficient(mob_dir dir);

/* mu/mu0 of the first-order theory at a hard wall, 1 + c R/z0: also the
 * smallest real part the first-order mobility takes (an elastic membrane
 * softens the wall at every omega > 0), not positive below z0 = 9R/8
 * (perp), where the theory fails. */
double mob_wall_mobility(const mob_params *p, mob_dir dir);

#endif
