/* params.c - parameter sets: defaults, checks, dimensionless groups.
 *
 * Moduli may be 0 or INFINITY; the groups then become INFINITY or 0 (a
 * division by an infinite modulus gives 0, by a zero modulus INFINITY),
 * which the mobility and time-domain functions take as exact limits.
 */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "params.h"
#include "parts.h"

#define FIELD(f) offsetof(mob_params, f)

/* Typical ranges are wide on purpose: they only decide whether a bare
 * number (read as SI) gets a warning that names the unit assumed. */
static const mob_param_desc descs[MOB_P_COUNT_] = {
	[MOB_P_R] = { "R", FIELD(R), MOB_DIM_LENGTH, MOB_RULE_POSITIVE,
		      1e-10, 1e-3, 100e-9, "particle radius", NULL, NULL },
	[MOB_P_Z0] = { "z0", FIELD(z0), MOB_DIM_LENGTH, MOB_RULE_ABOVE_R,
		       1e-10, 1e-2, 153e-9,
		       "distance from the particle centre to the membrane",
		       NULL, "z_0" },
	[MOB_P_ETA] = { "eta", FIELD(eta), MOB_DIM_VISCOSITY, MOB_RULE_POSITIVE,
			1e-6, 1e3, 1.2e-3, "fluid viscosity", NULL, "\\eta{}" },
	[MOB_P_RHO] = { "rho", FIELD(rho), MOB_DIM_DENSITY,
			MOB_RULE_NONNEGATIVE, 1e-1, 1e5, 1000.0,
			"fluid density (model=unsteady)", NULL, "\\rho{}" },
	[MOB_P_RHOP] = { "rhop", FIELD(rhop), MOB_DIM_DENSITY,
			 MOB_RULE_OR_UNSET, 1e-1, 1e5, NAN,
			 "particle density (model=unsteady; unset: equal to rho)",
			 "rho", "\\rho_p" },
	[MOB_P_T] = { "T", FIELD(T), MOB_DIM_TEMPERATURE, MOB_RULE_POSITIVE,
		      1e-3, 1e5, 300.0, "temperature", NULL, NULL },
	[MOB_P_KS] = { "ks", FIELD(ks), MOB_DIM_TENSION, MOB_RULE_MODULUS,
		       1e-12, 1e2, 5e-6, "membrane shear modulus (Skalak)",
		       NULL, "k_s" },
	[MOB_P_KA] = { "ka", FIELD(ka), MOB_DIM_TENSION, MOB_RULE_MODULUS,
		       1e-12, 1e2, 100 * 5e-6,
		       "membrane area-dilatation modulus", NULL, "k_a" },
	[MOB_P_KB] = { "kb", FIELD(kb), MOB_DIM_ENERGY, MOB_RULE_MODULUS,
		       1e-24, 1e-14, 2e-19,
		       "membrane bending modulus (Helfrich)", NULL, "k_b" },
	[MOB_P_K] = { "K", FIELD(K), MOB_DIM_TENSION, MOB_RULE_NONNEGATIVE,
		      1e-12, 1e2, 1e-5, "optical-trap stiffness (psd)", NULL,
		      NULL },
	[MOB_P_TENSION] = { "tension", FIELD(tension), MOB_DIM_TENSION,
			    MOB_RULE_MODULUS, 1e-12, 1e-1, 0,
			    "membrane tension (normal part, in the bending.* columns)",
			    NULL, "\\Sigma{}" },
	/* membrane viscosities ~1e-10..1e-6 Pa s m (lipid bilayers to the
	 * red-cell membrane); the typical range is wider still */
	[MOB_P_ETAS] = { "etas", FIELD(etas), MOB_DIM_SURFACE_VISCOSITY,
			 MOB_RULE_MODULUS, 1e-13, 1e-3, 0,
			 "membrane surface shear viscosity (Kelvin-Voigt: ks + i omega etas)",
			 NULL, "\\eta_s" },
	[MOB_P_ETAA] = { "etaa", FIELD(etaa), MOB_DIM_SURFACE_VISCOSITY,
			 MOB_RULE_MODULUS, 1e-13, 1e-3, 0,
			 "membrane area-dilatation viscosity (ka + i omega etaa)",
			 NULL, "\\eta_a" },
	/* power-law rheology of a cell cortex: exponents ~0.1..0.3 */
	[MOB_P_KSEXP] = { "ksexp", FIELD(ksexp), MOB_DIM_NONE,
			  MOB_RULE_FRACTION, 1e-3, 1, 0,
			  "power-law exponent a of the shear modulus ks (i omega/ksw0)^a (0: elastic)",
			  NULL, "a" },
	[MOB_P_KSW0] = { "ksw0", FIELD(ksw0), MOB_DIM_ANGFREQ,
			 MOB_RULE_POSITIVE, 1e-3, 1e9, 1,
			 "reference angular frequency of the power-law modulus (|ks(ksw0)| = ks)",
			 NULL, "\\omega_0" },
};

static const mob_param_desc ratio_C = {
	"C", MOB_PARAM_RATIO_C, MOB_DIM_NONE, MOB_RULE_MODULUS, 1e-3, 1e6, 100,
	"ka/ks (sets ka = C ks, kept when ks changes)", NULL, NULL
};

const mob_param_desc *mob_param_C(void)
{
	return &ratio_C;
}

const mob_param_desc *mob_param_descs(int *n)
{
	*n = MOB_P_COUNT_;
	return descs;
}

const mob_param_desc *mob_param_desc_find(const char *name, size_t len)
{
	for (int i = 0; i < MOB_P_COUNT_; i++)
		if (strlen(descs[i].name) == len &&
		    !strncmp(descs[i].name, name, len))
			return &descs[i];
	return len == 1 && name[0] == 'C' ? &ratio_C : NULL;
}

mob_param_id mob_param_desc_id(const mob_param_desc *d)
{
	return d >= descs && d < descs + MOB_P_COUNT_
		       ? (mob_param_id)(d - descs) : MOB_P_NONE;
}

double mob_param_get(const mob_params *p, const mob_param_desc *d)
{
	double v;

	if (d->offset == MOB_PARAM_RATIO_C)
		return p->ka / p->ks;
	memcpy(&v, (const char *)p + d->offset, sizeof v);
	return v;
}

void mob_param_put(mob_params *p, const mob_param_desc *d, double v)
{
	if (d->offset == MOB_PARAM_RATIO_C)
		p->ka = v * p->ks;
	else
		memcpy((char *)p + d->offset, &v, sizeof v);
}

void mob_params_scan_set(mob_params *p, const mob_param_desc *d, double v)
{
	double C = p->ka / p->ks;

	mob_param_put(p, d, v);
	if (d == &descs[MOB_P_KS] && isfinite(C))
		p->ka = C * v;
}

static int rule_holds(const mob_param_desc *d, double v, double R)
{
	switch (d->rule) {
	case MOB_RULE_POSITIVE: return isfinite(v) && v > 0;
	case MOB_RULE_NONNEGATIVE: return isfinite(v) && v >= 0;
	case MOB_RULE_MODULUS: return !isnan(v) && v >= 0;
	case MOB_RULE_ABOVE_R: return isfinite(v) && v > R;
	case MOB_RULE_OR_UNSET: return isnan(v) || (isfinite(v) && v >= 0);
	case MOB_RULE_FRACTION: return v >= 0 && v <= 1;
	}
	return 0;
}

/* MOB_WORKING_DECADES either side of the typical range.  Measured: with
 * one parameter anywhere in it and the others typical, every quantity
 * command is finite with an honest err (the extreme_* script cases);
 * beyond it the derived scales start to overflow (R = 1e-300 m: mu0 ~
 * 1e301, its square in the psd overflows; T = 1e-300 K: D0 and the psd
 * subnormal, with no digits left). */
void mob_param_working_range(const mob_param_desc *d, double *lo, double *hi)
{
	*lo = d->typical_lo * MOB_WORKING_SCALE;
	*hi = d->typical_hi / MOB_WORKING_SCALE;
}

int mob_param_in_working_range(const mob_param_desc *d, double v)
{
	double lo, hi;

	if (v == 0 || isinf(v))	/* exact limits where the rule allows them */
		return 1;
	if (isnan(v))		/* unset: allowed where the rule says so */
		return d->rule == MOB_RULE_OR_UNSET;
	mob_param_working_range(d, &lo, &hi);
	return fabs(v) >= lo && fabs(v) <= hi;
}

int mob_param_allowed(const mob_param_desc *d, double v, double R)
{
	return rule_holds(d, v, R) && mob_param_in_working_range(d, v);
}

const char *mob_param_rule_text(const mob_param_desc *d)
{
	switch (d->rule) {
	case MOB_RULE_POSITIVE: return "must be positive and finite";
	case MOB_RULE_NONNEGATIVE: return "must be >= 0 and finite";
	case MOB_RULE_MODULUS: return "must be >= 0 (0 and inf are allowed)";
	case MOB_RULE_ABOVE_R: return "must exceed R";
	case MOB_RULE_OR_UNSET: return "must be >= 0 and finite";
	case MOB_RULE_FRACTION: return "must be between 0 and 1";
	}
	return "";
}

int mob_params_equal(const mob_params *a, const mob_params *b)
{
	for (int i = 0; i < MOB_P_COUNT_; i++) {
		double va = mob_param_get(a, &descs[i]);
		double vb = mob_param_get(b, &descs[i]);

		if (va != vb && !(isnan(va) && isnan(vb))) /* both unset */
			return 0;
	}
	return 1;
}

mob_params mob_params_default(void)
{
	mob_params p;

	memset(&p, 0, sizeof p);
	for (int i = 0; i < MOB_P_COUNT_; i++)
		mob_param_put(&p, &descs[i], descs[i].def);
	return p;
}

mob_params mob_params_hard_wall(const mob_params *p)
{
	mob_params w = *p;

	w.ks = w.ka = w.kb = INFINITY;
	w.tension = w.etas = w.etaa = w.ksexp = 0;
	return w;
}

/* In the order of the table: R before z0, whose rule needs it. */
int mob_params_check(const mob_params *p, mob_param_id *bad)
{
	mob_param_id id = MOB_P_NONE;

	for (int i = 0; i < MOB_P_COUNT_ && id == MOB_P_NONE; i++)
		if (!mob_param_allowed(&descs[i], mob_param_get(p, &descs[i]),
				       p->R))
			id = (mob_param_id)i;
	if (bad)
		*bad = id;
	return id == MOB_P_NONE ? GSL_SUCCESS : GSL_EDOM;
}

int mob_params_beyond_validated(const mob_params *p)
{
	return mob_ratio(p) > 2.0 / 3.0;
}

unsigned mob_params_notes(const mob_params *p)
{
	unsigned notes = 0;

	if (mob_params_beyond_validated(p))
		notes |= MOB_NOTE_BEYOND_VALIDATED;
	/* the first-order mobility at zero frequency, 1 + c R/z0 with the
	 * hard-wall coefficient of the part table */
	if (mob_wall_mobility(p, MOB_PERP) <= 0)
		notes |= MOB_NOTE_PERP_NOT_POSITIVE;
	return notes;
}

/* x / k with the limits k = 0 -> inf (x > 0) and k = inf -> 0. */
static double over_modulus(double x, double k)
{
	if (x == 0)
		return 0;
	if (k == 0)
		return INFINITY;
	return x / k;
}

double mob_beta(const mob_params *p, double omega)
{
	return over_modulus(12 * p->z0 * p->eta * omega, p->ks + p->ka);
}

double mob_beta_t(const mob_params *p, double omega)
{
	return over_modulus(12 * p->z0 * p->eta * omega, p->ks);
}

/* cbrt(a b/c) for finite a, b, c > 0 where the quotient a b/c would
 * overflow or underflow though its cube root does not (f > ~1e290 Hz, or
 * kb ~ 1e-300 J): the binary exponents come out exactly (frexp), the
 * mantissas take the same two roundings as the plain expression, and
 * 2^(3k) leaves the root as 2^k (ldexp), so the rounding bound of beta_b
 * (model.c) still holds. */
static double cbrt_of_ratio(double a, double b, double c)
{
	int ea, eb, ec, e, k;
	double m = frexp(a, &ea) * frexp(b, &eb) / frexp(c, &ec);

	e = ea + eb - ec;
	k = e >= 0 ? e / 3 : -((2 - e) / 3);	/* floor(e/3) */
	return ldexp(cbrt(ldexp(m, e - 3 * k)), k);
}

/* The plain expression wherever its quotient is a normal double (the
 * same bits as always), the scaled one only beyond. */
double mob_beta_b(const mob_params *p, double omega)
{
	double q = over_modulus(4 * p->eta * omega, p->kb);

	if ((q == 0 || isnormal(q)) || p->kb == 0 || isinf(p->kb))
		return 2 * p->z0 * cbrt(q);
	return 2 * p->z0 * cbrt_of_ratio(4 * p->eta, omega, p->kb);
}

double mob_beta_n(const mob_params *p, double omega)
{
	return over_modulus(8 * p->z0 * p->eta * omega, p->tension);
}

double mob_sigma(const mob_params *p, double omega)
{
	return p->z0 * sqrt(p->rho * omega / p->eta);
}

double mob_rhop(const mob_params *p)
{
	return isnan(p->rhop) ? p->rho : p->rhop;
}

double mob_ratio(const mob_params *p)
{
	return p->R / p->z0;
}

double mob_mu0(const mob_params *p)
{
	return 1.0 / (6 * M_PI * p->eta * p->R);
}

double mob_D0(const mob_params *p)
{
	return MOB_KB * p->T * mob_mu0(p);
}

double mob_T_s(const mob_params *p)
{
	return over_modulus(6 * p->z0 * p->eta, p->ks);
}

double mob_T_l(const mob_params *p)
{
	return over_modulus(12 * p->z0 * p->eta, p->ks + p->ka);
}

double mob_T_b(const mob_params *p)
{
	return over_modulus(4 * p->eta * p->z0 * p->z0 * p->z0, p->kb);
}

double mob_tau_s(const mob_params *p)
{
	return over_modulus(p->eta * p->z0, p->ks);
}

double mob_tau_b(const mob_params *p)
{
	return over_modulus(p->eta * p->z0 * p->z0 * p->z0, p->kb);
}

double mob_T_t(const mob_params *p)
{
	return over_modulus(4 * p->eta * p->z0, p->tension);
}

double mob_T_vs(const mob_params *p)
{
	return over_modulus(p->etas, p->ks);
}

double mob_T_va(const mob_params *p)
{
	return over_modulus(p->etas + p->etaa, p->ks + p->ka);
}

/* The viscosities over the fluid's 12 z0 eta (a finite nonzero length
 * times a viscosity): 0 without them, inf for an infinite one. */
double mob_inv_beta_vs(const mob_params *p)
{
	return p->etas / (12 * p->z0 * p->eta);
}

double mob_inv_beta_va(const mob_params *p)
{
	return (p->etas + p->etaa) / (12 * p->z0 * p->eta);
}

/* beta is linear in omega: omega = beta / beta(1). */
double mob_omega_from_beta(const mob_params *p, double beta)
{
	return beta / mob_beta(p, 1.0);
}

/* beta_b grows like omega^(1/3). */
double mob_omega_from_beta_b(const mob_params *p, double beta_b)
{
	double b1 = mob_beta_b(p, 1.0);
	double x = beta_b / b1;

	return x * x * x;
}
