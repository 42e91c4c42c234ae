#!/usr/bin/env bash
# Mesh walls moved by fix move/mesh: a particle meets an STL plane translating with
# V = (0.1, 0.05, -0.2) m/s (no gravity, mu = 0, e = 0.5, restitutionMapping exact). In the
# mesh frame the normal relative velocity must come back reversed times e and the tangential one
# unchanged: a sphere on a plane tilted by 30 deg with wall/hertz/mindlin (1 and 2 MPI ranks) and
# with wall/polyhedron (spheres among polyhedra), a cube falling face-first on a flat moving mesh
# with wall/polyhedron (1 and 2 ranks) rebounds as on the primitive plane moving with V
# (`velocity`). About 50 s on the shared 2-core machine.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here"/*.styles .
/usr/bin/python3 "$here/../mesh_wall_incline/make_stl.py" tilt.stl -0.05 0.05 -0.05 0.05 4 4 30
/usr/bin/python3 "$here/../mesh_wall_incline/make_stl.py" flat.stl -0.05 0.05 -0.05 0.05 4 4 0
run() {  # tag ranks wall shape stl
  mpirun --allow-run-as-root --oversubscribe -np "$2" "$exe" -in "$here/in.bounce" -var WALL "$3" -var SHAPE "$4" \
    -var STL "$5" -var E 0.5 -var VX 0.1 -var VY 0.05 -var VZ -0.2 -log none -echo none > "$1.out" 2>&1 \
    || { echo "FAIL: $1 did not run"; tail -5 "$1.out"; exit 1; }
}
run sphere1 1 hertz/mindlin sphere tilt.stl
run sphere2 2 hertz/mindlin sphere tilt.stl
run spherep 1 polyhedron mixed tilt.stl
run cube1 1 polyhedron cube flat.stl
run cube2 2 polyhedron cube flat.stl
# the same cube on the primitive plane moving with the same velocity
sed -e 's/^fix mesh .*$//' -e 's/^fix mv .*$//' \
    -e 's/^fix wall .*$/fix wall all wall\/${WALL} zplane 0.0 velocity ${VX} ${VY} ${VZ} restitutionMapping exact/' \
    "$here/in.bounce" > in.plane
mpirun --allow-run-as-root --oversubscribe -np 1 "$exe" -in in.plane -var WALL polyhedron -var SHAPE cube -var E 0.5 \
  -var VX 0.1 -var VY 0.05 -var VZ -0.2 -log none -echo none > cubeplane.out 2>&1 || { echo "FAIL: cubeplane"; exit 1; }
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import math, sys
import numpy as np
from checks import check, report
def velocities(tag):
    got = {}
    for line in open(tag + ".out"):
        w = line.split()
        if w and w[0] in ("BEFORE", "AFTER"):
            got[w[0]] = np.array([float(x) for x in w[1:4]])
    return got["BEFORE"], got["AFTER"]
V = np.array([0.1, 0.05, -0.2])
e = 0.5
for tag, tilt in (("sphere1", 30), ("sphere2", 30), ("spherep", 30)):
    n = np.array([math.sin(math.radians(tilt)), 0.0, math.cos(math.radians(tilt))])
    b, a = velocities(tag)
    ub, ua = b - V, a - V  # in the mesh frame
    ratio = -ua.dot(n) / ub.dot(n)
    tb, ta = ub - ub.dot(n) * n, ua - ua.dot(n) * n
    check(abs(ratio / e - 1) < 1e-3, f"{tag}: normal rebound in the mesh frame {ratio:.6f} vs e = {e} (within 0.1%)")
    dt = np.abs(ta - tb).max() / np.abs(ub).max()
    check(dt < 1e-6, f"{tag}: tangential velocity in the mesh frame kept (mu = 0): change {dt:.1e} < 1e-6")
    # without the wall's velocity in the contact the rebound would be that of a fixed wall
    fixed = -a.dot(n) / b.dot(n)
    check(abs(fixed / e - 1) > 0.05, f"{tag}: the ground-frame ratio {fixed:.4f} differs from e (the mesh's velocity is in the contact)")
# a face-first cube: its four corner springs (docs/fix_wall_polyhedron.md) do not give e exactly
# (the law sees s = 4^(2/3) d); the mesh must give what the primitive plane moving with V gives
b, a = velocities("cube1")
_, p = velocities("cubeplane")
dev = np.abs(a - p).max() / np.abs(b - V).max()
check(dev < 1e-9, f"cube1: face-first rebound on the moving flat mesh {a} = on the moving primitive plane {p} (rel. {dev:.1e} < 1e-9)")
n = np.array([0.0, 0.0, 1.0])
ratio = -(a - V).dot(n) / (b - V).dot(n)
print(f"     (cube face-first: normal rebound in the mesh frame {ratio:.4f} with e = {e})")
for one, two in (("sphere1", "sphere2"), ("cube1", "cube2")):
    same = np.array_equal(velocities(one)[1], velocities(two)[1])
    check(same, f"{one} / {two}: 1 and 2 MPI ranks give the same rebound velocity")
report("mesh_wall_moving")
PY
