#!/usr/bin/env bash
# Installs what Virtual Grove needs from Debian 12's packages; does nothing when all is present.
#   scripts/install-deps.sh          build and run
#   scripts/install-deps.sh --test   also the test and benchmark tools (GoogleTest, Google
#                                    Benchmark, Node.js and the Khronos glTF validator)
#   scripts/install-deps.sh --fuzz   also clang and its libFuzzer + sanitizer runtimes (both flags
#                                    may be given)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake ninja-build pkg-config
          libeigen3-dev libyaml-cpp-dev libtinygltf-dev nlohmann-json3-dev libqhull-dev libpng-dev
          libembree-dev libgeographiclib-dev libosmesa6-dev libmujoco-dev libopencv-dev libceres-dev
          libgdal-dev  # the volumetry's GeoTIFFs
          proj-data  # EGM96 (egm96_15.gtx): the geoid separation in the NMEA the GPS writes
          python3-matplotlib)  # grove figures
with_tests=0 with_clang=0
for arg in "$@"; do
  case "$arg" in
    --test) with_tests=1 ;;
    --fuzz) with_clang=1 ;;
    *) echo "usage: scripts/install-deps.sh [--test] [--fuzz]" >&2; exit 2 ;;
  esac
done
if [[ $with_tests -eq 1 ]]; then
  packages+=(libgtest-dev libbenchmark-dev gdal-bin  # gdal-bin: ogrinfo/gdalinfo check the GIS layers
             slurmctld slurmd slurm-client munge  # a one-node Slurm for the sweep test
             python3-yaml)  # scripts/audit.py
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi
[[ $with_clang -eq 1 ]] && packages+=(clang libclang-rt-14-dev)  # the sanitizer and fuzz builds

as_root() { if [[ $(id -u) -eq 0 ]]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "install-deps: installing ${missing[*]}" >&2
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# The glTF validator comes from the npm registry into .tools/ (git-ignored), pinned.
validator_version=2.0.0-dev.3.10
if [[ $with_tests -eq 1 ]]; then
  installed=$(node -p "require('./.tools/node_modules/gltf-validator/package.json').version" 2>/dev/null || true)
  if [[ "$installed" != "$validator_version" ]]; then
    echo "install-deps: installing gltf-validator $validator_version into .tools/" >&2
    mkdir -p .tools
    npm install --prefix .tools --no-audit --no-fund --no-save --loglevel=error \
      "gltf-validator@$validator_version" >&2
  fi
fi
