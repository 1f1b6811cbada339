/* params.h - a parameter set and the dimensionless groups derived from it.
 *
 * All values are SI. ks, ka and kb may be 0 or INFINITY (fluid membrane,
 * incompressible membrane, hard wall); everything derived from them is
 * then 0 or INFINITY as the limit demands, never NaN.
 */
#ifndef MOB_PARAMS_H
#define MOB_PARAMS_H

#include <stddef.h>
#include "dims.h"

#define MOB_KB 1.380649e-23 /* Boltzmann constant, J/K (exact, SI 2019) */

typedef struct mob_params {
	double R;    /* particle radius, m */
	double z0;   /* centre-to-membrane distance, m */
	double eta;  /* dynamic viscosity, Pa s */
	double rho;  /* fluid density, kg/m^3 */
	double rhop; /* particle density, kg/m^3; NAN: equal to rho, whatever
		      * rho is (neutrally buoyant, the default) */
	double T;    /* temperature, K */
	double ks;   /* shear modulus, N/m */
	double ka;   /* area-dilatation modulus, N/m (C = ka/ks) */
	double kb;   /* bending modulus, J */
	double K;    /* trap stiffness, N/m */
	double tension; /* membrane tension, N/m: adds tension q^2 to the
			 * normal traction jump kb q^4 (tension.h) */
	double etas; /* surface shear viscosity, Pa s m: Kelvin-Voigt, the
		      * shear modulus becomes ks + i omega etas (viscous.h) */
	double etaa; /* area-dilatation viscosity, Pa s m: ka + i omega etaa */
	double ksexp; /* power-law shear modulus ks (i omega/ksw0)^ksexp,
		       * 0 <= ksexp <= 1 (0: elastic; viscous.h) */
	double ksw0;  /* its reference angular frequency, rad/s */
} mob_params;

/* The parameters, one row each, in the order of mob_params; every layer
 * that names, parses, checks, compares, scans or saves a parameter
 * iterates this table (its index is a mob_param_id). */
typedef enum mob_param_id {
	MOB_P_NONE = -1,
	MOB_P_R, MOB_P_Z0, MOB_P_ETA, MOB_P_RHO, MOB_P_RHOP, MOB_P_T,
	MOB_P_KS, MOB_P_KA, MOB_P_KB, MOB_P_K, MOB_P_TENSION, MOB_P_ETAS,
	MOB_P_ETAA, MOB_P_KSEXP, MOB_P_KSW0,
	MOB_P_COUNT_
} mob_param_id;

/* What values a parameter takes. */
typedef enum mob_param_rule {
	MOB_RULE_POSITIVE,     /* 0 < v < inf */
	MOB_RULE_NONNEGATIVE,  /* 0 <= v < inf */
	MOB_RULE_MODULUS,      /* 0 <= v <= inf: 0 and inf are exact limits */
	MOB_RULE_ABOVE_R,      /* R < v < inf (z0) */
	MOB_RULE_OR_UNSET,     /* 0 <= v < inf, or NAN: unset, see unset */
	MOB_RULE_FRACTION      /* 0 <= v <= 1 (an exponent) */
} mob_param_rule;

typedef struct mob_param_desc {
	const char *name;   /* as typed: "z0" */
	size_t offset;      /* of its double in mob_params */
	mob_dim dim;
	mob_param_rule rule;
	double typical_lo, typical_hi; /* a physical range, SI: a bare number
					  outside it is probably a unit slip */
	double def;         /* the paper's red-blood-cell value */
	const char *help;
	const char *unset;  /* MOB_RULE_OR_UNSET: what NAN stands for, as
			       show prints it ("rho") */
	const char *symbol; /* in figure labels, title markup: "z_0" (NULL:
			       the name); a command ends in {} ("\\eta{}"),
			       else it would swallow the space after it */
} mob_param_desc;

/* C = ka/ks is no field but a ratio: its row has this offset, and
 * get/put read and write ka through it (put: ka = C ks). */
#define MOB_PARAM_RATIO_C ((size_t)-1)
const mob_param_desc *mob_param_C(void);

/* The table (n rows, n = MOB_P_COUNT_; C is not among them), and a row
 * by name, C included (NULL). */
const mob_param_desc *mob_param_descs(int *n);
const mob_param_desc *mob_param_desc_find(const char *name, size_t len);
mob_param_id mob_param_desc_id(const mob_param_desc *d);

/* The field of p that d describes. */
double mob_param_get(const mob_params *p, const mob_param_desc *d);
void mob_param_put(mob_params *p, const mob_param_desc *d, double v);

/* Sets d to v as a scan over d does: ks keeps a finite ratio ka/ks. */
void mob_params_scan_set(mob_params *p, const mob_param_desc *d, double v);

/* Whether v is allowed by d's rule (R: the radius, for MOB_RULE_ABOVE_R)
 * and lies in its working range; and the rule as words for messages
 * ("must be > 0 and finite"). */
int mob_param_allowed(const mob_param_desc *d, double v, double R);
const char *mob_param_rule_text(const mob_param_desc *d);

/* The working range: the values (besides the exact limits 0 and inf that
 * the rule may allow) at which every quantity is computed without
 * overflow or lost digits, MOB_WORKING_DECADES decades either side of the
 * typical range (R: 1e-50..1e37 m, T: 1e-43..1e45 K). */
#define MOB_WORKING_DECADES 40
#define MOB_WORKING_SCALE 1e-40	/* 10^-MOB_WORKING_DECADES */
void mob_param_working_range(const mob_param_desc *d, double *lo, double *hi);
int mob_param_in_working_range(const mob_param_desc *d, double v);

/* Whether two sets of parameters are the same, field by field. */
int mob_params_equal(const mob_params *a, const mob_params *b);

/* The paper's red-blood-cell set (R = 100 nm, z0 = 153 nm, ...). */
mob_params mob_params_default(void);

/* The hard wall at p's distance (the wall preset, and the wall columns
 * of order=exact with inertia): p with every modulus infinite and no
 * tension, surface viscosity or power law. */
mob_params mob_params_hard_wall(const mob_params *p);

/* GSL_SUCCESS, or GSL_EDOM with *bad naming the offending parameter. */
int mob_params_check(const mob_params *p, mob_param_id *bad);

/* Validity notes of DESIGN.md §3 (not errors). */
int mob_params_beyond_validated(const mob_params *p);  /* R/z0 > 2/3 */

/* The notes that apply to p, a mask (what to print is the caller's). */
enum {
	MOB_NOTE_BEYOND_VALIDATED = 1, /* R/z0 > 2/3: beyond the paper's 100/153 */
	MOB_NOTE_PERP_NOT_POSITIVE = 2 /* z0 <= 9R/8: the first-order
					* perpendicular mobility is <= 0 */
};
unsigned mob_params_notes(const mob_params *p);

/* Dimensionless groups at angular frequency omega (rad/s). */
double mob_beta(const mob_params *p, double omega);   /* 12 z0 eta w/(ks+ka) */
double mob_beta_t(const mob_params *p, double omega); /* 12 z0 eta w/ks      */
double mob_beta_b(const mob_params *p, double omega); /* 2 z0 (4 eta w/kb)^(1/3) */
double mob_sigma(const mob_params *p, double omega);  /* z0 (rho w/eta)^(1/2) */
double mob_beta_n(const mob_params *p, double omega); /* 8 z0 eta w/tension = 2 w T_t */

/* The particle density: rhop, or rho where rhop is unset. */
double mob_rhop(const mob_params *p);

/* Scales. */
double mob_ratio(const mob_params *p);   /* R/z0 */
double mob_mu0(const mob_params *p);     /* 1/(6 pi eta R), s/kg */
double mob_D0(const mob_params *p);      /* kB T mu0, m^2/s */
double mob_T_s(const mob_params *p);     /* 6 z0 eta/ks */
double mob_T_l(const mob_params *p);     /* 12 z0 eta/(ks+ka) */
double mob_T_b(const mob_params *p);     /* 4 eta z0^3/kb */
double mob_tau_s(const mob_params *p);   /* eta z0/ks (the paper's ~37 us) */
double mob_tau_b(const mob_params *p);   /* eta z0^3/kb (the paper's ~22 us) */
double mob_T_t(const mob_params *p);     /* 4 eta z0/tension (tension.h) */
double mob_T_vs(const mob_params *p);    /* etas/ks (viscous.h) */
double mob_T_va(const mob_params *p);    /* (etas + etaa)/(ks + ka) */

/* The reciprocals of the frequency-independent viscous groups
 * beta_vs = 12 z0 eta/etas (transverse shear) and beta_va = 12 z0
 * eta/(etas + etaa) (longitudinal): 0 without surface viscosity
 * (viscous.h). */
double mob_inv_beta_vs(const mob_params *p);
double mob_inv_beta_va(const mob_params *p);

/* Inverse of the groups: the angular frequency at which beta (or beta_b)
 * takes the given value.  Used by mobility beta=.. ranges. */
double mob_omega_from_beta(const mob_params *p, double beta);
double mob_omega_from_beta_b(const mob_params *p, double beta_b);

#endif
