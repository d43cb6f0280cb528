/*
 * Frizz: noise on the strands of a cluster's sub-tree (an artist's tool
 * beyond the paper, applied where §4.3 generates the strands). A cluster's
 * own frizz, or its nearest ancestor's, displaces every vertex j of each of
 * its strands, t = j / S along the strand, by
 *
 *   d(t) = amplitude ramp(t) v(frequency t + phi),  ramp(t) = max(0, (t - r) / (1 - r)),
 *
 * v being smooth value noise: a random vector at every integer of its
 * argument, each component in [-1/sqrt 2, 1/sqrt 2], blended between them
 * by 3a^2 - 2a^3, with the part along the strand (its direction at the
 * vertex) taken away, so frizz bends strands without bunching them. The
 * lattice and the phase phi come from the frizz's seed and the strand's
 * root sample alone (splitmix64 hashes), so a strand's frizz is the same on
 * every update, after a save and load, and wherever a reassignment puts it.
 * The root (ramp 0) stays on the scalp. A cluster has a frizz of its own
 * when its frequency is set (> 0); an amplitude of 0 then keeps its
 * ancestors' frizz off its strands.
 */
#include "frizz.h"
#include "journal.h"
#include "tree.h"

/* Most lattice points a strand's noise uses: its argument runs over
 * [phi, frequency + phi), phi < 1. */
#define HAIR__FRIZZ_LATTICE ((uint32_t)HAIR__FRIZZ_MAX_FREQUENCY + 3u)

const hair__frizz *hair__frizz_of(const hair_ctx *ctx, uint32_t slot)
{
    uint32_t n;
    for (n = 0; slot != HAIR__NONE && n < HAIR_MAX_DEPTH; n++, slot = ctx->nodes[slot].parent)
        if (hair__frizz_own(&ctx->nodes[slot].frizz)) return &ctx->nodes[slot].frizz;
    return 0;
}

/* 21 bits of h from bit `shift` as a float in [-1/sqrt 2, 1/sqrt 2]. */
static float lattice_component(uint64_t h, unsigned shift)
{
    const float unit = (float)((h >> shift) & 0x1FFFFFu) * (1.0f / 2097152.0f);
    return 0.70710678f * (2.0f * unit - 1.0f);
}

void hair__frizz_apply(const hair__frizz *f, uint32_t sample, float *verts, uint32_t count)
{
    float lattice[HAIR__FRIZZ_LATTICE][3], prev[3], phi;
    const uint64_t key = hair__mix64(((uint64_t)f->seed << 32) ^ (uint64_t)sample);
    const uint32_t points = (uint32_t)f->frequency + 3u;
    const float S = (float)(count - 1), inv_span = 1.0f / (1.0f - f->ramp);
    uint32_t i, j;
    int c;
    if (count < 2) return;
    for (i = 0; i < points && i < HAIR__FRIZZ_LATTICE; i++) {
        const uint64_t h = hair__mix64(key + (uint64_t)(i + 1));
        lattice[i][0] = lattice_component(h, 0);
        lattice[i][1] = lattice_component(h, 21);
        lattice[i][2] = lattice_component(h, 42);
    }
    phi = (float)(hair__mix64(key) >> 40) * (1.0f / 16777216.0f);
    memcpy(prev, verts, sizeof prev);
    for (j = 1; j < count; j++) {
        float *v = verts + 3u * j, t = (float)j / S, w = (t - f->ramp) * inv_span, x, a, s, d[3], T[3], tt;
        const float *next = j + 1 < count ? v + 3 : v;
        uint32_t k;
        /* the strand's direction at j from the vertices before any frizz:
         * j - 1 (kept in prev) and j + 1 (not displaced yet) */
        for (c = 0; c < 3; c++) T[c] = next[c] - prev[c];
        memcpy(prev, v, sizeof prev);
        if (!(w > 0)) continue;
        x = f->frequency * t + phi;
        k = (uint32_t)x;
        if (k + 1 >= points) k = points - 2;
        a = x - (float)k;
        s = a * a * (3.0f - 2.0f * a);
        for (c = 0; c < 3; c++) d[c] = lattice[k][c] + s * (lattice[k + 1][c] - lattice[k][c]);
        tt = T[0] * T[0] + T[1] * T[1] + T[2] * T[2];
        if (tt > 0) {
            const float along = (d[0] * T[0] + d[1] * T[1] + d[2] * T[2]) / tt;
            for (c = 0; c < 3; c++) d[c] -= along * T[c];
        }
        w *= f->amplitude;
        for (c = 0; c < 3; c++) v[c] += w * d[c];
    }
}

hair_result hair__frizz_check(char *msg, size_t cap, const hair_frizz *f, const char *what)
{
    if (!hair__finite(f->amplitude) || f->amplitude < 0 || f->amplitude > HAIR__FRIZZ_MAX_AMPLITUDE)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: frizz.amplitude = %g must be in [0, 100] cm", what, (double)f->amplitude);
    if (!hair__finite(f->frequency) || !(f->frequency > 0) || f->frequency > HAIR__FRIZZ_MAX_FREQUENCY)
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: frizz.frequency = %g must be in (0, 64]", what, (double)f->frequency);
    if (!hair__finite(f->ramp) || f->ramp < 0 || !(f->ramp < 1))
        return hair__fail(msg, cap, HAIR_E_ARGUMENT, "%s: frizz.ramp = %g must be in [0, 1)", what, (double)f->ramp);
    return HAIR_OK;
}

void hair__frizz_set(hair_ctx *ctx, uint32_t slot, const hair__frizz *f)
{
    hair__frizz *own = &ctx->nodes[slot].frizz;
    hair__touch(ctx, slot);
    if (f && hair__frizz_own(f)) *own = *f;
    else memset(own, 0, sizeof *own);
    hair__mark_subtree_dirty(ctx, slot);
}

void hair_frizz_init(hair_frizz *f)
{
    if (!f) return;
    memset(f, 0, sizeof *f);
    f->struct_size = (uint32_t)sizeof *f;
    f->frequency = 6.0f;
    f->ramp = 0.2f;
    f->seed = 1;
}

hair_result hair_cluster_set_frizz(hair_ctx *ctx, hair_cluster c, const hair_frizz *f)
{
    hair_frizz d;
    hair__frizz own;
    uint32_t slot;
    hair_result r;
    if (!ctx) return HAIR_E_ARGUMENT;
    if ((r = hair__check_idle(ctx, "hair_cluster_set_frizz")) != HAIR_OK) return r;
    if ((r = hair__check_cluster(ctx, c, &slot)) != HAIR_OK) return r;
    memset(&own, 0, sizeof own);
    if (f) {
        hair_frizz_init(&d);
        if (f->struct_size < 8) return hair__fail(HAIR__MSG(ctx), HAIR_E_ARGUMENT, "hair_cluster_set_frizz: f is not initialised (hair_frizz_init)");
        memcpy(&d, f, f->struct_size < sizeof d ? f->struct_size : sizeof d);
        if ((r = hair__frizz_check(HAIR__MSG(ctx), &d, "hair_cluster_set_frizz")) != HAIR_OK) return r;
        own.amplitude = d.amplitude;
        own.frequency = d.frequency;
        own.ramp = d.ramp;
        own.seed = d.seed;
    }
    if (!memcmp(&own, &ctx->nodes[slot].frizz, sizeof own)) return HAIR_OK; /* nothing changes: no undo step */
    hair__journal_open(ctx, 0);
    hair__frizz_set(ctx, slot, &own);
    hair__journal_close(ctx);
    return HAIR_OK;
}

hair_result hair_cluster_get_frizz(const hair_ctx *ctx, hair_cluster c, int32_t inherited, hair_frizz *out)
{
    uint32_t s = hair__slot_of(ctx, c);
    const hair__frizz *f;
    if (!out) return HAIR_E_ARGUMENT;
    hair_frizz_init(out);
    out->amplitude = 0;
    if (s == HAIR__NONE) return HAIR_E_HANDLE;
    f = inherited ? hair__frizz_of(ctx, s) : (hair__frizz_own(&ctx->nodes[s].frizz) ? &ctx->nodes[s].frizz : 0);
    if (!f) return HAIR_E_NOT_FOUND;
    out->amplitude = f->amplitude;
    out->frequency = f->frequency;
    out->ramp = f->ramp;
    out->seed = f->seed;
    return HAIR_OK;
}
