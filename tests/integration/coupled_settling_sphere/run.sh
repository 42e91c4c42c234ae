#!/bin/bash
# One sphere (d = 0.5 mm, 1155 kg/m3) settling in still water (cases/settling-sphere), coupled
# both ways with the Huilin-Gidaspow drag, semi-implicit. Independent expectation: the terminal
# slip speed w solves the force balance of the same law,
#     1/2 (pi d^2/4) rho_f C_D(Re, n) w^2 = (rho_p - rho_f) V_p g,   Re = rho_f d w/mu,
# at the void fraction n = 1 - V_p/V_cell of the centre model (a 2.5 mm cell). Checks:
#   1. measured slip |u_f - v_p| (t >= 0.2 s, the relaxation time is 0.016 s) within 2 % of it;
#   2. within 3 % of the Schiller-Naumann terminal speed (n = 1);
#   3. momentum: sum of the particle drag = - sum of the fluid source, every step (1e-9 rel.);
#   4. volume: the solid volume of the void-fraction field = the particle volume (1e-9 rel.).
source "$(dirname "$0")/../coupled_lib/common.sh"
c="$(copy_case settling-sphere)"
start=$(date +%s)
run_coupled "$c"
echo "coupled run took $(( $(date +%s) - start )) s"
"$PY" - "$c" <<'PYEOF'
import sys, math, csv
from scipy.optimize import brentq
case = sys.argv[1]
d, rp, rf, mu, g = 5e-4, 1155.0, 1000.0, 1e-3, 9.81
V, A = math.pi * d**3 / 6, math.pi * d * d / 4
n = 1 - V / 0.0025**3
def ergun(Re, n): return 4/3 * (150 * (1 - n) / n + 1.75 * Re)
def wenyu(Re, n):
    c = 24 / n * (1 + 0.15 * (n * Re)**0.687) if n * Re < 1000 else 0.44 * Re
    return c * n**-1.65
def hg(Re, n):
    psi = 0.5 + math.atan(262.5 * (0.8 - n)) / math.pi
    return psi * ergun(Re, n) + (1 - psi) * wenyu(Re, n)
def schiller(Re, n): return 24 * (1 + 0.15 * Re**0.687)
def terminal(law, n):
    return brentq(lambda w: 0.5 * A * mu * law(rf * d * w / mu, n) / d * w - (rp - rf) * V * g, 1e-7, 1.0)
# dump: id z vz F(3) u_f(3) K, every 500 DEM steps of 1e-5 s
slips, t = [], None
lines = open(case + "/dem/settling.dump").read().split("\n")
for i, l in enumerate(lines):
    if l.startswith("ITEM: TIMESTEP"): t = int(lines[i + 1]) * 1e-5
    if l.startswith("1 ") and t is not None and t >= 0.2 and t < 0.3:
        v = [float(x) for x in l.split()]
        slips.append(math.hypot(math.hypot(v[6] - 0, v[7] - 0), v[8] - v[2]))
w = sum(slips) / len(slips)
ok = True
def check(name, got, want, tol):
    global ok
    rel = abs(got - want) / abs(want)
    good = rel <= tol
    ok &= good
    print("%-4s %-44s measured %.6g  expected %.6g  rel.err %.2e (tol %g)" % ("ok" if good else "FAIL", name, got, want, rel, tol))
check("terminal slip vs Huilin-Gidaspow balance [m/s]", w, terminal(hg, n), 0.02)
check("terminal slip vs Schiller-Naumann [m/s]", w, terminal(schiller, 1.0), 0.03)
rows = list(csv.DictReader(open(case + "/cfd/postProcessing/iDEM/coupling.csv")))
worstF = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / max(abs(float(r["dragZ"])), 1e-30) for r in rows[1:])
worstV = max(abs(float(r["solidVolume"]) - float(r["particleVolume"])) / float(r["particleVolume"]) for r in rows)
print("%-4s momentum: max |drag + fluid source|/|drag| over %d steps = %.2e (tol 1e-9)" % ("ok" if worstF < 1e-9 else "FAIL", len(rows) - 1, worstF))
print("%-4s volume: max |solid - particle volume|/particle volume = %.2e (tol 1e-9)" % ("ok" if worstV < 1e-9 else "FAIL", worstV))
ok &= worstF < 1e-9 and worstV < 1e-9
sys.exit(0 if ok else 1)
PYEOF
echo "PASS: the settling sphere reaches the drag law's terminal slip; momentum and volume balance"
