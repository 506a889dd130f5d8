# Shared set-up of the README commands: sourced, not run. Installs the Debian packages moshape
# needs when they are missing, then configures and builds. Safe to rerun: nothing is installed
# twice and CMake rebuilds only what changed.

MOSHAPE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
MOSHAPE_JOBS="${MOSHAPE_JOBS:-2}"

# Everything a fresh Debian 12 machine lacks to build, test and benchmark moshape.
MOSHAPE_PACKAGES=(
  g++ cmake make pkg-config
  libeigen3-dev libboost-program-options-dev libboost-math-dev
  libyaml-cpp-dev libnanoflann-dev libtbb-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpagmo-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib
  python3-dev pybind11-dev python3-numpy python3-pytest python3-scipy python3-pandas
  chromium
  doxygen
)

moshape_ensure_packages() {
  local missing=()
  local package
  for package in "${MOSHAPE_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  echo "moshape: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The sanitizer tree (build/sanitize): clang with ASan + UBSan and libFuzzer's coverage
# instrumentation, serving both the sanitizer unit-test pass and the fuzz targets, so
# scripts/run-tests.sh and scripts/run-fuzz.sh configure it alike. libFuzzer and the sanitizer
# runtimes are only "recommended" by clang, and the set-up installs without recommendations.
# -O1 (with debug information): what the sanitizers recommend, and it compiles faster than -O2
# (tests/algorithms/test_nsga2.cpp: 21 s of CPU against 25 s); the rover episode kernels alone
# build at -O2 there (problems/rover/CMakeLists.txt), as the tests running rover studies need.
MOSHAPE_SANITIZER_PACKAGES=(clang libclang-rt-dev)
MOSHAPE_SANITIZED="$MOSHAPE_ROOT/build/sanitize"
moshape_configure_sanitized() {
  # CMake keeps a tree's compiler: an older GCC sanitizer tree cannot become this one in place.
  local cache="$MOSHAPE_SANITIZED/CMakeCache.txt"
  if [ -f "$cache" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$cache"; then
    echo "moshape: $MOSHAPE_SANITIZED was configured with another compiler" \
      "($(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")); the sanitizer tree is built by" \
      "clang: remove that directory and rerun" >&2
    return 1
  fi
  CC=clang CXX=clang++ cmake -S "$MOSHAPE_ROOT" -B "$MOSHAPE_SANITIZED" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
    -DMOSHAPE_BUILD_FUZZERS=ON -DMOSHAPE_WARNINGS_AS_ERRORS=ON \
    -DMOSHAPE_BUILD_BENCHMARKS=OFF -DMOSHAPE_BUILD_DOCS=OFF "$@"
}

# moshape_build <build-dir> [cmake options...]: configure (once) and build everything.
moshape_build() {
  local dir="$1"
  shift
  cmake -S "$MOSHAPE_ROOT" -B "$dir" "$@"
  cmake --build "$dir" -j "$MOSHAPE_JOBS"
}
