#!/usr/bin/env bash
# fix contacthistory/idem under stress: the pair's records reached through cached indices must
# stay right while records are added block by block in the middle of a force sweep, while atom
# slots are copied (atom sorting every 200 steps) and while atoms migrate between 2 ranks.
# Expectation: the pair's history fix predefined with 1 or 3 records per block (a new block for
# most new contacts, inside the sweep) gives bit for bit the final state of the default (4 per
# block), for spheres and polyhedra, on 1 and 2 ranks. A stale cached index would read or write
# another contact's history and change the trajectory.
# The same across runs (in.multirun): short runs that build their neighbour list only at setup,
# the list longer each time; every case must run to the end and 1 record per block must end bit
# for bit where 4 do (checked to fail without 1bdeb9f's reset of the cached build count: the
# runs segfault in Release and stop on a heap-buffer-overflow under tests/sanitize.sh).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
for shape in sphere polyhedron; do
  n=9; [[ "$shape" == polyhedron ]] && n=15
  for np in 1 2; do
    launch=()
    [[ "$np" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
    for cap in 0 1 3; do
      out="${shape}_np${np}_cap$cap"
      "${launch[@]}" "$exe" -in "$here/in.stress" -var dir "$here/../restart" -var SHAPE "$shape" \
          -var N "$n" -var CAP "$cap" -var out "$out" -log none > "$out.out" 2>&1 \
        || { tail "$out.out"; echo "FAIL $out did not run"; exit 1; }
    done
    ref="${shape}_np${np}_cap0.final"
    contacts="$(awk '/^Ave neighs\/atom/ {print $4}' "${shape}_np${np}_cap0.out" | tail -1)"
    for cap in 1 3; do
      cmp -s "$ref" "${shape}_np${np}_cap$cap.final"
      check $(( $? == 0 )) "$shape np $np: $cap record(s) per block ends bit for bit where 4 do (neighbours/atom $contacts)"
    done
  done
done
for shape in sphere polyhedron; do
  n=9; [[ "$shape" == polyhedron ]] && n=15
  for np in 1 2; do
    launch=()
    [[ "$np" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
    for cap in 0 1; do
      out="multirun_${shape}_np${np}_cap$cap"
      "${launch[@]}" "$exe" -in "$here/in.multirun" -var dir "$here/../restart" -var SHAPE "$shape" \
          -var N "$n" -var CAP "$cap" -var out "$out" -log none > "$out.out" 2>&1 \
        || { tail "$out.out"; echo "FAIL $out did not run"; exit 1; }
    done
    cmp -s "multirun_${shape}_np${np}_cap0.final" "multirun_${shape}_np${np}_cap1.final"
    check $(( $? == 0 )) "$shape np $np, short runs with growing lists: 1 record per block ends bit for bit where 4 do"
  done
done
report history_stress
