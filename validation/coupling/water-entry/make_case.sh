#!/bin/bash
# make_case.sh DIR AR SEED: the paper's single-polyhedron settling validation (Fig. 7, Table 1)
# as an idem-run case in DIR: one convex polyhedron of the paper's family ("random corners 25
# aspectratio AR"), equivalent diameter 0.03 m, 1155 kg/m^3, released at rest near the top of a
# closed water column 0.08 x 0.08 x 0.26 m (10 mm cells), two-way coupled: semi-implicit
# Huilin-Gidaspow drag on the projected area A', divided void fraction (the particle spans
# about 14 cells), pressure-gradient force and buoyancy. Needs LIGGGHTS_IDEM (to size the
# particle: the bounding/equivalent radius ratio of the template is read from a dry run).
set -euo pipefail
DIR="$1"; AR="$2"; SEED="$3"
SRC="$(cd "$(dirname "$0")/../../.." && pwd)"
mkdir -p "$DIR/dem"
cp -r "$SRC/cases/settling-sphere/cfd" "$DIR/cfd"
rm -rf "$DIR/cfd/constant/polyMesh" "$DIR/cfd/postProcessing"
cat > "$DIR/cfd/system/blockMeshDict" <<'TXT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
// closed water column 80 x 80 x 260 mm, 10 mm cells
scale 0.001;
vertices ( (0 0 0) (80 0 0) (80 80 0) (0 80 0) (0 0 260) (80 0 260) (80 80 260) (0 80 260) );
blocks ( hex (0 1 2 3 4 5 6 7) (8 8 26) simpleGrading (1 1 1) );
edges ();
boundary ( walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); } );
mergePatchPairs ();
TXT
sed -i 's/endTime 0.3;/endTime 0.8;/; s/writeInterval 100;/writeInterval 400;/' "$DIR/cfd/system/controlDict"
cat > "$DIR/cfd/constant/couplingProperties" <<'TXT'
FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
type iDEM;
iDEMCoeffs
{
    implicit          yes;
    voidFractionModel { type divided; minimum 0.1; dividedCoeffs { samples 64; } }
    dragModel         { type HuilinGidaspow; }
    area              projected;
    shapes            "shapes.idem";
    pressureGradientForce yes;
    buoyancy          yes;
    g                 (0 0 -9.81);
    stallTimeout      20;
    attachTimeout     60;
}
TXT
common() {
cat <<TXT
atom_style    sphere
atom_modify   map array sort 0 0
boundary      f f f
newton        off
communicate   single vel yes
units         si
region        box block 0 0.08 0 0.08 -0.05 0.26 units box
create_box    1 box
create_atoms  1 single 0.04 0.04 0.23 units box
set           atom 1 diameter $1 density 1155
pair_style    none
fix           shapes all polyhedron/shapes type 1 random corners 25 aspectratio $AR seed $SEED
TXT
}
# dry run: the bounding/equivalent radius ratio of this template
common 0.03 > "$DIR/dem/in.dry"
echo "run 0" >> "$DIR/dem/in.dry"
(cd "$DIR/dem" && "$LIGGGHTS_IDEM" -in in.dry -log none > log.dry 2>&1)
RATIO="$(grep -o 'bounding/equivalent radius [0-9.]*' "$DIR/dem/log.dry" | awk '{print $3}')"
[ -n "$RATIO" ] || { echo "make_case: no bounding/equivalent ratio in $DIR/dem/log.dry"; exit 1; }
BOUND="$(awk -v r="$RATIO" 'BEGIN { printf "%.12g", 0.03 * r }')"
{
common "$BOUND"
cat <<'TXT'
fix           integr all nve/polyhedron
fix           gravi all gravity 9.81 vector 0 0 -1
# 1e-3 s CFD step / 1e-4 s DEM step
timestep      1e-4
fix           couple all couple/foam segment ${segment} every 10 implicit yes timeout 20 shapes ../cfd/shapes.idem
thermo_style  custom step time
thermo        1000
dump          d all custom 10 entry.dump id z vz f_couple[1] f_couple[2] f_couple[3] f_couple[4] f_couple[5] f_couple[6] f_couple[7]
dump_modify   d format "%d %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g"
run           8000
TXT
} > "$DIR/dem/in.liggghts"
echo "$RATIO" > "$DIR/ratio"
