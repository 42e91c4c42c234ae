#!/usr/bin/python3
# Energy balance of every grain-grain contact over consecutive steps of a conservative run
# (e = 1, mu = 0: measure.sh ENERGY=N). Velocity Verlet changes the kinetic energy by the
# trapezoid work of the forces (plus terms that telescope), so a contact injects
#   m = W + dU,  W = 1/2 sum_{t = k, k+1} [F_t . (dx_a - dx_b) + (r_a,t x F_t) . dphi_a - (r_b,t x F_t) . dphi_b],
#   U = 2/5 K s^{5/2} = 2/5 F^{5/3} K^{-2/3},  K = 4/3 E* sqrt(R*) (eqs. 5, 8, 10),
# per step (0 for a conservative, smooth force up to O(dt^3)). The injections are summed by
# what happened to the contact between the two steps: kept its type and normal; kept its type
# but its normal turned by more than 0.01 rad (EPA's normal jumping between faces of the
# Minkowski difference); changed type; opened or closed.
#   /usr/bin/python3 energy_probe.py energy.atoms energy.contacts [E nu]
import collections
import sys

import numpy as np

E = float(sys.argv[3]) if len(sys.argv) > 3 else 1e8
NU = float(sys.argv[4]) if len(sys.argv) > 4 else 0.3
ESTAR = E / (2 * (1 - NU * NU))
NAMES = {0: 'ss', 1: 'vv', 2: 've', 3: 'vf', 4: 'ee', 5: 'ef', 6: 'ff'}


def blocks(path):
    for blk in open(path).read().split('ITEM: TIMESTEP')[1:]:
        lines = blk.split('\n')
        step = int(lines[1])
        i = [k for k, l in enumerate(lines) if l.startswith('ITEM: ATOMS') or l.startswith('ITEM: ENTRIES')][0]
        rows = [[float(x) for x in l.split()] for l in lines[i + 1:] if l.strip()]
        yield step, np.array(rows)


def rotvec(q1, q0):
    """rotation vector of q1 * conj(q0) (world frame), quaternions (w, x, y, z)"""
    w0, v0 = q0[0], -q0[1:]
    w1, v1 = q1[0], q1[1:]
    w = w1 * w0 - v1.dot(v0)
    v = w1 * v0 + w0 * v1 + np.cross(v1, v0)
    if w < 0:
        w, v = -w, -v
    s = np.linalg.norm(v)
    return np.zeros(3) if s == 0 else 2 * np.arctan2(s, w) * v / s


atoms = {s: {int(r[0]): r for r in a} for s, a in blocks(sys.argv[1])}
contacts = {}
for s, a in blocks(sys.argv[2]):
    d = {}
    for r in a:
        i, j = int(r[9]), int(r[10])
        f = r[3:9].copy() if i < j else -r[3:9]
        d[(min(i, j), max(i, j))] = (r[0:3], f, int(r[11]))
    contacts[s] = d
steps = sorted(set(atoms) & set(contacts))


def state(step, pair):
    """force on the lower id, point, U, normal of a contact at a step (None if absent)"""
    c = contacts[step].get(pair)
    if c is None:
        return None
    p, f, t = c
    fn = np.linalg.norm(f[0:3])
    da, db = atoms[step][pair[0]][8], atoms[step][pair[1]][8]
    K = 4.0 / 3.0 * ESTAR * np.sqrt(da * db / (2 * (da + db)))
    return dict(p=p, F=f[0:3] + f[3:6], U=0.4 * fn ** (5 / 3) * K ** (-2 / 3), n=f[0:3] / max(fn, 1e-300), t=t)


sums = collections.defaultdict(float)
absums = collections.defaultdict(float)
counts = collections.Counter()
bytype = collections.defaultdict(float)
bysame = collections.defaultdict(float)
nsame = collections.Counter()
jump = collections.defaultdict(list)
nsteps = 0
for k0, k1 in zip(steps[:-1], steps[1:]):
    if k1 != k0 + 1:
        continue
    nsteps += 1
    A0, A1 = atoms[k0], atoms[k1]
    moves = {}
    for pair in set(contacts[k0]) | set(contacts[k1]):
        s0, s1 = state(k0, pair), state(k1, pair)
        W = 0.0
        for s, A in ((s0, A0), (s1, A1)):
            if s is None:
                continue
            for sign, a in ((1.0, pair[0]), (-1.0, pair[1])):
                if a not in moves:
                    moves[a] = (A1[a][2:5] - A0[a][2:5], rotvec(A1[a][9:13], A0[a][9:13]))
                dx, dphi = moves[a]
                r = s['p'] - A[a][2:5]
                W += 0.5 * sign * (s['F'].dot(dx) + np.cross(r, s['F']).dot(dphi))
        dU = (s1['U'] if s1 else 0.0) - (s0['U'] if s0 else 0.0)
        m = W + dU
        if s0 is None or s1 is None:
            cls = 'opened or closed'
        elif s0['t'] != s1['t']:
            cls = 'type changed'
            bytype[tuple(sorted((NAMES[s0['t']], NAMES[s1['t']])))] += m
            jump[cls].append(np.linalg.norm(s1['p'] - s0['p']))
        elif np.arccos(np.clip(s0['n'].dot(s1['n']), -1, 1)) > 0.01:
            cls = 'same type, normal turned > 0.01 rad'
            jump[cls].append(np.linalg.norm(s1['p'] - s0['p']))
        else:
            cls = 'same type and normal'
            if np.linalg.norm(s1['p'] - s0['p']) > 1e-4:
                cls = 'same type and normal, point moved > 0.1 mm'
        if s0 is not None and s1 is not None and s0['t'] == s1['t']:
            bysame[NAMES[s0['t']]] += m
            nsame[NAMES[s0['t']]] += 1
        sums[cls] += m
        absums[cls] += abs(m)
        counts[cls] += 1
tot = sum(sums.values())
print('%d steps, %d contact-steps; energy injected by the grain-grain contacts: %.3e J per step' %
      (nsteps, sum(counts.values()), tot / nsteps))
print('| class | contact-steps per step | injected per step [J] | share | sum of abs per step [J] | median point jump [m] |')
print('|---|---:|---:|---:|---:|---:|')
for cls in sorted(counts, key=lambda c: -abs(sums[c])):
    j = '%.2e' % np.median(jump[cls]) if jump[cls] else ''
    print('| %s | %.1f | %.3e | %.0f %% | %.3e | %s |' % (cls, counts[cls] / nsteps, sums[cls] / nsteps,
                                                           100 * sums[cls] / tot if tot else 0, absums[cls] / nsteps, j))
print('type changes by pair of types, injected per step [J]:',
      ', '.join('%s-%s %.2e' % (a, b, v / nsteps) for (a, b), v in sorted(bytype.items(), key=lambda x: -abs(x[1]))))
print('contacts keeping their type, by type: contact-steps per step, injected per step [J]:',
      ', '.join('%s %.1f %.2e' % (t, nsame[t] / nsteps, v / nsteps) for t, v in sorted(bysame.items(), key=lambda x: -abs(x[1]))))
