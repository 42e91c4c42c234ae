#!/bin/bash
# Fault: the DEM process stalls (SIGSTOP: alive, but no heartbeat) in the middle of a coupled
# run. Expected: idemFoam stops once the stall timeout (3 s) has passed, not earlier than
# about that and not much later, with a non-zero exit and a message naming the DEM side, its
# pid, "stalled" and the DEM step; no segment left; the CFD output intact. The stopped DEM
# process is then resumed: it must find the CFD side gone (failed) and stop with a non-zero
# exit and a message too, instead of hanging.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case stall
start_dem
start_cfd
if ! wait_log "$CASE/cfd/log.idemFoam" '^Time = 0.3$' $((START + 40)); then
    echo "FAIL: the coupled run did not reach t = 0.3 s within $((START + 40)) s"; kill_group "$DEM_PID"; kill_group "$CFD_PID"; exit 1
fi
kill -STOP "$DEM_PID"
echo "stopped the DEM process (pid $DEM_PID, SIGSTOP) at CFD time $(cfd_time) s"
expect_stop CFD "$CFD_PID" $((STALL + 4))
awk -v w="$WAITED" -v s="$STALL" 'BEGIN { exit !(w >= s - 0.5) }' \
    && ok "it waited ${WAITED} s, at least about the stall timeout $STALL s" \
    || bad "it gave up after ${WAITED} s, before the stall timeout $STALL s"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "DEM side rank 0 \\(pid $DEM_PID\\) stalled" "no heartbeat for" "DEM step [0-9]+"
expect_intact cfd
kill -CONT "$DEM_PID"
expect_stop DEM "$DEM_PID" 10
expect_message "$CASE/dem/log.liggghts" "resumed DEM message" "CFD side rank 0 .*(failed|died)" "DEM step [0-9]+"
expect_no_segment
finish_test "a stalled DEM process stops the CFD side after the stall timeout"
