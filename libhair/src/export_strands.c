/*
 * The strands an export writes, shared by every format (export_*.c): the
 * level of detail (the strands whose root sample index is below
 * max_strands: the roots are a low-discrepancy sequence, so any such
 * prefix is an even subset of the scalp, §4.3; and the segment count, by
 * uniform Catmull-Rom resampling through the generated vertices, as
 * strand.c resamples eq. 4's control points), units and up axis, and
 * strand colours (§6's cluster colours). No paper section: exports are for
 * other tools.
 */
#include "export.h"
#include "strand.h"
#include "tree.h"

void hair_export_desc_init(hair_export_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->scale = 1.0f;
    d->width = 0.01f;
    d->up_axis = HAIR_UP_Y;
}

/* Uniform Catmull-Rom weights at u in [0, n-1] of the points P(i-1..i+2). */
static void cr_weights(float u, uint32_t n, uint32_t *seg, float w[4])
{
    uint32_t i = (uint32_t)u;
    float t, t2, t3;
    if (i > n - 2) i = n - 2;
    t = u - (float)i;
    t2 = t * t;
    t3 = t2 * t;
    *seg = i;
    w[0] = 0.5f * (-t + 2.0f * t2 - t3);
    w[1] = 0.5f * (2.0f - 5.0f * t2 + 3.0f * t3);
    w[2] = 0.5f * (t + 4.0f * t2 - 3.0f * t3);
    w[3] = 0.5f * (-t2 + t3);
}

hair_result hair__export_begin(const hair_ctx *ctx, const hair_export_desc *desc, uint32_t out_vps, const char *what, char *msg, size_t msg_cap,
                               hair__export *e)
{
    hair_export_desc d;
    uint32_t s, i, j;
    memset(e, 0, sizeof *e);
    e->msg = msg;
    e->msg_cap = msg_cap;
    if (ctx->update_open) return hair__fail(msg, msg_cap, HAIR_E_STATE, "%s: an update is open", what);
    hair_export_desc_init(&d);
    if (desc) {
        if (desc->struct_size < 8) return hair__fail(msg, msg_cap, HAIR_E_ARGUMENT, "%s: desc is not initialised (hair_export_desc_init)", what);
        memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
        d.struct_size = (uint32_t)sizeof d;
    }
    if (d.segments > HAIR_MAX_SEGMENTS)
        return hair__fail(msg, msg_cap, HAIR_E_ARGUMENT, "%s: segments = %u must be 0 (as generated) or 1..256", what, d.segments);
    if (!hair__finite(d.scale) || !(d.scale > 0) || d.scale > 1e6f)
        return hair__fail(msg, msg_cap, HAIR_E_ARGUMENT, "%s: scale = %g must be in (0, 1e6]", what, (double)d.scale);
    if (!hair__finite(d.width) || !(d.width > 0) || d.width > 1e3f)
        return hair__fail(msg, msg_cap, HAIR_E_ARGUMENT, "%s: width = %g must be in (0, 1000] cm", what, (double)d.width);
    if (d.up_axis != HAIR_UP_Y && d.up_axis != HAIR_UP_Z)
        return hair__fail(msg, msg_cap, HAIR_E_ARGUMENT, "%s: up_axis = %d is not HAIR_UP_Y or HAIR_UP_Z", what, (int)d.up_axis);
    /* exports write the strands as they are: they must be current */
    if (ctx->roots_dirty || ctx->owners_dirty)
        return hair__fail(msg, msg_cap, HAIR_E_STATE, "%s: the strands are out of date (call hair_update first)", what);
    for (s = 0; s < ctx->desc.max_clusters; s++)
        if ((ctx->nodes[s].flags & HAIR__NODE_ALIVE) && ctx->nodes[s].first_child == HAIR__NONE && ctx->nodes[s].strand_count &&
            hair__leaf_stale(ctx, s))
            return hair__fail(msg, msg_cap, HAIR_E_STATE, "%s: the strands are out of date (call hair_update first)", what);
    e->ctx = ctx;
    e->d = d;
    e->in_vps = ctx->strands.segments + 1;
    e->out_vps = out_vps ? out_vps : (d.segments ? d.segments + 1 : e->in_vps);
    e->identity = e->out_vps == e->in_vps;
    for (i = 0; i < ctx->owned; i++) {
        if (d.max_strands && ctx->out_sample[i] >= d.max_strands) continue;
        e->count++;
        if (!e->any_color) {
            float rgb[3];
            hair_cluster c = hair__handle_of(ctx, ctx->out_owner[i]);
            if (hair_cluster_get_color(ctx, c, rgb) == HAIR_OK) e->any_color = 1;
        }
    }
    for (j = 0; j < e->out_vps; j++) {
        float u = e->out_vps > 1 ? (float)j * (float)(e->in_vps - 1) / (float)(e->out_vps - 1) : 0.0f;
        cr_weights(u, e->in_vps, &e->seg[j], e->w[j]);
    }
    return HAIR_OK;
}

uint32_t hair__export_next(const hair__export *e, uint32_t i)
{
    const hair_ctx *ctx = e->ctx;
    while (i < ctx->owned && e->d.max_strands && ctx->out_sample[i] >= e->d.max_strands) i++;
    return i;
}

void hair__export_strand(const hair__export *e, uint32_t i, float *out)
{
    const hair_ctx *ctx = e->ctx;
    const uint32_t n = e->in_vps;
    const float *p = ctx->positions + (size_t)i * n * 3;
    const float s = e->d.scale;
    uint32_t j, c;
    for (j = 0; j < e->out_vps; j++) {
        float v[3];
        if (e->identity) {
            v[0] = p[3 * j];
            v[1] = p[3 * j + 1];
            v[2] = p[3 * j + 2];
        } else {
            const uint32_t k = e->seg[j];
            const float *w = e->w[j];
            for (c = 0; c < 3; c++) {
                float p1 = p[3 * k + c], p2 = p[3 * (k + 1) + c];
                /* phantom end points 2P0 - P1 and 2Pn-1 - Pn-2 */
                float p0 = k > 0 ? p[3 * (k - 1) + c] : 2.0f * p1 - p2;
                float p3 = k + 2 < n ? p[3 * (k + 2) + c] : 2.0f * p2 - p1;
                v[c] = (w[0] * p0 + w[1] * p1) + (w[2] * p2 + w[3] * p3);
            }
        }
        if (e->d.up_axis == HAIR_UP_Z) {
            /* a quarter turn about x: y up becomes z up */
            float y = v[1];
            v[1] = -v[2];
            v[2] = y;
        }
        out[3 * j] = v[0] * s;
        out[3 * j + 1] = v[1] * s;
        out[3 * j + 2] = v[2] * s;
    }
}

void hair__export_color(const hair__export *e, uint32_t i, float rgb[3])
{
    hair_cluster c = hair__handle_of(e->ctx, e->ctx->out_owner[i]);
    if (hair_cluster_get_color(e->ctx, c, rgb) != HAIR_OK) {
        rgb[0] = HAIR__EXPORT_BROWN_R;
        rgb[1] = HAIR__EXPORT_BROWN_G;
        rgb[2] = HAIR__EXPORT_BROWN_B;
    }
}

float hair__export_width(const hair__export *e)
{
    return e->d.width * e->d.scale;
}

