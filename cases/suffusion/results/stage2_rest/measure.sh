#!/usr/bin/env bash
# Stage 2 of the mini suffusion scene, measured per servo chunk (README.md here): the plate's
# mean velocity and force, the coarse grains' kinetic energy, mean speed and mean vertical
# velocity (servo_meas.csv); optionally the contacts of 40 consecutive steps at its end
# (PROBE=1: probe.contacts, analysed by probe.py: how often a contact's type changes and how far
# its point moves per step).
#   bash measure.sh OUTDIR SHAPE AR [NAME VALUE ...]     e.g. bash measure.sh /tmp/m polyhedron 1.0 TCONS 0.4 STOL 0
# Stage 1 runs unless OUTDIR/stage1.restart exists (then only stage 2 runs again from it).
# Environment: LIGGGHTS_IDEM (default liggghts-idem from PATH), PROBE (0), ENERGY (0; N: after
# stage 2, N steps with e = 1 and mu = 0, every step's atoms and contacts dumped and the pair
# contacts' energy balance analysed by energy_probe.py).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="$1" shape="$2" ar="$3"; shift 3
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
mkdir -p "$out"; out="$(cd "$out" && pwd)"
dem="$out/dem"; rm -rf "$dem"; cp -r "$here/../../dem" "$dem"
# the instrumentation: per chunk, f_meas = (ke, mean |v| of the coarse grains, their mean v_z)
/usr/bin/python3 - "$dem" "${PROBE:-0}" "${ENERGY:-0}" <<'PY'
import sys
dem, probe, energy = sys.argv[1], sys.argv[2] == "1", int(sys.argv[3])
p = dem + "/servo_chunks.lmp"; s = open(p).read()
line = 'print "${SERVOSTAGE},${tNow},${zPlate},${fNow},${FS},${phase}" append ${OUT}/servo.csv screen no'
assert line in s
s = s.replace(line, line + '\n  variable keC equal f_meas[1]\n  variable vbC equal f_meas[2]\n  variable vzN equal f_meas[3]\n'
              '  variable vplN equal f_vavg\n'
              '  print "${SERVOSTAGE},${tNow},${zPlate},${fNow},${FS},${phase},${vplN},${keC},${vbC},${vzN}" append ${OUT}/servo_meas.csv screen no')
s = s.replace('fix vavg all ave/time', 'variable spd atom sqrt(vx*vx+vy*vy+vz*vz)\ncompute mspd coarse reduce ave v_spd\n'
              'variable keq equal ke\nvariable vzc equal vcm(coarse,z)\nfix meas all ave/time ${CHUNK} 1 ${CHUNK} v_keq c_mspd v_vzc\nfix vavg all ave/time', 1)
s = s.replace('unfix vavg\nunfix favg', 'unfix vavg\nunfix favg\nunfix meas\nuncompute mspd')
open(p, "w").write(s)
if probe:
    p = dem + "/stage2.lmp"; s = open(p).read()
    anchor = 'if "${ISPOLY} == 1" then "unfix skelvtk"\n'
    cols = " ".join("c_contacts[%d]" % k for k in range(1, 13))
    s = s.replace(anchor, anchor + "dump dp all local 1 ${OUT}/probe.contacts " + cols + "\nrun 40 post no\nundump dp\n")
    open(p, "w").write(s)
if energy:
    p = dem + "/stage2.lmp"; s = open(p).read()
    anchor = 'if "${ISPOLY} == 1" then "unfix skelvtk"\n'
    cols = " ".join("c_contacts[%d]" % k for k in range(1, 13))
    acols = "id mass x y z vx vy vz f_shapes[2] f_shapes[3] f_shapes[4] f_shapes[5] f_shapes[6]"
    s = s.replace(anchor, anchor +
                  "fix m3 all property/global coefficientRestitution peratomtypepair 2 1 1 1 1\n"
                  "fix m4 all property/global coefficientFriction peratomtypepair 2 0 0 0 0\n"
                  "dump de all custom 1 ${OUT}/energy.atoms " + acols + "\n"
                  'dump_modify de format "%d' + " %.17g" * 12 + '"\n'
                  "dump dc all local 1 ${OUT}/energy.contacts " + cols + "\n"
                  'dump_modify dc format "' + " ".join(["%.17g"] * 12) + '"\n'
                  "run %d post no\nundump de\nundump dc\n" % energy)
    open(p, "w").write(s)
PY
{
  echo "variable SHAPE index $shape"; echo "variable AR index $ar"
  echo "variable CASE index $dem"; echo "variable OUT index $out"
  while (( $# )); do echo "variable $1 index $2"; shift 2; done
  echo "include $dem/in.suffusion"
} > "$out/in.measure"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$out"
if [[ ! -f stage1.restart ]]; then
  "$exe" -in in.measure -var FROM 1 -var TO 1 -log log.stage1 > screen.stage1 2>&1
fi
rm -f servo_meas.csv
"$exe" -in in.measure -var FROM 2 -var TO 2 -log log.stage2 > screen.stage2 2>&1
grep -h "^STAGE" screen.stage1 screen.stage2 || true
echo "stage,time,z_plate,force,target,phase,v_plate,ke,mean_speed,mean_vz" > servo_meas.header
[[ "${PROBE:-0}" != 1 ]] || /usr/bin/python3 "$here/probe.py" probe.contacts
[[ "${ENERGY:-0}" == 0 ]] || /usr/bin/python3 "$here/energy_probe.py" energy.atoms energy.contacts
