# Sourced by tests/integration/coupled_*/run.sh: finds liggghts-idem, idemFoam, idem-segment and
# idem-run; copies a case from cases/ into a scratch directory; runs it with idem-run.
set -euo pipefail
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
PY=/usr/bin/python3
SRC="${IDEM_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)}"
BUILD="$PWD/../.."          # CTest runs us in <build>/tests/integration
[ -n "${LIGGGHTS_IDEM:-}" ] || LIGGGHTS_IDEM="$BUILD/liggghts-plugins/styles/liggghts-idem"
[ -n "${IDEMFOAM:-}" ] || IDEMFOAM="$BUILD/foam-coupler/openfoam/solvers/idemFoam/idemFoam"
[ -n "${IDEM_SEGMENT_TOOL:-}" ] || IDEM_SEGMENT_TOOL="$BUILD/foam-coupler/launcher/idem-segment"
for exe in LIGGGHTS_IDEM IDEMFOAM IDEM_SEGMENT_TOOL; do
    if [ ! -x "${!exe}" ]; then echo "SKIPPED: $exe not found (${!exe})"; exit 77; fi
done
export LIGGGHTS_IDEM IDEMFOAM IDEM_SEGMENT_TOOL
IDEM_RUN="$SRC/foam-coupler/launcher/idem-run"
SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/coupled_test.XXXXXX")"
if [ -z "${IDEM_KEEP_TEST_DIR:-}" ]; then trap 'rm -rf "$SCRATCH"' EXIT; else echo "scratch: $SCRATCH"; fi
# copy_case NAME: cases/NAME -> $SCRATCH/NAME
copy_case() { cp -r "$SRC/cases/$1" "$SCRATCH/$1"; echo "$SCRATCH/$1"; }
# run_coupled CASE_DIR [idem-run options]
run_coupled() {
    local c="$1"; shift
    if ! bash "$IDEM_RUN" -q "$@" "$c"; then echo "FAIL: idem-run failed for $c"; exit 1; fi
}
