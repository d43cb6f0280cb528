/*
 * Partings: polylines in scalp space that hair ownership never crosses
 * (paper §4.4: the owner search "allows the user to design and tune the
 * tiling and subdivision patterns", Figure 10b, and a Voronoi tiling alone
 * "may be problematic when precise controls for hair grouping are desired
 * (e.g., for parting)"). A strand and a cluster centre are on one side of
 * the partings when the straight scalp-space segment between them crosses
 * none; owner.c asks that of every candidate owner, tree.c of every move of
 * a subdivided child's centre.
 *
 * The crossing test: the segment crosses a parting's edge when the edge's
 * ends lie on two sides of the segment's line and the segment's ends
 * strictly on two sides of the edge's line (orientations in double, from
 * the floats as they are). A polyline vertex on the segment's line counts
 * as lying on its negative side, for both edges that meet there, so a
 * segment through a vertex where the parting passes from one side to the
 * other is not let through between the two edges. A segment that ends on a
 * parting (a root exactly on the line) crosses nothing.
 */
#include "parting.h"
#include "journal.h"

void hair__partings_reset(hair_ctx *ctx)
{
    memset(ctx->partings, 0, sizeof(hair__parting) * HAIR_MAX_PARTINGS);
    ctx->parting_count = 0;
}

/* Orientation of c against the line a->b: > 0 left, < 0 right. */
static double orient(double ax, double ay, double bx, double by, double cx, double cy)
{
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/* One parting against the segment. */
static int parting_crossed(const hair__parting *pt, float u0, float v0, float u1, float v1)
{
    const float lo_u = u0 < u1 ? u0 : u1, hi_u = u0 < u1 ? u1 : u0, lo_v = v0 < v1 ? v0 : v1, hi_v = v0 < v1 ? v1 : v0;
    uint32_t k;
    int side_prev;
    if (hi_u < pt->box[0] || lo_u > pt->box[2] || hi_v < pt->box[1] || lo_v > pt->box[3]) return 0;
    side_prev = orient(u0, v0, u1, v1, pt->uv[0][0], pt->uv[0][1]) > 0;
    for (k = 1; k < pt->points; k++) {
        const float *a = pt->uv[k - 1], *b = pt->uv[k];
        const int side = orient(u0, v0, u1, v1, b[0], b[1]) > 0;
        const int straddles = side != side_prev;
        side_prev = side;
        if (!straddles) continue;
        /* the edge's box against the segment's: most edges end here */
        if ((a[0] < lo_u && b[0] < lo_u) || (a[0] > hi_u && b[0] > hi_u) || (a[1] < lo_v && b[1] < lo_v) || (a[1] > hi_v && b[1] > hi_v)) continue;
        {
            const double s0 = orient(a[0], a[1], b[0], b[1], u0, v0), s1 = orient(a[0], a[1], b[0], b[1], u1, v1);
            if ((s0 > 0 && s1 < 0) || (s0 < 0 && s1 > 0)) return 1;
        }
    }
    return 0;
}

uint32_t hair__parting_crossed(const hair_ctx *ctx, float u0, float v0, float u1, float v1)
{
    uint32_t i;
    for (i = 0; i < ctx->parting_count; i++)
        if (parting_crossed(&ctx->partings[i], u0, v0, u1, v1)) return i;
    return HAIR__NONE;
}

/* ---- the calls ------------------------------------------------------------------ */

static hair_result check_points(hair_ctx *ctx, const float *uv, uint32_t points, const char *what)
{
    uint32_t i;
    if (!uv) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: uv is NULL", what);
    if (points < 2 || points > HAIR_MAX_PARTING_POINTS)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: points = %u must be in 2..%u (a polyline)", what, points, (unsigned)HAIR_MAX_PARTING_POINTS);
    for (i = 0; i < 2 * points; i++)
        if (!hair__finite(uv[i]) || uv[i] < 0 || uv[i] > 1)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: uv[%u] (point %u, %s) = %g must be finite and in [0, 1]", what, i, i / 2,
                              i % 2 ? "v" : "u", (double)uv[i]);
    return HAIR_OK;
}

void hair__parting_make(hair__parting *pt, const float *uv, uint32_t points)
{
    uint32_t k;
    memset(pt, 0, sizeof *pt);
    pt->points = points;
    memcpy(pt->uv, uv, sizeof(float) * 2 * points);
    pt->box[0] = pt->box[2] = uv[0];
    pt->box[1] = pt->box[3] = uv[1];
    for (k = 1; k < points; k++) {
        if (uv[2 * k] < pt->box[0]) pt->box[0] = uv[2 * k];
        if (uv[2 * k] > pt->box[2]) pt->box[2] = uv[2 * k];
        if (uv[2 * k + 1] < pt->box[1]) pt->box[1] = uv[2 * k + 1];
        if (uv[2 * k + 1] > pt->box[3]) pt->box[3] = uv[2 * k + 1];
    }
}

hair_result hair_parting_add(hair_ctx *ctx, const float *uv, uint32_t points, uint32_t *index)
{
    hair_result r;
    uint32_t i;
    if (index) *index = 0;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_parting_add")) != HAIR_OK) return r;
    if ((r = check_points(ctx, uv, points, "hair_parting_add")) != HAIR_OK) return r;
    if (ctx->parting_count >= HAIR_MAX_PARTINGS)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_parting_add: the model has %u partings, the most it holds (HAIR_MAX_PARTINGS)",
                          ctx->parting_count);
    i = ctx->parting_count;
    hair__journal_open(ctx, 0);
    hair__touch_area(ctx, HAIR__AREA_PARTING, i);
    hair__parting_make(&ctx->partings[i], uv, points);
    ctx->parting_count = i + 1;
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    if (index) *index = i;
    return HAIR_OK;
}

static hair_result check_index(hair_ctx *ctx, uint32_t index, const char *what)
{
    if (index >= ctx->parting_count)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "%s: index = %u, the model has %u parting%s", what, index, ctx->parting_count,
                          ctx->parting_count == 1 ? "" : "s");
    return HAIR_OK;
}

hair_result hair_parting_set(hair_ctx *ctx, uint32_t index, const float *uv, uint32_t points)
{
    hair__parting pt;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_parting_set")) != HAIR_OK) return r;
    if ((r = check_index(ctx, index, "hair_parting_set")) != HAIR_OK) return r;
    if ((r = check_points(ctx, uv, points, "hair_parting_set")) != HAIR_OK) return r;
    hair__parting_make(&pt, uv, points);
    if (!memcmp(&pt, &ctx->partings[index], sizeof pt)) return HAIR_OK; /* no undo step */
    hair__journal_open(ctx, 0);
    hair__touch_area(ctx, HAIR__AREA_PARTING, index);
    ctx->partings[index] = pt;
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

hair_result hair_parting_remove(hair_ctx *ctx, uint32_t index)
{
    hair_result r;
    uint32_t i;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_parting_remove")) != HAIR_OK) return r;
    if ((r = check_index(ctx, index, "hair_parting_remove")) != HAIR_OK) return r;
    hair__journal_open(ctx, 0);
    for (i = index; i < ctx->parting_count; i++) hair__touch_area(ctx, HAIR__AREA_PARTING, i);
    for (i = index; i + 1 < ctx->parting_count; i++) ctx->partings[i] = ctx->partings[i + 1];
    memset(&ctx->partings[ctx->parting_count - 1], 0, sizeof(hair__parting));
    ctx->parting_count--;
    hair__journal_close(ctx);
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

uint32_t hair_parting_count(const hair_ctx *ctx)
{
    return ctx ? ctx->parting_count : 0;
}

int32_t hair_parting_get(const hair_ctx *ctx, uint32_t index, float *uv, uint32_t cap)
{
    const hair__parting *pt;
    if (!ctx || index >= ctx->parting_count) return HAIR_E_ARGUMENT;
    pt = &ctx->partings[index];
    if (uv) {
        if (cap < pt->points) return HAIR_E_CAPACITY;
        memcpy(uv, pt->uv, sizeof(float) * 2 * pt->points);
    }
    return (int32_t)pt->points;
}

int32_t hair_parting_between(const hair_ctx *ctx, float u0, float v0, float u1, float v1)
{
    uint32_t i;
    if (!ctx || !hair__finite(u0) || !hair__finite(v0) || !hair__finite(u1) || !hair__finite(v1)) return HAIR_E_ARGUMENT;
    i = hair__parting_crossed(ctx, u0, v0, u1, v1);
    return i == HAIR__NONE ? HAIR_E_NOT_FOUND : (int32_t)i;
}
