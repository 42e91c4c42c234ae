#!/bin/bash
# pair hertz/mindlin + fix wall/hertz/mindlin with `tangential history` against stock LIGGGHTS's
# `gran model hertz tangential history` / `wall/gran model hertz tangential history`, in the
# same executable: the same trajectories to rounding (asserted; see check.py). About 20 s.
#   bash tests/integration/stock_tangential_history/run.sh
# LIGGGHTS_IDEM: executable under test (default: the build tree's liggghts-idem).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD="${IDEM_BUILD_DIR:-$ROOT/build}"
case "$BUILD" in /*) ;; *) BUILD="$ROOT/$BUILD" ;; esac
EXE="${LIGGGHTS_IDEM:-$BUILD/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$EXE" ]; then
  echo "stock_tangential_history: FAIL: executable not found: $EXE (set LIGGGHTS_IDEM)" >&2
  exit 1
fi
WORK="$(mktemp -d /tmp/stock_tangential_history.XXXXXX)"
if /usr/bin/python3 "$HERE/check.py" "$EXE" "$WORK"; then
  rm -rf "$WORK"
else
  echo "stock_tangential_history: FAIL (runs kept in $WORK)" >&2
  exit 1
fi
