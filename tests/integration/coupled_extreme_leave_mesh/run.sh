#!/bin/bash
# Extreme: particles leaving the fluid mesh. The DEM box reaches 0.3 m below the water column
# (the CFD mesh is z in [0, 60] mm). Sphere 1 (steel, 7800 kg/m3) starts at z = 3 mm moving down at 0.5 m/s, so it
# leaves the mesh through its bottom after about 0.01 s; sphere 2 settles inside the column.
# Expected: both programs run to the end (exit 0, no crash); idemFoam warns that particles lie
# outside the fluid mesh; coupling.csv counts 1 inside + 1 outside once sphere 1 is below z = 0
# (and 0 outside before); the fluid force on sphere 1 is exactly 0 from then on and it falls
# freely (dv/dt = -g to 1e-6); sphere 2 keeps its fluid force; the momentum balance holds.
source "$(dirname "$0")/../coupled_fault_lib/common.sh"
fault_case leave_mesh 0.1
D="$CASE/dem/in.liggghts"
sed -i 's/^region *box block .*/region        box block 0 0.01 0 0.01 -0.3 0.06 units box/' "$D"
sed -i 's/^create_atoms .*/create_atoms  1 single 0.005 0.005 0.003 units box\ncreate_atoms  1 single 0.005 0.005 0.04 units box/' "$D"
sed -i 's/^set *atom 1 diameter .*/set           type 1 diameter 0.0005 density 1155\nvelocity      all set 0 0 0 units box\nset           atom 1 vz -0.5 density 7800/' "$D"
grep -q -- "-0.3 0.06" "$D" && grep -q "vz -0.5" "$D" || { echo "FAIL: could not edit the DEM input"; exit 1; }
sed -i 's/^variable *vz .*//; s/^variable *z .*//; s/^thermo_style .*/thermo_style  custom step time atoms f_couple[3]/' "$D"
sed -i 's/format "%d %.12g.*/format "%d %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g"\ndump_modify   d sort id/' "$D"
sed -i 's/dump *d all custom 500/dump          d all custom 100/' "$D"
if ! bash "$IDEM_RUN" -q "$CASE" > "$CASE/idem-run.log" 2>&1; then
    bad "the coupled run failed (crash?)"; tail -n 25 "$CASE/idem-run.log"; finish_test "particles leaving the mesh"
fi
ok "both programs ended with exit 0"
expect_message "$CASE/cfd/log.idemFoam" "CFD warning" "1 particles lie outside the fluid mesh at time" "they get no fluid force"
if out="$("$PY" - "$CASE" <<'PYEOF'
import sys, csv
case = sys.argv[1]
g, dt = 9.81, 1e-5
lines = open(case + "/dem/settling.dump").read().split("\n")
snaps, step = {}, None
for i, l in enumerate(lines):
    if l.startswith("ITEM: TIMESTEP"): step = int(lines[i + 1])
    if l.startswith("ITEM: NUMBER OF ATOMS") and lines[i + 1] != "2":
        print("step %s: %s atoms in the DEM run (one was lost)" % (step, lines[i + 1])); sys.exit(1)
    if l.startswith("ITEM: ATOMS"):
        snaps[step] = {int(r.split()[0]): [float(x) for x in r.split()[1:]] for r in lines[i + 1:i + 3]}
ok = True
# sphere 1: first snapshot below z = 0 (column 0 = z, 1 = vz, 2..4 = F)
out_steps = sorted(s for s in snaps if snaps[s][1][0] < 0)
if not out_steps: print("sphere 1 never left the mesh"); sys.exit(1)
s0 = out_steps[0]
# the force is zero from the first exchange after leaving (exchanges every 100 steps)
# (the last snapshot, step 10000, comes after the CFD side's last exchange: no forces then)
late = [s for s in out_steps if s >= s0 + 200 and s < 10000]
nonzero = [s for s in late if any(v != 0.0 for v in snaps[s][1][2:5])]
acc = [(snaps[b][1][1] - snaps[a][1][1]) / ((b - a) * dt) for a, b in zip(late, late[1:])]
worst = max(abs(a + g) / g for a in acc)
print("sphere 1 left the mesh at step %d (z = %.4f m); %d later snapshots, %d with a non-zero fluid force; dv/dt = -g to %.1e"
      % (s0, snaps[s0][1][0], len(late), len(nonzero), worst))
ok &= not nonzero and worst < 1e-6 and len(late) > 10
f2 = [snaps[s][2][4] for s in late]
print("sphere 2 (inside): fluid force z from %.3e to %.3e N (must stay > 0: buoyancy + drag)" % (min(f2), max(f2)))
ok &= min(f2) > 0
rows = list(csv.DictReader(open(case + "/cfd/postProcessing/iDEM/coupling.csv")))
t_out = s0 * dt
before = [r for r in rows if float(r["time"]) < t_out - 0.002]
after = [r for r in rows if float(r["time"]) > t_out + 0.002]
cb = sorted(set((r["particles"], r["outside"]) for r in before))
ca = sorted(set((r["particles"], r["outside"]) for r in after))
print("coupling.csv (inside, outside) before leaving %s, after %s" % (cb, ca))
ok &= cb == [("2", "0")] and ca == [("1", "1")]
worstF = max(abs(float(r["dragZ"]) + float(r["fluidSourceZ"])) / max(abs(float(r["dragZ"])), 1e-30) for r in rows[1:])
print("momentum: max |drag + fluid source|/|drag| = %.1e (tol 1e-9)" % worstF)
ok &= worstF < 1e-9
sys.exit(0 if ok else 1)
PYEOF
)"; then echo "$out" | sed 's/^/ok   /'; else echo "$out" | sed 's/^/     /'; bad "particles outside the mesh not handled as expected"; fi
expect_no_segment
finish_test "particles leaving the fluid mesh are counted, get no force, and nothing crashes"
