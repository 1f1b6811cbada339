/* friction.h - the friction coefficient gamma/gamma0 = mu0/mu, the
 * inverse of the mobility ratio, as experiments on beads near cells
 * report it (a drag that grows near the membrane), and the first-order
 * zero-frequency mobility that tells where the theory holds at all. */
#ifndef MOB_FRICTION_H
#define MOB_FRICTION_H

#include "model.h"

/* mu(0)/mu0 = 1 + c R/z0 with the hard-wall coefficient c (-9/16 par,
 * -9/8 perp): the smallest real part the first-order mobility takes
 * (an elastic membrane softens the wall at every omega > 0).  Not
 * positive below z0 = 9R/8 (perp) or 9R/16 (par): the theory fails. */
double mob_friction_static_mobility(const mob_params *p, mob_dir dir);

typedef struct mob_friction {
	mob_cresult gamma;   /* gamma(omega)/gamma0 = mu0/mu */
	double wall;         /* the hard-wall value 1/(1 + c R/z0) */
} mob_friction;

/* gamma/gamma0 at angular frequency omega.  GSL_EDOM when the first-
 * order mobility is not positive (see above), or the mobility's status. */
int mob_friction_at(const mob_params *p, mob_dir dir, double omega,
		    mob_model_kind model, mob_friction *out);

#endif
