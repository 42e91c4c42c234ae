#!/bin/bash
# Coupled checkpoint/restart (docs/idem-run.md, "Checkpoints"). Independent expectation: the same
# run without checkpoints and without interruption. Checks:
#   A. settling sphere (1 DEM + 1 CFD rank, semi-implicit drag), checkpoints every 0.05 s: killed
#      with SIGKILL (idem-run and both programs) after its checkpoint at 0.1 s, resumed; the
#      resumed run starts at most one interval (+ one CFD step) before the time the killed run
#      had reached, and its coupling time series (postProcessing/iDEM/coupling.csv: drag, fluid
#      source, void fraction per CFD step) and DEM dump are identical, as text, to the
#      uninterrupted run's: the restart files and the checkpoint's binary fields carry every bit,
#      and the first DEM step after a resume applies the stored fluid force of the step written.
#   B. incomplete checkpoints: the newest with its CFD part cut short (cfd.tmp/ only, a kill while
#      writing), the next with a truncated DEM restart file; --resume names and skips both,
#      resumes from the third, and again ends identical to the uninterrupted run.
#   C. bad options stop with exit 2 and a message: --resume without checkpoints, with another
#      case's checkpoints, with another CFD rank count; a fresh run over existing checkpoints;
#      --checkpoint-every not a time; a DEM input that does not read the checkpoint.
#   D. --resume-or-start resumes when a complete checkpoint exists (and ends identical), and over
#      only an incomplete one (a kill while the first was written) removes it, says so, and
#      starts afresh (identical to the uninterrupted run).
# The same on several MPI ranks: tests/integration/coupled_checkpoint_ranks.
source "$(dirname "$0")/../coupled_lib/common.sh"
source "$(dirname "$0")/../coupled_lib/checkpoint.sh"
# same_dump REF CASE WHAT: the resumed run's dump snapshots equal the reference's of the same steps
same_dump() {
    "$PY" - "$1/dem/settling.dump" "$2/dem/settling.dump" "$3" <<'PYEOF'
import sys
def snaps(path):
    out, lines = {}, open(path).read().split("ITEM: TIMESTEP\n")[1:]
    for s in lines: out[int(s.split("\n", 1)[0])] = s
    return out
ref, got = snaps(sys.argv[1]), snaps(sys.argv[2])
same = [k for k in got if ref.get(k) == got[k]]
if got and len(same) == len(got):
    print("ok   %s: DEM dump identical at the %d snapshots the resumed run wrote (steps %d-%d)" % (sys.argv[3], len(got), min(got), max(got)))
    sys.exit(0)
print("FAIL %s: DEM dump differs at %d of %d snapshots" % (sys.argv[3], len(got) - len(same), len(got)))
sys.exit(1)
PYEOF
    [ $? = 0 ] || fails=$((fails + 1))
}

expect_refusal() {  # expect_refusal WHAT PATTERN idem-run-args...
    local what="$1" pattern="$2"; shift 2
    local out rc
    out="$(bash "$IDEM_RUN" -q "$@" 2>&1)"; rc=$?
    if [ "$rc" = 2 ] && grep -q -- "$pattern" <<< "$out"; then ok "$what: exit 2, '$(grep -m1 -- "$pattern" <<< "$out" | sed 's/^idem-run: //')'"
    else bad "$what: expected exit 2 with '$pattern', got exit $rc:"; tail -n 5 <<< "$out"; fi
}

T0=$(date +%s)
ref="$(copy_case settling-sphere)"
run_coupled "$ref"
echo "uninterrupted settling sphere: $(( $(date +%s) - T0 )) s"

# --- A. SIGKILL after checkpoint 100 (t = 0.1 s), resume --------------------------------------
# (once more if the kill came only after the end: seen once on the loaded machine)
c="$SCRATCH/killed"
for attempt in 1 2; do
    rm -rf "$c"; cp -r "$SRC/cases/settling-sphere" "$c"
    t_kill="$(kill_after "$c" 100 "$SCRATCH/killed.log" -c 0.05 --keep 3)"
    awk -v t="$t_kill" 'BEGIN {exit !(t != "none" && t < 0.3)}' && break
    echo "attempt $attempt: the run had ended (t = $t_kill s) when it was killed"
done
if ! bash "$IDEM_RUN" -q -c 0.05 --keep 3 --resume "$c" > "$SCRATCH/resumed.log" 2>&1; then
    bad "A: the resumed run failed"; tail -n 20 "$SCRATCH/resumed.log"
else
    t_res="$(sed -n 's/.*resuming from ckpt\.[0-9]*: coupling time \([^ ]*\) s.*/\1/p' "$SCRATCH/resumed.log")"
    if awk -v a="$t_kill" -v b="$t_res" 'BEGIN {exit !(a != "none" && b != "" && a - b <= 0.05 + 0.001 + 1e-9 && b <= a + 1e-9)}'; then
        ok "A: killed at CFD time $t_kill s, resumed from $t_res s (lost $(awk -v a="$t_kill" -v b="$t_res" 'BEGIN {print a - b}') s <= one interval 0.05 s + one CFD step)"
    else bad "A: killed at CFD time $t_kill s but resumed from '$t_res' s (interval 0.05 s)"; fi
    same_series "$ref" "$c" "A"
    same_dump "$ref" "$c" "A"
fi
echo "A took $(( $(date +%s) - T0 )) s so far"

# --- B. incomplete checkpoints are skipped --------------------------------------------------
ck=($(ls -d "$c"/checkpoints/ckpt.* | sort -r))
if [ "${#ck[@]}" -ge 3 ]; then
    mv "${ck[0]}/cfd" "${ck[0]}/cfd.tmp"; rm -f "${ck[0]}/cfd.tmp/MANIFEST"
    truncate -s -100 "${ck[1]}/dem/dem.restart"
    if bash "$IDEM_RUN" -q -c 0.05 --keep 3 --resume "$c" > "$SCRATCH/skipped.log" 2>&1; then
        for n in 0 1; do
            if grep -q "skipping checkpoint $(basename "${ck[$n]}"): incomplete" "$SCRATCH/skipped.log"; then
                ok "B: $(grep "skipping checkpoint $(basename "${ck[$n]}")" "$SCRATCH/skipped.log" | sed 's/^\[idem-run\] //')"
            else bad "B: $(basename "${ck[$n]}") was not reported as skipped"; fi
        done
        grep -q "resuming from $(basename "${ck[2]}")" "$SCRATCH/skipped.log" && ok "B: resumed from $(basename "${ck[2]}")" || bad "B: did not resume from $(basename "${ck[2]}")"
        same_series "$ref" "$c" "B"
    else bad "B: the run resumed past incomplete checkpoints failed"; tail -n 20 "$SCRATCH/skipped.log"; fi
else bad "B: expected 3 checkpoints kept, found ${#ck[@]}"; fi

# --- C. refusals ------------------------------------------------------------------------------
other="$SCRATCH/other"; cp -r "$SRC/cases/settling-sphere" "$other"
expect_refusal "C: --resume without checkpoints" "no checkpoint directory" --resume "$other"
mkdir -p "$other/checkpoints"
expect_refusal "C: --resume with an empty checkpoint directory" "no complete checkpoint" --resume "$other"
cp -r "$c"/checkpoints/ckpt.* "$other/checkpoints/"
expect_refusal "C: --resume with another case's checkpoints" "was written by the case" --resume "$other"
expect_refusal "C: --resume with another CFD rank count" "resume with -m 1" -m 2 --resume "$c"
expect_refusal "C: a fresh run over existing checkpoints" "holds checkpoints of an earlier run" -c 0.05 "$c"
expect_refusal "C: --checkpoint-every not a time" "needs a positive time" -c 5x "$other"
expect_refusal "C: --checkpoint-every below the CFD step" "shorter than the CFD time step" -c 0.0001 "$other"
noresume="$SCRATCH/noresume"; cp -r "$c" "$noresume"
sed -e '/jump SELF created/d' -e '/read_restart/d' \
    "$c/dem/in.liggghts" > "$noresume/dem/in.liggghts"  # creates the sphere, also on a resume
sed -i "s|^case .*|case $noresume/cfd|" "$noresume"/checkpoints/ckpt.*/cfd/MANIFEST
out="$(bash "$IDEM_RUN" -q --resume "$noresume" 2>&1)"; rc=$?
if [ "$rc" != 0 ] && grep -q "got no coupling state from a restart file" <<< "$out$(cat "$noresume/dem/log.liggghts")"; then
    ok "C: a DEM input that does not read the checkpoint: the run stops, 'fix couple/foam: ... got no coupling state from a restart file ...'"
else bad "C: a DEM input that does not read the checkpoint: exit $rc"; tail -n 8 <<< "$out"; fi
echo "A-C took $(( $(date +%s) - T0 )) s"

# --- D. --resume-or-start: one command for every job of a batch chain -------------------------
if bash "$IDEM_RUN" -q -c 0.05 --keep 3 --resume-or-start "$c" > "$SCRATCH/auto_resume.log" 2>&1 &&
    grep -q "resuming from ckpt" "$SCRATCH/auto_resume.log"; then
    ok "D: with complete checkpoints it resumes: $(grep -m1 'resuming from' "$SCRATCH/auto_resume.log" | sed 's/^\[idem-run\] //')"
    same_series "$ref" "$c" "D (resumed)"
else bad "D: --resume-or-start did not resume"; tail -n 20 "$SCRATCH/auto_resume.log"; fi
fresh="$SCRATCH/fresh"; cp -r "$SRC/cases/settling-sphere" "$fresh"
mkdir -p "$fresh/checkpoints/ckpt.0000000050/dem.tmp"  # a run killed while writing its first checkpoint
if bash "$IDEM_RUN" -q -c 0.05 --resume-or-start "$fresh" > "$SCRATCH/auto_start.log" 2>&1 &&
    grep -q "removing checkpoint ckpt.0000000050 of an earlier run: incomplete" "$SCRATCH/auto_start.log"; then
    ok "D: with only an incomplete checkpoint it starts afresh: $(grep -m1 'removing checkpoint' "$SCRATCH/auto_start.log" | sed 's/^\[idem-run\] //')"
    same_series "$ref" "$fresh" "D (started)"
else bad "D: --resume-or-start over an incomplete checkpoint did not start afresh"; tail -n 20 "$SCRATCH/auto_start.log"; fi
echo "A-D took $(( $(date +%s) - T0 )) s"

[ "$fails" = 0 ] || { echo "FAIL: $fails check(s) failed"; exit 1; }
echo "PASS: coupled runs resumed from checkpoints end as the uninterrupted runs; incomplete checkpoints skipped; bad options refused; --resume-or-start resumes or starts"
