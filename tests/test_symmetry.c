/* Symmetry (symmetry.c, brush_mirror.c and the mirrored edit of edit.c):
 * the sagittal plane of the default scalp, mirrors found by mirrored scalp
 * position, mirrored edits and strokes giving mirrored control points on a
 * symmetric model, clusters without a mirror reported, and every mirrored
 * change one undo step, undone and cancelled byte for byte. */
#include "test.h"
#include "scalp.h"
#include "tree.h"

/* CHECK in a function that returns an error figure: a failure returns one
 * no tolerance accepts. */
#define CHECK_OR_WORST(cond)                                          \
    do {                                                              \
        if (!(cond)) {                                                \
            test__fail(__FILE__, __LINE__, "CHECK(%s)", #cond);       \
            return 1e30;                                              \
        }                                                             \
    } while (0)

/* The symmetric model: roots L at (0.3, 0.45) and R at (0.7, 0.45), C on
 * the plane at (0.5, 0.7) and U at (0.15, 0.8) with no mirror, four
 * children each; R and its children made the exact mirror images of L and
 * its (the children's scalp centres stay random, so they have no mirrors). */
typedef struct sym_model {
    hair_ctx *ctx;
    hair_cluster l, r, c, u;
    hair_cluster lk[4], rk[4], ck[4], uk[4];
} sym_model;

/* g reflected through x = 0, the default scalp's plane, written here from
 * eq. 4 rather than taken from the library: points and the reference
 * normal reflected, the contour read the other way round (B turns over
 * under a reflection, so theta -> -theta) and the twist negated. */
static void mirror_gc(const hair_gc *g, hair_gc *out)
{
    uint32_t k, i;
    *out = *g;
    for (k = 0; k < g->control_points; k++) {
        out->points[k][0] = -g->points[k][0];
        out->twist[k] = -g->twist[k];
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) out->offsets[k][i] = g->offsets[k][(HAIR_CONTOUR_SAMPLES - i) % HAIR_CONTOUR_SAMPLES];
    }
    out->normal0[0] = -g->normal0[0];
}

static void subdivide4(hair_ctx *ctx, hair_cluster c, hair_cluster *kids)
{
    hair_subdivide_desc sd;
    hair_subdivide_desc_init(&sd);
    sd.count = 4;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 4));
}

static void set_mirror_of(hair_ctx *ctx, hair_cluster from, hair_cluster to)
{
    hair_gc g, m;
    CHECK_OK(hair_cluster_get_gc(ctx, from, &g));
    mirror_gc(&g, &m);
    CHECK_OK(hair_cluster_set_gc(ctx, to, &m));
}

/* Gives `to` the scalp contour of `from` mirrored ((u, v) -> (1 - u, v),
 * theta -> pi - theta), which no public call sets: subdivision places
 * children at random, so this makes R's children the mirrors of L's. */
static void mirror_scalp_contour(hair_ctx *ctx, hair_cluster from, hair_cluster to)
{
    const hair__scalp_contour *a = &ctx->scalp_contours[hair__slot_of(ctx, from)];
    hair__scalp_contour *b = &ctx->scalp_contours[hair__slot_of(ctx, to)];
    uint32_t i;
    b->center[0] = 1 - a->center[0];
    b->center[1] = a->center[1];
    b->radius = a->radius;
    for (i = 0; i < HAIR__CS; i++) b->offsets[i] = a->offsets[(HAIR__CS + HAIR__CS / 2 - i) % HAIR__CS];
    hair__scalp_contour_box(b);
    ctx->owners_dirty = 1;
}

static void sym_model_make_with(sym_model *m, int mirrored_children);

static void sym_model_make(sym_model *m)
{
    sym_model_make_with(m, 0);
}

/* With mirrored_children, R's children are the mirrors of L's on the
 * scalp too, so that they are found as mirrors at depth 1. */
static void sym_model_make_with(sym_model *m, int mirrored_children)
{
    hair_strand_desc sd;
    int i;
    memset(m, 0, sizeof *m);
    m->ctx = test_ctx_new(NULL);
    CHECK(m->ctx);
    hair_strand_desc_init(&sd);
    sd.count = 2000;
    sd.segments = 16;
    CHECK_OK(hair_strands_configure(m->ctx, &sd));
    /* R first: the side u > 1/2 in the lower slot, so that a stroke over
     * both meets the right one first and must still apply the left's
     * weights first */
    m->r = test_root_at(m->ctx, 0.7f, 0.45f, 0.09f, 20);
    m->l = test_root_at(m->ctx, 0.3f, 0.45f, 0.09f, 20);
    m->c = test_root_at(m->ctx, 0.5f, 0.7f, 0.09f, 20);
    m->u = test_root_at(m->ctx, 0.15f, 0.8f, 0.07f, 20);
    subdivide4(m->ctx, m->l, m->lk);
    subdivide4(m->ctx, m->r, m->rk);
    subdivide4(m->ctx, m->c, m->ck);
    subdivide4(m->ctx, m->u, m->uk);
    /* a little shape, so that mirroring has something to get wrong */
    {
        hair_edit_desc ed;
        hair_edit_desc_init(&ed);
        ed.control_point = 5;
        CHECK_OK(hair_edit_begin(m->ctx, m->l, &ed));
        CHECK_OK(hair_edit_move(m->ctx, -2.0f, -1.0f, 3.0f));
        CHECK_OK(hair_edit_end(m->ctx));
        CHECK_OK(hair_edit_begin(m->ctx, m->l, &ed));
        CHECK_OK(hair_edit_twist(m->ctx, 0.7f));
        CHECK_OK(hair_edit_end(m->ctx));
    }
    set_mirror_of(m->ctx, m->l, m->r);
    for (i = 0; i < 4; i++) set_mirror_of(m->ctx, m->lk[i], m->rk[i]);
    if (mirrored_children)
        for (i = 0; i < 4; i++) mirror_scalp_contour(m->ctx, m->lk[i], m->rk[i]);
    hair_undo_clear(m->ctx);
}

/* The largest distance (cm) between a control point of b and the mirror of
 * a's; with twists and scales compared too (as cm over a 1 cm radius). */
static double mirror_error(hair_ctx *ctx, hair_cluster a, hair_cluster b)
{
    hair_gc ga, gb, m;
    double worst = 0;
    uint32_t k;
    int c;
    CHECK_OR_WORST((hair_cluster_get_gc(ctx, a, &ga)) == HAIR_OK);
    CHECK_OR_WORST((hair_cluster_get_gc(ctx, b, &gb)) == HAIR_OK);
    mirror_gc(&ga, &m);
    for (k = 0; k < ga.control_points; k++) {
        for (c = 0; c < 3; c++) {
            double e = fabs((double)m.points[k][c] - gb.points[k][c]);
            if (e > worst) worst = e;
        }
        if (fabs((double)m.twist[k] - gb.twist[k]) > worst) worst = fabs((double)m.twist[k] - gb.twist[k]);
        if (fabs((double)m.scale_n[k] - gb.scale_n[k]) > worst) worst = fabs((double)m.scale_n[k] - gb.scale_n[k]);
        if (fabs((double)m.scale_b[k] - gb.scale_b[k]) > worst) worst = fabs((double)m.scale_b[k] - gb.scale_b[k]);
    }
    return worst;
}

/* Worst over L/R, their children pairwise, and C against itself. */
static double model_mirror_error(sym_model *m)
{
    double worst = mirror_error(m->ctx, m->l, m->r), e;
    int i;
    for (i = 0; i < 4; i++)
        if ((e = mirror_error(m->ctx, m->lk[i], m->rk[i])) > worst) worst = e;
    if ((e = mirror_error(m->ctx, m->c, m->c)) > worst) worst = e;
    return worst;
}

/* How far the control points of c moved from g0, or its scale changed. */
static double moved_from(hair_ctx *ctx, hair_cluster c, const hair_gc *g0)
{
    hair_gc g;
    double most = 0;
    uint32_t k;
    hair_cluster_get_gc(ctx, c, &g);
    for (k = 0; k < g.control_points; k++) {
        /* a scale counts as cm over a 1 cm radius */
        if (fabs((double)g.scale_n[k] - g0->scale_n[k]) > most) most = fabs((double)g.scale_n[k] - g0->scale_n[k]);
        double d = sqrt(pow((double)g.points[k][0] - g0->points[k][0], 2) + pow((double)g.points[k][1] - g0->points[k][1], 2) +
                        pow((double)g.points[k][2] - g0->points[k][2], 2));
        if (d > most) most = d;
    }
    return most;
}

static void symmetry_plane_and_mirrors(void)
{
    sym_model m;
    hair_cluster x;
    float plane[4];
    int i, found = 0;
    sym_model_make(&m);
    CHECK_OK(hair_scalp_mirror_plane(m.ctx, plane));
    CHECK_MSG(plane[0] == 1 && plane[1] == 0 && plane[2] == 0 && plane[3] == 0, "plane (%g %g %g) . p = %g, not x = 0", plane[0], plane[1],
              plane[2], plane[3]);
    CHECK(hair_scalp_mirror_plane(m.ctx, NULL) == HAIR_E_ARGUMENT);
    CHECK_OK(hair_cluster_mirror(m.ctx, m.l, &x));
    CHECK(x.id == m.r.id);
    CHECK_OK(hair_cluster_mirror(m.ctx, m.r, &x));
    CHECK(x.id == m.l.id);
    CHECK_OK(hair_cluster_mirror(m.ctx, m.c, &x));
    CHECK(x.id == m.c.id);
    CHECK(hair_cluster_mirror(m.ctx, m.u, &x) == HAIR_E_NOT_FOUND && x.id == 0);
    for (i = 0; i < 4; i++) found += hair_cluster_mirror(m.ctx, m.lk[i], &x) == HAIR_OK;
    CHECK_MSG(found == 0, "%d of L's children found a mirror among R's randomly placed ones", found);
    CHECK(hair_cluster_mirror(m.ctx, m.l, NULL) == HAIR_E_ARGUMENT);
    x.id = 0x7777;
    CHECK(hair_cluster_mirror(m.ctx, x, &x) == HAIR_E_HANDLE);
    /* the model starts as mirror images */
    CHECK_MSG(model_mirror_error(&m) < 1e-5, "the test model is off by %g", model_mirror_error(&m));
    printf("  sagittal plane x = 0; L<->R, C its own, U and the children without; model symmetric to %.2g cm\n", model_mirror_error(&m));
    test_ctx_free(m.ctx);
}

/* One mirrored edit of `c` with every kind of change; returns the worst
 * mirror error after it. */
static double mirrored_edit(sym_model *m, hair_cluster c, int symmetry)
{
    hair_edit_desc ed;
    hair_edit_params p;
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.symmetry = symmetry;
    CHECK_OR_WORST((hair_edit_begin(m->ctx, c, &ed)) == HAIR_OK);
    hair_edit_params_init(&p);
    p.translate[0] = 1.5f;
    p.translate[1] = 0.7f;
    p.translate[2] = -1.0f;
    CHECK_OR_WORST((hair_edit_apply(m->ctx, &p)) == HAIR_OK);
    p.twist = 0.6f;
    p.scale_n = 1.3f;
    p.radius_scale = 0.8f;
    CHECK_OR_WORST((hair_edit_apply(m->ctx, &p)) == HAIR_OK);
    CHECK_OR_WORST((hair_edit_end(m->ctx)) == HAIR_OK);
    return model_mirror_error(m);
}

static void symmetry_edit_mirrors_and_undoes(void)
{
    sym_model m;
    hair_gc r0, l0;
    hair_undo_state us;
    uint64_t h0, h1;
    double err;
    sym_model_make(&m);
    hair_cluster_get_gc(m.ctx, m.r, &r0);
    hair_cluster_get_gc(m.ctx, m.l, &l0);
    h0 = hair_model_hash(m.ctx);
    /* without symmetry the other side stays */
    err = mirrored_edit(&m, m.l, 0);
    CHECK(err > 0.5 && moved_from(m.ctx, m.r, &r0) == 0);
    CHECK_OK(hair_undo(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h0);
    /* with it, from either side */
    err = mirrored_edit(&m, m.l, 1);
    CHECK_MSG(err < 1e-4, "mirrored edit of L: off by %g cm", err);
    CHECK_MSG(moved_from(m.ctx, m.r, &r0) > 1.0, "the mirror moved only %g cm", moved_from(m.ctx, m.r, &r0));
    hair_undo_get_state(m.ctx, &us);
    CHECK(us.undo_steps == 1);
    h1 = hair_model_hash(m.ctx);
    CHECK_OK(hair_undo(m.ctx));
    CHECK_MSG(hair_model_hash(m.ctx) == h0, "undo of a mirrored edit gives another model");
    CHECK(moved_from(m.ctx, m.r, &r0) == 0 && moved_from(m.ctx, m.l, &l0) == 0);
    CHECK_OK(hair_redo(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h1);
    CHECK_OK(hair_undo(m.ctx));
    err = mirrored_edit(&m, m.r, 1);
    CHECK_MSG(err < 1e-4, "mirrored edit of R: off by %g cm", err);
    CHECK_OK(hair_undo(m.ctx));
    /* cancel puts both sides back */
    {
        hair_edit_desc ed;
        hair_edit_desc_init(&ed);
        ed.symmetry = 1;
        ed.control_point = 6;
        CHECK_OK(hair_edit_begin(m.ctx, m.l, &ed));
        CHECK_OK(hair_edit_move(m.ctx, 3, -2, 1));
        CHECK_MSG(moved_from(m.ctx, m.r, &r0) > 1.0, "R moved %g, L %g", moved_from(m.ctx, m.r, &r0), moved_from(m.ctx, m.l, &l0));
        CHECK_OK(hair_edit_twist(m.ctx, 1.1f));
        CHECK_OK(hair_edit_cancel(m.ctx));
        CHECK_MSG(hair_model_hash(m.ctx) == h0, "cancel of a mirrored edit gives another model");
    }
    printf("  mirrored edit (move, twist, scale, contour) of L and of R: mirror images to %.2g cm; undo, redo and cancel exact\n", err);
    test_ctx_free(m.ctx);
}

static void symmetry_edit_self_unmirrored_and_refused(void)
{
    sym_model m;
    hair_edit_desc ed;
    hair_gc c0, c1;
    uint64_t h0;
    double err;
    uint32_t k;
    sym_model_make(&m);
    hair_cluster_get_gc(m.ctx, m.c, &c0);
    /* C, its own mirror, keeps to the plane and takes no twist */
    err = mirrored_edit(&m, m.c, 1);
    hair_cluster_get_gc(m.ctx, m.c, &c1);
    CHECK_MSG(mirror_error(m.ctx, m.c, m.c) < 1e-4, "C is off its own mirror by %g", mirror_error(m.ctx, m.c, m.c));
    CHECK(moved_from(m.ctx, m.c, &c0) > 0.3);
    for (k = 0; k < c1.control_points; k++) CHECK(c1.twist[k] == c0.twist[k]);
    (void)err;
    CHECK_OK(hair_undo(m.ctx));
    /* U has none: refused, nothing opens or moves */
    h0 = hair_model_hash(m.ctx);
    hair_edit_desc_init(&ed);
    ed.symmetry = 1;
    CHECK(hair_edit_begin(m.ctx, m.u, &ed) == HAIR_E_NOT_FOUND);
    CHECK(strstr(hair_ctx_message(m.ctx), "has no mirror") != NULL);
    CHECK(!hair_edit_is_open(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h0);
    ed.symmetry = 2;
    CHECK(hair_edit_begin(m.ctx, m.l, &ed) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(m.ctx), "symmetry = 2") != NULL);
    /* a mirror bound to the edited cluster would move twice */
    ed.symmetry = 1;
    CHECK_OK(hair_cluster_bind_temporary(m.ctx, m.l, &m.r, 1));
    CHECK(hair_edit_begin(m.ctx, m.l, &ed) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(m.ctx), "temporarily bound") != NULL);
    CHECK(!hair_edit_is_open(m.ctx));
    test_ctx_free(m.ctx);
}

/* A stroke of point samples along from -> to (drag: the step). */
static void stroke(hair_ctx *ctx, int32_t tool, uint32_t depth, float strength, int symmetry, const float from[3], const float to[3], float radius, int steps)
{
    hair_brush_desc d;
    hair_brush_desc_init(&d);
    d.tool = tool;
    d.depth = depth;
    d.strength = strength;
    d.symmetry = symmetry;
    CHECK_OK(test_brush_stroke(ctx, &d, from, to, steps, radius));
}

/* A point of c's skeleton at t. */
static void on_skeleton(hair_ctx *ctx, hair_cluster c, float t, float p[3])
{
    CHECK_OK(hair_cluster_eval(ctx, c, 0, 0, t, p));
}

static void symmetry_brush_mirrors_and_undoes(void)
{
    static const int32_t tools[] = {HAIR_BRUSH_COMB, HAIR_BRUSH_LENGTH, HAIR_BRUSH_CUT, HAIR_BRUSH_PUFF, HAIR_BRUSH_SMOOTH, HAIR_BRUSH_CLUMP};
    sym_model m;
    hair_gc r0;
    float a[3], b[3];
    uint64_t h0;
    double worst = 0, err;
    size_t t;
    hair_brush_state st;
    sym_model_make(&m);
    hair_cluster_get_gc(m.ctx, m.r, &r0);
    h0 = hair_model_hash(m.ctx);
    for (t = 0; t < sizeof tools / sizeof tools[0]; t++) {
        hair_undo_state us;
        on_skeleton(m.ctx, m.l, 0.55f, a);
        memcpy(b, a, sizeof b);
        /* across the head, up and back: every axis of the drag */
        b[0] += 3.0f;
        b[1] += 1.5f;
        b[2] -= 2.0f;
        stroke(m.ctx, tools[t], 0, tools[t] == HAIR_BRUSH_LENGTH ? -0.6f : 0.8f, 1, a, b, 2.5f, 8);
        err = model_mirror_error(&m);
        CHECK_MSG(err < 1e-4, "%s: the mirrored stroke is off by %g cm", hair_brush_tool_name(tools[t]), err);
        CHECK_MSG(moved_from(m.ctx, m.r, &r0) > 0.05, "%s: the mirror moved %g cm", hair_brush_tool_name(tools[t]), moved_from(m.ctx, m.r, &r0));
        if (err > worst) worst = err;
        hair_undo_get_state(m.ctx, &us);
        CHECK(us.undo_steps == 1);
        CHECK_OK(hair_undo(m.ctx));
        CHECK_MSG(hair_model_hash(m.ctx) == h0, "%s: undo of a mirrored stroke gives another model", hair_brush_tool_name(tools[t]));
        hair_undo_clear(m.ctx);
    }
    /* a brush wide enough for both sides at once (off the plane, so that each
     * side takes the two samples with different weights), and one over C */
    a[0] = -5, a[1] = 16, a[2] = -3;
    memcpy(b, a, sizeof b);
    b[0] += 2.0f;
    b[2] -= 3.0f;
    stroke(m.ctx, HAIR_BRUSH_COMB, 0, 1.0f, 1, a, b, 14.0f, 4);
    err = model_mirror_error(&m);
    CHECK_MSG(err < 1e-4, "a stroke over both sides: off by %g cm", err);
    if (err > worst) worst = err;
    CHECK_OK(hair_undo(m.ctx));
    on_skeleton(m.ctx, m.c, 0.6f, a);
    memcpy(b, a, sizeof b);
    b[0] += 2.5f;
    b[1] -= 1.0f;
    stroke(m.ctx, HAIR_BRUSH_COMB, 0, 0.9f, 1, a, b, 2.0f, 6);
    err = mirror_error(m.ctx, m.c, m.c);
    CHECK_MSG(err < 1e-4, "C combed across the plane leaves its own mirror by %g cm", err);
    CHECK_OK(hair_undo(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h0);
    /* cancel: both sides back bit for bit */
    {
        hair_brush_desc d;
        hair_brush_sample s;
        hair_brush_desc_init(&d);
        d.symmetry = 1;
        CHECK_OK(hair_brush_begin(m.ctx, &d));
        hair_brush_sample_init(&s);
        on_skeleton(m.ctx, m.l, 0.6f, s.point);
        s.drag[0] = 2, s.drag[2] = 1;
        s.radius = 3;
        CHECK_OK(hair_brush_step(m.ctx, &s));
        hair_brush_get_state(m.ctx, &st);
        CHECK(st.stroke_clusters == 2 && st.unmirrored == 0);
        CHECK(moved_from(m.ctx, m.r, &r0) > 0.05);
        CHECK_OK(hair_brush_cancel(m.ctx));
        CHECK(hair_model_hash(m.ctx) == h0);
    }
    printf("  every shaping tool and the cut mirrored at depth 0, a stroke over both sides, C over the plane: mirror images to %.2g cm; undo and cancel exact\n",
           worst);
    test_ctx_free(m.ctx);
}

static void symmetry_brush_reports_unmirrored(void)
{
    sym_model m;
    hair_gc rk0[4];
    hair_cluster list[16];
    hair_brush_desc d;
    hair_brush_state st;
    hair_brush_sample s;
    float a[3], b[3];
    uint32_t n, i, j;
    int theirs;
    sym_model_make(&m);
    /* U has no mirror: brushed alone and reported */
    on_skeleton(m.ctx, m.u, 0.6f, a);
    hair_brush_desc_init(&d);
    d.symmetry = 1;
    CHECK_OK(hair_brush_begin(m.ctx, &d));
    CHECK(hair_brush_unmirrored(m.ctx, NULL, 0) == 0);
    hair_brush_sample_init(&s);
    memcpy(s.point, a, sizeof a);
    s.drag[1] = 1;
    s.radius = 2;
    CHECK_OK(hair_brush_step(m.ctx, &s));
    CHECK_OK(hair_brush_step(m.ctx, &s));
    hair_brush_get_state(m.ctx, &st);
    CHECK_MSG(st.unmirrored == 1, "%u unmirrored", st.unmirrored);
    CHECK_OK(hair_brush_end(m.ctx));
    n = hair_brush_unmirrored(m.ctx, list, 16);
    CHECK(n == 1 && list[0].id == m.u.id);
    /* the leaves under L: R's children are not their mirrors, so they are
     * listed, each once, and R's are left alone */
    for (i = 0; i < 4; i++) hair_cluster_get_gc(m.ctx, m.rk[i], &rk0[i]);
    on_skeleton(m.ctx, m.l, 0.6f, a);
    memcpy(b, a, sizeof b);
    b[0] += 2;
    stroke(m.ctx, HAIR_BRUSH_COMB, HAIR_BRUSH_LEAVES, 0.8f, 1, a, b, 4.0f, 6);
    n = hair_brush_unmirrored(m.ctx, list, 16);
    CHECK_MSG(n >= 1 && n <= 4, "%u leaves reported", n);
    for (i = 0; i < n && i < 16; i++) {
        theirs = 0;
        for (j = 0; j < 4; j++) theirs |= list[i].id == m.lk[j].id;
        CHECK_MSG(theirs, "reported 0x%x, not a child of L", list[i].id);
        for (j = 0; j < i; j++) CHECK(list[j].id != list[i].id);
    }
    for (i = 0; i < 4; i++) CHECK(moved_from(m.ctx, m.rk[i], &rk0[i]) == 0);
    /* a change since: the list is gone */
    CHECK_OK(hair_cluster_set_name(m.ctx, m.l, "left"));
    CHECK(hair_brush_unmirrored(m.ctx, list, 16) == 0);
    /* a bad value is named */
    d.symmetry = 3;
    CHECK(hair_brush_begin(m.ctx, &d) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(m.ctx), "symmetry = 3") != NULL);
    printf("  U brushed alone and reported; %u leaves under L reported, R's untouched\n", n);
    test_ctx_free(m.ctx);
}

/* At depth 1, with the children mirrored on the scalp: each child of L
 * finds its mirror among R's, and a mirrored edit of one and a mirrored
 * stroke at the leaves give mirror images, none reported. */
static void symmetry_leaves_mirror(void)
{
    sym_model m;
    hair_cluster x;
    hair_edit_desc ed;
    float a[3], b[3];
    hair_gc rk0[4], rk1;
    uint64_t h0;
    double err;
    int i, moved;
    sym_model_make_with(&m, 1);
    for (i = 0; i < 4; i++) hair_cluster_get_gc(m.ctx, m.rk[i], &rk0[i]);
    rk1 = rk0[1];
    for (i = 0; i < 4; i++) {
        CHECK_OK(hair_cluster_mirror(m.ctx, m.lk[i], &x));
        CHECK_MSG(x.id == m.rk[i].id, "child %d of L: mirror 0x%x, not R's child 0x%x", i, x.id, m.rk[i].id);
    }
    h0 = hair_model_hash(m.ctx);
    hair_edit_desc_init(&ed);
    ed.symmetry = 1;
    ed.control_point = 6;
    CHECK_OK(hair_edit_begin(m.ctx, m.lk[1], &ed));
    CHECK_OK(hair_edit_move(m.ctx, 1.5f, -1.0f, 2.0f));
    CHECK_OK(hair_edit_end(m.ctx));
    err = model_mirror_error(&m);
    CHECK_MSG(err < 1e-4, "mirrored edit of a leaf: off by %g cm", err);
    CHECK(moved_from(m.ctx, m.rk[1], &rk1) > 1.0);
    CHECK_OK(hair_undo(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h0);
    on_skeleton(m.ctx, m.l, 0.6f, a);
    memcpy(b, a, sizeof b);
    b[0] += 2.5f;
    b[2] -= 1.5f;
    stroke(m.ctx, HAIR_BRUSH_COMB, HAIR_BRUSH_LEAVES, 0.8f, 1, a, b, 4.0f, 6);
    err = model_mirror_error(&m);
    CHECK_MSG(err < 1e-4, "mirrored stroke at the leaves: off by %g cm", err);
    for (i = 0, moved = 0; i < 4; i++) moved += moved_from(m.ctx, m.rk[i], &rk0[i]) > 0.05;
    CHECK_MSG(moved > 0, "no child of R moved");
    CHECK(hair_brush_unmirrored(m.ctx, NULL, 0) == 0);
    CHECK_OK(hair_undo(m.ctx));
    CHECK(hair_model_hash(m.ctx) == h0);
    printf("  at depth 1 the children pair up; a mirrored leaf edit and stroke at the leaves: mirror images to %.2g cm, %d of R's children moved, none reported\n", err, moved);
    test_ctx_free(m.ctx);
}

const test_case symmetry_tests[] = {
    {"symmetry_plane_and_mirrors", symmetry_plane_and_mirrors},
    {"symmetry_edit_mirrors_and_undoes", symmetry_edit_mirrors_and_undoes},
    {"symmetry_edit_self_unmirrored_and_refused", symmetry_edit_self_unmirrored_and_refused},
    {"symmetry_brush_mirrors_and_undoes", symmetry_brush_mirrors_and_undoes},
    {"symmetry_brush_reports_unmirrored", symmetry_brush_reports_unmirrored},
    {"symmetry_leaves_mirror", symmetry_leaves_mirror},
    {NULL, NULL},
};
