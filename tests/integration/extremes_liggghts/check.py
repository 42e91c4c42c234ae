#!/usr/bin/python3
"""Extreme elastic impacts through liggghts-idem (issue 2, "Extremes").

Runs in.impact for E = 1 MPa and 400 GPa at dt = 1 % and 30 % of the Rayleigh time, sphere-sphere
(pair hertz/mindlin) and sphere-wall (fix wall/hertz/mindlin), head-on with mu = 0, plus two
oblique sticking impacts (mu = 10) inside the safe range of tests/unit/core/contact/
extremes_test.cpp (t_c/dt >= 11). Checks, against independent expectations:
  * nothing is NaN/inf, the bodies touched and separated again;
  * energy: E_after - E_before <= tau * E_n, tau = (omega_n dt)^2/4 (velocity Verlet's energy
    error for the stiffest linearised Hertz frequency, omega_n^2 = 3/2 K_H s_H^{1/2} / m*);
    for the sticking impacts E_after <= E_before (no gain at all);
  * rebound normal speed <= incoming normal speed * sqrt(1 + tau);
  * maximum overlap cannot be checked from the final dump; the core test does it.
Usage: check.py LIGGGHTS_EXE WORKDIR ; exit status 1 on any failure."""
import math, os, subprocess, sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
exe, work = sys.argv[1], sys.argv[2]
R, RHO, NU, V = 1e-3, 2500.0, 0.3, 1.0


def rayleigh(E):
    G = E / (2 * (1 + NU))
    return math.pi * R * math.sqrt(RHO / G) / (0.1631 * NU + 0.8766)


def energy(rows):
    # columns: id x y z vx vy vz wx wy wz radius mass
    e = 0.0
    for r in rows:
        m, rad = r[11], r[10]
        e += 0.5 * m * (r[4] ** 2 + r[5] ** 2 + r[6] ** 2) + 0.5 * 0.4 * m * rad * rad * (r[7] ** 2 + r[8] ** 2 + r[9] ** 2)
    return e


cases = []
for scene in ("pair", "wall"):
    for E in (1e6, 4e11):
        for f in (0.01, 0.30):
            cases.append((scene, E, f, 0.0, 0.0))
cases += [("pair", 4e11, 0.30, 10.0, 30.0), ("wall", 1e6, 0.01, 10.0, 30.0)]

failures = 0
print("scene E dt/T_R mu angle | t_c/dt tau | dE/E_n  v_rebound/v_in  sqrt(1+tau) | verdict")
for scene, E, f, mu, angle in cases:
    m = RHO * 4.0 / 3.0 * math.pi * R ** 3
    mstar, rstar = (0.5 * m, 0.5 * R) if scene == "pair" else (m, R)
    estar = E / (2 * (1 - NU * NU))
    vn = V * math.cos(math.radians(angle))
    dt = f * rayleigh(E)
    s_h = (15 * mstar * vn * vn / (16 * estar * math.sqrt(rstar))) ** 0.4
    t_c = 2.868265699 * (mstar * mstar / (rstar * estar * estar * vn)) ** 0.2
    k_max = 1.5 * 4.0 / 3.0 * estar * math.sqrt(rstar) * math.sqrt(s_h)
    tau = (math.sqrt(k_max / mstar) * dt) ** 2 / 4
    gap = 1.5 * vn * dt
    nsteps = int(math.ceil(gap / (vn * dt) + 1.5 * t_c / dt)) + 5
    out = os.path.join(work, "impact_%s_%g_%g_%g.dump" % (scene, E, f, mu))
    log = out.replace(".dump", ".log")
    cmd = [exe, "-in", os.path.join(HERE, "in.impact"), "-log", log, "-screen", log + ".screen",
           "-var", "scene", os.path.join(HERE, scene), "-var", "E", repr(E), "-var", "mu", repr(mu),
           "-var", "R", repr(R), "-var", "rho", repr(RHO), "-var", "v", repr(V), "-var", "angle", repr(angle),
           "-var", "dt", repr(dt), "-var", "nsteps", str(nsteps), "-var", "gap", repr(gap), "-var", "out", out]
    p = subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    label = "%s E=%g dt=%.2f T_R mu=%g angle=%g" % (scene, E, f, mu, angle)
    if p.returncode != 0 or not os.path.exists(out):
        print("FAIL %s: liggghts-idem exited with %d (see %s)" % (label, p.returncode, log + ".screen"))
        failures += 1
        continue
    frames = open(out).read()
    # first frame = step 0 (the initial state), last frame = step nsteps
    text = frames.split("ITEM: TIMESTEP")
    def parse(block):
        ls = block.strip().split("\n")
        n = int(ls[2])
        return np.array([[float(x) for x in ls[8 + k].split()] for k in range(n)])
    rows0, rows1 = parse(text[1]), parse(text[-1])
    problems = []
    if not np.all(np.isfinite(rows1)):
        problems.append("non-finite values in the final state")
    e0, e1 = energy(rows0), energy(rows1)
    en = 0.5 * mstar * vn * vn
    if scene == "pair":
        normal = rows1[0, 1:4] - rows1[1, 1:4]
        dist = np.linalg.norm(normal)
        normal /= dist
        vrel = rows1[0, 4:7] - rows1[1, 4:7]
        v_out = float(np.dot(vrel, normal))
        separated = dist > 2 * R
    else:
        v_out = float(rows1[0, 6])
        separated = rows1[0, 3] > R
    if not separated:
        problems.append("the bodies did not separate within %d steps" % nsteps)
    if not v_out > 0:
        problems.append("no rebound (normal relative velocity after = %g)" % v_out)
    gain = (e1 - e0) / en
    if mu == 0.0:
        if gain > tau:
            problems.append("energy grew by %.3e E_n > tau = %.3e" % (gain, tau))
    else:
        if e1 > e0:
            problems.append("sticking impact gained energy: %.3e E_n" % gain)
    if v_out > vn * math.sqrt(1 + tau):
        problems.append("rebound %.15g > incoming %.15g * sqrt(1+tau)" % (v_out, vn))
    verdict = "ok" if not problems else "FAIL: " + "; ".join(problems)
    failures += bool(problems)
    print("%s | %.1f %.2e | %+.3e %.9f %.9f | %s" % (label, t_c / dt, tau, gain, v_out / vn, math.sqrt(1 + tau), verdict))

print("extremes_liggghts: %d of %d cases failed" % (failures, len(cases)))
sys.exit(1 if failures else 0)
