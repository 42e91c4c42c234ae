#!/bin/bash
# Rotating drum with STL mesh walls, spheres and polyhedra side by side (README.md).
#   [RANKS=2] bash cases/rotating-drum/run.sh [--quick]
# LIGGGHTS_IDEM: the executable (default: the build tree's, else liggghts-idem on PATH)
# Writes output/sphere/ and output/polyhedron/ (VTK of the grains and of the drum mesh for
# ParaView, com.txt, the screen) and results/angle.csv, results/summary.md; with RANKS=N > 1
# (mpirun -np N) output/<kind>_Nranks/ and results/angle_Nranks.csv, results/summary_Nranks.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
exe="${LIGGGHTS_IDEM:-$root/build/liggghts-plugins/styles/liggghts-idem}"
[ -x "$exe" ] || exe="$(command -v liggghts-idem)"
NP=340; TROT=1.5   # 340: what insert/pack fits of the polyhedra's bounding spheres
if [ "${1:-}" = "--quick" ]; then NP=200; TROT=0.6; fi
OMEGA=3.0   # rad/s (Froude number omega^2 R / g = 0.046: rolling regime)
RANKS="${RANKS:-1}"
tag=""; launch=()
if [ "$RANKS" != 1 ]; then
  tag="_${RANKS}ranks"
  launch=(mpirun --allow-run-as-root --oversubscribe -np "$RANKS")
fi
cd "$here"
mkdir -p output
/usr/bin/python3 make_drum_stl.py output/drum.stl 0.05 0.02 64
for kind in sphere polyhedron; do
  out="output/$kind$tag"
  mkdir -p "$out/vtk"
  start=$(date +%s)
  "${launch[@]}" "$exe" -in in.drum -var KIND "$kind" -var NP "$NP" -var L 0.004 -var OMEGA "$OMEGA" -var TFILL 0.4 \
    -var TROT "$TROT" -var STL output/drum.stl -var OUT "$out" -log "$out/log.liggghts" > "$out/screen.txt" 2>&1 \
    || { tail -20 "$out/screen.txt"; exit 1; }
  echo "$kind $(( $(date +%s) - start ))" > "$out/seconds.txt"
done
/usr/bin/python3 "$here/angle.py" "$here" "$OMEGA" "$NP" "$TROT" "$RANKS"
