#!/usr/bin/python3
"""measure.py OUTFILE COMMAND...: run COMMAND and append one line "cpu_s maxrss_kB wall_s rc" to
OUTFILE. cpu_s is user + system time of COMMAND and all its descendants (the trade study's cost:
less sensitive than wall time to other jobs on a shared machine); maxrss_kB is the largest
resident set of any one of them (getrusage RUSAGE_CHILDREN)."""
import resource, subprocess, sys, time

out, cmd = sys.argv[1], sys.argv[2:]
t0 = time.time()
rc = subprocess.call(cmd)
wall = time.time() - t0
r = resource.getrusage(resource.RUSAGE_CHILDREN)
with open(out, "a") as f:
    f.write("%.6f %d %.6f %d\n" % (r.ru_utime + r.ru_stime, r.ru_maxrss, wall, rc))
sys.exit(rc)
