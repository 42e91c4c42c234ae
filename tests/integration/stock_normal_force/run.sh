#!/bin/bash
# hertz/mindlin vs stock gran hertz: normal force to rounding with friction off (asserted),
# tangential response with friction on (reported). About 10 s.
#   bash tests/integration/stock_normal_force/run.sh
# LIGGGHTS_IDEM: executable under test (default: the build tree's liggghts-idem).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
EXE="${LIGGGHTS_IDEM:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$EXE" ]; then
  echo "stock_normal_force: FAIL: executable not found: $EXE (set LIGGGHTS_IDEM)" >&2
  exit 1
fi
WORK="$(mktemp -d /tmp/stock_normal_force.XXXXXX)"
if /usr/bin/python3 "$HERE/check.py" "$EXE" "$WORK"; then
  rm -rf "$WORK"
else
  echo "stock_normal_force: FAIL (runs kept in $WORK)" >&2
  exit 1
fi
