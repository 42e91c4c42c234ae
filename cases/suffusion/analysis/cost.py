#!/usr/bin/python3
"""cost.py OUTDIR [--quiet] [--shapes ...]: where the time of a suffusion run goes, and what the paper scale
would cost (issue 5, "Cost and scale").

Per shape, from the logs the run leaves: wall time per stage (results/timing.txt); DEM steps and
particle-steps (stage logs; the fines present over time from fines_timeseries.csv); the stage-3
DEM time split as LIGGGHTS 3.8 prints it (Pair = the narrow phase of the contact detection and
the contact forces, Neigh = the broad phase: neighbour lists of bounding spheres, Comm, Other =
integration, walls, the coupling fix and its wait for the fluid side); the fluid solver's own CPU
time (idemFoam's ExecutionTime; its ClockTime includes waiting for the DEM side); CFD steps and
cells. The exchange itself is not separable in the logs: its share is the number of exchanges x
the cost of one exchange measured by validation/perf-exchange (results/exchange_cost.csv).

The paper-scale estimate scales the measured costs per particle-step (DEM) and per cell-step
(CFD) to the paper's numbers (Table 3 / section 3.2: 1500 coarse grains, fines 5 % of their mass,
DEM 4e-7 s, CFD 2e-4 s, 12 s; stages 1-2 as cases/suffusion/run.sh's `paper` scale). It assumes
the cost per particle-step does not depend on the number of particles (linear-cost neighbour
search); FREEZE 0 (the paper's moving skeleton) adds the coarse-coarse contacts
in stage 3 (costed at the moving skeleton's rate of stages 1-2). Writes OUTDIR/analysis/cost.csv and cost.md."""
import csv, glob, math, os, re, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "../../.."))


def loops(log):
    """Sum of LIGGGHTS's run blocks in one log: loop time, steps, and the time split."""
    tot = dict(loop=0.0, steps=0, Pair=0.0, Neigh=0.0, Comm=0.0, Outpt=0.0, Other=0.0, procs=1)
    if not os.path.exists(log):
        return tot
    for m in re.finditer(r"Loop time of (\S+) on (\d+) procs for (\d+) steps", open(log, errors="replace").read()):
        tot["loop"] += float(m.group(1))
        tot["procs"] = int(m.group(2))
        tot["steps"] += int(m.group(3))
    for key in ("Pair", "Neigh", "Comm", "Outpt", "Other"):
        tot[key] = sum(float(x) for x in re.findall(r"^%s +time \(%%\) = (\S+)" % key, open(log, errors="replace").read(), re.M))
    return tot


def stage_walls(path):
    t = {}
    for l in open(path):
        k, v = l.split()
        t[k] = float(v)
    return {s: t.get("stage%d_end" % s, math.nan) - t.get("stage%d_start" % s, math.nan) for s in (1, 2, 3)}


def exchange_cost(n):
    """Seconds per exchange for n particles: validation/perf-exchange's shm median, interpolated
    linearly in n between its measured counts (None without that file)."""
    f = os.path.join(ROOT, "validation/perf-exchange/results/exchange_cost.csv")
    if not os.path.exists(f):
        return None
    pts = []
    for r in csv.DictReader(l for l in open(f) if not l.startswith("#")):
        try:
            pts.append((float(r["particles"]), float(r["shm_median_s"])))
        except (KeyError, ValueError):
            return None
    pts.sort()
    for (n0, c0), (n1, c1) in zip(pts, pts[1:]):
        if n0 <= n <= n1:
            return c0 + (c1 - c0) * (n - n0) / (n1 - n0)
    return pts[-1][1] * n / pts[-1][0] if n > pts[-1][0] else pts[0][1]


def shape_cost(d):
    res = os.path.join(d, "results")
    walls = stage_walls(os.path.join(res, "timing.txt"))
    s1, s2, s3 = loops(os.path.join(d, "dem/log.stage1")), loops(os.path.join(d, "dem/log.stage2")), loops(os.path.join(d, "dem/log.liggghts"))
    if s1["steps"] == 0:   # SPLIT_POLY=0: the three stages in the one log of idem-run's DEM process
        sys.exit("cost.py: %s has no dem/log.stage1: with SPLIT_POLY=0 the stages share one log and "
                 "cannot be costed apart (run with SPLIT_POLY=1, the default)" % d)
    ts = [r for r in csv.DictReader(open(os.path.join(res, "fines_timeseries.csv"))) if None not in r.values()]
    # particle-steps of stage 3: present grains integrated over the series
    dt3 = None
    for l in open(os.path.join(res, "stage3.vars")):
        m = re.match(r"variable DT3 equal (\S+)", l)
        if m:
            dt3 = float(m.group(1))
    ps3 = 0.0
    for a, b in zip(ts, ts[1:]):
        n = 0.5 * (int(a["present"]) + int(a["coarse"]) + int(b["present"]) + int(b["coarse"]))
        ps3 += n * (float(b["t"]) - float(a["t"])) / dt3
    ncoarse = int(ts[-1]["coarse"])
    cfdlog = open(os.path.join(d, "cfd/log.idemFoam"), errors="replace").read()
    ex = [float(x) for x in re.findall(r"ExecutionTime = (\S+) s", cfdlog)]
    cl = [float(x) for x in re.findall(r"ClockTime = (\S+) s", cfdlog)]
    cfd_steps = len(re.findall(r"^Time = ", cfdlog, re.M))
    m = re.search(r"^nProcs *: *(\d+)", cfdlog, re.M)
    cfd_procs = int(m.group(1)) if m else 1
    m = re.search(r"nCells: (\d+)", open(os.path.join(d, "cfd/log.blockMesh"), errors="replace").read())
    cells = int(m.group(1)) if m else 0
    nfine_end = int(ts[-1]["present"])
    ec = exchange_cost(ncoarse + nfine_end)
    return dict(walls=walls, s1=s1, s2=s2, s3=s3, ps12=(s1["steps"] + s2["steps"]) * ncoarse, ps3=ps3,
                ncoarse=ncoarse, nfines=nfine_end, cfd_cpu=ex[-1] if ex else math.nan, cfd_procs=cfd_procs,
                cfd_clock=cl[-1] if cl else math.nan, cfd_steps=cfd_steps, cells=cells,
                exchange_s=(ec * cfd_steps) if ec is not None else math.nan)


# Costs in core-seconds. The DEM side waits while the fluid side computes (they alternate), so
# its own work is the loop time less about one CFD rank's CPU time, on each of its ranks.
def dem3_rate(c):
    return c["s3"]["procs"] * (c["s3"]["loop"] - c["cfd_cpu"]) / c["ps3"]


def dem12_rate(c):
    return c["s1"]["procs"] * (c["s1"]["loop"] + c["s2"]["loop"]) / c["ps12"]


def cfd_rate(c):
    return c["cfd_procs"] * c["cfd_cpu"] / (c["cells"] * c["cfd_steps"])


# the paper's scene (Table 3, sect. 3.2; cases/suffusion/run.sh `paper`): grains, steps, cells
PAPER = dict(ncoarse=1500, dt=4e-7, t_end=12.0, cfd_dt=2e-4, t_stage12=4 * 0.15 + 0.1,
             cells=12 * round((0.144 + 0.024) / 0.012), t_in=(1.0, 7.0))


def main():
    out = sys.argv[1]
    # shapes: run.sh's SHAPES tokens or folder names (polyhedron:X is the folder poly_arX)
    shapes = [a for a in sys.argv[sys.argv.index("--shapes") + 1:] if not a.startswith("--")] if "--shapes" in sys.argv else \
        [s for s in ["sphere", "polyhedron"] + sorted(os.path.basename(p) for p in glob.glob(os.path.join(out, "poly_ar*")))
         if os.path.isdir(os.path.join(out, s))]
    shapes = ["poly_ar" + s.split(":", 1)[1] if s.startswith("polyhedron:") else s for s in shapes]
    os.makedirs(os.path.join(out, "analysis"), exist_ok=True)
    load = open("/proc/loadavg").read().split()[:3]
    rows, md = [], ["# Cost of the suffusion run (cases/suffusion/analysis/cost.py)", "",
                    "Machine: %s, %d cores; load average at the time of this report %s (wall times of a loaded"
                    % (os.uname().nodename, os.cpu_count(), " ".join(load)),
                    "machine overstate the costs below).", ""]
    md += ["| | " + " | ".join(shapes) + " |", "|---|" + "---|" * len(shapes)]
    C = {s: shape_cost(os.path.join(out, s)) for s in shapes}

    def line(name, f):
        md.append("| %s | %s |" % (name, " | ".join(f(C[s]) for s in shapes)))
        rows.append([name] + [f(C[s]) for s in shapes])
    line("coarse grains / fines at the end", lambda c: "%d / %d" % (c["ncoarse"], c["nfines"]))
    line("wall time stage 1 / 2 / 3 [s]", lambda c: "%.0f / %.0f / %.0f" % (c["walls"][1], c["walls"][2], c["walls"][3]))
    line("DEM steps stage 1+2 / stage 3", lambda c: "%d / %d" % (c["s1"]["steps"] + c["s2"]["steps"], c["s3"]["steps"]))
    line("DEM ranks (stage 3), CFD ranks", lambda c: "%d, %d" % (c["s3"]["procs"], c["cfd_procs"]))
    line("CFD steps, cells", lambda c: "%d, %d" % (c["cfd_steps"], c["cells"]))
    for key, what in (("Pair", "contact detection (narrow phase) + contact forces (Pair)"),
                      ("Neigh", "contact detection, broad phase (Neigh)"), ("Comm", "MPI communication (Comm)"),
                      ("Other", "integration, walls, coupling fix incl. waiting for the fluid (Other)")):
        line("stage 3 DEM: " + what + " [s, % of DEM loop]",
             lambda c, k=key: "%.1f (%.0f %%)" % (c["s3"][k], 100 * c["s3"][k] / c["s3"]["loop"]) if c["s3"]["loop"] else "?")
    line("fluid solve: idemFoam CPU (ExecutionTime) [s]", lambda c: "%.1f" % c["cfd_cpu"])
    line("exchange: CFD steps x one measured exchange [s]", lambda c: "%.3f" % c["exchange_s"])
    line("DEM cost stage 3 [core-s per particle-step] (ranks x (loop time less the wait for the fluid))",
         lambda c: "%.3g" % dem3_rate(c))
    line("DEM cost stages 1-2 [core-s per particle-step]", lambda c: "%.3g" % dem12_rate(c))
    line("CFD cost [core-s per cell-step]", lambda c: "%.3g" % cfd_rate(c))
    # paper scale: fines in proportion to the coarse mass, as many per coarse grain as here x
    # (paper fines fraction 0.05 / this run's)
    ff = None
    for s in shapes:
        v = open(os.path.join(out, s, "dem/in.liggghts")).read()
        m = re.search(r"variable FINEFRAC index (\S+)", v)
        ff = float(m.group(1)) if m else 0.003     # in.suffusion's mini default
    md += ["", "## Estimate for the `paper` scale", "",
           "From the measured costs per particle-step and per cell-step above, scaled to the paper's",
           "%d coarse grains, fines at 5 %% of their mass (here %.3g %%: fines per coarse grain x %.3g), DEM step %g s,"
           % (PAPER["ncoarse"], 100 * ff, 0.05 / ff, PAPER["dt"]),
           "CFD step %g s, %g s of suffusion, fines entering between %g and %g s, %g s of skeleton"
           % (PAPER["cfd_dt"], PAPER["t_end"], PAPER["t_in"][0], PAPER["t_in"][1], PAPER["t_stage12"]),
           "generation and consolidation, %d cells. In stage 3 the paper's skeleton moves (FREEZE 0): its" % PAPER["cells"],
           "grains are costed at the stages-1-2 rate (a moving, loaded skeleton), the fines at this run's",
           "stage-3 rate (fines in a frozen skeleton; at 5 % the fines touch each other more: a lower bound",
           "for them). One core, cost linear in the number of particles.", "",
           "| | " + " | ".join(shapes) + " |", "|---|" + "---|" * len(shapes)]
    est = {}
    for s in shapes:
        c = C[s]
        nf = c["nfines"] * PAPER["ncoarse"] / c["ncoarse"] * 0.05 / ff
        # mean fines present: 0 until 1 s, growing to nf at 7 s, nf to 12 s
        t0, t1 = PAPER["t_in"]
        mean_f = nf * (0.5 * (t1 - t0) + (PAPER["t_end"] - t1)) / PAPER["t_end"]
        steps3 = PAPER["t_end"] / PAPER["dt"]
        c3, c12 = dem3_rate(c), dem12_rate(c)    # frozen skeleton + fines; moving, loaded skeleton
        dem3 = (c12 * PAPER["ncoarse"] + c3 * mean_f) * steps3
        dem12 = c12 * PAPER["t_stage12"] / PAPER["dt"] * PAPER["ncoarse"]
        cfd = cfd_rate(c) * PAPER["cells"] * PAPER["t_end"] / PAPER["cfd_dt"]
        est[s] = dict(nf=nf, dem3=dem3, dem12=dem12, cfd=cfd)
    for name, f in (("fines", lambda e: "%.0f" % e["nf"]),
                    ("DEM stages 1-2 [core-hours]", lambda e: "%.1f" % (e["dem12"] / 3600)),
                    ("DEM stage 3 [core-hours]", lambda e: "%.0f" % (e["dem3"] / 3600)),
                    ("CFD [core-hours]", lambda e: "%.2f" % (e["cfd"] / 3600)),
                    ("total [core-hours]", lambda e: "%.0f" % ((e["dem12"] + e["dem3"] + e["cfd"]) / 3600))):
        md.append("| %s | %s |" % (name, " | ".join(f(est[s]) for s in shapes)))
        rows.append(["paper estimate: " + name] + [f(est[s]) for s in shapes])
    md += ["", "Wall time on P DEM ranks: total / (P x parallel efficiency); the efficiency on 2 ranks",
           "is measured by running this scene with NP=2 (tests/integration/suffusion_mini does for spheres)."]
    with open(os.path.join(out, "analysis", "cost.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity"] + shapes)
        w.writerows(rows)
    open(os.path.join(out, "analysis", "cost.md"), "w").write("\n".join(md) + "\n")
    if "--quiet" not in sys.argv:
        print("\n".join(md))
    print("suffusion: the paper scale would take about %s on one core, estimated from this run (%s)"
          % (", ".join("%s %.0f core-hours" % (s, (est[s]["dem12"] + est[s]["dem3"] + est[s]["cfd"]) / 3600) for s in shapes),
             os.path.join(out, "analysis", "cost.md")))


if __name__ == "__main__":
    main()
