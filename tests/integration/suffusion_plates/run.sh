#!/bin/bash
# cases/suffusion/run.sh with filter plates (BARS 0.001: 2 mm holes between 1 mm bars), mini,
# spheres, in both implementations: the planes' own plate (PLATEMESH 0, fix wall/hertz/mindlin
# ... bars) and the STL mesh of it for the fines (PLATEMESH 1, dem/filter_plates.lmp, the
# polyhedra's only one). Independent expectations:
#  1. the mesh run defines its plates when the filters open (its FILTER PLATES line, both
#     filters) and wrote the mesh (filter_plate.stl over [-25.5, 25.5] mm^2: 51 mm are 17 pitches
#     of 3 mm, so its solid share is the plate's, 1 - (2/3)^2); the plane run has no such line;
#  2. conservation in both: every line of the time series has inserted = present fines, none
#     lost, the coarse count constant;
#  3. the two implementations agree: at the end the counts above the top filter, inside the
#     skeleton and out of the bottom are the same within 1 % of the fines (the same plate; the
#     grains' paths diverge only through the rounding of different sums, measured 3e-7 m in the
#     median, so only grains within ~0.1 mm of a zone boundary can differ); and the plates hold
#     fines: above the top filter at least 10 % (an ideal filter holds none at mini: all but 4
#     fines enter the skeleton, suffusion_mini).
source "$(dirname "$0")/../coupled_lib/common.sh"
run() { SHAPES=sphere SCALE=mini NP=1 IDEM_RUN="$IDEM_RUN" bash "$SRC/cases/suffusion/run.sh" "$@"; }
run "$SCRATCH/plane" BARS 0.001 > "$SCRATCH/plane.txt" 2>&1 || { tail -40 "$SCRATCH/plane.txt"; echo "FAIL: the run with the planes' plate failed"; exit 1; }
run "$SCRATCH/mesh" BARS 0.001 PLATEMESH 1 > "$SCRATCH/mesh.txt" 2>&1 || { tail -40 "$SCRATCH/mesh.txt"; echo "FAIL: the run with the mesh plate failed"; exit 1; }
"$PY" - "$SCRATCH" "$SRC/cases/suffusion" <<'PYEOF'
import sys, os
scratch, case = sys.argv[1:3]
sys.path.insert(0, os.path.join(case, "analysis"))
sys.path.insert(0, os.path.join(case, "../../tests/integration/coupled_lib"))
from suffusion_io import read_timeseries
sys.path.insert(0, os.path.join(case, "dem"))
from checklist import check, finish
from filter_plate_stl import stl_area
log = lambda run: open(os.path.join(scratch, run, "sphere/dem/log.liggghts"), errors="replace").read()
plates = [l for l in log("mesh").splitlines() if l.startswith("FILTER PLATES")]
check(len(plates) == 1 and " at z = 0 and " in plates[0], "mesh run: %s" % (plates[0] if plates else "no FILTER PLATES line"))
check("FILTER PLATES" not in log("plane"), "plane run: no mesh plates")
share = stl_area(os.path.join(scratch, "mesh/sphere/dem/filter_plate.stl")) / 0.051 ** 2
check(abs(share - (1 - (2 / 3) ** 2)) < 1e-9, "filter_plate.stl: solid share %.6f of its square, 1 - (2/3)^2 = %.6f (17 whole pitches)" % (share, 1 - (2 / 3) ** 2))
end = {}
for run in ("plane", "mesh"):
    ts = read_timeseries(os.path.join(scratch, run, "sphere/results/fines_timeseries.csv"))
    good = ((ts["inserted"] == ts["present"]).all() and (ts["lost"] == 0).all() and len(set(ts["coarse"])) == 1)
    check(good, "%s run: inserted = present, nothing lost, %d coarse grains throughout (%d rows)" % (run, ts["coarse"][0], len(ts["t"])))
    end[run] = {k: int(ts[k][-1]) for k in ("inserted", "above_top_filter", "inside_skeleton", "below_bottom_filter")}
n = end["plane"]["inserted"]
check(end["mesh"]["inserted"] == n, "both runs inserted %d fines" % n)
for k in ("above_top_filter", "inside_skeleton", "below_bottom_filter"):
    check(abs(end["plane"][k] - end["mesh"][k]) <= 0.01 * n, "%s: plane's plate %d, mesh plate %d (within 1 %% of %d)" % (k, end["plane"][k], end["mesh"][k], n))
check(end["mesh"]["above_top_filter"] >= 0.1 * n, "the plates hold fines: %d of %d above the top filter" % (end["mesh"]["above_top_filter"], n))
finish("suffusion_plates")
PYEOF
