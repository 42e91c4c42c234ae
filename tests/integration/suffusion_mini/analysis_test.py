#!/usr/bin/python3
"""Checks of the suffusion analysis modules on synthetic data with known answers (no DEM run;
CTest integration.suffusion_analysis, a few seconds):

 1. anisotropy, eqs. 22-24 (force_network.plane_anisotropy): an isotropic 3D set of contact
    normals gives alpha ~ 0 in every plane; normals in the x-z plane drawn from
    E(phi) = (1 + a cos 2(phi - b)) / 2 pi give alpha = a, beta = b back; uniform normals with
    normal forces f = 1 + a_n cos 2(phi - b) give alpha_n = a_n and alpha_c ~ 0;
    3D (anisotropy_3d): normals drawn from E(n) = (1 + a_ij n_i n_j) / 4 pi give a = sqrt(3/2 a_ij a_ij)
    and the major axis back;
 2. strong and weak contacts (load_network + strong_weak, through a written dump local file):
    normal forces 1, 1, 1, 1, 6 N: mean 2 N, one strong contact (20 %) carrying 60 % of the load;
 3. sections (pore_sections): random convex polyhedra (qhull hulls of random points, rotated)
    written as fix vtk/polyhedron files, a cube with horizontal faces and a sphere: the section
    area integrated over height equals the volume (qhull's, independent) to 1e-9; an empty
    section is one pore of area pi R^2 (raster, within 1 %), Feret ratio ~ 1 and the form factor
    of a rasterised disc (0.88-0.95: the marching-squares contour is ~5 % longer than the circle);
    a square grain of 10 mm rasterises to 100 mm^2 within one pixel row; a sphere and the cube cut
    by a slab (section_volume with bounds) give the spherical segment's pi h^2 (3 r - h) / 3 and the
    cube's share of the slab, and skeletons.layer_volumes their shares of layers;
 4. skeletons (cases/suffusion/skeletons/skeletons.py): on synthetic stage-2 files of 6 grains and
    5 contacts, contacts per grain 5/6 and coordination number 10/6 (suffusion_io.skeleton_summary),
    rattlers (grains with < 2 contacts) and the mechanical coordination number (2C - N1) / (N - N0 - N1)
    counted by hand; the spread over seeds against numpy (mean, min, max, sample sd); the ordering
    of porosities and the pairs swapped against a reference order; run.sh stops on a bad LAST_STAGE
    with a message naming the accepted values.
Tolerances: sampling noise of N draws ~ 1/sqrt(N); N = 40000 gives ~0.01 on alpha.
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "../../../cases/suffusion/analysis"))
import force_network as fnw  # noqa: E402
import pore_sections as ps  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "../coupled_lib"))
from checklist import check, finish  # noqa: E402


rng = np.random.default_rng(20261213)
N = 40000

# ---- 1. anisotropy ---------------------------------------------------------------------------
iso = rng.normal(size=(N, 3))
iso /= np.linalg.norm(iso, axis=1)[:, None]
for plane in fnw.PLANES:
    alpha, _ = fnw.plane_anisotropy(iso, np.ones(N), plane)
    check(alpha < 0.03, "isotropic normals: alpha_c = %.4f in the %s plane (tol 0.03)" % (alpha, plane[0]))
a3, _ = fnw.anisotropy_3d(fnw.fabric_tensor(iso, np.ones(N)))
check(a3 < 0.1, "isotropic normals: 3D a_c = %.4f (tol 0.1; sampling noise ~0.04)" % a3)

a, b = 0.4, math.radians(30.0)
phi = rng.uniform(0, 2 * np.pi, 4 * N)  # rejection sampling of eq. 22
phi = phi[rng.uniform(0, 1 + a, len(phi)) < 1 + a * np.cos(2 * (phi - b))][:N]
d = np.column_stack([np.sin(phi), np.zeros(len(phi)), np.cos(phi)])  # phi from the z axis
alpha, beta = fnw.plane_anisotropy(d, np.ones(len(d)), fnw.PLANES[0])
check(abs(alpha - a) < 0.02 and abs(math.degrees(beta - b)) < 2.0,
      "eq. 22 sample (a = %.2f, b = %.0f deg): alpha_c = %.4f, beta_c = %.2f deg (tol 0.02, 2 deg)" % (a, math.degrees(b), alpha, math.degrees(beta)))

an, bn = 0.3, math.radians(-20.0)
phi = rng.uniform(0, 2 * np.pi, N)
d = np.column_stack([np.sin(phi), np.zeros(N), np.cos(phi)])
f = 1.0 + an * np.cos(2 * (phi - bn))
alpha_n, beta_n = fnw.plane_anisotropy(d, f, fnw.PLANES[0])
alpha_c, _ = fnw.plane_anisotropy(d, np.ones(N), fnw.PLANES[0])
check(abs(alpha_n - an) < 0.02 and abs(math.degrees(beta_n - bn)) < 2.0 and alpha_c < 0.03,
      "forces f = 1 + %.1f cos 2(phi + 20 deg) on uniform normals: alpha_n = %.4f, beta_n = %.2f deg, alpha_c = %.4f"
      % (an, alpha_n, math.degrees(beta_n), alpha_c))

A = np.diag([-0.2, -0.2, 0.4])  # E(n) = (1 + a_ij n_i n_j) / 4 pi, a_ij deviatoric
n = rng.normal(size=(6 * N, 3))
n /= np.linalg.norm(n, axis=1)[:, None]
dens = 1 + np.einsum("ki,ij,kj->k", n, A, n)
n = n[rng.uniform(0, 1.4, len(n)) < dens][:N]
a3, ang = fnw.anisotropy_3d(fnw.fabric_tensor(n, np.ones(len(n))))
want = math.sqrt(1.5 * np.sum(A * A))
check(abs(a3 - want) < 0.05 and math.degrees(ang) < 5.0,
      "3D sample of a_ij = diag(-0.2, -0.2, 0.4): a = %.4f (want %.4f, tol 0.05), major axis %.2f deg from z"
      % (a3, want, math.degrees(ang)))

# ---- 2. strong and weak contacts through the file readers ------------------------------------
tmp = tempfile.mkdtemp(prefix="suffusion_analysis_test.")
fn = [1.0, 1.0, 1.0, 1.0, 6.0]
with open(os.path.join(tmp, "contacts.txt"), "w") as fh:
    fh.write("ITEM: TIMESTEP\n7\nITEM: NUMBER OF ENTRIES\n5\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n")
    fh.write("ITEM: ENTRIES " + " ".join("c_contacts[%d]" % k for k in range(1, 13)) + "\n")
    for k, f in enumerate(fn):
        fh.write("0 0 0.5 0 0 %.17g 0.1 0 0 %d %d 0\n" % (f, k + 1, k + 2))
with open(os.path.join(tmp, "grains.dump"), "w") as fh:
    fh.write("ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n6\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius diameter\n")
    for k in range(6):
        fh.write("%d %d 0 0 %g 0.001 0.002\n" % (k + 1, 1 if k < 3 else 2, 0.1 * k))
net = fnw.load_network(os.path.join(tmp, "contacts.txt"), fnw.read_dump(os.path.join(tmp, "grains.dump")))
ns, share, load, ms, mw = fnw.strong_weak(net["fn_mag"], np.mean(net["fn_mag"]))
check(ns == 1 and abs(share - 20) < 1e-9 and abs(load - 60) < 1e-9 and ms == 6 and mw == 1,
      "forces 1,1,1,1,6 N: %d strong (%.1f %% of the contacts, %.1f %% of the load; want 1, 20, 60)" % (ns, share, load))
check(list(net["pair"]) == [0, 0, 1, 2, 2], "pair kinds from the grain types: %s (want coarse-coarse x2, coarse-fine, fine-fine x2)" % list(net["pair"]))
fnw.write_vtk(net, os.path.join(tmp, "net.vtk"), "test")
txt = open(os.path.join(tmp, "net.vtk")).read().split()
check(txt[txt.index("POINTS") + 1] == "15" and txt[txt.index("LINES") + 1] == "10",
      "VTK: 3 points and 2 line cells per contact")

# ---- 3. sections ------------------------------------------------------------------------------
def vtk_file(path, polys):
    """polys: list of (id, vertices, faces) -> a file like fix vtk/polyhedron's."""
    pts, cells, ids, off = [], [], [], 0
    for pid, v, faces in polys:
        pts.append(v)
        cells += [[off + i for i in f] for f in faces]
        ids += [pid] * len(faces)
        off += len(v)
    pts = np.concatenate(pts)
    with open(path, "w") as fh:
        fh.write("# vtk DataFile Version 3.0\ntest\nASCII\nDATASET POLYDATA\nPOINTS %d double\n" % len(pts))
        np.savetxt(fh, pts, fmt="%.17g")
        fh.write("POLYGONS %d %d\n" % (len(cells), sum(len(c) + 1 for c in cells)))
        for c in cells:
            fh.write("%d %s\n" % (len(c), " ".join(map(str, c))))
        fh.write("CELL_DATA %d\nSCALARS id int 1\nLOOKUP_TABLE default\n" % len(cells))
        fh.write("\n".join(map(str, ids)) + "\n")


polys, volumes = [], {}
for pid in range(1, 21):
    p = rng.normal(size=(25, 3))
    p /= np.linalg.norm(p, axis=1)[:, None]
    p *= rng.uniform(0.5, 1.5, 3)  # a spheroid-like random polyhedron
    p = Rotation.random(random_state=pid).apply(p) * 3e-3 + rng.uniform(-0.01, 0.01, 3)
    h = ConvexHull(p)
    polys.append((pid, p, [list(s) for s in h.simplices]))
    volumes[pid] = h.volume
cube = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=float) * 0.004
faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
polys.append((21, cube, faces))
volumes[21] = 0.004 ** 3
vtk_file(os.path.join(tmp, "poly.vtk"), polys)
read = ps.read_vtk_polyhedra(os.path.join(tmp, "poly.vtk"))
grains = [dict(id=pid, kind="polyhedron", vertices=v, edges=e, zmin=v[:, 2].min(), zmax=v[:, 2].max(), volume=volumes[pid])
          for pid, (v, e) in read.items()]
grains.append(dict(id=99, kind="sphere", centre=np.zeros(3), radius=2e-3, zmin=-2e-3, zmax=2e-3,
                   volume=4 / 3 * math.pi * 8e-9))
err = ps.section_volume_check(grains)
check(len(read) == 21 and all(len(e) == (36 if pid == 21 else 3 * 25 - 6) or pid == 21 for pid, (v, e) in read.items()),
      "VTK reader: 21 polyhedra, the hulls' 69 edges each")
check(np.max(np.abs(err)) < 1e-9, "section area integrated over height = volume: worst relative error %.1e over 20 random "
      "polyhedra, a cube with horizontal faces and a sphere (tol 1e-9)" % np.max(np.abs(err)))
check(abs(ps.section_area(ps.section(grains[20], 0.002)) - 0.004 ** 2) < 1e-15,
      "cube section: area %.4g m2 (want 1.6e-05)" % ps.section_area(ps.section(grains[20], 0.002)))

pixel = 6e-4
solid, domain, _, _ = ps.raster([], 0.0, pixel)
pp, _ = ps.pores(solid, domain, pixel)
check(len(pp) == 1 and abs(pp[0]["area"] / (math.pi * 0.025 ** 2) - 1) < 0.01 and 0.88 < pp[0]["form_factor"] < 0.95
      and pp[0]["aspect_ratio"] > 0.97,
      "empty section: %d pore, area / pi R^2 = %.4f, form factor %.3f (a rasterised disc: 0.88-0.95, the "
      "marching-squares contour is ~5 %% longer than the circle), Feret ratio %.3f" % (len(pp), pp[0]["area"] / (math.pi * 0.025 ** 2), pp[0]["form_factor"], pp[0]["aspect_ratio"]))
box = dict(id=1, kind="polyhedron", vertices=(cube - 0.002) * 2.5, edges=read[21][1], zmin=-0.005, zmax=0.005, volume=1e-6)
solid, domain, _, _ = ps.raster([box], 0.0013, pixel)
area = solid.sum() * pixel ** 2
check(abs(area - 1e-4) < 4 * 0.01 * pixel, "10 mm square grain: raster area %.4g m2 (want 1e-4 within one pixel row)" % area)
pp, _ = ps.pores(solid, domain, pixel)
check(len(pp) == 1, "one grain in the middle: the pore around it is one (%d)" % len(pp))

sphere = grains[-1]
for lo, hi in ((-1.0, 5e-4), (1e-3, 1.0), (-5e-4, 5e-4)):
    h_lo, h_hi = max(lo, -2e-3) + 2e-3, min(hi, 2e-3) + 2e-3  # heights above the sphere's bottom
    want = math.pi / 3 * (h_hi ** 2 * (6e-3 - h_hi) - h_lo ** 2 * (6e-3 - h_lo))
    got = ps.section_volume(sphere, lo, hi)
    check(abs(got / want - 1) < 1e-12, "sphere between z = %g and %g: %.6g m3 (segment formula %.6g)" % (lo, hi, got, want))
got = ps.section_volume(grains[20], 0.001, 0.0025)
check(abs(got - 0.004 ** 2 * 0.0015) < 1e-18, "cube between z = 1 and 2.5 mm: %.6g m3 (want 2.4e-08)" % got)

# ---- 4. skeletons ------------------------------------------------------------------------------
sys.path.insert(0, os.path.join(HERE, "../../../cases/suffusion/skeletons"))
import skeletons as sk  # noqa: E402
from suffusion_io import skeleton_summary  # noqa: E402

res = os.path.join(tmp, "results")
os.makedirs(res)
os.rename(os.path.join(tmp, "contacts.txt"), os.path.join(res, "contacts_stage2.txt"))
os.rename(os.path.join(tmp, "grains.dump"), os.path.join(res, "skeleton.dump"))
with open(os.path.join(res, "stage2.vars"), "w") as fh:
    fh.write("variable zPlate equal 0.07\nvariable POROSITY equal 0.38\n")
k = skeleton_summary(res)
check(k["grains"] == 6 and k["contacts"] == 5 and abs(k["contacts_per_grain"] - 5 / 6) < 1e-15
      and abs(k["coordination_number"] - 10 / 6) < 1e-15,
      "skeleton_summary: %d grains, %d contacts, %.4f contacts per grain, coordination number %.4f (want 6, 5, 5/6, 10/6)"
      % (k["grains"], k["contacts"], k["contacts_per_grain"], k["coordination_number"]))
# the chain 1-2-3-4-5-6 (contacts k, k+1) with grain 7 alone: ends 1 and 6 have one contact, 7 none
chain = dict(id1=np.arange(1, 6), id2=np.arange(2, 7))
r, zm = sk.coordination(chain, range(1, 8))
check(r == 3 and abs(zm - (2 * 5 - 2) / (7 - 1 - 2)) < 1e-15,
      "rattlers of a 6-grain chain and a lone grain: %d (want 3), mechanical coordination %.3f (want 8/4 = 2)" % (r, zm))
x = [0.391, 0.385, 0.402, 0.388]
n, m, lo, hi, sd = sk.spread(x)
check(n == 4 and abs(m - np.mean(x)) < 1e-15 and lo == min(x) and hi == max(x) and abs(sd - np.std(x, ddof=1)) < 1e-15,
      "spread of 4 porosities: mean %.4f, %.3f-%.3f, sd %.5f (numpy: %.5f)" % (m, lo, hi, sd, np.std(x, ddof=1)))
vol = sk.layer_volumes([grains[20], sphere], np.array([-0.003, 0.0, 0.001, 0.0025, 0.004]))
cap = lambda a, b: math.pi * (4e-6 * (b - a) - (b ** 3 - a ** 3) / 3)  # noqa: E731  (sphere r = 2 mm about z = 0)
want = [cap(-0.002, 0.0), 1.6e-8 + cap(0.0, 0.001), 2.4e-8 + cap(0.001, 0.002), 2.4e-8]
check(np.allclose(vol, want, rtol=1e-12, atol=0), "layer volumes of the cube and the sphere: %s (want %s)" % (vol, np.array(want)))
ours = {"sphere": 0.39, "AR 0.5": 0.35, "AR 1.0": 0.36, "AR 2.0": 0.34}
paper = {"sphere": 0.394, "AR 0.5": 0.367, "AR 1.0": 0.381, "AR 2.0": 0.343}
check(sk.ordering(ours) == ["sphere", "AR 1.0", "AR 0.5", "AR 2.0"] and sk.swapped_pairs(ours, paper) == []
      and sk.swapped_pairs(dict(ours, **{"AR 2.0": 0.355}), paper) == [("AR 0.5", "AR 2.0")],
      "ordering of the means and the pairs swapped against the paper's order")
run_sh = os.path.join(HERE, "../../../cases/suffusion/run.sh")
env = dict(os.environ, LAST_STAGE="2-3", IDEM_RUN=os.path.join(HERE, "../../../foam-coupler/launcher/idem-run"))
p = subprocess.run(["bash", run_sh, os.path.join(tmp, "bad")], env=env, capture_output=True, text=True, timeout=60)
check(p.returncode == 2 and "LAST_STAGE must be 2" in p.stderr and "(got '2-3')" in p.stderr
      and not os.path.exists(os.path.join(tmp, "bad", "run_info.txt")),
      "run.sh LAST_STAGE=2-3: exit %d, %r (want 2 and the accepted values, nothing run)" % (p.returncode, p.stderr.strip()))

finish("suffusion_analysis")
