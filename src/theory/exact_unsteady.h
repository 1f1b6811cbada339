/* exact_unsteady.h - the exact finite-size solver of exact.h with fluid
 * inertia (order=exact model=unsteady), built in stages (issue 11 §4).
 * Units R = eta = 1, time dependence e^{+i omega t}: the fluid obeys
 * alpha^2 u = -grad p + lap u, alpha = lambda sqrt(i), lambda = R (rho
 * omega/eta)^(1/2), Re alpha >= 0.  tools/exact_unsteady_derivation.py
 * is the sympy derivation of every formula below.
 *
 * The shell reaches it as `mobility|friction|psd DIR model=unsteady
 * order=exact` (model.c's exact_sets; the quantity rows' flag
 * MOB_QOPT_EXACT_UNSTEADY: psd takes the total alone at each frequency,
 * and a second solve with every kernel hard for psd_wall) and, through
 * stage 4's table, as msd, vacf, td and minalpha (model.c's
 * exact_membrane_msd, exact_inertia_vacf).
 *
 * Stage 1, the free sphere: the single layer on the unit sphere per
 * degree l, in exact.h's orthonormal vector spherical harmonics (radial
 * Y r^, gradient r grad Y/sqrt(l(l+1)), toroidal r^ x r grad
 * Y/sqrt(l(l+1))).  Outside, p = -alpha^2 phi with phi = r^{-l-1} Y and
 * the vortical fields curl curl (x k_l(alpha r) Y), curl (x k_l Y);
 * inside the same with r^l and i_l (modified spherical Bessel functions);
 * velocity continuous at r = 1, traction jump -f.  With
 *   at_l = i_{l+1}(alpha)/(alpha i_l(alpha))          (-> 1/(2l+3)),
 *   bt_l = k_{l-1}(alpha)/(alpha k_l(alpha))           (-> 1/(2l-1)),
 *   S_l  = (2l+1) + alpha^2 (at_l + bt_l),
 * both regular at alpha = 0 (continued fraction for at, backward; the
 * forward recurrence of k for bt), the blocks are
 *   rr = l(l+1) (at + bt)/((2l+1) S)
 *   rg = gr = -sqrt(l(l+1)) (l at - (l+1) bt)/((2l+1) S)
 *   gg = (l^2 (at + bt) + (2l+1) bt (1 + alpha^2 at))/((2l+1) S)
 *   tt = 1/S,
 * which at alpha = 0 are exact.h's steady blocks exactly.
 *
 * Force and torque: the single-layer density f is the jump of traction
 * between the exterior flow and the interior one, and inside a rigidly
 * moving sphere the fluid is not traction-free with inertia: translation
 * U has p = -alpha^2 U.x, traction alpha^2 (U.r^) r^ (its radial l = 1
 * coefficient times alpha^2), and rotation's interior flow is the l = 1
 * toroidal field i_1(alpha r)/i_1(alpha), traction alpha^2 at_1 times its
 * coefficient.  The force and torque the sphere exerts on the fluid
 * outside are f's moments less these (the inertia of the displaced
 * fluid); for the free sphere that gives Stokes' gamma/gamma0 = 1 + alpha
 * + alpha^2/9 exactly (bulk.h; tests/test_exact_unsteady.c).
 */
#ifndef MOB_EXACT_UNSTEADY_H
#define MOB_EXACT_UNSTEADY_H

#include <complex.h>
#include "exact.h"
#include "result.h"

/* The largest |alpha| the Bessel ratios take (the continued fraction's
 * length grows with it). */
#define MOB_EXACT_UNSTEADY_ALPHA_MAX 1e3

/* The free-space single layer of degree l: the radial/gradient block
 * (rr, rg = gr, gg) and the toroidal entry tt. */
typedef struct mob_exact_unsteady_block {
	double complex rr, rg, gg, tt;
} mob_exact_unsteady_block;

/* alpha = lambda sqrt(i) with lambda >= 0 (or any alpha with Re alpha >=
 * 0 and |alpha| <= MOB_EXACT_UNSTEADY_ALPHA_MAX): the blocks of degrees
 * 1..L into out[0..L-1] and, unless NULL, the interior rotation's
 * traction factor alpha^2 at_1 into *rot_in.  GSL_EDOM otherwise. */
int mob_exact_unsteady_blocks(double complex alpha, int L,
			      mob_exact_unsteady_block *out,
			      double complex *rot_in);

/* alpha = lambda sqrt(i) of lambda = R (rho omega/eta)^(1/2). */
double complex mob_exact_unsteady_alpha(double lambda);

/* mu/mu0 of the free sphere from the Galerkin system of degree 1 alone
 * (the translation mode; the same in both directions), with the particle's own inertia
 * i omega m_p/gamma0 = (2/9) (rhop/rho) alpha^2 added to the friction:
 * stage 1's check against bulk.h. */
int mob_exact_unsteady_free_mobility(double complex alpha, double rhop_over_rho,
				     double complex *mu);


/* Stage 2, the membrane's reflection per plane wave (q along l, t
 * transverse, z up; membrane at z = 0, fluid on both sides).  In each
 * wave the longitudinal/normal field has two kinds of upward waves, the
 * potential e^{-qz} and the vortical e^{-rz}, r = sqrt(q^2 + alpha^2)
 * (Re r > 0); to keep alpha -> 0 regular (where the two merge into
 * steady's z e^{-qz}) the basis is
 *   E(z) = e^{-qz},  W(z) = (e^{-rz} - e^{-qz})/(r - q)  (-> -z e^{-qz}),
 * and below the source the same with z -> -z.  The reflected normal
 * velocity of a unit force at height h' is
 *   u_z^R(z) = sum_{f,g in E,W} c[f][g] f(z) g(h')    (c = zz for F_z,
 *                                                        zl for F_l),
 * u_l^R = (i/q) d/dz u_z^R (incompressibility) and the transverse one
 * u_t^R = tt e^{-r(z + h')}.  The free Stokeslet's downward waves in this
 * basis are c1 e^{q zeta} + c2 W(-zeta), zeta = z - h', with c1 = q F_z/
 * (2 r (q + r)), c2 = -q (i r F_l + q F_z)/(2 r (q + r)); at the
 * membrane velocity is continuous and the traction jumps by the
 * membrane's force, the conditions of tools/exact_derivation.py (which
 * hold unchanged with inertia: they are jumps of u_z'' and u_z''', that
 * is of the tangential traction and the pressure):
 *   [u_z''] = -4 i a q^2 u_z'(0),  [u_z'''] = 4 i b q^6 u_z(0),
 *   [u_t'] = -i s q^2 u_t(0),
 * a = 2h/beta, b = 8h^3/beta_b^3, s = 4h/beta_t (h = z0/R: the first-order
 * kernels are K_A = i a q/(1 + i a q) and so on).  Per q a 4 x 4 complex
 * solve (the 2 x 2 reflection of the two kinds and the transmitted
 * waves), transverse in closed form: tt = w/(2r (2r - w)), w = i s q^2.
 * At alpha = 0 these are exact.h's kernels; at the source point their
 * q-integral is unsteady.h's first order (tests). */
typedef struct mob_exact_unsteady_wave {
	double q;
	double complex r;
	double complex zz[2][2], zl[2][2], tt;
} mob_exact_unsteady_wave;

/* The reflection of the membrane of k (its three moduli; a dropped
 * kernel's modulus is 0, a hard one infinite) at height h at q > 0.
 * GSL_EDOM for q <= 0 or NaN, and for a membrane that is not elastic
 * (complex beta or beta_t, tension: inv_beta_n != 0; not derived with
 * inertia, as at first order), GSL_ESING if the 4 x 4 system is. */
int mob_exact_unsteady_reflect(double q, double complex alpha, double h,
			       const mob_exact_kernels *k,
			       mob_exact_unsteady_wave *w);

/* The basis functions E(z) and W(z) and their z-derivatives. */
void mob_exact_unsteady_basis(const mob_exact_unsteady_wave *w, double z,
			      double complex f[2], double complex df[2]);

/* The reflected Green's function's ll, tt, zz entries for field height z
 * and source height zp (the point force's own reflection at z = zp = h
 * is first order). */
void mob_exact_unsteady_green(const mob_exact_unsteady_wave *w, double z,
			      double zp, double complex G[3]);

/* Stage 3, the solver: the Galerkin system of exact.h with the blocks of
 * stage 1 and the reflection of stage 2 summed over exact.c's q rule
 * (trapezoid in ln q; node 0 carries the waves below it), the
 * projections of E and W computed per frequency (r depends on omega) on
 * polar rules that do not (mob_exact_unsteady_geom: the basis at each
 * Gauss-Legendre size's points; conj W's projection is W's conjugate up
 * to its phase's sign); perp mu = 1/Z11, par the torque-free 2 x 2.  Delta mu/mu0 =
 * mu/mu0 - mu_bulk/mu0 (the whole correction; mu_bulk of bulk.h, here
 * the same Galerkin's free sphere, which is Stokes' exactly), lambda =
 * R (rho omega/eta)^(1/2) (sigma = h lambda), the particle's density
 * relative to the fluid's; err the difference between the truncations
 * L - 4 and L (L = mob_exact_degree(h)) plus exact.c's quadrature floor.
 * GSL_EDOM outside h in [MOB_EXACT_H_MIN, MOB_EXACT_H_MAX], for sigma >
 * MOB_EXACT_UNSTEADY_SIGMA_MAX or negative arguments.
 *
 * q rule: exact.c's, but with inertia the reflection has poles near the
 * real q axis that the steady kernels lack (the membrane's flexural and
 * shear waves, weakly damped as sigma grows), so the trapezoid's step is
 * halved (nested nodes) until two levels agree to 1e-11, at most four
 * times; their last difference enters err.  exact.c's step alone was
 * 1e-4 off for a membrane at sigma = 3 (test_membrane_far_field caught it).
 *
 * Reach and accuracy (tests/test_exact_unsteady.c, /tmp drivers): sigma
 * = 0 is steady order=exact to 1e-13; the hard wall at h = 100 is
 * wall_unsteady.h's first order within 0.1-0.6 eps^3 for sigma <= 10,
 * the membrane unsteady.h's within 0.2 eps^3; Re mu > 0; at the wall the
 * bulk's sqrt(omega) term cancels (Im mu = 0.8 sigma^2 at h = 1.54).
 * err < 1e-8 (observed 1e-12..1e-10, honest against degree L + 8) for
 * sigma <= 10 at h = 1.1..100 for the wall and for groups beta, beta_t,
 * beta_b ~ 1; where the groups are small (0.05, 0.3, 0.4: a stiff
 * membrane at high frequency) the halving stops before converging at
 * sigma >= 3: err 2e-9 at sigma = 3, 1e-6..6e-6 at sigma = 10, reported
 * as such.  For physical sets sigma = 10 comes with large groups (rbc:
 * beta ~ 2e4), where the membrane is nearly invisible.
 *
 * Degree cut: a node's outer product is summed only over the degrees
 * where an entry's bound exceeds 1e-20 (at small q the projection of
 * degree l falls like q^(l-1)/(2l+1)!!; on average 57 % of the basis
 * at the rbc set), which is the whole sum bit for bit at every tested
 * point (test_truncation).
 *
 * Cost per frequency and direction (CPU of a /tmp driver, machine
 * shared; per call, a geometry of its own included; on a shared
 * geometry; before these changes in brackets): wall at h = 1.54, sigma
 * = 1: 10 and 6 ms par, 6 and 3.5 ms perp (61, 39); membrane with
 * groups ~1 at h = 1.54: 5-14 ms at sigma <= 1 (39-119), 25-60 ms at
 * sigma 3-10 (the halvings, levels 2-4 not kept; 230-450); h = 1.1:
 * 26-85 ms at sigma = 1 (250-290), 130-260 ms at sigma = 10
 * (1150-2000); h = 100: 4-22 ms (28-160).  Where the time went before
 * (perf at the rbc set): the projections' complex sums 38 %, exact.c's
 * basis at every point of every node 23 %, a Gauss-Legendre table per
 * node 11 %, the outer products 12 %.  Now: the W sums and outer
 * products (three rank-one terms in place of six: wave_matrix's K is
 * A C plus the transverse rank one) about half, E, W and the Bessel
 * functions at the points a fifth, the 4 x 4 reflections ~5 %.  A
 * shared geometry (mob_exact_unsteady_geom_new: a table, a command's
 * rows through mob_exact_cache) also keeps the nodes of levels 0 and 1.
 * A request for several selections (mobility's total and parts) shares
 * every projection (mob_exact_unsteady_delta_sets_e): bench's
 * mobility_exact_unsteady_perp 6.8 ms a frequency (161 ms in the same
 * run of the old code); `mobility perp f=1e3..1e8 n=20 model=unsteady
 * order=exact` 0.15 s of CPU (2.5 s).  The values agree with the old
 * code's within 7.8e-16 (160 solves: h = 1.1..20, sigma = 0..10, wall,
 * soft, stiff and groups ~1, both directions), 1 % of err at most.
 * Steady order=exact is 0.1-0.5 ms (its projections do not depend on
 * omega and are kept across frequencies). */
#define MOB_EXACT_UNSTEADY_SIGMA_MAX 10

int mob_exact_unsteady_delta_e(mob_dir dir, double h, double lambda,
			       double rhop_over_rho, const mob_exact_kernels *k,
			       mob_cresult *r);

/* What every frequency's solve at one (direction, h, L) shares: the
 * basis at the points of each Gauss-Legendre size the q nodes use, and
 * at the nodes of the first two levels (which every solve sums) E's
 * projections, e^{-qz} and the azimuthal integrals (W's projections
 * depend on omega).  Built at once, then only read (the parallel table
 * fill shares one); L is
 * mob_exact_degree(h) for the fast route, 8 more for the reference.
 * GSL_EDOM for h outside the solver's reach or L < 5, GSL_ENOMEM. */
typedef struct mob_exact_unsteady_geom mob_exact_unsteady_geom;

int mob_exact_unsteady_geom_new(mob_dir dir, double h, int L,
				mob_exact_unsteady_geom **out);
void mob_exact_unsteady_geom_free(mob_exact_unsteady_geom *g); /* NULL: nothing */
/* Its memory: ~3 MB at the rbc set's h = 1.53, 20 MB at h = 1.1, 56
 * MB (par) at h = 1.05, ~1 MB from h = 5 on. */
size_t mob_exact_unsteady_geom_bytes(const mob_exact_unsteady_geom *g);

/* The fast route's geometry of (dir, h) kept in the cache c (exact.h's
 * mob_exact_cache; c may be NULL; it stops adding them once they take
 * 64 MB), or,
 * when it has no room, built into *own (else NULL), which the caller
 * frees. */
int mob_exact_cache_unsteady_geom(mob_exact_cache *c, mob_dir dir, double h,
				  mob_exact_unsteady_geom **own,
				  const mob_exact_unsteady_geom **g);

/* mob_exact_unsteady_delta_sets_e (below) on g's direction, h and L. */
int mob_exact_unsteady_delta_geom_e(const mob_exact_unsteady_geom *g,
				    double lambda, double rhop_over_rho, int n,
				    const mob_exact_kernels *sel,
				    mob_cresult *out);

/* Several selections of k's kernels at once (mob_exact_delta_sets_e's
 * contract: mobility's total and part columns): they share every
 * projection and each keeps its own halving level, so each out[i] is
 * what mob_exact_unsteady_delta_e gives for sel[i]. */
int mob_exact_unsteady_delta_sets_e(mob_dir dir, double h, double lambda,
				    double rhop_over_rho, int n,
				    const mob_exact_kernels *sel,
				    mob_cresult *out);

/* The same at degree L + 8 (a different basis size and so a different
 * truncation pair): the fast path must meet it within its err. */
int mob_exact_unsteady_delta_reference_e(mob_dir dir, double h, double lambda,
					 double rhop_over_rho,
					 const mob_exact_kernels *k,
					 mob_cresult *r);

/* The same sum with every node's whole outer product (no degree left
 * out: NODE_TOL of exact_unsteady.c at 0), slower: the oracle of
 * tests/test_exact_unsteady.c for the truncation. */
int mob_exact_unsteady_delta_whole_e(mob_dir dir, double h, double lambda,
				     double rhop_over_rho,
				     const mob_exact_kernels *k, mob_cresult *r);

/* Stage 4, the time domain (msd, alpha, vacf, td, minalpha with
 * model=unsteady order=exact): the FDT (fdt.h) of Re Delta mu_u(omega)/mu0
 * over all omega, written as the steady solver's Re Delta mu_s (its table,
 * exact.h) plus the inertial difference d = Re (Delta mu_u - Delta mu_s),
 * tabulated like it (Chebyshev pieces of one decade, 12 nodes each, in
 * parallel) from sigma = 10 down to 5 decades below the slowest membrane
 * rate and at least 10 decades (d -> 0 there as a power of omega, 2/3
 * perp, ~1/2 par; below, that power law, its err from the drift of the
 * power seen at the end, exact.h's mob_exact_table_below_rel, at most its
 * whole size).  The bulk (Stokes' sphere with mass) is
 * not in it: its time domain is in closed form (bulk.h).  Above sigma =
 * 10 the solver stops: there the value falls like omega^-2 and err is
 * tail omega_hi/omega, tail the largest |Re Delta mu_u| over the last
 * quarter decade (sigma 7.5 to 10), which is the whole of what is
 * assumed (rbc perp: tail 7e-8, Re Delta mu_u 8e-10 at sigma = 10: the
 * vortical waves' e^{-2 sigma}; the membrane fades as 1/beta).  Cost: the
 * table's ~140 solves on one shared geometry: `time mobsh -q -c 'msd
 * perp t=1e-6..1 n=10 model=unsteady order=exact'` 1.5 s of CPU, par
 * 2.0 s (7.0 and 10.5 s for the old code in the same session), of which
 * the FDT's integrals of the table are now a third. */
typedef struct mob_exact_inertia_table {
	mob_exact_table steady;	/* coef NULL for a set without time scales: */
	double steady_re, steady_err;	/* then its constant Delta mu_s */
	mob_exact_table d;	/* the inertial difference, to u_hi = omega_hi */
	double omega_hi;	/* sigma = MOB_EXACT_UNSTEADY_SIGMA_MAX */
	double re_hi;		/* Re Delta mu_u at omega_hi */
	double tail;		/* max |Re Delta mu_u|, last quarter decade */
} mob_exact_inertia_table;

/* GSL_EDOM without fluid density or for what the unsteady reflection
 * refuses (tension, complex moduli), GSL_EUNIMPL for a power-law
 * modulus; the solvers' statuses. */
int mob_exact_inertia_table_build(const mob_params *p, mob_dir dir,
				  mob_exact_inertia_table *t);
/* The same for one part of parts.h alone (its kernels kept, the others
 * dropped, in the steady table and in both solvers of d: the vacf's part
 * columns with inertia, as exact.h's mob_exact_table_build_part); NULL:
 * the whole membrane.  GSL_EDOM also for a part the solver does not
 * know (before any solve).  It costs what the whole membrane's does. */
int mob_exact_inertia_table_build_part(const mob_params *p, mob_dir dir,
				       const char *part,
				       mob_exact_inertia_table *t);
/* verify's reference: the same table from both solvers' reference routes
 * (degree L + 8) at 16 nodes a decade (its steady part, used only for
 * the tail's bound, is the fast table). */
int mob_exact_inertia_table_build_reference(const mob_params *p, mob_dir dir,
					    mob_exact_inertia_table *t);
void mob_exact_inertia_table_free(mob_exact_inertia_table *t);

/* Re Delta mu_u/mu0 at omega and its slope d/d ln omega, each with a
 * bound *err on its error. */
double mob_exact_inertia_re(const mob_exact_inertia_table *t, double omega,
			    double *err);
double mob_exact_inertia_slope(const mob_exact_inertia_table *t,
			       double omega, double *err);
/* The inertial difference d alone (omega <= omega_hi), with its err. */
double mob_exact_inertia_difference(const mob_exact_inertia_table *t,
				    double omega, double *err);

/* The membrane's MSD/(2 D0 t) and (dMSD/dt)/(2 D0) at time t (fdt.h's
 * mob_fdt_msd_rate_e, plain route), and phi(t)/D0 through the rate
 * integral of the slope (exact.h's mob_exact_table_vacf_e). */
int mob_exact_inertia_msd_rate_e(const mob_exact_inertia_table *t,
				 double time, double tol, mob_result *ratio,
				 mob_result *rate);
int mob_exact_inertia_vacf_e(const mob_exact_inertia_table *t, double time,
			     double tol, mob_result *phi);

/* The table of (p, dir) kept in the cache c (keyed on the whole set; c
 * may be NULL), or, when it has no room, built into *own: then *t == own
 * and the caller frees it (exact.h's mob_exact_cache_table). */
int mob_exact_cache_inertia_table(mob_exact_cache *c, const mob_params *p,
				  mob_dir dir, mob_exact_inertia_table *own,
				  const mob_exact_inertia_table **t);
/* The same for one part alone (mob_exact_inertia_table_build_part; part
 * one of parts.h's names, compared by content; NULL: the whole). */
int mob_exact_cache_inertia_part_table(mob_exact_cache *c,
				       const mob_params *p, mob_dir dir,
				       const char *part,
				       mob_exact_inertia_table *own,
				       const mob_exact_inertia_table **t);
/* The same for the reference table. */
int mob_exact_cache_inertia_reference_table(
	mob_exact_cache *c, const mob_params *p, mob_dir dir,
	mob_exact_inertia_table *own, const mob_exact_inertia_table **t);

#endif
