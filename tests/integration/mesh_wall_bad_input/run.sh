#!/usr/bin/env bash
# Bad mesh-wall input stops with an error naming what is wrong (and nothing hangs or crashes):
# a meshes ID that is no fix, one that is not a fix mesh/surface, fewer IDs than n_meshes,
# keywords that do not apply to meshes, a non-manifold mesh (an edge of three triangles), a
# degenerate triangle, a grain larger than the mesh neighbour lists cover. 1 rank, about 20 s.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 "$here/../mesh_wall_incline/make_stl.py" good.stl -0.05 0.05 -0.05 0.05 2 2 0
facet() { printf 'facet normal 0 0 1\n outer loop\n  vertex %s\n  vertex %s\n  vertex %s\n endloop\nendfacet\n' "$1" "$2" "$3"; }
{ echo "solid fin"; facet "0 0 0" "0.04 0 0" "0 0.04 0"; facet "0 0 0" "0.04 0 0" "0 -0.04 0"
  facet "0 0 0" "0.04 0 0" "0.02 0 0.04"; echo "endsolid fin"; } > nonmanifold.stl
{ echo "solid sliver"; facet "0 0 0" "0.04 0 0" "0.02 0 0"; facet "0 0 0" "0.04 0 0" "0 0.04 0"; echo "endsolid sliver"; } > degenerate.stl
fails=0
expect() {  # name stl "wall args" regex
  timeout 60 mpirun --allow-run-as-root --oversubscribe -np 1 "$exe" -in "$here/in.bad" -var STL "$2" -var WALLARGS "$3" -log none -echo none > "$1.out" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -Eq "$4" "$1.out"; then
    echo "ok   $1: $(grep -Eo "ERROR.*" "$1.out" | head -1 | cut -c1-200)"
  else
    echo "FAIL $1 (exit $rc): expected an error matching /$4/"; grep -E "ERROR|rror" "$1.out" | head -3; fails=$((fails + 1))
  fi
}
expect no_fix good.stl "mesh n_meshes 1 meshes nosuch" "wall/hertz/mindlin: mesh: no fix with ID 'nosuch'"
expect not_mesh good.stl "mesh n_meshes 1 meshes grav" "fix 'grav' is a fix gravity, not a fix mesh/surface"
expect few_ids good.stl "mesh n_meshes 2 meshes mesh" "meshes lists fewer IDs than n_meshes = 2"
expect no_n good.stl "mesh meshes mesh" "expected 'mesh n_meshes N meshes"
expect material good.stl "mesh n_meshes 1 meshes mesh material 1" "keyword material does not apply to a mesh wall"
expect velocity good.stl "mesh n_meshes 1 meshes mesh velocity 0 0 1" "keyword velocity does not apply to a mesh wall"
expect nonmanifold nonmanifold.stl "mesh n_meshes 1 meshes mesh" "non-manifold|too many neigh|[Bb]ad mesh"
expect degenerate degenerate.stl "mesh n_meshes 1 meshes mesh" "degenerate|[Bb]ad mesh|angle"
# no granular pair style: the neighbour cutoff does not cover the grain
sed -e 's/^pair_style .*$/pair_style none/' -e 's/^pair_coeff .*$//' -e 's/^atom_modify .*$/atom_modify map array sort 0 0/' "$here/in.bad" > in.nopair
timeout 60 mpirun --allow-run-as-root --oversubscribe -np 1 "$exe" -in in.nopair -var STL good.stl -var WALLARGS "mesh n_meshes 1 meshes mesh" -log none -echo none > too_big.out 2>&1
if grep -q "is larger than the mesh neighbour lists allow" too_big.out; then
  echo "ok   too_big: $(grep -Eo "ERROR.*" too_big.out | head -1 | cut -c1-200)"
else
  echo "FAIL too_big: expected the neighbour-list size error"; grep -E "ERROR" too_big.out | head -3; fails=$((fails + 1))
fi
echo "mesh_wall_bad_input: $fails failed"
exit $((fails > 0))
