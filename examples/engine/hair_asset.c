/* A hair asset in an engine (hair_asset.h). */
#include "hair_asset.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The whole file in a malloc'd buffer, or NULL. */
static void *read_file(const char *path, size_t *bytes)
{
    FILE *f = fopen(path, "rb");
    long n;
    void *buf = NULL;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 && (buf = malloc(n ? (size_t)n : 1)) != NULL) {
        if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
            free(buf);
            buf = NULL;
        }
        *bytes = (size_t)n;
    }
    fclose(f);
    return buf;
}

/* The model file of a gallery style, made as a tool would make it: in a
 * full context (editing needs one), saved to memory. */
static void *builtin_file(const char *name, size_t *bytes)
{
    hair_ctx_desc d;
    hair_example_desc ex;
    hair_ctx *ctx;
    void *mem, *buf = NULL;
    const int32_t style = hair_style_from_name(name);
    if (style < 0) {
        fprintf(stderr, "hair-engine: builtin:%s is not a style of the gallery\n", name);
        return NULL;
    }
    hair_ctx_desc_init(&d);
    mem = malloc(hair_ctx_size(&d));
    if (!mem || hair_ctx_init(&d, mem, hair_ctx_size(&d), &ctx) != HAIR_OK) {
        free(mem);
        return NULL;
    }
    hair_example_desc_init(&ex);
    ex.style = style;
    if (hair_example_build(ctx, &ex) == HAIR_OK && hair_model_save(ctx, NULL, 0, bytes, NULL, 0) == HAIR_OK && (buf = malloc(*bytes)) != NULL &&
        hair_model_save(ctx, buf, *bytes, bytes, NULL, 0) != HAIR_OK) {
        free(buf);
        buf = NULL;
    }
    free(mem);
    return buf;
}

/* Strand indices sorted by their root sample (a counting sort: samples are
 * distinct and below the strand count of the file's strand set). */
static int sample_order(hair_asset *a)
{
    uint32_t i, n = a->strands, max = 0, *at;
    hair_strand_info info;
    for (i = 0; i < n; i++) {
        hair_strand_get_info(a->ctx, i, &info);
        if (info.sample > max) max = info.sample;
    }
    at = malloc(sizeof(uint32_t) * ((size_t)max + 1));
    a->by_sample = malloc(sizeof(uint32_t) * (n ? n : 1));
    if (!at || !a->by_sample) {
        free(at);
        return -1;
    }
    for (i = 0; i <= max; i++) at[i] = 0xFFFFFFFFu;
    for (i = 0; i < n; i++) {
        hair_strand_get_info(a->ctx, i, &info);
        at[info.sample] = i;
    }
    for (i = 0, n = 0; i <= max; i++)
        if (at[i] != 0xFFFFFFFFu) a->by_sample[n++] = at[i];
    free(at);
    return 0;
}

/* The leaves that own strands (the strand buffer is sorted by owner), and
 * their GCs as loaded. */
static int collect_leaves(hair_asset *a)
{
    uint32_t i, last = 0;
    a->leaves = malloc(sizeof(uint32_t) * (a->strands ? a->strands : 1));
    if (!a->leaves) return -1;
    a->leaf_count = 0;
    for (i = 0; i < a->strands; i++) {
        hair_strand_info info;
        hair_strand_get_info(a->ctx, i, &info);
        if (info.owner.id != last) a->leaves[a->leaf_count++] = last = info.owner.id;
    }
    a->rest = malloc(sizeof(hair_gc) * (a->leaf_count ? a->leaf_count : 1));
    a->bent = calloc(a->leaf_count ? a->leaf_count : 1, 1);
    if (!a->rest || !a->bent) return -1;
    for (i = 0; i < a->leaf_count; i++) {
        hair_cluster c;
        c.id = a->leaves[i];
        hair_cluster_get_gc(a->ctx, c, &a->rest[i]);
    }
    return 0;
}

void *hair_asset_file(const char *path, size_t *bytes)
{
    void *file = !strncmp(path, "builtin:", 8) ? builtin_file(path + 8, bytes) : read_file(path, bytes);
    if (!file) fprintf(stderr, "hair-engine: cannot read %s\n", path);
    return file;
}

int hair_asset_load(hair_asset *a, const void *file, size_t bytes, const char *what)
{
    hair_ctx_desc d;
    char msg[512];
    memset(a, 0, sizeof *a);
    a->gust_seed = 0x9E3779B97F4A7C15ull;
    a->file_bytes = bytes;
    /* the smallest context for this model: sized to it, no undo journal, no
     * edit bindings */
    if (hair_ctx_desc_for_model(file, bytes, &d, msg, sizeof msg) != HAIR_OK) {
        fprintf(stderr, "hair-engine: %s: %s\n", what, msg);
        return -1;
    }
    a->ctx_bytes = hair_ctx_size(&d);
    a->ctx_mem = malloc(a->ctx_bytes);
    if (!a->ctx_mem || hair_ctx_init(&d, a->ctx_mem, a->ctx_bytes, &a->ctx) != HAIR_OK) {
        fprintf(stderr, "hair-engine: cannot make a context of %zu bytes\n", a->ctx_bytes);
        return -1;
    }
    if (hair_model_load(a->ctx, file, bytes) != HAIR_OK) {
        fprintf(stderr, "hair-engine: %s: %s\n", what, hair_ctx_message(a->ctx));
        return -1;
    }
    return 0;
}

/* After the first update, when the strands' owners and order are known:
 * the sample order of the strands and the leaves that own them. */
static int index_strands(hair_asset *a)
{
    hair_strands_view v;
    hair_strands_get_view(a->ctx, &v);
    a->strands = v.strand_count;
    a->vertices_per_strand = v.vertices_per_strand;
    if (sample_order(a) != 0 || collect_leaves(a) != 0) {
        fprintf(stderr, "hair-engine: out of memory\n");
        return -1;
    }
    return 0;
}

void hair_asset_free(hair_asset *a)
{
    free(a->ctx_mem);
    free(a->by_sample);
    free(a->leaves);
    free(a->rest);
    free(a->bent);
    memset(a, 0, sizeof *a);
}

typedef struct update_job {
    hair_ctx *ctx;
} update_job;

static void update_chunk(void *user, uint32_t first, uint32_t count)
{
    update_job *u = (update_job *)user;
    if (hair_update_range(u->ctx, first, count) != HAIR_OK) fprintf(stderr, "hair-engine: hair_update_range failed\n");
}

uint32_t hair_asset_update(hair_asset *a, jobs *j)
{
    update_job u;
    uint32_t n, pending;
    if (hair_update_prepare(a->ctx, &n) != HAIR_OK) {
        fprintf(stderr, "hair-engine: %s\n", hair_ctx_message(a->ctx));
        return 0;
    }
    pending = hair_update_pending(a->ctx);
    u.ctx = a->ctx;
    /* a small update stays on this thread; a big one is cut into chunks
     * (a leaf cut by a chunk boundary is tabulated by both: harmless) */
    if (pending < 512) update_chunk(&u, 0, n);
    else jobs_for(j, n, 1024, update_chunk, &u);
    hair_update_finish(a->ctx);
    if (!a->by_sample && index_strands(a) != 0) return pending;
    return pending;
}

static float unit_random(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (float)((*s >> 40) & 0xFFFFFF) / 16777216.0f;
}

void hair_asset_gust(hair_asset *a, float strength)
{
    uint32_t i, k;
    const float dir[3] = {0.8f, 0.1f, 0.6f};
    for (i = 0; i < a->leaf_count; i++) {
        hair_cluster c;
        hair_gc g = a->rest[i];
        if (strength != 0 ? unit_random(&a->gust_seed) >= 0.1f : !a->bent[i]) continue;
        a->bent[i] = strength != 0;
        c.id = a->leaves[i];
        if (strength != 0) {
            /* the tip half swings with the gust, more toward the tip */
            for (k = g.control_points / 2; k < g.control_points; k++) {
                const float w = strength * (float)(k + 1 - g.control_points / 2) / (float)g.control_points;
                g.points[k][0] += w * dir[0];
                g.points[k][1] += w * dir[1];
                g.points[k][2] += w * dir[2];
            }
        }
        if (hair_cluster_set_gc(a->ctx, c, &g) != HAIR_OK) fprintf(stderr, "hair-engine: gust: %s\n", hair_ctx_message(a->ctx));
    }
}

hair_lod_pick hair_asset_lod(const hair_asset *a, float distance)
{
    /* full detail within 60 cm; beyond, the strand count falls with the
     * square of the distance (each strand covers more pixels) down to a
     * sixteenth, and vertices are dropped where segments get short on
     * screen */
    hair_lod_pick p;
    float f = distance > 60 ? (60 / distance) * (60 / distance) : 1;
    if (f < 1.0f / 16) f = 1.0f / 16;
    p.strands = (uint32_t)(f * (float)a->strands + 0.5f);
    if (p.strands < 1 && a->strands) p.strands = 1;
    p.step = distance < 100 ? 1 : (distance < 200 ? 2 : 4);
    return p;
}

uint32_t hair_asset_max_indices(const hair_asset *a)
{
    return a->strands * (a->vertices_per_strand + 1);
}

uint32_t hair_asset_indices(const hair_asset *a, hair_lod_pick lod, uint32_t *indices)
{
    const uint32_t vps = a->vertices_per_strand, S = vps - 1;
    uint32_t i, j, n = 0;
    if (lod.strands > a->strands) lod.strands = a->strands;
    if (lod.step < 1) lod.step = 1;
    for (i = 0; i < lod.strands; i++) {
        const uint32_t base = a->by_sample[i] * vps;
        for (j = 0; j < S; j += lod.step) indices[n++] = base + j;
        indices[n++] = base + S;
        indices[n++] = 0xFFFFFFFFu;
    }
    return n;
}
