"""The density map as a numpy array and partings as (N, 2) arrays: set and get
round trip, the map thins the roots where painted, strokes as context managers
undo in one step and cancel on an exception, partings keep ownership on their
side, bad input is refused by name, and both survive a model file."""

import numpy as np
import pytest

import libhair

N = libhair.DENSITY_MAP_SIZE


def _owner_centres(model):
    """(roots (n, 2), owner centres (n, 2)) of every strand."""
    roots, centres = [], []
    for i in range(model.strand_count):
        info = model.strand_info(i)
        roots.append(info.root_uv)
        centres.append(info.owner.scalp_contour.center)
    return np.array(roots, np.float64), np.array(centres, np.float64)


def _cross(a, b, c, d):
    """Proper crossing of segments ab and cd (arrays of points for a, b)."""
    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])

    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


def test_density_map_round_trip_and_default(small):
    m = small.density
    assert m.shape == (N, N) and m.dtype == np.float32
    assert np.all(m == 1) and not small.has_density
    painted = np.ones((N, N), np.float32)
    painted[:, : N // 2] = 0.25  # the left half, u < 0.5
    small.density = painted
    assert small.has_density
    assert np.array_equal(small.density, painted)
    assert small.density_at(0.2, 0.5) == pytest.approx(0.25)
    assert small.density_at(0.8, 0.5) == pytest.approx(1.0)
    # the copy is a copy
    m = small.density
    m[:] = 0
    assert small.density[0, 0] == 0.25
    small.undo()
    assert not small.has_density
    small.redo()
    small.clear_density()
    assert not small.has_density


def test_density_thins_the_roots_in_proportion():
    model = libhair.Model(max_strands=10000, max_segments=8)
    model.create_root(center=(0.5, 0.5), radius=0.9, length=10)
    model.configure_strands(count=10000, segments=8)
    model.update()
    assert model.strand_count == 10000
    painted = np.ones((N, N), np.float32)
    painted[:, N // 2 :] = 0.3  # the right half
    model.density = painted
    model.update()
    u = np.array([model.strand_info(i).root_uv[0] for i in range(model.strand_count)])
    left, right = np.count_nonzero(u < 0.5 - 2 / N), np.count_nonzero(u > 0.5 + 2 / N)
    assert right / left == pytest.approx(0.3, rel=0.1)
    # painting zero is bald
    model.density = np.zeros((N, N), np.float32)
    model.update()
    assert model.strand_count == 0


def test_density_map_refused_by_name(small):
    with pytest.raises(libhair.ArgumentError, match=r"shape \(128, 128\)"):
        small.density = np.ones((64, 64))
    bad = np.ones((N, N), np.float32)
    bad[3, 5] = 1.5
    with pytest.raises(libhair.ArgumentError, match=r"cell 5, 3\) = 1\.5"):
        small.density = bad
    bad[3, 5] = np.nan
    with pytest.raises(libhair.ArgumentError, match=r"= nan"):
        small.density = bad
    assert not small.has_density


def test_density_stroke_one_undo_step_and_cancel(small):
    before = small.strands.copy()
    undo = small.undo_state.undo_steps
    with small.density_stroke(radius=0.15, value=0.0, strength=1.0, falloff="constant") as s:
        for k in range(5):
            s.dab(0.3 + 0.05 * k, 0.5)
            small.update()  # the strands follow as it paints
    assert small.undo_state.undo_steps == undo + 1
    assert small.density_at(0.4, 0.5) == 0.0
    small.update()
    assert small.strand_count < before.shape[0]
    small.undo()
    small.update()
    assert np.array_equal(small.strands, before)
    # an exception inside the block cancels the stroke, bit for bit
    with pytest.raises(RuntimeError):
        with small.density_stroke(radius=0.3) as s:
            s.dab(0.5, 0.5)
            raise RuntimeError("artist changed their mind")
    assert not small.has_density
    small.update()
    assert np.array_equal(small.strands, before)
    with pytest.raises(libhair.ArgumentError, match="falloff 'fuzzy'"):
        small.density_stroke(falloff="fuzzy")
    with pytest.raises(libhair.ArgumentError, match=r"radius = 2 must be in \(0, 1\]"):
        small.density_stroke(radius=2).begin()
    s = small.density_stroke()
    with pytest.raises(libhair.StateError):
        s.dab(0.5, 0.5)
    with s:
        with pytest.raises(libhair.ArgumentError, match="pressure = 3"):
            s.dab(0.5, 0.5, pressure=3)
        with pytest.raises(libhair.StateError, match="a density stroke is open"):
            small.add_parting([[0.1, 0.1], [0.2, 0.2]])


def test_partings_as_arrays(small):
    line = np.array([[0.5, 0.0], [0.5, 0.4], [0.55, 1.0]], np.float32)
    assert small.partings == []
    assert small.add_parting(line) == 0
    assert small.add_parting([[0.1, 0.2], [0.3, 0.25]]) == 1
    got = small.partings
    assert len(got) == 2 and got[0].shape == (3, 2) and got[0].dtype == np.float32
    assert np.array_equal(got[0], line)
    assert small.parting_between((0.4, 0.2), (0.6, 0.2)) == 0
    assert small.parting_between((0.1, 0.8), (0.3, 0.8)) is None
    small.set_parting(1, [[0.1, 0.6], [0.3, 0.65]])
    assert small.parting(1)[0, 1] == pytest.approx(0.6)
    small.remove_parting(0)
    assert len(small.partings) == 1
    small.undo()
    assert np.array_equal(small.parting(0), line)
    with pytest.raises(IndexError, match="the model has 2 partings"):
        small.parting(5)
    with pytest.raises(libhair.ArgumentError, match=r"shape \(N, 2\)"):
        small.add_parting([0.1, 0.2, 0.3])
    with pytest.raises(libhair.ArgumentError, match=r"uv\[3\] \(point 1, v\) = nan"):
        small.add_parting([[0.1, 0.2], [0.3, np.nan]])
    with pytest.raises(libhair.ArgumentError, match="points = 1 must be in 2..64"):
        small.add_parting([[0.1, 0.2]])
    with pytest.raises(libhair.ArgumentError, match="points = 65"):
        small.add_parting(np.full((65, 2), 0.5))
    with pytest.raises(libhair.ArgumentError, match=r"= 1\.5 must be finite and in \[0, 1\]"):
        small.set_parting(0, [[0.1, 1.5], [0.2, 0.2]])


def test_partings_keep_ownership_on_their_side(example):
    line = np.array([[0.5, 0.0], [0.48, 0.5], [0.5, 1.0]], np.float32)
    roots, centres = _owner_centres(example)
    a, b = line[:-1].astype(np.float64), line[1:].astype(np.float64)
    across = sum(np.count_nonzero(_cross(roots, centres, a[k], b[k])) for k in range(len(a)))
    assert across > 50  # without the parting, ownership does cross the line
    example.add_parting(line)
    example.update()
    roots, centres = _owner_centres(example)
    across = sum(np.count_nonzero(_cross(roots, centres, a[k], b[k])) for k in range(len(a)))
    assert across == 0
    assert example.strand_count > 9900


def test_density_and_partings_saved(small, tmp_path):
    painted = np.ones((N, N), np.float32)
    painted[40:80, 40:80] = 0.0
    small.density = painted
    small.add_parting([[0.2, 0.2], [0.8, 0.3]])
    path = tmp_path / "painted.hairmodel"
    small.save(path)
    back = libhair.Model.load(path)
    assert back.hash == small.hash
    assert np.array_equal(back.density, painted)
    assert len(back.partings) == 1 and np.array_equal(back.partings[0], small.partings[0])
    back.update()
    small.update()
    assert np.array_equal(back.strands, small.strands)
