#!/bin/bash
# docs/tutorials/reproduce-the-paper.md: the paper's study on a Slurm cluster, one MPI rank per
# node and one worker thread per core. Submit from the checkout:  sbatch docs/examples/slurm-study.sh
# Outside Slurm it runs on this machine (one rank): MOSHAPE=build/release/cli/moshape \
#   bash docs/examples/slurm-study.sh studies/specs/smoke.yaml runs/smoke
# [tutorial:slurm]
#SBATCH --job-name=moshape-paper
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=01:00:00
#SBATCH --output=moshape-paper-%j.log
set -euo pipefail
spec=${1:-studies/specs/paper.yaml}
out=${2:-runs/paper}
moshape=${MOSHAPE:-moshape}
# module load openmpi   # if your cluster provides MPI as a module
# Rank 0 hands out trials; every rank runs --jobs of them at once. A killed job resumes where it
# stopped when submitted again with the same --out.
mpirun -np "${SLURM_NTASKS:-1}" "$moshape" study "$spec" --out "$out" \
    --jobs "${SLURM_CPUS_PER_TASK:-2}"
"$moshape" report "$out"
# [tutorial:slurm]
