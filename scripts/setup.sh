#!/usr/bin/env bash
# Set-up on a fresh Debian 12 machine, in one command (README.md):
#   bash scripts/setup.sh      (as root, or as a user with sudo)
# installs the dependencies (scripts/install-deps.sh), configures and builds invoc in build/ and
# runs the main example. Run from anywhere; the build goes next to this script's repository.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
# Run as root by sudo: give the build tree back to the user who called sudo.
if [ -n "${SUDO_UID:-}" ] && [ -n "${SUDO_GID:-}" ]; then
  chown -R "$SUDO_UID:$SUDO_GID" build
fi
# The main example: the human arm's minimum-hand-jerk reach (BENCHMARKS B2-minjerk).
./build/app/invoc solve examples/reach-minjerk.yaml --out results/reach-minjerk
