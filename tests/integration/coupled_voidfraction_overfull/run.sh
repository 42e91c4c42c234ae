#!/bin/bash
# Over-full cells (issue 4; docs/couplingProperties.md, voidFractionModel): particles whose volume
# exceeds a cell's must still give a sane porosity field, and a bad lower bound must be refused.
#   A. cases/packed-bed (3 mm lattice, explicit drag) on 3.6 mm cells with the centre model: up to
#      8 grain centres in a cell, 2.4 times its volume (the trade study's 'centre 3.6 mm' setting,
#      which died of a floating-point exception in the U solve at t = 0.013 s). The run must end
#      at t = 0.15 s with a finite pressure field, the warning that names the over-full cell count
#      and the keyword 'minimum', all the particle volume placed (solid volume = N V_p to 1e-12,
#      no unplaced volume), 0.1 <= n <= 1, and the momentum balance to 1e-9 every step.
#   B. 'minimum' outside (0, 1) (1.5, 0, -0.2) and 'redistributionSweeps -1': idemFoam stops at
#      start with a non-zero exit and a message naming the keyword and its range.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
CASE="$(copy_case packed-bed)"
SEG="$("$IDEM_SEGMENT_TOOL" name "$CASE/cfd")"
sed -i 's/(3 3 6)/(5 5 10)/' "$CASE/cfd/system/blockMeshDict"
sed -i 's/type divided; minimum 0.1; dividedCoeffs { samples 64; }/type centre; minimum 0.1;/' "$CASE/cfd/constant/couplingProperties"
grep -q "(5 5 10)" "$CASE/cfd/system/blockMeshDict" && grep -q "type centre; minimum 0.1;" "$CASE/cfd/constant/couplingProperties" \
    || { echo "FAIL: could not edit the packed-bed case"; exit 1; }
if bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then ok "A. centre on 3.6 mm cells: coupled run ended cleanly"
else bad "A. centre on 3.6 mm cells: the coupled run failed"; tail -n 15 "$CASE/idem-run.log"; fi
expect_message "$CASE/cfd/log.idemFoam" "A. warning" "26 of 250 cells held more particle volume" \
    "voidFractionModel 'minimum' 0\.1" "0 cells were clamped to n = minimum"
if out="$("$PY" - "$CASE" <<'PYEOF' 2>&1
import sys, os, csv, math
sys.path.insert(0, os.path.join(os.environ["IDEM_SOURCE_DIR"], "tests/integration/idemfoam_lib"))
import numpy as np
import foamfields as ff
c = sys.argv[1]
ok = True
def report(good, text):
    global ok
    ok &= bool(good)
    print(("ok   " if good else "FAIL ") + text)
t = os.path.join(c, "cfd", "0.15")
if not os.path.isdir(t):
    print("FAIL A. no cfd/0.15: the run did not reach its end time"); sys.exit(1)
p = ff.internal(os.path.join(t, "p"))
n = ff.internal(os.path.join(t, "voidfraction"))
report(len(p) == 250 and np.isfinite(p).all(), "A. p at t = 0.15 finite in all %d cells (range %.4g .. %.4g m2/s2)" % (len(p), p.min(), p.max()))
report(n.min() >= 0.1 - 1e-12 and n.max() <= 1, "A. n in [minimum 0.1, 1]: %.6f .. %.6f" % (n.min(), n.max()))
Vp = 432 * math.pi / 6 * 0.003**3
report(abs(n.mean() - (1 - Vp / (0.018 * 0.018 * 0.036))) < 1e-9, "A. mean n %.10f = 1 - N V_p / V_column %.10f (tol 1e-9)" % (n.mean(), 1 - Vp / (0.018 * 0.018 * 0.036)))
rows = list(csv.DictReader(open(os.path.join(c, "cfd/postProcessing/iDEM/coupling.csv"))))
lost = max(float(r["lostVolume"]) for r in rows)
solid = max(abs(float(r["solidVolume"]) / Vp - 1) for r in rows)
report(lost == 0 and solid < 1e-12, "A. %d steps: unplaced volume max %.3g m3 (want 0), solid volume vs N V_p max rel %.1e (tol 1e-12)" % (len(rows), lost, solid))
w = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / abs(float(r["dragZ"])) for r in rows[1:])
fin = all(math.isfinite(float(r[k])) for r in rows for k in ("dragZ", "forceZ"))
report(fin and w < 1e-9, "A. forces finite (last drag sum %.4g N), momentum max |drag + fluid source|/|drag| %.1e (tol 1e-9)" % (float(rows[-1]["dragZ"]), w))
sys.exit(0 if ok else 1)
PYEOF
)"; then echo "$out"; else echo "$out"; bad "A. the over-full field"; fi
expect_no_segment
# B: refused at start (the void-fraction model is built before the exchange is opened)
(cd "$CASE/cfd" && rm -rf 0.* postProcessing)
cp "$CASE/cfd/constant/couplingProperties" "$SCRATCH/couplingProperties.good"
refuse() {  # ENTRIES PATTERN: couplingProperties with ENTRIES instead of 'minimum 0.1;'
    local entry="$1" pat="$2" rc
    sed "s/type centre; minimum 0.1;/type centre; $entry/" "$SCRATCH/couplingProperties.good" \
        > "$CASE/cfd/constant/couplingProperties"
    (cd "$CASE/cfd" && timeout 60 "$IDEMFOAM" > log.bad 2>&1); rc=$?
    if [ "$rc" != 0 ] && [ "$rc" != 124 ] && grep -qF -- "$pat" "$CASE/cfd/log.bad"; then
        ok "B. '$entry': exit $rc, message: $(grep -F -- "$pat" "$CASE/cfd/log.bad" | head -n 1 | sed 's/^ *//')"
    else
        bad "B. '$entry': exit $rc, message lacks '$pat'"; tail -n 8 "$CASE/cfd/log.bad"
    fi
}
refuse "minimum 1.5;" "'minimum' must lie in (0, 1), got 1.5"
refuse "minimum 0;" "'minimum' must lie in (0, 1), got 0"
refuse "minimum -0.2;" "'minimum' must lie in (0, 1), got -0.2"
refuse "minimum 0.1; redistributionSweeps -1;" "'redistributionSweeps' must be >= 0, got -1"
finish_test "over-full cells give a sane void fraction; a bad minimum is refused"
