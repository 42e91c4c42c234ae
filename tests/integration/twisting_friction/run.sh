#!/usr/bin/env bash
# twisting_friction patch (docs/pair_polyhedron_hertz_mindlin.md, docs/fix_wall_polyhedron.md):
# 1. A 10 mm cube resting on a face, spinning about the vertical at W0, on a wall/polyhedron
#    plane and on a frozen plate grain (grain-grain, face-face): it comes to rest in the time
#    Coulomb friction over its face predicts. Theory: a uniformly loaded square face of side s
#    under the weight m g slips with the moment M = mu m g a_sq, a_sq = (sqrt 2 + ln(1 + sqrt 2))/6 s
#    (the mean distance of the face's points from its centre), so the angular momentum falls at
#    the constant rate dL_z/dt = -M and the spin stops at t* = L_z(0) / M. The model's patch is
#    the disc of the face's area (a_mu = 2/3 s/sqrt(pi), 1.7 % below a_sq): the checks allow 3 %.
#    Without the keyword (control) the spin does not slow.
# 2. A 25-corner grain dropped on a 10 degree slope of the plane (mu = 0.3, friction angle
#    16.7 degrees): once settled (0.6 s) it stays at rest over the next 0.6 s (displacement and
#    rotation), where without the keyword it creeps (the control); the same on 1 and 2 ranks.
#    On the plate (grain-grain) the same grain, and a 20 x 10 x 5 mm box, do NOT come to rest,
#    with or without the keyword (the single-point face contact of the pair rocks: measured
#    and printed, not checked; docs/pair_polyhedron_hertz_mindlin.md, Restrictions).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
L=0.0124070  # equivalent diameter of a 10 mm cube: (6/pi)^(1/3) 1 cm
run() {  # run NP OUT key=value...
  local np="$1" out="$2"; shift 2
  local launch=() vars=()
  [[ "$np" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
  for kv in "$@"; do vars+=(-var "${kv%%=*}" "${kv#*=}"); done
  "${launch[@]}" "$exe" -in "$here/in.spin" -var dir "$here" -var OUT "$out" -var ALIGN aligned \
      "${vars[@]}" -log none > "$out.out" 2>&1 || { tail "$out.out"; echo "FAIL $out did not run"; exit 1; }
}
# The cube starts at rest on its face at the Hertz overlap of its weight (no bounce): on the
# plane each of the 4 corners carries m g / 4 with K = 4/3 E* sqrt(L/2); on the plate one
# face-face contact carries m g with R* of eq. 10 (L and the plate's 30 mm). E = 10 MPa, nu = 0.3.
rest() {  # rest FLOOR -> centre height
  /usr/bin/python3 -c "
import math
L, Lp, m, g = $L, 0.03, 2650 * 1e-6, 9.81
E = 1e7 / (2 * (1 - 0.3 ** 2))
R, share = (L / 2, 4) if '$1' == 'wall' else (L * Lp / (2 * (L + Lp)), 1)
print(0.005 - (m * g / share / (4 / 3 * E * math.sqrt(R))) ** (2 / 3))"
}
cube=(SHAPE="box 1 1 1" L=$L W0=20 MU=0.5 GX=0 TEND=0.05 NPRINT=10)
for floor in wall grain; do
  for twist in patch off; do run 1 "spin_${floor}_$twist" "${cube[@]}" FLOOR=$floor TWIST=$twist Z0="$(rest $floor)"; done
done
run 2 spin_grain_patch_np2 "${cube[@]}" FLOOR=grain TWIST=patch Z0="$(rest grain)"
# 10 degrees: g_x = 9.81 sin(10 deg)
slope=(SHAPE="random corners 25 aspectratio 1.0 seed 5" L=0.01 W0=0 MU=0.3 GX=1.7035 Z0=0.0075 TEND=1.2 NPRINT=500)
for twist in patch off; do run 1 "slope_wall_$twist" "${slope[@]}" FLOOR=wall TWIST=$twist; done
run 2 slope_wall_patch_np2 "${slope[@]}" FLOOR=wall TWIST=patch
# grain-grain on a slope: measured, not checked (see analyse.py)
for twist in patch off; do run 1 "slope_grain_$twist" "${slope[@]}" FLOOR=grain TWIST=$twist; done
box=(SHAPE="box 2 1 0.5" L=0.0124 W0=0 MU=0.3 GX=1.7035 Z0=0.00251 TEND=1.2 NPRINT=500)
for floor in wall grain; do run 1 "box_${floor}_patch" "${box[@]}" FLOOR=$floor TWIST=patch; done
/usr/bin/python3 "$here/analyse.py" "$L"
