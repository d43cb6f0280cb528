"""The README's pictures (docs/images) stay true: `make pictures`
(tools/gen/make_pictures.sh) draws them again with this build's `hair render`
and the bindings' example scripts, and every one must match the one checked
in, pixel by pixel within the bound a deterministic renderer allows (the
render test's: no byte off by more than one level, RMS below 1e-4). Other
pictures in docs/images (the fit's) are not make pictures' to check."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
SCRIPT = REPO / "tools" / "gen" / "make_pictures.sh"
IMAGES = REPO / "docs" / "images"


def test_pictures_are_current(build_dir, tmp_path, decode_png):
    if not SCRIPT.is_file() or not IMAGES.is_dir():
        pytest.skip("not in the source tree")
    if not (build_dir / "hair").exists():
        pytest.skip("build/hair is not built (make tools)")
    env = dict(os.environ, PYTHON=sys.executable)
    r = subprocess.run(["sh", str(SCRIPT), str(build_dir), str(tmp_path)], cwd=REPO, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    made = sorted(p.name for p in tmp_path.glob("*.png"))
    checked_in = sorted(p.name for p in IMAGES.glob("*.png"))
    assert set(made) <= set(checked_in), "make pictures made pictures that are not checked in"
    # docs/images holds others' pictures too (the fit's, drawn by hair fit
    # --picture); of the families make pictures draws (style-, figure1-, ...)
    # it must hold no more than it draws, so a style gone from the gallery
    # takes its picture with it.
    families = {name.split("-")[0] for name in made}
    left = [name for name in checked_in if name.split("-")[0] in families and name not in made]
    assert not left, "docs/images holds pictures make pictures no longer makes: " + ", ".join(left)
    stale = []
    for name in made:
        new = decode_png((tmp_path / name).read_bytes()).astype(np.int32)
        old = decode_png((IMAGES / name).read_bytes()).astype(np.int32)
        if new.shape != old.shape:
            stale.append(f"{name}: {new.shape} now, {old.shape} checked in")
            continue
        rms = float(np.sqrt(np.mean((new - old) ** 2))) / 255
        worst = int(np.abs(new - old).max())
        if rms >= 1e-4 or worst > 1:
            stale.append(f"{name}: RMS {rms:.5f}, {worst} levels")
    assert not stale, "pictures out of date (run make pictures, look at them, commit): " + "; ".join(stale)
