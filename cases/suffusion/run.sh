#!/usr/bin/env bash
# The seed paper's suffusion scene, end to end (README.md here): for each shape, stage 1
# (skeleton generation), stage 2 (consolidation under 100 kPa), stage 3 (coupled suffusion with
# idemFoam, through idem-run), then the analysis of all shapes side by side.
#
#   bash cases/suffusion/run.sh [OUTDIR] [NAME VALUE ...]
#
# OUTDIR (default ./output beside this script) gets one folder per shape (cfd/, dem/, results/)
# and analysis/. NAME VALUE pairs override variables of dem/in.suffusion (e.g. TEND 1.0).
# Environment: SHAPES ("sphere polyhedron"; tokens sphere, polyhedron (aspect ratio AR, folder
# polyhedron) and polyhedron:X (aspect ratio X, folder poly_arX), e.g. "sphere polyhedron:0.5
# polyhedron:2.0": several aspect ratios in one run), SCALE (mini | medium | paper; mini is
# tested, medium ran to the end for spheres (7 min) and polyhedra (~1 h) on 2 + 1 ranks (README "Medium"), paper stages 1-2 for spheres), AR (1.0, aspect ratio of the `polyhedron` token), NP (1: DEM MPI ranks), NP_CFD (1: idemFoam ranks,
# cfd/system/decomposeParDict), LIGGGHTS_IDEM, IDEMFOAM,
# IDEM_RUN (executables; default from PATH), SPLIT_POLY (1, the default: polyhedra run stages 1,
# 2, 3 as three processes chained by restart files, like spheres; 0: all stages in the DEM
# process of idem-run), CHECKPOINT (T: stage 3 writes a checkpoint of both sides every T
# simulated seconds into SHAPE/checkpoints, idem-run --checkpoint-every), RESUME (1: resume the
# stage 3 of every shape of an existing OUTDIR from its latest complete checkpoint, e.g. after a
# batch limit or a kill; stages 1-2 and the set-up are not redone; give the same SHAPES, SCALE,
# overrides and CHECKPOINT as the run that is resumed; README "Resuming stage 3"), LAST_STAGE
# (3: all stages; 2: stop after stage 2, i.e. the consolidated skeleton only: no fluid case, no
# stage 3, its post-processing or the analysis of it; each shape prints a SKELETON line and
# OUTDIR/analysis/skeletons.md/.csv/.png summarise the skeletons, skeletons/skeletons.py; README
# "Skeletons of all shapes at medium").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here/output}"; shift || true
if (( $# % 2 )); then echo "suffusion: overrides come as NAME VALUE pairs" >&2; exit 2; fi
mkdir -p "$out"; out="$(cd "$out" && pwd)"
SCALE="${SCALE:-mini}"; SHAPES="${SHAPES:-sphere polyhedron}"; AR="${AR:-1.0}"; NP="${NP:-1}"
exe="${LIGGGHTS_IDEM:-liggghts-idem}"
idemrun="${IDEM_RUN:-$(command -v idem-run || true)}"
[[ -n "$idemrun" && -f "$idemrun" ]] || { echo "suffusion: idem-run not found (set IDEM_RUN)" >&2; exit 2; }
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# ---- scales: variables of dem/in.suffusion, and the top of the fluid column -------------------
# mini: the defaults of in.suffusion (a 30 mm skeleton, fines 0.3 % of the coarse mass, 0.6 s).
case "$SCALE" in
  mini)   vars=(); zhi=0.060; samples=16 ;;
  medium) # the paper's 80 mm skeleton, shortened times. TLAYER 0.32: mini's 0.24 for its 40 mm
          # regions scaled to 54 mm (with 0.15 the sphere plate of layer 4 went to the slow gain on
          # a collision spike 12 mm above the packing and ended at 17 of 39 N). The grain inlet sits
          # 6 mm above the top filter, not 36 mm as the paper's 40 mm above the skeleton: without
          # gravity the fines ride the seepage at its velocity, so the gap only delays them, and
          # the whole skeleton was integrated for nothing meanwhile. 30 mm less = 1.5 s sooner
          # at 0.02 m/s. The paper's 5 % of fines enter within 1 s (TIN 1.0, 6x the paper's
          # rate) and the stage ends 0.5 s after the inlet closes (TEND 1.7: all but ~3 % of the
          # fines have reached the filter by then; 11 % of the spheres' were still in flight at
          # 1.5 s): the fines in the skeleton are what the polyhedral DEM pays for, and with
          # TIN 2.0 / TEND 2.5 one polyhedral shape took 107 min, not about an hour (README "Medium")
          vars=(NCOARSE 1500 NLAYERS 4 HLAYER 0.054 TLAYER 0.32 TCONS 0.1
                FREEZE 0 DT3 1.0e-5 CFDEVERY 20 EFINE 2.5e6 FINEFRAC 0.05
                TSEAL 0.2 TIN 1.0 TEND 1.7 INLETGAP 0.006 INLETH 0.008); zhi=0.144; samples=64 ;;
  paper)  # the paper's scene (Table 3 materials, DEM 4e-7 s, CFD 2e-4 s, 12 s; stages 1-2 run); the
          # stages 1-2 of medium (the same grains, regions and servo times; 25x the steps)
          vars=(NCOARSE 1500 NLAYERS 4 HLAYER 0.054 TLAYER 0.32 TCONS 0.1 DT 4.0e-7
                FREEZE 0 DT3 4.0e-7 CFDEVERY 500 EFINE 1.0e8 FINEFRAC 0.05
                TSEAL 1.0 TIN 6.0 TEND 12.0 INLETGAP 0.036 INLETH 0.008 CHUNK 5000 NPRINT 5000); zhi=0.144; samples=64 ;;
  *) echo "suffusion: SCALE must be mini, medium or paper (got '$SCALE')" >&2; exit 2 ;;
esac
vars+=("$@")
# the value of a variable for this scale (last override wins), else in.suffusion's default
value() {
  local v="" i
  for ((i = 0; i < ${#vars[@]}; i += 2)); do [[ "${vars[i]}" == "$1" ]] && v="${vars[i+1]}"; done
  [[ -n "$v" ]] || v="$(awk -v n="$1" '$1 == "variable" && $2 == n && $3 == "index" {print $4; exit}' "$here/dem/in.suffusion")"
  echo "$v"
}
TEND="$(value TEND)"; DT3="$(value DT3)"; CFDEVERY="$(value CFDEVERY)"; USEEP="$(value USEEP)"
IMPLICIT="$(value IMPLICIT)"
cfddt="$(awk -v a="$DT3" -v b="$CFDEVERY" 'BEGIN {printf "%.10g", a * b}')"
nz="$(awk -v z="$zhi" 'BEGIN {printf "%d", (z + 0.024) / 0.012 + 0.5}')"

launch=()
[[ "$NP" == 1 ]] || launch=(mpirun --allow-run-as-root --oversubscribe -np "$NP")
stage_time() {  # stage_time TIMINGFILE N: wall seconds of stage N
  awk -v n="$2" '$1 == "stage" n "_start" {s = $2} $1 == "stage" n "_end" {e = $2}
                 END {if (s && e) printf "%.0f", e - s; else printf "?"}' "$1"
}

# SHAPES tokens -> folder names (checked before anything runs): sphere, polyhedron (aspect ratio
# AR), polyhedron:X (aspect ratio X, folder poly_arX)
dirs=()
for tok in $SHAPES; do
  case "$tok" in
    sphere|polyhedron) dirs+=("$tok") ;;
    polyhedron:*) x="${tok#polyhedron:}"
      [[ "$x" =~ ^[0-9]*\.?[0-9]+$ ]] && awk -v a="$x" 'BEGIN {exit !(a > 0)}' \
        || { echo "suffusion: polyhedron:X needs a positive aspect ratio X (got '$tok')" >&2; exit 2; }
      dirs+=("poly_ar$x") ;;
    *) echo "suffusion: shape must be sphere, polyhedron or polyhedron:AR (got '$tok')" >&2; exit 2 ;;
  esac
done
[[ ${#dirs[@]} -gt 0 ]] || { echo "suffusion: SHAPES is empty" >&2; exit 2; }
[[ "$(printf '%s\n' "${dirs[@]}" | sort | uniq -d)" == "" ]] || { echo "suffusion: a shape appears twice in SHAPES ('$SHAPES')" >&2; exit 2; }

LAST_STAGE="${LAST_STAGE:-3}"
[[ "$LAST_STAGE" == 2 || "$LAST_STAGE" == 3 ]] || { echo "suffusion: LAST_STAGE must be 2 (stop after the consolidation) or 3 (all stages, the default) (got '$LAST_STAGE')" >&2; exit 2; }
if [[ "$LAST_STAGE" == 2 ]]; then
  [[ "${SPLIT_POLY:-1}" == 1 ]] || { echo "suffusion: LAST_STAGE=2 needs SPLIT_POLY=1 (stages 1 and 2 in processes of their own)" >&2; exit 2; }
  [[ "${RESUME:-0}" == 0 ]] || { echo "suffusion: LAST_STAGE=2 and RESUME=1 do not go together (RESUME continues stage 3)" >&2; exit 2; }
fi
RESUME="${RESUME:-0}"; ckpt=()
[[ "$RESUME" == 0 || "$RESUME" == 1 ]] || { echo "suffusion: RESUME must be 0 or 1 (got '$RESUME')" >&2; exit 2; }
[[ -z "${CHECKPOINT:-}" ]] || ckpt=(-c "$CHECKPOINT")
if [[ "$RESUME" == 1 ]]; then
  ckpt+=(--resume)
  for n in "${dirs[@]}"; do
    [[ -d "$out/$n/checkpoints" ]] || { echo "suffusion: RESUME=1 but $out/$n has no checkpoints (run stage 3 with CHECKPOINT=T)" >&2; exit 2; }
  done
  [[ "${SPLIT_POLY:-1}" == 1 ]] || { echo "suffusion: RESUME=1 needs SPLIT_POLY=1 (stage 3 in its own process)" >&2; exit 2; }
fi

# the run's stamp for the reports (analysis/shapes.md): when, what, where, with which programs
t_run=$(date +%s)
stamp_to="$out/run_info.txt"
[[ "$RESUME" == 0 ]] || { stamp_to="$out/run_info.resumed.txt"; echo "resumed: see run_info.resumed.txt" >> "$out/run_info.txt"; }
{
  echo "date (UTC): $(date -u '+%Y-%m-%d %H:%M:%S')"
  echo "command: $( [[ "$LAST_STAGE" == 3 ]] || echo "LAST_STAGE=$LAST_STAGE ")SHAPES=\"$SHAPES\" SCALE=$SCALE AR=$AR NP=$NP NP_CFD=${NP_CFD:-1} bash cases/suffusion/run.sh $out $*"
  echo "repository: $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo '?')$( [[ -n "$(git --no-optional-locks -C "$here" status --porcelain -- . 2>/dev/null)" ]] && echo ' (cases/suffusion with local changes)')"
  echo "liggghts-idem: $(command -v "$exe" || echo "$exe")"
  echo "idem-run: $idemrun"
  echo "idemFoam: ${IDEMFOAM:-$(command -v idemFoam || echo '?')}"
  echo "machine: $(uname -a); nproc $(nproc)"
  echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
  [[ "$RESUME" == 0 ]] || echo "RESUME=1 CHECKPOINT=${CHECKPOINT:-}: stage 3 resumed from its latest checkpoint"
} > "$stamp_to"

for tok in $SHAPES; do
  # shape: the DEM's SHAPE (sphere | polyhedron), ar: its aspect ratio, name: its folder
  case "$tok" in
    polyhedron:*) shape=polyhedron; ar="${tok#polyhedron:}"; name="poly_ar$ar" ;;
    *) shape="$tok"; ar="$AR"; name="$tok" ;;
  esac
  d="$out/$name"; split=0; [[ "$shape" == sphere || "${SPLIT_POLY:-1}" == 1 ]] && split=1
  start=$(date +%s)
  if [[ "$RESUME" == 0 ]]; then
    rm -rf "$d"; mkdir -p "$d/dem" "$d/results"
  fi
  if [[ "$RESUME" == 0 && "$LAST_STAGE" == 3 ]]; then
    cp -r "$here/cfd" "$d/cfd"
    # fluid column and times of this scale
    cat > "$d/cfd/system/meshDims" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object meshDims; }
zlo -0.024; zhi $zhi; nz $nz;
EOF
    (cd "$d/cfd" && foamDictionary -entry endTime -set "$TEND" system/controlDict > /dev/null &&
       foamDictionary -entry deltaT -set "$cfddt" system/controlDict > /dev/null &&
       foamDictionary -entry writeInterval -set "$(awk -v t="$TEND" 'BEGIN {print t / 4}')" system/controlDict > /dev/null &&
       foamDictionary -entry iDEMCoeffs/voidFractionModel/dividedCoeffs/samples -set "$samples" constant/couplingProperties > /dev/null &&
       foamDictionary -entry iDEMCoeffs/implicit -set "$IMPLICIT" constant/couplingProperties > /dev/null &&
       foamDictionary -entry coeffs/n -set "(${NP_CFD:-1} 1 1)" system/decomposeParDict > /dev/null &&
       sed -i "s/(0 0 -0.02)/(0 0 -$USEEP)/g" 0/U)
    if [[ "$shape" == polyhedron ]]; then
      (cd "$d/cfd" && foamDictionary -entry iDEMCoeffs/area -set projected constant/couplingProperties > /dev/null)
    fi
  fi
  plate_stl=none
  if [[ "$RESUME" == 0 ]] && awk -v b="$(value BARS)" 'BEGIN {exit !(b > 0)}'; then
    plate_stl="$d/dem/filter_plate.stl"
    /usr/bin/python3 "$here/dem/filter_plate_stl.py" "$(value OPENING)" "$(value BARS)" 0.0255 "$plate_stl" \
      || { echo "suffusion: could not write the filter plate's mesh $plate_stl" >&2; exit 2; }
  fi
  if [[ "$RESUME" == 0 ]]; then
    # the DEM input that idem-run starts: this run's variables, then the scene
    {
      echo "# written by cases/suffusion/run.sh (SCALE=$SCALE SHAPE=$shape AR=$ar)"
      echo "variable SHAPE index $shape"
      echo "variable AR index $ar"
      echo "variable CASE index $here/dem"
      echo "variable OUT index $d/results"
      # each variable once, its last value: LIGGGHTS keeps the first definition of an `index`
      # variable, so a command-line override of a variable the scale sets (e.g. TEND with
      # SCALE=medium) would otherwise reach only run.sh's own value() (the CFD endTime), not the DEM
      for ((i = 0; i < ${#vars[@]}; i += 2)); do
        for ((j = i + 2; j < ${#vars[@]}; j += 2)); do [[ "${vars[j]}" == "${vars[i]}" ]] && continue 2; done
        echo "variable ${vars[i]} index ${vars[i+1]}"
      done
      # stage 3 restarts from stage 2's files (restart files carry the polyhedra's orientations
      # and the contact histories); SPLIT_POLY=0 runs the polyhedra's stages in one process
      # the filters' plate as an STL mesh (BARS > 0; used when PLATEMESH is 1, dem/filter_plates.lmp),
      # over the column (radius 25 mm) and inside the DEM domain (+-26 mm)
      [[ "$plate_stl" == none ]] || echo "variable PLATESTL index $plate_stl"
      if [[ "$split" == 1 ]]; then echo "variable FROM index 3"; else echo "variable FROM index 1"; fi
      echo "variable TO index 3"
      echo "include $here/dem/in.suffusion"
    } > "$d/dem/in.liggghts"
    if [[ "$split" == 1 ]]; then
      for s in 1 2; do
        (cd "$d/dem" && "${launch[@]}" "$exe" -in in.liggghts -var FROM $s -var TO $s \
           -log "$d/dem/log.stage$s" > "$d/dem/screen.stage$s" 2>&1) \
          || { tail -20 "$d/dem/screen.stage$s"; echo "suffusion: stage $s failed for $shape (log: $d/dem/screen.stage$s)" >&2; exit 1; }
        grep -E "^(STAGE$s|WARNING: suffusion stage $s)" "$d/dem/screen.stage$s" | sed "s/^STAGE$s $shape:/STAGE$s $name:/"
      done
    fi
  else
    [[ -f "$d/idem-run.txt" ]] && mv "$d/idem-run.txt" "$d/idem-run.before-resume.txt"
  fi
  if [[ "$LAST_STAGE" == 2 ]]; then
    t="$d/results/timing.txt"
    echo "SKELETON $name: stages 1-2 only (LAST_STAGE=2) wall_time=$(( $(date +%s) - start )) s (stage 1 $(stage_time "$t" 1) s, stage 2 $(stage_time "$t" 2) s)"
    continue
  fi
  bash "$idemrun" -q -n "$NP" -m "${NP_CFD:-1}" "${ckpt[@]}" "$d" > "$d/idem-run.txt" 2>&1 \
    || { tail -40 "$d/idem-run.txt"; echo "suffusion: coupled stage failed for $shape (logs: $d/dem/log.liggghts, $d/cfd/log.idemFoam)" >&2; exit 1; }
  [[ "$split" == 1 ]] || grep -a -E "^(STAGE[12]|WARNING: suffusion stage [12])" "$d/dem/log.liggghts"
  # cell centres and volumes for the analysis of the fluid solution (Figs. 21-23)
  (cd "$d/cfd" && postProcess -func writeCellCentres -time 0 > log.cellFields 2>&1 &&
     postProcess -func writeCellVolumes -time 0 >> log.cellFields 2>&1) \
    || echo "suffusion: could not write the cell centres/volumes of $d/cfd (see log.cellFields); the analysis skips the permeability" >&2
  summary="$(grep -a '^SUMMARY' "$d/dem/log.liggghts" || true)"
  [[ -n "$summary" ]] || { echo "suffusion: no SUMMARY line in $d/dem/log.liggghts" >&2; exit 1; }
  t="$d/results/timing.txt"
  # poly_arX: the DEM prints its SHAPE (polyhedron); the line names the folder and the aspect ratio
  [[ "$name" == "$shape" ]] || summary="${summary/#SUMMARY $shape:/SUMMARY $name (polyhedron AR $ar):}"
  echo "$summary wall_time=$(( $(date +%s) - start )) s (stage 1 $(stage_time "$t" 1) s, stage 2 $(stage_time "$t" 2) s, stage 3 $(stage_time "$t" 3) s)"
done
echo "load average at the end of the runs: $(cut -d' ' -f1-3 /proc/loadavg); wall time of the runs: $(( $(date +%s) - t_run )) s" >> "$out/run_info.txt"
if [[ "$LAST_STAGE" == 2 ]]; then  # the skeletons only (skeletons/skeletons.py)
  /usr/bin/python3 "$here/skeletons/skeletons.py" "$out" --out "$out/analysis" \
    || echo "suffusion: the skeleton summary failed (cases/suffusion/skeletons/skeletons.py $out)" >&2
  exit 0
fi
/usr/bin/python3 "$here/analysis/suffusion_analysis.py" "$out" --shapes "${dirs[@]}"
# where the time went, and the paper scale's cost estimated from it (analysis/cost.md)
/usr/bin/python3 "$here/analysis/cost.py" "$out" --quiet --shapes "${dirs[@]}" \
  || echo "suffusion: the cost report failed (cases/suffusion/analysis/cost.py $out)" >&2
