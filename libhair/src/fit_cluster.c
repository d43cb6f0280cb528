/*
 * The fitted tree's clusters, top down: a cluster's strands are split by
 * k-means (k-means++ seeding from the fit's own generator, Lloyd steps) on
 * their shapes, each strand's least-squares control points with its root
 * among them, so that strands that part ways fall apart even where their
 * roots are neighbours; or on their roots' (u, v) alone; or the strands of
 * largest error are set apart, each in a cluster of its own.
 *
 * The split must be one that ownership reproduces: the model decides every
 * strand's leaf by FINDOWNEROFHAIRSTRAND (§4.4, appendix B), which descends
 * the tree choosing, among the siblings whose scalp contour contains the
 * root, the one with the closest centre. Each new cluster gets as its scalp
 * contour the star hull of its roots about their mean (u, v) (the largest
 * distance in the two sectors around each of the 32 samples, so the
 * piecewise-linear contour contains every one), and the strands are then
 * given to the cluster that rule picks; the hulls and centres are remade
 * from the new members and the rule applied again until nothing moves. At
 * that fixed point the rule gives every strand the cluster it is in. If it
 * does not settle, the centres are kept and every strand goes to the
 * nearest (a Voronoi split, which the rule always reproduces, since each
 * cluster's hull contains its own strands).
 */
#include "fit.h"

#define LLOYD_STEPS 12
#define REPAIR_ROUNDS 24
/* the hull's slack against the rounding of the containment test */
#define HULL_SLACK 1e-4f

/* The same squared distance as owner.c's (FINDOWNEROFHAIRSTRAND). */
static float dist2_uv(const hair__scalp_contour *c, float u, float v)
{
    float du = u - c->center[0], dv = v - c->center[1];
    return du * du + dv * dv;
}

static float feature_d2(const float *a, const float *b, uint32_t dims)
{
    float d = 0;
    uint32_t i;
    for (i = 0; i < dims; i++) {
        float e = a[i] - b[i];
        d += e * e;
    }
    return d;
}

/* What the open split's k-means compares of strand s, and how many floats. */
static const float *features_of(const hair_fit_job *f, uint32_t s)
{
    return f->split.mode == FIT__SPLIT_UV ? f->strands[s].uv : f->features + (size_t)s * f->dims;
}

static uint32_t split_dims(const hair_fit_job *f)
{
    return f->split.mode == FIT__SPLIT_UV ? 2 : f->dims;
}

/* k-means++ seeding of the split's k centroids. */
static void seed_centroids(hair_fit_job *f)
{
    const hair__fit_split *sp = &f->split;
    const uint32_t *mem = f->members + sp->first, dims = split_dims(f);
    float *d2 = f->report_scratch;
    uint32_t i, c;
    memcpy(f->centroids, features_of(f, mem[hair__rng_u32(&f->rng) % sp->count]), sizeof(float) * dims);
    for (i = 0; i < sp->count; i++) d2[i] = feature_d2(features_of(f, mem[i]), f->centroids, dims);
    for (c = 1; c < sp->k; c++) {
        double total = 0, pick, acc = 0;
        uint32_t chosen = sp->count - 1;
        for (i = 0; i < sp->count; i++) total += d2[i];
        pick = (double)hair__rng_unit(&f->rng) * total;
        if (total > 0)
            for (i = 0; i < sp->count; i++) {
                acc += d2[i];
                if (acc > pick) {
                    chosen = i;
                    break;
                }
            }
        else
            chosen = hair__rng_u32(&f->rng) % sp->count;
        memcpy(f->centroids + (size_t)c * dims, features_of(f, mem[chosen]), sizeof(float) * dims);
        for (i = 0; i < sp->count; i++) {
            float e = feature_d2(features_of(f, mem[i]), f->centroids + (size_t)c * dims, dims);
            if (e < d2[i]) d2[i] = e;
        }
    }
}

/* Assigns each strand of the split to its nearest centroid; returns the
 * number that changed. */
static uint32_t assign(hair_fit_job *f)
{
    const hair__fit_split *sp = &f->split;
    const uint32_t dims = split_dims(f);
    uint32_t i, c, changed = 0;
    for (i = 0; i < sp->count; i++) {
        const float *x = features_of(f, f->members[sp->first + i]);
        float best = 3.4e38f;
        uint32_t bc = 0;
        for (c = 0; c < sp->k; c++) {
            float e = feature_d2(x, f->centroids + (size_t)c * dims, dims);
            if (e < best) {
                best = e;
                bc = c;
            }
        }
        if (f->labels[i] != bc) changed++;
        f->labels[i] = bc;
    }
    return changed;
}

static void update_centroids(hair_fit_job *f)
{
    const hair__fit_split *sp = &f->split;
    const uint32_t dims = split_dims(f);
    uint32_t i, c, j;
    for (c = 0; c < sp->k; c++) f->sizes[c] = 0;
    for (i = 0; i < sp->count; i++) f->sizes[f->labels[i]]++;
    for (c = 0; c < sp->k; c++)
        if (f->sizes[c])
            for (j = 0; j < dims; j++) f->centroids[(size_t)c * dims + j] = 0;
    for (i = 0; i < sp->count; i++) {
        const float *x = features_of(f, f->members[sp->first + i]);
        float *ct = f->centroids + (size_t)f->labels[i] * dims;
        for (j = 0; j < dims; j++) ct[j] += x[j];
    }
    for (c = 0; c < sp->k; c++)
        if (f->sizes[c])
            for (j = 0; j < dims; j++) f->centroids[(size_t)c * dims + j] /= (float)f->sizes[c];
}

/* ---- realisable splits ------------------------------------------------------- */

/* The clusters' centres (mean (u, v) of their roots), when recentre. */
static void centres(hair_fit_job *f, hair__scalp_contour *hull)
{
    const hair__fit_split *sp = &f->split;
    double acc[FIT__MAX_SPLIT][2];
    uint32_t i, c;
    for (c = 0; c < sp->k; c++) {
        acc[c][0] = acc[c][1] = 0;
        f->sizes[c] = 0;
    }
    for (i = 0; i < sp->count; i++) {
        const hair__fit_strand *st = &f->strands[f->members[sp->first + i]];
        acc[f->labels[i]][0] += st->uv[0];
        acc[f->labels[i]][1] += st->uv[1];
        f->sizes[f->labels[i]]++;
    }
    for (c = 0; c < sp->k; c++) {
        if (!f->sizes[c]) continue;
        hull[c].center[0] = (float)(acc[c][0] / f->sizes[c]);
        hull[c].center[1] = (float)(acc[c][1] / f->sizes[c]);
    }
}

/* Star hulls of the clusters' roots about their centres. */
static void hulls(hair_fit_job *f, hair__scalp_contour *hull)
{
    const hair__fit_split *sp = &f->split;
    float R[FIT__MAX_SPLIT][HAIR_CONTOUR_SAMPLES];
    uint32_t i, c, j;
    for (c = 0; c < sp->k; c++)
        for (j = 0; j < HAIR_CONTOUR_SAMPLES; j++) R[c][j] = 0;
    for (i = 0; i < sp->count; i++) {
        const hair__fit_strand *st = &f->strands[f->members[sp->first + i]];
        float d, th, u;
        c = f->labels[i];
        hair__contour_polar(&hull[c], st->uv[0], st->uv[1], &d, &th);
        u = th * (HAIR_CONTOUR_SAMPLES / HAIR__TWO_PI);
        j = (uint32_t)u;
        if (j >= HAIR_CONTOUR_SAMPLES) j = HAIR_CONTOUR_SAMPLES - 1;
        if (d > R[c][j]) R[c][j] = d;
        if (d > R[c][(j + 1) % HAIR_CONTOUR_SAMPLES]) R[c][(j + 1) % HAIR_CONTOUR_SAMPLES] = d;
    }
    for (c = 0; c < sp->k; c++) {
        double mean = 0;
        if (!f->sizes[c]) continue;
        for (j = 0; j < HAIR_CONTOUR_SAMPLES; j++) {
            R[c][j] = R[c][j] * (1 + HULL_SLACK) + 1e-6f;
            mean += R[c][j];
        }
        hull[c].radius = (float)(mean / HAIR_CONTOUR_SAMPLES);
        for (j = 0; j < HAIR_CONTOUR_SAMPLES; j++) hull[c].offsets[j] = R[c][j] - hull[c].radius;
        hair__scalp_contour_box(&hull[c]);
    }
}

/* The cluster FINDOWNEROFHAIRSTRAND picks among the split's for (u, v), or
 * FIT__NONE when no hull contains it. */
static uint32_t rule(const hair_fit_job *f, const hair__scalp_contour *hull, float u, float v)
{
    uint32_t c, best = FIT__NONE;
    float bd = 3.4e38f;
    for (c = 0; c < f->split.k; c++) {
        if (!f->sizes[c] || !hair__contour_contains(&hull[c], u, v)) continue;
        {
            float d = dist2_uv(&hull[c], u, v);
            if (d < bd) {
                bd = d;
                best = c;
            }
        }
    }
    return best;
}

/* Relabels until the rule reproduces the labels; returns 1 when it does. */
static int repair(hair_fit_job *f, hair__scalp_contour *hull)
{
    const hair__fit_split *sp = &f->split;
    uint32_t round, i;
    for (round = 0; round < REPAIR_ROUNDS; round++) {
        uint32_t changed = 0;
        centres(f, hull);
        hulls(f, hull);
        for (i = 0; i < sp->count; i++) {
            const hair__fit_strand *st = &f->strands[f->members[sp->first + i]];
            uint32_t w = rule(f, hull, st->uv[0], st->uv[1]);
            if (w != FIT__NONE && w != f->labels[i]) {
                f->labels[i] = w;
                changed++;
            }
        }
        if (!changed) return 1;
    }
    return 0;
}

/* The Voronoi split of the current centres, with hulls about them. */
static void voronoi(hair_fit_job *f, hair__scalp_contour *hull)
{
    const hair__fit_split *sp = &f->split;
    uint32_t i, c;
    int live[FIT__MAX_SPLIT];
    for (c = 0; c < sp->k; c++) live[c] = f->sizes[c] != 0;
    for (i = 0; i < sp->count; i++) {
        const hair__fit_strand *st = &f->strands[f->members[sp->first + i]];
        float bd = 3.4e38f;
        uint32_t bc = f->labels[i];
        for (c = 0; c < sp->k; c++) {
            float d;
            if (!live[c]) continue;
            d = dist2_uv(&hull[c], st->uv[0], st->uv[1]);
            if (d < bd) {
                bd = d;
                bc = c;
            }
        }
        f->labels[i] = bc;
    }
    for (c = 0; c < sp->k; c++) f->sizes[c] = 0;
    for (i = 0; i < sp->count; i++) f->sizes[f->labels[i]]++;
    hulls(f, hull);
}

/* ---- the split as steps ------------------------------------------------------------ */

/* The errors of node's strands in descending order into scratch (the
 * k-th largest found by selection, the ones above it gathered). */
static float kth_largest_error(hair_fit_job *f, uint32_t first, uint32_t count, uint32_t k)
{
    uint32_t i;
    for (i = 0; i < count; i++) f->report_scratch[i] = -f->strands[f->members[first + i]].err;
    return -hair__fit_select(f->report_scratch, count, k);
}

uint32_t hair__fit_outliers(hair_fit_job *f, uint32_t node, uint32_t k)
{
    const hair__fit_node *nd = &f->nodes[node];
    uint32_t i, j = 0;
    float median, cut, above = 0;
    if (nd->count < 3 || k < 2) return 0;
    median = kth_largest_error(f, nd->first, nd->count, nd->count / 2);
    /* outliers: far above the node's typical strand and the tolerance */
    cut = 3 * median > 2 * f->tolerance ? 3 * median : 2 * f->tolerance;
    for (i = 0; i < nd->count; i++) {
        float e = f->strands[f->members[nd->first + i]].err;
        if (e > cut) {
            above += e;
            j++;
        }
    }
    /* worth it when a few strands carry most of the error */
    if (!j || j > k - 1 || above < 0.5f * nd->err_sum) return 0;
    return j;
}

void hair__fit_split_begin(hair_fit_job *f, uint32_t node, uint32_t first, uint32_t count, uint32_t k, uint32_t depth, uint32_t mode)
{
    hair__fit_split *sp = &f->split;
    uint32_t i;
    sp->mode = mode;
    sp->node = node;
    sp->first = first;
    sp->count = count;
    sp->k = k < count ? k : count;
    if (sp->k > FIT__MAX_SPLIT) sp->k = FIT__MAX_SPLIT;
    sp->iteration = 0;
    sp->depth = depth;
    for (i = 0; i < count; i++) f->labels[i] = FIT__NONE;
    if (mode == FIT__SPLIT_OUTLIERS) {
        /* the k - 1 worst strands each alone (a contour centred on its own
         * root wins it under the closest-centre rule), the rest together */
        float cut = kth_largest_error(f, first, count, sp->k - 2);
        uint32_t next = 1;
        for (i = 0; i < count; i++) {
            float e = f->strands[f->members[first + i]].err;
            f->labels[i] = e >= cut && next < sp->k ? next++ : 0;
        }
        sp->iteration = LLOYD_STEPS; /* no k-means */
    } else {
        seed_centroids(f);
        assign(f);
    }
    f->split_open = 1;
}

/* Makes the split's clusters into nodes (members reordered by cluster);
 * returns how many. */
static uint32_t make_nodes(hair_fit_job *f, const hair__scalp_contour *hull)
{
    hair__fit_split *sp = &f->split;
    uint32_t c, i, at, made = 0, prev = FIT__NONE;
    uint32_t start[FIT__MAX_SPLIT], node_of[FIT__MAX_SPLIT];
    for (c = 0, at = 0; c < sp->k; c++) {
        start[c] = at;
        at += f->sizes[c];
    }
    for (i = 0; i < sp->count; i++) f->scratch_u32[start[f->labels[i]]++] = f->members[sp->first + i];
    memcpy(f->members + sp->first, f->scratch_u32, sizeof(uint32_t) * sp->count);
    for (c = 0, at = sp->first; c < sp->k; c++) {
        hair__fit_node *nd;
        node_of[c] = FIT__NONE;
        if (!f->sizes[c]) continue;
        node_of[c] = f->node_count;
        nd = &f->nodes[f->node_count++];
        memset(nd, 0, sizeof *nd);
        nd->parent = sp->node;
        nd->first_child = nd->next_sibling = FIT__NONE;
        nd->depth = sp->depth;
        nd->first = at;
        nd->count = f->sizes[c];
        nd->contour = hull[c];
        at += f->sizes[c];
        if (prev != FIT__NONE) f->nodes[prev].next_sibling = node_of[c];
        else if (sp->node != FIT__NONE) f->nodes[sp->node].first_child = node_of[c];
        prev = node_of[c];
        made++;
    }
    return made;
}

int hair__fit_split_step(hair_fit_job *f, uint32_t *cost)
{
    hair__fit_split *sp = &f->split;
    hair__scalp_contour hull[FIT__MAX_SPLIT];
    uint32_t c, live = 0;
    if (sp->iteration < LLOYD_STEPS) {
        uint32_t changed;
        update_centroids(f);
        changed = assign(f);
        sp->iteration = changed ? sp->iteration + 1 : LLOYD_STEPS;
        *cost = 1 + sp->count * sp->k * split_dims(f) / 64;
        return 0;
    }
    /* the k-means clusters made realisable by ownership */
    for (c = 0; c < sp->k; c++) f->sizes[c] = 0;
    for (c = 0; c < sp->count; c++) f->sizes[f->labels[c]]++;
    if (!repair(f, hull)) voronoi(f, hull);
    for (c = 0; c < sp->k; c++) live += f->sizes[c] != 0;
    *cost = 1 + sp->count * sp->k / 4;
    f->split_open = 0;
    if (live < 2 && sp->node != FIT__NONE) return 1; /* no split: the caller marks the node final */
    make_nodes(f, hull);
    return 1;
}

uint32_t hair__fit_find_leaf(const hair_fit_job *f, float u, float v)
{
    uint32_t owner = FIT__NONE, level = f->node_count ? 0 : FIT__NONE;
    while (level != FIT__NONE) {
        uint32_t s, best = FIT__NONE;
        float bd = 3.4e38f;
        for (s = level; s != FIT__NONE; s = f->nodes[s].next_sibling) {
            const hair__scalp_contour *c = &f->nodes[s].contour;
            if (hair__contour_contains(c, u, v)) {
                float d = dist2_uv(c, u, v);
                if (d < bd) {
                    bd = d;
                    best = s;
                }
            }
        }
        if (best == FIT__NONE) break;
        owner = best;
        level = f->nodes[best].first_child;
    }
    return owner;
}
