#!/usr/bin/env python3
"""A head, hair fitted to it and kept out of it, a picture and files.

  1. The head: the built-in procedural one, or a Wavefront OBJ (--obj, with
     --scale from its units to cm and --z-up for Blender's axes).
  2. Its closest point transform (Collider, paper §5.4) attached to the
     built-in style, so every update and edit pushes strand vertices and
     skeleton control points out of the head (eq. 6).
  3. The scalp patch wrapped over the head (Model.fit_scalp, paper §4.2)
     and each root cluster's sub-tree carried onto it by an edit.
  4. The software preview (Model.render: shading, opacity shadow maps,
     visibility order, the head underneath) written as a PNG, the model file
     and a USD export written beside it, each atomically.

    python3 head_and_render.py [--obj head.obj --scale 100 --z-up] [--out DIR] [--size 512]
"""

import argparse
import os
import sys
import time

import numpy as np

try:
    import libhair
except ImportError:  # run from the source tree: the package is one folder up
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import libhair


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--obj", help="a head mesh (.obj); default: the built-in head")
    ap.add_argument("--scale", type=float, default=1.0, help="OBJ units to cm (100 for metres)")
    ap.add_argument("--z-up", action="store_true", help="the OBJ is z up, facing -y (Blender)")
    ap.add_argument("--out", default=".", help="folder for head_and_render.{png,hairmodel,usda}")
    ap.add_argument("--size", type=int, default=512, help="picture width and height in pixels")
    ap.add_argument("--strands", type=int, default=10000)
    ap.add_argument("--resolution", type=int, default=64, help="closest point transform nodes per axis")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    t0 = time.perf_counter()
    if args.obj:
        head = libhair.Mesh.from_obj(args.obj, scale=args.scale, orientation="z_up" if args.z_up else "y_up")
    else:
        head = libhair.Mesh.default_head()
    info = head.info
    print(f"head: {info.vertex_count} vertices, {info.triangle_count} triangles, "
          f"{'closed' if info.closed else f'{info.boundary_edges} boundary edges'}")

    model = libhair.Model(max_strands=max(args.strands, 1))
    model.build_example(strands=args.strands)  # the built-in style, on the default scalp
    collider = libhair.Collider(head, resolution=args.resolution)
    model.set_collider(collider)  # strands and edited skeletons stay outside the head
    model.fit_scalp(head, offset=0.2)  # the scalp onto this head: the strand roots move with it,
    for root in model.roots:  # the skeletons do not: carry each root's sub-tree to its new root
        p, _normal = model.scalp.eval(*root.scalp_contour.center)
        with root.edit(whole=True, move_root=True) as e:  # one undo step each
            e.move(*(p - root.gc.points[0]).tolist())
    model.update()
    d, _grad = collider.query(model.strands[:, 1:].reshape(-1, 3))
    print(f"strands: {model.strand_count}, deepest vertex inside the head: {max(0.0, -float(d.min())):.4f} cm")

    picture = model.render(args.size, args.size, head=head)  # (size, size, 4) float32
    png = os.path.join(args.out, "head_and_render.png")
    libhair.write_png(png, picture)
    model.save(os.path.join(args.out, "head_and_render.hairmodel"))
    model.export(os.path.join(args.out, "head_and_render.usda"), strands=2000, segments=16)
    print(f"{png}: {args.size} x {args.size}, mean colour {np.round(picture[..., :3].mean(axis=(0, 1)), 3).tolist()}, "
          f"{time.perf_counter() - t0:.2f} s in all")


if __name__ == "__main__":
    main()
