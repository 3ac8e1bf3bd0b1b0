#!/usr/bin/env bash
# The test command (README.md's second command; .ci/run runs it too): builds what the set-up did
# not — the test programs, fuzz-seed replays and benchmarks — in the same build/ (so nothing the
# set-up built is compiled again), then runs the suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
start=$(date +%s)
if [ ! -f build/CMakeCache.txt ]; then
  echo "test.sh: no build/ yet — run the set-up first: bash scripts/setup.sh" >&2
  exit 2
fi
cmake --build build
echo "test.sh: built in $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s"
ctest --test-dir build --output-on-failure -j2
