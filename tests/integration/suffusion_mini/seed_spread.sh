#!/bin/bash
# How much the consolidated mini skeleton (spheres, stages 1-2 of cases/suffusion) varies from
# one packing of the same grading to another: stages 1-2 with N insertion seeds (SEED), one rank,
# then the mean and standard deviation of the porosity, the skeleton height and the coordination
# number (2 x grain-grain contacts / grains). This is the yardstick of run.sh's 1+1 vs 2+2 ranks check: split across x, each rank
# inserts its own part of a layer, so 2 ranks build another packing, not a rounded copy.
#   bash tests/integration/suffusion_mini/seed_spread.sh [N (8)] [WORKDIR]
# LIGGGHTS_IDEM: the executable (default liggghts-idem on PATH). About 15 s per seed, idle.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case_dir="$(cd "$here/../../../cases/suffusion" && pwd)"
n="${1:-8}"
work="${2:-$(mktemp -d /tmp/seed_spread.XXXXXX)}"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
# primes > 10000 (LIGGGHTS's seeds); the first is in.suffusion's default
seeds=(86028121 86028157 86028221 86028223 86028259 86028269 86028277 86028301 86028323 86028329
       86028343 86028353)
(( n >= 2 && n <= ${#seeds[@]} )) || { echo "seed_spread: N must be 2..${#seeds[@]} (got $n)" >&2; exit 2; }
for ((k = 0; k < n; ++k)); do
  d="$work/seed${seeds[k]}"; mkdir -p "$d"
  { echo "variable SHAPE index sphere"; echo "variable AR index 1.0"
    echo "variable CASE index $case_dir/dem"; echo "variable OUT index $d"
    echo "variable SEED index ${seeds[k]}"; echo "include $case_dir/dem/in.suffusion"; } > "$d/in.liggghts"
  for s in 1 2; do
    (cd "$d" && "$exe" -in in.liggghts -var FROM $s -var TO $s -log log.stage$s > screen.stage$s 2>&1) \
      || { tail -20 "$d/screen.stage$s"; echo "seed_spread: stage $s failed for seed ${seeds[k]}" >&2; exit 1; }
  done
done
/usr/bin/python3 - "$work" "$case_dir/analysis" <<'EOF'
import sys, glob, os, statistics as st
sys.path.insert(0, sys.argv[2])
from suffusion_io import skeleton_summary
rows = []
for d in sorted(glob.glob(os.path.join(sys.argv[1], "seed*"))):
    k = skeleton_summary(d)
    rows.append((os.path.basename(d)[4:], k["porosity"], k["height_m"], k["coordination_number"]))
print("%-10s %10s %12s %19s" % ("seed", "porosity", "height_m", "coordination_number"))
for r in rows:
    print("%-10s %10.5f %12.6f %19.4f" % r)
for name, k in (("porosity", 1), ("height_m", 2), ("coordination_number", 3)):
    x = [r[k] for r in rows]
    print("%-18s mean %.6g  sd %.3g  (n %d)" % (name, st.mean(x), st.stdev(x), len(x)))
EOF
