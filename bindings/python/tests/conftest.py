"""Shared fixtures. The suite runs against the libhair.so the package finds
(LIBHAIR_LIBRARY in `make test`); a few tests also read the C header and run
the C example program of the same build when they are there."""

import importlib.util
import os
import pathlib
import sys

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
