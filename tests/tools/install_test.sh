#!/usr/bin/env bash
# The installed program, away from its sources and its build: `cmake --install` into a fresh
# prefix, then, from an unrelated folder, grove finds its shipped scenarios, the arm's MJCF, its
# figure script and the report's files, and the binary holds no path of the source tree.
#   install_test.sh BUILD_DIR SOURCE_DIR [--sanitized]
# A sanitized build keeps source paths for its own diagnostics (UBSan's source locations): there
# the path check is left out.
set -euo pipefail
build=$1 source=$2 sanitized=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
grove="$tmp/prefix/bin/grove"
if [[ "$sanitized" != "--sanitized" ]] && grep -qF "$source" "$grove"; then
  echo "FAIL: $grove holds the source path $source" >&2
  exit 1
fi
mkdir "$tmp/work"
cd "$tmp/work"
"$grove" validate "$tmp/prefix/share/virtual-grove/scenarios/quickstart.yaml"
cat > arm.yaml <<'YAML'
grove: {trees_per_row: 1, canopy: {height_m: [2.4, 2.6], radius_m: [1.2, 1.4]}, leaves: {area_density_m2_per_m3: 0.3}}
platform: {type: arm, arm: {base_y_m: -2.7, path: {shots: 2, width_m: 0.6, height_m: 0.4, stop_s: 1, standoff_m: 0.5}}}
pipeline: {reconstruct: {enabled: false}}
YAML
"$grove" run arm.yaml --out arm --quiet >/dev/null
test -s arm/arm/arm.xml || { echo "FAIL: no arm/arm.xml" >&2; exit 1; }
"$grove" figures arm >/dev/null
test -s arm/figures/sensor_camera_frames.png || { echo "FAIL: no sensor figure" >&2; exit 1; }
"$grove" report arm --out rep >/dev/null
test -s rep/report.html || { echo "FAIL: no report" >&2; exit 1; }
echo "the installed grove ran from $tmp/work"
