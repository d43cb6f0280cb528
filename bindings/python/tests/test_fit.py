"""libhair.fit: strands made elsewhere as a Model and its FitReport."""

import os
import pathlib
import struct

import numpy as np
import pytest

import libhair

DATA = next((p for p in (pathlib.Path("../shared/data"), pathlib.Path("../../shared/data")) if (p / "README.md").is_file()), None)


def native_strands(strands=1500, segments=15, seed=2):
    """The strands of a small built-in model, as (n, 3) arrays."""
    m = libhair.Model.example(seed=seed, roots=10, children=3, strands=strands, segments=segments)
    return [np.array(s) for s in m.strands]


def test_fit_reproduces_a_native_model():
    strands = native_strands()
    model, report = libhair.fit(strands)
    assert isinstance(model, libhair.Model) and isinstance(report, libhair.FitReport)
    assert report.fitted == len(strands) and report.strands == len(strands)
    assert report.mean_rel <= 0.02 and report.p95_rel <= 0.06
    assert report.leaves <= report.fitted // 8 and report.max_depth >= 2 and report.owner_mismatches == 0
    assert model.stats.leaves == report.leaves
    # strand i is the model's sample i
    assert list(report.sample[:5]) == [0, 1, 2, 3, 4]
    assert report.strand_mean.shape == (len(strands),) and np.all(report.strand_mean <= report.strand_max + 1e-6)
    assert sum(c["strands"] for c in report.clusters_list if c["depth"] == 0) == report.fitted
    assert "mean" in repr(report)
    # the model regenerates its strands like any
    assert model.update() >= 0
    assert model.strands.shape == (report.fitted, report.segments + 1, 3)


def test_fitted_model_edits_and_round_trips():
    strands = native_strands(800, 12, 4)
    model, report = libhair.fit(strands)
    model.update()
    before = model.strands.copy()
    root = model.roots[0]
    with root.edit(control_point=model.control_points - 1, whole=True) as e:
        e.move(0.0, -2.0, 1.0)
    model.update()
    after = model.strands.copy()
    moved = np.abs(after - before).sum(axis=(1, 2)) > 1e-3
    assert 0 < moved.sum() < len(moved)  # the root's strands, not the others
    model.undo()
    model.update()
    assert np.array_equal(model.strands, before)  # byte for byte
    again = libhair.Model.from_bytes(model.to_bytes())
    again.update()
    assert again.hash == model.hash and np.array_equal(again.strands, before)


def test_bad_strands_are_left_out_and_named():
    strands = native_strands(300, 10, 6)
    strands[3] = strands[3][:1]  # a bald root
    strands[7] = np.repeat(strands[7][:1], 5, axis=0)  # zero length
    strands[9] = strands[9].copy()
    strands[9][4, 1] = np.nan
    model, report = libhair.fit(strands)
    assert report.left_out == {"one vertex": 1, "zero length": 1, "not finite": 1, "far from the scalp": 0}
    assert report.fitted == len(strands) - 3 and report.sample[3] == -1 and report.status[9] == 3
    with pytest.raises(libhair.StateError, match="no strand to fit"):
        libhair.fit([np.zeros((1, 3), np.float32)] * 4)
    with pytest.raises(libhair.ArgumentError):
        libhair.fit(strands, control_points=3)


def test_a_far_root_is_kept_or_left_out():
    strands = native_strands(300, 10, 12)
    strands[5] = strands[5] + np.array([0.0, 30.0, 0.0], np.float32)  # lifted 30 cm off the head
    head = libhair.Mesh.default_head()
    model, report = libhair.fit(strands, head=head)
    assert report.fitted == len(strands) and report.far_roots >= 1 and report.root_distance[5] > 10
    assert report.strand_max[5] >= 0.9 * report.root_distance[5]  # moved onto the scalp: its error says so
    model, report = libhair.fit(strands, head=head, max_root_distance=5.0)
    assert report.left_out["far from the scalp"] >= 1 and report.sample[5] == -1 and report.status[5] == 4


def test_progress_and_cancel():
    strands = native_strands(600, 12, 8)
    seen = []
    model, report = libhair.fit(strands, progress=lambda p: seen.append(p))
    assert seen == sorted(seen) and seen[-1] == 1.0 and len(seen) > 3
    with pytest.raises(libhair.StateError, match="cancelled"):
        libhair.fit(strands, progress=lambda p: p > 0.3)


def test_usc_data_imports_and_fits():
    # a USC-HairSalon .data file written from its layout: count, then per
    # strand a vertex count and float32 xyz
    strands = native_strands(200, 10, 10)
    blob = struct.pack("<i", len(strands) + 1)
    for s in strands:
        blob += struct.pack("<i", len(s)) + np.asarray(s, "<f4").tobytes()
    blob += struct.pack("<i", 1) + np.zeros(3, "<f4").tobytes()  # a bald root
    ref = libhair.import_strands(blob)
    assert ref.info["format_name"] == "USC-HairSalon .data" and len(ref) == len(strands) + 1
    model, report = libhair.fit(ref)
    assert report.left_out["one vertex"] == 1 and report.fitted == len(strands)


@pytest.mark.skipif(DATA is None, reason="../shared/data is absent")
def test_fit_a_shared_tressfx_file():
    ref = libhair.import_strands((DATA / "tressfx_ponytail" / "tail.tfx").read_bytes())
    model, report = libhair.fit(ref)
    assert report.mean_rel <= 0.02 and report.p95_rel <= 0.06 and report.leaves <= report.fitted // 8
