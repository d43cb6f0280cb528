"""Brush strokes (Model.brush, libhair.brush) and frizz (Cluster.frizz), against
what the C library promises: one undo step a stroke, cancel on an exception,
each tool changing the model at depth 0 and at the leaves, frizz kept with the
cluster and the model file."""

import numpy as np
import pytest

import libhair


def down_the_hair(cluster, t0=0.3, t1=0.95, n=10):
    """Points along a cluster's skeleton, from t0 to t1."""
    return np.stack([cluster.eval(0, 0, t) for t in np.linspace(t0, t1, n)])


@pytest.mark.parametrize("tool", libhair.brush.TOOLS)
@pytest.mark.parametrize("depth", [0, "leaves"])
def test_every_tool_changes_the_model_and_undoes_exactly(small, tool, depth):
    root = small.roots[2]
    before_hash, before_strands = small.hash, small.strands.copy()
    steps = small.undo_state.undo_steps
    path = down_the_hair(root)
    if tool == "comb":
        path = path + np.linspace(0, 1, len(path))[:, None] * np.array([4.0, 0.0, 2.0], np.float32)
    with small.brush(tool, depth=depth, radius=3.0, strength=0.8) as b:
        assert small.brush_open and b.is_open
        if tool == "cut":
            assert b.sample(path[4])
        else:
            assert b.stroke(path) > 0
        small.update()  # the strands can follow during a stroke
        state = b.state
        assert state.open and state.tool == tool and state.samples >= 1 and state.stroke_clusters >= 1
    assert not small.brush_open and not b.is_open
    assert small.undo_state.undo_steps == steps + 1
    brushed_hash = small.hash
    assert brushed_hash != before_hash
    small.update()
    assert not np.array_equal(small.strands, before_strands)
    small.undo()
    small.update()
    assert small.hash == before_hash and np.array_equal(small.strands, before_strands)
    small.redo()
    assert small.hash == brushed_hash


def test_an_exception_cancels_the_stroke_bit_for_bit(small):
    root = small.roots[0]
    before_hash, before_strands = small.hash, small.strands.copy()
    with pytest.raises(RuntimeError):
        with small.brush("comb", radius=3.0, strength=1.0) as b:
            b.stroke(down_the_hair(root) + [2.0, 0.0, 0.0])
            assert small.hash != before_hash
            raise RuntimeError("the user let go")
    assert not small.brush_open
    small.update()
    assert small.hash == before_hash and np.array_equal(small.strands, before_strands)
    with pytest.raises(libhair.StateError):
        b.sample(root.eval(0, 0, 0.5))


def test_comb_keeps_the_length_and_the_root(small):
    root = small.roots[3]
    gc0 = root.gc
    ts = np.linspace(0, 1, 401)

    def length(c):
        p = np.stack([c.eval(0, 0, t) for t in ts]).astype(np.float64)
        return np.linalg.norm(np.diff(p, axis=0), axis=1).sum()

    len0 = length(root)
    p = root.eval(0, 0, 0.5)
    with small.brush("comb", radius=3.0, strength=1.0) as b:
        b.stroke(p + np.linspace(0, 1, 12)[:, None] * np.array([8.0, 0.0, 3.0], np.float32))
    gc1 = root.gc
    assert np.array_equal(gc1.points[0], gc0.points[0])
    assert abs(length(root) / len0 - 1) < 0.01
    assert np.abs(gc1.points - gc0.points).max() > 2.0


def test_comb_with_move_root_slides_the_root_over_the_scalp(small):
    root = small.roots[3]
    gc0, sc0 = root.gc, root.scalp_contour
    before = small.hash
    p = root.eval(0, 0, 0.05)
    with small.brush("comb", radius=3.0, strength=1.0, move_root=True) as b:
        b.stroke(p + np.linspace(0, 1, 12)[:, None] * np.array([3.0, 0.0, 0.0], np.float32))
    gc1, sc1 = root.gc, root.scalp_contour
    assert np.linalg.norm(gc1.points[0] - gc0.points[0]) > 0.5  # the root moved...
    assert not np.array_equal(sc1.center, sc0.center)  # ...and its contour with it
    small.update()
    small.undo()
    assert small.hash == before


def test_rays_and_pixels(small):
    root = small.roots[1]
    p = root.eval(0, 0, 0.5)
    eye = p + np.array([0.0, 0.0, 50.0], np.float32)
    with small.brush("puff", radius=1.0) as b:
        hit = b.locate(ray=(eye, p - eye))
        assert hit is not None
        centre, radius = hit
        assert radius == 1.0 and np.allclose(centre[:2], p[:2], atol=1e-3)
        assert b.locate(ray=(eye, eye - p)) is None  # away from the hair
        assert not b.sample(ray=(eye, eye - p))
    cam = libhair.Camera(eye=tuple(float(x) for x in eye), target=tuple(float(x) for x in p), fov_y=0.6)
    with small.brush("smooth", radius=30.0, camera=cam, viewport_height=600) as b:
        centre, radius = b.locate(p)
        assert radius == pytest.approx(30 * 2 * 50 * np.tan(0.3) / 600, rel=1e-4)


def test_bad_input_names_the_field(small):
    with pytest.raises(libhair.ArgumentError, match="perm"):
        small.brush("perm")
    with pytest.raises(libhair.ArgumentError, match="no inverse"):
        small.brush("comb", strength=-0.5)
    with pytest.raises(libhair.ArgumentError, match="falloff"):
        small.brush("smooth", falloff="wobbly")
    with small.brush("clump", strength=-0.5) as b:
        with pytest.raises(libhair.ArgumentError, match="sample.radius"):
            b.sample((0.0, 0.0, 0.0), radius=-1.0)
        with pytest.raises(libhair.ArgumentError, match="point or a ray"):
            b.sample()
        with pytest.raises(libhair.StateError, match="brush stroke is open"):
            small.roots[0].subdivide(count=2) if small.roots[0].is_leaf else small.roots[0].delete()
        with pytest.raises(libhair.StateError):
            small.brush("comb")
    assert small.undo_state.undo_steps == 0 or not small.brush_open


def test_frizz_is_inherited_saved_and_deterministic(small):
    root = small.roots[0]
    leaf = root.children[0].children[0]
    plain = small.strands.copy()
    assert root.frizz is None and leaf.strand_frizz is None
    root.frizz = libhair.Frizz(amplitude=0.6, frequency=5.0, ramp=0.3, seed=9)
    assert leaf.frizz is None and leaf.strand_frizz == root.frizz
    small.update()
    frizzed = small.strands.copy()
    mine = np.zeros(len(frizzed), bool)
    for l in root.walk():
        if l.is_leaf:
            mine[l.strand_range.start : l.strand_range.stop] = True
    moved = np.any(frizzed != plain, axis=(1, 2))
    assert np.array_equal(moved, mine)  # only the frizzed root's strands
    assert np.array_equal(frizzed[:, 0], plain[:, 0])  # roots stay on the scalp
    copy = libhair.Model.from_bytes(small.to_bytes())
    copy.update()
    assert copy.hash == small.hash and np.array_equal(copy.strands, frizzed)
    # an own frizz of amplitude 0 keeps the root's off that leaf
    leaf.frizz = libhair.Frizz(amplitude=0.0)
    small.update()
    r = leaf.strand_range
    assert np.array_equal(small.strands[r.start : r.stop], plain[r.start : r.stop])
    small.undo()
    small.undo()
    small.update()
    assert np.array_equal(small.strands, plain)
    with pytest.raises(libhair.ArgumentError, match="frizz.frequency"):
        root.frizz = libhair.Frizz(frequency=0.0)


def test_frizz_brush_paints_frizz(small):
    root = small.roots[4]
    with small.brush("frizz", radius=3.0, strength=1.0, frizz=libhair.Frizz(amplitude=0.8, seed=4)) as b:
        b.stroke(down_the_hair(root))
    assert root.frizz is not None and 0.4 < root.frizz.amplitude <= 0.8 and root.frizz.seed == 4
