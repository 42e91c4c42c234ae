#!/usr/bin/env bash
# Runs the whole test suite (unit + integration) with CTest. Used by README and .ci/run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${IDEM_BUILD_DIR:-build}
# Open MPI refuses root unless told; the integration tests run mpirun as CI's root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Tests labelled `long` (over CI's budget: tests/integration/CMakeLists.txt) only with
# IDEM_LONG_TESTS=1, e.g. `IDEM_LONG_TESTS=1 bash tests/run.sh -L long`.
skip_long=(-LE long); [[ "${IDEM_LONG_TESTS:-0}" == 1 ]] && skip_long=()
ctest --test-dir "$BUILD_DIR" --output-on-failure --timeout 900 "${skip_long[@]}" "$@"
