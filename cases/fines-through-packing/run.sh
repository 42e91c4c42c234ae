#!/usr/bin/env bash
# Runs the fines-through-packing scene twice, with spheres and with polyhedra of the paper's
# family (aspect ratio AR, default 1.0), and prints both summaries. Output (logs, VTK) in
# ./output beside this script, or in the folder given as the first argument. Extra arguments go
# to liggghts-idem (e.g. -var NFINE 1000). NP=2 runs two MPI ranks; SHAPES="sphere" runs one.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here/output}"; shift || true
mkdir -p "$out"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
launch=()
if [[ "${NP:-1}" != 1 ]]; then
  launch=(mpirun --allow-run-as-root --oversubscribe -np "$NP")
fi
cd "$out"
for shape in ${SHAPES:-sphere polyhedron}; do
  mkdir -p "$out/$shape"
  start=$(date +%s)
  "${launch[@]}" "$exe" -in "$here/in.fines" -var CASE "$here" -var SHAPE "$shape" \
      -var AR "${AR:-1.0}" -var OUT "$out/$shape/vtk" -log "$out/$shape/log.liggghts" "$@" \
      > "$out/$shape/screen.txt" 2>&1 \
    || { tail -20 "$out/$shape/screen.txt"; echo "fines-through-packing: liggghts-idem failed for $shape (log: $out/$shape/screen.txt)" >&2; exit 1; }
  echo "$(grep '^SUMMARY' "$out/$shape/screen.txt") wall_time=$(( $(date +%s) - start )) s"
done
