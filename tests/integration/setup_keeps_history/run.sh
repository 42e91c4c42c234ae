#!/usr/bin/env bash
# A run's setup recomputes the forces but does not advance any contact's tangential history
# (LIGGGHTS's `shearupdate` 0, for both tangential laws): three `run 0` between two runs leave
# the final state bit-identical to the same two runs alone. Spheres (hertz/mindlin +
# wall/hertz/mindlin) and 25-corner polyhedra, the default mindlin_deresiewicz law, settling in
# a box (the contacts stick, unload and slide); 1 and 2 MPI ranks.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
fails=0
for kind in sphere polyhedron; do
  for np in 1 2; do
    for runs in a b; do
      mpirun --oversubscribe -np $np "$exe" -in "$here/in.settle" -var KIND $kind -var RUNS $runs \
        -var dir "$here" -var OUT "${kind}_${np}_$runs.dump" -log none > "${kind}_${np}_$runs.out" 2>&1 \
        || { tail "${kind}_${np}_$runs.out"; echo "FAIL: $kind $runs on $np ranks did not run"; fails=$((fails + 1)); }
    done
    if cmp -s "${kind}_${np}_a.dump" "${kind}_${np}_b.dump"; then
      echo "ok   $kind, $np rank(s): three run 0 between the runs change nothing (final states identical)"
    else
      echo "FAIL $kind, $np rank(s): the run 0 changed the state: $(diff "${kind}_${np}_a.dump" "${kind}_${np}_b.dump" | grep -c '^<') lines differ"
      fails=$((fails + 1))
    fi
  done
done
exit $((fails > 0))
