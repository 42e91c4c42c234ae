#!/bin/bash
# Cost of polyhedra against spheres on the same settled scene (issue 3, "Benchmark"):
#   bash validation/perf-polyhedra/run.sh [--quick] [--strict] [--yade] [--scaling]
# Scenes: NX x NX x NZ grains (equivalent diameter 5 mm, E = 10 MPa, dt = 2e-5 s, e = 0.3,
# mu = 0.5) on a lattice in a 5-wall box, settled for NSETTLE steps, then NSTEP timed steps:
# spheres (hertz/mindlin), 25-corner polyhedra AR 1.0 and 2.0 with detection fast, then the
# same packing with detection exact; plus AR 1.0 at half the number of grains (scaling).
# --yade (needs `yade` on PATH, Debian package yade; not installed by setup.sh): iDEM also writes
# the settled AR 1.0 bed (fix vtk/polyhedron) and every scene's true contacts (compute
# pair/idem/local) at the snapshot, then Yade's CGAL polyhedra (yade/bench.py, one thread) are
# timed on that same bed; writes results/yade.{md,csv} and prints iDEM vs Yade.
# --scaling: instead, spheres and AR 1.0 polyhedra (detection fast only) on beds of the same
# height (NZ 20) and NX = SCALING_NX (default 7 10 20 50: 980 to 50 000 grains); writes
# results/scaling.{md,csv,png} (about 40 min on one core for the default sizes).
# --ranks: instead, spheres and AR 1.0 polyhedra (fast only) on one bed (NX = RANKS_NX, default
# 14: 3920 grains) on 1 and on 2 MPI ranks (the same settling and timed steps, the box split in
# two); writes results/ranks.{md,csv}: speed-up and parallel efficiency (about 12 min; needs two
# idle cores).
# Env: LIGGGHTS_EXE (default build tree, copied first), PERF_WORKDIR (new /tmp dir),
# PERF_RESULTS (default results/ here), YADE_NRELAX / YADE_NSTEP (full 100 / 100, quick 50 / 50),
# YADE_VERLET, YADE_TRACE (see yade/bench.py).
# Writes results/benchmark.csv, results/benchmark.md; prints the ratios; exit 1 if a run fails
# (the 5x target is reported, not enforced: pass --strict to enforce it).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
SRC="${LIGGGHTS_EXE:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
[ -x "$SRC" ] || { echo "run.sh: executable not found: $SRC" >&2; exit 1; }
WORK="${PERF_WORKDIR:-$(mktemp -d /tmp/perf-polyhedra.XXXX)}"
RES="${PERF_RESULTS:-$HERE/results}"
mkdir -p "$WORK" "$RES"
cp "$SRC" "$WORK/liggghts-idem"
cp "$HERE"/*.styles "$HERE"/*.walls "$HERE"/*.second "$WORK/"
QUICK=0; STRICT=0; YADE=0; SCALING=0; RANKS=0
for a in "$@"; do
  case "$a" in
    --quick) QUICK=1 ;; --strict) STRICT=1 ;; --yade) YADE=1 ;; --scaling) SCALING=1 ;; --ranks) RANKS=1 ;;
    *) echo "run.sh: unknown option $a (accepted: --quick --strict --yade --scaling --ranks)" >&2; exit 2 ;;
  esac
done
if [ $YADE = 1 ] && ! command -v yade > /dev/null; then
  echo "run.sh --yade: yade not on PATH (apt-get install -y yade)" >&2; exit 1
fi
if [ $QUICK = 1 ]; then NX=8; NZ=8; NXH=6; NSETTLE=4000; NSTEP=200
else NX=10; NZ=20; NXH=7; NSETTLE=12000; NSTEP=1000; fi
cd "$WORK"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown) (+ $(git -C "$ROOT" status --porcelain liggghts-plugins 2>/dev/null | wc -l) uncommitted files under liggghts-plugins/)"
  echo "machine: $(uname -a)"
  echo "nproc: $(nproc); cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "mode: $([ $QUICK = 1 ] && echo quick || echo full)$([ $SCALING = 1 ] && echo ", scaling NX=${SCALING_NX:-7 10 20 50}")$([ $RANKS = 1 ] && echo ", ranks 1 and 2 at NX=${RANKS_NX:-14}"); NX=$NX NZ=$NZ NSETTLE=$NSETTLE NSTEP=$NSTEP"
  if [ $YADE = 1 ]; then echo "yade: $(dpkg-query -W -f '${Version}' yade 2>/dev/null || echo unknown)"; fi
} > "$RES/$([ $SCALING = 1 ] && echo scaling_)$([ $RANKS = 1 ] && echo ranks_)stamp.txt"
LAUNCH=()   # run() under mpirun -np NPR when NPR is set (--ranks)
run() {  # NAME KIND AR NX [SECOND]
  echo "run $1 (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  echo "$1 $(cut -d' ' -f1 /proc/loadavg)" >> loads.txt
  /usr/bin/time -v "${LAUNCH[@]}" ./liggghts-idem -in "$HERE/in.bench" -var KIND "$2" -var AR "$3" -var NX "$4" \
      -var NZ "$NZ" -var NSETTLE "$NSETTLE" -var NSTEP "$NSTEP" -var OUT "$1" -var EXPORT $YADE \
      -var SECOND "${5:-$2.second}" -log none \
      > "$1.screen" 2> "$1.time" || { tail "$1.screen"; echo "run $1 failed"; exit 1; }
}
: > loads.txt
if [ $RANKS = 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  for np in 1 2; do
    LAUNCH=(mpirun --allow-run-as-root -np $np)
    run sphere_np$np sphere 1.0 "${RANKS_NX:-14}"
    run ar1_np$np polyhedron 1.0 "${RANKS_NX:-14}" sphere.second
  done
  /usr/bin/python3 "$HERE/summarise.py" "$WORK" "$RES" --ranks
  exit 0
fi
if [ $SCALING = 1 ]; then
  for nx in ${SCALING_NX:-7 10 20 50}; do
    run sphere_$nx sphere 1.0 $nx
    run ar1_$nx polyhedron 1.0 $nx sphere.second  # fast only (sphere.second has no second pass)
  done
  /usr/bin/python3 "$HERE/summarise.py" "$WORK" "$RES" --scaling
  exit 0
fi
run sphere sphere 1.0 $NX
run ar1 polyhedron 1.0 $NX
run ar2 polyhedron 2.0 $NX
run ar1half polyhedron 1.0 $NXH
if [ $YADE = 1 ]; then  # Yade on the settled AR 1.0 bed of run ar1 (its snapshot step)
  if [ $QUICK = 1 ]; then : "${YADE_NRELAX:=50}" "${YADE_NSTEP:=50}"; else : "${YADE_NRELAX:=100}" "${YADE_NSTEP:=100}"; fi
  echo "run yade (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  echo "yade $(cut -d' ' -f1 /proc/loadavg)" >> loads.txt
  YADE_VTK="ar1_$NSETTLE.vtk" YADE_CONTACTS=ar1.contacts YADE_OUT=yade.out \
  YADE_BOX="$(sed -n 's/^BENCH box \(\S*\) .*/\1/p' ar1.screen)" YADE_NRELAX=$YADE_NRELAX YADE_NSTEP=$YADE_NSTEP YADE_TRACE=${YADE_TRACE:-25} \
      /usr/bin/time -v yade -j1 -n -x "$HERE/yade/bench.py" > yade.screen 2> yade.time < /dev/null \
      || { tail yade.screen yade.time; echo "run yade failed"; exit 1; }
  grep '^YADE' yade.screen >&2
fi
ST=""; [ $STRICT = 1 ] && ST=--strict
/usr/bin/python3 "$HERE/summarise.py" "$WORK" "$RES" $ST
