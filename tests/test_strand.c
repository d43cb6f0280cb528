/* Strand generation (§4.3): eq. 4 and 5 at the spline control points,
 * determinism, threads, dirty-only regeneration, root sampling. */
#include "test.h"
#include "scalp.h"
#include "vec.h"

#include <pthread.h>

/* With S a multiple of K-1, vertex m*k is spline control point k:
 * the root S(u_h, v_h) for k = 0 (eq. 5), V(r_h, theta_h, eta t_k) after
 * (eq. 4, here evaluated exactly, against the tabulated GC the strands use). */
static void strand_control_points_follow_eq4(void)
{
    const uint32_t K = 8, m = 5, S = (K - 1) * m;
    hair_ctx *ctx = test_ctx_example_sized(2, 3000, S);
    hair_strands_view v;
    double worst = 0;
    uint32_t i, k;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    CHECK(v.vertices_per_strand == S + 1);
    for (i = 0; i < v.strand_count; i += 7) {
        hair_strand_info info;
        const float *s = v.positions + 3 * (size_t)i * v.vertices_per_strand;
        float p[3];
        CHECK_OK(hair_strand_get_info(ctx, i, &info));
        CHECK(info.eta >= 0.8f - 1e-6f && info.eta <= 1.0f);
        CHECK_OK(hair_scalp_eval(ctx, info.root_uv[0], info.root_uv[1], p, NULL));
        CHECK(s[0] == p[0] && s[1] == p[1] && s[2] == p[2]);
        for (k = 1; k < K; k++) {
            const float *q = s + 3 * (k * m);
            double e;
            CHECK_OK(hair_cluster_eval(ctx, info.owner, info.r, info.theta, info.eta * (float)k / (float)(K - 1), p));
            e = sqrt(pow(q[0] - p[0], 2) + pow(q[1] - p[1], 2) + pow(q[2] - p[2], 2));
            if (e > worst) worst = e;
        }
    }
    printf("  strands: max distance of tabulated control points from eq. 4 = %.3g cm\n", worst);
    /* 8 table samples per control interval: within 0.3 mm on these bent skeletons */
    CHECK_MSG(worst < 0.03, "tabulated GC is %.4g cm from eq. 4", worst);
}

static void strand_deterministic(void)
{
    hair_ctx *a = test_ctx_example_sized(5, 10000, 40), *b = test_ctx_example_sized(5, 10000, 40), *c = test_ctx_example_sized(6, 10000, 40);
    hair_strands_view va, vb, vc;
    CHECK(a && b && c);
    hair_strands_get_view(a, &va);
    hair_strands_get_view(b, &vb);
    hair_strands_get_view(c, &vc);
    CHECK(va.strand_count == vb.strand_count);
    CHECK(memcmp(va.positions, vb.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand) == 0);
    CHECK(hair_model_hash(a) == hair_model_hash(b));
    CHECK(hair_model_hash(a) != hair_model_hash(c));
    CHECK(va.strand_count != vc.strand_count ||
          memcmp(va.positions, vc.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand) != 0);
    /* a second full regeneration writes the very same bits */
    {
        float *copy = malloc(sizeof(float) * 3 * va.strand_count * va.vertices_per_strand);
        CHECK(copy);
        memcpy(copy, va.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand);
        hair_strands_invalidate(a);
        CHECK_OK(hair_update(a));
        CHECK(memcmp(copy, va.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand) == 0);
        free(copy);
    }
}

typedef struct range_job {
    hair_ctx *ctx;
    uint32_t first, count;
    hair_result result;
} range_job;

static void *run_range(void *p)
{
    range_job *j = (range_job *)p;
    j->result = hair_update_range(j->ctx, j->first, j->count);
    return NULL;
}

static void strand_update_range_threads(void)
{
    hair_ctx *a = test_ctx_example_sized(9, 10000, 40), *b = test_ctx_example_sized(9, 10000, 40);
    hair_strands_view va, vb;
    pthread_t th[7];
    range_job jobs[7];
    uint32_t n, i, at = 0;
    CHECK(a && b);
    hair_strands_invalidate(b);
    CHECK_OK(hair_update_prepare(b, &n));
    /* uneven ranges that cut through clusters */
    for (i = 0; i < 7; i++) {
        uint32_t len = i == 6 ? n - at : n / 9 + i * 97;
        jobs[i].ctx = b;
        jobs[i].first = at;
        jobs[i].count = len;
        at += len;
        CHECK(pthread_create(&th[i], NULL, run_range, &jobs[i]) == 0);
    }
    for (i = 0; i < 7; i++) pthread_join(th[i], NULL);
    CHECK_OK(hair_update_finish(b));
    for (i = 0; i < 7; i++) CHECK_OK(jobs[i].result);
    hair_strands_get_view(a, &va);
    hair_strands_get_view(b, &vb);
    CHECK(va.strand_count == vb.strand_count);
    CHECK(memcmp(va.positions, vb.positions, sizeof(float) * 3 * va.strand_count * va.vertices_per_strand) == 0);
}

/* Editing one leaf regenerates its strands and nobody else's. */
static void strand_only_dirty_clusters_regenerate(void)
{
    hair_ctx *ctx = test_ctx_example_sized(4, 10000, 40);
    hair_strands_view v;
    hair_cluster a, b;
    hair_cluster_info ia, ib;
    hair_gc g;
    float *buf, *before;
    size_t fps, i;
    uint32_t k;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    fps = 3 * (size_t)v.vertices_per_strand;
    /* two leaves with strands */
    CHECK_OK(hair_strand_get_info(ctx, 0, &(hair_strand_info){0}));
    {
        hair_strand_info s0, s1;
        CHECK_OK(hair_strand_get_info(ctx, 0, &s0));
        CHECK_OK(hair_strand_get_info(ctx, v.strand_count - 1, &s1));
        a = s0.owner;
        b = s1.owner;
    }
    CHECK(a.id != b.id);
    CHECK_OK(hair_cluster_get_info(ctx, a, &ia));
    CHECK_OK(hair_cluster_get_info(ctx, b, &ib));
    CHECK(ia.strand_count > 0 && ib.strand_count > 0);
    buf = (float *)(uintptr_t)v.positions; /* poke the read-only view to prove nobody writes */
    before = malloc(sizeof(float) * fps * v.strand_count);
    CHECK(before);
    memcpy(before, buf, sizeof(float) * fps * v.strand_count);
    for (i = 0; i < fps * ib.strand_count; i++) buf[fps * ib.first_strand + i] = 12345.0f;
    CHECK_OK(hair_cluster_get_gc(ctx, a, &g));
    for (k = 1; k < g.control_points; k++) g.points[k][0] += 1.0f;
    CHECK_OK(hair_cluster_set_gc(ctx, a, &g));
    {
        /* hair_update_pending: that leaf's strands, then nothing */
        uint32_t n;
        CHECK(hair_update_pending(ctx) == 0);
        CHECK_OK(hair_update_prepare(ctx, &n));
        CHECK_MSG(hair_update_pending(ctx) == ia.strand_count, "pending %u, the leaf has %u strands", hair_update_pending(ctx),
                  ia.strand_count);
        CHECK_OK(hair_update_range(ctx, 0, n));
        CHECK_OK(hair_update_finish(ctx));
        CHECK(hair_update_pending(ctx) == 0);
        CHECK_OK(hair_update_prepare(ctx, &n));
        CHECK(hair_update_pending(ctx) == 0);
        CHECK_OK(hair_update_finish(ctx));
    }
    for (i = 0; i < fps * ib.strand_count; i++) CHECK(buf[fps * ib.first_strand + i] == 12345.0f);
    CHECK(memcmp(buf + fps * ia.first_strand, before + fps * ia.first_strand, sizeof(float) * fps * ia.strand_count) != 0);
    /* roots stay on the scalp, the rest moved by about 1 cm in x */
    CHECK(buf[fps * ia.first_strand] == before[fps * ia.first_strand]);
    CHECK_NEAR(buf[fps * ia.first_strand + fps - 3] - before[fps * ia.first_strand + fps - 3], 1.0, 0.05);
    hair_strands_invalidate(ctx);
    {
        uint32_t n;
        CHECK_OK(hair_update_prepare(ctx, &n));
        CHECK(hair_update_pending(ctx) == n); /* every strand */
        CHECK_OK(hair_update_range(ctx, 0, n));
        CHECK_OK(hair_update_finish(ctx));
    }
    CHECK(memcmp(buf + fps * ib.first_strand, before + fps * ib.first_strand, sizeof(float) * fps * ib.strand_count) == 0);
    free(before);
}

/* Raising the strand count keeps the earlier roots (a stable LOD subset). */
static void strand_roots_prefix_stable(void)
{
    hair_ctx *ctx = test_ctx_example_sized(8, 4000, 10);
    float *uv = malloc(sizeof(float) * 2 * 4000);
    hair_strand_desc sd;
    hair_strands_view v;
    uint32_t i, seen = 0;
    CHECK(ctx && uv);
    for (i = 0; i < 4000; i++) uv[2 * i] = -1;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info s;
        CHECK_OK(hair_strand_get_info(ctx, i, &s));
        CHECK(s.sample < 4000);
        uv[2 * s.sample] = s.root_uv[0];
        uv[2 * s.sample + 1] = s.root_uv[1];
    }
    hair_strands_get_desc(ctx, &sd);
    sd.count = 12000;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info s;
        CHECK_OK(hair_strand_get_info(ctx, i, &s));
        if (s.sample < 4000) {
            CHECK(uv[2 * s.sample] == s.root_uv[0] && uv[2 * s.sample + 1] == s.root_uv[1]);
            seen++;
        }
    }
    CHECK(seen > 3900);
    free(uv);
}

static void strand_tip_variation_zero(void)
{
    hair_ctx *ctx = test_ctx_example_sized(8, 2000, 20);
    hair_strand_desc sd;
    hair_strands_view v;
    uint32_t i;
    CHECK(ctx);
    hair_strands_get_desc(ctx, &sd);
    sd.tip_variation = 0;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info s;
        CHECK_OK(hair_strand_get_info(ctx, i, &s));
        CHECK(s.eta == 1.0f);
    }
}

/* Strands per cm^2 of scalp in 6 x 6 cells: HAIR_SAMPLING_AREA evens them out. */
static double density_spread(hair_ctx *ctx)
{
    double count[36] = {0}, area[36] = {0}, mean = 0, var = 0;
    hair_strands_view v;
    uint32_t i;
    int c, a, b;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        hair_strand_info s;
        hair_strand_get_info(ctx, i, &s);
        c = (int)(s.root_uv[0] * 6) + 6 * (int)(s.root_uv[1] * 6);
        if (c >= 0 && c < 36) count[c]++;
    }
    for (c = 0; c < 36; c++) {
        for (a = 0; a < 8; a++)
            for (b = 0; b < 8; b++) {
                float u = ((float)(c % 6) + ((float)a + 0.5f) / 8) / 6, w = ((float)(c / 6) + ((float)b + 0.5f) / 8) / 6;
                float du[3], dv[3], n[3];
                hair__scalp_eval(ctx, u, w, NULL, du, dv);
                hair__cross3(du, dv, n);
                area[c] += sqrt(hair__dot3(n, n)) / (36.0 * 64.0);
            }
        mean += count[c] / area[c] / 36;
    }
    for (c = 0; c < 36; c++) var += pow(count[c] / area[c] - mean, 2) / 36;
    return sqrt(var) / mean;
}

static void strand_area_sampling_even(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_strand_desc sd;
    double uv_spread, area_spread;
    CHECK(ctx);
    hair_root_desc_init(&rd);
    rd.contour.radius = 1.0f; /* one contour over the whole scalp */
    CHECK_OK(hair_cluster_create_root(ctx, &rd, NULL));
    hair_strand_desc_init(&sd);
    sd.count = 20000;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK_OK(hair_update(ctx));
    uv_spread = density_spread(ctx);
    sd.sampling = HAIR_SAMPLING_AREA;
    CHECK_OK(hair_strands_configure(ctx, &sd));
    CHECK_OK(hair_update(ctx));
    area_spread = density_spread(ctx);
    printf("  strands: density spread per cm^2, uv sampling %.3f, area sampling %.3f\n", uv_spread, area_spread);
    CHECK(area_spread < 0.08);
    CHECK(area_spread < 0.5 * uv_spread);
}

const test_case strand_tests[] = {
    {"strand_control_points_follow_eq4", strand_control_points_follow_eq4},
    {"strand_deterministic", strand_deterministic},
    {"strand_update_range_threads", strand_update_range_threads},
    {"strand_only_dirty_clusters_regenerate", strand_only_dirty_clusters_regenerate},
    {"strand_roots_prefix_stable", strand_roots_prefix_stable},
    {"strand_tip_variation_zero", strand_tip_variation_zero},
    {"strand_area_sampling_even", strand_area_sampling_even},
    {NULL, NULL},
};
