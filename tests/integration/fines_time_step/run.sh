#!/usr/bin/env bash
# The main job's time step for its fines is stable (issue 3: in the polyhedral run of
# cases/fines-through-packing one fine was shot out of the domain at step ~17530: wedged under
# load in the skeleton, its contact forces flipped sign every step and grew, the explicit
# integrator's instability at 2e-5 s = 75 % of the fines' Rayleigh time).
# Scene (in.load): three of the main job's polyhedral fines on the floor under a 6.4 g box
# (~0.02 N each), 0.2 s, at the time step the main job uses while fines are present
# (DTFINES of cases/fines-through-packing/in.fines; before that variable existed, its only
# time step). Independent expectations, sampled every 10 steps: nothing leaves the domain, and
# kinetic + rotational + potential energy never exceeds its initial value (gravity does no net
# work, contacts only dissipate or store non-negative elastic energy; 1e-9 for rounding).
# The same checks at 2e-5 s must fail, so the scene does detect the instability, and there
# fix nve/polyhedron must warn that the step exceeds 20 % of the fines' Rayleigh time.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="${IDEM_SOURCE_DIR:-$here/../../..}"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
case_in="$src/cases/fines-through-packing/in.fines"
dt=$(awk '$1=="variable" && $2=="DTFINES" {print $4}' "$case_in")
[[ -z "$dt" ]] && dt=$(awk '$1=="timestep" {print $2; exit}' "$case_in")
[[ -z "$dt" ]] && { echo "FAIL: no time step found in $case_in"; exit 1; }
echo "time step of the main job's fines: $dt s"
for run in "main:$dt" "coarse:2.0e-5"; do
  name="${run%%:*}"; step="${run#*:}"
  "$exe" -in "$here/in.load" -var DT "$step" -log none > "$name.out" 2>&1 \
    || { tail "$name.out"; echo "FAIL: $name (dt $step) did not run"; exit 1; }
done
PYTHONPATH="$here/../check_lib" /usr/bin/python3 - "$dt" <<'PY'
import math, sys
from checks import check, report
def series(name):
    rows, on = [], False
    for line in open(name + ".out"):
        f = line.split()
        if f[:2] == ["Step", "n"]:
            on = True
        elif on and len(f) == 4 and f[0].isdigit():
            rows.append([float(x) for x in f])
        elif on and f[:2] == ["Loop", "time"]:
            on = False
    return rows
def verdict(name):
    rows = series(name)
    e0 = rows[0][2]
    worst = max(rows, key=lambda r: r[2])
    kept = min(r[1] for r in rows)
    vmax = max(r[3] for r in rows if r[1] == 4) if rows else float("nan")
    return rows, e0, worst, kept, vmax
dt = float(sys.argv[1])
# Rayleigh time of the fines (eq. radius 0.3 mm, E 10 MPa, nu 0.3, rho 2650): for the report
G = 1e7 / (2 * 1.3)
TR = math.pi * 3e-4 * math.sqrt(2650 / G) / (0.1631 * 0.3 + 0.8766)
rows, e0, worst, kept, vmax = verdict("main")
print(f"main job's dt {dt:.3g} s = {dt / TR:.0%} of the fines' Rayleigh time {TR:.3g} s; {len(rows)} samples")
check(len(rows) > 1000, f"main: {len(rows)} samples over 0.2 s")
check(kept == 4, f"main: all 4 grains stay in the domain (fewest {kept:.0f})")
check(worst[2] <= e0 * (1 + 1e-9),
      f"main: energy never above the start: max {worst[2]:.9e} J at step {worst[0]:.0f} vs {e0:.9e} J ({worst[2] / e0 - 1:+.2e})")
print(f"info main: fastest fine {vmax:.3f} m/s")
rows, e0, worst, kept, _ = verdict("coarse")
print(f"sensitivity: the same scene at 2e-5 s ({2e-5 / TR:.0%} of T_R), the main job's old step")
check(kept < 4 or worst[2] > e0 * (1 + 1e-9),
      f"coarse: unstable as expected: {4 - kept:.0f} fines lost, energy up to {worst[2] / e0 - 1:+.2e}")
# fix nve/polyhedron's time-step check: a warning at the unstable step, none at the main job's
warned = lambda name: any("WARNING: fix nve/polyhedron: time step" in l for l in open(name + ".out"))
check(warned("coarse"), "coarse: fix nve/polyhedron warns that 2e-5 s exceeds 20 % of the Rayleigh time")
check(not warned("main") or dt > 0.2 * TR, f"main: no time-step warning at {dt:.3g} s")
report("fines_time_step")
PY
