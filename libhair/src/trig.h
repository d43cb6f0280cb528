/*
 * Tabulated trigonometry (trig.c, paper §8): the private fast path beside
 * the public hair_sinf, hair_cosf, hair_atan2f, hair_acosf, hair_expf_neg.
 */
#ifndef HAIR_TRIG_H
#define HAIR_TRIG_H

#include "hair/hair.h"

/* sin and cos of x together, one table lookup each; NaN for a non-finite x. */
void hair__sincos(float x, float *s, float *c);
/* x reduced into [0, 2 pi), as a contour is indexed by theta; values off by
 * rounding at the ends go to 0. */
float hair__angle_2pi(float x);

#endif /* HAIR_TRIG_H */
