#!/usr/bin/env bash
# Energy of elastic polyhedra bouncing on the filter plate as an STL mesh (the rim crossings of
# fix wall/polyhedron mesh, docs/fix_wall_polyhedron.md) against a flat STL sheet and the
# primitive plane, which are potential forces (corner springs): how much energy the plate's rims
# add or take. Writes results/plate_energy.md and the three energy series.
#   bash validation/mesh-walls/plate_energy/run.sh [LIGGGHTS_IDEM]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
setup_only=0; [[ "${1:-}" == --setup-only ]] && { setup_only=1; shift; }  # cost.sh: the inputs only
exe="${1:-${LIGGGHTS_IDEM:-liggghts-idem}}"
res="$here/results"; mkdir -p "$res"
if [[ -n "${IDEM_PLATE_WORK:-}" ]]; then work="$IDEM_PLATE_WORK"; else work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT; fi
stl="$here/../../../cases/suffusion/dem/filter_plate_stl.py"
/usr/bin/python3 "$stl" 0.002 0.001 0.0195 "$work/plate.stl"
# the flat sheet: the same square, no holes (a plate whose holes are closed: opening -> 0)
/usr/bin/python3 - "$(dirname "$stl")" "$work/flat.stl" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from filter_plate_stl import write_stl
h = 0.0195
write_stl((((-h, -h), (h, -h), (h, h)), ((-h, -h), (h, h), (-h, h))), sys.argv[2], "flat")
PY
# 64 grains on a 4 mm grid, each moved off it at random (seed 3) by up to 1 mm (2 mm apart at
# least: no pair touches at the start), 2 mm up
/usr/bin/python3 - "$work/grains.lmp" <<'PY'
import random, sys
random.seed(3)
with open(sys.argv[1], "w") as f:
    for i in range(8):
        for j in range(8):
            x = -0.014 + 0.004 * i + random.uniform(-0.001, 0.001)
            y = -0.014 + 0.004 * j + random.uniform(-0.001, 0.001)
            f.write(f"create_atoms 1 single {x:.6f} {y:.6f} 0.0028 units box\n")
PY
[[ "$setup_only" == 0 ]] || exit 0
for w in 1 2 3; do
  "$exe" -in "$here/in.energy" -log none -var WALL $w -var PLATESTL "$work/plate.stl" \
    -var FLATSTL "$work/flat.stl" -var GRAINS "$work/grains.lmp" -var DT 2e-7 -var STEPS 250000 \
    -var NPRINT 1000 -var ENERGY "$res/energy_wall$w.txt" > "$work/screen$w" 2>&1 \
    || { tail "$work/screen$w"; echo "plate_energy: the run with WALL $w failed" >&2; exit 1; }
done
/usr/bin/python3 - "$res" "$(git -C "$here" rev-parse --short HEAD)" <<'PY'
import sys, os, datetime, platform
res, commit = sys.argv[1:3]
names = {1: "filter plate, STL mesh (2 mm holes, 1 mm bars)", 2: "flat STL sheet", 3: "primitive zplane"}
rows = []
for w in (1, 2, 3):
    d = [list(map(float, l.split())) for l in open(os.path.join(res, f"energy_wall{w}.txt")) if l[0].isdigit()]
    e0 = d[0][4]
    fall = d[0][3] * 0.002 / 0.0028  # m g h: m g z0 over the 2 mm of z0 = 2.8 mm the grains fall
    # E has no elastic part only while no grain touches a wall (wall force 0; pairs are rare here)
    free = [r for r in d if r[6] == 0.0]
    dev = [(r[4] - e0) / fall for r in free]
    rows.append((names[w], len(d), len(free), max(dev), min(dev), dev[-1], int(d[-1][5])))
stamp = "%s, commit %s, %s" % (datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"), commit, platform.node())
out = ["# Energy of elastic polyhedra on the filter plate (validation/mesh-walls/plate_energy/run.sh)", "",
       stamp, "", "64 grains (25 corners, AR 1, L = 1.2 mm; e = 1, mu = 0), dropped 2 mm under gravity, 0.05 s",
       "(DEM step 2e-7 s); total energy E = translational + rotational kinetic + m g z, against its start,",
       "over m g (2 mm) of the grains (the energy their fall brings to the wall), at the samples when no",
       "grain touches a wall (E then has no elastic part; the grains are 2 mm apart or more at the start).", "",
       "| wall | samples | without wall contact | max (E - E0) / m g h | min | the last of them | grains that passed |",
       "|---|---:|---:|---:|---:|---:|---:|"]
for r in rows:
    out.append("| %s | %d | %d | %+.2e | %+.2e | %+.2e | %d |" % r)
open(os.path.join(res, "plate_energy.md"), "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
