"""The rendering passes (paper §6): shading, shadows, visibility order, level
of detail, and the software preview renderer.

Model.shade / Model.order / Model.render are the usual way in; the pieces
are here for who wants to run the passes one by one (a GPU renderer takes
the colours and the order and draws lines itself):

    shadow = libhair.Shadow(maps=40, size=200)          # opacity shadow maps, one per light
    shadow.build(model, light=(0.3, 0.8, 0.52))
    fill = libhair.Light((-0.8, 0.2, 0.4), color=(0.3, 0.3, 0.36))  # a dim fill, unshadowed
    rgb = model.shade(eye=(28, 8, 48), light=(0.3, 0.8, 0.52), shadow=shadow, fills=[fill])  # (strands, S+1, 3)
    order = model.order(eye=(28, 8, 48), view_dir=(-28, -14, -48))            # segment ids, far to near
    raster = libhair.Raster(512, 512)
    raster.clear((0.92, 0.92, 0.94, 1))
    raster.draw_mesh(head, camera)
    raster.draw_strands(model, camera, rgb, order, libhair.LOD(alpha=0.4))
    picture = raster.pixels                                 # (512, 512, 4) float32, row 0 at the top

model.render(...) does all of that in one call (hair_preview_begin, then
the picture's tiles on every core through hair_raster_draw_tiles: ctypes
lets go of the GIL in each call), as `hair render` does; the picture is bit
for bit the one thread's.

Objects here own their memory (ctypes buffers): a Shadow, a Raster and the
arrays they return stay valid whatever happens to the models they were used
with. The library returns bare codes from these passes; the bindings check
every argument first and word the messages.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from ctypes import byref, c_float, c_uint32, c_void_p
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, StateError, error_for
from .collider import _points
from .mesh import Mesh
from .values import as_array, as_float, as_u32

if TYPE_CHECKING:  # pragma: no cover
    from .model import Model

__all__ = ["LOD", "Camera", "Light", "Shadow", "Raster", "shade", "order", "render", "RENDER_DEFAULTS"]

_FP = ctypes.POINTER(c_float)
_UP = ctypes.POINTER(c_uint32)

# What `hair render` (tools/hair/cmd_render.c) uses when not told otherwise.
RENDER_DEFAULTS = {
    "eye": (28.0, 8.0, 48.0),
    "target": (0.0, -6.0, 0.0),
    "fov_degrees": 45.0,
    "light": (0.3, 0.8, 0.52),
    "fill_color": (0.3, 0.3, 0.36),
    "alpha": 0.4,
    "background": (0.92, 0.92, 0.94, 1.0),
    "head_color": (0.86, 0.66, 0.55),
    "bins": 2048,
}


def _vec3(name: str, value: Any, nonzero: bool = False) -> Tuple[float, float, float]:
    a = as_array(name, value, (3,), finite=True)
    if nonzero and not np.any(a):
        raise ArgumentError(f"{name} must not be zero")
    return float(a[0]), float(a[1]), float(a[2])


def _fail(rc: int, fn: str, why: Optional[str] = None) -> None:
    if rc:
        raise error_for(rc, f"{fn}: {why or _ffi.result_str(rc)}", fn)


# ---- level of detail and camera ----------------------------------------------------


@dataclass(frozen=True)
class LOD:
    """Level of detail (§6): which strands, how many segments, how opaque.

    max_strands: draw the strands whose root sample index is below this (an
    even, stable subset of the scalp), 0 = all; segment_step: draw every n-th
    vertex (fewer segments), >= 1; alpha: line opacity in [0, 1].
    """

    max_strands: int = 0
    segment_step: int = 1
    alpha: float = 0.5

    def to_struct(self) -> _ffi.hair_lod:
        d = _ffi.hair_lod()
        lib.hair_lod_init(byref(d))
        d.max_strands = as_u32("lod.max_strands", self.max_strands)
        d.segment_step = as_u32("lod.segment_step", self.segment_step, 1)
        d.alpha = as_float("lod.alpha", self.alpha, finite=True)
        if not 0.0 <= d.alpha <= 1.0:
            raise ArgumentError(f"lod.alpha = {self.alpha!r} must be in [0, 1]")
        return d


def _lod(lod: Union[LOD, None]) -> Optional[_ffi.hair_lod]:
    if lod is None:
        return None
    if not isinstance(lod, LOD):
        raise ArgumentError(f"lod must be a libhair.LOD, got {type(lod).__name__}")
    return lod.to_struct()


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: eye, target and up in cm, vertical field of view in radians.

    The defaults are `hair render`'s view of the built-in head: eye (28, 8,
    48), target (0, -6, 0), 45 degrees.
    """

    eye: Tuple[float, float, float] = RENDER_DEFAULTS["eye"]
    target: Tuple[float, float, float] = RENDER_DEFAULTS["target"]
    up: Tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y: float = float(np.float32(RENDER_DEFAULTS["fov_degrees"]) * np.float32(math.pi / 180.0))
    znear: float = 1.0

    @property
    def view_dir(self) -> Tuple[float, float, float]:
        """target - eye."""
        e = np.asarray(self.eye, np.float32)
        t = np.asarray(self.target, np.float32)
        return tuple(float(x) for x in (t - e))  # type: ignore[return-value]

    def to_struct(self) -> _ffi.hair_camera:
        c = _ffi.hair_camera()
        lib.hair_camera_init(byref(c))
        eye = _vec3("camera.eye", self.eye)
        target = _vec3("camera.target", self.target)
        up = _vec3("camera.up", self.up, nonzero=True)
        fwd = np.asarray(target, np.float64) - np.asarray(eye, np.float64)
        if not np.any(fwd):
            raise ArgumentError("camera: eye and target must differ")
        if not np.any(np.cross(fwd, np.asarray(up, np.float64))):
            raise ArgumentError("camera: up must not be parallel to the view direction")
        c.fov_y = as_float("camera.fov_y", self.fov_y, finite=True)
        if not 0.01 < c.fov_y < 3.0:
            raise ArgumentError(f"camera.fov_y = {self.fov_y!r} must be in (0.01, 3) radians")
        c.znear = as_float("camera.znear", self.znear, finite=True)
        if not c.znear > 0:
            raise ArgumentError(f"camera.znear = {self.znear!r} must be > 0")
        for i in range(3):
            c.eye[i], c.target[i], c.up[i] = eye[i], target[i], up[i]
        return c


def _camera(camera: Optional[Camera]) -> Camera:
    if camera is None:
        return Camera()
    if not isinstance(camera, Camera):
        raise ArgumentError(f"camera must be a libhair.Camera, got {type(camera).__name__}")
    return camera


# ---- shading -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Light:
    """A directional light beside the key light (a fill): dir points toward it
    (need not be unit, not zero), color is its RGB intensity (each >= 0).

    shadow: its own opacity shadow maps (a Shadow) or None. shade() reads a
    built Shadow's transmittance; render() builds it (or, with shadows on and
    no Shadow given, makes one for the light).
    """

    dir: Tuple[float, float, float]
    color: Tuple[float, float, float] = (1.0, 1.0, 1.0)
    shadow: Optional["Shadow"] = None

    def checked(self, name: str, color_name: Optional[str] = None) -> "Light":
        """The light with its values as floats, checked; errors name `name` (its dir) and color_name."""
        color_name = color_name or name + ".color"
        d = _vec3(name if color_name != name + ".color" else name + ".dir", self.dir, nonzero=True)
        c = _vec3(color_name, self.color)
        if min(c) < 0:
            raise ArgumentError(f"{color_name} = {self.color!r} must be >= 0 in each channel")
        if self.shadow is not None and not isinstance(self.shadow, Shadow):
            raise ArgumentError(f"{name}.shadow must be a libhair.Shadow or None, got {type(self.shadow).__name__}")
        return Light(d, c, self.shadow)


def _fills(fills: Any) -> Tuple[Light, ...]:
    if isinstance(fills, Light):
        fills = (fills,)
    try:
        out = tuple(fills)
    except TypeError:
        raise ArgumentError(f"fills must be a sequence of libhair.Light, got {type(fills).__name__}") from None
    if len(out) > _ffi.MAX_FILL_LIGHTS:
        raise ArgumentError(f"fills: at most {_ffi.MAX_FILL_LIGHTS} fill lights beside the key light, got {len(out)}")
    for i, f in enumerate(out):
        if not isinstance(f, Light):
            raise ArgumentError(f"fills[{i}] must be a libhair.Light, got {type(f).__name__}")
    return tuple(f.checked(f"fills[{i}]") for i, f in enumerate(out))


def _shade_desc(
    eye: Sequence[float] = RENDER_DEFAULTS["eye"],
    light: Sequence[float] = RENDER_DEFAULTS["light"],
    light_color: Sequence[float] = (1.0, 1.0, 1.0),
    ambient: float = 0.15,
    diffuse: float = 0.75,
    specular: float = 0.35,
    shininess: int = 40,
    base_color: Optional[Sequence[float]] = None,
    color_map: Any = None,
    fills: Any = (),
) -> Tuple[_ffi.hair_shade_desc, Optional[np.ndarray], Tuple[Light, ...]]:
    """The shading desc of shade()'s keywords (the key light and the fills, no
    transmittance yet), the colour map array it points into (keep it alive
    while the desc is used) and the fills, checked."""
    d = _ffi.hair_shade_desc()
    lib.hair_shade_desc_init(byref(d))
    d.eye[:] = _vec3("eye", eye)
    key = Light(light, light_color).checked("light", "light_color")
    lights = (key,) + _fills(fills)
    d.light_count = len(lights)
    for i, l in enumerate(lights):
        d.lights[i].dir[:] = l.dir
        d.lights[i].color[:] = l.color
    if base_color is not None:
        d.base_color[0], d.base_color[1], d.base_color[2] = _vec3("base_color", base_color)
    d.ambient = as_float("ambient", ambient, finite=True)
    d.diffuse = as_float("diffuse", diffuse, finite=True)
    d.specular = as_float("specular", specular, finite=True)
    d.shininess = as_u32("shininess", shininess, 0, 100000)
    cmap = None
    if color_map is not None:
        try:
            cmap = np.ascontiguousarray(np.asarray(color_map, dtype=np.float32))
        except (TypeError, ValueError) as e:
            raise ArgumentError(f"color_map must be an array of numbers: {e}") from None
        if cmap.ndim != 3 or cmap.shape[2] != 3 or cmap.shape[0] < 1 or cmap.shape[1] < 1:
            raise ArgumentError(f"color_map must have shape (H, W, 3), got {cmap.shape}")
        if not np.all(np.isfinite(cmap)):
            raise ArgumentError("color_map has a value that is not finite")
        d.color_map = cmap.ctypes.data
        d.color_map_height, d.color_map_width = cmap.shape[0], cmap.shape[1]
    return d, cmap, lights[1:]


def shade(
    model: "Model",
    eye: Sequence[float] = RENDER_DEFAULTS["eye"],
    light: Sequence[float] = RENDER_DEFAULTS["light"],
    light_color: Sequence[float] = (1.0, 1.0, 1.0),
    ambient: float = 0.15,
    diffuse: float = 0.75,
    specular: float = 0.35,
    shininess: int = 40,
    base_color: Optional[Sequence[float]] = None,
    color_map: Any = None,
    transmittance: Any = None,
    shadow: Optional["Shadow"] = None,
    fills: Any = (),
) -> np.ndarray:
    """Kajiya-Kay colours of every strand vertex (hair_shade): (strands, S + 1, 3) float32.

    light is the direction toward the key light (need not be unit), of
    RGB intensity light_color; fills are up to three more lights
    (libhair.Light), each with its colour and, when its shadow is a built
    Shadow, its own shadows. The specular highlight lies on the mirror cone
    of each light (hair.h states the vectors). The hair colour is the owner
    cluster's (Cluster.color, inherited), else base_color (the library's
    brown when None), or color_map, an (H, W, 3) RGB image over scalp space
    (row 0 at v = 0) sampled at each strand's root. The key light's shadow:
    transmittance (strands, S + 1) from a shadow pass, or the Shadow itself
    (built) as shadow=.
    """
    d, _cmap, fill_lights = _shade_desc(eye, light, light_color, ambient, diffuse, specular, shininess, base_color, color_map, fills)
    if shadow is not None and transmittance is not None:
        raise ArgumentError("give transmittance or shadow, not both")
    with model._lock:
        n, vps = model.strand_shape
        if shadow is not None:
            if not isinstance(shadow, Shadow):
                raise ArgumentError(f"shadow must be a libhair.Shadow, got {type(shadow).__name__}")
            transmittance = shadow.transmittance(model)
        keep = []  # the transmittance arrays the desc points into
        if transmittance is not None:
            t = np.ascontiguousarray(np.asarray(transmittance, dtype=np.float32))
            if t.shape != (n, vps):
                raise ArgumentError(f"transmittance must have shape {(n, vps)} (strands, vertices per strand), got {t.shape}")
            keep.append(t)
            d.lights[0].transmittance = t.ctypes.data
        for i, f in enumerate(fill_lights):
            if f.shadow is not None:
                t = f.shadow.transmittance(model)
                keep.append(t)
                d.lights[i + 1].transmittance = t.ctypes.data
        rgb = np.empty((n, vps, 3), np.float32)
        rc = lib.hair_shade(model._ctx, byref(d), rgb.ctypes.data_as(_FP), rgb.size)
        _fail(rc, "hair_shade")
    return rgb


# ---- visibility order ----------------------------------------------------------------------


def order(
    model: "Model",
    eye: Sequence[float] = RENDER_DEFAULTS["eye"],
    view_dir: Optional[Sequence[float]] = None,
    bins: int = RENDER_DEFAULTS["bins"],
    lod: Optional[LOD] = None,
) -> np.ndarray:
    """Segment ids far to near along view_dir from eye (hair_order_segments): (count,) uint32.

    An id is strand * S + first vertex; with a LOD only its strands and every
    segment_step-th vertex count. view_dir defaults to the default camera's.
    bins: depth slices of the counting sort, 1..2^24.
    """
    e = _vec3("eye", eye)
    vd = _vec3("view_dir", Camera().view_dir if view_dir is None else view_dir, nonzero=True)
    bins = as_u32("bins", bins, 1, 1 << 24)
    ls = _lod(lod)
    lp = byref(ls) if ls is not None else None
    scratch_bytes = lib.hair_order_scratch_size(bins)
    scratch = ctypes.create_string_buffer(scratch_bytes)
    ef, df = (c_float * 3)(*e), (c_float * 3)(*vd)
    count = c_uint32()
    with model._lock:
        rc = lib.hair_order_segments(model._ctx, ef, df, bins, lp, None, 0, byref(count), scratch, scratch_bytes)
        _fail(rc, "hair_order_segments")
        out = np.empty(count.value, np.uint32)
        rc = lib.hair_order_segments(model._ctx, ef, df, bins, lp, out.ctypes.data_as(_UP), out.size, byref(count), scratch, scratch_bytes)
        _fail(rc, "hair_order_segments")
    return out


_order = order  # for the methods below whose argument of that name hides it

# hair_shadow_opacity once per point over plain addresses (see Shadow.opacity)
_opacity_raw = lib["hair_shadow_opacity"]
_opacity_raw.restype = c_float
_opacity_raw.argtypes = [c_void_p, c_void_p]


# ---- shadows ---------------------------------------------------------------------------------


class Shadow:
    """Opacity shadow maps (Kim & Neumann 2001), or deep opacity maps with deep=True.

    Args:
        maps: slices along the light, 1..1024.
        size: map width and height in pixels, an int or (width, height), 2..8192.
        kappa: transmittance = exp(-kappa opacity), >= 0.
        opacity_per_cm: opacity one centimetre of strand adds, >= 0: the maps
            measure hair, not vertices, so they do not change with the
            segment count or the level of detail (hair.h says how).
        deep: deep opacity maps (Yuksel & Keyser 2008): the layers start at the
            first hair seen from the light through each pixel.
        layer_spacing: deep maps: cm between layers, > 0.

    One Shadow per light. It owns its memory and holds no model: build it
    for a model's strands as they are, then read the transmittance of that
    model's vertices. A build is skipped while the strands and the light are
    unchanged since the last one.
    """

    def __init__(
        self,
        maps: int = 40,
        size: Union[int, Sequence[int]] = 200,
        kappa: float = 1.0,
        opacity_per_cm: float = 0.04,
        deep: bool = False,
        layer_spacing: float = 1.0,
    ):
        d = _ffi.hair_shadow_desc()
        lib.hair_shadow_desc_init(byref(d))
        d.maps = as_u32("maps", maps)
        if isinstance(size, (int, np.integer)) and not isinstance(size, bool):
            w = h = int(size)
        else:
            try:
                w, h = size  # type: ignore[misc]
            except (TypeError, ValueError):
                raise ArgumentError(f"size must be an int or (width, height), got {size!r}") from None
        d.width = as_u32("size (width)", w)
        d.height = as_u32("size (height)", h)
        d.kappa = as_float("kappa", kappa, finite=True)
        d.opacity_per_cm = as_float("opacity_per_cm", opacity_per_cm, finite=True)
        d.deep = 1 if deep else 0
        d.layer_spacing = as_float("layer_spacing", layer_spacing, finite=True)
        why = lib.hair_shadow_desc_error(byref(d))
        if why:
            raise ArgumentError("Shadow: " + why.decode(), function="hair_shadow_size")
        self._desc = d
        self._size = lib.hair_shadow_size(byref(d))
        self._buf = ctypes.create_string_buffer(self._size)
        self._lock = threading.Lock()
        self._for: Any = None  # the weakref of the model last built for
        self._light: Optional[Tuple[float, float, float]] = None
        self._init()

    def _init(self) -> None:
        s = c_void_p()
        _fail(lib.hair_shadow_init(byref(self._desc), self._buf, self._size, byref(s)), "hair_shadow_init")
        self._s = s
        self._for = None

    @property
    def maps(self) -> int:
        return self._desc.maps

    @property
    def size(self) -> Tuple[int, int]:
        """(width, height) of each map, pixels."""
        return self._desc.width, self._desc.height

    @property
    def deep(self) -> bool:
        return bool(self._desc.deep)

    @property
    def kappa(self) -> float:
        return self._desc.kappa

    @property
    def opacity_per_cm(self) -> float:
        """Opacity one centimetre of strand adds to the maps."""
        return self._desc.opacity_per_cm

    @property
    def nbytes(self) -> int:
        """Bytes of the memory block the maps live in (hair_shadow_size)."""
        return self._size

    @property
    def built(self) -> bool:
        return self._for is not None

    @property
    def light(self) -> Optional[Tuple[float, float, float]]:
        """The light direction of the last build (None before one)."""
        return self._light

    def __repr__(self) -> str:
        kind = "deep opacity maps" if self.deep else "opacity shadow maps"
        return f"<libhair.Shadow {self.maps} {kind} of {self.size[0]}x{self.size[1]}{'' if self.built else ', not built'}>"

    def build(self, model: "Model", light: Sequence[float] = RENDER_DEFAULTS["light"], lod: Optional[LOD] = None) -> None:
        """Builds the maps for the model's strands (as of its last update) and a light direction.

        light points toward a directional light (need not be unit); lod: the
        strands and vertices that deposit opacity (None: all); fewer strands
        stand for the rest, so the hair is as dark at any level of detail.
        """
        lf = (c_float * 3)(*_vec3("light", light, nonzero=True))
        ls = _lod(lod)
        with model._lock, self._lock:  # always a model before its shadow
            if self._for is not None and self._for is not model._ref:
                # the library caches by the strands' update serial, which two
                # models can share: start afresh for another model
                self._init()
            rc = lib.hair_shadow_build(self._s, model._ctx, lf, byref(ls) if ls is not None else None)
            _fail(rc, "hair_shadow_build")
            self._for = model._ref
            self._light = (lf[0], lf[1], lf[2])

    def transmittance(self, model: "Model") -> np.ndarray:
        """exp(-kappa opacity) at every strand vertex of model: (strands, S + 1) float32."""
        with model._lock, self._lock:  # always a model before its shadow
            if self._for is None:
                raise StateError("Shadow.transmittance: the maps are not built (call build(model, light))",
                                 function="hair_shadow_transmittance")
            n, vps = model.strand_shape
            out = np.empty((n, vps), np.float32)
            rc = lib.hair_shadow_transmittance(self._s, model._ctx, out.ctypes.data_as(_FP), out.size)
            _fail(rc, "hair_shadow_transmittance")
        return out

    def opacity(self, points: Any) -> Any:
        """The opacity in front of points (3,) or (N, 3) as the maps see it (0 outside them)."""
        p, single = _points("points", points)
        out = np.zeros(p.shape[0], np.float32)
        with self._lock:
            if self._for is not None:
                base, s = p.ctypes.data, self._s
                for i in range(p.shape[0]):
                    out[i] = _opacity_raw(s, base + 12 * i)
        return float(out[0]) if single else out


# ---- the software rasterizer ----------------------------------------------------------------


class Raster:
    """A float RGBA picture with a z-buffer in memory it owns (hair_raster).

    draw_mesh draws triangles with the z-buffer and a Lambert light;
    draw_strands draws antialiased alpha-blended lines in the order given,
    depth-tested against the triangles. pixels is an (height, width, 4)
    float32 view of the picture (no copy), row 0 at the top.
    """

    def __init__(self, width: int, height: int):
        w = as_u32("width", width, 1, 16384)
        h = as_u32("height", height, 1, 16384)
        self._size = lib.hair_raster_size(w, h)
        self._buf = ctypes.create_string_buffer(self._size)
        r = c_void_p()
        _fail(lib.hair_raster_init(w, h, self._buf, self._size, byref(r)), "hair_raster_init")
        self._r = r
        self.width = w
        self.height = h
        self._lock = threading.Lock()
        addr = lib.hair_raster_pixels(r)
        self._pixels_at = addr - ctypes.addressof(self._buf)
        self.clear()

    @property
    def nbytes(self) -> int:
        return self._size

    def _pixels(self, writable: bool) -> np.ndarray:
        n = 16 * self.width * self.height
        mv = memoryview(self._buf).cast("B")[self._pixels_at : self._pixels_at + n]
        return np.frombuffer(mv if writable else mv.toreadonly(), dtype=np.float32).reshape(self.height, self.width, 4)

    @property
    def pixels(self) -> np.ndarray:
        """(height, width, 4) float32 linear RGBA, row 0 at the top: a read-only view (no copy).

        It holds the raster's memory alive, and shows later draws: take
        ``.copy()`` to keep a state.
        """
        return self._pixels(False)

    def clear(self, rgba: Sequence[float] = (0.0, 0.0, 0.0, 0.0)) -> None:
        """Fills the picture with a colour and empties the z-buffer."""
        c = as_array("rgba", rgba, (4,), finite=True)
        with self._lock:
            lib.hair_raster_clear(self._r, (c_float * 4)(*c.tolist()))

    def draw_triangles(
        self,
        positions: Any,
        indices: Any,
        camera: Optional[Camera] = None,
        color: Sequence[float] = RENDER_DEFAULTS["head_color"],
        light: Sequence[float] = RENDER_DEFAULTS["light"],
    ) -> None:
        """Triangles (V, 3) positions, (T, 3) indices with the z-buffer, lit from light (both sides)."""
        cam = _camera(camera).to_struct()
        p = np.ascontiguousarray(np.asarray(positions, dtype=np.float32))
        ix = np.ascontiguousarray(np.asarray(indices, dtype=np.uint32))
        if p.ndim != 2 or p.shape[1] != 3:
            raise ArgumentError(f"positions must have shape (V, 3), got {p.shape}")
        if ix.ndim != 2 or ix.shape[1] != 3:
            raise ArgumentError(f"indices must have shape (T, 3), got {ix.shape}")
        if not np.all(np.isfinite(p)):
            raise ArgumentError("positions has a value that is not finite")
        if ix.size and int(ix.max()) >= p.shape[0]:
            raise ArgumentError(f"indices: {int(ix.max())} is out of range ({p.shape[0]} vertices)")
        self._triangles(p, ix, cam, color, light)

    def _triangles(self, p: np.ndarray, ix: np.ndarray, cam: _ffi.hair_camera, color: Sequence[float], light: Sequence[float]) -> None:
        rgb = (c_float * 3)(*_vec3("color", color))
        lf = (c_float * 3)(*_vec3("light", light, nonzero=True))
        if p.shape[0] == 0 or ix.shape[0] == 0:
            return
        with self._lock:
            rc = lib.hair_raster_triangles(self._r, byref(cam), p.ctypes.data_as(_FP), p.shape[0], ix.ctypes.data_as(_UP), ix.shape[0], rgb, lf)
            _fail(rc, "hair_raster_triangles")

    def draw_mesh(
        self,
        mesh: Mesh,
        camera: Optional[Camera] = None,
        color: Sequence[float] = RENDER_DEFAULTS["head_color"],
        light: Sequence[float] = RENDER_DEFAULTS["light"],
    ) -> None:
        """A Mesh (a head) with the z-buffer, lit from light."""
        if not isinstance(mesh, Mesh):
            raise ArgumentError(f"mesh must be a libhair.Mesh, got {type(mesh).__name__}")
        self._triangles(mesh.positions, mesh.indices, _camera(camera).to_struct(), color, light)

    def draw_strands(
        self,
        model: "Model",
        camera: Optional[Camera] = None,
        rgb: Any = None,
        order: Any = None,
        lod: Optional[LOD] = None,
    ) -> None:
        """The model's strands as antialiased lines (hair_raster_strands).

        rgb: (strands, S + 1, 3) vertex colours (Model.shade; None: shaded
        with the defaults); order: segment ids as Model.order gives them
        (None: ordered from the camera with lod); lod: which strands and
        segments and their alpha (default LOD()). Depth tested against the
        triangles drawn before, not written.
        """
        cam_v = _camera(camera)
        cam = cam_v.to_struct()
        ls = _lod(lod) if lod is not None else LOD().to_struct()
        with model._lock:
            n, vps = model.strand_shape
            if rgb is None:
                rgb = shade(model, eye=cam_v.eye)
            c = np.ascontiguousarray(np.asarray(rgb, dtype=np.float32))
            if c.shape != (n, vps, 3):
                raise ArgumentError(f"rgb must have shape {(n, vps, 3)} (strands, vertices per strand, 3), got {c.shape}")
            if order is None:
                order = _order(model, cam_v.eye, cam_v.view_dir, RENDER_DEFAULTS["bins"], lod)
            o = np.ascontiguousarray(np.asarray(order))
            if o.ndim != 1 or (o.size and not np.issubdtype(o.dtype, np.integer)):
                raise ArgumentError(f"order must be a 1-D array of segment ids, got shape {o.shape} of {o.dtype}")
            segments = vps - 1
            if o.size and (int(o.min()) < 0 or int(o.max()) >= n * segments):
                raise ArgumentError(f"order: segment ids must be in 0..{n * segments - 1} ({n} strands x {segments} segments)")
            o = o.astype(np.uint32, copy=False)
            with self._lock:
                rc = lib.hair_raster_strands(self._r, byref(cam), model._ctx, c.ctypes.data_as(_FP), c.size, o.ctypes.data_as(_UP), o.size, byref(ls))
                _fail(rc, "hair_raster_strands")


# ---- the preview, as `hair render` makes it ----------------------------------------------


def _threads(threads: Optional[int]) -> int:
    if threads is None:
        return max(1, min(64, os.cpu_count() or 1))
    return as_u32("threads", threads, 1, 64)


def _draw_tiles(raster: Raster, tiles: int, threads: int) -> None:
    """The begun preview's tiles on `threads` threads (every threads-th tile
    each); ctypes releases the GIL in each call, so they run at once."""

    def draw(first: int) -> int:
        for t in range(first, tiles, threads):
            rc = lib.hair_raster_draw_tiles(raster._r, t, 1)
            if rc:
                return rc
        return 0

    if threads <= 1 or tiles <= 1:
        codes = [draw(0)]
    else:
        with ThreadPoolExecutor(max_workers=min(threads, tiles)) as pool:
            codes = list(pool.map(draw, range(min(threads, tiles))))
    for rc in codes:
        _fail(rc, "hair_raster_draw_tiles")


def render(
    model: "Model",
    width: int = 512,
    height: int = 512,
    camera: Optional[Camera] = None,
    light: Sequence[float] = RENDER_DEFAULTS["light"],
    shadows: Union[bool, Shadow] = True,
    deep: bool = False,
    head: Optional[Mesh] = None,
    lod: Optional[LOD] = None,
    background: Sequence[float] = RENDER_DEFAULTS["background"],
    head_color: Sequence[float] = RENDER_DEFAULTS["head_color"],
    bins: int = RENDER_DEFAULTS["bins"],
    update: bool = True,
    light_color: Sequence[float] = (1.0, 1.0, 1.0),
    fills: Any = (),
    threads: Optional[int] = None,
    **shading: Any,
) -> np.ndarray:
    """The software preview: (height, width, 4) float32 linear RGBA, row 0 at the top.

    What `hair render` does: update the strands, build opacity shadow maps
    for the key light (default Shadow(), deep=True for deep opacity maps; or
    pass a Shadow as shadows; False for none) and for each fill light (its
    Light.shadow, else, with shadows on, a Shadow of its own), shade
    (Kajiya-Kay under the key light of colour light_color and the fills;
    extra keywords go to Model.shade: base_color, color_map, specular ...),
    order the segments far to near, clear to background, draw the head mesh
    (if any, lit by the key light) and the strands as antialiased lines with
    the level of detail (default LOD(alpha=0.4)), the picture's tiles on
    `threads` threads (None: every core; the picture is bit for bit the one
    thread's). The array is a view of the picture's own memory.
    """
    cam = _camera(camera)
    camera_struct = cam.to_struct()
    lf = _vec3("light", light, nonzero=True)
    if lod is None:
        lod = LOD(alpha=RENDER_DEFAULTS["alpha"])
    ls = _lod(lod)
    nthreads = _threads(threads)
    if head is not None and not isinstance(head, Mesh):
        raise ArgumentError(f"head must be a libhair.Mesh or None, got {type(head).__name__}")
    sd, _cmap, fill_lights = _shade_desc(eye=cam.eye, light=lf, light_color=light_color, fills=fills, **shading)
    d = _ffi.hair_preview_desc()
    lib.hair_preview_desc_init(byref(d))
    d.light_dir[:] = lf
    d.light_color[:] = sd.lights[0].color[:]
    d.order_bins = as_u32("bins", bins, 1, 1 << 24)
    d.background[:] = as_array("background", background, (4,), finite=True).tolist()
    d.mesh_color[:] = _vec3("head_color", head_color)
    d.shade = ctypes.addressof(sd)
    d.lod = ctypes.addressof(ls)
    if head is not None:
        positions = np.ascontiguousarray(head.positions, dtype=np.float32)
        indices = np.ascontiguousarray(head.indices, dtype=np.uint32)
        d.mesh_positions, d.mesh_vertex_count = positions.ctypes.data, positions.shape[0]
        d.mesh_indices, d.mesh_triangle_count = indices.ctypes.data, indices.shape[0]
    raster = Raster(width, height)
    with model._lock:
        if update:
            model.update()
        shadow = None
        if shadows is not False and shadows is not None:
            shadow = shadows if isinstance(shadows, Shadow) else Shadow(deep=deep)
        # each light's maps: the key's, then the fills' (their own, or new ones)
        light_shadows = [shadow] + [f.shadow if f.shadow is not None else (Shadow(deep=deep) if shadow is not None else None)
                                    for f in fill_lights]
        d.fill_count = len(fill_lights)
        for i, f in enumerate(fill_lights):
            d.fill[i].dir[:] = f.dir
            d.fill[i].color[:] = f.color
        dirs = [lf] + [f.dir for f in fill_lights]
        for s, dr in zip(light_shadows, dirs):
            if s is not None:
                s.build(model, dr, lod)  # the preview's own build then finds the maps current
        locks = [s._lock for s in dict.fromkeys(x for x in light_shadows if x is not None)]
        with raster._lock, contextlib.ExitStack() as stack:
            for lk in locks:
                stack.enter_context(lk)
            d.shadow = shadow._s.value if shadow is not None else None
            for i, s in enumerate(light_shadows[1:]):
                d.fill[i].shadow = s._s.value if s is not None else None
            scratch_bytes = lib.hair_preview_scratch_size(model._ctx, byref(d))
            scratch = ctypes.create_string_buffer(max(scratch_bytes, 1))
            tiles = c_uint32()
            rc = lib.hair_preview_begin(raster._r, byref(camera_struct), model._ctx, byref(d), scratch, scratch_bytes, None, byref(tiles))
            if rc:
                why = lib.hair_raster_message(raster._r).decode("utf-8", "replace")
                raise error_for(rc, why or f"hair_preview_render: {_ffi.result_str(rc)}", "hair_preview_render")
            _draw_tiles(raster, tiles.value, nthreads)
    return raster._pixels(True)
