#!/bin/bash
# Fault: the two sides disagree on the layout of the exchange. Attach timeout 60 s on both sides.
#   A. idemFoam's models need fields the DEM side does not send: 'area projected' needs the
#      orientation and shape template of each particle, fix couple/foam of a sphere run sends
#      neither. idemFoam must stop naming the missing field; the DEM side must learn it through
#      the segment and stop too, at once (well before its 5 s attach timeout), naming the
#      rejection and the reason - not "the CFD side never attached". idemFoam is given
#      the attach timeout to stop (it waits for the DEM program to start and create the segment).
#   B. 'implicit yes' on the CFD side, 'implicit no' on the DEM side (which then sends no
#      exchange coefficient and fluid velocity arrays): both stop at once, both name the missing
#      exchangeCoefficient and the remedy ('implicit yes' on the DEM side).
# Both: non-zero exits, no segment left in /dev/shm.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case layout
FAST=2   # s: the DEM side must stop within this after the CFD side rejected the segment

echo "--- A. CFD models need orientation/shapeId, the DEM side sends spheres only"
sed -i 's/^\( *area *\)sphere;/\1projected;/' "$CASE/cfd/constant/couplingProperties"
grep -q "area *projected;" "$CASE/cfd/constant/couplingProperties" || { echo "FAIL: could not set 'area projected'"; exit 1; }
start_dem; start_cfd
expect_stop CFD "$CFD_PID" "$ATTACH"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "but the chosen models need .*\\(missing orientation\\)" "FOAM FATAL ERROR"
expect_stop DEM "$DEM_PID" "$FAST"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "CFD side \\(pid $CFD_PID\\) rejected segment" "missing orientation" "DEM step 0"
expect_no_segment

echo "--- B. implicit yes (CFD) against implicit no (DEM)"
sed -i 's/^\( *area *\)projected;/\1sphere;/' "$CASE/cfd/constant/couplingProperties"
sed -i 's/implicit yes/implicit no/' "$CASE/dem/in.liggghts"
grep -q "implicit no" "$CASE/dem/in.liggghts" || { echo "FAIL: could not set 'implicit no'"; exit 1; }
start_dem; start_cfd
expect_stop CFD "$CFD_PID" "$ATTACH"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" "missing exchangeCoefficient" "use 'implicit yes' there"
expect_stop DEM "$DEM_PID" "$FAST"
expect_message "$CASE/dem/log.liggghts" "DEM message" "CFD side \\(pid $CFD_PID\\) rejected segment" "missing exchangeCoefficient" "DEM step 0"
expect_no_segment
finish_test "a layout mismatch stops both sides at once with the reason"
