/* quad.h - quadrature for the theory layer (being written). */
#ifndef MOB_QUAD_H
#define MOB_QUAD_H
#endif
