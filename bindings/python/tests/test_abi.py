"""The import-time checks: library loading, ABI version, struct sizes and offsets,
and that the declarations cover the public header."""

import ctypes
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
    with pytest.raises(ImportError, match=f"ABI version: the library has {_ffi.ABI_VERSION}, the bindings were written for 99"):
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


# ---- the header and the bindings: _ffi.py is generated from hair.h ----------------
# Any drift between the two fails here (never a skip): a function, struct,
# field, constant or struct id the header has and the bindings lack, or the
# other way round, or a prototype whose types differ.


def test_ffi_py_is_what_the_header_makes(header_text, gen_ffi):
    made = gen_ffi.generate(header_text)
    with open(_ffi.__file__, encoding="utf-8") as f:
        checked_in = f.read()
    assert made == checked_in, "bindings/python/libhair/_ffi.py is stale: run python3 tools/gen/gen_ffi.py"


def test_header_functions_are_all_bound(header):
    in_header = [f.name for f in header.functions]
    declared = [name for name, _r, _a in _ffi.FUNCTIONS]
    assert sorted(set(in_header) - set(declared)) == [], "hair.h has functions _ffi.py does not declare"
    assert sorted(set(declared) - set(in_header)) == [], "_ffi.py declares functions hair.h no longer has"
    assert declared == in_header  # and in the header's order


def test_prototypes_match_the_header(header, gen_ffi):
    types = gen_ffi.Types(header)
    declared = {name: (restype, argtypes) for name, restype, argtypes in _ffi.FUNCTIONS}
    for f in header.functions:
        restype, argtypes = declared[f.name]
        assert len(argtypes) == len(f.params), f"{f.name}: {len(f.params)} parameters in hair.h, {len(argtypes)} in _ffi.py"
        want = types.ret(f.ret, f.name)
        assert (restype is None and want == "None") or restype is eval(want, vars(_ffi)), f"{f.name}: returns {f.ret.text}"
        for p, have in zip(f.params, argtypes):
            got = eval(types.param(p, f.name), vars(_ffi))
            # a sized const char * is passed as a byte buffer (c_void_p)
            assert have is got or (p.base == "char" and have is ctypes.c_void_p), f"{f.name}: parameter {p.text}"


def test_header_structs_are_all_mirrored(header):
    for s in header.structs:
        cls = getattr(_ffi, s.name, None)
        assert cls is not None, f"hair.h has struct {s.name}, _ffi.py does not"
        assert [f[0] for f in cls._fields_] == [d.name for d in s.fields], f"struct {s.name}: fields differ from hair.h"
    ids = {c.name: c.value for c in header.constants if c.name.startswith("HAIR_STRUCT_")}
    mirrored = {sid for sid, _cls in _ffi.STRUCTS.values()}
    assert sorted(name for name, sid in ids.items() if sid not in mirrored) == [], "struct ids _ffi.STRUCTS lacks"
    assert len(_ffi.STRUCTS) == len(ids)


def test_constants_match_the_header(header, gen_ffi):
    for c in header.constants:
        name = gen_ffi.py_name(c.name)
        assert getattr(_ffi, name, None) == c.value, f"{c.name} = {c.value} in hair.h, {getattr(_ffi, name, None)} in _ffi.py"
    assert {value: name for name, value, _t in header.results} == _ffi.RESULT_NAMES
