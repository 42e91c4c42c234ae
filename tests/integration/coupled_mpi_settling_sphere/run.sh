#!/bin/bash
# Same answers over both transports: the settling sphere (cases/settling-sphere, semi-implicit
# drag, 300 exchanges), once with transport shm (two programs meeting in a shared-memory segment)
# and once with transport mpi (one MPMD mpirun job, messages), on
#   1 DEM + 1 CFD rank, as the case is;
#   2 DEM + 2 CFD ranks with the sphere started at z = 32 mm, just above the processor boundary
#     of both sides (z = 30 mm: decomposeParDict n (1 1 2), LIGGGHTS' 1 x 1 x 2 grid): it falls
#     through it, so that the particle changes DEM rank and CFD rank, and over mpi its data go
#     from one CFD rank to the other (each CFD rank is sent only what lies in its mesh bounds).
# The exchange only moves bytes, so the coupling time series (postProcessing/iDEM/coupling.csv,
# 12 digits) and the DEM dump (positions, velocities, fluid forces) must be byte-identical. About 25 s.
source "$(dirname "$0")/../coupled_lib/common.sh"
fails=0
compare() {  # SHM_RUN MPI_RUN
    local f
    for f in cfd/postProcessing/iDEM/coupling.csv dem/settling.dump; do
        if cmp -s "$1/$f" "$2/$f"; then
            echo "ok   $(basename "$2"): $f identical to shm ($(wc -l < "$1/$f") lines)"
        else
            echo "FAIL $(basename "$2"): $f differs from shm:"; diff "$1/$f" "$2/$f" | head -n 6; fails=$((fails + 1))
        fi
    done
    [ "$(wc -l < "$2/cfd/postProcessing/iDEM/coupling.csv")" -gt 300 ] || { echo "FAIL: coupling.csv has fewer than 300 exchanges"; fails=$((fails + 1)); }
    grep -q "transport mpi" "$2/cfd/log.idemFoam" || { echo "FAIL: the mpi run's idemFoam did not use transport mpi"; fails=$((fails + 1)); }
}
for ranks in "1 1" "2 2"; do
    read -r ndem ncfd <<< "$ranks"
    runs=()
    for transport in shm mpi; do
        c="$(copy_case settling-sphere)_${ndem}x${ncfd}_$transport"; mv "$SCRATCH/settling-sphere" "$c"
        if [ "$ndem" = 2 ]; then
            sed -i 's/^create_atoms  1 single 0.005 0.005 0.05 units box/create_atoms  1 single 0.005 0.005 0.032 units box/' "$c/dem/in.liggghts"
            grep -q "single 0.005 0.005 0.032" "$c/dem/in.liggghts" || { echo "FAIL: could not move the sphere"; exit 1; }
        fi
        start=$(date +%s)
        run_coupled "$c" -t "$transport" -n "$ndem" -m "$ncfd"
        echo "transport $transport, $ndem DEM + $ncfd CFD rank(s): $(( $(date +%s) - start )) s"
        runs+=("$c")
    done
    compare "${runs[@]}"
done
# the 2 + 2 sphere did cross the processor boundary z = 30 mm (dump columns: id z vz ...)
crossed=$(awk '/ITEM: ATOMS/ { getline; z = $2; if (first == "") first = z } END { print (first > 0.03 && z < 0.03) ? "yes" : "no" }' "${runs[1]}/dem/settling.dump")
[ "$crossed" = yes ] && echo "ok   the 2 + 2 sphere fell through the processor boundary z = 30 mm" \
    || { echo "FAIL the 2 + 2 sphere did not cross z = 30 mm"; fails=$((fails + 1)); }
grep -h "^transport mpi: DEM rank" "${runs[1]}/dem/log.liggghts" | sed 's/^/     /'
[ "$fails" = 0 ] || exit 1
echo "PASS: the settling sphere gives byte-identical coupling series and dumps over shm and mpi (1 + 1, and 2 + 2 across the processor boundary)"
