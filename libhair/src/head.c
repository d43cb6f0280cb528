/*
 * The built-in procedural head (paper §5.4 needs a head; this one needs no
 * download): an implicit surface, a smooth union of ellipsoids (cranium,
 * face, jaw, chin, brows, cheekbones, nose, lips, eyes in their sockets,
 * ears, neck) cut flat under the neck, polygonised by marching tetrahedra
 * on a regular grid (six Kuhn tetrahedra per cube sharing its main
 * diagonal, so neighbouring cubes agree on every face and the surface is
 * closed: every edge is shared by exactly two triangles). Vertices on grid
 * edges are shared through a two-slab cache, so none is duplicated.
 * Deterministic: fixed grid, fixed evaluation order, sqrtf only.
 * Units cm, y up, facing +z; the cranium is close to the default scalp's
 * 9 cm sphere at the origin.
 */
#include "geom.h"
#include "vec.h"

/* Grid of the polygonisation: node (i, j, k) at LO + H (i, j, k). */
#define H 0.62f
#define NX 35
#define NY 56
#define NZ 40
static const float LO[3] = {-10.54f, -22.0f, -11.6f};
#define NECK_CUT (-21.0f)

typedef struct ellipsoid {
    float c[3], r[3];
} ellipsoid;

/* The shape, in cm. Each adds smoothly to the union with blend radius k. */
static const struct {
    ellipsoid e;
    float k;
} parts[] = {
    {{{0.0f, 0.4f, -0.4f}, {7.9f, 8.7f, 9.3f}}, 0.0f},     /* cranium */
    {{{0.0f, -5.0f, 3.2f}, {6.0f, 7.2f, 6.6f}}, 2.5f},     /* face and jaw */
    {{{0.0f, -10.6f, 5.2f}, {2.9f, 2.2f, 2.8f}}, 2.0f},    /* chin */
    {{{0.0f, 0.9f, 7.4f}, {5.4f, 1.4f, 1.9f}}, 1.2f},      /* brow ridge */
    {{{4.3f, -3.3f, 5.6f}, {2.2f, 1.5f, 2.2f}}, 1.5f},     /* cheekbones */
    {{{-4.3f, -3.3f, 5.6f}, {2.2f, 1.5f, 2.2f}}, 1.5f},
    {{{0.0f, -3.6f, 9.0f}, {1.05f, 2.3f, 1.7f}}, 1.0f},    /* nose */
    {{{0.0f, -5.7f, 9.2f}, {1.5f, 0.75f, 1.2f}}, 0.8f},    /* nose tip and wings */
    {{{0.0f, -7.6f, 8.0f}, {2.3f, 0.75f, 1.2f}}, 0.7f},    /* lips */
    {{{7.6f, -2.2f, -0.6f}, {1.1f, 3.0f, 1.8f}}, 0.9f},    /* ears */
    {{{-7.6f, -2.2f, -0.6f}, {1.1f, 3.0f, 1.8f}}, 0.9f},
    {{{0.0f, -14.5f, -1.2f}, {5.3f, 9.5f, 5.6f}}, 3.0f},   /* neck */
    {{{3.1f, -1.7f, 7.05f}, {1.2f, 1.2f, 1.2f}}, 0.3f},    /* eyeballs */
    {{{-3.1f, -1.7f, 7.05f}, {1.2f, 1.2f, 1.2f}}, 0.3f},
};

/* Eye sockets carved out before the eyeballs go in. */
static const ellipsoid sockets[] = {
    {{3.1f, -1.6f, 8.3f}, {1.7f, 1.3f, 1.4f}},
    {{-3.1f, -1.6f, 8.3f}, {1.7f, 1.3f, 1.4f}},
};

/* A signed distance bound of an ellipsoid (Quilez): k0 (k0 - 1) / k1. */
static float ellipsoid_sdf(const ellipsoid *e, const float p[3])
{
    float q[3], s[3], k0, k1;
    int i;
    for (i = 0; i < 3; i++) {
        q[i] = (p[i] - e->c[i]) / e->r[i];
        s[i] = q[i] / e->r[i];
    }
    k0 = sqrtf(hair__dot3(q, q));
    k1 = sqrtf(hair__dot3(s, s));
    if (k1 < 1e-12f) return -e->r[0];
    return k0 * (k0 - 1.0f) / k1;
}

/* Polynomial smooth minimum with blend radius k. */
static float smin(float a, float b, float k)
{
    float h, d = a - b;
    if (k <= 0) return a < b ? a : b;
    h = k - (d < 0 ? -d : d);
    if (h < 0) h = 0;
    h /= k;
    return (a < b ? a : b) - h * h * k * 0.25f;
}

/* Negative inside the head. */
static float head_sdf(const float p[3])
{
    float f = ellipsoid_sdf(&parts[0].e, p), s;
    size_t i;
    for (i = 1; i < 12; i++) f = smin(f, ellipsoid_sdf(&parts[i].e, p), parts[i].k);
    for (i = 0; i < 2; i++) f = -smin(-f, ellipsoid_sdf(&sockets[i], p), 0.6f); /* smooth difference */
    for (i = 12; i < sizeof parts / sizeof parts[0]; i++) f = smin(f, ellipsoid_sdf(&parts[i].e, p), parts[i].k);
    s = NECK_CUT - p[1]; /* the flat cut under the neck */
    return f > s ? f : s;
}

float hair__default_head_sdf(const float p[3])
{
    return head_sdf(p);
}

/* Kuhn's six tetrahedra: corner bit 0 = +x, bit 1 = +y, bit 2 = +z. */
static const uint8_t kuhn[6][4] = {
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
};

typedef struct mt_state {
    hair_mesh *m;
    float *val[2];     /* node values of two z slabs */
    uint32_t *cache[2];/* per slab: 7 edge directions x nodes: vertex index */
    int overflow;
} mt_state;

static void corner_pos(int i, int j, int k, float p[3])
{
    p[0] = LO[0] + H * (float)i;
    p[1] = LO[1] + H * (float)j;
    p[2] = LO[2] + H * (float)k;
}

/* The vertex on the edge from node a to node a + d (d in {0,1}^3, nonzero),
 * created once. */
static uint32_t edge_vertex(mt_state *s, const int a[3], int d, float fa, float fb)
{
    uint32_t *slot = s->cache[a[2] & 1] + ((size_t)(d - 1) * NY + (size_t)a[1]) * NX + (size_t)a[0];
    float pa[3], t;
    int c;
    if (*slot != HAIR__NONE) return *slot;
    if (s->m->vertex_count >= s->m->max_vertices) {
        s->overflow = 1;
        return 0;
    }
    corner_pos(a[0], a[1], a[2], pa);
    t = fa / (fa - fb);
    /* keep vertices off the nodes so no triangle collapses */
    if (t < 0.01f) t = 0.01f;
    if (t > 0.99f) t = 0.99f;
    for (c = 0; c < 3; c++) s->m->positions[3 * (size_t)s->m->vertex_count + c] = pa[c] + t * H * (float)((d >> c) & 1);
    *slot = s->m->vertex_count;
    return s->m->vertex_count++;
}

static void emit(mt_state *s, uint32_t a, uint32_t b, uint32_t c, const float out_dir[3])
{
    hair_mesh *m = s->m;
    const float *pa = m->positions + 3 * (size_t)a, *pb = m->positions + 3 * (size_t)b, *pc = m->positions + 3 * (size_t)c;
    float e0[3], e1[3], n[3];
    uint32_t *ix;
    int i;
    if (m->triangle_count >= m->max_triangles) {
        s->overflow = 1;
        return;
    }
    for (i = 0; i < 3; i++) {
        e0[i] = pb[i] - pa[i];
        e1[i] = pc[i] - pa[i];
    }
    hair__cross3(e0, e1, n);
    ix = m->indices + 3 * (size_t)m->triangle_count++;
    ix[0] = a;
    /* counter-clockwise seen from outside: the normal points away from the
     * inside corners */
    if (hair__dot3(n, out_dir) >= 0) {
        ix[1] = b;
        ix[2] = c;
    } else {
        ix[1] = c;
        ix[2] = b;
    }
}

static void polygonise_tet(mt_state *s, const int base[3], const uint8_t corners[4], const float f[8])
{
    int in[4], out[4], ni = 0, no = 0, q, a, b, c;
    uint32_t v[4];
    float dir[3] = {0, 0, 0};
    for (q = 0; q < 4; q++) {
        if (f[corners[q]] < 0) in[ni++] = corners[q];
        else out[no++] = corners[q];
    }
    if (ni == 0 || ni == 4) return;
    /* from the inside corners towards the outside ones */
    for (q = 0; q < 3; q++) {
        for (a = 0; a < ni; a++) dir[q] -= (float)((in[a] >> q) & 1) / (float)ni;
        for (a = 0; a < no; a++) dir[q] += (float)((out[a] >> q) & 1) / (float)no;
    }
    /* vertex on edge (x, y): from the lower corner (componentwise) */
#define EV(x, y)                                                                                 \
    (((x) < (y)) ? edge_vertex(s, (int[3]){base[0] + ((x)&1), base[1] + (((x) >> 1) & 1), base[2] + (((x) >> 2) & 1)}, \
                               (y) - (x), f[x], f[y])                                            \
                 : edge_vertex(s, (int[3]){base[0] + ((y)&1), base[1] + (((y) >> 1) & 1), base[2] + (((y) >> 2) & 1)}, \
                               (x) - (y), f[y], f[x]))
    if (ni == 1 || ni == 3) {
        int lone = ni == 1 ? in[0] : out[0];
        const int *others = ni == 1 ? out : in;
        for (q = 0; q < 3; q++) v[q] = EV(lone, others[q]);
        emit(s, v[0], v[1], v[2], dir);
    } else {
        a = in[0];
        b = in[1];
        c = out[0];
        q = out[1];
        v[0] = EV(a, c);
        v[1] = EV(a, q);
        v[2] = EV(b, q);
        v[3] = EV(b, c);
        emit(s, v[0], v[1], v[2], dir);
        emit(s, v[0], v[2], v[3], dir);
    }
#undef EV
}

hair_result hair_mesh_build_default_head(hair_mesh *m, const hair_mesh_load_desc *desc)
{
    hair_mesh_load_desc d;
    mt_state s;
    hair_result r;
    int i, j, k, q;
    const size_t slab = (size_t)NX * NY;
    if (!m || m->magic != HAIR__MESH_MAGIC) return HAIR_E_ARGUMENT;
    if ((r = hair__mesh_load_desc(m, desc, &d, "hair_mesh_build_default_head")) != HAIR_OK) return r;
    if (m->max_vertices < HAIR_DEFAULT_HEAD_MAX_VERTICES || m->max_triangles < HAIR_DEFAULT_HEAD_MAX_TRIANGLES)
        return hair__fail(HAIR__MSG(m), HAIR_E_CAPACITY, "hair_mesh_build_default_head: the mesh holds %u vertices, %u triangles; the head needs %u, %u",
                               m->max_vertices, m->max_triangles, HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    /* scratch in the adjacency arrays, which hair__mesh_finish rebuilds:
     * 14 slab caches fit in neighbors (3 per triangle), 2 value slabs in
     * corner_next */
    HAIR_ASSERT(14 * slab <= 3 * (size_t)HAIR_DEFAULT_HEAD_MAX_TRIANGLES && 2 * slab <= 3 * (size_t)HAIR_DEFAULT_HEAD_MAX_TRIANGLES);
    s.m = m;
    s.overflow = 0;
    s.cache[0] = m->neighbors;
    s.cache[1] = m->neighbors + 7 * slab;
    s.val[0] = (float *)(void *)m->corner_next;
    s.val[1] = s.val[0] + slab;
    m->vertex_count = m->triangle_count = 0;
    for (k = 0; k < NZ; k++) {
        float *v = s.val[k & 1];
        memset(s.cache[k & 1], 0xFF, 7 * slab * sizeof(uint32_t));
        for (j = 0; j < NY; j++)
            for (i = 0; i < NX; i++) {
                float p[3], f;
                corner_pos(i, j, k, p);
                f = head_sdf(p);
                /* outside on the grid's border, and never exactly 0 */
                if (i == 0 || j == 0 || k == 0 || i == NX - 1 || j == NY - 1 || k == NZ - 1 || f == 0) f = f > 1e-6f ? f : 1e-6f;
                v[(size_t)j * NX + i] = f;
            }
        if (k == 0) continue;
        for (j = 0; j + 1 < NY; j++)
            for (i = 0; i + 1 < NX; i++) {
                const int base[3] = {i, j, k - 1};
                float f[8];
                int any_in = 0, any_out = 0;
                for (q = 0; q < 8; q++) {
                    const float *sv = s.val[(k - 1 + ((q >> 2) & 1)) & 1];
                    f[q] = sv[(size_t)(j + ((q >> 1) & 1)) * NX + (size_t)(i + (q & 1))];
                    if (f[q] < 0) any_in = 1;
                    else any_out = 1;
                }
                if (!any_in || !any_out) continue;
                for (q = 0; q < 6; q++) polygonise_tet(&s, base, kuhn[q], f);
                if (s.overflow) {
                    m->vertex_count = m->triangle_count = 0;
                    return hair__fail(HAIR__MSG(m), HAIR_E_CAPACITY, "hair_mesh_build_default_head: the head outgrew its capacity");
                }
            }
    }
    return hair__mesh_finish(m, &d, "hair_mesh_build_default_head");
}
