#!/usr/bin/env bash
# pair polyhedron/hertz/mindlin on an off-centre, spinning collision of two polyhedra:
# linear momentum and total angular momentum (orbital + spin) are conserved by any pair force
# with Newton's third law and torques taken about the contact point; without damping and
# friction (e = 1, mu = 0) the kinetic energy is conserved too (FAST narrow phase); 1 and 2 MPI
# ranks give the same result.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
run() {  # run NAME NP DET E MU
  local launch=()
  [[ "$2" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$2")
  "${launch[@]}" "$exe" -in "$here/in.collision" -var DET "$3" -var E "$4" -var MU "$5" \
      -var OUT "$1.dump" -log none > "$1.out" 2>&1 || { tail "$1.out"; echo "FAIL: $1 did not run"; exit 1; }
}
run fast_elastic 1 fast 1.0 0.0
run fast_elastic_np2 2 fast 1.0 0.0
run fast_friction 1 fast 0.5 0.3
run exact_elastic 1 exact 1.0 0.0
run exact_friction 1 exact 0.5 0.3
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import sys
from checks import check, report
def thermo(name):
    rows = []
    for l in open(name + ".out"):
        f = l.split()
        try:
            if len(f) == 6: rows.append([float(x) for x in f])
        except ValueError:
            pass
    return rows
def dump(name):
    steps = open(name + ".dump").read().split("ITEM: TIMESTEP")[1:]
    out = []
    for s in steps:
        lines = s.split("ITEM: ATOMS")[1].strip().splitlines()[1:]
        out.append([[float(x) for x in l.split()] for l in lines])
    return out
def totals(name):
    th, dm = thermo(name), dump(name)
    res = []
    for row, atoms in zip(th, dm):
        p = [sum(a[1] * a[5 + k] for a in atoms) for k in range(3)]
        orb = [sum(a[1] * (a[2 + (k + 1) % 3] * a[5 + (k + 2) % 3] - a[2 + (k + 2) % 3] * a[5 + (k + 1) % 3]) for a in atoms) for k in range(3)]
        L = [orb[k] + row[3 + k] for k in range(3)]
        res.append((row[1] + row[2], p, L, atoms[0][1] * abs(atoms[0][5])))
    return res
for name in ("fast_elastic", "fast_friction", "exact_elastic", "exact_friction"):
    (e0, p0, L0, pscale), (e1, p1, L1, _) = totals(name)  # pscale: m |v| of body 1 at the start
    dp = max(abs(a - b) for a, b in zip(p0, p1)) / pscale
    Lscale = max(abs(x) for x in L0)
    dL = max(abs(a - b) for a, b in zip(L0, L1)) / Lscale
    check(dp < 1e-10, f"{name}: linear momentum change {dp:.1e} of m v (limit 1e-10)")
    check(dL < 1e-8, f"{name}: total angular momentum (orbital + spin) change {dL:.1e} (limit 1e-8)")
    if name == "fast_elastic":
        check(abs(e1 / e0 - 1) < 1e-4, f"{name}: kinetic energy {e0:.9g} -> {e1:.9g} (rel {e1/e0-1:+.1e}, limit 1e-4)")
        check(e1 / e0 < 1.0 + 1e-4, f"{name}: no energy created")
    elif name == "exact_elastic":
        print(f"note {name}: kinetic energy {e0:.9g} -> {e1:.9g} (rel {e1/e0-1:+.2e}; the volume-based normal/depth is not a potential force)")
    else:
        check(e1 < e0, f"{name}: damping and friction dissipate ({e0:.6g} -> {e1:.6g})")
# the collision really happened (velocities changed) and 1 and 2 ranks agree
a, b = dump("fast_elastic")[-1], dump("fast_elastic_np2")[-1]
check(abs(a[0][5] - 1.0) > 0.1, f"fast_elastic: the bodies collided (vx of body 1: 1.0 -> {a[0][5]:.4f})")
check(max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)) == 0.0, "fast_elastic: 1 and 2 MPI ranks give identical states")
report("polyhedron_collision")
PY
