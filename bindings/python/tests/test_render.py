"""The rendering passes (paper §6) through the bindings: shading, shadow maps,
visibility order, the software preview and its PNG, checked against the raw C
calls and against `hair render` itself."""

import ctypes
import gc
import math
import subprocess
from ctypes import byref, c_float, c_uint32, c_void_p

import numpy as np
import pytest

import libhair
from libhair import _ffi

lib = _ffi.lib
FP = ctypes.POINTER(c_float)
UP = ctypes.POINTER(c_uint32)

EYE, TARGET, LIGHT = (28.0, 8.0, 48.0), (0.0, -6.0, 0.0), (0.3, 0.8, 0.52)


@pytest.fixture(scope="module")
def head():
    return libhair.Mesh.default_head()


@pytest.fixture(scope="module")
def tiny():
    """A model small enough to render many times: 600 strands of 12 segments."""
    return libhair.Model.example(seed=5, roots=6, children=2, strands=600, segments=12)


def raw_render(model, width, height, head=None, shadows=True):
    """tools/hair/cmd_render.c step by step through raw _ffi calls."""
    ctx = model._ctx
    assert lib.hair_update(ctx) == 0
    v = _ffi.hair_strands_view()
    lib.hair_strands_get_view(ctx, byref(v))
    nvtx = v.strand_count * v.vertices_per_strand
    rgb = (c_float * (3 * nvtx))()
    trans = (c_float * nvtx)()
    light = (c_float * 3)(*LIGHT)
    if shadows:
        sd = _ffi.hair_shadow_desc()
        lib.hair_shadow_desc_init(byref(sd))
        mem = ctypes.create_string_buffer(lib.hair_shadow_size(byref(sd)))
        sh = c_void_p()
        assert lib.hair_shadow_init(byref(sd), mem, len(mem), byref(sh)) == 0
    lod = _ffi.hair_lod()
    lib.hair_lod_init(byref(lod))
    lod.alpha = 0.4
    if shadows:
        assert lib.hair_shadow_build(sh, ctx, light, byref(lod)) == 0
        assert lib.hair_shadow_transmittance(sh, ctx, trans, nvtx) == 0
    d = _ffi.hair_shade_desc()
    lib.hair_shade_desc_init(byref(d))
    d.eye[:] = EYE
    d.lights[0].dir[:] = LIGHT
    d.lights[0].transmittance = ctypes.addressof(trans) if shadows else None
    assert lib.hair_shade(ctx, byref(d), rgb, 3 * nvtx) == 0
    eye = (c_float * 3)(*EYE)
    vd = (c_float * 3)(*(t - e for t, e in zip(TARGET, EYE)))
    scratch = ctypes.create_string_buffer(lib.hair_order_scratch_size(2048))
    count = c_uint32()
    assert lib.hair_order_segments(ctx, eye, vd, 2048, byref(lod), None, 0, byref(count), scratch, len(scratch)) == 0
    order = (c_uint32 * max(count.value, 1))()
    assert lib.hair_order_segments(ctx, eye, vd, 2048, byref(lod), order, count.value, byref(count), scratch, len(scratch)) == 0
    cam = _ffi.hair_camera()
    lib.hair_camera_init(byref(cam))
    cam.eye[:] = EYE
    cam.target[:] = TARGET
    cam.fov_y = np.float32(45) * np.float32(math.pi / 180.0)
    rmem = ctypes.create_string_buffer(lib.hair_raster_size(width, height))
    r = c_void_p()
    assert lib.hair_raster_init(width, height, rmem, len(rmem), byref(r)) == 0
    lib.hair_raster_clear(r, (c_float * 4)(0.92, 0.92, 0.94, 1.0))
    if head is not None:
        p, i = np.ascontiguousarray(head.positions), np.ascontiguousarray(head.indices)
        assert lib.hair_raster_triangles(r, byref(cam), p.ctypes.data_as(FP), len(p), i.ctypes.data_as(UP), len(i),
                                         (c_float * 3)(0.86, 0.66, 0.55), light) == 0
    assert lib.hair_raster_strands(r, byref(cam), ctx, rgb, 3 * nvtx, order, count.value, byref(lod)) == 0
    px = ctypes.cast(lib.hair_raster_pixels(r), FP)
    return np.ctypeslib.as_array(px, (height, width, 4)).copy()


# ---- the preview ---------------------------------------------------------------------------


def test_render_is_the_raw_pipeline(tiny, head):
    img = tiny.render(40, 32, head=head)
    assert img.shape == (32, 40, 4) and img.dtype == np.float32
    assert np.array_equal(img, raw_render(tiny, 40, 32, head=head))
    plain = tiny.render(40, 32, shadows=False)
    assert np.array_equal(plain, raw_render(tiny, 40, 32, shadows=False))
    assert not np.array_equal(plain, img)
    assert np.all(img[..., 3] == 1.0)  # an opaque background
    assert np.allclose(img[0, 0], (0.92, 0.92, 0.94, 1.0))


def test_render_equals_hair_render(example, build_dir, tmp_path, head, decode_png):
    tool = build_dir / "hair"
    if not tool.exists():
        pytest.skip("build/hair is not built (make tools)")
    out = tmp_path / "tool.png"
    r = subprocess.run([str(tool), "render", "builtin:default", "-o", str(out), "--size", "48x40"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    mine = example.render(48, 40, head=head)
    png = libhair.encode_png(mine)
    assert np.array_equal(decode_png(png), decode_png(out.read_bytes()))  # the same 8-bit sRGB pixels


def test_render_options(tiny):
    base = tiny.render(32, 32, shadows=False)
    lod = tiny.render(32, 32, shadows=False, lod=libhair.LOD(max_strands=100, segment_step=3, alpha=0.9))
    assert not np.array_equal(base, lod)
    deep = tiny.render(32, 32, deep=True)
    assert not np.array_equal(deep, tiny.render(32, 32))
    red = tiny.render(32, 32, shadows=False, base_color=(1, 0, 0), specular=0, background=(0, 0, 0, 1))
    hair = np.any(red != red[0, 0], axis=2)
    assert hair.any() and np.all(red[hair][:, 0] > 0) and np.all(red[hair][:, 1:3] == 0)
    cam = libhair.Camera(eye=(0, 0, 60), target=(0, 0, 0), fov_y=0.6)
    front = tiny.render(32, 32, camera=cam, background=(0, 0, 0, 0), shadows=False)
    assert front[0, 0, 3] == 0 and front[..., 3].max() > 0
    with pytest.raises(libhair.ArgumentError, match="eye and target must differ"):
        tiny.render(8, 8, camera=libhair.Camera(eye=(1, 2, 3), target=(1, 2, 3)))
    with pytest.raises(libhair.ArgumentError, match="fov_y"):
        tiny.render(8, 8, camera=libhair.Camera(fov_y=3.5))
    with pytest.raises(libhair.ArgumentError, match="width = 0 must be in 1..16384"):
        tiny.render(0, 8)
    with pytest.raises(libhair.ArgumentError, match=r"lod.alpha = 2 must be in \[0, 1\]"):
        tiny.render(8, 8, lod=libhair.LOD(alpha=2))
    with pytest.raises(libhair.ArgumentError, match="head must be a libhair.Mesh"):
        tiny.render(8, 8, head="head")
    with pytest.raises(libhair.ArgumentError, match="threads"):
        tiny.render(8, 8, threads=0)


def test_render_threads_and_fills(tiny, head):
    # the tiles on every core make the one thread's picture, bit for bit
    one = tiny.render(150, 130, head=head, threads=1).copy()
    assert np.array_equal(one, tiny.render(150, 130, head=head, threads=4))
    assert np.array_equal(one, tiny.render(150, 130, head=head))
    # a fill light, shadowed by maps of its own, lights the hair and darkens nothing
    fill = libhair.Light((-0.8, 0.2, 0.4), color=(0.3, 0.3, 0.36))
    lit = tiny.render(150, 130, head=head, fills=[fill])
    hair = np.any(one != one[0, 0], axis=2)
    gain = (lit[..., :3] - one[..., :3]).sum(axis=2)
    assert gain[hair].mean() > 0.01 and gain.min() > -1e-6
    # its own Shadow, given, is used and built
    own = libhair.Shadow()
    again = tiny.render(150, 130, head=head, fills=[libhair.Light(fill.dir, fill.color, own)])
    assert own.built and np.array_equal(lit, again)
    # without shadows the fill is unshadowed: lighter still
    flat = tiny.render(150, 130, head=head, fills=[fill], shadows=False)
    assert flat[..., :3].sum() > lit[..., :3].sum()


# ---- the passes one by one ------------------------------------------------------------------


def test_shade_matches_the_raw_call(tiny):
    tiny.update()
    rgb = tiny.shade(eye=EYE, light=LIGHT)
    n, vps = tiny.strand_count, tiny.vertices_per_strand
    assert rgb.shape == (n, vps, 3) and rgb.dtype == np.float32
    d = _ffi.hair_shade_desc()
    lib.hair_shade_desc_init(byref(d))
    d.eye[:] = EYE
    d.lights[0].dir[:] = LIGHT
    raw = np.empty_like(rgb)
    assert lib.hair_shade(tiny._ctx, byref(d), raw.ctypes.data_as(FP), raw.size) == 0
    assert np.array_equal(rgb, raw)
    # a fill light adds its own light: the sum of the two lights alone, less one ambient
    fill = libhair.Light((-0.8, 0.2, 0.4), color=(0.3, 0.4, 0.5))
    both = tiny.shade(eye=EYE, light=LIGHT, fills=[fill], base_color=(0.4, 0.3, 0.2))
    key = tiny.shade(eye=EYE, light=LIGHT, base_color=(0.4, 0.3, 0.2))
    alone = tiny.shade(eye=EYE, light=fill.dir, light_color=fill.color, base_color=(0.4, 0.3, 0.2))
    ambient = 0.15 * np.array((0.4, 0.3, 0.2), np.float32)
    assert np.allclose(both, key + alone - ambient, atol=2e-6)
    with pytest.raises(libhair.ArgumentError, match=r"fills\[0\].color = .* must be >= 0"):
        tiny.shade(fills=[libhair.Light((0, 1, 0), color=(1, -1, 1))])
    with pytest.raises(libhair.ArgumentError, match="at most 3 fill lights"):
        tiny.shade(fills=[fill] * 4)
    # colours: a cluster's own, inherited by its strands
    root = tiny.roots[0]
    root.color = (0.1, 0.8, 0.1)
    tiny.update()
    green = tiny.shade(eye=EYE, light=LIGHT, specular=0)
    mine = [i for leaf in root.walk() if leaf.is_leaf for i in leaf.strand_range]
    assert np.all(green[mine][..., 1] > green[mine][..., 0])
    root.color = None
    cmap = np.zeros((4, 4, 3), np.float32)
    cmap[..., 2] = 1
    blue = tiny.shade(color_map=cmap, specular=0)
    assert np.all(blue[..., 2] > blue[..., 0])
    with pytest.raises(libhair.ArgumentError, match=r"transmittance must have shape"):
        tiny.shade(transmittance=np.ones(5))
    with pytest.raises(libhair.ArgumentError, match="light must not be zero"):
        tiny.shade(light=(0, 0, 0))
    with pytest.raises(libhair.ArgumentError, match="shininess"):
        tiny.shade(shininess=200000)


def test_shadow_maps(tiny):
    tiny.update()
    s = libhair.Shadow(maps=16, size=64)
    assert not s.built and s.size == (64, 64)
    with pytest.raises(libhair.StateError, match="not built"):
        s.transmittance(tiny)
    s.build(tiny, LIGHT)
    t = s.transmittance(tiny)
    assert t.shape == (tiny.strand_count, tiny.vertices_per_strand)
    assert np.all((t > 0) & (t <= 1)) and t.min() < 0.99
    # equals the raw passes on the same desc
    sd = _ffi.hair_shadow_desc()
    lib.hair_shadow_desc_init(byref(sd))
    sd.maps, sd.width, sd.height = 16, 64, 64
    mem = ctypes.create_string_buffer(lib.hair_shadow_size(byref(sd)))
    sh = c_void_p()
    assert lib.hair_shadow_init(byref(sd), mem, len(mem), byref(sh)) == 0
    assert lib.hair_shadow_build(sh, tiny._ctx, (c_float * 3)(*LIGHT), None) == 0
    raw = np.empty_like(t)
    assert lib.hair_shadow_transmittance(sh, tiny._ctx, raw.ctypes.data_as(FP), raw.size) == 0
    assert np.array_equal(t, raw)
    shaded = tiny.shade(eye=EYE, light=LIGHT, shadow=s)
    assert np.array_equal(shaded, tiny.shade(eye=EYE, light=LIGHT, transmittance=t))
    # transmittance is exp(-kappa opacity) at every vertex (kappa 1 here, 2.5
    # below), to the tabulated exp's 1e-5, and some hair is well shadowed
    points = tiny.strands.reshape(-1, 3)
    opacity = s.opacity(points).reshape(t.shape)
    assert np.allclose(t, np.exp(-opacity.astype(np.float64)), rtol=0, atol=1.1e-5)
    assert opacity.min() >= 0 and opacity.max() > 0.2
    tip = tiny.strands[0, -1]
    assert np.array_equal(s.opacity([tip, tip]), np.full(2, s.opacity(tip), np.float32))
    assert s.opacity((0, 1e4, 0)) == 0
    dark = libhair.Shadow(maps=16, size=64, kappa=2.5)
    dark.build(tiny, LIGHT)
    assert np.array_equal(dark.opacity(points), s.opacity(points))
    assert np.allclose(dark.transmittance(tiny), np.exp(-2.5 * opacity.astype(np.float64)), rtol=0, atol=1.1e-5)
    deep = libhair.Shadow(maps=8, size=64, deep=True, layer_spacing=0.5)
    deep.build(tiny, LIGHT)
    assert not np.array_equal(deep.transmittance(tiny), t)
    with pytest.raises(libhair.ArgumentError, match=r"Shadow: maps must be in 1..1024"):
        libhair.Shadow(maps=2000)
    with pytest.raises(libhair.ArgumentError, match="width and height must be in 2..8192"):
        libhair.Shadow(size=(1, 10))
    with pytest.raises(libhair.ArgumentError, match="opacity_per_cm must be finite and >= 0"):
        libhair.Shadow(opacity_per_cm=-1)
    # opacity per centimetre of strand: twice the density, about twice the opacity
    assert s.opacity_per_cm == pytest.approx(0.04)
    dense = libhair.Shadow(maps=16, size=64, opacity_per_cm=0.08)
    dense.build(tiny, LIGHT)
    o1, o2 = s.opacity(tiny.strands[:, 0]), dense.opacity(tiny.strands[:, 0])
    assert np.allclose(o2, 2 * o1, rtol=1e-5, atol=1e-7) and o1.max() > 0


def test_one_shadow_for_two_models():
    # the library caches the maps by the strands' update serial, which two
    # models share here: the Shadow must not hand one model's maps to the other
    a = libhair.Model.example(seed=1, roots=4, children=2, strands=300, segments=8)
    b = libhair.Model.example(seed=9, roots=5, children=2, strands=400, segments=8)
    assert a.strands_serial == b.strands_serial
    s = libhair.Shadow(maps=8, size=32)
    s.build(a, LIGHT)
    s.build(b, LIGHT)
    fresh = libhair.Shadow(maps=8, size=32)
    fresh.build(b, LIGHT)
    assert np.array_equal(s.transmittance(b), fresh.transmittance(b))


def test_order_matches_the_raw_call(tiny):
    tiny.update()
    vd = tuple(t - e for t, e in zip(TARGET, EYE))
    ids = tiny.order(EYE, vd)
    S = tiny.vertices_per_strand - 1
    assert ids.dtype == np.uint32 and ids.shape == (tiny.strand_count * S,)
    assert np.array_equal(np.sort(ids), np.arange(tiny.strand_count * S, dtype=np.uint32))  # each segment once
    scratch = ctypes.create_string_buffer(lib.hair_order_scratch_size(2048))
    n = c_uint32()
    raw = np.empty_like(ids)
    eye, dirn = (c_float * 3)(*EYE), (c_float * 3)(*vd)
    assert lib.hair_order_segments(tiny._ctx, eye, dirn, 2048, None, raw.ctypes.data_as(UP), raw.size, byref(n), scratch, len(scratch)) == 0
    assert np.array_equal(ids, raw)
    # far to near: the farther end's depth never increases by more than a
    # bin, the bins spanning the depths of all the vertices (order.c)
    p = tiny.strands.reshape(-1, 3)
    u = np.asarray(vd, np.float64) / np.linalg.norm(vd)
    first = (ids // S) * (S + 1) + ids % S
    far = np.maximum((p[first] - EYE) @ u, (p[first + 1] - EYE) @ u)
    depth = (p - EYE) @ u
    assert np.all(np.diff(far) <= (depth.max() - depth.min()) / 2048 * 1.01 + 1e-4)
    fewer = tiny.order(EYE, vd, bins=64, lod=libhair.LOD(max_strands=200, segment_step=4))
    assert 0 < len(fewer) < len(ids) // 3
    with pytest.raises(libhair.ArgumentError, match="view_dir must not be zero"):
        tiny.order(EYE, (0, 0, 0))
    with pytest.raises(libhair.ArgumentError, match="bins"):
        tiny.order(EYE, vd, bins=0)


def test_raster_step_by_step(tiny, head):
    tiny.update()
    cam = libhair.Camera()
    r = libhair.Raster(40, 32)
    r.clear((0.92, 0.92, 0.94, 1.0))
    r.draw_mesh(head, cam)
    lod = libhair.LOD(alpha=0.4)
    r.draw_strands(tiny, cam, tiny.shade(eye=cam.eye, light=LIGHT, shadow=_built(tiny)), tiny.order(cam.eye, cam.view_dir, lod=lod), lod)
    assert np.array_equal(r.pixels, raw_render(tiny, 40, 32, head=head))
    assert not r.pixels.flags.writeable
    with pytest.raises(libhair.ArgumentError, match=r"rgb must have shape \(600, 13, 3\)"):
        r.draw_strands(tiny, cam, np.zeros((10, 13, 3)), tiny.order())
    with pytest.raises(libhair.ArgumentError, match=r"segment ids must be in 0\.\.7199"):
        r.draw_strands(tiny, cam, None, np.array([7200], np.uint32))
    with pytest.raises(libhair.ArgumentError, match="out of range"):
        r.draw_triangles([[0, 0, 0]], [[0, 1, 2]], cam)
    r.draw_strands(tiny)  # shaded and ordered from the camera by itself


def _built(model):
    s = libhair.Shadow()
    s.build(model, LIGHT)
    return s


# ---- lifetime -----------------------------------------------------------------------------


def test_pictures_and_shadows_outlive_their_model():
    m = libhair.Model.example(seed=2, roots=4, children=2, strands=300, segments=8)
    s = libhair.Shadow(maps=8, size=32)
    s.build(m, LIGHT)
    img = m.render(16, 16, shadows=s)
    want = img.copy()
    r = libhair.Raster(8, 8)
    r.draw_strands(m)
    pixels = r.pixels
    del m, r
    gc.collect()
    assert np.array_equal(img, want) and pixels.shape == (8, 8, 4)
    assert img.flags.writeable  # the picture's memory belongs to the array alone
    img[0, 0] = 0
    other = libhair.Model.example(seed=3, roots=4, children=2, strands=200, segments=8)
    assert s.transmittance(other).shape == (200, 9)  # the maps are plain memory: any model can read them
    s.build(other, LIGHT)
    # built again for other: the maps a new Shadow builds for it, not m's
    fresh = libhair.Shadow(maps=8, size=32)
    fresh.build(other, LIGHT)
    points = other.strands.reshape(-1, 3)
    assert np.array_equal(s.opacity(points), fresh.opacity(points)) and s.opacity(points).max() > 0
    assert np.array_equal(s.transmittance(other), fresh.transmittance(other))


# ---- PNG ----------------------------------------------------------------------------------


def test_png_writer(tmp_path, decode_png):
    img = np.zeros((3, 5, 4), np.float32)
    img[..., 0] = np.linspace(0, 1, 5)
    img[..., 1] = 0.5
    img[..., 3] = [[1], [0.5], [0]]
    img[0, 0, 2] = np.nan
    png = libhair.encode_png(img)
    px = decode_png(png)
    assert px.shape == (3, 5, 4)
    assert list(px[0, :, 0]) == [0, 137, 188, 225, 255]  # the sRGB curve, as hair render rounds it
    assert px[0, 0, 1] == 188 and px[0, 0, 2] == 0 and list(px[:, 0, 3]) == [255, 128, 0]
    assert b"sRGB" in png
    rgb8 = decode_png(libhair.encode_png(np.full((2, 2, 3), 7, np.uint8)))
    assert rgb8.shape == (2, 2, 3) and np.all(rgb8 == 7)
    path = tmp_path / "p.png"
    libhair.write_png(path, img)
    assert path.read_bytes() == png and [p.name for p in tmp_path.iterdir()] == ["p.png"]
    with pytest.raises(libhair.ArgumentError, match="shape"):
        libhair.encode_png(np.zeros((2, 2)))
