#!/bin/bash
# Extreme: the coupling interval. The settling sphere (cases/settling-sphere, CFD step 1 ms,
# semi-implicit Huilin-Gidaspow drag) is run with 1 DEM step per CFD step (DEM step 1 ms) and
# with 5000 DEM steps per CFD step (DEM step 0.2 us). Independent expectation: the terminal
# slip speed w of the force balance of the same law,
#     1/2 (pi d^2/4) rho_f C_D(Re, n) w^2 = (rho_p - rho_f) V_p g,   Re = rho_f d w/mu,
# at n = 1 - V_p/V_cell; both runs within 2 % of it (t in [0.2, 0.3) s) and within 1 % of each
# other; both ends clean; the momentum balance holds in both.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
for every in 1 5000; do
    fault_case "every_$every" 0.3
    dt=$(awk -v e="$every" 'BEGIN { printf "%.10g", 1e-3 / e }')
    steps=$((300 * every)); dumpN=$((5 * every))
    D="$CASE/dem/in.liggghts"
    sed -i "s/^timestep .*/timestep      $dt/; s/ every 100 / every $every /; s/dump *d all custom 500 /dump          d all custom $dumpN /; s/^run .*/run           $steps/; s/^thermo  *2000/thermo        $((50 * every))/" "$D"
    grep -q " every $every " "$D" && grep -q "^timestep *$dt" "$D" || { echo "FAIL: could not edit $D"; exit 1; }
    start=$(date +%s.%N)
    if ! bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then
        bad "every $every: the coupled run failed"; tail -n 15 "$CASE/idem-run.log"; continue
    fi
    ok "every $every (DEM step $dt s, $steps DEM steps): both ended cleanly in $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
done
if out="$("$PY" - "$SCRATCH" "$STALL" <<'PYEOF' 2>&1
import sys, math, csv
from scipy.optimize import brentq
scratch = sys.argv[1]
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
w_law = brentq(lambda w: 0.5 * A * mu * hg(rf * d * w / mu, n) / d * w - (rp - rf) * V * g, 1e-7, 1.0)
ok, res = True, {}
for every in (1, 5000):
    case = "%s/every_%d" % (scratch, every)
    dt = 1e-3 / every
    lines = open(case + "/dem/settling.dump").read().split("\n")
    slips, t = [], None
    for i, l in enumerate(lines):
        if l.startswith("ITEM: TIMESTEP"): t = int(lines[i + 1]) * dt
        if l.startswith("1 ") and t is not None and 0.2 <= t < 0.3:
            v = [float(x) for x in l.split()]
            slips.append(math.sqrt(v[6]**2 + v[7]**2 + (v[8] - v[2])**2))
    w = sum(slips) / len(slips)
    res[every] = w
    rel = abs(w / w_law - 1)
    good = rel <= 0.02 and len(slips) >= 15
    ok &= good
    print("%s every %-4d terminal slip %.6g m/s over %d samples, force balance %.6g m/s, rel.err %.2e (tol 0.02)"
          % ("ok  " if good else "FAIL", every, w, len(slips), w_law, rel))
    rows = list(csv.DictReader(open(case + "/cfd/postProcessing/iDEM/coupling.csv")))
    worst = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / max(abs(float(r["dragZ"])), 1e-30) for r in rows[1:])
    good = worst < 1e-9 and len(rows) == 300
    ok &= good
    print("%s every %-4d %d coupling steps, momentum max |drag + fluid source|/|drag| = %.1e (tol 1e-9)" % ("ok  " if good else "FAIL", every, len(rows), worst))
rel = abs(res[1] / res[5000] - 1)
good = rel <= 0.01
ok &= good
print("%s every 1 vs every 5000: %.6g vs %.6g m/s, rel.diff %.2e (tol 0.01)" % ("ok  " if good else "FAIL", res[1], res[5000], rel))
sys.exit(0 if ok else 1)
PYEOF
)"; then echo "$out"; else echo "$out"; bad "the terminal velocity depends on the coupling interval"; fi
finish_test "1 and 5000 DEM steps per CFD step give the same terminal velocity"
