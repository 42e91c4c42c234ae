#!/bin/bash
# Validation of the polyhedral particles (issue 3): elastic cube drops, box on an incline,
# N-corner quasi-spheres against spheres, packing porosity in the paper's 50 mm cylinder.
#   bash validation/polyhedra/run.sh [--quick]
# LIGGGHTS_EXE   executable under test (default: the build tree's liggghts-idem, copied into
#                the work directory first so that a relink during the run cannot mix binaries)
# POLY_WORKDIR   scratch directory (default: a new /tmp/polyhedra-validation.XXXX)
# ONLY           subset of tests to run, e.g. ONLY=12 (default 1245)
# POLY_RESULTS   results directory (default validation/polyhedra/results)
# Writes CSV + PNG into validation/polyhedra/results/, prints "N passed, M failed" last and
# exits non-zero if any check fails.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
SRC="${LIGGGHTS_EXE:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$SRC" ]; then
  echo "run.sh: executable under test not found: $SRC" >&2
  echo "0 passed, 1 failed"
  exit 1
fi
export POLY_WORKDIR="${POLY_WORKDIR:-$(mktemp -d /tmp/polyhedra-validation.XXXX)}"
mkdir -p "$POLY_WORKDIR"
export POLY_RESULTS="${POLY_RESULTS:-$HERE/results}"
mkdir -p "$POLY_RESULTS"
cp "$SRC" "$POLY_WORKDIR/liggghts-idem"
export LIGGGHTS_EXE="$POLY_WORKDIR/liggghts-idem"
echo "executable: $SRC (copied to $LIGGGHTS_EXE); work directory: $POLY_WORKDIR"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown) (+ $(git -C "$ROOT" status --porcelain liggghts-plugins 2>/dev/null | wc -l) uncommitted files under liggghts-plugins/)"
  echo "machine: $(uname -a)"
  echo "nproc: $(nproc); cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "mode: ${1:-full}"
} > "$POLY_RESULTS/stamp.txt"
exec /usr/bin/python3 "$HERE/validate.py" "$@"
