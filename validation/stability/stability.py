#!/usr/bin/python3
"""Stability map of iDEM (issue 6): sweeps of the extremes, each run judged by named criteria.

Usage: stability.py [--quick] [--out DIR] [--work DIR]
Environment: LIGGGHTS_IDEM, IDEMFOAM, IDEM_RUN (default: from PATH / the source tree).
Also a library: tests/integration/stability_quick imports run_gas(), run_pair() and the readers.

Criteria of every DEM run (README.md here states them with their tolerances):
  crash      liggghts-idem exited non-zero or printed ERROR
  NaN        any non-finite position, velocity, angular momentum or energy in the dump
  energy     elastic scenes (e = 1, mu = 0, no gravity): the total kinetic energy
             (translation + rotation, plus what left through the outlet) at any dumped step above
             the start by more than TOL_ENERGY (one grain against walls) or TOL_ENERGY_MULTI (27
             grains, fine:coarse: the grain-grain contact model drifts by itself); binary
             collisions: the energy after it above that of the same collision at 0.01 T_R by more
             than TOL_ENERGY; dissipative scenes (in.load, gravity): kinetic + rotational +
             potential above the start by more than TOL_ENERGY_DISS
  tunnel     a vertex beyond a wall, or a grain inside another grain, deeper than TOL_TUNNEL x the
             deepest overlap the scene's whole kinetic energy could produce in one Hertz contact
             (grain in grain: a lower bound on the penetration, see judge_gas())
  lost       atoms gone from the domain (thermo_modify lost ignore, count(all)) other than those
             that left through the outlet
Coupled runs (settling sphere): crash, NaN, lost, and "oscillation" (the sphere moves up, or its
late slip scatters by more than 5 % of the terminal speed).
And reported (not a failure of stability): energy LOSS in an elastic scene above TOL_ENERGY
("inaccurate"), the deepest overlap / equivalent diameter, and particle conservation
inserted = present + left through the outlet (+ lost).
"""
import argparse, csv, math, os, re, shutil, subprocess, sys, time

import warnings

import numpy as np

warnings.filterwarnings("ignore", category=RuntimeWarning)

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.abspath(os.path.join(HERE, "..", ".."))
EXE = os.environ.get("LIGGGHTS_IDEM", shutil.which("liggghts-idem") or "liggghts-idem")
NU, RHO = 0.3, 2650.0
TOL_ENERGY = 1e-2        # elastic scenes: max E(t)/E0 - 1 (and 1 - E_end/E0 for "inaccurate")
TOL_ENERGY_MULTI = 1.0   # 27 grains, fine:coarse: set when the grain-grain model drifted by +30 % (finding 1, fixed; README)
TOL_ENERGY_DISS = 1e-9   # dissipative scenes (in.load): as tests/integration/fines_time_step
TOL_TUNNEL = 2.0         # depth limit = TOL_TUNNEL x energy bound on a Hertz overlap
PRIMES = [15485863, 32452843, 49979687, 67867967, 86028121, 104395301, 122949823, 141650939]


# ---------------------------------------------------------------------------------------------
def rayleigh(L, E, rho=RHO, nu=NU):
    """T_R as fix nve/polyhedron's check: pi (L/2) sqrt(rho/G) / (0.1631 nu + 0.8766)."""
    G = E / (2 * (1 + nu))
    return math.pi * 0.5 * L * math.sqrt(rho / G) / (0.1631 * nu + 0.8766)


def quat_matrix(q):
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4) = (w, x, y, z), body -> world."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z); R[..., 0, 1] = 2 * (x * y - w * z); R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z); R[..., 1, 1] = 1 - 2 * (x * x + z * z); R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y); R[..., 2, 1] = 2 * (y * z + w * x); R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


_ratio_cache = {}


def bounding_ratio(spec, work):
    """Bounding / equivalent radius of a polyhedron/shapes template (printed by the fix)."""
    if spec in _ratio_cache:
        return _ratio_cache[spec]
    d = os.path.join(work, "probe")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "scene.in"), "w") as f:
        f.write("create_atoms 1 single 0 0 0.001 units box\nset atom 1 diameter 0.002 density 2650\n")
    p = subprocess.run([EXE, "-in", os.path.join(HERE, "in", "in.box"), "-log", "none", "-var", "SHAPE1", spec,
                        "-var", "SHAPE2", spec] + _vars(E=1e7, DT=1e-6, NRUN=1, NOUT=1, BX=0.01, BY=0.01, BZ=0.01,
                        ZLO=-0.001, ZFLOOR=0.0, M=0.001, SKIN=1e-4, SCENE="scene.in", OUT="probe"),
                       cwd=d, capture_output=True, text=True, errors="replace")
    m = re.search(r"template 0 .*bounding/equivalent radius ([0-9.eE+-]+)", p.stdout)
    if not m:
        raise RuntimeError("no template ratio for %r:\n%s" % (spec, p.stdout[-2000:]))
    _ratio_cache[spec] = float(m.group(1))
    return _ratio_cache[spec]


def _vars(**kw):
    out = []
    for k, v in kw.items():
        out += ["-var", k, v if isinstance(v, str) else repr(v)]
    return out


def shape_spec(corners, ar, seed=10007):
    return "random corners %d aspectratio %g seed %d" % (corners, ar, seed)


# ---------------------------------------------------------------------------------------------
def read_dump(path):
    """Frames of the stability dump: list of (step, array n x 20), sorted by id."""
    frames = []
    with open(path) as f:
        text = f.read()
    for block in text.split("ITEM: TIMESTEP")[1:]:
        ls = block.split("\n")
        step = int(ls[1])
        n = int(ls[3])
        rows = ls[9:9 + n]
        if n:
            a = np.array([[float(x) for x in r.split()] for r in rows])
        else:
            a = np.zeros((0, 20))
        frames.append((step, a))
    return frames


def read_vtk(path):
    """Vertices and faces per particle id from a fix vtk/polyhedron file."""
    ls = open(path).read().split("\n")
    i = next(k for k, l in enumerate(ls) if l.startswith("POINTS"))
    npt = int(ls[i].split()[1])
    pts = np.array([[float(x) for x in ls[i + 1 + k].split()] for k in range(npt)])
    j = next(k for k, l in enumerate(ls) if l.startswith("POLYGONS"))
    nf = int(ls[j].split()[1])
    faces = [[int(x) for x in ls[j + 1 + k].split()[1:]] for k in range(nf)]
    c = next(k for k, l in enumerate(ls) if l.startswith("CELL_DATA"))
    s = next(k for k in range(c, len(ls)) if ls[k].startswith("SCALARS id"))
    ids = [int(float(ls[s + 2 + k])) for k in range(nf)]
    per = {}
    for fc, pid in zip(faces, ids):
        per.setdefault(pid, []).append(fc)
    out = {}
    for pid, fcs in per.items():
        used = sorted({v for fc in fcs for v in fc})
        idx = {v: k for k, v in enumerate(used)}
        out[pid] = (pts[used], [[idx[v] for v in fc] for fc in fcs])
    return out


class Body:
    """A template in the body frame: vertices, outward face planes (n, d: n.x <= d inside), inradius."""
    def __init__(self, verts_world, faces, centre, q):
        R = quat_matrix(np.asarray(q))
        self.v = (verts_world - centre) @ R          # R^T (p - x) for each row
        ns, ds = [], []
        for fc in faces:
            p0, p1, p2 = self.v[fc[0]], self.v[fc[1]], self.v[fc[2]]
            n = np.cross(p1 - p0, p2 - p0)
            n /= np.linalg.norm(n)
            d = float(np.dot(n, p0))
            if d < 0:
                n, d = -n, -d
            ns.append(n); ds.append(d)
        self.n, self.d = np.array(ns), np.array(ds)
        self.inradius = float(self.d.min())
        self.bound = float(np.linalg.norm(self.v, axis=1).max())


# ---------------------------------------------------------------------------------------------
def gas_scene(grains, box, speed, seed, work, name, aim=None):
    """Write the scene include: grains = list of (type, L_eq, ratio); positions on a lattice of
    the largest bounding diameter, random velocities of magnitude speed*(0.5..1.5), random spins
    of magnitude speed/L. aim=(point, types): those types head for the point instead."""
    rng = np.random.default_rng(seed)
    dmax = max(L * r for _, L, r in grains) * 1.02
    nx = [max(1, int(b // dmax)) for b in box]
    cells = [(i, j, k) for k in range(nx[2]) for j in range(nx[1]) for i in range(nx[0])]
    if len(cells) < len(grains):
        raise ValueError("%s: %d grains do not fit in the box" % (name, len(grains)))
    sel = rng.permutation(len(cells))[:len(grains)]
    lines, info = [], []
    for g, (t, L, r) in enumerate(grains):
        c = cells[sel[g]]
        pos = [(c[a] + 0.5) * box[a] / nx[a] for a in range(3)]
        if aim is not None and t in aim[1]:
            u = np.asarray(aim[0]) - np.asarray(pos)
            u = u / np.linalg.norm(u)
        else:
            u = rng.normal(size=3); u /= np.linalg.norm(u)
        v = speed * (0.5 + rng.random()) * u
        w = rng.normal(size=3); w *= speed / L / np.linalg.norm(w)
        lines.append("create_atoms %d single %.10g %.10g %.10g units box" % (t, *pos))
        lines.append("set atom %d diameter %.10g density %g vx %.10g vy %.10g vz %.10g omegax %.10g omegay %.10g omegaz %.10g"
                     % (g + 1, L * r, RHO, *v, *w))
        info.append(pos)
    path = os.path.join(work, name + ".scene")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def run_gas(work, name, *, corners=25, ar=1.0, frac=0.1, E=1e7, speed=1.0, n=1, phi=0.05,
            L=2e-3, fine=None, crossings=20.0, outlet=False, seed=PRIMES[0], spec1=None, tol=None, det="fast"):
    """One elastic run of in/in.box. n grains of size L (n = 1: a single grain bouncing in the
    box, wall contacts only); fine=(ratio, count): one coarse grain of size L at rest in the middle
    and `count` fines of size L/ratio shot at it. frac: DEM step / T_R of the smallest grain;
    the run lasts `crossings` box widths at `speed`. Returns knobs + criteria (finish())."""
    os.makedirs(work, exist_ok=True)
    spec = spec1 or shape_spec(corners, ar)
    r1 = bounding_ratio(spec, work)
    spec2 = shape_spec(25, 1.0, 10009)
    r2 = bounding_ratio(spec2, work)
    if fine:
        ratio, count = fine
        grains = [(2, L, r2)] + [(1, L / ratio, r1)] * count
    else:
        grains = [(1, L, r1)] * n
    Lmin = min(g[1] for g in grains)
    vol = sum(math.pi / 6 * g[1] ** 3 for g in grains)
    dmax = max(g[1] * g[2] for g in grains) * 1.02
    b = (vol / phi) ** (1 / 3)
    if fine:                                            # coarse in the middle, fines around
        b = max(b, 3 * dmax)
        box = (b, b, b)
        scene = fine_scene(grains, box, speed, seed, work, name)
    else:
        k = math.ceil(n ** (1 / 3) - 1e-9)
        b = max(b, k * dmax, 1.5 * dmax if n == 1 else 0.0)
        box = (b, b, b)
        scene = gas_scene(grains, box, speed, seed, work, name)
    tr = rayleigh(Lmin, E)
    dt = frac * tr
    T = crossings * b / speed
    nrun = max(20, int(math.ceil(T / dt)))
    nout = max(1, nrun // 3000)
    nrun = (nrun + nout - 1) // nout * nout
    margin = 0.5 * b
    skin = 0.1 * dmax
    args = dict(SHAPE1=spec, SHAPE2=spec2, E=E, DT=dt, NRUN=nrun, NOUT=nout, BX=box[0], BY=box[1], BZ=box[2],
                ZLO=0.0 if outlet else -margin, ZFLOOR=-1.0 if outlet else 0.0, M=margin, SKIN=skin,
                SCENE=os.path.basename(scene), OUT=name, DET=det, OSEED=seed)
    t0 = time.time()
    p = subprocess.run([EXE, "-in", os.path.join(HERE, "in", "in.box"), "-log", "none"] + _vars(**args),
                       cwd=work, stdout=open(os.path.join(work, name + ".log"), "w"), stderr=subprocess.STDOUT)
    wall = time.time() - t0
    rec = dict(name=name, seed=seed, scene=("fine-coarse" if fine else ("wall" if n == 1 else "gas")), corners=corners, AR=ar, E=E,
               dt_over_TR=frac, T_R=tr, dt=dt, speed=speed, n_grains=len(grains), phi=vol / (box[0] * box[1] * box[2]),
               size_ratio=fine[0] if fine else 1, steps=nrun, wall_s=round(wall, 2))
    rec.update(judge_gas(work, name, p.returncode, box, outlet, E, grains, nout, dt, tol))
    return rec


_ref_cache = {}


def run_pair(work, name, *, corners=25, ar=1.0, frac=0.1, E=1e7, speed=1.0, L=2e-3, seed=PRIMES[1], fref=0.01):
    """Two grains of one shape colliding nearly head-on (relative speed `speed`, no spin): a
    single elastic collision, deterministic. The energy criterion compares with the same collision
    at fref T_R, which isolates the time step's share (before the fix of finding 1 the contact
    model itself moved the energy, README):
        energy_growth_vs_ref = (E_end(frac) - E_end(fref)) / E0  > TOL_ENERGY: unstable."""
    os.makedirs(work, exist_ok=True)
    spec = shape_spec(corners, ar)
    r = bounding_ratio(spec, work)
    D = L * r
    b = 6 * D
    rng = np.random.default_rng(seed)
    off = rng.normal(size=2) * 0.1 * L                  # nearly head-on: every shape collides
    w1 = w2 = np.zeros(3)                               # no spin before contact: the same collision at every dt
    c = b / 2
    sc = ["create_atoms 1 single %.10g %.10g %.10g units box" % (c, c, c - 0.55 * D),
          "set atom 1 diameter %.10g density %g vz %.10g omegax %.10g omegay %.10g omegaz %.10g" % (D, RHO, 0.5 * speed, *w1),
          "create_atoms 1 single %.10g %.10g %.10g units box" % (c + off[0], c + off[1], c + 0.55 * D),
          "set atom 2 diameter %.10g density %g vz %.10g omegax %.10g omegay %.10g omegaz %.10g" % (D, RHO, -0.5 * speed, *w2)]
    sname = "pair_%d_%g_%g_%g_%d.scene" % (corners, ar, E, speed, seed)
    open(os.path.join(work, sname), "w").write("\n".join(sc) + "\n")
    def one(f, nm):
        tr = rayleigh(L, E)
        dt = f * tr
        nrun = max(20, int(math.ceil(2.0 * D / speed / dt)))
        nout = max(1, nrun // 3000)
        nrun = (nrun + nout - 1) // nout * nout
        args = dict(SHAPE1=spec, SHAPE2=spec, E=E, DT=dt, NRUN=nrun, NOUT=nout, BX=b, BY=b, BZ=b, ZLO=-0.5 * b,
                    ZFLOOR=0.0, M=0.5 * b, SKIN=0.1 * D, SCENE=sname, OUT=nm, OSEED=seed)
        t0 = time.time()
        p = subprocess.run([EXE, "-in", os.path.join(HERE, "in", "in.box"), "-log", "none"] + _vars(**args),
                           cwd=work, stdout=open(os.path.join(work, nm + ".log"), "w"), stderr=subprocess.STDOUT)
        rec = dict(name=nm, seed=seed, scene="pair", corners=corners, AR=ar, E=E, dt_over_TR=f, T_R=tr, dt=dt, speed=speed,
                   n_grains=2, phi=float("nan"), size_ratio=1, steps=nrun, wall_s=round(time.time() - t0, 2))
        rec.update(judge_gas(work, nm, p.returncode, (b, b, b), False, E, [(1, L, r)] * 2, nout, dt))
        return rec
    key = (corners, ar, E, speed, fref, seed)
    if key not in _ref_cache:
        _ref_cache[key] = one(fref, name + "_ref")
    ref = _ref_cache[key]
    rec = one(frac, name)
    rec["energy_model"] = ref["energy_end"]           # the collision's energy change at fref
    # contact happened: without it the kinetic energy of two non-spinning grains is constant
    rec["contact"] = int(ref.get("energy_dip", 0.0) > 1e-6)
    if math.isfinite(rec["energy_end"]) and math.isfinite(ref["energy_end"]) and not ref["crash"]:
        rec["energy_growth_vs_ref"] = rec["energy_end"] - ref["energy_end"]
        rec["energy_loss_vs_ref"] = -rec["energy_growth_vs_ref"]
    return finish(rec)


def fine_scene(grains, box, speed, seed, work, name):
    """Coarse grain (first) at rest in the middle of the box; fines on the cells of a lattice
    around it, each heading for the coarse grain's centre with a random offset."""
    rng = np.random.default_rng(seed)
    c = np.array(box) / 2
    Lc, rc = grains[0][1], grains[0][2]
    lines = ["create_atoms %d single %.10g %.10g %.10g units box" % (grains[0][0], *c),
             "set atom 1 diameter %.10g density %g" % (Lc * rc, RHO)]
    fines = grains[1:]
    df = fines[0][1] * fines[0][2] * 1.05
    placed = []
    g = 1
    tries = 0
    while g <= len(fines) and tries < 100000:
        tries += 1
        p = rng.random(3) * (np.array(box) - df) + df / 2
        if p[2] < c[2] + 0.6 * Lc * rc:                  # above the coarse grain: they fall past it
            continue
        if np.linalg.norm(p - c) < 0.5 * Lc * rc + df or any(np.linalg.norm(p - q) < df for q in placed):
            continue
        placed.append(p)
        t, L, r = fines[g - 1]
        target = c + rng.normal(size=3) * 0.25 * Lc
        u = target - p; u /= np.linalg.norm(u)
        v = speed * (0.5 + rng.random()) * u
        w = rng.normal(size=3); w *= speed / L / np.linalg.norm(w)
        lines.append("create_atoms %d single %.10g %.10g %.10g units box" % (t, *p))
        lines.append("set atom %d diameter %.10g density %g vx %.10g vy %.10g vz %.10g omegax %.10g omegay %.10g omegaz %.10g"
                     % (g + 1, L * r, RHO, *v, *w))
        g += 1
    if g <= len(fines):
        raise ValueError("%s: could not place the fines" % name)
    path = os.path.join(work, name + ".scene")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def energies(a):
    """Per-atom kinetic energy: 1/2 m v^2 + 1/2 omega . L (columns of the stability dump)."""
    m = a[:, 11]
    return 0.5 * m * (a[:, 5:8] ** 2).sum(axis=1) + 0.5 * (a[:, 8:11] * a[:, 17:20]).sum(axis=1)


def hertz_bound(E0, E, Lmin):
    """Deepest overlap one Hertz contact (K = 4/3 E* sqrt(R*), two of the smallest grains,
    R* = L/4, E* = E / (2 (1 - nu^2))) can reach with all of the energy E0: 2/5 K s^5/2 = E0."""
    K = 4 / 3 * E / (2 * (1 - NU * NU)) * math.sqrt(Lmin / 4)
    return (5 * E0 / (2 * K)) ** 0.4


def judge_gas(work, name, rc, box, outlet, E, grains, nout, dt, tol=None):
    log = open(os.path.join(work, name + ".log"), errors="replace").read()
    res = dict(crash=int(rc != 0 or "ERROR" in log), nan=0, energy_growth=float("nan"), energy_end=float("nan"),
               depth_wall=float("nan"), depth_pair=float("nan"), depth_limit=float("nan"), tunnel=0, inserted=0,
               present=0, left_outlet=0, lost=0, conserved=0, warned_TR=float("nan"), tol_energy=tol or TOL_ENERGY)
    m = re.search(r"time step (\S+) s is (\d+) % of the Rayleigh time (\S+) s", log)
    res["warned_TR"] = float(m.group(3)) if m else 0.0
    dump = os.path.join(work, name + ".dump")
    try:
        frames = read_dump(dump)
    except (OSError, ValueError, IndexError):
        frames = []
    if not frames:
        res["crash"] = 1
        return finish(res)
    step0, a0 = frames[0]
    ids0 = [int(i) for i in a0[:, 0]]
    col = {pid: k for k, pid in enumerate(ids0)}
    nf, npart = len(frames), len(ids0)
    A = np.full((nf, npart, 20), np.nan)
    present = np.zeros((nf, npart), bool)
    for f, (step, a) in enumerate(frames):
        for r in a:
            k = col.get(int(r[0]))
            if k is not None:
                A[f, k] = r; present[f, k] = True
    res["inserted"] = npart
    res["nan"] = int(not np.all(np.isfinite(A[present])))
    fin = present & np.all(np.isfinite(A), axis=2)
    # atoms gone: their last finite row; through the outlet or lost
    gone_out, lost = np.zeros(npart, bool), np.zeros(npart, bool)
    last_row = np.full((npart, 20), np.nan)
    for k in range(npart):
        idx = np.where(fin[:, k])[0]
        if len(idx):
            last_row[k] = A[idx[-1], k]
        if not present[-1, k] or not fin[-1, k]:
            if len(idx) and is_outlet(last_row[k], outlet, nout, dt):
                gone_out[k] = True
            else:
                lost[k] = True
    Ek = np.where(fin, 0.5 * A[:, :, 11] * (A[:, :, 5:8] ** 2).sum(axis=2) + 0.5 * (A[:, :, 8:11] * A[:, :, 17:20]).sum(axis=2), 0.0)
    # energy: present + what left through the outlet (free flight after its last contact)
    e_out = np.array([energies(last_row[k][None, :])[0] if gone_out[k] else 0.0 for k in range(npart)])
    after = ~fin & gone_out[None, :]
    Et = Ek.sum(axis=1) + (after * e_out[None, :]).sum(axis=1)
    E0 = Et[0]
    Lmin = min(g[1] for g in grains)
    res["energy_growth"] = float(np.nanmax(Et) / E0 - 1)
    # the end: the largest energy in the last 10 % of the frames (between contacts: a frame inside
    # a contact holds elastic energy, which is not lost)
    res["energy_end"] = float(np.nanmax(Et[-max(1, nf // 10):]) / E0 - 1)
    res["energy_dip"] = float(1 - np.nanmin(Et) / E0)
    # geometry: bodies from the first vtk frame, vertices of every dumped frame
    vtk0 = os.path.join(work, "%s_%d.vtk" % (name, step0))
    limit = TOL_TUNNEL * hertz_bound(E0, E, Lmin) if E0 > 0 else float("nan")
    dwall = dpair = 0.0
    if os.path.exists(vtk0):
        shapes = read_vtk(vtk0)
        bodies = [Body(shapes[pid][0], shapes[pid][1], a0[k, 2:5], a0[k, 13:17]) for k, pid in enumerate(ids0)]
        Q = np.where(fin[:, :, None], A[:, :, 13:17], np.array([1.0, 0, 0, 0]))
        X = np.where(fin[:, :, None], A[:, :, 2:5], np.nan)
        Rm = quat_matrix(Q)
        hi = np.array(box)
        W = []
        for k in range(npart):
            w = X[:, k, None, :] + np.einsum("fij,vj->fvi", Rm[:, k], bodies[k].v)
            W.append(w)
            lo = np.nanmax(-w, axis=1)
            up = np.nanmax(w - hi, axis=1)
            if outlet:
                lo[:, 2] = -np.inf
            d = np.fmax(lo.max(axis=1), up.max(axis=1))
            d = d[np.isfinite(d)]
            if len(d):
                dwall = max(dwall, float(d.max()))
        for i in range(npart):
            for j in range(i + 1, npart):
                dist = np.linalg.norm(X[:, i] - X[:, j], axis=1)
                close = np.where(dist < bodies[i].bound + bodies[j].bound)[0]
                if not len(close):
                    continue
                # lower bound on the penetration depth: the overlap of the inscribed balls or the
                # deepest vertex of one grain inside the other (either must be undone to part them)
                best = bodies[i].inradius + bodies[j].inradius - dist[close]
                for p, q in ((i, j), (j, i)):
                    inq = np.einsum("fvi,fij->fvj", W[p][close] - X[close, q, None, :], Rm[close, q])
                    slack = bodies[q].d[None, None, :] - inq @ bodies[q].n.T
                    best = np.maximum(best, slack.min(axis=2).max(axis=1))
                dpair = max(dpair, float(best.max()))
    res["depth_wall"] = dwall / Lmin
    res["depth_pair"] = max(dpair, 0.0) / Lmin
    res["depth_limit"] = limit / Lmin
    res["tunnel"] = int(max(dwall, dpair) > limit)
    res["present"] = int(fin[-1].sum())
    res["left_outlet"] = int(gone_out.sum())
    res["lost"] = int(lost.sum())
    res["conserved"] = int(res["inserted"] == res["present"] + res["left_outlet"])
    # LIGGGHTS's own count (thermo v_n = count(all) with thermo_modify lost ignore), last line
    counts = [int(float(l.split()[1])) for l in log.split("\n") if re.match(r"^\s*\d+\s+\d+\s+\S+\s+\S+\s*$", l)]
    res["count_thermo_end"] = counts[-1] if counts else -1
    return finish(res)


def is_outlet(r, outlet, nout, dt):
    """An atom that left through the outlet: last seen moving down within reach of z = 0."""
    if not outlet:
        return False
    reach = abs(r[7]) * nout * dt * 1.5 + 0.5 * r[12] * 3
    return r[7] < 0 and r[4] < reach


def finish(res):
    """Verdict and the names of the criteria that fired."""
    why = []
    if res.get("crash"): why.append("crash")
    if res.get("nan"): why.append("NaN")
    g = res.get("energy_growth_vs_ref", res.get("energy_growth", float("nan")))
    tol = res.get("tol_energy", TOL_ENERGY)
    if isinstance(g, float) and math.isfinite(g) and g > tol: why.append("energy")
    if res.get("tunnel"): why.append("tunnel")
    if res.get("lost"): why.append("lost")
    if res.get("oscillation"): why.append("oscillation")
    if res.get("contact") == 0 and not why:
        res["criteria"], res["verdict"] = "no-contact", "n/a"
        return res
    notes = []
    e = -res["energy_loss_vs_ref"] if "energy_loss_vs_ref" in res else res.get("energy_end", float("nan"))
    if not why and isinstance(e, float) and math.isfinite(e) and e < -tol: notes.append("energy-loss")
    if not why and res.get("inaccurate"): notes.append(res["inaccurate"])
    res["criteria"] = "+".join(why)
    res["verdict"] = "unstable" if why else ("inaccurate" if notes else "stable")
    if notes: res["criteria"] = "+".join(notes)
    return res


# ---------------------------------------------------------------------------------------------
def run_load(work, name, frac, jitter=0):
    """tests/integration/fines_time_step/in.load (three polyhedral fines wedged under a 6.4 g
    box, gravity, e = 0.3, mu = 0.2) at dt = frac T_R of the fines (eq. diameter 0.6 mm,
    E = 10 MPa): dissipative, so kinetic + rotational + potential may never exceed the start."""
    os.makedirs(work, exist_ok=True)
    tr = rayleigh(6e-4, 1e7)
    dt = frac * tr * (1 + 1e-6 * jitter)     # jitter: another trajectory of the same (chaotic) scene
    t0 = time.time()
    p = subprocess.run([EXE, "-in", os.path.join(SRC, "tests/integration/fines_time_step/in.load"), "-log", "none",
                        "-var", "DT", repr(dt), "-var", "NTH", "10"], cwd=work, capture_output=True, text=True)
    wall = time.time() - t0
    open(os.path.join(work, name + ".log"), "w").write(p.stdout + p.stderr)
    rows, on = [], False
    for line in p.stdout.split("\n"):
        f = line.split()
        if f[:2] == ["Step", "n"]:
            on = True
        elif on and len(f) == 4 and f[0].isdigit():
            rows.append([float(x) for x in f])
        elif on and f[:2] == ["Loop", "time"]:
            on = False
    res = dict(name=name, seed=jitter, scene="load", corners=25, AR=1.0, E=1e7, dt_over_TR=frac, T_R=tr, dt=dt, speed=0.0,
               n_grains=4, phi=float("nan"), size_ratio=48.2, steps=int(round(0.2 / dt)), wall_s=round(wall, 2),
               crash=int(p.returncode != 0 or "ERROR" in p.stdout), tol_energy=TOL_ENERGY_DISS)
    m = re.search(r"time step (\S+) s is (\d+) % of the Rayleigh time (\S+) s", p.stdout)
    res["warned_TR"] = float(m.group(3)) if m else 0.0
    if not rows:
        res.update(nan=1, inserted=4, present=0, left_outlet=0, lost=4, conserved=0)
        return finish(res)
    a = np.array(rows)
    e0 = a[0, 2]
    res["nan"] = int(not np.all(np.isfinite(a)))
    fin = a[np.isfinite(a[:, 2])]
    res["energy_growth"] = float(fin[:, 2].max() / e0 - 1)
    res["energy_end"] = float(fin[-1, 2] / e0 - 1)
    res["inserted"] = int(a[0, 1]); res["present"] = int(a[-1, 1]); res["left_outlet"] = 0
    res["lost"] = res["inserted"] - res["present"]
    res["conserved"] = int(res["lost"] == 0)
    res["count_thermo_end"] = res["present"]
    res["energy_end"] = float("nan")                    # dissipative: a loss is physics, not an error
    return finish(res)


# ---------------------------------------------------------------------------------------------
def terminal_slip():
    """Terminal slip speed of cases/settling-sphere by the force balance of its drag law
    (Huilin-Gidaspow on the equivalent sphere, as tests/integration/coupled_extreme_interval)."""
    d, rp, rf, mu, g = 5e-4, 1155.0, 1000.0, 1e-3, 9.81
    V, A = math.pi * d ** 3 / 6, math.pi * d * d / 4
    n = 1 - V / 0.0025 ** 3
    def ergun(Re): return 4 / 3 * (150 * (1 - n) / n + 1.75 * Re)
    def wenyu(Re):
        c = 24 / n * (1 + 0.15 * (n * Re) ** 0.687) if n * Re < 1000 else 0.44 * Re
        return c * n ** -1.65
    def hg(Re):
        psi = 0.5 + math.atan(262.5 * (0.8 - n)) / math.pi
        return psi * ergun(Re) + (1 - psi) * wenyu(Re)
    f = lambda w: 0.5 * A * mu * hg(rf * d * w / mu) / d * w - (rp - rf) * V * g
    lo, hi = 1e-7, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0: hi = mid
        else: lo = mid
    return 0.5 * (lo + hi)


def run_coupled(work, name, every, implicit, dem_dt=1e-5, end=0.3):
    """cases/settling-sphere coupled with idemFoam through idem-run: DEM step dem_dt, `every`
    DEM steps per CFD step (CFD deltaT = every * dem_dt), semi-implicit drag or explicit."""
    case = os.path.join(work, name)
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(os.path.join(SRC, "cases/settling-sphere"), case)
    dcfd = every * dem_dt
    steps = int(round(end / dem_dt))
    nout = max(1, int(round(2e-3 / dem_dt)))
    nout = max(nout, every) // every * every if every > nout else nout
    D = os.path.join(case, "dem/in.liggghts")
    s = open(D).read()
    s = re.sub(r"(?m)^timestep .*$", "timestep      %r" % dem_dt, s)
    s = s.replace(" every 100 ", " every %d " % every)
    s = s.replace("implicit yes", "implicit %s" % ("yes" if implicit else "no"))
    s = re.sub(r"(?m)^dump +d all custom 500 ", "dump          d all custom %d " % nout, s)
    s = re.sub(r"(?m)^run .*$", "run           %d" % steps, s)
    s = s.replace("thermo_style  custom step time v_z v_vz f_couple[3]", "variable      n equal count(all)\nthermo_style  custom step time v_n v_z v_vz f_couple[3]\nthermo_modify lost ignore")
    s = re.sub(r"(?m)^thermo +2000", "thermo        %d" % max(every, 2000 // every * every), s)
    open(D, "w").write(s)
    C = os.path.join(case, "cfd/system/controlDict")
    c = open(C).read()
    c = c.replace("deltaT 0.001;", "deltaT %r;" % dcfd).replace("endTime 0.3;", "endTime %r;" % end)
    c = c.replace("writeInterval 100;", "writeInterval %d;" % max(1, int(round(end / dcfd))))
    open(C, "w").write(c)
    P = os.path.join(case, "cfd/constant/couplingProperties")
    pp = open(P).read().replace("implicit          yes;", "implicit          %s;" % ("yes" if implicit else "no"))
    open(P, "w").write(pp)
    for f, what in ((D, " every %d " % every), (D, "timestep      %r" % dem_dt), (C, "deltaT %r;" % dcfd),
                    (P, "implicit          %s;" % ("yes" if implicit else "no"))):
        if what not in open(f).read():
            raise RuntimeError("could not edit %s for %r" % (f, what))
    idem_run = os.environ.get("IDEM_RUN", os.path.join(SRC, "foam-coupler/launcher/idem-run"))
    t0 = time.time()
    try:
        p = subprocess.run(["bash", idem_run, "-q", case], capture_output=True, text=True, timeout=600)
        rc, out = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out = 124, "timeout"
    wall = time.time() - t0
    open(os.path.join(work, name + ".log"), "w").write(out)
    w_law = terminal_slip()
    res = dict(name=name, scene="coupled", corners=0, AR=1.0, E=0.0, dt_over_TR=float("nan"), T_R=float("nan"),
               dt=dem_dt, speed=w_law, n_grains=1, phi=float("nan"), size_ratio=1, steps=steps, wall_s=round(wall, 2),
               every=every, implicit=int(implicit), cfd_dt=dcfd, crash=int(rc != 0), warned_TR=0.0)
    # relaxation time of the sphere (Stokes): the scale the coupling interval is compared with
    res["tau_p"] = 1155.0 * 5e-4 ** 2 / (18 * 1e-3)
    dump = os.path.join(case, "dem/settling.dump")
    slips, ts, vzs, nframes, present = [], [], [], 0, 0
    nan = False
    if os.path.exists(dump):
        ls = open(dump).read().split("\n")
        t = None
        for i, l in enumerate(ls):
            if l.startswith("ITEM: TIMESTEP"):
                t = int(ls[i + 1]) * dem_dt; nframes += 1
            if l.startswith("ITEM: NUMBER OF ATOMS"):
                present = int(ls[i + 1])
            if l.startswith("1 ") and t is not None:
                v = [float(x) for x in l.split()]
                if not all(math.isfinite(x) for x in v):
                    nan = True; continue
                # slip |v_p - u_f| (u_f is sent back only with implicit drag; explicit: |v_p|)
                slips.append(math.sqrt(v[6] ** 2 + v[7] ** 2 + (v[8] - v[2]) ** 2))
                ts.append(t); vzs.append(v[2])
    ts, slips, vzs = np.array(ts), np.array(slips), np.array(vzs)
    keep = ts < end - 0.5 * dem_dt                       # the last frame: the CFD side has finished
    ts, slips, vzs = ts[keep], slips[keep], vzs[keep]
    res["nan"] = int(nan)
    res["inserted"], res["present"], res["left_outlet"] = 1, present, 0
    res["lost"] = 1 - present if nframes else 1
    res["conserved"] = int(present == 1)
    res["count_thermo_end"] = present
    # A sphere settling from rest in still water never moves up, and reaches a steady slip:
    # upward motion (vz > 0 at a dump) or a late slip scatter above 5 % of the terminal speed is
    # the coupling's instability ("oscillation"). A transient above 1.05 x terminal (the lagged
    # exchange coefficient) or a terminal error above 2 % is "inaccurate".
    res["slip_max_over_terminal"] = float(slips.max() / w_law) if len(slips) else float("nan")
    late = slips[ts >= 0.2] if len(slips) else slips
    osc = bool(len(vzs) and (vzs > 0).any())
    if len(late) >= 3:
        w = float(late.mean())
        res["terminal_slip"] = w
        res["terminal_err"] = w / w_law - 1
        osc = osc or late.std() > 0.05 * w_law
        notes = []
        if abs(res["terminal_err"]) > 0.02: notes.append("terminal-speed")
        if res["slip_max_over_terminal"] > 1.10: notes.append("overshoot")
        if notes: res["inaccurate"] = "+".join(notes)
    res["oscillation"] = int(osc)
    res["energy_growth"] = float("nan"); res["energy_end"] = float("nan")
    return finish(res)


# ---------------------------------------------------------------------------------------------
FIELDS = ["sweep", "name", "seed", "scene", "corners", "AR", "E", "dt_over_TR", "T_R", "warned_TR", "dt", "speed",
          "size_ratio", "n_grains", "phi", "every", "implicit", "cfd_dt", "tau_p", "steps", "wall_s",
          "crash", "nan", "energy_growth", "energy_end", "depth_wall", "depth_pair", "depth_limit", "tunnel", "contact",
          "inserted", "present", "left_outlet", "lost", "conserved", "count_thermo_end",
          "energy_model", "energy_growth_vs_ref", "tol_energy", "terminal_slip", "terminal_err", "slip_max_over_terminal", "oscillation", "verdict", "criteria"]


def sweeps(quick):
    """(sweep name, row knob, column knob, [(row value, column value, callable(work, name))]).
    Several points may share a cell (other seeds): the map shows the worst."""
    Q = quick
    F = [0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0] if not Q else [0.1, 0.5, 2.0]
    SEEDS = PRIMES[:2] if not Q else PRIMES[:1]
    P = lambda fn, *a: (lambda w, n: fn(w, n, *a))
    out = []
    ars = [0.2, 0.5, 1.0, 2.0, 5.0] if not Q else [0.2, 1.0, 5.0]
    cs = [4, 8, 25, 100, 200] if not Q else [4, 200]
    # 1-4: one grain bouncing in a box (wall contacts: a potential force) and one binary collision
    out.append(("dt_x_AR_wall", "AR", "dt/T_R", [(ar, f, P(lambda w, n, ar, f, sd: run_gas(w, n, ar=ar, frac=f, seed=sd), ar, f, sd)) for ar in ars for f in F for sd in SEEDS]))
    out.append(("dt_x_AR_pair", "AR", "dt/T_R", [(ar, f, P(lambda w, n, ar, f, sd: run_pair(w, n, ar=ar, frac=f, seed=sd), ar, f, sd)) for ar in ars for f in F for sd in SEEDS]))
    out.append(("dt_x_corners_wall", "corners", "dt/T_R", [(c, f, P(lambda w, n, c, f, sd: run_gas(w, n, corners=c, frac=f, seed=sd), c, f, sd)) for c in cs for f in F for sd in SEEDS]))
    out.append(("dt_x_corners_pair", "corners", "dt/T_R", [(c, f, P(lambda w, n, c, f, sd: run_pair(w, n, corners=c, frac=f, seed=sd), c, f, sd)) for c in cs for f in F for sd in SEEDS]))
    # 5-6: stiffness: dt as a fraction of T_R(E), and one absolute step for every E
    Es = [1e6, 1e7, 1e8, 1e9, 1e10] if not Q else [1e6, 1e10]
    FE = [0.1, 0.3, 1.0] if not Q else [0.3]
    out.append(("E_x_dt", "E [Pa]", "dt/T_R", [(E, f, P(lambda w, n, E, f, sd: run_gas(w, n, E=E, frac=f, crossings=5.0, seed=sd), E, f, sd)) for E in Es for f in FE for sd in SEEDS]))
    dtfix = 0.2 * rayleigh(2e-3, 1e8)
    out.append(("E_at_fixed_dt", "E [Pa]", "dt [s] (= 0.2 T_R at E = 1e8)", [(E, dtfix, P(lambda w, n, E, sd: run_gas(w, n, E=E, frac=dtfix / rayleigh(2e-3, E), crossings=5.0, seed=sd), E, sd)) for E in Es for sd in SEEDS]))
    # 7: impact speed (overlap depth)
    Vs = [0.1, 1.0, 5.0, 20.0, 50.0] if not Q else [0.1, 20.0]
    FV = [0.1, 0.3, 1.0] if not Q else [0.3]
    out.append(("speed_x_dt", "v [m/s]", "dt/T_R", [(v, f, P(lambda w, n, v, f, sd: run_gas(w, n, speed=v, frac=f, crossings=5.0, seed=sd), v, f, sd)) for v in Vs for f in FV for sd in SEEDS]))
    # 8: size ratio: 6 fines shot at a coarse grain, outlet through the bottom
    Rs = [2, 5, 10, 20] if not Q else [2, 20]
    FR = [0.1, 0.3, 1.0, 2.0] if not Q else [0.1, 1.0]
    out.append(("sizeratio_x_dt", "coarse:fine", "dt/T_R(fine)", [(r, f, P(lambda w, n, r, f, sd: run_gas(w, n, fine=(r, 6), frac=f, L=4e-3, outlet=True, crossings=2.0, tol=TOL_ENERGY_MULTI, seed=sd), r, f, sd)) for r in Rs for f in FR for sd in SEEDS]))
    # 9: porosity: 27 grains loose / dense (elastic), and the wedged fines under load (dissipative)
    Ps = [("loose (phi 0.02)", 0.02), ("medium (phi 0.1)", 0.1), ("dense lattice (phi 0.23)", 0.9)] if not Q else [("dense lattice (phi 0.23)", 0.9)]
    FP = [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0] if not Q else [0.1, 1.0]
    rows = [(lab, f, P(lambda w, n, phi, f: run_gas(w, n, n=27, phi=phi, frac=f, crossings=2.0, tol=TOL_ENERGY_MULTI), phi, f)) for lab, phi in Ps for f in FP]
    rows += [("under load (in.load)", f, P(lambda w, n, f, j: run_load(w, n, f, j), f, j)) for f in FP if f >= 0.05 for j in range(3 if not Q else 1)]
    out.append(("porosity_x_dt", "packing", "dt/T_R", rows))
    # 10: coupling interval, settling sphere with idemFoam (DEM step 1e-5 s)
    Ns = [10, 100, 1000, 2000, 3000] if not Q else [100, 3000]
    out.append(("coupling_interval", "drag", "DEM steps per CFD step (DEM dt 1e-5 s)", [("implicit" if imp else "explicit", N, P(lambda w, n, N, imp: run_coupled(w, n, N, imp), N, imp)) for imp in (True, False) for N in Ns]))
    return out


SEVERITY = {"unstable": 3, "inaccurate": 2, "stable": 1, "n/a": 0}


def worst(recs):
    """The record of a cell shown in the map: the most severe verdict, then the largest energy value."""
    def key(r):
        g = r.get("energy_growth_vs_ref", r.get("energy_growth", float("nan")))
        return (SEVERITY.get(r["verdict"], 0), g if isinstance(g, float) and math.isfinite(g) else -1e300)
    return max(recs, key=key)


def cell_number(r):
    if r["scene"] == "coupled":
        return "%+.1e" % r["terminal_err"] if math.isfinite(r.get("terminal_err", float("nan"))) else ""
    g = r.get("energy_growth_vs_ref", r.get("energy_growth", float("nan")))
    return "%+.1e" % g if math.isfinite(g) else ""


def letter(rec):
    if rec["verdict"] == "stable":
        return "ok"
    if rec["verdict"] == "inaccurate":
        return "~" + rec["criteria"]
    if rec["verdict"] == "n/a":
        return "n/a " + rec["criteria"]
    return "X " + rec["criteria"]


def fmt_knob(v):
    if isinstance(v, str): return v
    if isinstance(v, float) and (abs(v) >= 1e4 or (abs(v) < 1e-3 and v != 0)): return "%.3g" % v
    return "%g" % v


def write_map(results, out):
    lines = []
    for sweep, rk, ck, recs in results:
        rows = []
        for r in recs:
            if r["row"] not in rows: rows.append(r["row"])
        cols = []
        for r in recs:
            if r["col"] not in cols: cols.append(r["col"])
        groups = {}
        for r in recs:
            groups.setdefault((r["row"], r["col"]), []).append(r)
        cell = {k: worst(v) for k, v in groups.items()}
        lines.append("== %s: rows %s, columns %s" % (sweep, rk, ck))
        w = max(24, max(len(fmt_knob(x)) for x in rows) + 2)
        lines.append(" " * w + "".join("%-30s" % fmt_knob(c) for c in cols))
        for rv in rows:
            s = "%-*s" % (w, fmt_knob(rv))
            for cv in cols:
                r = cell.get((rv, cv))
                if r is None:
                    s += "%-30s" % "-"; continue
                s += "%-30s" % (letter(r) + " " + cell_number(r))
            lines.append(s)
        lines.append("")
    legend = ("legend: ok = stable; X = unstable, followed by the criteria that fired: crash (non-zero exit or "
              "ERROR); NaN; energy = total kinetic energy (+ what left through the outlet) above the start by more "
              "than %g (single grain in the box, elastic), %g in the 27-grain and fine:coarse scenes (the "
              "grain-grain contact model itself drifts: README), (E_end - E_end at 0.01 T_R)/E0 above %g for "
              "binary collisions (pair), kinetic + rotational + potential above the start by more than %g "
              "(in.load, dissipative); tunnel = a vertex beyond a wall or a grain inside another deeper than %g x "
              "the deepest Hertz overlap the whole kinetic energy could produce; lost = atoms gone from the domain "
              "other than through the outlet; oscillation = the coupled sphere moves up or its late slip scatters "
              "by > 5 %%. ~ = inaccurate, not unstable: energy-loss (elastic scene losing > %g), terminal-speed "
              "(coupled terminal slip off the force balance by > 2 %%), overshoot (coupled transient slip > 1.10 x "
              "terminal). n/a no-contact = the binary collision did not happen (no test). Number: the energy "
              "criterion's value (DEM) or the terminal-speed error (coupled).\n"
              % (TOL_ENERGY, TOL_ENERGY_MULTI, TOL_ENERGY, TOL_ENERGY_DISS, TOL_TUNNEL, TOL_ENERGY))
    text = "\n".join(lines) + legend + "\n"
    open(os.path.join(out, "map.txt"), "w").write(text)
    return text


def write_pngs(results, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    cmap = ListedColormap(["#4caf50", "#ffc107", "#e53935"])
    made = []
    for sweep, rk, ck, recs in results:
        rows, cols = [], []
        for r in recs:
            if r["row"] not in rows: rows.append(r["row"])
            if r["col"] not in cols: cols.append(r["col"])
        if len(rows) < 2 or len(cols) < 2:
            continue
        M = np.full((len(rows), len(cols)), np.nan)
        fig, ax = plt.subplots(figsize=(1.6 + 1.45 * len(cols), 1.2 + 0.75 * len(rows)))
        groups = {}
        for r in recs:
            groups.setdefault((r["row"], r["col"]), []).append(r)
        for r in (worst(v) for v in groups.values()):
            i, j = rows.index(r["row"]), cols.index(r["col"])
            M[i, j] = {"stable": 0, "inaccurate": 1, "unstable": 2}.get(r["verdict"], np.nan)
            num = cell_number(r)
            ax.text(j, i, (r["criteria"].replace("+", "\n") or "stable") + "\n" + num, ha="center", va="center", fontsize=7)
        ax.imshow(M, cmap=cmap, vmin=0, vmax=2, aspect="auto")
        ax.set_xticks(range(len(cols))); ax.set_xticklabels([fmt_knob(c) for c in cols])
        ax.set_yticks(range(len(rows))); ax.set_yticklabels([fmt_knob(r) for r in rows])
        ax.set_xlabel(ck); ax.set_ylabel(rk)
        ax.set_title("%s: green stable, amber inaccurate, red unstable" % sweep, fontsize=9)
        fig.tight_layout()
        p = os.path.join(out, sweep + ".png")
        fig.savefig(p, dpi=110); plt.close(fig)
        made.append(p)
    return made


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--work", default=None)
    ap.add_argument("--only", default=None, help="comma-separated sweep names")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    work = a.work or os.path.join("/tmp", "stab-run.%d" % os.getpid())
    os.makedirs(work, exist_ok=True)
    t0 = time.time()
    results, allrecs = [], []
    for sweep, rk, ck, pts in sweeps(a.quick):
        if a.only and sweep not in a.only.split(","):
            continue
        recs = []
        for k, (rv, cv, fn) in enumerate(pts):
            name = "%s_%02d" % (sweep, k)
            rec = fn(os.path.join(work, sweep), name)
            rec.update(sweep=sweep, row=rv, col=cv)
            recs.append(rec); allrecs.append(rec)
            print("%-22s %-22s %-10s %-9s %-10s %6.1fs  %s" % (sweep, "%s=%s" % (rk.split()[0], fmt_knob(rv)), "%s" % fmt_knob(cv),
                  rec["verdict"], rec["criteria"], rec["wall_s"],
                  "E_growth %+.1e depth %.2g/%.2g L n %d=%d+%d+%dlost" % (rec.get("energy_growth", float("nan")),
                  max(rec.get("depth_wall", float("nan")), rec.get("depth_pair", float("nan"))), rec.get("depth_limit", float("nan")),
                  rec.get("inserted", 0), rec.get("present", 0), rec.get("left_outlet", 0), rec.get("lost", 0))), flush=True)
        results.append((sweep, rk, ck, recs))
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=["row", "col"] + FIELDS, extrasaction="ignore")
        wr.writeheader()
        for r in allrecs:
            wr.writerow({k: r.get(k, "") for k in ["row", "col"] + FIELDS})
    text = write_map(results, a.out)
    pngs = write_pngs(results, a.out)
    print()
    print(text)
    print("runs: %d, wall time %.0f s; results in %s (runs.csv, map.txt, %d PNG)" % (len(allrecs), time.time() - t0, a.out, len(pngs)))
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
