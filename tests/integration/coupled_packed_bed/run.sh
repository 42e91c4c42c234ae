#!/bin/bash
# A fixed bed of 432 spheres (d = 3 mm, simple cubic lattice) filling an 18 x 18 x 36 mm column
# (cases/packed-bed), water flowing up at three superficial velocities (plateaus of 0.05 s),
# Huilin-Gidaspow drag (psi = 0.996 at this porosity: Ergun), explicit coupling, divided void
# fraction. Independent expectation: the Ergun equation at the porosity measured from the
# void-fraction field and the superficial velocity measured from the outlet flux,
#   dP/L = 150 (1-n)^2 mu U/(n^3 d^2) + 1.75 (1-n) rho U^2/(n^3 d)      within 5 %.
# Also: the measured porosity equals 1 - pi/6 (volume conservation of the void fraction) and the
# fluid source balances the particles' drag every step.
# Run three times: 1 DEM + 1 CFD rank, 2 DEM ranks (each writes its own atoms into the segment),
# 2 CFD ranks (each reads the segment in place); all three must pass and agree to 1e-6.
source "$(dirname "$0")/../coupled_lib/common.sh"
cases=()
for np in "1 1" "2 1" "1 2"; do
    read -r ndem ncfd <<< "$np"
    c="$(copy_case packed-bed)_${ndem}x${ncfd}"
    mv "$SCRATCH/packed-bed" "$c"
    start=$(date +%s)
    run_coupled "$c" -n "$ndem" -m "$ncfd"
    echo "coupled run, $ndem DEM + $ncfd CFD rank(s), took $(( $(date +%s) - start )) s"
    cases+=("$c")
done
"$PY" - "${cases[@]}" <<'PYEOF'
import sys, os, csv, math
sys.path.insert(0, os.path.join(os.environ.get("IDEM_SOURCE_DIR", ""), "tests/integration/idemfoam_lib"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), "../idemfoam_lib"))
import numpy as np
import foamfields as ff
d, mu, rho, area, L = 0.003, 1e-3, 1000.0, 0.018**2, 0.030
ok = True
reference = {}
for run in sys.argv[1:]:
  case = run + "/cfd"
  label = os.path.basename(run).replace("packed-bed_", "")
  print("--- %s (DEM x CFD ranks)" % label)
  for t in ("0.05", "0.1", "0.15"):
      p = ff.internal(os.path.join(case, t, "p")).reshape(6, 9).mean(axis=1)
      n = ff.internal(os.path.join(case, t, "voidfraction")).mean()
      U = ff.patch(os.path.join(case, t, "phi"), "outlet").sum() / area
      dP = (p[0] - p[-1]) * rho / L            # first to last cell centre, 30 mm
      ergun = 150 * (1 - n)**2 * mu * U / (n**3 * d * d) + 1.75 * (1 - n) * rho * U**2 / (n**3 * d)
      rel = abs(dP / ergun - 1)
      good = rel <= 0.05
      ok &= good
      if t not in reference:
          reference[t] = dP
      else:
          same = abs(dP / reference[t] - 1) <= 1e-6
          ok &= same
          print("%-4s t=%-4s dP/L %.10g vs 1x1 %.10g (rel %.1e, tol 1e-6)" % ("ok" if same else "FAIL", t, dP, reference[t], abs(dP / reference[t] - 1)))
      print("%-4s t=%-4s U=%.5f m/s n=%.5f  dP/L idemFoam %.4f Pa/m  Ergun %.4f Pa/m  rel.err %.2e (tol 0.05)"
            % ("ok" if good else "FAIL", t, U, n, dP, ergun, rel))
      if t == "0.05":
          relN = abs(n - (1 - math.pi / 6)) / (1 - math.pi / 6)
          print("%-4s porosity %.10f vs lattice 1 - pi/6 = %.10f (rel %.1e, tol 1e-9)" % ("ok" if relN < 1e-9 else "FAIL", n, 1 - math.pi / 6, relN))
          ok &= relN < 1e-9
  rows = list(csv.DictReader(open(case + "/postProcessing/iDEM/coupling.csv")))
  worst = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / abs(float(r["dragZ"])) for r in rows[1:])
  print("%-4s momentum: max |drag + fluid source|/|drag| = %.2e over %d steps (tol 1e-9)" % ("ok" if worst < 1e-9 else "FAIL", worst, len(rows) - 1))
  ok &= worst < 1e-9
sys.exit(0 if ok else 1)
PYEOF
echo "PASS: packed-bed pressure drop follows Ergun at the measured porosity, on 1x1, 2x1 and 1x2 ranks"
