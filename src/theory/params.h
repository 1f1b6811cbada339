/* params.h - a parameter set and the dimensionless groups derived from it.
 *
 * All values are SI. ks, ka and kb may be 0 or INFINITY (fluid membrane,
 * incompressible membrane, hard wall); everything derived from them is
 * then 0 or INFINITY as the limit demands, never NaN.
 */
#ifndef MOB_PARAMS_H
#define MOB_PARAMS_H

#include <stddef.h>

#define MOB_KB 1.380649e-23 /* Boltzmann constant, J/K (exact, SI 2019) */

typedef struct mob_params {
	double R;    /* particle radius, m */
	double z0;   /* centre-to-membrane distance, m */
	double eta;  /* dynamic viscosity, Pa s */
	double rho;  /* fluid density, kg/m^3 */
	double T;    /* temperature, K */
	double ks;   /* shear modulus, N/m */
	double ka;   /* area-dilatation modulus, N/m (C = ka/ks) */
	double kb;   /* bending modulus, J */
	double K;    /* trap stiffness, N/m */
} mob_params;

/* Which parameter a check rejected, so the caller can point at it. */
typedef enum mob_param_id {
	MOB_P_NONE = -1,
	MOB_P_R, MOB_P_Z0, MOB_P_ETA, MOB_P_RHO, MOB_P_T,
	MOB_P_KS, MOB_P_KA, MOB_P_KB, MOB_P_K
} mob_param_id;

/* The paper's red-blood-cell set (R = 100 nm, z0 = 153 nm, ...). */
mob_params mob_params_default(void);

/* GSL_SUCCESS, or GSL_EDOM with *bad naming the offending parameter. */
int mob_params_check(const mob_params *p, mob_param_id *bad);

/* Validity notes of DESIGN.md §3 (not errors). */
int mob_params_beyond_validated(const mob_params *p);  /* R/z0 > 2/3 */

/* Dimensionless groups at angular frequency omega (rad/s). */
double mob_beta(const mob_params *p, double omega);   /* 12 z0 eta w/(ks+ka) */
double mob_beta_t(const mob_params *p, double omega); /* 12 z0 eta w/ks      */
double mob_beta_b(const mob_params *p, double omega); /* 2 z0 (4 eta w/kb)^(1/3) */
double mob_sigma(const mob_params *p, double omega);  /* z0 (rho w/eta)^(1/2) */

/* Scales. */
double mob_ratio(const mob_params *p);   /* R/z0 */
double mob_mu0(const mob_params *p);     /* 1/(6 pi eta R), s/kg */
double mob_D0(const mob_params *p);      /* kB T mu0, m^2/s */
double mob_T_s(const mob_params *p);     /* 6 z0 eta/ks */
double mob_T_l(const mob_params *p);     /* 12 z0 eta/(ks+ka) */
double mob_T_b(const mob_params *p);     /* 4 eta z0^3/kb */
double mob_tau_s(const mob_params *p);   /* eta z0/ks (the paper's ~37 us) */
double mob_tau_b(const mob_params *p);   /* eta z0^3/kb (the paper's ~22 us) */

/* Inverse of the groups: the angular frequency at which beta (or beta_b)
 * takes the given value.  Used by mobility beta=.. ranges. */
double mob_omega_from_beta(const mob_params *p, double beta);
double mob_omega_from_beta_b(const mob_params *p, double beta_b);

#endif
