#!/usr/bin/env bash
# The 'divided' void fraction's shares against the exact volumes of the ball in each cell
# (check_shares.py: what is compared and the tolerances, from the sampling resolution): balls of
# 6 mm swept through a face along x, y and z, across edges and around a corner of a 4 x 4 x 4
# mesh of 10 mm cubes, with 16 (the suffusion scene's), 64 (the default) and 512 samples, through
# the coupling's own path (dividedSharesCheck.C: cellLocator, the face-plane shortcut, the
# model's shares). About 45 s on the shared 2-core machine (mostly the exact volumes). Checked to
# fail on the layout before 2026-12-17 (one index for the radius and the height of a point: the
# inner points at the top, the outer ones at the bottom, centroid 0.107 R below the centre): along
# z the worst share error is 1.12 (N 16), 1.73 (64) and 3.42 (512) times its tolerance (a ball
# 0.4 R below the face gives the cell above 0 instead of 0.216) and the sweep's mean error is
# -0.056 / -0.054 / -0.054 against 0.25/N; a sample exactly on the face (y or x = 0 in that
# layout) made a ball centred on the y face give 0.4375 (N 16) and on the x face 0.5156 (64); with
# 512 samples the edges fail too (1.05). x and y pass the sweeps.
set -euo pipefail
exe="${DIVIDED_SHARES_CHECK:-}"
[ -n "$exe" ] && [ -x "$exe" ] || { echo "SKIPPED: dividedSharesCheck not built"; exit 77; }
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
h() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }
mkdir -p "$work"/{system,constant}
{ h dictionary controlDict; echo "application none; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;"; } > "$work/system/controlDict"
{ h dictionary fvSchemes; echo "ddtSchemes {} gradSchemes {} divSchemes {} laplacianSchemes {} interpolationSchemes {} snGradSchemes {}"; } > "$work/system/fvSchemes"
{ h dictionary fvSolution; } > "$work/system/fvSolution"
{ h dictionary blockMeshDict; cat <<'X'
scale 0.01;
vertices ( (0 0 0) (4 0 0) (4 4 0) (0 4 0) (0 0 4) (4 0 4) (4 4 4) (0 4 4) );
blocks ( hex (0 1 2 3 4 5 6 7) (4 4 4) simpleGrading (1 1 1) );
edges (); boundary (); mergePatchPairs ();
X
} > "$work/system/blockMeshDict"
blockMesh -case "$work" > "$work/log.blockMesh" 2>&1 || { tail "$work/log.blockMesh"; echo "FAIL blockMesh"; exit 1; }
/usr/bin/python3 "$here/check_shares.py" balls "$work/balls"
fails=0
for n in 16 64 512; do
  if ! "$exe" -case "$work" -samples "$n" -balls "$work/balls" > "$work/out.$n" 2> "$work/err.$n"; then
    tail "$work/out.$n" "$work/err.$n"; echo "FAIL dividedSharesCheck -samples $n"; fails=$((fails + 1)); continue
  fi
  /usr/bin/python3 "$here/check_shares.py" check "$n" "$work/out.$n" || fails=$((fails + 1))
done
[[ $fails == 0 ]] || { echo "idemfoam_voidfraction_divided: $fails sample count(s) failed"; exit 1; }
echo "idemfoam_voidfraction_divided: all checks passed"
