/* Meshes: the OBJ parser on good, malformed and truncated input, the load
 * transform, validation, adjacency, the shared heads when present, and the
 * closest point and ray queries against brute force. */
#include "test_geom.h"

/* ---- parser ---------------------------------------------------------------- */

/* A unit cube written in every corner form, with comments, groups,
 * CRLF line ends, extra vertex values and a quad per side. */
static const char cube_obj[] =
    "# cube\r\n"
    "mtllib cube.mtl\n"
    "o Cube\n"
    "v 0 0 0\n"
    "v 1 0 0 1.0\n"
    "v 1 1 0 0.5 0.5 0.5\n"
    "v 0 1 0\r\n"
    "v 0 0 1\n"
    "v 1 0 1\n"
    "v 1 1 1\n"
    "v 0 1 1   # trailing comment\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
    "g sides\nusemtl skin\ns 1\n"
    "f 1/1/1 4/4/1 3/3/1 2/2/1\n"
    "f 5//2 6//2 7//2 8//2\n"
    "f 1/1 2/2 6/3 5/4\n"
    "f -5 -1 -2 -6\n"    /* 4 8 7 3: the top, relative */
    "f 1 5 8\n"
    "f 1 8 4\n"
    "\tf 2 3 7 6\n"
    "l 1 2\n";

static void mesh_obj_good(void)
{
    void *block;
    hair_mesh *m = test_mesh_new(8, 12, &block);
    hair_mesh_info in;
    uint32_t nv, nt, i;
    double vol = 0;
    CHECK(m);
    CHECK_OK(hair_mesh_obj_counts(cube_obj, sizeof cube_obj - 1, &nv, &nt));
    CHECK(nv == 8 && nt == 12);
    CHECK_OK(hair_mesh_parse_obj(m, cube_obj, sizeof cube_obj - 1, NULL));
    hair_mesh_get_info(m, &in);
    CHECK(in.vertex_count == 8 && in.triangle_count == 12);
    CHECK_MSG(in.boundary_edges == 0 && in.nonmanifold_edges == 0 && in.inconsistent_edges == 0, "edges %u %u %u",
              in.boundary_edges, in.nonmanifold_edges, in.inconsistent_edges);
    CHECK(in.bounds_min[0] == 0 && in.bounds_max[2] == 1);
    /* the top face came from relative indices: vertex 4 3 7 8 */
    CHECK(in.indices[3 * 6] == 3 && in.indices[3 * 6 + 1] == 7 && in.indices[3 * 6 + 2] == 6);
    /* outward orientation: positive signed volume */
    for (i = 0; i < in.triangle_count; i++) {
        const float *a = in.positions + 3 * in.indices[3 * i], *b = in.positions + 3 * in.indices[3 * i + 1],
                    *c = in.positions + 3 * in.indices[3 * i + 2];
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    CHECK_NEAR(vol, 1.0, 1e-6);
    /* a vertex normal points out along the diagonal */
    CHECK_NEAR(in.normals[3 * 6] + in.normals[3 * 6 + 1] + in.normals[3 * 6 + 2], sqrt(3.0), 1e-3);
    free(block);
}

static void mesh_obj_numbers(void)
{
    static const char src[] = "v 1e2 -2.5E-1 +.5\nv -0 0.000001 3\nv 0 1 0\nv 123456789012345678901234 0 1.\nf 1 2 3\n";
    void *block;
    hair_mesh *m = test_mesh_new(4, 1, &block);
    hair_mesh_info in;
    hair_mesh_load_desc d;
    CHECK(m);
    hair_mesh_load_desc_init(&d);
    d.flags = HAIR_MESH_DROP_DEGENERATE;
    CHECK_MSG(hair_mesh_parse_obj(m, src, sizeof src - 1, &d) == HAIR_OK, "%s", hair_mesh_message(m));
    hair_mesh_get_info(m, &in);
    CHECK(in.positions[0] == 100.0f && in.positions[1] == -0.25f && in.positions[2] == 0.5f);
    CHECK_NEAR(in.positions[9], 1.23456789e23, 1e16);
    CHECK(in.positions[11] == 1.0f && in.positions[4] == 0.000001f && in.positions[5] == 3.0f);
    free(block);
}

static void mesh_obj_malformed(void)
{
    static const struct {
        const char *src;
        const char *msg;
    } bad[] = {
        {"", "no faces"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\n", "line 4: no faces"},
        {"v 0 0\nf 1 1 1\n", "line 1: needs 3"},
        {"v 0 0 x\n", "line 1: malformed"},
        {"v 0 0 1e\n", "line 1: malformed"},
        {"v 0 0 1e99\n", "line 1: malformed or out-of-range"},
        {"v nan 0 0\n", "line 1: malformed"},
        {"v inf 0 0\n", "line 1: malformed"},
        {"v 0 0 0 0 0 0 0 0\n", "line 1: too many"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "line 4: a face needs at least 3"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: vertex index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "line 4: vertex index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 2 3\n", "line 4: vertex index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", "line 4: texture index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", "line 5: normal index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", "line 4: malformed face corner"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n", "line 4: malformed face corner"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", "line 4: vertex index out of range"},
        {"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "degenerate"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", "degenerate"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n", "more vertices than the mesh holds"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\nf 2 3 1\n", "more triangles than the mesh holds"},
    };
    void *block;
    hair_mesh *m = test_mesh_new(3, 2, &block);
    size_t i;
    CHECK(m);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        hair_mesh_info in;
        hair_result r = hair_mesh_parse_obj(m, bad[i].src, strlen(bad[i].src), NULL);
        CHECK_MSG(r < 0, "case %u parsed", (unsigned)i);
        CHECK_MSG(strstr(hair_mesh_message(m), bad[i].msg), "case %u: message \"%s\" lacks \"%s\"", (unsigned)i,
                  hair_mesh_message(m), bad[i].msg);
        hair_mesh_get_info(m, &in);
        CHECK(in.triangle_count == 0 && in.vertex_count == 0);
    }
    free(block);
}

/* Every prefix of a good file, placed at the very end of its allocation:
 * it parses or fails with a message naming a line, never reads past. */
static void mesh_obj_truncated_prefixes(void)
{
    const size_t n = sizeof cube_obj - 1;
    void *block;
    hair_mesh *m = test_mesh_new(8, 12, &block);
    size_t len, ok = 0;
    CHECK(m);
    for (len = 0; len < n; len++) {
        char *buf = malloc(len ? len : 1);
        hair_result r;
        CHECK(buf);
        memcpy(buf, cube_obj, len);
        r = hair_mesh_parse_obj(m, len ? buf : NULL, len, NULL);
        if (r == HAIR_OK) ok++;
        else if (!strstr(hair_mesh_message(m), "line ")) {
            free(buf);
            CHECK_MSG(0, "prefix %u: message \"%s\"", (unsigned)len, hair_mesh_message(m));
        }
        free(buf);
    }
    /* prefixes ending after a complete face parse, the rest fail */
    CHECK(ok > 0 && ok < n);
    free(block);
}

static void mesh_set_and_validate(void)
{
    const float tri[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const uint32_t tet[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    float nan_pts[12];
    uint32_t bad_ix[12];
    void *block;
    hair_mesh *m = test_mesh_new(4, 4, &block);
    hair_mesh_info in;
    hair_mesh_load_desc d;
    CHECK(m);
    CHECK(hair_mesh_size(0, 10) == 0);
    CHECK(hair_mesh_size(10, HAIR_MESH_MAX_TRIANGLES + 1) == 0);
    CHECK(hair_mesh_init(4, 4, block, 16, &m) == HAIR_E_MEMORY);
    free(block);
    m = test_mesh_new(4, 4, &block);
    CHECK(m);
    CHECK_OK(hair_mesh_set(m, tri, 4, tet, 4, NULL));
    hair_mesh_get_info(m, &in);
    CHECK(in.boundary_edges == 0 && in.triangle_count == 4);
    /* NaN vertex */
    memcpy(nan_pts, tri, sizeof tri);
    nan_pts[4] = (float)NAN;
    CHECK(hair_mesh_set(m, nan_pts, 4, tet, 4, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_mesh_message(m), "vertex 1 is not finite"));
    hair_mesh_get_info(m, &in);
    CHECK(in.triangle_count == 0);
    /* empty, out of range, degenerate, too large */
    CHECK(hair_mesh_set(m, tri, 4, tet, 0, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_mesh_message(m), "empty"));
    memcpy(bad_ix, tet, sizeof tet);
    bad_ix[5] = 4;
    CHECK(hair_mesh_set(m, tri, 4, bad_ix, 4, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_mesh_message(m), "triangle 1 index 4 is out of range"));
    bad_ix[5] = 0;
    CHECK(hair_mesh_set(m, tri, 4, bad_ix, 4, NULL) == HAIR_E_ARGUMENT);
    CHECK(strstr(hair_mesh_message(m), "triangle 1 (0, 1, 0) is degenerate"));
    hair_mesh_load_desc_init(&d);
    d.flags = HAIR_MESH_DROP_DEGENERATE;
    CHECK_OK(hair_mesh_set(m, tri, 4, bad_ix, 4, &d));
    hair_mesh_get_info(m, &in);
    CHECK(in.triangle_count == 3 && in.dropped_triangles == 1 && in.boundary_edges == 3);
    CHECK(hair_mesh_set(m, tri, 5, tet, 4, NULL) == HAIR_E_CAPACITY);
    /* bad desc values */
    hair_mesh_load_desc_init(&d);
    d.scale = 0;
    CHECK(hair_mesh_set(m, tri, 4, tet, 4, &d) == HAIR_E_ARGUMENT && strstr(hair_mesh_message(m), "scale"));
    hair_mesh_load_desc_init(&d);
    d.orientation = 7;
    CHECK(hair_mesh_set(m, tri, 4, tet, 4, &d) == HAIR_E_ARGUMENT && strstr(hair_mesh_message(m), "orientation"));
    free(block);
}

static void mesh_load_transform(void)
{
    const float tri[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const uint32_t tet[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    void *block;
    hair_mesh *m = test_mesh_new(4, 4, &block);
    hair_mesh_info in;
    hair_mesh_load_desc d;
    CHECK(m);
    hair_mesh_load_desc_init(&d);
    d.orientation = HAIR_MESH_Z_UP;
    d.scale = 10;
    d.translate[1] = 1;
    CHECK_OK(hair_mesh_set(m, tri, 4, tet, 4, &d));
    hair_mesh_get_info(m, &in);
    /* (0,0,1) z up -> (0, 10, 0) + (0, 1, 0); (0,1,0) -> (0, 1, -10) */
    CHECK(in.positions[9] == 0 && in.positions[10] == 11 && in.positions[11] == 0);
    CHECK(in.positions[6] == 0 && in.positions[7] == 1 && in.positions[8] == -10);
    hair_mesh_load_desc_init(&d);
    d.orientation = HAIR_MESH_Y_UP_FACE_NEG_Z;
    CHECK_OK(hair_mesh_set(m, tri, 4, tet, 4, &d));
    hair_mesh_get_info(m, &in);
    CHECK(in.positions[3] == -1 && in.positions[11] == -1);
    /* a mirror flips the winding so triangles stay outward */
    hair_mesh_load_desc_init(&d);
    d.orientation = HAIR_MESH_MATRIX;
    d.matrix[0] = -1;
    CHECK_OK(hair_mesh_set(m, tri, 4, tet, 4, &d));
    hair_mesh_get_info(m, &in);
    CHECK(in.indices[1] == 1 && in.indices[2] == 2 && in.inconsistent_edges == 0);
    free(block);
}

static void mesh_shared_heads(void)
{
    static const struct {
        const char *path;
        uint32_t triangles;
        uint32_t boundary;
    } heads[] = {
        {"heads/lee_perry_smith/LeePerrySmith.obj", 17672, 0},
        {"heads/ict_facekit/ict_head_neck_tri.obj", 22288, 212},
        {"tressfx_ponytail/ponytail_head.obj", 8320, 152},
        {"sintel/sintel.obj", 5952, 0xFFFFFFFFu},
    };
    size_t i;
    const char *dir;
    REQUIRE_DATA(dir);
    for (i = 0; i < sizeof heads / sizeof heads[0]; i++) {
        void *block;
        hair_mesh *m = test_mesh_shared(heads[i].path, 1.0f, HAIR_MESH_Y_UP, NULL, &block);
        hair_mesh_info in;
        CHECK_MSG(m, "%s did not load", heads[i].path);
        hair_mesh_get_info(m, &in);
        CHECK_MSG(in.triangle_count + in.dropped_triangles == heads[i].triangles, "%s: %u + %u triangles", heads[i].path,
                  in.triangle_count, in.dropped_triangles);
        if (heads[i].boundary != 0xFFFFFFFFu)
            CHECK_MSG(in.boundary_edges == heads[i].boundary && in.nonmanifold_edges == 0, "%s: %u boundary, %u non-manifold edges",
                      heads[i].path, in.boundary_edges, in.nonmanifold_edges);
        free(block);
    }
}


static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Watertight, checked independently of the library's adjacency: every
 * directed edge (a, b) appears once and its reverse (b, a) once. */
static void mesh_default_head(void)
{
    void *block, *block2;
    hair_mesh *m = test_mesh_default_head(&block), *m2 = test_mesh_default_head(&block2);
    hair_mesh_info in, in2;
    uint64_t *edges;
    uint32_t t, e, n;
    double vol = 0;
    CHECK(m && m2);
    hair_mesh_get_info(m, &in);
    hair_mesh_get_info(m2, &in2);
    printf("built-in head: %u vertices, %u triangles, box (%.2f %.2f %.2f)..(%.2f %.2f %.2f)\n", in.vertex_count, in.triangle_count,
           in.bounds_min[0], in.bounds_min[1], in.bounds_min[2], in.bounds_max[0], in.bounds_max[1], in.bounds_max[2]);
    CHECK(in.triangle_count >= 10000 && in.triangle_count <= 40000);
    CHECK(in.boundary_edges == 0 && in.nonmanifold_edges == 0 && in.inconsistent_edges == 0 && in.welded_vertices == 0);
    /* deterministic */
    CHECK(in.vertex_count == in2.vertex_count && in.triangle_count == in2.triangle_count);
    CHECK(!memcmp(in.positions, in2.positions, 12 * (size_t)in.vertex_count));
    CHECK(!memcmp(in.indices, in2.indices, 12 * (size_t)in.triangle_count));
    n = 3 * in.triangle_count;
    edges = malloc(sizeof *edges * n);
    CHECK(edges);
    for (t = 0; t < in.triangle_count; t++)
        for (e = 0; e < 3; e++) edges[3 * t + e] = ((uint64_t)in.indices[3 * t + e] << 32) | in.indices[3 * t + (e + 1) % 3];
    qsort(edges, n, sizeof *edges, cmp_u64);
    for (e = 0; e < n; e++) {
        uint64_t rev = (edges[e] << 32) | (edges[e] >> 32);
        if ((e + 1 < n && edges[e + 1] == edges[e]) || !bsearch(&rev, edges, n, sizeof *edges, cmp_u64)) {
            free(edges);
            CHECK_MSG(0, "edge %u is not shared by exactly two triangles", e);
        }
    }
    free(edges);
    for (t = 0; t < in.triangle_count; t++) {
        const float *a = in.positions + 3 * in.indices[3 * t], *b = in.positions + 3 * in.indices[3 * t + 1],
                    *c = in.positions + 3 * in.indices[3 * t + 2];
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    printf("built-in head: volume %.0f cm^3\n", vol);
    CHECK(vol > 2500 && vol < 8000);
    /* the crown is near the default scalp's 9 cm sphere */
    {
        double top[3] = {0, 12, 0};
        float o[3] = {0, 12, 0}, dir[3] = {0, -1, 0}, s;
        CHECK_OK(hair_mesh_raycast(m, o, dir, &s, NULL));
        CHECK_NEAR(12 - s, 9.0, 0.6);
        (void)top;
    }
    CHECK(hair_mesh_build_default_head(m, NULL) == HAIR_OK);
    free(block);
    free(block2);
    /* too small */
    m = test_mesh_new(100, 100, &block);
    CHECK(m && hair_mesh_build_default_head(m, NULL) == HAIR_E_CAPACITY && strstr(hair_mesh_message(m), "needs"));
    free(block);
}

/* ---- queries against brute force --------------------------------------------- */

/* hair_mesh_closest_point at many points around and inside the built-in
 * head, and near its surface, against the closest point over every
 * triangle in double precision (tests/geom.c): the same distance, a point
 * on the mesh at that distance, and the normal of a triangle there. */
static void mesh_closest_point_brute_force(void)
{
    void *block;
    hair_mesh *m = test_mesh_default_head(&block);
    hair_mesh_info in;
    uint64_t seed = 20261213;
    double worst_d = 0, worst_on = 0;
    int i, k;
    CHECK(m);
    hair_mesh_get_info(m, &in);
    printf("  mesh: closest points, seed %llu\n", (unsigned long long)seed);
    for (i = 0; i < 240; i++) {
        float p[3], out[3], nrm[3], dist;
        double q[3], ref, dp[3], on, len = 0, rt[3];
        uint32_t t, tri;
        int normal_ok = 0;
        if (i < 160) { /* anywhere in the box and 3 cm around it */
            for (k = 0; k < 3; k++) p[k] = test_rand_in(&seed, in.bounds_min[k] - 3, in.bounds_max[k] + 3);
        } else { /* within 0.05 cm of a vertex */
            const float *v = in.positions + 3 * (size_t)(test_rand_in(&seed, 0, 1) * (float)in.vertex_count);
            for (k = 0; k < 3; k++) p[k] = v[k] + test_rand_in(&seed, -0.05f, 0.05f);
        }
        CHECK_OK(hair_mesh_closest_point(m, p, out, nrm, &dist));
        for (k = 0; k < 3; k++) q[k] = p[k];
        ref = test_mesh_closest(m, q, rt, &tri);
        if (fabs(dist - ref) > worst_d) worst_d = fabs(dist - ref);
        /* 1e-5 cm: a few float ulps at the head's 21 cm */
        CHECK_MSG(fabs(dist - ref) <= 1e-5, "point %d: distance %.7f, brute force %.7f", i, (double)dist, ref);
        for (k = 0; k < 3; k++) {
            dp[k] = out[k];
            len += ((double)out[k] - p[k]) * ((double)out[k] - p[k]);
        }
        CHECK_MSG(fabs(sqrt(len) - ref) <= 1e-5, "point %d: out is %.7f away, the distance %.7f", i, sqrt(len), ref);
        on = test_triangle_distance(m, tri, dp, NULL); /* on brute force's triangle, else on another */
        if (on > 1e-5) on = test_mesh_closest(m, dp, NULL, NULL);
        if (on > worst_on) worst_on = on;
        CHECK_MSG(on <= 1e-5, "point %d: out lies %.3g cm off the mesh", i, on);
        CHECK_NEAR(sqrt((double)nrm[0] * nrm[0] + (double)nrm[1] * nrm[1] + (double)nrm[2] * nrm[2]), 1.0, 1e-5);
        /* the normal of brute force's triangle, or of another as close
         * (several share an edge or a vertex) */
        for (t = 0; t <= in.triangle_count && !normal_ok; t++) {
            const uint32_t at = t ? t - 1 : tri;
            double n[3];
            if (t && test_triangle_distance(m, at, q, NULL) > ref + 1e-5) continue;
            test_triangle_normal(m, at, n);
            normal_ok = n[0] * nrm[0] + n[1] * nrm[1] + n[2] * nrm[2] > 0.9999;
        }
        CHECK_MSG(normal_ok, "point %d: the normal (%g %g %g) is no closest triangle's", i, (double)nrm[0], (double)nrm[1], (double)nrm[2]);
    }
    printf("  mesh: 240 closest points within %.2g cm of brute force, on the mesh within %.2g cm\n", worst_d, worst_on);
    free(block);
}

/* hair_mesh_raycast from points around and inside the head in random
 * directions (not unit: s is in units of |dir|) against the first hit over
 * every triangle by plane intersection (tests/geom.c). */
static void mesh_raycast_brute_force(void)
{
    void *block;
    hair_mesh *m = test_mesh_default_head(&block);
    hair_mesh_info in;
    uint64_t seed = 20261214;
    double worst = 0;
    int i, k, hits = 0, misses = 0;
    CHECK(m);
    hair_mesh_get_info(m, &in);
    printf("  mesh: rays, seed %llu\n", (unsigned long long)seed);
    for (i = 0; i < 240; i++) {
        float o[3], dir[3], s, out[3];
        double od[3], dd[3], ref;
        hair_result r;
        int hit;
        for (k = 0; k < 3; k++) {
            o[k] = test_rand_in(&seed, in.bounds_min[k] - 4, in.bounds_max[k] + 4);
            dir[k] = test_rand_in(&seed, -2, 2);
            od[k] = o[k];
            dd[k] = dir[k];
        }
        hit = test_mesh_ray(m, od, dd, &ref);
        r = hair_mesh_raycast(m, o, dir, &s, out);
        CHECK_MSG(r == (hit ? HAIR_OK : HAIR_E_NOT_FOUND), "ray %d: %s, brute force %s", i, hair_result_str(r), hit ? "hits" : "misses");
        if (!hit) {
            misses++;
            continue;
        }
        hits++;
        if (fabs(s - ref) > worst) worst = fabs(s - ref);
        CHECK_MSG(fabs(s - ref) <= 1e-5 * (1 + ref), "ray %d: s = %.7f, brute force %.7f", i, (double)s, ref);
        for (k = 0; k < 3; k++) CHECK_NEAR(out[k], o[k] + (double)s * dir[k], 1e-5);
    }
    printf("  mesh: %d rays hit within %.2g of brute force, %d miss as it does\n", hits, worst, misses);
    CHECK(hits >= 60 && misses >= 30);
    free(block);
}

const test_case mesh_tests[] = {
    {"mesh_obj_good", mesh_obj_good},
    {"mesh_obj_numbers", mesh_obj_numbers},
    {"mesh_obj_malformed", mesh_obj_malformed},
    {"mesh_obj_truncated_prefixes", mesh_obj_truncated_prefixes},
    {"mesh_set_and_validate", mesh_set_and_validate},
    {"mesh_load_transform", mesh_load_transform},
    {"mesh_shared_heads", mesh_shared_heads},
    {"mesh_default_head", mesh_default_head},
    {"mesh_closest_point_brute_force", mesh_closest_point_brute_force},
    {"mesh_raycast_brute_force", mesh_raycast_brute_force},
    {NULL, NULL},
};
