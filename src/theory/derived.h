/* derived.h - quantities derived from the MSD of one set and direction. */
#ifndef MOB_DERIVED_H
#define MOB_DERIVED_H

#include "model.h"

/* T_D: MSD(T_D) = R^2.  td_bulk = R^2/(2 D0); ratio = td/td_bulk.
 * GSL_EDOM when the MSD never reaches R^2 in the theory's range. */
typedef struct mob_td_result {
	mob_result td;
	double td_bulk, ratio;
} mob_td_result;

int mob_derived_td(const mob_params *p, mob_dir dir, mob_bending_kind bending,
		   mob_model_kind model, mob_td_result *out);
/* The same with order=exact's table from cache (model.h). */
int mob_derived_td_cached(const mob_params *p, mob_dir dir,
			  mob_bending_kind bending, mob_model_kind model,
			  mob_exact_cache *cache, mob_td_result *out);

/* Minimum of the local exponent alpha(t) and the time where it occurs,
 * by Brent's method in log t started from a scan of the membrane's time
 * scales. */
typedef struct mob_minalpha {
	mob_result alpha;
	double t;
} mob_minalpha;

int mob_derived_minalpha(const mob_params *p, mob_dir dir,
			 mob_bending_kind bending, mob_model_kind model,
			 mob_minalpha *out);
int mob_derived_minalpha_cached(const mob_params *p, mob_dir dir,
				mob_bending_kind bending, mob_model_kind model,
				mob_exact_cache *cache, mob_minalpha *out);

#endif
