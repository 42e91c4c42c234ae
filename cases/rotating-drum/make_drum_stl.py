#!/usr/bin/python3
"""ASCII STL of a closed drum: a cylinder of radius R about the y axis from y = -W/2 to W/2
(NSEG facets around, mid-lines at radius R) with its two end discs (fans about the axis).
Usage: make_drum_stl.py OUT R W NSEG"""
import math, sys
out, R, W, nseg = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
rv = R / math.cos(math.pi / nseg)
ring = [(rv * math.cos(2 * math.pi * k / nseg), rv * math.sin(2 * math.pi * k / nseg)) for k in range(nseg)]
def P(k, y):
    x, z = ring[k % nseg]
    return (x, y, z)
tris = []
for k in range(nseg):
    a0, b0, a1, b1 = P(k, -W / 2), P(k + 1, -W / 2), P(k, W / 2), P(k + 1, W / 2)
    tris += [(a0, b0, b1), (a0, b1, a1)]
    tris += [((0, -W / 2, 0), b0, a0), ((0, W / 2, 0), a1, b1)]  # end discs
with open(out, "w") as f:
    f.write("solid drum\n")
    for t in tris:
        f.write("facet normal 0 0 0\n outer loop\n")
        for q in t:
            f.write(f"  vertex {q[0]:.9e} {q[1]:.9e} {q[2]:.9e}\n")
        f.write(" endloop\nendfacet\n")
    f.write("endsolid drum\n")
