/* The hair tree (paper §3, §4.4, appendix A): handles, traversal, subdivision
 * (contours scaled by rho/sqrt(N), children inside the parent, eq. 5
 * skeletons, Turk relaxation), deletion, root clusters from scalp contours. */
#include "test.h"

#define TT_PI 3.14159265358979323846
#define TT_MAX 512

/* ---- helpers (test_contour_R, test_contour_polar: test.h) -------------- */

static uint32_t tt_rand_state;
static double tt_rand(void) /* deterministic, in [0,1) */
{
    tt_rand_state = tt_rand_state * 1664525u + 1013904223u;
    return (double)(tt_rand_state >> 8) / 16777216.0;
}

/* A root with a gently irregular star contour (amp = relative amplitude). */
static hair_result make_root(hair_ctx *ctx, float u, float v, float radius, float amp, uint32_t shape_seed, float length,
                             hair_cluster *out)
{
    hair_root_desc rd;
    int i;
    double a1, a2, ph;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = u;
    rd.contour.center[1] = v;
    rd.contour.radius = radius;
    tt_rand_state = shape_seed * 2654435761u + 17u;
    a1 = amp * (tt_rand() - 0.5);
    a2 = amp * (tt_rand() - 0.5);
    ph = 2 * TT_PI * tt_rand();
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        double th = 2 * TT_PI * i / HAIR_CONTOUR_SAMPLES;
        rd.contour.offsets[i] = (float)(radius * (a1 * cos(2 * th + ph) + a2 * sin(3 * th - ph)));
    }
    rd.length = length;
    rd.flags = HAIR_ROOT_STRAIGHT; /* appendix A's skeleton, which these tests check */
    return hair_cluster_create_root(ctx, &rd, out);
}

static hair_ctx *small_ctx(uint64_t seed, uint32_t max_clusters, uint32_t control_points)
{
    hair_ctx_desc d;
    hair_ctx_desc_init(&d);
    d.seed = seed;
    d.max_clusters = max_clusters;
    d.max_strands = 2000;
    d.control_points = control_points;
    return test_ctx_new(&d);
}

/* Every cluster of the sub-tree at c (c included), depth first. */
static uint32_t collect_subtree(const hair_ctx *ctx, hair_cluster c, hair_cluster *out, uint32_t cap)
{
    hair_cluster stack[TT_MAX];
    uint32_t top = 0, n = 0;
    stack[top++] = c;
    while (top && n < cap) {
        hair_cluster s = stack[--top], ch;
        out[n++] = s;
        for (ch = hair_cluster_first_child(ctx, s); ch.id && top < TT_MAX; ch = hair_cluster_next_sibling(ctx, ch))
            stack[top++] = ch;
    }
    return n;
}

static int same_gc(const hair_gc *a, const hair_gc *b)
{
    return memcmp(a, b, sizeof *a) == 0;
}

/* ---- handles ---------------------------------------------------------- */

static void tree_handles(void)
{
    hair_ctx *ctx = small_ctx(1, 4, 8);
    hair_cluster roots[4], none = {0}, stale, fresh, bogus;
    hair_cluster_info info;
    hair_model_stats st;
    int i;
    CHECK(ctx);
    CHECK(!hair_cluster_valid(ctx, none));
    CHECK(hair_cluster_get_info(ctx, none, &info) == HAIR_E_HANDLE);
    CHECK(hair_cluster_first_root(ctx).id == 0);
    for (i = 0; i < 4; i++) {
        CHECK_OK(make_root(ctx, 0.2f + 0.2f * (float)i, 0.5f, 0.08f, 0.2f, (uint32_t)i, 10.0f, &roots[i]));
        CHECK(roots[i].id != 0);
        CHECK(hair_cluster_valid(ctx, roots[i]) == 1);
        CHECK_OK(hair_cluster_get_info(ctx, roots[i], &info));
    }
    for (i = 0; i < 4; i++) {
        int j;
        for (j = 0; j < i; j++) CHECK(roots[i].id != roots[j].id);
    }
    /* the context is full: every new cluster must reuse the freed slot */
    stale = roots[1];
    CHECK_OK(hair_cluster_delete(ctx, stale));
    CHECK(!hair_cluster_valid(ctx, stale));
    CHECK(hair_cluster_get_info(ctx, stale, &info) == HAIR_E_HANDLE);
    for (i = 0; i < 100; i++) {
        hair_cluster prev = stale;
        CHECK_OK(make_root(ctx, 0.4f, 0.3f, 0.05f, 0.0f, 5u, 10.0f, &fresh));
        CHECK(hair_cluster_valid(ctx, fresh));
        CHECK_MSG(fresh.id != stale.id, "round %d: new cluster got the stale handle 0x%x", i, stale.id);
        CHECK_MSG(!hair_cluster_valid(ctx, stale), "round %d: stale handle 0x%x valid after slot reuse", i, stale.id);
        CHECK(hair_cluster_get_info(ctx, stale, &info) == HAIR_E_HANDLE);
        CHECK(hair_cluster_parent(ctx, stale).id == 0);
        CHECK(hair_cluster_next_sibling(ctx, stale).id == 0);
        CHECK(hair_cluster_prev_sibling(ctx, stale).id == 0);
        CHECK(hair_cluster_first_child(ctx, stale).id == 0);
        /* the other clusters are untouched */
        CHECK(hair_cluster_valid(ctx, roots[0]) && hair_cluster_valid(ctx, roots[2]) && hair_cluster_valid(ctx, roots[3]));
        stale = fresh;
        CHECK_OK(hair_cluster_delete(ctx, fresh));
        CHECK(!hair_cluster_valid(ctx, fresh));
        CHECK(!hair_cluster_valid(ctx, prev));
        CHECK(hair_cluster_delete(ctx, fresh) == HAIR_E_HANDLE);
    }
    hair_model_get_stats(ctx, &st);
    CHECK(st.clusters == 3 && st.roots == 3);
    /* ids that were never handed out */
    bogus.id = 0xFFFFFFFFu;
    CHECK(!hair_cluster_valid(ctx, bogus));
    bogus.id = (roots[0].id & 0xFFFF0000u) | 0xFFFFu; /* slot far beyond max_clusters */
    CHECK(!hair_cluster_valid(ctx, bogus));
    CHECK(hair_cluster_get_info(ctx, bogus, &info) == HAIR_E_HANDLE);
    /* after hair_model_clear every handle is stale */
    hair_model_clear(ctx);
    for (i = 0; i < 4; i++) CHECK(!hair_cluster_valid(ctx, roots[i]));
}

/* ---- traversal -------------------------------------------------------- */

static int info_agrees(const hair_ctx *ctx, hair_cluster c)
{
    hair_cluster_info info;
    hair_cluster ch;
    uint32_t n = 0;
    if (hair_cluster_get_info(ctx, c, &info) != HAIR_OK) return 0;
    if (info.parent.id != hair_cluster_parent(ctx, c).id) return 0;
    if (info.first_child.id != hair_cluster_first_child(ctx, c).id) return 0;
    if (info.next_sibling.id != hair_cluster_next_sibling(ctx, c).id) return 0;
    if (info.prev_sibling.id != hair_cluster_prev_sibling(ctx, c).id) return 0;
    for (ch = info.first_child; ch.id; ch = hair_cluster_next_sibling(ctx, ch)) n++;
    return n == info.children;
}

static void tree_traversal(void)
{
    hair_ctx *ctx = small_ctx(3, 64, 8);
    hair_cluster r[3], kids[8], kids2[3], c;
    hair_subdivide_desc sd;
    hair_cluster_info info;
    hair_model_stats st;
    uint32_t i, n;
    CHECK(ctx);
    for (i = 0; i < 3; i++) CHECK_OK(make_root(ctx, 0.25f + 0.25f * (float)i, 0.5f, 0.1f, 0.2f, i, 12.0f, &r[i]));
    /* roots are siblings, in creation order */
    CHECK(hair_cluster_first_root(ctx).id == r[0].id);
    CHECK(hair_cluster_prev_sibling(ctx, r[0]).id == 0);
    CHECK(hair_cluster_next_sibling(ctx, r[0]).id == r[1].id);
    CHECK(hair_cluster_next_sibling(ctx, r[1]).id == r[2].id);
    CHECK(hair_cluster_next_sibling(ctx, r[2]).id == 0);
    CHECK(hair_cluster_prev_sibling(ctx, r[2]).id == r[1].id);
    CHECK(hair_cluster_prev_sibling(ctx, r[1]).id == r[0].id);
    for (i = 0; i < 3; i++) {
        CHECK(hair_cluster_parent(ctx, r[i]).id == 0);
        CHECK(hair_cluster_first_child(ctx, r[i]).id == 0);
        CHECK_OK(hair_cluster_get_info(ctx, r[i], &info));
        CHECK(info.depth == 0 && info.children == 0);
        CHECK(info_agrees(ctx, r[i]));
    }

    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    for (i = 0; i < 8; i++) kids[i].id = 0xDEADu;
    CHECK_OK(hair_cluster_subdivide(ctx, r[1], &sd, kids, 8));
    for (i = 5; i < 8; i++) CHECK(kids[i].id == 0xDEADu); /* only count written */
    CHECK(hair_cluster_first_child(ctx, r[1]).id == kids[0].id);
    n = 0;
    for (c = hair_cluster_first_child(ctx, r[1]); c.id; c = hair_cluster_next_sibling(ctx, c)) {
        CHECK(n < 5);
        CHECK(c.id == kids[n].id);
        CHECK(hair_cluster_prev_sibling(ctx, c).id == (n ? kids[n - 1].id : 0u));
        CHECK(hair_cluster_parent(ctx, c).id == r[1].id);
        CHECK_OK(hair_cluster_get_info(ctx, c, &info));
        CHECK(info.depth == 1 && info.children == 0 && info.first_child.id == 0);
        CHECK(info_agrees(ctx, c));
        n++;
    }
    CHECK(n == 5);
    CHECK_OK(hair_cluster_get_info(ctx, r[1], &info));
    CHECK(info.children == 5 && info.first_child.id == kids[0].id && info.depth == 0);
    CHECK(info_agrees(ctx, r[1]));
    /* the roots are still linked the same way */
    CHECK(hair_cluster_next_sibling(ctx, r[1]).id == r[2].id);
    CHECK(hair_cluster_prev_sibling(ctx, r[1]).id == r[0].id);

    /* a cap smaller than count truncates the output, not the subdivision */
    sd.count = 3;
    kids2[1].id = 0xBEEFu;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[2], &sd, kids2, 1));
    CHECK(kids2[1].id == 0xBEEFu);
    CHECK_OK(hair_cluster_get_info(ctx, kids[2], &info));
    CHECK(info.children == 3 && info.first_child.id == kids2[0].id);
    for (c = info.first_child; c.id; c = hair_cluster_next_sibling(ctx, c)) {
        hair_cluster_info ci;
        CHECK_OK(hair_cluster_get_info(ctx, c, &ci));
        CHECK(ci.depth == 2 && ci.parent.id == kids[2].id);
        CHECK(info_agrees(ctx, c));
    }
    hair_model_get_stats(ctx, &st);
    CHECK(st.clusters == 3 + 5 + 3 && st.roots == 3 && st.leaves == 2 + 4 + 3 && st.max_depth == 2);

    /* unlinking the middle root relinks its neighbours */
    CHECK_OK(hair_cluster_delete(ctx, r[1]));
    CHECK(hair_cluster_next_sibling(ctx, r[0]).id == r[2].id);
    CHECK(hair_cluster_prev_sibling(ctx, r[2]).id == r[0].id);
    CHECK_OK(hair_cluster_delete(ctx, r[0]));
    CHECK(hair_cluster_first_root(ctx).id == r[2].id);
    CHECK(hair_cluster_prev_sibling(ctx, r[2]).id == 0);
    CHECK(info_agrees(ctx, r[2]));
}

/* ---- children stay inside the parent ---------------------------------- */

static void tree_children_inside_parent(void)
{
    static const uint64_t seeds[] = {1, 2, 3, 17, 12345};
    static const uint32_t counts[] = {2, 5, 12, 40};
    static const uint32_t relax[] = {40, 0, 1000}; /* default, raw samples, long relaxation */
    uint32_t si, ci;
    for (si = 0; si < sizeof seeds / sizeof seeds[0]; si++) {
        for (ci = 0; ci < sizeof counts / sizeof counts[0]; ci++) {
            hair_ctx *ctx = small_ctx(seeds[si], 128, 8);
            hair_cluster root, kids[40], grand[8];
            hair_scalp_contour pc, cc;
            hair_subdivide_desc sd;
            uint32_t i, n = counts[ci];
            CHECK(ctx);
            CHECK_OK(make_root(ctx, 0.45f, 0.55f, 0.15f, 0.5f, (uint32_t)(si * 7 + ci), 15.0f, &root));
            CHECK_OK(hair_cluster_get_scalp_contour(ctx, root, &pc));
            hair_subdivide_desc_init(&sd);
            sd.count = n;
            sd.relax_iterations = relax[(si + ci) % 3];
            CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 40));
            for (i = 0; i < n; i++) {
                double d, th, R;
                CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &cc));
                test_contour_polar(&pc, cc.center[0], cc.center[1], &d, &th);
                R = test_contour_R(&pc, th);
                CHECK_MSG(d < R + 1e-6, "seed %u count %u relax %u child %u: centre (%g, %g) at distance %g, parent R(%g) = %g", (unsigned)seeds[si],
                          n, sd.relax_iterations, i, (double)cc.center[0], (double)cc.center[1], d, th, R);
            }
            /* one level further: the grandchildren inside their parent */
            sd.count = 8;
            CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[0], &pc));
            CHECK_OK(hair_cluster_subdivide(ctx, kids[0], &sd, grand, 8));
            for (i = 0; i < 8; i++) {
                double d, th, R;
                CHECK_OK(hair_cluster_get_scalp_contour(ctx, grand[i], &cc));
                test_contour_polar(&pc, cc.center[0], cc.center[1], &d, &th);
                R = test_contour_R(&pc, th);
                CHECK_MSG(d < R + 1e-6, "seed %u count %u grandchild %u: distance %g >= R %g", (unsigned)seeds[si], n, i, d, R);
            }
            test_ctx_free(ctx);
        }
    }
}

/* ---- child contours and skeletons ------------------------------------- */

/* A root GC bent sideways with varying contours, scales and twist, so the
 * children's inheritance is visible. */
static hair_result bend_root(hair_ctx *ctx, hair_cluster c)
{
    hair_gc g;
    hair_result r = hair_cluster_get_gc(ctx, c, &g);
    uint32_t k, i;
    if (r) return r;
    for (k = 0; k < g.control_points; k++) {
        float kk = (float)k;
        g.points[k][0] += 0.25f * kk * kk;
        g.points[k][2] -= 0.4f * kk;
        g.radius[k] *= 1.0f - 0.06f * kk;
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) g.offsets[k][i] *= 1.0f - 0.06f * kk;
        g.scale_n[k] = 1.0f + 0.05f * kk;
        g.scale_b[k] = 1.0f - 0.04f * kk;
        g.twist[k] = 0.15f * kk;
    }
    return hair_cluster_set_gc(ctx, c, &g);
}

static int rel_near(double got, double want, double scale, double rel)
{
    return fabs(got - want) <= rel * (fabs(want) > scale ? fabs(want) : scale);
}

/* Checks every child of `parent` against the parent: scalp and world
 * contours scaled by rho/sqrt(N), points[0] = S(centre) (eq. 5), points[k]
 * = V_parent(r, theta, t_k). Returns 0 on success, else writes a message. */
static int check_children(hair_ctx *ctx, hair_cluster parent, const hair_cluster *kids, uint32_t n, float rho_s, float rho_w,
                          char *why, size_t cap)
{
    hair_scalp_contour pc, cc;
    hair_gc pg, cg;
    uint32_t i, k, j;
    double ss = rho_s / sqrt((double)n), ws = rho_w / sqrt((double)n);
    if (hair_cluster_get_scalp_contour(ctx, parent, &pc) || hair_cluster_get_gc(ctx, parent, &pg)) {
        snprintf(why, cap, "parent unreadable");
        return 1;
    }
    for (i = 0; i < n; i++) {
        double d, th, R;
        float r, P0[3], V[3];
        if (hair_cluster_get_scalp_contour(ctx, kids[i], &cc) || hair_cluster_get_gc(ctx, kids[i], &cg)) {
            snprintf(why, cap, "child %u unreadable", i);
            return 1;
        }
        if (!rel_near(cc.radius, pc.radius * ss, pc.radius * ss, 1e-5)) {
            snprintf(why, cap, "child %u scalp radius %.9g, want %.9g", i, (double)cc.radius, pc.radius * ss);
            return 1;
        }
        for (j = 0; j < HAIR_CONTOUR_SAMPLES; j++)
            if (!rel_near(cc.offsets[j], pc.offsets[j] * ss, pc.radius * ss, 1e-5)) {
                snprintf(why, cap, "child %u scalp offsets[%u] %.9g, want %.9g", i, j, (double)cc.offsets[j], pc.offsets[j] * ss);
                return 1;
            }
        for (k = 0; k < cg.control_points; k++) {
            if (!rel_near(cg.radius[k], pg.radius[k] * ws, pg.radius[k] * ws, 1e-5)) {
                snprintf(why, cap, "child %u world radius[%u] %.9g, want %.9g", i, k, (double)cg.radius[k], pg.radius[k] * ws);
                return 1;
            }
            for (j = 0; j < HAIR_CONTOUR_SAMPLES; j++)
                if (!rel_near(cg.offsets[k][j], pg.offsets[k][j] * ws, pg.radius[k] * ws, 1e-5)) {
                    snprintf(why, cap, "child %u world offsets[%u][%u] %.9g, want %.9g", i, k, j, (double)cg.offsets[k][j],
                             pg.offsets[k][j] * ws);
                    return 1;
                }
        }
        /* eq. 5: the root of the skeleton on the scalp */
        hair_scalp_eval(ctx, cc.center[0], cc.center[1], P0, 0);
        for (j = 0; j < 3; j++)
            if (fabs(cg.points[0][j] - P0[j]) > 1e-5) {
                snprintf(why, cap, "child %u points[0][%u] = %.9g, S(centre) = %.9g", i, j, (double)cg.points[0][j], (double)P0[j]);
                return 1;
            }
        /* the rest follows the parent's GC from the child's (r, theta) */
        test_contour_polar(&pc, cc.center[0], cc.center[1], &d, &th);
        R = test_contour_R(&pc, th);
        r = (float)(d / R);
        for (k = 1; k < cg.control_points; k++) {
            if (hair_cluster_eval(ctx, parent, r, (float)th, (float)k / (float)(cg.control_points - 1), V)) {
                snprintf(why, cap, "eval failed");
                return 1;
            }
            for (j = 0; j < 3; j++)
                if (fabs(cg.points[k][j] - V[j]) > 1e-4) {
                    snprintf(why, cap, "child %u (r %g, theta %g) points[%u][%u] = %.9g, parent V = %.9g", i, (double)r, th, k, j,
                             (double)cg.points[k][j], (double)V[j]);
                    return 1;
                }
        }
        /* scale and twist inherited */
        for (k = 0; k < cg.control_points; k++)
            if (cg.scale_n[k] != pg.scale_n[k] || cg.scale_b[k] != pg.scale_b[k] || cg.twist[k] != pg.twist[k]) {
                snprintf(why, cap, "child %u scale/twist[%u] not inherited", i, k);
                return 1;
            }
    }
    return 0;
}

static void child_checks_for(uint32_t K)
{
    hair_ctx *ctx = small_ctx(7 + K, 64, K);
    hair_cluster root, kids[5], grand[4];
    hair_subdivide_desc sd;
    char why[256];
    CHECK_MSG(ctx, "no context with control_points = %u", K);
    CHECK_OK(make_root(ctx, 0.5f, 0.45f, 0.12f, 0.6f, 11u + K, 18.0f, &root));
    CHECK_OK(bend_root(ctx, root));
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    sd.rho_scalp = 1.3f;
    sd.rho_world = 0.9f;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 5));
    CHECK_MSG(!check_children(ctx, root, kids, 5, 1.3f, 0.9f, why, sizeof why), "K = %u, level 1: %s", K, why);
    sd.count = 3;
    sd.rho_scalp = 1.5f;
    sd.rho_world = 1.0f;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[1], &sd, grand, 3));
    CHECK_MSG(!check_children(ctx, kids[1], grand, 3, 1.5f, 1.0f, why, sizeof why), "K = %u, level 2: %s", K, why);
    /* default rhos */
    hair_subdivide_desc_init(&sd);
    sd.count = 4;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[3], &sd, grand, 4));
    CHECK_MSG(!check_children(ctx, kids[3], grand, 4, 1.4f, 1.0f, why, sizeof why), "K = %u, defaults: %s", K, why);
    test_ctx_free(ctx);
}

static void tree_child_contours_and_skeletons(void)
{
    child_checks_for(8);
    if (test__failed) return;
    child_checks_for(12);
    if (test__failed) return;
    child_checks_for(16);
}

/* ---- relaxation ------------------------------------------------------- */

static double min_center_distance(const hair_ctx *ctx, const hair_cluster *kids, uint32_t n)
{
    double best = 1e30;
    uint32_t i, j;
    hair_scalp_contour a, b;
    for (i = 0; i < n; i++) {
        hair_cluster_get_scalp_contour(ctx, kids[i], &a);
        for (j = i + 1; j < n; j++) {
            double du, dv, d;
            hair_cluster_get_scalp_contour(ctx, kids[j], &b);
            du = (double)a.center[0] - b.center[0];
            dv = (double)a.center[1] - b.center[1];
            d = sqrt(du * du + dv * dv);
            if (d < best) best = d;
        }
    }
    return best;
}

static void tree_relaxation_spreads_children(void)
{
    static const uint32_t counts[] = {8, 16, 32};
    uint64_t seed;
    uint32_t ci;
    for (seed = 1; seed <= 8; seed++) {
        for (ci = 0; ci < 3; ci++) {
            hair_ctx *raw = small_ctx(seed, 64, 8), *rel = small_ctx(seed, 64, 8);
            hair_cluster ra, rb, ka[32], kb[32];
            hair_subdivide_desc sd;
            double dmin_raw, dmin_rel;
            uint32_t n = counts[ci];
            CHECK(raw && rel);
            CHECK_OK(make_root(raw, 0.5f, 0.5f, 0.2f, 0.4f, (uint32_t)seed, 15.0f, &ra));
            CHECK_OK(make_root(rel, 0.5f, 0.5f, 0.2f, 0.4f, (uint32_t)seed, 15.0f, &rb));
            CHECK(hair_model_hash(raw) == hair_model_hash(rel));
            hair_subdivide_desc_init(&sd);
            sd.count = n;
            sd.relax_iterations = 0;
            CHECK_OK(hair_cluster_subdivide(raw, ra, &sd, ka, 32));
            hair_subdivide_desc_init(&sd);
            sd.count = n;
            CHECK(sd.relax_iterations == 40);
            CHECK_OK(hair_cluster_subdivide(rel, rb, &sd, kb, 32));
            dmin_raw = min_center_distance(raw, ka, n);
            dmin_rel = min_center_distance(rel, kb, n);
            CHECK_MSG(dmin_rel > dmin_raw, "seed %u N %u: min centre distance %g after relaxation, %g before", (unsigned)seed, n,
                      dmin_rel, dmin_raw);
            test_ctx_free(raw);
            test_ctx_free(rel);
        }
    }
}

/* ---- deletion --------------------------------------------------------- */

static void tree_delete_children_undoes_subdivision(void)
{
    hair_ctx *ctx = small_ctx(5, 64, 8);
    hair_cluster root, other, kids[6], grand[4], all[64];
    hair_subdivide_desc sd;
    hair_model_stats before, mid, after;
    hair_cluster_info info;
    hair_gc g0, g1, o0, o1;
    hair_scalp_contour s0, s1;
    uint32_t i, n;
    CHECK(ctx);
    CHECK_OK(make_root(ctx, 0.4f, 0.5f, 0.15f, 0.3f, 1u, 15.0f, &root));
    CHECK_OK(make_root(ctx, 0.7f, 0.5f, 0.1f, 0.3f, 2u, 15.0f, &other));
    CHECK_OK(bend_root(ctx, root));
    hair_model_get_stats(ctx, &before);
    CHECK_OK(hair_cluster_get_gc(ctx, root, &g0));
    CHECK_OK(hair_cluster_get_gc(ctx, other, &o0));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, root, &s0));
    hair_subdivide_desc_init(&sd);
    sd.count = 6;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 6));
    sd.count = 4;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[2], &sd, grand, 4));
    hair_model_get_stats(ctx, &mid);
    CHECK(mid.clusters == before.clusters + 10);
    CHECK(mid.leaves == before.leaves - 1 + 5 + 4);
    CHECK(mid.max_depth == 2);
    n = collect_subtree(ctx, root, all, 64);
    CHECK(n == 11);
    /* the parent's own GC is not touched by subdividing */
    CHECK_OK(hair_cluster_get_gc(ctx, root, &g1));
    CHECK(same_gc(&g0, &g1));

    CHECK_OK(hair_cluster_delete_children(ctx, root));
    hair_model_get_stats(ctx, &after);
    CHECK(after.clusters == before.clusters);
    CHECK(after.roots == before.roots);
    CHECK(after.leaves == before.leaves);
    CHECK(after.max_depth == before.max_depth);
    CHECK(hair_cluster_valid(ctx, root));
    CHECK_OK(hair_cluster_get_info(ctx, root, &info));
    CHECK(info.first_child.id == 0 && info.children == 0);
    CHECK(hair_cluster_first_child(ctx, root).id == 0);
    for (i = 1; i < n; i++) CHECK_MSG(!hair_cluster_valid(ctx, all[i]), "descendant %u still valid", i);
    CHECK_OK(hair_cluster_get_gc(ctx, root, &g1));
    CHECK(same_gc(&g0, &g1));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, root, &s1));
    CHECK(memcmp(&s0, &s1, sizeof s0) == 0);
    CHECK_OK(hair_cluster_get_gc(ctx, other, &o1));
    CHECK(same_gc(&o0, &o1));
    /* deleting the children of a leaf is a no-op; the root can be subdivided again */
    CHECK_OK(hair_cluster_delete_children(ctx, root));
    hair_model_get_stats(ctx, &after);
    CHECK(after.clusters == before.clusters);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 3));
    hair_model_get_stats(ctx, &after);
    CHECK(after.clusters == before.clusters + 3);
}

static void tree_delete_removes_subtree(void)
{
    hair_ctx *ctx = small_ctx(9, 12, 8);
    hair_cluster a, b, kids[5], grand[3], sub[64];
    hair_subdivide_desc sd;
    hair_model_stats st0, st1;
    uint32_t i, n;
    CHECK(ctx);
    CHECK_OK(make_root(ctx, 0.35f, 0.5f, 0.12f, 0.3f, 3u, 15.0f, &a));
    CHECK_OK(make_root(ctx, 0.65f, 0.5f, 0.12f, 0.3f, 4u, 15.0f, &b));
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 5));
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[4], &sd, grand, 3));
    sd.count = 2;
    CHECK_OK(hair_cluster_subdivide(ctx, b, &sd, 0, 0));
    hair_model_get_stats(ctx, &st0);
    CHECK(st0.clusters == 2 + 5 + 3 + 2);
    n = collect_subtree(ctx, a, sub, 64);
    CHECK(n == 1 + 5 + 3);
    CHECK_OK(hair_cluster_delete(ctx, a));
    hair_model_get_stats(ctx, &st1);
    CHECK_MSG(st1.clusters == st0.clusters - n, "clusters %u after deleting a sub-tree of %u from %u", st1.clusters, n, st0.clusters);
    CHECK(st1.roots == 1 && st1.leaves == 2 && st1.max_depth == 1);
    for (i = 0; i < n; i++) CHECK_MSG(!hair_cluster_valid(ctx, sub[i]), "cluster %u of the deleted sub-tree still valid", i);
    CHECK(hair_cluster_first_root(ctx).id == b.id);
    CHECK(hair_cluster_prev_sibling(ctx, b).id == 0 && hair_cluster_next_sibling(ctx, b).id == 0);
    /* deleting a child: its parent keeps the other children */
    {
        hair_cluster c0 = hair_cluster_first_child(ctx, b), c1 = hair_cluster_next_sibling(ctx, c0);
        hair_cluster_info info;
        CHECK(c0.id && c1.id);
        CHECK_OK(hair_cluster_delete(ctx, c0));
        CHECK_OK(hair_cluster_get_info(ctx, b, &info));
        CHECK(info.children == 1 && info.first_child.id == c1.id);
        CHECK(hair_cluster_prev_sibling(ctx, c1).id == 0);
    }
    /* the context was full; the freed clusters are reusable */
    {
        hair_cluster c1 = hair_cluster_first_child(ctx, b);
        sd.count = 10;
        CHECK_OK(hair_cluster_subdivide(ctx, c1, &sd, 0, 0));
        hair_model_get_stats(ctx, &st1);
        CHECK(st1.clusters == 12);
    }
}

/* ---- appendix A ------------------------------------------------------- */

static void appendix_a_for(uint32_t K)
{
    static const float centers[][2] = {{0.5f, 0.5f}, {0.3f, 0.62f}, {0.72f, 0.28f}, {0.2f, 0.8f}};
    uint32_t ci;
    {
        hair_ctx *ctx = small_ctx(1, 16, K);
        CHECK_MSG(ctx, "no context with control_points = %u", K);
        for (ci = 0; ci < 4; ci++) {
            hair_cluster c;
            hair_gc g;
            hair_scalp_contour sc;
            float P0[3], N0[3], L = 14.0f + 3.0f * (float)ci;
            uint32_t k, i, j;
            CHECK_OK(make_root(ctx, centers[ci][0], centers[ci][1], 0.1f, 0.6f, 20u + ci, L, &c));
            CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
            CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &sc));
            CHECK(g.control_points == K);
            CHECK_OK(hair_scalp_eval(ctx, sc.center[0], sc.center[1], P0, N0));
            for (k = 0; k < K; k++) {
                double step = (double)k * L / (double)(K - 1);
                for (j = 0; j < 3; j++)
                    CHECK_MSG(fabs(g.points[k][j] - (P0[j] + step * N0[j])) <= 1e-4, "K %u root %u: points[%u][%u] = %.9g, want %.9g", K, ci,
                              k, j, (double)g.points[k][j], P0[j] + step * N0[j]);
            }
            for (k = 1; k < K; k++) {
                CHECK_MSG(g.radius[k] == g.radius[0], "K %u root %u: radius[%u] differs from radius[0]", K, ci, k);
                for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++)
                    CHECK_MSG(g.offsets[k][i] == g.offsets[0][i], "K %u root %u: offsets[%u][%u] differs", K, ci, k, i);
            }
            for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
                double th = 2 * TT_PI * i / HAIR_CONTOUR_SAMPLES, Rs = (double)sc.radius + sc.offsets[i], d[3], h, dist;
                float Ri[3];
                CHECK_OK(hair_scalp_eval(ctx, (float)(sc.center[0] + Rs * cos(th)), (float)(sc.center[1] + Rs * sin(th)), Ri, 0));
                for (j = 0; j < 3; j++) d[j] = (double)Ri[j] - P0[j];
                h = d[0] * N0[0] + d[1] * N0[1] + d[2] * N0[2];
                for (j = 0; j < 3; j++) d[j] -= h * N0[j];
                dist = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                for (k = 0; k < K; k++)
                    CHECK_MSG(fabs((double)g.radius[k] + g.offsets[k][i] - dist) <= 1e-4, "K %u root %u: R''(theta_%u) at k %u = %.9g, want %.9g",
                              K, ci, i, k, (double)g.radius[k] + g.offsets[k][i], dist);
            }
            CHECK(g.scale_n[0] == 1.0f && g.scale_b[0] == 1.0f && g.twist[0] == 0.0f);
        }
        test_ctx_free(ctx);
    }
}

static void tree_root_appendix_a(void)
{
    appendix_a_for(8);
    if (test__failed) return;
    appendix_a_for(12);
    if (test__failed) return;
    appendix_a_for(16);
}

/* control_points below 8: the same checks (separate, so that a fault in
 * the layout of small configurations is reported on its own) */
static void tree_control_points_4(void)
{
    appendix_a_for(4);
    if (test__failed) return;
    child_checks_for(4);
}

/* A root contour that reaches past the scalp's border: its children's
 * centres stay on the scalp, [0,1]^2, and inside the parent. */
static void tree_children_stay_on_scalp(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_subdivide_desc sd;
    hair_cluster c, kids[40];
    uint32_t i;
    CHECK(ctx);
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.03f;
    rd.contour.center[1] = 0.97f;
    rd.contour.radius = 0.3f;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
    hair_subdivide_desc_init(&sd);
    sd.count = 40;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 40));
    for (i = 0; i < 40; i++) {
        hair_scalp_contour sc;
        float du, dv;
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &sc));
        CHECK_MSG(sc.center[0] >= 0 && sc.center[0] <= 1 && sc.center[1] >= 0 && sc.center[1] <= 1, "child %u at (%g, %g)", i,
                  (double)sc.center[0], (double)sc.center[1]);
        du = sc.center[0] - 0.03f;
        dv = sc.center[1] - 0.97f;
        CHECK(sqrtf(du * du + dv * dv) <= 0.3f + 1e-6f);
    }
}

static void tree_cluster_names(void)
{
    /* set, get, undo, the model hash, and the errors that name the byte */
    hair_ctx *ctx = test_ctx_example(3);
    hair_cluster c, d;
    char out[HAIR_MAX_NAME + 1], small[4];
    char longest[HAIR_MAX_NAME + 2];
    uint64_t h0;
    CHECK(ctx);
    c = hair_cluster_first_root(ctx);
    d = hair_cluster_next_sibling(ctx, c);
    h0 = hair_model_hash(ctx);
    CHECK(hair_cluster_get_name(ctx, c, out, sizeof out) == 0 && out[0] == '\0');
    CHECK_OK(hair_cluster_set_name(ctx, c, "fringe \xc3\xa9t\xc3\xa9"));
    CHECK(hair_cluster_get_name(ctx, c, out, sizeof out) == 12 && !strcmp(out, "fringe \xc3\xa9t\xc3\xa9"));
    CHECK(hair_cluster_get_name(ctx, c, small, sizeof small) == 12 && !strcmp(small, "fri"));
    CHECK(hair_cluster_get_name(ctx, c, NULL, 0) == 12);
    CHECK(hair_cluster_get_name(ctx, d, out, sizeof out) == 0);
    CHECK(hair_model_hash(ctx) != h0);
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_cluster_get_name(ctx, c, out, sizeof out) == 0);
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_redo(ctx));
    CHECK(hair_cluster_get_name(ctx, c, out, sizeof out) == 12);
    /* the longest name fits, one byte more is refused and changes nothing */
    memset(longest, 'x', HAIR_MAX_NAME);
    longest[HAIR_MAX_NAME] = '\0';
    CHECK_OK(hair_cluster_set_name(ctx, d, longest));
    CHECK(hair_cluster_get_name(ctx, d, out, sizeof out) == HAIR_MAX_NAME && !strcmp(out, longest));
    longest[HAIR_MAX_NAME] = 'x';
    longest[HAIR_MAX_NAME + 1] = '\0';
    CHECK(hair_cluster_set_name(ctx, d, longest) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "longer than 31 bytes") != NULL);
    CHECK(hair_cluster_set_name(ctx, d, "tab\there") == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "byte 3 (0x9)") != NULL, "%s", hair_ctx_message(ctx));
    CHECK(hair_cluster_get_name(ctx, d, out, sizeof out) == HAIR_MAX_NAME);
    /* NULL and "" remove it; a dead handle is refused */
    CHECK_OK(hair_cluster_set_name(ctx, d, ""));
    CHECK(hair_cluster_get_name(ctx, d, out, sizeof out) == 0);
    CHECK_OK(hair_cluster_set_name(ctx, c, NULL));
    CHECK(hair_cluster_get_name(ctx, c, out, sizeof out) == 0);
    {
        hair_cluster kid = hair_cluster_first_child(ctx, c);
        CHECK(kid.id != 0);
        CHECK_OK(hair_cluster_set_name(ctx, kid, "gone"));
        CHECK_OK(hair_cluster_delete_children(ctx, c));
        CHECK(hair_cluster_get_name(ctx, kid, out, sizeof out) == HAIR_E_HANDLE);
        CHECK(hair_cluster_set_name(ctx, kid, "x") == HAIR_E_HANDLE);
    }
}

const test_case tree_tests[] = {
    {"tree_handles", tree_handles},
    {"tree_traversal", tree_traversal},
    {"tree_children_inside_parent", tree_children_inside_parent},
    {"tree_children_stay_on_scalp", tree_children_stay_on_scalp},
    {"tree_child_contours_and_skeletons", tree_child_contours_and_skeletons},
    {"tree_relaxation_spreads_children", tree_relaxation_spreads_children},
    {"tree_delete_children_undoes_subdivision", tree_delete_children_undoes_subdivision},
    {"tree_delete_removes_subtree", tree_delete_removes_subtree},
    {"tree_root_appendix_a", tree_root_appendix_a},
    {"tree_control_points_4", tree_control_points_4},
    {"tree_cluster_names", tree_cluster_names},
    {NULL, NULL},
};
