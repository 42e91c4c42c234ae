#!/usr/bin/env bash
# The polyhedral suffusion stage 3 of two versions of the project, each with its own case
# scripts and binary (an older binary may not know the keywords of today's scripts, which
# ab_stage3.sh needs): the whole mini scene per version, stage 3 with the free skeleton and
# medium's step (FREEZE 0, DT3 1e-5), one after the other, REPS times; prints the stage-3
# DEM CPU time (fix couple/foam's run cost), LIGGGHTS's Loop / Pair / Other times and the
# fines' zones, and writes WORKDIR/stage3_trees.csv.
#
#   bash validation/perf-polyhedra/stage3_trees.sh OLD_TREE OLD_EXE NEW_TREE NEW_EXE [REPS] [WORKDIR]
#
# OLD_TREE / NEW_TREE: checkouts (e.g. `git worktree add --detach /tmp/old 9c36f1d`, built with
# `cmake --build /tmp/old/build --target liggghts-idem`); each tree's cases/suffusion/run.sh and
# foam-coupler/launcher/idem-run are used with its EXE; idemFoam from PATH. About 5-6 min per
# run on the idle 2-core machine.
set -euo pipefail
[[ $# -ge 4 ]] || { echo "usage: stage3_trees.sh OLD_TREE OLD_EXE NEW_TREE NEW_EXE [REPS] [WORKDIR]" >&2; exit 2; }
reps="${5:-1}"; work="${6:-$(mktemp -d /tmp/stage3_trees.XXXXXX)}"
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || { echo "stage3_trees: REPS must be a positive integer (got '$reps')" >&2; exit 2; }
declare -A tree=([old]="$1" [new]="$3") exe=([old]="$2" [new]="$4")
for v in old new; do
  [[ -f "${tree[$v]}/cases/suffusion/run.sh" ]] || { echo "stage3_trees: ${tree[$v]} has no cases/suffusion/run.sh" >&2; exit 2; }
  [[ -x "${exe[$v]}" ]] || { echo "stage3_trees: '${exe[$v]}' is not an executable" >&2; exit 2; }
done
mkdir -p "$work"; out="$work/stage3_trees.csv"
echo "version,rep,dem_cpu_s,loop_s,pair_s,other_s,above_top,inside_skeleton,out_of_bottom" > "$out"
for ((rep = 1; rep <= reps; ++rep)); do
  for v in old new; do
    d="$work/$v$rep"
    LIGGGHTS_IDEM="${exe[$v]}" IDEM_RUN="${tree[$v]}/foam-coupler/launcher/idem-run" SHAPES=polyhedron \
      bash "${tree[$v]}/cases/suffusion/run.sh" "$d" FREEZE 0 DT3 1.0e-5 > "$d.log" 2>&1 \
      || { tail -20 "$d.log"; echo "stage3_trees: the $v run failed ($d.log)" >&2; exit 1; }
    log="$d/polyhedron/dem/log.liggghts"
    cpu=$(grep -a "run cost" "$log" | tail -1 | sed 's/.*CPU time \([0-9.e+-]*\) s.*/\1/')
    times=$(grep -a -A8 '^Loop time' "$log" | tail -9 | awk '/^Loop time/ {l = $4} /^Pair/ {p = $5} /^Other/ {o = $5} END {print l "," p "," o}')
    zones=$(grep -a '^SUMMARY' "$log" | sed 's/.*above_top_filter=\([0-9]*\) inside_skeleton=\([0-9]*\) out_of_bottom=\([0-9]*\).*/\1,\2,\3/')
    echo "$v,$rep,$cpu,$times,$zones" >> "$out"
    echo "$v $rep: stage-3 DEM CPU $cpu s; loop,pair,other $times s; fines above/inside/out $zones"
  done
done
echo "written: $out"
