#!/usr/bin/env bash
# Cost of the filter plate as an STL mesh for polyhedra at rest on it: in.energy's 64 grains with
# e = 0.3, mu = 0.3 (most come to rest on the bars or against the rims within the run), 100 000
# steps of 1e-6 s on the plate and on a flat STL sheet, one after the other in one invocation;
# prints each run's loop time, the walls' share (LIGGGHTS's Other) and the peak memory.
#   bash validation/mesh-walls/plate_energy/cost.sh [LIGGGHTS_IDEM]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${1:-${LIGGGHTS_IDEM:-liggghts-idem}}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
IDEM_PLATE_WORK="$work" bash "$here/run.sh" --setup-only "$exe"
for w in 1 2; do
  /usr/bin/time -f "%M" -o "$work/mem$w" "$exe" -in "$here/in.energy" -log "$work/log$w" -var WALL $w \
    -var PLATESTL "$work/plate.stl" -var FLATSTL "$work/flat.stl" -var GRAINS "$work/grains.lmp" \
    -var E 0.3 -var MU 0.3 -var DT 1e-6 -var STEPS 100000 -var NPRINT 10000 -var ENERGY "$work/e$w" > /dev/null
  loop=$(grep -a "Loop time of .* 100000 steps" "$work/log$w" | awk '{print $4}')
  other=$(grep -a -A8 "Loop time of .* 100000 steps" "$work/log$w" | awk '/^Other/ {print $5}')
  echo "$([[ $w == 1 ]] && echo 'filter plate (STL)' || echo 'flat STL sheet'): loop $loop s, walls and integration (Other) $other s, peak memory $(cat "$work/mem$w") kB"
done
