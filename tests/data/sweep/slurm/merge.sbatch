#!/bin/bash
# grove sweep sweep_tiny: summary.csv of every point, once the array has ended
#SBATCH --job-name=grove-sweep_tiny-merge
#SBATCH --time=0:10:00
#SBATCH --cpus-per-task=1
#SBATCH --partition=short
#SBATCH --output=@SWEEP@/logs/slurm-merge-%j.out
exec '@GROVE@' sweep '@SCENARIO@' --out '@SWEEP@' --merge
