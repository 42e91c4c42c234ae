#!/usr/bin/python3
"""ASCII STL of a V-shaped trough: two faces inclined by SIDE_DEG from the horizontal meeting in
a concave crease along x (x in [X0, X1], each face W wide across), NX x NY squares of two
triangles per face, the whole tilted by TILT_DEG about y (downhill towards -x).
Usage: make_trough.py OUT X0 X1 W NX NY SIDE_DEG TILT_DEG"""
import math, sys
out, x0, x1, w = sys.argv[1], *map(float, sys.argv[2:5])
nx, ny = int(sys.argv[5]), int(sys.argv[6])
side, tilt = math.radians(float(sys.argv[7])), math.radians(float(sys.argv[8]))
def world(x, s):  # point of the face at x, distance s across (s < 0: the -y face)
    y, z = s * math.cos(side), abs(s) * math.sin(side)
    return (x * math.cos(tilt) - z * math.sin(tilt), y, x * math.sin(tilt) + z * math.cos(tilt))
with open(out, "w") as f:
    f.write("solid trough\n")
    for sign in (-1, 1):
        for i in range(nx):
            for j in range(ny):
                xa, xb = x0 + (x1 - x0) * i / nx, x0 + (x1 - x0) * (i + 1) / nx
                sa, sb = sign * w * j / ny, sign * w * (j + 1) / ny
                for tri in (((xa, sa), (xb, sa), (xb, sb)), ((xa, sa), (xb, sb), (xa, sb))):
                    p = [world(*q) for q in tri]
                    f.write("facet normal 0 0 1\n outer loop\n")
                    for q in p:
                        f.write(f"  vertex {q[0]:.9e} {q[1]:.9e} {q[2]:.9e}\n")
                    f.write(" endloop\nendfacet\n")
    f.write("endsolid trough\n")
