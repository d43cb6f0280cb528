/* Editing (§5.1, §5.2, appendix C): bind/update, move/scale/twist, curl,
 * temporary binding, copy/paste. */
#include "test.h"
#include "gc.h"
#include "tree.h"

static hair_cluster first_root_with_children(hair_ctx *ctx)
{
    hair_cluster c;
    for (c = hair_cluster_first_root(ctx); c.id; c = hair_cluster_next_sibling(ctx, c))
        if (hair_cluster_first_child(ctx, c).id) return c;
    return c;
}

/* Every cluster strictly below c, depth first, into out (returns count). */
static uint32_t below(hair_ctx *ctx, hair_cluster c, hair_cluster *out, uint32_t cap)
{
    hair_cluster stack[4096];
    uint32_t top = 0, n = 0;
    hair_cluster k;
    for (k = hair_cluster_first_child(ctx, c); k.id; k = hair_cluster_next_sibling(ctx, k)) stack[top++] = k;
    while (top) {
        hair_cluster s = stack[--top];
        if (n < cap) out[n] = s;
        n++;
        for (k = hair_cluster_first_child(ctx, s); k.id; k = hair_cluster_next_sibling(ctx, k))
            if (top < 4096) stack[top++] = k;
    }
    return n;
}

static double dist3(const float *a, const float *b)
{
    return sqrt((double)(a[0] - b[0]) * (a[0] - b[0]) + (double)(a[1] - b[1]) * (a[1] - b[1]) + (double)(a[2] - b[2]) * (a[2] - b[2]));
}

/* V(bind(P)) = P for control points of descendants and for points around
 * and past the ends of the skeleton. */
static void edit_bind_round_trip(void)
{
    hair_ctx *ctx = test_ctx_example(1);
    hair_cluster c, list[64];
    double worst = 0;
    uint32_t n, i, k;
    int j;
    CHECK(ctx);
    c = first_root_with_children(ctx);
    n = below(ctx, c, list, 64);
    CHECK(n > 30 && n <= 64);
    for (i = 0; i < n; i++) {
        hair_gc g;
        CHECK_OK(hair_cluster_get_gc(ctx, list[i], &g));
        for (k = 0; k < g.control_points; k++) {
            float r, th, t, q[3];
            CHECK_OK(hair_cluster_bind(ctx, c, g.points[k], &r, &th, &t));
            CHECK_OK(hair_cluster_eval(ctx, c, r, th, t, q));
            if (dist3(q, g.points[k]) > worst) worst = dist3(q, g.points[k]);
        }
    }
    /* points around the cluster, inside and out to 1.5 R, and past its ends */
    for (j = 0; j < 400; j++) {
        float p[3], r, th, t, q[3];
        CHECK_OK(hair_cluster_eval(ctx, c, 1.5f * (float)(j % 7) / 6.0f, 0.37f * (float)j, -0.2f + 1.4f * (float)j / 399.0f, p));
        CHECK_OK(hair_cluster_bind(ctx, c, p, &r, &th, &t));
        CHECK_OK(hair_cluster_eval(ctx, c, r, th, t, q));
        if (dist3(q, p) > worst) worst = dist3(q, p);
    }
    printf("  edit: bind/update round trip within %.3g cm\n", worst);
    CHECK_MSG(worst < 1e-4, "round trip off by %.3g cm", worst);
}

/* Moving a root's whole skeleton, roots included (move_root), slides its
 * root over the scalp and translates the skeleton with it; every
 * descendant's control points but the root move by the same vector, their
 * roots slide onto the scalp under their contours' new centres (eq. 5). */
static void edit_translate_moves_descendants(void)
{
    hair_ctx *ctx = test_ctx_example(2);
    hair_cluster c, list[64];
    hair_gc before[64], g0, g1;
    hair_edit_desc ed;
    const float d[3] = {1.5f, -2.0f, 0.75f};
    float D[3];
    uint32_t n, i, k, j;
    CHECK(ctx);
    c = first_root_with_children(ctx);
    n = below(ctx, c, list, 64);
    for (i = 0; i < n; i++) CHECK_OK(hair_cluster_get_gc(ctx, list[i], &before[i]));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    ed.move_root = 1;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 0.3f, 0.3f, 0.3f)); /* steps do not accumulate */
    CHECK_OK(hair_edit_move(ctx, d[0], d[1], d[2]));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    /* the root landed on the scalp; the skeleton went with it */
    for (j = 0; j < 3; j++) D[j] = g1.points[0][j] - g0.points[0][j];
    CHECK(dist3(g1.points[0], g0.points[0]) > 1.0);
    for (k = 1; k < g1.control_points; k++)
        for (j = 0; j < 3; j++) CHECK_NEAR(g1.points[k][j] - g0.points[k][j], D[j], 1e-4);
    for (i = 0; i < n; i++) {
        hair_gc g;
        hair_scalp_contour sc;
        float p[3];
        CHECK_OK(hair_cluster_get_gc(ctx, list[i], &g));
        for (k = 1; k < g.control_points; k++)
            for (j = 0; j < 3; j++) CHECK_NEAR(g.points[k][j] - before[i].points[k][j], D[j], 2e-4);
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, list[i], &sc));
        CHECK_OK(hair_scalp_eval(ctx, sc.center[0], sc.center[1], p, NULL));
        CHECK(dist3(p, g.points[0]) < 1e-4);
    }
    CHECK_OK(hair_update(ctx));
    CHECK(test_strand_roots_off_scalp(ctx) < 1e-4);
    CHECK(test_cluster_roots_off_scalp(ctx) < 1e-4);
}

/* A twist of pi/2 rotates the children's offsets from a straight parent's
 * axis by pi/2 about it. */
static void edit_twist_rotates_children(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster c, kids[6];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_gc before[6], pg;
    uint32_t i, k;
    CHECK(ctx);
    c = test_root_at(ctx, 0.5f, 0.3f, 0.15f, 20.0f);
    CHECK(c.id);
    hair_subdivide_desc_init(&sd);
    sd.count = 6;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 6));
    for (i = 0; i < 6; i++) CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &before[i]));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &pg));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_twist(ctx, (float)M_PI_2));
    CHECK_OK(hair_edit_end(ctx));
    for (i = 0; i < 6; i++) {
        hair_gc g;
        CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &g));
        for (k = 1; k < g.control_points; k++) {
            float r, th, t, f[12], a[3], b[3], x[3];
            int j;
            /* the parent's frame where the child's point was bound */
            CHECK_OK(hair_cluster_bind(ctx, c, g.points[k], &r, &th, &t));
            CHECK_OK(hair_cluster_eval_frame(ctx, c, t, f));
            for (j = 0; j < 3; j++) {
                a[j] = before[i].points[k][j] - f[j];
                b[j] = g.points[k][j] - f[j];
            }
            /* rotating a by +pi/2 about T: T x a (a is perpendicular to T) */
            x[0] = f[4] * a[2] - f[5] * a[1];
            x[1] = f[5] * a[0] - f[3] * a[2];
            x[2] = f[3] * a[1] - f[4] * a[0];
            for (j = 0; j < 3; j++) CHECK_NEAR(b[j], x[j], 2e-4);
        }
    }
}

/* Scaling S_N spreads the children along N only; the edited cluster's own
 * contour radius scales. */
static void edit_scale(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster c, kids[5];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_gc g0, g1, k0, k1;
    float tk[16];
    uint32_t k;
    CHECK(ctx);
    c = test_root_at(ctx, 0.4f, 0.5f, 0.12f, 15.0f);
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 5));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    CHECK_OK(hair_cluster_get_gc(ctx, kids[2], &k0));
    for (k = 1; k < k0.control_points; k++) {
        float r, th;
        CHECK_OK(hair_cluster_bind(ctx, c, k0.points[k], &r, &th, &tk[k]));
    }
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_scale(ctx, 2.0f, 1.0f, 1.5f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    CHECK_OK(hair_cluster_get_gc(ctx, kids[2], &k1));
    for (k = 0; k < g1.control_points; k++) {
        CHECK_NEAR(g1.scale_n[k], 2.0f * g0.scale_n[k], 1e-6);
        CHECK_NEAR(g1.scale_b[k], g0.scale_b[k], 1e-6);
        CHECK_NEAR(g1.radius[k], 1.5f * g0.radius[k], 1e-5);
    }
    for (k = 1; k < k1.control_points; k++) {
        float f[12], a[3], b[3];
        int j;
        /* the skeleton did not move: the frame where the point was bound */
        CHECK_OK(hair_cluster_eval_frame(ctx, c, tk[k], f));
        for (j = 0; j < 3; j++) {
            a[j] = k0.points[k][j] - f[j];
            b[j] = k1.points[k][j] - f[j];
        }
        /* N component x 2 * 1.5, B component x 1.5 */
        CHECK_NEAR(b[0] * f[6] + b[1] * f[7] + b[2] * f[8], 3.0 * (a[0] * f[6] + a[1] * f[7] + a[2] * f[8]), 5e-4);
        CHECK_NEAR(b[0] * f[9] + b[1] * f[10] + b[2] * f[11], 1.5 * (a[0] * f[9] + a[1] * f[10] + a[2] * f[11]), 5e-4);
    }
}

/* The falloff: the picked point moves fully, neighbours less, far points
 * not at all; point 0 stays on the scalp. */
static void edit_falloff(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster c;
    hair_edit_desc ed;
    hair_gc g0, g1;
    float moved[16];
    uint32_t k;
    CHECK(ctx);
    c = test_root_at(ctx, 0.5f, 0.5f, 0.1f, 20.0f);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 2;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 0, 0, 2.0f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    for (k = 0; k < g1.control_points; k++) moved[k] = g1.points[k][2] - g0.points[k][2];
    CHECK_NEAR(moved[4], 2.0, 1e-5);
    CHECK(moved[3] > 0.5f && moved[3] < 2.0f && moved[5] > 0.5f && moved[5] < 2.0f);
    CHECK(moved[2] > 0 && moved[2] < moved[3]);
    CHECK(moved[1] == 0 && moved[7] == 0 && moved[0] == 0);
}

/* Curl: the cluster keeps its GC and carries the curl; its children are
 * seen turned about its axis by Omega(t) = 2 pi turns max(0, (t - ramp) /
 * (1 - ramp)) at each control point's t (their own GCs unchanged). */
static void edit_curl_spirals_children(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster c, kids[8];
    hair_subdivide_desc sd;
    hair_curl_desc cd, got;
    hair_gc g0, g, k0[8];
    uint32_t i, k;
    CHECK(ctx);
    c = test_root_at(ctx, 0.5f, 0.4f, 0.15f, 24.0f);
    hair_subdivide_desc_init(&sd);
    sd.count = 8;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 8));
    for (i = 0; i < 8; i++) CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &k0[i]));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    hair_curl_desc_init(&cd);
    cd.turns = 1.0f;
    cd.phase = 0.0f;
    cd.ramp = 0.25f;
    CHECK_OK(hair_cluster_curl(ctx, c, &cd));
    CHECK_OK(hair_cluster_get_curl(ctx, c, &got));
    CHECK(got.turns == 1.0f && got.ramp == 0.25f && got.phase == 0 && got.radius == 0);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
    CHECK(memcmp(g.points, g0.points, sizeof g.points) == 0 && memcmp(g.twist, g0.twist, sizeof g.twist) == 0);
    for (i = 0; i < 8; i++) {
        hair_gc kg;
        CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &kg));
        CHECK(memcmp(kg.points, k0[i].points, sizeof kg.points) == 0);
        for (k = 1; k < kg.control_points; k++) {
            const float t = (float)k / (float)(kg.control_points - 1);
            float f[12], seen[3], a[3], b[3];
            double turn, expect, s = ((double)t - 0.25) / 0.75;
            int j;
            CHECK_OK(hair_cluster_eval(ctx, kids[i], 0, 0, t, seen));
            CHECK_OK(hair_cluster_eval_frame(ctx, c, t, f));
            for (j = 0; j < 3; j++) {
                a[j] = k0[i].points[k][j] - f[j];
                b[j] = seen[j] - f[j];
            }
            turn = atan2(f[3] * (a[1] * b[2] - a[2] * b[1]) + f[4] * (a[2] * b[0] - a[0] * b[2]) + f[5] * (a[0] * b[1] - a[1] * b[0]),
                         a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
            expect = fmod(2 * M_PI * (s > 0 ? s : 0) + M_PI, 2 * M_PI) - M_PI;
            CHECK_MSG(fabs(fmod(turn - expect + 3 * M_PI, 2 * M_PI) - M_PI) < 2e-3, "child %u point %u turned %.4f, Omega = %.4f", i, k, turn, expect);
            /* the turn keeps the distance from the axis (S_N = S_B = 1) */
            CHECK_NEAR(dist3(seen, f), dist3(k0[i].points[k], f), 1e-4);
        }
    }
    /* zero turns removes it: the children are seen where they are */
    cd.turns = 0;
    CHECK_OK(hair_cluster_curl(ctx, c, &cd));
    {
        float seen[3];
        CHECK_OK(hair_cluster_eval(ctx, kids[0], 0, 0, 1.0f, seen));
        CHECK_NEAR(dist3(seen, k0[0].points[7]), 0, 1e-5);
    }
    test_ctx_free(ctx);
}

/* A leaf curled with a radius winds its axis into a helix around the old one. */
static void edit_curl_leaf_helix(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster c;
    hair_curl_desc cd;
    hair_gc g0, g1;
    uint32_t k;
    CHECK(ctx);
    c = test_root_at(ctx, 0.5f, 0.4f, 0.05f, 20.0f);
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    hair_curl_desc_init(&cd);
    cd.turns = 1.5f;
    cd.radius = 0.8f;
    CHECK_OK(hair_cluster_curl(ctx, c, &cd));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    CHECK(memcmp(g1.points, g0.points, sizeof g0.points) == 0);
    for (k = 0; k < g1.control_points; k++) {
        float seen[3];
        CHECK_OK(hair_cluster_eval(ctx, c, 0, 0, (float)k / (float)(g1.control_points - 1), seen));
        /* the root stays on the scalp; the helix is at full radius from the
         * second control point on */
        CHECK_NEAR(dist3(seen, g0.points[k]), k ? 0.8 : 0.0, 1e-4);
    }
    test_ctx_free(ctx);
}

/* Temporary binding: two unrelated roots follow a binder's move together,
 * and stop following when released. */
static void edit_temporary_binding(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster binder, a, b, both[2], kids[4];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_gc ga0, gb0, gk0, ga1, gb1, gk1, gbinder0, gbinder1;
    uint32_t k;
    int j;
    CHECK(ctx);
    binder = test_root_at(ctx, 0.5f, 0.3f, 0.1f, 20.0f);
    a = test_root_at(ctx, 0.2f, 0.6f, 0.1f, 20.0f);
    b = test_root_at(ctx, 0.8f, 0.6f, 0.1f, 20.0f);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 4));
    both[0] = a;
    both[1] = b;
    CHECK_OK(hair_cluster_bind_temporary(ctx, binder, both, 2));
    CHECK(hair_cluster_temporary_binder(ctx, a).id == binder.id);
    CHECK(hair_cluster_temporary_binder(ctx, kids[0]).id == 0);
    CHECK_OK(hair_cluster_get_gc(ctx, a, &ga0));
    CHECK_OK(hair_cluster_get_gc(ctx, b, &gb0));
    CHECK_OK(hair_cluster_get_gc(ctx, kids[1], &gk0));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    ed.move_root = 1;
    CHECK_OK(hair_cluster_get_gc(ctx, binder, &gbinder0));
    CHECK_OK(hair_edit_begin(ctx, binder, &ed));
    CHECK_OK(hair_edit_move(ctx, 2.0f, -1.0f, 0.5f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, binder, &gbinder1));
    CHECK_OK(hair_cluster_get_gc(ctx, a, &ga1));
    CHECK_OK(hair_cluster_get_gc(ctx, b, &gb1));
    CHECK_OK(hair_cluster_get_gc(ctx, kids[1], &gk1));
    for (k = 1; k < ga1.control_points; k++)
        for (j = 0; j < 3; j++) {
            /* the binder's root slid over the scalp, its skeleton with it */
            const float d[3] = {gbinder1.points[0][0] - gbinder0.points[0][0], gbinder1.points[0][1] - gbinder0.points[0][1],
                                gbinder1.points[0][2] - gbinder0.points[0][2]};
            CHECK_NEAR(ga1.points[k][j] - ga0.points[k][j], d[j], 3e-4);
            CHECK_NEAR(gb1.points[k][j] - gb0.points[k][j], d[j], 3e-4);
            CHECK_NEAR(gk1.points[k][j] - gk0.points[k][j], d[j], 3e-4);
        }
    CHECK_OK(hair_cluster_release_temporary(ctx, binder));
    CHECK(hair_cluster_temporary_binder(ctx, a).id == 0);
    CHECK_OK(hair_edit_begin(ctx, binder, &ed));
    CHECK_OK(hair_edit_move(ctx, 1.0f, 0, 0));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, a, &ga0));
    CHECK(memcmp(&ga0, &ga1, sizeof ga0) == 0);
    /* deleting the binder clears the binding; undo brings both back */
    CHECK_OK(hair_cluster_bind_temporary(ctx, binder, &a, 1));
    CHECK_OK(hair_cluster_delete(ctx, binder));
    CHECK(hair_cluster_temporary_binder(ctx, a).id == 0);
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_cluster_temporary_binder(ctx, a).id == binder.id);
    /* a cluster and its own child in one call: each follows the binder */
    both[0] = a;
    both[1] = kids[0];
    CHECK_OK(hair_cluster_bind_temporary(ctx, binder, both, 2));
    CHECK(hair_cluster_temporary_binder(ctx, kids[0]).id == binder.id);
    /* the binder itself: refused, the model as it was */
    CHECK(hair_cluster_bind_temporary(ctx, binder, &binder, 1) == HAIR_E_ARGUMENT);
}

/* The whole GC of c, bit for bit, into g (for memcmp). */
static int gc_bits(hair_ctx *ctx, hair_cluster c, hair_gc *g)
{
    memset(g, 0, sizeof *g);
    return hair_cluster_get_gc(ctx, c, g) == HAIR_OK;
}

static hair_result move_whole(hair_ctx *ctx, hair_cluster c, float dx, float dy, float dz)
{
    hair_edit_desc ed;
    hair_result r;
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    if ((r = hair_edit_begin(ctx, c, &ed)) != HAIR_OK) return r;
    if ((r = hair_edit_move(ctx, dx, dy, dz)) != HAIR_OK) return r;
    return hair_edit_end(ctx);
}

/* Where §5.1 says the control points 1..K-1 of follower f go when v is
 * edited: bound to v before (bind), evaluated on v after (update). */
typedef struct bound_points {
    float r[HAIR_MAX_CONTROL_POINTS], theta[HAIR_MAX_CONTROL_POINTS], t[HAIR_MAX_CONTROL_POINTS];
} bound_points;

static int bind_points(hair_ctx *ctx, hair_cluster v, hair_cluster f, bound_points *b)
{
    hair_gc g;
    uint32_t k;
    if (hair_cluster_get_gc(ctx, f, &g) != HAIR_OK) return 0;
    for (k = 0; k < g.control_points; k++)
        if (hair_cluster_bind(ctx, v, g.points[k], &b->r[k], &b->theta[k], &b->t[k]) != HAIR_OK) return 0;
    return 1;
}

/* The largest distance of f's control points 1..K-1 from where the binding
 * puts them on v now. */
static double off_binding(hair_ctx *ctx, hair_cluster v, hair_cluster f, const bound_points *b)
{
    hair_gc g;
    double worst = 0;
    uint32_t k;
    if (hair_cluster_get_gc(ctx, f, &g) != HAIR_OK) return 1e30;
    for (k = 1; k < g.control_points; k++) {
        float q[3];
        if (hair_cluster_eval(ctx, v, b->r[k], b->theta[k], b->t[k], q) != HAIR_OK) return 1e30;
        if (dist3(q, g.points[k]) > worst) worst = dist3(q, g.points[k]);
    }
    return worst;
}

/* The largest move of a control point between two states of a GC. */
static double moved(const hair_gc *a, const hair_gc *b)
{
    double worst = 0;
    uint32_t k;
    for (k = 0; k < a->control_points; k++)
        if (dist3(a->points[k], b->points[k]) > worst) worst = dist3(a->points[k], b->points[k]);
    return worst;
}

/* §5.1: "these selected clusters are temporarily bound to the binder
 * cluster instead of their parent clusters until the user nullifies the
 * setting." While bound, an edit of the parent (or any ancestor) leaves
 * the bound cluster and its sub-tree exactly where they are while its
 * siblings follow; an edit of the binder moves them; releasing moves
 * nothing, and the parent's next edit moves them again. */
static void edit_bound_cluster_follows_only_its_binder(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster binder, top, kids[4], grand[3], sibling;
    hair_subdivide_desc sd;
    hair_gc g0, g1, gs0, gs1, gg0, gg1;
    bound_points bk, bg, bs;
    uint64_t h;
    CHECK(ctx);
    binder = test_root_at(ctx, 0.5f, 0.3f, 0.1f, 20.0f);
    top = test_root_at(ctx, 0.3f, 0.6f, 0.15f, 20.0f);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, top, &sd, kids, 4));
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[1], &sd, grand, 3));
    sibling = kids[2];
    /* kids[1], with its three children, bound to binder; its parent is top */
    CHECK_OK(hair_cluster_bind_temporary(ctx, binder, &kids[1], 1));
    CHECK(gc_bits(ctx, kids[1], &g0) && gc_bits(ctx, grand[2], &gg0) && gc_bits(ctx, sibling, &gs0));
    CHECK(bind_points(ctx, top, sibling, &bs));
    CHECK_OK(move_whole(ctx, top, 1.0f, -2.0f, 0.5f));
    CHECK(gc_bits(ctx, kids[1], &g1) && gc_bits(ctx, grand[2], &gg1) && gc_bits(ctx, sibling, &gs1));
    CHECK_MSG(!memcmp(&g0, &g1, sizeof g0), "the bound cluster moved with its parent");
    CHECK_MSG(!memcmp(&gg0, &gg1, sizeof gg0), "the bound cluster's child moved with its grandparent");
    CHECK_MSG(moved(&gs0, &gs1) > 1.0 && off_binding(ctx, top, sibling, &bs) < 1e-4, "the unbound sibling did not follow its parent (%g cm off)",
              off_binding(ctx, top, sibling, &bs));
    /* a twist of the parent too */
    {
        hair_edit_desc ed;
        hair_edit_desc_init(&ed);
        ed.control_point = 5;
        CHECK_OK(hair_edit_begin(ctx, top, &ed));
        CHECK_OK(hair_edit_twist(ctx, 1.3f));
        CHECK_OK(hair_edit_end(ctx));
        CHECK(gc_bits(ctx, kids[1], &g1) && gc_bits(ctx, grand[2], &gg1));
        CHECK_MSG(!memcmp(&g0, &g1, sizeof g0) && !memcmp(&gg0, &gg1, sizeof gg0), "the bound cluster twisted with its parent");
    }
    /* the binder moves it, its children with it */
    CHECK(bind_points(ctx, binder, kids[1], &bk) && bind_points(ctx, binder, grand[2], &bg));
    CHECK_OK(move_whole(ctx, binder, 0.5f, 1.0f, -1.5f));
    CHECK(gc_bits(ctx, kids[1], &g1) && gc_bits(ctx, grand[2], &gg1));
    CHECK_MSG(moved(&g0, &g1) > 1.0 && off_binding(ctx, binder, kids[1], &bk) < 1e-4, "the bound cluster did not follow its binder");
    CHECK_MSG(moved(&gg0, &gg1) > 1.0 && off_binding(ctx, binder, grand[2], &bg) < 1e-4, "the bound cluster's child did not follow the binder");
    /* releasing moves nothing */
    CHECK(gc_bits(ctx, kids[1], &g0) && gc_bits(ctx, grand[2], &gg0));
    h = hair_model_hash(ctx);
    CHECK_OK(hair_cluster_release_temporary(ctx, binder));
    CHECK(hair_model_hash(ctx) != h); /* the binding is part of the model */
    CHECK(gc_bits(ctx, kids[1], &g1) && gc_bits(ctx, grand[2], &gg1));
    CHECK(!memcmp(&g0, &g1, sizeof g0) && !memcmp(&gg0, &gg1, sizeof gg0));
    /* the parent's next edit moves it again */
    CHECK(bind_points(ctx, top, kids[1], &bk) && bind_points(ctx, top, grand[2], &bg));
    CHECK_OK(move_whole(ctx, top, 0.0f, 0.0f, 2.0f));
    CHECK(gc_bits(ctx, kids[1], &g1) && gc_bits(ctx, grand[2], &gg1));
    CHECK_MSG(moved(&g0, &g1) > 1.0 && off_binding(ctx, top, kids[1], &bk) < 1e-4, "the released cluster did not follow its parent");
    CHECK_MSG(moved(&gg0, &gg1) > 1.0 && off_binding(ctx, top, grand[2], &bg) < 1e-4, "the released cluster's child did not follow");
    /* and edits of the former binder leave it */
    CHECK(gc_bits(ctx, kids[1], &g0));
    CHECK_OK(move_whole(ctx, binder, 1.0f, 0.0f, 0.0f));
    CHECK(gc_bits(ctx, kids[1], &g1));
    CHECK(!memcmp(&g0, &g1, sizeof g0));
}

/* 1 when msg names both handles (as 0x... in hexadecimal). */
static int names_both(const char *msg, hair_cluster a, hair_cluster b)
{
    char x[24], y[24];
    snprintf(x, sizeof x, "0x%x", a.id);
    snprintf(y, sizeof y, "0x%x", b.id);
    return strstr(msg, x) && strstr(msg, y);
}

/* The rule for overlapping bindings (hair.h): every cluster follows one
 * leader, its binder or else its parent; binding again moves a cluster to
 * the new binder; what the binder itself follows cannot be bound to it. */
static void edit_temporary_binding_rules(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster x, y, a, b[3], leaf[2], xkid[2], grp[2];
    hair_subdivide_desc sd;
    hair_undo_state us0, us1;
    hair_gc g0, g1, gl0, gl1;
    bound_points bb, bl;
    uint64_t h;
    CHECK(ctx);
    x = test_root_at(ctx, 0.5f, 0.3f, 0.1f, 20.0f);
    y = test_root_at(ctx, 0.5f, 0.8f, 0.1f, 20.0f);
    a = test_root_at(ctx, 0.2f, 0.6f, 0.15f, 20.0f);
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, b, 3));
    sd.count = 2;
    CHECK_OK(hair_cluster_subdivide(ctx, b[0], &sd, leaf, 2));
    CHECK_OK(hair_cluster_subdivide(ctx, x, &sd, xkid, 2));

    /* a bound, then its child b[0] in a second call: each follows x once */
    CHECK_OK(hair_cluster_bind_temporary(ctx, x, &a, 1));
    CHECK_OK(hair_cluster_bind_temporary(ctx, x, &b[0], 1));
    CHECK(gc_bits(ctx, b[0], &g0) && gc_bits(ctx, leaf[1], &gl0));
    CHECK(bind_points(ctx, x, b[0], &bb) && bind_points(ctx, x, leaf[1], &bl));
    CHECK_OK(move_whole(ctx, x, 0.0f, 1.0f, 0.0f));
    CHECK(gc_bits(ctx, b[0], &g1) && gc_bits(ctx, leaf[1], &gl1));
    CHECK(moved(&g0, &g1) > 0.5 && off_binding(ctx, x, b[0], &bb) < 1e-4);
    CHECK(moved(&gl0, &gl1) > 0.5 && off_binding(ctx, x, leaf[1], &bl) < 1e-4);
    /* b[0] follows x, not a: an edit of a leaves it */
    CHECK(gc_bits(ctx, b[0], &g0));
    CHECK_OK(move_whole(ctx, a, 1.0f, 0.0f, 0.0f));
    CHECK(gc_bits(ctx, b[0], &g1));
    CHECK(!memcmp(&g0, &g1, sizeof g0));

    /* binding to a second binder moves it there */
    CHECK_OK(hair_cluster_bind_temporary(ctx, y, &b[0], 1));
    CHECK(hair_cluster_temporary_binder(ctx, b[0]).id == y.id);
    CHECK(hair_cluster_temporary_binder(ctx, a).id == x.id);
    CHECK_OK(move_whole(ctx, x, 0.0f, 0.0f, 1.0f));
    CHECK(gc_bits(ctx, b[0], &g1));
    CHECK(!memcmp(&g0, &g1, sizeof g0));
    CHECK(bind_points(ctx, y, b[0], &bb));
    CHECK_OK(move_whole(ctx, y, 0.0f, 0.0f, 1.0f));
    CHECK(gc_bits(ctx, b[0], &g1));
    CHECK(moved(&g0, &g1) > 0.5 && off_binding(ctx, y, b[0], &bb) < 1e-4);

    /* binding it to the binder it has changes nothing, and is no undo step */
    hair_undo_get_state(ctx, &us0);
    h = hair_model_hash(ctx);
    CHECK_OK(hair_cluster_bind_temporary(ctx, y, &b[0], 1));
    hair_undo_get_state(ctx, &us1);
    CHECK(hair_model_hash(ctx) == h && us1.undo_steps == us0.undo_steps);

    /* cycles are refused with both clusters named, the model unchanged:
     * the binder's own parent, the binder's binder, and a chain of two */
    CHECK(hair_cluster_bind_temporary(ctx, xkid[0], &x, 1) == HAIR_E_ARGUMENT);
    CHECK_MSG(names_both(hair_ctx_message(ctx), xkid[0], x), "%s", hair_ctx_message(ctx));
    CHECK(hair_cluster_bind_temporary(ctx, a, &x, 1) == HAIR_E_ARGUMENT);
    CHECK_MSG(names_both(hair_ctx_message(ctx), a, x), "%s", hair_ctx_message(ctx));
    /* y bound to b[1]: leaf[0] then follows b[0], y, b[1], a and x */
    CHECK_OK(hair_cluster_bind_temporary(ctx, b[1], &y, 1));
    CHECK(hair_cluster_bind_temporary(ctx, leaf[0], &a, 1) == HAIR_E_ARGUMENT);
    CHECK_MSG(names_both(hair_ctx_message(ctx), leaf[0], a), "%s", hair_ctx_message(ctx));
    CHECK(hair_cluster_bind_temporary(ctx, x, &x, 1) == HAIR_E_ARGUMENT);
    /* a failed call in the middle of a list binds none of it */
    h = hair_model_hash(ctx);
    grp[0] = xkid[1];
    grp[1] = a;
    CHECK(hair_cluster_bind_temporary(ctx, b[2], grp, 2) == HAIR_E_ARGUMENT);
    CHECK(hair_model_hash(ctx) == h && hair_cluster_temporary_binder(ctx, xkid[1]).id == 0);
    /* stale handles are named with the field */
    {
        hair_cluster gone = leaf[1];
        CHECK_OK(hair_cluster_delete(ctx, leaf[1]));
        CHECK(hair_cluster_bind_temporary(ctx, x, &gone, 1) == HAIR_E_HANDLE);
        CHECK_MSG(strstr(hair_ctx_message(ctx), "clusters[0]") != NULL, "%s", hair_ctx_message(ctx));
        CHECK(hair_cluster_bind_temporary(ctx, gone, &a, 1) == HAIR_E_HANDLE);
        CHECK_MSG(strstr(hair_ctx_message(ctx), "binder") != NULL, "%s", hair_ctx_message(ctx));
        CHECK(hair_cluster_release_temporary(ctx, gone) == HAIR_E_HANDLE);
    }
}

/* Copy/paste of a 3-level sub-tree: same child counts, the same (r,theta,t)
 * layout relative to the target, contours scaled by the size ratio, scale
 * and twist duplicated. */
static void edit_paste_three_levels(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster a, b, kids[3], src[64], dst[64];
    hair_subdivide_desc sd;
    hair_curl_desc cd;
    hair_gc ga, gb;
    hair_scalp_contour sa, sb;
    uint32_t i, n, m, k;
    float ratio, sratio;
    CHECK(ctx);
    a = test_root_at(ctx, 0.3f, 0.4f, 0.14f, 22.0f);
    b = test_root_at(ctx, 0.7f, 0.5f, 0.10f, 18.0f);
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 3));
    sd.count = 4;
    for (i = 0; i < 3; i++) CHECK_OK(hair_cluster_subdivide(ctx, kids[i], &sd, NULL, 0));
    hair_curl_desc_init(&cd);
    cd.turns = 0.75f;
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    CHECK_OK(hair_cluster_paste(ctx, a, &b, 1));
    n = below(ctx, a, src, 64);
    m = below(ctx, b, dst, 64);
    CHECK(n == 15 && m == 15);
    CHECK_OK(hair_cluster_get_gc(ctx, a, &ga));
    CHECK_OK(hair_cluster_get_gc(ctx, b, &gb));
    for (k = 0; k < ga.control_points; k++) CHECK(gb.twist[k] == ga.twist[k] && gb.scale_n[k] == ga.scale_n[k]);
    {
        hair_curl_desc ca, cb;
        CHECK_OK(hair_cluster_get_curl(ctx, a, &ca));
        CHECK_OK(hair_cluster_get_curl(ctx, b, &cb));
        CHECK(ca.turns == 0.75f && !memcmp(&ca, &cb, sizeof ca));
    }
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, a, &sa));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, b, &sb));
    ratio = gb.radius[0] / ga.radius[0];
    sratio = sb.radius / sa.radius;
    /* depth-first order is the same in both trees */
    for (i = 0; i < n; i++) {
        hair_cluster_info ia, ib;
        hair_gc gs, gd;
        hair_scalp_contour cs, cdst;
        CHECK_OK(hair_cluster_get_info(ctx, src[i], &ia));
        CHECK_OK(hair_cluster_get_info(ctx, dst[i], &ib));
        CHECK(ia.children == ib.children && ia.depth == ib.depth);
        CHECK_OK(hair_cluster_get_gc(ctx, src[i], &gs));
        CHECK_OK(hair_cluster_get_gc(ctx, dst[i], &gd));
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, src[i], &cs));
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, dst[i], &cdst));
        CHECK_NEAR(cdst.radius, cs.radius * sratio, 1e-6);
        for (k = 0; k < gs.control_points; k++) {
            CHECK_NEAR(gd.radius[k], gs.radius[k] * ratio, 1e-4);
            CHECK(gd.twist[k] == gs.twist[k]);
        }
        for (k = 1; k < gs.control_points; k++) {
            /* where each is seen (turned by the curl both carry) */
            const float t = (float)k / (float)(gs.control_points - 1);
            float r0, t0, th0, r1, t1, th1, ps[3], pd[3];
            CHECK_OK(hair_cluster_eval(ctx, src[i], 0, 0, t, ps));
            CHECK_OK(hair_cluster_eval(ctx, dst[i], 0, 0, t, pd));
            CHECK_OK(hair_cluster_bind(ctx, a, ps, &r0, &th0, &t0));
            CHECK_OK(hair_cluster_bind(ctx, b, pd, &r1, &th1, &t1));
            CHECK_NEAR(r1, r0, 2e-3);
            CHECK_NEAR(t1, t0, 2e-3);
            CHECK_NEAR(fmod(th1 - th0 + 3 * M_PI, 2 * M_PI) - M_PI, 0.0, 2e-3);
        }
    }
    /* paste onto several targets at once, then the errors */
    {
        hair_cluster c2 = test_root_at(ctx, 0.5f, 0.8f, 0.08f, 15.0f), c3 = test_root_at(ctx, 0.2f, 0.85f, 0.08f, 15.0f), two[2];
        uint64_t h;
        two[0] = c2;
        two[1] = c3;
        CHECK_OK(hair_cluster_paste(ctx, b, two, 2));
        CHECK(below(ctx, c2, dst, 64) == 15 && below(ctx, c3, dst, 64) == 15);
        h = hair_model_hash(ctx);
        CHECK(hair_cluster_paste(ctx, a, &kids[0], 1) == HAIR_E_ARGUMENT); /* its own descendant */
        CHECK(strstr(hair_ctx_message(ctx), "descendant") != NULL);
        CHECK(hair_cluster_paste(ctx, kids[0], &a, 1) == HAIR_E_ARGUMENT); /* its own ancestor */
        CHECK(hair_cluster_paste(ctx, a, &a, 1) == HAIR_E_ARGUMENT);
        two[0] = c2;
        two[1] = c2;
        CHECK(hair_cluster_paste(ctx, a, two, 2) == HAIR_E_ARGUMENT);
        CHECK(hair_model_hash(ctx) == h);
    }
    CHECK_OK(hair_update(ctx));
}

/* §8: points far from a highly curved skeleton drift when they are bound
 * again at every edit. A U-shaped root (curvature radius 4 cm) with a 4 cm
 * contour, children near the centre of curvature; an edit and its inverse,
 * five times. Reusing the binding while nothing else changed brings every
 * child back; forcing a new binding each time (by touching another cluster
 * between the edits) shows the drift the paper describes. *worst is the
 * largest distance of a child's control point from where it was; the
 * result is NULL, or the call that failed. */
static const char *drift_after_pairs(int rebind, double *worst)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_cluster a, other, kids[12];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_gc g, before[12], og;
    uint32_t k;
    int i, rep;
    *worst = 0;
    if (!ctx) return "test_ctx_new";
    a = test_root_at(ctx, 0.5f, 0.5f, 0.2f, 20.0f);
    other = test_root_at(ctx, 0.2f, 0.2f, 0.05f, 10.0f);
    if (!a.id || !other.id) return "hair_cluster_create_root";
    if (hair_cluster_get_gc(ctx, a, &g) != HAIR_OK) return "hair_cluster_get_gc";
    for (k = 1; k < g.control_points; k++) {
        double ang = M_PI * 1.4 * k / (g.control_points - 1);
        g.points[k][0] = g.points[0][0] + (float)(4 * sin(ang));
        g.points[k][1] = g.points[0][1] + (float)(4 - 4 * cos(ang));
        g.points[k][2] = g.points[0][2] + 0.5f * (float)k;
    }
    for (k = 0; k < g.control_points; k++) {
        g.radius[k] = 4.0f;
        memset(g.offsets[k], 0, sizeof g.offsets[k]);
    }
    if (hair_cluster_set_gc(ctx, a, &g) != HAIR_OK) return "hair_cluster_set_gc";
    hair_subdivide_desc_init(&sd);
    sd.count = 12;
    if (hair_cluster_subdivide(ctx, a, &sd, kids, 12) != HAIR_OK) return "hair_cluster_subdivide";
    for (i = 0; i < 12; i++)
        if (hair_cluster_get_gc(ctx, kids[i], &before[i]) != HAIR_OK) return "hair_cluster_get_gc (child)";
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 2;
    for (rep = 0; rep < 10; rep++) {
        if (rebind) { /* any change elsewhere forces a new binding */
            if (hair_cluster_get_gc(ctx, other, &og) != HAIR_OK) return "hair_cluster_get_gc (other)";
            og.twist[2] += 0.01f;
            if (hair_cluster_set_gc(ctx, other, &og) != HAIR_OK) return "hair_cluster_set_gc (other)";
        }
        if (hair_edit_begin(ctx, a, &ed) != HAIR_OK) return "hair_edit_begin";
        if (hair_edit_move(ctx, rep % 2 ? -3.0f : 3.0f, 0, rep % 2 ? -2.0f : 2.0f) != HAIR_OK) return "hair_edit_move";
        if (hair_edit_end(ctx) != HAIR_OK) return "hair_edit_end";
    }
    for (i = 0; i < 12; i++) {
        hair_gc now;
        if (hair_cluster_get_gc(ctx, kids[i], &now) != HAIR_OK) return "hair_cluster_get_gc (child, after)";
        for (k = 0; k < now.control_points; k++)
            if (dist3(now.points[k], before[i].points[k]) > *worst) *worst = dist3(now.points[k], before[i].points[k]);
    }
    return NULL;
}

/* With the binding kept, the pairs undo each other to float rounding: the
 * points lie within 32 cm of the origin, where one ulp is 1.9e-6 cm, and
 * 1e-4 cm is about 50 ulps over the ten edits (3.6e-6 cm measured). Bound
 * anew at every edit, the children drift by centimetres (1.57 cm measured,
 * the same every run): at least 0.5 cm shows the ambiguity of §8 is really
 * exercised, so the first bound is not met by edits that move nothing. */
static void edit_drift(void)
{
    double kept, rebound;
    const char *failed;
    failed = drift_after_pairs(0, &kept);
    CHECK_MSG(!failed, "binding kept: %s failed", failed);
    failed = drift_after_pairs(1, &rebound);
    CHECK_MSG(!failed, "bound anew: %s failed", failed);
    printf("  edit: drift after 5 edit/inverse pairs near a curved skeleton: %.3g cm with the binding kept, %.3g cm bound anew each edit\n",
           kept, rebound);
    CHECK_MSG(kept <= 1e-4, "children drifted %.4g cm although the binding was kept", kept);
    CHECK_MSG(rebound >= 0.5, "bound anew at every edit the children drifted only %.4g cm: the drift of §8 is not shown", rebound);
}

/* Bad input while editing: an error with a message and nothing changed. */
static void edit_bad_input(void)
{
    hair_ctx *ctx = test_ctx_example(3);
    hair_cluster c, other;
    hair_edit_desc ed;
    uint64_t h;
    CHECK(ctx);
    c = first_root_with_children(ctx);
    other = hair_cluster_next_sibling(ctx, c);
    h = hair_model_hash(ctx);
    hair_edit_desc_init(&ed);
    ed.control_point = 99;
    CHECK(hair_edit_begin(ctx, c, &ed) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "control_point") != NULL);
    ed.control_point = 3;
    ed.falloff = NAN;
    CHECK(hair_edit_begin(ctx, c, &ed) == HAIR_E_ARGUMENT);
    ed.falloff = 2;
    CHECK(hair_edit_apply(ctx, NULL) == HAIR_E_STATE); /* no edit open */
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK(hair_edit_begin(ctx, other, &ed) == HAIR_E_STATE);
    CHECK(strstr(hair_ctx_message(ctx), "edit is open") != NULL);
    CHECK(hair_cluster_subdivide(ctx, other, &(hair_subdivide_desc){sizeof(hair_subdivide_desc), 2, 1.4f, 1, 10}, NULL, 0) == HAIR_E_STATE);
    CHECK(hair_undo(ctx) == HAIR_E_STATE);
    CHECK(hair_edit_move(ctx, NAN, 0, 0) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "translate") != NULL);
    CHECK(hair_edit_twist(ctx, INFINITY) == HAIR_E_ARGUMENT);
    CHECK(hair_edit_scale(ctx, 0, 1, 1) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "scale_n") != NULL);
    CHECK(hair_model_hash(ctx) == h); /* nothing applied yet */
    CHECK_OK(hair_edit_move(ctx, 1, 2, 3));
    CHECK(hair_model_hash(ctx) != h);
    CHECK_OK(hair_edit_cancel(ctx));
    CHECK(hair_model_hash(ctx) == h); /* cancel puts everything back */
    CHECK(!hair_edit_is_open(ctx));
    {
        hair_cluster stale = hair_cluster_first_child(ctx, c);
        CHECK_OK(hair_cluster_delete(ctx, stale));
        h = hair_model_hash(ctx);
        CHECK(hair_edit_begin(ctx, stale, &ed) == HAIR_E_HANDLE);
        CHECK(hair_cluster_curl(ctx, stale, &(hair_curl_desc){sizeof(hair_curl_desc), 1, 0, 0, 0}) == HAIR_E_HANDLE);
        CHECK(hair_cluster_curl(ctx, c, &(hair_curl_desc){sizeof(hair_curl_desc), NAN, 0, 0, 0}) == HAIR_E_ARGUMENT);
        CHECK(hair_cluster_curl(ctx, c, &(hair_curl_desc){sizeof(hair_curl_desc), 1, 0, 1.0f, 0}) == HAIR_E_ARGUMENT);
        CHECK(hair_cluster_paste(ctx, stale, &other, 1) == HAIR_E_HANDLE);
        CHECK(hair_model_hash(ctx) == h);
    }
}

/* Clusters whose stored frames differ from those of their skeleton now. */
static uint32_t frames_out_of_date(const hair_ctx *ctx)
{
    uint32_t s, bad = 0;
    for (s = 0; s < ctx->desc.max_clusters; s++) {
        float fresh[HAIR__FRAMES_MAX_FLOATS];
        if (!(ctx->nodes[s].flags & HAIR__NODE_ALIVE)) continue;
        hair__gc_compute_frames(ctx, s, fresh);
        bad += memcmp(hair__frames_of(ctx, s), fresh, sizeof(float) * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS) != 0;
    }
    return bad;
}

/* A drag step leaves the frames of its followers to the update, whose
 * ranges remake them in parallel, a leaf's while tabulating it
 * (HAIR__NODE_FRAMES_STALE). Nothing may tell: frames read between the
 * step and the update, the stored frames after it (ranges cut anywhere,
 * clusters with no strands included) and the strands all equal, bit for
 * bit, what frames made at once would give, and an update with a range
 * left out still leaves every frame right. */
static void edit_leaf_frames_wait_for_update_case(uint32_t strands)
{
    hair_ctx *ctx = test_ctx_example_sized(11, strands, 40);
    const uint32_t ranges[] = {0, 1, 2, 333, 334, 4097, 7000};
    hair_cluster binder, roots[64], k, leaves[2048];
    hair_edit_desc ed;
    hair_strands_view v;
    float *before, *frames_then, f0[12], f1[12];
    uint32_t n = 0, nl, i, s, count, stale = 0, owners = 0;
    size_t bytes, fb;
    CHECK(ctx);
    if (!ctx) return;
    fb = sizeof(float) * HAIR__FRAMES_MAX_FLOATS;
    binder = hair_cluster_first_root(ctx);
    for (k = hair_cluster_next_sibling(ctx, binder); k.id && n < 64; k = hair_cluster_next_sibling(ctx, k)) roots[n++] = k;
    CHECK_OK(hair_cluster_bind_temporary(ctx, binder, roots, n));
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.falloff = 3;
    CHECK_OK(hair_edit_begin(ctx, binder, &ed));
    CHECK_OK(hair_edit_move(ctx, 1.0f, -0.5f, 0.3f));
    /* every leaf of the model follows the binder */
    nl = 0;
    for (i = 0; i < n + 1; i++) {
        hair_cluster below_r[2048];
        uint32_t m = below(ctx, i ? roots[i - 1] : binder, below_r, 2048), j;
        for (j = 0; j < m; j++)
            if (!hair_cluster_first_child(ctx, below_r[j]).id && nl < 2048) leaves[nl++] = below_r[j];
    }
    CHECK(nl > 100);
    frames_then = malloc(fb * nl);
    for (i = 0; i < nl; i++) {
        float scratch[HAIR__FRAMES_MAX_FLOATS];
        s = hair__slot_of(ctx, leaves[i]);
        stale += (ctx->nodes[s].flags & HAIR__NODE_FRAMES_STALE) != 0;
        owners += ctx->nodes[s].strand_count != 0;
        memcpy(frames_then + (size_t)i * HAIR__FRAMES_MAX_FLOATS, hair__frames_get(ctx, s, scratch), fb);
    }
    CHECK(stale == nl);
    CHECK_OK(hair_cluster_eval_frame(ctx, leaves[7], 0.37f, f0));
    /* the update in uneven ranges, as threads would run it */
    CHECK_OK(hair_update_prepare(ctx, &count));
    CHECK(hair_update_pending(ctx) > count); /* every strand, and frames */
    for (i = 0; i < 7; i++) {
        uint32_t a = ranges[i] < count ? ranges[i] : count, b = i + 1 < 7 && ranges[i + 1] < count ? ranges[i + 1] : count;
        CHECK_OK(hair_update_range(ctx, a, b - a));
    }
    CHECK_OK(hair_update_finish(ctx));
    CHECK_OK(hair_cluster_eval_frame(ctx, leaves[7], 0.37f, f1));
    CHECK(memcmp(f0, f1, sizeof f0) == 0);
    stale = 0;
    for (i = 0; i < nl; i++) {
        const float *stored;
        s = hair__slot_of(ctx, leaves[i]);
        stale += (ctx->nodes[s].flags & HAIR__NODE_FRAMES_STALE) != 0;
        stored = hair__frames_of(ctx, s);
        CHECK_MSG(memcmp(stored, frames_then + (size_t)i * HAIR__FRAMES_MAX_FLOATS, sizeof(float) * hair__frame_count(ctx->K) * HAIR__FRAME_FLOATS) == 0,
                  "leaf %u: frames after the update differ from the frames of its skeleton", i);
    }
    CHECK(stale == 0);
    CHECK(frames_out_of_date(ctx) == 0); /* inner followers' too */
    if (strands < 1000) CHECK(owners < nl); /* some leaves own no strand */
    /* the strands of the deferred frames equal those of frames made at once */
    hair_strands_get_view(ctx, &v);
    bytes = sizeof(float) * 3 * (size_t)v.strand_count * v.vertices_per_strand;
    before = malloc(bytes);
    memcpy(before, v.positions, bytes);
    for (i = 0; i < nl; i++) hair__gc_frames(ctx, hair__slot_of(ctx, leaves[i]));
    hair_strands_invalidate(ctx);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK(memcmp(before, v.positions, bytes) == 0);
    /* an update whose ranges were not all run still leaves right frames */
    CHECK_OK(hair_edit_move(ctx, -0.5f, 0.25f, 0.0f));
    CHECK_OK(hair_update_prepare(ctx, &count));
    CHECK_OK(hair_update_range(ctx, 0, count / 3));
    CHECK_OK(hair_update_finish(ctx));
    CHECK(frames_out_of_date(ctx) == 0);
    CHECK_OK(hair_edit_end(ctx));
    free(before);
    free(frames_then);
    test_ctx_free(ctx);
}

static void edit_leaf_frames_wait_for_update(void)
{
    edit_leaf_frames_wait_for_update_case(10000);
    edit_leaf_frames_wait_for_update_case(300);
}

const test_case edit_tests[] = {
    {"edit_bind_round_trip", edit_bind_round_trip},
    {"edit_translate_moves_descendants", edit_translate_moves_descendants},
    {"edit_twist_rotates_children", edit_twist_rotates_children},
    {"edit_scale", edit_scale},
    {"edit_falloff", edit_falloff},
    {"edit_curl_spirals_children", edit_curl_spirals_children},
    {"edit_curl_leaf_helix", edit_curl_leaf_helix},
    {"edit_temporary_binding", edit_temporary_binding},
    {"edit_bound_cluster_follows_only_its_binder", edit_bound_cluster_follows_only_its_binder},
    {"edit_temporary_binding_rules", edit_temporary_binding_rules},
    {"edit_paste_three_levels", edit_paste_three_levels},
    {"edit_drift", edit_drift},
    {"edit_bad_input", edit_bad_input},
    {"edit_leaf_frames_wait_for_update", edit_leaf_frames_wait_for_update},
    {NULL, NULL},
};
