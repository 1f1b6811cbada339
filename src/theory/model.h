/* model.h - the physical quantities of one parameter set: the parts of
 * the theory (steady.h, unsteady.h, timedomain.h, fdt.h) summed, scaled by
 * R/z0 and put into SI units.  Each function computes only what its caller
 * asks for: one direction, one model.
 *
 * Time convention: e^{+i omega t} throughout, the bulk term included:
 * mu/mu0 = mu_bulk/mu0 + Delta mu/mu0 with the exact bulk of bulk.h
 * (1/(1 + R lambda sqrt(i) + i R^2 lambda^2 (1 + 2 rhop/rho)/9); the
 * paper's exp(-R lambda sqrt(i)) of unsteady.h with bulk=paper), Im Delta
 * mu > 0, and the trapped bead's response x = F/(K + i omega/mu).
 */
#ifndef MOB_MODEL_H
#define MOB_MODEL_H

#include <complex.h>
#include "params.h"
#include "parts.h"  /* mob_bending_kind, MOB_MAX_PARTS, mob_wall_coefficient */
#include "result.h"

/* steady; unsteady (fluid inertia, the exact bulk of bulk.h); unsteady
 * with the paper's bulk exp(-R lambda sqrt(i)) (unsteady.h, bulk=paper:
 * its Fig. 7).  MOB_MODEL_PAPER_BULK is the bulk=paper bit; on a steady
 * model (2) it changes nothing. */
typedef enum mob_model_kind {
	MOB_STEADY = 0, MOB_UNSTEADY = 1, MOB_UNSTEADY_PAPER = 3
} mob_model_kind;
#define MOB_MODEL_PAPER_BULK 2

/* The order of the expansion in R/z0 (order.h) rides in two more bits:
 * 0 (the default, first order), 1 (order=3), 2 (order=5).  Only the
 * steady model has terms beyond first order. */
#define MOB_MODEL_ORDER_SHIFT 2
#define MOB_MODEL_ORDER_MASK (3 << MOB_MODEL_ORDER_SHIFT)

/* The steady model at orders 3 and 5, as constants (bench's table). */
#define MOB_STEADY_ORDER3 ((mob_model_kind)(1 << MOB_MODEL_ORDER_SHIFT))
#define MOB_STEADY_ORDER5 ((mob_model_kind)(2 << MOB_MODEL_ORDER_SHIFT))

/* order=exact (exact.h) is the fourth value of the two bits: order 7 to
 * mob_model_order, which only the steady mobility (and what is derived
 * from it pointwise, friction) computes. */
#define MOB_ORDER_EXACT 7
#define MOB_STEADY_EXACT ((mob_model_kind)(3 << MOB_MODEL_ORDER_SHIFT))
/* order=exact with fluid inertia (exact_unsteady.h) */
#define MOB_UNSTEADY_EXACT ((mob_model_kind)(MOB_UNSTEADY | MOB_STEADY_EXACT))

static inline int mob_model_order(mob_model_kind m)
{
	return 1 + 2 * (((int)m & MOB_MODEL_ORDER_MASK) >> MOB_MODEL_ORDER_SHIFT);
}

/* m with the order set (1, 3 or 5). */
static inline mob_model_kind mob_model_with_order(mob_model_kind m, int order)
{
	return (mob_model_kind)(((int)m & ~MOB_MODEL_ORDER_MASK) |
				(((order - 1) / 2) << MOB_MODEL_ORDER_SHIFT));
}

static inline int mob_model_is_exact(mob_model_kind m)
{
	return mob_model_order(m) == MOB_ORDER_EXACT;
}

/* The order as typed: "1", "3", "5" or "exact". */
static inline const char *mob_model_order_name(mob_model_kind m)
{
	static const char *const names[] = { "1", "3", "5", "exact" };

	return names[((int)m & MOB_MODEL_ORDER_MASK) >> MOB_MODEL_ORDER_SHIFT];
}

static inline int mob_model_has_inertia(mob_model_kind m)
{
	return (m & MOB_UNSTEADY) != 0;
}

static inline int mob_model_paper_bulk(mob_model_kind m)
{
	return (m & MOB_MODEL_PAPER_BULK) != 0;
}

/* Requested relative accuracy of the quadratures of the unsteady model:
 * below the rounding, so that they are refined to it and err is within a
 * small factor of the actual error (unsteady.h). */
#define MOB_UNSTEADY_TOL 1e-16
#define MOB_FDT_TOL 1e-6


/* The mobility at angular frequency omega: membrane corrections Delta
 * mu/mu0 with R/z0 included, part[i] for part i of mob_parts(dir) (nparts
 * of them) and their sum total, and the bulk inertial term: bulk =
 * mu0^u/mu0 - 1 (0 for the steady model, the table's column) and
 * bulk_ratio = mu0^u/mu0 itself (1 for the steady model), computed
 * directly so that it keeps its relative accuracy where it is tiny
 * (unsteady.h). */
typedef struct mob_mobility {
	double beta, beta_t, beta_b, sigma;
	int nparts;
	mob_cresult part[MOB_MAX_PARTS], total;
	double complex bulk;
	mob_cresult bulk_ratio;
} mob_mobility;

/* GSL_EOVRFLW above mob_model_highest_omega. */
int mob_model_mobility(const mob_params *p, mob_dir dir, double omega,
		       mob_model_kind model, mob_mobility *out);

/* The same, order=exact taking the solver's projections from cache
 * (exact.h; NULL: built for this call alone, 12-21 ms at the rbc set). */
typedef struct mob_exact_cache mob_exact_cache;
int mob_model_mobility_cached(const mob_params *p, mob_dir dir, double omega,
			      mob_model_kind model, mob_exact_cache *cache,
			      mob_mobility *out);

/* The highest omega at which omega and the groups beta, beta_t, beta_n (~
 * omega), beta_b (~ omega^(1/3)) stay below half of DBL_MAX and,
 * unsteady, sigma (~ omega^(1/2)) below MOB_UNSTEADY_SIGMA_MAX, where
 * sigma^2 is finite (omega itself for the rbc set: f ~ 1.4e307 Hz, f ~
 * 8e306 Hz unsteady; R = 1e37 m: f ~ 3e266 Hz). */
double mob_model_highest_omega(const mob_params *p, mob_model_kind model);

/* The model's bulk_ratio alone (mu_bulk/mu0 at omega, 1 when steady). */
mob_cresult mob_model_bulk_ratio(const mob_params *p, double omega,
				 mob_model_kind model);

/* mu(omega)/mu0 = bulk_ratio + total (that is 1 + bulk + total, without
 * the cancellation of 1 + (x - 1)), with a bound on its error (the larger
 * of the two parts' bounds). */
double complex mob_model_mobility_ratio(const mob_mobility *m, double *err);

/* The same with separate bounds on the real and the imaginary part. */
mob_cresult mob_model_mobility_ratio_e(const mob_mobility *m);

/* MSD and its local exponent at time t (s).  delta = 1 - MSD/(2 D0 t). */
typedef struct mob_msd {
	mob_result delta, alpha;
	/* m^2; msd_wall the hard wall of the model's order, NaN at
	 * order=exact with inertia (its own table:
	 * mob_model_exact_wall_msd) */
	double msd, msd_bulk, msd_wall;
	double err;                      /* bound on the error of msd, m^2 */
} mob_msd;

int mob_model_msd(const mob_params *p, mob_dir dir, double t,
		  mob_bending_kind bending, mob_model_kind model, mob_msd *out);
/* The same, order=exact through the FDT of the exact Re Delta mu(omega)
 * tabulated once per set in cache (exact.h; NULL: per call, ~1 s):
 * steady, bending=exact, no tension (else GSL_EDOM); a set without time
 * scales (the wall preset) has the constant ratio Re mu(0)/mu0 and alpha
 * 1; err the FDT's (1e-9 relative) plus the table's. */
/* order=exact: builds into cache (not NULL, with room) the table of Re
 * Delta mu(omega) that the time domain of (p, dir, model) reads, in
 * parallel (OpenMP; call it outside a parallel region: inside one the
 * first row builds it on its own thread).  GSL_EINVAL for a model that is
 * not exact; the table's build statuses. */
int mob_model_exact_prepare(const mob_params *p, mob_dir dir,
			    mob_model_kind model, mob_exact_cache *cache);
/* The same for each membrane part's own table (what the vacf's part
 * columns read: steady, or with fluid inertia ~0.5 s of CPU each). */
int mob_model_exact_prepare_parts(const mob_params *p, mob_dir dir,
				  mob_model_kind model, mob_exact_cache *cache);

/* The hard wall's Delta mu/mu0 at omega with fluid inertia, of the
 * model's order: first order's (wall_unsteady.h, R/z0 times
 * mob_wall_unsteady_e) or, at order=exact, the unsteady solver's with
 * every kernel hard (one solve). */
int mob_model_unsteady_wall_delta(const mob_params *p, mob_dir dir,
				  double omega, mob_model_kind model,
				  mob_cresult *d);

/* msd_wall at order=exact with fluid inertia: the hard wall's own MSD
 * at p's distance (its table: exact_inertia.c with every modulus
 * infinite, which mob_model_exact_prepare_wall builds before the rows),
 * NAN where its FDT misses the tolerance: at short times (up to ~1.5 us at
 * the rbc set) a hard wall's Re Delta mu_u falls slowly past sigma = 10,
 * where the table's tail is only bounded (a membrane's fades).  NAN for
 * any other model. */
double mob_model_exact_wall_msd(const mob_params *p, mob_dir dir, double t,
				mob_model_kind model, mob_exact_cache *cache);
int mob_model_exact_prepare_wall(const mob_params *p, mob_dir dir,
				 mob_model_kind model, mob_exact_cache *cache);

int mob_model_msd_cached(const mob_params *p, mob_dir dir, double t,
			 mob_bending_kind bending, mob_model_kind model,
			 mob_exact_cache *cache, mob_msd *out);

/* The longest t at which the MSD (<= 2 D0 t) cannot overflow, DBL_MAX/(4
 * D0); mob_model_msd returns GSL_EOVRFLW beyond.  An msd or vacf below
 * DBL_MIN (t ~ 1e-300 s) has an err of at least the subnormal spacing. */
double mob_model_longest_t(const mob_params *p);

/* The shortest t at which the first-order hard wall's MSD with fluid
 * inertia (wall_unsteady.h) is computed by the FDT; 0 without inertia. */
double mob_model_wall_shortest_t(const mob_params *p, mob_model_kind model);

/* The shortest t the model computes the MSD at (0: every t > 0).  The
 * steady model and, unsteady, the exact bulk (bulk=exact, with mass) with
 * a membrane of finite moduli have none: below t_a = 1e-3 of the set's
 * shortest time (tau_f, tau_m, T_s, T_l, T_b) the motion is ballistic,
 * MSD = kB T t^2/m_eff (1 + O(sqrt(t/tau_f))) from the bulk's closed
 * form, and the membrane's term, c t^4, is scaled from the FDT at t_a,
 * its err from how far t_a is from that power law.  With a rigid part
 * (the membrane's MSD ~ t^2) the FDT is computed down to where the
 * frequencies it needs (~1e41/t) reach mob_model_highest_omega, and no
 * lower than 1e-9 t_a (below ~1e-17 t_a it misses its tolerance); with
 * bulk=paper (no mass, no ballistic limit) and finite moduli down to
 * 1e-2 t_a (below, the FDT takes seconds a point, minutes at 1e-4 t_a). */
double mob_model_shortest_t(const mob_params *p, mob_model_kind model);

/* Delta and t Delta' (R/z0 included) of the steady model, summed over the
 * parts; the building block of msd, td and minalpha. */
int mob_model_delta(const mob_params *p, mob_dir dir, double t,
		    mob_bending_kind bending, mob_result *delta,
		    mob_result *tdp);
/* The same to order 1, 3 or 5 in R/z0 (order.h). */
int mob_model_delta_order(const mob_params *p, mob_dir dir, double t,
			  mob_bending_kind bending, int order,
			  mob_result *delta, mob_result *tdp);

/* VACF for t > 0: phi(t) = D0 Delta mu(t)/mu0 (m^2/s^2) and the paper's
 * scaled form -phi T_s/D0, in total and per part (scaled_part[i] for part
 * i of mob_parts(dir), nparts of them). */
typedef struct mob_vacf {
	mob_result phi;
	double scaled;
	int nparts;
	double scaled_part[MOB_MAX_PARTS];
} mob_vacf;

int mob_model_vacf(const mob_params *p, mob_dir dir, double t,
		   mob_bending_kind bending, mob_vacf *out);
/* The same to order 1, 3 or 5 in R/z0 (order.h). */
int mob_model_vacf_order(const mob_params *p, mob_dir dir, double t,
			 mob_bending_kind bending, int order, mob_vacf *out);

/* mu/mu0 of a hard wall at the model's order: 1 + c R/z0 (+ the eps^3,
 * eps^5 terms of order.h); the wall reference of every quantity. */
double mob_model_wall_mobility(const mob_params *p, mob_dir dir,
			       mob_model_kind model);

/* The VACF of either model: mob_model_vacf for the steady one; with fluid
 * inertia (vacf_unsteady.c) phi = the bulk's VACF (closed form, bulk.h;
 * the paper's with bulk=paper) plus each membrane part's through the FDT
 * (phi_part/D0 = -(1/t) (2/pi) int G sin(omega t)/omega domega, G = d Re
 * Delta mu/mu0 / d ln omega), scaled and scaled_part as above (the parts
 * without the bulk); bending= does not apply.  GSL_ETOL when err exceeds
 * 1e-6 of the bulk's and the membrane's sizes (values still filled). */
int mob_model_vacf_of(const mob_params *p, mob_dir dir, double t,
		      mob_bending_kind bending, mob_model_kind model,
		      mob_vacf *out);
/* The same, order=exact (bending=exact; else GSL_EDOM) through the FDT
 * of the slope of the exact Re Delta mu(omega) tabulated once per set in
 * cache (exact.h; NULL: per call), steady or with fluid inertia
 * (exact_unsteady.h's table, the bulk's VACF in closed form added): err
 * the FDT's (1e-8 relative) with the table's; scaled_part each part's own
 * exact VACF (a table each: steady, or with fluid inertia the part's
 * membrane VACF alone, its steady table plus its own inertial
 * difference, as first order's unsteady parts have no bulk); the steady
 * wall preset's phi is 0 at t > 0. */
int mob_model_vacf_cached(const mob_params *p, mob_dir dir, double t,
			  mob_bending_kind bending, mob_model_kind model,
			  mob_exact_cache *cache, mob_vacf *out);
/* The same; with_parts 0 leaves the parts out at order=exact (nparts 0,
 * no part's table built: a figure of the total alone). */
int mob_model_vacf_cached_with(const mob_params *p, mob_dir dir, double t,
			       mob_bending_kind bending, mob_model_kind model,
			       mob_exact_cache *cache, int with_parts,
			       mob_vacf *out);
/* The bulk's phi(t)/D0 with fluid inertia: exact (bulk.h, Stokes' sphere
 * with the particle's mass) or bulk=paper's (vacf_unsteady.c). */
int mob_model_bulk_vacf(const mob_params *p, mob_model_kind model, double t,
			mob_result *v);
/* The unsteady one, with the time scale of scaled given. */
int mob_model_vacf_unsteady(const mob_params *p, mob_dir dir, double t,
			    mob_model_kind model, double scale,
			    mob_vacf *out);

/* Power spectral density of a bead in a trap of stiffness K (the paper's
 * S(omega), two-sided, m^2 s), with the bulk and hard-wall references (the
 * hard wall of the model: with fluid inertia wall_unsteady.h, first
 * order; at order=exact see mob_model_psd_cached).
 * psd.err bounds the error of psd from the mobility's error and every
 * rounding; it is never negative or NaN.  Where mu/mu0 underflows (the
 * bulk term at R lambda > ~1055, far beyond any membrane feature) a
 * column is 0, its true value below the smallest double.  A psd below
 * DBL_MIN (f > ~1e150 Hz for the rbc set) or underflowed to 0 has an err
 * of at least the subnormal spacing DBL_TRUE_MIN, never 0. */
typedef struct mob_psd {
	mob_result psd;
	double psd_bulk, psd_wall;
} mob_psd;

/* S(omega) for a given mobility ratio m = mu/mu0 (used by verify):
 * 2 kB T mu0 Re m/|K mu0 m + i omega|^2, which is the DESIGN.md form with
 * 1/mu multiplied out, so that no reciprocal of a tiny m is formed.
 * mob_model_psd_err adds the error bound given bounds on Re m and Im m. */
double mob_model_psd_of(const mob_params *p, double omega, double K,
			double complex m);
double mob_model_psd_err(const mob_params *p, double omega, double K,
			 mob_cresult m, double *err);

/* GSL_EOVRFLW where a column overflows a double. */
int mob_model_psd(const mob_params *p, mob_dir dir, double omega, double K,
		  mob_model_kind model, mob_psd *out);
/* The same, order=exact solving each frequency for the whole correction
 * alone (no part solves), steady with the projections kept in cache
 * (exact.h; NULL: built for this call alone) or, with fluid inertia,
 * exact_unsteady.h's over bulk.h's Stokes sphere: psd.err carries the
 * solver's err on Re and Im mu through the formula; psd_wall is then the
 * Lorentzian of the exact hard wall (Brenner perp, O'Neill par; with
 * fluid inertia the unsteady solver's with every kernel hard, the set's
 * own solve when it is a hard wall). */
int mob_model_psd_cached(const mob_params *p, mob_dir dir, double omega,
			 double K, mob_model_kind model,
			 mob_exact_cache *cache, mob_psd *out);

/* The lowest omega at which no column of the psd can overflow: with K = 0
 * S ~ 2 kB T mu0/omega^2 overflows below ~1e-140 rad/s (0 when K > 0). */
double mob_model_psd_lowest_omega(const mob_params *p, double K);

#endif
