#!/bin/bash
# Same answers over both transports: the settling sphere (cases/settling-sphere, semi-implicit
# drag, 300 exchanges) on 1 DEM + 1 CFD rank, once with transport shm (two programs meeting in a
# shared-memory segment) and once with transport mpi (one MPMD mpirun job, messages). The exchange
# only moves bytes, so the coupling time series (postProcessing/iDEM/coupling.csv, 17 digits) and
# the DEM dump must be byte-identical. About 10 s.
source "$(dirname "$0")/../coupled_lib/common.sh"
runs=()
for transport in shm mpi; do
    c="$(copy_case settling-sphere)_$transport"; mv "$SCRATCH/settling-sphere" "$c"
    start=$(date +%s)
    run_coupled "$c" -t "$transport"
    echo "transport $transport, 1 DEM + 1 CFD rank: $(( $(date +%s) - start )) s"
    runs+=("$c")
done
fails=0
for f in cfd/postProcessing/iDEM/coupling.csv dem/settling.dump; do
    if cmp -s "${runs[0]}/$f" "${runs[1]}/$f"; then
        echo "ok   $f identical ($(wc -l < "${runs[0]}/$f") lines)"
    else
        echo "FAIL $f differs between shm and mpi:"; diff "${runs[0]}/$f" "${runs[1]}/$f" | head -n 6; fails=$((fails + 1))
    fi
done
[ "$(wc -l < "${runs[0]}/cfd/postProcessing/iDEM/coupling.csv")" -gt 300 ] || { echo "FAIL: coupling.csv has fewer than 300 exchanges"; fails=$((fails + 1)); }
grep -q "transport mpi" "${runs[1]}/cfd/log.idemFoam" || { echo "FAIL: the mpi run's idemFoam did not use transport mpi"; fails=$((fails + 1)); }
[ "$fails" = 0 ] || exit 1
echo "PASS: the settling sphere gives byte-identical coupling series and dumps over shm and mpi (1 + 1 ranks)"
