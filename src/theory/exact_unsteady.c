/* exact_unsteady.c - the exact finite-size solver with fluid inertia
 * (exact_unsteady.h). */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "exact_unsteady.h"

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

	if (cabs(w) > 0.5)
		return (cexp(w) - 1) / w;
	for (int n = 2; n < 20; n++) {
		t *= w / n;
		s += t;
	}
	return s;
}

void mob_exact_unsteady_basis(const mob_exact_unsteady_wave *w, double z,
			      double complex f[2], double complex df[2])
{
	double q = w->q;
	double complex d = w->r - q;

	f[0] = exp(-q * z);
	f[1] = -z * f[0] * phi1(-d * z);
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
	double a = membrane_coef(k->area, k->beta, 2 * h);
	double s = membrane_coef(k->shear, k->beta_t, 4 * h);
	double bb = k->beta_b, b = membrane_coef(k->bend, bb * bb * bb, 8 * h * h * h);
	double complex r, d, wT, Rm[2][2], inc[2][2][2];
	int status;

	if (!(q > 0) || !(q < INFINITY))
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
