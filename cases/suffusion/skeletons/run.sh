#!/usr/bin/env bash
# The paper's six skeletons (sphere, polyhedra AR 0.5, 0.75, 1.0, 1.5, 2.0) at SCALE=medium,
# stages 1-2 only, over several insertion seeds, then skeletons.py's table and plot (README.md
# here). One cases/suffusion/run.sh per shape and seed (LAST_STAGE=2, one DEM rank each), in its
# own folder OUTDIR/<shape folder>_s<seed>[_twist]; the order is seed by seed (every shape with
# the first seed, then every shape with the second, ...), then the TWIST patch rows, so that a
# partial study is already useful. Resumable: a shape and seed whose stage 2 has ended (the
# stage2_end mark in results/timing.txt) is not run again.
#
#   bash cases/suffusion/skeletons/run.sh OUTDIR
#
# Environment: SEEDS ("86028121 86028157 86028221": insertion seeds, primes > 10000, the first is
# dem/in.suffusion's default), SHAPES (run.sh's tokens, default the six shapes), TWIST_SHAPES
# ("polyhedron:1.0 polyhedron:2.0": rows with `TWIST patch` at the first seed; "" for none),
# JOBS (1: runs at a time, each one process of one rank), SCALE (medium), RESULTS (where
# skeletons.csv/.md/.png go; OUTDIR/analysis), LIGGGHTS_IDEM (passed on to run.sh).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[[ $# == 1 ]] || { echo "skeletons: usage: bash cases/suffusion/skeletons/run.sh OUTDIR" >&2; exit 2; }
mkdir -p "$1"; out="$(cd "$1" && pwd)"
SEEDS="${SEEDS:-86028121 86028157 86028221}"
SHAPES="${SHAPES:-sphere polyhedron:0.5 polyhedron:0.75 polyhedron:1.0 polyhedron:1.5 polyhedron:2.0}"
TWIST_SHAPES="${TWIST_SHAPES-polyhedron:1.0 polyhedron:2.0}"
JOBS="${JOBS:-1}"; SCALE="${SCALE:-medium}"
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "skeletons: JOBS must be a positive whole number (got '$JOBS')" >&2; exit 2; }
for s in $SEEDS; do
  [[ "$s" =~ ^[0-9]+$ ]] && (( s > 10000 )) || { echo "skeletons: SEEDS must be primes > 10000 (got '$s')" >&2; exit 2; }
done

folder() { case "$1" in polyhedron:*) echo "poly_ar${1#polyhedron:}" ;; *) echo "$1" ;; esac; }
# the jobs, in order: "token seed twist"
jobs=()
for seed in $SEEDS; do for tok in $SHAPES; do jobs+=("$tok $seed off"); done; done
first="${SEEDS%% *}"
for tok in $TWIST_SHAPES; do jobs+=("$tok $first patch"); done

run_job() {  # run_job TOKEN SEED TWIST
  local tok="$1" seed="$2" twist="$3" name dir extra=()
  name="$(folder "$tok")"; dir="$out/${name}_s$seed"
  [[ "$twist" == off ]] || { dir="${dir}_twist"; extra=(TWIST "$twist"); }
  if grep -qs '^stage2_end' "$dir/$name/results/timing.txt"; then
    echo "skeletons: $name seed $seed twist $twist: done before ($dir)"; return 0
  fi
  echo "skeletons: $name seed $seed twist $twist: start $(date -u +%H:%M:%S) ($dir)"
  if LAST_STAGE=2 SCALE="$SCALE" SHAPES="$tok" bash "$here/../run.sh" "$dir" SEED "$seed" "${extra[@]}" \
       > "$dir.log" 2>&1; then
    grep -E '^(STAGE2|SKELETON|WARNING)' "$dir.log" | sed "s/^/  /"
  else
    tail -5 "$dir.log"; echo "skeletons: $name seed $seed twist $twist FAILED (log: $dir.log)" >&2; return 1
  fi
}

failed=0; running=0
for j in "${jobs[@]}"; do
  if (( running >= JOBS )); then wait -n || failed=1; running=$((running - 1)); fi
  # shellcheck disable=SC2086
  run_job $j & running=$((running + 1))
done
while (( running > 0 )); do wait -n || failed=1; running=$((running - 1)); done
/usr/bin/python3 "$here/skeletons.py" "$out"/*_s*/ --out "${RESULTS:-$out/analysis}"
exit "$failed"
