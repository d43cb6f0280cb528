/* Strand generation (§4.3): eq. 4 and 5 at the spline control points,
 * determinism, threads, dirty-only regeneration, root sampling. */
#include "test.h"
#include "scalp.h"
#include "vec.h"

#include <pthread.h>

/* r R(theta, t) of a GC: each control point's contour radius at theta
 * (linear between its 32 samples), linear in t between control points. */
static double contour_rR(const hair_gc *g, double r, double theta, double t)
{
    hair_scalp_contour c;
    double u = t * (g->control_points - 1), f, R0, R1;
    uint32_t i = (uint32_t)u;
    if (i > g->control_points - 2) i = g->control_points - 2;
    f = u - i;
    memset(&c, 0, sizeof c);
    c.radius = g->radius[i];
    memcpy(c.offsets, g->offsets[i], sizeof c.offsets);
    R0 = test_contour_R(&c, theta);
    c.radius = g->radius[i + 1];
    memcpy(c.offsets, g->offsets[i + 1], sizeof c.offsets);
    R1 = test_contour_R(&c, theta);
    return r * (R0 + f * (R1 - R0));
}

/* Strand generation tabulates each leaf's GC at T = 8 (K-1) + 1 values
 * t_j = j / (T-1) (hair.h: 8 samples per control interval, §8) as the
 * skeleton C and the unit offset D = (V - C) / (r R) of eq. 4, and lerps
 * both: a spline control point at t = eta t_k, between rows j and j+1, is
 * lerp(C) + r R(theta, t) lerp(D). */
#define TABLE_PER_INTERVAL 8

/* C and D of eq. 4 (hair_cluster_eval, exact) at rows j-2 .. j+3, clamped
 * to the table. */
typedef struct table_rows {
    double C[6][3], D[6][3];
} table_rows;

static int eval_rows(const hair_ctx *ctx, const hair_strand_info *in, const hair_gc *g, uint32_t T, uint32_t j, table_rows *out)
{
    int n, c;
    for (n = 0; n < 6; n++) {
        const int row = (int)j - 2 + n;
        const double tn = (double)(row < 0 ? 0 : row > (int)T - 1 ? (int)T - 1 : row) / (T - 1), rR = contour_rR(g, in->r, in->theta, tn);
        float C[3], V[3];
        if (hair_cluster_eval(ctx, in->owner, 0, in->theta, (float)tn, C) != HAIR_OK ||
            hair_cluster_eval(ctx, in->owner, in->r, in->theta, (float)tn, V) != HAIR_OK)
            return -1;
        for (c = 0; c < 3; c++) {
            out->C[n][c] = C[c];
            out->D[n][c] = rR > 0 ? (V[c] - C[c]) / rR : 0;
        }
    }
    return 0;
}

/* The largest |f''| over the interval from row j to j+1, f = C + rR D (rR
 * at the point): second differences at its ends, from rows of the control
 * interval it lies in only, since f'' jumps at a control point (Catmull-Rom
 * curves are C1); an end at a control point is extrapolated linearly from
 * the two rows inside (f'' is close to linear between control points). */
static double interval_f2(const table_rows *r, double rR, uint32_t T, uint32_t j)
{
    const double h = 1.0 / (T - 1);
    const int first = (int)(j / TABLE_PER_INTERVAL) * TABLE_PER_INTERVAL, last = first + TABLE_PER_INTERVAL;
    double dd[4][3], end[2][3], worst = 0;
    int have[4], n, c;
    for (n = 0; n < 4; n++) { /* centred at rows j-1 .. j+2 */
        const int row = (int)j - 1 + n;
        have[n] = row > first && row < last && row >= 1 && row <= (int)T - 2;
        for (c = 0; have[n] && c < 3; c++)
            dd[n][c] = ((r->C[n + 2][c] + rR * r->D[n + 2][c]) - 2 * (r->C[n + 1][c] + rR * r->D[n + 1][c]) + (r->C[n][c] + rR * r->D[n][c])) /
                       (h * h);
    }
    for (c = 0; c < 3; c++) {
        end[0][c] = have[1] ? dd[1][c] : 2 * dd[2][c] - dd[3][c];
        end[1][c] = have[2] ? dd[2][c] : 2 * dd[1][c] - dd[0][c];
    }
    for (n = 0; n < 2; n++) {
        double l = sqrt(end[n][0] * end[n][0] + end[n][1] * end[n][1] + end[n][2] * end[n][2]);
        if (l > worst) worst = l;
    }
    return worst;
}

/* The same largest |f''| measured inside the interval too: second
 * differences of eq. 4 (hair_cluster_eval) 1/8 of a row apart at the 7
 * points strictly between row j and j+1 (none across a control point,
 * where f'' jumps). f'' is not linear there where the frames turn fast (a
 * skeleton bending round the head), and peaks between the rows. */
static double interval_f2_inside(const hair_ctx *ctx, const hair_strand_info *in, double rR, uint32_t T, uint32_t j)
{
    const double h = 1.0 / (T - 1), e = h / 8;
    double f[11][3], worst = 0;
    int n, c;
    for (n = 0; n < 11; n++) {
        const double t = j * h + (n - 1) * e;
        float C[3], V[3];
        double rn;
        hair_gc g;
        if (hair_cluster_get_gc(ctx, in->owner, &g) != HAIR_OK || hair_cluster_eval(ctx, in->owner, 0, in->theta, (float)t, C) != HAIR_OK ||
            hair_cluster_eval(ctx, in->owner, in->r, in->theta, (float)t, V) != HAIR_OK)
            return 0;
        rn = contour_rR(&g, in->r, in->theta, t < 0 ? 0 : t > 1 ? 1 : t);
        for (c = 0; c < 3; c++) f[n][c] = C[c] + (rn > 0 ? rR / rn : 0) * (V[c] - C[c]);
    }
    for (n = 2; n < 9; n++) {
        double d2 = 0;
        for (c = 0; c < 3; c++) {
            const double d = (f[n + 1][c] - 2 * f[n][c] + f[n - 1][c]) / (e * e);
            d2 += d * d;
        }
        if (sqrt(d2) > worst) worst = sqrt(d2);
    }
    return worst;
}

/* With S a multiple of K-1, vertex m*k is spline control point k (the
 * root, k = 0, is S(u_h, v_h), eq. 5). Each must be the lerp of eq. 4
 * evaluated exactly at its two rows, to float rounding: 1e-4 cm, a few
 * ulps of coordinates up to 40 cm. Its distance from eq. 4 at t itself is
 * then the table's linear interpolation error, at most h^2/8 max|f''| over
 * the interval (h = 1/(T-1) the row spacing), which the test measures at
 * every point from eq. 4 and checks the strands against: on the bent
 * built-in style |f''| reaches 660 cm near the scalp, so the table's error
 * is up to 0.26 mm, and the strands are 0.23 mm from eq. 4 at most. A
 * bound fixed after seeing the output (0.2 mm, then 0.3 mm) said nothing
 * of whether 0.23 mm was the table's error or a fault. */
static void strand_control_points_follow_eq4(void)
{
    const uint32_t K = 8, m = 5, S = (K - 1) * m, T = TABLE_PER_INTERVAL * (K - 1) + 1;
    const double h = 1.0 / (T - 1);
    hair_ctx *ctx = test_ctx_example_sized(2, 3000, S);
    hair_strands_view v;
    hair_strand_desc sd;
    double worst = 0, worst_lerp = 0, bound = 0, worst_excess = -1;
    uint32_t i, k;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    hair_strands_get_desc(ctx, &sd);
    CHECK(v.vertices_per_strand == S + 1);
    for (i = 0; i < v.strand_count; i += 7) {
        hair_strand_info info;
        hair_gc g;
        const float *s = v.positions + 3 * (size_t)i * v.vertices_per_strand;
        float p[3];
        CHECK_OK(hair_strand_get_info(ctx, i, &info));
        CHECK(info.eta >= 1.0f - sd.tip_variation - 1e-6f && info.eta <= 1.0f);
        CHECK_OK(hair_scalp_eval(ctx, info.root_uv[0], info.root_uv[1], p, NULL));
        CHECK(s[0] == p[0] && s[1] == p[1] && s[2] == p[2]);
        CHECK_OK(hair_cluster_get_gc(ctx, info.owner, &g));
        for (k = 1; k < K; k++) {
            const float *q = s + 3 * (k * m);
            const double t = (double)info.eta * k / (K - 1), u = t * (T - 1), rR = contour_rR(&g, info.r, info.theta, t);
            const uint32_t j = (uint32_t)u > T - 2 ? T - 2 : (uint32_t)u;
            const double a = u - j;
            table_rows rows;
            double e_lerp = 0, e_eq4 = 0, allowed;
            int c;
            CHECK(eval_rows(ctx, &info, &g, T, j, &rows) == 0);
            CHECK_OK(hair_cluster_eval(ctx, info.owner, info.r, info.theta, (float)t, p));
            for (c = 0; c < 3; c++) {
                const double C = rows.C[2][c] + a * (rows.C[3][c] - rows.C[2][c]), D = rows.D[2][c] + a * (rows.D[3][c] - rows.D[2][c]);
                e_lerp += (q[c] - (C + rR * D)) * (q[c] - (C + rR * D));
                e_eq4 += ((double)q[c] - p[c]) * ((double)q[c] - p[c]);
            }
            e_lerp = sqrt(e_lerp);
            e_eq4 = sqrt(e_eq4);
            allowed = h * h / 8 * interval_f2(&rows, rR, T, j);
            {
                const double inside = h * h / 8 * interval_f2_inside(ctx, &info, rR, T, j);
                if (inside > allowed) allowed = inside;
            }
            CHECK_MSG(e_lerp <= 1e-4, "strand %u control point %u: %.3g cm from the lerp of eq. 4 at the table's rows", i, k, e_lerp);
            CHECK_MSG(e_eq4 <= allowed + 1e-4, "strand %u control point %u: %.4g cm from eq. 4, beyond the table's interpolation error %.4g cm", i,
                      k, e_eq4, allowed);
            if (e_lerp > worst_lerp) worst_lerp = e_lerp;
            if (e_eq4 > worst) worst = e_eq4;
            if (allowed > bound) bound = allowed;
            if (e_eq4 - allowed > worst_excess) worst_excess = e_eq4 - allowed;
        }
    }
    printf("  strands: control points within %.2g cm of the table's lerp of eq. 4; at most %.3g cm from eq. 4, where the table's "
           "interpolation error h^2/8 max|f''| is at most %.3g cm (largest excess over a point's own %.2g cm)\n",
           worst_lerp, worst, bound, worst_excess);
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
