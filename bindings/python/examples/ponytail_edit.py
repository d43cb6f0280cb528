#!/usr/bin/env python3
"""A ponytail swung by its temporary binding (paper §5.1, Figure 12).

The gallery's ponytail (libhair.Model.example(style="ponytail")) draws
every root cluster over the head to a tie and binds them temporarily to the
one nearest the tie (Cluster.bind_temporary): the binder's edits move them
all, as one ponytail, whatever their place in the hair tree. Here the
binder is picked at its tip and dragged to the side and forward in one edit
(Cluster.edit, paper §5.1, with a falloff along the skeleton), every bound
root following it; then the binding is released.

The model before and after the edit are written as model files
(ponytail_before.hairmodel, ponytail_after.hairmodel) for `hair render`
(make pictures draws them into docs/images); with --png, pictures of both
from the back, by the bindings' own preview.

    python3 ponytail_edit.py [--out DIR] [--png] [--size 320]
"""

import argparse
import os
import sys

import numpy as np

try:
    import libhair
except ImportError:  # run from the source tree: the package is one folder up
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import libhair

SWING = (8.0, 0.0, 2.0)  # cm: the binder's tip to the side and a little forward


def binder_of(model):
    """The root the others are temporarily bound to."""
    for root in model.roots:
        b = root.temporary_binder
        if b is not None:
            return b
    raise SystemExit("ponytail_edit: the ponytail has no temporary binder")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=".", help="folder for ponytail_{before,after}.hairmodel (and .png)")
    ap.add_argument("--png", action="store_true", help="also a picture of each, from the back")
    ap.add_argument("--size", type=int, default=320, help="picture width and height in pixels")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    model = libhair.Model.example(style="ponytail")
    binder = binder_of(model)
    bound = [r for r in model.roots if r.temporary_binder == binder]
    before = model.strands.copy()
    model.save(os.path.join(args.out, "ponytail_before.hairmodel"))
    with binder.edit(falloff=3) as e:  # picked at the tip; the tail swings, the top stays
        e.apply(translate=SWING)
    model.update()
    moved = np.linalg.norm(model.strands - before, axis=2).max(axis=1)
    mine = [i for r in bound for leaf in r.walk() if leaf.is_leaf for i in leaf.strand_range]
    followers = int(np.count_nonzero(moved[mine] > 1.0))
    binder.release_temporary()
    model.save(os.path.join(args.out, "ponytail_after.hairmodel"))
    print(f"ponytail: {len(bound)} roots bound to {binder.name or hex(binder.id)}; its tip moved {SWING} cm; "
          f"{followers} of the bound roots' {len(mine)} strands moved more than 1 cm; the binding released")
    if args.png:
        head = libhair.Mesh.default_head()
        back = libhair.Camera(eye=(-28.0, 8.0, -48.0), target=(0.0, -6.0, 0.0))
        for name in ("before", "after"):
            shown = libhair.Model.load(os.path.join(args.out, f"ponytail_{name}.hairmodel"))
            libhair.write_png(os.path.join(args.out, f"ponytail_{name}.png"),
                              shown.render(args.size, args.size, camera=back, light=(-0.3, 0.8, -0.52), head=head))


if __name__ == "__main__":
    main()
