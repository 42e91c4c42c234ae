# Sourced by run.sh: the laminar lid-driven cavity (icoFoam tutorial, Re = 10), run by Debian's
# pisoFoam (laminar), by icoFoam, and by idemFoam (n = 1). idemFoam must match pisoFoam within
# 1e-12 (same algorithm); icoFoam omits the div(nu dev2(T(grad U))) term and is printed as an
# independent cross-check (within 1e-3 of each field's largest magnitude; measured: U 8e-5,
# p 6e-4, phi 2e-9; icoFoam solves a slightly different discrete equation).
LAM=/usr/share/doc/openfoam-examples/examples/incompressible/icoFoam/cavity/cavity
[ -d "$LAM" ] || { echo "FAIL: $LAM missing (apt-get install openfoam-examples)"; exit 1; }
lam="$SCRATCH/lam_piso"; cp -r "$LAM" "$lam"
foamDictionary "$lam/system/controlDict" -entry writePrecision -set 17 > /dev/null
foamDictionary "$lam/system/controlDict" -entry writeInterval -set 50 > /dev/null
cat > "$lam/constant/turbulenceProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }
simulationType laminar;
DICT
foamDictionary "$lam/constant/transportProperties" -entry transportModel -add Newtonian > /dev/null
foamDictionary "$lam/system/fvSchemes" -entry "divSchemes/div((nuEff*dev2(T(grad(U)))))" -add "Gauss linear" > /dev/null
run_foam "$lam" blockMesh
cp -r "$lam" "$SCRATCH/lam_idem"; cp -r "$lam" "$SCRATCH/lam_ico"
run_foam "$lam" pisoFoam
run_foam "$SCRATCH/lam_idem" "$IDEMFOAM"
run_foam "$SCRATCH/lam_ico" icoFoam
"$PY" - "$lam" "$SCRATCH/lam_idem" "$SCRATCH/lam_ico" <<'PYEOF'
import sys, os
sys.path.insert(0, os.environ["IDEM_TEST_LIB"])
import foamfields as ff
piso, idem, ico = sys.argv[1:]
ok = True
for t in ("0.25", "0.5"):
    for f in ("U", "p", "phi"):
        a = ff.numbers(os.path.join(piso, t, f))
        scale = abs(a).max()
        e_idem = abs(ff.numbers(os.path.join(idem, t, f)) - a).max() / scale
        e_ico = abs(ff.numbers(os.path.join(ico, t, f)) - a).max() / scale
        good = e_idem <= 1e-12 and e_ico <= 1e-3
        ok &= good
        print("%-4s laminar t=%-4s %-3s idemFoam vs pisoFoam %.3e   icoFoam vs pisoFoam %.3e"
              % ("ok" if good else "FAIL", t, f, e_idem, e_ico))
sys.exit(0 if ok else 1)
PYEOF
