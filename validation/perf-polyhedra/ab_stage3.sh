#!/usr/bin/env bash
# A/B of two liggghts-idem binaries on the polyhedral suffusion stage 3 (fines in contact with
# a skeleton), side by side on one machine: stages 1-2 once, then stage 3 from the same
# stage-2 files with each binary in turn, REPS times, and the medians of LIGGGHTS's Loop and
# Pair times. The binaries need not give bit-identical trajectories (the stage is chaotic);
# the SUMMARY lines of each run are printed so that the physics can be compared.
#
#   bash validation/perf-polyhedra/ab_stage3.sh OLD_EXE NEW_EXE [REPS] [WORKDIR]
#
# Environment: IDEM_RUN, IDEMFOAM etc. as for cases/suffusion/run.sh; SCALE (mini), NP / NP_CFD
# (1 / 1). About 1 min per stage-3 run at SCALE=mini on the 2-core machine.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
[[ $# -ge 2 ]] || { echo "usage: ab_stage3.sh OLD_EXE NEW_EXE [REPS] [WORKDIR]" >&2; exit 2; }
old="$(readlink -f "$1")"; new="$(readlink -f "$2")"; reps="${3:-3}"
for exe in "$old" "$new"; do [[ -x "$exe" ]] || { echo "ab_stage3: '$exe' is not an executable" >&2; exit 2; }; done
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || { echo "ab_stage3: REPS must be a positive integer (got '$reps')" >&2; exit 2; }
work="${4:-$(mktemp -d /tmp/ab_stage3.XXXXXX)}"; mkdir -p "$work"; work="$(cd "$work" && pwd)"
idemrun="${IDEM_RUN:-$(command -v idem-run || true)}"
[[ -n "$idemrun" && -f "$idemrun" ]] || { echo "ab_stage3: idem-run not found (set IDEM_RUN)" >&2; exit 2; }
export SCALE="${SCALE:-mini}"
# stages 1-2 (and one stage 3) with the new binary: the common starting point
LIGGGHTS_IDEM="$new" SHAPES=polyhedron bash "$root/cases/suffusion/run.sh" "$work/base" > "$work/base.log" 2>&1 \
  || { tail -20 "$work/base.log"; echo "ab_stage3: the base run failed ($work/base.log)" >&2; exit 1; }
out="$work/ab.csv"; echo "binary,rep,loop_s,pair_s" > "$out"
for ((rep = 1; rep <= reps; ++rep)); do
  for v in old new; do
    d="$work/${v}_$rep"; rm -rf "$d"; cp -r "$work/base/polyhedron" "$d"
    sed -i "s#$work/base/polyhedron#$d#g" "$d/dem/in.liggghts"
    exe="$old"; [[ "$v" == new ]] && exe="$new"
    LIGGGHTS_IDEM="$exe" bash "$idemrun" -q -n "${NP:-1}" -m "${NP_CFD:-1}" "$d" > "$d.log" 2>&1 \
      || { tail -20 "$d.log"; echo "ab_stage3: stage 3 with $exe failed ($d.log)" >&2; exit 1; }
    loop=$(grep -a '^Loop time' "$d/dem/log.liggghts" | tail -1 | awk '{print $4}')
    pair=$(grep -a '^Pair  *time' "$d/dem/log.liggghts" | tail -1 | awk -F'= ' '{print $2}' | awk '{print $1}')
    echo "$v,$rep,$loop,$pair" >> "$out"
    echo "$v $rep: loop $loop s, pair $pair s; $(grep -a '^SUMMARY' "$d/dem/log.liggghts" | cut -c1-160)"
  done
done
/usr/bin/python3 - "$out" "$old" "$new" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
med = {v: {k: statistics.median(float(r[k]) for r in rows if r["binary"] == v) for k in ("loop_s", "pair_s")}
       for v in ("old", "new")}
print(f"medians over {len(rows) // 2} runs each: loop {med['old']['loop_s']:.1f} -> {med['new']['loop_s']:.1f} s "
      f"({med['new']['loop_s'] / med['old']['loop_s'] - 1:+.0%}), pair {med['old']['pair_s']:.1f} -> "
      f"{med['new']['pair_s']:.1f} s ({med['new']['pair_s'] / med['old']['pair_s'] - 1:+.0%})")
print(f"old: {sys.argv[2]}\nnew: {sys.argv[3]}")
PY
echo "runs: $work (ab.csv)"
