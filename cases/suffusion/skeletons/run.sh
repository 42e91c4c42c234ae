#!/usr/bin/env bash
# The paper's six skeletons (sphere, polyhedra AR 0.5, 0.75, 1.0, 1.5, 2.0) at SCALE=medium,
# stages 1-2 only, over several insertion seeds, then skeletons.py's table and plot (README.md
# here). One cases/suffusion/run.sh per shape and seed (LAST_STAGE=2, one DEM rank each), in its
# own folder OUTDIR/<shape folder>_s<seed>[_<NAME>-<VALUE>]; the order is seed by seed (every
# shape with the first seed, then every shape with the second, ...), then the VARIANTS rows, so
# that a partial study is already useful. Resumable: a shape and seed whose stage 2 has ended (the
# stage2_end mark in results/timing.txt) is not run again, nor one that another invocation is
# running (OUTDIR/<folder>.running holds its process id); JOBS counts those too, so a second
# invocation on the same OUTDIR (e.g. with more seeds or variants) shares the slots.
#
#   bash cases/suffusion/skeletons/run.sh OUTDIR
#
# Environment: SEEDS ("86028121 86028157 86028221": insertion seeds, primes > 10000, the first is
# dem/in.suffusion's default), SHAPES (run.sh's tokens, default the six shapes), VARIANTS
# ("polyhedron:1.0@TWIST=patch polyhedron:2.0@TWIST=patch": TOKEN@NAME=VALUE, a row of shape TOKEN
# at the first seed with the override NAME VALUE; "" for none),
# JOBS (1: runs at a time, each one process of one rank), SCALE (medium), RESULTS (where
# skeletons.csv/.md/.png go; OUTDIR/analysis), LIGGGHTS_IDEM (passed on to run.sh).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[[ $# == 1 ]] || { echo "skeletons: usage: bash cases/suffusion/skeletons/run.sh OUTDIR" >&2; exit 2; }
mkdir -p "$1"; out="$(cd "$1" && pwd)"
SEEDS="${SEEDS:-86028121 86028157 86028221}"
SHAPES="${SHAPES-sphere polyhedron:0.5 polyhedron:0.75 polyhedron:1.0 polyhedron:1.5 polyhedron:2.0}"
VARIANTS="${VARIANTS-polyhedron:1.0@TWIST=patch polyhedron:2.0@TWIST=patch}"
JOBS="${JOBS:-1}"; SCALE="${SCALE:-medium}"
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "skeletons: JOBS must be a positive whole number (got '$JOBS')" >&2; exit 2; }
for s in $SEEDS; do
  [[ "$s" =~ ^[0-9]+$ ]] && (( s > 10000 )) || { echo "skeletons: SEEDS must be primes > 10000 (got '$s')" >&2; exit 2; }
done

folder() { case "$1" in polyhedron:*) echo "poly_ar${1#polyhedron:}" ;; *) echo "$1" ;; esac; }
# the jobs, in order: "token seed [NAME VALUE]"
jobs=()
for seed in $SEEDS; do for tok in $SHAPES; do jobs+=("$tok $seed"); done; done
first="${SEEDS%% *}"
for v in $VARIANTS; do
  [[ "$v" =~ ^([^@]+)@([A-Z0-9]+)=([^=]+)$ ]] || { echo "skeletons: VARIANTS entries are TOKEN@NAME=VALUE (got '$v')" >&2; exit 2; }
  jobs+=("${BASH_REMATCH[1]} $first ${BASH_REMATCH[2]} ${BASH_REMATCH[3]}")
done

job_dir() {  # job_dir TOKEN SEED [NAME VALUE]
  echo "$out/$(folder "$1")_s$2${3:+_$3-$4}"
}
live() {  # live DIR: another invocation runs DIR (its .running file names a live process)
  [[ -f "$1.running" ]] && kill -0 "$(cat "$1.running")" 2> /dev/null
}
slots_used() {
  local n=0 f
  for f in "$out"/*.running; do [[ -f "$f" ]] && live "${f%.running}" && n=$((n + 1)); done
  echo "$n"
}
run_job() {  # run_job TOKEN SEED [NAME VALUE]
  local tok="$1" seed="$2" name dir what
  name="$(folder "$tok")"; dir="$(job_dir "$@")"; what="$name seed $seed${3:+ $3 $4}"
  echo "skeletons: $what: start $(date -u +%H:%M:%S) ($dir)"
  if LAST_STAGE=2 SCALE="$SCALE" SHAPES="$tok" bash "$here/../run.sh" "$dir" SEED "$seed" "${@:3}" \
       > "$dir.log" 2>&1; then
    grep -E '^(STAGE2|SKELETON|WARNING)' "$dir.log" | sed "s/^/  /"
  else
    tail -5 "$dir.log"; echo "skeletons: $what FAILED (log: $dir.log)" >&2; rm -f "$dir.running"; return 1
  fi
  rm -f "$dir.running"
}

failed=0
for j in "${jobs[@]}"; do
  # shellcheck disable=SC2086
  set -- $j
  dir="$(job_dir "$@")"; name="$(folder "$1")"
  if grep -qs '^stage2_end' "$dir/$name/results/timing.txt"; then echo "skeletons: $name seed $2${3:+ $3 $4}: done before"; continue; fi
  if live "$dir"; then echo "skeletons: $name seed $2${3:+ $3 $4}: run by another invocation"; continue; fi
  while (( $(slots_used) >= JOBS )); do sleep 10; done
  run_job "$@" &
  echo $! > "$dir.running"
done
wait
for j in "${jobs[@]}"; do
  # shellcheck disable=SC2086
  set -- $j
  grep -qs '^stage2_end' "$(job_dir "$@")/$(folder "$1")/results/timing.txt" \
    || { live "$(job_dir "$@")" || { echo "skeletons: $(folder "$1") seed $2${3:+ $3 $4} has no finished stage 2" >&2; failed=1; }; }
done
/usr/bin/python3 "$here/skeletons.py" "$out"/*_s*/ --out "${RESULTS:-$out/analysis}"
exit "$failed"
