/* Placing and reshaping scalp contours (§4.2 Figure 5, §4.4 Figure 10b):
 * moved, scaled, turned, or drawn anew, with the skeleton re-rooted on the
 * scalp, the descendants moved by the same map, the owners found again; a
 * root dragged in 3D slides over the scalp with its contour (eq. 5). */
#include "test.h"

static double dist3(const float *a, const float *b)
{
    double d0 = (double)a[0] - b[0], d1 = (double)a[1] - b[1], d2 = (double)a[2] - b[2];
    return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

static hair_ctx *small_ctx(void)
{
    hair_ctx_desc d;
    hair_strand_desc sd;
    hair_ctx *ctx;
    hair_ctx_desc_init(&d);
    d.max_clusters = 128;
    d.max_strands = 3000;
    d.max_segments = 16;
    ctx = test_ctx_new(&d);
    if (!ctx) return NULL;
    hair_strand_desc_init(&sd);
    sd.count = 3000;
    sd.segments = 16;
    if (hair_strands_configure(ctx, &sd)) return NULL;
    return ctx;
}

static hair_cluster root_at(hair_ctx *ctx, float u, float v, float radius)
{
    return test_root_at(ctx, u, v, radius, 15);
}

/* Moved: the contour, its root and its children's by the same (du, dv);
 * the children follow; the owners are found again; one undo step. */
static void scalp_edit_translate(void)
{
    hair_ctx *ctx = small_ctx();
    hair_cluster c, kids[4];
    hair_subdivide_desc sd;
    hair_contour_edit e;
    hair_scalp_contour before, after, kb[4], ka;
    hair_gc g0, g1;
    hair_undo_state us;
    uint64_t h0;
    uint32_t i;
    CHECK(ctx);
    c = root_at(ctx, 0.4f, 0.4f, 0.12f);
    hair_subdivide_desc_init(&sd);
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 4));
    CHECK_OK(hair_update(ctx));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &before));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    for (i = 0; i < 4; i++) CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &kb[i]));
    h0 = hair_model_hash(ctx);
    hair_contour_edit_init(&e);
    e.translate[0] = 0.2f;
    e.translate[1] = -0.1f;
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    hair_undo_get_state(ctx, &us);
    CHECK(us.undo_steps == 3);
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &after));
    CHECK_NEAR(after.center[0], 0.6, 1e-6);
    CHECK_NEAR(after.center[1], 0.3, 1e-6);
    CHECK(after.radius == before.radius);
    for (i = 0; i < 4; i++) {
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &ka));
        CHECK_NEAR(ka.center[0], kb[i].center[0] + 0.2, 1e-5);
        CHECK_NEAR(ka.center[1], kb[i].center[1] - 0.1, 1e-5);
    }
    CHECK_MSG(test_cluster_roots_off_scalp(ctx) < 1e-5, "a root is %g cm off its contour's centre", test_cluster_roots_off_scalp(ctx));
    /* the skeleton keeps its length and its children their distance to it */
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    CHECK_NEAR(dist3(g1.points[7], g1.points[0]), dist3(g0.points[7], g0.points[0]), 1e-3);
    /* the strands of the new place belong to its leaves */
    CHECK_OK(hair_update(ctx));
    {
        hair_cluster owner;
        float r, th;
        CHECK_OK(hair_strands_find_owner(ctx, 0.6f, 0.3f, &owner, &r, &th));
        CHECK(hair_cluster_parent(ctx, owner).id == c.id);
        CHECK(hair_strands_find_owner(ctx, 0.4f, 0.4f, &owner, &r, &th) == HAIR_E_NOT_FOUND);
    }
    CHECK_OK(hair_undo(ctx));
    CHECK(hair_model_hash(ctx) == h0);
    CHECK_OK(hair_redo(ctx));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &after));
    CHECK_NEAR(after.center[0], 0.6, 1e-6);
    test_ctx_free(ctx);
}

/* Scaled and turned about the centre: the shape R'(theta) = s R(theta - a),
 * the world contour scaled alike, the children's centres scaled and turned
 * about it and their skeletons turned about its axis by a. */
static void scalp_edit_scale_and_rotate(void)
{
    hair_ctx *ctx = small_ctx();
    hair_root_desc rd;
    hair_cluster c, kids[5];
    hair_subdivide_desc sd;
    hair_contour_edit e;
    hair_scalp_contour before, after, kb[5];
    hair_gc g0, g1, k0[5];
    const float a = 0.6f, s = 1.3f;
    uint32_t i, j;
    CHECK(ctx);
    hair_root_desc_init(&rd);
    rd.contour.center[0] = 0.5f;
    rd.contour.center[1] = 0.45f;
    rd.contour.radius = 0.1f;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) rd.contour.offsets[i] = 0.03f * (float)cos(2 * (2 * M_PI * i / HAIR_CONTOUR_SAMPLES));
    rd.length = 15;
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &c));
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 5));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &before));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g0));
    for (i = 0; i < 5; i++) {
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &kb[i]));
        CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &k0[i]));
    }
    hair_contour_edit_init(&e);
    e.scale = s;
    e.rotate = a;
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &after));
    CHECK(after.center[0] == before.center[0] && after.center[1] == before.center[1]);
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        double th = 2 * M_PI * i / HAIR_CONTOUR_SAMPLES;
        CHECK_NEAR(test_contour_R(&after, th), s * test_contour_R(&before, th - a), 1e-5);
    }
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g1));
    /* the world contour of the root scales with the scalp's (about s: the
     * scalp's metric changes little over the contour) and turns with it */
    CHECK_NEAR(g1.radius[3] / g0.radius[3], s, 0.05 * s);
    for (i = 0; i < 5; i++) {
        hair_scalp_contour ka;
        hair_gc kg;
        double du = kb[i].center[0] - before.center[0], dv = kb[i].center[1] - before.center[1];
        CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &ka));
        CHECK_NEAR(ka.center[0], before.center[0] + s * (cos(a) * du - sin(a) * dv), 1e-5);
        CHECK_NEAR(ka.center[1], before.center[1] + s * (sin(a) * du + cos(a) * dv), 1e-5);
        CHECK_NEAR(ka.radius, kb[i].radius * s, 1e-6);
        /* the child's skeleton is turned about the root's axis by a */
        CHECK_OK(hair_cluster_get_gc(ctx, kids[i], &kg));
        for (j = 3; j < 8; j++) {
            float f[12], x[3], y[3];
            double turn;
            int k;
            if (sqrt(du * du + dv * dv) < 0.02) continue; /* on the axis: no angle */
            CHECK_OK(hair_cluster_eval_frame(ctx, c, (float)j / 7, f));
            /* the old offset from the root's axis against the new one (the
             * root's own skeleton did not move: its centre stayed) */
            for (k = 0; k < 3; k++) {
                x[k] = k0[i].points[j][k] - g0.points[j][k] + g1.points[j][k] - f[k];
                y[k] = kg.points[j][k] - f[k];
            }
            turn = atan2(f[3] * (x[1] * y[2] - x[2] * y[1]) + f[4] * (x[2] * y[0] - x[0] * y[2]) + f[5] * (x[0] * y[1] - x[1] * y[0]),
                         x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
            CHECK_MSG(fabs(turn - a) < 0.05, "child %u point %u turned %.3f about the axis, the contour %.3f", i, j, turn, (double)a);
        }
    }
    CHECK(test_cluster_roots_off_scalp(ctx) < 1e-5);
    test_ctx_free(ctx);
}

/* A drawn outline: the contour is the one given, the world contour takes
 * its shape as appendix A makes it (as a root made from it would have). */
static void scalp_edit_set_outline(void)
{
    hair_ctx *ctx = small_ctx();
    hair_root_desc rd;
    hair_scalp_contour outline, got;
    hair_cluster c, fresh;
    hair_gc g, gf;
    uint32_t i, k;
    CHECK(ctx);
    c = root_at(ctx, 0.3f, 0.5f, 0.1f);
    hair_scalp_contour_init(&outline);
    outline.center[0] = 0.55f;
    outline.center[1] = 0.6f;
    outline.radius = 0.08f;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) outline.offsets[i] = 0.04f * (float)sin(3 * (2 * M_PI * i / HAIR_CONTOUR_SAMPLES));
    CHECK_OK(hair_cluster_set_scalp_contour(ctx, c, &outline));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &got));
    CHECK(!memcmp(got.center, outline.center, sizeof got.center) && got.radius == outline.radius &&
          !memcmp(got.offsets, outline.offsets, sizeof got.offsets));
    hair_root_desc_init(&rd);
    rd.contour = outline;
    rd.length = 15;
    rd.flags = HAIR_ROOT_STRAIGHT; /* as root_at makes them */
    CHECK_OK(hair_cluster_create_root(ctx, &rd, &fresh));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
    CHECK_OK(hair_cluster_get_gc(ctx, fresh, &gf));
    for (k = 0; k < g.control_points; k++) {
        CHECK_NEAR(dist3(g.points[k], gf.points[k]), 0, 1e-3);
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) CHECK_NEAR(g.radius[k] + g.offsets[k][i], gf.radius[k] + gf.offsets[k][i], 1e-4);
    }
    test_ctx_free(ctx);
}

/* A star-shaped outline of a rectangle [u0,u1] x [v0,v1] about its centre. */
static void rectangle(hair_scalp_contour *c, float u0, float v0, float u1, float v1)
{
    uint32_t i;
    float hw = 0.5f * (u1 - u0), hh = 0.5f * (v1 - v0);
    hair_scalp_contour_init(c);
    c->center[0] = 0.5f * (u0 + u1);
    c->center[1] = 0.5f * (v0 + v1);
    c->radius = 0.5f * (hw < hh ? hw : hh);
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        double th = 2 * M_PI * i / HAIR_CONTOUR_SAMPLES, cx = fabs(cos(th)), sy = fabs(sin(th));
        double r = cx * hh > sy * hw ? hw / cx : hh / sy;
        c->offsets[i] = (float)r * 0.999f - c->radius;
    }
}

/* Figure 10b: a tiling drawn by hand. Three roots made anywhere, then their
 * contours drawn as the three stripes of the scalp (rectangles between
 * u = 0.3 and 0.7, the borders at v = 0.4 and 0.6): every strand inside a
 * stripe belongs to that stripe's root, none across a border. */
static void scalp_edit_tiling_by_hand(void)
{
    hair_ctx *ctx = small_ctx();
    hair_cluster r[3];
    hair_strands_view view;
    uint32_t i, owned[3] = {0, 0, 0}, wrong = 0;
    const float v_edges[4] = {0.2f, 0.4f, 0.6f, 0.8f};
    CHECK(ctx);
    for (i = 0; i < 3; i++) {
        hair_scalp_contour c;
        r[i] = root_at(ctx, 0.2f + 0.3f * (float)i, 0.8f, 0.05f);
        CHECK(r[i].id);
        rectangle(&c, 0.3f, v_edges[i], 0.7f, v_edges[i + 1]);
        CHECK_OK(hair_cluster_set_scalp_contour(ctx, r[i], &c));
    }
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info info;
        uint32_t j, stripe = 3;
        CHECK_OK(hair_strand_get_info(ctx, i, &info));
        for (j = 0; j < 3; j++)
            if (info.owner.id == r[j].id) owned[j]++;
        for (j = 0; j < 3; j++)
            if (info.root_uv[1] > v_edges[j] + 1e-3f && info.root_uv[1] < v_edges[j + 1] - 1e-3f) stripe = j;
        if (stripe < 3 && info.owner.id != r[stripe].id) wrong++;
    }
    printf("    tiling: stripes own %u, %u and %u strands, %u across a border\n", owned[0], owned[1], owned[2], wrong);
    CHECK(owned[0] > 100 && owned[1] > 100 && owned[2] > 100 && wrong == 0);
    test_ctx_free(ctx);
}

/* Dragging a root in 3D with move_root slides it over the scalp: control
 * point 0 lands on the scalp, the contour moves to where it landed, and
 * the strands (rooted on the scalp, eq. 5) keep their first segment. */
static void scalp_edit_move_root_slides_on_the_scalp(void)
{
    hair_ctx *ctx = small_ctx();
    hair_cluster c, kids[3];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_scalp_contour before, after;
    hair_strands_view view;
    hair_gc g;
    double first_before = 0, first_after = 0;
    uint32_t i, n;
    CHECK(ctx);
    c = root_at(ctx, 0.5f, 0.5f, 0.1f);
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 3));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    for (i = 0; i < view.strand_count; i++) first_before += dist3(view.positions + 3 * i * view.vertices_per_strand, view.positions + 3 * (i * view.vertices_per_strand + 1));
    first_before /= view.strand_count;
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &before));
    hair_edit_desc_init(&ed);
    ed.whole = 1;
    ed.move_root = 1;
    CHECK_OK(hair_edit_begin(ctx, c, &ed));
    CHECK_OK(hair_edit_move(ctx, 2.0f, 0, 0));
    CHECK_OK(hair_edit_move(ctx, 4.0f, 0, 0));
    CHECK_OK(hair_edit_end(ctx));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &after));
    CHECK(after.center[0] > before.center[0] + 0.05f); /* +x is the right ear, +u */
    CHECK(after.radius == before.radius);
    CHECK_MSG(test_cluster_roots_off_scalp(ctx) < 1e-4, "a root is %g cm off its contour's centre", test_cluster_roots_off_scalp(ctx));
    CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
    {
        float p[3], nrm[3], d[3];
        /* on the scalp, not 4 cm off it */
        CHECK_OK(hair_scalp_eval(ctx, after.center[0], after.center[1], p, nrm));
        d[0] = g.points[0][0] - p[0];
        d[1] = g.points[0][1] - p[1];
        d[2] = g.points[0][2] - p[2];
        CHECK(fabs(d[0]) + fabs(d[1]) + fabs(d[2]) < 1e-4);
    }
    CHECK_OK(hair_update(ctx));
    CHECK(test_strand_roots_off_scalp(ctx) < 1e-4);
    hair_strands_get_view(ctx, &view);
    for (i = 0, n = 0; i < view.strand_count; i++, n++)
        first_after += dist3(view.positions + 3 * i * view.vertices_per_strand, view.positions + 3 * (i * view.vertices_per_strand + 1));
    first_after /= n;
    printf("    move_root: first segments %.3f cm before a 6 cm drag, %.3f cm after\n", first_before, first_after);
    CHECK_MSG(first_after < 1.2 * first_before, "first segment %.3f cm, %.3f before", first_after, first_before);
    test_ctx_free(ctx);
}

/* Bad input: an error naming the field and value, the model unchanged. */
static void scalp_edit_bad_input(void)
{
    hair_ctx *ctx = small_ctx();
    hair_cluster c, edge, kids[3], stale;
    hair_subdivide_desc sd;
    hair_contour_edit e;
    hair_scalp_contour sc;
    uint64_t h;
    hair_undo_state us0, us1;
    CHECK(ctx);
    c = root_at(ctx, 0.5f, 0.5f, 0.1f);
    edge = root_at(ctx, 0.15f, 0.5f, 0.1f);
    hair_subdivide_desc_init(&sd);
    sd.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 3));
    stale = root_at(ctx, 0.8f, 0.8f, 0.05f);
    CHECK_OK(hair_cluster_delete(ctx, stale));
    h = hair_model_hash(ctx);
    hair_undo_get_state(ctx, &us0);
#define BAD(call, code, text)                                                                                       \
    do {                                                                                                            \
        CHECK((call) == (code));                                                                                    \
        CHECK_MSG(strstr(hair_ctx_message(ctx), text) != NULL, "want \"%s\" in \"%s\"", text, hair_ctx_message(ctx)); \
        CHECK(hair_model_hash(ctx) == h);                                                                           \
    } while (0)
    hair_contour_edit_init(&e);
    e.translate[0] = NAN;
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "translate (nan, 0)");
    e.translate[0] = INFINITY;
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "translate (inf, 0)");
    e.translate[0] = 0;
    e.scale = 0;
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "scale = 0");
    e.scale = NAN;
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "scale = nan");
    e.scale = 1;
    e.rotate = -INFINITY;
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "rotate = -inf");
    e.rotate = 0;
    e.translate[1] = 0.45f; /* the contour's top reaches v = 1.05 */
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "leaves the scalp");
    e.translate[1] = 0;
    e.translate[0] = -0.1f; /* edge's contour would reach u = -0.05 */
    BAD(hair_cluster_edit_contour(ctx, edge, &e), HAIR_E_ARGUMENT, "leaves the scalp, [0,1]^2");
    e.translate[0] = 0;
    e.scale = 5.5f; /* the contour would reach past the border */
    BAD(hair_cluster_edit_contour(ctx, c, &e), HAIR_E_ARGUMENT, "leaves the scalp");
    BAD(hair_cluster_edit_contour(ctx, stale, &e), HAIR_E_HANDLE, "stale");
    BAD(hair_cluster_edit_contour(ctx, c, NULL), HAIR_E_ARGUMENT, "NULL");
    hair_scalp_contour_init(&sc);
    sc.center[0] = 1.2f;
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "contour.center (1.2, 0.5)");
    sc.center[0] = 0.5f;
    sc.offsets[5] = -0.2f; /* R = -0.1: the outline would cross its centre */
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "offsets[5] = -0.1 must be in (0, 1]");
    sc.offsets[5] = NAN;
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "offsets[5] is not finite");
    sc.offsets[5] = 0;
    sc.radius = -1;
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "radius = -1");
    sc.radius = 0.1f;
    sc.center[0] = 0.95f; /* the centre fits, the contour does not */
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "contour point 0 (1.05");
    sc.struct_size = 0;
    BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "not initialised");
    {
        /* an outline narrow in u, wide in v, at the left border: it fits,
         * but its radius triples c's and the children, scaled about the
         * centre by 3, would leave the scalp */
        uint32_t i;
        hair_scalp_contour_init(&sc);
        sc.center[0] = 0.1f;
        sc.center[1] = 0.5f;
        sc.radius = 0.3f;
        for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
            /* R = 0.05 along u, up to 0.3 along v: |R cos| <= 0.09 */
            double c2 = cos(2 * M_PI * i / HAIR_CONTOUR_SAMPLES);
            double r = 0.3 - 0.25 * c2 * c2;
            if (r * fabs(c2) > 0.09) r = 0.09 / fabs(c2);
            sc.offsets[i] = (float)r - sc.radius;
        }
        BAD(hair_cluster_set_scalp_contour(ctx, c, &sc), HAIR_E_ARGUMENT, "centre would move to (-");
    }
#undef BAD
    hair_undo_get_state(ctx, &us1);
    CHECK(us1.undo_steps == us0.undo_steps);
    /* nothing to change: no undo step */
    hair_contour_edit_init(&e);
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    hair_undo_get_state(ctx, &us1);
    CHECK(us1.undo_steps == us0.undo_steps && hair_model_hash(ctx) == h);
    /* busy while an edit is open */
    {
        hair_edit_desc ed;
        hair_edit_desc_init(&ed);
        CHECK_OK(hair_edit_begin(ctx, c, &ed));
        e.translate[0] = 0.01f;
        CHECK(hair_cluster_edit_contour(ctx, c, &e) == HAIR_E_STATE);
        CHECK_OK(hair_edit_cancel(ctx));
    }
    test_ctx_free(ctx);
}

/* The example's roots reach past the scalp's border, so that its edges
 * are covered: such a contour may move along the border or in, and be made
 * smaller, but not reach further out. */
static void scalp_edit_contours_past_the_border(void)
{
    hair_ctx *ctx = test_ctx_example(3);
    hair_cluster c;
    hair_contour_edit e;
    hair_scalp_contour sc;
    uint64_t h;
    CHECK(ctx);
    c = hair_cluster_first_root(ctx); /* at the corner u, v = 0 */
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, c, &sc));
    CHECK(sc.center[0] - sc.radius < 0 && sc.center[1] - sc.radius < 0);
    hair_contour_edit_init(&e);
    e.translate[0] = 0.03f; /* in */
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    e.translate[0] = 0;
    e.scale = 0.8f;
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    h = hair_model_hash(ctx);
    e.scale = 1.3f; /* out */
    CHECK(hair_cluster_edit_contour(ctx, c, &e) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_ctx_message(ctx), "leaves the scalp") && hair_model_hash(ctx) == h);
    e.scale = 1;
    e.translate[0] = -0.05f;
    CHECK(hair_cluster_edit_contour(ctx, c, &e) == HAIR_E_ARGUMENT);
    CHECK(hair_model_hash(ctx) == h);
    CHECK_MSG(test_cluster_roots_off_scalp(ctx) < 1e-5, "%g", test_cluster_roots_off_scalp(ctx));
    CHECK_OK(hair_update(ctx));
    test_ctx_free(ctx);
}

/* A contour moved on the Table 1 load: its owners found again, and only
 * the leaves whose strands changed regenerated (the others' strands moved
 * to their new place in the buffer), giving the buffer a full
 * regeneration gives, bit for bit. */
static void scalp_edit_only_changed_leaves_regenerate(void)
{
    hair_ctx *ctx = test_ctx_example(5);
    hair_cluster c;
    hair_contour_edit e;
    hair_strands_view v;
    uint32_t n, pending;
    float *kept;
    size_t bytes;
    CHECK(ctx);
    /* a middle cluster well inside the scalp */
    c = hair_cluster_first_child(ctx, hair_cluster_next_sibling(ctx, hair_cluster_next_sibling(ctx, hair_cluster_first_root(ctx))));
    hair_contour_edit_init(&e);
    e.translate[0] = 0.01f;
    e.translate[1] = 0.005f;
    e.scale = 0.9f;
    CHECK_OK(hair_cluster_edit_contour(ctx, c, &e));
    CHECK_OK(hair_update_prepare(ctx, &n));
    pending = hair_update_pending(ctx);
    CHECK_OK(hair_update_range(ctx, 0, n));
    CHECK_OK(hair_update_finish(ctx));
    hair_strands_get_view(ctx, &v);
    bytes = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    kept = malloc(bytes);
    CHECK(kept);
    memcpy(kept, v.positions, bytes);
    hair_strands_invalidate(ctx);
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    printf("    a contour moved: %u of %u strands regenerated\n", pending, n);
    CHECK_MSG(pending * 5 < n, "%u of %u strands regenerated", pending, n);
    CHECK(memcmp(kept, v.positions, bytes) == 0);
    free(kept);
    test_ctx_free(ctx);
}

/* The strands' owners, strand by strand (ids, malloc'd; *n of them). */
static uint32_t *strand_owners(const hair_ctx *ctx, uint32_t *n)
{
    hair_strands_view v;
    uint32_t *own, i;
    hair_strands_get_view(ctx, &v);
    *n = v.strand_count;
    own = malloc(sizeof(uint32_t) * (v.strand_count ? v.strand_count : 1));
    for (i = 0; own && i < v.strand_count; i++) {
        hair_strand_info si;
        hair_strand_get_info(ctx, i, &si);
        own[i] = si.owner.id;
    }
    return own;
}

/* Undoing (or cancelling) a drag that moved a child's root and contour
 * puts the contour back, and the owners with it: the strands are again
 * those before the drag, owner for owner and bit for bit. */
static void scalp_edit_undo_of_move_root_finds_owners_again(void)
{
    hair_ctx *ctx = small_ctx();
    hair_cluster c, kids[4];
    hair_subdivide_desc sd;
    hair_edit_desc ed;
    hair_strands_view v;
    uint32_t *before, *after, n0, n1, differ = 0, i;
    float *kept;
    size_t bytes;
    int pass;
    CHECK(ctx);
    c = root_at(ctx, 0.5f, 0.45f, 0.2f);
    hair_subdivide_desc_init(&sd);
    sd.count = 4;
    CHECK_OK(hair_cluster_subdivide(ctx, c, &sd, kids, 4));
    CHECK_OK(hair_update(ctx));
    before = strand_owners(ctx, &n0);
    hair_strands_get_view(ctx, &v);
    bytes = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    kept = malloc(bytes);
    CHECK(before && kept);
    memcpy(kept, v.positions, bytes);
    for (pass = 0; pass < 2; pass++) {
        hair_edit_desc_init(&ed);
        ed.whole = 1;
        ed.move_root = 1;
        CHECK_OK(hair_edit_begin(ctx, kids[0], &ed));
        CHECK_OK(hair_edit_move(ctx, 3.0f, 0, 0));
        if (pass == 0) {
            CHECK_OK(hair_edit_end(ctx));
            CHECK_OK(hair_update(ctx));
            CHECK_OK(hair_undo(ctx));
        } else {
            CHECK_OK(hair_update(ctx)); /* the open edit's strands, then cancelled */
            CHECK_OK(hair_edit_cancel(ctx));
        }
        CHECK_OK(hair_update(ctx));
        after = strand_owners(ctx, &n1);
        CHECK(after && n1 == n0);
        for (i = 0, differ = 0; i < n0; i++) differ += before[i] != after[i];
        hair_strands_get_view(ctx, &v);
        CHECK_MSG(differ == 0 && !memcmp(kept, v.positions, bytes), "%s: %u of %u strands with another owner than before the drag",
                  pass ? "cancelled" : "undone", differ, n0);
        free(after);
    }
    free(before);
    free(kept);
    test_ctx_free(ctx);
}

const test_case scalp_edit_tests[] = {
    {"scalp_edit_only_changed_leaves_regenerate", scalp_edit_only_changed_leaves_regenerate},
    {"scalp_edit_contours_past_the_border", scalp_edit_contours_past_the_border},
    {"scalp_edit_translate", scalp_edit_translate},
    {"scalp_edit_scale_and_rotate", scalp_edit_scale_and_rotate},
    {"scalp_edit_set_outline", scalp_edit_set_outline},
    {"scalp_edit_tiling_by_hand", scalp_edit_tiling_by_hand},
    {"scalp_edit_move_root_slides_on_the_scalp", scalp_edit_move_root_slides_on_the_scalp},
    {"scalp_edit_undo_of_move_root_finds_owners_again", scalp_edit_undo_of_move_root_finds_owners_again},
    {"scalp_edit_bad_input", scalp_edit_bad_input},
    {0, 0},
};
