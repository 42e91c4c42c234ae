#!/bin/bash
# The same 500-sphere settling scene (pair hertz/mindlin with friction, wall/hertz/mindlin box,
# gravity) on 1 and on 2 MPI ranks, plus a 1-rank run perturbed by ~1e-14 R as the rounding
# yardstick; analyse.py says how they are compared. About 15 s.
#   bash tests/integration/mpi_equivalence/run.sh
# LIGGGHTS_IDEM: executable under test (default: the build tree's liggghts-idem).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
EXE="${LIGGGHTS_IDEM:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$EXE" ]; then
  echo "mpi_equivalence: FAIL: executable not found: $EXE (set LIGGGHTS_IDEM)" >&2
  exit 1
fi
if ! command -v mpirun >/dev/null 2>&1; then
  echo "mpi_equivalence: FAIL: mpirun not found (openmpi-bin)" >&2
  exit 1
fi
WORK="$(mktemp -d /tmp/mpi_equivalence.XXXXXX)"
cd "$WORK"
NSTEPS=15000
EVERY=100
fail() { echo "mpi_equivalence: FAIL: $1 (runs kept in $WORK)" >&2; exit 1; }
/usr/bin/python3 "$HERE/make_data.py" scene.data || fail "make_data.py"
/usr/bin/python3 "$HERE/make_data.py" yardstick.data 1e-17 || fail "make_data.py"
common=(-in "$HERE/in.settle" -var nsteps $NSTEPS -var every $EVERY)
"$EXE" "${common[@]}" -var data scene.data -var px 1 -var out a.dump -log a.log -screen a.screen \
  || fail "1-rank run exited with $? (see a.screen)"
mpirun --allow-run-as-root --oversubscribe -np 2 "$EXE" "${common[@]}" -var data scene.data \
  -var px 2 -var out b.dump -log b.log -screen b.screen || fail "2-rank run failed (see b.screen)"
"$EXE" "${common[@]}" -var data yardstick.data -var px 1 -var out c.dump -log c.log -screen c.screen \
  || fail "yardstick run failed (see c.screen)"
if /usr/bin/python3 "$HERE/analyse.py" a.dump b.dump c.dump a.screen b.screen; then
  cd / && rm -rf "$WORK"
else
  fail "comparison"
fi
