#!/bin/bash
# Item 4 of issue 20: the cost of a mesh wall against a primitive wall with the same contacts.
# N x N = 400 grains rest on a floor without touching one another (every contact is a wall
# contact); the CPU time of STEPS steps with the primitive zplane, with a flat STL floor
# (coarse: 200 triangles of 22 mm; fine: 3200 of 5.5 mm, grains 4 mm) and with no wall (no
# gravity: the cost of everything but the wall). Wall cost = CPU time - CPU time without it.
#   bash validation/mesh-walls/cost.sh [EXE] [BASE_EXE]
# BASE_EXE (optional): a binary without the mesh feature; the primitive runs are repeated with
# it ("a scene without mesh walls pays nothing"). Writes results/cost.md. CALLGRIND=1 counts
# instructions (valgrind) instead of CPU time, into results/cost_instructions.md: the figure of
# record on a shared machine (STEPS=3000 keeps it to about 15 min). ONLY="sphere cube poly"
# picks rows; OUT=FILE writes the table there instead.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
exe="${1:-$root/build/liggghts-plugins/styles/liggghts-idem}"
base="${2:-}"
steps="${STEPS:-30000}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here"/*.cost .
/usr/bin/python3 "$root/tests/integration/mesh_wall_incline/make_stl.py" coarse.stl -0.11 0.11 -0.11 0.11 10 10
/usr/bin/python3 "$root/tests/integration/mesh_wall_incline/make_stl.py" fine.stl -0.11 0.11 -0.11 0.11 40 40
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
repeats="${REPEATS:-3}"
callgrind="${CALLGRIND:-0}"
only="${ONLY:-}"  # e.g. ONLY="sphere cube": those rows only
cpu() {  # exe shape wall wallstyle stl steps -> user CPU seconds of the whole run, least of $repeats
  local best=1e300          # (CALLGRIND=1: instructions executed, counted by valgrind, one run)
  local args=(-in "$here/in.cost" -var SHAPE "$2" -var WALL "$3" -var WALLSTYLE "$4" -var STL "$5" -var N 20 \
              -var STEPS "$6" -log none -echo none)
  if [ "$callgrind" = 1 ]; then
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" "${args[@]}" > run.out 2> cg.txt \
      || { tail -5 run.out cg.txt >&2; exit 1; }
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p' cg.txt
    return
  fi
  for r in $(seq "$repeats"); do
    /usr/bin/time -f "%U" -o cpu.txt "$1" "${args[@]}" > run.out 2>&1 || { tail -5 run.out >&2; exit 1; }
    best=$(/usr/bin/python3 -c "print(min($best, float(open('cpu.txt').read().split()[-1])))")
  done
  echo "$best"
}
loop() {  # exe shape wall wallstyle stl -> CPU seconds of the timed $steps steps (run minus setup)
  local a b
  a=$(cpu "$1" "$2" "$3" "$4" "$5" "$steps")
  b=$(cpu "$1" "$2" "$3" "$4" "$5" 0)
  if [ "$callgrind" = 1 ]; then /usr/bin/python3 -c "print(f'{($a - $b) / 1e6:.1f}')"; else /usr/bin/python3 -c "print(f'{$a - $b:.3f}')"; fi
}
if [ "$callgrind" = 1 ]; then
  out="${OUT:-$here/results/cost_instructions.md}"; what="instructions executed in the $steps steps on 1 rank [millions] (valgrind --tool=callgrind): those of a run with them minus those of the same run without them (one run each: the count does not depend on the machine's load);"
else
  out="${OUT:-$here/results/cost.md}"; what="CPU time of $steps steps on 1 rank [s]: user CPU of a run with them minus that of the same run without them, each the least of $repeats runs (the machine is shared: CPU time, not wall time);"
fi
mkdir -p "$here/results"
{
  echo "# Mesh wall cost (issue 20, item 4)"
  echo
  echo "date $(date -u '+%Y-%m-%d %H:%M UTC'); commit $(git -C "$root" rev-parse --short HEAD) (+$(git -C "$root" status --porcelain liggghts-plugins | wc -l) uncommitted under liggghts-plugins); machine $(uname -n), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at start"
  echo "command: CALLGRIND=$callgrind STEPS=$steps ONLY='$only' bash validation/mesh-walls/cost.sh $exe${base:+ $base}"
  echo
  echo "400 grains resting on a floor, no grain-grain contact; $what"
  echo "wall cost = cost - cost without the wall."
  echo
  echo "| grains | wall fix | no wall | primitive zplane | mesh, 200 triangles | mesh, 3200 triangles | mesh/primitive wall cost (200 / 3200) |"
  echo "|---|---|---|---|---|---|---|"
} > "$out"
for spec in "sphere hertz/mindlin" "cube polyhedron" "poly polyhedron"; do
  set -- $spec
  case " $only " in *" $1 "*|"  ") ;; *) continue ;; esac
  t0=$(loop "$exe" "$1" none "$2" coarse.stl)
  tp=$(loop "$exe" "$1" plane "$2" coarse.stl)
  tc=$(loop "$exe" "$1" mesh "$2" coarse.stl)
  tf=$(loop "$exe" "$1" mesh "$2" fine.stl)
  /usr/bin/python3 -c "
t0,tp,tc,tf=$t0,$tp,$tc,$tf
print(f'| $1 | wall/$2 | {t0:.3f} | {tp:.3f} | {tc:.3f} | {tf:.3f} | {(tc-t0)/(tp-t0):.2f} / {(tf-t0)/(tp-t0):.2f} |')" >> "$out"
done
if [ -n "$base" ]; then
  {
    echo
    echo "Primitive walls only, this binary against the binary without the mesh feature (\`$base\`), same scene, alternated 3 times:"
    echo
    echo "| grains | wall fix | this binary [s] | without the feature [s] |"
    echo "|---|---|---|---|"
  } >> "$out"
  for spec in "sphere hertz/mindlin" "cube polyhedron"; do
    set -- $spec
    a=""; b=""
    for k in 1 2 3; do a="$a $(loop "$exe" "$1" plane "$2" coarse.stl)"; b="$b $(loop "$base" "$1" plane "$2" coarse.stl)"; done  # each the least of $repeats
    echo "| $1 | wall/$2 |$a |$b |" >> "$out"
  done
fi
cat "$out"
