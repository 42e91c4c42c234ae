#!/usr/bin/env bash
# cellLocator (the coupling's point location: face-plane test, face neighbours of the hint,
# the processor's box, then the octree) against OpenFOAM's octree search with the exact
# point-in-cell test (cellLocatorCheck.C): the suffusion O-grid (curved ring cells) serial and
# decomposed into 2 and 3 processors, and a box with a displaced corner (warped faces). Every
# answer must agree (~470 000 points in all, ~5 s). Checked to fail: without the warp margin of
# the face-plane test (754 and 785 answers differ on the warped box), with a box that cuts off
# 1 % of the mesh (24 on 3 processors), and with meshSearch's walk from the hint instead of the
# octree as the last resort, which the coupling used until 2026-12-13 (81 and 76 on the warped
# box; none on the O-grid, whose scene results are therefore unchanged).
set -euo pipefail
exe="${CELL_LOCATOR_CHECK:-}"
[ -n "$exe" ] && [ -x "$exe" ] || { echo "SKIPPED: cellLocatorCheck not built"; exit 77; }
src="${IDEM_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)}"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
fails=0
h() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }
case_dir() {  # case_dir DIR: a case with system/controlDict and an empty constant/
  mkdir -p "$1"/{system,constant}
  { h dictionary controlDict; echo "application none; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;"; } > "$1/system/controlDict"
  { h dictionary fvSchemes; echo "ddtSchemes {} gradSchemes {} divSchemes {} laplacianSchemes {} interpolationSchemes {} snGradSchemes {}"; } > "$1/system/fvSchemes"
  { h dictionary fvSolution; } > "$1/system/fvSolution"
}
check() {  # check NAME DIR [NP]
  local out
  if [[ "${3:-1}" == 1 ]]; then
    out="$("$exe" -case "$2" 2>&1)" || true
  else
    { h dictionary decomposeParDict; echo "numberOfSubdomains $3; method simple; coeffs { n ($3 1 1); }"; } > "$2/system/decomposeParDict"
    rm -rf "$2"/processor*
    decomposePar -case "$2" > "$2/log.decomposePar" 2>&1 || { echo "FAIL $1: decomposePar"; fails=$((fails + 1)); return; }
    out="$(mpirun --oversubscribe -np "$3" "$exe" -case "$2" -parallel 2>&1)" || true
  fi
  local line; line="$(grep '^RESULT' <<< "$out" || true)"
  if [[ -n "$line" && "$line" == *" differ 0" ]]; then
    echo "ok   $1: $line"
  else
    grep -E "differs|RESULT|FOAM FATAL|Error" <<< "$out" | head -12
    echo "FAIL $1: ${line:-no RESULT line}"; fails=$((fails + 1))
  fi
}

# 1. the suffusion scene's O-grid (mini heights: 7 layers of 12 mm, 84 cells)
og="$work/ogrid"; case_dir "$og"
cp "$src/cases/suffusion/cfd/system/blockMeshDict" "$src/cases/suffusion/cfd/system/meshDims" "$og/system/"
blockMesh -case "$og" > "$og/log.blockMesh" 2>&1 || { tail "$og/log.blockMesh"; echo "FAIL blockMesh (O-grid)"; exit 1; }
check "O-grid, serial" "$og"
check "O-grid, 2 processors" "$og" 2
check "O-grid, 3 processors" "$og" 3

# 2. a 4 x 4 x 4 box with one top corner raised and pushed sideways: the faces next to it are
#    warped (their points off their mean plane), where the face-plane test must step aside
wb="$work/warped"; case_dir "$wb"
{ h dictionary blockMeshDict; cat <<'X'
scale 0.01;
vertices ( (0 0 0) (4 0 0) (4 4 0) (0 4 0) (0 0 4) (4 0 4) (5.5 5 6) (0 4 4) );
blocks ( hex (0 1 2 3 4 5 6 7) (4 4 4) simpleGrading (1 1 1) );
edges (); boundary (); mergePatchPairs ();
X
} > "$wb/system/blockMeshDict"
blockMesh -case "$wb" > "$wb/log.blockMesh" 2>&1 || { tail "$wb/log.blockMesh"; echo "FAIL blockMesh (warped)"; exit 1; }
check "warped box, serial" "$wb"
check "warped box, 2 processors" "$wb" 2

[[ $fails == 0 ]] || { echo "$fails check(s) failed"; exit 1; }
echo "all cell-location checks passed"
