/* exact_unsteady.c - the exact finite-size solver with fluid inertia
 * (exact_unsteady.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include "exact_unsteady.h"
#include "quad.h"

double complex mob_exact_unsteady_alpha(double lambda)
{
	return lambda * (1 + I) / M_SQRT2;
}

/* at_l = i_{l+1}/(alpha i_l) for l = 0..L by the backward recurrence
 * at_l = 1/((2l+3) + alpha^2 at_{l+1}) (from i_{l-1} - i_{l+1} =
 * (2l+1) i_l/alpha), started far enough beyond L that the start's error
 * has decayed like prod (alpha/2n)^2 below rounding. */
static void interior_ratios(double complex alpha, int L, double complex *at)
{
	double complex a2 = alpha * alpha, t;
	int N = L + 40 + (int)(4 * cabs(alpha));

	t = 1.0 / (2 * N + 3);
	for (int l = N - 1; l >= 0; l--) {
		t = 1 / ((2 * l + 3) + a2 * t);
		if (l <= L)
			at[l] = t;
	}
}

/* bt_l = k_{l-1}/(alpha k_l) = 1/b_{l-1} for l = 1..L, with b_l =
 * alpha k_{l+1}/k_l: b_0 = 1 + alpha and b_l = (2l+1) + alpha^2/b_{l-1}
 * (k_{l+1} = k_{l-1} + (2l+1) k_l/alpha), forward: k_l is the dominant
 * solution, so the recurrence is stable.  dl_l = b_{l-1} - (2l-1), the
 * departure from the steady value, kept apart (block_rg).  Index 0 is
 * not used. */
static void exterior_ratios(double complex alpha, int L, double complex *bt,
			    double complex *dl)
{
	double complex d = alpha;

	bt[0] = dl[0] = 0;
	for (int l = 1; l <= L; l++) {
		dl[l] = d;
		bt[l] = 1 / ((2 * l - 1) + d);
		d = alpha * alpha * bt[l];
	}
}

/* l at_l - (l+1) bt_l without the cancellation of its steady parts
 * l/(2l+3) - (l+1)/(2l-1) (which lose ~l^2 ulp): each ratio as its
 * steady value plus its departure, at_l - 1/(2l+3) = -alpha^2 at_{l+1}
 * at_l/(2l+3) and bt_l - 1/(2l-1) = -dl_l bt_l/(2l-1). */
static double complex block_rg_core(int l, double complex a2,
				    const double complex *at,
				    const double complex *bt,
				    const double complex *dl)
{
	double k = 2 * l + 1, kp = 2 * l + 3, km = 2 * l - 1;

	return -3 * k / (kp * km) - l * a2 * at[l + 1] * at[l] / kp +
	       (l + 1) * dl[l] * bt[l] / km;
}

int mob_exact_unsteady_blocks(double complex alpha, int L,
			      mob_exact_unsteady_block *out,
			      double complex *rot_in)
{
	double complex *at, *bt, *dl, a2 = alpha * alpha;

	if (L < 1 || !(creal(alpha) >= 0) || !(cabs(alpha) <=
	    MOB_EXACT_UNSTEADY_ALPHA_MAX))
		return GSL_EDOM;
	at = malloc(sizeof *at * (L + 2));
	bt = malloc(sizeof *bt * (L + 1));
	dl = malloc(sizeof *dl * (L + 1));
	if (!at || !bt || !dl) {
		free(at);
		free(bt);
		free(dl);
		return GSL_ENOMEM;
	}
	interior_ratios(alpha, L + 1, at);
	exterior_ratios(alpha, L, bt, dl);
	for (int l = 1; l <= L; l++) {
		double L1 = l * (l + 1.0), k = 2 * l + 1;
		double complex s = at[l] + bt[l], S = k + a2 * s;
		mob_exact_unsteady_block *o = &out[l - 1];

		o->rr = L1 * s / (k * S);
		o->rg = -sqrt(L1) * block_rg_core(l, a2, at, bt, dl) / (k * S);
		o->gg = (l * l * s + k * bt[l] * (1 + a2 * at[l])) / (k * S);
		o->tt = 1 / S;
	}
	if (rot_in)
		*rot_in = a2 * at[1];
	free(at);
	free(bt);
	free(dl);
	return GSL_SUCCESS;
}

int mob_exact_unsteady_free_mobility(double complex alpha, double rhop_over_rho,
				     double complex *mu)
{
	mob_exact_unsteady_block b;
	/* the translation mode's coefficients (1, sqrt 2)/N and the force's
	 * factor kappa (exact.c's rigid_modes and solve_block): kappa/N^2 =
	 * 4 pi/3 in both directions */
	double complex u0 = 1, u1 = M_SQRT2, det, c0, c1, Z;
	double scale = 4 * M_PI / 3;
	int status = mob_exact_unsteady_blocks(alpha, 1, &b, NULL);

	if (status)
		return status;
	det = b.rr * b.gg - b.rg * b.rg;
	c0 = (b.gg * u0 - b.rg * u1) / det;
	c1 = (b.rr * u1 - b.rg * u0) / det;
	/* the displaced fluid's inertia alpha^2 |u0|^2 leaves the moment */
	Z = scale * (u0 * c0 + u1 * c1 - alpha * alpha * u0 * u0);
	Z += 6 * M_PI * (2.0 / 9) * rhop_over_rho * alpha * alpha;
	*mu = 6 * M_PI / Z;
	return GSL_SUCCESS;
}

/* (e^w - 1)/w without cancellation at small |w|. */
static double complex phi1(double complex w)
{
	double complex s = 1, t = 1;

	/* |w| > 0.5 without cabs's hypot (a tenth of a solve) */
	if (creal(w) * creal(w) + cimag(w) * cimag(w) > 0.25)
		return (cexp(w) - 1) / w;
	for (int n = 2; n < 20; n++) {
		t *= w / n;
		s += t;
	}
	return s;
}

/* W(z) of d = r - q from E(z) = e0. */
static double complex basis_w(double z, double e0, double complex d)
{
	return -z * e0 * phi1(-d * z);
}

void mob_exact_unsteady_basis(const mob_exact_unsteady_wave *w, double z,
			      double complex f[2], double complex df[2])
{
	double q = w->q, e0 = exp(-q * z);

	f[0] = e0;
	f[1] = basis_w(z, e0, w->r - q);
	df[0] = -q * f[0];
	df[1] = -w->r * f[1] - f[0];
}

/* Solve the 4 x 4 complex system A x = b (rows equilibrated, partial
 * pivoting); GSL_ESING for a zero pivot. */
static int solve4(double complex A[4][4], double complex b[4][2],
		  double complex x[4][2])
{
	for (int i = 0; i < 4; i++) {
		double s = 0;

		for (int j = 0; j < 4; j++)
			s = fmax(s, cabs(A[i][j]));
		if (!(s > 0))
			return GSL_ESING;
		for (int j = 0; j < 4; j++)
			A[i][j] /= s;
		b[i][0] /= s;
		b[i][1] /= s;
	}
	for (int c = 0; c < 4; c++) {
		int p = c;

		for (int i = c + 1; i < 4; i++)
			if (cabs(A[i][c]) > cabs(A[p][c]))
				p = i;
		if (!(cabs(A[p][c]) > 0))
			return GSL_ESING;
		for (int j = 0; j < 4; j++) {
			double complex t = A[c][j];

			A[c][j] = A[p][j];
			A[p][j] = t;
		}
		for (int j = 0; j < 2; j++) {
			double complex t = b[c][j];

			b[c][j] = b[p][j];
			b[p][j] = t;
		}
		for (int i = c + 1; i < 4; i++) {
			double complex m = A[i][c] / A[c][c];

			for (int j = c; j < 4; j++)
				A[i][j] -= m * A[c][j];
			b[i][0] -= m * b[c][0];
			b[i][1] -= m * b[c][1];
		}
	}
	for (int i = 3; i >= 0; i--)
		for (int j = 0; j < 2; j++) {
			double complex s = b[i][j];

			for (int c = i + 1; c < 4; c++)
				s -= A[i][c] * x[c][j];
			x[i][j] = s / A[i][i];
		}
	return GSL_SUCCESS;
}

/* A membrane condition c0 (jump) + w (mid value) = 0 scaled to stay
 * finite as w grows: weights (1, w)/(1 + |w|), (0, 1) for w infinite. */
static void condition_weights(double complex w, double complex *g0,
			      double complex *g1)
{
	if (isinf(creal(w)) || isinf(cimag(w))) {
		*g0 = 0;
		*g1 = 1;
		return;
	}
	*g0 = 1 / (1 + cabs(w));
	*g1 = w * *g0;
}

/* The membrane's coefficient of a modulus group: 0 dropped or absent,
 * infinite for a hard part (group 0). */
static double membrane_coef(int keep, double group, double num)
{
	if (!keep || !(group < INFINITY))
		return 0;
	return group > 0 ? num / group : INFINITY;
}

/* The reflection (P2, V2) of the incident waves (P, V) = (1, 0) and
 * (0, 1): the rows are the jumps of u_z, u_z', u_z'', u_z''' at z = 0,
 * with mid = P e^{qz} + V W(-z) + P2 e^{-qz} + V2 W(z) above and
 * T1 e^{qz} + T2 W(-z) below. */
static int membrane_reflection(double q, double complex r, double complex wA,
			       double complex wB, double complex Rm[2][2])
{
	double complex Em[4] = { 1, -q, q * q, -q * q * q };
	double complex Ep[4] = { 1, q, q * q, q * q * q };
	double complex Wd[4] = { 0, -1, r + q, -(r * r + r * q + q * q) };
	double complex Wp[4] = { 0, 1, r + q, r * r + r * q + q * q };
	double complex A[4][4], b[4][2], x[4][2], a0, a1, b0, b1;
	int status;

	condition_weights(wA, &a0, &a1);
	condition_weights(-wB, &b0, &b1);
	for (int n = 0; n < 4; n++) {
		A[n][0] = Em[n];
		A[n][1] = Wd[n];
		A[n][2] = -Ep[n];
		A[n][3] = -Wp[n];
		b[n][0] = -Ep[n];
		b[n][1] = -Wp[n];
	}
	/* [u''] + wA u'(0) = 0 and [u'''] - wB u(0) = 0 */
	for (int j = 0; j < 4; j++) {
		A[2][j] *= a0;
		A[3][j] *= b0;
	}
	for (int c = 0; c < 2; c++) {
		b[2][c] *= a0;
		b[3][c] *= b0;
	}
	A[2][0] += a1 * Em[1];
	A[2][1] += a1 * Wd[1];
	b[2][0] -= a1 * Ep[1];
	b[2][1] -= a1 * Wp[1];
	A[3][0] += b1 * Em[0];
	A[3][1] += b1 * Wd[0];
	b[3][0] -= b1 * Ep[0];
	b[3][1] -= b1 * Wp[0];
	status = solve4(A, b, x);
	for (int i = 0; i < 2 && !status; i++)
		for (int c = 0; c < 2; c++)
			Rm[i][c] = x[i][c];
	return status;
}

int mob_exact_unsteady_reflect(double q, double complex alpha, double h,
			       const mob_exact_kernels *k,
			       mob_exact_unsteady_wave *w)
{
	double a = membrane_coef(k->area, creal(k->beta), 2 * h);
	double s = membrane_coef(k->shear, creal(k->beta_t), 4 * h);
	double bb = k->beta_b, b = membrane_coef(k->bend, bb * bb * bb, 8 * h * h * h);
	double complex r, d, wT, Rm[2][2], inc[2][2][2];
	int status;

	if (!(q > 0) || !(q < INFINITY))
		return GSL_EDOM;
	/* an elastic membrane only: tension and complex moduli (surface
	 * viscosity, the power law) are not derived with inertia, as at
	 * first order (series.c refuses them with model=unsteady) */
	if (cimag(k->beta) != 0 || cimag(k->beta_t) != 0 || k->inv_beta_n != 0)
		return GSL_EDOM;
	r = csqrt(q * q + alpha * alpha);
	d = alpha * alpha / (r + q);	/* r - q */
	w->q = q;
	w->r = r;
	status = membrane_reflection(q, r, I * 4 * a * q * q,
				     I * 4 * b * pow(q, 6), Rm);
	if (status)
		return status;
	/* the free Stokeslet's incident (P, V) per (E(h'), W(h')), for F_z
	 * (inc[0]) and F_l (inc[1]) */
	for (int F = 0; F < 2; F++) {
		double complex c1 = F ? 0 : q / (2 * r * (q + r));
		double complex c2 = F ? -q * I * r / (2 * r * (q + r))
				      : -q * q / (2 * r * (q + r));

		inc[F][0][0] = c1;
		inc[F][0][1] = c2;
		inc[F][1][0] = c2;
		inc[F][1][1] = c2 * d;
	}
	for (int f = 0; f < 2; f++)
		for (int g = 0; g < 2; g++) {
			w->zz[f][g] = Rm[f][0] * inc[0][0][g] + Rm[f][1] * inc[0][1][g];
			w->zl[f][g] = Rm[f][0] * inc[1][0][g] + Rm[f][1] * inc[1][1][g];
		}
	wT = I * s * q * q;
	w->tt = isinf(s) ? -1 / (2 * r) : wT / (2 * r * (2 * r - wT));
	return GSL_SUCCESS;
}

void mob_exact_unsteady_green(const mob_exact_unsteady_wave *w, double z,
			      double zp, double complex G[3])
{
	double complex f[2], df[2], g[2], dg[2], ll = 0, zz = 0;

	mob_exact_unsteady_basis(w, z, f, df);
	mob_exact_unsteady_basis(w, zp, g, dg);
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++) {
			zz += w->zz[i][j] * f[i] * g[j];
			ll += w->zl[i][j] * df[i] * g[j];
		}
	G[0] = I / w->q * ll;
	G[1] = w->tt * cexp(-w->r * (z + zp));
	G[2] = zz;
}

/* Stage 3: the Galerkin system with the reflection (exact_unsteady.h). */

#define DL 4			/* the first truncation is L - DL, as exact.c */
#define Q0 1e-6			/* exact.c's lowest node times (h + 1) */
#define GL_STEP 8		/* Gauss-Legendre sizes: multiples of 8 */
/* A node's outer product is summed only over the degrees where some
 * entry's bound (sum |K| times the largest projection and the entry's
 * own) exceeds NODE_TOL; each node then leaves out at most NODE_TOL per
 * entry of E, whose diagonal (D) is ~1/(2l+1) >= 1/(2 L + 3): with a few
 * thousand nodes at most, the Galerkin matrix moves by < 1e-16
 * relative. */
#define NODE_TOL 1e-20
enum { FAM_E, FAM_W, FAM_WC, NFAM };	/* E, W and conj(W) at the sphere */
enum { C_Z, C_X, C_Y, NCOMP };		/* normal, along q, transverse */

/* Which wave components of a basis function are imaginary, per m and
 * basis type (the argument of exact.c's imag_part): m = 0: the
 * horizontal part X imaginary (Ic is), Z real, Y zero; m = 1: X real, Y
 * and Z imaginary for the radial and gradient types, the toroidal one
 * turned by i.  So each projection is (family value) x (real) summed,
 * times a fixed phase, and conj W's is W's conjugate up to its sign. */
static const unsigned char comp_imag[2][3][NCOMP] = {
	{ { 0, 1, 0 }, { 0, 1, 0 } },
	{ { 1, 0, 1 }, { 1, 0, 1 }, { 0, 1, 0 } },
};

/* One Gauss-Legendre rule in cos(theta) with the basis evaluated at its
 * points (it depends on m and L only, not on q or omega): per point i
 * and basis function j the real coefficients of the azimuthal integrals
 * (ic, is, i0; azimuthal_real) in the wave components' real amplitudes,
 * x = xc ic + xs is, y = ys is + yc ic, z = zz i0.  Only the points with
 * q_lo (1 + c) <= 44 are kept (project skips the rest at q >= q_lo). */
enum { K_XC, K_XS, K_YS, K_YC, K_ZZ, NCOEF };
typedef struct polar_rule {
	int n;			/* points kept; -1: not built */
	double *c, *w, *sn;
	double *coef;		/* [(i * nb + j) * NCOEF + k] */
} polar_rule;

/* One kernel selection's q-sum across the levels of step halving. */
typedef struct unsteady_sel {
	const mob_exact_kernels *k;
	double complex *acc;	/* sum of its weighted nodes so far */
	double complex mu, lo;	/* at L and L - DL */
	double qerr;		/* the last two levels' difference */
	int done;
} unsteady_sel;

/* What a node of the first two levels (which every solve sums) keeps
 * across frequencies, as it depends on q alone: E's projections (phases
 * applied) with their largest entry per basis function, and per point
 * of its rule e^{-qz} and the azimuthal integrals. */
enum { PT_E, PT_I0, PT_IC, PT_IS, NPT };
typedef struct node_keep {
	double complex *pe;	/* NCOMP * nb */
	double *pme;		/* nb */
	double *pt;		/* [i * NPT + k], i a point of the node's rule */
} node_keep;

#define KEPT_LEVELS 2

/* The polar rules of one (direction, h, L) for every node of exact.c's
 * q range and the kept nodes (exact_unsteady.h), built at once and then
 * only read. */
struct mob_exact_unsteady_geom {
	double h;
	int m, T, L, nb;
	int nrules;
	polar_rule *rules;	/* by Gauss-Legendre size / GL_STEP */
	int nkeep[KEPT_LEVELS];
	node_keep *keep[KEPT_LEVELS];	/* levels 0 and 1, by node */
	size_t bytes;		/* the rules' and nodes' memory */
};

/* One frequency's solve: the geometry, the q rule of exact.c and the
 * selections solved together (they share every projection). */
typedef struct unsteady_sys {
	double h;
	int m, T, L, nb;
	double complex alpha;
	double complex *E;	/* the Galerkin's reflection, nb x nb */
	double complex *P;	/* projections at one node, NFAM * 3 * nb */
	double complex *v;	/* add_node's scratch, 6 * nb */
	double *pm;		/* per basis function: its largest projection */
	const mob_exact_unsteady_geom *g;	/* the polar rules */
	int nsel;
	unsteady_sel *sel;
	int whole;		/* every node's whole outer product (the test's) */
} unsteady_sys;

/* The real azimuthal integrals of e^{-i qs cos phi} e^{i m phi} {1, cos,
 * sin} (exact.c's project): I0, Ic, Is are i0, ic, is times the phases
 * of rule_phases.  The C library's Bessel functions (POSIX), a sixth of
 * the solve faster than GSL's, which also estimate their error: the
 * solve's values stay within 6e-16 of GSL's route. */
static void azimuthal_real(int m, double qs, double *i0, double *ic,
			   double *is)
{
	double J0 = j0(qs), J1 = j1(qs);
	double J2 = qs > 1 ? 2 * J1 / qs - J0 : jn(2, qs);

	if (m == 0) {
		*i0 = 2 * M_PI * J0;
		*ic = -2 * M_PI * J1;
		*is = 0;
	} else {
		*i0 = -2 * M_PI * J1;
		*ic = M_PI * (J0 - J2);
		*is = M_PI * (J0 + J2);
	}
}

/* The phases of I0, Ic, Is: m = 0 (1, i, -), m = 1 (i, 1, i). */
static void rule_phases(int m, double complex *u0, double complex *uc,
			double complex *us)
{
	*u0 = m == 0 ? 1 : I;
	*uc = m == 0 ? I : 1;
	*us = m == 0 ? 1 : I;
}

static double complex_part(double complex z, int imag)
{
	return imag ? cimag(z) : creal(z);
}

/* The rules and projections are products of finite numbers: without C's checks
 * for infinities in complex products (__muldc3), as exact.c. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC push_options
#pragma GCC optimize("cx-limited-range")
#endif

/* The coefficients of basis function (l, ty) at one point. */
static void rule_coefs(const mob_exact_unsteady_geom *g, int l, int ty,
		       double c, double sn, const double *Pl, const double *dPl,
		       double *cf)
{
	const unsigned char *im = comp_imag[g->m][ty];
	double complex a, b, ff, hor, ver, u0, uc, us;

	rule_phases(g->m, &u0, &uc, &us);
	mob_exact_basis_at(g->m, l, ty, c, sn, Pl, dPl, &a, &b, &ff);
	hor = a * sn + b * c;
	ver = a * c - b * sn;
	cf[K_XC] = complex_part(hor * uc, im[C_X]);
	cf[K_XS] = complex_part(-ff * us, im[C_X]);
	cf[K_YS] = complex_part(hor * us, im[C_Y]);
	cf[K_YC] = complex_part(ff * uc, im[C_Y]);
	cf[K_ZZ] = complex_part(ver * u0, im[C_Z]);
}

/* The rule of `size` points for the nodes q >= q_lo (Pl, dPl: room for
 * degrees 0..L): quad.h's Gauss-Legendre (GSL's computed tables err by
 * 1e-11, exact.c). */
static int rule_build(const mob_exact_unsteady_geom *g, polar_rule *r,
		      int size, double q_lo, double *Pl, double *dPl)
{
	double *x = malloc(sizeof(double) * 2 * size), *w = x + size;
	int nb = g->nb, kept = 0;

	if (!x || mob_quad_gauss_legendre(size, x, w)) {
		free(x);
		return GSL_ENOMEM;
	}
	for (int i = 0; i < size; i++)
		kept += !(q_lo * (1 + x[i]) > 44);
	r->n = 0;
	r->c = malloc(sizeof(double) * 3 * (kept + 1));
	r->coef = malloc(sizeof(double) * NCOEF * nb * (kept + 1));
	if (!r->c || !r->coef) {
		free(x);
		return GSL_ENOMEM;
	}
	r->w = r->c + kept;
	r->sn = r->w + kept;
	for (int i = 0; i < size; i++) {
		double c = x[i], sn;

		if (q_lo * (1 + c) > 44)
			continue;
		sn = sqrt((1 - c) * (1 + c));
		r->c[r->n] = c;
		r->w[r->n] = w[i];
		r->sn[r->n] = sn;
		mob_exact_legendre(g->L, c, Pl, dPl);
		for (int l = 1; l <= g->L; l++)
			for (int ty = 0; ty < g->T; ty++) {
				int j = g->T * (l - 1) + ty;

				rule_coefs(g, l, ty, c, sn, Pl, dPl, r->coef +
					   ((size_t)r->n * nb + j) * NCOEF);
			}
		r->n++;
	}
	free(x);
	return GSL_SUCCESS;
}

/* The index of the rule a node at q uses (exact.c's L + 1.2 q + 24
 * points, up to a multiple of GL_STEP). */
static int rule_index(int L, double q)
{
	return (L + (int)ceil(1.2 * q) + 24 + GL_STEP - 1) / GL_STEP;
}

static const polar_rule *rule_for(const mob_exact_unsteady_geom *g, double q)
{
	int i = rule_index(g->L, q);

	return i < g->nrules && g->rules[i].n >= 0 ? &g->rules[i] : NULL;
}

/* The real-coefficient sums of E and W at one node (the phases of
 * comp_imag still to apply). */
static void project_sums(const mob_exact_unsteady_geom *g, const polar_rule *r,
			 const mob_exact_unsteady_wave *w, double complex *pe,
			 double complex *pw)
{
	double q = w->q;
	int nb = g->nb;

	memset(pe, 0, sizeof(double complex) * NCOMP * nb);
	memset(pw, 0, sizeof(double complex) * NCOMP * nb);
	for (int i = 0; i < r->n; i++) {
		double c = r->c[i], i0, ic, is;
		double complex f[2], df[2], fe, fw;
		const double *cf = r->coef + (size_t)i * nb * NCOEF;

		if (q * (1 + c) > 44)
			continue;
		mob_exact_unsteady_basis(w, g->h + c, f, df);
		fe = r->w[i] * f[0];
		fw = r->w[i] * f[1];
		azimuthal_real(g->m, q * r->sn[i], &i0, &ic, &is);
		for (int j = 0; j < nb; j++, cf += NCOEF) {
			double x = cf[K_XC] * ic + cf[K_XS] * is;
			double y = cf[K_YS] * is + cf[K_YC] * ic;
			double z = cf[K_ZZ] * i0;

			pe[C_Z * nb + j] += fe * z;
			pe[C_X * nb + j] += fe * x;
			pe[C_Y * nb + j] += fe * y;
			pw[C_Z * nb + j] += fw * z;
			pw[C_X * nb + j] += fw * x;
			pw[C_Y * nb + j] += fw * y;
		}
	}
}

/* W's sums alone at a kept node: the same terms in the same order. */
static void project_sums_kept(const mob_exact_unsteady_geom *g,
			      const polar_rule *r, const node_keep *k,
			      const mob_exact_unsteady_wave *w, double complex *pw)
{
	double q = w->q;
	double complex d = w->r - q;
	int nb = g->nb;

	memset(pw, 0, sizeof(double complex) * NCOMP * nb);
	for (int i = 0; i < r->n; i++) {
		const double *pt = k->pt + (size_t)i * NPT;
		const double *cf = r->coef + (size_t)i * nb * NCOEF;
		double c = r->c[i];
		double complex fw;

		if (q * (1 + c) > 44)
			continue;
		fw = r->w[i] * basis_w(g->h + c, pt[PT_E], d);
		for (int j = 0; j < nb; j++, cf += NCOEF) {
			double x = cf[K_XC] * pt[PT_IC] + cf[K_XS] * pt[PT_IS];
			double y = cf[K_YS] * pt[PT_IS] + cf[K_YC] * pt[PT_IC];
			double z = cf[K_ZZ] * pt[PT_I0];

			pw[C_Z * nb + j] += fw * z;
			pw[C_X * nb + j] += fw * x;
			pw[C_Y * nb + j] += fw * y;
		}
	}
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

static double abs1(double complex z)
{
	return fabs(creal(z)) + fabs(cimag(z));
}

/* E's projections with their phases applied, and pm[j] = max over the
 * components of |P[E][c][j]| (as abs1). */
static void phase_e(const mob_exact_unsteady_geom *g, double complex *pe,
		    double *pm)
{
	for (int j = 0; j < g->nb; j++)
		pm[j] = 0;
	for (int C = 0; C < NCOMP; C++)
		for (int j = 0; j < g->nb; j++) {
			size_t e = (size_t)C * g->nb + j;

			if (comp_imag[g->m][j % g->T][C])
				pe[e] *= I;
			pm[j] = fmax(pm[j], abs1(pe[e]));
		}
}

/* P[f][c][j] = int_S e^{-i q x} f(z) e_c . e_j dS for f = E, W, conj W
 * (Gauss-Legendre in cos(theta), exact.c's node count), and s->pm[j],
 * a bound on |P[f][c][j]| over f and c; keep: the node's E part, kept
 * in the geometry (NULL: computed here). */
static int project_unsteady(unsteady_sys *s, const mob_exact_unsteady_wave *w,
			    const node_keep *keep)
{
	const polar_rule *r = rule_for(s->g, w->q);
	size_t n3 = (size_t)NCOMP * s->nb;
	double complex *pe = s->P + FAM_E * n3, *pw = s->P + FAM_W * n3;
	double complex *pc = s->P + FAM_WC * n3;

	if (!r)
		return GSL_EFAILED;	/* beyond geom_new's q_top: not reached */
	if (keep) {
		project_sums_kept(s->g, r, keep, w, pw);
		memcpy(pe, keep->pe, sizeof(double complex) * n3);
		memcpy(s->pm, keep->pme, sizeof(double) * s->nb);
	} else {
		project_sums(s->g, r, w, pe, pw);
		phase_e(s->g, pe, s->pm);
	}
	for (int C = 0; C < NCOMP; C++)
		for (int j = 0; j < s->nb; j++) {
			size_t e = (size_t)C * s->nb + j;

			if (comp_imag[s->m][j % s->T][C]) {
				pc[e] = I * conj(pw[e]);
				pw[e] *= I;
			} else {
				pc[e] = conj(pw[e]);
			}
			s->pm[j] = fmax(s->pm[j], abs1(pw[e]));
		}
	return GSL_SUCCESS;
}

/* The wave's reflection as a 6 x 6 matrix K[a][b], a = (field family E
 * or W, component), b = (source family, component), so that the
 * reflected field's (f, c) amplitude is sum_b K[a][b] (source projection
 * b); u_l = (i/q) d/dz u_z with E' = -qE, W' = -rW - E, and u_t carries
 * e^{-rz} = E + (r - q) W on both sides. */
static void wave_matrix(const mob_exact_unsteady_wave *w, double complex K[6][6])
{
	double q = w->q;
	double complex d = w->r - q, C[2][6];

	memset(K, 0, sizeof(double complex) * 36);
	for (int f = 0; f < 2; f++) {
		for (int b = 0; b < 6; b++)
			C[f][b] = 0;
		for (int g = 0; g < 2; g++) {
			C[f][3 * g + C_Z] = w->zz[f][g];
			C[f][3 * g + C_X] = w->zl[f][g];
		}
	}
	for (int b = 0; b < 6; b++) {
		K[3 * FAM_E + C_Z][b] = C[0][b];
		K[3 * FAM_W + C_Z][b] = C[1][b];
		K[3 * FAM_E + C_X][b] = -I * C[0][b] - I / q * C[1][b];
		K[3 * FAM_W + C_X][b] = -I * w->r / q * C[1][b];
	}
	K[3 * FAM_E + C_Y][3 * FAM_E + C_Y] = w->tt;
	K[3 * FAM_E + C_Y][3 * FAM_W + C_Y] = w->tt * d;
	K[3 * FAM_W + C_Y][3 * FAM_E + C_Y] = w->tt * d;
	K[3 * FAM_W + C_Y][3 * FAM_W + C_Y] = w->tt * d * d;
}

/* The number of basis functions (whole degrees) outside of which every
 * entry of the node's outer product with K is below NODE_TOL. */
static int node_extent(const unsteady_sys *s, double complex K[6][6])
{
	double ksum = 0, pmax = 0;
	int n = 0;

	if (s->whole)
		return s->nb;
	for (int a = 0; a < 6; a++)
		for (int b = 0; b < 6; b++)
			ksum += abs1(K[a][b]);
	for (int j = 0; j < s->nb; j++)
		pmax = fmax(pmax, s->pm[j]);
	for (int j = 0; j < s->nb; j++)
		if (ksum * pmax * s->pm[j] > NODE_TOL)
			n = j + 1;
	return (n + s->T - 1) / s->T * s->T;
}

/* E += sum_ab K[a][b] T_a,i P_b,j with the field side T_(E,c),i =
 * conj P[E][c][i], T_(W,c),i = conj P[conj W][c][i], over the node's
 * extent. */
static void add_node(unsteady_sys *s, double complex K[6][6],
		     double complex *E)
{
	int nb = s->nb, n = node_extent(s, K);
	size_t n3 = (size_t)3 * nb;
	double complex *v = s->v;

	for (int a = 0; a < 6; a++)
		for (int j = 0; j < n; j++) {
			double complex sum = 0;

			for (int b = 0; b < 6; b++)
				if (K[a][b] != 0)
					sum += K[a][b] * s->P[(b / 3) * n3 + (b % 3) * nb + j];
			v[a * nb + j] = sum;
		}
	for (int a = 0; a < 6; a++) {
		int F = a / 3 == 0 ? FAM_E : FAM_WC;
		const double complex *T = s->P + F * n3 + (a % 3) * nb;

		for (int i = 0; i < n; i++) {
			double complex ti = conj(T[i]);

			if (ti == 0)
				continue;
			for (int j = 0; j < n; j++)
				E[(size_t)i * nb + j] += ti * v[a * nb + j];
		}
	}
}

/* E += the node's outer product in factored form, weight wt: the rows of
 * wave_matrix's K for u_z and u_l are combinations of the two reflected
 * kinds (K = A C, A 4 x 2), the transverse block is tt (1, d)^T (1, d),
 * so T^H K P is three rank-one terms (two for m = 0, where the
 * transverse projections vanish) in place of six. */
static void add_node_factored(unsteady_sys *s, const mob_exact_unsteady_wave *w,
			      double wt, int n, double complex *E)
{
	size_t n3 = (size_t)NCOMP * s->nb;
	const double complex *pe = s->P + FAM_E * n3, *pw = s->P + FAM_W * n3;
	const double complex *pc = s->P + FAM_WC * n3;
	const int Z = C_Z * s->nb, X = C_X * s->nb, Y = C_Y * s->nb;
	double q = w->q;
	double complex d = w->r - q, *R0 = s->v, *R1 = s->v + s->nb;
	double complex *RY = s->v + 2 * s->nb;

	for (int j = 0; j < n; j++) {
		R0[j] = wt * (w->zz[0][0] * pe[Z + j] + w->zz[0][1] * pw[Z + j] +
			      w->zl[0][0] * pe[X + j] + w->zl[0][1] * pw[X + j]);
		R1[j] = wt * (w->zz[1][0] * pe[Z + j] + w->zz[1][1] * pw[Z + j] +
			      w->zl[1][0] * pe[X + j] + w->zl[1][1] * pw[X + j]);
		RY[j] = wt * w->tt * (pe[Y + j] + d * pw[Y + j]);
	}
	for (int i = 0; i < n; i++) {
		double complex *row = E + (size_t)i * s->nb;
		double complex L0 = conj(pe[Z + i]) - I * conj(pe[X + i]);
		double complex L1 = conj(pc[Z + i]) - I / q * conj(pe[X + i]) -
				    I * w->r / q * conj(pc[X + i]);
		double complex LY = conj(pe[Y + i]) + d * conj(pc[Y + i]);

		if (s->m == 0)
			for (int j = 0; j < n; j++)
				row[j] += L0 * R0[j] + L1 * R1[j];
		else
			for (int j = 0; j < n; j++)
				row[j] += L0 * R0[j] + L1 * R1[j] + LY * RY[j];
	}
}

/* The weighted wave matrix at q: ht q^2/(2 pi) K (ln q trapezoid). */
static int weighted_wave(const unsteady_sys *s, const mob_exact_kernels *k,
			 double q, double ht, mob_exact_unsteady_wave *w,
			 double complex K[6][6])
{
	int status = mob_exact_unsteady_reflect(q, s->alpha, s->h, k, w);

	if (status)
		return status;
	wave_matrix(w, K);
	for (int a = 0; a < 6; a++)
		for (int b = 0; b < 6; b++)
			K[a][b] *= ht * q * q / (2 * M_PI);
	return GSL_SUCCESS;
}

/* exact.c's step in ln q: the strip of analyticity of the steady
 * kernels (the bending pole at arg x = -pi/6, the projections' growth
 * near contact). */
static double base_step(double h)
{
	return 2 * M_PI * fmin(M_PI / 6, 0.8 * acos(1 / h)) / 34;
}

/* The q range of exact.c at offset (in steps ht): its nodes q0 e^{n ht},
 * n < the count returned. */
static int q_nodes(double h, double ht, double offset, double *q0)
{
	double qmax = 30 / (h - 1);

	*q0 = Q0 / (h + 1) * exp(offset * ht);
	return (int)ceil(log(qmax / *q0) / ht) + 1;
}

/* The selection's weighted wave matrix at node n = 0 or more of
 * exact.c's q range (node 0 also carries the sum of the waves below it,
 * with the projections frozen there). */
static int node_matrix(const unsteady_sys *s, const mob_exact_kernels *k,
		       double q, double q0, double ht, int n,
		       mob_exact_unsteady_wave *w, double complex K[6][6])
{
	int status = weighted_wave(s, k, q, ht, w, K);

	for (int j = -1; n == 0 && !status; j--) {
		double qj = q0 * exp(j * ht);
		mob_exact_unsteady_wave wj;
		double complex Kj[6][6];

		status = weighted_wave(s, k, qj, ht, &wj, Kj);
		for (int a = 0; a < 6 && !status; a++)
			for (int b = 0; b < 6; b++)
				K[a][b] += Kj[a][b];
		if (qj < 1e-18 * q0)
			break;
	}
	return status;
}

/* The reflection over the nodes q0 e^{(n + offset) ht} of exact.c's q
 * range, each weighted with the whole step ht, added into every
 * unconverged selection's acc: one projection per node serves them all. */
static int assemble(unsteady_sys *s, double ht, double offset,
		    const node_keep *keep, int nkeep)
{
	double q0;
	int nq = q_nodes(s->h, ht, offset, &q0), status = GSL_SUCCESS;

	for (int n = 0; n < nq && !status; n++) {
		double q = q0 * exp(n * ht);
		mob_exact_unsteady_wave w;

		/* the wave's q and r, which the projections read */
		w.q = q;
		w.r = csqrt(q * q + s->alpha * s->alpha);
		status = project_unsteady(s, &w, n < nkeep ? &keep[n] : NULL);
		for (int i = 0; i < s->nsel && !status; i++) {
			double complex K[6][6];

			if (s->sel[i].done)
				continue;
			status = node_matrix(s, s->sel[i].k, q, q0, ht, n, &w, K);
			if (status)
				break;
			/* node 0's K also holds the waves below it: not of
			 * the factored form */
			if (n == 0)
				add_node(s, K, s->sel[i].acc);
			else
				add_node_factored(s, &w, ht * q * q / (2 * M_PI),
						  node_extent(s, K), s->sel[i].acc);
		}
	}
	return status;
}

/* The rigid modes of exact.c (translation Y r^ + r grad Y of Y = P_1^m
 * e^{i m phi}, rotation -r^ x r grad Y). */
static void rigid_modes(int m, int nb, double complex *uT, double complex *uR)
{
	double N = m == 0 ? sqrt(3 / (4 * M_PI)) : sqrt(3 / (8 * M_PI));

	memset(uT, 0, sizeof(double complex) * nb);
	memset(uR, 0, sizeof(double complex) * nb);
	uT[0] = 1 / N;
	uT[1] = M_SQRT2 / N;
	if (m == 1)
		uR[2] = -M_SQRT2 / N;
}

/* mu/mu0 with the first nb basis functions: (D + E) c = u per rigid
 * mode, Z = kappa (<u_a, c_b> - the interior fluid's traction) plus the
 * particle's own inertia, perp 6 pi/Z11, par torque-free. */
static int solve_unsteady(const unsteady_sys *s, const mob_exact_unsteady_block *D,
			  double complex rot_in, double rp, int nb,
			  double complex *mu)
{
	gsl_matrix_complex *M = gsl_matrix_complex_calloc(nb, nb);
	gsl_vector_complex *b = gsl_vector_complex_alloc(nb);
	gsl_vector_complex *x = gsl_vector_complex_alloc(nb);
	gsl_permutation *p = gsl_permutation_alloc(nb);
	double complex *u[2], Z[2][2], a2 = s->alpha * s->alpha;
	double kappa = s->m == 0 ? 1 : 0.5;
	int nmodes = s->m == 0 ? 1 : 2, sg, status = GSL_SUCCESS, T = s->T;

	u[0] = malloc(sizeof(double complex) * nb);
	u[1] = malloc(sizeof(double complex) * nb);
	if (!M || !b || !x || !p || !u[0] || !u[1]) {
		status = GSL_ENOMEM;
		goto out;
	}
	double complex *m = (double complex *)M->data;

	for (int i = 0; i < nb; i++)
		for (int j = 0; j < nb; j++)
			m[i * nb + j] = s->E[(size_t)i * s->nb + j];
	for (int l = 1; l <= nb / T; l++) {
		int j = T * (l - 1);

		m[j * nb + j] += D[l - 1].rr;
		m[j * nb + j + 1] += D[l - 1].rg;
		m[(j + 1) * nb + j] += D[l - 1].rg;
		m[(j + 1) * nb + j + 1] += D[l - 1].gg;
		if (T == 3)
			m[(j + 2) * nb + j + 2] += D[l - 1].tt;
	}
	rigid_modes(s->m, nb, u[0], u[1]);
	status = gsl_linalg_complex_LU_decomp(M, p, &sg);
	for (int c = 0; c < nmodes && !status; c++) {
		memcpy(b->data, u[c], sizeof(double complex) * nb);
		status = gsl_linalg_complex_LU_solve(M, p, b, x);
		for (int a = 0; a < nmodes && !status; a++) {
			const double complex *f = (const double complex *)x->data;
			double complex sum = 0;

			for (int i = 0; i < nb; i++)
				sum += conj(u[a][i]) * f[i];
			Z[a][c] = kappa * sum;
		}
	}
	if (!status) {
		/* the interior fluid's traction (exact_unsteady.h) and the
		 * particle's mass and moment of inertia */
		Z[0][0] -= kappa * a2 * u[0][0] * conj(u[0][0]);
		Z[0][0] += 6 * M_PI * (2.0 / 9) * rp * a2;
		if (nmodes == 2) {
			Z[1][1] -= kappa * rot_in * u[1][2] * conj(u[1][2]);
			Z[1][1] += (8 * M_PI / 15) * rp * a2;
		}
		double complex z = nmodes == 1 ? Z[0][0]
			: Z[0][0] - Z[0][1] * Z[1][0] / Z[1][1];

		*mu = 6 * M_PI / z;
		if (!isfinite(creal(*mu)) || !isfinite(cimag(*mu)))
			status = GSL_ESING;
	}
out:
	gsl_matrix_complex_free(M);
	gsl_vector_complex_free(b);
	gsl_vector_complex_free(x);
	gsl_permutation_free(p);
	free(u[0]);
	free(u[1]);
	return status;
}

/* The levels of step halving: with inertia the membrane's reflection
 * has poles near the real q axis that the steady kernels do not have
 * (flexural waves, weakly damped as sigma grows), so the trapezoid's
 * step is halved until two levels agree (its error falls like
 * e^{-2 pi d/ht}: the last difference bounds the finer rule's error). */
#define MAX_LEVEL 4
#define LEVEL_TOL 1e-11

/* E = acc/parts, then mu at L (and, when the selection is done, at
 * L - DL). */
static int solve_level(unsteady_sys *s, unsteady_sel *x, int parts,
		       const mob_exact_unsteady_block *D, double complex rot_in,
		       double rp, double complex *mu)
{
	size_t nn = (size_t)s->nb * s->nb;

	for (size_t e = 0; e < nn; e++)
		s->E[e] = x->acc[e] / parts;
	return solve_unsteady(s, D, rot_in, rp, s->nb, mu);
}

/* Every selection's mu/mu0 at L with the trapezoid halved until it
 * converges (its own level: the selections share each level's nodes),
 * x->qerr the last two levels' difference, x->lo at L - DL of the
 * same sum. */
static int solve_converged(unsteady_sys *s, const mob_exact_unsteady_block *D,
			   double complex rot_in, double rp)
{
	double ht = base_step(s->h);
	int status = GSL_SUCCESS, left = s->nsel;

	for (int i = 0; i < s->nsel; i++)
		s->sel[i].qerr = INFINITY;
	for (int lev = 0; lev <= MAX_LEVEL && left && !status; lev++) {
		int n = lev == 0 ? 1 : 1 << (lev - 1), parts = 1 << lev;

		for (int i = 0; i < n && !status; i++)
			status = assemble(s, ht, lev == 0 ? 0
					  : (2 * i + 1.0) / parts,
					  lev < KEPT_LEVELS ? s->g->keep[lev] : NULL,
					  lev < KEPT_LEVELS ? s->g->nkeep[lev] : 0);
		for (int i = 0; i < s->nsel && !status; i++) {
			unsteady_sel *x = &s->sel[i];
			double complex mu;

			if (x->done)
				continue;
			status = solve_level(s, x, parts, D, rot_in, rp, &mu);
			if (status)
				break;
			if (lev > 0) {
				x->qerr = cabs(mu - x->mu);
				x->done = x->qerr <= LEVEL_TOL * cabs(mu);
			}
			x->mu = mu;
			if (lev == MAX_LEVEL)
				x->done = 1;
			if (x->done) {
				left--;
				status = solve_unsteady(s, D, rot_in, rp,
							s->T * (s->L - DL), &x->lo);
			}
		}
	}
	return status;
}

static void sys_free(unsteady_sys *s)
{
	for (int i = 0; s->sel && i < s->nsel; i++)
		free(s->sel[i].acc);
	free(s->sel);
	free(s->E);
	free(s->P);
	free(s->v);
	free(s->pm);
}

/* The solve of geometry g at alpha with n selections. */
static int sys_init(unsteady_sys *s, const mob_exact_unsteady_geom *g,
		    double complex alpha, int n, const mob_exact_kernels *sel)
{
	int ok;

	memset(s, 0, sizeof *s);
	s->g = g;
	s->h = g->h;
	s->m = g->m;
	s->T = g->T;
	s->L = g->L;
	s->nb = g->nb;
	s->alpha = alpha;
	s->nsel = n;
	s->sel = calloc(n, sizeof *s->sel);
	s->E = malloc(sizeof *s->E * s->nb * s->nb);
	s->P = malloc(sizeof *s->P * NFAM * 3 * s->nb);
	s->v = malloc(sizeof *s->v * 6 * s->nb);
	s->pm = malloc(sizeof *s->pm * s->nb);
	ok = s->sel && s->E && s->P && s->v && s->pm;
	for (int i = 0; ok && i < n; i++) {
		s->sel[i].k = &sel[i];
		s->sel[i].acc = calloc((size_t)s->nb * s->nb, sizeof(double complex));
		ok = s->sel[i].acc != NULL;
	}
	if (!s->sel)
		s->nsel = 0;
	return ok ? GSL_SUCCESS : GSL_ENOMEM;
}

static int h_in_reach(double h)
{
	return h >= MOB_EXACT_H_MIN * (1 - 4 * MOB_EPS) && h <= MOB_EXACT_H_MAX;
}

/* Node n of a kept level at q: E's projections and the point values. */
static int keep_node(mob_exact_unsteady_geom *g, double q, node_keep *k,
		     double complex *pw)
{
	const polar_rule *r = rule_for(g, q);
	mob_exact_unsteady_wave w = { .q = q, .r = q };	/* E needs no r */

	if (!r)
		return GSL_EFAILED;
	k->pe = malloc(sizeof(double complex) * NCOMP * g->nb);
	k->pme = malloc(sizeof(double) * g->nb);
	k->pt = malloc(sizeof(double) * NPT * (r->n + 1));
	if (!k->pe || !k->pme || !k->pt)
		return GSL_ENOMEM;
	project_sums(g, r, &w, k->pe, pw);
	phase_e(g, k->pe, k->pme);
	for (int i = 0; i < r->n; i++) {
		double *pt = k->pt + (size_t)i * NPT, z = g->h + r->c[i];

		pt[PT_E] = exp(-q * z);
		azimuthal_real(g->m, q * r->sn[i], &pt[PT_I0], &pt[PT_IC],
			       &pt[PT_IS]);
	}
	g->bytes += sizeof(double) * (3 * NCOMP * g->nb + NPT * (r->n + 1));
	return GSL_SUCCESS;
}

/* The nodes of levels 0 and 1 (offsets 0 and 1/2 of solve_converged). */
static int keep_levels(mob_exact_unsteady_geom *g)
{
	double ht = base_step(g->h), q0;
	double complex *pw = malloc(sizeof *pw * NCOMP * g->nb);
	int status = pw ? GSL_SUCCESS : GSL_ENOMEM;

	for (int lev = 0; lev < KEPT_LEVELS && !status; lev++) {
		int nq = q_nodes(g->h, ht, lev == 0 ? 0 : 0.5, &q0);

		g->keep[lev] = calloc(nq, sizeof *g->keep[lev]);
		if (!g->keep[lev]) {
			status = GSL_ENOMEM;
			break;
		}
		g->nkeep[lev] = nq;
		for (int n = 0; n < nq && !status; n++)
			status = keep_node(g, q0 * exp(n * ht), &g->keep[lev][n],
					   pw);
	}
	free(pw);
	return status;
}

/* The geometry; keep: with the kept levels, which pay off only when
 * several frequencies share it (a solve of its own computes them once
 * anyway, and its W sums beside them). */
static int geom_build(mob_dir dir, double h, int L, int keep,
		      mob_exact_unsteady_geom **out)
{
	/* the largest node of any level lies below qmax e^{ht} (assemble) */
	double qtop = 30 / (h - 1) * exp(1.01 * base_step(h));
	mob_exact_unsteady_geom *g;
	double *Pl, *dPl;
	int status = GSL_SUCCESS;

	*out = NULL;
	if (!h_in_reach(h) || L < DL + 1)
		return GSL_EDOM;
	g = calloc(1, sizeof *g);
	if (!g)
		return GSL_ENOMEM;
	g->h = h;
	g->m = dir == MOB_PAR ? 1 : 0;
	g->T = g->m == 0 ? 2 : 3;
	g->L = L;
	g->nb = g->T * L;
	g->nrules = rule_index(L, qtop) + 1;
	g->rules = malloc(sizeof *g->rules * g->nrules);
	Pl = malloc(sizeof(double) * (L + 1));
	dPl = malloc(sizeof(double) * (L + 1));
	if (!g->rules || !Pl || !dPl)
		status = GSL_ENOMEM;
	for (int i = 0; g->rules && i < g->nrules; i++)
		g->rules[i].n = -1;
	/* from the size of the lowest q on; the lowest q of size i GL_STEP
	 * has ceil(1.2 q) = i GL_STEP - GL_STEP - L - 23 */
	for (int i = rule_index(L, 0); i < g->nrules && !status; i++) {
		status = rule_build(g, &g->rules[i], i * GL_STEP,
				    fmax(0, (i * GL_STEP - GL_STEP - L - 24) / 1.2),
				    Pl, dPl);
		g->bytes += sizeof(double) * (3 + NCOEF * g->nb) *
			    (g->rules[i].n + 1);
	}
	free(Pl);
	free(dPl);
	if (!status && keep)
		status = keep_levels(g);
	if (status)
		mob_exact_unsteady_geom_free(g);
	else
		*out = g;
	return status;
}

int mob_exact_unsteady_geom_new(mob_dir dir, double h, int L,
				mob_exact_unsteady_geom **out)
{
	return geom_build(dir, h, L, 1, out);
}

size_t mob_exact_unsteady_geom_bytes(const mob_exact_unsteady_geom *g)
{
	return g->bytes;
}

void mob_exact_unsteady_geom_free(mob_exact_unsteady_geom *g)
{
	if (!g)
		return;
	for (int i = 0; g->rules && i < g->nrules; i++)
		if (g->rules[i].n >= 0) {
			free(g->rules[i].c);
			free(g->rules[i].coef);
		}
	for (int lev = 0; lev < KEPT_LEVELS; lev++) {
		for (int n = 0; g->keep[lev] && n < g->nkeep[lev]; n++) {
			free(g->keep[lev][n].pe);
			free(g->keep[lev][n].pme);
			free(g->keep[lev][n].pt);
		}
		free(g->keep[lev]);
	}
	free(g->rules);
	free(g);
}

/* Delta mu/mu0 of each selection at degree L (and L - DL); whole: no
 * node truncated. */
static int delta_on(const mob_exact_unsteady_geom *g, double lambda,
		    double rhop_over_rho, int n, const mob_exact_kernels *sel,
		    int whole, mob_cresult *r)
{
	unsteady_sys s;
	mob_exact_unsteady_block *D = NULL;
	double complex rot_in, bulk;
	int status;

	if (!(lambda >= 0) || !(lambda * g->h <= MOB_EXACT_UNSTEADY_SIGMA_MAX) ||
	    !(rhop_over_rho >= 0) || n < 1)
		return GSL_EDOM;
	status = sys_init(&s, g, mob_exact_unsteady_alpha(lambda), n, sel);
	s.whole = whole;
	D = malloc(sizeof *D * g->L);
	if (!status && !D)
		status = GSL_ENOMEM;
	if (!status)
		status = mob_exact_unsteady_blocks(s.alpha, s.L, D, &rot_in);
	if (!status)
		status = solve_converged(&s, D, rot_in, rhop_over_rho);
	if (!status)
		/* the free sphere of the same Galerkin (Stokes exactly) */
		status = mob_exact_unsteady_free_mobility(s.alpha, rhop_over_rho,
							  &bulk);
	for (int i = 0; i < n && !status; i++) {
		const unsteady_sel *x = &s.sel[i];
		/* exact.c's quadrature floor, relative to the correction */
		double floor = 1.5e-10 * cabs(x->mu - bulk) + 16 * s.nb * MOB_EPS +
			       x->qerr;

		r[i].val = x->mu - bulk;
		r[i].err_re = fabs(creal(x->mu - x->lo)) + floor;
		r[i].err_im = fabs(cimag(x->mu - x->lo)) + floor;
	}
	sys_free(&s);
	free(D);
	return status;
}

int mob_exact_unsteady_delta_geom_e(const mob_exact_unsteady_geom *g,
				    double lambda, double rhop_over_rho, int n,
				    const mob_exact_kernels *sel,
				    mob_cresult *out)
{
	return delta_on(g, lambda, rhop_over_rho, n, sel, 0, out);
}

/* The same with a geometry of its own. */
static int delta_at(mob_dir dir, double h, double lambda, double rhop_over_rho,
		    int n, const mob_exact_kernels *sel, int L, int whole,
		    mob_cresult *r)
{
	mob_exact_unsteady_geom *g;
	int status;

	if (!h_in_reach(h) || !(lambda >= 0) ||
	    !(lambda * h <= MOB_EXACT_UNSTEADY_SIGMA_MAX))
		return GSL_EDOM;
	status = geom_build(dir, h, L, 0, &g);
	if (!status)
		status = delta_on(g, lambda, rhop_over_rho, n, sel, whole, r);
	mob_exact_unsteady_geom_free(g);
	return status;
}

int mob_exact_unsteady_delta_sets_e(mob_dir dir, double h, double lambda,
				    double rhop_over_rho, int n,
				    const mob_exact_kernels *sel,
				    mob_cresult *out)
{
	return delta_at(dir, h, lambda, rhop_over_rho, n, sel,
			mob_exact_degree(h), 0, out);
}

int mob_exact_unsteady_delta_e(mob_dir dir, double h, double lambda,
			       double rhop_over_rho, const mob_exact_kernels *k,
			       mob_cresult *r)
{
	return delta_at(dir, h, lambda, rhop_over_rho, 1, k, mob_exact_degree(h),
			0, r);
}

int mob_exact_unsteady_delta_whole_e(mob_dir dir, double h, double lambda,
				     double rhop_over_rho,
				     const mob_exact_kernels *k, mob_cresult *r)
{
	return delta_at(dir, h, lambda, rhop_over_rho, 1, k, mob_exact_degree(h),
			1, r);
}

int mob_exact_unsteady_delta_reference_e(mob_dir dir, double h, double lambda,
					 double rhop_over_rho,
					 const mob_exact_kernels *k,
					 mob_cresult *r)
{
	return delta_at(dir, h, lambda, rhop_over_rho, 1, k,
			mob_exact_degree(h) + 8, 0, r);
}
