#!/usr/bin/env bash
# A 4-point subset of the stability map (validation/stability), checking that its detectors fire
# and do not fire (about 10 s):
#   A. one AR 1 grain bouncing elastically in a box of six wall/polyhedron planes at 0.1 T_R:
#      stable: kinetic energy never above the start by more than 1 %, no NaN, no vertex beyond a
#      wall deeper than 2x the Hertz energy bound, nothing lost, inserted = present; and no
#      time-step warning of fix nve/polyhedron (0.1 < its 20 %);
#   B. the same scene at 3 T_R: must be judged unstable (energy and/or tunnel and/or lost), and
#      fix nve/polyhedron must warn, naming the same Rayleigh time the map computes;
#   C. six fines (1:5) shot at a coarse grain, outlet through the bottom, 0.1 T_R(fine):
#      inserted = present + left through the outlet with at least one through it, none lost,
#      and LIGGGHTS's own count(all) (thermo_modify lost ignore) equal to present;
#   D. binary collision at 0.1 T_R vs its 0.01 T_R reference: stable.
# Independent of the map's own arithmetic: the energy of the dump equals LIGGGHTS's
# c_ke + f_shapes[1] (thermo) to 1e-9, and the vertices the tunnelling criterion reconstructs from
# position + quaternion match fix vtk/polyhedron's last file to 1e-6 of the grain size.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="${IDEM_SOURCE_DIR:-$here/../../..}"
export LIGGGHTS_IDEM="${LIGGGHTS_IDEM:-liggghts-idem}"
command -v "$LIGGGHTS_IDEM" > /dev/null || [ -x "$LIGGGHTS_IDEM" ] || { echo "SKIPPED: no liggghts-idem"; exit 77; }
work="$(mktemp -d /tmp/stability_quick.XXXXXX)"; trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$here/check.py" "$src" "$work"
