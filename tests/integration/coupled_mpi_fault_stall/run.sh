#!/bin/bash
# Fault, transport mpi: the CFD process stalls (SIGSTOP: alive, but it sends nothing) in the middle
# of a coupled run. Expected: the DEM side stops once the stall timeout (3 s) has passed, not much
# earlier or later, with a message naming the CFD side rank 0, its pid, "stalled" and the DEM step;
# it then ends the whole job (MPI_Abort: a finalize would wait for the stopped process), so the
# job ends with a non-zero exit and nothing hangs; the DEM output is intact.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case mpi_stall
start_mpmd
if ! wait_log "$CASE/cfd/log.idemFoam" '^Time = 0.3$' $((START + 40)); then
    echo "FAIL: the coupled run did not reach t = 0.3 s"; kill_group "$RUN_PID"; exit 1
fi
kill -STOP "$CFD_PID"
echo "stopped the CFD process (pid $CFD_PID, SIGSTOP) at CFD time $(cfd_time) s"
expect_stop "MPMD job (mpirun)" "$RUN_PID" $((STALL + 10))
awk -v w="$WAITED" -v s="$STALL" 'BEGIN { exit !(w >= s - 0.5) }' \
    && ok "it waited ${WAITED} s, at least about the stall timeout $STALL s" \
    || bad "it gave up after ${WAITED} s, before the stall timeout $STALL s"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "CFD side rank 0 \\(pid $CFD_PID\\) stalled" "nothing heard for" "DEM step [0-9]+" "ERROR"
expect_gone CFD "$CFD_PID" 10
expect_intact dem
finish_test "a stalled CFD process of an MPMD job (transport mpi) stops the DEM side after the stall timeout"
