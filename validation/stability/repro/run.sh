#!/bin/bash
# Reproducer of finding 1 (README; fixed in commit 2d45128): ONE elastic collision of two
# polyhedra (e = 1, mu = 0, no gravity, no spin, nearly head-on at 1 m/s, 25-corner grains,
# E = 10 MPa) must keep its kinetic energy, the same at 0.01 and 0.05 T_R. Before the fix,
# detection fast changed it by -12.3 % (AR 0.2) and +2.7 % (AR 1); after it, -0.84 % and +0.07 %.
# Prints the kinetic energy (c_ke + f_shapes[1]) before and after, detection fast and exact, AR 0.2 and 1.
# Usage: bash validation/stability/repro/run.sh   (about 5 s; writes into a temporary directory)
# POINT=depth_weighted bash ... : the same with `contact_point depth_weighted` (default section).
here="$(cd "$(dirname "$0")" && pwd)"; w="$(mktemp -d)"; trap 'rm -rf "$w"' EXIT
cp "$here"/pair.scene "$here"/pair1.scene "$w"/; cd "$w"
# collide TAG AR SCENE BOX SKIN NRUN_0.01 NRUN_0.05: the collision at 0.01 and 0.05 T_R, both methods
collide() {
  local tag=$1 ar=$2 scene=$3 box=$4 skin=$5 n1=$6 n5=$7 det frac dt n half
  half="$(awk -v b="$box" 'BEGIN { printf "%.12g", b / 2 }')"
  for det in fast exact; do
    for frac in 0.01 0.05; do
      if [ "$frac" = 0.01 ]; then dt=8.909821084207632e-07; n=$n1; else dt=4.454910542103816e-06; n=$n5; fi
      liggghts-idem -in "$here/../in/in.box" -log none \
        -var SHAPE1 "random corners 25 aspectratio $ar seed 10007" -var SHAPE2 "random corners 25 aspectratio $ar seed 10007" \
        -var E 1e7 -var DT $dt -var NRUN $n -var NOUT $n -var BX $box -var BY $box -var BZ $box -var ZLO -$half \
        -var ZFLOOR 0 -var M $half -var SKIN $skin -var SCENE $scene -var OUT ${tag}_${det}_$frac -var DET $det \
        -var OSEED 15485863 -var POINT "${POINT:-section}" > ${tag}_${det}_$frac.log 2>&1
      awk -v t="$det $frac T_R" '$1 ~ /^[0-9]+$/ && NF == 4 { e = $3 + $4; if (!s) s = e; l = e } END { printf "%-18s E_start %.6e J  E_end %.6e J  change %+.3f %%\n", t, s, l, 100 * (l / s - 1) }' ${tag}_${det}_$frac.log
    done
  done
}
echo "AR 0.2:"
collide p 0.2 pair.scene 0.0258276 0.00043045999999999997 9663 1933
echo "AR 1.0:"
collide q 1 pair1.scene 0.015552 0.0002592 5819 1164
