#!/bin/bash
# STL hopper discharge, spheres and polyhedra (validation/mesh-walls/README.md). About 1 min for
# the spheres, 10-15 min for the polyhedra on the shared 2-core machine.
#   [RANKS=2] bash validation/mesh-walls/hopper/run.sh [EXE]
# RANKS=N > 1: each fill and discharge under mpirun -np N, into results/hopper_Nranks.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
exe="${1:-$root/build/liggghts-plugins/styles/liggghts-idem}"
work="$(mktemp -d /tmp/mesh-hopper.XXXX)"
ranks="${RANKS:-1}"
mpi=(); [ "$ranks" -gt 1 ] && mpi=(mpirun --allow-run-as-root --oversubscribe -np "$ranks")
cd "$work"
cp "$here"/*.styles .
/usr/bin/python3 "$here/make_hopper_stl.py" hopper.stl 0.012 0.04 60 0.16 48
for kind in sphere polyhedron; do
  "${mpi[@]}" "$exe" -in "$here/in.hopper" -var KIND $kind -var NP 400 -var L 0.004 -var STL hopper.stl -var OUT $kind \
    -log none > $kind.out 2>&1 || { tail -5 $kind.out; exit 1; }
done
/usr/bin/python3 "$here/discharge.py" "$work" 0.024 0.004 "$ranks"
