/* rotation_td.c - the rotational time domain (rotation_td.h): rotation.h's
 * terms mapped to timedomain.h's integrals. */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "rotation_td.h"
#include "tension.h"

/* 2 D_r t: kB T, 8 pi, eta, R^3, the quotient and the product with 2 t;
 * a bound of ~10 roundings, as model.c's D0T_ROUNDING. */
#define D_RT_ROUNDING (6 * MOB_EPS)

double mob_rotation_D0(const mob_params *p)
{
	/* kB T/(8 pi eta R^3) = (3/(4 R^2)) kB T/(6 pi eta R) */
	return mob_D0(p) * 0.75 / (p->R * p->R);
}

double mob_rotation_longest_t(const mob_params *p)
{
	return DBL_MAX / (4 * mob_rotation_D0(p));
}

/* The time scale T_g of a term's group (g = omega T_g; beta_b^3/8 =
 * omega T_b) and the factor that turns timedomain.h's perp shear (K3) or
 * par bending (B5) into the term (rotation_td.h). */
static double term_time(const mob_rot_term *t, const mob_groups *g)
{
	switch (t->group) {
	case MOB_ROT_BETA: return g->T_l;
	case MOB_ROT_BETA_T: return 2 * g->T_s; /* beta_t = 2 omega T_s */
	default: return g->T_b;
	}
}

static double term_factor(const mob_rot_term *t)
{
	return t->c * (t->kernel == MOB_ROT_K3 ? 2.0 / 3 : 4.0 / 3);
}

/* acc += c r with r's err and the rounding of the product and the sum. */
static void add_scaled(mob_result *acc, double c, const mob_result *r)
{
	double v = c * r->val;

	acc->val += v;
	acc->err += fabs(c) * r->err + 2 * MOB_EPS * fabs(v);
}

static int term_td(const mob_rot_term *t, const mob_groups *g, double time,
		   mob_td *r)
{
	double T = term_time(t, g);

	if (t->kernel == MOB_ROT_K3)
		return mob_td_perp_shear_e(time, T, r);
	/* the normal kernel, with tension where there is one (tension.h;
	 * without, the bending part of timedomain.h) */
	return g->inv_T_t != 0 ? mob_tension_td_e(MOB_PAR, time, T, 1 / g->inv_T_t, r)
			       : mob_td_par_bending_e(time, T, r);
}

static int term_vacf(const mob_rot_term *t, const mob_groups *g, double time,
		     mob_result *r)
{
	double T = term_time(t, g);

	if (t->kernel == MOB_ROT_K3)
		return mob_vacf_perp_shear_e(time, T, r);
	return g->inv_T_t != 0
		       ? mob_tension_vacf_e(MOB_PAR, time, T, 1 / g->inv_T_t, r)
		       : mob_vacf_par_bending_e(time, T, r);
}

static int valid_axis(mob_rot_kind kind)
{
	return kind == MOB_ROT_PAR || kind == MOB_ROT_PERP;
}

int mob_rotation_td_parts_e(mob_rot_kind kind, const mob_groups *g, double t,
			    mob_td part[2])
{
	if (!valid_axis(kind))
		return GSL_EINVAL;
	for (int b = 0; b < 2; b++) {
		int n;
		const mob_rot_term *terms = mob_rotation_terms(kind, b, &n);

		part[b].delta = part[b].tdp = (mob_result){ 0, 0 };
		for (int i = 0; i < n; i++) {
			mob_td r;
			int status = term_td(&terms[i], g, t, &r);

			if (status)
				return status;
			add_scaled(&part[b].delta, term_factor(&terms[i]), &r.delta);
			add_scaled(&part[b].tdp, term_factor(&terms[i]), &r.tdp);
		}
	}
	return GSL_SUCCESS;
}

int mob_rotation_vacf_parts_e(mob_rot_kind kind, const mob_groups *g,
			      double t, mob_result part[2])
{
	if (!valid_axis(kind))
		return GSL_EINVAL;
	for (int b = 0; b < 2; b++) {
		int n;
		const mob_rot_term *terms = mob_rotation_terms(kind, b, &n);

		part[b] = (mob_result){ 0, 0 };
		for (int i = 0; i < n; i++) {
			mob_result r;
			int status = term_vacf(&terms[i], g, t, &r);

			if (status)
				return status;
			add_scaled(&part[b], term_factor(&terms[i]), &r);
		}
	}
	return GSL_SUCCESS;
}

/* eps^3 = (R/z0)^3 and the time scales of p. */
static double groups_and_eps3(const mob_params *p, mob_groups *g)
{
	mob_groups_at(p, 0, 0, g);
	return g->ratio * g->ratio * g->ratio;
}

/* An err of at least the subnormal spacing where v has left the normal
 * range (as model.c's). */
static double subnormal_floor(double v, double err)
{
	return fabs(v) < DBL_MIN ? fmax(err, DBL_TRUE_MIN) : err;
}

static int time_ok(const mob_params *p, double t)
{
	if (!(t > 0) || isinf(t))
		return GSL_EDOM;
	return t > mob_rotation_longest_t(p) ? GSL_EOVRFLW : GSL_SUCCESS;
}

int mob_rotation_msad_at(const mob_params *p, mob_rot_kind kind, double t,
			 mob_rotation_msad *out)
{
	mob_groups g;
	mob_td part[2];
	double eps3 = groups_and_eps3(p, &g), two_drt, one_minus, wall;
	mob_result d = { 0, 0 }, q = { 0, 0 };
	int status = time_ok(p, t);

	if (!status)
		status = mob_rotation_td_parts_e(kind, &g, t, part);
	if (status)
		return status;
	for (int b = 0; b < 2; b++) {
		add_scaled(&d, eps3, &part[b].delta);
		add_scaled(&q, eps3, &part[b].tdp);
	}
	/* eps^3: two more roundings of each */
	d.err += 2 * MOB_EPS * fabs(d.val);
	q.err += 2 * MOB_EPS * fabs(q.val);
	one_minus = 1 - d.val;
	two_drt = 2 * mob_rotation_D0(p) * t;
	wall = mob_rotation_wall_part(kind, 0) + mob_rotation_wall_part(kind, 1);
	out->delta = d;
	out->alpha.val = 1 - q.val / one_minus;
	out->alpha.err = (q.err + fabs(1 - out->alpha.val) * d.err) /
				 fabs(one_minus) + 2 * MOB_EPS;
	out->msad = two_drt * one_minus;
	out->msad_bulk = two_drt;
	out->msad_wall = two_drt * (1 + wall * eps3);
	out->err = subnormal_floor(out->msad,
				   two_drt * (d.err + MOB_EPS) +
					   D_RT_ROUNDING * fabs(out->msad));
	return GSL_SUCCESS;
}

/* The scaled VACF's time: T_s, or T_b without a finite nonzero T_s (the
 * translational vacf's choice, model.c), or 0. */
static double vacf_scale(const mob_groups *g)
{
	if (g->T_s > 0 && isfinite(g->T_s))
		return g->T_s;
	return g->T_b > 0 && isfinite(g->T_b) ? g->T_b : 0;
}

int mob_rotation_vacf_at(const mob_params *p, mob_rot_kind kind, double t,
			 mob_rotation_vacf *out)
{
	mob_groups g;
	mob_result part[2], sum = { 0, 0 };
	double eps3 = groups_and_eps3(p, &g), Dr = mob_rotation_D0(p);
	double T = vacf_scale(&g);
	int status = time_ok(p, t);

	if (status == GSL_EOVRFLW)
		status = GSL_SUCCESS;	/* phi_r does not grow with t */
	if (!status)
		status = mob_rotation_vacf_parts_e(kind, &g, t, part);
	if (status)
		return status;
	for (int b = 0; b < 2; b++) {
		add_scaled(&sum, 1, &part[b]);
		out->scaled_part[b] = -eps3 * part[b].val * T;
	}
	out->phi.val = Dr * eps3 * sum.val;
	out->phi.err = subnormal_floor(out->phi.val,
				       Dr * eps3 * sum.err +
					       (2 * MOB_EPS + D_RT_ROUNDING) *
						       fabs(out->phi.val));
	out->scaled = -eps3 * sum.val * T;
	return GSL_SUCCESS;
}
