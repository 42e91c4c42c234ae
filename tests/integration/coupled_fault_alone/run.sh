#!/bin/bash
# Fault: either program started without the other. The attach timeout is 5 s on both sides in
# A and B (the clock is what they test; it starts once the program is up, so a slow start-up
# does not shorten it), 60 s in C and D.
#   A. liggghts-idem alone: it creates the segment, then must stop after the attach timeout
#      (not before, not much later) with a non-zero exit and a message saying the CFD side
#      never attached, naming the segment and the DEM step; no segment left behind.
#   B. idemFoam alone: it must stop after the attach timeout with a non-zero exit and a message
#      saying the DEM side did not create the segment, naming the segment; nothing in
#      /dev/shm (it never creates one).
#   C. idemFoam told its DEM peer's pid (IDEM_PEER_PID, as idem-run does), and that DEM process
#      exits at start-up (its input file is missing): idemFoam must stop as soon as the peer is
#      gone, well before its 60 s attach timeout, naming the pid.
#   D. the same for the DEM side: liggghts-idem told a CFD peer that exits at start-up (no mesh)
#      creates the segment, must stop well before its 60 s attach timeout naming the pid, and
#      leave no segment.
ATTACH=5
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case alone
LIMIT=$((ATTACH + 3))

echo "--- A. DEM side alone"
start_dem
if wait_log "$CASE/dem/log.liggghts" "created segment" "$START"; then ok "DEM side created $SEG"; else bad "DEM side did not report creating the segment"; fi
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

LONG=60; QUICK=30   # the attach timeout of C and D; the bound within which they must stop
sed -i "s/attachTimeout $ATTACH;/attachTimeout $LONG;/" "$CASE/cfd/constant/couplingProperties"
sed -i "s/ attach $ATTACH/ attach $LONG/" "$CASE/dem/in.liggghts"
grep -q "attachTimeout $LONG;" "$CASE/cfd/constant/couplingProperties" && grep -q " attach $LONG" "$CASE/dem/in.liggghts" \
    || { echo "FAIL: could not set the attach timeouts to $LONG s"; exit 1; }

echo "--- C. CFD side, its DEM peer exits before creating the segment"
(cd "$CASE/dem" && exec setsid "$LIGGGHTS_IDEM" -in missing.in -log none > log.missing 2>&1 < /dev/null) &
PEER=$!
(cd "$CASE/cfd" && IDEM_PEER_PID=$PEER exec setsid "$IDEMFOAM" > log.idemFoam 2>&1 < /dev/null) &
CFD_PID=$!
expect_stop CFD "$CFD_PID" "$QUICK"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "the DEM side \\(pid $PEER, IDEM_PEER_PID\\) exited before creating the exchange segment ${SEG//./\\.}" "FOAM FATAL ERROR"
wait "$PEER" 2>/dev/null
expect_no_segment

echo "--- D. DEM side, its CFD peer exits before attaching"
(cd "$CASE/cfd" && exec setsid "$IDEMFOAM" -case "$CASE/no-such-case" > "$CASE/log.no-case" 2>&1 < /dev/null) &
PEER=$!
(cd "$CASE/dem" && IDEM_PEER_PID=$PEER exec setsid "$LIGGGHTS_IDEM" -in in.liggghts -log none -var segment "$SEG" \
    > log.liggghts 2>&1 < /dev/null) &
DEM_PID=$!
expect_stop DEM "$DEM_PID" "$QUICK"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "the CFD side \\(pid $PEER, IDEM_PEER_PID\\) exited before attaching to segment ${SEG//./\\.}" "DEM step 0"
wait "$PEER" 2>/dev/null
expect_no_segment
finish_test "either side alone stops after the attach timeout, or at once when its named peer exits, with a clear message"
