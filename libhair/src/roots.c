/*
 * Explicit strand roots: a model may carry its strands' roots itself
 * instead of sampling them (paper §4.3 samples them uniformly on the scalp).
 * A model fitted to strands made elsewhere (fit.c) needs this so that its
 * strand i is the input's strand i: each root has its scalp (u, v), its tip
 * length factor eta, and the (r, theta) its strand takes in the leaf it was
 * fitted in. Ownership is still decided by FINDOWNEROFHAIRSTRAND
 * (appendix B, owner.c); while the owner is that leaf the strand keeps the
 * fitted (r, theta), under any other owner (after the tree was changed
 * there) it takes appendix B's (r_h, theta_h) as every sampled strand does.
 *
 * The roots are part of the model (hashed, saved in the ROOT chunk of a
 * model file, docs/model-format.md) but not of the undo history: like the
 * strand settings they change only through hair_strands_set_roots, a fit,
 * a load or a built-in style.
 */
#include "roots.h"
#include "scalp.h"
#include "tree.h"
#include "trig.h"

#define ROOT_MAX_R 1e6f

void hair__roots_clear(hair_ctx *ctx)
{
    if (ctx->root_count) {
        ctx->root_count = 0;
        ctx->roots_dirty = 1;
        ctx->owners_dirty = 1;
    }
}

void hair__roots_sample(hair_ctx *ctx)
{
    const uint32_t n = ctx->strands.count;
    uint32_t j;
    for (j = 0; j < n; j++) {
        ctx->sample_uv[2 * j] = ctx->root_uv[2 * j];
        ctx->sample_uv[2 * j + 1] = ctx->root_uv[2 * j + 1];
        ctx->sample_xi[j] = 0;
        hair__scalp_eval(ctx, ctx->root_uv[2 * j], ctx->root_uv[2 * j + 1], ctx->sample_root + 3 * j, 0, 0);
    }
    ctx->sampled = n;
    ctx->roots_dirty = 0;
    ctx->owners_dirty = 1;
    ctx->owners_full = 1; /* new roots: no strand keeps its last shape (owner.c) */
}

void hair__roots_apply(hair_ctx *ctx, uint32_t i, uint32_t j, uint32_t o)
{
    ctx->out_eta[i] = ctx->root_eta[j];
    if (ctx->root_owner[j] && ctx->root_owner[j] == hair__handle_of(ctx, o).id) {
        float s, c;
        ctx->out_r[i] = ctx->root_r[j];
        ctx->out_theta[i] = ctx->root_theta[j];
        hair__sincos(ctx->root_theta[j], &s, &c);
        ctx->out_sin[i] = s;
        ctx->out_cos[i] = c;
    }
}

/* The fault of one root, or NULL: the checks shared by the API and the
 * model file. */
static const char *root_fault(float u, float v, float eta, float r, float theta)
{
    if (!hair__finite(u) || !hair__finite(v) || u < 0 || u > 1 || v < 0 || v > 1) return "uv must be finite and inside [0,1]^2";
    if (!hair__finite(eta) || !(eta > 0) || eta > 1) return "eta must be in (0, 1]";
    if (!hair__finite(r) || r < 0 || r > ROOT_MAX_R) return "r must be in [0, 1e6]";
    if (!hair__finite(theta)) return "theta is not finite";
    return NULL;
}

void hair_strand_root_init(hair_strand_root *root)
{
    if (!root) return;
    memset(root, 0, sizeof *root);
    root->uv[0] = root->uv[1] = 0.5f;
    root->eta = 1.0f;
}

hair_result hair_strands_set_roots(hair_ctx *ctx, const hair_strand_root *roots, uint32_t count)
{
    uint32_t j;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_strands_set_roots")) != HAIR_OK) return r;
    if (count && !roots) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_set_roots: roots is NULL with count = %u", count);
    if (count > ctx->desc.max_strands)
        return hair__fail(HAIR__MSG(ctx), HAIR_E_CAPACITY, "hair_strands_set_roots: count = %u exceeds max_strands = %u", count, ctx->desc.max_strands);
    for (j = 0; j < count; j++) {
        const hair_strand_root *t = &roots[j];
        const char *why = root_fault(t->uv[0], t->uv[1], t->eta, t->r, t->theta);
        if (why)
            return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_strands_set_roots: root %u: %s (uv %g %g, eta %g, r %g, theta %g)", j, why, (double)t->uv[0],
                              (double)t->uv[1], (double)t->eta, (double)t->r, (double)t->theta);
    }
    for (j = 0; j < count; j++) {
        ctx->root_uv[2 * j] = roots[j].uv[0];
        ctx->root_uv[2 * j + 1] = roots[j].uv[1];
        ctx->root_eta[j] = roots[j].eta;
        ctx->root_r[j] = roots[j].r;
        ctx->root_theta[j] = hair__angle_2pi(roots[j].theta);
        ctx->root_owner[j] = roots[j].owner.id;
    }
    ctx->root_count = count;
    if (count) ctx->strands.count = count;
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
    return HAIR_OK;
}

uint32_t hair_strands_root_count(const hair_ctx *ctx)
{
    return ctx ? ctx->root_count : 0;
}

hair_result hair_strands_get_roots(const hair_ctx *ctx, uint32_t first, uint32_t count, hair_strand_root *out)
{
    uint32_t j;
    if (!ctx || (count && !out)) return HAIR_E_ARGUMENT;
    if (first > ctx->root_count || count > ctx->root_count - first) return HAIR_E_ARGUMENT;
    for (j = 0; j < count; j++) {
        hair_strand_root *t = &out[j];
        const uint32_t i = first + j;
        t->uv[0] = ctx->root_uv[2 * i];
        t->uv[1] = ctx->root_uv[2 * i + 1];
        t->eta = ctx->root_eta[i];
        t->r = ctx->root_r[i];
        t->theta = ctx->root_theta[i];
        t->owner.id = ctx->root_owner[i];
    }
    return HAIR_OK;
}

/* ---- the ROOT chunk: u32 count, u32 record_bytes, then per root f32 u, v,
 * eta, r, theta and u32 owner ---------------------------------------------- */

void hair__roots_write(const hair_ctx *ctx, hair__wr *w)
{
    uint32_t j;
    hair__wr_u32(w, ctx->root_count);
    hair__wr_u32(w, HAIR__ROOT_RECORD);
    for (j = 0; j < ctx->root_count; j++) {
        hair__wr_f32s(w, ctx->root_uv + 2 * j, 2);
        hair__wr_f32(w, ctx->root_eta[j]);
        hair__wr_f32(w, ctx->root_r[j]);
        hair__wr_f32(w, ctx->root_theta[j]);
        hair__wr_u32(w, ctx->root_owner[j]);
    }
}

hair_result hair__roots_check(const unsigned char *p, size_t size, uint32_t strands, size_t *at, char *msg, size_t cap)
{
    uint32_t count, rec, j;
    *at = 0;
    if (size < 8) {
        return hair__fail(msg, cap, HAIR_E_FORMAT, "ROOT chunk of %u bytes, at least 8 expected", (unsigned)size);
    }
    count = hair__get_u32(p);
    rec = hair__get_u32(p + 4);
    if (count < 1 || count > (1u << 22) || count < strands) {
        return hair__fail(msg, cap, HAIR_E_FORMAT, "ROOT.count = %u must be in 1..4194304 and >= STRD.count = %u", count, strands);
    }
    *at = 4;
    if (rec < HAIR__ROOT_RECORD || rec > 4096 || (rec & 3u)) {
        return hair__fail(msg, cap, HAIR_E_FORMAT, "ROOT.record_bytes = %u must be a multiple of 4 in %u..4096", rec, HAIR__ROOT_RECORD);
    }
    if ((uint64_t)size != 8u + (uint64_t)count * rec) {
        *at = 0;
        return hair__fail(msg, cap, HAIR_E_FORMAT, "ROOT chunk of %u bytes, %u roots of %u bytes need %u", (unsigned)size, count, rec,
                        (unsigned)(8u + (uint64_t)count * rec));
    }
    for (j = 0; j < count; j++) {
        const unsigned char *q = p + 8 + (size_t)j * rec;
        float u = hair__get_f32(q), v = hair__get_f32(q + 4), eta = hair__get_f32(q + 8), r = hair__get_f32(q + 12), th = hair__get_f32(q + 16);
        uint32_t owner = hair__get_u32(q + 20);
        const char *why = root_fault(u, v, eta, r, th);
        *at = 8 + (size_t)j * rec;
        if (!why && !(th >= 0 && th < HAIR__TWO_PI)) why = "theta must be in [0, 2 pi)";
        if (!why && owner != 0 && (owner & 0xFFFFu) == 0) why = "owner is not a handle";
        if (why) {
            return hair__fail(msg, cap, HAIR_E_FORMAT, "root %u: %s (uv %g %g, eta %g, r %g, theta %g, owner 0x%x)", j, why, (double)u, (double)v, (double)eta, (double)r,
                            (double)th, owner);
        }
    }
    return HAIR_OK;
}

void hair__roots_read(hair_ctx *ctx, const unsigned char *p)
{
    const uint32_t count = hair__get_u32(p), rec = hair__get_u32(p + 4);
    uint32_t j;
    p += 8;
    for (j = 0; j < count; j++, p += rec) {
        ctx->root_uv[2 * j] = hair__get_f32(p);
        ctx->root_uv[2 * j + 1] = hair__get_f32(p + 4);
        ctx->root_eta[j] = hair__get_f32(p + 8);
        ctx->root_r[j] = hair__get_f32(p + 12);
        ctx->root_theta[j] = hair__get_f32(p + 16);
        ctx->root_owner[j] = hair__get_u32(p + 20);
    }
    ctx->root_count = count;
}
