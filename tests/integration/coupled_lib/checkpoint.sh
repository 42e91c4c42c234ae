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

# same_series REF CASE WHAT: coupling.csv identical as text
same_series() {
    if cmp -s "$1/cfd/postProcessing/iDEM/coupling.csv" "$2/cfd/postProcessing/iDEM/coupling.csv"; then
        ok "$3: coupling time series identical to the uninterrupted run ($(($(wc -l < "$1/cfd/postProcessing/iDEM/coupling.csv") - 1)) CFD steps)"
    else
        bad "$3: coupling time series differs from the uninterrupted run:"
        diff "$1/cfd/postProcessing/iDEM/coupling.csv" "$2/cfd/postProcessing/iDEM/coupling.csv" | head -n 6
    fi
}

