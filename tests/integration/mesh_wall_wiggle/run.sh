#!/usr/bin/env bash
# fix move/mesh wiggle: a sphere meets an STL plane tilted by 30 deg that wiggles with amplitude
# A = (2, 1, 4) mm and period T = 0.1 s (no gravity, mu = 0, e = 0.5, restitutionMapping exact).
# The sphere is aimed so that the contact is centred on t = T, where the mesh's velocity is
# A w (w = 2 pi / T) and its acceleration zero: in the frame moving with the analytic wiggle
# velocity at the middle of the contact, the normal relative velocity must come back reversed
# times e and the tangential one unchanged. wall/hertz/mindlin on 1 and 2 MPI ranks (the sphere
# crosses the rank boundary x = 0 in flight, the mesh is split across it), and wall/polyhedron
# with a sphere among polyhedra (the flight in steps of 1e-5 s, the contact in steps of 1e-6 s).
# About 10 s.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here"/../mesh_wall_moving/*.styles .
/usr/bin/python3 "$here/../mesh_wall_incline/make_stl.py" tilt.stl -0.05 0.05 -0.05 0.05 8 8 30
# the start: the sphere reaches the plane (moving with A w near t = T) half a contact time
# before T, at the plane point 15 mm down the slope (x < 0), after crossing x = 0
read -r X0 Z0 VX VZ N1 N2 < <(/usr/bin/python3 - <<'PY'
import math
import numpy as np
T, A, r, u, w = 0.1, np.array([0.002, 0.001, 0.004]), 0.002, 0.5, -0.2
th = math.radians(30)
n, t = np.array([math.sin(th), 0, math.cos(th)]), np.array([math.cos(th), 0, -math.sin(th)])
Vn = (A * 2 * math.pi / T) @ n
tc = 6.0e-4  # contact time of the rebound (about; the check uses the measured one)
ts = T - tc / 2
# gap(ts) = 0: the centre's distance from the plane is r, the plane having moved by Vn (ts - T)
s0 = r + u * ts + Vn * (ts - T)
x = s0 * n + (-0.015 - w * ts) * t
v = -u * n + w * t
print(f"{x[0]:.12g} {x[2]:.12g} {v[0]:.12g} {v[2]:.12g} {round((T - 0.003) / 1e-5)} 6000")
PY
)
run() {  # tag ranks wall shape
  mpirun --allow-run-as-root --oversubscribe -np "$2" "$exe" -in "$here/in.wiggle" -var WALL "$3" -var SHAPE "$4" \
    -var STL tilt.stl -var E 0.5 -var AX 0.002 -var AY 0.001 -var AZ 0.004 -var T 0.1 -var NP "$2" \
    -var X0 "$X0" -var Z0 "$Z0" -var VX "$VX" -var VZ "$VZ" -var N1 "$N1" -var N2 "$N2" -var OUT "$1.txt" \
    -log none -echo none > "$1.out" 2>&1 || { echo "FAIL: $1 did not run"; tail -5 "$1.out"; exit 1; }
}
run sphere1 1 hertz/mindlin sphere
run sphere2 2 hertz/mindlin sphere
run spherep 1 polyhedron mixed
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import math, sys
import numpy as np
from checks import check, report
T, e = 0.1, 0.5
N1 = round((T - 0.003) / 1e-5)  # steps of 1e-5 s before the traced steps of 1e-6 s
time = lambda step: N1 * 1e-5 + (step - N1) * 1e-6
A, w = np.array([0.002, 0.001, 0.004]), 2 * math.pi / 0.1
th = math.radians(30)
n = np.array([math.sin(th), 0, math.cos(th)])
def trace(tag):
    d = np.array([[float(x) for x in l.split()] for l in open(tag + ".txt") if l[0] != "#"])
    touching = np.flatnonzero(np.abs(d[:, 4:7]).max(axis=1) > 0)
    first, last = touching[0], touching[-1]
    check(np.all(np.diff(touching) == 1), f"{tag}: one contact, steps {d[first, 0]:.0f}..{d[last, 0]:.0f}")
    # fix move/mesh wiggle gives the nodes A w cos(w t) (t: the sum of the steps' dt); the
    # middle of the contact
    mid = 0.5 * (time(d[first, 0]) + time(d[last, 0]))
    return d[first - 2, 1:4], d[last + 2, 1:4], A * w * math.cos(w * mid), mid
for tag in ("sphere1", "sphere2", "spherep"):
    b, a, V, mid = trace(tag)
    check(abs(mid - T) < 2e-4, f"{tag}: the contact is centred at t = {mid:.6f} s, within 0.2 ms of T (acceleration of the mesh ~0 there)")
    ub, ua = b - V, a - V  # in the frame moving with the mesh
    ratio = -ua.dot(n) / ub.dot(n)
    check(abs(ratio / e - 1) < 1e-3, f"{tag}: normal rebound in the wiggling mesh's frame {ratio:.6f} vs e = {e} (within 0.1%)")
    tb, ta = b - b.dot(n) * n, a - a.dot(n) * n
    dtan = np.abs(ta - tb).max() / np.abs(ub).max()
    check(dtan < 1e-6, f"{tag}: tangential velocity kept (mu = 0): change {dtan:.1e} < 1e-6")
    fixed = -a.dot(n) / b.dot(n)
    check(abs(fixed / e - 1) > 0.05, f"{tag}: the ground-frame ratio {fixed:.4f} differs from e (the wiggle velocity is in the contact)")
one, two = trace("sphere1")[1], trace("sphere2")[1]
check(np.array_equal(one, two), f"sphere1 / sphere2: 1 and 2 MPI ranks give the same rebound velocity ({np.abs(one - two).max():.1e})")
report("mesh_wall_wiggle")
PY
