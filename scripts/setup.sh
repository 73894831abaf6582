#!/usr/bin/env bash
# Installs what gelnet needs from Debian's packages (only what is missing;
# quiet and quick when everything is there), then configures and builds
# gelnet in build/ (Release).
#
#   bash scripts/setup.sh            # install + build
#   GELNET_BUILD_DIR=dir bash scripts/setup.sh
#
# The sanitizer runtimes scripts/test.sh uses (libasan8, libubsan1, liblsan0,
# libtsan2) come with g++ 12 (libgcc-12-dev depends on them).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make
  libceres-dev          # Ceres (brings Eigen, SuiteSparse, glog, gflags)
  libyaml-cpp-dev       # experiment files
  libhdf5-dev           # network.h5 (HDF5's C++ API)
  libcli11-dev          # command line
  libgwyddion20-dev libglib2.0-dev  # .gwy height images (src/io/gwyddion.cc)
  libgtest-dev          # tests
  libbenchmark-dev      # benchmarks/
  pybind11-dev python3-dev  # the Python package gelnet (src/python/, docs/python.md), for /usr/bin/python3
  python3-numpy python3-h5py python3-matplotlib  # scripts/, benchmarks/studies/ and the CLI test
  python3-yaml          # config.yaml and summary.yaml in scripts/ and benchmarks/studies/ (yaml.safe_load)
  python3-pytest        # the Python tests
  python3-markdown-it   # tests/readme_test.py reads the README's two commands
  time                  # /usr/bin/time for the measurements in benchmarks/studies/
  libopenblas0-pthread  # faster BLAS for CHOLMOD (docs/performance.md, "BLAS")
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null |
      grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    > /tmp/gelnet-apt.log 2>&1 || {
      cat /tmp/gelnet-apt.log
      echo "setup: apt-get install failed (log above)" >&2
      exit 1
    }
fi

build_dir=${GELNET_BUILD_DIR:-build}
mkdir -p "$build_dir"
log="$build_dir/setup.log"
# ccache when installed (never required).
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  echo "setup: configuring $build_dir (Release)"
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$log" 2>&1 || {
    cat "$log"; echo "setup: cmake configure failed" >&2; exit 1; }
fi
echo "setup: building $build_dir (log: $log)"
cmake --build "$build_dir" -j "$(nproc)" > "$log" 2>&1 || {
  grep -E "error|Error" -A5 "$log" | head -80
  echo "setup: build failed; full log in $log" >&2
  exit 1
}
echo "setup: built $build_dir/gelnet"
