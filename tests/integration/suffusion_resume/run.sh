#!/bin/bash
# cases/suffusion/run.sh RESUME=1 (mini, spheres): the stage 3 of a finished run with
# CHECKPOINT=0.25 is resumed from its 0.75 s checkpoint (the later one removed, as a run killed
# between the two would have left it). Independent expectations:
#  1. the resumed stage 3 reaches TEND and ends where the unbroken run ended: the last line of
#     the time series is the same (restart files carry positions, velocities and histories;
#     tests/integration/restart checks them grain by grain);
#  2. the series of the resumed run holds the unbroken run's rows up to the checkpoint and then
#     its own ones to TEND (suffusion_io.read_timeseries keeps the later row of a time);
#  3. the cost report (analysis/cost.py) costs the last piece only, as its logs hold: it says
#     "resumed: the last piece, from t = 0.75 s", counts (TEND - 0.75 s) / DT3 DEM steps of stage
#     3, gives a DEM rate per particle-step within a factor 2 of the unbroken run's (the same
#     scene, its last quarter), and no paper-scale estimate (the piece has no sealed phase).
source "$(dirname "$0")/../coupled_lib/common.sh"
out="$SCRATCH/suffusion"
run() { SHAPES=sphere SCALE=mini NP=1 CHECKPOINT=0.25 IDEM_RUN="$IDEM_RUN" bash "$SRC/cases/suffusion/run.sh" "$out"; }
run > "$SCRATCH/run1.txt" 2>&1 || { tail -40 "$SCRATCH/run1.txt"; echo "FAIL: the first run failed"; exit 1; }
cp "$out/sphere/results/fines_timeseries.csv" "$SCRATCH/series1.csv"
cp "$out/analysis/cost.md" "$SCRATCH/cost1.md"
last=$(ls -d "$out"/sphere/checkpoints/ckpt.* | sort | tail -1)
rm -rf "$last"
RESUME=1 run > "$SCRATCH/run2.txt" 2>&1 || { tail -40 "$SCRATCH/run2.txt"; echo "FAIL: RESUME=1 failed"; exit 1; }
"$PY" - "$SCRATCH" "$out" "$SRC/cases/suffusion" <<'PYEOF'
import sys, os, re
scratch, out, case = sys.argv[1:4]
sys.path.insert(0, os.path.join(case, "analysis"))
sys.path.insert(0, os.path.join(case, "../../tests/integration/coupled_lib"))
from suffusion_io import read_timeseries
from checklist import check, finish
default = {w[1]: w[3] for w in (l.split() for l in open(os.path.join(case, "dem/in.suffusion")))
           if len(w) >= 4 and w[0] == "variable" and w[2] == "index"}
TEND, DT3 = float(default["TEND"]), float(default["DT3"])
a = read_timeseries(os.path.join(scratch, "series1.csv"))
b = read_timeseries(os.path.join(out, "sphere/results/fines_timeseries.csv"))
check(abs(b["t"][-1] - TEND) < 1e-9, "the resumed stage 3 reached TEND = %g s (last row t = %g s)" % (TEND, b["t"][-1]))
keys = [k for k in a if k != "t"]
check(all(a[k][-1] == b[k][-1] for k in keys), "its last row is the unbroken run's: %s" % {k: int(b[k][-1]) for k in keys})
check(len(a["t"]) == len(b["t"]) and (a["t"] == b["t"]).all(), "the series has the unbroken run's times, each once (%d rows)" % len(b["t"]))
cost = open(os.path.join(out, "analysis/cost.md")).read()
m = re.search(r"resumed: the last piece, from t = (\S+) s", cost)
check(m and abs(float(m.group(1)) - 0.75) < 1e-9, "cost.md: the last piece, from t = %s s (the 0.75 s checkpoint)" % (m.group(1) if m else "?"))
steps = int(re.search(r"DEM steps stage 1\+2 / stage 3 \| \d+ / (\d+)", cost).group(1))
expect = round((TEND - 0.75) / DT3)
check(abs(steps - expect) <= 1, "cost.md: %d DEM steps in the piece (expected (TEND - 0.75 s) / DT3 = %d)" % (steps, expect))
rate = lambda text: float(re.search(r"DEM cost stage 3 \[core-s per particle-step\][^|]*\| (\S+) \|", text).group(1))
r1, r2 = rate(open(os.path.join(scratch, "cost1.md")).read()), rate(cost)
check(0.5 < r2 / r1 < 2.0, "cost.md: DEM rate of the piece %.3g core-s per particle-step, the unbroken run's %.3g" % (r2, r1))
check("Not estimated for sphere" in cost and "total [core-hours] | nan" in cost,
      "cost.md: no paper-scale estimate for the resumed run")
finish("suffusion_resume")
PYEOF
