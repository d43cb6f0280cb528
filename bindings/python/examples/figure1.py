#!/usr/bin/env python3
"""The paper's Figure 1 sequence, steps 1 to 4, scripted.

Kim & Neumann 2002, Figure 1: "1. The user roughly designs a hairstyle with
about 30 high-level clusters. 2. One hair cluster is subdivided and made
curly. 3. The curly cluster is copied onto other clusters. 4. The bang hair
cluster is subdivided and refined." Here:

  1. 30 root clusters tile the scalp (hair_cluster_create_root, appendix A);
     their skeletons are bent to hang around the head under gravity by
     writing their GC control points (Cluster.set_gc).
  2. One cluster at the back is made curly through its twist W(t) (eq. 4),
     then subdivided into 12 children: the children's skeletons follow the
     parent's twisted GC (eq. 5), so they spiral around its axis, and they
     inherit the twist, so their own strands spiral too.
  3. The curly cluster's style is pasted onto its two neighbours
     (Cluster.paste_onto, paper §5.2): each gets a copy of its sub-tree.
  4. The front cluster (the bangs) is subdivided into 8 and refined: each
     child is picked at its tip and dragged forward and to the side in an
     edit (Cluster.edit, paper §5.1), its strands thinned at the tip.

After each step the strands are regenerated (Model.update) and saved as a
.npy file of shape (strands, segments + 1, 3), float32, in cm; with --png a
picture of each step is written too: libhair's software preview
(Model.render: Kajiya-Kay shading, opacity shadow maps, antialiased lines in
visibility order over the built-in head), seen from the front and from the
back, the clusters the step changed coloured (Cluster.color, on a copy of the
model made through its model file, so the model itself is not changed).
The PNG writer is libhair's own (zlib, no Pillow). With --models that
coloured copy of each step is written as a model file too
(figure1_stepN.hairmodel), for `hair render` (make pictures draws them into
docs/images).

    python3 figure1.py [--out DIR] [--png] [--models] [--size 320]
"""

import argparse
import math
import os
import sys

import numpy as np

try:
    import libhair
except ImportError:  # run from the source tree: the package is one folder up
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import libhair

HEAD_RADIUS = 9.0  # the default scalp is a 9 cm sphere around the origin


def hang(points, droop, clearance):
    """Bends a straight skeleton (K, 3) down: each step turns toward gravity
    projected on the sphere around the head, kept `clearance` cm from its centre."""
    gravity = np.array([0.0, -1.0, -0.35])
    p = points.astype(np.float64)
    step = np.linalg.norm(p[1] - p[0])
    d = (p[1] - p[0]) / step
    for k in range(1, len(p)):
        n = p[k - 1] / np.linalg.norm(p[k - 1])
        h = gravity @ n
        d = d + droop * (gravity - min(h, 0.0) * n)
        d /= np.linalg.norm(d)
        p[k] = p[k - 1] + step * d
        r = np.linalg.norm(p[k])
        if r < clearance:
            p[k] *= clearance / r
    return p.astype(np.float32)


def step1_roots(model, rng):
    """About 30 high-level clusters laid out on the scalp, hanging."""
    cols, rows = 6, 5
    for j in range(rows):
        for i in range(cols):
            u = (i + 0.5 + 0.25 * (rng.random() - 0.5)) / cols
            v = (j + 0.5 + 0.25 * (rng.random() - 0.5)) / rows
            root = model.create_root(center=(u, v), radius=0.11, length=24 + 6 * rng.random())
            gc = root.gc
            gc.points = hang(gc.points, droop=0.9 + 0.4 * rng.random(), clearance=HEAD_RADIUS + 1.0)
            root.set_gc(gc)


def step2_curly(model, turns=2.5, children=12):
    """Makes one cluster at the back curly and subdivides it; returns it."""
    # the root whose scalp centre is nearest the middle of the back of the head
    target = min(model.roots, key=lambda c: np.linalg.norm(c.scalp_contour.center - (0.5, 0.85)))
    gc = target.gc
    K = gc.control_points
    t = np.arange(K) / (K - 1)
    gc.twist = (2 * math.pi * turns * t).astype(np.float32)  # W(t): the contour turns along the skeleton
    gc.radius = gc.radius * np.float32(1.6)  # a wider cluster makes wider curls
    gc.offsets = gc.offsets * np.float32(1.6)
    target.set_gc(gc)
    target.subdivide(count=children, rho_world=1.2)
    return target


def step3_paste(model, curly):
    """Copies the curly cluster onto the two roots nearest to it; returns them."""
    c0 = curly.scalp_contour.center
    others = sorted((r for r in model.roots if r != curly), key=lambda r: np.linalg.norm(r.scalp_contour.center - c0))
    targets = others[:2]
    curly.paste_onto(targets)
    return targets


def step4_bangs(model, children=8):
    """Subdivides the front root (the bangs) and drags each child's tip; returns the root."""
    bangs = min(model.roots, key=lambda c: np.linalg.norm(c.scalp_contour.center - (0.5, 0.05)))
    for i, kid in enumerate(bangs.subdivide(count=children)):
        side = (i / (children - 1) - 0.5) * 6.0  # spread across the forehead, cm
        with kid.edit(falloff=3) as e:  # picked at the tip; 3 control points each side follow
            e.apply(translate=(side, 2.0, 4.0), radius_scale=0.7)
    return bangs


HIGHLIGHT = (0.75, 0.25, 0.1)  # the clusters a step changed: copper instead of brown


def highlighted(model, highlight=()):
    """A copy of the model (through its model file, so the model itself is not
    changed) with the clusters in `highlight` coloured HIGHLIGHT."""
    shown = libhair.Model.from_bytes(model.to_bytes())
    for c in highlight:
        shown.cluster(c.id).color = HIGHLIGHT
    return shown


def views_png(model, path, highlight=(), size=320, head=None):
    """The model from the front and from the back, side by side, as a PNG;
    the clusters in `highlight` drawn in HIGHLIGHT."""
    shown = highlighted(model, highlight)
    front = libhair.Camera(eye=(28.0, 8.0, 48.0), target=(0.0, -6.0, 0.0))
    back = libhair.Camera(eye=(-28.0, 8.0, -48.0), target=(0.0, -6.0, 0.0))
    pictures = [shown.render(size, size, camera=cam, head=head) for cam in (front, back)]
    libhair.write_png(path, np.concatenate(pictures, axis=1))  # (size, 2 size, 4) float32 RGBA


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)), help="folder for the .npy (and .png) files")
    ap.add_argument("--png", action="store_true", help="also write a picture of each step (front and back)")
    ap.add_argument("--models", action="store_true", help="also write each step, its changed clusters coloured, as a model file")
    ap.add_argument("--size", type=int, default=320, help="height of the pictures in pixels")
    ap.add_argument("--strands", type=int, default=10000)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    args.head = libhair.Mesh.default_head() if args.png else None

    # 16 control points per skeleton: enough to carry 2.5 turns of curl
    model = libhair.Model(control_points=16, max_strands=max(args.strands, 1), seed=1)
    model.configure_strands(count=args.strands, segments=40)
    rng = np.random.default_rng(1)

    step1_roots(model, rng)
    model.update()
    save(model, args, "figure1_step1")

    curly = step2_curly(model)
    model.update()
    kids = curly.children
    curly_strands = [i for k in kids for i in k.strand_range]  # each leaf owns a range of the buffer
    owned = len(curly_strands)
    save(model, args, "figure1_step2", [curly])
    print(f"  curly cluster {curly.id:#x}: {len(kids)} children, {owned} strands, twist W(1) = {curly.gc.twist[-1]:.2f} rad")

    targets = step3_paste(model, curly)
    model.update()
    save(model, args, "figure1_step3", targets)

    bangs = step4_bangs(model)
    model.update()
    save(model, args, "figure1_step4", [bangs])
    print(f"undo history: {model.undo_state.undo_steps} steps")


def save(model, args, name, highlight=()):
    st = model.stats
    path = os.path.join(args.out, name + ".npy")
    np.save(path, model.strands)  # the view is saved as is; np.save copies nothing either
    print(f"{name}: {st.clusters} clusters ({st.roots} roots, {st.leaves} leaves), "
          f"{model.strands.shape[0]} strands of {st.segments} segments -> {path}")
    if args.png:
        views_png(model, os.path.join(args.out, name + ".png"), highlight, args.size, args.head)
    if args.models:
        highlighted(model, highlight).save(os.path.join(args.out, name + ".hairmodel"))


if __name__ == "__main__":
    main()
