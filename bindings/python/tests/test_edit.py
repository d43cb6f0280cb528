"""Editing (paper §5): edits as context managers, curl, copy/paste, temporary
binding, undo/redo and selection, against what the C library promises."""

import numpy as np
import pytest

import libhair


def skeletons(cluster):
    return np.stack([c.gc.points for c in cluster.walk()])


def test_edit_moves_the_subtree_and_is_one_undo_step(small):
    root = small.roots[1]
    before_hash, before_strands = small.hash, small.strands.copy()
    before = skeletons(root)
    steps = small.undo_state.undo_steps
    with root.edit() as e:
        assert small.edit_open and e.is_open
        e.move(0.0, -2.0, 1.0)
        small.update()  # strands can follow during a drag
    assert not small.edit_open and not e.is_open
    after = skeletons(root)
    assert not np.array_equal(before[1:], after[1:])  # descendants followed
    assert np.allclose(after[0, -1] - before[0, -1], (0, -2, 1), atol=1e-5)  # the tip moved by all of it
    assert np.array_equal(after[0, 0], before[0, 0])  # the root stays on the scalp
    assert small.undo_state.undo_steps == steps + 1
    moved_hash = small.hash
    assert moved_hash != before_hash
    small.undo()
    small.update()
    assert small.hash == before_hash and np.array_equal(small.strands, before_strands)
    small.redo()
    assert small.hash == moved_hash


def test_steps_are_relative_to_the_start(small):
    leaf = small.leaves()[4]
    start = leaf.gc.twist.copy()
    with leaf.edit(control_point=4, falloff=1) as e:
        e.apply(translate=(0, -2, 0))
        once = leaf.gc.points.copy()
        e.apply(translate=(0, -2, 0))
        assert np.array_equal(leaf.gc.points, once)
        e.apply(translate=(0, 0, 0), twist=1.0, scale_n=1.5)
        g = leaf.gc
    # the twist added to the start's (which turns the frame of a hanging root)
    assert g.twist[4] - start[4] == pytest.approx(1.0) and g.twist[0] == start[0]


def test_an_exception_in_the_block_cancels(small):
    root = small.roots[0]
    h = small.hash
    with pytest.raises(ZeroDivisionError):
        with root.edit(whole=True) as e:
            e.move(5, 0, 0)
            assert small.hash != h
            1 / 0
    assert small.hash == h and not small.edit_open


def test_edit_state_errors(small):
    a, b = small.roots[:2]
    with a.edit() as e:
        with pytest.raises(libhair.StateError, match="already open|an edit is open"):
            b.edit()
        with pytest.raises(libhair.StateError, match="an edit is open"):
            small.leaves()[0].subdivide()
        with pytest.raises(libhair.ArgumentError, match="scale_n = 0 must be in"):
            e.apply(scale_n=0)
        with pytest.raises(libhair.ArgumentError, match="translate"):
            e.move(float("nan"), 0, 0)
        e.cancel()
    with pytest.raises(libhair.StateError, match="the edit is closed"):
        e.move(1, 0, 0)
    with pytest.raises(libhair.ArgumentError, match="control_point = 99 must be below 8"):
        a.edit(control_point=99)
    with pytest.raises(libhair.ArgumentError, match="falloff"):
        a.edit(falloff=-1)
    assert not small.edit_open


def test_bind_inverts_eval(small):
    c = small.leaves()[9]
    for r, theta, t in ((0.3, 1.0, 0.2), (0.9, -2.0, 0.7), (0.0, 0.0, 0.5)):
        p = c.eval(r, theta, t)
        assert np.allclose(c.eval(*c.bind(p)), p, atol=1e-4)
    with pytest.raises(libhair.ArgumentError, match="not finite"):
        c.bind([0, float("inf"), 0])


def test_curl(small):
    # appendix A's straight root with children: the angle about its axis is
    # the curl's turn exactly (the styles' roots hang, curved along the head)
    root = small.create_root((0.5, 0.45), 0.1, length=20.0, straight=True)
    root.subdivide(4)
    h = small.hash
    twist = root.gc.twist
    kid = root.children[0]
    ts = (0.5, 0.8, 1.0)
    before = [kid.eval(0, 0, t) for t in ts]
    root.curl(turns=3, phase=0.5, ramp=0.25)
    assert root.curl_params == libhair.Curl(3.0, 0.5, 0.25, 0.0)
    assert np.array_equal(root.gc.twist, twist)  # kept with the cluster, not sampled into W
    # the child is seen turned about the root's axis by 2 pi 3 (t' - 0.25) / 0.75,
    # t' where the child's point lies along the (hanging, curved) root
    for t, b in zip(ts, before):
        tr = min(max(root.bind(b)[2], 0.0), 1.0)  # the curl holds past the tip
        f = root.frame(tr)
        a0, a1 = (np.arctan2((p - f.position) @ f.binormal, (p - f.position) @ f.normal) for p in (b, kid.eval(0, 0, t)))
        want = 2 * np.pi * 3 * (tr - 0.25) / 0.75
        assert abs((a1 - a0 - want + np.pi) % (2 * np.pi) - np.pi) < 2e-3
    small.undo()
    assert small.hash == h
    assert root.curl_params == libhair.Curl(0.0, 0.0, 0.0, 0.0)
    with pytest.raises(libhair.ArgumentError, match="turns = 1000"):
        root.curl(turns=1000)
    with pytest.raises(libhair.ArgumentError, match="ramp"):
        root.curl(ramp=1.0)
    with pytest.raises(libhair.ArgumentError, match="segments"):
        root.curl(turns=40)  # 40 segments hold 10 turns


def test_paste_copies_the_subtree_style(small):
    source, target = small.roots[0], small.roots[3]
    source.children[0].delete()  # make the two sub-trees differ: 2 children against 3
    source.curl(turns=2)
    n = small.stats.clusters
    source.paste_onto([target])
    assert target.child_count == source.child_count == 2
    assert [k.child_count for k in target.children] == [k.child_count for k in source.children]
    assert small.stats.clusters == n - 3 * 4 + 2 * 4
    assert np.allclose(target.gc.twist, source.gc.twist)
    with pytest.raises(libhair.ArgumentError, match="is the source"):
        source.paste_onto([source])
    with pytest.raises(libhair.ArgumentError, match="descendant of the source"):
        source.paste_onto([source.children[0]])
    other = libhair.Model.example(seed=3, roots=2, children=2, strands=100, segments=4)
    with pytest.raises(libhair.ArgumentError, match="belongs to another model"):
        source.paste_onto(other.roots)
    with pytest.raises(libhair.ArgumentError, match="no targets"):
        source.paste_onto([])


def test_temporary_binding(small):
    binder, other = small.roots[0], small.roots[5]
    binder.bind_temporary([other])
    assert other.temporary_binder == binder and binder.temporary_binder is None
    before = other.gc.points.copy()
    with binder.edit(whole=True) as e:
        e.move(0, -3, 0)
    assert not np.array_equal(other.gc.points, before)  # it followed the binder
    binder.release_temporary()
    assert other.temporary_binder is None
    with pytest.raises(libhair.ArgumentError, match="is the binder itself"):
        binder.bind_temporary([binder])
    # the binder follows its parent: binding the parent to it would make a cycle
    child = binder.children[0]
    with pytest.raises(libhair.ArgumentError, match="follows clusters"):
        child.bind_temporary([binder])
    assert binder.temporary_binder is None
    # a cluster bound below another bound one follows its own binder only
    other.bind_temporary([binder.children[1]])
    assert binder.children[1].temporary_binder == other


def test_undo_redo_and_handles(small):
    assert small.undo_state.undo_steps == 0  # building the example clears the history
    with pytest.raises(libhair.StateError, match="nothing to undo"):
        small.undo()
    leaf = small.leaves()[0]
    leaf.delete()
    assert not leaf.valid
    small.undo()
    assert leaf.valid  # undo restores the handle too
    small.redo()
    assert not leaf.valid
    with pytest.raises(libhair.StateError, match="nothing to redo"):
        small.redo()
    small.undo_clear()
    assert small.undo_state.undo_steps == 0 and small.undo_state.bytes_used == 0


def test_undo_disabled():
    m = libhair.Model(max_strands=100, undo_bytes=libhair.UNDO_DISABLED)
    m.create_root((0.5, 0.5), 0.1)
    assert m.undo_state.bytes_capacity == 0 and m.undo_state.undo_steps == 0
    with pytest.raises(libhair.StateError):
        m.undo()


def test_select_ray_and_sphere(small):
    leaf = small.leaves()[11]
    p = leaf.gc.points[5]
    origin = p + np.float32([0, 0, 50])
    pick = small.select_ray(origin, [0, 0, -1], radius=1e-3)
    assert pick.distance < 1e-3 and pick.ray_t == pytest.approx(50, abs=1e-3)
    assert pick.cluster.gc.points[pick.control_point] == pytest.approx(p, abs=1e-3)
    with pytest.raises(libhair.NotFoundError, match="no control point within"):
        small.select_ray([0, 500, 0], [0, 1, 0], radius=0.5)
    with pytest.raises(libhair.ArgumentError, match="direction must not be zero"):
        small.select_ray(origin, [0, 0, 0], radius=1)
    near = small.select_sphere(p, 0.01)
    assert pick.cluster in near
    roots_only = small.select_sphere([0, 0, 0], 1000, depth_limit=1)
    assert sorted(c.id for c in roots_only) == sorted(c.id for c in small.roots)
    assert all(c.visible(1) for c in roots_only) and not leaf.visible(1) and leaf.visible(0)


def test_select_rect_and_lasso(small):
    # children's centres may lie a little outside [0,1]^2 (inside their parent's contour)
    every = small.select_rect(-1, -1, 2, 2)
    assert len(every) == small.stats.clusters
    assert set(small.select_rect(2, 2, -1, -1)) == set(every)  # corners in any order
    square = [(0.2, 0.2), (0.7, 0.2), (0.7, 0.6), (0.2, 0.6)]
    lasso = small.select_lasso(square, depth_limit=2)
    rect = small.select_rect(0.2, 0.2, 0.7, 0.6, depth_limit=2)
    assert set(lasso) == set(rect) and all(c.depth < 2 for c in rect)
    for c in rect:
        u, v = c.scalp_contour.center
        assert 0.2 <= u <= 0.7 and 0.2 <= v <= 0.6
    with pytest.raises(libhair.ArgumentError, match=r"uv must have shape \(N, 2\)"):
        small.select_lasso([(0, 0), (1, 1)])
    with pytest.raises(libhair.ArgumentError, match="v1 = nan"):
        small.select_rect(0, 0, 1, float("nan"))


def test_scalp_contour_settable(small):
    """Setting cluster.scalp_contour places and reshapes it (§4.4 Figure 10b):
    the root follows onto S(u_c, v_c), the children move with it, one undo
    step; a contour leaving the scalp is refused by name, nothing changed."""
    root = min(small.roots, key=lambda r: np.linalg.norm(r.scalp_contour.center - 0.5))  # away from the border
    kid = root.children[0]
    h = small.hash
    old, kid_old = root.scalp_contour, kid.scalp_contour
    new = libhair.ScalpContour(center=old.center + np.float32([0.03, -0.02]), radius=old.radius * 0.8, offsets=old.offsets * 0.8)
    steps = small.undo_state.undo_steps
    root.scalp_contour = new
    got = root.scalp_contour
    assert np.allclose(got.center, new.center) and np.isclose(got.radius, new.radius) and np.allclose(got.offsets, new.offsets)
    assert small.undo_state.undo_steps == steps + 1
    pos, _normal = small.scalp.eval(*got.center)
    assert np.allclose(root.gc.points[0], pos, atol=1e-4)
    # the child moved and scaled about the centre as its parent's contour did
    want = new.center + 0.8 * (kid_old.center - old.center)
    assert np.allclose(kid.scalp_contour.center, want, atol=1e-5)
    small.update()
    assert small.find_owner(*got.center)[0].parent.parent == root  # a leaf of its sub-tree owns the strands there
    small.undo()
    assert small.hash == h
    # edit_contour: moved, scaled and turned about the centre
    # (a small turn: the root's descendants reach far over the scalp)
    root.edit_contour(translate=(0.02, 0.01), scale=0.9, rotate=0.05)
    assert np.allclose(root.scalp_contour.center, old.center + np.float32([0.02, 0.01]), atol=1e-6)
    small.undo()
    assert small.hash == h
    with pytest.raises(libhair.ArgumentError, match="leaves the scalp"):
        root.edit_contour(translate=(0, 0.4))
    bad = libhair.ScalpContour(center=np.float32([0.5, float("nan")]), radius=0.1)
    with pytest.raises(libhair.ArgumentError, match="contour.center"):
        root.scalp_contour = bad
    with pytest.raises(libhair.ArgumentError, match="ScalpContour"):
        root.scalp_contour = (0.5, 0.5)
    assert small.hash == h
