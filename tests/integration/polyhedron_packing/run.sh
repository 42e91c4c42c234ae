#!/usr/bin/env bash
# Polyhedra poured into a cylinder onto a floor (fix wall/polyhedron), then pressed by a
# servo-controlled top plate. Checks against independent expectations: nothing is lost; at
# rest the walls carry exactly the weight plus the servo load (force balance of the packing);
# the servo reaches its target force; no vertex of any grain is through a wall (from the VTK
# of the true shapes); 1 and 2 MPI ranks give the same packing (centre-of-mass height within
# 2 %: the runs differ by rounding in the force sums, which a granular pack amplifies).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
run() {  # run NAME NP DET
  local launch=()
  [[ "$2" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$2")
  "${launch[@]}" "$exe" -in "$here/in.packing" -var DET "$3" -var AR 1.5 -var OUT "$1" \
      -log none > "$1.out" 2>&1 || { tail "$1.out"; echo "FAIL: $1 did not run"; exit 1; }
}
run np1 1 fast
run np2 2 fast
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import glob, math, sys
from checks import check, report
res = {}
for name in ("np1", "np2"):
    line = next(l for l in open(name + ".out") if l.startswith("RESULT"))
    f = line.split()
    r = {f[k]: float(f[k + 1]) for k in range(1, len(f) - 1, 2)}
    res[name] = r
    W = r["weight"]
    check(r["n"] == 96, f"{name}: all 96 grains still in the domain")
    imbalance = (r["floor"] + r["cylinder"] + r["top"] + W) / (W + 2.0)
    check(abs(imbalance) < 0.01, f"{name}: walls carry weight + servo load: floor {r['floor']:.5f} + cylinder {r['cylinder']:.5f} + top {r['top']:.5f} = {r['floor']+r['cylinder']+r['top']:.5f} N vs -(W) = {-W:.5f} N (imbalance {imbalance:+.2%}, limit 1%)")
    check(abs(r["top"] / 2.0 - 1) < 0.01, f"{name}: servo top plate at {r['top']:.5f} N, target 2 N (limit 1%)")
    check(r["ke"] < 1e-6, f"{name}: at rest (kinetic energy {r['ke']:.2e} J)")
    vtk = sorted(glob.glob(name + "_*.vtk"))[-1]
    lines = open(vtk).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    pts = [tuple(map(float, lines[i + 1 + k].split())) for k in range(int(lines[i].split()[1]))]
    zmin = min(p[2] for p in pts); rmax = max(math.hypot(p[0], p[1]) for p in pts)
    # Bound: no contact carries more than the whole floor load, so no overlap exceeds the Hertz
    # overlap of that load on one contact: F = 4/3 E* sqrt(R*) s^1.5, E* = E/(1-nu^2) (same
    # material as the wall: 1/E* = 2 (1-nu^2)/E), R* = L/2 (eq. 10 against a wall).
    ratio = next(float(l.split()[-1]) for l in open(name + ".out") if "bounding/equivalent radius" in l)
    L = 0.008 / ratio
    Estar = 1e7 / (2 * (1 - 0.3**2))
    bound = (abs(r["floor"]) / (4 / 3 * Estar * math.sqrt(L / 2))) ** (2 / 3)
    check(zmin > -bound, f"{name}: lowest vertex at z = {zmin:.2e} m (floor at 0; Hertz bound -{bound:.2e})")
    boundCyl = (max(abs(r["cylinder"]), 1e-3) / (4 / 3 * Estar * math.sqrt(L / 2))) ** (2 / 3)
    check(rmax < 0.025 + max(bound, boundCyl), f"{name}: outermost vertex at r = {rmax:.5f} m (cylinder 0.025; bound +{max(bound, boundCyl):.1e})")
# compute pair/idem/local: the force network of the final state. Each contact point lies within
# the bounding spheres of both grains, |F_t| <= mu |F_n| (mu = 0.4, Coulomb), the normal and
# tangential forces are perpendicular, the types are the paper's six (Fig. 5c; 1..6), and 1 and
# 2 ranks list the same contacts once each. (Whether F_n points "away from the other centre" is
# no test for elongated grains: their contact normal can make more than 90 degrees with the
# line of centres.)
def contacts(name):
    txt = open(name + ".contacts").read().split("ITEM: ENTRIES")[-1].strip().splitlines()[1:]
    return [list(map(float, l.split())) for l in txt]
def grains(name):
    txt = open(name + ".atoms").read().split("ITEM: ATOMS")[-1].strip().splitlines()[1:]
    return {int(float(l.split()[0])): list(map(float, l.split()[1:])) for l in txt}
for name in ("np1", "np2"):
    net, g = contacts(name), grains(name)
    inside = pushes = coulomb = types = True
    for c in net:
        a, b = g[int(c[9])], g[int(c[10])]
        for grain in (a, b):
            inside &= math.dist(c[0:3], grain[1:4]) <= grain[0] * (1 + 1e-9)
        fn, ft = math.hypot(*c[3:6]), math.hypot(*c[6:9])
        pushes &= abs(sum(c[3 + k] * c[6 + k] for k in range(3))) <= 1e-9 * (fn * ft + 1e-300)
        coulomb &= math.hypot(*c[6:9]) <= 0.4 * math.hypot(*c[3:6]) * (1 + 1e-9)
        types &= 1 <= c[11] <= 6
    check(len(net) > 50, f"{name}: {len(net)} grain-grain contacts in the network")
    check(inside, f"{name}: every contact point inside both bounding spheres")
    check(pushes, f"{name}: normal and tangential forces perpendicular at every contact")
    check(coulomb, f"{name}: every tangential force within mu |F_n| (Coulomb)")
    check(types, f"{name}: contact types among the paper's six")
key = lambda net: sorted((int(c[9]), int(c[10])) for c in net)
check(key(contacts("np1")) == key(contacts("np2")), "1 and 2 ranks list the same contacts, each once")
dz = res["np2"]["zcm"] / res["np1"]["zcm"] - 1
check(abs(dz) < 0.02, f"1 vs 2 ranks: centre-of-mass height {res['np1']['zcm']:.5f} vs {res['np2']['zcm']:.5f} m ({dz:+.2%}, limit 2%)")
report("polyhedron_packing")
PY
