#!/usr/bin/env bash
# Steady flow through a step of the void fraction (found in the suffusion scene): a 1-D column of
# 10 cells of 12 mm, n = 0.4 in cells 3-5 and 1 elsewhere, 0.02 m/s in at the top, p = 0 at the
# bottom, no particles (coupling none; n and Ksl from 0/). Independent expectation: continuity,
# n Uz = -0.02 m/s in every cell, (a) without drag and (b) with a drag Ksl = 16000 kg/(m3 s) in
# the n = 0.4 cells (Ergun's for 5 mm grains at n = 0.4: drag-dominated like a skeleton), to 1e-6;
# and no odd-even mode in p where n = 1: second difference at cell 8 (of cells 7-9) below 1e-6
# m2/s2, a thousandth of the Bernoulli jump at the step, 1/2 (0.05^2 - 0.02^2) = 1.05e-3 m2/s2.
# Control: the same with `cellVelocity momentum` (pisoFoam's cell velocity) must miss continuity
# by more than 10 %, so that the check can fail.
set -euo pipefail
exe="${IDEMFOAM:-$PWD/../../foam-coupler/openfoam/solvers/idemFoam/idemFoam}"
[ -x "$exe" ] || exe="$(command -v idemFoam || true)"
[ -x "$exe" ] || { echo "SKIPPED: idemFoam not found"; exit 77; }
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
fails=0
column() {  # column NAME KSL CELLVELOCITY -> prints "worst second-difference"
d="$(mktemp -d)"
mkdir -p "$d"/{0,constant,system}; pushd "$d" > /dev/null
h() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }
{ h dictionary blockMeshDict; cat <<'X'
scale 0.001;
vertices ( (0 0 0) (12 0 0) (12 12 0) (0 12 0) (0 0 120) (12 0 120) (12 12 120) (0 12 120) );
blocks ( hex (0 1 2 3 4 5 6 7) (1 1 10) simpleGrading (1 1 1) );
edges ();
boundary ( outlet { type patch; faces ((0 3 2 1)); } inlet { type patch; faces ((4 5 6 7)); }
           walls { type slip; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); } );
mergePatchPairs ();
X
} > system/blockMeshDict
{ h dictionary controlDict; echo "application idemFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 4e-4; writeControl runTime; writeInterval 1; writeFormat ascii; writePrecision 8; timeFormat general; timePrecision 6; runTimeModifiable false;"; } > system/controlDict
{ h dictionary fvSchemes; cat <<'X'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
X
} > system/fvSchemes
{ h dictionary fvSolution; cat <<'X'
solvers { p { solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0; } pFinal { $p; }
          U { solver PBiCGStab; preconditioner DILU; tolerance 1e-9; relTol 0; } }
PISO { nCorrectors 2; nNonOrthogonalCorrectors 1; cellVelocity $3; }
X
} > system/fvSolution
sed -i "s/cellVelocity \$3;/cellVelocity $3;/" system/fvSolution
{ h dictionary transportProperties; echo "transportModel Newtonian; nu 1e-06; rho 1000;"; } > constant/transportProperties
{ h dictionary turbulenceProperties; echo "simulationType laminar;"; } > constant/turbulenceProperties
{ h volVectorField U; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 -0.02);"
  echo "boundaryField { inlet { type fixedValue; value uniform (0 0 -0.02); } outlet { type zeroGradient; } walls { type slip; } }"; } > 0/U
{ h volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;"
  echo "boundaryField { inlet { type fixedFluxExtrapolatedPressure; value uniform 0; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; } }"; } > 0/p
{ h volScalarField voidfraction; echo "dimensions [0 0 0 0 0 0 0]; internalField nonuniform List<scalar> 10 (1 1 1 0.4 0.4 0.4 1 1 1 1);"
  echo "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; } walls { type zeroGradient; } }"; } > 0/voidfraction
{ h volScalarField Ksl; echo "dimensions [1 -3 -1 0 0 0 0]; internalField nonuniform List<scalar> 10 (0 0 0 $2 $2 $2 0 0 0 0);"
  echo "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; } walls { type zeroGradient; } }"; } > 0/Ksl
blockMesh > log.blockMesh 2>&1
"$exe" > log.idemFoam 2>&1 || { tail log.idemFoam; echo "FAIL $1: idemFoam failed"; exit 1; }
grep -q "Cell velocity after the pressure correction: $3" log.idemFoam || { echo "FAIL $1: cellVelocity $3 not in the log"; exit 1; }
/usr/bin/python3 - <<'X'
import re
def field(path):
    s = open(path).read()
    body = s[s.index("internalField"):]
    return body[body.index("(") + 1:]
U = [tuple(map(float, m)) for m in re.findall(r"\(([-\d.e+]+) ([-\d.e+]+) ([-\d.e+]+)\)", field("1/U"))][:10]
p = [float(x) for x in field("1/p").split(")")[0].split()][:10]
n = [1, 1, 1, 0.4, 0.4, 0.4, 1, 1, 1, 1]
worst = max(abs(n[i] * U[i][2] / -0.02 - 1) for i in range(10))
wiggle = max(abs(p[i + 1] - 2 * p[i] + p[i - 1]) for i in (8,))
print("%.3e %.3e" % (worst, wiggle))
X
popd > /dev/null; rm -rf "$d"
}
check() { if [[ "$1" == 1 ]]; then echo "ok   $2"; else echo "FAIL $2"; fails=$((fails + 1)); fi; }
for ksl in 0 16000; do
  read -r worst wiggle <<< "$(column flux "$ksl" flux)"
  check "$(/usr/bin/python3 -c "print(int($worst < 1e-6 and $wiggle < 1e-6))")" \
    "Ksl $ksl, cellVelocity flux: max |n Uz/(-0.02) - 1| = $worst (tol 1e-6), p second difference where n = 1: $wiggle (tol 1e-6)"
  read -r worst wiggle <<< "$(column momentum "$ksl" momentum)"
  check "$(/usr/bin/python3 -c "print(int($worst > 0.1 and $wiggle > 1e-6))")" \
    "control, Ksl $ksl, cellVelocity momentum (pisoFoam's form): continuity missed by $worst (must exceed 0.1), p second difference $wiggle (must exceed 1e-6)"
done
[[ "$fails" == 0 ]] && echo "idemfoam_voidfraction_step: all checks passed" || { echo "idemfoam_voidfraction_step: $fails failed"; exit 1; }
