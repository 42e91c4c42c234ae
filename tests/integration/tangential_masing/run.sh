#!/bin/bash
# hertz/mindlin's tangential laws in a tangential load cycle at constant normal load
# (validation/contact's in/tangential_cycle.in) against theory: Mindlin-Deresiewicz's loop energy
# and force amplitude against Masing's rules, on 1 and 2 MPI ranks; `tangential history`'s
# linear spring against an elastic-perfectly-plastic spring. Asserted in check.py. About 15 s.
#   LIGGGHTS_IDEM=build/liggghts-plugins/styles/liggghts-idem bash tests/integration/tangential_masing/run.sh
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
/usr/bin/python3 "$here/check.py" "$(command -v "$exe" || echo "$exe")" "$work"
