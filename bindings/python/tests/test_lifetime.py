"""Memory safety: views without copies that keep the model's memory alive, and
clusters that raise, never crash, once their model is gone."""

import ctypes
import gc

import numpy as np
import pytest

import libhair


def base_chain(a):
    """Every object on the .base / .obj chain of a numpy array."""
    out = []
    o = a
    while o is not None:
        out.append(o)
        o = getattr(o, "base", None) if isinstance(o, np.ndarray) else getattr(o, "obj", None)
    return out


def test_strands_view_is_not_a_copy(small):
    a = small.strands
    b = small.strands
    assert a.dtype == np.float32 and a.shape == (small.strand_count, 17, 3)
    assert np.shares_memory(a, b)
    # inside the model's own block, no copy made
    start = ctypes.addressof(small._buf)
    assert start <= a.ctypes.data < start + small.nbytes
    assert a.ctypes.data + a.nbytes <= start + small.nbytes
    assert a.flags.c_contiguous


def test_strands_view_is_read_only(small):
    a = small.strands
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0, 0] = 1.0
    with pytest.raises(ValueError):
        a.flags.writeable = True


def test_view_reads_the_latest_update(small):
    a = small.strands
    before = a.copy()
    leaf = small.leaves()[0]
    g = leaf.gc
    g.points[1:] += np.float32(1.0)
    leaf.set_gc(g)
    small.update()
    rg = leaf.strand_range
    assert not np.array_equal(a[rg.start : rg.stop], before[rg.start : rg.stop])
    assert np.array_equal(a, small.strands)


def test_strands_survive_the_model():
    m = libhair.Model.example(seed=2, roots=4, children=2, strands=500, segments=8)
    a = m.strands
    leaf = m.leaves()[0]
    leaf_view, leaf_range = leaf.strands, leaf.strand_range
    want = a.copy()
    chain = base_chain(a)
    assert any(o is m._buf for o in chain), chain
    cluster = m.roots[0]
    del m
    gc.collect()
    # the memory is still there: reading is fine, and the same
    assert np.array_equal(a, want)
    assert len(leaf_range) > 0 and np.array_equal(leaf_view, want[leaf_range.start : leaf_range.stop])
    with pytest.raises(libhair.StaleHandleError, match="Model no longer exists"):
        cluster.gc
    with pytest.raises(libhair.HairError):
        cluster.subdivide()
    with pytest.raises(libhair.StaleHandleError):
        cluster.model
    assert not cluster.valid
    assert "model gone" in repr(cluster)


def test_every_cluster_method_raises_after_the_model_is_gone():
    m = libhair.Model.example(seed=2, roots=2, children=2, strands=100, segments=4)
    c = m.roots[0]
    del m
    gc.collect()
    calls = [
        lambda: c.parent, lambda: c.children, lambda: c.first_child, lambda: c.next_sibling,
        lambda: c.prev_sibling, lambda: c.depth, lambda: c.is_leaf, lambda: c.strand_range,
        lambda: c.strands, lambda: c.gc, lambda: c.scalp_contour, lambda: c.eval(0, 0, 0),
        lambda: c.frame(0), lambda: c.closest_point((0, 0, 0)), lambda: c.subdivide(),
        lambda: c.delete(), lambda: c.delete_children(), lambda: list(c.walk()),
        lambda: c.edit(), lambda: c.curl(), lambda: c.paste_onto([]), lambda: c.bind((0, 0, 0)),
        lambda: c.bind_temporary([]), lambda: c.release_temporary(), lambda: c.temporary_binder,
    ]
    for call in calls:
        with pytest.raises(libhair.StaleHandleError):
            call()
    assert not c.visible(0)


def test_an_open_edit_keeps_its_model():
    m = libhair.Model.example(seed=2, roots=2, children=2, strands=100, segments=4)
    e = m.roots[0].edit()
    del m
    gc.collect()
    e.move(0, -1, 0)  # the edit holds the model: still safe
    e.end()


def test_model_is_freed_when_nothing_holds_it():
    m = libhair.Model(max_strands=100)
    import weakref

    r = weakref.ref(m)
    c = m.create_root((0.5, 0.5), 0.1)  # clusters do not keep the model alive
    del m
    gc.collect()
    assert r() is None and not c.valid


def test_clusters_compare_by_model_and_handle(small):
    a = small.roots[0]
    b = small.roots[0]
    assert a == b and hash(a) == hash(b) and a is not b
    assert a != small.roots[1]
    assert len({a, b, small.roots[1]}) == 2
