#!/bin/bash
# Extreme elastic impacts (E = 1 MPa .. 400 GPa, dt = 1 % and 30 % of the Rayleigh time) through
# liggghts-idem: rebound speed <= incoming (+ Verlet's error), no NaN. About 5 s.
#   bash tests/integration/extremes_liggghts/run.sh
# LIGGGHTS_IDEM: executable under test (default: the build tree's liggghts-idem).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
EXE="${LIGGGHTS_IDEM:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$EXE" ]; then
  echo "extremes_liggghts: FAIL: executable not found: $EXE (set LIGGGHTS_IDEM)" >&2
  exit 1
fi
WORK="$(mktemp -d /tmp/extremes_liggghts.XXXXXX)"
if /usr/bin/python3 "$HERE/check.py" "$EXE" "$WORK"; then
  rm -rf "$WORK"
else
  echo "extremes_liggghts: FAIL (runs kept in $WORK)" >&2
  exit 1
fi
