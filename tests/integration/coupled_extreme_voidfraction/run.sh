#!/bin/bash
# Extreme: the void fraction from a packed-bed minimum up to 1 (centre void-fraction model, so
# that n per cell is known exactly: 1 - (solid volume of the particles centred in it)/V_cell).
#   A. dense bed: cases/packed-bed with d = 3.53 mm on the 3 mm lattice (8 spheres per 6 mm
#      cell, overlapping, fixed): n = 1 - 8 (pi/6) d^3 / (6 mm)^3 = 0.147 in every cell, to
#      1e-9; pressure drop vs the Ergun equation at that n within 5 % at all three flow rates
#      (independent: Ergun's formula, the measured outlet flux); momentum balance.
#   B. over-full bed: d = 3.8 mm, the particles' volume exceeds the column's. n must be held
#      at the model's minimum 0.1 in every cell, exactly; the solid volume is 0.9 V_column and
#      the reported unplaced volume is N V_p - 0.9 V_column (to 1e-9); a warning says so; no
#      crash; finite forces; momentum balance.
#   C. n up to 1: the settling sphere: the 383 cells without the sphere have n = 1 exactly,
#      its cell 1 - V_p/V_cell (to 1e-9: the case writes 10 digits).
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
bed() {  # NAME DIAMETER ENDTIME
    CASE="$(copy_case packed-bed)"; mv "$CASE" "$SCRATCH/$1"; CASE="$SCRATCH/$1"
    sed -i "s/diameter 0.003 /diameter $2 /" "$CASE/dem/in.liggghts"
    sed -i 's/type divided; minimum 0.1; dividedCoeffs { samples 64; }/type centre; minimum 0.1;/' "$CASE/cfd/constant/couplingProperties"
    grep -q "diameter $2 " "$CASE/dem/in.liggghts" && grep -q "type centre" "$CASE/cfd/constant/couplingProperties" \
        || { echo "FAIL: could not edit the packed-bed case"; exit 1; }
    if [ "$3" != 0.15 ]; then
        sed -i "s/endTime 0.15;/endTime $3;/; s/writeInterval 50;/writeInterval 10;/" "$CASE/cfd/system/controlDict"
        sed -i "s/^run .*/run           $(awk -v e="$3" 'BEGIN { printf "%d", e / 1e-4 + 0.5 }')/" "$CASE/dem/in.liggghts"
    fi
    if bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then ok "$1: coupled run ended cleanly"
    else bad "$1: the coupled run failed"; tail -n 15 "$CASE/idem-run.log"; fi
}
bed dense 0.00353 0.15
bed overfull 0.0038 0.01
expect_message "$SCRATCH/overfull/cfd/log.idemFoam" "B. warning" "could not be placed under the void-fraction minimum 0.1"
fault_case settling 0.01
sed -i 's/writeInterval 100;/writeInterval 10;/' "$CASE/cfd/system/controlDict"
if bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then ok "settling: coupled run ended cleanly"; else bad "settling: the coupled run failed"; fi
if out="$("$PY" - "$SCRATCH" <<'PYEOF' 2>&1
import sys, os, csv, math
sys.path.insert(0, os.path.join(os.environ["IDEM_SOURCE_DIR"], "tests/integration/idemfoam_lib"))
import numpy as np
import foamfields as ff
S = sys.argv[1]
mu, rho, area, L, Vc = 1e-3, 1000.0, 0.018**2, 0.030, 0.006**3
ok = True
def report(good, text):
    global ok
    ok &= bool(good)
    print(("ok   " if good else "FAIL ") + text)
def momentum(case):
    rows = list(csv.DictReader(open(case + "/cfd/postProcessing/iDEM/coupling.csv")))
    return rows, max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / abs(float(r["dragZ"])) for r in rows[1:])
# A
d = 0.00353
c = S + "/dense/cfd"
n_want = 1 - 8 * math.pi / 6 * d**3 / Vc
for t in ("0.05", "0.1", "0.15"):
    nf = ff.internal(os.path.join(c, t, "voidfraction"))
    p = ff.internal(os.path.join(c, t, "p")).reshape(6, 9).mean(axis=1)
    U = ff.patch(os.path.join(c, t, "phi"), "outlet").sum() / area
    dP = (p[0] - p[-1]) * rho / L
    n = nf.mean()
    ergun = 150 * (1 - n)**2 * mu * U / (n**3 * d * d) + 1.75 * (1 - n) * rho * U**2 / (n**3 * d)
    if t == "0.05":
        report(abs(nf - n_want).max() < 1e-9, "A. n in all %d cells = %.10f, expected 1 - 8 (pi/6) d^3/V_cell = %.10f (max dev %.1e, tol 1e-9)" % (len(nf), n, n_want, abs(nf - n_want).max()))
    rel = abs(dP / ergun - 1)
    report(rel <= 0.05, "A. t=%s U=%.5f m/s n=%.4f: dP/L idemFoam %.2f Pa/m, Ergun %.2f Pa/m, rel.err %.2e (tol 0.05)" % (t, U, n, dP, ergun, rel))
rows, w = momentum(S + "/dense")
report(w < 1e-9, "A. momentum: max |drag + fluid source|/|drag| = %.1e over %d steps (tol 1e-9)" % (w, len(rows) - 1))
# B
c = S + "/overfull/cfd"
nf = ff.internal(os.path.join(c, "0.01", "voidfraction"))
report(abs(nf - 0.1).max() == 0.0, "B. n = %.12g..%.12g in all %d cells, the minimum 0.1 exactly" % (nf.min(), nf.max(), len(nf)))
rows, w = momentum(S + "/overfull")
Vcol, Vp = 0.018 * 0.018 * 0.036, 432 * math.pi / 6 * 0.0038**3
last = rows[-1]
rs = abs(float(last["solidVolume"]) / (0.9 * Vcol) - 1)
rl = abs(float(last["lostVolume"]) / (Vp - 0.9 * Vcol) - 1)
report(rs < 1e-9 and rl < 1e-9, "B. solid volume %.9g m3 = 0.9 V_column %.9g (rel %.1e); unplaced %.9g m3 = N V_p - 0.9 V_column %.9g (rel %.1e)" % (float(last["solidVolume"]), 0.9 * Vcol, rs, float(last["lostVolume"]), Vp - 0.9 * Vcol, rl))
fin = all(math.isfinite(float(r[k])) for r in rows for k in ("dragZ", "forceZ"))
report(fin and w < 1e-9, "B. forces finite (last drag sum %.4g N), momentum max rel %.1e (tol 1e-9)" % (float(last["dragZ"]), w))
# C
nf = ff.internal(S + "/settling/cfd/0.01/voidfraction")
Vp1, Vc1 = math.pi / 6 * 5e-4**3, 0.0025**3
ones = int((nf == 1.0).sum())
other = nf[nf != 1.0]
report(ones == 383 and len(other) == 1 and abs(other[0] - (1 - Vp1 / Vc1)) < 1e-9,
       "C. %d cells with n = 1 exactly; the sphere's cell n = %s (expected %.12f, tol 1e-9)" % (ones, other, 1 - Vp1 / Vc1))
sys.exit(0 if ok else 1)
PYEOF
)"; then echo "$out"; else echo "$out"; bad "void-fraction extremes"; fi
expect_no_segment
finish_test "void fraction from the packed-bed minimum to 1"
