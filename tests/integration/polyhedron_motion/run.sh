#!/usr/bin/env bash
# fix polyhedron/shapes + fix nve/polyhedron: torque-free motion keeps the rotational energy
# (NO_SQUISH: bounded error, no drift) and the angular momentum, and 1 and 2 MPI ranks give the
# same states bit for bit (the particles cross the rank boundary; their shape, size,
# orientation and angular momentum must migrate with them).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
"$exe" -in "$here/in.motion" -var OUT one.dump -log none > one.out 2>&1 || { tail one.out; exit 1; }
mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" -in "$here/in.motion" -var OUT two.dump -log none > two.out 2>&1 || { tail two.out; exit 1; }
/usr/bin/python3 - <<'PY'
import sys
fails = 0
def energy(f):
    for line in open(f):
        if line.startswith("ENERGY"):
            return [float(x) for x in line.split()[1:]]
for f in ("one.out", "two.out"):
    e0, e1 = energy(f)
    rel = abs(e1 / e0 - 1)
    ok = rel < 1e-6
    print(f"{'ok  ' if ok else 'FAIL'} {f}: rotational energy {e0:.12g} -> {e1:.12g} (rel {rel:.1e}, limit 1e-6)")
    fails += not ok
# angular momentum: thermo columns 3-5 at first and last thermo line
def thermo(f):
    def numeric(fields):
        try:
            [float(x) for x in fields]
            return len(fields) == 5
        except ValueError:
            return False
    rows = [l.split() for l in open(f) if numeric(l.split())]
    return [float(x) for x in rows[0][2:5]], [float(x) for x in rows[-1][2:5]]
for f in ("one.out", "two.out"):
    a, b = thermo(f)
    err = max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
    ok = err < 1e-12
    print(f"{'ok  ' if ok else 'FAIL'} {f}: angular momentum kept to {err:.1e} (limit 1e-12)")
    fails += not ok
def atoms(f):
    lines = open(f).read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return [l.split() for l in lines]
one, two = atoms("one.dump"), atoms("two.dump")
same = one == two and len(one) == 3
print(f"{'ok  ' if same else 'FAIL'} 1 rank and 2 ranks give identical positions, velocities, angular velocities")
if not same:
    for a, b in zip(one, two):
        print("  1:", " ".join(a)); print("  2:", " ".join(b))
fails += not same
# t = 2 s of flight in a periodic box 0.2 m wide: |vx| t > 0.2 means every particle crossed
# the rank boundary (x = 0 with 2 ranks) at least once.
crossed = all(abs(float(a[4])) * 2.0 > 0.2 for a in one)
print(f"{'ok  ' if crossed else 'FAIL'} every particle crossed the rank boundary (|vx| t > box)")
fails += not crossed
print(f"polyhedron_motion: {6 - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
