#!/usr/bin/env bash
# Restitution of polyhedra (issue 22 item 4), pinned where it can be computed exactly: an
# aligned cube thrown face-first at a wall/polyhedron plane, and two aligned cubes thrown face
# to face, e = 0.3 requested (tsuji mapping, limitForce off), no gravity, 0.5 m/s.
# * Pair (face-face): one Hertz contact of the depth, mass m* = m/2: e = e_H(eta) = 0.3, as spheres.
# * Wall: the face's 4 corners are 4 Hertz springs at equal depth d (fix wall/polyhedron); the law
#   sees the depth s = 4^{2/3} d and the normal speed of the load centre, d'. Its force is then
#   4 K d^{3/2} + sqrt 5 eta sqrt(m K) 4^{1/6} d^{1/4} d', i.e. a Hertz contact of stiffness 4K
#   whose damping ratio is eta 4^{-1/3}: e = e_H(eta 4^{-1/3}) = 0.483, not 0.3. Expected values
#   from an independent RK4 solution of X'' = -X^{3/2} - sqrt 5 eta' X^{1/4} X' (restitution =
#   the exit speed; validation/contact/analyse.py's), with eta = -ln e / sqrt(pi^2 + ln^2 e) (eq. 13).
# * Wall with `dashpot corners`: each corner its own dashpot of eq. 7 (the dashpot's stiffness is
#   the corners' 4 K d^{1/2}): e = e_H(eta) = 0.3 again.
# * Spheres of the cube's equivalent diameter (hertz/mindlin, wall/hertz/mindlin): 0.3 for both.
# The same on 2 MPI ranks (the domain split between the colliding cubes).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
run() {  # run NP KIND DASHPOT
  local launch=() out="$2_$3_np$1.out"
  [[ "$1" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$1")
  "${launch[@]}" "$exe" -in "$here/in.face" -var dir "$here" -var KIND "$2" -var DASHPOT "$3" \
      -var V0 0.5 -log none > "$out" 2>&1 || { tail "$out"; echo "FAIL $out did not run"; exit 1; }
  grep '^rebound' "$out" | cut -d' ' -f2-
}
poly="$(run 1 polyhedron effective)"; poly2="$(run 2 polyhedron effective)"; sphere="$(run 1 sphere -)"
corners="$(run 1 polyhedron corners)"; corners2="$(run 2 polyhedron corners)"
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - "$here/../../../validation/contact/analyse.py" "$poly" "$poly2" "$sphere" "$corners" "$corners2" <<'PY'
import importlib.util, math, sys
# the damped Hertz impact (RK4 of X'' = -X^1.5 - sqrt 5 eta X^0.25 X') and eq. 13 of validation/contact
spec = importlib.util.spec_from_file_location("contact_analyse", sys.argv[1])
contact = importlib.util.module_from_spec(spec)
spec.loader.exec_module(contact)
e_hertz = contact.damped_hertz_restitution
eta = contact.tsuji_eta(0.3)
v0 = 0.5
from checks import check, report
(pw, p2, p3), (qw, q2, q3), (sw, s2, s3), (cw, c2, c3), (dw, d2, d3) = [
    [float(x) for x in a.split()] for a in sys.argv[2:7]]
want4 = e_hertz(eta * 4 ** (-1 / 3))
want1 = e_hertz(eta)
check(abs(pw / v0 - want4) < 1e-3, f"cube face-first on the plane: e = {pw / v0:.5f} against e_H(eta 4^-1/3) = {want4:.5f} (4 corner springs)")
check(abs((p3 - p2) / v0 - want1) < 1e-3, f"cube face to face: e = {(p3 - p2) / v0:.5f} against e_H(eta) = {want1:.5f}")
check(abs(sw / v0 - want1) < 1e-3 and abs((s3 - s2) / v0 - want1) < 1e-3,
      f"spheres: e = {sw / v0:.5f} (plane), {(s3 - s2) / v0:.5f} (pair) against {want1:.5f}")
check(abs(cw / v0 - want1) < 1e-3 and (c2, c3) == (p2, p3),
      f"dashpot corners: cube face-first on the plane e = {cw / v0:.5f} against e_H(eta) = {want1:.5f}; face to face unchanged")
check((cw, c2, c3) == (dw, d2, d3), "dashpot corners: 1 and 2 ranks give the same rebound speeds")
check((pw, p2, p3) == (qw, q2, q3), f"1 and 2 ranks: the same rebound speeds ({pw!r} {p2!r} {p3!r} / {qw!r} {q2!r} {q3!r})")
report("polyhedron_restitution")
PY
