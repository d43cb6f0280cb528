/*
 * The geometry layer (docs/architecture.md): the head's triangle mesh
 * (mesh.c, obj.c, head.c) and its closest point transform (cpt.c, paper
 * §5.4). Nothing here knows a context: a CPT is attached to one by
 * hair_collision_set (strand.c). Never installed; names are hair__.
 */
#ifndef HAIR_GEOM_H
#define HAIR_GEOM_H

#include "base.h"

#define HAIR__MESH_MAGIC 0x4853454Du /* "MESH" */
#define HAIR__CPT_MAGIC 0x20545043u  /* "CPT " */

struct hair_mesh {
    uint32_t magic;
    uint32_t max_vertices, max_triangles;
    uint32_t vertex_count, triangle_count;
    uint32_t boundary_edges, nonmanifold_edges, inconsistent_edges;
    uint32_t welded_vertices, dropped_triangles;
    float bounds_min[3], bounds_max[3];
    float *positions;     /* 3 per vertex, cm */
    float *normals;       /* 3 per vertex: angle-weighted pseudonormal (unit) */
    uint32_t *indices;    /* 3 per triangle, counter-clockwise seen from outside */
    uint32_t *neighbors;  /* 3 per triangle: the triangle across edge (i, i+1);
                             HAIR__NONE on a boundary, a non-manifold or an
                             inconsistently oriented edge */
    uint32_t *vert_first; /* per vertex: first incident corner (3 t + i) */
    uint32_t *corner_next;/* per corner: next corner at the same vertex */
    uint32_t *weld_hash;  /* 2^k >= 2 max_vertices slots while welding */
    uint32_t weld_slots;
    uint8_t *vert_flags;  /* per vertex: HAIR__VERT_BOUNDARY */
    /* holes: boundary loops, each closed by a virtual planar cap for the
     * sign of the distance (cpt.c) */
    uint32_t *bnext;      /* per vertex: next vertex along its boundary loop */
    uint32_t *loop_of;    /* per vertex: its loop, HAIR__NONE if none or not closed */
    uint32_t loop_count, max_loops;
    uint32_t *loop_first, *loop_len;
    float *loop_center, *loop_normal; /* 3 each: centroid, unit outward normal of the cap */
    char message[HAIR__MESSAGE_BYTES];
};

#define HAIR__VERT_BOUNDARY 1u /* on an edge with no proper neighbour */

/* Applies the load transform to vertex_count positions already in
 * m->positions, validates, welds, drops or rejects degenerate triangles
 * and builds the adjacency (mesh.c). On failure the mesh is left empty. */
hair_result hair__mesh_finish(hair_mesh *m, const hair_mesh_load_desc *desc, const char *what);
/* Resolves desc (NULL = defaults) into *out. */
hair_result hair__mesh_load_desc(hair_mesh *m, const hair_mesh_load_desc *desc, hair_mesh_load_desc *out, const char *what);

/* The cross product of triangle t's edges (its normal, not unit); returns
 * its length, twice the triangle's area. */
float hair__mesh_tri_cross(const hair_mesh *m, uint32_t t, float n[3]);
/* Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision
 * Detection §5.1.5). Returns the squared distance; *feature receives 0 for
 * the face, 1 + i for edge (i, i+1), 4 + i for vertex i. */
float hair__closest_on_triangle(const float p[3], const float a[3], const float b[3], const float c[3], float out[3], int *feature);

struct hair_cpt {
    uint32_t magic;
    hair_cpt_desc desc; /* resolved (bounds set at build) */
    uint32_t n[3];
    size_t node_count;
    float origin[3], spacing[3], inv_spacing[3];
    float hi[3]; /* the last cell's far corner in grid units, n - 1 */
    float *nodes;   /* built: D, one per node; during the build 4 per node: d^2, closest point */
    uint32_t *tri;  /* per node, build scratch: closest triangle + flags */
    int32_t built;
    hair_cpt_stats stats;
    char message[HAIR__MESSAGE_BYTES];
};

/* A hair_cpt made by hair_cpt_init (built or not). */
static inline int hair__cpt_valid(const hair_cpt *c)
{
    return c && c->magic == HAIR__CPT_MAGIC;
}

/* The built-in head's implicit surface (head.c) at p: a signed distance
 * bound, negative inside, close to the distance near the surface. */
float hair__default_head_sdf(const float p[3]);

#endif /* HAIR_GEOM_H */
