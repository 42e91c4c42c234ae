#!/usr/bin/env bash
# Extreme polyhedra (aspect ratio 0.2 and 5, 4 and 200 corners, a box sliver) dropped at 5 m/s
# onto a floor, spinning, beside a fine grain (1:15 by bounding size) hitting a coarse one; e = 1,
# mu = 0, so no energy may be created. Checks: no NaN, total energy (kinetic + rotational;
# no gravity) never above the start beyond the integrator's error, no vertex through the floor
# by more than the Hertz overlap of a bound on the force, the fine grain bounces off the coarse

set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
shapes=(
  "ar0.2|random corners 25 aspectratio 0.2 seed 5"
  "ar5|random corners 25 aspectratio 5.0 seed 5"
  "corners4|random corners 4 aspectratio 1.0 seed 5"
  "corners200|random corners 200 aspectratio 1.0 seed 5"
  "sliver|box 1 8 8"
)
for entry in "${shapes[@]}"; do
  name="${entry%%|*}"; spec="${entry#*|}"
  "$exe" -in "$here/in.drop" -var SHAPE "$spec" -var V 5.0 -var DET fast -var OUT "$name" -log none \
      > "$name.out" 2>&1 || { tail "$name.out"; echo "FAIL: $name did not run"; exit 1; }
done
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - "${shapes[@]}" <<'PY'
import glob, math, sys
from checks import check, report
for entry in sys.argv[1:]:
    name = entry.split("|")[0]
    rows = []
    for l in open(name + ".out"):
        f = l.split()
        try:
            if len(f) == 3: rows.append([float(x) for x in f])
        except ValueError:
            pass
    energies = [r[1] + r[2] for r in rows]
    finite = all(math.isfinite(e) for e in energies)
    check(finite and len(rows) > 5, f"{name}: finite energies over {len(rows)} outputs")
    if not finite: continue
    e0 = energies[0]; emax = max(energies)
    check(emax <= e0 * (1 + 1e-3), f"{name}: energy never above the start: max/start = {emax/e0:.6f} (limit 1 + 1e-3)")
    check(energies[-1] >= e0 * (1 - 1e-3), f"{name}: elastic impacts keep the energy: end/start = {energies[-1]/e0:.6f} (limit 1 - 1e-3)")
    # Bound on any corner's depth below the floor: all kinetic energy E0 stored in the corner
    # springs, sum 2/5 K d_k^{5/2} <= E0, so every d_k <= (5 E0 / (2 K))^{2/5} with
    # K = 4/3 E* sqrt(L/2), E* = E/(2 (1 - nu^2)) (same material as the floor).
    ratio = next(float(l.split()[-1]) for l in open(name + ".out") if "template 0" in l)
    L = 0.02 / ratio
    K = 4 / 3 * (1e8 / (2 * (1 - 0.3**2))) * math.sqrt(L / 2)
    bound = (5 * e0 / (2 * K)) ** 0.4
    zmin = 1.0
    for vtk in glob.glob(name + "_*.vtk"):
        lines = open(vtk).read().split("\n")
        i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
        zmin = min(zmin, min(float(lines[i + 1 + k].split()[2]) for k in range(int(lines[i].split()[1]))))
    check(zmin > -bound, f"{name}: lowest vertex ever written at z = {zmin:.2e} m (energy bound -{bound:.2e}: no tunnelling)")
    # the fine grain (id 3) must have bounced off the coarse one (id 2): moving up at the end
    dump = open(name).read().split("ITEM: TIMESTEP")[-1].split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    atoms = {int(l.split()[0]): list(map(float, l.split()[1:])) for l in dump}
    check(atoms[3][5] > 0 and atoms[3][2] > atoms[2][2], f"{name}: the fine grain bounced off the coarse one (vz = {atoms[3][5]:+.3f} m/s, above it)")
report("polyhedron_extremes")
PY
