/* exact.c - the exact finite-size self-mobility (exact.h): Galerkin on
 * the sphere with the membrane-reflected Green's function in plane
 * waves. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_sf_bessel.h>
#include "exact.h"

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
	double complex *A[NKERN];	/* A[k][n * nb + j] */
	double *amax[NKERN];	/* max_j |A_kj|^2 at node n */
	int refined;		/* the reference's quadratures (exact.h) */
};

/* Basis functions per degree: radial, gradient (and toroidal for m = 1). */
static int types(int m)
{
	return m == 0 ? 2 : 3;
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

/* Gauss-Legendre tables, allocated on first use per size. */
typedef struct gl_cache {
	gsl_integration_glfixed_table *t[GL_MAX / GL_STEP + 1];
} gl_cache;

static const gsl_integration_glfixed_table *gl_table(gl_cache *c, int n)
{
	int i = (n + GL_STEP - 1) / GL_STEP;

	if (i > GL_MAX / GL_STEP)
		i = GL_MAX / GL_STEP;
	if (!c->t[i])
		c->t[i] = gsl_integration_glfixed_table_alloc(i * GL_STEP);
	return c->t[i];
}

static void gl_cache_free(gl_cache *c)
{
	for (int i = 0; i <= GL_MAX / GL_STEP; i++)
		if (c->t[i])
			gsl_integration_glfixed_table_free(c->t[i]);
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
		   double *dP)
{
	double q = g->q[n], h = g->h;
	int nc = g->refined ? g->L + (int)ceil(1.8 * q) + 40
			    : g->L + (int)ceil(1.2 * q) + 24;
	const gsl_integration_glfixed_table *t = gl_table(gc, nc);
	double complex *out[NKERN];
	int T = types(g->m);

	if (!t)
		return GSL_ENOMEM;
	for (int k = 0; k < NKERN; k++) {
		out[k] = g->A[k] + (size_t)n * g->nb;
		memset(out[k], 0, sizeof(double complex) * g->nb);
	}
	for (size_t i = 0; i < t->n; i++) {
		double c, w, s, z, e, qs, J0, J1, J2;
		double complex I0, Ic, Is;

		gsl_integration_glfixed_point(-1, 1, i, &c, &w, t);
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
		double a = 0;

		for (int j = 0; j < g->nb; j++)
			a = fmax(a, creal(out[k][j] * conj(out[k][j])));
		g->amax[k][n] = a;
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
	gl_cache gc = { { 0 } };
	double q0, qmax, *P, *dP;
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
	for (int k = 0; k < NKERN; k++) {
		g->A[k] = malloc(sizeof(double complex) * g->nq * g->nb);
		g->amax[k] = malloc(sizeof(double) * g->nq);
		if (!g->A[k] || !g->amax[k])
			status = GSL_ENOMEM;
	}
	if (!g->q || !P || !dP)
		status = GSL_ENOMEM;
	for (int n = 0; n < g->nq && !status; n++) {
		g->q[n] = q0 * exp(n * g->ht);
		status = project(g, &gc, n, P, dP);
	}
	gl_cache_free(&gc);
	free(P);
	free(dP);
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
		free(g->A[k]);
		free(g->amax[k]);
	}
	free(g);
}

void mob_exact_kernels_of(const mob_groups *g, mob_exact_kernels *k)
{
	k->beta = g->beta;
	k->beta_t = g->beta_t;
	k->beta_b = g->beta_b;
	k->area = k->shear = k->bend = 1;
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

/* K_A, K_B, K_T at x = q h (exact.h); 0 for a dropped or absent kernel,
 * 1 for a hard one. */
static void kernels_at(const mob_exact_kernels *k, double x,
		       double complex K[NKERN])
{
	double B = k->beta_b / 2;

	B = B * B * B;
	K[K_AREA] = !k->area || !(k->beta < INFINITY) ? 0
		: 2 * x / (2 * x + I * k->beta);
	K[K_SHEAR] = !k->shear || !(k->beta_t < INFINITY) ? 0
		: 2 * x / (2 * x + I * k->beta_t);
	K[K_BEND] = !k->bend || !(B < INFINITY) ? 0
		: x * x * x / (x * x * x + I * B);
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

/* The free-space Galerkin blocks (exact.h) of the first nb basis
 * functions (degrees up to nb/T) into M (nb x nb, row major). */
static void free_space(const mob_exact_geom *g, int nb, double complex *M)
{
	int T = types(g->m);

	for (int l = 1; l <= nb / T; l++) {
		double L1 = l * (l + 1.0), rt = sqrt(L1);
		double den = (2 * l - 1.0) * (2 * l + 1) * (2 * l + 3);
		int j = T * (l - 1);

		M[j * nb + j] = 2 * L1 / den;
		M[j * nb + j + 1] = M[(j + 1) * nb + j] = 3 * rt / den;
		M[(j + 1) * nb + j + 1] = (2 * L1 + 3) / den;
		if (T == 3)
			M[(j + 2) * nb + j + 2] = 1 / (2 * l + 1.0);
	}
}

/* row += a x, in real arithmetic: a complex product in C checks for
 * infinities (__muldc3) and would cost most of the solve. */
static void add_scaled_row(double complex *row, double complex a,
			   const double complex *x, int n)
{
	double ar = creal(a), ai = cimag(a);
	double *r = (double *)row;
	const double *v = (const double *)x;

	for (int j = 0; j < n; j++) {
		double xr = v[2 * j], xi = v[2 * j + 1];

		r[2 * j] += ar * xr - ai * xi;
		r[2 * j + 1] += ar * xi + ai * xr;
	}
}

/* M += sum over nodes and kernels of w conj(A_i) A_j, leaving out the
 * nodes whose whole contribution is below 1e-18 (the entries of M are of
 * order 0.1: D's). */
static void add_reflection_of(const mob_exact_geom *g,
			      const mob_exact_kernels *k, int only, int nb,
			      double complex *M)
{
	for (int n = 0; n < g->nq; n++) {
		double complex w[NKERN];

		node_weights(g, k, n, w);
		for (int kk = 0; kk < NKERN; kk++) {
			const double complex *A = g->A[kk] + (size_t)n * g->nb;

			if (only >= 0 && kk != only)
				continue;
			if (cabs(w[kk]) * g->amax[kk][n] < 1e-18)
				continue;
			for (int i = 0; i < nb; i++)
				add_scaled_row(M + (size_t)i * nb, w[kk] * conj(A[i]),
					       A, nb);
		}
	}
}

/* Every kernel of k (only < 0 above). */
static void add_reflection(const mob_exact_geom *g, const mob_exact_kernels *k,
			   int nb, double complex *M)
{
	add_reflection_of(g, k, -1, nb, M);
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

/* mu/mu0 with the first nb basis functions of g and the reflection
 * matrix E (g->nb x g->nb, row major: its leading block). */
static int solve_block(const mob_exact_geom *g, const double complex *E,
		       int nb, double complex *mu)
{
	int s, status;
	gsl_matrix_complex *M = gsl_matrix_complex_calloc(nb, nb);
	gsl_vector_complex *b = gsl_vector_complex_alloc(nb);
	gsl_vector_complex *x[2] = { gsl_vector_complex_alloc(nb),
				     gsl_vector_complex_alloc(nb) };
	gsl_permutation *p = gsl_permutation_alloc(nb);
	double complex *u[2], Z[2][2];
	double kappa = g->m == 0 ? 1 : 0.5;	/* F = F_c (x^ + i y^) */
	int nmodes = g->m == 0 ? 1 : 2;

	u[0] = malloc(sizeof(double complex) * nb);
	u[1] = malloc(sizeof(double complex) * nb);
	if (!M || !b || !x[0] || !x[1] || !p || !u[0] || !u[1]) {
		status = GSL_ENOMEM;
		goto out;
	}
	free_space(g, nb, (double complex *)M->data);
	for (int i = 0; i < nb; i++)
		for (int j = 0; j < nb; j++)
			((double complex *)M->data)[i * nb + j] +=
				E[(size_t)i * g->nb + j];
	rigid_modes(g, nb, u[0], u[1]);
	status = gsl_linalg_complex_LU_decomp(M, p, &s);
	for (int a = 0; a < nmodes && !status; a++) {
		memcpy(b->data, u[a], sizeof(double complex) * nb);
		status = gsl_linalg_complex_LU_solve(M, p, b, x[a]);
	}
	for (int a = 0; a < nmodes && !status; a++)
		for (int c = 0; c < nmodes; c++) {
			const double complex *f = (const double complex *)x[c]->data;
			double complex sum = 0;

			for (int i = 0; i < nb; i++)
				sum += conj(u[a][i]) * f[i];
			Z[a][c] = kappa * sum;
		}
	if (!status) {
		double complex z = g->m == 0 ? Z[0][0]
			: Z[0][0] - Z[0][1] * Z[1][0] / Z[1][1];

		*mu = 6 * M_PI / z;
		if (!isfinite(creal(*mu)) || !isfinite(cimag(*mu)))
			status = GSL_ESING;
	}
out:
	gsl_matrix_complex_free(M);
	gsl_vector_complex_free(b);
	gsl_vector_complex_free(x[0]);
	gsl_vector_complex_free(x[1]);
	gsl_permutation_free(p);
	free(u[0]);
	free(u[1]);
	return status;
}

int mob_exact_solve(const mob_exact_geom *g, const mob_exact_kernels *k,
		    double complex *mu)
{
	double complex *E = calloc((size_t)g->nb * g->nb, sizeof *E);
	int status;

	if (!E)
		return GSL_ENOMEM;
	add_reflection(g, k, g->nb, E);
	status = solve_block(g, E, g->nb, mu);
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

	if (!M || !u || !v) {
		free(M);
		free(u);
		free(v);
		return GSL_ENOMEM;
	}
	add_reflection(g, k, nb, M);
	rigid_modes(g, nb, u, v);
	for (int i = 0; i < nb; i++) {
		norm += creal(conj(u[i]) * u[i]);
		for (int j = 0; j < nb; j++)
			num += conj(u[i]) * M[i * nb + j] * u[j];
	}
	*d = 1.5 * num / norm;
	free(M);
	free(u);
	free(v);
	return GSL_SUCCESS;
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

/* Delta mu/mu0 of the reflection E at both truncations, with err. */
static int delta_of(const mob_exact_ctx *c, const double complex *E,
		    mob_cresult *r)
{
	double complex lo, hi;
	int status = solve_block(c->g, E, types(c->g->m) * c->L_lo, &lo);

	if (!status)
		status = solve_block(c->g, E, c->g->nb, &hi);
	if (status)
		return status;
	/* beyond the truncation, a floor for the quadratures, which err in
	 * the reflection and so in proportion to Delta mu: doubling the
	 * Gauss-Legendre nodes moves the wall's mu by up to 6e-11 near
	 * contact (h = 1.1, L = 50; Delta mu = -0.91), 2e-11 from h = 1.5 on */
	double floor = (c->h < 1.5 ? 1.5e-10 : 1e-10) * cabs(hi - 1) +
		       16 * c->g->nb * MOB_EPS;

	r->val = hi - 1;
	r->err_re = fabs(creal(hi - lo)) + floor;
	r->err_im = fabs(cimag(hi - lo)) + floor;
	return GSL_SUCCESS;
}

int mob_exact_delta_sets_e(const mob_exact_ctx *c, const mob_exact_kernels *k,
			   int n, const mob_exact_kernels *sel, mob_cresult *out)
{
	size_t nn = (size_t)c->g->nb * c->g->nb;
	double complex *E[NKERN + 1];
	int status = GSL_SUCCESS;

	for (int kk = 0; kk <= NKERN; kk++)
		E[kk] = calloc(nn, sizeof(double complex));
	for (int kk = 0; kk <= NKERN; kk++)
		if (!E[kk])
			status = GSL_ENOMEM;
	for (int kk = 0; kk < NKERN && !status; kk++)
		add_reflection_of(c->g, k, kk, c->g->nb, E[kk]);
	for (int i = 0; i < n && !status; i++) {
		int use[NKERN];

		use[K_AREA] = sel[i].area;
		use[K_BEND] = sel[i].bend;
		use[K_SHEAR] = sel[i].shear;
		for (size_t e = 0; e < nn; e++) {
			double complex sum = 0;

			for (int kk = 0; kk < NKERN; kk++)
				if (use[kk])
					sum += E[kk][e];
			E[NKERN][e] = sum;
		}
		status = delta_of(c, E[NKERN], &out[i]);
	}
	for (int kk = 0; kk <= NKERN; kk++)
		free(E[kk]);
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
