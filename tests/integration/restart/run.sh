#!/usr/bin/env bash
# write_restart / read_restart carry everything a run needs: positions and velocities
# (LIGGGHTS), and iDEM's own per-atom state: polyhedron shape, size, orientation and angular
# momentum (fix polyhedron/shapes) and the contact histories of the pair and of every wall
# (fix contacthistory/idem). Expectation: a run continued from a restart file ends in exactly
# the state of the uninterrupted run (same binary, same decomposition: the same operations in
# the same order), for spheres and polyhedra, on 1 and on 2 MPI ranks. Control: continuing
# from write_data (which holds neither orientations nor histories) must end elsewhere, so the
# comparison can fail. Also: a restart continued with other shape templates stops with an
# error naming both.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
run() {  # run NP INPUT OUT SHAPE [FROM]
  local launch=()
  [[ "$1" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$1")
  "${launch[@]}" "$exe" -in "$here/$2" -var dir "$here" -var SHAPE "$4" -var out "$3" \
      -var FROM "${5:-1}" -var HALF "${HALF:-0}" -var SPLITX "${SPLITX:-0}" -log none > "$3.$2.${5:-x}.out" 2>&1
}
differ() { /usr/bin/python3 "$here/compare.py" "$1" "$2"; }  # prints dx dv domega, or "atoms differ"
for shape in sphere polyhedron twisting; do
  for np in 1 2; do
    out="${shape}_np$np"
    run "$np" in.first "$out" "$shape" || { tail "$out".in.first.x.out; echo "FAIL $out: first part did not run"; exit 1; }
    run "$np" in.second "$out" "$shape" 1 || { tail "$out".in.second.1.out; echo "FAIL $out: restart did not run"; exit 1; }
    read -r dx dv dw <<< "$(differ "$out.final" "$out.from1.final")"
    check "$(/usr/bin/python3 -c "print(int($dx <= 1e-12 and $dv <= 1e-12 and $dw <= 1e-9))" 2>/dev/null || echo 0)" \
      "$out: restarted run ends where the uninterrupted one does (max |dx| $dx m, |dv| $dv m/s, |domega| $dw 1/s; limits 1e-12, 1e-12, 1e-9)"
    grep -q "Resetting per-atom state of Fix idem_pair_history" "$out.in.second.1.out"
    check $(( $? == 0 )) "$out: the pair's contact history was read back"
    if [[ "$np" == 1 ]]; then
      run 1 in.second "$out" "$shape" 0
      result="$(differ "$out.final" "$out.from0.final")"
      read -r dx dv dw <<< "$result"
      check "$(/usr/bin/python3 -c "print(int('differ' in '$result' or $dx > 1e-9))" 2>/dev/null || echo 0)" \
        "$out control: continuing from write_data ends elsewhere ($result)"
    fi
  done
done
# HALF: on 2 ranks split across x, every grain right of a wall at x = 0, so rank 0 holds none and
# rank 1 every contact. LAMMPS sizes each atom's row of restart data from rank 0's
# maxsize_restart(): before 2026-12-13 contacthistory/idem returned its rank-local maximum, and
# reading such a file overran the rows (stopped with "holds 10 history values per contact",
# or worse). The restarted run must again end where the uninterrupted one does.
for shape in sphere polyhedron twisting; do
  out="${shape}_half_np2"
  HALF=1 run 2 in.first "$out" "$shape" || { tail "$out".in.first.x.out; echo "FAIL $out: first part did not run"; exit 1; }
  grep -q "2 by 1 by 1 MPI processor grid" "$out.in.first.x.out"
  check $(( $? == 0 )) "$out: the ranks split across x (2 by 1 by 1)"
  HALF=1 run 2 in.second "$out" "$shape" 1; rc=$?
  err="$(grep -a -m1 -E "ERROR|Aborted|Segmentation" "$out.in.second.1.out" | cut -c1-120)"
  check $(( rc == 0 )) "$out: the restart file written on 2 ranks, one of them empty, is read back${err:+ (exit $rc: $err)}"
  read -r dx dv dw <<< "$(differ "$out.final" "$out.from1.final" 2>/dev/null)"
  check "$(/usr/bin/python3 -c "print(int($dx <= 1e-12 and $dv <= 1e-12 and $dw <= 1e-9))" 2>/dev/null || echo 0)" \
    "$out: restarted run ends where the uninterrupted one does (max |dx| ${dx:-?} m, |dv| ${dv:-?} m/s, |domega| ${dw:-?} 1/s)"
done
# Written on 1 rank, continued on 2 split across x. On one rank a contact between two local
# atoms keeps one record (the lower tag's); the file must still give each atom of a pair its
# record, or the atoms of pairs that the new ranks split lose their tangential history (the
# spheres then end ~1e-6 m elsewhere: seen with the partner records left out). The canonical
# pair order makes 1 and 2 ranks compute the same bits, so the run ends exactly where the
# uninterrupted 1-rank run does.
for shape in sphere polyhedron twisting; do
  out="${shape}_np1"
  SPLITX=1 run 2 in.second "$out" "$shape" 1 || { tail "$out".in.second.1.out; echo "FAIL $out: restart on 2 ranks did not run"; exit 1; }
  grep -q "2 by 1 by 1 MPI processor grid" "$out.in.second.1.out"
  check $(( $? == 0 )) "$out on 2 ranks: the ranks split across x (2 by 1 by 1)"
  read -r dx dv dw <<< "$(differ "$out.final" "$out.from1.final" 2>/dev/null)"
  check "$(/usr/bin/python3 -c "print(int($dx <= 1e-12 and $dv <= 1e-12 and $dw <= 1e-9))" 2>/dev/null || echo 0)" \
    "$out: written on 1 rank, continued on 2, ends where the uninterrupted 1-rank run does (max |dx| ${dx:-?} m, |dv| ${dv:-?} m/s, |domega| ${dw:-?} 1/s)"
done
# the shape list of the continuing run differs from the restart file's
sed 's/aspectratio 1.5/aspectratio 1.2/' "$here/polyhedron.styles" > other.styles
cp "$here/in.styles" "$work/in.styles"
"$exe" -in "$here/in.second" -var dir "$work" -var SHAPE other -var out polyhedron_np1 -var FROM 1 \
    -log none > other.out 2>&1
grep -q "ERROR: fix polyhedron/shapes shapes: the shape templates differ from those in the restart file" other.out
check $(( $? == 0 )) "other shape templates after read_restart: $(grep ERROR other.out | cut -c1-110)..."
report restart
