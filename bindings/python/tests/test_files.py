"""Files through the bindings: model save/load, exports (the .usda one opened
with USD itself, usd-core from PyPI), imports of TressFX and cyHair strands."""

import os
import pathlib

import numpy as np
import pytest

import libhair

# the shared data of the C tests: HAIR_DATA_DIR, else ../shared/data beside the repository
DATA = pathlib.Path(os.environ.get("HAIR_DATA_DIR") or pathlib.Path(__file__).resolve().parents[3].parent / "shared" / "data")


def test_save_load_round_trip(small, tmp_path):
    data = libhair.save_model(small)
    info = libhair.model_file_info(data)
    assert info["version"] == libhair.MODEL_FORMAT_VERSION
    assert info["model_hash"] == small.hash
    again = libhair.load_model(data)
    assert again.hash == small.hash
    assert libhair.save_model(again) == data
    path = tmp_path / "m.hairmodel"
    libhair.write_atomic(path, data)
    assert path.read_bytes() == data
    assert [p.name for p in tmp_path.iterdir()] == ["m.hairmodel"]


def test_bad_model_file_names_field_and_offset(small):
    data = bytearray(libhair.save_model(small))
    before = small.hash
    with pytest.raises(libhair.FormatError, match=r"offset \d+: .*truncated"):
        libhair.load_model_into(small, bytes(data[: len(data) // 2]))
    data[200] ^= 0xFF
    with pytest.raises(libhair.FormatError, match="CRC-32"):
        libhair.load_model_into(small, bytes(data))
    assert small.hash == before


def test_hair_export_reimports_exactly(small):
    small.update()
    data = libhair.export(small, "hair")
    ref = libhair.import_strands(data)
    strands = small.strands
    assert ref.info["format_name"] == "cyHair .hair"
    assert len(ref) == strands.shape[0]
    assert np.array_equal(ref.positions, strands.reshape(-1, 3))
    assert np.array_equal(ref.first_point, np.arange(len(ref) + 1) * strands.shape[1])


def test_export_level_of_detail(small):
    full = libhair.import_strands(libhair.export(small, "tfx"))
    lod = libhair.import_strands(libhair.export(small, "tfx", strands=500, segments=5))
    assert lod.info["version"] == 4 and lod.info["min_points"] == 8  # 6 vertices -> a power of two
    assert 0 < len(lod) < len(full)
    assert lod.info["has_strand_uv"]


def test_usda_opens_in_usd(small, tmp_path):
    pxr = pytest.importorskip("pxr", reason="usd-core (PyPI) is not installed: `make pydeps` installs it where PyPI is reachable")
    from pxr import Usd, UsdGeom, Vt

    small.update()
    strands = small.strands
    path = tmp_path / "hair.usda"
    path.write_bytes(libhair.export(small, "usda", width=0.02))
    stage = Usd.Stage.Open(str(path))
    assert stage is not None
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    assert UsdGeom.GetStageMetersPerUnit(stage) == pytest.approx(0.01)
    curves = UsdGeom.BasisCurves(stage.GetPrimAtPath("/hair/strands"))
    assert curves
    assert curves.GetTypeAttr().Get() == UsdGeom.Tokens.linear
    counts = np.array(curves.GetCurveVertexCountsAttr().Get())
    points = np.array(curves.GetPointsAttr().Get(), dtype=np.float32)
    assert len(counts) == strands.shape[0] and np.all(counts == strands.shape[1])
    assert points.shape == (strands.shape[0] * strands.shape[1], 3)
    assert np.array_equal(points, strands.reshape(-1, 3))  # every float read back exactly
    widths = curves.GetWidthsAttr().Get()
    assert curves.GetWidthsInterpolation() == UsdGeom.Tokens.constant and widths[0] == pytest.approx(0.02)
    extent = np.array(curves.GetExtentAttr().Get())
    computed = np.array(UsdGeom.Curves.ComputeExtent(Vt.Vec3fArray.FromNumpy(points), widths))
    assert np.allclose(extent, computed, atol=1e-5)
    assert np.allclose(extent[0], points.min(axis=0) - 0.01, atol=1e-5)
    assert np.allclose(extent[1], points.max(axis=0) + 0.01, atol=1e-5)
    colors = UsdGeom.PrimvarsAPI(curves.GetPrim()).GetPrimvar("displayColor")
    assert colors and len(colors.Get()) >= 1


def test_usda_z_up_metres(small, tmp_path):
    pytest.importorskip("pxr", reason="usd-core (PyPI) is not installed")
    from pxr import Usd, UsdGeom

    path = tmp_path / "hair_m.usda"
    path.write_bytes(libhair.export(small, "usda", scale=0.01, up="z", strands=300, segments=4))
    stage = Usd.Stage.Open(str(path))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == pytest.approx(1.0)
    curves = UsdGeom.BasisCurves(stage.GetPrimAtPath("/hair/strands"))
    counts = curves.GetCurveVertexCountsAttr().Get()
    assert 0 < len(counts) <= 300 and set(counts) == {5}


@pytest.mark.skipif(not (DATA / "README.md").is_file(), reason=f"no shared data at {DATA} (HAIR_DATA_DIR)")
def test_import_shared_tressfx():
    ref = libhair.import_strands((DATA / "tressfx_ponytail" / "back.tfx").read_bytes())
    assert ref.info["version"] == 3 and len(ref) == 517 and ref.positions.shape == (517 * 16, 3)
    mohawk = libhair.import_strands((DATA / "tressfx_ratboy" / "Ratboy_mohawk.tfx").read_bytes(), scale=100.0)
    assert len(mohawk) == 2228 and mohawk.info["zero_length_strands"] == 4
    assert mohawk.info["box_max"][1] == pytest.approx(111.0, abs=0.5)
    ascii_ = libhair.strands_file_info((DATA / "tressfx2_ascii_ruby" / "hair_pulled_16_guide.tfx").read_bytes())
    assert ascii_["version"] == 2 and ascii_["strands"] == 517


def test_import_errors():
    with pytest.raises(libhair.FormatError, match="neither TressFX"):
        libhair.import_strands(b"not hair at all")
    with pytest.raises(libhair.ArgumentError):
        libhair.import_strands(b"HAIR", scale=-1)
