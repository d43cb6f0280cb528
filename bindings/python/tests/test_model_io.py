"""Model.save / load / to_bytes / from_bytes / export: the model file and the
exports as the C library writes them, files written atomically."""

import ctypes
from ctypes import byref, c_size_t

import numpy as np
import pytest

import libhair
from libhair import _ffi

lib = _ffi.lib


def raw_save(model):
    n = lib.hair_model_save_size(model._ctx)
    buf = ctypes.create_string_buffer(n)
    w = c_size_t()
    assert lib.hair_model_save(model._ctx, buf, n, byref(w), None, 0) == 0
    return buf.raw[: w.value]


def raw_export(model, fmt, **fields):
    d = _ffi.hair_export_desc()
    lib.hair_export_desc_init(byref(d))
    for k, v in fields.items():
        setattr(d, k, v)
    need = c_size_t()
    assert lib.hair_export(model._ctx, fmt, byref(d), None, 0, byref(need), None, 0) == 0
    buf = ctypes.create_string_buffer(need.value)
    assert lib.hair_export(model._ctx, fmt, byref(d), buf, need.value, byref(need), None, 0) == 0
    return buf.raw[: need.value]


def test_bytes_round_trip_keeps_the_hash(small):
    small.roots[0].color = (0.2, 0.4, 0.6)
    data = small.to_bytes()
    assert data == raw_save(small) == libhair.save_model(small)
    again = libhair.Model.from_bytes(data)
    assert again.hash == small.hash and again.to_bytes() == data
    again.update()
    small.update()
    assert np.array_equal(again.strands, small.strands)  # regenerated bit for bit
    assert np.allclose(again.roots[0].color, (0.2, 0.4, 0.6))


def test_save_and_load_a_path_atomically(small, tmp_path):
    path = tmp_path / "style.hairmodel"
    path.write_bytes(b"an older file")
    small.save(path)
    assert path.read_bytes() == small.to_bytes()
    assert [p.name for p in tmp_path.iterdir()] == ["style.hairmodel"]  # no temporary left behind
    loaded = libhair.Model.load(str(path), undo_bytes=libhair.UNDO_DISABLED)
    assert loaded.hash == small.hash and loaded.undo_state.bytes_capacity == 0
    with pytest.raises(FileNotFoundError):
        small.save(tmp_path / "no such folder" / "x.hairmodel")
    assert [p.name for p in tmp_path.iterdir()] == ["style.hairmodel"]


def test_a_bad_file_leaves_the_model_alone(small):
    data = bytearray(small.to_bytes())
    target = libhair.Model.example(seed=8, roots=3, children=2, strands=100, segments=8)
    before = target.hash
    with pytest.raises(libhair.FormatError, match=r"offset \d+") as e:
        target.load_bytes(bytes(data[: len(data) // 2]))
    assert e.value.code == _ffi.HAIR_E_FORMAT and isinstance(e.value, libhair.HairError)
    data[100] ^= 0x55
    with pytest.raises(libhair.FormatError):
        libhair.Model.from_bytes(bytes(data))
    assert target.hash == before
    target.load_bytes(small.to_bytes())  # a good one replaces it
    assert target.hash == small.hash
    with pytest.raises(libhair.ArgumentError, match="bytes"):
        target.load_bytes("not bytes")


@pytest.mark.parametrize("ext,fmt", [(".hair", _ffi.FORMAT_HAIR), (".usda", _ffi.FORMAT_USDA), (".tfx", _ffi.FORMAT_TFX), (".obj", _ffi.FORMAT_OBJ)])
def test_export_bytes_equal_the_c_export(small, tmp_path, ext, fmt):
    path = tmp_path / ("hair" + ext)
    small.export(path)
    small.update()
    assert path.read_bytes() == raw_export(small, fmt)
    lod = small.export_bytes(ext, strands=500, segments=5, scale=0.01, up="z", width=0.02, info="a test")
    assert lod == raw_export(small, fmt, max_strands=500, segments=5, scale=0.01, up_axis=_ffi.UP_Z, width=0.02, info=b"a test")
    assert [p.name for p in tmp_path.iterdir()] == [path.name]


def test_export_formats_and_errors(small, tmp_path):
    small.export(tmp_path / "m.hairmodel")
    assert (tmp_path / "m.hairmodel").read_bytes() == small.to_bytes()
    small.export(tmp_path / "curves.txt", format="usda")
    assert (tmp_path / "curves.txt").read_bytes().startswith(b"#usda")
    with pytest.raises(libhair.ArgumentError, match="no extension"):
        small.export(tmp_path / "noext")
    with pytest.raises(libhair.ArgumentError, match="format"):
        small.export(tmp_path / "x.abc")
    with pytest.raises(libhair.ArgumentError, match="up"):
        small.export_bytes("obj", up="x")
    leaf = small.leaves()[0]
    g = leaf.gc
    g.points[1:] += np.float32(0.5)
    leaf.set_gc(g)  # now the strands are out of date
    with pytest.raises(libhair.StateError, match="hair_export"):
        small.export_bytes("hair", update=False)
    assert len(small.export_bytes("hair")) > 0  # updates first by default
