#!/usr/bin/env bash
# Regenerates results/reference/colmap_peer/: harvest_zigzag and its held-out variant (another
# seed, tree and sun), each run, then COLMAP on all its frames (exhaustive matching) beside the
# run's built-in methods (scripts/colmap_peer.sh). About an hour on 2 cores, most of it COLMAP's
# matching. Usage: scripts/colmap_reference.sh [--retable] [GROVE]   (default build/app/grove)
# --retable makes the tables again without COLMAP: the scenarios run afresh (the same clouds, so
# the same scores) for the built-in methods' wall times (recon/timing.csv), beside the stored
# scores and COLMAP step times (about 2 min).
set -euo pipefail
cd "$(dirname "$0")/.."
retable=0
if [[ ${1:-} == --retable ]]; then retable=1; shift; fi
grove=${1:-build/app/grove}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
out=results/reference/colmap_peer
mkdir -p "$out"
for scenario in harvest_zigzag harvest_zigzag_heldout; do
  "$grove" run "scenarios/$scenario.yaml" --out "$scratch/$scenario" --quiet
  if [[ $retable == 1 ]]; then
    peer="$scratch/$scenario-peer" stored="$out/$scenario"
    "$grove" export "$scratch/$scenario" --format colmap --out "$peer/export" > /dev/null
    cp "$stored/timings.csv" "$peer/"
    sfm=none
    for name in colmap_known_poses colmap_sfm_aligned; do
      [[ -f $stored/$name.json ]] || continue
      mkdir -p "$peer/scores/$name" && cp "$stored/$name.json" "$peer/scores/$name/score.json"
      [[ $name == colmap_sfm_aligned ]] && sfm=stored
    done
    /usr/bin/python3 -I scripts/colmap_peer_table.py "$peer" "$sfm" "$scratch/$scenario"
    cp "$peer/table.md" "$stored/table.md"
    continue
  fi
  bash scripts/colmap_peer.sh "$scratch/$scenario" "$scratch/$scenario-peer" --grove "$grove"
  mkdir -p "$out/$scenario"
  cp "$scratch/$scenario-peer/table.md" "$scratch/$scenario-peer/timings.csv" "$out/$scenario/"
  for s in "$scratch/$scenario-peer"/scores/*/; do cp "$s/score.json" "$out/$scenario/$(basename "$s").json"; done
  cp "$scratch/$scenario/scenario.yaml" "$out/$scenario/run_scenario.yaml"  # not scenario.yaml: no run folder
  tail -n 40 "$scratch/$scenario-peer/sfm.log" > "$out/$scenario/sfm_tail.log"  # how COLMAP's SfM ended
done
echo "colmap_reference: $out"
