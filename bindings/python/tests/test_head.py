"""Head meshes, the closest point transform, collision and scalp fitting
(paper §4.2, §5.4) through the bindings, checked against the raw C calls."""

import ctypes
import gc
import math
import re
from ctypes import byref, c_float, c_void_p

import numpy as np
import pytest

import libhair
from libhair import _ffi

lib = _ffi.lib

CUBE_OBJ = b"""# a unit cube, quads, one vertex written twice (welded)
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
v 1 1 1
vn 0 0 1
f 1 4 3 2
f 5 6 9 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
"""


@pytest.fixture(scope="module")
def head():
    return libhair.Mesh.default_head()


@pytest.fixture(scope="module")
def cpt(head):
    return libhair.Collider(head, resolution=32)


def raw_head():
    """The built-in head through raw calls, as a C program makes it: (positions, indices) copies."""
    size = lib.hair_mesh_size(_ffi.DEFAULT_HEAD_MAX_VERTICES, _ffi.DEFAULT_HEAD_MAX_TRIANGLES)
    mem = ctypes.create_string_buffer(size)
    mesh = c_void_p()
    assert lib.hair_mesh_init(_ffi.DEFAULT_HEAD_MAX_VERTICES, _ffi.DEFAULT_HEAD_MAX_TRIANGLES, mem, size, byref(mesh)) == 0
    assert lib.hair_mesh_build_default_head(mesh, None) == 0
    info = _ffi.hair_mesh_info()
    lib.hair_mesh_get_info(mesh, byref(info))
    p = np.ctypeslib.as_array(ctypes.cast(info.positions, ctypes.POINTER(c_float)), (info.vertex_count, 3)).copy()
    i = np.ctypeslib.as_array(ctypes.cast(info.indices, ctypes.POINTER(ctypes.c_uint32)), (info.triangle_count, 3)).copy()
    return p, i


# ---- meshes ------------------------------------------------------------------------------


def test_default_head_is_the_c_head_without_a_copy(head):
    info = head.info
    assert info.closed and info.inconsistent_edges == 0 and info.dropped_triangles == 0
    assert head.positions.shape == (info.vertex_count, 3) and head.positions.dtype == np.float32
    assert head.indices.shape == (info.triangle_count, 3) and head.indices.dtype == np.uint32
    assert head.normals.shape == head.positions.shape
    assert np.allclose(np.linalg.norm(head.normals, axis=1), 1, atol=1e-4)
    p, i = raw_head()
    assert np.array_equal(head.positions, p) and np.array_equal(head.indices, i)
    # views of the mesh's own block: no copy, read-only
    start = ctypes.addressof(head._buf)
    for a in (head.positions, head.normals, head.indices):
        assert start <= a.ctypes.data and a.ctypes.data + a.nbytes <= start + head.nbytes
        assert not a.flags.writeable
    assert np.shares_memory(head.positions, head.positions)
    lo, hi = head.bounds
    assert lo[1] == pytest.approx(-21, abs=0.5) and np.all(hi > lo)
    assert "closed" in repr(head)


def test_obj_bytes_path_and_transforms(tmp_path):
    cube = libhair.Mesh.from_obj(CUBE_OBJ)
    info = cube.info
    assert (info.vertex_count, info.triangle_count) == (9, 12)  # the repeated vertex is welded, not dropped
    assert info.welded_vertices == 1 and info.closed
    path = tmp_path / "cube.obj"
    path.write_bytes(CUBE_OBJ)
    same = libhair.Mesh.from_obj(path)
    assert np.array_equal(same.positions, cube.positions) and np.array_equal(same.indices, cube.indices)
    # z up (Blender) to y up: y <- z, z <- -y; then scale, then translate
    z = libhair.Mesh.from_obj(str(path), orientation="z_up", scale=2.0, translate=(0, 0, 5))
    p = cube.positions.astype(np.float64)
    want = np.stack([p[:, 0], p[:, 2], -p[:, 1]], axis=1) * 2 + (0, 0, 5)
    assert np.allclose(z.positions, want)
    m = libhair.Mesh.from_obj(CUBE_OBJ, matrix=[[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    assert np.allclose(m.positions[:, 0], cube.positions[:, 2])
    unwelded = libhair.Mesh.from_obj(CUBE_OBJ, weld=False)
    assert unwelded.vertex_count >= 9


def test_obj_errors_carry_the_parsers_message(tmp_path):
    with pytest.raises(libhair.ArgumentError, match=r"hair_mesh_parse_obj: line 3: vertex index out of range") as e:
        libhair.Mesh.from_obj(b"v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    assert e.value.function == "hair_mesh_parse_obj" and e.value.code == _ffi.HAIR_E_ARGUMENT
    with pytest.raises(libhair.ArgumentError, match="line 2: malformed or out-of-range number"):
        libhair.Mesh.from_obj(b"v 0 0 0\nv 1 zero 0\n")
    with pytest.raises(libhair.ArgumentError, match="no faces in the file"):
        libhair.Mesh.from_obj(b"# nothing\n")
    bad = tmp_path / "bad.obj"
    bad.write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")
    with pytest.raises(libhair.ArgumentError, match=r"bad\.obj: hair_mesh_parse_obj: line 4: a face needs at least 3 corners"):
        libhair.Mesh.from_obj(bad)
    with pytest.raises(libhair.ArgumentError, match="orientation"):
        libhair.Mesh.from_obj(CUBE_OBJ, orientation="x_up")
    with pytest.raises(libhair.ArgumentError, match="scale"):
        libhair.Mesh.from_obj(CUBE_OBJ, scale=0)
    with pytest.raises(FileNotFoundError):
        libhair.Mesh.from_obj(tmp_path / "missing.obj")


def test_arrays_and_degenerate_triangles():
    p = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    tet = libhair.Mesh.from_arrays(p, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert tet.info.closed and tet.triangle_count == 4
    with pytest.raises(libhair.ArgumentError, match=r"hair_mesh_set: triangle 1 \(0, 1, 1\) is degenerate"):
        libhair.Mesh.from_arrays(p, [[0, 2, 1], [0, 1, 1]])
    dropped = libhair.Mesh.from_arrays(p, [[0, 2, 1], [0, 1, 1]], drop_degenerate=True)
    assert dropped.triangle_count == 1 and dropped.info.dropped_triangles == 1
    with pytest.raises(libhair.ArgumentError, match="out of range"):
        libhair.Mesh.from_arrays(p, [[0, 1, 9]])
    with pytest.raises(libhair.ArgumentError, match="not finite"):
        libhair.Mesh.from_arrays([[0, 0, 0], [1, 0, 0], [0, float("nan"), 0]], [[0, 1, 2]])
    with pytest.raises(libhair.ArgumentError, match=r"shape \(V, 3\)"):
        libhair.Mesh.from_arrays([0, 1, 2], [[0, 1, 2]])


def test_mesh_queries(head):
    point, normal, d = head.closest_point((0, 40, 0))
    assert point[1] > 8 and d == pytest.approx(40 - point[1], abs=0.5)
    assert normal[1] > 0.9  # the top of the head faces up
    s, hit = head.raycast((0, 40, 0), (0, -1, 0))
    assert np.allclose(hit, (0, 40 - s, 0), atol=1e-4) and abs(hit[1] - point[1]) < 0.2
    with pytest.raises(libhair.NotFoundError, match="misses"):
        head.raycast((0, 40, 0), (0, 1, 0))
    with pytest.raises(libhair.ArgumentError):
        head.raycast((0, 40, 0), (0, 0, 0))


def test_mesh_views_outlive_the_mesh():
    m = libhair.Mesh.from_obj(CUBE_OBJ)
    p, i = m.positions, m.indices
    want = p.copy(), i.copy()
    del m
    gc.collect()
    assert np.array_equal(p, want[0]) and np.array_equal(i, want[1])


# ---- closest point transform -------------------------------------------------------------


def test_query_matches_the_raw_call(cpt):
    pts = np.array([[0, 0, 0], [0, 5, 0], [0, 9.5, 0], [0, 20, 0], [0, 500, 0], [3, -2, 9]], np.float32)
    d, g = cpt.query(pts)
    for k, p in enumerate(pts):
        dk, gk = c_float(), (c_float * 3)()
        inside = lib.hair_cpt_query(cpt._cpt, (c_float * 3)(*p.tolist()), byref(dk), gk)
        assert d[k] == dk.value and np.array_equal(g[k], np.array(gk, np.float32))
        assert bool(inside) == (d[k] != libhair.CPT_FAR)
    assert d[0] < -5 and d[3] > 5 and d[4] == libhair.CPT_FAR and not np.any(g[4])
    one, grad = cpt.query((0, 20, 0))
    assert one == d[3] and grad.shape == (3,)
    assert cpt.inside((0, 0, 0)) and list(cpt.inside(pts[:4])) == [True, True, False, False]
    s = cpt.stats
    assert (s.nx, s.ny, s.nz) == cpt.resolution == (32, 32, 32)
    assert s.inside_nodes > 0 and s.band_nodes > 0 and s.voxel[0] > 0


def test_push_out(cpt):
    pts = np.array([[0, 0, 0], [0, 5, 0], [0, 20, 0]], np.float32)
    pushed, moved = cpt.push_out(pts)
    assert moved == 2 and np.array_equal(pushed[2], pts[2])
    d, _g = cpt.query(pushed)
    assert np.all(d >= 0)
    assert np.array_equal(pts[0], (0, 0, 0))  # the input is not touched


def test_collider_errors_and_progress(head):
    with pytest.raises(libhair.ArgumentError, match=r"Collider: band must be in \[1, 16\] voxels"):
        libhair.Collider(head, resolution=8, band=20)
    with pytest.raises(libhair.ArgumentError, match="nx = 1 must be in 2..2048"):
        libhair.Collider(head, resolution=1)
    with pytest.raises(libhair.ArgumentError, match="bounds"):
        libhair.Collider(head, resolution=8, bounds=((0, 0, 0), (1, -1, 1)))
    seen = []
    libhair.Collider(head, resolution=8, progress=seen.append)
    assert seen[0] == 0 and seen[-1] == 1 and seen == sorted(seen)
    with pytest.raises(libhair.StateError, match="hair_cpt_build: cancelled by the progress callback"):
        libhair.Collider(head, resolution=8, progress=lambda f: f > 0.3)

    def boom(f):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        libhair.Collider(head, resolution=8, progress=boom)
    box = libhair.Collider(head, resolution=(8, 9, 10), bounds=((-20, -30, -20), (20, 20, 20)))
    assert box.resolution == (8, 9, 10) and np.allclose(box.bounds[0], (-20, -30, -20))


def test_collision_keeps_strands_out_of_the_head(small):
    big = libhair.Collider(libhair.Mesh.default_head(scale=1.15), resolution=32)  # a head the style reaches into
    small.update()
    before = small.strands.copy()
    h = small.hash
    d0, _ = big.query(before[:, 1:].reshape(-1, 3))
    assert d0.min() < -0.5
    small.set_collider(big)
    assert small.collider is big
    small.update()
    after = small.strands
    d, _ = big.query(after[:, 1:].reshape(-1, 3))
    assert d.min() >= -_ffi.CPT_TOLERANCE * min(big.stats.voxel)
    assert np.array_equal(after[:, 0], before[:, 0])  # roots stay on the scalp
    assert small.hash == h  # the head is not part of the model
    small.set_collider(None)
    assert small.collider is None
    small.update()
    assert np.array_equal(small.strands, before)
    with pytest.raises(libhair.ArgumentError, match="Collider or None"):
        small.set_collider("head")


def test_model_holds_its_collider(head):
    m = libhair.Model.example(seed=2, roots=4, children=2, strands=300, segments=8)
    c = libhair.Collider(head, resolution=16)
    m.set_collider(c, skeletons=False)
    del c
    gc.collect()
    m.update()  # the transform is still there: no use after free
    assert m.collider is not None


# ---- scalp fitting --------------------------------------------------------------------------


def test_fit_scalp_matches_the_raw_call(head):
    m = libhair.Model(max_strands=100)
    m.fit_scalp(head, offset=0.5)
    grid = m.scalp.grid
    raw = libhair.Model(max_strands=100)
    d = _ffi.hair_scalp_fit_desc()
    lib.hair_scalp_fit_desc_init(byref(d))
    d.offset = 0.5
    assert lib.hair_scalp_fit(raw._ctx, head._mesh, byref(d)) == 0
    assert np.array_equal(grid, raw.scalp.grid)
    assert grid.shape == (9, 9, 3)
    for p in grid.reshape(-1, 3):
        assert head.closest_point(p)[2] == pytest.approx(0.5, abs=0.05)
    # picked points are projected onto the mesh
    picked = grid * 1.3
    m.fit_scalp(head, points=picked)
    for p in m.scalp.grid.reshape(-1, 3):
        assert head.closest_point(p)[2] < 1e-3


def test_fit_scalp_errors_carry_the_library_message(head):
    m = libhair.Model(max_strands=100)
    before = m.scalp.grid
    with pytest.raises(libhair.ArgumentError, match=re.escape("hair_scalp_fit: side = 2 must be in (0, pi/2)")):
        m.fit_scalp(head, side=2.0)
    with pytest.raises(libhair.ArgumentError, match=r"points must have shape \(rows, cols, 3\)"):
        m.fit_scalp(head, points=np.zeros((9, 3)))
    with pytest.raises(libhair.ArgumentError, match="grid 2 x 9 outside 3..32"):
        m.fit_scalp(head, cols=2)
    assert m.message == "hair_scalp_fit: grid 2 x 9 outside 3..32"
    assert np.array_equal(m.scalp.grid, before)  # a failed fit changes nothing


# ---- cluster colours ------------------------------------------------------------------------


def test_cluster_colors_inherit_and_undo(small):
    root = small.roots[0]
    leaf = next(c for c in root.walk() if c.is_leaf)
    assert root.color is None and leaf.color is None
    root.color = (0.9, 0.1, 0.1)
    assert np.allclose(leaf.color, (0.9, 0.1, 0.1))  # inherited
    leaf.set_color((0, 0, 1))
    assert np.allclose(leaf.color, (0, 0, 1)) and np.allclose(root.color, (0.9, 0.1, 0.1))
    leaf.color = None
    assert np.allclose(leaf.color, (0.9, 0.1, 0.1))
    small.undo()
    assert np.allclose(leaf.color, (0, 0, 1))
    with pytest.raises(libhair.ArgumentError, match=r"hair_cluster_set_color: rgb \(-1, 0, 0\) must be in \[0, 1e6\]"):
        leaf.color = (-1, 0, 0)
    dead = libhair.Model.example(seed=2, roots=2, children=2, strands=50, segments=4).roots[0]
    gc.collect()
    with pytest.raises(libhair.StaleHandleError):
        dead.color


def test_cluster_names_undo_and_save(small):
    root = small.roots[0]
    assert root.name == ""
    root.name = "fringe \u00e9t\u00e9"
    assert root.name == "fringe \u00e9t\u00e9"
    small.undo()
    assert root.name == ""
    small.redo()
    back = libhair.Model.from_bytes(small.to_bytes())
    assert back.roots[0].name == "fringe \u00e9t\u00e9" and back.roots[1].name == ""
    assert back.hash == small.hash
    with pytest.raises(ValueError, match="32 bytes of UTF-8, at most 31"):
        root.name = "x" * 32
    with pytest.raises(libhair.ArgumentError, match=r"byte 1 \(0xa\) is a control character"):
        root.name = "a\nb"
    root.name = None
    assert root.name == ""


def test_exp_neg():
    for x in (0.0, 0.5, 3.0, 20.0):
        assert libhair.trig.exp_neg(x) == pytest.approx(math.exp(-x), abs=libhair.trig.EXP_MAX_ERROR)
    assert libhair.trig.exp_neg(-1.0) == 1.0 and libhair.trig.exp_neg(40.0) == 0.0


def test_new_constants_match_the_header(header_text):
    defines = {}
    for name, text in re.findall(r"^#define HAIR_(\w+) (.+?)\s*(?:/\*.*)?$", header_text, re.M):
        try:
            defines[name] = eval(re.sub(r"(?<=[0-9.])[uf]\b", "", text), {})
        except (SyntaxError, NameError, TypeError):
            pass
    for name in ("DEFAULT_HEAD_MAX_VERTICES", "DEFAULT_HEAD_MAX_TRIANGLES", "MESH_MAX_VERTICES", "MESH_MAX_TRIANGLES", "MESH_Y_UP",
                 "MESH_Y_UP_FACE_NEG_Z", "MESH_Z_UP", "MESH_MATRIX", "MESH_DROP_DEGENERATE", "MESH_NO_WELD", "COLLIDE_STRANDS",
                 "COLLIDE_SKELETONS", "CPT_FAR", "CPT_MAX_NODES", "CPT_TOLERANCE", "TRIG_EXP_MAX_ERROR"):
        assert defines[name] == getattr(_ffi, name), name
