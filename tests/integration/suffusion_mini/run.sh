#!/bin/bash
# The mini suffusion scene (cases/suffusion, SCALE=mini) end to end: stage 1 (skeleton), stage 2
# (servo consolidation under 100 kPa), stage 3 (coupled with idemFoam through idem-run), for
# spheres; SUFFUSION_TEST_SHAPES="sphere polyhedron" adds the polyhedra (measured on the 2-core
# machine, shared: spheres 34-40 s, polyhedra 164-212 s, over the CI budget of this test, so not
# by default). Needs idemFoam (CTest label foam: see the report; this folder's name does not
# match CMakeLists' idemfoam_* rule). Independent expectations, per shape:
#  1. conservation: the domain is closed (cylinder, basin floor below the bottom filter), so every
#     line of the time series has inserted = present fines and no atom lost; the fines in the end
#     dump are as many as the inserted ones; the coarse count never changes;
#  2. porosity of the consolidated skeleton, recomputed here from the stage-2 dump (solid volume
#     from the equivalent diameters) and the top filter height, between 0.30 and 0.46: frictional
#     random packings lie between random close packing (0.36 for equal spheres, lower for a
#     graded mix: ~0.33 here) and random loose packing (~0.44 for friction ~0.2), plus the
#     wall effect of a cylinder only 7-14 grains wide (+0.01-0.03); polyhedra pack denser than
#     spheres in the paper (0.343-0.381 against 0.394); below 0.30 would mean grains squeezed
#     into each other, above 0.46 a packing that is not consolidated; for spheres the height is
#     also checked against the highest grain top in the dump (within 0.5 mm, the Hertz overlap
#     bound of the load);
#  3. servo load: the mean force on the top plate over the last servo chunk within 1 % of
#     100 kPa x pi (0.025 m)^2 = 196.35 N;
#  4. filters: no fine inserted and none below the top filter while the filters are sealed
#     (t < TSEAL); some below it at the end (the 2 mm opening passes every fine of <= 1.2 mm);
#     none below the bottom filter before the filters open.
#  5. force network (analysis/force_network.py): every contact once (ids ordered, no pair twice)
#     and between grains of the dump, at the end of stage 2 and in every stage-3 snapshot (at
#     least 3, the last at TEND, with the skeleton frozen only contacts of fines); spheres: every
#     grain away from the walls is in force balance with its listed contacts (no gravity, at
#     rest: sum over those grains of |sum F| within 1 % of sum |F|; a missing, doubled or
#     mis-signed contact breaks it; the polyhedral skeleton still moves at ~15 mm/s at the end
#     of stage 2, so it is only reported); the strong contacts (above the mean normal force) are
#     25-50 % of the skeleton's contacts and carry 55-90 % of its normal load (Radjai et al.
#     1998: ~40 % carry ~70 %);
#  6. pore sections (analysis/pore_sections.py): the section areas integrated over height give
#     each checked grain's volume to 1e-6 (9-digit VTK vertices for polyhedra), the rasterised
#     solid volume of the column the grains' volume within 2 %, and the mean section porosity is
#     within 0.05 of the skeleton's (the sections miss the loose layers at the filters);
#  (the analysis modules themselves: integration.suffusion_analysis, analysis_test.py here).
source "$(dirname "$0")/../coupled_lib/common.sh"
out="$SCRATCH/suffusion"
shapes="${SUFFUSION_TEST_SHAPES:-sphere}"
start=$(date +%s)
if ! SHAPES="$shapes" SCALE=mini NP=1 IDEM_RUN="$IDEM_RUN" bash "$SRC/cases/suffusion/run.sh" "$out" > "$SCRATCH/run.txt" 2>&1; then
    tail -40 "$SCRATCH/run.txt"; echo "FAIL: cases/suffusion/run.sh failed"; exit 1
fi
cat "$SCRATCH/run.txt"
echo "mini suffusion scene took $(( $(date +%s) - start )) s"
# scene_checks OUTDIR REFERENCE SHAPE...: checks 1-6 on each shape's run in OUTDIR, and check 7
# when REFERENCE is yes (the 1+1 run; the 2+2 run is another packing, compared in 8)
scene_checks() {
PYTHONPATH="$SRC/tests/integration/coupled_lib" "$PY" - "$1" "$SRC/cases/suffusion/dem/in.suffusion" "$2" "${@:3}" <<'PYEOF'
import sys, os, csv, math
import numpy as np
out, script, reference, shapes = sys.argv[1], sys.argv[2], sys.argv[3] == "yes", sys.argv[4:]
sys.path.insert(0, os.path.join(os.path.dirname(script), "../analysis"))
from suffusion_io import read_dump, stage3_snapshots
default = {}
for line in open(script):
    w = line.split()
    if len(w) >= 4 and w[0] == "variable" and w[2] == "index":
        default[w[1]] = w[3]
TSEAL, NCOARSE = float(default["TSEAL"]), int(default["NCOARSE"])
F_TARGET = 1e5 * math.pi * 0.025**2
import checklist
from checklist import check
def read_vars(p):
    return {w[1]: float(w[3]) for w in (l.split() for l in open(p)) if len(w) >= 4 and w[0] == "variable"}
for s in shapes:
    res = os.path.join(out, s, "results")
    v = read_vars(os.path.join(res, "stage2.vars"))
    ztop = v["zPlate"]
    # 1. conservation
    rows = [r for r in csv.DictReader(l for l in open(os.path.join(res, "fines_timeseries.csv")) if not l.startswith("#"))]
    bad = [r for r in rows if int(r["inserted"]) != int(r["present"]) or int(r["lost"]) != 0
           or int(r["coarse"]) != NCOARSE
           or int(r["above_top_filter"]) + int(r["inside_skeleton"]) + int(r["below_bottom_filter"]) != int(r["present"])]
    check(not bad, "%s: %d time-series lines, inserted = present = sum of the zones, nothing lost, %d coarse grains throughout%s"
          % (s, len(rows), NCOARSE, "" if not bad else " (first bad line: %s)" % bad[0]))
    fines = read_dump(os.path.join(res, "fines_end.dump"))
    ins = int(rows[-1]["inserted"])
    check(len(fines["id"]) == ins and ins > 0, "%s: %d fines in the end dump, %d inserted" % (s, len(fines["id"]), ins))
    # 2. porosity
    sk = read_dump(os.path.join(res, "skeleton.dump"))
    L = sk["f_shapes[2]"] if "f_shapes[2]" in sk else sk["diameter"]
    vs = np.sum(math.pi / 6 * L**3)
    n = 1 - vs / (math.pi * 0.025**2 * ztop)
    check(len(L) == NCOARSE, "%s: %d coarse grains in the skeleton (asked %d)" % (s, len(L), NCOARSE))
    check(0.30 <= n <= 0.46, "%s: porosity %.4f (skeleton height %.2f mm; plausible 0.30-0.46; the scene reports %.4f)" % (s, n, 1e3 * ztop, v["POROSITY"]))
    if "diameter" in sk:
        top = np.max(sk["z"] + 0.5 * sk["diameter"])
        check(0 <= top - ztop < 5e-4, "%s: highest grain top %.3f mm vs top filter %.3f mm (overlap %.3f mm, < 0.5)" % (s, 1e3 * top, 1e3 * ztop, 1e3 * (top - ztop)))
    # 3. servo load
    servo = [r for r in csv.DictReader(open(os.path.join(res, "servo.csv"))) if r["stage"] == "2"]
    f = float(servo[-1]["force"])
    check(abs(f / F_TARGET - 1) <= 0.01, "%s: top plate force %.2f N vs 100 kPa x plate area %.2f N (rel %.2e, tol 0.01)" % (s, f, F_TARGET, f / F_TARGET - 1))
    # 4. filters
    sealed = [r for r in rows if float(r["t"]) < TSEAL - 1e-9]
    leak = [r for r in sealed if int(r["inserted"]) or int(r["permeable"]) or int(r["below_bottom_filter"])]
    check(sealed and not leak, "%s: %d lines with the filters sealed (t < %g s): no fines inserted, none below the top filter" % (s, len(sealed), TSEAL))
    perm = int(rows[-1]["permeable"])
    check(perm > 0, "%s: %d of %d fines below the top filter at the end" % (s, perm, ins))
    zf = fines["z"]
    check(int(np.sum(zf <= ztop)) == perm, "%s: end dump: %d fines at or below the top filter, time series %d" % (s, int(np.sum(zf <= ztop)), perm))
    # 5. force network
    for label, cpath, ppath in [("end of stage 2", os.path.join(res, "contacts_stage2.txt"), os.path.join(res, "skeleton.dump"))] + \
            [("stage 3 t = %.3g s" % t, c, p) for t, c, p in stage3_snapshots(res)]:
        c, g = read_dump(cpath), read_dump(ppath)
        i1, i2 = c["c_contacts[10]"].astype(int), c["c_contacts[11]"].astype(int)
        ids = set(g["id"].astype(int).tolist())
        once = len(set(zip(i1.tolist(), i2.tolist()))) == len(i1) and bool(np.all(i1 < i2))
        known = all(i in ids for i in np.concatenate([i1, i2]).tolist())
        if label.startswith("stage 3"):
            types = dict(zip(g["id"].astype(int).tolist(), g["type"].astype(int).tolist()))
            known &= all(types[a] == 2 or types[b] == 2 for a, b in zip(i1.tolist(), i2.tolist()))
        check(once and known, "%s: %s: %d contacts, each once, between grains of the dump%s"
              % (s, label, len(i1), " (each with a fine: skeleton frozen)" if label.startswith("stage 3") else ""))
    snaps = stage3_snapshots(res)
    check(len(snaps) >= 3 and abs(snaps[-1][0] - float(default["TEND"])) < 1e-6,
          "%s: %d stage-3 snapshots, the last at t = %.4g s (TEND %s)" % (s, len(snaps), snaps[-1][0] if snaps else -1, default["TEND"]))
    c = read_dump(os.path.join(res, "contacts_stage2.txt"))
    idx = {int(i): k for k, i in enumerate(sk["id"])}
    F = np.column_stack([c["c_contacts[%d]" % k] + c["c_contacts[%d]" % (k + 3)] for k in (4, 5, 6)])
    k1 = np.array([idx[int(i)] for i in c["c_contacts[10]"]]); k2 = np.array([idx[int(i)] for i in c["c_contacts[11]"]])
    net, mag = np.zeros((len(sk["id"]), 3)), np.zeros(len(sk["id"]))
    np.add.at(net, k1, F); np.add.at(net, k2, -F)  # the force on the second atom is minus the first's
    np.add.at(mag, k1, np.linalg.norm(F, axis=1)); np.add.at(mag, k2, np.linalg.norm(F, axis=1))
    rho = np.hypot(sk["x"], sk["y"])
    free = (rho + sk["radius"] < 0.025 - 1e-4) & (sk["z"] - sk["radius"] > 1e-4) & (sk["z"] + sk["radius"] < ztop - 1e-4) & (mag > 0)
    imb = float(np.sum(np.linalg.norm(net[free], axis=1)) / np.sum(mag[free]))
    if "diameter" in sk:
        check(imb < 0.01, "%s: force balance of the %d grains away from the walls: sum |sum F| / sum |F| = %.2e (tol 0.01)" % (s, int(free.sum()), imb))
    else:
        print("info %s: force balance of the %d grains away from the walls: sum |sum F| / sum |F| = %.2e (not at rest: only reported)" % (s, int(free.sum()), imb))
    fnrows = [r for r in csv.DictReader(open(os.path.join(out, "analysis", "force_network.csv")))
              if r["shape"] == s and r["snapshot"] == "end of stage 2" and r["pair"] == "all" and r["contact_type"] == "all"]
    sh, ld = float(fnrows[0]["strong_percent_of_contacts"]), float(fnrows[0]["strong_percent_of_normal_load"])
    check(25 <= sh <= 50 and 55 <= ld <= 90, "%s: strong contacts %.1f %% of the skeleton's, carrying %.1f %% of its normal load (25-50, 55-90)" % (s, sh, ld))
    # 6. pore sections
    vc = next(r for r in csv.DictReader(open(os.path.join(out, "analysis", "section_volume_check.csv"))) if r["shape"] == s)
    check(float(vc["worst_relative_error_per_grain"]) < 1e-6 and abs(float(vc["raster_solid_volume_over_grain_volume"]) - 1) < 0.02,
          "%s: section areas over height = grain volume to %s (%s grains, tol 1e-6); raster solid volume / grain volume %s (tol 0.02)"
          % (s, vc["worst_relative_error_per_grain"], vc["grains"], vc["raster_solid_volume_over_grain_volume"]))
    sec = [r for r in csv.DictReader(open(os.path.join(out, "analysis", "pore_sections_summary.csv"))) if r["shape"] == s]
    nsec = float(np.mean([float(r["section_porosity"]) for r in sec]))
    check(abs(nsec - v["POROSITY"]) < 0.05 and all(int(r["pores"]) > 0 for r in sec),
          "%s: %d sections, pores %s, mean section porosity %.4f vs skeleton %.4f (tol 0.05)"
          % (s, len(sec), "/".join(r["pores"] for r in sec), nsec, v["POROSITY"]))
# 7. analysis, Fig. 16: mass per size is conserved over the zones, so the zones' gradings (from
#    the CSV) weighted by the zones' masses (from the end dump, the analysis' default boundaries)
#    give the inlet grading back, to the CSV's rounding
rows = list(csv.DictReader(open(os.path.join(out, "analysis", "fig16_grading.csv"))))
for s in shapes:
    fines = read_dump(os.path.join(out, s, "results", "fines_end.dump"))
    d = fines["f_shapes[2]"] if "f_shapes[2]" in fines else fines["diameter"]
    z = fines["z"]
    ztop = read_vars(os.path.join(out, s, "results", "stage2.vars"))["zPlate"]
    zp = 0.5 * ztop
    masks = {"above top filter": z > ztop, "primary clogging zone": (z <= ztop) & (z > zp),
             "weak clogging and loss zone": (z <= zp) & (z >= 0.0), "out of bottom": z < 0.0}
    mine = [r for r in rows if r["shape"] == s]
    worst = 0.0
    for x in sorted({r["diameter_m"] for r in mine}):
        at = {r["zone"]: float(r["mass_percent_finer"]) for r in mine if r["diameter_m"] == x}
        total = sum(float(np.sum(d[m] ** 3)) for m in masks.values())
        recon = sum(at[zone] * float(np.sum(d[m] ** 3)) for zone, m in masks.items() if m.any())
        worst = max(worst, abs(recon / total - at["inlet (all inserted)"]))
    check(worst < 0.01, "%s: zone gradings weighted by zone mass give the inlet grading back (worst %.4f %%-points, tol 0.01)" % (s, worst))
# 7. regression against the stored sphere reference (cases/suffusion/reference/mini_sphere.csv):
#    porosity within 0.005 (the spread of the packing between code changes that only reorder
#    round-off: 0.4036 -> 0.4066 in session 2), skeleton height within 0.5 mm (the Hertz overlap
#    bound of the load), inserted fines within 1 %, the share of the inserted fines per zone within
#    3 %-points (the 1+1 vs 2+2 ranks tolerance below); a changed contact law, servo, drag or filter
#    moves at least one of them further
if reference and "sphere" in shapes:
    ref = {r["quantity"]: (float(r["value"]), float(r["tolerance"]))
           for r in csv.DictReader(l for l in open(os.path.join(os.path.dirname(script), "../reference/mini_sphere.csv")) if not l.startswith("#"))}
    res = os.path.join(out, "sphere", "results")
    v = read_vars(os.path.join(res, "stage2.vars"))
    last = [r for r in csv.DictReader(l for l in open(os.path.join(res, "fines_timeseries.csv")) if not l.startswith("#"))][-1]
    ins = float(last["inserted"])
    got = dict(porosity=v["POROSITY"], skeleton_height_m=v["zPlate"], inserted=ins,
               above_top_filter_share=float(last["above_top_filter"]) / ins,
               inside_skeleton_share=float(last["inside_skeleton"]) / ins,
               below_bottom_filter_share=float(last["below_bottom_filter"]) / ins)
    for q, (want, tol) in ref.items():
        check(abs(got[q] - want) <= tol, "sphere reference: %s %.6g vs stored %.6g (tol %g)" % (q, got[q], want, tol))
sys.exit(0 if checklist.passed else 1)
PYEOF
}
scene_checks "$out" yes $shapes
# 8. ranks: the spheres again on 2 DEM + 2 CFD ranks (SUFFUSION_TEST_RANKS=0 skips it), the column
#    split across x on both sides (dem/in.suffusion's processors * * 1, decomposeParDict (2 1 1)),
#    so contacts, wall contacts and fines cross the rank boundary. Checks 1-6 again on that run
#    (conservation, the servo load, each contact once and the force balance of the grains away
#    from the walls: a contact lost or doubled at the boundary breaks them). Against the 1+1 run:
#    each rank inserts its part of a layer with its own random stream, so 2 ranks build another
#    packing of the same grading, not a rounded copy; the yardstick is the spread over insertion
#    seeds, measured with seed_spread.sh here (8 seeds, 1 rank, 2026-12-13: porosity sd 0.0019,
#    height sd 0.097 mm, contacts per grain sd 0.073), and the difference of two packings must
#    stay within 4 sd x sqrt(2): porosity 0.011, height 0.55 mm, contacts per grain 0.41. Each
#    zone count within 3 % of the inserted fines (13 of ~440; the mini's zones hold ~0, ~435, ~3
#    fines, so a Poisson spread of a few fines).
if [[ "${SUFFUSION_TEST_RANKS:-2}" == 2 ]]; then
  start=$(date +%s)
  if ! SHAPES=sphere SCALE=mini NP=2 NP_CFD=2 IDEM_RUN="$IDEM_RUN" bash "$SRC/cases/suffusion/run.sh" "$out.np2" > "$SCRATCH/run2.txt" 2>&1; then
      tail -40 "$SCRATCH/run2.txt"; echo "FAIL: cases/suffusion/run.sh on 2 + 2 ranks failed"; exit 1
  fi
  grep SUMMARY "$SCRATCH/run2.txt"
  echo "2 + 2 ranks took $(( $(date +%s) - start )) s"
  scene_checks "$out.np2" no sphere | sed 's/^\(ok  \|FAIL\) /&2+2 ranks: /'
  PYTHONPATH="$SRC/tests/integration/coupled_lib" "$PY" - "$out/sphere/results" "$out.np2/sphere/results" "$SRC/cases/suffusion/analysis" <<'PYEOF'
import sys, csv, math
sys.path.insert(0, sys.argv[3])
from suffusion_io import skeleton_summary
def rows(res):
    return [r for r in csv.DictReader(l for l in open(res + "/fines_timeseries.csv") if not l.startswith("#"))]
import checklist
from checklist import check
sa, sb = skeleton_summary(sys.argv[1]), skeleton_summary(sys.argv[2])
for q, sd in (("porosity", 0.0019), ("height_m", 9.7e-5), ("coordination_number", 0.073)):
    tol = 4 * math.sqrt(2) * sd
    check(abs(sa[q] - sb[q]) <= tol, "2+2 ranks: skeleton %s %.6g vs %.6g on 1+1 (tol %.2g = 4 sd x sqrt 2 of the seed spread)" % (q, sb[q], sa[q], tol))
a, b = rows(sys.argv[1]), rows(sys.argv[2])
ins = int(a[-1]["inserted"])
for zone in ("above_top_filter", "inside_skeleton", "below_bottom_filter"):
    za, zb = int(a[-1][zone]), int(b[-1][zone])
    check(abs(za - zb) <= 0.03 * ins, "2+2 ranks: %s %d vs %d on 1+1 (tol %.0f = 3 %% of %d)" % (zone, zb, za, 0.03 * ins, ins))
sys.exit(0 if checklist.passed else 1)
PYEOF
fi
echo "PASS: mini suffusion scene (conservation, porosity, servo load, filters, force network, pore sections, 1+1 vs 2+2 ranks)"
