#!/usr/bin/python3
"""hertz/mindlin in a displacement-controlled tangential cycle at constant normal load P
(validation/contact: in/tangential_cycle.in, analyse.tangential_cycle), amplitude A in units of
the full-slip displacement s_t,max (eq. 14 of the seed paper):
  * `tangential mindlin_deresiewicz` (eqs. 11-14, Masing's rules): the energy dissipated per
    cycle and the force amplitude against Mindlin-Deresiewicz theory with Masing's rules
    (analyse.masing_loop, integrated independently of the code), A = 0.2, 0.6, 1.0 on one MPI
    rank and A = 0.6 on two (the spheres on different ranks, the processor grid asserted: the
    contact record of a ghost);
  * `tangential history` (linear spring k_t = 8 G* a = 1.5 mu P / s_t,max, Coulomb cap): an
    elastic-perfectly-plastic spring dissipates nothing below its slip point A = 2/3 and
    4 (A - 2/3) mu P s_t,max above it; its force amplitude is min(1.5 A, 1) mu P.
Tolerance 0.5 % (relative) on energies and force amplitudes, and below the slip point an energy
below 1e-3 of Mindlin-Deresiewicz's at the same amplitude. Usage: check.py EXE WORKDIR."""
import os, re, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../.."))
sys.path.insert(0, os.path.join(ROOT, "validation/contact"))
import analyse as ca  # noqa: E402

exe, work = sys.argv[1], sys.argv[2]
np2 = os.path.join(work, "liggghts-np2")
with open(np2, "w") as f:
    f.write('#!/bin/sh\nexec mpirun --oversubscribe -np 2 %s "$@"\n' % exe)
os.chmod(np2, 0o755)
TOL = 0.005
failed = 0


def check(label, got, want):
    global failed
    ok = abs(got - want) <= TOL * abs(want)
    failed += not ok
    print("%s %s: %.6g, expected %.6g (%+.3f %%, tol %.1f %%)" % ("ok  " if ok else "FAIL", label, got, want,
          100 * (got - want) / want, 100 * TOL), flush=True)


for ranks, e in ((1, exe), (2, np2)):
    run = ca.Runner(e, "/usr/bin/liggghts", os.path.join(work, "np%d" % ranks))
    for amp in ((0.2, 0.6, 1.0) if ranks == 1 else (0.6,)):
        w, fa = ca.tangential_cycle(run, "md_%g" % amp, "idem_limit", amp, tangential="mindlin_deresiewicz")
        w_th, fa_th = ca.masing_loop(amp)
        check("np%d mindlin_deresiewicz A=%g energy/cycle" % (ranks, amp), w, w_th)
        check("np%d mindlin_deresiewicz A=%g force amplitude" % (ranks, amp), fa, fa_th)
    screen = open(os.path.join(work, "np%d" % ranks, "idem_limit", "md_0.6", "screen.txt")).read()
    grid = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", screen).groups()
    if grid != (str(ranks), "1", "1"):
        failed += 1
        print("FAIL np%d: processor grid %s, expected %d by 1 by 1 (one sphere per rank)" % (ranks, " by ".join(grid), ranks))
run = ca.Runner(exe, "/usr/bin/liggghts", os.path.join(work, "np1"))
for amp in (0.4, 0.8):
    w, fa = ca.tangential_cycle(run, "history_%g" % amp, "idem_limit", amp, tangential="history")
    check("history A=%g force amplitude" % amp, fa, min(1.5 * amp, 1.0))
    if amp < 2.0 / 3.0:
        limit = 1e-3 * ca.masing_loop(amp)[0]
        ok = w <= limit
        failed += not ok
        print("%s history A=%g energy/cycle: %.3g, expected 0 (below %.3g)" % ("ok  " if ok else "FAIL", amp, w, limit))
    else:
        check("history A=%g energy/cycle" % amp, w, 4.0 * (amp - 2.0 / 3.0))
print("tangential_masing: %s" % ("FAIL (%d)" % failed if failed else "all passed"))
sys.exit(1 if failed else 0)
