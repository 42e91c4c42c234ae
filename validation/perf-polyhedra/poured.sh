#!/bin/bash
# Poured-bed benchmark (issue 17, item 1), beside the lattice one (run.sh):
#   bash validation/perf-polyhedra/poured.sh [--quick] [--memory] [--memory-only] [--strict]
# One invocation, one rank, one run at a time: NP grains (default 2000) of equivalent diameter
# 4 / 5 / 6 mm (a third of the mass each), density 2650, E = 0.1 GPa, nu = 0.3, e = 0.3, mu = 0.2,
# poured by insert/pack into a W x W box with five plane walls under 100 g, dt = 2e-6 s, settled
# (in.poured, writes a restart), then timed from the restart (in.poured_time: NWARM untimed
# steps, a contact census, NSTEP timed steps, a census):
#   stock   stock LIGGGHTS `gran model hertz tangential history` + `wall/gran` (the reference)
#   sphere  iDEM `hertz/mindlin` + `wall/hertz/mindlin`, on the same settled bed as stock
#   spherehist  the same with `tangential history` (stock's tangential law), same bed
#   ar0.5, ar1, ar2  25-corner polyhedra AR 0.5 / 1.0 / 2.0, `polyhedron/hertz/mindlin detection
#           fast` + `wall/polyhedron` + `nve/polyhedron`, each poured and settled in the same box
#           with the same grading and seeds
# --memory: also the memory row (in.poured_memory): NX x NX x NZ = 71 x 71 x 10 = 50 410 grains
#   of the same grading and materials on a loose lattice collapsed under 100 g for MEM_NSTEP
#   steps (ten layers: about the depth of the 2000-grain poured bed, and collapsed within the
#   run), stock spheres, hertz/mindlin spheres and AR 1.0 polyhedra: peak resident set per grain
#   beyond a sphere.
# --memory-only: the memory row alone (keeps the committed poured.{md,csv}).
# --quick: a smoke test (about 45 s of CPU: under a minute idle, 2.5 min at load 7): 400 grains,
#   short settling and timing; writes
#   results/poured_quick*.{md,csv,txt} (the committed full results are kept); with --memory
#   the memory row at 8 x 8 x 8 grains.
# --strict: exit 1 if a target of issue 17 is missed (AR 1.0 <= 8x and AR 2.0 <= 12x stock
#   spheres per particle-step, <= 300 B per grain beyond a sphere); reported either way.
# Environment:
#   LIGGGHTS_EXE    executable (default: the build tree's liggghts-idem; copied to the work dir)
#   POURED_WORKDIR  scratch directory (default a new /tmp/perf-poured.XXXX; kept)
#   PERF_RESULTS    results directory (default results/ here)
#   POURED_RESTARTS a work directory of an earlier run: time its settled beds (NAME.restart)
#                   again instead of pouring (restarts carry no contact history; a binary whose
#                   restart layout changed cannot read them)
#   POURED_SCENES   subset of "stock sphere spherehist ar0.5 ar1 ar2" (the spheres are all
#                   timed on the bed poured by stock)
#   POURED_JOBS     untimed runs (pours, memory rows) at once (default nproc); the timed runs
#                   are one at a time, after them
#   POURED_NP (2000), POURED_W (box side, m; default from NP: twice the bed volume at a solid
#   fraction 0.6 as a cube), POURED_FILL (bounding-sphere volume fraction of the pouring region,
#   0.25), POURED_TSETTLE (settling time after the fall, 0.02 s), POURED_NWARM (1000),
#   POURED_NSTEP (5000), MEM_NX (71), MEM_NZ (10), MEM_NSTEP (4000), MEM_SCENES ("stock sphere ar1")
# Writes results/poured.{md,csv}, results/poured_stamp.txt, with --memory
# results/poured_memory.csv (and its table in poured.md); the scratch keeps every screen,
# /usr/bin/time report, snapshot, contact list and restart.
set -euo pipefail
T_START=$(date +%s)
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
SRC="${LIGGGHTS_EXE:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
[ -x "$SRC" ] || { echo "poured.sh: executable not found: $SRC (build: cmake --build build --target liggghts-idem)" >&2; exit 1; }
QUICK=0; MEMORY=0; TIMING=1; STRICT=0
for a in "$@"; do
  case "$a" in
    --quick) QUICK=1 ;; --memory) MEMORY=1 ;; --memory-only) MEMORY=1; TIMING=0 ;; --strict) STRICT=1 ;;
    *) echo "poured.sh: unknown option $a (accepted: --quick --memory --memory-only --strict)" >&2; exit 2 ;;
  esac
done
for t in /usr/bin/time /usr/bin/python3; do
  [ -x "$t" ] || { echo "poured.sh: needs $t" >&2; exit 1; }
done
if [ $QUICK = 1 ]; then
  NP=${POURED_NP:-400}; TSETTLE=${POURED_TSETTLE:-0.005}; NWARM=${POURED_NWARM:-200}; NSTEP=${POURED_NSTEP:-500}
  MEM_NX=${MEM_NX:-8}; MEM_NZ=${MEM_NZ:-8}; MEM_NSTEP=${MEM_NSTEP:-300}; TAG=poured_quick
else
  NP=${POURED_NP:-2000}; TSETTLE=${POURED_TSETTLE:-0.02}; NWARM=${POURED_NWARM:-1000}; NSTEP=${POURED_NSTEP:-5000}
  MEM_NX=${MEM_NX:-71}; MEM_NZ=${MEM_NZ:-10}; MEM_NSTEP=${MEM_NSTEP:-4000}; TAG=poured
fi
FILL=${POURED_FILL:-0.25}
SCENES="${POURED_SCENES:-stock sphere spherehist ar0.5 ar1 ar2}"
MEM_SCENES="${MEM_SCENES:-stock sphere ar1}"
# box side: a cube of twice the bed volume (mean grain volume of the grading 3 / sum(1/V_i),
# solid fraction 0.6), rounded to 0.1 mm: 71.8 mm for 2000 grains, the bed about half as high
W=${POURED_W:-$(/usr/bin/python3 -c "
import math
v = 3.0 / sum(1.0 / (math.pi / 6 * d ** 3) for d in (0.004, 0.005, 0.006))
print(round((2 * $NP * v / 0.6) ** (1.0 / 3.0), 4))")}
WORK="${POURED_WORKDIR:-$(mktemp -d /tmp/perf-poured.XXXX)}"
RES="${PERF_RESULTS:-$HERE/results}"
mkdir -p "$WORK" "$RES"
WORK="$(cd "$WORK" && pwd)"
# a copy of the executable: a relink during the run cannot mix binaries
cp "$SRC" "$WORK/liggghts-idem"
cp "$HERE"/stock.styles "$HERE"/stock.walls "$HERE"/sphere.styles "$HERE"/sphere.walls \
   "$HERE"/polyhedron.styles "$HERE"/polyhedron.walls "$WORK/"
STAMP="$RES/${TAG}_stamp.txt"; [ $TIMING = 0 ] && STAMP="$RES/${TAG}_memory_stamp.txt"
# asked before the stamp is rewritten (it lies in this repository)
DIRTY="$(git -C "$ROOT" status --porcelain liggghts-plugins 2>/dev/null | wc -l)"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown) (+ $DIRTY uncommitted files under liggghts-plugins/) of the tree of poured.sh"
  echo "executable: $SRC ($(stat -c '%y' "$SRC" | cut -d. -f1), sha256 $(sha256sum "$SRC" | cut -c1-12))"
  echo "machine: $(uname -n) $(uname -r), nproc $(nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "mode: $([ $QUICK = 1 ] && echo quick || echo full)$([ $TIMING = 1 ] && echo ", scenes $SCENES: NP=$NP W=$W FILL=$FILL TSETTLE=$TSETTLE NWARM=$NWARM NSTEP=$NSTEP")$([ $MEMORY = 1 ] && echo ", memory $MEM_SCENES: $MEM_NX x $MEM_NX x $MEM_NZ grains, $MEM_NSTEP steps")"
  [ -n "${POURED_RESTARTS:-}" ] && echo "restarts: $POURED_RESTARTS (not poured again)"
  echo "work directory: $WORK"
} > "$STAMP"
cat "$STAMP" >&2
cd "$WORK"
: >> loads.txt
launch() {  # NAME INPUT VAR VALUE ...: one LIGGGHTS process under /usr/bin/time -v
  local name=$1 input=$2; shift 2
  local vars=()
  while [ $# -ge 2 ]; do vars+=(-var "$1" "$2"); shift 2; done
  echo "$(date -u +%H:%M:%S) run $name (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  echo "$name $(cut -d' ' -f1 /proc/loadavg)" >> loads.txt
  # the screen to a file, not `-screen none` (segfaults together with insert/pack)
  /usr/bin/time -v ./liggghts-idem -in "$HERE/$input" "${vars[@]}" -log none \
      > "$name.screen" 2> "$name.time" < /dev/null \
      || { tail -n 20 "$name.screen" >&2; tail -n 5 "$name.time" >&2; echo "poured.sh: run $name failed" >&2; exit 1; }
}
kind_of() { case "$1" in stock|sphere) echo "$1" ;; spherehist) echo sphere ;; ar*) echo polyhedron ;; esac; }
tang_of() { [ "$1" = spherehist ] && echo history || echo mindlin_deresiewicz; }  # sphere.styles
ar_of() { case "$1" in ar*) echo "${1#ar}" | sed 's/^1$/1.0/; s/^2$/2.0/' ;; *) echo 1.0 ;; esac; }
pour() {  # SCENE: settle a bed (or take it from POURED_RESTARTS)
  local s=$1
  if [ -n "${POURED_RESTARTS:-}" ]; then
    cp "$POURED_RESTARTS/pour_$s.restart" "pour_$s.restart"
    cp "$POURED_RESTARTS/pour_$s.screen" "pour_$s.screen" 2> /dev/null || true
    cp "$POURED_RESTARTS/pour_$s.time" "pour_$s.time" 2> /dev/null || true
    return
  fi
  launch "pour_$s" in.poured KIND "$(kind_of "$s")" AR "$(ar_of "$s")" NP "$NP" W "$W" FILL "$FILL" \
      TSETTLE "$TSETTLE" OUT "pour_$s"
  local n; n="$(sed -n 's/^BENCH settled n \([0-9]*\) .*/\1/p' "pour_$s.screen")"
  [ "$n" = "$NP" ] || { echo "poured.sh: pour_$s settled $n grains, not $NP (insertion failed?)" >&2; exit 1; }
}
timed() {  # SCENE BED
  local s=$1 bed=$2 census=1
  [ "$s" = stock ] && census=0   # stock styles: contacts counted from the snapshot (spheres)
  launch "$s" in.poured_time KIND "$(kind_of "$s")" AR "$(ar_of "$s")" TANG "$(tang_of "$s")" W "$W" \
      RESTART "pour_$bed.restart" NWARM "$NWARM" NSTEP "$NSTEP" OUT "$s" CENSUS $census
}
# Stage 1, untimed (pours, memory rows): POURED_JOBS processes at a time (default nproc);
# longest first. Stage 2, timed: one process at a time, after stage 1 has finished.
JOBS=${POURED_JOBS:-$(nproc)}
PIDS=(); FAILED=0
wait_one() {
  local id=""
  wait -n -p id "${PIDS[@]}" || FAILED=1
  local keep=() p
  for p in "${PIDS[@]}"; do [ "$p" = "$id" ] || keep+=("$p"); done
  PIDS=("${keep[@]}")
}
background() {  # COMMAND ARGS...: in the background, at most JOBS at once
  while [ ${#PIDS[@]} -ge "$JOBS" ]; do wait_one; done
  [ $FAILED = 0 ] || return 0
  ( "$@" ) &
  PIDS+=($!)
}
memory_run() {
  local s=$1 census=1
  [ "$s" = stock ] && census=0
  launch "mem_$s" in.poured_memory KIND "$(kind_of "$s")" AR "$(ar_of "$s")" NX "$MEM_NX" NZ "$MEM_NZ" \
      NSTEP "$MEM_NSTEP" OUT "mem_$s" CENSUS $census
}
for s in $SCENES; do
  case "$s" in stock|sphere|spherehist|ar0.5|ar1|ar2) ;; *) echo "poured.sh: unknown scene $s (stock sphere spherehist ar0.5 ar1 ar2)" >&2; exit 2 ;; esac
done
for s in $MEM_SCENES; do
  case "$s" in stock|sphere|ar0.5|ar1|ar2) ;; *) echo "poured.sh: unknown memory scene $s" >&2; exit 2 ;; esac
done
if [ $MEMORY = 1 ]; then
  for s in $(printf '%s\n' $MEM_SCENES | sort); do background memory_run "$s"; done   # ar* first
fi
if [ $TIMING = 1 ]; then
  for s in ar2 ar0.5 ar1; do
    case " $SCENES " in *" $s "*) background pour "$s" ;; esac
  done
  case " $SCENES " in *" sphere"*|*" stock "*) background pour stock ;; esac
fi
while [ ${#PIDS[@]} -gt 0 ]; do wait_one; done
[ $FAILED = 0 ] || { echo "poured.sh: an untimed run failed (screens in $WORK)" >&2; exit 1; }
if [ $TIMING = 1 ]; then
  for s in $SCENES; do
    case "$s" in
      stock|sphere|spherehist) timed "$s" stock ;;
      *) timed "$s" "$s" ;;
    esac
  done
fi
{
  echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "wall time of the invocation: $(( $(date +%s) - T_START )) s"
} >> "$STAMP"
ARGS=(--poured --tag "$TAG")
[ $TIMING = 0 ] && ARGS+=(--memory-only)
[ $STRICT = 1 ] && ARGS+=(--strict)
/usr/bin/python3 "$HERE/summarise.py" "$WORK" "$RES" "${ARGS[@]}"
