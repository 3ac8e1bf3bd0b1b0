#!/usr/bin/env bash
# Set-up on a fresh Debian 12 machine, in one command (README.md):
#   bash scripts/setup.sh      (as root, or as a user with sudo)
# installs the dependencies (scripts/install-deps.sh), configures build/ and builds what a user
# runs — the `invoc` tool, the Python module and the C++ example — then runs the main example.
# The tests, fuzz targets and benchmarks are built by the test command (scripts/test.sh).
#
# Build type Release with -O2: the same code gcc makes for RelWithDebInfo (-g does not change
# code generation), without the debug information that makes the binary ~60 times larger, so
# that the tests, built in this tree by scripts/test.sh, see the numbers a user's tool computes.
# Options already in build/CMakeCache.txt (e.g. -DINVOC_WERROR=ON from .ci/run) are kept.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
start=$(date +%s)
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG"
targets=(invoc identify_weights)
# The Python module, when CMake found pybind11 (install-deps.sh installs it).
if cmake --build build --target help | grep -q '^_invoc:'; then targets+=(_invoc); fi
cmake --build build --target "${targets[@]}"
# Run as root by sudo: give the build tree back to the user who called sudo.
if [ -n "${SUDO_UID:-}" ] && [ -n "${SUDO_GID:-}" ]; then
  chown -R "$SUDO_UID:$SUDO_GID" build
fi
# The main example: the human arm's minimum-hand-jerk reach (docs/benchmarks.md, B2-minjerk).
./build/app/invoc solve examples/reach-minjerk.yaml --out results/reach-minjerk
echo "setup.sh: done in $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s"
