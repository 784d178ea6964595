#!/usr/bin/env bash
# A sweep through a real Slurm: a one-node cluster on localhost (tests/slurm/local_cluster.sh),
# 'grove sweep --slurm --submit' of tests/data/sweep/tiny_sweep.yaml, and its summary.csv
# compared byte for byte with the local runner's; then a resubmission after one point is lost
# (only that point is submitted) and one with nothing left to do. Every daemon it started is
# stopped by pid, however the test ends.
#   slurm_sweep_test.sh GROVE_BINARY SOURCE_DIR
# Exit 77 (skipped) without root or Slurm, except under CI=true, where that is a failure.
set -euo pipefail
grove=$(realpath "$1")
source_dir=$(realpath "$2")
scenario=$source_dir/tests/data/sweep/tiny_sweep.yaml
source "$source_dir/tests/slurm/local_cluster.sh"
cluster_require

cluster_workdir grove-slurm-test

"$grove" sweep "$scenario" -j 2 --out local >local.out 2>local.err || fail "the local sweep: $(cat local.err)"
cluster_start "$work/cluster" || fail "the local cluster did not start"

# Submits the sweep and waits for its jobs (the merge job last) to leave the queue.
submit_and_wait() {
  "$grove" sweep "$scenario" --slurm --submit --array-max 2 --out sl 2>submit.err >submit.out ||
    fail "grove sweep --slurm --submit: $(cat submit.err)"
  cat submit.err
  local i
  for i in $(seq 600); do
    [[ -z $(squeue -h -o %i) ]] && return 0
    sleep 0.2
  done
  fail "the jobs did not finish in 120 s: $(squeue)"
}

start=$(date +%s%N)
submit_and_wait
end=$(date +%s%N)
grep -q "6 of 6 points not done: 2 array tasks of up to 3 points" submit.err || fail "submission: $(cat submit.err)"
grep -q "submitted array job [0-9]* and merge job [0-9]*" submit.err || fail "submission: $(cat submit.err)"
cmp local/summary.csv sl/summary.csv || fail "summary.csv differs from the local runner's"
for task in 0 1; do
  grep -q "array task $task: 3 points: 0 already done, 3 run, 0 failed" sl/logs/slurm-*_$task.out ||
    fail "array task $task: $(cat sl/logs/slurm-*_$task.out)"
done
echo "6 points through Slurm in $(((end - start) / 1000000)) ms"

# A lost point alone is resubmitted, in one task; the summary comes back the same.
lost=$(sed -n 3p local/summary.csv | cut -d, -f1)
rm -rf "sl/$lost" sl/summary.csv
submit_and_wait
grep -q "1 of 6 points not done: 1 array task of up to 1 point" submit.err || fail "resubmission: $(cat submit.err)"
[[ $(cat sl/slurm/blocks.txt) == "$lost" ]] || fail "blocks.txt holds $(cat sl/slurm/blocks.txt), not $lost"
cmp local/summary.csv sl/summary.csv || fail "summary.csv after the resubmission differs"

# Nothing left: nothing submitted.
"$grove" sweep "$scenario" --slurm --submit --out sl 2>submit.err >submit.out || fail "$(cat submit.err)"
grep -q "all 6 points are done; nothing to submit" submit.err || fail "$(cat submit.err)"
echo "1 passed, 0 failed"
