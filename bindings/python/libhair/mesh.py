"""Head meshes (paper §5.4): the built-in head, Wavefront OBJ files, arrays.

A :class:`Mesh` owns the memory its hair_mesh lives in (``hair_mesh_size``
bytes, a ctypes buffer). It is built once by one of the constructors and
never changes afterwards, so it can be read from any number of threads, and
its ``positions``, ``normals`` and ``indices`` are read-only numpy views of
that memory (no copy) which keep it alive by themselves.

    head = libhair.Mesh.default_head()                     # ~28k triangles, watertight
    scan = libhair.Mesh.from_obj("head.obj", scale=100.0, orientation="z_up")
    scan.positions.shape, scan.indices.shape, scan.info.boundary_edges

A failed load raises the HairError subclass of its code with the mesh's own
message (hair_mesh_message: the line, field or triangle at fault).

Units: centimetres, y up, facing +z once the load transform is applied.
"""

from __future__ import annotations

import ctypes
import os
from ctypes import byref, c_float, c_uint32, c_void_p
from dataclasses import dataclass
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, CapacityError, HairError, error_for
from .values import as_array, as_float

__all__ = ["Mesh", "MeshInfo", "ORIENTATIONS"]

# hair_mesh_load_desc.orientation by name
ORIENTATIONS = {
    "y_up": _ffi.MESH_Y_UP,  # y up, facing +z: unchanged
    "y_up_face_neg_z": _ffi.MESH_Y_UP_FACE_NEG_Z,  # y up, facing -z: turned 180 degrees about y
    "z_up": _ffi.MESH_Z_UP,  # z up, facing -y (Blender): y <- z, z <- -y
}

_FP = ctypes.POINTER(c_float)
_UP = ctypes.POINTER(c_uint32)


@dataclass(frozen=True)
class MeshInfo:
    """Counts, edge checks and bounds of a mesh (hair_mesh_get_info)."""

    vertex_count: int
    triangle_count: int
    boundary_edges: int  # edges with one triangle: 0 for a closed mesh
    nonmanifold_edges: int  # edges with three or more triangles
    inconsistent_edges: int  # edges whose two triangles disagree on orientation
    welded_vertices: int  # vertices merged into an equal earlier one
    dropped_triangles: int  # degenerate triangles skipped (drop_degenerate)
    bounds_min: Tuple[float, float, float]  # cm
    bounds_max: Tuple[float, float, float]

    @property
    def closed(self) -> bool:
        """True for a watertight mesh: every edge shared by exactly two triangles."""
        return self.boundary_edges == 0 and self.nonmanifold_edges == 0


def load_desc(
    scale: float = 1.0,
    orientation: Union[str, int] = "y_up",
    translate: Sequence[float] = (0.0, 0.0, 0.0),
    matrix: Any = None,
    drop_degenerate: bool = False,
    weld: bool = True,
) -> _ffi.hair_mesh_load_desc:
    """A hair_mesh_load_desc from keyword values; ArgumentError naming a bad one.

    orientation: "y_up" (as is), "y_up_face_neg_z", "z_up" (Blender), or a
    MESH_* constant; matrix: a 3x3 (row-major) applied instead of an
    orientation; scale: source units to cm, (0, 1e6], applied after the
    orientation; translate: cm, added last.
    """
    d = _ffi.hair_mesh_load_desc()
    lib.hair_mesh_load_desc_init(byref(d))
    if matrix is not None:
        if orientation not in ("y_up", _ffi.MESH_Y_UP, _ffi.MESH_MATRIX, "matrix"):
            raise ArgumentError(f"orientation = {orientation!r} and a matrix exclude each other")
        m = as_array("matrix", matrix, (3, 3), finite=True)
        d.orientation = _ffi.MESH_MATRIX
        for i, x in enumerate(m.reshape(9).tolist()):
            d.matrix[i] = x
    elif isinstance(orientation, str):
        if orientation not in ORIENTATIONS:
            raise ArgumentError(f"orientation = {orientation!r} must be one of {', '.join(sorted(ORIENTATIONS))}")
        d.orientation = ORIENTATIONS[orientation]
    else:
        if orientation not in ORIENTATIONS.values():
            raise ArgumentError(f"orientation = {orientation!r} must be one of {', '.join(sorted(ORIENTATIONS))} (or give a matrix)")
        d.orientation = int(orientation)
    d.scale = as_float("scale", scale, finite=True)
    if not 0 < d.scale <= 1e6:
        raise ArgumentError(f"scale = {scale!r} must be in (0, 1e6]")
    t = as_array("translate", translate, (3,), finite=True)
    d.translate[0], d.translate[1], d.translate[2] = (float(x) for x in t)
    d.flags = (_ffi.MESH_DROP_DEGENERATE if drop_degenerate else 0) | (0 if weld else _ffi.MESH_NO_WELD)
    return d


def _read_source(source: Union[str, "os.PathLike[str]", bytes, bytearray, memoryview]) -> Tuple[bytes, str]:
    """(bytes, name for messages) of a path or of the bytes themselves."""
    if isinstance(source, (bytes, bytearray, memoryview)):
        return bytes(source), "<bytes>"
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        with open(path, "rb") as f:
            return f.read(), path
    raise ArgumentError(f"source must be a path or bytes, got {type(source).__name__}")


class Mesh:
    """A triangle mesh in memory it owns: positions (cm), normals, triangles.

    Make one with :meth:`default_head`, :meth:`from_obj` or
    :meth:`from_arrays`; it does not change afterwards. Vertices with equal
    positions are welded (unless weld=False), so ``vertex_count`` may be
    below the source's.
    """

    def __init__(self, max_vertices: int, max_triangles: int):
        """An empty mesh of these capacities; the constructors below fill one."""
        for name, value, hi in (("max_vertices", max_vertices, _ffi.MESH_MAX_VERTICES),
                                ("max_triangles", max_triangles, _ffi.MESH_MAX_TRIANGLES)):
            if not isinstance(value, int) or isinstance(value, bool):
                raise ArgumentError(f"{name} must be an integer, got {type(value).__name__}")
            if value > hi:
                raise CapacityError(f"Mesh: {name} = {value} exceeds the library's limit of {hi}", function="hair_mesh_size")
        size = lib.hair_mesh_size(max(max_vertices, 0), max(max_triangles, 0))
        if size == 0:
            raise ArgumentError(
                f"Mesh: capacities {max_vertices} vertices, {max_triangles} triangles must be at least 3 and 1",
                function="hair_mesh_size",
            )
        buf = ctypes.create_string_buffer(size)
        mesh = c_void_p()
        rc = lib.hair_mesh_init(max_vertices, max_triangles, buf, size, byref(mesh))
        if rc:
            raise error_for(rc, f"hair_mesh_init: {_ffi.result_str(rc)}", "hair_mesh_init")
        self._buf = buf
        self._base = ctypes.addressof(buf)
        self._size = size
        self._bytes = memoryview(buf).cast("B").toreadonly()
        self._mesh = mesh
        self.max_vertices = max_vertices
        self.max_triangles = max_triangles

    # ---- construction -----------------------------------------------------------

    def _check(self, rc: int, fn: str) -> None:
        if rc:
            raise error_for(rc, self.message or f"{fn}: {_ffi.result_str(rc)}", fn)

    @classmethod
    def default_head(
        cls,
        scale: float = 1.0,
        orientation: Union[str, int] = "y_up",
        translate: Sequence[float] = (0.0, 0.0, 0.0),
        matrix: Any = None,
    ) -> "Mesh":
        """The built-in procedural head (hair_mesh_build_default_head).

        A smooth union of ellipsoids polygonised by marching cubes: watertight,
        about 28k triangles, deterministic, y up, facing +z, in cm, its cranium
        near the default scalp's 9 cm sphere, the neck cut flat at y = -21 cm.
        The keywords transform it as for from_obj.
        """
        d = load_desc(scale, orientation, translate, matrix)
        mesh = cls(_ffi.DEFAULT_HEAD_MAX_VERTICES, _ffi.DEFAULT_HEAD_MAX_TRIANGLES)
        mesh._check(lib.hair_mesh_build_default_head(mesh._mesh, byref(d)), "hair_mesh_build_default_head")
        return mesh

    @classmethod
    def from_obj(
        cls,
        source: Union[str, "os.PathLike[str]", bytes, bytearray, memoryview],
        scale: float = 1.0,
        orientation: Union[str, int] = "y_up",
        translate: Sequence[float] = (0.0, 0.0, 0.0),
        matrix: Any = None,
        drop_degenerate: bool = False,
        weld: bool = True,
    ) -> "Mesh":
        """A mesh from a Wavefront OBJ: a path, or the file's bytes.

        v, f (v, v/t, v//n, v/t/n corners, negative indices; polygons fanned
        into triangles) are read, vt and vn checked, the rest ignored. The
        load transform: orientation ("y_up", "y_up_face_neg_z", "z_up") or a
        3x3 matrix, then scale (source units to cm), then translate (cm).
        drop_degenerate skips zero-area triangles instead of failing.
        Raises ArgumentError / CapacityError with the parser's message
        ("hair_mesh_parse_obj: line 12: vertex index out of range").
        """
        d = load_desc(scale, orientation, translate, matrix, drop_degenerate, weld)
        data, name = _read_source(source)
        nv, nt = c_uint32(), c_uint32()
        rc = lib.hair_mesh_obj_counts(data, len(data), byref(nv), byref(nt))
        if rc:
            raise error_for(rc, f"hair_mesh_obj_counts: {name}: {_ffi.result_str(rc)}", "hair_mesh_obj_counts")
        for what, n, hi in (("vertices", nv.value, _ffi.MESH_MAX_VERTICES), ("triangles", nt.value, _ffi.MESH_MAX_TRIANGLES)):
            if n > hi:
                raise CapacityError(f"hair_mesh_obj_counts: {name}: {n} {what} exceed the library's limit of {hi}",
                                    function="hair_mesh_obj_counts")
        # at least the smallest mesh, so that an empty file gets the parser's message
        mesh = cls(max(nv.value, 3), max(nt.value, 1))
        rc = lib.hair_mesh_parse_obj(mesh._mesh, data, len(data), byref(d))
        if rc:
            raise error_for(rc, (f"{name}: " if name != "<bytes>" else "") + mesh.message, "hair_mesh_parse_obj")
        return mesh

    @classmethod
    def from_arrays(
        cls,
        positions: Any,
        indices: Any,
        scale: float = 1.0,
        orientation: Union[str, int] = "y_up",
        translate: Sequence[float] = (0.0, 0.0, 0.0),
        matrix: Any = None,
        drop_degenerate: bool = False,
        weld: bool = True,
    ) -> "Mesh":
        """A mesh from (V, 3) positions and (T, 3) vertex indices (hair_mesh_set).

        Triangles counter-clockwise seen from outside. The keywords as for
        from_obj. Raises ArgumentError naming the vertex or triangle at fault.
        """
        d = load_desc(scale, orientation, translate, matrix, drop_degenerate, weld)
        try:
            p = np.ascontiguousarray(np.asarray(positions, dtype=np.float32))
        except (TypeError, ValueError) as e:
            raise ArgumentError(f"positions must be an array of numbers: {e}") from None
        try:
            raw = np.asarray(indices)
            if raw.size and not np.issubdtype(raw.dtype, np.integer):
                raise TypeError(f"dtype {raw.dtype}")
            if raw.size and (raw.min() < 0 or raw.max() > 0xFFFFFFFF):
                raise ArgumentError(f"indices must be in 0..{0xFFFFFFFF}")
            ix = np.ascontiguousarray(raw, dtype=np.uint32)
        except (TypeError, ValueError) as e:
            if isinstance(e, ArgumentError):
                raise
            raise ArgumentError(f"indices must be an array of integers: {e}") from None
        if p.ndim != 2 or p.shape[1] != 3:
            raise ArgumentError(f"positions must have shape (V, 3), got {p.shape}")
        if ix.ndim != 2 or ix.shape[1] != 3:
            raise ArgumentError(f"indices must have shape (T, 3), got {ix.shape}")
        mesh = cls(max(p.shape[0], 3), max(ix.shape[0], 1))
        rc = lib.hair_mesh_set(mesh._mesh, p.ctypes.data_as(_FP), p.shape[0], ix.ctypes.data_as(_UP), ix.shape[0], byref(d))
        mesh._check(rc, "hair_mesh_set")
        return mesh

    # ---- reading ----------------------------------------------------------------

    def _info(self) -> _ffi.hair_mesh_info:
        info = _ffi.hair_mesh_info()
        lib.hair_mesh_get_info(self._mesh, byref(info))
        return info

    @property
    def message(self) -> str:
        """The message of the last failed call on the mesh ("" when none)."""
        raw = lib.hair_mesh_message(self._mesh)
        return raw.decode("utf-8", "replace") if raw else ""

    @property
    def nbytes(self) -> int:
        """Bytes of the memory block the mesh lives in (hair_mesh_size)."""
        return self._size

    @property
    def info(self) -> MeshInfo:
        i = self._info()
        return MeshInfo(
            vertex_count=i.vertex_count,
            triangle_count=i.triangle_count,
            boundary_edges=i.boundary_edges,
            nonmanifold_edges=i.nonmanifold_edges,
            inconsistent_edges=i.inconsistent_edges,
            welded_vertices=i.welded_vertices,
            dropped_triangles=i.dropped_triangles,
            bounds_min=tuple(i.bounds_min),
            bounds_max=tuple(i.bounds_max),
        )

    @property
    def vertex_count(self) -> int:
        return self._info().vertex_count

    @property
    def triangle_count(self) -> int:
        return self._info().triangle_count

    @property
    def bounds(self) -> Tuple[np.ndarray, np.ndarray]:
        """(min, max) corners of the bounding box, cm."""
        i = self._info()
        return np.array(i.bounds_min, np.float32), np.array(i.bounds_max, np.float32)

    def _view(self, address: Optional[int], count: int, dtype: Any, shape: Tuple[int, ...]) -> np.ndarray:
        nbytes = 4 * count
        if count == 0:
            return np.zeros(shape, dtype)
        offset = (address or 0) - self._base
        if offset < 0 or offset + nbytes > self._size:
            raise HairError(f"mesh array [{offset}, {offset + nbytes}) lies outside the mesh's block of {self._size} bytes")
        return np.frombuffer(self._bytes[offset : offset + nbytes], dtype=dtype).reshape(shape)

    @property
    def positions(self) -> np.ndarray:
        """(V, 3) float32 vertex positions, cm: a read-only view of the mesh's memory (no copy)."""
        i = self._info()
        return self._view(i.positions, 3 * i.vertex_count, np.float32, (i.vertex_count, 3))

    @property
    def normals(self) -> np.ndarray:
        """(V, 3) float32 unit angle-weighted vertex normals: a read-only view (no copy)."""
        i = self._info()
        return self._view(i.normals, 3 * i.vertex_count, np.float32, (i.vertex_count, 3))

    @property
    def indices(self) -> np.ndarray:
        """(T, 3) uint32 vertex indices, counter-clockwise seen from outside: a read-only view (no copy)."""
        i = self._info()
        return self._view(i.indices, 3 * i.triangle_count, np.uint32, (i.triangle_count, 3))

    def __repr__(self) -> str:
        i = self.info
        return (f"<libhair.Mesh {i.vertex_count} vertices, {i.triangle_count} triangles, "
                f"{'closed' if i.closed else f'{i.boundary_edges} boundary edges'}>")

    # ---- queries ----------------------------------------------------------------

    def closest_point(self, p: Sequence[float]) -> Tuple[np.ndarray, np.ndarray, float]:
        """(point, unit normal of its triangle, distance in cm) of the mesh closest to p."""
        q = as_array("p", p, (3,), finite=True)
        out, nrm, dist = (c_float * 3)(), (c_float * 3)(), c_float()
        rc = lib.hair_mesh_closest_point(self._mesh, (c_float * 3)(*q.tolist()), out, nrm, byref(dist))
        if rc:
            raise error_for(rc, f"hair_mesh_closest_point: {_ffi.result_str(rc)}", "hair_mesh_closest_point")
        return np.array(out, np.float32), np.array(nrm, np.float32), dist.value

    def raycast(self, origin: Sequence[float], direction: Sequence[float]) -> Tuple[float, np.ndarray]:
        """(s, point) of the first hit of origin + s direction (s > 0), s in units of |direction|.

        Raises NotFoundError when the ray misses the mesh.
        """
        o = as_array("origin", origin, (3,), finite=True)
        d = as_array("direction", direction, (3,), finite=True)
        if not np.any(d):
            raise ArgumentError("direction must not be zero")
        s, out = c_float(), (c_float * 3)()
        rc = lib.hair_mesh_raycast(self._mesh, (c_float * 3)(*o.tolist()), (c_float * 3)(*d.tolist()), byref(s), out)
        if rc:
            why = "the ray misses the mesh" if rc == _ffi.HAIR_E_NOT_FOUND else _ffi.result_str(rc)
            raise error_for(rc, f"hair_mesh_raycast: {why}", "hair_mesh_raycast")
        return s.value, np.array(out, np.float32)
