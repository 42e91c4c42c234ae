#!/usr/bin/python3
"""Turns the last frame of the settling dump (id type radius x y z vx vy vz omegax omegay omegaz)
into the data file every benchmark run starts from. Usage: dump2data.py DUMP OUT"""
import sys

blocks = open(sys.argv[1]).read().split("ITEM: TIMESTEP")
ls = blocks[-1].strip().split("\n")
n = int(ls[2])
box = [ls[4 + k].split() for k in range(3)]
atoms = [ls[8 + k].split() for k in range(n)]
with open(sys.argv[2], "w") as f:
    f.write("benchmark-spheres: settled packing of %d spheres (step %s)\n\n%d atoms\n1 atom types\n\n" % (n, ls[0], n))
    for (lo, hi), name in zip(box, "xyz"):
        f.write("%s %s %slo %shi\n" % (lo, hi, name, name))
    f.write("\nAtoms\n\n")
    for a in atoms:
        f.write("%s %s %.17g 2500 %s %s %s\n" % (a[0], a[1], 2 * float(a[2]), a[3], a[4], a[5]))
    f.write("\nVelocities\n\n")
    for a in atoms:
        f.write("%s %s %s %s %s %s %s\n" % (a[0], a[6], a[7], a[8], a[9], a[10], a[11]))
