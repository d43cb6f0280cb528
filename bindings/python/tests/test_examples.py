"""The examples and the bench run and produce what they say."""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import libhair

HERE = pathlib.Path(__file__).resolve().parent.parent


def run(script, *args):
    env = dict(os.environ)
    env["LIBHAIR_LIBRARY"] = libhair.library_path()
    env["PYTHONPATH"] = str(HERE) + os.pathsep + env.get("PYTHONPATH", "")
    r = subprocess.run([sys.executable, str(HERE / script), *args], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_figure1(tmp_path):
    out = run("examples/figure1.py", "--out", str(tmp_path), "--strands", "3000", "--png", "--size", "48")
    assert "figure1_step2: 42 clusters (30 roots, 41 leaves)" in out
    assert "figure1_step4: 74 clusters" in out
    steps = [np.load(tmp_path / f"figure1_step{i}.npy") for i in (1, 2, 3, 4)]
    a = steps[0]
    assert a.dtype == np.float32 and a.ndim == 3 and a.shape[1:] == (41, 3)
    for before, after in zip(steps, steps[1:]):
        assert before.shape == after.shape and not np.array_equal(before, after)
    png = (tmp_path / "figure1_step4.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png[16:24] == (96).to_bytes(4, "big") + (48).to_bytes(4, "big")  # front | back


def test_figure1_models(tmp_path):
    run("examples/figure1.py", "--out", str(tmp_path), "--strands", "2000", "--models")
    step2 = libhair.Model.load(tmp_path / "figure1_step2.hairmodel")
    step4 = libhair.Model.load(tmp_path / "figure1_step4.hairmodel")
    assert step2.stats.clusters == 42 and step4.stats.clusters == 74
    # the clusters each step changed carry the highlight colour, the rest none
    coloured = [c for c in step2.roots if c.color is not None]
    assert len(coloured) == 1 and np.allclose(coloured[0].color, (0.75, 0.25, 0.1))


def test_ponytail_edit(tmp_path):
    out = run("examples/ponytail_edit.py", "--out", str(tmp_path), "--png", "--size", "40")
    assert "29 roots bound to" in out and "the binding released" in out
    before = libhair.Model.load(tmp_path / "ponytail_before.hairmodel")
    after = libhair.Model.load(tmp_path / "ponytail_after.hairmodel")
    before.update()
    after.update()
    moved = np.linalg.norm(after.strands - before.strands, axis=2)
    assert moved.max() > 5 and np.median(moved[:, 0]) == 0  # the tail swings; the roots stay on the scalp
    assert (tmp_path / "ponytail_after.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_head_and_render(tmp_path):
    out = run("examples/head_and_render.py", "--out", str(tmp_path), "--size", "64", "--strands", "2000", "--resolution", "24")
    assert "head: " in out and "closed" in out and "64 x 64" in out
    model = libhair.Model.load(tmp_path / "head_and_render.hairmodel")
    assert model.stats.strands == 2000
    assert (tmp_path / "head_and_render.usda").read_bytes().startswith(b"#usda")
    assert (tmp_path / "head_and_render.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_engine_embedding():
    out = run("examples/engine_embedding.py", "--frames", "3")
    assert "3 frames: update" in out and "10000 strands, 4920000 bytes" in out


def test_bench_prints_json_lines(build_dir):
    if not (build_dir / "hair-bench").exists():
        pytest.skip("build/hair-bench is not built")
    lines = run("bench_update.py", "--runs", "15", "--c-bench", str(build_dir / "hair-bench")).splitlines()
    recs = [json.loads(line) for line in lines]
    assert [r["bench"] for r in recs] == ["python_update", "python_model_update"]
    for r in recs:
        assert r["strands"] == 10000 and r["runs"] == 15
        assert r["strands_per_s"] > 0 and r["c_strands_per_s"] > 0 and r["ratio_to_c"] > 0


def test_readme_examples(tmp_path, monkeypatch):
    readme = HERE / "README.md"
    blocks = [b.split("```", 1)[0] for b in readme.read_text().split("```python\n")[1:]]
    assert len(blocks) >= 2
    monkeypatch.chdir(tmp_path)  # the examples write their files here
    scope = {}
    for code in blocks:  # one after the other, as a reader would type them
        exec(compile(code, str(readme), "exec"), scope)
    assert (tmp_path / "hair.png").read_bytes()[:4] == b"\x89PNG"
    assert libhair.Model.load(tmp_path / "style.hairmodel").hash == scope["model"].hash
