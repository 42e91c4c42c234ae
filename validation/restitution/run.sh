#!/usr/bin/env bash
# Restitution of N-corner quasi-spheres against a plane (issue 22 item 4): 12 grains per case
# (in/in.impact), N = 8, 25, 100, 200 corners and spheres, friction 0 and 0.2, the wall's
# dashpot `effective` (the default) and `corners`; per grain the rebound and what explains it
# (analyse.py). Writes results/grains.csv (every grain) and results/summary.md (means).
# About 2 min on one core. Usage: bash validation/restitution/run.sh [LIGGGHTS_IDEM]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${1:-${LIGGGHTS_IDEM:-liggghts-idem}}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
runs=()
for mu in 0.0 0.2; do
  "$exe" -in "$here/in/in.impact" -var DIR "$here/in" -var KIND sphere -var NC 0 -var NP 12 -var MU $mu \
      -var MAP tsuji -var LIMIT off -var DASHPOT effective -var TEND 0.05 -var OUT "sphere_mu${mu}_effective" -log none > /dev/null
  runs+=("sphere_mu${mu}_effective")
  for nc in 8 25 100 200; do
    for dashpot in effective corners; do
      out="poly${nc}_mu${mu}_${dashpot}"
      "$exe" -in "$here/in/in.impact" -var DIR "$here/in" -var KIND polyhedron -var NC $nc -var NP 12 \
          -var MU $mu -var MAP tsuji -var LIMIT off -var DASHPOT $dashpot -var TEND 0.05 -var OUT "$out" -log none > /dev/null
      runs+=("$out")
    done
  done
done
mkdir -p "$here/results"
/usr/bin/python3 "$here/analyse.py" "${runs[@]}" > "$here/results/grains.csv"
/usr/bin/python3 "$here/summary.py" "$here/results/grains.csv" \
    "$(date -u +%Y-%m-%dT%H:%MZ)" "$(git -C "$here" rev-parse --short HEAD)" "$(uname -n), $(nproc) cores" \
    > "$here/results/summary.md"
cat "$here/results/summary.md"
