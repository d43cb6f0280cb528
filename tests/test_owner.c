/* Strand ownership (paper §4.3, §4.4 FINDOWNEROFHAIRSTRAND, appendix B):
 * only leaves own strands, each strand at most once, the buffer sorted by
 * owner, bald outside every root contour, overlaps do not change density,
 * the descent to the closest leaf, and (r_h, theta_h). */
#include "test.h"

#define OT_PI 3.14159265358979323846
#define OT_MAX_CLUSTERS 4096

/* ---- helpers (test_contour_R, test_contour_polar: test.h) -------------- */

/* Signed distance past the boundary along the ray: d - R(theta) (< 0 inside). */
static double contour_excess(const hair_scalp_contour *c, double u, double v)
{
    double d, th;
    test_contour_polar(c, u, v, &d, &th);
    return d - test_contour_R(c, th);
}

static double center_dist2(const hair_scalp_contour *c, double u, double v)
{
    double du = u - c->center[0], dv = v - c->center[1];
    return du * du + dv * dv;
}

static hair_ctx *owner_ctx(uint64_t seed, uint32_t max_strands)
{
    hair_ctx_desc d;
    hair_ctx_desc_init(&d);
    d.seed = seed;
    d.max_clusters = 256;
    d.max_strands = max_strands;
    d.max_segments = 8;
    return test_ctx_new(&d);
}

static hair_result configure(hair_ctx *ctx, uint32_t count)
{
    hair_strand_desc sd;
    hair_strand_desc_init(&sd);
    sd.count = count;
    sd.segments = 4;
    return hair_strands_configure(ctx, &sd);
}

static hair_result circle_root(hair_ctx *ctx, float u, float v, float radius, hair_cluster *out)
{
    hair_root_desc rd;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = u;
    rd.contour.center[1] = v;
    rd.contour.radius = radius;
    rd.length = 10.0f;
    return hair_cluster_create_root(ctx, &rd, out);
}

static hair_result star_root(hair_ctx *ctx, float u, float v, float radius, float amp, float phase, hair_cluster *out)
{
    hair_root_desc rd;
    int i;
    hair_root_desc_init(&rd);
    rd.contour.center[0] = u;
    rd.contour.center[1] = v;
    rd.contour.radius = radius;
    for (i = 0; i < HAIR_CONTOUR_SAMPLES; i++) {
        double th = 2 * OT_PI * i / HAIR_CONTOUR_SAMPLES;
        rd.contour.offsets[i] = (float)(radius * amp * (0.6 * cos(2 * th + phase) + 0.4 * sin(3 * th - phase)));
    }
    rd.length = 10.0f;
    return hair_cluster_create_root(ctx, &rd, out);
}

/* All clusters below c (c included when self), depth first. */
static uint32_t collect(const hair_ctx *ctx, hair_cluster c, int self, hair_cluster *out, uint32_t cap)
{
    static hair_cluster stack[OT_MAX_CLUSTERS];
    uint32_t top = 0, n = 0;
    hair_cluster ch;
    if (self) stack[top++] = c;
    else
        for (ch = hair_cluster_first_child(ctx, c); ch.id && top < OT_MAX_CLUSTERS; ch = hair_cluster_next_sibling(ctx, ch)) stack[top++] = ch;
    while (top && n < cap) {
        hair_cluster s = stack[--top];
        out[n++] = s;
        for (ch = hair_cluster_first_child(ctx, s); ch.id && top < OT_MAX_CLUSTERS; ch = hair_cluster_next_sibling(ctx, ch)) stack[top++] = ch;
    }
    return n;
}

/* Every cluster of the model. */
static uint32_t collect_all(const hair_ctx *ctx, hair_cluster *out, uint32_t cap)
{
    hair_cluster r;
    uint32_t n = 0;
    for (r = hair_cluster_first_root(ctx); r.id && n < cap; r = hair_cluster_next_sibling(ctx, r)) n += collect(ctx, r, 1, out + n, cap - n);
    return n;
}

/* ---- leaves own strands, buffer sorted by owner ----------------------- */

static void owner_leaves_sorted_ranges(void)
{
    static hair_cluster all[OT_MAX_CLUSTERS];
    hair_ctx *ctx = test_ctx_example(3);
    hair_strands_view view;
    hair_model_stats st;
    uint32_t n, i, sum = 0, leaves = 0, runs = 0, prev_owner = 0;
    static unsigned char seen_owner[65536];
    CHECK(ctx);
    hair_strands_get_view(ctx, &view);
    hair_model_get_stats(ctx, &st);
    CHECK(view.strand_count > 0);
    CHECK(view.strand_count == st.owned_strands);
    memset(seen_owner, 0, sizeof seen_owner);
    /* each output strand: a live leaf; an owner's strands form one run */
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        hair_cluster_info ci;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK_MSG(hair_cluster_valid(ctx, si.owner), "strand %u: owner 0x%x not valid", i, si.owner.id);
        CHECK_OK(hair_cluster_get_info(ctx, si.owner, &ci));
        CHECK_MSG(ci.first_child.id == 0 && ci.children == 0, "strand %u owned by non-leaf 0x%x", i, si.owner.id);
        CHECK_MSG(i >= ci.first_strand && i < ci.first_strand + ci.strand_count, "strand %u outside its owner's range [%u, +%u)", i,
                  ci.first_strand, ci.strand_count);
        if (i == 0 || si.owner.id != prev_owner) {
            CHECK_MSG(!seen_owner[si.owner.id & 0xFFFFu], "strand %u: owner 0x%x has two separate runs", i, si.owner.id);
            seen_owner[si.owner.id & 0xFFFFu] = 1;
            runs++;
        }
        prev_owner = si.owner.id;
    }
    {
        hair_strand_info si;
        CHECK(hair_strand_get_info(ctx, view.strand_count, &si) == HAIR_E_ARGUMENT);
    }
    /* the leaves' ranges tile the buffer exactly; non-leaves own nothing */
    n = collect_all(ctx, all, OT_MAX_CLUSTERS);
    CHECK(n == st.clusters);
    for (i = 0; i < n; i++) {
        hair_cluster_info ci;
        uint32_t j;
        CHECK_OK(hair_cluster_get_info(ctx, all[i], &ci));
        if (ci.first_child.id) {
            CHECK_MSG(ci.strand_count == 0, "non-leaf 0x%x has %u strands", all[i].id, ci.strand_count);
            continue;
        }
        leaves++;
        sum += ci.strand_count;
        CHECK(ci.first_strand + ci.strand_count <= view.strand_count);
        for (j = ci.first_strand; j < ci.first_strand + ci.strand_count; j++) {
            hair_strand_info si;
            CHECK_OK(hair_strand_get_info(ctx, j, &si));
            CHECK_MSG(si.owner.id == all[i].id, "strand %u in the range of 0x%x is owned by 0x%x", j, all[i].id, si.owner.id);
        }
    }
    CHECK(leaves == st.leaves);
    CHECK_MSG(sum == view.strand_count, "leaves own %u strands, the view has %u", sum, view.strand_count);
    CHECK(runs <= leaves);
    CHECK(runs > leaves / 2); /* the example's leaves almost all own strands */
}

/* ---- ownership is exactly the inclusion in a root contour ------------- */

static void owner_every_inside_root_owned(void)
{
    enum { N = 3000 };
    static float uv[N][2];
    static int owned[N];
    hair_ctx *full = owner_ctx(42, N), *ctx = owner_ctx(42, N);
    hair_cluster full_root, roots[4];
    hair_scalp_contour rc[4];
    hair_subdivide_desc sub;
    hair_strands_view view;
    uint32_t i, j, inside = 0, checked = 0;
    CHECK(full && ctx);
    /* 1. a root covering all of [0,1]^2 reveals every sampled root */
    CHECK_OK(circle_root(full, 0.5f, 0.5f, 0.75f, &full_root));
    CHECK_OK(configure(full, N));
    CHECK_OK(hair_update(full));
    hair_strands_get_view(full, &view);
    CHECK_MSG(view.strand_count == N, "a root covering the scalp owns %u of %u strands", view.strand_count, (unsigned)N);
    memset(owned, 0, sizeof owned);
    for (i = 0; i < N; i++) {
        hair_strand_info si;
        CHECK_OK(hair_strand_get_info(full, i, &si));
        CHECK(si.sample < N);
        CHECK_MSG(!owned[si.sample], "sample %u owned twice", si.sample);
        owned[si.sample] = 1;
        uv[si.sample][0] = si.root_uv[0];
        uv[si.sample][1] = si.root_uv[1];
        CHECK(si.owner.id == full_root.id);
    }

    /* 2. the same seed and count, a tree of overlapping roots, some subdivided */
    CHECK_OK(star_root(ctx, 0.3f, 0.35f, 0.18f, 0.3f, 0.5f, &roots[0]));
    CHECK_OK(star_root(ctx, 0.45f, 0.45f, 0.15f, 0.4f, 2.0f, &roots[1]));
    CHECK_OK(circle_root(ctx, 0.75f, 0.7f, 0.12f, &roots[2]));
    CHECK_OK(star_root(ctx, 0.2f, 0.8f, 0.1f, 0.5f, 4.0f, &roots[3]));
    hair_subdivide_desc_init(&sub);
    sub.count = 6;
    CHECK_OK(hair_cluster_subdivide(ctx, roots[1], &sub, 0, 0));
    sub.count = 3;
    sub.rho_scalp = 0.7f; /* leaves gaps inside the root */
    CHECK_OK(hair_cluster_subdivide(ctx, roots[2], &sub, 0, 0));
    for (i = 0; i < 4; i++) CHECK_OK(hair_cluster_get_scalp_contour(ctx, roots[i], &rc[i]));
    CHECK_OK(configure(ctx, N));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    memset(owned, 0, sizeof owned);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        hair_cluster o;
        float r, th;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK(si.sample < N);
        CHECK_MSG(!owned[si.sample], "sample %u appears twice in the output", si.sample);
        owned[si.sample] = 1;
        /* roots are sampled before ownership: independent of the tree */
        CHECK_MSG(si.root_uv[0] == uv[si.sample][0] && si.root_uv[1] == uv[si.sample][1], "sample %u moved with the tree", si.sample);
        CHECK_OK(hair_strands_find_owner(ctx, si.root_uv[0], si.root_uv[1], &o, &r, &th));
        CHECK_MSG(o.id == si.owner.id, "strand %u: find_owner gives 0x%x, the buffer 0x%x", i, o.id, si.owner.id);
        CHECK(r == si.r && th == si.theta);
    }
    /* every sample inside some root contour is owned, every other is bald */
    for (j = 0; j < N; j++) {
        int in = 0, near_edge = 0;
        for (i = 0; i < 4; i++) {
            double e = contour_excess(&rc[i], uv[j][0], uv[j][1]);
            if (fabs(e) < 1e-5) near_edge = 1;
            if (e <= 0) in = 1;
        }
        if (near_edge) continue;
        checked++;
        inside += (uint32_t)in;
        CHECK_MSG(owned[j] == in, "sample %u at (%.6f, %.6f): %s a root contour but %s", j, (double)uv[j][0], (double)uv[j][1],
                  in ? "inside" : "outside", owned[j] ? "owned" : "bald");
        if (!in) {
            hair_cluster o;
            CHECK(hair_strands_find_owner(ctx, uv[j][0], uv[j][1], &o, 0, 0) == HAIR_E_NOT_FOUND);
            CHECK(o.id == 0);
        }
    }
    CHECK(checked > N - 20);
    CHECK(inside > N / 10 && inside < N - N / 10);
    {
        uint32_t distinct = 0;
        for (j = 0; j < N; j++) distinct += (uint32_t)owned[j];
        CHECK(distinct == view.strand_count);
    }
}

/* ---- bald outside the contours ----------------------------------------- */

static void owner_bald_outside_roots(void)
{
    enum { N = 20000 };
    hair_ctx *ctx = owner_ctx(7, N);
    hair_cluster root, o;
    hair_scalp_contour sc;
    hair_strands_view view;
    uint32_t i;
    double frac, want = OT_PI * 0.15 * 0.15;
    CHECK(ctx);
    CHECK_OK(circle_root(ctx, 0.5f, 0.5f, 0.15f, &root));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, root, &sc));
    CHECK_OK(configure(ctx, N));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    CHECK(view.strand_count > 0 && view.strand_count < N);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK(si.owner.id == root.id);
        CHECK_MSG(contour_excess(&sc, si.root_uv[0], si.root_uv[1]) <= 1e-6, "strand %u at (%g, %g) is outside the only contour", i,
                  (double)si.root_uv[0], (double)si.root_uv[1]);
    }
    frac = (double)view.strand_count / N;
    CHECK_MSG(fabs(frac - want) <= 0.2 * want, "owned fraction %g, contour area %g", frac, want);
    CHECK(hair_strands_find_owner(ctx, 0.1f, 0.1f, &o, 0, 0) == HAIR_E_NOT_FOUND);
    CHECK(hair_strands_find_owner(ctx, 0.5f, 0.66f, &o, 0, 0) == HAIR_E_NOT_FOUND);
    CHECK_OK(hair_strands_find_owner(ctx, 0.5f, 0.64f, &o, 0, 0));
    CHECK(o.id == root.id);
    /* with no cluster at all everything is bald */
    CHECK_OK(hair_cluster_delete(ctx, root));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    CHECK(view.strand_count == 0);
    CHECK(hair_strands_find_owner(ctx, 0.5f, 0.5f, &o, 0, 0) == HAIR_E_NOT_FOUND);
}

/* ---- overlaps keep the density ---------------------------------------- */

static void owner_overlap_keeps_density(void)
{
    enum { N = 20000 };
    hair_ctx *ctx = owner_ctx(11, N);
    hair_cluster a, b;
    hair_scalp_contour ca, cb;
    hair_strands_view view;
    uint32_t i, n_lens = 0, n_one = 0;
    const double r = 0.2, d = 0.2;
    /* lens of two circles of radius r at distance d, and the rest of each */
    const double lens = 2 * r * r * acos(d / (2 * r)) - 0.5 * d * sqrt(4 * r * r - d * d);
    const double one = 2 * (OT_PI * r * r - lens);
    double dens_lens, dens_one;
    CHECK(ctx);
    CHECK_OK(circle_root(ctx, 0.4f, 0.5f, 0.2f, &a));
    CHECK_OK(circle_root(ctx, 0.6f, 0.5f, 0.2f, &b));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, a, &ca));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, b, &cb));
    CHECK_OK(configure(ctx, N));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        double u, v, ea, eb;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        u = si.root_uv[0];
        v = si.root_uv[1];
        ea = contour_excess(&ca, u, v);
        eb = contour_excess(&cb, u, v);
        CHECK_MSG(ea <= 1e-6 || eb <= 1e-6, "strand %u at (%g, %g) outside both contours", i, u, v);
        if (ea <= 0 && eb <= 0) {
            double da = center_dist2(&ca, u, v), db = center_dist2(&cb, u, v);
            n_lens++;
            if (fabs(da - db) > 1e-9)
                CHECK_MSG(si.owner.id == (da < db ? a.id : b.id), "lens strand %u at (%g, %g): owner 0x%x is not the closer centre", i, u, v,
                          si.owner.id);
        } else {
            n_one++;
            CHECK(si.owner.id == (ea <= 0 ? a.id : b.id));
        }
    }
    dens_lens = n_lens / lens;
    dens_one = n_one / one;
    CHECK_MSG(n_lens > 500 && n_one > 1500, "lens %u, single %u strands", n_lens, n_one);
    CHECK_MSG(fabs(dens_lens - dens_one) <= 0.1 * dens_one, "density %g per unit uv in the lens, %g outside it", dens_lens, dens_one);
    /* and both equal the sampling density over the unit square */
    CHECK_MSG(fabs(dens_one - N) <= 0.1 * N, "density %g, sampled %u per unit square", dens_one, (unsigned)N);
}

/* ---- FINDOWNEROFHAIRSTRAND descends to a leaf -------------------------- */

/* Reference descent, written from the paper's text: at each depth the
 * closest (by centre) sibling containing the point; if the descent stops at
 * a non-leaf, the closest leaf below it. Returns 0 for bald, and sets
 * *ambiguous when an inclusion or a distance comparison is too close to
 * call in float. */
static hair_cluster reference_owner(const hair_ctx *ctx, double u, double v, int *ambiguous)
{
    static hair_cluster leaves[OT_MAX_CLUSTERS];
    hair_cluster level = hair_cluster_first_root(ctx), owner = {0}, s;
    *ambiguous = 0;
    while (level.id) {
        hair_cluster best = {0};
        double bestd = 1e30, second = 1e30;
        for (s = level; s.id; s = hair_cluster_next_sibling(ctx, s)) {
            hair_scalp_contour c;
            double e, dd;
            hair_cluster_get_scalp_contour(ctx, s, &c);
            e = contour_excess(&c, u, v);
            if (fabs(e) < 1e-5) *ambiguous = 1;
            if (e > 0) continue;
            dd = center_dist2(&c, u, v);
            if (dd < bestd) {
                second = bestd;
                bestd = dd;
                best = s;
            } else if (dd < second) second = dd;
        }
        if (!best.id) break;
        if (second - bestd < 1e-9) *ambiguous = 1;
        owner = best;
        level = hair_cluster_first_child(ctx, best);
    }
    if (owner.id && hair_cluster_first_child(ctx, owner).id) {
        uint32_t n = collect(ctx, owner, 0, leaves, OT_MAX_CLUSTERS), i;
        hair_cluster best = {0};
        double bestd = 1e30, second = 1e30;
        for (i = 0; i < n; i++) {
            hair_scalp_contour c;
            double dd;
            if (hair_cluster_first_child(ctx, leaves[i]).id) continue;
            hair_cluster_get_scalp_contour(ctx, leaves[i], &c);
            dd = center_dist2(&c, u, v);
            if (dd < bestd) {
                second = bestd;
                bestd = dd;
                best = leaves[i];
            } else if (dd < second) second = dd;
        }
        if (second - bestd < 1e-9) *ambiguous = 1;
        owner = best;
    }
    return owner;
}

static void owner_descends_to_closest_leaf(void)
{
    static hair_cluster below[OT_MAX_CLUSTERS];
    hair_ctx *ctx = owner_ctx(5, 4000);
    hair_cluster root, other, kids[5], grand[4], o;
    hair_scalp_contour rc, oc, kc[5], gc[4];
    hair_subdivide_desc sub;
    hair_strands_view view;
    uint32_t i, j, k, nb, in_root_no_child = 0, in_child_no_grand = 0, checked = 0;
    const int G = 160;
    CHECK(ctx);
    CHECK_OK(star_root(ctx, 0.45f, 0.5f, 0.22f, 0.3f, 1.0f, &root));
    CHECK_OK(circle_root(ctx, 0.75f, 0.5f, 0.12f, &other)); /* overlaps the root on its right */
    hair_subdivide_desc_init(&sub);
    sub.count = 5;
    sub.rho_scalp = 0.8f; /* children do not cover their parent */
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sub, kids, 5));
    sub.count = 4;
    sub.rho_scalp = 0.9f;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[0], &sub, grand, 4));
    sub.count = 3;
    CHECK_OK(hair_cluster_subdivide(ctx, kids[3], &sub, 0, 0));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, root, &rc));
    CHECK_OK(hair_cluster_get_scalp_contour(ctx, other, &oc));
    for (i = 0; i < 5; i++) CHECK_OK(hair_cluster_get_scalp_contour(ctx, kids[i], &kc[i]));
    for (i = 0; i < 4; i++) CHECK_OK(hair_cluster_get_scalp_contour(ctx, grand[i], &gc[i]));
    nb = collect(ctx, root, 0, below, OT_MAX_CLUSTERS);
    CHECK(nb == 5 + 4 + 3);

    /* every owner of the output strands is a leaf */
    CHECK_OK(configure(ctx, 4000));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &view);
    CHECK(view.strand_count > 0);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        CHECK_MSG(hair_cluster_first_child(ctx, si.owner).id == 0, "strand %u owned by a non-leaf", i);
        CHECK(si.owner.id != root.id && si.owner.id != kids[0].id && si.owner.id != kids[3].id);
    }

    /* a fine grid over the root's box */
    for (j = 0; j <= (uint32_t)G; j++) {
        for (i = 0; i <= (uint32_t)G; i++) {
            double u = rc.center[0] - 0.32 + 0.64 * i / G, v = rc.center[1] - 0.32 + 0.64 * j / G;
            int amb, in_any_child = 0, amb_local = 0;
            hair_cluster want = reference_owner(ctx, u, v, &amb);
            hair_result res;
            float r, th;
            if (u < 0 || u > 1 || v < 0 || v > 1 || amb) continue;
            res = hair_strands_find_owner(ctx, (float)u, (float)v, &o, &r, &th);
            checked++;
            if (!want.id) {
                CHECK_MSG(res == HAIR_E_NOT_FOUND, "(%g, %g) should be bald, got 0x%x", u, v, o.id);
                continue;
            }
            CHECK_MSG(res == HAIR_OK, "(%g, %g): %s", u, v, hair_result_str(res));
            CHECK_MSG(o.id == want.id, "(%g, %g): owner 0x%x, closest-descent leaf 0x%x", u, v, o.id, want.id);
            CHECK(hair_cluster_first_child(ctx, o).id == 0);
            /* the case of the paper's footnote: inside the root (and not in
             * the other root, which would compete), in no child */
            if (contour_excess(&rc, u, v) < -1e-5 && contour_excess(&oc, u, v) > 1e-5) {
                for (k = 0; k < 5; k++) {
                    double e = contour_excess(&kc[k], u, v);
                    if (fabs(e) < 1e-5) amb_local = 1;
                    if (e <= 0) in_any_child = 1;
                }
                if (!amb_local && !in_any_child) {
                    /* the closest leaf below the root, computed directly */
                    hair_cluster best = {0};
                    double bestd = 1e30;
                    for (k = 0; k < nb; k++) {
                        hair_scalp_contour c;
                        double dd;
                        if (hair_cluster_first_child(ctx, below[k]).id) continue;
                        CHECK_OK(hair_cluster_get_scalp_contour(ctx, below[k], &c));
                        dd = center_dist2(&c, u, v);
                        if (dd < bestd) {
                            bestd = dd;
                            best = below[k];
                        }
                    }
                    CHECK_MSG(o.id == best.id, "(%g, %g) inside the root, in no child: owner 0x%x, closest leaf 0x%x", u, v, o.id, best.id);
                    in_root_no_child++;
                }
                /* inside kids[0] only, in none of its children */
                if (!amb_local && contour_excess(&kc[0], u, v) < -1e-5) {
                    int only = 1, in_grand = 0;
                    for (k = 1; k < 5; k++)
                        if (contour_excess(&kc[k], u, v) <= 1e-5) only = 0;
                    for (k = 0; k < 4; k++)
                        if (contour_excess(&gc[k], u, v) <= 1e-5) in_grand = 1;
                    if (only && !in_grand) {
                        hair_cluster best = grand[0];
                        double bestd = center_dist2(&gc[0], u, v);
                        for (k = 1; k < 4; k++)
                            if (center_dist2(&gc[k], u, v) < bestd) {
                                bestd = center_dist2(&gc[k], u, v);
                                best = grand[k];
                            }
                        CHECK_MSG(o.id == best.id, "(%g, %g) inside child 0 only, in no grandchild: owner 0x%x, closest grandchild 0x%x", u, v,
                                  o.id, best.id);
                        in_child_no_grand++;
                    }
                }
            }
        }
    }
    CHECK_MSG(in_root_no_child > 50, "only %u grid points inside the root and outside every child", in_root_no_child);
    CHECK_MSG(in_child_no_grand > 5, "only %u grid points inside child 0 and outside its children", in_child_no_grand);
    CHECK(checked > (uint32_t)(G * G / 2));
}

/* ---- (r_h, theta_h) ------------------------------------------------------ */

static void owner_polar_coordinates(void)
{
    hair_ctx *ctx = test_ctx_example(2);
    hair_strands_view view;
    uint32_t i, inside = 0;
    hair_cluster last = {0};
    hair_scalp_contour sc;
    CHECK(ctx);
    hair_strands_get_view(ctx, &view);
    CHECK(view.strand_count > 1000);
    for (i = 0; i < view.strand_count; i++) {
        hair_strand_info si;
        double R, pu, pv;
        CHECK_OK(hair_strand_get_info(ctx, i, &si));
        if (si.owner.id != last.id) {
            CHECK_OK(hair_cluster_get_scalp_contour(ctx, si.owner, &sc));
            last = si.owner;
        }
        CHECK_MSG(si.theta >= 0 && si.theta < 2 * OT_PI + 1e-6, "strand %u: theta %g outside [0, 2pi)", i, (double)si.theta);
        CHECK_MSG(si.r >= 0, "strand %u: r %g < 0", i, (double)si.r);
        if (contour_excess(&sc, si.root_uv[0], si.root_uv[1]) < -1e-6) {
            inside++;
            CHECK_MSG(si.r <= 1.0f, "strand %u inside its owner's contour with r = %.9g", i, (double)si.r);
        }
        R = test_contour_R(&sc, si.theta);
        pu = sc.center[0] + si.r * R * cos(si.theta);
        pv = sc.center[1] + si.r * R * sin(si.theta);
        CHECK_MSG(fabs(pu - si.root_uv[0]) <= 1e-4 && fabs(pv - si.root_uv[1]) <= 1e-4,
                  "strand %u: centre + r R(theta) (cos, sin) = (%.7f, %.7f), root (%.7f, %.7f)", i, pu, pv, (double)si.root_uv[0],
                  (double)si.root_uv[1]);
    }
    CHECK(inside > view.strand_count / 2);
}

const test_case owner_tests[] = {
    {"owner_leaves_sorted_ranges", owner_leaves_sorted_ranges},
    {"owner_every_inside_root_owned", owner_every_inside_root_owned},
    {"owner_bald_outside_roots", owner_bald_outside_roots},
    {"owner_overlap_keeps_density", owner_overlap_keeps_density},
    {"owner_descends_to_closest_leaf", owner_descends_to_closest_leaf},
    {"owner_polar_coordinates", owner_polar_coordinates},
    {NULL, NULL},
};
