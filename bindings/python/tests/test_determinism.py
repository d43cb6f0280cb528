"""Determinism: the same calls and seed give bit-identical strands."""

import numpy as np

import libhair


def test_same_seed_same_bits():
    a = libhair.Model.example(seed=5, roots=8, children=3, strands=3000, segments=20)
    b = libhair.Model.example(seed=5, roots=8, children=3, strands=3000, segments=20)
    assert a.hash == b.hash
    assert np.array_equal(a.strands, b.strands)
    c = libhair.Model.example(seed=6, roots=8, children=3, strands=3000, segments=20)
    assert c.hash != a.hash


def test_regeneration_is_bit_identical(example):
    before = example.strands.copy()
    example.invalidate()
    example.update()
    assert np.array_equal(example.strands, before)


def test_rebuilding_in_place_equals_a_new_model(small):
    fresh = libhair.Model.example(seed=9, roots=6, children=3, strands=2000, segments=16)
    small.build_example(seed=9, roots=6, children=3, strands=2000, segments=16)
    small.update()
    assert small.hash == fresh.hash
    assert np.array_equal(small.strands, fresh.strands)


def test_subdivision_depends_only_on_the_seed():
    def grow(seed):
        m = libhair.Model(max_strands=2000, seed=seed)
        m.configure_strands(count=1500)
        r = m.create_root((0.5, 0.4), 0.2, length=22)
        for k in r.subdivide(count=5):
            k.subdivide(count=3)
        m.update()
        return m.hash, m.strands.copy(), [c.scalp_contour.center.tolist() for c in m.clusters()]

    a, b, c = grow(11), grow(11), grow(12)
    assert a[0] == b[0] and np.array_equal(a[1], b[1]) and a[2] == b[2]
    assert a[2] != c[2]


def test_trig_matches_libm_within_the_bound():
    import math

    for x in np.linspace(-10, 10, 41):
        assert abs(libhair.trig.sin(x) - math.sin(x)) <= libhair.trig.SINCOS_MAX_ERROR + 1e-7
        assert abs(libhair.trig.cos(x) - math.cos(x)) <= libhair.trig.SINCOS_MAX_ERROR + 1e-7
        s, c = libhair.trig.sincos(x)
        assert s == libhair.trig.sin(x) and c == libhair.trig.cos(x)
        assert abs(libhair.trig.atan2(x, 1.5) - math.atan2(x, 1.5)) <= libhair.trig.ATAN2_MAX_ERROR + 1e-6
    for x in np.linspace(-1, 1, 21):
        assert abs(libhair.trig.acos(x) - math.acos(x)) <= libhair.trig.ACOS_MAX_ERROR + 1e-6
    assert libhair.trig.acos(3.0) == 0.0
