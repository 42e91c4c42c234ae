#!/usr/bin/python3
"""Mass discharge rate of the STL hopper (in.hopper) for spheres and polyhedra, and Beverloo's
correlation for the spheres: W = C rho_b sqrt(g) (D - k d)^(5/2), C = 0.58, k = 1.5 (Beverloo,
Leniger & van de Velde 1961; flat-bottomed bins), rho_b = 0.6 rho_s. The rate is the slope of
the mass left in the hopper between 85 % and 15 % of the initial mass (steady discharge).
  discharge.py WORKDIR D d [RANKS]  -> writes results/hopper.md (hopper_Nranks.md) next to this script"""
import math, os, subprocess, sys, time
import numpy as np
work, D, d = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
ranks = int(sys.argv[4]) if len(sys.argv) > 4 else 1
suffix = "" if ranks == 1 else f"_{ranks}ranks"
here = os.path.dirname(os.path.abspath(__file__))
rate = {}
for kind in ("sphere", "polyhedron"):
    t, m = np.loadtxt(os.path.join(work, kind + ".mass"), skiprows=1, unpack=True)
    s = (m < 0.85 * m[0]) & (m > 0.15 * m[0])
    rate[kind] = -np.polyfit(t[s], m[s], 1)[0]
beverloo = 0.58 * 0.6 * 2650 * math.sqrt(9.81) * (D - 1.5 * d) ** 2.5
lines = [f"spheres: {rate['sphere']:.4f} kg/s; Beverloo (C 0.58, k 1.5, rho_b 0.6 rho_s): {beverloo:.4f} kg/s "
         f"(ratio {rate['sphere'] / beverloo:.2f}; a 60 deg cone discharges faster than Beverloo's flat bin)",
         f"polyhedra: {rate['polyhedron']:.4f} kg/s = {rate['polyhedron'] / rate['sphere']:.2f} x the spheres' rate",
         f"polyhedra discharge slower than spheres: {'yes' if rate['polyhedron'] < rate['sphere'] else 'NO'}"]
commit = subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
os.makedirs(os.path.join(here, "..", "results"), exist_ok=True)
with open(os.path.join(here, "..", "results", f"hopper{suffix}.md"), "w") as f:
    f.write(f"# Hopper discharge (issue 20, item 2)\n\ndate {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; "
            f"commit {commit}; machine {os.uname().nodename}; command: RANKS={ranks} bash validation/mesh-walls/hopper/run.sh\n\n"
            + "\n".join("    " + l for l in lines) + "\n")
print("\n".join(lines))
