#!/usr/bin/env bash
# Installs invoc's build and test dependencies from Debian 12's package archive.
# Run as root (or with sudo available). This is the one place the apt list lives.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev                       # dense linear algebra
  coinor-libipopt-dev                 # interior-point NLP solver (with MUMPS)
  libopenblas0-serial                 # faster BLAS for MUMPS (docs/benchmarks.md, B2)
  libsuitesparse-dev                  # UMFPACK / CHOLMOD / AMD / COLAMD / CAMD
  libnlopt-dev libnlopt-cxx-dev       # outer loops of the nested bilevel methods
  libyaml-cpp-dev                     # problem and model files
  libcli11-dev                        # command line
  nlohmann-json3-dev                  # result.json
  libgtest-dev                        # tests
  libbenchmark-dev                    # bench/
  liborocos-kdl-dev                   # independent inverse dynamics for cross-checks
  liburdfdom-dev                      # URDF import
  libopenmpi-dev openmpi-bin          # sweeps across machines
  clang-14 libclang-rt-14-dev         # ASan/UBSan + libFuzzer build (scripts/ci-sanitize.sh)
  chromium                            # report.html in a real browser (tests/report, docs/report.md)
  pybind11-dev python3-dev            # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib  # its arrays, its tests, its examples' plots
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if ! dpkg-query -W -f='${Status}\n' "${PACKAGES[@]}" 2>/dev/null | grep -qv "install ok installed" \
   && [ "$(dpkg-query -W -f='${Status}\n' "${PACKAGES[@]}" 2>/dev/null | wc -l)" -eq "${#PACKAGES[@]}" ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${PACKAGES[@]}"
