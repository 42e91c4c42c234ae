#!/usr/bin/python3
"""Shares of the 'divided' void fraction against the exact volume of the ball in each cell.

    check_shares.py balls FILE            writes the test balls (x y z d per line, m)
    check_shares.py check N OUTPUT...     compares dividedSharesCheck's output (N samples)

The balls (d = 6 mm in 10 mm cubes, the straddled face/edge/corner at 20 mm):
  - face sweeps: the centre moved through a face along x, y and z, offsets t R,
    t = -0.95 .. 0.95 in steps of 0.05 (39 balls per axis, t = 0: centred on the face);
  - edges: offsets (t1, t2) R across the edge along z, x and y, t in {-0.6, -0.3, 0, 0.3, 0.6};
  - corners: offsets (t1, t2, t3) R, t in {-0.5, 0, 0.5}, and 100 random centres within 0.9 R
    of the corner in each coordinate.

Exact share of a cell: the volume of ball ∩ cell box over the ball's volume, integrated over x
(scipy quad) of the disc-rectangle area, which is closed form (the chord integral
1/2 (y s + r^2 asin(y/r))).

Tolerances, from the sampling resolution: each of the N points stands for V/N, a cube of edge
s = (4 pi/(3 N))^(1/3) R. Only points within s/2 of a face can sit on the wrong side of it
for the volume they stand for, and with a uniform layout at most about half of those do:
  1. every share within the sum, over the faces of that cell that cut the ball, of half the
     ball's volume fraction lying within s/2 of the face (cap(h - s/2) - cap(h + s/2))/2,
     h = the face's distance from the centre in radii; N = 64 (the default): 0.15 for a face
     through the centre, 0.09 where the cap holds 8.6 % of the ball;
  2. no bias: along each axis the mean signed error of the upper cell's share over the sweep
     (the sweep samples the face's position uniformly, so its mean is half the first moment of
     the points along that axis) within a quarter of one sample's share, 0.25/N;
  3. a ball centred on a face gives each side 1/2 within half a sample's share, 0.5/N;
  4. the shares of each ball sum to 1 within 1e-12.
"""
import sys
import math
import numpy as np
from scipy.integrate import quad

D = 6e-3
R = D / 2
FACE = 20e-3


def balls():
    out = []
    centre = np.array([15e-3, 15e-3, 15e-3])
    ts = np.round(np.arange(-0.95, 0.951, 0.05), 10)
    for ax in range(3):
        for t in ts:
            c = centre.copy(); c[ax] = FACE + t * R
            out.append(("face", "xyz"[ax], t, c))
    grid = [-0.6, -0.3, 0.0, 0.3, 0.6]
    for along in range(3):
        a, b = [k for k in range(3) if k != along]
        for t1 in grid:
            for t2 in grid:
                c = centre.copy(); c[a] = FACE + t1 * R; c[b] = FACE + t2 * R
                out.append(("edge", "xyz"[along], (t1, t2), c))
    for t1 in (-0.5, 0, 0.5):
        for t2 in (-0.5, 0, 0.5):
            for t3 in (-0.5, 0, 0.5):
                out.append(("corner", "", (t1, t2, t3), FACE + R * np.array([t1, t2, t3])))
    rng = np.random.default_rng(20261217)
    for _ in range(100):
        out.append(("corner", "random", None, FACE + R * rng.uniform(-0.9, 0.9, 3)))
    return out


def cap(h):
    """Volume fraction of the unit ball beyond a plane at distance h from its centre."""
    h = min(max(h, -1.0), 1.0)
    return (1 - h) ** 2 * (2 + h) / 4


def chord_integral(y, r):
    y = min(max(y, -r), r)
    return 0.5 * (y * math.sqrt(max(r * r - y * y, 0.0)) + r * r * math.asin(y / r))


def disc_rect(r, cy, cz, ly, hy, lz, hz):
    """Area of the disc (cy, cz, r) inside the rectangle [ly, hy] x [lz, hz], exactly."""
    a, b = max(ly, cy - r), min(hy, cy + r)
    if not a < b:
        return 0.0
    cuts = {a, b}
    for v in (abs(hz - cz), abs(lz - cz)):   # where the chord's ends cross the rectangle's edges
        if 0 < v < r:
            w = math.sqrt(r * r - v * v)
            for y in (cy - w, cy + w):
                if a < y < b:
                    cuts.add(y)
    cuts = sorted(cuts)
    area = 0.0
    for y0, y1 in zip(cuts, cuts[1:]):
        m = 0.5 * (y0 + y1) - cy
        s = math.sqrt(max(r * r - m * m, 0.0))
        top_is_chord = cz + s < hz
        bottom_is_chord = cz - s > lz
        if (min(hz, cz + s) - max(lz, cz - s)) <= 0:
            continue
        const = (0.0 if top_is_chord else hz - cz) - (0.0 if bottom_is_chord else lz - cz)
        k = int(top_is_chord) + int(bottom_is_chord)
        area += const * (y1 - y0) + k * (chord_integral(y1 - cy, r) - chord_integral(y0 - cy, r))
    return area


def ball_box(c, lo, hi):
    """Fraction of the ball (c, R) inside the box [lo, hi]."""
    a, b = max(lo[0], c[0] - R), min(hi[0], c[0] + R)
    if not a < b:
        return 0.0
    f = lambda x: disc_rect(math.sqrt(max(R * R - (x - c[0]) ** 2, 0.0)), c[1], c[2],
                            lo[1], hi[1], lo[2], hi[2])
    v, _ = quad(f, a, b, epsabs=1e-16, epsrel=1e-11, limit=200)
    return v / (4 / 3 * math.pi * R ** 3)


def tolerance(c, lo, hi, s):
    tol = 0.0
    for k in range(3):
        for plane in (lo[k], hi[k]):
            h = abs(plane - c[k]) / R
            if h < 1:
                tol += 0.5 * (cap(h - s / 2) - cap(h + s / 2))
    return tol


def check(N, path):
    cells, shares, centre = {}, {}, {}
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "CELL":
            cells[int(w[1])] = (np.array(list(map(float, w[2:5]))), np.array(list(map(float, w[5:8]))))
        elif w[0] == "BALL":
            shares[int(w[1])] = {}
            centre[int(w[1])] = int(w[6])
        elif w[0] == "SHARE":
            shares[int(w[1])][int(w[2])] = shares[int(w[1])].get(int(w[2]), 0.0) + float(w[3])
    B = balls()
    if len(shares) != len(B):
        print("FAIL N %d: %d balls in the output, %d expected" % (N, len(shares), len(B)))
        return False
    s = (4 * math.pi / (3 * N)) ** (1 / 3)
    ok = True
    worst = {}          # kind -> (error / tolerance, error, tolerance, description)
    sweep = {ax: [] for ax in "xyz"}
    centred = []
    sums = 0.0
    for i, (kind, what, t, c) in enumerate(B):
        if centre[i] < 0:
            print("FAIL N %d: ball %d (%s) has no centre cell" % (N, i, kind)); ok = False; continue
        sums = max(sums, abs(sum(shares[i].values()) - 1))
        for cell, (lo, hi) in cells.items():
            if np.any(lo > c + R) or np.any(hi < c - R):
                if cell in shares[i]:
                    print("FAIL N %d: ball %d shares %.3g with cell %d that it does not reach" % (N, i, shares[i][cell], cell)); ok = False
                continue
            exact = ball_box(c, lo, hi)
            got = shares[i].get(cell, 0.0)
            tol = tolerance(c, lo, hi, s)
            err = got - exact
            if tol > 0:
                key = kind + (" " + what if what else "")
                r = abs(err) / tol
                if key not in worst or r > worst[key][0]:
                    worst[key] = (r, err, tol, "t = %s, cell %d: %.4f vs exact %.4f" % (t, cell, got, exact))
            elif abs(err) > 1e-12:
                print("FAIL N %d: ball %d cell %d (no face cuts the ball): %.6g vs %.6g" % (N, i, cell, got, exact)); ok = False
            if kind == "face" and lo[k_of(what)] >= FACE - 1e-9:
                sweep[what].append(err)
                if t == 0:
                    centred.append((what, got))
    for key in sorted(worst):
        r, err, tol, where = worst[key]
        good = r <= 1
        ok &= good
        print("%s N %d, %-13s worst share error %+.4f, %.2f of its tolerance %.4f (%s)"
              % ("ok  " if good else "FAIL", N, key + ":", err, r, tol, where))
    for ax in "xyz":
        bias = float(np.mean(sweep[ax]))
        good = abs(bias) <= 0.25 / N and len(sweep[ax]) == 39
        ok &= good
        print("%s N %d, face sweep along %s: mean share error of the upper cell %+.5f (tol 0.25/N = %.5f)"
              % ("ok  " if good else "FAIL", N, ax, bias, 0.25 / N))
    for ax, got in centred:
        good = abs(got - 0.5) <= 0.5 / N
        ok &= good
        print("%s N %d, ball centred on the %s face: upper share %.5f (1/2 within 0.5/N = %.5f)"
              % ("ok  " if good else "FAIL", N, ax, got, 0.5 / N))
    good = sums <= 1e-12
    ok &= good
    print("%s N %d, shares of each ball sum to 1 within %.1e (tol 1e-12)" % ("ok  " if good else "FAIL", N, sums))
    return ok


def k_of(ax):
    return "xyz".index(ax)


if __name__ == "__main__":
    if sys.argv[1] == "balls":
        with open(sys.argv[2], "w") as f:
            for _, _, _, c in balls():
                f.write("%.17g %.17g %.17g %.17g\n" % (c[0], c[1], c[2], D))
    else:
        sys.exit(0 if check(int(sys.argv[2]), sys.argv[3]) else 1)
