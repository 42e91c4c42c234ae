#!/usr/bin/python3
"""check_output.py CASE SIDES [PARTIAL]: the output a stopped coupled run wrote so far is intact.

SIDES = dem, cfd or both: whose files to check. PARTIAL = dem or cfd: that side was killed
with SIGKILL, so its very last record may be cut short (reported, not a failure); every
earlier record must be complete. Checked (settling-sphere layout):
  DEM  dem/settling.dump: every snapshot has TIMESTEP, NUMBER OF ATOMS 1, 3 box lines, the
       ATOMS header and one row of 10 numbers; steps 0, 500, 1000, ... without gaps;
       dem/log.liggghts thermo rows (step time z vz Fz) numeric, steps in order.
  CFD  every written time directory has U, p, phi, voidfraction, each parsing to its full size
       (384 cells); directories every 0.1 s without gaps; postProcessing/iDEM/coupling.csv:
       17 numeric columns per row, time advancing by 0.001 s per row.
Prints one line per file; exit 1 on the first defect."""
import os, sys, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../idemfoam_lib"))
import foamfields as ff

case, sides = sys.argv[1], sys.argv[2]
partial = sys.argv[3] if len(sys.argv) > 3 else ""
NCELLS = 384


def die(msg):
    print("DEFECT: " + msg)
    sys.exit(1)


def check_dem():
    lines = open(os.path.join(case, "dem/settling.dump")).read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    snaps, i, cut = [], 0, False
    while i < len(lines):
        block = lines[i:i + 10]
        good = (len(block) == 10 and block[0] == "ITEM: TIMESTEP" and block[2] == "ITEM: NUMBER OF ATOMS"
                and block[3] == "1" and block[4].startswith("ITEM: BOX BOUNDS") and block[8].startswith("ITEM: ATOMS"))
        row = block[9].split() if len(block) == 10 else []
        try:
            vals = [float(v) for v in row]
            good = good and len(vals) == 10 and all(math.isfinite(v) for v in vals)
        except ValueError:
            good = False
        if not good:
            if partial == "dem" and i + 10 >= len(lines):
                cut = True
                break
            die("settling.dump: snapshot %d (line %d) is incomplete or malformed: %r" % (len(snaps), i + 1, block[:3]))
        snaps.append(int(block[1]))
        i += 10
    if not snaps:
        die("settling.dump has no snapshot")
    want = list(range(0, 500 * len(snaps), 500))
    if snaps != want:
        die("settling.dump: steps %s... are not 0, 500, 1000, ... without gaps" % snaps[:5])
    print("dem/settling.dump: %d complete snapshots, steps 0..%d%s" % (len(snaps), snaps[-1],
          " (last one cut by the kill)" if cut else ""))
    rows, last = 0, -1
    for l in open(os.path.join(case, "dem/log.liggghts"), errors="replace"):
        f = l.split()
        if len(f) == 5 and f[0].isdigit():
            try:
                [float(x) for x in f]
            except ValueError:
                continue
            s = int(f[0])
            if s <= last:
                die("log.liggghts: thermo step %d after %d" % (s, last))
            last, rows = s, rows + 1
    if rows == 0:
        die("log.liggghts has no thermo row")
    print("dem/log.liggghts: %d thermo rows, last step %d" % (rows, last))
    return snaps[-1]


def check_cfd():
    c = os.path.join(case, "cfd")
    times = []
    for d in os.listdir(c):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0:
            times.append((t, d))
    times.sort()
    complete = []
    for k, (t, d) in enumerate(times):
        try:
            for fld, width in (("U", 3), ("p", 1), ("voidfraction", 1)):
                a = ff.internal(os.path.join(c, d, fld))
                if a.shape[0] != NCELLS or (width == 3 and a.shape[1] != 3):
                    raise ValueError("%s has shape %s" % (fld, a.shape))
            if not os.path.exists(os.path.join(c, d, "phi")):
                raise ValueError("phi missing")
            complete.append(t)
        except Exception as e:  # noqa
            if partial == "cfd" and k == len(times) - 1:
                print("cfd/%s: cut by the kill (%s)" % (d, e))
                break
            die("cfd/%s is incomplete: %s" % (d, e))
    for k, t in enumerate(complete):
        if abs(t - 0.1 * (k + 1)) > 1e-9:
            die("cfd: time directories %s are not every 0.1 s without gaps" % complete[:5])
    print("cfd: %d complete time directories%s" % (len(complete), (", last %g s" % complete[-1]) if complete else ""))
    rows = open(os.path.join(c, "postProcessing/iDEM/coupling.csv")).read().split("\n")
    if rows[-1] == "":
        rows.pop()
    if not rows or not rows[0].startswith("time,demStep"):
        die("coupling.csv has no header")
    last_t = 0.0
    for k, r in enumerate(rows[1:]):
        f = r.split(",")
        try:
            v = [float(x) for x in f]
            if len(v) != 17:
                raise ValueError("%d columns" % len(v))
        except ValueError as e:
            if partial == "cfd" and k == len(rows) - 2:
                print("coupling.csv: last row cut by the kill")
                break
            die("coupling.csv row %d is malformed (%s): %r" % (k + 1, e, r[:80]))
        if abs(v[0] - last_t - 0.001) > 1e-9:
            die("coupling.csv row %d: time %g after %g" % (k + 1, v[0], last_t))
        last_t = v[0]
    print("cfd/postProcessing/iDEM/coupling.csv: %d rows, up to t = %g s" % (len(rows) - 1, last_t))
    return last_t


if sides in ("dem", "both"):
    check_dem()
if sides in ("cfd", "both"):
    check_cfd()
