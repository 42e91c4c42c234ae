#!/usr/bin/python3
"""Compares the 500-sphere settling scene on 1 and on 2 MPI ranks (issue 2, "Extremes").

How (stated in README terms):
  * pair hertz/mindlin evaluates every contact in canonical order (lower id first), so a contact
    force is bitwise the same on 1 and 2 ranks; what can differ is the ORDER in which the
    forces on an atom with several contacts are summed (local vs ghost neighbours), i.e.
    rounding, 1e-16 relative. Chaos then amplifies that (e-folding in tens of steps here).
  * Yardstick: a third run on 1 rank whose initial x are perturbed by +-1e-17 m (~1e-14 R,
    a few ulp) on every atom. Such a perturbation is larger than any summation-order rounding,
    and grows through the same chaotic dynamics. Check 1: at every dump time at which the
    yardstick difference is still unsaturated (max |dx| < 1e-2 R), the 1-vs-2-rank max |dx|
    and |dv| must not exceed the yardstick's. A parallel defect (history lost on migration
    or rebuild, a contact with a ghost missed or counted twice, wrong ghost velocity) injects
    an O(1e-6..1) relative force error at once and violates this.
  * Check 2, final aggregates (chaos has decorrelated individual particles by then), with
    tolerances from the physics of a settled bed, not from the measurement:
      mean centre height: |diff| < 0.05 R (a random rearrangement moves a grain by <~ R; the mean
        of 500 of them has a spread R/sqrt(500) = 0.045 R);
      sphere-sphere + sphere-wall contacts (from positions, d < r_i + r_j): |diff| < 5 % (the
        ~1000 contacts of a packing differ between realisations by Poisson-like sqrt(N) ~ 3 %);
      kinetic energy: both runs settled, i.e. rms speed below 0.1 sqrt(g R) (KE below
        0.5 M (0.1 sqrt(g R))^2, 1/20 of the speed gained by falling one radius), and the
        two kinetic energies differ by less than that bound too.
  * Check 3, that the test exercises what it claims: >= 100 neighbour-list rebuilds, atoms
    crossing the rank boundary (x = Lx/2 with processors 2 1 1) during the run, contacts
    spanning the boundary at the end, contacts alive both at 80 % of the run and at the end.
Usage: analyse.py A.dump B.dump C.dump A.screen B.screen ; exit status 1 on failure."""
import sys

import numpy as np

R, LX = 1e-3, 0.0272
WALLS = (("x", 0, 0.0), ("x", 0, LX), ("y", 1, 0.0), ("y", 1, LX), ("z", 2, 0.0))


def load(path):
    frames = {}
    for block in open(path).read().split("ITEM: TIMESTEP")[1:]:
        ls = block.strip().split("\n")
        n = int(ls[2])
        frames[int(ls[0])] = np.array([[float(x) for x in ls[8 + k].split()] for k in range(n)])
    return frames  # columns: id x y z vx vy vz wx wy wz radius


def contacts(fr):
    x, r = fr[:, 1:4], fr[:, 10]
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    touch = np.triu(d < r[:, None] + r[None, :], 1)
    pairs = set(zip(*np.nonzero(touch)))
    walls = sum(int(np.sum(np.abs(x[:, ax] - pos) < r)) for _, ax, pos in WALLS)
    return pairs, walls


def kinetic(fr):
    m = 2500.0 * 4.0 / 3.0 * np.pi * fr[:, 10] ** 3
    return float(np.sum(0.5 * m * np.sum(fr[:, 4:7] ** 2, axis=1) +
                        0.5 * 0.4 * m * fr[:, 10] ** 2 * np.sum(fr[:, 7:10] ** 2, axis=1)))


def builds(screen):
    for line in open(screen):
        if line.startswith("Neighbor list builds"):
            return int(line.split("=")[1])
    return -1


A, B, C = (load(p) for p in sys.argv[1:4])
failures = []
steps = sorted(A)
if sorted(B) != steps or sorted(C) != steps:
    print("FAIL: the runs dumped different steps")
    sys.exit(1)
for fr in (A, B, C):
    if any(fr[s].shape[0] != 500 for s in steps) or any(not np.all(np.isfinite(fr[s])) for s in steps):
        failures.append("atoms lost or non-finite values in a dump")
        break

print("step   max|dx|/R 1v2     yardstick    max|dv| 1v2 [m/s]  yardstick")
first_diff = None
for s in steps:
    dab = np.abs(A[s][:, 1:4] - B[s][:, 1:4]).max() / R
    dac = np.abs(A[s][:, 1:4] - C[s][:, 1:4]).max() / R
    vab = np.abs(A[s][:, 4:7] - B[s][:, 4:7]).max()
    vac = np.abs(A[s][:, 4:7] - C[s][:, 4:7]).max()
    if first_diff is None and (dab > 0 or vab > 0):
        first_diff = s
    flag = ""
    if dac < 1e-2 and (dab > dac or vab > vac):
        flag = "  <-- 1-vs-2-rank difference above the rounding yardstick"
        failures.append("step %d: 1-vs-2-rank difference (dx %.3e R, dv %.3e) above the yardstick "
                        "(dx %.3e R, dv %.3e)" % (s, dab, vab, dac, vac))
    if s % 1000 == 0 or flag:
        print("%6d  %.3e       %.3e    %.3e          %.3e%s" % (s, dab, dac, vab, vac, flag))
if first_diff is None:
    print("1 and 2 ranks bitwise identical at every dump (up to step %d)" % steps[-1])
else:
    print("1 and 2 ranks bitwise identical at every dump up to step %d; first difference at step %d"
          % (steps[steps.index(first_diff) - 1], first_diff))

last, early = steps[-1], steps[int(0.8 * (len(steps) - 1))]
z0 = np.mean(A[0][:, 3])
m = 2500.0 * 4.0 / 3.0 * np.pi * A[0][:, 10] ** 3
released = float(np.sum(m * 9.81 * (A[0][:, 3] - A[last][:, 3])))
agg = {}
for name, fr in (("1 rank", A), ("2 ranks", B), ("yardstick", C)):
    pairs, walls = contacts(fr[last])
    agg[name] = (np.mean(fr[last][:, 3]), len(pairs) + walls, kinetic(fr[last]), pairs)
    print("%-10s mean z %.6f mm, contacts %d (%d pairs + %d wall), KE %.3e J (potential energy "
          "released %.3e J)" % (name, 1e3 * agg[name][0], agg[name][1], len(pairs), walls, agg[name][2], released))
(za, na, ka, pa), (zb, nb, kb, pb) = agg["1 rank"][:4], agg["2 ranks"][:4]
if abs(za - zb) >= 0.05 * R:
    failures.append("mean height differs by %.3e R >= 0.05 R" % (abs(za - zb) / R))
if abs(na - nb) >= 0.05 * na:
    failures.append("contact numbers %d vs %d differ by >= 5 %%" % (na, nb))
settled = 0.5 * float(np.sum(m)) * 0.01 * 9.81 * R
for name, k in (("1 rank", ka), ("2 ranks", kb)):
    if k >= settled:
        failures.append("%s not settled: KE %.3e J >= 0.5 M (0.1 sqrt(g R))^2 = %.3e J" % (name, k, settled))
if abs(ka - kb) >= settled:
    failures.append("kinetic energies differ by >= %.3e J" % settled)

# what the run exercised
nb_a, nb_b = builds(sys.argv[4]), builds(sys.argv[5])
half = 0.5 * LX
crossings = 0
for s0, s1 in zip(steps[:-1], steps[1:]):
    crossings += int(np.sum((B[s0][:, 1] < half) != (B[s1][:, 1] < half)))
span = sum(1 for i, j in pb if (B[last][i, 1] < half) != (B[last][j, 1] < half))
pairs_early, _ = contacts(B[early])
alive = len(pairs_early & pb)
print("neighbour rebuilds %d (1 rank) / %d (2 ranks); rank-boundary crossings seen in the dumps %d; "
      "contacts spanning the boundary at the end %d; contacts alive from step %d to %d: %d"
      % (nb_a, nb_b, crossings, span, early, last, alive))
if min(nb_a, nb_b) < 100:
    failures.append("fewer than 100 neighbour rebuilds")
if crossings == 0:
    failures.append("no atom crossed the rank boundary")
if span == 0:
    failures.append("no contact spans the rank boundary at the end")
if alive < 100:
    failures.append("fewer than 100 contacts persisted over the last 20 %% of the run")

for f in failures:
    print("FAIL: " + f)
print("mpi_equivalence: %s" % ("FAILED" if failures else "passed"))
sys.exit(1 if failures else 0)
