#!/usr/bin/env bash
# Runs the whole test suite (unit + integration) with CTest. Used by README and .ci/run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${IDEM_BUILD_DIR:-build}
# Open MPI refuses root unless told; the integration tests run mpirun as CI's root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "$BUILD_DIR" --output-on-failure --timeout 900 "$@"
