"""Shared fixtures. The suite runs against the libhair.so the package finds
(LIBHAIR_LIBRARY in `make test`); a few tests also read the C header and run
the C example program of the same build when they are there."""

import os
import pathlib

import pytest

import libhair

REPO = pathlib.Path(__file__).resolve().parents[3]
HEADER = REPO / "libhair" / "include" / "hair" / "hair.h"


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


@pytest.fixture
def build_dir():
    """The folder of the loaded libhair.so (the C programs of the same build lie beside it)."""
    return pathlib.Path(os.path.dirname(os.path.abspath(libhair.library_path())))
