"""Brush strokes on the hair tree, and frizz (libhair's hair_brush_* and
hair_cluster_*_frizz calls).

A stroke changes the clusters of one depth of the hair tree whose skeletons
pass under the brush (at depth 0 whole root clusters, at the leaves fine
locks); the clusters below them follow by bind/update, as in an edit. Open
one with :meth:`Model.brush` and use it as a context manager: the stroke ends
(one undo step) when the block ends and is cancelled (the model put back bit
for bit) when the block raises::

    with model.brush("comb", depth=0, radius=3.0, strength=0.8) as b:
        for p in path:                       # world points, cm
            b.sample(p)                       # the drag is the step from the last point
    model.update()

Tools: "comb", "length", "cut", "puff", "smooth", "clump", "frizz" (hair.h
describes each). Every tool but comb is driven by how far the brush travels:
one radius travelled applies `strength` once, so a stroke does the same at
any sampling rate, and a sample that does not move does nothing.

With symmetry=True every sample is mirrored across the head's sagittal plane
onto the mirror clusters (Cluster.mirror); the clusters brushed that have no
mirror are listed by Brush.unmirrored (and Model.brush_unmirrored after the
stroke), never guessed.

Units: centimetres (or pixels of a camera's view for the radius), y up.
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_float
from dataclasses import dataclass
from typing import TYPE_CHECKING, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, StateError
from .values import as_array, as_float, as_u32

if TYPE_CHECKING:  # pragma: no cover
    from .model import Model
    from .render import Camera

__all__ = ["Brush", "BrushState", "Frizz", "TOOLS", "FALLOFFS", "LEAVES"]

TOOLS = ("comb", "length", "cut", "puff", "smooth", "clump", "frizz")
FALLOFFS = {
    "smooth": _ffi.FALLOFF_SMOOTH,
    "linear": _ffi.FALLOFF_LINEAR,
    "sphere": _ffi.FALLOFF_SPHERE,
    "sharp": _ffi.FALLOFF_SHARP,
    "constant": _ffi.FALLOFF_CONSTANT,
}
#: depth="leaves": every leaf, at whatever depth it is.
LEAVES = "leaves"


@dataclass(frozen=True)
class Frizz:
    """Noise on the strands below a cluster (hair_frizz): amplitude in cm at
    the tip, waves over a strand, the t where it begins (rising linearly to
    the tip), and the seed of its noise. amplitude 0 keeps an ancestor's
    frizz off a cluster's strands."""

    amplitude: float = 0.5
    frequency: float = 6.0
    ramp: float = 0.2
    seed: int = 1

    def to_struct(self) -> _ffi.hair_frizz:
        f = _ffi.hair_frizz()
        lib.hair_frizz_init(byref(f))
        f.amplitude = as_float("frizz.amplitude", self.amplitude, finite=True)
        f.frequency = as_float("frizz.frequency", self.frequency, finite=True)
        f.ramp = as_float("frizz.ramp", self.ramp, finite=True)
        f.seed = as_u32("frizz.seed", self.seed)
        return f

    @classmethod
    def from_struct(cls, f: _ffi.hair_frizz) -> "Frizz":
        return cls(float(f.amplitude), float(f.frequency), float(f.ramp), int(f.seed))


@dataclass(frozen=True)
class BrushState:
    """Where a stroke stands (hair_brush_state): whether the last sample found
    hair under it, where it put the brush (cm) and how big, the samples so far,
    the clusters the last sample changed, those the stroke brushed, those
    following them, and (symmetry) those brushed without a mirror."""

    open: bool
    tool: str
    hit: bool
    center: Tuple[float, float, float]
    radius: float
    samples: int
    clusters: int
    stroke_clusters: int
    followers: int
    unmirrored: int = 0


def tool_number(tool: Union[str, int]) -> int:
    if isinstance(tool, str):
        n = lib.hair_brush_tool_from_name(tool.encode())
        if not n:
            raise ArgumentError(f"brush tool {tool!r} is not one of {', '.join(TOOLS)}")
        return n
    if isinstance(tool, int) and 1 <= tool < _ffi.BRUSH_TOOL_COUNT:
        return tool
    raise ArgumentError(f"brush tool {tool!r} is not one of {', '.join(TOOLS)}")


def falloff_number(falloff: str) -> int:
    """HAIR_FALLOFF_* of a curve's name; the density brush takes the same curves."""
    if falloff not in FALLOFFS:
        raise ArgumentError(f"falloff {falloff!r} is not one of {', '.join(FALLOFFS)}")
    return FALLOFFS[falloff]


def _depth(depth: Union[int, str]) -> int:
    if depth == LEAVES:
        return _ffi.BRUSH_LEAVES
    if isinstance(depth, str):
        raise ArgumentError(f"depth = {depth!r}: a depth >= 0 or 'leaves'")
    return as_u32("depth", depth)


class Brush:
    """An open brush stroke (hair_brush_begin ... hair_brush_end); see the
    module's description. Made by Model.brush()."""

    __slots__ = ("_model", "_open", "_desc", "_radius", "_last", "_camera", "_viewport", "tool")

    def __init__(
        self,
        model: "Model",
        tool: Union[str, int],
        depth: Union[int, str] = 0,
        radius: float = 2.0,
        strength: float = 0.5,
        falloff: str = "smooth",
        move_root: bool = False,
        root_stiffness: float = 0.25,
        cut_line: bool = False,
        frizz: Optional[Frizz] = None,
        camera: Optional["Camera"] = None,
        viewport_height: int = 0,
        symmetry: bool = False,
    ):
        d = _ffi.hair_brush_desc()
        lib.hair_brush_desc_init(byref(d))
        d.tool = tool_number(tool)
        d.depth = _depth(depth)
        d.strength = as_float("strength", strength, finite=True)
        d.falloff = falloff_number(falloff)
        d.move_root = 1 if move_root else 0
        d.root_stiffness = as_float("root_stiffness", root_stiffness, finite=True)
        d.cut_line = 1 if cut_line else 0
        d.symmetry = 1 if symmetry else 0
        if frizz is not None:
            if not isinstance(frizz, Frizz):
                raise ArgumentError(f"frizz must be a libhair.Frizz, got {type(frizz).__name__}")
            d.frizz = frizz.to_struct()
        self._radius = as_float("radius", radius, finite=True)
        self._camera = None
        self._viewport = 0
        if camera is not None:
            self._camera = camera.to_struct()
            self._viewport = as_u32("viewport_height", viewport_height)
        model._call(lib.hair_brush_begin, byref(d))
        self._desc = d
        self._model = model  # strong: an open stroke keeps its model
        self._open = True
        self._last: Optional[np.ndarray] = None
        self.tool = lib.hair_brush_tool_name(d.tool).decode()

    def _check(self) -> None:
        if not self._open:
            raise StateError("the brush stroke is closed", function="hair_brush_step")

    def _sample_struct(
        self, point: Optional[Sequence[float]], ray: Optional[Tuple[Sequence[float], Sequence[float]]], drag: Optional[Sequence[float]],
        radius: Optional[float], pressure: float
    ) -> Tuple[_ffi.hair_brush_sample, Optional[np.ndarray]]:
        if (point is None) == (ray is None):
            raise ArgumentError("a sample takes a point or a ray, not both or neither")
        s = _ffi.hair_brush_sample()
        lib.hair_brush_sample_init(byref(s))
        here = None
        if ray is not None:
            origin, direction = ray
            o = as_array("ray origin", origin, (3,), finite=True)
            v = as_array("ray direction", direction, (3,), finite=True)
            s.flags = _ffi.BRUSH_RAY
            for i in range(3):
                s.point[i], s.dir[i] = float(o[i]), float(v[i])
        else:
            here = as_array("point", point, (3,), finite=True).astype(np.float32)
            for i in range(3):
                s.point[i] = float(here[i])
        if drag is None:
            step = here - self._last if (here is not None and self._last is not None) else np.zeros(3, np.float32)
        else:
            step = as_array("drag", drag, (3,), finite=True)
        for i in range(3):
            s.drag[i] = float(step[i])
        s.radius = self._radius if radius is None else as_float("radius", radius, finite=True)
        s.pressure = as_float("pressure", pressure, finite=True)
        if self._camera is not None:
            s.camera = ctypes.addressof(self._camera)
            s.viewport_height = self._viewport
        return s, here

    def sample(
        self,
        point: Optional[Sequence[float]] = None,
        ray: Optional[Tuple[Sequence[float], Sequence[float]]] = None,
        drag: Optional[Sequence[float]] = None,
        radius: Optional[float] = None,
        pressure: float = 1.0,
    ) -> bool:
        """One sample: the brush at a world point, or where a ray (origin,
        direction) first meets a skeleton of the stroke's depth.

        drag (cm) is how far the brush moved since the last sample; by
        default the step from the last sample's point to this one. radius in
        cm (pixels with the stroke's camera), default the stroke's; pressure
        in [0, 1] scales the strength. Returns whether the brush found hair
        under it. Raises ArgumentError for a bad value (nothing changes).
        """
        self._check()
        s, here = self._sample_struct(point, ray, drag, radius, pressure)
        self._model._call(lib.hair_brush_step, byref(s))
        if here is not None:
            self._last = here
        return self.state.hit

    def stroke(self, points: Sequence[Sequence[float]], radius: Optional[float] = None, pressure: float = 1.0) -> int:
        """A sample at each point of a polyline (an (N, 3) array), each
        dragging from the one before; returns how many found hair."""
        pts = np.asarray(points, np.float32)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ArgumentError(f"points must be an (N, 3) array, got shape {pts.shape}")
        return sum(1 for p in pts if self.sample(p, radius=radius, pressure=pressure))

    def locate(
        self, point: Optional[Sequence[float]] = None, ray: Optional[Tuple[Sequence[float], Sequence[float]]] = None, radius: Optional[float] = None
    ) -> Optional[Tuple[np.ndarray, float]]:
        """Where a sample would put the brush, (centre, radius in cm), changing
        nothing (to show the brush before a sample); None when a ray meets no
        skeleton of the stroke's depth."""
        s, _ = self._sample_struct(point, ray, (0.0, 0.0, 0.0), radius, 1.0)
        c = (c_float * 3)()
        r = c_float()
        m = self._model
        with m._lock:
            rc = lib.hair_brush_locate(m._ctx, byref(self._desc), byref(s), c, byref(r))
        if rc == _ffi.HAIR_E_NOT_FOUND:
            return None
        if rc:
            raise ArgumentError("hair_brush_locate: " + _ffi.result_str(rc), function="hair_brush_locate")
        return np.array(c, np.float32), float(r.value)

    @property
    def state(self) -> BrushState:
        st = _ffi.hair_brush_state()
        with self._model._lock:
            lib.hair_brush_get_state(self._model._ctx, byref(st))
        name = lib.hair_brush_tool_name(st.tool)
        return BrushState(
            bool(st.open),
            name.decode() if name else self.tool,
            bool(st.hit),
            (float(st.center[0]), float(st.center[1]), float(st.center[2])),
            float(st.radius),
            int(st.samples),
            int(st.clusters),
            int(st.stroke_clusters),
            int(st.followers),
            int(st.unmirrored),
        )

    @property
    def unmirrored(self) -> "list":
        """The clusters this stroke brushed that have no mirror (symmetry),
        each once, first found first."""
        return self._model.brush_unmirrored()

    @property
    def is_open(self) -> bool:
        return self._open

    def end(self) -> None:
        """Closes the stroke: one undo step (none when it changed nothing)."""
        self._check()
        self._open = False
        self._model._call(lib.hair_brush_end)

    def cancel(self) -> None:
        """Puts the model back as it was at the start of the stroke, bit for
        bit. Raises CapacityError (the stroke stands) when it outgrew the undo
        journal."""
        self._check()
        self._open = False
        self._model._call(lib.hair_brush_cancel)

    def __enter__(self) -> "Brush":
        return self

    def __exit__(self, kind, value, tb) -> None:  # type: ignore[no-untyped-def]
        if not self._open:
            return
        if kind is None:
            self.end()
        else:
            self.cancel()
