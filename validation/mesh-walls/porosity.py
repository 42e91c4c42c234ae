#!/usr/bin/python3
"""Issue 20, item 2, second check: a polyhedron bed (25-corner AR 1 grains) poured into an STL
cylinder (64 facets, fix wall/polyhedron mesh) has the porosity of the same bed in the primitive
zcylinder, within the spread over insertion seeds. validation/polyhedra/in/in.pack with the
cylinder line swapped (in/stl.styles vs in/zcylinder.styles); porosity of the central sub-volume
(1 L from wall and floor, 1.5 L below the top centre) from the grain volumes whose centres lie
in it, and of the whole bed (as validation/polyhedra/validate.py).
  [RANKS=2] /usr/bin/python3 validation/mesh-walls/porosity.py EXE [SEEDS]
Writes results/porosity.csv and results/porosity.md (with RANKS=N > 1: each run under
mpirun -np N, into results/porosity_Nranks.*); exits 1 if the check fails."""
import math, os, subprocess, sys, tempfile, time
import numpy as np
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
EXE = sys.argv[1]
SEEDS = [int(s) for s in (sys.argv[2].split(",") if len(sys.argv) > 2 else ["32452843", "49979687", "67867967"])]
NP, RCYL, L, TSETTLE = 150, 0.015, 0.004, 0.1
RANKS = int(os.environ.get("RANKS", "1"))
SUFFIX = "" if RANKS == 1 else f"_{RANKS}ranks"
MPI = [] if RANKS == 1 else ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS)]
WORK = tempfile.mkdtemp(prefix="mesh-porosity.")
STL = os.path.join(WORK, "cyl.stl")
subprocess.check_call(["/usr/bin/python3", os.path.join(HERE, "in", "make_cylinder_stl.py"), STL,
                       str(RCYL), "0.12", "64", "0.004"])

def run(kind, seed):
    tag = f"{kind}_{seed}"
    cmd = MPI + [EXE, "-in", os.path.join(ROOT, "validation", "polyhedra", "in", "in.pack"), "-log", "none",
           "-var", "KIND", kind, "-var", "STL", STL, "-var", "NC", "25", "-var", "AR", "1.0",
           "-var", "NP", str(NP), "-var", "RCYL", str(RCYL), "-var", "L", str(L), "-var", "TSETTLE",
           str(TSETTLE), "-var", "DIR", os.path.join(HERE, "in"), "-var", "OUT", tag, "-var", "SEED", str(seed)]
    t0 = time.time()
    with open(os.path.join(WORK, tag + ".screen"), "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=WORK)
    if rc:
        sys.exit(f"{tag} failed: " + open(os.path.join(WORK, tag + ".screen")).read()[-800:])
    lines = open(os.path.join(WORK, tag + ".final")).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    a = np.array(" ".join(lines[i + 1:]).split(), float).reshape(-1, 7)
    vol, x, y, z = a[:, 2] / 2650.0, a[:, 4], a[:, 5], a[:, 6]
    r_in, z_lo, z_hi = RCYL - L, L, z.max() - 1.5 * L
    inside = (np.hypot(x, y) < r_in) & (z > z_lo) & (z < z_hi)
    por = 1.0 - vol[inside].sum() / (math.pi * r_in ** 2 * (z_hi - z_lo))
    ztop = np.sort(z)[-max(1, len(z) // 10):].mean()
    bed = 1.0 - vol.sum() / (math.pi * RCYL ** 2 * ztop)
    escaped = int((np.hypot(x, y) > RCYL).sum())
    return dict(kind=kind, seed=seed, n=len(z), por=por, bed=bed, escaped=escaped, wall=time.time() - t0)

rows = [run(kind, s) for s in SEEDS for kind in ("zcylinder", "stl")]
os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
with open(os.path.join(HERE, "results", f"porosity{SUFFIX}.csv"), "w") as f:
    f.write("cylinder,seed,grains,porosity_subvolume,porosity_bed,grains_outside_cylinder,wall_s\n")
    for r in rows:
        f.write(f"{r['kind']},{r['seed']},{r['n']},{r['por']:.5f},{r['bed']:.5f},{r['escaped']},{r['wall']:.0f}\n")
fails = 0
lines = []
for key, name in (("por", "central sub-volume"), ("bed", "whole bed")):
    a = np.array([r[key] for r in rows if r["kind"] == "zcylinder"])
    b = np.array([r[key] for r in rows if r["kind"] == "stl"])
    spread = max(a.max() - a.min(), b.max() - b.min())
    diff = b.mean() - a.mean()
    ok = abs(diff) <= spread
    fails += not ok
    lines.append(f"{'ok  ' if ok else 'FAIL'} porosity of the {name}: STL cylinder {b.mean():.4f} "
                 f"(seeds {', '.join(f'{v:.4f}' for v in b)}) vs zcylinder {a.mean():.4f} "
                 f"(seeds {', '.join(f'{v:.4f}' for v in a)}): difference {diff:+.4f}, seed spread {spread:.4f}")
esc = sum(r["escaped"] for r in rows)
fails += esc > 0
lines.append(f"{'ok  ' if esc == 0 else 'FAIL'} no grain centre outside the cylinder ({esc})")
stamp = (f"date {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; commit "
         + subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
         + f"; machine {os.uname().nodename}; command: RANKS={RANKS} /usr/bin/python3 validation/mesh-walls/porosity.py {EXE} {','.join(map(str, SEEDS))}")
with open(os.path.join(HERE, "results", f"porosity{SUFFIX}.md"), "w") as f:
    f.write("# Porosity: STL cylinder against zcylinder (issue 20, item 2)\n\n" + stamp + "\n\n"
            + f"{NP} grains (25 corners, AR 1, L = {L} m) in a cylinder of radius {RCYL} m (64 facets), "
            + f"floor zplane 0, settled {TSETTLE} s after the fall; {len(SEEDS)} insertion seeds; {RANKS} MPI rank(s).\n\n"
            + "\n".join("    " + l for l in lines) + "\n")
print("\n".join(lines))
sys.exit(1 if fails else 0)
