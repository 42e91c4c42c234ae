#!/bin/bash
# idemFoam with voidfraction = 1 and no particle sources must reproduce Debian's pisoFoam on the
# pisoFoam/RAS/cavity tutorial (k-epsilon): all written fields (U, p, phi, k, epsilon, nut) at
# t = 0.5 and 1 s (200 steps), printed with 17 digits, agree within 1e-12 relative to the
# field's largest magnitude. Run twice: with an explicit 0/voidfraction (uniform 1, and
# PISO { cellVelocity momentum; }, pisoFoam's cell velocity, the default) and with none (the
# default n = 1). A third run, idem_n1_flux (PISO { cellVelocity flux; }: U = reconstruct(phi)/n),
# is a different consistent discretisation: it must
# agree with pisoFoam to 1e-3 of each field's largest magnitude (discretisation level).
source "$(dirname "$0")/../idemfoam_lib/common.sh"
TUT=/usr/share/doc/openfoam-examples/examples/incompressible/pisoFoam/RAS/cavity
[ -d "$TUT" ] || { echo "FAIL: $TUT missing (apt-get install openfoam-examples)"; exit 1; }

ref="$SCRATCH/piso"; cp -r "$TUT" "$ref"
foamDictionary "$ref/system/controlDict" -entry endTime -set 1 > /dev/null
foamDictionary "$ref/system/controlDict" -entry writeInterval -set 100 > /dev/null
foamDictionary "$ref/system/controlDict" -entry writePrecision -set 17 > /dev/null
run_foam "$ref" blockMesh
cp -r "$ref" "$SCRATCH/idem_n1"; cp -r "$ref" "$SCRATCH/idem_default"
cat > "$SCRATCH/idem_n1/0/voidfraction" <<'FIELD'
FoamFile { version 2.0; format ascii; class volScalarField; object voidfraction; }
dimensions [0 0 0 0 0 0 0];
internalField uniform 1;
boundaryField { ".*" { type zeroGradient; } frontAndBack { type empty; } }
FIELD
cp -r "$SCRATCH/idem_n1" "$SCRATCH/idem_n1_flux"
foamDictionary "$SCRATCH/idem_n1/system/fvSolution" -entry PISO/cellVelocity -add momentum > /dev/null
foamDictionary "$SCRATCH/idem_n1_flux/system/fvSolution" -entry PISO/cellVelocity -add flux > /dev/null

t0=$(date +%s.%N)
run_foam "$ref" pisoFoam
t1=$(date +%s.%N)
run_foam "$SCRATCH/idem_n1" "$IDEMFOAM"
t2=$(date +%s.%N)
run_foam "$SCRATCH/idem_default" "$IDEMFOAM"
run_foam "$SCRATCH/idem_n1_flux" "$IDEMFOAM"
printf 'run time: pisoFoam %.2f s, idemFoam %.2f s\n' "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)"

"$PY" - "$ref" "$SCRATCH/idem_n1" "$SCRATCH/idem_default" "$SCRATCH/idem_n1_flux" <<'PYEOF'
import sys, os, filecmp
sys.path.insert(0, os.environ["IDEM_TEST_LIB"])
import foamfields as ff
ref, cases = sys.argv[1], sys.argv[2:]
tol = 1e-12
ok = True
for case in cases:
    tol = 1e-3 if case.endswith("_flux") else 1e-12
    identical = True
    for t in ("0.5", "1"):
        for f in ("U", "p", "phi", "k", "epsilon", "nut"):
            a = ff.numbers(os.path.join(ref, t, f))
            b = ff.numbers(os.path.join(case, t, f))
            if a.shape != b.shape:
                print("FAIL %s %s/%s: %d numbers vs %d" % (case, t, f, a.size, b.size)); ok = False; continue
            scale = max(abs(a).max(), 1e-300)
            err = abs(a - b).max() / scale
            same = filecmp.cmp(os.path.join(ref, t, f), os.path.join(case, t, f), shallow=False)
            identical &= same
            status = "ok" if err <= tol else "FAIL"
            ok &= err <= tol
            print("%-4s %-13s t=%-3s %-8s max|diff|/max|ref| = %.3e  (%d values%s)"
                  % (status, os.path.basename(case), t, f, err, a.size, ", byte-identical" if same else ""))
    print("%s: all files byte-identical to pisoFoam: %s" % (os.path.basename(case), identical))
sys.exit(0 if ok else 1)
PYEOF
source "$(dirname "$0")/laminar.sh"
echo "PASS: idemFoam (n = 1, no sources) reproduces pisoFoam on the RAS and the laminar cavity"
