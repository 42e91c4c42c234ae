# Sourced by tests/integration/idemfoam_*/run.sh: finds idemFoam, sets the OpenFOAM run-time
# environment, makes a scratch directory, and offers run_foam (log + fail loudly).
set -euo pipefail
export IDEM_TEST_LIB="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export PYTHONDONTWRITEBYTECODE=1
PY=/usr/bin/python3                 # Debian's python3 (numpy); see PLATFORM.md

if [ -z "${IDEMFOAM:-}" ]; then
    # CTest runs us in <build>/tests/integration
    for cand in "$PWD/../../foam-coupler/openfoam/solvers/idemFoam/idemFoam" \
                "${IDEM_BUILD_DIR:-/nonexistent}/foam-coupler/openfoam/solvers/idemFoam/idemFoam"; do
        if [ -x "$cand" ]; then IDEMFOAM="$(cd "$(dirname "$cand")" && pwd)/idemFoam"; break; fi
    done
fi
if [ -z "${IDEMFOAM:-}" ] || [ ! -x "$IDEMFOAM" ]; then
    echo "SKIPPED: idemFoam not found (set IDEMFOAM=/path/to/idemFoam or build target idemFoam)"
    exit 77
fi
for tool in blockMesh foamDictionary; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (apt-get install openfoam)"; exit 1; }
done

SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/idemfoam_test.XXXXXX")"
if [ -z "${IDEM_KEEP_TEST_DIR:-}" ]; then trap 'rm -rf "$SCRATCH"' EXIT; else echo "scratch: $SCRATCH"; fi

# run_foam CASE APP [ARGS...]: run in CASE, log to CASE/log.APP, fail with the log tail.
run_foam() {
    local case="$1" app="$2"; shift 2
    local name; name="$(basename "$app")"
    if ! (cd "$case" && "$app" "$@" > "log.$name" 2>&1); then
        echo "FAIL: $name failed in $case; last lines of its log:"
        tail -n 30 "$case/log.$name"
        exit 1
    fi
}
