/* exact.h - the exact steady self-mobility of a rigid sphere (radius R,
 * centre at height z0 = h R) above the planar membrane of the paper
 * (Skalak shear and area, Helfrich bending, fluid on both sides), driven
 * at angular frequency omega: order=exact.  The membrane kernels depend on
 * omega, and carry what first order's membrane does: tension (tension.h)
 * in K_B, surface viscosity and a power-law shear modulus (viscous.h) as
 * complex beta, beta_t in K_A, K_T (mob_exact_kernels); the fluid is
 * steady (with fluid inertia, model=unsteady, an elastic membrane: see
 * exact_unsteady.h).
 *
 * Route: a Galerkin boundary-integral method on the sphere alone.
 * Chosen over Lamb's multipoles with plane-wave transformations because
 * every ingredient is either a closed form checked in sympy or a plain
 * quadrature, and the membrane enters only through the three scalar
 * kernels of first order (tools/exact_derivation.py).  Units R = eta = 1.
 *
 * - Unknown: the traction f the sphere exerts on the fluid, expanded in
 *   orthonormal vector spherical harmonics of one azimuthal order m (m = 0
 *   perp: radial Y r^ and gradient r grad Y; m = 1 par: also toroidal
 *   r^ x r grad Y), degrees l = 1..L (l = 0 radial exerts no force and
 *   drives no flow).  Galerkin with the same functions:
 *     (D + E) c = <e_i, U + Omega x r>,
 *   D the free-space single layer, diagonal per l: the toroidal block
 *   1/(2l+1) and the radial/gradient block
 *     [2 l(l+1), 3 sqrt(l(l+1)); 3 sqrt(l(l+1)), 2 l(l+1) + 3]
 *       / ((2l-1)(2l+1)(2l+3))
 *   (interior and exterior Lamb solutions matched at r = 1, sympy; l = 1
 *   gives Stokes' law for the uniform traction).
 * - E: the membrane-reflected Green's function in the plane-wave
 *   representation, q along x (l), y transverse (t).  It is a sum of
 *   three rank-one terms, one per kernel (fluid on both sides decouples
 *   the membrane's tangential and normal responses):
 *     G_R(q; z, z') = e^{-q(z+z')} sum_k c_k K_k(q h) o_k(z) (x) p_k(z'),
 *     area    K_A = 2x/(2x + i beta),        c = -1/(4q),
 *             p = (l: 1 - q z, z: i q z),  o = conj(p)
 *     bending K_B = x^3/(x^3 + i beta_b^3/8), c = -1/(4q),
 *             p = (l: i q z, z: 1 + q z),  o = conj(p)
 *     shear   K_T = 2x/(2x + i beta_t),      c = -1/(2q),  p = o = t,
 *   x = q h, so that E_ij = (1/2 pi) int q dq sum_k c_k K_k
 *   conj(A_ki(q)) A_kj(q) with the plane-wave projections
 *     A_kj(q) = int_S e^{-i q x - q z} p_k(z) . e_j dS
 *   (azimuthal average exact for one m).  The projections do not depend
 *   on omega: mob_exact_geom holds them once per (h, m, L), and each
 *   frequency costs one q-sum with the kernels and one small complex
 *   solve.  Each A_kj is real or i times real (exact.c, imag_part), so
 *   the q-sum is one of real symmetric matrices.  A_kj: the azimuthal integral in Bessel J_{m-1}, J_m, J_{m+1}
 *   of q sin(theta), the polar one by Gauss-Legendre in cos(theta) with
 *   at least L + 1.2 q + 24 nodes (the integrand is entire in
 *   cos(theta); quad.h's rules, good to rounding: GSL's computed tables
 *   erred by 1e-11 and put that floor under every projection).
 *   At a hard wall (K = 1) c_k p_k sums to Blake's image; first order
 *   (uniform traction) gives -9/16 and -9/8 per R/z0.
 * - q-quadrature: the trapezoidal rule in ln q, step 2 pi d/34 with d
 *   the analytic half-width of the strip (pi/6 for the bending pole,
 *   less near contact, where the projections grow off the real axis:
 *   0.8 acos(1/h)), from q_0 = 1e-6/(h + 1) to q_max = 30/(h - 1)
 *   (the projections decay as e^{-q(h-1)}); each node's outer product
 *   stops at the basis function beyond which every entry it adds is
 *   below 1e-18 (the projection of degree l grows like q^(l-1) at small
 *   q: most nodes cost a small triangle), and a node below that
 *   everywhere is skipped.  Below q_0 the geometry is
 *   frozen at its q_0 value and the kernels summed alone (a scalar sum,
 *   per omega): error O(q_0^2), so a kernel feature at any small x (beta
 *   down to 0) costs nothing.
 * - Par: the torque-free sphere.  The m = 1 solves for translation
 *   (U = x^ + i y^) and rotation (Omega = x^ + i y^) give the complex
 *   2x2 resistance Z (force and torque per mode, as wall_exact.h does for
 *   the wall), mu = 1/(Z11 - Z12 Z21/Z22).  Perp: mu = 1/Z11.  Z is
 *   Stokes' plus the membrane's part, computed apart (exact.c,
 *   delta_mobility_of), so Delta mu keeps its relative accuracy when it
 *   is tiny.
 * - Solve: L D L^T without pivoting of the Galerkin matrix with its
 *   toroidal columns negated, which makes it complex symmetric (exact.c,
 *   ldl_symmetric: why it is stable); the reference route keeps the
 *   pivoted LU.
 * - Truncation: err is the difference between L - 4 and L plus a floor
 *   for the quadratures (exact.c); L is chosen from h (mob_exact_degree)
 *   so that err is below 1e-8 for the steady wall (measured,
 *   tests/test_exact.c), the slowest case (an elastic membrane at
 *   omega > 0 is softer); the value returned is that of L.
 *
 * Accuracy and reach (tests/test_exact.c): Brenner and O'Neill within
 * 1e-8 relative from h = MOB_EXACT_H_MIN = 1.05 (L = 49) to 20; observed
 * perp 4e-15 at 1.53, 1e-13 at 1.2, 1.5e-11 at 1.05 (the truncation's
 * err states 2e-10 to 3e-9 there), par 5e-13 at 1.53 and 1.8e-12 at 1.05
 * (the geometry frozen below q_0: 4e-13 at h = 2 to 20, the finer q rule
 * says); below 1.05, GSL_EDOM (the degree
 * needed grows like 1/sqrt(h - 1)).  Invisible membrane: Delta mu = 0
 * exactly.  Far field: the eps^3 and eps^4 coefficients of the wall
 * (1/8, 1/2; -45/256, -135/256), and first order and order 3 of an
 * elastic membrane within eps^3 and eps^4.  Membrane matrix: its single
 * reflection of the uniform traction equals order 5 of order.h to 1e-11.
 * Tension, surface viscosity, the power law (tests/test_exact_membrane.c):
 * at h = 100 within eps^3 of first order, and passive (0 < Re mu <= 1,
 * Re mu above the wall's, Im Delta mu >= 0) from 1e-6 to 1e9 Hz; without
 * them the elastic values bit for bit; infinite tension or viscosity the
 * hard parts bit for bit.
 * A reference route (mob_exact_ctx_init_reference) for verify and bench.
 *
 * Cost (CPU time on one thread, the machine shared, load 2 to 4 on 2
 * cores; a /tmp driver timing mob_exact_delta_sets_e with the total
 * alone, as psd and the tables need it, and with the total, shear and
 * bending selections, as mobility's columns do).  Near contact, h = 1.05
 * (L = 49, 458 q nodes): the total alone 0.33 ms (perp) and 0.93 ms
 * (par) a frequency, the three columns 0.8 and 1.7 ms (`OMP_NUM_THREADS=1
 * time mobsh -q -c 'set z0=1.05R; mobility par f=1..1e8 n=400
 * order=exact'` less the same at n=2: 1.66 ms a frequency); the
 * projections 0.12 s and 0.18 s once per (h, dir).  Before the route's
 * changes (the per-node triangle, four nodes a pass through the
 * triangle, the symmetric factorisation, with AVX2 variants of the two
 * loops where the toolchain picks them at load time) the total alone
 * took 2.4 and 5.2 ms, the three columns 3.4 and 7.9 ms.  At the rbc set's
 * h = 1.53 (L = 18, 196 nodes): 0.05 and 0.10 ms alone, 0.08 and
 * 0.20 ms for the three, projections 10 and 15 ms; at h = 5 (L = 9)
 * 0.03 and 0.06 ms.  Per frequency near contact the q-sums are ~60 % and
 * the factorisation ~25 %.  bench's lines mobility_exact_perp,
 * mobility_exact_par (the rbc set) and mobility_exact_contact_perp,
 * mobility_exact_contact_par (z0 = 1.05 R) time it through mobility's
 * row, three columns, on the wall clock, against the reference route.
 * A table, a figure's series and bench keep the projections across
 * their points (mob_exact_cache).  A table of Re Delta mu (exact_table.c,
 * ~390 solver values) costs 50 ms (perp) and 135 ms (par) at h = 1.53
 * (measured before the changes above: less now), 16 and 39 ms at h = 5;
 * a scan's row builds its own once (`scan minalpha perp z0=1.5R..20R
 * n=8 order=exact`: 0.28 s).
 */
#ifndef MOB_EXACT_H
#define MOB_EXACT_H

#include "parts.h"
#include "result.h"

/* The smallest h = z0/R the solver reaches at 1e-8, and the largest
 * (beyond, the far field is first order plus O(eps^3) below rounding). */
#define MOB_EXACT_H_MIN 1.05
#define MOB_EXACT_H_MAX 1e6

/* The precomputed geometry of one (h, direction, L). */
typedef struct mob_exact_geom mob_exact_geom;

/* GSL_EDOM for h outside [MOB_EXACT_H_MIN, MOB_EXACT_H_MAX] or L < 1,
 * GSL_ENOMEM. */
int mob_exact_geom_new(double h, mob_dir dir, int L, mob_exact_geom **out);
void mob_exact_geom_free(mob_exact_geom *g);
int mob_exact_geom_nodes(const mob_exact_geom *g); /* q nodes */

/* The three kernels' scales: K_A = 2x/(2x + i beta), K_T with beta_t,
 * K_B = x^3/(x^3 + i beta_b^3/8).  0 is a hard part, inf an absent one.
 * beta and beta_t are complex with surface viscosity or a power-law
 * modulus (viscous.h: lower half plane, so each kernel dissipates,
 * Re(1/K - 1) >= 0, and its pole x = -i beta/2 lies at arg x in
 * [-pi, -pi/2], off the ln q rule's strip).  Tension (tension.h) enters
 * K_B alone: with X = 8 x^3/beta_b^3 + 2 x/beta_n (the normal stiffness
 * kb q^4 + tension q^2 over the drag 4 eta omega q), K_B = X/(X + i);
 * inv_beta_n = 1/beta_n = tension/(8 z0 eta omega), 0 without tension
 * (then K_B is the formula above, bit for bit), inf a hard one. */
typedef struct mob_exact_kernels {
	double complex beta, beta_t;
	double beta_b;
	/* 1 to keep, 0 to drop each kernel (a part's own exact solution) */
	int area, shear, bend;
	double inv_beta_n;
} mob_exact_kernels;

/* The kernels of a set's groups, all parts kept: the complex groups of
 * parts.h (mob_groups_beta, mob_groups_beta_t) and the tension group. */
void mob_exact_kernels_of(const mob_groups *g, mob_exact_kernels *k);

/* Every kernel hard: the no-slip wall. */
void mob_exact_kernels_hard_wall(mob_exact_kernels *k);

/* The same for set p at omega, steady groups (mob_groups_at). */
void mob_exact_kernels_at(const mob_params *p, double omega,
			  mob_exact_kernels *k);

/* Their limit omega -> inf for g's set (g at any omega > 0): an infinite
 * modulus (beta = 0, beta_b = 0, an infinite tension) stays hard, surface
 * viscosity leaves its plateau beta = -i beta_v (viscous.h), the rest is
 * absent.  A power-law modulus with 0 < a < 1 the same (its part of
 * 1/beta, k_s (i omega/w0)^a/omega, vanishes like omega^(a-1));
 * GSL_EUNIMPL for a >= 1 (a viscosity ks/w0 that would join the
 * plateau: not needed, the table refuses a >= 1). */
int mob_exact_kernels_high_frequency(const mob_groups *g,
				     mob_exact_kernels *k);

/* The kernels of one part of parts.h ("shear": area and shear,
 * "bending"), the others dropped; GSL_EDOM for a part it does not know. */
int mob_exact_kernels_of_part(const mob_groups *g, const char *part,
			      mob_exact_kernels *k);
/* Keeps in k (any set of kernels of p: at some omega, its high-frequency
 * limit) only the kernels of part (NULL: all of them); GSL_EDOM for a
 * part it does not know.  A part's own exact solution at every order=exact
 * table (exact_table.c, exact_inertia.c). */
int mob_exact_kernels_select_part(const mob_params *p, const char *part,
				  mob_exact_kernels *k);

/* mu/mu0 at truncation L of g (no error estimate: one truncation). */
int mob_exact_solve(const mob_exact_geom *g, const mob_exact_kernels *k,
		    double complex *mu);

/* The single reflection of the uniform traction (Stokes' sphere): Delta
 * mu/mu0 = (3/2) <u_T, E u_T>/<u_T, u_T>, with the Galerkin's own E.  By
 * the mean-value theorem for Stokes flows it is Faxen's operator at both
 * ends of the reflected Green's function exactly, that is order 5 of
 * order.h (eps, eps^3, eps^5 terms): a second route to the solver's
 * membrane matrix through one-dimensional integrals. */
int mob_exact_first_reflection(const mob_exact_geom *g,
				const mob_exact_kernels *k, double complex *d);

/* The basis of exact.c, for exact_unsteady.c: the Legendre P_l, P_l' at
 * c (l = 0..L), and the r^, theta^, phi^ amplitudes (a, b, f) of basis
 * function (l, type) of order m at c = cos(theta), s = sin(theta),
 * without e^{i m phi} (type 0 radial, 1 gradient, 2 toroidal). */
void mob_exact_legendre(int L, double c, double *P, double *dP);
void mob_exact_basis_at(int m, int l, int type, double c, double s,
			const double *P, const double *dP, double complex *a,
			double complex *b, double complex *f);

/* The degree L that mob_exact_mobility_e uses at h. */
int mob_exact_degree(double h);

/* The geometry of degree L at one h, solved at L - 4 and L (the first
 * basis functions of the same projections): the context a frequency
 * sweep reuses. */
typedef struct mob_exact_ctx {
	mob_exact_geom *g;
	int L_lo;
	double h;
	mob_dir dir;
} mob_exact_ctx;

int mob_exact_ctx_init(mob_exact_ctx *c, mob_dir dir, double h);
/* The reference route of verify and bench: degree L + 8 and other
 * quadratures (ln q step 2/3 of the fast one, q from 1e-7/(h + 1) to
 * 42/(h - 1), 1.8 q + L + 40 Gauss nodes): a different basis size and a
 * different q rule, which the fast path must meet within its err. */
int mob_exact_ctx_init_reference(mob_exact_ctx *c, mob_dir dir, double h);
void mob_exact_ctx_free(mob_exact_ctx *c);

/* Contexts kept across the points of a command: the caller (a table,
 * a figure's series, bench) owns one cache and frees it at the end; the
 * projections depend on (dir, h, L) only, and L on h, so the cache is
 * keyed on (dir, h) and serves several sets at once.  Thread-safe (the
 * rows run in parallel); a context, once built, is only read. */
typedef struct mob_exact_cache mob_exact_cache;

int mob_exact_cache_new(mob_exact_cache **out);	/* GSL_ENOMEM */
void mob_exact_cache_free(mob_exact_cache *c);	/* NULL: nothing */
/* The context of (dir, h): the cache's (c may be NULL), or, when it has
 * no room, one built into *own; then *ctx == own and the caller frees it
 * with mob_exact_ctx_free. */
int mob_exact_cache_get(mob_exact_cache *c, mob_dir dir, double h,
			mob_exact_ctx *own, const mob_exact_ctx **ctx);

/* Delta mu/mu0 = mu/mu0 - 1 (the whole correction; R/z0 included), err
 * the difference between the truncations plus the rounding. */
int mob_exact_delta_e(const mob_exact_ctx *c, const mob_exact_kernels *k,
		      mob_cresult *r);

/* Several selections of k's kernels at once (the flags of sel[i] pick
 * them; k's flags are ignored): the reflection of each kernel is summed
 * over the q nodes once, so the whole correction and each part's own
 * (mobility's columns) cost one assembly and 2n small solves. */
int mob_exact_delta_sets_e(const mob_exact_ctx *c, const mob_exact_kernels *k,
			   int n, const mob_exact_kernels *sel,
			   mob_cresult *out);

/* The same without a context (builds and frees one). */
int mob_exact_mobility_e(mob_dir dir, double h, const mob_exact_kernels *k,
			 mob_cresult *r);

/* Re Delta mu/mu0 of one set (steady) and direction, tabulated once
 * (exact_table.c): Chebyshev pieces of one decade in log10 omega, 24
 * solver values each, from 1e-8 of the slowest kernel rate (1/T_s, 1/T_l,
 * 1/T_b, tension's 1/T_t and surface viscosity's 1/T_vs, 1/T_va; below:
 * a power law to the solver's zero-frequency value, perp's bending
 * approaching it as omega^(1/3)) to 1e4 (h/(h-1))^3 times the fastest
 * elastic or tension rate (above: re_inf, the limit omega -> inf of
 * mob_exact_kernels_high_frequency, approached like omega^-2, as each
 * kernel's real part is; re_inf is 0 for an elastic membrane, the hard
 * parts' and viscous plateaus' value otherwise).  A power-law modulus,
 * 0 < a < 1 (exact_table.c, power_law_ends): the shear and area rates
 * are where |beta_t| = 2 and |beta| = 1 (1/T_s and 1/T_l at a = 0), the
 * table reaches 4/(1 - a) decades above the fastest rate (|beta_t| ~
 * omega^(1-a)), and above it Re Delta mu - re_inf ~ omega^(a-1); its
 * two extrapolations carry their own error (mob_exact_table_err).
 * GSL_EUNIMPL for a >= 1 (a viscosity) or a power-law table over
 * MOB_EXACT_TABLE_MAX_PIECES decades.  err: the solver's
 * largest err plus each piece's last two
 * Chebyshev coefficients.  For the FDT (fdt.h): MSD, alpha at order=exact
 * (mob_model_msd_cached; td and minalpha through it) and, through the
 * pieces' exact derivative, the VACF (mob_model_vacf_cached).  psd at
 * order=exact needs Im mu too: it calls the solver per frequency
 * (mob_model_psd_cached). */
typedef struct mob_exact_table {
	double u_lo, u_hi;	/* log10 omega */
	int npieces, nc;	/* pieces of one decade, nc nodes each */
	double *coef;
	double re_lo, re_hi, err;
	double re_inf;		/* the limit omega -> inf (exact.c) */
	double slope_err;	/* of d Re Delta mu/d ln omega */
	double re_zero, p_lo;	/* below u_lo: re_zero + (re_lo - re_zero)
				 * (omega/omega_lo)^p_lo */
	double *piece_err;	/* per piece: err, slope_err (2 npieces) */
	/* the tail above: exponent p_hi (-2; a - 1 for a power law) and its
	 * relative error; below: the drift of p_lo (0: not counted) */
	double p_hi, hi_rel, lo_drift;
} mob_exact_table;

/* The widest power-law table, in decades (pieces: 24 solver values a
 * decade, ~1 s at the rbc set's par). */
#define MOB_EXACT_TABLE_MAX_PIECES 200

/* The table's span [u_lo, u_hi] (log10 omega) for p; mob_exact_table_build's
 * GSL_EDOM and GSL_EUNIMPL (then the span is still filled where it is
 * defined: NaN for a >= 1). */
int mob_exact_table_span(const mob_params *p, double *u_lo, double *u_hi);

/* A bound on the table's error at omega: err, plus beyond the ends the
 * extrapolation's own where it is bounded (a power law; 0 elastic). */
double mob_exact_table_err(const mob_exact_table *t, double omega);

/* lo_drift: the drift dp/d ln omega of the local power p of Re Delta mu -
 * re_zero from u_lo to half a decade up; and, below u_lo, the power
 * law's relative error that drift implies at omega (*slope_rel its
 * slope's), at most 1. */
void mob_exact_table_set_lo_drift(mob_exact_table *t);
double mob_exact_table_below_rel(const mob_exact_table *t, double omega,
				 double *slope_rel);

int mob_exact_table_build(const mob_params *p, mob_dir dir, mob_exact_table *t);
/* The same for one part of parts.h alone (its kernels, the others
 * dropped: mobility's part columns at order=exact); NULL: the whole
 * membrane.  GSL_EDOM also for a part the solver does not know. */
int mob_exact_table_build_part(const mob_params *p, mob_dir dir,
			       const char *part, mob_exact_table *t);

/* The slowest and fastest kernel rates of the set that the table spans
 * (1/T_s, 1/T_l, 1/T_b, 1/T_t; the viscous 1/T_vs, 1/T_va widen lo
 * only; with a power law 0 < a < 1, where |beta_t| = 2 and |beta| = 1,
 * and where its part of 1/beta_t, 1/beta meets the viscous one); lo =
 * inf, hi = 0 without any. */
void mob_exact_rates(const mob_params *p, double *lo, double *hi);

/* err and slope_err of the piece that holds omega (the first or last
 * piece beyond the table): what the FDT weighs at omega, where the
 * global err would count the worst piece everywhere. */
void mob_exact_table_local_err(const mob_exact_table *t, double omega,
			       double *err, double *slope_err);

/* A tabulated function: *re and a bound *err on its error at omega;
 * nonzero on failure.  ctx is shared by threads (read-only). */
typedef int (*mob_exact_table_value)(double omega, const void *ctx,
				     double *re, double *err);

/* Fills a table whose u_lo, npieces, nc (<= 24) and re_zero are set with
 * f's values at the pieces' Chebyshev nodes (in parallel, OpenMP),
 * its err and slope_err, and the power law below u_lo (re_lo, p_lo);
 * u_hi, re_hi and re_inf are the caller's.  GSL_ENOMEM, GSL_EFAILED when
 * f fails. */
int mob_exact_table_fill(mob_exact_table *t, mob_exact_table_value f,
			 const void *ctx);
void mob_exact_table_free(mob_exact_table *t);
double mob_exact_table_re(const mob_exact_table *t, double omega);

/* MSD/(2 D0 t) and alpha at time t through mob_fdt_msd_tols_e, the
 * ratio to tol, alpha to alpha_tol. */
int mob_exact_table_msd_e(const mob_exact_table *t, double time, double tol,
			  double alpha_tol, mob_result *ratio,
			  mob_result *alpha);

/* d Re Delta mu/mu0/d ln omega of the table (its pieces differentiated;
 * err slope_err: the solver's err and each piece's tail). */
double mob_exact_table_slope(const mob_exact_table *t, double omega);

/* The VACF per D0, phi(t)/D0 (1/s, t > 0), at relative accuracy tol
 * through the FDT of the slope (vacf_unsteady.c's route: no finite
 * differences); mob_fdt_msd_rate_e's statuses (GSL_ETOL with the value
 * and an honest err filled). */
int mob_exact_table_vacf_e(const mob_exact_table *t, double time, double tol,
			   mob_result *phi);

/* The table of (p, dir) kept in the cache c (keyed on the whole set; c
 * may be NULL), or, when it has no room, built into *own: then *t == own
 * and the caller frees it.  mob_exact_table_build's statuses (GSL_EDOM:
 * no frequency dependence, a hard wall or no membrane). */
int mob_exact_cache_table(mob_exact_cache *c, const mob_params *p,
			  mob_dir dir, mob_exact_table *own,
			  const mob_exact_table **t);
/* The same for one part alone (mob_exact_table_build_part; part one of
 * parts.h's names, compared by content). */
int mob_exact_cache_part_table(mob_exact_cache *c, const mob_params *p,
			       mob_dir dir, const char *part,
			       mob_exact_table *own, const mob_exact_table **t);

#endif
