/* The density map (density.c) and the root thinning it drives (owner.c):
 * painted density gives per-region root counts in proportion, every prefix
 * of the roots stays evenly spread by it, zero is bald, a stroke's values
 * are the ones computed by hand, a change regenerates only what it must and
 * equals a full regeneration bit for bit, undo and cancel are byte-exact,
 * and the map survives a save. */
#include "test.h"

#define N HAIR_DENSITY_MAP_SIZE
#define CELLS HAIR_DENSITY_MAP_CELLS

/* A context with one root cluster whose contour covers the whole scalp, so
 * that every root the map keeps has an owner. */
static hair_ctx *covered_ctx(uint32_t strands)
{
    hair_ctx_desc d;
    hair_strand_desc sd;
    hair_ctx *ctx;
    hair_ctx_desc_init(&d);
    d.max_strands = strands;
    d.max_segments = 8;
    ctx = test_ctx_new(&d);
    if (!ctx) return NULL;
    if (!test_root_at(ctx, 0.5f, 0.5f, 0.9f, 10.0f).id) return NULL;
    hair_strands_get_desc(ctx, &sd);
    sd.count = strands;
    sd.segments = 8;
    if (hair_strands_configure(ctx, &sd) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* Owned strands whose root lies in [u0, u1) x [v0, v1) and whose sample
 * index is below `prefix` (0: all). */
static uint32_t roots_in(const hair_ctx *ctx, float u0, float v0, float u1, float v1, uint32_t prefix)
{
    hair_strands_view v;
    uint32_t i, n = 0;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        if (hair_strand_get_info(ctx, i, &si) != HAIR_OK) continue;
        if (prefix && si.sample >= prefix) continue;
        if (si.root_uv[0] >= u0 && si.root_uv[0] < u1 && si.root_uv[1] >= v0 && si.root_uv[1] < v1) n++;
    }
    return n;
}

/* The three bands of the map the proportion tests paint: u < 1/3 at 1, the
 * middle third at 0.5, the last third at 0.2 (cell columns 0..41, 42..84,
 * 85..127). */
static const float band_density[3] = {1.0f, 0.5f, 0.2f};
static float *banded_map(void)
{
    float *m = (float *)malloc(sizeof(float) * CELLS);
    uint32_t i;
    if (!m) return NULL;
    for (i = 0; i < CELLS; i++) {
        uint32_t col = i % N;
        m[i] = band_density[col < 42 ? 0 : (col < 85 ? 1 : 2)];
    }
    return m;
}

/* The band interiors, a cell and a half clear of the blends between. */
static void band_range(int b, float *u0, float *u1)
{
    static const float edge[4] = {0.0f, 42.0f / N, 85.0f / N, 1.0f};
    *u0 = edge[b] + (b ? 1.5f / N : 0.0f);
    *u1 = edge[b + 1] - (b < 2 ? 1.5f / N : 0.0f);
}

static void density_map_set_get_and_refused(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    float *m = (float *)malloc(sizeof(float) * CELLS), *back = (float *)malloc(sizeof(float) * CELLS), got;
    hair_undo_state us;
    uint64_t h0, h1;
    uint32_t i;
    CHECK(ctx && m && back);
    CHECK(!hair_density_is_set(ctx));
    CHECK_OK(hair_density_get(ctx, back, CELLS));
    for (i = 0; i < CELLS; i++) CHECK(back[i] == 1.0f);
    h0 = hair_model_hash(ctx);
    for (i = 0; i < CELLS; i++) m[i] = (float)((i * 37u) % 101u) / 100.0f;
    CHECK_OK(hair_density_set(ctx, m, CELLS));
    CHECK(hair_density_is_set(ctx));
    CHECK_OK(hair_density_get(ctx, back, CELLS));
    CHECK(!memcmp(m, back, sizeof(float) * CELLS));
    h1 = hair_model_hash(ctx);
    CHECK(h1 != h0);
    /* the lookup: a cell centre gives the cell, bilinear between */
    CHECK_OK(hair_density_eval(ctx, 5.5f / N, 3.5f / N, &got));
    CHECK(got == m[3 * N + 5]);
    CHECK_OK(hair_density_eval(ctx, 6.0f / N, 3.5f / N, &got));
    CHECK_NEAR(got, 0.5 * (m[3 * N + 5] + m[3 * N + 6]), 1e-6);
    /* refused, naming the cell and value, and nothing changes */
    m[3 * N + 5] = NAN;
    CHECK(hair_density_set(ctx, m, CELLS) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "values[389] (cell 5, 3) = nan") != NULL, "message: %s", hair_ctx_message(ctx));
    m[3 * N + 5] = 1.5f;
    CHECK(hair_density_set(ctx, m, CELLS) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "= 1.5 must be in [0, 1]") != NULL);
    m[3 * N + 5] = -0.25f;
    CHECK(hair_density_set(ctx, m, CELLS) == HAIR_E_ARGUMENT);
    CHECK(hair_density_set(ctx, m, CELLS - 1) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "count = 16383 must be 16384") != NULL);
    CHECK(hair_density_set(ctx, NULL, CELLS) == HAIR_E_ARGUMENT);
    CHECK(hair_density_get(ctx, back, CELLS - 1) == HAIR_E_CAPACITY);
    CHECK(hair_density_eval(ctx, NAN, 0, &got) == HAIR_E_ARGUMENT);
    CHECK(hair_model_hash(ctx) == h1);
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps == 1);
    /* setting what is set is no step; clearing is one, and undo brings the map back */
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK_OK(hair_density_set(ctx, m, CELLS));
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps == 1);
    CHECK_OK(hair_density_clear(ctx));
    CHECK(!hair_density_is_set(ctx) && hair_model_hash(ctx) == h0);
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_density_get(ctx, back, CELLS));
    CHECK(!memcmp(m, back, sizeof(float) * CELLS) && hair_model_hash(ctx) == h1);
    CHECK_OK(hair_undo(ctx));
    CHECK(!hair_density_is_set(ctx) && hair_model_hash(ctx) == h0);
    /* a new model has none */
    CHECK_OK(hair_redo(ctx));
    hair_model_clear(ctx);
    CHECK(!hair_density_is_set(ctx));
    free(m);
    free(back);
}

/* One dab of a stroke, computed by hand: radius 10 cells, strength 0.5,
 * linear falloff, value 0 over 1, centred on cell (64, 64)'s centre. */
static void density_stroke_hand_computed(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_density_stroke_desc sd;
    float *m = (float *)malloc(sizeof(float) * CELLS);
    const float c = 64.5f / N;
    int di;
    CHECK(ctx && m);
    hair_density_stroke_desc_init(&sd);
    CHECK(sd.radius == 0.05f && sd.value == 0.0f && sd.strength == 1.0f && sd.falloff == HAIR_FALLOFF_SMOOTH);
    sd.radius = 10.0f / N;
    sd.strength = 0.5f;
    sd.falloff = HAIR_FALLOFF_LINEAR;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK(hair_density_stroke_is_open(ctx));
    CHECK_OK(hair_density_stroke_step(ctx, c, c, 1.0f));
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    /* along the row: 1 - 0.5 (1 - d / r) inside, 1 at and beyond the rim */
    for (di = -12; di <= 12; di++) {
        double d = fabs((double)di) / 10.0, want = d < 1 ? 1.0 - 0.5 * (1.0 - d) : 1.0;
        CHECK_NEAR(m[64 * N + 64 + di], want, 2e-6);
    }
    /* off the row: (3, 4) cells away is 5 cells, half the radius */
    CHECK_NEAR(m[(64 + 4) * N + 64 + 3], 0.75, 2e-6);
    /* a second dab at the same place adds nothing (the stroke's largest
     * weight counts), a weaker one nothing either */
    CHECK_OK(hair_density_stroke_step(ctx, c, c, 1.0f));
    CHECK_OK(hair_density_stroke_step(ctx, c, c, 0.3f));
    CHECK(hair_density_eval(ctx, c, c, &m[0]) == HAIR_OK && m[0] == 0.5f);
    /* a stronger one (pressure 1 is the most): the same; a dab half a
     * radius on moves the cells nearer it further */
    CHECK_OK(hair_density_stroke_step(ctx, c + 5.0f / N, c, 1.0f));
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK_NEAR(m[64 * N + 69], 0.5, 2e-6);
    CHECK_NEAR(m[64 * N + 64], 0.5, 2e-6);
    CHECK_NEAR(m[64 * N + 66], 0.6, 2e-6); /* max(1 - 0.5 * 0.8, 1 - 0.5 * 0.7) */
    CHECK_OK(hair_density_stroke_end(ctx));
    CHECK(!hair_density_stroke_is_open(ctx));
    /* the next stroke starts from the painted values: strength 1, constant,
     * paints the value itself */
    sd.falloff = HAIR_FALLOFF_CONSTANT;
    sd.strength = 1.0f;
    sd.value = 0.3f;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, c, c, 1.0f));
    CHECK_OK(hair_density_stroke_end(ctx));
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK(m[64 * N + 64] == 0.3f && m[64 * N + 73] == 0.3f);
    CHECK_NEAR(m[64 * N + 75], 0.8, 2e-6); /* beyond it: the first stroke's second dab, 6 cells off */
    /* smooth falloff at half the radius: 1 - 3/4 + 2/8 = 0.5 */
    sd.falloff = HAIR_FALLOFF_SMOOTH;
    sd.value = 0.0f;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, 20.5f / N, 20.5f / N, 1.0f));
    CHECK_OK(hair_density_stroke_end(ctx));
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK_NEAR(m[20 * N + 25], 0.5, 2e-6);
    CHECK(m[20 * N + 20] == 0.0f);
    free(m);
}

static void density_stroke_refused(void)
{
    hair_ctx *ctx = test_ctx_example_sized(3, 2000, 8);
    hair_density_stroke_desc sd;
    hair_subdivide_desc sub;
    uint64_t h;
    uint32_t n;
    CHECK(ctx);
    h = hair_model_hash(ctx);
    hair_density_stroke_desc_init(&sd);
    CHECK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 1) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(ctx), "no density stroke is open") != NULL);
    CHECK(hair_density_stroke_end(ctx) == HAIR_E_STATE);
    CHECK(hair_density_stroke_cancel(ctx) == HAIR_E_STATE);
    sd.radius = 0;
    CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "radius = 0 must be in (0, 1]"));
    sd.radius = 0.1f;
    sd.value = NAN;
    CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "value = nan"));
    sd.value = 0;
    sd.strength = 1.01f;
    CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "strength = 1.01"));
    sd.strength = 1;
    sd.falloff = HAIR_FALLOFF_COUNT;
    CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "falloff = 5"));
    sd.falloff = HAIR_FALLOFF_SMOOTH;
    CHECK(hair_density_stroke_begin(ctx, NULL) == HAIR_E_ARGUMENT);
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_STATE);
    CHECK(hair_density_stroke_step(ctx, NAN, 0.5f, 1) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "(u, v) = (nan, 0.5)"));
    CHECK(hair_density_stroke_step(ctx, 0.5f, 3.0f, 1) == HAIR_E_ARGUMENT);
    CHECK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 1.5f) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "pressure = 1.5"));
    /* the model is busy while the stroke is open; the update is not */
    hair_subdivide_desc_init(&sub);
    CHECK(hair_cluster_subdivide(ctx, hair_cluster_first_root(ctx), &sub, NULL, 0) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(ctx), "a density stroke is open") != NULL);
    CHECK(hair_undo(ctx) == HAIR_E_STATE);
    CHECK(hair_density_clear(ctx) == HAIR_E_STATE);
    CHECK_OK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 1));
    CHECK_OK(hair_update_prepare(ctx, &n));
    CHECK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 1) == HAIR_E_STATE && strstr(hair_ctx_message(ctx), "an update is open"));
    CHECK(hair_density_stroke_end(ctx) == HAIR_E_STATE);
    CHECK_OK(hair_update_range(ctx, 0, n));
    CHECK_OK(hair_update_finish(ctx));
    CHECK_OK(hair_density_stroke_cancel(ctx));
    CHECK(hair_model_hash(ctx) == h);
    /* a stroke that paints nothing (off the scalp, or at zero pressure) is no step */
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, -1.5f, -1.5f, 1));
    CHECK_OK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 0));
    CHECK_OK(hair_density_stroke_end(ctx));
    {
        hair_undo_state us;
        hair_undo_get_state(ctx, &us);
        CHECK(us.undo_steps == 0 && hair_model_hash(ctx) == h);
    }
}

/* Painted density d gives a region d times the roots per unit of (u, v)
 * it has at density 1, within 10% on 10,000 strands, for the whole set of
 * roots and for every prefix of the root sequence (the level of detail's
 * first n samples). */
static void density_counts_in_proportion(void)
{
    hair_ctx *ctx = covered_ctx(10000);
    float *m = banded_map();
    static const uint32_t prefixes[] = {1000, 2500, 5000, 7500, 0};
    uint32_t before, p;
    int b;
    CHECK(ctx && m);
    before = roots_in(ctx, 0, 0, 1, 1, 0);
    CHECK_MSG(before == 10000, "the covering cluster owns %u of 10000 roots", before);
    CHECK_OK(hair_density_set(ctx, m, CELLS));
    CHECK_OK(hair_update(ctx));
    for (p = 0; p < sizeof prefixes / sizeof prefixes[0]; p++) {
        const uint32_t n = prefixes[p] ? prefixes[p] : 10000;
        double per_area[3];
        for (b = 0; b < 3; b++) {
            float u0, u1;
            double expect;
            uint32_t got;
            band_range(b, &u0, &u1);
            got = roots_in(ctx, u0, 0, u1, 1, prefixes[p]);
            expect = (double)n * (u1 - u0) * band_density[b];
            per_area[b] = got / (double)(u1 - u0);
            CHECK_MSG(fabs(got - expect) <= 0.1 * expect, "prefix %u, band %d (density %.1f): %u roots, %.0f expected", n, b,
                      (double)band_density[b], got, expect);
        }
        /* the ratios themselves, band against band */
        CHECK_MSG(fabs(per_area[1] / per_area[0] - 0.5) <= 0.05 && fabs(per_area[2] / per_area[0] - 0.2) <= 0.02,
                  "prefix %u: densities %.3f and %.3f of the first band's, 0.5 and 0.2 painted", n, per_area[1] / per_area[0],
                  per_area[2] / per_area[0]);
    }
    printf("  density: bands of 1, 0.5, 0.2 keep %u, %u, %u of 10000 roots\n", roots_in(ctx, 0, 0, 42.0f / N, 1, 0),
           roots_in(ctx, 42.0f / N, 0, 85.0f / N, 1, 0), roots_in(ctx, 85.0f / N, 0, 1, 1, 0));
    free(m);
}

/* Every prefix of the thinned roots is evenly spread, not only its count
 * per band: over a grid of 8 x 8 boxes the count in each box of a prefix
 * stays within a few roots of the expected one, as the low-discrepancy
 * sequence does without a map, and far below what random thinning leaves. */
static void density_prefix_evenly_spread(void)
{
    hair_ctx *ctx = covered_ctx(10000);
    float *m = banded_map();
    uint32_t prefix, worst_prefix = 0;
    double worst = 0;
    CHECK(ctx && m);
    CHECK_OK(hair_density_set(ctx, m, CELLS));
    CHECK_OK(hair_update(ctx));
    for (prefix = 2000; prefix <= 10000; prefix += 2000) {
        int bi, bj;
        for (bj = 0; bj < 8; bj++)
            for (bi = 0; bi < 8; bi++) {
                const float u0 = bi / 8.0f, u1 = (bi + 1) / 8.0f, v0 = bj / 8.0f, v1 = (bj + 1) / 8.0f;
                double expect = 0, dev;
                int k;
                uint32_t got = roots_in(ctx, u0, v0, u1, v1, prefix);
                /* the expected count: the prefix times the box's density mass */
                for (k = 0; k < 16; k++) {
                    float dd;
                    CHECK_OK(hair_density_eval(ctx, u0 + (u1 - u0) * (k + 0.5f) / 16, 0.5f, &dd));
                    expect += dd / 16;
                }
                expect *= (double)prefix / 64;
                dev = fabs(got - expect) / sqrt(expect);
                if (dev > worst) {
                    worst = dev;
                    worst_prefix = prefix;
                }
            }
    }
    /* random thinning deviates by about 1 standard deviation (sqrt of the
     * count) per box and over 320 boxes reaches 3; the sequence stays
     * well below */
    printf("  density: worst box of every 2000-root prefix %.2f standard deviations off (prefix %u)\n", worst, worst_prefix);
    CHECK_MSG(worst < 2.0, "a box of prefix %u is %.2f standard deviations off its expected count", worst_prefix, worst);
    free(m);
}

/* Painting zero makes a bald disc; the roots away from it are the same
 * roots as before. */
static void density_zero_is_bald(void)
{
    hair_ctx *ctx = covered_ctx(10000);
    hair_density_stroke_desc sd;
    hair_strands_view v;
    float *uv_before = (float *)malloc(sizeof(float) * 2 * 10000);
    unsigned char *kept = (unsigned char *)calloc(10000, 1);
    uint32_t i, inside = 0, new_far = 0, lost = 0, lost_far = 0;
    const float cu = 0.4f, cv = 0.6f, R = 0.15f, margin = 1.5f / N;
    CHECK(ctx && kept && uv_before);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        kept[si.sample] = 1;
        memcpy(uv_before + 2 * si.sample, si.root_uv, sizeof si.root_uv);
    }
    hair_density_stroke_desc_init(&sd);
    sd.radius = R;
    sd.falloff = HAIR_FALLOFF_CONSTANT;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, cu, cv, 1.0f));
    CHECK_OK(hair_density_stroke_end(ctx));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        float du, dv, d;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        du = si.root_uv[0] - cu;
        dv = si.root_uv[1] - cv;
        d = sqrtf(du * du + dv * dv);
        if (d < R - margin) inside++;
        if (!kept[si.sample]) new_far++; /* no root appears anywhere */
        kept[si.sample] = 2;
    }
    CHECK_MSG(inside == 0, "%u strands grow inside the bald disc", inside);
    CHECK_MSG(new_far == 0, "%u roots are new", new_far);
    /* the roots kept before and not now: those of the disc, no others */
    for (i = 0; i < 10000; i++) {
        float du = uv_before[2 * i] - cu, dv = uv_before[2 * i + 1] - cv;
        if (kept[i] != 1) continue;
        lost++;
        if (sqrtf(du * du + dv * dv) > R + margin) lost_far++;
    }
    CHECK_MSG(lost > 0 && lost_far == 0, "%u roots went bald, %u of them away from the disc", lost, lost_far);
    free(kept);
    free(uv_before);
}

/* A copy of the strand buffer and each strand's sample and owner. */
typedef struct snapshot {
    float *pos;
    uint32_t *sample, *owner;
    uint32_t count, vps;
} snapshot;

static int snap(const hair_ctx *ctx, snapshot *s)
{
    hair_strands_view v;
    uint32_t i;
    hair_strands_get_view(ctx, &v);
    s->count = v.strand_count;
    s->vps = v.vertices_per_strand;
    s->pos = (float *)malloc(sizeof(float) * 3 * v.strand_count * v.vertices_per_strand + 1);
    s->sample = (uint32_t *)malloc(sizeof(uint32_t) * v.strand_count + 1);
    s->owner = (uint32_t *)malloc(sizeof(uint32_t) * v.strand_count + 1);
    if (!s->pos || !s->sample || !s->owner) return 0;
    memcpy(s->pos, v.positions, sizeof(float) * 3 * v.strand_count * v.vertices_per_strand);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info si;
        if (hair_strand_get_info(ctx, i, &si) != HAIR_OK) return 0;
        s->sample[i] = si.sample;
        s->owner[i] = si.owner.id;
    }
    return 1;
}

static int snap_equal(const snapshot *a, const snapshot *b)
{
    return a->count == b->count && a->vps == b->vps && !memcmp(a->pos, b->pos, sizeof(float) * 3 * a->count * a->vps) &&
           !memcmp(a->sample, b->sample, sizeof(uint32_t) * a->count) && !memcmp(a->owner, b->owner, sizeof(uint32_t) * a->count);
}

static void snap_free(snapshot *s)
{
    free(s->pos);
    free(s->sample);
    free(s->owner);
}

/* A stroke painted sample by sample with an update after each, as the demo
 * does: each update regenerates only the leaves that gain or lose strands,
 * and the end result is the full regeneration's bit for bit (a second
 * model given the same map before its first update). Undo and redo give
 * both pictures back exactly, and cancel puts everything back. */
static void density_stroke_regenerates_only_what_it_must(void)
{
    hair_ctx *ctx = test_ctx_example_sized(7, 10000, 40), *fresh = test_ctx_new(NULL);
    hair_example_desc ex;
    hair_density_stroke_desc sd;
    snapshot before, after, full, again;
    float *m = (float *)malloc(sizeof(float) * CELLS);
    uint32_t step, n, most = 0, pending;
    uint64_t h0, h1;
    CHECK(ctx && fresh && m);
    hair_example_desc_init(&ex);
    ex.seed = 7;
    CHECK_OK(hair_example_build(fresh, &ex)); /* no update yet: its first is a full one */
    CHECK(snap(ctx, &before));
    h0 = hair_model_hash(ctx);
    hair_density_stroke_desc_init(&sd);
    sd.radius = 0.06f;
    sd.value = 0.1f;
    sd.strength = 0.9f;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    for (step = 0; step < 12; step++) {
        CHECK_OK(hair_density_stroke_step(ctx, 0.3f + 0.03f * (float)step, 0.45f + 0.01f * (float)step, 1.0f));
        CHECK_OK(hair_update_prepare(ctx, &n));
        pending = hair_update_pending(ctx);
        if (pending > most) most = pending;
        CHECK_OK(hair_update_range(ctx, 0, n));
        CHECK_OK(hair_update_finish(ctx));
    }
    CHECK_OK(hair_density_stroke_end(ctx));
    h1 = hair_model_hash(ctx);
    CHECK(h1 != h0);
    printf("  density: a stroke sample regenerated at most %u of %u strands\n", most, before.count);
    CHECK_MSG(most > 0 && most < before.count / 5, "a stroke sample regenerated %u of %u strands", most, before.count);
    CHECK(snap(ctx, &after));
    CHECK(after.count < before.count);
    /* the full regeneration of the same map */
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK_OK(hair_density_set(fresh, m, CELLS));
    CHECK(hair_update_prepare(fresh, &n) == HAIR_OK && hair_update_pending(fresh) == n);
    CHECK_OK(hair_update_range(fresh, 0, n));
    CHECK_OK(hair_update_finish(fresh));
    CHECK(snap(fresh, &full));
    CHECK_MSG(snap_equal(&after, &full), "the stroke's strands differ from a full regeneration of its map");
    /* one undo step for the whole stroke, byte-exact both ways */
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_update(ctx));
    CHECK(snap(ctx, &again));
    CHECK_MSG(snap_equal(&again, &before), "undo did not give the strands before the stroke back");
    snap_free(&again);
    CHECK_OK(hair_redo(ctx));
    CHECK(hair_model_hash(ctx) == h1);
    CHECK_OK(hair_update(ctx));
    CHECK(snap(ctx, &again));
    CHECK_MSG(snap_equal(&again, &after), "redo did not give the stroke's strands back");
    snap_free(&again);
    /* cancel: bit for bit, the strands too */
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, 0.7f, 0.7f, 1.0f));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_density_stroke_cancel(ctx));
    CHECK(hair_model_hash(ctx) == h1);
    CHECK_OK(hair_update(ctx));
    CHECK(snap(ctx, &again));
    CHECK(snap_equal(&again, &after));
    snap_free(&again);
    snap_free(&before);
    snap_free(&after);
    snap_free(&full);
    free(m);
}

/* Without undo journal the stroke still cancels bit for bit. */
static void density_cancel_without_journal(void)
{
    hair_ctx_desc d;
    hair_ctx *ctx;
    hair_density_stroke_desc sd;
    float *m = (float *)malloc(sizeof(float) * CELLS), *back = (float *)malloc(sizeof(float) * CELLS);
    uint32_t i;
    CHECK(m && back);
    hair_ctx_desc_init(&d);
    d.undo_bytes = HAIR_UNDO_DISABLED;
    ctx = test_ctx_new(&d);
    CHECK(ctx);
    for (i = 0; i < CELLS; i++) m[i] = (float)(i % 7) / 7.0f;
    CHECK_OK(hair_density_set(ctx, m, CELLS));
    hair_density_stroke_desc_init(&sd);
    sd.radius = 0.3f;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, 0.5f, 0.5f, 1));
    CHECK_OK(hair_density_stroke_cancel(ctx));
    CHECK_OK(hair_density_get(ctx, back, CELLS));
    CHECK(!memcmp(m, back, sizeof(float) * CELLS));
    free(m);
    free(back);
}

/* The map is saved with the model (a DENS chunk) and loads back as it was;
 * a model without one saves as it always did. */
static void density_saved_and_loaded(void)
{
    hair_ctx *ctx = test_ctx_example_sized(5, 3000, 12), *other = test_ctx_new(NULL);
    hair_density_stroke_desc sd;
    size_t n0, n1, w;
    unsigned char *b0, *b1;
    char msg[256];
    snapshot a, b;
    float *m = (float *)malloc(sizeof(float) * CELLS), *back = (float *)malloc(sizeof(float) * CELLS);
    CHECK(ctx && other && m && back);
    n0 = hair_model_save_size(ctx);
    b0 = (unsigned char *)malloc(n0);
    CHECK(b0 && hair_model_save(ctx, b0, n0, &w, msg, sizeof msg) == HAIR_OK);
    hair_density_stroke_desc_init(&sd);
    sd.radius = 0.2f;
    sd.value = 0.25f;
    CHECK_OK(hair_density_stroke_begin(ctx, &sd));
    CHECK_OK(hair_density_stroke_step(ctx, 0.5f, 0.4f, 1));
    CHECK_OK(hair_density_stroke_end(ctx));
    CHECK_OK(hair_update(ctx));
    n1 = hair_model_save_size(ctx);
    CHECK(n1 == n0 + 12 + 8 + 4 * CELLS);
    b1 = (unsigned char *)malloc(n1);
    CHECK(b1 && hair_model_save(ctx, b1, n1, &w, msg, sizeof msg) == HAIR_OK);
    CHECK_OK(hair_model_load(other, b1, n1));
    CHECK(hair_model_hash(other) == hair_model_hash(ctx));
    CHECK_OK(hair_density_get(ctx, m, CELLS));
    CHECK_OK(hair_density_get(other, back, CELLS));
    CHECK(!memcmp(m, back, sizeof(float) * CELLS));
    CHECK_OK(hair_update(other));
    CHECK(snap(ctx, &a) && snap(other, &b));
    CHECK_MSG(snap_equal(&a, &b), "the loaded model's strands differ");
    snap_free(&a);
    snap_free(&b);
    /* cleared again, the file is the one of before, byte for byte */
    CHECK_OK(hair_density_clear(ctx));
    CHECK(hair_model_save_size(ctx) == n0);
    CHECK_OK(hair_model_save(ctx, b1, n1, &w, msg, sizeof msg));
    CHECK(w == n0 && !memcmp(b0, b1, n0));
    free(b0);
    free(b1);
    free(m);
    free(back);
}

/* A model with explicit roots (a fitted one) grows every root's strand
 * whatever the map says; back on sampled roots the map thins them again. */
static void density_leaves_explicit_roots_alone(void)
{
    hair_ctx *ctx = covered_ctx(2000);
    hair_strand_root roots[500];
    float *bald = (float *)calloc(CELLS, sizeof(float));
    hair_model_stats st;
    uint32_t j;
    CHECK(ctx && bald);
    for (j = 0; j < 500; j++) {
        hair_strand_root_init(&roots[j]);
        roots[j].uv[0] = 0.2f + 0.6f * (float)(j % 25) / 24.0f;
        roots[j].uv[1] = 0.2f + 0.6f * (float)(j / 25) / 19.0f;
    }
    CHECK_OK(hair_density_set(ctx, bald, CELLS));
    CHECK_OK(hair_update(ctx));
    hair_model_get_stats(ctx, &st);
    CHECK(st.owned_strands == 0); /* sampled roots: all bald */
    CHECK_OK(hair_strands_set_roots(ctx, roots, 500));
    CHECK_OK(hair_update(ctx));
    hair_model_get_stats(ctx, &st);
    CHECK_MSG(st.owned_strands == 500, "%u of 500 explicit roots grow under a bald map", st.owned_strands);
    /* a change of the map changes nothing of them */
    CHECK_OK(hair_density_clear(ctx));
    CHECK_OK(hair_density_set(ctx, bald, CELLS));
    CHECK_OK(hair_update(ctx));
    hair_model_get_stats(ctx, &st);
    CHECK(st.owned_strands == 500);
    CHECK_OK(hair_strands_set_roots(ctx, NULL, 0));
    CHECK_OK(hair_update(ctx));
    hair_model_get_stats(ctx, &st);
    CHECK(st.owned_strands == 0);
    free(bald);
}

/* The model file's bytes, malloc'd; NULL when it cannot be saved. */
static unsigned char *model_bytes(const hair_ctx *ctx, size_t *n)
{
    size_t cap = hair_model_save_size(ctx);
    unsigned char *b = (unsigned char *)malloc(cap + 1);
    if (b && hair_model_save(ctx, b, cap, n, NULL, 0) != HAIR_OK) {
        free(b);
        b = NULL;
    }
    return b;
}

/* A brush stroke on the hair tree and a density stroke in scalp space take
 * turns: while one is open the other is refused, naming it, and neither
 * changes the model then; each is its own undo step, and undo and redo
 * walk them back and forth to the model's bytes of each state. */
static void density_and_brush_strokes_take_turns(void)
{
    hair_ctx *ctx = test_ctx_example_sized(3, 4000, 10);
    static const float line[] = {0.5f, 0.1f, 0.5f, 0.9f};
    hair_brush_desc bd;
    hair_brush_sample bs;
    hair_density_stroke_desc sd;
    hair_cluster root;
    unsigned char *file[4];
    size_t len[4];
    uint64_t h;
    int i;
    CHECK(ctx);
    root = hair_cluster_first_root(ctx);
    CHECK(root.id);
    hair_brush_desc_init(&bd);
    bd.tool = HAIR_BRUSH_COMB;
    bd.depth = 0;
    hair_density_stroke_desc_init(&sd);
    sd.radius = 0.2f;
    sd.falloff = HAIR_FALLOFF_CONSTANT;
    file[0] = model_bytes(ctx, &len[0]);
    for (i = 1; i < 4; i++) {
        if (i != 2) {
            /* a comb stroke through the first root's skeleton */
            CHECK_OK(hair_brush_begin(ctx, &bd));
            h = hair_model_hash(ctx);
            CHECK(hair_density_stroke_begin(ctx, &sd) == HAIR_E_STATE && strstr(hair_ctx_message(ctx), "a brush stroke is open"));
            CHECK(hair_density_clear(ctx) == HAIR_E_STATE && hair_parting_add(ctx, line, 2, NULL) == HAIR_E_STATE);
            CHECK(hair_model_hash(ctx) == h && !hair_density_stroke_is_open(ctx));
            hair_brush_sample_init(&bs);
            CHECK_OK(hair_cluster_eval(ctx, root, 0, 0, i == 1 ? 0.7f : 0.4f, bs.point));
            bs.drag[0] = 2.0f;
            bs.drag[2] = i == 1 ? 1.0f : -1.0f;
            bs.radius = 4.0f;
            CHECK_OK(hair_brush_step(ctx, &bs));
            CHECK_OK(hair_brush_end(ctx));
        } else {
            /* a bald disc painted across the crown */
            CHECK_OK(hair_density_stroke_begin(ctx, &sd));
            CHECK_OK(hair_density_stroke_step(ctx, 0.45f, 0.5f, 1.0f));
            h = hair_model_hash(ctx);
            CHECK(hair_brush_begin(ctx, &bd) == HAIR_E_STATE && strstr(hair_ctx_message(ctx), "a density stroke is open"));
            CHECK(hair_model_hash(ctx) == h && !hair_brush_is_open(ctx));
            CHECK_OK(hair_density_stroke_step(ctx, 0.55f, 0.5f, 1.0f));
            CHECK_OK(hair_density_stroke_end(ctx));
        }
        CHECK_OK(hair_update(ctx));
        file[i] = model_bytes(ctx, &len[i]);
        CHECK(file[i] && file[i - 1] && (len[i] != len[i - 1] || memcmp(file[i], file[i - 1], len[i])));
    }
    {
        hair_undo_state us;
        hair_undo_get_state(ctx, &us);
        CHECK_MSG(us.undo_steps == 3, "3 strokes made %u undo steps", us.undo_steps);
    }
    for (i = 2; i >= 0; i--) {
        unsigned char *now;
        size_t n;
        CHECK_OK(hair_undo(ctx));
        now = model_bytes(ctx, &n);
        CHECK_MSG(now && n == len[i] && !memcmp(now, file[i], n), "undo to state %d: the model's bytes differ", i);
        free(now);
    }
    for (i = 1; i < 4; i++) {
        unsigned char *now;
        size_t n;
        CHECK_OK(hair_redo(ctx));
        now = model_bytes(ctx, &n);
        CHECK_MSG(now && n == len[i] && !memcmp(now, file[i], n), "redo to state %d: the model's bytes differ", i);
        free(now);
    }
    for (i = 0; i < 4; i++) free(file[i]);
}

const test_case density_tests[] = {
    {"density_and_brush_strokes_take_turns", density_and_brush_strokes_take_turns},
    {"density_leaves_explicit_roots_alone", density_leaves_explicit_roots_alone},
    {"density_map_set_get_and_refused", density_map_set_get_and_refused},
    {"density_stroke_hand_computed", density_stroke_hand_computed},
    {"density_stroke_refused", density_stroke_refused},
    {"density_counts_in_proportion", density_counts_in_proportion},
    {"density_prefix_evenly_spread", density_prefix_evenly_spread},
    {"density_zero_is_bald", density_zero_is_bald},
    {"density_stroke_regenerates_only_what_it_must", density_stroke_regenerates_only_what_it_must},
    {"density_cancel_without_journal", density_cancel_without_journal},
    {"density_saved_and_loaded", density_saved_and_loaded},
    {NULL, NULL},
};
