"""Model and Scalp: the Pythonic face of libhair (clusters are in cluster.py).

A :class:`Model` owns one libhair context and the memory it lives in (a ctypes
buffer of ``hair_ctx_size`` bytes). Its clusters (:class:`Cluster`, in
``libhair.cluster``) are small objects naming a handle of it that hold only a
weak reference, so a cluster that outlives its model raises
:class:`StaleHandleError` instead of touching freed memory. The strand buffer
is returned as a read-only numpy view of the context's memory (no copy), and
that view keeps the memory alive by itself.

Each Model has a lock: calls on one model from several threads are serialized
(libhair allows one thread per context at a time); separate models run in
parallel, since ctypes releases the GIL during every C call.

Units: centimetres, y up, head near the origin facing +z; scalp (u, v) in
[0, 1]^2; angles in radians.
"""

from __future__ import annotations

import ctypes
import os
import threading
import weakref
from ctypes import byref, c_float, c_uint32, c_void_p
from typing import Any, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from . import render as _render
from . import scalp_space as _scalp_space
from ._ffi import lib
from .brush import Brush, Frizz
from .cluster import Cluster, Edit
from .collider import Collider
from .errors import ArgumentError, HairError, StaleHandleError, StateError, error_for
from .mesh import Mesh
from .values import (
    GC,
    ModelConfig,
    ModelStats,
    Pick,
    ScalpContour,
    StrandInfo,
    StrandSettings,
    UndoState,
    as_array,
    as_float,
    as_u32,
    config_from_struct,
    settings_from_struct,
    stats_from_struct,
    undo_from_struct,
)

# Cluster and Edit live in cluster.py; they are named here too, as before.
__all__ = ["Model", "Scalp", "Cluster", "Edit", "STYLES", "style_number"]

_SAMPLING_NAMES = {"uv": _ffi.SAMPLING_UV, "area": _ffi.SAMPLING_AREA}


def _as_bytes(name: str, data: Any) -> bytes:
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    raise ArgumentError(f"{name} must be bytes, got {type(data).__name__}")


def _styles() -> tuple:
    out, i = [], 0
    while True:
        name = lib.hair_style_name(i)
        if name is None:
            return tuple(out)
        out.append(name.decode())
        i += 1


#: The gallery's styles, by number (hair_style_name).
STYLES = _styles()


def style_number(style: "str | int") -> int:
    """A style's number from its name (or the number itself, checked)."""
    if isinstance(style, str):
        n = lib.hair_style_from_name(style.encode())
        if n < 0:
            raise ValueError(f"style {style!r} is not one of {', '.join(STYLES)}")
        return n
    if isinstance(style, bool) or not isinstance(style, int) or not 0 <= style < len(STYLES):
        raise ValueError(f"style {style!r} is not a style number 0..{len(STYLES) - 1}")
    return style


class Model:
    """A hairstyle: scalp, hair tree of generalized cylinders, strands.

    Args (zero means the library's default, given in brackets):
        max_clusters: GC nodes in the hair tree [4096], 1..65535.
        max_strands: sampled strands [20000], 1..4194304.
        max_segments: segments per strand [64], 1..256.
        control_points: skeleton control points K of every cluster [8], 4..16.
        seed: seed of the model's random generator [1].
        undo_bytes: bytes of the undo journal [4 MiB], at most 1 GiB;
            UNDO_DISABLED for none.

    Raises ArgumentError for an invalid configuration (the message names the
    field and its range).
    """

    def __init__(
        self,
        max_clusters: int = 0,
        max_strands: int = 0,
        max_segments: int = 0,
        control_points: int = 0,
        seed: int = 1,
        undo_bytes: int = 0,
    ):
        d = _ffi.hair_ctx_desc()
        lib.hair_ctx_desc_init(byref(d))
        d.max_clusters = as_u32("max_clusters", max_clusters)
        d.max_strands = as_u32("max_strands", max_strands)
        d.max_segments = as_u32("max_segments", max_segments)
        d.control_points = as_u32("control_points", control_points)
        d.undo_bytes = as_u32("undo_bytes", undo_bytes)
        d.seed = as_u32("seed", seed, 0, 2**64 - 1)
        size = lib.hair_ctx_size(byref(d))
        if size == 0:
            why = lib.hair_ctx_desc_error(byref(d))
            raise ArgumentError("Model: " + (why.decode() if why else "invalid configuration"), function="hair_ctx_size")
        # The whole model lives in this block; it is freed when the last of
        # the Model and its strand views lets go of it.
        buf = ctypes.create_string_buffer(size)
        ctx = c_void_p()
        rc = lib.hair_ctx_init(byref(d), buf, size, byref(ctx))
        if rc != _ffi.HAIR_OK:
            why = lib.hair_ctx_desc_error(byref(d))
            raise error_for(rc, "hair_ctx_init: " + (why.decode() if why else _ffi.result_str(rc)), "hair_ctx_init")
        self._buf = buf
        self._base = ctypes.addressof(buf)
        self._size = size
        self._bytes = memoryview(buf).cast("B").toreadonly()
        self._ctx = ctx
        self._lock = threading.RLock()
        self._ref = weakref.ref(self)
        g = _ffi.hair_ctx_desc()
        lib.hair_ctx_get_desc(ctx, byref(g))
        self._K = g.control_points
        self._collider: Optional[Collider] = None  # held while attached (hair_collision_set)

    # ---- construction -------------------------------------------------------

    @classmethod
    def example(
        cls,
        seed: int = 1,
        roots: int = 30,
        children: int = 6,
        strands: int = 10000,
        segments: int = 40,
        update: bool = True,
        style: "str | int" = "default",
    ) -> "Model":
        """A new model holding the built-in style (the paper's Table 1 load).

        `roots` root clusters tiling the default scalp, laid along the head as
        the style combs them, each subdivided twice into `children` (30 x 6 x
        6 = 1080 leaves by default; the layered cut 30 x 5 x 5), and `strands`
        strands of `segments` segments. `style` picks a haircut of the
        gallery (STYLES: "default", "curly", "ponytail", "spikes", "bangs",
        "twists", "braid", "curly_ponytail", "layered"), made with the editing
        tools. Capacities are the defaults, raised where the style needs more.
        The strands are generated unless update is False. For another head,
        fit the scalp of a Model to it (and set its collider) and call
        build_example on it.
        """
        roots = as_u32("roots", roots)
        children = as_u32("children", children)
        strands = as_u32("strands", strands)
        segments = as_u32("segments", segments)
        need = roots * (1 + children + children * children)
        model = cls(
            max_clusters=max(4096, need),
            max_strands=max(20000, strands),
            max_segments=max(64, segments),
            seed=seed or 1,
        )
        model.build_example(seed=seed, roots=roots, children=children, strands=strands, segments=segments, style=style)
        if update:
            model.update()
        return model

    def build_example(
        self,
        seed: int = 1,
        roots: int = 30,
        children: int = 6,
        strands: int = 10000,
        segments: int = 40,
        style: "str | int" = "default",
    ) -> None:
        """Replaces this model with the built-in style (hair_example_build) on its
        scalp as it is (the default one, or one fitted to a head; with a
        collider set, the style lies on that head's mesh); see example()."""
        e = _ffi.hair_example_desc()
        lib.hair_example_desc_init(byref(e))
        e.style = style_number(style)
        e.seed = as_u32("seed", seed, 0, 2**64 - 1)
        e.roots = as_u32("roots", roots)
        e.children = as_u32("children", children)
        e.strands = as_u32("strands", strands)
        e.segments = as_u32("segments", segments)
        self._call(lib.hair_example_build, byref(e))

    # ---- plumbing --------------------------------------------------------------

    def _error(self, rc: int, fn: str, detail: Optional[str] = None) -> HairError:
        """The exception for a failed call; call with the lock held."""
        msg = ""
        if fn in _ffi.WRITES_MESSAGE:
            raw = lib.hair_ctx_message(self._ctx)
            msg = raw.decode("utf-8", "replace") if raw else ""
        if not msg:
            msg = f"{fn}: {detail}" if detail else f"{fn}: {_ffi.result_str(rc)}"
        return error_for(rc, msg, fn)

    def _call(self, fn: Any, *args: Any, detail: Optional[str] = None) -> None:
        with self._lock:
            rc = fn(self._ctx, *args)
            if rc:
                raise self._error(rc, fn.__name__, detail)

    def _cluster(self, handle: _ffi.hair_cluster) -> Optional["Cluster"]:
        return Cluster(self, handle.id) if handle.id else None

    @property
    def message(self) -> str:
        """The message of the last failed call on this model ("" when none)."""
        with self._lock:
            raw = lib.hair_ctx_message(self._ctx)
        return raw.decode("utf-8", "replace") if raw else ""

    @property
    def nbytes(self) -> int:
        """Bytes of the memory block the model lives in (hair_ctx_size)."""
        return self._size

    @property
    def config(self) -> ModelConfig:
        """The resolved capacities (defaults filled in)."""
        d = _ffi.hair_ctx_desc()
        with self._lock:
            lib.hair_ctx_get_desc(self._ctx, byref(d))
        return config_from_struct(d)

    @property
    def control_points(self) -> int:
        """K, the number of skeleton control points of every cluster."""
        return self._K

    def __repr__(self) -> str:
        s = self.stats
        return (
            f"<libhair.Model {s.clusters} clusters ({s.roots} roots, {s.leaves} leaves), "
            f"{s.owned_strands} strands x {s.segments} segments, hash {self.hash:#018x}>"
        )

    # ---- model ---------------------------------------------------------------------

    def clear(self) -> None:
        """Removes every cluster (all handles go stale), the density map and the partings; scalp, strand settings and RNG are kept."""
        with self._lock:
            lib.hair_model_clear(self._ctx)

    @property
    def hash(self) -> int:
        """64-bit FNV-1a hash of the model (scalp, tree, GCs, strand settings, RNG state, density map, partings)."""
        with self._lock:
            return int(lib.hair_model_hash(self._ctx))

    @property
    def stats(self) -> ModelStats:
        """Counts of clusters, strands and dirty leaves."""
        s = _ffi.hair_model_stats()
        with self._lock:
            lib.hair_model_get_stats(self._ctx, byref(s))
        return stats_from_struct(s)

    @property
    def scalp(self) -> "Scalp":
        """The scalp patch S(u, v): grid, eval."""
        return Scalp(self)

    # ---- tree ---------------------------------------------------------------------------

    @property
    def first_root(self) -> Optional["Cluster"]:
        with self._lock:
            return self._cluster(lib.hair_cluster_first_root(self._ctx))

    @property
    def roots(self) -> List["Cluster"]:
        """The root clusters, in order."""
        out = []
        with self._lock:
            h = lib.hair_cluster_first_root(self._ctx)
            while h.id:
                out.append(Cluster(self, h.id))
                h = lib.hair_cluster_next_sibling(self._ctx, h)
        return out

    def clusters(self) -> Iterator["Cluster"]:
        """Every cluster, depth first (a root, its sub-tree, the next root...)."""
        for root in self.roots:
            yield from root.walk()

    def leaves(self) -> List["Cluster"]:
        """Every leaf cluster (the clusters that own strands), depth first."""
        return [c for c in self.clusters() if c.is_leaf]

    def cluster(self, handle_id: int) -> "Cluster":
        """The Cluster of a raw handle id; StaleHandleError if it names no live cluster."""
        c = Cluster(self, as_u32("handle_id", handle_id))
        if not c.valid:
            raise StaleHandleError(f"cluster {handle_id:#x} is not a live cluster of this model", function="hair_cluster_valid")
        return c

    def create_root(
        self,
        center: Sequence[float],
        radius: float,
        offsets: Optional[Sequence[float]] = None,
        length: float = 20.0,
        straight: bool = False,
    ) -> "Cluster":
        """Creates a root cluster from a scalp contour (paper appendix A).

        Args:
            center: (u_c, v_c) in [0, 1]^2 on the scalp.
            radius: contour radius in scalp (u, v) units, (0, 1].
            offsets: 32 star-shape offsets at theta_i = 2 pi i / 32 (zeros: a circle);
                radius + offsets[i] must stay in (0, 1].
            length: skeleton length L in cm, (0, 1e4].
            straight: appendix A's straight skeleton along the scalp's normal
                (HAIR_ROOT_STRAIGHT); by default it is laid along the head and
                down under gravity instead, as hair falls.

        Roots are appended after the existing ones. Raises ArgumentError,
        CapacityError.
        """
        d = _ffi.hair_root_desc()
        lib.hair_root_desc_init(byref(d))
        contour = ScalpContour(
            center=center, radius=radius, offsets=np.zeros(_ffi.CONTOUR_SAMPLES, np.float32) if offsets is None else offsets
        )
        contour.fill(d.contour)
        d.length = as_float("length", length)
        d.flags = _ffi.ROOT_STRAIGHT if straight else 0
        out = _ffi.hair_cluster()
        self._call(lib.hair_cluster_create_root, byref(d), byref(out))
        return Cluster(self, out.id)

    # ---- strands -------------------------------------------------------------------------

    @property
    def strand_settings(self) -> StrandSettings:
        """Strand count, segments per strand, tip variation and sampling."""
        d = _ffi.hair_strand_desc()
        with self._lock:
            lib.hair_strands_get_desc(self._ctx, byref(d))
        return settings_from_struct(d)

    def configure_strands(
        self,
        count: Optional[int] = None,
        segments: Optional[int] = None,
        tip_variation: Optional[float] = None,
        sampling: Union[int, str, None] = None,
    ) -> None:
        """Sets the strand count and shape; None keeps the current value.

        Args:
            count: sampled strand roots, 0..max_strands. The roots are a
                low-discrepancy sequence: raising the count keeps the existing ones.
            segments: segments per strand S, 1..max_segments (S + 1 vertices).
            tip_variation: k in [0, 1]: each strand's length factor eta ~ U[1 - k, 1].
            sampling: "uv" (uniform in (u, v), the paper's) or "area" (uniform per
                cm^2 of scalp), or SAMPLING_UV / SAMPLING_AREA.
        Raises ArgumentError, CapacityError.
        """
        d = _ffi.hair_strand_desc()
        with self._lock:
            lib.hair_strands_get_desc(self._ctx, byref(d))
        if count is not None:
            d.count = as_u32("count", count)
        if segments is not None:
            d.segments = as_u32("segments", segments)
        if tip_variation is not None:
            d.tip_variation = as_float("tip_variation", tip_variation)
        if sampling is not None:
            if isinstance(sampling, str):
                if sampling not in _SAMPLING_NAMES:
                    raise ArgumentError(f"sampling = {sampling!r} must be 'uv' or 'area'")
                d.sampling = _SAMPLING_NAMES[sampling]
            else:
                d.sampling = as_u32("sampling", sampling, -(2**31), 2**31 - 1)
        self._call(lib.hair_strands_configure, byref(d))

    def invalidate(self) -> None:
        """Marks every strand for regeneration by the next update."""
        with self._lock:
            lib.hair_strands_invalidate(self._ctx)

    def update(self, threads: int = 1) -> int:
        """Regenerates the strands of the dirty leaves; returns the strand count.

        With threads > 1 the strands are split into that many disjoint ranges
        regenerated in parallel (hair_update_prepare / _range / _finish). Views
        of the strands read the new positions afterwards.
        """
        threads = as_u32("threads", threads, 1, 256)
        if threads == 1:
            self._call(lib.hair_update)
            return self.strand_count
        n = c_uint32()
        with self._lock:
            rc = lib.hair_update_prepare(self._ctx, byref(n))
            if rc:
                raise self._error(rc, "hair_update_prepare")
            count = n.value
            results = [0] * threads
            try:

                def work(i: int) -> None:
                    first = count * i // threads
                    end = count * (i + 1) // threads
                    results[i] = lib.hair_update_range(self._ctx, first, end - first)

                workers = [threading.Thread(target=work, args=(i,)) for i in range(1, threads)]
                started = []
                try:
                    for w in workers:
                        w.start()
                        started.append(w)
                    work(0)
                finally:
                    # every range must be done before finish, whatever happened
                    for w in started:
                        while w.is_alive():
                            w.join(0.05)
            finally:
                rc_finish = lib.hair_update_finish(self._ctx)
            for rc in results:
                if rc:
                    raise self._error(rc, "hair_update_range")
            if rc_finish:
                raise self._error(rc_finish, "hair_update_finish")
        return count

    def _view(self) -> _ffi.hair_strands_view:
        v = _ffi.hair_strands_view()
        with self._lock:
            lib.hair_strands_get_view(self._ctx, byref(v))
        return v

    @property
    def strand_count(self) -> int:
        """Output strands (with an owner) as of the last update."""
        return self._view().strand_count

    @property
    def strand_shape(self) -> Tuple[int, int]:
        """(strand_count, vertices_per_strand) of the strand buffer, read together."""
        v = self._view()
        return v.strand_count, v.vertices_per_strand

    @property
    def vertices_per_strand(self) -> int:
        """S + 1: vertex 0 is the root on the scalp."""
        return self._view().vertices_per_strand

    @property
    def strands(self) -> np.ndarray:
        """The strand buffer, without a copy: float32, shape (strands, segments + 1, 3), cm.

        A read-only numpy view of the model's own memory, sorted by owner
        cluster; vertex 0 of each strand is its root on the scalp. Its contents
        are those of the latest update: the next update (or configuration
        change) rewrites them, so take ``.copy()`` to keep them. The view holds
        the model's memory alive: it stays safe to read after the Model is gone.
        """
        v = self._view()
        shape = (v.strand_count, v.vertices_per_strand, 3)
        if v.strand_count == 0:
            return self._array(0, 0, shape)
        offset = (v.positions or 0) - self._base
        return self._array(offset, v.strand_count * v.vertices_per_strand * 3, shape)

    def _array(self, offset: int, count: int, shape: Tuple[int, ...]) -> np.ndarray:
        """float32 view of count floats at offset in the model's block (read-only, no copy)."""
        nbytes = 4 * count
        if offset < 0 or offset + nbytes > self._size:
            raise HairError(f"strand buffer [{offset}, {offset + nbytes}) lies outside the model's block of {self._size} bytes")
        # a read-only memoryview of the ctypes buffer: the array's base chain
        # holds the buffer, and nobody can make the array writable again
        return np.frombuffer(self._bytes[offset : offset + nbytes], dtype=np.float32).reshape(shape)

    def strand_info(self, index: int) -> StrandInfo:
        """Root, owner and (r, theta, eta) of output strand index (0..strand_count-1)."""
        index = as_u32("index", index)
        out = _ffi.hair_strand_info()
        with self._lock:
            rc = lib.hair_strand_get_info(self._ctx, index, byref(out))
            if rc:
                n = self._view().strand_count
                raise self._error(rc, "hair_strand_get_info", f"strand index {index} is outside 0..{n - 1}" if n else "there are no strands (call update())")
        return StrandInfo(
            index=index,
            sample=out.sample,
            owner=Cluster(self, out.owner.id),
            root_uv=(out.root_uv[0], out.root_uv[1]),
            r=out.r,
            theta=out.theta,
            eta=out.eta,
        )

    def find_owner(self, u: float, v: float) -> Tuple["Cluster", float, float]:
        """FINDOWNEROFHAIRSTRAND for scalp point (u, v): (owner leaf, r, theta).

        r is relative to the owner's scalp contour (1 on the contour), theta in
        radians. Raises NotFoundError when the point is bald.
        """
        u = as_float("u", u, finite=True)
        v = as_float("v", v, finite=True)
        owner = _ffi.hair_cluster()
        r = c_float()
        theta = c_float()
        with self._lock:
            rc = lib.hair_strands_find_owner(self._ctx, u, v, byref(owner), byref(r), byref(theta))
            if rc:
                raise self._error(rc, "hair_strands_find_owner", f"no cluster owns scalp point ({u:g}, {v:g})" if rc == _ffi.HAIR_E_NOT_FOUND else None)
        return Cluster(self, owner.id), r.value, theta.value


    # ---- head, collision and scalp fitting (paper §4.2, §5.4) ---------------------------

    @property
    def collider(self) -> Optional["Collider"]:
        """The Collider attached with set_collider (None when none)."""
        return self._collider

    def set_collider(self, collider: Optional["Collider"], strands: bool = True, skeletons: bool = True) -> None:
        """Attaches a head's closest point transform (hair_collision_set); None detaches.

        strands: every update pushes strand vertices 1..S out of the head
        (eq. 6); skeletons: edits push control points k >= 1 of the edited
        cluster and its followers out. The model holds the Collider while it
        is attached. Every strand is regenerated by the next update.
        """
        flags = 0
        if collider is not None:
            if not isinstance(collider, Collider):
                raise ArgumentError(f"collider must be a libhair.Collider or None, got {type(collider).__name__}")
            flags = (_ffi.COLLIDE_STRANDS if strands else 0) | (_ffi.COLLIDE_SKELETONS if skeletons else 0)
        with self._lock:
            self._call(lib.hair_collision_set, collider._cpt if collider is not None else None, flags)
            self._collider = collider if flags else None

    def fit_scalp(
        self,
        mesh: Mesh,
        cols: int = 9,
        rows: int = 9,
        center: Sequence[float] = (0.0, 0.0, 0.0),
        front: Optional[float] = None,
        back: Optional[float] = None,
        side: Optional[float] = None,
        offset: float = 0.0,
        points: Any = None,
    ) -> None:
        """Wraps the scalp patch over a head mesh (hair_scalp_fit, paper §4.2).

        Control point (i, j) is cast from center (cm) and placed at the ray's
        first hit, lifted by offset cm (0..10) along the mesh normal; u runs
        across the head from -x to +x over side radians each way (0..pi/2,
        default 80 degrees), v from front radians above the horizontal at the
        forehead hairline (default 30 degrees) over the crown to back radians
        below it at the nape (default 35 degrees). With points, an array
        (rows, cols, 3) of picked points, each is projected to its closest
        point on the mesh instead. The grid stays editable (Model.scalp.grid).
        """
        if not isinstance(mesh, Mesh):
            raise ArgumentError(f"mesh must be a libhair.Mesh, got {type(mesh).__name__}")
        d = _ffi.hair_scalp_fit_desc()
        lib.hair_scalp_fit_desc_init(byref(d))
        pts = None
        if points is not None:
            try:
                pts = np.ascontiguousarray(np.asarray(points, dtype=np.float32))
            except (TypeError, ValueError) as e:
                raise ArgumentError(f"points must be an array of numbers: {e}") from None
            if pts.ndim != 3 or pts.shape[2] != 3:
                raise ArgumentError(f"points must have shape (rows, cols, 3), got {pts.shape}")
            rows, cols = pts.shape[0], pts.shape[1]
            d.points = pts.ctypes.data
        d.cols = as_u32("cols", cols)
        d.rows = as_u32("rows", rows)
        c = as_array("center", center, (3,))
        d.center[0], d.center[1], d.center[2] = (float(x) for x in c)
        if front is not None:
            d.front = as_float("front", front)
        if back is not None:
            d.back = as_float("back", back)
        if side is not None:
            d.side = as_float("side", side)
        d.offset = as_float("offset", offset)
        self._call(lib.hair_scalp_fit, mesh._mesh, byref(d))

    # ---- rendering passes (paper §6) ---------------------------------------------------------

    @property
    def strands_serial(self) -> int:
        """Counts the updates that changed the strand buffer (hair_strands_serial), for caches."""
        with self._lock:
            return int(lib.hair_strands_serial(self._ctx))

    def shade(self, *args: Any, **kwargs: Any) -> np.ndarray:
        """Kajiya-Kay colours of every strand vertex: (strands, S + 1, 3) float32; see libhair.render.shade.

        Keywords: eye, light (toward the key light), light_color, ambient,
        diffuse, specular, shininess, base_color, color_map (H, W, 3),
        transmittance (strands, S + 1) or shadow (a built Shadow) for the
        key light, fills (up to three libhair.Light).
        """
        return _render.shade(self, *args, **kwargs)

    def order(self, *args: Any, **kwargs: Any) -> np.ndarray:
        """Segment ids far to near (hair_order_segments): (count,) uint32; see libhair.render.order.

        order(eye, view_dir, bins=2048, lod=None); an id is strand * S + first vertex.
        """
        return _render.order(self, *args, **kwargs)

    def render(self, *args: Any, **kwargs: Any) -> np.ndarray:
        """The software preview, as `hair render`: (height, width, 4) float32; see libhair.render.render.

        render(width=512, height=512, camera=Camera(), light=(0.3, 0.8, 0.52),
        shadows=True, deep=False, head=None (a Mesh), lod=LOD(alpha=0.4),
        background, head_color, bins=2048, update=True, light_color=(1, 1, 1),
        fills=() (libhair.Light), threads=None (every core), **shade keywords).
        """
        return _render.render(self, *args, **kwargs)

    # ---- scalp space: the density map and partings (through libhair.scalp_space) ---------------

    @property
    def density(self) -> np.ndarray:
        """The density map: a (128, 128) float32 copy in [0, 1], density[j, i] at scalp
        (u, v) = ((i + 0.5) / 128, (j + 0.5) / 128); 1 everywhere is no map.

        A root grows a strand where its own low-discrepancy threshold lies
        below the density, so a region of density d keeps a fraction d of its
        roots and 0 is bald. Assigning an array sets it (one undo step).
        """
        return _scalp_space.get_density(self)

    @density.setter
    def density(self, values: Any) -> None:
        _scalp_space.set_density(self, values)

    def clear_density(self) -> None:
        """The density map back to 1 everywhere: no map (one undo step)."""
        self._call(lib.hair_density_clear)

    @property
    def has_density(self) -> bool:
        """Whether the density map thins the roots anywhere (some value below 1)."""
        with self._lock:
            return bool(lib.hair_density_is_set(self._ctx))

    def density_at(self, u: float, v: float) -> float:
        """The density at scalp (u, v), bilinear between cell centres."""
        return _scalp_space.density_at(self, u, v)

    def density_stroke(self, radius: float = 0.05, value: float = 0.0, strength: float = 1.0,
                       falloff: str = "smooth") -> "_scalp_space.DensityStroke":
        """A stroke painting the density map (one undo step), as a context manager::

            with model.density_stroke(radius=0.08, value=0.0) as s:
                s.dab(0.4, 0.5)
                s.dab(0.45, 0.52, pressure=0.5)

        radius in scalp units (0, 1]; value the density painted [0, 1];
        strength the weight at the brush centre [0, 1]; falloff "smooth",
        "linear", "sphere", "sharp" or "constant". See DensityStroke.
        """
        return _scalp_space.DensityStroke(self, radius, value, strength, falloff)

    @property
    def partings(self) -> List[np.ndarray]:
        """Every parting: (N, 2) float32 arrays of scalp (u, v) points (copies).

        A parting is a polyline hair ownership never crosses: a strand is
        owned only by a leaf whose scalp contour centre lies on its side.
        """
        return _scalp_space.partings(self)

    def parting(self, index: int) -> np.ndarray:
        """Parting `index`'s (N, 2) points."""
        return _scalp_space.parting(self, index)

    def add_parting(self, points: Any) -> int:
        """Adds a parting through (N, 2) scalp points in [0, 1]^2, 2 <= N <= 64; returns its number."""
        return _scalp_space.add_parting(self, points)

    def set_parting(self, index: int, points: Any) -> None:
        """Moves parting `index` onto new (N, 2) points."""
        _scalp_space.set_parting(self, index, points)

    def remove_parting(self, index: int) -> None:
        """Removes parting `index`; the later ones move down by one."""
        _scalp_space.remove_parting(self, index)

    def parting_between(self, a: Sequence[float], b: Sequence[float]) -> Optional[int]:
        """The first parting the scalp segment from a to b crosses, or None."""
        return _scalp_space.parting_between(self, a, b)

    # ---- model files and exports (through libhair.files) -------------------------------------

    def to_bytes(self) -> bytes:
        """The model as the bytes of a model file (libhair.save_model; docs/model-format.md).

        Deterministic and checksummed: scalp, tree, colours, strand settings
        and random state; no undo history and no strand buffer (the next
        update regenerates it bit for bit).
        """
        from . import files

        return files.save_model(self)

    def load_bytes(self, data: Union[bytes, bytearray, memoryview]) -> None:
        """Replaces this model with a model file's (libhair.load_model_into); unchanged on failure.

        The file must have this model's control points and fit its
        capacities. The undo history is cleared, and Cluster objects of this
        model from before must not be used (clusters get their saved handles
        back, which may alias former ones). Raises libhair.FormatError (the
        message names the field and byte offset), ArgumentError, CapacityError.
        """
        from . import files

        files.load_model_into(self, _as_bytes("data", data))

    @classmethod
    def from_bytes(cls, data: Union[bytes, bytearray, memoryview], undo_bytes: int = 0) -> "Model":
        """A new Model holding a model file's model, sized for it (libhair.load_model)."""
        from . import files

        return files.load_model(_as_bytes("data", data), undo_bytes=undo_bytes)

    def save(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the model file (to_bytes) to path atomically: a temporary file in
        the same folder, flushed and fsync'd, then os.replace (a crash leaves the
        old file or the new one, never a part of one)."""
        from . import files

        files.write_atomic(path, self.to_bytes())

    @classmethod
    def load(cls, path: Union[str, "os.PathLike[str]"], undo_bytes: int = 0) -> "Model":
        """A new Model from a model file (from_bytes of its contents)."""
        with open(os.fspath(path), "rb") as f:
            return cls.from_bytes(f.read(), undo_bytes=undo_bytes)

    def export_bytes(
        self,
        format: str,
        strands: int = 0,
        segments: int = 0,
        scale: float = 1.0,
        width: float = 0.01,
        up: str = "y",
        info: Optional[str] = None,
        update: bool = True,
    ) -> bytes:
        """The strands as another tool's file (libhair.export, hair_export): format
        "hair" (cyHair), "usda" (USD BasisCurves), "tfx" (TressFX 4.0) or "obj"
        (polylines); "hairmodel" gives to_bytes().

        strands: keep the strands whose root sample index is below this (an
        even subset of the scalp; 0 = all); segments: resample each strand to
        this many (Catmull-Rom; 0 = as generated); scale multiplies positions
        (0.01: metres); width: strand width in cm; up: "y" or "z"; info: text
        for the file's header. The strands are updated first unless update is
        False (then they must be up to date: StateError otherwise).
        """
        from . import files

        if str(format).lower().lstrip(".") in ("hairmodel", "model"):
            return self.to_bytes()
        return files.export(self, format, strands=strands, segments=segments, scale=scale, width=width, up=up, info=info, update=update)

    def export(self, path: Union[str, "os.PathLike[str]"], format: Optional[str] = None, **options: Any) -> None:
        """Writes export_bytes(format, **options) to path atomically; the format
        comes from the extension (.hair, .usda, .tfx, .obj, .hairmodel) unless given."""
        from . import files

        p = os.fspath(path)
        if format is None:
            format = os.path.splitext(p)[1]
            if not format:
                raise ArgumentError(f"{p}: no extension to tell the format by (.hair, .usda, .tfx, .obj, .hairmodel)")
        files.write_atomic(p, self.export_bytes(format, **options))

    # ---- undo (every change of the model is one step) ---------------------------------

    def undo(self) -> None:
        """Undoes the last change, byte for byte (handles included); StateError if there is none."""
        self._call(lib.hair_undo)

    def redo(self) -> None:
        """Re-applies the last undone change; StateError if there is none."""
        self._call(lib.hair_redo)

    @property
    def undo_state(self) -> UndoState:
        """Steps that can be undone and redone, and the journal's bytes."""
        u = _ffi.hair_undo_state()
        with self._lock:
            lib.hair_undo_get_state(self._ctx, byref(u))
        return undo_from_struct(u)

    def undo_clear(self) -> None:
        """Forgets the undo and redo history."""
        with self._lock:
            lib.hair_undo_clear(self._ctx)

    @property
    def edit_open(self) -> bool:
        """True between Cluster.edit() and the end (or cancel) of that edit."""
        with self._lock:
            return bool(lib.hair_edit_is_open(self._ctx))

    # ---- brush strokes on the hair tree (libhair.brush) -------------------------------

    def brush(self, tool: "str | int", depth: "int | str" = 0, radius: float = 2.0, strength: float = 0.5, **options: Any) -> "Brush":
        """Opens a brush stroke (libhair.brush.Brush), a context manager taking samples.

        tool: "comb", "length", "cut", "puff", "smooth", "clump" or "frizz";
        depth: the clusters of that depth (and the leaves above it), or
        "leaves"; radius in cm (or pixels with camera= and viewport_height=);
        strength in [-1, 1] (negative inverts length, puff, clump and frizz).
        options: falloff ("smooth", "linear", "sphere", "sharp",
        "constant"), root_stiffness, move_root (comb: the roots slide
        over the scalp, their scalp contours with them), cut_line, symmetry
        (mirror every sample onto the mirror clusters across the head), frizz (a
        libhair.Frizz the frizz brush paints toward), camera (libhair.Camera),
        viewport_height. Raises ArgumentError (naming the field) or
        StateError (an edit, a stroke or an update is open).

            with model.brush("comb", depth=0, radius=3) as b:
                b.stroke(points)
        """
        from .brush import Brush

        return Brush(self, tool, depth=depth, radius=radius, strength=strength, **options)

    def brush_unmirrored(self) -> List["Cluster"]:
        """The clusters the open or the last brush stroke brushed that have no
        mirror (hair_brush_unmirrored); [] without symmetry, and after any
        change of the model since that stroke."""
        with self._lock:
            n = lib.hair_brush_unmirrored(self._ctx, None, 0)
            out = (_ffi.hair_cluster * max(n, 1))()
            n = min(n, lib.hair_brush_unmirrored(self._ctx, out, n))
        return [Cluster(self, h.id) for h in out[:n]]

    def mirror_plane(self) -> np.ndarray:
        """The head's sagittal plane (hair_scalp_mirror_plane) as (nx, ny, nz, d):
        the points p with n . p = d, from the scalp's frame (u across the head);
        x = 0 on the default scalp."""
        plane = (c_float * 4)()
        with self._lock:
            lib.hair_scalp_mirror_plane(self._ctx, plane)
        return np.array(plane, np.float32)

    @property
    def brush_open(self) -> bool:
        """True between Model.brush() and the end (or cancel) of that stroke."""
        with self._lock:
            return bool(lib.hair_brush_is_open(self._ctx))

    # ---- selection (paper §5.3); depth_limit: only depth < limit, 0 = every depth -------

    def _handles(self, name: str, clusters: Iterable["Cluster"]) -> Any:
        """A ctypes array of the handles of clusters of this model."""
        items = list(clusters)
        for i, c in enumerate(items):
            if not isinstance(c, Cluster):
                raise ArgumentError(f"{name}[{i}] must be a libhair.Cluster, got {type(c).__name__}")
            if c._ref is not self._ref:
                raise ArgumentError(f"{name}[{i}] (cluster {c.id:#x}) belongs to another model")
        arr = (_ffi.hair_cluster * max(len(items), 1))()
        for i, c in enumerate(items):
            arr[i].id = c.id
        return arr, len(items)

    def _select(self, fn: Any, *args: Any) -> List["Cluster"]:
        cap = self.config.max_clusters
        out = (_ffi.hair_cluster * cap)()
        n = c_uint32()
        with self._lock:
            rc = fn(self._ctx, *args, out, cap, byref(n))
            if rc:
                raise self._error(rc, fn.__name__)
        return [Cluster(self, h.id) for h in out[: min(n.value, cap)]]

    def select_ray(self, origin: Sequence[float], direction: Sequence[float], radius: float, depth_limit: int = 0) -> Pick:
        """The control point nearest to the ray origin + s direction (s >= 0) within radius cm.

        Ties go to the point nearer along the ray. Raises NotFoundError when no
        control point is within radius.
        """
        o = as_array("origin", origin, (3,), finite=True)
        d = as_array("direction", direction, (3,), finite=True)
        if not np.any(d):
            raise ArgumentError("direction must not be zero")
        radius = as_float("radius", radius, finite=True)
        if not radius > 0:
            raise ArgumentError(f"radius = {radius} must be > 0")
        depth_limit = as_u32("depth_limit", depth_limit)
        pick = _ffi.hair_pick()
        with self._lock:
            rc = lib.hair_select_ray(self._ctx, (c_float * 3)(*o.tolist()), (c_float * 3)(*d.tolist()), radius, depth_limit, byref(pick))
            if rc:
                raise self._error(rc, "hair_select_ray", f"no control point within {radius:g} cm of the ray" if rc == _ffi.HAIR_E_NOT_FOUND else None)
        return Pick(Cluster(self, pick.cluster.id), pick.control_point, pick.distance, pick.ray_t)

    def select_sphere(self, center: Sequence[float], radius: float, depth_limit: int = 0) -> List["Cluster"]:
        """Clusters with a control point inside the sphere (cm)."""
        c = as_array("center", center, (3,), finite=True)
        radius = as_float("radius", radius, finite=True)
        if radius < 0:
            raise ArgumentError(f"radius = {radius} must be >= 0")
        return self._select(lib.hair_select_sphere, (c_float * 3)(*c.tolist()), radius, as_u32("depth_limit", depth_limit))

    def select_rect(self, u0: float, v0: float, u1: float, v1: float, depth_limit: int = 0) -> List["Cluster"]:
        """Clusters whose scalp contour centre lies in the (u, v) rectangle (corners in any order)."""
        box = [as_float(n, x, finite=True) for n, x in (("u0", u0), ("v0", v0), ("u1", u1), ("v1", v1))]
        return self._select(lib.hair_select_rect, *box, as_u32("depth_limit", depth_limit))

    def select_lasso(self, uv: Any, depth_limit: int = 0) -> List["Cluster"]:
        """Clusters whose scalp contour centre lies inside the polygon uv, shape (N, 2), 3..4096 points."""
        try:
            a = np.ascontiguousarray(np.asarray(uv, dtype=np.float32))
        except (TypeError, ValueError) as e:
            raise ArgumentError(f"uv must be an array of numbers: {e}") from None
        if a.ndim != 2 or a.shape[1] != 2 or not 3 <= a.shape[0] <= 4096:
            raise ArgumentError(f"uv must have shape (N, 2) with 3 <= N <= 4096, got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ArgumentError("uv has a value that is not finite")
        return self._select(lib.hair_select_lasso, a.ctypes.data_as(ctypes.POINTER(c_float)), a.shape[0], as_u32("depth_limit", depth_limit))


class Scalp:
    """The scalp: a tensor-product Catmull-Rom patch S(u, v) over a cols x rows grid (paper §4.2)."""

    __slots__ = ("_model",)

    def __init__(self, model: Model):
        self._model = model

    def _size(self) -> Tuple[int, int]:
        cols, rows = c_uint32(), c_uint32()
        m = self._model
        with m._lock:
            lib.hair_scalp_get_grid(m._ctx, byref(cols), byref(rows), None, 0)
        return cols.value, rows.value

    @property
    def cols(self) -> int:
        return self._size()[0]

    @property
    def rows(self) -> int:
        return self._size()[1]

    @property
    def grid(self) -> np.ndarray:
        """A copy of the control points, shape (rows, cols, 3), cm: grid[j, i] is point (i, j).

        u runs along i (columns), v along j (rows); the patch interpolates the
        grid: S(i / (cols - 1), j / (rows - 1)) = grid[j, i].
        """
        m = self._model
        pts = np.empty(_ffi.MAX_SCALP_GRID * _ffi.MAX_SCALP_GRID * 3, np.float32)
        cols, rows = c_uint32(), c_uint32()
        with m._lock:
            rc = lib.hair_scalp_get_grid(m._ctx, byref(cols), byref(rows), pts.ctypes.data_as(ctypes.POINTER(c_float)), pts.size)
            if rc:
                raise m._error(rc, "hair_scalp_get_grid")
        return pts[: rows.value * cols.value * 3].reshape(rows.value, cols.value, 3).copy()

    @grid.setter
    def grid(self, points: Any) -> None:
        self.set_grid(points)

    def set_grid(self, points: Any) -> None:
        """Installs a grid of shape (rows, cols, 3), 3..32 each; order it so the normal points out.

        Every sampled strand root moves with the scalp and every strand is
        regenerated by the next update; cluster skeletons are not moved.
        """
        try:
            a = np.asarray(points, dtype=np.float32)
        except (TypeError, ValueError) as e:
            raise ArgumentError(f"scalp grid must be an array of numbers: {e}") from None
        if a.ndim != 3 or a.shape[2] != 3:
            raise ArgumentError(f"scalp grid must have shape (rows, cols, 3), got {a.shape}")
        a = np.ascontiguousarray(a)
        rows, cols = a.shape[0], a.shape[1]
        self._model._call(lib.hair_scalp_set_grid, cols, rows, a.ctypes.data_as(ctypes.POINTER(c_float)))

    def set_default(self) -> None:
        """The default scalp: 9 x 9 points on a 9 cm sphere over the top and back of the head."""
        self._model._call(lib.hair_scalp_set_default)

    def eval(self, u: float, v: float) -> Tuple[np.ndarray, np.ndarray]:
        """(S(u, v), unit outward normal), cm; u and v are clamped to [0, 1]."""
        u = as_float("u", u, finite=True)
        v = as_float("v", v, finite=True)
        pos = (c_float * 3)()
        nrm = (c_float * 3)()
        m = self._model
        with m._lock:
            rc = lib.hair_scalp_eval(m._ctx, u, v, pos, nrm)
            if rc:
                raise m._error(rc, "hair_scalp_eval")
        return np.array(pos, np.float32), np.array(nrm, np.float32)
