#!/bin/bash
# Coupled checkpoint/restart with dissipative grain contacts (docs/idem-run.md, "Checkpoints",
# "Same result"): 294 free spheres (in.liggghts here: Hertz-Mindlin-Deresiewicz, e = 0.5,
# mu = 0.5, walls of the same law) collapsing onto the floor of the packed bed's column
# (cases/packed-bed/cfd, semi-implicit drag, 2 CFD ranks side by side in x like the 2 DEM
# ranks), 0.15 s. Checkpoints every 0.025 s; killed with SIGKILL (idem-run and every process
# below it) once the checkpoint at 0.025 s is complete (the kill lands later on a loaded
# machine: 0.04-0.13 s seen), while the grains collide, and resumed from the newest complete
# checkpoint. Independent
# expectation: the same run, uninterrupted, with the same checkpoints (a checkpointed run
# rebuilds its neighbour lists at checkpoint steps: docs/idem-run.md). Checks, on 1 + 1 ranks
# over shared memory and on 2 + 2 over MPI messages (-t mpi; 2 + 2 over shm passed as well, left
# out for time): the resume loses at most one interval (+ one CFD step),
# and the coupling time series (coupling.csv) and the final DEM state (positions, velocities,
# spins of every grain at 17 digits) are identical to the uninterrupted run's. With the programs
# of b9647e1 both configurations fail: the series part from the second exchange after the resume
# on (the first resumed fluid step took ddt(n) = 0, and the DEM's neighbour lists differed).
# About 55-60 s on the loaded 2-core machine (1 + 1: 18 s, 2 + 2 mpi: 37-41 s; 2 + 2 shm: 53 s).
source "$(dirname "$0")/../coupled_lib/common.sh"
source "$(dirname "$0")/../coupled_lib/checkpoint.sh"
HERE="$(cd "$(dirname "$0")" && pwd)"
T0=$(date +%s)
# make_case DIR: the packed bed's fluid (semi-implicit, decomposed in x) with the grains here
make_case() {
    mkdir -p "$1/dem"; cp -r "$SRC/cases/packed-bed/cfd" "$1/cfd"; cp "$HERE/in.liggghts" "$1/dem/"
    sed -i 's/implicit *no;/implicit yes;/' "$1/cfd/constant/couplingProperties"
    sed -i 's/n (1 1 2);/n (2 1 1);/' "$1/cfd/system/decomposeParDict"
}
final_snapshot() { awk '/^ITEM: TIMESTEP/ {s = ""} {s = s $0 "\n"} END {printf "%s", s}' "$1"; }
same_grains() {  # same_grains REF CASE WHAT: the last snapshot of grains.dump identical
    if cmp -s <(final_snapshot "$1/dem/grains.dump") <(final_snapshot "$2/dem/grains.dump"); then
        ok "$3: final DEM state identical ($(final_snapshot "$2/dem/grains.dump" | grep -c .) lines of the last snapshot)"
    else bad "$3: final DEM state differs from the uninterrupted run"; fi
}
for run in "1 1 shm" "2 2 mpi"; do
    read -r nd nc tr <<< "$run"; r="${nd}x${nc}"; what="$nd DEM + $nc CFD ranks, $tr"
    ref="$SCRATCH/ref_${r}_$tr"; make_case "$ref"; run_coupled "$ref" -t "$tr" -n "$nd" -m "$nc" -c 0.025
    c="$SCRATCH/grains_${r}_$tr"
    for attempt in 1 2; do  # once more if the kill came only after the end (a loaded machine)
        rm -rf "$c"; make_case "$c"
        t_kill="$(kill_after "$c" 25 "$SCRATCH/killed_${r}_$tr.log" -t "$tr" -n "$nd" -m "$nc" -c 0.025)"
        awk -v t="$t_kill" 'BEGIN {exit !(t != "none" && t < 0.15)}' && break
        echo "attempt $attempt: the run had ended (t = $t_kill s) when it was killed"
    done
    # a resume from the end would compare nothing
    awk -v t="$t_kill" 'BEGIN {exit !(t != "none" && t < 0.15)}' || bad "$what: the run could not be killed before its end"
    resume_checked "$ref" "$c" "$SCRATCH/resumed_${r}_$tr.log" "$t_kill" 0.025 "$what" \
        -t "$tr" -n "$nd" -m "$nc" -c 0.025 && same_grains "$ref" "$c" "$what"
    echo "$what: $(( $(date +%s) - T0 )) s so far"
done
[ "$fails" = 0 ] || { echo "FAIL: $fails check(s) failed"; exit 1; }
echo "PASS: coupled grain runs resumed from checkpoints end as the uninterrupted runs (1+1 shm, 2+2 mpi)"
