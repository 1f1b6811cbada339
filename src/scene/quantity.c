/* quantity.c - the quantity table (quantity.h) and the row of each. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "derived.h"
#include "friction.h"
#include "quantity.h"
#include "refrows.h"

static double omega_of(const mob_params *p, mob_xaxis axis, double x)
{
	switch (axis) {
	case MOB_AX_OMEGA: return x;
	case MOB_AX_BETA: return mob_omega_from_beta(p, x);
	case MOB_AX_BETAB: return mob_omega_from_beta_b(p, x);
	default: return 2 * M_PI * x;
	}
}

/* ---- rows ---------------------------------------------------------------- */

static int mobility_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_mobility m;
	int status = mob_model_mobility(p, rq->dir, omega, rq->model, &m);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = m.beta;
	row[3] = m.beta_b;
	row[4] = m.sigma;
	row[5] = creal(m.shear.val);
	row[6] = cimag(m.shear.val);
	row[7] = creal(m.bending.val);
	row[8] = cimag(m.bending.val);
	row[9] = creal(m.total.val);
	row[10] = cimag(m.total.val);
	row[11] = creal(m.bulk);
	row[12] = cimag(m.bulk);
	row[13] = fmax(m.total.err_re, m.total.err_im);
	row[14] = m.beta_t;
	return GSL_SUCCESS;
}

static int msd_row(const mob_params *p, const mob_request *rq, double t,
		   double *row)
{
	mob_msd m;
	int status = mob_model_msd(p, rq->dir, t, rq->bending, rq->model, &m);

	if (status)
		return status;
	row[0] = t;
	row[1] = m.msd;
	row[2] = m.delta.val;
	row[3] = m.alpha.val;
	row[4] = m.msd_bulk;
	row[5] = m.msd_wall;
	row[6] = m.err;
	return GSL_SUCCESS;
}

static int vacf_row(const mob_params *p, const mob_request *rq, double t,
		    double *row)
{
	mob_vacf v;
	int status = mob_model_vacf(p, rq->dir, t, rq->bending, &v);

	if (status)
		return status;
	row[0] = t;
	row[1] = v.phi.val;
	row[2] = v.scaled;
	row[3] = v.phi.err;
	row[4] = v.scaled_shear;
	row[5] = v.scaled_bending;
	return GSL_SUCCESS;
}

static int psd_row(const mob_params *p, const mob_request *rq, double x,
		   double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_psd s;
	int status = mob_model_psd(p, rq->dir, omega, rq->K, rq->model, &s);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = s.psd.val;
	row[2] = s.psd_bulk;
	row[3] = s.psd_wall;
	row[4] = s.psd.err;
	return GSL_SUCCESS;
}

static int td_row(const mob_params *p, const mob_request *rq, double x,
		  double *row)
{
	mob_td_result r;
	int status = mob_derived_td(p, rq->dir, rq->bending, rq->model, &r);

	(void)x;
	if (status)
		return status;
	row[0] = r.td.val;
	row[1] = r.td_bulk;
	row[2] = r.ratio;
	row[3] = r.td.err;
	return GSL_SUCCESS;
}

static int minalpha_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	mob_minalpha r;
	int status = mob_derived_minalpha(p, rq->dir, rq->bending, rq->model,
					  &r);

	(void)x;
	if (status)
		return status;
	row[0] = r.alpha.val;
	row[1] = r.t;
	row[2] = r.alpha.err;
	return GSL_SUCCESS;
}

static int friction_row(const mob_params *p, const mob_request *rq, double x,
			double *row)
{
	double omega = omega_of(p, rq->axis, x);
	mob_friction fr;
	int status = mob_friction_at(p, rq->dir, omega, rq->model, &fr);

	if (status)
		return status;
	row[0] = omega / (2 * M_PI);
	row[1] = omega;
	row[2] = creal(fr.gamma.val);
	row[3] = cimag(fr.gamma.val);
	row[4] = fr.wall;
	row[5] = fmax(fr.gamma.err_re, fr.gamma.err_im);
	return GSL_SUCCESS;
}

/* ---- the table ----------------------------------------------------------- */

static const mob_axis_key freq_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY, "f (Hz)" },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ, "\\omega (rad/s)" },
	{ "beta", MOB_AX_BETA, MOB_DIM_NONE, "\\beta" },
	{ "betab", MOB_AX_BETAB, MOB_DIM_NONE, "\\beta_b" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key psd_axes[] = {
	{ "f", MOB_AX_F, MOB_DIM_FREQUENCY, "f (Hz)" },
	{ "omega", MOB_AX_OMEGA, MOB_DIM_ANGFREQ, "\\omega (rad/s)" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key time_axes[] = {
	{ "t", MOB_AX_T, MOB_DIM_TIME, "t (s)" },
	{ NULL, 0, 0, NULL }
};
static const mob_axis_key no_axes[] = { { NULL, 0, 0, NULL } };

#define PAR_MU "\\Delta\\mu_\\parallel/\\mu_0"
#define PERP_MU "\\Delta\\mu_\\perp/\\mu_0"
#define MSD_PAR "\\langle x^2\\rangle{} (m^2)"
#define MSD_PERP "\\langle z^2\\rangle{} (m^2)"
#define SCALED_VACF "-\\phi T_s/D_0"
#define PSD "S(\\omega) (m^2 s)"
#define TD "T_D (s)"
#define MIN_ALPHA "min \\alpha"

/* Columns every frequency or time table shares. */
#define COL_F { "f", "Hz", "f (Hz)", NULL, 1 }
#define COL_OMEGA { "omega", "rad/s", "\\omega (rad/s)", NULL, 1 }
#define COL_T { "t", "s", "t (s)", NULL, 1 }
#define COL_END { NULL, NULL, NULL, NULL, 0 }

static const mob_column mobility_cols[] = {
	COL_F, COL_OMEGA,
	{ "beta", "1", "\\beta", NULL, 1 },
	{ "betab", "1", "\\beta_b", NULL, 1 },
	{ "sigma", "1", "\\sigma", NULL, 1 },
	{ "shear.re", "1", "Re \\Delta\\mu_{\\parallel,s}/\\mu_0",
	  "Re \\Delta\\mu_{\\perp,s}/\\mu_0", 0 },
	{ "shear.im", "1", "Im \\Delta\\mu_{\\parallel,s}/\\mu_0",
	  "Im \\Delta\\mu_{\\perp,s}/\\mu_0", 0 },
	{ "bending.re", "1", "Re \\Delta\\mu_{\\parallel,b}/\\mu_0",
	  "Re \\Delta\\mu_{\\perp,b}/\\mu_0", 0 },
	{ "bending.im", "1", "Im \\Delta\\mu_{\\parallel,b}/\\mu_0",
	  "Im \\Delta\\mu_{\\perp,b}/\\mu_0", 0 },
	{ "total.re", "1", "Re " PAR_MU, "Re " PERP_MU, 0 },
	{ "total.im", "1", "Im " PAR_MU, "Im " PERP_MU, 0 },
	{ "bulk.re", "1", "Re \\mu_0^u/\\mu_0", NULL, 0 },
	{ "bulk.im", "1", "Im \\mu_0^u/\\mu_0", NULL, 0 },
	{ "err", "1", "error of \\Delta\\mu/\\mu_0", NULL, 1 },
	{ "betat", "1", "\\beta_t", NULL, 1 },
	COL_END
};
static const mob_column msd_cols[] = {
	COL_T,
	{ "msd", "m^2", MSD_PAR, MSD_PERP, 1 },
	{ "delta", "1", "\\Delta_\\parallel", "\\Delta_\\perp", 0 },
	{ "alpha", "1", "\\alpha", NULL, 0 },
	{ "msd_bulk", "m^2", "\\langle x^2\\rangle{}_{bulk} (m^2)",
	  "\\langle z^2\\rangle{}_{bulk} (m^2)", 1 },
	{ "msd_wall", "m^2", "\\langle x^2\\rangle{}_{wall} (m^2)",
	  "\\langle z^2\\rangle{}_{wall} (m^2)", 1 },
	{ "err", "m^2", "error of the MSD (m^2)", NULL, 1 },
	COL_END
};
static const mob_column vacf_cols[] = {
	COL_T,
	{ "vacf", "m^2/s^2", "\\phi_\\parallel (m^2/s^2)",
	  "\\phi_\\perp (m^2/s^2)", 0 }, /* negative for t > 0 */
	{ "scaled", "1", SCALED_VACF, NULL, 1 },
	{ "err", "m^2/s^2", "error of \\phi (m^2/s^2)", NULL, 1 },
	{ "shear.scaled", "1", "-\\phi_s T_s/D_0", NULL, 1 },
	{ "bending.scaled", "1", "-\\phi_b T_s/D_0", NULL, 1 },
	COL_END
};
static const mob_column psd_cols[] = {
	COL_F,
	{ "psd", "m^2.s", PSD, NULL, 1 },
	{ "psd_bulk", "m^2.s", "S_{bulk}(\\omega) (m^2 s)", NULL, 1 },
	{ "psd_wall", "m^2.s", "S_{wall}(\\omega) (m^2 s)", NULL, 1 },
	{ "err", "m^2.s", "error of S(\\omega) (m^2 s)", NULL, 1 },
	COL_END
};
static const mob_column td_cols[] = {
	{ "td", "s", TD, NULL, 1 },
	{ "td_bulk", "s", "T_D^{bulk} (s)", NULL, 1 },
	{ "ratio", "1", "T_D/T_D^{bulk}", NULL, 0 },
	{ "err", "s", "error of T_D (s)", NULL, 1 },
	COL_END
};
static const mob_column minalpha_cols[] = {
	{ "alpha", "1", MIN_ALPHA, NULL, 0 },
	{ "t", "s", "t of min \\alpha (s)", NULL, 1 },
	{ "err", "1", "error of min \\alpha", NULL, 1 },
	COL_END
};
static const mob_column friction_cols[] = {
	COL_F, COL_OMEGA,
	{ "friction.re", "1", "Re \\gamma_\\parallel/\\gamma_0",
	  "Re \\gamma_\\perp/\\gamma_0", 0 },
	{ "friction.im", "1", "Im \\gamma_\\parallel/\\gamma_0",
	  "Im \\gamma_\\perp/\\gamma_0", 0 },
	{ "friction_wall", "1", "\\gamma_\\parallel^{wall}/\\gamma_0",
	  "\\gamma_\\perp^{wall}/\\gamma_0", 0 },
	{ "err", "1", "error of \\gamma/\\gamma_0", NULL, 1 },
	COL_END
};

static const mob_quantity_desc quantities[MOB_Q_COUNT_] = {
	[MOB_Q_MOBILITY] = {
		MOB_Q_MOBILITY, "mobility",
		"membrane corrections to the mobility, shear and bending parts, divided by mu0",
		"mobility perp f=1..1e9 n=91",
		freq_axes, { 1, 1e8, 81, 0 }, mobility_cols, mobility_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_PARTS |
			MOB_QOPT_COMPONENTS | MOB_QOPT_WALL_LIMIT,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"total.im", PAR_MU, PERP_MU, 0, NULL, NULL, mob_refrow_mobility },
	[MOB_Q_MSD] = {
		MOB_Q_MSD, "msd",
		"mean-square displacement, Delta = 1 - MSD/(2 D0 t) and the local exponent",
		"msd par t=1us..1s n=61",
		time_axes, { 1e-7, 10, 81, 0 }, msd_cols, msd_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_BENDING |
			MOB_QOPT_INSET,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"msd", MSD_PAR, MSD_PERP, 1, "msd_bulk", "msd_wall",
		mob_refrow_msd },
	[MOB_Q_VACF] = {
		MOB_Q_VACF, "vacf",
		"velocity autocorrelation for t > 0 and the paper's scaled form",
		"vacf perp t=1us..10ms",
		time_axes, { 1e-7, 0.1, 61, 0 }, vacf_cols, vacf_row,
		MOB_QOPT_RANGE | MOB_QOPT_BENDING | MOB_QOPT_PARTS,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"scaled", SCALED_VACF, SCALED_VACF, 1, NULL, NULL,
		mob_refrow_vacf },
	[MOB_Q_PSD] = {
		MOB_Q_PSD, "psd",
		"power spectral density of a trapped bead, with bulk and hard-wall references",
		"psd par f=1..1e5 K=1e-5N/m",
		psd_axes, { 1, 1e6, 61, 0 }, psd_cols, psd_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL | MOB_QOPT_K,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT | MOB_QUSE_VERIFY, 1,
		"psd", PSD, PSD, 1,
		"psd_bulk", "psd_wall", mob_refrow_psd },
	[MOB_Q_TD] = {
		MOB_Q_TD, "td",
		"time T_D to diffuse one radius, MSD(T_D) = R^2, and its bulk value",
		"td perp",
		no_axes, { 0, 0, 1, 0 }, td_cols, td_row,
		MOB_QOPT_MODEL | MOB_QOPT_BENDING,
		MOB_QUSE_TABLE | MOB_QUSE_SCAN, 1,
		"td", TD, TD, 1, NULL, NULL, NULL },
	[MOB_Q_MINALPHA] = {
		MOB_Q_MINALPHA, "minalpha",
		"minimum of the local exponent and the time where it occurs",
		"minalpha par",
		no_axes, { 0, 0, 1, 0 }, minalpha_cols, minalpha_row,
		MOB_QOPT_MODEL | MOB_QOPT_BENDING,
		MOB_QUSE_TABLE | MOB_QUSE_SCAN, 1,
		"alpha", MIN_ALPHA, MIN_ALPHA, 0, NULL, NULL, NULL },
	[MOB_Q_FRICTION] = {
		MOB_Q_FRICTION, "friction",
		"friction coefficient gamma/gamma0 = mu0/mu (Re and Im) with its hard-wall value",
		"friction perp f=1..1e8",
		freq_axes, { 1, 1e8, 81, 0 }, friction_cols, friction_row,
		MOB_QOPT_RANGE | MOB_QOPT_MODEL,
		MOB_QUSE_TABLE | MOB_QUSE_PLOT, 1,
		"friction.re", "\\gamma_\\parallel/\\gamma_0",
		"\\gamma_\\perp/\\gamma_0", 0, NULL, "friction_wall", NULL },
};

const mob_quantity_desc *mob_quantity_table(int *n)
{
	*n = MOB_Q_COUNT_;
	return quantities;
}

const mob_quantity_desc *mob_quantity_of(mob_quantity q)
{
	return q >= 0 && q < MOB_Q_COUNT_ ? &quantities[q] : NULL;
}

const mob_quantity_desc *mob_quantity_find(const char *name)
{
	for (int i = 0; i < MOB_Q_COUNT_; i++)
		if (!strcmp(quantities[i].name, name))
			return &quantities[i];
	return NULL;
}

void mob_quantity_names(unsigned use, char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < MOB_Q_COUNT_ && used < n; i++)
		if ((quantities[i].uses & use) == use)
			used += (size_t)snprintf(buf + used, n - used, "%s%s",
						 used ? ", " : "",
						 quantities[i].name);
}

const mob_axis_key *mob_quantity_axis(const mob_quantity_desc *qd,
				      mob_xaxis axis)
{
	for (const mob_axis_key *a = qd->axes; a->key; a++)
		if (a->axis == axis)
			return a;
	return NULL;
}

const mob_column *mob_quantity_column(const mob_quantity_desc *qd,
				      const char *name, size_t len)
{
	for (const mob_column *c = qd->cols; c->name; c++)
		if (strlen(c->name) == len && !strncmp(c->name, name, len))
			return c;
	return NULL;
}

void mob_quantity_column_names(const mob_quantity_desc *qd, const char *sep,
			       char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (const mob_column *c = qd->cols; c->name && used < n; c++)
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 used ? sep : "", c->name);
}

const char *mob_column_label(const mob_column *c, mob_dir dir)
{
	return dir == MOB_PERP && c->label_perp ? c->label_perp : c->label;
}
