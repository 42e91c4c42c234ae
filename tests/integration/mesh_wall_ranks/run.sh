#!/usr/bin/env bash
# Mesh walls on 1 and 2 MPI ranks: grains slide and roll 70 mm down an STL trough with a
# concave crease (tilted 15 deg, 320 triangles of 5 mm), from x > 0 to x < 0 where the two ranks
# meet, touching only the mesh (two facets at once in the crease). Nothing in a wall contact
# depends on the rank count (each grain's contacts are summed in the order of the triangles'
# global ids, the history moves with the grain, the side planes of ghost triangles are those of
# the owned ones), so 1 and 2 ranks must give the same final state to the last bit: 3 spheres
# (wall/hertz/mindlin) and a cube, a 25-corner polyhedron and a sphere (wall/polyhedron). The
# mesh is a fix mesh/surface/stress: its force (stock's stress module, fed by the wall) must be
# the wall's total force, on both rank counts. About 10 s.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here"/*.scene .
/usr/bin/python3 "$here/make_trough.py" trough.stl -0.1 0.1 0.02 40 4 35 15
for scene in spheres polyhedra; do
  for np in 1 2; do
    mpirun --allow-run-as-root --oversubscribe -np $np "$exe" -in "$here/in.trough" -var SCENE $scene -var NP $np \
      -var STL trough.stl -var OUT "${scene}_$np.txt" -log none -echo none > "${scene}_$np.out" 2>&1 \
      || { echo "FAIL: $scene on $np ranks did not run"; tail -5 "${scene}_$np.out"; exit 1; }
  done
done
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import math, sys
import numpy as np
from checks import check, report
c, s = math.cos(math.radians(15)), math.sin(math.radians(15))
start = {1: 0.05 * c, 2: 0.03 * c, 3: 0.01 * c}
for scene in ("spheres", "polyhedra"):
    one = np.loadtxt(f"{scene}_1.txt", skiprows=9)
    two = np.loadtxt(f"{scene}_2.txt", skiprows=9)
    for row in one:
        i, x, y, z = int(row[0]), row[1], row[2], row[3]
        check(start[i] > 0 > x, f"{scene}: grain {i} went from x = {start[i]*1000:.1f} to {x*1000:.1f} mm (across the ranks' boundary)")
        # in the trough: on the crease line, above it
        check(abs(y) < 0.002 and 0 < z - x * s / c < 0.006, f"{scene}: grain {i} stays in the crease (y = {y*1000:.2f} mm, {1000*(z - x*s/c):.2f} mm above it)")
    gaps = np.diff(np.sort(one[:, 1]))
    check(gaps.min() > 0.01, f"{scene}: the grains stay apart (least spacing {gaps.min()*1000:.1f} mm > 10 mm)")
    same = one.shape == two.shape and np.array_equal(one, two)
    dev = np.abs(one - two).max() if one.shape == two.shape else float("inf")
    check(same, f"{scene}: 1 and 2 MPI ranks give the same positions, velocities and spins to the bit (max |diff| {dev:.1e})")
    f = {n: np.array([float(x) for l in open(f"{scene}_{n}.out") if l.startswith("FORCES") for x in l.split()[1:]]) for n in (1, 2)}
    fmesh, fwall = f[1][:3], f[1][3:]
    check(np.abs(fmesh - fwall).max() <= 1e-12 * np.abs(fwall).max() and np.abs(fwall).max() > 0,
          f"{scene}: the mesh's force (fix mesh/surface/stress) {fmesh} N = the wall's total {fwall} N")
    check(np.array_equal(f[1], f[2]), f"{scene}: 1 and 2 MPI ranks give the same mesh force (the ghost triangles' shares summed on the owners)")
    log = open(f"{scene}_2.out").read()
    check("on 2 procs" in log and "Lost atoms" not in log, f"{scene}: the 2-rank run ran on 2 procs, no atom lost")
report("mesh_wall_ranks")
PY
