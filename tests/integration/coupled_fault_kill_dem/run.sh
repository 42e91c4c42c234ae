#!/bin/bash
# Fault: the DEM process (liggghts-idem) is killed with SIGKILL in the middle of a coupled run
# (settling sphere, 3 s simulated, killed after about 0.5 s). Both programs are started by hand,
# not by idem-run, so the CFD side has to find out by itself. Expected (docs/exchange.md):
#   1. idemFoam stops with a non-zero exit within the stall timeout (3 s here; a dead pid is
#      seen within one poll interval, so the limit is not a heartbeat wait);
#   2. its message names the peer (the DEM side, its pid), that it died, and the DEM step;
#   3. no segment is left in /dev/shm (the CFD side unlinks it, nobody else cleans up here);
#   4. the output written so far is intact: the CFD time directories and coupling.csv of both
#      sides completely, the killed DEM side's dump up to its last snapshot.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case kill_dem
start_dem
start_cfd
if ! wait_log "$CASE/cfd/log.idemFoam" '^Time = 0.5$' $((START + 40)); then
    echo "FAIL: the coupled run did not reach t = 0.5 s within $((START + 40)) s"; tail -n 20 "$CASE/cfd/log.idemFoam"
    kill_group "$DEM_PID"; kill_group "$CFD_PID"; exit 1
fi
kill -KILL "$DEM_PID"; wait "$DEM_PID" 2>/dev/null
echo "killed the DEM process (pid $DEM_PID) at CFD time $(cfd_time) s"
expect_stop CFD "$CFD_PID" "$STALL"
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "DEM side rank 0 \\(pid $DEM_PID\\) died" "DEM step [0-9]+" "FOAM FATAL ERROR"
expect_no_segment
expect_intact both dem
finish_test "killing the DEM process stops the CFD side with a clear message"
