#!/usr/bin/python3
"""ASCII STL of the lateral surface of a z-cylinder: NSEG facets around whose mid-lines lie at
radius R (vertices at R / cos(pi / NSEG)), from z = 0 to H in rings of height DZ.
Usage: make_cylinder_stl.py OUT R H NSEG DZ"""
import math, sys
out, R, H = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
nseg, dz = int(sys.argv[4]), float(sys.argv[5])
rv = R / math.cos(math.pi / nseg)
nring = max(1, round(H / dz))
p = [(rv * math.cos(2 * math.pi * k / nseg), rv * math.sin(2 * math.pi * k / nseg)) for k in range(nseg)]
with open(out, "w") as f:
    f.write("solid cylinder\n")
    for j in range(nring):
        z0, z1 = H * j / nring, H * (j + 1) / nring
        for k in range(nseg):
            (xa, ya), (xb, yb) = p[k], p[(k + 1) % nseg]
            for tri in (((xa, ya, z0), (xb, yb, z0), (xb, yb, z1)), ((xa, ya, z0), (xb, yb, z1), (xa, ya, z1))):
                f.write("facet normal 0 0 0\n outer loop\n")
                for q in tri:
                    f.write(f"  vertex {q[0]:.9e} {q[1]:.9e} {q[2]:.9e}\n")
                f.write(" endloop\nendfacet\n")
    f.write("endsolid cylinder\n")
