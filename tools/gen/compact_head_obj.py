#!/usr/bin/env python3
"""Writes the demo's head (assets/heads/lee_perry_smith.obj) from the
Lee Perry-Smith scan's OBJ: positions only (no UVs or normals: the demo and
libhair use neither), in centimetres, placed as libhair's heads are (y up,
facing +z, the cranium's centre at the origin, as the default scalp's 9 cm
sphere expects), three decimals; the faces as in the source (quads and six
triangles, vertex order kept).

    python3 tools/gen/compact_head_obj.py LeePerrySmith.obj assets/heads/lee_perry_smith.obj

The placement: a sphere fitted by least squares to the scan's top (its
vertices above y = 2.6 source units) has its centre at (-0.07, 1.99, 0.10)
and a radius of 1.99 units; the head is moved so that centre (x kept at the
plane of symmetry, 0) is the origin and scaled by 4.5 (units to cm), so the
cranium is a 9 cm sphere.
"""
import sys

SCALE = 4.5
CENTER = (0.0, 2.0, 0.1)


def main(src, dst):
    out = [
        "# Lee Perry-Smith head (\"Infinite, 3D Head Scan\", Infinite-Realities), CC BY 3.0: see ATTRIBUTION.txt\n",
        "# positions in cm, y up, facing +z, cranium centre at the origin; made by tools/gen/compact_head_obj.py\n",
    ]
    verts = faces = 0
    with open(src) as f:
        for line in f:
            if line.startswith("v "):
                x, y, z = (float(t) for t in line.split()[1:4])
                p = [(c - o) * SCALE for c, o in zip((x, y, z), CENTER)]
                out.append("v %.3f %.3f %.3f\n" % tuple(p))
                verts += 1
            elif line.startswith("f "):
                corners = [c.split("/")[0] for c in line.split()[1:]]
                out.append("f " + " ".join(corners) + "\n")
                faces += 1
    with open(dst, "w") as f:
        f.writelines(out)
    print("%s: %d vertices, %d faces" % (dst, verts, faces))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
