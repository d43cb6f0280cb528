/*
 * Symmetry: the head's sagittal plane and the mirror of a cluster, for the
 * edits (edit.c) and brush strokes (brush.c) that act on both sides of the
 * head at once (hair.h "symmetry"; an artist's tool beyond the paper's §5,
 * as in every groom tool today).
 *
 * The scalp's own frame places the plane: its u runs across the head from
 * one ear (-x) to the other (+x) and v from the hairline to the nape (the
 * default scalp and hair_scalp_fit both lay the grid out so, §4.2), so the
 * mirror of the scalp point (u, v) is (1 - u, v). In the world the plane is
 * the one that takes grid column i onto column cols-1-i: its normal the
 * summed P(cols-1-i, j) - P(i, j), through the mean of their midpoints. On
 * the default scalp that is x = 0 exactly.
 *
 * A cluster's mirror is found by its mirrored scalp position at the same
 * depth: the cluster whose scalp contour's centre lies nearest to (1 - u_c,
 * v_c), within HAIR__MIRROR_TOLERANCE of the smaller of the two contours'
 * radii, and each the other's nearest, so that mirrors pair one to one. A
 * cluster whose centre is its own mirror's (on the plane) is its own
 * mirror. Anything else has none, and the callers report it rather than
 * guess one.
 */
#include "symmetry.h"
#include "tree.h"
#include "vec.h"

/* How far a mirror's centre may lie from the mirrored centre, in the
 * smaller contour's radii: a tenth, tight enough that a neighbour is never
 * taken for the mirror, loose enough for a hand-placed pair. */
#define HAIR__MIRROR_TOLERANCE 0.1f

void hair__sagittal_plane(const hair_ctx *ctx, hair__plane *pl)
{
    const uint32_t cols = ctx->scalp_cols, rows = ctx->scalp_rows;
    float n[3] = {0, 0, 0}, d = 0;
    uint32_t i, j, pairs = 0;
    for (j = 0; j < rows; j++)
        for (i = 0; i < cols / 2; i++) {
            const float *a = ctx->scalp_points + 3 * (j * cols + i), *b = ctx->scalp_points + 3 * (j * cols + cols - 1 - i);
            n[0] += b[0] - a[0];
            n[1] += b[1] - a[1];
            n[2] += b[2] - a[2];
        }
    if (hair__normalize3(n) < 1e-6f) {
        /* a grid without width: the library's frame (x across the head) */
        n[0] = 1;
        n[1] = n[2] = 0;
    }
    for (j = 0; j < rows; j++)
        for (i = 0; i <= (cols - 1) / 2; i++) {
            const float *a = ctx->scalp_points + 3 * (j * cols + i), *b = ctx->scalp_points + 3 * (j * cols + cols - 1 - i);
            float mid[3];
            mid[0] = 0.5f * (a[0] + b[0]);
            mid[1] = 0.5f * (a[1] + b[1]);
            mid[2] = 0.5f * (a[2] + b[2]);
            d += hair__dot3(n, mid);
            pairs++;
        }
    memcpy(pl->n, n, sizeof n);
    pl->d = d / (float)pairs;
}

void hair__mirror_point(const hair__plane *pl, const float p[3], float out[3])
{
    const float s = 2 * (hair__dot3(pl->n, p) - pl->d);
    out[0] = p[0] - s * pl->n[0];
    out[1] = p[1] - s * pl->n[1];
    out[2] = p[2] - s * pl->n[2];
}

void hair__mirror_vector(const hair__plane *pl, const float v[3], float out[3])
{
    const float s = 2 * hair__dot3(pl->n, v);
    out[0] = v[0] - s * pl->n[0];
    out[1] = v[1] - s * pl->n[1];
    out[2] = v[2] - s * pl->n[2];
}

void hair__plane_part(const hair__plane *pl, const float v[3], float out[3])
{
    const float s = hair__dot3(pl->n, v);
    out[0] = v[0] - s * pl->n[0];
    out[1] = v[1] - s * pl->n[1];
    out[2] = v[2] - s * pl->n[2];
}

/* The live cluster of `depth` whose scalp centre is nearest (u, v), the
 * lowest slot on a tie; its squared distance in *d2. */
static uint32_t nearest_at(const hair_ctx *ctx, float u, float v, uint32_t depth, float *d2)
{
    uint32_t s, best = HAIR__NONE;
    float most = 3.4e38f;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const hair__scalp_contour *c = &ctx->scalp_contours[s];
        float du, dv;
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE) || ctx->nodes[s].depth != depth) continue;
        du = c->center[0] - u;
        dv = c->center[1] - v;
        if (du * du + dv * dv < most) {
            most = du * du + dv * dv;
            best = s;
        }
    }
    *d2 = most;
    return best;
}

uint32_t hair__mirror_of(const hair_ctx *ctx, uint32_t slot)
{
    const hair__scalp_contour *a = &ctx->scalp_contours[slot], *b;
    const uint32_t depth = ctx->nodes[slot].depth;
    float d2, back, r;
    uint32_t m = nearest_at(ctx, 1 - a->center[0], a->center[1], depth, &d2);
    if (m == HAIR__NONE) return HAIR__NONE;
    b = &ctx->scalp_contours[m];
    r = HAIR__MIRROR_TOLERANCE * (a->radius < b->radius ? a->radius : b->radius);
    if (!(d2 <= r * r)) return HAIR__NONE;
    if (m != slot && nearest_at(ctx, 1 - b->center[0], b->center[1], depth, &back) != slot) return HAIR__NONE;
    return m;
}

/* ---- public -------------------------------------------------------------------- */

hair_result hair_scalp_mirror_plane(const hair_ctx *ctx, float plane[4])
{
    hair__plane pl;
    if (!ctx || !plane) return HAIR_E_ARGUMENT;
    hair__sagittal_plane(ctx, &pl);
    memcpy(plane, pl.n, sizeof pl.n);
    plane[3] = pl.d;
    return HAIR_OK;
}

hair_result hair_cluster_mirror(const hair_ctx *ctx, hair_cluster c, hair_cluster *mirror)
{
    uint32_t s, m;
    if (mirror) mirror->id = 0;
    if (!mirror) return HAIR_E_ARGUMENT;
    if (!ctx || (s = hair__slot_of(ctx, c)) == HAIR__NONE) return HAIR_E_HANDLE;
    if ((m = hair__mirror_of(ctx, s)) == HAIR__NONE) return HAIR_E_NOT_FOUND;
    *mirror = hair__handle_of(ctx, m);
    return HAIR_OK;
}
