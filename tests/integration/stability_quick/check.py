#!/usr/bin/python3
"""Checks of tests/integration/stability_quick/run.sh (see there). Usage: check.py SRC WORK."""
import math, os, re, sys

import numpy as np

src, work = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "validation", "stability"))
import stability as S  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "check_lib"))
from checks import check, report  # noqa: E402


def thermo_energy(log):
    """c_tke + f_shapes[1] per thermo line (step, n, tke, rot)."""
    rows = []
    for l in open(log):
        f = l.split()
        if len(f) == 4 and f[0].isdigit():
            try:
                rows.append([float(x) for x in f])
            except ValueError:
                pass
    return np.array(rows)


# A. stable
a = S.run_gas(work, "A", ar=1.0, frac=0.1)
print("A: %d steps of %.3g s = 0.1 T_R (T_R %.4g s): energy growth %+.2e, end %+.2e, deepest vertex %.3g L "
      "(limit %.3g L), n %d = %d present + %d out + %d lost" % (a["steps"], a["dt"], a["T_R"], a["energy_growth"],
      a["energy_end"], a["depth_wall"], a["depth_limit"], a["inserted"], a["present"], a["left_outlet"], a["lost"]))
check(a["verdict"] == "stable", "A at 0.1 T_R judged stable (verdict %s %s)" % (a["verdict"], a["criteria"]))
check(0 <= a["energy_growth"] <= S.TOL_ENERGY, "A energy never above the start by more than %g: %+.2e" % (S.TOL_ENERGY, a["energy_growth"]))
check(a["depth_wall"] > 0, "A the grain did touch the walls (deepest vertex %.3g L > 0)" % a["depth_wall"])
check(a["inserted"] == a["present"] == 1 and a["lost"] == 0, "A inserted %d = present %d, lost %d" % (a["inserted"], a["present"], a["lost"]))
check(a["warned_TR"] == 0.0, "A no fix nve/polyhedron time-step warning at 0.1 T_R")
fr = S.read_dump(os.path.join(work, "A.dump"))
th = thermo_energy(os.path.join(work, "A.log"))
e_dump = np.array([S.energies(x).sum() for _, x in fr])
e_th = th[:, 2] + th[:, 3]
n = min(len(e_dump), len(e_th))
rel = np.abs(e_dump[:n] / e_th[:n] - 1).max()
check(n > 100 and rel < 1e-9, "A dump energy 1/2 m v^2 + 1/2 w.L = LIGGGHTS c_ke + f_shapes[1] at %d samples (max rel. diff %.1e, tol 1e-9)" % (n, rel))
check(abs(th[:, 2:].sum(axis=1).max() / e_th[0] - 1 - a["energy_growth"]) < 1e-9, "A thermo's max energy gives the same growth %+.2e" % (th[:, 2:].sum(axis=1).max() / e_th[0] - 1))
# vertices: position + quaternion + body vertices (from the first vtk) vs the last vtk
shapes0 = S.read_vtk(os.path.join(work, "A_0.vtk"))
last_step, last = fr[-1]
shapes1 = S.read_vtk(os.path.join(work, "A_%d.vtk" % last_step))
r0 = fr[0][1][0]
B = S.Body(shapes0[1][0], shapes0[1][1], r0[2:5], r0[13:17])
w = last[0, 2:5] + B.v @ S.quat_matrix(last[0, 13:17]).T
dev = np.abs(w - shapes1[1][0]).max() / 2e-3
check(dev < 1e-6, "A vertices rebuilt from x + R(q) v_body = fix vtk/polyhedron's at step %d (max dev %.1e L, tol 1e-6)" % (last_step, dev))

# B. unstable at 3 T_R
b = S.run_gas(work, "B", ar=1.0, frac=3.0)
print("B: %d steps at 3 T_R: energy growth %+.2e, deepest vertex %.3g L (limit %.3g L), lost %d"
      % (b["steps"], b["energy_growth"], max(b["depth_wall"], b["depth_pair"]), b["depth_limit"], b["lost"]))
check(b["verdict"] == "unstable" and b["criteria"], "B at 3 T_R judged unstable by: %s" % b["criteria"])
fired = [c for c in ("energy", "tunnel", "lost") if c in b["criteria"].split("+")]
check(len(fired) >= 1, "B at least one physical criterion fired (%s)" % ",".join(fired))
check(b["warned_TR"] > 0 and abs(b["warned_TR"] / b["T_R"] - 1) < 5e-3,
      "B fix nve/polyhedron warns with T_R %.4g s = the map's %.4g s (tol 0.5 %%: it prints 3 digits)" % (b["warned_TR"], b["T_R"]))

# C. outlet and conservation
c = S.run_gas(work, "C", fine=(5, 6), frac=0.1, L=4e-3, outlet=True, crossings=2.0, tol=S.TOL_ENERGY_MULTI)
print("C: 1 coarse + 6 fines 1:5 at 0.1 T_R(fine): inserted %d, present %d, through the outlet %d, lost %d, "
      "LIGGGHTS count(all) at the end %d; verdict %s %s" % (c["inserted"], c["present"], c["left_outlet"], c["lost"],
      c["count_thermo_end"], c["verdict"], c["criteria"]))
check(c["inserted"] == 7 and c["inserted"] == c["present"] + c["left_outlet"] and c["lost"] == 0,
      "C inserted %d = present %d + left through the outlet %d, none lost" % (c["inserted"], c["present"], c["left_outlet"]))
check(c["left_outlet"] >= 1, "C the outlet was used (%d through it), so the count is tested" % c["left_outlet"])
check(c["count_thermo_end"] == c["present"], "C LIGGGHTS's count(all) %d = present in the dump %d" % (c["count_thermo_end"], c["present"]))
check(c["verdict"] == "stable", "C judged stable (%s %s)" % (c["verdict"], c["criteria"]))

# D. binary collision against its resolved reference
d = S.run_pair(work, "D", ar=1.0, frac=0.1)
print("D: collision at 0.1 T_R: E_end - E_end(0.01 T_R) = %+.2e E0 (the contact model alone: %+.2e E0)"
      % (d["energy_growth_vs_ref"], d["energy_model"]))
check(d["contact"] == 1 and d["verdict"] == "stable", "D the grains collided and the run is stable (%s %s)" % (d["verdict"], d["criteria"]))

report("stability_quick")
