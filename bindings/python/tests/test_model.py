"""Round trips against the C library: the Pythonic API gives what the raw calls
(and the C example program) give."""

import ctypes
import re
import subprocess
from ctypes import byref

import numpy as np
import pytest

import libhair
from libhair import _ffi

lib = _ffi.lib


def raw_example(seed=1):
    """The example model through raw _ffi calls only, as a C program would build it."""
    d = _ffi.hair_ctx_desc()
    lib.hair_ctx_desc_init(byref(d))
    size = lib.hair_ctx_size(byref(d))
    mem = ctypes.create_string_buffer(size)
    ctx = ctypes.c_void_p()
    assert lib.hair_ctx_init(byref(d), mem, size, byref(ctx)) == 0
    e = _ffi.hair_example_desc()
    lib.hair_example_desc_init(byref(e))
    e.seed = seed
    assert lib.hair_example_build(ctx, byref(e)) == 0
    assert lib.hair_update(ctx) == 0
    v = _ffi.hair_strands_view()
    lib.hair_strands_get_view(ctx, byref(v))
    n = v.strand_count * v.vertices_per_strand * 3
    pts = np.ctypeslib.as_array(ctypes.cast(v.positions, ctypes.POINTER(ctypes.c_float)), (n,)).copy()
    return lib.hair_model_hash(ctx), pts.reshape(v.strand_count, v.vertices_per_strand, 3)


def test_example_equals_raw_calls(example):
    h, pts = raw_example(1)
    assert example.hash == h
    assert example.strands.shape == pts.shape == (10000, 41, 3)
    assert np.array_equal(example.strands, pts)


def test_example_equals_the_c_example_program(example, build_dir):
    prog = build_dir / "example-basic"
    if not prog.exists():
        pytest.skip("build/example-basic is not built")
    out = subprocess.run([str(prog)], capture_output=True, text=True, check=True).stdout
    st = example.stats
    assert f"clusters {st.clusters} (roots {st.roots}, leaves {st.leaves}, depth {st.max_depth})" in out
    assert f"strands {st.strands} sampled, {st.owned_strands} owned, {st.segments} segments each" in out
    m = re.search(r"root \(([^)]*)\) cm, tip \(([^)]*)\) cm", out)
    root = [float(x) for x in m.group(1).split(",")]
    tip = [float(x) for x in m.group(2).split(",")]
    s = example.strands[0]
    assert np.allclose(s[0], root, atol=0.006) and np.allclose(s[-1], tip, atol=0.006)


def test_config_defaults_and_values():
    m = libhair.Model()
    c = m.config
    assert (c.max_clusters, c.max_strands, c.max_segments, c.control_points, c.seed) == (4096, 20000, 64, 8, 1)
    m = libhair.Model(max_clusters=100, max_strands=500, max_segments=8, control_points=12, seed=7)
    c = m.config
    assert (c.max_clusters, c.max_strands, c.max_segments, c.control_points, c.seed) == (100, 500, 8, 12, 7)
    assert m.control_points == 12
    assert m.nbytes > 0 and m.roots == [] and m.strands.shape[0] == 0


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"max_clusters": 70000}, "max_clusters"),
        ({"control_points": 3}, "control_points"),
        ({"max_segments": 1000}, "max_segments"),
        ({"max_strands": -1}, "max_strands = -1"),
        ({"seed": "x"}, "seed must be an integer"),
        ({"max_clusters": 1.5}, "max_clusters must be an integer"),
    ],
)
def test_bad_config_raises_argument_error(kwargs, words):
    with pytest.raises(libhair.ArgumentError, match=words) as e:
        libhair.Model(**kwargs)
    assert isinstance(e.value, ValueError) and e.value.code == -1 and e.value.name == "HAIR_E_ARGUMENT"


def test_tree_traversal(small):
    roots = small.roots
    assert len(roots) == 6 and small.first_root == roots[0]
    assert roots[0].prev_sibling is None and roots[-1].next_sibling is None
    for a, b in zip(roots, roots[1:]):
        assert a.next_sibling == b and b.prev_sibling == a
    r = roots[2]
    assert r.is_root and r.depth == 0 and r.parent is None and not r.is_leaf
    kids = r.children
    assert len(kids) == 3 == r.child_count and r.first_child == kids[0]
    for k in kids:
        assert k.parent == r and k.depth == 1 and not k.is_root
        for g in k.children:
            assert g.parent == k and g.depth == 2 and g.is_leaf
    st = small.stats
    all_clusters = list(small.clusters())
    assert len(all_clusters) == st.clusters == 6 * (1 + 3 + 9)
    assert len(set(all_clusters)) == st.clusters
    assert len(small.leaves()) == st.leaves == 54
    assert small.cluster(r.id) == r


def test_strand_ranges_partition_the_buffer(small):
    n = small.strand_count
    assert small.strand_shape == (n, small.vertices_per_strand) == small.strands.shape[:2] and small.vertices_per_strand == 17
    seen = np.zeros(n, bool)
    for leaf in small.leaves():
        rg = leaf.strand_range
        assert not seen[rg.start : rg.stop].any()
        seen[rg.start : rg.stop] = True
        if len(rg):
            assert small.strand_info(rg.start).owner == leaf
            assert np.shares_memory(leaf.strands, small.strands)
            assert np.array_equal(leaf.strands, small.strands[rg.start : rg.stop])
    assert seen.all()
    for c in small.clusters():
        if not c.is_leaf:
            assert len(c.strand_range) == 0


def test_strand_info_and_find_owner(small):
    for i in (0, 17, small.strand_count - 1):
        info = small.strand_info(i)
        assert info.index == i and 0.8 - 1e-6 <= info.eta <= 1.0
        owner, r, theta = small.find_owner(*info.root_uv)
        assert owner == info.owner
        assert r == pytest.approx(info.r, abs=1e-5) and theta == pytest.approx(info.theta, abs=1e-5)
        # the root vertex lies on the scalp at the strand's (u, v)
        pos, normal = small.scalp.eval(*info.root_uv)
        assert np.allclose(small.strands[i, 0], pos, atol=1e-4)
        assert abs(np.linalg.norm(normal) - 1) < 1e-5


def test_strand_info_out_of_range(small):
    n = small.strand_count
    with pytest.raises(libhair.ArgumentError, match=rf"strand index {n} is outside 0\.\.{n - 1}"):
        small.strand_info(n)
    with pytest.raises(libhair.ArgumentError, match="index = -1"):
        small.strand_info(-1)


def test_find_owner_bald_and_bad():
    m = libhair.Model(max_strands=100)
    with pytest.raises(libhair.NotFoundError, match=r"no cluster owns scalp point \(0.5, 0.5\)") as e:
        m.find_owner(0.5, 0.5)
    assert e.value.code == -6 and isinstance(e.value, LookupError)
    with pytest.raises(libhair.ArgumentError, match="u = nan is not finite"):
        m.find_owner(float("nan"), 0.5)


def test_scalp_grid_round_trip():
    m = libhair.Model(max_strands=100)
    g = m.scalp.grid
    assert g.shape == (9, 9, 3) and m.scalp.cols == 9 and m.scalp.rows == 9
    # the patch interpolates its grid
    for j, i in ((0, 0), (4, 4), (8, 2)):
        pos, _n = m.scalp.eval(i / 8, j / 8)
        assert np.allclose(pos, g[j, i], atol=1e-5)
    h = m.hash
    flat = np.stack(np.meshgrid(np.linspace(-5, 5, 4), np.linspace(-4, 4, 5)), -1)
    grid = np.concatenate([flat, np.full((5, 4, 1), 9.0)], -1).astype(np.float32)
    m.scalp.grid = grid
    assert np.array_equal(m.scalp.grid, grid) and (m.scalp.cols, m.scalp.rows) == (4, 5)
    assert m.hash != h
    m.scalp.set_default()
    assert np.array_equal(m.scalp.grid, g) and m.hash == h


def test_scalp_bad_grid():
    m = libhair.Model(max_strands=100)
    h = m.hash
    with pytest.raises(libhair.ArgumentError, match="outside 3..32"):
        m.scalp.grid = np.zeros((2, 5, 3))
    bad = m.scalp.grid
    bad[1, 1, 2] = np.inf
    with pytest.raises(libhair.ArgumentError, match="point 10 coordinate 2 = inf must be finite"):
        m.scalp.grid = bad
    with pytest.raises(libhair.ArgumentError, match=r"shape \(rows, cols, 3\)"):
        m.scalp.grid = np.zeros((4, 4))
    assert m.hash == h


def test_configure_strands(small):
    s = small.strand_settings
    # the built-in styles sample their roots per cm^2 of scalp (no bald crown)
    assert (s.count, s.segments, s.sampling) == (2000, 16, libhair.SAMPLING_AREA)
    assert s.tip_variation == pytest.approx(0.35)  # the default cut's tapered ends
    small.configure_strands(count=500, segments=8, tip_variation=0.0, sampling="area")
    assert small.strand_settings == libhair.StrandSettings(500, 8, 0.0, libhair.SAMPLING_AREA)
    small.update()
    assert small.strands.shape == (500, 9, 3)
    assert all(small.strand_info(i).eta == 1.0 for i in range(0, 500, 50))
    # the Table 1 model holds 20000 strands at most
    with pytest.raises(libhair.CapacityError) as e:
        small.configure_strands(count=10**6)
    assert e.value.code == -2 and "count" in str(e.value)
    with pytest.raises(libhair.ArgumentError, match="sampling = 'grid'"):
        small.configure_strands(sampling="grid")
    with pytest.raises(libhair.ArgumentError, match="tip_variation"):
        small.configure_strands(tip_variation=2.0)
    assert small.strand_settings.count == 500


def test_clear(small):
    roots = small.roots
    small.clear()
    assert small.roots == [] and small.stats.clusters == 0
    assert not roots[0].valid
    with pytest.raises(libhair.StaleHandleError):
        roots[0].depth
    small.update()
    assert small.strands.shape[0] == 0


def test_stats_and_dirty(small):
    st = small.stats
    assert st.dirty_clusters == 0 and st.strands == 2000
    assert st.owned_strands == small.strand_count == small.strands.shape[0] > 1900
    small.invalidate()
    assert small.stats.dirty_clusters == st.leaves
    small.update()
    assert small.stats.dirty_clusters == 0


def test_repr(small):
    assert "54 leaves" in repr(small)
    assert "depth 0" in repr(small.roots[0])
