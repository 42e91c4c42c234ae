#!/bin/bash
# Exchange benchmark (docs: README.md here). One command:
#     validation/perf-exchange/run.sh [BUILD_DIR]
# 1. idem_exchange_bench under mpirun -np 2: one coupling exchange through the shared-memory
#    segment for 1e3..1e6 particles (and the packed-bed case's 432), beside a memcpy of the same
#    bytes, the hand-off floor (the same bytes memcpy'd across two processes) and an MPI
#    all-reduce exchange of the same data  -> results/exchange_cost.csv, .png
# 2. idem_exchange_bench_mpmd in one MPMD job on 1 + 1 and 2 + 2 ranks: the exchange over
#    transport mpi beside transport shm and beside an all-reduce of global arrays over all ranks
#    (CFDEMcoupling's twoWayMPI scheme)   -> results/exchange_mpi.csv, .txt, .png
# 3. the packed-bed (also with -t mpi) and settling-sphere cases run with idem-run; the share
#    of their wall time spent in exchange = (exchanges in coupling.csv) x (measured cost of one exchange at the
#    case's particle count) / (wall time of the coupled run)   -> results/coupled_share.csv
# Everything is stamped with the date, the commit and the machine (results/stamp.txt).
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
SRC="$(cd "$HERE/../.." && pwd)"
BUILD="${1:-${IDEM_BUILD_DIR:-$SRC/build}}"
BENCH="$BUILD/foam-coupler/exchange/idem_exchange_bench"
BENCH_MPMD="$BUILD/foam-coupler/exchange/idem_exchange_bench_mpmd"
export LIGGGHTS_IDEM="${LIGGGHTS_IDEM:-$BUILD/liggghts-plugins/styles/liggghts-idem}"
export IDEMFOAM="${IDEMFOAM:-$BUILD/foam-coupler/openfoam/solvers/idemFoam/idemFoam}"
export IDEM_SEGMENT_TOOL="${IDEM_SEGMENT_TOOL:-$BUILD/foam-coupler/launcher/idem-segment}"
export WM_PROJECT_DIR=/usr/share/openfoam OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for exe in "$BENCH" "$BENCH_MPMD" "$LIGGGHTS_IDEM" "$IDEMFOAM" "$IDEM_SEGMENT_TOOL"; do
    [ -x "$exe" ] || { echo "missing $exe (build the project: cmake --build $BUILD)"; exit 2; }
done
OUT="$HERE/results"; mkdir -p "$OUT"
{
    echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
    echo "commit: $(git -C "$SRC" rev-parse --short HEAD)$(git -C "$SRC" diff --quiet HEAD -- foam-coupler liggghts-plugins 2>/dev/null || echo ' (+ uncommitted changes)')"
    echo "machine: $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$OUT/stamp.txt"
cat "$OUT/stamp.txt"

echo "=== 1. one exchange: shared memory vs memcpy vs hand-off floor vs MPI all-reduce (2 ranks)"
mpirun --allow-run-as-root --oversubscribe -np 2 "$BENCH" --csv "$OUT/exchange_cost.csv" \
    1 432 1000 10000 100000 1000000 | tee "$OUT/exchange_cost.txt"

echo "=== 2. transport mpi beside shm and an all-reduce of global arrays (one MPMD job)"
echo "dem_ranks,cfd_ranks,particles,shm_median_s,shm_min_s,mpi_median_s,mpi_min_s,allreduce_median_s,allreduce_min_s" > "$OUT/exchange_mpi.csv"
: > "$OUT/exchange_mpi.txt"
# one job per size: the arrays span every tag up to the largest, as in a coupled run of that size
for np in 1 2; do
    for n in 1 432 1000 10000 100000 1000000; do
        mpirun --allow-run-as-root --oversubscribe -np "$np" "$BENCH_MPMD" --csv "$OUT/exchange_mpi.one.csv" \
            "$n" : -np "$np" "$BENCH_MPMD" | grep -v '^transport mpi:' | { [ "$np$n" = 11 ] && cat || tail -n +2; } | tee -a "$OUT/exchange_mpi.txt"
        tail -n +2 "$OUT/exchange_mpi.one.csv" >> "$OUT/exchange_mpi.csv"; rm -f "$OUT/exchange_mpi.one.csv"
    done
done

echo "=== 3. share of a coupled run spent in exchange"
WORK="$(mktemp -d)"; trap 'rm -rf "$WORK"' EXIT
for c in packed-bed settling-sphere packed-bed-mpi; do
    cp -r "$SRC/cases/${c%-mpi}" "$WORK/$c"
    transport=shm; [ "$c" != "${c%-mpi}" ] && transport=mpi
    t0=$(date +%s.%N)
    bash "$SRC/foam-coupler/launcher/idem-run" -q -t "$transport" "$WORK/$c" > "$WORK/$c.idem-run.log" 2>&1 \
        || { echo "coupled run of $c failed:"; tail -n 20 "$WORK/$c.idem-run.log"; exit 1; }
    t1=$(date +%s.%N)
    echo "$c $t0 $t1" >> "$WORK/walls"
done
/usr/bin/python3 - "$OUT" "$WORK" <<'PYEOF'
import sys, csv, os
out, work = sys.argv[1], sys.argv[2]
bench = list(csv.DictReader(open(os.path.join(out, "exchange_cost.csv"))))
mpmd = [r for r in csv.DictReader(open(os.path.join(out, "exchange_mpi.csv"))) if r["dem_ranks"] == "1"]
def cost(n, rows=bench, key="shm_median_s"):  # median of the bench row with the nearest count at or above n
    rows = sorted(rows, key=lambda r: int(r["particles"]))
    for r in rows:
        if int(r["particles"]) >= n: return float(r[key]), int(r["particles"])
    return float(rows[-1][key]), int(rows[-1]["particles"])
walls = {l.split()[0]: float(l.split()[2]) - float(l.split()[1]) for l in open(os.path.join(work, "walls"))}
res = []
for case, w in walls.items():
    rows = list(csv.DictReader(open(os.path.join(work, case, "cfd/postProcessing/iDEM/coupling.csv"))))
    n = max(int(r["particles"]) for r in rows)
    c, nb = cost(n, mpmd, "mpi_median_s") if case.endswith("-mpi") else cost(n)
    clock = None
    for l in open(os.path.join(work, case, "cfd/log.idemFoam")):
        if l.startswith("ExecutionTime"): clock = float(l.split()[-2])
    share = len(rows) * c / w
    res.append((case, n, len(rows), c, nb, w, clock, share))
    print("%-16s %5d particles, %5d exchanges x %.1f us (bench at %d) = %.4f s of %.2f s wall (idemFoam ClockTime %s s, whole seconds): %.3f %% %s"
          % (case, n, len(rows), c * 1e6, nb, len(rows) * c, w, clock, 100 * share, "(target < 2 %: met)" if share < 0.02 else "(target < 2 %: NOT met)"))
with open(os.path.join(out, "coupled_share.csv"), "w") as f:
    f.write("case,particles,exchanges,exchange_cost_s,bench_particles,wall_s,idemfoam_clock_s,share\n")
    for r in res: f.write("%s,%d,%d,%.6g,%d,%.3f,%s,%.6f\n" % r)
import matplotlib; matplotlib.use("Agg")
import matplotlib.pyplot as plt
N = [int(r["particles"]) for r in bench]
fig, ax = plt.subplots(figsize=(6.4, 4.4))
for key, lab in (("shm_median_s", "shared-memory exchange (idem)"), ("memcpy_median_s", "memcpy of the same bytes (one core)"),
                 ("handoff_median_s", "hand-off floor: memcpy in, across, out (two processes)"),
                 ("allreduce_median_s", "MPI all-reduce exchange (2 ranks)")):
    ax.loglog(N, [float(r[key]) * 1e6 for r in bench], "o-", label=lab)
ax.loglog(N, [2 * float(r["memcpy_median_s"]) * 1e6 for r in bench], "k:", label="2 x memcpy (target)")
ax.set_xlabel("particles"); ax.set_ylabel("time per coupling exchange [us]")
stamp = open(os.path.join(out, "stamp.txt")).read().strip()
ax.set_title("one coupling exchange, paper field set (132 B/particle)\n" + stamp, fontsize=6); ax.grid(True, which="both", alpha=0.3); ax.legend(fontsize=8)
fig.tight_layout(); fig.savefig(os.path.join(out, "exchange_cost.png"), dpi=120)
print("wrote", os.path.join(out, "exchange_cost.png"))
every = list(csv.DictReader(open(os.path.join(out, "exchange_mpi.csv"))))
fig, ax = plt.subplots(figsize=(6.4, 4.4))
for ranks, style in (("1", "-"), ("2", "--")):
    rows = [r for r in every if r["dem_ranks"] == ranks]
    N = [int(r["particles"]) for r in rows]
    for key, lab, colour in (("shm_median_s", "shm", "C0"), ("mpi_median_s", "mpi (one-to-one)", "C1"),
                             ("allreduce_median_s", "all-reduce of global arrays (twoWayMPI)", "C3")):
        ax.loglog(N, [float(r[key]) * 1e6 for r in rows], "o" + style, color=colour, label="%s, %s + %s ranks" % (lab, ranks, ranks))
ax.set_xlabel("particles"); ax.set_ylabel("time per coupling exchange [us]")
ax.set_title("one coupling exchange over each transport, one MPMD job\n" + stamp, fontsize=6)
ax.grid(True, which="both", alpha=0.3); ax.legend(fontsize=7)
fig.tight_layout(); fig.savefig(os.path.join(out, "exchange_mpi.png"), dpi=120)
print("wrote", os.path.join(out, "exchange_mpi.png"))
PYEOF
