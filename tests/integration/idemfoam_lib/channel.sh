# make_channel DIR NX: a 1-D channel 0 <= x <= 1 m (cross-section 0.1 m x 0.1 m, NX cells,
# empty sides), inlet at x = 0 (fixed interstitial U, fixedFluxExtrapolatedPressure), outlet at x = 1 (p = 0), laminar,
# nu = 1e-6 m2/s, rho = 1000 kg/m3, Euler, PISO 2 correctors, dt 0.01 s, endTime 0.5 s.
make_channel() {
    local d="$1" nx="$2"
    mkdir -p "$d/0" "$d/constant" "$d/system"
    cat > "$d/system/blockMeshDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (0 0 0) (1 0 0) (1 0.1 0) (0 0.1 0) (0 0 0.1) (1 0 0.1) (1 0.1 0.1) (0 0.1 0.1) );
blocks ( hex (0 1 2 3 4 5 6 7) ($nx 1 1) simpleGrading (1 1 1) );
edges ();
boundary
(
    inlet  { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    sides  { type empty; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
mergePatchPairs ();
DICT
    cat > "$d/system/controlDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application idemFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.5;
deltaT 0.01; writeControl timeStep; writeInterval 50; purgeWrite 0; writeFormat ascii;
writePrecision 15; writeCompression off; timeFormat general; timePrecision 6;
runTimeModifiable false;
DICT
    cat > "$d/system/fvSchemes" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
DICT
    cat > "$d/system/fvSolution" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers
{
    p     { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; }
    pFinal { $p; }
    U     { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
DICT
    cat > "$d/constant/transportProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }
transportModel Newtonian;
nu 1e-06;
rho 1000;
DICT
    cat > "$d/constant/turbulenceProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }
simulationType laminar;
DICT
    cat > "$d/0/U" <<'DICT'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet  { type fixedValue; value uniform (0.1 0 0); }
    outlet { type zeroGradient; }
    sides  { type empty; }
}
DICT
    cat > "$d/0/p" <<'DICT'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet  { type fixedFluxExtrapolatedPressure; value uniform 0; }
    outlet { type fixedValue; value uniform 0; }
    sides  { type empty; }
}
DICT
}

# scalar_field FILE NAME DIMENSIONS INTERNAL  (zeroGradient on inlet/outlet)
scalar_field() {
    cat > "$1" <<DICT
FoamFile { version 2.0; format ascii; class volScalarField; object $2; }
dimensions $3;
internalField $4;
boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; } sides { type empty; } }
DICT
}
# vector_field FILE NAME DIMENSIONS INTERNAL
vector_field() {
    cat > "$1" <<DICT
FoamFile { version 2.0; format ascii; class volVectorField; object $2; }
dimensions $3;
internalField $4;
boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; } sides { type empty; } }
DICT
}
