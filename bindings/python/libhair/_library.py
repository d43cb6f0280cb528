"""Finding and loading libhair.so, and checking its ABI against the declarations.

The declarations themselves (constants, structs, function prototypes) are in
``_ffi.py``, generated from ``hair.h``; this module is the hand-written part
that takes them as arguments. ``_ffi`` binds these functions to its tables,
loads the library at import and checks it (:func:`check_abi`): the ABI
version, the size of every struct and the offset of every field. A mismatch
is an ``ImportError`` naming the struct and field, never a silent misread.

The library is searched for, in order:

1. the path in the ``LIBHAIR_LIBRARY`` environment variable (if set, nothing
   else is tried);
2. ``libhair.so`` next to this file (what ``pip install`` puts there);
3. ``../../../build/libhair.so`` relative to this file, i.e. the repository's
   own build, for use from a source checkout;
4. ``ctypes.util.find_library("hair")`` (an installed ``libhair.so``).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
from ctypes import Structure
from typing import Iterable, List, Mapping, Optional, Sequence, Tuple, Type

UINT32_MAX = 0xFFFFFFFF

# (name, restype, argtypes) of one function, as _ffi.FUNCTIONS lists them
Function = Tuple[str, object, Sequence[object]]


def library_candidates(environ: Optional[Mapping[str, str]] = None) -> List[str]:
    """The paths tried to load libhair, in order (see the module docstring)."""
    environ = os.environ if environ is None else environ
    explicit = environ.get("LIBHAIR_LIBRARY")
    if explicit:
        return [explicit]
    here = os.path.dirname(os.path.abspath(__file__))
    names = [
        os.path.join(here, "libhair.so"),
        os.path.normpath(os.path.join(here, "..", "..", "..", "build", "libhair.so")),
    ]
    found = ctypes.util.find_library("hair")
    if found:
        names.append(found)
    return names


def load_library(functions: Sequence[Function], environ: Optional[Mapping[str, str]] = None) -> ctypes.CDLL:
    """Loads libhair (first candidate that exists and loads) and declares its functions."""
    tried = []
    candidates = library_candidates(environ)
    explicit = bool((os.environ if environ is None else environ).get("LIBHAIR_LIBRARY"))
    for path in candidates:
        # find_library gives a bare soname; the others must exist as files
        if os.sep in path and not os.path.exists(path):
            tried.append(f"{path} (no such file)")
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as e:
            tried.append(f"{path} ({e})")
            continue
        declare(lib, functions, path)
        return lib
    where = "LIBHAIR_LIBRARY" if explicit else "the package folder, the source tree's build/ and the system library path"
    raise ImportError(
        "libhair: cannot load libhair.so from " + where + "; tried: " + "; ".join(tried or ["nothing"])
        + ". Build it with `make lib` or set LIBHAIR_LIBRARY to its path."
    )


def declare(lib: ctypes.CDLL, functions: Sequence[Function], path: str = "libhair") -> None:
    """Sets argtypes/restype of every function; ImportError if one is missing."""
    missing = []
    for name, restype, argtypes in functions:
        try:
            fn = getattr(lib, name)
        except AttributeError:
            missing.append(name)
            continue
        fn.restype = restype
        fn.argtypes = list(argtypes)
    if missing:
        raise ImportError(f"libhair: {path} lacks {', '.join(missing)}: it is older than these bindings")


def struct_fields(cls: Type[Structure], prefix: str = "") -> Iterable[Tuple[str, int, bool]]:
    """(dotted name, offset, nested) of every field of cls, nested structs included."""
    for name, ftype, *_ in cls._fields_:
        offset = getattr(cls, name).offset
        yield prefix + name, offset, bool(prefix)
        if isinstance(ftype, type) and issubclass(ftype, Structure):
            for sub, sub_offset, _nested in struct_fields(ftype, prefix + name + "."):
                yield sub, offset + sub_offset, True


def abi_mismatches(lib: ctypes.CDLL, structs: Mapping[str, Tuple[int, Type[Structure]]], abi_version: int) -> List[str]:
    """Every difference between the declarations and the loaded library, as text.

    Checks the ABI version, each struct's size (hair_abi_struct_size) and each
    field's offset (hair_abi_struct_offset). A top-level field the library does
    not know is a mismatch; a nested field ("contour.center") is checked where
    the library reports it (nested structs are checked on their own as well).
    """
    problems = []
    lib_abi = lib.hair_abi_version()
    if lib_abi != abi_version:
        problems.append(f"ABI version: the library has {lib_abi}, the bindings were written for {abi_version}")
    for cname, (sid, cls) in structs.items():
        size = lib.hair_abi_struct_size(sid)
        if size != ctypes.sizeof(cls):
            problems.append(f"struct {cname}: size {ctypes.sizeof(cls)} in the bindings, {size} in the library")
        for field, offset, nested in struct_fields(cls):
            lib_offset = lib.hair_abi_struct_offset(sid, field.encode())
            if lib_offset == UINT32_MAX:
                if not nested:
                    problems.append(f"struct {cname}: field {field} is unknown to the library")
            elif lib_offset != offset:
                problems.append(f"struct {cname}: field {field} at offset {offset} in the bindings, {lib_offset} in the library")
    return problems


def check_abi(lib: ctypes.CDLL, structs: Mapping[str, Tuple[int, Type[Structure]]], abi_version: int) -> None:
    """Raises ImportError naming every struct and field that does not match the library."""
    problems = abi_mismatches(lib, structs, abi_version)
    if problems:
        raise ImportError(
            "libhair: the loaded libhair.so does not match these bindings (rebuild one or the other): "
            + "; ".join(problems)
        )
