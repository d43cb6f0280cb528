"""ctypes declarations of libhair's public header (hair.h), private to the package.

Everything here mirrors ``libhair/include/hair/hair.h`` one to one: the
constants, every public struct as a ``ctypes.Structure`` and every public
function with its ``argtypes``/``restype``. At import the library is loaded and
its ABI is checked against these declarations (:func:`check_abi`): the ABI
version, the size of every struct and the offset of every field. A mismatch is
an ``ImportError`` naming the struct and field, never a silent misread.

The library is searched for, in order:

1. the path in the ``LIBHAIR_LIBRARY`` environment variable (if set, nothing
   else is tried);
2. ``libhair.so`` next to this file (what ``pip install`` puts there);
3. ``../../../build/libhair.so`` relative to this file, i.e. the repository's
   own build, for use from a source checkout;
4. ``ctypes.util.find_library("hair")`` (an installed ``libhair.so``).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
from ctypes import (
    POINTER,
    Structure,
    c_char_p,
    c_float,
    c_int32,
    c_size_t,
    c_uint32,
    c_uint64,
    c_void_p,
)
from typing import Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Type

# The ABI version of hair.h these declarations were written for.
ABI_VERSION = 1

# ---- constants (hair.h "core") ---------------------------------------------

CONTOUR_SAMPLES = 32
MIN_CONTROL_POINTS = 4
MAX_CONTROL_POINTS = 16
MAX_SEGMENTS = 256
MAX_SCALP_GRID = 32
MAX_DEPTH = 32
MAX_CHILDREN = 256
MAX_NAME = 31  # bytes of a cluster name (UTF-8, no control characters)

HAIR_OK = 0
HAIR_E_ARGUMENT = -1
HAIR_E_CAPACITY = -2
HAIR_E_HANDLE = -3
HAIR_E_STATE = -4
HAIR_E_MEMORY = -5
HAIR_E_NOT_FOUND = -6
HAIR_E_FORMAT = -7

RESULT_NAMES = {
    HAIR_OK: "HAIR_OK",
    HAIR_E_ARGUMENT: "HAIR_E_ARGUMENT",
    HAIR_E_CAPACITY: "HAIR_E_CAPACITY",
    HAIR_E_HANDLE: "HAIR_E_HANDLE",
    HAIR_E_STATE: "HAIR_E_STATE",
    HAIR_E_MEMORY: "HAIR_E_MEMORY",
    HAIR_E_NOT_FOUND: "HAIR_E_NOT_FOUND",
    HAIR_E_FORMAT: "HAIR_E_FORMAT",
}

SAMPLING_UV = 0
SAMPLING_AREA = 1

TRIG_SINCOS_MAX_ERROR = 5e-7
TRIG_ACOS_MAX_ERROR = 5e-7
TRIG_ATAN2_MAX_ERROR = 5e-7

HAIR_STRUCT_CTX_DESC = 1
HAIR_STRUCT_GC = 2
HAIR_STRUCT_SCALP_CONTOUR = 3
HAIR_STRUCT_ROOT_DESC = 4
HAIR_STRUCT_SUBDIVIDE_DESC = 5
HAIR_STRUCT_CLUSTER_INFO = 6
HAIR_STRUCT_STRAND_DESC = 7
HAIR_STRUCT_STRANDS_VIEW = 8
HAIR_STRUCT_STRAND_INFO = 9
HAIR_STRUCT_EXAMPLE_DESC = 10
HAIR_STRUCT_MODEL_STATS = 11
HAIR_STRUCT_EDIT_DESC = 12
HAIR_STRUCT_EDIT_PARAMS = 13
HAIR_STRUCT_CURL_DESC = 14
HAIR_STRUCT_UNDO_STATE = 15
HAIR_STRUCT_PICK = 16
HAIR_STRUCT_MODEL_FILE_INFO = 32  # 32..47: io
HAIR_STRUCT_EXPORT_DESC = 33
HAIR_STRUCT_IMPORT_DESC = 34
HAIR_STRUCT_IMPORT_INFO = 35
HAIR_STRUCT_REF_STRANDS = 36
FORMAT_MODEL = 1
FORMAT_HAIR = 2
FORMAT_USDA = 3
FORMAT_TFX = 4
FORMAT_OBJ = 5
UP_Y = 0
UP_Z = 1
MODEL_FORMAT_VERSION = 1

UNDO_DISABLED = 0xFFFFFFFF  # hair_ctx_desc.undo_bytes: no undo journal

UINT32_MAX = 0xFFFFFFFF

_K = MAX_CONTROL_POINTS
_N = CONTOUR_SAMPLES

# ---- structs ------------------------------------------------------------------


class hair_ctx_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("max_clusters", c_uint32),
        ("max_strands", c_uint32),
        ("max_segments", c_uint32),
        ("control_points", c_uint32),
        ("undo_bytes", c_uint32),
        ("seed", c_uint64),
    ]


class hair_model_stats(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("clusters", c_uint32),
        ("roots", c_uint32),
        ("leaves", c_uint32),
        ("max_depth", c_uint32),
        ("strands", c_uint32),
        ("owned_strands", c_uint32),
        ("segments", c_uint32),
        ("dirty_clusters", c_uint32),
    ]


class hair_cluster(Structure):
    _fields_ = [("id", c_uint32)]


class hair_scalp_contour(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("center", c_float * 2),
        ("radius", c_float),
        ("offsets", c_float * _N),
    ]


class hair_gc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("control_points", c_uint32),
        ("points", (c_float * 3) * _K),
        ("radius", c_float * _K),
        ("offsets", (c_float * _N) * _K),
        ("scale_n", c_float * _K),
        ("scale_b", c_float * _K),
        ("twist", c_float * _K),
        ("normal0", c_float * 3),
    ]


class hair_root_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("contour", hair_scalp_contour),
        ("length", c_float),
    ]


class hair_subdivide_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("count", c_uint32),
        ("rho_scalp", c_float),
        ("rho_world", c_float),
        ("relax_iterations", c_uint32),
    ]


class hair_cluster_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("parent", hair_cluster),
        ("first_child", hair_cluster),
        ("next_sibling", hair_cluster),
        ("prev_sibling", hair_cluster),
        ("depth", c_uint32),
        ("children", c_uint32),
        ("first_strand", c_uint32),
        ("strand_count", c_uint32),
    ]


class hair_strand_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("count", c_uint32),
        ("segments", c_uint32),
        ("tip_variation", c_float),
        ("sampling", c_int32),
    ]


class hair_strands_view(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("strand_count", c_uint32),
        ("vertices_per_strand", c_uint32),
        ("reserved", c_uint32),
        ("positions", c_void_p),  # const float *
    ]


class hair_strand_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("sample", c_uint32),
        ("owner", hair_cluster),
        ("root_uv", c_float * 2),
        ("r", c_float),
        ("theta", c_float),
        ("eta", c_float),
    ]


class hair_example_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("seed", c_uint64),
        ("roots", c_uint32),
        ("children", c_uint32),
        ("strands", c_uint32),
        ("segments", c_uint32),
        ("style", c_int32),
    ]


class hair_edit_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("control_point", c_uint32),
        ("falloff", c_float),
        ("whole", c_int32),
        ("move_root", c_int32),
    ]


class hair_edit_params(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("translate", c_float * 3),
        ("scale_n", c_float),
        ("scale_b", c_float),
        ("radius_scale", c_float),
        ("twist", c_float),
    ]


class hair_curl_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("turns", c_float),
        ("phase", c_float),
        ("ramp", c_float),
        ("radius", c_float),
    ]


class hair_undo_state(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("undo_steps", c_uint32),
        ("redo_steps", c_uint32),
        ("bytes_used", c_uint32),
        ("bytes_capacity", c_uint32),
        ("history_lost", c_int32),
    ]


class hair_pick(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("cluster", hair_cluster),
        ("control_point", c_uint32),
        ("distance", c_float),
        ("ray_t", c_float),
    ]


# ---- io (model files; hair.h "io") ----


class hair_model_file_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("version", c_uint32),
        ("control_points", c_uint32),
        ("clusters", c_uint32),
        ("roots", c_uint32),
        ("leaves", c_uint32),
        ("max_depth", c_uint32),
        ("min_max_clusters", c_uint32),
        ("strands", c_uint32),
        ("segments", c_uint32),
        ("seed", c_uint64),
        ("model_hash", c_uint64),
    ]


class hair_export_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("max_strands", c_uint32),
        ("segments", c_uint32),
        ("scale", c_float),
        ("width", c_float),
        ("up_axis", c_int32),
        ("info", c_char_p),
    ]


class hair_import_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("format", c_int32),
        ("scale", c_float),
        ("up_axis", c_int32),
    ]


class hair_import_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("format", c_int32),
        ("version", c_uint32),
        ("strands", c_uint32),
        ("points", c_uint32),
        ("min_points", c_uint32),
        ("max_points", c_uint32),
        ("zero_length_strands", c_uint32),
        ("has_strand_uv", c_int32),
        ("has_colors", c_int32),
        ("box_min", c_float * 3),
        ("box_max", c_float * 3),
    ]


class hair_ref_strands(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("strand_count", c_uint32),
        ("point_count", c_uint32),
        ("strands_cap", c_uint32),
        ("points_cap", c_uint32),
        ("reserved", c_uint32),
        ("positions", c_void_p),
        ("first_point", c_void_p),
        ("strand_uv", c_void_p),
        ("colors", c_void_p),
    ]


# ---- end io ----


# The struct table the ABI check walks: C name -> (HAIR_STRUCT_* id, class).
STRUCTS: Dict[str, Tuple[int, Type[Structure]]] = {
    "hair_ctx_desc": (HAIR_STRUCT_CTX_DESC, hair_ctx_desc),
    "hair_gc": (HAIR_STRUCT_GC, hair_gc),
    "hair_scalp_contour": (HAIR_STRUCT_SCALP_CONTOUR, hair_scalp_contour),
    "hair_root_desc": (HAIR_STRUCT_ROOT_DESC, hair_root_desc),
    "hair_subdivide_desc": (HAIR_STRUCT_SUBDIVIDE_DESC, hair_subdivide_desc),
    "hair_cluster_info": (HAIR_STRUCT_CLUSTER_INFO, hair_cluster_info),
    "hair_strand_desc": (HAIR_STRUCT_STRAND_DESC, hair_strand_desc),
    "hair_strands_view": (HAIR_STRUCT_STRANDS_VIEW, hair_strands_view),
    "hair_strand_info": (HAIR_STRUCT_STRAND_INFO, hair_strand_info),
    "hair_example_desc": (HAIR_STRUCT_EXAMPLE_DESC, hair_example_desc),
    "hair_model_stats": (HAIR_STRUCT_MODEL_STATS, hair_model_stats),
    "hair_edit_desc": (HAIR_STRUCT_EDIT_DESC, hair_edit_desc),
    "hair_edit_params": (HAIR_STRUCT_EDIT_PARAMS, hair_edit_params),
    "hair_curl_desc": (HAIR_STRUCT_CURL_DESC, hair_curl_desc),
    "hair_undo_state": (HAIR_STRUCT_UNDO_STATE, hair_undo_state),
    "hair_pick": (HAIR_STRUCT_PICK, hair_pick),
    "hair_model_file_info": (HAIR_STRUCT_MODEL_FILE_INFO, hair_model_file_info),
    "hair_export_desc": (HAIR_STRUCT_EXPORT_DESC, hair_export_desc),
    "hair_import_desc": (HAIR_STRUCT_IMPORT_DESC, hair_import_desc),
    "hair_import_info": (HAIR_STRUCT_IMPORT_INFO, hair_import_info),
    "hair_ref_strands": (HAIR_STRUCT_REF_STRANDS, hair_ref_strands),
}

# ---- functions --------------------------------------------------------------

_ctx = c_void_p  # hair_ctx * (opaque)
_P = POINTER

# (name, restype, argtypes), in the order of hair.h. Every HAIR_API function
# of the header is here; tests/test_abi.py checks that against the header.
FUNCTIONS: List[Tuple[str, object, Sequence[object]]] = [
    # core
    ("hair_result_str", c_char_p, [c_int32]),
    ("hair_version", c_uint32, []),
    ("hair_abi_version", c_uint32, []),
    ("hair_abi_struct_size", c_uint32, [c_int32]),
    ("hair_abi_struct_offset", c_uint32, [c_int32, c_char_p]),
    ("hair_ctx_desc_init", None, [_P(hair_ctx_desc)]),
    ("hair_ctx_size", c_size_t, [_P(hair_ctx_desc)]),
    ("hair_ctx_desc_error", c_char_p, [_P(hair_ctx_desc)]),
    ("hair_ctx_init", c_int32, [_P(hair_ctx_desc), c_void_p, c_size_t, _P(c_void_p)]),
    ("hair_ctx_get_desc", None, [_ctx, _P(hair_ctx_desc)]),
    ("hair_ctx_message", c_char_p, [_ctx]),
    ("hair_model_clear", None, [_ctx]),
    ("hair_model_hash", c_uint64, [_ctx]),
    ("hair_model_get_stats", None, [_ctx, _P(hair_model_stats)]),
    # trig
    ("hair_sinf", c_float, [c_float]),
    ("hair_cosf", c_float, [c_float]),
    ("hair_sincosf", None, [c_float, _P(c_float), _P(c_float)]),
    ("hair_acosf", c_float, [c_float]),
    ("hair_atan2f", c_float, [c_float, c_float]),
    # scalp
    ("hair_scalp_set_grid", c_int32, [_ctx, c_uint32, c_uint32, _P(c_float)]),
    ("hair_scalp_set_default", c_int32, [_ctx]),
    ("hair_scalp_get_grid", c_int32, [_ctx, _P(c_uint32), _P(c_uint32), _P(c_float), c_uint32]),
    ("hair_scalp_eval", c_int32, [_ctx, c_float, c_float, _P(c_float), _P(c_float)]),
    # tree
    ("hair_scalp_contour_init", None, [_P(hair_scalp_contour)]),
    ("hair_gc_init", None, [_P(hair_gc)]),
    ("hair_root_desc_init", None, [_P(hair_root_desc)]),
    ("hair_cluster_create_root", c_int32, [_ctx, _P(hair_root_desc), _P(hair_cluster)]),
    ("hair_subdivide_desc_init", None, [_P(hair_subdivide_desc)]),
    ("hair_cluster_subdivide", c_int32, [_ctx, hair_cluster, _P(hair_subdivide_desc), _P(hair_cluster), c_uint32]),
    ("hair_cluster_delete", c_int32, [_ctx, hair_cluster]),
    ("hair_cluster_delete_children", c_int32, [_ctx, hair_cluster]),
    ("hair_cluster_valid", c_int32, [_ctx, hair_cluster]),
    ("hair_cluster_get_info", c_int32, [_ctx, hair_cluster, _P(hair_cluster_info)]),
    ("hair_cluster_first_root", hair_cluster, [_ctx]),
    ("hair_cluster_parent", hair_cluster, [_ctx, hair_cluster]),
    ("hair_cluster_first_child", hair_cluster, [_ctx, hair_cluster]),
    ("hair_cluster_next_sibling", hair_cluster, [_ctx, hair_cluster]),
    ("hair_cluster_prev_sibling", hair_cluster, [_ctx, hair_cluster]),
    ("hair_cluster_get_gc", c_int32, [_ctx, hair_cluster, _P(hair_gc)]),
    ("hair_cluster_set_gc", c_int32, [_ctx, hair_cluster, _P(hair_gc)]),
    ("hair_cluster_get_scalp_contour", c_int32, [_ctx, hair_cluster, _P(hair_scalp_contour)]),
    ("hair_cluster_eval", c_int32, [_ctx, hair_cluster, c_float, c_float, c_float, _P(c_float)]),
    ("hair_cluster_eval_frame", c_int32, [_ctx, hair_cluster, c_float, _P(c_float)]),
    ("hair_cluster_closest_point", c_int32, [_ctx, hair_cluster, _P(c_float), _P(c_float), _P(c_float)]),
    # strands
    ("hair_strand_desc_init", None, [_P(hair_strand_desc)]),
    ("hair_strands_configure", c_int32, [_ctx, _P(hair_strand_desc)]),
    ("hair_strands_get_desc", None, [_ctx, _P(hair_strand_desc)]),
    ("hair_strands_invalidate", None, [_ctx]),
    ("hair_update_prepare", c_int32, [_ctx, _P(c_uint32)]),
    ("hair_update_range", c_int32, [_ctx, c_uint32, c_uint32]),
    ("hair_update_finish", c_int32, [_ctx]),
    ("hair_update_pending", c_uint32, [_ctx]),
    ("hair_update", c_int32, [_ctx]),
    ("hair_strands_get_view", None, [_ctx, _P(hair_strands_view)]),
    ("hair_strand_get_info", c_int32, [_ctx, c_uint32, _P(hair_strand_info)]),
    ("hair_strands_find_owner", c_int32, [_ctx, c_float, c_float, _P(hair_cluster), _P(c_float), _P(c_float)]),
    # edit
    ("hair_edit_desc_init", None, [_P(hair_edit_desc)]),
    ("hair_edit_params_init", None, [_P(hair_edit_params)]),
    ("hair_edit_begin", c_int32, [_ctx, hair_cluster, _P(hair_edit_desc)]),
    ("hair_edit_apply", c_int32, [_ctx, _P(hair_edit_params)]),
    ("hair_edit_move", c_int32, [_ctx, c_float, c_float, c_float]),
    ("hair_edit_scale", c_int32, [_ctx, c_float, c_float, c_float]),
    ("hair_edit_twist", c_int32, [_ctx, c_float]),
    ("hair_edit_end", c_int32, [_ctx]),
    ("hair_edit_cancel", c_int32, [_ctx]),
    ("hair_edit_is_open", c_int32, [_ctx]),
    ("hair_cluster_bind", c_int32, [_ctx, hair_cluster, _P(c_float), _P(c_float), _P(c_float), _P(c_float)]),
    ("hair_curl_desc_init", None, [_P(hair_curl_desc)]),
    ("hair_cluster_curl", c_int32, [_ctx, hair_cluster, _P(hair_curl_desc)]),
    ("hair_cluster_bind_temporary", c_int32, [_ctx, hair_cluster, _P(hair_cluster), c_uint32]),
    ("hair_cluster_release_temporary", c_int32, [_ctx, hair_cluster]),
    ("hair_cluster_temporary_binder", hair_cluster, [_ctx, hair_cluster]),
    ("hair_cluster_paste", c_int32, [_ctx, hair_cluster, _P(hair_cluster), c_uint32]),
    # undo
    ("hair_undo", c_int32, [_ctx]),
    ("hair_redo", c_int32, [_ctx]),
    ("hair_undo_get_state", None, [_ctx, _P(hair_undo_state)]),
    ("hair_undo_clear", None, [_ctx]),
    # select
    ("hair_select_ray", c_int32, [_ctx, _P(c_float), _P(c_float), c_float, c_uint32, _P(hair_pick)]),
    ("hair_select_sphere", c_int32, [_ctx, _P(c_float), c_float, c_uint32, _P(hair_cluster), c_uint32, _P(c_uint32)]),
    ("hair_select_rect", c_int32, [_ctx, c_float, c_float, c_float, c_float, c_uint32, _P(hair_cluster), c_uint32, _P(c_uint32)]),
    ("hair_select_lasso", c_int32, [_ctx, _P(c_float), c_uint32, c_uint32, _P(hair_cluster), c_uint32, _P(c_uint32)]),
    ("hair_cluster_visible", c_int32, [_ctx, hair_cluster, c_uint32]),
    # example
    ("hair_example_desc_init", None, [_P(hair_example_desc)]),
    ("hair_example_build", c_int32, [_ctx, _P(hair_example_desc)]),
    ("hair_style_name", c_char_p, [c_int32]),
    ("hair_style_from_name", c_int32, [c_char_p]),
    # io: model files
    ("hair_model_file_info_init", None, [_P(hair_model_file_info)]),
    ("hair_model_save_size", c_size_t, [_ctx]),
    ("hair_model_save", c_int32, [_ctx, c_void_p, c_size_t, _P(c_size_t)]),
    ("hair_model_probe", c_int32, [c_void_p, c_size_t, _P(hair_model_file_info), c_char_p, c_size_t]),
    ("hair_model_load", c_int32, [_ctx, c_void_p, c_size_t]),
    # io: exports
    ("hair_format_name", c_char_p, [c_int32]),
    ("hair_export_desc_init", None, [_P(hair_export_desc)]),
    ("hair_export", c_int32, [_ctx, c_int32, _P(hair_export_desc), c_void_p, c_size_t, _P(c_size_t)]),
    # io: imports
    ("hair_import_desc_init", None, [_P(hair_import_desc)]),
    ("hair_import_info_init", None, [_P(hair_import_info)]),
    ("hair_ref_strands_init", None, [_P(hair_ref_strands)]),
    ("hair_import_detect", c_int32, [c_void_p, c_size_t]),
    ("hair_import_probe", c_int32, [c_void_p, c_size_t, _P(hair_import_desc), _P(hair_import_info), c_char_p, c_size_t]),
    ("hair_import", c_int32, [c_void_p, c_size_t, _P(hair_import_desc), _P(hair_ref_strands), _P(hair_import_info), c_char_p, c_size_t]),
]

# Fallible functions that take a non-const context and so leave a message in
# it (hair_ctx_message) when they fail. The others (queries on a const
# context, hair_update_range) return a bare code; the bindings word the
# message themselves.
WRITES_MESSAGE = frozenset(
    {
        "hair_scalp_set_grid",
        "hair_scalp_set_default",
        "hair_cluster_create_root",
        "hair_cluster_subdivide",
        "hair_cluster_delete",
        "hair_cluster_delete_children",
        "hair_cluster_set_gc",
        "hair_strands_configure",
        "hair_update_prepare",
        "hair_update_finish",
        "hair_update",
        "hair_example_build",
        "hair_edit_begin",
        "hair_edit_apply",
        "hair_edit_move",
        "hair_edit_scale",
        "hair_edit_twist",
        "hair_edit_end",
        "hair_edit_cancel",
        "hair_cluster_curl",
        "hair_cluster_bind_temporary",
        "hair_cluster_release_temporary",
        "hair_cluster_paste",
        "hair_undo",
        "hair_redo",
        "hair_model_save",
        "hair_model_load",
        "hair_export",
    }
)

# ---- mesh, cpt, scalp fitting, render (hair.h "mesh", "cpt", "scalp fitting", "render") ----
# One block: constants, structs, their STRUCTS rows, functions and the calls
# that leave a message (in the context, or in the mesh / transform itself).

HAIR_STRUCT_LOD = 17
HAIR_STRUCT_SHADE_DESC = 18
HAIR_STRUCT_SHADOW_DESC = 19
HAIR_STRUCT_CAMERA = 20
HAIR_STRUCT_MESH_LOAD_DESC = 40  # 40..49: mesh, cpt, scalp fitting
HAIR_STRUCT_MESH_INFO = 41
HAIR_STRUCT_CPT_DESC = 42
HAIR_STRUCT_CPT_STATS = 43
HAIR_STRUCT_SCALP_FIT_DESC = 44

MESH_MAX_VERTICES = 1 << 24
MESH_MAX_TRIANGLES = 1 << 25
MESH_Y_UP = 0
MESH_Y_UP_FACE_NEG_Z = 1
MESH_Z_UP = 2
MESH_MATRIX = 3
MESH_DROP_DEGENERATE = 1
MESH_NO_WELD = 2
DEFAULT_HEAD_MAX_VERTICES = 20000
DEFAULT_HEAD_MAX_TRIANGLES = 40000
CPT_FAR = 1e30
CPT_MAX_NODES = 1 << 28
COLLIDE_STRANDS = 1
COLLIDE_SKELETONS = 2
CPT_TOLERANCE = 0.05
TRIG_EXP_MAX_ERROR = 1e-5


class hair_mesh_load_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("orientation", c_int32),
        ("scale", c_float),
        ("translate", c_float * 3),
        ("matrix", c_float * 9),
        ("flags", c_uint32),
    ]


class hair_mesh_info(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("vertex_count", c_uint32),
        ("triangle_count", c_uint32),
        ("boundary_edges", c_uint32),
        ("nonmanifold_edges", c_uint32),
        ("inconsistent_edges", c_uint32),
        ("welded_vertices", c_uint32),
        ("dropped_triangles", c_uint32),
        ("bounds_min", c_float * 3),
        ("bounds_max", c_float * 3),
        ("positions", c_void_p),  # const float *
        ("normals", c_void_p),  # const float *
        ("indices", c_void_p),  # const uint32_t *
    ]


class hair_cpt_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("nx", c_uint32),
        ("ny", c_uint32),
        ("nz", c_uint32),
        ("bounds_min", c_float * 3),
        ("bounds_max", c_float * 3),
        ("padding", c_float),
        ("band", c_float),
    ]


class hair_cpt_stats(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("nx", c_uint32),
        ("ny", c_uint32),
        ("nz", c_uint32),
        ("band_nodes", c_uint32),
        ("rim_nodes", c_uint32),
        ("inside_nodes", c_uint32),
        ("bounds_min", c_float * 3),
        ("bounds_max", c_float * 3),
        ("voxel", c_float * 3),
    ]


class hair_scalp_fit_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("cols", c_uint32),
        ("rows", c_uint32),
        ("center", c_float * 3),
        ("front", c_float),
        ("back", c_float),
        ("side", c_float),
        ("offset", c_float),
        ("points", c_void_p),  # const float *, optional
    ]


class hair_lod(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("max_strands", c_uint32),
        ("segment_step", c_uint32),
        ("alpha", c_float),
    ]


class hair_shade_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("eye", c_float * 3),
        ("light_dir", c_float * 3),
        ("light_color", c_float * 3),
        ("ambient", c_float),
        ("diffuse", c_float),
        ("specular", c_float),
        ("shininess", c_uint32),
        ("base_color", c_float * 3),
        ("color_map", c_void_p),  # const float *, optional
        ("color_map_width", c_uint32),
        ("color_map_height", c_uint32),
    ]


class hair_shadow_desc(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("maps", c_uint32),
        ("width", c_uint32),
        ("height", c_uint32),
        ("kappa", c_float),
        ("vertex_opacity", c_float),
        ("deep", c_int32),
        ("layer_spacing", c_float),
    ]


class hair_camera(Structure):
    _fields_ = [
        ("struct_size", c_uint32),
        ("eye", c_float * 3),
        ("target", c_float * 3),
        ("up", c_float * 3),
        ("fov_y", c_float),
        ("znear", c_float),
    ]


STRUCTS.update(
    {
        "hair_lod": (HAIR_STRUCT_LOD, hair_lod),
        "hair_shade_desc": (HAIR_STRUCT_SHADE_DESC, hair_shade_desc),
        "hair_shadow_desc": (HAIR_STRUCT_SHADOW_DESC, hair_shadow_desc),
        "hair_camera": (HAIR_STRUCT_CAMERA, hair_camera),
        "hair_mesh_load_desc": (HAIR_STRUCT_MESH_LOAD_DESC, hair_mesh_load_desc),
        "hair_mesh_info": (HAIR_STRUCT_MESH_INFO, hair_mesh_info),
        "hair_cpt_desc": (HAIR_STRUCT_CPT_DESC, hair_cpt_desc),
        "hair_cpt_stats": (HAIR_STRUCT_CPT_STATS, hair_cpt_stats),
        "hair_scalp_fit_desc": (HAIR_STRUCT_SCALP_FIT_DESC, hair_scalp_fit_desc),
    }
)

# int32_t (*hair_progress_fn)(void *user, float fraction): nonzero cancels
hair_progress_fn = ctypes.CFUNCTYPE(c_int32, c_void_p, c_float)

_obj = c_void_p  # hair_mesh *, hair_cpt *, hair_shadow *, hair_raster * (opaque)

FUNCTIONS += [
    # mesh
    ("hair_mesh_load_desc_init", None, [_P(hair_mesh_load_desc)]),
    ("hair_mesh_size", c_size_t, [c_uint32, c_uint32]),
    ("hair_mesh_init", c_int32, [c_void_p, c_size_t, c_uint32, c_uint32, _P(c_void_p)]),
    ("hair_mesh_set", c_int32, [_obj, _P(c_float), c_uint32, _P(c_uint32), c_uint32, _P(hair_mesh_load_desc)]),
    ("hair_mesh_obj_counts", c_int32, [c_void_p, c_size_t, _P(c_uint32), _P(c_uint32)]),
    ("hair_mesh_parse_obj", c_int32, [_obj, c_void_p, c_size_t, _P(hair_mesh_load_desc)]),
    ("hair_mesh_build_default_head", c_int32, [_obj, _P(hair_mesh_load_desc)]),
    ("hair_mesh_get_info", None, [_obj, _P(hair_mesh_info)]),
    ("hair_mesh_message", c_char_p, [_obj]),
    ("hair_mesh_closest_point", c_int32, [_obj, _P(c_float), _P(c_float), _P(c_float), _P(c_float)]),
    ("hair_mesh_raycast", c_int32, [_obj, _P(c_float), _P(c_float), _P(c_float), _P(c_float)]),
    # cpt
    ("hair_cpt_desc_init", None, [_P(hair_cpt_desc)]),
    ("hair_cpt_desc_error", c_char_p, [_P(hair_cpt_desc)]),
    ("hair_cpt_size", c_size_t, [_P(hair_cpt_desc)]),
    ("hair_cpt_init", c_int32, [_P(hair_cpt_desc), c_void_p, c_size_t, _P(c_void_p)]),
    ("hair_cpt_build", c_int32, [_obj, _obj, hair_progress_fn, c_void_p]),
    ("hair_cpt_query", c_int32, [_obj, _P(c_float), _P(c_float), _P(c_float)]),
    ("hair_cpt_query_points", c_int32, [_obj, _P(c_float), c_uint32, c_uint32, _P(c_float), _P(c_float), _P(c_uint32)]),
    ("hair_cpt_push_out", c_uint32, [_obj, _P(c_float), c_uint32, c_uint32]),
    ("hair_cpt_get_stats", None, [_obj, _P(hair_cpt_stats)]),
    ("hair_cpt_message", c_char_p, [_obj]),
    ("hair_collision_set", c_int32, [_ctx, _obj, c_uint32]),
    # scalp fitting
    ("hair_scalp_fit_desc_init", None, [_P(hair_scalp_fit_desc)]),
    ("hair_scalp_fit", c_int32, [_ctx, _obj, _P(hair_scalp_fit_desc)]),
    # render
    ("hair_cluster_set_name", c_int32, [_ctx, hair_cluster, c_char_p]),
    ("hair_cluster_get_name", c_int32, [_ctx, hair_cluster, c_char_p, c_uint32]),
    ("hair_cluster_set_color", c_int32, [_ctx, hair_cluster, _P(c_float)]),
    ("hair_cluster_get_color", c_int32, [_ctx, hair_cluster, _P(c_float)]),
    ("hair_strands_serial", c_uint32, [_ctx]),
    ("hair_expf_neg", c_float, [c_float]),
    ("hair_lod_init", None, [_P(hair_lod)]),
    ("hair_shade_desc_init", None, [_P(hair_shade_desc)]),
    ("hair_shade", c_int32, [_ctx, _P(hair_shade_desc), _P(c_float), _P(c_float), c_uint32]),
    ("hair_shadow_desc_init", None, [_P(hair_shadow_desc)]),
    ("hair_shadow_desc_error", c_char_p, [_P(hair_shadow_desc)]),
    ("hair_shadow_size", c_size_t, [_P(hair_shadow_desc)]),
    ("hair_shadow_init", c_int32, [_P(hair_shadow_desc), c_void_p, c_size_t, _P(c_void_p)]),
    ("hair_shadow_build", c_int32, [_obj, _ctx, _P(c_float)]),
    ("hair_shadow_opacity", c_float, [_obj, _P(c_float)]),
    ("hair_shadow_transmittance", c_int32, [_obj, _ctx, _P(c_float), c_uint32]),
    ("hair_order_scratch_size", c_size_t, [c_uint32]),
    ("hair_order_segments", c_int32,
     [_ctx, _P(c_float), _P(c_float), c_uint32, _P(hair_lod), _P(c_uint32), c_uint32, _P(c_uint32), c_void_p, c_size_t]),
    ("hair_camera_init", None, [_P(hair_camera)]),
    ("hair_raster_size", c_size_t, [c_uint32, c_uint32]),
    ("hair_raster_init", c_int32, [c_void_p, c_size_t, c_uint32, c_uint32, _P(c_void_p)]),
    ("hair_raster_clear", None, [_obj, _P(c_float)]),
    ("hair_raster_triangles", c_int32,
     [_obj, _P(hair_camera), _P(c_float), c_uint32, _P(c_uint32), c_uint32, _P(c_float), _P(c_float)]),
    ("hair_raster_strands", c_int32, [_obj, _P(hair_camera), _ctx, _P(c_float), c_uint32, _P(c_uint32), c_uint32, _P(hair_lod)]),
    ("hair_raster_message", c_char_p, [_obj]),
    ("hair_shadow_message", c_char_p, [_obj]),
    ("hair_raster_pixels", c_void_p, [_obj]),  # const float *
]

WRITES_MESSAGE = WRITES_MESSAGE | frozenset({"hair_collision_set", "hair_scalp_fit", "hair_cluster_set_color",
                                           "hair_cluster_set_name"})
# Calls that leave their message in the mesh (hair_mesh_message) or in the
# transform (hair_cpt_message) instead of a context.
WRITES_MESH_MESSAGE = frozenset({"hair_mesh_set", "hair_mesh_parse_obj", "hair_mesh_build_default_head"})
WRITES_CPT_MESSAGE = frozenset({"hair_cpt_build"})

# ---- end mesh, cpt, scalp fitting, render ----

# ---- loading -------------------------------------------------------------------


def library_candidates(environ: Optional[Mapping[str, str]] = None) -> List[str]:
    """The paths tried to load libhair, in order (see the module docstring)."""
    environ = os.environ if environ is None else environ
    explicit = environ.get("LIBHAIR_LIBRARY")
    if explicit:
        return [explicit]
    here = os.path.dirname(os.path.abspath(__file__))
    names = [
        os.path.join(here, "libhair.so"),
        os.path.normpath(os.path.join(here, "..", "..", "..", "build", "libhair.so")),
    ]
    found = ctypes.util.find_library("hair")
    if found:
        names.append(found)
    return names


def load_library(environ: Optional[Mapping[str, str]] = None) -> ctypes.CDLL:
    """Loads libhair (first candidate that exists and loads) and declares its functions."""
    tried = []
    candidates = library_candidates(environ)
    explicit = bool((os.environ if environ is None else environ).get("LIBHAIR_LIBRARY"))
    for path in candidates:
        # find_library gives a bare soname; the others must exist as files
        if os.sep in path and not os.path.exists(path):
            tried.append(f"{path} (no such file)")
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as e:
            tried.append(f"{path} ({e})")
            continue
        declare(lib, path)
        return lib
    where = "LIBHAIR_LIBRARY" if explicit else "the package folder, the source tree's build/ and the system library path"
    raise ImportError(
        "libhair: cannot load libhair.so from " + where + "; tried: " + "; ".join(tried or ["nothing"])
        + ". Build it with `make lib` or set LIBHAIR_LIBRARY to its path."
    )


def declare(lib: ctypes.CDLL, path: str = "libhair") -> None:
    """Sets argtypes/restype of every function; ImportError if one is missing."""
    missing = []
    for name, restype, argtypes in FUNCTIONS:
        try:
            fn = getattr(lib, name)
        except AttributeError:
            missing.append(name)
            continue
        fn.restype = restype
        fn.argtypes = list(argtypes)
    if missing:
        raise ImportError(f"libhair: {path} lacks {', '.join(missing)}: it is older than these bindings")


# ---- ABI check -------------------------------------------------------------------


def struct_fields(cls: Type[Structure], prefix: str = "") -> Iterable[Tuple[str, int, bool]]:
    """(dotted name, offset, nested) of every field of cls, nested structs included."""
    for name, ftype, *_ in cls._fields_:
        offset = getattr(cls, name).offset
        yield prefix + name, offset, bool(prefix)
        if isinstance(ftype, type) and issubclass(ftype, Structure):
            for sub, sub_offset, _nested in struct_fields(ftype, prefix + name + "."):
                yield sub, offset + sub_offset, True


def abi_mismatches(
    lib: ctypes.CDLL,
    structs: Optional[Mapping[str, Tuple[int, Type[Structure]]]] = None,
    abi_version: int = ABI_VERSION,
) -> List[str]:
    """Every difference between the declarations and the loaded library, as text.

    Checks the ABI version, each struct's size (hair_abi_struct_size) and each
    field's offset (hair_abi_struct_offset). A top-level field the library does
    not know is a mismatch; a nested field ("contour.center") is checked where
    the library reports it (nested structs are checked on their own as well).
    """
    structs = STRUCTS if structs is None else structs
    problems = []
    lib_abi = lib.hair_abi_version()
    if lib_abi != abi_version:
        problems.append(f"ABI version: the library has {lib_abi}, the bindings were written for {abi_version}")
    for cname, (sid, cls) in structs.items():
        size = lib.hair_abi_struct_size(sid)
        if size != ctypes.sizeof(cls):
            problems.append(f"struct {cname}: size {ctypes.sizeof(cls)} in the bindings, {size} in the library")
        for field, offset, nested in struct_fields(cls):
            lib_offset = lib.hair_abi_struct_offset(sid, field.encode())
            if lib_offset == UINT32_MAX:
                if not nested:
                    problems.append(f"struct {cname}: field {field} is unknown to the library")
            elif lib_offset != offset:
                problems.append(f"struct {cname}: field {field} at offset {offset} in the bindings, {lib_offset} in the library")
    return problems


def check_abi(
    lib: ctypes.CDLL,
    structs: Optional[Mapping[str, Tuple[int, Type[Structure]]]] = None,
    abi_version: int = ABI_VERSION,
) -> None:
    """Raises ImportError naming every struct and field that does not match the library."""
    problems = abi_mismatches(lib, structs, abi_version)
    if problems:
        raise ImportError(
            "libhair: the loaded libhair.so does not match these bindings (rebuild one or the other): "
            + "; ".join(problems)
        )


lib = load_library()
check_abi(lib)

# "hair_update" -> the function object, for code that wants the raw calls.
functions = {name: getattr(lib, name) for name, _r, _a in FUNCTIONS}


def result_str(code: int) -> str:
    """hair_result_str: "HAIR_E_CAPACITY: capacity exceeded"."""
    return lib.hair_result_str(code).decode("utf-8", "replace")
