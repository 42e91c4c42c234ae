#!/usr/bin/env bash
# Runs the fines-through-packing scene; output (log, VTK) in ./output beside this script,
# or in the folder given as the first argument. Extra arguments go to liggghts-idem
# (e.g. -var NFINE 2000). Set NP=2 to run on two MPI ranks.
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
"${launch[@]}" "$exe" -in "$here/in.fines" -var OUT "$out/vtk" -log "$out/log.liggghts" "$@" > "$out/screen.txt" 2>&1 \
  || { tail -20 "$out/screen.txt"; echo "fines-through-packing: liggghts-idem failed (log: $out/screen.txt)" >&2; exit 1; }
grep '^SUMMARY' "$out/screen.txt"
