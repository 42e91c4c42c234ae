#!/bin/bash
# A 1-D channel (L = 1 m, 50 cells) through a fixed bed of uniform void fraction n = 0.5 with a
# uniform exchange coefficient Ksl, interstitial inlet velocity U = 0.1 m/s, outlet p = 0.
#
# idemFoam's eq. 2, steady, uniform U (so ddt, convection and viscous terms vanish):
#     0 = - n dp/dx + (Ksl (Us - U) + fExplicit)/rho        (p kinematic, p/rho)
#  => dp/dx = (Ksl (Us - U) + fExplicit) / (n rho)
#           = - Ksl U_sup / (n^2 rho)   for Us = 0, fExplicit = 0, with U_sup = n U,
#  i.e. the physical pressure gradient dP/dx = rho dp/dx = - Ksl U / n.
# Case 1: Ksl = 1000 kg/m3/s, rho = 1000          -> dp/dx = -0.2  m/s2
# Case 2: + Us = 0.04 m/s, fExplicit = -50 N/m3   -> dp/dx = (1000 (0.04 - 0.1) - 50)/(0.5 1000) = -0.22
# Checks (each within 1 %): the least-squares slope of p over the cell centres; the interstitial
# U = 0.1 everywhere; the superficial outlet flux n U A = 5e-4 m3/s.
source "$(dirname "$0")/../idemfoam_lib/common.sh"
source "$IDEM_TEST_LIB/channel.sh"

fail=0
run_case() {   # name Ksl Us_x fExplicit_x
    local c="$SCRATCH/$1"
    make_channel "$c" 50
    scalar_field "$c/0/voidfraction" voidfraction "[0 0 0 0 0 0 0]" "uniform 0.5"
    scalar_field "$c/0/Ksl" Ksl "[1 -3 -1 0 0 0 0]" "uniform $2"
    [ "$3" = 0 ] || vector_field "$c/0/Us" Us "[0 1 -1 0 0 0 0]" "uniform ($3 0 0)"
    [ "$4" = 0 ] || vector_field "$c/0/fExplicit" fExplicit "[1 -2 -2 0 0 0 0]" "uniform ($4 0 0)"
    run_foam "$c" blockMesh
    run_foam "$c" "$IDEMFOAM"
    "$PY" - "$c" "$2" "$3" "$4" <<'PYEOF' || fail=1
import sys, os
import numpy as np
sys.path.insert(0, os.environ["IDEM_TEST_LIB"])
import foamfields as ff
case, Ksl, Us, fE = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
n, rho, Uin, L, N, A = 0.5, 1000.0, 0.1, 1.0, 50, 0.01
x = (np.arange(N) + 0.5) * L / N
t = os.path.join(case, "0.5")
p = ff.internal(os.path.join(t, "p"))
U = ff.internal(os.path.join(t, "U"))
phi_out = ff.patch(os.path.join(t, "phi"), "outlet").sum()
expected = (Ksl * (Us - Uin) + fE) / (n * rho)
slope = np.polyfit(x, p, 1)[0]
checks = [
    ("dp/dx [m/s2]", slope, expected),
    ("p(x=0.01) [m2/s2]", p[0], -expected * (L - x[0])),
    ("min U_x [m/s]", U[:, 0].min(), Uin),
    ("max U_x [m/s]", U[:, 0].max(), Uin),
    ("outlet flux [m3/s]", phi_out, n * Uin * A),
]
ok = True
for name, got, want in checks:
    rel = abs(got - want) / abs(want)
    good = rel <= 0.01
    ok &= good
    print("%-4s %-26s idemFoam %.10g  analytic %.10g  rel.err %.2e"
          % ("ok" if good else "FAIL", os.path.basename(case) + " " + name, got, want, rel))
sys.exit(0 if ok else 1)
PYEOF
}
run_case ksl_only 1000 0 0
run_case ksl_us_fexplicit 1000 0.04 -50
[ "$fail" = 0 ] || { echo "FAIL: pressure gradient does not balance the drag"; exit 1; }
echo "PASS: the pressure gradient balances the drag (dp/dx = (Ksl (Us - U) + fExplicit)/(n rho))"
