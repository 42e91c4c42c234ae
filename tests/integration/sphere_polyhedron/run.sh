#!/usr/bin/env bash
# Sphere-polyhedron contacts of pair polyhedron/hertz/mindlin (a sphere type, without a shape,
# against a polyhedral type), on 1 and 2 MPI ranks (the cube straddles the ranks' boundary).
# in.bounce: spheres hit a fixed cube at 1 m/s, e = 1, mu = 0, no gravity. Independent
# expectations: the face hit rebounds straight back at the impact speed after the Hertz
# contact time of a sphere on a plane, t_c = 2.9432 s_max / v0 with s_max = (5 m v0^2 / (4 k))^(2/5),
# k = 4/3 E* sqrt(R*), R* by eq. 10 from the diameters (the cube's equivalent one); the edge and
# corner hits feel a central force about the edge line / the corner point, so speed and the
# angular momentum about that line / point are kept (velocity Verlet keeps the latter exactly
# for a central force; the speed to its O(dt^2) energy error, limit 1e-4).
# in.rest: a sphere dropped onto a cube resting on the floor comes to rest on it: floor force
# = total weight, the sphere sits r - s above the cube's top face, s the Hertz overlap of its
# weight, the contact is vertex-face (the paper's type 3) at the face's centre, and 1 and
# 2 ranks give the same state to rounding.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
run() {  # run INPUT NAME NP
  local launch=()
  [[ "$3" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$3")
  "${launch[@]}" "$exe" -in "$here/$1" -var OUT "$2" -log none > "$2.out" 2>&1 \
    || { tail "$2.out"; echo "FAIL: $2 did not run"; exit 1; }
}
run in.bounce bounce1 1
run in.bounce bounce2 2
run in.rest rest1 1
run in.rest rest2 2
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import math, sys
from checks import check, report
E, nu, rho, g = 1e7, 0.3, 2650.0, 9.81
Estar = 1 / (2 * (1 - nu**2) / E)                       # eq. 8, same material
r, edge = 0.002, 0.010
Lc = edge * (6 / math.pi) ** (1 / 3)                     # the cube's equivalent diameter
Rstar = (2 * r) * Lc / (2 * (2 * r + Lc))                # eq. 10
ms = rho * 4 / 3 * math.pi * r**3
k = 4 / 3 * Estar * math.sqrt(Rstar)
def frames(name):
    out, step, rows, n = {}, None, None, 0
    lines = open(name + ".dump").read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1]); n = int(lines[i + 3])
            rows = {}
            for l in lines[i + 9:i + 9 + n]:
                f = l.split(); rows[int(f[0])] = [float(x) for x in f[1:]]
            out[step] = rows; i += 9 + n
        else:
            i += 1
    return out
dt, v0 = 1e-6, 1.0
# integral of (1 - x^(5/2))^(-1/2) over [0, 1] = 1.4716..., by the substitution x = 1 - u^2
N = 200000
I = sum(2 * u / math.sqrt(1 - (1 - u * u) ** 2.5) * (1 / N) for u in ((k + 0.5) / N for k in range(N)))
smax = (5 * ms * v0**2 / (4 * k)) ** 0.4
tc = 2 * I * smax / v0
for name in ("bounce1", "bounce2"):
    fr = frames(name)
    steps = sorted(fr)
    first, last = fr[steps[0]], fr[steps[-1]]
    # face (atom 2): contact while fz != 0
    touching = [s for s in steps if fr[s][2][8] != 0.0]
    t = len(touching) * dt
    v = last[2][3:6]
    check(abs(t / tc - 1) < 0.01, f"{name}: face hit: contact time {t:.4e} s vs Hertz {tc:.4e} s ({t / tc - 1:+.2%}, limit 1 %: the step is {dt / tc:.2%} of it)")
    check(abs(math.hypot(*v) / v0 - 1) < 1e-4 and math.hypot(v[0], v[1]) < 1e-9 * v0,
          f"{name}: face hit: rebound ({v[0]:.2e}, {v[1]:.2e}, {v[2]:.9f}) m/s, speed ratio {math.hypot(*v) / v0 - 1:+.1e}")
    # edge (atom 3): the edge line x = 5 mm, z = 5 mm along y
    def Ledge(a):
        x, y, z, vx, vy, vz = a[0:6]
        return (x - 0.005) * vz - (z - 0.005) * vx
    # the contact's own effect: the frames just before and just after it (free flight adds
    # only the rounding of the position updates, N ulp(x) / b, ~1e-12 over the whole run)
    def around(i):
        on = [s for s in steps if fr[s][i][6:9] != [0.0, 0.0, 0.0]]
        return fr[steps[steps.index(on[0]) - 1]][i], fr[steps[steps.index(on[-1]) + 1]][i]
    a0, a1 = around(3)
    check(abs(math.hypot(*last[3][3:6]) / v0 - 1) < 1e-4, f"{name}: edge hit: speed after {math.hypot(*last[3][3:6]):.9f} m/s (before {v0})")
    check(abs(Ledge(a1) - Ledge(a0)) < 1e-12 * abs(Ledge(a0)) + 1e-16,
          f"{name}: edge hit: angular momentum about the edge {Ledge(a1):.15e} vs {Ledge(a0):.15e} per unit mass")
    a1 = last[3]
    deflect = math.degrees(math.atan2(a1[3], -a1[5]))
    check(a1[3] > 0.1 and abs(a1[4]) < 1e-9, f"{name}: edge hit: deflected in the edge's normal plane, by {deflect:.1f} deg, outwards (+x)")
    # corner (atom 4): central force about (5, 5, 5) mm
    def Lcorner(a):
        rr = [a[0] - 0.005, a[1] - 0.005, a[2] - 0.005]
        vv = a[3:6]
        return [rr[1] * vv[2] - rr[2] * vv[1], rr[2] * vv[0] - rr[0] * vv[2], rr[0] * vv[1] - rr[1] * vv[0]]
    b0, b1 = around(4)
    c0, c1 = Lcorner(b0), Lcorner(b1)
    dL = math.dist(c0, c1) / math.hypot(*c0)
    check(abs(math.hypot(*last[4][3:6]) / v0 - 1) < 1e-4, f"{name}: corner hit: speed after {math.hypot(*last[4][3:6]):.9f} m/s")
    check(dL < 1e-12, f"{name}: corner hit: angular momentum about the corner kept to {dL:.1e}")
    check(last[4][3] > 0.1 and abs(last[4][3] - last[4][4]) < 1e-9, f"{name}: corner hit: deflected along the corner's diagonal plane (vx {last[4][3]:.4f} = vy {last[4][4]:.4f})")
# 1 and 2 ranks: same trajectories
f1, f2 = frames("bounce1"), frames("bounce2")
worst = max(abs(p - q) for s in f1 for i in f1[s] for p, q in zip(f1[s][i], f2[s][i]))
check(worst < 1e-12, f"bounce: 1 and 2 ranks agree to {worst:.1e} (positions m, velocities m/s, forces N)")
res = {}
for name in ("rest1", "rest2"):
    line = next(l for l in open(name + ".out") if l.startswith("RESULT"))
    f = line.split()
    r_ = {f[k]: float(f[k + 1]) for k in range(1, len(f) - 1, 2)}
    res[name] = r_
    W = (r_["mcube"] + r_["msphere"]) * g
    check(abs(r_["floor"] + W) < 1e-3 * W, f"{name}: the floor carries both weights: {r_['floor']:.6e} N vs -{W:.6e} N")
    check(r_["ke"] < 1e-12, f"{name}: at rest (kinetic energy {r_['ke']:.1e} J)")
    s = (r_["msphere"] * g / k) ** (2 / 3)
    gap = r_["zsphere"] - (r_["zcube"] + edge / 2)
    check(abs((r - gap) / s - 1) < 0.01, f"{name}: sphere {gap:.9e} m above the top face: overlap {r - gap:.4e} m vs Hertz {s:.4e} m ({(r - gap) / s - 1:+.2%}, limit 1 %)")
    txt = open(name + ".contacts").read().split("ITEM: ENTRIES")[-1].strip().splitlines()[1:]
    net = [list(map(float, l.split())) for l in txt]
    check(len(net) == 1 and int(net[0][11]) == 3, f"{name}: one contact, type {int(net[0][11]) if net else None} (vertex-face = 3)")
    if net:
        c = net[0]
        # the normal force is listed on the lower-tag atom, the cube: its weight pushes it down
        check(math.hypot(c[0], c[1]) < 1e-9 and abs(-c[5] - r_["msphere"] * g) < 1e-3 * r_["msphere"] * g,
              f"{name}: contact at the face centre ({c[0]:.1e}, {c[1]:.1e}) pressing the cube with the sphere's weight ({c[5]:.6e} N vs -{r_['msphere'] * g:.6e} N)")
d = max(abs(res["rest1"][k] - res["rest2"][k]) for k in ("zcube", "zsphere"))
check(d < 1e-12, f"rest: 1 and 2 ranks agree to {d:.1e} m")
report("sphere_polyhedron")
PY
