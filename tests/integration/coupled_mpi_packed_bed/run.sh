#!/bin/bash
# Same answers over both transports, 2 + 2 ranks: the packed bed (cases/packed-bed, 432 spheres,
# explicit drag, divided void fraction, 150 exchanges) on 2 DEM + 2 CFD ranks with transport shm
# (every CFD rank sees every particle) and with transport mpi (each DEM rank sends each CFD rank
# only the particles inside the bounds of its part of the mesh). The coupling time series and the
# reconstructed fields at the end must be byte-identical, and the mpi run must have routed: some
# DEM rank sent some CFD rank fewer than all of its particles. About 25 s.
source "$(dirname "$0")/../coupled_lib/common.sh"
runs=()
for transport in shm mpi; do
    c="$(copy_case packed-bed)_$transport"; mv "$SCRATCH/packed-bed" "$c"
    start=$(date +%s)
    run_coupled "$c" -t "$transport" -n 2 -m 2
    echo "transport $transport, 2 DEM + 2 CFD ranks: $(( $(date +%s) - start )) s"
    runs+=("$c")
done
fails=0
for f in cfd/postProcessing/iDEM/coupling.csv cfd/0.15/p cfd/0.15/U cfd/0.15/voidfraction; do
    if cmp -s "${runs[0]}/$f" "${runs[1]}/$f"; then
        echo "ok   $f identical"
    else
        echo "FAIL $f differs between shm and mpi"; fails=$((fails + 1))
    fi
done
grep -h "^transport mpi: DEM rank" "${runs[1]}/dem/log.liggghts" | sed 's/^/     /'
routed=$(grep -h "^transport mpi: DEM rank" "${runs[1]}/dem/log.liggghts" | awk '{
    own = $8; for (i = 16; i <= NF; ++i) { split($i, a, ":"); if (a[2] < own) partial = 1 } }
    END { print partial ? "yes" : "no" }')
if [ "$routed" = yes ]; then echo "ok   one-to-one: a DEM rank sent a CFD rank only part of its particles"
else echo "FAIL every CFD rank got every particle of every DEM rank (no routing)"; fails=$((fails + 1)); fi
[ "$fails" = 0 ] || exit 1
echo "PASS: the packed bed gives byte-identical results over shm and mpi (2 + 2 ranks), particles routed one-to-one"
