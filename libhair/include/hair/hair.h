/*
 * libhair — multiresolution hair modeling (Kim & Neumann, SIGGRAPH 2002).
 *
 * The one public header: C99, the C standard library only.
 *
 * Contents (each section below opens with a banner "N. name"):
 *    1. core      versions, limits, result codes, the objects, the context
 *    2. abi       struct ids, sizes and field offsets, for binding generators
 *    3. trig      tabulated sin, cos, acos, atan2 and exp (paper §8)
 *    4. scalp     the scalp patch, fitting it to a head mesh, the density
 *                 map and partings in scalp space (§4.2, §4.3, §4.4)
 *    5. tree      clusters: generalized cylinders in a hair tree, their names
 *                 and colours (§3, §4.1, §4.4, appendix A)
 *    6. strands   root sampling (or a model's explicit roots), owners, the
 *                 update, the strand buffer (§4.3, §4.4, appendix B)
 *    7. edit      edits with bind/update, curl, temporary binding, copy/paste,
 *                 frizz and brush strokes (§5.1, §5.2, appendix C)
 *    8. undo      the undo journal
 *    9. select    picking and selection (§5.3)
 *   10. mesh      head meshes in caller memory (§5.4)
 *   11. cpt       the closest point transform and penetration avoidance (§5.4)
 *   12. render    level of detail, shading, shadows, visibility order, the
 *                 software preview (§6)
 *   13. example   the built-in styles: the paper's Table 1 load and figures
 *   14. io        model files, exports, imports
 *   15. fit       hair made elsewhere fitted into an editable hair tree (§8)
 *
 * Conventions:
 *  - libhair never allocates. Each object (context, mesh, closest point
 *    transform, shadow maps, raster) lives in a block of caller memory:
 *    its *_size() call says how many bytes a configuration needs, its
 *    *_init(configuration, mem, bytes, &out) carves the object from that
 *    block (any alignment). There is nothing to free.
 *  - Every fallible call returns hair_result: HAIR_OK (0) or a negative
 *    code; its comment lists the codes it returns and when. A failed call
 *    leaves everything as it was. Calls that change a context leave a
 *    message naming the field and value in it (hair_ctx_message); calls on
 *    a mesh, a transform, shadow maps or a raster leave theirs in that
 *    object; calls that only read a context (const) take a message buffer
 *    where they have more to say than the code.
 *  - "Busy": a call that changes the model returns HAIR_E_STATE while an
 *    update is open (hair_update_prepare .. hair_update_finish), an edit
 *    is open (hair_edit_begin .. hair_edit_end or hair_edit_cancel) or a
 *    brush stroke (hair_brush_begin .. hair_brush_end or _cancel) or a
 *    density stroke is (hair_density_stroke_begin .. _end or _cancel).
 *  - Clusters are 32-bit handles: slot index + generation. Handle id 0 is
 *    never valid; a stale handle is detected (HAIR_E_HANDLE), never
 *    followed.
 *  - Threads: no globals and no threads of its own, so two objects never
 *    share state. A call that takes an object const only reads it: any
 *    number of threads may make such calls on one object at once while no
 *    thread is in a call that takes it non-const, which needs the object
 *    to itself. The exceptions are hair_update_range, which several
 *    threads run at once on disjoint ranges of one context (strands), and
 *    hair_raster_draw_tiles, on disjoint tiles of one raster (render).
 *  - Determinism: the same calls with the same seed give bit-identical
 *    strand buffers on one build. The library is compiled with
 *    -ffp-contract=off so that FMA contraction cannot change the bits
 *    between compilers and targets.
 *  - Units: world space in centimetres, y up, head centred near the origin,
 *    facing +z. Scalp space (u, v) in [0,1]^2. Angles in radians.
 *  - Public structs hold fixed-width integers, floats and pointers only.
 *    Versioned structs start with uint32_t struct_size; initialise them with
 *    their *_init() function, which sets every default (the library reads
 *    min(struct_size, its own size) bytes and takes the rest as defaults).
 *
 * HAIR_ABI_VERSION history:
 *   1  the first release.
 *   2  The *_init calls take their configuration first, then the memory:
 *      hair_mesh_init(max_vertices, max_triangles, mem, bytes, out) and
 *      hair_raster_init(width, height, mem, bytes, out), as hair_ctx_init,
 *      hair_cpt_init and hair_shadow_init (they took mem, bytes first).
 *      hair_model_save and hair_export read a const context and take
 *      (message, message_cap) last: their message goes there, no longer
 *      into the context. Added hair_preview_desc (struct id 45),
 *      HAIR_PREVIEW_*, hair_preview_desc_init, hair_preview_scratch_size
 *      and hair_preview_render.
 *   3  hair_ctx_desc grows flags (HAIR_CTX_RUNTIME: an engine's context,
 *      without edit or brush bindings) and reserved, 40 bytes; added
 *      hair_ctx_desc_for_model. hair_cpt_query's gradient is the
 *      derivative of the trilinear D (it interpolated stored gradients).
 *      Shading takes up to HAIR_MAX_LIGHTS lights, each with its colour and
 *      its own transmittance: hair_shade_desc holds light_count and
 *      lights[] (hair_light, struct id 56) instead of light_dir and
 *      light_color, its fields in a new order, and hair_shade(ctx, d, rgb,
 *      rgb_floats) lost its transmittance argument; its specular term is
 *      now on the mirror cone (it peaked at the light's side). The shadow
 *      maps deposit opacity per centimetre of strand: hair_shadow_desc's
 *      vertex_opacity became opacity_per_cm, and hair_shadow_build takes
 *      the level of detail (lod) the maps are built at. hair_preview_desc
 *      gained light_color, fill_count and fill[] (hair_preview_light,
 *      struct id 57) after its last field. Added HAIR_RASTER_TILE,
 *      hair_raster_bins_size, hair_raster_bin_strands,
 *      hair_raster_draw_tiles and hair_preview_begin (the strands drawn
 *      tile by tile on several threads). Lines are drawn half-open with a
 *      box filter one pixel wide (pictures differ from ABI 2's).
 */
#ifndef HAIR_HAIR_H
#define HAIR_HAIR_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(HAIR_BUILD_SHARED)
#define HAIR_API __declspec(dllexport)
#elif defined(__GNUC__)
#define HAIR_API __attribute__((visibility("default")))
#else
#define HAIR_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ====================================================================== */
/* 1. core                                                                */
/* ====================================================================== */

/* Library version, and the ABI version of the structs and calls below.
 * hair_version() returns HAIR_VERSION of the library actually linked;
 * compare with the macro to detect a header/library mismatch. */
#define HAIR_VERSION_MAJOR 0
#define HAIR_VERSION_MINOR 1
#define HAIR_VERSION_PATCH 0
#define HAIR_VERSION ((HAIR_VERSION_MAJOR << 16) | (HAIR_VERSION_MINOR << 8) | HAIR_VERSION_PATCH)
#define HAIR_ABI_VERSION 3

/* Fixed sizes of the model (paper §4.1: N = 32 contour samples). */
#define HAIR_CONTOUR_SAMPLES 32
#define HAIR_MIN_CONTROL_POINTS 4
#define HAIR_MAX_CONTROL_POINTS 16
#define HAIR_MAX_SEGMENTS 256
#define HAIR_MAX_SCALP_GRID 32
#define HAIR_MAX_DEPTH 32
#define HAIR_MAX_CHILDREN 256

/* Result codes: 0 is success, errors are negative. */
#define HAIR_RESULTS(X)                                                        \
    X(HAIR_OK, 0, "ok")                                                        \
    X(HAIR_E_ARGUMENT, -1, "invalid argument")                                 \
    X(HAIR_E_CAPACITY, -2, "capacity exceeded")                                \
    X(HAIR_E_HANDLE, -3, "stale or invalid handle")                            \
    X(HAIR_E_STATE, -4, "call not allowed in the current state")               \
    X(HAIR_E_MEMORY, -5, "memory block too small")                             \
    X(HAIR_E_NOT_FOUND, -6, "not found")                                       \
    X(HAIR_E_FORMAT, -7, "malformed or unsupported data")

typedef int32_t hair_result;
#define HAIR__RESULT_ENUM(name, value, text) name = value,
enum { HAIR_RESULTS(HAIR__RESULT_ENUM) HAIR__RESULT_END };
#undef HAIR__RESULT_ENUM

/* A static string naming the code ("capacity exceeded"); never NULL. */
HAIR_API const char *hair_result_str(hair_result r);

/* HAIR_VERSION of the linked library. */
HAIR_API uint32_t hair_version(void);

/* HAIR_ABI_VERSION of the linked library. */
HAIR_API uint32_t hair_abi_version(void);

/* The objects, all opaque, each in caller memory (its section says more):
 * the model (core), a head mesh (mesh), a closest point transform of a mesh
 * (cpt), opacity shadow maps for one light and a picture (render). */
typedef struct hair_ctx hair_ctx;
typedef struct hair_mesh hair_mesh;
typedef struct hair_cpt hair_cpt;
typedef struct hair_shadow hair_shadow;
typedef struct hair_raster hair_raster;

/* Capacities of a context. Zero means the default given beside the field. */
typedef struct hair_ctx_desc {
    uint32_t struct_size;    /* set by hair_ctx_desc_init */
    uint32_t max_clusters;   /* GC nodes in the hair tree; default 4096, 1..65535 */
    uint32_t max_strands;    /* sampled strands; default 20000, 1..1<<22 */
    uint32_t max_segments;   /* segments per strand; default 64, 1..HAIR_MAX_SEGMENTS */
    uint32_t control_points; /* skeleton control points of every cluster; default 8, 4..16 */
    uint32_t undo_bytes;     /* undo journal; default 4 MiB, HAIR_UNDO_DISABLED
                                for none, else <= 1 GiB */
    uint64_t seed;           /* seed of the context's random generator; default 1 */
    uint32_t flags;          /* HAIR_CTX_*; default 0 */
    uint32_t reserved;       /* 0 */
} hair_ctx_desc;

#define HAIR_UNDO_DISABLED 0xFFFFFFFFu
/* hair_ctx_desc.flags: a context for an engine's runtime, which loads
 * models and regenerates their strands (also after hair_cluster_set_gc)
 * but never edits with bind/update: it holds no memory for an edit's
 * followers, for pasting or for a brush stroke's followers
 * (hair_edit_begin, hair_cluster_paste and hair_brush_begin fail with
 * HAIR_E_STATE, and so do the gallery's styles but the default).
 * hair_ctx_desc_for_model sizes such a context to a model file. */
#define HAIR_CTX_RUNTIME 1u

/* Zeroes *desc and sets desc->struct_size. */
HAIR_API void hair_ctx_desc_init(hair_ctx_desc *desc);

/* Bytes hair_ctx_init needs for this configuration, or 0 if the
 * configuration is invalid (NULL, a bad struct_size or a value out of range).
 * A library built with -DHAIR_DEBUG_GUARDS (a debugging layout; make test's
 * sanitizer build) asks for a little more: guard words between the pools
 * inside the block, which its tests check after every call. */
HAIR_API size_t hair_ctx_size(const hair_ctx_desc *desc);

/* NULL when desc is valid, else a static string naming the bad field and
 * its allowed range (there is no context yet to hold a message). */
HAIR_API const char *hair_ctx_desc_error(const hair_ctx_desc *desc);

/* Builds an empty model in mem (any alignment; bytes >= hair_ctx_size(desc)).
 * The default scalp is installed. mem must stay valid and untouched by the
 * caller until the context is no longer used; there is nothing to free.
 * Errors: HAIR_E_ARGUMENT (desc, mem or out NULL, or a bad desc:
 * hair_ctx_desc_error says why), HAIR_E_MEMORY (bytes < hair_ctx_size(desc)). */
HAIR_API hair_result hair_ctx_init(const hair_ctx_desc *desc, void *mem, size_t bytes, hair_ctx **out);

/* The resolved configuration (defaults filled in). */
HAIR_API void hair_ctx_get_desc(const hair_ctx *ctx, hair_ctx_desc *out);

/* The smallest context that loads the model file in buf (a .hairmodel,
 * see hair_model_load) and makes its strands, for an engine: the file's
 * control points, max_clusters, strands and segments exactly, no undo
 * journal, HAIR_CTX_RUNTIME, the file's seed. hair_ctx_size(out) is then
 * the bytes to give hair_ctx_init. The file is validated as
 * hair_model_probe does, its first fault in message (message_cap bytes,
 * may be NULL). Errors: HAIR_E_ARGUMENT (buf or out NULL), HAIR_E_FORMAT
 * (not a valid model file). */
HAIR_API hair_result hair_ctx_desc_for_model(const void *buf, size_t len, hair_ctx_desc *out, char *message, size_t message_cap);

/* The message of the last failed call that changed ctx ("" when none).
 * Valid until the next such call. */
HAIR_API const char *hair_ctx_message(const hair_ctx *ctx);

/* Removes every cluster (strands become bald), the density map, the
 * partings and the undo history; the scalp, strand settings and random
 * generator state are kept. */
HAIR_API void hair_model_clear(hair_ctx *ctx);

/* 64-bit FNV-1a hash of the model: scalp, hair tree (topology and every GC
 * parameter), strand settings, random state, density map and partings. Caches, strand buffers and
 * handle generations are not included. Equal models hash equal. */
HAIR_API uint64_t hair_model_hash(const hair_ctx *ctx);

typedef struct hair_model_stats {
    uint32_t struct_size;
    uint32_t clusters;       /* live clusters */
    uint32_t roots;          /* root clusters */
    uint32_t leaves;         /* leaf clusters */
    uint32_t max_depth;      /* deepest cluster; roots have depth 0 */
    uint32_t strands;        /* sampled strand roots */
    uint32_t owned_strands;  /* strands with an owner (output strands) */
    uint32_t segments;       /* segments per strand */
    uint32_t dirty_clusters; /* leaves whose strands the next update regenerates */
} hair_model_stats;

HAIR_API void hair_model_get_stats(const hair_ctx *ctx, hair_model_stats *out);

/* ====================================================================== */
/* 2. abi: struct layouts, for binding generators                         */
/* ====================================================================== */

/* One id per public struct, for hair_abi_struct_size and
 * hair_abi_struct_offset. Ids are permanent: a struct keeps its id for
 * ever, a new struct takes the next id after the highest (59 next), and an
 * id is never reused (21..31 and 37..39 are unused and stay so). */
#define HAIR_STRUCT_CTX_DESC 1         /* core */
#define HAIR_STRUCT_GC 2               /* tree */
#define HAIR_STRUCT_SCALP_CONTOUR 3    /* tree */
#define HAIR_STRUCT_ROOT_DESC 4        /* tree */
#define HAIR_STRUCT_SUBDIVIDE_DESC 5   /* tree */
#define HAIR_STRUCT_CLUSTER_INFO 6     /* tree */
#define HAIR_STRUCT_STRAND_DESC 7      /* strands */
#define HAIR_STRUCT_STRANDS_VIEW 8     /* strands */
#define HAIR_STRUCT_STRAND_INFO 9      /* strands */
#define HAIR_STRUCT_EXAMPLE_DESC 10    /* example */
#define HAIR_STRUCT_MODEL_STATS 11     /* core */
#define HAIR_STRUCT_EDIT_DESC 12       /* edit */
#define HAIR_STRUCT_EDIT_PARAMS 13     /* edit */
#define HAIR_STRUCT_CURL_DESC 14       /* edit */
#define HAIR_STRUCT_UNDO_STATE 15      /* undo */
#define HAIR_STRUCT_PICK 16            /* select */
#define HAIR_STRUCT_LOD 17             /* render */
#define HAIR_STRUCT_SHADE_DESC 18      /* render */
#define HAIR_STRUCT_SHADOW_DESC 19     /* render */
#define HAIR_STRUCT_CAMERA 20          /* render */
#define HAIR_STRUCT_MODEL_FILE_INFO 32 /* io */
#define HAIR_STRUCT_EXPORT_DESC 33     /* io */
#define HAIR_STRUCT_IMPORT_DESC 34     /* io */
#define HAIR_STRUCT_IMPORT_INFO 35     /* io */
#define HAIR_STRUCT_REF_STRANDS 36     /* io */
#define HAIR_STRUCT_MESH_LOAD_DESC 40  /* mesh */
#define HAIR_STRUCT_MESH_INFO 41       /* mesh */
#define HAIR_STRUCT_CPT_DESC 42        /* cpt */
#define HAIR_STRUCT_CPT_STATS 43       /* cpt */
#define HAIR_STRUCT_SCALP_FIT_DESC 44  /* scalp */
#define HAIR_STRUCT_PREVIEW_DESC 45    /* render */
#define HAIR_STRUCT_STRAND_ROOT 46     /* fit */
#define HAIR_STRUCT_FIT_DESC 47        /* fit */
#define HAIR_STRUCT_FIT_STRAND 48      /* fit */
#define HAIR_STRUCT_FIT_CLUSTER 49     /* fit */
#define HAIR_STRUCT_FIT_REPORT 50      /* fit */
#define HAIR_STRUCT_FRIZZ 51           /* edit */
#define HAIR_STRUCT_BRUSH_DESC 52      /* edit */
#define HAIR_STRUCT_BRUSH_SAMPLE 53    /* edit */
#define HAIR_STRUCT_BRUSH_STATE 54     /* edit */
#define HAIR_STRUCT_CONTOUR_EDIT 55    /* tree */
#define HAIR_STRUCT_LIGHT 56           /* render */
#define HAIR_STRUCT_PREVIEW_LIGHT 57   /* render */
#define HAIR_STRUCT_DENSITY_STROKE_DESC 58 /* scalp */

/* sizeof the struct of that id as the library was compiled; 0 for an
 * unknown id. */
HAIR_API uint32_t hair_abi_struct_size(int32_t struct_id);

/* Byte offset of a field of a public struct ("positions" of
 * HAIR_STRUCT_STRANDS_VIEW), or UINT32_MAX for an unknown struct or field.
 * Nested fields are named with a dot ("contour.radius"). */
HAIR_API uint32_t hair_abi_struct_offset(int32_t struct_id, const char *field);

/* ====================================================================== */
/* 3. trig: tabulated functions (paper §8), no libm                       */
/* ====================================================================== */

/* Maximum absolute error against double-precision libm, measured by
 * tests/test_trig.c: sin/cos for |x| <= 2^24 (where consecutive floats are
 * 1 radian apart; beyond it results stay in [-1,1] but lose accuracy), acos
 * over its whole domain [-1,1], atan2 over all finite inputs. Linear
 * interpolation in tables of 4096 (sin) and 1024 (atan) intervals. */
#define HAIR_TRIG_SINCOS_MAX_ERROR 5e-7f
#define HAIR_TRIG_ACOS_MAX_ERROR 5e-7f
#define HAIR_TRIG_ATAN2_MAX_ERROR 5e-7f

HAIR_API float hair_sinf(float x);
HAIR_API float hair_cosf(float x);
/* Both at once (one table lookup). */
HAIR_API void hair_sincosf(float x, float *s, float *c);
/* x is clamped to [-1,1]; result in [0, pi]. */
HAIR_API float hair_acosf(float x);
/* Result in [-pi, pi], as atan2. */
HAIR_API float hair_atan2f(float y, float x);

/* exp(-x) for x >= 0 (the shadow maps' transmittance), tabulated: 4096
 * intervals over [0, 32], 0 beyond; 1 for x <= 0. */
#define HAIR_TRIG_EXP_MAX_ERROR 1e-5f
HAIR_API float hair_expf_neg(float x);

/* ====================================================================== */
/* 4. scalp (paper §4.2): the patch, the density map, partings           */
/* ====================================================================== */

/* The scalp is a tensor-product uniform Catmull-Rom patch S(u,v) over a grid
 * of cols x rows control points (3..HAIR_MAX_SCALP_GRID each), stored row by
 * row: point (i, j) at points[3 * (j * cols + i)], u along i, v along j. The
 * patch interpolates the grid: S(i/(cols-1), j/(rows-1)) = point (i, j).
 * Beyond the border rows the spline continues quadratically (phantom points
 * 3P0 - 3P1 + P2), so a grid on a sphere stays on it to the edge.
 * The normal is normalize(dS/du x dS/dv): order the grid so it points out of
 * the head.
 *
 * Setting the scalp moves every sampled strand root (they stay at their
 * (u,v)) and regenerates every strand; cluster skeletons are not moved.
 * Errors: HAIR_E_ARGUMENT (ctx or points NULL, a size outside
 * 3..HAIR_MAX_SCALP_GRID, a coordinate not finite), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_scalp_set_grid(hair_ctx *ctx, uint32_t cols, uint32_t rows, const float *points);

/* The default scalp: 9 x 9 control points on a sphere of 9 cm radius centred
 * at the origin, covering the top and back of the head from the forehead
 * hairline to the nape (u from the left ear, -x, to the right ear, +x; v from
 * the front hairline over the crown to the nape). Errors: HAIR_E_ARGUMENT
 * (ctx NULL), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_scalp_set_default(hair_ctx *ctx);

/* Copies the grid into points (capacity in floats); *cols and *rows receive the
 * size. Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_CAPACITY (cap <
 * 3*cols*rows; the sizes are still set). */
HAIR_API hair_result hair_scalp_get_grid(const hair_ctx *ctx, uint32_t *cols, uint32_t *rows, float *points, uint32_t cap);

/* S(u,v) and the unit outward normal; u, v are clamped to [0,1]. Either
 * output may be NULL. Errors: HAIR_E_ARGUMENT (ctx NULL, u or v not finite). */
HAIR_API hair_result hair_scalp_eval(const hair_ctx *ctx, float u, float v, float pos[3], float normal[3]);

/* ---- fitting the scalp to a head mesh (section 10) ---------------------- */

/* Wraps the scalp patch over a head mesh: control point (i, j) is cast from
 * `center` along the direction of the default scalp's grid,
 * (sin a, cos a sin e, cos a cos e) with a from -side to +side across the
 * head (u, -x to +x) and e from front (above the horizontal, at the
 * forehead hairline) over the crown to pi + back (below the horizontal, at
 * the nape) (v), and placed at the ray's first hit on the mesh, lifted by
 * `offset` along the mesh normal. With `points`, cols x rows given points
 * (row by row) are projected to their closest points on the mesh instead.
 * A ray that misses (an open mesh) falls back to the closest point of the
 * mesh to center + 9 cm along it. Every control point stays editable with
 * hair_scalp_get_grid / hair_scalp_set_grid. */
typedef struct hair_scalp_fit_desc {
    uint32_t struct_size;
    uint32_t cols, rows;  /* default 9 x 9, 3..HAIR_MAX_SCALP_GRID */
    float center[3];      /* cm; default the origin */
    float front;          /* radians; default 30 degrees, [-pi/2, pi/2] */
    float back;           /* radians; default 35 degrees, [-pi/2, pi/2] */
    float side;           /* radians; default 80 degrees, (0, pi/2) */
    float offset;         /* cm; default 0, [0, 10] */
    const float *points;  /* optional picked points, 3 * cols * rows floats */
} hair_scalp_fit_desc;

HAIR_API void hair_scalp_fit_desc_init(hair_scalp_fit_desc *d);

/* The mesh is only read. Errors: HAIR_E_ARGUMENT (ctx NULL, mesh NULL or
 * not a mesh, desc NULL or not initialised, a field out of its range, a
 * picked point not finite), HAIR_E_STATE (busy, or the mesh is empty). */
HAIR_API hair_result hair_scalp_fit(hair_ctx *ctx, const hair_mesh *mesh, const hair_scalp_fit_desc *desc);

/* ---- the density map: how thick the hair grows where (§4.3) ------------- */

/* The model's density map: HAIR_DENSITY_MAP_SIZE x HAIR_DENSITY_MAP_SIZE
 * values in [0, 1] over scalp space, row by row: cell (i, j) at
 * values[j * HAIR_DENSITY_MAP_SIZE + i] holds the density at its centre
 * (u, v) = ((i + 0.5) / N, (j + 0.5) / N), bilinear in between (clamped at
 * the border). Every model has one; 1 everywhere (a new model's, and
 * hair_density_clear's) is "no map" and changes nothing, and only a map
 * with some value below 1 is saved with the model (docs/model-format.md).
 *
 * The map thins the sampled roots (§4.3): each root j of the low-discrepancy
 * sequence carries its own threshold w_j in [0, 1) from a third,
 * independent low-discrepancy coordinate, and grows a strand only where
 * w_j < density(u_j, v_j). So hair_strand_desc.count is the number of roots
 * at density 1, a region painted d keeps a fraction d of its roots, 0 makes
 * it bald, and every prefix of the root sequence is still evenly spread by
 * the painted density: the level of detail's first n samples
 * (hair_lod.max_strands) stay an even subset of the hair. A change of the
 * map changes only the roots under the cells it changed: the next update
 * finds the owners of those alone and regenerates only the leaves that
 * gained or lost strands (without a map the update does no more than
 * before). A model with explicit strand roots (hair_strands_set_roots, a
 * fitted model) does not use the map: every one of its roots grows its
 * strand; it keeps the map (saved, undone) for when it samples again.
 * Threads: as every call on a context (section "core"). */
#define HAIR_DENSITY_MAP_SIZE 128
#define HAIR_DENSITY_MAP_CELLS (HAIR_DENSITY_MAP_SIZE * HAIR_DENSITY_MAP_SIZE)

/* Sets the whole map from count = HAIR_DENSITY_MAP_CELLS values. One undo
 * step (none when nothing changes). Errors: HAIR_E_ARGUMENT (ctx or values
 * NULL, count not HAIR_DENSITY_MAP_CELLS, a value not finite or outside
 * [0, 1], naming its cell and value), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_density_set(hair_ctx *ctx, const float *values, uint32_t count);
/* Copies the map into values (cap floats, at least HAIR_DENSITY_MAP_CELLS).
 * Errors: HAIR_E_ARGUMENT (ctx or values NULL), HAIR_E_CAPACITY (cap too
 * small). */
HAIR_API hair_result hair_density_get(const hair_ctx *ctx, float *values, uint32_t cap);
/* Sets the map to 1 everywhere: no map. One undo step (none when it is
 * already). Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_density_clear(hair_ctx *ctx);
/* 1 when some value of the map is below 1 (the map thins the roots). */
HAIR_API int32_t hair_density_is_set(const hair_ctx *ctx);
/* The map's density at (u, v), bilinear between cell centres; (u, v) are
 * clamped to [0,1]^2. Errors: HAIR_E_ARGUMENT (ctx or out NULL, u or v not
 * finite). */
HAIR_API hair_result hair_density_eval(const hair_ctx *ctx, float u, float v, float *out);

/* A stroke that paints the density map: hair_density_stroke_begin, any
 * number of hair_density_stroke_step (one dab each, centred at a scalp
 * point), hair_density_stroke_end. Each dab gives every cell whose centre
 * lies within `radius` of its centre the weight strength x pressure x
 * falloff(distance / radius); a cell ends the stroke at
 * start + W (value - start), W the largest weight any dab of the stroke
 * gave it. So a stroke paints as an opacity-limited brush: going over a
 * place again within one stroke adds nothing, and the result does not
 * depend on how densely the stroke was sampled; strength 1 with the
 * constant falloff sets the cells to value. Distances are in (u, v): the
 * brush is a circle in scalp space, as drawn in the demo's scalp panel.
 * The whole stroke is one undo step; cancel puts the map back bit for bit.
 * The strands follow at every hair_update, during the stroke too. */
typedef struct hair_density_stroke_desc {
    uint32_t struct_size;
    float radius;    /* scalp (u, v) units; default 0.05, (0, 1] */
    float value;     /* the density painted; default 0 (bald), [0, 1] */
    float strength;  /* weight at the brush centre; default 1, [0, 1] */
    int32_t falloff; /* HAIR_FALLOFF_* (the brushes' curves, section "edit");
                        default HAIR_FALLOFF_SMOOTH */
} hair_density_stroke_desc;

HAIR_API void hair_density_stroke_desc_init(hair_density_stroke_desc *d);

/* Opens a stroke; nothing changes until a step. Errors: HAIR_E_ARGUMENT
 * (ctx NULL, desc NULL or not initialised, a field out of its range, naming
 * it and its value), HAIR_E_STATE (busy, or a stroke is already open). */
HAIR_API hair_result hair_density_stroke_begin(hair_ctx *ctx, const hair_density_stroke_desc *desc);
/* One dab at (u, v) (it may lie off [0,1]^2: cells within reach are
 * painted) with pressure in [0, 1] scaling the strength. Errors:
 * HAIR_E_ARGUMENT (ctx NULL, u, v or pressure not finite, |u|, |v| > 2,
 * pressure outside [0, 1]), HAIR_E_STATE (no stroke is open, or an update
 * is). */
HAIR_API hair_result hair_density_stroke_step(hair_ctx *ctx, float u, float v, float pressure);
/* Closes the stroke as one undo step (none when it changed nothing).
 * Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (no stroke is open, or
 * an update is). */
HAIR_API hair_result hair_density_stroke_end(hair_ctx *ctx);
/* Puts the map back as it was at hair_density_stroke_begin, bit for bit,
 * with or without an undo journal. Errors: HAIR_E_ARGUMENT (ctx NULL),
 * HAIR_E_STATE (no stroke is open, or an update is). */
HAIR_API hair_result hair_density_stroke_cancel(hair_ctx *ctx);
HAIR_API int32_t hair_density_stroke_is_open(const hair_ctx *ctx);

/* ---- partings: lines in scalp space that ownership never crosses -------- */

/* A parting is a polyline of 2..HAIR_MAX_PARTING_POINTS points (u, v) in
 * [0,1]^2. Hair ownership (§4.4, FINDOWNEROFHAIRSTRAND) never crosses one:
 * a strand is owned only by a leaf whose scalp contour centre lies on its
 * side, that is, the straight scalp-space segment from the strand's root to
 * that centre crosses no parting. At each depth of the owner search the
 * closest sibling containing the root whose centre is on its side is
 * chosen (a cluster across the parting only when no sibling on its side
 * contains the root and it has children, some of which may be on the
 * root's side); where no leaf on a root's side will do, the root stays bald.
 * Without partings the search is the paper's. Subdivision keeps the
 * children on their side: relaxation (Turk) never moves a child's centre
 * across a parting. A parting touching a root or a centre does not
 * separate it. Partings are part of the model (hashed, saved, one undo step
 * per change); they are numbered 0..count-1 in the order they were added,
 * and removing one renumbers those after it. */
#define HAIR_MAX_PARTINGS 16
#define HAIR_MAX_PARTING_POINTS 64

/* Adds a parting from `points` (u, v) pairs (2 * points floats); *index
 * (may be NULL) receives its number. One undo step. Errors:
 * HAIR_E_ARGUMENT (ctx or uv NULL, points outside
 * 2..HAIR_MAX_PARTING_POINTS, a coordinate not finite or outside [0, 1],
 * naming the point and its value), HAIR_E_CAPACITY (HAIR_MAX_PARTINGS
 * already), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_parting_add(hair_ctx *ctx, const float *uv, uint32_t points, uint32_t *index);
/* Replaces parting `index`'s points (an edit: moving its points). One undo
 * step (none when nothing changes). Errors: those of hair_parting_add but
 * HAIR_E_CAPACITY, and HAIR_E_ARGUMENT for an index >= hair_parting_count. */
HAIR_API hair_result hair_parting_set(hair_ctx *ctx, uint32_t index, const float *uv, uint32_t points);
/* Removes parting `index`; the later ones move down by one. One undo step.
 * Errors: HAIR_E_ARGUMENT (ctx NULL, index >= hair_parting_count),
 * HAIR_E_STATE (busy). */
HAIR_API hair_result hair_parting_remove(hair_ctx *ctx, uint32_t index);
/* The number of partings (0 for ctx NULL). */
HAIR_API uint32_t hair_parting_count(const hair_ctx *ctx);
/* Copies parting `index`'s points into uv (cap points, 2 floats each; uv
 * may be NULL to ask) and returns its number of points, or HAIR_E_ARGUMENT
 * (ctx NULL, index >= hair_parting_count) or HAIR_E_CAPACITY (cap too
 * small: nothing is copied). */
HAIR_API int32_t hair_parting_get(const hair_ctx *ctx, uint32_t index, float *uv, uint32_t cap);
/* The first parting (lowest number) the scalp segment from (u0, v0) to
 * (u1, v1) crosses, or HAIR_E_NOT_FOUND when it crosses none (the two
 * points are on one side of every parting), or HAIR_E_ARGUMENT (ctx NULL,
 * a coordinate not finite). */
HAIR_API int32_t hair_parting_between(const hair_ctx *ctx, float u0, float v0, float u1, float v1);

/* ====================================================================== */
/* 5. tree (paper §3, §4.1, §4.4, appendix A)                             */
/* ====================================================================== */

typedef struct hair_cluster {
    uint32_t id; /* 0 = none */
} hair_cluster;

/* A star-shaped contour (paper §4.1): R(theta) = radius + offset(theta), with
 * offsets[i] at theta_i = 2*pi*i/32, linear in between. In scalp space the
 * centre and radius are in (u,v) units; world contours are in cm. */
typedef struct hair_scalp_contour {
    uint32_t struct_size;
    float center[2]; /* (u_c, v_c) */
    float radius;    /* global radius s > 0 */
    float offsets[HAIR_CONTOUR_SAMPLES];
} hair_scalp_contour;

HAIR_API void hair_scalp_contour_init(hair_scalp_contour *c);

/* Every parameter of one generalized cylinder (paper eq. 4). Arrays are
 * indexed by control point k = 0..control_points-1; the parameter t of the
 * skeleton is k/(control_points-1) at control point k. Between control
 * points the skeleton is a uniform Catmull-Rom curve; contours, scale and
 * twist are linear in t. */
typedef struct hair_gc {
    uint32_t struct_size;
    uint32_t control_points;                 /* K of the context (read-only) */
    float points[HAIR_MAX_CONTROL_POINTS][3]; /* skeleton C(t_k), cm */
    float radius[HAIR_MAX_CONTROL_POINTS];    /* global contour radius s_k > 0, cm */
    float offsets[HAIR_MAX_CONTROL_POINTS][HAIR_CONTOUR_SAMPLES]; /* contour offsets, cm */
    float scale_n[HAIR_MAX_CONTROL_POINTS];   /* S_N(t_k) > 0 */
    float scale_b[HAIR_MAX_CONTROL_POINTS];   /* S_B(t_k) > 0 */
    float twist[HAIR_MAX_CONTROL_POINTS];     /* W(t_k), radians */
    float normal0[3]; /* reference normal at t = 0; the frame's N(0) is its
                         component perpendicular to the tangent */
} hair_gc;

HAIR_API void hair_gc_init(hair_gc *gc);

/* hair_root_desc.flags */
#define HAIR_ROOT_STRAIGHT 1u /* appendix A's straight skeleton along the scalp's normal */

/* A root cluster made from a scalp contour (appendix A). */
typedef struct hair_root_desc {
    uint32_t struct_size;
    hair_scalp_contour contour; /* centre and shape on the scalp */
    float length;               /* skeleton length L in cm; default 20 */
    uint32_t flags;             /* HAIR_ROOT_*; default 0: the skeleton falls along the head */
} hair_root_desc;

HAIR_API void hair_root_desc_init(hair_root_desc *d);

/* Creates a root cluster: world contour from the scalp contour projected on
 * the plane through P_0 = S(u_c,v_c) perpendicular to the scalp's normal
 * N_0, copied to every control point (appendix A). With HAIR_ROOT_STRAIGHT
 * the skeleton is appendix A's, P_k = P_0 + k L/(K-1) N_0; by default it
 * is laid from P_0 along the head and down under gravity instead, L long
 * (hair as it falls, not a stick standing off the head): combed back and
 * down along the head the scalp is wrapped over (the sphere fitted to the
 * scalp, or the head's closest point transform when one is attached by
 * hair_collision_set), kept off it by half the contour's radius; the
 * contour's theta = 0 stays along the scalp's u at the root. Roots are siblings,
 * appended after the existing ones. One undo step. Errors: HAIR_E_ARGUMENT
 * (ctx NULL, desc NULL or not initialised, non-finite values, radius <= 0,
 * R(theta) <= 0, centre outside [0,1]^2, length outside (0, 1e4]),
 * HAIR_E_CAPACITY (no free cluster), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_create_root(hair_ctx *ctx, const hair_root_desc *desc, hair_cluster *out);

typedef struct hair_subdivide_desc {
    uint32_t struct_size;
    uint32_t count;             /* N children, 1..HAIR_MAX_CHILDREN; default 4 */
    float rho_scalp;            /* overlap of scalp contours, rho/sqrt(N); default 1.4, (0,4] */
    float rho_world;            /* world contours; default 1.0, (0,4] */
    uint32_t relax_iterations;  /* Turk repulsion steps; default 40, 0..1000 */
} hair_subdivide_desc;

HAIR_API void hair_subdivide_desc_init(hair_subdivide_desc *d);

/* Subdivides a leaf cluster into N children (paper §4.4): centres sampled
 * inside the parent's scalp contour with the context's random generator and
 * relaxed by Turk's repulsion (kept inside the parent and on the scalp,
 * [0,1]^2), scalp contours the
 * parent's scaled by rho_scalp/sqrt(N), world contours scaled by
 * rho_world/sqrt(N), skeletons following the parent's GC from each child's
 * (r, theta) with the root on the scalp (eq. 5); scale and twist inherited.
 * The handles of the children are written to children (if not NULL) up to
 * cap. One undo step. Errors: HAIR_E_ARGUMENT (ctx NULL, desc NULL or not
 * initialised, a field out of its range), HAIR_E_HANDLE (c stale),
 * HAIR_E_STATE (busy, the cluster already has children or is at depth
 * HAIR_MAX_DEPTH-1), HAIR_E_CAPACITY (fewer than N free clusters). */
HAIR_API hair_result hair_cluster_subdivide(hair_ctx *ctx, hair_cluster c, const hair_subdivide_desc *desc, hair_cluster *children, uint32_t cap);

/* Deletes a cluster and its whole sub-tree. Their handles become stale.
 * One undo step. Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_HANDLE (c
 * stale), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_delete(hair_ctx *ctx, hair_cluster c);

/* Deletes the sub-tree below c (undoes a subdivision); c becomes a leaf.
 * HAIR_OK and nothing happens (no undo step) when c has no children.
 * Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_HANDLE (c stale), HAIR_E_STATE
 * (busy). */
HAIR_API hair_result hair_cluster_delete_children(hair_ctx *ctx, hair_cluster c);

/* 1 if c names a live cluster of ctx, else 0. */
HAIR_API int32_t hair_cluster_valid(const hair_ctx *ctx, hair_cluster c);

typedef struct hair_cluster_info {
    uint32_t struct_size;
    hair_cluster parent;       /* id 0 for a root */
    hair_cluster first_child;
    hair_cluster next_sibling; /* roots are siblings of each other */
    hair_cluster prev_sibling;
    uint32_t depth;            /* 0 for roots */
    uint32_t children;         /* number of children */
    uint32_t first_strand;     /* owned strands [first, first+count) of the */
    uint32_t strand_count;     /* strand buffer, as of the last update */
} hair_cluster_info;

/* Errors: HAIR_E_ARGUMENT (out NULL), HAIR_E_HANDLE (ctx NULL or c stale:
 * *out is zeroed). */
HAIR_API hair_result hair_cluster_get_info(const hair_ctx *ctx, hair_cluster c, hair_cluster_info *out);

/* Traversal; each returns id 0 when there is none or c is not valid. */
HAIR_API hair_cluster hair_cluster_first_root(const hair_ctx *ctx);
HAIR_API hair_cluster hair_cluster_parent(const hair_ctx *ctx, hair_cluster c);
HAIR_API hair_cluster hair_cluster_first_child(const hair_ctx *ctx, hair_cluster c);
HAIR_API hair_cluster hair_cluster_next_sibling(const hair_ctx *ctx, hair_cluster c);
HAIR_API hair_cluster hair_cluster_prev_sibling(const hair_ctx *ctx, hair_cluster c);

/* Reads every GC parameter (the skeleton before the curls that wind it,
 * hair_cluster_curl). Errors: HAIR_E_ARGUMENT (out NULL), HAIR_E_HANDLE
 * (ctx NULL or c stale). */
HAIR_API hair_result hair_cluster_get_gc(const hair_ctx *ctx, hair_cluster c, hair_gc *out);

/* Writes every GC parameter. Validates everything first (finite values,
 * radius > 0, R(theta) > 0 at every sample, scales > 0, |twist| <= 1e4, no
 * two consecutive control points equal, a normal0 not parallel to the
 * first tangent) and marks the strands of the leaves at or below c for
 * regeneration; descendants are not moved (editing with bind/update does
 * that). One undo step. Errors: HAIR_E_ARGUMENT (ctx NULL, gc NULL or its
 * struct_size not sizeof(hair_gc), a value the validation rejects),
 * HAIR_E_HANDLE (c stale), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_set_gc(hair_ctx *ctx, hair_cluster c, const hair_gc *gc);

/* Errors: HAIR_E_ARGUMENT (out NULL), HAIR_E_HANDLE (ctx NULL or c stale). */
HAIR_API hair_result hair_cluster_get_scalp_contour(const hair_ctx *ctx, hair_cluster c, hair_scalp_contour *out);

/* ---- placing and reshaping scalp contours (§4.2 Figure 5, §4.4 Figure 10b) */

/* A change of a cluster's scalp contour relative to where it is: moved by
 * translate in (u, v), then scaled by `scale` and turned by `rotate` about
 * its new centre. */
typedef struct hair_contour_edit {
    uint32_t struct_size;
    float translate[2]; /* (du, dv); |du|, |dv| <= 1 */
    float scale;        /* factor on the contour; default 1, (0, 100] */
    float rotate;       /* radians, from u toward v; |rotate| <= 1e3 */
} hair_contour_edit;

HAIR_API void hair_contour_edit_init(hair_contour_edit *e);

/* Places and reshapes c's scalp contour (the user-designed tiling of
 * Figure 10b, the basis of partings), by a change relative to where it is
 * (edit) or a whole new contour (set: a drawn outline; its centre and the
 * ratio of its radius to the old one move and scale the descendants). The
 * cluster's skeleton follows its root: C(0) = S(u_c, v_c), turned by the
 * change of the scalp's normal there; its world contours (eq. 4) scale
 * with the scalp contour and turn with it (set: take the new outline's
 * shape, as appendix A makes it, in proportion). Its descendants are moved
 * by the same map of scalp space (their contours' centres, sizes and
 * turns; their skeletons follow the cluster as in an edit, turned about its
 * axis by `rotate`, roots on the scalp at their new centres, eq. 5).
 * Clusters temporarily bound to c do not move. The strands' owners are
 * found again at the next update; only the leaves whose strands changed
 * are regenerated. The contour may not leave the scalp: its centre must
 * be in [0,1]^2 and no sample point c + R(theta_i)(cos, sin) may lie
 * further outside [0,1]^2, along u or v, than the same point of the
 * contour it replaces (a contour on the scalp stays on it; one reaching
 * past the border, as tilings that cover the edges do, may move along or
 * in); R(theta_i) must be in (0, 1] (so that it never crosses itself or
 * its centre: a star-shaped contour, §4.1); every descendant's centre must
 * stay in [0,1]^2. One undo step. Errors:
 * HAIR_E_ARGUMENT (ctx, e or contour NULL or not initialised, a value not
 * finite or out of its range, a contour point or a descendant's centre
 * leaving [0,1]^2, naming it), HAIR_E_HANDLE (c stale), HAIR_E_STATE
 * (busy). */
HAIR_API hair_result hair_cluster_edit_contour(hair_ctx *ctx, hair_cluster c, const hair_contour_edit *e);
HAIR_API hair_result hair_cluster_set_scalp_contour(hair_ctx *ctx, hair_cluster c, const hair_scalp_contour *contour);

/* Equation 4 exactly: V(r,theta,t) = C(t) + r R(theta,t) {cos(th) S_N(t) N(t)
 * + sin(th) S_B(t) B(t)}, th = theta + W(t), then turned by the curls of
 * c and its ancestors (hair_cluster_curl) at t. For t outside [0,1] the GC
 * goes on straight along its end tangent with the end's frame, contour,
 * scale and twist (so hair_cluster_bind is exact past the ends too).
 * Errors: HAIR_E_ARGUMENT (out NULL, r, theta or t not finite),
 * HAIR_E_HANDLE (ctx NULL or c stale). */
HAIR_API hair_result hair_cluster_eval(const hair_ctx *ctx, hair_cluster c, float r, float theta, float t, float out[3]);

/* The skeleton and its frame at t: frame[0..2] = C(t), [3..5] = T(t),
 * [6..8] = N(t), [9..11] = B(t) (orthonormal, B = T x N). The frame is
 * rotation-minimizing (double reflection, 4 steps per control interval),
 * stored at those steps and carried to t by one more reflection, then
 * turned by the curls of c's ancestors; C(t) moves by c's own helix too
 * (hair_cluster_curl).
 * Errors: HAIR_E_ARGUMENT (frame NULL, t not finite), HAIR_E_HANDLE (ctx
 * NULL or c stale). */
HAIR_API hair_result hair_cluster_eval_frame(const hair_ctx *ctx, hair_cluster c, float t, float frame[12]);

/* Closest point on the skeleton's spline through its control points to p
 * (as hair_cluster_get_gc holds it, before any curl): *t in [0,1] and the
 * distance in cm (a tabulated search refined by Newton steps; appendix C);
 * t and distance may be NULL. Errors: HAIR_E_ARGUMENT (p NULL or not finite),
 * HAIR_E_HANDLE (ctx NULL or c stale). */
HAIR_API hair_result hair_cluster_closest_point(const hair_ctx *ctx, hair_cluster c, const float p[3], float *t, float *distance);

/* ---- names and colours: an artist's labels, kept in model files --------- */

/* Names a cluster: up to HAIR_MAX_NAME bytes of UTF-8 without control
 * characters; NULL or "" removes it. One undo step. Errors:
 * HAIR_E_ARGUMENT (ctx NULL, a name too long or with a control character,
 * naming the byte), HAIR_E_HANDLE (c stale), HAIR_E_STATE (busy). */
#define HAIR_MAX_NAME 31
HAIR_API hair_result hair_cluster_set_name(hair_ctx *ctx, hair_cluster c, const char *name);
/* Copies the name into out (cap bytes, NUL-terminated, truncated to fit;
 * out may be NULL to ask the length) and returns its length, 0 for none,
 * or HAIR_E_HANDLE (ctx NULL or c stale). */
HAIR_API int32_t hair_cluster_get_name(const hair_ctx *ctx, hair_cluster c, char *out, uint32_t cap);

/* Sets the colour of a cluster (its descendants inherit it unless they
 * have their own); NULL rgb removes it. Used by hair_shade and the
 * exports. One undo step. Errors: HAIR_E_ARGUMENT (ctx NULL, a component
 * not finite or < 0), HAIR_E_HANDLE (c stale), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_set_color(hair_ctx *ctx, hair_cluster c, const float rgb[3]);
/* The colour c draws with: its own or the nearest ancestor's. Errors:
 * HAIR_E_ARGUMENT (rgb NULL), HAIR_E_HANDLE (ctx NULL or c stale),
 * HAIR_E_NOT_FOUND (none is set: the shading's base colour applies). */
HAIR_API hair_result hair_cluster_get_color(const hair_ctx *ctx, hair_cluster c, float rgb[3]);

/* ====================================================================== */
/* 6. strands (paper §4.3, §4.4, appendix B)                              */
/* ====================================================================== */

#define HAIR_SAMPLING_UV 0   /* uniform in (u,v), the paper's */
#define HAIR_SAMPLING_AREA 1 /* uniform per cm^2 of scalp surface */

typedef struct hair_strand_desc {
    uint32_t struct_size;
    uint32_t count;       /* sampled strand roots; default 10000, 0..max_strands */
    uint32_t segments;    /* segments per strand S; default 40, 1..max_segments */
    float tip_variation;  /* k: eta ~ U[1-k, 1]; default 0.2, [0,1] */
    int32_t sampling;     /* HAIR_SAMPLING_*; default HAIR_SAMPLING_UV */
} hair_strand_desc;

HAIR_API void hair_strand_desc_init(hair_strand_desc *d);

/* Sets the strand count and shape. Roots come from a low-discrepancy
 * sequence with a seed-dependent offset, so the first n strands of any
 * count are an even subset of the scalp, and raising the count keeps the
 * existing roots. One undo step (none when nothing changes): undo brings
 * the former settings back and the next update their strands, bit for bit.
 * Errors: HAIR_E_ARGUMENT (ctx NULL, desc NULL or not initialised,
 * segments, tip_variation or sampling out of range, or fewer segments than
 * the model's curls need, 4 a turn: hair_cluster_curl), HAIR_E_CAPACITY
 * (count > max_strands), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_strands_configure(hair_ctx *ctx, const hair_strand_desc *desc);
HAIR_API void hair_strands_get_desc(const hair_ctx *ctx, hair_strand_desc *out);

/* Marks every strand for regeneration. */
HAIR_API void hair_strands_invalidate(hair_ctx *ctx);

/* Update in three steps so an engine's job system can spread the work:
 *   hair_update_prepare   one thread: reassigns owners when the tree or the
 *                         strands changed (FINDOWNEROFHAIRSTRAND) and
 *                         re-sorts the strand buffer by owner;
 *                         *strand_count receives the number of output
 *                         strands. Cheap when nothing but GCs changed.
 *   hair_update_range     any threads, disjoint ranges of [0, strand_count):
 *                         for each dirty leaf with strands in the range,
 *                         tabulates its GC (on the calling thread's stack,
 *                         with the axes of the curls winding it and a
 *                         frizzed leaf's noise: under 26 KiB) and
 *                         regenerates its strands (curled, their frizz
 *                         added) in the range. It also remakes the reference frames of
 *                         the clusters an edit step moved (a leaf's in the
 *                         range holding its first strand, the others' spread
 *                         evenly over [0, strand_count)), which is most of
 *                         a drag step's work. It writes only that range of
 *                         the buffer, those frames, and never the context's
 *                         message.
 *   hair_update_finish    one thread: marks everything clean (and makes any
 *                         frames whose range was not run).
 * hair_update() does all three. Between prepare and finish only
 * hair_update_range may be called (and the calls that only read the
 * model: no strand of the buffer is stable there, though).
 * An open edit does not stop an update: drag steps and updates alternate.
 *
 * Errors: hair_update_prepare: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (an
 * update is already open). hair_update_range: HAIR_E_ARGUMENT (ctx NULL,
 * a range outside [0, strand_count)), HAIR_E_STATE (no update is open); no
 * message. hair_update_finish: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE
 * (no update is open). */
HAIR_API hair_result hair_update_prepare(hair_ctx *ctx, uint32_t *strand_count);
HAIR_API hair_result hair_update_range(hair_ctx *ctx, uint32_t first, uint32_t count);
HAIR_API hair_result hair_update_finish(hair_ctx *ctx);
/* Between hair_update_prepare and hair_update_finish: how much the ranges
 * have to do, as strands to regenerate plus clusters whose frames to
 * remake (0 when nothing changed). A job system can run a small update as
 * one range rather than wake every thread for it. 0 outside an update. */
HAIR_API uint32_t hair_update_pending(const hair_ctx *ctx);
/* The three steps on the calling thread. Errors: those of
 * hair_update_prepare, HAIR_E_ARGUMENT (ctx NULL) and HAIR_E_STATE (an
 * update is already open). */
HAIR_API hair_result hair_update(hair_ctx *ctx);

/* Counts the updates that changed the strand buffer, so caches (shadow
 * maps, GPU buffers, the preview's scratch) know when to rebuild. */
HAIR_API uint32_t hair_strands_serial(const hair_ctx *ctx);

/* The strand buffer: strand_count polylines of vertices_per_strand = S+1
 * vertices, xyz float triples, strand i at positions + 3*i*vertices_per_strand,
 * sorted by owner cluster. Vertex 0 is the root on the scalp. Valid until the
 * next update or configuration change. The spline control points come from
 * each leaf's GC tabulated at 8 samples per control interval (§8): within
 * 0.3 mm of eq. 4 on the built-in style (tests/test_strand.c measures it). */
typedef struct hair_strands_view {
    uint32_t struct_size;
    uint32_t strand_count;
    uint32_t vertices_per_strand;
    uint32_t reserved;
    const float *positions;
} hair_strands_view;

HAIR_API void hair_strands_get_view(const hair_ctx *ctx, hair_strands_view *out);

typedef struct hair_strand_info {
    uint32_t struct_size;
    uint32_t sample;     /* index in the sampled root sequence */
    hair_cluster owner;  /* owning leaf */
    float root_uv[2];    /* (u_h, v_h) */
    float r, theta;      /* (r_h, theta_h) in the owner's scalp contour */
    float eta;           /* tip length factor */
} hair_strand_info;

/* Information on output strand index (0..strand_count-1). Errors:
 * HAIR_E_ARGUMENT (ctx or out NULL, index >= strand_count). */
HAIR_API hair_result hair_strand_get_info(const hair_ctx *ctx, uint32_t index, hair_strand_info *out);

/* FINDOWNEROFHAIRSTRAND for a scalp point: the owning leaf and (r, theta)
 * relative to its scalp contour (each output may be NULL). Errors:
 * HAIR_E_ARGUMENT (ctx NULL, u or v not finite), HAIR_E_NOT_FOUND (the
 * point is bald). */
HAIR_API hair_result hair_strands_find_owner(const hair_ctx *ctx, float u, float v, hair_cluster *owner, float *r, float *theta);

/* ---- explicit strand roots (a fitted model's own, §8) ---------------- */

/* A model can carry its strands' roots instead of sampling them (§4.3):
 * strand i has root i. Ownership is FINDOWNEROFHAIRSTRAND as for sampled
 * roots (appendix B); while a strand's owner is the leaf named in its root,
 * it takes the root's (r, theta) in that leaf's GC instead of appendix B's
 * (r_h, theta_h), and always the root's eta. The roots are part of the model
 * (hashed, saved in model files) but not of the undo history, like the
 * strand settings. The density map does not thin explicit roots; partings
 * constrain their owners as any root's (section "scalp"). */
typedef struct hair_strand_root {
    float uv[2];        /* scalp (u, v) in [0,1]^2 */
    float eta;          /* tip length factor (§4.3), (0, 1] */
    float r;            /* (r, theta) in the GC of owner, eq. 4: r in [0, 1e6], */
    float theta;        /* theta any finite angle (kept reduced into [0, 2 pi)) */
    hair_cluster owner; /* the leaf (r, theta) belong to; id 0: appendix B's */
} hair_strand_root;

/* uv (0.5, 0.5), eta 1, r 0, theta 0, no owner. */
HAIR_API void hair_strand_root_init(hair_strand_root *root);

/* Replaces the sampled roots with count explicit ones and sets the strand
 * count to count (hair_strands_configure may lower it again: the first
 * count roots); count 0 returns to sampled roots at the current count.
 * Errors: HAIR_E_ARGUMENT naming the root and field, HAIR_E_CAPACITY
 * (count > max_strands), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_strands_set_roots(hair_ctx *ctx, const hair_strand_root *roots, uint32_t count);
/* The number of explicit roots, 0 for sampled ones. */
HAIR_API uint32_t hair_strands_root_count(const hair_ctx *ctx);
/* Copies roots first .. first+count-1 into out. Errors: HAIR_E_ARGUMENT. */
HAIR_API hair_result hair_strands_get_roots(const hair_ctx *ctx, uint32_t first, uint32_t count, hair_strand_root *out);

/* ====================================================================== */
/* 7. edit (paper §5.1, §5.2, appendix C)                                 */
/* ====================================================================== */

/* An edit of one cluster at any depth. hair_edit_begin binds every point
 * that must follow it (the control points of every cluster that follows it:
 * its descendants and the clusters temporarily bound to it, as the rule at
 * hair_cluster_bind_temporary says) to its GC: (r, theta, t) as appendix C. Each step (hair_edit_apply) sets the edited
 * GC relative to its state at begin, so a drag never accumulates error,
 * and moves every bound point to V'(r, theta, t) (update). Strands of the
 * leaves below are regenerated by the next hair_update. hair_edit_end
 * closes the undo record; hair_edit_cancel puts everything back.
 * Control point 0 of every cluster stays where it is on the scalp unless
 * move_root, which slides it over the scalp with its contour.
 * With symmetry the cluster's mirror (hair_cluster_mirror) takes the
 * mirrored edit in the same step: see "symmetry" below. */
typedef struct hair_edit_desc {
    uint32_t struct_size;
    uint32_t control_point; /* the picked control point k, 0..K-1 */
    float falloff;          /* control points each side of k that follow, the
                               weight falling smoothly to 0; default 2, 0..16 */
    int32_t whole;          /* 1: the whole skeleton follows with weight 1 */
    int32_t move_root;      /* 1: control point 0 of the edited cluster and of
                               its followers moves too, sliding over the
                               scalp: it lands on the scalp point nearest to
                               where the edit puts it, and the cluster's
                               scalp contour moves there (eq. 5) */
    int32_t symmetry;       /* 1: the mirror cluster takes the mirrored edit
                               too (one undo step for both); default 0 */
} hair_edit_desc;

HAIR_API void hair_edit_desc_init(hair_edit_desc *d);

typedef struct hair_edit_params {
    uint32_t struct_size;
    float translate[3];  /* cm; |x| <= 1e4 each */
    float scale_n;       /* factor on S_N; default 1, (0, 100] */
    float scale_b;       /* factor on S_B; default 1, (0, 100] */
    float radius_scale;  /* factor on the contour (radius and offsets); default 1, (0, 100] */
    float twist;         /* radians added to W; |twist| <= 1e3 */
} hair_edit_params;

HAIR_API void hair_edit_params_init(hair_edit_params *p);

/* Errors: HAIR_E_ARGUMENT (ctx NULL, desc NULL or not initialised,
 * control_point >= K, falloff outside [0, 16], symmetry not 0 or 1, or with
 * symmetry a mirror that follows c or that c follows: temporarily bound,
 * one would move the other twice), HAIR_E_HANDLE (c stale),
 * HAIR_E_NOT_FOUND (symmetry, and c has no mirror: nothing is guessed and
 * nothing opens; hair_cluster_mirror says so beforehand), HAIR_E_STATE
 * (busy: an edit or an update is already open). */
HAIR_API hair_result hair_edit_begin(hair_ctx *ctx, hair_cluster c, const hair_edit_desc *desc);
/* One step: the edited GC is its begin state with p applied around the
 * picked control point. Errors: HAIR_E_ARGUMENT (ctx NULL, p NULL or not
 * initialised, a value outside its range, or a GC that would not be valid,
 * as hair_cluster_set_gc checks: nothing moves), HAIR_E_STATE (no edit is
 * open). */
HAIR_API hair_result hair_edit_apply(hair_ctx *ctx, const hair_edit_params *p);
/* Shorthands for hair_edit_apply with one kind of change. Errors: those
 * of hair_edit_apply, HAIR_E_ARGUMENT and HAIR_E_STATE. */
HAIR_API hair_result hair_edit_move(hair_ctx *ctx, float dx, float dy, float dz);
HAIR_API hair_result hair_edit_scale(hair_ctx *ctx, float scale_n, float scale_b, float radius_scale);
HAIR_API hair_result hair_edit_twist(hair_ctx *ctx, float angle);
/* Closes the edit as one undo step (end) or puts the model back as it was
 * at begin (cancel). Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (no
 * edit is open). */
HAIR_API hair_result hair_edit_end(hair_ctx *ctx);
HAIR_API hair_result hair_edit_cancel(hair_ctx *ctx);
HAIR_API int32_t hair_edit_is_open(const hair_ctx *ctx);

/* (r, theta, t) of a world point relative to a cluster (appendix C):
 * hair_cluster_eval(bind(p)) returns p within 1e-4 cm for points in or near
 * the cluster, and past its ends (t < 0 or > 1 there); under curls, the
 * curled point's (found by undoing the curls at the t found until t
 * settles). theta is corrected
 * for S_N, S_B and W; r for the scales too, so the inverse is exact where
 * the paper's r (plain distance over R) is not. Outputs may be NULL.
 * Errors: HAIR_E_ARGUMENT (p NULL or not finite), HAIR_E_HANDLE (ctx NULL
 * or c stale). */
HAIR_API hair_result hair_cluster_bind(const hair_ctx *ctx, hair_cluster c, const float p[3], float *r, float *theta, float *t);

typedef struct hair_curl_desc {
    uint32_t struct_size;
    float turns;   /* turns of twist over the skeleton; default 2, |turns| <= 100 */
    float phase;   /* radians: the angle the helix starts at (radius > 0);
                      |phase| <= 1e3 */
    float ramp;    /* t where the curl starts, rising linearly to the tip; default 0, [0,1) */
    float radius;  /* cm: also wind the skeleton itself into a helix of this
                      radius around its former self; default 0, [0, 1e3] */
} hair_curl_desc;

HAIR_API void hair_curl_desc_init(hair_curl_desc *d);

/* Makes a cluster curly (eq. 4's twist, Figure 1 step 2): everything it
 * winds (its own strands, its descendants' skeletons and strands, and with
 * a radius its own axis, wound into a helix) turns about its axis by
 * Omega(t) = 2 pi turns max(0, (t - ramp) / (1 - ramp)) at each point's
 * own t, as binding to it and updating (§5.1) would turn it, so that it
 * winds exactly `turns` turns however many are asked. The turn is kept
 * with the cluster, not sampled into its GC: hair_cluster_get_gc and the
 * descendants' GCs are unchanged (hair_cluster_eval, eval_frame, bind and
 * the selection see the curled shape), turns = radius = 0 removes it, and
 * the curls on one branch add up. Roots stay on the scalp (the turn and
 * the helix start at 0 there). A curl belongs to the sub-tree: clusters
 * temporarily bound to c follow its edits, not its curl, and c's
 * descendants bound to another binder are still wound by it (so binding
 * and releasing never change a shape). The strands must
 * sample every turn: the turns per unit of t of the curls along any branch
 * through c, sum of |turns| / (1 - ramp), may not exceed segments / 4. One
 * undo step (none when nothing changes). Errors: HAIR_E_ARGUMENT (ctx
 * NULL, desc NULL or not initialised, a field out of its range, or more
 * turns than the strands' segments hold, naming the segments needed),
 * HAIR_E_HANDLE (c stale), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_curl(hair_ctx *ctx, hair_cluster c, const hair_curl_desc *desc);
/* The curl of c (turns = radius = 0 for none) into *out. Errors:
 * HAIR_E_ARGUMENT (out NULL), HAIR_E_HANDLE (ctx NULL or c stale). */
HAIR_API hair_result hair_cluster_get_curl(const hair_ctx *ctx, hair_cluster c, hair_curl_desc *out);

/* Temporary binding (§5.1, Figure 12): "these selected clusters are
 * temporarily bound to the binder cluster instead of their parent
 * clusters until the user nullifies the setting."
 *
 * The rule: every cluster follows one leader, its binder while it is bound,
 * else its parent. An edit of V moves every cluster whose chain of leaders
 * reaches V, once: V's descendants but for the sub-trees of those bound to
 * another binder, and the clusters bound to V (or to any of those) with
 * their sub-trees likewise. So a bound cluster follows only its binder: an
 * edit of its parent or any ancestor leaves it where it is, and its own
 * descendants still follow it. Releasing moves nothing; the parent's next
 * edit moves it again. Overlapping bindings follow from the rule:
 *   - a cluster whose ancestor or descendant is bound (to this binder or
 *     another) may be bound too: each follows its own leader, so an edit
 *     of the clusters between no longer moves the lower one;
 *   - a cluster has at most one binder: binding one that is bound to
 *     another binder moves it to this one; binding it to the binder it has
 *     changes nothing;
 *   - the binder itself, and any cluster the binder follows (its ancestors,
 *     the binder it is bound to, theirs...), cannot be bound to it: that
 *     would make the binder follow itself.
 * One undo step for the whole list (none when nothing changes, as
 * releasing a binder nothing is bound to). Deleting a binder releases its
 * clusters (undo brings both back). Errors of both, with nothing bound or
 * released: HAIR_E_ARGUMENT (ctx NULL; bind: clusters NULL with count > 0,
 * count > max_clusters, a cluster that is the binder or that the binder
 * follows, naming both), HAIR_E_HANDLE (the binder or clusters[i] stale,
 * named), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_bind_temporary(hair_ctx *ctx, hair_cluster binder, const hair_cluster *clusters, uint32_t count);
HAIR_API hair_result hair_cluster_release_temporary(hair_ctx *ctx, hair_cluster binder);
/* The binder c is temporarily bound to (id 0 if none). */
HAIR_API hair_cluster hair_cluster_temporary_binder(const hair_ctx *ctx, hair_cluster c);

/* Copy/paste of a sub-tree style (§5.2): each target's descendants are
 * replaced by the source's, bound to the source and re-created under the
 * target; their contours (world and scalp) are scaled by the ratio of the
 * target's to the source's contour size; the source's scale, twist and
 * frizz are duplicated onto the target (and each copy gets the frizz of
 * the cluster it copies). A target may not be the source or below it.
 * One undo step for all targets. Errors: HAIR_E_ARGUMENT (ctx NULL, no
 * targets, a target the source, above or below it, or two targets on one
 * branch), HAIR_E_HANDLE (the source or a target stale), HAIR_E_CAPACITY
 * (the copies do not fit: checked before anything changes), HAIR_E_STATE
 * (busy). */
HAIR_API hair_result hair_cluster_paste(hair_ctx *ctx, hair_cluster source, const hair_cluster *targets, uint32_t count);

/* ---- frizz: noise on the strands, per cluster ---------------------------- */

/* Frizz (hair_cluster_set_frizz, the frizz brush): every strand below a
 * cluster is displaced, at strand generation, by smooth value noise across
 * it of `amplitude` cm times the ramp max(0, (t - ramp) / (1 - ramp)) along
 * it (0 at the root, which stays on the scalp), with `frequency` waves over
 * the strand; each strand's noise comes from the seed and its root sample
 * (hair_strand_info.sample), so it is the same on every update and every
 * machine and follows a strand through a reassignment. A cluster without a
 * frizz of its own inherits its nearest ancestor's: frizz on a root cluster
 * frizzes all its strands, one on a leaf overrides it there. */
typedef struct hair_frizz {
    uint32_t struct_size;
    float amplitude; /* cm at the tip; [0, 100] */
    float frequency; /* waves over a strand; default 6, (0, 64] */
    float ramp;      /* t where the frizz begins, rising linearly to the tip;
                        default 0.2, [0, 1) */
    uint32_t seed;   /* default 1 */
} hair_frizz;

HAIR_API void hair_frizz_init(hair_frizz *f);

/* Gives c a frizz of its own (amplitude 0: no frizz below c, whatever its
 * ancestors have); NULL removes it, so that c inherits its ancestors'
 * again. Only the leaves at and below c are regenerated by the next
 * update. One undo step (none when nothing changes). Errors:
 * HAIR_E_ARGUMENT (ctx NULL, f not initialised, a field out of its range),
 * HAIR_E_HANDLE (c stale), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_cluster_set_frizz(hair_ctx *ctx, hair_cluster c, const hair_frizz *f);
/* c's own frizz (inherited = 0) or the one its strands get (inherited = 1:
 * its own, else its nearest ancestor's). Errors: HAIR_E_ARGUMENT (out
 * NULL), HAIR_E_HANDLE (ctx NULL or c stale), HAIR_E_NOT_FOUND (none: out
 * holds hair_frizz_init's values with amplitude 0). */
HAIR_API hair_result hair_cluster_get_frizz(const hair_ctx *ctx, hair_cluster c, int32_t inherited, hair_frizz *out);

/* ---- brushes: strokes over the hair tree at any depth -------------------- */

/* A brush stroke (hair_brush_begin, any number of hair_brush_step, then
 * hair_brush_end) changes the clusters of one depth of the hair tree whose
 * skeletons pass under the brush: at depth 0 whole root clusters, at the
 * leaves fine locks. Their descendants (and clusters temporarily bound to
 * them) follow by bind/update as in an edit (§5.1): bound to a brushed
 * cluster the first time the stroke touches it, placed again on it after
 * every step. The whole stroke is one undo step; hair_brush_cancel puts the
 * model back bit for bit. Every tool is driven by the brush's travel: a
 * sample that moves the brush by its own radius applies `strength` once
 * (comb moves the hair by the drag itself), so a stroke does the same at any
 * sampling rate; a sample that does not move does nothing. Tools:
 *   COMB    control points move along the drag, weighted by the falloff
 *           from the brush centre and, over the first root_stiffness of
 *           the skeleton, from the root (the root stays); then each
 *           skeleton's segment lengths are restored from the root out, so
 *           hair does not stretch (skeleton length kept within 1%). With
 *           move_root the root is not held: every control point takes the
 *           falloff's weight, and the root slides over the scalp to the
 *           scalp point nearest to where the drag takes it, the cluster's
 *           scalp contour with it (its shape kept); the clusters following
 *           it slide their roots and contours the same way, and the next
 *           update finds the strands' owners again (eq. 5: every strand
 *           still grows from the scalp)
 *   LENGTH  skeletons under the brush grow (strength > 0) or shrink,
 *           keeping their shape: 25% per radius travelled at strength 1
 *   CUT     every cluster whose skeleton enters the brush is trimmed where
 *           it enters, its control points fitted again on the shorter
 *           curve (least squares, root and new tip exact) so the shape is
 *           kept; the leaves below that still reach in are trimmed too.
 *           With cut_line, samples are rays from one eye and each sample
 *           cuts along the plane between its ray and the last one (a line
 *           drawn in the view): every cluster crossing it there is trimmed
 *           so that no strand reaches past it. Strength and pressure are
 *           not used
 *   PUFF    control points near the root rise along the scalp's normal,
 *           half the radius per radius travelled at the root and falling as
 *           (1 - t)^2 (flatten toward it with strength < 0), then lengths
 *           restored
 *   SMOOTH  Laplacian smoothing of control points along each skeleton
 *           (each toward the mean of its neighbours, all the way over one
 *           radius travelled at strength 1), then lengths restored
 *   CLUMP   S_N and S_B scaled down toward the tip, halved at the tip per
 *           radius travelled at strength 1, so the children and strands of
 *           the clusters gather (spread with strength < 0)
 *   FRIZZ   the clusters' own frizz moves toward desc.frizz (amplitude
 *           toward 0 with strength < 0); followers are not moved
 * Control point 0 of every cluster stays where it is on the scalp, but
 * for the comb with move_root, which slides it over the scalp. */
#define HAIR_BRUSH_COMB 1
#define HAIR_BRUSH_LENGTH 2
#define HAIR_BRUSH_CUT 3
#define HAIR_BRUSH_PUFF 4
#define HAIR_BRUSH_SMOOTH 5
#define HAIR_BRUSH_CLUMP 6
#define HAIR_BRUSH_FRIZZ 7
#define HAIR_BRUSH_TOOL_COUNT 8 /* tools are 1 .. HAIR_BRUSH_TOOL_COUNT - 1 */

/* hair_brush_desc.depth: the leaves, at whatever depth each is. */
#define HAIR_BRUSH_LEAVES 0xFFFFFFFFu

/* Falloff curves (hair_brush_desc.falloff, hair_density_stroke_desc.falloff)
 * of x = distance / radius: weight 1 at the centre, 0 at the rim and
 * outside. */
#define HAIR_FALLOFF_SMOOTH 0   /* 1 - 3x^2 + 2x^3 */
#define HAIR_FALLOFF_LINEAR 1   /* 1 - x */
#define HAIR_FALLOFF_SPHERE 2   /* sqrt(1 - x^2) */
#define HAIR_FALLOFF_SHARP 3    /* (1 - x)^2 */
#define HAIR_FALLOFF_CONSTANT 4 /* 1 inside */
#define HAIR_FALLOFF_COUNT 5

/* What a stroke does. Fields appended later (symmetry) keep a desc made by
 * hair_brush_desc_init meaning what it did. */
typedef struct hair_brush_desc {
    uint32_t struct_size;
    int32_t tool;         /* HAIR_BRUSH_*; default HAIR_BRUSH_COMB */
    uint32_t depth;       /* the clusters of this depth, and the leaves
                             shallower than it (the tree cut at that depth);
                             HAIR_BRUSH_LEAVES every leaf; default 0 */
    float strength;       /* [-1, 1]; default 0.5; < 0 inverts the tool
                             (comb, cut: not allowed) */
    int32_t falloff;      /* HAIR_FALLOFF_*; default HAIR_FALLOFF_SMOOTH */
    int32_t move_root;    /* 1 (comb): control point 0 moves too, sliding over
                             the scalp with the cluster's scalp contour (and
                             its followers'); other tools keep roots where
                             they are; default 0 (roots stay) */
    float root_stiffness; /* comb: the weight rises from 0 at the root to 1
                             at this t; default 0.25, [0, 1] */
    int32_t cut_line;     /* cut: 1 cuts along the line the samples draw in
                             the view; default 0 (the brush's sphere) */
    hair_frizz frizz;     /* frizz: what the brush paints toward (its
                             amplitude, frequency, ramp and seed) */
    int32_t symmetry;     /* 1: every sample is mirrored onto the mirror
                             clusters too (see "symmetry" below); default 0 */
} hair_brush_desc;

HAIR_API void hair_brush_desc_init(hair_brush_desc *d);

/* hair_brush_sample.flags */
#define HAIR_BRUSH_RAY 1u /* point and dir are a ray from the eye: the brush
                             sits where it first meets a brushed skeleton */

/* One sample of a stroke: where the brush is, how big, how hard, how far it
 * moved. */
typedef struct hair_brush_sample {
    uint32_t struct_size;
    uint32_t flags;             /* HAIR_BRUSH_RAY */
    float point[3];             /* the brush centre (cm), or the ray's origin */
    float dir[3];               /* the ray's direction (HAIR_BRUSH_RAY; not zero) */
    float radius;               /* cm; pixels when camera is set; default 2, (0, 1e4] */
    float pressure;             /* scales strength; default 1, [0, 1] */
    float drag[3];              /* cm the brush moved since the last sample (world);
                                   |x| <= 1e4 */
    uint32_t viewport_height;   /* pixels, with camera */
    const struct hair_camera *camera; /* with viewport_height: radius in pixels, at the
                                   brush centre's depth in that view (NULL: cm) */
} hair_brush_sample;

HAIR_API void hair_brush_sample_init(hair_brush_sample *s);

/* Where the stroke stands. */
typedef struct hair_brush_state {
    uint32_t struct_size;
    int32_t open;              /* a stroke is open */
    int32_t tool;              /* its tool */
    int32_t hit;               /* the last sample found skeletons of the depth under
                                  it (for a ray: met one), or cut something */
    float center[3];           /* where the last sample put the brush, cm */
    float radius;              /* its radius there, cm */
    uint32_t samples;          /* samples of the stroke */
    uint32_t clusters;         /* clusters the last sample changed */
    uint32_t stroke_clusters;  /* clusters the stroke has brushed */
    uint32_t followers;        /* clusters following them */
    uint32_t unmirrored;       /* symmetry: clusters the stroke brushed that have
                                  no mirror (hair_brush_unmirrored lists them) */
} hair_brush_state;

/* Opens a stroke; nothing changes until a step. Errors: HAIR_E_ARGUMENT
 * (ctx NULL, desc NULL or not initialised, a field out of its range,
 * naming it), HAIR_E_STATE (busy: an edit, a stroke or an update open). */
HAIR_API hair_result hair_brush_begin(hair_ctx *ctx, const hair_brush_desc *desc);
/* One sample: the tool applied to the clusters under the brush, their
 * followers moved. A sample finding no skeleton of the depth under it (a
 * ray that misses one) changes nothing and succeeds (hair_brush_state.hit
 * = 0).
 * The strands of what changed are regenerated by the next hair_update.
 * Errors: HAIR_E_ARGUMENT (ctx NULL, s NULL or not initialised, a field out
 * of its range, a camera without viewport_height), HAIR_E_STATE (no stroke
 * is open, or an update is). */
HAIR_API hair_result hair_brush_step(hair_ctx *ctx, const hair_brush_sample *s);
/* Closes the stroke as one undo step (none when it changed nothing).
 * Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (no stroke is open). */
HAIR_API hair_result hair_brush_end(hair_ctx *ctx);
/* Puts the model back as it was at hair_brush_begin, bit for bit. That
 * needs the undo journal: a stroke that outgrew it (or a context with
 * HAIR_UNDO_DISABLED) stands, closed as hair_brush_end would with the
 * history cleared, and HAIR_E_CAPACITY says so. Errors: HAIR_E_ARGUMENT
 * (ctx NULL), HAIR_E_STATE (no stroke is open), HAIR_E_CAPACITY. */
HAIR_API hair_result hair_brush_cancel(hair_ctx *ctx);
HAIR_API int32_t hair_brush_is_open(const hair_ctx *ctx);
HAIR_API void hair_brush_get_state(const hair_ctx *ctx, hair_brush_state *out);
/* Where a sample would put the brush of a stroke desc describes, without a
 * stroke (to show it before one): its centre and radius in cm. Errors:
 * HAIR_E_ARGUMENT (a pointer NULL, desc or s not initialised or out of
 * range), HAIR_E_NOT_FOUND (a ray that meets no skeleton of desc's depth). */
HAIR_API hair_result hair_brush_locate(const hair_ctx *ctx, const hair_brush_desc *desc, const hair_brush_sample *s, float center[3], float *radius);
/* "comb", "length", "cut", "puff", "smooth", "clump", "frizz"; NULL for
 * another value. */
HAIR_API const char *hair_brush_tool_name(int32_t tool);
/* The tool of that name, or 0. */
HAIR_API int32_t hair_brush_tool_from_name(const char *name);

/* ---- symmetry: edits and strokes mirrored across the head ----------------- */

/* The sagittal plane comes from the scalp's own frame: u runs across the
 * head from one ear (-x) to the other (+x), v from the hairline to the
 * nape, so the mirror of the scalp point (u, v) is (1 - u, v); in the world
 * the plane is the one that takes the scalp grid's column i onto column
 * cols-1-i (its normal the sum of P(cols-1-i, j) - P(i, j), through the
 * mean of their midpoints): x = 0 on the default scalp. plane = (n, d), the
 * points p with dot(n, p) = d, n of unit length, pointing from the u = 0
 * side to the u = 1 side. Errors: HAIR_E_ARGUMENT (a pointer NULL). */
HAIR_API hair_result hair_scalp_mirror_plane(const hair_ctx *ctx, float plane[4]);

/* The mirror of c: found by mirrored scalp position at the same depth, the
 * cluster whose scalp contour's centre is nearest (1 - u_c, v_c), within a
 * tenth of the smaller contour radius, and each the other's nearest (mirrors
 * pair one to one). A cluster on the plane (its centre its own mirrored
 * position) is its own mirror. Errors: HAIR_E_ARGUMENT (mirror NULL),
 * HAIR_E_HANDLE (ctx NULL or c stale), HAIR_E_NOT_FOUND (no mirror; *mirror
 * is id 0).
 *
 * What symmetry does (hair_edit_desc.symmetry, hair_brush_desc.symmetry):
 *  - an edit of c also edits its mirror m from m's own begin state with the
 *    mirrored step: the translation reflected through the plane, the twist
 *    negated (a reflection turns the other way), scales and radius as
 *    given, the same control point and falloff; each one's followers
 *    follow it. A cluster that is its own mirror takes the half of the
 *    step and its mirror: the move along the plane only, no twist (the two
 *    turns cancel), scales as given. On a model symmetric about the plane
 *    the two sides stay mirror images;
 *  - a brush sample changes every cluster under it as without symmetry,
 *    and each one's mirror m takes the same tool with the same weights
 *    reflected: the drag reflected through the plane (so a comb pulls the
 *    other way across), the amount the brushed cluster had. A cluster under
 *    the brush with its mirror under it too gets both, the one from the
 *    side u < 1/2 first on both sides, so the two stay mirror images; one
 *    that is its own mirror takes the sample once with the drag's part
 *    along the plane. The cut mirrors its region instead: the sample's
 *    sphere or wedge cuts as without symmetry, and its reflection through
 *    the plane cuts the clusters that have a mirror;
 *  - clusters the stroke brushed that have no mirror (or whose mirror is
 *    not of the brushed depth, or follows a brushed cluster) are changed on
 *    their side alone and counted in hair_brush_state.unmirrored;
 *  - the whole stroke or edit, both sides, is one undo step, and cancel puts
 *    both back bit for bit. */
HAIR_API hair_result hair_cluster_mirror(const hair_ctx *ctx, hair_cluster c, hair_cluster *mirror);

/* The clusters the open stroke, or the last one, brushed that have no
 * mirror (hair_brush_state.unmirrored of them), each once, first found
 * first: up to cap of them written to out (NULL with cap 0 to count).
 * Returns how many there are; 0 without symmetry, before any stroke, and
 * after any change of the model since the stroke (their handles may be
 * stale). */
HAIR_API uint32_t hair_brush_unmirrored(const hair_ctx *ctx, hair_cluster *out, uint32_t cap);

/* ====================================================================== */
/* 8. undo                                                                */
/* ====================================================================== */

/* Every change of the model (creating, subdividing, deleting, setting a
 * GC, a name or a colour, an edit from begin to end, curl, paste,
 * temporary binding and release, hair_strands_configure, frizz, a brush
 * stroke from begin to end, setting or clearing the density map, a
 * density stroke from begin to end, adding, setting or removing a
 * parting) is one undo step, journaled in the context's memory
 * (desc.undo_bytes), the oldest step dropped when full. Undo restores the model byte for byte, handles and
 * strand settings included; redo re-applies. A new change after undoing
 * drops what could have been redone; a call that changes nothing (a
 * cancelled edit or stroke, an edit that ends where it began, a stroke
 * that found nothing, releasing with nothing bound, setting a value to
 * what it is) is no step and keeps the redo
 * steps. Loading a model, building an example and hair_model_clear start a
 * new history; the scalp (hair_scalp_set_grid, hair_scalp_fit) is not part
 * of it. Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_STATE (busy, or nothing
 * to undo / redo: no step journaled, or the journal disabled with
 * HAIR_UNDO_DISABLED). */
HAIR_API hair_result hair_undo(hair_ctx *ctx);
HAIR_API hair_result hair_redo(hair_ctx *ctx);

typedef struct hair_undo_state {
    uint32_t struct_size;
    uint32_t undo_steps;
    uint32_t redo_steps;
    uint32_t bytes_used;
    uint32_t bytes_capacity;
    int32_t history_lost; /* 1 if a change too large for the journal cleared it */
} hair_undo_state;

HAIR_API void hair_undo_get_state(const hair_ctx *ctx, hair_undo_state *out);
HAIR_API void hair_undo_clear(hair_ctx *ctx);

/* ====================================================================== */
/* 9. select (paper §5.3)                                                 */
/* ====================================================================== */

/* Every query takes a depth filter: only clusters of depth < depth_limit
 * are considered (0 = every depth), as "display only the clusters of
 * depth < 2". Lists write up to cap handles and set *count to the number
 * found (which may be larger than cap: HAIR_OK all the same). Traversal:
 * hair_cluster_parent, first_child, next_sibling, prev_sibling. */
typedef struct hair_pick {
    uint32_t struct_size;
    hair_cluster cluster;
    uint32_t control_point;
    float distance; /* from the ray, cm */
    float ray_t;    /* along the ray, in units of |dir| */
} hair_pick;

/* The control point nearest to the ray origin + s dir (s >= 0) among those
 * within radius cm of it; ties go to the nearer along the ray. Errors:
 * HAIR_E_ARGUMENT (a pointer NULL, a value not finite, dir zero, radius <=
 * 0), HAIR_E_NOT_FOUND (none is within radius). */
HAIR_API hair_result hair_select_ray(const hair_ctx *ctx, const float origin[3], const float dir[3], float radius, uint32_t depth_limit, hair_pick *out);
/* Clusters with a control point inside the sphere. Errors: HAIR_E_ARGUMENT
 * (ctx, center or count NULL, a value not finite, radius < 0). */
HAIR_API hair_result hair_select_sphere(const hair_ctx *ctx, const float center[3], float radius, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count);
/* Clusters whose scalp contour centre lies in the (u,v) rectangle (corners
 * in any order). Errors: HAIR_E_ARGUMENT (ctx or count NULL, a corner not
 * finite). */
HAIR_API hair_result hair_select_rect(const hair_ctx *ctx, float u0, float v0, float u1, float v1, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count);
/* Clusters whose scalp contour centre lies inside the polygon of `points`
 * (u,v) pairs (even-odd rule). Errors: HAIR_E_ARGUMENT (ctx, uv or count
 * NULL, points outside 3..4096, a coordinate not finite). */
HAIR_API hair_result hair_select_lasso(const hair_ctx *ctx, const float *uv, uint32_t points, uint32_t depth_limit, hair_cluster *out, uint32_t cap, uint32_t *count);
/* 1 if c is live and passes the depth filter. */
HAIR_API int32_t hair_cluster_visible(const hair_ctx *ctx, hair_cluster c, uint32_t depth_limit);

/* ====================================================================== */
/* 10. mesh: head meshes in caller memory (paper §5.4)                    */
/* ====================================================================== */

/* A triangle mesh (hair_mesh) in caller memory: positions (cm, y up,
 * facing +z after the load transform), triangles counter-clockwise seen
 * from outside, and the adjacency the closest point transform needs.
 * Vertices with exactly equal positions are welded (UV seams of exported
 * meshes otherwise look like holes). A failed load leaves the mesh empty;
 * hair_mesh_message() names the line, field or triangle at fault.
 * Threads: the calls taking a const mesh read it, from any number of
 * threads at once; a load (set, parse, build) needs the mesh to itself. */

/* Hard limits: larger counts are rejected before any arithmetic can
 * overflow, so a hostile file cannot exhaust memory or wrap a count. */
#define HAIR_MESH_MAX_VERTICES (1u << 24)
#define HAIR_MESH_MAX_TRIANGLES (1u << 25)

/* Orientation of the source data (hair_mesh_load_desc.orientation); the
 * result is always y up, facing +z. */
#define HAIR_MESH_Y_UP 0        /* y up, facing +z: unchanged (default) */
#define HAIR_MESH_Y_UP_FACE_NEG_Z 1 /* y up, facing -z: turned 180 degrees about y */
#define HAIR_MESH_Z_UP 2        /* z up, facing -y (Blender): x stays, y <- z, z <- -y */
#define HAIR_MESH_MATRIX 3      /* p <- matrix p (row-major 3x3) */

/* hair_mesh_load_desc.flags */
#define HAIR_MESH_DROP_DEGENERATE 1u /* skip zero-area triangles instead of failing */
#define HAIR_MESH_NO_WELD 2u         /* keep vertices with equal positions apart */

typedef struct hair_mesh_load_desc {
    uint32_t struct_size;
    int32_t orientation; /* HAIR_MESH_*; default HAIR_MESH_Y_UP */
    float scale;         /* source units to cm, applied after the orientation;
                            default 1, (0, 1e6] */
    float translate[3];  /* cm, added last */
    float matrix[9];     /* HAIR_MESH_MATRIX only; a matrix with negative
                            determinant also flips the triangles' winding */
    uint32_t flags;      /* HAIR_MESH_DROP_DEGENERATE | HAIR_MESH_NO_WELD */
} hair_mesh_load_desc;

HAIR_API void hair_mesh_load_desc_init(hair_mesh_load_desc *d);

/* Bytes of a mesh for these capacities, or 0 when either is 0 or above its
 * HAIR_MESH_MAX_* limit. */
HAIR_API size_t hair_mesh_size(uint32_t max_vertices, uint32_t max_triangles);

/* An empty mesh in mem (any alignment; bytes >= hair_mesh_size()). Errors:
 * HAIR_E_ARGUMENT (bad capacities, mem or out NULL), HAIR_E_MEMORY (bytes
 * too few). */
HAIR_API hair_result hair_mesh_init(uint32_t max_vertices, uint32_t max_triangles, void *mem, size_t bytes, hair_mesh **out);

/* Copies vertex_count xyz positions and triangle_count index triples into
 * the mesh, applies desc (NULL = identity) and validates. Errors:
 * HAIR_E_ARGUMENT (not a mesh (then no message), a bad desc, positions or
 * indices NULL, an empty mesh, a non-finite coordinate, an index out of
 * range, a degenerate triangle unless HAIR_MESH_DROP_DEGENERATE),
 * HAIR_E_CAPACITY (more than the mesh holds). */
HAIR_API hair_result hair_mesh_set(hair_mesh *mesh, const float *positions, uint32_t vertex_count, const uint32_t *indices, uint32_t triangle_count, const hair_mesh_load_desc *desc);

/* Counts what a Wavefront OBJ buffer holds: vertices (v) and triangles
 * after fanning its polygons, to size a mesh. Does not validate. Errors:
 * HAIR_E_ARGUMENT (bytes NULL with len > 0). */
HAIR_API hair_result hair_mesh_obj_counts(const char *bytes, size_t len, uint32_t *vertices, uint32_t *triangles);

/* Parses a Wavefront OBJ from a byte buffer (no terminating zero needed):
 * v (x y z, further values ignored), vt and vn (checked, not kept), f with
 * v, v/t, v//n and v/t/n corners and negative (relative) indices, polygons
 * fanned into triangles; comments, g, o, s, usemtl, mtllib, l, p and
 * unknown statements ignored; lines end in LF or CRLF. Then as
 * hair_mesh_set. Errors name the line: HAIR_E_ARGUMENT (not a mesh, a bad
 * desc, malformed number, index out of range, fewer than 3 corners, no
 * faces ...), HAIR_E_CAPACITY (more vertices or triangles than the mesh
 * holds). */
HAIR_API hair_result hair_mesh_parse_obj(hair_mesh *mesh, const char *bytes, size_t len, const hair_mesh_load_desc *desc);

/* Capacities the built-in head needs. */
#define HAIR_DEFAULT_HEAD_MAX_VERTICES 20000
#define HAIR_DEFAULT_HEAD_MAX_TRIANGLES 40000

/* The built-in procedural head: a smooth union of ellipsoids (cranium,
 * face, jaw, nose, brows, ears, neck) polygonised by marching cubes, then
 * desc applied (NULL = as built). Watertight (every edge shared by exactly
 * two triangles), about 34k triangles, deterministic; y up, facing +z, in
 * cm, its cranium near the default scalp's 9 cm sphere at the origin, the
 * neck cut flat at y = -21 cm. Errors: HAIR_E_ARGUMENT (not a mesh, a bad
 * desc), HAIR_E_CAPACITY (the mesh is smaller than
 * HAIR_DEFAULT_HEAD_MAX_*). */
HAIR_API hair_result hair_mesh_build_default_head(hair_mesh *mesh, const hair_mesh_load_desc *desc);

typedef struct hair_mesh_info {
    uint32_t struct_size;
    uint32_t vertex_count;
    uint32_t triangle_count;
    uint32_t boundary_edges;     /* edges with one triangle: 0 for a closed mesh */
    uint32_t nonmanifold_edges;  /* edges with three or more triangles */
    uint32_t inconsistent_edges; /* edges whose two triangles disagree on orientation */
    uint32_t welded_vertices;    /* vertices merged into an equal earlier one */
    uint32_t dropped_triangles;  /* degenerate triangles skipped */
    float bounds_min[3];         /* cm */
    float bounds_max[3];
    const float *positions;      /* 3 per vertex */
    const float *normals;        /* 3 per vertex: angle-weighted, unit */
    const uint32_t *indices;     /* 3 per triangle */
} hair_mesh_info;

HAIR_API void hair_mesh_get_info(const hair_mesh *mesh, hair_mesh_info *out);

/* The message of the last failed call on the mesh ("" when none). */
HAIR_API const char *hair_mesh_message(const hair_mesh *mesh);

/* The point of the mesh closest to p (brute force over the triangles) and
 * the distance; out, normal and distance may be NULL; normal is the unit
 * normal of that triangle. Errors: HAIR_E_ARGUMENT (not a mesh, p NULL or
 * not finite), HAIR_E_STATE (empty mesh). No message (the mesh is read). */
HAIR_API hair_result hair_mesh_closest_point(const hair_mesh *mesh, const float p[3], float out[3], float normal[3], float *distance);

/* The first hit of the ray origin + s dir (s > 0) with the mesh, either
 * face: *s in units of |dir| and the point (both may be NULL). Errors:
 * HAIR_E_ARGUMENT (not a mesh, origin or dir NULL or not finite, dir zero),
 * HAIR_E_NOT_FOUND (the ray misses, or the mesh is empty). */
HAIR_API hair_result hair_mesh_raycast(const hair_mesh *mesh, const float origin[3], const float dir[3], float *s, float out[3]);

/* ====================================================================== */
/* 11. cpt: closest point transform and penetration avoidance (§5.4)      */
/* ====================================================================== */

/* A grid of signed distances D (negative inside the head) and their
 * gradients to the closest points of a mesh (Mauch's CPT): exact within a
 * band of `band` voxels around the surface (every triangle scans the nodes
 * of its box), the closest points then carried to the rest of the grid by
 * two raster sweeps (vector distance propagation). The sign comes from the
 * angle-weighted pseudonormal of the closest feature (Baerentzen & Aanaes);
 * where the closest triangle touches a hole's rim (a mesh open at the neck,
 * mouth or eyes), from the hole's virtual planar cap: inside when the point
 * projects into the hole and lies on the cap's inner side, which agrees with
 * the generalized winding number's 1/2 level away from the cap itself, at
 * O(rim length) per node instead of O(triangles). Memory from the caller
 * (hair_cpt_size): 20 bytes per node (hair_cpt).
 * Threads: queries are read-only: any number of threads may query one
 * transform at once; a build needs it to itself and only reads the mesh. */

/* D of points outside the grid: far from the head. */
#define HAIR_CPT_FAR 1e30f
#define HAIR_CPT_MAX_NODES (1u << 28)

typedef struct hair_cpt_desc {
    uint32_t struct_size;
    uint32_t nx, ny, nz;   /* grid nodes per axis; default 64, 2..2048, at most
                              HAIR_CPT_MAX_NODES in all */
    float bounds_min[3];   /* cm; when bounds_max <= bounds_min on any axis the */
    float bounds_max[3];   /* mesh's box grown by `padding` is used */
    float padding;         /* cm; default 2, [0, 1e4] */
    float band;            /* exact band, voxels; default 2, [1, 16] */
} hair_cpt_desc;

HAIR_API void hair_cpt_desc_init(hair_cpt_desc *d);

/* NULL when desc is valid, else a static string naming the bad field. */
HAIR_API const char *hair_cpt_desc_error(const hair_cpt_desc *desc);

/* Bytes hair_cpt_init needs, or 0 for an invalid desc. */
HAIR_API size_t hair_cpt_size(const hair_cpt_desc *desc);

/* An empty transform (every point far) in mem (any alignment). Errors:
 * HAIR_E_ARGUMENT (mem or out NULL, a bad desc: hair_cpt_desc_error says
 * why), HAIR_E_MEMORY (bytes < hair_cpt_size: the grid is too large for the
 * memory given). */
HAIR_API hair_result hair_cpt_init(const hair_cpt_desc *desc, void *mem, size_t bytes, hair_cpt **out);

/* Called during a build with the fraction done in [0, 1]; a nonzero return
 * cancels the build (HAIR_E_STATE, the transform left empty). */
typedef int32_t (*hair_progress_fn)(void *user, float fraction);

/* Builds the transform of mesh (progress may be NULL). Deterministic.
 * Errors: HAIR_E_ARGUMENT (not a transform (then no message), mesh NULL or
 * empty, a grid box of zero size), HAIR_E_STATE (cancelled). The message
 * is in hair_cpt_message(). */
HAIR_API hair_result hair_cpt_build(hair_cpt *cpt, const hair_mesh *mesh, hair_progress_fn progress, void *user);

/* D(p) by trilinear interpolation of the 8 nodes around p, in O(1); grad
 * (may be NULL) is the gradient of that interpolant (its derivative in the
 * cell: about unit length where D is smooth, shorter across a kink of D,
 * where closest points jump, and discontinuous at cell faces). Points outside the grid, or
 * any point before a build, get D = HAIR_CPT_FAR and a zero gradient.
 * Returns 1 when p is inside the grid, else 0. */
HAIR_API int32_t hair_cpt_query(const hair_cpt *cpt, const float p[3], float *d, float grad[3]);

/* hair_cpt_query for many points at once, the same values bit for bit,
 * in one call (for bindings and job systems that hand over arrays).
 * points[i * stride_floats + 0..2] for i < count; d receives count floats
 * and grad 3 * count (either may be NULL); *inside (may be NULL) the
 * number of points inside the grid. Errors: HAIR_E_ARGUMENT (cpt NULL,
 * points NULL with count > 0, stride_floats < 3). */
HAIR_API hair_result hair_cpt_query_points(const hair_cpt *cpt, const float *points, uint32_t count, uint32_t stride_floats, float *d,
                                           float *grad, uint32_t *inside);

/* Penetration avoidance, eq. 6: each point with D(p) < 0 moves to
 * p - D(p) grad(p) (gradient normalised), repeated up to 8 times until D >= 0.
 * points[i * stride_floats + 0..2] for i < count (stride_floats >= 3).
 * Returns the number of points moved. Threads: the transform is read, the
 * points written: any threads on disjoint points. */
HAIR_API uint32_t hair_cpt_push_out(const hair_cpt *cpt, float *points, uint32_t count, uint32_t stride_floats);

typedef struct hair_cpt_stats {
    uint32_t struct_size;
    uint32_t nx, ny, nz;
    uint32_t band_nodes;    /* nodes with exact distances */
    uint32_t rim_nodes;     /* nodes whose sign came from a hole's cap */
    uint32_t inside_nodes;  /* nodes with D < 0 */
    float bounds_min[3];    /* the grid's box, cm */
    float bounds_max[3];
    float voxel[3];         /* spacing, cm */
} hair_cpt_stats;

/* Figures of the last build (zeros before one). */
HAIR_API void hair_cpt_get_stats(const hair_cpt *cpt, hair_cpt_stats *out);
HAIR_API const char *hair_cpt_message(const hair_cpt *cpt);

/* Attaches a head to the model (paper §5.4): with HAIR_COLLIDE_STRANDS,
 * hair_update_range applies eq. 6 to strand vertices 1..S (vertex 0 is the
 * root on the scalp); with HAIR_COLLIDE_SKELETONS, edits apply it to control
 * points k >= 1 of the edited cluster and its followers. cpt stays owned by
 * the caller, is only read (also by the update's threads) and must outlive
 * its use; NULL (or flags 0) detaches. The strands are regenerated by the
 * next update. After an update no strand vertex lies deeper than
 * HAIR_CPT_TOLERANCE voxels inside the head (as the trilinear D sees it: 0
 * when the pushes converge, as they do in tests). Errors: HAIR_E_ARGUMENT
 * (ctx NULL, flags with other bits, cpt not a transform), HAIR_E_STATE
 * (busy, or cpt not built). */
#define HAIR_COLLIDE_STRANDS 1u
#define HAIR_COLLIDE_SKELETONS 2u
#define HAIR_CPT_TOLERANCE 0.05f
HAIR_API hair_result hair_collision_set(hair_ctx *ctx, const hair_cpt *cpt, uint32_t flags);

/* ====================================================================== */
/* 12. render (paper §6): shading, shadows, visibility order, LOD, preview */
/* ====================================================================== */

/* The passes of a frame: opacity shadow maps give each strand vertex a
 * transmittance, shading colours the vertices, the visibility order sorts
 * the segments far to near, and a renderer draws them as blended lines (a
 * GPU, or hair_raster here). hair_preview_render runs all four in one call.
 * Threads: the passes only read the model; shadow maps are written by their
 * build and read by the rest, a raster is written by every draw (its tiles
 * by several threads at once: hair_raster_draw_tiles). */

/* Level of detail (§6): which strands, how many segments, how opaque. */
typedef struct hair_lod {
    uint32_t struct_size;
    uint32_t max_strands;  /* draw strands whose root sample index is below
                              this (an even, stable subset); 0 = all */
    uint32_t segment_step; /* draw every n-th vertex (fewer segments); default 1 */
    float alpha;           /* line opacity; default 0.5, [0,1] */
} hair_lod;

HAIR_API void hair_lod_init(hair_lod *l);

/* At most this many directional lights per shading call: a key light and
 * up to three fills (the preview's fill[]). */
#define HAIR_MAX_LIGHTS 4
#define HAIR_MAX_FILL_LIGHTS (HAIR_MAX_LIGHTS - 1)

/* Kajiya-Kay shading (Kajiya & Kay 1989, paper §6) per strand vertex p.
 * The vectors, all unit length:
 *   T  the strand's tangent at p (the polyline's central difference; its
 *      sign does not matter: every term below is even in T),
 *   L  from p toward a directional light (hair_light.dir),
 *   E  from p toward the eye (eye - p),
 *   sin(T,X) = sqrt(1 - (T.X)^2), the sine of the angle between T and X.
 * Per light, with s its transmittance at p (1 without shadow maps):
 *   diffuse  = Kd sin(T,L)
 *   specular = Ks max(0, sin(T,L) sin(T,E) - (T.L)(T.E))^p
 * The specular term is cos(theta_L + theta_E - pi), theta_X the angle from T
 * to X: 1 exactly when E lies on the mirror cone T.E = -T.L, the directions
 * a thin cylinder reflects the light into (the highlight of straight hair
 * is where the light would bounce off the strands to the eye). With the
 * light at the eye (E = L) it is max(0, -cos 2 theta_L): a glint only where
 * the strand is across the light, none at 45 degrees or along it.
 *   colour = base ambient + sum over lights of color s (base diffuse + specular)
 * base is the hair colour (the owner cluster's, else base_color, or the
 * colour map); the specular highlight takes the light's colour only. */
typedef struct hair_light {
    float dir[3];               /* toward the light (need not be unit, not zero) */
    float color[3];             /* RGB intensity, each finite and >= 0; default 1, 1, 1 */
    const float *transmittance; /* this light's shadow: one float per strand vertex
                                   (hair_shadow_transmittance of its own maps), or
                                   NULL: unshadowed */
} hair_light;

typedef struct hair_shade_desc {
    uint32_t struct_size;
    float eye[3];         /* camera position, cm; default (0, 0, 60) */
    float ambient;        /* default 0.15 */
    float diffuse;        /* Kd, default 0.75 */
    float specular;       /* Ks, default 0.35 */
    uint32_t shininess;   /* integer exponent p, default 40, <= 100000 */
    float base_color[3];  /* hair colour where no cluster has one; default brown */
    uint32_t light_count; /* lights used, 1..HAIR_MAX_LIGHTS; default 1 */
    hair_light lights[HAIR_MAX_LIGHTS]; /* default: lights[0] toward (0.3, 0.8, 0.52),
                                           white, unshadowed; the others white */
    const float *color_map;   /* optional RGB over scalp space, row 0 at v = 0: */
    uint32_t color_map_width; /* width x height x 3 floats, sampled at each */
    uint32_t color_map_height; /* strand's root (u, v) instead of cluster colours */
} hair_shade_desc;

HAIR_API void hair_shade_desc_init(hair_shade_desc *d);
/* rgb: 3 floats per vertex of the strand buffer; a light's transmittance,
 * when given, one float per vertex. Errors (no message: the model is only
 * read): HAIR_E_ARGUMENT (ctx, d or rgb NULL, d->struct_size not
 * sizeof(hair_shade_desc), a value not finite, light_count outside
 * 1..HAIR_MAX_LIGHTS, a light's dir zero or a colour below 0, shininess
 * > 100000), HAIR_E_CAPACITY (rgb_floats < 3 x strands x
 * vertices_per_strand). */
HAIR_API hair_result hair_shade(const hair_ctx *ctx, const hair_shade_desc *d, float *rgb, uint32_t rgb_floats);

/* Opacity shadow maps (Kim & Neumann 2001), or deep opacity maps (Yuksel &
 * Keyser 2008) with deep = 1, in caller memory (hair_shadow); one per
 * light.
 *
 * The opacity is a property of the hair, not of how finely it is drawn:
 * each drawn strand vertex deposits opacity_per_cm times the length of
 * strand it stands for (half the polyline from the drawn vertex before it
 * to the one after it, measured on the full strand), so the maps do not
 * change with the strands' segment count or the level of detail's
 * segment_step, and short strands deposit no more per centimetre than long
 * ones. With a level of detail that draws fewer strands (max_strands), the
 * drawn strands stand for the others: their deposit is scaled by strands /
 * drawn strands, so the hair is as dark with 1,000 strands drawn as with
 * all of them, only coarser. */
typedef struct hair_shadow_desc {
    uint32_t struct_size;
    uint32_t maps;          /* slices along the light; default 40, 1..1024 */
    uint32_t width, height; /* default 200 x 200, 2..8192 each */
    float kappa;            /* transmittance = exp(-kappa opacity); default 1, >= 0 */
    float opacity_per_cm;   /* opacity one cm of strand adds; default 0.04, >= 0 */
    int32_t deep;           /* 1: layers start at the first hair per pixel */
    float layer_spacing;    /* deep: cm between layers; default 1, > 0 */
} hair_shadow_desc;

HAIR_API void hair_shadow_desc_init(hair_shadow_desc *d);
/* NULL when desc is valid, else a static string naming the bad field. */
HAIR_API const char *hair_shadow_desc_error(const hair_shadow_desc *desc);
/* Bytes hair_shadow_init needs, or 0 for an invalid desc. */
HAIR_API size_t hair_shadow_size(const hair_shadow_desc *desc);
/* Empty maps in mem (any alignment). Errors: HAIR_E_ARGUMENT (mem or out
 * NULL, a bad desc: hair_shadow_desc_error says why), HAIR_E_MEMORY (bytes
 * < hair_shadow_size). */
HAIR_API hair_result hair_shadow_init(const hair_shadow_desc *desc, void *mem, size_t bytes, hair_shadow **out);
/* Builds the maps for the strands as they are, drawn at a level of detail
 * (lod NULL: every strand and vertex; its alpha plays no part), and a
 * directional light (toward the light); does nothing when the model, its
 * strands (their update serial), the level of detail and the light are
 * the ones of the last build. Errors: HAIR_E_ARGUMENT (s not shadow maps
 * (then no message), ctx or light_dir NULL, light_dir not finite or
 * zero). */
HAIR_API hair_result hair_shadow_build(hair_shadow *s, const hair_ctx *ctx, const float light_dir[3], const hair_lod *lod);
/* The opacity in front of a point (0 outside the maps or before a build). */
HAIR_API float hair_shadow_opacity(const hair_shadow *s, const float p[3]);
/* exp(-kappa opacity) for every strand vertex (cap floats), drawn or not.
 * Errors (no message): HAIR_E_ARGUMENT (s not shadow maps, ctx or out
 * NULL), HAIR_E_STATE (not built), HAIR_E_CAPACITY (cap < strands x
 * vertices_per_strand). */
HAIR_API hair_result hair_shadow_transmittance(const hair_shadow *s, const hair_ctx *ctx, float *out, uint32_t cap);
/* The message of the last failed build ("" when none). */
HAIR_API const char *hair_shadow_message(const hair_shadow *s);

/* Visibility ordering (§6): segment ids (strand x segments + first vertex)
 * far to near along view_dir from eye, by the bin of their farthest end
 * among `bins` slices (a counting sort). With out NULL only *count is set.
 * scratch: hair_order_scratch_size(bins) bytes. Errors (no message):
 * HAIR_E_ARGUMENT (ctx, eye, view_dir or count NULL, bins outside
 * 1..2^24, a value not finite, view_dir zero), HAIR_E_MEMORY (scratch NULL
 * or smaller than hair_order_scratch_size), HAIR_E_CAPACITY (cap < the
 * count: *count says how many). */
HAIR_API size_t hair_order_scratch_size(uint32_t bins);
HAIR_API hair_result hair_order_segments(const hair_ctx *ctx, const float eye[3], const float view_dir[3], uint32_t bins, const hair_lod *lod,
                                         uint32_t *out, uint32_t cap, uint32_t *count, void *scratch, size_t scratch_bytes);

/* The software preview renderer (hair_raster): triangles with a z-buffer,
 * then strands as antialiased alpha-blended lines in visibility order,
 * into float RGBA (row 0 at the top) in caller memory. Every draw checks
 * all its input before it draws anything; its errors leave the reason in
 * hair_raster_message (none when r is not a raster).
 *
 * A strand segment is a line one pixel wide: along its major axis (x, or y
 * when steeper than 45 degrees) it covers the pixel columns whose centres
 * lie in [start, end) (half-open, so a polyline's joints are covered once
 * and a polyline draws as its straight line would), each column the
 * length 1 / cos(slope) across, shared among the 2 or 3 pixels it overlaps
 * in proportion (a box filter); a pixel is blended over with alpha = the
 * level of detail's alpha times its coverage. Colours and depth are
 * interpolated along the segment. */
typedef struct hair_camera {
    uint32_t struct_size;
    float eye[3], target[3], up[3]; /* default eye (0,0,60), target 0, up +y */
    float fov_y;                    /* radians; default 0.6, (0.01, 3) */
    float znear;                    /* default 1 cm, > 0 */
} hair_camera;

HAIR_API void hair_camera_init(hair_camera *c);
/* Bytes of a raster of that size, or 0 outside 1..16384 x 1..16384. */
HAIR_API size_t hair_raster_size(uint32_t width, uint32_t height);
/* Errors: HAIR_E_ARGUMENT (a size outside 1..16384, mem or out NULL),
 * HAIR_E_MEMORY (bytes < hair_raster_size). */
HAIR_API hair_result hair_raster_init(uint32_t width, uint32_t height, void *mem, size_t bytes, hair_raster **out);
/* Fills the picture with rgba and empties the z-buffer. */
HAIR_API void hair_raster_clear(hair_raster *r, const float rgba[4]);
/* Triangles lit from light_dir (both sides), depth tested and written.
 * Errors: HAIR_E_ARGUMENT (r not a raster, a pointer NULL, a bad camera:
 * struct_size, eye, target, up, fov_y or znear; rgb or light_dir not
 * finite, an index not below vertex_count, a position not finite). */
HAIR_API hair_result hair_raster_triangles(hair_raster *r, const hair_camera *cam, const float *positions, uint32_t vertex_count,
                                           const uint32_t *indices, uint32_t triangle_count, const float rgb[3], const float light_dir[3]);
/* The strands as lines, depth tested against the triangles, not written,
 * on the calling thread. rgb: rgb_floats floats, 3 per strand vertex (as
 * hair_shade writes them); order: segment ids from hair_order_segments.
 * An id of a segment the level of detail does not draw (a strand it leaves
 * out, a vertex off its step: hair_order_segments never gives them) is
 * skipped. Errors: HAIR_E_ARGUMENT (r not a raster, ctx or rgb NULL, order
 * NULL with segment_count > 0, a bad camera, lod->alpha outside [0, 1], an
 * id not a segment of the strands), HAIR_E_CAPACITY (rgb_floats short of 3
 * per strand vertex). */
HAIR_API hair_result hair_raster_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                         const uint32_t *order, uint32_t segment_count, const hair_lod *lod);
/* width x height x 4 floats, row 0 at the top; NULL when r is not a raster. */
HAIR_API const float *hair_raster_pixels(const hair_raster *r);
/* The message of the last failed call on r ("" when none). */
HAIR_API const char *hair_raster_message(const hair_raster *r);

/* ---- the strands drawn by a job system: tiles ----------------------------
 *
 * The picture is cut into tiles of HAIR_RASTER_TILE x HAIR_RASTER_TILE
 * pixels (the last row and column of tiles may be smaller).
 *   hair_raster_bin_strands  one thread: projects the segments hair_raster_strands
 *                            would draw into `bins` (caller memory) and lists,
 *                            for each tile, those that touch it, in order
 *   hair_raster_draw_tiles   any threads, disjoint ranges of [0, tiles): draws
 *                            those tiles' segments
 * Every pixel blends the same segments in the same order with the same
 * arithmetic whatever the split, so the picture is bit for bit the one of
 * hair_raster_strands. Threads: hair_raster_draw_tiles is, with
 * hair_update_range, the exception to "non-const needs the object to
 * itself": several threads draw disjoint tiles of one raster at once
 * (nothing else may use the raster meanwhile). It reads rgb, and bins,
 * which must stay as they are until the tiles are drawn. */
#define HAIR_RASTER_TILE 64

/* Bytes of bins for any order of the model's strands as they are: 88 a
 * segment (strands x segments) and 64 more; 0 for a NULL ctx. */
HAIR_API size_t hair_raster_bins_size(const hair_ctx *ctx);
/* The arguments of hair_raster_strands, checked as it checks them, then
 * bins (any alignment, bins_bytes >= hair_raster_bins_size); *tiles
 * receives the number of tiles. Nothing is drawn. Errors, with the reason
 * in hair_raster_message(r): those of hair_raster_strands (HAIR_E_ARGUMENT,
 * HAIR_E_CAPACITY), HAIR_E_ARGUMENT (tiles NULL, a segment the order names
 * twice: hair_raster_strands would draw it twice, the tiles cannot),
 * HAIR_E_MEMORY (bins NULL or too small); then r holds no binned strands. */
HAIR_API hair_result hair_raster_bin_strands(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const float *rgb, uint32_t rgb_floats,
                                             const uint32_t *order, uint32_t segment_count, const hair_lod *lod, void *bins, size_t bins_bytes,
                                             uint32_t *tiles);
/* Draws tiles [first, first + count) of the last hair_raster_bin_strands on
 * r. Errors (no message: several threads may call it at once):
 * HAIR_E_ARGUMENT (r not a raster), HAIR_E_STATE (r has no binned strands),
 * HAIR_E_CAPACITY (the range goes past the last tile). */
HAIR_API hair_result hair_raster_draw_tiles(hair_raster *r, uint32_t first, uint32_t count);

/* ---- the preview in one call: shadow -> shade -> order -> draw ---------- */

/* Passes of hair_preview_render (hair_preview_desc.passes). */
#define HAIR_PREVIEW_SHADOWS 1u /* shadow maps for each light that has them (hair_shadow_build: kept while
                                   the strands, the level of detail and the light are unchanged),
                                   transmittance per vertex */
#define HAIR_PREVIEW_SHADE 2u   /* Kajiya-Kay colour per vertex (hair_shade), times the transmittance */
#define HAIR_PREVIEW_ORDER 4u   /* segments far to near from the camera (hair_order_segments) */
#define HAIR_PREVIEW_DRAW 8u    /* the raster cleared to background, the mesh, then the strands */
#define HAIR_PREVIEW_ALL 15u

/* A fill light of the preview: a light of the shading with shadow maps of
 * its own, which the preview builds. */
typedef struct hair_preview_light {
    float dir[3];        /* toward the light, not zero */
    float color[3];      /* RGB intensity, each >= 0 */
    hair_shadow *shadow; /* its shadow maps (built here), or NULL: unshadowed */
} hair_preview_light;

/* What to draw and how. The key light is light_dir, light_color and
 * shadow; fills follow at the end (a desc of an older, shorter struct_size
 * has none). */
typedef struct hair_preview_desc {
    uint32_t struct_size;
    uint32_t passes;              /* HAIR_PREVIEW_* bits; default (and 0) HAIR_PREVIEW_ALL */
    float light_dir[3];           /* toward the key light, for the shadows, the hair and the mesh;
                                     default (0.3, 0.8, 0.52), not zero */
    uint32_t order_bins;          /* depth bins of the visibility order; default (and 0) 2048, 1..2^24 */
    float background[4];          /* RGBA the raster is cleared to; default (0.92, 0.92, 0.94, 1) */
    float mesh_color[3];          /* of the mesh; default (0.86, 0.66, 0.55) */
    uint32_t mesh_vertex_count;
    hair_shadow *shadow;          /* the key light's shadow maps (built here), or NULL: no shadows */
    const hair_shade_desc *shade; /* shading; NULL = hair_shade_desc_init's. Its eye and lights
                                     are replaced by the camera's eye and the lights here */
    const hair_lod *lod;          /* which strands and segments, how opaque; NULL = hair_lod_init's;
                                     the shadow maps are built at the same level of detail */
    const float *mesh_positions;  /* optional triangles drawn first with the z-buffer (a head),
                                     lit by the key light: 3 floats per vertex, */
    const uint32_t *mesh_indices; /* 3 indices per triangle */
    uint32_t mesh_triangle_count; /* 0 = no mesh */
    uint32_t reserved;
    float light_color[3];         /* the key light's RGB intensity; default (1, 1, 1), >= 0 */
    uint32_t fill_count;          /* fill lights used, 0..HAIR_MAX_FILL_LIGHTS; default 0 */
    hair_preview_light fill[HAIR_MAX_FILL_LIGHTS]; /* the hair's other lights (the mesh has the key's only) */
} hair_preview_desc;

HAIR_API void hair_preview_desc_init(hair_preview_desc *d);

/* Bytes of scratch hair_preview_render needs for the model's strands as
 * they are (after hair_update: about 20 bytes per strand vertex, 4 more per
 * vertex for each fill light, and 88 per segment for the draw's tiles), or
 * 0 for a NULL ctx or an invalid desc. It does not change with the shadow
 * maps attached. */
HAIR_API size_t hair_preview_scratch_size(const hair_ctx *ctx, const hair_preview_desc *desc);

/* The software preview of the model as `hair render` makes it: the passes
 * of desc->passes in the order shadow -> shade -> order -> draw, through
 * the calls named beside HAIR_PREVIEW_*, their buffers in scratch (any
 * alignment, scratch_bytes >= hair_preview_scratch_size). *segments (may
 * be NULL) receives the number of segments ordered and drawn. The picture
 * is bit for bit what those calls make one by one.
 *
 * Passes run in separate calls (to time them, or to re-order only when the
 * view moved) find the output of the earlier ones in the same scratch, as
 * long as the strands are the same (the update serial); the caller keeps
 * desc and cam as they were for the passes they feed. A call of every pass
 * needs nothing from before.
 *
 * Errors, with the reason in hair_raster_message(r): HAIR_E_ARGUMENT (r not
 * a raster (then no message), cam or ctx NULL, a bad desc field, a camera
 * whose eye and target are not finite or are equal, a bad shade desc, or
 * what the passes' calls reject: a bad camera, mesh indices out of range),
 * HAIR_E_MEMORY (scratch NULL or too small), HAIR_E_STATE (a pass needs an
 * earlier one's output that the scratch does not hold for these strands),
 * and the codes of hair_shadow_build. Threads: the model is only read; r,
 * scratch and the shadow maps are written, so concurrent calls need their
 * own. */
HAIR_API hair_result hair_preview_render(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const hair_preview_desc *desc,
                                         void *scratch, size_t scratch_bytes, uint32_t *segments);

/* The same preview with the strands' drawing spread over threads, as a job
 * system does it: hair_preview_begin makes the picture as
 * hair_preview_render does (same arguments) up to the strands, which it
 * only bins into tiles (hair_raster_bin_strands, in scratch); *tiles (may
 * be NULL) receives their number (0 when passes has no HAIR_PREVIEW_DRAW).
 * Then hair_raster_draw_tiles(r, first, count) on any threads, disjoint
 * ranges of [0, tiles), draws them; the picture is bit for bit
 * hair_preview_render's. scratch stays as it is until then. Errors: those
 * of hair_preview_render (HAIR_E_ARGUMENT, HAIR_E_MEMORY, HAIR_E_STATE and
 * hair_shadow_build's), with the reason in hair_raster_message(r). */
HAIR_API hair_result hair_preview_begin(hair_raster *r, const hair_camera *cam, const hair_ctx *ctx, const hair_preview_desc *desc,
                                        void *scratch, size_t scratch_bytes, uint32_t *segments, uint32_t *tiles);

/* ====================================================================== */
/* 13. example: the paper's Table 1 load                                  */
/* ====================================================================== */

/* Styles of the gallery (hair_example_desc.style): the example model made
 * into hair of the paper's figures with the editing tools (gallery.c). */
#define HAIR_STYLE_DEFAULT 0  /* a natural shoulder-length cut: side part, the crown covered,
                                 falling along the head, tapered ends */
#define HAIR_STYLE_CURLY 1    /* Figure 1: roots and middle clusters curled, children spiral */
#define HAIR_STYLE_PONYTAIL 2 /* Figure 12: drawn back to a tie behind the head, a full tail below,
                                 every root temporarily bound to one binder that moves the tail */
#define HAIR_STYLE_SPIKES 3   /* Figure 21: a crest of pinched spikes on top, the sides and back short */
#define HAIR_STYLE_BANGS 4    /* the default cut with a fringe combed over the forehead to the brows */
#define HAIR_STYLE_TWISTS 5   /* Figure 14: ropes of three twisted locks, made once and pasted onto all */
#define HAIR_STYLE_BRAID 6    /* Figures 13-14: a three-strand braid made on one root by copy/paste at
                                 two scales, pasted onto every root */
#define HAIR_STYLE_CURLY_PONYTAIL 7 /* Figure 20: the ponytail, its tail curled */
#define HAIR_STYLE_LAYERED 8  /* Figure 18: a layered cut of 930 clusters at three levels */
#define HAIR_STYLE_COUNT 9

typedef struct hair_example_desc {
    uint32_t struct_size;
    uint64_t seed;        /* default 1 */
    uint32_t roots;       /* root clusters; default 30 */
    uint32_t children;    /* children per subdivision, two levels; default 6 */
    uint32_t strands;     /* default 10000 */
    uint32_t segments;    /* default 40 */
    int32_t style;        /* HAIR_STYLE_*; default HAIR_STYLE_DEFAULT */
} hair_example_desc;

/* "default", "curly", "ponytail", "spikes", "bangs", "twists", "braid",
 * "curly_ponytail", "layered"; NULL for an unknown style. */
HAIR_API const char *hair_style_name(int32_t style);
/* The style of that name, or -1. */
HAIR_API int32_t hair_style_from_name(const char *name);

HAIR_API void hair_example_desc_init(hair_example_desc *d);

/* Replaces the model with the built-in style on the context's scalp as it
 * is (the default one, or one fitted to a head): `roots` root clusters
 * tiling it, laid along the head as the style combs them, each subdivided
 * twice into `children` (30 x 6 x 6 = 1080 leaves by default; the layered
 * cut 5 x 5), and the strands (sampled per cm^2 of scalp, with the style's
 * tip variation; no density map, no partings); the style then edits the
 * tree into its haircut with the editing tools (curl, taper, temporary
 * binding, paste, GC edits). The head
 * the hair lies on is the one attached by hair_collision_set when there is
 * one, else on the default scalp the built-in head, else the sphere fitted
 * to the scalp. The random generator is reseeded with desc->seed and the
 * undo history cleared. The capacity is checked before anything changes.
 * Errors: HAIR_E_ARGUMENT (ctx NULL, desc NULL or not initialised, roots,
 * children, segments or style out of range), HAIR_E_CAPACITY (more clusters,
 * strands or segments than the context holds), HAIR_E_STATE (busy). */
HAIR_API hair_result hair_example_build(hair_ctx *ctx, const hair_example_desc *desc);

/* ====================================================================== */
/* 14. io: model files (docs/model-format.md)                             */
/* ====================================================================== */

/* The whole model (scalp, hair tree with every GC parameter and scalp
 * contour, strand settings, seed and random state, the slot pool with its
 * handle generations) as bytes, in a little-endian, versioned, chunked
 * format with CRC-32 checksums. No undo history, no strand buffer (the
 * next hair_update regenerates it bit for bit). Files of every older
 * version keep loading. libhair does no file I/O: the caller writes the
 * bytes (atomically: a temporary file, fsync, rename, as tools/ does). */
#define HAIR_MODEL_FORMAT_VERSION 1

/* What a model file holds and what a context needs to load it. */
typedef struct hair_model_file_info {
    uint32_t struct_size;
    uint32_t version;          /* format version it was written in */
    uint32_t control_points;   /* K: the context must have the same */
    uint32_t clusters;         /* live clusters */
    uint32_t roots;
    uint32_t leaves;
    uint32_t max_depth;        /* roots have depth 0 */
    uint32_t min_max_clusters; /* the context's max_clusters must be >= this
                                  (1 + the highest cluster slot in use) */
    uint32_t strands;          /* strand count: max_strands >= this */
    uint32_t segments;         /* segments per strand: max_segments >= this */
    uint64_t seed;             /* the model's seed */
    uint64_t model_hash;       /* hair_model_hash of the model when saved */
} hair_model_file_info;

HAIR_API void hair_model_file_info_init(hair_model_file_info *info);

/* Bytes hair_model_save writes for the model as it is now (0 for NULL). */
HAIR_API size_t hair_model_save_size(const hair_ctx *ctx);

/* Writes the model into buf (cap bytes); *written receives the bytes
 * written, or needed when buf is NULL (then nothing is written and the call
 * succeeds) or too small. Deterministic: the same model gives the same
 * bytes, and save -> load -> save is byte-identical. The output is checked
 * with the loader's own parser before the call returns. Allowed during an
 * edit (the model as the drag left it). Reads the model only (several
 * threads may save one context at once); uses about 10 KiB of stack. On
 * failure message (may be NULL) receives the reason (message_cap bytes,
 * NUL-terminated). Errors: HAIR_E_ARGUMENT (ctx NULL), HAIR_E_CAPACITY (cap
 * too small: *written says how much is needed), HAIR_E_STATE (an update is
 * open, or the output would not load: a bug, the bytes are in buf all the
 * same). */
HAIR_API hair_result hair_model_save(const hair_ctx *ctx, void *buf, size_t cap, size_t *written, char *message, size_t message_cap);

/* Validates a whole model file without a context and describes it: the
 * format, every chunk's CRC, counts, indices, tree structure, handles,
 * and that every float is finite (within +-1e6, twists +-1e7) and every
 * radius and scale positive. On
 * failure message (may be NULL) receives the field and byte offset of the
 * first fault ("model file: offset 1234: node 17 gc.radius[3] = -1 must be
 * > 0"). Errors: HAIR_E_FORMAT, HAIR_E_ARGUMENT (buf NULL). */
HAIR_API hair_result hair_model_probe(const void *buf, size_t len, hair_model_file_info *out, char *message, size_t message_cap);

/* Replaces the model with the file's. Everything is validated first (as
 * hair_model_probe, plus what the context must hold: the same
 * control_points, max_clusters >= min_max_clusters, enough strands and
 * segments); a failed load leaves the model exactly as it was and names
 * the field and offset in hair_ctx_message. After a load the model hashes
 * as the saved one; the undo history is cleared, every strand is
 * regenerated by the next update, and handles from before the load must
 * not be used (clusters get their saved handles back, which may alias
 * former ones). Errors: HAIR_E_FORMAT (bad file), HAIR_E_ARGUMENT (NULL,
 * control points differ), HAIR_E_CAPACITY, HAIR_E_STATE (edit or update
 * open). */
HAIR_API hair_result hair_model_load(hair_ctx *ctx, const void *buf, size_t len);

/* ---- exports of the generated strands ---------------------------------- */

/* File formats (hair_export, hair_import, the `hair` tool). */
#define HAIR_FORMAT_MODEL 1 /* libhair model file (docs/model-format.md) */
#define HAIR_FORMAT_HAIR 2  /* Cem Yuksel's cyHair .hair */
#define HAIR_FORMAT_USDA 3  /* USD ASCII .usda, one BasisCurves prim */
#define HAIR_FORMAT_TFX 4   /* AMD TressFX .tfx (export: 4.0 binary) */
#define HAIR_FORMAT_OBJ 5   /* Wavefront OBJ polylines (l elements) */
#define HAIR_FORMAT_USC 6   /* USC-HairSalon .data (import only): int32 strand
                               count, then per strand an int32 vertex count and
                               that many float32 x, y, z; no signature, so
                               hair_import_detect takes it when the counts
                               account for every byte */

/* A static name for a HAIR_FORMAT_* ("cyHair .hair"; "unknown"). */
HAIR_API const char *hair_format_name(int32_t format);

#define HAIR_UP_Y 0 /* libhair's own axes: y up */
#define HAIR_UP_Z 1 /* z up: (x, y, z) -> (x, -z, y), a quarter turn about x */

/* cyHair header flags: which arrays follow the 128-byte header. */
#define HAIR_CYHAIR_SEGMENTS 1u
#define HAIR_CYHAIR_POINTS 2u
#define HAIR_CYHAIR_THICKNESS 4u
#define HAIR_CYHAIR_TRANSPARENCY 8u
#define HAIR_CYHAIR_COLORS 16u

/* Level of detail, units and axes of an export. Zero = the default given. */
typedef struct hair_export_desc {
    uint32_t struct_size;
    uint32_t max_strands; /* the strands whose root sample index is below
                             this: an even, stable subset of the scalp (the
                             roots are a low-discrepancy sequence), as
                             hair_lod; 0 = every strand */
    uint32_t segments;    /* segments per exported strand, by uniform
                             Catmull-Rom resampling through the generated
                             vertices; 0 = as generated; <= 256. TressFX
                             rounds the vertex count up to a power of two
                             in 4..64 */
    float scale;          /* multiplies every position: 1 (default) = cm,
                             0.01 = metres; (0, 1e6] */
    float width;          /* strand width (thickness) in cm before scale;
                             default 0.01 */
    int32_t up_axis;      /* HAIR_UP_Y (default) or HAIR_UP_Z */
    const char *info;     /* text for the file's header or comments (the
                             first 87 bytes in .hair); NULL = "libhair export" */
} hair_export_desc;

HAIR_API void hair_export_desc_init(hair_export_desc *d);

/* Writes the strands of the last hair_update in a format (HAIR_FORMAT_HAIR,
 * _USDA, _TFX or _OBJ) into buf (cap bytes). With buf NULL only *written
 * is set, to the bytes needed (the size query); HAIR_E_CAPACITY when cap is
 * too small (*written still says how much is needed). Deterministic:
 * the same model and desc give the same bytes. The strands must be up to
 * date (HAIR_E_STATE otherwise: call hair_update). Strand colours are the
 * clusters' (hair_cluster_set_color, inherited), else a default brown.
 * Text formats write every float with 9 significant digits, so that it
 * reads back as the same float. Reads the model only (several threads may
 * export one context at once). On failure message (may be NULL) receives
 * the reason, naming the field (message_cap bytes, NUL-terminated).
 * Errors: HAIR_E_ARGUMENT (ctx NULL, desc not initialised or a field out of
 * its range, format not an export format), HAIR_E_STATE (an update is
 * open, or the strands are out of date), HAIR_E_CAPACITY (cap too small, or
 * more points than the format can count). */
HAIR_API hair_result hair_export(const hair_ctx *ctx, int32_t format, const hair_export_desc *desc, void *buf, size_t cap, size_t *written,
                                 char *message, size_t message_cap);

/* ---- imports: hair made by others, as reference strands ---------------- */

/* How to read a strand file. Zero = the default given. */
typedef struct hair_import_desc {
    uint32_t struct_size;
    int32_t format;  /* 0 = from the bytes (hair_import_detect); else
                        HAIR_FORMAT_TFX (2.0 ASCII, 3.0 or 4.0 binary) or
                        HAIR_FORMAT_HAIR (cyHair) */
    float scale;     /* multiplies the file's coordinates: 1 (default) keeps
                        its units, 100 turns metres into cm; (0, 1e6] */
    int32_t up_axis; /* the file's up axis, turned to libhair's y up:
                        HAIR_UP_Y (default: unchanged) or HAIR_UP_Z
                        ((x, y, z) -> (x, z, -y)) */
} hair_import_desc;

HAIR_API void hair_import_desc_init(hair_import_desc *d);

/* What a strand file holds (after scale and axis). */
typedef struct hair_import_info {
    uint32_t struct_size;
    int32_t format;        /* HAIR_FORMAT_TFX or HAIR_FORMAT_HAIR */
    uint32_t version;      /* TressFX 2, 3 or 4; cyHair 1 */
    uint32_t strands;
    uint32_t points;
    uint32_t min_points;   /* per strand */
    uint32_t max_points;
    uint32_t zero_length_strands; /* (almost) zero-length: shorter than
                                     2e-4 of the box diagonal (kept) */
    int32_t has_strand_uv; /* TressFX strand texture coordinates */
    int32_t has_colors;    /* cyHair per-point colours */
    float box_min[3];      /* bounding box of every point */
    float box_max[3];
} hair_import_info;

HAIR_API void hair_import_info_init(hair_import_info *info);

/* Reference strands in caller memory: set the capacities and arrays, then
 * hair_import fills them. Strand i has the points first_point[i] ..
 * first_point[i+1]-1 of positions (xyz each). */
typedef struct hair_ref_strands {
    uint32_t struct_size;
    uint32_t strand_count; /* set by hair_import */
    uint32_t point_count;  /* set by hair_import */
    uint32_t strands_cap;  /* capacity in strands: first_point has
                              strands_cap + 1 entries, strand_uv 2 each */
    uint32_t points_cap;   /* capacity in points: positions (and colors)
                              hold 3 floats each */
    uint32_t reserved;
    float *positions;      /* caller memory */
    uint32_t *first_point; /* caller memory */
    float *strand_uv;      /* optional (NULL): TressFX strand UVs, 0 when absent */
    float *colors;         /* optional (NULL): cyHair colours per point,
                              the file's default colour when absent */
} hair_ref_strands;

HAIR_API void hair_ref_strands_init(hair_ref_strands *s);

/* HAIR_FORMAT_TFX, HAIR_FORMAT_HAIR or HAIR_FORMAT_MODEL from the first
 * bytes; 0 when none matches (nothing is validated). */
HAIR_API int32_t hair_import_detect(const void *buf, size_t len);

/* Validates a whole strand file and describes it (counts, box). Every
 * count, offset and array is checked against the buffer, every
 * coordinate must be finite; a fault is named with its field and byte
 * offset (or line, for TressFX ASCII) in message (may be NULL).
 * Errors: HAIR_E_FORMAT (a fault in the file, or no known format),
 * HAIR_E_ARGUMENT (NULL buffer, bad desc). */
HAIR_API hair_result hair_import_probe(const void *buf, size_t len, const hair_import_desc *desc, hair_import_info *info, char *message,
                                       size_t message_cap);

/* Reads a strand file into out (capacities from hair_import_probe);
 * info may be NULL. HAIR_E_CAPACITY when a capacity is too small (out's
 * counts say how much is needed); nothing is written before the whole file
 * has been validated. A .hair file written by hair_export reads back with
 * the same strands, points and colours, bit for bit. Errors: those of
 * hair_import_probe, HAIR_E_ARGUMENT (out NULL, not initialised, or without
 * positions or first_point), HAIR_E_CAPACITY. */
HAIR_API hair_result hair_import(const void *buf, size_t len, const hair_import_desc *desc, hair_ref_strands *out, hair_import_info *info,
                                 char *message, size_t message_cap);

/* ====================================================================== */
/* 15. fit: hair made elsewhere as an editable hair tree (paper §8)       */
/* ====================================================================== */

/* The paper (§8) names the step of using the multiresolution model as the
 * back end of hair made with other tools. hair_fit turns strands (a
 * hair_ref_strands from hair_import, or the caller's own) into a model
 * whose regenerated strands reproduce them: a scalp (the head mesh's, or
 * one fitted to the roots), the strands' own roots on it, and a hair tree
 * clustered top down whose every GC is fitted to the strands below it, so
 * that the paper's tools edit it at every level like a native model.
 *
 * Threads: a fit job lives in its caller memory and touches nothing else
 * until hair_fit_finish, so independent jobs run on as many threads as the
 * caller likes; one job is used by one thread at a time, and
 * hair_fit_finish needs the context to itself, as every call that changes
 * it. */

/* ---- fitting ------------------------------------------------------------- */

/* Why a strand was left out of the model (hair_fit_strand.status). */
#define HAIR_FIT_OK 0
#define HAIR_FIT_ONE_VERTEX 1      /* a single vertex (a bald root) */
#define HAIR_FIT_ZERO_LENGTH 2     /* every vertex at the root (repeated vertices) */
#define HAIR_FIT_NOT_FINITE 3      /* a NaN or infinite coordinate */
#define HAIR_FIT_FAR_FROM_SCALP 4  /* the root is farther than max_root_distance from the scalp */
#define HAIR_FIT_STATUS_COUNT 5

/* Zero = the default given beside the field. */
typedef struct hair_fit_desc {
    uint32_t struct_size;
    uint32_t control_points;   /* K of every GC; 0 = the strands' most vertices, in 4..16 */
    uint32_t segments;         /* segments of the regenerated strands; 0 = the strands'
                                  most vertices - 1, at least K - 1; <= 256 */
    uint32_t strands_per_leaf; /* the tree has at most (fitted strands) / this leaves;
                                  default 8, 1..65536 */
    uint32_t roots;            /* root clusters; 0 = the cube root of the strand count
                                  (10..30 for a full head of guides), 1..64 */
    uint32_t children;         /* clusters one split makes; default 2, 2..64 */
    uint32_t min_depth;        /* clusters are split down to this depth where the
                                  strands and the leaf budget allow, whatever their
                                  error (root clusters stay handles); default 2, 0..16 */
    uint32_t scalp_grid;       /* control points a side of the scalp; 0 =
                                  HAIR_MAX_SCALP_GRID (32); 4..HAIR_MAX_SCALP_GRID */
    float tolerance;           /* cm: a cluster whose strands' mean error is below
                                  this (and none above 4x it) is not split;
                                  0 = 1% of the mean strand length */
    float max_root_distance;   /* cm: strands whose root lies farther from the scalp
                                  are left out (HAIR_FIT_FAR_FROM_SCALP); 0 = none:
                                  every root is kept, moved onto the scalp, its
                                  distance reported */
    uint64_t seed;             /* of the clustering's random choices; default 1 */
} hair_fit_desc;

HAIR_API void hair_fit_desc_init(hair_fit_desc *d);

/* One input strand in the report. */
typedef struct hair_fit_strand {
    uint32_t status;      /* HAIR_FIT_* */
    uint32_t sample;      /* the model's strand (hair_strand_info.sample and the
                             explicit root's index); UINT32_MAX when left out */
    hair_cluster leaf;    /* the leaf it was fitted in; id 0 when left out */
    float length;         /* cm, along the polyline */
    float root_distance;  /* cm, from its root to the scalp */
    float mean, p95, max; /* cm: distances between its vertices and the regenerated
                             strand's, both resampled by arc length to its vertex
                             count: their mean, 95th percentile and largest */
} hair_fit_strand;

/* One cluster in the report (pre-order: each root, then its sub-tree). */
typedef struct hair_fit_cluster {
    hair_cluster cluster;
    uint32_t depth;
    uint32_t strands;     /* fitted strands owned by the leaves at or below it */
    float mean_length;    /* cm, of those strands */
    float mean, p95, max; /* cm: mean and 95th percentile of the strands' mean
                             errors, the largest vertex distance of any */
} hair_fit_cluster;

/* The fit's error report: the strands regenerated by the fitted model (one
 * hair_update) against the input. The caller may hand arrays for the
 * per-strand (strand_reports: one entry per input strand) and per-cluster
 * (cluster_reports: up to cluster_reports_cap) figures, or NULL. */
typedef struct hair_fit_report {
    uint32_t struct_size;
    uint32_t strands;          /* input strands */
    uint32_t fitted;           /* strands in the model */
    uint32_t left_out[HAIR_FIT_STATUS_COUNT]; /* strands left out, by status */
    uint32_t clusters, roots, leaves, max_depth;
    uint32_t owner_mismatches; /* fitted strands the model gives to another leaf
                                  than the fit's (0 unless libhair has a bug) */
    uint32_t control_points, segments;
    float tolerance;           /* cm, as used */
    float mean_length;         /* cm, of the fitted strands */
    float mean, p95, max;      /* cm: mean and 95th percentile of the fitted strands'
                                  mean errors, the largest vertex distance of any */
    float mean_rel, p95_rel, max_rel; /* the same divided by mean_length */
    float root_distance_mean, root_distance_max; /* cm, of the fitted strands */
    uint32_t far_roots;        /* fitted strands whose root lay farther than 10% of
                                  the median strand length from the scalp: moved
                                  onto it, the move part of their error */
    hair_fit_strand *strand_reports;   /* optional, strands entries */
    hair_fit_cluster *cluster_reports; /* optional, cluster_reports_cap entries */
    uint32_t cluster_reports_cap;
    uint32_t cluster_reports_written;  /* set by the fit */
} hair_fit_report;

HAIR_API void hair_fit_report_init(hair_fit_report *r);

/* Bytes of working memory a fit of these strands needs (0 when strands or
 * desc is not valid). The strands are read for their counts. With needs
 * not NULL, its control_points, max_strands, max_clusters and max_segments
 * are set to what a context must hold to receive the fitted model (its
 * other fields are left as they are), so a caller can size the context
 * up front. */
HAIR_API size_t hair_fit_size(const hair_ref_strands *strands, const hair_fit_desc *desc, hair_ctx_desc *needs);

/* An opaque fit in progress, in caller memory. Nothing in a context
 * changes before hair_fit_finish: a fit is cancelled by not finishing it
 * (there is nothing to free). The strands and the head must stay
 * unchanged until then. */
typedef struct hair_fit_job hair_fit_job;

/* Starts a fit of strands (positions in cm, y up: hair_import's scale and
 * up_axis make them so) onto head (may be NULL: the scalp is fitted to the
 * roots, spanning their region with (u, v) distances proportional to
 * distances on it) in mem (bytes >= hair_fit_size; any alignment). Every
 * argument is checked here. Errors: HAIR_E_ARGUMENT (NULL, bad desc,
 * strands inconsistent), HAIR_E_MEMORY, HAIR_E_CAPACITY (more than
 * 1 << 22 strands). */
HAIR_API hair_result hair_fit_begin(const hair_ref_strands *strands, const hair_mesh *head, const hair_fit_desc *desc, void *mem, size_t bytes,
                                    hair_fit_job **out);
/* Does about `work` units of the fit (a unit is about one strand through
 * one stage: a microsecond or two) and returns; *progress (may be NULL)
 * receives the fraction done, 1 when hair_fit_finish may be called. An
 * application calls it once a frame to fit across frames. Errors:
 * HAIR_E_ARGUMENT, HAIR_E_STATE (no strand left to fit: every one was left
 * out; the message says why), and the same error again on every later
 * call. */
HAIR_API hair_result hair_fit_step(hair_fit_job *fit, uint32_t work, float *progress);
/* Replaces ctx's model with the fitted one (scalp, explicit roots, tree,
 * strand settings; the undo history is cleared, as by hair_model_load),
 * regenerates the strands (hair_update) and fills report (may be NULL).
 * Everything is checked before anything changes; the message goes into
 * ctx. Errors: HAIR_E_ARGUMENT (NULL, report not initialised, ctx has
 * other control points than the fit), HAIR_E_CAPACITY (ctx holds fewer
 * strands, clusters or segments than hair_fit_size's needs), HAIR_E_STATE
 * (ctx busy, or the fit not done or failed). */
HAIR_API hair_result hair_fit_finish(hair_ctx *ctx, hair_fit_job *fit, hair_fit_report *report);
/* The message of the fit's last failure ("" when none). */
HAIR_API const char *hair_fit_message(const hair_fit_job *fit);

/* hair_fit_begin, steps until done, hair_fit_finish, every message in ctx.
 * Errors: those of the three (HAIR_E_ARGUMENT, HAIR_E_MEMORY when bytes <
 * hair_fit_size, HAIR_E_CAPACITY, HAIR_E_STATE when no strand can be
 * fitted or ctx is busy). */
HAIR_API hair_result hair_fit(hair_ctx *ctx, const hair_ref_strands *strands, const hair_mesh *head, const hair_fit_desc *desc, void *mem, size_t bytes,
                              hair_fit_report *report);

/* ---- end of fit ------------------------------------------------------- */

#ifdef __cplusplus
}
#endif

#endif /* HAIR_HAIR_H */
