#!/bin/bash
# trap-read-repro.sh [N]: why idem-run's monitor keeps its TERM trap to a flag (README.md,
# "Cancelling"). A shell that naps with `read -t 0.2` (as idem-run's monitor did) and traps TERM
# with real work (kill its child, wait for it, exit 130) gets TERM together with its child (as
# under scancel). With bash 5.2 the trap is sometimes cut short and the loop goes on: the shell
# then ends 0 instead of 130. Variants: the work in the trap with read -t (the old idem-run),
# with sleep 0.2 as the nap, and the trap only setting a flag the loop acts on (idem-run now).
# N runs per variant (default 16), about 1 s each: ~1 min in all. Prints how many ended 130.
N="${1:-16}"
body_common='(exec setsid sleep 30) & C=$!
stopit() { kill -TERM -- -$C 2>/dev/null || kill -TERM $C 2>/dev/null; for _ in $(seq 50); do kill -0 $C 2>/dev/null || break; sleep 0.1; done; exit 130; }
exec {fd}<> <(:)'
declare -A body
body[trap-work+read-t]="$body_common
trap stopit TERM
for i in \$(seq 15); do read -t 0.2 -u \$fd _ || true; kill -0 \$C 2>/dev/null || { wait \$C; break; }; done"
body[trap-work+sleep]="$body_common
trap stopit TERM
for i in \$(seq 15); do sleep 0.2; kill -0 \$C 2>/dev/null || { wait \$C; break; }; done"
body[trap-flag+read-t]="$body_common
F=''; trap 'F=1' TERM
for i in \$(seq 15); do [ -z \"\$F\" ] || stopit; read -t 0.2 -u \$fd _ || true; [ -z \"\$F\" ] || stopit; kill -0 \$C 2>/dev/null || { wait \$C; break; }; done
[ -z \"\$F\" ] || stopit"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
echo "trap-read-repro.sh on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$repo" rev-parse --short HEAD), machine $(hostname) ($(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
echo "bash $BASH_VERSION, $N runs per variant; TERM to the shell and its child at once after 0.2-0.9 s"
for v in trap-work+read-t trap-work+sleep trap-flag+read-t; do
    ok=0
    for k in $(seq "$N"); do
        bash -c "${body[$v]}" 2>/dev/null & P=$!
        sleep "0.$((2 + k % 8))"
        kill -TERM $P $(pgrep -P $P) 2>/dev/null
        wait $P; [ $? = 130 ] && ok=$((ok + 1))
    done
    echo "$v: $ok of $N ended 130 (the trap ran to its end)"
done
