#!/bin/bash
# The speed/accuracy trade study (issue 6; README.md here). One command:
#     bash validation/tradeoff/run.sh [--quick] [--only=KNOB,KNOB...]
# --quick: 3 settings per knob, small packings (a smoke run, ~10 min); full: ~60 min on one core.
# Writes results/: stamp.txt, <knob>.csv + .png per knob, summary.md, runs.csv.
# Environment: LIGGGHTS_IDEM, IDEMFOAM, IDEM_SEGMENT_TOOL (default: the build tree's),
# TRADE_WORKDIR (scratch, default a new /tmp/tradeoff.XXXX), TRADE_RESULTS, TRADE_NP (grains of
# the packing scene, 200; --quick 60).
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
SRC="$(cd "$HERE/../.." && pwd)"
BUILD="${IDEM_BUILD_DIR:-$SRC/build}"
export LIGGGHTS_IDEM="${LIGGGHTS_IDEM:-$BUILD/liggghts-plugins/styles/liggghts-idem}"
export IDEMFOAM="${IDEMFOAM:-$BUILD/foam-coupler/openfoam/solvers/idemFoam/idemFoam}"
export IDEM_SEGMENT_TOOL="${IDEM_SEGMENT_TOOL:-$BUILD/foam-coupler/launcher/idem-segment}"
export WM_PROJECT_DIR=/usr/share/openfoam OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export IDEM_SOURCE_DIR="$SRC"
# (idemFoam and idem-segment: checked by tradeoff.py when a selected knob runs coupled cases)
[ -x "$LIGGGHTS_IDEM" ] || { echo "run.sh: missing $LIGGGHTS_IDEM (build the project: cmake --build $BUILD)" >&2; exit 2; }
export TRADE_WORKDIR="${TRADE_WORKDIR:-$(mktemp -d /tmp/tradeoff.XXXX)}"
mkdir -p "$TRADE_WORKDIR/dem"
export TRADE_RESULTS="${TRADE_RESULTS:-$HERE/results}"
mkdir -p "$TRADE_RESULTS"
# a copy of the executable: a relink during the run cannot mix binaries
cp "$LIGGGHTS_IDEM" "$TRADE_WORKDIR/liggghts-idem"; export LIGGGHTS_IDEM="$TRADE_WORKDIR/liggghts-idem"
# asked before stamp.txt is rewritten (it lies under validation/ itself)
dirty="$(git -C "$SRC" diff --quiet HEAD -- liggghts-plugins foam-coupler cases validation 2>/dev/null || echo ' (+ uncommitted changes)')"
{
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "commit: $(git -C "$SRC" rev-parse --short HEAD)$dirty"
    echo "machine: $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load at start $(cut -d' ' -f1 /proc/loadavg)"
    echo "mode: ${*:-full}"
} > "$TRADE_RESULTS/stamp.txt"
cat "$TRADE_RESULTS/stamp.txt"
echo "work directory: $TRADE_WORKDIR"
exec /usr/bin/python3 "$HERE/tradeoff.py" "$@"
