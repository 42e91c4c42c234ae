#!/bin/bash
# Fault, transport mpi: the two sides disagree on the layout of the exchange: idemFoam's
# 'area projected' needs each particle's orientation and shape template, fix couple/foam of a
# sphere run sends neither. Expected: idemFoam stops naming the missing field, the DEM side learns
# it from the rejection (not from a timeout) and stops at once with the reason; the job ends with
# a non-zero exit within a few seconds of the start of the fluid solver.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case mpi_layout
sed -i 's/^\( *area *\)sphere;/\1projected;/' "$CASE/cfd/constant/couplingProperties"
grep -q "area *projected;" "$CASE/cfd/constant/couplingProperties" || { echo "FAIL: could not set 'area projected'"; exit 1; }
start_mpmd
expect_stop "MPMD job (mpirun)" "$RUN_PID" 20
expect_message "$CASE/cfd/log.idemFoam" "CFD message" \
    "but the chosen models need .*\\(missing orientation\\)" "FOAM FATAL ERROR"
expect_message "$CASE/dem/log.liggghts" "DEM message" \
    "CFD side rank 0 \\(pid $CFD_PID\\) rejected the exchange" "missing orientation" "DEM step 0"
finish_test "a layout mismatch (transport mpi) stops both sides at once with the reason"
