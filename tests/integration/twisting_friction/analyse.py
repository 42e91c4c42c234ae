#!/usr/bin/python3
"""Checks of tests/integration/twisting_friction (run.sh says what and why)."""
import math
import os
import sys

import numpy as np

L = float(sys.argv[1])
G, MU_SPIN = 9.81, 0.5
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "check_lib"))
from checks import check, report  # noqa: E402


def motion(name):
    return np.loadtxt(name + ".motion", skiprows=1)  # t x y z vx vz Lx Ly Lz


def mass(name):
    return next(float(l.split()[2]) for l in open(name + ".out") if l.startswith("grain mass"))


def quaternions(name):
    """(time index, quaternion w x y z, centre) of the grain from the dump."""
    frames, lines = [], open(name + ".q").read().split("\n")
    for k, l in enumerate(lines):
        if l.startswith("ITEM: ATOMS"):
            f = [float(x) for x in lines[k + 1].split()]
            frames.append((np.array(f[1:5]), np.array(f[5:8])))
    return frames


side = L * (math.pi / 6.0) ** (1.0 / 3.0)
a_square = (math.sqrt(2.0) + math.log(1.0 + math.sqrt(2.0))) / 6.0 * side
for floor in ("wall", "grain"):
    name = f"spin_{floor}_patch"
    m, d = mass(name), motion(name)
    t, lz = d[:, 0], d[:, 8]
    rate = MU_SPIN * m * G * a_square          # -dL_z/dt of Coulomb friction over the face
    t_stop = lz[0] / rate
    window = (lz < 0.9 * lz[0]) & (lz > 0.1 * lz[0])
    slope = np.polyfit(t[window], lz[window], 1)[0]
    check(abs(-slope / rate - 1) < 0.03,
          f"{name}: dL_z/dt = {slope:.5e} N m against -mu m g a_sq = {-rate:.5e} (ratio {-slope / rate:.4f}, within 3 %)")
    k = np.argmax(lz <= 0.0)  # the first zero crossing, interpolated
    stopped = t[k - 1] + (t[k] - t[k - 1]) * lz[k - 1] / (lz[k - 1] - lz[k])
    check(abs(stopped / t_stop - 1) < 0.03,
          f"{name}: spin stops at t = {stopped * 1e3:.3f} ms against L_z(0)/M = {t_stop * 1e3:.3f} ms (within 3 %)")
    after = t > 2 * t_stop
    check(np.abs(lz[after]).max() < 1e-3 * lz[0],
          f"{name}: at rest after 2 t*: max |L_z| = {np.abs(lz[after]).max():.2e} (< 1e-3 L_z(0) = {1e-3 * lz[0]:.2e})")
    off = motion(f"spin_{floor}_off")
    late = off[:, 0] > 1.2 * t_stop
    check(off[late, 8].min() > 0.99 * off[0, 8],
          f"spin_{floor}_off (control): without twisting friction L_z keeps {off[late, 8].min() / off[0, 8]:.4f} of its start")
a, b = motion("spin_grain_patch"), motion("spin_grain_patch_np2")
check(a.shape == b.shape and np.abs(a - b).max() <= 1e-12 * np.abs(a).max(),
      f"spin_grain_patch: 1 and 2 ranks give the same motion (max difference {np.abs(a - b).max():.2e})")



def rest(name, t1=0.6, t2=1.2, span=0.05):
    """Displacement between the mean positions over [t1, t1+span] and [t2-span, t2] (the
    means remove the decaying vibration of a settled grain), the rotation between the
    orientations at t1 and t2, and the largest speed after t1."""
    d, q = motion(name), quaternions(name)
    t = d[:, 0]
    a, b = d[(t >= t1) & (t <= t1 + span), 1:4].mean(0), d[(t >= t2 - span) & (t <= t2 + 1e-9), 1:4].mean(0)
    dt = t[1] - t[0]
    q1, q2 = q[int(round(t1 / dt))][0], q[-1][0]
    angle = 2.0 * math.acos(min(1.0, abs(float(np.dot(q1, q2)))))
    speed = np.abs(d[t >= t1, 4]).max()
    return np.linalg.norm(b - a), angle, speed


for name in ("slope_wall_patch", "slope_wall_off", "slope_grain_patch", "slope_grain_off",
             "box_wall_patch", "box_grain_patch"):
    shift, angle, speed = rest(name)
    text = (f"{name}: from t = 0.6 to 1.2 s the grain moves {shift:.2e} m and turns {angle:.2e} rad "
            f"(max |v_x| {speed:.1e} m/s)")
    if name == "slope_wall_patch":
        check(shift < 1e-8 and angle < 1e-5, text + " (at rest: < 1e-8 m = 1e-6 L, < 1e-5 rad)")
        at_rest = (shift, angle)
    elif name == "slope_wall_off":
        check(shift > 1e3 * at_rest[0] and angle > 1e3 * at_rest[1],
              text + " (control: creeps, > 1000 times the above)")
    else:
        print("info " + text + " (measured, not checked)")
a, b = motion("slope_wall_patch"), motion("slope_wall_patch_np2")
check(a.shape == b.shape and np.abs(a - b).max() <= 1e-12 * np.abs(a).max(),
      f"slope_wall_patch: 1 and 2 ranks give the same motion (max difference {np.abs(a - b).max():.2e})")
report("twisting_friction")
