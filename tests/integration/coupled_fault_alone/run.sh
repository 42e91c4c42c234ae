#!/bin/bash
# Fault: either program started without the other. The attach timeout is 5 s on both sides.
#   A. liggghts-idem alone: it creates the segment, then must stop after the attach timeout
#      (not before, not much later) with a non-zero exit and a message saying the CFD side
#      never attached, naming the segment and the DEM step; no segment left behind.
#   B. idemFoam alone: it must stop after the attach timeout with a non-zero exit and a message
#      saying the DEM side did not create the segment, naming the segment; nothing in
#      /dev/shm (it never creates one).
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case alone
LIMIT=$((ATTACH + 3))

echo "--- A. DEM side alone"
start_dem
if wait_log "$CASE/dem/log.liggghts" "created segment" 10; then ok "DEM side created $SEG"; else bad "DEM side did not report creating the segment"; fi
expect_stop DEM "$DEM_PID" "$LIMIT"
awk -v w="$WAITED" -v a="$ATTACH" 'BEGIN { exit !(w >= a - 1) }' \
    && ok "it waited ${WAITED} s, about the attach timeout $ATTACH s" \
    || bad "it gave up after ${WAITED} s, before the attach timeout $ATTACH s"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "CFD side never attached to segment ${SEG//./\\.}" "within 5\\.00 s" "DEM step 0"
expect_no_segment

echo "--- B. CFD side alone"
rm -f "$CASE/dem/settling.dump"
start_cfd
expect_stop CFD "$CFD_PID" "$LIMIT"
awk -v w="$WAITED" -v a="$ATTACH" 'BEGIN { exit !(w >= a - 1) }' \
    && ok "it waited ${WAITED} s, about the attach timeout $ATTACH s" \
    || bad "it gave up after ${WAITED} s, before the attach timeout $ATTACH s"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "DEM side did not create the exchange segment ${SEG//./\\.}" "within attachTimeout 5 s" "FOAM FATAL ERROR"
expect_no_segment
finish_test "either side alone stops after the attach timeout with a clear message"
