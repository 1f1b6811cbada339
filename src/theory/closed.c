/* closed.c - steady corrections through F_n = e^z E_n (closed.h). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "closed.h"
#include "expint.h"

/* acc += c F, with F's error bound (one bound on |error|, expint.h). */
static void add_term(mob_cresult *acc, double complex c, const mob_cresult *f)
{
	double e = cabs(c) * fmax(f->err_re, f->err_im);

	acc->val += c * f->val;
	acc->err_re += e;
	acc->err_im += e;
}

/* The rounding of the final sum, added to each part's bound. */
static void add_rounding(mob_cresult *r, int terms)
{
	r->err_re += terms * MOB_EPS * fabs(creal(r->val));
	r->err_im += terms * MOB_EPS * fabs(cimag(r->val));
}

static int exact(mob_cresult *r, double v)
{
	r->val = v;
	r->err_re = r->err_im = 0;
	return GSL_SUCCESS;
}

static int bad(mob_cresult *r)
{
	r->val = NAN;
	r->err_re = r->err_im = NAN;
	return GSL_EDOM;
}

/* -(3/8) [F_2/2 - F_3 + (3/4) F_4](i b): the longitudinal par-shear term. */
static int longitudinal(double beta, mob_cresult *acc)
{
	static const double c[3] = { -3.0 / 16, 3.0 / 8, -9.0 / 32 };
	mob_cresult f[3];
	int status;

	if (isinf(beta))
		return GSL_SUCCESS;
	status = mob_expint_scaled_range_e(2, 4, I * beta, f);
	for (int i = 0; i < 3 && !status; i++)
		add_term(acc, c[i], &f[i]);
	return status;
}

int mob_closed_par_shear_e(double beta, double beta_t, mob_cresult *r)
{
	mob_cresult f;
	int status = GSL_SUCCESS;

	if (!(beta >= 0) || !(beta_t >= 0))
		return bad(r);
	exact(r, 0);
	if (!isinf(beta_t)) {
		status = mob_expint_scaled_e(2, I * beta_t, &f);
		if (!status)
			add_term(r, -3.0 / 8, &f);
	}
	if (!status)
		status = longitudinal(beta, r);
	add_rounding(r, 4);
	return status;
}

int mob_closed_perp_shear_e(double beta, mob_cresult *r)
{
	mob_cresult f;
	int status;

	if (!(beta >= 0))
		return bad(r);
	if (isinf(beta))
		return exact(r, 0);
	exact(r, 0);
	status = mob_expint_scaled_e(4, I * beta, &f);
	add_term(r, -9.0 / 16, &f);
	add_rounding(r, 1);
	return status;
}

/* sum_m c[m] S_{m_lo + m}, S_m = sum_k w_k F_{m+1}(w_k), times scale. */
static int bending_sums(double bb, int m_lo, int m_hi, const double *c,
			double complex scale, mob_cresult *r)
{
	static const double theta[3] = { -M_PI / 2, M_PI / 6, 5 * M_PI / 6 };
	mob_cresult f[8];
	int status = GSL_SUCCESS;

	exact(r, 0);
	for (int k = 0; k < 3 && !status; k++) {
		double complex w = bb * cexp(I * theta[k]);

		status = mob_expint_scaled_range_e(m_lo + 1, m_hi + 1, w, f);
		for (int m = m_lo; m <= m_hi && !status; m++)
			add_term(r, scale * c[m - m_lo] * w, &f[m - m_lo]);
	}
	add_rounding(r, 9);
	return status;
}

int mob_closed_par_bending_e(double beta_b, mob_cresult *r)
{
	static const double c[1] = { 15.0 / 8 };

	if (!(beta_b >= 0))
		return bad(r);
	if (beta_b == 0 || isinf(beta_b))
		return exact(r, beta_b == 0 ? -3.0 / 32 : 0);
	return bending_sums(beta_b, 5, 5, c, I / (beta_b * beta_b * beta_b), r);
}

int mob_closed_perp_bending_e(double beta_b, mob_cresult *r)
{
	static const double c[3] = { 3.0 / 4, 3, 15.0 / 4 };

	if (!(beta_b >= 0))
		return bad(r);
	if (beta_b == 0 || isinf(beta_b))
		return exact(r, beta_b == 0 ? -15.0 / 16 : 0);
	return bending_sums(beta_b, 3, 5, c, I / (beta_b * beta_b * beta_b), r);
}
