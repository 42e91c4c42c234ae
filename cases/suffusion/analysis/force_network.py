"""Force network of a cases/suffusion run (seed paper sections 4.4 and 4.6): strong and weak
contacts (Tables 4-5), ParaView tubes, contact anisotropy (eqs. 22-24, Figs. 25-26).

Input per shape (OUTDIR/<shape>/results/): contacts_stage2.txt with skeleton.dump (the
consolidated skeleton, end of stage 2) and the stage-3 snapshots contacts_<step>.txt with
particles_<step>.dump (every NCONTACTS steps and at the end; dem/stage3.lmp). Contact rows are
those of compute pair/idem/local (docs/compute_pair_idem_local.md): contact point, normal and
tangential force on the first atom, the two atom ids, contact type.

Frozen skeleton (FREEZE 1, the mini scale): stage 3 does not search coarse-coarse pairs, so its
snapshots hold the fines' contacts only. The coarse grains do not move, so their contacts are
those of the end of stage 2; the stage-3 network here is that plus the snapshot's own contacts
("coarse-coarse from stage 2" in the CSV), whenever a snapshot has no coarse-coarse contact.

Run by suffusion_analysis.py (function analyse); alone:
    /usr/bin/python3 force_network.py OUTDIR [--shapes sphere polyhedron] [--primary-fraction F]
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from suffusion_io import read_dump, read_vars, stage3_snapshots  # noqa: E402

# column 12 of compute pair/idem/local (the paper's Fig. 5c for polyhedra)
CONTACT_TYPES = {0: "sphere-sphere", 1: "vertex-vertex", 2: "vertex-edge", 3: "vertex-face",
                 4: "edge-edge", 5: "edge-face", 6: "face-face"}
PAIRS = {0: "coarse-coarse", 1: "coarse-fine", 2: "fine-fine"}
QUANTITIES = [("c", "contact number N_c"), ("n", "normal force F_n"), ("t", "tangential force F_t")]
# planes of eqs. 22-24: (name, first axis, second axis); phi is measured from the second axis
# (the z axis in the vertical planes, as in the paper; the x axis in the horizontal plane)
PLANES = [("xz", 0, 2), ("yz", 1, 2), ("xy", 1, 0)]


# ---- network ---------------------------------------------------------------------------------
def load_network(contacts_path, grains):
    """Contacts of one snapshot with the grain centres and types of `grains` (a read_dump dict of
    the same step): dict of arrays (one row per contact)."""
    c = read_dump(contacts_path)
    n = len(c["c_contacts[1]"])
    col = lambda k: c["c_contacts[%d]" % k]  # noqa: E731
    index = {int(i): k for k, i in enumerate(grains["id"])}
    id1, id2 = col(10).astype(int), col(11).astype(int)
    missing = [i for i in np.concatenate([id1, id2]) if int(i) not in index]
    if missing:
        raise ValueError("%s: atom ids %s not in the particle dump of step %d" % (contacts_path, missing[:5], grains["_step"]))
    k1 = np.array([index[int(i)] for i in id1], dtype=int)
    k2 = np.array([index[int(i)] for i in id2], dtype=int)
    centres = np.column_stack([grains["x"], grains["y"], grains["z"]])
    fine = grains["type"] == 2
    fn = np.column_stack([col(4), col(5), col(6)]).reshape(n, 3)
    ft = np.column_stack([col(7), col(8), col(9)]).reshape(n, 3)
    return dict(step=c["_step"], point=np.column_stack([col(1), col(2), col(3)]).reshape(n, 3),
                fn=fn, ft=ft, fn_mag=np.linalg.norm(fn, axis=1), ft_mag=np.linalg.norm(ft, axis=1),
                id1=id1, id2=id2, ctype=col(12).astype(int),
                c1=centres[k1].reshape(n, 3), c2=centres[k2].reshape(n, 3),
                pair=(fine[k1].astype(int) + fine[k2].astype(int)) if n else np.zeros(0, dtype=int))


def subset(net, mask):
    return {k: (v[mask] if isinstance(v, np.ndarray) else v) for k, v in net.items()}


def merge(a, b):
    return {k: (np.concatenate([a[k], b[k]]) if isinstance(a[k], np.ndarray) else b[k]) for k in a}


# ---- strong and weak contacts (Radjai et al. 1998; paper Tables 4-5) ---------------------------
def strong_weak(fn, threshold):
    """Strong contacts carry a normal force above `threshold` (the mean normal force of the
    network): (count, share of contacts %, share of the summed normal force %, mean strong, mean weak)."""
    strong = fn > threshold
    n, total = len(fn), float(np.sum(fn))
    return (int(np.sum(strong)), 100.0 * np.sum(strong) / n if n else float("nan"),
            100.0 * np.sum(fn[strong]) / total if total > 0 else float("nan"),
            float(np.mean(fn[strong])) if strong.any() else float("nan"),
            float(np.mean(fn[~strong])) if (~strong).any() else float("nan"))


def strong_weak_rows(shape, label, t, net, cc_source):
    """Rows of force_network.csv for one snapshot: the whole network and each pair kind and
    contact type. strong_*: threshold = mean normal force of the whole network (the paper's
    strong chains); own_*: threshold = the group's own mean (strong and weak within the group)."""
    fn = net["fn_mag"]
    mean_all = float(np.mean(fn)) if len(fn) else float("nan")
    groups = [("all", "all", np.ones(len(fn), dtype=bool))]
    groups += [(PAIRS[p], "all", net["pair"] == p) for p in PAIRS if np.any(net["pair"] == p)]
    groups += [("all", CONTACT_TYPES.get(ct, str(ct)), net["ctype"] == ct) for ct in sorted(set(net["ctype"].tolist()))]
    rows = []
    for pair, ctype, m in groups:
        f = fn[m]
        ns, share, load, ms, mw = strong_weak(f, mean_all)
        own = strong_weak(f, float(np.mean(f))) if len(f) else (0,) + (float("nan"),) * 4
        rows.append([shape, label, "%.6g" % t, cc_source, pair, ctype, int(np.sum(m)),
                     "%.4f" % (100.0 * np.sum(m) / max(len(fn), 1)),
                     "%.6g" % (float(np.mean(f)) if len(f) else float("nan")),
                     "%.6g" % (float(np.mean(net["ft_mag"][m])) if len(f) else float("nan")),
                     "%.6g" % mean_all, ns, "%.3f" % share, "%.3f" % load, "%.6g" % ms, "%.6g" % mw,
                     "%.3f" % own[1], "%.3f" % own[2]])
    return rows


STRONG_WEAK_HEADER = ["shape", "snapshot", "t", "coarse_coarse_contacts", "pair", "contact_type", "contacts",
                      "percent_of_contacts", "mean_normal_force_N", "mean_tangential_force_N",
                      "network_mean_normal_force_N", "strong_contacts", "strong_percent_of_contacts",
                      "strong_percent_of_normal_load", "mean_strong_normal_force_N", "mean_weak_normal_force_N",
                      "own_mean_strong_percent_of_contacts", "own_mean_strong_percent_of_normal_load"]


# ---- ParaView export -------------------------------------------------------------------------
def write_vtk(net, path, title):
    """Legacy VTK polydata: per contact the two segments grain centre -> contact point -> other
    grain centre, with the normal-force magnitude as cell and point data (ParaView's Tube filter
    varies the radius by a point scalar), tangential force, contact type, pair kind, strong flag."""
    n = len(net["fn_mag"])
    mean = float(np.mean(net["fn_mag"])) if n else 0.0
    pts = np.empty((3 * n, 3))
    pts[0::3], pts[1::3], pts[2::3] = net["c1"], net["point"], net["c2"]
    cell = {"normal_force": net["fn_mag"], "tangential_force": net["ft_mag"],
            "contact_type": net["ctype"], "pair": net["pair"], "strong": (net["fn_mag"] > mean).astype(int),
            "id1": net["id1"], "id2": net["id2"]}
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\n%s\nASCII\nDATASET POLYDATA\n" % title)
        f.write("POINTS %d double\n" % (3 * n))
        np.savetxt(f, pts, fmt="%.10g")
        f.write("LINES %d %d\n" % (2 * n, 6 * n))
        seg = np.array([[2, 3 * k + j, 3 * k + j + 1] for k in range(n) for j in (0, 1)], dtype=int).reshape(-1, 3)
        np.savetxt(f, seg, fmt="%d")
        f.write("CELL_DATA %d\n" % (2 * n))
        for name, v in cell.items():
            kind, fmt = ("int", "%d") if v.dtype.kind in "iu" else ("double", "%.10g")
            f.write("SCALARS %s %s 1\nLOOKUP_TABLE default\n" % (name, kind))
            np.savetxt(f, np.repeat(v, 2), fmt=fmt)
        f.write("POINT_DATA %d\nSCALARS normal_force double 1\nLOOKUP_TABLE default\n" % (3 * n))
        np.savetxt(f, np.repeat(net["fn_mag"], 3), fmt="%.10g")


# ---- contact anisotropy (eqs. 22-24) ---------------------------------------------------------
def plane_anisotropy(directions, weights, plane):
    """alpha and beta [rad] of eqs. 22-24 in a plane: phi is the angle of each direction's
    projection on the plane, measured from the plane's second axis (the z axis in the vertical
    planes, as in the paper); E(phi) is the distribution of the weights over phi, normalised to
    integral 1 (the integrals of eqs. 23-24 are then weighted means of sin 2 phi and cos 2 phi).
    A direction and its opposite give the same 2 phi, so a contact counts once."""
    _, i, j = plane
    a, b = directions[:, i], directions[:, j]
    keep = (np.hypot(a, b) > 1e-12) & (weights > 0)
    if not keep.any():
        return float("nan"), float("nan")
    phi = np.arctan2(a[keep], b[keep])
    w = weights[keep] / np.sum(weights[keep])
    s, c = float(np.sum(w * np.sin(2 * phi))), float(np.sum(w * np.cos(2 * phi)))  # eq. 23-24 integrals
    return 2.0 * np.hypot(s, c), 0.5 * np.arctan2(s, c)  # eq. 23, eq. 24 (arctan in its quadrant)


def fabric_tensor(directions, weights):
    """Second-order tensor sum w d d^T / sum w (the fabric tensor for w = 1, the normal- and
    tangential-force tensors for w = |F_n|, |F_t|); trace 1."""
    w = weights / np.sum(weights)
    return np.einsum("k,ki,kj->ij", w, directions, directions)


def anisotropy_3d(T):
    """3D counterpart: E(n) = (1 + a_ij n_i n_j)/(4 pi) gives a_ij = 15/2 (T - I/3) (Ouadfel and
    Rothenburg 2001); a = sqrt(3/2 a_ij a_ij); angle of the major principal axis from z [rad]."""
    a = 7.5 * (T - np.eye(3) / 3.0)
    lam, vec = np.linalg.eigh(T)
    return float(np.sqrt(1.5 * np.sum(a * a))), float(np.arccos(min(1.0, abs(vec[2, -1]))))


def directions_and_weights(net):
    """{quantity: (unit directions, weights)}: N_c and F_n along the normal force (the contact
    normal; the branch vector if the normal force is zero), F_t along the tangential force."""
    nrm = net["fn"].copy()
    zero = net["fn_mag"] <= 0
    nrm[zero] = (net["c2"] - net["c1"])[zero]
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1), 1e-300)[:, None]
    tan = net["ft"] / np.maximum(net["ft_mag"], 1e-300)[:, None]
    return {"c": (nrm, np.ones(len(nrm))), "n": (nrm, net["fn_mag"]), "t": (tan, net["ft_mag"])}


def anisotropy_rows(shape, t, network, net):
    rows = []
    for q, (d, w) in directions_and_weights(net).items():
        if not len(w) or np.sum(w) <= 0:
            continue
        T = fabric_tensor(d, w)
        a3, ang3 = anisotropy_3d(T)
        for plane in PLANES:
            alpha, beta = plane_anisotropy(d, w, plane)
            rows.append([shape, "%.6g" % t, network, q, plane[0], len(w), "%.5f" % alpha, "%.3f" % np.degrees(beta),
                         "%.5f" % a3, "%.3f" % np.degrees(ang3)] + ["%.6f" % T[i, j] for i, j in
                                                                   ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))])
    return rows


ANISOTROPY_HEADER = ["shape", "t", "network", "quantity", "plane", "contacts", "alpha", "beta_deg",
                     "a_3d", "major_axis_from_z_deg", "Txx", "Tyy", "Tzz", "Txy", "Txz", "Tyz"]


# ---- driver ----------------------------------------------------------------------------------
def snapshots(res):
    """[(label, t, network, coarse-coarse source)] for one shape: the end of stage 2 (t = 0) and
    the stage-3 snapshots (frozen skeleton: the stage-2 coarse-coarse contacts added)."""
    skel = read_dump(os.path.join(res, "skeleton.dump"))
    s2 = load_network(os.path.join(res, "contacts_stage2.txt"), skel)
    out = [("end of stage 2", 0.0, s2, "own")]
    cc2 = subset(s2, s2["pair"] == 0)
    for t, cpath, ppath in stage3_snapshots(res):
        net = load_network(cpath, read_dump(ppath))
        if np.any(net["pair"] == 0):
            out.append(("stage 3", t, net, "own"))
        else:  # frozen skeleton: its contacts are those of the end of stage 2
            out.append(("stage 3", t, merge(cc2, net), "from stage 2"))
    return out


def rose(ax, d, w, plane, style, label, nbins=36):
    """Polar histogram of E(phi) (both phi and phi + pi) with the eq. 22 curve."""
    _, i, j = plane
    keep = (np.hypot(d[:, i], d[:, j]) > 1e-12) & (w > 0)
    phi = np.arctan2(d[keep, i], d[keep, j])
    phi = np.mod(np.concatenate([phi, phi + np.pi]), 2 * np.pi)
    ww = np.concatenate([w[keep], w[keep]])
    h, edges = np.histogram(phi, bins=nbins, range=(0, 2 * np.pi), weights=ww)
    h = h / (np.sum(h) * (edges[1] - edges[0]))  # density: integral over 2 pi = 1
    alpha, beta = plane_anisotropy(d, w, plane)
    if style == "pre":
        ax.bar(edges[:-1], h, width=edges[1] - edges[0], align="edge", alpha=0.35, color="C0", edgecolor="C0",
               lw=0.5, label="%s (alpha %.2f)" % (label, alpha))
    else:
        ax.bar(edges[:-1], h, width=edges[1] - edges[0], align="edge", fill=False, edgecolor="C3", lw=0.8,
               label="%s (alpha %.2f)" % (label, alpha))
    p = np.linspace(0, 2 * np.pi, 181)
    ax.plot(p, (1 + alpha * np.cos(2 * (p - beta))) / (2 * np.pi), color="C0" if style == "pre" else "C3", lw=1.2)


def analyse(outdir, shapes, zones, adir):
    """Writes force_network.csv, anisotropy.csv/.png, rose diagrams and force_network_*.vtk into
    adir. zones: {shape: (z_low, z_high)} of the clogging zone (the paper's anisotropy region).
    Returns {shape: summary dict} for the screen."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sw_rows, an_rows, nets, summary = [], [], {}, {}
    for s in shapes:
        res = os.path.join(outdir, s, "results")
        if not os.path.exists(os.path.join(res, "contacts_stage2.txt")):
            print("force_network: %s: no contacts_stage2.txt in %s: skipped" % (s, res))
            continue
        snaps = snapshots(res)
        nets[s] = snaps
        z_low, z_high = zones[s]
        for label, t, net, src in snaps:
            sw_rows += strong_weak_rows(s, label, t, net, src)
            inzone = (net["point"][:, 2] >= z_low) & (net["point"][:, 2] <= z_high)
            an_rows += anisotropy_rows(s, t, "clogging zone, all contacts", subset(net, inzone))
            fines = inzone & (net["pair"] > 0)
            if fines.any():
                an_rows += anisotropy_rows(s, t, "clogging zone, contacts of fines", subset(net, fines))
        for tag, (label, t, net, _) in (("stage2", snaps[0]), ("end", snaps[-1])):
            write_vtk(net, os.path.join(adir, "force_network_%s_%s.vtk" % (s, tag)),
                      "iDEM suffusion %s force network, %s t = %g s" % (s, label, t))
        _, _, n2, _ = snaps[0]
        summary[s] = dict(stage2=strong_weak(n2["fn_mag"], np.mean(n2["fn_mag"])), n2=len(n2["fn_mag"]),
                          end=snaps[-1])
    if not nets:
        return {}
    with open(os.path.join(adir, "force_network.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(STRONG_WEAK_HEADER)
        w.writerows(sw_rows)
    with open(os.path.join(adir, "anisotropy.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(ANISOTROPY_HEADER)
        w.writerows(an_rows)

    # Fig. 26: alpha and beta against time, x-z plane
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5))
    for k, s in enumerate(nets):
        for network, ls in (("clogging zone, all contacts", "-"), ("clogging zone, contacts of fines", "--")):
            for col, (q, qname) in enumerate(QUANTITIES):
                r = [x for x in an_rows if x[0] == s and x[2] == network and x[3] == q and x[4] == "xz"]
                if not r:
                    continue
                t = [float(x[1]) for x in r]
                axes[0, col].plot(t, [float(x[6]) for x in r], ls, marker="o", ms=3, color="C%d" % k,
                                  label="%s, %s" % (s, network.split(", ")[1]))
                axes[1, col].plot(t, [float(x[7]) for x in r], ls, marker="o", ms=3, color="C%d" % k)
    for col, (q, qname) in enumerate(QUANTITIES):
        axes[0, col].set_title("%s (x-z plane)" % qname, fontsize=10)
        axes[0, col].set_ylabel("alpha_%s (eq. 23)" % q)
        axes[1, col].set_ylabel("beta_%s [deg from z] (eq. 24)" % q)
        for r in (0, 1):
            axes[r, col].set_xlabel("t since the start of stage 3 [s] (0: end of stage 2)")
            axes[r, col].grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Contact anisotropy in the primary clogging zone (cf. paper Fig. 26)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(adir, "anisotropy.png"), dpi=110)
    plt.close(fig)

    # Fig. 25: rose diagrams before (end of stage 2) and after (last snapshot), clogging zone
    for pname, plane in (("vertical_xz", PLANES[0]), ("horizontal_xy", PLANES[2])):
        fig, axes = plt.subplots(len(nets), 3, figsize=(11, 3.8 * len(nets)), subplot_kw=dict(projection="polar"),
                                 squeeze=False)
        for r, s in enumerate(nets):
            z_low, z_high = zones[s]
            for style, (label, t, net, _) in (("pre", nets[s][0]), ("post", nets[s][-1])):
                inzone = (net["point"][:, 2] >= z_low) & (net["point"][:, 2] <= z_high)
                dw = directions_and_weights(subset(net, inzone))
                for col, (q, qname) in enumerate(QUANTITIES):
                    rose(axes[r, col], dw[q][0], dw[q][1], plane, style, "t = %.2g s" % t)
            for col, (q, qname) in enumerate(QUANTITIES):
                ax = axes[r, col]
                if plane[0] == "xz":
                    ax.set_theta_zero_location("N")  # phi from the z axis (up), x to the right
                    ax.set_theta_direction(-1)
                ax.set_title("%s: %s" % (s, qname), fontsize=9)
                ax.set_yticklabels([])
                ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(-0.15, -0.2))
        fig.suptitle("Rose diagrams of E(phi), %s plane, clogging zone; filled: end of stage 2, "
                     "outline: end of stage 3; curves: eq. 22 (cf. paper Fig. 25)" % pname.split("_")[1], fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(adir, "rose_%s.png" % pname), dpi=110)
        plt.close(fig)
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--shapes", nargs="+", default=["sphere", "polyhedron"])
    ap.add_argument("--primary-fraction", type=float, default=0.5)
    a = ap.parse_args()
    shapes = [s for s in a.shapes if os.path.isdir(os.path.join(a.outdir, s, "results"))]
    zones = {}
    for s in shapes:
        ztop = read_vars(os.path.join(a.outdir, s, "results", "stage2.vars"))["zPlate"]
        zones[s] = ((1 - a.primary_fraction) * ztop, ztop)
    adir = os.path.join(a.outdir, "analysis")
    os.makedirs(adir, exist_ok=True)
    print_summary(analyse(a.outdir, shapes, zones, adir), adir)


def print_summary(summary, adir):
    for s, v in summary.items():
        n, share, load, ms, mw = v["stage2"]
        print("%-11s force network, end of stage 2: %d contacts, strong %.1f %% of them carry %.1f %% of the "
              "normal load (mean strong %.3g N, weak %.3g N)" % (s, v["n2"], share, load, ms, mw))
    if summary:
        print("force network: %s/force_network.csv, anisotropy.csv/.png, rose_*.png, force_network_*.vtk" % adir)


if __name__ == "__main__":
    main()
