#!/usr/bin/env python3
"""The filter plate as an STL mesh: a plane z = 0 with square holes of side OPENING between bars
BARS wide, the geometry of `fix wall/hertz/mindlin ... permeable OPENING bars BARS`
(idem/narrowphase/filter_plate.h): pitch p = OPENING + BARS, a crossing of bars at the origin,
cell (k, l)'s hole at [k p + BARS/2, k p + BARS/2 + OPENING] in x and in y.

The mesh is the plate's solid part over the square [-HALF, HALF]^2: on the grid of the lines
x, y = k p +- BARS/2 (the bars' edges) and +-HALF, each rectangle that is not a hole (a bar or a
crossing of bars, cut at +-HALF) is two triangles. Neighbouring rectangles share their edges and corners
(no T-junction), so the mesh is one manifold sheet whose boundary edges are the holes' rims and
the outer edge. A `fix mesh/surface` of it (moved into place with `move 0 0 z`) under `fix
wall/polyhedron mesh ...` is the plate for polyhedra, and under `fix wall/hertz/mindlin mesh ...`
a second implementation of the spheres' plate.

    filter_plate_stl.py OPENING BARS HALF OUT.stl    (lengths in m)

As a module: plate_triangles, write_stl (any (x, y) triangles of the plane z = 0), stl_area.
"""
import math
import sys


def plate_triangles(opening, bars, half):
    """The plate's triangles, each three (x, y) corners counter-clockwise seen from +z."""
    if not (opening > 0.0 and bars > 0.0 and half > 0.0):
        raise ValueError(f"OPENING, BARS and HALF must be > 0 (got {opening}, {bars}, {half})")
    p = opening + bars
    lo, hi = 0.5 * bars, 0.5 * bars + opening  # a hole's span within its cell [0, p)
    n = math.ceil(half / p)
    # the grid lines: the bars' edges k p -+ BARS/2 inside (-half, half), and the sheet's ends
    lines = sorted({-half, half} | {k * p + s * lo for k in range(-n, n + 1) for s in (-1, 1)
                                    if -half < k * p + s * lo < half})

    def is_hole(a):  # the interval [lines[a], lines[a+1]] lies in a hole's span
        m = 0.5 * (lines[a] + lines[a + 1])
        w = m - p * math.floor(m / p)
        return lo < w < hi

    tris = []
    for a in range(len(lines) - 1):
        for b in range(len(lines) - 1):
            if is_hole(a) and is_hole(b):
                continue
            x0, x1, y0, y1 = lines[a], lines[a + 1], lines[b], lines[b + 1]
            tris.append(((x0, y0), (x1, y0), (x1, y1)))
            tris.append(((x0, y0), (x1, y1), (x0, y1)))
    return tris


def write_stl(tris, path, name="filter_plate"):
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for t in tris:
            f.write("  facet normal 0 0 1\n    outer loop\n")
            for x, y in t:
                f.write(f"      vertex {x:.12g} {y:.12g} 0\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def stl_area(path):
    """The area of an ASCII STL's triangles in the plane z = 0 (a plate's solid part)."""
    v = [tuple(map(float, l.split()[1:3])) for l in open(path) if l.split()[:1] == ["vertex"]]
    return sum(0.5 * abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0))
               for (x0, y0), (x1, y1), (x2, y2) in zip(v[0::3], v[1::3], v[2::3]))


def main(argv):
    if len(argv) != 5:
        sys.exit("usage: filter_plate_stl.py OPENING BARS HALF OUT.stl (lengths in m, each > 0)")
    try:
        opening, bars, half = (float(v) for v in argv[1:4])
        tris = plate_triangles(opening, bars, half)
    except ValueError as e:
        sys.exit(f"filter_plate_stl.py: {e}")
    write_stl(tris, argv[4])


if __name__ == "__main__":
    main(sys.argv)
