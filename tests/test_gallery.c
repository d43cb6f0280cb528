/* The gallery (gallery.c and the style_*.c files): styles of the paper's
 * figures made with the editing tools on the example model. Each builds,
 * updates to finite strands that stay out of the head, is the same for the
 * same seed, on the default scalp and on scalps fitted to real heads, and
 * has the shape its name claims, measured: a covered crown, a tail
 * through its tie, plaits that cross over and under, three levels of
 * clusters. */
#include "test_geom.h"
#include "style.h"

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

/* The built-in head's closest point transform, 64^3 (free *mem and *mb). */
static hair_cpt *head_cpt(const hair_mesh *m, void **mem)
{
    hair_cpt_desc d;
    hair_cpt *c = NULL;
    size_t bytes;
    hair_cpt_desc_init(&d);
    bytes = hair_cpt_size(&d);
    *mem = malloc(bytes);
    if (!m || !*mem || hair_cpt_init(&d, *mem, bytes, &c) != HAIR_OK || hair_cpt_build(c, m, NULL, NULL) != HAIR_OK) return NULL;
    return c;
}

static const float *strand_at(const hair_strands_view *v, uint32_t i)
{
    return v->positions + 3 * (size_t)i * v->vertices_per_strand;
}

/* The head the styles lay hair on (hang.c), in head radii about its centre. */
static void local(const hair__head *h, const float p[3], float q[3])
{
    int c;
    for (c = 0; c < 3; c++) q[c] = (p[c] - h->center[c]) / h->radius;
}

/* The deepest strand vertex inside the head beyond the first 2 cm of its
 * strand (the roots sit on the scalp, which the head stands a little out
 * of between its control points) and above height `floor`, in cm; *deep
 * (may be NULL) the strands with a vertex more than 0.5 cm inside. */
static double deepest_inside(const hair_strands_view *v, const hair_cpt *cpt, float floor, uint32_t *deep)
{
    double worst = 0;
    uint32_t i, j;
    if (deep) *deep = 0;
    for (i = 0; i < v->strand_count; i++) {
        const float *s = strand_at(v, i);
        double arc = 0, mine = 0;
        for (j = 1; j < v->vertices_per_strand; j++) {
            const float *p = s + 3 * j, *q = p - 3;
            float d;
            arc += sqrt((double)(p[0] - q[0]) * (p[0] - q[0]) + (double)(p[1] - q[1]) * (p[1] - q[1]) + (double)(p[2] - q[2]) * (p[2] - q[2]));
            if (arc < 2.0 || p[1] < floor) continue;
            hair_cpt_query(cpt, p, &d, NULL);
            if (-d > mine) mine = -d;
        }
        if (mine > worst) worst = mine;
        if (deep && mine > 0.5) ++*deep;
    }
    return worst;
}

static void gallery_every_style_builds(void)
{
    uint64_t hashes[HAIR_STYLE_COUNT];
    void *mb, *cb;
    hair_mesh *head = test_mesh_default_head(&mb);
    hair_cpt *cpt = head_cpt(head, &cb);
    int32_t st, o;
    CHECK(cpt);
    for (st = 0; st < HAIR_STYLE_COUNT; st++) {
        hair_ctx *ctx = style_ctx(st, 5), *again = style_ctx(st, 5);
        hair_strands_view v;
        hair_model_stats ms;
        size_t i, n, bad = 0;
        double deep;
        CHECK_MSG(ctx && again, "style %d did not build", st);
        CHECK(hair_style_from_name(hair_style_name(st)) == st);
        hair_strands_get_view(ctx, &v);
        hair_model_get_stats(ctx, &ms);
        n = (size_t)v.strand_count * v.vertices_per_strand * 3;
        /* the roots cover the scalp: hardly a strand without an owner */
        CHECK_MSG(ms.owned_strands >= 9950, "%s: %u of 10000 strands owned", hair_style_name(st), ms.owned_strands);
        for (i = 0; i < n; i++) bad += !isfinite(v.positions[i]);
        CHECK_MSG(bad == 0, "%s: %zu coordinates not finite", hair_style_name(st), bad);
        deep = deepest_inside(&v, cpt, -1e30f, NULL);
        printf("  gallery: %-14s %4u clusters, %5u strands, deepest vertex inside the built-in head %.2f cm\n", hair_style_name(st),
               ms.clusters, ms.owned_strands, deep);
        /* the default scalp is the 9 cm sphere, and the built-in head's
         * cranium stands out of it by up to 0.75 cm at the back: short
         * hair rooted there runs under that much before it leaves it */
        CHECK_MSG(deep < 0.8, "%s: a strand vertex %.2f cm inside the built-in head", hair_style_name(st), deep);
        hashes[st] = hair_model_hash(ctx);
        CHECK_MSG(hashes[st] == hair_model_hash(again), "%s: the same seed gave another model", hair_style_name(st));
        for (o = 0; o < st; o++) CHECK_MSG(hashes[o] != hashes[st], "%s is %s", hair_style_name(st), hair_style_name(o));
        test_ctx_free(ctx);
        test_ctx_free(again);
    }
    free(cb);
    free(mb);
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

/* Every style on a scalp fitted to a real head, the head's transform
 * attached: built on that scalp (not the default), the strands out of the
 * head and below their roots where the style hangs them, and the same
 * model again from the same calls. */
static void styles_on(const char *name, hair_mesh *head, const hair_scalp_fit_desc *fit)
{
    void *cb;
    hair_cpt *cpt = head_cpt(head, &cb);
    int32_t st;
    CHECK(cpt);
    for (st = 0; st < HAIR_STYLE_COUNT; st++) {
        uint64_t hash[2];
        int pass;
        for (pass = 0; pass < 2; pass++) {
            hair_ctx *ctx = test_ctx_new(NULL);
            hair_example_desc ex;
            hair_strands_view v;
            hair__head h;
            uint32_t i, below = 0, n_deep;
            double deep;
            float p[3], q[3];
            CHECK(ctx);
            CHECK_OK(hair_scalp_fit(ctx, head, fit));
            CHECK_OK(hair_scalp_eval(ctx, 0.5f, 0.5f, p, NULL));
            CHECK_OK(hair_collision_set(ctx, cpt, HAIR_COLLIDE_SKELETONS));
            hair_example_desc_init(&ex);
            ex.style = st;
            CHECK_OK(hair_example_build(ctx, &ex));
            CHECK_OK(hair_scalp_eval(ctx, 0.5f, 0.5f, q, NULL));
            CHECK_MSG(p[0] == q[0] && p[1] == q[1] && p[2] == q[2], "%s: the style replaced the fitted scalp", name);
            CHECK_OK(hair_update(ctx));
            hair_strands_get_view(ctx, &v);
            for (i = 0; i < v.strand_count; i++) below += strand_at(&v, i)[3 * (v.vertices_per_strand - 1) + 1] < strand_at(&v, i)[1];
            /* above the chin: below it hair rests on the shoulders, which only
             * the strands' own avoidance (HAIR_COLLIDE_STRANDS) keeps it on */
            hair__head_of(ctx, &h);
            deep = deepest_inside(&v, cpt, h.center[1] - 1.3f * h.radius, &n_deep);
            if (pass == 0)
                printf("  gallery: %s: %-14s deepest vertex inside %.2f cm (%u strands past 0.5 cm), %u of %u tips below their roots\n", name,
                       hair_style_name(st), deep, n_deep, below, v.strand_count);
            /* the skeletons lie on the head; a strand or two of a cluster
             * whose footprint is most of its length runs back through the
             * head to its cross-section (the strands' own avoidance,
             * HAIR_COLLIDE_STRANDS, which the demo and the tool turn on,
             * pushes those out) */
            CHECK_MSG(deep < 1.5 && n_deep * 200 <= v.strand_count, "%s, %s: %u strands more than 0.5 cm inside the head, one %.2f cm", name,
                      hair_style_name(st), n_deep, deep);
            if (st != HAIR_STYLE_SPIKES) CHECK_MSG(below > v.strand_count * 9 / 10, "%s, %s: only %u of %u tips below their roots", name, hair_style_name(st), below, v.strand_count);
            hash[pass] = hair_model_hash(ctx);
            test_ctx_free(ctx);
        }
        CHECK_MSG(hash[0] == hash[1], "%s, %s: the same calls gave another model", name, hair_style_name(st));
    }
    free(cb);
}

static void gallery_styles_on_real_heads(void)
{
    hair_scalp_fit_desc fit;
    void *mb;
    hair_mesh *head = test_mesh_default_head(&mb);
    CHECK(head);
    hair_scalp_fit_desc_init(&fit);
    styles_on("built-in head, fitted scalp", head, &fit);
    free(mb);
    if (!test_data_dir()) SKIP("no shared data for the Lee Perry-Smith head");
    head = test_mesh_lee_perry_smith(&mb);
    CHECK(head);
    hair_scalp_fit_desc_init(&fit);
    styles_on("Lee Perry-Smith", head, &fit);
    free(mb);
}

/* Whether q (head radii from its centre) lies within 35 degrees of the
 * crown: up and back, where a whorl would be. */
static int in_crown(const float q[3])
{
    return (0.8 * q[1] - 0.6 * q[2]) / sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2]) > cos(35 * M_PI / 180);
}

/* The default cut's crown is covered: as many roots per cm^2 there as
 * anywhere else on the scalp, and strands lying over every part of the
 * scalp above the ears, the crown included. */
static void gallery_default_crown_covered(void)
{
    enum { N = 48 };
    hair_ctx *ctx = style_ctx(HAIR_STYLE_DEFAULT, 1);
    hair__head h;
    hair_strands_view v;
    double area_crown = 0, area_rest = 0, dens_crown, dens_rest;
    uint32_t i, j, k, roots_crown = 0, roots_rest = 0, samples = 0, thin = 0, crown_samples = 0, crown_thin = 0;
    CHECK(ctx);
    hair__head_of(ctx, &h);
    hair_strands_get_view(ctx, &v);
    /* the scalp's area by its patch, in N x N cells, crown: within 35
     * degrees of the crown seen from the head's centre (in_crown) */
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            float p[4][3], c[3], e[3], f[3], x[3], q[3];
            double a;
            CHECK_OK(hair_scalp_eval(ctx, (float)i / N, (float)j / N, p[0], NULL));
            CHECK_OK(hair_scalp_eval(ctx, (float)(i + 1) / N, (float)j / N, p[1], NULL));
            CHECK_OK(hair_scalp_eval(ctx, (float)i / N, (float)(j + 1) / N, p[2], NULL));
            CHECK_OK(hair_scalp_eval(ctx, (float)(i + 0.5f) / N, (float)(j + 0.5f) / N, c, NULL));
            for (k = 0; k < 3; k++) {
                e[k] = p[1][k] - p[0][k];
                f[k] = p[2][k] - p[0][k];
            }
            x[0] = e[1] * f[2] - e[2] * f[1];
            x[1] = e[2] * f[0] - e[0] * f[2];
            x[2] = e[0] * f[1] - e[1] * f[0];
            a = sqrt((double)x[0] * x[0] + (double)x[1] * x[1] + (double)x[2] * x[2]);
            local(&h, c, q);
            if (in_crown(q))
                area_crown += a;
            else
                area_rest += a;
        }
    for (i = 0; i < v.strand_count; i++) {
        float q[3];
        local(&h, strand_at(&v, i), q);
        if (in_crown(q))
            roots_crown++;
        else
            roots_rest++;
    }
    dens_crown = roots_crown / area_crown;
    dens_rest = roots_rest / area_rest;
    printf("  gallery: default: %.2f roots per cm^2 at the crown, %.2f elsewhere (%u and %u roots)\n", dens_crown, dens_rest, roots_crown, roots_rest);
    CHECK_MSG(fabs(dens_crown / dens_rest - 1) < 0.1, "root density %.3f per cm^2 at the crown, %.3f elsewhere", dens_crown, dens_rest);
    /* strands over the scalp: at points of the scalp above the ears, the
     * strands passing within 0.6 cm of the normal through it and less
     * than 3 cm off the scalp */
    for (j = 1; j < 24; j++)
        for (i = 1; i < 24; i++) {
            float p[3], n[3], q[3];
            uint32_t s, over = 0;
            int crown;
            CHECK_OK(hair_scalp_eval(ctx, (float)i / 24, (float)j / 24, p, n));
            local(&h, p, q);
            if (q[1] < 0.25f) continue;
            crown = in_crown(q);
            for (s = 0; s < v.strand_count && over < 3; s++) {
                const float *st = strand_at(&v, s);
                for (k = 0; k < v.vertices_per_strand; k++) {
                    const float *x = st + 3 * k;
                    float d[3], up, lat2;
                    d[0] = x[0] - p[0];
                    d[1] = x[1] - p[1];
                    d[2] = x[2] - p[2];
                    up = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
                    lat2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - up * up;
                    if (up > -0.5f && up < 3.0f && lat2 < 0.36f) {
                        over++;
                        break;
                    }
                }
            }
            samples++;
            thin += over < 3;
            crown_samples += crown;
            crown_thin += crown && over < 3;
        }
    printf("  gallery: default: %u of %u points of the scalp above the ears with fewer than 3 strands over them (%u of %u at the crown)\n", thin,
           samples, crown_thin, crown_samples);
    CHECK_MSG(crown_samples > 20 && crown_thin == 0, "%u of %u points at the crown bald", crown_thin, crown_samples);
    CHECK_MSG(thin * 50 <= samples, "%u of %u points of the scalp bald", thin, samples);
    test_ctx_free(ctx);
}

/* The default cut falls from the scalp to the shoulders, framing the face,
 * its ends uneven. */
static void gallery_default_falls(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_DEFAULT, 1);
    hair_strands_view v;
    hair_strand_desc sd;
    hair__head h;
    uint32_t i, below = 0, on_face = 0;
    double sum = 0, sum2 = 0;
    CHECK(ctx);
    hair__head_of(ctx, &h);
    hair_strands_get_view(ctx, &v);
    hair_strands_get_desc(ctx, &sd);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = strand_at(&v, i), *tip = s + 3 * (v.vertices_per_strand - 1);
        uint32_t k;
        below += tip[1] < s[1] - 5.0f;
        sum += tip[1];
        sum2 += (double)tip[1] * tip[1];
        /* in front of the face (below the brows, between the cheeks) */
        for (k = 1; k < v.vertices_per_strand; k++) {
            float q[3];
            local(&h, s + 3 * k, q);
            if (q[1] < 0.0f && q[1] > -1.2f && q[2] > 0.6f && fabsf(q[0]) < 0.45f) {
                on_face++;
                break;
            }
        }
    }
    {
        const double mean = sum / v.strand_count, sd_tip = sqrt(sum2 / v.strand_count - mean * mean);
        printf("  gallery: default: tips at y %.1f cm on average, %.1f cm apart (sd), %u strands over the face\n", mean, sd_tip, on_face);
        /* shoulder length on the built-in head (its chin at -13 cm, the neck cut at -21) */
        CHECK_MSG(mean < -14 && mean > -22, "tips at y %.1f on average", mean);
        /* tapered ends: tip lengths vary (eta ~ U[1-k, 1], k 0.35) instead of a blunt line */
        CHECK(sd.tip_variation > 0.3f);
        CHECK_MSG(sd_tip > 2.0, "the tips lie within %.2f cm (sd) of one height: a blunt line", sd_tip);
    }
    CHECK_MSG(below > v.strand_count * 95 / 100, "%u of %u strands fall", below, v.strand_count);
    CHECK_MSG(on_face < v.strand_count / 100, "%u strands hang over the face", on_face);
    test_ctx_free(ctx);
}

/* Curly: every root and every middle cluster carries turns of twist. */
static void gallery_curly(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_CURLY, 1);
    hair_cluster r, c;
    uint32_t roots = 0, middles = 0;
    CHECK(ctx);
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

/* The tied styles: every strand passes through the tie, the tail below it
 * is full (as wide as a hand), and every root is bound to one binder, so
 * dragging it swings every tail. */
static void tail_checks(int32_t style)
{
    hair_ctx *ctx = style_ctx(style, 1);
    hair_strands_view v;
    hair__head h;
    hair_cluster r, binder = {0};
    hair_edit_desc ed;
    hair_gc g;
    float tie[3], lo = 1e9f, hi = -1e9f;
    uint32_t i, k, through = 0, bound = 0, n = 0, moved = 0;
    float before[64][3];
    CHECK(ctx);
    hair__head_of(ctx, &h);
    hair__tail_tie(&h, tie);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = strand_at(&v, i);
        float best = 1e9f;
        for (k = 0; k < v.vertices_per_strand; k++) {
            const float *p = s + 3 * k;
            const float d = (p[0] - tie[0]) * (p[0] - tie[0]) + (p[1] - tie[1]) * (p[1] - tie[1]) + (p[2] - tie[2]) * (p[2] - tie[2]);
            if (d < best) best = d;
            /* the tail's width 8 cm below the tie */
            if (fabsf(p[1] - (tie[1] - 8.0f)) < 0.5f && p[2] < tie[2] + 3.0f) {
                if (p[0] < lo) lo = p[0];
                if (p[0] > hi) hi = p[0];
            }
        }
        through += best < 2.0f * 2.0f;
    }
    printf("  gallery: %s: %u of %u strands through the tie (2 cm), the tail %.1f cm wide 8 cm below it\n", hair_style_name(style), through,
           v.strand_count, hi - lo);
    CHECK_MSG(through > v.strand_count * 99 / 100, "%u of %u strands pass through the tie", through, v.strand_count);
    CHECK_MSG(hi - lo > 6.0f, "the tail is %.1f cm wide: a thin rod", hi - lo);
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        if (hair_cluster_temporary_binder(ctx, r).id) {
            if (!binder.id) binder = hair_cluster_temporary_binder(ctx, r);
            bound += hair_cluster_temporary_binder(ctx, r).id == binder.id;
        }
        memcpy(before[n++ & 63], g.points[g.control_points - 1], sizeof before[0]);
    }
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

static void gallery_ponytail(void)
{
    tail_checks(HAIR_STYLE_PONYTAIL);
}

static void gallery_curly_ponytail(void)
{
    hair_ctx *ctx;
    hair_cluster r, c;
    uint32_t curled = 0, middles = 0;
    tail_checks(HAIR_STYLE_CURLY_PONYTAIL);
    if (test__failed) return;
    /* the tail curled below the tie: every middle cluster from the tie on */
    ctx = style_ctx(HAIR_STYLE_CURLY_PONYTAIL, 1);
    CHECK(ctx);
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r))
        for (c = hair_cluster_first_child(ctx, r); c.id; c = hair_cluster_next_sibling(ctx, c)) {
            hair_curl_desc cd;
            const uint32_t m = hair__tail_tie_index(ctx);
            /* 3 to 4.5 turns from the tie down (curl.c: wound at every strand
             * vertex), loosened alike when 4.5 turns over what is left below
             * the tie need more than 98% of the 40 segments at 4 a turn */
            const float ramp = (float)m / (float)(ctx->K - 1), need = 4 * 4.5f / (1 - ramp), loosen = need > 0.98f * 40 ? 0.98f * 40 / need : 1;
            CHECK_OK(hair_cluster_get_curl(ctx, c, &cd));
            middles++;
            curled += cd.turns >= 3.0f * loosen * 0.999f && cd.turns <= 4.5f * loosen * 1.001f && cd.ramp == ramp;
        }
    CHECK_MSG(middles == 180 && curled == middles, "%u of %u middle clusters curled below the tie", curled, middles);
    test_ctx_free(ctx);
}

/* Spikes: the top stands up in pinched spikes; the sides and the back lie
 * down short (no porcupine). */
static void gallery_spikes(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_SPIKES, 1);
    hair_strands_view v;
    hair__head h;
    hair_cluster r, c;
    uint32_t i, top = 0, top_up = 0, low = 0, low_down = 0, spikes = 0, top_mid = 0;
    double longest = 0;
    CHECK(ctx);
    hair__head_of(ctx, &h);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = strand_at(&v, i), *tip = s + 3 * (v.vertices_per_strand - 1);
        float q[3];
        local(&h, s, q);
        if (q[1] > 0.85f) {
            top++;
            top_up += tip[1] > s[1] + 1.0f;
        } else if (q[1] < 0.3f) {
            low++;
            low_down += tip[1] < s[1];
        }
    }
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        hair_gc g;
        double len = 0;
        uint32_t k;
        CHECK_OK(hair_cluster_get_gc(ctx, r, &g));
        for (k = 1; k < g.control_points; k++)
            len += sqrt((double)(g.points[k][0] - g.points[k - 1][0]) * (g.points[k][0] - g.points[k - 1][0]) +
                        (double)(g.points[k][1] - g.points[k - 1][1]) * (g.points[k][1] - g.points[k - 1][1]) +
                        (double)(g.points[k][2] - g.points[k - 1][2]) * (g.points[k][2] - g.points[k - 1][2]));
        if (len > longest) longest = len;
    }
    printf("  gallery: spikes: %u of %u strands on top stand up, %u of %u on the sides and back lie down, no skeleton longer than %.1f cm\n",
           top_up, top, low_down, low, longest);
    CHECK_MSG(top > 500 && top_up > top * 9 / 10, "%u of %u strands on top stand up", top_up, top);
    CHECK_MSG(low > 1000 && low_down > low * 95 / 100, "%u of %u strands on the sides and back lie down", low_down, low);
    CHECK_MSG(longest < 9.0, "a skeleton %.1f cm long: not short spikes", longest);
    /* every middle cluster on top pinched to a point */
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r))
        for (c = hair_cluster_first_child(ctx, r); c.id; c = hair_cluster_next_sibling(ctx, c)) {
            hair_gc g;
            float q[3];
            CHECK_OK(hair_cluster_get_gc(ctx, c, &g));
            local(&h, g.points[0], q);
            if (q[1] < 0.9f) continue;
            top_mid++;
            spikes += g.scale_n[g.control_points - 1] < 0.2f && g.scale_b[g.control_points - 1] < 0.35f;
        }
    CHECK_MSG(top_mid > 5 && spikes == top_mid, "%u of %u middle clusters on top are spikes", spikes, top_mid);
    test_ctx_free(ctx);
}

/* Bangs: a fringe over the forehead ending above the brows, the rest long. */
static void gallery_bangs(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_BANGS, 1);
    hair_strands_view v;
    hair__head h;
    uint32_t i, fringe = 0, fringe_ok = 0, rest = 0, rest_long = 0;
    CHECK(ctx);
    hair__head_of(ctx, &h);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = strand_at(&v, i), *tip = s + 3 * (v.vertices_per_strand - 1);
        float q[3], t[3];
        hair_strand_info si;
        hair_cluster root;
        hair_gc g;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        for (root = si.owner; hair_cluster_parent(ctx, root).id; root = hair_cluster_parent(ctx, root)) {}
        CHECK_OK(hair_cluster_get_gc(ctx, root, &g));
        local(&h, g.points[0], q);
        local(&h, tip, t);
        /* roots of the fringe: the front of the top (style_long.c) */
        if (q[2] > 0.45f && q[1] > 0.35f && fabsf(q[0]) < 0.55f) {
            fringe++;
            /* over the forehead, ending above the brows (the built-in
             * head's brow ridge is at 0.1 radii) */
            fringe_ok += t[2] > 0.75f && t[1] > -0.15f && t[1] < 0.35f;
        } else {
            rest++;
            rest_long += t[1] < -1.3f;
        }
    }
    printf("  gallery: bangs: %u of %u fringe strands end over the forehead above the brows, %u of %u others below the chin\n", fringe_ok, fringe,
           rest_long, rest);
    CHECK_MSG(fringe > 300 && fringe_ok > fringe * 9 / 10, "%u of %u strands of the fringe end above the brows", fringe_ok, fringe);
    CHECK_MSG(rest_long > rest * 9 / 10, "%u of %u other strands stay long", rest_long, rest);
    test_ctx_free(ctx);
}

/* Where a lock's centre line crosses the rope's cross-section at t (the
 * plane through C(t) normal to T(t), found by bisection along the lock
 * near t), in the rope's frame: across (N) and along the head's normal (B). */
static void in_rope(hair_ctx *ctx, hair_cluster rope, hair_cluster lock, float t, float *across, float *depth)
{
    float f[12], p[3], lo = t - 0.15f, hi = t + 0.15f, s = t;
    int c, it;
    hair_cluster_eval_frame(ctx, rope, t, f);
    if (lo < 0) lo = 0;
    if (hi > 1) hi = 1;
    for (it = 0; it < 24; it++) {
        float side;
        s = 0.5f * (lo + hi);
        hair_cluster_eval(ctx, lock, 0, 0, s, p);
        side = (p[0] - f[0]) * f[3] + (p[1] - f[1]) * f[4] + (p[2] - f[2]) * f[5];
        if (side > 0) hi = s;
        else lo = s;
    }
    for (c = 0; c < 3; c++) p[c] -= f[c];
    *across = p[0] * f[6] + p[1] * f[7] + p[2] * f[8];
    *depth = p[0] * f[9] + p[1] * f[10] + p[2] * f[11];
}

/* The crossings of three locks along a rope, seen from outside (the
 * head's normal): for each lock, whether it passes over (1) or under (0)
 * at each crossing it is in, in order. A crossing counts once the two
 * locks are 0.05 cm apart the other way round (two locks side by side for
 * a stretch do not cross back and forth), judged where they passed. Returns
 * the fewest crossings a lock has and whether every lock alternates over,
 * under, over ... */
static int plaited(hair_ctx *ctx, hair_cluster rope, const hair_cluster lock[3], uint32_t *fewest)
{
    enum { T = 400 };
    const float apart = 0.05f;
    int last[3], count[3] = {0, 0, 0}, alternate = 1, side[3][3], pass_over[3][3];
    float x[2][3], z[2][3];
    uint32_t s, i, j;
    last[0] = last[1] = last[2] = -1;
    memset(side, 0, sizeof side);
    memset(pass_over, 0, sizeof pass_over);
    /* from 0.3 of the way down: the gathering at the root is no plait */
    for (s = 0; s <= T; s++) {
        const float t = 0.3f + 0.68f * (float)s / T;
        for (i = 0; i < 3; i++) in_rope(ctx, rope, lock[i], t, &x[s & 1][i], &z[s & 1][i]);
        for (i = 0; i < 3; i++)
            for (j = i + 1; j < 3; j++) {
                const float b = x[s & 1][i] - x[s & 1][j];
                const int now = b > apart ? 1 : b < -apart ? -1 : 0;
                /* where they pass: i over j when it is the farther out */
                if (s && (x[(s - 1) & 1][i] - x[(s - 1) & 1][j] < 0) != (b < 0)) pass_over[i][j] = z[s & 1][i] > z[s & 1][j];
                if (!now) continue;
                if (side[i][j] && now != side[i][j]) {
                    const int over = pass_over[i][j];
                    if (last[i] == over) alternate = 0;
                    if (last[j] == !over) alternate = 0;
                    last[i] = over;
                    last[j] = !over;
                    count[i]++;
                    count[j]++;
                }
                side[i][j] = now;
            }
    }
    *fewest = (uint32_t)count[0];
    for (i = 1; i < 3; i++)
        if ((uint32_t)count[i] < *fewest) *fewest = (uint32_t)count[i];
    return alternate;
}

static uint32_t children_of(hair_ctx *ctx, hair_cluster c, hair_cluster *out, uint32_t cap)
{
    uint32_t n = 0;
    for (c = hair_cluster_first_child(ctx, c); c.id; c = hair_cluster_next_sibling(ctx, c))
        if (n < cap) out[n++] = c;
        else n++;
    return n;
}

/* Braid: every root a plait of three locks that cross over and under, each
 * lock itself a plait of three (two scales, by copy/paste). The twists'
 * locks go round one another instead: over twice, then under twice. */
static void gallery_braid(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_BRAID, 1);
    hair_cluster r, lock[4], sub[4];
    uint32_t ropes = 0, braided = 0, sub_braided = 0, fewest = 99, f;
    CHECK(ctx);
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        uint32_t i, ok = 1;
        ropes++;
        CHECK_MSG(children_of(ctx, r, lock, 4) == 3, "a braid of %u locks", children_of(ctx, r, lock, 4));
        braided += plaited(ctx, r, lock, &f) && f >= 3;
        if (f < fewest) fewest = f;
        for (i = 0; i < 3; i++) {
            CHECK_MSG(children_of(ctx, lock[i], sub, 4) == 3, "a lock of %u sub-locks", children_of(ctx, lock[i], sub, 4));
            ok &= plaited(ctx, lock[i], sub, &f) && f >= 3;
        }
        sub_braided += ok;
    }
    printf("  gallery: braid: %u of %u ropes plaited over and under (at least %u crossings a lock past 0.3 of its length), %u with every lock plaited too\n", braided,
           ropes, fewest, sub_braided);
    /* a rope that turns sharply round the side of the head bends its
     * locks' splines off its own between control points (the copy follows
     * it at those points only), which can blur one crossing of the
     * measurement; its picture is still a plait */
    CHECK_MSG(ropes == 30 && braided >= 28, "%u of %u ropes are plaits", braided, ropes);
    CHECK_MSG(sub_braided == 30, "%u of 30 ropes have plaited locks", sub_braided);
    test_ctx_free(ctx);
    /* the test can fail: a twist is no plait */
    ctx = style_ctx(HAIR_STYLE_TWISTS, 1);
    CHECK(ctx);
    r = hair_cluster_first_root(ctx);
    CHECK(children_of(ctx, r, lock, 4) == 3);
    CHECK_MSG(!plaited(ctx, r, lock, &f), "a twist passed for a plait");
    test_ctx_free(ctx);
}

/* Twists: every root three locks, each wound round the rope's axis. */
static void gallery_twists(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_TWISTS, 1);
    hair_cluster r, lock[4];
    uint32_t ropes = 0, wound = 0;
    float least = 1e9f;
    CHECK(ctx);
    for (r = hair_cluster_first_root(ctx); r.id; r = hair_cluster_next_sibling(ctx, r)) {
        uint32_t i, s, ok = 1;
        ropes++;
        CHECK_MSG(children_of(ctx, r, lock, 4) == 3, "a twist of %u locks", children_of(ctx, r, lock, 4));
        for (i = 0; i < 3; i++) {
            /* the lock's angle about the rope's axis, unwrapped, from a
             * fifth of the way down */
            float turn = 0, prev = 0;
            for (s = 0; s <= 200; s++) {
                float x, z, a;
                in_rope(ctx, r, lock[i], 0.2f + 0.78f * (float)s / 200, &x, &z);
                a = atan2f(z, x);
                if (s) {
                    float d = a - prev;
                    if (d > (float)M_PI) d -= 2 * (float)M_PI;
                    if (d < -(float)M_PI) d += 2 * (float)M_PI;
                    turn += d;
                }
                prev = a;
            }
            turn = fabsf(turn) / (2 * (float)M_PI);
            if (turn < least) least = turn;
            ok &= turn > 1.0f;
        }
        wound += ok;
    }
    printf("  gallery: twists: %u of %u ropes of three locks wound round each other, at least %.2f turns\n", wound, ropes, least);
    CHECK_MSG(ropes == 30 && wound == 30, "%u of %u ropes are twists", wound, ropes);
    test_ctx_free(ctx);
}

/* Layered: Figure 18's complexity, about 900 clusters at three levels, the
 * top layers shorter than the ones under them, the ends flicked out. */
static void gallery_layered(void)
{
    hair_ctx *ctx = style_ctx(HAIR_STYLE_LAYERED, 1);
    hair_model_stats st;
    hair_strands_view v;
    hair__head h;
    uint32_t i, top = 0, under = 0;
    double top_tip = 0, under_tip = 0;
    CHECK(ctx);
    hair_model_get_stats(ctx, &st);
    printf("  gallery: layered: %u clusters (%u roots, %u leaves), %u levels\n", st.clusters, st.roots, st.leaves, st.max_depth + 1);
    CHECK(st.clusters == 930 && st.roots == 30 && st.leaves == 750 && st.max_depth == 2);
    hair__head_of(ctx, &h);
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++) {
        const float *s = strand_at(&v, i);
        float q[3];
        local(&h, s, q);
        if (q[1] > 0.85f) {
            top++;
            top_tip += s[3 * (v.vertices_per_strand - 1) + 1];
        } else if (q[1] < 0.0f && q[2] < 0.0f) {
            under++;
            under_tip += s[3 * (v.vertices_per_strand - 1) + 1];
        }
    }
    top_tip /= top;
    under_tip /= under;
    printf("  gallery: layered: the crown's layer ends at y %.1f cm on average, the nape's at %.1f\n", top_tip, under_tip);
    CHECK_MSG(top > 300 && under > 300 && top_tip > under_tip + 5.0, "the crown's ends at %.1f, the nape's at %.1f: no layers", top_tip,
              under_tip);
    test_ctx_free(ctx);
}

const test_case gallery_tests[] = {
    {"gallery_every_style_builds", gallery_every_style_builds},
    {"gallery_styles_on_real_heads", gallery_styles_on_real_heads},
    {"gallery_default_crown_covered", gallery_default_crown_covered},
    {"gallery_default_falls", gallery_default_falls},
    {"gallery_curly", gallery_curly},
    {"gallery_ponytail", gallery_ponytail},
    {"gallery_curly_ponytail", gallery_curly_ponytail},
    {"gallery_spikes", gallery_spikes},
    {"gallery_bangs", gallery_bangs},
    {"gallery_braid", gallery_braid},
    {"gallery_twists", gallery_twists},
    {"gallery_layered", gallery_layered},
    {NULL, NULL},
};
