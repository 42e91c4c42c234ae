#!/bin/bash
# Cost of polyhedra against spheres on the same settled scene (issue 3, "Benchmark"):
#   bash validation/perf-polyhedra/run.sh [--quick]
# Scenes: NX x NX x NZ grains (equivalent diameter 5 mm, E = 10 MPa, dt = 2e-5 s, e = 0.3,
# mu = 0.5) on a lattice in a 5-wall box, settled for NSETTLE steps, then NSTEP timed steps:
# spheres (hertz/mindlin), 25-corner polyhedra AR 1.0 and 2.0 with detection fast, then the
# same packing with detection exact; plus AR 1.0 at half the number of grains (scaling).
# Env: LIGGGHTS_EXE (default build tree, copied first), PERF_WORKDIR (new /tmp dir).
# Writes results/benchmark.csv, results/benchmark.md; prints the ratios; exit 1 if a run fails
# (the 5x target is reported, not enforced: pass --strict to enforce it).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
SRC="${LIGGGHTS_EXE:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
[ -x "$SRC" ] || { echo "run.sh: executable not found: $SRC" >&2; exit 1; }
WORK="${PERF_WORKDIR:-$(mktemp -d /tmp/perf-polyhedra.XXXX)}"
mkdir -p "$WORK" "$HERE/results"
cp "$SRC" "$WORK/liggghts-idem"
cp "$HERE"/*.styles "$HERE"/*.walls "$HERE"/*.second "$WORK/"
QUICK=0; STRICT=0
for a in "$@"; do [ "$a" = --quick ] && QUICK=1; [ "$a" = --strict ] && STRICT=1; done
if [ $QUICK = 1 ]; then NX=8; NZ=8; NXH=6; NSETTLE=4000; NSTEP=200
else NX=10; NZ=20; NXH=7; NSETTLE=12000; NSTEP=1000; fi
cd "$WORK"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown) (+ $(git -C "$ROOT" status --porcelain liggghts-plugins 2>/dev/null | wc -l) uncommitted files under liggghts-plugins/)"
  echo "machine: $(uname -a)"
  echo "nproc: $(nproc); cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "mode: $([ $QUICK = 1 ] && echo quick || echo full); NX=$NX NZ=$NZ NSETTLE=$NSETTLE NSTEP=$NSTEP"
} > "$HERE/results/stamp.txt"
run() {  # NAME KIND AR NX
  echo "run $1 (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  echo "$1 $(cut -d' ' -f1 /proc/loadavg)" >> loads.txt
  /usr/bin/time -v ./liggghts-idem -in "$HERE/in.bench" -var KIND "$2" -var AR "$3" -var NX "$4" \
      -var NZ "$NZ" -var NSETTLE "$NSETTLE" -var NSTEP "$NSTEP" -var OUT "$1" -log none \
      > "$1.screen" 2> "$1.time" || { tail "$1.screen"; echo "run $1 failed"; exit 1; }
}
: > loads.txt
run sphere sphere 1.0 $NX
run ar1 polyhedron 1.0 $NX
run ar2 polyhedron 2.0 $NX
run ar1half polyhedron 1.0 $NXH
ST=""; [ $STRICT = 1 ] && ST=--strict
/usr/bin/python3 "$HERE/summarise.py" "$WORK" "$HERE/results" $ST
