"""Plain values the bindings return and take: copies, never views of the model.

Units as in the library: world space in centimetres (y up, head near the
origin, facing +z), scalp space (u, v) in [0, 1]^2, angles in radians.
"""

from __future__ import annotations

import ctypes
import math
import operator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, NamedTuple, Tuple

import numpy as np

from . import _ffi
from .errors import ArgumentError

if TYPE_CHECKING:  # pragma: no cover
    from .model import Cluster

# ---- argument conversion (shared with model.py) ------------------------------


def as_u32(name: str, value: Any, lo: int = 0, hi: int = 0xFFFFFFFF) -> int:
    """value as an int in lo..hi, else ArgumentError naming it."""
    if isinstance(value, bool):
        raise ArgumentError(f"{name} must be an integer, got a bool")
    try:
        v = operator.index(value)
    except TypeError:
        raise ArgumentError(f"{name} must be an integer, got {type(value).__name__}") from None
    if not lo <= v <= hi:
        raise ArgumentError(f"{name} = {v} must be in {lo}..{hi}")
    return v


def as_float(name: str, value: Any, finite: bool = False) -> float:
    """value as a float (finite if asked), else ArgumentError naming it."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ArgumentError(f"{name} must be a number, got {value!r}") from None
    if finite and not math.isfinite(v):
        raise ArgumentError(f"{name} = {v} is not finite")
    return v


def as_array(name: str, value: Any, shape: Tuple[int, ...], finite: bool = False) -> np.ndarray:
    """value as a float32 array of exactly this shape, else ArgumentError naming it."""
    try:
        a = np.asarray(value, dtype=np.float32)
    except (TypeError, ValueError) as e:
        raise ArgumentError(f"{name} must be an array of numbers: {e}") from None
    if a.shape != shape:
        raise ArgumentError(f"{name} must have shape {shape}, got {a.shape}")
    if finite and not np.all(np.isfinite(a)):
        raise ArgumentError(f"{name} has a value that is not finite")
    return a


def _view(ctypes_array: Any) -> np.ndarray:
    """A numpy view of a ctypes array field (for copying in and out of structs)."""
    return np.ctypeslib.as_array(ctypes_array)


# ---- generalized cylinder ---------------------------------------------------------


@dataclass
class GC:
    """Every parameter of one generalized cylinder (paper eq. 4), K control points.

    The skeleton parameter t is k/(K-1) at control point k; between control
    points the skeleton is a uniform Catmull-Rom curve, contours, scales and
    twist are linear in t.

    Attributes:
        points: (K, 3) skeleton control points C(t_k), cm.
        radius: (K,) global contour radius s_k > 0, cm.
        offsets: (K, 32) star-shaped contour offsets at theta_i = 2 pi i / 32, cm;
            R(theta) = radius + offset(theta) > 0.
        scale_n: (K,) S_N(t_k) > 0, scale along the frame's normal.
        scale_b: (K,) S_B(t_k) > 0, scale along the binormal.
        twist: (K,) W(t_k), radians: the contour turns by W around the skeleton.
        normal0: (3,) reference normal at t = 0 (its part perpendicular to the
            first tangent is the frame's N(0)).
    """

    points: np.ndarray
    radius: np.ndarray
    offsets: np.ndarray
    scale_n: np.ndarray
    scale_b: np.ndarray
    twist: np.ndarray
    normal0: np.ndarray

    @property
    def control_points(self) -> int:
        """K, the number of skeleton control points."""
        return int(np.shape(self.points)[0])

    def copy(self) -> "GC":
        return GC(*(np.array(getattr(self, f), dtype=np.float32) for f in _GC_FIELDS))

    @classmethod
    def from_struct(cls, g: _ffi.hair_gc) -> "GC":
        K = g.control_points
        return cls(
            points=_view(g.points)[:K].copy(),
            radius=_view(g.radius)[:K].copy(),
            offsets=_view(g.offsets)[:K].copy(),
            scale_n=_view(g.scale_n)[:K].copy(),
            scale_b=_view(g.scale_b)[:K].copy(),
            twist=_view(g.twist)[:K].copy(),
            normal0=_view(g.normal0).copy(),
        )

    def to_struct(self, K: int) -> _ffi.hair_gc:
        """A hair_gc for a model with K control points; ArgumentError on a wrong shape."""
        g = _ffi.hair_gc()
        _ffi.lib.hair_gc_init(ctypes.byref(g))
        g.control_points = K
        _view(g.points)[:K] = as_array("gc.points", self.points, (K, 3))
        _view(g.radius)[:K] = as_array("gc.radius", self.radius, (K,))
        _view(g.offsets)[:K] = as_array("gc.offsets", self.offsets, (K, _ffi.CONTOUR_SAMPLES))
        _view(g.scale_n)[:K] = as_array("gc.scale_n", self.scale_n, (K,))
        _view(g.scale_b)[:K] = as_array("gc.scale_b", self.scale_b, (K,))
        _view(g.twist)[:K] = as_array("gc.twist", self.twist, (K,))
        _view(g.normal0)[:] = as_array("gc.normal0", self.normal0, (3,))
        return g

    def contour_radius(self, k: int, theta: float) -> float:
        """R(theta) at control point k: radius + offsets linear between samples (paper §4.1)."""
        n = _ffi.CONTOUR_SAMPLES
        x = (theta / (2 * math.pi)) % 1.0 * n
        i = int(math.floor(x)) % n
        f = x - math.floor(x)
        o = self.offsets[k]
        return float(self.radius[k] + (1 - f) * o[i] + f * o[(i + 1) % n])


_GC_FIELDS = ("points", "radius", "offsets", "scale_n", "scale_b", "twist", "normal0")


@dataclass
class ScalpContour:
    """A star-shaped contour on the scalp (paper §4.1), in (u, v) units.

    R(theta) = radius + offset(theta), offsets[i] at theta_i = 2 pi i / 32.
    """

    center: np.ndarray  # (2,) (u_c, v_c)
    radius: float
    offsets: np.ndarray = field(default_factory=lambda: np.zeros(_ffi.CONTOUR_SAMPLES, np.float32))

    @classmethod
    def from_struct(cls, c: _ffi.hair_scalp_contour) -> "ScalpContour":
        return cls(center=_view(c.center).copy(), radius=float(c.radius), offsets=_view(c.offsets).copy())

    def fill(self, c: _ffi.hair_scalp_contour, name: str = "contour") -> None:
        _view(c.center)[:] = as_array(name + ".center", self.center, (2,))
        c.radius = as_float(name + ".radius", self.radius)
        _view(c.offsets)[:] = as_array(name + ".offsets", self.offsets, (_ffi.CONTOUR_SAMPLES,))


class Curl(NamedTuple):
    """A cluster's curl (Cluster.curl): turns of twist rising from t = ramp to
    the tip, evaluated at every point's own t, and a helix of radius cm
    starting at angle phase; turns = radius = 0 for none."""

    turns: float
    phase: float
    ramp: float
    radius: float


class Frame(NamedTuple):
    """The skeleton and its rotation-minimizing frame at t (orthonormal, B = T x N)."""

    position: np.ndarray  # C(t), cm
    tangent: np.ndarray  # T(t)
    normal: np.ndarray  # N(t)
    binormal: np.ndarray  # B(t)


@dataclass(frozen=True)
class StrandInfo:
    """One output strand: its sampled root and where it sits in its owner's contour."""

    index: int  # output strand index, 0..strand_count-1
    sample: int  # index in the sampled root sequence
    owner: "Cluster"  # owning leaf
    root_uv: Tuple[float, float]  # (u_h, v_h)
    r: float  # r_h in the owner's scalp contour, 0 at the centre, 1 on the contour
    theta: float  # theta_h, radians
    eta: float  # tip length factor, in [1 - tip_variation, 1]


@dataclass(frozen=True)
class ModelStats:
    clusters: int  # live clusters
    roots: int  # root clusters
    leaves: int  # leaf clusters
    max_depth: int  # deepest cluster; roots have depth 0
    strands: int  # sampled strand roots
    owned_strands: int  # strands with an owner (output strands)
    segments: int  # segments per strand
    dirty_clusters: int  # leaves whose strands the next update regenerates


@dataclass(frozen=True)
class StrandSettings:
    count: int  # sampled strand roots
    segments: int  # segments per strand S (S + 1 vertices)
    tip_variation: float  # k: eta ~ U[1 - k, 1]
    sampling: int  # SAMPLING_UV or SAMPLING_AREA


@dataclass(frozen=True)
class ModelConfig:
    """The resolved capacities of a model (defaults filled in)."""

    max_clusters: int
    max_strands: int
    max_segments: int
    control_points: int
    undo_bytes: int
    seed: int


@dataclass(frozen=True)
class UndoState:
    """The undo journal: steps that can be undone and redone, and its bytes."""

    undo_steps: int
    redo_steps: int
    bytes_used: int
    bytes_capacity: int
    history_lost: int  # 1 if a change too large for the journal cleared it


class Pick(NamedTuple):
    """The control point a ray picked (Model.select_ray)."""

    cluster: "Cluster"
    control_point: int  # k, 0..K-1
    distance: float  # from the ray, cm
    ray_t: float  # along the ray, in units of |direction|


def _fields_of(struct: Any, cls: Any) -> dict:
    return {name: getattr(struct, name) for name in cls.__dataclass_fields__}


def stats_from_struct(s: _ffi.hair_model_stats) -> ModelStats:
    return ModelStats(**_fields_of(s, ModelStats))


def settings_from_struct(s: _ffi.hair_strand_desc) -> StrandSettings:
    return StrandSettings(**_fields_of(s, StrandSettings))


def undo_from_struct(s: _ffi.hair_undo_state) -> UndoState:
    return UndoState(**_fields_of(s, UndoState))


def config_from_struct(s: _ffi.hair_ctx_desc) -> ModelConfig:
    return ModelConfig(**_fields_of(s, ModelConfig))
