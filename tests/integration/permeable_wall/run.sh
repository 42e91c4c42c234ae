#!/usr/bin/env bash
# fix wall/hertz/mindlin ... permeable OPENING: particles not larger than the opening pass, larger
# ones are stopped (on the plane: centre one radius above it, to the Hertz overlap); after
# `fix_modify ID permeable sealed` small ones are stopped too. With `bars WIDTH` (a plate with
# square holes, in.plate) on 1 and 2 ranks: a fine over a hole's middle passes, one over a bar is
# stopped on the plate, one whose centre is in a hole but within a radius of the rim is pushed
# by the rim towards the hole's middle and passes; a grain larger than the opening is stopped on
# the plane. The same plate as an STL mesh (cases/suffusion/dem/filter_plate_stl.py): its open
# share; spheres on it where the plane's plate puts them (the 4 mm one rests on a hole's rims);
# cubes of fix wall/polyhedron mesh on 1 and 2 ranks: one over a hole passes, one centred on a
# crossing of bars (no corner over the bars) rests on them, one overhanging a rim tips into the
# hole, a larger one rests on the bars. Bad input for bars gets its error; a polyhedral wall
# takes only bars 0.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
"$exe" -in "$here/in.sieve" -log none > out 2>&1 || { tail out; echo "FAIL: did not run"; exit 1; }
"$exe" -in "$here/in.plate" -log none > plate1 2>&1 || { tail plate1; echo "FAIL: in.plate did not run"; exit 1; }
mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" -in "$here/in.plate" -log none > plate2 2>&1 \
  || { tail plate2; echo "FAIL: in.plate did not run on 2 ranks"; exit 1; }
# the plate as an STL mesh (the suffusion case's generator): spheres under fix wall/hertz/mindlin
# mesh (a second implementation of the plate) and cubes under fix wall/polyhedron mesh
/usr/bin/python3 "$here/../../../cases/suffusion/dem/filter_plate_stl.py" 0.002 0.001 0.0185 plate.stl \
  || { echo "FAIL: filter_plate_stl.py did not write the mesh"; exit 1; }
"$exe" -in "$here/in.plate" -var MESH 1 -var PLATESTL plate.stl -log none > mesh1 2>&1 \
  || { tail mesh1; echo "FAIL: in.plate with the mesh did not run"; exit 1; }
"$exe" -in "$here/in.plate_poly" -var PLATESTL plate.stl -log none > poly1 2>&1 \
  || { tail poly1; echo "FAIL: in.plate_poly did not run"; exit 1; }
mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" -in "$here/in.plate_poly" -var PLATESTL plate.stl -log none > poly2 2>&1 \
  || { tail poly2; echo "FAIL: in.plate_poly did not run on 2 ranks"; exit 1; }
for c in 1 2 3 4 5; do "$exe" -in "$here/in.bad" -var CASE $c -log none > bad$c 2>&1; done
/usr/bin/python3 - "$here/../../../cases/suffusion/dem" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from filter_plate_stl import stl_area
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
# the mesh: its solid area over [-18.5, 18.5] mm^2 (from bar edge to bar edge: 12 x 12 holes)
open_share = 1.0 - stl_area("plate.stl") / 0.037 ** 2
checks.append((abs(open_share - (24.0 / 37.0) ** 2) < 1e-9,
               f"the STL plate's open share {open_share:.6f} = (12 x 2 mm / 37 mm)^2 = {(24 / 37) ** 2:.6f}"))
# spheres on the mesh: the analytic plate's positions; the 4 mm sphere over a hole rests on its
# four rims, its centre sqrt(r^2 - (a/2)^2) = sqrt(3) mm above the plate (less the overlaps)
m = plate("mesh1")
checks.append((max(abs(p - q) for p, q in zip(m[:5], a[:5])) < 1e-9,
               "spheres 1-3 on the STL plate (fix wall/hertz/mindlin mesh) where the plane's plate puts them (to 1e-9 m)"))
checks.append((abs(m[5] - 3 ** 0.5 * 1e-3) < 1e-5, f"4 mm sphere on the STL plate rests on the rims: z = {m[5]:.6f} m (sqrt(3) mm)"))
# cubes on the mesh (fix wall/polyhedron mesh), 1 and 2 ranks
for ranks, f in ((1, "poly1"), (2, "poly2")):
    z1, z2, z3, x3, x2, y2, z4 = plate(f)
    checks += [
        (z1 < -0.02, f"{ranks} rank(s): 1.4 mm cube over a hole's middle passed: z = {z1:.4f} m"),
        (abs(z2 - 0.0007) < 1e-5 and abs(x2 + 0.009) < 1e-6 and abs(y2) < 1e-6,
         f"{ranks} rank(s): 1.4 mm cube on a crossing of bars, its corners over the holes, rests on the bars: z = {z2:.6f} m (half side 0.0007 m), x, y = {x2:.6f}, {y2:.6f}"),
        (z3 < -0.02 and x3 > 0.0068 + 1e-4,
         f"{ranks} rank(s): 1.4 mm cube 0.3 mm inside a hole from its rim tipped into it and passed: z = {z3:.4f}, x 0.0068 -> {x3:.5f} m"),
        (abs(z4 - 0.0012) < 1e-5, f"{ranks} rank(s): 2.4 mm cube over a hole rests on the bars: z = {z4:.6f} m (half side 0.0012 m)"),
    ]
a, b = plate("poly1"), plate("poly2")
checks.append((max(abs(p - q) for p, q in zip(a, b)) < 1e-9, f"cubes: 1 and 2 ranks give the same positions (to 1e-9 m; largest difference {max(abs(p - q) for p, q in zip(a, b)):.1e} m)"))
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
