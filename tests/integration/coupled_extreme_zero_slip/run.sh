#!/bin/bash
# Extreme: zero relative velocity. A sphere at rest in still water, no gravity, no buoyancy:
# u_f - v_p = 0 exactly, Re = 0, and every drag law must give a force of exactly 0 (not NaN
# from C_D ~ 1/Re, not a rounding residue), the pressure stays uniform, so the pressure-
# gradient force is 0 too. Run for each drag model (Ergun, WenYu, DiFelice, HuilinGidaspow),
# explicit and semi-implicit. Expected, for all 50 CFD steps: the fluid force on the particle
# (dump, DEM side) exactly 0, the particle's velocity exactly 0, the drag sum and the fluid
# source in coupling.csv exactly 0, the fluid velocity exactly 0 everywhere at the end; in the
# semi-implicit runs the exchange coefficient K sent to the DEM side is finite and > 0 (the
# Re -> 0 limit of C_D Re, not 0 * inf).
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
for model in Ergun WenYu DiFelice HuilinGidaspow; do
  for implicit in yes no; do
    fault_case "zero_${model}_$implicit" 0.05
    sed -i '/fix *gravi/d' "$CASE/dem/in.liggghts"
    sed -i 's/writeInterval 100;/writeInterval 50;/' "$CASE/cfd/system/controlDict"
    sed -i "s/implicit yes/implicit $implicit/" "$CASE/dem/in.liggghts"
    sed -i "s/^\( *implicit *\)yes;/\1$implicit;/; s/type HuilinGidaspow;/type $model;/; s/buoyancy *yes;/buoyancy no;/" \
        "$CASE/cfd/constant/couplingProperties"
    if ! bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then
        bad "$model implicit $implicit: the coupled run failed"; tail -n 15 "$CASE/idem-run.log"; continue
    fi
    if out="$("$PY" - "$CASE" <<'PYEOF'
import sys, os, csv
sys.path.insert(0, os.path.join(os.environ["IDEM_SOURCE_DIR"], "tests/integration/idemfoam_lib"))
import foamfields as ff
case = sys.argv[1]
lines = open(case + "/dem/settling.dump").read().split("\n")
rows = [l.split() for i, l in enumerate(lines) if i > 0 and lines[i - 1].startswith("ITEM: ATOMS")]
import math
# columns: id z vz F(3) u_f(3) K; vz, F, u_f exactly 0; K (implicit only) finite, > 0
nonzero = [r for r in rows if any(float(x) != 0.0 for x in r[2:9])]
# (step 0 precedes the first answer; the last snapshot follows the CFD side's end)
Ks = [float(r[9]) for r in rows[1:-1]]
implicit = open(case + "/dem/in.liggghts").read().count("implicit yes") > 0
badK = [k for k in Ks if not math.isfinite(k) or (k <= 0 if implicit else k != 0)]
csvrows = list(csv.DictReader(open(case + "/cfd/postProcessing/iDEM/coupling.csv")))
cols = ["dragX", "dragY", "dragZ", "fluidSourceX", "fluidSourceY", "fluidSourceZ", "forceX", "forceY", "forceZ"]
bad_csv = [r["time"] for r in csvrows if any(float(r[c]) != 0.0 for c in cols)]
U = ff.internal(case + "/cfd/0.05/U")
maxU = abs(U).max()
print("K at Re = 0: %s (%d bad); " % (("%.4g kg/s" % Ks[-1]) if Ks else "-", len(badK)) + "%d dump rows, %d with a non-zero velocity/force; %d coupling steps, %d with a non-zero drag/source/force; max |U| at t=0.05: %g"
      % (len(rows), len(nonzero), len(csvrows), len(bad_csv), maxU))
sys.exit(0 if rows and csvrows and not nonzero and not badK and not bad_csv and maxU == 0.0 and len(csvrows) >= 50 else 1)
PYEOF
)" 2>&1; then ok "$model implicit $implicit: $out"; else bad "$model implicit $implicit: $out"; fi
    rm -rf "$CASE"
  done
done
finish_test "zero relative velocity gives exactly zero force for every drag law"
