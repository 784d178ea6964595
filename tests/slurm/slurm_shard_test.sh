#!/usr/bin/env bash
# A vehicle's drive through a real Slurm: a one-node cluster on localhost (local_cluster.sh),
# 'grove shard --shards 3 --submit' of tests/data/shard/block.yaml, and the merged run folder
# compared file by file with the unsharded 'grove run'. Every daemon it started is stopped.
#   slurm_shard_test.sh GROVE_BINARY SOURCE_DIR
# Exit 77 (skipped) without root or Slurm, except under CI=true, where that is a failure.
set -euo pipefail
grove=$(realpath "$1")
source_dir=$(realpath "$2")
scenario=$source_dir/tests/data/shard/block.yaml
source "$source_dir/tests/slurm/local_cluster.sh"
cluster_require

cluster_workdir grove-slurm-shard-test

"$grove" run "$scenario" --out whole --quiet >/dev/null 2>whole.err || fail "the unsharded run: $(cat whole.err)"
cluster_start "$work/cluster" || fail "the local cluster did not start"
"$grove" shard "$scenario" --shards 3 --submit --out sh 2>submit.err >submit.out || fail "grove shard: $(cat submit.err)"
grep -q "submitted array job [0-9]* and merge job [0-9]*" submit.err || fail "submission: $(cat submit.err)"
for i in $(seq 900); do
  [[ -z $(squeue -h -o %i) ]] && break
  sleep 0.2
done
[[ -z $(squeue -h -o %i) ]] || fail "the jobs did not finish in 180 s: $(squeue)"
[[ -f sh/block/metrics.json ]] || fail "no merged run folder"
for k in 0 1 2; do [[ -f sh/shard_$k/shard.yaml ]] || fail "shard $k missing"; done
diff -r whole sh/block >diff.out || fail "the merged run differs from the unsharded one: $(head diff.out)"
echo "$(find whole -type f | wc -l) files identical; 1 passed, 0 failed"
