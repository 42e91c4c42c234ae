#!/usr/bin/env bash
# fix wall/hertz/mindlin ... permeable OPENING: particles not larger than the opening pass, larger
# ones are stopped (on the plane: centre one radius above it, to the Hertz overlap); after
# `fix_modify ID permeable sealed` small ones are stopped too.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
"$exe" -in "$here/in.sieve" -log none > out 2>&1 || { tail out; echo "FAIL: did not run"; exit 1; }
/usr/bin/python3 - <<'PY'
import sys
open_ = next(l.split() for l in open("out") if l.startswith("OPEN"))
sealed = next(l.split() for l in open("out") if l.startswith("SEALED"))
zs, zl, z3 = float(open_[2]), float(open_[4]), float(sealed[2])
checks = [
    (zs < -0.02, f"1 mm sphere passed the 2 mm opening: z = {zs:.4f} m (fell through the plane)"),
    (abs(zl - 0.002) < 1e-4, f"4 mm sphere stopped on the plane: z = {zl:.6f} m (radius 0.002 m, less the overlap)"),
    (abs(z3 - 0.0005) < 1e-4, f"after sealing, a 1 mm sphere is stopped: z = {z3:.6f} m (radius 0.0005 m)"),
]
fails = 0
for ok, text in checks:
    print(("ok   " if ok else "FAIL ") + text); fails += not ok
print(f"permeable_wall: {len(checks) - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
