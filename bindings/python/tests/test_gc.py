"""Generalized cylinders: get/set round trips, eq. 4 against numpy, frames,
subdivision and deletion, and the exceptions bad input raises."""

import math

import numpy as np
import pytest

import libhair


def eq4(gc, frame, r, theta, t):
    """Paper eq. 4 from the GC parameters and the frame at t, in float64."""
    K = gc.control_points
    u = t * (K - 1)
    i = min(int(u), K - 2)
    a = u - i

    def lin(x):
        return (1 - a) * float(x[i]) + a * float(x[i + 1])

    R = (1 - a) * gc.contour_radius(i, theta) + a * gc.contour_radius(i + 1, theta)
    th = theta + lin(gc.twist)
    return (
        frame.position.astype(np.float64)
        + r * R * (math.cos(th) * lin(gc.scale_n) * frame.normal + math.sin(th) * lin(gc.scale_b) * frame.binormal)
    )


def test_gc_round_trip(small):
    c = small.leaves()[5]
    g = c.gc
    assert g.points.shape == (8, 3) and g.offsets.shape == (8, 32) and g.normal0.shape == (3,)
    assert g.points.dtype == np.float32
    h = small.hash
    c.set_gc(g)
    assert small.hash == h
    g2 = c.gc
    for f in ("points", "radius", "offsets", "scale_n", "scale_b", "twist", "normal0"):
        assert np.array_equal(getattr(g, f), getattr(g2, f)), f
    # a change comes back bit for bit and changes the hash
    g2.twist[:] = np.linspace(0, 6, 8, dtype=np.float32)
    g2.points[-1] += np.float32(0.5)
    c.gc = g2
    g3 = c.gc
    assert np.array_equal(g3.twist, g2.twist) and np.array_equal(g3.points, g2.points)
    assert small.hash != h
    # the returned GC is a copy: changing it changes nothing
    g3.radius[:] = 99
    assert not np.array_equal(c.gc.radius, g3.radius)


def test_set_gc_marks_only_the_subtree_dirty(small):
    leaf = small.leaves()[0]
    before = small.strands.copy()
    g = leaf.gc
    g.twist[:] = np.linspace(0, 12, 8, dtype=np.float32)
    leaf.set_gc(g)
    assert small.stats.dirty_clusters == 1
    small.update()
    after = small.strands
    rg = leaf.strand_range
    mask = np.zeros(len(after), bool)
    mask[rg.start : rg.stop] = True
    assert np.array_equal(before[~mask], after[~mask])
    assert not np.array_equal(before[mask], after[mask])


@pytest.mark.parametrize("t", [0.0, 0.13, 0.5, 0.77, 1.0])
@pytest.mark.parametrize("r, theta", [(0.0, 0.0), (1.0, 0.3), (0.6, 2.9), (0.8, -1.7)])
def test_eval_is_equation_4(small, r, theta, t):
    c = small.leaves()[7]
    g = c.gc
    g.twist[:] = np.linspace(0.2, 5.0, 8, dtype=np.float32)
    g.scale_n[:] = np.linspace(1.0, 1.6, 8, dtype=np.float32)
    g.offsets[:, ::4] += np.float32(0.05)
    c.set_gc(g)
    want = eq4(c.gc, c.frame(t), r, theta, t)
    assert np.allclose(c.eval(r, theta, t), want, atol=2e-5)


def test_frame_is_orthonormal_and_on_the_skeleton(small):
    c = small.roots[1]
    g = c.gc
    for k in range(g.control_points):
        f = c.frame(k / (g.control_points - 1))
        assert np.allclose(f.position, g.points[k], atol=1e-4)
        m = np.stack([f.tangent, f.normal, f.binormal])
        assert np.allclose(m @ m.T, np.eye(3), atol=1e-5)
        assert np.allclose(np.cross(f.tangent, f.normal), f.binormal, atol=1e-5)
    # eval at r = 0 is the skeleton
    assert np.allclose(c.eval(0, 1.0, 0.4), c.frame(0.4).position)


def test_closest_point(small):
    c = small.roots[0]
    for t in (0.0, 0.25, 0.6, 1.0):
        tt, d = c.closest_point(c.eval(0, 0, t))
        assert tt == pytest.approx(t, abs=2e-3) and d < 1e-3
    with pytest.raises(libhair.ArgumentError, match=r"p must have shape \(3,\)"):
        c.closest_point([1, 2])


def test_scalp_contour(small):
    root = small.roots[0]
    sc = root.scalp_contour
    assert sc.center.shape == (2,) and sc.offsets.shape == (32,) and 0 < sc.radius <= 1
    for kid in root.children:
        assert np.linalg.norm(kid.scalp_contour.center - sc.center) <= sc.radius + np.abs(sc.offsets).max() + 1e-6


def test_create_root_and_subdivide():
    m = libhair.Model(max_clusters=64, max_strands=1000)
    offsets = 0.02 * np.cos(np.arange(32) * 2 * np.pi / 32 * 3)
    r = m.create_root((0.5, 0.3), 0.12, offsets=offsets, length=25, straight=True)
    assert m.roots == [r] and r.is_leaf and r.depth == 0
    sc = r.scalp_contour
    assert np.allclose(sc.center, (0.5, 0.3)) and sc.radius == pytest.approx(0.12)
    assert np.allclose(sc.offsets, offsets, atol=1e-7)
    g = r.gc
    assert np.linalg.norm(g.points[-1] - g.points[0]) == pytest.approx(25, rel=1e-4)
    pos, normal = m.scalp.eval(0.5, 0.3)
    assert np.allclose(g.points[0], pos, atol=1e-4)
    kids = r.subdivide(count=8, rho_scalp=1.2, relax_iterations=10)
    assert len(kids) == 8 and r.children == kids and all(k.parent == r for k in kids)
    m.update()
    assert sum(len(k.strand_range) for k in kids) == m.strand_count > 0
    # an already subdivided cluster
    with pytest.raises(libhair.StateError, match="already has 8 children") as e:
        r.subdivide(count=2)
    assert e.value.code == -4 and e.value.function == "hair_cluster_subdivide"
    r.delete_children()
    assert r.is_leaf and not any(k.valid for k in kids)
    assert len(r.subdivide(count=3)) == 3


def test_delete_makes_handles_stale(small):
    root = small.roots[0]
    kid = root.children[0]
    leaf = kid.children[0]
    n = small.stats.clusters
    root.delete()
    assert small.stats.clusters == n - 13
    for c in (root, kid, leaf):
        assert not c.valid
        with pytest.raises(libhair.StaleHandleError, match=f"cluster {c.id:#x} is stale"):
            c.gc
    with pytest.raises(libhair.StaleHandleError):
        leaf.subdivide()
    with pytest.raises(libhair.StaleHandleError):
        root.delete()
    with pytest.raises(libhair.StaleHandleError, match="is not a live cluster"):
        small.cluster(root.id)
    assert "stale" in repr(root)


def test_handle_of_another_model_is_not_followed(small):
    other = libhair.Model(max_strands=100)
    c = libhair.Cluster(other, small.roots[0].id)
    assert not c.valid
    with pytest.raises(libhair.StaleHandleError):
        c.eval(0, 0, 0)
    assert c != small.roots[0]


def test_nan_radius_is_an_argument_error_naming_radius():
    m = libhair.Model(max_strands=100)
    with pytest.raises(libhair.ArgumentError, match="radius") as e:
        m.create_root((0.5, 0.5), float("nan"))
    assert e.value.code == -1 and "nan" in e.value.message
    assert m.roots == []


def test_set_gc_rejects_bad_values_and_changes_nothing(small):
    c = small.leaves()[3]
    h = small.hash
    cases = [
        ("radius", lambda g: g.radius.__setitem__(2, np.nan), r"radius\[2\] = nan must be in \(0, 1e6\] cm"),
        ("far", lambda g: g.points.__setitem__((3, 0), 2e6), r"points\[3\] \(2e\+6, .*\) must be finite, \|x\| <= 1e6 cm"),
        ("scale_n", lambda g: g.scale_n.__setitem__(0, -1), r"scale_n\[0\] = -1"),
        ("twist", lambda g: g.twist.__setitem__(1, np.inf), r"twist\[1\] = inf"),
        ("points", lambda g: g.points.__setitem__(1, g.points[0]), "coincide"),
        ("offsets", lambda g: g.offsets.__setitem__((0, 3), -100), r"offsets\[3\]"),
    ]
    for name, spoil, words in cases:
        g = c.gc
        spoil(g)
        with pytest.raises(libhair.ArgumentError, match=words):
            c.set_gc(g)
        assert small.hash == h, name
    g = c.gc
    g.points = g.points[:5]
    with pytest.raises(libhair.ArgumentError, match=r"gc.points must have shape \(8, 3\), got \(5, 3\)"):
        c.set_gc(g)
    with pytest.raises(libhair.ArgumentError, match="takes a libhair.GC"):
        c.set_gc({"points": 1})
    assert small.hash == h


@pytest.mark.parametrize(
    "kwargs, err, words",
    [
        ({"count": 0}, libhair.ArgumentError, "count = 0 must be in 1..256"),
        ({"count": 300}, libhair.ArgumentError, "count = 300"),
        ({"rho_scalp": 0.0}, libhair.ArgumentError, "rho_scalp"),
        ({"rho_world": float("nan")}, libhair.ArgumentError, "rho_world = nan"),
        ({"relax_iterations": 5000}, libhair.ArgumentError, "relax_iterations"),
        ({"count": -2}, libhair.ArgumentError, "count = -2"),
    ],
)
def test_subdivide_bad_arguments(small, kwargs, err, words):
    leaf = small.leaves()[0]
    h = small.hash
    with pytest.raises(err, match=words):
        leaf.subdivide(**kwargs)
    assert small.hash == h and leaf.is_leaf


def test_capacity_errors():
    m = libhair.Model(max_clusters=5, max_strands=100)
    r = m.create_root((0.5, 0.5), 0.2)
    with pytest.raises(libhair.CapacityError, match="children need") as e:
        r.subdivide(count=8)
    assert e.value.code == -2 and r.is_leaf
    r.subdivide(count=4)
    with pytest.raises(libhair.CapacityError, match="all 5 clusters in use"):
        m.create_root((0.2, 0.5), 0.1)
    with pytest.raises(libhair.CapacityError):
        libhair.Model(max_clusters=100).build_example()


def test_eval_bad_input(small):
    c = small.roots[0]
    with pytest.raises(libhair.ArgumentError, match="theta = nan is not finite"):
        c.eval(0.5, float("nan"), 0.5)
    with pytest.raises(libhair.ArgumentError, match="t must be a number"):
        c.frame("middle")
    with pytest.raises(libhair.ArgumentError, match="center"):
        small.create_root((1.5, 0.5), 0.1)
    with pytest.raises(libhair.ArgumentError, match="length"):
        small.create_root((0.5, 0.5), 0.1, length=-1)
    with pytest.raises(libhair.ArgumentError, match=r"contour.offsets must have shape \(32,\)"):
        small.create_root((0.5, 0.5), 0.1, offsets=[0.0] * 8)
