"""The gallery's styles through the bindings: each builds its own haircut,
the same for the same seed, on the default scalp and on one fitted to a head,
a bad style is refused by name, and each has the shape it is named for: a
covered crown, a tail through its tie, plaits over and under, three levels."""

import numpy as np
import pytest

import libhair

ALL = ("default", "curly", "ponytail", "spikes", "bangs", "twists", "braid", "curly_ponytail", "layered")


def test_styles_are_the_library_names():
    assert libhair.STYLES == ALL


@pytest.mark.parametrize("style", ALL)
def test_every_style_builds_finite_strands(style):
    m = libhair.Model.example(style=style, strands=3000)
    pos = m.strands
    assert pos.shape[0] >= 2990
    assert np.isfinite(pos).all()
    again = libhair.Model.example(style=libhair.STYLES.index(style), strands=3000)
    assert m.hash == again.hash
    assert np.array_equal(m.strands, again.strands)


def test_styles_differ():
    hashes = {libhair.Model.example(style=s, strands=1000, update=False).hash for s in ALL}
    assert len(hashes) == len(ALL)


@pytest.mark.parametrize("bad", ["perm", "", 9, -1, True, 1.0])
def test_bad_style_is_refused(bad):
    with pytest.raises(ValueError, match="style"):
        libhair.Model.example(style=bad)


@pytest.mark.parametrize("style", ["default", "ponytail", "braid"])
def test_a_style_keeps_a_fitted_scalp(style):
    """Built on a scalp fitted to a head, with its collider: the scalp stays
    as fitted, and no strand goes into the head."""
    head = libhair.Mesh.default_head()
    cpt = libhair.Collider(head, resolution=64)
    m = libhair.Model()
    m.fit_scalp(head)
    grid = m.scalp.grid.copy()
    m.set_collider(cpt, strands=True, skeletons=True)
    m.build_example(style=style, strands=3000)
    m.update()
    assert np.array_equal(m.scalp.grid, grid)
    d, _ = cpt.query(m.strands[:, 1:].reshape(-1, 3))
    assert d.min() > -0.1


def scalp_area(m, n=48):
    """Area of each (u, v) cell of the scalp patch, and the cells' centres."""
    u = (np.arange(n + 1)) / n
    p = np.array([[m.scalp.eval(a, b)[0] for a in u] for b in u])  # [v][u]
    e, f = p[:-1, 1:] - p[:-1, :-1], p[1:, :-1] - p[:-1, :-1]
    area = np.linalg.norm(np.cross(e, f), axis=2)
    centres = 0.25 * (p[:-1, :-1] + p[1:, :-1] + p[:-1, 1:] + p[1:, 1:])
    return area.ravel(), centres.reshape(-1, 3)


def test_default_crown_is_covered():
    """As many roots per cm^2 at the crown (up and back, where a whorl would
    be) as anywhere else: the roots are sampled per area and all owned."""
    m = libhair.Model.example(style="default")
    crown = np.array([0.0, 0.8, -0.6])
    area, centres = scalp_area(m)
    in_crown = centres @ crown / np.linalg.norm(centres, axis=1) > np.cos(np.radians(35))
    roots = m.strands[:, 0, :]
    r_crown = roots @ crown / np.linalg.norm(roots, axis=1) > np.cos(np.radians(35))
    dens_crown = r_crown.sum() / area[in_crown].sum()
    dens_rest = (~r_crown).sum() / area[~in_crown].sum()
    assert m.strand_count == 10000
    assert abs(dens_crown / dens_rest - 1) < 0.1


def test_default_falls_to_the_shoulders_with_uneven_ends():
    m = libhair.Model.example(style="default")
    p = m.strands
    tips, roots = p[:, -1], p[:, 0]
    assert (tips[:, 1] < roots[:, 1] - 5).mean() > 0.95
    assert -22 < tips[:, 1].mean() < -14
    assert tips[:, 1].std() > 2.0  # not a blunt line
    assert m.strand_settings.tip_variation > 0.3


@pytest.mark.parametrize("style", ["ponytail", "curly_ponytail"])
def test_ponytail_strands_pass_through_the_tie(style):
    """Every root's skeleton meets the others at the tie (its middle control
    point); every strand passes within 2 cm of it; the tail is full."""
    m = libhair.Model.example(style=style)
    mid = m.control_points // 2
    ends = np.array([r.gc.points[mid] for r in m.roots])
    tie = ends.mean(axis=0)
    assert np.linalg.norm(ends - tie, axis=1).max() < 2.0
    d = np.linalg.norm(m.strands - tie, axis=2).min(axis=1)
    assert (d < 2.0).mean() > 0.99
    below = m.strands.reshape(-1, 3)
    band = below[np.abs(below[:, 1] - (tie[1] - 8)) < 0.5]
    assert np.ptp(band[:, 0]) > 6.0  # as wide as a hand, not a thin rod


def in_section(lock, f, t):
    """Where the lock's centre line crosses the cross-section f of its rope
    at t (bisection along the lock near t), relative to the rope's axis."""
    lo, hi = max(0.0, t - 0.15), min(1.0, t + 0.15)
    for _ in range(24):
        s = 0.5 * (lo + hi)
        p = lock.eval(0, 0, s)
        if (p - f.position) @ f.tangent > 0:
            hi = s
        else:
            lo = s
    return p - f.position


def lock_crossings(rope, locks, samples=400, apart=0.05):
    """Over (True) / under sequences of three locks along a rope, seen from
    outside: lateral position across the rope's frame (N), depth along B, in
    the rope's cross-sections. A crossing counts once two locks are `apart`
    cm the other way round, and is judged where they passed."""
    seq = [[] for _ in locks]
    side, over, prev = {}, {}, None
    for t in np.linspace(0.3, 0.98, samples):
        f = rope.frame(t)
        x, z = [], []
        for lk in locks:
            q = in_section(lk, f, t)
            x.append(q @ f.normal)
            z.append(q @ f.binormal)
        for i in range(3):
            for j in range(i + 1, 3):
                d = x[i] - x[j]
                if prev is not None and (prev[i] - prev[j] < 0) != (d < 0):
                    over[i, j] = z[i] > z[j]
                now = 1 if d > apart else -1 if d < -apart else 0
                if not now:
                    continue
                if side.get((i, j), 0) not in (0, now):
                    seq[i].append(over[i, j])
                    seq[j].append(not over[i, j])
                side[i, j] = now
        prev = x
    return seq


def alternates(seq):
    return all(a != b for a, b in zip(seq, seq[1:]))


def test_braid_crosses_over_and_under():
    """Each rope's three locks cross over, then under (a plait, not a twist),
    and each lock is itself a plait of three: two scales by copy/paste."""
    m = libhair.Model.example(style="braid", strands=3000)
    for rope in m.roots[::5]:
        locks = rope.children
        assert len(locks) == 3
        seq = lock_crossings(rope, locks)
        assert all(len(s) >= 3 and alternates(s) for s in seq)
        for lk in locks:
            subs = lk.children
            assert len(subs) == 3
            assert all(len(s) >= 3 and alternates(s) for s in lock_crossings(lk, subs))
    twist = libhair.Model.example(style="twists", strands=1000)
    rope = twist.roots[0]
    assert not all(alternates(s) for s in lock_crossings(rope, rope.children))


def test_layered_has_figure_18s_complexity():
    m = libhair.Model.example(style="layered")
    s = m.stats
    assert (s.clusters, s.roots, s.leaves, s.max_depth) == (930, 30, 750, 2)
    depths = np.bincount([c.depth for c in m.clusters()])
    assert depths.tolist() == [30, 150, 750]
    # the top layer ends higher than the layers under it
    roots, tips = m.strands[:, 0], m.strands[:, -1]
    top, nape = roots[:, 1] > 7.5, (roots[:, 1] < 0) & (roots[:, 2] < 0)
    assert tips[top, 1].mean() > tips[nape, 1].mean() + 5


def test_spikes_stand_on_top_and_lie_down_elsewhere():
    m = libhair.Model.example(style="spikes", strands=3000)
    roots, tips = m.strands[:, 0], m.strands[:, -1]
    top, low = roots[:, 1] > 7.6, roots[:, 1] < 2.7
    assert (tips[top, 1] > roots[top, 1] + 1).mean() > 0.85
    assert (tips[low, 1] < roots[low, 1]).mean() > 0.95
    length = np.linalg.norm(np.diff(m.strands, axis=1), axis=2).sum(axis=1)
    assert np.median(length) < 8.0


def test_new_roots_fall_along_the_head():
    """A root drawn on the scalp falls along the head and down (not a stick
    along the normal); straight=True is appendix A's line."""
    m = libhair.Model()
    r = m.create_root((0.5, 0.3), 0.1, length=20)
    pts = r.gc.points
    assert pts[-1][1] < pts[0][1] - 8  # falls
    assert np.linalg.norm(pts, axis=1).max() < 9.0 + 4.0  # along the head, not 20 cm off it
    s = m.create_root((0.5, 0.6), 0.1, length=20, straight=True)
    q = s.gc.points
    _, n = m.scalp.eval(0.5, 0.6)
    assert np.allclose((q[-1] - q[0]) / 20, n, atol=1e-4)
