#!/usr/bin/python3
"""Writes the 500-sphere scene as a LIGGGHTS data file: a 10 x 10 x 5 lattice (pitch 2.6 mm)
with a deterministic jitter of the positions (+-0.2 mm), radii 0.8..1.0 mm and horizontal
velocities +-0.15 m/s, all from numpy's seeded generator (identical on every machine, unlike
insert/pack or displace_atoms random, whose streams depend on the decomposition).
Usage: make_data.py OUT [PERTURB]   PERTURB (m) is added to the x of every atom, alternating
in sign: the rounding-sized yardstick run of run.sh."""
import sys

import numpy as np

out = sys.argv[1]
perturb = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
rng = np.random.RandomState(15485863)
n, pitch = (10, 10, 5), 2.6e-3
rows = []
k = 0
for iz in range(n[2]):
    for iy in range(n[1]):
        for ix in range(n[0]):
            k += 1
            x = 1.6e-3 + ix * pitch + rng.uniform(-2e-4, 2e-4)
            y = 1.6e-3 + iy * pitch + rng.uniform(-2e-4, 2e-4)
            z = 2.0e-3 + iz * pitch + rng.uniform(-2e-4, 2e-4)
            r = rng.uniform(0.8e-3, 1.0e-3)
            vx, vy = rng.uniform(-0.15, 0.15, 2)
            x += perturb * (1 if k % 2 else -1)
            rows.append((k, r, x, y, z, vx, vy))
with open(out, "w") as f:
    f.write("500 spheres on a jittered lattice (tests/integration/mpi_equivalence)\n\n")
    f.write("%d atoms\n1 atom types\n\n" % len(rows))
    f.write("0.0 0.0272 xlo xhi\n0.0 0.0272 ylo yhi\n0.0 0.03 zlo zhi\n\nAtoms\n\n")
    for (i, r, x, y, z, vx, vy) in rows:
        f.write("%d 1 %.17g 2500 %.17g %.17g %.17g\n" % (i, 2 * r, x, y, z))
    f.write("\nVelocities\n\n")
    for (i, r, x, y, z, vx, vy) in rows:
        f.write("%d %.17g %.17g 0 0 0 0\n" % (i, vx, vy))
