#!/usr/bin/python3
"""Dynamic angle of repose of the drum's bed from its centre of mass: the free surface of a
bed in a drum is a chord, the bed's centre of mass lies on the radius perpendicular to it, so
the angle of the line from the drum's axis to the centre of mass against the vertical is the
surface's inclination. Steady state: the second half of the rotation; the spread is the standard
deviation of the angle over it. Writes results/angle.csv, results/summary.md (RANKS > 1, the
optional fifth argument: from output/<kind>_<RANKS>ranks into results/angle_<RANKS>ranks.csv,
results/summary_<RANKS>ranks.md)."""
import math, os, re, sys, time, subprocess
import numpy as np
here, omega, npart, trot = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
ranks = int(sys.argv[5]) if len(sys.argv) > 5 else 1
tag = f"_{ranks}ranks" if ranks > 1 else ""
launch = f"RANKS={ranks} " if ranks > 1 else ""
os.makedirs(os.path.join(here, "results"), exist_ok=True)
rows = []
for kind in ("sphere", "polyhedron"):
    d = np.loadtxt(os.path.join(here, "output", kind + tag, "com.txt"), skiprows=1)
    t, x, z = d[:, 0], d[:, 1], d[:, 2]
    a = np.degrees(np.arctan2(np.abs(x), -z))
    s = t >= t[0] + 0.5 * (t[-1] - t[0])
    secs = open(os.path.join(here, "output", kind + tag, "seconds.txt")).read().split()[-1]
    screen = open(os.path.join(here, "output", kind + tag, "screen.txt")).read()
    rows_ = re.findall(r"^\s*\d+\s+(\d+)\s+\S+\s+\S+\s+\S+\s*$", screen, re.M)  # thermo: step atoms ...
    grains = int(rows_[-1])
    rows.append((kind, a[s].mean(), a[s].std(), int(secs), grains))
with open(os.path.join(here, "results", f"angle{tag}.csv"), "w") as f:
    f.write("grains,inserted,dynamic_angle_deg,std_deg,wall_seconds\n")
    for r in rows:
        f.write(f"{r[0]},{r[4]},{r[1]:.2f},{r[2]:.2f},{r[3]}\n")
commit = subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
ok = rows[1][1] > rows[0][1] + rows[0][2] + rows[1][2]
with open(os.path.join(here, "results", f"summary{tag}.md"), "w") as f:
    f.write(f"date {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; commit {commit}; machine {os.uname().nodename}; "
            f"command: {launch}bash cases/rotating-drum/run.sh ({npart} grains asked of insert/pack, {trot} s of rotation at {omega} rad/s)\n\n")
    f.write("| grains | inserted | dynamic angle of repose [deg] | std over the steady half [deg] | wall time [s] |\n|---|---|---|---|---|\n")
    for r in rows:
        f.write(f"| {r[0]} | {r[4]} | {r[1]:.1f} | {r[2]:.1f} | {r[3]} |\n")
    f.write(f"\npolyhedra steeper than spheres by more than the two spreads: {'yes' if ok else 'NO'}\n")
print(open(os.path.join(here, "results", f"summary{tag}.md")).read())
