/* friction.h - the friction coefficient gamma/gamma0 = mu0/mu, the
 * inverse of the mobility ratio, as experiments on beads near cells
 * report it (a drag that grows near the membrane), and the first-order
 * zero-frequency mobility that tells where the theory holds at all. */
#ifndef MOB_FRICTION_H
#define MOB_FRICTION_H

#include "model.h"

typedef struct mob_friction {
	mob_cresult gamma;   /* gamma(omega)/gamma0 = mu0/mu */
	double wall;         /* the hard-wall value 1/(1 + c R/z0) */
} mob_friction;

/* gamma/gamma0 at angular frequency omega.  GSL_EDOM when the first-
 * order mobility is not positive (mob_wall_mobility), or the mobility's
 * status. */
int mob_friction_at(const mob_params *p, mob_dir dir, double omega,
		    mob_model_kind model, mob_friction *out);
/* The same with order=exact's projections from cache (model.h). */
int mob_friction_at_cached(const mob_params *p, mob_dir dir, double omega,
			   mob_model_kind model, mob_exact_cache *cache,
			   mob_friction *out);

#endif
