#!/usr/bin/env bash
# A Slurm job array measuring litbench's sweep in 4 shards, one GPU each, then
# a dependent job merging them (docs/fleets.md). Submit from a built clone:
#   sbatch docs/fleets/slurm-array.sh
# --shard auto reads SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT, so the
# array may be numbered 0-3 or 1-4. tests/fleet_test.cpp checks the shards
# this array yields and the merge line below.
#SBATCH --job-name=litbench-shard
#SBATCH --array=0-3
#SBATCH --gres=gpu:1
#SBATCH --time=01:00:00
set -euo pipefail
out="results/slurm-$SLURM_ARRAY_JOB_ID"
./build/litbench run --shard auto --seed 1 --no-chart --out "$out/shard-$SLURM_ARRAY_TASK_ID"
# The last task to finish is not known in advance: the merge is its own job,
# started once every task of this array has ended well.
if [ "$SLURM_ARRAY_TASK_ID" = "$SLURM_ARRAY_TASK_MIN" ]; then
    sbatch --dependency="afterok:$SLURM_ARRAY_JOB_ID" --job-name=litbench-merge \
        --wrap "./build/litbench merge $out/shard-* -o $out/all && ./build/litbench chart $out/all"
fi
