"""Files: model save/load, exports of the strands, imports of hair made by others.

libhair works on byte buffers only; these functions take and return ``bytes``
and leave writing files to the caller (write atomically: a temporary file in
the same folder, ``os.fsync``, ``os.replace``, as :func:`write_atomic` does).

    import libhair
    model = libhair.Model.example(seed=1)
    data = libhair.save_model(model)                 # docs/model-format.md
    again = libhair.load_model(data)                 # a Model sized for the file
    usda = libhair.export(model, "usda", strands=2000, segments=16)
    ref = libhair.import_strands(open("hair.tfx", "rb").read(), scale=100.0)
    ref.positions, ref.first_point, ref.info["strands"]

Units: exports write centimetres (``scale`` multiplies), y up unless
``up="z"``; imports keep the file's units times ``scale`` and turn a z-up
file to y up with ``up="z"``.
"""

from __future__ import annotations

import ctypes
import os
import tempfile
from ctypes import byref, c_size_t
from typing import Any, Dict, Optional, Union

import numpy as np

from . import _ffi
from ._ffi import lib
from .errors import ArgumentError, HairError, error_for
from .model import Model

FORMATS = {"hair": _ffi.FORMAT_HAIR, "usda": _ffi.FORMAT_USDA, "tfx": _ffi.FORMAT_TFX, "obj": _ffi.FORMAT_OBJ}
_UP = {"y": _ffi.UP_Y, "z": _ffi.UP_Z}


class FormatError(HairError, ValueError):
    """HAIR_E_FORMAT: the bytes are not a valid file (the message names the field and offset)."""

    default_code = _ffi.HAIR_E_FORMAT


def _raise(rc: int, message: str, function: str) -> None:
    if rc == _ffi.HAIR_E_FORMAT:
        raise FormatError(message, rc, function)
    raise error_for(rc, message, function)


def _buffer(data: Union[bytes, bytearray, memoryview]) -> "ctypes.Array[ctypes.c_char]":
    raw = bytes(data)
    return ctypes.create_string_buffer(raw, len(raw)) if raw else ctypes.create_string_buffer(1)


def _up(up: str) -> int:
    try:
        return _UP[up.lower()]
    except (KeyError, AttributeError):
        raise ArgumentError(f"up = {up!r} must be 'y' or 'z'") from None


# ---- model files ---------------------------------------------------------------


def model_file_info(data: bytes) -> Dict[str, int]:
    """Validates a model file without loading it and describes it (hair_model_probe).

    Raises FormatError naming the field and byte offset of the first fault.
    """
    buf = _buffer(data)
    info = _ffi.hair_model_file_info()
    lib.hair_model_file_info_init(byref(info))
    msg = ctypes.create_string_buffer(512)
    rc = lib.hair_model_probe(buf, len(data), byref(info), msg, len(msg))
    if rc:
        _raise(rc, msg.value.decode("utf-8", "replace"), "hair_model_probe")
    return {name: getattr(info, name) for name, *_ in info._fields_ if name != "struct_size"}


def save_model(model: Model) -> bytes:
    """The model as the bytes of a model file (hair_model_save): deterministic, checksummed."""
    with model._lock:
        need = lib.hair_model_save_size(model._ctx)
        buf = ctypes.create_string_buffer(max(need, 1))
        written = c_size_t()
        msg = ctypes.create_string_buffer(512)
        rc = lib.hair_model_save(model._ctx, buf, need, byref(written), msg, len(msg))
        if rc:
            _raise(rc, msg.value.decode("utf-8", "replace"), "hair_model_save")
        return buf.raw[: written.value]


def load_model_into(model: Model, data: bytes) -> None:
    """Replaces model's contents with the file's (hair_model_load); untouched on failure."""
    buf = _buffer(data)
    with model._lock:
        rc = lib.hair_model_load(model._ctx, buf, len(data))
        if rc:
            _raise(rc, model.message, "hair_model_load")


def load_model(data: bytes, undo_bytes: int = 0) -> Model:
    """A new Model holding the file's model, with the capacities the file needs."""
    info = model_file_info(data)
    model = Model(
        max_clusters=max(4096, info["min_max_clusters"]),
        max_strands=max(20000, info["strands"]),
        max_segments=max(64, info["segments"]),
        control_points=info["control_points"],
        seed=info["seed"] or 1,
        undo_bytes=undo_bytes,
    )
    load_model_into(model, data)
    return model


def write_atomic(path: Union[str, os.PathLike], data: bytes) -> None:
    """Writes data to path so that a crash never leaves a half-written file there."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp-", dir=folder)
    try:
        # mkstemp creates 0600; a saved file gets the permissions the umask
        # gives any new file, as the C tool's writes do
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    dfd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(dfd)
    except OSError:
        pass
    finally:
        os.close(dfd)


# ---- exports -----------------------------------------------------------------------


def export(
    model: Model,
    format: str,
    strands: int = 0,
    segments: int = 0,
    scale: float = 1.0,
    width: float = 0.01,
    up: str = "y",
    info: Optional[str] = None,
    update: bool = True,
) -> bytes:
    """The model's strands as a file: format "hair", "usda", "tfx" or "obj" (hair_export).

    strands: keep the strands whose root sample index is below this (0 = all);
    segments: resample each strand to this many segments (0 = as generated);
    scale multiplies positions (0.01: metres); width is the strand width in cm.
    """
    try:
        fmt = FORMATS[format.lower().lstrip(".")]
    except (KeyError, AttributeError):
        raise ArgumentError(f"format = {format!r} must be one of {sorted(FORMATS)}") from None
    d = _ffi.hair_export_desc()
    lib.hair_export_desc_init(byref(d))
    d.max_strands = int(strands)
    d.segments = int(segments)
    d.scale = float(scale)
    d.width = float(width)
    d.up_axis = _up(up)
    text = info.encode("utf-8") if info is not None else None
    d.info = text
    if update:
        model.update()
    with model._lock:
        need = c_size_t()
        msg = ctypes.create_string_buffer(512)
        rc = lib.hair_export(model._ctx, fmt, byref(d), None, 0, byref(need), msg, len(msg))
        if rc:
            _raise(rc, msg.value.decode("utf-8", "replace"), "hair_export")
        buf = ctypes.create_string_buffer(max(need.value, 1))
        written = c_size_t()
        rc = lib.hair_export(model._ctx, fmt, byref(d), buf, need.value, byref(written), msg, len(msg))
        if rc:
            _raise(rc, msg.value.decode("utf-8", "replace"), "hair_export")
        return buf.raw[: written.value]


# ---- imports -----------------------------------------------------------------------


class ReferenceStrands:
    """Strands read from another tool's file.

    positions: (points, 3) float32; first_point: (strands + 1,) uint32, strand
    i is positions[first_point[i]:first_point[i + 1]]; strand_uv: (strands, 2)
    float32 (TressFX; zeros when absent); colors: (points, 3) float32 (cyHair;
    the file's default colour when absent); info: counts, box, format.
    """

    def __init__(self, positions: np.ndarray, first_point: np.ndarray, strand_uv: np.ndarray, colors: np.ndarray, info: Dict[str, Any]):
        self.positions = positions
        self.first_point = first_point
        self.strand_uv = strand_uv
        self.colors = colors
        self.info = info

    def __len__(self) -> int:
        return len(self.first_point) - 1

    def strand(self, i: int) -> np.ndarray:
        return self.positions[self.first_point[i] : self.first_point[i + 1]]

    def __repr__(self) -> str:
        return f"ReferenceStrands({len(self)} strands, {len(self.positions)} points, box {self.info['box_min']}..{self.info['box_max']})"


def _import_desc(format: Optional[str], scale: float, up: str) -> _ffi.hair_import_desc:
    d = _ffi.hair_import_desc()
    lib.hair_import_desc_init(byref(d))
    if format is not None:
        key = format.lower().lstrip(".")
        if key not in ("tfx", "hair", "data"):
            raise ArgumentError(f"format = {format!r} must be 'tfx', 'hair', 'data' (USC-HairSalon) or None (detect)")
        d.format = _ffi.FORMAT_USC if key == "data" else FORMATS[key]
    d.scale = float(scale)
    d.up_axis = _up(up)
    return d


def _info_dict(info: _ffi.hair_import_info) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for name, *_ in info._fields_:
        if name == "struct_size":
            continue
        value = getattr(info, name)
        out[name] = tuple(value) if name.startswith("box_") else value
    out["format_name"] = lib.hair_format_name(info.format).decode()
    return out


def strands_file_info(data: bytes, format: Optional[str] = None, scale: float = 1.0, up: str = "y") -> Dict[str, Any]:
    """Validates a .tfx or .hair file and describes it (hair_import_probe)."""
    d = _import_desc(format, scale, up)
    buf = _buffer(data)
    info = _ffi.hair_import_info()
    lib.hair_import_info_init(byref(info))
    msg = ctypes.create_string_buffer(512)
    rc = lib.hair_import_probe(buf, len(data), byref(d), byref(info), msg, len(msg))
    if rc:
        _raise(rc, msg.value.decode("utf-8", "replace"), "hair_import_probe")
    return _info_dict(info)


def import_strands(data: bytes, format: Optional[str] = None, scale: float = 1.0, up: str = "y") -> ReferenceStrands:
    """Reads TressFX (2.0 ASCII, 3.0, 4.0), cyHair or USC-HairSalon .data strands as reference strands (hair_import)."""
    info = strands_file_info(data, format, scale, up)
    d = _import_desc(format, scale, up)
    buf = _buffer(data)
    n, p = info["strands"], info["points"]
    positions = np.zeros((p, 3), dtype=np.float32)
    first = np.zeros(n + 1, dtype=np.uint32)
    uv = np.zeros((n, 2), dtype=np.float32)
    colors = np.zeros((p, 3), dtype=np.float32)
    s = _ffi.hair_ref_strands()
    lib.hair_ref_strands_init(byref(s))
    s.strands_cap = n
    s.points_cap = p
    s.positions = positions.ctypes.data
    s.first_point = first.ctypes.data
    s.strand_uv = uv.ctypes.data
    s.colors = colors.ctypes.data
    out = _ffi.hair_import_info()
    lib.hair_import_info_init(byref(out))
    msg = ctypes.create_string_buffer(512)
    rc = lib.hair_import(buf, len(data), byref(d), byref(s), byref(out), msg, len(msg))
    if rc:
        _raise(rc, msg.value.decode("utf-8", "replace"), "hair_import")
    return ReferenceStrands(positions, first, uv, colors, _info_dict(out))
