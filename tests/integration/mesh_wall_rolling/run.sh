#!/usr/bin/env bash
# A sphere rolling across a flat STL mesh (squares of 5 mm, split into two triangles: the
# sphere, d = 4 mm, crosses shared edges and diagonals, and the x = 0 boundary of 2 ranks) must
# move as on the primitive plane, to the bit: one face contact at a time, whose tangential
# history moves on with it from triangle to triangle (a fresh record under the next triangle
# would restart the Mindlin spring at every edge). wall/hertz/mindlin on 1 and 2 MPI ranks
# against zplane. About 5 s.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 "$here/../mesh_wall_incline/make_stl.py" floor.stl -0.03 0.05 -0.03 0.03 16 12
sed -e 's/^fix mesh .*$//' -e 's/^fix floor .*$/fix floor all wall\/hertz\/mindlin zplane 0.0/' "$here/in.roll" > in.plane
run() {  # tag ranks input
  mpirun --allow-run-as-root --oversubscribe -np "$2" "$exe" -in "$3" -var STL floor.stl -var NP "$2" -var OUT "$1.txt" \
    -log none -echo none > "$1.out" 2>&1 || { echo "FAIL: $1 did not run"; tail -5 "$1.out"; exit 1; }
}
run mesh1 1 "$here/in.roll"
run mesh2 2 "$here/in.roll"
run plane 1 in.plane
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import sys
import numpy as np
from checks import check, report
state = {tag: np.loadtxt(f"{tag}.txt", skiprows=9) for tag in ("mesh1", "mesh2", "plane")}
x0, x1 = -0.004, state["plane"][1]
check(x1 > 0.004 and x1 - x0 > 0.01, f"the sphere crossed {1000*(x1 - x0):.1f} mm of the floor, over x = 0 and two lines of triangles")
v, w = state["plane"][4:6], state["plane"][7:9]
check(abs(np.hypot(*v) - 0.002 * np.hypot(*w)) < 1e-3 * np.hypot(*v), f"it rolls at the end: |v| = {np.hypot(*v):.5f} m/s, r |omega| = {0.002*np.hypot(*w):.5f} m/s")
for tag in ("mesh1", "mesh2"):
    dev = np.abs(state[tag] - state["plane"]).max()
    check(np.array_equal(state[tag], state["plane"]), f"{tag}: the same state as on the primitive plane, to the bit (max |diff| {dev:.1e})")
report("mesh_wall_rolling")
PY
