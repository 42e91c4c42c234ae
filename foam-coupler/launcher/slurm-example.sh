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
# idem-run passes --oversubscribe to mpirun (for one machine without an allocation), so inside an
# allocation too small for both programs mpirun would not refuse: it would wrap the ranks over
# the allocated slots again. Refuse here instead.
if [ -n "${SLURM_NTASKS:-}" ] && [ $((NP_DEM + NP_CFD)) -gt "$SLURM_NTASKS" ]; then
    echo "slurm-example.sh: NP_DEM + NP_CFD = $NP_DEM + $NP_CFD ranks, but the allocation has $SLURM_NTASKS tasks (sbatch --ntasks)" >&2
    exit 2
fi
# the first job starts the run, every later one resumes from the newest complete checkpoint
exec idem-run -q -t mpi -n "$NP_DEM" -m "$NP_CFD" --checkpoint-every 0.05 --resume-or-start "$CASE"
