#!/usr/bin/python3
"""Initial state of the benchmark packing: 20 x 20 x 13 = 5200 spheres (radii 0.8..1.0 mm,
density 2500) on a jittered lattice of pitch 2.2 mm in a 44 x 44 mm box, written as a LIGGGHTS
data file from numpy's seeded generator (deterministic; no insert/pack).
Usage: make_lattice.py OUT"""
import sys

import numpy as np

rng = np.random.RandomState(32452843)
nx, ny, nz, pitch = 20, 20, 13, 2.2e-3
lx = nx * pitch
rows = []
for iz in range(nz):
    for iy in range(ny):
        for ix in range(nx):
            x = (ix + 0.5) * pitch + rng.uniform(-1e-4, 1e-4)
            y = (iy + 0.5) * pitch + rng.uniform(-1e-4, 1e-4)
            z = 1.2e-3 + iz * pitch + rng.uniform(-1e-4, 1e-4)
            rows.append((len(rows) + 1, rng.uniform(0.8e-3, 1.0e-3), x, y, z))
with open(sys.argv[1], "w") as f:
    f.write("benchmark-spheres: %d spheres on a jittered lattice\n\n%d atoms\n1 atom types\n\n" % (len(rows), len(rows)))
    f.write("0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 0.04 zlo zhi\n\nAtoms\n\n" % (lx, lx))
    for i, r, x, y, z in rows:
        f.write("%d 1 %.17g 2500 %.17g %.17g %.17g\n" % (i, 2 * r, x, y, z))
