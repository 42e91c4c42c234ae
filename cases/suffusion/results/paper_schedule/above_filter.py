#!/usr/bin/env python3
"""The fines above the top filter, split into those in transit from the inlet and those held.

    /usr/bin/python3 above_filter.py RESULTS_DIR [--useep 0.02] [--out above_filter.csv]

RESULTS_DIR is a shape's stage-3 results folder of cases/suffusion/run.sh (particles_<step>.dump
every NCONTACTS steps, stage3.vars; of a run still going, stage2.vars and stage3_start.vars, and
--dt3 the stage-3 time step). A fine above the filter (z > zPlate) is *in transit* when it
still moves down faster than half the seepage velocity (the inlet's stream: it enters at USEEP and
has not met anything), else *held* (it has stopped on the skeleton's top or on other fines). For
the held ones: how many within 1 mm of the filter, between 1 and 3 mm, and the highest [mm]; and
per fines diameter, the share of the present fines of that diameter that are held.
"""
import argparse, glob, os, re, sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "analysis"))
from suffusion_io import equivalent_diameter, read_dump, read_vars  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("results")
ap.add_argument("--useep", type=float, default=0.02)
ap.add_argument("--out", default="above_filter.csv")
ap.add_argument("--dt3", type=float, help="stage 3's time step [s], for a run without stage3.vars yet")
a = ap.parse_args()
at = lambda name: os.path.join(a.results, name)
if os.path.exists(at("stage3.vars")):
    v = read_vars(at("stage3.vars"))
else:  # still running
    if a.dt3 is None:
        ap.error("no stage3.vars (the run is still going): give --dt3")
    v = {**read_vars(at("stage2.vars")), **read_vars(at("stage3_start.vars")), "DT3": a.dt3}
z0, s0, dt = v["zPlate"], int(v["S0"]), v["DT3"]

steps = sorted(s for s in (int(re.search(r"_(\d+)\.dump$", f).group(1)) for f in glob.glob(at("particles_*.dump")))
               if s >= s0)
last = read_dump(at(f"particles_{steps[-1]}.dump"))  # every fines size is present in it
diameters = sorted(set(np.round(equivalent_diameter(last)[last["type"] == 2] * 1e3, 3)))
with open(a.out, "w") as out:
    out.write(f"# above_filter.py {a.results} (zPlate {z0} m, S0 {s0}, DT3 {dt} s, in transit: vz < -{a.useep / 2} m/s)\n")
    out.write("t,above_top_filter,in_transit,held,held_below_1mm,held_1_to_3mm,held_above_3mm,held_highest_mm,"
              + ",".join(f"held_share_d{d:g}mm" for d in diameters) + "\n")
    for step in steps:
        p = last if step == steps[-1] else read_dump(at(f"particles_{step}.dump"))
        above = (p["type"] == 2) & (p["z"] > z0)
        transit = above & (p["vz"] < -0.5 * a.useep)
        held = above & ~transit
        h = (p["z"][held] - z0) * 1e3
        out.write(f"{(step - s0) * dt:.3f},{above.sum()},{transit.sum()},{held.sum()},{(h < 1).sum()},"
                  f"{((h >= 1) & (h < 3)).sum()},{(h >= 3).sum()},{h.max() if h.size else 0:.2f}")
        d = np.round(equivalent_diameter(p) * 1e3, 3)
        for dk in diameters:
            present = (p["type"] == 2) & (d == dk)
            out.write(f",{held[present].sum() / present.sum() if present.sum() else 0:.4f}")
        out.write("\n")
print(f"above_filter: {a.out}")
