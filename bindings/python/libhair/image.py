"""A small PNG writer for the preview renderer's pictures (zlib only, no Pillow).

    picture = model.render(512, 512, head=libhair.Mesh.default_head())
    libhair.write_png("hair.png", picture)          # atomically: temp file, fsync, rename

Float pixels are linear RGB(A) and are written as 8-bit sRGB, alpha kept
linear, exactly as `hair render` writes its PNGs (common/image_png.c:
clamped, the sRGB curve in double precision, rounded); uint8 pixels are
written as they are.
"""

from __future__ import annotations

import os
import struct
import zlib
from typing import Any, Union

import numpy as np

from .errors import ArgumentError

__all__ = ["to_srgb8", "encode_png", "write_png"]


def to_srgb8(linear: Any) -> np.ndarray:
    """Linear values -> 8-bit sRGB (0 for v <= 0 or NaN, 255 for v >= 1)."""
    v = np.asarray(linear, dtype=np.float32).astype(np.float64)
    with np.errstate(invalid="ignore"):
        c = np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.power(np.maximum(v, 0.0), 1 / 2.4) - 0.055)
        out = np.floor(c * 255.0 + 0.5)
        out = np.where(v >= 1, 255.0, out)
        out = np.where(v > 0, out, 0.0)
    return out.astype(np.uint8)


def _alpha8(a: Any) -> np.ndarray:
    a = np.asarray(a, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        q = np.floor(a * np.float32(255.0) + np.float32(0.5))
        q = np.where(a >= 1, 255, np.where(a > 0, q, 0))
    return q.astype(np.uint8)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def encode_png(pixels: Any) -> bytes:
    """The bytes of a PNG of (height, width, 4|3) pixels (float linear, or uint8), row 0 at the top."""
    a = np.asarray(pixels)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] < 1 or a.shape[1] < 1:
        raise ArgumentError(f"pixels must have shape (height, width, 4) or (height, width, 3), got {a.shape}")
    if a.dtype == np.uint8:
        q = a
    elif np.issubdtype(a.dtype, np.floating):
        q = np.empty(a.shape, np.uint8)
        q[..., :3] = to_srgb8(a[..., :3])
        if a.shape[2] == 4:
            q[..., 3] = _alpha8(a[..., 3])
    else:
        raise ArgumentError(f"pixels must be float (linear) or uint8, got {a.dtype}")
    h, w, channels = q.shape
    rows = np.zeros((h, 1 + w * channels), np.uint8)  # filter type 0 on every row
    rows[:, 1:] = np.ascontiguousarray(q).reshape(h, w * channels)
    header = struct.pack(">IIBBBBB", w, h, 8, 6 if channels == 4 else 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"sRGB", b"\x00")
            + _chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)) + _chunk(b"IEND", b""))


def write_png(path: Union[str, "os.PathLike[str]"], pixels: Any) -> None:
    """encode_png(pixels) written to path atomically (libhair.write_atomic)."""
    from .files import write_atomic

    write_atomic(path, encode_png(pixels))
