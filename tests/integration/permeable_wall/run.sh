#!/usr/bin/env bash
# fix wall/hertz/mindlin ... permeable OPENING: particles not larger than the opening pass, larger
# ones are stopped (on the plane: centre one radius above it, to the Hertz overlap); after
# `fix_modify ID permeable sealed` small ones are stopped too. With `bars WIDTH` (a plate with
# square holes, in.plate) on 1 and 2 ranks: a fine over a hole's middle passes, one over a bar is
# stopped on the plate, one whose centre is in a hole but within a radius of the rim is pushed
# by the rim towards the hole's middle and passes; a grain larger than the opening is stopped on
# the plane. Bad input for bars gets its error; a polyhedral wall takes only bars 0.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
"$exe" -in "$here/in.sieve" -log none > out 2>&1 || { tail out; echo "FAIL: did not run"; exit 1; }
"$exe" -in "$here/in.plate" -log none > plate1 2>&1 || { tail plate1; echo "FAIL: in.plate did not run"; exit 1; }
mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" -in "$here/in.plate" -log none > plate2 2>&1 \
  || { tail plate2; echo "FAIL: in.plate did not run on 2 ranks"; exit 1; }
for c in 1 2 3 4 5; do "$exe" -in "$here/in.bad" -var CASE $c -log none > bad$c 2>&1; done
/usr/bin/python3 - <<'PY'
import sys
open_ = next(l.split() for l in open("out") if l.startswith("OPEN"))
sealed = next(l.split() for l in open("out") if l.startswith("SEALED"))
zs, zl, z3 = float(open_[2]), float(open_[4]), float(sealed[2])
checks = [
    (zs < -0.02, f"1 mm sphere passed the 2 mm opening: z = {zs:.4f} m (fell through the plane)"),
    (abs(zl - 0.002) < 1e-4, f"4 mm sphere stopped on the plane: z = {zl:.6f} m (radius 0.002 m, less the overlap)"),
    (abs(z3 - 0.0005) < 1e-4, f"after sealing, a 1 mm sphere is stopped: z = {z3:.6f} m (radius 0.0005 m)"),
]
def plate(f):
    return [float(x) for x in next(l.split() for l in open(f, errors="replace") if l.startswith("PLATE"))[1:]]
for ranks, f in ((1, "plate1"), (2, "plate2")):
    z1, z2, z3, x3, y3, z4 = plate(f)
    checks += [
        (z1 < -0.02, f"{ranks} rank(s): 1 mm sphere over a hole's middle passed: z = {z1:.4f} m"),
        (abs(z2 - 0.0005) < 1e-5, f"{ranks} rank(s): 1 mm sphere over a bar stopped on the plate: z = {z2:.6f} m (radius 0.0005 m)"),
        (z3 < -0.02 and x3 > 0.0068 + 1e-4 and abs(y3 - 0.0045) < 1e-9,
         f"{ranks} rank(s): 1 mm sphere 0.3 mm from the rim passed, pushed along +x only (to the hole's middle): z = {z3:.4f}, x 0.0068 -> {x3:.5f}, y 0.0045 -> {y3:.6f} m"),
        (abs(z4 - 0.002) < 1e-5, f"{ranks} rank(s): 4 mm sphere over a hole stopped on the plane: z = {z4:.6f} m (radius 0.002 m)"),
    ]
a, b = plate("plate1"), plate("plate2")
checks.append((max(abs(p - q) for p, q in zip(a, b)) < 1e-9, "1 and 2 ranks give the same positions (to 1e-9 m)"))
expected = {1: "give permeable OPENING or permeable sealed too", 2: "bars WIDTH must be >= 0",
            3: "bars applies to planes only", 4: "applies to spheres only, fix wall/hertz/mindlin"}
for c, text in expected.items():
    out = open(f"bad{c}", errors="replace").read()
    checks.append((text in out and "ACCEPTED" not in out, f"bad input {c}: error '{text}'"))
out5 = open("bad5", errors="replace").read()
checks.append(("ACCEPTED" in out5 and "ERROR" not in out5, "wall/polyhedron accepts bars 0 (the ideal filter)"))
fails = 0
for ok, text in checks:
    print(("ok   " if ok else "FAIL ") + text); fails += not ok
print(f"permeable_wall: {len(checks) - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
