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

# moshape_build <build-dir> [cmake options...]: configure (once) and build everything.
moshape_build() {
  local dir="$1"
  shift
  cmake -S "$MOSHAPE_ROOT" -B "$dir" "$@"
  cmake --build "$dir" -j "$MOSHAPE_JOBS"
}
