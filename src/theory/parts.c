/* parts.c - the part table (parts.h): each part's kernels called with
 * the groups they need. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "closed.h"
#include "parts.h"
#include "steady.h"
#include "tension.h"
#include "unsteady.h"
#include "viscous.h"
#include "fdt.h"

void mob_groups_at(const mob_params *p, double omega, int unsteady,
		   mob_groups *g)
{
	g->ratio = mob_ratio(p);
	g->T_s = mob_T_s(p);
	g->T_l = mob_T_l(p);
	g->T_b = mob_T_b(p);
	g->beta = mob_beta(p, omega);
	g->beta_t = mob_beta_t(p, omega);
	g->beta_b = mob_beta_b(p, omega);
	g->sigma = unsteady ? mob_sigma(p, omega) : 0;
	g->inv_T_t = 1 / mob_T_t(p);
	g->inv_beta_n = 1 / mob_beta_n(p, omega);
	g->inv_beta_vs = mob_inv_beta_vs(p);
	g->inv_beta_va = mob_inv_beta_va(p);
	g->omega = omega;
	g->ks_exp = p->ksexp;
	g->ks_w0 = p->ksw0;
	g->k_s = p->ks / (12 * p->z0 * p->eta);
	g->k_a = p->ka / (12 * p->z0 * p->eta);
}

/* The power law's inverse groups (viscous.h) at g's omega: transverse
 * k_s (i omega/w0)^a/omega + i v_s; longitudinal adds k_a/omega.  An
 * infinite modulus (or omega = 0) gives an infinite one: the wall. */
static double complex power_law_inverse(const mob_groups *g, int lon)
{
	double complex ks_w;

	if (g->omega == 0 || isinf(g->k_s) || (lon && isinf(g->k_a)))
		return INFINITY;
	ks_w = g->k_s == 0 ? 0
		: g->k_s * mob_viscous_power_factor(g->omega, g->ks_w0,
						   g->ks_exp);
	if (lon)
		return (ks_w + g->k_a) / g->omega + I * g->inv_beta_va;
	return ks_w / g->omega + I * g->inv_beta_vs;
}

/* The complex groups of viscous.h: longitudinal and transverse. */
static double complex viscous_beta(const mob_groups *g)
{
	if (mob_groups_power_law(g))
		return mob_viscous_group_of_inverse(power_law_inverse(g, 1));
	return mob_viscous_group(g->beta, g->inv_beta_va);
}

static double complex viscous_beta_t(const mob_groups *g)
{
	if (mob_groups_power_law(g))
		return mob_viscous_group_of_inverse(power_law_inverse(g, 0));
	return mob_viscous_group(g->beta_t, g->inv_beta_vs);
}

double complex mob_groups_beta(const mob_groups *g)
{
	return mob_groups_viscous(g) ? viscous_beta(g) : g->beta;
}

double complex mob_groups_beta_t(const mob_groups *g)
{
	return mob_groups_viscous(g) ? viscous_beta_t(g) : g->beta_t;
}

/* The power law has no Debye form: Delta and t Delta' of its shear part
 * through the FDT of the steady part (fdt.h), ratio = -Delta and rate =
 * -(Delta + t Delta') per R/z0, no_jump off (with viscosity Delta mu
 * tends to a constant at high frequency; without, like omega^(a-1),
 * not o(1/omega)).  Where the FDT misses POWER_LAW_FDT_TOL (GSL_ETOL:
 * short times, where Delta -> 0) its honest err is kept and reported. */
#define POWER_LAW_FDT_TOL 1e-9

typedef struct power_law_ctx {
	const mob_groups *g;
	mob_dir dir;
} power_law_ctx;

static int power_law_shear_at(double omega, void *vc, double complex *m,
			      double *err)
{
	const power_law_ctx *c = vc;
	mob_groups g = *c->g;
	mob_cresult r;
	int st;

	g.omega = omega;
	st = c->dir == MOB_PAR
		? mob_viscous_par_shear_e(viscous_beta(&g), viscous_beta_t(&g), &r)
		: mob_viscous_perp_shear_e(viscous_beta(&g), &r);
	*m = r.val;
	*err = r.err_re;
	return st;
}

static int power_law_td(const mob_groups *g, mob_dir dir, double t,
			mob_td *r)
{
	power_law_ctx c = { g, dir };
	mob_result ratio, rate;
	int st;

	if (t == 0) {	/* the instantaneous part: the viscosity's alone */
		*r = (mob_td){ { 0, 0 }, { 0, 0 } };
		return mob_groups_power_law(g) && g->inv_beta_vs == 0 &&
		       g->inv_beta_va == 0 ? GSL_SUCCESS : GSL_EUNIMPL;
	}
	st = mob_fdt_msd_rate_e(power_law_shear_at, &c, t, POWER_LAW_FDT_TOL,
				0, &ratio, &rate);
	if (st && st != GSL_ETOL)
		return st;
	r->delta = (mob_result){ -ratio.val, ratio.err };
	r->tdp = (mob_result){ ratio.val - rate.val, ratio.err + rate.err };
	return GSL_SUCCESS;
}

/* The unsteady kernels with surface viscosity are not derived: refused
 * (the shell says so before it gets here). */
static int no_unsteady_viscosity(const mob_groups *g, mob_cresult *r)
{
	if (!mob_groups_viscous(g))
		return GSL_SUCCESS;
	r->val = NAN;
	r->err_re = r->err_im = NAN;
	return GSL_EUNIMPL;
}

/* The tension group and time from their reciprocals (INFINITY: none). */
static double beta_n_of(const mob_groups *g)
{
	return g->inv_T_t != 0 ? 1 / g->inv_beta_n : INFINITY;
}

static int has_tension(const mob_groups *g);

static double T_t_of(const mob_groups *g)
{
	return 1 / g->inv_T_t;
}

static int has_tension(const mob_groups *g)
{
	return g->inv_T_t != 0;
}

/* The unsteady normal kernel with tension is not derived: refused (the
 * shell says so before it gets here). */
static int no_unsteady_tension(const mob_groups *g, mob_cresult *r)
{
	if (!has_tension(g))
		return GSL_SUCCESS;
	r->val = NAN;
	r->err_re = r->err_im = NAN;
	return GSL_EUNIMPL;
}

/* ---- parallel ------------------------------------------------------------ */

static int par_shear_steady(const mob_groups *g, mob_cresult *r)
{
	if (mob_groups_viscous(g))
		return mob_viscous_par_shear_e(viscous_beta(g),
					       viscous_beta_t(g), r);
	return mob_steady_par_shear_e(g->beta, g->beta_t, r);
}

static int par_shear_unsteady(const mob_groups *g, double tol, mob_cresult *r)
{
	return no_unsteady_viscosity(g, r) ? GSL_EUNIMPL
		: mob_unsteady_par_shear_e(g->beta, g->beta_t, g->sigma, tol, r);
}

/* The shear parts are exact closed forms: bending= does not apply. */
static int par_shear_td(const mob_groups *g, double t, mob_bending_kind b,
			mob_td *r)
{
	(void)b;
	if (mob_groups_power_law(g))
		return power_law_td(g, MOB_PAR, t, r);
	if (mob_groups_viscous(g))
		return mob_viscous_td_par_shear_e(t, g->T_s, g->T_l,
						  g->inv_beta_vs,
						  g->inv_beta_va, r);
	return mob_td_par_shear_e(t, g->T_s, g->T_l, r);
}

static int par_shear_vacf(const mob_groups *g, double t, mob_bending_kind b,
			  mob_result *r)
{
	(void)b;
	if (mob_groups_power_law(g))
		return GSL_EUNIMPL;	/* refused by the shell before */
	if (mob_groups_viscous(g))
		return mob_viscous_vacf_par_shear_e(t, g->T_s, g->T_l,
						    g->inv_beta_vs,
						    g->inv_beta_va, r);
	return mob_vacf_par_shear_e(t, g->T_s, g->T_l, r);
}

static int par_shear_closed(const mob_groups *g, mob_cresult *r)
{
	if (mob_groups_viscous(g))
		return mob_viscous_closed_par_shear_e(viscous_beta(g),
						      viscous_beta_t(g), r);
	return mob_closed_par_shear_e(g->beta, g->beta_t, r);
}

static int par_bending_steady(const mob_groups *g, mob_cresult *r)
{
	return mob_tension_steady_e(MOB_PAR, g->beta_b, beta_n_of(g), r);
}

static int par_bending_unsteady(const mob_groups *g, double tol,
				mob_cresult *r)
{
	return no_unsteady_tension(g, r) ? GSL_EUNIMPL
		: mob_unsteady_par_bending_e(g->beta_b, g->sigma, tol, r);
}

static int par_bending_td(const mob_groups *g, double t, mob_bending_kind b,
			  mob_td *r)
{
	if (has_tension(g))	/* the fit is of bending alone */
		return mob_tension_td_e(MOB_PAR, t, g->T_b, T_t_of(g), r);
	return b == MOB_BEND_FIT ? mob_td_par_bending_fit_e(t, g->T_b, r)
				 : mob_td_par_bending_e(t, g->T_b, r);
}

static int par_bending_vacf(const mob_groups *g, double t, mob_bending_kind b,
			    mob_result *r)
{
	if (has_tension(g))
		return mob_tension_vacf_e(MOB_PAR, t, g->T_b, T_t_of(g), r);
	return b == MOB_BEND_FIT ? mob_vacf_par_bending_fit_e(t, g->T_b, r)
				 : mob_vacf_par_bending_e(t, g->T_b, r);
}

static int par_bending_closed(const mob_groups *g, mob_cresult *r)
{
	return mob_closed_tension_e(MOB_PAR, g->beta_b, beta_n_of(g), r);
}

/* ---- perpendicular ------------------------------------------------------- */

static int perp_shear_steady(const mob_groups *g, mob_cresult *r)
{
	if (mob_groups_viscous(g))
		return mob_viscous_perp_shear_e(viscous_beta(g), r);
	return mob_steady_perp_shear_e(g->beta, r);
}

static int perp_shear_unsteady(const mob_groups *g, double tol,
			       mob_cresult *r)
{
	return no_unsteady_viscosity(g, r) ? GSL_EUNIMPL
		: mob_unsteady_perp_shear_e(g->beta, g->sigma, tol, r);
}

static int perp_shear_td(const mob_groups *g, double t, mob_bending_kind b,
			 mob_td *r)
{
	(void)b;
	if (mob_groups_power_law(g))
		return power_law_td(g, MOB_PERP, t, r);
	if (mob_groups_viscous(g))
		return mob_viscous_td_perp_shear_e(t, g->T_l, g->inv_beta_va,
						   r);
	return mob_td_perp_shear_e(t, g->T_l, r);
}

static int perp_shear_vacf(const mob_groups *g, double t, mob_bending_kind b,
			   mob_result *r)
{
	(void)b;
	if (mob_groups_power_law(g))
		return GSL_EUNIMPL;	/* refused by the shell before */
	if (mob_groups_viscous(g))
		return mob_viscous_vacf_perp_shear_e(t, g->T_l,
						     g->inv_beta_va, r);
	return mob_vacf_perp_shear_e(t, g->T_l, r);
}

static int perp_shear_closed(const mob_groups *g, mob_cresult *r)
{
	if (mob_groups_viscous(g))
		return mob_viscous_closed_perp_shear_e(viscous_beta(g), r);
	return mob_closed_perp_shear_e(g->beta, r);
}

static int perp_bending_steady(const mob_groups *g, mob_cresult *r)
{
	return mob_tension_steady_e(MOB_PERP, g->beta_b, beta_n_of(g), r);
}

static int perp_bending_unsteady(const mob_groups *g, double tol,
				 mob_cresult *r)
{
	return no_unsteady_tension(g, r) ? GSL_EUNIMPL
		: mob_unsteady_perp_bending_e(g->beta_b, g->sigma, tol, r);
}

static int perp_bending_td(const mob_groups *g, double t, mob_bending_kind b,
			   mob_td *r)
{
	if (has_tension(g))
		return mob_tension_td_e(MOB_PERP, t, g->T_b, T_t_of(g), r);
	return b == MOB_BEND_FIT ? mob_td_perp_bending_fit_e(t, g->T_b, r)
				 : mob_td_perp_bending_e(t, g->T_b, r);
}

static int perp_bending_vacf(const mob_groups *g, double t,
			     mob_bending_kind b, mob_result *r)
{
	if (has_tension(g))
		return mob_tension_vacf_e(MOB_PERP, t, g->T_b, T_t_of(g), r);
	return b == MOB_BEND_FIT ? mob_vacf_perp_bending_fit_e(t, g->T_b, r)
				 : mob_vacf_perp_bending_e(t, g->T_b, r);
}

static int perp_bending_closed(const mob_groups *g, mob_cresult *r)
{
	return mob_closed_tension_e(MOB_PERP, g->beta_b, beta_n_of(g), r);
}

/* Hard-wall limits per R/z0 (DESIGN.md §3): par -15/32 shear, -3/32
 * bending; perp -3/16 shear, -15/16 bending. */
static const mob_part par_parts[] = {
	{ "shear", MOB_PAR, -15.0 / 32, 1, par_shear_steady, par_shear_unsteady,
	  par_shear_td, par_shear_vacf, par_shear_closed, "s" },
	{ "bending", MOB_PAR, -3.0 / 32, 3, par_bending_steady,
	  par_bending_unsteady, par_bending_td, par_bending_vacf,
	  par_bending_closed, "b" },
};
static const mob_part perp_parts[] = {
	{ "shear", MOB_PERP, -3.0 / 16, 1, perp_shear_steady, perp_shear_unsteady,
	  perp_shear_td, perp_shear_vacf, perp_shear_closed, "s" },
	{ "bending", MOB_PERP, -15.0 / 16, 3, perp_bending_steady,
	  perp_bending_unsteady, perp_bending_td, perp_bending_vacf,
	  perp_bending_closed, "b" },
};

const mob_part *mob_parts(mob_dir dir, int *n)
{
	/* the rows' count, so that a new row is all a new part needs */
	*n = dir == MOB_PAR ? (int)(sizeof par_parts / sizeof par_parts[0])
			    : (int)(sizeof perp_parts / sizeof perp_parts[0]);
	return dir == MOB_PAR ? par_parts : perp_parts;
}

double mob_wall_mobility(const mob_params *p, mob_dir dir)
{
	return 1 + mob_wall_coefficient(dir) * mob_ratio(p);
}

double mob_wall_coefficient(mob_dir dir)
{
	int n;
	const mob_part *parts = mob_parts(dir, &n);
	double c = 0;

	for (int i = 0; i < n; i++)
		c += parts[i].wall;
	return c;
}
