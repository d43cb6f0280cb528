/* Brush strokes on the hair tree (brush.c, brush_shape.c, brush_cut.c) and
 * frizz (frizz.c): each tool with the property it must keep, every stroke
 * undone and cancelled byte for byte, the brush's placement, its errors. */
#include "test.h"

#define MAX_LIST 4096

/* Every cluster in pre-order; returns the count. */
static uint32_t all_clusters(hair_ctx *ctx, hair_cluster *out, uint32_t cap)
{
    hair_cluster stack[MAX_LIST], k;
    uint32_t top = 0, n = 0, i;
    hair_cluster roots[MAX_LIST];
    uint32_t nr = 0;
    for (k = hair_cluster_first_root(ctx); k.id && nr < MAX_LIST; k = hair_cluster_next_sibling(ctx, k)) roots[nr++] = k;
    for (i = nr; i-- > 0;) stack[top++] = roots[i];
    while (top) {
        hair_cluster s = stack[--top], kids[HAIR_MAX_CHILDREN];
        uint32_t nk = 0;
        if (n < cap) out[n] = s;
        n++;
        for (k = hair_cluster_first_child(ctx, s); k.id && nk < HAIR_MAX_CHILDREN; k = hair_cluster_next_sibling(ctx, k)) kids[nk++] = k;
        while (nk && top < MAX_LIST) stack[top++] = kids[--nk];
    }
    return n;
}

static uint32_t depth_of(hair_ctx *ctx, hair_cluster c)
{
    hair_cluster_info info;
    hair_cluster_get_info(ctx, c, &info);
    return info.depth;
}

static int is_leaf(hair_ctx *ctx, hair_cluster c)
{
    return hair_cluster_first_child(ctx, c).id == 0;
}

/* C(t) of c's skeleton. */
static void skeleton_at(hair_ctx *ctx, hair_cluster c, float t, float p[3])
{
    hair_cluster_eval(ctx, c, 0, 0, t, p);
}

/* The skeleton's length, by 400 chords. */
static double skeleton_length(hair_ctx *ctx, hair_cluster c)
{
    float a[3], b[3];
    double len = 0;
    int i;
    skeleton_at(ctx, c, 0, a);
    for (i = 1; i <= 400; i++) {
        skeleton_at(ctx, c, (float)i / 400.0f, b);
        len += sqrt((double)(b[0] - a[0]) * (b[0] - a[0]) + (double)(b[1] - a[1]) * (b[1] - a[1]) + (double)(b[2] - a[2]) * (b[2] - a[2]));
        memcpy(a, b, sizeof a);
    }
    return len;
}

/* A stroke of `steps` samples over one point, each dragging by `drag`. */
static hair_result stroke_in_place(hair_ctx *ctx, const hair_brush_desc *d, const float point[3], float radius, const float drag[3], int steps)
{
    hair_brush_sample s;
    hair_result r;
    int i;
    if ((r = hair_brush_begin(ctx, d)) != HAIR_OK) return r;
    for (i = 0; i < steps; i++) {
        hair_brush_sample_init(&s);
        memcpy(s.point, point, sizeof s.point);
        memcpy(s.drag, drag, sizeof s.drag);
        s.radius = radius;
        if ((r = hair_brush_step(ctx, &s)) != HAIR_OK) {
            hair_brush_cancel(ctx);
            return r;
        }
    }
    return hair_brush_end(ctx);
}

static float *copy_strands(hair_ctx *ctx, size_t *floats)
{
    hair_strands_view v;
    float *out;
    hair_strands_get_view(ctx, &v);
    *floats = (size_t)3 * v.strand_count * v.vertices_per_strand;
    out = malloc(*floats * sizeof(float) + 1);
    if (out) memcpy(out, v.positions, *floats * sizeof(float));
    return out;
}

static int same_strands(hair_ctx *ctx, const float *ref, size_t floats)
{
    hair_strands_view v;
    hair_strands_get_view(ctx, &v);
    return (size_t)3 * v.strand_count * v.vertices_per_strand == floats && !memcmp(v.positions, ref, floats * sizeof(float));
}

/* The first root cluster with children, and a point of its skeleton. */
static hair_cluster a_root(hair_ctx *ctx, float t, float p[3])
{
    hair_cluster c = hair_cluster_first_root(ctx);
    while (c.id && is_leaf(ctx, c)) c = hair_cluster_next_sibling(ctx, c);
    if (c.id) skeleton_at(ctx, c, t, p);
    return c;
}

/* ---- comb ------------------------------------------------------------------------- */

static void comb_case(uint32_t depth, double *worst_brushed, double *worst_follower, double *moved)
{
    hair_ctx *ctx = test_ctx_example(1);
    static hair_cluster list[MAX_LIST];
    static double len0[MAX_LIST];
    static float root0[MAX_LIST][3];
    hair_brush_desc d;
    hair_strands_view v;
    float from[3], to[3], *roots;
    uint32_t n, i, j;
    *worst_brushed = *worst_follower = *moved = -1;
    if (!ctx) return;
    a_root(ctx, 0.5f, from);
    n = all_clusters(ctx, list, MAX_LIST);
    for (i = 0; i < n; i++) {
        len0[i] = skeleton_length(ctx, list[i]);
        skeleton_at(ctx, list[i], 0, root0[i]);
    }
    hair_strands_get_view(ctx, &v);
    roots = malloc(sizeof(float) * 3 * v.strand_count);
    if (!roots) return;
    for (j = 0; j < v.strand_count; j++) memcpy(roots + 3 * j, v.positions + (size_t)3 * j * v.vertices_per_strand, 3 * sizeof(float));
    memcpy(to, from, sizeof to);
    to[0] += 8;
    to[2] += 4;
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_COMB;
    d.depth = depth;
    d.strength = 1;
    if (test_brush_stroke(ctx, &d, from, to, 16, 3) != HAIR_OK || hair_update(ctx) != HAIR_OK) {
        free(roots);
        return;
    }
    *worst_brushed = *worst_follower = 0;
    for (i = 0; i < n; i++) {
        float r[3];
        double change = fabs(skeleton_length(ctx, list[i]) / len0[i] - 1);
        int brushed = depth == HAIR_BRUSH_LEAVES ? is_leaf(ctx, list[i]) : depth_of(ctx, list[i]) == depth;
        skeleton_at(ctx, list[i], 0, r);
        if (memcmp(r, root0[i], sizeof r)) *moved = -2; /* a root left its place on the scalp */
        if (brushed && change > *worst_brushed) *worst_brushed = change;
        if (!brushed && change > *worst_follower) *worst_follower = change;
    }
    {
        /* the farthest a point of any skeleton moved */
        static float p0[MAX_LIST][11][3];
        double most = 0;
        int q;
        CHECK_OK(hair_undo(ctx));
        for (i = 0; i < n; i++)
            for (q = 0; q <= 10; q++) skeleton_at(ctx, list[i], (float)q / 10.0f, p0[i][q]);
        CHECK_OK(hair_redo(ctx));
        for (i = 0; i < n; i++)
            for (q = 0; q <= 10; q++) {
                float p1[3];
                double m;
                skeleton_at(ctx, list[i], (float)q / 10.0f, p1);
                m = sqrt((double)(p1[0] - p0[i][q][0]) * (p1[0] - p0[i][q][0]) + (double)(p1[1] - p0[i][q][1]) * (p1[1] - p0[i][q][1]) +
                         (double)(p1[2] - p0[i][q][2]) * (p1[2] - p0[i][q][2]));
                if (m > most) most = m;
            }
        if (*moved != -2) *moved = most;
    }
    hair_strands_get_view(ctx, &v);
    for (j = 0; j < v.strand_count; j++)
        if (memcmp(roots + 3 * j, v.positions + (size_t)3 * j * v.vertices_per_strand, 3 * sizeof(float))) *moved = -3;
    free(roots);
}

/* Comb keeps every brushed skeleton's length within 1% and every root where
 * it was on the scalp (the clusters' control point 0 and every strand's
 * root vertex, bit for bit), at depth 0 and at the leaves, while moving the
 * hair under it by centimetres. */
static void brush_comb_keeps_lengths_and_roots(void)
{
    const uint32_t depths[2] = {0, HAIR_BRUSH_LEAVES};
    int k;
    for (k = 0; k < 2; k++) {
        double brushed, follower, moved;
        comb_case(depths[k], &brushed, &follower, &moved);
        printf("  comb at %s: brushed skeletons' length within %.3f%%, followers' %.3f%%, skeletons moved up to %.2f cm\n",
               k ? "the leaves" : "depth 0", 100 * brushed, 100 * follower, moved);
        CHECK_MSG(moved != -2, "a cluster's root moved");
        CHECK_MSG(moved != -3, "a strand's root moved");
        CHECK(brushed >= 0);
        CHECK_MSG(brushed <= 0.01, "a brushed skeleton's length changed by %.3f%%", 100 * brushed);
        CHECK_MSG(moved > 3, "the comb moved the hair %.2f cm only", moved);
    }
}

/* Comb moves the points under the brush along the drag, more near the
 * brush centre than far from it, and not the root. */
static void brush_comb_follows_the_drag(void)
{
    hair_ctx *ctx = test_ctx_example(2);
    hair_brush_desc d;
    hair_gc g0, g1;
    float from[3], to[3];
    hair_cluster c;
    CHECK(ctx);
    c = a_root(ctx, 0.6f, from);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    memcpy(to, from, sizeof to);
    to[0] += 4;
    hair_brush_desc_init(&d);
    d.strength = 1;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 8, 2.5f));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    CHECK(!memcmp(g0.points[0], g1.points[0], sizeof g0.points[0]));
    /* the control points around t = 0.6 (k = 4) moved toward +x */
    CHECK_MSG(g1.points[4][0] - g0.points[4][0] > 1.0f, "point 4 moved %g cm along the drag", (double)(g1.points[4][0] - g0.points[4][0]));
    CHECK(g1.points[4][0] - g0.points[4][0] > g1.points[1][0] - g0.points[1][0]);
}

static double distance3(const float a[3], const float b[3])
{
    return sqrt((double)(a[0] - b[0]) * (a[0] - b[0]) + (double)(a[1] - b[1]) * (a[1] - b[1]) + (double)(a[2] - b[2]) * (a[2] - b[2]));
}

/* Comb with move_root slides the roots under the brush over the scalp: the
 * brushed root cluster's control point 0 moves by centimetres and its
 * scalp contour with it, while control point 0 of every cluster and the
 * first vertex of every strand stay on the scalp (eq. 5) within 1e-4 cm
 * and the skeleton keeps its length; one undo gives the model back bit for
 * bit. The same stroke without move_root leaves the root where it was. */
static void brush_comb_move_root_slides_roots(void)
{
    hair_ctx *ctx = test_ctx_example(3);
    hair_brush_desc d;
    hair_scalp_contour sc0, sc1;
    hair_gc g0, g1;
    float from[3], to[3];
    hair_cluster c;
    uint64_t h0;
    double len0, moved;
    int pass;
    CHECK(ctx);
    if (!ctx) return;
    CHECK_OK(hair_update(ctx));
    c = a_root(ctx, 0.05f, from);
    CHECK(c.id != 0);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &sc0));
    len0 = skeleton_length(ctx, c);
    h0 = hair_model_hash(ctx);
    memcpy(to, from, sizeof to);
    to[0] += 3;
    for (pass = 0; pass < 2; pass++) {
        hair_brush_desc_init(&d);
        d.strength = 1;
        d.move_root = pass == 0;
        CHECK_OK(test_brush_stroke(ctx, &d, from, to, 12, 2.5f));
        CHECK_OK(hair_update(ctx));
        CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &sc1));
        moved = distance3(g0.points[0], g1.points[0]);
        if (pass == 0) {
            printf("  comb with move_root: the root slid %.2f cm, contour centre (%.3f, %.3f) -> (%.3f, %.3f), length %.3f%% off; "
                   "roots off the scalp: clusters %.2g cm, strands %.2g cm\n",
                   moved, (double)sc0.center[0], (double)sc0.center[1], (double)sc1.center[0], (double)sc1.center[1],
                   100 * fabs(skeleton_length(ctx, c) / len0 - 1), test_cluster_roots_off_scalp(ctx), test_strand_roots_off_scalp(ctx));
            CHECK_MSG(moved > 0.5, "the root slid %.3f cm only", moved);
            CHECK(sc1.center[0] != sc0.center[0] || sc1.center[1] != sc0.center[1]);
            CHECK(fabs(skeleton_length(ctx, c) / len0 - 1) < 0.01);
            CHECK_MSG(test_cluster_roots_off_scalp(ctx) < 1e-4, "a cluster's root is %g cm off the scalp", test_cluster_roots_off_scalp(ctx));
            CHECK_MSG(test_strand_roots_off_scalp(ctx) < 1e-4, "a strand's root is %g cm off the scalp", test_strand_roots_off_scalp(ctx));
        } else {
            CHECK(!memcmp(g0.points[0], g1.points[0], sizeof g0.points[0]));
            CHECK(!memcmp(sc0.center, sc1.center, sizeof sc0.center));
        }
        CHECK_OK(hair_undo(ctx));
        CHECK(hair_model_hash(ctx) == h0);
    }
}

/* A comb stroke over a curled cluster (its own curl and its ancestors'
 * wind the strands, curl.c), with and without move_root, at depth 0 and
 * at the leaves: the strands the update regenerates (and those it keeps,
 * moved to the new owners' places) are, to the bit, those a regeneration
 * of every strand makes. */
static void brush_on_curled_hair_regenerates_as_a_whole(void)
{
    const uint32_t depths[2] = {0, HAIR_BRUSH_LEAVES};
    int k;
    for (k = 0; k < 4; k++) {
        hair_ctx *ctx = test_ctx_example(4);
        hair_curl_desc cd;
        hair_brush_desc d;
        float from[3], to[3], *after;
        size_t floats;
        hair_cluster c;
        CHECK(ctx);
        if (!ctx) return;
        c = a_root(ctx, 0.6f, from);
        hair_curl_desc_init(&cd);
        cd.turns = 2;
        cd.radius = 0.4f;
        CHECK_OK(hair_cluster_curl(ctx, c, &cd));
        cd.turns = -3;
        cd.radius = 0;
        CHECK_OK(hair_cluster_curl(ctx, hair_cluster_first_child(ctx, c), &cd));
        CHECK_OK(hair_update(ctx));
        /* with move_root near the root, which slides (strands change owner) */
        skeleton_at(ctx, c, k >> 1 ? 0.05f : 0.6f, from);
        memcpy(to, from, sizeof to);
        to[0] += 3;
        to[1] -= 2;
        hair_brush_desc_init(&d);
        d.depth = depths[k & 1];
        d.strength = 1;
        d.move_root = k >> 1;
        CHECK_OK(test_brush_stroke(ctx, &d, from, to, 10, 3));
        CHECK_OK(hair_update(ctx));
        after = copy_strands(ctx, &floats);
        CHECK(after != NULL);
        hair_strands_invalidate(ctx);
        CHECK_OK(hair_update(ctx));
        CHECK_MSG(after && same_strands(ctx, after, floats), "a comb at %s%s: the updated strands differ from a whole regeneration",
                  k & 1 ? "the leaves" : "depth 0", k >> 1 ? " with move_root" : "");
        free(after);
    }
}

/* ---- length ------------------------------------------------------------------------ */

static void brush_length_grows_and_shrinks(void)
{
    const float x_half[3] = {0.5f, 0, 0}, z_half[3] = {0, 0, -0.5f};
    hair_ctx *ctx = test_ctx_example(3);
    hair_brush_desc d;
    hair_gc g0, g1;
    float from[3], to[3];
    double len0, len1;
    hair_cluster c;
    uint32_t k;
    CHECK(ctx);
    c = a_root(ctx, 0.3f, from);
    len0 = skeleton_length(ctx, c);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_LENGTH;
    d.strength = 1;
    d.falloff = HAIR_FALLOFF_CONSTANT;
    /* one radius travelled in ten samples, the brush over the hair */
    CHECK_OK(stroke_in_place(ctx, &d, from, 5, x_half, 10));
    len1 = skeleton_length(ctx, c);
    printf("  length: one radius travelled at strength 1 grew the skeleton %.1f%%\n", 100 * (len1 / len0 - 1));
    /* 10 samples of 0.1 radius each grow it by 2.5% each: 1.025^10 */
    CHECK_NEAR(len1 / len0, pow(1.025, 10), 1e-3);
    /* the shape is kept: every point scaled about the root */
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    for (k = 1; k < g0.control_points; k++) {
        int i;
        for (i = 0; i < 3; i++) CHECK_NEAR(g1.points[k][i] - g1.points[0][i], (g0.points[k][i] - g0.points[0][i]) * (len1 / len0), 2e-3);
    }
    CHECK_OK(hair_undo(ctx));
    d.strength = -1;
    memcpy(to, from, sizeof to);
    to[0] += 5;
    CHECK_OK(test_brush_stroke(ctx, &d, from, from, 10, 5));
    CHECK_NEAR(skeleton_length(ctx, c) / len0, 1, 1e-6); /* a brush that does not move does nothing */
    CHECK_OK(stroke_in_place(ctx, &d, from, 5, z_half, 10));
    CHECK_NEAR(skeleton_length(ctx, c) / len0, pow(1 / 1.025, 10), 1e-3);
}

/* ---- cut ----------------------------------------------------------------------------- */

/* The brush's sphere trims every skeleton of the depth that enters it where
 * it enters, the part kept fitted to the old curve within 0.5 mm. */
static void brush_cut_sphere_keeps_shape(void)
{
    hair_ctx *ctx = test_ctx_example(4);
    static float before[401][3];
    hair_brush_desc d;
    hair_brush_sample s;
    float center[3], tip[3];
    double worst = 0, len0, len1;
    hair_cluster c;
    int i;
    CHECK(ctx);
    c = a_root(ctx, 0.7f, center);
    for (i = 0; i <= 400; i++) skeleton_at(ctx, c, (float)i / 400.0f, before[i]);
    len0 = skeleton_length(ctx, c);
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_CUT;
    CHECK_OK(hair_brush_begin(ctx, &d));
    hair_brush_sample_init(&s);
    memcpy(s.point, center, sizeof center);
    s.radius = 1.5f;
    CHECK_OK(hair_brush_step(ctx, &s));
    CHECK_OK(hair_brush_end(ctx));
    len1 = skeleton_length(ctx, c);
    skeleton_at(ctx, c, 1, tip);
    {
        double d2 = (tip[0] - center[0]) * (tip[0] - center[0]) + (tip[1] - center[1]) * (tip[1] - center[1]) + (tip[2] - center[2]) * (tip[2] - center[2]);
        /* the new tip is where the skeleton entered the sphere */
        CHECK_NEAR(sqrt(d2), 1.5, 2e-3);
    }
    CHECK(len1 < len0 * 0.75 && len1 > len0 * 0.5);
    /* every point of the new skeleton lies on the old one */
    for (i = 0; i <= 200; i++) {
        float p[3];
        double best = 1e30;
        int j;
        skeleton_at(ctx, c, (float)i / 200.0f, p);
        for (j = 0; j <= 400; j++) {
            double dd = (p[0] - before[j][0]) * (p[0] - before[j][0]) + (p[1] - before[j][1]) * (p[1] - before[j][1]) + (p[2] - before[j][2]) * (p[2] - before[j][2]);
            if (dd < best) best = dd;
        }
        if (sqrt(best) > worst) worst = sqrt(best);
    }
    printf("  cut: the trimmed skeleton lies within %.4f cm of the old curve (%.1f of %.1f cm kept)\n", worst, len1, len0);
    CHECK(worst < 0.05);
}

/* The side of the plane through eye and the line from a to b that p is
 * on: > 0 toward +y (the roots, for a line below the chin). */
static float plane_side(const float eye[3], const float n[3], const float *p)
{
    return (p[0] - eye[0]) * n[0] + (p[1] - eye[1]) * n[1] + (p[2] - eye[2]) * n[2];
}

/* One cut along the line from (-40, y0, 0) to (40, y1, 0) seen from
 * (0, 0, 80), drawn in 8 samples at `depth`; how many strand vertices were
 * past its plane, then the nearest vertex to it and the lowest tip. */
static void cut_line_case(uint32_t depth, float y0, float y1, uint32_t *past_before, float *worst, float *lowest)
{
    hair_ctx *ctx = test_ctx_example(5);
    const float eye[3] = {0, 0, 80};
    hair_brush_desc d;
    hair_brush_sample s;
    hair_strands_view v;
    float n[3], d0[3], d1[3], len;
    uint32_t i, j;
    *past_before = 0;
    *worst = *lowest = 1e30f;
    if (!ctx) return;
    d0[0] = -40 - eye[0];
    d0[1] = y0 - eye[1];
    d0[2] = 0 - eye[2];
    d1[0] = 40 - eye[0];
    d1[1] = y1 - eye[1];
    d1[2] = 0 - eye[2];
    n[0] = d0[1] * d1[2] - d0[2] * d1[1];
    n[1] = d0[2] * d1[0] - d0[0] * d1[2];
    n[2] = d0[0] * d1[1] - d0[1] * d1[0];
    len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (n[1] < 0 ? -1.0f : 1.0f); /* toward the roots, up */
    for (i = 0; i < 3; i++) n[i] /= len;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count * v.vertices_per_strand; i++)
        if (plane_side(eye, n, v.positions + 3 * (size_t)i) < 0) (*past_before)++;
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_CUT;
    d.cut_line = 1;
    d.depth = depth;
    if (hair_brush_begin(ctx, &d) != HAIR_OK) return;
    for (j = 0; j <= 8; j++) {
        const float f = (float)j / 8;
        hair_brush_sample_init(&s);
        s.flags = HAIR_BRUSH_RAY;
        memcpy(s.point, eye, sizeof eye);
        s.dir[0] = d0[0] + f * (d1[0] - d0[0]);
        s.dir[1] = d0[1] + f * (d1[1] - d0[1]);
        s.dir[2] = d0[2] + f * (d1[2] - d0[2]);
        if (hair_brush_step(ctx, &s) != HAIR_OK) return;
    }
    if (hair_brush_end(ctx) != HAIR_OK || hair_update(ctx) != HAIR_OK) return;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count * v.vertices_per_strand; i++) {
        const float side = plane_side(eye, n, v.positions + 3 * (size_t)i);
        if (side < *worst) *worst = side;
    }
    for (i = 0; i < v.strand_count; i++) {
        const float side = plane_side(eye, n, v.positions + 3 * ((size_t)i * v.vertices_per_strand + v.vertices_per_strand - 1));
        if (side < *lowest) *lowest = side;
    }
}

/* A cut along a line drawn across the view below the chin, level and
 * slanted: no strand vertex lies past the plane of the line (through the
 * eye), and the hair that reached past it now ends at it. */
static void brush_cut_line_leaves_no_strand_past_the_plane(void)
{
    const uint32_t depths[2] = {0, HAIR_BRUSH_LEAVES};
    const float lines[2][2] = {{-14, -14}, {-26, -6}};
    int k, l;
    for (l = 0; l < 2; l++)
        for (k = 0; k < 2; k++) {
            uint32_t past_before;
            float worst, lowest;
            cut_line_case(depths[k], lines[l][0], lines[l][1], &past_before, &worst, &lowest);
            printf("  cut along a %s line at %s: %u strand vertices were past the plane; now the nearest is %.4f cm on the roots' side\n",
                   l ? "slanted" : "level", k ? "the leaves" : "depth 0", past_before, worst);
            CHECK_MSG(past_before > 1000, "the test's plane cuts nothing (%u vertices past it)", past_before);
            CHECK_MSG(worst >= 0, "a strand vertex lies %g cm past the cut plane", (double)-worst);
            /* and it did cut there, not far above */
            CHECK_MSG(lowest < 1.5f, "the lowest tip ends %g cm above the plane", (double)lowest);
        }
}

/* ---- puff ------------------------------------------------------------------------------ */

static void brush_puff_lifts_near_the_root(void)
{
    hair_ctx *ctx = test_ctx_example(6);
    hair_brush_desc d;
    hair_gc g0, g1;
    float from[3], to[3], n[3], p0[3];
    double h0, h1, len0, len1;
    hair_cluster c;
    CHECK(ctx);
    c = a_root(ctx, 0.15f, from);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    len0 = skeleton_length(ctx, c);
    /* the default scalp is a sphere about the origin: its normal is radial */
    memcpy(p0, g0.points[0], sizeof p0);
    memcpy(n, p0, sizeof n);
    {
        float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        n[0] /= l, n[1] /= l, n[2] /= l;
    }
    h0 = (g0.points[1][0] - p0[0]) * n[0] + (g0.points[1][1] - p0[1]) * n[1] + (g0.points[1][2] - p0[2]) * n[2];
    memcpy(to, from, sizeof to);
    to[0] += 6;
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_PUFF;
    d.strength = 1;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 12, 3));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    h1 = (g1.points[1][0] - p0[0]) * n[0] + (g1.points[1][1] - p0[1]) * n[1] + (g1.points[1][2] - p0[2]) * n[2];
    len1 = skeleton_length(ctx, c);
    printf("  puff: control point 1 stands %.2f cm off the scalp, was %.2f; length %.2f%% changed\n", h1, h0, 100 * (len1 / len0 - 1));
    CHECK(h1 > h0 + 0.3);
    CHECK(fabs(len1 / len0 - 1) < 0.01);
    CHECK(!memcmp(g0.points[0], g1.points[0], sizeof g0.points[0]));
}

/* ---- smooth ---------------------------------------------------------------------------- */

/* Summed turning angle of a skeleton's control polygon and its curve's
 * summed curvature (angle between chords of 200). */
static double curve_turning(hair_ctx *ctx, hair_cluster c)
{
    float p[201][3];
    double sum = 0;
    int i;
    for (i = 0; i <= 200; i++) skeleton_at(ctx, c, (float)i / 200.0f, p[i]);
    for (i = 1; i < 200; i++) {
        double a[3], b[3], la, lb, dot;
        int k;
        for (k = 0; k < 3; k++) {
            a[k] = p[i][k] - p[i - 1][k];
            b[k] = p[i + 1][k] - p[i][k];
        }
        la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        lb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
        dot = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
        sum += acos(dot > 1 ? 1 : (dot < -1 ? -1 : dot));
    }
    return sum;
}

static void brush_smooth_lowers_curvature(void)
{
    hair_ctx *ctx = test_ctx_example(7);
    static hair_cluster list[MAX_LIST];
    hair_brush_desc d;
    uint64_t seed = 77;
    double before = 0, after = 0, len_change = 0;
    float from[3], to[3];
    uint32_t n, i, k, touched = 0;
    CHECK(ctx);
    a_root(ctx, 0.5f, from);
    /* kink the root clusters' skeletons */
    n = all_clusters(ctx, list, MAX_LIST);
    for (i = 0; i < n; i++) {
        hair_gc g;
        if (depth_of(ctx, list[i])) continue;
        CHECK_OK(hair_cluster_get_gc(ctx, list[i], &g));
        for (k = 2; k < g.control_points; k++) {
            g.points[k][0] += test_rand_in(&seed, -1.5f, 1.5f);
            g.points[k][2] += test_rand_in(&seed, -1.5f, 1.5f);
        }
        CHECK_OK(hair_cluster_set_gc(ctx, list[i], &g));
    }
    for (i = 0; i < n; i++)
        if (!depth_of(ctx, list[i])) before += curve_turning(ctx, list[i]);
    {
        static double len0[MAX_LIST];
        for (i = 0; i < n; i++) len0[i] = skeleton_length(ctx, list[i]);
        memcpy(to, from, sizeof to);
        to[0] += 10;
        hair_brush_desc_init(&d);
        d.tool = HAIR_BRUSH_SMOOTH;
        d.strength = 1;
        CHECK_OK(test_brush_stroke(ctx, &d, from, to, 20, 8));
        for (i = 0; i < n; i++) {
            double ch;
            if (depth_of(ctx, list[i])) continue;
            after += curve_turning(ctx, list[i]);
            ch = fabs(skeleton_length(ctx, list[i]) / len0[i] - 1);
            if (ch > len_change) len_change = ch;
            if (ch > 0) touched++;
        }
    }
    printf("  smooth: the root skeletons' summed turning %.2f rad, was %.2f (%u smoothed, lengths within %.2f%%)\n", after, before, touched,
           100 * len_change);
    CHECK(touched >= 2);
    CHECK(after < before - 0.5);
    CHECK(len_change < 0.02);
}

/* ---- clump ------------------------------------------------------------------------------- */

/* The spread of the tips of the leaves below c about their mean. */
static double tip_spread(hair_ctx *ctx, hair_cluster c)
{
    static hair_cluster list[MAX_LIST];
    hair_cluster stack[MAX_LIST], k;
    float tips[MAX_LIST][3];
    double m[3] = {0, 0, 0}, s = 0;
    uint32_t top = 0, n = 0, i;
    stack[top++] = c;
    while (top) {
        hair_cluster x = stack[--top];
        if (is_leaf(ctx, x) && n < MAX_LIST) list[n++] = x;
        for (k = hair_cluster_first_child(ctx, x); k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k;
    }
    for (i = 0; i < n; i++) {
        skeleton_at(ctx, list[i], 1, tips[i]);
        m[0] += tips[i][0] / n, m[1] += tips[i][1] / n, m[2] += tips[i][2] / n;
    }
    for (i = 0; i < n; i++)
        s += (tips[i][0] - m[0]) * (tips[i][0] - m[0]) + (tips[i][1] - m[1]) * (tips[i][1] - m[1]) + (tips[i][2] - m[2]) * (tips[i][2] - m[2]);
    return sqrt(s / n);
}

static void brush_clump_narrows_the_tips(void)
{
    hair_ctx *ctx = test_ctx_example(8);
    hair_brush_desc d;
    float from[3], to[3];
    double s0, s1, s2;
    hair_cluster c;
    CHECK(ctx);
    c = a_root(ctx, 0.3f, from);
    skeleton_at(ctx, c, 0.95f, to); /* down the hair */
    s0 = tip_spread(ctx, c);
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_CLUMP;
    d.strength = 1;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 12, 3));
    s1 = tip_spread(ctx, c);
    CHECK_OK(hair_undo(ctx));
    d.strength = -1;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 12, 3));
    s2 = tip_spread(ctx, c);
    printf("  clump: the leaves' tips spread %.2f cm about their mean, were %.2f; spread out %.2f\n", s1, s0, s2);
    CHECK(s1 < 0.6 * s0);
    CHECK(s2 > 1.2 * s0);
}

/* ---- frizz ----------------------------------------------------------------------------- */

static hair_ctx *frizzed(uint64_t model_seed, uint32_t frizz_seed, float amplitude, float ramp)
{
    hair_ctx *ctx = test_ctx_example(model_seed);
    hair_frizz f;
    if (!ctx) return NULL;
    hair_frizz_init(&f);
    f.amplitude = amplitude;
    f.frequency = 5;
    f.ramp = ramp;
    f.seed = frizz_seed;
    if (hair_cluster_set_frizz(ctx, hair_cluster_first_root(ctx), &f) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* Frizz is the same for the same seed, bit for bit, other for another,
 * and survives a save and load; only the frizzed root's strands change. */
static void brush_frizz_deterministic_by_seed(void)
{
    hair_ctx *plain = test_ctx_example(9), *a = frizzed(9, 7, 0.8f, 0.2f), *b = frizzed(9, 7, 0.8f, 0.2f), *c = frizzed(9, 8, 0.8f, 0.2f), *e;
    hair_strands_view va, vb, vc, vp;
    hair_cluster_info info;
    size_t n, bytes;
    unsigned char *file;
    uint32_t i, differ = 0, outside = 0;
    CHECK(plain && a && b && c);
    hair_strands_get_view(a, &va);
    hair_strands_get_view(b, &vb);
    hair_strands_get_view(c, &vc);
    hair_strands_get_view(plain, &vp);
    n = (size_t)3 * va.strand_count * va.vertices_per_strand;
    CHECK(!memcmp(va.positions, vb.positions, n * sizeof(float)));
    CHECK(memcmp(va.positions, vc.positions, n * sizeof(float)));
    CHECK_OK(hair_cluster_get_info(a, hair_cluster_first_root(a), &info));
    /* the frizzed root's strands differ from the plain model's, no others */
    for (i = 0; i < va.strand_count; i++) {
        hair_strand_info si;
        hair_cluster p;
        int under = 0, same;
        CHECK_OK(hair_strand_get_info(a, i, &si));
        for (p = si.owner; p.id; p = hair_cluster_parent(a, p))
            if (p.id == hair_cluster_first_root(a).id) under = 1;
        same = !memcmp(va.positions + (size_t)3 * i * va.vertices_per_strand, vp.positions + (size_t)3 * i * vp.vertices_per_strand,
                       3 * sizeof(float) * va.vertices_per_strand);
        if (under && !same) differ++;
        if (!under && !same) outside++;
        /* the root stays on the scalp */
        CHECK(!memcmp(va.positions + (size_t)3 * i * va.vertices_per_strand, vp.positions + (size_t)3 * i * vp.vertices_per_strand, 3 * sizeof(float)));
    }
    CHECK(differ > 100);
    CHECK(outside == 0);
    /* save and load */
    CHECK_OK(hair_model_save(a, NULL, 0, &bytes, NULL, 0));
    file = malloc(bytes);
    CHECK(file);
    CHECK_OK(hair_model_save(a, file, bytes, &bytes, NULL, 0));
    e = test_ctx_new(NULL);
    CHECK(e);
    CHECK_OK(hair_model_load(e, file, bytes));
    free(file);
    CHECK(hair_model_hash(e) == hair_model_hash(a));
    CHECK_OK(hair_update(e));
    CHECK(same_strands(e, va.positions, n));
    printf("  frizz: %u strands frizzed, the same by seed, others untouched, the same after save and load\n", differ);
}

/* The measured displacement of the strands follows the ramp: 0 up to t =
 * ramp, then rising linearly to the tip, and it scales with the amplitude. */
static void brush_frizz_amplitude_follows_the_ramp(void)
{
    hair_ctx *plain = test_ctx_example(10), *a = frizzed(10, 3, 1.0f, 0.3f);
    hair_strands_view va, vp;
    double mean[64] = {0};
    uint32_t counted = 0, i, j;
    hair_cluster root;
    CHECK(plain && a);
    root = hair_cluster_first_root(a);
    hair_strands_get_view(a, &va);
    hair_strands_get_view(plain, &vp);
    CHECK(va.vertices_per_strand <= 64);
    for (i = 0; i < va.strand_count; i++) {
        hair_strand_info si;
        hair_cluster p;
        int under = 0;
        CHECK_OK(hair_strand_get_info(a, i, &si));
        for (p = si.owner; p.id; p = hair_cluster_parent(a, p))
            if (p.id == root.id) under = 1;
        if (!under) continue;
        counted++;
        for (j = 0; j < va.vertices_per_strand; j++) {
            const float *x = va.positions + 3 * ((size_t)i * va.vertices_per_strand + j), *y = vp.positions + 3 * ((size_t)i * vp.vertices_per_strand + j);
            mean[j] += sqrt((double)(x[0] - y[0]) * (x[0] - y[0]) + (double)(x[1] - y[1]) * (x[1] - y[1]) + (double)(x[2] - y[2]) * (x[2] - y[2]));
        }
    }
    CHECK(counted > 100);
    {
        const uint32_t S = va.vertices_per_strand - 1;
        double ratio_lo = 1e30, ratio_hi = 0;
        for (j = 0; j <= S; j++) {
            const double t = (double)j / S, ramp = t <= 0.3 ? 0 : (t - 0.3) / 0.7, m = mean[j] / counted;
            if (ramp == 0) {
                CHECK_MSG(m == 0, "vertex %u (t = %.2f) moved %g cm before the ramp begins", j, t, m);
                continue;
            }
            if (ramp < 0.25) continue;
            if (m / ramp < ratio_lo) ratio_lo = m / ramp;
            if (m / ramp > ratio_hi) ratio_hi = m / ramp;
        }
        printf("  frizz: mean displacement / ramp(t) of %u strands between %.3f and %.3f cm (amplitude 1 cm)\n", counted, ratio_lo, ratio_hi);
        CHECK(ratio_lo > 0.3 && ratio_hi < 1.25);
        CHECK_MSG(ratio_hi < 1.25 * ratio_lo, "the displacement does not follow the ramp: %.3f .. %.3f", ratio_lo, ratio_hi);
    }
}

/* The frizz brush paints frizz on the clusters under it, inherited below;
 * a negative strength calms it again, down to none. */
static void brush_frizz_brush_paints_and_calms(void)
{
    hair_ctx *ctx = test_ctx_example(11);
    hair_brush_desc d;
    hair_frizz f;
    float from[3], to[3];
    hair_cluster c, leaf;
    CHECK(ctx);
    c = a_root(ctx, 0.3f, from);
    skeleton_at(ctx, c, 0.95f, to);
    leaf = hair_cluster_first_child(ctx, hair_cluster_first_child(ctx, c));
    CHECK(hair_cluster_get_frizz(ctx, leaf, 1, &f) == HAIR_E_NOT_FOUND);
    hair_brush_desc_init(&d);
    d.tool = HAIR_BRUSH_FRIZZ;
    d.strength = 1;
    d.frizz.amplitude = 1.2f;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 6, 3));
    CHECK_OK(hair_cluster_get_frizz(ctx, c, 0, &f));
    CHECK(f.amplitude > 0.6f && f.amplitude <= 1.2f);
    CHECK_OK(hair_cluster_get_frizz(ctx, leaf, 1, &f));
    CHECK(f.amplitude > 0.6f);
    CHECK(hair_cluster_get_frizz(ctx, leaf, 0, &f) == HAIR_E_NOT_FOUND);
    d.strength = -1;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, 12, 3));
    CHECK_OK(hair_cluster_get_frizz(ctx, c, 0, &f));
    CHECK(f.amplitude == 0);
}

/* Setting frizz regenerates only the leaves below the cluster; with no
 * frizz anywhere the strands are those of a model that never had any. */
static void brush_frizz_set_and_remove(void)
{
    hair_ctx *ctx = test_ctx_example(12);
    hair_model_stats st;
    hair_frizz f;
    hair_cluster c;
    size_t n;
    float *ref;
    uint64_t h0;
    CHECK(ctx);
    ref = copy_strands(ctx, &n);
    CHECK(ref);
    h0 = hair_model_hash(ctx);
    c = hair_cluster_first_child(ctx, hair_cluster_first_root(ctx));
    hair_frizz_init(&f);
    f.amplitude = 0.5f;
    CHECK_OK(hair_cluster_set_frizz(ctx, c, &f));
    hair_model_get_stats(ctx, &st);
    CHECK(st.dirty_clusters == 6); /* the six leaves below c */
    CHECK(hair_model_hash(ctx) != h0);
    CHECK_OK(hair_update(ctx));
    CHECK(!same_strands(ctx, ref, n));
    CHECK_OK(hair_cluster_set_frizz(ctx, c, NULL));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_update(ctx));
    CHECK(same_strands(ctx, ref, n));
    /* out of range */
    f.frequency = 0;
    CHECK(hair_cluster_set_frizz(ctx, c, &f) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "frizz.frequency") != NULL);
    hair_frizz_init(&f);
    f.amplitude = 101;
    CHECK(hair_cluster_set_frizz(ctx, c, &f) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "frizz.amplitude = 101") != NULL);
    free(ref);
}

/* ---- undo and cancel ---------------------------------------------------------------------- */

/* Every tool at depth 0 and at the leaves: one undo step, undone to the
 * same model and strands bit for bit and redone to the same again; cancel
 * puts everything back bit for bit. */
static void brush_every_stroke_undoes_exactly(void)
{
    hair_ctx *ctx = test_ctx_example(13);
    int32_t tool;
    float from[3], to[3];
    size_t n;
    float *ref, *stroked;
    uint64_t h0;
    CHECK(ctx);
    a_root(ctx, 0.6f, from);
    memcpy(to, from, sizeof to);
    to[0] += 5;
    to[1] -= 1;
    ref = copy_strands(ctx, &n);
    CHECK(ref);
    h0 = hair_model_hash(ctx);
    for (tool = 1; tool < HAIR_BRUSH_TOOL_COUNT; tool++) {
        int k;
        for (k = 0; k < 2; k++) {
            hair_brush_desc d;
            hair_undo_state us;
            uint64_t h1;
            size_t m;
            hair_brush_desc_init(&d);
            d.tool = tool;
            d.depth = k ? HAIR_BRUSH_LEAVES : 0;
            d.strength = 0.8f;
            CHECK_OK(test_brush_stroke(ctx, &d, from, to, 10, 3));
            hair_undo_get_state(ctx, &us);
            CHECK_MSG(us.undo_steps == 1, "%s: %u undo steps", hair_brush_tool_name(tool), us.undo_steps);
            h1 = hair_model_hash(ctx);
            CHECK_MSG(h1 != h0, "%s at %s changed nothing", hair_brush_tool_name(tool), k ? "the leaves" : "depth 0");
            CHECK_OK(hair_update(ctx));
            stroked = copy_strands(ctx, &m);
            CHECK(stroked);
            CHECK_OK(hair_undo(ctx));
            CHECK_MSG(hair_model_hash(ctx) == h0, "%s: undo gives another model", hair_brush_tool_name(tool));
            CHECK_OK(hair_update(ctx));
            CHECK_MSG(same_strands(ctx, ref, n), "%s: undo gives other strands", hair_brush_tool_name(tool));
            CHECK_OK(hair_redo(ctx));
            CHECK(hair_model_hash(ctx) == h1);
            CHECK_OK(hair_update(ctx));
            CHECK_MSG(same_strands(ctx, stroked, m), "%s: redo gives other strands", hair_brush_tool_name(tool));
            free(stroked);
            CHECK_OK(hair_undo(ctx));
            CHECK_OK(hair_update(ctx));
            /* cancel, an update in the middle of the stroke */
            {
                hair_brush_sample s;
                CHECK_OK(hair_brush_begin(ctx, &d));
                hair_brush_sample_init(&s);
                memcpy(s.point, from, sizeof from);
                s.radius = 3;
                s.drag[0] = 2;
                CHECK_OK(hair_brush_step(ctx, &s));
                CHECK_OK(hair_update(ctx));
                CHECK_OK(hair_brush_step(ctx, &s));
                CHECK_OK(hair_brush_cancel(ctx));
                CHECK(!hair_brush_is_open(ctx));
                CHECK_MSG(hair_model_hash(ctx) == h0, "%s: cancel gives another model", hair_brush_tool_name(tool));
                CHECK_OK(hair_update(ctx));
                CHECK_MSG(same_strands(ctx, ref, n), "%s: cancel gives other strands", hair_brush_tool_name(tool));
            }
            hair_undo_clear(ctx);
        }
    }
    free(ref);
}

/* A stroke that finds nothing under it leaves no undo step; a stroke
 * without a journal stands when cancelled, and says so. */
static void brush_empty_stroke_and_cancel_without_journal(void)
{
    hair_ctx *ctx = test_ctx_example(14);
    hair_ctx_desc cd;
    hair_example_desc ex;
    hair_brush_desc d;
    hair_brush_sample s;
    hair_undo_state us;
    float p[3];
    uint64_t h0;
    CHECK(ctx);
    hair_brush_desc_init(&d);
    CHECK_OK(hair_brush_begin(ctx, &d));
    hair_brush_sample_init(&s);
    s.point[1] = 500; /* far from any hair */
    s.drag[0] = 1;
    CHECK_OK(hair_brush_step(ctx, &s));
    CHECK_OK(hair_brush_end(ctx));
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps == 0);

    hair_ctx_desc_init(&cd);
    cd.undo_bytes = HAIR_UNDO_DISABLED;
    ctx = test_ctx_new(&cd);
    CHECK(ctx);
    hair_example_desc_init(&ex);
    CHECK_OK(hair_example_build(ctx, &ex));
    a_root(ctx, 0.5f, p);
    h0 = hair_model_hash(ctx);
    CHECK_OK(hair_brush_begin(ctx, &d));
    memcpy(s.point, p, sizeof p);
    s.radius = 3;
    CHECK_OK(hair_brush_step(ctx, &s));
    CHECK(hair_brush_cancel(ctx) == HAIR_E_CAPACITY);
    CHECK(strstr(hair_ctx_message(ctx), "undo journal") != NULL);
    CHECK(!hair_brush_is_open(ctx));
    CHECK(hair_model_hash(ctx) != h0);
}

/* ---- placement ----------------------------------------------------------------------------- */

/* A ray finds the nearest skeleton of the depth within the radius of it;
 * a radius in pixels is cm at the brush's depth: 2 z tan(fov/2) / height
 * per pixel. */
static void brush_locate_by_ray_and_pixels(void)
{
    hair_ctx *ctx = test_ctx_example(15);
    hair_brush_desc d;
    hair_brush_sample s;
    hair_camera cam;
    float p[3], c[3], r, eye[3];
    hair_cluster root;
    CHECK(ctx);
    root = a_root(ctx, 0.5f, p);
    hair_brush_desc_init(&d);
    hair_brush_sample_init(&s);
    s.flags = HAIR_BRUSH_RAY;
    eye[0] = p[0] + 50, eye[1] = p[1], eye[2] = p[2];
    memcpy(s.point, eye, sizeof eye);
    s.dir[0] = -1, s.dir[1] = 0, s.dir[2] = 0;
    s.radius = 0.5f;
    CHECK_OK(hair_brush_locate(ctx, &d, &s, c, &r));
    CHECK(r == 0.5f);
    /* on the ray, at most the radius from the hair, no farther than p */
    CHECK_NEAR(c[1], p[1], 1e-4);
    CHECK_NEAR(c[2], p[2], 1e-4);
    CHECK(c[0] >= p[0] - 1e-3f);
    /* a ray past everything */
    s.dir[0] = 1;
    CHECK(hair_brush_locate(ctx, &d, &s, c, &r) == HAIR_E_NOT_FOUND);
    /* pixels: the default camera (fov 0.6) looking at the point from 50 cm */
    hair_camera_init(&cam);
    memcpy(cam.target, p, sizeof p);
    memcpy(cam.eye, eye, sizeof eye);
    s.flags = 0;
    memcpy(s.point, p, sizeof p);
    s.camera = &cam;
    s.viewport_height = 600;
    s.radius = 30;
    CHECK_OK(hair_brush_locate(ctx, &d, &s, c, &r));
    CHECK_NEAR(r, 30 * 2 * 50 * tan(0.3) / 600, 1e-4);
    (void)root;
}

/* The depth's clusters and the leaves above it: a stroke at depth 1 over a
 * root without children brushes the root. */
static void brush_depth_cuts_the_tree(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_subdivide_desc sd;
    hair_brush_desc d;
    hair_brush_state st;
    hair_brush_sample s;
    hair_cluster a, b;
    float p[3];
    CHECK(ctx);
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.3f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &a));
    rd.contour.center[0] = 0.7f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &b));
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, b, &sd, NULL, 0));
    hair_brush_desc_init(&d);
    d.depth = 1;
    d.strength = 1;
    CHECK_OK(hair_brush_begin(ctx, &d));
    skeleton_at(ctx, a, 0.6f, p);
    hair_brush_sample_init(&s);
    memcpy(s.point, p, sizeof p);
    s.radius = 4;
    s.drag[0] = 1;
    CHECK_OK(hair_brush_step(ctx, &s));
    hair_brush_get_state(ctx, &st);
    CHECK(st.open && st.hit && st.clusters == 1 && st.stroke_clusters == 1 && st.followers == 0);
    skeleton_at(ctx, b, 0.6f, p);
    memcpy(s.point, p, sizeof p);
    CHECK_OK(hair_brush_step(ctx, &s));
    hair_brush_get_state(ctx, &st);
    CHECK(st.clusters >= 1 && st.stroke_clusters >= 2);
    CHECK_OK(hair_brush_end(ctx));
    hair_brush_get_state(ctx, &st);
    CHECK(!st.open);
}

/* ---- errors and states --------------------------------------------------------------------- */

static void brush_bad_input(void)
{
    hair_ctx *ctx = test_ctx_example(16);
    hair_brush_desc d;
    hair_brush_sample s;
    hair_edit_desc ed;
    hair_camera cam;
    CHECK(ctx);
    CHECK(hair_brush_begin(NULL, &d) == HAIR_E_ARGUMENT);
    CHECK(hair_brush_begin(ctx, NULL) == HAIR_E_ARGUMENT);
    hair_brush_desc_init(&d);
    d.tool = 0;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "tool = 0") != NULL);
    d.tool = HAIR_BRUSH_COMB;
    d.strength = -0.5f;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "comb brush has no inverse") != NULL);
    d.strength = 2;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "strength = 2") != NULL);
    d.strength = 0.5f;
    d.falloff = 9;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    d.falloff = 0;
    d.root_stiffness = NAN;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "root_stiffness") != NULL);
    d.root_stiffness = 0.25f;
    d.move_root = 2;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "move_root = 2") != NULL);
    d.move_root = 0;
    d.frizz.ramp = 1;
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "frizz.ramp") != NULL);
    hair_brush_desc_init(&d);
    CHECK(!hair_brush_is_open(ctx));
    hair_brush_sample_init(&s);
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_STATE);
    CHECK(hair_brush_end(ctx) == HAIR_E_STATE);
    CHECK(hair_brush_cancel(ctx) == HAIR_E_STATE);
    /* busy: a stroke refuses edits, other strokes, model changes; an edit
     * refuses a stroke */
    CHECK_OK(hair_brush_begin(ctx, &d));
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_STATE);
    hair_edit_desc_init(&ed);
    CHECK(hair_edit_begin(ctx, hair_cluster_first_root(ctx), &ed) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(ctx), "brush stroke is open") != NULL);
    CHECK(hair_undo(ctx) == HAIR_E_STATE);
    CHECK(hair_cluster_delete(ctx, hair_cluster_first_root(ctx)) == HAIR_E_STATE);
    /* bad samples change nothing and name the field */
    s.radius = 0;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "sample.radius = 0") != NULL);
    s.radius = 1;
    s.pressure = 1.5f;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    s.pressure = 1;
    s.drag[1] = INFINITY;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "sample.drag") != NULL);
    s.drag[1] = 0;
    s.flags = HAIR_BRUSH_RAY;
    s.dir[0] = s.dir[1] = s.dir[2] = 0;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    s.flags = 0;
    hair_camera_init(&cam);
    s.camera = &cam;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "viewport_height") != NULL);
    s.viewport_height = 480;
    cam.fov_y = 5;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    s.camera = NULL;
    s.flags = 8;
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    CHECK_OK(hair_brush_cancel(ctx));
    /* an edit open refuses a stroke */
    CHECK_OK(hair_edit_begin(ctx, hair_cluster_first_root(ctx), &ed));
    CHECK(hair_brush_begin(ctx, &d) == HAIR_E_STATE);
    CHECK_OK(hair_edit_cancel(ctx));
    /* a cut along a line needs rays */
    d.tool = HAIR_BRUSH_CUT;
    d.cut_line = 1;
    CHECK_OK(hair_brush_begin(ctx, &d));
    hair_brush_sample_init(&s);
    CHECK(hair_brush_step(ctx, &s) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "takes rays") != NULL);
    CHECK_OK(hair_brush_end(ctx));
    /* names */
    CHECK(hair_brush_tool_from_name("smooth") == HAIR_BRUSH_SMOOTH);
    CHECK(!strcmp(hair_brush_tool_name(HAIR_BRUSH_FRIZZ), "frizz"));
    CHECK(hair_brush_tool_name(0) == NULL && hair_brush_tool_from_name("perm") == 0 && hair_brush_tool_from_name(NULL) == 0);
}

const test_case brush_tests[] = {
    {"brush_comb_keeps_lengths_and_roots", brush_comb_keeps_lengths_and_roots},
    {"brush_comb_follows_the_drag", brush_comb_follows_the_drag},
    {"brush_comb_move_root_slides_roots", brush_comb_move_root_slides_roots},
    {"brush_on_curled_hair_regenerates_as_a_whole", brush_on_curled_hair_regenerates_as_a_whole},
    {"brush_length_grows_and_shrinks", brush_length_grows_and_shrinks},
    {"brush_cut_sphere_keeps_shape", brush_cut_sphere_keeps_shape},
    {"brush_cut_line_leaves_no_strand_past_the_plane", brush_cut_line_leaves_no_strand_past_the_plane},
    {"brush_puff_lifts_near_the_root", brush_puff_lifts_near_the_root},
    {"brush_smooth_lowers_curvature", brush_smooth_lowers_curvature},
    {"brush_clump_narrows_the_tips", brush_clump_narrows_the_tips},
    {"brush_frizz_deterministic_by_seed", brush_frizz_deterministic_by_seed},
    {"brush_frizz_amplitude_follows_the_ramp", brush_frizz_amplitude_follows_the_ramp},
    {"brush_frizz_brush_paints_and_calms", brush_frizz_brush_paints_and_calms},
    {"brush_frizz_set_and_remove", brush_frizz_set_and_remove},
    {"brush_every_stroke_undoes_exactly", brush_every_stroke_undoes_exactly},
    {"brush_empty_stroke_and_cancel_without_journal", brush_empty_stroke_and_cancel_without_journal},
    {"brush_locate_by_ray_and_pixels", brush_locate_by_ray_and_pixels},
    {"brush_depth_cuts_the_tree", brush_depth_cuts_the_tree},
    {"brush_bad_input", brush_bad_input},
    {NULL, NULL},
};
