"""Pore cross-sections of the consolidated skeleton (seed paper section 4.3, Figs. 17-20).

Horizontal sections of the skeleton at the end of stage 2 are rasterised with a pixel the size
of the smallest fine (0.6 mm here; the paper: its smallest fine, 0.5 mm), so that pores joined
by a throat narrower than a fine count as separate; the pore pixels inside the cylinder are split
into connected pores (4-connectivity, scipy.ndimage.label). Per pore: area A_p (pixel count),
perimeter P_p (length of the marching-squares contour at half a pixel), form factor
F_p = 4 pi A / P^2 (the contour's own area in A, so that F_p <= 1), Feret diameters (min and
max caliper width of the pore's pixel squares) and the aspect ratio Ar_p = min / max Feret.
Raster bias: the contour of a rasterised disc is ~5 % longer than the circle, so a round pore
has F_p ~ 0.91, not 1 (tests/integration/suffusion_mini/analysis_test.py).

Grain sections: a sphere's is a disc; a convex polyhedron's is the convex polygon of the
intersections of its edges with the plane, from the world faces that fix vtk/polyhedron writes at
the end of stage 2 (results/skeleton_<step>.vtk, dem/stage2.lmp). section_volume_check()
verifies them: the section area integrated over height (Gauss-Legendre between the vertex
heights, exact for the piecewise-quadratic area of a convex polyhedron) against the grain volume
(4/3 pi r^3, or pi L^3 / 6 from the equivalent diameter L of fix polyhedron/shapes).

Run by suffusion_analysis.py (function analyse); alone:
    /usr/bin/python3 pore_sections.py OUTDIR [--shapes ...] [--sections 8 | --heights Z ...] [--pixel 6e-4]
"""
import argparse
import csv
import glob
import os
import sys

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from suffusion_io import read_dump, read_vars  # noqa: E402

R_CYLINDER = 0.025


# ---- grains ----------------------------------------------------------------------------------
def read_vtk_polyhedra(path):
    """World vertices and edges per particle id from a fix vtk/polyhedron file:
    {id: (vertices (m, 3), edges (e, 2) indices into vertices)}."""
    with open(path) as f:
        tok = f.read().split()
    k = tok.index("POINTS")
    npts = int(tok[k + 1])
    pts = np.array(tok[k + 3:k + 3 + 3 * npts], dtype=float).reshape(npts, 3)
    cells = []
    for key in ("VERTICES", "POLYGONS"):  # the cell data follow this order
        if key in tok:
            k = tok.index(key)
            ncell, pos = int(tok[k + 1]), k + 3
            for _ in range(ncell):
                m = int(tok[pos])
                cells.append([int(x) for x in tok[pos + 1:pos + 1 + m]])
                pos += 1 + m
    k = tok.index("id", tok.index("CELL_DATA"))  # SCALARS id int 1 / LOOKUP_TABLE default
    ids = np.array(tok[k + 5:k + 5 + len(cells)], dtype=int)
    per = {}
    for cid, poly in zip(ids, cells):
        per.setdefault(int(cid), []).append(poly)
    out = {}
    for pid, polys in per.items():
        used = sorted({v for p in polys for v in p})
        local = {v: i for i, v in enumerate(used)}
        edges = {tuple(sorted((local[p[i]], local[p[(i + 1) % len(p)]]))) for p in polys if len(p) > 1 for i in range(len(p))}
        out[pid] = (pts[used], np.array(sorted(edges), dtype=int))
    return out


def load_grains(results):
    """The skeleton's grains: list of dicts with id, kind ('sphere' or 'polyhedron'), zmin, zmax,
    reference volume, and centre + radius (spheres) or vertices + edges (polyhedra)."""
    sk = read_dump(os.path.join(results, "skeleton.dump"))
    vtk = sorted(glob.glob(os.path.join(results, "skeleton_*.vtk")))
    poly = read_vtk_polyhedra(vtk[-1]) if "f_shapes[2]" in sk else None
    if "f_shapes[2]" in sk and not vtk:
        raise FileNotFoundError("pore_sections: polyhedral skeleton without skeleton_<step>.vtk in %s" % results)
    grains = []
    for k, gid in enumerate(sk["id"].astype(int)):
        c = np.array([sk["x"][k], sk["y"][k], sk["z"][k]])
        if poly is None:
            r = 0.5 * sk["diameter"][k] if "diameter" in sk else sk["radius"][k]
            grains.append(dict(id=gid, kind="sphere", centre=c, radius=r, zmin=c[2] - r, zmax=c[2] + r,
                               volume=4.0 / 3.0 * np.pi * r ** 3))
        else:
            v, e = poly[gid]
            grains.append(dict(id=gid, kind="polyhedron", vertices=v, edges=e, zmin=v[:, 2].min(), zmax=v[:, 2].max(),
                               volume=np.pi / 6.0 * sk["f_shapes[2]"][k] ** 3))
    return grains


def section(grain, h):
    """The grain's section by the plane z = h: ('disc', (cx, cy, r)) or ('polygon', (m, 2)
    vertices in counter-clockwise order), or None."""
    if not grain["zmin"] < h < grain["zmax"]:
        return None
    if grain["kind"] == "sphere":
        c, r = grain["centre"], grain["radius"]
        return "disc", (c[0], c[1], np.sqrt(max(r * r - (h - c[2]) ** 2, 0.0)))
    v, e = grain["vertices"], grain["edges"]
    p, q = v[e[:, 0]], v[e[:, 1]]
    cut = ((p[:, 2] - h) * (q[:, 2] - h) <= 0) & (p[:, 2] != q[:, 2])
    t = (h - p[cut, 2]) / (q[cut, 2] - p[cut, 2])
    xy = p[cut, :2] + t[:, None] * (q[cut, :2] - p[cut, :2])
    if len(xy) < 3:
        return None
    # the points are the corners of a convex polygon: order them by angle about their mean
    m = xy.mean(axis=0)
    return "polygon", xy[np.argsort(np.arctan2(xy[:, 1] - m[1], xy[:, 0] - m[0]))]


def section_area(sec):
    if sec is None:
        return 0.0
    kind, g = sec
    if kind == "disc":
        return np.pi * g[2] ** 2
    x, y = g[:, 0], g[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def section_volume(grain, lo=-np.inf, hi=np.inf):
    """Integral of the section area over height (the grain's volume between the planes z = lo and
    z = hi). Between consecutive vertex heights the area of a convex polyhedron's section is a
    quadratic in h (a sphere's on its whole height), so the two-point Gauss-Legendre rule on each
    interval (exact up to cubics, and evaluated inside the interval, away from horizontal faces)
    gives it exactly; lo and hi split an interval into two such pieces."""
    zs = np.array([grain["zmin"], grain["zmax"]]) if grain["kind"] == "sphere" else grain["vertices"][:, 2]
    zs = np.unique(np.clip(zs, lo, hi))
    g = 0.5 / np.sqrt(3.0)
    vol = 0.0
    for a, b in zip(zs[:-1], zs[1:]):
        m, hw = 0.5 * (a + b), b - a
        vol += 0.5 * hw * (section_area(section(grain, m - g * hw)) + section_area(section(grain, m + g * hw)))
    return vol


def section_volume_check(grains, every=1):
    """Relative errors of the integrated section areas against the grain volumes, for every
    `every`-th grain."""
    return np.array([section_volume(g) / g["volume"] - 1.0 for g in grains[::every]])


# ---- raster and pores ------------------------------------------------------------------------
def raster(grains, h, pixel, R=R_CYLINDER):
    """(solid, domain, x, y): boolean pixel images of the section z = h (pixel centres x, y)."""
    n = int(np.ceil(2 * R / pixel))
    x = -R + (np.arange(n) + 0.5) * pixel
    X, Y = np.meshgrid(x, x, indexing="ij")
    domain = X ** 2 + Y ** 2 <= R ** 2
    solid = np.zeros_like(domain)
    for g in grains:
        sec = section(g, h)
        if sec is None:
            continue
        kind, s = sec
        if kind == "disc":
            cx, cy, r = s
            lo, hi = (cx - r, cy - r), (cx + r, cy + r)
        else:
            lo, hi = s.min(axis=0), s.max(axis=0)
        i0, i1 = max(int((lo[0] + R) / pixel), 0), min(int((hi[0] + R) / pixel) + 1, n)
        j0, j1 = max(int((lo[1] + R) / pixel), 0), min(int((hi[1] + R) / pixel) + 1, n)
        if i0 >= i1 or j0 >= j1:
            continue
        px, py = X[i0:i1, j0:j1], Y[i0:i1, j0:j1]
        if kind == "disc":
            inside = (px - cx) ** 2 + (py - cy) ** 2 <= r * r
        else:  # left of every counter-clockwise edge
            inside = np.ones(px.shape, dtype=bool)
            for a, b in zip(s, np.roll(s, -1, axis=0)):
                inside &= (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]) >= 0
        solid[i0:i1, j0:j1] |= inside
    return solid & domain, domain, x, x


def contour_length_area(mask):
    """Perimeter and enclosed area (pixel units) of a region's marching-squares contour at 0.5."""
    import contourpy
    z = np.pad(mask.astype(float), 1)
    lines = contourpy.contour_generator(z=z, line_type=contourpy.LineType.Separate).lines(0.5)
    length, area = 0.0, 0.0
    for ln in lines:
        d = np.diff(ln, axis=0)
        length += float(np.sum(np.hypot(d[:, 0], d[:, 1])))
        area += 0.5 * float(np.dot(ln[:-1, 0], ln[1:, 1]) - np.dot(ln[:-1, 1], ln[1:, 0]))
    return length, abs(area)


def feret(mask):
    """Min and max Feret diameters (pixel units) of the union of the region's pixel squares."""
    i, j = np.nonzero(mask)
    corners = np.concatenate([np.column_stack([i + a, j + b]) for a in (0, 1) for b in (0, 1)]).astype(float)
    hull = corners[ConvexHull(corners).vertices]
    dmax = float(np.max(np.linalg.norm(hull[:, None, :] - hull[None, :, :], axis=2)))
    widths = []
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        e = (b - a) / np.linalg.norm(b - a)
        widths.append(np.max(np.abs((hull - a) @ np.array([-e[1], e[0]]))))
    return float(min(widths)), dmax


def pores(solid, domain, pixel, min_pixels=2):
    """Connected pores of a section: list of dicts (area, perimeter, form factor, Feret min/max,
    aspect ratio, pixels, touches_wall) and the label image. Micro-pores (the paper removes them,
    without a size) of fewer than min_pixels pixels are left out: a one-pixel gap is where the
    raster meets two grains, and its form factor and Feret ratio are the raster's (pi/4, 1/sqrt 2)."""
    pore = domain & ~solid
    labels, n = ndimage.label(pore)  # 4-connectivity: a diagonal-only contact does not join two pores
    small = np.bincount(labels.ravel(), minlength=n + 1) < min_pixels
    small[0] = False
    labels[small[labels]] = 0
    labels, n = ndimage.label(labels > 0)
    wall = ndimage.binary_dilation(~domain) & domain
    out = []
    for k, sl in enumerate(ndimage.find_objects(labels), start=1):
        m = labels[sl] == k
        npx = int(m.sum())
        perim, carea = contour_length_area(m)
        fmin, fmax = feret(m)
        out.append(dict(area=npx * pixel ** 2, perimeter=perim * pixel,
                        form_factor=4 * np.pi * carea / perim ** 2 if perim > 0 else float("nan"),
                        feret_min=fmin * pixel, feret_max=fmax * pixel, aspect_ratio=fmin / fmax,
                        pixels=npx, touches_wall=int(np.any(wall[sl][m]))))
    return out, labels


# ---- driver ----------------------------------------------------------------------------------
def heights_for(ztop, sections, heights):
    return list(heights) if heights else [ztop * (k + 0.5) / sections for k in range(sections)]


def analyse(outdir, shapes, adir, sections=8, heights=None, pixel=6e-4, min_pixels=2, image_height=None,
            check_every=5, check_dz_pixels=2):
    """Writes pore_sections.csv (every pore), pore_sections_summary.csv (per section),
    pore_sections.png and section_volume_check.csv into adir. Returns {shape: summary}.
    The volume checks (to keep the run short): every check_every-th grain, and the raster on one
    section per check_dz_pixels pixels of height."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data, summary = {}, {}
    for s in shapes:
        res = os.path.join(outdir, s, "results")
        ztop = read_vars(os.path.join(res, "stage2.vars"))["zPlate"]
        try:
            grains = load_grains(res)
        except FileNotFoundError as e:
            print(e, "- skipped")
            continue
        err = section_volume_check(grains, check_every)
        # the raster too: solid area integrated over the column against the grains' volumes
        dz = check_dz_pixels * pixel
        zs = np.arange(0.5 * dz, ztop, dz)
        solid_vol = sum(float(raster(grains, h, pixel)[0].sum()) * pixel ** 2 * dz for h in zs)
        grain_vol = sum(g["volume"] for g in grains)
        rows = []
        for h in heights_for(ztop, sections, heights):
            solid, domain, x, y = raster(grains, h, pixel)
            ps, labels = pores(solid, domain, pixel, min_pixels)
            rows.append(dict(z=h, pores=ps, labels=labels, solid=solid, domain=domain,
                             porosity=float((domain & ~solid).sum() / domain.sum())))
        data[s] = dict(rows=rows, ztop=ztop)
        summary[s] = dict(worst_grain=float(np.max(np.abs(err))), grains=len(err),
                          raster_ratio=solid_vol / grain_vol,
                          pores=[len(r["pores"]) for r in rows],
                          porosity=float(np.mean([r["porosity"] for r in rows])))
    if not data:
        return {}
    with open(os.path.join(adir, "pore_sections.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "z_m", "pore", "area_m2", "perimeter_m", "form_factor", "feret_min_m", "feret_max_m",
                    "feret_aspect_ratio", "pixels", "touches_wall"])
        for s, d in data.items():
            for r in d["rows"]:
                for k, p in enumerate(r["pores"], start=1):
                    w.writerow([s, "%.6g" % r["z"], k, "%.6g" % p["area"], "%.6g" % p["perimeter"], "%.4f" % p["form_factor"],
                                "%.6g" % p["feret_min"], "%.6g" % p["feret_max"], "%.4f" % p["aspect_ratio"],
                                p["pixels"], p["touches_wall"]])
    with open(os.path.join(adir, "pore_sections_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "z_m", "pores", "section_porosity", "mean_area_m2", "median_area_m2", "mean_perimeter_m",
                    "mean_form_factor", "mean_feret_aspect_ratio", "pixel_m", "min_pixels"])
        for s, d in data.items():
            for r in d["rows"]:
                a = np.array([p["area"] for p in r["pores"]])
                f_ = lambda key: np.mean([p[key] for p in r["pores"]]) if r["pores"] else float("nan")  # noqa: E731
                w.writerow([s, "%.6g" % r["z"], len(r["pores"]), "%.4f" % r["porosity"],
                            "%.6g" % (a.mean() if len(a) else float("nan")), "%.6g" % (np.median(a) if len(a) else float("nan")),
                            "%.6g" % f_("perimeter"), "%.4f" % f_("form_factor"), "%.4f" % f_("aspect_ratio"), pixel, min_pixels])
    with open(os.path.join(adir, "section_volume_check.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shape", "grains", "worst_relative_error_per_grain", "raster_solid_volume_over_grain_volume"])
        for s, v in summary.items():
            w.writerow([s, v["grains"], "%.3e" % v["worst_grain"], "%.5f" % v["raster_ratio"]])

    # Figs. 17-20: a section image per shape, pores per height, distributions
    shp = list(data)
    fig, axes = plt.subplots(2, max(3, len(shp) + 1), figsize=(4.2 * max(3, len(shp) + 1), 8))
    rng = np.random.default_rng(1)
    for k, s in enumerate(shp):
        rows = data[s]["rows"]
        r = min(rows, key=lambda q: abs(q["z"] - (image_height if image_height else 0.5 * data[s]["ztop"])))
        colours = rng.uniform(0.3, 1.0, (r["labels"].max() + 1, 3))
        colours[0] = 1.0  # micro-pores left out
        img = colours[r["labels"]]
        img[r["solid"]] = 0.35
        img[~r["domain"]] = 1.0
        ax = axes[0, k]
        ext = [-1e3 * R_CYLINDER, 1e3 * R_CYLINDER] * 2
        ax.imshow(np.transpose(img, (1, 0, 2)), origin="lower", extent=ext, interpolation="nearest")
        ax.set_title("%s: section z = %.1f mm, %d pores\n(grey: grains; pixel %.2g mm)" % (s, 1e3 * r["z"], len(r["pores"]), 1e3 * pixel), fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
    ax = axes[0, len(shp)]
    for s in shp:
        ax.plot([len(r["pores"]) for r in data[s]["rows"]], [1e3 * r["z"] for r in data[s]["rows"]], "o-", label=s)
    ax.set_xlabel("connected pores per section (cf. Fig. 19a)")
    ax.set_ylabel("z [mm]")
    ax.grid(alpha=0.3)
    ax.legend()
    for ax in axes[0, len(shp) + 1:]:
        ax.axis("off")
    ref = np.mean([p["area"] for r in data[shp[0]]["rows"] for p in r["pores"]])  # normalised by the first shape's mean (Fig. 20)
    for s in shp:
        allp = [p for r in data[s]["rows"] for p in r["pores"]]
        a = np.sort([p["area"] for p in allp]) / ref
        axes[1, 0].plot(a, 100.0 * np.cumsum(a) / np.sum(a), label=s)
        axes[1, 1].hist([p["form_factor"] for p in allp], bins=np.linspace(0, 1, 21), histtype="step", density=True, label=s)
        axes[1, 2].hist([p["aspect_ratio"] for p in allp], bins=np.linspace(0, 1, 21), histtype="step", density=True, label=s)
    axes[1, 0].set_xscale("log")
    axes[1, 0].set_xlabel("pore area / mean pore area of %s" % shp[0])
    axes[1, 0].set_ylabel("cumulative share of the pore area [%] (cf. Fig. 20)")
    axes[1, 1].set_xlabel("form factor 4 pi A / P^2")
    axes[1, 2].set_xlabel("Feret aspect ratio (min / max)")
    for ax in axes[1, :3]:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    for ax in axes[1, 3:]:
        ax.axis("off")
    fig.suptitle("Connected pores in horizontal sections of the consolidated skeleton (cf. paper Figs. 17-20)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "pore_sections.png"), dpi=110)
    plt.close(fig)
    return summary


def print_summary(summary, adir):
    for s, v in summary.items():
        print("%-11s pore sections: %s pores per section (mean section porosity %.3f); section areas integrated "
              "over height = grain volume to %.1e (worst of %d grains), raster solid volume / grain volume %.4f"
              % (s, "/".join(str(n) for n in v["pores"]), v["porosity"], v["worst_grain"], v["grains"], v["raster_ratio"]))
    if summary:
        print("pore sections: %s/pore_sections.csv, pore_sections_summary.csv, pore_sections.png, section_volume_check.csv" % adir)


def add_arguments(ap):
    """The pore-section options, for this module's command line and suffusion_analysis.py's."""
    ap.add_argument("--sections", type=int, default=8, help="pore sections: evenly spaced over the skeleton (8)")
    ap.add_argument("--heights", type=float, nargs="+", default=None, help="pore sections at these heights [m] (instead of --sections)")
    ap.add_argument("--pixel", type=float, default=6e-4, help="pore sections: pixel [m], the smallest fine (6e-4)")
    ap.add_argument("--min-pixels", type=int, default=2, help="pore sections: smallest pore kept [pixels] (2)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--shapes", nargs="+", default=["sphere", "polyhedron"])
    add_arguments(ap)
    a = ap.parse_args()
    shapes = [s for s in a.shapes if os.path.isdir(os.path.join(a.outdir, s, "results"))]
    adir = os.path.join(a.outdir, "analysis")
    os.makedirs(adir, exist_ok=True)
    print_summary(analyse(a.outdir, shapes, adir, a.sections, a.heights, a.pixel, a.min_pixels), adir)


if __name__ == "__main__":
    main()
