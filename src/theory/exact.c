/* exact.c - the exact finite-size self-mobility (exact.h): Galerkin on
 * the sphere with the membrane-reflected Green's function in plane
 * waves. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include "exact.h"
#include "quad.h"

#define NKERN 3			/* area, bending, shear (transverse) */
enum { K_AREA, K_BEND, K_SHEAR };
#define DL 4			/* the first truncation is L - DL */
#define GL_STEP 8		/* Gauss-Legendre sizes are multiples of it */
#define GL_MAX 1024
/* the lowest q node times (h + 1): below it the geometry is frozen, an
 * error O(Q0^2) (measured 5e-13 par at h = 5; 1e-5 gave 2e-11) */
#define Q0 1e-6

struct mob_exact_geom {
	double h;
	int m, L, nb;		/* azimuthal order, degree, basis size */
	int nq;
	double ht;		/* step in ln q */
	double *q;		/* nodes */
	double *a[NKERN];	/* A_kj = a_kj or i a_kj (imag_part): a[k][n * nb + j] */
	/* tail[k][n * nb + j] = max_{i >= j} |A_ki| at node n: how far into
	 * the basis a node's outer product matters (sum_kernel) */
	double *tail[NKERN];
	int refined;		/* the reference's quadratures (exact.h) */
};

/* Basis functions per degree: radial, gradient (and toroidal for m = 1). */
static int types(int m)
{
	return m == 0 ? 2 : 3;
}

/* Which projections are imaginary: A_kj(q) is real or i times real, by
 * kernel and basis type.  m = 0: a, b real, the azimuthal integrals I0
 * real and Ic imaginary, so the horizontal part X is imaginary and Z
 * real; m = 1: I0 and Is imaginary, Ic real, and the toroidal function
 * (b imaginary, f real) turns X, Y, Z by i against the radial and
 * gradient ones (f imaginary).  The kernels' combinations of project()
 * then keep one phase each; the products conj(A_i) A_j are real up to
 * i^(pj - pi), so the q-sum is one of real symmetric matrices. */
static const unsigned char imag_part[2][NKERN][3] = {
	{ [K_AREA] = { 1, 1 }, [K_BEND] = { 0, 0 }, [K_SHEAR] = { 0, 0 } },
	{ [K_AREA] = { 0, 0, 1 }, [K_BEND] = { 1, 1, 0 },
	  [K_SHEAR] = { 1, 1, 0 } },
};

static int is_imag(const mob_exact_geom *g, int k, int j)
{
	return imag_part[g->m][k][j % types(g->m)];
}

int mob_exact_geom_nodes(const mob_exact_geom *g)
{
	return g->nq;
}

/* The half-width of the strip around the real ln q axis where the
 * integrand is analytic and bounded: the bending kernel's pole at
 * arg x = -pi/6, and near contact the growth of e^{-i q x - q z} off the
 * real q axis (bounded while h cos(arg q) > 1). */
static double strip_width(double h)
{
	return fmin(M_PI / 6, 0.8 * acos(1 / h));
}

/* The Legendre polynomials P_l(c) and P_l'(c), l = 0..L. */
static void legendre(int L, double c, double *P, double *dP)
{
	P[0] = 1;
	dP[0] = 0;
	if (L < 1)
		return;
	P[1] = c;
	dP[1] = 1;
	for (int l = 1; l < L; l++) {
		P[l + 1] = ((2 * l + 1) * c * P[l] - l * P[l - 1]) / (l + 1);
		dP[l + 1] = dP[l - 1] + (2 * l + 1) * P[l];
	}
}

/* The r^, theta^, phi^ amplitudes (a, b, f) of basis function (l, type)
 * at c = cos(theta), s = sin(theta), without the e^{i m phi}. */
static void basis_amp(int m, int l, int type, double c, double s,
		      const double *P, const double *dP, double complex *a,
		      double complex *b, double complex *f)
{
	double L1 = l * (l + 1.0), rt = sqrt(L1);

	*a = *b = *f = 0;
	if (m == 0) {
		double N = sqrt((2 * l + 1) / (4 * M_PI));

		if (type == 0)
			*a = N * P[l];
		else
			*b = -N * s * dP[l] / rt;
		return;
	}
	/* m = 1: Y = N sin(theta) P_l'(c) e^{i phi}; Y/sin = N P_l',
	 * dY/dtheta = N (l(l+1) P_l - c P_l') */
	double N = sqrt((2 * l + 1) / (4 * M_PI * L1));
	double over_s = N * dP[l], dth = N * (L1 * P[l] - c * dP[l]);

	if (type == 0) {
		*a = N * s * dP[l];
	} else if (type == 1) {
		*b = dth / rt;
		*f = I * over_s / rt;
	} else {
		*b = -I * over_s / rt;
		*f = dth / rt;
	}
}

/* Gauss-Legendre rules (quad.h: GSL's computed tables are good to 1e-11
 * only), computed on first use per size.  The sizes step by GL_STEP up
 * to GL_LADDER, then by a tenth each (a rule costs O(n^2) to compute, and
 * near contact a geometry takes sizes up to ~800: all multiples of 8
 * cost 0.3 s, the ladder a sixth). */
#define GL_LADDER 80
#define GL_SIZES 64

typedef struct gl_rule {
	int n;
	double *x, *w;
} gl_rule;

typedef struct gl_cache {
	gl_rule t[GL_SIZES];
} gl_cache;

/* The size after n on the ladder. */
static int gl_next_size(int n)
{
	int up = n < GL_LADDER ? n + GL_STEP : n + n / 10;

	up = (up + GL_STEP - 1) / GL_STEP * GL_STEP;
	return up < GL_MAX ? up : GL_MAX;
}

/* The smallest rule of at least n nodes (GL_MAX's for more). */
static const gl_rule *gl_table(gl_cache *c, int n)
{
	int i = 0, size = GL_STEP;
	gl_rule *r;

	while (size < n && size < GL_MAX && i < GL_SIZES - 1) {
		size = gl_next_size(size);
		i++;
	}
	r = &c->t[i];
	if (!r->x) {
		r->n = size;
		r->x = malloc(sizeof(double) * r->n);
		r->w = malloc(sizeof(double) * r->n);
		if (!r->x || !r->w || mob_quad_gauss_legendre(r->n, r->x, r->w)) {
			free(r->x);
			free(r->w);
			r->x = r->w = NULL;
			return NULL;
		}
	}
	return r;
}

static void gl_cache_free(gl_cache *c)
{
	for (int i = 0; i < GL_SIZES; i++) {
		free(c->t[i].x);
		free(c->t[i].w);
	}
}

/* The products below are of finite numbers: without C's checks for
 * infinities in complex products (__muldc3), the projections cost half. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC push_options
#pragma GCC optimize("cx-limited-range")
#endif

/* The projections A_kj(q) of every basis function at one q (exact.h):
 * the azimuthal integral in Bessel functions, the polar one by
 * Gauss-Legendre in c = cos(theta). */
static int project(mob_exact_geom *g, gl_cache *gc, int n, double *P,
		   double *dP, double complex *buf)
{
	double q = g->q[n], h = g->h;
	int nc = g->refined ? g->L + (int)ceil(1.8 * q) + 40
			    : g->L + (int)ceil(1.2 * q) + 24;
	const gl_rule *t = gl_table(gc, nc);
	double complex *out[NKERN];
	int T = types(g->m);

	if (!t)
		return GSL_ENOMEM;
	for (int k = 0; k < NKERN; k++) {
		out[k] = buf + (size_t)k * g->nb;
		memset(out[k], 0, sizeof(double complex) * g->nb);
	}
	for (int i = 0; i < t->n; i++) {
		double c, w, s, z, e, qs, J0, J1, J2;
		double complex I0, Ic, Is;

		c = t->x[i];
		w = t->w[i];
		/* e^{-q(1 + c)} below 1e-19 of the sphere's bottom: nothing */
		if (q * (1 + c) > 44)
			continue;
		s = sqrt((1 - c) * (1 + c));
		z = h + c;
		e = w * exp(-q * z);
		if (e == 0)
			continue;
		qs = q * s;
		J0 = gsl_sf_bessel_J0(qs);
		J1 = gsl_sf_bessel_J1(qs);
		/* the recurrence loses ~1/qs^2 ulp of J0 below 1: absolute
		 * errors there stay at the rounding of J0 */
		J2 = qs > 1 ? 2 * J1 / qs - J0 : gsl_sf_bessel_Jn(2, qs);
		/* int e^{-i qs cos phi} e^{i m phi} {1, cos phi, sin phi} dphi */
		if (g->m == 0) {
			I0 = 2 * M_PI * J0;
			Ic = -2 * M_PI * I * J1;
			Is = 0;
		} else {
			I0 = -2 * M_PI * I * J1;
			Ic = M_PI * (J0 - J2);
			Is = I * M_PI * (J0 + J2);
		}
		legendre(g->L, c, P, dP);
		for (int l = 1; l <= g->L; l++)
			for (int ty = 0; ty < T; ty++) {
				int j = T * (l - 1) + ty;
				double complex a, b, f, X, Y, Z, hor;

				basis_amp(g->m, l, ty, c, s, P, dP, &a, &b, &f);
				hor = a * s + b * c;
				X = hor * Ic - f * Is;
				Y = hor * Is + f * Ic;
				Z = (a * c - b * s) * I0;
				out[K_AREA][j] += e * ((1 - q * z) * X + I * q * z * Z);
				out[K_BEND][j] += e * (I * q * z * X + (1 + q * z) * Z);
				out[K_SHEAR][j] += e * Y;
			}
	}
	for (int k = 0; k < NKERN; k++) {
		double *a = g->a[k] + (size_t)n * g->nb;
		double *tail = g->tail[k] + (size_t)n * g->nb, top = 0;

		/* the other part is zero by imag_part's phases */
		for (int j = 0; j < g->nb; j++)
			a[j] = is_imag(g, k, j) ? cimag(out[k][j]) : creal(out[k][j]);
		for (int j = g->nb - 1; j >= 0; j--)
			tail[j] = top = fmax(top, fabs(a[j]));
	}
	return GSL_SUCCESS;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

/* The geometry with the fast quadratures or, refined, with the
 * reference's: step 2/3 of it in ln q (no node shared but the first),
 * q from a tenth as low to 1.4 times as high, 1.5 times the Gauss nodes. */
static int geom_build(double h, mob_dir dir, int L, int refined,
		      mob_exact_geom **out)
{
	mob_exact_geom *g;
	gl_cache gc = { 0 };
	double q0, qmax, *P, *dP;
	double complex *buf;
	int status = GSL_SUCCESS;

	*out = NULL;
	if (!(h >= MOB_EXACT_H_MIN * (1 - 4 * MOB_EPS) && h <= MOB_EXACT_H_MAX)
	    || L < 1 || L > 400)
		return GSL_EDOM;
	g = calloc(1, sizeof *g);
	if (!g)
		return GSL_ENOMEM;
	g->h = h;
	g->m = dir == MOB_PAR ? 1 : 0;
	g->L = L;
	g->nb = types(g->m) * L;
	g->refined = refined;
	g->ht = 2 * M_PI * strip_width(h) / (refined ? 51 : 34);
	q0 = (refined ? Q0 / 10 : Q0) / (h + 1);
	qmax = (refined ? 42 : 30) / (h - 1);
	g->nq = (int)ceil(log(qmax / q0) / g->ht) + 1;
	g->q = malloc(sizeof(double) * g->nq);
	P = malloc(sizeof(double) * (L + 1));
	dP = malloc(sizeof(double) * (L + 1));
	buf = malloc(sizeof(double complex) * NKERN * g->nb);
	for (int k = 0; k < NKERN; k++) {
		g->a[k] = malloc(sizeof(double) * g->nq * g->nb);
		g->tail[k] = malloc(sizeof(double) * g->nq * g->nb);
		if (!g->a[k] || !g->tail[k])
			status = GSL_ENOMEM;
	}
	if (!g->q || !P || !dP || !buf)
		status = GSL_ENOMEM;
	for (int n = 0; n < g->nq && !status; n++) {
		g->q[n] = q0 * exp(n * g->ht);
		status = project(g, &gc, n, P, dP, buf);
	}
	gl_cache_free(&gc);
	free(P);
	free(dP);
	free(buf);
	if (status) {
		mob_exact_geom_free(g);
		return status;
	}
	*out = g;
	return GSL_SUCCESS;
}

int mob_exact_geom_new(double h, mob_dir dir, int L, mob_exact_geom **out)
{
	return geom_build(h, dir, L, 0, out);
}

void mob_exact_geom_free(mob_exact_geom *g)
{
	if (!g)
		return;
	free(g->q);
	for (int k = 0; k < NKERN; k++) {
		free(g->a[k]);
		free(g->tail[k]);
	}
	free(g);
}

void mob_exact_kernels_at(const mob_params *p, double omega,
			  mob_exact_kernels *k)
{
	mob_groups g;

	mob_groups_at(p, omega, 0, &g);
	mob_exact_kernels_of(&g, k);
}

void mob_exact_kernels_of(const mob_groups *g, mob_exact_kernels *k)
{
	k->beta = mob_groups_beta(g);
	k->beta_t = mob_groups_beta_t(g);
	k->beta_b = g->beta_b;
	/* inv_beta_n is 1/inf = 0 without tension; at omega = 0 with it, inf */
	k->inv_beta_n = g->inv_T_t != 0 ? g->inv_beta_n : 0;
	k->area = k->shear = k->bend = 1;
}

void mob_exact_kernels_hard_wall(mob_exact_kernels *k)
{
	*k = (mob_exact_kernels){ .beta = 0, .beta_t = 0, .beta_b = 0,
				  .area = 1, .shear = 1, .bend = 1 };
}

/* A tangential group at omega -> inf (as mob_viscous_group of viscous.h
 * with beta = inf): hard stays hard (beta = 0 or v = inf), the viscous
 * plateau -i/v (v = 1/beta_v), absent without viscosity. */
static double complex high_frequency_group(double beta, double v)
{
	if (beta == 0 || isinf(v))
		return 0;
	return v == 0 ? INFINITY : -I / v;
}

int mob_exact_kernels_high_frequency(const mob_groups *g,
				     mob_exact_kernels *k)
{
	if (mob_groups_power_law(g) && g->ks_exp >= 1)
		return GSL_EUNIMPL;
	k->beta = high_frequency_group(g->beta, g->inv_beta_va);
	k->beta_t = high_frequency_group(g->beta_t, g->inv_beta_vs);
	k->beta_b = g->beta_b == 0 || isinf(g->inv_T_t) ? 0 : INFINITY;
	k->inv_beta_n = 0;
	k->area = k->shear = k->bend = 1;
	return GSL_SUCCESS;
}

/* Which kernels each membrane part of parts.h owns: shear is Skalak
 * shear with area dilatation (K_A and K_T), bending is K_B. */
static const struct part_kernels {
	const char *part;
	int area, shear, bend;
} part_kernels[] = {
	{ "shear", 1, 1, 0 },
	{ "bending", 0, 0, 1 },
};

int mob_exact_kernels_of_part(const mob_groups *g, const char *part,
			      mob_exact_kernels *k)
{
	mob_exact_kernels_of(g, k);
	for (size_t i = 0; i < sizeof part_kernels / sizeof part_kernels[0]; i++)
		if (!strcmp(part_kernels[i].part, part)) {
			k->area = part_kernels[i].area;
			k->shear = part_kernels[i].shear;
			k->bend = part_kernels[i].bend;
			return GSL_SUCCESS;
		}
	return GSL_EDOM;
}

int mob_exact_kernels_select_part(const mob_params *p, const char *part,
				  mob_exact_kernels *k)
{
	mob_groups g;
	mob_exact_kernels kp;
	int status;

	if (!part)
		return GSL_SUCCESS;
	mob_groups_at(p, 1, 0, &g);
	status = mob_exact_kernels_of_part(&g, part, &kp);
	k->area = kp.area;
	k->shear = kp.shear;
	k->bend = kp.bend;
	return status;
}

/* A tangential kernel 2x/(2x + i beta) (K_A, K_T); 0 for an absent one
 * (beta infinite). */
static double complex tangential_kernel(double x, double complex beta)
{
	return !(cabs(beta) < INFINITY) ? 0 : 2 * x / (2 * x + I * beta);
}

/* The normal kernel K_B (exact.h): without tension x^3/(x^3 + i B),
 * B = beta_b^3/8; with it X/(X + i), X = x^3/B + 2x/beta_n, 1 where X is
 * infinite (kb or tension infinite, or omega = 0). */
static double complex normal_kernel(double x, double beta_b,
				    double inv_beta_n)
{
	double B = beta_b / 2, X;

	B = B * B * B;
	if (inv_beta_n == 0)
		return !(B < INFINITY) ? 0 : x * x * x / (x * x * x + I * B);
	X = x * x * x / B + 2 * x * inv_beta_n;
	return isinf(X) ? 1 : X / (X + I);
}

/* K_A, K_B, K_T at x = q h (exact.h); 0 for a dropped or absent kernel,
 * 1 for a hard one. */
static void kernels_at(const mob_exact_kernels *k, double x,
		       double complex K[NKERN])
{
	K[K_AREA] = k->area ? tangential_kernel(x, k->beta) : 0;
	K[K_SHEAR] = k->shear ? tangential_kernel(x, k->beta_t) : 0;
	K[K_BEND] = k->bend ? normal_kernel(x, k->beta_b, k->inv_beta_n) : 0;
}

/* The weights of node n for each kernel, -h_t q K/(8 pi) (area, bending)
 * and -h_t q K/(4 pi) (shear); node 0 carries the whole trapezoid sum
 * below it with the geometry frozen there (exact.h). */
static void node_weights(const mob_exact_geom *g, const mob_exact_kernels *k,
			 int n, double complex w[NKERN])
{
	double complex K[NKERN];
	static const double c[NKERN] = { -1 / (8 * M_PI), -1 / (8 * M_PI),
					  -1 / (4 * M_PI) };

	for (int i = 0; i < NKERN; i++)
		w[i] = 0;
	if (n > 0) {
		kernels_at(k, g->q[n] * g->h, K);
		for (int i = 0; i < NKERN; i++)
			w[i] = c[i] * g->ht * g->q[n] * K[i];
		return;
	}
	for (int j = 0;; j--) {
		double q = g->q[0] * exp(j * g->ht);

		kernels_at(k, q * g->h, K);
		for (int i = 0; i < NKERN; i++)
			w[i] += c[i] * g->ht * q * K[i];
		if (q < 1e-18 * g->q[0])
			break;
	}
}

/* M += the free-space Galerkin blocks (exact.h) of the first nb basis
 * functions (degrees up to nb/T; M nb x nb, row major). */
static void add_free_space(const mob_exact_geom *g, int nb, double complex *M)
{
	int T = types(g->m);

	for (int l = 1; l <= nb / T; l++) {
		double L1 = l * (l + 1.0), rt = sqrt(L1);
		double den = (2 * l - 1.0) * (2 * l + 1) * (2 * l + 3);
		int j = T * (l - 1);

		M[j * nb + j] += 2 * L1 / den;
		M[j * nb + j + 1] += 3 * rt / den;
		M[(j + 1) * nb + j] += 3 * rt / den;
		M[(j + 1) * nb + j + 1] += (2 * L1 + 3) / den;
		if (T == 3)
			M[(j + 2) * nb + j + 2] += 1 / (2 * l + 1.0);
	}
}

/* The q-sums of each kernel at one frequency, S_k = sum_n w_kn a_n a_n^T
 * over the real amplitudes (imag_part): its real and imaginary parts are
 * real symmetric, so only their upper triangles are summed (packed by
 * rows, tri_row), a quarter of the work of the complex products.  One
 * block holds them all. */
typedef struct kernel_sums {
	double *mem;
	double *re[NKERN], *im[NKERN];	/* NULL: a kernel no set needs */
} kernel_sums;

/* The offset of row i of a packed upper triangle of order nb. */
static size_t tri_row(int nb, int i)
{
	return (size_t)i * (2 * nb - i + 1) / 2;
}

/* GCC vectorizes these loops at -O3 only; they are most of the time of
 * a frequency (the q-sums and the factorisation).  Where the toolchain
 * can pick a function's variant at load time (ifunc), an AVX2 one as
 * well: twice the width. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
	defined(__linux__)
#define MOB_HOT_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define MOB_HOT_LOOP
#endif
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC push_options
#pragma GCC optimize("O3")
#endif

/* re, im += sum_b w_b a_b a_b^T over a batch of BATCH nodes (upper
 * triangles of order nb, the leading len rows and columns): the triangle
 * (~170 kB a kernel near contact, beyond the first cache) is read and
 * written once per batch. */
#define BATCH 4

MOB_HOT_LOOP static void add_outer_batch(int nb, int len,
					 const double complex w[BATCH],
					 const double *const a[BATCH],
					 double *restrict re, double *restrict im)
{
	const double *restrict a0 = a[0], *restrict a1 = a[1];
	const double *restrict a2 = a[2], *restrict a3 = a[3];

	for (int i = 0; i < len; i++) {
		double r0 = creal(w[0]) * a0[i], i0 = cimag(w[0]) * a0[i];
		double r1 = creal(w[1]) * a1[i], i1 = cimag(w[1]) * a1[i];
		double r2 = creal(w[2]) * a2[i], i2 = cimag(w[2]) * a2[i];
		double r3 = creal(w[3]) * a3[i], i3 = cimag(w[3]) * a3[i];
		double *restrict r = re + tri_row(nb, i) - i;
		double *restrict m = im + tri_row(nb, i) - i;

		for (int j = i; j < len; j++) {
			r[j] += r0 * a0[j] + r1 * a1[j] + r2 * a2[j] + r3 * a3[j];
			m[j] += i0 * a0[j] + i1 * a1[j] + i2 * a2[j] + i3 * a3[j];
		}
	}
}

/* row += a x, in real arithmetic: a complex product in C checks for
 * infinities (__muldc3) and would cost most of the solve. */
MOB_HOT_LOOP static void add_scaled_row(double complex *restrict row, double complex a,
			   const double complex *restrict x, int n)
{
	double ar = creal(a), ai = cimag(a);
	double *restrict r = (double *)row;
	const double *restrict v = (const double *)x;

	for (int j = 0; j < n; j++) {
		double xr = v[2 * j], xi = v[2 * j + 1];

		r[2 * j] += ar * xr - ai * xi;
		r[2 * j + 1] += ar * xi + ai * xr;
	}
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

/* Each entry a node adds below DROP is left out (the entries of M are of
 * order 0.1 down to 1/(4L): D's; a few hundred nodes leave out 1e-15 at
 * most). */
#define DROP 1e-18

/* How many leading basis functions node n of kernel k brings at weight
 * |w| = wabs: the entries (i, j) with i or j >= len add at most
 * wabs tail_len tail_0 < DROP each.  At small q the degrees beyond a few
 * are far below that (the projection of degree l grows like q^(l-1)),
 * so most nodes cost a small triangle; 0 skips the node. */
static int node_length(const mob_exact_geom *g, int k, int n, double wabs)
{
	const double *t = g->tail[k] + (size_t)n * g->nb;
	int lo = 0, hi = g->nb;	/* t[hi] < lim (t[nb] = 0); t[lo - 1] >= lim */

	if (!(wabs * t[0] * t[0] >= DROP))
		return 0;
	double lim = DROP / (wabs * t[0]);

	while (lo < hi) {	/* t is non-increasing */
		int mid = (lo + hi) / 2;

		if (t[mid] < lim)
			hi = mid;
		else
			lo = mid + 1;
	}
	return lo;
}

/* S_k of one kernel over the nodes, each to its node_length, in
 * batches (the last one filled with zero weights). */
static void sum_kernel(const mob_exact_geom *g, const double complex *w,
		       int k, double *re, double *im)
{
	int nb = g->nb, nbatch = 0, len_max = 0;
	double complex wb[BATCH];
	const double *ab[BATCH];

	for (int n = 0; n <= g->nq; n++) {
		int len = n < g->nq ? node_length(g, k, n, cabs(w[n * NKERN + k]))
				    : 0;

		if (len > 0) {
			wb[nbatch] = w[n * NKERN + k];
			ab[nbatch++] = g->a[k] + (size_t)n * nb;
			len_max = len > len_max ? len : len_max;
		}
		if (nbatch == BATCH || (n == g->nq && nbatch > 0)) {
			for (int b = nbatch; b < BATCH; b++) {
				wb[b] = 0;
				ab[b] = ab[0];
			}
			add_outer_batch(nb, len_max, wb, ab, re, im);
			nbatch = len_max = 0;
		}
	}
}

/* The sums of the kernels flagged in need[] (the node weights computed
 * once for all of them). */
static int kernel_sums_build(const mob_exact_geom *g, const mob_exact_kernels *k,
			     const int need[NKERN], kernel_sums *s)
{
	size_t nt = tri_row(g->nb, g->nb);
	double complex *w = malloc(sizeof *w * NKERN * g->nq);

	s->mem = calloc(2 * NKERN * nt, sizeof(double));
	if (!w || !s->mem) {
		free(w);
		free(s->mem);
		return GSL_ENOMEM;
	}
	for (int kk = 0; kk < NKERN; kk++) {
		s->re[kk] = need[kk] ? s->mem + 2 * kk * nt : NULL;
		s->im[kk] = need[kk] ? s->mem + (2 * kk + 1) * nt : NULL;
	}
	for (int n = 0; n < g->nq; n++)
		node_weights(g, k, n, w + n * NKERN);
	for (int kk = 0; kk < NKERN; kk++)
		if (need[kk])
			sum_kernel(g, w, kk, s->re[kk], s->im[kk]);
	free(w);
	return GSL_SUCCESS;
}

static void kernel_sums_free(kernel_sums *s)
{
	free(s->mem);
}

/* M += the reflection of the kernels flagged in use[] over the first nb
 * basis functions: E_ij = i^(p_j - p_i) S_ij, p the phases of imag_part
 * (conj(A_i) A_j = i^(p_j - p_i) a_i a_j). */
static void add_reflection(const mob_exact_geom *g, const kernel_sums *s,
			   const int use[NKERN], int nb, double complex *M)
{
	for (int k = 0; k < NKERN; k++) {
		if (!use[k])
			continue;
		for (int i = 0; i < nb; i++)
			for (int j = 0; j < nb; j++) {
				size_t e = i <= j ? tri_row(g->nb, i) + j - i
						  : tri_row(g->nb, j) + i - j;
				double re = s->re[k][e], im = s->im[k][e];
				double *out = (double *)&M[(size_t)i * nb + j];
				int d = is_imag(g, k, j) - is_imag(g, k, i);

				if (d == 0) {
					out[0] += re;
					out[1] += im;
				} else if (d > 0) {	/* times i */
					out[0] -= im;
					out[1] += re;
				} else {		/* times -i */
					out[0] += im;
					out[1] -= re;
				}
			}
	}
}

/* The kernels a selection uses, by index. */
static void kernels_used(const mob_exact_kernels *sel, int use[NKERN])
{
	use[K_AREA] = sel->area;
	use[K_BEND] = sel->bend;
	use[K_SHEAR] = sel->shear;
}

static double abs1(double complex z)
{
	return fabs(creal(z)) + fabs(cimag(z));
}

/* LU of M (n x n, row major, in place) with partial pivoting in two
 * blocks: columns j < nlo take their pivot among rows < nlo only.  The
 * leading nlo x nlo factors are then those of the leading block (the
 * truncation L - DL, solved by lu_solve_leading without a second
 * factorisation), and the rest is the LU of its Schur complement.  The
 * leading block is the Galerkin matrix of a smaller basis, regular like
 * the whole. */
static int lu_two_blocks(double complex *M, int n, int nlo, int *piv)
{
	for (int j = 0; j < n; j++) {
		int end = j < nlo ? nlo : n, p = j;
		double complex *rj = M + (size_t)j * n, inv;

		for (int i = j + 1; i < end; i++)
			if (abs1(M[(size_t)i * n + j]) > abs1(M[(size_t)p * n + j]))
				p = i;
		if (M[(size_t)p * n + j] == 0)
			return GSL_ESING;
		piv[j] = p;
		if (p != j)
			for (int c = 0; c < n; c++) {
				double complex t = rj[c];

				rj[c] = M[(size_t)p * n + c];
				M[(size_t)p * n + c] = t;
			}
		inv = 1 / rj[j];
		for (int i = j + 1; i < n; i++) {
			double complex *ri = M + (size_t)i * n;
			double complex l = ri[j] * inv;

			ri[j] = l;
			add_scaled_row(ri + j + 1, -l, rj + j + 1, n - j - 1);
		}
	}
	return GSL_SUCCESS;
}

/* b = M^-1 b for the leading nsub x nsub block (nsub = nlo or n of
 * lu_two_blocks; b of length nsub). */
static void lu_solve_leading(const double complex *M, int n, const int *piv,
			     int nsub, double complex *b)
{
	for (int j = 0; j < nsub; j++)
		if (piv[j] != j) {
			double complex t = b[j];

			b[j] = b[piv[j]];
			b[piv[j]] = t;
		}
	for (int i = 1; i < nsub; i++) {
		const double complex *ri = M + (size_t)i * n;
		double complex sum = b[i];

		for (int j = 0; j < i; j++)
			sum -= ri[j] * b[j];
		b[i] = sum;
	}
	for (int i = nsub - 1; i >= 0; i--) {
		const double complex *ri = M + (size_t)i * n;
		double complex sum = b[i];

		for (int j = i + 1; j < nsub; j++)
			sum -= ri[j] * b[j];
		b[i] = sum / ri[i];
	}
}

/* The fast path's factorisation.  With the toroidal columns negated
 * (S = diag(1, 1, -1) per degree for m = 1; nothing for m = 0), A = M S
 * is complex symmetric: the single layer is block diagonal per degree,
 * and conj(A_ki) A_kj i^(p_j - p_i) of each kernel (add_reflection) is
 * symmetric up to the toroidal-against-others sign, the mirror y -> -y
 * taking m = 1 to m = -1 (checked to the last bit when this was written).
 * A = L diag(d) L^T without pivoting, half the work of the pivoted LU:
 * for m = 0, Re A = Re M is positive definite (passivity: the power
 * Re(c^H M c) > 0 of every traction c, and real basis functions), for
 * m = 1 quasi-definite (the negated toroidal block): elimination
 * without pivoting has bounded growth for the first, and for the second
 * while its diagonal blocks are well conditioned (the single layer's
 * are), which test_exact's test_fast_matches_reference checks against
 * the pivoted LU over the kernels' range (beta, beta_b from 1e-6 to 1e6,
 * viscous groups, h = 1.1 and 3).  The leading nlo x nlo factors are
 * those of the truncation L - DL, as lu_two_blocks' are.  The reference
 * route keeps the pivoted LU, a check of this one (verify, bench). */
static double column_sign(const mob_exact_geom *g, int j)
{
	return types(g->m) == 3 && j % 3 == 2 ? -1 : 1;
}

/* L D L^T of A in the upper triangle of M (n x n, row major, in place;
 * the strict lower triangle is not read): d on the diagonal, L_ij in
 * M[j][i] (i > j).  A_ij = M_ij s_j on entry. */
static int ldl_symmetric(const mob_exact_geom *g, double complex *M, int n)
{
	for (int i = 0; i < n; i++)
		for (int j = i; j < n; j++)
			M[(size_t)i * n + j] *= column_sign(g, j);
	for (int j = 0; j < n; j++) {
		double complex *rj = M + (size_t)j * n, inv;

		if (!(abs1(rj[j]) > 0) || !isfinite(abs1(rj[j])))
			return GSL_ESING;
		inv = 1 / rj[j];
		for (int i = j + 1; i < n; i++)
			add_scaled_row(M + (size_t)i * n + i, -rj[i] * inv, rj + i,
				       n - i);
		for (int i = j + 1; i < n; i++)
			rj[i] *= inv;
	}
	return GSL_SUCCESS;
}

/* b = M^-1 b for the leading nsub x nsub block of ldl_symmetric's
 * factors (b of length nsub): A y = b, then x = S y. */
static void ldl_solve_leading(const mob_exact_geom *g, const double complex *M,
			      int n, int nsub, double complex *b)
{
	for (int j = 0; j < nsub; j++) {	/* L y = b, by columns */
		const double complex *rj = M + (size_t)j * n;

		add_scaled_row(b + j + 1, -b[j], rj + j + 1, nsub - j - 1);
	}
	for (int i = nsub - 1; i >= 0; i--) {	/* D L^T x = y */
		const double complex *ri = M + (size_t)i * n;
		double complex sum = b[i] / ri[i];

		for (int j = i + 1; j < nsub; j++)
			sum -= ri[j] * b[j];
		b[i] = sum;
	}
	for (int j = 0; j < nsub; j++)
		b[j] *= column_sign(g, j);
}

/* The rigid modes' coefficients: translation U = x^ + i y^ (par) or z^
 * (perp), Y r^ + r grad Y of Y = P_1^m e^{i m phi}; rotation
 * Omega = x^ + i y^, -r^ x r grad Y. */
static void rigid_modes(const mob_exact_geom *g, int nb, double complex *uT,
			double complex *uR)
{
	int T = types(g->m);
	double N = g->m == 0 ? sqrt(3 / (4 * M_PI)) : sqrt(3 / (8 * M_PI));

	memset(uT, 0, sizeof(double complex) * nb);
	memset(uR, 0, sizeof(double complex) * nb);
	uT[0] = 1 / N;
	uT[1] = sqrt(2.0) / N;
	if (T == 3)
		uR[2] = -sqrt(2.0) / N;
}

/* The rigid modes are eigenvectors of the free-space single layer D of
 * degree 1 (a uniform traction moves the sphere rigidly):
 * D^-1 u_a = c_a u_a, c = 3/2 for translation and 3 for rotation. */
static const double rigid_inverse[2] = { 1.5, 3 };

/* The Galerkin's resistance is Z_ac = kappa u_a^H x_c with (D + E) x_c =
 * u_c, that is Z0_ac - kappa c_a u_a^H E x_c: Stokes' Z0 = diag(6 pi,
 * 8 pi) exactly, and the membrane's part from the rows eu_a = u_a^H E.
 * Delta mu/mu0 = -Delta z/z (z = 6 pi + Delta z, torque-free for par)
 * then keeps its relative accuracy when it is tiny (high frequency: Re
 * Delta mu ~ 1e-13), where mu - 1 would leave only mu's rounding. */
static int delta_mobility_of(const mob_exact_geom *g,
			     double complex *const eu[2],
			     double complex *const x[2], int nsub,
			     double complex *delta)
{
	double complex dZ[2][2], dz;
	double kappa = g->m == 0 ? 1 : 0.5;	/* F = F_c (x^ + i y^) */
	int nmodes = g->m == 0 ? 1 : 2;

	for (int a = 0; a < nmodes; a++)
		for (int c = 0; c < nmodes; c++) {
			double complex sum = 0;

			for (int j = 0; j < nsub; j++)
				sum += eu[a][j] * x[c][j];
			dZ[a][c] = -kappa * rigid_inverse[a] * sum;
		}
	dz = g->m == 0 ? dZ[0][0]
		: dZ[0][0] - dZ[0][1] * dZ[1][0] / (8 * M_PI + dZ[1][1]);
	*delta = -dz / (6 * M_PI + dz);
	return isfinite(creal(*delta)) && isfinite(cimag(*delta)) ? GSL_SUCCESS
								   : GSL_ESING;
}

/* eu_a = u_a^H E (u_a lives on degree 1: E's first rows). */
static void rigid_rows(const mob_exact_geom *g, const double complex *E,
		       double complex *const u[2], double complex *const eu[2])
{
	int nb = g->nb, T = types(g->m);

	for (int a = 0; a < 2; a++) {
		memset(eu[a], 0, sizeof(double complex) * nb);
		for (int i = 0; i < T; i++)
			if (u[a][i] != 0)
				add_scaled_row(eu[a], conj(u[a][i]),
					       E + (size_t)i * nb, nb);
	}
}

/* Delta mu/mu0 at the truncations nlo (delta[0]) and g->nb (delta[1])
 * from one factorisation of D + E (the reference's pivoted LU, the fast
 * path's L D L^T); M holds E (g->nb square) on entry and is
 * overwritten. */
static int solve_truncations(const mob_exact_geom *g, double complex *M,
			     int nlo, double complex delta[2])
{
	int nb = g->nb, sizes[2] = { nlo, nb }, status = GSL_SUCCESS;
	int *piv = malloc(sizeof(int) * nb);
	double complex *u[2], *x[2], *eu[2];

	for (int a = 0; a < 2; a++) {
		u[a] = malloc(sizeof(double complex) * nb);
		x[a] = malloc(sizeof(double complex) * nb);
		eu[a] = malloc(sizeof(double complex) * nb);
		if (!u[a] || !x[a] || !eu[a])
			status = GSL_ENOMEM;
	}
	if (!piv)
		status = GSL_ENOMEM;
	if (!status) {
		rigid_modes(g, nb, u[0], u[1]);
		rigid_rows(g, M, u, eu);
		add_free_space(g, nb, M);
		status = g->refined ? lu_two_blocks(M, nb, nlo, piv)
				    : ldl_symmetric(g, M, nb);
	}
	for (int t = 0; t < 2 && !status; t++) {
		for (int a = 0; a < (g->m == 0 ? 1 : 2); a++) {
			memcpy(x[a], u[a], sizeof(double complex) * sizes[t]);
			if (g->refined)
				lu_solve_leading(M, nb, piv, sizes[t], x[a]);
			else
				ldl_solve_leading(g, M, nb, sizes[t], x[a]);
		}
		status = delta_mobility_of(g, eu, x, sizes[t], &delta[t]);
	}
	free(piv);
	for (int a = 0; a < 2; a++) {
		free(u[a]);
		free(x[a]);
		free(eu[a]);
	}
	return status;
}

/* The reflection matrix E (g->nb square, zeroed on entry) of the
 * kernels of k. */
static int reflection_matrix(const mob_exact_geom *g,
			     const mob_exact_kernels *k, double complex *E)
{
	int use[NKERN], status;
	kernel_sums s;

	kernels_used(k, use);
	status = kernel_sums_build(g, k, use, &s);
	if (status)
		return status;
	add_reflection(g, &s, use, g->nb, E);
	kernel_sums_free(&s);
	return GSL_SUCCESS;
}

int mob_exact_solve(const mob_exact_geom *g, const mob_exact_kernels *k,
		    double complex *mu)
{
	double complex *E = calloc((size_t)g->nb * g->nb, sizeof *E), d[2];
	int status = E ? reflection_matrix(g, k, E) : GSL_ENOMEM;

	if (!status)
		status = solve_truncations(g, E, g->nb, d);
	if (!status)
		*mu = 1 + d[1];
	free(E);
	return status;
}

int mob_exact_first_reflection(const mob_exact_geom *g,
				const mob_exact_kernels *k, double complex *d)
{
	int nb = g->nb;
	double complex *M = calloc((size_t)nb * nb, sizeof *M);
	double complex *u = malloc(sizeof *u * nb), *v = malloc(sizeof *v * nb);
	double complex num = 0;
	double norm = 0;
	int status = M && u && v ? reflection_matrix(g, k, M) : GSL_ENOMEM;

	if (!status) {
		rigid_modes(g, nb, u, v);
		for (int i = 0; i < nb; i++) {
			norm += creal(conj(u[i]) * u[i]);
			for (int j = 0; j < nb; j++)
				num += conj(u[i]) * M[i * nb + j] * u[j];
		}
		*d = 1.5 * num / norm;
	}
	free(M);
	free(u);
	free(v);
	return status;
}

/* Measured against the exact wall (the slowest case): the error of
 * degree L falls like e^{-c L sqrt(h - 1)}; this L gives at most ~3e-9 at
 * L - DL and ~3e-10 at L from h = 1.05 (L = 49) to 1e3 (L = 8; 18 at
 * 1.53). */
int mob_exact_degree(double h)
{
	return (int)fmax(8, ceil(4 + 10 / sqrt(h - 1)));
}

int mob_exact_ctx_init(mob_exact_ctx *c, mob_dir dir, double h)
{
	int L = mob_exact_degree(h), status;

	c->h = h;
	c->dir = dir;
	c->L_lo = L - DL;
	status = mob_exact_geom_new(h, dir, L, &c->g);
	if (status)
		c->g = NULL;
	return status;
}

int mob_exact_ctx_init_reference(mob_exact_ctx *c, mob_dir dir, double h)
{
	int L = mob_exact_degree(h) + 8, status;

	c->h = h;
	c->dir = dir;
	c->L_lo = L - DL;
	status = geom_build(h, dir, L, 1, &c->g);
	if (status)
		c->g = NULL;
	return status;
}

void mob_exact_ctx_free(mob_exact_ctx *c)
{
	mob_exact_geom_free(c->g);
	c->g = NULL;
}

/* Delta mu/mu0 of the reflection E at both truncations, with err (E is
 * overwritten). */
static int delta_of(const mob_exact_ctx *c, double complex *E, mob_cresult *r)
{
	double complex d[2], lo, hi;
	int status = solve_truncations(c->g, E, types(c->g->m) * c->L_lo, d);

	if (status)
		return status;
	lo = d[0];
	hi = d[1];
	/* beyond the truncation, a floor for the quadratures, which err in
	 * the reflection and so in proportion to Delta mu: doubling the
	 * Gauss-Legendre nodes moves the wall's mu by up to 5e-13 near
	 * contact (h = 1.05), the reference's q rule by up to 6e-13 (par:
	 * the geometry frozen below q_0; 2.5e-12 of Delta mu at h = 20); the
	 * floor keeps the margin it had when GSL's tables put 6e-11 there */
	double floor = (c->h < 1.5 ? 1.5e-10 : 1e-10) * cabs(hi) +
		       16 * c->g->nb * MOB_EPS;

	r->val = hi;
	r->err_re = fabs(creal(hi - lo)) + floor;
	r->err_im = fabs(cimag(hi - lo)) + floor;
	return GSL_SUCCESS;
}

int mob_exact_delta_sets_e(const mob_exact_ctx *c, const mob_exact_kernels *k,
			   int n, const mob_exact_kernels *sel, mob_cresult *out)
{
	size_t nn = (size_t)c->g->nb * c->g->nb;
	double complex *E = malloc(sizeof *E * nn);
	int need[NKERN] = { 0 }, status;
	kernel_sums s;

	for (int i = 0; i < n; i++) {
		int use[NKERN];

		kernels_used(&sel[i], use);
		for (int kk = 0; kk < NKERN; kk++)
			need[kk] |= use[kk];
	}
	if (!E)
		return GSL_ENOMEM;
	status = kernel_sums_build(c->g, k, need, &s);
	if (status) {
		free(E);
		return status;
	}
	for (int i = 0; i < n && !status; i++) {
		int use[NKERN];

		kernels_used(&sel[i], use);
		memset(E, 0, sizeof *E * nn);
		add_reflection(c->g, &s, use, c->g->nb, E);
		status = delta_of(c, E, &out[i]);
	}
	kernel_sums_free(&s);
	free(E);
	return status;
}

int mob_exact_delta_e(const mob_exact_ctx *c, const mob_exact_kernels *k,
		      mob_cresult *r)
{
	return mob_exact_delta_sets_e(c, k, 1, k, r);
}

int mob_exact_mobility_e(mob_dir dir, double h, const mob_exact_kernels *k,
			 mob_cresult *r)
{
	mob_exact_ctx c;
	int status = mob_exact_ctx_init(&c, dir, h);

	if (status)
		return status;
	status = mob_exact_delta_e(&c, k, r);
	mob_exact_ctx_free(&c);
	return status;
}

/* For exact_unsteady.c, which projects other plane waves on the same
 * basis. */
void mob_exact_basis_at(int m, int l, int type, double c, double s,
			const double *P, const double *dP, double complex *a,
			double complex *b, double complex *f)
{
	basis_amp(m, l, type, c, s, P, dP, a, b, f);
}

void mob_exact_legendre(int L, double c, double *P, double *dP)
{
	legendre(L, c, P, dP);
}
