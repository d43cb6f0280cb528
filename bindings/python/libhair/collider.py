"""The closest point transform of a head mesh and penetration avoidance (paper §5.4).

A :class:`Collider` (``CPT``) is a grid of signed distances D (negative
inside the head) and their gradients, built once from a :class:`Mesh` in
memory the object owns (``hair_cpt_size`` bytes, 20 per node). It does not
need the mesh afterwards and never changes, so any number of threads may
query it at once.

    head = libhair.Mesh.default_head()
    cpt = libhair.Collider(head, resolution=64)        # 64^3 nodes over the head's box + 2 cm
    d, grad = cpt.query([[0, 0, 0], [0, 30, 0]])       # d < 0 inside; CPT_FAR outside the grid
    model.set_collider(cpt)                            # eq. 6 on every update and edit
    model.update()

Errors raise the HairError subclass of their code with the transform's own
message (hair_cpt_message).
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_float, c_int32, c_uint32, c_void_p
from dataclasses import dataclass
from typing import Any, Callable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, error_for
from .mesh import Mesh
from .values import as_array, as_float, as_u32

__all__ = ["Collider", "CPT", "ColliderStats", "CPT_FAR"]

CPT_FAR = _ffi.CPT_FAR

# the array query over void pointers: numpy buffers pass as plain addresses
_query_points_raw = lib["hair_cpt_query_points"]
_query_points_raw.restype = c_int32
_query_points_raw.argtypes = [c_void_p, c_void_p, c_uint32, c_uint32, c_void_p, c_void_p, c_void_p]


@dataclass(frozen=True)
class ColliderStats:
    """Figures of the build (hair_cpt_get_stats)."""

    nx: int
    ny: int
    nz: int
    band_nodes: int  # nodes with exact distances
    rim_nodes: int  # nodes whose sign came from a hole's virtual cap
    inside_nodes: int  # nodes with D < 0
    bounds_min: Tuple[float, float, float]  # the grid's box, cm
    bounds_max: Tuple[float, float, float]
    voxel: Tuple[float, float, float]  # node spacing, cm


def _points(name: str, points: Any) -> Tuple[np.ndarray, bool]:
    """(N, 3) float32 C-contiguous copy of points, and whether one point (3,) was given."""
    try:
        a = np.array(points, dtype=np.float32, order="C")
    except (TypeError, ValueError) as e:
        raise ArgumentError(f"{name} must be an array of numbers: {e}") from None
    single = a.shape == (3,)
    if single:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ArgumentError(f"{name} must have shape (3,) or (N, 3), got {a.shape}")
    if a.shape[0] > 0xFFFFFFFF:
        raise ArgumentError(f"{name}: {a.shape[0]} points are too many for one call")
    return a, single


class Collider:
    """Signed distances to a head mesh on a grid: D(p) and grad D(p) in O(1).

    Args:
        mesh: the head.
        resolution: grid nodes per axis, an int or (nx, ny, nz), 2..2048 each
            (at most 2^28 nodes in all); default 64.
        bounds: ((x0, y0, z0), (x1, y1, z1)) in cm, or None for the mesh's
            box grown by padding.
        padding: cm around the mesh's box when bounds is None, [0, 1e4].
        band: the exact band around the surface, in voxels, [1, 16].
        progress: optional callable(fraction in [0, 1]) called during the
            build; a true return cancels it (StateError). An exception it
            raises cancels the build and is raised again.
    Raises ArgumentError naming a bad value.
    """

    def __init__(
        self,
        mesh: Mesh,
        resolution: Union[int, Sequence[int]] = 64,
        bounds: Optional[Sequence[Sequence[float]]] = None,
        padding: float = 2.0,
        band: float = 2.0,
        progress: Optional[Callable[[float], Any]] = None,
    ):
        if not isinstance(mesh, Mesh):
            raise ArgumentError(f"mesh must be a libhair.Mesh, got {type(mesh).__name__}")
        d = _ffi.hair_cpt_desc()
        lib.hair_cpt_desc_init(byref(d))
        if isinstance(resolution, (int, np.integer)) and not isinstance(resolution, bool):
            res = (int(resolution),) * 3
        else:
            try:
                res = tuple(resolution)  # type: ignore[arg-type]
            except TypeError:
                raise ArgumentError(f"resolution must be an int or (nx, ny, nz), got {resolution!r}") from None
            if len(res) != 3:
                raise ArgumentError(f"resolution must be an int or (nx, ny, nz), got {resolution!r}")
        d.nx, d.ny, d.nz = (as_u32(n, v, 2, 2048) for n, v in zip(("nx", "ny", "nz"), res))
        if bounds is not None:
            b = as_array("bounds", bounds, (2, 3), finite=True)
            if not np.all(b[1] > b[0]):
                raise ArgumentError(f"bounds: max {b[1].tolist()} must exceed min {b[0].tolist()} on every axis")
            for k in range(3):
                d.bounds_min[k] = float(b[0, k])
                d.bounds_max[k] = float(b[1, k])
        d.padding = as_float("padding", padding, finite=True)
        d.band = as_float("band", band, finite=True)
        why = lib.hair_cpt_desc_error(byref(d))
        if why:
            raise ArgumentError("Collider: " + why.decode(), function="hair_cpt_size")
        size = lib.hair_cpt_size(byref(d))
        buf = ctypes.create_string_buffer(size)
        cpt = c_void_p()
        rc = lib.hair_cpt_init(byref(d), buf, size, byref(cpt))
        if rc:
            raise error_for(rc, f"hair_cpt_init: {_ffi.result_str(rc)}", "hair_cpt_init")
        self._buf = buf
        self._size = size
        self._cpt = cpt
        failure: List[BaseException] = []
        callback = _ffi.hair_progress_fn()  # NULL: no progress reports
        if progress is not None:

            def report(_user: Any, fraction: float) -> int:
                try:
                    return 1 if progress(fraction) else 0
                except BaseException as e:  # cancel, and raise it once the build is out of C
                    failure.append(e)
                    return 1

            callback = _ffi.hair_progress_fn(report)
        rc = lib.hair_cpt_build(cpt, mesh._mesh, callback, None)
        if failure:
            raise failure[0]
        if rc:
            raise error_for(rc, self.message or f"hair_cpt_build: {_ffi.result_str(rc)}", "hair_cpt_build")

    # ---- reading ------------------------------------------------------------------

    @property
    def message(self) -> str:
        """The message of the last failed call on the transform ("" when none)."""
        raw = lib.hair_cpt_message(self._cpt)
        return raw.decode("utf-8", "replace") if raw else ""

    @property
    def nbytes(self) -> int:
        """Bytes of the memory block the transform lives in (hair_cpt_size)."""
        return self._size

    @property
    def stats(self) -> ColliderStats:
        s = _ffi.hair_cpt_stats()
        lib.hair_cpt_get_stats(self._cpt, byref(s))
        return ColliderStats(
            nx=s.nx, ny=s.ny, nz=s.nz, band_nodes=s.band_nodes, rim_nodes=s.rim_nodes, inside_nodes=s.inside_nodes,
            bounds_min=tuple(s.bounds_min), bounds_max=tuple(s.bounds_max), voxel=tuple(s.voxel),
        )

    @property
    def resolution(self) -> Tuple[int, int, int]:
        s = self.stats
        return s.nx, s.ny, s.nz

    @property
    def bounds(self) -> Tuple[np.ndarray, np.ndarray]:
        """(min, max) corners of the grid, cm."""
        s = self.stats
        return np.array(s.bounds_min, np.float32), np.array(s.bounds_max, np.float32)

    def __repr__(self) -> str:
        s = self.stats
        return f"<libhair.Collider {s.nx}x{s.ny}x{s.nz} nodes, voxel {s.voxel[0]:.3g} cm, {s.inside_nodes} inside>"

    # ---- queries --------------------------------------------------------------------

    def query(self, points: Any) -> Tuple[Any, np.ndarray]:
        """(D, grad D): D by trilinear interpolation, grad D its derivative: points (N, 3) -> ((N,), (N, 3)) float32.

        D is negative inside the head, in cm; points outside the grid get
        CPT_FAR and a zero gradient. One point (3,) gives (float, (3,)).
        """
        p, single = _points("points", points)
        n = p.shape[0]
        d = np.empty(n, np.float32)
        g = np.empty((n, 3), np.float32)
        rc = _query_points_raw(self._cpt, p.ctypes.data, n, 3, d.ctypes.data, g.ctypes.data, None)
        if rc:
            raise RuntimeError(f"hair_cpt_query_points returned {rc} (a libhair or bindings bug)")
        if single:
            return float(d[0]), g[0]
        return d, g

    def inside(self, points: Any) -> Any:
        """True where D(p) < 0 (inside the head); one point gives a bool."""
        d, _g = self.query(points)
        return bool(d < 0) if np.ndim(d) == 0 else d < 0

    def push_out(self, points: Any) -> Tuple[np.ndarray, int]:
        """Equation 6 on a copy of points: (pushed (N, 3) float32, how many moved).

        Each point with D(p) < 0 moves to p - D(p) grad(p), repeated up to 8
        times until D >= 0 (hair_cpt_push_out).
        """
        p, single = _points("points", points)
        moved = lib.hair_cpt_push_out(self._cpt, p.ctypes.data_as(ctypes.POINTER(c_float)), p.shape[0], 3)
        return (p[0] if single else p), int(moved)


CPT = Collider
