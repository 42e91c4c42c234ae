#!/bin/bash
# Mass conservation with a time-varying void fraction (eq. 1, ddt(n) + div(phi) = 0).
# A 1-D channel (L = 1 m, 50 cells, cross-section A = 0.01 m2), inlet U = 0.1 m/s (interstitial),
# outlet p = 0. The 'prescribed' coupling model sets n(x,t) = (1 - w(t)) nFrom + w(t) nTo with
# nFrom = 1 and nTo = 0.8 for 0.3 < x < 0.7 (1 elsewhere), w(t) piecewise linear through
# (0, 0), (0.25, 0.5), (0.5, 0.25): particles come in, then partly leave.
# Checks, every one of the 50 time steps (written every step):
#  1. discrete balance: sum_i n_i V_i (t) - sum_i n_i V_i (0) = - sum_steps dt * (net outflow),
#     within 1e-9 of the largest change of sum n V;
#  2. analytic outflow: phi_out = n_in U_in A - A * dw/dt * int (nTo - nFrom) dx
#                              = 1e-3 + 8e-4 * dw/dt  [m3/s] (2.6e-3, then 2e-4), within 1e-6 rel.
source "$(dirname "$0")/../idemfoam_lib/common.sh"
source "$IDEM_TEST_LIB/channel.sh"

c="$SCRATCH/channel"
make_channel "$c" 50
foamDictionary "$c/system/controlDict" -entry writeInterval -set 1 > /dev/null
scalar_field "$c/0/voidfraction" voidfraction "[0 0 0 0 0 0 0]" "uniform 1"
scalar_field "$c/0/voidfractionFrom" voidfractionFrom "[0 0 0 0 0 0 0]" "uniform 1"
nto="nonuniform List<scalar> 50 ( $(awk 'BEGIN{for(i=0;i<50;i++){x=(i+0.5)/50; printf "%s ", (x>0.3&&x<0.7)?0.8:1}}') )"
scalar_field "$c/0/voidfractionTo" voidfractionTo "[0 0 0 0 0 0 0]" "$nto"
cat > "$c/constant/couplingProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
type prescribed;
prescribedCoeffs
{
    from    voidfractionFrom;
    to      voidfractionTo;
    weight  table ((0 0) (0.25 0.5) (0.5 0.25));
}
DICT
run_foam "$c" blockMesh
run_foam "$c" "$IDEMFOAM"

"$PY" - "$c" <<'PYEOF'
import sys, os
import numpy as np
sys.path.insert(0, os.environ["IDEM_TEST_LIB"])
import foamfields as ff
case = sys.argv[1]
N, L, A, Uin, dt = 50, 1.0, 0.01, 0.1, 0.01
V = np.full(N, A * L / N)
times = sorted((d for d in os.listdir(case) if d.replace(".", "").isdigit() and d != "0"), key=float)
assert len(times) == 50, times
M0 = (ff.internal(os.path.join(case, "0", "voidfractionFrom")) * V).sum()
def w(t):
    return np.interp(t, [0, 0.25, 0.5], [0, 0.5, 0.25])
cum_out, worst_bal, worst_out, dM_max = 0.0, 0.0, 0.0, 0.0
rows = []
for tn in times:
    t = float(tn)
    n = ff.internal(os.path.join(case, tn, "voidfraction"))
    n = np.broadcast_to(n, (N,))
    phi_in = ff.patch(os.path.join(case, tn, "phi"), "inlet").sum()     # outward positive
    phi_out = ff.patch(os.path.join(case, tn, "phi"), "outlet").sum()
    cum_out += dt * (phi_in + phi_out)
    dM = (n * V).sum() - M0
    dM_max = max(dM_max, abs(dM))
    rows.append((t, dM, cum_out, phi_out))
    dwdt = (w(t) - w(t - dt)) / dt
    expect_out = 1.0 * Uin * A + 0.4 * 0.2 * A * dwdt
    worst_out = max(worst_out, abs(phi_out - expect_out) / abs(expect_out))
for t, dM, co, po in rows:
    worst_bal = max(worst_bal, abs(dM + co) / dM_max)
for t, dM, co, po in rows[::10] + [rows[-1]]:
    print("t=%-5g  change of sum(nV) %+.6e  -integral of net outflow %+.6e  phi_out %.6e" % (t, dM, -co, po))
print("largest |change of sum(nV)| = %.3e m3" % dM_max)
print("discrete balance: worst |dM + int(outflow)| / max|dM| = %.3e (limit 1e-9)" % worst_bal)
print("analytic outflow phi_out = 1e-3 + 8e-4 dw/dt: worst rel. error %.3e (limit 1e-6)" % worst_out)
ok = worst_bal <= 1e-9 and worst_out <= 1e-6
sys.exit(0 if ok else 1)
PYEOF
echo "PASS: sum of n V changes exactly as the boundary fluxes say (eq. 1)"
