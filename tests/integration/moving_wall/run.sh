#!/usr/bin/env bash
# A moving plane wall (velocity keyword) reaches a sphere at rest 40 mm ahead, farther than the
# neighbour skin: the wall finds it although no neighbour-list build happens meanwhile, and
# throws it ahead: a sphere (wall/hertz/mindlin) at (1 + e) times the wall's speed
# (restitutionMapping exact, e = 0.5: 1.5 m/s, the rebound in the wall's frame); an aligned cube
# (wall/polyhedron, face-on) faster than the wall and at most twice its speed (elastic limit).
# 1 and 2 MPI ranks, the same state on both.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
fails=0
for kind in sphere cube; do
  for np in 1 2; do
    log="out_${kind}_$np"
    mpirun --oversubscribe -np $np "$exe" -in "$here/in.piston" -var KIND $kind -var dir "$here" -log none > "$log" 2>&1 \
      || { tail "$log"; echo "FAIL: $kind on $np ranks did not run"; fails=$((fails + 1)); continue; }
    read -r x v < <(awk '/^FINAL/ {print $2, $3}' "$log")
    echo "$x $v" > "state_${kind}_$np"
    # after 0.06 s the wall is at 0.06 m; the body left it after contact at ~0.04 s
    if [ $kind = sphere ]; then ok="abs($v - 1.5) < 0.01"; want="1.5 m/s"; else ok="1.0 < $v <= 2.0"; want="1 < v <= 2 m/s"; fi
    if /usr/bin/python3 -c "import sys; sys.exit(0 if $ok and $x > 0.065 else 1)"; then
      echo "ok   $kind, $np rank(s): thrown at $v m/s (expected $want), at x = $x m (ahead of the wall at 0.06 m)"
    else
      echo "FAIL $kind, $np rank(s): at x = $x m with $v m/s (expected $want, ahead of the wall at 0.06 m)"
      fails=$((fails + 1))
    fi
  done
  if cmp -s "state_${kind}_1" "state_${kind}_2"; then
    echo "ok   $kind: 1 and 2 ranks give the same state"
  else
    echo "FAIL $kind: 1 and 2 ranks differ: $(cat state_${kind}_1) / $(cat state_${kind}_2)"; fails=$((fails + 1))
  fi
done
exit $((fails > 0))
