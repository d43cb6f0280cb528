/*
 * Meshes for the mesh, CPT and scalp-fitting tests (the built-in head and
 * the shared heads, placed in cm) and brute-force references over every
 * triangle in double precision: distance, closest point, winding number,
 * first hit of a ray (tests/test_geom.h).
 */
#include "test_geom.h"

char *test_read_file(const char *path, size_t *len, void **block)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *mem;
    *block = NULL;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    mem = malloc((size_t)n + 1);
    if (!mem || fread(mem + 1, 1, (size_t)n, f) != (size_t)n) {
        free(mem);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *block = mem;
    *len = (size_t)n;
    return mem + 1;
}

hair_mesh *test_mesh_new(uint32_t nv, uint32_t nt, void **block)
{
    size_t bytes = hair_mesh_size(nv, nt);
    hair_mesh *m = NULL;
    *block = bytes ? malloc(bytes) : NULL;
    if (!*block || hair_mesh_init(nv, nt, *block, bytes, &m) != HAIR_OK) return NULL;
    return m;
}

hair_mesh *test_mesh_default_head(void **block)
{
    hair_mesh *m = test_mesh_new(HAIR_DEFAULT_HEAD_MAX_VERTICES, HAIR_DEFAULT_HEAD_MAX_TRIANGLES, block);
    if (!m || hair_mesh_build_default_head(m, NULL) != HAIR_OK) return NULL;
    return m;
}

hair_mesh *test_mesh_shared(const char *rel, float scale, int32_t orientation, const float translate[3], void **block)
{
    const char *dir = test_data_dir();
    char path[1024];
    size_t len;
    void *fblock;
    char *bytes;
    uint32_t nv, nt;
    hair_mesh *m;
    hair_mesh_load_desc d;
    *block = NULL;
    if (!dir) return NULL;
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    bytes = test_read_file(path, &len, &fblock);
    if (!bytes) return NULL;
    hair_mesh_obj_counts(bytes, len, &nv, &nt);
    m = test_mesh_new(nv, nt, block);
    hair_mesh_load_desc_init(&d);
    d.scale = scale;
    d.orientation = orientation;
    if (translate) memcpy(d.translate, translate, sizeof d.translate);
    d.flags = HAIR_MESH_DROP_DEGENERATE;
    if (m && hair_mesh_parse_obj(m, bytes, len, &d) != HAIR_OK) {
        fprintf(stderr, "%s: %s\n", rel, hair_mesh_message(m));
        m = NULL;
    }
    free(fblock);
    return m;
}

/* Lee Perry-Smith is in arbitrary units: the cranium is 3.6 units wide and
 * 4.6 deep, a head of 15 x 19 cm at 4.2 cm per unit; its top is at y = 3.98
 * and the middle of its depth at z = 0.1, so the cranium's 9 cm sphere is
 * centred at (0, 3.98 - 9/4.2, 0.1) units. */
hair_mesh *test_mesh_lee_perry_smith(void **block)
{
    const float s = 4.2f, t[3] = {0, -s * (3.98f - 9.0f / 4.2f), -s * 0.1f};
    return test_mesh_shared("heads/lee_perry_smith/LeePerrySmith.obj", s, HAIR_MESH_Y_UP, t, block);
}

/* ICT-FaceKit is in cm; its crown is at y = 14.5. */
hair_mesh *test_mesh_ict(void **block)
{
    const float t[3] = {0, -5.5f, -0.5f};
    return test_mesh_shared("heads/ict_facekit/ict_head_neck_tri.obj", 1.0f, HAIR_MESH_Y_UP, t, block);
}

/* Squared distance from p to segment ab; q (may be NULL) the closest point. */
static double seg_closest2(const double p[3], const double a[3], const double b[3], double q[3])
{
    double ab[3], ap[3], t, d = 0;
    int i;
    for (i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ap[i] = p[i] - a[i];
    }
    t = (ab[0] * ap[0] + ab[1] * ap[1] + ab[2] * ap[2]) / (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    for (i = 0; i < 3; i++) {
        d += (ap[i] - t * ab[i]) * (ap[i] - t * ab[i]);
        if (q) q[i] = a[i] + t * ab[i];
    }
    return d;
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Whether q, a point of the plane of abc with unit normal n, lies in the
 * triangle: the signs of the sub-triangles' normals along n. */
static int in_triangle(const double q[3], const double a[3], const double b[3], const double c[3], const double n[3])
{
    double u0[3], u1[3], u2[3], x[3];
    int i;
    for (i = 0; i < 3; i++) {
        u0[i] = a[i] - q[i];
        u1[i] = b[i] - q[i];
        u2[i] = c[i] - q[i];
    }
    cross(u0, u1, x);
    if (dot(n, x) < 0) return 0;
    cross(u1, u2, x);
    if (dot(n, x) < 0) return 0;
    cross(u2, u0, x);
    return dot(n, x) >= 0;
}

/* Point-triangle distance by projection onto the plane, else the edges:
 * a different method from the library's (Ericson's regions). q (may be
 * NULL) receives the closest point. */
static double tri_dist2(const double p[3], const double a[3], const double b[3], const double c[3], double q[3])
{
    double e0[3], e1[3], n[3], w[3], len, h, proj[3], d, best, cand[3];
    int i;
    for (i = 0; i < 3; i++) {
        e0[i] = b[i] - a[i];
        e1[i] = c[i] - a[i];
        w[i] = p[i] - a[i];
    }
    cross(e0, e1, n);
    len = sqrt(dot(n, n));
    for (i = 0; i < 3; i++) n[i] /= len;
    h = dot(w, n);
    for (i = 0; i < 3; i++) proj[i] = p[i] - h * n[i];
    if (in_triangle(proj, a, b, c, n)) {
        if (q) memcpy(q, proj, sizeof proj);
        return h * h;
    }
    best = seg_closest2(p, a, b, q);
    d = seg_closest2(p, b, c, cand);
    if (d < best) {
        best = d;
        if (q) memcpy(q, cand, sizeof cand);
    }
    d = seg_closest2(p, c, a, cand);
    if (d < best) {
        best = d;
        if (q) memcpy(q, cand, sizeof cand);
    }
    return best;
}

static void corner(const hair_mesh_info *in, uint32_t t, int k, double out[3])
{
    const float *v = in->positions + 3 * (size_t)in->indices[3 * t + k];
    out[0] = v[0];
    out[1] = v[1];
    out[2] = v[2];
}

double test_mesh_winding(const hair_mesh *m, const double p[3])
{
    hair_mesh_info in;
    double sum = 0;
    uint32_t t;
    int i;
    hair_mesh_get_info(m, &in);
    for (t = 0; t < in.triangle_count; t++) {
        double a[3], b[3], c[3], la, lb, lc, det, div;
        corner(&in, t, 0, a);
        corner(&in, t, 1, b);
        corner(&in, t, 2, c);
        for (i = 0; i < 3; i++) {
            a[i] -= p[i];
            b[i] -= p[i];
            c[i] -= p[i];
        }
        la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        lb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
        lc = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
        div = la * lb * lc + (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * lc + (a[0] * c[0] + a[1] * c[1] + a[2] * c[2]) * lb +
              (b[0] * c[0] + b[1] * c[1] + b[2] * c[2]) * la;
        sum += 2 * atan2(det, div);
    }
    return sum / (4 * 3.14159265358979323846);
}

double test_mesh_distance(const hair_mesh *m, const double p[3])
{
    hair_mesh_info in;
    double best = 1e300;
    uint32_t t;
    hair_mesh_get_info(m, &in);
    for (t = 0; t < in.triangle_count; t++) {
        double a[3], b[3], c[3], d;
        corner(&in, t, 0, a);
        corner(&in, t, 1, b);
        corner(&in, t, 2, c);
        d = tri_dist2(p, a, b, c, NULL);
        if (d < best) best = d;
    }
    best = sqrt(best);
    return test_mesh_winding(m, p) > 0.5 ? -best : best;
}


double test_mesh_closest(const hair_mesh *m, const double p[3], double q[3], uint32_t *tri)
{
    hair_mesh_info in;
    double best = 1e300;
    uint32_t t, bt = 0;
    hair_mesh_get_info(m, &in);
    for (t = 0; t < in.triangle_count; t++) {
        double d = test_triangle_distance(m, t, p, NULL);
        if (d < best) {
            best = d;
            bt = t;
        }
    }
    if (q) test_triangle_distance(m, bt, p, q);
    if (tri) *tri = bt;
    return best;
}

double test_triangle_distance(const hair_mesh *m, uint32_t t, const double p[3], double q[3])
{
    hair_mesh_info in;
    double a[3], b[3], c[3];
    hair_mesh_get_info(m, &in);
    corner(&in, t, 0, a);
    corner(&in, t, 1, b);
    corner(&in, t, 2, c);
    return sqrt(tri_dist2(p, a, b, c, q));
}

void test_triangle_normal(const hair_mesh *m, uint32_t t, double n[3])
{
    hair_mesh_info in;
    double a[3], b[3], c[3], e0[3], e1[3], len;
    int i;
    hair_mesh_get_info(m, &in);
    corner(&in, t, 0, a);
    corner(&in, t, 1, b);
    corner(&in, t, 2, c);
    for (i = 0; i < 3; i++) {
        e0[i] = b[i] - a[i];
        e1[i] = c[i] - a[i];
    }
    cross(e0, e1, n);
    len = sqrt(dot(n, n));
    for (i = 0; i < 3; i++) n[i] /= len;
}

/* The ray meets each triangle's plane at s = (a - o).n / d.n; the hit
 * counts when that point is in the triangle (the library uses
 * Moller-Trumbore instead). */
int test_mesh_ray(const hair_mesh *m, const double o[3], const double dir[3], double *s_out)
{
    hair_mesh_info in;
    double best = 1e300;
    uint32_t t;
    int i;
    hair_mesh_get_info(m, &in);
    for (t = 0; t < in.triangle_count; t++) {
        double a[3], b[3], c[3], n[3], ao[3], q[3], dn, s;
        corner(&in, t, 0, a);
        corner(&in, t, 1, b);
        corner(&in, t, 2, c);
        test_triangle_normal(m, t, n);
        dn = dot(dir, n);
        if (dn == 0) continue;
        for (i = 0; i < 3; i++) ao[i] = a[i] - o[i];
        s = dot(ao, n) / dn;
        if (!(s > 0) || s >= best) continue;
        for (i = 0; i < 3; i++) q[i] = o[i] + s * dir[i];
        if (in_triangle(q, a, b, c, n)) best = s;
    }
    if (best >= 1e300) return 0;
    *s_out = best;
    return 1;
}
