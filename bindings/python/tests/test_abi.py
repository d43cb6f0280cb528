"""The import-time checks: library loading, ABI version, struct sizes and offsets,
and that the declarations cover the public header."""

import ctypes
import re
import subprocess
import sys

import pytest

import libhair
from libhair import _ffi


def test_versions():
    assert libhair.abi_version() == _ffi.ABI_VERSION
    assert libhair.version() == tuple(int(x) for x in libhair.__version__.split("."))
    assert "capacity" in libhair.result_str(-2)
    assert "unknown" in libhair.result_str(-999)


def test_loaded_library_matches_every_struct():
    assert _ffi.abi_mismatches(_ffi.lib) == []
    _ffi.check_abi(_ffi.lib)  # no exception


def test_every_field_is_checked():
    names = [f for f, _o, nested in _ffi.struct_fields(_ffi.hair_root_desc)]
    assert "contour" in names and "contour.radius" in names and "length" in names
    # the library knows the nested field the bindings name, at the same offset
    off = _ffi.lib.hair_abi_struct_offset(_ffi.HAIR_STRUCT_ROOT_DESC, b"contour.radius")
    assert off == _ffi.hair_root_desc.contour.offset + _ffi.hair_scalp_contour.radius.offset


def _table_with(name, cls):
    table = dict(_ffi.STRUCTS)
    table[name] = (table[name][0], cls)
    return table


def test_size_mismatch_is_an_import_error_naming_the_struct():
    class short_gc(ctypes.Structure):  # the real one minus normal0
        _fields_ = _ffi.hair_gc._fields_[:-1]

    with pytest.raises(ImportError, match=r"struct hair_gc: size \d+ in the bindings, \d+ in the library"):
        _ffi.check_abi(_ffi.lib, _table_with("hair_gc", short_gc))


def test_offset_mismatch_is_an_import_error_naming_the_field():
    f = _ffi.hair_strand_desc._fields_

    class swapped(ctypes.Structure):  # same size, tip_variation and sampling swapped
        _fields_ = f[:3] + [f[4], f[3]]

    with pytest.raises(ImportError) as e:
        _ffi.check_abi(_ffi.lib, _table_with("hair_strand_desc", swapped))
    assert "struct hair_strand_desc: field tip_variation at offset 16 in the bindings, 12 in the library" in str(e.value)
    assert "field sampling" in str(e.value)


def test_unknown_field_is_a_mismatch():
    class renamed(ctypes.Structure):
        _fields_ = [("struct_size", ctypes.c_uint32), ("amount", ctypes.c_uint32)] + _ffi.hair_subdivide_desc._fields_[2:]

    with pytest.raises(ImportError, match="field amount is unknown to the library"):
        _ffi.check_abi(_ffi.lib, _table_with("hair_subdivide_desc", renamed))


def test_monkeypatched_table_fails_the_check(monkeypatch):
    class fat_stats(ctypes.Structure):
        _fields_ = _ffi.hair_model_stats._fields_ + [("extra", ctypes.c_uint32)]

    monkeypatch.setitem(_ffi.STRUCTS, "hair_model_stats", (_ffi.HAIR_STRUCT_MODEL_STATS, fat_stats))
    with pytest.raises(ImportError, match="hair_model_stats"):
        _ffi.check_abi(_ffi.lib)


def test_abi_version_mismatch():
    with pytest.raises(ImportError, match="ABI version: the library has 1, the bindings were written for 99"):
        _ffi.check_abi(_ffi.lib, abi_version=99)


def test_library_search_order(tmp_path):
    assert _ffi.library_candidates({"LIBHAIR_LIBRARY": "/x/libhair.so"}) == ["/x/libhair.so"]
    names = _ffi.library_candidates({})
    assert names[0].endswith("libhair/libhair.so")
    assert names[1].endswith("build/libhair.so")
    with pytest.raises(ImportError, match="LIBHAIR_LIBRARY"):
        _ffi.load_library({"LIBHAIR_LIBRARY": str(tmp_path / "missing.so")})


def test_bad_library_is_a_clean_import_error(tmp_path):
    bogus = tmp_path / "libhair.so"
    bogus.write_bytes(b"not a library")
    env = {"LIBHAIR_LIBRARY": str(bogus), "PATH": "/usr/bin:/bin"}
    code = "import sys\ntry:\n import libhair\nexcept ImportError as e:\n print('IMPORTERROR', e)\n sys.exit(3)"
    pkg = str(__import__("pathlib").Path(libhair.__file__).parents[1])
    r = subprocess.run([sys.executable, "-c", code], env={**env, "PYTHONPATH": pkg}, capture_output=True, text=True)
    assert r.returncode == 3, r.stderr
    assert "IMPORTERROR libhair: cannot load libhair.so" in r.stdout


def _header_functions(text):
    return set(re.findall(r"HAIR_API\s+[^;(]*?\b(hair_\w+)\s*\(", text))


def test_declarations_exist_in_the_header(header_text):
    declared = {name for name, _r, _a in _ffi.FUNCTIONS}
    stale = declared - _header_functions(header_text)
    assert not stale, f"_ffi.py declares functions hair.h no longer has: {sorted(stale)}"


def test_header_functions_are_all_bound(header_text):
    declared = {name for name, _r, _a in _ffi.FUNCTIONS}
    missing = sorted(_header_functions(header_text) - declared)
    if missing:
        # new C API that the bindings do not wrap yet: visible, not a failure
        pytest.skip(f"hair.h has {len(missing)} functions _ffi.py does not declare yet: {', '.join(missing)}")


def test_header_structs_are_all_mirrored(header_text):
    ids = dict(re.findall(r"#define HAIR_STRUCT_(\w+) (\d+)", header_text))
    mirrored = {sid for sid, _cls in _ffi.STRUCTS.values()}
    missing = sorted(name for name, sid in ids.items() if int(sid) not in mirrored)
    if missing:
        pytest.skip(f"hair.h has structs _ffi.py does not mirror yet: {', '.join(missing)}")


def test_constants_match_the_header(header_text):
    defines = dict(re.findall(r"#define HAIR_(\w+) (-?[0-9.e]+f?)\b", header_text))
    for name in ("CONTOUR_SAMPLES", "MIN_CONTROL_POINTS", "MAX_CONTROL_POINTS", "MAX_SEGMENTS", "MAX_SCALP_GRID",
                 "MAX_DEPTH", "MAX_CHILDREN", "MAX_NAME", "SAMPLING_UV", "SAMPLING_AREA", "ABI_VERSION"):
        assert int(defines[name]) == getattr(_ffi, name), name
    codes = dict(re.findall(r"X\((HAIR_\w+), (-?\d+),", header_text))
    assert {int(v): k for k, v in codes.items()} == _ffi.RESULT_NAMES
