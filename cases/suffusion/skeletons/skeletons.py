#!/usr/bin/python3
"""The consolidated skeletons (end of stage 2) of cases/suffusion runs, one row per shape and
insertion seed, and their spread over seeds beside the paper's initial porosities (README.md here).

    /usr/bin/python3 skeletons.py RUNDIR [RUNDIR ...] [--out DIR]

A RUNDIR is an OUTDIR of cases/suffusion/run.sh (any scale, LAST_STAGE 2 or 3); every shape
folder in it whose stage 2 ended (results/stage2.vars) is one row. Writes into --out (default
RUNDIR/analysis for one RUNDIR):
  skeletons.csv  per shape and seed: porosity (run.sh's: the column from the bottom filter to the
                 plate, solid volume from the masses), the same after stage 1 (the loose top of
                 the last layer), the porosity of the true grain shapes in the slab one largest
                 grain (6.8 mm) away from the bottom filter and the plate, skeleton height,
                 contacts per grain (grain-grain contacts / grains) and the coordination number
                 (twice that; and without rattlers, grains with fewer than two grain contacts),
                 fabric anisotropy of the contact normals (3D a_c and the paper's alpha_c in the
                 x-z, y-z and x-y planes, eqs. 22-24; force_network.py) and of the normal forces,
                 the plate's force and velocity at the end, at rest yes/no, the consolidation
                 time, stage 1 and 2 wall times, the run's date, commit and load;
  skeletons.md   mean, min-max and standard deviation over seeds per shape (the case's protocol), beside
                 the paper's porosity, the difference, within +-0.02, the ordering of the means
                 against the paper's, the variants (TWIST patch) against the same seed without;
  skeletons_profile.csv  porosity of 2 mm layers (true shapes) against height, per shape and seed;
  skeletons.png  porosity per shape with its seeds and the paper's value (+-0.02), height, and the
                 porosity profile over height (mean over seeds) per shape.
"""
import argparse
import csv
import datetime
import os
import platform
import statistics as st
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "analysis"))
import force_network as fnw  # noqa: E402
import pore_sections as ps  # noqa: E402
from suffusion_analysis import PAPER_HEIGHT_M, log_facts, paper_values  # noqa: E402
from suffusion_io import read_dump, read_vars, shape_info, skeleton_summary, stage_walls  # noqa: E402

D_MAX = 0.0068           # the largest coarse grain's equivalent diameter [m] (dem/in.suffusion)
WITHIN = 0.02            # the goal: each porosity within +-0.02 of the paper's
SEED_DEFAULT = "86028121"  # dem/in.suffusion
# variants of the protocol a study compares with the case's (dem/polyhedron.styles, dem/in.suffusion)
VARIANT_DEFAULTS = {"TWIST": "off"}


# ---- one skeleton ----------------------------------------------------------------------------
def layer_volumes(grains, edges):
    """Grain volume [m3] in each layer between consecutive heights of `edges` (ascending), from
    the grains' true shapes (pore_sections.section_volume: exact for convex polyhedra and spheres)."""
    vol = np.zeros(len(edges) - 1)
    for g in grains:
        for k in range(max(np.searchsorted(edges, g["zmin"]) - 1, 0), min(np.searchsorted(edges, g["zmax"]), len(vol))):
            vol[k] += ps.section_volume(g, edges[k], edges[k + 1])
    return vol


def porosities(grains, height, dz=0.002, radius=ps.R_CYLINDER):
    """From one pass over the grains: the porosity of the whole column (bottom filter to plate),
    of the slab one largest grain away from both ends, and of layers dz thick (the profile:
    [(z at the layer's middle, porosity, thickness)]; the layers are cut at the slab's bounds too)."""
    edges = np.unique(np.concatenate([np.arange(0.0, height, dz), [D_MAX, height - D_MAX, height]]))
    vol = layer_volumes(grains, edges)
    area = np.pi * radius ** 2
    slab = (edges[:-1] >= D_MAX - 1e-12) & (edges[1:] <= height - D_MAX + 1e-12)
    profile = [(0.5 * (lo + hi), 1.0 - v / (area * (hi - lo)), hi - lo) for lo, hi, v in zip(edges[:-1], edges[1:], vol)]
    return 1.0 - vol.sum() / (area * height), 1.0 - vol[slab].sum() / (area * (height - 2 * D_MAX)), profile


def coordination(net, ids):
    """Grain-grain contacts per grain of `ids`: (rattlers, mechanical coordination number).
    Rattlers have fewer than two grain contacts (wall contacts are not in the list); the
    mechanical coordination number counts the contacts of the others only (Thornton 2000:
    (2C - N1) / (N - N0 - N1))."""
    per = {int(i): 0 for i in ids}
    for i in np.concatenate([net["id1"], net["id2"]]).astype(int):
        per[i] += 1
    n0 = sum(1 for c in per.values() if c == 0)
    n1 = sum(1 for c in per.values() if c == 1)
    c = len(net["id1"])
    rest = len(per) - n0 - n1
    return n0 + n1, (2.0 * c - n1) / rest if rest else float("nan")


def fabric(net):
    """Anisotropy of the contact normals (N_c) and normal forces (F_n): 3D a and its major axis
    from z [deg], the paper's alpha in its planes (eqs. 22-24)."""
    out = {}
    for q, (d, w) in fnw.directions_and_weights(net).items():
        if q == "t" or not len(w) or np.sum(w) <= 0:
            continue
        a3, axis = fnw.anisotropy_3d(fnw.fabric_tensor(d, w))
        out["a_%s_3d" % q], out["a_%s_axis_deg" % q] = a3, np.degrees(axis)
        for plane in fnw.PLANES:
            out["alpha_%s_%s" % (q, plane[0])] = fnw.plane_anisotropy(d, w, plane)[0]
    return out


def stage_facts(dem):
    """From the stage-2 screen: the consolidation time [s] (STAGE2 '... after T s'); from stage
    1's: the lowest layer force as a share of its target [%] (LAYER lines)."""
    t2, layers = float("nan"), []
    path = os.path.join(dem, "screen.stage2")
    if os.path.exists(path):
        for line in open(path, errors="replace"):
            if line.startswith("STAGE2 ") and " after " in line:
                t2 = float(line.rsplit(" after ", 1)[1].split()[0])
    path = os.path.join(dem, "screen.stage1")
    if os.path.exists(path):
        for line in open(path, errors="replace"):
            if line.startswith("LAYER ") and "plate force" in line:
                w = line.split("plate force ")[1].split()
                layers.append(100.0 * float(w[0]) / float(w[3]))
    return t2, min(layers) if layers else float("nan")


def layer_switches(results):
    """Per stage-1 layer, from servo.csv: how far above the layer's final top the plate was when
    it left the fast approach gain for the stable one (the first chunk whose mean force exceeded
    a quarter of the target, dem/servo_chunks.lmp) [m], and the layer's final force [N]. A new
    layer starts where the plate jumps up."""
    layers = []
    for r in csv.reader(open(os.path.join(results, "servo.csv"))):
        if not r or r[0] != "1":
            continue
        z, f, phase = float(r[2]), float(r[3]), int(r[5])
        if not layers or z > layers[-1][-1][0] + 0.005:
            layers.append([])
        layers[-1].append((z, f, phase))
    out = []
    for chunks in layers:
        switch = next((c[0] for c in chunks if c[2] == 2), None)
        out.append((switch - chunks[-1][0] if switch is not None else float("nan"), chunks[-1][1]))
    return out


def run_stamp(rundir):
    """date, repository and load (1-minute averages at the start and at the end) of run.sh's
    run_info.txt."""
    info = {"date": "", "commit": "", "machine": "", "load_start": "", "load_end": ""}
    path = os.path.join(rundir, "run_info.txt")
    if not os.path.exists(path):
        return info
    for line in open(path):
        key, _, val = line.partition(": ")
        val = val.strip()
        if key == "date (UTC)":
            info["date"] = val
        elif key == "repository":
            info["commit"] = val.split()[0]
        elif key == "machine":
            info["machine"] = val
        elif key == "load average at the start":
            info["load_start"] = val.split()[0]
        elif key.startswith("load average at the end"):
            info["load_end"] = val.split()[0]
    return info


def dem_variables(dem):
    """SEED and the variant of a run ('' for the case's protocol, else e.g. 'TWIST patch'; run.sh
    writes overrides into dem/in.liggghts)."""
    v = dict(VARIANT_DEFAULTS, SEED=SEED_DEFAULT)
    path = os.path.join(dem, "in.liggghts")
    if os.path.exists(path):
        for line in open(path):
            w = line.split()
            if len(w) >= 4 and w[0] == "variable" and w[2] == "index" and w[1] in v:
                v[w[1]] = w[3]
    return v


def shape_name(ar):
    """'sphere' (ar None) or 'AR 0.5', 'AR 1.0', ... (the paper's names)."""
    if ar is None:
        return "sphere"
    text = "%g" % ar
    return "AR " + (text if "." in text else text + ".0")


def skeleton_row(rundir, name):
    """One row of skeletons.csv: the skeleton of shape folder `name` of run.sh's OUTDIR `rundir`."""
    res, dem = os.path.join(rundir, name, "results"), os.path.join(rundir, name, "dem")
    kind, ar = shape_info(rundir, name)
    s = skeleton_summary(res)
    v2, v1 = read_vars(os.path.join(res, "stage2.vars")), read_vars(os.path.join(res, "stage1.vars"))
    solid = (1.0 - s["porosity"]) * s["height_m"]  # per unit cross-section, the same in both stages
    grains = ps.load_grains(res)
    column, slab, profile = porosities(grains, s["height_m"])
    net = fnw.load_network(os.path.join(res, "contacts_stage2.txt"), read_dump(os.path.join(res, "skeleton.dump")))
    rattlers, z_mech = coordination(net, [g["id"] for g in grains])
    t2, layer_min = stage_facts(dem)
    switches = layer_switches(res)
    w1, w2, _ = stage_walls(res)
    _, extensions, _ = log_facts(dem)
    var = dem_variables(dem)
    row = dict(shape=shape_name(ar), aspect_ratio="" if ar is None else "%g" % ar,
               seed=var["SEED"], variant=" ".join("%s %s" % (k, var[k]) for k in VARIANT_DEFAULTS if var[k] != VARIANT_DEFAULTS[k]), folder=os.path.join(os.path.basename(os.path.normpath(rundir)), name),
               grains=s["grains"], porosity=s["porosity"], porosity_stage1=1.0 - solid / v1["zPlate"],
               porosity_slab=slab, porosity_shapes_column=column,
               height_mm=1e3 * s["height_m"], height_stage1_mm=1e3 * v1["zPlate"],
               layer_force_min_percent=layer_min, servo_extensions=extensions,
               stage1_switch_above_top_mm=" ".join("%.1f" % (1e3 * d) for d, _ in switches),
               contacts=s["contacts"],
               contacts_per_grain=s["contacts_per_grain"], coordination_number=s["coordination_number"],
               rattlers=rattlers, mechanical_coordination_number=z_mech)
    row.update(fabric(net))
    rest = {1.0: "yes", 0.0: "no"}.get(v2.get("REST"), "?")  # runs before the rest criterion: "?"
    row.update(plate_force_N=v2.get("FEND", np.nan), plate_velocity_mm_s=1e3 * v2.get("VEND", np.nan), at_rest=rest,
               consolidation_time_s=t2, wall_stage1_s=w1, wall_stage2_s=w2)
    row.update(run_stamp(rundir))
    row["profile"] = profile  # skeletons_profile.csv, not a column
    return row


COLUMNS = ["shape", "aspect_ratio", "seed", "variant", "folder", "grains", "porosity", "porosity_stage1",
           "porosity_slab", "porosity_shapes_column", "height_mm", "height_stage1_mm", "layer_force_min_percent", "servo_extensions",
           "stage1_switch_above_top_mm",
           "contacts", "contacts_per_grain", "coordination_number", "rattlers", "mechanical_coordination_number",
           "a_c_3d", "a_c_axis_deg", "alpha_c_xz", "alpha_c_yz", "alpha_c_xy", "a_n_3d", "a_n_axis_deg",
           "alpha_n_xz", "alpha_n_yz", "alpha_n_xy", "plate_force_N", "plate_velocity_mm_s", "at_rest",
           "consolidation_time_s", "wall_stage1_s", "wall_stage2_s", "date", "commit", "machine",
           "load_start", "load_end"]


def rows_of(rundirs):
    rows = []
    for r in rundirs:
        for name in sorted(os.listdir(r)):
            if os.path.exists(os.path.join(r, name, "results", "stage2.vars")) and \
                    os.path.exists(os.path.join(r, name, "results", "contacts_stage2.txt")):
                rows.append(skeleton_row(r, name))
    return rows


# ---- over seeds ------------------------------------------------------------------------------
def spread(x):
    """(n, mean, min, max, standard deviation; nan for one value)."""
    x = [float(v) for v in x]
    return len(x), st.mean(x), min(x), max(x), st.stdev(x) if len(x) > 1 else float("nan")


def shape_key(row):
    return (0.0 if row["shape"] == "sphere" else float(row["aspect_ratio"]), row["shape"])


def paper_porosity(shape):
    kind, ar = ("sphere", None) if shape == "sphere" else ("polyhedron", float(shape.split()[1]))
    return paper_values(kind, ar).get("porosity")


def ordering(values):
    """Shapes from the highest porosity to the lowest."""
    return [s for s, _ in sorted(values.items(), key=lambda kv: -kv[1])]


def swapped_pairs(ours, paper):
    """Pairs of shapes whose porosities are ordered the other way round than the paper's."""
    names = [s for s in ours if s in paper]
    return [(a, b) for i, a in enumerate(names) for b in names[i + 1:]
            if (ours[a] - ours[b]) * (paper[a] - paper[b]) < 0]


# ---- output ----------------------------------------------------------------------------------
def fmt(v, spec):
    return v if isinstance(v, str) else ("" if v is None or (isinstance(v, float) and np.isnan(v)) else format(v, spec))


def write_csv(rows, path):
    specs = {"porosity": ".5f", "porosity_stage1": ".5f", "porosity_slab": ".5f", "porosity_shapes_column": ".5f",
             "height_mm": ".2f", "height_stage1_mm": ".2f", "layer_force_min_percent": ".1f",
             "contacts_per_grain": ".4f", "coordination_number": ".4f", "mechanical_coordination_number": ".4f",
             "plate_force_N": ".4f", "plate_velocity_mm_s": ".4g", "consolidation_time_s": ".4g",
             "wall_stage1_s": ".0f", "wall_stage2_s": ".0f"}
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([fmt(r.get(c, ""), specs.get(c, ".4f") if isinstance(r.get(c), float) else "") for c in COLUMNS])


def write_profiles(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "seed", "variant", "z_mm", "thickness_mm", "porosity"])
        for r in rows:
            w.writerows([r["shape"], r["seed"], r["variant"], "%.2f" % (1e3 * z), "%.2f" % (1e3 * dz), "%.5f" % p]
                        for z, p, dz in r["profile"])


def stamp_lines(rows, argv):
    here_commit = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"], capture_output=True,
                                 text=True).stdout.strip() or "?"
    dates = sorted(r["date"] for r in rows if r["date"])
    loads = [float(x) for r in rows for x in (r["load_start"], r["load_end"]) if x]
    machines = sorted({r["machine"] for r in rows if r["machine"]})
    return ["Written %s UTC by `%s` (commit %s, %s); the runs: %s to %s UTC, commits %s, load average "
            "(1 min) %s at their starts and ends; machine: %s." %
            (datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), " ".join(argv), here_commit, platform.node(),
             dates[0] if dates else "?", dates[-1] if dates else "?",
             ", ".join(sorted({r["commit"] for r in rows if r["commit"]})) or "?",
             "%.1f-%.1f" % (min(loads), max(loads)) if loads else "?", "; ".join(machines) or "?")]


def groups_of(rows):
    """{label: rows} per shape and variant, the shapes in the paper's order, the case's protocol
    first: 'AR 1.0', 'AR 1.0 (TWIST patch)', ..."""
    out = {}
    for r in sorted(rows, key=lambda r: (shape_key(r), r["variant"])):
        out.setdefault(r["shape"] + (" (%s)" % r["variant"] if r["variant"] else ""), []).append(r)
    return out


def summary_md(rows, argv):
    base = sorted((r for r in rows if not r["variant"]), key=shape_key)
    groups = groups_of(rows)
    out = ["# Skeletons at the end of stage 2 (consolidation), spread over insertion seeds", ""]
    out += stamp_lines(rows, argv) + [""]
    out += ["Porosity: run.sh's, of the column from the bottom filter to the plate (solid volume from "
            "the masses); slab: the true grain shapes between one largest grain (6.8 mm) above the "
            "filter and one below the plate. Spread: min-max and standard deviation over the seeds. "
            "Contacts per grain: grain-grain contacts / grains (the coordination number is twice it: "
            "each contact listed once, counted for both grains); a_c: 3D anisotropy of the contact "
            "normals; alpha_c (x-z): the paper's eq. 23 in the x-z plane.", ""]
    head = ["shape", "seeds", "porosity mean", "min-max", "sd", "paper", "difference", "within +-0.02",
            "slab porosity mean", "stage-1 porosity mean", "height [mm] mean (min-max)", "contacts per grain",
            "a_c", "alpha_c (x-z)", "at rest"]
    out += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    means, paper = {}, {}
    for s, g in groups.items():
        n, m, lo, hi, sd = spread(r["porosity"] for r in g)
        shape = g[0]["shape"]
        if shape not in means and (s == shape or not any(r["shape"] == shape for r in base)):
            means[s] = m  # the case's protocol, else the first variant where the case's has no row
        p = paper_porosity(shape)
        if p is not None and s in means:
            paper[s] = p
        h = spread(r["height_mm"] for r in g)
        cells = [s, str(n), "%.4f" % m, "%.4f-%.4f" % (lo, hi), fmt(sd, ".4f"), fmt(p, ".3f"),
                 "%+.4f" % (m - p) if p is not None else "", ("yes" if abs(m - p) <= WITHIN else "no") if p is not None else "",
                 "%.4f" % spread(r["porosity_slab"] for r in g)[1], "%.4f" % spread(r["porosity_stage1"] for r in g)[1],
                 "%.1f (%.1f-%.1f)" % (h[1], h[2], h[3]), "%.3f" % spread(r["contacts_per_grain"] for r in g)[1],
                 "%.3f" % spread(r["a_c_3d"] for r in g)[1], "%.3f" % spread(r["alpha_c_xz"] for r in g)[1],
                 "%d of %d" % (sum(r["at_rest"] == "yes" for r in g), n)]
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "Where the porosity comes from (means over the seeds): the two flat ends (column - slab), "
            "stage 2's compaction (stage 1 - stage 2), the height against the paper's 80 mm and the "
            "column porosity that 80 mm would give if the added height packed like the slab (an estimate), "
            "rattlers and the mechanical coordination number.", "",
            "| shape | column - slab | stage 1 - stage 2 | height - 80 mm [mm] | column at 80 mm (estimate) | "
            "weakest stage-1 layer force [% of target] (per seed) | rattlers [% of grains] | mechanical coordination | "
            "alpha_n (x-z) | consolidation time [s] | stage 1 / 2 wall [s] |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for s, g in groups.items():
        mean = lambda f: st.mean(f(r) for r in g)  # noqa: E731
        h80 = 1e3 * PAPER_HEIGHT_M
        out.append("| %s | %+.4f | %+.4f | %+.1f | %.4f | %s | %.1f | %.3f | %.3f | %.3g | %.0f / %.0f |" % (
            s, mean(lambda r: r["porosity"] - r["porosity_slab"]), mean(lambda r: r["porosity_stage1"] - r["porosity"]),
            mean(lambda r: r["height_mm"] - h80),
            mean(lambda r: 1 - ((1 - r["porosity"]) * r["height_mm"] + (1 - r["porosity_slab"]) * (h80 - r["height_mm"])) / h80),
            ", ".join("%.0f" % r["layer_force_min_percent"] for r in g),
            mean(lambda r: 100.0 * r["rattlers"] / r["grains"]), mean(lambda r: r["mechanical_coordination_number"]),
            mean(lambda r: r["alpha_n_xz"]), mean(lambda r: r["consolidation_time_s"]),
            mean(lambda r: r["wall_stage1_s"]), mean(lambda r: r["wall_stage2_s"])))
    ours_order, paper_order = ordering(means), ordering(paper)
    out += ["", "Ordering, highest porosity first: ours %s; the paper's %s: %s." %
            (" > ".join(ours_order), " > ".join(paper_order),
             "the same" if [s for s in ours_order if s in paper] == [s for s in paper_order if s in means] else "not the same")]
    ranges = {s: (lambda n, m, lo, hi, sd: hi - lo if n > 1 else None)(*spread(r["porosity"] for r in g))
              for s, g in groups.items()}
    widest = max((x for x in ranges.values() if x is not None), default=None)
    for a, b in swapped_pairs(means, paper):
        own = [ranges[a], ranges[b]]
        yard, whose = (max(own), "theirs") if None not in own else (widest, "the widest of any shape")
        out.append("- swapped: %s and %s (ours %.4f vs %.4f, difference %+.4f; the paper's %.3f vs %.3f); the seeds' "
                   "min-max range: %s (%s): %s" % (
                       a, b, means[a], means[b], means[a] - means[b], paper[a], paper[b], fmt(yard, ".4f"), whose,
                       "?" if yard is None else ("beyond it" if abs(means[a] - means[b]) > yard else "within it")))
    variants = [r for r in rows if r["variant"]]
    if variants:
        out += ["", "Variants against the case's protocol, the same shape and seed (case / variant):", "",
                "| shape | seed | variant | porosity | slab porosity | stage-1 porosity | height [mm] | stage-1 layer forces "
                "[% of target, weakest] | contacts per grain | a_c | plate velocity [mm/s] | at rest | stage 1 + 2 wall [s] |",
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for t in sorted(variants, key=shape_key):
            o = next((r for r in base if r["shape"] == t["shape"] and r["seed"] == t["seed"]), None)
            pair = lambda k, spec: "%s / %s" % (fmt(o[k], spec) if o else "?", fmt(t[k], spec))  # noqa: E731
            walls = lambda r: r["wall_stage1_s"] + r["wall_stage2_s"]  # noqa: E731
            out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                t["shape"], t["seed"], t["variant"], pair("porosity", ".4f"), pair("porosity_slab", ".4f"),
                pair("porosity_stage1", ".4f"), pair("height_mm", ".1f"), pair("layer_force_min_percent", ".0f"),
                pair("contacts_per_grain", ".3f"), pair("a_c_3d", ".3f"), pair("plate_velocity_mm_s", ".3g"),
                "%s / %s" % (o["at_rest"] if o else "?", t["at_rest"]),
                "%s / %.0f" % ("%.0f" % walls(o) if o else "?", walls(t))))
    out += ["", "Per run: skeletons.csv (one row per shape and seed)."]
    return "\n".join(out) + "\n"


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = groups_of(rows)
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6), gridspec_kw=dict(width_ratios=[1.2, 1.2, 1]))
    for k, (label, g) in enumerate(groups.items()):
        colour = "C1" if g[0]["variant"] else "C0"
        for ax, key, ref in ((axes[0], "porosity", paper_porosity(g[0]["shape"])), (axes[1], "height_mm", 1e3 * PAPER_HEIGHT_M)):
            x = [float(r[key]) for r in g]
            ax.plot([k] * len(x), x, "o", color=colour, ms=4, alpha=0.8,
                    label="seeds, a variant" if g[0]["variant"] else "seeds, the case's protocol")
            n, m, lo, hi, sd = spread(x)
            ax.errorbar([k + 0.15], [m], yerr=[[m - lo], [hi - m]], fmt="s", color="k", ms=5, capsize=3, label="mean, min-max")
            ax.plot([k - 0.15], [ref], "x", color="C3", ms=8, mew=2, label="paper")
            if key == "porosity":
                ax.fill_between([k - 0.3, k + 0.3], ref - WITHIN, ref + WITHIN, color="C3", alpha=0.1, label="paper +-0.02")
        axes[0].plot([k + 0.3], [st.mean(float(r["porosity_slab"]) for r in g)], "^", color="C2", ms=5,
                     label="slab (true shapes), mean")
        profiles = [[(z, p) for z, p, dz in r["profile"] if dz > 1e-3] for r in g]  # not the slivers cut at the slab's bounds
        z = np.array([1e3 * zz for zz, _ in profiles[0]])
        mean = np.mean([np.interp(z, [1e3 * zz for zz, _ in pr], [p for _, p in pr]) for pr in profiles], axis=0)
        axes[2].plot(mean, z, "--" if g[0]["variant"] else "-", color="C%d" % k, lw=1.1, label=label)
    for ax, lab in ((axes[0], "porosity after consolidation"), (axes[1], "skeleton height [mm]")):
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels([l.replace(" (", "\n(") for l in groups], fontsize=8)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        uniq = dict(zip(labels, handles))
        ax.legend(uniq.values(), uniq.keys(), fontsize=7)
    axes[2].set_xlabel("porosity of 2 mm layers (true shapes), mean over seeds")
    axes[2].set_ylabel("height above the bottom filter [mm]")
    axes[2].set_xlim(0.25, 0.65)
    axes[2].grid(alpha=0.3)
    axes[2].legend(fontsize=7, loc="center right")
    fig.suptitle("Consolidated skeletons (end of stage 2) per shape and insertion seed, with the paper's values",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundirs", nargs="+")
    ap.add_argument("--out")
    a = ap.parse_args()
    out = a.out or os.path.join(a.rundirs[0], "analysis")
    rows = rows_of(a.rundirs)
    if not rows:
        sys.exit("skeletons: no shape with a finished stage 2 in %s" % " ".join(a.rundirs))
    os.makedirs(out, exist_ok=True)
    write_csv(rows, os.path.join(out, "skeletons.csv"))
    argv = ["skeletons.py"] + [os.path.relpath(p) if not os.path.isabs(p) else p for p in sys.argv[1:]]
    with open(os.path.join(out, "skeletons.md"), "w") as f:
        f.write(summary_md(rows, argv))
    write_profiles(rows, os.path.join(out, "skeletons_profile.csv"))
    plot(rows, os.path.join(out, "skeletons.png"))
    print("skeletons: %d skeletons -> %s/skeletons.csv, skeletons.md, skeletons.png" % (len(rows), out))


if __name__ == "__main__":
    main()
