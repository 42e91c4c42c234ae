#!/usr/bin/env bash
# fix wall/polyhedron mesh: a 20 x 10 x 5 mm box on a flat STL strip (12 x 3 squares of two
# triangles each, so the box rests on and slides across shared edges and diagonals), gravity
# tilted by theta as in validation/polyhedra's primitive-plane incline: below the friction angle
# (10 deg, mu = 0.3) it rests, above it (25 deg) it slides at a = g (sin - mu cos); the same run
# against the primitive `zplane 0` gives the same motion (the flat mesh is one wall, not two);
# 1 and 2 MPI ranks give the same motion. About 45 s on the shared 2-core machine.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 "$here/make_stl.py" strip.stl -0.05 0.25 -0.03 0.03 12 3
sed -e 's/^fix mesh .*$//' -e 's/^fix floor .*$/fix floor all wall\/polyhedron zplane 0.0/' "$here/in.incline" > in.plane
common=(-var MU 0.3 -var E 0.1 -var DT 2e-6 -var TEND 0.2 -var NPRINT 250 -var STL strip.stl -log none)
run() {  # ranks input tag theta
  mpirun --allow-run-as-root --oversubscribe -np "$1" "$exe" -in "$2" "${common[@]}" -var TH "$4" -var OUT "$3" > "$3.out" 2>&1 \
    || { echo "FAIL: $3 did not run"; tail -5 "$3.out"; exit 1; }
}
for th in 10 25; do
  run 1 "$here/in.incline" mesh1_$th $th
  run 2 "$here/in.incline" mesh2_$th $th
  run 1 in.plane plane_$th $th
done
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import math, sys
import numpy as np
G, mu, tset = 9.81, 0.3, 0.05
from checks import check, report
def load(tag):
    return np.loadtxt(tag + ".motion", skiprows=1)
for th in (10, 25):
    m1, m2, p = load(f"mesh1_{th}"), load(f"mesh2_{th}"), load(f"plane_{th}")
    t, x, vx = m1[:, 0], m1[:, 1], m1[:, 2]
    s = t >= tset
    a = np.polyfit(t[s], vx[s], 1)[0]
    r = math.radians(th)
    if th < math.degrees(math.atan(mu)):
        dx = x[s][-1] - x[s][0]
        check(abs(dx) < 2e-5 and abs(a) <= 0.01 * G * math.sin(r),
              f"theta={th}: at rest on the mesh (dx={dx:.2e} m < 2e-5, a={a:.2e} < 1% g sin)")
        vz = m1[s, 4].std()
        check(vz < 1e-4, f"theta={th}: resting box is quiet (rms v_z {vz:.2e} m/s < 1e-4)")
    else:
        a_exp = G * (math.sin(r) - mu * math.cos(r))
        err = (a - a_exp) / a_exp
        check(abs(err) < 0.02, f"theta={th}: slides at a={a:.5f} vs g(sin - mu cos)={a_exp:.5f} ({err:+.2e}, within 2%)")
        crossed = x[-1] - x[0]
        check(crossed > 0.025, f"theta={th}: the box slid {crossed*1000:.1f} mm, across {int(crossed / 0.025) + 1}+ shared edges")
    dev = np.abs(m1[:, 1:5] - p[:, 1:5]).max()
    check(dev < 1e-9, f"theta={th}: flat mesh and primitive plane give the same motion (max |diff| of x, vx, z, vz {dev:.1e} < 1e-9)")
    dev = np.abs(m1[:, 1:7] - m2[:, 1:7]).max() / max(1e-30, np.abs(m1[:, 1:7]).max())
    check(dev < 1e-12, f"theta={th}: 1 and 2 MPI ranks give the same motion and wall force (rel. {dev:.1e} < 1e-12)")
    fz = m1[s, 6].mean()
    weight = 2650 * 1e-6 * G * math.cos(r)
    check(abs(-fz / weight - 1) < 1e-3, f"theta={th}: the mesh carries the weight's normal part (f_floor[3] = {-fz:.6g} N vs {weight:.6g} N)")
report("mesh_wall_incline")
PY
