#!/bin/bash
# Benchmark: pair hertz/mindlin (+ wall/hertz/mindlin) against stock LIGGGHTS 3.8
# `gran model hertz tangential history` (+ wall/gran) on the same settled packing of 5200 spheres.
#   bash validation/benchmark-spheres/run.sh [--strict]
# Settles the packing once (stock model, /usr/bin/liggghts), then times NSTEPS steps of
#   idem      liggghts-idem  + hertz/mindlin        (the style under test)
#   idemhist  liggghts-idem  + hertz/mindlin tangential history (stock's tangential law)
#   stock     liggghts-idem  + gran hertz/history   (the reference, same executable)
#   plain     /usr/bin/liggghts + gran hertz/history (shows the executable itself costs nothing)
# and the walls alone (walls.in: 1600 spheres resting apart on the floor, with and without the
# five walls of each model: walls_* and nowalls_*).
# REPEATS times each, interleaved, one LIGGGHTS at a time, every run under /usr/bin/time -v.
# Cost = LIGGGHTS's own "Loop time" (and "Pair time") / (atoms * steps); the minimum over the
# repeats is reported. Writes results/benchmark.csv (every run) and results/benchmark.md
# (summary table), stamped with date, commit and machine. --strict: exit 1 if a target is
# missed (issue 18: hertz/mindlin <= 1.5x, tangential history <= 1.1x the stock loop cost; the
# walls <= 1.2x stock wall/gran's).
# Environment: LIGGGHTS_IDEM, LIGGGHTS_STOCK (/usr/bin/liggghts), NSTEPS (2000), REPEATS (3),
#              SETTLE_STEPS (20000), BENCH_WORKDIR (a new /tmp directory).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
STRICT=0
[ "${1:-}" = "--strict" ] && STRICT=1
IDEM="${LIGGGHTS_IDEM:-$ROOT/build/liggghts-plugins/styles/liggghts-idem}"
STOCK="${LIGGGHTS_STOCK:-/usr/bin/liggghts}"
NSTEPS="${NSTEPS:-2000}"
REPEATS="${REPEATS:-3}"
SETTLE_STEPS="${SETTLE_STEPS:-20000}"
fail() { echo "benchmark-spheres: FAIL: $1" >&2; exit 1; }
[ -x "$IDEM" ] || fail "liggghts-idem not found: $IDEM (set LIGGGHTS_IDEM)"
[ -x "$STOCK" ] || fail "stock liggghts not found: $STOCK (apt-get install liggghts)"
[ -x /usr/bin/time ] || fail "/usr/bin/time missing (apt-get install time)"
WORK="${BENCH_WORKDIR:-$(mktemp -d /tmp/benchmark-spheres.XXXXXX)}"
mkdir -p "$WORK" "$HERE/results"
cd "$WORK"
# A private copy: the build tree may be relinked by someone else while the benchmark runs.
cp "$IDEM" "$WORK/liggghts-idem" || fail "cannot copy $IDEM"
IDEM_SOURCE="$IDEM"
IDEM="$WORK/liggghts-idem"

echo "benchmark-spheres: work directory $WORK, liggghts-idem copied from $IDEM_SOURCE"
/usr/bin/python3 "$HERE/make_lattice.py" lattice.data || fail "make_lattice.py"
echo "settling 5200 spheres for $SETTLE_STEPS steps (stock model) ..."
"$STOCK" -in "$HERE/settle.in" -var data lattice.data -var dir "$HERE" -var out settled.dump \
  -var nsteps "$SETTLE_STEPS" -log settle.log -screen settle.screen || fail "settling failed (see $WORK/settle.screen)"
/usr/bin/python3 "$HERE/dump2data.py" settled.dump settled.data || fail "dump2data.py"

RUNS="$WORK/runs.csv"
echo "run,model,executable,repeat,atoms,steps,loop_s,pair_s,max_rss_kb,load1" > "$RUNS"
# The walls alone run WALL_STEPS (5 x NSTEPS) steps: 1600 grains make a short loop.
WALL_STEPS=$((5 * NSTEPS))
# run: executable, model, input, steps, extra variables. walls_* / nowalls_*: the walls-alone scene
# (walls.in) with and without the five wall fixes; their difference is the walls' cost.
# idemhist is model idem with stock's tangential law
model_of() { [ "$1" = idemhist ] && echo idem || echo "$1"; }
law_of() { [ "$1" = idemhist ] && echo "-var tangential history"; }
spec() {
  case $1 in
    idem) echo "$IDEM idem bench.in $NSTEPS" ;;
    idemhist) echo "$IDEM idem bench.in $NSTEPS -var tangential history" ;;
    stock) echo "$IDEM stock bench.in $NSTEPS" ;;
    plain) echo "$STOCK stock bench.in $NSTEPS" ;;
    walls_*) echo "$IDEM $(model_of ${1#walls_}) walls.in $WALL_STEPS -var part model $(law_of ${1#walls_})" ;;
    nowalls_*) echo "$IDEM $(model_of ${1#nowalls_}) walls.in $WALL_STEPS -var part pair $(law_of ${1#nowalls_})" ;;
  esac
}
for rep in $(seq 1 "$REPEATS"); do
  for run in idem idemhist stock plain walls_idem walls_idemhist walls_stock nowalls_idem nowalls_idemhist nowalls_stock; do
    read -r exe model input steps extra <<< "$(spec $run)"
    load1="$(cut -d' ' -f1 /proc/loadavg)"
    tag="${run}_${rep}"
    # shellcheck disable=SC2086
    /usr/bin/time -v "$exe" -in "$HERE/$input" -var data settled.data -var dir "$HERE" -var model $model \
      -var nsteps "$steps" $extra -log "$tag.log" -screen "$tag.screen" 2> "$tag.time" \
      || fail "$run run $rep failed (see $WORK/$tag.screen)"
    loop="$(awk '/^Loop time of/ {print $4}' "$tag.screen" | tail -1)"
    atoms="$(sed -n 's/^Loop time of .* with \([0-9]*\) atoms.*/\1/p' "$tag.screen" | tail -1)"
    pair="$(awk '/^Pair  time/ {print $5}' "$tag.screen" | tail -1)"
    rss="$(awk -F': ' '/Maximum resident set size/ {print $2}' "$tag.time")"
    [ -n "$loop" ] && [ -n "$pair" ] && [ -n "$rss" ] || fail "could not read the timings of $tag"
    echo "$run,$model,$exe,$rep,$atoms,$steps,$loop,$pair,$rss,$load1" >> "$RUNS"
    printf '  %-16s repeat %d: loop %8.3f s  pair %8.3f s  max RSS %7d kB  (load %s)\n' "$run" "$rep" "$loop" "$pair" "$rss" "$load1"
  done
done

COMMIT="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
DIRTY="$(git -C "$ROOT" status --porcelain -- liggghts-plugins 2>/dev/null | wc -l)"
status=0
/usr/bin/python3 "$HERE/summarise.py" "$RUNS" "$HERE/results" "$COMMIT" "$DIRTY" || status=$?
cp "$RUNS" "$HERE/results/runs-latest.csv"
if [ $status -eq 2 ] && [ $STRICT -eq 0 ]; then status=0; fi
exit $status
