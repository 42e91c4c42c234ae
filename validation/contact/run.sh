#!/bin/bash
# Chung & Ooi (2011) contact benchmarks for hertz/mindlin: run all tests + analysis.
#   bash validation/contact/run.sh [--quick]       (from the repository root, or anywhere)
# LIGGGHTS_EXE   executable under test (default: liggghts-idem on PATH, else the build tree)
# LIGGGHTS_STOCK_EXE  stock LIGGGHTS for the comparison (default /usr/bin/liggghts)
# CONTACT_WORKDIR     scratch directory for the runs (default /tmp/contact-runs)
# Writes CSV + PNG per test into validation/contact/results/ and exits non-zero if any
# comparison fails; the last line printed is "N passed, M failed".
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
if [ -z "${LIGGGHTS_EXE:-}" ]; then
  if command -v liggghts-idem >/dev/null 2>&1; then
    LIGGGHTS_EXE="$(command -v liggghts-idem)"
  else
    LIGGGHTS_EXE="$ROOT/build/liggghts-plugins/styles/liggghts-idem"
  fi
fi
if [ ! -x "$LIGGGHTS_EXE" ]; then
  echo "run.sh: executable under test not found: $LIGGGHTS_EXE" >&2
  echo "0 passed, 1 failed"
  exit 1
fi
export LIGGGHTS_EXE
exec /usr/bin/python3 "$HERE/analyse.py" "$@"
