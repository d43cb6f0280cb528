"""The gallery's styles through the bindings: each builds its own haircut,
the same for the same seed, and a bad style is refused by name."""

import numpy as np
import pytest

import libhair


def test_styles_are_the_library_names():
    assert libhair.STYLES == ("default", "curly", "ponytail", "spikes", "bangs", "twists")


@pytest.mark.parametrize("style", libhair.STYLES)
def test_every_style_builds_finite_strands(style):
    m = libhair.Model.example(style=style, strands=3000)
    pos = m.strands
    assert pos.shape[0] >= 2990
    assert np.isfinite(pos).all()
    again = libhair.Model.example(style=libhair.STYLES.index(style), strands=3000)
    assert m.hash == again.hash


def test_styles_differ():
    hashes = {libhair.Model.example(style=s, strands=1000, update=False).hash for s in libhair.STYLES}
    assert len(hashes) == len(libhair.STYLES)


def test_spikes_are_short_and_ponytail_gathers():
    spikes = libhair.Model.example(style="spikes", strands=2000).strands
    length = np.linalg.norm(np.diff(spikes, axis=1), axis=2).sum(axis=1)
    assert length.max() < 8.0
    tail = libhair.Model.example(style="ponytail", strands=2000).strands[:, -1, :]
    # every tip hangs behind the head, below the tie
    assert (tail[:, 2] < -9.0).mean() > 0.95


@pytest.mark.parametrize("bad", ["perm", "", 6, -1, True, 1.0])
def test_bad_style_is_refused(bad):
    with pytest.raises(ValueError, match="style"):
        libhair.Model.example(style=bad)
