"""The density map and partings in scalp space (hair.h, section "scalp").

The density map is a (DENSITY_MAP_SIZE, DENSITY_MAP_SIZE) float32 array in
[0, 1]: map[j, i] is the density at the centre of cell (i, j), scalp
(u, v) = ((i + 0.5) / 128, (j + 0.5) / 128), bilinear in between; 1
everywhere is no map. It thins the sampled roots (a region of density d
keeps a fraction d of them, 0 is bald) and is painted by strokes
(:class:`DensityStroke`), each one undo step.

A parting is an (N, 2) float32 array of scalp (u, v) points, 2 <= N <=
MAX_PARTING_POINTS, each in [0, 1]: a polyline that hair ownership never
crosses. Model.add_parting, set_parting, remove_parting change them (one undo
step each); Model.partings lists them.

These functions take the Model; its methods of the same names call them.
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_float
from typing import TYPE_CHECKING, Any, List, Optional

import numpy as np

from . import _ffi
from ._ffi import lib
from .brush import falloff_number  # the cluster brushes' curves (HAIR_FALLOFF_*)
from .errors import ArgumentError, StateError
from .values import as_float

if TYPE_CHECKING:  # pragma: no cover
    from .model import Model

MAP_SIZE = _ffi.DENSITY_MAP_SIZE



def _floats(a: np.ndarray) -> Any:
    return a.ctypes.data_as(ctypes.POINTER(c_float))


# ---- the density map ----------------------------------------------------------------


def get_density(model: "Model") -> np.ndarray:
    """A copy of the map, shape (128, 128) float32, indexed [v row, u column]."""
    out = np.empty(_ffi.DENSITY_MAP_CELLS, np.float32)
    with model._lock:
        rc = lib.hair_density_get(model._ctx, _floats(out), out.size)
        if rc:
            raise model._error(rc, "hair_density_get")
    return out.reshape(MAP_SIZE, MAP_SIZE)


def set_density(model: "Model", values: Any) -> None:
    """Sets the whole map from a (128, 128) array of values in [0, 1] (one undo step).

    Raises ArgumentError for another shape or a value outside [0, 1] (the
    message names the cell and its value)."""
    try:
        a = np.asarray(values, dtype=np.float32)
    except (TypeError, ValueError) as e:
        raise ArgumentError(f"density map must be an array of numbers: {e}") from None
    if a.shape != (MAP_SIZE, MAP_SIZE):
        raise ArgumentError(f"density map must have shape ({MAP_SIZE}, {MAP_SIZE}), got {a.shape}")
    a = np.ascontiguousarray(a)
    model._call(lib.hair_density_set, _floats(a), a.size)


def density_at(model: "Model", u: float, v: float) -> float:
    """The map's density at scalp (u, v), bilinear; u and v are clamped to [0, 1]."""
    u = as_float("u", u, finite=True)
    v = as_float("v", v, finite=True)
    out = c_float()
    with model._lock:
        rc = lib.hair_density_eval(model._ctx, u, v, byref(out))
        if rc:
            raise model._error(rc, "hair_density_eval")
    return out.value


class DensityStroke:
    """One stroke painting the density map, one undo step (hair_density_stroke_*).

    Use as a context manager: the stroke ends when the block ends, and is
    cancelled (the map put back bit for bit) when the block raises::

        with model.density_stroke(radius=0.08, value=0.0) as s:
            for u, v in path:
                s.dab(u, v)
                model.update()   # the strands follow as it paints

    Each dab gives the cells within `radius` (scalp units) of (u, v) the
    weight strength x pressure x falloff; a cell ends at the lerp from its
    value at the stroke's start toward `value` by the largest weight any dab
    gave it, so painting over a place again adds nothing.
    """

    def __init__(self, model: "Model", radius: float = 0.05, value: float = 0.0, strength: float = 1.0, falloff: str = "smooth"):
        falloff_code = falloff_number(falloff)
        d = _ffi.hair_density_stroke_desc()
        lib.hair_density_stroke_desc_init(byref(d))
        d.radius = as_float("radius", radius)
        d.value = as_float("value", value)
        d.strength = as_float("strength", strength)
        d.falloff = falloff_code
        self._model = model
        self._desc = d
        self._open = False

    def begin(self) -> "DensityStroke":
        """Opens the stroke (the model is busy until end or cancel)."""
        if self._open:
            raise StateError("DensityStroke.begin: this stroke is open already")
        self._model._call(lib.hair_density_stroke_begin, byref(self._desc))
        self._open = True
        return self

    def dab(self, u: float, v: float, pressure: float = 1.0) -> None:
        """One dab centred at scalp (u, v), pressure in [0, 1] scaling the strength."""
        if not self._open:
            raise StateError("DensityStroke.dab: the stroke is not open (use it in a with block, or begin())")
        self._model._call(lib.hair_density_stroke_step, as_float("u", u), as_float("v", v), as_float("pressure", pressure))

    def end(self) -> None:
        """Closes the stroke as one undo step (none when it changed nothing)."""
        if self._open:
            self._open = False
            self._model._call(lib.hair_density_stroke_end)

    def cancel(self) -> None:
        """Puts the map back as it was at begin, bit for bit."""
        if self._open:
            self._open = False
            self._model._call(lib.hair_density_stroke_cancel)

    @property
    def open(self) -> bool:
        return self._open

    def __enter__(self) -> "DensityStroke":
        return self.begin()

    def __exit__(self, kind: Any, value: Any, tb: Any) -> None:
        if kind is None:
            self.end()
        else:
            self.cancel()


# ---- partings ------------------------------------------------------------------------


def _points(name: str, points: Any) -> np.ndarray:
    try:
        a = np.asarray(points, dtype=np.float32)
    except (TypeError, ValueError) as e:
        raise ArgumentError(f"{name} must be an array of numbers: {e}") from None
    if a.ndim != 2 or a.shape[1] != 2:
        raise ArgumentError(f"{name} must have shape (N, 2) of scalp (u, v) points, got {a.shape}")
    return np.ascontiguousarray(a)


def partings(model: "Model") -> List[np.ndarray]:
    """Every parting's points, in their order: (N, 2) float32 arrays (copies)."""
    with model._lock:
        count = lib.hair_parting_count(model._ctx)
    return [parting(model, i) for i in range(count)]


def parting(model: "Model", index: int) -> np.ndarray:
    """Parting `index`'s points, an (N, 2) float32 copy; IndexError past the last."""
    out = np.empty((_ffi.MAX_PARTING_POINTS, 2), np.float32)
    if isinstance(index, bool) or not isinstance(index, int) or index < 0:
        raise IndexError(f"parting index {index!r} is not a parting number")
    with model._lock:
        n = lib.hair_parting_get(model._ctx, index, _floats(out), _ffi.MAX_PARTING_POINTS)
        count = lib.hair_parting_count(model._ctx)
    if n < 0:
        raise IndexError(f"parting {index}: the model has {count} parting{'' if count == 1 else 's'}")
    return out[:n].copy()


def add_parting(model: "Model", points: Any) -> int:
    """Adds a parting through (N, 2) scalp points; returns its number (one undo step)."""
    a = _points("parting", points)
    index = ctypes.c_uint32()
    model._call(lib.hair_parting_add, _floats(a), a.shape[0], byref(index))
    return index.value


def set_parting(model: "Model", index: int, points: Any) -> None:
    """Moves parting `index` onto new (N, 2) points (one undo step)."""
    a = _points("parting", points)
    model._call(lib.hair_parting_set, index, _floats(a), a.shape[0])


def remove_parting(model: "Model", index: int) -> None:
    """Removes parting `index`; the later ones move down by one (one undo step)."""
    model._call(lib.hair_parting_remove, index)


def parting_between(model: "Model", a: Any, b: Any) -> Optional[int]:
    """The first parting the scalp segment a-b crosses, or None."""
    p = [as_float("a[0]", a[0], True), as_float("a[1]", a[1], True), as_float("b[0]", b[0], True), as_float("b[1]", b[1], True)]
    with model._lock:
        k = lib.hair_parting_between(model._ctx, *p)
    return None if k == _ffi.HAIR_E_NOT_FOUND else int(k)
