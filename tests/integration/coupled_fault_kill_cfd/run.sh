#!/bin/bash
# Fault: the CFD process (idemFoam) is killed with SIGKILL in the middle of a coupled run
# (settling sphere, 3 s simulated, killed after about 0.5 s). Both programs are started by hand,
# not by idem-run, so the DEM side has to find out by itself. Expected (docs/fix_couple_foam.md):
#   1. liggghts-idem stops with a non-zero exit within the stall timeout (3 s here);
#   2. its message names the peer (the CFD side, its pid), that it died, and the DEM step;
#   3. no segment is left in /dev/shm (the DEM side unlinks it);
#   4. the output written so far is intact: the DEM dump and log completely, the killed CFD
#      side's time directories and coupling.csv up to the last complete record.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case kill_cfd
start_dem
start_cfd
if ! wait_log "$CASE/cfd/log.idemFoam" '^Time = 0.5$' $((START + 40)); then
    echo "FAIL: the coupled run did not reach t = 0.5 s within $((START + 40)) s"; tail -n 20 "$CASE/cfd/log.idemFoam"
    kill_group "$DEM_PID"; kill_group "$CFD_PID"; exit 1
fi
kill -KILL "$CFD_PID"; wait "$CFD_PID" 2>/dev/null
echo "killed the CFD process (pid $CFD_PID) at CFD time $(cfd_time) s"
expect_stop DEM "$DEM_PID" "$STALL"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "CFD side rank 0 \\(pid $CFD_PID\\) died" "DEM step [0-9]+" "ERROR"
expect_no_segment
expect_intact both cfd
finish_test "killing the CFD process stops the DEM side with a clear message"
