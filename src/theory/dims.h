/* dims.h - the physical dimension of a parameter, an option or a column.
 * Shared by the theory's parameter table and the shell's units (which
 * parse and print values of each dimension). */
#ifndef MOB_DIMS_H
#define MOB_DIMS_H

typedef enum mob_dim {
	MOB_DIM_NONE = 0,   /* dimensionless */
	MOB_DIM_LENGTH,     /* m */
	MOB_DIM_VISCOSITY,  /* Pa.s */
	MOB_DIM_DENSITY,    /* kg/m^3 */
	MOB_DIM_TEMPERATURE,/* K */
	MOB_DIM_TENSION,    /* N/m: ks, ka and the trap stiffness K */
	MOB_DIM_ENERGY,     /* J: kb */
	MOB_DIM_FREQUENCY,  /* Hz */
	MOB_DIM_ANGFREQ,    /* rad/s */
	MOB_DIM_TIME,       /* s */
	MOB_DIM_SURFACE_VISCOSITY, /* Pa.s.m = N.s/m: etas, etaa */
	MOB_DIM_COUNT_      /* number of dimensions, not a dimension */
} mob_dim;

/* The SI unit of a dimension as text ("m", "Pa.s"; "" dimensionless). */
static inline const char *mob_dim_si_unit(mob_dim dim)
{
	static const char *const unit[MOB_DIM_COUNT_] = {
		[MOB_DIM_NONE] = "", [MOB_DIM_LENGTH] = "m",
		[MOB_DIM_VISCOSITY] = "Pa.s", [MOB_DIM_DENSITY] = "kg/m^3",
		[MOB_DIM_TEMPERATURE] = "K", [MOB_DIM_TENSION] = "N/m",
		[MOB_DIM_ENERGY] = "J", [MOB_DIM_FREQUENCY] = "Hz",
		[MOB_DIM_ANGFREQ] = "rad/s", [MOB_DIM_TIME] = "s",
		[MOB_DIM_SURFACE_VISCOSITY] = "Pa.s.m",
	};

	return (int)dim >= 0 && dim < MOB_DIM_COUNT_ ? unit[dim] : "";
}

/* The same for a table's units line: "1" for a pure number. */
static inline const char *mob_dim_unit(mob_dim dim)
{
	return dim == MOB_DIM_NONE ? "1" : mob_dim_si_unit(dim);
}

#endif
