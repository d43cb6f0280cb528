"""Shared fixtures. The suite runs against the libhair.so the package finds
(LIBHAIR_LIBRARY in `make test`); a few tests also read the C header and run
the C example program of the same build when they are there."""

import importlib.util
import os
import pathlib
import struct
import sys
import zlib

import numpy as np
import pytest

import libhair

REPO = pathlib.Path(__file__).resolve().parents[3]
HEADER = REPO / "libhair" / "include" / "hair" / "hair.h"
GEN_FFI = REPO / "tools" / "gen" / "gen_ffi.py"


@pytest.fixture
def example():
    """A fresh Table 1 model (30 roots, 1080 leaves, 10000 strands x 40 segments), updated."""
    return libhair.Model.example(seed=1)


@pytest.fixture
def small():
    """A small example model: 6 roots x 3 x 3, 2000 strands of 16 segments."""
    return libhair.Model.example(seed=3, roots=6, children=3, strands=2000, segments=16)


@pytest.fixture
def header_text():
    if not HEADER.is_file():
        pytest.skip("hair.h is not here (bindings installed outside the source tree)")
    return HEADER.read_text()


def _load_gen_ffi():
    spec = importlib.util.spec_from_file_location("gen_ffi", GEN_FFI)
    module = importlib.util.module_from_spec(spec)
    sys.modules["gen_ffi"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def gen_ffi():
    """tools/gen/gen_ffi.py as a module: the header's parser and the generator."""
    if not GEN_FFI.is_file():
        pytest.skip("tools/gen/gen_ffi.py is not here (bindings installed outside the source tree)")
    return _load_gen_ffi()


@pytest.fixture
def header(header_text, gen_ffi):
    """hair.h as the generator reads it: sections, constants, structs, functions."""
    return gen_ffi.parse_header(header_text)


@pytest.fixture
def build_dir():
    """The folder of the loaded libhair.so (the C programs of the same build lie beside it)."""
    return pathlib.Path(os.path.dirname(os.path.abspath(libhair.library_path())))


def _decode_png(data):
    """8-bit RGB(A), non-interlaced PNG -> (h, w, channels) uint8, every filter type (libpng's output)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, hdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + n]
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == struct.unpack(">I", data[pos + 8 + n : pos + 12 + n])[0]
        pos += 12 + n
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
    w, h, depth, ctype, _c, _f, interlace = hdr
    assert depth == 8 and interlace == 0 and ctype in (2, 6)
    ch = 4 if ctype == 6 else 3
    raw, stride = zlib.decompress(idat), w * ch
    out, prev = [], [0] * stride
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)]
        cur = [0] * stride
        for x in range(stride):
            a = cur[x - ch] if x >= ch else 0
            b, c = prev[x], (prev[x - ch] if x >= ch else 0)
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 255
        out.append(cur)
        prev = cur
    return np.array(out, np.uint8).reshape(h, w, ch)


@pytest.fixture(scope="session")
def decode_png():
    """A PNG decoder for the tests (8-bit RGB(A), every filter type): bytes -> (h, w, channels) uint8."""
    return _decode_png
