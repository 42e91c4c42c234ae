#!/usr/bin/python3
"""`hertz/mindlin tangential history` vs stock `gran model hertz tangential history` (issue 18).

Each scene is run twice through the same liggghts-idem executable: once with iDEM's styles
(pair_style hertz/mindlin tangential history, fix wall/hertz/mindlin ... tangential history)
and once with stock LIGGGHTS's (pair_style gran model hertz tangential history, fix wall/gran
model hertz tangential history primitive ...), with the same options. Every step's position,
velocity, angular velocity, force and torque of every atom is dumped and compared.

Scenes (two atom types with different E, nu, e and mu, so that G*, E*, beta and mu are per
type pair; every scene is split into two `run` commands so that a setup happens while contacts
are live, where stock LIGGGHTS does not advance the shear history):
  * pair:   two spheres of different size, 45 degree oblique impact with spin (slip, then stick)
  * wall:   a sphere onto the plane z = 0 at 45 degrees with some spin (slip and stick)
  * cylinder: the same impact onto the inside of a zcylinder wall (radius 4 mm)
  * bed:    14 spheres with random velocities in a periodic (x, y) box above a floor wall:
            sphere-sphere, ghost and wall contacts, a few hundred contacts in all
  * bed_options: the bed with `limitForce on tangential_damping off` in both models
  * bed_np2: the bed on 2 MPI ranks (mpirun -np 2) in both models

Asserted (expectation: the same law up to the rounding of differently ordered arithmetic,
e.g. LIGGGHTS's v_t from r^-1 (d x w) against iDEM's w x lever, and the Hertz dashpot's
sqrt(5/6) beta sqrt(S_n m*) against sqrt(5) eta sqrt(k_n m*)):
  max |x_idem - x_stock| <= 1e-12 R,  max |v_idem - v_stock| <= 1e-12 V,
  max |w_idem - w_stock| R <= 1e-12 V,  max |F_idem - F_stock| <= 1e-12 max |F_stock|,
  max |T_idem - T_stock| <= 1e-12 R max |F_stock|
(V the largest initial speed, R the largest radius); the same number of atoms and frames; the
Coulomb cap reached in the pair and wall scenes and sticking seen as well (so that both
branches were compared). Reported: each maximum difference.
Control (asserted): the pair scene with the default `tangential mindlin_deresiewicz` must
differ from stock by more than 1e-6 V (the comparison can see a different tangential law).
Usage: check.py LIGGGHTS_EXE WORKDIR ; exit status 1 on any failure."""
import math, os, random, subprocess, sys

import numpy as np

exe, work = sys.argv[1], sys.argv[2]
RHO = 2500.0
E = (1.0e7, 5.0e6)      # per type
NU = (0.3, 0.25)
REST = ((0.5, 0.6), (0.6, 0.7))
MU = ((0.3, 0.4), (0.4, 0.5))
TOL_X, TOL_V, TOL_F = 1e-12, 1e-12, 1e-12

HEADER = """atom_style      granular
atom_modify     map array
boundary        {boundary}
newton          off
communicate     single vel yes
units           si
region          domain block {box} units box
create_box      2 domain
neighbor        {skin} bin
neigh_modify    delay 0
fix m1 all property/global youngsModulus peratomtype {E0} {E1}
fix m2 all property/global poissonsRatio peratomtype {nu0} {nu1}
fix m3 all property/global coefficientRestitution peratomtypepair 2 {e00} {e01} {e10} {e11}
fix m4 all property/global coefficientFriction peratomtypepair 2 {mu00} {mu01} {mu10} {mu11}
"""
FOOTER = """fix             integr all nve/sphere
timestep        {dt}
thermo          100000
dump            d all custom 1 {out} id type radius x y z vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz
dump_modify     d sort id format "%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
run             {n1}
run             {n2}
"""


def rayleigh():
    G = min(E) / (2 * (1 + max(NU)))
    return math.pi * 1e-3 * math.sqrt(RHO / G) / (0.1631 * max(NU) + 0.8766)


def styles(model, options, cylinder=False):
    opt = (" " + options) if options else ""
    if cylinder:  # the curved surface of a cylinder of radius 4 mm about the z axis, particles inside
        if model == "idem":
            return ("pair_style      hertz/mindlin tangential history%s\npair_coeff      * *\n" % opt,
                    "fix             floor all wall/hertz/mindlin zcylinder 0.004 0.0 0.0 material 1 "
                    "tangential history%s\n" % opt)
        return ("pair_style      gran model hertz tangential history%s\npair_coeff      * *\n" % opt,
                "fix             floor all wall/gran model hertz tangential history primitive type 1 "
                "zcylinder 0.004 0.0 0.0%s\n" % opt)
    if model == "idem":
        return ("pair_style      hertz/mindlin tangential history%s\npair_coeff      * *\n" % opt,
                "fix             floor all wall/hertz/mindlin zplane 0.0 material 1 tangential history%s\n" % opt)
    return ("pair_style      gran model hertz tangential history%s\npair_coeff      * *\n" % opt,
            "fix             floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0%s\n" % opt)


def atoms(lines, aid, typ, d, x, v, w):
    lines.append("create_atoms    %d single %r %r %r units box" % (typ, x[0], x[1], x[2]))
    lines.append("set             atom %d diameter %r density %r vx %r vy %r vz %r omegax %r omegay %r omegaz %r"
                 % (aid, d, RHO, v[0], v[1], v[2], w[0], w[1], w[2]))


def scene(name):
    """Returns (boundary, box, atom lines, uses wall, speed scale, largest radius, steps)."""
    lines = []
    if name == "pair":
        r1, r2, v, a = 1.0e-3, 0.8e-3, 1.0, math.radians(45.0)
        gap = 0.05 * r2
        atoms(lines, 1, 1, 2 * r1, (r1 + 0.5 * gap, 0, 0), (-0.5 * v * math.cos(a), 0.5 * v * math.sin(a), 0),
              (0, 0, 200.0))
        atoms(lines, 2, 2, 2 * r2, (-r2 - 0.5 * gap, 0, 0), (0.5 * v * math.cos(a), -0.5 * v * math.sin(a), 0.1),
              (50.0, -100.0, 0))
        return "f f f", "-0.01 0.01 -0.01 0.01 -0.01 0.01", lines, False, v, r1, 90
    if name == "cylinder":  # the wall scene turned towards +x, onto the inside of the cylinder
        r, v, a = 1.0e-3, 1.0, math.radians(45.0)
        atoms(lines, 1, 2, 2 * r, (0.004 - r - 0.05 * r, 0, 0), (v * math.cos(a), 0.1, -v * math.sin(a)),
              (0, 100.0, 30.0))
        return "f f f", "-0.01 0.01 -0.01 0.01 -0.01 0.01", lines, True, v, r, 90
    if name == "wall":
        r, v, a = 1.0e-3, 1.0, math.radians(45.0)
        atoms(lines, 1, 2, 2 * r, (0, 0, r + 0.05 * r), (v * math.sin(a), 0.1, -v * math.cos(a)), (0, 100.0, 30.0))
        return "f f f", "-0.01 0.01 -0.01 0.01 -0.01 0.01", lines, True, v, r, 90
    # bed: 14 spheres on a jittered 3 x 3 x 2 lattice (14 of its 18 sites), periodic in x and y
    rng = random.Random(18)
    L, spacing, vmax = 6.0e-3, 2.0e-3, 0.6
    sites = [(i, j, k) for k in range(2) for j in range(3) for i in range(3)][:14]
    rmax = 0.0
    for aid, (i, j, k) in enumerate(sites, start=1):
        r = rng.uniform(0.7e-3, 0.95e-3)
        rmax = max(rmax, r)
        x = ((i + 0.5) * spacing + rng.uniform(-5e-5, 5e-5), (j + 0.5) * spacing + rng.uniform(-5e-5, 5e-5),
             1.05e-3 + k * spacing)
        vel = [rng.uniform(-vmax, vmax) for _ in range(3)]
        vel[2] -= 0.3
        w = [rng.uniform(-300.0, 300.0) for _ in range(3)]
        atoms(lines, aid, 1 + aid % 2, 2 * r, x, vel, w)
    return "p p f", "0 %r 0 %r -0.002 0.008" % (L, L), lines, True, vmax * math.sqrt(3) + 0.3, rmax, 1400


def base_scene(name):
    return name.replace("_options", "").replace("_np2", "")


def run(model, name, options, dt, law="history"):
    boundary, box, lines, wall, _, _, nsteps = scene(base_scene(name))
    tag = "%s_%s" % (model, name)
    pair, wall_line = styles(model, options, name == "cylinder")
    if law != "history":
        pair, wall_line = pair.replace("tangential history", "tangential " + law), \
            wall_line.replace("tangential history", "tangential " + law)
        tag += "_" + law
    out = os.path.join(work, tag + ".dump")
    text = HEADER.format(boundary=boundary, box=box, skin=repr(3e-4), E0=E[0], E1=E[1], nu0=NU[0], nu1=NU[1],
                         e00=REST[0][0], e01=REST[0][1], e10=REST[1][0], e11=REST[1][1],
                         mu00=MU[0][0], mu01=MU[0][1], mu10=MU[1][0], mu11=MU[1][1])
    text += pair + "\n".join(lines) + "\n" + (wall_line if wall else "")
    n1 = nsteps // 2 - 3 if not name.startswith("bed") else 700
    text += FOOTER.format(dt=repr(dt), out=out, n1=n1, n2=nsteps - n1)
    script = os.path.join(work, tag + ".in")
    open(script, "w").write(text)
    screen = os.path.join(work, tag + ".screen")
    launch = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"] if name.endswith("_np2") else []
    p = subprocess.run(launch + [exe, "-in", script, "-log", os.path.join(work, tag + ".log"), "-screen", screen],
                       cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise RuntimeError("liggghts-idem failed (%d) for %s, see %s" % (p.returncode, tag, screen))
    frames = []
    for block in open(out).read().split("ITEM: TIMESTEP")[1:]:
        ls = block.strip().split("\n")
        n = int(ls[2])
        frames.append([[float(x) for x in ls[8 + k].split()] for k in range(n)])
    # columns: id type radius x y z vx vy vz fx fy fz wx wy wz tqx tqy tqz
    return np.array(frames)


def coulomb_steps(d, name):
    """(steps at the Coulomb cap, steps sticking) of atom 1's contact, from the stock dump."""
    f = d[:, 0, 9:12]
    if name == "pair":
        n = d[:, 0, 3:6] - d[:, 1, 3:6]
        mu = MU[0][1]
    else:
        n = np.tile([0.0, 0.0, 1.0], (len(d), 1))
        mu = MU[1][0]
    n /= np.linalg.norm(n, axis=1)[:, None]
    fn = np.sum(f * n, axis=1)
    ft = np.linalg.norm(f - fn[:, None] * n, axis=1)
    touching = np.abs(fn) > 0
    ratio = ft[touching] / np.abs(fn[touching])
    return int(np.sum(ratio > mu * (1 - 1e-9))), int(np.sum(ratio < mu * 0.999)), int(np.sum(touching))


failures = 0
dt = 0.02 * rayleigh()
print("hertz/mindlin tangential history vs stock gran hertz tangential history (dt = %.3e s)" % dt)
print("  %-12s %6s %8s %11s %11s %11s %11s %s" % ("scene", "frames", "contact", "max|dx|/R", "max|dv|/V",
                                                   "max|dw|R/V", "max|dF|/Fmax", "max|dT|/(R Fmax)"))
for name, options in (("pair", ""), ("wall", ""), ("cylinder", ""), ("bed", ""),
                      ("bed_options", "limitForce on tangential_damping off"), ("bed_np2", "")):
    a, b = run("idem", name, options, dt), run("stock", name, options, dt)
    _, _, _, _, V, R, _ = scene(base_scene(name))
    if a.shape != b.shape:
        print("FAIL %s: different number of frames/atoms %s vs %s" % (name, a.shape, b.shape))
        failures += 1
        continue
    same_ids = bool(np.all(a[:, :, 0] == b[:, :, 0]))
    dx = np.abs(a[:, :, 3:6] - b[:, :, 3:6]).max() / R
    dv = np.abs(a[:, :, 6:9] - b[:, :, 6:9]).max() / V
    dw = np.abs(a[:, :, 12:15] - b[:, :, 12:15]).max() * R / V
    fmax = np.abs(b[:, :, 9:12]).max()
    dF = np.abs(a[:, :, 9:12] - b[:, :, 9:12]).max() / fmax
    dT = np.abs(a[:, :, 15:18] - b[:, :, 15:18]).max() / (R * fmax)
    contacts = int(np.count_nonzero(np.linalg.norm(b[:, :, 9:12], axis=2)))  # no gravity: F != 0 is a contact
    ok = same_ids and np.all(np.isfinite(a)) and dx <= TOL_X and dv <= TOL_V and dw <= TOL_V and dF <= TOL_F \
        and dT <= TOL_F and contacts > 20
    extra = ""
    if name in ("pair", "wall"):
        cap, stick, touching = coulomb_steps(b, name)
        cap_i, stick_i, _ = coulomb_steps(a, name)
        extra = "  contact steps %d: at Coulomb cap %d (idem %d), sticking %d (idem %d)" % (
            touching, cap, cap_i, stick, stick_i)
        ok = ok and cap > 0 and stick > 0 and cap == cap_i and stick == stick_i
    failures += not ok
    label = name + (" (%s)" % options if options else "")
    print("  %-12s %6d %8d %11.3e %11.3e %11.3e %11.3e %11.3e  %s%s" % (
        name, a.shape[0], contacts, dx, dv, dw, dF, dT, "ok" if ok else "FAIL", extra))
    if options:
        print("  %-12s options: %s" % ("", options))
a, b = run("idem", "pair", "", dt, "mindlin_deresiewicz"), run("stock", "pair", "", dt)
dv = np.abs(a[:, :, 6:9] - b[:, :, 6:9]).max() / 1.0
ok = a.shape == b.shape and dv > 1e-6
failures += not ok
print("  control: pair with tangential mindlin_deresiewicz differs from stock by max|dv|/V = %.3e  %s"
      % (dv, "ok (> 1e-6)" if ok else "FAIL (expected > 1e-6)"))
print("  (contact = atom-steps with a non-zero force; tolerances: |dx| <= %g R, |dv|, |dw| R <= %g V, "
      "|dF| <= %g Fmax, |dT| <= %g R Fmax)" % (TOL_X, TOL_V, TOL_F, TOL_F))
print("stock_tangential_history: %d failure(s)" % failures)
sys.exit(1 if failures else 0)
