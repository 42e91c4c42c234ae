#!/usr/bin/env bash
# A mesh wall moved by fix move/mesh rotate: cases/rotating-drum's scene, small (15 spheres or 15
# polyhedra, 0.2 s
# of settling and 0.2 s at 3 rad/s), spheres (wall/hertz/mindlin) and polyhedra
# (wall/polyhedron), on 1 and 2 MPI ranks (the drum's triangles and the grains cross the rank
# boundary x = 0). Checks: the drum's friction drags the bed the way the wall moves at the
# bottom (-x for a rotation about +y; without the wall's velocity in the contact it would not
# move), no grain leaves the drum, and 1 and 2 ranks give the same motion of the bed (to
# 1e-6 m). About 2-4 min on the shared 2-core machine.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
case="$here/../../../cases/rotating-drum"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$case"/in.drum "$case"/*.styles "$case"/*.pictures .
printf '' > sphere.pictures; printf '' > polyhedron.pictures
sed -i 's/^dump mesh .*$//' in.drum
# grains on a lattice instead of insert/pack (whose random positions depend on the rank count)
/usr/bin/python3 - <<'PY'
s = open("in.drum").read()
i, j = s.index("variable rb equal"), s.index("variable xc equal")
size = """variable      dia equal ${L}*${BR}
set           group all diameter ${dia} density 2650
"""
open("in.many", "w").write(s[:i] + """lattice       sc 0.007 origin 0 0 0
region        fill block -0.016 0.016 -0.002 0.002 -0.03 -0.012 units box
create_atoms  1 region fill units box
""" + size + s[j:])
PY
/usr/bin/python3 "$case/make_drum_stl.py" drum.stl 0.05 0.02 64
for kind in sphere polyhedron; do
  input=in.many
  for np in 1 2; do
    mkdir -p "${kind}_$np"
    mpirun --allow-run-as-root --oversubscribe -np $np "$exe" -in $input -var KIND $kind -var NP 15 -var L 0.004 \
      -var OMEGA 3.0 -var TFILL 0.2 -var TROT 0.2 -var STL drum.stl -var OUT "${kind}_$np" -log none -echo none \
      > "${kind}_$np.out" 2>&1 || { echo "FAIL: $kind on $np ranks did not run"; tail -5 "${kind}_$np.out"; exit 1; }
  done
done
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import sys
import numpy as np
from checks import check, report
for kind in ("sphere", "polyhedron"):
    one = np.loadtxt(f"{kind}_1/com.txt", skiprows=1)
    two = np.loadtxt(f"{kind}_2/com.txt", skiprows=1)
    x = one[:, 1]
    check(x[-1] < x[0] - 1e-3, f"{kind}: the rotating drum drags the bed to -x ({x[0]*1000:.2f} -> {x[-1]*1000:.2f} mm)")
    r = np.hypot(one[:, 1], one[:, 2]).max()
    check(r < 0.05, f"{kind}: the bed's centre stays inside the drum (|com| <= {r*1000:.1f} mm < 50)")
    dev = np.abs(one[:, 1:3] - two[:, 1:3]).max() if one.shape == two.shape else float("inf")
    check(dev < 1e-6, f"{kind}: 1 and 2 MPI ranks give the same motion of the bed (max |diff| {dev:.1e} m < 1e-6)")
    lost = [l for l in open(f"{kind}_1.out").read().splitlines() if "Lost atoms" in l]
    check(not lost, f"{kind}: no atom lost")
report("mesh_wall_rotating")
PY
