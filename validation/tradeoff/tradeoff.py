#!/usr/bin/python3
"""The speed/accuracy trade study (issue 6; README.md here). Called by run.sh.

For every knob a list of settings is run on the same scene(s); each run reports its cost (CPU
seconds of all its processes per simulated second and per particle, and the peak resident set)
and its error measures; the error of a setting is its relative difference from the knob's
reference setting (the most accurate one), and where theory gives the answer, from theory too.
Writes results/<knob>.csv and .png, results/summary.md and results/runs.csv."""
import csv, json, math, os, re, shutil, subprocess, sys, time
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "../.."))
RES = os.environ.get("TRADE_RESULTS", os.path.join(HERE, "results"))
WORK = os.environ["TRADE_WORKDIR"]
QUICK = "--quick" in sys.argv
ONLY = [a.split("=", 1)[1].split(",") for a in sys.argv if a.startswith("--only=")]
ONLY = ONLY[0] if ONLY else None
os.makedirs(RES, exist_ok=True)
MEASURE = os.path.join(WORK, "measure.txt")

# The DEM scenes are validation/polyhedra's scripts (in.pack, in.restitution), run through its
# helpers; LIGGGHTS is called through measure.py so that every run's CPU time and peak memory
# are recorded.
REAL_EXE = os.environ["LIGGGHTS_IDEM"]
wrapper = os.path.join(WORK, "liggghts-measured")
with open(wrapper, "w") as f:
    f.write('#!/bin/sh\nexec /usr/bin/python3 %s "$TRADE_MEASURE" %s "$@"\n' % (os.path.join(HERE, "measure.py"), REAL_EXE))
os.chmod(wrapper, 0o755)
os.environ["LIGGGHTS_EXE"] = wrapper
os.environ["POLY_WORKDIR"] = os.path.join(WORK, "dem")
sys.path.insert(0, os.path.join(ROOT, "validation/polyhedra"))
sys.path.insert(0, os.path.join(ROOT, "tests/integration/idemfoam_lib"))
import validate as vp        # noqa: E402  (pack, impact, mc_porosity)
import foamfields as ff      # noqa: E402

STAMP = open(os.path.join(RES, "stamp.txt")).read().strip()


SEGMENT_BYTES = {}   # coupled case -> largest size of its exchange segment seen (idem_run)
FAILURES = {}        # coupled case -> why idem-run failed (its FAILED line)


def measured(fn, *a, **k):
    """Call fn (which runs one or more programs through the wrapper) and return (result,
    cpu seconds, peak RSS in MB) of the programs it ran."""
    os.environ["TRADE_MEASURE"] = MEASURE
    if os.path.exists(MEASURE):
        os.remove(MEASURE)
    SEGMENT_BYTES.clear()
    try:
        out = fn(*a, **k)
    except Exception as e:   # a run that broke its analysis: a failed row with the reason
        out = dict(failed="the run's output could not be analysed (%s: %s)" % (type(e).__name__, e))
    if SEGMENT_BYTES and isinstance(out, dict):
        out["segment_bytes"] = max(SEGMENT_BYTES.values())
    rows = [l.split() for l in open(MEASURE)] if os.path.exists(MEASURE) else []
    cpu = sum(float(r[0]) for r in rows)
    rss = max([int(r[1]) for r in rows] or [0]) / 1024.0
    return out, cpu, rss


# ---------------------------------------------------------------- material and Rayleigh time
RHO, NU, L_GRAIN = 2650.0, 0.3, 0.005


def rayleigh_time(E, L=L_GRAIN, rho=RHO, nu=NU):
    """T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766), r the equivalent radius (as fix
    nve/polyhedron's warning and LIGGGHTS's fix check/timestep/gran)."""
    G = E / (2 * (1 + nu))
    return math.pi * 0.5 * L * math.sqrt(rho / G) / (0.1631 * nu + 0.8766)


# ---------------------------------------------------------------- DEM scenes
NP_PACK = int(os.environ.get("TRADE_NP", "150" if QUICK else "300"))
TSETTLE = 0.08 if QUICK else 0.15


def steps_of(tag):
    text = open(os.path.join(WORK, "dem", tag + ".screen")).read()
    return sum(int(m) for m in re.findall(r"for (\d+) steps with", text))


def scene_pack(tag, kind="polyhedron", nc=25, ar=1.0, tsettle=TSETTLE, **var):
    """Pour NP_PACK grains (L = 5 mm) into the paper's 50 mm cylinder, settle under gravity for
    tsettle. Error measure: porosity of the central sub-volume (Monte-Carlo on the true shapes)."""
    var.setdefault("DT", 2.0e-5)
    final = os.path.join(WORK, "dem", tag + ".final")
    try:
        p = vp.pack(tag, kind, nc, ar, NP_PACK, 0.025, L_GRAIN, tsettle, **var)
    except ValueError:
        if os.path.exists(final) and "ITEM: NUMBER OF ATOMS\n0\n" in open(final).read():
            return dict(failed="unstable: every grain lost")
        raise
    if p is None:
        return None
    # stability criteria: every grain still in the cylinder, and the packing at rest (a settled
    # packing of these grains ends below 1e-5 J; validation/polyhedra: typically 1e-7 J)
    if p["n"] < NP_PACK:
        return dict(failed="unstable: %d of %d grains lost" % (NP_PACK - p["n"], NP_PACK))
    if not p["ke_end"] <= 1e-5:
        return dict(failed="unstable: kinetic energy at the end %.3g J (a settled packing: < 1e-5 J)" % p["ke_end"])
    return dict(metrics={"porosity": p["por"]}, sim_time=steps_of(tag) * float(var["DT"]), particles=p["n"])


def scene_impact(tag, kind="polyhedron", nc=25, ar=1.0, **var):
    """12 grains thrown at a plane at 45 degrees (v_z = -0.5, v_x = 0.5 m/s), no gravity, in
    random orientations. Error measures: mean normal restitution and mean rebound angle."""
    var.setdefault("DT", 2.0e-6)
    var.pop("tsettle", None)     # the packing's, in a knob's settings shared by both scenes
    r = vp.impact(tag, kind, nc, ar, VX=0.5, **var)
    if r is None:
        return None
    return dict(metrics={"restitution": float(np.mean(r["e"])),
                         "rebound_angle_deg": float(np.mean(r["rebound_angle_deg"]))},
                sim_time=0.02, particles=12)


# ---------------------------------------------------------------- contact-law scenes
# validation/contact's Chung & Ooi scenes (in/sphere_wall.in, in/sphere_sphere.in), case
# builders, runner and rigid-body theory, run with the configuration it checks against that
# theory (limitForce on, restitutionMapping exact) and the tangential law of the setting.
# One particle (pair) per run: their cost is start-up, not the contact law's.
sys.path.insert(0, os.path.join(ROOT, "validation/contact"))
import analyse as ca         # noqa: E402

CONTACT_CONFIG = "idem_limit"
T4_ANGLES = [10.0, 20.0, 60.0] if QUICK else [5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0]
FORCE_HISTORY_ANGLES = (10.0, 20.0)      # stick / micro-slip: the F_t history over the contact
T6_X = [0.4, 1.4, 5.0] if QUICK else [0.2, 0.4, 0.7, 1.0, 1.4, 2.1, 3.0, 5.0, 10.0, 21.0]
T7_I = [3, 9, 15] if QUICK else [1, 3, 5, 7, 9, 11, 13, 15, 17]
CYCLE_AMPS = [0.1, 0.4, 1.0] if QUICK else [0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.5]


def contact_runner(tag):
    return ca.Runner(os.environ["LIGGGHTS_EXE"], "/usr/bin/liggghts", os.path.join(WORK, "contact", tag))


def sliding(s0, em, vn, mu):
    """validation/contact's gross-sliding criterion (clear of the stick/slip transition)."""
    return abs(s0) >= ca.SLIDE_MARGIN * 3.5 * mu * (1 + em) * vn


def scene_oblique(tag, TANG="mindlin_deresiewicz", TDAMP="on", **_):
    """Chung & Ooi tests 4 (Al oxide, 3.9 m/s, angle 5-80 deg), 6 (Al alloy sphere with spin on
    a plane), 7 (two Al alloy spheres spinning in the same sense) and 8 (Al alloy sphere with
    spin on a free sphere of 5 R). Curves: tangential restitution v_t'/v_t and rebound spin
    against the angle (4), beta = -V_s'/V_s against R w0/V_n (6, 8), v_1z' against w0 (7),
    the tangential force F_t / (mu max F_n) over the normalised contact time (4 at 10 and 20
    deg). Theory: the rigid-body result at the gross-sliding points."""
    run = contact_runner(tag)
    law = dict(tangential=TANG, tangential_damping=TDAMP)
    M, T, X = {}, {}, {}
    sim = [0.0]

    def wall(name, mat, R, vn, vt, wy, e, mu):
        var, info = ca.wall_case(mat, R, vn, vt=vt, wy=wy, e=e, mu=mu)
        s = ca.wall_series(run.run("sphere_wall", name, CONTACT_CONFIG, dict(var, **law)), info)
        ca.contact_stats(s, info["dt"])
        sim[0] += var["nsteps"] * var["dt"]
        em = s["vz"][-1] / vn
        return s, em, ca.rigid_body_wall(vn, vt - R * wy, vt, wy, R, em, mu)

    def pair(name, R2, v2x, w1y, w2y, e=0.5, mu=0.4, vn=0.2):
        var, info = ca.pair_case("al_alloy", "al_alloy", 0.1, R2, vn, v2x, w1y=w1y, w2y=w2y, e=e, mu=mu)
        s = ca.pair_series(run.run("sphere_sphere", name, CONTACT_CONFIG, dict(var, **law)), info)
        ca.contact_stats(s, info["dt"])
        sim[0] += var["nsteps"] * var["dt"]
        a1, b1 = s["a"][-1], s["b"][-1]
        em = (b1[ca.VX] - a1[ca.VX]) / info["vn"]
        th = ca.rigid_body_pair(info, em)
        s1 = (a1[ca.VZ] - info["R1"] * a1[ca.WY]) - (b1[ca.VZ] + info["R2"] * b1[ca.WY])
        s1_th = (th["v1z"] - info["R1"] * th["w1y"]) - (th["v2z"] + info["R2"] * th["w2y"])
        return a1, th, s1, s1_th, sliding(th["s0"], em, info["vn"], mu)

    def add(m, x, v, th=float("nan")):
        X.setdefault(m, []).append(x); M.setdefault(m, []).append(float(v)); T.setdefault(m, []).append(float(th))

    V, R, e, mu = 3.9, 0.0025, 0.98, 0.092
    for th in T4_ANGLES:
        vn, vt = V * math.cos(math.radians(th)), V * math.sin(math.radians(th))
        s, em, (vt_th, w_th, _) = wall("t4_%g" % th, "al_oxide", R, vn, vt, 0.0, e, mu)
        sl = sliding(vt, em, vn, mu)
        add("t4_tangential_restitution", th, s["vx"][-1] / vt, vt_th / vt if sl else float("nan"))
        add("t4_rebound_spin", th, s["wy"][-1], w_th if sl else float("nan"))
        if th in FORCE_HISTORY_ANGLES:
            on = s["overlap"] > 0
            tn = (s["t"][on] - s["t"][on][0]) / (s["t"][on][-1] - s["t"][on][0])
            ft = -s["ft"][on] / (mu * s["fn"][on].max())
            for g in np.linspace(0.0, 1.0, 41):
                add("t4_force_history_%gdeg" % th, float(g), np.interp(g, tn, ft))
    R, vn, e, mu = 0.1, 0.2, 0.5, 0.4
    for x in T6_X:
        wy = -x * vn / R
        s, em, (vt_th, w_th, _) = wall("t6_%g" % x, "al_alloy", R, vn, 0.0, wy, e, mu)
        s0, s1 = x * vn, s["vx"][-1] - R * s["wy"][-1]
        add("t6_beta", x, -s1 / s0, -(vt_th - R * w_th) / s0 if sliding(s0, em, vn, mu) else float("nan"))
    for i in T7_I:
        w0 = 2.0 * math.tan(math.radians(5.0 * i))
        a1, th, _, _, sl = pair("t7_%d" % i, 0.1, -0.2, w0, w0)
        add("t7_v1z", w0, a1[ca.VZ], th["v1z"] if sl else float("nan"))
    for x in T6_X:
        _, th, s1, s1_th, sl = pair("t8_%g" % x, 0.5, 0.0, -x * 0.2 / 0.1, 0.0)
        add("t8_beta", x, -s1 / th["s0"], -s1_th / th["s0"] if sl else float("nan"))
    return dict(metrics=M, theory=T, x=X, sim_time=sim[0], particles=1)


scene_oblique.single_particle = True


def scene_cycle(tag, TANG="mindlin_deresiewicz", TDAMP="on", **_):
    """validation/contact's tangential load cycle (in/tangential_cycle.in, analyse.tangential_cycle:
    two spheres at a fixed overlap, one moved tangentially by A sin(2 pi t / T), A = amp x
    s_t,max). Curves against amp: the energy dissipated per cycle / (mu P s_t,max) and the
    tangential force amplitude / (mu P); theory: Mindlin-Deresiewicz with Masing's rules."""
    run = contact_runner(tag)
    M, T, X = {}, {}, {}
    for amp in CYCLE_AMPS:
        got = ca.tangential_cycle(run, "cycle_%g" % amp, CONTACT_CONFIG, amp, tangential=TANG, tangential_damping=TDAMP)
        for k, v, t in zip(("cycle_energy", "cycle_force_amplitude"), got, ca.masing_loop(amp)):
            X.setdefault(k, []).append(amp); M.setdefault(k, []).append(float(v)); T.setdefault(k, []).append(t)
    return dict(metrics=M, theory=T, x=X, sim_time=1.25 * ca.CYCLE["PERIOD"] * len(CYCLE_AMPS), particles=1)


scene_cycle.single_particle = True


# ---------------------------------------------------------------- coupled scenes
IDEM_RUN = os.path.join(ROOT, "foam-coupler/launcher/idem-run")


def edit(path, subs):
    s = open(path).read()
    for a, b in subs:
        n = len(re.findall(a, s))
        if n == 0:
            raise RuntimeError("tradeoff: pattern %r not found in %s" % (a, path))
        s = re.sub(a, b, s)
    open(path, "w").write(s)


def idem_run(case):
    """Run a coupled case with idem-run, measured; records the size of its exchange segment
    (/dev/shm, polled while it runs) in SEGMENT_BYTES[case]."""
    seg = subprocess.check_output([os.environ["IDEM_SEGMENT_TOOL"], "name", case + "/cfd"], text=True).strip()
    shm = "/dev/shm/" + seg.lstrip("/")
    cmd = ["/usr/bin/python3", os.path.join(HERE, "measure.py"), MEASURE, "bash", IDEM_RUN, "-q", case]
    size = 0
    with open(case + ".log", "w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT)
        while proc.poll() is None:
            try:
                size = max(size, os.stat(shm).st_size)
            except OSError:
                pass
            time.sleep(0.05)
    SEGMENT_BYTES[case] = size
    if proc.returncode != 0:
        log = open(case + ".log", errors="replace").read()
        why = [l for l in log.splitlines() if "FAILED" in l or "exception" in l.lower()]
        FAILURES[case] = " / ".join(why[-2:])[:300] or "idem-run exit %d" % proc.returncode
        print("coupled run %s failed: %s" % (case, FAILURES[case]))
    return proc.returncode == 0


def scene_settling(tag, every=100, implicit="yes", drag="HuilinGidaspow"):
    """cases/settling-sphere: one 0.5 mm sphere settling in water, DEM step 1e-5 s, CFD step
    = every x 1e-5 s. Error measure: the settling velocity, mean over 0.12-0.18 s (terminal,
    before the sphere crosses a cell face at 0.19 s)."""
    case = os.path.join(WORK, tag)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "cases/settling-sphere"), case)
    dt_cfd = every * 1e-5
    edit(case + "/dem/in.liggghts", [(r"every 100 implicit yes", "every %d implicit %s" % (every, implicit))])
    edit(case + "/cfd/system/controlDict", [(r"deltaT 0.001;", "deltaT %.10g;" % dt_cfd),
                                           (r"writeInterval 100;", "writeInterval %d;" % max(1, round(0.1 / dt_cfd)))])
    edit(case + "/cfd/constant/couplingProperties", [(r"implicit +yes;", "implicit %s;" % implicit),
                                                     (r"type HuilinGidaspow;", "type %s;" % drag)])
    if not idem_run(case):
        return None
    lines = open(case + "/dem/settling.dump").read().split("\n")
    t, vz = [], []
    for i, l in enumerate(lines):
        if l.startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
        if l.startswith("ITEM: ATOMS"):
            if not lines[i + 1].strip() or lines[i + 1].startswith("ITEM"):
                return dict(failed="unstable: the sphere left the domain by t = %g s" % (step * 1e-5))
            t.append(step * 1e-5)
            vz.append(float(lines[i + 1].split()[2]))
    t, vz = np.array(t), np.array(vz)
    sel = (t >= 0.12) & (t <= 0.18)
    if not np.all(np.isfinite(vz)):
        return dict(failed="unstable: NaN velocity")
    return dict(metrics={"settling_velocity": float(-vz[sel].mean())}, sim_time=0.3, particles=1)


scene_settling.coupled = True


BED_MU, BED_RHO, BED_D, BED_N = 1e-3, 1000.0, 0.003, 1 - math.pi / 6


def ergun_dp(U, n, d=BED_D):
    return 150 * (1 - n)**2 * BED_MU * U / (n**3 * d * d) + 1.75 * (1 - n) * BED_RHO * U**2 / (n**3 * d)


def scene_bed(tag, cell_mm=6.0, voidfraction="divided", drag="HuilinGidaspow"):
    """cases/packed-bed: 432 fixed 3 mm spheres on a simple cubic lattice (n = 1 - pi/6) filling
    an 18 x 18 x 36 mm column, cells of cell_mm. Error measure: dP/L at the last plateau
    (U = 10 mm/s, t = 0.15 s), first to last cell layer."""
    case = os.path.join(WORK, tag)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "cases/packed-bed"), case)
    nx, nz = round(18 / cell_mm), round(36 / cell_mm)
    edit(case + "/cfd/system/blockMeshDict", [(r"\(3 3 6\)", "(%d %d %d)" % (nx, nx, nz))])
    vf = "type centre;" if voidfraction == "centre" else "type divided;"
    edit(case + "/cfd/constant/couplingProperties", [(r"type divided;", vf), (r"type HuilinGidaspow;", "type %s;" % drag)])
    if not idem_run(case):
        return None
    d = os.path.join(case, "cfd", "0.15")
    p = ff.internal(os.path.join(d, "p")).reshape(nz, nx * nx).mean(axis=1)
    n = ff.internal(os.path.join(d, "voidfraction"))
    U = ff.patch(os.path.join(d, "phi"), "outlet").sum() / 0.018**2
    dpdl = (p[0] - p[-1]) * BED_RHO / ((36 - cell_mm) * 1e-3)
    return dict(metrics={"dPdL": float(dpdl)}, sim_time=0.15, particles=432,
                theory={"dPdL": ergun_dp(U, BED_N)},
                info="n mean %.4f, min %.4f, max %.4f (exact %.4f)" % (n.mean(), n.min(), n.max(), BED_N))


scene_bed.coupled = True


def scene_water_entry(tag, area="projected", ar=1.5):
    """validation/coupling/water-entry: one 30 mm polyhedron (AR, 25 corners) released in a
    water column. Error measure: the mean fall speed over 0.4-0.6 s (terminal; validation/coupling
    takes 0.5-0.8 s, which a faster grain does not reach before it leaves the column)."""
    case = os.path.join(WORK, tag)
    shutil.rmtree(case, ignore_errors=True)
    subprocess.check_call(["bash", os.path.join(ROOT, "validation/coupling/water-entry/make_case.sh"), case, str(ar), "15485863"],
                          stdout=subprocess.DEVNULL)
    if area != "projected":   # no projected area: no shapes file, so no orientation transferred
        edit(case + "/cfd/constant/couplingProperties", [(r"area +projected;", "area              sphere;")])
        edit(case + "/dem/in.liggghts", [(r" shapes \.\./cfd/shapes\.idem", "")])
    if not idem_run(case):
        return None
    a = []
    for blk in open(case + "/dem/entry.dump").read().split("ITEM: TIMESTEP")[1:]:
        ls = blk.strip().split("\n")           # step, ..., ITEM: ATOMS ..., the one atom
        if not ls[-1].startswith("ITEM"):       # (no atom: it fell out of the column's bottom)
            a.append((int(ls[0]) * 1e-4, float(ls[-1].split()[2])))
    a = np.array(a)
    sel = (a[:, 0] >= 0.4) & (a[:, 0] <= 0.6)
    if a[-1, 0] < 0.6:
        return dict(failed="the grain fell out of the column before t = 0.6 s")
    return dict(metrics={"fall_speed": float(-a[sel, 1].mean())}, sim_time=0.8, particles=1)


scene_water_entry.coupled = True


def scene_suffusion(tag, **over):
    """cases/suffusion at its mini scale (spheres unless SHAPES says otherwise), with NAME VALUE
    overrides. Error measures at the end: the share of the inserted fines that are permeable
    (below the top filter, Fig. 12), that left through the bottom filter, and the porosity of
    the consolidated skeleton."""
    out = os.path.join(WORK, tag)
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ)
    for k in ("SHAPES", "AR", "NP", "NP_CFD", "SCALE"):    # run.sh's environment, not in.suffusion's
        if k in over:
            env[k] = str(over.pop(k))
    env.setdefault("SHAPES", "sphere")
    cmd = ["/usr/bin/python3", os.path.join(HERE, "measure.py"), MEASURE, "bash", os.path.join(ROOT, "cases/suffusion/run.sh"), out]
    for k, v in over.items():
        cmd += [k, str(v)]
    with open(out + ".log", "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        return dict(failed="cases/suffusion/run.sh failed: " + "".join(open(out + ".log").readlines()[-3:]).strip())
    shape = env["SHAPES"].split()[0]
    rows = list(csv.DictReader(open(os.path.join(out, shape, "results", "fines_timeseries.csv"))))
    last = rows[-1]
    ins = float(last["inserted"])
    summ = next(l for l in open(out + ".log") if l.startswith("SUMMARY"))
    por = float(re.search(r"porosity=(\S+)", summ).group(1))
    n = int(last["present"]) + int(last["coarse"])
    return dict(metrics={"permeable_share": float(last["permeable"]) / ins, "out_share": float(last["below_bottom_filter"]) / ins,
                         "porosity": por}, sim_time=float(last["t"]), particles=n,
                info="inserted %d, lost %s" % (ins, last["lost"]))


scene_suffusion.coupled = True


# ---------------------------------------------------------------- the knobs
E_PACK = 1e7      # validation/polyhedra's softened modulus (10 MPa)
TR_PACK = rayleigh_time(E_PACK)


def knobs():
    K = []
    ncs = [8, 25, 100] if QUICK else [8, 12, 25, 50, 100]
    K.append(dict(name="shape_resolution", title="shape resolution (corners; AR 1 quasi-spheres)",
                  ref="100 corners", settings=[("sphere", dict(kind="sphere"))] +
                  [("%d corners" % n, dict(nc=n)) for n in ncs], scenes=[scene_pack, scene_impact]))
    # (grain-grain contacts only: fix wall/polyhedron has its own narrow phase, so the impact
    # scene gives the same numbers with either keyword)
    K.append(dict(name="narrow_phase", title="narrow phase (detection fast: GJK/EPA + clipped manifold; exact: overlap volume)",
                  ref="exact", settings=[("fast", dict(DET="fast")), ("exact", dict(DET="exact"))],
                  scenes=[scene_pack]))
    skins = [0.25, 1.0, 4.0] if QUICK else [0.25, 0.5, 1.0, 2.0, 4.0]
    K.append(dict(name="skin", title="neighbour skin (the paper's predetermined distance) [mm]",
                  ref="1 mm", settings=[("%g mm" % s, dict(SKIN=s * 1e-3)) for s in skins], scenes=[scene_pack]))
    fr = [0.05, 0.2, 0.8] if QUICK else [0.05, 0.1, 0.2, 0.4, 0.8]
    K.append(dict(name="time_step", title="DEM time step / Rayleigh time (E = 10 MPa, T_R = %.3g s)" % TR_PACK,
                  ref="0.05 T_R", settings=[("%g T_R" % f, dict(DT=f * TR_PACK)) for f in fr],
                  scenes=[scene_pack, scene_impact]))
    Es = [1e8, 1e7, 1e6] if QUICK else [1e8, 3e7, 1e7, 3e6, 1e6]
    K.append(dict(name="stiffness", title="Young's modulus (paper 100 MPa), time step 0.1 T_R(E)",
                  ref="E 1e+08 Pa", settings=[("E %.0e Pa" % E, dict(EMOD=E, DT=0.1 * rayleigh_time(E))) for E in Es],
                  scenes=[scene_pack, scene_impact]))
    ev = [10, 100, 1000] if QUICK else [10, 20, 50, 100, 200, 500, 1000]
    K.append(dict(name="coupling_interval", title="coupling interval (DEM steps of 1e-5 s per CFD step), implicit drag",
                  ref="every 10", settings=[("every %d" % e, dict(every=e)) for e in ev], scenes=[scene_settling]))
    ei = [100, 2000] if QUICK else [100, 1000, 2000]
    K.append(dict(name="momentum_coupling", title="explicit vs semi-implicit drag (settling sphere)",
                  ref="implicit every 10", settings=[("implicit every 10", dict(every=10))] +
                  [("%s every %d" % (m, e), dict(every=e, implicit="yes" if m == "implicit" else "no"))
                   for e in ei for m in ("implicit", "explicit")], scenes=[scene_settling]))
    cells = [3.0, 4.5, 9.0] if QUICK else [3.0, 3.6, 4.5, 6.0, 9.0]
    K.append(dict(name="cell_size_voidfraction", title="CFD cell size [mm] x void-fraction model (lattice bed of 3 mm spheres)",
                  ref="divided 3 mm", settings=[("%s %g mm" % (m, c), dict(cell_mm=c, voidfraction=m))
                                                for m in ("divided", "centre") for c in cells], scenes=[scene_bed]))
    laws = ["HuilinGidaspow", "Ergun", "WenYu", "DiFelice"]
    K.append(dict(name="drag_law", title="drag law (the paper: Huilin-Gidaspow)", ref="HuilinGidaspow",
                  settings=[(l, dict(drag=l)) for l in laws], scenes=[scene_bed, scene_settling]))
    K.append(dict(name="drag_area", title="drag on the projected area A' vs the equivalent sphere (one AR 1.5 polyhedron falling in water)",
                  ref="projected", settings=[("projected", dict(area="projected")), ("sphere", dict(area="sphere"))],
                  scenes=[scene_water_entry]))
    # spheres are cheap: a longer settling time, so that the start-up does not dominate the cost
    sph = dict(kind="sphere", tsettle=0.3 if QUICK else 1.0)
    tl = [("mindlin_deresiewicz", dict(TANG="mindlin_deresiewicz")), ("history", dict(TANG="history")),
          ("history + tangential_damping off", dict(TANG="history", TDAMP="off"))]
    K.append(dict(name="tangential_law", title="tangential law of hertz/mindlin (spheres; the paper: Mindlin-Deresiewicz)",
                  ref="mindlin_deresiewicz", settings=[(l, dict(p, **sph)) for l, p in tl],
                  scenes=[scene_oblique, scene_cycle, scene_pack, scene_impact], noise=sph, cost_repeats=2))
    if not QUICK:
        K.append(dict(name="suffusion_coupling_interval", title="coupling interval on the suffusion mini scene (spheres; DEM step 2e-5 s)",
                      ref="CFDEVERY 10", settings=[("CFDEVERY %d" % e, dict(CFDEVERY=e)) for e in (10, 20, 50, 100)],
                      scenes=[scene_suffusion]))
        # issue 5's regression: the polyhedral path converges to the sphere path as the corner
        # count grows (AR 1 quasi-spheres)
        K.append(dict(name="suffusion_quasi_spheres", title="suffusion mini scene: AR 1 quasi-spheres of N corners against spheres",
                      ref="sphere", settings=[("sphere", dict())] +
                      [("%d corners" % n, dict(SHAPES="polyhedron", NCORNERS=n)) for n in (8, 25, 100)],
                      scenes=[scene_suffusion]))
        K.append(dict(name="suffusion_per_type", title="suffusion mini scene: per-type shapes (coarse / fines)",
                      ref="25 corners", settings=[("25 corners", dict(SHAPES="polyhedron", NCORNERS=25)),
                                                  ("coarse 25 corners, fine spheres", dict(SHAPES="polyhedron", NCORNERS=25, FINESPHERE=1)),
                                                  ("sphere", dict())],
                      scenes=[scene_suffusion]))
    return K


def run_lmp(exe, script, tag, **var):
    """One LIGGGHTS run (exe: the stock liggghts or liggghts-idem) through measure.py; returns
    (screen text or None, cpu s, peak MB)."""
    os.environ["TRADE_MEASURE"] = MEASURE
    if os.path.exists(MEASURE):
        os.remove(MEASURE)
    cmd = ["/usr/bin/python3", os.path.join(HERE, "measure.py"), MEASURE, exe, "-in", os.path.join(HERE, "in", script), "-log", "none"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    d = os.path.join(WORK, "model_only")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, tag + ".screen"), "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=d)
    r = open(MEASURE).read().split()
    text = open(os.path.join(d, tag + ".screen")).read()
    return (text if rc == 0 and "ERROR" not in text else None), float(r[0]), int(r[1]) / 1024.0


def last_ke(text):
    rows = [l.split() for l in text.splitlines() if re.match(r"^\s*\d+\s+\d+\s+\S+\s*$", l)]
    return float(rows[-1][2]) if rows else float("nan")


def model_only():
    """A scene pays nothing for what it does not ask for: measured ratios (results/model_only.csv)."""
    reps = 1 if QUICK else 3
    npart, nsteps = (300, 5000) if QUICK else (1000, 15000)
    rows = []
    # 1. LIGGGHTS's own styles only: stock liggghts vs liggghts-idem (alternating, minimum CPU)
    best = {}
    for i in range(reps):
        for name, exe in (("stock liggghts", "/usr/bin/liggghts"), ("liggghts-idem", REAL_EXE)):
            text, cpu, rss = run_lmp(exe, "pour_stock.in", "pour_%s_%d" % (name.split()[0], i), NP=npart, NSTEPS=nsteps)
            b = best.setdefault(name, dict(cpu=cpu, rss=rss, ke=last_ke(text) if text else float("nan")))
            b["cpu"], b["rss"] = min(b["cpu"], cpu), max(b["rss"], rss)
    a, b = best["stock liggghts"], best["liggghts-idem"]
    rows.append(("sphere pour, LIGGGHTS styles only (%d spheres, %d steps)" % (npart, nsteps), "liggghts-idem / stock liggghts",
                 b["cpu"] / a["cpu"], b["rss"] / a["rss"], "kinetic energy at the end %.12g vs %.12g" % (b["ke"], a["ke"])))
    # 2. rotation off where no force depends on it (mu = 0): fix nve vs nve/sphere
    res = {}
    for i in range(reps):
        for integ in ("nve/sphere", "nve"):
            text, cpu, rss = run_lmp(REAL_EXE, "pour_stock.in", "rot_%s_%d" % (integ.replace("/", "_"), i), NP=npart, NSTEPS=nsteps, MU=0.0, INTEGR=integ)
            r = res.setdefault(integ, dict(cpu=cpu, rss=rss, ke=last_ke(text) if text else float("nan")))
            r["cpu"] = min(r["cpu"], cpu)
    a, b = res["nve/sphere"], res["nve"]
    rows.append(("sphere pour, mu = 0 (%d spheres)" % npart, "rotation off (fix nve) / on (fix nve/sphere)", b["cpu"] / a["cpu"], b["rss"] / a["rss"],
                 "kinetic energy at the end %.12g vs %.12g (%.1e relative)" % (b["ke"], a["ke"], abs(b["ke"] - a["ke"]) / a["ke"])))
    return rows


# ---------------------------------------------------------------- running and reporting
# (scene, settings) -> (tag, result, cpu, rss): a setting shared by two knobs runs once, and a
# run.sh started again with the same TRADE_WORKDIR reuses the runs that finished (cache.json)
CACHE = os.path.join(WORK, "cache.json")
RESULTS_SEEN = json.load(open(CACHE)) if os.path.exists(CACHE) else {}
if RESULTS_SEEN:
    print("reusing %d finished runs of %s" % (len(RESULTS_SEEN), CACHE), flush=True)


def save_cache():
    with open(CACHE + ".tmp", "w") as f:
        json.dump(RESULTS_SEEN, f)
    os.replace(CACHE + ".tmp", CACHE)


def run_knob(k):
    rows = []
    for label, par in k["settings"]:
        for scene in k["scenes"]:
            tag = re.sub(r"[^A-Za-z0-9]+", "_", "%s_%s_%s" % (k["name"], scene.__name__[6:], label))
            t0 = time.time()
            key = repr((scene.__name__, sorted((a, str(b)) for a, b in par.items()), NP_PACK))
            if key in RESULTS_SEEN:
                tag, res, cpu, rss = RESULTS_SEEN[key]
            else:
                res, cpu, rss = measured(scene, tag, **dict(par))
                RESULTS_SEEN[key] = (tag, res, cpu, rss)
                save_cache()
            ok = res is not None and "failed" not in res
            row = dict(knob=k["name"], setting=label, scene=scene.__name__[6:], ok=ok, cpu_s=cpu, peak_rss_MB=rss)
            if not ok:
                why = res["failed"] if res else FAILURES.get(os.path.join(WORK, tag), "the run failed (see its screen/log in %s)" % WORK)
                row["info"] = " / ".join(l.strip() for l in why.splitlines() if l.strip())[:300]
            if res and "segment_bytes" in res:
                row["segment_bytes"] = res["segment_bytes"]
            if ok:
                row["cost"] = cpu / (res["sim_time"] * res["particles"])
                row["particles"] = res["particles"]
                row.update(res["metrics"])
                for m, v in res.get("theory", {}).items():
                    row[m + "_theory"] = v
                for m, v in res.get("x", {}).items():
                    row[m + "_x"] = v
                row["info"] = res.get("info", "")
            print("  %-24s %-10s %s cpu %.1f s, %.0f MB, %s (%.0f s)" % (label, row["scene"], "ok " if ok else "FAILED " + row["info"],
                  cpu, rss, ", ".join("%s %s" % (m, "curve" if isinstance(v, list) else "%.6g" % v)
                                      for m, v in (res or {}).get("metrics", {}).items()),
                  time.time() - t0), flush=True)
            rows.append(row)
    # errors against the reference setting of the same scene
    for r in rows:
        ref = next((q for q in rows if q["setting"] == k["ref"] and q["scene"] == r["scene"]), None)
        for m in METRICS.get(r["scene"], []):
            if r.get("ok") and ref and ref.get("ok") and m in r:
                r[m + "_err"] = rel_err(r[m], ref[m])
                if m + "_theory" in r and rel_err(r[m], r[m + "_theory"]) is not None:
                    r[m + "_err_theory"] = rel_err(r[m], r[m + "_theory"])
    return rows


def rel_err(v, ref):
    """|v - ref| / |ref|, absolute against a reference of 0 (e.g. no fine out of the bottom).
    Curves (lists over the same abscissae): the largest deviation over the points where ref is
    defined / the largest |ref| there; None where ref is nowhere defined."""
    if isinstance(ref, list):
        v, ref = np.asarray(v, float), np.asarray(ref, float)
        ok = np.isfinite(ref)
        return float(np.abs(v[ok] - ref[ok]).max() / np.abs(ref[ok]).max()) if ok.any() else None
    return abs(v - ref) / abs(ref) if ref != 0 else abs(v)


METRICS = {"pack": ["porosity"], "impact": ["restitution", "rebound_angle_deg"], "settling": ["settling_velocity"],
           "bed": ["dPdL"], "water_entry": ["fall_speed"], "suffusion": ["permeable_share", "out_share", "porosity"],
           "oblique": ["t4_tangential_restitution", "t4_rebound_spin", "t6_beta", "t7_v1z", "t8_beta"] +
                      ["t4_force_history_%gdeg" % a for a in FORCE_HISTORY_ANGLES],
           "cycle": ["cycle_energy", "cycle_force_amplitude"]}


def cell(v):
    """A CSV cell: a curve (list) is written out in <knob>_curves.csv."""
    return "curve" if isinstance(v, list) else v


def write_knob(k, rows):
    cols = ["knob", "setting", "scene", "ok", "cpu_s", "peak_rss_MB", "particles", "cost"]
    extra = sorted({c for r in rows for c in r} - set(cols) - {"info"})
    with open(os.path.join(RES, k["name"] + ".csv"), "w", newline="") as f:
        f.write("# %s\n# %s; reference setting: %s; cost = CPU s of all processes / (simulated s x particles)\n"
                % (STAMP.replace("\n", "; "), k["title"], k["ref"]))
        w = csv.writer(f)
        w.writerow(cols + extra + ["info"])
        for r in rows:
            w.writerow([cell(r.get(c, "")) for c in cols + extra + ["info"]])
    write_curves(k, rows)
    scenes = [s.__name__[6:] for s in k["scenes"] if not getattr(s, "single_particle", False)]
    panels = [(s, m) for s in scenes for m in METRICS[s]]
    if not panels:
        return
    fig, axs = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 4), squeeze=False)
    for ax, (s, m) in zip(axs[0], panels):
        pts = [r for r in rows if r["scene"] == s and r.get("ok") and m + "_err" in r]
        for r in pts:
            e = max(r[m + "_err"], 1e-6)
            ax.plot(r["cost"], e, "o", color="k" if r["setting"] == k["ref"] else "C0")
            ax.annotate(r["setting"], (r["cost"], e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        for t in (0.01, 0.05, 0.10):
            ax.axhline(t, color="0.7", lw=0.8, ls="--")
        ax.set_xscale("log"); ax.set_yscale("log")
        ax.set_xlabel("cost [CPU s / (simulated s x particle)]")
        ax.set_ylabel("relative error of %s vs %s" % (m, k["ref"]))
        ax.set_title("%s: %s" % (s, m), fontsize=9)
    fig.suptitle(k["title"] + "\n" + STAMP.replace("\n", "; "), fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(RES, k["name"] + ".png"), dpi=110)
    plt.close(fig)


def write_curves(k, rows):
    """The curve measures of a knob: <knob>_curves.csv (every point, with the theory where
    there is one) and <knob>_curves.png (one panel per curve, every setting, theory dashed)."""
    cur = [(r, m) for r in rows if r.get("ok") for m in METRICS[r["scene"]] if isinstance(r.get(m), list)]
    if not cur:
        return
    with open(os.path.join(RES, k["name"] + "_curves.csv"), "w", newline="") as f:
        f.write("# %s\n# %s; reference setting: %s\n" % (STAMP.replace("\n", "; "), k["title"], k["ref"]))
        w = csv.writer(f)
        w.writerow(["setting", "scene", "measure", "x", "value", "theory"])
        for r, m in cur:
            for x, v, t in zip(r[m + "_x"], r[m], r.get(m + "_theory", [float("nan")] * len(r[m]))):
                w.writerow([r["setting"], r["scene"], m, "%.6g" % x, "%.8g" % v, "" if not np.isfinite(t) else "%.8g" % t])
    ms = list(dict.fromkeys(m for _, m in cur))
    nc = 3
    fig, axs = plt.subplots((len(ms) + nc - 1) // nc, nc, figsize=(5 * nc, 3.6 * ((len(ms) + nc - 1) // nc)), squeeze=False)
    for ax, m in zip(axs.flat, ms):
        for i, (r, _) in enumerate([c for c in cur if c[1] == m]):
            ax.plot(r[m + "_x"], r[m], ["o-", "s--", "^:"][i % 3], mfc="none", ms=4, label=r["setting"])
            if i == 0 and m + "_theory" in r:
                ax.plot(r[m + "_x"], r[m + "_theory"], "k--x", lw=1, ms=5, label=CURVE_THEORY.get(r["scene"], "theory"))
        xl, yl = CURVE_LABELS.get(m, ("", m))
        ax.set_xlabel(xl, fontsize=8); ax.set_ylabel(yl, fontsize=8)
        ax.set_title(m, fontsize=9); ax.grid(alpha=0.3)
    for ax in list(axs.flat)[len(ms):]:
        ax.axis("off")
    axs.flat[0].legend(fontsize=7)
    fig.suptitle(k["title"] + " - curve measures\n" + STAMP.replace("\n", "; "), fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(RES, k["name"] + "_curves.png"), dpi=100)
    plt.close(fig)


CURVE_THEORY = {"oblique": "rigid body, gross sliding", "cycle": "Mindlin-Deresiewicz + Masing"}
CURVE_LABELS = {"t4_tangential_restitution": ("test 4: incident angle [deg]", "tangential restitution $v_t'/v_t$"),
                "t4_rebound_spin": ("test 4: incident angle [deg]", "rebound spin $\\omega_y'$ [rad/s]"),
                "t6_beta": ("test 6: $R\\omega_0/V_n$", "$\\beta=-V_s'/V_s$"),
                "t7_v1z": ("test 7 (same spin sense): $\\omega_0$ [rad/s]", "$v_{1z}'$ [m/s]"),
                "t8_beta": ("test 8: $R_1\\omega_0/V_n$", "$\\beta=-V_s'/V_s$"),
                "t4_force_history_10deg": ("test 4, 10 deg: time / contact duration", "$F_t/(\\mu \\max F_n)$"),
                "t4_force_history_20deg": ("test 4, 20 deg: time / contact duration", "$F_t/(\\mu \\max F_n)$"),
                "cycle_energy": ("cycle amplitude / $s_{\\tau,max}$", "energy per cycle / $(\\mu P s_{\\tau,max})$"),
                "cycle_force_amplitude": ("cycle amplitude / $s_{\\tau,max}$", "force amplitude / $(\\mu P)$")}


def summary(all_rows, K, noise, model_rows=None):
    md = ["# Trade study: cost against accuracy per knob", "", "```", STAMP, "```", "",
          "Cost = CPU seconds of all processes of a run / (simulated seconds x particles); error = relative",
          "difference of the error measure from the knob's reference setting (**bold**; absolute where the",
          "reference is 0). Cheapest setting",
          "that keeps the error within 1 %, 5 %, 10 %: measured in this run. `–` = none. The `impact` scene",
          "runs 0.02 s of 12 grains: its cost is mostly start-up (read the `pack` costs for the DEM knobs).", ""]
    if noise:
        md += ["Noise floor of the packing porosity (same setting, insertion seeds %s): relative spread %.2f %%;"
               % (", ".join(str(s) for s in noise["seeds"]), 100 * noise["spread"]),
               "a porosity error below it is not a resolved effect of the knob.", ""]
    for k in K:
        rows = [r for r in all_rows if r["knob"] == k["name"]]
        if not rows:
            continue
        md += ["## %s" % k["title"], "", "[%s.csv](%s.csv), [%s.png](%s.png)" % (k["name"], k["name"], k["name"], k["name"]), ""]
        if os.path.exists(os.path.join(RES, k["name"] + "_curves.csv")):
            md += ["Curves: [%s_curves.csv](%s_curves.csv), [%s_curves.png](%s_curves.png); the error of a curve is its"
                   % ((k["name"],) * 4), "largest deviation from the reference (theory) curve / the largest |value| of that curve.", ""]
        kn = k.get("noise_floor")
        if kn:
            md += ["Noise floor of this knob's packing (reference setting, insertion seeds %s): porosity %s,"
                   % (", ".join(str(x) for x in kn["seeds"]), ", ".join("%.5g" % x for x in kn["values"])),
                   "relative spread %.2f %%; cost %s, relative spread %.1f %% (CPU time of the same run on the shared machine)."
                   % (100 * kn["spread"], ", ".join("%.3g" % x for x in kn["costs"]), 100 * kn["cost_spread"]), ""]
        kn = kn or noise
        cr = k.get("cost_repeats_result")
        if cr and k["ref"] in cr:
            ref = min(cr[k["ref"]])
            md += ["Cost of the packing, %d runs per setting, the settings alternating: minimum, spread ((max - min) / min)"
                   % len(cr[k["ref"]]), "and the minimum's ratio to the reference's:", "",
                   "| setting | cost min | spread | min / reference min |", "|---|---|---|---|"]
            md += ["| %s | %.4g | %.1f %% | %.3f |" % (l, min(c), 100 * (max(c) - min(c)) / min(c), min(c) / ref) for l, c in cr.items()]
            md.append("")
        for sc in k["scenes"]:
            s, single = sc.__name__[6:], getattr(sc, "single_particle", False)
            ms = METRICS[s]
            hdr = ["setting", "cost", "peak MB"] + ["%s" % m for m in ms] + ["err %s" % m for m in ms]
            has_theory = any(m + "_err_theory" in r for r in rows for m in ms)
            if has_theory:
                hdr += ["err vs theory"]
            md += ["Scene `%s`:" % s, "", "| " + " | ".join(hdr) + " |", "|" + "---|" * len(hdr)]
            sr = [r for r in rows if r["scene"] == s]
            for r in sr:
                name = "**%s**" % r["setting"] if r["setting"] == k["ref"] else r["setting"]
                if not r.get("ok"):
                    md.append("| %s | failed: %s | %.0f |" % (name, r.get("info", ""), r["peak_rss_MB"]) + " |" * (len(hdr) - 3))
                    continue
                cells = [name, "n/a (1 particle)" if single else "%.3g" % r["cost"], "%.0f" % r["peak_rss_MB"]] + \
                        ["curve" if isinstance(r[m], list) else "%.5g" % r[m] for m in ms] + \
                        ["%.2f %%" % (100 * r[m + "_err"]) if m + "_err" in r else "" for m in ms]
                if has_theory:
                    cells += ["; ".join("%s %.2f %%" % (m if len(ms) > 1 else "", 100 * r[m + "_err_theory"])
                                        for m in ms if m + "_err_theory" in r)]
                md.append("| " + " | ".join(cells) + " |")
            md.append("")
            for m in ms:
                best = []
                for tol in (0.01, 0.05, 0.10):
                    if s == "pack" and kn and tol < kn["spread"]:
                        best.append("%g %%: not resolvable (noise floor %.1f %%)" % (100 * tol, 100 * kn["spread"]))
                        continue
                    ok = [r for r in sr if r.get("ok") and m + "_err" in r and r[m + "_err"] <= tol]
                    if single:   # cost not meaningful: which settings stay within
                        best.append("%g %%: %s" % (100 * tol, ", ".join(r["setting"] for r in ok) or "–"))
                        continue
                    b = min(ok, key=lambda r: r["cost"]) if ok else None
                    best.append("%g %%: %s" % (100 * tol, ("%s (%.3g)" % (b["setting"], b["cost"])) if b else "–"))
                md.append("- %s %s for `%s`" % ("settings within" if single else "cheapest within", ", ".join(best), m))
            md.append("")
    if model_rows:
        md += ["## A scene pays only for what it asks for", "", "[model_only.csv](model_only.csv)", "",
               "| scene | comparison | CPU ratio | peak-memory ratio | same answer? |", "|---|---|---|---|---|"]
        md += ["| %s | %s | %.3f | %.3f | %s |" % r for r in model_rows]
        md.append("")
    seg = [r for r in all_rows if r.get("segment_bytes")]
    if seg:
        md += ["Exchange segment of the coupled runs (largest size of /dev/shm/idem.* while the run was alive;",
               "its arrays are the fields of docs/fix_couple_foam.md the run's models need):", "",
               "| knob | setting | scene | particles | segment bytes |", "|---|---|---|---|---|"]
        seen = set()
        for r in seg:
            key = (r["scene"], r["setting"])
            if key not in seen:
                seen.add(key)
                md.append("| %s | %s | %s | %s | %d |" % (r["knob"], r["setting"], r["scene"], r.get("particles", ""), r["segment_bytes"]))
        md.append("")
    open(os.path.join(RES, "summary.md"), "w").write("\n".join(md) + "\n")


def noise_floor(**var):
    """The packing scene with the setting var and three insertion seeds: the porosity's relative
    spread (and the cost's)."""
    seeds = [32452843, 49979687, 67867979]
    por, cost = [], []
    for s in seeds:
        key = repr(("noise", s, NP_PACK) + ((tuple(sorted(var.items())),) if var else ()))
        tag = "noise_seed%d%s" % (s, "".join("_" + str(v) for _, v in sorted(var.items())))
        if key not in RESULTS_SEEN:
            RESULTS_SEEN[key] = (tag,) + measured(scene_pack, tag, SEED=s, **var)
            save_cache()
        _, r, cpu, _ = RESULTS_SEEN[key]
        if r and "metrics" in r:
            por.append(r["metrics"]["porosity"])
            cost.append(cpu / (r["sim_time"] * r["particles"]))
    if len(por) < 2:
        return None
    n = dict(seeds=seeds, values=por, spread=(max(por) - min(por)) / np.mean(por),
             costs=cost, cost_spread=(max(cost) - min(cost)) / np.mean(cost))
    print("noise floor %s: porosity %s, relative spread %.4f; cost spread %.4f" % (var, por, n["spread"], n["cost_spread"]), flush=True)
    return n


def cost_repeats(k, rows):
    """The packing of every setting of knob k run k["cost_repeats"] more times, the settings
    alternating (so that a change of the shared machine's load hits them alike): per setting
    the costs of all its packing runs (the first from rows)."""
    out = {r["setting"]: [r["cost"]] for r in rows if r["scene"] == "pack" and r.get("ok")}
    for i in range(k["cost_repeats"]):
        for label, par in k["settings"]:
            key = repr(("cost", k["name"], label, i, NP_PACK))
            tag = re.sub(r"[^A-Za-z0-9]+", "_", "%s_costrep%d_%s" % (k["name"], i, label))
            if key not in RESULTS_SEEN:
                RESULTS_SEEN[key] = (tag,) + measured(scene_pack, tag, **dict(par))
                save_cache()
            _, r, cpu, _ = RESULTS_SEEN[key]
            if r and "metrics" in r and label in out:
                out[label].append(cpu / (r["sim_time"] * r["particles"]))
    print("packing costs, repeated: %s" % out, flush=True)
    return out


def main():
    t0 = time.time()
    K = [k for k in knobs() if ONLY is None or k["name"] in ONLY]
    if any(getattr(sc, "coupled", False) for k in K for sc in k["scenes"]):
        for exe in (os.environ["IDEMFOAM"], os.environ["IDEM_SEGMENT_TOOL"]):
            if not os.access(exe, os.X_OK):
                sys.exit("tradeoff: missing %s, which the coupled knobs need (build the project)" % exe)
    all_rows = []
    noise = None
    if not QUICK and (ONLY is None or "noise" in ONLY or "shape_resolution" in ONLY):
        noise = noise_floor()
    for k in K:
        print("knob %s (reference %s)" % (k["name"], k["ref"]), flush=True)
        if not QUICK and "noise" in k:
            k["noise_floor"] = noise_floor(**k["noise"])
        rows = run_knob(k)
        if not QUICK and k.get("cost_repeats"):
            k["cost_repeats_result"] = cost_repeats(k, rows)
        write_knob(k, rows)
        all_rows += rows
        summary(all_rows, K, noise)
    model_rows = None
    if ONLY is None or "model_only" in ONLY:
        print("model only what the scene requires", flush=True)
        model_rows = model_only()
        with open(os.path.join(RES, "model_only.csv"), "w", newline="") as f:
            f.write("# %s\n" % STAMP.replace("\n", "; "))
            w = csv.writer(f)
            w.writerow(["scene", "comparison", "cpu_ratio", "peak_rss_ratio", "answer"])
            w.writerows(model_rows)
        for r in model_rows:
            print("  %s: %s: CPU %.3f, peak memory %.3f; %s" % r, flush=True)
        summary(all_rows, K, noise, model_rows)
    with open(os.path.join(RES, "runs.csv"), "w", newline="") as f:
        cols = sorted({c for r in all_rows for c in r})
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows({c: cell(v) for c, v in r.items()} for r in all_rows)
    failed = [r for r in all_rows if not r.get("ok")]
    print("trade study: %d runs, %d failed (listed in summary.md), %.0f s" % (len(all_rows), len(failed), time.time() - t0))


if __name__ == "__main__":
    main()
