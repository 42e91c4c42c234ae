#!/usr/bin/python3
"""Chung & Ooi (2011) particle-impact benchmarks for `hertz/mindlin` (iDEM) and stock LIGGGHTS.

Runs the LIGGGHTS scenes in in/ (one LIGGGHTS at a time), compares every run with theory
(Hertz impact theory, the restitution of a damped Hertz impact, the rigid-body result of an
oblique impact in gross sliding) and writes one CSV + one PNG per test into results/.

    /usr/bin/python3 analyse.py [--quick] [--exe PATH] [--stock-exe PATH] [--workdir DIR]
                                [--under-test idem|stock]

Exit status 1 if any comparison fails its tolerance; the last line is "N passed, M failed".
Parameters and their sources: README.md in this folder.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
INDIR = os.path.join(HERE, "in")
RESULTS = os.path.join(HERE, "results")

# --------------------------------------------------------------------------------------
# Materials (Chung & Ooi 2011, Table 1, as reproduced by the Yade, Kratos and PySPH
# benchmark scripts; see README.md for which value comes from where).
# --------------------------------------------------------------------------------------
MAT = {
    "glass":        dict(E=4.8e10, nu=0.20, rho=2800.0),
    "limestone":    dict(E=2.0e10, nu=0.25, rho=2500.0),
    "al_alloy_t2":  dict(E=7.0e10, nu=0.30, rho=2699.0),   # test 2 value set
    "mg_alloy":     dict(E=4.0e10, nu=0.35, rho=1800.0),
    "al_oxide":     dict(E=3.8e11, nu=0.23, rho=4000.0),
    "cast_iron":    dict(E=1.0e11, nu=0.25, rho=7000.0),
    "al_alloy":     dict(E=7.0e10, nu=0.33, rho=2700.0),   # tests 4, 6, 7, 8
    "steel":        dict(E=2.08e11, nu=0.30, rho=7850.0),
    "polyethylene": dict(E=1.0e9, nu=0.40, rho=1400.0),
    "nylon":        dict(E=2.5e9, nu=0.40, rho=1000.0),
    "copper":       dict(E=1.2e11, nu=0.35, rho=8900.0),   # UNCONFIRMED, see README
}
WALL_STIFFNESS_FACTOR = 1000.0  # "rigid" wall: E_wall = 1000 E_sphere (as the Yade scripts)
HERTZ_TC = 2.0 * 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)  # 2.94328...

TOL_HERTZ = 0.01      # tests 1-2
TOL_E_EXACT = 0.01    # test 3, absolute, exact mapping vs requested e
TOL_E_THEORY = 0.005  # test 3, absolute, obtained e vs damped-Hertz theory for that eta
TOL_SLIDE = 0.02      # tests 4-8, gross-sliding impulses vs rigid-body theory
TOL_ROUNDING = 1e-9   # stock vs idem normal force, relative to F_max
SLIDE_MARGIN = 1.25   # a point counts as "gross sliding" if |s0| >= margin * 3.5 mu (1+e) Vn


def sphere_mass(R, rho):
    return 4.0 / 3.0 * math.pi * R ** 3 * rho


def reduced_modulus(m1, m2):
    return 1.0 / ((1 - m1["nu"] ** 2) / m1["E"] + (1 - m2["nu"] ** 2) / m2["E"])


def wall_material(m):
    return dict(E=m["E"] * WALL_STIFFNESS_FACTOR, nu=m["nu"], rho=m["rho"])


def hertz_impact(Estar, Rstar, mstar, v):
    """Maximum overlap, maximum force, contact duration of an elastic Hertz impact
    at relative normal speed v (Johnson 1985, ch. 11)."""
    dmax = (15.0 * mstar * v * v / (16.0 * Estar * math.sqrt(Rstar))) ** 0.4
    fmax = 4.0 / 3.0 * Estar * math.sqrt(Rstar) * dmax ** 1.5
    return dmax, fmax, HERTZ_TC * dmax / v


def tsuji_eta(e):
    if e >= 1.0:
        return 0.0
    le = math.log(e)
    return -le / math.sqrt(math.pi ** 2 + le * le)


def damped_hertz_restitution(eta, n=20000, clamp=False):
    """Restitution of a free head-on Hertz impact with the s^{1/4} dashpot of damping ratio
    eta (F = K s^{3/2} + sqrt(5) eta sqrt(m K) s^{1/4} ds/dt, force allowed to pull, the
    contact ends when s returns to 0). Dimensionless: m = K = v0 = 1. RK4, fixed step."""
    if eta == 0.0:
        return 1.0
    c = math.sqrt(5.0) * eta

    def acc(s, u):  # u = ds/dt (positive approaching)
        sp = max(s, 0.0)
        f = sp ** 1.5 + c * sp ** 0.25 * u
        return -max(f, 0.0) if clamp else -f

    tc0 = HERTZ_TC * (15.0 / 16.0) ** 0.4
    h = tc0 / n
    s, u = 0.0, 1.0
    for _ in range(10 * n):
        k1s, k1u = u, acc(s, u)
        k2s, k2u = u + 0.5 * h * k1u, acc(s + 0.5 * h * k1s, u + 0.5 * h * k1u)
        k3s, k3u = u + 0.5 * h * k2u, acc(s + 0.5 * h * k2s, u + 0.5 * h * k2u)
        k4s, k4u = u + h * k3u, acc(s + h * k3s, u + h * k3u)
        s_new = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s)
        u_new = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u)
        if s_new <= 0.0 and u_new < 0.0:
            # linear interpolation of the exit speed at s = 0
            frac = s / (s - s_new)
            return -(u + frac * (u_new - u))
        s, u = s_new, u_new
    raise RuntimeError("damped Hertz integration did not end")


# --------------------------------------------------------------------------------------
# Running LIGGGHTS
# --------------------------------------------------------------------------------------
class Runner:
    def __init__(self, exe, stock_exe, workdir):
        self.exe = {"idem": exe, "stock": stock_exe}
        self.workdir = workdir
        self.count = 0
        self.seconds = 0.0

    # configuration label -> (executable, limitForce, restitutionMapping or None = from the case)
    CONFIGS = {"idem": ("idem", "off", None),            # defaults of hertz/mindlin
               "idem_limit": ("idem", "on", "exact"),    # no tension, exact restitution
               "idem_limit_tsuji": ("idem", "on", "tsuji"),
               "stock": ("stock", "off", None),          # defaults of gran hertz/history
               "stock_limit": ("stock", "on", None)}

    def run(self, scene, name, model, var):
        exe_key, limit, mapping = self.CONFIGS[model]
        rundir = os.path.join(self.workdir, model, name)
        os.makedirs(rundir, exist_ok=True)
        dump = os.path.join(rundir, "traj.dump")
        if os.path.exists(dump):
            os.remove(dump)
        var = dict(var)
        var.update(model=exe_key, indir=INDIR, dump=dump, limit=limit)
        var.setdefault("mapping", "tsuji")
        if mapping is not None:
            var["mapping"] = mapping
        cmd = [self.exe[exe_key], "-in", os.path.join(INDIR, scene + ".in"), "-log", "none"]
        for k, v in var.items():
            cmd += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
        with open(os.path.join(rundir, "cmd.txt"), "w") as f:
            f.write(" ".join(cmd) + "\n")
        t0 = time.time()
        with open(os.path.join(rundir, "screen.txt"), "w") as out:
            p = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=rundir)
        self.seconds += time.time() - t0
        self.count += 1
        if p.returncode != 0 or not os.path.exists(dump):
            with open(os.path.join(rundir, "screen.txt")) as f:
                tail = "".join(f.readlines()[-15:])
            raise RuntimeError(f"LIGGGHTS failed ({model}, {name}, rc={p.returncode}):\n"
                               f"  {' '.join(cmd)}\n{tail}")
        return read_dump(dump)


def read_dump(path):
    """Returns dict atom_id -> array (nframes, 12): x y z vx vy vz fx fy fz wx wy wz."""
    rows = {}
    with open(path) as f:
        for line in f:
            t = line.split()
            if len(t) == 13:
                rows.setdefault(int(t[0]), []).append([float(v) for v in t[1:]])
    return {k: np.array(v) for k, v in rows.items()}


X, Y, Z, VX, VY, VZ, FX, FY, FZ, WX, WY, WZ = range(12)


def wall_case(mat, R, vn, vt=0.0, wy=0.0, e=1.0, mu=0.0, per_tc=1000, mapping="tsuji"):
    """Sphere of material `mat` hitting the wall z=0 at normal speed vn (> 0)."""
    m = MAT[mat]
    w = wall_material(m)
    Es = reduced_modulus(m, w)
    mass = sphere_mass(R, m["rho"])
    dmax, fmax, tc = hertz_impact(Es, R, mass, vn)
    dt = tc / per_tc
    nsteps = int(3 + 2.5 * per_tc) + 10
    L = max(4.0 * R, R + (abs(vt) + abs(wy) * R + vn) * nsteps * dt * 2.0)
    var = dict(R=R, rho=m["rho"], z0=R + 3.0 * dt * vn, vx=vt, vz=-vn, wy=wy,
               E1=m["E"], nu1=m["nu"], E2=w["E"], nu2=w["nu"], e=e, mu=mu, dt=dt,
               nsteps=nsteps, every=1, L=L, mapping=mapping)
    info = dict(mat=mat, R=R, mass=mass, inertia=0.4 * mass * R * R, Estar=Es, Rstar=R,
                mstar=mass, vn=vn, vt=vt, wy=wy, e=e, mu=mu, dt=dt, hertz=(dmax, fmax, tc))
    return var, info


def pair_case(mat1, mat2, R1, R2, v1x, v2x, v1z=0.0, v2z=0.0, w1y=0.0, w2y=0.0, e=1.0, mu=0.0,
              per_tc=1000, mapping="tsuji"):
    a, b = MAT[mat1], MAT[mat2]
    Es = reduced_modulus(a, b)
    m1, m2 = sphere_mass(R1, a["rho"]), sphere_mass(R2, b["rho"])
    ms = m1 * m2 / (m1 + m2)
    Rs = R1 * R2 / (R1 + R2)
    vn = v1x - v2x
    dmax, fmax, tc = hertz_impact(Es, Rs, ms, vn)
    dt = tc / per_tc
    gap = 3.0 * dt * vn
    nsteps = int(3 + 2.5 * per_tc) + 10
    vmax = max(abs(v) for v in (v1x, v2x, v1z, v2z)) + max(abs(w1y) * R1, abs(w2y) * R2)
    L = max(R1, R2) * 3.0 + R1 + R2 + vmax * nsteps * dt * 2.0
    var = dict(R1=R1, R2=R2, rho1=a["rho"], rho2=b["rho"], x1=-R1 - 0.5 * gap, x2=R2 + 0.5 * gap,
               v1x=v1x, v2x=v2x, v1z=v1z, v2z=v2z, w1y=w1y, w2y=w2y,
               E1=a["E"], nu1=a["nu"], E2=b["E"], nu2=b["nu"], e=e, mu=mu, dt=dt,
               nsteps=nsteps, every=1, L=L, mapping=mapping)
    info = dict(R1=R1, R2=R2, m1=m1, m2=m2, I1=0.4 * m1 * R1 * R1, I2=0.4 * m2 * R2 * R2,
                Estar=Es, Rstar=Rs, mstar=ms, vn=vn, e=e, mu=mu, dt=dt,
                hertz=(dmax, fmax, tc), v1z=v1z, v2z=v2z, w1y=w1y, w2y=w2y)
    return var, info


def wall_series(d, info):
    a = d[1]
    R = info["R"]
    return dict(overlap=R - a[:, Z], fn=a[:, FZ], ft=a[:, FX], vx=a[:, VX], vz=a[:, VZ],
                wy=a[:, WY], t=np.arange(len(a)) * info["dt"])


def pair_series(d, info):
    a, b = d[1], d[2]
    ov = info["R1"] + info["R2"] - (b[:, X] - a[:, X])
    return dict(overlap=ov, fn=-a[:, FX], ft=a[:, FZ], a=a, b=b,
                t=np.arange(len(a)) * info["dt"])


def contact_stats(s, dt):
    on = s["overlap"] > 0.0
    if not on.any():
        raise RuntimeError("no contact happened")
    if on[-1]:
        raise RuntimeError("still in contact at the end of the run")
    # duration from the interpolated zero crossings of the overlap (not a count of steps)
    ov = s["overlap"]
    i0 = np.argmax(on)                       # first step in contact
    i1 = len(on) - 1 - np.argmax(on[::-1])   # last step in contact
    t_in = (i0 - 1) + (-ov[i0 - 1]) / (ov[i0] - ov[i0 - 1]) if i0 > 0 else 0.0
    t_out = i1 + ov[i1] / (ov[i1] - ov[i1 + 1])
    return dict(dmax=ov.max(), fmax=s["fn"].max(), tc=(t_out - t_in) * dt)


# --------------------------------------------------------------------------------------
# Rigid-body theory of an oblique impact (2-D: normal n = +x or +z, tangent t, spin y)
# --------------------------------------------------------------------------------------
def rigid_body_wall(vn, s0, vt0, wy0, R, e, mu):
    """Sphere on a wall; slip s = vx - R wy. Returns (vt', wy', regime)."""
    Jn_over_m = (1.0 + e) * vn                  # normal impulse / m
    stick_need = abs(s0) / 3.5                  # |friction impulse|/m that stops slip
    if abs(s0) >= 3.5 * mu * (1.0 + e) * vn:
        jt = mu * Jn_over_m
        regime = "sliding"
    else:
        jt = stick_need
        regime = "sticking(rigid)"
    sg = math.copysign(1.0, s0) if s0 != 0 else 0.0
    vt1 = vt0 - sg * jt
    # torque about y of the friction force (-sg * jt * m x_hat) applied at r = -R z_hat:
    # (r x F)_y = -R * F_x  ->  d(wy) = -R * (-sg jt m) / (0.4 m R^2) = sg jt / (0.4 R)
    wy1 = wy0 + sg * jt / (0.4 * R)
    return vt1, wy1, regime


def rigid_body_pair(info, e):
    """Two spheres, normal +x from 1 to 2, tangent z, spin y.
    Slip s = (v1z - R1 w1y) - (v2z + R2 w2y). Returns dict of final tangential quantities."""
    m1, m2, R1, R2, I1, I2 = (info[k] for k in ("m1", "m2", "R1", "R2", "I1", "I2"))
    s0 = (info["v1z"] - R1 * info["w1y"]) - (info["v2z"] + R2 * info["w2y"])
    ms = info["mstar"]
    Jn = ms * (1.0 + e) * info["vn"]
    comp = 1 / m1 + 1 / m2 + R1 * R1 / I1 + R2 * R2 / I2
    if abs(s0) >= info["mu"] * Jn * comp:
        Jt, regime = info["mu"] * Jn, "sliding"
    else:
        Jt, regime = abs(s0) / comp, "sticking(rigid)"
    sg = math.copysign(1.0, s0) if s0 != 0 else 0.0
    P1 = -sg * Jt   # tangential (z) impulse on sphere 1
    # sphere 1: r1 = +R1 x -> (r1 x P1 z)_y = -R1 * P1 ; sphere 2: r2 = -R2 x, impulse -P1 -> -R2*P1
    return dict(s0=s0, v1z=info["v1z"] + P1 / m1, v2z=info["v2z"] - P1 / m2,
                w1y=info["w1y"] - R1 * P1 / I1, w2y=info["w2y"] - R2 * P1 / I2, regime=regime,
                Jn=Jn, Jt=Jt)



# --------------------------------------------------------------------------------------
# Tangential load cycle at constant normal load (in/tangential_cycle.in)
# --------------------------------------------------------------------------------------
def masing_loop(amp):
    """Mindlin-Deresiewicz under Masing's rules, displacement-controlled cycle of amplitude
    amp (in units of the full-slip displacement s_t,max, eq. 14 of the seed paper) at constant
    normal load P: energy dissipated per cycle / (mu P s_t,max) and force amplitude / (mu P).
    Virgin curve F/(mu P) = 1 - (1 - s/s_t,max)^{3/2} (eq. 12), the branches twice its size."""
    f = lambda d: 1.0 - (1.0 - np.minimum(d, 1.0)) ** 1.5      # noqa: E731
    d = np.linspace(-amp, amp, 4001)
    ta = float(f(amp))
    upper, lower = ta - 2.0 * f((amp - d) / 2.0), -ta + 2.0 * f((d + amp) / 2.0)
    return abs(float(np.trapz(upper - lower, d))), ta


CYCLE = dict(mat="al_alloy", R=0.01, DN=1e-5, e=0.5, mu=0.4, PERIOD=100.0, n=2000)


def tangential_cycle(runner, name, model, amp, **law):
    """Two equal spheres (CYCLE: Al alloy, R = 10 mm) at a fixed overlap of 10 um, sphere 2
    moved tangentially by A sin(2 pi t / 100 s), A = amp s_t,max (eq. 14), for 1.25 cycles of
    n steps (slow: the dashpot's share of the loop is < 1e-3). law: -var of the contact model
    (tangential, tangential_damping). Returns (energy dissipated in the last full cycle /
    (mu P s_t,max), tangential force amplitude / (mu P)), P the Hertz load."""
    c = CYCLE
    m = MAT[c["mat"]]
    P = 4.0 / 3.0 * reduced_modulus(m, m) * math.sqrt(c["R"] / 2) * c["DN"] ** 1.5
    smax = c["mu"] * c["DN"] / (2 * (1 - m["nu"]) / (2 - m["nu"]))
    n, dt = c["n"], c["PERIOD"] / c["n"]
    var = dict(R=c["R"], E=m["E"], nu=m["nu"], rho=m["rho"], e=c["e"], mu=c["mu"], DN=c["DN"],
               A=amp * smax, PERIOD=c["PERIOD"], dt=dt, nsteps=n * 5 // 4, **law)
    d = runner.run("tangential_cycle", name, model, var)
    # the contact's tangential displacement is the sum of v dt over the steps, half a step
    # ahead of z (a linear spring would otherwise show a loop of pi k A^2 sin(pi / n))
    z = d[2][n // 4:, Z] + 0.5 * dt * d[2][n // 4:, VZ]
    f = -d[2][n // 4:, FZ]                                  # the force that moves sphere 2
    return abs(float(np.trapz(f, z))) / (c["mu"] * P * smax), 0.5 * (f.max() - f.min()) / (c["mu"] * P)

# --------------------------------------------------------------------------------------
class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0
        self.lines = []

    def check(self, label, ok, detail):
        if ok:
            self.passed += 1
        else:
            self.failed += 1
        line = f"[{'PASS' if ok else 'FAIL'}] {label}: {detail}"
        self.lines.append(line)
        print(line, flush=True)


def write_csv(name, header, rows):
    with open(os.path.join(RESULTS, name), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in r])


def fmt_pct(x):
    return f"{100 * x:+.3f}%"


# --------------------------------------------------------------------------------------
# Tests
# --------------------------------------------------------------------------------------
def test_normal_elastic(runner, checks, models, quick, which):
    """Tests 1 (two spheres) and 2 (sphere-wall): Hertz theory."""
    if which == 1:
        mats = ["glass"] if quick else ["glass", "limestone"]
        title = "Test 1: elastic normal impact of two identical spheres (R = 10 mm, 10 m/s each)"
    else:
        mats = ["al_alloy_t2"] if quick else ["al_alloy_t2", "mg_alloy"]
        title = "Test 2: elastic normal impact of a sphere with a rigid plane (R = 0.1 m, 0.2 m/s)"
    rows = []
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    series = {}
    for mat in mats:
        for model in models:
            if which == 1:
                var, info = pair_case(mat, mat, 0.010, 0.010, 10.0, -10.0, per_tc=2000)
                s = pair_series(runner.run("sphere_sphere", f"t1_{mat}", model, var), info)
            else:
                var, info = wall_case(mat, 0.10, 0.2, per_tc=2000)
                s = wall_series(runner.run("sphere_wall", f"t2_{mat}", model, var), info)
            st = contact_stats(s, info["dt"])
            th = info["hertz"]
            series[(mat, model)] = s
            for q, sim, ref in (("max_overlap_m", st["dmax"], th[0]), ("max_force_N", st["fmax"], th[1]),
                                ("contact_duration_s", st["tc"], th[2])):
                err = sim / ref - 1.0
                rows.append([mat, model, q, sim, ref, err, "yes" if abs(err) < TOL_HERTZ else "no"])
                if model == models[0]:
                    checks.check(f"test{which} {mat} {model} {q}", abs(err) < TOL_HERTZ,
                                 f"sim {sim:.6g} vs Hertz {ref:.6g} ({fmt_pct(err)}, tol 1%)")
            if model == models[0]:
                Kh = 4.0 / 3.0 * info["Estar"] * math.sqrt(info["Rstar"])
                on = s["overlap"] > 0
                ax[0].plot(s["overlap"][on] * 1e6, s["fn"][on] / 1e3, lw=2, label=f"{mat} ({model})")
                dd = np.linspace(0, th[0], 200)
                ax[0].plot(dd * 1e6, Kh * dd ** 1.5 / 1e3, "k--", lw=1)
                ax[1].plot(s["t"][on] * 1e6 - s["t"][on][0] * 1e6, s["fn"][on] / 1e3, lw=2,
                           label=f"{mat} ({model})")
    ax[0].plot([], [], "k--", label="Hertz $F=\\frac{4}{3}E^*\\sqrt{R^*}\\delta^{3/2}$")
    ax[0].set_xlabel("overlap [µm]"); ax[0].set_ylabel("normal force [kN]"); ax[0].legend(fontsize=8)
    ax[1].set_xlabel("time since first contact [µs]"); ax[1].set_ylabel("normal force [kN]")
    ax[1].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, f"test{which}.png"), dpi=120)
    plt.close(fig)
    write_csv(f"test{which}.csv", ["material", "model", "quantity", "simulated", "hertz_theory",
                                   "rel_error", "within_1pct"], rows)
    return series


def test_restitution(runner, checks, models, quick):
    """Test 3: normal impact with restitution 0.2..1 on a rigid plane."""
    mats = ["al_oxide"] if quick else ["al_oxide", "cast_iron"]
    elist = [0.2, 0.6, 1.0] if quick else [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    combos = []
    for model in models:
        combos.append((model, "tsuji"))
        if model == "idem":
            combos += [(model, "exact"), ("idem_limit_tsuji", "tsuji"), ("idem_limit", "exact")]
    rows = []
    theory_cache = {}
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for mat in mats:
        for model, mapping in combos:
            got = []
            for e in elist:
                var, info = wall_case(mat, 0.0025, 3.9, e=e, per_tc=1000, mapping=mapping)
                s = wall_series(runner.run("sphere_wall", f"t3_{mat}_e{e}_{mapping}", model, var), info)
                contact_stats(s, info["dt"])
                eo = s["vz"][-1] / 3.9
                eta = tsuji_eta(e)
                clamp = model.startswith("idem_limit")
                if (eta, clamp) not in theory_cache:
                    theory_cache[(eta, clamp)] = damped_hertz_restitution(eta, clamp=clamp)
                e_th = theory_cache[(eta, clamp)] if mapping == "tsuji" else e
                got.append(eo)
                rows.append([mat, model, mapping, e, eo, e_th, eo - e_th])
                if model.startswith("idem") or models == ["stock"]:
                    if mapping == "exact":
                        checks.check(f"test3 {mat} {model}/{mapping} e={e}", abs(eo - e) < TOL_E_EXACT,
                                     f"obtained {eo:.5f} vs requested {e} (tol ±{TOL_E_EXACT})")
                    else:
                        checks.check(f"test3 {mat} {model}/{mapping} e={e}", abs(eo - e_th) < TOL_E_THEORY,
                                     f"obtained {eo:.5f}; damped-Hertz theory for eta(tsuji) "
                                     f"{e_th:.5f}; requested {e} (tol ±{TOL_E_THEORY} vs theory)")
            mk = {"tsuji": "o", "exact": "s"}[mapping]
            ax.plot(elist, got, mk, mfc="none", ms=8 if model.startswith("idem") else 5,
                    label=f"{mat}, {model}, {mapping} mapping")
    ee = np.linspace(0.05, 1.0, 40)
    ax.plot(ee, [damped_hertz_restitution(tsuji_eta(x), n=4000) for x in ee], "k--", lw=1,
            label="theory: Hertz + $s^{1/4}$ dashpot, $\\eta$ of eq. 13")
    ax.plot(ee, [damped_hertz_restitution(tsuji_eta(x), n=4000, clamp=True) for x in ee], "k-.", lw=1,
            label="theory: same, force clamped at 0 (limitForce on)")
    ax.plot([0, 1], [0, 1], "k:", lw=1, label="obtained = requested")
    ax.set_xlabel("requested restitution coefficient"); ax.set_ylabel("obtained restitution coefficient")
    ax.set_title("Test 3: normal impact, R = 2.5 mm, 3.9 m/s, rigid plane", fontsize=10)
    ax.legend(fontsize=7); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, "test3.png"), dpi=120); plt.close(fig)
    write_csv("test3.csv", ["material", "config", "mapping", "e_requested", "e_obtained",
                            "e_theory_for_mapping", "obtained_minus_theory"], rows)


STYLE = {"idem_limit": dict(marker="o", mfc="none", ls="-"),
         "idem": dict(marker="^", mfc="none", ls="--", ms=5),
         "stock": dict(marker="x", ls=":"),
         "stock_limit": dict(marker="+", ls="-.")}


def slide_checks(checks, label, model, under_test, pairs):
    """pairs: list of (name, sim, theory, scale) -> relative error of the friction-induced change."""
    worst = 0.0
    for name, sim, th, ref in pairs:
        err = abs(sim - th) / abs(ref)
        worst = max(worst, err)
    ok = worst < TOL_SLIDE
    if model == under_test:
        checks.check(label, ok, f"worst relative error of the tangential/angular impulse {fmt_pct(worst)} "
                                f"(tol 2%)")
    return worst


def test4(runner, checks, models, quick, under_test):
    """Oblique impact, constant resultant speed 3.9 m/s, incident angle 5..85 deg."""
    mats = ["al_oxide"] if quick else ["al_oxide", "al_alloy"]
    angles = [60.0] if quick else [float(a) for a in range(5, 90, 5)]
    V, R, e, mu = 3.9, 0.0025, 0.98, 0.092
    rows = []
    res = {}
    for mat in mats:
        for model in models:
            for th in angles:
                vn, vt = V * math.cos(math.radians(th)), V * math.sin(math.radians(th))
                var, info = wall_case(mat, R, vn, vt=vt, e=e, mu=mu)
                s = wall_series(runner.run("sphere_wall", f"t4_{mat}_{th:g}", model, var), info)
                contact_stats(s, info["dt"])
                vt1, vn1, w1 = s["vx"][-1], s["vz"][-1], s["wy"][-1]
                em = vn1 / vn
                vt_th, w_th, regime = rigid_body_wall(vn, vt, vt, 0.0, R, em, mu)
                s1 = vt1 - R * w1
                worst = float("nan")
                if abs(vt) >= SLIDE_MARGIN * 3.5 * mu * (1 + em) * vn:
                    worst = slide_checks(checks, f"test4 {mat} {model} {th:g} deg (gross sliding)", model,
                                         under_test, [("dvt", vt1 - vt, vt_th - vt, vt_th - vt),
                                                      ("dw", w1, w_th, w_th)])
                rows.append([mat, model, th, vn, vt, em, vt1 / vt, vt_th / vt, w1, w_th,
                             math.degrees(math.atan2(s1, vn1)),
                             math.degrees(math.atan2(vt_th - R * w_th, em * vn)), regime, worst])
                res[(mat, model, th)] = (s, info)
    write_csv("test4.csv", ["material", "model", "incident_angle_deg", "vn0", "vt0", "e_normal_obtained",
                            "et_sim", "et_rigid_body", "omega1_sim", "omega1_rigid_body",
                            "rebound_angle_contact_sim_deg", "rebound_angle_rigid_body_deg",
                            "rigid_body_regime", "sliding_impulse_rel_error"], rows)
    if quick:
        return res
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for mat in mats:
        for model in models:
            r = [x for x in rows if x[0] == mat and x[1] == model]
            th = [x[2] for x in r]
            st = STYLE[model]
            ax[0].plot(th, [x[6] for x in r], label=f"{mat} {model}", **st)
            ax[1].plot(th, [x[8] for x in r], label=f"{mat} {model}", **st)
            ax[2].plot(th, [x[10] for x in r], label=f"{mat} {model}", **st)
        r = [x for x in rows if x[0] == mat and x[1] == models[0]]
        th = [x[2] for x in r]
        ax[0].plot(th, [x[7] for x in r], "k--", lw=1)
        ax[1].plot(th, [x[9] for x in r], "k--", lw=1)
        ax[2].plot(th, [x[11] for x in r], "k--", lw=1)
    ax[0].plot([], [], "k--", label="rigid body (stick: 5/7; slide: $1-\\mu(1+e)/\\tan\\theta$)")
    ax[0].set_ylabel("tangential restitution $v_t'/v_t$")
    ax[1].set_ylabel("rebound angular velocity $\\omega_y'$ [rad/s]")
    ax[2].set_ylabel("rebound angle of the contact point [deg]")
    for a in ax:
        a.set_xlabel("incident angle [deg]"); a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle("Test 4: oblique impact at |V| = 3.9 m/s, R = 2.5 mm, e = 0.98, mu = 0.092", fontsize=10)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, "test4.png"), dpi=120); plt.close(fig)
    return res


def test_wall_oblique(runner, checks, models, under_test, which):
    """Test 5 (constant vn, varying vt) and test 6 (constant vn, varying spin, no vt)."""
    if which == 5:
        mats, R, vn, e, mu = ["steel", "polyethylene"], 1e-5, 5.0, 1.0, 0.3
        xs = [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 12.0, 14.0]
    else:
        mats, R, vn, e, mu = ["al_alloy", "nylon"], 0.1, 0.2, 0.5, 0.4
        xs = [0.1, 0.2, 0.4, 0.7, 1.0, 1.4, 1.8, 2.1, 2.5, 3.0, 4.0, 5.0, 7.0, 10.0, 15.0, 21.0]
    rows = []
    for mat in mats:
        for model in models:
            for x in xs:
                if which == 5:
                    vt, wy = x * mu * vn, 0.0   # x = Vt / (mu Vn)
                else:
                    vt, wy = 0.0, -x * vn / R   # x = tan(incident angle) = |s0| / Vn
                s0 = vt - R * wy
                var, info = wall_case(mat, R, vn, vt=vt, wy=wy, e=e, mu=mu)
                s = wall_series(runner.run("sphere_wall", f"t{which}_{mat}_{x:g}", model, var), info)
                contact_stats(s, info["dt"])
                vt1, vn1, w1 = s["vx"][-1], s["vz"][-1], s["wy"][-1]
                em = vn1 / vn
                vt_th, w_th, regime = rigid_body_wall(vn, s0, vt, wy, R, em, mu)
                s1, s1_th = vt1 - R * w1, vt_th - R * w_th
                worst = float("nan")
                if abs(s0) >= SLIDE_MARGIN * 3.5 * mu * (1 + em) * vn:
                    worst = slide_checks(checks, f"test{which} {mat} {model} x={x:g} (gross sliding)", model,
                                         under_test, [("dvt", vt1 - vt, vt_th - vt, vt_th - vt),
                                                      ("dw", w1 - wy, w_th - wy, w_th - wy)])
                rows.append([mat, model, x, vn, vt, wy, em, vt1, vt_th, w1, w_th, s1, s1_th,
                             s1 / (mu * vn1), s1_th / (mu * em * vn), R * w1 / (mu * vn),
                             R * w_th / (mu * vn), -s1 / s0, -s1_th / s0,
                             3.5 * mu * (1 + em) * vn / abs(s0), regime, worst])
    write_csv(f"test{which}.csv",
              ["material", "model", "x_param", "vn0", "vt0", "omega0", "e_normal_obtained",
               "vt1_sim", "vt1_rigid", "omega1_sim", "omega1_rigid", "s1_sim", "s1_rigid",
               "s1_over_mu_vn1_sim", "s1_over_mu_vn1_rigid", "R_omega1_over_mu_vn_sim",
               "R_omega1_over_mu_vn_rigid", "beta_sim", "beta_rigid", "X=3.5mu(1+e)vn/|s0|",
               "rigid_body_regime", "sliding_impulse_rel_error"], rows)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for mat in mats:
        for model in models:
            r = [q for q in rows if q[0] == mat and q[1] == model]
            st = STYLE[model]
            if which == 5:
                ax[0].plot([q[2] for q in r], [q[13] for q in r], label=f"{mat} {model}", **st)
                ax[1].plot([q[2] for q in r], [q[15] for q in r], label=f"{mat} {model}", **st)
            else:
                ax[0].plot([q[19] for q in r], [q[17] for q in r], label=f"{mat} {model}", **st)
                ax[1].plot([q[2] for q in r], [q[11] / q[3] / q[6] for q in r], label=f"{mat} {model}", **st)
        r = sorted([q for q in rows if q[0] == mat and q[1] == models[0]], key=lambda q: q[2])
        if which == 5:
            ax[0].plot([q[2] for q in r], [q[14] for q in r], "k--", lw=1)
            ax[1].plot([q[2] for q in r], [q[16] for q in r], "k--", lw=1)
        else:
            ax[0].plot([q[19] for q in r], [q[18] for q in r], "k--", lw=1)
            ax[1].plot([q[2] for q in r], [q[12] / q[3] / q[6] for q in r], "k--", lw=1)
    ax[0].plot([], [], "k--", label="rigid body (gross sliding / no-slip)")
    if which == 5:
        ax[0].set_xlabel("normalised incident angle $V_t/(\\mu V_n)$")
        ax[0].set_ylabel("normalised recoil $V'_{st}/(\\mu V'_n)$ (contact point)")
        ax[1].set_xlabel("normalised incident angle $V_t/(\\mu V_n)$")
        ax[1].set_ylabel("normalised spin $R\\omega'/(\\mu V_n)$")
        title = "Test 5: constant Vn = 5 m/s, varying Vt, R = 10 µm, e = 1, mu = 0.3"
    else:
        ax[0].set_xlabel("$3.5\\mu(1+e)V_n/|V_s|$"); ax[0].set_ylabel("$\\beta=-V'_s/V_s$ (contact point)")
        ax[1].set_xlabel("tan(incident angle) $= R\\omega_0/V_n$")
        ax[1].set_ylabel("tan(recoil angle) $V'_s/V'_n$")
        ax[0].set_xlim(0, 6)
        title = "Test 6: constant Vn = 0.2 m/s, varying spin, R = 0.1 m, e = 0.5, mu = 0.4"
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, f"test{which}.png"), dpi=120); plt.close(fig)


def test_pair_oblique(runner, checks, models, under_test, which):
    """Test 7 (two identical spheres with spin) and test 8 (unequal spheres, spin)."""
    e, mu, vn = 0.5, 0.4, 0.2
    rows = []
    if which == 7:
        mats = ["al_alloy", "copper"]
        variants = ["opposite", "same"]
        params = [2.0 * math.tan(math.radians(5.0 * i)) for i in range(1, 18)]  # omega0 [rad/s]
    else:
        mats = ["al_alloy", "nylon"]
        variants = ["R2=5R1"]
        params = [0.1, 0.2, 0.4, 0.7, 1.0, 1.4, 1.8, 2.1, 2.5, 3.0, 4.0, 5.0, 7.0, 10.0, 15.0, 21.0]
    for mat in mats:
        for variant in variants:
            for model in models:
                for p in params:
                    if which == 7:
                        w2 = -p if variant == "opposite" else p
                        var, info = pair_case(mat, mat, 0.1, 0.1, vn, -vn, w1y=p, w2y=w2, e=e, mu=mu)
                    else:  # sphere 1 (R=0.1) with spin hits sphere 2 (R=0.5) at rest
                        var, info = pair_case(mat, mat, 0.1, 0.5, vn, 0.0, w1y=-p * vn / 0.1, e=e, mu=mu)
                    d = runner.run("sphere_sphere", f"t{which}_{mat}_{variant}_{p:.4g}", model, var)
                    s = pair_series(d, info)
                    contact_stats(s, info["dt"])
                    a1, b1 = s["a"][-1], s["b"][-1]
                    vrel1 = b1[VX] - a1[VX]
                    em = vrel1 / info["vn"]
                    th = rigid_body_pair(info, em)
                    s1 = (a1[VZ] - info["R1"] * a1[WY]) - (b1[VZ] + info["R2"] * b1[WY])
                    s1_th = (th["v1z"] - info["R1"] * th["w1y"]) - (th["v2z"] + info["R2"] * th["w2y"])
                    worst = float("nan")
                    s0 = th["s0"]
                    if abs(s0) >= SLIDE_MARGIN * 3.5 * mu * (1 + em) * info["vn"]:
                        worst = slide_checks(checks, f"test{which} {mat} {variant} {model} p={p:.4g} "
                                             "(gross sliding)", model, under_test,
                                             [("dv1z", a1[VZ], th["v1z"], th["v1z"] - info["v1z"]),
                                              ("dw1", a1[WY] - info["w1y"], th["w1y"] - info["w1y"],
                                               th["w1y"] - info["w1y"]),
                                              ("dv2z", b1[VZ], th["v2z"], th["v2z"] - info["v2z"]),
                                              ("dw2", b1[WY] - info["w2y"], th["w2y"] - info["w2y"],
                                               th["w2y"] - info["w2y"])])
                    elif which == 7 and variant == "opposite" and model == under_test:
                        # no slip at all: nothing may change (rigid-body and elastic theory agree)
                        dev = max(abs(a1[VZ]), abs(b1[VZ]), abs(a1[WY] - p) * 0.1, abs(b1[WY] + p) * 0.1)
                        checks.check(f"test7 {mat} opposite {model} omega0={p:.4g} (no slip)",
                                     dev < 1e-9 * vn, f"max change of tangential/contact velocity "
                                                      f"{dev:.3g} m/s (tol 1e-9 Vn)")
                    rows.append([mat, variant, model, p, info["w1y"], info["w2y"], s0, em,
                                 a1[VZ], th["v1z"], a1[WY], th["w1y"], b1[VZ], th["v2z"], b1[WY], th["w2y"],
                                 s1, s1_th, (-s1 / s0) if s0 else float("nan"),
                                 (-s1_th / s0) if s0 else float("nan"),
                                 (3.5 * mu * (1 + em) * info["vn"] / abs(s0)) if s0 else float("nan"),
                                 th["regime"], worst])
    write_csv(f"test{which}.csv",
              ["material", "variant", "model", "param", "omega1_0", "omega2_0", "s0", "e_normal_obtained",
               "v1z_sim", "v1z_rigid", "omega1_sim", "omega1_rigid", "v2z_sim", "v2z_rigid",
               "omega2_sim", "omega2_rigid", "s1_sim", "s1_rigid", "beta_sim", "beta_rigid",
               "X=3.5mu(1+e)vn/|s0|", "rigid_body_regime", "sliding_impulse_rel_error"], rows)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for mat in mats:
        for variant in variants:
            for model in models:
                r = [q for q in rows if q[0] == mat and q[1] == variant and q[2] == model]
                st = STYLE[model]
                lab = f"{mat} {variant} {model}"
                if which == 7:
                    ax[0].plot([q[3] for q in r], [q[8] for q in r], label=lab, **st)
                    ax[1].plot([q[3] for q in r], [q[10] for q in r], label=lab, **st)
                else:
                    ax[0].plot([q[20] for q in r], [q[18] for q in r], label=lab, **st)
                    ax[1].plot([q[3] for q in r], [-q[16] / (q[7] * vn) for q in r], label=lab, **st)
            r = [q for q in rows if q[0] == mat and q[1] == variant and q[2] == models[0]]
            if which == 7:
                ax[0].plot([q[3] for q in r], [q[9] for q in r], "k--", lw=1)
                ax[1].plot([q[3] for q in r], [q[11] for q in r], "k--", lw=1)
            else:
                ax[0].plot([q[20] for q in r], [q[19] for q in r], "k--", lw=1)
                ax[1].plot([q[3] for q in r], [-q[17] / (q[7] * vn) for q in r], "k--", lw=1)
    ax[0].plot([], [], "k--", label="rigid body")
    if which == 7:
        ax[0].set_xlabel("initial angular velocity $\\omega_0$ [rad/s]")
        ax[0].set_ylabel("final tangential velocity of sphere 1 $v'_{1z}$ [m/s]")
        ax[1].set_xlabel("initial angular velocity $\\omega_0$ [rad/s]")
        ax[1].set_ylabel("final angular velocity of sphere 1 [rad/s]")
        title = "Test 7: two identical spheres R = 0.1 m, ±0.2 m/s, spin ±omega0 (opposite) or same sense"
    else:
        ax[0].set_xlabel("$3.5\\mu(1+e)V_n/|V_s|$"); ax[0].set_ylabel("$\\beta=-V'_s/V_s$")
        ax[0].set_xlim(0, 6)
        ax[1].set_xlabel("tan(incident angle) $|V_s|/V_n$"); ax[1].set_ylabel("tan(recoil angle) $-V'_s/V'_n$")
        title = "Test 8: sphere R1 = 0.1 m with spin, 0.2 m/s, onto a free sphere R2 = 0.5 m at rest"
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=6)
    fig.suptitle(title + f", e = {e}, mu = {mu}", fontsize=9)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, f"test{which}.png"), dpi=120); plt.close(fig)


def compare_stock(runner, checks, quick):
    """hertz/mindlin vs stock hertz/history: normal force with mu = 0, tangential response."""
    rows = []
    cases = [("t1_glass", "sphere_sphere", pair_case("glass", "glass", 0.010, 0.010, 10.0, -10.0)),
             ("t3_al_oxide_e0.5", "sphere_wall", wall_case("al_oxide", 0.0025, 3.9, e=0.5))]
    if not quick:
        cases.append(("t2_al_alloy", "sphere_wall", wall_case("al_alloy_t2", 0.10, 0.2)))
    for name, scene, (var, info) in cases:
        ser = {}
        for model in ("stock", "idem"):
            d = runner.run(scene, "cmp_" + name, model, var)
            ser[model] = pair_series(d, info) if scene == "sphere_sphere" else wall_series(d, info)
        a, b = ser["stock"]["fn"], ser["idem"]["fn"]
        n = min(len(a), len(b))
        diff = np.abs(a[:n] - b[:n]).max() / np.abs(a).max()
        rows.append([name, "normal force, mu = 0", diff])
        checks.check(f"stock vs idem normal force {name}", diff < TOL_ROUNDING,
                     f"max |F_idem - F_stock| / F_max = {diff:.3g} (tol {TOL_ROUNDING:g})")
    # tangential response: test 4 geometry, Al oxide, sticking (20 deg) and sliding (60 deg)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.3))
    for th, col in ((10.0, "C0"), (20.0, "C1"), (60.0, "C2")):
        vn, vt = 3.9 * math.cos(math.radians(th)), 3.9 * math.sin(math.radians(th))
        var, info = wall_case("al_oxide", 0.0025, vn, vt=vt, e=0.98, mu=0.092)
        for model, ls in (("stock", ":"), ("idem", "-")):
            s = wall_series(runner.run("sphere_wall", f"cmp_t4_{th:g}", model, var), info)
            on = s["overlap"] > 0
            t = (s["t"][on] - s["t"][on][0]) * 1e6
            ax[0].plot(t, -s["ft"][on], ls, color=col, label=f"{th:g} deg {model}")
            ax[1].plot(t, -s["ft"][on] / (0.092 * s["fn"][on]), ls, color=col, label=f"{th:g} deg {model}")
            ax[2].plot(t, s["vx"][on] - 0.0025 * s["wy"][on], ls, color=col, label=f"{th:g} deg {model}")
            np.savetxt(os.path.join(RESULTS, f"tangential_{model}_{th:g}deg.csv"),
                       np.column_stack([s["t"][on], s["overlap"][on], s["fn"][on], s["ft"][on],
                                        s["vx"][on], s["vz"][on], s["wy"][on]]),
                       delimiter=",", header="t,overlap,Fn,Ft_x,vx,vz,omegay", comments="")
            rows.append([f"t4_al_oxide_{th:g}deg", f"{model}: final omega_y", s["wy"][-1]])
    ax[0].set_ylabel("tangential force $-F_x$ [N]"); ax[1].set_ylabel("$-F_t/(\\mu F_n)$")
    ax[2].set_ylabel("contact-point slip velocity $v_x - R\\omega_y$ [m/s]")
    ax[1].set_ylim(-1.5, 1.5)
    for a in ax:
        a.set_xlabel("time since first contact [µs]"); a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle("hertz/mindlin (solid) vs stock gran hertz/history (dotted): test-4 impacts of Al oxide, "
                 "3.9 m/s, mu = 0.092", fontsize=10)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, "stock_vs_idem_tangential.png"), dpi=120)
    plt.close(fig)
    write_csv("stock_vs_idem.csv", ["case", "quantity", "value"], rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--exe", default=os.environ.get("LIGGGHTS_EXE", "liggghts-idem"))
    ap.add_argument("--stock-exe", default=os.environ.get("LIGGGHTS_STOCK_EXE", "/usr/bin/liggghts"))
    ap.add_argument("--workdir", default=os.environ.get("CONTACT_WORKDIR", "/tmp/contact-runs"))
    ap.add_argument("--under-test", choices=["idem", "stock"], default="idem",
                    help="'stock' runs everything with stock LIGGGHTS only (development)")
    ap.add_argument("--only", default="", help="comma-separated test numbers (e.g. 1,2,cmp)")
    args = ap.parse_args()

    exe = shutil.which(args.exe) or args.exe
    global RESULTS
    if args.quick:  # never overwrite the full results with the reduced subset
        RESULTS = os.path.join(RESULTS, "quick")
    os.makedirs(RESULTS, exist_ok=True)
    runner = Runner(exe, args.stock_exe, args.workdir)
    checks = Checks()
    ut = args.under_test
    models = ["stock"] if ut == "stock" else (["idem"] if args.quick else ["idem", "stock"])
    only = set(args.only.split(",")) if args.only else None
    # Oblique tests (4-8): the configuration checked against rigid-body theory is the one
    # without tension (limitForce on, exact restitution): rigid-body theory assumes the
    # friction impulse is mu times the normal impulse, which no longer holds when the
    # dashpot pulls at the end of the contact (see README). The defaults are shown too.
    out = ut + "_limit"
    if ut == "stock":
        omodels = ["stock_limit", "stock"]
    else:
        omodels = ["idem_limit"] if args.quick else ["idem_limit", "idem", "stock"]

    def want(t):
        return only is None or t in only

    t0 = time.time()
    steps = [("1", lambda: test_normal_elastic(runner, checks, models[:1] if args.quick else models,
                                               args.quick, 1)),
             ("2", lambda: test_normal_elastic(runner, checks, models[:1] if args.quick else models,
                                               args.quick, 2)),
             ("3", lambda: test_restitution(runner, checks, models, args.quick)),
             ("4", lambda: test4(runner, checks, omodels, args.quick, out))]
    if not args.quick:
        steps += [("5", lambda: test_wall_oblique(runner, checks, omodels, out, 5)),
                  ("6", lambda: test_wall_oblique(runner, checks, omodels, out, 6)),
                  ("7", lambda: test_pair_oblique(runner, checks, omodels, out, 7)),
                  ("8", lambda: test_pair_oblique(runner, checks, omodels, out, 8))]
    if ut == "idem":
        steps.append(("cmp", lambda: compare_stock(runner, checks, args.quick)))
    for tag, fn in steps:
        if not want(tag):
            continue
        try:
            fn()
        except Exception as exc:  # a crash of one test is a failure, the others still run
            checks.check(f"test {tag} ran", False, str(exc).strip().replace("\n", "\n    "))
    with open(os.path.join(RESULTS, "summary.txt"), "w") as f:
        f.write(f"# {time.strftime('%Y-%m-%d %H:%M:%S')}  exe={exe}  under_test={ut}  "
                f"runs={runner.count}  liggghts_seconds={runner.seconds:.1f}  "
                f"total_seconds={time.time() - t0:.1f}\n")
        f.write("\n".join(checks.lines) + "\n")
        f.write(f"{checks.passed} passed, {checks.failed} failed\n")
    print(f"# {runner.count} LIGGGHTS runs, {runner.seconds:.1f} s in LIGGGHTS, {time.time() - t0:.1f} s total")
    print(f"{checks.passed} passed, {checks.failed} failed")
    return 1 if checks.failed else 0


if __name__ == "__main__":
    sys.exit(main())
