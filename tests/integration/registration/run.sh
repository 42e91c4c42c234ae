#!/usr/bin/env bash
# liggghts-idem registers its styles at start and again after `clear`, prints the banner, and
# stops bad input with LIGGGHTS's error naming the style, the keyword and what is accepted.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0; failed=0
check() {  # check NAME CONDITION-COMMAND...
  local name="$1"; shift
  if "$@"; then passed=$((passed+1)); echo "ok   $name"; else failed=$((failed+1)); echo "FAIL $name"; fi
}

"$exe" -in "$here/in.clear" -log none > clear.out 2>&1
for style in "pair hertz/mindlin" "pair polyhedron/hertz/mindlin" "fix wall/hertz/mindlin" \
             "fix wall/polyhedron" "fix polyhedron/shapes" "fix nve/polyhedron" "fix vtk/polyhedron"; do
  check "banner names $style" grep -q "^iDEM [0-9.]* styles:.* $style[,]*" clear.out
done
check "two passes around clear" test "$(grep -c '^PASS' clear.out)" = 2
# The sphere must have bounced off the floor (vz > 0) in both passes, with the same result.
check "bounced in both passes, identically" \
  awk '/^PASS/{v[n++]=$4} END{exit !(n==2 && v[0]>0 && v[0]==v[1])}' clear.out

expect_error() {  # expect_error NAME SCRIPT PATTERN
  "$exe" -in "$here/$2" -log none > "$1.out" 2>&1
  local rc=$?
  check "$1: fails" test $rc -ne 0
  check "$1: message" grep -q "$3" "$1.out"
  grep -m1 "ERROR" "$1.out" | sed 's/^/       /'
}
expect_error badkeyword in.badkeyword "pair hertz/mindlin: unknown keyword 'bogus'; accepted: tangential mindlin_deresiewicz|history, limitForce on|off, tangential_damping on|off, restitutionMapping tsuji|exact"
expect_error badprimitive in.badprimitive "fix wall/hertz/mindlin: unknown wall primitive 'zsphere'; accepted: xplane X, yplane Y, zplane Z, zcylinder RADIUS CX CY"
expect_error badvalue in.badvalue "restitutionMapping 'linear' is not accepted; use tsuji or exact"
expect_error badtangential in.badtangential "pair hertz/mindlin: tangential 'linear_spring' is not accepted; use mindlin_deresiewicz or history"
expect_error badtwisting in.badtwisting "pair polyhedron/hertz/mindlin: twisting_friction 'rolling' is not accepted; use off or patch"
expect_error badcontactpoint in.badcontactpoint "pair polyhedron/hertz/mindlin: contact_point 'wobbly' is not accepted; use section or depth_weighted"
expect_error baddashpot in.baddashpot "fix wall/polyhedron: dashpot 'each' is not accepted; use effective or corners"
expect_error dashpotsphere in.dashpotsphere "fix wall/hertz/mindlin: unknown keyword 'dashpot'"
expect_error badmaterial in.badmaterial "pair hertz/mindlin: atom types 1 and 1: poissonsRatio must lie in (-1, 0.5)"
if grep -q "couple/foam" clear.out; then  # built with the coupler
  expect_error badtransport in.badtransport "fix couple/foam: 'transport rdma': unknown transport 'rdma'; accepted: shm mpi"
fi

echo "registration: $passed passed, $failed failed"
test $failed -eq 0
