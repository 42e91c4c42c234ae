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
#   the exit speed), with eta = -ln e / sqrt(pi^2 + ln^2 e) (eq. 13).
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
/usr/bin/python3 - "$poly" "$poly2" "$sphere" "$corners" "$corners2" <<'PY'
import math, sys
def e_hertz(eta):
    c, h, x, v = math.sqrt(5.0) * eta, 1e-4, 0.0, 1.0
    acc = lambda x, v: 0.0 if x <= 0 else -x ** 1.5 - c * x ** 0.25 * v
    for step in range(10 ** 7):
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + h / 2 * k1v, acc(x + h / 2 * k1x, v + h / 2 * k1v)
        k3x, k3v = v + h / 2 * k2v, acc(x + h / 2 * k2x, v + h / 2 * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        xn, vn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if step and xn <= 0:
            return -(v + x / (x - xn) * (vn - v))
        x, v = xn, vn
eta = -math.log(0.3) / math.sqrt(math.pi ** 2 + math.log(0.3) ** 2)
v0, fails = 0.5, 0
def check(ok, text):
    global fails
    print(("ok   " if ok else "FAIL ") + text); fails += not ok
(pw, p2, p3), (qw, q2, q3), (sw, s2, s3), (cw, c2, c3), (dw, d2, d3) = [
    [float(x) for x in a.split()] for a in sys.argv[1:6]]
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
print("polyhedron_restitution: " + ("all checks passed" if not fails else f"{fails} check(s) failed"))
sys.exit(1 if fails else 0)
PY
