/*
 * The context in caller memory: configuration, layout of every pool inside
 * the caller's block, result codes and messages, the seeded random
 * generator (PCG32), the model hash and the ABI checks. DESIGN.md §3.
 */
#include "internal.h"

/* ---- ABI: public struct layouts are fixed (checked again by bindings) ---- */

#define HAIR__STATIC_ASSERT(name, cond) typedef char hair__assert_##name[(cond) ? 1 : -1]
HAIR__STATIC_ASSERT(ctx_desc_size, sizeof(hair_ctx_desc) == 32);
HAIR__STATIC_ASSERT(ctx_desc_seed, offsetof(hair_ctx_desc, seed) == 24);
HAIR__STATIC_ASSERT(cluster_size, sizeof(hair_cluster) == 4);
HAIR__STATIC_ASSERT(scalp_contour_size, sizeof(hair_scalp_contour) == 4 * (4 + HAIR_CONTOUR_SAMPLES));
HAIR__STATIC_ASSERT(gc_size, sizeof(hair_gc) == 8 + 4 * (16 * 3 + 16 + 16 * 32 + 16 * 3 + 3));
HAIR__STATIC_ASSERT(gc_points, offsetof(hair_gc, points) == 8);
HAIR__STATIC_ASSERT(gc_normal0, offsetof(hair_gc, normal0) == sizeof(hair_gc) - 12);
HAIR__STATIC_ASSERT(root_desc_size, sizeof(hair_root_desc) == 4 + sizeof(hair_scalp_contour) + 4);
HAIR__STATIC_ASSERT(subdivide_desc_size, sizeof(hair_subdivide_desc) == 20);
HAIR__STATIC_ASSERT(cluster_info_size, sizeof(hair_cluster_info) == 36);
HAIR__STATIC_ASSERT(strand_desc_size, sizeof(hair_strand_desc) == 20);
HAIR__STATIC_ASSERT(strands_view_positions, offsetof(hair_strands_view, positions) == 16);
HAIR__STATIC_ASSERT(strand_info_size, sizeof(hair_strand_info) == 32);
HAIR__STATIC_ASSERT(example_desc_seed, offsetof(hair_example_desc, seed) == 8);
HAIR__STATIC_ASSERT(model_stats_size, sizeof(hair_model_stats) == 36);
HAIR__STATIC_ASSERT(edit_desc_size, sizeof(hair_edit_desc) == 20);
HAIR__STATIC_ASSERT(edit_params_size, sizeof(hair_edit_params) == 32);
HAIR__STATIC_ASSERT(curl_desc_size, sizeof(hair_curl_desc) == 20);
HAIR__STATIC_ASSERT(undo_state_size, sizeof(hair_undo_state) == 24);
HAIR__STATIC_ASSERT(pick_size, sizeof(hair_pick) == 20);
/* io (model_io.c) */
HAIR__STATIC_ASSERT(model_file_info_size, sizeof(hair_model_file_info) == 56);
HAIR__STATIC_ASSERT(model_file_info_seed, offsetof(hair_model_file_info, seed) == 40);
HAIR__STATIC_ASSERT(export_desc_info, offsetof(hair_export_desc, info) == 24);
HAIR__STATIC_ASSERT(export_desc_size, sizeof(hair_export_desc) == (sizeof(void *) == 8 ? 32 : 28));
HAIR__STATIC_ASSERT(import_desc_size, sizeof(hair_import_desc) == 16);
HAIR__STATIC_ASSERT(import_info_size, sizeof(hair_import_info) == 64);
HAIR__STATIC_ASSERT(ref_strands_positions, offsetof(hair_ref_strands, positions) == 24);
HAIR__STATIC_ASSERT(lod_size, sizeof(hair_lod) == 16);
HAIR__STATIC_ASSERT(shadow_desc_size, sizeof(hair_shadow_desc) == 32);
HAIR__STATIC_ASSERT(camera_size, sizeof(hair_camera) == 48);
/* mesh, cpt, scalp fitting (issue 4) */
HAIR__STATIC_ASSERT(mesh_load_desc_size, sizeof(hair_mesh_load_desc) == 64);
HAIR__STATIC_ASSERT(mesh_info_positions, offsetof(hair_mesh_info, positions) == 56);
HAIR__STATIC_ASSERT(cpt_desc_size, sizeof(hair_cpt_desc) == 48);
HAIR__STATIC_ASSERT(cpt_stats_size, sizeof(hair_cpt_stats) == 64);
HAIR__STATIC_ASSERT(scalp_fit_desc_points, offsetof(hair_scalp_fit_desc, points) == 40);

uint32_t hair_version(void) { return HAIR_VERSION; }
uint32_t hair_abi_version(void) { return HAIR_ABI_VERSION; }

uint32_t hair_abi_struct_size(int32_t id)
{
    switch (id) {
    case HAIR_STRUCT_CTX_DESC: return (uint32_t)sizeof(hair_ctx_desc);
    case HAIR_STRUCT_GC: return (uint32_t)sizeof(hair_gc);
    case HAIR_STRUCT_SCALP_CONTOUR: return (uint32_t)sizeof(hair_scalp_contour);
    case HAIR_STRUCT_ROOT_DESC: return (uint32_t)sizeof(hair_root_desc);
    case HAIR_STRUCT_SUBDIVIDE_DESC: return (uint32_t)sizeof(hair_subdivide_desc);
    case HAIR_STRUCT_CLUSTER_INFO: return (uint32_t)sizeof(hair_cluster_info);
    case HAIR_STRUCT_STRAND_DESC: return (uint32_t)sizeof(hair_strand_desc);
    case HAIR_STRUCT_STRANDS_VIEW: return (uint32_t)sizeof(hair_strands_view);
    case HAIR_STRUCT_STRAND_INFO: return (uint32_t)sizeof(hair_strand_info);
    case HAIR_STRUCT_EXAMPLE_DESC: return (uint32_t)sizeof(hair_example_desc);
    case HAIR_STRUCT_MODEL_STATS: return (uint32_t)sizeof(hair_model_stats);
    case HAIR_STRUCT_EDIT_DESC: return (uint32_t)sizeof(hair_edit_desc);
    case HAIR_STRUCT_EDIT_PARAMS: return (uint32_t)sizeof(hair_edit_params);
    case HAIR_STRUCT_CURL_DESC: return (uint32_t)sizeof(hair_curl_desc);
    case HAIR_STRUCT_UNDO_STATE: return (uint32_t)sizeof(hair_undo_state);
    case HAIR_STRUCT_PICK: return (uint32_t)sizeof(hair_pick);
    case HAIR_STRUCT_MODEL_FILE_INFO: return (uint32_t)sizeof(hair_model_file_info);
    case HAIR_STRUCT_EXPORT_DESC: return (uint32_t)sizeof(hair_export_desc);
    case HAIR_STRUCT_IMPORT_DESC: return (uint32_t)sizeof(hair_import_desc);
    case HAIR_STRUCT_IMPORT_INFO: return (uint32_t)sizeof(hair_import_info);
    case HAIR_STRUCT_REF_STRANDS: return (uint32_t)sizeof(hair_ref_strands);
    case HAIR_STRUCT_LOD: return (uint32_t)sizeof(hair_lod);
    case HAIR_STRUCT_SHADE_DESC: return (uint32_t)sizeof(hair_shade_desc);
    case HAIR_STRUCT_SHADOW_DESC: return (uint32_t)sizeof(hair_shadow_desc);
    case HAIR_STRUCT_CAMERA: return (uint32_t)sizeof(hair_camera);
    /* mesh, cpt, scalp fitting (issue 4) */
    case HAIR_STRUCT_MESH_LOAD_DESC: return (uint32_t)sizeof(hair_mesh_load_desc);
    case HAIR_STRUCT_MESH_INFO: return (uint32_t)sizeof(hair_mesh_info);
    case HAIR_STRUCT_CPT_DESC: return (uint32_t)sizeof(hair_cpt_desc);
    case HAIR_STRUCT_CPT_STATS: return (uint32_t)sizeof(hair_cpt_stats);
    case HAIR_STRUCT_SCALP_FIT_DESC: return (uint32_t)sizeof(hair_scalp_fit_desc);
    default: return 0;
    }
}

typedef struct hair__field {
    int32_t id;
    const char *name;
    uint32_t offset;
} hair__field;

#define HAIR__F(id, type, field) {id, #field, (uint32_t)offsetof(type, field)}
static const hair__field hair__fields[] = {
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, struct_size),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, max_clusters),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, max_strands),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, max_segments),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, control_points),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, undo_bytes),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, seed),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, struct_size),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, control_points),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, points),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, radius),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, offsets),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, scale_n),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, scale_b),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, twist),
    HAIR__F(HAIR_STRUCT_GC, hair_gc, normal0),
    HAIR__F(HAIR_STRUCT_SCALP_CONTOUR, hair_scalp_contour, struct_size),
    HAIR__F(HAIR_STRUCT_SCALP_CONTOUR, hair_scalp_contour, center),
    HAIR__F(HAIR_STRUCT_SCALP_CONTOUR, hair_scalp_contour, radius),
    HAIR__F(HAIR_STRUCT_SCALP_CONTOUR, hair_scalp_contour, offsets),
    HAIR__F(HAIR_STRUCT_ROOT_DESC, hair_root_desc, struct_size),
    HAIR__F(HAIR_STRUCT_ROOT_DESC, hair_root_desc, contour),
    HAIR__F(HAIR_STRUCT_ROOT_DESC, hair_root_desc, contour.radius),
    HAIR__F(HAIR_STRUCT_ROOT_DESC, hair_root_desc, length),
    HAIR__F(HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc, count),
    HAIR__F(HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc, rho_scalp),
    HAIR__F(HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc, rho_world),
    HAIR__F(HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc, relax_iterations),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, struct_size),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, parent),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, first_child),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, next_sibling),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, prev_sibling),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, depth),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, children),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, first_strand),
    HAIR__F(HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info, strand_count),
    HAIR__F(HAIR_STRUCT_STRAND_DESC, hair_strand_desc, struct_size),
    HAIR__F(HAIR_STRUCT_STRAND_DESC, hair_strand_desc, count),
    HAIR__F(HAIR_STRUCT_STRAND_DESC, hair_strand_desc, segments),
    HAIR__F(HAIR_STRUCT_STRAND_DESC, hair_strand_desc, tip_variation),
    HAIR__F(HAIR_STRUCT_STRAND_DESC, hair_strand_desc, sampling),
    HAIR__F(HAIR_STRUCT_STRANDS_VIEW, hair_strands_view, struct_size),
    HAIR__F(HAIR_STRUCT_STRANDS_VIEW, hair_strands_view, strand_count),
    HAIR__F(HAIR_STRUCT_STRANDS_VIEW, hair_strands_view, vertices_per_strand),
    HAIR__F(HAIR_STRUCT_STRANDS_VIEW, hair_strands_view, reserved),
    HAIR__F(HAIR_STRUCT_STRANDS_VIEW, hair_strands_view, positions),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, struct_size),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, sample),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, owner),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, root_uv),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, r),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, theta),
    HAIR__F(HAIR_STRUCT_STRAND_INFO, hair_strand_info, eta),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, struct_size),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, seed),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, roots),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, children),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, strands),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, segments),
    HAIR__F(HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc, style),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, struct_size),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, clusters),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, roots),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, leaves),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, max_depth),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, strands),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, owned_strands),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, segments),
    HAIR__F(HAIR_STRUCT_MODEL_STATS, hair_model_stats, dirty_clusters),
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, struct_size),
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, control_point),
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, falloff),
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, whole),
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, move_root),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, struct_size),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, translate),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, scale_n),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, scale_b),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, radius_scale),
    HAIR__F(HAIR_STRUCT_EDIT_PARAMS, hair_edit_params, twist),
    HAIR__F(HAIR_STRUCT_CURL_DESC, hair_curl_desc, struct_size),
    HAIR__F(HAIR_STRUCT_CURL_DESC, hair_curl_desc, turns),
    HAIR__F(HAIR_STRUCT_CURL_DESC, hair_curl_desc, phase),
    HAIR__F(HAIR_STRUCT_CURL_DESC, hair_curl_desc, ramp),
    HAIR__F(HAIR_STRUCT_CURL_DESC, hair_curl_desc, radius),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, struct_size),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, undo_steps),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, redo_steps),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, bytes_used),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, bytes_capacity),
    HAIR__F(HAIR_STRUCT_UNDO_STATE, hair_undo_state, history_lost),
    HAIR__F(HAIR_STRUCT_PICK, hair_pick, struct_size),
    HAIR__F(HAIR_STRUCT_PICK, hair_pick, cluster),
    HAIR__F(HAIR_STRUCT_PICK, hair_pick, control_point),
    HAIR__F(HAIR_STRUCT_PICK, hair_pick, distance),
    HAIR__F(HAIR_STRUCT_PICK, hair_pick, ray_t),
    HAIR__F(HAIR_STRUCT_LOD, hair_lod, struct_size),
    HAIR__F(HAIR_STRUCT_LOD, hair_lod, max_strands),
    HAIR__F(HAIR_STRUCT_LOD, hair_lod, segment_step),
    HAIR__F(HAIR_STRUCT_LOD, hair_lod, alpha),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, eye),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, light_dir),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, light_color),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, ambient),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, diffuse),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, specular),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, shininess),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, base_color),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map_width),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map_height),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, maps),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, width),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, height),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, kappa),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, vertex_opacity),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, deep),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, layer_spacing),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, struct_size),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, eye),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, target),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, up),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, fov_y),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, znear),
    /* mesh, cpt, scalp fitting (issue 4) */
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, struct_size),
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, orientation),
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, scale),
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, translate),
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, matrix),
    HAIR__F(HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc, flags),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, struct_size),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, vertex_count),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, triangle_count),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, boundary_edges),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, nonmanifold_edges),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, inconsistent_edges),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, welded_vertices),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, dropped_triangles),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, bounds_min),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, bounds_max),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, positions),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, normals),
    HAIR__F(HAIR_STRUCT_MESH_INFO, hair_mesh_info, indices),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, struct_size),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, nx),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, ny),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, nz),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, bounds_min),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, bounds_max),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, padding),
    HAIR__F(HAIR_STRUCT_CPT_DESC, hair_cpt_desc, band),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, struct_size),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, nx),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, ny),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, nz),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, band_nodes),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, rim_nodes),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, inside_nodes),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, bounds_min),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, bounds_max),
    HAIR__F(HAIR_STRUCT_CPT_STATS, hair_cpt_stats, voxel),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, cols),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, rows),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, center),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, front),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, back),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, side),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, offset),
    HAIR__F(HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc, points),
    /* io (model_io.c) */
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, struct_size),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, version),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, control_points),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, clusters),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, roots),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, leaves),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, max_depth),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, min_max_clusters),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, strands),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, segments),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, seed),
    HAIR__F(HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info, model_hash),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, struct_size),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, max_strands),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, segments),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, scale),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, width),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, up_axis),
    HAIR__F(HAIR_STRUCT_EXPORT_DESC, hair_export_desc, info),
    HAIR__F(HAIR_STRUCT_IMPORT_DESC, hair_import_desc, struct_size),
    HAIR__F(HAIR_STRUCT_IMPORT_DESC, hair_import_desc, format),
    HAIR__F(HAIR_STRUCT_IMPORT_DESC, hair_import_desc, scale),
    HAIR__F(HAIR_STRUCT_IMPORT_DESC, hair_import_desc, up_axis),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, struct_size),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, format),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, version),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, strands),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, points),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, min_points),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, max_points),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, zero_length_strands),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, has_strand_uv),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, has_colors),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, box_min),
    HAIR__F(HAIR_STRUCT_IMPORT_INFO, hair_import_info, box_max),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, struct_size),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, strand_count),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, point_count),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, strands_cap),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, points_cap),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, reserved),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, positions),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, first_point),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, strand_uv),
    HAIR__F(HAIR_STRUCT_REF_STRANDS, hair_ref_strands, colors),
};
#undef HAIR__F

static int same_name(const char *a, const char *b)
{
    while (*a && *a == *b) a++, b++;
    return *a == *b;
}

uint32_t hair_abi_struct_offset(int32_t id, const char *field)
{
    size_t i;
    if (!field) return 0xFFFFFFFFu;
    for (i = 0; i < sizeof hair__fields / sizeof hair__fields[0]; i++)
        if (hair__fields[i].id == id && same_name(hair__fields[i].name, field)) return hair__fields[i].offset;
    return 0xFFFFFFFFu;
}

const char *hair_result_str(hair_result r)
{
#define HAIR__RESULT_CASE(name, value, text) \
    case value: return #name ": " text;
    switch (r) {
        HAIR_RESULTS(HAIR__RESULT_CASE)
    default: return "HAIR_E_UNKNOWN: unknown result code";
    }
#undef HAIR__RESULT_CASE
}

/* ---- numbers --------------------------------------------------------------- */

int hair__finite(float x)
{
    return x == x && x - x == 0.0f;
}

int hair__finite_n(const float *x, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (!hair__finite(x[i])) return 0;
    return 1;
}

/* ---- random numbers: PCG32 (O'Neill 2014), portable and seedable --------- */

void hair__rng_seed(hair__rng *rng, uint64_t seed)
{
    rng->state = 0;
    rng->inc = (hair__mix64(seed ^ 0x9E3779B97F4A7C15ull) << 1) | 1u;
    (void)hair__rng_u32(rng);
    rng->state += hair__mix64(seed);
    (void)hair__rng_u32(rng);
}

uint32_t hair__rng_u32(hair__rng *rng)
{
    uint64_t old = rng->state;
    uint32_t xorshifted, rot;
    rng->state = old * 6364136223846793005ull + rng->inc;
    xorshifted = (uint32_t)(((old >> 18) ^ old) >> 27);
    rot = (uint32_t)(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float hair__rng_unit(hair__rng *rng)
{
    return (float)(hair__rng_u32(rng) >> 8) * (1.0f / 16777216.0f);
}

uint64_t hair__mix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

float hair__hash_unit(uint64_t seed, uint64_t index)
{
    uint64_t h = hair__mix64(hair__mix64(seed) ^ index);
    return (float)(h >> 40) * (1.0f / 16777216.0f);
}

/* ---- messages: a small formatter so the library needs no stdio ------------ */

typedef struct hair__out {
    char *p;
    size_t n, cap;
} hair__out;

static void out_char(hair__out *o, char c)
{
    if (o->n + 1 < o->cap) o->p[o->n++] = c;
}

static void out_str(hair__out *o, const char *s)
{
    while (*s) out_char(o, *s++);
}

static void out_uint(hair__out *o, uint64_t v, unsigned base)
{
    char buf[24];
    int n = 0;
    do {
        unsigned d = (unsigned)(v % base);
        buf[n++] = (char)(d < 10 ? '0' + d : 'a' + d - 10);
        v /= base;
    } while (v);
    while (n) out_char(o, buf[--n]);
}

/* Up to 6 significant digits, like %g. */
static void out_float(hair__out *o, double x)
{
    int exp10 = 0, i, digits;
    uint64_t m;
    if (x != x) { out_str(o, "nan"); return; }
    if (x < 0) { out_char(o, '-'); x = -x; }
    if (x > 1.7e308) { out_str(o, "inf"); return; }
    if (x == 0) { out_char(o, '0'); return; }
    while (x >= 10.0) { x /= 10.0; exp10++; }
    while (x < 1.0) { x *= 10.0; exp10--; }
    m = (uint64_t)(x * 100000.0 + 0.5); /* 6 digits: d.ddddd */
    if (m >= 1000000) { m /= 10; exp10++; }
    digits = 6;
    while (digits > 1 && m % 10 == 0) { m /= 10; digits--; }
    if (exp10 >= -4 && exp10 < 6) {
        char buf[8];
        int n = 0, point = exp10 + 1; /* digits before the point */
        uint64_t t = m;
        for (i = 0; i < digits; i++) { buf[digits - 1 - i] = (char)('0' + t % 10); t /= 10; }
        if (point <= 0) {
            out_str(o, "0.");
            for (i = 0; i < -point; i++) out_char(o, '0');
            for (i = 0; i < digits; i++) out_char(o, buf[i]);
        } else {
            for (i = 0; i < digits || i < point; i++) {
                if (i == point) out_char(o, '.');
                out_char(o, i < digits ? buf[i] : '0');
            }
        }
        (void)n;
    } else {
        uint64_t div = 1;
        for (i = 1; i < digits; i++) div *= 10;
        out_uint(o, m / div, 10);
        if (digits > 1) { out_char(o, '.'); for (div /= 10; div; div /= 10) out_char(o, (char)('0' + (m / div) % 10)); }
        out_char(o, 'e');
        if (exp10 < 0) { out_char(o, '-'); exp10 = -exp10; } else out_char(o, '+');
        out_uint(o, (uint64_t)exp10, 10);
    }
}

void hair__format(char *out, size_t cap, const char *fmt, va_list ap)
{
    hair__out o;
    o.p = out; o.n = 0; o.cap = cap;
    if (!cap) return;
    for (; *fmt; fmt++) {
        if (*fmt != '%') { out_char(&o, *fmt); continue; }
        switch (*++fmt) {
        case 's': { const char *s = va_arg(ap, const char *); out_str(&o, s ? s : "(null)"); break; }
        case 'd': { int v = va_arg(ap, int); if (v < 0) { out_char(&o, '-'); out_uint(&o, (uint64_t)(-(int64_t)v), 10); } else out_uint(&o, (uint64_t)v, 10); break; }
        case 'u': out_uint(&o, va_arg(ap, unsigned), 10); break;
        case 'x': out_uint(&o, va_arg(ap, unsigned), 16); break;
        case 'g': out_float(&o, va_arg(ap, double)); break;
        case '%': out_char(&o, '%'); break;
        case '\0': fmt--; break;
        default: out_char(&o, '%'); out_char(&o, *fmt); break;
        }
    }
    o.p[o.n] = '\0';
}

void hair__format_to(char *out, size_t cap, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    hair__format(out, cap, fmt, ap);
    va_end(ap);
}

hair_result hair__fail(hair_ctx *ctx, hair_result code, const char *fmt, ...)
{
    va_list ap;
    if (!ctx) return code;
    va_start(ap, fmt);
    hair__format(ctx->message, sizeof ctx->message, fmt, ap);
    va_end(ap);
    return code;
}

const char *hair_ctx_message(const hair_ctx *ctx)
{
    return ctx ? ctx->message : "no context";
}

/* ---- configuration and layout ----------------------------------------------- */

void hair_ctx_desc_init(hair_ctx_desc *desc)
{
    if (!desc) return;
    memset(desc, 0, sizeof *desc);
    desc->struct_size = (uint32_t)sizeof *desc;
}

/* Copies what the caller's (possibly older) struct holds, fills defaults and
 * checks ranges. Returns 0 on success or a static description of the fault. */
static const char *resolve_desc(const hair_ctx_desc *in, hair_ctx_desc *d)
{
    if (!in) return "desc is NULL";
    if (in->struct_size < 8 || in->struct_size > 4096) return "desc.struct_size is not set (call hair_ctx_desc_init)";
    memset(d, 0, sizeof *d);
    memcpy(d, in, in->struct_size < sizeof *d ? in->struct_size : sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    if (!d->max_clusters) d->max_clusters = 4096;
    if (!d->max_strands) d->max_strands = 20000;
    if (!d->max_segments) d->max_segments = 64;
    if (!d->control_points) d->control_points = 8;
    if (!d->seed) d->seed = 1;
    if (d->max_clusters > 65535) return "desc.max_clusters is above 65535";
    if (d->max_strands > (1u << 22)) return "desc.max_strands is above 4194304";
    if (d->max_segments > HAIR_MAX_SEGMENTS) return "desc.max_segments is above 256";
    if (d->control_points < HAIR_MIN_CONTROL_POINTS || d->control_points > HAIR_MAX_CONTROL_POINTS)
        return "desc.control_points is outside 4..16";
    if (!d->undo_bytes) d->undo_bytes = 4u << 20;
    if (d->undo_bytes > (1u << 30) && d->undo_bytes != HAIR_UNDO_DISABLED) return "desc.undo_bytes is above 1 GiB";
    return 0;
}

static uint32_t table_samples(uint32_t K)
{
    return HAIR__TABLE_PER_INTERVAL * (K - 1) + 1;
}

/* Lays every pool out after the context struct. With base == NULL only
 * counts; returns the bytes needed from an aligned start. */
static size_t layout(const hair_ctx_desc *d, hair_ctx *ctx)
{
    size_t at = 0;
    unsigned char *base = (unsigned char *)ctx;
    size_t C = d->max_clusters, S = d->max_strands, K = d->control_points;
    size_t V = d->max_segments + 1;
#define HAIR__CARVE(field, type, count)                                   \
    do {                                                                  \
        at = (at + HAIR__ALIGN - 1) & ~(size_t)(HAIR__ALIGN - 1);         \
        if (ctx) ctx->field = (type *)(void *)(base + at);                \
        at += sizeof(type) * (size_t)(count);                             \
    } while (0)
    at = sizeof(hair_ctx);
    HAIR__CARVE(nodes, hair__node, C);
    HAIR__CARVE(gcs, hair_gc, C);
    HAIR__CARVE(scalp_contours, hair__scalp_contour, C);
    HAIR__CARVE(frames, float, C * ((K - 1) * HAIR__RMF_SUBSTEPS + 1) * HAIR__FRAME_FLOATS);
    HAIR__CARVE(stack, uint32_t, C);
    HAIR__CARVE(frames_todo, uint32_t, C);
    HAIR__CARVE(frames_made, unsigned char, C);
    HAIR__CARVE(bound_slots, uint32_t, C);
    HAIR__CARVE(slot_map, uint32_t, C);
    HAIR__CARVE(bound, hair__bound, C * (K + 1));
    HAIR__CARVE(journal, unsigned char, d->undo_bytes == HAIR_UNDO_DISABLED ? 0 : d->undo_bytes);
    HAIR__CARVE(sample_uv, float, S * 2);
    HAIR__CARVE(sample_root, float, S * 3);
    HAIR__CARVE(sample_xi, float, S);
    HAIR__CARVE(tmp_owner, uint32_t, S);
    HAIR__CARVE(tmp_r, float, S);
    HAIR__CARVE(tmp_theta, float, S);
    HAIR__CARVE(out_sample, uint32_t, S);
    HAIR__CARVE(out_owner, uint32_t, S);
    HAIR__CARVE(out_root, float, S * 3);
    HAIR__CARVE(out_r, float, S);
    HAIR__CARVE(out_cos, float, S);
    HAIR__CARVE(out_sin, float, S);
    HAIR__CARVE(out_theta, float, S);
    HAIR__CARVE(out_eta, float, S);
    HAIR__CARVE(positions, float, S * V * 3);
    HAIR__CARVE(resample, float, V * 16);
    HAIR__CARVE(table_weights, float, (size_t)table_samples((uint32_t)K) * HAIR__TW_ROW);
#undef HAIR__CARVE
    return at;
}

const char *hair_ctx_desc_error(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    return resolve_desc(desc, &d);
}

size_t hair_ctx_size(const hair_ctx_desc *desc)
{
    hair_ctx_desc d;
    if (resolve_desc(desc, &d)) return 0;
    return layout(&d, 0) + HAIR__ALIGN; /* room to align an arbitrary block */
}

hair_result hair_ctx_init(const hair_ctx_desc *desc, void *mem, size_t bytes, hair_ctx **out)
{
    hair_ctx_desc d;
    const char *why;
    size_t need, pad;
    hair_ctx *ctx;
    hair_strand_desc sd;
    if (out) *out = 0;
    if (!out || !mem) return HAIR_E_ARGUMENT;
    why = resolve_desc(desc, &d);
    if (why) return HAIR_E_ARGUMENT;
    need = layout(&d, 0);
    pad = (HAIR__ALIGN - ((uintptr_t)mem & (HAIR__ALIGN - 1))) & (HAIR__ALIGN - 1);
    if (bytes < need + pad) return HAIR_E_MEMORY;
    ctx = (hair_ctx *)(void *)((unsigned char *)mem + pad);
    memset(ctx, 0, sizeof *ctx);
    layout(&d, ctx);
    ctx->magic = HAIR__MAGIC;
    ctx->desc = d;
    ctx->K = d.control_points;
    ctx->journal_bytes = d.undo_bytes == HAIR_UNDO_DISABLED ? 0 : d.undo_bytes;
    ctx->table_samples = table_samples(ctx->K);
    ctx->seed = d.seed;
    hair__rng_seed(&ctx->rng, d.seed);
    memset(ctx->nodes, 0, sizeof(hair__node) * d.max_clusters);
    memset(ctx->frames_made, 0, d.max_clusters);
    hair__tree_reset(ctx);
    hair__scalp_default(ctx);
    hair_strand_desc_init(&sd);
    if (sd.count > d.max_strands) sd.count = d.max_strands;
    if (sd.segments > d.max_segments) sd.segments = d.max_segments;
    ctx->strands = sd;
    ctx->sampled = 0;
    ctx->owned = 0;
    ctx->roots_dirty = 1;
    ctx->owners_dirty = 1;
    hair__strands_resample_weights(ctx);
    hair__gc_table_weights(ctx);
    *out = ctx;
    return HAIR_OK;
}

void hair_ctx_get_desc(const hair_ctx *ctx, hair_ctx_desc *out)
{
    if (ctx && out) *out = ctx->desc;
}

void hair_model_clear(hair_ctx *ctx)
{
    if (!ctx || ctx->update_open || ctx->edit_open) return;
    hair__tree_reset(ctx);
    hair__journal_reset(ctx);
    ctx->owners_dirty = 1;
    ctx->message[0] = '\0';
}

/* ---- model hash: FNV-1a over everything that defines the model --------------- */

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001B3ull;
    }
    return h;
}

uint64_t hair_model_hash(const hair_ctx *ctx)
{
    uint64_t h = 0xCBF29CE484222325ull;
    uint32_t i, K;
    if (!ctx) return 0;
    K = ctx->K;
    h = fnv(h, &ctx->rng, sizeof ctx->rng);
    h = fnv(h, &ctx->seed, sizeof ctx->seed);
    h = fnv(h, &ctx->scalp_cols, sizeof ctx->scalp_cols);
    h = fnv(h, &ctx->scalp_rows, sizeof ctx->scalp_rows);
    h = fnv(h, ctx->scalp_points, sizeof(float) * 3 * ctx->scalp_cols * ctx->scalp_rows);
    h = fnv(h, &ctx->strands, sizeof ctx->strands);
    h = fnv(h, &ctx->first_root, sizeof ctx->first_root);
    for (i = 0; i < ctx->desc.max_clusters; i++) {
        const hair__node *n = &ctx->nodes[i];
        const hair_gc *g = &ctx->gcs[i];
        const hair__scalp_contour *sc = &ctx->scalp_contours[i];
        uint32_t topo[9];
        if (!(n->flags & HAIR__NODE_ALIVE)) continue;
        topo[0] = i; topo[1] = n->parent; topo[2] = n->first_child; topo[3] = n->next_sibling;
        topo[4] = n->prev_sibling; topo[5] = n->depth; topo[6] = n->children; topo[7] = n->temp_binder; topo[8] = n->has_color;
        h = fnv(h, topo, sizeof topo);
        if (n->has_color) h = fnv(h, n->color, sizeof n->color);
        if (n->name[0]) h = fnv(h, n->name, sizeof n->name);
        h = fnv(h, g->points, sizeof(float) * 3 * K);
        h = fnv(h, g->radius, sizeof(float) * K);
        h = fnv(h, g->offsets, sizeof(float) * HAIR__CS * K);
        h = fnv(h, g->scale_n, sizeof(float) * K);
        h = fnv(h, g->scale_b, sizeof(float) * K);
        h = fnv(h, g->twist, sizeof(float) * K);
        h = fnv(h, g->normal0, sizeof g->normal0);
        h = fnv(h, sc->center, sizeof sc->center);
        h = fnv(h, &sc->radius, sizeof sc->radius);
        h = fnv(h, sc->offsets, sizeof sc->offsets);
    }
    return h;
}

void hair_model_get_stats(const hair_ctx *ctx, hair_model_stats *out)
{
    uint32_t i;
    if (!out) return;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    if (!ctx) return;
    for (i = 0; i < ctx->desc.max_clusters; i++) {
        const hair__node *n = &ctx->nodes[i];
        if (!(n->flags & HAIR__NODE_ALIVE)) continue;
        out->clusters++;
        if (n->parent == HAIR__NONE) out->roots++;
        if (n->first_child == HAIR__NONE) {
            out->leaves++;
            if (n->flags & HAIR__NODE_DIRTY) out->dirty_clusters++;
        }
        if (n->depth > out->max_depth) out->max_depth = n->depth;
    }
    out->strands = ctx->strands.count;
    out->owned_strands = ctx->owned;
    out->segments = ctx->strands.segments;
}
