/* The gallery (gallery.c): styles of the paper's figures made with the
 * editing tools on the example model. Each builds, updates to finite
 * strands, is the same for the same seed, and has the shape it claims. */
#include "test.h"

static const float tie[3] = {0.0f, 2.5f, -10.8f}; /* gallery.c's tie point */

static hair_ctx *style_ctx(int32_t style, uint64_t seed)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_example_desc ex;
    if (!ctx) return NULL;
    hair_example_desc_init(&ex);
    ex.style = style;
    ex.seed = seed;
    if (hair_example_build(ctx, &ex) != HAIR_OK || hair_update(ctx) != HAIR_OK) {
        printf("  gallery: %s: %s\n", hair_style_name(style), hair_ctx_message(ctx));
        test_ctx_free(ctx);
        return NULL;
    }
    return ctx;
}

static double skeleton_length(const hair_gc *g)
{
    double len = 0;
    uint32_t k;
    for (k = 1; k < g->control_points; k++) {
        double d[3] = {g->points[k][0] - g->points[k - 1][0], g->points[k][1] - g->points[k - 1][1], g->points[k][2] - g->points[k - 1][2]};
        len += sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    return len;
}

static void gallery_every_style_builds(void)
{
    uint64_t hashes[HAIR_STYLE_COUNT];
    int32_t st, o;
    for (st = 0; st < HAIR_STYLE_COUNT; st++) {
        hair_ctx *ctx = style_ctx(st, 5), *again = style_ctx(st, 5);
        hair_strands_view v;
        size_t i, n, bad = 0;
        CHECK_MSG(ctx && again, "style %d did not build", st);
        if (!ctx || !again) continue;
        CHECK(hair_style_from_name(hair_style_name(st)) == st);
        hair_strands_get_view(ctx, &v);
        n = (size_t)v.strand_count * v.vertices_per_strand * 3;
        CHECK(v.strand_count > 9900);
        for (i = 0; i < n; i++) bad += !isfinite(v.positions[i]);
        CHECK_MSG(bad == 0, "%s: %zu coordinates not finite", hair_style_name(st), bad);
        hashes[st] = hair_model_hash(ctx);
        CHECK_MSG(hashes[st] == hair_model_hash(again), "%s: the same seed gave another model", hair_style_name(st));
        for (o = 0; o < st; o++) CHECK_MSG(hashes[o] != hashes[st], "%s is %s", hair_style_name(st), hair_style_name(o));
        test_ctx_free(ctx);
        test_ctx_free(again);
    }
    CHECK(hair_style_name(HAIR_STYLE_COUNT) == NULL && hair_style_name(-1) == NULL);
    CHECK(hair_style_from_name("perm") == -1 && hair_style_from_name(NULL) == -1 && hair_style_from_name("curl") == -1);
    {
        /* an unknown style is refused by name, the model as it was */
        hair_ctx *ctx = test_ctx_example(1);
        hair_example_desc ex;
        uint64_t h;
        CHECK(ctx);
        h = hair_model_hash(ctx);
        hair_example_desc_init(&ex);
        ex.style = HAIR_STYLE_COUNT;
        CHECK(hair_example_build(ctx, &ex) == HAIR_E_ARGUMENT);
        CHECK(strstr(hair_ctx_message(ctx), "style") != NULL);
        CHECK(hair_model_hash(ctx) == h);
    }
}

/* Curly: every root and every middle cluster carries turns of twist. */
static void gallery_curly(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_CURLY, 1);
    hair_cluster r, c;
    uint32_t roots = 0, middles = 0;
    CHECK(ctx);
    if (!ctx) return;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_curl_desc cd;
        CHECK_OK(hair_cluster_get_curl(ctx, r, &cd));
        roots += cd.turns >= 1.5f && cd.turns <= 2.5f;
        for (c = hair_cluster_first_child(ctx, r); c.id; c = hair_cluster_next_sibling(ctx, c)) {
            CHECK_OK(hair_cluster_get_curl(ctx, c, &cd));
            middles += cd.turns >= 3.0f && cd.turns <= 5.0f;
        }
    }
    CHECK_MSG(roots == 30 && middles == 180, "%u roots and %u middle clusters curled", roots, middles);
    test_ctx_free(ctx);
}

/* Ponytail: every root reaches the tie, all bound to one binder, and
 * dragging the binder swings every tail. */
static void gallery_ponytail(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_PONYTAIL, 1);
    hair_cluster r, binder = {0};
    hair_edit_desc ed;
    hair_gc g;
    uint32_t at_tie = 0, bound = 0, n = 0, moved = 0, m;
    float before[64][3];
    CHECK(ctx);
    if (!ctx) return;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        double d;
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        m = g.control_points / 2;
        d = sqrt((g.points[m][0] - tie[0]) * (g.points[m][0] - tie[0]) + (g.points[m][1] - tie[1]) * (g.points[m][1] - tie[1]) +
                 (g.points[m][2] - tie[2]) * (g.points[m][2] - tie[2]));
        at_tie += d < 1.6;
        if (hair_cluster_temporary_binder(ctx, r).id) {
            if (!binder.id) binder = hair_cluster_temporary_binder(ctx, r);
            bound += hair_cluster_temporary_binder(ctx, r).id == binder.id;
        }
        memcpy(before[n++ & 63], g.points[g.control_points - 1], sizeof before[0]);
    }
    CHECK_MSG(at_tie == 30, "%u of 30 roots at the tie", at_tie);
    CHECK_MSG(bound == 29 && !hair_cluster_temporary_binder(ctx, binder).id, "%u roots bound to one binder", bound);
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, binder, &ed));
    CHECK_OK(hair_edit_move(ctx, 3.0f, 0.0f, 0.0f));
    CHECK_OK(hair_edit_end(ctx));
    n = 0;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        /* the binder's own root stays on the scalp, so the tails follow
         * a bent binder: most of the 3 cm, not exactly */
        moved += g.points[g.control_points - 1][0] - before[n & 63][0] > 1.5f;
        n++;
    }
    CHECK_MSG(moved == 30, "%u of 30 tails swung with the binder", moved);
    CHECK_OK(hair_update(ctx));
    test_ctx_free(ctx);
}

/* Spikes: short roots; every strand's tip stands farther off the head than
 * its root; every leaf pinched at its tip. */
static void gallery_spikes(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_SPIKES, 1);
    hair_strands_view v;
    hair_cluster r;
    hair_model_stats st;
    uint32_t i, out = 0, short_roots = 0;
    CHECK(ctx);
    if (!ctx) return;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_gc g;
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        short_roots += skeleton_length(&g) <= 6.6;
    }
    CHECK(short_roots == 30);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = v.positions + 3 * (size_t)i * v.vertices_per_strand, *t = s + 3 * (v.vertices_per_strand - 1);
        out += t[0] * t[0] + t[1] * t[1] + t[2] * t[2] > s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 4.0f;
    }
    CHECK_MSG(out == v.strand_count, "%u of %u strands stand out", out, v.strand_count);
    hair_model_get_stats(ctx, &st);
    {
        hair_strand_info si;
        hair_gc g;
        CHECK_OK(hair_strand_get_info(ctx, 0, &si));
        CHECK_OK(hair_cluster_get_gc(ctx, si.owner, &g));
        CHECK(g.scale_n[g.control_points - 1] < 0.2f && g.scale_b[g.control_points - 1] < 0.2f);
    }
    test_ctx_free(ctx);
}

/* Bangs: the front rows short and combed forward, the rest long. */
static void gallery_bangs(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_BANGS, 1);
    hair_cluster r;
    uint32_t front = 0, front_ok = 0, back_long = 0, back = 0;
    CHECK(ctx);
    if (!ctx) return;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_gc g;
        hair_scalp_contour sc;
        const float *tip;
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, r, &sc));
        tip = g.points[g.control_points - 1];
        if (sc.center[1] < 0.3f) {
            front++;
            /* short (6.5-8.5 cm, a little more where kept off the head)
             * and combed forward (+z is the face) */
            front_ok += skeleton_length(&g) <= 11.0 && tip[2] > g.points[0][2] + 3.0f;
        } else {
            back++;
            back_long += skeleton_length(&g) > 12.0;
        }
    }
    CHECK_MSG(front >= 5 && front_ok == front, "%u of %u front roots are bangs", front_ok, front);
    CHECK_MSG(back_long == back, "%u of %u other roots stay long", back_long, back);
    test_ctx_free(ctx);
}

/* Twists: every root has the three twisted strands of the source. */
static void gallery_twists(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_TWISTS, 1);
    hair_cluster r, c;
    uint32_t ok = 0;
    CHECK(ctx);
    if (!ctx) return;
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_curl_desc cd;
        uint32_t n = 0, leaves = 0;
        CHECK_OK(hair_cluster_get_curl(ctx, r, &cd));
        for (c = hair_cluster_first_child(ctx, r); c.id; c = hair_cluster_next_sibling(ctx, c)) {
            n++;
            leaves += !hair_cluster_first_child(ctx, c).id;
        }
        ok += n == 3 && leaves == 3 && cd.turns == 2.5f;
    }
    CHECK_MSG(ok == 30, "%u of 30 roots are three-strand twists", ok);
    test_ctx_free(ctx);
}

const test_case gallery_tests[] = {
    {"gallery_every_style_builds", gallery_every_style_builds},
    {"gallery_curly", gallery_curly},
    {"gallery_ponytail", gallery_ponytail},
    {"gallery_spikes", gallery_spikes},
    {"gallery_bangs", gallery_bangs},
    {"gallery_twists", gallery_twists},
    {NULL, NULL},
};
