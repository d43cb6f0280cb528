/* Rendering passes (§6): Kajiya-Kay shading, opacity shadow maps,
 * visibility ordering, level of detail, the software preview. */
#include "test.h"
#include "render_pictures.h"

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

/* The Kajiya-Kay terms of one light at one vertex, in double precision:
 * sin(T,L), and the specular base sin(T,L) sin(T,E) - (T.L)(T.E). */
static void kk_terms(const double T[3], const double L[3], const double E[3], double *sl, double *spec)
{
    double tl = T[0] * L[0] + T[1] * L[1] + T[2] * L[2], te = T[0] * E[0] + T[1] * E[1] + T[2] * E[2];
    double se = sqrt(fmax(0, 1 - te * te));
    *sl = sqrt(fmax(0, 1 - tl * tl));
    *spec = fmax(0, *sl * se - tl * te);
}

/* The shading equals the closed form computed here in double precision,
 * with two coloured lights, each with its own transmittance. */
static void render_shade_closed_form(void)
{
    hair_ctx *ctx = test_ctx_example_sized(1, 2000, 20);
    hair_shade_desc sd;
    hair_strands_view v;
    float *rgb, *tr0, *tr1;
    size_t nv, i;
    double worst = 0;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    rgb = malloc(sizeof(float) * 3 * nv);
    tr0 = malloc(sizeof(float) * nv);
    tr1 = malloc(sizeof(float) * nv);
    CHECK(rgb && tr0 && tr1);
    for (i = 0; i < nv; i++) {
        tr0[i] = (float)(i % 7) / 6.0f;
        tr1[i] = (float)(i % 5) / 4.0f;
    }
    hair_shade_desc_init(&sd);
    sd.shininess = 13;
    sd.light_count = 2;
    sd.lights[0].transmittance = tr0;
    sd.lights[1].dir[0] = -0.7f;
    sd.lights[1].dir[1] = 0.1f;
    sd.lights[1].dir[2] = 0.4f;
    sd.lights[1].color[0] = 0.2f;
    sd.lights[1].color[1] = 0.3f;
    sd.lights[1].color[2] = 0.5f;
    sd.lights[1].transmittance = tr1;
    CHECK_OK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)));
    for (i = 0; i < nv; i += 37) {
        size_t s = i / v.vertices_per_strand, j = i % v.vertices_per_strand, vps = v.vertices_per_strand;
        const float *p = v.positions + 3 * s * vps;
        size_t ja = j ? j - 1 : 0, jb = j + 1 < vps ? j + 1 : j;
        double T[3], E[3], L[2][3], sl[2], spec[2], want[3];
        int c, k;
        for (c = 0; c < 3; c++) {
            T[c] = (double)p[3 * jb + c] - p[3 * ja + c];
            E[c] = (double)sd.eye[c] - p[3 * j + c];
            for (k = 0; k < 2; k++) L[k][c] = sd.lights[k].dir[c];
        }
        unit(T); unit(E); unit(L[0]); unit(L[1]);
        for (k = 0; k < 2; k++) kk_terms(T, L[k], E, &sl[k], &spec[k]);
        for (c = 0; c < 3; c++) {
            want[c] = sd.base_color[c] * sd.ambient;
            for (k = 0; k < 2; k++) {
                double s_k = (k ? tr1 : tr0)[i];
                want[c] += sd.lights[k].color[c] * s_k * (sd.base_color[c] * sd.diffuse * sl[k] + sd.specular * pow(spec[k], 13));
            }
            if (fabs(want[c] - rgb[3 * i + c]) > worst) worst = fabs(want[c] - rgb[3 * i + c]);
        }
    }
    CHECK_MSG(worst < 1e-4, "shading differs from the closed form by %.3g", worst);
    /* bad lights are refused */
    sd.light_count = 0;
    CHECK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)) == HAIR_E_ARGUMENT);
    sd.light_count = HAIR_MAX_LIGHTS + 1;
    CHECK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)) == HAIR_E_ARGUMENT);
    sd.light_count = 2;
    sd.lights[1].color[1] = -0.1f;
    CHECK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)) == HAIR_E_ARGUMENT);
    sd.lights[1].color[1] = 0.3f;
    sd.lights[1].dir[0] = sd.lights[1].dir[1] = sd.lights[1].dir[2] = 0;
    CHECK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)) == HAIR_E_ARGUMENT);
    free(rgb);
    free(tr0);
    free(tr1);
}

/* A slab of straight strands (defined below): up from a flat scalp at y = 0
 * (normal +y), or down from one at y = 10 (normal -y). */
static hair_ctx *slab_dir(int down, uint32_t count, uint32_t segments, float tip_variation);

/* The specular term of every vertex of a slab lit from L and seen from
 * far along E (the eye 10^4 cm away): the colour with Ks = 1, p = `p`
 * minus the colour with Ks = 0, under a white light, over the vertices
 * where the strands are straight, 4 cm and more from the roots (a root
 * lies on the scalp, eq. 5, and its strand bends into the cylinder over
 * the first 3 cm). Its spread over them (E varies by 10^-3 rad over the
 * slab) goes to *spread. */
static double slab_specular(hair_ctx *ctx, const double L[3], const double E[3], uint32_t p, double *spread)
{
    hair_shade_desc sd;
    hair_strands_view v;
    float *a, *b;
    size_t n, i, m = 0;
    double lo = 1e30, hi = -1e30, sum = 0;
    int c;
    hair_strands_get_view(ctx, &v);
    n = (size_t)v.strand_count * v.vertices_per_strand;
    a = malloc(sizeof(float) * 3 * n);
    b = malloc(sizeof(float) * 3 * n);
    if (!a || !b) return -1;
    hair_shade_desc_init(&sd);
    for (c = 0; c < 3; c++) {
        sd.eye[c] = (float)((c == 1 ? 5.0 : 0.0) + 1e4 * E[c]);
        sd.lights[0].dir[c] = (float)L[c];
    }
    sd.shininess = p;
    sd.specular = 1.0f;
    if (hair_shade(ctx, &sd, a, (uint32_t)(3 * n))) return -1;
    sd.specular = 0.0f;
    if (hair_shade(ctx, &sd, b, (uint32_t)(3 * n))) return -1;
    for (i = 0; i < n; i++) {
        double sp = (double)a[3 * i] - b[3 * i];
        if (5 * (i % v.vertices_per_strand) < 2 * (v.vertices_per_strand - 1)) continue; /* the bend from the root into the cylinder */
        if (sp < lo) lo = sp;
        if (sp > hi) hi = sp;
        sum += sp;
        m++;
    }
    free(a);
    free(b);
    *spread = hi - lo;
    return sum / (double)m;
}

/* The highlight is on the mirror cone, checked against values worked out
 * by hand for strands along y (T = (0, +-1, 0)), p = 1 unless said:
 *  - T at 45 degrees to L = (0, 1, 1)/sqrt 2: on the mirror direction
 *    E = (0, -1, 1)/sqrt 2, sin sin - cos cos = 1/2 + 1/2 = 1; at E = L,
 *    1/2 - 1/2 = 0 (the old sum gave 1 there, for every tangent);
 *    anywhere else on the cone, E = (1, -1, 0)/sqrt 2: 1 again.
 *  - T at 60 degrees to L = (0, 1/2, sqrt 3/2): at E = L, 3/4 - 1/4 = 1/2;
 *    with p = 8, 1/256; on the mirror E = (0, -1/2, sqrt 3/2): 1.
 *  - T at 90 degrees to L = (0, 0, 1): the cone is the plane across T, so
 *    E = (1, 0, 0) gives 1 and E = L gives 1 too (a strand across the
 *    light glints straight back); E = (0, 1, 1)/sqrt 2, 45 degrees off the
 *    cone: 1 x 1/sqrt 2 - 0 = 0.7071.
 *  - Flipping T (strands hanging down instead of standing up) changes none
 *    of these. */
static void render_shade_mirror_cone(void)
{
    const double r2 = sqrt(0.5), r3 = sqrt(3.0) / 2;
    const struct {
        double L[3], E[3];
        uint32_t p;
        double want;
    } cases[] = {
        {{0, r2, r2}, {0, -r2, r2}, 1, 1.0},        {{0, r2, r2}, {0, r2, r2}, 1, 0.0},
        {{0, r2, r2}, {r2, -r2, 0}, 1, 1.0},        {{0, 0.5, r3}, {0, 0.5, r3}, 1, 0.5},
        {{0, 0.5, r3}, {0, 0.5, r3}, 8, 1.0 / 256}, {{0, 0.5, r3}, {0, -0.5, r3}, 1, 1.0},
        {{0, 0, 1}, {1, 0, 0}, 1, 1.0},             {{0, 0, 1}, {0, 0, 1}, 1, 1.0},
        {{0, 0, 1}, {0, r2, r2}, 1, 0.70710678},
    };
    int down, k;
    for (down = 0; down < 2; down++) {
        hair_ctx *ctx = slab_dir(down, 400, 20, 0);
        CHECK_MSG(ctx, "slab (down = %d) did not build", down);
        for (k = 0; k < (int)(sizeof cases / sizeof cases[0]); k++) {
            double spread = 1, got = slab_specular(ctx, cases[k].L, cases[k].E, cases[k].p, &spread);
            CHECK_MSG(fabs(got - cases[k].want) < 3e-3 && spread < 6e-3,
                      "%s strands, case %d: specular %.5f (spread %.2g), by hand %.5f", down ? "hanging" : "standing", k, got, spread,
                      cases[k].want);
        }
        test_ctx_free(ctx);
    }
}

/* Cluster colours are inherited; a colour map overrides them. */
static void render_shade_colors(void)
{
    hair_ctx *ctx = test_ctx_example_sized(2, 2000, 10);
    hair_shade_desc sd;
    hair_strands_view v;
    hair_strand_info info;
    hair_cluster root;
    float red[3] = {1, 0, 0}, got[3], *rgb, map[2 * 2 * 3];
    uint32_t i, n;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    n = 3 * v.strand_count * v.vertices_per_strand;
    rgb = malloc(sizeof(float) * n);
    CHECK(rgb);
    CHECK_OK(hair_strand_get_info(ctx, 0, &info));
    root = info.owner;
    while (hair_cluster_parent(ctx, root).id) root = hair_cluster_parent(ctx, root);
    CHECK(hair_cluster_get_color(ctx, info.owner, got) == HAIR_E_NOT_FOUND);
    CHECK_OK(hair_cluster_set_color(ctx, root, red));
    CHECK_OK(hair_cluster_get_color(ctx, info.owner, got));
    CHECK(got[0] == 1 && got[1] == 0);
    hair_shade_desc_init(&sd);
    sd.specular = 0;
    CHECK_OK(hair_shade(ctx, &sd, rgb, n));
    CHECK(rgb[1] == 0 && rgb[2] == 0 && rgb[0] > 0); /* strand 0 is red */
    for (i = 0; i < 12; i++) map[i] = (i % 3 == 2) ? 1.0f : 0.0f; /* all blue */
    sd.color_map = map;
    sd.color_map_width = sd.color_map_height = 2;
    CHECK_OK(hair_shade(ctx, &sd, rgb, n));
    CHECK(rgb[0] == 0 && rgb[1] == 0 && rgb[2] > 0);
    CHECK(hair_shade(ctx, &sd, rgb, n - 1) == HAIR_E_CAPACITY);
    CHECK_OK(hair_undo(ctx)); /* the colour was one undo step */
    CHECK(hair_cluster_get_color(ctx, info.owner, got) == HAIR_E_NOT_FOUND);
    free(rgb);
}

/* A context with a flat 12 x 12 cm scalp in the xz-plane (normal +y), one
 * root cluster of 10 cm with the given contour, and count straight strands
 * of `segments` (no tip variation), updated. */
static hair_ctx *flat(float center_u, float center_v, float radius, uint32_t count, uint32_t segments)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_strand_desc sd;
    if (!ctx || test_flat_scalp(ctx, 0.0f, 0) != HAIR_OK) return NULL;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = center_u;
    rd.contour.center[1] = center_v;
    rd.contour.radius = radius;
    rd.length = 10.0f;
    rd.flags = HAIR_ROOT_STRAIGHT; /* a straight tube up from the flat scalp */
    if (hair_cluster_create_root(ctx, &rd, NULL) != HAIR_OK) return NULL;
    hair_strand_desc_init(&sd);
    sd.count = count;
    sd.segments = segments;
    sd.tip_variation = 0;
    if (hair_strands_configure(ctx, &sd) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* A slab of vertical strands over a 12 x 12 cm flat scalp: up from y = 0
 * (normal +y), or down from y = 10 (normal -y), 10 cm long; a cylinder of
 * the root's cross-section, so the strands are straight beyond their
 * roots. */
static hair_ctx *slab_dir(int down, uint32_t count, uint32_t segments, float tip_variation)
{
    hair_ctx *ctx = test_ctx_new(NULL);
    hair_root_desc rd;
    hair_strand_desc sd;
    hair_cluster root;
    hair_gc gc;
    uint32_t k;
    if (!ctx || test_flat_scalp(ctx, down ? 10.0f : 0.0f, down) != HAIR_OK) return NULL;
    hair_root_desc_init(&rd);
    rd.contour.radius = 1.0f; /* covers the scalp */
    rd.length = 10.0f;
    rd.flags = HAIR_ROOT_STRAIGHT; /* appendix A's line along the normal, not hung under gravity */
    if (hair_cluster_create_root(ctx, &rd, &root) != HAIR_OK) return NULL;
    /* a cylinder: the root's cross-section all along, so strands are straight */
    hair_gc_init(&gc);
    if (hair_cluster_get_gc(ctx, root, &gc) != HAIR_OK) return NULL;
    for (k = 1; k < gc.control_points; k++) {
        gc.radius[k] = gc.radius[0];
        memcpy(gc.offsets[k], gc.offsets[0], sizeof gc.offsets[k]);
        gc.scale_n[k] = gc.scale_n[0];
        gc.scale_b[k] = gc.scale_b[0];
        gc.twist[k] = gc.twist[0];
    }
    if (hair_cluster_set_gc(ctx, root, &gc) != HAIR_OK) return NULL;
    hair_strand_desc_init(&sd);
    sd.count = count;
    sd.segments = segments;
    sd.tip_variation = tip_variation;
    if (hair_strands_configure(ctx, &sd) != HAIR_OK || hair_update(ctx) != HAIR_OK) return NULL;
    return ctx;
}

/* A dense slab: 8000 strands of 20 segments, the contour covering the scalp. */
static hair_ctx *slab(void)
{
    return flat(0.5f, 0.5f, 1.0f, 8000, 20);
}

/* A dense slab of straight vertical strands lit from above: opacity grows
 * with depth, and matches a brute-force sum over the strand in front. */
static void render_shadow_slab(void)
{
    hair_ctx *ctx = slab();
    hair_shadow_desc d;
    hair_shadow *sh;
    hair_strands_view v;
    const float light[3] = {0, 1, 0};
    void *mem;
    double prev = -1, worst = 0, slice = 0;
    int k, deep;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    for (deep = 0; deep < 2; deep++) {
        hair_shadow_desc_init(&d);
        d.maps = 40;
        d.width = d.height = 64;
        d.deep = deep;
        d.layer_spacing = 0.3f;
        mem = malloc(hair_shadow_size(&d));
        CHECK(mem);
        CHECK_OK(hair_shadow_init(&d, mem, hair_shadow_size(&d), &sh));
        CHECK_OK(hair_shadow_build(sh, ctx, light, NULL));
        /* down the middle of the slab the opacity never decreases */
        prev = -1;
        for (k = 0; k <= 40; k++) {
            float p[3] = {0.1f, 10.0f - 0.25f * (float)k, 0.2f};
            float o = hair_shadow_opacity(sh, p);
            CHECK_MSG(o >= prev - 1e-6, "opacity fell from %.4g to %.4g at y = %.2f", prev, (double)o, (double)p[1]);
            prev = o;
        }
        CHECK(prev > 1.0); /* deep inside, many strands are in front */
        /* against brute force: each vertex in front adds the opacity of the
         * strand length it stands for (half of each segment beside it) with
         * the same bilinear footprint the maps use (a tent one pixel wide);
         * the maps resolve depth to a slice: 10 cm / 40 maps, or the deep
         * maps' layer spacing from the first hair (the tips at y = 10) */
        {
            const double thickness = deep ? d.layer_spacing : 10.0 / d.maps;
            float box_u = 0, pix;
            uint32_t n = v.strand_count * v.vertices_per_strand, i;
            float umin = 1e30f, umax = -1e30f;
            for (i = 0; i < n; i++) {
                if (v.positions[3 * i] < umin) umin = v.positions[3 * i];
                if (v.positions[3 * i] > umax) umax = v.positions[3 * i];
            }
            box_u = (umax - umin) * 1.04f + 2e-3f;
            pix = box_u / 63.0f;
            for (k = 1; k < 10; k++) {
                float p[3] = {0.37f, 10.0f - 1.0f * (float)k, -0.41f}, o = hair_shadow_opacity(sh, p);
                double ref = 0;
                for (i = 0; i < n; i++) {
                    const float *q = v.positions + 3 * i;
                    const uint32_t j = i % v.vertices_per_strand, last = v.vertices_per_strand - 1;
                    double du = fabs(q[0] - p[0]) / pix, dv = fabs(q[2] - p[2]) / pix, len = 0;
                    if (j > 0) len += 0.5 * sqrt(pow(q[0] - q[-3], 2) + pow(q[1] - q[-2], 2) + pow(q[2] - q[-1], 2));
                    if (j < last) len += 0.5 * sqrt(pow(q[3] - q[0], 2) + pow(q[4] - q[1], 2) + pow(q[5] - q[2], 2));
                    if (q[1] > p[1] && du < 1 && dv < 1) ref += d.opacity_per_cm * len * (1 - du) * (1 - dv);
                }
                /* one slice's worth of opacity is the resolution of the maps */
                slice = ref / (10.0 - p[1]) * thickness * 1.5;
                if (fabs(o - ref) - slice > worst) worst = fabs(o - ref) - slice;
                CHECK_MSG(fabs(o - ref) <= slice + 0.05 * ref, "%s maps, y = %.1f: maps %.4g, brute force %.4g", deep ? "deep" : "opacity",
                          (double)p[1], (double)o, ref);
            }
        }
        /* transmittance is exp(-kappa opacity) at every vertex (kappa 1),
         * darkest at the roots */
        {
            const uint32_t n = v.strand_count * v.vertices_per_strand;
            float *t = malloc(sizeof(float) * n);
            uint32_t i;
            CHECK(t);
            CHECK_OK(hair_shadow_transmittance(sh, ctx, t, n));
            for (i = 0; i < n; i += 7)
                CHECK_NEAR(t[i], exp(-(double)hair_shadow_opacity(sh, v.positions + 3 * (size_t)i)), HAIR_TRIG_EXP_MAX_ERROR + 1e-6);
            CHECK(t[0] < 1.0f && t[0] > 0.0f); /* roots are deepest */
            CHECK(t[v.vertices_per_strand - 1] > t[0]);
            free(t);
        }
        free(mem);
    }
    (void)worst;
}

/* One straight strand of 10 segments, 10 cm long, standing on the flat
 * scalp: a root contour in the middle of the scalp, where the scalp patch
 * is linear, so the root is on the line of the other vertices. */
static hair_ctx *one_strand(void)
{
    return flat(0.5f, 0.5f, 0.6f, 1, 10);
}

/* A shadow of the given kind built for ctx with the light above; *mem to free. */
static hair_shadow *shadow_above(const hair_ctx *ctx, const hair_shadow_desc *d, void **mem)
{
    const float light[3] = {0, 1, 0};
    hair_shadow *sh;
    *mem = malloc(hair_shadow_size(d));
    if (!*mem || hair_shadow_init(d, *mem, hair_shadow_size(d), &sh) != HAIR_OK || hair_shadow_build(sh, ctx, light, NULL) != HAIR_OK)
        return NULL;
    return sh;
}

/* Hand-computed opacities and transmittances, exp(-kappa sigma), of one
 * strand lit along its length, 0.1 opacity per cm, kappa = 2. Its vertices
 * are 1 cm apart, so each inner vertex stands for 1 cm of strand and
 * deposits 0.1, the root and the tip 0.5 cm each, 0.05. The vertices lie
 * on one line within 1.2e-6 cm, a thousandth of a pixel of maps as wide as
 * their 2e-3 cm margin: the splats spread by that much, so sigma is
 * hand-computed to 2e-3.
 * - Opacity maps, 10 slices over the strand's depth (and the 2% margin
 *   each side): the root lies in the last slice, behind the 9 inner
 *   vertices and the tip, so sigma = 0.95 and t = exp(-1.9); with kappa 0,
 *   t = 1.
 * - Deep opacity maps (40), layers 0.73 cm apart from the tip down: a
 *   point 3 cm below the root is 17.8 layers down, behind all 11 vertices:
 *   sigma = 1.0; the root is 10 / 0.73 = 13.70 layers down, between the map
 *   after 13 layers (the 10 vertices in front, 0.95) and the next (all 11,
 *   1.0), 0.70 of the way: sigma = 0.985; a point 2.2 cm below the tip lies
 *   between the planes 3 and 4 layers down (2.19 and 2.92 cm), which both
 *   have the tip and the 2 vertices below it in front and no other:
 *   sigma = 0.25 (layers twice as thick would give 0.15); a point above
 *   the tip sees no hair, sigma = 0.
 * In both, every vertex's t is exp(-kappa sigma) of hair_shadow_opacity. */
/* The strand of one_strand lies on one vertical line, its vertices 1 cm
 * apart; the root and the tip, then. */
static int straight_strand(const hair_strands_view *v, float root[3], float tip[3])
{
    uint32_t i;
    if (v->strand_count != 1 || v->vertices_per_strand != 11) return 0;
    memcpy(root, v->positions, 3 * sizeof(float));
    memcpy(tip, v->positions + 30, 3 * sizeof(float));
    for (i = 1; i < 11; i++)
        if (fabs(v->positions[3 * i] - root[0]) > 1e-4 || fabs(v->positions[3 * i + 2] - root[2]) > 1e-4 ||
            fabs(v->positions[3 * i + 1] - v->positions[3 * i - 2] - 1.0) > 1e-3)
            return 0;
    return 1;
}

/* The transmittance of every vertex is exp(-kappa sigma) of its opacity,
 * to the tabulated exp's error. */
static int transmittance_is_exp(const hair_shadow *sh, const hair_ctx *ctx, double kappa)
{
    hair_strands_view v;
    float t[11];
    uint32_t i;
    hair_strands_get_view(ctx, &v);
    if (hair_shadow_transmittance(sh, ctx, t, 11) != HAIR_OK) return 0;
    for (i = 0; i < 11; i++)
        if (!(fabs(t[i] - exp(-kappa * hair_shadow_opacity(sh, v.positions + 3 * i))) <= HAIR_TRIG_EXP_MAX_ERROR + 1e-6)) return 0;
    return 1;
}

static void render_transmittance_hand_computed(void)
{
    hair_ctx *ctx = one_strand();
    hair_shadow_desc d;
    hair_shadow *sh;
    hair_strands_view v;
    float t[11], root[3], tip[3];
    void *mem;
    uint32_t i;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    CHECK_MSG(straight_strand(&v, root, tip), "%u strands of %u vertices, not one straight one", v.strand_count, v.vertices_per_strand);
    hair_shadow_desc_init(&d);
    d.maps = 10;
    d.width = d.height = 3;
    d.opacity_per_cm = 0.1f;
    d.kappa = 2.0f;
    sh = shadow_above(ctx, &d, &mem);
    CHECK(sh);
    CHECK_NEAR(hair_shadow_opacity(sh, root), 0.95, 2e-3);
    CHECK_OK(hair_shadow_transmittance(sh, ctx, t, 11));
    CHECK_NEAR(t[0], exp(-1.9), 1e-3);
    CHECK(t[10] > t[0]);
    CHECK(transmittance_is_exp(sh, ctx, 2.0));
    free(mem);
    d.kappa = 0.0f; /* no extinction: nothing is in shadow */
    sh = shadow_above(ctx, &d, &mem);
    CHECK(sh);
    CHECK_OK(hair_shadow_transmittance(sh, ctx, t, 11));
    for (i = 0; i < 11; i++) CHECK(t[i] == 1.0f);
    free(mem);
}

static void render_deep_maps_hand_computed(void)
{
    hair_ctx *ctx = one_strand();
    hair_shadow_desc d;
    hair_shadow *sh;
    hair_strands_view v;
    float root[3], tip[3], below[3], above[3], mid[3];
    void *mem;
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    CHECK_MSG(straight_strand(&v, root, tip), "%u strands of %u vertices, not one straight one", v.strand_count, v.vertices_per_strand);
    memcpy(below, root, sizeof below);
    below[1] -= 3.0f;
    memcpy(above, tip, sizeof above);
    above[1] += 0.5f;
    memcpy(mid, tip, sizeof mid);
    mid[1] -= 2.2f;
    hair_shadow_desc_init(&d);
    d.deep = 1;
    d.layer_spacing = 0.73f;
    d.width = d.height = 3;
    d.opacity_per_cm = 0.1f;
    d.kappa = 2.0f;
    sh = shadow_above(ctx, &d, &mem);
    CHECK(sh);
    CHECK_NEAR(hair_shadow_opacity(sh, below), 1.0, 2e-3);
    CHECK_NEAR(hair_shadow_opacity(sh, root), 0.95 + 0.05 * (10 / 0.73 - 13), 2e-3);
    CHECK_NEAR(hair_shadow_opacity(sh, mid), 0.25, 2e-3);
    CHECK(hair_shadow_opacity(sh, above) == 0.0f);
    CHECK(transmittance_is_exp(sh, ctx, 2.0));
    free(mem);
}

/* The mean transmittance of every strand vertex of ctx under the default
 * shadow maps (40 of 200 x 200) built at a level of detail. */
static double mean_transmittance(const hair_ctx *ctx, const hair_lod *lod)
{
    hair_shadow_desc d;
    hair_shadow *sh;
    hair_strands_view v;
    const float light[3] = {0.3f, 0.8f, 0.52f};
    float *t;
    void *mem;
    double sum = 0;
    size_t i, n;
    hair_shadow_desc_init(&d);
    hair_strands_get_view(ctx, &v);
    n = (size_t)v.strand_count * v.vertices_per_strand;
    mem = malloc(hair_shadow_size(&d));
    t = malloc(sizeof(float) * n);
    if (!mem || !t || hair_shadow_init(&d, mem, hair_shadow_size(&d), &sh) || hair_shadow_build(sh, ctx, light, lod) ||
        hair_shadow_transmittance(sh, ctx, t, (uint32_t)n))
        return -1;
    for (i = 0; i < n; i++) sum += t[i];
    free(mem);
    free(t);
    return sum / (double)n;
}

/* The maps measure hair, not vertices: the same hair at 16, 40 and 64
 * segments, and at segment steps 1, 2 and 4, has the same mean
 * transmittance within 2% (a constant opacity per vertex gave 0.920,
 * 0.855 and 0.787 at 20, 40 and 64 segments); drawing half the strands
 * keeps it within 2% too (the drawn strands stand for the others). */
static void render_shadow_lod_invariant(void)
{
    const uint32_t segments[3] = {16, 40, 64}, steps[3] = {1, 2, 4};
    double m[3], lo, hi, half;
    hair_lod lod;
    int k;
    for (k = 0; k < 3; k++) {
        hair_ctx *ctx = test_ctx_example_sized(21, 4000, segments[k]);
        CHECK(ctx);
        m[k] = mean_transmittance(ctx, NULL);
        CHECK(m[k] > 0 && m[k] < 0.97); /* there is shadow to measure */
        test_ctx_free(ctx);
    }
    lo = fmin(m[0], fmin(m[1], m[2]));
    hi = fmax(m[0], fmax(m[1], m[2]));
    printf("  render: mean transmittance at 16, 40, 64 segments: %.4f %.4f %.4f (%.2f%% apart)\n", m[0], m[1], m[2], 100 * (hi / lo - 1));
    CHECK_MSG(hi / lo - 1 < 0.02, "the mean transmittance moves %.2f%% with the segment count", 100 * (hi / lo - 1));
    {
        hair_ctx *ctx = test_ctx_example_sized(21, 4000, 64);
        CHECK(ctx);
        hair_lod_init(&lod);
        for (k = 0; k < 3; k++) {
            lod.segment_step = steps[k];
            m[k] = mean_transmittance(ctx, &lod);
        }
        lo = fmin(m[0], fmin(m[1], m[2]));
        hi = fmax(m[0], fmax(m[1], m[2]));
        printf("  render: mean transmittance at segment steps 1, 2, 4: %.4f %.4f %.4f (%.2f%% apart)\n", m[0], m[1], m[2], 100 * (hi / lo - 1));
        CHECK_MSG(hi / lo - 1 < 0.02, "the mean transmittance moves %.2f%% with the segment step", 100 * (hi / lo - 1));
        lod.segment_step = 1;
        lod.max_strands = 2000;
        half = mean_transmittance(ctx, &lod);
        printf("  render: mean transmittance with half the strands drawn: %.4f (all: %.4f)\n", half, m[0]);
        CHECK_MSG(fabs(half / m[0] - 1) < 0.02, "half the strands drawn: mean transmittance %.4f, all %.4f", half, m[0]);
        test_ctx_free(ctx);
    }
}

/* Far to near exactly at bin granularity; every drawn segment once. */
static void render_order_bins(void)
{
    hair_ctx *ctx = test_ctx_example_sized(3, 3000, 16);
    hair_strands_view v;
    hair_lod lod;
    const float eye[3] = {10, 20, 80}, dir[3] = {-0.1f, -0.25f, -1};
    const uint32_t bins = 256;
    uint32_t *out, count, i, S;
    unsigned char *seen;
    void *scratch;
    double dmin = 1e30, dmax = -1e30, width, prev = 1e30;
    float du[3];
    CHECK(ctx);
    hair_strands_get_view(ctx, &v);
    S = v.vertices_per_strand - 1;
    hair_lod_init(&lod);
    scratch = malloc(hair_order_scratch_size(bins));
    CHECK(scratch);
    CHECK_OK(hair_order_segments(ctx, eye, dir, bins, &lod, NULL, 0, &count, scratch, hair_order_scratch_size(bins)));
    CHECK(count == v.strand_count * S);
    out = malloc(sizeof(uint32_t) * count);
    seen = calloc(count, 1);
    CHECK(out && seen);
    CHECK(hair_order_segments(ctx, eye, dir, bins, &lod, out, count - 1, &count, scratch, hair_order_scratch_size(bins)) == HAIR_E_CAPACITY);
    CHECK_OK(hair_order_segments(ctx, eye, dir, bins, &lod, out, count, &count, scratch, hair_order_scratch_size(bins)));
    memcpy(du, dir, sizeof du);
    {
        double l = sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]);
        du[0] = (float)(du[0] / l); du[1] = (float)(du[1] / l); du[2] = (float)(du[2] / l);
    }
    for (i = 0; i < v.strand_count * v.vertices_per_strand; i++) {
        const float *q = v.positions + 3 * i;
        double d = (q[0] - eye[0]) * du[0] + (q[1] - eye[1]) * du[1] + (q[2] - eye[2]) * du[2];
        if (d < dmin) dmin = d;
        if (d > dmax) dmax = d;
    }
    width = (dmax - dmin) / bins;
    for (i = 0; i < count; i++) {
        uint32_t s = out[i] / S, j = out[i] % S;
        const float *a = v.positions + 3 * ((size_t)s * (S + 1) + j), *b = a + 3;
        double da = (a[0] - eye[0]) * du[0] + (a[1] - eye[1]) * du[1] + (a[2] - eye[2]) * du[2];
        double db = (b[0] - eye[0]) * du[0] + (b[1] - eye[1]) * du[1] + (b[2] - eye[2]) * du[2];
        double far = da > db ? da : db;
        CHECK(out[i] < count && !seen[out[i]]);
        seen[out[i]] = 1;
        CHECK_MSG(far <= prev + width * 1.001, "segment %u is %.4g behind the previous", i, far - prev);
        if (far < prev) prev = far;
    }
    free(out);
    free(seen);
    free(scratch);
}

/* The level of detail draws a stable subset: the strands kept for n are
 * kept for 2n; segment_step divides the segments. */
static void render_lod_stable(void)
{
    hair_ctx *ctx = test_ctx_example_sized(4, 4000, 16);
    hair_lod a, b;
    const float eye[3] = {0, 0, 60}, dir[3] = {0, 0, -1};
    void *scratch = malloc(hair_order_scratch_size(64));
    uint32_t na, nb, *oa, *ob, i, j;
    CHECK(ctx && scratch);
    hair_lod_init(&a);
    a.max_strands = 1000;
    hair_lod_init(&b);
    b.max_strands = 2000;
    CHECK_OK(hair_order_segments(ctx, eye, dir, 64, &a, NULL, 0, &na, scratch, hair_order_scratch_size(64)));
    CHECK_OK(hair_order_segments(ctx, eye, dir, 64, &b, NULL, 0, &nb, scratch, hair_order_scratch_size(64)));
    CHECK(na > 0 && nb > na);
    oa = malloc(sizeof(uint32_t) * na);
    ob = malloc(sizeof(uint32_t) * nb);
    CHECK(oa && ob);
    CHECK_OK(hair_order_segments(ctx, eye, dir, 64, &a, oa, na, &na, scratch, hair_order_scratch_size(64)));
    CHECK_OK(hair_order_segments(ctx, eye, dir, 64, &b, ob, nb, &nb, scratch, hair_order_scratch_size(64)));
    for (i = 0; i < na; i += 97) { /* every segment of the smaller set is in the larger */
        int found = 0;
        for (j = 0; j < nb && !found; j++) found = ob[j] == oa[i];
        CHECK(found);
    }
    a.segment_step = 4;
    CHECK_OK(hair_order_segments(ctx, eye, dir, 64, &a, NULL, 0, &nb, scratch, hair_order_scratch_size(64)));
    CHECK(nb == na / 4);
    free(oa);
    free(ob);
    free(scratch);
}

/* The preview renderer draws the hair over the background, in front of a
 * triangle but not behind it, and identically every time. */
/* A 128 x 128 preview through hair_preview_render into a fresh raster;
 * the caller frees *mem and *scratch. */
static hair_raster *preview_128(hair_ctx *ctx, const hair_camera *cam, const hair_preview_desc *pd, void **mem, void **scratch, size_t *bytes)
{
    hair_raster *r = NULL;
    *bytes = hair_preview_scratch_size(ctx, pd);
    *mem = malloc(hair_raster_size(128, 128));
    *scratch = malloc(*bytes);
    if (!*mem || !*scratch || hair_raster_init(128, 128, *mem, hair_raster_size(128, 128), &r) != HAIR_OK) return NULL;
    if (hair_preview_render(r, cam, ctx, pd, *scratch, *bytes, NULL) != HAIR_OK) {
        fprintf(stderr, "preview: %s\n", hair_raster_message(r));
        return NULL;
    }
    return r;
}

static void render_preview(void)
{
    hair_ctx *ctx = test_ctx_example_sized(5, 3000, 20);
    hair_camera cam;
    hair_raster *r;
    hair_preview_desc pd;
    void *mem, *scratch;
    uint32_t x, y, covered = 0;
    /* a big square in front of the lower half of the picture */
    const float quad[12] = {-40, -40, 30, 40, -40, 30, 40, -8, 30, -40, -8, 30};
    const uint32_t tris[6] = {0, 1, 2, 0, 2, 3};
    size_t bytes;
    CHECK(ctx);
    hair_camera_init(&cam);
    hair_preview_desc_init(&pd);
    pd.light_dir[0] = pd.light_dir[1] = 0;
    pd.light_dir[2] = 1;
    memset(pd.background, 0, sizeof pd.background);
    pd.mesh_color[0] = pd.mesh_color[1] = pd.mesh_color[2] = 0.5f;
    pd.order_bins = 512;
    pd.mesh_positions = quad;
    pd.mesh_vertex_count = 4;
    pd.mesh_indices = tris;
    pd.mesh_triangle_count = 2;
    r = preview_128(ctx, &cam, &pd, &mem, &scratch, &bytes);
    CHECK(r);
    for (y = 0; y < 128; y++)
        for (x = 0; x < 128; x++) {
            const float *p = hair_raster_pixels(r) + 4 * (y * 128 + x);
            if (y < 40 && p[3] > 0.2f) covered++;
            if (y > 122) CHECK(fabs(p[0] - p[1]) < 1e-6 && p[0] > 0.1f); /* the grey quad hides the hair */
        }
    /* the top 40 rows hold the hair over the crown, 1.5 cm of it seen from the front */
    CHECK_MSG(covered > 300, "only %u pixels of hair in the upper part", covered);
    {
        float *copy = malloc(sizeof(float) * 4 * 128 * 128);
        CHECK(copy);
        memcpy(copy, hair_raster_pixels(r), sizeof(float) * 4 * 128 * 128);
        CHECK_OK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL));
        CHECK(memcmp(copy, hair_raster_pixels(r), sizeof(float) * 4 * 128 * 128) == 0);
        free(copy);
    }
    free(mem);
    free(scratch);
}

/* hair_preview_render is its four passes, bit for bit: the only place the
 * pipeline is spelled out call by call (shadow maps, transmittance, shading
 * with the camera's eye, visibility order along target - eye, clear, mesh,
 * strands), with a head, deep shadows and a level of detail; and the passes
 * run one per call on one scratch make the same picture. */
static void render_preview_is_the_passes(void)
{
    hair_ctx *ctx = test_ctx_example_sized(7, 2000, 16);
    hair_camera cam;
    hair_shadow_desc shd;
    hair_shadow *sh, *sh2;
    hair_shade_desc sd;
    hair_preview_desc pd;
    hair_lod lod;
    hair_raster *r, *r2;
    hair_strands_view v;
    const float quad[12] = {-40, -40, -2, 40, -40, -2, 40, 3, -2, -40, 3, -2};
    const uint32_t tris[6] = {0, 1, 2, 0, 2, 3};
    float *rgb, *tr, dir[3], *by_hand;
    uint32_t *order, count = 0, drawn = 0, p;
    void *shm, *shm2, *bins, *mem, *mem2, *scratch;
    size_t nv, bytes;
    int c;
    CHECK(ctx);
    hair_camera_init(&cam);
    cam.eye[0] = 25; cam.eye[1] = 10; cam.eye[2] = 40;
    cam.target[1] = -4;
    hair_shadow_desc_init(&shd);
    shd.deep = 1;
    shd.width = shd.height = 64;
    hair_shade_desc_init(&sd);
    sd.specular = 0.6f;
    sd.shininess = 12;
    hair_lod_init(&lod);
    lod.max_strands = 1500;
    lod.segment_step = 2;
    lod.alpha = 0.7f;
    shm = malloc(hair_shadow_size(&shd));
    shm2 = malloc(hair_shadow_size(&shd));
    CHECK(shm && shm2);
    CHECK_OK(hair_shadow_init(&shd, shm, hair_shadow_size(&shd), &sh));
    CHECK_OK(hair_shadow_init(&shd, shm2, hair_shadow_size(&shd), &sh2));
    hair_preview_desc_init(&pd);
    pd.light_dir[0] = -0.4f;
    pd.shadow = sh;
    pd.shade = &sd;
    pd.lod = &lod;
    pd.order_bins = 300;
    pd.mesh_positions = quad;
    pd.mesh_vertex_count = 4;
    pd.mesh_indices = tris;
    pd.mesh_triangle_count = 2;
    /* by hand */
    hair_strands_get_view(ctx, &v);
    nv = (size_t)v.strand_count * v.vertices_per_strand;
    rgb = malloc(sizeof(float) * 3 * nv);
    tr = malloc(sizeof(float) * nv);
    order = malloc(sizeof(uint32_t) * nv);
    bins = malloc(hair_order_scratch_size(300));
    mem = malloc(hair_raster_size(128, 128));
    CHECK(rgb && tr && order && bins && mem);
    CHECK_OK(hair_shadow_build(sh2, ctx, pd.light_dir, &lod));
    CHECK_OK(hair_shadow_transmittance(sh2, ctx, tr, (uint32_t)nv));
    memcpy(sd.eye, cam.eye, sizeof sd.eye);
    memcpy(sd.lights[0].dir, pd.light_dir, sizeof sd.lights[0].dir);
    sd.lights[0].transmittance = tr;
    CHECK_OK(hair_shade(ctx, &sd, rgb, (uint32_t)(3 * nv)));
    for (c = 0; c < 3; c++) dir[c] = cam.target[c] - cam.eye[c];
    CHECK_OK(hair_order_segments(ctx, cam.eye, dir, 300, &lod, order, (uint32_t)nv, &count, bins, hair_order_scratch_size(300)));
    CHECK_OK(hair_raster_init(128, 128, mem, hair_raster_size(128, 128), &r));
    hair_raster_clear(r, pd.background);
    CHECK_OK(hair_raster_triangles(r, &cam, quad, 4, tris, 2, pd.mesh_color, pd.light_dir));
    CHECK_OK(hair_raster_strands(r, &cam, ctx, rgb, (uint32_t)(3 * nv), order, count, &lod));
    by_hand = (float *)hair_raster_pixels(r);
    /* in one call, and pass by pass on one scratch */
    sd.eye[0] = 1e3f; /* replaced by the camera's */
    r2 = preview_128(ctx, &cam, &pd, &mem2, &scratch, &bytes);
    CHECK(r2);
    CHECK_MSG(memcmp(by_hand, hair_raster_pixels(r2), sizeof(float) * 4 * 128 * 128) == 0, "one call differs from the passes by hand");
    hair_raster_clear(r2, pd.background);
    for (p = HAIR_PREVIEW_SHADOWS; p <= HAIR_PREVIEW_DRAW; p <<= 1) {
        pd.passes = p;
        CHECK_OK(hair_preview_render(r2, &cam, ctx, &pd, scratch, bytes, &drawn));
    }
    CHECK(drawn == count && count > 1000);
    CHECK_MSG(memcmp(by_hand, hair_raster_pixels(r2), sizeof(float) * 4 * 128 * 128) == 0, "the passes one per call differ");
    free(rgb); free(tr); free(order); free(bins); free(mem); free(mem2); free(scratch); free(shm); free(shm2);
}

/* Bad input to the preview: an error naming the field in the raster's
 * message; passes that need an earlier one's output on a scratch that does
 * not hold it are refused. */
static void render_preview_errors(void)
{
    hair_ctx *ctx = test_ctx_example_sized(8, 500, 8);
    hair_camera cam;
    hair_preview_desc pd;
    hair_shade_desc sd;
    hair_raster *r;
    void *mem = malloc(hair_raster_size(16, 16)), *scratch;
    size_t bytes;
    uint32_t n = 99, owned;
    hair_model_stats ms;
    CHECK(ctx && mem);
    hair_model_get_stats(ctx, &ms);
    owned = ms.owned_strands; /* every segment of every strand a cluster owns */
    CHECK(owned > 490);
    CHECK_OK(hair_raster_init(16, 16, mem, hair_raster_size(16, 16), &r));
    hair_camera_init(&cam);
    hair_preview_desc_init(&pd);
    bytes = hair_preview_scratch_size(ctx, &pd);
    CHECK(bytes > 500 * 9 * 16);
    CHECK(hair_preview_scratch_size(NULL, &pd) == 0);
    scratch = malloc(bytes);
    CHECK(scratch);
    CHECK(hair_preview_render(NULL, &cam, ctx, &pd, scratch, bytes, &n) == HAIR_E_ARGUMENT && n == 0);
    CHECK(hair_preview_render(r, NULL, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "cam is NULL") != NULL);
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes - 1, NULL) == HAIR_E_MEMORY);
    CHECK(strstr(hair_raster_message(r), "scratch") != NULL);
    CHECK(hair_preview_render(r, &cam, ctx, &pd, NULL, bytes, NULL) == HAIR_E_MEMORY);
    pd.passes = 16;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "passes") != NULL);
    CHECK(hair_preview_scratch_size(ctx, &pd) == 0);
    hair_preview_desc_init(&pd);
    pd.light_dir[0] = pd.light_dir[1] = pd.light_dir[2] = 0;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "light_dir") != NULL);
    hair_preview_desc_init(&pd);
    pd.order_bins = (1u << 24) + 1;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "order_bins") != NULL);
    hair_preview_desc_init(&pd);
    pd.background[2] = NAN;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "background") != NULL);
    hair_preview_desc_init(&pd);
    pd.mesh_triangle_count = 3;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "mesh_indices") != NULL);
    hair_preview_desc_init(&pd);
    hair_shade_desc_init(&sd);
    sd.shininess = 200000;
    pd.shade = &sd;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "shininess") != NULL);
    hair_preview_desc_init(&pd);
    cam.target[0] = cam.eye[0]; cam.target[1] = cam.eye[1]; cam.target[2] = cam.eye[2];
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "differ") != NULL);
    hair_camera_init(&cam);
    cam.fov_y = 5; /* rejected by the rasterizer, which words it */
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "hair_raster_bin_strands: bad camera") != NULL);
    hair_camera_init(&cam);
    /* passes out of order on a fresh scratch, then after the strands changed */
    memset(scratch, 0, bytes);
    pd.passes = HAIR_PREVIEW_DRAW;
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_STATE);
    CHECK(strstr(hair_raster_message(r), "passes 0x8 need the output of passes 0x6") != NULL);
    pd.passes = HAIR_PREVIEW_SHADE | HAIR_PREVIEW_ORDER;
    CHECK_OK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, &n));
    CHECK(n == owned * 8);
    pd.passes = HAIR_PREVIEW_DRAW;
    CHECK_OK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, &n));
    CHECK(n == owned * 8);
    hair_strands_invalidate(ctx);
    CHECK_OK(hair_update(ctx)); /* new strands: the colours and the order are stale */
    CHECK(hair_preview_render(r, &cam, ctx, &pd, scratch, bytes, NULL) == HAIR_E_STATE);
    free(mem);
    free(scratch);
}

static void render_exp_table(void)
{
    double worst = 0;
    int i;
    for (i = 0; i <= 400000; i++) {
        float x = 40.0f * (float)i / 400000.0f;
        double e = fabs((double)hair_expf_neg(x) - exp(-(double)x));
        if (e > worst) worst = e;
    }
    CHECK_MSG(worst <= HAIR_TRIG_EXP_MAX_ERROR, "exp error %.3g", worst);
    CHECK(hair_expf_neg(-1.0f) == 1.0f);
    CHECK(isnan(hair_expf_neg(NAN)));
}

/* ---- regression pictures ---------------------------------------------------- */

/* Four scenes (tests/render_pictures.c) against tests/data/render/NAME.ppm at
 * full resolution, with the bound a deterministic renderer allows
 * (render_pictures.h); make render-references writes the references, never
 * this test. tests/check-picture-mutations.sh shows that a missing shadow
 * pass, 20% less diffuse, twice the kappa, half the strands or the old
 * specular sign each fail it. */
static void render_regression_pictures(void)
{
    static unsigned char pic[RENDER_PICTURE_BYTES], ref[RENDER_PICTURE_BYTES];
    int i;
    for (i = 0; i < RENDER_PICTURE_STYLES; i++) {
        hair_ctx *ctx = test_ctx_new(NULL);
        char path[256];
        double rms;
        int levels, same;
        CHECK(ctx);
        CHECK_MSG(render_picture_style(ctx, i) == 0, "scene %s did not build: %s", render_picture_names[i], hair_ctx_message(ctx));
        CHECK(render_picture(ctx, i, pic) == 0);
        snprintf(path, sizeof path, "tests/data/render/%s.ppm", render_picture_names[i]);
        CHECK_MSG(render_picture_read(path, ref) == 0, "%s: missing or not a %d x %d PPM (make render-references writes it)", path,
                  RENDER_PICTURE_SIZE, RENDER_PICTURE_SIZE);
        same = render_picture_compare(pic, ref, &rms, &levels);
        printf("  render: %s picture differs from its reference by %.6f RMS, %d levels at most\n", render_picture_names[i], rms, levels);
        CHECK_MSG(same, "%s: RMS %.6f, %d levels from the reference (bound %g, %d)", render_picture_names[i], rms, levels, RENDER_PICTURE_RMS,
                  RENDER_PICTURE_MAX_LEVELS);
        test_ctx_free(ctx);
    }
}

/* Bad input to the renderer and the shadow maps: an error with a message,
 * nothing drawn; a shadow built for one model is not reused for another. */
static void render_bad_input(void)
{
    hair_ctx *a = test_ctx_example_sized(5, 1000, 10), *b = test_ctx_example_sized(6, 1000, 10);
    hair_camera cam;
    hair_raster *r;
    hair_lod lod;
    hair_shadow_desc sd;
    hair_shadow *sh;
    void *mem, *smem;
    float rgb[3 * 1000 * 11], bg[4] = {0, 0, 0, 0}, oa, ob, p[3] = {0, 5, 5};
    const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, light[3] = {0, 1, 0}, grey[3] = {0.5f, 0.5f, 0.5f};
    const uint32_t bad_idx[3] = {0, 1, 7}, ids[2] = {0, 99999999u};
    size_t n = hair_raster_size(32, 32), i;
    CHECK(a && b);
    mem = malloc(n);
    CHECK(mem);
    CHECK_OK(hair_raster_init(32, 32, mem, n, &r));
    hair_camera_init(&cam);
    hair_lod_init(&lod);
    hair_raster_clear(r, bg);
    CHECK(hair_raster_triangles(r, &cam, tri, 3, bad_idx, 1, grey, light) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "indices[2]") != NULL);
    CHECK(hair_raster_strands(r, &cam, a, rgb, 30, ids, 1, &lod) == HAIR_E_CAPACITY);
    CHECK(strstr(hair_raster_message(r), "rgb holds 30") != NULL);
    memset(rgb, 0, sizeof rgb);
    CHECK(hair_raster_strands(r, &cam, a, rgb, (uint32_t)(sizeof rgb / sizeof rgb[0]), ids, 2, &lod) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "order[1]") != NULL);
    for (i = 0; i < 32 * 32 * 4; i++) CHECK(hair_raster_pixels(r)[i] == 0); /* nothing was drawn */
    cam.fov_y = NAN;
    CHECK(hair_raster_triangles(r, &cam, tri, 3, bad_idx, 0, grey, light) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_raster_message(r), "camera") != NULL);
    /* shadows: per model, with a message for a bad light */
    hair_shadow_desc_init(&sd);
    sd.width = sd.height = 32;
    sd.maps = 8;
    smem = malloc(hair_shadow_size(&sd));
    CHECK(smem);
    CHECK_OK(hair_shadow_init(&sd, smem, hair_shadow_size(&sd), &sh));
    CHECK(hair_shadow_opacity(NULL, p) == 0.0f);
    CHECK(hair_shadow_build(sh, a, (float[3]){0, 0, 0}, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_shadow_message(sh), "light_dir") != NULL);
    CHECK_OK(hair_shadow_build(sh, a, light, NULL));
    {
        hair_strands_view v;
        hair_strands_get_view(a, &v); /* a point deep in a's hair: the root of a strand */
        memcpy(p, v.positions + 3 * (size_t)(v.strand_count / 2) * v.vertices_per_strand, sizeof p);
    }
    oa = hair_shadow_opacity(sh, p);
    CHECK(hair_strands_serial(a) == hair_strands_serial(b)); /* equal serials: the cache must not be fooled */
    CHECK_OK(hair_shadow_build(sh, b, light, NULL));
    ob = hair_shadow_opacity(sh, p);
    CHECK_OK(hair_shadow_build(sh, a, light, NULL));
    CHECK(hair_shadow_opacity(sh, p) == oa);
    CHECK(oa != ob); /* b's maps were built for b */
    free(mem);
    free(smem);
}

const test_case render_tests[] = {
    {"render_shade_closed_form", render_shade_closed_form},
    {"render_shade_mirror_cone", render_shade_mirror_cone},
    {"render_shade_colors", render_shade_colors},
    {"render_shadow_slab", render_shadow_slab},
    {"render_shadow_lod_invariant", render_shadow_lod_invariant},
    {"render_transmittance_hand_computed", render_transmittance_hand_computed},
    {"render_deep_maps_hand_computed", render_deep_maps_hand_computed},
    {"render_order_bins", render_order_bins},
    {"render_lod_stable", render_lod_stable},
    {"render_preview", render_preview},
    {"render_preview_is_the_passes", render_preview_is_the_passes},
    {"render_preview_errors", render_preview_errors},
    {"render_exp_table", render_exp_table},
    {"render_regression_pictures", render_regression_pictures},
    {"render_bad_input", render_bad_input},
    {NULL, NULL},
};
