#!/usr/bin/python3
"""ASCII STL of a conical hopper about the z axis: a cone from the outlet radius R0 at z = 0 to
radius R at z = (R - R0) tan(ANGLE) (ANGLE of the wall from the horizontal), then a cylinder of
radius R up to z = ZTOP; NSEG facets around (mid-lines at the given radii).
Usage: make_hopper_stl.py OUT R0 R ANGLE_DEG ZTOP NSEG"""
import math, sys
out, r0, R, ang, ztop, nseg = sys.argv[1], *map(float, sys.argv[2:6]), int(sys.argv[6])
c = 1 / math.cos(math.pi / nseg)
z1 = (R - r0) * math.tan(math.radians(ang))
rings = [(r0, 0.0)] + [(r0 + (R - r0) * k / 4, z1 * k / 4) for k in range(1, 5)] + \
        [(R, z1 + (ztop - z1) * k / 6) for k in range(1, 7)]
def P(r, z, k):
    a = 2 * math.pi * k / nseg
    return (r * c * math.cos(a), r * c * math.sin(a), z)
with open(out, "w") as f:
    f.write("solid hopper\n")
    for (ra, za), (rb, zb) in zip(rings[:-1], rings[1:]):
        for k in range(nseg):
            a0, a1, b0, b1 = P(ra, za, k), P(ra, za, k + 1), P(rb, zb, k), P(rb, zb, k + 1)
            for t in ((a0, a1, b1), (a0, b1, b0)):
                f.write("facet normal 0 0 0\n outer loop\n")
                for q in t:
                    f.write(f"  vertex {q[0]:.9e} {q[1]:.9e} {q[2]:.9e}\n")
                f.write(" endloop\nendfacet\n")
    f.write("endsolid hopper\n")
