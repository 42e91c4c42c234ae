#!/usr/bin/python3
"""results/summary.md from results/grains.csv (analyse.py's rows). Usage: summary.py CSV DATE COMMIT MACHINE"""
import csv
import sys
from collections import OrderedDict

import numpy as np

rows = list(csv.DictReader(open(sys.argv[1])))
groups = OrderedDict()
for r in rows:
    groups.setdefault(r["run"], []).append(r)


def col(g, k):
    return np.array([float(r[k]) for r in g if r.get(k, "") != ""])


print("# Restitution of N-corner quasi-spheres against a plane (requested e = 0.3)\n")
print(f"Generated {sys.argv[2]} from commit {sys.argv[3]} on {sys.argv[4]} by "
      "`bash validation/restitution/run.sh` (12 grains per row, random orientations, 0.5 m/s, "
      "no gravity, E = 10 MPa, L = 5 mm, tsuji mapping, limitForce off). e_z = v_z,out / v_z,in of "
      "the centre; corners = most corners below the plane at one time; m_eff/m of the first "
      "corner along the normal; rotational share = rotational energy after / kinetic energy before; "
      "single-corner prediction e_z = (1 + e_H(eta sqrt(m/m_eff))) m_eff/m - 1, compared on the grains "
      "that touched with one corner only (README.md).\n")
print("| case | mu | dashpot | e_z mean ± sd | corners (mean, max) | single-corner grains | m_eff/m | rotational share | single-corner grains (mu = 0): e_z measured / predicted |")
print("|---|---:|---|---:|---:|---:|---:|---:|---:|")
for run, g in groups.items():
    kind, mu, dashpot = run.split("_")
    e = col(g, "e_z")
    line = f"| {kind} | {mu[2:]} | {dashpot if kind != 'sphere' else '–'} | {e.mean():.3f} ± {e.std():.3f} |"
    if kind == "sphere":
        print(line + " – | – | 1 | – | – |")
        continue
    c, meff, rot, pred = col(g, "corners"), col(g, "m_eff"), col(g, "rot_share"), col(g, "e_pred")
    single = (c == 1) & (col(g, "touches") == 1)
    # the prediction is frictionless: shown for mu = 0 only
    sp = (f"{e[single].mean():.3f} / {pred[single].mean():.3f}" if single.any() and mu == "mu0.0" else "–")
    print(line + f" {c.mean():.1f}, {int(c.max())} | {int(single.sum())} | {meff.mean():.3f} | {rot.mean():.3f} | {sp} |")
