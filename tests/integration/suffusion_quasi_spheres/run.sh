#!/bin/bash
# Regression of the polyhedral path against the sphere path (issue 5): the mini suffusion scene
# (cases/suffusion, SCALE=mini) with spheres and with AR 1.0 quasi-spheres of 25 and of 100
# corners (NCORNERS; fines and coarse grains alike), and the check that the polyhedra come
# closer to the spheres as the corner count grows. Label `long` (339 s on the 2-core machine,
# 2026-12-13, with another run on the other core), so not in the default `tests/run.sh`;
# run it with `IDEM_LONG_TESTS=1 bash tests/run.sh -L long`.
# Independent expectation: a convex polytope of N corners spread over a sphere departs from it
# by a cap of angular size ~ N^-1/2 (height, and volume and area defects ~ 1/N); every effect of
# the shape on the packing (porosity) and on the fines' transport (rolling resistance of a face,
# interlocking) shrinks with that departure, so from 25 to 100 corners each error against the
# spheres must fall:
#  1. the skeleton porosity error |phi_N - phi_sphere|;
#  2. the error in the fines' distribution over the four zones of Fig. 11 (sum over the zones of
#     |share_N - share_sphere|, in %-points of the inserted fines);
#  3. the error in the permeable fines (Fig. 12's end value).
# Strictly falling, nothing more: the zone shares converge slowly (measured 2026-12-13 with the
# trade study: zone error 50.7 -> 37.5 %-points, permeable 10.5 -> 3.0, porosity 0.0347 ->
# 0.0031), since a faceted fine resting on a face resists rolling until it tips by about the
# face's angular size (~ N^-1/2) while a sphere rolls at once; a fixed bound on the 100-corner
# error would be a number fitted to this run, not an expectation.
source "$(dirname "$0")/../coupled_lib/common.sh"
start=$(date +%s)
run() {  # run NAME SHAPES [NAME VALUE ...]
    local name="$1" shapes="$2"; shift 2
    if ! SHAPES="$shapes" SCALE=mini NP=1 IDEM_RUN="$IDEM_RUN" bash "$SRC/cases/suffusion/run.sh" "$SCRATCH/$name" "$@" \
         > "$SCRATCH/$name.txt" 2>&1; then
        tail -40 "$SCRATCH/$name.txt"; echo "FAIL: cases/suffusion/run.sh failed for $name"; exit 1
    fi
    grep "^SUMMARY" "$SCRATCH/$name.txt" || true
}
run sphere sphere
run corners25 polyhedron NCORNERS 25
run corners100 polyhedron NCORNERS 100
echo "three mini suffusion runs took $(( $(date +%s) - start )) s"
"$PY" - "$SCRATCH" <<'PYEOF'
import csv, os, sys
out = sys.argv[1]
ZONES = ["above top filter", "primary clogging zone", "weak clogging and loss zone", "out of bottom"]

def read(name):
    rows = {r[0]: r[1] for r in csv.reader(open(os.path.join(out, name, "analysis", "shapes.csv"))) if len(r) > 1}
    return dict(porosity=float(rows["porosity after consolidation"]),
                zones=[float(rows["%s [%% of inserted]" % z]) for z in ZONES],
                permeable=float(rows["permeable fines at the end [% of inserted] (Fig. 12)"]),
                inserted=int(rows["fines inserted"]))

s, p25, p100 = read("sphere"), read("corners25"), read("corners100")
fail = []
print("%-12s %9s %s %10s" % ("", "porosity", " ".join("%8s" % z.split()[0] for z in ZONES), "permeable"))
for name, r in (("sphere", s), ("25 corners", p25), ("100 corners", p100)):
    print("%-12s %9.4f %s %10.1f" % (name, r["porosity"], " ".join("%8.2f" % v for v in r["zones"]), r["permeable"]))
if not (s["inserted"] == p25["inserted"] == p100["inserted"] > 0):
    fail.append("the three runs inserted different numbers of fines (%d, %d, %d): not the same scene"
                % (s["inserted"], p25["inserted"], p100["inserted"]))
for what, err in (("1. porosity error", lambda r: abs(r["porosity"] - s["porosity"])),
                  ("2. zone-share error [%-points]", lambda r: sum(abs(a - b) for a, b in zip(r["zones"], s["zones"]))),
                  ("3. permeable-fines error [%-points]", lambda r: abs(r["permeable"] - s["permeable"]))):
    e25, e100 = err(p25), err(p100)
    ok = e100 < e25
    print("%s: 25 corners %.4g, 100 corners %.4g (must fall): %s" % (what, e25, e100, "ok" if ok else "FAIL"))
    if not ok:
        fail.append(what)
if fail:
    print("FAIL: " + "; ".join(fail))
    sys.exit(1)
print("PASS: the polyhedral path comes closer to the sphere path from 25 to 100 corners")
PYEOF
