/* Meshes and brute-force geometry shared by the mesh, CPT and
 * scalp-fitting tests (tests/geom.c). */
#ifndef HAIR_TEST_GEOM_H
#define HAIR_TEST_GEOM_H

#include "test.h"

/* Reads a whole file into a malloc'd buffer placed so that its last byte
 * is the last byte of the allocation (over-reads trip ASan); NULL if absent. */
char *test_read_file(const char *path, size_t *len, void **block);

/* A mesh on the heap (free with free(*block)). */
hair_mesh *test_mesh_new(uint32_t max_vertices, uint32_t max_triangles, void **block);

/* The built-in head, or NULL. */
hair_mesh *test_mesh_default_head(void **block);

/* A shared head from ../shared/data (a path below it), with the given unit
 * scale, orientation and translation; NULL when the data is absent. */
hair_mesh *test_mesh_shared(const char *rel, float scale, int32_t orientation, const float translate[3], void **block);

/* The Lee Perry-Smith scan in cm, y up, facing +z, its cranium centred near
 * the origin as libhair expects (see test_mesh.c for how it was placed). */
hair_mesh *test_mesh_lee_perry_smith(void **block);

/* The ICT-FaceKit head (open at the neck, mouth and eyes), in cm. */
hair_mesh *test_mesh_ict(void **block);

/* Exact signed distance to a mesh in double precision: brute force over
 * every triangle; the sign by the generalized winding number (> 1/2 inside). */
double test_mesh_distance(const hair_mesh *m, const double p[3]);
double test_mesh_winding(const hair_mesh *m, const double p[3]);

/* Unsigned distance from p to the mesh, brute force over every triangle;
 * q (may be NULL) the closest point, *tri (may be NULL) its triangle. */
double test_mesh_closest(const hair_mesh *m, const double p[3], double q[3], uint32_t *tri);
/* Distance from p to triangle t; q (may be NULL) the closest point. */
double test_triangle_distance(const hair_mesh *m, uint32_t t, const double p[3], double q[3]);
/* The unit normal of triangle t (counter-clockwise corners). */
void test_triangle_normal(const hair_mesh *m, uint32_t t, double n[3]);
/* The first hit s > 0 of the ray o + s dir with any triangle (either
 * face): 1 and *s, or 0 when it misses. */
int test_mesh_ray(const hair_mesh *m, const double o[3], const double dir[3], double *s);

#endif
