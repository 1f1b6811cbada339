/* vacf_unsteady.c - the VACF of the model with fluid inertia (model.h,
 * mob_model_vacf_unsteady): the bulk's in closed form (bulk.h, unsteady.h),
 * each membrane part's through the fluctuation-dissipation theorem.
 *
 * Route.  With F(omega) = Re Delta mu(omega)/mu0 of a part, the FDT gives
 * MSD(t) = (4 D0/pi) int_0^inf F (1 - cos omega t)/omega^2 domega, and the
 * VACF is half its second derivative,
 *   phi(t)/D0 = (2/pi) int_0^inf F(omega) cos(omega t) domega,
 * a cosine transform whose integrand oscillates forever under an F that
 * is flat over the many periods where F has its features at omega >> 1/t.
 * Differentiating instead the rate (dMSD/dt)/(2 D0) = (2/pi) int F sin(omega
 * t)/omega domega with respect to t at fixed u = omega t moves the
 * derivative onto F: d/dt F(u/t) = -(1/t) G(u/t) with G = dF/d ln omega,
 * so
 *   phi(t)/D0 = -(1/t) (2/pi) int_0^inf G(omega) sin(omega t)/omega domega,
 * the rate integral of fdt.h with G in place of Re m (its sin u/u kernel
 * decays; fdt.c's panels and tails apply unchanged).  A Debye part F =
 * -a/(1 + omega^2 tau^2) gives -(a/tau) e^{-t/tau}, the steady VACF of
 * timedomain.h.  With finite moduli F = O(omega^-3) and int F = 0 (no jump
 * at t = 0, model.c), so int G domega = [omega F] - int F = 0: the sum-rule
 * route of fdt.h holds for G as for F.
 *
 * G by central differences in ln omega with steps h and h/2 and one
 * Richardson step (error O(h^4); the mobility's features are a decade
 * wide in ln omega, 2.3 >> h); err is |D(h/2) - D(h)| h^2 (the size of
 * the next term) plus the parts' own err amplified by the differencing,
 * (3/h) err_F.
 */
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "bulk.h"
#include "fdt.h"
#include "model.h"
#include "parts.h"
#include "unsteady.h"

#define LOG_STEP 0.02
/* The VACF's G is good to ~1e-10 (the Richardson step's residual):
 * what the FDT works to, and what the status promises. */
#define VACF_FDT_WORK_TOL 1e-10
#define VACF_FDT_TOL 1e-6

/* One part of one set: what the callback needs. */
typedef struct part_ctx {
	const mob_params *p;
	const mob_part *part;
} part_ctx;

/* Re Delta mu/mu0 of the part at omega (R/z0 included), with its err. */
static int part_re(const part_ctx *c, double omega, double *re, double *err)
{
	mob_groups g;
	mob_cresult r;
	int status;

	mob_groups_at(c->p, omega, 1, &g);
	status = c->part->unsteady(&g, MOB_UNSTEADY_TOL, &r);
	if (status)
		return status;
	*re = g.ratio * creal(r.val);
	*err = g.ratio * r.err_re + MOB_EPS * fabs(*re);
	return GSL_SUCCESS;
}

/* [F(omega e^h) - F(omega e^-h)]/(2h), and the larger err of the two. */
static int central(const part_ctx *c, double omega, double h, double *d,
		   double *err)
{
	double a, b, ea, eb;
	int status = part_re(c, omega * exp(h), &a, &ea);

	if (!status)
		status = part_re(c, omega * exp(-h), &b, &eb);
	if (status)
		return status;
	*d = (a - b) / (2 * h);
	*err = fmax(ea, eb);
	return GSL_SUCCESS;
}

/* The FDT callback: G(omega) = dF/d ln omega (the header's route). */
static int part_log_slope(double omega, void *vctx, double complex *m,
			  double *err)
{
	const part_ctx *c = vctx;
	double d1, d2, e1, e2;
	int status = central(c, omega, LOG_STEP, &d1, &e1);

	if (!status)
		status = central(c, omega, LOG_STEP / 2, &d2, &e2);
	if (status)
		return status;
	*m = (4 * d2 - d1) / 3;
	*err = fabs(d2 - d1) * LOG_STEP * LOG_STEP +
	       3 * fmax(e1, e2) / LOG_STEP + 2 * MOB_EPS * fabs(creal(*m));
	return GSL_SUCCESS;
}

/* Whether the part stays rigid at high frequency (a modulus inf): then
 * F ~ 1/omega and the VACF has a jump at 0 (model.c, membrane_softens). */
static int softens(const mob_params *p)
{
	return isfinite(p->ks) && isfinite(p->ka) && isfinite(p->kb);
}

/* phi_part(t)/D0 = -(1/t) rate_G. */
static int part_vacf(const mob_params *p, const mob_part *part, double t,
		     mob_result *v)
{
	part_ctx c = { p, part };
	int status = mob_fdt_vacf_of_slope_e(part_log_slope, &c, t,
					     VACF_FDT_WORK_TOL, softens(p), v);

	return status == GSL_ETOL ? GSL_SUCCESS : status;
}

/* The exact bulk's VACF at long times, tau = t/tau_m >= BULK_LONG (where
 * bulk.h's closed form, its t^{-3/2} tail left of two O(t^{-1/2}) terms,
 * keeps only ~1e-13 tau relative accuracy): mu/mu0 = 1/(1 + c x + x^2)
 * = sum a_n x^n, x = sqrt(s tau_m), a_0 = 1, a_1 = -c, a_n = -c a_{n-1} -
 * a_{n-2}; the even powers are polynomials in s (nothing at t > 0), each
 * odd one s^{n/2} is the transform of t^{-n/2-1}/Gamma(-n/2), so
 *   phi/D0 = (1/tau_m) sum_{n odd} a_n tau^{-n/2-1}/Gamma(-n/2),
 * an asymptotic series (1/Gamma(-n/2) grows like Gamma(n/2)) whose
 * terms fall until n ~ tau/2.62^2: at tau >= 1e3 to rounding within ~30
 * terms; the leading one is bulk.h's c/(2 sqrt(pi)) tau^{-3/2}.  err: the
 * rounding of each term and twice a bound on the first term left out. */
#define BULK_LONG 1e3

static void bulk_vacf_long(double tau, double c, double tau_m, mob_result *v)
{
	double a_prev = 1, a = -c, gamma = -2 * sqrt(M_PI); /* Gamma(-1/2) */
	double pw = pow(tau, -1.5), sum = 0, abs_sum = 0;

	for (int n = 1; n < 120; n += 2) {
		double a_next, term = a * pw / gamma;

		sum += term;
		abs_sum += fabs(term);
		/* a_n alone may vanish (c = sqrt 3: a_5 = 0); a_{n-1} and a_n
		 * never both, and bound the next terms' coefficients */
		if ((fabs(a) + fabs(a_prev)) * fabs(pw / gamma) <=
		    1e-17 * fabs(sum))
			break;
		/* two steps of the recurrence to the next odd n */
		a_next = -c * a - a_prev;
		a_prev = a_next;
		a = -c * a_next - a;
		pw /= tau;
		gamma /= -(n / 2.0 + 1);	/* Gamma(z) = Gamma(z+1)/z */
	}
	v->val = sum / tau_m;
	v->err = (2 * (fabs(a) + fabs(a_prev)) * fabs(pw / gamma) +
		  4 * MOB_EPS * abs_sum) / tau_m;
}

/* The bulk's phi(t)/D0: exact (bulk.h: phi(0+) = kB T/m_eff = D0/tau_m;
 * the series above at long times) or the paper's, D0 sqrt(tau_f/(4 pi
 * t^3)) e^{-tau_f/(4 t)} (unsteady.h). */
int mob_model_bulk_vacf(const mob_params *p, mob_model_kind model, double t,
			mob_result *v)
{
	mob_bulk_times bt = mob_bulk_times_of(p);
	mob_bulk_td b;
	int status;

	if (mob_model_paper_bulk(model)) {
		double tau_f = p->rho * p->R * p->R / p->eta;

		v->val = tau_f > 0 ? sqrt(tau_f / (4 * M_PI * t * t * t)) *
					     exp(-tau_f / (4 * t))
				   : 0;
		v->err = 8 * MOB_EPS * fabs(v->val);
		return GSL_SUCCESS;
	}
	if (!(bt.tau_m > 0)) {
		*v = (mob_result){ 0, 0 };
		return GSL_SUCCESS;
	}
	if (t >= BULK_LONG * bt.tau_m) {
		bulk_vacf_long(t / bt.tau_m, sqrt(bt.tau_f / bt.tau_m),
			       bt.tau_m, v);
		return GSL_SUCCESS;
	}
	status = mob_bulk_time_e(t, bt, &b);
	if (status && status != GSL_ETOL)
		return status;
	v->val = b.vacf.val / bt.tau_m;
	v->err = b.vacf.err / bt.tau_m + 2 * MOB_EPS * fabs(v->val);
	return GSL_SUCCESS;
}

int mob_model_vacf_unsteady(const mob_params *p, mob_dir dir, double t,
			    mob_model_kind model, double scale,
			    mob_vacf *out)
{
	double D0 = mob_D0(p);
	mob_result sum, b;
	int n, status;
	const mob_part *parts = mob_parts(dir, &n);

	if (!(t > 0) || isinf(t))
		return GSL_EDOM;
	status = mob_model_bulk_vacf(p, model, t, &b);
	if (status)
		return status;
	sum = b;
	out->nparts = n;
	for (int i = 0; i < n; i++) {
		mob_result v;

		status = part_vacf(p, &parts[i], t, &v);
		if (status)
			return status;
		sum.val += v.val;
		sum.err += v.err + MOB_EPS * fabs(sum.val);
		out->scaled_part[i] = -v.val * scale;
	}
	out->phi.val = D0 * sum.val;
	out->phi.err = D0 * sum.err + 4 * MOB_EPS * fabs(out->phi.val);
	if (fabs(out->phi.val) < DBL_MIN)
		out->phi.err += DBL_TRUE_MIN;
	out->scaled = -sum.val * scale;
	return sum.err <= VACF_FDT_TOL * (fabs(b.val) + fabs(sum.val - b.val)) ||
			       sum.err <= VACF_FDT_TOL * fabs(sum.val)
		       ? GSL_SUCCESS
		       : GSL_ETOL;
}
