"""Hair made elsewhere as an editable hair tree (hair_fit, the paper's §8).

    import libhair
    strands = libhair.import_strands(open("hair.tfx", "rb").read())
    model, report = libhair.fit(strands, head=None, tolerance=0.0)
    print(report.mean_rel, report.p95_rel, report.leaves)
    with model.roots[0].edit(control_point=model.control_points - 1, whole=True) as e:
        e.move(0, -2, 1)                 # the whole lock follows

The model's strand i is the i-th strand fitted (report.sample maps input
strands to them); the report compares every input strand with its
regenerated strand after arc-length resampling.
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_float, c_void_p
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, StateError, error_for
from .files import ReferenceStrands
from .mesh import Mesh
from .model import Model
from .values import as_float, as_u32

STATUS_NAMES = ("fitted", "one vertex", "zero length", "not finite", "far from the scalp")


class FitReport:
    """The fit's error report (hair_fit_report).

    Whole: strands, fitted, left_out (dict reason -> count), clusters, roots,
    leaves, max_depth, owner_mismatches, control_points, segments, tolerance,
    mean_length, mean, p95, max (cm: mean and 95th percentile of the strands'
    mean errors, the largest vertex distance), mean_rel, p95_rel, max_rel (the
    same over mean_length), root_distance_mean, root_distance_max, far_roots
    (fitted strands whose root lay farther than 10% of the median strand
    length from the scalp: moved onto it, the move part of their error).

    Per input strand, numpy arrays: status (HAIR_FIT_*), sample (the model's
    strand, -1 when left out), leaf (cluster handle id, 0 when left out),
    length, root_distance, strand_mean, strand_p95, strand_max (cm).

    Per cluster (pre-order): clusters_list, dicts with cluster (handle id),
    depth, strands, mean_length, mean, p95, max.
    """

    def __init__(self, r: _ffi.hair_fit_report, strands: np.ndarray, clusters: np.ndarray):
        for name, *_ in r._fields_:
            if name in ("struct_size", "reserved", "strand_reports", "cluster_reports", "cluster_reports_cap", "left_out"):
                continue
            setattr(self, name, getattr(r, name))
        self.left_out: Dict[str, int] = {STATUS_NAMES[i]: r.left_out[i] for i in range(1, _ffi.FIT_STATUS_COUNT)}
        self.status = strands["status"].copy()
        sample = strands["sample"].astype(np.int64)
        sample[sample == 0xFFFFFFFF] = -1
        self.sample = sample
        self.leaf = strands["leaf"].copy()
        self.length = strands["length"].copy()
        self.root_distance = strands["root_distance"].copy()
        self.strand_mean = strands["mean"].copy()
        self.strand_p95 = strands["p95"].copy()
        self.strand_max = strands["max"].copy()
        self.clusters_list: List[Dict[str, Any]] = [
            {k: (int(c[k]) if k in ("cluster", "depth", "strands") else float(c[k])) for k in clusters.dtype.names}
            for c in clusters[: r.cluster_reports_written]
        ]

    def __repr__(self) -> str:
        return (f"FitReport({self.fitted} of {self.strands} strands, {self.leaves} leaves, depth {self.max_depth}: "
                f"mean {100 * self.mean_rel:.2f}% p95 {100 * self.p95_rel:.2f}% of {self.mean_length:.3g} cm)")


_STRAND_DTYPE = np.dtype([("status", "<u4"), ("sample", "<u4"), ("leaf", "<u4"), ("length", "<f4"), ("root_distance", "<f4"),
                          ("mean", "<f4"), ("p95", "<f4"), ("max", "<f4")])
_CLUSTER_DTYPE = np.dtype([("cluster", "<u4"), ("depth", "<u4"), ("strands", "<u4"), ("mean_length", "<f4"), ("mean", "<f4"),
                           ("p95", "<f4"), ("max", "<f4")])


def _as_strands(strands: Any) -> Tuple[np.ndarray, np.ndarray]:
    """(positions (P, 3) float32, first_point (N + 1,) uint32) from
    ReferenceStrands, a (positions, first_point) pair, or a sequence of
    (n_i, 3) arrays."""
    if isinstance(strands, ReferenceStrands):
        return np.ascontiguousarray(strands.positions, np.float32), np.ascontiguousarray(strands.first_point, np.uint32)
    if isinstance(strands, tuple) and len(strands) == 2 and not isinstance(strands[0], (list, tuple)) and np.ndim(strands[1]) == 1:
        pos = np.ascontiguousarray(strands[0], np.float32).reshape(-1, 3)
        first = np.ascontiguousarray(strands[1], np.uint32)
        return pos, first
    parts = [np.asarray(s, np.float32).reshape(-1, 3) for s in strands]
    if not parts:
        raise ArgumentError("fit: no strands")
    first = np.zeros(len(parts) + 1, np.uint32)
    first[1:] = np.cumsum([len(p) for p in parts])
    return np.ascontiguousarray(np.concatenate(parts), np.float32), first


def _ref(pos: np.ndarray, first: np.ndarray) -> _ffi.hair_ref_strands:
    s = _ffi.hair_ref_strands()
    lib.hair_ref_strands_init(byref(s))
    s.strand_count = s.strands_cap = len(first) - 1
    s.point_count = s.points_cap = len(pos)
    s.positions = pos.ctypes.data
    s.first_point = first.ctypes.data
    return s


def fit(
    strands: Union[ReferenceStrands, Sequence[Any], Tuple[np.ndarray, np.ndarray]],
    head: Optional[Mesh] = None,
    tolerance: float = 0.0,
    strands_per_leaf: int = 8,
    control_points: int = 0,
    segments: int = 0,
    roots: int = 0,
    children: int = 2,
    min_depth: int = 2,
    scalp_grid: int = 0,
    max_root_distance: float = 0.0,
    seed: int = 1,
    undo_bytes: int = 0,
    progress: Optional[Callable[[float], Optional[bool]]] = None,
) -> Tuple[Model, FitReport]:
    """A new Model fitted to `strands` (cm, y up: import_strands' scale and up
    make them so) and its FitReport.

    head: a Mesh the scalp is laid on (None: a scalp fitted to the roots).
    tolerance: cm; a cluster whose strands' mean error is below it is not
    split (0: 1% of the mean strand length). strands_per_leaf: the tree has
    at most fitted / this leaves. control_points, segments, roots: 0 picks
    them from the strands. max_root_distance: cm; strands whose root lies
    farther from the scalp are left out (0: every root is kept, moved onto
    the scalp, report.root_distance says how far). progress(fraction) is called as the fit goes (in
    steps of the library's step API); returning True cancels it
    (StateError, no model). Raises ArgumentError, CapacityError, StateError
    (nothing to fit: the message says why) with the library's message.
    """
    pos, first = _as_strands(strands)
    ref = _ref(pos, first)
    d = _ffi.hair_fit_desc()
    lib.hair_fit_desc_init(byref(d))
    d.tolerance = as_float("tolerance", tolerance, finite=True)
    d.strands_per_leaf = as_u32("strands_per_leaf", strands_per_leaf)
    d.control_points = as_u32("control_points", control_points)
    d.segments = as_u32("segments", segments)
    d.roots = as_u32("roots", roots)
    d.children = as_u32("children", children)
    d.min_depth = as_u32("min_depth", min_depth)
    d.scalp_grid = as_u32("scalp_grid", scalp_grid)
    d.max_root_distance = as_float("max_root_distance", max_root_distance, finite=True)
    d.seed = as_u32("seed", seed, 0, 2**64 - 1)
    needs = _ffi.hair_ctx_desc()
    lib.hair_ctx_desc_init(byref(needs))
    size = lib.hair_fit_size(byref(ref), byref(d), byref(needs))
    if not size:
        raise ArgumentError("hair_fit_size: the strands or the options are not valid (first_point increasing, at most 4194304 strands, "
                            "control_points 4..16, children 2..64, ...)", function="hair_fit_size")
    mem = ctypes.create_string_buffer(size)
    job = c_void_p()
    rc = lib.hair_fit_begin(byref(ref), head._mesh if head is not None else None, byref(d), mem, size, byref(job))
    if rc:
        raise error_for(rc, "hair_fit_begin: " + _ffi.result_str(rc), "hair_fit_begin")
    p = c_float(0.0)
    while p.value < 1.0:
        rc = lib.hair_fit_step(job, 2000 if progress else 1 << 30, byref(p))
        if rc:
            raise error_for(rc, lib.hair_fit_message(job).decode("utf-8", "replace"), "hair_fit_step")
        if progress is not None and progress(float(p.value)) and p.value < 1.0:
            raise StateError("fit: cancelled", function="hair_fit_step")
    model = Model(max_clusters=needs.max_clusters, max_strands=needs.max_strands, max_segments=needs.max_segments,
                  control_points=needs.control_points, seed=seed or 1, undo_bytes=undo_bytes)
    strand_rows = np.zeros(len(first) - 1, _STRAND_DTYPE)
    cluster_rows = np.zeros(needs.max_clusters, _CLUSTER_DTYPE)
    r = _ffi.hair_fit_report()
    lib.hair_fit_report_init(byref(r))
    r.strand_reports = strand_rows.ctypes.data
    r.cluster_reports = cluster_rows.ctypes.data
    r.cluster_reports_cap = needs.max_clusters
    _finish(model, job, r)
    return model, FitReport(r, strand_rows, cluster_rows)


def _finish(model: Model, job: c_void_p, r: _ffi.hair_fit_report) -> None:
    with model._lock:
        rc = lib.hair_fit_finish(model._ctx, job, byref(r))
        if rc:
            raise model._error(rc, "hair_fit_finish")
