/*
 * The ABI tables (hair.h's "ABI" section): the library's versions, every
 * public struct's size and field offsets asserted at compile time and
 * answered at run time, so that bindings (bindings/python) check their
 * mirror of each struct against the library they load. No paper section.
 */
#include "hair/hair.h"

#include <stddef.h>

/* ---- public struct layouts are fixed (checked again by the bindings) ---- */

#define HAIR__STATIC_ASSERT(name, cond) typedef char hair__assert_##name[(cond) ? 1 : -1]
HAIR__STATIC_ASSERT(ctx_desc_size, sizeof(hair_ctx_desc) == 40);
HAIR__STATIC_ASSERT(ctx_desc_seed, offsetof(hair_ctx_desc, seed) == 24);
HAIR__STATIC_ASSERT(ctx_desc_flags, offsetof(hair_ctx_desc, flags) == 32);
HAIR__STATIC_ASSERT(cluster_size, sizeof(hair_cluster) == 4);
HAIR__STATIC_ASSERT(scalp_contour_size, sizeof(hair_scalp_contour) == 4 * (4 + HAIR_CONTOUR_SAMPLES));
HAIR__STATIC_ASSERT(gc_size, sizeof(hair_gc) == 8 + 4 * (16 * 3 + 16 + 16 * 32 + 16 * 3 + 3));
HAIR__STATIC_ASSERT(gc_points, offsetof(hair_gc, points) == 8);
HAIR__STATIC_ASSERT(gc_normal0, offsetof(hair_gc, normal0) == sizeof(hair_gc) - 12);
HAIR__STATIC_ASSERT(root_desc_size, sizeof(hair_root_desc) == 4 + sizeof(hair_scalp_contour) + 8);
HAIR__STATIC_ASSERT(subdivide_desc_size, sizeof(hair_subdivide_desc) == 20);
HAIR__STATIC_ASSERT(cluster_info_size, sizeof(hair_cluster_info) == 36);
HAIR__STATIC_ASSERT(strand_desc_size, sizeof(hair_strand_desc) == 20);
HAIR__STATIC_ASSERT(strands_view_positions, offsetof(hair_strands_view, positions) == 16);
HAIR__STATIC_ASSERT(strand_info_size, sizeof(hair_strand_info) == 32);
HAIR__STATIC_ASSERT(example_desc_seed, offsetof(hair_example_desc, seed) == 8);
HAIR__STATIC_ASSERT(model_stats_size, sizeof(hair_model_stats) == 36);
HAIR__STATIC_ASSERT(edit_desc_size, sizeof(hair_edit_desc) == 24);
HAIR__STATIC_ASSERT(edit_params_size, sizeof(hair_edit_params) == 32);
HAIR__STATIC_ASSERT(curl_desc_size, sizeof(hair_curl_desc) == 20);
HAIR__STATIC_ASSERT(contour_edit_size, sizeof(hair_contour_edit) == 20);
HAIR__STATIC_ASSERT(undo_state_size, sizeof(hair_undo_state) == 24);
HAIR__STATIC_ASSERT(pick_size, sizeof(hair_pick) == 20);
HAIR__STATIC_ASSERT(frizz_size, sizeof(hair_frizz) == 20);
HAIR__STATIC_ASSERT(brush_desc_frizz, offsetof(hair_brush_desc, frizz) == 32);
HAIR__STATIC_ASSERT(brush_desc_size, sizeof(hair_brush_desc) == 56);
HAIR__STATIC_ASSERT(brush_sample_camera, offsetof(hair_brush_sample, camera) == 56);
HAIR__STATIC_ASSERT(brush_sample_size, sizeof(hair_brush_sample) == (sizeof(void *) == 8 ? 64 : 60));
HAIR__STATIC_ASSERT(brush_state_size, sizeof(hair_brush_state) == 52);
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
HAIR__STATIC_ASSERT(preview_desc_shadow, offsetof(hair_preview_desc, shadow) == 56);
HAIR__STATIC_ASSERT(preview_desc_fill, offsetof(hair_preview_desc, fill) == (sizeof(void *) == 8 ? 120 : 100));
HAIR__STATIC_ASSERT(preview_desc_size, sizeof(hair_preview_desc) == (sizeof(void *) == 8 ? 216 : 184));
HAIR__STATIC_ASSERT(light_size, sizeof(hair_light) == 24 + sizeof(void *));
HAIR__STATIC_ASSERT(preview_light_size, sizeof(hair_preview_light) == 24 + sizeof(void *));
HAIR__STATIC_ASSERT(shade_desc_lights, offsetof(hair_shade_desc, lights) == 48);
HAIR__STATIC_ASSERT(shade_desc_size, sizeof(hair_shade_desc) == (sizeof(void *) == 8 ? 192 : 172));
/* fit (fit*.c, roots.c) */
HAIR__STATIC_ASSERT(strand_root_size, sizeof(hair_strand_root) == 24);
HAIR__STATIC_ASSERT(fit_desc_seed, offsetof(hair_fit_desc, seed) == 40 && sizeof(hair_fit_desc) == 48);
HAIR__STATIC_ASSERT(fit_strand_size, sizeof(hair_fit_strand) == 32);
HAIR__STATIC_ASSERT(fit_cluster_size, sizeof(hair_fit_cluster) == 28);
HAIR__STATIC_ASSERT(fit_report_arrays, offsetof(hair_fit_report, strand_reports) == 104);
/* mesh, cpt, scalp fitting */
HAIR__STATIC_ASSERT(mesh_load_desc_size, sizeof(hair_mesh_load_desc) == 64);
HAIR__STATIC_ASSERT(mesh_info_positions, offsetof(hair_mesh_info, positions) == 56);
HAIR__STATIC_ASSERT(cpt_desc_size, sizeof(hair_cpt_desc) == 48);
HAIR__STATIC_ASSERT(cpt_stats_size, sizeof(hair_cpt_stats) == 64);
HAIR__STATIC_ASSERT(scalp_fit_desc_points, offsetof(hair_scalp_fit_desc, points) == 40);
HAIR__STATIC_ASSERT(density_stroke_desc_size, sizeof(hair_density_stroke_desc) == 20);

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
    case HAIR_STRUCT_FRIZZ: return (uint32_t)sizeof(hair_frizz);
    case HAIR_STRUCT_BRUSH_DESC: return (uint32_t)sizeof(hair_brush_desc);
    case HAIR_STRUCT_BRUSH_SAMPLE: return (uint32_t)sizeof(hair_brush_sample);
    case HAIR_STRUCT_BRUSH_STATE: return (uint32_t)sizeof(hair_brush_state);
    case HAIR_STRUCT_MODEL_FILE_INFO: return (uint32_t)sizeof(hair_model_file_info);
    case HAIR_STRUCT_EXPORT_DESC: return (uint32_t)sizeof(hair_export_desc);
    case HAIR_STRUCT_IMPORT_DESC: return (uint32_t)sizeof(hair_import_desc);
    case HAIR_STRUCT_IMPORT_INFO: return (uint32_t)sizeof(hair_import_info);
    case HAIR_STRUCT_REF_STRANDS: return (uint32_t)sizeof(hair_ref_strands);
    case HAIR_STRUCT_LOD: return (uint32_t)sizeof(hair_lod);
    case HAIR_STRUCT_SHADE_DESC: return (uint32_t)sizeof(hair_shade_desc);
    case HAIR_STRUCT_SHADOW_DESC: return (uint32_t)sizeof(hair_shadow_desc);
    case HAIR_STRUCT_CAMERA: return (uint32_t)sizeof(hair_camera);
    /* mesh, cpt, scalp fitting */
    case HAIR_STRUCT_MESH_LOAD_DESC: return (uint32_t)sizeof(hair_mesh_load_desc);
    case HAIR_STRUCT_MESH_INFO: return (uint32_t)sizeof(hair_mesh_info);
    case HAIR_STRUCT_CPT_DESC: return (uint32_t)sizeof(hair_cpt_desc);
    case HAIR_STRUCT_CPT_STATS: return (uint32_t)sizeof(hair_cpt_stats);
    case HAIR_STRUCT_SCALP_FIT_DESC: return (uint32_t)sizeof(hair_scalp_fit_desc);
    case HAIR_STRUCT_PREVIEW_DESC: return (uint32_t)sizeof(hair_preview_desc);
    case HAIR_STRUCT_STRAND_ROOT: return (uint32_t)sizeof(hair_strand_root);
    case HAIR_STRUCT_FIT_DESC: return (uint32_t)sizeof(hair_fit_desc);
    case HAIR_STRUCT_FIT_STRAND: return (uint32_t)sizeof(hair_fit_strand);
    case HAIR_STRUCT_FIT_CLUSTER: return (uint32_t)sizeof(hair_fit_cluster);
    case HAIR_STRUCT_FIT_REPORT: return (uint32_t)sizeof(hair_fit_report);
    case HAIR_STRUCT_CONTOUR_EDIT: return (uint32_t)sizeof(hair_contour_edit);
    case HAIR_STRUCT_LIGHT: return (uint32_t)sizeof(hair_light);
    case HAIR_STRUCT_PREVIEW_LIGHT: return (uint32_t)sizeof(hair_preview_light);
    case HAIR_STRUCT_DENSITY_STROKE_DESC: return (uint32_t)sizeof(hair_density_stroke_desc);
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
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, flags),
    HAIR__F(HAIR_STRUCT_CTX_DESC, hair_ctx_desc, reserved),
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
    HAIR__F(HAIR_STRUCT_ROOT_DESC, hair_root_desc, flags),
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
    HAIR__F(HAIR_STRUCT_EDIT_DESC, hair_edit_desc, symmetry),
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
    HAIR__F(HAIR_STRUCT_FRIZZ, hair_frizz, struct_size),
    HAIR__F(HAIR_STRUCT_FRIZZ, hair_frizz, amplitude),
    HAIR__F(HAIR_STRUCT_FRIZZ, hair_frizz, frequency),
    HAIR__F(HAIR_STRUCT_FRIZZ, hair_frizz, ramp),
    HAIR__F(HAIR_STRUCT_FRIZZ, hair_frizz, seed),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, struct_size),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, tool),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, depth),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, strength),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, falloff),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, move_root),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, root_stiffness),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, cut_line),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz.struct_size),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz.amplitude),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz.frequency),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz.ramp),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, frizz.seed),
    HAIR__F(HAIR_STRUCT_BRUSH_DESC, hair_brush_desc, symmetry),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, struct_size),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, flags),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, point),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, dir),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, radius),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, pressure),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, drag),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, camera),
    HAIR__F(HAIR_STRUCT_BRUSH_SAMPLE, hair_brush_sample, viewport_height),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, struct_size),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, open),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, tool),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, hit),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, center),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, radius),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, samples),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, clusters),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, stroke_clusters),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, followers),
    HAIR__F(HAIR_STRUCT_BRUSH_STATE, hair_brush_state, unmirrored),
    HAIR__F(HAIR_STRUCT_CONTOUR_EDIT, hair_contour_edit, struct_size),
    HAIR__F(HAIR_STRUCT_CONTOUR_EDIT, hair_contour_edit, translate),
    HAIR__F(HAIR_STRUCT_CONTOUR_EDIT, hair_contour_edit, scale),
    HAIR__F(HAIR_STRUCT_CONTOUR_EDIT, hair_contour_edit, rotate),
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
    HAIR__F(HAIR_STRUCT_LIGHT, hair_light, dir),
    HAIR__F(HAIR_STRUCT_LIGHT, hair_light, color),
    HAIR__F(HAIR_STRUCT_LIGHT, hair_light, transmittance),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, eye),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, ambient),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, diffuse),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, specular),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, shininess),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, base_color),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, light_count),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, lights),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map_width),
    HAIR__F(HAIR_STRUCT_SHADE_DESC, hair_shade_desc, color_map_height),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, struct_size),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, maps),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, width),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, height),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, kappa),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, opacity_per_cm),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, deep),
    HAIR__F(HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc, layer_spacing),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, struct_size),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, eye),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, target),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, up),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, fov_y),
    HAIR__F(HAIR_STRUCT_CAMERA, hair_camera, znear),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, struct_size),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, passes),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, light_dir),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, order_bins),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, background),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, mesh_color),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, mesh_vertex_count),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, shadow),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, shade),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, lod),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, mesh_positions),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, mesh_indices),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, mesh_triangle_count),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, reserved),
    /* fit */
    HAIR__F(HAIR_STRUCT_STRAND_ROOT, hair_strand_root, uv),
    HAIR__F(HAIR_STRUCT_STRAND_ROOT, hair_strand_root, eta),
    HAIR__F(HAIR_STRUCT_STRAND_ROOT, hair_strand_root, r),
    HAIR__F(HAIR_STRUCT_STRAND_ROOT, hair_strand_root, theta),
    HAIR__F(HAIR_STRUCT_STRAND_ROOT, hair_strand_root, owner),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, struct_size),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, control_points),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, segments),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, strands_per_leaf),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, roots),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, children),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, min_depth),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, scalp_grid),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, tolerance),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, max_root_distance),
    HAIR__F(HAIR_STRUCT_FIT_DESC, hair_fit_desc, seed),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, status),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, sample),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, leaf),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, length),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, root_distance),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, mean),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, p95),
    HAIR__F(HAIR_STRUCT_FIT_STRAND, hair_fit_strand, max),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, cluster),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, depth),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, strands),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, mean_length),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, mean),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, p95),
    HAIR__F(HAIR_STRUCT_FIT_CLUSTER, hair_fit_cluster, max),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, struct_size),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, strands),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, fitted),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, left_out),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, clusters),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, roots),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, leaves),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, max_depth),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, owner_mismatches),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, control_points),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, segments),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, tolerance),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, mean_length),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, mean),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, p95),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, max),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, mean_rel),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, p95_rel),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, max_rel),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, root_distance_mean),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, root_distance_max),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, far_roots),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, strand_reports),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, cluster_reports),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, cluster_reports_cap),
    HAIR__F(HAIR_STRUCT_FIT_REPORT, hair_fit_report, cluster_reports_written),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, light_color),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, fill_count),
    HAIR__F(HAIR_STRUCT_PREVIEW_DESC, hair_preview_desc, fill),
    HAIR__F(HAIR_STRUCT_PREVIEW_LIGHT, hair_preview_light, dir),
    HAIR__F(HAIR_STRUCT_PREVIEW_LIGHT, hair_preview_light, color),
    HAIR__F(HAIR_STRUCT_PREVIEW_LIGHT, hair_preview_light, shadow),
    HAIR__F(HAIR_STRUCT_DENSITY_STROKE_DESC, hair_density_stroke_desc, struct_size),
    HAIR__F(HAIR_STRUCT_DENSITY_STROKE_DESC, hair_density_stroke_desc, radius),
    HAIR__F(HAIR_STRUCT_DENSITY_STROKE_DESC, hair_density_stroke_desc, value),
    HAIR__F(HAIR_STRUCT_DENSITY_STROKE_DESC, hair_density_stroke_desc, strength),
    HAIR__F(HAIR_STRUCT_DENSITY_STROKE_DESC, hair_density_stroke_desc, falloff),
    /* mesh, cpt, scalp fitting */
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

