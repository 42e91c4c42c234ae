"""Readers of the files a cases/suffusion run writes (shared by the analysis modules here).

read_vars   LIGGGHTS 'variable NAME equal VALUE' files (stage*.vars);
stage_walls wall seconds of stages 1-3 from results/timing.txt;
read_timeseries  fines_timeseries.csv -> {column: array};
read_dump   one frame of a LIGGGHTS `dump custom` or `dump local` file -> {column: array}, plus
            the time step under the key "_step";
stage3_snapshots  the force-network snapshots of stage 3 (contacts_<step>.txt with the
            particles_<step>.dump of the same step) and their times since the start of stage 3.
"""
import csv
import glob
import os
import re

import numpy as np


def read_vars(path):
    """LIGGGHTS 'variable NAME equal VALUE' lines -> dict of floats."""
    out = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if len(w) >= 4 and w[0] == "variable" and w[2] == "equal":
                out[w[1]] = float(w[3])
    return out


def stage_walls(res):
    """Wall seconds of stages 1-3 from results/timing.txt (nan where missing; of a resumed stage,
    its latest start)."""
    t = {}
    path = os.path.join(res, "timing.txt")
    if os.path.exists(path):
        for line in open(path):
            w = line.split()
            if len(w) == 2:
                t[w[0]] = float(w[1])
    return [t.get("stage%d_end" % k, float("nan")) - t.get("stage%d_start" % k, float("nan")) for k in (1, 2, 3)]


def skeleton_summary(results):
    """The consolidated skeleton of a run's results/ (end of stage 2): porosity, height [m],
    grains, grain-grain contacts (contacts_stage2.txt lists each once; wall contacts are not
    listed), contacts per grain (contacts / grains) and the coordination number (2 x contacts /
    grains: each contact counted for both of its grains)."""
    v = read_vars(os.path.join(results, "stage2.vars"))
    grains = len(read_dump(os.path.join(results, "skeleton.dump"))["id"])
    contacts = len(read_dump(os.path.join(results, "contacts_stage2.txt"))["c_contacts[10]"])
    return {"porosity": v["POROSITY"], "height_m": v["zPlate"], "grains": grains, "contacts": contacts,
            "contacts_per_grain": contacts / grains, "coordination_number": 2.0 * contacts / grains}


def read_timeseries(path):
    """A resumed stage 3 (idem-run --resume) appends to the series from its checkpoint on: the
    rows the interrupted run had written after it come twice; the later row of a time wins."""
    rows = [r for r in csv.reader(l for l in open(path) if not l.startswith("#"))]
    head, byTime = rows[0], {}
    for r in rows[1:]:
        if r:
            byTime[float(r[0])] = [float(x) for x in r]
    data = np.array([byTime[t] for t in sorted(byTime)], dtype=float).reshape(-1, len(head))
    return {k: data[:, i] for i, k in enumerate(head)}


def inserted_shares(path):
    """A fines time series (read_timeseries) from its first inserted fine on: the times, and a
    function column -> that column as a share of the inserted fines [%]."""
    series = read_timeseries(path)
    keep = series["inserted"] > 0
    return series["t"][keep], lambda name: 100.0 * series[name][keep] / series["inserted"][keep]


def read_dump(path):
    """A LIGGGHTS custom or local dump (one frame) -> dict column -> array; "_step" the step."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS") or l.startswith("ITEM: ENTRIES"))
    cols = lines[i].split()[2:]
    n = int(lines[3])
    data = np.array([[float(x) for x in l.split()] for l in lines[i + 1:i + 1 + n]], dtype=float).reshape(n, len(cols))
    out = {c: data[:, k] for k, c in enumerate(cols)}
    out["_step"] = int(lines[1])
    return out


def stage3_snapshots(results):
    """[(t, contacts file, particles file)] of stage 3, sorted by time; t = (step - S0) DT3 from
    stage3.vars. Empty if the run wrote no snapshots (or stage 3 did not finish)."""
    vpath = os.path.join(results, "stage3.vars")
    if not os.path.exists(vpath):
        return []
    v = read_vars(vpath)
    if "S0" not in v or "DT3" not in v:
        return []
    out = []
    for c in glob.glob(os.path.join(results, "contacts_*.txt")):
        m = re.match(r"contacts_(\d+)\.txt$", os.path.basename(c))
        p = os.path.join(results, "particles_%s.dump" % m.group(1)) if m else None
        if m and os.path.exists(p):
            out.append(((int(m.group(1)) - v["S0"]) * v["DT3"], c, p))
    return sorted(out)


def shape_dir(token):
    """The folder of a SHAPES token of run.sh: sphere, polyhedron (aspect ratio AR) -> the same
    name; polyhedron:X (aspect ratio X) -> poly_arX; anything else (a folder name) unchanged."""
    return "poly_ar" + token.split(":", 1)[1] if token.startswith("polyhedron:") else token


def shape_info(outdir, name):
    """(kind, aspect ratio) of the shape folder OUTDIR/name from the DEM input run.sh wrote
    (variable SHAPE / AR); kind 'sphere' or 'polyhedron', aspect ratio None for spheres.
    Falls back on the folder name (sphere, polyhedron = AR 1.0, poly_arX)."""
    v = {}
    path = os.path.join(outdir, name, "dem", "in.liggghts")
    if os.path.exists(path):
        for line in open(path):
            w = line.split()
            if len(w) >= 4 and w[0] == "variable" and w[2] == "index" and w[1] in ("SHAPE", "AR"):
                v.setdefault(w[1], w[3])
    kind = v.get("SHAPE", "polyhedron" if name.startswith("poly") else name)
    if kind == "sphere":
        return kind, None
    ar = v.get("AR", name[len("poly_ar"):] if name.startswith("poly_ar") else "1.0")
    return kind, float(ar)


def equivalent_diameter(d):
    """The grains' equivalent-volume diameters from a dump (read_dump): the polyhedra's
    fix polyhedron/shapes column 2, else the spheres' diameter (or twice the radius)."""
    if "f_shapes[2]" in d:
        return d["f_shapes[2]"]
    if "diameter" in d:
        return d["diameter"]
    return 2.0 * d["radius"]
