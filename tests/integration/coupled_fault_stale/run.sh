#!/bin/bash
# Fault: a segment left over by a killed earlier run. It is made here the way it happens: the
# DEM side of a first run creates the segment and is killed with SIGKILL before anybody else
# attached, so nobody removes it. Expected:
#   1. the leftover is there and idem-segment status calls its creator dead;
#   2. an idemFoam started now does not attach to it (it waits for a fresh segment);
#   3. the next DEM run detects the stale segment, says it replaced it (naming the dead
#      creator), and the coupled run then completes normally (0.2 s simulated, exit 0 both,
#      the CFD side attached to the new segment, all output intact);
#   4. no segment is left afterwards.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case stale 0.2

start_dem
wait_log "$CASE/dem/log.liggghts" "created segment" "$START" || { echo "FAIL: the first DEM run did not create the segment"; kill_group "$DEM_PID"; exit 1; }
kill -KILL "$DEM_PID"; wait "$DEM_PID" 2>/dev/null; DEAD_PID=$DEM_PID
if [ -e "/dev/shm/${SEG#/}" ]; then ok "leftover segment $SEG of the killed run (pid $DEAD_PID) exists"; else bad "killing the DEM side left no segment: nothing to test"; fi
status="$("$IDEM_SEGMENT_TOOL" status "$SEG" 2>&1)"
if echo "$status" | grep -q "pid $DEAD_PID, dead"; then ok "idem-segment status: $status"; else bad "idem-segment status does not call pid $DEAD_PID dead: $status"; fi
mv "$CASE/dem/log.liggghts" "$CASE/dem/log.liggghts.first"

start_cfd
sleep 1.5
if grep -aq "attached to" "$CASE/cfd/log.idemFoam"; then bad "idemFoam attached to the stale segment"
elif ! kill -0 "$CFD_PID" 2>/dev/null; then bad "idemFoam stopped instead of waiting for a fresh segment"; tail -n 8 "$CASE/cfd/log.idemFoam"
else ok "idemFoam waits and did not attach to the stale segment"; fi

start_dem
wait_exit "$DEM_PID" $((START + 50)); DEM_RC=$RC
wait_exit "$CFD_PID" 20; CFD_RC=$RC
[ "$DEM_RC" = running ] && kill_group "$DEM_PID"; [ "$CFD_RC" = running ] && kill_group "$CFD_PID"
if [ "$DEM_RC" = 0 ] && [ "$CFD_RC" = 0 ]; then ok "the new run completed: DEM exit 0, CFD exit 0"
else bad "the new run failed: DEM exit $DEM_RC, CFD exit $CFD_RC"; tail -n 5 "$CASE/dem/log.liggghts" "$CASE/cfd/log.idemFoam"; fi
expect_message "$CASE/dem/log.liggghts" "DEM replaced the leftover" "created segment .*\\(replaced segment ${SEG//./\\.} .*pid $DEAD_PID, dead"
expect_message "$CASE/cfd/log.idemFoam" "CFD attached to the new segment" "attached to ${SEG//./\\.}"
last="$(cfd_time)"
[ "$last" = 0.2 ] && ok "the CFD side reached endTime 0.2 s" || bad "the CFD side ended at t = $last s, not 0.2 s"
expect_intact both
expect_no_segment
finish_test "a stale segment of a killed run is detected and replaced, never reused"
