/* The closest point transform (§5.4): exact band against brute force, the
 * sign on a sphere, a torus, the built-in head and the shared heads (one of
 * them open at the neck), trilinear error, eq. 6 push-out, bad input, and
 * collision during strand updates and edits. 64^3 grids throughout. */
#include "test_geom.h"

typedef struct test_cpt {
    hair_cpt *cpt;
    void *mem;
} test_cpt;

static hair_cpt *cpt_new(const hair_mesh *m, uint32_t n, float padding, void **mem)
{
    hair_cpt_desc d;
    size_t bytes;
    hair_cpt *c = NULL;
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = n;
    d.padding = padding;
    bytes = hair_cpt_size(&d);
    *mem = malloc(bytes);
    if (!*mem || hair_cpt_init(&d, *mem, bytes, &c) != HAIR_OK) return NULL;
    if (hair_cpt_build(c, m, NULL, NULL) != HAIR_OK) {
        fprintf(stderr, "cpt: %s\n", hair_cpt_message(c));
        return NULL;
    }
    return c;
}

/* An octahedron subdivided `levels` times onto a sphere, as a triangle soup
 * that the mesh welds (midpoints are computed symmetrically). */
static hair_mesh *sphere_mesh(float radius, int levels, void **block)
{
    static const float oct[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    uint32_t n = 8, t, l, i;
    float *tri, *next;
    uint32_t *ix;
    hair_mesh *m;
    for (l = 0; l < (uint32_t)levels; l++) n *= 4;
    tri = malloc(sizeof(float) * 9 * n);
    next = malloc(sizeof(float) * 9 * n);
    ix = malloc(sizeof(uint32_t) * 3 * n);
    for (t = 0; t < 8; t++)
        for (i = 0; i < 3; i++) memcpy(tri + 9 * t + 3 * i, oct[faces[t][i]], 12);
    for (l = 0, n = 8; l < (uint32_t)levels; l++, n *= 4) {
        for (t = 0; t < n; t++) {
            float *a = tri + 9 * t, *b = a + 3, *c = a + 6, mid[3][3], *o = next + 36 * t;
            int e, k;
            for (e = 0; e < 3; e++) {
                const float *p = e == 0 ? a : e == 1 ? b : c, *q = e == 0 ? b : e == 1 ? c : a;
                float len;
                for (k = 0; k < 3; k++) mid[e][k] = p[k] + q[k];
                len = sqrtf(mid[e][0] * mid[e][0] + mid[e][1] * mid[e][1] + mid[e][2] * mid[e][2]);
                for (k = 0; k < 3; k++) mid[e][k] /= len;
            }
            memcpy(o, a, 12), memcpy(o + 3, mid[0], 12), memcpy(o + 6, mid[2], 12);
            memcpy(o + 9, mid[0], 12), memcpy(o + 12, b, 12), memcpy(o + 15, mid[1], 12);
            memcpy(o + 18, mid[2], 12), memcpy(o + 21, mid[1], 12), memcpy(o + 24, c, 12);
            memcpy(o + 27, mid[0], 12), memcpy(o + 30, mid[1], 12), memcpy(o + 33, mid[2], 12);
        }
        memcpy(tri, next, sizeof(float) * 36 * n);
    }
    for (i = 0; i < 9 * n; i++) tri[i] *= radius;
    for (i = 0; i < 3 * n; i++) ix[i] = i;
    m = test_mesh_new(3 * n, n, block);
    if (m && hair_mesh_set(m, tri, 3 * n, ix, n, NULL) != HAIR_OK) m = NULL;
    free(tri);
    free(next);
    free(ix);
    return m;
}

/* A torus around the y axis, major radius R, minor r. */
static hair_mesh *torus_mesh(float R, float r, uint32_t nu, uint32_t nv, void **block)
{
    float *pos = malloc(sizeof(float) * 3 * nu * nv);
    uint32_t *ix = malloc(sizeof(uint32_t) * 6 * nu * nv), i, j, t = 0;
    hair_mesh *m;
    for (i = 0; i < nu; i++)
        for (j = 0; j < nv; j++) {
            double u = 2 * 3.14159265358979 * i / nu, v = 2 * 3.14159265358979 * j / nv;
            float *p = pos + 3 * (i * nv + j);
            p[0] = (float)((R + r * cos(v)) * cos(u));
            p[1] = (float)(r * sin(v));
            p[2] = (float)((R + r * cos(v)) * sin(u));
        }
    for (i = 0; i < nu; i++)
        for (j = 0; j < nv; j++) {
            uint32_t a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv, d = i * nv + (j + 1) % nv;
            /* outward: (u, v) -> the normal (cos v cos u, sin v, cos v sin u) */
            ix[t++] = a, ix[t++] = d, ix[t++] = c;
            ix[t++] = a, ix[t++] = c, ix[t++] = b;
        }
    m = test_mesh_new(nu * nv, 2 * nu * nv, block);
    if (m && hair_mesh_set(m, pos, nu * nv, ix, 2 * nu * nv, NULL) != HAIR_OK) m = NULL;
    free(pos);
    free(ix);
    return m;
}

static void node_of(const hair_cpt_stats *s, uint32_t i, uint32_t j, uint32_t k, float p[3])
{
    p[0] = s->bounds_min[0] + s->voxel[0] * (float)i;
    p[1] = s->bounds_min[1] + s->voxel[1] * (float)j;
    p[2] = s->bounds_min[2] + s->voxel[2] * (float)k;
}

/* Band nodes (|D| <= band voxels) against brute force, a sample of every
 * `step`-th node; returns the largest error over the voxel size. */
static double band_error(const hair_mesh *m, const hair_cpt *c, uint32_t step, uint32_t *checked)
{
    hair_cpt_stats s;
    double worst = 0, h;
    uint32_t i, j, k, n = 0;
    hair_cpt_get_stats(c, &s);
    h = s.voxel[0] > s.voxel[1] ? s.voxel[0] : s.voxel[1];
    if (s.voxel[2] > h) h = s.voxel[2];
    for (k = 0; k < s.nz; k++)
        for (j = 0; j < s.ny; j++)
            for (i = 0; i < s.nx; i++) {
                float p[3], d;
                double q[3], e;
                if (((k * s.ny + j) * s.nx + i) % step) continue;
                node_of(&s, i, j, k, p);
                hair_cpt_query(c, p, &d, NULL);
                if (fabs(d) > 2 * h) continue;
                q[0] = p[0], q[1] = p[1], q[2] = p[2];
                e = fabs(fabs(d) - fabs(test_mesh_distance(m, q))) / h;
                if (e > worst) worst = e;
                n++;
            }
    *checked = n;
    return worst;
}

/* Sign at every `step`-th node against a reference (analytic or winding
 * number); nodes within `skip` cm of the surface are left out when the
 * reference is analytic (it differs from the mesh's facets there). */
typedef double (*ref_fn)(const hair_mesh *m, const double p[3]);

static uint32_t sign_errors(const hair_mesh *m, const hair_cpt *c, ref_fn ref, double skip, uint32_t step, uint32_t *checked)
{
    hair_cpt_stats s;
    uint32_t i, j, k, bad = 0, n = 0;
    hair_cpt_get_stats(c, &s);
    for (k = 0; k < s.nz; k++)
        for (j = 0; j < s.ny; j++)
            for (i = 0; i < s.nx; i++) {
                float p[3], d;
                double q[3], r;
                if (((k * s.ny + j) * s.nx + i) % step) continue;
                node_of(&s, i, j, k, p);
                hair_cpt_query(c, p, &d, NULL);
                q[0] = p[0], q[1] = p[1], q[2] = p[2];
                r = ref(m, q);
                if (fabs(r) < skip) continue;
                n++;
                if ((r < 0) != (d < 0)) bad++;
            }
    *checked = n;
    return bad;
}

static double sphere_ref(const hair_mesh *m, const double p[3])
{
    (void)m;
    return sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 5.0;
}

static double torus_ref(const hair_mesh *m, const double p[3])
{
    double q = sqrt(p[0] * p[0] + p[2] * p[2]) - 6.0;
    (void)m;
    return sqrt(q * q + p[1] * p[1]) - 2.0;
}

static double winding_ref(const hair_mesh *m, const double p[3])
{
    return 0.5 - test_mesh_winding(m, p);
}

static void cpt_sphere(void)
{
    void *mb, *cb;
    hair_mesh *m = sphere_mesh(5.0f, 4, &mb);
    hair_cpt *c;
    uint32_t n, bad;
    double err;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    err = band_error(m, c, 23, &n);
    printf("cpt: sphere, %u band nodes checked, max error %.2e voxels\n", n, err);
    CHECK(n > 500);
    CHECK(err <= 1e-4);
    bad = sign_errors(m, c, sphere_ref, 0.05, 1, &n);
    CHECK_MSG(bad == 0, "%u of %u signs wrong", bad, n);
    /* far nodes are near-exact too after the sweeps */
    {
        float p[3] = {6.9f, 6.9f, 6.9f}, d, g[3];
        CHECK(hair_cpt_query(c, p, &d, g));
        CHECK_NEAR(d, sqrt(3 * 6.9 * 6.9) - 5.0, 0.05);
        CHECK_NEAR(g[0], 1 / sqrt(3.0), 0.01);
        p[0] = p[1] = p[2] = 0;
        CHECK(hair_cpt_query(c, p, &d, g));
        CHECK_NEAR(d, -5.0, 0.25); /* a kink of D: the nodes around are nearer */
        p[0] = 100;
        CHECK(!hair_cpt_query(c, p, &d, g) && d == HAIR_CPT_FAR && g[0] == 0);
    }
    free(cb);
    free(mb);
}

static void cpt_torus(void)
{
    void *mb, *cb;
    hair_mesh *m = torus_mesh(6.0f, 2.0f, 96, 48, &mb);
    hair_cpt *c;
    uint32_t n, bad;
    double err;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    err = band_error(m, c, 61, &n);
    CHECK(n > 200 && err <= 1e-4);
    bad = sign_errors(m, c, torus_ref, 0.05, 1, &n);
    CHECK_MSG(bad == 0, "%u of %u signs wrong", bad, n);
    free(cb);
    free(mb);
}

/* Closed meshes: every sign right. Open ones: the winding number of an
 * open mesh drifts from 0 and 1 well away from its holes; the cap rule must
 * agree wherever it is not within 0.1 of 1/2, on 99% of the nodes. */
static void check_head(hair_mesh *m, const char *name, uint32_t sign_step)
{
    void *cb;
    hair_cpt *c = cpt_new(m, 64, 2.0f, &cb);
    hair_cpt_stats st;
    uint32_t n, ns, bad;
    double err;
    CHECK(c);
    hair_cpt_get_stats(c, &st);
    err = band_error(m, c, 293, &n);
    bad = sign_errors(m, c, winding_ref, 0.1, sign_step, &ns);
    printf("cpt: %s, %u band nodes (%u signed by a hole's cap), %u checked: max error %.2e voxels; %u of %u signs wrong\n", name,
           st.band_nodes, st.rim_nodes, n, err, bad, ns);
    CHECK(n > 100 && err <= 1e-4);
    CHECK_MSG(st.rim_nodes ? bad * 100 <= ns : bad == 0, "%s: %u of %u signs differ from the winding number", name, bad, ns);
    free(cb);
}

static void cpt_builtin_head(void)
{
    void *mb;
    hair_mesh *m = test_mesh_default_head(&mb);
    CHECK(m);
    check_head(m, "built-in head", 1201);
    free(mb);
}

static void cpt_shared_heads(void)
{
    void *mb;
    hair_mesh *m;
    const char *dir;
    REQUIRE_DATA(dir);
    m = test_mesh_lee_perry_smith(&mb);
    CHECK(m);
    check_head(m, "Lee Perry-Smith", 1201);
    free(mb);
    m = test_mesh_ict(&mb);
    CHECK(m);
    check_head(m, "ICT (open neck, mouth, eyes)", 601);
    free(mb);
}

/* Near the ICT head's open neck a sign copied from the rim's pseudonormal
 * is wrong on one side of the hole; the cap rule must agree with the
 * winding number. Points in the neck tube, above and below the opening. */
static void cpt_open_neck(void)
{
    void *mb, *cb;
    hair_mesh *m;
    hair_mesh_info in;
    hair_cpt *c;
    uint32_t i, bad = 0, n = 0;
    float lo = 1e9f;
    const char *dir;
    REQUIRE_DATA(dir);
    m = test_mesh_ict(&mb);
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_mesh_get_info(m, &in);
    lo = in.bounds_min[1];
    for (i = 0; i < 200; i++) {
        /* a column through the neck's middle, around the rim's height */
        float p[3], d;
        double q[3], w;
        p[0] = -2.0f + 4.0f * (float)(i % 10) / 9.0f;
        p[1] = lo + 0.2f + 3.0f * (float)(i / 10) / 19.0f;
        p[2] = 2.5f;
        hair_cpt_query(c, p, &d, NULL);
        q[0] = p[0], q[1] = p[1], q[2] = p[2];
        w = test_mesh_winding(m, q);
        if (fabs(w - 0.5) < 0.1) continue;
        n++;
        if ((w > 0.5) != (d < 0)) bad++;
    }
    printf("cpt: ICT open neck, %u of %u signs differ from the winding number\n", bad, n);
    CHECK(n >= 20 && bad == 0);
    free(cb);
    free(mb);
}

/* Trilinear D within the voxel diagonal of the exact distance, at random
 * points near the head. */
static void cpt_trilinear_bound(void)
{
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    hair_cpt_stats s;
    uint64_t seed = 20261212;
    double diag, worst = 0;
    int i;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_cpt_get_stats(c, &s);
    diag = sqrt(s.voxel[0] * s.voxel[0] + s.voxel[1] * s.voxel[1] + s.voxel[2] * s.voxel[2]);
    printf("cpt: trilinear bound, seed %llu\n", (unsigned long long)seed);
    for (i = 0; i < 120; i++) {
        float p[3], d;
        double q[3], e;
        int k;
        for (k = 0; k < 3; k++) {
            p[k] = test_rand_in(&seed, s.bounds_min[k], s.bounds_max[k]);
        }
        hair_cpt_query(c, p, &d, NULL);
        q[0] = p[0], q[1] = p[1], q[2] = p[2];
        e = fabs(d - test_mesh_distance(m, q));
        if (e > worst) worst = e;
    }
    printf("cpt: trilinear D error at most %.3f cm (voxel diagonal %.3f cm)\n", worst, diag);
    CHECK(worst <= diag);
    free(cb);
    free(mb);
}

/* The gradient is the derivative of the trilinear D (since the grid keeps
 * D only): central differences of D inside a cell give it back, and near
 * the head, where D is the distance to a smooth surface, it points along
 * the exact distance's gradient (by central differences of the brute-force
 * distance) and is about unit length. */
static void cpt_gradient_is_dd(void)
{
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    hair_cpt_stats s;
    uint64_t seed = 555;
    double worst_fd = 0, worst_len = 0, sum_angle = 0;
    uint32_t near = 0, wide = 0;
    int i;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_cpt_get_stats(c, &s);
    for (i = 0; i < 1500; i++) {
        float p[3], d, g[3], cell[3];
        double q[3], e[3], len = 0, dot = 0, glen = 0;
        int k;
        for (k = 0; k < 3; k++) {
            /* a point away from the cell's faces, so +-h stays in the cell */
            float f = test_rand_in(&seed, 0.1f, 0.9f);
            cell[k] = (float)(uint32_t)test_rand_in(&seed, 1, (float)(k == 0 ? s.nx : k == 1 ? s.ny : s.nz) - 2);
            p[k] = s.bounds_min[k] + s.voxel[k] * (cell[k] + f);
        }
        CHECK(hair_cpt_query(c, p, &d, g));
        for (k = 0; k < 3; k++) {
            const float h = 0.05f * s.voxel[k];
            float a[3], b[3], da, db;
            memcpy(a, p, sizeof a);
            memcpy(b, p, sizeof b);
            a[k] -= h;
            b[k] += h;
            hair_cpt_query(c, a, &da, NULL);
            hair_cpt_query(c, b, &db, NULL);
            e[k] = fabs((db - da) / (2 * h) - g[k]);
            if (e[k] > worst_fd) worst_fd = e[k];
        }
        if (fabs(d) > 2 * s.voxel[0] || fabs(d) < 0.5 * s.voxel[0]) continue;
        /* near the surface: against the exact distance's gradient */
        for (k = 0; k < 3; k++) {
            double a[3], b[3];
            const double h = 1e-3;
            a[0] = b[0] = p[0], a[1] = b[1] = p[1], a[2] = b[2] = p[2];
            a[k] -= h;
            b[k] += h;
            q[k] = (test_mesh_distance(m, b) - test_mesh_distance(m, a)) / (2 * h);
            len += q[k] * q[k];
            glen += (double)g[k] * g[k];
            dot += q[k] * g[k];
        }
        len = sqrt(len);
        glen = sqrt(glen);
        if (len < 0.9) continue; /* a kink of the exact distance */
        near++;
        {
            double cosang = dot / (len * glen), ang = acos(cosang > 1 ? 1 : cosang);
            sum_angle += ang;
            if (ang > 0.35) wide++;
        }
        if (fabs(glen - 1) > worst_len) worst_len = fabs(glen - 1);
    }
    printf("cpt: gradient = dD: central differences within %.2e; %u points near the head: mean angle to the exact gradient %.3f rad, "
           "%u above 0.35 rad, length within %.3f of 1\n",
           worst_fd, near, near ? sum_angle / near : 0, wide, worst_len);
    CHECK(worst_fd < 2e-3);
    CHECK(near > 100);
    CHECK(sum_angle / near < 0.08);
    CHECK(wide * 20 <= near);
    free(cb);
    free(mb);
}

/* Eq. 6: a point inside (D < 0) moves to p - D(p) grad D(p), the gradient
 * normalised (and 0.1% further, to get past the surface), again while D
 * stays negative. Points outside do not move. Where that one step lands
 * outside, push_out must put the point exactly there; every moved point
 * must end on the surface, not deep inside and not pushed beyond it: the
 * exact distance afterwards within half a voxel either side. */
static void cpt_push_out(void)
{
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    hair_cpt_stats s;
    enum { N = 150 };
    float pts[3 * N], orig[3 * N];
    uint32_t i, inside = 0, moved, one_step = 0;
    double deepest = 0, farthest = 0, worst_step = 0;
    uint64_t seed = 7;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_cpt_get_stats(c, &s);
    for (i = 0; i < 3 * N; i++) pts[i] = test_rand_in(&seed, -9.0f, 9.0f);
    memcpy(orig, pts, sizeof pts);
    for (i = 0; i < N; i++) {
        double q[3] = {pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]};
        if (test_mesh_distance(m, q) < 0) inside++;
    }
    moved = hair_cpt_push_out(c, pts, N, 3);
    CHECK(moved >= inside * 9 / 10 && inside > 20);
    for (i = 0; i < N; i++) {
        const float *p0 = orig + 3 * i, *p1 = pts + 3 * i;
        float d0, g[3], d1, d_step, step[3];
        double q[3] = {p1[0], p1[1], p1[2]}, exact, glen;
        int k;
        hair_cpt_query(c, p0, &d0, g);
        if (!(d0 < 0)) {
            CHECK_MSG(!memcmp(p0, p1, 3 * sizeof(float)), "point %u outside (D = %g) moved", i, (double)d0);
            continue;
        }
        hair_cpt_query(c, p1, &d1, NULL);
        CHECK_MSG(d1 >= -HAIR_CPT_TOLERANCE * s.voxel[0], "point %u still at D = %g", i, (double)d1);
        exact = test_mesh_distance(m, q);
        if (-exact > deepest) deepest = -exact;
        if (exact > farthest) farthest = exact;
        /* eq. 6's step, and where it lands */
        glen = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
        CHECK(glen > 0);
        for (k = 0; k < 3; k++) step[k] = p0[k] - (float)(1.001 * d0 * g[k] / glen);
        hair_cpt_query(c, step, &d_step, NULL);
        if (d_step >= 0) { /* one step is enough: push_out must stop there */
            double e = 0;
            for (k = 0; k < 3; k++) e += ((double)p1[k] - step[k]) * ((double)p1[k] - step[k]);
            e = sqrt(e);
            if (e > worst_step) worst_step = e;
            CHECK_MSG(e <= 1e-4, "point %u at D = %.4f ended %.4g cm from p - D grad D", i, (double)d0, e);
            one_step++;
        }
    }
    printf("cpt: %u of %u points inside, %u moved (%u by one step of eq. 6, within %.2g cm of it); afterwards %.4f cm deep to %.4f cm "
           "outside (voxel %.3f cm, exact distance)\n",
           inside, N, moved, one_step, worst_step, deepest, farthest, (double)s.voxel[0]);
    CHECK(one_step >= moved / 2);
    CHECK_MSG(deepest <= 0.5 * s.voxel[0], "a point is left %.4f cm deep", deepest);
    CHECK_MSG(farthest <= 0.5 * s.voxel[0], "a point is pushed %.4f cm beyond the surface", farthest);
    free(cb);
    free(mb);
}

static int32_t count_progress(void *user, float f)
{
    float *last = user;
    if (f < *last) return 1; /* must not go backwards */
    *last = f;
    return 0;
}

static int32_t cancel_progress(void *user, float f)
{
    (void)user;
    return f > 0.3f;
}

static void cpt_bad_input(void)
{
    hair_cpt_desc d;
    hair_cpt *c;
    void *mb, *mem;
    hair_mesh *m, *empty;
    float last = 0, p[3] = {0, 0, 0}, dd;
    size_t bytes;
    hair_cpt_desc_init(&d);
    d.nx = 1;
    CHECK(hair_cpt_size(&d) == 0 && strstr(hair_cpt_desc_error(&d), "nx"));
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = 2048;
    CHECK(hair_cpt_size(&d) == 0 && strstr(hair_cpt_desc_error(&d), "HAIR_CPT_MAX_NODES"));
    hair_cpt_desc_init(&d);
    d.band = 0.5f;
    CHECK(hair_cpt_size(&d) == 0 && strstr(hair_cpt_desc_error(&d), "band"));
    hair_cpt_desc_init(&d);
    d.bounds_min[0] = (float)NAN;
    CHECK(hair_cpt_size(&d) == 0 && strstr(hair_cpt_desc_error(&d), "finite"));
    CHECK(hair_cpt_desc_error(NULL) != NULL);
    /* a grid too large for the memory given */
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = 16;
    bytes = hair_cpt_size(&d);
    CHECK(bytes > 16 * 16 * 16 * 20);
    mem = malloc(bytes);
    CHECK(hair_cpt_init(&d, mem, bytes - 100, &c) == HAIR_E_MEMORY && c == NULL);
    CHECK_OK(hair_cpt_init(&d, mem, bytes, &c));
    /* before a build every point is far */
    CHECK(hair_cpt_query(c, p, &dd, NULL) == 0 && dd == HAIR_CPT_FAR);
    CHECK(hair_cpt_push_out(c, p, 1, 3) == 0);
    /* an empty mesh */
    empty = test_mesh_new(4, 4, &mb);
    CHECK(empty);
    CHECK(hair_cpt_build(c, empty, NULL, NULL) == HAIR_E_ARGUMENT && strstr(hair_cpt_message(c), "empty"));
    CHECK(hair_cpt_build(c, NULL, NULL, NULL) == HAIR_E_ARGUMENT);
    free(mb);
    m = sphere_mesh(5.0f, 2, &mb);
    CHECK(m);
    CHECK_OK(hair_cpt_build(c, m, count_progress, &last));
    CHECK(last == 1.0f);
    CHECK(hair_cpt_build(c, m, cancel_progress, NULL) == HAIR_E_STATE && strstr(hair_cpt_message(c), "cancelled"));
    CHECK(hair_cpt_query(c, p, &dd, NULL) == 0 && dd == HAIR_CPT_FAR);
    /* a box of zero size */
    hair_cpt_desc_init(&d);
    d.nx = d.ny = d.nz = 16;
    d.bounds_min[0] = d.bounds_min[1] = d.bounds_min[2] = 1;
    d.bounds_max[0] = d.bounds_max[1] = 2;
    d.bounds_max[2] = 1;
    CHECK_OK(hair_cpt_init(&d, mem, bytes, &c));
    CHECK(hair_cpt_build(c, m, NULL, NULL) == HAIR_OK); /* falls back to the mesh's box */
    free(mem);
    free(mb);
}

/* The strands of ctx equal, bit for bit, those a context that never had a
 * head attached generates for the same model (saved and loaded). */
static int strands_as_generated(hair_ctx *ctx)
{
    hair_ctx *fresh = test_ctx_new(NULL);
    hair_strands_view a, b;
    size_t n = hair_model_save_size(ctx), got = 0;
    void *buf = malloc(n);
    int same = 0;
    if (fresh && buf && hair_model_save(ctx, buf, n, &got, NULL, 0) == HAIR_OK && hair_model_load(fresh, buf, got) == HAIR_OK &&
        hair_update(fresh) == HAIR_OK) {
        hair_strands_get_view(ctx, &a);
        hair_strands_get_view(fresh, &b);
        same = a.strand_count == b.strand_count && a.vertices_per_strand == b.vertices_per_strand &&
               !memcmp(a.positions, b.positions, sizeof(float) * 3 * a.strand_count * a.vertices_per_strand);
    }
    free(buf);
    test_ctx_free(fresh);
    return same;
}

/* Strands and skeletons pushed out of the built-in head; detached, the
 * strands are again those generated without it. */
static void cpt_collision(void)
{
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    hair_cpt_stats s;
    hair_ctx *ctx = test_ctx_example(3);
    hair_strands_view v;
    uint32_t i, j, deep_before = 0;
    float worst = 0, *generated;
    size_t bytes;
    CHECK(m && ctx);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_cpt_get_stats(c, &s);
    hair_strands_get_view(ctx, &v);
    bytes = sizeof(float) * 3 * v.strand_count * v.vertices_per_strand;
    generated = malloc(bytes);
    CHECK(generated);
    memcpy(generated, v.positions, bytes);
    for (i = 0; i < v.strand_count; i++)
        for (j = 1; j < v.vertices_per_strand; j++) {
            float d;
            hair_cpt_query(c, v.positions + 3 * ((size_t)i * v.vertices_per_strand + j), &d, NULL);
            if (d < -HAIR_CPT_TOLERANCE * s.voxel[0]) deep_before++;
        }
    CHECK(hair_collision_set(ctx, c, 8) == HAIR_E_ARGUMENT);
    CHECK_OK(hair_collision_set(ctx, c, HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    for (i = 0; i < v.strand_count; i++)
        for (j = 1; j < v.vertices_per_strand; j++) {
            float d;
            hair_cpt_query(c, v.positions + 3 * ((size_t)i * v.vertices_per_strand + j), &d, NULL);
            if (-d > worst) worst = -d;
        }
    printf("cpt: example style on the built-in head: %u vertices inside before, deepest after %.4f cm (tolerance %.3f cm)\n",
           deep_before, worst, HAIR_CPT_TOLERANCE * s.voxel[0]);
    CHECK(deep_before > 0);
    CHECK(worst <= HAIR_CPT_TOLERANCE * s.voxel[0]);
    /* detached, the update gives the strands as first generated again */
    CHECK_OK(hair_collision_set(ctx, NULL, 0));
    CHECK_OK(hair_update(ctx));
    hair_strands_get_view(ctx, &v);
    CHECK_MSG(!memcmp(generated, v.positions, bytes), "strands detached from the head differ from those generated before");
    free(generated);
    CHECK_OK(hair_collision_set(ctx, c, HAIR_COLLIDE_STRANDS | HAIR_COLLIDE_SKELETONS));
    /* a skeleton dragged into the head stays out */
    {
        hair_cluster root = hair_cluster_first_root(ctx);
        hair_edit_desc ed;
        hair_gc g;
        uint32_t k;
        hair_edit_desc_init(&ed);
        ed.control_point = 4;
        ed.whole = 1;
        CHECK_OK(hair_edit_begin(ctx, root, &ed));
        CHECK_OK(hair_edit_move(ctx, 0, -6, -4));
        CHECK_OK(hair_edit_end(ctx));
        CHECK_OK(hair_cluster_get_gc(ctx, root, &g));
        for (k = 1; k < g.control_points; k++) {
            float d;
            hair_cpt_query(c, g.points[k], &d, NULL);
            CHECK_MSG(d >= -HAIR_CPT_TOLERANCE * s.voxel[0], "control point %u at D = %g", k, (double)d);
        }
        /* its children follow and are pushed too */
        {
            hair_cluster ch = hair_cluster_first_child(ctx, root);
            CHECK_OK(hair_cluster_get_gc(ctx, ch, &g));
            for (k = 1; k < g.control_points; k++) {
                float d;
                hair_cpt_query(c, g.points[k], &d, NULL);
                CHECK_MSG(d >= -HAIR_CPT_TOLERANCE * s.voxel[0], "child control point %u at D = %g", k, (double)d);
            }
        }
    }
    /* detached after the edit: the strands are those the edited model
     * generates without a head (its skeletons stay where they were pushed) */
    CHECK_OK(hair_update(ctx));
    CHECK(!strands_as_generated(ctx)); /* attached, the strands were pushed */
    CHECK_OK(hair_collision_set(ctx, NULL, 0));
    CHECK_OK(hair_update(ctx));
    CHECK_MSG(strands_as_generated(ctx), "strands detached from the head differ from those the model generates");
    free(cb);
    free(mb);
}

/* The deepest control point k >= 1 of c and everything below it (D < 0
 * inside), as a positive depth (0 when all are out). */
static double deepest_skeleton(hair_ctx *ctx, const hair_cpt *c, hair_cluster top, uint32_t *count)
{
    hair_cluster stack[256], k;
    uint32_t n = 0, sp = 0, j;
    double worst = 0;
    stack[sp++] = top;
    while (sp) {
        hair_cluster s = stack[--sp];
        hair_gc g;
        hair_cluster_get_gc(ctx, s, &g);
        n++;
        for (j = 1; j < g.control_points; j++) {
            float d;
            hair_cpt_query(c, g.points[j], &d, NULL);
            if (-d > worst) worst = -d;
        }
        for (k = hair_cluster_first_child(ctx, s); k.id; k = hair_cluster_next_sibling(ctx, k))
            if (sp < 256) stack[sp++] = k;
    }
    if (count) *count = n;
    return worst;
}

/* With skeleton avoidance on, the skeletons subdivision, paste and a
 * contour's move make are pushed out as edited ones are (§5.4). A root is
 * first dragged into the head with avoidance off. */
static void cpt_collision_made_skeletons(void)
{
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    hair_cpt_stats s;
    hair_ctx *ctx = test_ctx_example(3);
    hair_cluster root, other;
    hair_edit_desc ed;
    hair_subdivide_desc sd;
    double tol, before;
    uint32_t n;
    CHECK(m && ctx);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    hair_cpt_get_stats(c, &s);
    tol = HAIR_CPT_TOLERANCE * s.voxel[0];
    root = hair_cluster_first_root(ctx);
    other = hair_cluster_next_sibling(ctx, root);
    CHECK_OK(hair_cluster_delete_children(ctx, root));
    hair_edit_desc_init(&ed);
    ed.control_point = 4;
    ed.whole = 1;
    {
        /* the middle of the skeleton pulled most of the way to the head's centre */
        hair_gc g;
        CHECK_OK(hair_cluster_get_gc(ctx, root, &g));
        CHECK_OK(hair_edit_begin(ctx, root, &ed));
        CHECK_OK(hair_edit_move(ctx, -0.8f * g.points[4][0], -0.8f * g.points[4][1], -0.8f * g.points[4][2]));
        CHECK_OK(hair_edit_end(ctx));
    }
    before = deepest_skeleton(ctx, c, root, NULL);
    CHECK_MSG(before > 1.0, "the dragged root reaches only %g cm into the head", before);
    CHECK_OK(hair_collision_set(ctx, c, HAIR_COLLIDE_SKELETONS));
    /* subdivision: the children follow the root into the head, and are pushed out */
    hair_subdivide_desc_init(&sd);
    sd.count = 5;
    CHECK_OK(hair_cluster_subdivide(ctx, root, &sd, NULL, 0));
    {
        hair_cluster k;
        double worst = 0;
        for (k = hair_cluster_first_child(ctx, root); k.id; k = hair_cluster_next_sibling(ctx, k)) {
            double d = deepest_skeleton(ctx, c, k, NULL);
            if (d > worst) worst = d;
        }
        printf("cpt: a root %.2f cm into the head subdivided: children at most %.4f cm in\n", before, worst);
        CHECK_MSG(worst <= tol, "a child made by subdivision is %g cm in the head", worst);
    }
    /* paste: other's style copied onto the root */
    CHECK_OK(hair_cluster_paste(ctx, other, &root, 1));
    {
        hair_cluster k;
        double worst = 0;
        for (k = hair_cluster_first_child(ctx, root); k.id; k = hair_cluster_next_sibling(ctx, k)) {
            double d = deepest_skeleton(ctx, c, k, &n);
            if (d > worst) worst = d;
        }
        printf("cpt: %s pasted onto it: copies at most %.4f cm in\n", "a style", worst);
        CHECK_MSG(worst <= tol, "a pasted copy is %g cm in the head", worst);
    }
    CHECK_OK(hair_collision_set(ctx, NULL, 0));
    test_ctx_free(ctx);
    free(cb);
    free(mb);
}

static void cpt_query_points_match_single(void)
{
    /* the array form gives hair_cpt_query's values bit for bit, strided,
     * with points outside the grid (and NaN) far, and counts the inside */
    void *mb, *cb;
    hair_mesh *m = sphere_mesh(5.0f, 3, &mb);
    hair_cpt *c;
    enum { N = 500, STRIDE = 4 };
    static float pts[N * STRIDE], d[N], g[3 * N];
    uint32_t i, inside = 0, expect = 0;
    uint64_t s = 99;
    CHECK(m);
    c = cpt_new(m, 32, 2.0f, &cb);
    CHECK(c);
    for (i = 0; i < N * STRIDE; i++) pts[i] = test_rand_in(&s, -9.0f, 9.0f); /* some beyond the grid */
    pts[7 * STRIDE + 1] = NAN;
    CHECK_OK(hair_cpt_query_points(c, pts, N, STRIDE, d, g, &inside));
    for (i = 0; i < N; i++) {
        float d1, g1[3];
        expect += (uint32_t)hair_cpt_query(c, pts + i * STRIDE, &d1, g1);
        CHECK_MSG(!memcmp(&d1, &d[i], sizeof d1) && !memcmp(g1, g + 3 * i, sizeof g1), "point %u", i);
    }
    CHECK(d[7] == HAIR_CPT_FAR);
    CHECK(inside == expect && inside > N / 4 && inside < N);
    /* either output may be left out; bad arguments are refused */
    CHECK_OK(hair_cpt_query_points(c, pts, N, STRIDE, NULL, g, NULL));
    CHECK_OK(hair_cpt_query_points(c, pts, 0, 3, NULL, NULL, &inside) );
    CHECK(inside == 0);
    CHECK(hair_cpt_query_points(c, pts, N, 2, d, g, &inside) == HAIR_E_ARGUMENT);
    CHECK(hair_cpt_query_points(c, NULL, N, 3, d, g, &inside) == HAIR_E_ARGUMENT);
    CHECK(hair_cpt_query_points(NULL, pts, N, 3, d, g, &inside) == HAIR_E_ARGUMENT);
    free(cb);
    free(mb);
}

static void cpt_query_points_blocks(void)
{
    /* hair_cpt_query_points works in blocks (prefetching the next): every
     * count around the block sizes, stride 3 and 5, each output alone,
     * points in strand-like runs that leave and re-enter the grid, and a
     * transform not built yet; always hair_cpt_query's bits */
    void *mb, *cb, *mem;
    hair_mesh *m = sphere_mesh(5.0f, 3, &mb);
    hair_cpt *c, *unbuilt;
    hair_cpt_desc desc;
    enum { N = 200, STRIDE = 5 };
    static float pts[N * STRIDE], d[N + 1], g[3 * N + 3], d2[N + 1], g2[3 * N + 3];
    static const uint32_t counts[] = {0, 1, 2, 15, 16, 17, 31, 32, 33, 47, 48, 49, 63, 64, 65, 127, 128, 129, N};
    uint32_t i, k, s3;
    uint64_t s = 4242;
    CHECK(m);
    c = cpt_new(m, 32, 2.0f, &cb);
    CHECK(c);
    for (i = 0; i < N; i++) {
        /* a walk through the grid and out of it, with jumps */
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        for (k = 0; k < STRIDE; k++) pts[i * STRIDE + k] = -10.0f + 0.1f * (float)i + (k == 1 ? 4.0f * (float)((s >> 40) & 0xFF) / 256.0f : 0.0f);
    }
    for (s3 = 0; s3 < 2; s3++) {
        const uint32_t stride = s3 ? STRIDE : 3;
        const uint32_t n_max = s3 ? N : N * STRIDE / 3;
        for (k = 0; k < sizeof counts / sizeof counts[0]; k++) {
            uint32_t n = counts[k] < n_max ? counts[k] : n_max, inside = 12345, expect = 0;
            memset(d, 0xAB, sizeof d);
            memset(g, 0xAB, sizeof g);
            CHECK_OK(hair_cpt_query_points(c, pts, n, stride, d, g, &inside));
            CHECK_OK(hair_cpt_query_points(c, pts, n, stride, d2, NULL, NULL));
            CHECK_OK(hair_cpt_query_points(c, pts, n, stride, NULL, g2, NULL));
            for (i = 0; i < n; i++) {
                float d1, g1[3];
                expect += (uint32_t)hair_cpt_query(c, pts + (size_t)i * stride, &d1, g1);
                CHECK_MSG(!memcmp(&d1, &d[i], sizeof d1) && !memcmp(g1, g + 3 * i, sizeof g1), "stride %u count %u point %u", stride, n, i);
                CHECK_MSG(!memcmp(&d1, &d2[i], sizeof d1) && !memcmp(g1, g2 + 3 * i, sizeof g1), "stride %u count %u point %u alone", stride, n, i);
            }
            CHECK_MSG(inside == expect, "stride %u count %u: inside %u, expected %u", stride, n, inside, expect);
            /* nothing written past the count */
            CHECK(((const unsigned char *)&d[n])[0] == 0xAB && ((const unsigned char *)&g[3 * n])[0] == 0xAB);
        }
    }
    /* before a build: every point far, none inside */
    hair_cpt_desc_init(&desc);
    desc.nx = desc.ny = desc.nz = 8;
    mem = malloc(hair_cpt_size(&desc));
    CHECK(mem);
    CHECK_OK(hair_cpt_init(&desc, mem, hair_cpt_size(&desc), &unbuilt));
    {
        uint32_t inside = 1;
        CHECK_OK(hair_cpt_query_points(unbuilt, pts, 40, 3, d, g, &inside));
        CHECK(inside == 0);
        for (i = 0; i < 40; i++) CHECK(d[i] == HAIR_CPT_FAR && g[3 * i] == 0 && g[3 * i + 1] == 0 && g[3 * i + 2] == 0);
    }
    free(mem);
    free(cb);
    free(mb);
}

static void cpt_push_out_blocks(void)
{
    /* hair_cpt_push_out looks points up in blocks first: it moves the same
     * points to the same bits as when called on one point at a time */
    void *mb, *cb;
    hair_mesh *m = test_mesh_default_head(&mb);
    hair_cpt *c;
    enum { N = 700, STRIDE = 4 };
    static float a[N * STRIDE], b[N * STRIDE];
    uint32_t i, moved, expect = 0;
    uint64_t s = 31337;
    CHECK(m);
    c = cpt_new(m, 64, 2.0f, &cb);
    CHECK(c);
    for (i = 0; i < N * STRIDE; i++) a[i] = test_rand_in(&s, -12.0f, 12.0f);
    memcpy(b, a, sizeof a);
    moved = hair_cpt_push_out(c, a, N, STRIDE);
    for (i = 0; i < N; i++) expect += hair_cpt_push_out(c, b + (size_t)i * STRIDE, 1, STRIDE);
    printf("cpt: push_out in blocks moved %u of %u points\n", moved, N);
    CHECK(moved == expect && moved > 20);
    CHECK(!memcmp(a, b, sizeof a));
    free(cb);
    free(mb);
}

const test_case cpt_tests[] = {
    {"cpt_sphere", cpt_sphere},
    {"cpt_torus", cpt_torus},
    {"cpt_builtin_head", cpt_builtin_head},
    {"cpt_shared_heads", cpt_shared_heads},
    {"cpt_open_neck", cpt_open_neck},
    {"cpt_trilinear_bound", cpt_trilinear_bound},
    {"cpt_gradient_is_dd", cpt_gradient_is_dd},
    {"cpt_push_out", cpt_push_out},
    {"cpt_bad_input", cpt_bad_input},
    {"cpt_collision", cpt_collision},
    {"cpt_collision_made_skeletons", cpt_collision_made_skeletons},
    {"cpt_query_points_match_single", cpt_query_points_match_single},
    {"cpt_query_points_blocks", cpt_query_points_blocks},
    {"cpt_push_out_blocks", cpt_push_out_blocks},
    {NULL, NULL},
};
