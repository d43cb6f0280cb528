/*
 * Closest point transform of a head mesh (paper §5.4, after Mauch 2000) and
 * penetration avoidance by equation 6, p_new = p - D(p) grad D(p).
 *
 * Build, on a regular grid of nodes:
 *  1. exact band: every triangle scans the nodes of its bounding box grown
 *     by `band` voxels and keeps, per node, the nearest triangle (Mauch's
 *     characteristic regions replaced by boxes: simpler, the same result in
 *     the band);
 *  2. sign of each band node from the angle-weighted pseudonormal of its
 *     closest feature (face, edge or vertex; Baerentzen & Aanaes 2005);
 *     an open mesh needs more: the pseudonormal of a rim says nothing about
 *     the far side of the hole, and no band covers the hole, so a sign
 *     copied across it would be wrong. Every node whose closest triangle
 *     touches a hole's boundary loop is therefore classified against the
 *     loop's virtual planar cap (mesh.c): inside when it projects into the
 *     loop's polygon on the cap's inner side. Measured on the ICT head (open
 *     at neck, mouth and eyes) this agrees with the generalized winding
 *     number (Jacobson et al. 2013, > 1/2 inside) wherever that number is
 *     not within 0.1 of 1/2, where pseudonormals alone get whole regions
 *     below the neck and behind the eyes wrong;
 *  3. the closest points carried to every other node by a forward and a
 *     backward raster sweep over the 26-neighbourhood (vector distance
 *     propagation, Danielsson 1980), each node inheriting its neighbour's
 *     closest point and sign when that point is nearer;
 *  4. D = sign |p - cp| at every node, one float a node, written over the
 *     start of the build's scratch: the grid queries read is 4 bytes a node
 *     (8 MB at 128^3), a cell's 8 nodes 4 pairs of adjacent floats.
 * Queries interpolate D trilinearly from the 8 nodes around p, and the
 * gradient is that interpolant's own derivative (in each cell, the
 * trilinear D's partial derivatives): one cell, 4 loads of 8 bytes, no
 * branch but the bounds test. (Until this layout the nodes also stored the
 * unit gradient sign (p - cp) / |p - cp|, interpolated like D: 16 bytes a
 * node, 4 to 8 cache lines a lookup instead of 4 to 5.)
 */
#include "geom.h"
#include "curve.h"
#include "vec.h"

#define BAND_BIT 0x40000000u
#define INSIDE_BIT 0x80000000u
#define TRI_MASK 0x3FFFFFFFu
#define FAR2 1e30f
#define PUSH_ITERATIONS 8

void hair_cpt_desc_init(hair_cpt_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->nx = d->ny = d->nz = 64;
    d->padding = 2.0f;
    d->band = 2.0f;
}

/* desc with defaults for its zero fields; NULL or a static error string. */
static const char *resolve(const hair_cpt_desc *desc, hair_cpt_desc *out)
{
    hair_cpt_desc d;
    if (!desc) return "desc is NULL";
    if (desc->struct_size < 16) return "struct_size is too small: call hair_cpt_desc_init";
    memset(&d, 0, sizeof d);
    memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    if (!d.nx) d.nx = 64;
    if (!d.ny) d.ny = 64;
    if (!d.nz) d.nz = 64;
    if (desc->struct_size <= offsetof(hair_cpt_desc, padding)) d.padding = 2.0f;
    if (d.band == 0) d.band = 2.0f;
    if (d.nx < 2 || d.nx > 2048) return "nx must be in 2..2048";
    if (d.ny < 2 || d.ny > 2048) return "ny must be in 2..2048";
    if (d.nz < 2 || d.nz > 2048) return "nz must be in 2..2048";
    if ((uint64_t)d.nx * d.ny * d.nz > HAIR_CPT_MAX_NODES) return "nx * ny * nz exceeds HAIR_CPT_MAX_NODES";
    if (!hair__finite_n(d.bounds_min, 3) || !hair__finite_n(d.bounds_max, 3)) return "bounds_min or bounds_max is not finite";
    if (!hair__finite(d.padding) || d.padding < 0 || d.padding > 1e4f) return "padding must be in [0, 1e4] cm";
    if (!hair__finite(d.band) || d.band < 1 || d.band > 16) return "band must be in [1, 16] voxels";
    *out = d;
    return NULL;
}

const char *hair_cpt_desc_error(const hair_cpt_desc *desc)
{
    hair_cpt_desc d;
    return resolve(desc, &d);
}

#define ALIGN_UP(x) (((x) + (HAIR__ALIGN - 1)) & ~(size_t)(HAIR__ALIGN - 1))

static size_t layout(const hair_cpt_desc *d, size_t *nodes_at, size_t *tri_at)
{
    size_t n = (size_t)d->nx * d->ny * d->nz, at = ALIGN_UP(sizeof(hair_cpt));
    *nodes_at = at;
    at = ALIGN_UP(at + n * 4 * sizeof(float));
    *tri_at = at;
    at = ALIGN_UP(at + n * sizeof(uint32_t));
    return at + HAIR__ALIGN;
}

size_t hair_cpt_size(const hair_cpt_desc *desc)
{
    hair_cpt_desc d;
    size_t a, b;
    if (resolve(desc, &d)) return 0;
    return layout(&d, &a, &b);
}

static void set_stats(hair_cpt *c)
{
    int i;
    memset(&c->stats, 0, sizeof c->stats);
    c->stats.struct_size = (uint32_t)sizeof c->stats;
    c->stats.nx = c->n[0];
    c->stats.ny = c->n[1];
    c->stats.nz = c->n[2];
    for (i = 0; i < 3; i++) {
        c->stats.bounds_min[i] = c->origin[i];
        c->stats.bounds_max[i] = c->origin[i] + c->spacing[i] * (float)(c->n[i] - 1);
        c->stats.voxel[i] = c->spacing[i];
    }
}

hair_result hair_cpt_init(const hair_cpt_desc *desc, void *mem, size_t bytes, hair_cpt **out)
{
    hair_cpt_desc d;
    size_t need, nodes_at, tri_at;
    unsigned char *base;
    hair_cpt *c;
    if (out) *out = NULL;
    if (!mem || !out || resolve(desc, &d)) return HAIR_E_ARGUMENT;
    need = layout(&d, &nodes_at, &tri_at);
    if (bytes < need) return HAIR_E_MEMORY;
    base = (unsigned char *)mem + ((HAIR__ALIGN - ((uintptr_t)mem & (HAIR__ALIGN - 1))) & (HAIR__ALIGN - 1));
    c = (hair_cpt *)(void *)base;
    memset(c, 0, sizeof *c);
    c->magic = HAIR__CPT_MAGIC;
    c->desc = d;
    c->n[0] = d.nx;
    c->n[1] = d.ny;
    c->n[2] = d.nz;
    c->node_count = (size_t)d.nx * d.ny * d.nz;
    c->nodes = (float *)(void *)(base + nodes_at);
    c->tri = (uint32_t *)(void *)(base + tri_at);
    set_stats(c);
    *out = c;
    return HAIR_OK;
}

const char *hair_cpt_message(const hair_cpt *c)
{
    return hair__cpt_valid(c) ? c->message : "";
}

void hair_cpt_get_stats(const hair_cpt *c, hair_cpt_stats *out)
{
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (hair__cpt_valid(c)) *out = c->stats;
}

/* ---- build ----------------------------------------------------------------- */

static const float *vtx(const hair_mesh *m, uint32_t t, int k)
{
    return m->positions + 3 * (size_t)m->indices[3 * (size_t)t + (size_t)k];
}

static void face_normal(const hair_mesh *m, uint32_t t, float n[3])
{
    hair__mesh_tri_cross(m, t, n);
    hair__normalize3(n);
}

/* 1 when x, projected on the cap plane of loop l, lies inside the loop's
 * polygon (even-odd rule). */
static int in_loop(const hair_mesh *m, uint32_t l, const float x[3])
{
    const float *c = m->loop_center + 3 * (size_t)l, *nrm = m->loop_normal + 3 * (size_t)l;
    static const float ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    float u[3], b[3], d[3], pu, pb;
    uint32_t v, w, n, k;
    int in = 0;
    hair__perpendicular(nrm, nrm[0] * nrm[0] < 0.5f ? ex : ey, u);
    hair__cross3(nrm, u, b);
    for (k = 0; k < 3; k++) d[k] = x[k] - c[k];
    pu = hair__dot3(d, u);
    pb = hair__dot3(d, b);
    v = m->loop_first[l];
    for (n = 0; n < m->loop_len[l]; n++, v = w) {
        const float *P = m->positions + 3 * (size_t)v, *Q;
        float e[3], f[3], au, ab, bu, bb;
        w = m->bnext[v];
        Q = m->positions + 3 * (size_t)w;
        for (k = 0; k < 3; k++) {
            e[k] = P[k] - c[k];
            f[k] = Q[k] - c[k];
        }
        au = hair__dot3(e, u);
        ab = hair__dot3(e, b);
        bu = hair__dot3(f, u);
        bb = hair__dot3(f, b);
        if ((ab > pb) != (bb > pb) && pu < au + (pb - ab) * (bu - au) / (bb - ab)) in = !in;
    }
    return in;
}

/* 1 when the segment p-q passes through the cap of loop l. */
static int crosses_cap(const hair_mesh *m, uint32_t l, const float p[3], const float q[3])
{
    const float *c = m->loop_center + 3 * (size_t)l, *nrm = m->loop_normal + 3 * (size_t)l;
    float hp = nrm[0] * (p[0] - c[0]) + nrm[1] * (p[1] - c[1]) + nrm[2] * (p[2] - c[2]);
    float hq = nrm[0] * (q[0] - c[0]) + nrm[1] * (q[1] - c[1]) + nrm[2] * (q[2] - c[2]), x[3], s;
    int k;
    if ((hp > 0) == (hq > 0)) return 0;
    s = hp / (hp - hq);
    for (k = 0; k < 3; k++) x[k] = p[k] + s * (q[k] - p[k]);
    return in_loop(m, l, x);
}

/* The capped loop a closest feature (f of triangle t) lies on, or NONE. */
static uint32_t rim_loop(const hair_mesh *m, uint32_t t, int f)
{
    const uint32_t *ix = m->indices + 3 * (size_t)t;
    if (f >= 4) return m->loop_of[ix[f - 4]];
    if (f >= 1 && m->neighbors[3 * (size_t)t + (size_t)(f - 1)] == HAIR__NONE) {
        uint32_t a = m->loop_of[ix[f - 1]], b = m->loop_of[ix[f % 3]];
        return a == b ? a : HAIR__NONE;
    }
    return HAIR__NONE;
}

/* 1 when the node at p, whose closest point cp lies on feature f of
 * triangle t, is inside. */
static int inside_at(const hair_mesh *m, uint32_t t, int f, const float p[3], const float cp[3])
{
    float d[3], n[3];
    int i;
    for (i = 0; i < 3; i++) d[i] = p[i] - cp[i];
    face_normal(m, t, n);
    if (f >= 1 && f <= 3) {
        uint32_t nb = m->neighbors[3 * (size_t)t + (size_t)(f - 1)];
        float n2[3];
        /* a rim edge: its face alone (the cap rule decides later) */
        if (nb == HAIR__NONE) return hair__dot3(d, n) < 0;
        face_normal(m, nb, n2);
        for (i = 0; i < 3; i++) n[i] += n2[i];
    } else if (f >= 4) {
        uint32_t v = m->indices[3 * (size_t)t + (size_t)(f - 4)];
        memcpy(n, m->normals + 3 * (size_t)v, sizeof n);
    }
    return hair__dot3(d, n) < 0;
}

static void node_pos(const hair_cpt *c, uint32_t i, uint32_t j, uint32_t k, float p[3])
{
    p[0] = c->origin[0] + c->spacing[0] * (float)i;
    p[1] = c->origin[1] + c->spacing[1] * (float)j;
    p[2] = c->origin[2] + c->spacing[2] * (float)k;
}

static int progress_cancel(hair_progress_fn fn, void *user, float f)
{
    return fn && fn(user, f) != 0;
}

/* One raster sweep: forward (dir = 1) or backward (dir = -1). */
static void sweep(hair_cpt *c, int dir)
{
    const int nx = (int)c->n[0], ny = (int)c->n[1], nz = (int)c->n[2];
    int off[13][3], no = 0, dx, dy, dz, i, j, k;
    /* the 13 neighbours that precede a node in this sweep's order */
    for (dz = -1; dz <= 1; dz++)
        for (dy = -1; dy <= 1; dy++)
            for (dx = -1; dx <= 1; dx++) {
                int before = dz < 0 || (dz == 0 && (dy < 0 || (dy == 0 && dx < 0)));
                if (!before) continue;
                off[no][0] = dx * dir;
                off[no][1] = dy * dir;
                off[no][2] = dz * dir;
                no++;
            }
    for (k = dir > 0 ? 0 : nz - 1; k >= 0 && k < nz; k += dir)
        for (j = dir > 0 ? 0 : ny - 1; j >= 0 && j < ny; j += dir)
            for (i = dir > 0 ? 0 : nx - 1; i >= 0 && i < nx; i += dir) {
                size_t idx = ((size_t)k * (size_t)ny + (size_t)j) * (size_t)nx + (size_t)i;
                float p[3], *nd = c->nodes + 4 * idx;
                int q;
                if (c->tri[idx] != HAIR__NONE && (c->tri[idx] & BAND_BIT)) continue;
                node_pos(c, (uint32_t)i, (uint32_t)j, (uint32_t)k, p);
                for (q = 0; q < no; q++) {
                    int a = i + off[q][0], b = j + off[q][1], e = k + off[q][2];
                    size_t n;
                    const float *cp;
                    float d[3], d2;
                    if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz) continue;
                    n = ((size_t)e * (size_t)ny + (size_t)b) * (size_t)nx + (size_t)a;
                    if (c->tri[n] == HAIR__NONE) continue;
                    cp = c->nodes + 4 * n + 1;
                    d[0] = p[0] - cp[0];
                    d[1] = p[1] - cp[1];
                    d[2] = p[2] - cp[2];
                    d2 = hair__dot3(d, d);
                    if (d2 < nd[0]) {
                        nd[0] = d2;
                        nd[1] = cp[0];
                        nd[2] = cp[1];
                        nd[3] = cp[2];
                        c->tri[idx] = c->tri[n] & ~BAND_BIT;
                    }
                }
            }
}

hair_result hair_cpt_build(hair_cpt *c, const hair_mesh *m, hair_progress_fn progress, void *user)
{
    uint32_t t, i, j, k, a;
    size_t idx;
    float band_w = 0, band_w2;
    if (!hair__cpt_valid(c)) return HAIR_E_ARGUMENT;
    c->built = 0;
    memset(c->nodes, 0, c->node_count * 4 * sizeof(float));
    if (!m || m->magic != HAIR__MESH_MAGIC) return hair__fail(HAIR__MSG(c), HAIR_E_ARGUMENT, "hair_cpt_build: mesh is NULL or not a hair_mesh");
    if (!m->triangle_count) return hair__fail(HAIR__MSG(c), HAIR_E_ARGUMENT, "hair_cpt_build: the mesh is empty");
    /* the grid's box */
    {
        const hair_cpt_desc *d = &c->desc;
        int given = d->bounds_max[0] > d->bounds_min[0] && d->bounds_max[1] > d->bounds_min[1] && d->bounds_max[2] > d->bounds_min[2];
        for (a = 0; a < 3; a++) {
            float lo = given ? d->bounds_min[a] : m->bounds_min[a] - d->padding;
            float hi = given ? d->bounds_max[a] : m->bounds_max[a] + d->padding;
            c->origin[a] = lo;
            c->spacing[a] = (hi - lo) / (float)(c->n[a] - 1);
            if (!(c->spacing[a] > 0) || !hair__finite(c->spacing[a]))
                return hair__fail(HAIR__MSG(c), HAIR_E_ARGUMENT, "hair_cpt_build: the grid's box has no extent along axis %u (%g..%g cm)", a, (double)lo, (double)hi);
            c->inv_spacing[a] = 1.0f / c->spacing[a];
            c->hi[a] = (float)(c->n[a] - 1);
            if (c->spacing[a] > band_w) band_w = c->spacing[a];
        }
        band_w *= d->band;
        band_w2 = band_w * band_w;
    }
    set_stats(c);
    for (idx = 0; idx < c->node_count; idx++) {
        c->nodes[4 * idx] = FAR2;
        c->tri[idx] = HAIR__NONE;
    }
    if (progress_cancel(progress, user, 0)) goto cancelled;

    /* 1. exact band */
    for (t = 0; t < m->triangle_count; t++) {
        const float *A = vtx(m, t, 0), *B = vtx(m, t, 1), *C = vtx(m, t, 2);
        uint32_t lo[3], hi[3];
        float n[3], off;
        int skip = 0;
        face_normal(m, t, n);
        off = hair__dot3(n, A);
        for (a = 0; a < 3; a++) {
            float mn = A[a] < B[a] ? A[a] : B[a], mx = A[a] > B[a] ? A[a] : B[a], fl, fh;
            if (C[a] < mn) mn = C[a];
            if (C[a] > mx) mx = C[a];
            fl = (mn - band_w - c->origin[a]) * c->inv_spacing[a];
            fh = (mx + band_w - c->origin[a]) * c->inv_spacing[a];
            if (fh < 0 || fl > c->hi[a]) skip = 1;
            if (fl < 0) fl = 0;
            if (fh > c->hi[a]) fh = c->hi[a];
            lo[a] = (uint32_t)(fl + 0.999999f);
            if (lo[a] > c->n[a] - 1) lo[a] = c->n[a] - 1;
            hi[a] = (uint32_t)fh;
        }
        if (skip) continue;
        for (k = lo[2]; k <= hi[2]; k++)
            for (j = lo[1]; j <= hi[1]; j++) {
                float p[3];
                node_pos(c, lo[0], j, k, p);
                for (i = lo[0]; i <= hi[0]; i++, p[0] += c->spacing[0]) {
                    float h = hair__dot3(n, p) - off, d2;
                    idx = ((size_t)k * c->n[1] + j) * c->n[0] + i;
                    /* the plane is nearer than the triangle: cheap rejects */
                    if (h * h >= c->nodes[4 * idx] || h * h > band_w2) continue;
                    d2 = hair__closest_on_triangle(p, A, B, C, 0, 0);
                    if (d2 < c->nodes[4 * idx]) {
                        c->nodes[4 * idx] = d2;
                        c->tri[idx] = t;
                    }
                }
            }
        if ((t & 1023) == 1023 && progress_cancel(progress, user, 0.6f * (float)t / (float)m->triangle_count)) goto cancelled;
    }

    /* 2. closest points and signs of the band */
    c->stats.band_nodes = c->stats.rim_nodes = 0;
    for (k = 0; k < c->n[2]; k++) {
        for (j = 0; j < c->n[1]; j++)
            for (i = 0; i < c->n[0]; i++) {
                float p[3], cp[3], d2, *nd;
                int f;
                idx = ((size_t)k * c->n[1] + j) * c->n[0] + i;
                t = c->tri[idx];
                if (t == HAIR__NONE) continue;
                nd = c->nodes + 4 * idx;
                if (nd[0] > band_w2) {
                    nd[0] = FAR2;
                    c->tri[idx] = HAIR__NONE;
                    continue;
                }
                node_pos(c, i, j, k, p);
                d2 = hair__closest_on_triangle(p, vtx(m, t, 0), vtx(m, t, 1), vtx(m, t, 2), cp, &f);
                nd[0] = d2;
                memcpy(nd + 1, cp, sizeof cp);
                c->tri[idx] = t | BAND_BIT | (d2 > 0 && inside_at(m, t, f, p, cp) ? INSIDE_BIT : 0);
                c->stats.band_nodes++;
            }
        if (progress_cancel(progress, user, 0.6f + 0.2f * (float)(k + 1) / (float)c->n[2])) goto cancelled;
    }

    /* 3. propagation beyond the band */
    sweep(c, 1);
    if (progress_cancel(progress, user, 0.87f)) goto cancelled;
    sweep(c, -1);
    if (progress_cancel(progress, user, 0.94f)) goto cancelled;

    /* 4. D, written over the start of the scratch: node idx's D goes to
     * nodes[idx], which is in the scratch of node idx / 4, read already
     * (and node 0 reads its own before writing it) */
    c->stats.inside_nodes = 0;
    for (k = 0; k < c->n[2]; k++)
        for (j = 0; j < c->n[1]; j++)
            for (i = 0; i < c->n[0]; i++) {
                float p[3], *nd, s;
                idx = ((size_t)k * c->n[1] + j) * c->n[0] + i;
                nd = c->nodes + 4 * idx;
                t = c->tri[idx];
                if (t == HAIR__NONE) { /* the mesh lies outside the grid */
                    c->nodes[idx] = HAIR_CPT_FAR;
                    continue;
                }
                node_pos(c, i, j, k, p);
                if (m->loop_count) {
                    /* an open mesh: a sign copied from a neighbour may come
                     * through a hole, so every node is signed again from its
                     * own closest feature, as the capped mesh would be */
                    uint32_t tt = t & TRI_MASK, l, q;
                    float cp[3];
                    int f, in;
                    nd[0] = hair__closest_on_triangle(p, vtx(m, tt, 0), vtx(m, tt, 1), vtx(m, tt, 2), cp, &f);
                    memcpy(nd + 1, cp, sizeof cp);
                    l = rim_loop(m, tt, f);
                    if (l != HAIR__NONE && in_loop(m, l, p)) {
                        /* closest to the rim and over the hole: the cap decides */
                        const float *cc = m->loop_center + 3 * (size_t)l, *cn = m->loop_normal + 3 * (size_t)l;
                        in = cn[0] * (p[0] - cc[0]) + cn[1] * (p[1] - cc[1]) + cn[2] * (p[2] - cc[2]) < 0;
                        c->stats.rim_nodes++;
                    } else {
                        if (l == HAIR__NONE) in = nd[0] > 0 && inside_at(m, tt, f, p, cp);
                        else {
                            /* on the rim, off the hole: the capped mesh's
                             * pseudonormal, the cap's normal included */
                            float n[3], dd[3];
                            const float *cn = m->loop_normal + 3 * (size_t)l;
                            if (f >= 4) memcpy(n, m->normals + 3 * (size_t)m->indices[3 * (size_t)tt + (size_t)(f - 4)], sizeof n);
                            else face_normal(m, tt, n);
                            for (q = 0; q < 3; q++) {
                                n[q] += cn[q];
                                dd[q] = p[q] - cp[q];
                            }
                            in = hair__dot3(dd, n) < 0;
                        }
                        /* a cap between the node and its closest point */
                        for (q = 0; q < m->loop_count; q++)
                            if (q != l && crosses_cap(m, q, p, cp)) in = !in;
                    }
                    t = tt | (in ? INSIDE_BIT : 0);
                }
                s = (t & INSIDE_BIT) ? -1.0f : 1.0f;
                c->nodes[idx] = s * sqrtf(nd[0]);
                if (s < 0) c->stats.inside_nodes++;
            }
    c->built = 1;
    c->message[0] = 0;
    if (progress) progress(user, 1.0f);
    return HAIR_OK;
cancelled:
    memset(c->nodes, 0, c->node_count * 4 * sizeof(float));
    return hair__fail(HAIR__MSG(c), HAIR_E_STATE, "hair_cpt_build: cancelled by the progress callback");
}

/* ---- queries ----------------------------------------------------------------- */

/* The cell of p: its lowest node and p's fractions in it; 0 for points
 * outside the grid (NaN included). */
static inline int cell_locate(const hair_cpt *c, const float p[3], const float **n0, float t[3])
{
    float fx = (p[0] - c->origin[0]) * c->inv_spacing[0];
    float fy = (p[1] - c->origin[1]) * c->inv_spacing[1];
    float fz = (p[2] - c->origin[2]) * c->inv_spacing[2];
    uint32_t ix, iy, iz;
    /* also false for NaN */
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx <= c->hi[0] && fy <= c->hi[1] && fz <= c->hi[2])) return 0;
    /* 0 <= f <= n - 1 < 2^31: the signed conversions are exact, and shorter */
    ix = (uint32_t)(int32_t)fx;
    iy = (uint32_t)(int32_t)fy;
    iz = (uint32_t)(int32_t)fz;
    if (ix > c->n[0] - 2) ix = c->n[0] - 2;
    if (iy > c->n[1] - 2) iy = c->n[1] - 2;
    if (iz > c->n[2] - 2) iz = c->n[2] - 2;
    t[0] = fx - (float)(int32_t)ix;
    t[1] = fy - (float)(int32_t)iy;
    t[2] = fz - (float)(int32_t)iz;
    *n0 = c->nodes + (((size_t)iz * c->n[1] + iy) * c->n[0] + ix);
    return 1;
}

/* Trilinear D of a located cell and its gradient, the derivative of the
 * same interpolant, into r = (D, dD/dx, dD/dy, dD/dz): lerps along x, then
 * y, then z; d/dx lerps the x differences along y and z, d/dy the y
 * differences of the x lerps along z, d/dz is the last difference. */
static inline void cell_interp(const hair_cpt *c, const float *n0, const float t[3], float r[4])
{
    const size_t sy = c->n[0], sz = sy * c->n[1];
    const float *n1 = n0 + sy, *n2 = n0 + sz, *n3 = n2 + sy;
    const float tx = t[0], ty = t[1], tz = t[2];
    const float d00 = n0[1] - n0[0], d10 = n1[1] - n1[0], d01 = n2[1] - n2[0], d11 = n3[1] - n3[0];
    const float x00 = n0[0] + tx * d00, x10 = n1[0] + tx * d10, x01 = n2[0] + tx * d01, x11 = n3[0] + tx * d11;
    const float y0 = x10 - x00, y1 = x11 - x01;
    const float a = x00 + ty * y0, b = x01 + ty * y1;
    const float e0 = d00 + ty * (d10 - d00), e1 = d01 + ty * (d11 - d01);
    r[0] = a + tz * (b - a);
    r[1] = (e0 + tz * (e1 - e0)) * c->inv_spacing[0];
    r[2] = (y0 + tz * (y1 - y0)) * c->inv_spacing[1];
    r[3] = (b - a) * c->inv_spacing[2];
}

static void far_value(float *d, float grad[3])
{
    if (d) *d = HAIR_CPT_FAR;
    if (grad) grad[0] = grad[1] = grad[2] = 0;
}

int32_t hair_cpt_query(const hair_cpt *c, const float p[3], float *d, float grad[3])
{
    const float *n0;
    float t[3], r[4];
    if (!c || !p || !c->built || !cell_locate(c, p, &n0, t)) {
        far_value(d, grad);
        return 0;
    }
    cell_interp(c, n0, t, r);
    if (d) *d = r[0];
    if (grad) {
        grad[0] = r[1];
        grad[1] = r[2];
        grad[2] = r[3];
    }
    return 1;
}

/* hair_cpt_query_points works in blocks of points: it locates the next
 * block, prefetching the cache lines of its cells, while it interpolates
 * this one, so that a block's memory latency overlaps a block's arithmetic.
 * Only the copy out writes through the caller's pointers, so the fields of
 * *c, which those pointers could alias, are read again once a block, not
 * once a point, and the interpolation stores into r, 4 floats a point, where
 * the compiler sees each lerp as one vector subtract, multiply and add. */
#ifndef QUERY_BLOCK
#define QUERY_BLOCK 16
#endif

/* A prefetch is a hint: without one the results are the same, only slower
 * on random points. Each of a cell's 4 node pairs spans 8 bytes, one cache
 * line or (one time in 16) two. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(HAIR_CPT_NO_PREFETCH)
#define PREFETCH_PAIR(a) (__builtin_prefetch(a), __builtin_prefetch((a) + 1))
#else
#define PREFETCH_PAIR(a) ((void)(a))
#endif

/* Locates points[0 .. nb - 1] into n0 (NULL when outside) and t; returns how
 * many are inside. */
static inline uint32_t locate_block(const hair_cpt *c, const float *points, size_t stride, uint32_t nb, const float **n0, float *t)
{
    const size_t sy = c->n[0], sz = sy * c->n[1];
    uint32_t j, n_in = 0;
    for (j = 0; j < nb; j++) {
        if (cell_locate(c, points + j * stride, &n0[j], t + 3 * j)) {
            PREFETCH_PAIR(n0[j]);
            PREFETCH_PAIR(n0[j] + sy);
            PREFETCH_PAIR(n0[j] + sz);
            PREFETCH_PAIR(n0[j] + sz + sy);
            n_in++;
        } else {
            n0[j] = NULL;
        }
    }
    return n_in;
}

hair_result hair_cpt_query_points(const hair_cpt *c, const float *points, uint32_t count, uint32_t stride_floats, float *d, float *grad,
                                  uint32_t *inside)
{
    const float *n0[2][QUERY_BLOCK];
    float t[2][3 * QUERY_BLOCK], r[4 * QUERY_BLOCK];
    const size_t stride = stride_floats;
    uint32_t i0, j, b = 0, n_in = 0;
    if (inside) *inside = 0;
    if (!c || (count && !points) || stride_floats < 3) return HAIR_E_ARGUMENT;
    if (!c->built) {
        for (i0 = 0; i0 < count; i0++) far_value(d ? d + i0 : NULL, grad ? grad + 3 * (size_t)i0 : NULL);
        return HAIR_OK;
    }
    if (count) n_in = locate_block(c, points, stride, count < QUERY_BLOCK ? count : QUERY_BLOCK, n0[0], t[0]);
    for (i0 = 0; i0 < count; i0 += QUERY_BLOCK, b ^= 1) {
        const uint32_t nb = count - i0 < QUERY_BLOCK ? count - i0 : QUERY_BLOCK, i1 = i0 + nb;
        if (i1 < count) {
            const uint32_t nb1 = count - i1 < QUERY_BLOCK ? count - i1 : QUERY_BLOCK;
            n_in += locate_block(c, points + i1 * stride, stride, nb1, n0[b ^ 1], t[b ^ 1]);
        }
        for (j = 0; j < nb; j++) {
            if (n0[b][j]) {
                cell_interp(c, n0[b][j], t[b] + 3 * j, r + 4 * j);
            } else {
                r[4 * j + 0] = HAIR_CPT_FAR;
                r[4 * j + 1] = r[4 * j + 2] = r[4 * j + 3] = 0;
            }
        }
        if (d)
            for (j = 0; j < nb; j++) d[i0 + j] = r[4 * j];
        if (grad)
            for (j = 0; j < nb; j++) {
                float *gj = grad + 3 * ((size_t)i0 + j);
                gj[0] = r[4 * j + 1];
                gj[1] = r[4 * j + 2];
                gj[2] = r[4 * j + 3];
            }
    }
    if (inside) *inside = n_in;
    return HAIR_OK;
}

/* Eq. 6 on one point, iterated until D(p) >= 0 (at most PUSH_ITERATIONS
 * steps); returns 1 if the point moved. */
static int push_point(const hair_cpt *c, float p[3])
{
    int it, moved = 0;
    for (it = 0; it < PUSH_ITERATIONS; it++) {
        float d, g[3], len, s;
        hair_cpt_query(c, p, &d, g);
        if (!(d < 0)) break;
        len = sqrtf(hair__dot3(g, g));
        if (!(len > 1e-6f)) break;
        /* eq. 6 with the gradient normalised (trilinear gradients shorten
         * where closest points jump), a hair past the surface so the next
         * lookup sees D >= 0 */
        s = -d * (1.0f + 1e-3f) / len + 1e-5f * c->spacing[0];
        p[0] += s * g[0];
        p[1] += s * g[1];
        p[2] += s * g[2];
        moved = 1;
    }
    return moved;
}

/* Points looked up together by hair_cpt_push_out, as in hair_cpt_query_points */
#define PUSH_BLOCK 64

uint32_t hair_cpt_push_out(const hair_cpt *c, float *points, uint32_t count, uint32_t stride)
{
    float d[PUSH_BLOCK];
    uint32_t i0, j, moved = 0;
    if (!hair__cpt_valid(c) || !c->built || !points || stride < 3) return 0;
    for (i0 = 0; i0 < count; i0 += PUSH_BLOCK) {
        const uint32_t nb = count - i0 < PUSH_BLOCK ? count - i0 : PUSH_BLOCK;
        float *p = points + (size_t)i0 * stride;
        /* the first lookup of every point in one call (prefetched); only
         * the few with D < 0 go through the iteration, whose own first
         * lookup gives the same D */
        hair_cpt_query_points(c, p, nb, stride, d, NULL, NULL);
        for (j = 0; j < nb; j++)
            if (d[j] < 0) moved += (uint32_t)push_point(c, p + (size_t)j * stride);
    }
    return moved;
}
