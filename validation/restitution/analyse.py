#!/usr/bin/python3
"""Per-grain analysis of the in.impact runs of validation/restitution (README.md says why).

For each grain: the normal restitution e_z = v_z,out / V0 of its centre, its spin after the
impact (the rotational share of the rebound energy), the corners below the plane (the most at
one time, and the number of separate touches), and for a single-corner touch the rigid-body
prediction: the corner at lever r sees the effective mass m_eff = 1 / (1/m + (r x n).I^-1(r x n)),
while the law's dashpot uses m* = m, so the contact point rebounds with
e_c = e_Hertz(eta sqrt(m / m_eff)) and the centre with e_z = (1 + e_c) m_eff / m - 1.
Usage: analyse.py RUN [RUN...] (RUN = OUT of in.impact in the current directory)."""
import math
import os
import sys

import numpy as np


def _contact_analysis():
    """validation/contact/analyse.py: its damped Hertz impact and eq. 13 (one place for both)."""
    import importlib.util
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "contact", "analyse.py")
    spec = importlib.util.spec_from_file_location("contact_analyse", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_contact = _contact_analysis()
damped_hertz_restitution, tsuji_eta = _contact.damped_hertz_restitution, _contact.tsuji_eta

V0, L, RHO, E_REQ = 0.5, 0.005, 2650.0, 0.3


def frames(path, ncol):
    out, lines = [], open(path).read().split("\n")
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        if lines[k].startswith("ITEM: ATOMS"):
            rows = []
            k += 1
            while k < len(lines) and lines[k] and not lines[k].startswith("ITEM"):
                rows.append([float(x) for x in lines[k].split()])
                k += 1
            out.append((step, np.array(rows).reshape(-1, ncol)))
            continue
        k += 1
    return out


def rot(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def shapes(vtk):
    """World vertices and faces of each grain id at the start (fix vtk/polyhedron's file)."""
    lines = open(vtk).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    pts = np.array([[float(x) for x in lines[i + 1 + k].split()] for k in range(int(lines[i].split()[1]))])
    j = next(k for k, l in enumerate(lines) if l.startswith("POLYGONS"))
    polys = [[int(x) for x in lines[j + 1 + k].split()[1:]] for k in range(int(lines[j].split()[1]))]
    c = next(k for k, l in enumerate(lines) if l.startswith("SCALARS id"))
    ids = [int(lines[c + 2 + k]) for k in range(len(polys))]
    grains = {}
    for poly, gid in zip(polys, ids):
        grains.setdefault(gid, []).append(poly)
    return pts, grains


def inertia(pts, faces, centre):
    """Volume and inertia tensor about `centre` of the closed polyhedron (fan tetrahedra)."""
    vol, second = 0.0, np.zeros((3, 3))
    for f in faces:
        a = pts[f[0]] - centre
        for k in range(1, len(f) - 1):
            b, c = pts[f[k]] - centre, pts[f[k + 1]] - centre
            v = np.dot(a, np.cross(b, c)) / 6.0
            vol += v
            s = a + b + c
            second += v / 20.0 * (np.outer(a, a) + np.outer(b, b) + np.outer(c, c) + np.outer(s, s))
    return vol, RHO * (np.trace(second) * np.eye(3) - second)


def analyse(run):
    traj = frames(run + ".traj", 7)           # id z vz vx wx wy wz
    last = traj[-1][1]
    rows = []
    q = frames(run + ".q", 9) if not run.startswith("sphere") else None
    pts, grains = shapes(run + "_0.vtk") if q else (None, None)
    for g in range(last.shape[0]):
        gid = int(last[g, 0])
        e_z = last[g, 2] / V0
        w = last[g, 4:7]
        row = dict(run=run, id=gid, e_z=e_z, e_x=last[g, 3] / V0, spin=np.linalg.norm(w) * L / 2 / V0)
        if q:
            x0, q0 = q[0][1][g, 1:4], q[0][1][g, 4:8]
            vid = sorted({i for f in grains[gid] for i in f})
            body = (rot(q0).T @ (pts[vid] - x0).T).T
            remap = {v: k for k, v in enumerate(vid)}
            vol, I = inertia(body, [[remap[i] for i in f] for f in grains[gid]], np.zeros(3))
            m = RHO * vol
            below, touches, most, first, was = [], 0, 0, None, False
            for step, fr in q:
                world = (rot(fr[g, 4:8]) @ body.T).T + fr[g, 1:4]
                n = int((world[:, 2] < 0.0).sum())
                if n and not was:
                    touches += 1
                    if first is None:
                        first = world[np.argmin(world[:, 2])] - fr[g, 1:4]
                        R0 = rot(fr[g, 4:8])
                most = max(most, n)
                was = n > 0
            # effective mass of the first corner along the plane's normal
            rn = np.cross(first, [0, 0, 1.0])
            Iw = R0 @ I @ R0.T
            m_eff = 1.0 / (1.0 / m + rn @ np.linalg.solve(Iw, rn))
            e_c = damped_hertz_restitution(tsuji_eta(E_REQ) * math.sqrt(m / m_eff))
            row.update(corners=most, touches=touches, lever=math.hypot(first[0], first[1]) / (L / 2),
                       m_eff=m_eff / m, e_pred=(1 + e_c) * m_eff / m - 1,
                       rot_share=0.5 * w @ (rot(q[-1][1][g, 4:8]) @ I @ rot(q[-1][1][g, 4:8]).T) @ w
                       / (0.5 * m * V0 ** 2))
        rows.append(row)
    return rows


if __name__ == "__main__":
    keys = ["run", "id", "e_z", "e_x", "spin", "corners", "touches", "lever", "m_eff", "e_pred", "rot_share"]
    print(",".join(keys))
    for run in sys.argv[1:]:
        for r in analyse(run):
            print(",".join(f"{r[k]:.5g}" if isinstance(r.get(k), float) else str(r.get(k, "")) for k in keys))
