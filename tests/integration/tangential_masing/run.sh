#!/bin/bash
# hertz/mindlin's tangential laws in a tangential load cycle at constant normal load
# (validation/contact's in/tangential_cycle.in) against theory: Mindlin-Deresiewicz's loop energy
# and force amplitude against Masing's rules, on 1 and 2 MPI ranks; `tangential history`'s
# linear spring against an elastic-perfectly-plastic spring. Asserted in check.py. About 15 s.
#   bash tests/integration/tangential_masing/run.sh
# LIGGGHTS_IDEM: executable under test (default: the build tree's liggghts-idem).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD="${IDEM_BUILD_DIR:-$ROOT/build}"
case "$BUILD" in /*) ;; *) BUILD="$ROOT/$BUILD" ;; esac
EXE="${LIGGGHTS_IDEM:-$BUILD/liggghts-plugins/styles/liggghts-idem}"
if [ ! -x "$EXE" ]; then
  echo "tangential_masing: FAIL: executable not found: $EXE (set LIGGGHTS_IDEM)" >&2
  exit 1
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
WORK="$(mktemp -d /tmp/tangential_masing.XXXXXX)"
if /usr/bin/python3 "$HERE/check.py" "$EXE" "$WORK"; then
  rm -rf "$WORK"
else
  echo "tangential_masing: FAIL (runs kept in $WORK)" >&2
  exit 1
fi
