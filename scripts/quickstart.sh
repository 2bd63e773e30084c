#!/usr/bin/env bash
# Heddle quick start: installs what is missing (Debian 12 packages), builds, and runs.
#
#   scripts/quickstart.sh run    build, verify, then simulate the shipped default case (cases/single-heddle)
#   scripts/quickstart.sh test   build, then run the whole test suite (CTest)
#   scripts/quickstart.sh asan   build with AddressSanitizer + UBSan (build-asan/), run the tests
#
# Needs root (or sudo) only when packages are missing. Nothing is downloaded but Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ make cmake libeigen3-dev libspectra-dev libnlopt-cxx-dev libsuitesparse-dev catch2
          libcli11-dev libtomlplusplus-dev nlohmann-json3-dev)
# For the tests only: report.html is rendered in headless Chromium, the ParaView series read with VTK.
test_packages=(python3 chromium python3-vtk9)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "quickstart: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {  # build DIR [cmake args...]
  local dir=$1
  shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j"$(nproc)"
}

case "${1:-}" in
  run)
    install_missing
    build build
    ./build/heddle verify all
    ./build/heddle simulate cases/single-heddle/case.toml --out out/single-heddle
    echo "quickstart: heddle efforts in out/single-heddle/efforts.csv, per-pick summary in out/single-heddle/summary.json, report in out/single-heddle/report.html, ParaView series out/single-heddle/shed.pvd" >&2
    ;;
  test)
    packages+=("${test_packages[@]}")
    install_missing
    build build
    ctest --test-dir build --output-on-failure -j"$(nproc)"
    ;;
  asan)
    packages+=("${test_packages[@]}")
    install_missing
    # Line tables only (-g1): the sanitizers' stack traces keep files and lines, and the build takes a
    # quarter less time than with -g (measured on one test file: 14.5 s against 19.7 s).
    # -O1, not -O2 (the same in CMakePresets.json's asan preset): the same instrumentation and tests,
    # measured -j1 on the 2-core machine: build 1603 s at -O2, 916 s at -O1 (Eigen's BDCSVD in
    # training/pod.cpp alone 136 s -> 61 s, Catch2's main 99 s -> 73 s); the ASan tests
    # are not slower (269 s at -O2, 236 s at -O1, ctest -j1).
    build build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
      -DHEDDLE_SANITIZE=ON -DHEDDLE_BUILD_BENCH=OFF
    # The Catch2 heddle verification (several geometries, 2 minutes under ASan) is left to the release
    # run: its code is exercised under ASan by `cli: verify heddle --json` and the simulate tests.
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --test-dir build-asan --output-on-failure -j"$(nproc)" \
      -E 'the yarn pulls the heddle'
    ;;
  *)
    echo "usage: scripts/quickstart.sh run|test|asan" >&2
    exit 2
    ;;
esac
