#!/usr/bin/python3
"""Analysis of cases/suffusion runs, all shapes side by side (seed paper Figs. 11-26, Tables 4-5).

    /usr/bin/python3 suffusion_analysis.py OUTDIR [--shapes sphere polyhedron polyhedron:0.5 ...]
                     [--primary-fraction 0.5 | --primary-depth METRES]

OUTDIR is the folder given to run.sh (one sub-folder per shape with results/; the shapes are
run.sh's SHAPES tokens or folder names: polyhedron:X is the folder poly_arX). Every shape is its
own column, line or bar; the sphere, when run, comes first (the reference). Writes into
OUTDIR/analysis/:
  shapes.md, shapes.csv           all shapes side by side, the paper's values beside them where
                                  it gives them (PAPER below): porosity, skeleton height, fines
                                  per zone, permeable and outflow shares, mean fine height, plate
                                  force, wall time per stage; with the run's stamp (run_info.txt);
  shapes_fig12.png                Fig. 12 for all shapes (sphere in black), the paper's final
                                  values (t = 12 s) marked, and the end values against the
                                  aspect ratio with the paper's (cf. Fig. 14);
  fig12_permeable_fines.csv/.png  cumulative permeable fines (fines below the top filter)
                                  against time since the start of stage 3, as counts and as a
                                  percentage of all fines inserted by the end (Fig. 12);
  zones.csv/.png                  the fines at the end over the zones of Fig. 11: above the top
                                  filter (accumulation), primary clogging zone (from the top
                                  filter down to the primary depth), weak clogging and loss zone
                                  (from there to the bottom filter), out of the bottom filter;
                                  with the mean height of the fines left in the skeleton (Fig. 15)
                                  and the skeleton's porosity and height; the paper's share of a
                                  zone and porosity (paper_percent, paper_porosity) where given;
  fig16_grading.csv/.png          grading curve of the fines in each zone (mass fraction finer
                                  than each size, equivalent-volume diameters) against the inlet
                                  grading, i.e. all fines inserted (Fig. 16);
  fig21_permeability.csv/.png     porosity and Darcy permeability k = mu U L / dp (eq. 21) of the
                                  primary clogging zone at each written CFD time, from the fluid
                                  solution: volume-weighted layer means of p and n, p interpolated
                                  to the zone's top and bottom (Figs. 21-23). Needs the cell
                                  centres and volumes in cfd/0 (run.sh writes them).
  force_network.csv, anisotropy.csv/.png, rose_vertical_xz.png, rose_horizontal_xy.png,
  force_network_<shape>_stage2.vtk / _end.vtk
                                  strong and weak contacts (Tables 4-5), contact anisotropy
                                  (eqs. 22-24, Figs. 25-26) and ParaView tubes (force_network.py);
  pore_sections.csv, pore_sections_summary.csv, pore_sections.png, section_volume_check.csv
                                  connected pores in horizontal sections of the consolidated
                                  skeleton (Figs. 17-20; pore_sections.py; --sections, --heights,
                                  --pixel, --min-pixels).
Zone boundary: the primary clogging zone is the upper --primary-fraction of the skeleton
(default 0.5), or the upper --primary-depth metres. The paper draws the zones (Fig. 11) without
giving their heights; the boundary is a parameter for that reason.
"""
import argparse
import csv
import os
import sys

import numpy as np
import matplotlib

# the project's reader of OpenFOAM ASCII fields (also used by validation/coupling)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../tests/integration/idemfoam_lib"))
import foamfields  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from suffusion_io import (equivalent_diameter, read_dump, read_timeseries, read_vars, shape_dir,  # noqa: E402
                          shape_info, stage_walls)
import force_network  # noqa: E402
import pore_sections  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ZONES = ["above top filter", "primary clogging zone", "weak clogging and loss zone", "out of bottom"]

# The seed paper's values (t = 12 s, an 80 mm skeleton; section 3.2.2, Figs. 10-14), by shape:
# ("sphere", None) or ("polyhedron", AR). Initial porosities "0.394, 0.367, 0.358, 0.381, 0.345
# and 0.343 in order" (sphere, AR 0.5, 0.75, 1.0, 1.5, 2.0); spheres: 37.89 % of the fines above
# the top filter (permeable 62.11 %), 11.05 % "traverse the clogging zone" (the weak clogging and
# loss zone), 6.48 % out of the bottom filter; permeable 30.55 % (AR 0.5) and 28.68 % (AR 2.0),
# i.e. 69.45 % and 71.32 % above the filter; AR 2.0: no outflow; polyhedra: at most 1.95 % in the
# weak clogging and loss zone ("for all cases"; a bound, written "<= 1.95"). Keys: porosity,
# height_m, and percent of the inserted fines: above, weak, out, permeable.
PAPER = {
    ("sphere", None): dict(porosity=0.394, above=37.89, weak=11.05, out=6.48, permeable=62.11),
    ("polyhedron", 0.5): dict(porosity=0.367, above=69.45, permeable=30.55),
    ("polyhedron", 0.75): dict(porosity=0.358),
    ("polyhedron", 1.0): dict(porosity=0.381),
    ("polyhedron", 1.5): dict(porosity=0.345),
    ("polyhedron", 2.0): dict(porosity=0.343, above=71.32, permeable=28.68, out=0.0),
}
PAPER_HEIGHT_M = 0.080          # "stabilized at 80 mm after consolidation" (all shapes)
PAPER_POLY_WEAK_MAX = 1.95      # "only 1.95 % for all cases with polyhedral particles"


def paper_values(kind, ar):
    """The paper's values for one shape: a dict of numbers, plus 'weak_max' for polyhedra."""
    v = dict(PAPER.get((kind, None if kind == "sphere" else round(ar, 6)), {}))
    v["height_m"] = PAPER_HEIGHT_M
    if kind == "polyhedron" and "weak" not in v:
        v["weak_max"] = PAPER_POLY_WEAK_MAX
    return v


def paper_zone_percent(pv, zone):
    """The paper's share of one zone as text for the CSV ('' where it gives none)."""
    key = {"above top filter": "above", "weak clogging and loss zone": "weak", "out of bottom": "out"}.get(zone)
    if key and key in pv:
        return "%.2f" % pv[key]
    if key == "weak" and "weak_max" in pv:
        return "<=%.2f" % pv["weak_max"]
    return ""


def shape_label(name, kind, ar):
    """Legend text: the folder name, with the aspect ratio where the name does not carry it."""
    return name if kind == "sphere" or name.startswith("poly_ar") else "%s (AR %g)" % (name, ar)


def clogging_zone_permeability(cfd, z_low, z_high, seepage, mu, rho):
    """[(t, porosity, k)] of the slab z_low..z_high at every written time of the CFD case."""
    C = foamfields.internal(os.path.join(cfd, "0", "C"))
    V = foamfields.internal(os.path.join(cfd, "0", "V"))
    layers = np.round(C[:, 2], 6)
    zs = np.unique(layers)
    out = []
    times = sorted((d for d in os.listdir(cfd) if d.replace(".", "", 1).isdigit() and float(d) > 0), key=float)
    for t in times:
        pf, nf = os.path.join(cfd, t, "p"), os.path.join(cfd, t, "voidfraction")
        if not (os.path.exists(pf) and os.path.exists(nf)):
            continue
        p, n = foamfields.internal(pf), foamfields.internal(nf)
        p_layer = np.array([np.sum(p[layers == z] * V[layers == z]) / np.sum(V[layers == z]) for z in zs])
        dp = rho * (np.interp(z_high, zs, p_layer) - np.interp(z_low, zs, p_layer))  # p is kinematic
        inside = (C[:, 2] >= z_low) & (C[:, 2] <= z_high)
        porosity = float(np.sum(n[inside] * V[inside]) / np.sum(V[inside])) if inside.any() else float("nan")
        k = mu * seepage * (z_high - z_low) / dp if dp > 0 else float("nan")
        out.append((float(t), porosity, k))
    return out


def grading(diameters, masks):
    """Mass fraction finer than each distinct size [%], for all fines (the inlet grading) and for
    each zone's fines: {name: (sizes, percent finer, count)}. Mass ~ d^3 (one density)."""
    sizes = np.unique(diameters)
    out = {}
    for name, m in [("inlet (all inserted)", np.ones_like(diameters, dtype=bool))] + list(zip(ZONES, masks)):
        d = diameters[m]
        mass = d ** 3
        total = mass.sum()
        finer = np.array([100.0 * mass[d <= x].sum() / total if total > 0 else float("nan") for x in sizes])
        out[name] = (sizes, finer, int(m.sum()))
    return out


def log_facts(dem):
    """Bounding ratio BR1, servo extensions and box raises from the stage logs (run.sh's split
    stages; the one log of idem-run with SPLIT_POLY=0)."""
    br, ext, box = float("nan"), 0, 0
    split = os.path.exists(os.path.join(dem, "log.stage1"))
    for name in ("log.stage1", "log.stage2") if split else ("log.liggghts",):
        path = os.path.join(dem, name)
        if not os.path.exists(path):
            continue
        for line in open(path, errors="replace"):
            w = line.split()
            if len(w) == 4 and w[:3] == ["variable", "BR1", "equal"]:
                try:
                    br = float(w[3])
                except ValueError:
                    pass
            elif line.startswith("servo: the plate has not reached the packing"):
                ext += 1
            elif line.startswith("stage 1: layer") and "box top raised" in line:
                box += 1
    return br, ext, box


def side_by_side(outdir, adir, shapes, info, zones, series, a):
    """shapes.md / shapes.csv (all shapes side by side, the paper beside, sphere first) and
    shapes_fig12.png (Fig. 12 of all shapes with the paper's final values; cf. Fig. 14)."""
    rows = []      # (quantity, {shape: (value text, paper text)})
    facts = {}
    for s in shapes:
        zs, inf = zones[s], info[s]
        walls = stage_walls(os.path.join(outdir, s, "results"))
        br, ext, box = log_facts(os.path.join(outdir, s, "dem"))
        n = max(zs["inserted"], 1)
        pct = [100.0 * c / n for c in zs["counts"]]
        facts[s] = dict(walls=walls, br=br, ext=ext, box=box, pct=pct,
                        permeable=100.0 * series[s]["permeable"][-1] / n, coarse=int(series[s]["coarse"][-1]))
    ref = "sphere" if "sphere" in shapes else None

    def fmt(x, f):
        return "" if x is None or (isinstance(x, float) and np.isnan(x)) else f % x

    def add(quantity, value, paper=None, where="md csv"):
        """One quantity: value(shape), paper(shape) as text; where: in the table (md), the CSV or both."""
        rows.append((quantity, {s: (value(s), paper(s) if paper else "") for s in shapes}, where))

    P = lambda s, k, f="%.2f": fmt(info[s]["paper"].get(k), f)   # noqa: E731
    add("shape", lambda s: info[s]["kind"])
    add("aspect ratio", lambda s: "" if info[s]["ar"] is None else "%g" % info[s]["ar"])
    add("bounding / equivalent radius (BR1)", lambda s: "1" if info[s]["kind"] == "sphere" else fmt(facts[s]["br"], "%.3f"))
    add("porosity after consolidation", lambda s: "%.4f" % zones[s]["porosity"], lambda s: P(s, "porosity", "%.3f"))
    if ref:
        add("porosity / sphere's", lambda s: "%.3f" % (zones[s]["porosity"] / zones[ref]["porosity"]),
            lambda s: fmt(info[s]["paper"].get("porosity", float("nan")) / info[ref]["paper"]["porosity"], "%.3f"))
    add("skeleton height [mm]", lambda s: "%.2f" % (1e3 * zones[s]["ztop"]), lambda s: "%.0f" % (1e3 * info[s]["paper"]["height_m"]))
    add("top plate force, end of stage 2 [N] (target %.2f)" % (1e5 * np.pi * 0.025 ** 2), lambda s: fmt(info[s]["fend"], "%.2f"))
    add("plate speed, end of stage 2 [mm/s]", lambda s: fmt(-1e3 * info[s]["vend"], "%.1f"))
    add("stage 2 ended at rest (|v| < VREST, force within STOL)",
        lambda s: {1: "yes", 0: "no (TCONS reached)"}.get(info[s]["rest"], "?"))
    add("servo extensions (stages 1-2) / box raises (stage 1)", lambda s: "%d / %d" % (facts[s]["ext"], facts[s]["box"]), where="md")
    add("servo extensions (stages 1-2)", lambda s: "%d" % facts[s]["ext"], where="csv")
    add("box raises (stage 1)", lambda s: "%d" % facts[s]["box"], where="csv")
    add("coarse grains", lambda s: "%d" % facts[s]["coarse"])
    add("fines inserted", lambda s: "%d" % zones[s]["inserted"])
    for k, zname in enumerate(ZONES):
        add("%s [fines (%% of inserted)]" % zname, lambda s, k=k: "%d (%.1f %%)" % (zones[s]["counts"][k], facts[s]["pct"][k]),
            lambda s, z=zname: (paper_zone_percent(info[s]["paper"], z) + " %") if paper_zone_percent(info[s]["paper"], z) else "",
            where="md")
        add("%s [fines]" % zname, lambda s, k=k: "%d" % zones[s]["counts"][k], where="csv")
        add("%s [%% of inserted]" % zname, lambda s, k=k: "%.2f" % facts[s]["pct"][k],
            lambda s, z=zname: paper_zone_percent(info[s]["paper"], z), where="csv")
    add("permeable fines at the end [% of inserted] (Fig. 12)", lambda s: "%.1f" % facts[s]["permeable"], lambda s: P(s, "permeable"))
    if ref:
        add("permeable / sphere's", lambda s: "%.3f" % (facts[s]["permeable"] / max(facts[ref]["permeable"], 1e-12)),
            lambda s: fmt(info[s]["paper"].get("permeable", float("nan")) / info[ref]["paper"]["permeable"], "%.3f"))
    add("outflow (out of the bottom filter) [% of inserted]", lambda s: "%.1f" % facts[s]["pct"][3], lambda s: P(s, "out"))
    add("lost fines (must be 0)", lambda s: "%d" % zones[s]["lost"])
    add("mean height of the fines in the skeleton [mm] (Fig. 15)", lambda s: fmt(1e3 * zones[s]["mean_z"], "%.2f"))
    add("same / skeleton height", lambda s: fmt(zones[s]["mean_z"] / zones[s]["ztop"], "%.3f"))
    add("wall time stage 1 / 2 / 3 [s]", lambda s: "%.0f / %.0f / %.0f" % tuple(facts[s]["walls"]), where="md")
    for k in range(3):
        add("wall time stage %d [s]" % (k + 1), lambda s, k=k: "%.1f" % facts[s]["walls"][k], where="csv")
    add("wall time, stages 1-3 [s]", lambda s: "%.0f" % sum(facts[s]["walls"]))

    with open(os.path.join(adir, "shapes.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity"] + [c for s in shapes for c in (s, s + "_paper")])
        for q, cells, where in rows:
            if "csv" in where:
                w.writerow([q] + [c for s in shapes for c in cells[s]])
    zone_txt = ("upper %.3g m" % a.primary_depth) if a.primary_depth is not None else \
        ("upper %.0f %% of the skeleton" % (100 * a.primary_fraction))
    md = ["# Suffusion scene, all shapes side by side (cases/suffusion/analysis/suffusion_analysis.py)", ""]
    stamp = os.path.join(outdir, "run_info.txt")
    if os.path.exists(stamp):
        md += ["Run (OUTDIR/run_info.txt, written by run.sh):", "", "```"] + open(stamp).read().rstrip().splitlines() + ["```", ""]
    md += ["Sphere first: the reference. Under each quantity the paper's value (seed paper, section 3.2.2,",
           "t = 12 s, an 80 mm skeleton and 5 % fines) where it gives one; blank where it does not. The",
           "primary clogging zone is the %s (the paper gives no heights); the paper's" % zone_txt,
           "\"<= 1.95 %\" is its bound for the weak clogging and loss zone of all polyhedral cases.", "",
           "| quantity | " + " | ".join(info[s]["label"] for s in shapes) + " |",
           "|---|" + "---|" * len(shapes)]
    for q, cells, where in rows:
        if "md" not in where:
            continue
        md.append("| %s | %s |" % (q, " | ".join(cells[s][0] for s in shapes)))
        if any(cells[s][1] for s in shapes):
            md.append("| &nbsp;&nbsp;paper | %s |" % " | ".join(cells[s][1] for s in shapes))
    open(os.path.join(adir, "shapes.md"), "w").write("\n".join(md) + "\n")

    # Fig. 12 of all shapes, and the end values per shape against the paper's (cf. Fig. 14)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw=dict(width_ratios=[1.3, 1]))
    colours = {}
    k = 0
    for s in shapes:
        if s == ref:
            colours[s] = "k"
        else:
            colours[s] = "C%d" % k
            k += 1
    tmax = max(float(series[s]["t"][-1]) for s in shapes)
    for s in shapes:
        ts, n = series[s], max(zones[s]["inserted"], 1)
        ax1.plot(ts["t"], 100.0 * ts["permeable"] / n, color=colours[s], lw=2.2 if s == ref else 1.4,
                 label=info[s]["label"] + (" (reference)" if s == ref else ""))
        pp = info[s]["paper"].get("permeable")
        if pp is not None:
            ax1.plot([tmax * 1.03], [pp], marker="s", color=colours[s], ms=7, clip_on=False)
    paper_txt = ["%s %.1f %%" % (info[s]["label"], info[s]["paper"]["permeable"]) for s in shapes if "permeable" in info[s]["paper"]]
    if paper_txt:
        ax1.text(0.92, 0.52, "paper, t = 12 s:\n" + "\n".join(paper_txt), transform=ax1.transAxes,
                 ha="right", va="top", fontsize=7)
    ax1.set_xlabel("time since the start of the coupled stage [s]")
    ax1.set_ylabel("cumulative permeable fines [% of inserted]")
    ax1.set_title("Fines below the top filter, all shapes (cf. paper Fig. 12;\n"
                  "squares: the paper's final values at t = 12 s)", fontsize=9)
    ax1.set_ylim(0, 105)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7, loc="upper left")
    x = np.arange(len(shapes))
    mini_perm = [facts[s]["permeable"] for s in shapes]
    mini_weak = [facts[s]["pct"][2] for s in shapes]
    mini_out = [facts[s]["pct"][3] for s in shapes]
    ax2.plot(x, mini_perm, "o-", color="C0", label="permeable, this run")
    ax2.plot(x, mini_weak, "o-", color="C1", label="weak clogging and loss zone, this run")
    ax2.plot(x, mini_out, "o-", color="C2", label="out of the bottom, this run")
    for key, c, lab in (("permeable", "C0", "permeable, paper"), ("weak", "C1", "weak zone, paper"), ("out", "C2", "out, paper")):
        pts = [(i, info[s]["paper"][key]) for i, s in enumerate(shapes) if key in info[s]["paper"]]
        if pts:
            ax2.plot([p[0] for p in pts], [p[1] for p in pts], "s", mfc="none", color=c, ms=8, label=lab)
    poly = [i for i, s in enumerate(shapes) if "weak_max" in info[s]["paper"]]
    if poly:
        ax2.plot([min(poly) - 0.3, max(poly) + 0.3], [PAPER_POLY_WEAK_MAX] * 2, ":", color="C1",
                 label="paper: weak zone <= %.2f %% (polyhedra)" % PAPER_POLY_WEAK_MAX)
    if ref:
        ax2.axhline(facts[ref]["permeable"], color="k", lw=0.8, ls="--", label="sphere (reference), permeable")
    ax2.set_xticks(x)
    ax2.set_xticklabels([info[s]["label"].replace(" (", "\n(") for s in shapes], fontsize=8)
    ax2.set_ylabel("fines at the end [% of inserted]")
    ax2.set_ylim(-3, 105)
    ax2.set_title("End values per shape (cf. paper Fig. 14)", fontsize=9)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=6.5, loc="center right")
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "shapes_fig12.png"), dpi=120)
    plt.close(fig)
    print("side by side: %s, %s, %s" % tuple(os.path.join(adir, f) for f in ("shapes.md", "shapes.csv", "shapes_fig12.png")))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--shapes", nargs="+", default=["sphere", "polyhedron"])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--primary-fraction", type=float, default=0.5,
                   help="primary clogging zone = this upper fraction of the skeleton (default 0.5)")
    g.add_argument("--primary-depth", type=float, default=None,
                   help="primary clogging zone = this depth below the top filter [m]")
    ap.add_argument("--seepage", type=float, default=0.02, help="superficial velocity [m/s] (0.02)")
    ap.add_argument("--mu", type=float, default=1e-3, help="fluid viscosity [Pa s] (1e-3)")
    ap.add_argument("--rho", type=float, default=1000.0, help="fluid density [kg/m3] (1000)")
    pore_sections.add_arguments(ap)
    a = ap.parse_args()

    shapes = [shape_dir(s) for s in a.shapes]
    shapes = [s for s in shapes if s == "sphere"] + [s for s in shapes if s != "sphere"]  # the reference first
    shapes = [s for s in dict.fromkeys(shapes) if os.path.isdir(os.path.join(a.outdir, s, "results"))]
    if not shapes:
        sys.exit("suffusion_analysis: no OUTDIR/<shape>/results for %s in %s" % (a.shapes, a.outdir))
    adir = os.path.join(a.outdir, "analysis")
    os.makedirs(adir, exist_ok=True)

    series, zones, gradings, info = {}, {}, {}, {}
    for s in shapes:
        res = os.path.join(a.outdir, s, "results")
        kind, ar = shape_info(a.outdir, s)
        info[s] = dict(kind=kind, ar=ar, paper=paper_values(kind, ar), label=shape_label(s, kind, ar))
        v = read_vars(os.path.join(res, "stage2.vars"))
        ztop, porosity = v["zPlate"], v["POROSITY"]
        ts = read_timeseries(os.path.join(res, "fines_timeseries.csv"))
        d = read_dump(os.path.join(res, "fines_end.dump"))
        fines = d["type"] == 2
        z = d["z"][fines]
        deq = equivalent_diameter(d)[fines]
        depth = a.primary_depth if a.primary_depth is not None else a.primary_fraction * ztop
        zp = ztop - depth
        counts = [int(np.sum(z > ztop)), int(np.sum((z <= ztop) & (z > zp))),
                  int(np.sum((z <= zp) & (z >= 0.0))), int(np.sum(z < 0.0))]
        inserted = int(ts["inserted"][-1])
        inside = (z <= ztop) & (z >= 0.0)
        masks = [z > ztop, (z <= ztop) & (z > zp), (z <= zp) & (z >= 0.0), z < 0.0]
        gradings[s] = grading(deq, masks)
        info[s].update(fend=v.get("FEND", float("nan")), vend=v.get("VEND", float("nan")),
                       rest=int(v["REST"]) if "REST" in v else None)
        zones[s] = dict(counts=counts, inserted=inserted, ztop=ztop, zp=zp, porosity=porosity,
                        lost=int(ts["lost"][-1]), mean_z=float(np.mean(z[inside])) if inside.any() else float("nan"),
                        mean_d=float(np.mean(deq)) if len(deq) else float("nan"))
        series[s] = ts

    # Fig. 12: cumulative permeable fines
    with open(os.path.join(adir, "fig12_permeable_fines.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "t", "inserted", "permeable", "permeable_percent_of_final_inserted"])
        for s in shapes:
            ts, total = series[s], max(zones[s]["inserted"], 1)
            for t, ins, p in zip(ts["t"], ts["inserted"], ts["permeable"]):
                w.writerow([s, "%.6g" % t, int(ins), int(p), "%.4f" % (100.0 * p / total)])
    fig, ax = plt.subplots(figsize=(6, 4))
    for s in shapes:
        ts, total = series[s], max(zones[s]["inserted"], 1)
        ax.plot(ts["t"], 100.0 * ts["permeable"] / total, label=s)
    ax.set_xlabel("time since the start of the coupled stage [s]")
    ax.set_ylabel("cumulative permeable fines [% of inserted]")
    ax.set_title("Fines below the top filter (cf. paper Fig. 12)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "fig12_permeable_fines.png"), dpi=120)
    plt.close(fig)

    # Figs. 13-15: zones at the end
    with open(os.path.join(adir, "zones.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "zone", "z_low_m", "z_high_m", "count", "percent_of_inserted",
                    "inserted", "mean_z_in_skeleton_m", "skeleton_height_m", "porosity",
                    "paper_percent", "paper_porosity"])
        for s in shapes:
            zs, pv = zones[s], info[s]["paper"]
            bounds = [(zs["ztop"], float("inf")), (zs["zp"], zs["ztop"]), (0.0, zs["zp"]), (float("-inf"), 0.0)]
            for name, (lo, hi), c in zip(ZONES, bounds, zs["counts"]):
                w.writerow([s, name, "%.6g" % lo, "%.6g" % hi, c, "%.3f" % (100.0 * c / max(zs["inserted"], 1)),
                            zs["inserted"], "%.6g" % zs["mean_z"], "%.6g" % zs["ztop"], "%.4f" % zs["porosity"],
                            paper_zone_percent(pv, name), "%.3f" % pv["porosity"] if "porosity" in pv else ""])
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.8 / len(shapes)
    x = np.arange(len(ZONES))
    for k, s in enumerate(shapes):
        zs = zones[s]
        pct = [100.0 * c / max(zs["inserted"], 1) for c in zs["counts"]]
        bars = ax.bar(x + (k - (len(shapes) - 1) / 2) * width, pct, width, label=s)
        for b, c in zip(bars, zs["counts"]):
            ax.annotate(str(c), (b.get_x() + b.get_width() / 2, b.get_height()), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x)
    ax.set_xticklabels(["above\ntop filter", "primary\nclogging zone", "weak clogging\nand loss zone", "out of\nbottom"], fontsize=8)
    ax.set_ylabel("fines at the end [% of inserted]")
    ax.set_title("Distribution of the fines at the end (cf. paper Fig. 13)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "zones.png"), dpi=120)
    plt.close(fig)

    # Fig. 16: grading of the fines per zone against the inlet grading
    with open(os.path.join(adir, "fig16_grading.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "zone", "diameter_m", "mass_percent_finer", "fines_in_zone"])
        for s in shapes:
            for name, (sizes, finer, n) in gradings[s].items():
                for dd, pf in zip(sizes, finer):
                    w.writerow([s, name, "%.6g" % dd, "%.3f" % pf, n])
    fig, axes = plt.subplots(1, len(shapes), figsize=(5.5 * len(shapes), 4), squeeze=False)
    for ax, s in zip(axes[0], shapes):
        for name, (sizes, finer, n) in gradings[s].items():
            if n == 0:
                continue
            style = dict(color="k", lw=2.0) if name == "inlet (all inserted)" else \
                dict(color="C%d" % ZONES.index(name))  # one colour per zone in every panel
            ax.step(1e3 * sizes, finer, where="post", label="%s (%d)" % (name, n), **style)
        ax.set_xlabel("equivalent diameter [mm]")
        ax.set_ylabel("mass finer [%]")
        ax.set_ylim(0, 105)
        ax.set_title("%s: grading per zone (cf. paper Fig. 16)" % s, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "fig16_grading.png"), dpi=120)
    plt.close(fig)

    # Figs. 21-23: porosity and permeability of the primary clogging zone against time
    perm = {}
    for s in shapes:
        cfd = os.path.join(a.outdir, s, "cfd")
        if not (os.path.exists(os.path.join(cfd, "0", "C")) and os.path.exists(os.path.join(cfd, "0", "V"))):
            print("suffusion_analysis: %s: no cell centres/volumes in %s/0 (postProcess -func "
                  "writeCellCentres/writeCellVolumes -time 0): no permeability" % (s, cfd))
            continue
        zs = zones[s]
        perm[s] = clogging_zone_permeability(cfd, zs["zp"], zs["ztop"], a.seepage, a.mu, a.rho)
    if perm:
        with open(os.path.join(adir, "fig21_permeability.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["shape", "t", "zone_porosity", "darcy_permeability_m2", "z_low_m", "z_high_m"])
            for s, rows in perm.items():
                for t, n, k in rows:
                    w.writerow([s, "%.6g" % t, "%.5f" % n, "%.5g" % k, "%.6g" % zones[s]["zp"], "%.6g" % zones[s]["ztop"]])
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for s, rows in perm.items():
            t = [r[0] for r in rows]
            ax1.plot(t, [r[1] for r in rows], "o-", label=s)
            ax2.plot(t, [r[2] for r in rows], "o-", label=s)
        ax1.set_xlabel("time since the start of the coupled stage [s]")
        ax1.set_ylabel("porosity of the primary clogging zone")
        ax2.set_xlabel("time since the start of the coupled stage [s]")
        ax2.set_ylabel("Darcy permeability k [m$^2$] (eq. 21)")
        for ax in (ax1, ax2):
            ax.grid(alpha=0.3)
            ax.legend()
        fig.suptitle("Clogging zone from the fluid solution (cf. paper Figs. 21-23)", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(adir, "fig21_permeability.png"), dpi=120)
        plt.close(fig)

    # Tables 4-5, Figs. 25-26: force network and contact anisotropy (in the primary clogging zone)
    fn_summary = force_network.analyse(a.outdir, shapes, {s: (zones[s]["zp"], zones[s]["ztop"]) for s in shapes}, adir)
    # Figs. 17-20: connected pores in horizontal sections of the consolidated skeleton
    ps_summary = pore_sections.analyse(a.outdir, shapes, adir, a.sections, a.heights, a.pixel, a.min_pixels)

    print("analysis (%s): zones at the end; primary clogging zone %s" %
          (adir, ("upper %.3g m" % a.primary_depth) if a.primary_depth is not None
           else ("upper %.0f %% of the skeleton" % (100 * a.primary_fraction))))
    print("%-11s %9s %9s %9s %9s %9s %8s %10s %9s" % ("shape", "inserted", "above", "primary", "weak/loss",
                                                      "out", "lost", "mean z [m]", "porosity"))
    for s in shapes:
        zs = zones[s]
        print("%-11s %9d %9d %9d %9d %9d %8d %10.4f %9.4f" % ((s, zs["inserted"]) + tuple(zs["counts"]) +
                                                             (zs["lost"], zs["mean_z"], zs["porosity"])))
        if s in perm and perm[s]:
            t, n, k = perm[s][-1]
            print("%-11s primary clogging zone at t = %g s: porosity %.4f, Darcy permeability %.3g m2" % (s, t, n, k))
        final_perm = series[s]["permeable"][-1]
        print("%-11s permeable fines at the end: %d of %d (%.1f %%)" % (s, final_perm, zs["inserted"],
                                                                       100.0 * final_perm / max(zs["inserted"], 1)))
    force_network.print_summary(fn_summary, adir)
    pore_sections.print_summary(ps_summary, adir)
    side_by_side(a.outdir, adir, shapes, info, zones, series, a)


if __name__ == "__main__":
    main()
