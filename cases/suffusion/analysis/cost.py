#!/usr/bin/python3
"""cost.py OUTDIR [--quiet] [--shapes ...] [--fines-from OUTDIR2]: where the time of a suffusion
run goes, and what the paper scale would cost (issue 5, "Cost and scale").

Per shape, from the logs the run leaves: wall time per stage (results/timing.txt); DEM steps and
particle-steps (stage logs; the fines present over time from fines_timeseries.csv); the stage-3
DEM time split as LIGGGHTS 3.8 prints it (Pair = the narrow phase of the contact detection and
the contact forces, Neigh = the broad phase: neighbour lists of bounding spheres, Comm, Other =
integration, walls, the coupling fix and its wait for the fluid side); the DEM's CPU time and
its wait for the fluid per run (fix couple/foam's "run cost" line; older logs: loop time less
the fluid's CPU time); the fluid solver's own CPU time (idemFoam's ExecutionTime; its ClockTime
includes waiting for the DEM side); CFD steps and cells. The exchange itself is not separable in
the logs: its share is the number of exchanges x the cost of one exchange measured by
validation/perf-exchange (results/exchange_cost.csv).

The paper-scale estimate scales the measured costs to the paper's numbers (Table 3 / section
3.2: 1500 coarse grains, fines 5 % of their mass, DEM 4e-7 s, CFD 2e-4 s, 12 s; stages 1-2 as
cases/suffusion/run.sh's `paper` scale): the DEM per particle-step (the moving skeleton at the
rate of stage 3's sealed run when the run's skeleton moved, else at the stages-1-2 rate, a lower
bound; the fines at this run's own rate per fine-step), the fluid per CFD step as alpha + beta x
fines present, fitted over this run (cfd_fit). A run without fines (e.g. SCALE=paper with TEND
0.02, which ends in the sealed phase) takes the fines' rates and count from --fines-from. It
assumes costs linear in the particles (linear-cost neighbour search); the bias of each term is
in cost.md. A resumed stage 3 (run.sh RESUME=1) left the logs of its last piece only: its
costs are that piece's, from its checkpoint on, and it gets no paper-scale estimate (no sealed
phase in it). Writes OUTDIR/analysis/cost.csv and cost.md."""
import argparse, bisect, csv, glob, math, os, re, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "../../.."))
sys.path.insert(0, HERE)
from suffusion_io import stage_walls  # noqa: E402


def loops(log):
    """Sum of LIGGGHTS's run blocks in one log: loop time, steps, and the time split; `blocks`:
    each run's (loop time, steps) in order (stage 3: the sealed run, then the open one)."""
    tot = dict(loop=0.0, steps=0, Pair=0.0, Neigh=0.0, Comm=0.0, Outpt=0.0, Other=0.0, procs=1, blocks=[])
    if not os.path.exists(log):
        return tot
    text = open(log, errors="replace").read()
    prev = 0
    for m in re.finditer(r"Loop time of (\S+) on (\d+) procs for (\d+) steps", text):
        tot["loop"] += float(m.group(1))
        tot["procs"] = int(m.group(2))
        tot["steps"] += int(m.group(3))
        # fix couple/foam's line of this run (printed before its Loop time): the wait for the
        # CFD side and the CPU time, both summed over the ranks; None in older logs
        c = re.findall(r"couple/foam: run cost: waited (\S+) s for the CFD side, CPU time (\S+) s", text[prev:m.start()])
        prev = m.end()
        tot["blocks"].append((float(m.group(1)), int(m.group(3)),
                              (float(c[-1][0]), float(c[-1][1])) if c else None))
    for key in ("Pair", "Neigh", "Comm", "Outpt", "Other"):
        tot[key] = sum(float(x) for x in re.findall(r"^%s +time \(%%\) = (\S+)" % key, open(log, errors="replace").read(), re.M))
    return tot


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
    walls = stage_walls(res)
    s1, s2, s3 = loops(os.path.join(d, "dem/log.stage1")), loops(os.path.join(d, "dem/log.stage2")), loops(os.path.join(d, "dem/log.liggghts"))
    if s1["steps"] == 0:   # SPLIT_POLY=0: the three stages in the one log of idem-run's DEM process
        sys.exit("cost.py: %s has no dem/log.stage1: with SPLIT_POLY=0 the stages share one log and "
                 "cannot be costed apart (run with SPLIT_POLY=1, the default)" % d)
    ts = [r for r in csv.DictReader(open(os.path.join(res, "fines_timeseries.csv"))) if None not in r.values()]
    # a resumed stage 3 repeats the rows after its checkpoint: the later row of a time wins
    ts = sorted({float(r["t"]): r for r in ts}.values(), key=lambda r: float(r["t"]))
    # particle-steps of stage 3: present grains integrated over the series
    dt3 = None
    for l in open(os.path.join(res, "stage3.vars")):
        m = re.match(r"variable DT3 equal (\S+)", l)
        if m:
            dt3 = float(m.group(1))
    # a resumed stage 3 (RESUME=1): its logs and timings hold the last piece only, from its
    # checkpoint on; the costs below are that piece's, over its own part of the series
    resumed = os.path.exists(os.path.join(d, "idem-run.before-resume.txt"))
    t_from = float(ts[-1]["t"]) - s3["steps"] * dt3 if resumed else 0.0
    ps3 = 0.0
    for a, b in zip(ts, ts[1:]):
        if float(a["t"]) < t_from - 1e-9:
            continue
        n = 0.5 * (int(a["present"]) + int(a["coarse"]) + int(b["present"]) + int(b["coarse"]))
        ps3 += n * (float(b["t"]) - float(a["t"])) / dt3
    ncoarse = int(ts[-1]["coarse"])
    cfdlog = open(os.path.join(d, "cfd/log.idemFoam"), errors="replace").read()
    ex = [float(x) for x in re.findall(r"ExecutionTime = (\S+) s", cfdlog)]
    cl = [float(x) for x in re.findall(r"ClockTime = (\S+) s", cfdlog)]
    cfd_steps = len(re.findall(r"^Time = ", cfdlog, re.M))
    cfd_series = [(float(t), float(e)) for t, e in
                  re.findall(r"^Time = (\S+)\s.*?^ExecutionTime = (\S+) s", cfdlog, re.M | re.S)]
    inp = open(os.path.join(d, "dem/in.liggghts")).read()
    m = re.search(r"variable FREEZE index (\S+)", inp)
    frozen = (m.group(1) if m else "1") != "0"    # in.suffusion's mini default: frozen
    m = re.search(r"variable FINEFRAC index (\S+)", inp)
    finefrac = float(m.group(1)) if m else 0.003  # in.suffusion's mini default
    m = re.search(r"variable TSEAL index (\S+)", inp)
    tseal = float(m.group(1)) if m else 0.02      # in.suffusion's mini default
    m = re.search(r"^nProcs *: *(\d+)", cfdlog, re.M)
    cfd_procs = int(m.group(1)) if m else 1
    m = re.search(r"nCells: (\d+)", open(os.path.join(d, "cfd/log.blockMesh"), errors="replace").read())
    cells = int(m.group(1)) if m else 0
    nfine_end = int(ts[-1]["present"])
    ec = exchange_cost(ncoarse + nfine_end)
    return dict(walls=walls, s1=s1, s2=s2, s3=s3, ps12=(s1["steps"] + s2["steps"]) * ncoarse, ps3=ps3,
                ncoarse=ncoarse, nfines=nfine_end, cfd_cpu=ex[-1] if ex else math.nan, cfd_procs=cfd_procs,
                cfd_clock=cl[-1] if cl else math.nan, cfd_steps=cfd_steps, cells=cells,
                exchange_s=(ec * cfd_steps) if ec is not None else math.nan,
                cfd_series=cfd_series, series=ts, frozen=frozen, tseal=tseal, finefrac=finefrac,
                resumed=resumed, t_from=t_from)


def run_costs(blocks):
    """(waited, CPU time) summed over run blocks from fix couple/foam's run-cost lines, or None
    if a block has none (older logs) or there are no blocks."""
    if not blocks or not all(b[2] for b in blocks):
        return None
    return sum(b[2][0] for b in blocks), sum(b[2][1] for b in blocks)


# Costs in core-seconds. The DEM side waits while the fluid side computes (they alternate), so
# its own work is the loop time less about one CFD rank's CPU time, on each of its ranks.
def dem3_rate(c):
    """Stage 3's DEM work per particle-step: fix couple/foam's CPU time where the log has it,
    else the loop time less the fluid's CPU time (wall clock: inflated on a shared machine)."""
    if not c["ps3"] > 0:   # a resume from the last checkpoint: no steps left
        return math.nan
    costs = run_costs(c["s3"]["blocks"])
    if costs:
        return costs[1] / c["ps3"]
    return c["s3"]["procs"] * (c["s3"]["loop"] - c["cfd_cpu"]) / c["ps3"]


def dem12_rate(c):
    return c["s1"]["procs"] * (c["s1"]["loop"] + c["s2"]["loop"]) / c["ps12"]


def cfd_rate(c):
    if not c["cells"] * c["cfd_steps"] > 0:
        return math.nan
    return c["cfd_procs"] * c["cfd_cpu"] / (c["cells"] * c["cfd_steps"])


def cfd_fit(c):
    """idemFoam's CPU per CFD step as alpha + beta x (fines present), least squares over the
    intervals of fines_timeseries.csv (each interval: its CPU / its steps against its mean fines
    count; ExecutionTime has a 10 ms grain, the intervals hold many steps). The fluid's cost
    scales with the particles (void fraction, drag) more than with the cells (the PISO solve of
    168 cells is ~1 ms a step), so a per-cell-step rate misjudges a scene with other counts.
    Returns (alpha, beta) in core-s per step and per fine-step, or None if the run is too short."""
    times = [t for t, _ in c["cfd_series"]]   # per CFD step: its time and the cumulative CPU
    cpu = [e for _, e in c["cfd_series"]]
    ts = c["series"]
    pts = []
    for a, b in zip(ts, ts[1:]):
        # the steps of (t0, t1]: indices i0 .. i1 - 1; step i0 - 1 is the last one up to t0
        i0 = bisect.bisect_right(times, float(a["t"]) + 1e-12)
        i1 = bisect.bisect_right(times, float(b["t"]) + 1e-12)
        n = i1 - i0
        if n < 5 or i0 == 0:
            continue
        pts.append((0.5 * (int(a["present"]) + int(b["present"])), (cpu[i1 - 1] - cpu[i0 - 1]) / n, n))
    if len(pts) < 3:
        return None
    w = sum(p[2] for p in pts)
    mx = sum(p[0] * p[2] for p in pts) / w
    my = sum(p[1] * p[2] for p in pts) / w
    sxx = sum(p[2] * (p[0] - mx) ** 2 for p in pts)
    beta = sum(p[2] * (p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else 0.0
    beta = max(beta, 0.0)
    alpha = my - beta * mx
    return c["cfd_procs"] * alpha, c["cfd_procs"] * beta


def cfd_cpu_until(c, t):
    """idemFoam's CPU time up to simulated time t (its last ExecutionTime at or before t)."""
    i = bisect.bisect_right([tt for tt, _ in c["cfd_series"]], t + 1e-12)
    return c["cfd_series"][i - 1][1] if i else 0.0


def dem3_skeleton_rate(c):
    """The moving skeleton's core-s per grain-step in stage 3: the sealed run (no fines yet, the
    first run of stage 3) less the fluid's CPU over it, when the skeleton moves (FREEZE 0). A
    frozen skeleton (mini) is not integrated: then the stages-1-2 rate stands in, a lower bound
    (stage 1 deposits loose grains with few contacts; the consolidated skeleton has ~5 per grain:
    at the paper's step, 0.70 against 0.29 core-us per grain-step for spheres, 2026-12-13)."""
    if c["frozen"] or not c["s3"]["blocks"]:
        return dem12_rate(c), "stages 1-2 (lower bound)"
    loop, steps, cost = c["s3"]["blocks"][0]
    work = cost[1] if cost else c["s3"]["procs"] * (loop - cfd_cpu_until(c, c["tseal"]))
    return max(work, 0.0) / (c["ncoarse"] * steps), "stage 3 sealed" + (", CPU time" if cost else "")


def dem3_fine_rate(c):
    """The DEM's stage-3 core-s per fine-step: its work after the filters opened less the
    skeleton's share (a moving skeleton at dem3_skeleton_rate; a frozen one is not integrated and
    its own pairs are skipped), over the fines' particle-steps; nan in a run without fines."""
    blocks = c["s3"]["blocks"]
    loop, steps = sum(b[0] for b in blocks[1:]), sum(b[1] for b in blocks[1:])
    costs = run_costs(blocks[1:])
    if costs:
        work = costs[1]
    else:
        work = c["s3"]["procs"] * (loop - (c["cfd_cpu"] - cfd_cpu_until(c, c["tseal"])))
    if not c["frozen"]:
        work -= dem3_skeleton_rate(c)[0] * c["ncoarse"] * steps
    fine_steps = c["ps3"] - c["ncoarse"] * c["s3"]["steps"]
    return max(work, 0.0) / fine_steps if fine_steps > 0 else math.nan


# the paper's scene (Table 3, sect. 3.2; cases/suffusion/run.sh `paper`): grains, steps, cells
# (t_stage12: the longest servo times, 4 layers x TLAYER 0.32 + TCONS 0.1; the servo may stop earlier)
PAPER = dict(ncoarse=1500, dt=4e-7, t_end=12.0, cfd_dt=2e-4, t_stage12=4 * 0.32 + 0.1,
             cells=12 * round((0.144 + 0.024) / 0.012), t_in=(1.0, 7.0))


FINES_FROM = {}   # shape -> shape_cost of the --fines-from run


def paper_fines(c):
    """The paper's fines count from a run: its fines per coarse grain, scaled from its FINEFRAC
    to the paper's 5 % of the coarse mass."""
    return c["nfines"] * PAPER["ncoarse"] / c["ncoarse"] * 0.05 / c["finefrac"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", help="the OUTDIR of cases/suffusion/run.sh")
    ap.add_argument("--quiet", action="store_true", help="write cost.md/.csv, print only the estimate")
    ap.add_argument("--shapes", nargs="*", help="run.sh's SHAPES tokens or folder names (default: those present)")
    ap.add_argument("--fines-from", metavar="OUTDIR",
                    help="take the fines' rates (DEM per fine-step, fluid per fine) and the fines count of the "
                         "paper estimate from this other run of the same shapes: for a short run without fines, "
                         "e.g. SCALE=paper with TEND 0.02, costed with a mini or medium run's fines")
    a = ap.parse_args()
    out = a.out
    # shapes: run.sh's SHAPES tokens or folder names (polyhedron:X is the folder poly_arX)
    shapes = a.shapes if a.shapes else \
        [s for s in ["sphere", "polyhedron"] + sorted(os.path.basename(p) for p in glob.glob(os.path.join(out, "poly_ar*")))
         if os.path.isdir(os.path.join(out, s))]
    shapes = ["poly_ar" + s.split(":", 1)[1] if s.startswith("polyhedron:") else s for s in shapes]
    if a.fines_from:
        for s in shapes:
            if not os.path.isdir(os.path.join(a.fines_from, s)):
                sys.exit("cost.py: --fines-from %s has no folder %s (its shapes must be this run's)" % (a.fines_from, s))
            FINES_FROM[s] = shape_cost(os.path.join(a.fines_from, s))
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
    line("wall time stage 1 / 2 / 3 [s]", lambda c: "%.0f / %.0f / %.0f" % tuple(c["walls"]))
    line("stage 3 in these logs", lambda c: "resumed: the last piece, from t = %.2f s" % c["t_from"]
         if c["resumed"] else "the whole stage")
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
    line("stage 3 DEM: CPU time / waited for the fluid [s] (fix couple/foam, sums over the ranks)",
         lambda c: "%.1f / %.1f" % run_costs(c["s3"]["blocks"])[::-1] if run_costs(c["s3"]["blocks"]) else "not in this log")
    line("DEM cost stage 3 [core-s per particle-step] (CPU time, else ranks x (loop time less the fluid's CPU))",
         lambda c: "%.3g" % dem3_rate(c))
    line("DEM cost stages 1-2 [core-s per particle-step]", lambda c: "%.3g" % dem12_rate(c))
    line("CFD cost [core-s per cell-step]", lambda c: "%.3g" % cfd_rate(c))
    # paper scale: fines in proportion to the coarse mass, as many per coarse grain as here x
    # (paper fines fraction 0.05 / this run's)
    ff = C[shapes[-1]]["finefrac"]   # for the text (each shape's count uses its own run's)
    md += ["", "## Estimate for the `paper` scale", "",
           "From the measured costs per particle-step and per cell-step above, scaled to the paper's",
           "%d coarse grains, fines at 5 %% of their mass (here %.3g %%: fines per coarse grain x %.3g), DEM step %g s,"
           % (PAPER["ncoarse"], 100 * ff, 0.05 / ff, PAPER["dt"]),
           "CFD step %g s, %g s of suffusion, fines entering between %g and %g s, %g s of skeleton"
           % (PAPER["cfd_dt"], PAPER["t_end"], PAPER["t_in"][0], PAPER["t_in"][1], PAPER["t_stage12"]),
           "generation and consolidation, %d cells. Stage 3: the paper's skeleton moves (FREEZE 0): its" % PAPER["cells"],
           "grains at the rate of this run's sealed phase if its skeleton moved (else the stages-1-2 rate, a",
           "lower bound: few contacts while the layers are deposited); the fines at this run's own rate per",
           "fine-step (its DEM work less the skeleton's, over the fines' steps). That rate mixes fines in",
           "flight (cheap) and fines in contact in the proportion of this run: the paper's fines spend most",
           "of their 12 s in the skeleton or on the filter, so a run whose fines are mostly in flight",
           "(`medium` until 2026-12-13: 4 s, 36 mm of clear fluid to cross) gives a lower bound, one whose",
           "fines settle at once (`mini`, `medium`: the inlet 1-9 or 6-14 mm above the filter) a closer one.",
           "The fluid: idemFoam's CPU per",
           "CFD step fitted as alpha + beta x fines present over this run (its cost follows the particles,",
           "not the cells); alpha scaled by the paper's coarse grains / this run's (the skeleton's and the",
           "cells' share; a frozen skeleton's void-fraction shares are reused, so a `mini` alpha is low).",
           "One core each, cost linear in the number of particles.", "",
           "| | " + " | ".join(shapes) + " |", "|---|" + "---|" * len(shapes)]
    est = {}
    nan = dict(nf=math.nan, dem3=math.nan, dem12=math.nan, cfd=math.nan, c3f=math.nan,
               alpha=math.nan, beta=math.nan, csk=math.nan, csk_from="not estimated")
    for s in shapes:
        c = C[s]
        if c["resumed"]:   # no sealed phase in the last piece, the earlier pieces' logs are gone
            est[s] = nan
            continue
        nf = paper_fines(FINES_FROM.get(s, c))   # --fines-from: the other run's fines
        # mean fines present: 0 until 1 s, growing to nf at 7 s, nf to 12 s
        t0, t1 = PAPER["t_in"]
        mean_f = nf * (0.5 * (t1 - t0) + (PAPER["t_end"] - t1)) / PAPER["t_end"]
        steps3 = PAPER["t_end"] / PAPER["dt"]
        c3f, c12, (csk, csk_from) = dem3_fine_rate(c), dem12_rate(c), dem3_skeleton_rate(c)
        if s in FINES_FROM:                  # --fines-from: the fines' rates of another run
            c3f = dem3_fine_rate(FINES_FROM[s])
        dem3 = (csk * PAPER["ncoarse"] + c3f * mean_f) * steps3
        dem12 = c12 * PAPER["t_stage12"] / PAPER["dt"] * PAPER["ncoarse"]
        fit = cfd_fit(c)
        cfd_steps = PAPER["t_end"] / PAPER["cfd_dt"]
        if fit:
            alpha, beta = fit
            other = cfd_fit(FINES_FROM[s]) if s in FINES_FROM else None
            if other:
                beta = other[1]
            cfd = (alpha * PAPER["ncoarse"] / c["ncoarse"] + beta * mean_f) * cfd_steps
        else:   # too short a run to fit: per cell-step
            alpha = beta = math.nan
            cfd = cfd_rate(c) * PAPER["cells"] * cfd_steps
        est[s] = dict(nf=nf, dem3=dem3, dem12=dem12, cfd=cfd, c3f=c3f, alpha=alpha, beta=beta, csk=csk, csk_from=csk_from)
    for name, f in (("fines", lambda e: "%.0f" % e["nf"]),
                    ("DEM rate of the skeleton in stage 3 [core-µs per grain-step] (from)", lambda e: "%.3g (%s)" % (1e6 * e["csk"], e["csk_from"])),
                    ("DEM rate of a fine in stage 3 [core-µs per fine-step]", lambda e: "%.3g" % (1e6 * e["c3f"])),
                    ("fluid per CFD step: alpha [ms] + beta [µs] x fines", lambda e: "%.1f + %.2f" % (1e3 * e["alpha"], 1e6 * e["beta"])),
                    ("DEM stages 1-2 [core-hours]", lambda e: "%.1f" % (e["dem12"] / 3600)),
                    ("DEM stage 3 [core-hours]", lambda e: "%.0f" % (e["dem3"] / 3600)),
                    ("CFD [core-hours]", lambda e: "%.2f" % (e["cfd"] / 3600)),
                    ("total [core-hours]", lambda e: "%.0f" % ((e["dem12"] + e["dem3"] + e["cfd"]) / 3600))):
        md.append("| %s | %s |" % (name, " | ".join(f(est[s]) for s in shapes)))
        rows.append(["paper estimate: " + name] + [f(est[s]) for s in shapes])
    resumed = [s for s in shapes if C[s]["resumed"]]
    if resumed:
        md += ["", "**Not estimated for %s**: a resumed stage 3's logs hold its last piece only (from t = %s s),"
               % (", ".join(resumed), ", ".join("%.2f" % C[s]["t_from"] for s in resumed)),
               "without the sealed phase that gives the skeleton's rate, so the paper-scale estimate needs",
               "a run in one piece. The measured costs above are that piece's (its particle-steps over",
               "its own part of the time series)."]
    md += ["", "Wall time on P DEM ranks: total / (P x parallel efficiency); the efficiency on 2 ranks",
           "is measured by running this scene with NP=2 (tests/integration/suffusion_mini does for spheres)."]
    parallel = [s for s in shapes if C[s]["s3"]["procs"] > 1 or C[s]["cfd_procs"] > 1]
    if parallel:
        md += ["", "**%s ran on several ranks** (%s): their core-seconds include the ranks' communication and"
               % (", ".join(parallel), ", ".join("%s %d DEM + %d CFD" % (s, C[s]["s3"]["procs"], C[s]["cfd_procs"]) for s in parallel)),
               "MPI's busy waiting, so the one-core estimate above overstates; a 1 + 1 run (NP=1 NP_CFD=1,",
               "possibly short: TEND) gives the one-core rates."]
    with open(os.path.join(out, "analysis", "cost.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity"] + shapes)
        w.writerows(rows)
    open(os.path.join(out, "analysis", "cost.md"), "w").write("\n".join(md) + "\n")
    if not a.quiet:
        print("\n".join(md))
    whole = [s for s in shapes if not C[s]["resumed"]]
    if whole:
        print("suffusion: the paper scale would take about %s on one core, estimated from this run (%s)"
              % (", ".join("%s %.0f core-hours" % (s, (est[s]["dem12"] + est[s]["dem3"] + est[s]["cfd"]) / 3600)
                           for s in whole), os.path.join(out, "analysis", "cost.md")))
    if resumed:
        print("suffusion: no paper-scale estimate for %s: resumed, the logs hold the last piece only (%s)"
              % (", ".join(resumed), os.path.join(out, "analysis", "cost.md")))


if __name__ == "__main__":
    main()
