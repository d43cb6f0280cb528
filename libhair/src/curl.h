/*
 * Curls (curl.c, paper §4.1 eq. 4's twist W(t), §5.1, Figure 1 step 2):
 * the turn a curled cluster gives everything it winds, evaluated at any t.
 * Never installed.
 */
#ifndef HAIR_CURL_H
#define HAIR_CURL_H

#include "context.h"

/* The strands must sample every turn of twist they carry this many times:
 * a curl whose turns per unit of t, summed along a branch, exceed
 * segments / HAIR__CURL_SEGMENTS_PER_TURN is refused. */
#define HAIR__CURL_SEGMENTS_PER_TURN 4

/* One curled cluster's field at a parameter t: its axis point C(t), the
 * axes U = S_N N and V = S_B B of its cross-section (eq. 4 without twist)
 * with 1/|U|^2 and 1/|V|^2, cos and sin of the curl's angle Omega(t), and
 * the offset H of its helix. A point p moves to p + (M(Omega) - I)(p - C) + H,
 * M turning (p - C)'s components along U and V by Omega as eq. 4's twist
 * turns theta: inside the scaled contour, not on a circle. */
typedef struct hair__curl_at {
    float C[4], U[4], V[4];
    float iu, iv;
    float c, s;
    float H[3];
} hair__curl_at;

/* 1 if the curl winds anything (turns or a helix). */
static inline int hair__curl_active(const hair__curl *c)
{
    return c->turns != 0 || c->radius > 0;
}

/* Omega(t) = 2 pi turns max(0, (t - ramp) / (1 - ramp)). */
float hair__curl_angle(const hair__curl *c, float t);
/* |turns| / (1 - ramp): turns per unit of t where the curl winds. */
float hair__curl_rate(const hair__curl *c);
/* Rate sums along branches, each summed from the root down (as a model
 * file's loader sums them, so both agree to the bit). The largest along
 * any branch through slot, with slot's curl replaced by `own` when not
 * NULL: what the strands of the leaves at or below slot must sample. */
float hair__curl_branch_rate(const hair_ctx *ctx, uint32_t slot, const hair__curl *own);
/* The sum from the root down to slot, slot included (0 for HAIR__NONE). */
float hair__curl_rate_to(const hair_ctx *ctx, uint32_t slot);
/* The largest of `base` (the sum down to slot) carried on down each branch
 * to a leaf strictly below slot; base itself for a leaf. */
float hair__curl_worst_below(const hair_ctx *ctx, uint32_t slot, float base);
/* The largest rate sum from any root to any leaf. */
float hair__curl_max_rate(const hair_ctx *ctx);

/* The curled clusters whose curls move a point of slot, innermost first:
 * slot itself when include_self, then its ancestors. Returns how many
 * (at most HAIR_MAX_DEPTH). */
uint32_t hair__curl_chain(const hair_ctx *ctx, uint32_t slot, int include_self, uint32_t *levels);

/* The field of curled cluster `level` at t from its skeleton and frames
 * (queries; the update reads its table instead, hair__curl_at_row). */
void hair__curl_field(const hair_ctx *ctx, uint32_t level, float t, hair__curl_at *f);
/* The field's angle and helix at t, for a field whose C, U, V, iu, iv are set. */
void hair__curl_set_angle(const hair__curl *cu, uint32_t K, float t, hair__curl_at *f);
/* The same from cos and sin of Omega(t) and of the phase, known already
 * (the update steps them along a strand instead of evaluating each). */
void hair__curl_set_turn(const hair__curl *cu, uint32_t K, float t, float c, float s, const float phase_cs[2], hair__curl_at *f);

/* C, U, V, iu, iv at t lerped from a table of T rows made by
 * hair__gc_tabulate_axes (C | U, iu | V, iv, 4 floats each). */
static inline void hair__curl_at_row(const float *tab, uint32_t T, float t, hair__curl_at *f)
{
    float u = t * (float)(T - 1), a;
    uint32_t i, k;
    const float *e0, *e1;
    if (!(u > 0)) u = 0;
    i = (uint32_t)u;
    if (i > T - 2) i = T - 2;
    a = u - (float)i;
    e0 = tab + (size_t)i * 12;
    e1 = e0 + 12;
    for (k = 0; k < 4; k++) {
        f->C[k] = e0[k] + a * (e1[k] - e0[k]);
        f->U[k] = e0[4 + k] + a * (e1[4 + k] - e0[4 + k]);
        f->V[k] = e0[8 + k] + a * (e1[8 + k] - e0[8 + k]);
    }
    f->iu = f->U[3];
    f->iv = f->V[3];
    f->C[3] = f->U[3] = f->V[3] = 0;
}

/* p moved by the field: p + (M(Omega) - I)(p - C) + H. */
static inline void hair__curl_move(const hair__curl_at *f, float p[3])
{
    const float d0 = p[0] - f->C[0], d1 = p[1] - f->C[1], d2 = p[2] - f->C[2];
    const float a = ((d0 * f->U[0] + d1 * f->U[1]) + d2 * f->U[2]) * f->iu;
    const float b = ((d0 * f->V[0] + d1 * f->V[1]) + d2 * f->V[2]) * f->iv;
    const float ka = (f->c - 1.0f) * a - f->s * b, kb = f->s * a + (f->c - 1.0f) * b;
    p[0] += (ka * f->U[0] + kb * f->V[0]) + f->H[0];
    p[1] += (ka * f->U[1] + kb * f->V[1]) + f->H[1];
    p[2] += (ka * f->U[2] + kb * f->V[2]) + f->H[2];
}

/* Where the curls of slot's chain put a point of slot at parameter t (its
 * own curl too when include_self: the helix moves its own axis). */
void hair__curl_world_point(const hair_ctx *ctx, uint32_t slot, float t, int include_self, float p[3]);
/* The inverse: the point of slot, before any curl, that lands on p. */
void hair__curl_base_point(const hair_ctx *ctx, uint32_t slot, float t, int include_self, float p[3]);
/* The frame of slot's skeleton at t as its ancestors' curls turn it
 * (C, T, N, B, 12 floats, orthonormal); slot's own curl moves C (helix)
 * but turns only what it winds, not the frame. */
void hair__curl_world_frame(const hair_ctx *ctx, uint32_t slot, float t, float frame[12]);
/* A displacement v of a point of slot at t, seen after its ancestors'
 * curls, as the displacement before them (what an edit must apply to a
 * skeleton so that its curled image moves by v). */
void hair__curl_base_vector(const hair_ctx *ctx, uint32_t slot, float t, float v[3]);

#endif /* HAIR_CURL_H */
