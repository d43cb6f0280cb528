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
    out = run("examples/figure1.py", "--out", str(tmp_path), "--strands", "3000", "--png")
    assert "figure1_step2: 42 clusters (30 roots, 41 leaves)" in out
    assert "figure1_step4: 74 clusters" in out
    steps = [np.load(tmp_path / f"figure1_step{i}.npy") for i in (1, 2, 3, 4)]
    a = steps[0]
    assert a.dtype == np.float32 and a.ndim == 3 and a.shape[1:] == (41, 3)
    for before, after in zip(steps, steps[1:]):
        assert before.shape == after.shape and not np.array_equal(before, after)
    assert (tmp_path / "figure1_step4.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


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


def test_readme_example():
    readme = HERE / "README.md"
    code = readme.read_text().split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(code, str(readme), "exec"), {})
