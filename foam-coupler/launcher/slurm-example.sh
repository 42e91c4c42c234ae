#!/bin/bash
# A coupled run across nodes under Slurm (docs/idem-run.md, "Transport mpi"): both programs in
# one MPMD job, 48 DEM + 16 CFD ranks on 2 nodes; mpirun takes the allocation by itself. Submit it
# again after each time limit: it resumes from the newest complete checkpoint.
#SBATCH --job-name=idem-suffusion
#SBATCH --nodes=2
#SBATCH --ntasks=64
#SBATCH --time=24:00:00
set -euo pipefail
CASE="${CASE:-$SLURM_SUBMIT_DIR/suffusion-paper}"   # on a file system every node sees
NP_DEM="${NP_DEM:-48}"; NP_CFD="${NP_CFD:-16}"
RESUME=""
if ls "$CASE/checkpoints" 2>/dev/null | grep -q '^ckpt\.'; then RESUME=--resume; fi
exec idem-run -q -t mpi -n "$NP_DEM" -m "$NP_CFD" --checkpoint-every 0.05 $RESUME "$CASE"
