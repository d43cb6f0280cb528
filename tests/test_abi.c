/* The ABI queries bindings use to check their struct layouts. */
#include "test.h"

#include <stddef.h>

static void abi_versions(void)
{
    CHECK(hair_version() == HAIR_VERSION);
    CHECK(hair_abi_version() == HAIR_ABI_VERSION);
    CHECK(strstr(hair_result_str(HAIR_E_CAPACITY), "capacity") != NULL);
    CHECK(strstr(hair_result_str(-999), "unknown") != NULL);
}

static void abi_struct_sizes(void)
{
    CHECK(hair_abi_struct_size(HAIR_STRUCT_CTX_DESC) == sizeof(hair_ctx_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_GC) == sizeof(hair_gc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_SCALP_CONTOUR) == sizeof(hair_scalp_contour));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_ROOT_DESC) == sizeof(hair_root_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_SUBDIVIDE_DESC) == sizeof(hair_subdivide_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_CLUSTER_INFO) == sizeof(hair_cluster_info));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_STRAND_DESC) == sizeof(hair_strand_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_STRANDS_VIEW) == sizeof(hair_strands_view));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_STRAND_INFO) == sizeof(hair_strand_info));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_EXAMPLE_DESC) == sizeof(hair_example_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_MODEL_STATS) == sizeof(hair_model_stats));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_EDIT_DESC) == sizeof(hair_edit_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_EDIT_PARAMS) == sizeof(hair_edit_params));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_CURL_DESC) == sizeof(hair_curl_desc));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_CONTOUR_EDIT) == sizeof(hair_contour_edit));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_LIGHT) == sizeof(hair_light));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_PREVIEW_LIGHT) == sizeof(hair_preview_light));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_UNDO_STATE) == sizeof(hair_undo_state));
    CHECK(hair_abi_struct_size(HAIR_STRUCT_PICK) == sizeof(hair_pick));
    CHECK(hair_abi_struct_size(0) == 0);
    CHECK(hair_abi_struct_size(9999) == 0);
}

static void abi_struct_offsets(void)
{
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_CTX_DESC, "seed") == offsetof(hair_ctx_desc, seed));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_GC, "normal0") == offsetof(hair_gc, normal0));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_GC, "twist") == offsetof(hair_gc, twist));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_ROOT_DESC, "contour.radius") == offsetof(hair_root_desc, contour.radius));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_STRANDS_VIEW, "positions") == offsetof(hair_strands_view, positions));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_STRAND_INFO, "eta") == offsetof(hair_strand_info, eta));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_MODEL_STATS, "dirty_clusters") == offsetof(hair_model_stats, dirty_clusters));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_EDIT_PARAMS, "twist") == offsetof(hair_edit_params, twist));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_PICK, "ray_t") == offsetof(hair_pick, ray_t));
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_GC, "nonsense") == UINT32_MAX);
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_GC, "twis") == UINT32_MAX);
    CHECK(hair_abi_struct_offset(HAIR_STRUCT_GC, NULL) == UINT32_MAX);
    CHECK(hair_abi_struct_offset(0, "seed") == UINT32_MAX);
}

const test_case abi_tests[] = {
    {"abi_versions", abi_versions},
    {"abi_struct_sizes", abi_struct_sizes},
    {"abi_struct_offsets", abi_struct_offsets},
    {NULL, NULL},
};
