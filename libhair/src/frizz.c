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
 * phase phi is a whole number of vertices, fewer than one wave spans, so
 * that the strands of a leaf share one table of lattice intervals and
 * blends (hair__frizz_prepare) and a vertex costs a few multiplies. The
 * lattice and the phase come from the frizz's seed and the strand's root
 * sample alone (splitmix64 hashes), so a strand's frizz is the same on
 * every update, after a save and load, and wherever a reassignment puts it.
 * The root (ramp 0) stays on the scalp. A cluster has a frizz of its own
 * when its frequency is set (> 0); an amplitude of 0 then keeps its
 * ancestors' frizz off its strands.
 */
#include "frizz.h"
#include "journal.h"
#include "tree.h"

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

void hair__frizz_prepare(const hair__frizz *f, uint32_t count, hair__frizz_table *t)
{
    const float S = (float)(count - 1), inv_span = 1.0f / (1.0f - f->ramp);
    uint32_t i, j, per_wave;
    t->count = count;
    /* a strand's phase: a whole number of vertices, of those one wave spans */
    per_wave = (uint32_t)(S / f->frequency) + 1;
    t->phases = per_wave < count ? per_wave : count;
    for (i = 0; i < count + t->phases - 1; i++) {
        const float x = f->frequency * ((float)i / S);
        const uint32_t k = (uint32_t)x;
        const float a = x - (float)k;
        t->k[i] = (unsigned char)k;
        t->s[i] = a * a * (3.0f - 2.0f * a);
    }
    t->points = (uint32_t)t->k[count + t->phases - 2] + 2;
    /* vertex 0, the root, never moves */
    for (t->first = 1; t->first < count && !((float)t->first / S > f->ramp); t->first++) {}
    for (j = 0; j < count; j++) t->w[j] = j < t->first ? 0.0f : f->amplitude * (((float)j / S - f->ramp) * inv_span);
}

/* d less its part along the direction t (1e-30: a zero direction takes
 * nothing away, its dot being 0 too). */
static inline void take_along(float t0, float t1, float t2, float *dx, float *dy, float *dz)
{
    const float along = (*dx * t0 + *dy * t1 + *dz * t2) / (t0 * t0 + t1 * t1 + t2 * t2 + 1e-30f);
    *dx -= along * t0;
    *dy -= along * t1;
    *dz -= along * t2;
}

void hair__frizz_apply(const hair__frizz *f, const hair__frizz_table *t, uint32_t sample, float *verts)
{
    float lattice[HAIR__FRIZZ_LATTICE][3], dx[HAIR_MAX_SEGMENTS + 1], dy[HAIR_MAX_SEGMENTS + 1], dz[HAIR_MAX_SEGMENTS + 1];
    const uint64_t key = hair__mix64(((uint64_t)f->seed << 32) ^ (uint64_t)sample);
    const unsigned char *k;
    const float *s;
    const int n = (int)t->count - 1, f0 = (int)t->first;
    uint32_t i;
    int q;
    for (i = 0; i < t->points; i++) {
        const uint64_t h = hair__mix64(key + (uint64_t)(i + 1));
        lattice[i][0] = lattice_component(h, 0);
        lattice[i][1] = lattice_component(h, 21);
        lattice[i][2] = lattice_component(h, 42);
    }
    /* the strand's phase shifts it along the shared table */
    k = t->k + hair__mix64(key) % t->phases;
    s = t->s + (k - t->k);
    /* In passes without a dependency from one vertex to the next: the
     * noise; the part along the strand taken away (its direction at q from
     * the vertices before any frizz, q - 1 and q + 1); the displacement
     * added. */
    for (q = f0; q <= n; q++) {
        const float *l0 = lattice[k[q]], *l1 = lattice[k[q] + 1];
        dx[q] = t->w[q] * (l0[0] + s[q] * (l1[0] - l0[0]));
        dy[q] = t->w[q] * (l0[1] + s[q] * (l1[1] - l0[1]));
        dz[q] = t->w[q] * (l0[2] + s[q] * (l1[2] - l0[2]));
    }
    for (q = f0; q < n; q++) {
        const float *v = verts + 3 * q;
        take_along(v[3] - v[-3], v[4] - v[-2], v[5] - v[-1], dx + q, dy + q, dz + q);
    }
    if (f0 <= n) {
        /* the tip: its direction from the vertex before */
        const float *v = verts + 3 * n;
        take_along(v[0] - v[-3], v[1] - v[-2], v[2] - v[-1], dx + n, dy + n, dz + n);
    }
    for (q = f0; q <= n; q++) {
        float *v = verts + 3 * q;
        v[0] += dx[q];
        v[1] += dy[q];
        v[2] += dz[q];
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
