#!/bin/bash
# The realistic 27 m x 27 m aspen stand (../aspen-stand-27m.yaml: 60 L-system aspens, about 1.5 x 10^6
# patches) on a Slurm cluster: 4 sylva processes (MPI ranks) on 2 nodes, 16 worker threads each. Every rank
# runs the same command; the work is split over the ranks, rank 0 alone prints and writes the outputs, and an
# error on any rank ends the whole job (README.md beside this file).
#
# Submit from the repository's top folder once scripts/setup has built sylva there with MPI (SYLVA_WITH_MPI,
# on when Debian's libopenmpi-dev is installed):
#
#   sbatch examples/cluster/aspen-stand-27m.sbatch
#
# The tables, plots and run.json go to out/aspen-stand-27m-JOBID/, rank 0's progress and summary to
# aspen-stand-27m-JOBID.log. The #SBATCH lines are read by sbatch only; Slurm options given on the sbatch
# command line override them (sbatch --nodes=4 ... for 8 ranks).

# The job's name in squeue and sacct.
#SBATCH --job-name=aspen-stand-27m
# Two machines.
#SBATCH --nodes=2
# Two ranks on each, 4 in all: srun below starts one sylva per task.
#SBATCH --ntasks-per-node=2
# Cores reserved for each rank; sylva's -j below gives it as many worker threads.
#SBATCH --cpus-per-task=16
# Memory per node. Every rank holds the whole scene and its ray-casting structure, and at most what a single
# process needs for the run, about 5.1 GB for this stand (docs/performance.md): 2 ranks need some 11 GB.
#SBATCH --mem=16G
# Wall-clock limit: the stand takes about 4 minutes as one process on 2 cores (docs/performance.md); ample.
#SBATCH --time=00:30:00
# stdout and stderr of every rank (%j: the job id); only rank 0 prints.
#SBATCH --output=aspen-stand-27m-%j.log

# Stop at the first failing command; unset variables are errors.
set -euo pipefail
# sbatch starts the script in the submitting folder on the first node; relative paths below are from there.
cd "$SLURM_SUBMIT_DIR"
# The sylva that scripts/setup built in this checkout (the nodes see the same shared file system).
export PATH="$SLURM_SUBMIT_DIR/build/apps/sylva:$PATH"

# One sylva per task. --mpi=pmix: how srun tells Debian's OpenMPI each process's rank (srun --mpi=list shows
# what this Slurm offers). -j: one worker thread per reserved core. --max-memory: each rank's share of the
# node's --mem (sylva's memory guard otherwise compares its estimate with the whole node's free memory, not
# the job's limit), so that a run too large is refused up front with a message instead of being killed.
# -o: a new folder per job, so no --force is needed and no earlier result is overwritten.
srun --mpi=pmix sylva -j "$SLURM_CPUS_PER_TASK" --max-memory 7G \
  run examples/aspen-stand-27m.yaml -o "out/aspen-stand-27m-$SLURM_JOB_ID"
