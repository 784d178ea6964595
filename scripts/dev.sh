#!/usr/bin/env bash
# The two entry points of the README, each installing what is missing first:
#   scripts/dev.sh quickstart   build the `grove` command, run scenarios/quickstart.yaml, draw its
#                               figures and its results page (<run>/report/report.{md,html})
#   scripts/dev.sh test         build everything and run the whole test suite
#   scripts/dev.sh sanitize     the whole test suite again under AddressSanitizer + UBSan, in
#                               build-asan/ (about 15 min to build on 2 cores; not part of CI yet)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
build_dir=${GROVE_BUILD_DIR:-build}
jobs=${GROVE_JOBS:-$(nproc)}
werror=OFF
[[ "${CI:-}" == "true" ]] && werror=ON

configure() {
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGROVE_WERROR="$werror" "$@" >/dev/null
}

case "$mode" in
  quickstart)
    scripts/install-deps.sh
    configure -DGROVE_BUILD_TESTS=OFF -DGROVE_BUILD_BENCHMARKS=OFF
    cmake --build "$build_dir" -j "$jobs" --target grove
    run_dir=$("$build_dir/app/grove" run scenarios/quickstart.yaml | tail -n 1)
    "$build_dir/app/grove" figures "$run_dir"
    "$build_dir/app/grove" report "$run_dir" --out "$run_dir/report" >/dev/null
    echo "$run_dir"
    ;;
  test)
    scripts/install-deps.sh --test
    configure -DGROVE_BUILD_TESTS=ON -DGROVE_BUILD_BENCHMARKS=ON
    cmake --build "$build_dir" -j "$jobs"
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
    ;;
  sanitize)
    scripts/install-deps.sh --test
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -O1"
    cmake -S . -B "${GROVE_BUILD_DIR:-build-asan}" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGROVE_WERROR="$werror" \
      -DGROVE_BUILD_TESTS=ON -DGROVE_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags" \
      "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
    cmake --build "${GROVE_BUILD_DIR:-build-asan}" -j "$jobs"
    # Leaks are not checked: the OpenGL (llvmpipe) and Embree libraries keep theirs until exit.
    ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "${GROVE_BUILD_DIR:-build-asan}" --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: scripts/dev.sh quickstart|test|sanitize" >&2
    exit 2
    ;;
esac
