/*
 * Triangle meshes in caller memory (paper §5.4: the head the closest point
 * transform is built from): layout inside the caller's block, the load
 * transform (unit scale and orientation to y up, facing +z, cm),
 * validation (non-finite coordinates, indices, degenerate triangles),
 * welding of equal positions, edge adjacency, angle-weighted vertex
 * pseudonormals (Baerentzen & Aanaes 2005), and two brute-force queries
 * (closest point, ray cast) for scalp fitting and tools.
 */
#include "geom.h"
#include "vec.h"

#define ALIGN_UP(x) (((x) + (HAIR__ALIGN - 1)) & ~(size_t)(HAIR__ALIGN - 1))

static uint32_t weld_slots_for(uint32_t max_vertices)
{
    uint32_t s = 16;
    while (s < 2 * max_vertices) s <<= 1;
    return s;
}

/* Layout: header, positions, normals, indices, neighbours, vert_first,
 * corner_next, weld hash, vertex flags; each block 64-byte aligned. */
#define MESH_BLOCKS 14
static size_t mesh_layout(uint32_t nv, uint32_t nt, size_t off[MESH_BLOCKS + 1])
{
    size_t at = ALIGN_UP(sizeof(hair_mesh)), loops = (size_t)nv / 3 + 1;
    size_t sizes[MESH_BLOCKS];
    int i;
    sizes[0] = (size_t)nv * 3 * sizeof(float);
    sizes[1] = (size_t)nv * 3 * sizeof(float);
    sizes[2] = (size_t)nt * 3 * sizeof(uint32_t);
    sizes[3] = (size_t)nt * 3 * sizeof(uint32_t);
    sizes[4] = (size_t)nv * sizeof(uint32_t);
    sizes[5] = (size_t)nt * 3 * sizeof(uint32_t);
    sizes[6] = (size_t)weld_slots_for(nv) * sizeof(uint32_t);
    sizes[7] = (size_t)nv;
    sizes[8] = (size_t)nv * sizeof(uint32_t);
    sizes[9] = (size_t)nv * sizeof(uint32_t);
    sizes[10] = loops * sizeof(uint32_t);
    sizes[11] = loops * sizeof(uint32_t);
    sizes[12] = loops * 3 * sizeof(float);
    sizes[13] = loops * 3 * sizeof(float);
    for (i = 0; i < MESH_BLOCKS; i++) {
        off[i] = at;
        at = ALIGN_UP(at + sizes[i]);
    }
    off[MESH_BLOCKS] = at;
    return at + HAIR__ALIGN; /* room to align the block itself */
}

size_t hair_mesh_size(uint32_t max_vertices, uint32_t max_triangles)
{
    size_t off[MESH_BLOCKS + 1];
    if (max_vertices < 3 || max_vertices > HAIR_MESH_MAX_VERTICES || max_triangles < 1 || max_triangles > HAIR_MESH_MAX_TRIANGLES)
        return 0;
    return mesh_layout(max_vertices, max_triangles, off);
}

hair_result hair_mesh_init(uint32_t max_vertices, uint32_t max_triangles, void *mem, size_t bytes, hair_mesh **out)
{
    size_t need = hair_mesh_size(max_vertices, max_triangles), off[MESH_BLOCKS + 1];
    unsigned char *base;
    hair_mesh *m;
    if (out) *out = NULL;
    if (!mem || !out || !need) return HAIR_E_ARGUMENT;
    if (bytes < need) return HAIR_E_MEMORY;
    base = (unsigned char *)mem + ((HAIR__ALIGN - ((uintptr_t)mem & (HAIR__ALIGN - 1))) & (HAIR__ALIGN - 1));
    mesh_layout(max_vertices, max_triangles, off);
    m = (hair_mesh *)(void *)base;
    memset(m, 0, sizeof *m);
    m->magic = HAIR__MESH_MAGIC;
    m->max_vertices = max_vertices;
    m->max_triangles = max_triangles;
    m->positions = (float *)(void *)(base + off[0]);
    m->normals = (float *)(void *)(base + off[1]);
    m->indices = (uint32_t *)(void *)(base + off[2]);
    m->neighbors = (uint32_t *)(void *)(base + off[3]);
    m->vert_first = (uint32_t *)(void *)(base + off[4]);
    m->corner_next = (uint32_t *)(void *)(base + off[5]);
    m->weld_hash = (uint32_t *)(void *)(base + off[6]);
    m->weld_slots = weld_slots_for(max_vertices);
    m->vert_flags = base + off[7];
    m->bnext = (uint32_t *)(void *)(base + off[8]);
    m->loop_of = (uint32_t *)(void *)(base + off[9]);
    m->max_loops = max_vertices / 3 + 1;
    m->loop_first = (uint32_t *)(void *)(base + off[10]);
    m->loop_len = (uint32_t *)(void *)(base + off[11]);
    m->loop_center = (float *)(void *)(base + off[12]);
    m->loop_normal = (float *)(void *)(base + off[13]);
    *out = m;
    return HAIR_OK;
}

void hair_mesh_load_desc_init(hair_mesh_load_desc *d)
{
    if (!d) return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->scale = 1.0f;
    d->matrix[0] = d->matrix[4] = d->matrix[8] = 1.0f;
}

static int valid_mesh(const hair_mesh *m)
{
    return m && m->magic == HAIR__MESH_MAGIC;
}

hair_result hair__mesh_load_desc(hair_mesh *m, const hair_mesh_load_desc *desc, hair_mesh_load_desc *out, const char *what)
{
    hair_mesh_load_desc d;
    hair_mesh_load_desc_init(&d);
    if (desc) {
        if (desc->struct_size < 8) return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: desc is not initialised (struct_size = %u)", what, desc->struct_size);
        memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
        d.struct_size = (uint32_t)sizeof d;
        if (desc->struct_size <= offsetof(hair_mesh_load_desc, scale)) d.scale = 1.0f;
    }
    if (d.orientation < HAIR_MESH_Y_UP || d.orientation > HAIR_MESH_MATRIX)
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: orientation = %d is not a HAIR_MESH_* value", what, (int)d.orientation);
    if (!hair__finite(d.scale) || !(d.scale > 0) || d.scale > 1e6f)
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: scale = %g must be in (0, 1e6]", what, (double)d.scale);
    if (!hair__finite_n(d.translate, 3))
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: translate is not finite", what);
    if (d.orientation == HAIR_MESH_MATRIX && !hair__finite_n(d.matrix, 9))
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: matrix is not finite", what);
    if (d.flags & ~(HAIR_MESH_DROP_DEGENERATE | HAIR_MESH_NO_WELD))
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: flags = 0x%x has unknown bits", what, d.flags);
    *out = d;
    return HAIR_OK;
}

static void orientation_matrix(const hair_mesh_load_desc *d, float M[9])
{
    static const float id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    static const float neg_z[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
    static const float z_up[9] = {1, 0, 0, 0, 0, 1, 0, -1, 0};
    const float *src = d->orientation == HAIR_MESH_Y_UP_FACE_NEG_Z ? neg_z
                     : d->orientation == HAIR_MESH_Z_UP            ? z_up
                     : d->orientation == HAIR_MESH_MATRIX          ? d->matrix
                                                                   : id;
    memcpy(M, src, 9 * sizeof(float));
}

static void empty(hair_mesh *m)
{
    m->vertex_count = m->triangle_count = 0;
    m->boundary_edges = m->nonmanifold_edges = m->inconsistent_edges = 0;
    m->welded_vertices = m->dropped_triangles = 0;
    m->loop_count = 0;
    memset(m->bounds_min, 0, sizeof m->bounds_min);
    memset(m->bounds_max, 0, sizeof m->bounds_max);
}

static uint32_t hash_position(const float *p)
{
    uint32_t b[3], h = 2166136261u;
    int i;
    memcpy(b, p, sizeof b);
    for (i = 0; i < 3; i++) {
        if (b[i] == 0x80000000u) b[i] = 0; /* -0 welds with +0 */
        h = (h ^ b[i]) * 16777619u;
        h ^= h >> 15;
    }
    return h;
}

/* Maps each index to the first vertex with an equal position. */
static void weld(hair_mesh *m)
{
    const uint32_t mask = m->weld_slots - 1;
    uint32_t v, t, *remap = m->vert_first; /* scratch until the adjacency */
    memset(m->weld_hash, 0xFF, (size_t)m->weld_slots * sizeof(uint32_t));
    m->welded_vertices = 0;
    for (v = 0; v < m->vertex_count; v++) {
        const float *p = m->positions + 3 * (size_t)v;
        uint32_t h = hash_position(p) & mask;
        remap[v] = v;
        for (;;) {
            uint32_t o = m->weld_hash[h];
            if (o == HAIR__NONE) {
                m->weld_hash[h] = v;
                break;
            }
            if (m->positions[3 * (size_t)o] == p[0] && m->positions[3 * (size_t)o + 1] == p[1] && m->positions[3 * (size_t)o + 2] == p[2]) {
                remap[v] = o;
                m->welded_vertices++;
                break;
            }
            h = (h + 1) & mask;
        }
    }
    for (t = 0; t < 3 * m->triangle_count; t++) m->indices[t] = remap[m->indices[t]];
}

float hair__mesh_tri_cross(const hair_mesh *m, uint32_t t, float n[3])
{
    const uint32_t *ix = m->indices + 3 * (size_t)t;
    const float *a = m->positions + 3 * (size_t)ix[0], *b = m->positions + 3 * (size_t)ix[1], *c = m->positions + 3 * (size_t)ix[2];
    float e0[3], e1[3];
    int i;
    for (i = 0; i < 3; i++) {
        e0[i] = b[i] - a[i];
        e1[i] = c[i] - a[i];
    }
    hair__cross3(e0, e1, n);
    return sqrtf(hair__dot3(n, n));
}

/* Neighbours across every edge by walking the triangles around each
 * vertex; flags boundary vertices. */
static void adjacency(hair_mesh *m)
{
    const uint32_t T = m->triangle_count;
    uint32_t t, i;
    memset(m->vert_first, 0xFF, (size_t)m->vertex_count * sizeof(uint32_t));
    memset(m->bnext, 0xFF, (size_t)m->vertex_count * sizeof(uint32_t));
    memset(m->vert_flags, 0, m->vertex_count);
    for (t = 0; t < T; t++)
        for (i = 0; i < 3; i++) {
            uint32_t v = m->indices[3 * t + i];
            m->corner_next[3 * t + i] = m->vert_first[v];
            m->vert_first[v] = 3 * t + i;
        }
    m->boundary_edges = m->nonmanifold_edges = m->inconsistent_edges = 0;
    for (t = 0; t < T; t++) {
        for (i = 0; i < 3; i++) {
            uint32_t a = m->indices[3 * t + i], b = m->indices[3 * t + (i + 1) % 3];
            uint32_t c, same = 0, opposite = 0, other = HAIR__NONE, lowest = t;
            /* triangles at b that also hold a: one with edge (b, a) is a
             * proper neighbour, one with (a, b) disagrees on orientation */
            for (c = m->vert_first[b]; c != HAIR__NONE; c = m->corner_next[c]) {
                uint32_t u = c / 3, k = c % 3;
                if (u == t) continue;
                if (m->indices[3 * u + (k + 1) % 3] == a) opposite++, other = u;
                else if (m->indices[3 * u + (k + 2) % 3] == a) same++, other = u;
                else continue;
                if (u < lowest) lowest = u;
            }
            m->neighbors[3 * t + i] = HAIR__NONE;
            if (opposite == 1 && same == 0) {
                m->neighbors[3 * t + i] = other;
                continue;
            }
            /* each bad edge is counted once, from its lowest triangle */
            if (opposite + same == 0) {
                m->boundary_edges++;
                /* a vertex where two holes touch keeps its first edge;
                 * its loops then do not close and get no cap */
                if (m->bnext[a] == HAIR__NONE) m->bnext[a] = b;
            }
            else if (lowest == t && opposite + same >= 2) m->nonmanifold_edges++;
            else if (lowest == t) m->inconsistent_edges++;
            m->vert_flags[a] |= HAIR__VERT_BOUNDARY;
            m->vert_flags[b] |= HAIR__VERT_BOUNDARY;
        }
    }
}

/* Boundary loops and their caps: centroid and the unit normal of the
 * polygon traversed against the triangles' direction (so it points out of
 * the mesh the cap would close). Loops that do not close get no cap. */
static void hole_loops(hair_mesh *m)
{
    uint32_t v;
    m->loop_count = 0;
    memset(m->loop_of, 0xFF, (size_t)m->vertex_count * sizeof(uint32_t));
    for (v = 0; v < m->vertex_count; v++) {
        uint32_t w = v, len = 0, l = m->loop_count;
        float c[3] = {0, 0, 0}, n[3] = {0, 0, 0};
        int k;
        if (m->bnext[v] == HAIR__NONE || m->loop_of[v] != HAIR__NONE || l >= m->max_loops) continue;
        do {
            const float *p = m->positions + 3 * (size_t)w, *q;
            float x[3];
            if (m->loop_of[w] != HAIR__NONE || m->bnext[w] == HAIR__NONE) break;
            m->loop_of[w] = l;
            q = m->positions + 3 * (size_t)m->bnext[w];
            hair__cross3(q, p, x); /* against the triangles' direction */
            for (k = 0; k < 3; k++) {
                c[k] += p[k];
                n[k] += x[k];
            }
            len++;
            w = m->bnext[w];
        } while (w != v && len <= m->vertex_count);
        if (w != v || len < 3 || hair__normalize3(n) <= 0) {
            /* not a closed loop: no cap */
            w = v;
            while (w != HAIR__NONE && m->loop_of[w] == l) {
                m->loop_of[w] = HAIR__NONE - 1; /* visited, capless */
                w = m->bnext[w];
            }
            continue;
        }
        m->loop_first[l] = v;
        m->loop_len[l] = len;
        for (k = 0; k < 3; k++) {
            m->loop_center[3 * l + (uint32_t)k] = c[k] / (float)len;
            m->loop_normal[3 * l + (uint32_t)k] = n[k];
        }
        m->loop_count++;
    }
    for (v = 0; v < m->vertex_count; v++)
        if (m->loop_of[v] == HAIR__NONE - 1) m->loop_of[v] = HAIR__NONE;
}

/* Angle-weighted pseudonormals of the vertices. The corner angle needs an
 * acos: hair_acosf is tabulated, as everywhere in libhair. */
static void vertex_normals(hair_mesh *m)
{
    uint32_t t, v;
    int i, c;
    memset(m->normals, 0, (size_t)m->vertex_count * 3 * sizeof(float));
    for (t = 0; t < m->triangle_count; t++) {
        const uint32_t *ix = m->indices + 3 * (size_t)t;
        float n[3];
        hair__mesh_tri_cross(m, t, n);
        hair__normalize3(n);
        for (i = 0; i < 3; i++) {
            const float *p = m->positions + 3 * (size_t)ix[i];
            const float *q = m->positions + 3 * (size_t)ix[(i + 1) % 3];
            const float *r = m->positions + 3 * (size_t)ix[(i + 2) % 3];
            float e0[3], e1[3], ang;
            for (c = 0; c < 3; c++) {
                e0[c] = q[c] - p[c];
                e1[c] = r[c] - p[c];
            }
            hair__normalize3(e0);
            hair__normalize3(e1);
            ang = hair_acosf(hair__dot3(e0, e1));
            for (c = 0; c < 3; c++) m->normals[3 * (size_t)ix[i] + c] += ang * n[c];
        }
    }
    for (v = 0; v < m->vertex_count; v++) hair__normalize3(m->normals + 3 * (size_t)v);
}

hair_result hair__mesh_finish(hair_mesh *m, const hair_mesh_load_desc *d, const char *what)
{
    float M[9], det;
    uint32_t v, t, kept = 0;
    int c;
    orientation_matrix(d, M);
    det = M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) + M[2] * (M[3] * M[7] - M[4] * M[6]);
    if (!(det > 1e-12f || det < -1e-12f)) {
        empty(m);
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: matrix is singular (determinant %g)", what, (double)det);
    }
    if (m->triangle_count == 0) {
        empty(m);
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: the mesh has no triangles", what);
    }
    for (v = 0; v < m->vertex_count; v++) {
        float *p = m->positions + 3 * (size_t)v, q[3];
        if (!hair__finite_n(p, 3)) {
            empty(m);
            return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: vertex %u is not finite", what, v);
        }
        for (c = 0; c < 3; c++) q[c] = d->scale * (M[3 * c] * p[0] + M[3 * c + 1] * p[1] + M[3 * c + 2] * p[2]) + d->translate[c];
        if (!hair__finite_n(q, 3)) {
            empty(m);
            return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: vertex %u is not finite after the transform", what, v);
        }
        memcpy(p, q, sizeof q);
    }
    if (det < 0)
        for (t = 0; t < m->triangle_count; t++) {
            uint32_t s = m->indices[3 * t + 1];
            m->indices[3 * t + 1] = m->indices[3 * t + 2];
            m->indices[3 * t + 2] = s;
        }
    for (t = 0; t < 3 * m->triangle_count; t++)
        if (m->indices[t] >= m->vertex_count) {
            uint32_t bad = m->indices[t];
            empty(m);
            return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: triangle %u index %u is out of range (%u vertices)", what, t / 3, bad, m->vertex_count);
        }
    if (!(d->flags & HAIR_MESH_NO_WELD)) weld(m);
    m->dropped_triangles = 0;
    for (t = 0; t < m->triangle_count; t++) {
        const uint32_t *ix = m->indices + 3 * (size_t)t;
        float n[3], e[3], l2 = 0, area;
        int k;
        area = hair__mesh_tri_cross(m, t, n);
        for (k = 0; k < 3; k++) {
            const float *p = m->positions + 3 * (size_t)ix[k], *q = m->positions + 3 * (size_t)ix[(k + 1) % 3];
            float s;
            for (c = 0; c < 3; c++) e[c] = q[c] - p[c];
            s = hair__dot3(e, e);
            if (s > l2) l2 = s;
        }
        /* degenerate: repeated corners, or a height below 1e-6 of the
         * longest edge (its normal would be noise) */
        if (ix[0] == ix[1] || ix[1] == ix[2] || ix[0] == ix[2] || !(area > 1e-6f * l2)) {
            if (!(d->flags & HAIR_MESH_DROP_DEGENERATE)) {
                uint32_t a = ix[0], b = ix[1], cc = ix[2];
                empty(m);
                return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: triangle %u (%u, %u, %u) is degenerate (zero area)", what, t, a, b, cc);
            }
            m->dropped_triangles++;
            continue;
        }
        if (kept != t) memcpy(m->indices + 3 * (size_t)kept, ix, 3 * sizeof(uint32_t));
        kept++;
    }
    if (kept == 0) {
        empty(m);
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "%s: every triangle is degenerate", what);
    }
    m->triangle_count = kept;
    for (c = 0; c < 3; c++) {
        m->bounds_min[c] = m->positions[c];
        m->bounds_max[c] = m->positions[c];
    }
    for (t = 0; t < 3 * kept; t++) {
        const float *p = m->positions + 3 * (size_t)m->indices[t];
        for (c = 0; c < 3; c++) {
            if (p[c] < m->bounds_min[c]) m->bounds_min[c] = p[c];
            if (p[c] > m->bounds_max[c]) m->bounds_max[c] = p[c];
        }
    }
    adjacency(m);
    hole_loops(m);
    vertex_normals(m);
    m->message[0] = 0;
    return HAIR_OK;
}

hair_result hair_mesh_set(hair_mesh *m, const float *positions, uint32_t nv, const uint32_t *indices, uint32_t nt, const hair_mesh_load_desc *desc)
{
    hair_mesh_load_desc d;
    hair_result r;
    if (!valid_mesh(m)) return HAIR_E_ARGUMENT;
    if ((r = hair__mesh_load_desc(m, desc, &d, "hair_mesh_set")) != HAIR_OK) return r;
    if ((!positions && nv) || (!indices && nt)) return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "hair_mesh_set: positions or indices is NULL");
    if (nv > m->max_vertices || nt > m->max_triangles) {
        empty(m);
        return hair__fail(HAIR__MSG(m), HAIR_E_CAPACITY, "hair_mesh_set: %u vertices, %u triangles exceed the mesh's %u, %u", nv, nt, m->max_vertices, m->max_triangles);
    }
    if (nv == 0 || nt == 0) {
        empty(m);
        return hair__fail(HAIR__MSG(m), HAIR_E_ARGUMENT, "hair_mesh_set: the mesh is empty (%u vertices, %u triangles)", nv, nt);
    }
    memcpy(m->positions, positions, (size_t)nv * 3 * sizeof(float));
    memcpy(m->indices, indices, (size_t)nt * 3 * sizeof(uint32_t));
    m->vertex_count = nv;
    m->triangle_count = nt;
    return hair__mesh_finish(m, &d, "hair_mesh_set");
}

void hair_mesh_get_info(const hair_mesh *m, hair_mesh_info *out)
{
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!valid_mesh(m)) return;
    out->vertex_count = m->vertex_count;
    out->triangle_count = m->triangle_count;
    out->boundary_edges = m->boundary_edges;
    out->nonmanifold_edges = m->nonmanifold_edges;
    out->inconsistent_edges = m->inconsistent_edges;
    out->welded_vertices = m->welded_vertices;
    out->dropped_triangles = m->dropped_triangles;
    memcpy(out->bounds_min, m->bounds_min, sizeof out->bounds_min);
    memcpy(out->bounds_max, m->bounds_max, sizeof out->bounds_max);
    out->positions = m->positions;
    out->normals = m->normals;
    out->indices = m->indices;
}

const char *hair_mesh_message(const hair_mesh *m)
{
    return valid_mesh(m) ? m->message : "";
}

/* ---- queries ------------------------------------------------------------- */

float hair__closest_on_triangle(const float p[3], const float a[3], const float b[3], const float c[3], float out[3], int *feature)
{
    float ab[3], ac[3], ap[3], bp[3], cp[3], d1, d2, d3, d4, d5, d6, va, vb, vc, v, w, denom, r[3];
    int i, f;
    for (i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ac[i] = c[i] - a[i];
        ap[i] = p[i] - a[i];
    }
    d1 = hair__dot3(ab, ap);
    d2 = hair__dot3(ac, ap);
    if (d1 <= 0 && d2 <= 0) {
        memcpy(r, a, sizeof r);
        f = 4;
        goto done;
    }
    for (i = 0; i < 3; i++) bp[i] = p[i] - b[i];
    d3 = hair__dot3(ab, bp);
    d4 = hair__dot3(ac, bp);
    if (d3 >= 0 && d4 <= d3) {
        memcpy(r, b, sizeof r);
        f = 5;
        goto done;
    }
    vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        v = d1 / (d1 - d3);
        for (i = 0; i < 3; i++) r[i] = a[i] + v * ab[i];
        f = 1;
        goto done;
    }
    for (i = 0; i < 3; i++) cp[i] = p[i] - c[i];
    d5 = hair__dot3(ab, cp);
    d6 = hair__dot3(ac, cp);
    if (d6 >= 0 && d5 <= d6) {
        memcpy(r, c, sizeof r);
        f = 6;
        goto done;
    }
    vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        w = d2 / (d2 - d6);
        for (i = 0; i < 3; i++) r[i] = a[i] + w * ac[i];
        f = 3;
        goto done;
    }
    va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (i = 0; i < 3; i++) r[i] = b[i] + w * (c[i] - b[i]);
        f = 2;
        goto done;
    }
    denom = 1.0f / (va + vb + vc);
    v = vb * denom;
    w = vc * denom;
    for (i = 0; i < 3; i++) r[i] = a[i] + ab[i] * v + ac[i] * w;
    f = 0;
done:
    if (out) memcpy(out, r, sizeof r);
    if (feature) *feature = f;
    for (i = 0; i < 3; i++) r[i] = p[i] - r[i];
    return hair__dot3(r, r);
}

/* Squared distance from p to the box of triangle abc (0 inside it). */
static float box_distance2(const float p[3], const float *a, const float *b, const float *c)
{
    float d2 = 0;
    int i;
    for (i = 0; i < 3; i++) {
        float lo = a[i] < b[i] ? a[i] : b[i], hi = a[i] > b[i] ? a[i] : b[i], e = 0;
        lo = c[i] < lo ? c[i] : lo;
        hi = c[i] > hi ? c[i] : hi;
        if (p[i] < lo) e = lo - p[i];
        else if (p[i] > hi) e = p[i] - hi;
        d2 += e * e;
    }
    return d2;
}

hair_result hair_mesh_closest_point(const hair_mesh *m, const float p[3], float out[3], float normal[3], float *distance)
{
    float best = HAIR_CPT_FAR, q[3], bq[3] = {0, 0, 0};
    uint32_t t, bt = 0;
    if (!valid_mesh(m) || !p || !hair__finite_n(p, 3)) return HAIR_E_ARGUMENT;
    if (!m->triangle_count) return HAIR_E_STATE;
    for (t = 0; t < m->triangle_count; t++) {
        const uint32_t *ix = m->indices + 3 * (size_t)t;
        float d2;
        /* a triangle whose box is farther than the best so far cannot win:
         * the answer is the same, most triangles cost a box test only */
        if (box_distance2(p, m->positions + 3 * (size_t)ix[0], m->positions + 3 * (size_t)ix[1], m->positions + 3 * (size_t)ix[2]) > best) continue;
        d2 = hair__closest_on_triangle(p, m->positions + 3 * (size_t)ix[0], m->positions + 3 * (size_t)ix[1], m->positions + 3 * (size_t)ix[2], q, 0);
        if (d2 < best) {
            best = d2;
            bt = t;
            memcpy(bq, q, sizeof q);
        }
    }
    if (out) memcpy(out, bq, sizeof bq);
    if (distance) *distance = sqrtf(best);
    if (normal) {
        hair__mesh_tri_cross(m, bt, normal);
        hair__normalize3(normal);
    }
    return HAIR_OK;
}

hair_result hair_mesh_raycast(const hair_mesh *m, const float o[3], const float dir[3], float *s_out, float out[3])
{
    float best = HAIR_CPT_FAR;
    uint32_t t;
    int i;
    if (!valid_mesh(m) || !o || !dir || !hair__finite_n(o, 3) || !hair__finite_n(dir, 3)) return HAIR_E_ARGUMENT;
    if (!(hair__dot3(dir, dir) > 0)) return HAIR_E_ARGUMENT;
    for (t = 0; t < m->triangle_count; t++) {
        /* Moller-Trumbore, both faces */
        const uint32_t *ix = m->indices + 3 * (size_t)t;
        const float *a = m->positions + 3 * (size_t)ix[0], *b = m->positions + 3 * (size_t)ix[1], *c = m->positions + 3 * (size_t)ix[2];
        float e1[3], e2[3], pv[3], tv[3], qv[3], det, inv, u, v, s;
        for (i = 0; i < 3; i++) {
            e1[i] = b[i] - a[i];
            e2[i] = c[i] - a[i];
            tv[i] = o[i] - a[i];
        }
        hair__cross3(dir, e2, pv);
        det = hair__dot3(e1, pv);
        if (det == 0) continue;
        inv = 1.0f / det;
        u = hair__dot3(tv, pv) * inv;
        if (u < 0 || u > 1) continue;
        hair__cross3(tv, e1, qv);
        v = hair__dot3(dir, qv) * inv;
        if (v < 0 || u + v > 1) continue;
        s = hair__dot3(e2, qv) * inv;
        if (s > 0 && s < best) best = s;
    }
    if (best >= HAIR_CPT_FAR) return HAIR_E_NOT_FOUND;
    if (s_out) *s_out = best;
    if (out)
        for (i = 0; i < 3; i++) out[i] = o[i] + best * dir[i];
    return HAIR_OK;
}
