#!/bin/bash
# Coupling validation (README.md here). One command:
#     validation/coupling/run.sh [BUILD_DIR]          (about 1 min on one core)
# (water-entry/: the single-polyhedron runs, reported beside Haider-Levenspiel, not checked)
# writes into results/: stamp.txt (date, commit, machine), summary.txt (every check with its
# numbers and verdict), settling_sphere.csv + .png, packed_bed.csv + .png, momentum.csv.
# Exit status 1 if any check fails.
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
SRC="$(cd "$HERE/../.." && pwd)"
BUILD="${1:-${IDEM_BUILD_DIR:-$SRC/build}}"
export LIGGGHTS_IDEM="${LIGGGHTS_IDEM:-$BUILD/liggghts-plugins/styles/liggghts-idem}"
export IDEMFOAM="${IDEMFOAM:-$BUILD/foam-coupler/openfoam/solvers/idemFoam/idemFoam}"
export IDEM_SEGMENT_TOOL="${IDEM_SEGMENT_TOOL:-$BUILD/foam-coupler/launcher/idem-segment}"
export WM_PROJECT_DIR=/usr/share/openfoam OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export IDEM_SOURCE_DIR="$SRC"
for exe in "$LIGGGHTS_IDEM" "$IDEMFOAM" "$IDEM_SEGMENT_TOOL"; do
    [ -x "$exe" ] || { echo "missing $exe (build the project: cmake --build $BUILD)"; exit 2; }
done
OUT="$HERE/results"; mkdir -p "$OUT"
{
    echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
    echo "commit: $(git -C "$SRC" rev-parse --short HEAD)$(git -C "$SRC" diff --quiet HEAD -- foam-coupler liggghts-plugins cases 2>/dev/null || echo ' (+ uncommitted changes)')"
    echo "machine: $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
} > "$OUT/stamp.txt"
cat "$OUT/stamp.txt"
WORK="$(mktemp -d)"; trap 'rm -rf "$WORK"' EXIT
run_case() {  # NAME: cases/NAME (edited by the caller in $WORK/NAME) with idem-run
    local t0=$(date +%s)
    bash "$SRC/foam-coupler/launcher/idem-run" -q "$WORK/$1" > "$WORK/$1.log" 2>&1 \
        || { echo "coupled run of $1 failed:"; tail -n 20 "$WORK/$1.log"; exit 1; }
    echo "$1: coupled run took $(( $(date +%s) - t0 )) s"
}
# 1. single sphere settling: the case as it is, dumped every DEM exchange (1 ms)
cp -r "$SRC/cases/settling-sphere" "$WORK/settling-sphere"
sed -i 's/dump *d all custom 500 /dump          d all custom 100 /' "$WORK/settling-sphere/dem/in.liggghts"
run_case settling-sphere
# 2. packed bed of fixed spheres: three superficial velocities
cp -r "$SRC/cases/packed-bed" "$WORK/packed-bed"
run_case packed-bed
# 2b. the same bed of fixed polyhedra: aligned cubes (box 1 1 1, AR 1.0), edge 2.4 mm on the 3 mm
#     lattice (n = 1 - 8 a^3/(6 mm)^3 = 0.488), drag on the projected area A' from the shapes file
cp -r "$SRC/cases/packed-bed" "$WORK/packed-bed-cubes"
sed -i 's/^set *type 1 diameter 0.003 density 2500/set           type 1 diameter 0.0041569219381653 density 2500\nfix           shapes all polyhedron\/shapes type 1 box 1 1 1 orientation aligned/; s/every 10 timeout 20/every 10 timeout 20 shapes ..\/cfd\/shapes.idem/' "$WORK/packed-bed-cubes/dem/in.liggghts"
sed -i 's/area *sphere;/area              projected;\n    shapes            "shapes.idem";/' "$WORK/packed-bed-cubes/cfd/constant/couplingProperties"
grep -q "polyhedron/shapes" "$WORK/packed-bed-cubes/dem/in.liggghts" && grep -q "area *projected" "$WORK/packed-bed-cubes/cfd/constant/couplingProperties" \
    || { echo "could not make the polyhedra bed"; exit 1; }
run_case packed-bed-cubes
# 2c. single polyhedra AR 0.75, 1.0, 1.5 (the paper's Fig. 7 / Table 1 set-up; a report)
for ar in 0.75 1.0 1.5; do
    bash "$HERE/water-entry/make_case.sh" "$WORK/water-entry-AR$ar" "$ar" 15485863
    run_case "water-entry-AR$ar"
done
# 3. idemFoam without particles = pisoFoam: the integration test does it
if bash "$SRC/tests/integration/idemfoam_pisofoam_cavity/run.sh" > "$WORK/pisofoam.log" 2>&1; then PISO=PASS; else PISO=FAIL; fi
tail -n 6 "$WORK/pisofoam.log" > "$WORK/pisofoam.tail"
/usr/bin/python3 "$HERE/water-entry/analyse.py" "$WORK" "$OUT"
/usr/bin/python3 "$HERE/analyse.py" "$WORK" "$OUT" "$PISO"
