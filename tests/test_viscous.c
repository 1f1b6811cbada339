/* test_viscous.c - the shear parts with surface viscosity (viscous.h):
 * passivity (the sign of i omega etas), equipartition of the PSD, the
 * purely viscous membrane (ks = 0: a real constant), etas -> 0 (the
 * elastic membrane) and etas -> inf (the wall), the Arb twin
 * (ref_viscous.c, closed forms at complex arguments) and the exact time
 * domain against the FDT of the steady mobility (fdt.h). */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <acb.h>
#include "fdt.h"
#include "model.h"
#include "params.h"
#include "parts.h"
#include "reference.h"
#include "viscous.h"
#include "tol.h"
#include "physics_checks.h"
#include "check_run.h"

static const mob_dir dirs[2] = { MOB_PAR, MOB_PERP };
static const double shear_walls[2] = { -15.0 / 32, -3.0 / 16 };

/* The rbc set with surface viscosities (a red-cell membrane has etas ~
 * 1e-7 Pa s m; lipid bilayers ~1e-9). */
static mob_params viscous(double ks, double etas, double etaa)
{
	mob_params p = mob_params_default();

	p.ks = ks;
	p.ka = 100 * ks;
	p.etas = etas;
	p.etaa = etaa;
	return p;
}

/* NSETS Kelvin-Voigt sets, then NPOWER with a power-law shear modulus
 * ks (i omega/w0)^a (a cortex: a ~ 0.2; with viscosity; a stiffer one). */
#define NSETS 4
#define NPOWER 3
static mob_params power_law(double ks, double a, double w0, double etas)
{
	mob_params p = viscous(ks, etas, 0);

	p.ksexp = a;
	p.ksw0 = w0;
	return p;
}

static mob_params set_at(int k)
{
	switch (k) {
	case 0: return viscous(5e-6, 1e-9, 0);
	case 1: return viscous(5e-6, 1e-7, 1e-6);
	case 2: return viscous(0, 1e-8, 0);	/* purely viscous shear */
	case 3: return viscous(5e-6, 0, 1e-9);
	case 4: return power_law(5e-6, 0.2, 1e3, 0);
	case 5: return power_law(5e-6, 0.5, 1e2, 1e-9);
	default: return power_law(1e-4, 0.8, 1e5, 0);
	}
}

/* The shear part (row 0 of the part table) at omega. */
static int shear_at(const mob_params *p, mob_dir dir, double omega,
		    mob_cresult *r)
{
	mob_groups g;
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	mob_groups_at(p, omega, 0, &g);
	return parts[0].steady(&g, r);
}

/* The shear part's time domain at t. */
static int shear_td_at(const mob_params *p, mob_dir dir, double t,
		       mob_td *td)
{
	mob_groups g;
	int n;
	const mob_part *parts = mob_parts(dir, &n);

	mob_groups_at(p, 0, 0, &g);
	return parts[0].td(&g, t, MOB_BEND_EXACT, td);
}

/* got's shear part at f (Hz) within tol of want's, Re and Im. */
static int shears_agree(const char *what, const mob_params *got,
			const mob_params *want, mob_dir dir, double f,
			double tol)
{
	mob_cresult a, b;
	int ok;

	shear_at(got, dir, 2 * M_PI * f, &a);
	shear_at(want, dir, 2 * M_PI * f, &b);
	ok = tol_check(what, creal(a.val), creal(b.val), a.err_re, tol, 0);
	return ok & tol_check(what, cimag(a.val), cimag(b.val), a.err_im, tol,
			      1e-300);
}

/* Re Delta mu <= 0 and Im Delta mu >= 0 for every part, and Re mu > 0,
 * at every frequency (1e-6..1e14 Hz): the membrane only dissipates.
 * With the other sign (ks - i omega etas) the purely viscous set has a
 * pole on the integration path and the integrand's real part changes
 * sign: this fails. */
START_TEST(test_passivity)
{
	const physics_sweep sweep = { 1e-6, 1e14, 3.7 };
	int ok = 1;

	for (int k = 0; k < NSETS + NPOWER; k++) {
		mob_params p = set_at(k);
		char what[32];

		snprintf(what, sizeof what, "set %d", k);
		for (int d = 0; d < 2; d++)
			ok &= physics_passive(what, &p, dirs[d], sweep, NULL);
	}
	ck_assert_msg(ok, "passivity");
}
END_TEST

/* Equipartition as in test_tension.c (the quadrature of
 * physics_checks.h, tails below 1e-13 kT/K; tolerance 1e-8).  A viscous
 * membrane keeps Delta mu finite at high frequency, where
 * S ~ 2 kT mu0 Re m/omega^2 still falls fast enough. */
START_TEST(test_psd_equipartition)
{
	int ok = 1;

	for (int k = 0; k < NSETS + NPOWER; k++)
		for (int d = 0; d < 2; d++) {
			mob_params p = set_at(k);
			char what[64];

			snprintf(what, sizeof what, "equipartition set %d dir %d",
				 k, d);
			ok &= physics_equipartition(what, &p, dirs[d], 1e-8);
		}
	ck_assert(ok);
}
END_TEST

/* ks = 0: beta_t = -i beta_vs at every omega, so the shear part is one
 * real number at every frequency (the same group bit for bit: beta_t =
 * inf, -i/v), between the bulk (0) and the wall; with ka = 0 too the
 * longitudinal group is -i beta_va, and so are both directions. */
START_TEST(test_purely_viscous_constant)
{
	mob_params p = viscous(0, 1e-8, 1e-9);
	int ok = 1;

	for (int d = 0; d < 2; d++) {
		mob_cresult r0;

		ck_assert_int_eq(shear_at(&p, dirs[d], 1e-3, &r0), GSL_SUCCESS);
		ok &= cimag(r0.val) == 0;
		ok &= creal(r0.val) < 0 && creal(r0.val) > shear_walls[d];
		for (double omega = 1e-3; omega < 1e15; omega *= 11) {
			mob_cresult r;

			shear_at(&p, dirs[d], omega, &r);
			ok &= r.val == r0.val;
		}
	}
	ck_assert_msg(ok, "a purely viscous membrane's shear part is a real constant");
}
END_TEST

/* etas -> 0: the elastic shear of steady.c (tables, ~9e-15 of Arb) and
 * the quadrature here (~1e-15) agree to 2e-14 of each part; etas = 0 is
 * the elastic path itself, bit for bit. */
START_TEST(test_small_viscosity_is_elastic)
{
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double f = 1e-6; f < 1e12; f *= 7.3) {
			mob_params e = viscous(5e-6, 0, 0);
			mob_params v = viscous(5e-6, 1e-40, 1e-40);
			char what[64];

			snprintf(what, sizeof what, "etas->0 dir %d f %g", d, f);
			ok &= shears_agree(what, &v, &e, dirs[d], f, 2e-14);
		}
	ck_assert(ok);
}
END_TEST

/* etas, etaa -> inf: the wall for the shear part at every omega > 0, the
 * distance to it falling like 1/etas (beta_v -> 0: the integrand's change
 * is O(beta_v log beta_v)). */
START_TEST(test_large_viscosity_wall)
{
	int ok = 1;

	for (int d = 0; d < 2; d++) {
		double prev = INFINITY;

		for (double eta_s = 1e-6; eta_s <= 1e2; eta_s *= 100) {
			mob_params p = viscous(5e-6, eta_s, eta_s);
			mob_cresult r;
			double dist;

			shear_at(&p, dirs[d], 2 * M_PI * 1e3, &r);
			dist = cabs(r.val - shear_walls[d]);
			ok &= dist < prev / 20;
			prev = dist;
		}
		ok &= prev < 1e-7;
		{
			mob_params p = viscous(5e-6, INFINITY, INFINITY);
			mob_cresult r;

			shear_at(&p, dirs[d], 2 * M_PI * 1e3, &r);
			ok &= r.val == shear_walls[d];
		}
	}
	ck_assert_msg(ok, "etas -> inf is the wall");
}
END_TEST

/* A fast part r against its Arb value v: Re and Im within 1e-12 of it
 * (the accuracy contract of the steady mobility; tol.h reports), and
 * within r's own err. */
static int matches_arb(const char *what, mob_cresult r, const acb_t v)
{
	double re = arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR);
	double im = arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR);
	int ok = tol_check(what, creal(r.val), re, r.err_re, 1e-12, 1e-300);

	ok &= tol_check(what, cimag(r.val), im, r.err_im, 1e-12, 1e-300);
	ok &= tol_err_honest(what, creal(r.val), re, r.err_re);
	return ok & tol_err_honest(what, cimag(r.val), im, r.err_im);
}

/* The Arb twin: both parts within 1e-12 (the accuracy contract of the
 * steady mobility), and within the fast path's own err. */
START_TEST(test_arb_steady)
{
	int ok = 1;

	for (int k = 0; k < NSETS; k++) {
		mob_params p = set_at(k);

		for (int d = 0; d < 2; d++)
			for (double f = 1e-5; f < 1e13; f *= 13.1) {
				double omega = 2 * M_PI * f;
				mob_groups g;
				mob_cresult r;
				arb_t b, bt, vs, va;
				acb_t v;
				char what[64];

				mob_groups_at(&p, omega, 0, &g);
				shear_at(&p, dirs[d], omega, &r);
				arb_init(b); arb_init(bt); arb_init(vs);
				arb_init(va); acb_init(v);
				if (isinf(g.beta)) arb_pos_inf(b);
				else arb_set_d(b, g.beta);
				if (isinf(g.beta_t)) arb_pos_inf(bt);
				else arb_set_d(bt, g.beta_t);
				arb_set_d(vs, g.inv_beta_vs);
				arb_set_d(va, g.inv_beta_va);
				ck_assert_int_eq(mob_ref_viscous_steady_arb(
					v, dirs[d], b, bt, vs, va), GSL_SUCCESS);
				snprintf(what, sizeof what, "arb set %d dir %d f %g",
					 k, d, f);
				ok &= matches_arb(what, r, v);
				arb_clear(b); arb_clear(bt); arb_clear(vs);
				arb_clear(va); acb_clear(v);
			}
	}
	ck_assert(ok);
}
END_TEST

/* The closed forms (bench's second route) against the quadrature:
 * within the sum of both errs, and 1e-12. */
START_TEST(test_closed_route)
{
	int ok = 1;

	for (int k = 0; k < NSETS; k++) {
		mob_params p = set_at(k);

		for (double f = 1e-3; f < 1e10; f *= 17) {
			mob_groups g;
			mob_cresult q, c;
			double complex b, bt;
			char what[64];

			mob_groups_at(&p, 2 * M_PI * f, 0, &g);
			b = mob_viscous_group(g.beta, g.inv_beta_va);
			bt = mob_viscous_group(g.beta_t, g.inv_beta_vs);
			mob_viscous_par_shear_e(b, bt, &q);
			ck_assert_int_eq(mob_viscous_closed_par_shear_e(b, bt, &c),
					 GSL_SUCCESS);
			snprintf(what, sizeof what, "closed par set %d f %g", k, f);
			ok &= tol_check(what, cabs(c.val - q.val), 0, 0, 0,
					fmax(1e-12 * cabs(q.val),
					     c.err_re + q.err_re + c.err_im + q.err_im));
			mob_viscous_perp_shear_e(b, &q);
			mob_viscous_closed_perp_shear_e(b, &c);
			snprintf(what, sizeof what, "closed perp set %d f %g", k, f);
			ok &= tol_check(what, cabs(c.val - q.val), 0, 0, 0,
					fmax(1e-12 * cabs(q.val),
					     c.err_re + q.err_re + c.err_im + q.err_im));
		}
	}
	ck_assert(ok);
}
END_TEST

/* The exact Debye time domain against the FDT of the steady shear part
 * (an independent route through fdt.h): MSD ratio and rate of the shear
 * part, 1 + (R/z0) ... here per R/z0 without the ratio, at 1e-9 (the
 * FDT works to 1e-10 here) plus both errs.  The part jumps at t = 0
 * (Delta mu -> a constant at high frequency): no_jump = 0. */
typedef struct fdt_part {
	const mob_params *p;
	mob_dir dir;
} fdt_part;

static int fdt_shear(double omega, void *vc, double complex *m, double *err)
{
	const fdt_part *c = vc;
	mob_cresult r;
	int st = shear_at(c->p, c->dir, omega, &r);

	*m = r.val;
	*err = r.err_re;
	return st;
}

START_TEST(test_time_domain_fdt)
{
	int ok = 1;

	for (int k = 0; k < NSETS; k++) {
		mob_params p = set_at(k);

		for (int d = 0; d < 2; d++)
			for (double t = 1e-8; t < 10; t *= 31) {
				fdt_part c = { &p, dirs[d] };
				mob_result ratio, rate;
				mob_groups g;
				mob_td td;
				int n;
				const mob_part *parts = mob_parts(dirs[d], &n);
				char what[64];

				mob_groups_at(&p, 0, 0, &g);
				ck_assert_int_eq(parts[0].td(&g, t, MOB_BEND_EXACT, &td),
						 GSL_SUCCESS);
				mob_fdt_msd_rate_e(fdt_shear, &c, t, 1e-10, 0,
						   &ratio, &rate);
				/* ratio = -Delta (per R/z0): MSD/(2 D0 t) of the
				 * correction alone; rate = -(Delta + t Delta') */
				snprintf(what, sizeof what, "fdt set %d dir %d t %g",
					 k, d, t);
				ok &= tol_check(what, -ratio.val, td.delta.val,
						ratio.err + td.delta.err, 1e-9,
						ratio.err + td.delta.err);
				ok &= tol_check(what, -rate.val,
						td.delta.val + td.tdp.val,
						rate.err + td.tdp.err, 1e-9,
						rate.err + td.delta.err + td.tdp.err);
			}
	}
	ck_assert(ok);
}
END_TEST

/* The VACF is d/dt of the rate: Delta mu(t)/mu0 = -d(Delta + t Delta')/dt
 * (per R/z0), by a central difference in ln t with step 1e-3 (error
 * ~1e-7 relative: h^2/6 times the third log-derivative, O(1)), checked
 * at 1e-5. */
START_TEST(test_vacf_is_rate_derivative)
{
	const double h = 1e-3;
	int ok = 1;

	for (int k = 0; k < NSETS; k++) {
		mob_params p = set_at(k);

		for (int d = 0; d < 2; d++)
			for (double t = 1e-7; t < 1; t *= 29) {
				mob_groups g;
				mob_td a, b;
				mob_result v;
				int n;
				const mob_part *parts = mob_parts(dirs[d], &n);
				double diff;
				char what[64];

				mob_groups_at(&p, 0, 0, &g);
				parts[0].td(&g, t * exp(h), MOB_BEND_EXACT, &a);
				parts[0].td(&g, t * exp(-h), MOB_BEND_EXACT, &b);
				parts[0].vacf(&g, t, MOB_BEND_EXACT, &v);
				diff = -((a.delta.val + a.tdp.val) -
					 (b.delta.val + b.tdp.val)) / (2 * h * t);
				snprintf(what, sizeof what, "vacf set %d dir %d t %g",
					 k, d, t);
				ok &= tol_check(what, v.val, diff, v.err, 1e-5,
						1e-12 / t);
			}
	}
	ck_assert(ok);
}
END_TEST

/* The Arb twin of the time domain (ref_viscous.c: acb_calc_integrate of
 * the same Debye integrals): Delta, t Delta' and the VACF within 1e-12 of
 * each (the quadrature here errs by ~1e-15; the contract of timedomain.h
 * is 1e-10) or 1e-16 absolute per R/z0 (1e-16/t for the VACF, 1/s), and
 * within the fast err plus that floor. */
static void arb_time(arb_t a, double t, double T)
{
	if (T == 0)
		arb_pos_inf(a);
	else if (isinf(T))
		arb_zero(a);
	else
		arb_set_d(a, t / T);
}

static int arb_close(const char *what, double got, const arb_t want,
		     double err, double floor)
{
	double w = arf_get_d(arb_midref(want), ARF_RND_NEAR);

	return tol_check(what, got, w, err, 1e-12, floor) &&
	       fabs(got - w) <= err + floor;
}

START_TEST(test_arb_time_domain)
{
	int ok = 1;

	for (int k = 0; k < NSETS; k++) {
		mob_params p = set_at(k);
		mob_groups g;

		mob_groups_at(&p, 0, 0, &g);
		for (int d = 0; d < 2; d++)
			for (double t = 1e-9; t < 100; t *= 47) {
				int n;
				const mob_part *parts = mob_parts(dirs[d], &n);
				arb_t as, al, is, il, vs, va, delta, tdp, v;
				mob_td td;
				mob_result vacf;
				char what[64];

				arb_init(as); arb_init(al); arb_init(is);
				arb_init(il); arb_init(vs); arb_init(va);
				arb_init(delta); arb_init(tdp); arb_init(v);
				arb_time(as, t, g.T_s);
				arb_time(al, t, g.T_l);
				arb_time(is, 1, g.T_s);
				arb_time(il, 1, g.T_l);
				arb_set_d(vs, g.inv_beta_vs);
				arb_set_d(va, g.inv_beta_va);
				parts[0].td(&g, t, MOB_BEND_EXACT, &td);
				parts[0].vacf(&g, t, MOB_BEND_EXACT, &vacf);
				ck_assert_int_eq(mob_ref_viscous_td_arb(delta, tdp,
					dirs[d], as, al, vs, va), GSL_SUCCESS);
				ck_assert_int_eq(mob_ref_viscous_vacf_arb(v,
					dirs[d], as, al, is, il, vs, va),
					GSL_SUCCESS);
				snprintf(what, sizeof what, "arb td set %d dir %d t %g",
					 k, d, t);
				ok &= arb_close(what, td.delta.val, delta,
						td.delta.err, 1e-16);
				ok &= arb_close(what, td.tdp.val, tdp, td.tdp.err,
						1e-16);
				ok &= arb_close(what, vacf.val, v, vacf.err,
						1e-16 / t);
				arb_clear(as); arb_clear(al); arb_clear(is);
				arb_clear(il); arb_clear(vs); arb_clear(va);
				arb_clear(delta); arb_clear(tdp); arb_clear(v);
			}
	}
	ck_assert(ok);
}
END_TEST

/* The power law's Arb twin: the inverse groups formed here in balls
 * from the raw parameters, (ks (i omega/w0)^a + k2)/(12 z0 eta omega) +
 * i v, and the closed forms at them (ref_viscous.c); both parts within
 * 1e-12 and the fast err. */
static void inverse_ball(acb_t inv, const mob_params *p, double omega,
			 double k2, double v)
{
	acb_t z;
	arb_t a;

	acb_init(z);
	arb_init(a);
	arb_set_d(acb_imagref(z), omega / p->ksw0);	/* omega/w0 rounded */
	arb_set_d(a, p->ksexp);
	acb_pow_arb(z, z, a, 256);
	arb_set_d(a, p->ks);
	acb_mul_arb(z, z, a, 256);
	arb_set_d(a, k2);
	arb_add(acb_realref(z), acb_realref(z), a, 256);
	arb_set_d(a, 12 * p->z0 * p->eta * omega);
	acb_div_arb(inv, z, a, 256);
	arb_set_d(a, v);
	arb_add(acb_imagref(inv), acb_imagref(inv), a, 256);
	acb_clear(z);
	arb_clear(a);
}

/* 1e-12, plus the rounding of omega/w0 and 12 z0 eta omega in the
 * oracle's own inputs (a few eps, amplified by at most 2: the
 * integrands' log-derivatives, model.c). */
START_TEST(test_arb_power_law)
{
	int ok = 1;

	for (int k = NSETS; k < NSETS + NPOWER; k++) {
		mob_params p = set_at(k);

		for (int d = 0; d < 2; d++)
			for (double f = 1e-5; f < 1e13; f *= 13.1) {
				double omega = 2 * M_PI * f;
				acb_t ib, ibt, v;
				mob_cresult r;
				char what[64];

				acb_init(ib); acb_init(ibt); acb_init(v);
				inverse_ball(ib, &p, omega, p.ka,
					     mob_inv_beta_va(&p));
				inverse_ball(ibt, &p, omega, 0,
					     mob_inv_beta_vs(&p));
				shear_at(&p, dirs[d], omega, &r);
				ck_assert_int_eq(mob_ref_viscoelastic_steady_arb(
					v, dirs[d], ib, ibt), GSL_SUCCESS);
				snprintf(what, sizeof what, "arb power set %d dir %d f %g",
					 k, d, f);
				ok &= matches_arb(what, r, v);
				acb_clear(ib); acb_clear(ibt); acb_clear(v);
			}
	}
	ck_assert(ok);
}
END_TEST

/* a = 1 is a viscosity: ks (i omega/w0) = i omega ks/w0, the set with
 * ks = 0, etas' = etas + ks/w0 and ka, etaa unchanged.  The steady parts
 * agree to 1e-14 (two routes to the same complex group: the power law's
 * inverse and 1/(1/beta + i v), a few eps apart); the time domain, the
 * FDT of the power law against the exact Debye form, to 1e-8 (the FDT
 * works to 1e-9) plus both errs. */
START_TEST(test_power_law_one_is_viscous)
{
	mob_params pl = power_law(5e-6, 1, 1e3, 1e-9);
	mob_params vs = viscous(0, 1e-9 + 5e-6 / 1e3, 0);
	int ok = 1;

	vs.ka = pl.ka;
	for (int d = 0; d < 2; d++) {
		for (double f = 1e-4; f < 1e12; f *= 9.7) {
			char what[64];

			snprintf(what, sizeof what, "a=1 dir %d f %g", d, f);
			ok &= shears_agree(what, &pl, &vs, dirs[d], f, 1e-14);
		}
		for (double t = 1e-8; t < 10; t *= 23) {
			mob_td a, b;
			char what[64];

			ck_assert_int_eq(shear_td_at(&pl, dirs[d], t, &a),
					 GSL_SUCCESS);
			shear_td_at(&vs, dirs[d], t, &b);
			snprintf(what, sizeof what, "a=1 td dir %d t %g", d, t);
			ok &= tol_check(what, a.delta.val, b.delta.val,
					a.delta.err, 1e-8,
					a.delta.err + b.delta.err);
			ok &= tol_check(what, a.tdp.val, b.tdp.val, a.tdp.err,
					1e-8, a.tdp.err + b.tdp.err + 1e-12);
		}
	}
	ck_assert(ok);
}
END_TEST

/* a -> 0+: the elastic membrane.  At a = 1e-9 the modulus differs from
 * ks by a ln(omega/w0) < 1e-7 over the frequencies that matter, so the
 * FDT route's Delta is within 1e-7 (plus errs) of the elastic exact
 * one (timedomain.h). */
START_TEST(test_power_law_small_exponent)
{
	mob_params pl = power_law(5e-6, 1e-9, 1e3, 0);
	mob_params el = viscous(5e-6, 0, 0);
	int ok = 1;

	for (int d = 0; d < 2; d++)
		for (double t = 1e-8; t < 10; t *= 23) {
			mob_td a, b;
			char what[64];

			shear_td_at(&pl, dirs[d], t, &a);
			shear_td_at(&el, dirs[d], t, &b);
			snprintf(what, sizeof what, "a->0 td dir %d t %g", d, t);
			ok &= tol_check(what, a.delta.val, b.delta.val,
					a.delta.err, 1e-7,
					a.delta.err + b.delta.err);
		}
	ck_assert(ok);
}
END_TEST

static Suite *viscous_suite(void)
{
	Suite *s = suite_create("viscous");
	TCase *tc = tcase_create("viscous");

	tcase_set_timeout(tc, 600);
	tcase_add_test(tc, test_passivity);
	tcase_add_test(tc, test_psd_equipartition);
	tcase_add_test(tc, test_purely_viscous_constant);
	tcase_add_test(tc, test_small_viscosity_is_elastic);
	tcase_add_test(tc, test_large_viscosity_wall);
	tcase_add_test(tc, test_arb_steady);
	tcase_add_test(tc, test_closed_route);
	tcase_add_test(tc, test_time_domain_fdt);
	tcase_add_test(tc, test_vacf_is_rate_derivative);
	tcase_add_test(tc, test_arb_time_domain);
	tcase_add_test(tc, test_arb_power_law);
	tcase_add_test(tc, test_power_law_one_is_viscous);
	tcase_add_test(tc, test_power_law_small_exponent);
	suite_add_tcase(s, tc);
	return s;
}

int main(void)
{
	return mob_check_run(viscous_suite());
}
