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
"$exe" -in "$here/in.motion" -var OUT one.dump -var VTK one -log none > one.out 2>&1 || { tail one.out; exit 1; }
mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" -in "$here/in.motion" -var OUT two.dump -var VTK two -log none > two.out 2>&1 || { tail two.out; exit 1; }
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
# per-atom output of fix polyhedron/shapes: template index per type (type 1 -> template 0,
# type 2 -> template 1) and equivalent diameter L = 2 r / (bounding/equivalent radius ratio).
ratios = [float(l.split()[-1]) for l in open("one.out") if "bounding/equivalent radius" in l]
types = {1: 1, 2: 2, 3: 1}
okPerAtom = all(int(float(a[11])) == types[int(a[0])] - 1 and
                abs(float(a[12]) * ratios[types[int(a[0])] - 1] / (2 * float(a[10])) - 1) < 1e-4
                for a in one)
print(f"{'ok  ' if okPerAtom else 'FAIL'} per-atom output f_shapes[1..2]: template and equivalent diameter of each particle")
fails += not okPerAtom
# t = 2 s of flight in a periodic box 0.2 m wide: |vx| t > 0.2 means every particle crossed
# the rank boundary (x = 0 with 2 ranks) at least once.
crossed = all(abs(float(a[4])) * 2.0 > 0.2 for a in one)
print(f"{'ok  ' if crossed else 'FAIL'} every particle crossed the rank boundary (|vx| t > box)")
fails += not crossed
# fix vtk/polyhedron: the box particle (id 2, box 1:2:3) must come out as a box of those edge
# ratios whose volume is that of its equivalent sphere, and 1 and 2 ranks must write the same file.
import itertools, math
def vtk(path):
    tok = open(path).read().split("\n")
    i = next(k for k, l in enumerate(tok) if l.startswith("POINTS"))
    n = int(tok[i].split()[1]); pts = [tuple(map(float, tok[i + 1 + k].split())) for k in range(n)]
    j = next(k for k, l in enumerate(tok) if l.startswith("POLYGONS"))
    m = int(tok[j].split()[1]); polys = [list(map(int, tok[j + 1 + k].split()[1:])) for k in range(m)]
    def cells(name):
        k = next(k for k, l in enumerate(tok) if l.startswith("SCALARS " + name))
        return [float(tok[k + 2 + c]) for c in range(m)]
    return pts, polys, cells("id"), cells("equivalentDiameter")
pts, polys, ids, diam = vtk("one_20000.vtk")
boxFaces = [p for p, i in zip(polys, ids) if i == 2]
corners = sorted({v for p in boxFaces for v in p})
edges = sorted({round(math.dist(pts[p[k]], pts[p[(k + 1) % 4]]), 12) for p in boxFaces for k in range(4)})
a, b, c = (edges + [float("nan")] * 3)[:3] if len(edges) == 3 else (float("nan"),) * 3
L = next(x for x, i in zip(diam, ids) if i == 2)
ok = (len(boxFaces) == 6 and all(len(p) == 4 for p in boxFaces) and len(corners) == 8
      and abs(b / a - 2) < 1e-6 and abs(c / a - 3) < 1e-6 and abs(a * b * c / (math.pi / 6 * L**3) - 1) < 1e-6)
print(f"{'ok  ' if ok else 'FAIL'} vtk: box particle written as 6 quads, edges {a:.5g}:{b:.5g}:{c:.5g}, volume/equivalent-sphere volume {a*b*c/(math.pi/6*L**3):.9f}")
fails += not ok
same = open("one_20000.vtk").read() == open("two_20000.vtk").read()
print(f"{'ok  ' if same else 'FAIL'} vtk: 1 and 2 ranks write identical files")
fails += not same
print(f"polyhedron_motion: {9 - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
