#!/bin/bash
# Stability map (README.md here). One command:
#     bash validation/stability/run.sh [--quick]     (full: about 10 min on one core; --quick: about 2 min)
# Sweeps aspect ratio, corner count, stiffness, time step / Rayleigh time, impact speed, size
# ratio, packing and the coupling interval (coupled with idemFoam through idem-run), judges every
# run by named criteria (energy growth, NaN, tunnelling, lost particles; particle conservation)
# and writes into results/ (results-quick/ with --quick): runs.csv (every run: knobs, criterion
# values, verdict), map.txt (a table per sweep), one PNG per 2-D sweep, stamp.txt.
# Executables: LIGGGHTS_IDEM, IDEMFOAM, IDEM_RUN from the environment, else from PATH / the tree.
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
SRC="$(cd "$HERE/../.." && pwd)"
export LIGGGHTS_IDEM="${LIGGGHTS_IDEM:-$(command -v liggghts-idem || echo "$SRC/build/liggghts-plugins/styles/liggghts-idem")}"
export IDEMFOAM="${IDEMFOAM:-$(command -v idemFoam || echo "$SRC/build/foam-coupler/openfoam/solvers/idemFoam/idemFoam")}"
export IDEM_SEGMENT_TOOL="${IDEM_SEGMENT_TOOL:-$(command -v idem-segment || echo "$SRC/build/foam-coupler/launcher/idem-segment")}"
export IDEM_RUN="${IDEM_RUN:-$SRC/foam-coupler/launcher/idem-run}"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for exe in "$LIGGGHTS_IDEM" "$IDEMFOAM" "$IDEM_SEGMENT_TOOL"; do
    [ -x "$exe" ] || { echo "missing $exe (build and install the project: bash setup.sh)"; exit 2; }
done
OUT="$HERE/results"; QUICK=""
if [ "${1:-}" = "--quick" ]; then OUT="$HERE/results-quick"; QUICK="--quick"; fi
mkdir -p "$OUT"
{
    echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
    echo "commit: $(git -C "$SRC" rev-parse --short HEAD)$(git -C "$SRC" diff --quiet HEAD -- foam-coupler liggghts-plugins cases validation/stability 2>/dev/null || echo ' (+ uncommitted changes)')"
    echo "machine: $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
    echo "mode: ${QUICK:-full}"
} > "$OUT/stamp.txt"
cat "$OUT/stamp.txt"
WORK="$(mktemp -d /tmp/stab-run.XXXXXX)"; trap 'rm -rf "$WORK"' EXIT
t0=$(date +%s)
/usr/bin/python3 "$HERE/stability.py" $QUICK --out "$OUT" --work "$WORK"
echo "wall time: $(( $(date +%s) - t0 )) s" | tee -a "$OUT/stamp.txt"
