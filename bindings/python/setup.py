"""Builds the package with libhair.so inside it.

From a source checkout (the repository's Makefile two folders up), the build
runs `make -C <repository> lib` and copies build/libhair.so into the package.
With LIBHAIR_LIBRARY set, that file is copied instead and nothing is built.
Elsewhere the package is pure Python and finds the library at import through
LIBHAIR_LIBRARY or the system library path. Metadata is in pyproject.toml.
"""

import os
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def in_source_tree():
    return os.path.isfile(os.path.join(ROOT, "Makefile")) and os.path.isfile(
        os.path.join(ROOT, "libhair", "include", "hair", "hair.h")
    )


def library_to_ship():
    """The libhair.so to copy into the package, building it if need be; None if none."""
    explicit = os.environ.get("LIBHAIR_LIBRARY")
    if explicit:
        if not os.path.isfile(explicit):
            sys.exit(f"libhair: LIBHAIR_LIBRARY={explicit} is not a file")
        return explicit
    if not in_source_tree():
        print("libhair: no source tree here; the package will look for libhair.so at import", file=sys.stderr)
        return None
    subprocess.check_call(["make", "-C", ROOT, "lib"])
    return os.path.join(ROOT, "build", "libhair.so")


class BuildPyWithLibrary(build_py):
    def run(self):
        super().run()
        lib = library_to_ship()
        if lib:
            target = os.path.join(self.build_lib, "libhair", "libhair.so")
            os.makedirs(os.path.dirname(target), exist_ok=True)
            shutil.copyfile(lib, target)


class BinaryDistribution(Distribution):
    """The wheel holds a shared library: tag it for this platform."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildPyWithLibrary}, distclass=BinaryDistribution)
