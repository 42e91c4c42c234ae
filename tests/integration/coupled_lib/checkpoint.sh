# Sourced by tests/integration/coupled_checkpoint*/run.sh after common.sh: counted checks, a
# SIGKILL of a whole coupled run after a given checkpoint, and the comparison of coupling series.
set +e  # the checks count failures and go on
fails=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fails=$((fails + 1)); }

tree() { local p; for p in $(ps -o pid= --ppid "$1"); do echo "$p"; tree "$p"; done; }  # descendants

# kill_after CASE EXCHANGE LOG [idem-run options]: starts a checkpointed run, waits until
# checkpoint EXCHANGE is complete, SIGKILLs idem-run and all its descendants, and
# prints the CFD time the run had reached
kill_after() {
    local c="$1" k="$2" log="$3"; shift 3
    local ck; ck="$(printf '%s/checkpoints/ckpt.%010d' "$c" "$k")"
    bash "$IDEM_RUN" -q "$@" "$c" > "$log" 2>&1 & local run=$!
    for _ in $(seq 600); do
        [ -f "$ck/dem/MANIFEST" ] && [ -f "$ck/cfd/MANIFEST" ] && break
        kill -0 "$run" 2>/dev/null || break
        sleep 0.1
    done
    # every process of the run, as a batch system's kill of the job does (mpirun's ranks lead
    # process groups of their own: a kill of the launcher's or mpirun's group misses them)
    local pids; pids="$(tree "$run")"
    kill -KILL "$run" $pids 2>/dev/null
    wait "$run" 2>/dev/null
    sleep 0.5
    local t; t="$(grep -a '^Time = ' "$c/cfd/log.idemFoam" | tail -n 1 | awk '{print $3}')"
    echo "${t:-none}"
}

# resumed_within LOG T_KILL INTERVAL WHAT: the resumed run (idem-run's output in LOG) started at
# most one interval (+ one CFD step of 1e-3 s) before the CFD time T_KILL the killed run reached
resumed_within() {
    local t_res; t_res="$(sed -n 's/.*resuming from ckpt\.[0-9]*: coupling time \([^ ]*\) s.*/\1/p' "$1")"
    if awk -v a="$2" -v b="$t_res" -v i="$3" 'BEGIN {exit !(a != "none" && b != "" && a - b <= i + 0.001 + 1e-9 && b <= a + 1e-9)}'; then
        ok "$4: killed at CFD time $2 s, resumed from $t_res s (interval $3 s)"
    else bad "$4: killed at CFD time $2 s, resumed from '$t_res' s (interval $3 s)"; fi
}

# resume_checked REF CASE LOG T_KILL INTERVAL WHAT [idem-run options]: resumes CASE (idem-run's
# output in LOG), checks where it resumed (resumed_within) and that its coupling series is REF's
# (same_series); returns 1 if the resumed run failed
resume_checked() {
    local ref="$1" c="$2" log="$3" t_kill="$4" interval="$5" what="$6"; shift 6
    if bash "$IDEM_RUN" -q "$@" --resume "$c" > "$log" 2>&1; then
        resumed_within "$log" "$t_kill" "$interval" "$what"
        same_series "$ref" "$c" "$what"
    else bad "$what: the resumed run failed"; tail -n 20 "$log"; return 1; fi
}

# same_series REF CASE WHAT: coupling.csv identical as text
same_series() {
    if cmp -s "$1/cfd/postProcessing/iDEM/coupling.csv" "$2/cfd/postProcessing/iDEM/coupling.csv"; then
        ok "$3: coupling time series identical to the uninterrupted run ($(($(wc -l < "$1/cfd/postProcessing/iDEM/coupling.csv") - 1)) CFD steps)"
    else
        bad "$3: coupling time series differs from the uninterrupted run:"
        diff "$1/cfd/postProcessing/iDEM/coupling.csv" "$2/cfd/postProcessing/iDEM/coupling.csv" | head -n 6
    fi
}

