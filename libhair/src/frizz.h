/*
 * Frizz (frizz.c): per-cluster noise on the strands below a cluster,
 * applied as each strand is generated (strand.c), set by
 * hair_cluster_set_frizz and the frizz brush (brush_tools.c). Never
 * installed.
 */
#ifndef HAIR_FRIZZ_H
#define HAIR_FRIZZ_H

#include "context.h"

/* Most a frizz displaces a vertex, in units of its amplitude: the noise's
 * three components each lie in [-1/sqrt 2, 1/sqrt 2] before the part along
 * the strand is taken away. */
#define HAIR__FRIZZ_REACH 1.25f
#define HAIR__FRIZZ_MAX_AMPLITUDE 100.0f
#define HAIR__FRIZZ_MAX_FREQUENCY 64.0f

/* A cluster has a frizz of its own when its frequency is set (an amplitude
 * of 0 then means: none here, whatever the ancestors have). */
static inline int hair__frizz_own(const hair__frizz *f)
{
    return f->frequency > 0;
}
/* The frizz slot's strands get: its own, else its nearest ancestor's; NULL
 * when none has one. Only reads the tree (the update's ranges call it). */
const hair__frizz *hair__frizz_of(const hair_ctx *ctx, uint32_t slot);
/* Most lattice points a strand's noise uses (frizz.c). */
#define HAIR__FRIZZ_LATTICE ((uint32_t)HAIR__FRIZZ_MAX_FREQUENCY + 3u)

/* What the strands of one leaf share of a frizz, for strands of `count`
 * vertices (hair__frizz_prepare, on the stack of the update's range, about
 * 4 KiB): per position along a strand shifted by its phase, the lattice
 * interval and the blend into the next; per vertex the amplitude times the
 * ramp; the first vertex it moves, the phases, the lattice points. */
typedef struct hair__frizz_table {
    uint32_t count, first, phases, points;
    float w[HAIR_MAX_SEGMENTS + 1];
    float s[2 * (HAIR_MAX_SEGMENTS + 1)];
    unsigned char k[2 * (HAIR_MAX_SEGMENTS + 1)];
} hair__frizz_table;

void hair__frizz_prepare(const hair__frizz *f, uint32_t count, hair__frizz_table *t);
/* Displaces vertices 1..count-1 of one strand (t->count points, stride 3)
 * by the frizz f (t made for it) for the strand of root sample `sample`. */
void hair__frizz_apply(const hair__frizz *f, const hair__frizz_table *t, uint32_t sample, float *verts);
/* Checks a public frizz; the message (into msg, cap bytes; NULL for none)
 * names `what` and the field. */
hair_result hair__frizz_check(char *msg, size_t cap, const hair_frizz *f, const char *what);
/* Sets slot's own frizz (touching the slot for the open journal record)
 * and marks the leaves at and below it dirty. */
void hair__frizz_set(hair_ctx *ctx, uint32_t slot, const hair__frizz *f);

#endif /* HAIR_FRIZZ_H */
