#!/usr/bin/env bash
# Runs one libFuzzer target on its seed corpus for a bounded time (CTest label fuzz).
#   fuzz/run_fuzzer.sh NAME BINARY BINDIR SECONDS [RUNS]
# The corpus in BINDIR/corpus/NAME/ starts from fuzz/seeds/NAME/ plus the repository's own files
# of that kind, and keeps what libFuzzer adds (a longer run goes on from a shorter one's corpus).
# A crash leaves its input in BINDIR/crashes/NAME/; turn it into a regression test.
set -euo pipefail
name=$1 binary=$2 bindir=$3 seconds=$4 runs=${5:-0}
repo=$(cd "$(dirname "$0")/.." && pwd)
corpus=$bindir/corpus/$name
crashes=$bindir/crashes/$name
mkdir -p "$corpus" "$crashes"

add() {  # add FILE...: a copy of each (its first 8 kB) into the corpus, named by its content
  for f in "$@"; do
    [[ -f "$f" ]] || continue
    local sum
    sum=$(head -c 8192 "$f" | sha1sum | cut -c1-16)
    head -c 8192 "$f" >"$corpus/repo-$sum"
  done
}
add_prefixed() {  # add_prefixed BYTE FILE...: as add, behind one selector byte
  local byte=$1
  shift
  for f in "$@"; do
    [[ -f "$f" ]] || continue
    local sum
    sum=$( (printf '%s' "$byte"; head -c 8192 "$f") | sha1sum | cut -c1-16)
    (printf '%s' "$byte"; head -c 8192 "$f") >"$corpus/repo-$sum"
  done
}

shopt -s nullglob globstar
[[ -d "$repo/fuzz/seeds/$name" ]] && cp -f "$repo/fuzz/seeds/$name"/* "$corpus/"
case "$name" in
  scenario | sweep) add "$repo"/scenarios/*.yaml "$repo"/tests/data/**/*.yaml ;;
  metrics) add "$repo"/tests/data/**/*.json "$repo"/results/reference/*/*/metrics.json ;;
  summary) add "$repo"/results/reference/*/summary*.csv ;;
  png) add "$repo"/tests/data/**/*.png ;;
  nmea) add "$repo"/tests/data/**/*.nmea ;;
  tum) add "$repo"/tests/data/**/*.tum ;;
  recording) add_prefixed 0 "$repo"/tests/data/**/scans.csv; add_prefixed 1 "$repo"/tests/data/**/intrinsics.yaml ;;
esac
# The shipped real logs (their first 8 kB).
real=$repo/data/real
case "$name" in
  pcap) add "$real"/*/*.pcap ;;
  gnss_track) add "$real"/*/GNSS_Track*.txt ;;
  sick_scans) add "$real"/protolidar*/scans.csv ;;
esac

args=(-max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix="$crashes/")
[[ "$runs" != 0 ]] && args+=(-runs="$runs")
# Leaks are findings too here: the readers own no OpenGL or Embree state.
exec "$binary" "${args[@]}" "$corpus"
