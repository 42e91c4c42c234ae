#!/bin/bash
# Fault, transport mpi: the CFD process (idemFoam) is killed with SIGKILL in the middle of a coupled
# run (settling sphere, 3 s simulated, killed at t = 0.5 s), both programs in one MPMD job started
# by hand (not by idem-run). Expected (docs/exchange.md, "transport mpi"):
#   1. the job ends with a non-zero exit within 15 s (mpirun stops the DEM process itself);
#   2. mpirun's message names the killed process: world rank 1 (the CFD program), its pid, signal 9;
#   3. the output written so far is intact: the DEM dump and log, the CFD time directories and
#      coupling.csv up to the last complete record.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case mpi_kill_cfd
start_mpmd
if ! wait_log "$CASE/cfd/log.idemFoam" '^Time = 0.5$' $((START + 40)); then
    echo "FAIL: the coupled run did not reach t = 0.5 s"; tail -n 20 "$CASE/cfd/log.idemFoam"; kill_group "$RUN_PID"; exit 1
fi
kill -KILL "$CFD_PID"
echo "killed the CFD process (pid $CFD_PID) at CFD time $(cfd_time) s"
expect_stop "MPMD job (mpirun)" "$RUN_PID" 15
expect_gone DEM "$DEM_PID" $((STALL + 10))
expect_message "$CASE/log.mpirun" "mpirun's message" "process rank 1 with PID ([0-9]+|$CFD_PID) .*signal 9"
expect_intact both cfd
finish_test "killing the CFD process of an MPMD job (transport mpi) ends the job with a clear message"
