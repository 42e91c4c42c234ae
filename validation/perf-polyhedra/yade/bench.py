# Yade's CGAL polyhedra on the benchmark bed of in.bench (issue 3, peer comparison).
#   YADE_VTK=ar1_12000.vtk YADE_CONTACTS=ar1.contacts YADE_BOX=0.0635 YADE_OUT=yade.out \
#   YADE_NRELAX=100 YADE_NSTEP=200 yade -j1 -n -x bench.py
# Reads the settled iDEM bed (fix vtk/polyhedron: every grain's true vertices in world
# coordinates, so the same shapes, sizes, positions and orientations), builds it with
# polyhedra_utils.polyhedra(v=...) in the same five-wall box, calibrates the volumetric
# stiffness on that bed (see below), relaxes NRELAX steps, then times NSTEP steps with one
# thread and writes key=value lines to YADE_OUT.
import os, sys, time, math
from yade import polyhedra_utils, timing

env = os.environ.get
vtk, cont, out = env("YADE_VTK"), env("YADE_CONTACTS", ""), env("YADE_OUT", "yade.out")
box = float(env("YADE_BOX"))
nrelax, nstep = int(env("YADE_NRELAX", "100")), int(env("YADE_NSTEP", "200"))
# collider sweep distance: 0 (Yade's choice without spheres: collide every step) or > 0 (bounds
# grown by it, collide only when a body has moved that far; iDEM's neighbour skin is 0.001 m)
verlet = float(env("YADE_VERLET", "0"))
DT, RHO, E, NU, MU, COR = 2e-5, 2650.0, 1e7, 0.3, 0.5, 0.3
L = 0.005  # equivalent diameter (in.bench's L)


def read_vtk(path):
    """Per atom id: its velocity and the vertices of its faces (world coordinates)."""
    tok = open(path).read().split("\n")
    k = next(i for i, l in enumerate(tok) if l.startswith("POINTS"))
    n = int(tok[k].split()[1])
    pts = [tuple(map(float, tok[k + 1 + j].split())) for j in range(n)]
    k += 1 + n
    polys = []
    while not tok[k].startswith("CELL_DATA"):
        if tok[k].startswith("VERTICES"):
            raise SystemExit("bench.py: the VTK file holds spheres; polyhedra only")
        if tok[k].startswith("POLYGONS"):
            m = int(tok[k].split()[1])
            polys = [list(map(int, tok[k + 1 + j].split()[1:])) for j in range(m)]
            k += m
        k += 1
    ncell = int(tok[k].split()[1])
    k += 1
    ids, vel = None, None
    while k < len(tok) and (ids is None or vel is None):
        w = tok[k].split()
        if w[:2] == ["SCALARS", "id"]:
            ids = [int(tok[k + 2 + j]) for j in range(ncell)]
            k += 2 + ncell
        elif w[:2] == ["VECTORS", "velocity"]:
            vel = [tuple(map(float, tok[k + 1 + j].split())) for j in range(ncell)]
            k += 1 + ncell
        else:
            k += 1
    grains = {}
    for c, poly in enumerate(polys):
        g = grains.setdefault(ids[c], [set(), vel[c]])
        g[0].update(poly)
    return {i: ([pts[j] for j in sorted(g[0])], g[1]) for i, g in grains.items()}


t_build = time.time()
grains = read_vtk(vtk)
mat = PolyhedraMat(density=RHO, young=2e9, poisson=1e-6, frictionAngle=math.atan(MU))
O.materials.append(mat)
atom_of = {}
for aid in sorted(grains):
    v, vel = grains[aid]
    b = polyhedra_utils.polyhedra(mat, v=v)
    b.state.vel = Vector3(*vel)
    atom_of[O.bodies.append(b)] = aid
nb = len(atom_of)
walls = [utils.wall(0.0, axis=0, sense=1, material=mat), utils.wall(box, axis=0, sense=-1, material=mat),
         utils.wall(0.0, axis=1, sense=1, material=mat), utils.wall(box, axis=1, sense=-1, material=mat),
         utils.wall(0.0, axis=2, sense=1, material=mat)]
wall_ids = set(O.bodies.append(walls))
# Cundall's local (non-viscous) damping is the only dissipation the volumetric law has; for a
# linear contact it gives e^2 = (1 - D) / (1 + D): D = (1 - e^2) / (1 + e^2) = 0.835 for e = 0.3.
damping = (1 - COR ** 2) / (1 + COR ** 2)
newton = NewtonIntegrator(damping=damping, gravity=(0, 0, -9.81))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()], verletDist=verlet),
    InteractionLoop([Ig2_Wall_Polyhedra_PolyhedraGeom(), Ig2_Polyhedra_Polyhedra_PolyhedraGeom()],
                    [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                    [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
    newton,
]
O.dt = DT
t_build = time.time() - t_build

# Stiffness. Yade's law is F_n = k_n * (overlap volume) [k_n in N/m^3] and dF_s = k_s * (shear
# increment) [k_s in N/m]; ours is Hertz-Mindlin with E = 10 MPa. One step without motion gives
# Yade's overlap volume of every pair that iDEM's settled bed has in contact; k_n is chosen so
# that the sum of Yade's normal forces on those contacts equals the sum of iDEM's (ar1.contacts),
# i.e. both codes carry the bed's weight with the same overlaps. k_s is then Mindlin's
# k_t / k_n = 4 G* / E* = 2 (1 - nu) / (2 - nu) times Yade's normal tangent stiffness k_n * A
# (A = the mean equivalent cross-section of those contacts).
newton.dead = True
O.step()
newton.dead = False
fsum_idem, n_idem = 0.0, 0
if cont and os.path.exists(cont):
    lines = open(cont).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES"))
    for l in lines[i + 1:]:
        w = l.split()
        if len(w) >= 5:
            fsum_idem += math.sqrt(sum(float(x) ** 2 for x in w[:3]))
            n_idem += 1
vsum, asum, npp = 0.0, 0.0, 0
for I in O.interactions:
    if not I.isReal or I.id1 in wall_ids or I.id2 in wall_ids:
        continue
    if I.geom.penetrationVolume > 0:
        vsum += I.geom.penetrationVolume
        asum += I.geom.equivalentCrossSection
        npp += 1
if fsum_idem > 0 and vsum > 0:
    kn = fsum_idem / vsum
    calib = "iDEM forces / Yade overlap volumes on the settled bed"
else:  # no iDEM contacts file or no overlaps (e.g. a fresh lattice): a fixed default
    kn = 2e9 / 2
    calib = "default (no iDEM contacts to calibrate on)"
ratio_t = 2 * (1 - NU) / (2 - NU)
amean = asum / npp if npp else (L / 4) ** 2
ks = ratio_t * kn * amean
mat.young, mat.poisson = 2 * kn, ks / kn  # Ip2: k = Y1 Y2 / (Y1 + Y2) = Y / 2, k_s likewise
for I in O.interactions:
    if I.isReal:
        I.phys.kn, I.phys.ks = kn, ks
mass = sum(O.bodies[i].state.mass for i in atom_of) / nb
dtc = math.sqrt(mass / max(kn * amean, ks, 1e-30))
print("YADE calibrated kn %.4g N/m^3, ks %.4g N/m (%s); %d iDEM contacts, %d Yade overlaps; "
      "sqrt(m/k) = %.3g s vs dt %.3g s" % (kn, ks, calib, n_idem, npp, dtc, DT))


def census():
    # all interactions, real or potential: every pair whose bounds overlap; InteractionLoop calls
    # the Ig2 (the CGAL intersection) on each of them every step. Iterating O.interactions in
    # Python yields the real ones only.
    pairs = len(O.interactions)
    real = pp = pw = touch_pp = touch_pw = 0
    depth = 0.0
    for I in O.interactions:
        if not I.isReal:
            continue
        real += 1
        wall = I.id1 in wall_ids or I.id2 in wall_ids
        touching = I.geom.penetrationVolume > 0
        if wall:
            pw += 1
            touch_pw += touching
        else:
            pp += 1
            touch_pp += touching
            if touching:
                depth += I.geom.equivalentPenetrationDepth
    return dict(pairs=pairs, real=real, real_pp=pp, real_pw=pw, touch_pp=touch_pp, touch_pw=touch_pw,
                depth_pp=depth / max(touch_pp, 1))


def kinetic():  # translational + rotational (principal body frame)
    e = 0.0
    for i in atom_of:
        s = O.bodies[i].state
        w = s.ori.conjugate() * s.angVel
        e += 0.5 * s.mass * s.vel.squaredNorm() + 0.5 * sum(s.inertia[k] * w[k] ** 2 for k in range(3))
    return e


t0 = time.time()
trace = int(env("YADE_TRACE", "0"))  # > 0: print KE and contacts every `trace` relaxation steps
if trace > 0:
    for k in range(0, nrelax, trace):
        O.run(min(trace, nrelax - k), True)
        c = census()
        print("YADE relax %d ke %.3g J touching pp %d pw %d pairs %d depth %.3g m unbalanced %.3g"
              % (O.iter, kinetic(), c["touch_pp"], c["touch_pw"], c["pairs"], c["depth_pp"], utils.unbalancedForce()))
else:
    O.run(nrelax, True)
t_relax = time.time() - t0
c0, ke0 = census(), kinetic()
O.timingEnabled = True
timing.reset()
t0, r0, p0 = time.time(), O.realtime, time.process_time()
O.run(nstep, True)
wall_t, real_t, cpu_t = time.time() - t0, O.realtime - r0, time.process_time() - p0
c1, ke1 = census(), kinetic()
eng = {e.__class__.__name__: e.execTime * 1e-9 for e in O.engines}
load = open("/proc/loadavg").read().split()[0]
res = dict(code="yade", n=nb, steps=nstep, nrelax=nrelax, dt=DT, verlet=verlet, loop=wall_t, realtime=real_t, cpu=cpu_t,
           interaction_loop=eng.get("InteractionLoop", float("nan")),
           collider=eng.get("InsertionSortCollider", float("nan")),
           newton=eng.get("NewtonIntegrator", float("nan")),
           us_per_ps=1e6 * wall_t / (nb * nstep),
           kn=kn, ks=ks, damping=damping, calibration=calib.replace(" ", "_"),
           idem_contacts=n_idem, build_s=t_build, relax_s=t_relax, ke_start=ke0, ke_end=ke1, load=load,
           threads=O.numThreads, version=yade.config.version if hasattr(yade, "config") else "")
for k, v in c0.items():
    res[k + "_start"] = v
for k, v in c1.items():
    res[k + "_end"] = v
with open(out, "w") as f:
    for k, v in res.items():
        f.write("%s=%s\n" % (k, v))
print("YADE done: %d bodies, %d steps in %.2f s (%.3f us/particle-step), %d/%d touching pp/pw contacts"
      % (nb, nstep, wall_t, res["us_per_ps"], c1["touch_pp"], c1["touch_pw"]))
