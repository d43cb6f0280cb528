"""libhair: multiresolution hair modeling (Kim & Neumann, SIGGRAPH 2002) from Python.

ctypes bindings of the C library libhair. A hairstyle is a tree of
generalized cylinders (GCs) rooted on a parametric scalp; the strands of the
leaves are regenerated from their GCs and read as a numpy array without a copy.

    import libhair
    model = libhair.Model.example(seed=1)        # the paper's Table 1 load
    root = model.roots[0]
    kids = root.children[0].children[0].subdivide(count=4)
    with root.edit(control_point=7) as edit:     # bind/update: the whole sub-tree follows
        edit.move(0.0, -2.0, 1.0)
    model.update()
    strands = model.strands                       # (10000, 41, 3) float32, read-only, cm

Units: centimetres (y up, head near the origin, facing +z), scalp (u, v) in
[0, 1]^2, radians. Errors raise HairError subclasses carrying the library's
message. The library is found through LIBHAIR_LIBRARY, next to this package,
in the source tree's build/, or on the system library path; its ABI is checked
at import.
"""

from __future__ import annotations

from typing import Tuple

from . import _ffi, trig
from ._ffi import (
    ABI_VERSION,
    CONTOUR_SAMPLES,
    MAX_CHILDREN,
    MAX_CONTROL_POINTS,
    MAX_DEPTH,
    MAX_SCALP_GRID,
    MAX_SEGMENTS,
    MIN_CONTROL_POINTS,
    SAMPLING_AREA,
    SAMPLING_UV,
    UNDO_DISABLED,
)
from .errors import (
    ArgumentError,
    CapacityError,
    HairError,
    HairMemoryError,
    NotFoundError,
    StaleHandleError,
    StateError,
)
# head meshes, collision, rendering passes, preview pictures
from .collider import CPT, CPT_FAR, Collider, ColliderStats
from .image import encode_png, write_png
from .mesh import Mesh, MeshInfo
from .render import LOD, Camera, Light, Raster, Shadow
from .model import STYLES, Cluster, Edit, Model, Scalp
# brush strokes on the hair tree, frizz
from .brush import Brush, BrushState, Frizz
# files: model save/load, exports, imports
from ._ffi import MODEL_FORMAT_VERSION
from .files import (
    FormatError,
    ReferenceStrands,
    export,
    import_strands,
    load_model,
    load_model_into,
    model_file_info,
    save_model,
    strands_file_info,
    write_atomic,
)
from .values import GC, Curl, Frame, ModelConfig, ModelStats, Pick, ScalpContour, StrandInfo, StrandSettings, UndoState
# fit: hair made elsewhere as an editable hair tree
from .fit import FitReport, fit

__version__ = "0.1.0"

__all__ = [
    "fit",
    "FitReport",
    "STYLES",
    "FormatError",
    "ReferenceStrands",
    "export",
    "import_strands",
    "load_model",
    "load_model_into",
    "model_file_info",
    "save_model",
    "strands_file_info",
    "write_atomic",
    "MODEL_FORMAT_VERSION",
    "Model",
    "Cluster",
    "Scalp",
    "Edit",
    "Brush",
    "BrushState",
    "Frizz",
    "Pick",
    "UndoState",
    "GC",
    "ScalpContour",
    "Curl",
    "Frame",
    "StrandInfo",
    "StrandSettings",
    "ModelStats",
    "ModelConfig",
    "HairError",
    "ArgumentError",
    "CapacityError",
    "StaleHandleError",
    "StateError",
    "HairMemoryError",
    "NotFoundError",
    "trig",
    "version",
    "abi_version",
    "library_path",
    "result_str",
    "ABI_VERSION",
    "CONTOUR_SAMPLES",
    "MIN_CONTROL_POINTS",
    "MAX_CONTROL_POINTS",
    "MAX_SEGMENTS",
    "MAX_SCALP_GRID",
    "MAX_DEPTH",
    "MAX_CHILDREN",
    "SAMPLING_UV",
    "SAMPLING_AREA",
    "UNDO_DISABLED",
]

# head meshes, collision, rendering passes, preview pictures
__all__ += [name for name in ("Mesh", "MeshInfo", "Collider", "CPT", "ColliderStats", "CPT_FAR", "Shadow", "Raster", "Camera", "Light",
                              "LOD", "encode_png", "write_png") if name not in __all__]


def version() -> Tuple[int, int, int]:
    """(major, minor, patch) of the libhair.so actually loaded."""
    v = _ffi.lib.hair_version()
    return (v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF


def abi_version() -> int:
    """HAIR_ABI_VERSION of the loaded library (equal to ABI_VERSION, or the import failed)."""
    return int(_ffi.lib.hair_abi_version())


def library_path() -> str:
    """The path libhair.so was loaded from."""
    return _ffi.lib._name


def result_str(code: int) -> str:
    """The library's name for a result code: "HAIR_E_CAPACITY: capacity exceeded"."""
    return _ffi.result_str(code)
