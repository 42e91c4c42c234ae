#!/usr/bin/python3
"""Analysis of cases/suffusion runs, all shapes side by side (seed paper Figs. 11-26, Tables 4-5).

    /usr/bin/python3 suffusion_analysis.py OUTDIR [--shapes sphere polyhedron]
                     [--primary-fraction 0.5 | --primary-depth METRES]

OUTDIR is the folder given to run.sh (one sub-folder per shape with results/). Writes into
OUTDIR/analysis/:
  fig12_permeable_fines.csv/.png  cumulative permeable fines (fines below the top filter)
                                  against time since the start of stage 3, as counts and as a
                                  percentage of all fines inserted by the end (Fig. 12);
  zones.csv/.png                  the fines at the end over the zones of Fig. 11: above the top
                                  filter (accumulation), primary clogging zone (from the top
                                  filter down to the primary depth), weak clogging and loss zone
                                  (from there to the bottom filter), out of the bottom filter;
                                  with the mean height of the fines left in the skeleton (Fig. 15)
                                  and the skeleton's porosity and height;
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
from suffusion_io import read_dump, read_timeseries, read_vars  # noqa: E402
import force_network  # noqa: E402
import pore_sections  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ZONES = ["above top filter", "primary clogging zone", "weak clogging and loss zone", "out of bottom"]


def equivalent_diameter(d):
    if "f_shapes[2]" in d:
        return d["f_shapes[2]"]
    if "diameter" in d:
        return d["diameter"]
    return 2.0 * d["radius"]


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

    shapes = [s for s in a.shapes if os.path.isdir(os.path.join(a.outdir, s, "results"))]
    if not shapes:
        sys.exit("suffusion_analysis: no OUTDIR/<shape>/results for %s in %s" % (a.shapes, a.outdir))
    adir = os.path.join(a.outdir, "analysis")
    os.makedirs(adir, exist_ok=True)

    series, zones, gradings = {}, {}, {}
    for s in shapes:
        res = os.path.join(a.outdir, s, "results")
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
                    "inserted", "mean_z_in_skeleton_m", "skeleton_height_m", "porosity"])
        for s in shapes:
            zs = zones[s]
            bounds = [(zs["ztop"], float("inf")), (zs["zp"], zs["ztop"]), (0.0, zs["zp"]), (float("-inf"), 0.0)]
            for name, (lo, hi), c in zip(ZONES, bounds, zs["counts"]):
                w.writerow([s, name, "%.6g" % lo, "%.6g" % hi, c, "%.3f" % (100.0 * c / max(zs["inserted"], 1)),
                            zs["inserted"], "%.6g" % zs["mean_z"], "%.6g" % zs["ztop"], "%.4f" % zs["porosity"]])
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


if __name__ == "__main__":
    main()
