# Sourced by tests/integration/coupled_fault_*/run.sh and coupled_extreme_*/run.sh (this folder
# has no run.sh, so it is no test itself). On top of ../coupled_lib/common.sh (executables,
# scratch directory, copy_case): a long settling-sphere case with short timeouts, both
# programs started by hand (not by idem-run, which would stop the survivor itself: here the
# survivor must find out on its own), waits with deadlines, and the checks every fault test
# makes: non-zero exit within a bound, a message naming the peer and the step, no segment
# left in /dev/shm, and the output written so far intact.
source "$(dirname "${BASH_SOURCE[0]}")/../coupled_lib/common.sh"
set +e          # the tests look at exit codes themselves
FAULT_LIB="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
STALL=3         # stall timeout of both sides [s]
# attach timeout of both sides [s]: a backstop, not the test of a missing peer (the peer's pid,
# IDEM_PEER_PID, is); longer than any start-up (a singleton liggghts-idem took 5.4 s to start in
# a minimal Debian 12 root and the 5 s used before failed seven of these tests there)
ATTACH="${ATTACH:-60}"
START=60        # s allowed for a program to start and reach its first line of output
FAILS=0
ok()   { echo "ok   $*"; }
bad()  { echo "FAIL $*"; FAILS=$((FAILS + 1)); }
finish_test() {  # summary line, exit status
    if [ "$FAILS" = 0 ]; then echo "PASS: $1"; exit 0; fi
    echo "FAILED: $FAILS check(s) of $1"; exit 1
}

# fault_case NAME [ENDTIME]: cases/settling-sphere as $SCRATCH/NAME, simulated ENDTIME s
# (default 3 s, far longer than the tests let it run), stall/attach timeouts STALL/ATTACH on
# both sides, mesh generated. Sets CASE and SEG.
fault_case() {
    local end="${2:-3}"
    CASE="$(copy_case settling-sphere)"
    if [ "$1" != settling-sphere ]; then mv "$CASE" "$SCRATCH/$1"; CASE="$SCRATCH/$1"; fi
    local steps; steps=$(awk -v e="$end" 'BEGIN { printf "%d", e / 1e-5 + 0.5 }')
    sed -i "s/endTime 0.3;/endTime $end;/" "$CASE/cfd/system/controlDict"
    sed -i "s/^run .*/run $steps/; s/timeout 20/timeout $STALL attach $ATTACH/" "$CASE/dem/in.liggghts"
    sed -i "s/stallTimeout .*;/stallTimeout $STALL;/; s/attachTimeout .*;/attachTimeout $ATTACH;/" \
        "$CASE/cfd/constant/couplingProperties"
    grep -q "timeout $STALL attach $ATTACH" "$CASE/dem/in.liggghts" || { echo "FAIL: could not set the DEM timeouts"; exit 1; }
    grep -q "stallTimeout $STALL;" "$CASE/cfd/constant/couplingProperties" || { echo "FAIL: could not set the CFD timeouts"; exit 1; }
    (cd "$CASE/cfd" && blockMesh > log.blockMesh 2>&1) || { echo "FAIL: blockMesh"; exit 1; }
    SEG="$("$IDEM_SEGMENT_TOOL" name "$CASE/cfd")"
}

# start_dem / start_cfd: in the background, each in its own process group, log in the case;
# set DEM_PID / CFD_PID.
# idemFoam gets the pid of a DEM process started before it and still running as IDEM_PEER_PID
# (as idem-run does), so it stops at once if that process exits before creating the segment.
start_dem() {
    (cd "$CASE/dem" && exec setsid "$LIGGGHTS_IDEM" -in in.liggghts -log none -var segment "$SEG" \
        > log.liggghts 2>&1 < /dev/null) &
    DEM_PID=$!
}
start_cfd() {
    local peer=""
    if [ -n "${DEM_PID:-}" ] && kill -0 "$DEM_PID" 2>/dev/null; then peer="$DEM_PID"; fi
    (cd "$CASE/cfd" && IDEM_PEER_PID="$peer" exec setsid "$IDEMFOAM" > log.idemFoam 2>&1 < /dev/null) &
    CFD_PID=$!
}
# wait_log FILE PATTERN SECONDS: true once FILE has a line matching PATTERN
wait_log() {
    local f="$1" pat="$2" end=$(( $(date +%s) + $3 ))
    while [ "$(date +%s)" -le "$end" ]; do
        grep -aq -- "$pat" "$f" 2>/dev/null && return 0
        sleep 0.1
    done
    return 1
}
# cfd_time: the last 'Time = ' of the CFD log
cfd_time() { grep -a '^Time = ' "$CASE/cfd/log.idemFoam" 2>/dev/null | tail -n 1 | awk '{print $3}'; }
# wait_exit PID SECONDS: sets RC (exit status, or "running") and WAITED (s, 0.01 s resolution)
wait_exit() {
    local pid="$1" limit="$2" t0 t1
    t0=$(date +%s%N)
    RC=running
    while :; do
        if ! kill -0 "$pid" 2>/dev/null; then wait "$pid"; RC=$?; break; fi
        t1=$(date +%s%N)
        [ $(( (t1 - t0) / 1000000 )) -gt $(( limit * 1000 )) ] && break
        sleep 0.02
    done
    t1=$(date +%s%N)
    WAITED=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", (b - a) / 1e9 }')
}
# kill_group PID: what is left of a test's own process (never anything else)
kill_group() { kill -KILL -- "-$1" 2>/dev/null; kill -KILL "$1" 2>/dev/null; wait "$1" 2>/dev/null; true; }
# expect_stop WHO PID LIMIT: WHO's process must end with a non-zero status within LIMIT s
expect_stop() {
    wait_exit "$2" "$3"
    if [ "$RC" = running ]; then
        bad "the $1 program still runs $3 s later (no fault detected); killing it"
        kill_group "$2"
    elif [ "$RC" = 0 ]; then
        bad "the $1 program exited 0 after ${WAITED} s; a fault must give a non-zero exit"
    else
        ok "the $1 program stopped after ${WAITED} s (limit $3 s) with exit status $RC"
    fi
}
# expect_message FILE WHAT PATTERN...: every (extended, case-insensitive) PATTERN in FILE
expect_message() {
    local f="$1" what="$2"; shift 2
    local pat
    for pat in "$@"; do
        if ! grep -aqiE -- "$pat" "$f"; then
            bad "$what: the message lacks /$pat/; last lines of $f:"; tail -n 12 "$f" | sed 's/^/     /'
            return
        fi
    done
    ok "$what: $(grep -aiE -- "$1" "$f" | head -n 1 | sed 's/^ *//' | cut -c1-230)"
}
# expect_no_segment: nothing of this case left in /dev/shm
expect_no_segment() {
    if [ -e "/dev/shm/${SEG#/}" ]; then
        bad "segment $SEG is left in /dev/shm: $("$IDEM_SEGMENT_TOOL" status "$SEG" 2>&1)"
        "$IDEM_SEGMENT_TOOL" remove "$SEG" > /dev/null 2>&1
    else
        ok "no segment $SEG left in /dev/shm"
    fi
}
# expect_intact [dem|cfd|both] [LAST_PARTIAL_OK]: the output written so far parses completely
# (dump snapshots, CFD time directories, coupling.csv rows); see check_output.py.
expect_intact() {
    local out
    if out="$("$PY" "$FAULT_LIB/check_output.py" "$CASE" "$@" 2>&1)"; then
        echo "$out" | sed 's/^/ok   /'
    else
        echo "$out" | sed 's/^/     /'; bad "output written so far is not intact"
    fi
}

# start_mpmd: both programs as one MPMD mpirun job (transport mpi), 1 + 1 ranks, each program's
# output in its log, mpirun's own in $CASE/log.mpirun; in the background in its own process
# group. Sets RUN_PID (mpirun), then DEM_PID and CFD_PID (the two programs) once they run.
start_mpmd() {
    (cd "$CASE" && IDEM_TRANSPORT=mpi exec setsid mpirun --allow-run-as-root --oversubscribe \
        -np 1 -wdir "$CASE/dem" bash -c 'exec "$@" > log.liggghts 2>&1' dem \
            "$LIGGGHTS_IDEM" -in in.liggghts -log none -var segment "$SEG" \
        : -np 1 -wdir "$CASE/cfd" bash -c 'exec "$@" > log.idemFoam 2>&1' cfd "$IDEMFOAM" \
        > "$CASE/log.mpirun" 2>&1 < /dev/null) &
    RUN_PID=$!
    DEM_PID=""; CFD_PID=""
    local end=$(( $(date +%s) + START )) p exe
    while [ "$(date +%s)" -le "$end" ] && { [ -z "$DEM_PID" ] || [ -z "$CFD_PID" ]; }; do
        for p in $(pgrep -P "$RUN_PID"); do
            exe="$(readlink "/proc/$p/exe" 2>/dev/null)"
            [ "$exe" -ef "$LIGGGHTS_IDEM" ] && DEM_PID=$p
            [ "$exe" -ef "$IDEMFOAM" ] && CFD_PID=$p
        done
        sleep 0.1
    done
    [ -n "$DEM_PID" ] && [ -n "$CFD_PID" ] || { echo "FAIL: the MPMD job did not start both programs"; kill_group "$RUN_PID"; exit 1; }
    echo "MPMD job: mpirun pid $RUN_PID, DEM pid $DEM_PID (world rank 0), CFD pid $CFD_PID (world rank 1)"
}
# expect_gone WHO PID LIMIT: the process must not exist LIMIT s from now (a survivor of an
# MPMD job that mpirun only sent SIGTERM, which LIGGGHTS catches, ends by its own stall timeout)
expect_gone() {
    local end=$(( $(date +%s) + $3 ))
    while kill -0 "$2" 2>/dev/null && [ "$(date +%s)" -le "$end" ]; do sleep 0.1; done
    if kill -0 "$2" 2>/dev/null; then bad "the $1 process $2 still runs $3 s after the job ended"; kill -KILL "$2"
    else ok "the $1 process is gone"; fi
}
