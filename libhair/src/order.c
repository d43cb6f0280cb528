/*
 * Visibility ordering (paper §6, after Levoy and Whitted 1985): the depth
 * range of all segments is sliced by planes perpendicular to the view
 * direction; every segment goes into the bin holding its farthest end, and
 * the bins are emptied far to near, a counting sort with no comparisons.
 * Drawn in that order with depth writes off, antialiased lines blend
 * correctly; views change little from frame to frame, so an application
 * re-runs this periodically.
 *
 * Segment ids: strand * S + first vertex (S segments per strand); with a
 * level of detail the segment runs from that vertex to the next drawn one
 * (hair_lod.segment_step vertices further on, or the tip).
 */
#include "order.h"
#include "vec.h"

void hair_lod_init(hair_lod *l)
{
    if (!l) return;
    memset(l, 0, sizeof *l);
    l->struct_size = (uint32_t)sizeof *l;
    l->segment_step = 1;
    l->alpha = 0.5f;
}

int hair__lod_keep(const hair_ctx *ctx, const hair_lod *lod, uint32_t strand)
{
    return !lod || !lod->max_strands || ctx->out_sample[strand] < lod->max_strands;
}

uint32_t hair__lod_step(const hair_lod *lod)
{
    return lod && lod->segment_step > 1 ? lod->segment_step : 1u;
}

size_t hair_order_scratch_size(uint32_t bins)
{
    return bins ? sizeof(uint32_t) * ((size_t)bins + 1) : 0;
}

hair_result hair_order_segments(const hair_ctx *ctx, const float eye[3], const float view_dir[3], uint32_t bins, const hair_lod *lod,
                                uint32_t *out, uint32_t cap, uint32_t *count, void *scratch, size_t scratch_bytes)
{
    const uint32_t S = ctx ? ctx->strands.segments : 0, vps = S + 1, step = hair__lod_step(lod);
    uint32_t *bin = (uint32_t *)scratch, i, j, n = 0, b, pass;
    float dir[3], dmin = 3.4e38f, dmax = -3.4e38f, scale;
    if (count) *count = 0;
    if (!ctx || !eye || !view_dir || !count || bins < 1 || bins > (1u << 24)) return HAIR_E_ARGUMENT;
    if (!hair__finite_n(eye, 3) || !hair__finite_n(view_dir, 3)) return HAIR_E_ARGUMENT;
    if (!scratch || scratch_bytes < hair_order_scratch_size(bins)) return HAIR_E_MEMORY;
    memcpy(dir, view_dir, sizeof dir);
    if (hair__normalize3(dir) == 0) return HAIR_E_ARGUMENT;
    /* depth range of the segment ends that are drawn */
    for (i = 0; i < ctx->owned; i++) {
        const float *p = ctx->positions + (size_t)i * vps * 3;
        if (!hair__lod_keep(ctx, lod, i)) continue;
        /* depth along the view direction up to a constant (the eye's),
         * which the bins do not need */
        for (j = 0; j < vps; j++) {
            const float *q = p + 3 * j;
            float d = q[0] * dir[0] + q[1] * dir[1] + q[2] * dir[2];
            if (d < dmin) dmin = d;
            if (d > dmax) dmax = d;
        }
        n += (S + step - 1) / step;
    }
    *count = n;
    if (!out) return HAIR_OK;
    if (cap < n) return HAIR_E_CAPACITY;
    if (!n) return HAIR_OK;
    scale = dmax > dmin ? (float)bins / (dmax - dmin) : 0.0f;
    memset(bin, 0, sizeof(uint32_t) * ((size_t)bins + 1));
    /* two passes (count, then scatter), each computing every vertex's depth
     * once per strand; segments are keyed by their farthest end, and bins
     * are numbered from far (0) to near */
    for (pass = 0; pass < 2; pass++) {
        for (i = 0; i < ctx->owned; i++) {
            const float *p = ctx->positions + (size_t)i * vps * 3;
            float depth[HAIR_MAX_SEGMENTS + 1];
            if (!hair__lod_keep(ctx, lod, i)) continue;
            for (j = 0; j < vps; j++) {
                const float *q = p + 3 * j;
                depth[j] = q[0] * dir[0] + q[1] * dir[1] + q[2] * dir[2];
            }
            for (j = 0; j < S; j += step) {
                float d0 = depth[j], d1 = depth[j + step < S ? j + step : S], dd = d0 > d1 ? d0 : d1;
                uint32_t k = (uint32_t)((dmax - dd) * scale);
                b = k >= bins ? bins - 1 : k;
                if (pass == 0) bin[b + 1]++;
                else out[bin[b]++] = i * S + j;
            }
        }
        if (pass == 0)
            for (b = 1; b <= bins; b++) bin[b] += bin[b - 1]; /* starts of each bin */
    }
    return HAIR_OK;
}
