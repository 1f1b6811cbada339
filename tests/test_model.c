/* test_model.c - the theory summed per parameter set: every extreme of
 * DESIGN.md §3 without NaN, the exact hard-wall limits, the paper's
 * numbers, and physical identities (equipartition of the PSD, MSD(T_D) =
 * R^2) that check the assembly independently of the parts' own tests. */
#include <check.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <acb.h>
#include "bulk.h"
#include "derived.h"
#include "fdt.h"
#include "model.h"
#include "params.h"
#include "parts.h"
#include "reference.h"
#include "tol.h"
#include "check_run.h"

static mob_params with(double ks, double ka, double kb)
{
	mob_params p = mob_params_default();

	p.ks = ks;
	p.ka = ka;
	p.kb = kb;
	return p;
}

/* The extremes of DESIGN.md §3. */
static mob_params extreme(int i)
{
	switch (i) {
	case 0: return with(0, 0.24, 2e-19);              /* fluid membrane */
	case 1: return with(5e-6, INFINITY, 2e-19);       /* incompressible */
	case 2: return with(5e-6, 5e-4, 0);               /* no bending */
	case 3: return with(5e-6, 5e-4, INFINITY);        /* rigid bending */
	case 4: return with(INFINITY, INFINITY, INFINITY);/* hard wall */
	case 5: return with(5e-6, 0, 2e-19);              /* C = 0 */
	case 6: return with(0, 0, 0);                     /* no membrane */
	default: return mob_params_default();
	}
}
#define N_EXTREMES 8

START_TEST(test_params_checks)
{
	mob_params p = mob_params_default();
	mob_param_id bad;

	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_SUCCESS);
	p.z0 = 90e-9;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_Z0);
	p = mob_params_default();
	p.eta = 0;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_ETA);
	p = mob_params_default();
	p.T = -1;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_T);
	p = mob_params_default();
	p.ks = -1e-6;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_KS);
	p = mob_params_default();
	p.kb = NAN;
	ck_assert_int_eq(mob_params_check(&p, &bad), GSL_EDOM);
	ck_assert_int_eq(bad, MOB_P_KB);
	for (int i = 0; i < N_EXTREMES; i++) {
		p = extreme(i);
		ck_assert_int_eq(mob_params_check(&p, &bad), GSL_SUCCESS);
	}
}
END_TEST

/* The validity notes: R/z0 > 2/3, and exactly where the first-order
 * perpendicular mobility 1 + c R/z0 (c of mob_wall_coefficient) stops
 * being positive, z0 <= 9R/8. */
START_TEST(test_params_notes)
{
	mob_params p = mob_params_default();
	double c = mob_wall_coefficient(MOB_PERP);

	ck_assert_uint_eq(mob_params_notes(&p), 0);
	p.z0 = 1.49 * p.R;
	ck_assert_uint_eq(mob_params_notes(&p), MOB_NOTE_BEYOND_VALIDATED);
	p.z0 = 1.51 * p.R;
	ck_assert_uint_eq(mob_params_notes(&p), 0);
	for (double z = 1.0; z < 1.3; z += 1.0 / 512) {
		int perp;

		p.z0 = z * p.R;
		perp = 1 + c * mob_ratio(&p) <= 0;
		ck_assert_int_eq(!!(mob_params_notes(&p) & MOB_NOTE_PERP_NOT_POSITIVE),
				 perp);
		ck_assert(mob_params_notes(&p) & MOB_NOTE_BEYOND_VALIDATED);
	}
	p.z0 = 9.0 / 8 * p.R;
	ck_assert(mob_params_notes(&p) & MOB_NOTE_PERP_NOT_POSITIVE);
}
END_TEST

START_TEST(test_groups_limits)
{
	mob_params p = with(0, 0.24, 0);

	ck_assert(isinf(mob_beta_t(&p, 1)));
	ck_assert(isfinite(mob_beta(&p, 1)) && mob_beta(&p, 1) > 0);
	ck_assert(isinf(mob_beta_b(&p, 1)));
	p = with(INFINITY, INFINITY, INFINITY);
	ck_assert(mob_beta(&p, 1) == 0 && mob_beta_t(&p, 1) == 0 &&
		  mob_beta_b(&p, 1) == 0);
	ck_assert(mob_T_s(&p) == 0 && mob_T_b(&p) == 0);
	ck_assert(mob_beta(&p, 0) == 0);
	p = mob_params_default();
	/* tau_s ~ 37 us and tau_b ~ 22 us (the paper's text, 2 digits) */
	ck_assert(fabs(mob_tau_s(&p) - 37e-6) < 0.5e-6);
	ck_assert(fabs(mob_tau_b(&p) - 22e-6) < 0.6e-6);
}
END_TEST

/* Every extreme, both directions, 24 decades of frequency: finite. */
START_TEST(test_mobility_extremes_finite)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double f = 1e-12; f < 1e13; f *= 10) {
				mob_mobility m;
				int s = mob_model_mobility(&p, (mob_dir)d,
							   2 * M_PI * f,
							   MOB_STEADY, &m);

				ck_assert_msg(s == GSL_SUCCESS,
					      "extreme %d dir %d f %g: %s", i,
					      d, f, gsl_strerror(s));
				ck_assert_msg(isfinite(creal(m.total.val)) &&
						      isfinite(cimag(m.total.val)),
					      "extreme %d dir %d f %g not finite",
					      i, d, f);
			}
		}
	}
}
END_TEST

/* All moduli infinite: exactly the hard wall at every frequency; no
 * moduli: exactly no correction. */
START_TEST(test_mobility_wall_exact)
{
	mob_params wall = extreme(4), none = extreme(6);

	for (int d = 0; d < 2; d++) {
		double want = mob_wall_coefficient((mob_dir)d) * mob_ratio(&wall);

		for (double f = 1e-6; f < 1e12; f *= 10) {
			mob_mobility m;

			ck_assert_int_eq(mob_model_mobility(&wall, (mob_dir)d,
							    2 * M_PI * f,
							    MOB_STEADY, &m), 0);
			ck_assert(tol_check("wall re", creal(m.total.val), want,
					    0, 4 * TOL_EPS, 0));
			ck_assert(cimag(m.total.val) == 0);
			ck_assert_int_eq(mob_model_mobility(&none, (mob_dir)d,
							    2 * M_PI * f,
							    MOB_STEADY, &m), 0);
			ck_assert(m.total.val == 0);
		}
	}
}
END_TEST

/* Low frequency -> hard wall, high frequency -> bulk (default set). */
START_TEST(test_mobility_frequency_limits)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		double want = mob_wall_coefficient((mob_dir)d) * mob_ratio(&p);
		mob_mobility lo, hi;

		mob_model_mobility(&p, (mob_dir)d, 2 * M_PI * 1e-15, MOB_STEADY, &lo);
		mob_model_mobility(&p, (mob_dir)d, 2 * M_PI * 1e12, MOB_STEADY, &hi);
		/* the approach is linear in beta_b ~ omega^(1/3) (0.35 beta_b
		 * relative for perp): 6e-7 at 1e-15 Hz */
		ck_assert(tol_check("low f", creal(lo.total.val), want, 0, 1e-5, 0));
		ck_assert(cabs(hi.total.val) < 1e-5);
	}
}
END_TEST

/* Delta(t) finite for every extreme over 18 decades; the wall gives the
 * exact constant and alpha = 1. */
START_TEST(test_time_extremes)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double t = 1e-12; t < 1e7; t *= 10) {
				mob_msd m;
				int s = mob_model_msd(&p, (mob_dir)d, t,
						      MOB_BEND_EXACT, MOB_STEADY,
						      &m);

				ck_assert_msg(s == 0 && isfinite(m.delta.val) &&
						      isfinite(m.alpha.val),
					      "extreme %d dir %d t %g", i, d, t);
				if (i == 4) {
					double want = -mob_wall_coefficient((mob_dir)d) *
						      mob_ratio(&p);

					ck_assert(tol_check("wall delta", m.delta.val,
							    want, m.delta.err,
							    4 * TOL_EPS, 0));
					ck_assert(fabs(m.alpha.val - 1) < 1e-15);
				}
			}
		}
	}
}
END_TEST

/* VACF, PSD and the unsteady mobility of every extreme: finite. */
START_TEST(test_other_extremes_finite)
{
	for (int i = 0; i < N_EXTREMES; i++) {
		mob_params p = extreme(i);

		for (int d = 0; d < 2; d++) {
			for (double x = 1e-9; x < 1e7; x *= 100) {
				mob_vacf v;
				mob_psd s;
				mob_mobility m;
				mob_dir dir = (mob_dir)d;

				ck_assert_int_eq(mob_model_vacf(&p, dir, x, MOB_BEND_EXACT, &v), 0);
				ck_assert_int_eq(mob_model_vacf(&p, dir, x, MOB_BEND_FIT, &v), 0);
				ck_assert_msg(isfinite(v.phi.val) && isfinite(v.scaled),
					      "vacf extreme %d dir %d t %g", i, d, x);
				ck_assert_int_eq(mob_model_psd(&p, dir, 1 / x, p.K, MOB_STEADY, &s), 0);
				ck_assert_msg(isfinite(s.psd.val) && s.psd.val > 0,
					      "psd extreme %d dir %d f %g", i, d, 1 / x);
				ck_assert_int_eq(mob_model_mobility(&p, dir, 1 / x, MOB_UNSTEADY, &m), 0);
				ck_assert_msg(isfinite(creal(m.total.val)) && isfinite(cimag(m.total.val)),
					      "unsteady extreme %d dir %d omega %g", i, d, 1 / x);
			}
		}
	}
}
END_TEST

/* Long times: the hard-wall diffusion D0 (1 - 9/16 R/z0), D0 (1 - 9/8 R/z0)
 * (the paper's statement); the slowest part approaches like t^(-1/3). */
START_TEST(test_long_time_wall)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		double wall = 1 + mob_wall_coefficient((mob_dir)d) * mob_ratio(&p);
		mob_msd a, b;

		mob_model_msd(&p, (mob_dir)d, 1e2, MOB_BEND_EXACT, MOB_STEADY, &a);
		mob_model_msd(&p, (mob_dir)d, 1e8, MOB_BEND_EXACT, MOB_STEADY, &b);
		ck_assert(fabs(b.msd / b.msd_bulk - wall) <
			  fabs(a.msd / a.msd_bulk - wall));
		/* the bending part approaches like (T_b/t)^(1/3) ~ 1e-4 at
		 * 1e8 s, with an O(1) coefficient */
		ck_assert(tol_check("D(1e8 s)/D0", b.msd / b.msd_bulk, wall, 0,
				    1e-3, 0));
		/* short times: bulk */
		mob_model_msd(&p, (mob_dir)d, 1e-10, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert(fabs(a.msd / a.msd_bulk - 1) < 1e-3);
	}
}
END_TEST

/* The paper's numbers: minimum local exponent 0.92 (par) and 0.87 (perp);
 * with exact bending 0.9225 and 0.8714 (DESIGN.md §3, 4 digits). */
START_TEST(test_paper_minalpha)
{
	mob_params p = mob_params_default();
	mob_minalpha par, perp, par_fit, perp_fit;

	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PAR, MOB_BEND_EXACT,
					      MOB_STEADY, &par), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PERP, MOB_BEND_EXACT,
					      MOB_STEADY, &perp), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PAR, MOB_BEND_FIT,
					      MOB_STEADY, &par_fit), 0);
	ck_assert_int_eq(mob_derived_minalpha(&p, MOB_PERP, MOB_BEND_FIT,
					      MOB_STEADY, &perp_fit), 0);
	ck_assert_msg(fabs(par.alpha.val - 0.9225) < 5e-5, "par %.6f", par.alpha.val);
	ck_assert_msg(fabs(perp.alpha.val - 0.8714) < 5e-5, "perp %.6f", perp.alpha.val);
	ck_assert_msg(fabs(par_fit.alpha.val - 0.92) < 5e-3, "par fit %.6f", par_fit.alpha.val);
	ck_assert_msg(fabs(perp_fit.alpha.val - 0.87) < 5e-3, "perp fit %.6f", perp_fit.alpha.val);
	/* the minimum is a minimum: alpha is larger a factor 2 either side */
	for (int d = 0; d < 2; d++) {
		const mob_minalpha *m = d ? &perp : &par;
		mob_msd a, b;

		mob_model_msd(&p, (mob_dir)d, m->t / 2, MOB_BEND_EXACT, MOB_STEADY, &a);
		mob_model_msd(&p, (mob_dir)d, m->t * 2, MOB_BEND_EXACT, MOB_STEADY, &b);
		ck_assert(a.alpha.val > m->alpha.val && b.alpha.val > m->alpha.val);
	}
	/* the subdiffusive regime lasts to ~10 ms (par) and beyond (perp) */
	{
		mob_msd a;

		mob_model_msd(&p, MOB_PAR, 1e-3, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert_msg(a.alpha.val < 0.99, "par alpha(1 ms) %.4f", a.alpha.val);
		mob_model_msd(&p, MOB_PERP, 1e-2, MOB_BEND_EXACT, MOB_STEADY, &a);
		ck_assert_msg(a.alpha.val < 0.99, "perp alpha(10 ms) %.4f", a.alpha.val);
	}
}
END_TEST

/* T_D solves MSD(T_D) = R^2 and exceeds the bulk time. */
START_TEST(test_td)
{
	mob_params p = mob_params_default();

	for (int d = 0; d < 2; d++) {
		mob_td_result r;
		mob_msd m;

		ck_assert_int_eq(mob_derived_td(&p, (mob_dir)d, MOB_BEND_EXACT,
						MOB_STEADY, &r), 0);
		ck_assert(tol_check("td_bulk", r.td_bulk,
				    p.R * p.R / (2 * mob_D0(&p)), 0, 4 * TOL_EPS, 0));
		ck_assert(r.ratio > 1);
		mob_model_msd(&p, (mob_dir)d, r.td.val, MOB_BEND_EXACT, MOB_STEADY, &m);
		ck_assert(tol_check("MSD(T_D)", m.msd, p.R * p.R, m.err, 1e-10, 0));
	}
}
END_TEST

/* Equipartition: (1/pi) int_0^inf S(omega) domega = kB T/K for any
 * causal mobility (x = F/(K + i omega/mu) is analytic in the lower half
 * plane in the e^{+i omega t} convention), an identity that checks the PSD
 * assembly and the time convention of every term independently.  With the
 * bulk term of the other convention, exp(-R lambda sqrt(-i)), the unsteady
 * model misses it by 6e-3 to 1.2e-2 (psd and psd_bulk, every set). */
typedef struct psd_ctx {
	mob_params p;
	mob_dir dir;
	mob_model_kind model;
	int which; /* 0 membrane (psd), 1 bulk (psd_bulk), 2 wall (psd_wall) */
} psd_ctx;

static double psd_integrand(double u, void *v)
{
	psd_ctx *c = v;
	double omega = exp(u);
	mob_psd s;

	mob_model_psd(&c->p, c->dir, omega, c->p.K, c->model, &s);
	return omega * (c->which == 0 ? s.psd.val
			: c->which == 1 ? s.psd_bulk : s.psd_wall) / M_PI;
}

static mob_params preset_guv(void)
{
	mob_params p = mob_params_default();

	p.ks = 0;
	p.ka = 0.24;
	p.kb = 20 * MOB_KB * p.T;
	return p;
}

/* The integral in s = ln omega over [1e-10, 1e20] rad/s by QAG at 1e-12.
 * The tails are below 1e-13 kT/K: at low omega S -> S(0), which adds S(0)
 * 1e-10/pi ~ 1e-14 kT/K (omega_c = K mu0 Re m ~ 1e3 s^-1); at high omega S
 * <= 2 kT mu0 |m|/omega^2, which adds < 2 mu0 K/(pi 1e20) ~ 1e-16.  The
 * mobility is accurate to far better than the 1e-8 asked of the unsteady
 * parts where S matters (omega ~ omega_c, sigma ~ 1e-2: the parts are
 * nearly steady there), and the integrals come out within 1e-13; 1e-8
 * relative leaves room for the quadrature, and the old bulk sign misses by
 * 6e-3 or more. */
static double psd_integral(gsl_integration_workspace *w, psd_ctx *c)
{
	gsl_function f = { psd_integrand, c };
	double val, err;

	gsl_integration_qag(&f, log(1e-10), log(1e20), 0, 1e-12, 4000,
			    GSL_INTEG_GAUSS41, w, &val, &err);
	return val;
}

START_TEST(test_psd_equipartition)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(4000);
	mob_params sets[3] = { mob_params_default(), preset_guv(),
			       with(INFINITY, INFINITY, INFINITY) };
	static const char *set_name[3] = { "rbc", "guv", "wall" };
	static const char *col[3] = { "psd", "psd_bulk", "psd_wall" };
	int ok = 1;

	for (int k = 0; k < 3 * 2 * 2 * 3; k++) {
		int i = k / 12, m = k / 6 % 2, d = k / 3 % 2, which = k % 3;
		psd_ctx c = { sets[i], (mob_dir)d, (mob_model_kind)m, which };
		double want = MOB_KB * sets[i].T / sets[i].K;
		char what[96];

		snprintf(what, sizeof what, "equipartition %s %s %s %s",
			 set_name[i], m ? "unsteady" : "steady",
			 d ? "perp" : "par", col[which]);
		ok &= tol_check(what, psd_integral(w, &c), want, 0, 1e-8, 0);
	}
	gsl_integration_workspace_free(w);
	ck_assert_msg(ok, "equipartition");
}
END_TEST

/* x op= d for a double d (exact in Arb), op one of arb_mul, arb_div, arb_add. */
static void arb_op_d(void (*op)(arb_t, const arb_t, const arb_t, slong),
		     arb_t x, double d, slong prec)
{
	arb_t t;

	arb_init(t);
	arb_set_d(t, d);
	op(x, x, t, prec);
	arb_clear(t);
}

/* The bulk m in Arb from the parameters' exact binary values: with
 * bulk=paper exp(-x sqrt(i)), x = R (rho omega/eta)^(1/2); exact (bulk.h)
 * 1/(1 + sqrt(i w_f) + i w_m), w_f = omega rho R^2/eta, w_m = omega R^2
 * (rho + 2 rhop)/(9 eta) (rho + 2 rhop exact in doubles here). */
static void arb_bulk(acb_t m, const mob_params *p, double omega,
		     mob_model_kind model, slong prec)
{
	arb_t x, h;

	arb_init(x), arb_init(h);
	if (mob_model_paper_bulk(model)) {
		arb_set_d(x, p->rho);
		arb_op_d(arb_mul, x, omega, prec);
		arb_op_d(arb_div, x, p->eta, prec);
		arb_sqrt(x, x, prec);
		arb_op_d(arb_mul, x, p->R, prec);		/* x = R lambda */
		arb_set_ui(h, 2);
		arb_rsqrt(h, h, prec);
		arb_mul(h, h, x, prec);
		arb_neg(acb_realref(m), h);
		arb_neg(acb_imagref(m), h);
		acb_exp(m, m, prec);			/* exp(-x sqrt(i)) */
	} else {
		arb_set_d(x, p->R);
		arb_sqr(x, x, prec);
		arb_op_d(arb_mul, x, omega, prec);
		arb_op_d(arb_div, x, p->eta, prec);	/* omega R^2/eta */
		arb_set(h, x);
		arb_op_d(arb_mul, h, p->rho + 2 * mob_rhop(p), prec);
		arb_div_ui(h, h, 9, prec);
		arb_op_d(arb_mul, x, p->rho, prec);
		mob_ref_bulk_exact_arb(m, x, h, prec);
	}
	arb_clear(x), arb_clear(h);
}

/* S(omega) = 2 kB T mu0 Re m/|K mu0 m + i omega|^2 in Arb at 256 bits,
 * with m = bulk + total and mu0 = 1/(6 pi eta R) from the parameters'
 * exact binary values. */
static double arb_psd(const mob_params *p, double omega, double complex total,
		      mob_model_kind model)
{
	const slong prec = 256;
	arb_t x, h, mu0, k;
	acb_t m, z, tot;
	double out;

	arb_init(x), arb_init(h), arb_init(mu0), arb_init(k);
	acb_init(m), acb_init(z), acb_init(tot);
	arb_bulk(m, p, omega, model, prec);
	acb_set_d_d(tot, creal(total), cimag(total));
	acb_add(m, m, tot, prec);
	arb_const_pi(mu0, prec);
	arb_mul_ui(mu0, mu0, 6, prec);
	arb_op_d(arb_mul, mu0, p->eta, prec);
	arb_op_d(arb_mul, mu0, p->R, prec);
	arb_inv(mu0, mu0, prec);			/* mu0 */
	arb_set(k, mu0);
	arb_op_d(arb_mul, k, p->K, prec);
	acb_mul_arb(z, m, k, prec);
	arb_op_d(arb_add, acb_imagref(z), omega, prec);
	acb_abs(h, z, prec);
	arb_sqr(h, h, prec);				/* D */
	arb_mul(x, acb_realref(m), mu0, prec);
	arb_op_d(arb_mul, x, 2 * MOB_KB, prec);
	arb_op_d(arb_mul, x, p->T, prec);
	arb_div(x, x, h, prec);
	out = arf_get_d(arb_midref(x), ARF_RND_NEAR);
	arb_clear(x), arb_clear(h), arb_clear(mu0), arb_clear(k);
	acb_clear(m), acb_clear(z), acb_clear(tot);
	return out;
}

/* psd and psd_bulk of model=unsteady against Arb from f = 1e3 to 1e15 Hz,
 * both bulks.  bulk=paper: R lambda up to 7e3, where exp(-R lambda/sqrt 2)
 * underflows; psd_bulk (m = exp(-x sqrt(i)), computed directly, not as
 * 1 + (x - 1)) within 1e-12 + 3 x eps relative (the rounding of x,
 * amplified by the exponential and the phase) or below the smallest
 * double.  The exact bulk has no such amplification (bulk.h: 8 eps), and
 * 1e-12 holds for it too.  psd within its
 * own err (never negative, never NaN) for m = bulk + the fast membrane
 * total, whose own accuracy test_unsteady.c checks against Arb: this
 * checks the assembly and the error bound.  The old 1 + (x - 1) left
 * psd_bulk ~1e-16 mu0 kT/omega^2 of noise (1.03e-51 for 3.46e-58 at
 * 1e11 Hz) and gave negative err. */
START_TEST(test_psd_unsteady_vs_arb)
{
	mob_params sets[2] = { mob_params_default(),
			       with(INFINITY, INFINITY, INFINITY) };
	int ok = 1;

	for (int k = 0; k < 4; k++)
		for (int d = 0; d < 2; d++)
			for (double f = 1e3; f <= 1.001e15; f *= sqrt(10)) {
				int i = k % 2;
				mob_model_kind model = k < 2 ? MOB_UNSTEADY
							     : MOB_UNSTEADY_PAPER;
				const mob_params *p = &sets[i];
				double omega = 2 * M_PI * f;
				double x = p->R * sqrt(p->rho * omega / p->eta);
				double tol = 1e-12 + 3 * x * TOL_EPS;
				mob_mobility mob;
				mob_psd s;
				char what[96];
				double want_bulk, want;

				ck_assert_int_eq(mob_model_psd(p, (mob_dir)d, omega,
							       p->K, model,
							       &s), 0);
				ck_assert_int_eq(mob_model_mobility(p, (mob_dir)d,
								    omega, model,
								    &mob), 0);
				want_bulk = arb_psd(p, omega, 0, model);
				want = arb_psd(p, omega, mob.total.val, model);
				snprintf(what, sizeof what, "psd_bulk %s f=%g",
					 k < 2 ? "exact" : "paper", f);
				ok &= tol_check(what, s.psd_bulk, want_bulk, 0,
						tol, 1e-300);
				snprintf(what, sizeof what, "psd %s %s f=%g",
					 i ? "wall" : "rbc", d ? "perp" : "par", f);
				ok &= s.psd.err >= 0 && isfinite(s.psd.err) &&
				      isfinite(s.psd.val);
				ok &= tol_err_honest(what, s.psd.val, want,
						     s.psd.err);
				ok &= tol_check(what, s.psd.val, want, s.psd.err,
						1e-6, 1e-300);
			}
	ck_assert_msg(ok, "unsteady psd vs Arb");
}
END_TEST

/* omega^n Re Delta mu/mu0 of the unsteady model, in s = ln omega. */
struct moment_ctx {
	const mob_params *p;
	mob_dir dir;
	int n;
	int absolute;
};

static double moment_integrand(double s, void *v)
{
	const struct moment_ctx *c = v;
	double omega = exp(s), re;
	mob_mobility m;

	mob_model_mobility(c->p, c->dir, omega, MOB_UNSTEADY, &m);
	re = creal(m.total.val);
	return pow(omega, c->n + 1) * (c->absolute ? fabs(re) : re);
}

static double moment(const mob_params *p, mob_dir dir, int n, int absolute)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
	struct moment_ctx c = { p, dir, n, absolute };
	gsl_function f = { moment_integrand, &c };
	double val, err;

	gsl_integration_qag(&f, log(1e-2), log(1e24), 0, 1e-9, 1000,
			    GSL_INTEG_GAUSS41, w, &val, &err);
	gsl_integration_workspace_free(w);
	return val;
}

/* The unsteady MSD at short times (issue 14 item 5): down to 1e-12 s for
 * every preset and direction it succeeds, with a finite err below 1e-6
 * relative.  Independently: for a membrane with finite moduli Delta mu =
 * O(omega^-3) at high frequency, so its VACF has no jump, int_0^inf Re
 * Delta mu domega = 0 (checked here to 1e-7 of int |Re Delta mu|), and
 * with (1 - cos u)/u^2 = 1/2 - u^2/24 + O(u^4) the membrane's MSD ratio
 * is -(t^3/(12 pi)) int omega^2 Re Delta mu domega + O(t^4.5) (Re Delta mu
 * ~ omega^-4.5, whose u^4 moment diverges); at t = 1e-12 s the paper's
 * bulk term (bulk=paper, which has no mass) is e^{-2083} = 0 and the
 * O(t^1.5) relative correction ~1e-4, so the MSD ratio must match that
 * asymptote within 1e-3 (the exact bulk's kB T t^2/m_eff would hide it).
 * Before the fix the FDT integral failed its tolerance for t below
 * ~5e-10 s. */
START_TEST(test_unsteady_msd_short_times)
{
	mob_params sets[3] = { mob_params_default(), preset_guv(),
			       with(INFINITY, INFINITY, INFINITY) };
	static const char *name[3] = { "rbc", "guv", "wall" };
	static const double ts[] = { 1e-12, 1e-11, 1e-10, 5e-10, 1e-9 };
	int ok = 1;

	for (int i = 0; i < 3; i++)
		for (int d = 0; d < 2; d++) {
			for (size_t k = 0; k < sizeof ts / sizeof ts[0]; k++) {
				mob_msd m;
				int st = mob_model_msd(&sets[i], (mob_dir)d, ts[k],
						       MOB_BEND_EXACT,
						       MOB_UNSTEADY, &m);

				if (st || !(m.err >= 0) ||
				    !(m.err <= 1e-6 * fabs(m.msd)) ||
				    !isfinite(m.alpha.val)) {
					fprintf(stderr, "FAIL unsteady msd %s %s "
						"t=%g: status %d msd %g err %g\n",
						name[i], d ? "perp" : "par", ts[k],
						st, m.msd, m.err);
					ok = 0;
				}
			}
			if (i < 2) {
				const mob_params *p = &sets[i];
				double t = 1e-12, two_d0t = 2 * mob_D0(p) * t;
				double m0 = moment(p, (mob_dir)d, 0, 0);
				double a0 = moment(p, (mob_dir)d, 0, 1);
				double m2 = moment(p, (mob_dir)d, 2, 0);
				char what[80];
				mob_msd m;

				snprintf(what, sizeof what, "%s %s sum rule",
					 name[i], d ? "perp" : "par");
				ok &= tol_check(what, m0, 0, 0, 0, 1e-7 * a0);
				mob_model_msd(p, (mob_dir)d, t, MOB_BEND_EXACT,
					      MOB_UNSTEADY_PAPER, &m);
				snprintf(what, sizeof what, "%s %s t^3 asymptote",
					 name[i], d ? "perp" : "par");
				ok &= tol_check(what, m.msd / two_d0t,
						-t * t * t / (12 * M_PI) * m2,
						m.err / two_d0t, 1e-3, 0);
			}
		}
	ck_assert_msg(ok, "unsteady msd at short times");
}
END_TEST

/* The membrane's Delta mu/mu0 (R/z0 included) for the FDT, as model.c
 * builds it, so that the test can run the full FDT integral itself. */
static int membrane_mobility(double omega, void *ctx, double complex *m,
			     double *err)
{
	const struct moment_ctx *c = ctx;
	mob_mobility mob;
	int st = mob_model_mobility(c->p, c->dir, omega, MOB_UNSTEADY, &mob);

	*m = mob.total.val;
	*err = mob.total.err_re;
	return st;
}

/* The unsteady MSD at the shortest times (issue 14: t = 1e-16 s took 44 s
 * a point, 1e-20 s over a minute, 1e-200 s failed "max iterations", 1e-300
 * s "input domain error").  Below t_a = 1e-3 of the set's shortest time
 * (tau_m = 2.8e-9 s for rbc and guv) model.c scales the membrane's term
 * c t^4 from the FDT at t_a (model.h).  Checked, for both sets and
 * directions:
 *  - at t = 1e-12 and 2e-13 s, below t_a, against the full FDT integral
 *    run here at t: the branch's msd within its err plus the integral's
 *    (the membrane's term is ~7e-13 of the msd at 1e-12 s, 50 times its
 *    err, so leaving it out fails);
 *  - there also against the t^3 asymptote of the ratio, -(t^3/(12 pi))
 *    int omega^2 Re Delta mu domega (test_unsteady_msd_short_times: O(t^1.5)
 *    relative corrections, ~1e-4): 1e-3;
 *  - at t = 1e-16, 1e-20, 1e-200, 1e-300 s: success, a positive err,
 *    alpha within 2 sqrt(t/tau_m) of the ballistic 2 (the bulk's next
 *    term, ~0.5 c sqrt(t/tau_m), c <= 3), and under 3 s of CPU a point
 *    (the branch takes ~0.4 s; 30 s when MOBSH_SKIP_HEAVY marks a
 *    sanitizer or valgrind run). */
START_TEST(test_unsteady_msd_ballistic)
{
	mob_params sets[2] = { mob_params_default(), preset_guv() };
	static const char *name[2] = { "rbc", "guv" };
	static const double t_both[] = { 1e-12, 2e-13 };
	static const double t_short[] = { 1e-16, 1e-20, 1e-200, 1e-300 };
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");
	double cpu_max = heavy && *heavy ? 30 : 3;
	int ok = 1;

	for (int i = 0; i < 2; i++)
		for (int d = 0; d < 2; d++) {
			const mob_params *p = &sets[i];
			struct moment_ctx ctx = { p, (mob_dir)d, 0, 0 };
			double m2 = moment(p, (mob_dir)d, 2, 0);
			double tau_m = mob_bulk_times_of(p).tau_m;

			for (int k = 0; k < 2; k++) {
				double t = t_both[k], two_d0t = 2 * mob_D0(p) * t;
				mob_result rm, qm;
				mob_bulk_td b;
				mob_msd m;
				char what[80];

				ck_assert_int_eq(mob_model_msd(p, (mob_dir)d, t,
							       MOB_BEND_EXACT,
							       MOB_UNSTEADY, &m),
						 0);
				mob_bulk_time_e(t, mob_bulk_times_of(p), &b);
				mob_fdt_msd_rate_e(membrane_mobility, &ctx, t,
						   1e-12, 1, &rm, &qm);
				snprintf(what, sizeof what,
					 "%s %s t=%g branch vs FDT", name[i],
					 d ? "perp" : "par", t);
				ok &= tol_check(what, m.msd,
						two_d0t * (b.ratio.val + rm.val),
						m.err, 0,
						m.err + two_d0t * (rm.err +
								   b.ratio.err));
				snprintf(what, sizeof what,
					 "%s %s t=%g branch vs t^3", name[i],
					 d ? "perp" : "par", t);
				ok &= tol_check(what, m.msd / two_d0t - b.ratio.val,
						-t * t * t / (12 * M_PI) * m2,
						m.err / two_d0t, 1e-3, 0);
			}
			for (int k = 0; k < 4; k++) {
				clock_t c0 = clock();
				mob_msd m;
				int st = mob_model_msd(p, (mob_dir)d, t_short[k],
						       MOB_BEND_EXACT,
						       MOB_UNSTEADY, &m);
				double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;

				if (st || !(m.err > 0) || !isfinite(m.msd) ||
				    !(fabs(m.alpha.val - 2) <
				      2 * sqrt(t_short[k] / tau_m) + 1e-12) ||
				    cpu > cpu_max) {
					fprintf(stderr, "FAIL ballistic %s %s t=%g: "
						"status %d msd %g err %g alpha %g "
						"cpu %.2f s\n", name[i],
						d ? "perp" : "par", t_short[k], st,
						m.msd, m.err, m.alpha.val, cpu);
					ok = 0;
				}
			}
		}
	ck_assert_msg(ok, "unsteady msd in the ballistic regime");
}
END_TEST

/* minalpha DIR model=unsteady for every preset: succeeds, a finite err,
 * and a true minimum: alpha at t/2 and 2t (computed directly) is not
 * below it by more than the errors.  The inertial regime (t < tau_f) is
 * left out of the window: alpha > 1 there.  For the hard wall with the
 * paper's bulk alpha -> 1 from above (the sqrt(omega) terms cancel, and
 * so do its omega terms); the exact bulk's O(omega) term differs (2/3 i
 * omega tau_f with the added and the particle's mass, not 1/2), which
 * leaves MSD/(2 D t) -> wall (1 + B/t) with B > 0: alpha dips below 1
 * (0.9937 perp at ~1e-7 s) and returns to it from below (par stays
 * within 1e-2 of 1): a minimum within 1e-2 of 1. */
START_TEST(test_minalpha_unsteady)
{
	mob_params sets[3] = { mob_params_default(), preset_guv(),
			       with(INFINITY, INFINITY, INFINITY) };
	static const char *name[3] = { "rbc", "guv", "wall" };
	const char *heavy = getenv("MOBSH_SKIP_HEAVY");
	/* the sanitizer build (MOBSH_SKIP_HEAVY) looks for memory errors,
	 * which one set shows as well as three, at a third of the time */
	int nsets = heavy && *heavy ? 1 : 3;
	int ok = 1;

	for (int i = 0; i < nsets; i++)
		for (int d = 0; d < 2; d++) {
			mob_minalpha r;
			mob_msd lo, hi;
			int st = mob_derived_minalpha(&sets[i], (mob_dir)d,
						      MOB_BEND_EXACT,
						      MOB_UNSTEADY, &r);
			char what[80];

			snprintf(what, sizeof what, "minalpha %s %s unsteady",
				 name[i], d ? "perp" : "par");
			if (st || !isfinite(r.alpha.val) ||
			    !(r.alpha.err >= 0 && r.alpha.err < 1e-6)) {
				fprintf(stderr, "FAIL %s: status %d alpha %g err %g\n",
					what, st, r.alpha.val, r.alpha.err);
				ok = 0;
				continue;
			}
			if (i == 2) {
				mob_minalpha rp;

				st = mob_derived_minalpha(&sets[i], (mob_dir)d,
							  MOB_BEND_EXACT,
							  MOB_UNSTEADY_PAPER, &rp);
				ok &= st == 0 && tol_check(what, rp.alpha.val, 1,
							   rp.alpha.err, 1e-6, 0);
			}
			mob_model_msd(&sets[i], (mob_dir)d, r.t / 2,
				      MOB_BEND_EXACT, MOB_UNSTEADY, &lo);
			mob_model_msd(&sets[i], (mob_dir)d, r.t * 2,
				      MOB_BEND_EXACT, MOB_UNSTEADY, &hi);
			/* at the wall alpha tends to 1 from above as t grows
			 * (par, exact bulk): the minimum may be the search's
			 * end, not a local minimum, so only its value counts */
			if (!(i == 2 ? fabs(r.alpha.val - 1) < 1e-2
				     : lo.alpha.val >= r.alpha.val - r.alpha.err -
							  lo.alpha.err &&
				       hi.alpha.val >= r.alpha.val - r.alpha.err -
							  hi.alpha.err &&
				       r.alpha.val < 1)) {
				fprintf(stderr, "FAIL %s: %g at %g, neighbours %g %g\n",
					what, r.alpha.val, r.t, lo.alpha.val,
					hi.alpha.val);
				ok = 0;
			}
		}
	ck_assert_msg(ok, "minalpha model=unsteady");
}
END_TEST

/* The part table: each part reaches its own hard-wall limit as it
 * stiffens (steady mobility at beta, beta_b -> 0, and the time domain at
 * t >> every time scale, where Delta -> -limit), and the limits sum to
 * the wall coefficient.  The kernels are checked against Arb elsewhere;
 * this checks that the table wires each to its direction and limit. */
START_TEST(test_part_table_limits)
{
	for (int d = 0; d < 2; d++) {
		int n;
		const mob_part *parts = mob_parts((mob_dir)d, &n);
		double sum = 0;

		ck_assert_int_ge(n, 2);
		for (int i = 0; i < n; i++) {
			mob_groups g = { 1, 1, 1, 1, 1e-12, 1e-12, 1e-12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
			mob_cresult r;
			mob_td td;

			ck_assert_int_eq(parts[i].dir, d);
			ck_assert_int_eq(parts[i].steady(&g, &r), 0);
			ck_assert(tol_check(parts[i].name, creal(r.val),
					    parts[i].wall, r.err_re, 1e-6, 0));
			ck_assert_int_eq(parts[i].td(&g, 1e15, MOB_BEND_EXACT,
						     &td), 0);
			ck_assert(tol_check(parts[i].name, td.delta.val,
					    -parts[i].wall, td.delta.err, 1e-4,
					    0));
			sum += parts[i].wall;
		}
		ck_assert(sum == mob_wall_coefficient((mob_dir)d));
	}
	ck_assert(mob_wall_coefficient(MOB_PAR) == -9.0 / 16);
	ck_assert(mob_wall_coefficient(MOB_PERP) == -9.0 / 8);
}
END_TEST

static Suite *model_suite(void)
{
	Suite *s = suite_create("model");
	TCase *tc = tcase_create("model");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_params_checks);
	tcase_add_test(tc, test_part_table_limits);
	tcase_add_test(tc, test_params_notes);
	tcase_add_test(tc, test_groups_limits);
	tcase_add_test(tc, test_mobility_extremes_finite);
	tcase_add_test(tc, test_mobility_wall_exact);
	tcase_add_test(tc, test_mobility_frequency_limits);
	tcase_add_test(tc, test_time_extremes);
	tcase_add_test(tc, test_other_extremes_finite);
	tcase_add_test(tc, test_long_time_wall);
	tcase_add_test(tc, test_paper_minalpha);
	tcase_add_test(tc, test_td);
	tcase_add_test(tc, test_psd_equipartition);
	tcase_add_test(tc, test_psd_unsteady_vs_arb);
	tcase_add_test(tc, test_unsteady_msd_short_times);
	tcase_add_test(tc, test_unsteady_msd_ballistic);
	tcase_add_test(tc, test_minalpha_unsteady);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(model_suite());
}
