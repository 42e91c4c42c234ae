#!/usr/bin/python3
"""ASCII STL of a flat strip z = 0, x in [X0, X1], y in [Y0, Y1], NX x NY squares of two
triangles each (so a grain sliding along x crosses shared edges and diagonals).
Usage: make_stl.py OUT X0 X1 Y0 Y1 NX NY [TILT_DEG about y]"""
import math, sys
out, x0, x1, y0, y1 = sys.argv[1], *map(float, sys.argv[2:6])
nx, ny = int(sys.argv[6]), int(sys.argv[7])
tilt = math.radians(float(sys.argv[8])) if len(sys.argv) > 8 else 0.0
def rot(p):  # rotation by tilt about y
    x, y, z = p
    return (x * math.cos(tilt) + z * math.sin(tilt), y, -x * math.sin(tilt) + z * math.cos(tilt))
with open(out, "w") as f:
    f.write("solid strip\n")
    for i in range(nx):
        for j in range(ny):
            xa, xb = x0 + (x1 - x0) * i / nx, x0 + (x1 - x0) * (i + 1) / nx
            ya, yb = y0 + (y1 - y0) * j / ny, y0 + (y1 - y0) * (j + 1) / ny
            for tri in (((xa, ya, 0), (xb, ya, 0), (xb, yb, 0)), ((xa, ya, 0), (xb, yb, 0), (xa, yb, 0))):
                n = rot((0.0, 0.0, 1.0))
                f.write(f"facet normal {n[0]:.9e} {n[1]:.9e} {n[2]:.9e}\n outer loop\n")
                for p in tri:
                    q = rot(p)
                    f.write(f"  vertex {q[0]:.9e} {q[1]:.9e} {q[2]:.9e}\n")
                f.write(" endloop\nendfacet\n")
    f.write("endsolid strip\n")
