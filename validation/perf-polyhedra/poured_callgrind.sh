#!/bin/bash
# Instruction counts of the poured-bed benchmark's timed part (poured.sh), which callgrind
# repeats exactly whatever else the machine runs: the figure to compare binaries by on a
# shared machine, beside poured.sh's loop and CPU times.
#   bash validation/perf-polyhedra/poured_callgrind.sh RESTART_DIR EXE [EXE ...]
# RESTART_DIR: the work directory of a poured.sh run (its pour_*.restart, *.styles, *.walls).
# Each EXE runs NSTEP (default 100) steps of each scene under callgrind, from the same restarts;
# the table gives LAMMPS_NS::Verlet::run's instructions per particle-step and the ratio to stock
# spheres (stock run with the first EXE). Needs valgrind. About 2 min per polyhedral scene and
# binary on an idle 2-core machine (callgrind runs ~50x slower than native).
# Environment: SCENES (default "stock ar1 ar2"), NSTEP, W (the box side of the poured.sh run, 0.0718), PERF_RESULTS (default results/ here:
# writes poured_callgrind.{md,csv} and its stamp).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
[ $# -ge 2 ] || { echo "usage: poured_callgrind.sh RESTART_DIR EXE [EXE ...]" >&2; exit 2; }
dir="$(cd "$1" && pwd)"; shift
command -v valgrind > /dev/null || { echo "poured_callgrind.sh: valgrind not found (apt-get install valgrind)" >&2; exit 2; }
for exe in "$@"; do [ -x "$exe" ] || { echo "poured_callgrind.sh: '$exe' is not an executable" >&2; exit 2; }; done
NSTEP=${NSTEP:-100}; SCENES=${SCENES:-stock ar1 ar2}
RESULTS=${PERF_RESULTS:-$HERE/results}; mkdir -p "$RESULTS"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
W=${W:-0.0718}  # poured.sh's box side
csv="$RESULTS/poured_callgrind.csv"
echo "scene,executable,grains,steps,instructions,instructions_per_particle_step" > "$csv"
cd "$dir"
bed_of() { case "$1" in stock|sphere) echo stock ;; *) echo "$1" ;; esac; }
kind_of() { case "$1" in stock|sphere) echo "$1" ;; ar*) echo polyhedron ;; esac; }
ar_of() { case "$1" in ar*) echo "${1#ar}" | sed 's/^1$/1.0/; s/^2$/2.0/' ;; *) echo 1.0 ;; esac; }
first=1
for exe in "$@"; do
  for s in $SCENES; do
    [ "$s" = stock ] && [ $first = 0 ] && continue  # stock LIGGGHTS code: once
    out="cg_$(basename "$exe")_$s"
    valgrind --tool=callgrind --callgrind-out-file="$out.cg" "$exe" -in "$HERE/in.poured_time" \
        -var KIND "$(kind_of "$s")" -var AR "$(ar_of "$s")" -var W "$W" \
        -var RESTART "pour_$(bed_of "$s").restart" -var NWARM 0 -var NSTEP "$NSTEP" -var OUT "$out" \
        -var CENSUS 0 -log none > "$out.screen" 2>&1 < /dev/null \
      || { tail -5 "$out.screen" >&2; echo "poured_callgrind.sh: $out failed" >&2; exit 1; }
    n=$(sed -n 's/^Loop time of .* steps with \([0-9]*\) atoms.*/\1/p' "$out.screen" | tail -1)
    ir=$(callgrind_annotate --inclusive=yes "$out.cg" 2> /dev/null | sed -n 's/^ *\([0-9,]*\) .*Verlet::run.*/\1/p' | head -1 | tr -d ,)
    echo "$s,$exe,$n,$NSTEP,$ir,$(awk -v i="$ir" -v n="$n" -v s="$NSTEP" 'BEGIN{printf "%.0f", i/(n*s)}')" >> "$csv"
    echo "$s $(basename "$exe"): $ir instructions in Verlet::run ($n grains, $NSTEP steps)" >&2
  done
  first=0
done
/usr/bin/python3 - "$csv" "$RESULTS/poured_callgrind.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
stock = [float(r["instructions_per_particle_step"]) for r in rows if r["scene"] == "stock"]
with open(sys.argv[2], "w") as f:
    f.write("# perf-polyhedra: instructions of the poured bed's timed part (poured_callgrind.sh)\n\n")
    f.write("| scene | executable | grains | steps | instructions per particle-step | vs stock spheres |\n|---|---|---:|---:|---:|---:|\n")
    for r in rows:
        ratio = float(r["instructions_per_particle_step"]) / stock[0] if stock else float("nan")
        f.write(f"| {r['scene']} | {r['executable']} | {r['grains']} | {r['steps']} | {r['instructions_per_particle_step']} | {ratio:.1f} |\n")
print(open(sys.argv[2]).read())
PY
{ echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"; echo "commit: $(git -C "$ROOT" rev-parse --short HEAD) (tree of this script)";
  for exe in "$@"; do echo "executable: $exe (sha256 $(sha256sum "$exe" | cut -c1-12))"; done
  echo "machine: $(uname -n) $(uname -r), nproc $(nproc)"; echo "restarts: $dir"; echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"; } > "$RESULTS/poured_callgrind_stamp.txt"
