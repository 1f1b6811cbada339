/* ref_parts.c - the part table of the Arb references (reference.h): the
 * twin of each row of parts.c, in the same order, so that a reference
 * sums the same parts as the fast path by looping over them. */
#include "reference.h"

/* Tension's groups are given only for sets with tension > 0 (refrows.c);
 * then the normal part is tension.h's. */
static int has_tension(arb_srcptr x)
{
	return x != NULL;
}

/* Viscosity's groups are given only for sets with etas or etaa > 0. */
static int has_viscosity(const mob_ref_args *a)
{
	return a->inv_vs != NULL;
}

static int par_shear_steady(acb_t v, const mob_ref_args *a)
{
	if (a->power_law)
		return mob_ref_viscoelastic_steady_arb(v, MOB_PAR, a->cinv_b,
						       a->cinv_bt);
	if (has_viscosity(a))
		return mob_ref_viscous_steady_arb(v, MOB_PAR, a->beta,
						  a->beta_t, a->inv_vs,
						  a->inv_va);
	return mob_ref_steady_par_shear_arb(v, a->beta, a->beta_t);
}

static int par_shear_unsteady(acb_t v, const mob_ref_args *a)
{
	return mob_ref_unsteady_par_shear_arb(v, a->beta, a->beta_t, a->sigma);
}

static int par_shear_td(arb_t d, arb_t q, const mob_ref_args *a)
{
	if (has_viscosity(a))
		return mob_ref_viscous_td_arb(d, q, MOB_PAR, a->a_s, a->a_l,
					      a->inv_vs, a->inv_va);
	return mob_ref_td_par_shear_arb(d, q, a->a_s, a->a_l);
}

static int par_shear_vacf(arb_t v, const mob_ref_args *a)
{
	if (has_viscosity(a))
		return mob_ref_viscous_vacf_arb(v, MOB_PAR, a->a_s, a->a_l,
						a->inv_s, a->inv_l, a->inv_vs,
						a->inv_va);
	return mob_ref_vacf_par_shear_arb(v, a->a_s, a->a_l, a->inv_s,
					  a->inv_l);
}

static int par_bending_steady(acb_t v, const mob_ref_args *a)
{
	if (has_tension(a->beta_n))
		return mob_ref_tension_steady_arb(v, MOB_PAR, a->beta_b, a->beta_n);
	return mob_ref_steady_par_bending_arb(v, a->beta_b);
}

static int par_bending_unsteady(acb_t v, const mob_ref_args *a)
{
	return mob_ref_unsteady_par_bending_arb(v, a->beta_b, a->sigma);
}

static int par_bending_td(arb_t d, arb_t q, const mob_ref_args *a)
{
	if (has_tension(a->a_t))
		return mob_ref_tension_td_arb(d, q, MOB_PAR, a->a_b, a->a_t);
	return mob_ref_td_par_bending_arb(d, q, a->a_b);
}

static int par_bending_vacf(arb_t v, const mob_ref_args *a)
{
	if (has_tension(a->a_t))
		return mob_ref_tension_vacf_arb(v, MOB_PAR, a->a_b, a->a_t,
						a->inv_b, a->inv_t);
	return mob_ref_vacf_par_bending_arb(v, a->a_b, a->inv_b);
}

static int perp_shear_steady(acb_t v, const mob_ref_args *a)
{
	if (a->power_law)
		return mob_ref_viscoelastic_steady_arb(v, MOB_PERP, a->cinv_b,
						       a->cinv_bt);
	if (has_viscosity(a))
		return mob_ref_viscous_steady_arb(v, MOB_PERP, a->beta,
						  a->beta_t, a->inv_vs,
						  a->inv_va);
	return mob_ref_steady_perp_shear_arb(v, a->beta);
}

static int perp_shear_unsteady(acb_t v, const mob_ref_args *a)
{
	return mob_ref_unsteady_perp_shear_arb(v, a->beta, a->sigma);
}

static int perp_shear_td(arb_t d, arb_t q, const mob_ref_args *a)
{
	if (has_viscosity(a))
		return mob_ref_viscous_td_arb(d, q, MOB_PERP, a->a_s, a->a_l,
					      a->inv_vs, a->inv_va);
	return mob_ref_td_perp_shear_arb(d, q, a->a_l);
}

static int perp_shear_vacf(arb_t v, const mob_ref_args *a)
{
	if (has_viscosity(a))
		return mob_ref_viscous_vacf_arb(v, MOB_PERP, a->a_s, a->a_l,
						a->inv_s, a->inv_l, a->inv_vs,
						a->inv_va);
	return mob_ref_vacf_perp_shear_arb(v, a->a_l, a->inv_l);
}

static int perp_bending_steady(acb_t v, const mob_ref_args *a)
{
	if (has_tension(a->beta_n))
		return mob_ref_tension_steady_arb(v, MOB_PERP, a->beta_b, a->beta_n);
	return mob_ref_steady_perp_bending_arb(v, a->beta_b);
}

static int perp_bending_unsteady(acb_t v, const mob_ref_args *a)
{
	return mob_ref_unsteady_perp_bending_arb(v, a->beta_b, a->sigma);
}

static int perp_bending_td(arb_t d, arb_t q, const mob_ref_args *a)
{
	if (has_tension(a->a_t))
		return mob_ref_tension_td_arb(d, q, MOB_PERP, a->a_b, a->a_t);
	return mob_ref_td_perp_bending_arb(d, q, a->a_b);
}

static int perp_bending_vacf(arb_t v, const mob_ref_args *a)
{
	if (has_tension(a->a_t))
		return mob_ref_tension_vacf_arb(v, MOB_PERP, a->a_b, a->a_t,
						a->inv_b, a->inv_t);
	return mob_ref_vacf_perp_bending_arb(v, a->a_b, a->inv_b);
}

static const mob_ref_part par_parts[] = {
	{ "shear", MOB_PAR, par_shear_steady, par_shear_unsteady,
	  par_shear_td, par_shear_vacf },
	{ "bending", MOB_PAR, par_bending_steady, par_bending_unsteady,
	  par_bending_td, par_bending_vacf },
};
static const mob_ref_part perp_parts[] = {
	{ "shear", MOB_PERP, perp_shear_steady, perp_shear_unsteady,
	  perp_shear_td, perp_shear_vacf },
	{ "bending", MOB_PERP, perp_bending_steady, perp_bending_unsteady,
	  perp_bending_td, perp_bending_vacf },
};

const mob_ref_part *mob_ref_parts(mob_dir dir, int *n)
{
	/* the rows' count, so that a new row is all a new part needs */
	*n = dir == MOB_PAR ? (int)(sizeof par_parts / sizeof par_parts[0])
			    : (int)(sizeof perp_parts / sizeof perp_parts[0]);
	return dir == MOB_PAR ? par_parts : perp_parts;
}
