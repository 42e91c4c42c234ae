#!/usr/bin/env bash
# A grain resting on another grain's face on a slope below the friction angle stays at rest
# (pair polyhedron/hertz/mindlin, FAST narrow phase; docs/pair_polyhedron_hertz_mindlin.md,
# "Contact point"), with `contact_point depth_weighted`: the face contact's single force acts at the depth-weighted centroid of the
# overlap (narrowphase/contact_patch.h, capCentroid), which moves continuously and in proportion
# to the tilt, so the contact does not rock. A 20 x 10 x 5 mm box, aligned, on a frozen
# 39 x 39 x 10 mm plate grain, tilted 2.92 deg (g_x = 0.5 m/s^2), mu = 0.2 (friction angle 11.3 deg).
# Statics: the friction force needed, tan(slope) N, is below mu N, so the box must not move:
# from t = 0.5 s to 1.0 s its mean position moves by less than 1e-8 m (1e-6 of its size; with
# the section's area centroid the contact rocked and the box slid 0.25 mm). The box on 1 and 2
# MPI ranks moves the same. Measured, not checked: a 25-corner grain on the same plate at 10 deg,
# mu = 0.3 (friction angle 16.7 deg), which rests on an edge and still creeps by a few um (it
# slid 49 um before): its contact flips between edge-face (the cap centroid) and vertex-face
# (the vertex, the witness line of the depth's gradient), a jump the cap centroid does not
# remove (docs/pair_polyhedron_hertz_mindlin.md, Restrictions). With `detection exact` (the
# overlap volume's centroid and area-weighted normal, continuous whatever the features) the box
# rests too, the same on 1 and 2 ranks; the grain is measured. The scene:
# ../twisting_friction/in.spin.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
spin="$here/../twisting_friction"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
source "$here/../check_lib/checks.sh"
enter_scratch_dir
run() {  # run NP OUT key=value...
  local np="$1" out="$2"; shift 2
  local launch=() vars=()
  [[ "$np" != 1 ]] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
  local point=depth_weighted
  for kv in "$@"; do
    if [[ "${kv%%=*}" == POINT ]]; then point="${kv#*=}"; else vars+=(-var "${kv%%=*}" "${kv#*=}"); fi
  done
  "${launch[@]}" "$exe" -in "$spin/in.spin" -var dir "$spin" -var OUT "$out" -var FLOOR grain \
      -var TWIST off -var W0 0 -var TEND 1.0 -var NPRINT 100 -var POINT "$point" "${vars[@]}" -log none > "$out.out" 2>&1 \
    || { tail "$out.out"; echo "FAIL $out did not run"; exit 1; }
}
box=(SHAPE="box 2 1 0.5" ALIGN=aligned L=0.0124 MU=0.2 GX=0.5 Z0=0.00251)
grain=(SHAPE="random corners 25 aspectratio 1.0 seed 5" ALIGN=aligned L=0.01 MU=0.3 GX=1.7035 Z0=0.0075)
run 1 box "${box[@]}"
run 1 box_section "${box[@]}" POINT=section
run 2 box_np2 "${box[@]}"
run 1 grain "${grain[@]}"
run 1 box_exact "${box[@]}" DET=exact
run 2 box_exact_np2 "${box[@]}" DET=exact
run 1 grain_exact "${grain[@]}" DET=exact
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - <<'PY'
import numpy as np
from checks import check, report
def motion(name):
    return np.loadtxt(name + ".motion", skiprows=1)
def shift(d, t1=0.5, t2=1.0, span=0.05):
    """between the mean positions over [t1, t1 + span] and [t2 - span, t2] (the means remove
    the settled grain's decaying vibration)"""
    t = d[:, 0]
    a = d[(t >= t1) & (t <= t1 + span), 1:4].mean(0)
    b = d[(t >= t2 - span - 1e-9) & (t <= t2 + 1e-9), 1:4].mean(0)
    return np.linalg.norm(b - a), np.abs(d[t >= t1, 4]).max()
s, v = shift(motion("box"))
check(s < 1e-8, f"box (2.92 deg, mu 0.2) on the plate grain: moves {s:.2e} m from t = 0.5 to 1.0 s "
      f"(max |v_x| {v:.1e} m/s; at rest: < 1e-8 m)")
s, v = shift(motion("box_section"))
check(s > 1e-6, f"control, contact_point section: the same box rocks and slides {s:.2e} m (> 1e-6 m)")
s, v = shift(motion("grain"))
print(f"info 25-corner grain (10 deg, mu 0.3) on the plate grain: moves {s:.2e} m from t = 0.5 to "
      f"1.0 s (max |v_x| {v:.1e} m/s; measured, not checked)")
a, b = motion("box"), motion("box_np2")
check(a.shape == b.shape and np.abs(a - b).max() <= 1e-12 * np.abs(a).max(),
      f"box: 1 and 2 ranks give the same motion (max difference {np.abs(a - b).max():.2e})")
s, v = shift(motion("box_exact"))
check(s < 1e-8, f"detection exact: the box moves {s:.2e} m from t = 0.5 to 1.0 s (at rest: < 1e-8 m)")
a, b = motion("box_exact"), motion("box_exact_np2")
check(a.shape == b.shape and np.abs(a - b).max() <= 1e-12 * np.abs(a).max(),
      f"detection exact: 1 and 2 ranks give the same motion (max difference {np.abs(a - b).max():.2e})")
s, v = shift(motion("grain_exact"))
print(f"info detection exact: the 25-corner grain moves {s:.2e} m from t = 0.5 to 1.0 s "
      f"(max |v_x| {v:.1e} m/s; measured, not checked)")
report("face_contact_rest")
PY
