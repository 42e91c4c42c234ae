#!/bin/bash
# Coupled checkpoint/restart on several MPI ranks (docs/idem-run.md, "Checkpoints"): the packed
# bed (cases/packed-bed, 432 fixed spheres, explicit drag, divided void fraction, a time-dependent
# inlet) on 2 DEM + 2 CFD ranks (2 + 1 passed as well, left out for time), checkpoints every 0.025 s, killed with
# SIGKILL (idem-run and every process below it) after the checkpoint at 0.05 s and resumed on the
# same ranks. Independent expectation: the uninterrupted run on the same ranks. Checks: the run
# resumes at most one interval (+ one CFD step) before the time the killed run had reached, and
# its coupling time series (postProcessing/iDEM/coupling.csv) is identical, as text, to the
# uninterrupted run's (the resumed CFD time is the interrupted run's to the bit: -startTime with
# 17 digits; the inlet table is a function of it).
source "$(dirname "$0")/../coupled_lib/common.sh"
source "$(dirname "$0")/../coupled_lib/checkpoint.sh"
T0=$(date +%s)
for np in "2 2"; do
    read -r nd nc <<< "$np"; r="${nd}x${nc}"; what="$nd DEM + $nc CFD ranks"
    ref="$SCRATCH/bed_ref_$r"; cp -r "$SRC/cases/packed-bed" "$ref"
    run_coupled "$ref" -n "$nd" -m "$nc"
    c="$SCRATCH/bed_$r"; cp -r "$SRC/cases/packed-bed" "$c"
    t_kill="$(kill_after "$c" 50 "$SCRATCH/killed_$r.log" -n "$nd" -m "$nc" -c 0.025)"
    resume_checked "$ref" "$c" "$SCRATCH/resumed_$r.log" "$t_kill" 0.025 "$what" -n "$nd" -m "$nc" -c 0.025
    echo "$what: $(( $(date +%s) - T0 )) s so far"
done
[ "$fails" = 0 ] || { echo "FAIL: $fails check(s) failed"; exit 1; }
echo "PASS: coupled runs on several ranks resumed from checkpoints end as the uninterrupted runs"
