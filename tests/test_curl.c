/* Curls (§4.1 eq. 4's twist W, §5.1): a cluster curled n turns winds its
 * own strands, its children's skeletons and their strands n turns about its
 * axis, measured as the angle in the cluster's frame along t, for any n the
 * strand buffer can hold; what it cannot hold is refused by name. */
#include "test.h"

/* The angle of p about the frame f (point, T, N, B) in its (N, B) plane. */
static double angle_in_frame(const float f[12], const float p[3])
{
    double d[3], n = 0, b = 0;
    int j;
    for (j = 0; j < 3; j++) d[j] = (double)p[j] - f[j];
    for (j = 0; j < 3; j++) {
        n += d[j] * f[6 + j];
        b += d[j] * f[9 + j];
    }
    return atan2(b, n);
}

/* Adds the step from the previous angle, wrapped into (-pi, pi]. */
static void wind(double *total, double *prev, double a, int first)
{
    if (!first) {
        double d = a - *prev;
        while (d > M_PI) d -= 2 * M_PI;
        while (d <= -M_PI) d += 2 * M_PI;
        *total += d;
    }
    *prev = a;
}

/* Where the windings are measured from: the first control point (t = 1/7
 * for K = 8). Before it a skeleton leaves its root on the scalp, at a
 * grazing angle for hanging hair, and a strand is blended into its root
 * (eq. 5): their angle about the parent's axis there is the scalp's, not
 * the curl's. */
#define FROM (1.0 / 7.0)

/* Turns the skeleton of `c` winds about the axis of `axis`, from t = FROM
 * to 1 in `steps` steps (each point's angle in axis's frame at the same t). */
static double skeleton_turns(hair_ctx *ctx, hair_cluster axis, hair_cluster c, int steps)
{
    double total = 0, prev = 0;
    int i;
    for (i = 0; i <= steps; i++) {
        float t = (float)(FROM + (1 - FROM) * i / steps), fa[12], fc[12];
        if (hair_cluster_eval_frame(ctx, axis, t, fa) || hair_cluster_eval_frame(ctx, c, t, fc)) return NAN;
        wind(&total, &prev, angle_in_frame(fa, fc), i == 0);
    }
    return total / (2 * M_PI);
}

/* Turns strand `i` winds about the axis of `axis` from its first vertex at
 * or past t = FROM to its tip (vertex v is at t = eta v/S); *from receives
 * that vertex's t and *to the tip's. */
static double strand_turns(hair_ctx *ctx, hair_cluster axis, uint32_t i, double *from, double *to)
{
    hair_strands_view view;
    hair_strand_info info;
    double total = 0, prev = 0;
    uint32_t v, S, v0;
    hair_strands_get_view(ctx, &view);
    S = view.vertices_per_strand - 1;
    if (hair_strand_get_info(ctx, i, &info)) return NAN;
    v0 = (uint32_t)ceil(FROM * S / info.eta - 1e-9);
    for (v = v0; v <= S; v++) {
        float f[12];
        const float *p = view.positions + 3 * ((size_t)i * view.vertices_per_strand + v);
        if (hair_cluster_eval_frame(ctx, axis, info.eta * (float)v / (float)S, f)) return NAN;
        wind(&total, &prev, angle_in_frame(f, p), v == v0);
    }
    if (from) *from = info.eta * (double)v0 / S;
    if (to) *to = info.eta;
    return total / (2 * M_PI);
}

/* The share of a curl's turns wound by t: max(0, (t - ramp) / (1 - ramp)). */
static double curl_share(double t, double ramp)
{
    double s = (t - ramp) / (1 - ramp);
    return s > 0 ? s : 0;
}

/* How far out in c's scalp contour (u,v) lies: 0 at the centre, 1 on it. */
static double contour_r(hair_ctx *ctx, hair_cluster c, const float uv[2])
{
    hair_scalp_contour sc;
    double d, th;
    if (hair_cluster_get_scalp_contour(ctx, c, &sc)) return 0;
    test_contour_polar(&sc, uv[0], uv[1], &d, &th);
    return d / test_contour_R(&sc, th);
}

/* Whether the centre of child's scalp contour lies off parent's axis
 * (r >= 0.05): about a point on the axis, no winding can be measured. */
static int off_axis(hair_ctx *ctx, hair_cluster parent, hair_cluster child)
{
    hair_scalp_contour sc;
    if (hair_cluster_get_scalp_contour(ctx, child, &sc)) return 0;
    return contour_r(ctx, parent, sc.center) >= 0.05;
}

/* Whether (u,v) lies in the outer part (r >= r_min) of c's scalp contour. */
static int near_edge(hair_ctx *ctx, hair_cluster c, const float uv[2], double r_min)
{
    hair_scalp_contour sc;
    double d, th;
    if (hair_cluster_get_scalp_contour(ctx, c, &sc)) return 0;
    test_contour_polar(&sc, uv[0], uv[1], &d, &th);
    return d >= r_min * test_contour_R(&sc, th) && d <= test_contour_R(&sc, th);
}

static hair_ctx *curl_ctx(uint32_t segments)
{
    hair_ctx_desc d;
    hair_strand_desc sd;
    hair_ctx *ctx;
    hair_ctx_desc_init(&d);
    d.max_clusters = 64;
    d.max_strands = 4000;
    d.max_segments = 256;
    ctx = test_ctx_new(&d);
    if (!ctx) return NULL;
    hair_strand_desc_init(&sd);
    sd.count = 4000;
    sd.segments = segments;
    sd.tip_variation = 0;
    if (hair_strands_configure(ctx, &sd)) {
        test_ctx_free(ctx);
        return NULL;
    }
    return ctx;
}

static hair_cluster straight_root(hair_ctx *ctx, float radius)
{
    hair_root_desc rd;
    hair_cluster c = {0};
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.5f;
    rd.contour.center[1] = 0.45f;
    rd.contour.radius = radius;
    rd.length = 24.0f;
    rd.flags = HAIR_ROOT_STRAIGHT; /* appendix A's line, not hung along the head */
    hair_cluster_create_root(ctx, &rd, &c);
    return c;
}

static const float turn_counts[] = {1, 3, 6, 10, 20};
#define TURN_COUNTS (sizeof turn_counts / sizeof turn_counts[0])

/* A leaf curled n turns: every strand in the outer half of its contour
 * winds n turns about its skeleton, within 5%. */
static void curl_leaf_strands_wind_as_asked(void)
{
    uint32_t c;
    for (c = 0; c < TURN_COUNTS; c++) {
        const float turns = turn_counts[c];
        hair_ctx *ctx = curl_ctx(128);
        hair_cluster leaf;
        hair_curl_desc cd;
        hair_strands_view view;
        double worst = turns, sum = 0;
        uint32_t i, n = 0;
        CHECK(ctx);
        leaf = straight_root(ctx, 0.12f);
        CHECK(leaf.id);
        hair_curl_desc_init(&cd);
        cd.turns = turns;
        CHECK_OK(hair_cluster_curl(ctx, leaf, &cd));
        CHECK_OK(hair_update(ctx));
        hair_strands_get_view(ctx, &view);
        for (i = 0; i < view.strand_count; i++) {
            hair_strand_info info;
            double w;
            CHECK_OK(hair_strand_get_info(ctx, i, &info));
            if (info.r < 0.5f) continue;
            {
                double from, to;
                w = strand_turns(ctx, leaf, i, &from, &to) / (curl_share(to, 0) - curl_share(from, 0));
            }
            sum += w;
            n++;
            if (fabs(w - turns) > fabs(worst - turns)) worst = w;
        }
        printf("    curl %g turns: %u strands of the leaf wind %.3f turns on average, worst %.3f\n", (double)turns, n, sum / n, worst);
        CHECK_MSG(n > 20, "only %u strands near the edge", n);
        CHECK_MSG(fabs(worst - turns) <= 0.05 * turns, "%g turns asked, a strand winds %.3f", (double)turns, worst);
        test_ctx_free(ctx);
    }
}

/* A cluster with children curled n turns: every child's skeleton and every
 * strand in the outer part of the parent's contour wind n turns about the
 * parent's axis, within 5%. */
static void curl_children_wind_as_asked(void)
{
    uint32_t c;
    for (c = 0; c < TURN_COUNTS; c++) {
        const float turns = turn_counts[c];
        hair_ctx *ctx = curl_ctx(128);
        hair_cluster root, kids[6];
        hair_subdivide_desc sd;
        hair_curl_desc cd;
        hair_strands_view view;
        double worst_skel = turns, worst_strand = turns;
        uint32_t i, n = 0;
        CHECK(ctx);
        root = straight_root(ctx, 0.2f);
        CHECK(root.id);
        hair_subdivide_desc_init(&sd);
        sd.count = 6;
        CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, kids, 6));
        hair_curl_desc_init(&cd);
        cd.turns = turns;
        CHECK_OK(hair_cluster_curl(ctx, root, &cd));
        CHECK_OK(hair_update(ctx));
        for (i = 0; i < 6; i++) {
            double w = skeleton_turns(ctx, root, kids[i], 8 * 256) / (1 - FROM);
            if (fabs(w - turns) > fabs(worst_skel - turns)) worst_skel = w;
        }
        hair_strands_get_view(ctx, &view);
        for (i = 0; i < view.strand_count; i++) {
            hair_strand_info info;
            double w;
            CHECK_OK(hair_strand_get_info(ctx, i, &info));
            if (!near_edge(ctx, root, info.root_uv, 0.6)) continue;
            {
                double from, to;
                w = strand_turns(ctx, root, i, &from, &to) / (curl_share(to, 0) - curl_share(from, 0));
            }
            n++;
            if (fabs(w - turns) > fabs(worst_strand - turns)) worst_strand = w;
        }
        printf("    curl %g turns: children's skeletons wind %.3f at worst, %u strands near the edge %.3f at worst\n", (double)turns,
               worst_skel, n, worst_strand);
        CHECK_MSG(fabs(worst_skel - turns) <= 0.05 * turns, "%g turns asked, a child's skeleton winds %.3f", (double)turns, worst_skel);
        CHECK_MSG(n > 20, "only %u strands near the edge", n);
        CHECK_MSG(fabs(worst_strand - turns) <= 0.05 * turns, "%g turns asked, a strand winds %.3f", (double)turns, worst_strand);
        test_ctx_free(ctx);
    }
}

/* The gallery's curly style: every middle cluster winds about its root as
 * many turns as the root's curl asks, every leaf about its middle cluster
 * as many as the middle's, and so do the strands in the outer part of each
 * middle cluster's contour (as far as their tip length reaches). */
static void curl_curly_style_winds_as_asked(void)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_example_desc ex;
    hair_strands_view view;
    hair_cluster r, m, l;
    double worst_mid = 0, worst_leaf = 0, worst_strand = 0;
    uint32_t mids = 0, leaves = 0, strands = 0, i;
    CHECK(ctx);
    hair_example_desc_init(&ex);
    ex.style = HAIR_STYLE_CURLY;
    CHECK_OK(hair_example_build(ctx, &ex));
    CHECK_OK(hair_update(ctx));
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_curl_desc cr;
        CHECK_OK(hair_cluster_get_curl(ctx, r, &cr));
        CHECK(cr.turns >= 1.5f && cr.turns <= 2.5f);
        for (m = hair_cluster_first_child(ctx, r); m.id; m = hair_cluster_next_sibling(ctx, m)) {
            hair_curl_desc cm;
            double e;
            if (off_axis(ctx, r, m)) {
                e = fabs(skeleton_turns(ctx, r, m, 1024) - cr.turns) / cr.turns;
                if (e > worst_mid) worst_mid = e;
                mids++;
            }
            CHECK_OK(hair_cluster_get_curl(ctx, m, &cm));
            CHECK(cm.turns >= 3.0f && cm.turns <= 5.0f);
            for (l = hair_cluster_first_child(ctx, m); l.id; l = hair_cluster_next_sibling(ctx, l)) {
                if (!off_axis(ctx, m, l)) continue;
                e = fabs(skeleton_turns(ctx, m, l, 1024) - cm.turns) / cm.turns;
                if (e > worst_leaf) worst_leaf = e;
                leaves++;
            }
        }
    }
    hair_strands_get_view(ctx, &view);
    for (i = 0; i < view.strand_count; i += 7) {
        hair_strand_info info;
        hair_curl_desc cm;
        double from, to, got, want, e;
        CHECK_OK(hair_strand_get_info(ctx, i, &info));
        m = hair_cluster_parent(ctx, info.owner);
        if (!near_edge(ctx, m, info.root_uv, 0.6)) continue;
        CHECK_OK(hair_cluster_get_curl(ctx, m, &cm));
        got = strand_turns(ctx, m, i, &from, &to);
        want = cm.turns * (curl_share(to, cm.ramp) - curl_share(from, cm.ramp));
        e = fabs(got - want) / cm.turns;
        if (e > worst_strand) worst_strand = e;
        strands++;
    }
    printf("    curly: %u middle clusters off their root's axis wind about it within %.2f%%, %u leaves off their middle cluster's axis within %.2f%%,"
           " %u strands near a middle cluster's edge within %.2f%% of its turns\n",
           mids, 100 * worst_mid, leaves, 100 * worst_leaf, strands, 100 * worst_strand);
    CHECK(mids > 150 && leaves > 900 && strands > 200); /* one child of six sits at the centre */
    CHECK_MSG(worst_mid <= 0.05 && worst_leaf <= 0.05 && worst_strand <= 0.05, "off by %.3f, %.3f, %.3f", worst_mid, worst_leaf, worst_strand);
    test_ctx_free(ctx);
}

/* What the strands cannot sample is refused by name, nothing changed:
 * a curl, fewer segments under a curl, a paste of a curled style. */
static void curl_refuses_what_the_strands_cannot_hold(void)
{
    hair_ctx *ctx = curl_ctx(40);
    hair_cluster a, b, kids[3];
    hair_subdivide_desc sd;
    hair_curl_desc cd;
    hair_strand_desc st;
    uint64_t h;
    CHECK(ctx);
    a = straight_root(ctx, 0.1f);
    {
        hair_root_desc rd;
        hair_root_desc_init(&rd);
        rd.contour.center[0] = 0.2f;
        rd.contour.center[1] = 0.6f;
        CHECK_OK(hair_cluster_create_root(ctx, &rd, &b));
    }
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 3));
    hair_curl_desc_init(&cd);
    h = hair_model_hash(ctx);
    cd.turns = 10.5f; /* 40 segments hold 10 turns */
    CHECK(hair_cluster_curl(ctx, a, &cd) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "raise hair_strand_desc.segments to 42") != NULL, "%s", hair_ctx_message(ctx));
    CHECK(hair_model_hash(ctx) == h);
    cd.turns = 5.0f;
    cd.ramp = 0.5f; /* the ramp packs 5 turns into half the length: 10 a unit */
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    cd.turns = 0.25f;
    cd.ramp = 0;
    h = hair_model_hash(ctx);
    CHECK(hair_cluster_curl(ctx, kids[1], &cd) == HAIR_E_ARGUMENT); /* the branch adds up */
    CHECK(hair_model_hash(ctx) == h);
    hair_strands_get_desc(ctx, &st);
    st.segments = 39;
    CHECK(hair_strands_configure(ctx, &st) == HAIR_E_ARGUMENT);
    CHECK_MSG(strstr(hair_ctx_message(ctx), "need 40 segments") != NULL, "%s", hair_ctx_message(ctx));
    st.segments = 64;
    CHECK_OK(hair_strands_configure(ctx, &st));
    CHECK_OK(hair_cluster_curl(ctx, kids[1], &cd));
    st.segments = 40;
    CHECK(hair_strands_configure(ctx, &st) == HAIR_E_ARGUMENT);
    /* b under a curl of its own, then a's style pasted onto it */
    cd.turns = 8;
    CHECK_OK(hair_cluster_curl(ctx, b, &cd));
    h = hair_model_hash(ctx);
    {
        /* the copies carry 10.25 turns a unit below b's: b takes a's curl, so 10 + 0.25 */
        CHECK_OK(hair_cluster_paste(ctx, a, &b, 1));
        CHECK_OK(hair_undo(ctx));
        CHECK(hair_model_hash(ctx) == h);
    }
    st.segments = 64;
    CHECK_OK(hair_strands_configure(ctx, &st));
    test_ctx_free(ctx);
}

/* A curl is one undo step and keeps every GC as it was; zero turns remove it. */
static void curl_undo_and_queries(void)
{
    hair_ctx *ctx = curl_ctx(64);
    hair_cluster a, kids[4];
    hair_subdivide_desc sd;
    hair_curl_desc cd;
    hair_undo_state us;
    uint64_t h0, h1;
    uint32_t i;
    CHECK(ctx);
    a = straight_root(ctx, 0.2f);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 4));
    h0 = hair_model_hash(ctx);
    hair_undo_get_state(ctx, &us);
    hair_curl_desc_init(&cd);
    cd.turns = 6;
    cd.ramp = 0.1f;
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    h1 = hair_model_hash(ctx);
    CHECK(h1 != h0);
    CHECK_OK(hair_cluster_curl(ctx, a, &cd)); /* the same again: no step */
    {
        hair_undo_state u2;
        hair_undo_get_state(ctx, &u2);
        CHECK(u2.undo_steps == us.undo_steps + 1);
    }
    /* bind is eval's inverse under the curl */
    for (i = 0; i < 4; i++) {
        float t;
        for (t = 0.05f; t < 1.0f; t += 0.1f) {
            float p[3], q[3], r, th, tt;
            CHECK_OK(hair_cluster_eval(ctx, kids[i], 0.7f, 1.0f, t, p));
            CHECK_OK(hair_cluster_bind(ctx, kids[i], p, &r, &th, &tt));
            CHECK_OK(hair_cluster_eval(ctx, kids[i], r, th, tt, q));
            CHECK_MSG(fabs(p[0] - q[0]) + fabs(p[1] - q[1]) + fabs(p[2] - q[2]) < 3e-4, "child %u t %g: %g %g %g", i, (double)t,
                      (double)(p[0] - q[0]), (double)(p[1] - q[1]), (double)(p[2] - q[2]));
        }
    }
    /* a pick finds a child's control point where it is seen */
    {
        float seen[3], origin[3], dir[3] = {0, 0, -1};
        hair_pick pk;
        CHECK_OK(hair_cluster_eval(ctx, kids[2], 0, 0, 5.0f / 7.0f, seen));
        origin[0] = seen[0];
        origin[1] = seen[1];
        origin[2] = seen[2] + 30;
        CHECK_OK(hair_select_ray(ctx, origin, dir, 0.05f, 0, &pk));
        CHECK(pk.cluster.id == kids[2].id && pk.control_point == 5 && pk.distance < 1e-3f);
    }
    /* dragging a child's control point moves it where it is seen */
    {
        hair_edit_desc ed;
        float before[3], after[3];
        CHECK_OK(hair_cluster_eval(ctx, kids[1], 0, 0, 6.0f / 7.0f, before));
        hair_edit_desc_init(&ed);
        ed.control_point = 6;
        ed.falloff = 0;
        CHECK_OK(hair_edit_begin(ctx, kids[1], &ed));
        CHECK_OK(hair_edit_move(ctx, 1.0f, 0, 0));
        CHECK_OK(hair_edit_end(ctx));
        CHECK_OK(hair_cluster_eval(ctx, kids[1], 0, 0, 6.0f / 7.0f, after));
        CHECK_MSG(fabs(after[0] - before[0] - 1) < 1e-3 && fabs(after[1] - before[1]) < 1e-3 && fabs(after[2] - before[2]) < 1e-3, "moved by %g %g %g",
                  (double)(after[0] - before[0]), (double)(after[1] - before[1]), (double)(after[2] - before[2]));
        CHECK_OK(hair_undo(ctx));
    }
    CHECK(hair_model_hash(ctx) == h1);
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_redo(ctx));
    CHECK(hair_model_hash(ctx) == h1);
    cd.turns = 0;
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    CHECK(hair_model_hash(ctx) == h0);
    /* bad input: nothing changes */
    {
        hair_curl_desc bad;
        hair_cluster stale = kids[3];
        uint64_t h = hair_model_hash(ctx);
        hair_curl_desc_init(&bad);
        bad.turns = NAN;
        CHECK(hair_cluster_curl(ctx, a, &bad) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "turns = nan"));
        bad.turns = INFINITY;
        CHECK(hair_cluster_curl(ctx, a, &bad) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "turns = inf"));
        hair_curl_desc_init(&bad);
        bad.radius = -1;
        CHECK(hair_cluster_curl(ctx, a, &bad) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "radius = -1"));
        bad.radius = 0;
        bad.ramp = NAN;
        CHECK(hair_cluster_curl(ctx, a, &bad) == HAIR_E_ARGUMENT && strstr(hair_ctx_message(ctx), "ramp = nan"));
        CHECK_OK(hair_cluster_delete(ctx, stale));
        h = hair_model_hash(ctx);
        hair_curl_desc_init(&bad);
        CHECK(hair_cluster_curl(ctx, stale, &bad) == HAIR_E_HANDLE);
        CHECK(hair_cluster_get_curl(ctx, stale, &bad) == HAIR_E_HANDLE);
        CHECK(hair_cluster_get_curl(ctx, a, NULL) == HAIR_E_ARGUMENT);
        CHECK(hair_model_hash(ctx) == h);
    }
    test_ctx_free(ctx);
}

/* Curls and strand segments stay together through undo and redo: setting
 * the segments is an undo step, so lowering them after undoing a curl
 * they could not hold drops the redo step that would bring the curl back,
 * and undo and redo take the segments and the curls that need them back
 * and forth in one order. Every state reached holds its curls. */
static void curl_segments_undo_redo_together(void)
{
    hair_ctx *ctx = curl_ctx(40);
    hair_cluster a;
    hair_curl_desc cd, back;
    hair_strand_desc st;
    hair_undo_state us;
    uint64_t h;
    CHECK(ctx);
    a = straight_root(ctx, 0.1f);
    hair_curl_desc_init(&cd);
    cd.turns = 10; /* all that 40 segments hold */
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    CHECK_OK(hair_undo(ctx));
    hair_undo_get_state(ctx, &us);
    CHECK(us.redo_steps == 1);
    /* lowered with nothing curled: taken, and the curl's redo is gone */
    hair_strands_get_desc(ctx, &st);
    st.segments = 20;
    CHECK_OK(hair_strands_configure(ctx, &st));
    hair_undo_get_state(ctx, &us);
    CHECK_MSG(us.redo_steps == 0, "%u redo steps after the segments were lowered", us.redo_steps);
    h = hair_model_hash(ctx);
    CHECK(hair_redo(ctx) == HAIR_E_STATE && hair_model_hash(ctx) == h);
    CHECK_OK(hair_cluster_get_curl(ctx, a, &back));
    CHECK(back.turns == 0);
    /* the segments come back by undo, the curl no more */
    CHECK_OK(hair_undo(ctx));
    hair_strands_get_desc(ctx, &st);
    hair_undo_get_state(ctx, &us);
    CHECK(st.segments == 40 && us.redo_steps == 1);
    CHECK_OK(hair_redo(ctx));
    hair_strands_get_desc(ctx, &st);
    CHECK_OK(hair_cluster_get_curl(ctx, a, &back));
    CHECK(st.segments == 20 && back.turns == 0 && hair_redo(ctx) == HAIR_E_STATE);
    /* raised, then curled as far as they now hold: undone both, redone in
     * the same order, each state holding its curls */
    st.segments = 64;
    CHECK_OK(hair_strands_configure(ctx, &st));
    cd.turns = 16;
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    h = hair_model_hash(ctx);
    st.segments = 40;
    CHECK(hair_strands_configure(ctx, &st) == HAIR_E_ARGUMENT); /* 16 turns need 64 */
    CHECK(hair_model_hash(ctx) == h);
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_undo(ctx));
    hair_strands_get_desc(ctx, &st);
    CHECK_OK(hair_cluster_get_curl(ctx, a, &back));
    CHECK(st.segments == 20 && back.turns == 0);
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_redo(ctx));
    hair_strands_get_desc(ctx, &st);
    CHECK_OK(hair_cluster_get_curl(ctx, a, &back));
    CHECK(st.segments == 64 && back.turns == 0);
    CHECK_OK(hair_redo(ctx));
    hair_strands_get_desc(ctx, &st);
    CHECK_OK(hair_cluster_get_curl(ctx, a, &back));
    CHECK(st.segments == 64 && back.turns == 16 && hair_model_hash(ctx) == h);
    CHECK_OK(hair_update(ctx));
    /* and the model saved there loads back */
    {
        size_t n = hair_model_save_size(ctx), w = 0;
        unsigned char *buf = malloc(n);
        char msg[256];
        hair_ctx *other = curl_ctx(8);
        CHECK(buf && other);
        CHECK_OK(hair_model_save(ctx, buf, n, &w, msg, sizeof msg));
        CHECK_MSG(hair_model_load(other, buf, w) == HAIR_OK && hair_model_hash(other) == h, "%s", hair_ctx_message(other));
        free(buf);
        test_ctx_free(other);
    }
    test_ctx_free(ctx);
}

/* The calls and the loader sum a branch's turns in one order (from the
 * root down), so a model the calls accept at the very limit of its
 * segments saves and loads back. These three rates add up to 1 turn a
 * unit (all that 4 segments hold) summed from the leaf up, and to one
 * float more from the root down: the root's curl, the last, is refused,
 * and the model the calls made loads. */
static void curl_limit_agrees_with_the_loader(void)
{
    hair_ctx *ctx = curl_ctx(4), *other = curl_ctx(4);
    hair_cluster a, kid, grandkid;
    hair_subdivide_desc sd;
    hair_curl_desc cd;
    size_t n, w = 0;
    unsigned char *buf;
    char msg[256];
    CHECK(ctx && other);
    a = straight_root(ctx, 0.1f);
    hair_subdivide_desc_init(&sd);
    sd.count = 1;
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, &kid, 1));
    CHECK_OK(hair_cluster_subdivide(ctx, kid, &sd, &grandkid, 1));
    hair_curl_desc_init(&cd);
    cd.turns = 0.602681040763855f;
    CHECK_OK(hair_cluster_curl(ctx, grandkid, &cd));
    cd.turns = 0.11581375449895859f;
    CHECK_OK(hair_cluster_curl(ctx, kid, &cd));
    cd.turns = 0.281505286693573f;
    CHECK_MSG(hair_cluster_curl(ctx, a, &cd) == HAIR_E_ARGUMENT, "a curl the loader would refuse was taken");
    n = hair_model_save_size(ctx);
    buf = malloc(n);
    CHECK(buf);
    CHECK_OK(hair_model_save(ctx, buf, n, &w, msg, sizeof msg));
    CHECK_MSG(hair_model_load(other, buf, w) == HAIR_OK && hair_model_hash(other) == hair_model_hash(ctx), "%s", hair_ctx_message(other));
    free(buf);
    test_ctx_free(other);
    test_ctx_free(ctx);
}

/* The largest difference between the strands the last update left and
 * those a whole regeneration makes (which then stand). */
static double off_whole_regeneration(hair_ctx *ctx)
{
    hair_strands_view v;
    size_t n, i;
    float *kept;
    double worst = 0;
    hair_strands_get_view(ctx, &v);
    n = (size_t)3 * v.strand_count * v.vertices_per_strand;
    kept = malloc(sizeof(float) * (n ? n : 1));
    if (!kept) return 1e30;
    memcpy(kept, v.positions, sizeof(float) * n);
    hair_strands_invalidate(ctx);
    if (hair_update(ctx) != HAIR_OK) worst = 1e30;
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < n && worst < 1e30; i++) {
        double d = fabs((double)kept[i] - v.positions[i]);
        if (d > worst) worst = d;
    }
    free(kept);
    return worst;
}

/* A curl winds everything below the curled cluster, so whatever moves the
 * cluster or changes its curl regenerates every strand below it: undo
 * and redo of the curl (the record holds only the curled cluster), and an
 * edit of the curled cluster whose leaf is bound to another binder (it
 * does not follow the edit, but is wound about the moved axis). */
static void curl_changes_regenerate_what_they_wind(void)
{
    hair_ctx *ctx = curl_ctx(40);
    hair_cluster a, other, kids[4];
    hair_subdivide_desc sd;
    hair_curl_desc cd;
    hair_edit_desc ed;
    double off;
    CHECK(ctx);
    a = straight_root(ctx, 0.2f);
    other = test_root_at(ctx, 0.15f, 0.7f, 0.08f, 20.0f);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, a, &sd, kids, 4));
    CHECK_OK(hair_update(ctx));
    hair_curl_desc_init(&cd);
    cd.turns = 2;
    CHECK_OK(hair_cluster_curl(ctx, a, &cd));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_update(ctx));
    off = off_whole_regeneration(ctx);
    CHECK_MSG(off == 0, "after undoing the curl the strands are up to %g cm off a whole regeneration", off);
    CHECK_OK(hair_redo(ctx));
    CHECK_OK(hair_update(ctx));
    off = off_whole_regeneration(ctx);
    CHECK_MSG(off == 0, "after redoing the curl the strands are up to %g cm off a whole regeneration", off);
    /* kids[1] follows the other root now, not a's edits, but a's curl winds it */
    CHECK_OK(hair_cluster_bind_temporary(ctx, other, &kids[1], 1));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    CHECK_OK(hair_edit_begin(ctx, a, &ed));
    CHECK_OK(hair_edit_move(ctx, 2.0f, 0, 1.0f));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_update(ctx));
    off = off_whole_regeneration(ctx);
    CHECK_MSG(off == 0, "after an edit of the curled cluster the strands are up to %g cm off a whole regeneration", off);
    CHECK_OK(hair_undo(ctx));
    CHECK_OK(hair_update(ctx));
    off = off_whole_regeneration(ctx);
    CHECK_MSG(off == 0, "after undoing the edit the strands are up to %g cm off a whole regeneration", off);
    test_ctx_free(ctx);
}

const test_case curl_tests[] = {
    {"curl_leaf_strands_wind_as_asked", curl_leaf_strands_wind_as_asked},
    {"curl_children_wind_as_asked", curl_children_wind_as_asked},
    {"curl_curly_style_winds_as_asked", curl_curly_style_winds_as_asked},
    {"curl_refuses_what_the_strands_cannot_hold", curl_refuses_what_the_strands_cannot_hold},
    {"curl_undo_and_queries", curl_undo_and_queries},
    {"curl_segments_undo_redo_together", curl_segments_undo_redo_together},
    {"curl_limit_agrees_with_the_loader", curl_limit_agrees_with_the_loader},
    {"curl_changes_regenerate_what_they_wind", curl_changes_regenerate_what_they_wind},
    {0, 0},
};
