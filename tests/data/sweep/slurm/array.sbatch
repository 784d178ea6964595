#!/bin/bash
# grove sweep sweep_tiny: 5 points not done yet, in 2 array tasks of up to 3 (written by grove @VERSION@)
#SBATCH --job-name=grove-sweep_tiny
#SBATCH --array=0-1%2
#SBATCH --time=0:30:00
#SBATCH --cpus-per-task=2
#SBATCH --partition=short
#SBATCH --output=@SWEEP@/logs/slurm-%A_%a.out
# Task K runs the points of line K of slurm/blocks.txt one after another, each as
#   grove run SWEEP/.inputs/ID.yaml --out SWEEP/ID
# under the point's claim, as 'grove sweep' does on one machine: a point done meanwhile is
# skipped, one that a killed task left unfinished is redone.
export LP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-2}
exec '@GROVE@' sweep '@SCENARIO@' --out '@SWEEP@' --array-task "$SLURM_ARRAY_TASK_ID" -j 1
