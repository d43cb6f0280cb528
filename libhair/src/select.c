/*
 * Selection (paper §5.3): the control point nearest to a ray (a screen
 * pick) or inside a sphere, clusters in a scalp-space rectangle or lasso,
 * and the depth filter ("display only the clusters of depth < 2"). Tree
 * traversal is in tree.c. Every query only reads the model.
 */
#include "tree.h"
#include "curl.h"
#include "vec.h"

static int passes(const hair__node *nd, uint32_t depth_limit)
{
    return (nd->flags & HAIR__NODE_ALIVE) && (depth_limit == 0 || nd->depth < depth_limit);
}

/* Control point k of slot where it is seen: turned by the curls of its
 * branch (curl.c), as hair_cluster_eval draws it. */
static void seen_point(const hair_ctx *ctx, uint32_t s, uint32_t k, int curled, float p[3])
{
    memcpy(p, ctx->gcs[s].points[k], 3 * sizeof(float));
    if (curled) hair__curl_world_point(ctx, s, (float)k / (float)(ctx->K - 1), 1, p);
}

int32_t hair_cluster_visible(const hair_ctx *ctx, hair_cluster c, uint32_t depth_limit)
{
    uint32_t s = hair__slot_of(ctx, c);
    return s != HAIR__NONE && passes(&ctx->nodes[s], depth_limit);
}

hair_result hair_select_ray(const hair_ctx *ctx, const float origin[3], const float dir[3], float radius, uint32_t depth_limit, hair_pick *out)
{
    float dd, best_d = 3.4e38f, best_t = 3.4e38f;
    uint32_t s, k, best_s = HAIR__NONE, best_k = 0;
    if (!ctx || !origin || !dir || !out) return HAIR_E_ARGUMENT;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!hair__finite_n(origin, 3) || !hair__finite_n(dir, 3) || !hair__finite(radius) || !(radius > 0)) return HAIR_E_ARGUMENT;
    dd = hair__dot3(dir, dir);
    if (!(dd > 0)) return HAIR_E_ARGUMENT;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        uint32_t levels[HAIR_MAX_DEPTH];
        int curled;
        if (!passes(&ctx->nodes[s], depth_limit)) continue;
        curled = hair__curl_chain(ctx, s, 1, levels) > 0;
        for (k = 0; k < ctx->K; k++) {
            float p[3], v[3], t, q[3], d;
            seen_point(ctx, s, k, curled, p);
            v[0] = p[0] - origin[0];
            v[1] = p[1] - origin[1];
            v[2] = p[2] - origin[2];
            t = hair__dot3(v, dir) / dd;
            if (t < 0) t = 0; /* behind the eye: distance from the eye */
            q[0] = v[0] - t * dir[0];
            q[1] = v[1] - t * dir[1];
            q[2] = v[2] - t * dir[2];
            d = sqrtf(hair__dot3(q, q));
            if (d > radius) continue;
            /* nearest to the ray; among equals, nearest to the eye */
            if (d < best_d || (d == best_d && t < best_t)) {
                best_d = d;
                best_t = t;
                best_s = s;
                best_k = k;
            }
        }
    }
    if (best_s == HAIR__NONE) return HAIR_E_NOT_FOUND;
    out->cluster = hair__handle_of(ctx, best_s);
    out->control_point = best_k;
    out->distance = best_d;
    out->ray_t = best_t;
    return HAIR_OK;
}

static void emit(const hair_ctx *ctx, uint32_t s, hair_cluster *out, uint32_t cap, uint32_t *n)
{
    if (out && *n < cap) out[*n] = hair__handle_of(ctx, s);
    (*n)++;
}

hair_result hair_select_sphere(const hair_ctx *ctx, const float center[3], float radius, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count)
{
    uint32_t s, k, n = 0;
    if (count) *count = 0;
    if (!ctx || !center || !count) return HAIR_E_ARGUMENT;
    if (!hair__finite_n(center, 3) || !hair__finite(radius) || radius < 0) return HAIR_E_ARGUMENT;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        uint32_t levels[HAIR_MAX_DEPTH];
        int curled;
        if (!passes(&ctx->nodes[s], depth_limit)) continue;
        curled = hair__curl_chain(ctx, s, 1, levels) > 0;
        for (k = 0; k < ctx->K; k++) {
            float p[3], v[3];
            seen_point(ctx, s, k, curled, p);
            v[0] = p[0] - center[0];
            v[1] = p[1] - center[1];
            v[2] = p[2] - center[2];
            if (hair__dot3(v, v) <= radius * radius) {
                emit(ctx, s, out, cap, &n);
                break;
            }
        }
    }
    *count = n;
    return HAIR_OK;
}

hair_result hair_select_rect(const hair_ctx *ctx, float u0, float v0, float u1, float v1, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count)
{
    uint32_t s, n = 0;
    float t;
    if (count) *count = 0;
    if (!ctx || !count) return HAIR_E_ARGUMENT;
    if (!hair__finite(u0) || !hair__finite(v0) || !hair__finite(u1) || !hair__finite(v1)) return HAIR_E_ARGUMENT;
    if (u0 > u1) { t = u0; u0 = u1; u1 = t; }
    if (v0 > v1) { t = v0; v0 = v1; v1 = t; }
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const float *c = ctx->scalp_contours[s].center;
        if (passes(&ctx->nodes[s], depth_limit) && c[0] >= u0 && c[0] <= u1 && c[1] >= v0 && c[1] <= v1) emit(ctx, s, out, cap, &n);
    }
    *count = n;
    return HAIR_OK;
}

/* Even-odd rule: the number of polygon edges a ray to +u crosses. */
static int inside_polygon(const float *uv, uint32_t n, float u, float v)
{
    uint32_t i, j;
    int in = 0;
    for (i = 0, j = n - 1; i < n; j = i++) {
        float ui = uv[2 * i], vi = uv[2 * i + 1], uj = uv[2 * j], vj = uv[2 * j + 1];
        if ((vi > v) != (vj > v) && u < (uj - ui) * (v - vi) / (vj - vi) + ui) in = !in;
    }
    return in;
}

hair_result hair_select_lasso(const hair_ctx *ctx, const float *uv, uint32_t points, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count)
{
    uint32_t s, n = 0;
    if (count) *count = 0;
    if (!ctx || !uv || !count || points < 3 || points > 4096) return HAIR_E_ARGUMENT;
    if (!hair__finite_n(uv, 2 * points)) return HAIR_E_ARGUMENT;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        const float *c = ctx->scalp_contours[s].center;
        if (passes(&ctx->nodes[s], depth_limit) && inside_polygon(uv, points, c[0], c[1])) emit(ctx, s, out, cap, &n);
    }
    *count = n;
    return HAIR_OK;
}
