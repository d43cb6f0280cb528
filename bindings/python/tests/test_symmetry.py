"""Symmetry through the bindings: Cluster.mirror, edits and strokes with
symmetry=True mirrored across the head's sagittal plane (x = 0 on the default
scalp), clusters without a mirror reported, one undo step for both sides."""

import numpy as np
import pytest

import libhair


@pytest.fixture
def pair():
    """Roots L, R mirrored across x = 0, C on the plane, U without a mirror."""
    m = libhair.Model()
    left = m.create_root((0.3, 0.45), 0.09)
    right = m.create_root((0.7, 0.45), 0.09)
    centre = m.create_root((0.5, 0.7), 0.09)
    lone = m.create_root((0.15, 0.8), 0.07)
    return m, left, right, centre, lone


def mirrored(points):
    return points * np.array([-1.0, 1.0, 1.0], np.float32)


def test_mirrors_and_plane(pair):
    m, left, right, centre, lone = pair
    assert np.array_equal(m.mirror_plane(), np.array([1, 0, 0, 0], np.float32))
    assert left.mirror == right and right.mirror == left
    assert centre.mirror == centre
    assert lone.mirror is None


def test_mirrored_edit_and_undo(pair):
    m, left, right, centre, lone = pair
    h0 = m.hash
    steps = m.undo_state.undo_steps
    with left.edit(control_point=5, symmetry=True) as e:
        e.apply(translate=(2.0, 1.0, -1.5), twist=0.5)
    assert m.undo_state.undo_steps == steps + 1
    assert np.abs(mirrored(left.gc.points) - right.gc.points).max() < 1e-4
    assert np.abs(right.gc.points - mirrored(right.gc.points)).max() > 1.0  # it moved off its old place
    m.undo()
    assert m.hash == h0
    with pytest.raises(libhair.errors.NotFoundError):
        lone.edit(symmetry=True)
    assert m.hash == h0


def test_mirrored_stroke_reports_unmirrored(pair):
    m, left, right, centre, lone = pair
    h0 = m.hash
    start = left.eval(0, 0, 0.6)
    with m.brush("comb", depth=0, radius=2.5, strength=0.8, symmetry=True) as b:
        b.stroke(start + np.linspace(0, 1, 6)[:, None] * np.array([3.0, 1.0, -2.0], np.float32))
        assert b.state.unmirrored == 0
    assert np.abs(mirrored(left.gc.points) - right.gc.points).max() < 1e-4
    m.undo()
    assert m.hash == h0
    with m.brush("comb", depth=0, radius=2.0, symmetry=True) as b:
        p = lone.eval(0, 0, 0.6)
        b.stroke([p, p + np.array([0.0, 1.0, 1.0], np.float32)])
        assert b.state.unmirrored == 1
        assert b.unmirrored == [lone]
    assert m.brush_unmirrored() == [lone]
    m.undo()
    assert m.hash == h0
