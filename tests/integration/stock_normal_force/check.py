#!/usr/bin/python3
"""hertz/mindlin vs stock `gran model hertz tangential history` (issue 2, validation sentence).

The same impact (two spheres, or a sphere on a plane wall) is run with each model through
liggghts-idem, dumping force and torque on every atom at every step.
  * coefficientFriction 0, e = 1 and e = 0.5, head-on and 45 degrees: the force on every atom
    at every step must agree to rounding, |F_idem - F_stock| <= 1e-10 |F_stock| (where F_stock
    is non-zero; both must be zero together). Expectation: eqs. 5-10 with the s^{1/4} dashpot
    and eq. 13's damping ratio are LIGGGHTS's `hertz` normal model, term by term. The torque of
    this central force must be zero to the rounding of l x F (<= 4 eps R |F|).
  * coefficientFriction 0.3 at 45 degrees: REPORTED only (not asserted): the largest
    tangential force, the rebound tangential velocity and spin of each model.
Usage: check.py LIGGGHTS_EXE WORKDIR ; exit status 1 on any failure."""
import math, os, subprocess, sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
exe, work = sys.argv[1], sys.argv[2]
R, RHO, NU, V, E = 1e-3, 2500.0, 0.3, 1.0, 1e7
TOL = 1e-10


def rayleigh(E):
    G = E / (2 * (1 + NU))
    return math.pi * R * math.sqrt(RHO / G) / (0.1631 * NU + 0.8766)


def run(model, scene, e, mu, angle):
    dt = 0.02 * rayleigh(E)
    m = RHO * 4.0 / 3.0 * math.pi * R ** 3
    mstar, rstar = (0.5 * m, 0.5 * R) if scene == "pair" else (m, R)
    estar = E / (2 * (1 - NU * NU))
    vn = V * math.cos(math.radians(angle))
    t_c = 2.868265699 * (mstar * mstar / (rstar * estar * estar * vn)) ** 0.2
    gap = 2.5 * vn * dt
    nsteps = int(math.ceil(1.3 * t_c / dt)) + 5
    tag = "%s_%s_e%g_mu%g_a%g" % (model, scene, e, mu, angle)
    out = os.path.join(work, tag + ".dump")
    screen = os.path.join(work, tag + ".screen")
    cmd = [exe, "-in", os.path.join(HERE, "in.contact"), "-log", os.path.join(work, tag + ".log"),
           "-screen", screen, "-var", "dir", HERE, "-var", "model", model, "-var", "scene", scene,
           "-var", "E", repr(E), "-var", "e", repr(e), "-var", "mu", repr(mu), "-var", "R", repr(R),
           "-var", "rho", repr(RHO), "-var", "v", repr(V), "-var", "angle", repr(angle),
           "-var", "dt", repr(dt), "-var", "nsteps", str(nsteps), "-var", "gap", repr(gap), "-var", "out", out]
    p = subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise RuntimeError("liggghts-idem failed (%d) for %s, see %s" % (p.returncode, tag, screen))
    frames = []
    for block in open(out).read().split("ITEM: TIMESTEP")[1:]:
        ls = block.strip().split("\n")
        n = int(ls[2])
        frames.append([[float(x) for x in ls[8 + k].split()] for k in range(n)])
    # columns: id x y z vx vy vz fx fy fz wx wy wz tqx tqy tqz
    return np.array(frames)


failures = 0
print("normal force, coefficientFriction 0: worst |F_idem - F_stock| / |F_stock| over all steps")
for scene in ("pair", "wall"):
    for e in (1.0, 0.5):
        for angle in (0.0, 45.0):
            a, b = run("idem", scene, e, 0.0, angle), run("stock", scene, e, 0.0, angle)
            label = "%s e=%g angle=%g" % (scene, e, angle)
            if a.shape != b.shape:
                print("FAIL %s: different number of frames/atoms %s vs %s" % (label, a.shape, b.shape))
                failures += 1
                continue
            fa, fb = a[:, :, 7:10], b[:, :, 7:10]
            na, nb = np.linalg.norm(fa, axis=2), np.linalg.norm(fb, axis=2)
            contact_steps = int(np.count_nonzero(nb[:, 0]))
            both_zero = (na == 0) == (nb == 0)
            nz = nb > 0
            rel = np.linalg.norm(fa - fb, axis=2)[nz] / nb[nz]
            worst = float(rel.max()) if rel.size else float("nan")
            ok = contact_steps > 10 and bool(np.all(both_zero)) and worst <= TOL and np.all(np.isfinite(a))
            # Without friction the force is central: the adapters apply the whole contact force
            # at the contact point (lever l parallel to n), so the torque l x F is zero up to the
            # rounding of a cross product of parallel vectors, <= 4 eps |l| |F| with |l| <= R.
            torque = np.linalg.norm(a[:, :, 13:16], axis=2)
            bound = 4 * np.finfo(float).eps * R * na
            ok = ok and bool(np.all(torque <= bound))
            worst_t = float(np.max(torque / np.where(na > 0, R * na, 1.0)))
            failures += not ok
            print("  %-26s contact steps %4d  worst rel. diff %.3e  max |T|/(R|F|) %.1e  %s"
                  % (label, contact_steps, worst, worst_t, "ok" if ok else "FAIL"))

print("tangential response, coefficientFriction 0.3, e = 0.5, 45 degrees (reported, not asserted)")
for scene in ("pair", "wall"):
    a, b = run("idem", scene, 0.5, 0.3, 45.0), run("stock", scene, 0.5, 0.3, 45.0)
    if scene == "pair":
        tdir = np.array([0.0, 1.0, 0.0]); ndir = np.array([1.0, 0.0, 0.0])
    else:
        tdir = np.array([1.0, 0.0, 0.0]); ndir = np.array([0.0, 0.0, 1.0])
    for name, d in (("hertz/mindlin", a), ("stock hertz/history", b)):
        f = d[:, 0, 7:10]
        ft = np.abs(f @ tdir)
        fn = np.abs(f @ ndir)
        ratio = np.where(fn > 0, ft / np.where(fn > 0, fn, 1), 0)
        k = int(np.argmax(ft))
        vt, w = d[-1, 0, 4:7] @ tdir, d[-1, 0, 10:13]
        print("  %s %-20s max |Ft| %.6e N (at step %d, |Ft|/Fn there %.3f), steps at Coulomb "
              "(|Ft|/Fn > 0.2999) %d, rebound v_t %.6f m/s, spin %s rad/s"
              % (scene, name, ft.max(), k, ratio[k], int(np.sum(ratio > 0.2999)), vt,
                 np.array2string(w, precision=4)))
    fa, fb = a[:, 0, 7:10] @ tdir, b[:, 0, 7:10] @ tdir
    print("  %s max |Ft_idem - Ft_stock| = %.3e N = %.3f of max |Ft_stock|" %
          (scene, np.abs(fa - fb).max(), np.abs(fa - fb).max() / np.abs(fb).max()))

print("stock_normal_force: %d failure(s)" % failures)
sys.exit(1 if failures else 0)
