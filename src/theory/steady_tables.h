/* steady_tables.h - the generated tables of steady.c (private to it).
 *
 * steady_tables.c is written whole by tools/steady_tables.py; the sizes
 * here are the script's JS, JB - 2, NS, NB, NSI and NBI, and the compiler
 * checks them against the definitions there.
 */
#ifndef MOB_STEADY_TABLES_H
#define MOB_STEADY_TABLES_H

#define MOB_STEADY_SHEAR_ROWS 28	/* series rows, shear */
#define MOB_STEADY_BEND_ROWS 34	/* series rows, bending */
#define MOB_STEADY_SHEAR_NCOEF 17	/* coefficients per interval, shear */
#define MOB_STEADY_BEND_NCOEF 20	/* coefficients per interval, bending */

/* Piecewise polynomials of both parts on nint equal intervals of
 * t = log b starting at t0, ncoef power-basis coefficients per interval;
 * err_* bound each interval's fit (4x the largest error seen against
 * 60-digit values on 41 points per interval, plus 3 eps sum |c_k|). */
typedef struct mob_steady_poly {
	double t0, h, inv_h;
	int nint, ncoef;
	const double *re, *im, *err_re, *err_im;
} mob_steady_poly;

extern const double mob_steady_ser_perp_shear[MOB_STEADY_SHEAR_ROWS][4];
extern const double mob_steady_ser_trans_shear[MOB_STEADY_SHEAR_ROWS][4];
extern const double mob_steady_ser_long_shear[MOB_STEADY_SHEAR_ROWS][4];
extern const double mob_steady_ser_par_bend[MOB_STEADY_BEND_ROWS][4];
extern const double mob_steady_ser_perp_bend[MOB_STEADY_BEND_ROWS][4];

extern const mob_steady_poly mob_steady_mid_perp_shear;
extern const mob_steady_poly mob_steady_mid_trans_shear;
extern const mob_steady_poly mob_steady_mid_long_shear;
extern const mob_steady_poly mob_steady_mid_par_bend;
extern const mob_steady_poly mob_steady_mid_perp_bend;

#endif
