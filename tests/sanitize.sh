#!/usr/bin/env bash
# The sanitizer build and its tests (CTest label `sanitize`): configures a second build tree
# (build-sanitize) with IDEM_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer, any
# finding aborts the program), builds only the unit tests and liggghts-idem, and runs the tests
# labelled `sanitize`: every unit test and the short polyhedral integration tests of
# IDEM_SANITIZE_TESTS (tests/integration/CMakeLists.txt), 1 and 2 MPI ranks. Run by .ci/run
# after tests/run.sh.
#   bash tests/sanitize.sh                 configure, build, run
#   bash tests/sanitize.sh -R collision    extra arguments go to ctest
# IDEM_SANITIZE_BUILD_DIR (build-sanitize): the build tree. idemFoam is not built (OpenFOAM's
# libraries are uninstrumented and its build alone would take most of CI's budget), so neither
# the foam nor the coupled tests run here.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${IDEM_SANITIZE_BUILD_DIR:-build-sanitize}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# -O2 -g: optimised like the Release build (whose crash the sanitizers are meant to explain),
# with line numbers in the reports.
start=$SECONDS
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIDEM_SANITIZE=ON \
      -DIDEM_BUILD_FOAM=OFF > /dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target idem_core_tests idem_exchange_tests liggghts-idem
built=$SECONDS
ctest --test-dir "$BUILD_DIR" --output-on-failure --timeout 900 -L sanitize "$@"
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s"
