/*
 * Skeletons that hang (hang.c): the head a skeleton keeps clear of, and a
 * skeleton laid from its root along the head and down under gravity, the
 * shape a new root cluster takes and every style of the gallery starts
 * from. Never installed.
 */
#ifndef HAIR_HANG_H
#define HAIR_HANG_H

#include "context.h"

/* The head as the hair sees it: the mesh itself through its distances
 * when a closest point transform is attached to the model
 * (hair_collision_set); else, on the default scalp, the built-in head's
 * implicit surface (head.c); else the sphere fitted to the scalp (the
 * cranium it was wrapped over), grown to hold the scalp's bumps. */
typedef struct hair__head {
    float center[3]; /* the fitted sphere, cm */
    float radius;
    int32_t builtin; /* the scalp is the default one: the built-in head */
    const struct hair_cpt *cpt; /* attached: the mesh */
} hair__head;

/* The head of ctx. A scalp no sphere fits (flat, or nearly) gets a 9 cm
 * sphere under its middle. */
void hair__head_of(const hair_ctx *ctx, hair__head *h);
/* Signed distance of p from the head's surface (negative inside) and the
 * outward direction there (may be NULL). */
float hair__head_distance(const hair__head *h, const float p[3], float normal[3]);
/* Moves p out along the head's normal until it is `clearance` cm off it. */
void hair__head_keep_out(const hair__head *h, float p[3], float clearance);

/* How a skeleton hangs. Zero means none (or off) for every field but length. */
typedef struct hair__hang_desc {
    float length;     /* cm of skeleton */
    float droop;      /* how fast the direction turns toward gravity, per cm */
    float clearance;  /* cm the skeleton keeps off the head */
    float gravity[3]; /* the pull, not necessarily unit (down and a little back combs hair back) */
    float comb[3];    /* the direction the hair is combed at the root, in the
                         head's tangent plane there: a part, a sweep */
    float lift;       /* how much the first direction leaves along the normal (0: along the head) */
    float stiff;      /* cm at the root over which the droop grows from 0 to full (the root's spring) */
    float press;      /* how hard the comb presses the hair onto the head where it rests on it, per cm */
    float hold;       /* how much of gravity's pull the comb holds off there, [0, 1] */
    float level;      /* when below the root: the skeleton ends where it reaches this height y */
    int32_t has_level;
    float first;      /* cm: control point 1 at least this far along (up to half the
                         length): past the root's footprint, for short hair */
    float face;       /* > 0: the hair frames the face, kept this many head radii to either
                         side of its middle in front of it, below the brow */
    float layer[2];   /* S_B, the cross-section's depth along the head's normal over its
                         width, at the root and at the tip (hair lies in a layer, not a
                         tube); 0: as it is */
} hair__hang_desc;

/* Lays the skeleton of g from its root (points[0]) along the head and down:
 * integrated in fine steps, each turning the direction toward gravity (so
 * hair slides along the head where gravity presses it on and falls from
 * it where the head curves away), kept `clearance` off the head, then
 * resampled to the K control points at equal arc length (the first at
 * least `first` along). The frame turns with the first direction (normal0
 * across it, B along the head's normal, the twist W offset to match), so
 * the footprint on the scalp keeps mapping onto the cross-section: across
 * the comb stays across, and roots upstream of it lie on the outer side of
 * the layer; `layer` sets S_B. */
void hair__hang(const hair_ctx *ctx, const hair__head *h, hair_gc *g, const hair__hang_desc *d);
/* The frame of hair__hang for a skeleton laid along the head some other
 * way, n the scalp's normal at the root, layer as hair__hang_desc's. */
void hair__lay_frame(const hair_ctx *ctx, hair_gc *g, const float n[3], const float layer[2]);

#endif /* HAIR_HANG_H */
