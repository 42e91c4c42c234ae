#!/usr/bin/python3
"""analyse.py WORK OUT PISO: the checks of validation/coupling (run.sh calls it).

WORK holds the finished runs settling-sphere/ and packed-bed/ (idem-run), OUT gets the CSV,
PNG and summary.txt, PISO is PASS/FAIL of tests/integration/idemfoam_pisofoam_cavity."""
import sys, os, csv, math
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

work, out, piso = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../tests/integration/idemfoam_lib"))
import foamfields as ff

stamp = open(os.path.join(out, "stamp.txt")).read().strip().replace("\n", "; ")
lines_out, ok_all = [], True


def check(name, got, want, tol, unit=""):
    global ok_all
    rel = abs(got - want) / abs(want)
    good = rel <= tol
    ok_all &= good
    s = "%-4s %-58s %.6g vs %.6g %s (rel. %.2e, tol %g)" % ("ok" if good else "FAIL", name, got, want, unit, rel, tol)
    print(s)
    lines_out.append(s)


def note(s):
    print(s)
    lines_out.append(s)


# ---------------------------------------------------------------- drag laws (docs/couplingProperties.md)
def ergun(Re, n): return 4 / 3 * (150 * (1 - n) / n + 1.75 * Re)
def wenyu(Re, n):
    c = 24 / n * (1 + 0.15 * (n * Re)**0.687) if n * Re < 1000 else 0.44 * Re
    return c * n**-1.65
def hg(Re, n):
    psi = 0.5 + math.atan(262.5 * (0.8 - n)) / math.pi
    return psi * ergun(Re, n) + (1 - psi) * wenyu(Re, n)
def schiller(Re, n): return 24 * (1 + 0.15 * Re**0.687)

# ---------------------------------------------------------------- 1. settling sphere
d, rp, rf, mu, g = 5e-4, 1155.0, 1000.0, 1e-3, 9.81
V, A = math.pi * d**3 / 6, math.pi * d * d / 4
m = rp * V
n_cell = 1 - V / 0.0025**3
def K(w, law=hg, n=n_cell):  # F_D = K (u_f - v),  K = 1/2 A mu (C_D Re)/d
    return 0.5 * A * mu * law(rf * d * abs(w) / mu, n) / d
case = os.path.join(work, "settling-sphere")
lines = open(case + "/dem/settling.dump").read().split("\n")
T, Z, VZ, FZ, UFZ, KS = [], [], [], [], [], []
for i, l in enumerate(lines):
    if l.startswith("ITEM: TIMESTEP"): t = int(lines[i + 1]) * 1e-5
    if l.startswith("ITEM: ATOMS"):
        v = [float(x) for x in lines[i + 1].split()]
        T.append(t); Z.append(v[1]); VZ.append(v[2]); FZ.append(v[5]); UFZ.append(v[8]); KS.append(v[9])
T, VZ, FZ, UFZ, KS = map(np.array, (T, VZ, FZ, UFZ, KS))
# the fluid velocity the DEM side held over each coupling interval (piecewise constant)
def uf_at(t):
    k = np.searchsorted(T, t, side="right") - 1
    return UFZ[max(k, 0)] if k >= 1 else 0.0
# the non-drag fluid force the DEM side held over each interval (buoyancy + pressure gradient):
# the applied force minus the implicit drag K (u_f - v_p) of the same dump row
FOTHER = FZ - KS * (UFZ - VZ)
def held(arr, t):
    k = np.searchsorted(T, t, side="right") - 1
    return arr[k] if k >= 1 else arr[0]
# Equation of motion m dv/dt = -m g + F_other + K(|w|) w, w = u_f - v, with the same drag law
# (Huilin-Gidaspow at the cell's n). A: still fluid and F_other = buoyancy only (independent of
# the simulation: the textbook settling problem). B: with the fluid velocity and the non-drag
# force the simulation produced at the particle (checks the DEM side's equation of motion).
def rhs_still(t, y): return [(-(m - rf * V) * g + K(0 - y[0]) * (0 - y[0])) / m]
def rhs_fluid(t, y):
    u = held(UFZ, t)
    return [(-m * g + held(FOTHER, t) + K(u - y[0]) * (u - y[0])) / m]
odeA = solve_ivp(rhs_still, (0, T[-1]), [0.0], t_eval=T, rtol=1e-10, atol=1e-14, max_step=1e-4).y[0]
odeB = solve_ivp(rhs_fluid, (0, T[-1]), [0.0], t_eval=T, rtol=1e-10, atol=1e-14, max_step=1e-5).y[0]
w_hg = brentq(lambda w: K(w) * w - (rp - rf) * V * g, 1e-7, 1.0)
w_sn = brentq(lambda w: K(w, schiller, 1.0) * w - (rp - rf) * V * g, 1e-7, 1.0)
late = (T >= 0.2) & (T < 0.3)
slip = np.abs(UFZ - VZ)
w_sim = slip[late].mean()
check("settling: terminal slip vs Huilin-Gidaspow force balance", w_sim, w_hg, 0.02, "m/s")
check("settling: terminal slip vs Schiller-Naumann (n = 1)", w_sim, w_sn, 0.03, "m/s")
devB = np.abs(VZ[1:-1] - odeB[1:-1]).max() / w_hg
good = devB <= 0.01
ok_all &= good
note("%-4s settling: max |v_sim - v_ODE(simulated u_f, F_other)| / w_terminal = %.2e over 0..0.3 s (tol 1e-2)" % ("ok" if good else "FAIL", devB))
# The sphere starts on a cell face and next crosses one at t = 0.19 s: with the centre void-
# fraction model its volume jumps between cells, dn/dt pulses the fluid, and the pressure-
# gradient force (and u_f) spike. The textbook ODE knows nothing of that; compare before it.
pre = (T > 0) & (T < 0.185)
devA = np.abs(VZ[pre] - odeA[pre]).max() / w_hg
devAslip = np.abs(-slip[pre] - odeA[pre]).max() / w_hg
devAll = np.abs(-slip[1:-1] - odeA[1:-1]).max() / w_hg
# In the still-fluid ODE the slip is the velocity; in the coupled run the fluid of the
# particle's cell is dragged along (u_f up to -0.7 mm/s), so the slip is what the drag law sees.
good = devAslip <= 0.03
ok_all &= good
note("%-4s settling: max |slip_sim - v_ODE(still fluid)| / w_terminal = %.2e for t < 0.185 s (tol 3e-2); [info: particle velocity instead of slip %.2e; slip over 0..0.3 s incl. the cell crossing at 0.19 s %.2e]"
     % ("ok" if good else "FAIL", devAslip, devA, devAll))
with open(os.path.join(out, "settling_sphere.csv"), "w") as f:
    f.write("# %s\n# t [s], vz DEM [m/s], u_f,z at the particle [m/s], slip [m/s], vz ODE with simulated u_f and F_other, vz ODE still fluid, K [kg/s], F_other,z [N]\n" % stamp)
    f.write("t,vz_sim,ufz_sim,slip_sim,vz_ode_fluid,vz_ode_still,K,Fother_z\n")
    for r in zip(T, VZ, UFZ, slip, odeB, odeA, KS, FOTHER):
        f.write(",".join("%.9g" % x for x in r) + "\n")
fig, ax = plt.subplots(figsize=(6.4, 4.4))
ax.plot(T, -VZ * 1e3, "b-", lw=2, label="idem: particle velocity (DEM)")
ax.plot(T, slip * 1e3, "c-", lw=2, label="idem: slip |u_f - v_p|")
ax.plot(T, -odeB * 1e3, "k--", label="ODE, same drag law, simulated u_f and F_other")
ax.plot(T, -odeA * 1e3, "r:", lw=2, label="ODE, same drag law, still fluid")
ax.axhline(w_sn * 1e3, color="g", ls="-.", label="Schiller-Naumann terminal %.2f mm/s" % (w_sn * 1e3))
ax.set_xlabel("t [s]"); ax.set_ylabel("downward velocity [mm/s]"); ax.grid(alpha=0.3); ax.legend(fontsize=8)
ax.set_title("settling sphere d = 0.5 mm, 1155 kg/m3, water\n" + stamp, fontsize=7)
fig.tight_layout(); fig.savefig(os.path.join(out, "settling_sphere.png"), dpi=120)

# ---------------------------------------------------------------- 2. packed beds
rho, area, L = 1000.0, 0.018**2, 0.030
def ergun_dp(U, n, d):
    return 150 * (1 - n)**2 * mu * U / (n**3 * d * d) + 1.75 * (1 - n) * rho * U**2 / (n**3 * d)
def bed(name):
    case = os.path.join(work, name, "cfd")
    res = []
    for t in ("0.05", "0.1", "0.15"):
        p = ff.internal(os.path.join(case, t, "p")).reshape(6, 9).mean(axis=1)
        n = ff.internal(os.path.join(case, t, "voidfraction")).mean()
        U = ff.patch(os.path.join(case, t, "phi"), "outlet").sum() / area
        res.append((float(t), U, n, (p[0] - p[-1]) * rho / L))   # first to last cell centre, 30 mm
    return res
sph = bed("packed-bed")
d_s = 0.003
for t, U, n, dP in sph:
    check("packed bed (spheres): dP/L at U = %.2f mm/s vs Ergun" % (U * 1e3), dP, ergun_dp(U, n, d_s), 0.05, "Pa/m")
# cubes: edge a, equivalent diameter L_eq = a (6/pi)^(1/3), sphericity psi = pi^(1/3) (6V)^(2/3)/S
a_c = 0.0024
L_eq = a_c * (6 / math.pi)**(1 / 3)
psi = math.pi**(1 / 3) * (6 * a_c**3)**(2 / 3) / (6 * a_c * a_c)
ratio = a_c * a_c / (math.pi * L_eq**2 / 4)      # A' of an aligned cube in the flow / pi L^2/4
cub = bed("packed-bed-cubes")
n_c = 1 - 8 * a_c**3 / 0.006**3
check("packed bed (cubes): porosity of the void-fraction field vs 1 - 8 a^3/V_cell", cub[0][2], n_c, 1e-9)
for t, U, n, dP in cub:
    check("packed bed (cubes): dP/L at U = %.2f mm/s vs model (A'/A_sph) Ergun(L_eq)" % (U * 1e3), dP, ratio * ergun_dp(U, n, L_eq), 0.05, "Pa/m")
    note("info packed bed (cubes): dP/L %.4g Pa/m vs Ergun with d_sv = psi L_eq (psi %.3f): %.4g (%+.1f %%), with the equivalent sphere L_eq: %.4g (%+.1f %%)"
         % (dP, psi, ergun_dp(U, n, psi * L_eq), 100 * (dP / ergun_dp(U, n, psi * L_eq) - 1), ergun_dp(U, n, L_eq), 100 * (dP / ergun_dp(U, n, L_eq) - 1)))
with open(os.path.join(out, "packed_bed.csv"), "w") as f:
    f.write("# %s\n# 432 fixed particles on a 3 mm simple cubic lattice; dP/L from the first to the last cell centre (30 mm)\n" % stamp)
    f.write("# spheres d = 3 mm; cubes a = 2.4 mm aligned with the flow (L_eq = %.6g m, psi = %.4f, A'/A_sphere = %.4f)\n" % (L_eq, psi, ratio))
    f.write("bed,t,U_superficial,porosity,dPdL_idem,dPdL_ergun_deq,dPdL_model,dPdL_ergun_dsv\n")
    for t, U, n, dP in sph:
        f.write("spheres,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n" % (t, U, n, dP, ergun_dp(U, n, d_s), ergun_dp(U, n, d_s), ergun_dp(U, n, d_s)))
    for t, U, n, dP in cub:
        f.write("cubes,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n" % (t, U, n, dP, ergun_dp(U, n, L_eq), ratio * ergun_dp(U, n, L_eq), ergun_dp(U, n, psi * L_eq)))
fig, ax = plt.subplots(figsize=(6.4, 4.6))
Us = np.linspace(0, 1.1 * max(r[1] for r in sph + cub), 100)
n = sph[0][2]
ax.plot(Us * 1e3, ergun_dp(Us, n, d_s), "k-", label="Ergun, spheres d 3 mm, n = %.3f" % n)
ax.plot([r[1] * 1e3 for r in sph], [r[3] for r in sph], "bo", ms=8, label="idem, spheres")
n = cub[0][2]
ax.plot(Us * 1e3, ergun_dp(Us, n, psi * L_eq), "r--", label="Ergun, cubes, d_sv = psi L_eq, n = %.3f" % n)
ax.plot(Us * 1e3, ratio * ergun_dp(Us, n, L_eq), "m:", lw=2, label="model: (A'/A_sph) Ergun(L_eq), cubes")
ax.plot([r[1] * 1e3 for r in cub], [r[3] for r in cub], "ms", ms=8, label="idem, aligned cubes a 2.4 mm")
ax.set_xlabel("superficial velocity [mm/s]"); ax.set_ylabel("dP/L [Pa/m]"); ax.grid(alpha=0.3); ax.legend(fontsize=7)
ax.set_title("packed beds of fixed particles (432, 3 mm lattice)\n" + stamp, fontsize=7)
fig.tight_layout(); fig.savefig(os.path.join(out, "packed_bed.png"), dpi=120)

# ---------------------------------------------------------------- 3. momentum balance
with open(os.path.join(out, "momentum.csv"), "w") as f:
    f.write("# %s\ncase,steps,max_rel_imbalance,max_abs_imbalance_N\n" % stamp)
    for c in ("settling-sphere", "packed-bed", "packed-bed-cubes"):
        rr = list(csv.DictReader(open(os.path.join(work, c, "cfd/postProcessing/iDEM/coupling.csv"))))[1:]
        absd = [abs(float(r["drag" + a]) + float(r["fluidSource" + a])) for r in rr for a in "XYZ"]
        rel = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / abs(float(r["dragZ"])) for r in rr if float(r["dragZ"]) != 0)
        f.write("%s,%d,%.3e,%.3e\n" % (c, len(rr), rel, max(absd)))
        good = rel < 1e-12
        ok_all &= good
        note("%-4s momentum (%s): sum of particle drag + fluid source, max rel. %.1e, max abs %.1e N over %d steps (tol 1e-12)"
             % ("ok" if good else "FAIL", c, rel, max(absd), len(rr)))
# ---------------------------------------------------------------- 4. pisoFoam
ok_all &= piso == "PASS"
note("%-4s idemFoam without particles = pisoFoam (tests/integration/idemfoam_pisofoam_cavity): %s" % ("ok" if piso == "PASS" else "FAIL", piso))
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write(stamp.replace("; ", "\n") + "\n\n" + "\n".join(lines_out) + "\n\n" + ("ALL CHECKS PASSED" if ok_all else "SOME CHECKS FAILED") + "\n")
print("ALL CHECKS PASSED" if ok_all else "SOME CHECKS FAILED")
sys.exit(0 if ok_all else 1)
