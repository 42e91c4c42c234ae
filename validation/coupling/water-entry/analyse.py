#!/usr/bin/python3
"""water-entry/analyse.py WORK OUT: depth vs time of the single polyhedra (AR 0.75, 1.0, 1.5)
beside the Haider-Levenspiel correlation with each shape's sphericity and beside the equivalent
sphere (psi = 1). A report, not a pass/fail check (the paper's measured depths are not here).

Sphericity psi = pi L^2 / S with S the surface of the template at equivalent diameter L = 1
(the sum of |face area vector| in cfd/shapes.idem). ODE: m dv/dt = (m - rho_f V) g
- 1/2 rho_f C_D (pi L^2/4) |v| v, released at rest, no added mass (the DEM side has none
either), C_D of Haider & Levenspiel (1989):
  C_D = 24/Re (1 + A Re^B) + C/(1 + D/Re),  A = exp(2.3288 - 6.4581 psi + 2.4486 psi^2),
  B = 0.0964 + 0.5565 psi,  C = exp(4.905 - 13.8944 psi + 18.4222 psi^2 - 10.2599 psi^3),
  D = exp(1.4681 + 12.2584 psi - 20.7322 psi^2 + 15.8855 psi^3)."""
import sys, os, math
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

work, out = sys.argv[1], sys.argv[2]
stamp = open(os.path.join(out, "stamp.txt")).read().strip().replace("\n", "; ")
L, rp, rf, mu, g = 0.03, 1155.0, 1000.0, 1e-3, 9.81
V, A = math.pi * L**3 / 6, math.pi * L * L / 4
m = rp * V


def cd_hl(Re, psi):
    a = math.exp(2.3288 - 6.4581 * psi + 2.4486 * psi**2)
    b = 0.0964 + 0.5565 * psi
    c = math.exp(4.905 - 13.8944 * psi + 18.4222 * psi**2 - 10.2599 * psi**3)
    d = math.exp(1.4681 + 12.2584 * psi - 20.7322 * psi**2 + 15.8855 * psi**3)
    return 24 / Re * (1 + a * Re**b) + c / (1 + d / Re)


def drag(v, psi):
    w = abs(v)
    if w == 0: return 0.0
    return 0.5 * rf * cd_hl(rf * L * w / mu, psi) * A * w * w


def ode(psi, T):
    f = lambda t, y: [y[1], (-(m - rf * V) * g + drag(y[1], psi) * (1 if y[1] < 0 else -1)) / m]
    s = solve_ivp(f, (0, T[-1]), [0.0, 0.0], t_eval=T, rtol=1e-9, atol=1e-12, max_step=1e-3)
    return -s.y[0], -s.y[1]          # depth, downward speed


def terminal(psi):
    return brentq(lambda w: drag(w, psi) - (m - rf * V) * g, 1e-4, 5.0)


lines_out = []
fig, ax = plt.subplots(figsize=(6.8, 4.8))
colours = {"0.75": "tab:blue", "1.0": "tab:green", "1.5": "tab:red"}
rows = []
for ar in ("0.75", "1.0", "1.5"):
    case = os.path.join(work, "water-entry-AR" + ar)
    faces = [l.split() for l in open(case + "/cfd/shapes.idem") if len(l.split()) == 3]
    S = sum(math.sqrt(sum(float(x)**2 for x in f)) for f in faces)
    psi = math.pi / S
    lines = open(case + "/dem/entry.dump").read().split("\n")
    T, Z, VZ = [], [], []
    for i, l in enumerate(lines):
        if l.startswith("ITEM: TIMESTEP"): t = int(lines[i + 1]) * 1e-4
        if l.startswith("ITEM: ATOMS"):
            v = [float(x) for x in lines[i + 1].split()]
            T.append(t); Z.append(v[1]); VZ.append(v[2])
    T, Z, VZ = np.array(T[:-1]), np.array(Z[:-1]), np.array(VZ[:-1])   # last: after the CFD end
    depth = Z[0] - Z
    dHL, vHL = ode(psi, T)
    dS, vS = ode(1.0, T)
    late = T >= 0.5
    w_sim = -VZ[late].mean()
    w_hl, w_s = terminal(psi), terminal(1.0)
    rows.append((ar, psi, w_sim, w_hl, w_s, depth[-1], dHL[-1], dS[-1]))
    s = ("AR %-4s psi %.3f: mean fall speed 0.5-0.8 s %.3f m/s; terminal Haider-Levenspiel(psi) %.3f m/s (%+.0f %%), "
         "equivalent sphere %.3f m/s (%+.0f %%); depth at %.2f s: %.3f m vs HL %.3f, sphere %.3f"
         % (ar, psi, w_sim, w_hl, 100 * (w_sim / w_hl - 1), w_s, 100 * (w_sim / w_s - 1), T[-1], depth[-1], dHL[-1], dS[-1]))
    print(s); lines_out.append(s)
    c = colours[ar]
    ax.plot(T, depth, "-", color=c, lw=2, label="idem, AR %s (psi %.3f)" % (ar, psi))
    ax.plot(T, dHL, "--", color=c, label="Haider-Levenspiel, psi %.3f" % psi)
    with open(os.path.join(out, "water_entry_AR%s.csv" % ar), "w") as f:
        f.write("# %s\n# AR %s, psi %.5f, L 0.03 m, 1155 kg/m3; depth below the release point\n" % (stamp, ar, psi))
        f.write("t,depth_sim,vdown_sim,depth_HL,vdown_HL,depth_sphere,vdown_sphere\n")
        for r in zip(T, depth, -VZ, dHL, vHL, dS, vS):
            f.write(",".join("%.8g" % x for x in r) + "\n")
ax.plot(T, dS, "k:", lw=2, label="equivalent sphere (HL, psi = 1)")
ax.set_xlabel("t [s]"); ax.set_ylabel("depth below release [m]"); ax.grid(alpha=0.3); ax.legend(fontsize=7)
ax.set_title("single polyhedra, L = 0.03 m, 1155 kg/m3, 0.08 x 0.08 x 0.26 m water column\n" + stamp, fontsize=7)
fig.tight_layout(); fig.savefig(os.path.join(out, "water_entry.png"), dpi=120)
with open(os.path.join(out, "water_entry.txt"), "w") as f:
    f.write(stamp.replace("; ", "\n") + "\n\n" + "\n".join(lines_out) + "\n")
