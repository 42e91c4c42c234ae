#!/usr/bin/python3
"""Validation of iDEM's polyhedral particles (issue 3): runs the LIGGGHTS scripts in in/,
analyses them against independent expectations, writes CSV + PNG into results/ and prints
"N passed, M failed". Called by run.sh; see README.md."""
import csv, math, os, re, subprocess, sys, time
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
IN = os.path.join(HERE, "in")
RES = os.environ.get("POLY_RESULTS", os.path.join(HERE, "results"))
EXE = os.environ["LIGGGHTS_EXE"]
WORK = os.environ["POLY_WORKDIR"]
QUICK = "--quick" in sys.argv
G = 9.81
os.makedirs(RES, exist_ok=True)
os.makedirs(WORK, exist_ok=True)

passed = failed = 0
checks = []


def check(test, name, value, limit, ok):
    global passed, failed
    checks.append((test, name, value, limit, "pass" if ok else "FAIL"))
    print(("ok   " if ok else "FAIL ") + f"{test}: {name}: {value} (expect {limit})", flush=True)
    if ok:
        passed += 1
    else:
        failed += 1


def lmp(script, out, **var):
    """Run one LIGGGHTS script; returns (screen text, wall seconds)."""
    cmd = [EXE, "-in", os.path.join(IN, script), "-log", "none"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    t0 = time.time()
    with open(os.path.join(WORK, out + ".screen"), "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=WORK)
    wall = time.time() - t0
    text = open(os.path.join(WORK, out + ".screen")).read()
    if rc != 0 or "ERROR" in text:
        print(f"run {out} failed (rc {rc}):\n" + "\n".join(text.splitlines()[-8:]))
        return None, wall
    return text, wall


def write_csv(name, header, rows):
    with open(os.path.join(RES, name), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def vtk_points(path):
    lines = open(path).read().split("\n")
    for i, l in enumerate(lines):
        if l.startswith("POINTS"):
            n = int(l.split()[1])
            vals = " ".join(lines[i + 1:i + 1 + n]).split()
            return np.array(vals[:3 * n], float).reshape(n, 3)
    return np.zeros((0, 3))


# ------------------------------------------------------------------------------------------
# Test 1: elastic drops of a cube on a plane
# ------------------------------------------------------------------------------------------
def test_drops():
    a = 0.01                                   # cube side [m]
    L = a * (6.0 / math.pi) ** (1.0 / 3.0)     # equivalent diameter
    gap = 0.005                                # lowest point 5 mm above the plane
    # (name, orientation, spin about x [rad/s]): the edge case turns ~45 deg while falling
    tfall = math.sqrt(2 * gap / G)
    cases = [("face", "aligned", 0.0), ("edge", "aligned", (math.pi / 4) / tfall),
             ("vertex", "random", 0.0)]
    dets = ["fast"] if QUICK else ["fast", "exact"]
    mus = [0.0] if QUICK else [0.0, 0.5]
    tend = 0.08 if QUICK else 0.16           # one bounce (quick) or two (full)
    rows = []
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    for name, orient, wx in cases:
        # start height: lowest point `gap` above the plane (face: a/2; edge: a/sqrt2 after the
        # turn, start with the face-down half side; vertex: generic, up to a*sqrt3/2)
        low = {"face": a / 2, "edge": a / 2, "vertex": a * math.sqrt(3) / 2}[name]
        zc = gap + low
        for det in dets:
            for mu in mus:
                tag = f"drop_{name}_{det}_mu{mu}"
                text, wall = lmp("in.drop", tag, ORIENT=orient, WX=wx, SEED=15485863, L=L,
                                 ZC=zc, E=1.0, MU=mu, DET=det, DT=2e-6, TEND=tend, OUT=tag)
                if text is None:
                    check("1 drop", f"{tag} runs", "error", "runs", False)
                    continue
                m = float(re.search(r"MASS (\S+)", text).group(1))
                d = np.loadtxt(os.path.join(WORK, tag + ".energy"), skiprows=1)
                pts = vtk_points(os.path.join(WORK, tag + "_0.vtk"))
                zmin = pts[:, 2].min()
                nlow = int((pts[:, 2] < zmin + 1e-6 * a).sum())
                E = d[:, 1] + d[:, 2] + m * G * d[:, 3]
                E0 = m * G * zc + 0.5 * (m * a * a / 6.0) * wx * wx
                free = d[:, 5] == 0.0
                incontact = ~free
                nimp = int(((incontact[1:]) & (~incontact[:-1])).sum())
                drift = (E[free][-1] - E0) / E0
                maxdev = np.abs(E[free] - E0).max() / E0
                # stricter normalisation: energy above the face-down rest state
                Eav = E0 - m * G * a / 2
                drift_av = (E[free][-1] - E0) / Eav
                per_imp = drift / max(nimp, 1)
                rows.append([name, det, mu, nlow, nimp, E0, E[free][-1], drift, maxdev, drift_av,
                             per_imp, d[:, 2].max()])
                if mu == 0.0:
                    check("1 drop", f"{name}-first {det} e=1 mu=0: total energy drift "
                          f"(after {nimp} impacts)", f"{drift:+.3%}", "|drift| < 1%",
                          abs(drift) < 0.01)
                else:
                    check("1 drop", f"{name}-first {det} e=1 mu={mu}: no energy gain",
                          f"{drift:+.3%}", "drift < +1%", drift < 0.01)
                if det == dets[0] and mu == 0.0:
                    axs[0].plot(d[:, 0], (E - E0) / E0 * 100, label=f"{name}-first")
                if det == dets[-1] and mu == mus[-1]:
                    axs[1].plot(d[:, 0], (E - E0) / E0 * 100, label=f"{name}-first {det} mu={mu}")
        # the set-up itself: face-first has 4 lowest vertices, edge-first 2 (after the turn,
        # not checked here: at t = 0 it is face down), vertex-first 1
        exp = {"face": 4, "edge": 4, "vertex": 1}[name]
        check("1 drop", f"{name}-first set-up: number of lowest vertices at t=0", nlow, exp,
              nlow == exp)
    for ax, title in zip(axs, [f"{dets[0]}, e=1, mu=0", f"{dets[-1]}, e=1, mu={mus[-1]}"]):
        ax.set_xlabel("t [s]")
        ax.set_ylabel("(E - E0)/E0 [%]  (E = KE_trans + KE_rot + m g z)")
        ax.set_title(title)
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "drop_energy.png"), dpi=110)
    plt.close(fig)
    write_csv("drop_energy.csv", ["case", "detection", "mu", "lowest_vertices_t0", "impacts",
                                  "E0_J", "E_end_J", "drift", "max_dev_in_flight",
                                  "drift_vs_energy_above_rest", "drift_per_impact",
                                  "max_rot_KE_J"], rows)
    return rows


# ------------------------------------------------------------------------------------------
# Test 2: box on an incline (tilted gravity)
# ------------------------------------------------------------------------------------------
def test_incline():
    mu = 0.3
    thc = math.degrees(math.atan(mu))
    angles = [0.0, 10.0, 15.0, 20.0, 25.0, 30.0] if not QUICK else [0.0, 10.0, 25.0]
    tend, tset = 0.3, 0.05
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for th in angles:
        tag = f"incline_{th:g}"
        text, wall = lmp("in.incline", tag, TH=th, MU=mu, E=0.1, DT=2e-6, TEND=tend,
                         NPRINT=25, OUT=tag)
        if text is None:
            check("2 incline", f"{tag} runs", "error", "runs", False)
            continue
        d = np.loadtxt(os.path.join(WORK, tag + ".motion"), skiprows=1)
        t, x, vx, fz = d[:, 0], d[:, 1], d[:, 2], d[:, 6]
        s = t >= tset
        a_fit = np.polyfit(t[s], vx[s], 1)[0]
        r = math.radians(th)
        a_exp = max(0.0, G * (math.sin(r) - mu * math.cos(r)))
        dx = x[s][-1] - x[s][0]
        vz_std = d[s, 4].std()
        fz_rel = fz[s].std() / abs(fz[s].mean())
        rows.append([th, mu, a_exp, a_fit, dx, vz_std, fz_rel])
        ax.plot(t, vx, label=f"{th:g} deg")
        if th < thc:
            # at rest: displacement after the transient below 0.1 % of the box length, and the
            # fitted acceleration below 1 % of the driving component g sin(theta)
            ok = abs(dx) < 2e-5 and abs(a_fit) <= 0.01 * G * math.sin(r) + 1e-12
            check("2 incline", f"theta={th:g} < atan(mu)={thc:.2f}: at rest",
                  f"dx={dx:.2e} m, a={a_fit:.2e} m/s2", "|dx| < 2e-5 m, |a| < 1% g sin(th)", ok)
            # a box resting flat with e = 0.1 must also stop rocking/bouncing: the vertical
            # velocity after the transient below 1e-4 m/s (rms)
            check("2 incline", f"theta={th:g}: resting box is quiet (rms v_z after {tset} s)",
                  f"{vz_std:.2e} m/s (floor force rms/mean {fz_rel:.2f})", "< 1e-4 m/s",
                  vz_std < 1e-4)
        else:
            err = (a_fit - a_exp) / a_exp
            check("2 incline", f"theta={th:g}: a = g(sin - mu cos) = {a_exp:.4f}",
                  f"{a_fit:.4f} ({err:+.3%})", "within 2%", abs(err) < 0.02)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("v_x [m/s]")
    ax.set_title(f"box 20x10x5 mm on a plane, tilted gravity, mu={mu}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "incline.png"), dpi=110)
    plt.close(fig)
    write_csv("incline.csv", ["theta_deg", "mu", "a_expected", "a_measured", "dx_after_settling_m",
                              "vz_std_m_per_s", "floor_force_rel_std"], rows)
    return rows


def mc_porosity(tag, kind, rcyl, L, z_lo, z_hi, npts=200000, seed=15485863):
    """Porosity of the sub-volume r < rcyl - L, z_lo < z < z_hi by Monte-Carlo: random points
    tested against the true grains (spheres: centre distance; polyhedra: every face plane of
    the VTK written by fix vtk/polyhedron at the end of the run)."""
    from scipy.spatial import cKDTree
    import glob
    rng = np.random.default_rng(seed)
    r_in = rcyl - L
    # uniform points in the cylinder sub-volume
    rr = r_in * np.sqrt(rng.random(npts))
    ph = 2 * math.pi * rng.random(npts)
    P = np.column_stack([rr * np.cos(ph), rr * np.sin(ph), z_lo + (z_hi - z_lo) * rng.random(npts)])
    inside = np.zeros(npts, bool)
    tree = cKDTree(P)
    f = os.path.join(WORK, tag + ".final")
    lines = open(f).read().split("\n")
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    a = np.array(" ".join(lines[i + 1:]).split(), float).reshape(-1, 7)
    if kind == "sphere":
        for row in a:
            c, r = row[4:7], row[3]
            idx = tree.query_ball_point(c, r)
            if idx:
                idx = np.array(idx)
                inside[idx[np.linalg.norm(P[idx] - c, axis=1) <= r]] = True
        return 1.0 - inside.mean()
    vtk = sorted(glob.glob(os.path.join(WORK, tag + "_*.vtk")), key=lambda s: int(s.rsplit("_", 1)[1][:-4]))[-1]
    txt = open(vtk).read().split("\n")
    k = next(j for j, l in enumerate(txt) if l.startswith("POINTS"))
    npnt = int(txt[k].split()[1])
    vals = []
    j = k + 1
    while len(vals) < 3 * npnt:
        vals += txt[j].split()
        j += 1
    X = np.array(vals[:3 * npnt], float).reshape(npnt, 3)
    while not txt[j].startswith("POLYGONS"):
        j += 1
    nf = int(txt[j].split()[1])
    polys = [list(map(int, txt[j + 1 + q].split()[1:])) for q in range(nf)]
    j = j + 1 + nf
    while not txt[j].startswith("CELL_DATA"):
        j += 1
    # the scalar field "id" of every face
    while not (txt[j].startswith("SCALARS id") or txt[j].startswith("FIELD")):
        j += 1
    ids = None
    if txt[j].startswith("SCALARS id"):
        j += 2
        vals = []
        while len(vals) < nf:
            vals += txt[j].split()
            j += 1
        ids = np.array(vals[:nf], float).astype(int)
    else:  # FIELD FieldData n / id 1 nf int
        while not txt[j].split() or txt[j].split()[0] != "id":
            j += 1
        j += 1
        vals = []
        while len(vals) < nf:
            vals += txt[j].split()
            j += 1
        ids = np.array(vals[:nf], float).astype(int)
    faces_of = {}
    for q, pid in enumerate(ids):
        faces_of.setdefault(pid, []).append(polys[q])
    for pid, fl in faces_of.items():
        vidx = sorted(set(v for fc in fl for v in fc))
        V = X[vidx]
        c = V.mean(axis=0)
        rb = np.linalg.norm(V - c, axis=1).max()
        idx = tree.query_ball_point(c, rb)
        if not idx:
            continue
        idx = np.array(idx)
        ok = np.ones(len(idx), bool)
        for fc in fl:
            Q = X[fc]
            n = np.zeros(3)
            for m in range(len(fc)):   # Newell normal (outward for counter-clockwise loops)
                p0, p1 = Q[m], Q[(m + 1) % len(fc)]
                n += np.cross(p0, p1)
            if (c - Q[0]) @ n > 0:       # make it outward whatever the loop order
                n = -n
            ok &= (P[idx] - Q[0]) @ n <= 0
        inside[idx[ok]] = True
    return 1.0 - inside.mean()


# ------------------------------------------------------------------------------------------
# Packing helper (tests 4 and 5)
# ------------------------------------------------------------------------------------------
def pack(tag, kind, nc, ar, npart, rcyl, L, tsettle, **extra):
    """Pour and settle (in.pack); extra: in.pack's optional variables (DT, EMOD, SKIN, DET, SEED)."""
    text, wall = lmp("in.pack", tag, KIND=kind, NC=nc, AR=ar, NP=npart, RCYL=rcyl, L=L,
                     TSETTLE=tsettle, DIR=IN, OUT=tag, **extra)
    if text is None:
        return None
    f = os.path.join(WORK, tag + ".final")
    lines = open(f).read().split("\n")
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    a = np.array(" ".join(lines[i + 1:]).split(), float).reshape(-1, 7)
    mass, z, x, y = a[:, 2], a[:, 6], a[:, 4], a[:, 5]
    vol = mass / 2650.0
    # sub-volume: 1 L from the cylinder wall and the floor, 1.5 L below the highest centre
    r_in = rcyl - L
    z_lo = L
    z_hi = z.max() - 1.5 * L
    inside = (np.hypot(x, y) < r_in) & (z > z_lo) & (z < z_hi)
    vsub = math.pi * r_in ** 2 * (z_hi - z_lo)
    por = 1.0 - vol[inside].sum() / vsub
    # second estimate, whole bed: solid volume / cylinder volume up to the mean height of the
    # 10 % highest centres
    ztop = np.sort(z)[-max(1, len(z) // 10):].mean()
    por_bed = 1.0 - vol.sum() / (math.pi * rcyl ** 2 * ztop)
    ke = [float(l.split()[2]) for l in text.splitlines() if re.match(r"^\s*\d+\s+\d+\s+\S+\s+\S+\s*$", l)]
    loop = [float(m) for m in re.findall(r"Loop time of (\S+) on", text)]
    steps = [int(m) for m in re.findall(r"for (\d+) steps with", text)]
    cost = loop[0] / (steps[0] * len(z)) if steps and steps[0] else float("nan")
    por_mc = mc_porosity(tag, kind, rcyl, L, z_lo, z_hi)
    return dict(n=len(z), por=por_mc, por_centres=por, por_bed=por_bed, n_inside=int(inside.sum()), z_hi=z_hi,
                ke_end=ke[-1] if ke else float("nan"), wall=wall, cost=cost,
                mass=mass.sum())


# ------------------------------------------------------------------------------------------
# Test 4: N-corner quasi-spheres against spheres (restitution, porosity, cost)
# ------------------------------------------------------------------------------------------
def impact(tag, kind, nc, ar=1.0, npart=12, **extra):
    """NP grains thrown at the plane (in.restitution); per grain the normal restitution
    v_z,out / v_z,in, the tangential ratio v_x,out / v_x,in and the rebound angle
    atan(v_x,out / v_z,out) [degrees] (oblique throws, VX > 0). Returns a dict or None."""
    L, v0 = 0.005, 0.5
    var = dict(KIND=kind, NC=nc, AR=ar, NP=npart, L=L, V0=v0, DIR=IN, OUT=tag)
    var.update(extra)
    text, wall = lmp("in.restitution", tag, **var)
    if text is None:
        return None
    lines = open(os.path.join(WORK, tag + ".traj")).read().split("\n")
    frames = []
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: ATOMS"):
            frames.append(np.array(" ".join(lines[k + 1:k + 1 + npart]).split(), float).reshape(npart, 4))
            k += npart
        k += 1
    fr = np.array(frames)                     # (frame, atom, [id z vz vx])
    # no gravity: v_in is the initial velocity, v_out the velocity once the grain has left the
    # plane (the last frame, 10 ms after the first touch; a rotating polyhedron may touch with a
    # second corner, which is part of the impact)
    vz_in, vz_out = -fr[0, :, 2], fr[-1, :, 2]
    vx_in, vx_out = fr[0, :, 3], fr[-1, :, 3]
    res = dict(e=vz_out / vz_in, wall=wall,
               loop=float(re.search(r"Loop time of (\S+) on", text).group(1)))
    if np.all(vx_in != 0):
        res["tangential_ratio"] = vx_out / vx_in
        res["rebound_angle_deg"] = np.degrees(np.arctan2(vx_out, vz_out))
    return res


def restitution(tag, kind, nc):
    r = impact(tag, kind, nc)
    return (r["e"], r["loop"]) if r else None


NP4 = int(os.environ.get("QUASI_NP", "300"))


def test_quasispheres():
    ncs = [8, 25, 100] if QUICK else [8, 12, 25, 50, 100, 200]
    rows = []
    e_sph, _ = restitution("rest_sphere", "sphere", 25)
    check("4 quasi-spheres", "sphere-wall restitution, no gravity (requested e=0.3, tsuji, limitForce off)",
          f"{e_sph.mean():.4f}", "0.3 +- 1%", abs(e_sph.mean() - 0.3) < 0.003)
    do_pack = not QUICK
    p_sph = pack("pack4_sphere", "sphere", 25, 1.0, NP4, 0.025, 0.005, 0.15) if do_pack else None
    if do_pack and p_sph:
        rows.append(["sphere", e_sph.mean(), e_sph.std(), 0.0, p_sph["por"], p_sph["por_bed"], 0.0,
                     p_sph["cost"], 1.0, p_sph["ke_end"], p_sph["n"]])
    else:
        rows.append(["sphere", e_sph.mean(), e_sph.std(), 0.0, "", "", "", "", "", ""])
    for nc in ncs:
        es, _ = restitution(f"rest_poly{nc}", "polyhedron", nc)
        err_e = (es.mean() - e_sph.mean()) / e_sph.mean()
        row = [nc, es.mean(), es.std(), err_e]
        if do_pack:
            p = pack(f"pack4_poly{nc}", "polyhedron", nc, 1.0, NP4, 0.025, 0.005, 0.15)
            if p and p_sph:
                row += [p["por"], p["por_bed"], (p["por"] - p_sph["por"]) / p_sph["por"], p["cost"],
                        p["cost"] / p_sph["cost"], p["ke_end"], p["n"]]
        rows.append(row)
    # expectation: the error of the restitution w.r.t. spheres shrinks as N grows: the largest
    # N is closer than the smallest N
    errs = [abs(r[3]) for r in rows[1:]]
    check("4 quasi-spheres", f"restitution error w.r.t. spheres: N={ncs[-1]} smaller than N={ncs[0]}",
          f"{errs[-1]:.3f} vs {errs[0]:.3f}", "decreasing with N", errs[-1] < errs[0])
    if do_pack and p_sph and len(rows[-1]) > 4:
        perr = [abs(r[6]) for r in rows[1:] if len(r) > 4]
        check("4 quasi-spheres", f"porosity error w.r.t. spheres: N={ncs[-1]} smaller than N={ncs[0]}",
              f"{perr[-1]:.3f} vs {perr[0]:.3f}", "decreasing with N", perr[-1] < perr[0])
    write_csv("quasispheres.csv", ["corners", "restitution_mean", "restitution_std",
                                   "restitution_rel_error_vs_sphere", "porosity_subvolume_montecarlo",
                                   "porosity_bed", "porosity_rel_error_vs_sphere",
                                   "wall_s_per_particle_step_pour_and_settle", "cost_vs_sphere",
                                   "ke_end_J", "grains"], rows)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    n = [r[0] for r in rows[1:]]
    axs[0].errorbar(n, [r[1] for r in rows[1:]], yerr=[r[2] for r in rows[1:]], fmt="o-",
                    label="polyhedra (12 random orientations)")
    axs[0].axhline(e_sph.mean(), color="k", ls="--", label="spheres")
    axs[0].set_xscale("log")
    axs[0].set_xlabel("corners N")
    axs[0].set_ylabel("normal restitution v_out/v_in")
    axs[0].legend()
    if do_pack and len(rows[-1]) > 4:
        axs[1].plot(n, [r[4] for r in rows[1:]], "o-", label="polyhedra")
        axs[1].axhline(rows[0][4], color="k", ls="--", label="spheres")
        axs[1].set_xscale("log")
        axs[1].set_xlabel("corners N")
        axs[1].set_ylabel("porosity (central sub-volume)")
        axs[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "quasispheres.png"), dpi=110)
    plt.close(fig)
    return rows


# ------------------------------------------------------------------------------------------
# Test 5: porosity in the paper's 50 mm cylinder
# ------------------------------------------------------------------------------------------
def test_paper_porosity():
    paper = [("sphere", None, 0.394), ("AR0.5", 0.5, 0.367), ("AR0.75", 0.75, 0.358),
             ("AR1.0", 1.0, 0.381), ("AR1.5", 1.5, 0.345), ("AR2.0", 2.0, 0.343)]
    npart = int(os.environ.get("POROSITY_NP", "500"))
    rows = []
    for name, ar, ref in paper:
        kind = "sphere" if ar is None else "polyhedron"
        p = pack(f"pack5_{name}", kind, 25, ar or 1.0, npart, 0.025, 0.005, 0.15)
        if p is None:
            check("5 porosity", f"{name} runs", "error", "runs", False)
            continue
        rows.append([name, p["n"], p["n_inside"], p["por"], p["por_centres"], p["por_bed"], ref,
                     p["por"] - ref, p["ke_end"], p["wall"]])
        print(f"info 5 porosity: {name}: sub-volume {p['por']:.3f} (Monte-Carlo; centres "
              f"{p['por_centres']:.3f}; whole bed {p['por_bed']:.3f}), "
              f"paper {ref}", flush=True)
    write_csv("porosity_paper.csv", ["shape", "grains", "grains_in_subvolume",
                                     "porosity_subvolume_montecarlo", "porosity_subvolume_centres",
                                     "porosity_bed", "paper", "difference_mc_minus_paper", "ke_end_J",
                                     "wall_s"], rows)
    fig, ax = plt.subplots(figsize=(6, 4))
    xs = np.arange(len(rows))
    ax.bar(xs - 0.2, [r[3] for r in rows], 0.4, label="iDEM (central sub-volume, Monte-Carlo)")
    ax.bar(xs + 0.2, [r[6] for r in rows], 0.4, label="paper")
    ax.set_xticks(xs)
    ax.set_xticklabels([r[0] for r in rows])
    ax.set_ylim(0.25, 0.5)
    ax.set_ylabel("porosity")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "porosity_paper.png"), dpi=110)
    plt.close(fig)
    return rows


if __name__ == "__main__":
    t0 = time.time()
    only = os.environ.get("ONLY", "1245")
    if "1" in only:
        test_drops()
    if "2" in only:
        test_incline()
    if "4" in only:
        test_quasispheres()
    if "5" in only and not QUICK:
        test_paper_porosity()
    write_csv("checks.csv", ["test", "check", "value", "expectation", "result"], checks)
    subprocess.call(["/usr/bin/python3", os.path.join(HERE, "summary.py"), RES])
    print(f"wall time {time.time() - t0:.0f} s")
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
